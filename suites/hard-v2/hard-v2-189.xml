<mujoco model="hard-v2-189">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307311" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307311 -0.0531592 -0.649161 0.535162" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0531592 -0.649161 0.535162 -0.193471 -0.695994 0.628959" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.193471 -0.695994 0.628959 -0.298297 -0.682562 0.683582" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.193471 -0.695994 0.628959 -0.297779 -0.747271 0.650565" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0531592 -0.649161 0.535162 -0.180682 -0.661308 0.67498" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.180682 -0.661308 0.67498 -0.21801 -0.704283 0.794947" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.180682 -0.661308 0.67498 -0.315612 -0.64318 0.739957" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.307311 0.0817677 -0.630897 0.485835" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0817677 -0.630897 0.485835 0.0934954 -0.721736 0.623692" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0934954 -0.721736 0.623692 0.0881171 -0.740572 0.743175" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0934954 -0.721736 0.623692 0.104953 -0.747782 0.748315" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0934954 -0.721736 0.623692 0.156169 -0.787768 0.704119" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0817677 -0.630897 0.485835 0.210808 -0.688234 0.525275" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.210808 -0.688234 0.525275 0.302263 -0.690443 0.54508" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.210808 -0.688234 0.525275 0.310159 -0.675799 0.552619" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.210808 -0.688234 0.525275 0.311315 -0.67919 0.567393" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.307311 0.121203 -0.49223 0.511921" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.121203 -0.49223 0.511921 0.252688 -0.502878 0.587858" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.252688 -0.502878 0.587858 0.322872 -0.467337 0.649315" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.252688 -0.502878 0.587858 0.305241 -0.465367 0.669542" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.252688 -0.502878 0.587858 0.362249 -0.526377 0.613114" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.121203 -0.49223 0.511921 0.157373 -0.418581 0.677084" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.157373 -0.418581 0.677084 0.128318 -0.369342 0.80061" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.157373 -0.418581 0.677084 0.229818 -0.361456 0.761046" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.157373 -0.418581 0.677084 0.227513 -0.375665 0.768805" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.307311 0.0165813 -0.434295 0.482257" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0165813 -0.434295 0.482257 -0.0130719 -0.394053 0.622654" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0130719 -0.394053 0.622654 -0.0741434 -0.378896 0.71787" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0130719 -0.394053 0.622654 -0.0293173 -0.404509 0.714142" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0130719 -0.394053 0.622654 -0.0862956 -0.344681 0.698627" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0165813 -0.434295 0.482257 0.0266999 -0.342784 0.546809" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0266999 -0.342784 0.546809 0.0230406 -0.302868 0.54897" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.0266999 -0.342784 0.546809 0.00166288 -0.30294 0.580643" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.307311 -0.0738209 -0.503666 0.476001" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0738209 -0.503666 0.476001 -0.192617 -0.485255 0.537677" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.192617 -0.485255 0.537677 -0.257342 -0.505847 0.591466" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.192617 -0.485255 0.537677 -0.256776 -0.439137 0.606549" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0738209 -0.503666 0.476001 -0.147385 -0.434549 0.558971" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.147385 -0.434549 0.558971 -0.206841 -0.413582 0.61293" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.147385 -0.434549 0.558971 -0.216292 -0.368522 0.582086" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.0738209 -0.503666 0.476001 -0.0852195 -0.448999 0.578937" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0852195 -0.448999 0.578937 -0.0821814 -0.419427 0.662518" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0852195 -0.448999 0.578937 -0.123701 -0.429386 0.657203" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0100196 -0.398195 0.608202 -0.00512849 -0.339951 0.592541" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.072976 0.0253291 0.001" pos="0.174125 -0.742064 0.723262" quat="0.97237 0.178575 -0.148655 -0.0225522" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0859448 0.0340596 0.001" pos="-0.099286 -0.509299 0.705791" quat="0.749982 -0.141585 -0.318999 -0.56189" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0497088 0.0154066 0.001" pos="-0.190285 -0.471879 0.625374" quat="0.539202 -0.296783 -0.174569 -0.768575" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0618219 0.0229726 0.001" pos="-0.168726 -0.41469 0.67079" quat="0.735236 -0.304494 -0.574148 -0.192527" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.119699 0.0415501 0.001" pos="0.208249 -0.384696 0.685564" quat="0.487377 0.0217172 -0.400118 0.775821" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0481018 0.0200855 0.001" pos="0.271605 -0.467743 0.722878" quat="-0.0713801 -0.477894 0.167738 -0.859294" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108726 0.0471033 0.001" pos="-0.13301 -0.451557 0.692786" quat="0.380263 -0.0348445 -0.309434 -0.870882" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.119857 0.043194 0.001" pos="-0.307401 -0.640725 0.811461" quat="0.300202 0.613289 -0.10124 0.723537" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0806842 0.0351631 0.001" pos="0.420752 -0.461565 0.652259" quat="0.897533 0.0119825 -0.222829 0.380313" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0782138 0.0318848 0.001" pos="-0.00274566 -0.400201 0.763079" quat="0.87581 0.105006 -0.468986 -0.0445304" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0596248 0.0222193 0.001" pos="-0.305875 -0.598631 0.67916" quat="0.392413 -0.282059 0.00175542 0.875472" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.11259 0.0341334 0.001" pos="0.397635 -0.690544 0.474125" quat="0.811109 0.424706 0.331114 -0.228233" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.063568 0.0210685 0.001" pos="0.0116415 -0.751829 0.757236" quat="0.0664873 -0.0943144 0.0606128 -0.991469" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0975832 0.0313881 0.001" pos="-0.153169 -0.442331 0.678945" quat="0.285076 -0.00778583 0.261294 -0.92217" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0505494 0.0173492 0.001" pos="0.317287 -0.628196 0.516309" quat="0.772116 -0.354421 0.0584066 0.524224" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0449112 0.015 0.001" pos="0.335329 -0.664048 0.502662" quat="0.880098 0.0372194 0.412083 0.232871" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0967624 0.034927 0.001" pos="0.187135 -0.352135 0.863916" quat="0.118245 0.543198 -0.102784 0.824857" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.123007 0.0387449 0.001" pos="0.367854 -0.590347 0.613814" quat="0.849175 0.128608 -0.22345 0.460904" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110871 0.0346335 0.001" pos="-0.319497 -0.603109 0.619962" quat="0.335451 -0.266562 0.316287 0.846392" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114977 0.05 0.001" pos="-0.0482493 -0.474874 0.800868" quat="0.770744 -0.0514306 -0.386532 -0.503887" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.123105 0.0376656 0.001" pos="-0.00526896 -0.365593 0.785413" quat="0.0345537 -0.019106 -0.648779 0.759952" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.102806 0.033816 0.001" pos="-0.0801914 -0.526416 0.692006" quat="0.752094 0.178879 -0.518608 -0.365243" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104035 0.0329312 0.001" pos="-0.0122688 -0.324399 0.653265" quat="0.87566 -0.165304 -0.0545738 0.450461" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0673384 0.025913 0.001" pos="-0.00621132 -0.398661 0.650178" quat="0.964371 -0.189901 -0.0893761 0.161054" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0744591 0.0305879 0.001" pos="-0.33337 -0.422936 0.563262" quat="0.128112 -0.235563 0.134416 0.953955" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0958517 0.0385853 0.001" pos="0.364519 -0.663301 0.477443" quat="0.909167 -0.0391486 0.401116 0.104825" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10888 0.0334869 0.001" pos="-0.275753 -0.339482 0.543874" quat="0.597353 0.108316 0.444374 0.658763" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0461731 0.0205153 0.001" pos="-0.263913 -0.564039 0.583067" quat="0.596806 0.216352 -0.214381 -0.742331" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0885181 0.0357841 0.001" pos="0.0974154 -0.835547 0.701609" quat="0.728542 0.0565466 -0.1103 -0.673693" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.071037 0.0293221 0.001" pos="0.169454 -0.732693 0.770094" quat="0.941714 0.293018 -0.137664 0.0914536" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105183 0.0431487 0.001" pos="0.0714745 -0.631662 0.791193" quat="0.650201 0.0894404 -0.207458 0.725396" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0477953 0.0178596 0.001" pos="0.343853 -0.724767 0.57287" quat="0.662161 -0.574302 0.152482 -0.456585" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.109459 0.0362316 0.001" pos="-0.0499595 -0.392116 0.794341" quat="0.73881 -0.0887135 -0.620229 -0.248203" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.110992 0.049854 0.001" pos="0.303396 -0.290071 0.715991" quat="0.781599 0.436169 0.389416 0.217289" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0737422 0.0315255 0.001" pos="-0.294378 -0.382748 0.542395" quat="0.102196 0.222699 0.0833522 -0.965926" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0984867 0.0391584 0.001" pos="-0.220792 -0.304475 0.675664" quat="0.524374 0.452996 -0.184035 0.697107" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108254 0.0422622 0.001" pos="0.323076 -0.383675 0.699033" quat="0.970635 -0.154404 0.179051 0.0443689" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0549188 0.0246928 0.001" pos="0.284214 -0.416277 0.773739" quat="0.893754 0.326624 -0.139583 -0.273931" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0936964 0.0311522 0.001" pos="0.313779 -0.72664 0.451289" quat="0.798137 0.363982 0.317621 -0.360016" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117713 0.0415798 0.001" pos="-0.0303562 -0.350925 0.808301" quat="0.801829 0.0806896 -0.586481 0.0812388" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122047 0.0467434 0.001" pos="0.406444 -0.390604 0.615224" quat="0.932259 0.0109307 0.215973 0.29005" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0582767 0.0214079 0.001" pos="0.0125712 -0.244134 0.542443" quat="0.650555 -0.352121 -0.0199285 0.6726" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.122222 0.0383331 0.001" pos="0.345697 -0.335106 0.694707" quat="0.940494 -0.215688 0.209998 0.157643" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0890395 0.0390101 0.001" pos="0.0303566 -0.825726 0.746728" quat="0.428795 0.193524 -0.441333 -0.764139" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0607511 0.0245315 0.001" pos="-0.187747 -0.438005 0.622096" quat="0.0378294 0.0889289 0.166951 -0.981218" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.102761 0.0358892 0.001" pos="0.285138 -0.436162 0.83315" quat="0.749012 -0.417839 -0.132736 -0.496762" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0579848 0.0237854 0.001" pos="-0.295305 -0.389775 0.569057" quat="0.459109 -0.158944 0.271854 0.830693" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101693 0.0455711 0.001" pos="0.226722 -0.713009 0.743069" quat="0.746419 0.544359 -0.033457 0.381328" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0425142 0.0181212 0.001" pos="-0.0961255 -0.391621 0.72004" quat="0.48525 -0.2288 -0.279054 -0.796437" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0917506 0.0295017 0.001" pos="-0.340031 -0.724119 0.731136" quat="-0.0612335 0.446548 0.251375 0.856537" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.044852 0.0193517 0.001" pos="-0.229117 -0.502779 0.6366" quat="0.771092 0.0767763 -0.630797 0.0402193" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0707549 0.0289922 0.001" pos="0.238052 -0.291712 0.754851" quat="0.643725 -0.383487 -0.241054 0.616805" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0538766 0.0239727 0.001" pos="0.28105 -0.412065 0.755181" quat="0.967354 -0.0807323 0.0493403 -0.235106" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0467889 0.0207311 0.001" pos="0.344764 -0.726428 0.557248" quat="0.885917 0.00278493 -0.0452359 -0.461624" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0645684 0.0208662 0.001" pos="-0.251683 -0.339951 0.5168" quat="0.197393 -0.488509 -0.02423 0.849593" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.120655 0.05 0.001" pos="0.352777 -0.754944 0.672009" quat="0.807777 0.0177842 -0.484729 -0.334989" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124374 0.0445667 0.001" pos="-0.0317504 -0.230397 0.754813" quat="0.825568 -0.0952565 -0.304218 0.465634" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0461428 0.015 0.001" pos="0.162886 -0.733923 0.756712" quat="0.941302 0.301838 -0.0692114 0.134364" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0974745 0.0401071 0.001" pos="-0.243139 -0.341746 0.682318" quat="0.45688 0.37934 -0.432548 0.678428" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0745962 0.0317558 0.001" pos="0.0388287 -0.369274 0.804981" quat="0.00166037 0.0243468 -0.0523396 0.998331" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0920156 0.0362764 0.001" pos="-0.146841 -0.421085 0.730716" quat="0.414815 -0.0686528 -0.321918 -0.848283" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.114649 0.0452104 0.001" pos="-0.206935 -0.366185 0.656287" quat="0.105028 0.154005 0.125985 -0.974361" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115558 0.0413741 0.001" pos="0.0741754 -0.262552 0.757507" quat="0.490672 -0.188203 -0.128836 0.840965" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0748646 0.0330103 0.001" pos="0.272185 -0.497871 0.744936" quat="0.359313 -0.444298 -0.243502 -0.783709" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.123712 0.05 0.001" pos="0.446066 -0.501647 0.505392" quat="0.894304 -0.0484499 0.427533 0.122839" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0661373 0.0227555 0.001" pos="-0.160207 -0.359187 0.642099" quat="0.497382 -0.145227 -0.0880755 0.850743" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0456679 0.0192345 0.001" pos="-0.127726 -0.405046 0.706662" quat="0.24107 0.0166089 0.320056 -0.916064" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0523498 0.0209864 0.001" pos="0.342282 -0.622548 0.548189" quat="0.83172 0.195285 0.274964 0.441023" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101249 0.032889 0.001" pos="-0.361788 -0.738884 0.74567" quat="0.136792 0.444923 -0.193328 0.863688" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0797543 0.0246225 0.001" pos="0.218627 -0.354928 0.803253" quat="0.961495 -0.0905978 -0.221224 0.135568" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0646919 0.0237112 0.001" pos="-0.34282 -0.751812 0.584979" quat="-0.107087 0.453803 -0.262162 -0.844906" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.107286 0.0340963 0.001" pos="-0.0515895 -0.52402 0.725619" quat="0.627831 0.11928 -0.219587 -0.737144" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0957145 0.0420908 0.001" pos="0.138459 -0.834898 0.731598" quat="0.822943 0.212222 -0.199339 -0.487843" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0499818 0.0158214 0.001" pos="0.248328 -0.305083 0.73455" quat="0.780133 0.183884 0.371732 0.468395" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0554914 0.0197839 0.001" pos="0.385757 -0.483408 0.621813" quat="0.963456 0.133403 0.182588 -0.143593" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0530468 0.0210014 0.001" pos="0.213589 -0.756137 0.722359" quat="0.921404 -0.270059 -0.202039 0.193034" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0535982 0.022637 0.001" pos="0.332227 -0.727703 0.594269" quat="0.796041 -0.291074 -0.287242 -0.446192" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0484277 0.0210362 0.001" pos="-0.182061 -0.410228 0.641384" quat="0.192931 -0.0522581 0.404621 0.892372" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.101783 0.0424622 0.001" pos="-0.363889 -0.440791 0.560048" quat="0.0950287 0.179918 0.426205 -0.881447" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0816732 0.0247971 0.001" pos="0.367035 -0.676757 0.491863" quat="0.913184 -0.024931 0.405719 0.0294197" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0861752 0.0317639 0.001" pos="0.204381 -0.741572 0.765976" quat="0.994108 0.0558226 -0.0857906 0.0356846" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0568207 0.0181627 0.001" pos="0.296244 -0.407935 0.629569" quat="0.692161 0.0743807 0.06041 0.715354" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0920492 0.0316752 0.001" pos="0.430174 -0.447544 0.638237" quat="0.869136 -0.248722 -0.23685 0.355868" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.077783 0.0293662 0.001" pos="0.0458005 -0.817356 0.758071" quat="0.397352 -0.159345 0.167755 -0.888019" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0479343 0.0178495 0.001" pos="0.307602 -0.402937 0.661946" quat="0.689117 0.20947 0.280435 0.634505" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0639866 0.0234647 0.001" pos="-0.371068 -0.680518 0.697894" quat="0.182839 0.33988 -0.212481 -0.897721" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0852841 0.0362306 0.001" pos="-0.134266 -0.27831 0.643546" quat="0.43482 -0.228648 0.132423 0.860881" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0894134 0.0275917 0.001" pos="-0.342235 -0.520021 0.532353" quat="0.126298 0.278431 0.1803 -0.934889" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.120749 0.042425 0.001" pos="-0.027224 -0.677379 0.743318" quat="0.255356 0.0605188 -0.335724 0.904666" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11879 0.0481613 0.001" pos="0.215676 -0.242411 0.770555" quat="0.596481 0.316185 0.336927 0.656291" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0501075 0.0225016 0.001" pos="-0.0868361 -0.280439 0.688061" quat="0.703982 -0.01609 0.099203 0.703072" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0579287 0.0209333 0.001" pos="-0.243864 -0.357996 0.583638" quat="0.412518 -0.275682 -0.0902563 0.863529" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0684727 0.030711 0.001" pos="0.00102746 -0.405297 0.738654" quat="0.851752 0.211843 -0.479001 -0.0141123" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0743709 0.0238655 0.001" pos="0.0461903 -0.362053 0.720696" quat="0.941589 -0.0384869 -0.253426 0.218412" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112094 0.0425563 0.001" pos="-0.356239 -0.437973 0.535023" quat="-0.0147986 -0.233822 -0.244561 0.940903" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0919773 0.0388802 0.001" pos="-0.192043 -0.31294 0.622588" quat="0.71421 -0.0479552 -0.180629 0.67452" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115669 0.0356771 0.001" pos="0.0354768 -0.513136 0.706271" quat="0.820042 0.222001 -0.266323 -0.455322" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0536693 0.0163026 0.001" pos="-0.0375687 -0.396112 0.77338" quat="0.863832 0.141788 -0.478816 -0.0665186" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0931815 0.0330226 0.001" pos="0.0242689 -0.391199 0.809503" quat="0.112117 -0.018378 -0.456739 -0.882316" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0842808 0.0291651 0.001" pos="-0.175534 -0.382493 0.681404" quat="0.196329 0.0573688 0.11144 -0.972494" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0632332 0.0232486 0.001" pos="0.31904 -0.676348 0.475671" quat="0.835093 -0.283872 0.405124 0.24065" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.10798 0.0444009 0.001" pos="-0.180641 -0.820442 0.795719" quat="0.775098 0.215993 -0.180352 -0.565724" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0753235 0.0236137 0.001" pos="0.313621 -0.382154 0.738307" quat="0.951172 -0.266534 0.138043 -0.0719415" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0729072 0.0246599 0.001" pos="0.105474 -0.852888 0.6984" quat="0.519909 -0.118616 0.0753153 -0.842587" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0774633 0.0252802 0.001" pos="-0.145958 -0.380112 0.659332" quat="0.803551 0.097479 -0.465388 0.358075" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.112616 0.0359405 0.001" pos="-0.165804 -0.315471 0.628628" quat="0.549481 -0.0951096 -0.0289206 0.829571" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0865241 0.0358856 0.001" pos="-0.322589 -0.532713 0.523352" quat="0.231945 0.254207 0.233826 -0.909343" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0750573 0.0237817 0.001" pos="0.234572 -0.525982 0.685682" quat="0.50514 -0.2737 -0.518834 -0.633035" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0997118 0.0424582 0.001" pos="0.301132 -0.35101 0.661513" quat="0.655725 0.228287 0.283636 0.661407" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.113967 0.0370419 0.001" pos="0.248321 -0.250783 0.744233" quat="0.720197 -0.248971 -0.0894369 0.641351" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0744849 0.0319083 0.001" pos="0.191861 -0.397166 0.85714" quat="0.918398 -0.107668 -0.319692 -0.206758" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0650738 0.0225839 0.001" pos="-0.310184 -0.548584 0.549121" quat="0.250816 0.327314 -0.123655 -0.902589" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118262 0.0375431 0.001" pos="-0.105071 -0.694028 0.854766" quat="0.932524 -0.175863 -0.311983 -0.0462426" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0401013 0.0166752 0.001" pos="-0.33989 -0.716482 0.663914" quat="0.307887 0.0563884 -0.238463 0.919327" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0464937 0.0156861 0.001" pos="0.0475607 -0.764806 0.696185" quat="0.285466 0.0362916 -0.503308 -0.814784" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101398 0.0388508 0.001" pos="-0.28819 -0.573865 0.807953" quat="0.52142 0.409406 -0.148718 0.733752" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0667513 0.0210384 0.001" pos="-0.118744 -0.396729 0.752678" quat="0.403902 -0.372032 -0.0500538 -0.834236" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0716237 0.0321209 0.001" pos="-0.302818 -0.825254 0.618059" quat="0.618656 -0.251518 0.513857 -0.538474" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110631 0.04494 0.001" pos="-0.233224 -0.333594 0.691775" quat="0.387516 0.487035 -0.222617 0.750379" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0839323 0.0321936 0.001" pos="-0.09488 -0.288431 0.619723" quat="0.484419 -0.245989 0.0519239 0.837933" material="leaf"/>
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
    <body name="avocado" pos="-0.00576785 -0.360725 0.512014" quat="0.995361 -0.0286646 -0.0918378 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205235 0.0205235 0.0281909" pos="0 0 -0.000429861" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0201276 0.0201276 0.0280555" pos="0 0 0.000565296" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266208 0.0017178 0.00179422 0.0444489" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0017178 0.00179422 0.0444489 0.00687121 0.00717688 0.062277" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00687121 0.00717688 0.062277 0.0154602 0.016148 0.080105" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0171876 -0.102509 0.550235" xyaxes="-0.999631 0.0271694 0 -0.00329176 -0.121112 0.992633" fovy="69.4"/>
  </worldbody>
</mujoco>
