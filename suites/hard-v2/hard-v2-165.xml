<mujoco model="hard-v2-165">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279619" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279619 -0.0257503 -0.471173 0.407577" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0257503 -0.471173 0.407577 -0.00626359 -0.457761 0.509297" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.00626359 -0.457761 0.509297 0.0194683 -0.420849 0.565894" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.00626359 -0.457761 0.509297 0.0142855 -0.418773 0.554117" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0257503 -0.471173 0.407577 0.00353147 -0.436413 0.491613" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.00353147 -0.436413 0.491613 0.0286221 -0.395329 0.525772" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.00353147 -0.436413 0.491613 0.00209005 -0.432969 0.554584" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.00353147 -0.436413 0.491613 0.00711476 -0.385183 0.525713" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0257503 -0.471173 0.407577 -0.0779421 -0.3966 0.437711" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0779421 -0.3966 0.437711 -0.0861151 -0.337514 0.455773" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0779421 -0.3966 0.437711 -0.102262 -0.363568 0.481476" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0779421 -0.3966 0.437711 -0.102365 -0.324401 0.442991" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.279619 -0.0876959 -0.553653 0.517849" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0876959 -0.553653 0.517849 -0.089468 -0.590939 0.67469" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.089468 -0.590939 0.67469 -0.0412321 -0.612014 0.787419" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.089468 -0.590939 0.67469 -0.136819 -0.633103 0.764351" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.089468 -0.590939 0.67469 -0.0562577 -0.607428 0.773943" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0876959 -0.553653 0.517849 -0.104107 -0.572014 0.684568" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.104107 -0.572014 0.684568 -0.103598 -0.537739 0.800756" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.104107 -0.572014 0.684568 -0.123798 -0.538118 0.794475" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.279619 0.0326503 -0.571557 0.403128" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0326503 -0.571557 0.403128 0.0497509 -0.677736 0.422406" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0497509 -0.677736 0.422406 0.0737179 -0.758222 0.398806" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0497509 -0.677736 0.422406 0.0972076 -0.730133 0.444765" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0497509 -0.677736 0.422406 0.0243043 -0.74427 0.437654" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0326503 -0.571557 0.403128 -0.00935107 -0.644447 0.466173" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.00935107 -0.644447 0.466173 -0.0424106 -0.664823 0.524741" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.00935107 -0.644447 0.466173 -0.0366019 -0.719319 0.478971" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.00935107 -0.644447 0.466173 0.00351522 -0.690526 0.512004" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0326503 -0.571557 0.403128 0.0157251 -0.66731 0.460034" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0157251 -0.66731 0.460034 0.037655 -0.746385 0.495335" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0157251 -0.66731 0.460034 -0.01951 -0.737618 0.489999" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.279619 0.0649317 -0.48493 0.406177" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0649317 -0.48493 0.406177 0.0672013 -0.416012 0.491741" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0672013 -0.416012 0.491741 0.0675345 -0.348723 0.520559" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0672013 -0.416012 0.491741 0.108895 -0.372756 0.539971" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0672013 -0.416012 0.491741 0.04509 -0.346274 0.535342" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0649317 -0.48493 0.406177 0.0982576 -0.420334 0.457307" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.0982576 -0.420334 0.457307 0.125104 -0.388123 0.509682" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.0982576 -0.420334 0.457307 0.134796 -0.403353 0.507896" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.103872 -0.556202 0.73817 0.0580315 -0.351292 0.677012" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0669489 0.0245902 0.001" pos="0.0839134 -0.431592 0.519795" quat="0.984342 0.157407 0.0669256 0.0426083" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0600898 0.0212848 0.001" pos="0.071837 -0.412464 0.57303" quat="0.974732 0.11944 -0.109656 0.153645" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0781765 0.0280669 0.001" pos="-0.0715199 -0.684782 0.799491" quat="0.840015 -0.348515 -0.110754 -0.400806" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0600222 0.0248643 0.001" pos="0.00990346 -0.767 0.452682" quat="0.8162 0.352332 0.00572231 -0.457872" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116967 0.0368724 0.001" pos="0.0725843 -0.281324 0.431527" quat="0.646955 -0.371365 0.0832773 0.660759" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.12176 0.0381733 0.001" pos="0.0123352 -0.466442 0.814154" quat="0.930984 -0.239006 -0.116795 0.250006" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0933766 0.0332933 0.001" pos="0.0676248 -0.373057 0.623132" quat="0.490051 0.563558 -0.4135 0.520836" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0994789 0.0327667 0.001" pos="-0.0348001 -0.249953 0.394392" quat="0.883986 0.0674051 0.266711 0.37801" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0741217 0.032557 0.001" pos="0.0651182 -0.459485 0.614955" quat="0.866662 -0.184619 -0.323032 -0.33236" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.040402 0.015 0.001" pos="-0.0042077 -0.588451 0.774165" quat="0.983568 -0.0483973 -0.010586 0.173607" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.109103 0.042461 0.001" pos="-0.243009 -0.571404 0.782208" quat="0.258661 0.0725896 -0.00782722 0.963205" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0595469 0.0248063 0.001" pos="-0.0376504 -0.605209 0.563442" quat="0.613385 0.340172 -0.15249 0.696268" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0824694 0.0262025 0.001" pos="-0.0773356 -0.701748 0.539067" quat="0.0159507 0.344631 0.00216316 0.9386" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0726074 0.0316806 0.001" pos="0.0111942 -0.317171 0.470643" quat="0.705962 -0.157797 0.306976 0.618452" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0400941 0.0171428 0.001" pos="-0.0960426 -0.572655 0.827219" quat="0.857655 -0.127759 -0.285706 -0.408017" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100545 0.0354296 0.001" pos="0.114936 -0.292597 0.518813" quat="0.65249 0.103915 -0.000560311 0.750639" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117123 0.0439331 0.001" pos="0.0990077 -0.830866 0.360025" quat="0.64703 0.30226 0.176912 -0.677269" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0496946 0.0222178 0.001" pos="-0.00409732 -0.32201 0.503766" quat="0.251879 -0.216386 0.086946 0.939241" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106977 0.045921 0.001" pos="-0.0597605 -0.404854 0.611804" quat="-0.270436 0.400018 0.529949 0.69714" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0922732 0.0370076 0.001" pos="0.0604407 -0.830908 0.444748" quat="0.567496 -0.0811081 0.116065 -0.81111" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0472845 0.015 0.001" pos="-0.174045 -0.58738 0.746611" quat="0.285686 0.00185905 -0.287926 0.914045" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0743012 0.0313001 0.001" pos="-0.000977508 -0.541347 0.768598" quat="0.846447 -0.360255 -0.229637 0.317822" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0971794 0.0402444 0.001" pos="-0.0519677 -0.609019 0.83091" quat="0.789467 -0.416499 -0.146382 -0.42643" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0823717 0.0339658 0.001" pos="-0.0659916 -0.329447 0.499322" quat="0.302393 -0.186567 -0.170707 0.919027" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0687765 0.0220073 0.001" pos="-0.183593 -0.527963 0.786929" quat="0.0271729 0.150437 0.606574 0.780191" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0942838 0.0423715 0.001" pos="-0.0273553 -0.453655 0.65745" quat="0.413843 -0.347034 -0.444339 -0.714748" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0599217 0.0268205 0.001" pos="-0.0871833 -0.660379 0.820419" quat="0.241811 -0.373316 0.330742 -0.832329" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.050301 0.0208222 0.001" pos="0.0585429 -0.663857 0.48303" quat="0.996057 -0.0523413 -0.0370127 -0.0613216" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0435841 0.0154828 0.001" pos="-0.0449487 -0.359051 0.531929" quat="0.235041 -0.0201831 -0.304917 0.922699" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0929244 0.0293748 0.001" pos="-0.0422155 -0.504163 0.776153" quat="0.722151 0.3169 0.0201367 0.614546" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.124973 0.042628 0.001" pos="0.154022 -0.43814 0.545067" quat="0.891401 0.426574 -0.14481 -0.0496863" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.062516 0.0249956 0.001" pos="0.0704583 -0.385156 0.524183" quat="0.930281 -0.0367738 0.187275 0.313293" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0732849 0.0254402 0.001" pos="-0.0496788 -0.517582 0.72791" quat="0.816788 -0.0213978 -0.217782 0.533826" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0642434 0.0247993 0.001" pos="-0.113448 -0.312077 0.39117" quat="0.434657 -0.350354 0.210214 0.802581" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0702536 0.0230779 0.001" pos="-0.156132 -0.319658 0.435927" quat="0.314637 -0.246759 -0.00803659 0.916542" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0973947 0.0382529 0.001" pos="-0.201255 -0.40686 0.486644" quat="0.167986 -0.0412014 -0.219546 -0.960147" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0864711 0.0277697 0.001" pos="-0.00155234 -0.29896 0.464031" quat="0.412013 -0.279741 0.169355 0.850476" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0467266 0.0179629 0.001" pos="-0.106853 -0.318712 0.510787" quat="0.161972 0.552977 0.0362712 0.816496" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119213 0.046823 0.001" pos="-0.0531179 -0.3441 0.521135" quat="0.226489 0.012361 -0.314079 0.921903" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.049229 0.0170752 0.001" pos="0.120133 -0.315373 0.504856" quat="0.870444 -0.389601 0.00578445 0.300839" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0846949 0.0254483 0.001" pos="-0.0154592 -0.364545 0.544224" quat="0.260324 0.131184 -0.429177 0.854885" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0620227 0.0227886 0.001" pos="0.0885607 -0.431798 0.507324" quat="0.98253 0.173396 -0.035597 -0.0574563" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0657919 0.0227385 0.001" pos="-0.0161721 -0.540363 0.78283" quat="0.84317 -0.241151 -0.256007 0.406659" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0438848 0.0153034 0.001" pos="0.0038598 -0.383029 0.540796" quat="0.0469553 -0.233176 -0.118114 -0.964092" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11821 0.05 0.001" pos="-0.128297 -0.569114 0.533682" quat="0.372043 0.0747605 -0.0648398 0.922925" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0526624 0.01792 0.001" pos="0.0987767 -0.350896 0.513931" quat="0.544995 0.193766 -0.0482187 0.814316" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0550139 0.019892 0.001" pos="0.0363517 -0.760606 0.563877" quat="0.641185 -0.28209 -0.581224 -0.414109" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0584124 0.0195127 0.001" pos="-0.050409 -0.576808 0.832912" quat="0.902442 -0.218765 -0.161703 -0.334055" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105947 0.0364134 0.001" pos="0.110188 -0.326561 0.501891" quat="0.891223 0.363083 0.189788 0.194607" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118811 0.0422573 0.001" pos="-0.0356142 -0.440842 0.808117" quat="0.803656 -0.422654 -0.267707 0.322233" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0987602 0.0428938 0.001" pos="0.136759 -0.741099 0.5331" quat="0.937188 0.278692 -0.209607 0.00859683" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.078696 0.0243279 0.001" pos="0.0858801 -0.404861 0.550239" quat="0.958811 0.11321 -0.242485 0.0952202" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0682735 0.026531 0.001" pos="-0.0364613 -0.353012 0.556612" quat="0.410878 -0.165961 -0.371624 0.815801" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0920474 0.0402929 0.001" pos="-0.20639 -0.302096 0.431148" quat="0.0785581 -0.0891196 -0.34998 0.929193" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0760606 0.028689 0.001" pos="-0.0124022 -0.287066 0.450035" quat="0.866264 0.389486 0.152481 0.273199" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103362 0.0458715 0.001" pos="0.220902 -0.448273 0.53423" quat="0.943589 0.172872 -0.181686 -0.216209" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0718269 0.0287076 0.001" pos="-0.133479 -0.719312 0.754567" quat="0.698182 0.178264 -0.0946799 -0.686877" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0984106 0.0345822 0.001" pos="-0.204899 -0.506923 0.753561" quat="0.232039 0.0274294 -0.17625 0.956212" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0903594 0.0402519 0.001" pos="0.0916208 -0.411754 0.559761" quat="0.924825 -0.24064 -0.293577 -0.0245625" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0598531 0.0235216 0.001" pos="0.140086 -0.342823 0.482716" quat="0.837842 -0.30289 0.189368 0.412819" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0886725 0.035851 0.001" pos="0.0399451 -0.634416 0.753804" quat="0.987465 0.0497101 0.0501405 -0.141164" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0972154 0.0332078 0.001" pos="-0.106973 -0.57937 0.554294" quat="0.400951 0.208496 0.0969305 0.886776" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0850005 0.0258194 0.001" pos="0.128783 -0.324065 0.595664" quat="0.885567 -0.148359 -0.435158 0.0663144" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.09296 0.0412903 0.001" pos="-0.0983283 -0.43124 0.791244" quat="0.723223 -0.0378835 -0.00108285 0.689574" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0916711 0.0370496 0.001" pos="0.107093 -0.68945 0.537485" quat="0.863735 0.489348 -0.102174 0.0637276" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0612997 0.0210322 0.001" pos="-0.00812392 -0.748428 0.421207" quat="0.748138 0.280968 0.275142 -0.534457" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105009 0.0420357 0.001" pos="0.194671 -0.303027 0.461502" quat="0.837534 0.297281 0.346297 0.300397" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0651763 0.0274168 0.001" pos="0.0333655 -0.373657 0.502718" quat="0.823116 0.0257545 0.250031 0.509216" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0801383 0.0317595 0.001" pos="0.0719654 -0.388706 0.61651" quat="0.17991 -0.587104 -0.2156 -0.759248" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0477998 0.015 0.001" pos="-0.0247428 -0.672229 0.785151" quat="0.776734 -0.179239 0.145937 -0.585884" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0617956 0.0263571 0.001" pos="-0.144208 -0.479048 0.747154" quat="0.523497 -0.216496 -0.231162 0.790977" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.105239 0.0399586 0.001" pos="0.0367792 -0.294336 0.461031" quat="0.595397 -0.423583 -0.0329602 0.681904" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.08621 0.0373237 0.001" pos="-0.0137014 -0.492938 0.813207" quat="0.87783 0.416559 0.040463 0.232927" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0469969 0.0201442 0.001" pos="0.0840435 -0.305161 0.516479" quat="0.879516 -0.155421 0.0572478 0.446114" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0869841 0.0344863 0.001" pos="0.0692567 -0.803138 0.419063" quat="0.787242 0.205646 0.336669 -0.473934" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.12271 0.0412558 0.001" pos="0.197948 -0.789472 0.348266" quat="0.956038 -0.192481 0.207425 -0.076918" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0415362 0.0174082 0.001" pos="0.0353252 -0.359733 0.470002" quat="0.367386 -0.286678 0.0543812 0.883112" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.062752 0.0207195 0.001" pos="0.0336246 -0.592242 0.780284" quat="0.990628 -0.006187 0.045512 0.128637" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0643651 0.0275555 0.001" pos="-0.203375 -0.615523 0.730698" quat="0.0083122 -0.0863967 -0.441906 0.892853" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0658457 0.0227361 0.001" pos="0.00648961 -0.783756 0.369993" quat="0.479763 0.39572 0.258766 -0.739103" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0560522 0.0169275 0.001" pos="0.137038 -0.790049 0.403905" quat="0.934798 -0.267847 0.0279696 -0.231578" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0563829 0.0186007 0.001" pos="-0.074224 -0.726321 0.507377" quat="0.516482 0.102027 0.0680742 -0.847468" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0815264 0.0305306 0.001" pos="0.0201692 -0.809542 0.337031" quat="0.470515 0.0351716 0.634313 -0.612393" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120683 0.05 0.001" pos="-0.0575624 -0.618281 0.873477" quat="0.889821 0.0168732 -0.450604 0.0699259" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0544509 0.0237364 0.001" pos="-0.0682912 -0.660216 0.726517" quat="0.803978 0.3533 -0.334628 -0.341792" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0428656 0.015 0.001" pos="-0.149863 -0.574061 0.748198" quat="0.385597 0.238128 0.0190781 0.891205" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0456415 0.0156028 0.001" pos="-0.0633178 -0.543912 0.787162" quat="0.973887 0.0245392 -0.221329 0.0442235" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0868347 0.0374172 0.001" pos="-0.191724 -0.319509 0.462687" quat="0.154474 0.0573612 -0.328415 0.930049" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0741143 0.0223528 0.001" pos="-0.138717 -0.31205 0.523048" quat="-0.0623648 0.448302 0.427559 0.782515" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.104955 0.0394704 0.001" pos="-0.0511491 -0.255877 0.476137" quat="0.841046 0.0461356 0.048282 0.536826" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.104261 0.0366718 0.001" pos="-0.120279 -0.702194 0.473497" quat="0.0063531 0.00273846 0.0897581 -0.99594" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0968003 0.0299048 0.001" pos="0.137266 -0.306746 0.561598" quat="0.913663 -0.219166 -0.248501 0.235443" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118462 0.05 0.001" pos="-0.128465 -0.731909 0.566772" quat="0.00582879 0.302681 0.0512422 0.951695" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0757261 0.0293938 0.001" pos="-0.046655 -0.75305 0.512966" quat="0.638972 0.224833 -0.197102 -0.708743" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0623238 0.0203145 0.001" pos="0.0495043 -0.488123 0.575275" quat="0.89068 -0.0242295 -0.305107 -0.336172" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0798175 0.028149 0.001" pos="-0.0872139 -0.736873 0.432899" quat="0.239141 0.160074 0.497295 -0.818465" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0530335 0.0215772 0.001" pos="0.0548013 -0.653261 0.520184" quat="0.922327 -0.278003 -0.267775 0.0179732" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0752757 0.0300972 0.001" pos="-0.101592 -0.683827 0.442423" quat="0.0594968 0.173291 -0.225305 -0.956905" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0837636 0.0324333 0.001" pos="-0.025361 -0.301375 0.484405" quat="0.0820368 -0.3643 -0.478705 0.794605" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0652655 0.0200445 0.001" pos="0.152332 -0.414986 0.591609" quat="0.753678 -0.456045 -0.167224 -0.442752" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.114247 0.0424884 0.001" pos="-0.0641956 -0.262688 0.355481" quat="0.579238 -0.495867 0.111238 0.637358" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0821561 0.0338124 0.001" pos="-0.0618156 -0.753264 0.403153" quat="0.147331 0.128295 0.322975 -0.926024" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.089222 0.0321881 0.001" pos="-0.0365396 -0.771002 0.546287" quat="0.269304 -0.324038 -0.0166846 -0.906751" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0473461 0.0175386 0.001" pos="-0.00177009 -0.696031 0.55901" quat="0.844348 -0.323448 -0.198118 -0.378427" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0432611 0.0193367 0.001" pos="-0.135685 -0.342646 0.466252" quat="0.180129 0.122953 -0.175562 0.960007" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0869918 0.0340547 0.001" pos="0.134532 -0.747959 0.357985" quat="0.828101 0.276666 0.358056 -0.330908" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.117487 0.0396023 0.001" pos="-0.151381 -0.414225 0.797062" quat="0.514252 0.234973 0.365069 0.739633" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.088878 0.0384757 0.001" pos="-0.189409 -0.584239 0.824598" quat="0.173655 -0.239128 0.14395 -0.944426" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0444661 0.0196662 0.001" pos="-0.0753638 -0.713851 0.509861" quat="0.0183685 -0.333749 0.326939 -0.88396" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0975421 0.0307344 0.001" pos="-0.0634696 -0.360457 0.612153" quat="0.211147 0.294859 0.27158 0.891471" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0562416 0.0220749 0.001" pos="0.0130712 -0.462341 0.602509" quat="0.718891 -0.163208 -0.536997 -0.410113" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.104309 0.0320728 0.001" pos="-0.0242069 -0.775184 0.379353" quat="0.572117 0.453447 0.194937 -0.655033" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0600508 0.0185207 0.001" pos="-0.0559887 -0.735678 0.519299" quat="0.321828 0.00150325 -0.155372 -0.933961" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0548735 0.024467 0.001" pos="0.0802854 -0.77115 0.330454" quat="0.712515 0.198289 0.603583 -0.297812" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.107933 0.047718 0.001" pos="-0.222285 -0.528325 0.826384" quat="-0.0462037 0.123355 0.639105 0.757755" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0720628 0.0303936 0.001" pos="-0.114389 -0.533445 0.754531" quat="0.496349 0.227644 -0.196942 0.814266" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0544633 0.01729 0.001" pos="0.178957 -0.424791 0.533776" quat="0.926667 -0.17006 -0.130486 -0.308775" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118666 0.05 0.001" pos="-0.0155121 -0.805245 0.326668" quat="0.526285 0.265935 0.444177 -0.674544" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0724734 -0.302406 0.3" quat="0.962711 0 0 -0.270531" material="board"/>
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
    <body name="avocado" pos="0.0375266 -0.342406 0.574745" quat="0.994513 0.104157 0.00971632 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.018138 0.018138 0.0182987" pos="0 0 -0.00479865" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132986 0.0132986 0.0167868" pos="0 0 0.00631055" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0210973 0.00205629 0.0013928 0.0481536" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00205629 0.0013928 0.0481536 0.00822517 0.00557119 0.0752098" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00822517 0.00557119 0.0752098 0.0185066 0.0125352 0.102266" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.005427 -0.0622883 0.548136" xyaxes="-0.989691 -0.143216 0 -0.0224972 0.155466 0.987585" fovy="69.4"/>
  </worldbody>
</mujoco>
