<mujoco model="hard-v2-144">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287526" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287526 -0.0899597 -0.598856 0.50907" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0899597 -0.598856 0.50907 -0.213557 -0.667938 0.625998" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.213557 -0.667938 0.625998 -0.252594 -0.698881 0.755131" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.213557 -0.667938 0.625998 -0.323259 -0.658241 0.680978" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0899597 -0.598856 0.50907 -0.202056 -0.72721 0.629308" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.202056 -0.72721 0.629308 -0.297595 -0.738243 0.721162" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.202056 -0.72721 0.629308 -0.22362 -0.820206 0.716213" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0899597 -0.598856 0.50907 -0.0797299 -0.611048 0.710161" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0797299 -0.611048 0.710161 -0.149202 -0.640956 0.828579" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0797299 -0.611048 0.710161 -0.129576 -0.561984 0.828075" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0797299 -0.611048 0.710161 -0.108279 -0.653889 0.822677" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.287526 0.0238557 -0.592064 0.447072" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0238557 -0.592064 0.447072 -0.0540869 -0.632536 0.541832" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0540869 -0.632536 0.541832 -0.119192 -0.623077 0.585164" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0540869 -0.632536 0.541832 -0.0868313 -0.619216 0.622073" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0238557 -0.592064 0.447072 0.0541209 -0.67368 0.532486" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0541209 -0.67368 0.532486 0.0459018 -0.737101 0.595987" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0541209 -0.67368 0.532486 0.113046 -0.689051 0.601597" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0238557 -0.592064 0.447072 0.0863922 -0.560781 0.533424" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0863922 -0.560781 0.533424 0.119497 -0.557505 0.602532" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0863922 -0.560781 0.533424 0.148143 -0.511971 0.56761" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.287526 0.158144 -0.53854 0.49125" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.158144 -0.53854 0.49125 0.24706 -0.597978 0.627079" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.24706 -0.597978 0.627079 0.270475 -0.660319 0.70744" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.24706 -0.597978 0.627079 0.346468 -0.617776 0.684105" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.158144 -0.53854 0.49125 0.302839 -0.53887 0.57086" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.302839 -0.53887 0.57086 0.384453 -0.573287 0.638898" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.302839 -0.53887 0.57086 0.364787 -0.54622 0.657175" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.287526 -0.0492573 -0.471698 0.509777" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0492573 -0.471698 0.509777 -0.0571512 -0.467844 0.686064" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0571512 -0.467844 0.686064 -0.105417 -0.474084 0.78201" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0571512 -0.467844 0.686064 -0.106468 -0.415209 0.796919" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0492573 -0.471698 0.509777 -0.0368674 -0.366889 0.642856" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0368674 -0.366889 0.642856 -0.0133755 -0.336466 0.668545" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0368674 -0.366889 0.642856 -0.031241 -0.334275 0.658352" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0368674 -0.366889 0.642856 -0.0490903 -0.339366 0.67288" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0492573 -0.471698 0.509777 -0.0247018 -0.364703 0.64476" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0247018 -0.364703 0.64476 0.0047656 -0.340604 0.683079" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0247018 -0.364703 0.64476 -0.0272241 -0.335297 0.662762" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0247018 -0.364703 0.64476 -0.0273086 -0.346124 0.697131" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0260648 -0.354989 0.672143 -0.0284643 -0.368149 0.676692" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0750819 0.0329108 0.001" pos="-0.0313021 -0.681984 0.860093" quat="0.905644 -0.327218 -0.147803 -0.225592" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0466861 0.0194051 0.001" pos="-0.274846 -0.793729 0.708807" quat="0.662283 -0.0430652 -0.155304 -0.731716" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0936869 0.0303161 0.001" pos="0.03762 -0.540181 0.667216" quat="0.0331658 0.378926 0.135832 0.914803" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.109041 0.0398726 0.001" pos="0.349487 -0.628807 0.807617" quat="0.412892 -0.584544 -0.350616 -0.604068" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.11265 0.0344476 0.001" pos="0.133554 -0.435412 0.595893" quat="0.746964 0.21466 0.0774126 0.624478" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0608273 0.0207059 0.001" pos="0.109242 -0.634196 0.652947" quat="0.583712 0.375505 -0.13939 0.706291" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0699592 0.0246792 0.001" pos="-0.289187 -0.623634 0.722459" quat="0.381129 0.200614 0.115175 0.895114" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.094861 0.0412292 0.001" pos="-0.067678 -0.513389 0.644507" quat="0.715798 0.273503 0.0998759 0.634708" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.055251 0.0244763 0.001" pos="-0.104492 -0.66522 0.87703" quat="0.902815 0.0560375 -0.392325 -0.166929" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0849957 0.0342141 0.001" pos="-0.16319 -0.600449 0.559451" quat="0.154963 -0.0352948 0.339928 0.926925" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0854393 0.0267215 0.001" pos="-0.0334419 -0.356295 0.82151" quat="0.891989 0.203771 -0.11534 0.38669" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0454687 0.0175583 0.001" pos="0.433947 -0.58037 0.604888" quat="0.844144 -0.443477 0.289647 0.0827905" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0632091 0.023053 0.001" pos="-0.190114 -0.686003 0.799082" quat="0.850438 0.414045 -0.24572 0.212001" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.050099 0.0177368 0.001" pos="-0.110571 -0.712433 0.799109" quat="0.672921 -0.0206625 0.120691 -0.729509" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0950377 0.0421473 0.001" pos="-0.257008 -0.744684 0.819742" quat="0.788986 -0.188675 -0.558108 -0.174409" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0685116 0.0282371 0.001" pos="-0.296741 -0.768315 0.744073" quat="0.380249 0.295648 -0.444992 -0.754974" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0561482 0.0224747 0.001" pos="-0.0835532 -0.407269 0.776258" quat="0.635531 -0.35249 -0.55411 0.405972" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0966035 0.0330041 0.001" pos="-0.332263 -0.637728 0.719934" quat="0.440225 0.285008 0.35995 0.771627" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106269 0.0457223 0.001" pos="-0.0122804 -0.697735 0.692974" quat="0.16497 0.481105 0.0192179 0.860786" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0782814 0.0348919 0.001" pos="-0.0670876 -0.336416 0.746698" quat="0.122501 -0.520615 -0.188553 -0.823651" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0632124 0.0260482 0.001" pos="0.441519 -0.529977 0.61569" quat="0.950613 -0.117018 0.0758591 0.277286" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.056077 0.018316 0.001" pos="-0.166556 -0.488127 0.753216" quat="0.0925146 0.123731 -0.112561 -0.981561" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0566673 0.0248543 0.001" pos="-0.135845 -0.523695 0.737846" quat="0.394175 0.0685702 -0.0214104 -0.916224" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111336 0.0359841 0.001" pos="-0.165791 -0.564694 0.490807" quat="0.404492 -0.0604407 0.573084 0.710146" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0472092 0.0200818 0.001" pos="-0.0504418 -0.576881 0.649524" quat="0.863364 0.216978 -0.14721 0.431106" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0737101 0.0225221 0.001" pos="-0.377574 -0.716406 0.644663" quat="0.322944 0.266506 -0.135963 -0.897884" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0520822 0.0225072 0.001" pos="-0.125053 -0.610523 0.872742" quat="0.717255 -0.104655 -0.41089 -0.552958" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0736436 0.0259188 0.001" pos="-0.307681 -0.645877 0.755712" quat="0.209144 0.637305 -0.112047 0.733176" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0671866 0.0270429 0.001" pos="0.258395 -0.735488 0.678118" quat="0.632701 0.171557 0.0602864 -0.752744" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0542501 0.0164079 0.001" pos="-0.200929 -0.878544 0.687363" quat="0.813581 0.0226932 0.234266 -0.531687" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0650183 0.0203701 0.001" pos="-0.279103 -0.799176 0.767892" quat="0.181032 0.341952 -0.1434 0.910897" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0559674 0.0207503 0.001" pos="-0.171559 -0.661442 0.556491" quat="0.355925 0.0660677 0.412412 -0.835984" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0437512 0.0163914 0.001" pos="-0.234975 -0.778742 0.702398" quat="0.665722 -0.341892 -0.106816 -0.65461" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0700587 0.0225236 0.001" pos="0.367158 -0.614717 0.602819" quat="0.560525 0.744904 0.189798 -0.308069" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113859 0.0418559 0.001" pos="0.464885 -0.583796 0.545901" quat="0.943956 0.110109 0.288125 -0.117501" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113084 0.0378677 0.001" pos="0.166257 -0.674602 0.621583" quat="0.771087 0.302653 -0.293565 -0.477122" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10731 0.0455696 0.001" pos="0.453023 -0.479623 0.639237" quat="0.920009 -0.0395242 -0.0792219 0.381765" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0598742 0.0185571 0.001" pos="0.049761 -0.53258 0.61022" quat="0.372989 0.163087 -0.556376 0.724381" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0671772 0.0262921 0.001" pos="-0.146734 -0.602273 0.565284" quat="0.164774 -0.0499827 0.231915 0.957375" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100191 0.0303766 0.001" pos="-0.318729 -0.554106 0.666417" quat="0.536634 -0.203176 -0.341828 0.744242" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.109851 0.0492942 0.001" pos="-0.318974 -0.794887 0.72109" quat="0.457355 -0.0326578 0.187081 -0.86877" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0567023 0.024013 0.001" pos="-0.191088 -0.583433 0.804249" quat="0.0743575 0.0498085 -0.386403 -0.917978" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103365 0.0311469 0.001" pos="0.145205 -0.801477 0.59823" quat="0.952443 -0.111036 0.0230245 -0.28283" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110534 0.0492137 0.001" pos="-0.209154 -0.471564 0.792715" quat="0.424244 -0.0553102 0.217603 0.877272" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.112099 0.0359193 0.001" pos="-0.210293 -0.646974 0.610209" quat="0.111568 0.0431243 0.034804 -0.99221" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0560874 0.0176118 0.001" pos="-0.294242 -0.645164 0.775947" quat="0.399005 0.218765 0.117045 0.882744" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.11667 0.0466917 0.001" pos="-0.23703 -0.548807 0.820577" quat="0.355484 -0.0543012 -0.23083 0.904101" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.094289 0.0412858 0.001" pos="-0.146651 -0.669399 0.757142" quat="0.944065 -0.0843023 -0.315999 0.0421729" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0762923 0.0264151 0.001" pos="-0.213651 -0.688491 0.789964" quat="0.30136 0.141663 0.0549241 -0.941327" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0935614 0.0366139 0.001" pos="0.282164 -0.743903 0.645176" quat="0.760355 -0.0169988 0.27925 -0.586166" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0839008 0.0285751 0.001" pos="-0.102382 -0.270334 0.626231" quat="0.450521 -0.166166 0.209287 0.851832" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0941549 0.0305292 0.001" pos="0.182939 -0.715389 0.696429" quat="0.322504 -0.156598 0.275544 -0.891933" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0476968 0.019437 0.001" pos="-0.159314 -0.605116 0.542915" quat="0.170011 -0.325235 0.0254192 0.929877" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.07496 0.0268881 0.001" pos="0.211166 -0.544517 0.522248" quat="0.97297 0.00592647 0.203597 -0.108821" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0983781 0.0422396 0.001" pos="-0.132771 -0.369263 0.76769" quat="0.545422 0.0875022 -0.0210567 0.833316" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0741142 0.0228685 0.001" pos="-0.130603 -0.704346 0.579291" quat="0.506594 0.0568779 -0.258446 -0.820569" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0578785 0.0225641 0.001" pos="-0.0167574 -0.271317 0.636057" quat="0.687565 -0.0636577 0.261748 0.674307" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0895163 0.0397313 0.001" pos="-0.0398967 -0.41827 0.832681" quat="0.711702 0.512356 -0.13198 0.462117" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0847326 0.0301317 0.001" pos="0.293002 -0.533673 0.714552" quat="0.269838 0.404343 -0.393416 0.780332" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0629406 0.0232529 0.001" pos="0.207664 -0.552032 0.554933" quat="0.943364 0.260802 -0.015 -0.204504" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.060359 0.0189287 0.001" pos="0.0102407 -0.306486 0.705708" quat="0.882836 0.338018 -0.132662 0.297902" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0716643 0.0222143 0.001" pos="-0.0149206 -0.585695 0.645468" quat="0.916992 0.132411 -0.258649 0.273301" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116886 0.0366923 0.001" pos="-0.057337 -0.763405 0.779469" quat="0.794749 0.14447 -0.100957 -0.580784" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0712877 0.0307622 0.001" pos="-0.166555 -0.599493 0.855701" quat="0.39737 0.0664276 -0.339475 0.849966" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0740345 0.0283905 0.001" pos="0.0342035 -0.281853 0.700681" quat="0.911502 -0.120844 -0.0730813 0.38629" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.111447 0.0404689 0.001" pos="-0.296957 -0.625465 0.782071" quat="0.375567 0.556541 -0.220292 0.707589" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0750899 0.0259414 0.001" pos="-0.333317 -0.723446 0.731181" quat="0.557986 -0.212743 -0.293367 -0.746544" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0488414 0.015 0.001" pos="-0.114998 -0.620607 0.64882" quat="0.722711 -0.102641 -0.679914 -0.0697986" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118195 0.0467673 0.001" pos="-0.09593 -0.553608 0.909465" quat="0.730318 -0.113989 -0.514027 0.435222" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.124884 0.05 0.001" pos="-0.0957178 -0.243346 0.579266" quat="0.48328 -0.204136 0.203258 0.826713" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.084214 0.0326083 0.001" pos="-0.132221 -0.532253 0.568157" quat="0.536604 -0.219709 -0.275865 0.766605" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0867327 0.0335906 0.001" pos="0.19205 -0.650293 0.762762" quat="-0.0158933 -0.366862 0.0531302 -0.928621" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0726953 0.0317302 0.001" pos="-0.14314 -0.556911 0.541352" quat="0.477113 -0.13034 0.12274 0.860412" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0605245 0.0194279 0.001" pos="-0.303232 -0.741382 0.72259" quat="0.340082 -0.0594952 0.343116 -0.873542" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0507277 0.019339 0.001" pos="-0.202821 -0.65179 0.796005" quat="0.0393751 0.184549 -0.385651 -0.903141" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.105387 0.0427977 0.001" pos="0.201518 -0.732237 0.645648" quat="0.506075 -0.088467 0.305871 -0.801564" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0590329 0.022431 0.001" pos="-0.172646 -0.57407 0.817102" quat="0.400383 0.259361 0.253084 0.84165" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0598722 0.026579 0.001" pos="0.426748 -0.560666 0.621628" quat="0.694747 0.687792 0.0570652 -0.202513" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124075 0.0460243 0.001" pos="0.46009 -0.500463 0.572707" quat="0.880157 0.420689 0.207371 0.0730883" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.085286 0.0362251 0.001" pos="0.204206 -0.567827 0.555255" quat="0.943768 -0.312231 0.108036 -0.0118855" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0765148 0.0334144 0.001" pos="-0.272545 -0.787091 0.747964" quat="0.59953 0.161594 -0.17096 -0.765" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100733 0.043091 0.001" pos="-0.0285063 -0.394356 0.768942" quat="0.411776 -0.507322 -0.239163 -0.718238" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.110583 0.0370412 0.001" pos="0.212691 -0.769607 0.685345" quat="0.519426 -0.011582 0.187947 -0.83351" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.115837 0.0364191 0.001" pos="-0.153548 -0.780658 0.714418" quat="0.887872 -0.031719 -0.141447 -0.436657" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0852715 0.0324693 0.001" pos="-0.266034 -0.826288 0.729134" quat="0.666794 -0.215177 -0.0705139 -0.710009" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110898 0.0413779 0.001" pos="0.366819 -0.55164 0.758995" quat="0.290832 0.601679 -0.213265 0.712683" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0684715 0.0231309 0.001" pos="0.0823048 -0.742997 0.657386" quat="0.495014 -0.266125 -0.251454 -0.787978" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.12327 0.0375521 0.001" pos="-0.240408 -0.61524 0.768793" quat="0.103651 0.026648 -0.185879 -0.976727" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0754914 0.0330005 0.001" pos="0.0895567 -0.810193 0.565318" quat="0.860204 0.0354781 0.177335 -0.476804" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0429134 0.015 0.001" pos="-0.174887 -0.595144 0.842263" quat="0.121671 -0.306591 0.669725 -0.665331" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0798275 0.0256313 0.001" pos="0.0284922 -0.680261 0.658345" quat="0.320931 0.537241 -0.138777 0.767539" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0779497 0.0304908 0.001" pos="0.431688 -0.615087 0.575617" quat="0.900243 0.124277 0.26742 -0.320318" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116985 0.0369774 0.001" pos="0.430916 -0.435228 0.652521" quat="0.86699 -0.151006 -0.0990612 0.464448" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0413122 0.0153465 0.001" pos="-0.0832171 -0.621036 0.860935" quat="0.759314 0.382062 -0.202745 0.486174" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0704999 0.0230091 0.001" pos="-0.229769 -0.616406 0.813866" quat="0.0843868 -0.147397 -0.481905 0.859605" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.101196 0.0335983 0.001" pos="0.131233 -0.430923 0.497088" quat="0.715235 -0.159831 0.19348 0.652272" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0787001 0.0240303 0.001" pos="0.152442 -0.493983 0.657628" quat="0.729564 0.0574984 -0.652494 0.196676" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109598 0.0463953 0.001" pos="0.300427 -0.526978 0.73328" quat="0.792041 0.0376316 -0.45707 0.402917" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0741775 0.0320322 0.001" pos="0.222626 -0.51736 0.518867" quat="0.94849 0.134084 0.278073 -0.071165" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0697268 0.0234637 0.001" pos="0.408286 -0.65108 0.615258" quat="0.766517 0.230423 0.00179595 -0.599461" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0556404 0.0234729 0.001" pos="0.153488 -0.506487 0.634635" quat="0.588957 0.4706 -0.45702 0.472015" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121432 0.05 0.001" pos="0.143143 -0.38796 0.514758" quat="0.675998 -0.190096 0.0781691 0.707658" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0895263 0.0335921 0.001" pos="0.201854 -0.548759 0.540628" quat="0.935329 0.334493 0.114407 0.0136296" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0763254 0.0266321 0.001" pos="-0.111844 -0.601507 0.673601" quat="0.719848 0.148491 -0.61271 0.290441" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0625871 0.0225226 0.001" pos="-0.0315593 -0.27923 0.625939" quat="0.636643 -0.208607 0.0758943 0.738518" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.078671 0.0328928 0.001" pos="-0.14906 -0.863143 0.694543" quat="0.87511 0.329601 -0.103801 -0.33878" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.121121 0.036822 0.001" pos="-0.0831485 -0.738925 0.599176" quat="0.0896605 -0.0878849 -0.038717 -0.991332" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.106439 0.0477021 0.001" pos="-0.221474 -0.481251 0.750783" quat="-0.0211616 0.114426 -0.432913 -0.893893" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.117672 0.0473917 0.001" pos="-0.127427 -0.683849 0.7776" quat="0.774408 0.558379 -0.235728 0.181485" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0564448 0.0212688 0.001" pos="0.0230321 -0.326466 0.703425" quat="0.934036 0.09178 -0.331161 0.0973943" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0657306 0.0202113 0.001" pos="0.0911626 -0.690066 0.631902" quat="0.748305 0.441381 -0.361079 0.338887" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0617406 0.0224643 0.001" pos="0.217172 -0.690395 0.653191" quat="0.485795 -0.0315881 0.187576 -0.853124" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.117283 0.0493324 0.001" pos="-0.165313 -0.522055 0.5893" quat="0.401646 0.129433 0.414063 0.806523" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.111777 0.0369798 0.001" pos="-0.104372 -0.66391 0.885039" quat="0.59852 -0.430003 -0.11986 -0.66521" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0913321 0.0352561 0.001" pos="-0.132739 -0.858483 0.755989" quat="0.868422 -0.416157 -0.0943771 -0.252486" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.100782 0.0392896 0.001" pos="0.440854 -0.478465 0.611605" quat="0.945674 -0.0731611 0.0795379 0.306631" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0909307 0.0391078 0.001" pos="-0.0159046 -0.269434 0.578943" quat="0.629915 -0.42576 0.141749 0.63391" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0790349 0.0315457 0.001" pos="-0.313451 -0.820318 0.744013" quat="-0.011174 -0.149077 0.0778918 -0.98569" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0855379 0.0326136 0.001" pos="0.0687736 -0.332952 0.687262" quat="0.983475 -0.04786 -0.126055 0.120812" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.107107 0.0341639 0.001" pos="0.315604 -0.484169 0.748887" quat="0.380728 0.40006 -0.147615 0.820493" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0699584 0.0221022 0.001" pos="-0.167041 -0.61353 0.600578" quat="0.0188272 -0.0857958 -0.275939 0.957153" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0855855 0.0330465 0.001" pos="-0.0423012 -0.530527 0.850653" quat="0.933428 -0.0584842 -0.283368 0.21212" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0692581 0.0258144 0.001" pos="-0.17493 -0.706788 0.775401" quat="0.934034 -0.213415 -0.247986 -0.143309" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0677922 0.025163 0.001" pos="-0.325408 -0.663423 0.729151" quat="0.540095 -0.0445205 -0.224355 0.809926" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0986146 0.0403872 0.001" pos="0.0929824 -0.710551 0.695921" quat="0.632787 0.553872 -0.302011 0.448994" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.102916 -0.348865 0.3" quat="0.970625 0 0 -0.240597" material="board"/>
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
    <body name="avocado" pos="0.00708416 -0.388865 0.600421" quat="0.993062 -0.0621611 -0.0998143 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196789 0.0196789 0.0284035" pos="0 0 -0.00250778" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176286 0.0176286 0.0276134" pos="0 0 0.0032979" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0289113 -0.00216254 0.00118861 0.0471964" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00216254 0.00118861 0.0471964 -0.00865015 0.00475442 0.0654815" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00865015 0.00475442 0.0654815 -0.0194628 0.0106974 0.0837666" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0189655 -0.0893048 0.601888" xyaxes="-0.997804 -0.0662304 0 0.0023483 -0.0353786 0.999371" fovy="69.4"/>
  </worldbody>
</mujoco>
