<mujoco model="hard-v1-156">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.34433" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.34433 -0.0411729 -0.490092 0.487874" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0411729 -0.490092 0.487874 -0.0858242 -0.511436 0.586354" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0858242 -0.511436 0.586354 -0.128405 -0.471443 0.639447" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0858242 -0.511436 0.586354 -0.153418 -0.493434 0.625781" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0411729 -0.490092 0.487874 -0.0492094 -0.430821 0.568544" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0492094 -0.430821 0.568544 -0.0237566 -0.39264 0.60981" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0492094 -0.430821 0.568544 -0.0600078 -0.41707 0.626987" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.34433 -0.0379954 -0.615723 0.53865" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0379954 -0.615723 0.53865 -0.0595992 -0.586738 0.716848" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0595992 -0.586738 0.716848 -0.080857 -0.504524 0.809639" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0595992 -0.586738 0.716848 -0.0241146 -0.597151 0.846816" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0595992 -0.586738 0.716848 -0.0879752 -0.62271 0.830985" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0379954 -0.615723 0.53865 -0.0314513 -0.699911 0.681852" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0314513 -0.699911 0.681852 -0.0817196 -0.726999 0.785982" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0314513 -0.699911 0.681852 -0.0634005 -0.72485 0.773309" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0314513 -0.699911 0.681852 -0.0750523 -0.737931 0.789987" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.34433 0.11961 -0.524451 0.53413" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.11961 -0.524451 0.53413 0.22003 -0.442638 0.603002" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.22003 -0.442638 0.603002 0.272747 -0.371315 0.6091" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.22003 -0.442638 0.603002 0.291225 -0.378408 0.615771" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.11961 -0.524451 0.53413 0.128772 -0.533103 0.695532" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.128772 -0.533103 0.695532 0.117512 -0.482441 0.782909" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.128772 -0.533103 0.695532 0.12306 -0.489007 0.814504" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.128772 -0.533103 0.695532 0.114297 -0.481746 0.80457" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.11961 -0.524451 0.53413 0.164387 -0.431012 0.639959" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.164387 -0.431012 0.639959 0.160445 -0.364937 0.705465" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.164387 -0.431012 0.639959 0.228581 -0.377179 0.694555" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.161563 -0.383668 0.686895 -0.00817379 -0.385347 0.678377" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112499 0.0385369 0.001" pos="0.221887 -0.254524 0.660394" quat="0.56585 -0.39187 -0.237866 0.685326" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.106173 0.0452925 0.001" pos="0.344121 -0.35408 0.511548" quat="0.794437 0.319482 0.512689 -0.0628616" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0634608 0.0240329 0.001" pos="-0.0548512 -0.812595 0.790324" quat="0.74074 -0.263598 0.172871 -0.593242" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0422259 0.0161967 0.001" pos="-0.161808 -0.451417 0.593167" quat="0.374714 -0.383652 -0.273571 0.798473" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0416136 0.0185453 0.001" pos="0.162464 -0.525316 0.786106" quat="0.918137 0.145036 -0.346129 -0.127213" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0763817 0.0231288 0.001" pos="-0.143695 -0.499367 0.708869" quat="0.196562 -0.661779 -0.189186 -0.698298" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105082 0.0334483 0.001" pos="-0.176498 -0.75851 0.736599" quat="0.124228 0.107225 -0.0713253 -0.983861" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0421766 0.0175818 0.001" pos="0.158554 -0.497783 0.836538" quat="0.884645 0.321676 -0.33596 -0.0325441" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0668193 0.0247161 0.001" pos="0.0900906 -0.340019 0.682868" quat="0.203177 -0.153261 -0.412734 0.874575" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0813884 0.02511 0.001" pos="0.239067 -0.313434 0.614152" quat="0.592076 0.217435 0.234796 0.739621" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0706072 0.0227641 0.001" pos="-0.109859 -0.65852 0.80035" quat="0.463042 -0.112601 -0.522669 0.706916" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0597936 0.0240475 0.001" pos="-0.111955 -0.68458 0.801119" quat="0.551826 0.0382598 0.0584316 -0.83103" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0911914 0.0298989 0.001" pos="-0.15279 -0.587984 0.643242" quat="0.514221 -0.0172298 -0.404793 -0.755925" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0972625 0.0400464 0.001" pos="-0.118836 -0.581023 0.903153" quat="0.0341505 0.284303 0.134717 0.948608" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117101 0.0414816 0.001" pos="-0.252779 -0.492563 0.538852" quat="-0.00585565 -0.350834 -0.0256286 0.936069" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100386 0.0328713 0.001" pos="0.329283 -0.430408 0.702181" quat="0.968239 -0.0908231 -0.0205946 -0.232037" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0500214 0.0191687 0.001" pos="-0.0646074 -0.660217 0.77097" quat="0.437337 0.45696 0.222886 0.741785" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103477 0.0324148 0.001" pos="-0.168952 -0.389635 0.602075" quat="0.118298 -0.0796232 -0.567384 0.811012" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105249 0.0463662 0.001" pos="-0.128838 -0.550104 0.86509" quat="0.0254419 0.339689 0.470448 0.814029" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0935029 0.0368223 0.001" pos="-0.172134 -0.780089 0.766096" quat="0.203665 0.105598 0.0362328 -0.972654" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0983515 0.035192 0.001" pos="0.325148 -0.42686 0.681566" quat="0.978297 -0.0721758 0.0410031 -0.189852" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.083955 0.035091 0.001" pos="-0.17288 -0.723626 0.754739" quat="0.0357328 -0.0887582 0.364421 0.926306" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.102768 0.0405399 0.001" pos="-0.188921 -0.472582 0.787755" quat="0.180317 -0.0105487 0.252147 0.950682" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0854928 0.0319617 0.001" pos="-0.0378833 -0.811681 0.8147" quat="0.807794 0.242188 -0.323336 -0.429265" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0634619 0.0273849 0.001" pos="-0.0860255 -0.648273 0.820229" quat="0.404961 -0.199832 -0.0321096 -0.891652" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0638212 0.0234188 0.001" pos="0.0508001 -0.521582 0.772752" quat="0.123745 -0.173733 -0.0757035 -0.97405" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0981929 0.0434873 0.001" pos="0.289966 -0.335012 0.507765" quat="0.73866 -0.24924 0.456249 0.429066" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0529141 0.0223228 0.001" pos="0.311767 -0.413199 0.566527" quat="0.936959 0.0407372 0.340264 -0.0683329" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0905083 0.0295139 0.001" pos="0.0326739 -0.526093 0.853044" quat="0.0636959 -0.259271 0.458115 -0.847852" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0849314 0.0274388 0.001" pos="0.0506736 -0.66342 0.84559" quat="0.706703 -0.612183 0.237151 -0.263746" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0717929 0.0319175 0.001" pos="-0.167007 -0.724494 0.770083" quat="0.0215692 -0.0905918 0.0770631 0.992668" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0492351 0.0189664 0.001" pos="-0.0481234 -0.653474 0.866245" quat="0.543407 -0.133516 -0.0755268 -0.825335" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0911186 0.0409762 0.001" pos="-0.17547 -0.765449 0.769488" quat="0.143845 0.0785403 0.13811 -0.976763" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0444969 0.0188236 0.001" pos="-0.114872 -0.69691 0.775605" quat="0.23753 -0.0250548 -0.303797 0.922312" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108148 0.0422932 0.001" pos="0.383071 -0.426363 0.653783" quat="0.914393 0.344487 -0.205468 -0.054747" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0547635 0.0208141 0.001" pos="-0.0173116 -0.770835 0.79837" quat="0.907807 -0.0787968 -0.165104 -0.377383" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0619697 0.022584 0.001" pos="0.263336 -0.347123 0.660495" quat="0.614662 -0.368981 -0.661587 0.219878" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0890138 0.0290432 0.001" pos="-0.0933604 -0.665508 0.874322" quat="0.421072 -0.0891597 -0.290681 -0.854549" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0595831 0.0221372 0.001" pos="-0.130154 -0.685107 0.744284" quat="0.21062 -0.0547002 -0.180271 0.959244" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106267 0.0449892 0.001" pos="-0.174312 -0.699544 0.744053" quat="0.0718162 -0.029204 -0.181315 0.980364" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124692 0.0386639 0.001" pos="-0.130697 -0.376048 0.674025" quat="0.616795 0.327282 0.0111523 0.715769" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0791942 0.0321993 0.001" pos="-0.0220582 -0.696412 0.848487" quat="0.870626 -0.197693 -0.444451 0.0734236" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0515283 0.0218201 0.001" pos="-0.140406 -0.725749 0.787446" quat="0.0911153 0.0228706 0.434431 0.895793" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0482415 0.016636 0.001" pos="-0.113764 -0.752249 0.735854" quat="0.165554 0.200503 -0.381582 -0.887009" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0860291 0.0265055 0.001" pos="0.314259 -0.357272 0.52567" quat="0.756481 -0.334849 0.396687 0.39781" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0407343 0.0162138 0.001" pos="0.287062 -0.338234 0.579524" quat="0.593806 -0.368343 0.100547 0.708243" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0600819 0.020147 0.001" pos="-0.148039 -0.561567 0.635351" quat="0.50367 -0.106292 -0.268346 -0.814254" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0535318 0.0164095 0.001" pos="-0.125017 -0.781763 0.773286" quat="0.32632 0.170234 -0.108367 -0.923468" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0781217 0.0308608 0.001" pos="0.220187 -0.308878 0.595455" quat="0.554623 0.021857 0.14554 0.818983" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0718809 0.0232066 0.001" pos="0.032081 -0.482559 0.787474" quat="0.0725014 0.0416723 -0.13864 0.986806" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.112565 0.0364107 0.001" pos="-0.110856 -0.858578 0.769126" quat="0.59708 0.0562159 0.0618257 -0.797817" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.124705 0.05 0.001" pos="-0.185262 -0.533234 0.876225" quat="0.369029 0.125017 -0.12987 0.911769" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121858 0.05 0.001" pos="0.0435458 -0.393037 0.718827" quat="0.430936 -0.171182 -0.0732391 0.882965" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0783852 0.0345497 0.001" pos="0.14066 -0.307653 0.63896" quat="0.585331 -0.210854 0.131826 0.771719" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.113417 0.0340387 0.001" pos="0.00950823 -0.430788 0.760916" quat="0.268763 0.0493707 0.313822 0.90931" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.120509 0.0379883 0.001" pos="0.303829 -0.284637 0.712781" quat="0.591599 0.443301 -0.106823 0.664893" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0779609 0.0313713 0.001" pos="0.244494 -0.348804 0.741761" quat="0.922842 0.316899 -0.160343 0.14909" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0921753 0.040291 0.001" pos="-0.191015 -0.615948 0.817187" quat="0.0106398 0.00971763 -0.290644 0.956723" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0695354 0.0276546 0.001" pos="-0.0337639 -0.789442 0.702554" quat="0.719993 -0.0822303 0.062688 -0.686234" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0619431 0.0218674 0.001" pos="-0.0734191 -0.667149 0.833619" quat="0.697458 0.259792 -0.207362 0.634871" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0859879 0.0348267 0.001" pos="-0.175446 -0.470851 0.798799" quat="0.154746 -0.0879424 -0.20065 0.963358" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0783082 0.0242967 0.001" pos="0.271925 -0.419903 0.765282" quat="0.785172 -0.340246 -0.300009 -0.421582" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0519836 0.0231518 0.001" pos="-0.0198317 -0.76648 0.726255" quat="0.824866 0.0326976 -0.185042 -0.533185" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0506949 0.0223505 0.001" pos="0.118675 -0.430461 0.789222" quat="0.656628 0.170532 0.268295 0.683942" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0681714 0.026627 0.001" pos="0.358306 -0.395475 0.571831" quat="0.953088 -0.0879501 0.281158 -0.0695526" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0662089 0.028085 0.001" pos="0.15937 -0.414254 0.801724" quat="0.881465 -0.0231415 0.00749678 0.471622" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0951788 0.0328185 0.001" pos="-0.135972 -0.536489 0.879993" quat="0.405377 0.343305 0.156534 0.832651" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0557417 0.0210474 0.001" pos="0.263255 -0.3248 0.629681" quat="0.549359 0.331948 0.227682 0.73224" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0604137 0.0251689 0.001" pos="0.15565 -0.540027 0.820293" quat="0.861793 0.0185314 -0.39987 -0.311565" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0789771 0.0321127 0.001" pos="0.368229 -0.394173 0.564259" quat="0.945137 0.128113 0.272933 -0.125744" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0713324 0.0220567 0.001" pos="0.0761656 -0.406282 0.787122" quat="0.504716 0.156282 0.427367 0.733618" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101813 0.0445293 0.001" pos="-0.183066 -0.7011 0.781767" quat="0.131878 0.0596387 0.367864 0.918546" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103245 0.0413568 0.001" pos="0.223192 -0.273323 0.664825" quat="0.867379 -0.113922 0.137097 0.464629" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0670761 0.0284616 0.001" pos="0.218997 -0.327701 0.61472" quat="0.556756 0.0920228 0.0444471 0.824366" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0635175 0.0262842 0.001" pos="0.188928 -0.451209 0.809114" quat="0.92521 0.243332 0.0183786 0.290584" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0968562 0.0380599 0.001" pos="-0.167077 -0.411834 0.609569" quat="0.0487248 0.0196415 -0.0709721 0.996094" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0961313 0.037812 0.001" pos="0.256058 -0.382341 0.505604" quat="0.562965 -0.541683 0.231083 0.579871" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0939586 0.0316855 0.001" pos="-0.00318054 -0.809249 0.830238" quat="0.900069 0.140316 -0.255689 -0.323745" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122266 0.044624 0.001" pos="-0.134577 -0.646218 0.911379" quat="0.224376 -0.219341 -0.144106 -0.938498" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.107143 0.0328678 0.001" pos="-0.041739 -0.850474 0.775754" quat="0.757242 -0.176223 0.116296 -0.618066" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0488003 0.0163229 0.001" pos="0.335541 -0.377609 0.599732" quat="0.981723 -0.168329 0.0810139 -0.0363574" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0953246 0.0293774 0.001" pos="-0.0787021 -0.614774 0.766716" quat="0.603475 -0.0393672 -0.407772 0.684098" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0862698 0.0270042 0.001" pos="0.223745 -0.293563 0.616325" quat="0.561071 -0.0439244 -0.139463 0.814752" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123855 0.0453284 0.001" pos="0.212838 -0.241877 0.667607" quat="0.647265 -0.156071 -0.0298482 0.745519" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0764031 0.0263473 0.001" pos="-0.200594 -0.481658 0.59133" quat="-0.0194968 -0.171402 -0.19665 0.965179" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.103325 0.0314638 0.001" pos="-0.131784 -0.599231 0.883876" quat="-0.0603626 -0.263831 0.275729 -0.922346" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0864336 0.0304064 0.001" pos="-0.00688056 -0.435173 0.80705" quat="0.888124 -0.275482 -0.0958066 0.355199" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101689 0.032016 0.001" pos="0.285752 -0.30393 0.531828" quat="0.682557 -0.222146 0.314665 0.62109" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0647811 0.0213751 0.001" pos="0.271721 -0.424842 0.734012" quat="0.903651 -0.00960845 -0.314149 -0.290916" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0985242 0.0364697 0.001" pos="-0.15222 -0.402268 0.693421" quat="0.710819 -0.00327638 -0.421699 0.562935" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0846567 0.034735 0.001" pos="0.126617 -0.427641 0.761422" quat="0.219118 -0.522136 -0.0521012 -0.822585" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0885241 0.0359534 0.001" pos="-0.190076 -0.580403 0.611318" quat="0.397764 0.135901 -0.327933 -0.846035" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0481862 0.0203972 0.001" pos="-0.0902232 -0.501273 0.726279" quat="0.50506 -0.26637 0.0101954 0.820888" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0594669 0.0265249 0.001" pos="0.228162 -0.373195 0.662644" quat="0.933843 0.254579 0.0576688 0.244543" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0505485 0.015814 0.001" pos="0.0857472 -0.546321 0.802194" quat="0.405794 -0.184547 -0.22989 -0.865115" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0419049 0.0156791 0.001" pos="-0.145086 -0.454699 0.661844" quat="0.688207 0.203102 -0.328643 0.614097" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114184 0.0353514 0.001" pos="-0.175124 -0.666596 0.769556" quat="0.219351 -0.0117744 -0.236798 0.9464" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110192 0.0387002 0.001" pos="0.292422 -0.294599 0.525478" quat="0.720746 -0.0266167 0.477993 0.501337" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0967433 0.0318333 0.001" pos="-0.164054 -0.759065 0.72162" quat="0.17456 0.150179 -0.114006 -0.966425" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.109423 0.0406864 0.001" pos="0.0127767 -0.589912 0.888531" quat="0.933955 -0.131927 -0.323623 0.074774" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105902 0.0466987 0.001" pos="0.287732 -0.433991 0.783386" quat="0.78074 0.367514 -0.501148 -0.0650277" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0776728 0.0302613 0.001" pos="0.0667801 -0.415884 0.807721" quat="0.442941 0.000424265 0.0762236 0.893305" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0747137 0.026057 0.001" pos="0.205162 -0.506549 0.767824" quat="0.965238 -0.135454 -0.223363 0.00875692" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0474182 0.0177804 0.001" pos="0.16311 -0.318328 0.667214" quat="0.714582 0.083612 0.407983 0.562078" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0819507 0.0272929 0.001" pos="-0.106437 -0.61071 0.896198" quat="-0.0273983 -0.273297 0.345809 -0.897204" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.117903 -0.332405 0.3" quat="0.921713 0 0 -0.387872" material="board"/>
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
    <body name="avocado" pos="-0.00790298 -0.372405 0.591299" quat="0.994394 0.105553 -0.00617647 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211619 0.0211619 0.0300846" pos="0 0 -0.000600277" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0206302 0.0206302 0.0298955" pos="0 0 0.000789405" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286849 9.06344e-05 0.000625177 0.0484067" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="9.06344e-05 0.000625177 0.0484067 0.000362537 0.00250071 0.0681285" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000362537 0.00250071 0.0681285 0.000815709 0.0056266 0.0878502" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00186119 -0.0220987 0.640502" xyaxes="-0.999612 0.0278624 0 -0.00387388 -0.138982 0.990287" fovy="69.4"/>
  </worldbody>
</mujoco>
