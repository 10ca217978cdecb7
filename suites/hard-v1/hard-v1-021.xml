<mujoco model="hard-v1-021">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.256362" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.256362 -0.112905 -0.479213 0.46314" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.112905 -0.479213 0.46314 -0.152407 -0.447917 0.64735" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.152407 -0.447917 0.64735 -0.20822 -0.457645 0.780291" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.152407 -0.447917 0.64735 -0.14743 -0.438596 0.79841" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.112905 -0.479213 0.46314 -0.189086 -0.376045 0.552656" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.189086 -0.376045 0.552656 -0.264561 -0.327163 0.59506" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.189086 -0.376045 0.552656 -0.203974 -0.3106 0.573193" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.189086 -0.376045 0.552656 -0.197673 -0.310928 0.587914" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.112905 -0.479213 0.46314 -0.162898 -0.376572 0.576855" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.162898 -0.376572 0.576855 -0.192134 -0.339301 0.685732" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.162898 -0.376572 0.576855 -0.190387 -0.352172 0.684267" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.162898 -0.376572 0.576855 -0.20942 -0.314323 0.596277" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.256362 0.0140814 -0.63185 0.510148" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0140814 -0.63185 0.510148 0.0155855 -0.582015 0.674982" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0155855 -0.582015 0.674982 0.045192 -0.5212 0.786252" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0155855 -0.582015 0.674982 0.061314 -0.578254 0.779224" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0155855 -0.582015 0.674982 -0.00199498 -0.511418 0.782718" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0140814 -0.63185 0.510148 0.0927066 -0.736201 0.663892" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0927066 -0.736201 0.663892 0.194062 -0.822958 0.754339" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0927066 -0.736201 0.663892 0.117654 -0.771244 0.817457" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0927066 -0.736201 0.663892 0.160672 -0.810407 0.732657" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.256362 0.0814493 -0.483553 0.411005" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0814493 -0.483553 0.411005 0.0660456 -0.426707 0.532709" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0660456 -0.426707 0.532709 0.0286059 -0.373629 0.591321" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0660456 -0.426707 0.532709 0.0550674 -0.414351 0.612622" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0814493 -0.483553 0.411005 0.183533 -0.427749 0.467647" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.183533 -0.427749 0.467647 0.217515 -0.354833 0.51144" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.183533 -0.427749 0.467647 0.217234 -0.360492 0.507715" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0814493 -0.483553 0.411005 0.175887 -0.419566 0.480738" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.175887 -0.419566 0.480738 0.216858 -0.371585 0.555954" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.175887 -0.419566 0.480738 0.268002 -0.384637 0.500922" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.151899 -0.446967 0.662754 -0.0132324 -0.347644 0.652057" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.091969 0.0413472 0.001" pos="0.215769 -0.815595 0.641319" quat="0.881682 0.276412 0.254268 -0.285624" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0610793 0.0234289 0.001" pos="-0.156205 -0.269633 0.615946" quat="0.868089 0.24569 -0.218403 0.371964" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113571 0.043451 0.001" pos="-0.103756 -0.448623 0.685183" quat="0.834382 -0.259128 -0.212915 -0.437409" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0754947 0.0239392 0.001" pos="0.146898 -0.312331 0.521712" quat="0.398965 0.0541884 -0.18951 0.895531" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.117111 0.0486033 0.001" pos="0.0911273 -0.528583 0.664579" quat="0.751763 -0.260958 -0.0846824 -0.599652" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0442462 0.018749 0.001" pos="0.0640557 -0.36193 0.576654" quat="0.715256 0.125994 0.0526459 0.685392" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121168 0.038728 0.001" pos="-0.0752851 -0.37326 0.512601" quat="0.140918 -0.151098 0.177007 0.962279" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0565696 0.0194282 0.001" pos="-0.142072 -0.303292 0.696339" quat="0.831695 0.36213 0.0127947 0.420692" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0811882 0.0276908 0.001" pos="-0.117524 -0.271265 0.623343" quat="0.875818 0.386739 -0.0889783 0.274699" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0791525 0.0327447 0.001" pos="0.1774 -0.698638 0.752988" quat="0.875681 -0.357247 -0.240519 0.21842" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0890066 0.0356454 0.001" pos="-0.0328471 -0.55018 0.840011" quat="0.0484989 -0.380153 0.130777 -0.914346" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117996 0.05 0.001" pos="-0.322319 -0.40602 0.747531" quat="0.186808 -0.0670373 -0.094383 0.975551" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.079711 0.0332778 0.001" pos="-0.213597 -0.366974 0.787184" quat="0.65031 0.0185522 -0.212309 0.729162" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0446958 0.0181342 0.001" pos="-0.14554 -0.297743 0.599381" quat="0.78983 -0.546431 -0.261659 0.095476" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0516599 0.0170203 0.001" pos="0.0647965 -0.522268 0.764648" quat="0.878098 0.42251 -0.110381 0.195565" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113739 0.0342905 0.001" pos="0.135163 -0.919137 0.710766" quat="0.630891 -0.0868353 0.181388 -0.749356" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0412291 0.0150004 0.001" pos="0.128746 -0.83202 0.768116" quat="0.358717 -0.371571 -0.148195 -0.843383" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0783951 0.0326367 0.001" pos="0.302325 -0.400277 0.548299" quat="0.938357 0.3231 -0.0486789 -0.112798" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0652535 0.0284387 0.001" pos="-0.138158 -0.391158 0.731095" quat="0.908212 0.0234893 -0.327936 -0.258954" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0532271 0.0201888 0.001" pos="-0.197506 -0.399046 0.71181" quat="0.658999 0.0336489 -0.462756 -0.591984" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0445988 0.0175216 0.001" pos="0.209911 -0.871144 0.72305" quat="0.716002 0.346843 0.075416 -0.601127" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0578596 0.025931 0.001" pos="0.0796879 -0.72235 0.855882" quat="0.480541 0.0923843 -0.39972 0.775093" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0710906 0.0270622 0.001" pos="-0.14274 -0.494471 0.814628" quat="0.892419 0.21376 -0.363724 -0.16" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115864 0.0492599 0.001" pos="0.213638 -0.43974 0.667622" quat="0.605512 -0.347921 -0.343963 -0.62769" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0697382 0.0220324 0.001" pos="-0.0153414 -0.456672 0.611884" quat="0.151082 -0.216769 0.501131 -0.824047" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0417968 0.0184594 0.001" pos="0.227082 -0.36601 0.48387" quat="0.900417 -0.105141 0.188003 0.377954" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0698451 0.0295191 0.001" pos="0.216421 -0.766764 0.772725" quat="0.90188 0.212693 -0.224428 0.301671" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0958729 0.0346355 0.001" pos="-0.105381 -0.509501 0.757153" quat="0.103458 0.0126583 -0.121161 0.987145" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.103502 0.0350246 0.001" pos="-0.109319 -0.406897 0.806486" quat="0.875888 0.25033 -0.27652 0.306092" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.12148 0.0388432 0.001" pos="-0.187833 -0.203177 0.67687" quat="0.656994 -0.290026 -0.239074 0.653519" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0879326 0.0317959 0.001" pos="-0.100166 -0.307218 0.701749" quat="0.933889 0.205263 -0.158661 0.246058" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0843035 0.035869 0.001" pos="0.289155 -0.345887 0.448431" quat="0.948457 -0.0686695 0.248534 0.18424" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0750631 0.0294249 0.001" pos="0.0729598 -0.848383 0.830234" quat="0.500822 0.0323658 -0.196076 -0.842427" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124842 0.05 0.001" pos="-0.151739 -0.198663 0.557702" quat="0.746536 0.349872 0.37044 0.427841" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0987814 0.0329074 0.001" pos="-0.29948 -0.319074 0.604988" quat="0.12518 0.136582 -0.137936 0.972959" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0675164 0.0221238 0.001" pos="-0.22554 -0.255235 0.533779" quat="0.535434 -0.210834 0.315537 0.754517" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0594205 0.0242975 0.001" pos="0.0979241 -0.356579 0.606487" quat="0.869227 0.114409 -0.0511872 0.478263" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0775636 0.023337 0.001" pos="0.018958 -0.499926 0.784527" quat="0.57072 0.153934 -0.148766 0.792749" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0428364 0.0177894 0.001" pos="-0.0133265 -0.524893 0.778087" quat="0.19895 0.182189 -0.290689 0.918001" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.051682 0.0190415 0.001" pos="0.157643 -0.716359 0.749802" quat="0.948962 -0.0508981 -0.149919 0.272773" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107706 0.0449162 0.001" pos="0.296507 -0.766278 0.742633" quat="0.916307 -0.348125 -0.0616523 0.188122" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0564239 0.0224757 0.001" pos="0.296458 -0.35062 0.444936" quat="0.833088 -0.0718716 0.442503 0.32402" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0782554 0.0327866 0.001" pos="0.252198 -0.867215 0.696389" quat="0.852075 -0.292691 0.411724 -0.13705" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0612997 0.0206059 0.001" pos="-0.236005 -0.306003 0.625777" quat="0.326038 -0.149819 -0.173194 0.917201" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0966812 0.0305217 0.001" pos="-0.129152 -0.295442 0.667609" quat="0.873442 0.194078 -0.388847 0.219616" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.072291 0.0287107 0.001" pos="-0.174094 -0.517771 0.81579" quat="0.329493 -0.490522 0.483431 -0.645846" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0870252 0.0312429 0.001" pos="0.0518175 -0.607673 0.827528" quat="0.720554 -0.236314 -0.315742 -0.57032" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0473354 0.0156757 0.001" pos="0.181458 -0.304459 0.504508" quat="0.403698 -0.218666 -0.312674 0.831533" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0668945 0.0243099 0.001" pos="-0.119909 -0.330195 0.717438" quat="0.958483 -0.0780014 -0.244006 0.125251" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0871868 0.0347624 0.001" pos="0.0492733 -0.591446 0.857909" quat="0.550474 -0.472355 -0.0939008 -0.68194" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0440606 0.0158808 0.001" pos="0.274918 -0.346629 0.460956" quat="0.756492 -0.275092 0.221146 0.55058" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0795999 0.0295177 0.001" pos="-0.148873 -0.273416 0.653419" quat="0.742707 0.329723 0.157733 0.561061" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0961891 0.0431504 0.001" pos="-0.283101 -0.385369 0.752621" quat="0.335625 0.00747445 0.0327863 0.941395" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0476292 0.0169389 0.001" pos="0.128685 -0.826179 0.790923" quat="0.778347 0.123738 -0.0862858 -0.609442" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0538083 0.0214809 0.001" pos="-0.249947 -0.318217 0.678424" quat="0.249769 0.0693944 0.412613 0.873241" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.111546 0.0345959 0.001" pos="0.309815 -0.351372 0.432884" quat="0.955658 -0.077146 0.229365 0.167806" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0535016 0.0213439 0.001" pos="-0.163128 -0.29138 0.684753" quat="0.818742 0.100908 -0.0227566 0.564767" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.12072 0.05 0.001" pos="0.0346908 -0.450845 0.787433" quat="0.588954 -0.330304 -0.541451 0.500862" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.120978 0.036888 0.001" pos="-0.317981 -0.419209 0.651878" quat="0.276506 -0.31341 0.0121582 -0.908389" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0532836 0.0235123 0.001" pos="0.0613385 -0.751486 0.850635" quat="0.116601 0.272097 0.125958 0.946838" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0806038 0.0336374 0.001" pos="0.168634 -0.435744 0.596997" quat="0.177772 -0.58483 0.0825034 -0.787124" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.104424 0.046487 0.001" pos="-0.120416 -0.271409 0.627845" quat="0.907902 0.0227863 -0.282309 0.309026" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100887 0.0421099 0.001" pos="0.138644 -0.276021 0.540928" quat="0.30295 0.264687 0.320308 0.857651" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110062 0.0444131 0.001" pos="-0.108188 -0.258624 0.536764" quat="0.918301 0.100451 0.152579 0.351214" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0699396 0.0215352 0.001" pos="0.268001 -0.38454 0.560782" quat="0.822709 -0.411747 -0.310242 -0.23951" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.089477 0.0288032 0.001" pos="-0.265448 -0.398125 0.698248" quat="0.262342 -0.0615544 -0.121241 0.955347" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.102903 0.0429511 0.001" pos="0.105769 -0.294988 0.576667" quat="0.871786 -0.0641527 -0.0773191 0.479474" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0500831 0.0187581 0.001" pos="-0.0654805 -0.506044 0.785005" quat="0.0623812 0.0533239 0.0258121 0.996293" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0584058 0.0188701 0.001" pos="0.208437 -0.869183 0.703587" quat="0.740157 0.349915 0.11373 -0.562843" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0738701 0.031897 0.001" pos="-0.0892298 -0.498673 0.78854" quat="0.075081 0.0462476 0.059881 0.994303" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0884104 0.0281925 0.001" pos="-0.213776 -0.451155 0.677065" quat="0.557107 0.131049 -0.505738 -0.645513" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.116704 0.05 0.001" pos="0.0239547 -0.396755 0.731198" quat="0.748924 -0.169195 0.0430904 0.639241" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0834503 0.0331815 0.001" pos="-0.148063 -0.260005 0.63649" quat="0.708111 0.531539 -0.116141 0.450062" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0758371 0.0301457 0.001" pos="-0.287409 -0.255476 0.544164" quat="0.610866 -0.0328577 0.422647 0.66868" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0512906 0.017474 0.001" pos="-0.149159 -0.427535 0.784778" quat="0.886214 0.202236 -0.290311 0.299073" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0701576 0.0246425 0.001" pos="-0.334757 -0.351596 0.557089" quat="0.0881138 0.238904 -0.188269 -0.948533" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0997187 0.0345968 0.001" pos="0.0596184 -0.284061 0.536364" quat="0.709576 -0.275116 -0.0370406 0.647643" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.121243 0.0410152 0.001" pos="-0.331518 -0.400848 0.768719" quat="0.199969 -0.0867128 -0.201708 0.954886" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0852187 0.0276472 0.001" pos="-0.132219 -0.474302 0.84289" quat="0.900669 -0.256252 -0.302021 -0.178643" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121795 0.0466264 0.001" pos="-0.334744 -0.27259 0.560256" quat="0.148375 -0.00288496 0.300376 0.942205" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0993183 0.0373545 0.001" pos="-0.180081 -0.449497 0.743346" quat="0.692111 0.257015 -0.528816 -0.418663" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0946386 0.0291041 0.001" pos="0.235696 -0.775989 0.844234" quat="0.813769 -0.16628 -0.535218 0.15386" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0629778 0.020251 0.001" pos="-0.0437641 -0.475067 0.727702" quat="0.423918 -0.133006 0.048757 0.894553" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.107231 0.0458521 0.001" pos="-0.180171 -0.230494 0.483992" quat="0.772828 -0.010385 0.466362 0.430274" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.10143 0.0428118 0.001" pos="-0.105041 -0.484418 0.748047" quat="0.169003 -0.102032 -0.344074 0.917955" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0621102 0.026308 0.001" pos="-0.145301 -0.296464 0.629133" quat="0.738585 -0.368655 -0.331047 0.457158" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0424063 0.0157569 0.001" pos="-0.158818 -0.497152 0.739458" quat="0.618273 -0.201516 -0.00493194 -0.759675" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.100343 0.0438094 0.001" pos="-0.141476 -0.410442 0.76004" quat="0.840513 -0.103594 -0.343882 -0.405649" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0926742 0.0364356 0.001" pos="-0.154268 -0.25842 0.64842" quat="0.722221 -0.301004 -0.297811 0.546902" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0752816 0.0309497 0.001" pos="0.279297 -0.798909 0.736806" quat="0.969891 -0.177094 0.0726167 0.150583" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118643 0.0465687 0.001" pos="0.155664 -0.919593 0.66369" quat="0.64758 0.313086 0.00615913 -0.694679" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0896855 0.028227 0.001" pos="0.267286 -0.766698 0.721356" quat="0.982073 -0.0627369 0.0415363 0.172836" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0851884 0.0380079 0.001" pos="-0.0137646 -0.42035 0.669164" quat="0.439138 -0.309361 -0.341241 -0.771368" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119713 0.0451139 0.001" pos="-0.0514713 -0.36044 0.658205" quat="0.881221 -0.385242 -0.266136 -0.0648788" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0662473 0.0272826 0.001" pos="0.263323 -0.340607 0.449152" quat="0.903771 0.12385 0.361408 0.192985" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.083793 0.0326395 0.001" pos="0.269037 -0.324184 0.563434" quat="0.733423 0.277846 -0.248918 0.568271" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108068 0.0329892 0.001" pos="-0.149632 -0.213528 0.594831" quat="0.841651 -0.0381119 -0.0337735 0.537616" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0961635 0.035737 0.001" pos="-0.306378 -0.286104 0.60884" quat="0.0827989 0.1804 0.167543 0.965676" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0595758 0.0247886 0.001" pos="-0.225726 -0.296643 0.628965" quat="0.441952 0.00038384 0.19242 0.876158" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0933261 0.0341901 0.001" pos="0.21925 -0.267359 0.526704" quat="0.695554 0.166045 0.339154 0.611235" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0744815 0.0307373 0.001" pos="-0.286442 -0.292627 0.556106" quat="0.130958 -0.107839 -0.17865 0.969177" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0827049 0.0336189 0.001" pos="-0.0642137 -0.440801 0.756481" quat="0.417802 -0.0839086 0.141929 0.893452" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0576297 0.0251412 0.001" pos="0.255695 -0.831637 0.716906" quat="0.961335 0.0113159 0.267289 -0.0652925" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0938741 0.0393842 0.001" pos="-0.0444537 -0.463984 0.823006" quat="0.955221 -0.245897 -0.0814352 -0.143021" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0948328 0.0379007 0.001" pos="0.0720262 -0.862364 0.776806" quat="0.573945 0.0249114 -0.117586 -0.810025" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0880024 0.0279084 0.001" pos="-0.265573 -0.413447 0.64449" quat="0.254914 0.0320105 -0.410399 -0.874967" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110744 0.0428755 0.001" pos="0.143474 -0.303306 0.594005" quat="0.282173 0.37027 -0.0552675 0.883303" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.113663 0.038257 0.001" pos="-0.122672 -0.241091 0.644695" quat="0.879845 -0.204505 -0.367327 0.221631" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0523069 0.0189342 0.001" pos="-0.245009 -0.51399 0.778888" quat="0.464202 0.105932 -0.17425 -0.861935" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.101445 0.0319274 0.001" pos="0.159488 -0.933718 0.764152" quat="0.569018 0.166622 -0.29362 -0.749829" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.113779 0.0377857 0.001" pos="-0.0251234 -0.413083 0.709557" quat="0.52477 -0.340146 -0.174895 0.760479" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0596728 0.0194312 0.001" pos="0.200587 -0.313417 0.457416" quat="0.620484 -0.223842 0.191351 0.726828" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10496 0.0386688 0.001" pos="-0.267797 -0.258705 0.488716" quat="0.260998 -0.40063 -0.0267718 0.877872" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0738766 0.0293654 0.001" pos="0.170832 -0.329353 0.572219" quat="0.458106 0.214598 -0.510405 0.695394" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0660004 0.0210406 0.001" pos="0.28829 -0.37581 0.428543" quat="0.795146 -0.347537 0.394679 0.301976" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0541588 0.0193095 0.001" pos="-0.17098 -0.294169 0.622003" quat="0.817705 0.210064 -0.377222 0.380704" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0888077 0.031118 0.001" pos="0.0435381 -0.481829 0.807687" quat="0.652381 -0.0459427 -0.305464 0.692084" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.113402 0.0452919 0.001" pos="-0.166518 -0.213215 0.538892" quat="0.762183 -0.241414 0.0898059 0.593912" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.051815 0.0185132 0.001" pos="0.0144371 -0.537582 0.794323" quat="0.41922 0.210688 -0.226221 0.853633" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0988697 0.0315064 0.001" pos="0.08891 -0.884847 0.75508" quat="0.498459 -0.0673801 -0.222885 -0.835058" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0995313 0.0435344 0.001" pos="0.242355 -0.840059 0.656632" quat="0.854579 0.341549 0.230716 -0.315925" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0630058 0.0196389 0.001" pos="-0.121642 -0.340902 0.715828" quat="0.964786 -0.00898595 -0.249922 0.0815195" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0916507 0.0277669 0.001" pos="-0.170433 -0.218316 0.571037" quat="0.780482 0.271338 0.314136 0.467484" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0701334 0.0311966 0.001" pos="-0.126952 -0.299335 0.675569" quat="0.900933 -0.107219 -0.201417 0.369127" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0956816 0.0349379 0.001" pos="-0.0297964 -0.41085 0.74579" quat="0.606613 0.0801831 0.367574 0.700343" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0596617 0.0243746 0.001" pos="0.262982 -0.321925 0.524637" quat="0.807041 -0.39695 0.0460431 0.434735" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0903716 0.0343448 0.001" pos="0.156607 -0.621497 0.766876" quat="0.945735 0.240335 0.00640155 -0.218594" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.069173 0.0262304 0.001" pos="-0.306169 -0.39034 0.599993" quat="0.263092 -0.173473 0.175709 -0.932639" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.100592 0.0449869 0.001" pos="-0.129081 -0.291645 0.496631" quat="0.868024 -0.104844 0.235735 0.424229" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0772054 0.0314502 0.001" pos="0.265463 -0.304616 0.471752" quat="0.767047 0.026959 0.198261 0.609594" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0402399 0.015 0.001" pos="0.205119 -0.824792 0.703179" quat="0.906505 -0.28383 0.309018 -0.0468769" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.103549 0.0317036 0.001" pos="0.161918 -0.796038 0.850325" quat="0.6238 0.340781 -0.571847 0.409553" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.123474 0.05 0.001" pos="0.226739 -0.85647 0.814017" quat="0.906475 0.268676 -0.0798994 -0.315804" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0819007 0.0324794 0.001" pos="0.314437 -0.456101 0.512846" quat="0.789642 0.50203 -0.264226 -0.233702" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0697057 0.0275 0.001" pos="0.0474619 -0.813732 0.780868" quat="0.302933 -0.21873 0.259802 -0.890445" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0598466 0.024819 0.001" pos="0.176355 -0.293541 0.499145" quat="0.461617 -0.10931 -0.0304037 0.879793" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0974817 0.043654 0.001" pos="-0.0293739 -0.554796 0.832645" quat="0.264474 0.255108 -0.432521 0.823346" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0869717 0.0276825 0.001" pos="-0.0485145 -0.428758 0.747664" quat="0.497388 -0.148699 0.0612128 0.852495" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0557129 0.023679 0.001" pos="0.251373 -0.424492 0.576304" quat="0.891979 -0.0962802 -0.247025 -0.366174" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.108164 0.0373496 0.001" pos="0.235155 -0.354505 0.633334" quat="0.738477 0.162062 -0.638921 0.142015" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0792611 0.0320179 0.001" pos="-0.0376786 -0.493073 0.812017" quat="0.126639 0.243778 0.257568 0.926387" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0844109 0.0370188 0.001" pos="0.267298 -0.296567 0.514594" quat="0.832641 -0.245769 0.106776 0.484671" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.106925 0.038657 0.001" pos="0.0936546 -0.856082 0.813021" quat="0.26613 -0.447276 0.0224701 -0.853589" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0636038 0.0208199 0.001" pos="0.298686 -0.345689 0.43993" quat="0.811563 -0.191169 0.384795 0.39592" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.119653 0.05 0.001" pos="0.0959204 -0.374706 0.70167" quat="0.84336 -0.129267 -0.519412 -0.0473891" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0931921 0.0383891 0.001" pos="0.136025 -0.546598 0.72303" quat="0.734609 -0.677088 -0.0311263 0.0305376" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0936018 0.0398628 0.001" pos="-0.295534 -0.369634 0.699247" quat="0.124873 -0.0914094 0.208592 -0.965681" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.118588 0.0424628 0.001" pos="0.159494 -0.826704 0.875375" quat="0.0410376 -0.64032 0.0276828 -0.766511" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0617191 0.0254935 0.001" pos="-0.202755 -0.26267 0.513301" quat="0.621453 -0.348912 0.262987 0.650303" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0983147 0.0339317 0.001" pos="-0.125371 -0.417248 0.750436" quat="0.880964 0.103859 -0.364776 -0.282939" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.118235 0.0499067 0.001" pos="-0.290893 -0.288819 0.496742" quat="0.294615 -0.307065 0.406616 0.808441" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0596056 0.0250475 0.001" pos="0.220594 -0.878289 0.711905" quat="0.819995 -0.0736095 0.384314 -0.417722" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.130426 -0.290506 0.3" quat="0.966534 0 0 -0.256537" material="board"/>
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
    <body name="avocado" pos="-0.020426 -0.330506 0.562506" quat="0.999315 0.0145777 -0.034015 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184233 0.0184233 0.0312388" pos="0 0 -0.0018807" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170798 0.0170798 0.0306463" pos="0 0 0.00247325" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0311195 0.00147577 -0.00161431 0.0505182" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00147577 -0.00161431 0.0505182 0.00590306 -0.00645726 0.0699169" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00590306 -0.00645726 0.0699169 0.0132819 -0.0145288 0.0893156" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0126029 0.0080698 0.565535" xyaxes="-0.995275 0.0970913 0 -0.000864433 -0.00886124 0.99996" fovy="69.4"/>
  </worldbody>
</mujoco>
