<mujoco model="hard-v2-004">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.30661" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.30661 -0.0141923 -0.685719 0.537546" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0141923 -0.685719 0.537546 0.0489536 -0.793848 0.716647" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0489536 -0.793848 0.716647 0.0625555 -0.816816 0.848188" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0489536 -0.793848 0.716647 0.043321 -0.83739 0.829468" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0489536 -0.793848 0.716647 0.111106 -0.832259 0.828872" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0141923 -0.685719 0.537546 -0.0624985 -0.717498 0.740281" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0624985 -0.717498 0.740281 -0.0470462 -0.757642 0.877782" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0624985 -0.717498 0.740281 -0.107086 -0.706344 0.860565" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.30661 0.126731 -0.552163 0.515476" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.126731 -0.552163 0.515476 0.22945 -0.629987 0.65499" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.22945 -0.629987 0.65499 0.283421 -0.607486 0.762381" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.22945 -0.629987 0.65499 0.312765 -0.70341 0.727158" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.22945 -0.629987 0.65499 0.280865 -0.697984 0.735731" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.126731 -0.552163 0.515476 0.201055 -0.504483 0.671802" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.201055 -0.504483 0.671802 0.26115 -0.531357 0.762313" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.201055 -0.504483 0.671802 0.293202 -0.515348 0.756886" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.30661 0.0150461 -0.431673 0.517951" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0150461 -0.431673 0.517951 -0.0589815 -0.352663 0.658781" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0589815 -0.352663 0.658781 -0.0484815 -0.325936 0.717817" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0589815 -0.352663 0.658781 -0.094841 -0.314728 0.681492" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0150461 -0.431673 0.517951 0.0146875 -0.440456 0.685581" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0146875 -0.440456 0.685581 0.0348228 -0.387172 0.788118" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0146875 -0.440456 0.685581 0.058341 -0.453814 0.804385" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0146875 -0.440456 0.685581 0.00186749 -0.381443 0.793119" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0150461 -0.431673 0.517951 0.0556225 -0.319432 0.605997" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0556225 -0.319432 0.605997 0.0659611 -0.293173 0.613338" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0556225 -0.319432 0.605997 0.0503536 -0.296437 0.632236" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0556225 -0.319432 0.605997 0.0501761 -0.298119 0.639388" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.30661 -0.0866203 -0.512376 0.489168" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0866203 -0.512376 0.489168 -0.176583 -0.422301 0.581445" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.176583 -0.422301 0.581445 -0.18837 -0.340478 0.662985" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.176583 -0.422301 0.581445 -0.246163 -0.333413 0.617277" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0866203 -0.512376 0.489168 -0.173855 -0.546534 0.62058" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.173855 -0.546534 0.62058 -0.195912 -0.587899 0.70987" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.173855 -0.546534 0.62058 -0.192986 -0.546898 0.720067" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0556225 -0.319432 0.605997 0.0280133 -0.350342 0.605999" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120629 0.0401662 0.001" pos="0.15556 -0.620936 0.792632" quat="-0.0592828 0.387892 0.145689 0.908185" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0409788 0.015 0.001" pos="-0.238318 -0.616946 0.691743" quat="0.289651 0.143138 -0.139053 -0.936097" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104724 0.046392 0.001" pos="-0.0988312 -0.478641 0.724371" quat="0.892565 0.246878 -0.129474 0.354421" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118145 0.0471971 0.001" pos="0.0871373 -0.563636 0.720998" quat="0.845595 0.0889475 -0.054239 -0.523561" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0769725 0.0258966 0.001" pos="-0.0256036 -0.425726 0.840381" quat="0.216836 -0.368737 -0.0449112 -0.902773" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0545509 0.0168852 0.001" pos="0.346154 -0.709086 0.714485" quat="0.832606 -0.525482 0.174451 0.0142426" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0475986 0.0193579 0.001" pos="-0.196123 -0.644951 0.688688" quat="0.691555 0.0371169 0.0968631 -0.714837" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121869 0.0428751 0.001" pos="0.398531 -0.681518 0.760895" quat="0.940128 0.191496 -0.0507152 -0.277338" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0845186 0.0286589 0.001" pos="-0.110367 -0.336096 0.724632" quat="0.938425 -0.106106 -0.328501 -0.0136799" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104798 0.0431182 0.001" pos="-0.0815793 -0.211525 0.70493" quat="0.596029 -0.0812937 -0.0186861 0.798618" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0698443 0.0300906 0.001" pos="-0.196153 -0.282052 0.588679" quat="0.819054 -0.0602772 0.0886888 0.563606" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0649542 0.0287579 0.001" pos="0.0286146 -0.228322 0.609569" quat="0.582002 0.149664 0.448068 0.661899" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0632418 0.0205414 0.001" pos="0.0757623 -0.897055 0.854834" quat="0.424879 -0.305967 0.205011 -0.826942" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0864363 0.0338718 0.001" pos="0.194159 -0.583419 0.80734" quat="0.389009 -0.277614 -0.184589 -0.858795" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0672887 0.0218481 0.001" pos="0.338731 -0.765789 0.680189" quat="0.729933 0.353512 0.112996 -0.573986" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111517 0.044179 0.001" pos="0.223607 -0.845973 0.780158" quat="0.973462 0.166013 0.124615 -0.096341" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0783537 0.0258537 0.001" pos="0.00333219 -0.336929 0.699183" quat="0.375297 -0.320488 -0.328778 -0.805199" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0732224 0.0303355 0.001" pos="-0.151839 -0.541893 0.768571" quat="0.736096 0.448709 -0.206056 0.462994" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0552486 0.0201336 0.001" pos="0.106294 -0.844316 0.752442" quat="0.81402 0.470808 -0.192137 -0.280704" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0833637 0.0349143 0.001" pos="0.131546 -0.394685 0.804355" quat="0.941774 -0.323607 -0.0659235 -0.0632031" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0991314 0.0307339 0.001" pos="-0.0700399 -0.307978 0.75196" quat="0.294329 -0.297426 -0.460342 0.782939" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.104869 0.0359157 0.001" pos="-0.129371 -0.371756 0.79257" quat="0.267367 -0.303923 -0.171789 -0.898128" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118188 0.0458231 0.001" pos="0.334129 -0.672573 0.854954" quat="0.662246 0.376338 -0.472507 0.443324" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0845437 0.0255873 0.001" pos="-0.0180679 -0.827067 0.794103" quat="0.82962 -0.0277416 0.0587832 -0.554532" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0633739 0.0210133 0.001" pos="0.0614955 -0.762153 0.836663" quat="0.773635 0.0647067 -0.35904 0.518066" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0764844 0.0315317 0.001" pos="0.335375 -0.47805 0.76055" quat="0.949501 0.0706673 0.031384 0.304086" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.106009 0.0364409 0.001" pos="0.375861 -0.504441 0.675783" quat="0.951602 -0.153614 0.254623 0.0776084" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0980517 0.0407546 0.001" pos="-0.0674108 -0.324017 0.72653" quat="0.371611 -0.17828 -0.172154 0.894698" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0604766 0.0257244 0.001" pos="-0.0955441 -0.81028 0.861513" quat="0.440806 -0.0439914 -0.0197716 -0.896306" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0735521 0.0310922 0.001" pos="-0.175381 -0.263098 0.621936" quat="0.607827 -0.45154 -0.0983779 0.64574" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.062823 0.0267919 0.001" pos="0.295847 -0.779114 0.720902" quat="0.610093 -0.138173 0.234416 -0.74414" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0907243 0.0285957 0.001" pos="-0.0530554 -0.87613 0.828911" quat="0.182275 0.0952155 -0.600157 -0.772995" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.11496 0.0399566 0.001" pos="0.0110528 -0.651581 0.909936" quat="0.856472 0.041675 -0.244548 0.452675" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102703 0.0393182 0.001" pos="-0.21803 -0.736558 0.84433" quat="0.124945 0.0445454 -0.0411258 -0.99031" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105362 0.0462763 0.001" pos="-0.300711 -0.339602 0.716822" quat="0.13376 0.474897 -0.21115 0.843799" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0645048 0.0270706 0.001" pos="-0.108578 -0.307487 0.759466" quat="0.463687 0.445652 -0.500675 0.579407" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0645723 0.0222309 0.001" pos="0.0971946 -0.780113 0.887344" quat="0.588365 0.257706 -0.319283 0.696759" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0885176 0.0302596 0.001" pos="-0.283977 -0.346165 0.640645" quat="0.122106 0.0426511 0.0131799 0.991513" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.081384 0.03236 0.001" pos="0.0789142 -0.781831 0.90444" quat="0.519387 0.251473 -0.413877 0.704063" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0985965 0.0391693 0.001" pos="-0.298536 -0.387053 0.676443" quat="-0.110379 -0.344246 0.435198 -0.824569" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0860479 0.0263479 0.001" pos="-0.0282106 -0.683882 0.919597" quat="0.880703 -0.338598 -0.331227 -0.00114146" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113527 0.0402451 0.001" pos="-0.00922735 -0.665906 0.933419" quat="0.930461 -0.122216 -0.321263 0.126872" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0897405 0.0304525 0.001" pos="0.0865013 -0.915297 0.835952" quat="0.774653 -0.150227 0.0890814 -0.60779" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0996509 0.0395162 0.001" pos="0.250508 -0.657235 0.82987" quat="0.321612 0.5532 -0.20877 0.739561" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0996283 0.0366779 0.001" pos="-0.0553491 -0.417669 0.843808" quat="0.215282 -0.270869 -0.333335 -0.877024" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0849593 0.0312473 0.001" pos="0.352678 -0.648379 0.782282" quat="0.919362 -0.142323 -0.297244 0.214856" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116031 0.0401876 0.001" pos="-0.331744 -0.397668 0.561918" quat="0.0753087 0.121508 0.19239 -0.97085" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0501178 0.0198471 0.001" pos="0.0493012 -0.38881 0.786507" quat="0.740185 0.00561167 -0.24113 0.627655" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.10046 0.0358335 0.001" pos="-0.113731 -0.350833 0.750466" quat="0.903775 0.0800943 -0.420266 -0.0123708" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0578803 0.0224896 0.001" pos="0.0152641 -0.39486 0.803632" quat="0.422005 0.356699 0.0642394 0.830994" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0716805 0.0267163 0.001" pos="0.0682075 -0.245954 0.542878" quat="0.689466 -0.221197 0.396834 0.56412" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108513 0.0429643 0.001" pos="0.232356 -0.647189 0.782706" quat="0.623412 0.118974 -0.313959 -0.706139" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0645746 0.0253639 0.001" pos="0.123349 -0.882616 0.761274" quat="0.861107 0.032456 0.127437 -0.491123" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0955285 0.0424411 0.001" pos="-0.179642 -0.623185 0.854506" quat="0.408326 0.0710525 0.220762 0.882885" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0813158 0.0307315 0.001" pos="0.272477 -0.668111 0.826912" quat="0.656502 0.159557 -0.626587 0.388505" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.044617 0.0152528 0.001" pos="-0.0293148 -0.332515 0.77941" quat="0.488329 -0.00359574 0.229256 0.842" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0770787 0.0283966 0.001" pos="0.288803 -0.700131 0.72664" quat="0.838174 -0.0314 -0.162751 -0.519606" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0704242 0.0274477 0.001" pos="-0.172233 -0.761474 0.864285" quat="0.342 -0.0414776 0.0500409 -0.93745" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0855113 0.0352084 0.001" pos="0.354516 -0.578002 0.699856" quat="0.967754 -0.102639 0.107772 0.203231" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0438232 0.0172874 0.001" pos="-0.0872207 -0.788895 0.825638" quat="0.460788 0.026699 -0.141754 -0.87571" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.070706 0.0291082 0.001" pos="-0.195814 -0.463951 0.735852" quat="0.601753 0.339424 0.187386 0.698263" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0888063 0.0325752 0.001" pos="0.295252 -0.7088 0.743434" quat="0.782949 -0.268758 -0.0168925 -0.560781" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0947273 0.0339501 0.001" pos="-0.176213 -0.273923 0.644756" quat="0.822475 0.166034 -0.1168 0.531343" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0448309 0.0166722 0.001" pos="0.0644092 -0.762664 0.873562" quat="0.710205 0.105354 -0.199659 0.666817" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.117602 0.0429995 0.001" pos="0.352961 -0.716188 0.792902" quat="0.799933 -0.349747 0.0672942 -0.482966" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0931078 0.0368386 0.001" pos="0.148847 -0.918321 0.78298" quat="0.82201 -0.223967 0.268048 -0.449766" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.111569 0.0363741 0.001" pos="0.0914519 -0.940959 0.783462" quat="0.797592 0.216697 -0.0991238 -0.554133" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120522 0.0460684 0.001" pos="-0.0759613 -0.2236 0.593932" quat="0.662261 0.23147 0.565331 0.433858" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111153 0.0406811 0.001" pos="0.035943 -0.374149 0.739045" quat="0.638723 -0.188736 -0.440522 -0.601957" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0750524 0.0276441 0.001" pos="0.105693 -0.44089 0.767421" quat="0.96566 -0.12243 -0.143034 -0.179034" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.051169 0.0198185 0.001" pos="-0.222128 -0.540437 0.746941" quat="0.530694 0.132665 -0.359152 0.756157" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.07386 0.0282334 0.001" pos="-0.277566 -0.524198 0.718601" quat="0.130809 -0.014034 -0.30724 0.942494" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0591923 0.024865 0.001" pos="-0.137701 -0.598306 0.696209" quat="0.793027 0.4199 -0.36802 -0.243625" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114847 0.0437387 0.001" pos="0.197969 -0.882405 0.752458" quat="0.8958 0.326479 0.0713843 -0.293014" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.064852 0.0256545 0.001" pos="-0.247864 -0.2927 0.639446" quat="0.318354 -0.161639 -0.0112499 0.934022" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0462211 0.0175931 0.001" pos="-0.0853005 -0.653424 0.790736" quat="0.644162 0.160434 0.0770617 0.743894" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0851461 0.0286132 0.001" pos="-0.269846 -0.531771 0.741077" quat="0.196733 0.287466 0.306382 0.885883" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0441231 0.0191061 0.001" pos="-0.197627 -0.644386 0.695477" quat="0.647898 -0.242519 0.375561 -0.616739" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.110407 0.0357847 0.001" pos="0.0405934 -0.27439 0.741629" quat="0.722772 -0.117207 0.0538381 0.678943" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.107861 0.0459046 0.001" pos="-0.0928776 -0.321304 0.753838" quat="0.283716 -0.150167 -0.255603 0.911933" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115609 0.0467851 0.001" pos="-0.173468 -0.671179 0.742944" quat="0.745491 -0.0955325 -0.102593 -0.651607" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0645048 0.0198695 0.001" pos="0.0678465 -0.894375 0.843843" quat="0.693135 -0.242228 0.186158 -0.652867" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0685126 0.0245009 0.001" pos="-0.276158 -0.291691 0.551444" quat="0.514072 -0.236952 0.447645 0.692241" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0774405 0.0246669 0.001" pos="-0.126414 -0.335788 0.765794" quat="0.0392252 -0.279439 0.045681 -0.958274" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106318 0.0438628 0.001" pos="0.0341563 -0.742508 0.90451" quat="0.658809 0.167928 -0.298747 0.669718" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0513833 0.0169644 0.001" pos="0.341084 -0.579066 0.74583" quat="0.879577 -0.400832 0.0255213 0.255003" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0874821 0.0309225 0.001" pos="0.30774 -0.649543 0.82195" quat="0.781826 0.140958 -0.46832 0.386724" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0448726 0.015 0.001" pos="0.0887342 -0.799084 0.87104" quat="0.392356 0.425484 -0.123809 0.806034" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103292 0.0386254 0.001" pos="-0.0195898 -0.368844 0.692389" quat="0.361766 -0.246279 -0.264391 -0.8594" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103553 0.0442027 0.001" pos="-0.0963343 -0.316239 0.780478" quat="0.281301 -0.0818715 -0.0875723 0.952102" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109529 0.0486421 0.001" pos="0.0203481 -0.704296 0.806743" quat="0.579749 0.228119 -0.225568 0.748981" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11969 0.0497184 0.001" pos="0.0396178 -0.21152 0.514031" quat="0.39932 -0.506333 -0.0664931 0.761412" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0836017 0.0348525 0.001" pos="0.258714 -0.629595 0.77041" quat="0.682285 -0.14878 0.0945453 -0.709516" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0505712 0.0219384 0.001" pos="-0.243567 -0.549598 0.726576" quat="0.290518 0.189369 -0.0560608 0.936267" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104945 0.0357818 0.001" pos="-0.306988 -0.568074 0.683758" quat="0.00482102 0.038089 0.301499 0.952693" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0459357 0.0167975 0.001" pos="-0.125538 -0.674377 0.779538" quat="0.336532 -0.0703699 -0.067067 0.936641" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0989414 0.0422313 0.001" pos="0.311135 -0.429309 0.677084" quat="0.913645 -0.104409 0.0693076 0.386715" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0511241 0.0195584 0.001" pos="-0.146123 -0.585319 0.746528" quat="0.918718 -0.101531 -0.180632 -0.336185" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.111502 0.0482226 0.001" pos="0.380221 -0.567253 0.698307" quat="0.929171 0.289173 0.179558 0.144147" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103482 0.0386145 0.001" pos="0.153778 -0.522872 0.791703" quat="0.946429 -0.0837788 0.0831539 -0.300564" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0569081 0.0219994 0.001" pos="-0.0670468 -0.387533 0.794379" quat="-0.0141282 0.099099 0.212798 0.971955" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0464714 0.0188456 0.001" pos="-0.0321604 -0.700111 0.883494" quat="0.799491 0.0687146 -0.266299 0.53402" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0711438 0.0234024 0.001" pos="0.326739 -0.644066 0.774903" quat="0.779916 0.45062 -0.145876 0.409136" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0802845 0.0331075 0.001" pos="-0.0644419 -0.680342 0.930709" quat="0.575519 0.27838 -0.114796 0.760332" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0726264 0.0268079 0.001" pos="0.347529 -0.665507 0.763683" quat="0.926239 -0.140812 0.0193893 -0.349108" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0494268 0.0197103 0.001" pos="0.214859 -0.481728 0.767966" quat="0.58785 0.164589 -0.495885 0.617609" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11388 0.0458006 0.001" pos="0.211282 -0.656597 0.857034" quat="0.242572 -0.402487 -0.0581854 -0.880782" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.106154 0.0333107 0.001" pos="-0.19865 -0.637712 0.831264" quat="0.305406 -0.0483578 0.0112399 0.950927" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0816522 0.026407 0.001" pos="0.277394 -0.720199 0.807935" quat="0.320712 -0.517094 -0.215098 -0.763865" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0500357 0.0187258 0.001" pos="-0.135328 -0.302853 0.662287" quat="0.915111 0.265266 0.089935 0.29003" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0976234 0.0430178 0.001" pos="-0.145008 -0.302009 0.583015" quat="0.834775 0.0559427 0.0649923 0.543872" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0581835 0.0246309 0.001" pos="0.197675 -0.511998 0.786507" quat="-0.0748321 0.480031 0.248088 0.838107" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.1239 0.0494967 0.001" pos="-0.182384 -0.737279 0.866102" quat="0.0898646 0.177011 -0.424546 0.883376" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.103487 0.0364901 0.001" pos="-0.12793 -0.395189 0.757404" quat="0.245507 -0.365003 -0.00397633 -0.898044" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0955392 0.0405396 0.001" pos="-0.188048 -0.769152 0.828333" quat="0.279858 -0.0343365 0.114556 -0.952564" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0524395 0.01594 0.001" pos="-0.0174113 -0.705805 0.909131" quat="0.733394 0.426436 -0.00912445 0.529341" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.12499 0.05 0.001" pos="-0.314313 -0.616012 0.730075" quat="0.245926 -0.0785934 0.159184 -0.952892" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0455177 0.015 0.001" pos="-0.204716 -0.301784 0.626407" quat="0.685665 -0.489837 -0.435565 0.316554" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.10345 0.0351757 0.001" pos="0.294179 -0.64843 0.812107" quat="0.694099 0.29172 -0.539677 0.376664" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0941835 0.0294404 0.001" pos="-0.0227647 -0.760458 0.854809" quat="0.374794 0.223534 -0.150726 0.887042" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0731477 0.0253013 0.001" pos="0.0534468 -0.374074 0.841637" quat="0.678038 0.111819 -0.196287 0.699452" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.087482 0.0264174 0.001" pos="-0.148592 -0.367212 0.732209" quat="0.248908 -0.276195 -0.257749 -0.891811" material="leaf"/>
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
    <body name="avocado" pos="0.0388909 -0.361115 0.513742" quat="0.998957 -0.040257 -0.0215419 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212763 0.0212763 0.0329644" pos="0 0 -0.000553213" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0208253 0.0208253 0.0327901" pos="0 0 0.000727513" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315176 -0.000764243 0.000366517 0.0520807" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000764243 0.000366517 0.0520807 -0.00305697 0.00146607 0.0726438" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00305697 0.00146607 0.0726438 -0.00687819 0.00329865 0.0932069" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00718418 -0.0517661 0.549725" xyaxes="-0.991212 -0.13228 0 0.0123019 -0.0921812 0.995666" fovy="69.4"/>
  </worldbody>
</mujoco>
