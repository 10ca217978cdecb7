<mujoco model="hard-v2-014">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.284128" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.284128 -0.0302654 -0.457912 0.498548" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0302654 -0.457912 0.498548 0.00229867 -0.380965 0.620163" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00229867 -0.380965 0.620163 0.00321449 -0.366304 0.716932" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00229867 -0.380965 0.620163 0.0159145 -0.359583 0.72451" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.00229867 -0.380965 0.620163 -0.0126091 -0.288436 0.684932" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0302654 -0.457912 0.498548 -0.0522801 -0.346248 0.575665" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0522801 -0.346248 0.575665 -0.0279686 -0.284516 0.634025" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0522801 -0.346248 0.575665 -0.0432389 -0.247372 0.602063" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.284128 -0.0562757 -0.556407 0.461034" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0562757 -0.556407 0.461034 -0.178303 -0.5873 0.542291" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.178303 -0.5873 0.542291 -0.292228 -0.594432 0.570223" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.178303 -0.5873 0.542291 -0.231035 -0.629839 0.640857" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0562757 -0.556407 0.461034 -0.0740275 -0.56708 0.589357" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0740275 -0.56708 0.589357 -0.115347 -0.5896 0.661119" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0740275 -0.56708 0.589357 -0.11388 -0.599062 0.666834" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0562757 -0.556407 0.461034 -0.150596 -0.530494 0.547434" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.150596 -0.530494 0.547434 -0.175308 -0.512981 0.622087" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.150596 -0.530494 0.547434 -0.190419 -0.519298 0.619219" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.150596 -0.530494 0.547434 -0.184294 -0.506674 0.614891" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.284128 0.00687557 -0.612721 0.498153" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.00687557 -0.612721 0.498153 0.0490171 -0.733322 0.599544" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0490171 -0.733322 0.599544 0.0768437 -0.762478 0.704808" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0490171 -0.733322 0.599544 0.11828 -0.816457 0.664596" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0490171 -0.733322 0.599544 0.119676 -0.798781 0.657251" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.00687557 -0.612721 0.498153 0.0178097 -0.753609 0.567835" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0178097 -0.753609 0.567835 -0.00651592 -0.85958 0.583176" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0178097 -0.753609 0.567835 0.00712305 -0.820727 0.659226" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.00687557 -0.612721 0.498153 -0.000355164 -0.761292 0.557352" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.000355164 -0.761292 0.557352 0.000429025 -0.858067 0.557064" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.000355164 -0.761292 0.557352 -0.0409619 -0.842319 0.604718" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.284128 0.0853349 -0.509722 0.454446" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0853349 -0.509722 0.454446 0.133299 -0.447589 0.552525" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.133299 -0.447589 0.552525 0.19429 -0.433934 0.59548" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.133299 -0.447589 0.552525 0.161011 -0.391525 0.595215" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0853349 -0.509722 0.454446 0.196415 -0.483543 0.505341" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.196415 -0.483543 0.505341 0.242571 -0.44341 0.557054" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.196415 -0.483543 0.505341 0.274288 -0.481989 0.508013" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.196415 -0.483543 0.505341 0.260772 -0.472675 0.573979" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.284128 0.0391626 -0.446704 0.55373" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0391626 -0.446704 0.55373 0.010448 -0.328785 0.709376" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.010448 -0.328785 0.709376 -0.0250346 -0.285098 0.784722" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.010448 -0.328785 0.709376 -0.03154 -0.275046 0.759585" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.0391626 -0.446704 0.55373 0.137271 -0.435528 0.694101" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.137271 -0.435528 0.694101 0.213399 -0.477098 0.785841" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.137271 -0.435528 0.694101 0.195544 -0.460086 0.782831" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0391626 -0.446704 0.55373 0.145675 -0.407077 0.709449" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.145675 -0.407077 0.709449 0.228095 -0.435816 0.815475" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.145675 -0.407077 0.709449 0.232433 -0.336863 0.795195" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.145675 -0.407077 0.709449 0.189033 -0.421404 0.827019" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0102238 -0.36852 0.680899 0.00930401 -0.366458 0.680597" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0939584 0.0339983 0.001" pos="0.340575 -0.463927 0.506116" quat="0.93926 0.237643 0.247527 -0.00685747" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0842089 0.0329516 0.001" pos="0.303274 -0.383977 0.560989" quat="0.843515 0.051844 0.109774 0.523207" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0440685 0.0151328 0.001" pos="0.181327 -0.495936 0.711801" quat="0.832422 0.132875 0.0312381 -0.537069" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0781533 0.0256437 0.001" pos="0.0285684 -0.239862 0.811931" quat="0.722425 0.505577 -0.150845 0.446923" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0713886 0.0251746 0.001" pos="0.0203158 -0.313524 0.699524" quat="0.870858 -0.145146 -0.392286 -0.25817" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0492092 0.0188764 0.001" pos="-0.0321112 -0.893445 0.593429" quat="0.453401 -0.203567 -0.25132 -0.830558" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0614672 0.0196059 0.001" pos="0.19874 -0.367307 0.537739" quat="0.800653 -0.403181 0.149913 0.417044" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.072893 0.0310579 0.001" pos="0.00904625 -0.32211 0.853561" quat="0.796452 -0.206687 -0.444738 -0.35377" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12041 0.05 0.001" pos="0.320177 -0.330401 0.700362" quat="0.620132 0.729102 0.25372 -0.139549" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0793967 0.0288674 0.001" pos="-0.0357595 -0.828595 0.644798" quat="0.298444 -0.411159 -0.0986547 -0.855656" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0538438 0.0192721 0.001" pos="-0.158466 -0.643352 0.641123" quat="0.393222 0.0907061 0.203172 -0.892115" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.096905 0.0419397 0.001" pos="0.103115 -0.408808 0.715034" quat="0.955545 -0.186482 -0.116119 -0.196659" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0672413 0.0261961 0.001" pos="0.0401257 -0.827493 0.636446" quat="0.451203 -0.330056 0.307527 -0.770004" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0455925 0.0165078 0.001" pos="-0.274377 -0.591776 0.635247" quat="0.153023 0.240749 0.656409 0.698392" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0675054 0.0268239 0.001" pos="0.00631863 -0.882277 0.510958" quat="0.665577 0.323327 0.349784 -0.574559" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0400417 0.0152836 0.001" pos="0.211112 -0.288925 0.81128" quat="0.543462 0.115837 -0.0973161 0.825688" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0623278 0.0187061 0.001" pos="0.235055 -0.48952 0.644933" quat="0.326479 -0.476576 -0.293291 -0.761752" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0781788 0.0245236 0.001" pos="-0.0303616 -0.202985 0.588979" quat="0.641794 -0.274335 0.0720741 0.712493" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0861837 0.0344251 0.001" pos="-0.242278 -0.724652 0.614521" quat="0.646922 -0.0677012 0.215684 -0.728278" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0540701 0.0212421 0.001" pos="0.0183459 -0.232141 0.613667" quat="0.958751 -0.182919 -0.140211 0.16637" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.123654 0.0424998 0.001" pos="-0.0087215 -0.930803 0.464233" quat="0.623627 0.321149 0.375983 -0.605467" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123352 0.0380066 0.001" pos="-0.158929 -0.173241 0.60515" quat="0.287103 0.0102966 -0.0109833 0.957781" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0424453 0.0184138 0.001" pos="0.310635 -0.507132 0.544711" quat="0.793561 -0.431992 -0.194697 -0.381755" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.083643 0.0301902 0.001" pos="0.127676 -0.493798 0.83263" quat="0.478975 -0.143758 -0.149177 -0.853031" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.051781 0.0184337 0.001" pos="-0.0773181 -0.240823 0.640745" quat="0.360928 -0.059156 -0.30518 0.879259" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0679555 0.0262202 0.001" pos="0.198824 -0.354709 0.613736" quat="0.729778 -0.121757 -0.272762 0.61498" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102591 0.0393665 0.001" pos="0.169178 -0.450844 0.916125" quat="0.198677 -0.458265 -0.223446 -0.837014" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0975734 0.0403951 0.001" pos="-0.0173059 -0.259902 0.701719" quat="0.640255 0.00081258 -0.0700384 0.764962" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0848449 0.0263809 0.001" pos="-0.00650112 -0.797625 0.747085" quat="0.169362 -0.232261 0.0607879 -0.955864" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109924 0.0333879 0.001" pos="0.16413 -0.679891 0.726296" quat="0.888845 -0.268872 -0.23809 0.284561" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0420462 0.018393 0.001" pos="0.280019 -0.413892 0.525738" quat="0.89343 -0.173212 0.24198 0.33649" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.122595 0.0414278 0.001" pos="0.0275102 -0.35949 0.773948" quat="0.772887 0.103205 -0.623877 0.0526446" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.043539 0.015 0.001" pos="0.282233 -0.505762 0.46057" quat="0.840298 -0.1334 0.501013 -0.158395" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.1157 0.0445481 0.001" pos="0.0488709 -0.181992 0.783298" quat="0.842733 0.256174 -0.0088549 0.473389" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0917941 0.0290043 0.001" pos="0.328744 -0.394865 0.529579" quat="0.869437 0.119898 -0.0510181 0.476551" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0990795 0.031243 0.001" pos="-0.256426 -0.586273 0.607895" quat="0.290355 -0.121094 0.132835 -0.939886" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106615 0.0325416 0.001" pos="0.31692 -0.475306 0.39808" quat="0.745865 0.398128 0.485926 -0.221484" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0969667 0.0399321 0.001" pos="0.0824044 -0.899032 0.593494" quat="0.876622 0.301468 -0.190753 -0.3229" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0743503 0.0280609 0.001" pos="0.25798 -0.408373 0.818596" quat="0.750758 -0.444061 -0.415208 0.258409" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0963121 0.0382991 0.001" pos="-0.335244 -0.616511 0.612589" quat="0.0588288 -0.0730508 0.217921 0.971449" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105115 0.0375741 0.001" pos="0.0823191 -0.305101 0.619035" quat="0.99404 -0.102909 -0.0340874 0.0114675" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0687401 0.0292979 0.001" pos="0.16401 -0.764463 0.693761" quat="0.857782 0.375022 -0.185726 0.298453" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0868151 0.0321832 0.001" pos="-0.196665 -0.420845 0.593687" quat="0.534443 0.269332 0.401482 0.693284" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0924323 0.0396954 0.001" pos="0.183069 -0.269025 0.725927" quat="0.693745 0.00235623 0.166429 0.700724" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0890395 0.0349169 0.001" pos="-0.050649 -0.221116 0.61891" quat="0.541894 -0.133433 0.354876 0.750073" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0911128 0.0343568 0.001" pos="0.0255413 -0.188668 0.772426" quat="0.851082 -0.180741 -0.184935 0.456938" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0755658 0.0250664 0.001" pos="0.147242 -0.818347 0.693628" quat="0.900379 -0.279239 0.159458 -0.293114" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0771744 0.0242614 0.001" pos="0.254628 -0.406916 0.829093" quat="0.84993 0.0355632 -0.256859 0.458668" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118525 0.0456332 0.001" pos="-0.247096 -0.61816 0.662247" quat="0.400191 -0.266512 0.193726 -0.855154" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.074868 0.0313364 0.001" pos="-0.260068 -0.493912 0.605329" quat="0.128502 -0.014183 0.347908 0.928572" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0485725 0.0198897 0.001" pos="0.289829 -0.419767 0.557997" quat="0.845275 0.193019 0.221352 0.446383" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0483503 0.0187588 0.001" pos="-0.0409208 -0.368327 0.751092" quat="0.034497 -0.224122 0.160031 -0.960713" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0459129 0.0172259 0.001" pos="-0.0408509 -0.237037 0.754398" quat="0.54462 -0.193123 0.0263853 0.815718" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.111925 0.0472024 0.001" pos="-0.189975 -0.687353 0.620782" quat="0.386984 0.195933 -0.0475223 -0.899775" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0668012 0.0230017 0.001" pos="0.0693122 -0.898621 0.540405" quat="0.646485 0.709303 -0.120806 -0.253676" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.114415 0.0460688 0.001" pos="0.155874 -0.414792 0.911586" quat="0.0862313 0.518986 -0.022233 0.850132" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.053267 0.0165572 0.001" pos="-0.206383 -0.452574 0.615326" quat="0.516802 -0.0729155 -0.0244831 0.852642" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0821789 0.0289617 0.001" pos="-0.145984 -0.687122 0.64236" quat="0.540318 0.200426 -0.0784476 -0.813469" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124427 0.0431974 0.001" pos="0.19376 -0.860127 0.560255" quat="0.886465 0.0565106 0.352076 -0.295008" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0520025 0.0191446 0.001" pos="0.113466 -0.817999 0.696707" quat="0.879345 -0.00625912 0.0720951 -0.470654" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120516 0.0452541 0.001" pos="-0.136621 -0.896704 0.525622" quat="0.259409 0.282428 0.129422 -0.914435" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0570845 0.0188126 0.001" pos="0.0995454 -0.880063 0.640934" quat="0.614499 0.114244 0.0914655 -0.775225" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.092155 0.0404568 0.001" pos="0.239621 -0.529517 0.662318" quat="0.487987 -0.403945 -0.234261 -0.73744" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0555201 0.0175128 0.001" pos="0.248327 -0.407401 0.568373" quat="0.712345 0.204152 0.0422246 0.670152" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109665 0.0356889 0.001" pos="-0.19407 -0.629293 0.676377" quat="0.609995 -0.330296 0.0018758 -0.720283" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.042494 0.015 0.001" pos="-0.187863 -0.663747 0.600253" quat="0.809246 -0.039656 -0.0408411 -0.584706" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100455 0.0429457 0.001" pos="0.350583 -0.459306 0.522741" quat="0.985933 0.0656068 0.136196 -0.0712978" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0730325 0.0290266 0.001" pos="0.120131 -0.825638 0.665448" quat="0.885796 0.0634575 0.0367525 -0.458243" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0502858 0.015211 0.001" pos="0.156976 -0.812391 0.609082" quat="0.774723 -0.500973 0.384146 0.0355278" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0991461 0.0422587 0.001" pos="-0.286867 -0.579538 0.609305" quat="0.276836 0.0297719 0.0537312 -0.958952" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0787278 0.0319239 0.001" pos="-0.0725622 -0.320339 0.824272" quat="0.0951406 -0.490167 0.248678 -0.829966" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.107547 0.0448785 0.001" pos="0.185714 -0.850129 0.571511" quat="0.861617 0.231135 0.287491 -0.348627" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103856 0.0355618 0.001" pos="0.0329643 -0.720608 0.704813" quat="0.726078 0.23275 -0.43173 0.48192" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0571409 0.0220672 0.001" pos="-0.25094 -0.51081 0.585201" quat="0.147603 -0.04864 0.669329 0.72653" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0967718 0.0321259 0.001" pos="0.186403 -0.56924 0.789286" quat="0.676603 -0.141695 0.0657964 -0.719584" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0432662 0.0161604 0.001" pos="0.0179901 -0.254094 0.653676" quat="0.847286 0.175672 0.324809 0.381767" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10403 0.0408374 0.001" pos="-0.119742 -0.347916 0.800869" quat="0.153304 -0.225518 0.434843 -0.858225" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0689193 0.0218819 0.001" pos="0.032724 -0.700147 0.729369" quat="0.356241 0.39111 0.0643001 0.846162" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0455352 0.0174634 0.001" pos="-0.00341912 -0.788729 0.70952" quat="0.593897 0.245381 -0.44042 0.626981" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0565556 0.020018 0.001" pos="0.0718803 -0.821754 0.682588" quat="0.944664 -0.230976 -0.208661 -0.103542" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0785957 0.0339871 0.001" pos="0.0919371 -0.836016 0.695735" quat="0.949903 0.225325 -0.213697 -0.0352969" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124925 0.0471292 0.001" pos="-0.117214 -0.339254 0.735415" quat="0.0606734 0.195272 0.216346 0.954663" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0706046 0.0240368 0.001" pos="0.0350515 -0.276152 0.72558" quat="0.775306 -0.103325 -0.0902191 0.61651" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0967806 0.0320471 0.001" pos="0.310814 -0.54752 0.566174" quat="0.851387 -0.290031 -0.175005 -0.400494" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0893496 0.0317205 0.001" pos="0.2426 -0.38864 0.877342" quat="0.77203 -0.0621646 -0.550236 -0.312004" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0867923 0.0341327 0.001" pos="-0.106226 -0.80651 0.658725" quat="0.12991 0.332796 -0.142374 0.923093" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.057543 0.0219665 0.001" pos="0.287623 -0.377706 0.818616" quat="0.937735 -0.0323231 -0.161602 -0.305766" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106376 0.037147 0.001" pos="-0.266959 -0.670945 0.629719" quat="0.524876 -0.176255 -0.352605 -0.754393" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0586925 0.024514 0.001" pos="-0.172163 -0.543408 0.666897" quat="0.332613 0.0323874 -0.0409241 0.941618" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0521272 0.0191629 0.001" pos="0.200644 -0.369748 0.809469" quat="0.655859 0.358411 -0.0879448 0.658526" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.095607 0.0407173 0.001" pos="0.0246271 -0.792182 0.708344" quat="0.458831 -0.335246 -0.416696 -0.709541" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0940483 0.040199 0.001" pos="-0.117142 -0.805746 0.657008" quat="0.0322984 0.319473 0.132796 0.937688" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.109791 0.0410985 0.001" pos="0.163088 -0.42544 0.70507" quat="0.625851 -0.389186 -0.522133 -0.429211" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0512407 0.0207898 0.001" pos="-0.0157958 -0.303171 0.723313" quat="0.588531 0.100682 0.0550635 0.800289" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0545007 0.0237972 0.001" pos="0.184637 -0.525983 0.780773" quat="0.678766 0.106205 -0.200695 -0.698368" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0476382 0.0188551 0.001" pos="-0.156228 -0.481231 0.65535" quat="0.877056 0.0608266 -0.303349 0.367494" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0786046 0.0302168 0.001" pos="0.258601 -0.38379 0.592039" quat="0.664202 -0.28846 -0.435309 0.534914" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.097828 0.0305957 0.001" pos="-0.0219033 -0.629297 0.711456" quat="0.893497 -0.229796 -0.274391 -0.271232" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0669218 0.0288797 0.001" pos="-0.332126 -0.653257 0.529495" quat="0.404221 0.305106 -0.035334 -0.861549" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0404213 0.0152558 0.001" pos="0.193263 -0.523985 0.771275" quat="0.670322 -0.0648987 0.0245015 -0.738821" material="leaf"/>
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
    <body name="avocado" pos="0.00265099 -0.358068 0.584208" quat="0.999998 -0.000503762 -0.00192276 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222242 0.0222242 0.0297576" pos="0 0 -0.00470701" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183261 0.0183261 0.0282746" pos="0 0 0.00619004" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0324646 0.000780402 -0.000943024 0.0537611" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000780402 -0.000943024 0.0537611 0.00312161 -0.00377209 0.0750575" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00312161 -0.00377209 0.0750575 0.00702362 -0.00848721 0.0963539" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0364719 -0.0219932 0.554321" xyaxes="-0.98242 -0.186683 0 -0.00936756 0.0492968 0.99874" fovy="69.4"/>
  </worldbody>
</mujoco>
