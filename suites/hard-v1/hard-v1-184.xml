<mujoco model="hard-v1-184">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.338476" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.338476 0.0577489 -0.471385 0.48141" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0577489 -0.471385 0.48141 0.0511666 -0.414649 0.578361" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0511666 -0.414649 0.578361 0.0792508 -0.361857 0.612938" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0511666 -0.414649 0.578361 0.0210811 -0.349936 0.631849" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0577489 -0.471385 0.48141 0.0909157 -0.393082 0.542996" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0909157 -0.393082 0.542996 0.11659 -0.359958 0.604118" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0909157 -0.393082 0.542996 0.088564 -0.32053 0.56894" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0909157 -0.393082 0.542996 0.14213 -0.347802 0.571639" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.338476 -0.0512516 -0.535062 0.488005" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0512516 -0.535062 0.488005 -0.105497 -0.577435 0.597252" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.105497 -0.577435 0.597252 -0.13009 -0.622125 0.679436" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.105497 -0.577435 0.597252 -0.1388 -0.558568 0.673149" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0512516 -0.535062 0.488005 -0.138114 -0.574766 0.551417" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.138114 -0.574766 0.551417 -0.163439 -0.610566 0.605139" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.138114 -0.574766 0.551417 -0.205608 -0.552142 0.587092" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.138114 -0.574766 0.551417 -0.180472 -0.614615 0.609738" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0512516 -0.535062 0.488005 -0.115628 -0.486278 0.551986" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.115628 -0.486278 0.551986 -0.150452 -0.475349 0.622416" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.115628 -0.486278 0.551986 -0.169596 -0.449791 0.572717" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.115628 -0.486278 0.551986 -0.144022 -0.431889 0.601844" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.338476 0.0662963 -0.574859 0.440714" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0662963 -0.574859 0.440714 0.0835387 -0.628848 0.526518" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0835387 -0.628848 0.526518 0.103595 -0.694401 0.555485" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0835387 -0.628848 0.526518 0.115614 -0.622231 0.584252" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0662963 -0.574859 0.440714 0.0995699 -0.573323 0.535466" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0995699 -0.573323 0.535466 0.115102 -0.530951 0.60189" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0995699 -0.573323 0.535466 0.121554 -0.541368 0.605822" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0995699 -0.573323 0.535466 0.148576 -0.57106 0.577375" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.01 -0.5 0.338476 0.0455859 -0.389998 0.641212" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114221 0.0440861 0.001" pos="0.0583835 -0.6008 0.701609" quat="0.288596 -0.415068 -0.0450509 -0.861627" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0909407 0.0347649 0.001" pos="-0.223166 -0.383776 0.551328" quat="0.279596 -0.213794 0.127401 0.927301" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.108718 0.0415627 0.001" pos="-0.105488 -0.692609 0.663862" quat="0.804511 -0.372845 -0.0905096 -0.453384" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0895151 0.0368718 0.001" pos="-0.207573 -0.543311 0.687326" quat="0.41197 0.538879 -0.38233 0.627466" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0764534 0.0278156 0.001" pos="-0.182325 -0.384824 0.512908" quat="0.377184 -0.508964 -0.178589 0.752857" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0591976 0.0180654 0.001" pos="0.193235 -0.55513 0.606773" quat="0.865296 -0.493578 0.00780043 -0.0870724" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.113428 0.0376673 0.001" pos="-0.0817641 -0.638083 0.751349" quat="0.83849 0.0416838 -0.426702 -0.336336" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0704961 0.030181 0.001" pos="-0.138379 -0.564978 0.742484" quat="0.669812 -0.053654 -0.586683 0.451968" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0822972 0.025134 0.001" pos="-0.114395 -0.540356 0.685191" quat="0.819604 0.116378 -0.442551 -0.344751" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0622572 0.0198083 0.001" pos="0.171996 -0.681059 0.559541" quat="0.935104 0.336685 -0.107305 -0.0266334" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0433586 0.0190213 0.001" pos="0.137376 -0.361046 0.607789" quat="0.895811 -0.44218 0.0365191 0.0257861" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0478274 0.0193462 0.001" pos="0.143882 -0.293285 0.540461" quat="0.638552 -0.325881 0.0331836 0.696385" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0611328 0.0264287 0.001" pos="-0.0931271 -0.376507 0.613625" quat="0.897901 0.167406 -0.0102888 0.406992" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0561666 0.0215313 0.001" pos="0.0604298 -0.609293 0.620727" quat="0.150363 0.385493 -0.0861632 0.90629" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105918 0.0428121 0.001" pos="-0.208968 -0.389708 0.566655" quat="0.41277 -0.106964 -0.048887 0.903211" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0747827 0.0304731 0.001" pos="0.103507 -0.338465 0.635089" quat="0.624371 0.269534 -0.489313 0.545972" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0745214 0.0317834 0.001" pos="-0.145404 -0.476527 0.668795" quat="0.336001 -0.566767 -0.188428 -0.728267" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0982688 0.0328358 0.001" pos="0.137881 -0.708481 0.662518" quat="0.675264 -0.442006 -0.44764 -0.385056" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.122092 0.0419984 0.001" pos="-0.300245 -0.580853 0.566783" quat="0.11316 -0.0351361 0.525036 0.842791" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0468221 0.0204386 0.001" pos="-0.172437 -0.516059 0.647504" quat="0.411078 -0.102144 0.0103913 0.9058" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0900445 0.0313902 0.001" pos="4.489e-05 -0.306275 0.610859" quat="0.421973 -0.0898241 -0.338755 0.836132" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101158 0.0418584 0.001" pos="0.00778123 -0.27086 0.623149" quat="0.398678 -0.182802 -0.463328 0.770043" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.096862 0.0300807 0.001" pos="0.182065 -0.465442 0.592753" quat="0.806016 0.00516231 -0.081523 0.58623" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0765588 0.0270791 0.001" pos="0.0584068 -0.555889 0.668905" quat="0.0822007 -0.429608 0.141166 -0.888117" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.110871 0.0466847 0.001" pos="-0.110251 -0.74024 0.648122" quat="0.733139 0.178439 -0.0330387 -0.655419" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120609 0.05 0.001" pos="-0.263281 -0.556926 0.629635" quat="0.0246738 -0.0853208 -0.00295774 0.996044" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116375 0.05 0.001" pos="-0.274642 -0.64872 0.637148" quat="0.467199 -0.0100508 -0.412315 -0.782061" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.102083 0.0390996 0.001" pos="0.228814 -0.622073 0.554351" quat="0.991661 -0.00526116 0.128757 0.00136538" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0877144 0.0379064 0.001" pos="-0.08101 -0.347081 0.62799" quat="0.014353 -0.0192369 -0.281449 0.959276" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0808829 0.0269267 0.001" pos="0.206941 -0.638405 0.561167" quat="0.954034 0.263153 0.0891896 -0.112319" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0671958 0.0217109 0.001" pos="-0.0765525 -0.524845 0.710132" quat="0.920305 0.0999513 -0.269355 0.265512" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0857673 0.0382175 0.001" pos="0.097576 -0.371783 0.709532" quat="0.756674 -0.161876 -0.608544 -0.175824" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.099059 0.0400781 0.001" pos="-0.0703484 -0.332429 0.575623" quat="0.112902 -0.21932 -0.243152 0.938099" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124587 0.0403756 0.001" pos="-0.0329025 -0.382283 0.648552" quat="0.925378 0.0325073 -0.247926 0.28487" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0737183 0.0223104 0.001" pos="-0.193604 -0.412236 0.582354" quat="0.422531 -0.0651578 0.0407534 0.903084" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0929367 0.0357579 0.001" pos="0.155419 -0.443618 0.557619" quat="0.824736 0.124154 0.274857 0.478383" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0504288 0.0158785 0.001" pos="-0.187022 -0.519185 0.655775" quat="0.335363 -0.0894698 0.0715254 0.935099" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0511294 0.021943 0.001" pos="-0.174414 -0.611184 0.691485" quat="0.469767 -0.100207 -0.10949 -0.870224" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0417193 0.0160931 0.001" pos="0.155855 -0.562782 0.616545" quat="0.929738 -0.144034 -0.217889 -0.25955" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0778332 0.0250657 0.001" pos="0.0848668 -0.287459 0.572986" quat="0.589174 0.0777858 -0.0598204 0.802025" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0992696 0.0417751 0.001" pos="-0.077199 -0.410051 0.674521" quat="0.886834 -0.103017 -0.344288 0.290479" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0707762 0.0309288 0.001" pos="0.119093 -0.28386 0.623969" quat="0.552643 0.245563 -0.210678 0.768049" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0462962 0.0163766 0.001" pos="0.128423 -0.474694 0.581523" quat="0.754063 -0.200136 0.0549362 0.623151" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118019 0.0449867 0.001" pos="0.0917822 -0.250631 0.592654" quat="0.787586 -0.348427 -0.0886542 0.500447" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0925881 0.0337692 0.001" pos="-0.0781872 -0.324197 0.600511" quat="0.135412 -0.13624 0.067249 0.979071" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0520422 0.0197757 0.001" pos="0.0668713 -0.301626 0.639856" quat="0.915597 0.0564408 -0.0408127 0.396019" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0585979 0.0193712 0.001" pos="0.123983 -0.289089 0.585691" quat="0.73675 0.0861481 0.24301 0.625079" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0696248 0.029834 0.001" pos="0.205429 -0.339596 0.516781" quat="0.937653 0.0206302 0.343418 0.0494461" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116994 0.0426381 0.001" pos="-0.0733294 -0.698807 0.644075" quat="0.881289 0.254303 -0.255532 -0.305555" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0422928 0.0161128 0.001" pos="-0.171827 -0.398851 0.547361" quat="0.688554 -0.011632 0.306771 0.657001" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0989603 0.0366608 0.001" pos="0.190375 -0.455889 0.564653" quat="0.884676 -0.229046 0.0571371 0.402021" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0686789 0.0257328 0.001" pos="-0.121922 -0.482996 0.646659" quat="0.69638 -0.180794 -0.216382 0.65996" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0508693 0.0158381 0.001" pos="-0.12925 -0.686261 0.664446" quat="0.69238 0.164291 -0.00237027 -0.702576" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0433496 0.0194492 0.001" pos="-0.115718 -0.469742 0.629942" quat="0.674674 -0.38434 -0.50757 -0.373458" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0584732 0.0254443 0.001" pos="0.0169671 -0.375389 0.694663" quat="0.31014 -0.585809 -0.205388 -0.72004" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0520773 0.0200552 0.001" pos="0.165999 -0.583029 0.633901" quat="0.711193 -0.570524 0.0340659 -0.409325" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.114368 0.0406563 0.001" pos="0.0577321 -0.528643 0.652275" quat="0.455405 0.262485 -0.089703 0.845968" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0650622 0.0228369 0.001" pos="0.0789608 -0.563299 0.665588" quat="0.394749 -0.344193 -0.318993 -0.789904" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.119367 0.0391755 0.001" pos="0.152435 -0.690879 0.618173" quat="0.668869 -0.375903 0.0377946 -0.640221" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0751413 0.025451 0.001" pos="-0.197584 -0.5002 0.643525" quat="0.346324 0.165163 0.623521 0.681178" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114935 0.0458035 0.001" pos="0.199553 -0.366847 0.580876" quat="0.994439 -0.0445335 0.0877776 0.0374668" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0726297 0.0272019 0.001" pos="-0.274606 -0.58868 0.547303" quat="0.220277 0.240383 -0.00099442 -0.945354" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0788076 0.0321208 0.001" pos="-0.193513 -0.443403 0.658852" quat="0.328509 0.483318 -0.375227 0.719507" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0913694 0.0384022 0.001" pos="0.232369 -0.54804 0.518013" quat="0.912644 0.276056 0.300096 0.0285637" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0875543 0.0376343 0.001" pos="-0.0627255 -0.552875 0.741689" quat="0.906672 -0.221009 -0.354931 -0.0559062" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0707304 0.0305739 0.001" pos="0.118441 -0.484724 0.530905" quat="0.758954 0.0987134 0.216377 0.606156" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.101042 0.0446429 0.001" pos="0.179147 -0.437647 0.660434" quat="0.828798 0.29973 -0.402789 -0.247017" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0610925 0.0252903 0.001" pos="0.0160258 -0.325844 0.55913" quat="0.581805 -0.157908 0.305431 0.737075" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0477741 0.0189706 0.001" pos="0.118153 -0.568345 0.652219" quat="0.660447 -0.296842 -0.336339 -0.602138" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.109792 0.0360077 0.001" pos="0.228634 -0.33326 0.564478" quat="0.983651 0.0388045 0.11784 0.13053" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0429606 0.0192067 0.001" pos="-0.194775 -0.552378 0.661096" quat="0.0940029 -0.0537747 0.475877 0.872819" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0770299 0.0236393 0.001" pos="0.146681 -0.344445 0.559051" quat="0.943547 -0.110186 0.23985 0.200126" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0979821 0.035263 0.001" pos="-0.116184 -0.372716 0.599758" quat="0.741204 -0.020891 -0.160941 0.651366" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0545463 0.0171053 0.001" pos="0.0614631 -0.719299 0.599344" quat="0.242013 -0.392867 0.0413053 -0.886216" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.111863 0.0388614 0.001" pos="0.226097 -0.41607 0.634875" quat="0.964043 -0.0485464 -0.114251 -0.234971" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0992584 0.036849 0.001" pos="0.114306 -0.271393 0.650985" quat="0.253186 0.563843 0.266917 0.739414" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0630638 0.02361 0.001" pos="-0.0283561 -0.375846 0.683259" quat="0.303394 -0.282408 -0.385815 -0.824224" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103817 0.0420687 0.001" pos="-0.182764 -0.534868 0.689468" quat="0.558116 0.299059 -0.327509 0.70129" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0577433 0.0194045 0.001" pos="0.177812 -0.338098 0.576232" quat="0.957858 -0.170203 0.0992017 0.209043" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0407879 0.0160225 0.001" pos="-0.120014 -0.670693 0.658199" quat="0.667464 0.341188 -0.18223 -0.636298" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0507084 0.018494 0.001" pos="0.0933489 -0.569315 0.646175" quat="0.220245 -0.55033 0.128509 -0.795056" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.12353 0.0468754 0.001" pos="-0.112185 -0.674888 0.73079" quat="0.671917 -0.324204 -0.128249 -0.65343" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107174 0.038368 0.001" pos="-0.203641 -0.70783 0.548047" quat="0.472127 0.309482 -0.116208 -0.817198" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0588049 0.0263858 0.001" pos="-0.255682 -0.605911 0.594061" quat="0.399658 -0.0322531 -0.0442939 -0.915025" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0921691 0.0364332 0.001" pos="-0.136512 -0.683023 0.534108" quat="0.718976 -0.093091 0.231037 -0.648868" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0447769 0.0192253 0.001" pos="0.156801 -0.34008 0.566785" quat="0.939224 -0.146158 0.117487 0.287565" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0759796 0.0235075 0.001" pos="-0.243513 -0.574607 0.629063" quat="0.239834 0.049125 -0.364162 0.898583" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0483686 0.0198994 0.001" pos="-0.225878 -0.613706 0.595945" quat="0.012788 0.0729824 -0.204255 -0.97611" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0717531 0.0298409 0.001" pos="0.106453 -0.696023 0.62894" quat="0.577255 -0.337605 -0.0113896 -0.743417" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0597659 0.0197087 0.001" pos="0.110078 -0.551416 0.572028" quat="0.739035 0.0658058 -0.0429748 0.669067" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0613297 0.0264896 0.001" pos="-0.0910315 -0.606516 0.617798" quat="0.929299 0.00885443 -0.343074 -0.136475" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117968 0.0372807 0.001" pos="0.0256486 -0.456055 0.640524" quat="0.262995 0.264951 0.363637 0.853465" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0492074 0.0217389 0.001" pos="0.0410362 -0.328416 0.652232" quat="0.357795 0.272755 -0.189971 0.872639" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0599363 0.0188208 0.001" pos="0.0965585 -0.300597 0.582505" quat="0.56433 0.172294 -0.0330387 0.806694" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0535586 0.0161979 0.001" pos="0.166717 -0.691498 0.566102" quat="0.930136 -0.344867 -0.0858226 -0.0924529" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.114778 0.0374543 0.001" pos="-0.182246 -0.339398 0.523019" quat="0.488269 -0.318158 0.0461987 0.811317" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0620652 0.0213571 0.001" pos="-0.142376 -0.6722 0.583414" quat="0.789868 0.0887259 -0.0528482 -0.60452" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0476155 0.021386 0.001" pos="0.13437 -0.509845 0.541239" quat="0.831881 0.179415 0.250595 0.461505" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0918129 0.0309754 0.001" pos="-0.122392 -0.341584 0.553584" quat="0.761357 -0.0886788 0.193754 0.612316" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117158 0.0354319 0.001" pos="-0.20953 -0.427626 0.631208" quat="0.521781 0.461418 0.268526 0.665381" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0905858 0.0282857 0.001" pos="-0.123947 -0.720982 0.648714" quat="0.677362 0.2443 -0.0857946 -0.688576" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0623406 -0.343099 0.3" quat="0.97111 0 0 -0.238632" material="board"/>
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
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0476594 -0.383099 0.532419" quat="0.999681 0.00683365 -0.0243019 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177195 0.0177195 0.0284951" pos="0 0 -0.000528851" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173048 0.0173048 0.0283284" pos="0 0 0.000695476" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0270239 0.000357489 -0.000601305 0.0542992" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000357489 -0.000601305 0.0542992 0.00142996 -0.00240522 0.0815745" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00142996 -0.00240522 0.0815745 0.0032174 -0.00541175 0.10885" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0222283 0.00872496 0.491227" xyaxes="-0.9979 -0.064768 0 -0.00675761 0.104117 0.994542" fovy="69.4"/>
  </worldbody>
</mujoco>
