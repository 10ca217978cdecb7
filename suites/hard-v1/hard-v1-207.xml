<mujoco model="hard-v1-207">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.356621" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.356621 -0.0246276 -0.449098 0.495401" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0246276 -0.449098 0.495401 -0.0302598 -0.361851 0.547637" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0302598 -0.361851 0.547637 -0.054602 -0.320921 0.611425" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0302598 -0.361851 0.547637 -0.0656476 -0.314975 0.578341" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0246276 -0.449098 0.495401 0.00816646 -0.373142 0.582197" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.00816646 -0.373142 0.582197 0.0250561 -0.351838 0.654668" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.00816646 -0.373142 0.582197 0.0559164 -0.324922 0.616187" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.356621 -0.0660232 -0.50573 0.533114" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0660232 -0.50573 0.533114 -0.163476 -0.443055 0.617339" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.163476 -0.443055 0.617339 -0.194577 -0.380276 0.67583" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.163476 -0.443055 0.617339 -0.204058 -0.431377 0.698234" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.163476 -0.443055 0.617339 -0.253909 -0.383298 0.628608" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0660232 -0.50573 0.533114 -0.177956 -0.451115 0.617132" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.177956 -0.451115 0.617132 -0.257814 -0.460873 0.676564" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.177956 -0.451115 0.617132 -0.267765 -0.379195 0.641785" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.177956 -0.451115 0.617132 -0.227988 -0.455111 0.695229" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.356621 -0.0269377 -0.603382 0.531101" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0269377 -0.603382 0.531101 -0.0733216 -0.719054 0.604558" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0733216 -0.719054 0.604558 -0.123389 -0.79255 0.613111" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0733216 -0.719054 0.604558 -0.110884 -0.759478 0.697468" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0733216 -0.719054 0.604558 -0.0895159 -0.804216 0.631619" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0269377 -0.603382 0.531101 -0.111054 -0.622143 0.650106" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.111054 -0.622143 0.650106 -0.14632 -0.60615 0.75922" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.111054 -0.622143 0.650106 -0.137644 -0.661775 0.728768" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.356621 0.0914641 -0.57426 0.586586" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0914641 -0.57426 0.586586 0.232151 -0.590292 0.707575" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.232151 -0.590292 0.707575 0.293829 -0.624834 0.812048" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.232151 -0.590292 0.707575 0.336589 -0.575012 0.747073" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.232151 -0.590292 0.707575 0.339685 -0.615469 0.764179" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0914641 -0.57426 0.586586 0.224992 -0.575034 0.738606" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.224992 -0.575034 0.738606 0.315923 -0.627346 0.860511" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.224992 -0.575034 0.738606 0.304122 -0.519799 0.834197" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.224992 -0.575034 0.738606 0.27438 -0.577633 0.88303" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.356621 0.0826692 -0.478585 0.571158" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0826692 -0.478585 0.571158 0.19218 -0.505823 0.702675" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.19218 -0.505823 0.702675 0.234853 -0.476442 0.793911" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.19218 -0.505823 0.702675 0.304301 -0.497941 0.781353" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.19218 -0.505823 0.702675 0.309856 -0.513092 0.761584" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0826692 -0.478585 0.571158 0.207435 -0.454751 0.673499" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.207435 -0.454751 0.673499 0.252591 -0.392145 0.764973" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.207435 -0.454751 0.673499 0.25418 -0.398139 0.753037" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0826692 -0.478585 0.571158 0.104505 -0.397664 0.705238" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.104505 -0.397664 0.705238 0.06517 -0.324945 0.795184" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.104505 -0.397664 0.705238 0.108639 -0.324299 0.776842" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.104505 -0.397664 0.705238 0.168409 -0.36359 0.807327" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.0962799 -0.428146 0.654731 0.02281 -0.383202 0.639571" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0537104 0.0171614 0.001" pos="-0.188249 -0.473129 0.748306" quat="0.881817 -0.107603 -0.413704 -0.199172" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0722683 0.0276858 0.001" pos="0.327762 -0.626651 0.840849" quat="0.727787 -0.0312691 -0.668781 -0.148596" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100747 0.0353829 0.001" pos="0.332786 -0.740541 0.843192" quat="0.736046 0.176298 -0.0543556 -0.651307" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0889658 0.0288827 0.001" pos="0.0672633 -0.441109 0.669466" quat="0.855458 -0.0565439 -0.212819 -0.468724" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109081 0.0352348 0.001" pos="0.223636 -0.346814 0.770319" quat="0.949141 0.268634 -0.115034 0.117193" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.109159 0.048292 0.001" pos="-0.293393 -0.326725 0.623074" quat="0.287914 -0.138432 0.306838 0.896545" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101137 0.0337651 0.001" pos="-0.294697 -0.4171 0.5361" quat="-0.0541456 0.419613 -0.230923 -0.876167" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0882718 0.032715 0.001" pos="0.0324355 -0.360648 0.820001" quat="0.0716157 -0.365653 -0.0773357 -0.924764" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0729623 0.0278143 0.001" pos="0.220018 -0.601813 0.843959" quat="0.11705 0.445892 -0.103778 0.881311" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.113217 0.0383152 0.001" pos="-0.2702 -0.274056 0.56844" quat="0.69613 -0.0768652 0.341671 0.626703" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0914621 0.0316964 0.001" pos="0.19018 -0.611368 0.934536" quat="0.0840939 -0.332492 0.24953 -0.9056" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0893584 0.0329137 0.001" pos="0.35346 -0.667657 0.769366" quat="0.891035 0.233604 0.141233 -0.362683" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0626312 0.0202739 0.001" pos="-0.300207 -0.450752 0.616449" quat="-0.0431818 -0.304908 -0.289216 0.906378" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0761373 0.0308609 0.001" pos="0.00585139 -0.326642 0.679386" quat="0.907516 -0.089861 -0.403465 -0.0745361" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.106901 0.0446066 0.001" pos="-0.168431 -0.664311 0.733548" quat="0.415047 0.244579 -0.0304571 0.875779" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0991115 0.0367055 0.001" pos="-0.202979 -0.736526 0.67929" quat="0.334431 0.278052 -0.280485 -0.85567" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105657 0.0446439 0.001" pos="-0.0119034 -0.20695 0.577698" quat="0.849257 0.038437 0.0269406 0.525889" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0483644 0.0185129 0.001" pos="-0.0886986 -0.800213 0.638932" quat="0.715093 -0.0362595 0.119109 -0.687852" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0783102 0.031374 0.001" pos="-0.115974 -0.28811 0.55312" quat="0.232269 -0.243576 -0.257528 0.90576" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.113991 0.0407857 0.001" pos="0.294487 -0.52372 0.874755" quat="0.729503 -0.143241 -0.640722 -0.191786" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0771839 0.0266999 0.001" pos="0.148483 -0.440567 0.783456" quat="0.326638 0.250992 -0.0309091 0.910689" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.084143 0.0270152 0.001" pos="0.0652366 -0.377688 0.681413" quat="0.805698 -0.240808 -0.469122 -0.269791" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0592311 0.0235231 0.001" pos="-0.0875819 -0.842956 0.635271" quat="0.724857 -0.38298 0.0775564 -0.567357" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119691 0.0482845 0.001" pos="-0.192129 -0.808812 0.503487" quat="0.120011 0.453342 0.019947 -0.882995" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0433554 0.0167404 0.001" pos="0.291194 -0.67671 0.866726" quat="0.577257 0.12042 -0.379415 -0.712964" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0758439 0.0298652 0.001" pos="0.230844 -0.659394 0.844825" quat="0.619139 0.0868681 -0.372942 -0.685591" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0882411 0.0272308 0.001" pos="-0.291078 -0.368572 0.687569" quat="0.449287 0.284322 0.2915 0.795192" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0928134 0.0384667 0.001" pos="-0.117018 -0.695043 0.811025" quat="0.712664 -0.35165 -0.0578368 -0.604242" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121148 0.05 0.001" pos="0.420835 -0.587429 0.666133" quat="0.932753 -0.0713834 0.333595 0.116576" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0984972 0.0425612 0.001" pos="-0.138825 -0.818898 0.723175" quat="0.305207 -0.42077 -0.275623 -0.808599" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0793789 0.0259123 0.001" pos="-0.21566 -0.455945 0.714011" quat="0.246545 -0.465151 -0.0696588 -0.847347" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0800043 0.0316647 0.001" pos="-0.324282 -0.426042 0.596046" quat="0.0792877 0.238565 -0.25543 -0.933572" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0420464 0.015 0.001" pos="-0.215177 -0.485088 0.683697" quat="0.493466 0.197908 -0.50013 -0.683515" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0454027 0.015 0.001" pos="0.218295 -0.40075 0.79813" quat="-0.0418165 0.479082 0.102476 0.870764" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0883056 0.0385765 0.001" pos="0.0301236 -0.229283 0.59301" quat="0.611276 -0.122537 0.0110629 0.781796" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.117678 0.0471655 0.001" pos="0.378337 -0.612603 0.890514" quat="0.878638 -0.122395 -0.193206 -0.419149" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0428609 0.015 0.001" pos="0.322071 -0.684455 0.853531" quat="0.740744 -0.0665556 0.140157 -0.653624" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.055961 0.0191727 0.001" pos="0.291791 -0.549611 0.788547" quat="0.83942 0.000759662 -0.244176 0.485543" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0858104 0.0265336 0.001" pos="-0.0829157 -0.874801 0.642479" quat="0.541162 -0.619645 0.285915 -0.491361" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0943679 0.0294407 0.001" pos="-0.0256501 -0.276917 0.757683" quat="0.238039 -0.167728 0.0469653 0.95551" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0771555 0.0246579 0.001" pos="-0.263695 -0.487499 0.660458" quat="0.281172 0.0785019 -0.179969 -0.939357" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0723615 0.0271578 0.001" pos="0.301889 -0.465151 0.728143" quat="0.912034 0.338027 -0.185002 -0.140381" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0697661 0.0259059 0.001" pos="0.368868 -0.581941 0.814508" quat="0.946905 0.250104 0.121294 0.161573" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.117844 0.0414656 0.001" pos="-0.264675 -0.283473 0.556593" quat="0.644593 -0.239403 0.224453 0.690512" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0553353 0.0201439 0.001" pos="-0.192552 -0.656895 0.76198" quat="0.391661 -0.0113299 -0.16469 -0.90518" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0707074 0.0317744 0.001" pos="0.235829 -0.453615 0.811541" quat="0.647439 -0.251479 -0.453692 -0.558341" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.07143 0.0216568 0.001" pos="0.358028 -0.442787 0.747204" quat="0.858965 -0.202127 -0.0138126 0.470249" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0598149 0.0243547 0.001" pos="0.210488 -0.461437 0.770171" quat="0.488167 -0.414497 -0.365513 -0.675489" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11027 0.0406566 0.001" pos="-0.080115 -0.883496 0.535084" quat="0.475881 0.557728 0.0127881 -0.679937" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0875338 0.0276624 0.001" pos="0.32647 -0.51206 0.776985" quat="0.980605 0.116433 0.00357861 -0.157622" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0532625 0.0167718 0.001" pos="0.0562281 -0.282371 0.745106" quat="0.367302 -0.485884 -0.3428 0.715188" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0892417 0.0324165 0.001" pos="-0.234505 -0.555395 0.722923" quat="0.684043 0.0287926 -0.223394 -0.693794" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10856 0.0431654 0.001" pos="0.331879 -0.409633 0.789679" quat="0.789296 -0.0550329 0.166246 0.588511" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0690223 0.0242882 0.001" pos="0.37213 -0.679154 0.825634" quat="0.89081 -0.202331 0.296311 -0.278783" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100449 0.0391449 0.001" pos="-0.240229 -0.535571 0.732348" quat="0.584586 -0.04009 -0.198862 -0.785561" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0489172 0.0196833 0.001" pos="-0.160187 -0.436176 0.744469" quat="0.462736 0.793136 -0.233801 0.319605" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.089397 0.0388818 0.001" pos="0.227059 -0.665436 0.881272" quat="0.254441 -0.339807 -0.101431 -0.899724" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0838205 0.0292929 0.001" pos="0.317622 -0.665241 0.888052" quat="0.843332 0.121305 -0.127891 -0.507662" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0531975 0.0228748 0.001" pos="0.26778 -0.518249 0.886932" quat="0.312707 0.432881 -0.420402 0.733547" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119083 0.0392924 0.001" pos="-0.209123 -0.838779 0.65584" quat="0.306699 0.181956 -0.0974369 -0.929158" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0785534 0.0313496 0.001" pos="0.371726 -0.500957 0.70709" quat="0.777522 0.341931 0.406494 0.336609" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0649517 0.020024 0.001" pos="-0.208656 -0.337841 0.621165" quat="0.706912 0.281871 0.299144 0.575618" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0464125 0.0170407 0.001" pos="0.30178 -0.523733 0.814328" quat="0.624618 -0.402242 -0.484215 -0.462157" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0875213 0.0366102 0.001" pos="0.00844284 -0.241401 0.634442" quat="0.440366 0.336391 0.321839 0.767684" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0580683 0.0186466 0.001" pos="-0.213807 -0.360515 0.69725" quat="0.636107 0.0870584 0.0492422 0.765091" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0995483 0.0334695 0.001" pos="0.172956 -0.369365 0.821663" quat="0.370608 0.182212 -0.577044 0.704606" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0933609 0.0334655 0.001" pos="0.131973 -0.48413 0.815436" quat="-0.0100435 0.373664 0.140569 0.916796" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0516804 0.0172169 0.001" pos="0.19037 -0.310498 0.778264" quat="0.850007 0.0380801 0.167258 0.498058" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0614964 0.0255416 0.001" pos="0.361558 -0.570393 0.861782" quat="0.8916 -0.250555 -0.190231 0.325704" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0922391 0.0277219 0.001" pos="0.021537 -0.298409 0.726123" quat="0.319245 -0.0446563 0.0647953 0.944399" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0409635 0.015 0.001" pos="-0.26315 -0.351883 0.58411" quat="0.496347 -0.396483 0.202082 0.745389" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.058515 0.0175569 0.001" pos="0.352852 -0.456312 0.743369" quat="0.888755 -0.0504661 0.114345 0.441013" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0481881 0.0199266 0.001" pos="0.325103 -0.571409 0.763946" quat="0.782978 -0.254176 0.119829 -0.55496" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0818175 0.0253767 0.001" pos="-0.0537495 -0.691672 0.754243" quat="0.94541 -0.101023 -0.205975 -0.23145" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0648937 0.0271571 0.001" pos="0.341664 -0.558679 0.877091" quat="0.853693 -0.111733 -0.301107 0.409949" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0695435 0.0213157 0.001" pos="-0.065744 -0.82915 0.713461" quat="0.805246 0.344302 -0.284279 -0.390153" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120766 0.0486687 0.001" pos="0.306785 -0.390097 0.802827" quat="0.712333 0.143478 0.259455 0.636143" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.050352 0.0189895 0.001" pos="0.3297 -0.625052 0.777367" quat="0.903464 0.325249 0.149314 -0.235948" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0824221 0.0289308 0.001" pos="0.359018 -0.519787 0.683212" quat="0.690843 -0.612892 0.314169 0.219992" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0836576 0.0371417 0.001" pos="-0.0873333 -0.848161 0.672063" quat="0.757314 -0.0741029 0.100971 -0.640928" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108102 0.0376251 0.001" pos="0.277404 -0.400047 0.844169" quat="0.600007 0.177392 0.158323 0.763843" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124075 0.047801 0.001" pos="0.41286 -0.576969 0.870202" quat="0.982707 0.179305 0.0458499 -0.00593436" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0830471 0.0326856 0.001" pos="-0.254559 -0.546362 0.71579" quat="0.562599 -0.394362 0.0908323 -0.720909" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0896698 0.0290005 0.001" pos="-0.2289 -0.335579 0.677153" quat="0.555054 0.159166 0.233691 0.782285" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0860464 0.027548 0.001" pos="-0.0456349 -0.417275 0.672472" quat="0.302698 -0.330135 -0.0310843 -0.893543" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0410221 0.0178537 0.001" pos="0.119628 -0.365273 0.827844" quat="0.210487 0.389685 -0.31247 0.840359" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0859487 0.0382803 0.001" pos="-0.133263 -0.354192 0.632102" quat="0.227395 -0.273163 -0.230925 -0.90573" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0859328 0.0299432 0.001" pos="0.137482 -0.305074 0.862738" quat="0.805239 -0.45805 -0.366526 -0.0862469" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0500696 0.0157341 0.001" pos="0.304994 -0.423421 0.784241" quat="0.95515 -0.0213977 -0.171043 -0.240778" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0976641 0.0335693 0.001" pos="0.329531 -0.476854 0.670837" quat="0.936287 0.0873488 0.328141 0.0897835" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.088374 0.0332551 0.001" pos="-0.300158 -0.391536 0.666197" quat="0.324503 -0.0758208 0.0206759 0.942614" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0708105 0.028083 0.001" pos="0.191037 -0.442974 0.802283" quat="0.843041 0.208306 -0.295262 -0.398385" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0458614 0.015 0.001" pos="0.152324 -0.300942 0.746218" quat="0.926012 0.0910112 0.174441 0.322164" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0744104 0.0285639 0.001" pos="-0.22845 -0.54028 0.721219" quat="0.597697 -0.369434 0.173674 -0.69001" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0655641 0.0237815 0.001" pos="0.365535 -0.59275 0.679417" quat="0.711449 -0.572798 0.368265 0.173561" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0610156 0.0242832 0.001" pos="-0.0174376 -0.264911 0.589075" quat="0.868639 0.018775 -0.133122 0.476858" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0843156 0.0269743 0.001" pos="-0.308927 -0.403497 0.621773" quat="0.23003 -0.275018 -0.246531 0.900374" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100642 0.0382108 0.001" pos="-0.0725303 -0.213366 0.572907" quat="0.454655 -0.464513 -0.332073 0.683552" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0483411 0.0155575 0.001" pos="-0.0849434 -0.673219 0.759561" quat="0.914742 -0.263615 -0.243999 -0.184982" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0551654 0.0177112 0.001" pos="0.230295 -0.652163 0.815748" quat="0.11722 -0.43185 0.437658 -0.779885" material="leaf"/>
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
    <body name="avocado" pos="0.0361765 -0.36245 0.557919" quat="0.985516 0.16596 -0.0348696 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209537 0.0209537 0.0339612" pos="0 0 -0.000840613" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0203037 0.0203037 0.0336963" pos="0 0 0.00110546" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328018 -0.000831319 0.000806195 0.0500888" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000831319 0.000806195 0.0500888 -0.00332528 0.00322478 0.0673757" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00332528 0.00322478 0.0673757 -0.00748187 0.00725576 0.0846627" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0616358 -0.0383187 0.56512" xyaxes="-0.996929 0.0783051 0 -0.00173379 -0.0220735 0.999755" fovy="69.4"/>
  </worldbody>
</mujoco>
