<mujoco model="hard-v1-197">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336772" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336772 0.163045 -0.589774 0.580137" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.163045 -0.589774 0.580137 0.315828 -0.582481 0.686966" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.315828 -0.582481 0.686966 0.4301 -0.594278 0.719761" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.315828 -0.582481 0.686966 0.448393 -0.549827 0.724905" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.163045 -0.589774 0.580137 0.284504 -0.519389 0.75244" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.284504 -0.519389 0.75244 0.332689 -0.522178 0.905258" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.284504 -0.519389 0.75244 0.362592 -0.54475 0.881156" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.284504 -0.519389 0.75244 0.391091 -0.519671 0.83987" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.163045 -0.589774 0.580137 0.364263 -0.59231 0.685422" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.364263 -0.59231 0.685422 0.4799 -0.652203 0.786213" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.364263 -0.59231 0.685422 0.488061 -0.544458 0.733747" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.364263 -0.59231 0.685422 0.489453 -0.512693 0.746631" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.336772 0.0141635 -0.424314 0.517777" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0141635 -0.424314 0.517777 -0.0098636 -0.322731 0.584061" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0098636 -0.322731 0.584061 -0.0721658 -0.262894 0.627875" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0098636 -0.322731 0.584061 0.00562049 -0.266422 0.642239" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0141635 -0.424314 0.517777 0.0940226 -0.359038 0.617355" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0940226 -0.359038 0.617355 0.118577 -0.273497 0.651481" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0940226 -0.359038 0.617355 0.153417 -0.333168 0.685567" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.336772 -0.0511417 -0.622431 0.58073" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0511417 -0.622431 0.58073 -0.0884999 -0.760586 0.714406" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0884999 -0.760586 0.714406 -0.162851 -0.829467 0.796145" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0884999 -0.760586 0.714406 -0.067921 -0.835567 0.837794" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0884999 -0.760586 0.714406 -0.127861 -0.784042 0.837597" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0511417 -0.622431 0.58073 -0.195657 -0.660347 0.699788" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.195657 -0.660347 0.699788 -0.282639 -0.625856 0.795461" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.195657 -0.660347 0.699788 -0.325512 -0.659174 0.740434" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.195657 -0.660347 0.699788 -0.337151 -0.703471 0.729488" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.284504 -0.519389 0.75244 0.0570937 -0.336611 0.723148" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.110606 0.0350107 0.001" pos="-0.379598 -0.547918 0.7622" quat="0.496392 0.195691 0.153345 0.831736" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0849364 0.0340499 0.001" pos="0.421893 -0.54075 0.744375" quat="0.938806 0.160152 0.261077 -0.157587" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.064671 0.0266931 0.001" pos="-0.00278535 -0.200773 0.601155" quat="0.631542 -0.239748 0.075826 0.733435" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0857576 0.0375636 0.001" pos="0.345404 -0.640207 0.908444" quat="0.63321 -0.117263 -0.0728126 -0.761573" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0551303 0.0224517 0.001" pos="-0.121606 -0.8146 0.87181" quat="0.216133 0.28914 -0.306128 0.880892" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0502963 0.0215474 0.001" pos="-0.247225 -0.577919 0.746985" quat="0.661034 -0.084879 -0.0777775 0.741472" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.107943 0.0373924 0.001" pos="0.538439 -0.631887 0.683145" quat="0.936973 0.103777 0.108104 -0.315636" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0882088 0.0391463 0.001" pos="-0.154127 -0.306967 0.602461" quat="0.155463 0.0037866 0.413848 -0.896965" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0450918 0.016117 0.001" pos="0.0369097 -0.243754 0.598278" quat="0.864115 -0.234224 0.128491 0.426538" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0903996 0.0350776 0.001" pos="0.484571 -0.565472 0.819148" quat="0.806789 -0.0843655 -0.576143 -0.100166" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121361 0.0476741 0.001" pos="-0.0914955 -0.270516 0.731575" quat="-0.0290846 0.389106 0.107786 0.914403" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0404719 0.0163511 0.001" pos="-0.204064 -0.827389 0.762947" quat="-0.000230895 0.226746 -0.233426 -0.945568" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0720677 0.0317502 0.001" pos="-0.211952 -0.814956 0.726647" quat="0.102467 0.215202 0.150058 -0.959516" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0442925 0.0191213 0.001" pos="0.451772 -0.579024 0.67538" quat="0.834306 -0.372012 0.406178 -0.023666" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.1177 0.0430933 0.001" pos="0.529094 -0.550389 0.619566" quat="0.788395 0.42721 0.388041 -0.212952" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0522519 0.0181565 0.001" pos="0.116164 -0.323154 0.735828" quat="0.199613 0.488394 -0.140618 0.837767" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0481827 0.0197313 0.001" pos="0.432171 -0.52375 0.669357" quat="0.832204 -0.171062 0.321902 0.417796" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0761127 0.0338693 0.001" pos="0.444045 -0.694667 0.853806" quat="0.551307 -0.183508 -0.518295 -0.6275" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119395 0.0461122 0.001" pos="-0.0302228 -0.957822 0.796628" quat="0.765616 0.232561 0.0179296 -0.599522" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0665037 0.0244422 0.001" pos="-0.0631627 -0.816597 0.872826" quat="0.898194 -0.288818 -0.173239 -0.282525" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0994194 0.0369811 0.001" pos="-0.0749278 -0.880621 0.86862" quat="0.8551 -0.0107953 -0.152282 -0.495478" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0845662 0.0345569 0.001" pos="0.360335 -0.599278 0.806247" quat="0.847684 -0.291178 0.117871 -0.427496" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0869061 0.0367093 0.001" pos="0.469907 -0.477558 0.790888" quat="0.760304 -0.555562 0.0766108 0.327749" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102256 0.0458988 0.001" pos="0.381248 -0.628812 0.822503" quat="0.809287 0.0523699 -0.1475 -0.566176" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0792228 0.0274393 0.001" pos="-0.10755 -0.701295 0.868413" quat="0.611564 0.451114 0.0554184 0.647622" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0918138 0.0375387 0.001" pos="-0.336351 -0.762007 0.650328" quat="0.524753 0.219708 0.316241 -0.75918" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.100838 0.0380565 0.001" pos="-0.131041 -0.791389 0.888107" quat="0.665117 0.332554 -0.537095 0.398191" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0886003 0.0289241 0.001" pos="0.508831 -0.487703 0.65387" quat="0.806261 0.32086 0.490469 0.0802046" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0791963 0.0310753 0.001" pos="-0.110354 -0.898828 0.781199" quat="0.72484 -0.380945 0.223336 -0.528781" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0612135 0.0270861 0.001" pos="-0.356381 -0.772588 0.703768" quat="0.568022 0.226256 -0.018048 -0.791096" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.095284 0.0307298 0.001" pos="-0.163684 -0.84063 0.892259" quat="0.00674733 -0.256496 0.0641205 -0.964392" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.117055 0.0354561 0.001" pos="0.266553 -0.334347 0.622468" quat="0.570308 -0.792877 0.119771 0.178187" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114924 0.042113 0.001" pos="-0.300746 -0.544448 0.714484" quat="0.472228 -0.218953 -0.362069 0.773282" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.111695 0.05 0.001" pos="-0.204823 -0.924388 0.726491" quat="0.47419 0.308474 0.0100489 -0.824552" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0957275 0.0418214 0.001" pos="-0.0107134 -0.744408 0.850022" quat="0.841014 -0.304061 -0.418402 0.158691" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0743778 0.0331526 0.001" pos="0.455225 -0.731451 0.811606" quat="0.510943 -0.360478 0.203882 -0.753276" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0872627 0.0307693 0.001" pos="0.445935 -0.51623 0.836259" quat="0.972194 0.166045 0.132109 0.0990742" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109018 0.0475742 0.001" pos="-0.0215304 -0.191458 0.706767" quat="0.817504 -0.0122479 -0.425577 0.387842" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0813723 0.0290672 0.001" pos="-0.123936 -0.909941 0.821978" quat="0.451871 0.107387 -0.111262 -0.878579" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108908 0.0468633 0.001" pos="0.431546 -0.559256 0.815951" quat="0.830666 0.0850406 -0.513044 0.198867" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103668 0.0334917 0.001" pos="-0.110029 -0.942084 0.811007" quat="0.564617 0.0797581 0.05678 -0.819525" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0484269 0.0200782 0.001" pos="0.454994 -0.579796 0.776273" quat="0.785105 0.282573 -0.456014 0.309537" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0606883 0.0241147 0.001" pos="0.545375 -0.593716 0.729558" quat="0.902355 -0.253711 0.122386 -0.326203" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0912876 0.0336544 0.001" pos="0.398041 -0.605019 0.90667" quat="0.892347 -0.126045 0.036711 -0.431835" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0931729 0.0349731 0.001" pos="0.47424 -0.508349 0.755184" quat="0.719073 0.486933 0.0832663 0.488771" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.123158 0.0386276 0.001" pos="0.0389665 -0.918988 0.81127" quat="0.935983 -0.103764 0.136637 -0.307407" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106844 0.0369199 0.001" pos="0.35997 -0.663842 0.888571" quat="0.710574 0.0744194 -0.163284 -0.680356" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0833541 0.0275577 0.001" pos="0.435813 -0.581807 0.628669" quat="0.885154 -0.184646 0.426936 0.0115671" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0563934 0.0186726 0.001" pos="-0.382089 -0.655251 0.710411" quat="0.362753 -0.0907255 0.111734 0.920703" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0491493 0.0181349 0.001" pos="0.153061 -0.398926 0.646499" quat="0.831185 -0.372841 0.0875211 -0.403065" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.040867 0.0163382 0.001" pos="0.486917 -0.587431 0.709975" quat="0.917203 -0.0593998 0.168735 -0.356005" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0734352 0.0245167 0.001" pos="-0.23989 -0.84422 0.755303" quat="0.115575 0.225996 0.121639 -0.959569" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0784451 0.02424 0.001" pos="-0.321988 -0.545586 0.768253" quat="0.50574 -0.183512 -0.017936 0.842751" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108242 0.0402274 0.001" pos="0.430836 -0.408276 0.831752" quat="0.815435 -0.22139 -0.151851 0.51283" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0937546 0.033484 0.001" pos="-0.0753071 -0.194542 0.640755" quat="0.332555 -0.136906 -0.351203 0.864477" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.112064 0.0386217 0.001" pos="0.123209 -0.217515 0.545035" quat="0.663321 -0.328893 0.261767 0.619123" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.102302 0.0402128 0.001" pos="0.514493 -0.588617 0.824842" quat="0.83913 0.0905542 -0.522271 -0.12204" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0454739 0.0204416 0.001" pos="-0.119642 -0.732719 0.868508" quat="0.657112 0.368995 -0.0200023 0.656998" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0733131 0.0253514 0.001" pos="-0.376252 -0.634739 0.724759" quat="0.37366 -0.0158818 -0.0456581 0.926305" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0602533 0.0260613 0.001" pos="0.0693083 -0.235735 0.691815" quat="0.392104 0.152149 -0.378571 0.824493" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11245 0.0432219 0.001" pos="-0.209565 -0.881077 0.825262" quat="0.423408 -0.0138093 0.14346 -0.894402" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0516792 0.0228263 0.001" pos="0.312782 -0.582922 0.912261" quat="0.549865 -0.290482 0.106659 -0.775817" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0716968 0.0314293 0.001" pos="-0.0617987 -0.237548 0.710133" quat="0.721682 0.197393 -0.56006 0.35573" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0944056 0.0339132 0.001" pos="0.47993 -0.577687 0.629469" quat="0.753153 -0.48734 0.324411 0.30003" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.1019 0.0448348 0.001" pos="0.0181444 -0.774532 0.873264" quat="0.837264 -0.427916 -0.332683 0.0721041" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0580547 0.0190252 0.001" pos="0.473548 -0.597467 0.661117" quat="0.888168 -0.0923032 0.449607 0.0221468" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0985691 0.0305795 0.001" pos="0.251948 -0.311631 0.633504" quat="0.941034 -0.221217 0.207505 0.149863" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0736409 0.0300888 0.001" pos="0.526104 -0.595627 0.742591" quat="0.928516 -0.26821 0.0284709 0.255169" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122025 0.05 0.001" pos="0.460182 -0.444091 0.794904" quat="0.781307 0.0254982 -0.334683 0.52621" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0709813 0.0269034 0.001" pos="0.386758 -0.599736 0.830962" quat="0.690334 -0.421239 0.19972 -0.553271" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112732 0.0479032 0.001" pos="-0.106263 -0.933783 0.775685" quat="0.803018 -0.0362901 0.0234293 -0.594388" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0890144 0.0335315 0.001" pos="-0.360071 -0.632394 0.834814" quat="0.393206 0.423397 -0.371058 0.726939" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0901583 0.0315048 0.001" pos="-0.370689 -0.734818 0.691508" quat="0.457178 0.129312 0.227723 -0.849946" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.111643 0.0376383 0.001" pos="0.0987742 -0.339755 0.795854" quat="-0.137907 -0.535901 0.236236 -0.798739" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0996066 0.0425328 0.001" pos="0.432555 -0.486406 0.809708" quat="0.970965 0.0740025 0.0940237 0.207148" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0681536 0.027628 0.001" pos="0.458159 -0.626754 0.742997" quat="0.874578 -0.210934 -0.186747 -0.394646" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.108888 0.0444361 0.001" pos="0.184566 -0.23597 0.624709" quat="0.831731 -0.132669 0.0951498 0.530631" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0657123 0.0201833 0.001" pos="0.390277 -0.589897 0.870157" quat="0.740222 -0.0999174 -0.239501 -0.620264" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0417352 0.01624 0.001" pos="0.439788 -0.685882 0.741791" quat="0.712508 0.151988 -0.0660774 -0.68181" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0953153 0.0327975 0.001" pos="0.201635 -0.265587 0.619492" quat="0.830185 0.335551 0.354449 0.269379" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0872031 0.0264004 0.001" pos="0.43255 -0.633847 0.797242" quat="0.811113 -0.0845772 -0.489248 -0.309157" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.117149 0.0439665 0.001" pos="0.498102 -0.414289 0.754205" quat="0.732064 0.0455072 -0.063668 0.676726" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0664333 0.0272711 0.001" pos="0.457407 -0.4886 0.76981" quat="0.776736 0.0951793 -0.309808 0.540038" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0971465 0.0420971 0.001" pos="-0.310958 -0.563836 0.757441" quat="0.542943 -0.0336479 -0.342196 0.766148" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0706776 0.024471 0.001" pos="0.386971 -0.588377 0.908713" quat="0.889826 -0.158078 0.0527999 -0.424774" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.071707 0.0248366 0.001" pos="0.188425 -0.276435 0.691721" quat="0.894166 0.35177 -0.231569 0.151987" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0668441 0.0238648 0.001" pos="0.39824 -0.694843 0.729641" quat="0.66638 0.103465 -0.185687 -0.71467" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0563357 0.0204072 0.001" pos="0.328741 -0.594645 0.919279" quat="0.0393925 -0.511061 0.640203 -0.572193" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105678 0.0379593 0.001" pos="-0.0640716 -0.941657 0.787356" quat="0.702308 0.181733 0.0315949 -0.68756" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0860269 0.0277799 0.001" pos="-0.359309 -0.580564 0.747746" quat="0.107488 -0.330141 -0.403332 0.846626" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0516982 0.0183667 0.001" pos="0.382101 -0.552458 0.761919" quat="0.931149 0.0789424 0.215345 -0.283472" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.107747 0.0417475 0.001" pos="0.564198 -0.568254 0.792979" quat="0.93576 -0.00201993 -0.0602598 0.347444" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.056658 0.0239699 0.001" pos="-0.174504 -0.731756 0.852613" quat="0.410165 -0.0794477 -0.412271 0.80962" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0450379 0.0155328 0.001" pos="0.46921 -0.476489 0.780561" quat="0.445217 0.48624 0.0696118 0.74867" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0503909 0.0185685 0.001" pos="0.372258 -0.572072 0.861304" quat="0.720095 0.0287863 -0.435258 -0.539616" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0975957 0.0402545 0.001" pos="-0.40945 -0.672133 0.649062" quat="0.145752 -0.397112 -0.0179268 0.905945" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120309 0.0405519 0.001" pos="-0.333369 -0.822577 0.698389" quat="0.606737 -0.136103 0.306979 -0.720493" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0628382 0.0269441 0.001" pos="-0.278903 -0.592411 0.70413" quat="0.505239 0.0665469 0.236189 0.827357" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0529639 0.0195636 0.001" pos="-0.380135 -0.671251 0.771122" quat="0.163125 0.39644 0.239466 0.871138" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.124277 0.05 0.001" pos="-0.251294 -0.836687 0.810314" quat="0.204231 0.0470049 0.0563173 -0.97617" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0508649 0.0171588 0.001" pos="-0.356839 -0.649151 0.686412" quat="0.167148 -0.409651 0.171922 0.880165" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0863653 0.0347713 0.001" pos="0.237257 -0.498076 0.915899" quat="0.162814 0.271463 -0.139874 0.938208" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116518 0.0393662 0.001" pos="-0.0114711 -0.160144 0.603354" quat="0.764215 0.232134 0.20806 0.564624" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124706 0.05 0.001" pos="0.448298 -0.423344 0.735664" quat="0.781696 -0.066167 -0.142728 0.603492" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.11947 0.0445769 0.001" pos="0.496057 -0.720843 0.6741" quat="0.859401 -0.0989553 0.336904 -0.371662" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0545665 0.0171419 0.001" pos="0.40138 -0.61677 0.672563" quat="0.919317 0.0269086 0.186242 -0.345611" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0615228 0.019166 0.001" pos="0.00303395 -0.840497 0.81864" quat="0.99299 0.019413 -0.0138104 -0.115776" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0991739 0.0358402 0.001" pos="-0.417014 -0.643323 0.674354" quat="0.320213 -0.218452 0.131601 0.912372" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0518343 0.0199542 0.001" pos="-0.0403128 -0.79463 0.88148" quat="0.795659 0.276517 -0.271505 0.465565" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0440428 0.015752 0.001" pos="0.0752 -0.23696 0.6679" quat="0.278149 0.235161 0.256942 0.895161" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.100574 0.0352123 0.001" pos="0.576983 -0.512635 0.67116" quat="0.881088 0.319936 0.327494 -0.118631" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0867153 0.0268422 0.001" pos="-0.335143 -0.609981 0.713774" quat="0.373891 0.00235338 0.00468281 0.927458" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0836261 0.029486 0.001" pos="-0.00333658 -0.755968 0.822419" quat="0.937093 -0.0622182 -0.279398 0.199808" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0674581 0.0269449 0.001" pos="0.411901 -0.506284 0.895409" quat="0.947517 0.303405 0.0576249 0.0826849" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0488822 0.016318 0.001" pos="-0.301963 -0.68631 0.779747" quat="0.171412 -0.545084 0.128843 -0.810494" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.118011 0.0478187 0.001" pos="0.558622 -0.574867 0.66433" quat="0.941058 0.201102 0.204082 -0.179771" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0701856 0.0243016 0.001" pos="-0.0655497 -0.19305 0.584852" quat="0.494017 -0.507282 -0.22829 0.668203" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0769615 0.0281616 0.001" pos="0.565193 -0.562191 0.763075" quat="0.939496 0.170722 -0.142515 -0.260558" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0909582 0.0293388 0.001" pos="0.517687 -0.540663 0.835906" quat="0.799778 -0.233934 -0.488292 -0.259231" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.11609 0.0384529 0.001" pos="-0.0148394 -0.157003 0.665815" quat="0.808173 0.189633 -0.0751332 0.552495" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0625577 0.0272634 0.001" pos="0.381088 -0.46185 0.911026" quat="0.867841 -0.242632 -0.155953 0.404549" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.041849 0.015 0.001" pos="0.521975 -0.67161 0.753277" quat="0.917498 0.168119 0.272491 -0.235972" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.121425 0.0398735 0.001" pos="-0.393987 -0.581925 0.730014" quat="0.0317982 -0.301485 -0.445179 0.842562" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0426999 0.0155566 0.001" pos="0.188316 -0.362448 0.652845" quat="0.9459 -0.228599 0.163446 -0.162174" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.100515 0.0353799 0.001" pos="-0.083452 -0.205751 0.620122" quat="0.358137 0.091444 0.262334 0.891379" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0842505 0.0347673 0.001" pos="0.452184 -0.45888 0.717866" quat="0.790367 -0.000810074 0.0060072 0.612604" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0544749 0.0181691 0.001" pos="-0.0570391 -0.196134 0.615998" quat="0.77894 -0.0460129 0.073042 0.621129" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0534746 0.0213396 0.001" pos="-0.068709 -0.822404 0.806749" quat="0.879857 0.173013 -0.268016 -0.352258" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.102861 0.0341083 0.001" pos="-0.356678 -0.56271 0.784645" quat="0.540755 -0.102404 -0.509634 0.66134" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0501831 0.0200381 0.001" pos="-0.191348 -0.771245 0.83497" quat="0.095442 0.0164808 0.258015 0.961274" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.100014 0.0364248 0.001" pos="0.47829 -0.494306 0.822881" quat="0.63795 0.385753 -0.311118 0.589424" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.111672 0.0399179 0.001" pos="0.536115 -0.552301 0.625104" quat="0.911284 0.0346841 0.410177 0.0106337" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0967978 0.0402297 0.001" pos="0.470858 -0.405735 0.764467" quat="0.575917 0.315703 0.240883 0.714582" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.105336 0.0407666 0.001" pos="0.0386003 -0.336229 0.721134" quat="0.80355 -0.138796 -0.483579 -0.31811" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0781446 0.0345896 0.001" pos="-0.358519 -0.698993 0.669874" quat="0.20612 0.40029 -0.0730283 -0.889915" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.105589 0.0387459 0.001" pos="0.469479 -0.689289 0.782721" quat="0.789235 -0.200965 -0.19126 -0.547851" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0635896 0.0269489 0.001" pos="0.390904 -0.592661 0.843524" quat="0.79002 0.0767368 -0.220712 -0.566804" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.114943 0.0353951 0.001" pos="0.353573 -0.466325 0.942408" quat="0.494181 0.422193 -0.320687 0.688983" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.123571 0.0443625 0.001" pos="0.524793 -0.536192 0.867105" quat="0.791248 -0.0804038 -0.605717 -0.0238554" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.109806 0.0402215 0.001" pos="-0.160493 -0.323682 0.678721" quat="0.0928568 -0.314379 0.404245 -0.853891" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0725049 0.0234474 0.001" pos="-0.310119 -0.692467 0.79301" quat="0.0534124 -0.520694 0.0145611 -0.851946" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0546174 0.0224735 0.001" pos="-0.0778421 -0.76066 0.88" quat="0.912649 0.162214 -0.291764 0.235865" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.118948 0.0490861 0.001" pos="-0.347806 -0.540118 0.742159" quat="0.497845 0.175944 0.192625 0.827097" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0764667 0.0344059 0.001" pos="-0.23176 -0.553498 0.775326" quat="0.674547 0.332052 0.133892 0.645602" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0799264 0.0313595 0.001" pos="0.492083 -0.54291 0.645097" quat="0.853043 -0.253265 0.417326 0.18443" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.119002 0.0415941 0.001" pos="0.0954238 -0.311751 0.727" quat="0.913183 0.0764368 -0.37683 -0.135109" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.123578 0.0468478 0.001" pos="-0.10285 -0.657766 0.870205" quat="0.611936 0.41659 0.0482613 0.670566" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.111657 0.0413411 0.001" pos="0.370141 -0.403757 0.926662" quat="0.732562 0.337979 0.136742 0.574825" material="leaf"/>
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
    <body name="avocado" pos="0.0285246 -0.33029 0.605251" quat="0.994133 0.00167514 0.108153 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177767 0.0177767 0.0230321" pos="0 0 -0.00282363" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0152835 0.0152835 0.0221425" pos="0 0 0.00371327" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0238557 0.000282902 -0.00065755 0.0563382" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000282902 -0.00065755 0.0563382 0.00113161 -0.0026302 0.0888207" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00113161 -0.0026302 0.0888207 0.00254612 -0.00591795 0.121303" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0166121 0.033576 0.551021" xyaxes="-0.992394 -0.123104 0 -0.0180115 0.145198 0.989239" fovy="69.4"/>
  </worldbody>
</mujoco>
