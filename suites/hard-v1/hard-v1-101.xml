<mujoco model="hard-v1-101">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278141" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278141 -0.0424147 -0.459678 0.427882" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0424147 -0.459678 0.427882 -0.0597284 -0.431615 0.552193" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0597284 -0.431615 0.552193 -0.0802194 -0.432376 0.63443" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0597284 -0.431615 0.552193 -0.102318 -0.423307 0.628697" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0597284 -0.431615 0.552193 -0.0658163 -0.369922 0.627099" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0424147 -0.459678 0.427882 -0.0830144 -0.45765 0.542851" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0830144 -0.45765 0.542851 -0.134619 -0.413333 0.602335" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0830144 -0.45765 0.542851 -0.130812 -0.427088 0.5988" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0830144 -0.45765 0.542851 -0.096963 -0.408118 0.608998" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0424147 -0.459678 0.427882 -0.0625684 -0.369894 0.501784" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0625684 -0.369894 0.501784 -0.0955006 -0.328466 0.558166" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0625684 -0.369894 0.501784 -0.0373583 -0.318064 0.545648" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.278141 -0.0171483 -0.592308 0.409351" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0171483 -0.592308 0.409351 -0.0585843 -0.690547 0.410136" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0585843 -0.690547 0.410136 -0.127938 -0.736826 0.41839" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0585843 -0.690547 0.410136 -0.120588 -0.736702 0.421696" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0585843 -0.690547 0.410136 -0.107827 -0.726624 0.433902" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0171483 -0.592308 0.409351 -0.0961205 -0.597324 0.469209" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0961205 -0.597324 0.469209 -0.13262 -0.634484 0.519373" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0961205 -0.597324 0.469209 -0.169132 -0.585757 0.47539" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0961205 -0.597324 0.469209 -0.150296 -0.570672 0.502262" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.278141 0.0847901 -0.571798 0.46592" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0847901 -0.571798 0.46592 0.174109 -0.548677 0.567367" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.174109 -0.548677 0.567367 0.221251 -0.485902 0.639227" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.174109 -0.548677 0.567367 0.20046 -0.516654 0.652527" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.174109 -0.548677 0.567367 0.224037 -0.49946 0.626759" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0847901 -0.571798 0.46592 0.21264 -0.623103 0.557517" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.21264 -0.623103 0.557517 0.290475 -0.678393 0.586055" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.21264 -0.623103 0.557517 0.255594 -0.696155 0.629453" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0847901 -0.571798 0.46592 0.175717 -0.52244 0.574042" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.175717 -0.52244 0.574042 0.21268 -0.508666 0.682062" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.175717 -0.52244 0.574042 0.203705 -0.489417 0.685418" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.278141 0.0424169 -0.445985 0.447831" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0424169 -0.445985 0.447831 0.126199 -0.397617 0.554667" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.126199 -0.397617 0.554667 0.148895 -0.357521 0.632218" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.126199 -0.397617 0.554667 0.206675 -0.38167 0.617548" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0424169 -0.445985 0.447831 0.000424564 -0.37282 0.547593" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.000424564 -0.37282 0.547593 -0.0319831 -0.310255 0.588191" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.000424564 -0.37282 0.547593 -0.0551701 -0.342075 0.608881" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.000424564 -0.37282 0.547593 -0.0485523 -0.337263 0.5984" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.01 -0.5 0.278141 0.00766236 -0.350548 0.681365" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0870717 0.0366179 0.001" pos="0.231609 -0.605699 0.674792" quat="0.809373 0.00923238 -0.187818 -0.556376" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0956443 0.0412883 0.001" pos="0.146544 -0.476964 0.708478" quat="0.286679 0.36741 -0.331586 0.82029" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.109597 0.0488062 0.001" pos="-0.124898 -0.851508 0.369779" quat="0.619011 0.359199 -0.0869894 -0.69299" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0586801 0.026226 0.001" pos="-0.187753 -0.441893 0.559768" quat="0.071235 0.164359 0.128542 -0.975392" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0601417 0.0187673 0.001" pos="0.26601 -0.461958 0.659061" quat="0.954312 -0.188492 0.00599224 0.231784" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.10666 0.0431126 0.001" pos="-0.0592465 -0.228639 0.551841" quat="0.632871 -0.162008 0.0611797 0.754642" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0490028 0.0198019 0.001" pos="-0.0748283 -0.307155 0.545609" quat="0.294888 -0.0857012 0.615614 0.725752" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106123 0.0467794 0.001" pos="-0.10459 -0.298696 0.592214" quat="0.600923 0.495674 0.420384 0.465269" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0484308 0.0185753 0.001" pos="-0.0396878 -0.281613 0.535688" quat="0.479161 -0.379862 0.0678108 0.78836" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500297 0.0191157 0.001" pos="-0.163815 -0.528049 0.459584" quat="0.494385 -0.251376 0.13729 0.820698" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103835 0.0400822 0.001" pos="-0.194355 -0.665748 0.375837" quat="0.170444 -0.203706 -0.185073 0.94615" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0446174 0.0184963 0.001" pos="-0.0724621 -0.489735 0.598517" quat="0.635164 -0.24038 0.0935818 -0.728029" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.046465 0.015191 0.001" pos="0.280263 -0.738876 0.593997" quat="0.817669 -0.201594 0.418941 -0.339508" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107606 0.0421098 0.001" pos="-0.120252 -0.25341 0.554704" quat="0.423325 -0.235345 0.0359445 0.874138" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0409472 0.015 0.001" pos="0.25857 -0.523108 0.623963" quat="0.985699 0.00362311 -0.0757142 -0.150502" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0757166 0.0320849 0.001" pos="0.323067 -0.687016 0.670275" quat="0.824402 -0.000319812 -0.563038 -0.0578673" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0703527 0.0254585 0.001" pos="-0.0777195 -0.38997 0.656445" quat="0.541875 -0.141739 -0.480512 -0.674826" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.117027 0.039275 0.001" pos="-0.224142 -0.444822 0.589069" quat="0.0574878 0.129618 -0.168069 -0.975524" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.102472 0.0379397 0.001" pos="-0.0944758 -0.43343 0.661766" quat="0.511927 -0.174639 -0.252425 -0.802318" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0436496 0.0156355 0.001" pos="0.216251 -0.467511 0.628569" quat="0.780312 -0.246334 -0.0633605 0.57133" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0888971 0.0322963 0.001" pos="0.330675 -0.680627 0.680331" quat="0.827958 0.129518 -0.541838 0.0642017" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0614647 0.0206736 0.001" pos="-0.0870424 -0.679087 0.561565" quat="0.858648 -0.246483 -0.206763 -0.399023" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0808482 0.031937 0.001" pos="-0.153956 -0.756473 0.332814" quat="0.211336 0.512809 0.0681926 -0.829285" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0504026 0.0189781 0.001" pos="-0.146705 -0.47886 0.627177" quat="0.512649 -0.210899 -0.260604 -0.790442" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0764931 0.0258895 0.001" pos="-0.121691 -0.299051 0.563111" quat="0.231562 -0.287834 -0.0714849 0.92651" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111692 0.035556 0.001" pos="-0.212242 -0.664466 0.423599" quat="0.136558 -0.178668 -0.708896 0.668503" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0943126 0.039475 0.001" pos="-0.163907 -0.523767 0.39782" quat="0.534646 -0.157148 0.419166 0.716769" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0660634 0.0207587 0.001" pos="-0.106555 -0.292993 0.569871" quat="0.36508 -0.2231 0.110915 0.897018" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0566369 0.0249774 0.001" pos="-0.21024 -0.633057 0.502461" quat="0.394372 0.123927 -0.678859 -0.606847" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.103714 0.0313223 0.001" pos="-0.236503 -0.480478 0.590311" quat="0.230828 -0.0396374 0.312951 -0.92044" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0906378 0.0369628 0.001" pos="-0.226573 -0.654728 0.476714" quat="0.0513289 0.220143 -0.234236 -0.945535" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0480597 0.0202397 0.001" pos="-0.131852 -0.396291 0.637334" quat="0.295615 0.0567295 0.104032 0.94793" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.075345 0.0323759 0.001" pos="-0.0276041 -0.431184 0.651835" quat="0.869596 0.325014 -0.36324 0.078899" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.100645 0.0338327 0.001" pos="-0.1758 -0.293875 0.489291" quat="0.127269 -0.28855 -0.364488 0.876179" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0894442 0.0286264 0.001" pos="0.133622 -0.416386 0.711175" quat="0.403684 0.0391877 -0.219317 0.887358" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.114964 0.0461657 0.001" pos="-0.221088 -0.525958 0.566573" quat="0.315824 0.377875 -0.0905049 0.865607" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0419069 0.0173302 0.001" pos="-0.0633669 -0.33951 0.577637" quat="0.644692 -0.295452 -0.00404599 0.705028" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0611581 0.0265873 0.001" pos="-0.122189 -0.352222 0.621939" quat="0.574741 -0.087368 -0.143254 0.800948" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0834588 0.0369719 0.001" pos="0.292557 -0.767084 0.543349" quat="0.628174 0.340545 -0.033583 -0.698784" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0429808 0.0170188 0.001" pos="-0.134476 -0.421433 0.623476" quat="0.0927085 -0.0150919 -0.149747 0.984253" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0839857 0.0328723 0.001" pos="-0.136902 -0.342578 0.564246" quat="0.351854 -0.00384069 0.294233 0.8886" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116707 0.0371091 0.001" pos="-0.130874 -0.306376 0.559316" quat="0.654247 -0.15521 -0.031555 0.73951" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103303 0.0378716 0.001" pos="0.216878 -0.437263 0.677523" quat="0.864777 -0.239123 -0.179805 -0.403299" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106621 0.0422503 0.001" pos="0.233761 -0.67669 0.747505" quat="0.178422 0.615148 -0.0910819 0.762537" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0674777 0.0279656 0.001" pos="0.27453 -0.482879 0.639278" quat="0.938805 0.260144 0.135577 0.180525" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11345 0.05 0.001" pos="-0.113122 -0.83364 0.36797" quat="0.655038 0.165552 0.195252 -0.710911" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0862214 0.0299077 0.001" pos="-0.180033 -0.440863 0.653483" quat="0.16502 -0.242156 -0.0386041 -0.955321" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0863988 0.0369001 0.001" pos="-0.115914 -0.33387 0.547929" quat="0.582629 -0.211447 0.0504408 0.783128" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0995426 0.0371018 0.001" pos="0.0137853 -0.27653 0.687629" quat="0.643002 -0.535103 -0.511414 -0.196643" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0717753 0.0294366 0.001" pos="-0.190082 -0.472143 0.61155" quat="0.293043 -0.142553 -0.0133229 -0.945318" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0916941 0.037009 0.001" pos="-0.151043 -0.503996 0.662178" quat="0.559615 -0.223023 -0.329447 -0.727019" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0949977 0.0314667 0.001" pos="-0.19914 -0.364354 0.53295" quat="0.310311 -0.263964 0.0921047 0.908596" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0800707 0.0286965 0.001" pos="-0.113608 -0.819083 0.463275" quat="0.706923 -0.133341 -0.188281 -0.668603" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0975082 0.0305565 0.001" pos="0.186978 -0.373992 0.728052" quat="0.219813 0.603448 -0.211798 0.736664" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111995 0.048847 0.001" pos="-0.228382 -0.66495 0.532272" quat="0.110482 -0.398661 0.541243 -0.732065" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0449944 0.015 0.001" pos="-0.12003 -0.419236 0.660228" quat="0.765278 -0.189582 -0.579015 -0.207725" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107407 0.0438822 0.001" pos="-0.246185 -0.625721 0.560471" quat="0.267633 -0.328888 -0.220981 -0.878278" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0520304 0.018547 0.001" pos="0.201296 -0.393454 0.600947" quat="0.960842 -0.242664 -0.0503367 -0.123945" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0401719 0.0167651 0.001" pos="0.174739 -0.477018 0.620281" quat="0.469475 0.167185 -0.0614049 0.864796" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0828813 0.0256554 0.001" pos="-0.143222 -0.31271 0.609326" quat="0.318829 0.0542221 0.428257 0.843803" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0762717 0.0326047 0.001" pos="-0.11669 -0.302411 0.54867" quat="0.257721 -0.245582 0.184029 0.916189" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0577018 0.0214602 0.001" pos="0.156367 -0.556916 0.687339" quat="0.325205 -0.353551 -0.13133 -0.867177" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10469 0.0423614 0.001" pos="0.273415 -0.395874 0.664573" quat="0.84139 -0.297779 -0.0791594 0.443988" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.112282 0.05 0.001" pos="0.0371841 -0.378447 0.701389" quat="0.907504 0.284695 -0.303301 0.0582462" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0670698 0.0235279 0.001" pos="0.242547 -0.771206 0.598914" quat="0.646073 0.0557132 0.225275 -0.727143" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0902666 0.0380619 0.001" pos="-0.142655 -0.732754 0.482993" quat="0.578815 -0.342502 0.574543 -0.466439" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0532093 0.0215198 0.001" pos="-0.140147 -0.443313 0.642702" quat="0.260177 -0.319649 -0.0823157 -0.90739" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0954962 0.0429459 0.001" pos="0.194319 -0.40226 0.704838" quat="0.646133 0.015115 -0.145603 0.749055" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118286 0.05 0.001" pos="0.0897746 -0.516946 0.737314" quat="0.181737 -0.248205 -0.33947 -0.88889" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0916595 0.0407908 0.001" pos="0.146319 -0.428522 0.71177" quat="0.698378 -0.0139555 -0.524255 -0.487063" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0400539 0.0175045 0.001" pos="0.240409 -0.345989 0.592653" quat="0.83168 0.338655 0.369286 0.239266" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.053817 0.0175887 0.001" pos="-0.132075 -0.435304 0.667501" quat="0.589316 -0.413754 -0.410765 -0.559273" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0653376 0.0218885 0.001" pos="0.275148 -0.506386 0.624308" quat="0.974666 -0.211164 0.037941 0.0632206" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.111346 0.0341307 0.001" pos="-0.115161 -0.218514 0.545476" quat="0.434778 -0.0554525 -0.112176 0.891801" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.098283 0.0348775 0.001" pos="-0.230416 -0.386244 0.548277" quat="0.187936 -0.204597 0.264028 0.923639" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110354 0.0444193 0.001" pos="0.253543 -0.584828 0.69723" quat="0.794629 -0.259617 -0.332602 -0.436508" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.103107 0.042984 0.001" pos="-0.15352 -0.27393 0.476715" quat="0.410145 -0.138487 0.270828 0.859799" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.124578 0.05 0.001" pos="-0.115769 -0.289383 0.488117" quat="0.113964 -0.349443 -0.282829 0.885951" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0560256 0.0244382 0.001" pos="-0.0757761 -0.667871 0.527053" quat="0.866221 -0.187703 -0.149243 -0.438355" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0510423 0.0179196 0.001" pos="-0.148798 -0.36712 0.577778" quat="0.554607 -0.23715 -0.0533273 0.795819" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0570621 0.0249943 0.001" pos="-0.0249391 -0.283881 0.630632" quat="0.801929 0.153536 -0.140207 0.560071" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0462106 0.015 0.001" pos="-0.0785986 -0.352331 0.591754" quat="0.803749 -0.0632254 0.129844 0.577175" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0658369 0.0209165 0.001" pos="-0.168622 -0.486345 0.635665" quat="0.491613 -0.0941906 -0.349144 -0.792176" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119313 0.0399265 0.001" pos="0.207914 -0.451555 0.702653" quat="0.765575 -0.377848 -0.135229 -0.502831" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0818918 0.0303724 0.001" pos="-0.159449 -0.499081 0.650232" quat="0.469228 -0.309435 -0.116163 -0.81889" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0835639 0.0346221 0.001" pos="-0.107067 -0.341825 0.61521" quat="0.562727 0.0369265 -0.0994535 0.819807" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.107831 0.0427007 0.001" pos="-0.132279 -0.816148 0.331428" quat="0.277221 0.59846 -0.230639 -0.715401" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0721763 0.0248171 0.001" pos="0.275045 -0.447416 0.578911" quat="0.852785 -0.255559 0.199035 0.409673" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.104514 0.0396412 0.001" pos="-0.133862 -0.304371 0.562536" quat="0.587627 0.0180164 0.3531 0.727799" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0896204 0.040311 0.001" pos="-0.0834404 -0.255884 0.4825" quat="0.395438 -0.440368 -0.353716 0.724286" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0969416 0.040351 0.001" pos="0.147048 -0.586486 0.690578" quat="0.424286 -0.372562 -0.00382068 -0.825327" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.075434 0.0304983 0.001" pos="0.26079 -0.326431 0.572734" quat="0.738225 -0.520021 0.0160435 0.429353" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0680441 0.0289157 0.001" pos="-0.130571 -0.756148 0.36467" quat="0.403757 0.332782 0.255592 -0.812963" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104222 0.036552 0.001" pos="-0.221192 -0.654332 0.535558" quat="0.365223 -0.173145 -0.0144219 -0.914563" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114122 0.0447935 0.001" pos="-0.211166 -0.427502 0.501977" quat="0.0588476 -0.229392 -0.0643431 0.969421" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0745778 0.025118 0.001" pos="-0.120848 -0.801408 0.363223" quat="0.656704 0.197946 0.287514 -0.668501" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.056342 0.0214266 0.001" pos="-0.110588 -0.791088 0.403464" quat="0.685459 0.103903 0.206551 -0.690426" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0654914 0.027822 0.001" pos="-0.14241 -0.277769 0.518493" quat="0.424465 -0.139706 0.263221 0.855001" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0940979 0.0322541 0.001" pos="-0.207593 -0.463004 0.544062" quat="0.0574333 0.134689 -0.382179 -0.912414" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0513814 0.0160249 0.001" pos="-0.05231 -0.2836 0.549536" quat="0.858118 -0.136097 -0.140087 0.474855" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0666634 0.0250412 0.001" pos="-0.16525 -0.364406 0.568858" quat="0.214178 -0.0644709 -0.201805 -0.953544" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0612461 0.021466 0.001" pos="0.138944 -0.484803 0.684384" quat="0.162414 0.264988 0.221719 0.924253" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.109221 0.0335512 0.001" pos="-0.102641 -0.294976 0.596956" quat="0.784694 -0.0440872 -0.0233257 0.617873" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0559371 0.0220126 0.001" pos="0.216818 -0.526996 0.686753" quat="0.68179 -0.173184 -0.605411 -0.372353" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0851055 0.0325702 0.001" pos="-0.144098 -0.564481 0.597143" quat="0.549554 0.436309 -0.510992 0.4965" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.059552 0.0241293 0.001" pos="-0.123609 -0.768359 0.359499" quat="0.519084 0.348191 0.283873 -0.727139" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0917747 -0.313012 0.3" quat="0.932679 0 0 -0.360707" material="board"/>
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
    <geom name="spare_167" type="sphere" size="0.001" pos="217 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0182253 -0.353012 0.604092" quat="0.99948 0.005127 0.0318196 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019643 0.019643 0.0225014" pos="0 0 -0.00288791" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167736 0.0167736 0.0215915" pos="0 0 0.00379781" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233893 -0.00171731 0.000361324 0.0410645" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00171731 0.000361324 0.0410645 -0.00686924 0.00144529 0.0587397" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00686924 0.00144529 0.0587397 -0.0154558 0.00325191 0.0764149" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0156937 0.014218 0.623281" xyaxes="-0.999976 -0.00689374 0 0.000359708 -0.0521777 0.998638" fovy="69.4"/>
  </worldbody>
</mujoco>
