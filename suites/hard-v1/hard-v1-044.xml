<mujoco model="hard-v1-044">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.3387" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.3387 0.0600736 -0.453341 0.48749" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0600736 -0.453341 0.48749 0.0680092 -0.358402 0.539944" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0680092 -0.358402 0.539944 0.0943802 -0.283661 0.538566" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0680092 -0.358402 0.539944 0.0473303 -0.304312 0.590245" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0680092 -0.358402 0.539944 0.0931377 -0.312501 0.593525" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0600736 -0.453341 0.48749 0.0569144 -0.374945 0.577689" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0569144 -0.374945 0.577689 0.0239416 -0.321885 0.617215" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0569144 -0.374945 0.577689 0.0740612 -0.345662 0.652036" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0569144 -0.374945 0.577689 0.0748916 -0.342365 0.646676" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0600736 -0.453341 0.48749 0.15721 -0.388661 0.533789" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.15721 -0.388661 0.533789 0.240692 -0.338657 0.522004" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.15721 -0.388661 0.533789 0.2513 -0.371984 0.560901" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.3387 -0.0715519 -0.449116 0.565766" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0715519 -0.449116 0.565766 -0.182184 -0.372205 0.671618" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.182184 -0.372205 0.671618 -0.2915 -0.375678 0.754185" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.182184 -0.372205 0.671618 -0.213086 -0.307812 0.782511" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.182184 -0.372205 0.671618 -0.210292 -0.310546 0.77502" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0715519 -0.449116 0.565766 -0.104094 -0.44025 0.723794" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.104094 -0.44025 0.723794 -0.105097 -0.388997 0.832839" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.104094 -0.44025 0.723794 -0.145636 -0.463772 0.817666" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.104094 -0.44025 0.723794 -0.182826 -0.401817 0.806786" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0715519 -0.449116 0.565766 -0.0721044 -0.378607 0.706349" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0721044 -0.378607 0.706349 -0.10657 -0.304711 0.757762" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0721044 -0.378607 0.706349 -0.121262 -0.349838 0.792994" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0721044 -0.378607 0.706349 -0.0832788 -0.298802 0.763525" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.3387 -0.0834707 -0.552836 0.536489" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0834707 -0.552836 0.536489 -0.174372 -0.514217 0.635941" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.174372 -0.514217 0.635941 -0.207054 -0.51363 0.73957" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.174372 -0.514217 0.635941 -0.260438 -0.466705 0.662619" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0834707 -0.552836 0.536489 -0.177977 -0.656497 0.646919" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.177977 -0.656497 0.646919 -0.266985 -0.679823 0.753969" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.177977 -0.656497 0.646919 -0.258142 -0.657854 0.728834" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.177977 -0.656497 0.646919 -0.279061 -0.684707 0.704095" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.3387 0.0134603 -0.573728 0.487393" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0134603 -0.573728 0.487393 0.0118934 -0.552861 0.606488" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0118934 -0.552861 0.606488 0.0397304 -0.56156 0.686619" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0118934 -0.552861 0.606488 -0.004951 -0.51363 0.672765" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0118934 -0.552861 0.606488 0.00600296 -0.567442 0.68492" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0134603 -0.573728 0.487393 -0.00354471 -0.557205 0.585839" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.00354471 -0.557205 0.585839 -0.0397763 -0.523577 0.64703" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.00354471 -0.557205 0.585839 -0.021515 -0.509118 0.639797" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.00354471 -0.557205 0.585839 -0.0398587 -0.531753 0.63478" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.3387 0.0839092 -0.537387 0.530382" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0839092 -0.537387 0.530382 0.151904 -0.455919 0.657831" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.151904 -0.455919 0.657831 0.241728 -0.400174 0.702275" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.151904 -0.455919 0.657831 0.215965 -0.433104 0.76231" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0839092 -0.537387 0.530382 0.173303 -0.471163 0.608163" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.173303 -0.471163 0.608163 0.20185 -0.423111 0.699942" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.173303 -0.471163 0.608163 0.260851 -0.463187 0.64986" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.0839092 -0.537387 0.530382 0.201946 -0.561459 0.586855" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.201946 -0.561459 0.586855 0.258611 -0.546166 0.644703" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.201946 -0.561459 0.586855 0.267479 -0.593936 0.646598" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.201946 -0.561459 0.586855 0.262291 -0.541764 0.668732" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.104318 -0.428803 0.748148 0.0196866 -0.385763 0.729059" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0534926 0.0168426 0.001" pos="-0.269087 -0.597294 0.705673" quat="0.506852 0.0679639 0.127823 0.84979" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0751033 0.0289528 0.001" pos="-0.183114 -0.388043 0.7383" quat="0.122392 0.0895166 -0.16015 -0.975376" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0713083 0.028308 0.001" pos="-0.165566 -0.592839 0.695359" quat="0.717204 -0.299718 0.0180446 -0.628858" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0862022 0.0297515 0.001" pos="0.261532 -0.375752 0.611806" quat="0.853027 0.172778 0.464491 0.163526" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0988749 0.0301945 0.001" pos="0.260243 -0.539356 0.715512" quat="0.800085 0.0138937 -0.452255 -0.393874" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0561669 0.0237788 0.001" pos="0.315353 -0.57092 0.604336" quat="0.965475 -0.125031 0.184944 0.134244" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0851516 0.0283389 0.001" pos="-0.189889 -0.606298 0.773456" quat="0.649424 -0.404901 0.132244 -0.629933" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0917571 0.0377589 0.001" pos="-0.0955869 -0.465877 0.906297" quat="0.447458 -0.58679 0.105301 -0.666611" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.073462 0.0296908 0.001" pos="0.21271 -0.362426 0.626472" quat="0.709943 -0.343544 0.111574 0.604575" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0574672 0.0174644 0.001" pos="-0.226338 -0.430141 0.696413" quat="0.568076 0.401404 -0.0408202 0.717285" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122575 0.05 0.001" pos="0.110878 -0.32361 0.710862" quat="0.408928 -0.10512 -0.378717 0.823591" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0787601 0.0303583 0.001" pos="-0.236879 -0.57373 0.741452" quat="0.597067 0.323873 0.0250195 0.733479" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0879793 0.0379805 0.001" pos="0.031866 -0.251737 0.653562" quat="0.511225 0.183787 0.271155 0.794574" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.115017 0.0367527 0.001" pos="-0.275991 -0.806781 0.759496" quat="0.654043 0.120891 -0.207343 -0.717372" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0492113 0.015 0.001" pos="-0.200465 -0.45845 0.788115" quat="0.0161814 -0.0780539 0.157074 0.984365" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0708561 0.023352 0.001" pos="-0.17861 -0.3457 0.833826" quat="0.233751 0.130905 0.413614 0.870142" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0522378 0.0232426 0.001" pos="-0.237914 -0.673518 0.745808" quat="0.278315 -0.628113 -0.280997 -0.670117" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.116962 0.0443122 0.001" pos="0.18338 -0.274039 0.633769" quat="0.905592 -0.306769 -0.0225021 0.292044" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0469072 0.017764 0.001" pos="-0.266806 -0.529443 0.736076" quat="0.131685 -0.00836214 0.27476 -0.952416" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0911775 0.0332353 0.001" pos="-0.290581 -0.423101 0.575737" quat="0.445623 -0.316001 0.331057 0.769393" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.11134 0.041371 0.001" pos="-0.0670237 -0.326233 0.63928" quat="0.159909 -0.147869 -0.38374 -0.897389" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0636323 0.0280692 0.001" pos="-0.2715 -0.709991 0.665391" quat="0.390954 0.0643252 0.210284 -0.893755" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.102811 0.0391621 0.001" pos="0.287249 -0.354694 0.609122" quat="0.801555 -0.329779 0.290632 0.405326" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0744653 0.024717 0.001" pos="-0.209614 -0.415961 0.779225" quat="0.212024 -0.0549963 -0.238903 0.946016" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0930014 0.0399431 0.001" pos="-0.352129 -0.692241 0.694278" quat="0.0673741 0.221153 -0.0257274 -0.972569" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0552294 0.0183907 0.001" pos="-0.221919 -0.454204 0.79547" quat="0.343066 0.0402487 -0.187566 -0.919513" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0746833 0.0252239 0.001" pos="0.256415 -0.60341 0.713706" quat="0.637086 -0.286144 -0.31525 -0.642542" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11834 0.0480482 0.001" pos="0.108621 -0.456208 0.651126" quat="0.878602 -0.23282 -0.171432 0.380086" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109094 0.0389051 0.001" pos="-0.227671 -0.190544 0.745769" quat="0.659757 0.0681047 0.288509 0.69054" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.070013 0.0292656 0.001" pos="0.144508 -0.31327 0.613746" quat="0.965969 0.0789561 0.100179 0.225022" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0696781 0.0293045 0.001" pos="-0.163729 -0.333765 0.846163" quat="0.869861 -0.185932 -0.378133 -0.25649" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119401 0.0383662 0.001" pos="-0.358276 -0.580296 0.708473" quat="0.394375 0.147796 0.245826 0.873038" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0852324 0.0265817 0.001" pos="-0.253909 -0.752845 0.666615" quat="0.449073 0.278784 -0.290386 -0.797677" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102104 0.040613 0.001" pos="-0.0327954 -0.50004 0.754947" quat="0.346987 0.264454 -0.166886 0.884202" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.103291 0.0320079 0.001" pos="0.32042 -0.400381 0.574886" quat="0.895523 -0.0103177 0.323623 0.305288" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105842 0.043918 0.001" pos="-0.151458 -0.508086 0.607335" quat="0.0908016 -0.140045 0.110941 0.979711" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0778722 0.0332788 0.001" pos="0.221661 -0.511342 0.812025" quat="0.695416 -0.216928 -0.178563 -0.661403" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102085 0.0422196 0.001" pos="0.226369 -0.292633 0.676372" quat="0.69301 -0.0904989 0.0277038 0.714689" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.048016 0.0198783 0.001" pos="-0.0149565 -0.58322 0.700401" quat="0.122307 -0.324114 0.240032 -0.906849" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0671955 0.0300905 0.001" pos="-0.27914 -0.753102 0.749683" quat="0.649913 -0.27773 -0.129481 -0.695495" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0481852 0.0183805 0.001" pos="-0.275268 -0.412134 0.796237" quat="0.34249 -0.64472 0.0924613 -0.677117" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0920857 0.0379305 0.001" pos="-0.20199 -0.299655 0.784655" quat="0.63122 -0.0602426 0.0761483 0.769502" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.114565 0.05 0.001" pos="0.335524 -0.42716 0.479359" quat="0.795867 0.437748 0.190577 -0.372362" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0829173 0.025843 0.001" pos="-0.143322 -0.349625 0.824632" quat="0.887836 -0.148476 -0.381423 -0.210284" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0648679 0.0202255 0.001" pos="-0.093535 -0.39039 0.855968" quat="0.814853 -0.097945 -0.440008 -0.364436" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.102668 0.0441494 0.001" pos="0.103911 -0.499373 0.693301" quat="0.931164 0.250793 -0.179057 0.19487" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0787794 0.0338511 0.001" pos="0.0498162 -0.648607 0.659207" quat="0.67099 -0.409839 0.278389 -0.551638" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0931143 0.0286531 0.001" pos="-0.206726 -0.382008 0.796314" quat="0.154053 0.0634141 -0.0767368 0.983035" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122226 0.0437222 0.001" pos="-0.248774 -0.795774 0.751781" quat="0.70082 -0.00927152 -0.335737 -0.629321" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116134 0.0471975 0.001" pos="-0.132836 -0.531101 0.695928" quat="0.0684106 -0.0878137 -0.0155242 -0.993664" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0831338 0.0329978 0.001" pos="0.231103 -0.250189 0.498076" quat="0.710198 -0.0213388 0.161762 0.684834" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0641306 0.0225873 0.001" pos="0.281141 -0.613286 0.683176" quat="0.75043 -0.34368 0.0243219 -0.564046" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0681015 0.0212444 0.001" pos="-0.14229 -0.35453 0.856091" quat="0.813752 0.199367 -0.308554 0.450394" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0502857 0.0194957 0.001" pos="-0.0819595 -0.246604 0.724335" quat="0.710538 0.0723842 0.474799 0.514258" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0447633 0.0188032 0.001" pos="0.304349 -0.56707 0.616205" quat="0.897666 0.361846 0.113651 -0.224381" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0956544 0.0402337 0.001" pos="0.171514 -0.328524 0.666953" quat="0.678913 0.0549879 0.0890015 0.726727" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0482465 0.019822 0.001" pos="-0.203871 -0.47901 0.801066" quat="0.142431 0.0873198 0.137135 -0.976362" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.12233 0.0371735 0.001" pos="-0.287759 -0.620617 0.732214" quat="0.432986 0.0154549 -0.105187 -0.895109" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108544 0.0370675 0.001" pos="0.30021 -0.372301 0.424274" quat="0.677974 0.562755 0.266481 -0.3907" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0592452 0.0181585 0.001" pos="0.268139 -0.337773 0.453024" quat="0.82605 -0.0498155 0.559894 0.040972" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114233 0.0498942 0.001" pos="-0.0204267 -0.295875 0.876406" quat="0.581283 -0.636619 -0.3513 -0.365259" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0750147 0.0325076 0.001" pos="-0.0667834 -0.376388 0.85399" quat="0.754904 -0.441834 -0.327047 -0.357692" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0682438 0.0286643 0.001" pos="-0.105455 -0.403651 0.854507" quat="0.7539 -0.163023 -0.379621 -0.510828" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0449782 0.015 0.001" pos="-0.0652952 -0.575861 0.664896" quat="0.48194 -0.211524 -0.187537 -0.82935" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0464831 0.015 0.001" pos="-0.270401 -0.740464 0.763519" quat="0.664312 0.175812 -0.292867 -0.664837" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0556642 0.0182562 0.001" pos="-0.0864636 -0.341855 0.80853" quat="0.438625 -0.500952 -0.418906 -0.617392" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113378 0.0468862 0.001" pos="0.343312 -0.450064 0.629902" quat="0.901519 0.053101 0.190427 0.384943" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0577764 0.018321 0.001" pos="-0.146905 -0.431665 0.852885" quat="0.510015 -0.583074 -0.270926 -0.571409" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0522803 0.0188435 0.001" pos="0.252447 -0.508205 0.685676" quat="0.760025 -0.246148 -0.308806 -0.516151" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123821 0.0461528 0.001" pos="0.151679 -0.495524 0.805835" quat="0.374305 -0.426925 -0.115749 -0.815005" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0531382 0.0188287 0.001" pos="-0.14468 -0.368408 0.844972" quat="0.838917 0.0433007 -0.408921 0.356548" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108209 0.0361136 0.001" pos="0.267944 -0.368112 0.715219" quat="0.77058 0.0013195 -0.383514 0.50904" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0832493 0.026547 0.001" pos="-0.232361 -0.437636 0.574054" quat="0.35542 -0.467735 -0.0541855 0.807443" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0529763 0.0184478 0.001" pos="-0.0590483 -0.262315 0.781533" quat="0.802129 0.454022 0.00157244 0.387879" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0625985 0.0232642 0.001" pos="0.251468 -0.351157 0.453155" quat="0.72435 0.410563 0.478011 -0.279752" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0828966 0.0353254 0.001" pos="0.026039 -0.301836 0.660571" quat="0.0915854 0.400464 -0.0201635 0.911501" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.088582 0.0331448 0.001" pos="-0.321505 -0.769019 0.661443" quat="0.444042 0.312967 -0.121814 -0.830687" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103889 0.0364094 0.001" pos="0.136128 -0.246695 0.629946" quat="0.775346 -0.399834 -0.124025 0.472853" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.04785 0.0155325 0.001" pos="-0.278436 -0.7151 0.725173" quat="0.469982 -0.27359 0.398746 -0.738422" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0593019 0.0225581 0.001" pos="0.0615089 -0.292068 0.673963" quat="0.831899 0.246466 -0.356309 0.34676" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0471719 0.0173544 0.001" pos="-0.282199 -0.426262 0.779189" quat="0.667024 0.143285 -0.532838 -0.500632" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124705 0.0452475 0.001" pos="0.0683357 -0.485886 0.71131" quat="0.817914 -0.402141 -0.410582 0.0268608" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0436858 0.0188055 0.001" pos="-0.235108 -0.698769 0.755801" quat="0.760709 -0.0520094 -0.42285 -0.489709" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0655589 0.0240722 0.001" pos="0.228277 -0.479677 0.66186" quat="0.602184 0.244381 -0.0567807 0.75791" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0948184 0.0391692 0.001" pos="-0.270794 -0.453102 0.775682" quat="0.177881 0.165091 -0.300488 -0.922394" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0512655 0.0196919 0.001" pos="-0.119641 -0.290669 0.768689" quat="0.639663 -0.15015 -0.110223 0.745746" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0983086 0.0320927 0.001" pos="0.313855 -0.41241 0.692384" quat="0.998284 0.0115473 0.0260977 0.0511409" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.119169 0.0425446 0.001" pos="-0.334888 -0.633337 0.625946" quat="0.118507 -0.228895 0.108809 0.960065" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124091 0.0480759 0.001" pos="-0.209902 -0.270473 0.77504" quat="0.619204 -0.0940165 0.0484222 0.778076" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124123 0.0378108 0.001" pos="-0.227046 -0.339783 0.805044" quat="0.228922 -0.0902469 -0.458082 0.854172" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0648845 0.0233804 0.001" pos="0.294377 -0.656077 0.608191" quat="0.821921 0.16752 0.146498 -0.52433" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0760351 0.0274038 0.001" pos="0.121367 -0.414815 0.676905" quat="0.882584 0.0510397 -0.283053 -0.371916" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0949738 0.039865 0.001" pos="-0.170907 -0.407034 0.80351" quat="0.7561 -0.180599 -0.424094 -0.464587" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0478669 0.0201474 0.001" pos="-0.312741 -0.69197 0.715992" quat="0.228634 0.106148 0.579724 -0.774841" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0403656 0.015 0.001" pos="-0.250271 -0.489284 0.717187" quat="0.188673 -0.127413 -0.475372 0.849817" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106706 0.039345 0.001" pos="0.324931 -0.4681 0.573252" quat="0.638647 0.628193 -0.349483 -0.274528" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0752949 0.023227 0.001" pos="-0.336187 -0.29733 0.749974" quat="0.500161 0.0488487 0.130098 0.854709" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0977903 0.0380759 0.001" pos="0.193418 -0.313343 0.554053" quat="0.931214 -0.346587 0.0529893 0.0995513" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0431385 0.0181038 0.001" pos="-0.164532 -0.341963 0.787143" quat="0.906961 -0.0202298 -0.398093 -0.13614" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108441 0.0484773 0.001" pos="-0.223427 -0.409415 0.77389" quat="0.227911 -0.00416308 0.0925898 -0.969261" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108008 0.0419955 0.001" pos="0.336568 -0.62916 0.641451" quat="0.931452 -0.0788932 0.0441568 -0.352453" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.054848 0.0237611 0.001" pos="0.24105 -0.405619 0.513129" quat="0.891184 -0.368256 0.207185 -0.165086" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116763 0.0461608 0.001" pos="-0.229164 -0.322129 0.802806" quat="0.10413 -0.154765 -0.217524 -0.958065" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0515223 0.0156696 0.001" pos="-0.251142 -0.654176 0.744649" quat="0.568532 0.306351 -0.532688 0.546959" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0660588 0.0290111 0.001" pos="-0.281704 -0.628855 0.668056" quat="0.207964 -0.167813 -0.170619 0.948409" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0907672 0.0351105 0.001" pos="0.140961 -0.582254 0.670053" quat="0.914613 -0.387603 0.090142 -0.0715604" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.112746 0.0449093 0.001" pos="-0.11869 -0.598596 0.753983" quat="0.836568 -0.297617 -0.127963 -0.441819" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0984776 0.0345577 0.001" pos="0.265717 -0.309741 0.415164" quat="0.780764 -0.0259127 0.596866 0.182994" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0668342 0.0207389 0.001" pos="-0.047581 -0.312132 0.582861" quat="0.113094 -0.180713 0.120655 0.969533" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.122997 0.0427668 0.001" pos="0.0100306 -0.212179 0.570606" quat="0.381088 0.291409 0.55968 0.67573" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0749666 0.0326849 0.001" pos="0.260726 -0.356935 0.745788" quat="0.865556 0.0232576 0.117337 0.486317" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0533837 0.0232935 0.001" pos="-0.205774 -0.63841 0.75983" quat="0.757471 0.297144 -0.45535 0.361385" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0982372 0.0307994 0.001" pos="-0.105023 -0.292651 0.788174" quat="0.960788 0.0445811 -0.204048 0.18238" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0533763 0.019985 0.001" pos="0.198237 -0.383791 0.633511" quat="0.782382 0.0932679 0.418956 0.451282" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0790344 0.0259245 0.001" pos="0.032596 -0.240048 0.560843" quat="0.478201 0.0673996 -0.118675 0.867581" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0695884 0.0270956 0.001" pos="-0.0890795 -0.543134 0.666011" quat="0.155386 -0.228364 -0.057431 -0.959378" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0524691 0.0194225 0.001" pos="0.122847 -0.261266 0.561208" quat="0.839754 -0.122397 0.214738 0.483446" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0477881 0.0188896 0.001" pos="-0.0809018 -0.518475 0.657907" quat="-0.00533766 -0.16449 0.480977 -0.861148" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.124386 0.05 0.001" pos="-0.296297 -0.482573 0.801177" quat="0.304306 -0.0190141 0.125105 -0.944132" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0620418 0.0251951 0.001" pos="-0.0639392 -0.588398 0.666052" quat="0.180849 -0.00374758 -0.286749 -0.940773" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0885933 0.0373765 0.001" pos="0.0808347 -0.242863 0.447436" quat="0.557983 -0.367594 0.360696 0.650713" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.124017 0.05 0.001" pos="-0.273012 -0.425814 0.781544" quat="0.55687 0.272639 -0.519335 0.588094" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0913113 0.0274135 0.001" pos="0.297891 -0.441911 0.558757" quat="0.897122 0.179935 0.400645 0.0477361" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.108805 0.0351214 0.001" pos="-0.116024 -0.332897 0.844348" quat="0.902966 0.22348 -0.365953 0.0280689" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0702265 0.0232599 0.001" pos="0.11962 -0.555732 0.66503" quat="0.981663 -0.183752 0.0385887 0.0329069" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0914579 0.0363353 0.001" pos="-0.18292 -0.307606 0.718986" quat="0.311975 -0.0856699 0.267508 0.907619" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.107683 0.0463807 0.001" pos="0.00327421 -0.562628 0.755071" quat="0.659614 -0.490269 -0.31448 -0.475025" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.044278 0.0193032 0.001" pos="-0.125857 -0.410168 0.779132" quat="0.519434 0.112601 -0.525486 -0.66436" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0707648 0.0298472 0.001" pos="0.271586 -0.440047 0.731744" quat="0.74257 0.105696 -0.604753 0.267753" material="leaf"/>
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
    <body name="avocado" pos="-0.00561903 -0.371566 0.607549" quat="0.9995 -0.0215142 0.0231783 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192284 0.0192284 0.029098" pos="0 0 -0.000563944" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018759 0.018759 0.0289203" pos="0 0 0.000741624" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276619 0.00218473 -0.00215935 0.0590509" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00218473 -0.00215935 0.0590509 0.00873893 -0.00863742 0.0904399" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00873893 -0.00863742 0.0904399 0.0196626 -0.0194342 0.121829" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0198197 -0.0913235 0.566732" xyaxes="-0.995905 0.0904023 0 0.0129774 0.142964 0.989643" fovy="69.4"/>
  </worldbody>
</mujoco>
