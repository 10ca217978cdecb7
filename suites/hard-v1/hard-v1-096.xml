<mujoco model="hard-v1-096">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.260935" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.260935 -0.0812885 -0.533524 0.477688" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0812885 -0.533524 0.477688 -0.168787 -0.452911 0.566889" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.168787 -0.452911 0.566889 -0.185226 -0.382325 0.630604" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.168787 -0.452911 0.566889 -0.264147 -0.436077 0.627949" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0812885 -0.533524 0.477688 -0.200512 -0.447498 0.580405" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.200512 -0.447498 0.580405 -0.243738 -0.368352 0.610709" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.200512 -0.447498 0.580405 -0.293042 -0.436432 0.639764" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.200512 -0.447498 0.580405 -0.264519 -0.435234 0.671545" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.260935 -0.00456326 -0.593035 0.438137" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00456326 -0.593035 0.438137 -0.0189547 -0.690953 0.544784" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0189547 -0.690953 0.544784 -0.0249079 -0.715981 0.636604" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0189547 -0.690953 0.544784 -0.0518835 -0.709636 0.638804" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.00456326 -0.593035 0.438137 0.0116729 -0.563758 0.574691" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0116729 -0.563758 0.574691 0.0386497 -0.521901 0.647458" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0116729 -0.563758 0.574691 0.053723 -0.499899 0.654694" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.00456326 -0.593035 0.438137 0.0270788 -0.710865 0.51949" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0270788 -0.710865 0.51949 0.0817001 -0.784538 0.567848" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0270788 -0.710865 0.51949 0.0789349 -0.75869 0.60128" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0270788 -0.710865 0.51949 0.0392302 -0.802371 0.550781" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.260935 0.0861092 -0.588152 0.434102" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0861092 -0.588152 0.434102 0.138912 -0.561143 0.552081" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.138912 -0.561143 0.552081 0.186329 -0.568555 0.642224" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.138912 -0.561143 0.552081 0.201686 -0.533157 0.598301" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.138912 -0.561143 0.552081 0.14473 -0.521793 0.639005" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0861092 -0.588152 0.434102 0.176889 -0.540359 0.515329" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.176889 -0.540359 0.515329 0.24879 -0.506914 0.530876" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.176889 -0.540359 0.515329 0.263353 -0.542112 0.557075" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.260935 0.0491155 -0.430227 0.46078" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0491155 -0.430227 0.46078 0.0671868 -0.326413 0.52347" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0491155 -0.430227 0.46078 0.0255596 -0.417009 0.611323" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0255596 -0.417009 0.611323 -0.0283743 -0.377721 0.678291" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0255596 -0.417009 0.611323 -0.0253902 -0.388415 0.708243" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.01 -0.5 0.260935 0.0615936 -0.36636 0.663324" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112185 0.0463804 0.001" pos="-0.29073 -0.360455 0.741735" quat="0.491971 0.516771 -0.0842066 0.695573" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100089 0.0390666 0.001" pos="-0.0209704 -0.815291 0.622271" quat="0.73986 -0.191062 0.068213 -0.641444" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106531 0.0361444 0.001" pos="0.215481 -0.424351 0.622601" quat="0.864583 -0.208752 -0.0320282 0.455952" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0431926 0.0153823 0.001" pos="0.123436 -0.313977 0.5317" quat="0.973914 -0.186531 -0.0903058 0.0924208" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122099 0.0485594 0.001" pos="0.279387 -0.402736 0.447168" quat="0.746176 -0.234115 0.227024 0.580407" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0486725 0.0179397 0.001" pos="0.0788263 -0.819861 0.586078" quat="0.711012 0.0524753 0.096347 -0.694569" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109553 0.0477415 0.001" pos="0.0193029 -0.890716 0.586453" quat="0.498374 0.0337538 -0.206838 -0.84125" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.086982 0.0287135 0.001" pos="0.221947 -0.436268 0.573757" quat="0.750899 0.188377 0.300077 0.557332" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0837146 0.0295625 0.001" pos="0.258865 -0.609903 0.613336" quat="0.776163 -0.0317857 -0.426669 -0.463157" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0648827 0.0257173 0.001" pos="0.244891 -0.577296 0.554499" quat="0.96034 0.0654157 0.150447 -0.225462" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0594584 0.0241918 0.001" pos="0.0432032 -0.74052 0.654004" quat="0.95099 -0.230205 -0.0764446 -0.191779" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0858874 0.028954 0.001" pos="-0.299751 -0.3561 0.626898" quat="0.44655 -0.166587 -0.141401 0.867668" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10358 0.031961 0.001" pos="-0.0209085 -0.817867 0.572085" quat="0.613711 0.351469 -0.333294 -0.623493" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0638405 0.0239689 0.001" pos="-0.325664 -0.459524 0.584569" quat="0.11508 0.310845 -0.132539 -0.934112" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.056555 0.0183632 0.001" pos="0.256409 -0.438319 0.511985" quat="0.620845 -0.409624 -0.206754 0.63562" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0770771 0.030855 0.001" pos="-0.359965 -0.485657 0.60006" quat="0.354046 0.106026 0.351355 -0.860209" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105347 0.0471826 0.001" pos="-0.0504297 -0.517504 0.728261" quat="0.199521 0.300164 -0.473397 0.803734" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0605129 0.0203165 0.001" pos="0.212978 -0.459677 0.585059" quat="0.749539 -0.113833 0.017985 0.651851" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0960934 0.0380948 0.001" pos="0.202302 -0.595447 0.693663" quat="0.872259 0.035455 -0.346906 -0.342876" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0427667 0.0188124 0.001" pos="-0.274572 -0.48575 0.607749" quat="0.43527 -0.0338361 0.148268 -0.887363" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.106531 0.0400238 0.001" pos="0.1062 -0.548283 0.73132" quat="0.141391 0.387737 -0.114416 0.903647" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103724 0.0361291 0.001" pos="-0.368307 -0.525056 0.615759" quat="0.424875 0.0500485 0.132626 -0.894084" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0642417 0.0209618 0.001" pos="0.0995272 -0.514649 0.598056" quat="0.737329 -0.645442 -0.0284593 0.197332" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0742061 0.0240883 0.001" pos="0.173061 -0.459756 0.624826" quat="0.634917 0.132173 -0.173856 0.74107" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.085692 0.0338701 0.001" pos="0.32383 -0.607059 0.509501" quat="0.79988 0.400623 0.0746727 -0.440587" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.040096 0.0177714 0.001" pos="-0.291583 -0.387749 0.664599" quat="0.42332 -0.274205 -0.359607 0.785045" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0590843 0.0253195 0.001" pos="0.217664 -0.572344 0.657503" quat="0.713669 -0.336596 -0.331039 -0.517487" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0547376 0.0213622 0.001" pos="0.186328 -0.512894 0.661528" quat="0.605515 0.204323 -0.615509 0.461251" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0801554 0.027194 0.001" pos="-0.357937 -0.478408 0.588059" quat="0.278078 0.217929 0.178457 -0.918331" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112072 0.0496334 0.001" pos="0.0943402 -0.710312 0.678722" quat="0.963296 -0.202039 -0.176047 -0.0157614" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0885668 0.0293227 0.001" pos="-0.302651 -0.341448 0.670656" quat="0.645406 0.0497456 -0.208955 0.733017" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0792406 0.034485 0.001" pos="-0.279797 -0.406659 0.723345" quat="0.611 0.390673 -0.426917 0.540181" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0488534 0.0160671 0.001" pos="0.13412 -0.552517 0.667941" quat="0.154385 0.391736 -0.0701819 0.904313" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0856001 0.0336756 0.001" pos="-0.299259 -0.456393 0.538626" quat="0.191708 0.269019 0.381783 -0.863202" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0815084 0.0343898 0.001" pos="0.0323007 -0.845814 0.621498" quat="0.416497 -0.279413 -0.107344 -0.85845" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.120636 0.0489947 0.001" pos="-0.365579 -0.380884 0.661751" quat="-0.048059 -0.195588 0.363394 -0.909605" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0938614 0.0358051 0.001" pos="0.145664 -0.546695 0.659559" quat="0.909039 -0.373155 -0.0409721 -0.180901" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0996947 0.0344203 0.001" pos="-0.0904985 -0.609543 0.679366" quat="0.478654 0.320238 0.166118 0.800464" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102254 0.0387419 0.001" pos="0.130892 -0.76488 0.672454" quat="0.842195 0.0217825 -0.526716 0.113155" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.107802 0.0414237 0.001" pos="0.118727 -0.59323 0.70729" quat="0.906946 -0.0591119 -0.246688 -0.336302" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0411227 0.0180008 0.001" pos="-0.0674045 -0.414073 0.695502" quat="0.369574 -0.120637 -0.12056 -0.913415" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108736 0.0404092 0.001" pos="-0.143346 -0.709917 0.61187" quat="0.011557 -0.0944319 0.170623 -0.980733" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0476557 0.0197964 0.001" pos="-0.102974 -0.673947 0.645272" quat="0.295651 0.0698869 0.0503143 0.951407" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0439781 0.0190405 0.001" pos="0.0108291 -0.477309 0.687116" quat="0.262395 0.27091 -0.145936 0.914582" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0760533 0.0310872 0.001" pos="0.121177 -0.806848 0.558752" quat="0.935667 -0.302956 -0.0369288 -0.177147" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108854 0.0349938 0.001" pos="0.0417529 -0.37051 0.770625" quat="0.849916 0.0869665 -0.502836 0.131284" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105335 0.0449064 0.001" pos="0.142894 -0.847289 0.55088" quat="0.685418 0.544016 -0.0740879 -0.478288" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106749 0.0400746 0.001" pos="0.309086 -0.432718 0.570401" quat="0.821205 0.189802 0.0440426 0.536338" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0469272 0.0150129 0.001" pos="-0.291701 -0.396758 0.63295" quat="0.326525 -0.213301 -0.193729 0.900196" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0902217 0.0286166 0.001" pos="0.245748 -0.516193 0.631608" quat="0.970351 0.214575 -0.0600376 0.0936538" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.096085 0.0360923 0.001" pos="0.126564 -0.328839 0.617323" quat="0.874953 0.0414165 -0.482322 0.0103485" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.051096 0.0154645 0.001" pos="-0.072759 -0.672634 0.63418" quat="0.271415 0.225796 0.0831738 0.931897" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0818223 0.0251044 0.001" pos="0.0147223 -0.808028 0.650312" quat="0.392876 -0.174172 -0.338828 -0.836964" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0875532 0.0352177 0.001" pos="0.145481 -0.614832 0.669657" quat="0.711623 -0.0992526 -0.394594 -0.572746" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0789061 0.0352293 0.001" pos="-0.0114692 -0.283738 0.551938" quat="0.243722 0.147641 -0.0418084 0.957629" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0835335 0.0264499 0.001" pos="-0.200774 -0.337638 0.533331" quat="0.769628 -0.0177962 0.384194 0.509658" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0968947 0.0342783 0.001" pos="-0.0478533 -0.460584 0.672991" quat="0.357974 0.00514687 -0.41755 0.835153" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.103213 0.0359534 0.001" pos="0.0515656 -0.30567 0.712713" quat="0.808964 0.28979 -0.0456889 0.509422" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106678 0.0412542 0.001" pos="-0.166865 -0.296657 0.649538" quat="0.770632 0.422923 0.0151909 0.476478" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0771676 0.0278549 0.001" pos="0.16734 -0.733124 0.596198" quat="0.982328 0.120909 0.0447641 0.13568" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.115421 0.0458877 0.001" pos="0.168992 -0.705253 0.574254" quat="0.974679 0.110832 -0.124143 0.149354" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0842425 0.037308 0.001" pos="-0.00499895 -0.295869 0.635994" quat="0.644695 0.298712 0.385756 0.5885" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0790288 0.0324124 0.001" pos="-0.27906 -0.509593 0.674347" quat="0.543748 -0.236977 -0.19436 -0.781284" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103651 0.0334981 0.001" pos="-0.0418756 -0.333388 0.47566" quat="0.289455 -0.115156 -0.336315 0.888733" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0858104 0.0383404 0.001" pos="0.21467 -0.458681 0.612362" quat="0.837526 -0.388727 -0.11355 0.366807" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0496456 0.0213102 0.001" pos="-0.334887 -0.483345 0.624692" quat="0.417222 0.0476532 0.177749 -0.889978" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.114053 0.043184 0.001" pos="0.146035 -0.681283 0.678715" quat="0.589632 -0.161225 -0.121958 -0.781964" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0443476 0.015915 0.001" pos="-0.192853 -0.410324 0.676525" quat="0.548816 -0.335676 -0.510175 -0.570828" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.066589 0.0208086 0.001" pos="-0.0757466 -0.786834 0.633717" quat="0.483021 -0.339134 0.485313 -0.645097" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0772562 0.0304831 0.001" pos="0.000822964 -0.815882 0.621684" quat="0.453514 -0.317792 -0.433174 -0.711121" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0475688 0.0162177 0.001" pos="-0.335037 -0.405927 0.604826" quat="0.196782 -0.354512 -0.191476 0.893831" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0844616 0.0283738 0.001" pos="0.126142 -0.481441 0.622948" quat="0.953443 0.175427 0.162964 0.183342" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116098 0.0390588 0.001" pos="-0.0958283 -0.832199 0.630632" quat="0.55806 -0.132633 0.225733 -0.787415" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.062341 0.0198258 0.001" pos="0.13371 -0.711394 0.628563" quat="0.918677 0.100733 -0.153653 0.34968" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0947196 0.0385476 0.001" pos="0.0766963 -0.430122 0.604946" quat="0.826958 0.0055646 0.20352 0.524108" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0407652 0.015 0.001" pos="0.0231295 -0.741611 0.641884" quat="0.938044 0.218861 -0.149923 -0.222929" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0851157 0.0333944 0.001" pos="-0.299056 -0.371487 0.600561" quat="0.307438 -0.26355 -0.333967 0.851169" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0951251 0.0370014 0.001" pos="0.022607 -0.806506 0.641205" quat="0.381422 -0.418495 -0.203138 -0.79882" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0941922 0.0291481 0.001" pos="0.278303 -0.609098 0.613383" quat="0.885965 0.261457 -0.179798 -0.338198" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0452613 0.015 0.001" pos="0.0783943 -0.490099 0.618814" quat="0.918017 -0.128762 0.122294 0.354556" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0606389 0.0232669 0.001" pos="0.249701 -0.536903 0.621549" quat="0.962083 0.154498 0.112875 0.194386" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0584025 0.0229488 0.001" pos="-0.00389206 -0.435625 0.75871" quat="0.679964 -0.417363 -0.180122 -0.575338" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0976375 0.0354268 0.001" pos="-0.304436 -0.342616 0.631786" quat="0.490222 0.0803479 0.274134 0.823455" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0549899 0.016562 0.001" pos="-0.238469 -0.425057 0.68241" quat="0.727397 -0.0134412 -0.673031 0.133201" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0435697 0.0154283 0.001" pos="0.0504028 -0.803485 0.494787" quat="0.571327 0.554132 0.0833456 -0.599647" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0408087 0.015 0.001" pos="0.178533 -0.483516 0.621001" quat="0.807469 0.396818 0.252256 0.356225" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0573352 0.0184697 0.001" pos="0.0133163 -0.666755 0.67332" quat="0.622726 0.613538 0.0663712 0.481019" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0592748 0.02498 0.001" pos="-0.122435 -0.356893 0.661056" quat="0.855334 0.437143 -0.108916 0.255826" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0813566 0.0306506 0.001" pos="-0.247811 -0.442536 0.709323" quat="0.696356 -0.183362 -0.668901 -0.184494" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0707669 0.0236642 0.001" pos="0.0800456 -0.565866 0.689404" quat="0.854995 -0.0548186 -0.394663 -0.331992" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112054 0.0377213 0.001" pos="-0.298925 -0.387774 0.520676" quat="0.217867 -0.343114 -0.0778025 0.910359" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0860661 0.0271215 0.001" pos="-0.319157 -0.363902 0.583462" quat="0.378453 -0.290903 -0.0903169 0.874066" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0716906 0.0218606 0.001" pos="-0.111291 -0.348049 0.66017" quat="0.96027 -0.0656231 -0.190761 0.192834" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0978145 0.0309186 0.001" pos="0.183749 -0.462125 0.661123" quat="0.723908 0.129179 -0.134166 0.664281" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0649211 0.0262042 0.001" pos="0.00492031 -0.317133 0.5612" quat="0.167797 0.315071 -0.00370476 0.93411" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0815527 0.0305623 0.001" pos="-0.193978 -0.291989 0.586899" quat="0.862094 -0.000320438 0.131066 0.489506" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0607602 0.0192175 0.001" pos="0.0400296 -0.837077 0.54635" quat="0.537753 0.126925 -0.0645012 -0.830994" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0543083 0.0227135 0.001" pos="0.25411 -0.578217 0.598857" quat="0.9047 0.249803 -0.0979878 -0.33093" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0870419 0.0268101 0.001" pos="-0.0143919 -0.843533 0.62722" quat="0.210698 -0.439159 0.0407108 -0.872404" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.12298 0.05 0.001" pos="-0.0738023 -0.46142 0.686982" quat="0.176211 0.282675 0.32479 0.885187" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.098845 0.0342496 0.001" pos="-0.272558 -0.457163 0.73992" quat="0.630086 -0.331099 -0.560558 -0.42325" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.10777 0.0443137 0.001" pos="0.244832 -0.463184 0.64754" quat="0.81314 0.306812 0.114999 0.481087" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.111627 0.0410596 0.001" pos="0.154973 -0.796954 0.473879" quat="0.811454 0.457176 0.200984 -0.303542" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0864405 0.0315232 0.001" pos="-0.0194943 -0.425616 0.764442" quat="0.612235 -0.388815 -0.354973 -0.589903" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0996486 0.035728 0.001" pos="-0.266082 -0.37269 0.717299" quat="0.669478 0.250255 -0.39047 0.580263" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.108437 0.0468045 0.001" pos="0.00508366 -0.869679 0.458474" quat="0.595807 0.117419 0.470793 -0.639984" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.047237 0.0212174 0.001" pos="0.0694307 -0.45091 0.622169" quat="0.720925 -0.35378 0.0208524 0.595544" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.119043 0.045476 0.001" pos="0.0131123 -0.269749 0.422806" quat="0.430214 -0.378199 -0.0844354 0.815323" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0448117 0.0185456 0.001" pos="0.113286 -0.500997 0.649355" quat="0.986928 -0.154569 0.0455629 -0.0021639" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0520049 0.0176803 0.001" pos="0.00737545 -0.314426 0.5288" quat="0.213447 0.184143 0.203449 0.937625" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.120933 0.0402251 0.001" pos="0.246623 -0.444361 0.606724" quat="0.931306 0.114226 0.0791867 0.336676" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0401711 0.015 0.001" pos="-0.281743 -0.387188 0.581859" quat="0.0931947 -0.162346 0.239034 0.952797" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0613139 0.0249511 0.001" pos="0.0311668 -0.30488 0.46177" quat="0.508201 -0.217766 0.160522 0.817645" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0783884 0.0289514 0.001" pos="-0.210168 -0.416848 0.70914" quat="0.28985 -0.522565 -0.15919 -0.785857" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0914966 0.0325889 0.001" pos="0.0196336 -0.839495 0.633375" quat="0.441377 0.188871 -0.633062 -0.607245" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.12099 0.0385872 0.001" pos="-0.238863 -0.274773 0.513664" quat="0.696686 -0.165037 0.365962 0.594528" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0980577 0.0349079 0.001" pos="-0.269369 -0.324822 0.695373" quat="0.658091 -0.213228 -0.362492 0.624539" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.101869 0.0367425 0.001" pos="-0.308832 -0.534732 0.612129" quat="0.452362 0.0211598 -0.0388964 -0.890735" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.119229 0.0373862 0.001" pos="0.0775968 -0.870548 0.473396" quat="0.680786 0.278612 0.175741 -0.654233" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0986324 0.0351102 0.001" pos="-0.19916 -0.312332 0.548115" quat="0.62007 -0.172177 0.229089 0.730333" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0776737 0.0300548 0.001" pos="0.0092634 -0.38757 0.759241" quat="0.82139 0.0756654 -0.565276 0.00747369" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0647854 0.0251291 0.001" pos="0.094042 -0.37196 0.569278" quat="0.749845 -0.391494 -0.46487 -0.261457" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.110948 0.0490989 0.001" pos="0.173867 -0.307521 0.476453" quat="0.934429 0.268051 0.167117 0.164509" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0915266 0.0318291 0.001" pos="-0.0691351 -0.476528 0.749112" quat="0.52366 -0.143027 -0.140148 -0.828059" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0832283 -0.332236 0.3" quat="0.933452 0 0 -0.358702" material="board"/>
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
    <body name="avocado" pos="0.0267717 -0.372236 0.584778" quat="0.995229 0.0250952 0.0942881 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185468 0.0185468 0.0184028" pos="0 0 -0.0075129" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0116418 0.0116418 0.0160357" pos="0 0 0.00987998" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239157 0.00216548 0.00110636 0.0437078" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00216548 0.00110636 0.0437078 0.00866193 0.00442542 0.0634999" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00866193 0.00442542 0.0634999 0.0194893 0.0099572 0.083292" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0609664 -0.0984501 0.57567" xyaxes="-0.992291 0.123933 0 0.00408903 0.0327396 0.999456" fovy="69.4"/>
  </worldbody>
</mujoco>
