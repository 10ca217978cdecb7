<mujoco model="hard-v2-085">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315598" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315598 -0.0388079 -0.426107 0.602749" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0388079 -0.426107 0.602749 -0.143863 -0.433695 0.817642" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.143863 -0.433695 0.817642 -0.200439 -0.453612 0.901016" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.143863 -0.433695 0.817642 -0.155454 -0.409437 0.86269" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.143863 -0.433695 0.817642 -0.147802 -0.412485 0.869845" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0388079 -0.426107 0.602749 0.0243256 -0.374677 0.772051" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0243256 -0.374677 0.772051 0.0659698 -0.369675 0.823943" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0243256 -0.374677 0.772051 0.0440864 -0.356086 0.79783" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.315598 -0.0589979 -0.547837 0.529921" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0589979 -0.547837 0.529921 -0.0725191 -0.624115 0.690322" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0725191 -0.624115 0.690322 -0.0759294 -0.716418 0.781163" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0725191 -0.624115 0.690322 -0.114575 -0.703182 0.792823" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0725191 -0.624115 0.690322 -0.0678614 -0.624807 0.801771" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0589979 -0.547837 0.529921 -0.106162 -0.476583 0.670391" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.106162 -0.476583 0.670391 -0.181593 -0.439658 0.755775" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.106162 -0.476583 0.670391 -0.163347 -0.407279 0.714379" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.106162 -0.476583 0.670391 -0.165058 -0.453498 0.765307" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0589979 -0.547837 0.529921 -0.134913 -0.500898 0.636417" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.134913 -0.500898 0.636417 -0.214414 -0.46282 0.677068" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.134913 -0.500898 0.636417 -0.178499 -0.441673 0.68897" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.315598 -0.0241838 -0.652837 0.52686" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0241838 -0.652837 0.52686 -0.158296 -0.690809 0.647689" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.158296 -0.690809 0.647689 -0.272522 -0.685709 0.693077" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.158296 -0.690809 0.647689 -0.202589 -0.707153 0.759113" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0241838 -0.652837 0.52686 -0.121224 -0.618993 0.691337" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.121224 -0.618993 0.691337 -0.179894 -0.54587 0.787999" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.121224 -0.618993 0.691337 -0.148916 -0.615674 0.80496" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.121224 -0.618993 0.691337 -0.224842 -0.650464 0.798268" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0241838 -0.652837 0.52686 -0.0530871 -0.658851 0.722756" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0530871 -0.658851 0.722756 -0.0655213 -0.600825 0.854232" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0530871 -0.658851 0.722756 -0.0719045 -0.71677 0.844066" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.315598 0.0751026 -0.557607 0.500728" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0751026 -0.557607 0.500728 0.144994 -0.504577 0.613174" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.144994 -0.504577 0.613174 0.154192 -0.44375 0.686775" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.144994 -0.504577 0.613174 0.163742 -0.438326 0.685934" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0751026 -0.557607 0.500728 0.0419827 -0.54375 0.641641" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0419827 -0.54375 0.641641 -0.00290045 -0.509355 0.728867" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0419827 -0.54375 0.641641 0.00774385 -0.490281 0.727862" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.315598 0.0504206 -0.475699 0.488816" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0504206 -0.475699 0.488816 0.064777 -0.375457 0.551914" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.064777 -0.375457 0.551914 0.079169 -0.31994 0.617227" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.064777 -0.375457 0.551914 0.0828132 -0.312182 0.568365" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0504206 -0.475699 0.488816 0.0797272 -0.391162 0.55565" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.0797272 -0.391162 0.55565 0.0757109 -0.326637 0.57409" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0797272 -0.391162 0.55565 0.104058 -0.360687 0.635155" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="-0.0255769 -0.415329 0.63823 0.0219764 -0.373137 0.60768" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0705058 0.0243644 0.001" pos="-0.165666 -0.498311 0.714735" quat="0.623904 -0.222139 0.0384062 0.74828" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.106571 0.0350391 0.001" pos="0.0246716 -0.393546 0.663105" quat="0.698243 0.166603 0.331593 0.612165" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0853746 0.0276545 0.001" pos="0.00939831 -0.264775 0.596237" quat="0.318114 0.244183 0.177364 0.898732" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118825 0.0431775 0.001" pos="-0.0734821 -0.83279 0.715127" quat="0.652944 0.287764 0.0706695 -0.697038" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0781738 0.025068 0.001" pos="-0.321377 -0.615153 0.656793" quat="0.486506 -0.0337893 0.34451 0.802174" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0407663 0.015 0.001" pos="-0.0549202 -0.759726 0.81396" quat="0.783974 -0.083523 0.155359 -0.595208" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0717927 0.0305355 0.001" pos="-0.257993 -0.578752 0.800208" quat="0.19226 -0.0601148 -0.144381 -0.968801" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0835035 0.0299543 0.001" pos="-0.186034 -0.53467 0.836533" quat="0.571881 -0.211571 0.321588 -0.72441" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0864285 0.0326245 0.001" pos="-0.190521 -0.61957 0.808826" quat="0.742382 0.0914456 -0.254603 0.612931" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0963706 0.0346215 0.001" pos="-0.0055443 -0.274827 0.52099" quat="0.275793 -0.241222 0.0352731 0.929788" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.102567 0.0384774 0.001" pos="-0.169484 -0.478391 0.762954" quat="-0.0295849 0.662899 0.114289 0.739343" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103669 0.0384288 0.001" pos="0.0306853 -0.726591 0.826578" quat="0.965435 -0.127981 -0.206988 -0.0933357" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0466827 0.0201929 0.001" pos="-0.060146 -0.677735 0.818286" quat="0.788114 0.0285787 -0.576888 0.212742" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0442847 0.015 0.001" pos="-0.104064 -0.672573 0.838456" quat="0.585851 0.467289 -0.297855 0.591356" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0845841 0.0346599 0.001" pos="0.0567253 -0.438441 0.759285" quat="0.882401 0.0662059 -0.17677 0.430973" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0524275 0.0168763 0.001" pos="0.212843 -0.485197 0.680065" quat="0.885478 0.38698 -0.257238 -0.00184892" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0977887 0.0390035 0.001" pos="-0.223234 -0.347079 0.711727" quat="0.522897 -0.13397 0.107496 0.834911" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0860414 0.0373994 0.001" pos="-0.120188 -0.713756 0.812212" quat="0.941834 0.0259967 -0.333408 -0.0333359" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110733 0.0440486 0.001" pos="-0.177315 -0.764197 0.738223" quat="0.305761 -0.00647776 0.291004 -0.906524" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0717694 0.0247164 0.001" pos="-0.0484374 -0.749289 0.773598" quat="0.904467 0.024946 -0.0573763 -0.421931" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0631051 0.0273185 0.001" pos="0.130166 -0.38625 0.644513" quat="0.591536 -0.0894368 0.180768 0.780646" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0841849 0.0305052 0.001" pos="-0.0493565 -0.441028 0.679935" quat="0.451244 -0.107369 0.119593 0.877809" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.081306 0.0300316 0.001" pos="-0.0629556 -0.60119 0.839047" quat="0.945077 0.192568 -0.230668 0.128603" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107581 0.0470338 0.001" pos="-0.24913 -0.675457 0.781179" quat="0.248208 0.0229817 -0.178324 -0.951874" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0687139 0.0264168 0.001" pos="-0.291504 -0.657304 0.7515" quat="-0.0264924 0.254385 -0.299793 -0.919081" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0990764 0.0357519 0.001" pos="-0.182149 -0.352047 0.623606" quat="0.405761 -0.541898 -0.279587 0.680834" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0611758 0.0212001 0.001" pos="-0.0482234 -0.766743 0.783015" quat="0.775724 -0.0583238 0.144647 -0.611496" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0623467 0.0275055 0.001" pos="0.114013 -0.394467 0.652992" quat="0.436683 -0.143214 -0.0923669 0.883327" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0649167 0.0270699 0.001" pos="0.228823 -0.450245 0.707888" quat="0.850653 -0.497635 -0.139789 -0.0959563" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0946363 0.0336153 0.001" pos="-0.0817567 -0.580802 0.755271" quat="0.37466 0.00182952 -0.325635 -0.868094" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123656 0.0373311 0.001" pos="-0.221998 -0.449194 0.821544" quat="0.0507864 -0.493509 0.113635 -0.860788" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0853875 0.0363943 0.001" pos="0.146956 -0.281614 0.62863" quat="0.908077 -0.173919 -0.334185 0.182943" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.115399 0.05 0.001" pos="-0.224033 -0.835478 0.767881" quat="0.643808 0.0573401 -0.119338 -0.753646" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109151 0.0384043 0.001" pos="0.173698 -0.248079 0.58098" quat="0.931439 0.114553 0.192031 0.287094" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0436926 0.0175312 0.001" pos="-0.0347568 -0.672028 0.850783" quat="0.878757 -0.0244134 -0.392832 0.269948" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.121545 0.0467346 0.001" pos="-0.300216 -0.592568 0.769877" quat="0.112957 -0.0186175 0.0754274 -0.990558" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.061233 0.0220626 0.001" pos="0.0499055 -0.47693 0.77327" quat="0.85964 -0.327665 -0.378143 0.103257" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106671 0.0409686 0.001" pos="0.237244 -0.379232 0.634654" quat="0.907952 0.162865 0.209461 0.324383" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0413129 0.0175848 0.001" pos="-0.0261813 -0.488583 0.675742" quat="0.23451 -0.126426 0.0833092 0.960251" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0402849 0.015 0.001" pos="-0.0111586 -0.601832 0.813151" quat="0.972218 -0.0410512 -0.113194 0.200732" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113945 0.041785 0.001" pos="-0.10907 -0.785603 0.778578" quat="0.839664 -0.31106 -0.11259 -0.430731" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108227 0.036359 0.001" pos="-0.0236073 -0.786855 0.701522" quat="0.796623 0.270647 0.0753157 -0.535228" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112766 0.038718 0.001" pos="-0.352773 -0.665003 0.597099" quat="0.144373 -0.392972 0.123147 0.899758" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0511301 0.0206533 0.001" pos="0.0238911 -0.45174 0.726531" quat="0.810096 0.0484417 -0.0488455 0.582248" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0816821 0.0277943 0.001" pos="0.0674411 -0.270962 0.758386" quat="0.677373 -0.402425 -0.0627962 0.612598" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0814342 0.0347226 0.001" pos="-0.305716 -0.639134 0.750493" quat="0.0425275 -0.22824 -0.0406721 0.971825" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0529685 0.0218145 0.001" pos="-0.255221 -0.664346 0.763257" quat="0.335891 0.000116223 -0.0904286 0.93755" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0432751 0.0174936 0.001" pos="-0.128406 -0.714451 0.844202" quat="-0.0405192 -0.0563607 0.714917 -0.695755" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0986235 0.0361209 0.001" pos="-0.189537 -0.53377 0.77358" quat="0.562848 0.133008 -0.208945 0.788577" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0487249 0.0175054 0.001" pos="-0.0191568 -0.745288 0.783223" quat="0.863651 -0.446719 0.0922628 -0.214561" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0896381 0.0319735 0.001" pos="-0.283994 -0.656687 0.785807" quat="0.420323 0.458775 -0.338704 0.705786" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0674321 0.0234067 0.001" pos="-0.173785 -0.365362 0.731829" quat="0.639187 -0.213395 -0.177386 0.717243" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0416395 0.016518 0.001" pos="-0.0554167 -0.678276 0.797298" quat="0.78402 -0.0393545 -0.113704 -0.608963" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0984878 0.038542 0.001" pos="-0.241 -0.762751 0.801427" quat="0.625341 -0.194322 0.203888 -0.727748" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0473442 0.015 0.001" pos="0.0191394 -0.304373 0.579547" quat="0.198681 -0.0736895 -0.551672 0.806693" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0501373 0.0209661 0.001" pos="-0.231475 -0.40376 0.876334" quat="0.346252 0.100638 0.247802 0.899209" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0526771 0.0196533 0.001" pos="-0.229408 -0.467619 0.749818" quat="0.0942953 0.125267 -0.0926768 -0.983274" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0976081 0.0333582 0.001" pos="-0.283222 -0.42627 0.595765" quat="0.391256 -0.203472 0.556472 0.704171" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124389 0.0460385 0.001" pos="-0.221389 -0.297767 0.847479" quat="0.475876 0.0901443 0.284824 0.827219" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0998886 0.0444949 0.001" pos="0.0654043 -0.43302 0.715612" quat="0.3897 -0.424162 -0.00883362 -0.8174" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112307 0.0419216 0.001" pos="-0.175137 -0.782045 0.720135" quat="0.458844 0.150493 0.187865 -0.85529" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0675865 0.022374 0.001" pos="0.182435 -0.382696 0.632211" quat="0.795015 -0.0693789 0.245438 0.550362" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0930675 0.0390919 0.001" pos="-0.114076 -0.36265 0.630475" quat="0.732085 -0.0574825 0.283564 0.616716" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0743413 0.0326597 0.001" pos="-0.125509 -0.616395 0.812698" quat="0.759783 -0.167186 -0.544967 -0.312714" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.110427 0.0399581 0.001" pos="0.103386 -0.278848 0.686704" quat="0.748612 0.223388 -0.480919 0.397989" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103493 0.0416861 0.001" pos="-0.180519 -0.639735 0.864639" quat="0.366296 0.281814 -0.220711 0.858891" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0838631 0.0371672 0.001" pos="-0.116847 -0.475844 0.794648" quat="0.883182 -0.00267446 -0.111912 0.455475" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0966078 0.0315699 0.001" pos="0.0527839 -0.418445 0.723206" quat="0.804996 -0.202339 -0.240988 0.502957" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0813665 0.0343786 0.001" pos="-0.255138 -0.740844 0.607866" quat="0.341024 0.262422 0.138058 -0.892063" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.120878 0.0368765 0.001" pos="-0.258337 -0.544334 0.780169" quat="0.41781 0.115558 -0.502216 -0.748238" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0763171 0.0341135 0.001" pos="-0.1802 -0.487971 0.898964" quat="0.485924 -0.27638 -0.138554 -0.817493" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0604988 0.0246393 0.001" pos="0.117567 -0.278766 0.571134" quat="0.820355 0.325086 0.358189 0.30502" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0970655 0.0336143 0.001" pos="-0.155077 -0.649907 0.896479" quat="0.226852 -0.21614 -0.0316247 -0.949116" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0595763 0.0179572 0.001" pos="0.186397 -0.382892 0.658125" quat="0.846096 0.00632925 0.230619 0.480517" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.048096 0.0214651 0.001" pos="-0.215865 -0.669282 0.723138" quat="0.484235 0.390273 -0.421215 0.660138" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0851564 0.0263877 0.001" pos="-0.224484 -0.586264 0.875142" quat="0.62572 0.332055 -0.266467 0.653612" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0918665 0.0330087 0.001" pos="0.0204971 -0.316425 0.903481" quat="0.223166 0.494614 0.131113 0.829677" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0741587 0.0267911 0.001" pos="-0.214797 -0.361554 0.728449" quat="0.55629 -0.0658507 0.179749 0.808638" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0816506 0.0276631 0.001" pos="0.152958 -0.299159 0.540049" quat="0.938327 -0.102867 0.111642 0.31064" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0629467 0.0242656 0.001" pos="-0.275677 -0.699624 0.765486" quat="0.202635 0.364482 -0.415888 -0.808164" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115321 0.0369668 0.001" pos="-0.190814 -0.345733 0.607956" quat="0.624658 -0.173821 0.233531 0.724605" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0744875 0.0234006 0.001" pos="-0.132449 -0.741112 0.769663" quat="0.298243 0.136563 -0.198768 -0.923522" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121497 0.0449959 0.001" pos="-0.293037 -0.794009 0.715958" quat="0.343118 -0.118015 0.46669 -0.806562" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.068637 0.027537 0.001" pos="0.165821 -0.485368 0.756432" quat="0.716666 -0.241875 -0.449748 -0.474987" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0501362 0.0207799 0.001" pos="-0.225761 -0.467892 0.724174" quat="0.259236 -0.253632 -0.172862 -0.915744" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0402659 0.0174685 0.001" pos="0.0198888 -0.384479 0.844917" quat="-0.017305 -0.529048 0.235079 -0.815197" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0736656 0.0301473 0.001" pos="-0.129242 -0.546613 0.85655" quat="0.699263 -0.522876 -0.406752 -0.268673" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0572951 0.0220342 0.001" pos="0.133239 -0.45476 0.749381" quat="0.351648 -0.406694 -0.374059 -0.755661" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0561238 0.0185787 0.001" pos="-0.206336 -0.44964 0.885513" quat="0.342377 -0.0999359 -0.392485 -0.847789" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0650596 0.0282633 0.001" pos="-0.11168 -0.553053 0.810739" quat="0.407885 -0.161449 -0.182325 0.879955" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0925265 0.0386977 0.001" pos="-0.262009 -0.429454 0.727682" quat="0.0434596 -0.198178 -0.38232 0.901481" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0730574 0.0246655 0.001" pos="-0.165629 -0.324953 0.840039" quat="0.648305 -0.148082 0.0279209 0.746319" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.104151 0.0357481 0.001" pos="-0.229058 -0.548954 0.842296" quat="0.502384 0.150647 -0.0714015 -0.848421" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0824623 0.0286799 0.001" pos="-0.181677 -0.626057 0.807416" quat="0.748758 0.203496 -0.184582 0.603224" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0479574 0.0210002 0.001" pos="-0.232894 -0.419211 0.725546" quat="0.157469 -0.260342 -0.0482942 0.951364" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120623 0.0433491 0.001" pos="-0.322574 -0.41183 0.864603" quat="0.102384 -0.16331 -0.338773 0.920913" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0469695 0.015 0.001" pos="-0.160255 -0.497677 0.82992" quat="0.654336 -0.0222386 0.0114574 -0.75579" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0535276 0.0232609 0.001" pos="-0.243824 -0.548855 0.769183" quat="0.0216417 -0.0965527 0.139825 0.98522" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0403675 0.0180709 0.001" pos="0.180459 -0.392263 0.660161" quat="0.779499 -0.2082 0.145659 0.572554" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0754954 0.0324071 0.001" pos="0.084138 -0.452899 0.810128" quat="0.84597 0.010895 -0.0865332 -0.526049" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0499981 0.0158199 0.001" pos="-0.0549357 -0.505267 0.736316" quat="0.101381 -0.0869323 0.192231 -0.97222" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0787781 0.0255109 0.001" pos="-0.0403722 -0.702175 0.839427" quat="0.76498 0.0975548 -0.492528 -0.403366" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.107108 0.0429854 0.001" pos="-0.063398 -0.787502 0.68721" quat="0.697179 0.244902 0.117097 -0.663516" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0904881 0.0381287 0.001" pos="-0.138968 -0.470833 0.731742" quat="0.760373 -0.125214 0.0288648 0.636649" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0415899 0.017425 0.001" pos="0.034662 -0.441905 0.723327" quat="0.84541 -0.106291 -0.0532768 0.520716" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0578306 0.0242326 0.001" pos="-0.0634427 -0.501433 0.729336" quat="0.0566768 -0.0442281 0.293496 -0.953253" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.089228 0.0336524 0.001" pos="-0.243562 -0.383878 0.652077" quat="0.309619 -0.139045 0.667791 0.662463" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.120939 0.0425933 0.001" pos="0.017781 -0.261441 0.658893" quat="0.492551 0.210363 -0.408644 0.73902" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0839292 0.0252895 0.001" pos="-0.0321927 -0.508355 0.843029" quat="0.727606 -0.372876 -0.199072 0.540299" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.116472 0.0360423 0.001" pos="-0.231279 -0.663044 0.773439" quat="0.0323017 0.068947 0.416146 0.906104" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.101363 0.0450928 0.001" pos="0.114033 -0.254783 0.597257" quat="0.726699 -0.205896 -0.0842648 0.649934" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0534803 0.0234745 0.001" pos="-0.0983965 -0.566023 0.808811" quat="0.520368 0.0986735 -0.0984579 0.842489" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0585449 0.0179552 0.001" pos="-0.0108925 -0.716958 0.743827" quat="0.942008 -0.213755 0.0690711 -0.249316" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.109993 0.048378 0.001" pos="0.0663179 -0.425987 0.762109" quat="0.0886423 0.322273 -0.0891888 0.938258" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0455812 0.0194176 0.001" pos="-0.21344 -0.4324 0.723222" quat="0.138443 -0.125271 0.0720989 -0.979766" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0654069 0.0266764 0.001" pos="-0.00683368 -0.743565 0.762763" quat="0.960773 0.0566024 0.0095416 -0.271331" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0577893 0.0236755 0.001" pos="-0.190998 -0.405143 0.651003" quat="0.648378 -0.198342 -0.105003 0.72749" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0505916 0.016082 0.001" pos="-0.224226 -0.464363 0.743023" quat="0.0987636 0.107706 0.216635 -0.965254" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0560394 0.0236306 0.001" pos="-0.0438983 -0.730751 0.710048" quat="0.830566 0.156232 0.146813 -0.514002" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0692692 0.028228 0.001" pos="-0.123832 -0.338717 0.743346" quat="0.819703 0.250095 -0.0532988 0.512541" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.119283 0.05 0.001" pos="-0.222869 -0.334372 0.742969" quat="0.533115 0.023099 0.191711 0.823712" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.113328 0.0399161 0.001" pos="0.207942 -0.285159 0.574336" quat="0.96107 0.253509 0.00439173 0.109811" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0662241 0.0285436 0.001" pos="-0.112438 -0.654806 0.866245" quat="0.472262 0.0726811 -0.478327 0.736811" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0702309 0.0291955 0.001" pos="-0.280861 -0.451365 0.87329" quat="0.0666817 -0.148519 0.33238 0.928988" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0642075 0.0208709 0.001" pos="0.00976486 -0.625238 0.817513" quat="0.994059 -0.0431734 -0.0996594 -0.00706853" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0895548 0.0377641 0.001" pos="0.0206832 -0.583043 0.79177" quat="0.566575 -0.504333 -0.0840822 -0.646197" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.106333 0.0410306 0.001" pos="-0.291235 -0.793826 0.689171" quat="0.509718 -0.0670213 0.0206976 -0.857477" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123996 0.05 0.001" pos="-0.343609 -0.674396 0.730139" quat="0.0253268 0.268565 -0.232426 -0.934457" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0937571 0.0393444 0.001" pos="-0.296042 -0.532334 0.681739" quat="0.330142 -0.0471305 0.0484371 -0.941509" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0606104 0.0187549 0.001" pos="-0.107014 -0.422453 0.6802" quat="0.871393 0.179762 -0.0917543 0.447147" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0588185 0.0208349 0.001" pos="-0.193754 -0.404157 0.651094" quat="0.360056 -0.198017 0.505972 0.758381" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.115106 0.037851 0.001" pos="0.144214 -0.330678 0.621666" quat="0.56399 -0.342679 -0.0880803 0.746142" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0433948 0.01806 0.001" pos="0.137695 -0.408125 0.589711" quat="0.959553 -0.13248 -0.0734826 -0.237291" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0601797 0.0247556 0.001" pos="0.194193 -0.386284 0.644618" quat="0.489142 -0.689875 -0.222738 0.484975" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0607618 0.022714 0.001" pos="-0.151674 -0.644645 0.809449" quat="0.342707 0.24704 -0.234384 0.87555" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.10521 0.0415628 0.001" pos="-0.119213 -0.436404 0.78117" quat="0.594644 0.579935 -0.306276 0.465046" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0691523 0.0295701 0.001" pos="-0.219214 -0.515173 0.764924" quat="0.388537 -0.0154948 -0.0695996 -0.91867" material="leaf"/>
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
    <body name="avocado" pos="-0.018374 -0.356406 0.534588" quat="0.98824 0.0367562 0.148425 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179493 0.0179493 0.0273693" pos="0 0 -0.0029202" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157269 0.0157269 0.0264492" pos="0 0 0.00384026" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282895 0.00188307 -0.00121504 0.0464354" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00188307 -0.00121504 0.0464354 0.00753227 -0.00486017 0.0645814" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00753227 -0.00486017 0.0645814 0.0169476 -0.0109354 0.0827273" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0189065 -0.0752525 0.526405" xyaxes="-0.99505 0.0993805 0 -0.00257277 -0.0257599 0.999665" fovy="69.4"/>
  </worldbody>
</mujoco>
