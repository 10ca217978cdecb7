<mujoco model="hard-v1-109">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.331988" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.331988 0.0418939 -0.433721 0.596382" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0418939 -0.433721 0.596382 0.134876 -0.33071 0.745423" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.134876 -0.33071 0.745423 0.142827 -0.30772 0.880486" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.134876 -0.33071 0.745423 0.128136 -0.278114 0.826493" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0418939 -0.433721 0.596382 0.0690789 -0.31999 0.719892" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0690789 -0.31999 0.719892 0.0492474 -0.286438 0.845785" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0690789 -0.31999 0.719892 0.132461 -0.278788 0.806548" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.331988 -0.0448445 -0.44248 0.459793" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0448445 -0.44248 0.459793 -0.0594234 -0.402242 0.555773" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0594234 -0.402242 0.555773 -0.105464 -0.363621 0.597947" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0594234 -0.402242 0.555773 -0.041333 -0.361626 0.615074" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0448445 -0.44248 0.459793 -0.116411 -0.436097 0.530289" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.116411 -0.436097 0.530289 -0.141072 -0.41026 0.582877" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.116411 -0.436097 0.530289 -0.156683 -0.393653 0.580166" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0448445 -0.44248 0.459793 -0.0594772 -0.425646 0.576793" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0594772 -0.425646 0.576793 -0.0438074 -0.395132 0.663056" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0594772 -0.425646 0.576793 -0.0998004 -0.427859 0.659984" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0594772 -0.425646 0.576793 -0.115635 -0.407961 0.642102" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.331988 -0.0928286 -0.576394 0.566395" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0928286 -0.576394 0.566395 -0.247741 -0.666168 0.663524" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.247741 -0.666168 0.663524 -0.353855 -0.661789 0.728681" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.247741 -0.666168 0.663524 -0.358972 -0.71833 0.665863" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0928286 -0.576394 0.566395 -0.148375 -0.560435 0.734831" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.148375 -0.560435 0.734831 -0.147718 -0.558524 0.84348" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.148375 -0.560435 0.734831 -0.222722 -0.593813 0.818858" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.331988 0.0355727 -0.666104 0.563115" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0355727 -0.666104 0.563115 0.0991142 -0.805512 0.660186" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0991142 -0.805512 0.660186 0.117702 -0.824669 0.685709" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0991142 -0.805512 0.660186 0.094514 -0.827611 0.678393" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0991142 -0.805512 0.660186 0.106961 -0.822875 0.701581" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0355727 -0.666104 0.563115 0.0343542 -0.832875 0.622099" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.331988 0.0651231 -0.527551 0.462048" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0651231 -0.527551 0.462048 0.0857173 -0.510344 0.553302" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0857173 -0.510344 0.553302 0.121972 -0.482385 0.598258" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0857173 -0.510344 0.553302 0.127997 -0.485055 0.584916" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0857173 -0.510344 0.553302 0.106551 -0.474068 0.604799" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0651231 -0.527551 0.462048 0.126491 -0.501527 0.522148" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.126491 -0.501527 0.522148 0.150354 -0.46459 0.558764" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.126491 -0.501527 0.522148 0.180423 -0.512221 0.564767" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0690789 -0.31999 0.719892 0.0267519 -0.356711 0.721411" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0569785 0.0239972 0.001" pos="0.212881 -0.450701 0.58328" quat="0.782136 0.337242 0.0600087 0.520509" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0594186 0.0258812 0.001" pos="0.177768 -0.373695 0.861775" quat="0.776237 0.387764 -0.389441 -0.30892" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0702919 0.0289981 0.001" pos="0.0961121 -0.880238 0.587207" quat="0.888307 0.270092 0.123784 -0.350198" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0701485 0.0244806 0.001" pos="0.0372042 -0.433789 0.616879" quat="0.348554 0.0676588 -0.265517 0.896344" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116548 0.0385106 0.001" pos="0.114995 -0.42987 0.900944" quat="0.630263 -0.0708858 -0.258096 -0.728787" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0680856 0.0206347 0.001" pos="0.178078 -0.453286 0.548446" quat="0.918895 -0.195875 0.207264 0.272592" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0627414 0.0211666 0.001" pos="0.021068 -0.82777 0.544177" quat="0.406408 0.496829 -0.00702341 -0.766775" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102094 0.0366234 0.001" pos="-0.319744 -0.540393 0.789169" quat="0.205094 -0.134316 -0.150226 0.957772" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0502396 0.021555 0.001" pos="-0.294971 -0.683681 0.754081" quat="0.612744 -0.339998 -0.492521 -0.51611" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0772085 0.0328361 0.001" pos="-0.187667 -0.592309 0.90413" quat="0.818684 -0.14085 -0.550221 -0.0847052" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0648441 0.0195321 0.001" pos="0.00355544 -0.221154 0.840756" quat="0.388268 0.251229 0.537406 0.705214" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117343 0.0409375 0.001" pos="-0.0832321 -0.88765 0.648324" quat="0.202086 -0.122113 0.094123 -0.967156" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0910688 0.0406395 0.001" pos="0.0376048 -0.336114 0.638524" quat="0.913789 0.246443 0.133689 0.293911" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0611628 0.0204604 0.001" pos="-0.234459 -0.610608 0.732766" quat="0.241953 0.268009 -0.0614669 -0.930512" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116101 0.0441699 0.001" pos="-0.150567 -0.263658 0.526109" quat="0.486388 -0.302345 0.0548582 0.817927" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102003 0.0388766 0.001" pos="-0.256078 -0.402817 0.562676" quat="-0.0374085 -0.0844846 -0.69304 0.714954" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0564936 0.0215688 0.001" pos="-0.395887 -0.738201 0.719431" quat="0.238273 -0.389096 -0.140362 -0.878709" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104378 0.0374782 0.001" pos="-0.0525787 -0.898043 0.572632" quat="0.115273 0.35015 -0.52754 -0.765381" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.102511 0.0425935 0.001" pos="0.170835 -0.909207 0.625482" quat="0.855642 0.0366179 0.268772 -0.440793" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0628317 0.0195148 0.001" pos="0.0848001 -0.247932 0.856219" quat="0.239105 0.402316 0.00824906 0.883687" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0889715 0.0348344 0.001" pos="-0.103848 -0.36013 0.6632" quat="0.77074 0.400056 -0.322608 0.376615" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0762347 0.0300074 0.001" pos="-0.0862016 -0.33846 0.693357" quat="0.643618 0.497051 0.0129019 0.581833" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0543481 0.0208249 0.001" pos="0.14774 -0.242858 0.861064" quat="0.738608 -0.000104231 -0.0431498 0.672753" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111396 0.039157 0.001" pos="0.173466 -0.419392 0.931147" quat="0.779565 -0.116113 -0.168926 -0.591828" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116778 0.0387472 0.001" pos="-0.173975 -0.518095 0.630483" quat="0.379722 -0.221569 0.339807 -0.831414" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.096616 0.032755 0.001" pos="0.227212 -0.372148 0.913802" quat="0.743965 0.569992 -0.318188 -0.142764" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0765163 0.0342103 0.001" pos="0.240586 -0.478749 0.56292" quat="0.989031 0.123982 -0.033014 -0.0731807" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0618613 0.0252212 0.001" pos="0.16726 -0.503105 0.563561" quat="0.933783 -0.357677 0.0104369 -0.00257964" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109104 0.0401942 0.001" pos="-0.0355994 -0.871299 0.537925" quat="0.303094 0.353965 -0.0719588 -0.881853" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.106838 0.0421404 0.001" pos="0.271671 -0.472709 0.550975" quat="0.995379 -0.0841657 0.0346972 -0.0305397" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.10067 0.0385008 0.001" pos="0.098088 -0.780158 0.510686" quat="0.857075 0.192556 0.25394 -0.404795" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0942799 0.037842 0.001" pos="-0.367345 -0.794288 0.592787" quat="0.327651 0.563487 -0.22657 -0.723735" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106815 0.0363452 0.001" pos="-0.265168 -0.545091 0.831452" quat="0.121505 0.0647946 -0.5917 0.79431" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.122831 0.038467 0.001" pos="0.167437 -0.746836 0.787502" quat="0.824726 0.0442064 -0.43112 0.363329" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.103089 0.042337 0.001" pos="-0.117077 -0.315278 0.691162" quat="0.651655 -0.0468327 -0.253835 0.713246" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0585709 0.019393 0.001" pos="-0.238144 -0.664864 0.807611" quat="0.568068 0.269227 -0.219099 -0.746198" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119722 0.0413762 0.001" pos="-0.201223 -0.50448 0.624125" quat="0.33354 0.162132 -0.370233 -0.851699" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0923847 0.0405063 0.001" pos="0.256325 -0.478287 0.502789" quat="0.944757 -0.140599 0.228067 0.188815" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.086767 0.0264698 0.001" pos="0.239735 -0.301817 0.853924" quat="0.805734 0.58266 -0.0291832 0.102216" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113592 0.0462032 0.001" pos="0.0149677 -0.90159 0.614304" quat="0.368937 0.220902 0.0746212 -0.899733" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0767033 0.0299415 0.001" pos="0.145569 -0.198789 0.770987" quat="0.768165 0.176164 0.288731 0.54362" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108184 0.0392345 0.001" pos="0.124567 -0.900967 0.573115" quat="0.929852 0.0393193 0.200897 -0.305728" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.10416 0.0384454 0.001" pos="0.0714977 -0.185816 0.829357" quat="0.436429 0.32752 0.219836 0.808661" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0778243 0.0319414 0.001" pos="-0.127097 -0.313828 0.554937" quat="0.757932 -0.188599 -0.0560809 0.621952" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119638 0.0437854 0.001" pos="-0.239345 -0.465243 0.857081" quat="0.343009 0.206091 0.196877 0.895048" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0704168 0.0277109 0.001" pos="0.108811 -0.452245 0.63237" quat="0.0274688 0.506032 0.0963065 0.856681" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0758474 0.0328274 0.001" pos="-0.0344176 -0.787152 0.644168" quat="0.202763 -0.277982 -0.0569435 -0.937214" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0750053 0.0319442 0.001" pos="0.0971291 -0.400072 0.542132" quat="0.43981 0.245428 0.44959 0.7377" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0700947 0.0294662 0.001" pos="-0.137263 -0.315768 0.559125" quat="0.75123 0.161326 0.251803 0.588407" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0735307 0.0231871 0.001" pos="-0.182974 -0.404006 0.589629" quat="0.0250584 -0.226529 -0.0854685 0.969924" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0680204 0.0216519 0.001" pos="-0.00223827 -0.835118 0.684404" quat="0.112355 -0.515759 0.104398 -0.842894" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119682 0.05 0.001" pos="-0.0363503 -0.859384 0.680446" quat="0.118146 -0.0146452 0.0583493 -0.991172" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.105198 0.0341813 0.001" pos="-0.184571 -0.547047 0.915332" quat="0.722739 0.296504 -0.456153 0.426215" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0408642 0.0181901 0.001" pos="0.138691 -0.255775 0.862783" quat="0.667721 -0.169083 -0.228324 0.688061" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110834 0.0353221 0.001" pos="-0.128492 -0.307786 0.498638" quat="0.603169 -0.356858 -0.126425 0.702037" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0523584 0.0170393 0.001" pos="-0.0877416 -0.370536 0.690666" quat="0.75743 0.36517 -0.242699 0.483785" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0755387 0.0337453 0.001" pos="-0.0304569 -0.86333 0.6775" quat="0.197189 -0.321244 -0.0443576 -0.925176" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0437068 0.0155667 0.001" pos="0.0935966 -0.250267 0.858872" quat="0.933691 0.0770641 -0.0915263 0.337498" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106746 0.0424204 0.001" pos="0.0332484 -0.263715 0.910123" quat="0.135144 0.17807 0.314804 0.922456" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0739341 0.0276519 0.001" pos="-0.0374524 -0.391932 0.706059" quat="0.825659 0.364497 -0.248264 0.351844" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0898405 0.0380154 0.001" pos="0.0430515 -0.308506 0.879677" quat="0.198164 -0.234416 -0.172848 -0.935897" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0497425 0.0197428 0.001" pos="-0.397948 -0.69933 0.699731" quat="0.274915 0.289659 -0.141159 -0.905866" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.092135 0.0316965 0.001" pos="0.147508 -0.60701 0.555401" quat="0.669388 -0.321577 0.137997 -0.655336" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.118416 0.0398824 0.001" pos="-0.413085 -0.689756 0.619707" quat="0.153256 0.315087 0.138266 -0.926345" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0969889 0.0314845 0.001" pos="0.0892589 -0.18899 0.759625" quat="0.675597 0.0122401 0.0209713 0.736872" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103451 0.0413966 0.001" pos="-0.184922 -0.509542 0.649363" quat="0.369034 -0.0670903 0.282026 -0.883048" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.124236 0.0485505 0.001" pos="-0.417214 -0.562965 0.665147" quat="0.109411 -0.438814 -0.667679 0.591334" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0480177 0.0211337 0.001" pos="-0.0145489 -0.855069 0.655071" quat="0.241054 -0.232125 -0.198122 -0.921281" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0606264 0.0269236 0.001" pos="0.180693 -0.367048 0.908156" quat="0.703195 -0.505833 0.0929802 -0.490921" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0580943 0.0247874 0.001" pos="-0.205447 -0.599962 0.832626" quat="0.309916 -0.101436 -0.109646 -0.938957" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0440511 0.0171903 0.001" pos="-0.157821 -0.416688 0.604907" quat="0.0158856 0.207922 -0.13092 -0.969214" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0546542 0.0230381 0.001" pos="-0.24979 -0.538883 0.852049" quat="0.452961 0.317049 0.0559109 0.831372" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.075806 0.0282761 0.001" pos="-0.289958 -0.557722 0.777078" quat="0.0988575 -0.1926 -0.376101 0.900933" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0799935 0.0280498 0.001" pos="0.0799967 -0.89042 0.561857" quat="0.565862 0.648105 -0.0227983 -0.509156" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0440688 0.015 0.001" pos="-0.0879585 -0.357592 0.674484" quat="0.346546 0.0786137 -0.0676299 0.932283" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.114641 0.0349658 0.001" pos="0.0828642 -0.409238 0.67206" quat="0.982015 -0.171905 -0.0558469 -0.054552" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114945 0.0365513 0.001" pos="-0.223997 -0.373484 0.546798" quat="-0.0135443 0.200221 -0.238555 -0.950168" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0975506 0.0349194 0.001" pos="0.0345847 -0.33928 0.817337" quat="0.110882 -0.224647 -0.0200138 -0.967904" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0892063 0.0274797 0.001" pos="-0.169873 -0.554823 0.887188" quat="0.741305 0.29096 -0.479716 0.36835" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0418968 0.0175603 0.001" pos="0.138698 -0.316519 0.848676" quat="0.662531 -0.340387 -0.238669 -0.623079" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0485524 0.0200588 0.001" pos="-0.0186856 -0.443673 0.695485" quat="0.781617 -0.294485 -0.124633 -0.535556" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11914 0.05 0.001" pos="-0.0455737 -0.330256 0.734325" quat="0.699975 0.460611 -0.0375856 0.544481" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0427191 0.0164612 0.001" pos="-0.0768044 -0.471987 0.689232" quat="0.688306 -0.474807 0.01017 -0.548352" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.110917 0.039222 0.001" pos="0.032284 -0.209241 0.793419" quat="0.336747 -0.0368199 0.122598 0.932853" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.040781 0.0169969 0.001" pos="-0.0409149 -0.411373 0.654268" quat="0.901285 0.155776 -0.344312 0.21182" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0986353 0.0412139 0.001" pos="0.0265851 -0.227308 0.822122" quat="0.218502 -0.0736845 -0.230754 0.945294" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0709884 0.0234809 0.001" pos="-0.250138 -0.518989 0.787903" quat="0.336099 0.169277 0.306793 0.87422" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0689772 0.030538 0.001" pos="0.0603913 -0.855633 0.730945" quat="0.240096 -0.381205 0.0414074 -0.891808" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0961226 0.0289491 0.001" pos="0.212822 -0.49696 0.611197" quat="0.983098 -0.152491 -0.04422 -0.0911523" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0674227 0.025557 0.001" pos="0.076816 -0.315013 0.879392" quat="-0.0136624 -0.434157 0.538293 -0.722193" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0950666 0.0292095 0.001" pos="-0.371794 -0.69211 0.569671" quat="0.0350168 -0.50052 0.000570011 0.865016" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0464356 0.0185357 0.001" pos="0.181757 -0.30218 0.784376" quat="0.982901 -0.0687177 0.0966059 -0.140893" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100908 0.0399176 0.001" pos="0.0507272 -0.406177 0.82802" quat="0.664895 0.110849 -0.475552 -0.565223" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0666441 0.0240431 0.001" pos="0.145985 -0.420275 0.561916" quat="0.809274 -0.333212 0.0517739 0.481004" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0851867 0.03526 0.001" pos="-0.420741 -0.68763 0.5939" quat="0.278755 -0.329565 0.270634 0.860488" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0976072 0.0354016 0.001" pos="0.110999 -0.828088 0.544999" quat="0.910697 -0.0933637 0.286248 -0.282801" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.105499 0.0409487 0.001" pos="0.218847 -0.458721 0.510264" quat="0.931979 -0.0915755 0.317782 0.148472" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.045485 0.016003 0.001" pos="0.185902 -0.292204 0.78605" quat="0.947131 -0.282804 0.142989 -0.050196" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114349 0.05 0.001" pos="-0.142283 -0.438271 0.732896" quat="0.325993 -0.125437 -0.594426 -0.724329" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0807428 0.0281736 0.001" pos="0.129788 -0.242324 0.872875" quat="0.688131 -0.668643 -0.273074 0.0694481" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0760797 0.0260989 0.001" pos="-0.378728 -0.645862 0.644148" quat="0.237634 -0.266897 0.391098 0.848139" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0925744 0.0382669 0.001" pos="0.0732071 -0.219849 0.87418" quat="0.336295 0.334564 -0.0629516 0.878071" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0881211 0.0333156 0.001" pos="-0.074626 -0.340454 0.70857" quat="0.785171 0.0746272 -0.246502 0.563182" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0824013 0.0310674 0.001" pos="0.175805 -0.198808 0.771742" quat="0.723044 -0.446889 -0.0751419 0.521394" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0439815 0.018821 0.001" pos="-0.322203 -0.712288 0.731116" quat="0.61354 -0.0780778 -0.328923 -0.71364" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0799522 0.0349809 0.001" pos="0.180148 -0.542964 0.639163" quat="0.879779 -0.0245113 -0.314789 -0.35538" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.12448 0.0475131 0.001" pos="-0.165764 -0.604731 0.945709" quat="0.829049 0.129828 -0.542583 0.0377565" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0558607 0.019791 0.001" pos="-0.213804 -0.66284 0.832157" quat="0.685566 -0.304829 0.149465 -0.644002" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0410219 0.0152998 0.001" pos="0.0338591 -0.269191 0.735491" quat="0.44489 -0.120908 -0.166215 0.87168" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.101491 0.0364439 0.001" pos="0.130435 -0.167381 0.784424" quat="0.685051 -0.223716 -0.13914 0.679188" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.124462 0.0460023 0.001" pos="-0.0692221 -0.236488 0.801587" quat="0.224861 -0.0220695 -0.0742286 0.971309" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0489087 0.0188159 0.001" pos="0.0797366 -0.823682 0.650494" quat="0.879686 -0.281817 -0.261191 -0.280199" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0435943 0.018377 0.001" pos="0.0852127 -0.2457 0.820619" quat="0.68406 -0.543887 -0.352549 0.334602" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.113812 0.0390753 0.001" pos="0.131131 -0.19072 0.732039" quat="0.677208 -0.189037 0.036209 0.710171" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0539303 0.0241853 0.001" pos="-0.0824064 -0.546239 0.797144" quat="0.946469 -0.284045 -0.141017 0.060236" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0970633 0.0362626 0.001" pos="-0.267723 -0.505297 0.8708" quat="0.419668 0.350848 0.13804 0.825669" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122695 0.0446014 0.001" pos="0.219635 -0.189301 0.748647" quat="0.897578 -0.104411 0.189565 0.384079" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101301 0.034477 0.001" pos="-0.17381 -0.509995 0.614718" quat="0.38958 -0.374826 0.0870215 -0.836756" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0716199 0.0309751 0.001" pos="0.171694 -0.522344 0.615548" quat="0.917949 -0.284454 -0.118061 -0.250036" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.105231 0.0328302 0.001" pos="-0.23365 -0.48588 0.846083" quat="0.568487 0.0546337 -0.38472 0.72514" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.086234 0.0319323 0.001" pos="-0.409355 -0.639851 0.652617" quat="-0.0894553 -0.348823 -0.52055 0.774175" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0548564 0.018858 0.001" pos="0.0759111 -0.448938 0.630352" quat="0.353389 0.331935 -0.0574755 0.872716" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122534 0.0464487 0.001" pos="-0.425395 -0.756407 0.670017" quat="0.376027 0.197585 -0.00564659 -0.90528" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0923735 0.0319683 0.001" pos="-0.019112 -0.880446 0.54882" quat="0.297003 0.402806 -0.107854 -0.859013" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.111851 0.0449237 0.001" pos="-0.191293 -0.428594 0.54546" quat="0.127413 0.113696 -0.19154 -0.966515" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.118185 0.05 0.001" pos="0.0919707 -0.860703 0.514713" quat="0.838421 0.108985 0.342482 -0.409728" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0484366 0.0165886 0.001" pos="-0.308359 -0.70939 0.73799" quat="0.514837 -0.396709 -0.0803781 -0.755715" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0633344 0.0201241 0.001" pos="0.182802 -0.256146 0.810576" quat="0.876801 0.120666 0.0268473 0.464692" material="leaf"/>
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
    <body name="avocado" pos="-0.018909 -0.349226 0.606634" quat="0.987776 0.0822125 0.132434 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206363 0.0206363 0.0262322" pos="0 0 -0.00909318" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138143 0.0138143 0.0233673" pos="0 0 0.0119582" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0333254 0.00154078 0.00136131 0.063004" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00154078 0.00136131 0.063004 0.0061631 0.00544523 0.0926826" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0061631 0.00544523 0.0926826 0.013867 0.0122518 0.122361" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0102378 -0.0261348 0.605914" xyaxes="-0.995956 0.0898472 0 0.000199311 0.00220936 0.999998" fovy="69.4"/>
  </worldbody>
</mujoco>
