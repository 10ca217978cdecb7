<mujoco model="hard-v2-100">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.284229" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.284229 0.00717416 -0.580024 0.448896" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00717416 -0.580024 0.448896 0.0870363 -0.550615 0.545057" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0870363 -0.550615 0.545057 0.130094 -0.556512 0.617914" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0870363 -0.550615 0.545057 0.126224 -0.551473 0.617086" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.00717416 -0.580024 0.448896 -0.0602342 -0.684166 0.512251" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0602342 -0.684166 0.512251 -0.0788665 -0.768066 0.544548" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0602342 -0.684166 0.512251 -0.107192 -0.722653 0.58989" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.00717416 -0.580024 0.448896 0.0534635 -0.660085 0.526296" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0534635 -0.660085 0.526296 0.104053 -0.674745 0.586258" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0534635 -0.660085 0.526296 0.0565272 -0.725634 0.592394" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.284229 0.107301 -0.566557 0.461433" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.107301 -0.566557 0.461433 0.135805 -0.582358 0.607345" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.135805 -0.582358 0.607345 0.18168 -0.628501 0.681052" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.135805 -0.582358 0.607345 0.193253 -0.626793 0.679003" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.135805 -0.582358 0.607345 0.134431 -0.596497 0.7243" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.107301 -0.566557 0.461433 0.193117 -0.637097 0.544737" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.193117 -0.637097 0.544737 0.282626 -0.680928 0.573105" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.193117 -0.637097 0.544737 0.232775 -0.651773 0.626978" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.284229 0.0713152 -0.448863 0.425347" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0713152 -0.448863 0.425347 0.124074 -0.373628 0.472038" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.124074 -0.373628 0.472038 0.123436 -0.314084 0.52167" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.124074 -0.373628 0.472038 0.158915 -0.308271 0.466702" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.124074 -0.373628 0.472038 0.152465 -0.339646 0.520997" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0713152 -0.448863 0.425347 0.0737987 -0.391433 0.505266" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.0737987 -0.391433 0.505266 0.0580779 -0.337771 0.535532" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0737987 -0.391433 0.505266 0.059342 -0.354274 0.562956" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.284229 -0.0499978 -0.468639 0.56445" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0499978 -0.468639 0.56445 -0.195548 -0.434898 0.732408" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.195548 -0.434898 0.732408 -0.212609 -0.399783 0.800971" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.195548 -0.434898 0.732408 -0.308072 -0.441047 0.798543" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.195548 -0.434898 0.732408 -0.221094 -0.387185 0.780321" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0499978 -0.468639 0.56445 -0.131615 -0.519584 0.751287" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.131615 -0.519584 0.751287 -0.201732 -0.600277 0.867437" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.131615 -0.519584 0.751287 -0.230594 -0.536377 0.8453" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0499978 -0.468639 0.56445 -0.198101 -0.417168 0.704929" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.198101 -0.417168 0.704929 -0.213367 -0.394768 0.794216" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.198101 -0.417168 0.704929 -0.223576 -0.372762 0.75673" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.284229 -0.0912085 -0.587154 0.498386" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0912085 -0.587154 0.498386 -0.217081 -0.697336 0.588386" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.217081 -0.697336 0.588386 -0.300278 -0.804381 0.612696" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.217081 -0.697336 0.588386 -0.307921 -0.71907 0.707962" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.217081 -0.697336 0.588386 -0.265776 -0.793925 0.654025" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0912085 -0.587154 0.498386 -0.243299 -0.606477 0.581938" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.243299 -0.606477 0.581938 -0.309787 -0.568678 0.669918" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.243299 -0.606477 0.581938 -0.348849 -0.547004 0.636037" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0912085 -0.587154 0.498386 -0.10695 -0.62366 0.648292" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.10695 -0.62366 0.648292 -0.0955732 -0.649723 0.75333" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.10695 -0.62366 0.648292 -0.127549 -0.681109 0.755152" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.10695 -0.62366 0.648292 -0.113227 -0.692332 0.737673" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.131615 -0.519584 0.751287 0.0186453 -0.378229 0.724205" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.042799 0.0162691 0.001" pos="0.0906659 -0.27433 0.496898" quat="0.461032 -0.0616699 0.32762 0.822382" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0806924 0.0271543 0.001" pos="-0.0995417 -0.6123 0.845483" quat="0.896799 0.148989 -0.302902 -0.286016" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0485715 0.0184906 0.001" pos="-0.136911 -0.777049 0.564773" quat="0.0594841 -0.186701 0.194598 -0.961112" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0558956 0.024884 0.001" pos="-0.236913 -0.498339 0.76862" quat="0.154059 -0.24814 -0.255922 0.921519" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104741 0.0342676 0.001" pos="0.0974677 -0.223927 0.418368" quat="0.353504 -0.372315 -0.276088 0.812522" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0517428 0.0214395 0.001" pos="-0.204047 -0.397105 0.844083" quat="0.62544 -0.486347 -0.418363 -0.444145" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105858 0.0382306 0.001" pos="-0.0516049 -0.353549 0.526063" quat="0.0602709 0.0528693 0.229421 0.97002" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0593593 0.0186772 0.001" pos="0.183089 -0.699306 0.671464" quat="0.637092 0.188148 -0.155212 -0.73118" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108976 0.037881 0.001" pos="-0.181252 -0.634095 0.624184" quat="0.404228 0.116107 -0.187097 0.887758" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0747381 0.0245187 0.001" pos="0.154637 -0.682798 0.731769" quat="0.749178 -0.226009 0.102794 -0.614073" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0686043 0.0271162 0.001" pos="0.192147 -0.580516 0.579937" quat="0.976179 0.048193 0.103646 -0.184417" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0999363 0.0399008 0.001" pos="0.183649 -0.26988 0.440101" quat="0.835298 -0.123587 0.187379 0.501888" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110878 0.048916 0.001" pos="0.136204 -0.225733 0.439112" quat="0.715607 -0.194772 0.210583 0.636887" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0968007 0.0357677 0.001" pos="0.0979098 -0.227691 0.471535" quat="0.462571 -0.241308 -0.419371 0.742917" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108673 0.0486459 0.001" pos="-0.024992 -0.624935 0.778518" quat="0.568585 -0.740648 -0.297916 -0.198488" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.116452 0.0485611 0.001" pos="0.0926639 -0.317512 0.660235" quat="0.652984 0.452025 -0.435471 0.423852" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118062 0.05 0.001" pos="0.153241 -0.199996 0.541625" quat="0.638938 0.271656 -0.139647 0.706017" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.121191 0.05 0.001" pos="-0.235003 -0.753022 0.731741" quat="0.22789 -0.0314112 0.226039 -0.946565" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105619 0.0439191 0.001" pos="0.167166 -0.706519 0.603742" quat="0.946277 0.263142 -0.187923 -0.000838088" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0631781 0.0276353 0.001" pos="-0.0607475 -0.774277 0.625803" quat="0.717844 -0.530793 0.0130071 -0.450322" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0699651 0.026702 0.001" pos="-0.31721 -0.481474 0.659385" quat="0.588079 0.468281 0.168526 0.637553" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0519124 0.0210591 0.001" pos="-0.18904 -0.338098 0.793164" quat="0.628233 -0.527915 -0.321676 0.472392" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0613811 0.0261077 0.001" pos="0.218908 -0.314396 0.493036" quat="0.939938 -0.226849 0.143908 0.210585" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.071333 0.0307337 0.001" pos="0.209201 -0.635617 0.736178" quat="0.965003 -0.0380979 -0.0929672 -0.242228" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0761262 0.024944 0.001" pos="-0.265597 -0.651004 0.826792" quat="0.325038 0.209596 0.0946022 -0.917317" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0908343 0.0393474 0.001" pos="-0.192609 -0.831219 0.708314" quat="0.732994 -0.522095 -0.116449 -0.420211" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0805107 0.0324109 0.001" pos="-0.380046 -0.779187 0.583125" quat="0.0745478 -0.129426 0.142126 0.978515" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0900797 0.0306323 0.001" pos="0.111985 -0.498322 0.738056" quat="0.418451 0.465543 0.34432 0.699724" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0961155 0.03052 0.001" pos="-0.370611 -0.523976 0.759067" quat="0.35384 0.305587 -0.234141 -0.852403" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0761873 0.0309718 0.001" pos="0.0973718 -0.624607 0.662534" quat="0.484045 -0.332798 0.0288501 -0.808773" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.103986 0.0325804 0.001" pos="0.0272439 -0.779996 0.54099" quat="0.939135 -0.0893607 -0.0562142 -0.326925" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0975933 0.0403166 0.001" pos="-0.112712 -0.424202 0.820806" quat="0.9585 -0.0834011 -0.242361 -0.124836" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0856443 0.035798 0.001" pos="-0.264269 -0.82884 0.562319" quat="0.464817 0.437123 -0.034257 -0.769217" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0715266 0.029123 0.001" pos="0.181151 -0.24747 0.524109" quat="0.697064 0.377617 -0.156823 0.588994" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0405404 0.015 0.001" pos="-0.193369 -0.345684 0.784582" quat="0.776638 0.236392 0.127132 0.569903" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0674924 0.0258308 0.001" pos="-0.31117 -0.717977 0.634481" quat="0.113852 0.119705 -0.316606 0.934061" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0829335 0.0250668 0.001" pos="-0.146065 -0.676836 0.878923" quat="0.863638 0.133031 -0.177237 -0.452791" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0902952 0.037942 0.001" pos="0.259087 -0.553594 0.665002" quat="0.957032 0.0502881 -0.0537203 0.28049" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0789343 0.0270149 0.001" pos="0.200775 -0.656653 0.698472" quat="0.894528 -0.224452 0.00460669 -0.386549" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105061 0.0413569 0.001" pos="-0.242078 -0.444763 0.878784" quat="0.598235 -0.36941 -0.580868 -0.410174" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0473971 0.0201172 0.001" pos="-0.168031 -0.362165 0.785349" quat="0.903164 -0.0289398 -0.0559693 0.424647" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.114775 0.0398845 0.001" pos="-0.0492788 -0.710272 0.654658" quat="-0.00336365 0.307882 0.0320003 0.95088" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0429751 0.0170139 0.001" pos="-0.19532 -0.614594 0.794873" quat="0.521619 0.190037 0.114937 -0.823766" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0913768 0.0314823 0.001" pos="0.202853 -0.5719 0.688362" quat="0.605392 -0.0407765 -0.54567 0.577997" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0724018 0.0288051 0.001" pos="0.111941 -0.25735 0.425134" quat="0.443392 -0.280402 0.0131657 0.851237" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120417 0.0402305 0.001" pos="-0.240662 -0.276465 0.707835" quat="0.628234 -0.157673 0.2183 0.729936" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0887823 0.0311494 0.001" pos="0.0966593 -0.693816 0.682659" quat="0.805541 0.210834 -0.458636 0.310331" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.112317 0.04095 0.001" pos="0.273681 -0.286125 0.504109" quat="0.956859 0.222115 -0.117371 0.145982" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0841551 0.0253302 0.001" pos="-0.214418 -0.698325 0.717409" quat="0.17747 -0.00521648 0.211113 -0.961202" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0880595 0.0332009 0.001" pos="-0.317874 -0.8169 0.696073" quat="0.538725 0.322587 -0.424035 -0.652615" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0786616 0.0286636 0.001" pos="-0.288159 -0.347634 0.782393" quat="0.303927 -0.0656854 0.122622 0.942485" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.094255 0.0370109 0.001" pos="-0.288479 -0.885296 0.540239" quat="0.744107 0.0174692 0.43371 -0.507834" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0832442 0.0283914 0.001" pos="-0.00415316 -0.797462 0.563924" quat="0.421254 0.117135 0.0952881 -0.894284" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.115196 0.0418774 0.001" pos="-0.178958 -0.793504 0.717116" quat="0.509309 0.201785 -0.0685426 -0.83378" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0593808 0.0266181 0.001" pos="0.190114 -0.362048 0.430144" quat="0.911138 0.291913 0.283706 -0.0642275" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0777631 0.0332302 0.001" pos="-0.360512 -0.480406 0.579021" quat="0.524239 -0.304088 0.0577738 0.793326" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0760569 0.0312759 0.001" pos="-0.112603 -0.602525 0.877979" quat="0.911619 -0.00139196 -0.350936 -0.213994" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107421 0.044299 0.001" pos="0.149789 -0.267172 0.519393" quat="0.92288 0.0719011 0.0635661 0.372936" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102899 0.033067 0.001" pos="0.30014 -0.700631 0.465846" quat="0.857681 0.113523 0.432339 -0.254122" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104111 0.0394375 0.001" pos="0.193947 -0.499667 0.744735" quat="0.75181 0.428402 0.0467857 0.499064" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.084497 0.0339877 0.001" pos="-0.25888 -0.857397 0.664552" quat="0.674413 -0.393735 -0.0663398 -0.621079" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.079264 0.0257416 0.001" pos="-0.359094 -0.787298 0.66558" quat="0.020739 0.0677301 0.221123 0.97267" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.103198 0.0355811 0.001" pos="-0.379102 -0.79512 0.659282" quat="0.397423 -0.0043329 0.391634 -0.829855" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0721507 0.031957 0.001" pos="0.184555 -0.307518 0.389926" quat="0.806991 0.215971 0.549151 -0.023584" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0868237 0.0266945 0.001" pos="-0.338717 -0.789722 0.643346" quat="0.443137 0.0774474 0.126592 -0.884085" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.118305 0.040368 0.001" pos="-0.0656547 -0.34737 0.545969" quat="0.0604317 0.0825213 -0.108022 0.988873" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0532637 0.0199502 0.001" pos="-0.33896 -0.65993 0.722068" quat="0.45613 0.254164 0.230953 0.820979" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118857 0.0442898 0.001" pos="0.297969 -0.573995 0.669347" quat="0.799048 -0.576805 -0.111614 0.127904" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.10045 0.038596 0.001" pos="-0.308488 -0.363171 0.871839" quat="0.260183 0.592555 0.24486 0.72196" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103093 0.0311403 0.001" pos="0.184706 -0.736855 0.640968" quat="0.728536 -0.0563443 0.235908 -0.640631" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0616789 0.0203917 0.001" pos="-0.326218 -0.37993 0.840672" quat="0.612094 -0.0610769 -0.511804 0.599723" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0461882 0.0190793 0.001" pos="0.0903833 -0.316814 0.525299" quat="0.826367 -0.117269 0.0189038 0.550462" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0466764 0.0155922 0.001" pos="0.124117 -0.352945 0.560681" quat="0.480594 -0.521862 -0.352856 -0.610067" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103284 0.044066 0.001" pos="-0.303512 -0.557099 0.845274" quat="0.116754 0.0257051 0.228102 0.96627" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104558 0.0395288 0.001" pos="0.135093 -0.716694 0.732195" quat="0.344587 -0.371527 0.245463 -0.826423" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0859858 0.0371426 0.001" pos="-0.214313 -0.625606 0.876993" quat="0.721992 0.0147756 -0.307792 -0.619494" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0661866 0.0264496 0.001" pos="-0.180559 -0.327209 0.765106" quat="0.776629 0.248611 0.131907 0.563597" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0939237 0.0418411 0.001" pos="-0.386636 -0.745022 0.643106" quat="-0.0784771 0.233665 -0.781917 -0.57258" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0674033 0.0285457 0.001" pos="-0.117109 -0.758699 0.693478" quat="0.677351 0.111255 0.169164 -0.707249" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0439419 0.0168885 0.001" pos="-0.0598203 -0.713573 0.740905" quat="0.972492 -0.0693406 -0.0492525 -0.216856" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.117009 0.0371845 0.001" pos="-0.014968 -0.269537 0.502109" quat="0.445424 -0.043432 0.27077 0.852288" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0714767 0.02304 0.001" pos="0.200481 -0.595745 0.590589" quat="0.961759 0.0336502 0.122093 -0.242859" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11412 0.0381709 0.001" pos="0.0724103 -0.664482 0.631828" quat="0.584542 -0.180586 -0.134078 -0.779566" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.10105 0.0355979 0.001" pos="-0.164543 -0.294399 0.793789" quat="0.828348 0.144679 0.12915 0.525573" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100314 0.0304659 0.001" pos="0.168535 -0.761708 0.548889" quat="0.874875 0.149569 0.0971347 -0.45032" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0947945 0.0351607 0.001" pos="-0.0861318 -0.621648 0.837637" quat="0.812671 0.167859 -0.3773 0.411138" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0943091 0.0346909 0.001" pos="0.335386 -0.7209 0.486115" quat="0.74934 0.424054 0.297618 -0.412422" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0637262 0.0262707 0.001" pos="-0.0768071 -0.574932 0.754859" quat="0.79644 -0.0933219 -0.345659 0.487333" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0999135 0.0379875 0.001" pos="-0.285672 -0.563261 0.71087" quat="0.677288 0.0386772 -0.707585 0.197757" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0550937 0.0205425 0.001" pos="-0.177891 -0.709402 0.729209" quat="0.181055 -0.0262483 0.062287 -0.981147" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0422897 0.015 0.001" pos="0.231296 -0.6269 0.638668" quat="0.971628 0.0122887 0.217109 -0.0930177" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0611017 0.024443 0.001" pos="0.252104 -0.682257 0.493081" quat="0.723874 0.446799 0.257843 -0.458142" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0823626 0.0325206 0.001" pos="-0.179736 -0.38909 0.86835" quat="0.782834 0.314993 -0.501764 0.19022" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.102852 0.0431279 0.001" pos="-0.21091 -0.77854 0.726726" quat="0.805309 -0.258878 -0.271769 -0.458914" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0737203 0.0245417 0.001" pos="-0.0693908 -0.80053 0.609321" quat="0.778848 -0.326238 0.0811925 -0.529503" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0853336 0.0308176 0.001" pos="0.228801 -0.560571 0.657701" quat="0.71788 0.0750016 -0.264238 0.639688" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110891 0.0481182 0.001" pos="-0.0968204 -0.387585 0.831269" quat="0.886314 -0.408521 -0.212612 -0.0485166" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0534087 0.0212064 0.001" pos="0.298928 -0.648009 0.612109" quat="0.932442 0.347718 0.0977336 -0.00965687" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.111144 0.0408233 0.001" pos="0.222613 -0.515852 0.75798" quat="0.808425 0.442219 0.0029281 0.388436" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0433336 0.015 0.001" pos="0.183036 -0.683975 0.676992" quat="0.503774 -0.402399 0.492809 -0.584316" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118661 0.035821 0.001" pos="0.00387253 -0.802409 0.503292" quat="0.487502 0.266992 -0.0329411 -0.830645" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102398 0.0410187 0.001" pos="0.165663 -0.582414 0.683041" quat="0.469653 0.21019 -0.389984 0.763649" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.121165 0.0372331 0.001" pos="0.171172 -0.213615 0.472965" quat="0.75188 -0.0580552 0.185944 0.629866" material="leaf"/>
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
    <body name="avocado" pos="0.0420709 -0.383424 0.600416" quat="0.995952 -0.000339369 -0.0898908 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209151 0.0209151 0.0282415" pos="0 0 -0.00815541" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148966 0.0148966 0.025672" pos="0 0 0.0107249" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0343969 -9.79857e-05 0.000567755 0.0649267" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-9.79857e-05 0.000567755 0.0649267 -0.000391943 0.00227102 0.0954565" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000391943 0.00227102 0.0954565 -0.000881871 0.00510979 0.125986" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0597566 -0.12267 0.639492" xyaxes="-0.999983 0.00590216 0 -0.00095201 -0.161296 0.986906" fovy="69.4"/>
  </worldbody>
</mujoco>
