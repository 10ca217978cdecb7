<mujoco model="hard-v2-241">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307185" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307185 0.0985677 -0.465538 0.482539" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0985677 -0.465538 0.482539 0.153001 -0.339307 0.548892" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.153001 -0.339307 0.548892 0.209592 -0.294431 0.569654" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.153001 -0.339307 0.548892 0.143335 -0.285595 0.598879" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0985677 -0.465538 0.482539 0.12133 -0.367801 0.563617" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.12133 -0.367801 0.563617 0.164421 -0.320112 0.615479" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.12133 -0.367801 0.563617 0.126992 -0.283483 0.589253" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.12133 -0.367801 0.563617 0.155266 -0.327531 0.635938" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0985677 -0.465538 0.482539 0.108899 -0.435091 0.619972" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.108899 -0.435091 0.619972 0.103374 -0.355672 0.698298" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.108899 -0.435091 0.619972 0.139608 -0.451378 0.722632" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.307185 -0.058972 -0.451953 0.593855" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.058972 -0.451953 0.593855 0.00146734 -0.404128 0.783277" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.00146734 -0.404128 0.783277 0.0116945 -0.424754 0.926479" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.00146734 -0.404128 0.783277 -0.0359477 -0.38032 0.905038" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.00146734 -0.404128 0.783277 0.0643393 -0.3688 0.887839" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.058972 -0.451953 0.593855 -0.048965 -0.325928 0.784539" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.048965 -0.325928 0.784539 -0.0512315 -0.32381 0.802033" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.058972 -0.451953 0.593855 -0.06123 -0.487501 0.827349" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.06123 -0.487501 0.827349 -0.127059 -0.451491 0.948768" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.06123 -0.487501 0.827349 0.000805759 -0.471896 0.980232" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.06123 -0.487501 0.827349 -0.0647125 -0.538471 0.983896" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.307185 -0.0195182 -0.569884 0.455802" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0195182 -0.569884 0.455802 -0.0496691 -0.519637 0.547123" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0496691 -0.519637 0.547123 -0.0987874 -0.488033 0.606749" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0496691 -0.519637 0.547123 -0.101965 -0.476082 0.585912" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0195182 -0.569884 0.455802 -0.0366935 -0.670946 0.495671" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0366935 -0.670946 0.495671 -0.0467585 -0.750795 0.489406" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0366935 -0.670946 0.495671 -0.0853718 -0.73998 0.480551" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.307185 0.073142 -0.626608 0.493817" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.073142 -0.626608 0.493817 0.193877 -0.630818 0.579866" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.193877 -0.630818 0.579866 0.278536 -0.686508 0.632183" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.193877 -0.630818 0.579866 0.266424 -0.679488 0.621527" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.193877 -0.630818 0.579866 0.285555 -0.634977 0.598747" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.073142 -0.626608 0.493817 0.161394 -0.598062 0.631581" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.161394 -0.598062 0.631581 0.218419 -0.6271 0.73687" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.161394 -0.598062 0.631581 0.254545 -0.606433 0.691096" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.161394 -0.598062 0.631581 0.176652 -0.556549 0.73253" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.104411 -0.370581 0.683594 0.0653338 -0.345846 0.655757" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0688939 0.0216514 0.001" pos="0.151596 -0.350299 0.61032" quat="0.856661 -0.169365 0.10694 0.475406" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0629909 0.0195952 0.001" pos="0.123193 -0.348584 0.663784" quat="0.21787 -0.578069 -0.245237 -0.747146" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0772175 0.0322737 0.001" pos="0.227553 -0.741709 0.663952" quat="0.506004 -0.355508 0.017572 -0.785662" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0870355 0.028414 0.001" pos="0.152834 -0.333956 0.852047" quat="0.835779 0.489132 0.24046 0.0663472" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.052624 0.0193589 0.001" pos="-0.0300633 -0.458433 0.899327" quat="0.88224 0.244335 -0.305818 0.261589" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.094011 0.0342619 0.001" pos="-0.0498903 -0.815589 0.410497" quat="0.735448 0.349083 0.173902 -0.554089" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0584391 0.0210562 0.001" pos="-0.0829287 -0.785066 0.53097" quat="0.308565 -0.382921 0.167311 -0.854498" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0755772 0.0282445 0.001" pos="0.0958289 -0.432378 0.737061" quat="0.612423 -0.255697 -0.554183 -0.502433" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0743046 0.0330053 0.001" pos="0.153176 -0.656405 0.784777" quat="0.292136 -0.28347 -0.266054 -0.873794" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121296 0.0450206 0.001" pos="0.341266 -0.572353 0.722609" quat="0.95246 -0.224985 -0.00740263 0.205298" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0851255 0.0312502 0.001" pos="0.0604196 -0.515744 0.88923" quat="0.938493 0.292133 -0.0151347 -0.183467" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101716 0.0390506 0.001" pos="0.12635 -0.336422 0.716276" quat="0.0440362 -0.615952 -0.0226013 -0.786227" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0966851 0.0330163 0.001" pos="0.133538 -0.561046 0.728289" quat="0.693513 0.0427052 -0.128097 -0.707678" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114643 0.0499931 0.001" pos="-0.0742922 -0.340585 0.990275" quat="0.838746 -0.00358364 -0.193032 0.509147" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0479707 0.02 0.001" pos="-0.0793614 -0.707615 0.450796" quat="0.309638 0.28573 0.343426 -0.83937" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0553175 0.0247977 0.001" pos="0.0644443 -0.467404 0.918052" quat="0.935425 0.087343 -0.0802976 -0.333021" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0751553 0.0333917 0.001" pos="0.0952815 -0.527751 0.750115" quat="0.156883 0.176324 0.160884 0.958339" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0420156 0.0182098 0.001" pos="0.115404 -0.579859 0.692156" quat="-0.0146007 0.219987 0.194436 0.955818" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106781 0.0358439 0.001" pos="0.266204 -0.643408 0.569935" quat="0.881566 0.284163 0.248113 -0.283784" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122967 0.0470434 0.001" pos="0.352019 -0.519465 0.624036" quat="0.862923 -0.113761 -0.171063 0.461693" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0402083 0.0169212 0.001" pos="0.168881 -0.49813 0.720344" quat="0.860416 -0.157478 0.110452 -0.471895" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0750255 0.0309421 0.001" pos="-0.0802826 -0.449038 0.982889" quat="0.577011 0.272453 -0.126581 0.759477" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0486922 0.019495 0.001" pos="0.278588 -0.62843 0.641816" quat="0.842104 -0.337482 -0.398416 0.135022" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0534988 0.0208932 0.001" pos="0.17763 -0.263768 0.555037" quat="0.929004 -0.115853 0.199412 0.289422" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0432422 0.015 0.001" pos="-0.120356 -0.395625 0.94434" quat="0.704675 -0.160961 -0.189629 0.664503" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0627964 0.0245107 0.001" pos="0.00857533 -0.782042 0.50758" quat="0.797851 0.446807 -0.289577 -0.282741" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.046387 0.0177276 0.001" pos="0.025671 -0.369196 0.89775" quat="0.914562 0.26691 -0.204873 0.224414" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0510845 0.0155898 0.001" pos="0.274234 -0.673016 0.634719" quat="0.837403 -0.126174 -0.337568 -0.410955" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0585504 0.0262764 0.001" pos="0.126803 -0.328622 0.630653" quat="0.589665 -0.542987 -0.154298 0.577627" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0802293 0.0276058 0.001" pos="0.154623 -0.660466 0.799203" quat="0.154225 -0.375844 0.0931243 -0.909002" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0924404 0.0298494 0.001" pos="-0.0539057 -0.756402 0.391406" quat="0.501488 0.443958 0.354146 -0.652681" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113458 0.0479213 0.001" pos="-0.218346 -0.539689 0.968495" quat="0.380192 -0.0116301 -0.174174 -0.908285" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0731221 0.0305937 0.001" pos="0.102021 -0.515612 0.733347" quat="0.299698 -0.0248159 -0.394048 0.8685" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0833813 0.0298586 0.001" pos="-0.0850868 -0.525097 0.986354" quat="0.700953 -0.35987 -0.220727 -0.574838" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0634956 0.0258993 0.001" pos="-0.121631 -0.417243 0.581679" quat="0.532067 -0.267199 -0.100189 0.797165" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.114161 0.0399982 0.001" pos="-0.0304679 -0.658822 0.96383" quat="0.780497 -0.149418 0.15078 -0.588017" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12475 0.0496162 0.001" pos="0.0859367 -0.452669 0.906113" quat="0.782795 -0.481432 -0.16532 -0.357946" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0989201 0.0323171 0.001" pos="0.178132 -0.274749 0.669308" quat="0.906769 -0.0767458 0.106405 0.400698" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0562358 0.0224745 0.001" pos="-0.00345404 -0.748049 0.442867" quat="0.854002 0.205876 0.320599 -0.354276" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0717009 0.0266198 0.001" pos="-0.0379233 -0.492132 0.917024" quat="0.472923 0.00427738 -0.18319 -0.861839" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0574806 0.0238716 0.001" pos="0.294928 -0.654389 0.681057" quat="0.845431 0.0308198 -0.491134 0.207567" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0695246 0.0259838 0.001" pos="0.201857 -0.508173 0.716015" quat="0.929976 -0.0580666 0.0643956 -0.357248" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0963529 0.0393866 0.001" pos="0.310069 -0.678089 0.633306" quat="0.810167 0.385763 0.0686236 -0.436013" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104512 0.0450107 0.001" pos="-0.0278717 -0.439542 1.02997" quat="0.797708 -0.125951 -0.416304 0.417719" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0987352 0.0345931 0.001" pos="0.250261 -0.687696 0.764022" quat="0.469133 -0.547913 0.0682985 -0.689232" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117665 0.0399724 0.001" pos="0.26346 -0.482157 0.698" quat="0.951363 -0.278463 0.0738444 -0.109153" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0966959 0.0297525 0.001" pos="0.205374 -0.316496 0.711654" quat="0.974266 0.0791262 -0.061606 0.201867" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.122661 0.0467044 0.001" pos="-0.138386 -0.61106 0.851165" quat="0.386513 -0.269545 0.532563 -0.703086" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0820482 0.0286393 0.001" pos="0.338975 -0.720274 0.564435" quat="0.886264 -0.167759 0.414893 -0.119401" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118421 0.0471093 0.001" pos="0.325716 -0.693358 0.699139" quat="0.835074 0.149573 -0.499182 -0.176341" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109718 0.0356684 0.001" pos="0.246324 -0.262899 0.665189" quat="0.94295 0.153426 -0.260215 0.139979" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0906238 0.0355333 0.001" pos="0.0969702 -0.486225 0.936764" quat="0.944572 -0.107053 -0.0164223 -0.309926" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0549887 0.0192516 0.001" pos="0.0743907 -0.438894 0.86517" quat="0.769788 -0.416329 0.0512496 -0.481114" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109148 0.0399894 0.001" pos="0.0208725 -0.458573 1.00671" quat="0.857138 0.326545 -0.142334 0.372054" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.064863 0.0288459 0.001" pos="0.013104 -0.797857 0.465327" quat="0.524902 0.77412 -0.170279 -0.310197" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0557939 0.0201987 0.001" pos="0.247327 -0.566786 0.752582" quat="0.719477 0.463371 0.1003 0.507524" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0789996 0.033399 0.001" pos="0.237966 -0.362995 0.591398" quat="0.806626 -0.577035 0.0876421 -0.0932919" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.056406 0.0244047 0.001" pos="0.252628 -0.632927 0.617327" quat="0.915889 0.0926441 0.285259 -0.266816" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0826007 0.02658 0.001" pos="-0.0619755 -0.76477 0.400487" quat="0.425299 0.478796 0.286095 -0.712758" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0835857 0.0306639 0.001" pos="0.187962 -0.25871 0.525217" quat="0.893789 0.139551 0.354232 0.237037" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0549762 0.0228981 0.001" pos="-0.12832 -0.529859 0.604123" quat="0.24016 -0.297138 0.0849153 -0.920229" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0714725 0.0250608 0.001" pos="0.0457508 -0.527429 0.914594" quat="0.90931 -0.292427 0.0943734 -0.280599" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0635401 0.0278081 0.001" pos="0.181076 -0.230057 0.555511" quat="0.596088 -0.255626 -0.223829 0.727485" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120565 0.0405993 0.001" pos="0.291708 -0.312893 0.569394" quat="0.982619 -0.0626666 0.170558 0.0379763" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.116541 0.05 0.001" pos="-0.0786513 -0.334868 0.953315" quat="0.748799 0.274912 0.0788767 0.597914" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0626058 0.0199093 0.001" pos="0.301224 -0.664803 0.701735" quat="0.798589 0.143261 -0.524 0.259145" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0776758 0.025302 0.001" pos="-0.113546 -0.771793 0.435477" quat="0.0151784 0.364156 -0.425364 -0.828387" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0641307 0.0205715 0.001" pos="0.0643203 -0.462643 0.731764" quat="0.110192 -0.268324 -0.00940497 -0.95696" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.080532 0.0264313 0.001" pos="0.292638 -0.71045 0.544087" quat="0.871407 -0.0603954 0.412835 -0.258009" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.081599 0.0346393 0.001" pos="0.203799 -0.721576 0.75072" quat="0.636672 -0.137756 0.0511906 -0.757001" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.096058 0.0401287 0.001" pos="-0.0108791 -0.47732 0.942149" quat="0.761181 -0.0692665 -0.289637 -0.576121" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0845252 0.0366365 0.001" pos="0.251556 -0.594131 0.789414" quat="0.361284 0.598154 -0.291677 0.653154" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0602374 0.0261596 0.001" pos="-0.0197465 -0.474488 0.60818" quat="0.858206 0.128213 -0.342466 0.360224" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.104806 0.0428682 0.001" pos="0.311837 -0.693526 0.702274" quat="0.906048 0.263644 0.0637038 -0.324823" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0816917 0.0339491 0.001" pos="-0.103187 -0.747278 0.536723" quat="0.335395 -0.23517 -0.0149683 -0.91213" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0586478 0.0197414 0.001" pos="-0.0234402 -0.444052 0.935787" quat="0.453423 -0.603822 0.244178 -0.608427" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0659258 0.0287276 0.001" pos="0.031606 -0.417494 0.919303" quat="0.922933 -0.00425812 -0.325705 -0.205165" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0745044 0.0326628 0.001" pos="-0.137346 -0.506158 0.662428" quat="0.346352 -0.427077 -0.252326 -0.796227" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.110726 0.0401656 0.001" pos="0.219948 -0.271427 0.454293" quat="0.815841 -0.198589 0.39896 0.368507" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0640956 0.0230575 0.001" pos="0.234423 -0.612916 0.703013" quat="0.920565 0.269085 -0.235848 -0.156619" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112956 0.0379679 0.001" pos="0.0488614 -0.391902 0.784184" quat="0.358169 0.178673 -0.397968 0.825477" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0992215 0.0306688 0.001" pos="-0.179828 -0.356923 0.917825" quat="0.482927 -0.146423 -0.0358533 0.862587" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0506042 0.0158961 0.001" pos="-0.11925 -0.520025 0.934646" quat="0.607359 -0.0461869 -0.340765 -0.716143" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0649061 0.0255615 0.001" pos="0.138931 -0.324476 0.687868" quat="0.00585668 -0.603207 -0.00539372 -0.797545" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.07263 0.0227623 0.001" pos="0.301384 -0.731013 0.565501" quat="0.819854 0.208188 0.285497 -0.450544" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113425 0.0352454 0.001" pos="-0.0429252 -0.394068 1.02698" quat="0.909701 0.00232809 -0.334095 0.246615" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117465 0.05 0.001" pos="0.114401 -0.477948 0.940035" quat="0.827512 -0.116711 -0.184074 -0.517416" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0680081 0.0238428 0.001" pos="0.175615 -0.594031 0.7982" quat="0.300699 0.402948 -0.153856 0.850613" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0638194 0.0258011 0.001" pos="0.135593 -0.246757 0.614755" quat="0.552282 -0.110056 -0.153495 0.81198" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0477187 0.01657 0.001" pos="-0.00801827 -0.400679 0.875817" quat="0.0718307 -0.47223 0.0417695 -0.87755" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0496468 0.018372 0.001" pos="0.247733 -0.593891 0.66767" quat="0.967965 0.201814 0.0977731 0.112938" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.051766 0.0214361 0.001" pos="0.138518 -0.261305 0.651165" quat="0.765636 -0.0107305 -0.608487 0.2084" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101886 0.041606 0.001" pos="0.0503656 -0.262068 0.855784" quat="0.68545 -0.21682 -0.196752 0.666661" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118912 0.0454216 0.001" pos="0.181435 -0.416656 0.732397" quat="0.761547 0.13325 -0.533067 -0.343701" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110875 0.0433718 0.001" pos="-0.0176711 -0.418848 0.983688" quat="0.882291 0.237725 -0.288197 0.286343" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.116544 0.0419894 0.001" pos="0.249881 -0.398011 0.660349" quat="0.794923 -0.490615 -0.0709882 -0.349793" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0756332 0.0232404 0.001" pos="0.270585 -0.527107 0.666668" quat="0.862562 0.155757 0.107782 0.469159" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100717 0.0361379 0.001" pos="0.30585 -0.781291 0.571681" quat="0.743377 -0.255753 0.483933 -0.384434" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.099064 0.0404667 0.001" pos="-0.192144 -0.506739 0.533802" quat="0.0758182 0.188374 -0.0389936 -0.97839" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0541904 0.0210813 0.001" pos="0.292273 -0.739111 0.59211" quat="0.761268 0.222661 0.186623 -0.579712" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0430727 0.0161625 0.001" pos="0.169787 -0.287085 0.599981" quat="0.595096 0.361652 -0.227003 0.680837" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0815372 0.0269436 0.001" pos="0.0734393 -0.512855 0.749702" quat="0.407455 -0.0782055 -0.301134 -0.858594" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.107993 0.0427127 0.001" pos="0.289804 -0.50202 0.743401" quat="0.674581 0.443302 0.0626887 0.586936" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0854759 0.0312622 0.001" pos="0.157219 -0.684774 0.791858" quat="0.377782 -0.229638 -0.191701 -0.876241" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.102492 0.0354635 0.001" pos="-0.0969555 -0.651143 0.97553" quat="0.601469 0.0319771 0.0167638 -0.79808" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0426601 0.0172124 0.001" pos="0.203211 -0.666128 0.672697" quat="0.727511 -0.332817 0.309844 -0.513768" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0682638 0.0245977 0.001" pos="0.0171629 -0.549708 0.998825" quat="0.750711 0.223665 -0.351862 -0.512444" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0716474 0.0303475 0.001" pos="-0.049217 -0.7871 0.426282" quat="0.710469 0.393335 0.150069 -0.563915" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.102964 0.032897 0.001" pos="0.304654 -0.591474 0.664718" quat="0.985939 -0.108738 0.077397 0.100549" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0835344 0.0307194 0.001" pos="0.176715 -0.710016 0.703469" quat="0.62483 0.173296 -0.311634 -0.694579" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0569517 0.0205892 0.001" pos="0.0135163 -0.333448 0.919706" quat="0.903597 0.0648043 -0.167921 0.388736" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.114141 0.04424 0.001" pos="0.301657 -0.554851 0.725214" quat="0.975273 -0.211541 -0.0577868 0.0274618" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.075787 0.0306213 0.001" pos="0.262489 -0.641525 0.692928" quat="0.790304 0.0895169 -0.574065 0.194563" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0639803 0.020356 0.001" pos="0.126313 -0.524159 0.696545" quat="0.658186 -0.222621 0.148919 -0.7036" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0465976 0.0160627 0.001" pos="-0.123473 -0.544602 0.973951" quat="0.101295 -0.0948773 0.0501901 -0.989049" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.111055 0.0435326 0.001" pos="-0.139077 -0.45116 1.02475" quat="0.449771 0.0299516 -0.494584 0.743099" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0600207 0.0220349 0.001" pos="0.043938 -0.312722 0.682458" quat="0.30998 -0.0882338 0.0718904 0.943906" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.115607 0.0387997 0.001" pos="0.315163 -0.35808 0.568934" quat="0.976981 -0.052737 -0.00596981 -0.20662" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.115026 0.0424553 0.001" pos="0.0566815 -0.515627 1.00941" quat="0.967202 0.172294 -0.160868 0.0946424" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.113575 0.0378546 0.001" pos="0.204841 -0.754132 0.751357" quat="0.664146 0.0781696 -0.170015 -0.723805" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.121019 0.05 0.001" pos="-0.137089 -0.339772 0.817312" quat="0.146097 -0.155764 -0.516695 0.829108" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0678486 0.0295368 0.001" pos="0.289483 -0.656089 0.524158" quat="0.814142 0.320754 0.367656 -0.314832" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0407263 0.0175388 0.001" pos="0.130042 -0.278037 0.64036" quat="0.519963 0.0576199 0.018125 0.852051" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0413534 0.015 0.001" pos="0.0889716 -0.281075 0.613017" quat="0.081825 0.104693 -0.343516 0.929699" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0927126 0.0329542 0.001" pos="-0.00694717 -0.810962 0.55011" quat="0.658247 -0.488509 0.00910704 -0.572702" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0550646 0.0195086 0.001" pos="0.069192 -0.320478 0.831907" quat="0.672265 -0.503927 -0.205983 0.501686" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0888941 0.0336155 0.001" pos="0.201611 -0.262451 0.647326" quat="0.835799 -0.406204 -0.368768 0.0211542" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.104372 0.0313275 0.001" pos="0.0305091 -0.464229 0.966578" quat="0.722427 0.608563 -0.0350835 0.326374" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0404816 0.0169681 0.001" pos="0.317631 -0.655646 0.656625" quat="0.870946 -0.306226 -0.325004 0.205064" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.122168 0.05 0.001" pos="0.26188 -0.733311 0.7577" quat="0.456265 -0.492472 -0.275695 -0.687958" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.117879 0.0418335 0.001" pos="-0.231705 -0.521443 0.92398" quat="0.239449 -0.0559173 0.255293 -0.935074" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.071771 0.0222668 0.001" pos="0.204288 -0.225228 0.585852" quat="0.919481 0.0760585 0.112161 0.369038" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.121714 0.0450406 0.001" pos="0.0701867 -0.214726 0.492187" quat="0.451196 -0.303915 0.200982 0.814656" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0709714 0.0312611 0.001" pos="0.319796 -0.73465 0.574123" quat="0.844224 -0.165072 0.447713 -0.24411" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0756305 0.0277975 0.001" pos="-0.108764 -0.754437 0.394193" quat="0.071038 0.604899 -0.0388272 -0.792176" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0694165 0.0283092 0.001" pos="0.126773 -0.488509 0.735496" quat="0.447163 0.0678923 0.0953518 0.88676" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0519171 0.0229622 0.001" pos="0.187621 -0.26481 0.594705" quat="0.977627 -0.0315225 -0.0653177 0.197447" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0517304 0.0229135 0.001" pos="0.0812297 -0.423072 0.922799" quat="0.681629 -0.402416 -0.0238005 -0.610636" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.104088 0.0393193 0.001" pos="0.0416014 -0.813545 0.502094" quat="0.917368 -0.139393 0.00535666 -0.372797" material="leaf"/>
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
    <body name="avocado" pos="0.0477056 -0.331676 0.537172" quat="0.999662 0.0214254 0.0147508 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180137 0.0180137 0.0291906" pos="0 0 -0.000367" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0177265 0.0177265 0.029075" pos="0 0 0.000482631" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0275576 0.00156826 -0.00100736 0.058222" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00156826 -0.00100736 0.058222 0.00627302 -0.00402942 0.0888864" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00627302 -0.00402942 0.0888864 0.0141143 -0.0090662 0.119551" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0301498 -0.0299066 0.495315" xyaxes="-0.999067 -0.0431774 0 -0.00400253 0.0926133 0.995694" fovy="69.4"/>
  </worldbody>
</mujoco>
