<mujoco model="hard-v1-154">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.261644" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.261644 0.0653003 -0.486478 0.423217" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0653003 -0.486478 0.423217 0.0528529 -0.429268 0.535936" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0528529 -0.429268 0.535936 0.0179351 -0.411282 0.601762" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0528529 -0.429268 0.535936 0.0790017 -0.394457 0.611686" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0653003 -0.486478 0.423217 0.094253 -0.511287 0.542159" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.094253 -0.511287 0.542159 0.140387 -0.54201 0.606447" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.094253 -0.511287 0.542159 0.0953443 -0.481805 0.616748" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.094253 -0.511287 0.542159 0.133206 -0.543469 0.609112" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0653003 -0.486478 0.423217 0.0905842 -0.495951 0.529803" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0905842 -0.495951 0.529803 0.138709 -0.477462 0.582453" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0905842 -0.495951 0.529803 0.0735538 -0.491578 0.605828" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0905842 -0.495951 0.529803 0.142413 -0.490056 0.59448" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.261644 -0.0426517 -0.498617 0.421643" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0426517 -0.498617 0.421643 -0.042424 -0.507101 0.55428" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.042424 -0.507101 0.55428 -0.0176622 -0.493159 0.640377" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.042424 -0.507101 0.55428 -0.065232 -0.523036 0.653082" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0426517 -0.498617 0.421643 -0.0794895 -0.515609 0.518327" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0794895 -0.515609 0.518327 -0.0881736 -0.520291 0.595396" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0794895 -0.515609 0.518327 -0.0822531 -0.530824 0.581526" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0794895 -0.515609 0.518327 -0.0746893 -0.524925 0.592874" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0426517 -0.498617 0.421643 -0.0339895 -0.443946 0.544424" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0339895 -0.443946 0.544424 -0.0624133 -0.424207 0.62501" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0339895 -0.443946 0.544424 -0.0671155 -0.378629 0.591397" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.261644 -0.0457894 -0.603203 0.48754" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0457894 -0.603203 0.48754 -0.0923564 -0.534364 0.629113" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0923564 -0.534364 0.629113 -0.132871 -0.460584 0.684562" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0923564 -0.534364 0.629113 -0.0991233 -0.435891 0.715401" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0457894 -0.603203 0.48754 -0.147949 -0.552799 0.601172" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.147949 -0.552799 0.601172 -0.189722 -0.484969 0.678653" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.147949 -0.552799 0.601172 -0.165496 -0.481076 0.696639" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.147949 -0.552799 0.601172 -0.163657 -0.500873 0.687085" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.261644 0.0542838 -0.5639 0.40498" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0542838 -0.5639 0.40498 0.105475 -0.647675 0.47813" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.105475 -0.647675 0.47813 0.137778 -0.711672 0.518758" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.105475 -0.647675 0.47813 0.183302 -0.67426 0.498932" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.105475 -0.647675 0.47813 0.159448 -0.64869 0.533851" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0542838 -0.5639 0.40498 0.0351383 -0.564094 0.515582" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0351383 -0.564094 0.515582 0.0463786 -0.570114 0.599483" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0351383 -0.564094 0.515582 -0.00990776 -0.56436 0.580664" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0351383 -0.564094 0.515582 0.0121944 -0.577361 0.592432" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0542838 -0.5639 0.40498 0.158005 -0.618541 0.458987" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.158005 -0.618541 0.458987 0.21608 -0.683471 0.47429" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.158005 -0.618541 0.458987 0.225929 -0.678128 0.486635" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0991233 -0.435891 0.715401 0.0325181 -0.38452 0.67737" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.12317 0.05 0.001" pos="-0.0919423 -0.470042 0.849091" quat="0.61987 -0.376493 -0.481684 -0.491929" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117206 0.0470358 0.001" pos="0.13516 -0.568079 0.622237" quat="0.806746 -0.514789 -0.248215 -0.150142" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.116655 0.044497 0.001" pos="0.111067 -0.520743 0.641245" quat="0.958927 -0.263343 0.0247003 -0.102465" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.110815 0.0362527 0.001" pos="0.319095 -0.616161 0.515521" quat="0.879888 0.410157 -0.0549928 0.233546" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0965566 0.0349561 0.001" pos="0.106558 -0.571948 0.648245" quat="0.910117 0.293081 -0.271983 0.108698" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.117377 0.05 0.001" pos="0.0242883 -0.335193 0.662495" quat="0.895136 -0.114597 -0.244964 0.354388" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.110041 0.0430313 0.001" pos="-0.154514 -0.617229 0.603531" quat="0.369025 -0.219169 0.255637 -0.866276" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.070265 0.0239514 0.001" pos="0.115132 -0.620849 0.610102" quat="0.613386 0.0685968 -0.186407 -0.764398" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.070929 0.0279487 0.001" pos="0.0852304 -0.535538 0.679381" quat="-0.0261479 0.472926 0.139542 0.869589" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11126 0.0496375 0.001" pos="-0.0941241 -0.56364 0.711983" quat="0.441094 0.051382 -0.706991 -0.550419" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0480232 0.0210339 0.001" pos="-0.0187234 -0.430498 0.647042" quat="0.687536 0.137386 0.0649797 0.710068" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0799757 0.0247308 0.001" pos="-0.00153048 -0.36016 0.659818" quat="0.904257 -0.0532622 -0.223837 0.359694" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.109682 0.0470004 0.001" pos="0.244218 -0.7382 0.464069" quat="0.959259 0.131351 0.192955 -0.159177" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0711946 0.0319322 0.001" pos="0.298181 -0.64145 0.503862" quat="0.968408 -0.11287 -0.136834 0.17528" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0991423 0.0405935 0.001" pos="0.228134 -0.588032 0.464721" quat="0.930746 0.0765246 0.137671 0.330004" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0462841 0.0196862 0.001" pos="-0.0170536 -0.568498 0.571935" quat="0.0356772 -0.192039 -0.0947399 -0.976152" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.075902 0.0297116 0.001" pos="-0.10732 -0.583657 0.586859" quat="0.432391 0.0224045 -0.0161317 -0.901263" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0915025 0.030584 0.001" pos="0.193525 -0.431933 0.508589" quat="0.899313 0.233407 0.309358 0.202622" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0691756 0.0293087 0.001" pos="-0.137865 -0.528617 0.606772" quat="0.0718542 0.0282734 -0.317693 -0.945044" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0738749 0.0331727 0.001" pos="0.154221 -0.681702 0.589123" quat="0.607245 0.534213 -0.401443 0.429784" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0864636 0.0311883 0.001" pos="0.0838512 -0.530553 0.642053" quat="0.881223 0.249073 -0.242066 0.320645" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121309 0.0429133 0.001" pos="0.112317 -0.694936 0.636222" quat="-0.300988 -0.606803 0.381308 -0.629127" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0650872 0.027933 0.001" pos="0.128487 -0.61859 0.5896" quat="0.678928 -0.204251 0.291308 -0.642245" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0406754 0.0158563 0.001" pos="0.168463 -0.725841 0.478114" quat="0.905649 -0.0852528 0.351753 -0.220911" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.081849 0.030532 0.001" pos="-0.222897 -0.551531 0.744566" quat="0.333643 -0.287826 -0.122247 -0.889322" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0903187 0.0295098 0.001" pos="-0.165991 -0.527114 0.63489" quat="0.0337834 -0.000841154 -0.0477528 -0.998287" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.07695 0.0342574 0.001" pos="-0.0484243 -0.485064 0.568313" quat="0.494718 0.0412886 0.0790912 0.864462" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0990524 0.0378535 0.001" pos="-0.263453 -0.561064 0.690821" quat="0.264893 -0.144938 -0.306842 -0.902592" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0821545 0.0362454 0.001" pos="0.0736057 -0.477915 0.620013" quat="0.954916 0.280886 0.056046 0.0780847" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119519 0.0445787 0.001" pos="0.202607 -0.586957 0.625249" quat="0.849724 0.143327 -0.266549 -0.431715" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.116788 0.0417468 0.001" pos="0.013675 -0.319985 0.677431" quat="0.896959 0.0445241 -0.35073 0.265464" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.065643 0.0231369 0.001" pos="-0.0981987 -0.396524 0.65669" quat="0.83145 0.0140206 0.178084 0.526099" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120057 0.0482694 0.001" pos="0.347487 -0.637033 0.451014" quat="0.937027 -0.290901 0.0807338 0.17561" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0529195 0.0204637 0.001" pos="0.159264 -0.587615 0.556967" quat="0.509657 0.532407 0.237026 0.632938" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0945649 0.0376323 0.001" pos="-0.00411967 -0.447791 0.625657" quat="0.843279 0.333055 -0.0108532 0.421708" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104525 0.0385917 0.001" pos="-0.147445 -0.587061 0.594336" quat="0.321824 -0.0145008 0.101979 -0.94118" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.081962 0.0322673 0.001" pos="0.241486 -0.60783 0.475387" quat="0.918064 0.171167 0.169919 0.314624" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110065 0.0364743 0.001" pos="-0.0223129 -0.487758 0.78027" quat="0.699858 -0.553382 -0.319521 -0.319177" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0789455 0.0306087 0.001" pos="0.0179887 -0.509969 0.688096" quat="0.905086 -0.329478 -0.266903 -0.0320481" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0836867 0.0270326 0.001" pos="-0.231463 -0.464799 0.683649" quat="0.0208508 0.00656075 -0.0913885 -0.995575" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0824905 0.0368924 0.001" pos="0.127183 -0.540265 0.64945" quat="0.554604 -0.427231 -0.185476 -0.689555" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105155 0.0416096 0.001" pos="0.240617 -0.476985 0.611718" quat="0.920289 -0.272792 -0.107114 0.25919" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120275 0.0375463 0.001" pos="0.193718 -0.521973 0.5589" quat="0.740934 0.301538 0.0975617 0.592093" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0819545 0.0326056 0.001" pos="-0.0646985 -0.433578 0.684127" quat="0.617408 0.331288 0.0400793 0.712355" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0467421 0.0172926 0.001" pos="-0.0273275 -0.508074 0.579675" quat="0.929934 -0.304575 -0.205195 0.0187783" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0906863 0.0390061 0.001" pos="-0.0988035 -0.476851 0.805079" quat="0.603098 -0.364837 -0.495146 -0.507934" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0706767 0.023431 0.001" pos="0.226914 -0.677936 0.492643" quat="0.915959 0.279216 0.164181 -0.23686" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0718491 0.0316839 0.001" pos="0.205554 -0.550738 0.554633" quat="0.97382 -0.0366649 0.20329 -0.0948874" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0836667 0.0331826 0.001" pos="0.24496 -0.657446 0.425158" quat="0.86259 -0.286929 0.358412 0.212487" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.119173 0.0426006 0.001" pos="0.203485 -0.581061 0.498937" quat="0.940076 0.0918055 0.171185 -0.280224" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0596691 0.0213279 0.001" pos="-0.134136 -0.426703 0.661487" quat="0.769814 -0.312817 -0.0570805 0.55342" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0777101 0.0320913 0.001" pos="0.179416 -0.619739 0.574351" quat="0.840687 0.0611201 0.168757 -0.510911" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11309 0.0484639 0.001" pos="-0.134098 -0.580526 0.755414" quat="0.757189 -0.108833 -0.516261 -0.385092" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0766088 0.0253657 0.001" pos="-0.214485 -0.440009 0.649441" quat="0.102032 -0.203323 -0.0908672 0.969532" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0768218 0.0288831 0.001" pos="-0.217593 -0.480053 0.680728" quat="0.0345891 -0.0351698 0.170801 -0.98407" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0736383 0.0325907 0.001" pos="0.136806 -0.43175 0.598336" quat="0.888429 -0.130949 -0.257931 0.356397" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.114053 0.04093 0.001" pos="-0.176094 -0.547805 0.806592" quat="0.272923 -0.62004 0.0959498 -0.729286" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0861205 0.0349304 0.001" pos="0.310214 -0.665508 0.506561" quat="0.9641 0.189648 -0.141898 0.120038" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.109067 0.0397492 0.001" pos="0.00214158 -0.453202 0.629329" quat="0.640539 0.348977 0.0289795 0.683437" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0743856 0.032704 0.001" pos="0.100429 -0.513709 0.675225" quat="0.0510086 0.566481 0.15139 0.808442" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105143 0.0471168 0.001" pos="0.19 -0.784466 0.4662" quat="0.516823 0.363622 -0.357677 -0.687561" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102332 0.0417018 0.001" pos="0.0572201 -0.789814 0.526889" quat="0.400245 -0.139928 0.153022 -0.892641" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0679129 0.0247034 0.001" pos="0.193593 -0.597886 0.481028" quat="0.923554 0.119738 0.203671 0.30204" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0535103 0.0168587 0.001" pos="-0.0118019 -0.537746 0.601823" quat="0.1225 0.291481 0.404639 0.858079" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0970026 0.036245 0.001" pos="0.223506 -0.665237 0.576937" quat="0.805621 -0.0460298 -0.574353 -0.13775" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0999874 0.0418031 0.001" pos="0.227069 -0.482669 0.574231" quat="0.961099 -0.174517 -0.0051105 0.214026" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0999675 0.0422296 0.001" pos="0.142594 -0.562148 0.68367" quat="0.832333 0.112957 -0.402737 -0.363684" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0977356 0.0325684 0.001" pos="0.118861 -0.644249 0.638933" quat="0.0385238 0.564366 -0.021371 0.824348" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0411608 0.015 0.001" pos="-0.0038925 -0.558623 0.621727" quat="0.13917 0.181846 -0.170857 0.958317" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0750282 0.0261317 0.001" pos="-0.128602 -0.426697 0.667223" quat="0.736261 0.495618 0.226124 0.401434" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.123793 0.0427466 0.001" pos="0.0378495 -0.601334 0.594029" quat="0.953288 -0.0104273 -0.0572957 -0.296396" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0898557 0.0333358 0.001" pos="0.284406 -0.6675 0.573019" quat="0.874148 -0.121276 -0.470217 -0.00726358" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115998 0.0480853 0.001" pos="-0.0258332 -0.497952 0.66382" quat="0.120504 -0.151536 -0.328453 -0.924464" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0646815 0.021768 0.001" pos="0.146172 -0.608439 0.570169" quat="0.801922 -0.00598046 0.176623 -0.570693" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0956219 0.0292262 0.001" pos="-0.268058 -0.473467 0.676036" quat="0.146098 -0.0194797 -0.0293352 0.988643" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0688643 0.0237449 0.001" pos="-0.202576 -0.446089 0.641247" quat="0.482111 -0.108885 0.103323 0.863155" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0964448 0.036568 0.001" pos="0.102576 -0.7893 0.455328" quat="0.509536 0.347285 -0.0701449 -0.784121" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0989968 0.0340777 0.001" pos="0.208519 -0.749452 0.423904" quat="0.775727 0.26328 0.224229 -0.527876" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119904 0.0441095 0.001" pos="0.151832 -0.490927 0.610805" quat="0.876591 0.358937 0.0283454 0.319293" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0954851 0.0406431 0.001" pos="-0.140605 -0.391741 0.625299" quat="0.52577 -0.151223 0.229366 0.805039" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0565884 0.0226651 0.001" pos="-0.125172 -0.579278 0.592208" quat="0.216548 -0.430129 0.714354 -0.507735" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0638293 0.0256129 0.001" pos="-0.111754 -0.466294 0.613568" quat="0.429681 0.356633 0.147657 0.816324" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0853404 0.0382136 0.001" pos="-0.0924581 -0.471929 0.763437" quat="0.768868 0.221403 -0.55365 0.230855" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.104688 0.0392911 0.001" pos="0.0177967 -0.51667 0.645644" quat="0.52913 -0.41406 0.060208 -0.738208" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.123825 0.05 0.001" pos="-0.0390573 -0.384838 0.719925" quat="0.596023 0.473756 -0.490954 0.423411" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105524 0.0397681 0.001" pos="-0.148662 -0.420406 0.582845" quat="0.466282 0.111976 -0.0414196 0.876542" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0678013 0.0214494 0.001" pos="-0.0518194 -0.601168 0.640051" quat="0.729903 0.128082 -0.193895 -0.642838" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106554 0.0423199 0.001" pos="-0.0854033 -0.347745 0.638776" quat="0.742241 0.0379642 0.382743 0.548766" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.111515 0.0495089 0.001" pos="-0.115682 -0.643152 0.610671" quat="0.573584 0.0955272 -0.254862 -0.772607" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.116876 0.0404446 0.001" pos="0.138596 -0.577696 0.696281" quat="0.787176 -0.210566 -0.242197 -0.526646" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0855664 0.0294249 0.001" pos="0.24668 -0.633588 0.436761" quat="0.911039 -0.153106 0.285102 0.255506" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0904517 0.0310149 0.001" pos="-0.166131 -0.50894 0.640208" quat="0.0471838 0.0322468 0.268744 0.961515" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0466223 0.015 0.001" pos="-0.156363 -0.415291 0.714913" quat="0.177734 -0.0541478 -0.334104 0.924042" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0993207 0.042238 0.001" pos="0.0204888 -0.690606 0.605701" quat="0.719965 -0.13389 0.0457415 -0.679434" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0905197 0.0286031 0.001" pos="0.191226 -0.770537 0.529442" quat="0.727901 -0.214716 -0.0207179 -0.650867" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0943857 0.0424483 0.001" pos="0.22755 -0.757703 0.416282" quat="0.55436 0.481206 -0.0318118 -0.678317" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123717 0.0394263 0.001" pos="0.311303 -0.596115 0.515963" quat="0.967741 0.0398921 -0.156093 0.193701" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.041337 0.015 0.001" pos="-0.181769 -0.466504 0.664733" quat="0.00239748 -0.112974 -0.373721 0.920632" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0665998 0.0295889 0.001" pos="0.149005 -0.58948 0.58902" quat="0.443445 0.489256 0.0633068 0.748316" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.076874 0.0306525 0.001" pos="0.0551843 -0.576507 0.627737" quat="0.113896 -0.40487 0.42587 -0.801088" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0430113 0.015 0.001" pos="-0.191805 -0.471201 0.633846" quat="0.253206 -0.37416 -0.469224 0.758762" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0493153 0.0193685 0.001" pos="-0.0910464 -0.371567 0.606941" quat="0.489912 -0.0989368 -0.0476337 0.864829" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.102265 0.0373455 0.001" pos="0.207476 -0.490406 0.635428" quat="0.98749 0.0624649 -0.144758 -0.00271518" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.116719 0.0474736 0.001" pos="0.0533467 -0.508473 0.681785" quat="0.783854 0.354518 -0.304919 0.408551" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0735542 0.0272107 0.001" pos="0.0294165 -0.614769 0.639704" quat="0.78498 -0.301311 -0.272941 -0.467462" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107533 0.0431331 0.001" pos="0.00720035 -0.444853 0.70928" quat="0.88696 -0.0367847 -0.309369 0.340939" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0438101 0.015529 0.001" pos="0.127857 -0.680808 0.56338" quat="0.586895 -0.169272 -0.499912 -0.613994" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0728011 0.0256957 0.001" pos="0.162615 -0.585763 0.535871" quat="0.893911 0.0597009 0.179539 -0.406354" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0669832 0.0206262 0.001" pos="0.168142 -0.728642 0.441002" quat="0.585034 -0.159992 0.45345 -0.653085" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0588794 0.0212503 0.001" pos="-0.119324 -0.393598 0.593606" quat="0.246078 -0.0896069 -0.020602 0.964879" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.114683 0.0445102 0.001" pos="-0.215741 -0.5259 0.602794" quat="0.0328679 -0.0576332 -0.152017 -0.986149" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.116309 0.0410093 0.001" pos="0.0360916 -0.49085 0.603991" quat="0.963875 -0.131179 -0.206769 0.104801" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0939666 0.0329607 0.001" pos="0.172677 -0.388642 0.587306" quat="0.806344 -0.149684 -0.115406 0.560433" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.120552 0.044716 0.001" pos="-0.302786 -0.431714 0.626168" quat="0.208964 -0.198194 0.0183571 0.957453" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.103151 0.034392 0.001" pos="-0.159449 -0.489838 0.640384" quat="0.298571 0.0145949 -0.262748 -0.917391" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0777889 0.0302834 0.001" pos="-0.0753903 -0.627655 0.564078" quat="0.330359 0.188274 -0.24838 -0.890911" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.118216 0.0453282 0.001" pos="-0.194685 -0.391955 0.643708" quat="0.355921 -0.0709529 0.231666 0.902561" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0417472 0.015 0.001" pos="-0.00814073 -0.437927 0.639887" quat="0.74668 -0.184691 -0.181825 0.612616" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0627503 0.0246451 0.001" pos="0.00324214 -0.497869 0.616198" quat="0.749805 -0.0876969 -0.394312 0.524041" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.112236 0.040464 0.001" pos="-0.0290605 -0.565735 0.618479" quat="0.310663 -0.0156464 -0.112493 -0.94371" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.055087 0.0214656 0.001" pos="0.036657 -0.637734 0.604066" quat="0.582398 0.316101 -0.477672 -0.57682" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0932289 0.0376505 0.001" pos="0.278085 -0.631513 0.549554" quat="0.825782 -0.411421 -0.382883 -0.0470817" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0608701 0.0198926 0.001" pos="0.129153 -0.413333 0.546961" quat="0.721234 -0.288106 -0.170032 0.606552" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.097501 0.0422513 0.001" pos="0.221423 -0.593752 0.563493" quat="0.870345 0.380707 0.080453 -0.301808" material="leaf"/>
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
    <body name="avocado" pos="0.0456821 -0.38117 0.59527" quat="0.999953 0.00929952 0.00260004 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223301 0.0223301 0.0301407" pos="0 0 -0.00363949" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0192404 0.0192404 0.028994" pos="0 0 0.00478618" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0317802 -0.0015101 -0.000202618 0.0485463" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0015101 -0.000202618 0.0485463 -0.00604038 -0.000810473 0.0653124" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00604038 -0.000810473 0.0653124 -0.0135909 -0.00182356 0.0820785" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0100695 -0.115814 0.577024" xyaxes="-0.991114 -0.133014 0 -0.00904401 0.0673887 0.997686" fovy="69.4"/>
  </worldbody>
</mujoco>
