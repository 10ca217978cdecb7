<mujoco model="hard-v2-191">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.259571" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.259571 0.078504 -0.601831 0.468428" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.078504 -0.601831 0.468428 0.22046 -0.642733 0.56134" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.22046 -0.642733 0.56134 0.273878 -0.663755 0.655586" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.22046 -0.642733 0.56134 0.337601 -0.623405 0.606602" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.078504 -0.601831 0.468428 0.170079 -0.71804 0.544091" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.170079 -0.71804 0.544091 0.227716 -0.828215 0.587054" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.170079 -0.71804 0.544091 0.191525 -0.836271 0.593386" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.170079 -0.71804 0.544091 0.258948 -0.779061 0.561609" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.259571 0.0418273 -0.447658 0.424045" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0418273 -0.447658 0.424045 0.0758964 -0.34846 0.487923" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0758964 -0.34846 0.487923 0.0582717 -0.290361 0.534833" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0758964 -0.34846 0.487923 0.091252 -0.302257 0.545276" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0758964 -0.34846 0.487923 0.0761756 -0.291433 0.508189" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0418273 -0.447658 0.424045 0.0627421 -0.337243 0.495854" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0627421 -0.337243 0.495854 0.0544818 -0.290021 0.516812" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0627421 -0.337243 0.495854 0.104483 -0.293842 0.527417" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0627421 -0.337243 0.495854 0.0971396 -0.293154 0.51028" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.259571 -0.0851617 -0.560802 0.405685" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0851617 -0.560802 0.405685 -0.169303 -0.643396 0.484898" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.169303 -0.643396 0.484898 -0.238768 -0.724024 0.517175" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.169303 -0.643396 0.484898 -0.233985 -0.641301 0.560294" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.169303 -0.643396 0.484898 -0.225917 -0.713366 0.519449" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0851617 -0.560802 0.405685 -0.194222 -0.635585 0.445904" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.194222 -0.635585 0.445904 -0.235033 -0.695004 0.509719" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.194222 -0.635585 0.445904 -0.285823 -0.648291 0.45884" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0851617 -0.560802 0.405685 -0.205792 -0.519814 0.453509" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.205792 -0.519814 0.453509 -0.255548 -0.475327 0.501973" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.205792 -0.519814 0.453509 -0.271778 -0.495319 0.534549" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.205792 -0.519814 0.453509 -0.278066 -0.519555 0.496411" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.01 -0.5 0.259571 -0.00188148 -0.356543 0.610773" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106221 0.0460462 0.001" pos="0.12565 -0.863549 0.502896" quat="0.375999 0.360551 -0.085183 -0.849336" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0915191 0.0290316 0.001" pos="0.113506 -0.905518 0.57184" quat="0.362181 0.0510145 0.14986 -0.918566" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0826884 0.0287355 0.001" pos="0.330698 -0.578784 0.5216" quat="0.845345 -0.228857 0.267741 0.40166" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.061175 0.0192825 0.001" pos="0.19279 -0.821077 0.509696" quat="0.589787 0.365503 0.159465 -0.702232" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0981232 0.0324584 0.001" pos="0.126951 -0.219305 0.44964" quat="0.696433 -0.380146 0.137112 0.593018" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0779092 0.0311693 0.001" pos="-0.258498 -0.771727 0.462866" quat="0.603791 0.0957111 0.301622 -0.731642" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.074307 0.0315202 0.001" pos="0.358732 -0.541634 0.635631" quat="0.669781 0.411941 0.128965 0.604207" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102673 0.0328475 0.001" pos="-0.284976 -0.54043 0.542002" quat="0.492756 -0.0642926 -0.0414514 0.866799" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0428758 0.0159267 0.001" pos="-0.292512 -0.59867 0.456107" quat="0.438573 0.00927093 -0.00759278 0.898616" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114851 0.0388211 0.001" pos="0.387462 -0.612315 0.629278" quat="0.74568 -0.633925 -0.0750842 0.190951" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122407 0.0420208 0.001" pos="0.17616 -0.239608 0.534751" quat="0.669238 0.669669 0.153725 0.282898" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.053515 0.0223159 0.001" pos="0.157003 -0.819752 0.636253" quat="0.473312 -0.273323 -0.534911 -0.644315" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0410428 0.0169218 0.001" pos="-0.278924 -0.669088 0.493702" quat="0.0815458 0.0264805 0.13492 0.98714" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0545444 0.0239018 0.001" pos="0.33997 -0.673329 0.636179" quat="0.987384 0.0158286 0.140159 -0.071961" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0621176 0.0243444 0.001" pos="0.193746 -0.852611 0.668719" quat="0.628514 -0.345501 -0.525631 -0.457506" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122463 0.05 0.001" pos="-0.186303 -0.838841 0.479664" quat="0.798195 0.0835148 0.120155 -0.584357" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114259 0.0434021 0.001" pos="-0.306494 -0.753978 0.499196" quat="0.54286 -0.0838216 -0.192795 -0.813085" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0538274 0.020363 0.001" pos="0.0719469 -0.274722 0.57323" quat="0.603047 0.325123 -0.518612 0.511538" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0709728 0.0284397 0.001" pos="0.331739 -0.71144 0.618895" quat="0.938081 -0.021276 0.151877 -0.310619" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118088 0.0402219 0.001" pos="0.198751 -0.346993 0.605534" quat="0.923461 0.236033 -0.287729 -0.093382" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121947 0.046993 0.001" pos="-0.314086 -0.416504 0.400468" quat="0.424902 -0.182779 0.357388 0.811371" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.066721 0.0290014 0.001" pos="0.384896 -0.677052 0.572691" quat="0.901391 0.14072 0.152436 -0.380072" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0621191 0.0258813 0.001" pos="0.150734 -0.880485 0.550264" quat="0.492575 -0.0641768 0.597285 -0.629684" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0586899 0.0178607 0.001" pos="-0.308738 -0.545945 0.498589" quat="0.303567 -0.0247008 0.245676 -0.920261" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0921687 0.0291097 0.001" pos="0.163279 -0.345397 0.61188" quat="0.897662 -0.173924 -0.291773 -0.280753" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.054882 0.0197345 0.001" pos="-0.244246 -0.756098 0.477066" quat="0.569042 0.332077 -0.0281297 -0.751748" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0511864 0.020971 0.001" pos="0.0857816 -0.245393 0.514925" quat="0.662309 0.175249 0.439597 0.580852" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.04632 0.015 0.001" pos="0.155139 -0.299678 0.492446" quat="0.967758 -0.19941 0.152704 -0.0189972" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0861744 0.0278845 0.001" pos="0.238332 -0.824558 0.673557" quat="0.663819 0.41907 -0.582368 0.211121" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105994 0.0410529 0.001" pos="0.369472 -0.508864 0.629053" quat="0.788999 -0.0958456 -0.187695 0.577118" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115411 0.0367577 0.001" pos="-0.344949 -0.681033 0.561791" quat="0.110856 0.177023 0.0905089 0.973746" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0815243 0.0260876 0.001" pos="0.276654 -0.80313 0.511986" quat="0.934573 0.12071 0.286453 -0.173053" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114235 0.0417981 0.001" pos="-0.321622 -0.407571 0.418081" quat="0.398402 -0.245521 0.226201 0.8543" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0401795 0.015 0.001" pos="-0.194918 -0.594982 0.547461" quat="0.671195 0.295276 -0.0789817 0.675331" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118432 0.0432336 0.001" pos="0.0617341 -0.197401 0.421036" quat="0.66855 -0.283227 0.268675 0.632959" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.097934 0.0411444 0.001" pos="-0.3447 -0.661836 0.554256" quat="0.0351451 -0.487951 0.0602302 -0.870081" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101365 0.0423025 0.001" pos="0.403792 -0.617753 0.514748" quat="0.86394 0.279262 0.407903 -0.0961052" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102725 0.0436451 0.001" pos="0.331803 -0.84025 0.538061" quat="0.955106 -0.200889 0.215793 -0.0291604" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0896402 0.0331184 0.001" pos="-0.349476 -0.574546 0.496333" quat="0.431061 -0.08863 -0.56056 0.701501" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0836 0.025874 0.001" pos="-0.287033 -0.761178 0.439638" quat="0.257322 0.434779 0.0754695 -0.859684" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123278 0.0441818 0.001" pos="-0.219332 -0.52551 0.634447" quat="0.740199 0.0713325 -0.304895 0.595026" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0425727 0.0170626 0.001" pos="-0.260144 -0.441635 0.545479" quat="0.736716 0.169789 -0.027241 0.653972" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0731742 0.0227995 0.001" pos="0.363355 -0.544339 0.586062" quat="0.825766 0.00720965 0.129047 0.549003" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.109531 0.0376713 0.001" pos="0.300085 -0.756464 0.623641" quat="0.93023 -0.257203 -0.256773 -0.0508673" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110968 0.0472194 0.001" pos="-0.245762 -0.758749 0.592979" quat="0.648882 -0.0331692 -0.218594 -0.728058" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0480545 0.0182317 0.001" pos="-0.206002 -0.582533 0.529389" quat="0.567363 0.292755 0.17319 0.749933" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0748895 0.0288239 0.001" pos="0.126235 -0.886547 0.56699" quat="0.365727 -0.110343 0.564919 -0.731392" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0927563 0.0380936 0.001" pos="-0.193766 -0.764559 0.44374" quat="0.759375 0.12261 0.0956416 -0.631798" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0775982 0.0324149 0.001" pos="0.044296 -0.23388 0.443029" quat="0.4828 -0.307839 0.226325 0.787983" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0582611 0.0254897 0.001" pos="-0.191515 -0.693423 0.560058" quat="0.589479 -0.349086 -0.42414 -0.592249" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.05401 0.0177052 0.001" pos="-0.316194 -0.574697 0.480039" quat="0.465106 0.0861623 0.0927341 -0.876158" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106002 0.0367769 0.001" pos="0.153054 -0.223366 0.519593" quat="0.941489 0.133047 0.0227763 0.308832" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.118826 0.0474139 0.001" pos="-0.0720083 -0.26537 0.519914" quat="0.116699 0.0784546 0.355838 0.923908" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0932953 0.032868 0.001" pos="-0.227469 -0.403232 0.537302" quat="0.76681 -0.052042 -0.239222 0.593352" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.103335 0.0449547 0.001" pos="0.115004 -0.280541 0.612069" quat="0.80038 0.0475193 -0.560329 0.207763" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0622753 0.027648 0.001" pos="-0.322901 -0.664058 0.3929" quat="0.41 0.303308 0.553592 -0.658361" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0554062 0.0224231 0.001" pos="-0.254262 -0.692834 0.516169" quat="0.402969 0.0488912 0.114472 -0.906709" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0837264 0.0258473 0.001" pos="0.28126 -0.572422 0.67615" quat="0.776029 0.0351143 -0.258436 0.574244" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0723805 0.0301121 0.001" pos="0.144302 -0.816191 0.646054" quat="0.291867 -0.441946 -0.175366 -0.829906" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0442189 0.015 0.001" pos="0.349377 -0.613803 0.552535" quat="0.886668 -0.152151 0.389523 0.197336" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0828653 0.0293702 0.001" pos="0.118612 -0.261825 0.578305" quat="0.852282 -0.305422 -0.418402 0.0726074" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0880839 0.0282291 0.001" pos="0.326276 -0.769046 0.485755" quat="0.901376 0.162248 0.400549 -0.0275228" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0671468 0.0269506 0.001" pos="0.134921 -0.267982 0.465303" quat="0.925966 0.0283447 0.239792 0.290315" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0899802 0.0359856 0.001" pos="0.375078 -0.647392 0.632966" quat="0.828445 -0.543759 0.0477346 0.125403" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115029 0.0469087 0.001" pos="0.121084 -0.365703 0.654786" quat="0.699561 -0.354013 -0.338719 -0.520152" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0644266 0.0270612 0.001" pos="-0.295856 -0.699559 0.556322" quat="-0.0444968 0.296785 0.447513 0.84242" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0965878 0.0368387 0.001" pos="0.0529959 -0.195302 0.540748" quat="0.395503 0.38181 0.375285 0.746297" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0520132 0.0182057 0.001" pos="-0.226448 -0.506856 0.574389" quat="0.839842 0.0907666 -0.535087 0.0104225" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0517651 0.0176084 0.001" pos="0.0457867 -0.246739 0.489129" quat="0.601455 0.158758 0.611615 0.48885" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0649966 0.0253369 0.001" pos="0.0567464 -0.243717 0.549719" quat="0.385843 0.374221 0.249046 0.805642" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121758 0.0394606 0.001" pos="0.20822 -0.823808 0.698695" quat="0.422355 -0.583045 -0.212478 -0.660703" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0834423 0.037083 0.001" pos="-0.238442 -0.76949 0.604489" quat="0.54286 -0.454928 -0.270486 -0.652059" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116053 0.0364289 0.001" pos="0.36395 -0.572224 0.724336" quat="0.669365 0.390484 -0.373701 0.509725" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0829886 0.0295268 0.001" pos="-0.199504 -0.78127 0.487297" quat="0.769886 -0.269695 0.291459 -0.499591" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0447347 0.0183775 0.001" pos="-0.263237 -0.686053 0.544837" quat="0.0928709 0.292779 0.0865087 0.947719" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0411128 0.015 0.001" pos="0.274286 -0.82639 0.562171" quat="0.96147 -0.182979 0.202987 -0.0298324" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0881675 0.0333615 0.001" pos="-0.249548 -0.760949 0.612639" quat="0.28276 -0.605437 -0.0487527 -0.742372" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0462751 0.0180769 0.001" pos="0.228013 -0.776364 0.599148" quat="0.887348 -0.337981 -0.249841 -0.189638" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124135 0.0380389 0.001" pos="0.30407 -0.885546 0.485851" quat="0.870957 0.125781 0.375572 -0.29079" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111995 0.0447975 0.001" pos="-0.222962 -0.520433 0.649065" quat="0.804644 0.211532 -0.554329 0.0228401" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0946743 0.0412672 0.001" pos="-0.207469 -0.779308 0.454006" quat="0.635587 0.406332 -0.148404 -0.639453" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0713901 0.0251258 0.001" pos="0.326444 -0.613222 0.608419" quat="0.96268 0.0996219 0.0659695 0.242839" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.101641 0.0316647 0.001" pos="0.361004 -0.588774 0.652284" quat="0.886957 0.31733 0.102594 0.319504" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117755 0.037736 0.001" pos="0.349727 -0.769292 0.628514" quat="0.861583 0.208197 0.00648204 -0.46291" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0772239 0.0305941 0.001" pos="0.0159363 -0.252411 0.56357" quat="0.235579 0.19086 0.306073 0.902438" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106436 0.041151 0.001" pos="-0.308915 -0.625569 0.469795" quat="0.508958 0.000381209 0.0817885 -0.856897" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0802694 0.026553 0.001" pos="0.176608 -0.281676 0.469298" quat="0.831283 -0.455447 0.225402 0.225235" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0994282 0.0444297 0.001" pos="0.146831 -0.872172 0.692418" quat="0.134842 -0.53528 0.084079 -0.829593" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0951225 0.0383172 0.001" pos="0.317328 -0.794759 0.469564" quat="0.865584 0.125835 0.461105 -0.149372" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0794745 0.0321616 0.001" pos="-0.287248 -0.570243 0.589978" quat="0.639035 -0.0988134 -0.35463 -0.675358" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.105828 0.0387262 0.001" pos="-0.272527 -0.382523 0.509605" quat="0.641046 -0.112725 -0.111381 0.750964" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0743029 0.0245852 0.001" pos="-0.202074 -0.769637 0.462503" quat="0.588896 0.449305 -0.0572 -0.669369" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0465406 0.017458 0.001" pos="-0.327779 -0.513913 0.517073" quat="0.110614 0.181037 -0.258685 -0.942376" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.10671 0.0461483 0.001" pos="-0.176314 -0.824495 0.521221" quat="0.771377 -0.329777 0.205945 -0.503797" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100906 0.0411296 0.001" pos="-0.192832 -0.814804 0.563269" quat="0.788518 -0.229908 -0.102429 -0.561151" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.116296 0.0394752 0.001" pos="0.209996 -0.895818 0.48471" quat="0.631141 0.291936 0.244687 -0.675695" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0438816 0.0168178 0.001" pos="0.295451 -0.714962 0.641148" quat="0.840478 -0.0846874 0.134278 -0.518068" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109908 0.0398858 0.001" pos="-0.0437147 -0.233676 0.464042" quat="0.244527 -0.217096 0.0251388 0.944692" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0865839 0.0379977 0.001" pos="-0.160283 -0.757188 0.461857" quat="0.726495 0.321395 -0.0392105 -0.606113" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.069272 0.0221344 0.001" pos="-0.285443 -0.621123 0.499461" quat="0.143597 -0.201998 0.0727204 0.966069" material="leaf"/>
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
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00705726 -0.362731 0.52522" quat="0.998246 -0.0417267 0.041998 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179849 0.0179849 0.0260102" pos="0 0 -0.00259011" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158932 0.0158932 0.0251941" pos="0 0 0.00340617" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266003 -0.000226407 -0.000108771 0.0463677" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000226407 -0.000108771 0.0463677 -0.000905628 -0.000435085 0.0661351" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000905628 -0.000435085 0.0661351 -0.00203766 -0.000978942 0.0859026" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0296443 -0.0484694 0.512406" xyaxes="-0.999916 -0.0129228 0 -0.000102985 0.00796859 0.999968" fovy="69.4"/>
  </worldbody>
</mujoco>
