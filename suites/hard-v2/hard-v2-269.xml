<mujoco model="hard-v2-269">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.24678" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.24678 -0.0598887 -0.526916 0.456129" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0598887 -0.526916 0.456129 -0.189737 -0.546418 0.539042" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.189737 -0.546418 0.539042 -0.263019 -0.60163 0.591774" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.189737 -0.546418 0.539042 -0.276203 -0.519808 0.565905" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0598887 -0.526916 0.456129 -0.176237 -0.516061 0.533599" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.176237 -0.516061 0.533599 -0.280407 -0.504247 0.546704" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.176237 -0.516061 0.533599 -0.248676 -0.535722 0.586357" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.176237 -0.516061 0.533599 -0.217487 -0.494589 0.604956" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.24678 0.0463649 -0.606066 0.427312" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0463649 -0.606066 0.427312 0.126555 -0.632975 0.52885" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.126555 -0.632975 0.52885 0.207836 -0.612845 0.590082" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.126555 -0.632975 0.52885 0.179531 -0.6889 0.587468" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.126555 -0.632975 0.52885 0.197206 -0.654614 0.561237" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0463649 -0.606066 0.427312 0.142138 -0.721141 0.487705" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.142138 -0.721141 0.487705 0.204481 -0.772663 0.560828" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.142138 -0.721141 0.487705 0.16644 -0.790645 0.573493" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.142138 -0.721141 0.487705 0.176749 -0.797277 0.56161" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.24678 0.103742 -0.469674 0.427793" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.103742 -0.469674 0.427793 0.184861 -0.473515 0.541568" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.184861 -0.473515 0.541568 0.258803 -0.44822 0.574625" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.184861 -0.473515 0.541568 0.1966 -0.473724 0.629838" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.103742 -0.469674 0.427793 0.138061 -0.495127 0.547827" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.138061 -0.495127 0.547827 0.148662 -0.460182 0.634579" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.138061 -0.495127 0.547827 0.192097 -0.53101 0.608307" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.103742 -0.469674 0.427793 0.182818 -0.386089 0.497244" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.182818 -0.386089 0.497244 0.213466 -0.302827 0.51553" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.182818 -0.386089 0.497244 0.201532 -0.310101 0.530831" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.01 -0.5 0.24678 0.0758173 -0.359528 0.645168" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11188 0.0390672 0.001" pos="-0.338074 -0.57694 0.467636" quat="0.143635 0.446677 -0.370151 -0.801771" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120808 0.05 0.001" pos="0.269298 -0.357231 0.486656" quat="0.816157 0.143672 0.386889 0.40443" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0968966 0.038993 0.001" pos="0.242864 -0.592652 0.640623" quat="0.844656 -0.0278475 -0.435719 0.309725" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.098076 0.0351675 0.001" pos="0.164227 -0.653124 0.670004" quat="0.689485 0.0206576 -0.702111 -0.176705" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.063925 0.0279014 0.001" pos="0.208665 -0.39791 0.643077" quat="0.760647 -0.0426601 -0.184289 0.620994" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0590208 0.0199994 0.001" pos="0.184613 -0.256525 0.482639" quat="0.489413 -0.382349 0.0543062 0.78188" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0624592 0.0250732 0.001" pos="0.204321 -0.723345 0.537396" quat="0.772761 -0.177722 0.275056 -0.543691" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100873 0.042298 0.001" pos="0.286569 -0.798352 0.489479" quat="0.881116 0.361409 0.177427 -0.248069" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111931 0.0499288 0.001" pos="0.0704073 -0.872682 0.586114" quat="0.338015 -0.0863743 0.0912568 -0.932715" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0792522 0.0259419 0.001" pos="0.233231 -0.635285 0.635695" quat="0.869329 0.252399 -0.235617 0.353619" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0525701 0.0217533 0.001" pos="-0.281869 -0.491094 0.51001" quat="0.506082 -0.138736 0.520452 0.673619" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0721833 0.0315303 0.001" pos="-0.157556 -0.446457 0.636003" quat="0.882147 0.108256 -0.261125 0.376711" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.121846 0.0396781 0.001" pos="0.142768 -0.212188 0.457139" quat="0.527378 -0.0967431 0.363293 0.761926" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0862167 0.0296583 0.001" pos="0.271705 -0.691077 0.590799" quat="0.861135 -0.276387 0.12472 -0.408046" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110135 0.0378356 0.001" pos="-0.309134 -0.476124 0.461699" quat="0.425455 -0.26798 0.417532 0.756863" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0599072 0.0230995 0.001" pos="0.22534 -0.269113 0.474832" quat="0.685558 -0.443214 0.168386 0.552465" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.078777 0.0351801 0.001" pos="0.209432 -0.584875 0.50113" quat="0.804594 0.479175 0.313884 0.156514" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110922 0.047194 0.001" pos="-0.330476 -0.390567 0.561906" quat="0.474538 0.264759 0.307128 0.781274" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0640597 0.0227597 0.001" pos="0.190713 -0.61948 0.610421" quat="0.84729 0.203449 -0.330524 0.362577" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118021 0.046685 0.001" pos="0.290851 -0.579311 0.536275" quat="0.855693 0.391504 0.161719 -0.297255" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119168 0.0462042 0.001" pos="-0.341268 -0.559158 0.445944" quat="0.388309 0.280322 0.38235 -0.790218" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0553408 0.0169678 0.001" pos="-0.286711 -0.65297 0.549933" quat="0.574026 0.0456885 0.464581 -0.672734" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0991177 0.0336288 0.001" pos="0.316284 -0.288768 0.55642" quat="0.955899 -0.210055 -0.201085 0.0412114" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0723082 0.0264331 0.001" pos="-0.163265 -0.449021 0.655007" quat="0.652961 0.615761 -0.0378826 0.439368" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0422345 0.0185379 0.001" pos="-0.276088 -0.5888 0.646" quat="0.364294 0.503109 -0.301124 0.72353" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0557992 0.016876 0.001" pos="0.192263 -0.747812 0.622281" quat="0.634109 0.216541 -0.600788 0.435969" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.097015 0.040016 0.001" pos="-0.320745 -0.46788 0.570724" quat="0.138376 -0.141214 0.110205 0.974046" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0545427 0.0223694 0.001" pos="0.261249 -0.652818 0.570449" quat="0.886957 0.311989 0.0401989 -0.338164" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0579679 0.0184395 0.001" pos="0.125196 -0.727981 0.594189" quat="0.491211 0.0680962 -0.462044 -0.735248" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.120991 0.0406053 0.001" pos="0.0836514 -0.277131 0.530039" quat="0.298936 0.150237 0.200264 0.920848" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0880485 0.0346993 0.001" pos="0.24684 -0.684729 0.534832" quat="0.869921 0.348322 0.00484105 -0.349121" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0656711 0.0207806 0.001" pos="0.185435 -0.851052 0.561423" quat="0.57793 0.218967 -0.284119 -0.733026" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0973077 0.0383986 0.001" pos="0.307098 -0.727028 0.560416" quat="0.940476 0.269 0.0589168 0.19918" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0726348 0.0270747 0.001" pos="0.284509 -0.301509 0.528941" quat="0.99159 0.0685702 -0.00785772 0.109481" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111232 0.0459782 0.001" pos="0.256706 -0.500887 0.558276" quat="0.829969 0.0687309 0.194703 0.518188" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0420547 0.015 0.001" pos="-0.278737 -0.566994 0.536799" quat="0.33348 0.155537 0.0122647 -0.929758" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0820736 0.0271542 0.001" pos="0.261153 -0.573639 0.556436" quat="0.906051 0.209356 0.214678 -0.298588" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0482819 0.0154302 0.001" pos="-0.307675 -0.556082 0.547243" quat="0.433125 0.113097 -0.257857 -0.856225" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.09808 0.0363567 0.001" pos="0.244064 -0.375055 0.622244" quat="0.850818 0.0524173 -0.0768666 0.517158" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0833018 0.0350363 0.001" pos="0.0596452 -0.461253 0.67627" quat="0.0421139 -0.213202 -0.164509 -0.962137" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0407901 0.015 0.001" pos="0.159299 -0.51249 0.634251" quat="0.347434 -0.249403 0.153264 -0.890841" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0464907 0.016618 0.001" pos="0.142731 -0.821695 0.522737" quat="0.480568 0.385211 -0.265508 -0.741736" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.12095 0.0472985 0.001" pos="0.138332 -0.523553 0.726933" quat="0.115823 0.565955 -0.152559 0.801876" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0670644 0.0297358 0.001" pos="0.16724 -0.870716 0.526243" quat="0.603876 0.278204 0.0127601 -0.746842" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0410833 0.015 0.001" pos="0.271495 -0.488751 0.599764" quat="0.857807 -0.164478 -0.260416 -0.411458" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0704333 0.0224218 0.001" pos="0.273181 -0.456338 0.589671" quat="0.992978 0.025703 -0.0519602 0.103122" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0713185 0.0215634 0.001" pos="0.16302 -0.398734 0.656292" quat="0.391785 0.389862 0.357833 0.75264" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0618917 0.0198634 0.001" pos="-0.241005 -0.59755 0.631421" quat="0.614461 -0.415112 -0.0239427 -0.670483" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116326 0.038608 0.001" pos="-0.335543 -0.41598 0.466607" quat="0.374809 -0.386778 -0.0540538 0.840833" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.108999 0.0388202 0.001" pos="-0.342393 -0.534135 0.65517" quat="0.348094 0.213876 -0.216507 0.886686" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0763181 0.0291973 0.001" pos="-0.320237 -0.431717 0.585329" quat="0.521065 -0.102001 -0.534589 0.657496" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.11964 0.0456302 0.001" pos="0.140334 -0.900029 0.491998" quat="0.575249 -0.254375 0.569089 -0.529641" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0778292 0.032104 0.001" pos="-0.321469 -0.545807 0.561217" quat="0.203248 0.0453417 0.495818 0.843089" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0565432 0.0203464 0.001" pos="0.0942097 -0.780105 0.501234" quat="0.333934 0.178324 -0.477008 -0.793191" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0500799 0.0193778 0.001" pos="0.209409 -0.284701 0.45783" quat="0.641135 -0.33258 0.325788 0.610081" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0457831 0.0189025 0.001" pos="0.168112 -0.280215 0.529036" quat="0.382617 0.215095 0.108525 0.891942" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0581599 0.0230961 0.001" pos="0.221967 -0.644076 0.519014" quat="0.907638 -0.298701 0.290041 -0.0533676" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0660316 0.0243406 0.001" pos="-0.314156 -0.432884 0.564993" quat="0.325972 0.43069 0.523943 0.658583" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0955585 0.0323185 0.001" pos="0.183839 -0.236875 0.452661" quat="0.602507 -0.251775 0.272304 0.706714" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0936245 0.0291083 0.001" pos="0.222069 -0.239719 0.450736" quat="0.770074 0.0405048 0.499249 0.395089" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123894 0.0429275 0.001" pos="0.171408 -0.636689 0.703686" quat="0.715696 0.129777 -0.622222 0.289443" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0538569 0.0167784 0.001" pos="0.115779 -0.816589 0.565923" quat="0.330043 -0.108726 -0.20408 -0.915206" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0564799 0.0206911 0.001" pos="0.131989 -0.456722 0.651958" quat="0.196314 0.118584 -0.437343 0.869558" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.060912 0.0272763 0.001" pos="0.202412 -0.652325 0.648865" quat="0.552478 -0.472289 -0.237041 -0.644611" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0910784 0.0385069 0.001" pos="-0.283176 -0.449057 0.627251" quat="0.51833 0.160097 -0.178894 0.820792" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0476109 0.0165149 0.001" pos="0.12731 -0.776177 0.616261" quat="0.0115136 0.450245 0.13662 0.882316" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0650739 0.0240973 0.001" pos="0.14479 -0.806139 0.587655" quat="0.465022 -0.159854 -0.37974 -0.78358" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0799064 0.0352095 0.001" pos="-0.233057 -0.580862 0.668367" quat="0.74647 -0.158331 -0.489216 -0.422352" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0427506 0.0154111 0.001" pos="0.293975 -0.478115 0.54514" quat="0.92268 -0.1847 0.27652 -0.195151" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.115284 0.05 0.001" pos="0.286331 -0.723928 0.521583" quat="0.953664 -0.0199406 0.267967 -0.135354" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0457134 0.015 0.001" pos="0.0969656 -0.499495 0.622313" quat="0.172109 -0.301263 0.0345684 -0.937243" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117575 0.0391647 0.001" pos="0.0771688 -0.873328 0.537807" quat="0.435796 0.0358267 0.00903456 -0.899287" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0732111 0.0234852 0.001" pos="0.266179 -0.362311 0.593238" quat="0.698071 0.233452 0.0738876 0.672858" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0521105 0.0196703 0.001" pos="0.196905 -0.826078 0.506613" quat="0.804257 -0.26669 0.431963 -0.308958" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.097945 0.0311069 0.001" pos="0.228293 -0.61556 0.548992" quat="0.668065 0.507757 -0.0884117 -0.536707" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0425947 0.015 0.001" pos="0.141448 -0.841027 0.561074" quat="0.531948 0.00819209 0.189954 -0.825155" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0967268 0.0293258 0.001" pos="0.307832 -0.517842 0.64018" quat="0.609671 -0.618671 -0.00406384 -0.49551" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0966354 0.0344414 0.001" pos="0.0759564 -0.775127 0.622441" quat="-0.171362 -0.311893 0.502601 -0.787877" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0693128 0.0220741 0.001" pos="0.160671 -0.525954 0.683487" quat="-0.0857824 0.574691 0.144011 0.80102" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100545 0.0405447 0.001" pos="-0.279474 -0.40163 0.575881" quat="0.439302 -0.194948 -0.103101 0.87085" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0623103 0.0197304 0.001" pos="-0.302638 -0.555148 0.630354" quat="0.370475 0.218812 -0.280656 0.857964" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0643022 0.0202297 0.001" pos="-0.318692 -0.579406 0.577949" quat="0.392734 0.079388 -0.415075 -0.816805" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123921 0.0465149 0.001" pos="0.309952 -0.252533 0.46597" quat="0.888227 -0.318527 0.158151 0.29083" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103976 0.0425079 0.001" pos="0.30172 -0.503762 0.573937" quat="0.931272 0.318622 0.166029 0.0603842" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.104901 0.0398894 0.001" pos="-0.224674 -0.376389 0.59836" quat="0.655399 -0.173654 -0.174476 0.714041" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0527236 0.020083 0.001" pos="0.194146 -0.820781 0.51703" quat="0.671118 0.333257 -0.0850617 -0.656738" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0651199 0.0278181 0.001" pos="-0.292764 -0.565048 0.571568" quat="0.443139 0.0431135 -0.487045 -0.75137" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0504946 0.0221951 0.001" pos="0.223364 -0.774002 0.514495" quat="0.979491 -0.148862 0.106096 -0.0847414" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0529528 0.0164351 0.001" pos="0.192003 -0.781992 0.472217" quat="0.822088 0.358365 0.115157 -0.427182" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0459568 0.0196766 0.001" pos="0.191206 -0.839983 0.547644" quat="0.823014 0.160604 0.15573 -0.522113" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.108947 0.0466138 0.001" pos="0.155584 -0.785579 0.673988" quat="0.0842554 -0.54374 -0.0334661 -0.834343" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0890656 0.0312827 0.001" pos="0.332188 -0.481958 0.512406" quat="0.938154 0.00917933 0.303864 -0.165682" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0740181 0.0270308 0.001" pos="0.189515 -0.728689 0.597642" quat="0.723134 -0.0859273 -0.253717 -0.636649" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0496704 0.0201444 0.001" pos="0.189118 -0.611345 0.646945" quat="-0.07768 0.648946 0.134468 0.744818" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.090173 0.0296453 0.001" pos="0.178526 -0.373953 0.649304" quat="0.646964 0.0374197 -0.168506 0.742727" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0648408 0.0256115 0.001" pos="0.257857 -0.621893 0.52092" quat="0.932614 -0.10027 0.244276 0.245981" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0688713 0.0221778 0.001" pos="-0.298422 -0.52715 0.524221" quat="0.062756 -0.299257 0.126837 0.94362" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0704073 0.0250079 0.001" pos="-0.281128 -0.666153 0.541779" quat="0.565674 0.220832 0.183536 -0.773021" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116663 0.0374905 0.001" pos="0.0454331 -0.502354 0.702806" quat="0.156946 -0.291139 0.0255601 -0.943373" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0940046 0.0355621 0.001" pos="0.263286 -0.344137 0.568495" quat="0.705176 0.272372 0.242468 0.608071" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0931752 0.0361782 0.001" pos="-0.334422 -0.541988 0.643156" quat="0.371663 0.133188 -0.363982 0.84359" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0993329 0.0374513 0.001" pos="0.296046 -0.677496 0.556747" quat="0.882915 0.325917 0.0412819 -0.335464" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0811131 0.0333722 0.001" pos="-0.331023 -0.575417 0.576185" quat="0.419783 -0.148141 -0.0616332 -0.89333" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0521491 0.0209015 0.001" pos="0.219 -0.644099 0.557082" quat="0.982679 -0.122282 0.00267722 0.139217" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0797229 -0.304961 0.3" quat="0.977188 0 0 -0.212378" material="board"/>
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
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0302771 -0.344961 0.549744" quat="0.988326 0.0570254 0.141278 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198899 0.0198899 0.0193846" pos="0 0 -0.00713257" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130192 0.0130192 0.0171373" pos="0 0 0.00937982" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245171 0.00187108 -0.000331442 0.0514625" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00187108 -0.000331442 0.0514625 0.00748432 -0.00132577 0.078408" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00748432 -0.00132577 0.078408 0.0168397 -0.00298297 0.105353" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0503791 -0.0272955 0.504387" xyaxes="-0.998912 0.0466341 0 0.00725513 0.155406 0.987824" fovy="69.4"/>
  </worldbody>
</mujoco>
