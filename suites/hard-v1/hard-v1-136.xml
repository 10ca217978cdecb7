<mujoco model="hard-v1-136">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.260665" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.260665 0.0782335 -0.404685 0.480161" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0782335 -0.404685 0.480161 0.0907739 -0.265359 0.570348" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="0.0782335 -0.404685 0.480161 0.11392 -0.268897 0.584552" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.0069282" fromto="0.0782335 -0.404685 0.480161 0.0701539 -0.308346 0.604795" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0701539 -0.308346 0.604795 0.0999292 -0.286519 0.675162" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0701539 -0.308346 0.604795 0.0914606 -0.275837 0.63593" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0701539 -0.308346 0.604795 0.081329 -0.27228 0.621976" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.260665 -0.0554444 -0.51554 0.458929" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0554444 -0.51554 0.458929 -0.116513 -0.571016 0.557736" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.116513 -0.571016 0.557736 -0.163131 -0.562751 0.641467" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.116513 -0.571016 0.557736 -0.182963 -0.557786 0.614092" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0554444 -0.51554 0.458929 -0.144514 -0.460941 0.540776" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.144514 -0.460941 0.540776 -0.17214 -0.421841 0.613738" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.144514 -0.460941 0.540776 -0.209898 -0.387795 0.567573" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.260665 0.0685214 -0.608007 0.454613" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0685214 -0.608007 0.454613 0.190358 -0.643623 0.544789" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.190358 -0.643623 0.544789 0.276709 -0.635042 0.586496" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.190358 -0.643623 0.544789 0.238915 -0.679839 0.635477" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.190358 -0.643623 0.544789 0.245298 -0.658491 0.653019" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0685214 -0.608007 0.454613 0.132173 -0.598644 0.606444" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.132173 -0.598644 0.606444 0.148363 -0.627316 0.72546" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.132173 -0.598644 0.606444 0.187135 -0.626036 0.693093" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0685214 -0.608007 0.454613 0.179259 -0.681495 0.503399" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.179259 -0.681495 0.503399 0.26446 -0.699266 0.541048" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.179259 -0.681495 0.503399 0.277404 -0.691691 0.535634" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="0.01 -0.5 0.260665 0.0122028 -0.3332 0.629675" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0805592 0.0248862 0.001" pos="-0.203031 -0.344058 0.572948" quat="0.562116 0.01198 0.291642 0.773839" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.113172 0.0365848 0.001" pos="-0.317507 -0.432311 0.541655" quat="0.047281 0.118677 -0.525976 -0.84085" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0584462 0.0208995 0.001" pos="0.159472 -0.253244 0.571807" quat="0.961998 -0.219882 -0.0872097 0.136406" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0532157 0.0209629 0.001" pos="0.28419 -0.637798 0.518412" quat="0.906877 0.168936 0.381225 -0.060841" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0641494 0.0285491 0.001" pos="-0.107854 -0.538431 0.688266" quat="0.742148 0.517109 -0.21811 0.366391" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0881357 0.0276559 0.001" pos="-0.253831 -0.520818 0.615929" quat="0.240553 0.0492307 0.659983 0.710023" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.112227 0.0483838 0.001" pos="0.358133 -0.695409 0.598005" quat="0.868521 0.473067 0.0817889 -0.123242" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.099528 0.0424566 0.001" pos="0.174979 -0.282187 0.63106" quat="0.889101 0.293089 -0.324918 0.134262" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.105355 0.0450454 0.001" pos="0.322639 -0.602109 0.530807" quat="0.828689 0.357748 0.181009 0.390547" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0787314 0.0324832 0.001" pos="0.0869619 -0.262014 0.712801" quat="0.681186 0.267889 -0.590561 0.339792" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0766135 0.0314746 0.001" pos="0.223744 -0.679167 0.603764" quat="0.728391 0.273454 -0.567345 0.269794" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0684686 0.0263605 0.001" pos="0.285592 -0.699546 0.624757" quat="0.815673 0.0542615 -0.378028 -0.434545" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0879722 0.0346914 0.001" pos="-0.154314 -0.497424 0.687219" quat="0.744412 -0.219224 -0.586984 0.230742" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119468 0.05 0.001" pos="-0.204955 -0.51417 0.705825" quat="0.574334 -0.219362 -0.321048 -0.720381" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0989333 0.0439442 0.001" pos="0.158415 -0.275774 0.655087" quat="0.894009 -0.0377997 -0.445895 -0.0222933" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0565469 0.0226787 0.001" pos="0.090777 -0.237318 0.564153" quat="0.754028 -0.156456 0.373525 0.517148" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0858443 0.02665 0.001" pos="0.163984 -0.215859 0.64675" quat="0.905241 0.0985513 0.166566 0.378261" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.116342 0.05 0.001" pos="0.319988 -0.746879 0.624945" quat="0.842656 0.0153124 -0.20882 -0.496075" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0712417 0.0215115 0.001" pos="0.176355 -0.251202 0.534458" quat="0.94011 0.118898 0.225608 0.22618" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0468329 0.0189756 0.001" pos="0.10845 -0.276404 0.645683" quat="0.119774 -0.664392 -0.0414177 -0.736561" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.108547 0.0381878 0.001" pos="-0.271402 -0.571312 0.590449" quat="0.00572611 0.129264 -0.162879 -0.978125" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120939 0.0458936 0.001" pos="0.185088 -0.589594 0.707182" quat="0.571573 0.21219 -0.44591 0.65532" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104895 0.0394573 0.001" pos="-0.31285 -0.431287 0.573832" quat="0.110791 -0.0719192 0.198047 -0.971252" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0602598 0.0237403 0.001" pos="0.295833 -0.610439 0.632415" quat="0.905788 -0.278324 -0.0792223 0.309527" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0990033 0.0432033 0.001" pos="-0.211604 -0.4596 0.638812" quat="0.465349 0.266185 0.437851 0.721722" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.12331 0.0422347 0.001" pos="0.329236 -0.766869 0.634621" quat="0.852931 0.275589 -0.0637808 -0.438738" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0552869 0.02456 0.001" pos="-0.212023 -0.60297 0.61678" quat="0.274912 -0.101094 0.50381 -0.812637" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120488 0.05 0.001" pos="0.366054 -0.660508 0.602773" quat="0.976696 0.190302 0.091145 0.0392795" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0581672 0.0245742 0.001" pos="0.276605 -0.76645 0.567359" quat="0.638931 -0.418041 0.132156 -0.632095" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114378 0.0380616 0.001" pos="0.275981 -0.637668 0.733171" quat="0.982436 -0.174674 -0.0397 -0.0522762" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.078404 0.0246033 0.001" pos="-0.254353 -0.524562 0.563854" quat="0.14893 -0.309293 -0.126918 0.930618" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111476 0.0405251 0.001" pos="0.205668 -0.268813 0.501401" quat="0.833598 0.474442 0.258608 0.114637" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0566644 0.0206979 0.001" pos="0.074184 -0.225766 0.649318" quat="0.613661 -0.187559 -0.276718 0.71531" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0420932 0.015 0.001" pos="0.225792 -0.735225 0.639927" quat="0.617931 -0.0568889 0.00912604 -0.784119" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101524 0.0380662 0.001" pos="-0.193499 -0.293542 0.503995" quat="0.666167 -0.337968 0.0663041 0.661516" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0522084 0.0224748 0.001" pos="-0.230403 -0.359749 0.511981" quat="0.305541 -0.478991 0.0313563 0.822331" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0632001 0.0192483 0.001" pos="0.153933 -0.557621 0.705954" quat="0.675973 0.0495659 -0.481312 0.555826" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.10771 0.0421187 0.001" pos="0.33399 -0.759108 0.459547" quat="0.884794 -0.0211755 0.381703 -0.266447" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0550083 0.0245141 0.001" pos="-0.24862 -0.415773 0.523791" quat="-0.053411 0.252921 -0.291749 -0.920902" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0765988 0.0291499 0.001" pos="0.0686753 -0.233554 0.51496" quat="0.468276 -0.301834 -0.0798903 0.826578" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.059916 0.0218985 0.001" pos="-0.233261 -0.392779 0.586245" quat="0.251133 -0.0922343 0.166591 0.949038" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0494415 0.0188132 0.001" pos="0.242841 -0.724694 0.475424" quat="0.863421 -0.114562 0.381715 -0.309312" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120514 0.0484965 0.001" pos="0.131592 -0.215327 0.457461" quat="0.761069 -0.295628 0.183249 0.547538" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0571175 0.0249724 0.001" pos="0.150333 -0.246452 0.647283" quat="0.929031 -0.134891 0.078353 0.33551" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0781218 0.026334 0.001" pos="0.17721 -0.230805 0.5678" quat="0.980367 0.0546143 0.0244249 0.187885" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0542746 0.0175913 0.001" pos="0.0552058 -0.321871 0.7074" quat="0.38029 -0.297115 -0.321432 -0.814729" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.123127 0.0433734 0.001" pos="0.304288 -0.70957 0.416747" quat="0.896386 0.162839 0.382313 -0.154309" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101355 0.0400338 0.001" pos="0.0443971 -0.361439 0.734582" quat="0.398549 -0.381421 -0.103301 -0.827651" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0760576 0.0257397 0.001" pos="0.180267 -0.702285 0.687832" quat="0.795465 -0.261353 0.18907 -0.513013" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0538327 0.0187764 0.001" pos="-0.20802 -0.384168 0.501383" quat="0.372722 -0.430908 0.1474 0.808498" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0594054 0.0266972 0.001" pos="0.262078 -0.684757 0.463742" quat="0.918743 0.0581423 0.39055 -0.00111234" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0523986 0.0179872 0.001" pos="0.15756 -0.318495 0.673343" quat="0.962634 -0.139779 0.0018642 -0.231934" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104474 0.046245 0.001" pos="0.233815 -0.773963 0.672826" quat="0.641269 0.23197 -0.39269 -0.617056" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0988037 0.0369953 0.001" pos="0.264641 -0.791999 0.593386" quat="0.658017 -0.368306 -0.0277308 -0.656198" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110555 0.0396961 0.001" pos="0.236756 -0.259323 0.608713" quat="0.951333 0.290064 -0.0813592 0.0648841" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0413268 0.0168817 0.001" pos="0.293711 -0.584819 0.575726" quat="0.836337 -0.067356 0.039958 0.542594" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0633287 0.0265481 0.001" pos="0.300362 -0.64332 0.510544" quat="0.849854 -0.348686 0.00738862 0.39511" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0841792 0.0282413 0.001" pos="0.0380363 -0.240136 0.64047" quat="0.0210923 0.344314 0.385907 0.855616" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0425427 0.0175993 0.001" pos="0.16104 -0.296294 0.582366" quat="0.963173 0.210852 -0.162851 0.0363029" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0535818 0.0196985 0.001" pos="0.297394 -0.645684 0.565065" quat="0.856892 0.155608 -0.127635 0.474585" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119537 0.0478765 0.001" pos="0.182355 -0.614829 0.733216" quat="0.261756 0.493719 0.015819 0.829141" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0662748 0.0266897 0.001" pos="0.0694904 -0.214548 0.670138" quat="0.591217 0.0719464 -0.0177661 0.803101" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0704854 0.0302311 0.001" pos="0.193473 -0.270392 0.615806" quat="0.951274 -0.245719 -0.177926 -0.0551518" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106879 0.0338097 0.001" pos="0.200989 -0.307321 0.613813" quat="0.949929 -0.305537 0.0651343 -0.00628308" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108976 0.0418158 0.001" pos="0.326137 -0.585922 0.540997" quat="0.643545 -0.595655 -0.362612 0.315527" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.059946 0.0257179 0.001" pos="0.13041 -0.699992 0.729032" quat="0.602957 0.129116 -0.202441 -0.760782" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0894892 0.0311272 0.001" pos="-0.221014 -0.608363 0.53044" quat="0.184215 0.23469 -0.0912882 -0.95008" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107446 0.040867 0.001" pos="0.0138695 -0.215999 0.631291" quat="0.16406 0.254034 0.257635 0.917701" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113378 0.0392011 0.001" pos="0.151041 -0.273233 0.442993" quat="0.674694 -0.558718 -0.0121364 0.482157" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0714085 0.0242182 0.001" pos="0.0894935 -0.679002 0.657187" quat="0.458523 0.109189 -0.3393 -0.81407" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0440353 0.0194448 0.001" pos="-0.176696 -0.617622 0.637953" quat="0.512796 -0.220506 0.151284 -0.8158" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0735949 0.0262713 0.001" pos="0.241118 -0.690948 0.666236" quat="0.895622 0.0502415 0.145829 -0.417218" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115061 0.034704 0.001" pos="-0.0195577 -0.196559 0.567293" quat="0.252725 -0.109436 -0.34249 0.898251" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.119173 0.0474465 0.001" pos="-0.244919 -0.61054 0.511373" quat="0.0921794 0.272652 -0.274829 -0.917405" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0487527 0.0174257 0.001" pos="0.101108 -0.222798 0.673519" quat="0.713564 -0.00858782 0.00963392 0.700471" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.070027 0.0253091 0.001" pos="-0.180163 -0.317445 0.60032" quat="0.777368 0.236613 -0.0796624 0.57738" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118975 0.05 0.001" pos="-0.20551 -0.324105 0.45928" quat="0.559517 -0.348638 0.213109 0.721094" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0964091 0.03213 0.001" pos="-0.278814 -0.396144 0.594444" quat="0.0471385 -0.137944 -0.556541 0.817931" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0914776 0.0370232 0.001" pos="0.312525 -0.623311 0.583161" quat="0.972626 -0.150143 -0.0107119 0.177032" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0918351 0.0377398 0.001" pos="0.307003 -0.542088 0.558904" quat="0.827328 -0.170234 0.00410193 0.535288" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121043 0.0493169 0.001" pos="0.296771 -0.651914 0.719989" quat="0.657956 -0.375269 -0.522095 -0.392026" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0695228 0.03097 0.001" pos="0.251496 -0.648095 0.647698" quat="0.959856 0.137647 0.154859 -0.189072" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104538 0.0386533 0.001" pos="0.113064 -0.614879 0.780793" quat="0.0946365 0.458344 -0.110597 0.876774" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0939382 0.0411445 0.001" pos="0.194086 -0.234064 0.585003" quat="0.946757 0.278979 -0.0242364 0.158857" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0791237 0.0305404 0.001" pos="0.0406355 -0.220961 0.567837" quat="0.353772 0.0868956 0.286664 0.886069" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0634167 0.0241751 0.001" pos="0.0480433 -0.219566 0.614839" quat="0.528195 -0.0402297 0.0311231 0.847599" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0442781 0.0182262 0.001" pos="0.0897339 -0.223234 0.609173" quat="0.696265 0.0597155 0.370509 0.61186" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0650065 0.0206496 0.001" pos="0.193634 -0.741091 0.624893" quat="0.522256 -0.184841 0.0977576 -0.826756" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0713392 0.0282895 0.001" pos="0.145224 -0.696442 0.697553" quat="0.547874 -0.193078 0.00904249 -0.813925" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120499 0.05 0.001" pos="0.245889 -0.596544 0.691538" quat="0.737049 0.120748 -0.58719 0.312068" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0426533 0.0158321 0.001" pos="0.27781 -0.705645 0.646432" quat="0.863136 -0.192244 0.163596 -0.43735" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0427363 0.015 0.001" pos="0.147523 -0.6671 0.680583" quat="0.5422 0.184582 -0.514833 -0.637883" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0950516 0.0425614 0.001" pos="0.0757536 -0.180066 0.502445" quat="0.635189 -0.168205 0.302893 0.690288" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0674979 0.0257842 0.001" pos="0.317851 -0.571 0.555157" quat="0.824836 0.267875 0.345183 0.3588" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0690442 0.0219156 0.001" pos="-0.187788 -0.638624 0.627278" quat="0.495417 0.143484 -0.369864 -0.772771" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0941006 0.0308951 0.001" pos="-0.209461 -0.652841 0.582362" quat="0.447432 -0.00495179 -0.00314516 -0.894299" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0881473 0.0319498 0.001" pos="0.18168 -0.311431 0.54827" quat="0.865058 0.472473 -0.0442265 0.162751" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117134 0.045548 0.001" pos="0.0721735 -0.163588 0.655413" quat="0.595221 -0.286188 -0.355978 0.661127" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11502 0.0360455 0.001" pos="0.138865 -0.172255 0.49338" quat="0.713372 0.41957 0.527595 0.191588" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0574488 0.0178225 0.001" pos="0.305402 -0.754901 0.51769" quat="0.725378 0.428946 -0.143752 -0.518814" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0772927 0.0289173 0.001" pos="0.28329 -0.566181 0.640702" quat="0.588725 0.486614 -0.00448484 0.645438" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.122115 0.05 0.001" pos="0.169028 -0.789882 0.619856" quat="0.567986 0.0130009 -0.173374 -0.804465" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0645694 0.0246182 0.001" pos="0.21309 -0.586441 0.677974" quat="0.980205 0.031824 -0.103308 0.165871" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0806788 0.0244126 0.001" pos="0.145169 -0.23557 0.564536" quat="0.708766 -0.584582 0.0822682 0.386195" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0992205 0.041986 0.001" pos="0.250167 -0.583087 0.752404" quat="0.97243 0.00533705 -0.120196 0.199762" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121126 0.0443378 0.001" pos="-0.0172165 -0.196097 0.540065" quat="0.327277 -0.0130818 0.216582 0.91968" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106366 0.0438099 0.001" pos="0.354808 -0.65986 0.447741" quat="0.904136 -0.0377047 0.393759 0.161461" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0750303 0.023885 0.001" pos="0.29353 -0.696705 0.642738" quat="0.772082 -0.226917 -0.285481 -0.520479" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0495226 0.0169635 0.001" pos="0.146615 -0.662059 0.723322" quat="0.45353 -0.126327 -0.425097 -0.773075" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0704469 0.0292031 0.001" pos="0.297334 -0.621851 0.658405" quat="0.896187 -0.196707 -0.222111 0.329881" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0567739 0.0180121 0.001" pos="-0.232678 -0.592911 0.580932" quat="0.306052 0.064952 0.41935 -0.852208" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0539325 0.0197216 0.001" pos="-0.230582 -0.371335 0.631235" quat="-0.0220023 0.591169 0.230704 0.772536" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0653183 0.0236967 0.001" pos="-0.213705 -0.627183 0.638444" quat="0.546776 -0.0429816 -0.22609 -0.805029" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0599394 0.0248252 0.001" pos="-0.196244 -0.596738 0.542133" quat="0.278523 0.106234 0.413563 -0.860294" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0813502 0.02666 0.001" pos="-0.192516 -0.374231 0.643518" quat="0.625084 0.260128 -0.487461 0.551348" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.113941 0.0412554 0.001" pos="0.292587 -0.626501 0.626672" quat="0.917909 -0.362941 0.158375 0.0251652" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0994673 0.0389573 0.001" pos="0.0639764 -0.19196 0.544565" quat="0.525224 -0.392753 0.0640115 0.752188" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0716198 0.026477 0.001" pos="0.0129193 -0.285877 0.679121" quat="0.182836 0.293609 -0.246774 0.905244" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.042431 0.0176125 0.001" pos="-0.16982 -0.365607 0.602309" quat="0.719652 0.0479314 0.182764 0.668133" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0581307 0.0237719 0.001" pos="0.108495 -0.286258 0.629782" quat="0.793606 0.0426336 -0.606936 -0.000919798" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.108042 0.0403532 0.001" pos="0.351457 -0.715078 0.440195" quat="0.859563 0.249151 0.386661 -0.222642" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0688675 0.0260228 0.001" pos="0.171216 -0.236876 0.538268" quat="0.915073 0.157126 0.278344 0.24592" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.12122 0.0432474 0.001" pos="0.301229 -0.613374 0.628702" quat="0.982459 0.119813 0.14289 -0.000959304" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0655097 0.0286415 0.001" pos="0.227159 -0.758375 0.632418" quat="0.65227 0.113292 -0.131393 -0.737865" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0595908 0.0191281 0.001" pos="0.262928 -0.589128 0.647038" quat="0.770274 -0.324794 -0.336868 0.433251" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0407805 0.0169247 0.001" pos="0.152422 -0.278762 0.622854" quat="0.899167 0.197763 -0.390364 -0.00194593" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0799745 0.032753 0.001" pos="0.118423 -0.279675 0.460803" quat="0.581415 -0.588673 -0.0564784 0.558776" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0582875 0.0192482 0.001" pos="0.158695 -0.292791 0.626858" quat="0.955412 0.289462 -0.0105573 -0.0573447" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0497261 0.0156441 0.001" pos="-0.224996 -0.574569 0.62655" quat="0.114071 0.0953295 0.200978 -0.96825" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0498568 0.0168652 0.001" pos="0.131284 -0.681289 0.687016" quat="0.587738 -0.256117 0.281367 -0.714004" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.100454 0.03679 0.001" pos="0.0813274 -0.546673 0.762469" quat="0.417016 0.222204 -0.162291 0.866248" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0470281 0.0206395 0.001" pos="0.153591 -0.618215 0.744679" quat="-0.041 0.477416 0.205345 0.853362" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0923829 0.0376156 0.001" pos="-0.229861 -0.489626 0.608359" quat="0.383632 -0.0568389 0.0837829 0.91792" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0907625 -0.304364 0.3" quat="0.97335 0 0 -0.229326" material="board"/>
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
    <body name="avocado" pos="0.0192375 -0.344364 0.51238" quat="0.998334 0.00688571 -0.0572907 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190948 0.0190948 0.0175341" pos="0 0 -0.00683637" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0122158 0.0122158 0.0153802" pos="0 0 0.00899029" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223705 0.000713341 0.00142005 0.0539687" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000713341 0.00142005 0.0539687 0.00285336 0.00568022 0.0855668" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00285336 0.00568022 0.0855668 0.00642007 0.0127805 0.117165" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0228664 0.0458135 0.565419" xyaxes="-0.999957 0.00930006 0 -0.00125264 -0.134686 0.990888" fovy="69.4"/>
  </worldbody>
</mujoco>
