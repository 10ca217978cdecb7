<mujoco model="hard-v1-155">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.359114" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.359114 -0.037891 -0.568823 0.516802" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.037891 -0.568823 0.516802 -0.0392228 -0.650083 0.628913" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0392228 -0.650083 0.628913 -0.0162143 -0.673463 0.720524" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0392228 -0.650083 0.628913 -0.0588634 -0.665137 0.722697" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.037891 -0.568823 0.516802 -0.0921256 -0.683898 0.564024" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0921256 -0.683898 0.564024 -0.155188 -0.743171 0.580876" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0921256 -0.683898 0.564024 -0.148793 -0.774278 0.572994" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0921256 -0.683898 0.564024 -0.12087 -0.738505 0.630341" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.037891 -0.568823 0.516802 -0.0812808 -0.583253 0.618463" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0812808 -0.583253 0.618463 -0.120632 -0.564502 0.675582" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0812808 -0.583253 0.618463 -0.125621 -0.569926 0.673743" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0812808 -0.583253 0.618463 -0.125686 -0.614664 0.663795" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.359114 0.0257413 -0.569009 0.526557" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0257413 -0.569009 0.526557 0.0370253 -0.665769 0.579041" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0370253 -0.665769 0.579041 0.0597512 -0.708004 0.640647" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0370253 -0.665769 0.579041 0.0170537 -0.731233 0.626088" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0370253 -0.665769 0.579041 0.0738599 -0.726013 0.627669" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0257413 -0.569009 0.526557 0.11525 -0.643841 0.61271" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.11525 -0.643841 0.61271 0.20122 -0.705402 0.644508" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.11525 -0.643841 0.61271 0.154392 -0.740902 0.661008" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.11525 -0.643841 0.61271 0.196776 -0.670569 0.680608" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0257413 -0.569009 0.526557 -0.00573025 -0.631212 0.645056" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.00573025 -0.631212 0.645056 -0.045953 -0.694048 0.693392" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.00573025 -0.631212 0.645056 -0.0458434 -0.693229 0.711592" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.00573025 -0.631212 0.645056 0.0139942 -0.666437 0.735938" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.359114 0.0643133 -0.500141 0.544041" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0643133 -0.500141 0.544041 0.0875098 -0.527549 0.65838" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0875098 -0.527549 0.65838 0.12208 -0.509372 0.72151" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0875098 -0.527549 0.65838 0.101836 -0.572508 0.730058" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0875098 -0.527549 0.65838 0.0958491 -0.575793 0.739288" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0643133 -0.500141 0.544041 0.117387 -0.559459 0.651513" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.117387 -0.559459 0.651513 0.121523 -0.572915 0.732576" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.117387 -0.559459 0.651513 0.14388 -0.569502 0.730467" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.359114 0.0333664 -0.365874 0.571457" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0333664 -0.365874 0.571457 -0.000413981 -0.333003 0.721544" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.000413981 -0.333003 0.721544 0.0187866 -0.338108 0.828651" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.000413981 -0.333003 0.721544 0.00118247 -0.274646 0.798479" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0333664 -0.365874 0.571457 0.0258563 -0.201745 0.672695" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0333664 -0.365874 0.571457 0.0283037 -0.201502 0.671136" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.359114 -0.0615106 -0.466739 0.63318" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0615106 -0.466739 0.63318 -0.0797802 -0.385173 0.784064" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.0797802 -0.385173 0.784064 -0.102669 -0.304231 0.872916" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.0797802 -0.385173 0.784064 -0.0724107 -0.301448 0.861414" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0615106 -0.466739 0.63318 -0.125473 -0.33632 0.803407" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.125473 -0.33632 0.803407 -0.13569 -0.276324 0.838475" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.125473 -0.33632 0.803407 -0.171815 -0.289528 0.847805" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.125473 -0.33632 0.803407 -0.128857 -0.32368 0.896791" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0033828 -0.336698 0.704675 -0.022402 -0.368406 0.705816" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0696273 0.0233966 0.001" pos="-0.190817 -0.610616 0.670486" quat="0.281841 -0.00959603 0.109401 -0.953155" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0835754 0.0360963 0.001" pos="-0.101141 -0.705982 0.752419" quat="0.148134 -0.242333 0.149697 -0.94706" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0461427 0.0166901 0.001" pos="-0.0274031 -0.260378 0.640749" quat="0.171611 0.0813113 -0.260378 0.946647" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0418705 0.0164758 0.001" pos="-0.0637295 -0.635701 0.712089" quat="0.282923 0.309131 -0.061941 0.905845" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0560788 0.0206332 0.001" pos="-0.014474 -0.731563 0.73651" quat="0.547414 -0.00893793 0.00630976 -0.83679" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0458289 0.0170675 0.001" pos="0.0491422 -0.199818 0.728761" quat="0.828576 0.0693503 -0.551535 0.0667985" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.087876 0.0291191 0.001" pos="0.0627874 -0.669179 0.714097" quat="0.563963 0.149789 -0.0188044 -0.811884" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105896 0.045123 0.001" pos="-0.0129323 -0.320639 0.93097" quat="0.976276 -0.162244 -0.142982 -0.0108797" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12371 0.05 0.001" pos="-0.284851 -0.767671 0.574933" quat="0.0122171 -0.000434825 -0.718783 0.695127" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.110403 0.0476275 0.001" pos="0.0222763 -0.270988 0.792667" quat="0.941758 -0.0709032 0.107121 0.310788" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113922 0.0353504 0.001" pos="-0.215855 -0.679491 0.68752" quat="0.147264 0.312064 0.227333 0.910631" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104923 0.0459099 0.001" pos="0.0607776 -0.169463 0.564644" quat="0.795506 -0.0421799 0.354087 0.489913" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0918778 0.0319712 0.001" pos="-0.041809 -0.785988 0.639053" quat="0.687081 0.217499 0.156174 -0.675443" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120799 0.0431143 0.001" pos="-0.232977 -0.621935 0.587701" quat="0.00115266 0.25305 -0.215912 -0.943052" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0528685 0.0193003 0.001" pos="0.232123 -0.698195 0.589491" quat="0.917612 0.0298468 0.393806 -0.0448733" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0692778 0.0211257 0.001" pos="0.0850168 -0.287186 0.839755" quat="0.832641 0.446806 0.0897416 0.314673" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.11319 0.0388341 0.001" pos="0.219869 -0.573592 0.771642" quat="0.957761 0.257742 -0.120613 0.0414233" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0405654 0.015543 0.001" pos="-0.0775846 -0.315855 0.921116" quat="0.844978 -0.108297 -0.489386 -0.186509" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112291 0.0498048 0.001" pos="0.035723 -0.786958 0.703759" quat="0.831219 -0.13785 0.137251 -0.520803" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121488 0.0449537 0.001" pos="0.226737 -0.600584 0.73847" quat="0.984253 0.124001 -0.056894 -0.112398" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.105223 0.0443629 0.001" pos="0.0133689 -0.822192 0.603368" quat="0.474269 0.219206 -0.234206 -0.819857" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0541392 0.0232018 0.001" pos="-0.0187404 -0.756858 0.577095" quat="0.37094 0.262234 0.109228 -0.884141" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0870828 0.0317171 0.001" pos="-0.0607427 -0.572478 0.765493" quat="0.645939 0.271217 -0.0250804 0.713145" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0893766 0.0370284 0.001" pos="0.122631 -0.346886 0.834466" quat="0.942599 -0.330086 -0.0124074 -0.0489572" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0958139 0.0319345 0.001" pos="0.0439388 -0.654321 0.687336" quat="0.42877 -0.311052 0.62631 -0.57196" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0888335 0.0341922 0.001" pos="-0.0956684 -0.218789 0.81908" quat="0.528947 -0.493019 -0.204531 0.659783" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0927664 0.0322891 0.001" pos="-0.163832 -0.657885 0.715414" quat="0.0302801 0.0144378 -0.298976 0.953671" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.107002 0.0478782 0.001" pos="-0.207941 -0.235172 0.890521" quat="0.408422 0.0780794 0.0348572 0.90878" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0785328 0.0302556 0.001" pos="-0.017402 -0.137093 0.620761" quat="0.366234 -0.366915 -0.0935255 0.85" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.050004 0.0179887 0.001" pos="-0.133939 -0.383564 0.921563" quat="0.669878 -0.110336 -0.166664 -0.715061" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0641113 0.0219658 0.001" pos="0.0600238 -0.616455 0.706354" quat="0.347984 -0.0569653 -0.105287 -0.929826" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0718059 0.0222809 0.001" pos="-0.215878 -0.744314 0.551062" quat="0.040748 -0.103885 0.266849 0.957256" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.12237 0.05 0.001" pos="-0.0784395 -0.323013 0.899432" quat="0.342596 -0.304664 -0.34374 -0.819543" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.079567 0.0311298 0.001" pos="-0.17667 -0.398461 0.92942" quat="0.423917 -0.259792 0.119683 -0.859348" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0884617 0.0285334 0.001" pos="-0.0900691 -0.736056 0.615511" quat="0.326128 0.357661 0.000896662 -0.875053" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0665626 0.0234104 0.001" pos="-0.141082 -0.824279 0.509018" quat="0.615405 0.410549 0.211073 -0.638886" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0523847 0.0189933 0.001" pos="-0.0573964 -0.241468 0.798728" quat="0.237169 0.0954834 0.349697 0.901302" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109062 0.0442118 0.001" pos="0.134761 -0.795087 0.593941" quat="0.874426 -0.194133 0.290078 -0.336967" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.043608 0.0157904 0.001" pos="-0.171478 -0.602798 0.661798" quat="0.286694 -0.0855411 0.511911 -0.805256" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0999017 0.0404833 0.001" pos="0.0332383 -0.29416 0.905996" quat="0.918131 -0.341718 -0.196883 -0.0387374" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122125 0.0391853 0.001" pos="0.0445805 -0.692218 0.702043" quat="0.542936 -0.015595 0.176758 -0.820813" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107949 0.0443323 0.001" pos="0.192694 -0.822973 0.611554" quat="0.68419 0.0383477 0.15367 -0.711898" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118334 0.0454612 0.001" pos="-0.106321 -0.785305 0.706689" quat="0.534502 -0.148747 0.209365 -0.805201" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0727879 0.0270186 0.001" pos="-0.136791 -0.674169 0.683065" quat="0.0683958 -0.0568038 0.594765 -0.798968" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.12232 0.0385254 0.001" pos="0.185888 -0.667328 0.670634" quat="0.922143 -0.337687 -0.166173 0.0894794" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.063887 0.0198668 0.001" pos="-0.140634 -0.289535 0.899186" quat="-0.0900708 0.243873 0.591512 0.763235" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0981441 0.0337666 0.001" pos="-0.111548 -0.210941 0.808293" quat="0.503459 -0.273488 -0.00436891 0.819582" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119468 0.05 0.001" pos="0.218748 -0.531797 0.782554" quat="0.792764 -0.553395 -0.255177 0.012822" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.115076 0.0381127 0.001" pos="-0.232671 -0.576652 0.61881" quat="0.0466082 0.150793 0.133083 -0.978457" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0911267 0.0376497 0.001" pos="-0.136254 -0.425484 0.907308" quat="0.613618 -0.288992 0.0352235 -0.733973" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0732441 0.0235033 0.001" pos="0.0679065 -0.529896 0.785282" quat="0.150909 -0.433442 -0.0616277 -0.886317" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116969 0.05 0.001" pos="-0.129777 -0.729258 0.731611" quat="0.214541 -0.242095 0.200102 -0.924836" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0537321 0.0240671 0.001" pos="-0.0117457 -0.199689 0.730193" quat="-0.205905 0.429026 0.408651 0.77881" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.048903 0.0187291 0.001" pos="-0.0085196 -0.706598 0.76171" quat="0.883956 -0.103237 -0.424014 -0.167859" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0860475 0.0311673 0.001" pos="0.159429 -0.813237 0.590631" quat="0.663801 0.290336 0.242397 -0.645226" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0558901 0.0172898 0.001" pos="-0.0528968 -0.726885 0.673419" quat="0.679362 -0.0100667 -0.0429936 -0.732474" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.068854 0.029568 0.001" pos="0.254223 -0.663283 0.68091" quat="0.895438 0.294174 -0.179726 0.281694" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0676393 0.0208458 0.001" pos="-0.0433382 -0.280682 0.81147" quat="0.886401 -0.0181357 0.090716 0.453579" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113717 0.0382905 0.001" pos="0.229998 -0.778716 0.571803" quat="0.869729 0.260265 0.25574 -0.332311" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0815926 0.0347155 0.001" pos="0.250321 -0.745411 0.671368" quat="0.996166 -0.0649616 -0.0520826 -0.02683" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0863488 0.0328486 0.001" pos="0.100191 -0.815942 0.626173" quat="0.468808 0.157948 0.0422143 -0.868038" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122787 0.05 0.001" pos="-0.0863857 -0.789195 0.746359" quat="0.40538 -0.284659 0.332339 -0.802613" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.051695 0.0171945 0.001" pos="0.205488 -0.581777 0.713685" quat="0.967059 0.227376 0.026766 -0.111272" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0862759 0.0331953 0.001" pos="-0.199648 -0.310873 0.901337" quat="0.0364373 -0.141013 -0.023039 -0.989069" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0776838 0.0252853 0.001" pos="-0.0677759 -0.388643 0.905761" quat="0.810654 -0.409109 -0.0181348 -0.418499" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0658335 0.0284746 0.001" pos="-0.112479 -0.844838 0.557611" quat="0.799555 0.292125 -0.0709578 -0.519942" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0411464 0.015 0.001" pos="0.0473705 -0.747516 0.580699" quat="0.821959 0.114836 0.185613 -0.526064" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0499731 0.0206043 0.001" pos="-0.133748 -0.279678 0.889984" quat="0.7961 0.230521 -0.432547 0.354947" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0846177 0.0327296 0.001" pos="0.0379221 -0.242471 0.747268" quat="0.727637 -0.148254 -0.654903 -0.140242" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.055596 0.0195897 0.001" pos="0.00356182 -0.681288 0.749386" quat="0.964539 -0.084178 -0.207043 -0.140402" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0602302 0.0267208 0.001" pos="0.0399797 -0.268357 0.831586" quat="0.792328 -0.176053 -0.266333 0.519892" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0608987 0.0195659 0.001" pos="0.046474 -0.705304 0.698226" quat="0.968448 -0.0268922 0.0529798 -0.24203" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0409017 0.015 0.001" pos="0.201253 -0.706616 0.59006" quat="0.813569 0.281147 0.367487 -0.352156" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0465536 0.015 0.001" pos="-0.0105855 -0.720126 0.668912" quat="0.801964 -0.00061669 0.0395427 -0.596062" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118269 0.05 0.001" pos="-0.295786 -0.337445 0.857589" quat="0.185336 -0.0231214 -0.0758584 -0.97947" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0446515 0.0177863 0.001" pos="-0.100186 -0.754182 0.559528" quat="0.620267 0.339119 -0.0735338 -0.703463" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0458881 0.0160084 0.001" pos="0.0660792 -0.598997 0.677454" quat="0.458955 0.259137 -0.288671 -0.799298" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0563887 0.0223739 0.001" pos="0.0469636 -0.785359 0.59367" quat="0.831238 0.0957176 0.187348 -0.51457" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0713641 0.0265878 0.001" pos="-0.127337 -0.481215 0.663925" quat="0.652106 -0.096613 -0.0666926 0.748984" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0460657 0.0186887 0.001" pos="0.0455572 -0.710687 0.712213" quat="0.595383 0.653594 -0.271211 -0.380499" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.103253 0.0360223 0.001" pos="0.17172 -0.490998 0.760902" quat="0.880842 0.225741 -0.238832 0.340761" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0587479 0.0201798 0.001" pos="0.0125349 -0.741118 0.714609" quat="0.816393 0.168574 -0.0641576 -0.548606" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0878747 0.036291 0.001" pos="-0.0161137 -0.129484 0.612623" quat="0.514623 -0.13886 0.344045 0.77299" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0503041 0.0180626 0.001" pos="0.0684552 -0.358503 0.769642" quat="0.977758 -0.100432 -0.00859619 -0.183926" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0945784 0.0348003 0.001" pos="0.0893996 -0.741932 0.714948" quat="0.823132 0.41218 -0.0925179 -0.379477" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0964754 0.0386584 0.001" pos="0.00713222 -0.779646 0.706228" quat="0.71526 -0.320571 0.283562 -0.552476" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.064604 0.0266596 0.001" pos="-0.11744 -0.818043 0.522352" quat="0.519952 0.606804 -0.098203 -0.593123" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101343 0.0407802 0.001" pos="0.16021 -0.782446 0.582481" quat="0.698121 0.115088 0.175276 -0.684588" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114301 0.0456254 0.001" pos="0.211582 -0.581267 0.668955" quat="0.92558 0.298276 -0.0502299 -0.227618" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120889 0.05 0.001" pos="0.273646 -0.682547 0.75495" quat="0.866723 0.156782 -0.442198 0.169329" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.107671 0.0427271 0.001" pos="-0.14566 -0.447302 0.65644" quat="0.620868 0.0349372 0.142599 0.770044" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0777877 0.0298251 0.001" pos="-0.0648762 -0.708283 0.734259" quat="0.26154 -0.190164 0.187958 -0.927419" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0606496 0.0269923 0.001" pos="0.237632 -0.680507 0.697623" quat="0.890641 0.122908 -0.396737 0.185075" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0513141 0.0197508 0.001" pos="0.067327 -0.74724 0.660476" quat="0.919209 -0.134525 -0.289342 -0.230736" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0737744 0.0226494 0.001" pos="0.0368947 -0.571667 0.75724" quat="-0.0335219 0.15151 0.242581 0.957641" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.071144 0.0313067 0.001" pos="0.258972 -0.66577 0.606171" quat="0.962876 0.100923 0.206684 0.141303" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121408 0.05 0.001" pos="-0.130945 -0.728924 0.758694" quat="0.260631 -0.157454 -0.173583 -0.936562" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105586 0.0454637 0.001" pos="0.0129951 -0.654799 0.715405" quat="0.401659 -0.047095 0.180326 -0.896624" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0976065 0.0316779 0.001" pos="0.0974668 -0.215595 0.744227" quat="0.857484 -0.261341 -0.43717 -0.0728309" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.113701 0.048507 0.001" pos="-0.0226855 -0.810823 0.665468" quat="0.933144 -0.0613534 -0.142019 -0.324513" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0563034 0.0232766 0.001" pos="0.0482311 -0.148896 0.627499" quat="0.787856 0.137674 0.455154 0.391361" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.066455 0.0253777 0.001" pos="-0.0988394 -0.220774 0.794944" quat="0.847501 -0.0481111 0.266582 0.456466" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0708714 0.0297651 0.001" pos="0.217349 -0.660571 0.696678" quat="0.802096 0.400513 -0.325403 0.300574" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113151 0.0355338 0.001" pos="0.179722 -0.787389 0.561306" quat="0.731395 0.113765 0.282286 -0.610273" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0525139 0.0216592 0.001" pos="-0.207803 -0.340681 0.84802" quat="0.17859 -0.214596 0.265562 -0.922784" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.122941 0.0450213 0.001" pos="-0.255514 -0.366368 0.899852" quat="0.180285 -0.0649134 -0.375525 -0.906788" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0951802 0.041872 0.001" pos="-0.0372409 -0.142536 0.61163" quat="0.390482 -0.219891 0.1044 0.887847" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0827869 0.0310071 0.001" pos="-0.0559253 -0.244861 0.605681" quat="0.235458 0.0757924 0.533275 0.808971" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0946053 0.0392274 0.001" pos="-0.120234 -0.841012 0.571509" quat="0.78651 0.00829711 0.0339669 -0.616587" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0668581 0.0221043 0.001" pos="0.161252 -0.542192 0.767509" quat="0.951644 0.0288064 -0.246705 0.180778" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0484482 0.0173128 0.001" pos="-0.174162 -0.591917 0.661005" quat="0.217425 -0.028066 0.439811 -0.870922" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0541483 0.0200987 0.001" pos="-0.0203127 -0.311142 0.904538" quat="0.924592 -0.15113 -0.329408 -0.11739" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0672511 0.0250937 0.001" pos="0.0687096 -0.288889 0.843228" quat="0.916994 0.263849 -0.299059 -0.00836785" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.110735 0.0393535 0.001" pos="-0.102235 -0.643277 0.771608" quat="0.660709 -0.368203 -0.241466 -0.607935" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.136074 -0.291168 0.3" quat="0.976738 0 0 -0.214435" material="board"/>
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
    <body name="avocado" pos="-0.0260741 -0.331168 0.600264" quat="0.990754 0.0997784 0.0919266 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189764 0.0189764 0.0305406" pos="0 0 -0.000335128" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0187119 0.0187119 0.030435" pos="0 0 0.000440716" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288757 -0.00181108 -0.0017289 0.0558163" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00181108 -0.0017289 0.0558163 -0.00724432 -0.00691561 0.0827569" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00724432 -0.00691561 0.0827569 -0.0162997 -0.0155601 0.109698" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0191018 -0.0672659 0.587049" xyaxes="-0.999651 0.0264107 0 0.00132045 0.0499793 0.998749" fovy="69.4"/>
  </worldbody>
</mujoco>
