<mujoco model="hard-v2-205">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29419" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29419 -0.0860028 -0.590411 0.487356" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0860028 -0.590411 0.487356 -0.181421 -0.702161 0.53985" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.181421 -0.702161 0.53985 -0.281656 -0.726155 0.566012" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.181421 -0.702161 0.53985 -0.253963 -0.75307 0.612435" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.181421 -0.702161 0.53985 -0.217582 -0.78456 0.582369" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0860028 -0.590411 0.487356 -0.196871 -0.564265 0.591145" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.196871 -0.564265 0.591145 -0.26597 -0.598005 0.651484" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.196871 -0.564265 0.591145 -0.249957 -0.501406 0.654004" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0860028 -0.590411 0.487356 -0.238938 -0.586117 0.586705" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.238938 -0.586117 0.586705 -0.35659 -0.631498 0.648457" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.238938 -0.586117 0.586705 -0.356591 -0.595147 0.601578" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.238938 -0.586117 0.586705 -0.350094 -0.523001 0.63679" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.29419 0.072642 -0.582611 0.45329" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.072642 -0.582611 0.45329 0.188948 -0.66741 0.494785" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.188948 -0.66741 0.494785 0.26092 -0.696881 0.55773" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.188948 -0.66741 0.494785 0.276197 -0.686552 0.514887" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.188948 -0.66741 0.494785 0.285775 -0.687052 0.485796" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.072642 -0.582611 0.45329 0.184775 -0.567197 0.52893" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.184775 -0.567197 0.52893 0.268365 -0.59926 0.580912" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.184775 -0.567197 0.52893 0.264971 -0.590747 0.55386" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.184775 -0.567197 0.52893 0.261562 -0.507757 0.5632" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.29419 0.086154 -0.444637 0.483365" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.086154 -0.444637 0.483365 0.0878022 -0.362736 0.595175" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0878022 -0.362736 0.595175 0.0847918 -0.286216 0.644442" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0878022 -0.362736 0.595175 0.0625871 -0.341271 0.690441" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0878022 -0.362736 0.595175 0.0532216 -0.302596 0.679932" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.086154 -0.444637 0.483365 0.158055 -0.355981 0.551853" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.158055 -0.355981 0.551853 0.197525 -0.331763 0.622286" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.158055 -0.355981 0.551853 0.231359 -0.303302 0.586365" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.086154 -0.444637 0.483365 0.0944314 -0.392446 0.599721" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0944314 -0.392446 0.599721 0.0843147 -0.326947 0.659659" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0944314 -0.392446 0.599721 0.0801579 -0.376723 0.677595" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0944314 -0.392446 0.599721 0.120776 -0.395683 0.685197" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.29419 -0.0583904 -0.382542 0.552137" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0583904 -0.382542 0.552137 -0.128312 -0.342607 0.748147" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.128312 -0.342607 0.748147 -0.127595 -0.313432 0.837822" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.128312 -0.342607 0.748147 -0.215355 -0.34252 0.84366" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.128312 -0.342607 0.748147 -0.185932 -0.354116 0.866339" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0583904 -0.382542 0.552137 -0.126588 -0.237056 0.670366" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0583904 -0.382542 0.552137 -0.0462171 -0.218897 0.653809" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.0633842 -0.341949 0.68743 -0.00422686 -0.34693 0.670656" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121095 0.0469585 0.001" pos="0.201025 -0.288228 0.6906" quat="0.877129 0.186649 0.0365656 0.440987" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0933652 0.0338211 0.001" pos="-0.187373 -0.202526 0.594159" quat="0.347138 -0.221815 0.195362 0.890015" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.120428 0.0427433 0.001" pos="0.266377 -0.440375 0.644848" quat="0.734373 0.501583 -0.378175 -0.257088" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0455157 0.0193333 0.001" pos="0.289007 -0.526997 0.607852" quat="0.867957 -0.177302 -0.410906 -0.215338" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.050301 0.0225616 0.001" pos="0.234636 -0.575484 0.598023" quat="0.821281 -0.0755259 -0.56263 -0.0569255" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0986193 0.0350668 0.001" pos="0.301486 -0.662647 0.385393" quat="0.819021 0.152556 0.553103 -0.00283795" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0816372 0.0277947 0.001" pos="-0.0360627 -0.295412 0.831866" quat="0.987167 -0.00522465 -0.0886264 0.132738" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123135 0.0437208 0.001" pos="-0.0551075 -0.360033 0.895979" quat="0.892098 0.245625 -0.375512 0.0531067" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107024 0.0369714 0.001" pos="-0.197593 -0.335242 0.669662" quat="0.00743384 -0.268789 0.387059 -0.881977" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11472 0.0473069 0.001" pos="-0.280873 -0.808855 0.500938" quat="0.467394 0.128386 0.35444 -0.799645" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.111469 0.0353299 0.001" pos="0.23497 -0.393763 0.611081" quat="0.392976 0.490347 0.371259 0.683591" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0792613 0.0337828 0.001" pos="-0.281912 -0.330816 0.782944" quat="0.106579 -0.213638 0.184597 0.953375" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0879909 0.0297667 0.001" pos="-0.289724 -0.439457 0.586334" quat="0.437137 -0.288941 0.105196 0.845197" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110911 0.045623 0.001" pos="0.175801 -0.210615 0.62119" quat="0.652175 -0.102307 -0.168528 0.731984" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110157 0.0477881 0.001" pos="-0.200108 -0.467351 0.818473" quat="0.53389 0.23365 -0.359368 -0.728851" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0800392 0.0271493 0.001" pos="-0.394258 -0.551504 0.531561" quat="0.150153 -0.461338 -0.210408 0.848734" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.104639 0.0346881 0.001" pos="0.275498 -0.703771 0.547473" quat="0.750987 -0.195095 0.169375 -0.607675" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124782 0.0415612 0.001" pos="-0.242331 -0.727756 0.638472" quat="0.707768 0.104944 -0.125718 -0.687202" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123686 0.0461173 0.001" pos="0.0810905 -0.220401 0.642378" quat="0.978945 -0.112732 -0.0782362 0.151122" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0451057 0.0192446 0.001" pos="-0.231313 -0.770336 0.665365" quat="0.738029 -0.379117 -0.39294 -0.39646" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.110156 0.0486101 0.001" pos="-0.0192117 -0.265717 0.809282" quat="0.916138 0.308182 0.033609 0.254137" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0700937 0.0266835 0.001" pos="0.141263 -0.298462 0.676753" quat="0.328786 0.247619 -0.335111 0.847517" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0621101 0.0212372 0.001" pos="-0.0685279 -0.193463 0.668865" quat="0.83602 0.373578 0.106089 0.387628" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108911 0.0443165 0.001" pos="0.125641 -0.206106 0.672946" quat="0.854047 -0.217504 -0.127416 0.45504" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0423738 0.015 0.001" pos="-0.381664 -0.646742 0.602608" quat="0.528321 -0.048638 0.0608461 -0.845463" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0809513 0.0329482 0.001" pos="-0.241211 -0.432173 0.858713" quat="0.389648 0.245191 -0.397497 -0.793758" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0726891 0.0301428 0.001" pos="0.0608998 -0.451649 0.705236" quat="0.401469 -0.178881 -0.171241 -0.88176" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0660492 0.020377 0.001" pos="-0.337803 -0.523509 0.593962" quat="0.435332 -0.161486 -0.315325 0.827634" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0544063 0.0244824 0.001" pos="-0.311541 -0.577709 0.607987" quat="0.177486 -0.158443 0.415407 0.87797" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0456499 0.0196082 0.001" pos="-0.287563 -0.531421 0.688628" quat="0.178294 -0.378936 0.189551 -0.888082" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0406435 0.015 0.001" pos="0.277958 -0.726808 0.502806" quat="0.767801 -0.388869 0.0921563 -0.500769" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101443 0.0326024 0.001" pos="-0.44037 -0.570303 0.603903" quat="0.29318 -0.119408 0.203519 0.926481" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.121784 0.0460515 0.001" pos="0.00598463 -0.217044 0.681852" quat="0.530391 0.108541 0.224979 0.810117" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.046878 0.0196275 0.001" pos="0.274958 -0.541227 0.572073" quat="0.908166 -0.0628721 -0.136998 0.390528" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0807711 0.0270257 0.001" pos="-0.298725 -0.693113 0.672215" quat="0.437018 0.274453 -0.18957 0.835317" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0993868 0.0308183 0.001" pos="0.213433 -0.621754 0.659452" quat="0.621499 -0.268483 -0.530677 -0.509939" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.085356 0.0302118 0.001" pos="-0.0306812 -0.312223 0.835099" quat="0.964975 0.229588 -0.102792 0.0744789" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106357 0.0439061 0.001" pos="-0.227553 -0.675539 0.736573" quat="0.589484 -0.557486 -0.0434011 -0.582953" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0471854 0.0182394 0.001" pos="0.260709 -0.661373 0.435966" quat="0.748148 -0.382362 0.397639 0.368723" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0695214 0.0253134 0.001" pos="0.0737992 -0.255811 0.61524" quat="0.646475 -0.140941 0.25254 0.705996" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0475461 0.0207375 0.001" pos="0.0235459 -0.292737 0.684756" quat="0.309987 -0.303 -0.550663 0.713351" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104777 0.036749 0.001" pos="-0.196576 -0.29139 0.735761" quat="0.161121 -0.374073 -0.0261038 -0.912923" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0607783 0.0200684 0.001" pos="-0.269532 -0.766462 0.612157" quat="0.512558 -0.317254 -0.231766 -0.763491" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120937 0.043604 0.001" pos="0.331761 -0.77776 0.546227" quat="0.82066 -0.325988 -0.0742685 -0.463392" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0853887 0.02879 0.001" pos="0.300492 -0.766655 0.467384" quat="0.784917 0.244448 0.111445 -0.558328" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124846 0.0413906 0.001" pos="-0.359652 -0.423593 0.549877" quat="0.586932 -0.198631 0.210703 0.756083" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110799 0.0361652 0.001" pos="-0.00838313 -0.281639 0.853598" quat="0.964425 0.209494 -0.056288 0.151092" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101764 0.0447349 0.001" pos="-0.166645 -0.312881 0.729622" quat="0.0641234 -0.487085 0.172727 -0.853699" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121882 0.05 0.001" pos="0.00821687 -0.456105 0.741368" quat="0.308648 0.45402 -0.822376 -0.149333" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.119099 0.05 0.001" pos="-0.263312 -0.781021 0.704705" quat="0.142303 -0.54801 -0.194931 -0.800898" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109032 0.0486151 0.001" pos="0.258857 -0.68023 0.483103" quat="0.778513 0.233761 0.121304 -0.569701" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0806537 0.0300185 0.001" pos="-0.203162 -0.268411 0.902895" quat="0.750465 -0.0232657 -0.42818 0.502914" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0549188 0.017945 0.001" pos="0.0678581 -0.333449 0.739925" quat="0.771899 0.0591256 -0.590277 -0.228581" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0896997 0.0391345 0.001" pos="0.32382 -0.605624 0.473219" quat="0.846631 0.354976 0.225379 0.326209" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.123787 0.0382853 0.001" pos="0.0643355 -0.149016 0.611031" quat="0.926479 -0.201824 0.0928038 0.303795" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0981207 0.0405617 0.001" pos="-0.268184 -0.84108 0.501078" quat="0.268189 0.44055 -0.102701 -0.850554" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0664259 0.0236743 0.001" pos="-0.210512 -0.520312 0.711123" quat="0.790202 0.0820986 -0.601758 0.0820193" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112999 0.0416562 0.001" pos="-0.159447 -0.17108 0.689534" quat="0.227158 0.0780484 -0.296784 0.924244" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.065617 0.0245281 0.001" pos="-0.41339 -0.534224 0.588141" quat="0.0992945 0.312358 0.0765078 -0.941658" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0646438 0.0288152 0.001" pos="0.320619 -0.605574 0.524285" quat="0.934827 0.00302003 0.349575 -0.0623483" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107682 0.0375912 0.001" pos="0.0597331 -0.2006 0.71289" quat="0.961572 -0.0847824 -0.255267 0.0550431" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.086333 0.031389 0.001" pos="0.152792 -0.226689 0.603816" quat="0.912966 0.0279265 0.208015 0.349919" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109028 0.0412154 0.001" pos="-0.147244 -0.138191 0.59838" quat="0.547567 -0.341905 0.0543186 0.761788" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0572988 0.0247384 0.001" pos="0.124658 -0.32596 0.685215" quat="0.738958 0.147611 -0.0492316 0.655537" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0637037 0.0227846 0.001" pos="0.311927 -0.532792 0.545653" quat="0.792193 -0.475154 -0.163497 0.346306" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0904238 0.034989 0.001" pos="-0.361771 -0.655321 0.751024" quat="0.549719 -0.416216 -0.463548 -0.556504" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107437 0.046124 0.001" pos="-0.16415 -0.82106 0.628408" quat="0.835137 -0.0446018 -0.252603 -0.486569" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.123492 0.0494097 0.001" pos="-0.0369526 -0.260295 0.705157" quat="0.0943033 0.227091 0.00960138 0.969249" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111984 0.0355918 0.001" pos="-0.0857181 -0.223051 0.770174" quat="-0.153939 0.568214 0.23077 0.774714" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0891069 0.0363026 0.001" pos="0.0434203 -0.465582 0.717503" quat="0.510581 -0.250729 0.0282532 -0.821975" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.118954 0.05 0.001" pos="0.319261 -0.498651 0.61136" quat="0.892468 -0.0687163 -0.300202 0.329631" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0600095 0.0243705 0.001" pos="0.01585 -0.256696 0.64586" quat="0.195319 -0.0479264 -0.278812 0.939051" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100734 0.032786 0.001" pos="-0.289635 -0.509666 0.707039" quat="0.548413 0.10565 -0.438711 0.703999" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117971 0.05 0.001" pos="-0.166454 -0.217132 0.791233" quat="0.624313 0.0318189 -0.160465 0.763853" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.124892 0.05 0.001" pos="-0.285213 -0.842116 0.480383" quat="0.357143 0.329211 0.153921 -0.860452" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.117766 0.05 0.001" pos="0.358651 -0.596458 0.469886" quat="0.881946 -0.236407 0.0788587 0.40008" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115162 0.0350923 0.001" pos="0.00311869 -0.198929 0.622249" quat="0.548157 -0.00764721 0.362405 0.753743" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11966 0.0407171 0.001" pos="-0.142148 -0.275287 0.791867" quat="0.498488 -0.418447 -0.467962 -0.597848" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0498045 0.0151247 0.001" pos="0.108391 -0.33392 0.682468" quat="0.676577 -0.0709605 -0.317947 0.660393" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0606101 0.0222017 0.001" pos="0.211755 -0.267042 0.591688" quat="0.787617 -0.189267 -0.0244912 0.585864" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0629537 0.0262236 0.001" pos="-0.0932072 -0.167996 0.620224" quat="0.419249 -0.155218 0.163086 0.879511" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0605797 0.0214813 0.001" pos="0.251187 -0.558791 0.604743" quat="0.856336 0.154322 -0.492699 -0.0109928" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.109601 0.0383077 0.001" pos="-0.043506 -0.276956 0.678897" quat="0.218684 -0.16262 -0.428708 0.86136" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0529818 0.0191348 0.001" pos="-0.377986 -0.653474 0.583728" quat="0.411026 0.338937 -0.338323 -0.775704" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0584504 0.0223236 0.001" pos="-0.339685 -0.681115 0.690207" quat="0.723271 -0.0250201 -0.440856 -0.530941" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.041762 0.0166499 0.001" pos="0.0862456 -0.290708 0.700716" quat="0.730336 0.418342 0.169719 0.512635" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0857384 0.0369274 0.001" pos="0.312771 -0.732901 0.437351" quat="0.83116 0.194966 0.362116 -0.37421" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0456656 0.015 0.001" pos="-0.240151 -0.329119 0.857597" quat="0.18405 -0.119702 -0.272718 0.936708" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0841199 0.0288072 0.001" pos="-0.171336 -0.298365 0.913403" quat="0.701527 0.412878 -0.302708 0.495741" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0487004 0.0195309 0.001" pos="-0.203874 -0.415107 0.870346" quat="0.595616 -0.066422 0.0363691 -0.799691" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.091128 0.0395391 0.001" pos="-0.352828 -0.540109 0.519528" quat="0.142383 -0.462735 -0.255914 0.836727" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122723 0.0405968 0.001" pos="-0.332097 -0.689408 0.453461" quat="0.133399 -0.407691 0.0459704 0.902152" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0738506 0.03239 0.001" pos="-0.241982 -0.694118 0.664446" quat="0.560661 0.329962 -0.399156 0.64611" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0692265 0.0234263 0.001" pos="-0.330254 -0.702202 0.656896" quat="0.686441 -0.157191 -0.0332419 -0.709214" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0748625 0.0290313 0.001" pos="0.166421 -0.267415 0.658802" quat="0.973339 -0.0635711 -0.139664 0.170482" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0679265 0.0274797 0.001" pos="-0.341608 -0.44986 0.674938" quat="0.720424 -0.179313 -0.444115 0.501596" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.098936 0.0418211 0.001" pos="0.0775821 -0.206335 0.632688" quat="0.726527 -0.219023 -0.015807 0.651104" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0426959 0.015 0.001" pos="-0.302809 -0.762711 0.583282" quat="0.165417 0.222098 0.302976 -0.911875" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123634 0.05 0.001" pos="0.353366 -0.626632 0.422712" quat="0.682891 0.59583 0.418072 -0.0621405" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0927641 0.0354668 0.001" pos="-0.418075 -0.59067 0.610208" quat="0.260962 0.0764029 -0.000168296 -0.962321" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.113184 0.0381998 0.001" pos="0.325183 -0.654587 0.460424" quat="0.816138 0.262264 0.315897 -0.406628" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0572962 0.0204781 0.001" pos="-0.177079 -0.423065 0.866152" quat="0.591363 -0.396527 0.253083 -0.654985" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0708681 0.0272918 0.001" pos="0.288843 -0.703844 0.408883" quat="0.601192 0.537751 0.322151 -0.495592" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0687755 0.0256544 0.001" pos="0.308232 -0.739118 0.424127" quat="0.743649 0.284637 0.292188 -0.529711" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0504967 0.0158223 0.001" pos="-0.0953226 -0.185892 0.632295" quat="0.331695 -0.139485 -0.00667393 0.932994" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0698819 0.0293852 0.001" pos="-0.197226 -0.686854 0.636792" quat="0.605122 0.370586 -0.453848 0.538995" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0856714 0.0318632 0.001" pos="-0.0303307 -0.143523 0.588993" quat="0.760818 0.00767565 0.428043 0.487727" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0876793 0.03685 0.001" pos="-0.286909 -0.688038 0.679709" quat="0.4972 0.254245 -0.324205 0.763572" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.105101 0.0344816 0.001" pos="-0.409144 -0.520998 0.539546" quat="0.104752 -0.388386 0.0892657 0.911162" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0937789 0.0409101 0.001" pos="-0.153196 -0.844746 0.532297" quat="0.858904 -0.0143701 0.196433 -0.472749" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0445744 0.0186388 0.001" pos="-0.311594 -0.615398 0.617351" quat="0.187202 0.286432 0.100914 -0.934199" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0895201 0.039073 0.001" pos="-0.00919818 -0.242012 0.627384" quat="0.422146 -0.0217193 0.42231 0.801857" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116756 0.0393781 0.001" pos="0.0344614 -0.313344 0.750308" quat="0.160227 -0.528908 -0.221116 -0.803549" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0866535 0.0363517 0.001" pos="-0.110785 -0.22544 0.720388" quat="0.00154583 0.435327 0.142138 0.88898" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.1198 0.05 0.001" pos="0.0132687 -0.423218 0.706461" quat="0.382934 -0.32993 -0.13984 -0.851441" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108261 0.041268 0.001" pos="0.208033 -0.212891 0.602889" quat="0.749613 0.0155222 0.0720789 0.657757" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.106633 0.0442684 0.001" pos="-0.192353 -0.684878 0.654723" quat="0.777285 -0.057007 -0.192697 -0.596193" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0726183 0.0323573 0.001" pos="0.26312 -0.429653 0.523523" quat="0.711162 -0.0560661 0.267303 0.647808" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0822039 0.0251096 0.001" pos="0.300898 -0.721935 0.401555" quat="0.799819 -0.0436208 0.560631 -0.209954" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0716174 0.0240891 0.001" pos="0.329934 -0.562544 0.538321" quat="0.772275 0.561104 0.29625 0.0314631" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.124543 0.0379332 0.001" pos="0.116273 -0.261577 0.697839" quat="0.696972 0.1747 -0.0419207 0.694228" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.073928 0.0322058 0.001" pos="-0.0420315 -0.237947 0.677634" quat="0.826265 0.416833 -0.117308 0.360243" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0883577 0.031556 0.001" pos="0.304795 -0.522652 0.627346" quat="0.848831 0.156431 -0.232373 0.448351" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0436232 0.0152651 0.001" pos="0.263963 -0.316749 0.544299" quat="0.885862 0.334558 0.288303 -0.142129" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0778584 0.033319 0.001" pos="-0.0101616 -0.373203 0.670413" quat="0.0174186 0.0378189 0.434534 0.899692" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0578621 0.0228295 0.001" pos="-0.32799 -0.550228 0.625931" quat="0.312735 0.26693 0.33356 0.848341" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.119188 0.0393752 0.001" pos="-0.412537 -0.483679 0.607437" quat="0.453188 0.0968928 0.118181 0.878217" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0683039 0.0260926 0.001" pos="-0.26869 -0.795191 0.523857" quat="0.265446 0.257698 0.190551 -0.909297" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.111066 0.0457461 0.001" pos="-0.361548 -0.518401 0.648954" quat="0.326556 -0.0116252 -0.0407171 0.944229" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0433529 0.015 0.001" pos="-0.338409 -0.59972 0.578869" quat="-0.0171979 -0.338281 -0.234316 0.911245" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0938332 0.0288625 0.001" pos="-0.185421 -0.292438 0.566329" quat="0.181126 -0.116925 0.281473 0.935037" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.047499 0.015 0.001" pos="-0.244634 -0.60199 0.706175" quat="0.782406 -0.0863222 -0.600907 -0.138923" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0590046 0.0210128 0.001" pos="-0.066082 -0.215626 0.692788" quat="0.779482 0.500102 -0.0702022 0.370644" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.08855 0.0376686 0.001" pos="0.0595689 -0.474516 0.692056" quat="0.447385 -0.237625 0.00562179 -0.862177" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0664964 0.0270525 0.001" pos="-0.244648 -0.552005 0.70325" quat="0.440965 0.528092 -0.194915 0.699054" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0618569 0.0203639 0.001" pos="-0.238395 -0.651395 0.695536" quat="0.715689 -0.37305 -0.135009 -0.5748" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0536171 0.0211286 0.001" pos="-0.301257 -0.765836 0.517751" quat="0.52714 0.0967472 0.508858 -0.673667" material="leaf"/>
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
    <body name="avocado" pos="-0.023401 -0.343611 0.564238" quat="0.999873 -0.00137941 0.0158949 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179847 0.0179847 0.023356" pos="0 0 -0.0072973" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0124863 0.0124863 0.0210569" pos="0 0 0.00959645" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286533 0.00175355 -0.000401469 0.0547569" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00175355 -0.000401469 0.0547569 0.00701422 -0.00160587 0.0808605" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00701422 -0.00160587 0.0808605 0.015782 -0.00361322 0.106964" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0516788 0.0236485 0.61928" xyaxes="-0.996593 -0.0824742 0 0.00544063 -0.065743 0.997822" fovy="69.4"/>
  </worldbody>
</mujoco>
