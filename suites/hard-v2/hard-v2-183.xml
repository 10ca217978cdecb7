<mujoco model="hard-v2-183">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.298515" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 0.0370733 -0.612086 0.4575" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0370733 -0.612086 0.4575 0.0749491 -0.648619 0.567826" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0749491 -0.648619 0.567826 0.101005 -0.698151 0.616998" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0749491 -0.648619 0.567826 0.0743926 -0.666947 0.647909" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0749491 -0.648619 0.567826 0.0799526 -0.702344 0.64887" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0370733 -0.612086 0.4575 -0.00757331 -0.707857 0.536701" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.00757331 -0.707857 0.536701 -0.0782381 -0.765545 0.58309" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.00757331 -0.707857 0.536701 -0.0654565 -0.791386 0.56367" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.00757331 -0.707857 0.536701 -0.0102099 -0.754815 0.617154" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0370733 -0.612086 0.4575 0.0690939 -0.641582 0.579827" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0690939 -0.641582 0.579827 0.0978251 -0.641021 0.676985" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0690939 -0.641582 0.579827 0.0523545 -0.652968 0.662214" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0690939 -0.641582 0.579827 0.119683 -0.679991 0.645048" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 0.0664977 -0.51894 0.492183" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0664977 -0.51894 0.492183 0.113569 -0.567033 0.620828" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.113569 -0.567033 0.620828 0.119512 -0.59653 0.705459" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.113569 -0.567033 0.620828 0.132774 -0.563985 0.72201" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.113569 -0.567033 0.620828 0.164794 -0.624002 0.680674" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0664977 -0.51894 0.492183 0.111318 -0.582646 0.605959" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.111318 -0.582646 0.605959 0.196053 -0.612006 0.668194" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.111318 -0.582646 0.605959 0.131618 -0.597798 0.707274" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.111318 -0.582646 0.605959 0.111471 -0.599509 0.700978" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 0.0348078 -0.448624 0.532336" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0348078 -0.448624 0.532336 0.115156 -0.381265 0.648243" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.115156 -0.381265 0.648243 0.183116 -0.376859 0.735338" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.115156 -0.381265 0.648243 0.162304 -0.36487 0.750562" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0348078 -0.448624 0.532336 0.0895826 -0.339405 0.659433" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0895826 -0.339405 0.659433 0.0766998 -0.282203 0.772865" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0895826 -0.339405 0.659433 0.192123 -0.286788 0.740298" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 -0.0432153 -0.457748 0.466146" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0432153 -0.457748 0.466146 -0.144179 -0.399222 0.528532" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.144179 -0.399222 0.528532 -0.228447 -0.36205 0.539356" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.144179 -0.399222 0.528532 -0.208082 -0.3318 0.537933" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.144179 -0.399222 0.528532 -0.207029 -0.380953 0.590633" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0432153 -0.457748 0.466146 -0.0862264 -0.354711 0.533085" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0862264 -0.354711 0.533085 -0.0783359 -0.295368 0.611785" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0862264 -0.354711 0.533085 -0.0900374 -0.289193 0.591689" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0432153 -0.457748 0.466146 -0.0826365 -0.342454 0.535308" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0826365 -0.342454 0.535308 -0.139126 -0.247305 0.543124" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0826365 -0.342454 0.535308 -0.159855 -0.273568 0.573429" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 -0.0665099 -0.547755 0.514446" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0665099 -0.547755 0.514446 -0.115354 -0.644244 0.624115" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.115354 -0.644244 0.624115 -0.127707 -0.723831 0.689854" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.115354 -0.644244 0.624115 -0.179479 -0.694715 0.676831" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.115354 -0.644244 0.624115 -0.10557 -0.706408 0.703012" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0665099 -0.547755 0.514446 -0.144331 -0.63179 0.638652" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.144331 -0.63179 0.638652 -0.180458 -0.652852 0.753977" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.144331 -0.63179 0.638652 -0.207246 -0.707511 0.691169" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.144331 -0.63179 0.638652 -0.233123 -0.682784 0.709763" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="-0.0665099 -0.547755 0.514446 -0.131872 -0.635129 0.611075" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="-0.131872 -0.635129 0.611075 -0.139584 -0.67569 0.690591" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="-0.131872 -0.635129 0.611075 -0.19641 -0.69097 0.646694" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="-0.131872 -0.635129 0.611075 -0.18527 -0.71887 0.663426" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="0.0780835 -0.362334 0.632751 0.0297384 -0.34257 0.636603" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0916007 0.0401563 0.001" pos="-0.116393 -0.337013 0.672675" quat="0.494131 -0.35586 -0.497308 -0.617966" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115089 0.0494864 0.001" pos="-0.25829 -0.790995 0.649353" quat="0.51598 0.316355 -0.0921467 -0.790691" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0637159 0.0252752 0.001" pos="-0.032312 -0.735105 0.700571" quat="0.896732 -0.401501 0.0902188 -0.16288" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106948 0.0345149 0.001" pos="-0.293837 -0.332314 0.451232" quat="0.0542532 0.381379 0.124549 -0.914382" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0993329 0.0405234 0.001" pos="0.237236 -0.337457 0.646558" quat="0.968007 -0.0342373 0.230508 -0.0930426" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.115997 0.0446319 0.001" pos="-0.199449 -0.218599 0.432492" quat="0.230279 -0.455851 0.15395 0.845855" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109974 0.0483221 0.001" pos="0.0239326 -0.208791 0.681333" quat="0.505416 0.0614232 0.305479 0.804652" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104669 0.0424395 0.001" pos="0.197148 -0.580239 0.783565" quat="0.661957 0.257656 -0.564617 0.420277" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0660013 0.0259634 0.001" pos="-0.147814 -0.762147 0.541752" quat="0.0541474 -0.259989 0.118589 0.956771" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.108599 0.0432196 0.001" pos="0.154589 -0.480858 0.771487" quat="0.727777 -0.0446844 -0.265035 -0.630952" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103644 0.03145 0.001" pos="-0.231996 -0.756893 0.622412" quat="0.542581 0.196102 0.133495 -0.80581" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0978276 0.0348016 0.001" pos="0.000743227 -0.653662 0.727814" quat="0.001511 -0.288306 0.188489 -0.938802" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0470857 0.0204893 0.001" pos="-0.204057 -0.713905 0.722392" quat="0.173277 0.564511 -0.171245 0.788655" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0519278 0.0164157 0.001" pos="0.166471 -0.715577 0.613049" quat="0.917237 -0.0906136 0.286461 -0.261542" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0927268 0.0357468 0.001" pos="0.152637 -0.456807 0.805872" quat="0.669869 -0.0800307 -0.302802 -0.673188" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0549288 0.0226431 0.001" pos="0.150433 -0.650314 0.66883" quat="0.845955 -0.251782 0.0828464 -0.462713" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0601362 0.0186157 0.001" pos="-0.145643 -0.702679 0.756999" quat="0.34724 0.505399 -0.286468 0.736161" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.121067 0.0469361 0.001" pos="0.0400632 -0.375478 0.864908" quat="0.603643 0.0314265 -0.588274 -0.53718" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.076526 0.0324755 0.001" pos="0.134646 -0.688693 0.714533" quat="0.71785 -0.0505436 -0.0155398 -0.694187" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0502756 0.019563 0.001" pos="0.247009 -0.286575 0.704966" quat="0.941195 -0.18594 0.276412 0.0563427" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121733 0.05 0.001" pos="-0.10557 -0.168045 0.619148" quat="0.78291 0.164237 -0.127479 0.586368" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0956573 0.0317397 0.001" pos="0.0440122 -0.718996 0.703238" quat="0.411088 -0.239309 -0.396256 -0.785315" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0607721 0.0220319 0.001" pos="-0.0173464 -0.821468 0.586283" quat="0.62948 -0.233503 0.440872 -0.595704" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0507019 0.0191668 0.001" pos="0.0164338 -0.272804 0.754605" quat="0.1472 0.0434737 0.166368 0.974045" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0729658 0.0221581 0.001" pos="-0.118192 -0.311026 0.672118" quat="0.198786 -0.548138 -0.0672233 -0.809636" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0650816 0.028565 0.001" pos="-0.253641 -0.730674 0.653977" quat="0.331355 0.40555 -0.198694 -0.828405" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0597446 0.0188585 0.001" pos="-0.187682 -0.23583 0.48747" quat="0.13994 -0.394474 0.124535 0.89961" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0545632 0.0235393 0.001" pos="-0.0192365 -0.265239 0.59774" quat="0.961792 0.0648756 0.0758815 0.254932" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0803538 0.0263964 0.001" pos="-0.204344 -0.254006 0.591697" quat="0.0990641 0.274297 -0.0253577 0.956193" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0776388 0.0254918 0.001" pos="0.052951 -0.670652 0.710778" quat="0.423843 0.0671526 -0.261755 -0.864484" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0939511 0.028642 0.001" pos="0.12002 -0.459176 0.748894" quat="0.632941 0.202133 0.04334 0.74609" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0642538 0.0283692 0.001" pos="0.105151 -0.532991 0.748465" quat="0.451818 0.455123 0.105892 0.759941" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.1214 0.0493504 0.001" pos="0.101433 -0.723491 0.688984" quat="0.883136 -0.359609 -0.30116 0.00738877" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0645229 0.0277983 0.001" pos="-0.0138214 -0.697064 0.661789" quat="0.253126 0.140877 -0.45738 -0.840764" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.119076 0.0398793 0.001" pos="0.29078 -0.25722 0.656645" quat="0.938595 -0.0212 0.318048 0.132042" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0760587 0.0270219 0.001" pos="-0.184704 -0.337771 0.610525" quat="0.240835 -0.290206 -0.213512 -0.901217" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0551859 0.0174338 0.001" pos="-0.129464 -0.313266 0.652868" quat="0.20196 -0.314663 -0.262139 -0.889653" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110106 0.0337332 0.001" pos="-0.3444 -0.657078 0.658694" quat="0.141063 -0.188065 0.171354 0.95675" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0899989 0.027387 0.001" pos="0.192549 -0.478441 0.73359" quat="0.837063 0.289776 0.0916138 0.454931" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0915596 0.0347513 0.001" pos="-0.291585 -0.376198 0.45469" quat="0.124446 0.433884 0.101284 -0.886566" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0703551 0.0234522 0.001" pos="0.1212 -0.675326 0.666581" quat="0.666584 -0.229314 0.16137 -0.690681" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.109711 0.0352961 0.001" pos="0.230822 -0.215229 0.653472" quat="0.865571 -0.0354343 0.298951 0.400199" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0583574 0.0231009 0.001" pos="-0.124915 -0.322441 0.656731" quat="-0.0734269 -0.427794 0.460873 -0.774078" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0404886 0.015 0.001" pos="-0.16222 -0.703349 0.753669" quat="0.773183 -0.191016 0.0287734 -0.604047" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.061352 0.0250807 0.001" pos="0.191078 -0.646235 0.614747" quat="0.863368 0.223793 0.232587 -0.387834" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0582407 0.024332 0.001" pos="-0.109055 -0.63622 0.756203" quat="0.937786 0.145372 -0.294483 0.112713" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0824478 0.033463 0.001" pos="-0.0926935 -0.847189 0.531891" quat="0.553097 0.346286 0.000557824 -0.75774" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.115051 0.0365327 0.001" pos="-0.205782 -0.36988 0.611418" quat="0.207102 -0.252673 -0.0720189 -0.942379" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121478 0.0398354 0.001" pos="0.206947 -0.697274 0.580992" quat="0.752445 -0.396433 0.485274 -0.202919" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107474 0.0347924 0.001" pos="0.170596 -0.739001 0.68719" quat="0.891175 -0.0538201 -0.0195715 -0.450031" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.112737 0.0431301 0.001" pos="0.045643 -0.779545 0.67264" quat="0.639444 0.250998 -0.331775 -0.646557" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0908034 0.0341851 0.001" pos="-0.291851 -0.440284 0.568737" quat="0.27071 0.160837 -0.17229 -0.933361" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.081142 0.0269734 0.001" pos="0.164586 -0.686403 0.626421" quat="0.934946 -0.305771 -0.045743 -0.174035" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0426138 0.0168563 0.001" pos="-0.0719974 -0.808623 0.550564" quat="0.666903 0.147564 0.180405 -0.707757" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0652403 0.0285639 0.001" pos="0.0191185 -0.250066 0.726897" quat="0.289088 -0.178996 -0.332932 0.879514" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.088128 0.0271219 0.001" pos="-0.0763185 -0.796628 0.662514" quat="0.742544 -0.300748 0.432129 -0.414059" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.116998 0.0461702 0.001" pos="-0.218845 -0.212168 0.472564" quat="0.396933 -0.344957 0.258272 0.810398" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114875 0.0428822 0.001" pos="-0.292662 -0.673532 0.697637" quat="0.109702 0.0510084 -0.0377521 -0.991937" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0716757 0.0310053 0.001" pos="0.0888982 -0.749735 0.63758" quat="0.760865 -0.065527 0.0453691 -0.643997" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.103055 0.038049 0.001" pos="-0.167738 -0.805487 0.647596" quat="0.781514 0.103302 -0.0854306 -0.609316" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0946953 0.0361793 0.001" pos="0.0435832 -0.190183 0.730318" quat="0.475257 -0.337775 -0.297632 0.755946" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.111998 0.0404838 0.001" pos="0.00196418 -0.221 0.548919" quat="0.908983 -0.180111 0.0518273 0.372321" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0584376 0.0254782 0.001" pos="-0.106128 -0.230888 0.590267" quat="0.557192 -0.0177206 0.237634 0.795458" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104295 0.0465654 0.001" pos="-0.249724 -0.640071 0.819905" quat="0.360503 0.54814 -0.158663 0.737839" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.112937 0.0355855 0.001" pos="-0.186976 -0.228228 0.619372" quat="0.273994 0.0185625 -0.0431527 0.960583" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106851 0.0449389 0.001" pos="-0.117288 -0.79311 0.596181" quat="0.703609 0.164412 0.238438 -0.648884" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.095233 0.0392422 0.001" pos="-0.275913 -0.614585 0.781591" quat="0.49755 0.20141 -0.378117 0.754258" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0563338 0.018114 0.001" pos="-0.277311 -0.632373 0.70994" quat="0.314137 0.113204 0.131574 0.933376" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0441368 0.015 0.001" pos="-0.233801 -0.705261 0.694357" quat="0.0537519 0.294594 0.221259 0.9281" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121906 0.05 0.001" pos="0.120528 -0.551204 0.717597" quat="0.845647 0.1621 -0.193159 0.47042" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0744648 0.0274477 0.001" pos="0.13249 -0.450115 0.739787" quat="0.63244 -0.172938 -0.278691 -0.701743" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119184 0.0380221 0.001" pos="-0.00119478 -0.906335 0.572815" quat="0.786972 -0.332177 0.159751 -0.494786" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0463247 0.0153598 0.001" pos="-0.127689 -0.679516 0.723838" quat="0.271177 0.622266 -0.141277 0.720617" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0807831 0.0341678 0.001" pos="-0.169997 -0.56863 0.794795" quat="0.676066 0.296262 -0.067155 0.671308" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0874098 0.0264053 0.001" pos="-0.26938 -0.413952 0.592783" quat="0.139608 -0.329276 0.147885 -0.922072" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.124437 0.0394205 0.001" pos="-0.117606 -0.172182 0.5627" quat="0.600372 0.00808432 0.281166 0.748621" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0722788 0.0299982 0.001" pos="0.180632 -0.722143 0.590511" quat="0.969153 0.130021 0.13511 -0.159942" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.121882 0.05 0.001" pos="-0.311367 -0.356155 0.459675" quat="0.146087 0.262181 0.297107 -0.906448" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0613631 0.0190124 0.001" pos="-0.157646 -0.685278 0.713397" quat="0.536303 -0.468845 -0.477426 -0.51442" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0965554 0.0300601 0.001" pos="-0.154673 -0.782947 0.753308" quat="0.759867 -0.39379 -0.107846 -0.505866" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0711606 0.0308974 0.001" pos="0.124914 -0.684849 0.696014" quat="0.958212 -0.0538381 -0.193242 -0.203934" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0453245 0.0161844 0.001" pos="-0.216193 -0.652269 0.674847" quat="0.351715 0.201523 -0.491155 0.771007" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0979347 0.0337314 0.001" pos="0.00174175 -0.63919 0.734155" quat="-0.0461702 0.278875 0.185261 0.941157" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0857975 0.0353354 0.001" pos="-0.0231548 -0.690649 0.693804" quat="0.444002 0.488518 -0.0305827 0.750518" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0922675 0.0405856 0.001" pos="-0.169146 -0.795652 0.648847" quat="0.596557 -0.415563 0.511065 -0.45852" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0706814 0.0214642 0.001" pos="-0.235805 -0.311058 0.476998" quat="0.575323 -0.219543 0.344767 0.708478" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0785642 0.0306041 0.001" pos="0.0605856 -0.769012 0.580215" quat="0.560336 0.0857453 0.0999548 -0.817729" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0532675 0.0173068 0.001" pos="0.0347402 -0.320182 0.811042" quat="0.286047 -0.332956 0.0655537 -0.896114" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109026 0.0361531 0.001" pos="-0.0457917 -0.669707 0.67653" quat="0.0421974 -0.116858 -0.238414 -0.963183" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0539134 0.0227663 0.001" pos="-0.0643499 -0.798443 0.64203" quat="0.760398 -0.150201 -0.481593 -0.409026" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0549023 0.0174077 0.001" pos="-0.224729 -0.300473 0.519508" quat="0.647854 -0.141226 0.0389442 0.747545" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0439689 0.0156595 0.001" pos="0.152241 -0.402794 0.773617" quat="0.218956 -0.502655 0.0662945 -0.833668" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0691919 0.0294213 0.001" pos="-0.194355 -0.692143 0.730958" quat="0.0365309 0.603137 0.0044634 0.796788" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.121187 0.05 0.001" pos="0.189846 -0.764134 0.570136" quat="0.765727 0.451858 0.0344352 -0.4564" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0998911 0.0442977 0.001" pos="0.00994708 -0.702574 0.66876" quat="0.0942927 -0.398522 0.140247 -0.901454" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0638521 0.021904 0.001" pos="-0.205272 -0.288896 0.475463" quat="0.543609 -0.430023 0.163165 0.702102" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.08073 0.032179 0.001" pos="-0.210523 -0.250049 0.588997" quat="0.133089 0.233823 -0.203059 0.941478" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0767998 0.0235974 0.001" pos="-0.0920279 -0.612893 0.727297" quat="0.810355 0.297498 -0.265116 0.429573" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.078862 0.0285088 0.001" pos="0.0745953 -0.726643 0.700934" quat="0.575343 -0.242456 0.0276136 -0.780662" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104272 0.0397797 0.001" pos="-0.244882 -0.749217 0.556734" quat="0.354222 0.394809 0.102648 -0.841497" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0511051 0.0224342 0.001" pos="-0.204927 -0.736991 0.7076" quat="0.763129 -0.00398108 -0.112597 -0.636349" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0828027 0.0259282 0.001" pos="0.0696657 -0.549804 0.665763" quat="0.645653 -0.0531678 -0.30212 0.699306" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.110094 0.0330289 0.001" pos="0.0136588 -0.87001 0.579017" quat="0.609614 0.472281 -0.242343 -0.58872" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0425223 0.015 0.001" pos="-0.194699 -0.711979 0.700215" quat="0.237725 -0.677027 0.025334 -0.696045" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0617941 0.0213241 0.001" pos="0.0214578 -0.614914 0.652562" quat="0.372056 -0.12542 -0.730304 0.559017" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0690256 0.0256953 0.001" pos="-0.132829 -0.26116 0.554804" quat="0.44616 0.037477 0.278519 0.849684" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.064433 0.0210633 0.001" pos="0.12083 -0.638635 0.743718" quat="0.638847 -0.143467 -0.0771275 -0.751893" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.072796 0.0298199 0.001" pos="0.0443377 -0.63606 0.701657" quat="0.276965 -0.0438985 -0.118122 -0.952581" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.11434 0.0464858 0.001" pos="-0.306672 -0.666367 0.589112" quat="0.069533 -0.220947 -0.0459397 0.971719" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115451 0.0379883 0.001" pos="0.102938 -0.448107 0.792147" quat="0.434594 -0.367626 -0.217624 -0.792855" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.10065 0.040418 0.001" pos="0.152886 -0.7829 0.604033" quat="0.799675 0.0637829 0.176245 -0.570428" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0403258 0.015 0.001" pos="0.0639442 -0.69898 0.634889" quat="0.254693 -0.429288 0.387074 -0.775253" material="leaf"/>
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
    <body name="avocado" pos="0.0268294 -0.349497 0.54354" quat="0.999891 0.0022177 -0.0145898 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199602 0.0199602 0.0269502" pos="0 0 -0.00509008" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158879 0.0158879 0.0253465" pos="0 0 0.0066938" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0300403 0.000624719 0.000815481 0.0509958" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000624719 0.000815481 0.0509958 0.00249888 0.00326192 0.0719513" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00249888 0.00326192 0.0719513 0.00562248 0.00733933 0.0929068" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00920928 0.0299845 0.565206" xyaxes="-0.991217 -0.132249 0 0.0039796 -0.0298274 0.999547" fovy="69.4"/>
  </worldbody>
</mujoco>
