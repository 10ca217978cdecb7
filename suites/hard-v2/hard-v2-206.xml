<mujoco model="hard-v2-206">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250772" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250772 -0.072973 -0.492054 0.460626" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.072973 -0.492054 0.460626 -0.0899484 -0.515867 0.6069" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0899484 -0.515867 0.6069 -0.144592 -0.488076 0.697136" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0899484 -0.515867 0.6069 -0.136103 -0.483537 0.706167" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0899484 -0.515867 0.6069 -0.054045 -0.523496 0.705446" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.072973 -0.492054 0.460626 -0.0686358 -0.403264 0.563795" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0686358 -0.403264 0.563795 -0.0602804 -0.369998 0.643339" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0686358 -0.403264 0.563795 -0.0451651 -0.351635 0.626206" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.250772 -0.0715686 -0.602436 0.514069" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0715686 -0.602436 0.514069 -0.16096 -0.729503 0.669776" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.16096 -0.729503 0.669776 -0.202064 -0.839642 0.776015" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.16096 -0.729503 0.669776 -0.169287 -0.801282 0.79568" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0715686 -0.602436 0.514069 -0.100095 -0.542906 0.734466" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.100095 -0.542906 0.734466 -0.0808288 -0.548434 0.884343" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.100095 -0.542906 0.734466 -0.179383 -0.50068 0.879792" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.250772 0.0149573 -0.636749 0.429805" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0149573 -0.636749 0.429805 -0.0710026 -0.681484 0.525742" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0710026 -0.681484 0.525742 -0.146957 -0.72554 0.572414" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0710026 -0.681484 0.525742 -0.132704 -0.671538 0.607961" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0149573 -0.636749 0.429805 0.0741953 -0.786344 0.495616" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0741953 -0.786344 0.495616 0.134536 -0.876822 0.490027" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0741953 -0.786344 0.495616 0.083841 -0.894555 0.531944" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0741953 -0.786344 0.495616 0.0676378 -0.887676 0.540046" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.250772 0.0898857 -0.551208 0.423722" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0898857 -0.551208 0.423722 0.101855 -0.490171 0.567297" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.101855 -0.490171 0.567297 0.164654 -0.453115 0.642577" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.101855 -0.490171 0.567297 0.0700778 -0.438936 0.642738" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.101855 -0.490171 0.567297 0.0583551 -0.432894 0.658733" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0898857 -0.551208 0.423722 0.104072 -0.577722 0.553866" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.104072 -0.577722 0.553866 0.102615 -0.553968 0.655501" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.104072 -0.577722 0.553866 0.159194 -0.539446 0.633566" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.104072 -0.577722 0.553866 0.121668 -0.535391 0.622791" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0898857 -0.551208 0.423722 0.105563 -0.541367 0.56427" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.105563 -0.541367 0.56427 0.0807009 -0.535708 0.660811" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.105563 -0.541367 0.56427 0.097158 -0.534361 0.668067" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.250772 0.0541606 -0.463164 0.410546" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0541606 -0.463164 0.410546 0.0473312 -0.400263 0.492163" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0473312 -0.400263 0.492163 0.0418802 -0.38796 0.55438" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.0473312 -0.400263 0.492163 0.0215514 -0.361027 0.541614" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0541606 -0.463164 0.410546 0.0256841 -0.44633 0.515437" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0256841 -0.44633 0.515437 -0.0146342 -0.443755 0.591634" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0256841 -0.44633 0.515437 -0.0135274 -0.414309 0.558252" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0256841 -0.44633 0.515437 -0.00896366 -0.403491 0.569544" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0602804 -0.369998 0.643339 0.00503207 -0.326488 0.644467" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0616931 0.0242993 0.001" pos="-0.0687797 -0.653998 0.637109" quat="0.855658 -0.147023 -0.489695 0.0802047" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0663833 0.028588 0.001" pos="-0.0687328 -0.385173 0.580274" quat="0.363346 -0.158892 -0.248306 0.883785" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.103331 0.0340191 0.001" pos="0.100193 -0.501932 0.73296" quat="0.710147 -0.338618 -0.381319 -0.485413" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0616228 0.0226917 0.001" pos="0.211476 -0.585366 0.609862" quat="0.972196 -0.0123073 0.00716029 -0.233734" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0597484 0.0241322 0.001" pos="-0.160742 -0.880893 0.733881" quat="0.8277 0.185233 0.0443554 -0.527858" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0826435 0.0321829 0.001" pos="0.186872 -0.361215 0.618188" quat="0.7825 0.0382877 0.188576 0.592171" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.095941 0.0393593 0.001" pos="0.0812475 -0.640581 0.696994" quat="0.704802 -0.0756127 -0.157615 -0.687528" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0683668 0.0240191 0.001" pos="-0.128204 -0.33154 0.618989" quat="0.326738 0.0807308 0.0771625 0.938494" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0451526 0.015 0.001" pos="0.136356 -0.901052 0.545915" quat="0.941188 0.246107 -0.195416 -0.124137" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.107537 0.0361463 0.001" pos="-0.173348 -0.625183 0.863093" quat="0.600127 -0.0332496 -0.34548 -0.720684" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0444951 0.0172558 0.001" pos="0.12838 -0.581457 0.681448" quat="0.86319 -0.110859 -0.141333 -0.471846" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0683626 0.0288928 0.001" pos="-0.00370174 -0.52341 0.880726" quat="0.983714 0.0769693 -0.0530682 0.153512" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.112994 0.0461691 0.001" pos="-0.221645 -0.762563 0.596482" quat="0.377912 0.089164 -0.103717 -0.915683" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0492855 0.0180172 0.001" pos="-0.113397 -0.801495 0.729796" quat="0.870046 0.378357 -0.135863 -0.285319" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0741579 0.0226437 0.001" pos="-0.125422 -0.770547 0.640989" quat="0.750389 0.132341 -0.591784 -0.263049" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10817 0.0417389 0.001" pos="0.0393365 -0.525769 0.899088" quat="0.982278 0.151435 -0.0454189 0.100666" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0697561 0.0240819 0.001" pos="-0.13858 -0.403828 0.704187" quat="0.50115 -0.533214 -0.533842 0.423727" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0414999 0.0178584 0.001" pos="-0.192686 -0.841344 0.702478" quat="0.476701 0.451036 -0.158643 -0.737669" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.092886 0.0335203 0.001" pos="0.165811 -0.443923 0.586924" quat="0.831025 -0.121153 0.119516 0.529561" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110116 0.0458426 0.001" pos="-0.185521 -0.371643 0.676584" quat="0.543333 0.203038 0.413447 0.701873" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0499556 0.0171763 0.001" pos="0.136645 -0.485293 0.665584" quat="0.876876 -0.15409 -0.208429 0.404849" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122596 0.0420562 0.001" pos="-0.287645 -0.818393 0.718414" quat="0.226081 -0.0193348 0.0928023 -0.969485" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107004 0.0333085 0.001" pos="0.154527 -0.884156 0.606899" quat="0.803091 0.401452 -0.438254 0.0426138" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0518045 0.0230719 0.001" pos="0.132483 -0.496923 0.64644" quat="0.818888 -0.227416 -0.163295 0.501039" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121895 0.05 0.001" pos="0.232786 -0.478714 0.541737" quat="0.917446 0.117153 0.263977 0.273649" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0488351 0.0210087 0.001" pos="-0.203501 -0.554267 0.903671" quat="0.459036 -0.308932 0.12689 -0.823253" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0454115 0.0195717 0.001" pos="0.13077 -0.488845 0.588461" quat="0.778559 0.0290927 0.227438 0.584184" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0985421 0.0326862 0.001" pos="-0.22659 -0.75092 0.495562" quat="0.278262 0.268131 0.429964 -0.81597" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0954742 0.0411381 0.001" pos="-0.0101019 -0.873375 0.551408" quat="0.17649 -0.270031 0.266419 -0.908271" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109107 0.0429558 0.001" pos="0.243666 -0.530826 0.600511" quat="0.963409 -0.0856085 0.0522134 -0.248572" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0714108 0.0315299 0.001" pos="-0.04471 -0.61601 0.80493" quat="0.881405 0.00865449 -0.082994 -0.464933" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109446 0.0329582 0.001" pos="-0.245702 -0.796102 0.884121" quat="0.359043 0.44245 -0.241933 0.785363" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.124295 0.0416384 0.001" pos="-0.272061 -0.71971 0.817995" quat="0.165855 0.302437 0.111622 0.931968" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120733 0.05 0.001" pos="-0.115217 -0.501079 0.52832" quat="0.176892 0.148783 -0.27823 -0.932288" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.094595 0.0376318 0.001" pos="-0.114198 -0.399174 0.541721" quat="-0.0128055 -0.122537 -0.306933 0.943723" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.123501 0.0439922 0.001" pos="0.0822762 -0.93702 0.663765" quat="0.546514 -0.44235 -0.388926 -0.595303" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0911902 0.0306776 0.001" pos="-0.256276 -0.762179 0.833786" quat="0.0936278 0.278978 0.23081 0.927433" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.060535 0.0199158 0.001" pos="0.190264 -0.41876 0.581636" quat="0.885112 -0.17897 0.179169 0.390442" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0560897 0.0199143 0.001" pos="0.0604666 -0.860664 0.592056" quat="0.380026 -0.535894 -0.320531 -0.682391" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0937244 0.0417244 0.001" pos="0.196551 -0.503226 0.69084" quat="0.976032 -0.0247641 -0.15954 0.145929" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0740038 0.0280723 0.001" pos="0.21327 -0.48817 0.588855" quat="0.913009 -0.0136827 0.222498 0.341646" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0935838 0.036107 0.001" pos="0.11837 -0.357199 0.616037" quat="0.828074 0.0656091 0.0620938 0.553293" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.108078 0.0433329 0.001" pos="-0.174609 -0.472639 0.878687" quat="0.262031 0.27779 0.238501 0.892911" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101497 0.0422269 0.001" pos="0.0103861 -0.607272 0.686056" quat="0.348162 -0.0590046 -0.167997 -0.920369" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0755537 0.0258611 0.001" pos="-0.0956422 -0.39465 0.544873" quat="-0.0496632 -0.13759 -0.630068 0.762638" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0667784 0.0277526 0.001" pos="0.0785261 -0.628762 0.664751" quat="0.591508 0.0173343 -0.415162 -0.690984" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0645853 0.0282607 0.001" pos="0.120341 -0.459966 0.684242" quat="0.742027 0.308291 0.106384 0.585691" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.042862 0.015 0.001" pos="-0.143927 -0.545496 0.662471" quat="0.400847 -0.172972 0.0325881 -0.899078" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0501951 0.0216143 0.001" pos="-0.11224 -0.434882 0.682479" quat="0.735179 -0.276056 -0.337261 0.519192" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0811713 0.0324235 0.001" pos="0.0448564 -0.481399 0.642703" quat="0.315284 0.0444442 -0.20701 0.925077" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0719648 0.0317247 0.001" pos="0.0306972 -0.604 0.627962" quat="0.222534 -0.179413 -0.0213319 -0.958037" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109786 0.0444595 0.001" pos="0.0260922 -0.536098 0.702261" quat="0.524857 -0.146146 -0.427341 -0.721489" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.119143 0.0402924 0.001" pos="-0.0893037 -0.80286 0.816662" quat="0.855831 0.328536 -0.394755 0.0615275" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0468411 0.0178112 0.001" pos="0.0107747 -0.911984 0.539927" quat="0.200051 -0.0150854 0.0784393 -0.976524" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.087351 0.0270259 0.001" pos="-0.0140646 -0.452517 0.581853" quat="0.0765153 -0.103031 0.00872154 0.991693" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0773381 0.0340239 0.001" pos="0.0314015 -0.493404 0.706485" quat="0.517558 -0.150686 -0.461882 -0.704338" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.061577 0.0219091 0.001" pos="0.168641 -0.570426 0.613536" quat="0.865489 -0.417946 -0.0735074 -0.266171" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109432 0.0333408 0.001" pos="0.129332 -0.419378 0.646796" quat="0.616442 -0.00180148 -0.088522 0.782406" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0650726 0.0289848 0.001" pos="-0.190754 -0.714716 0.580044" quat="0.169978 0.242822 -0.513846 -0.805051" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116993 0.0479642 0.001" pos="0.0516587 -0.976586 0.434706" quat="0.373484 0.489201 -0.0511622 -0.786495" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0934473 0.0312585 0.001" pos="-0.0714738 -0.46986 0.618699" quat="0.319149 -0.279234 -0.0770336 -0.902352" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0512973 0.0213601 0.001" pos="0.0295937 -0.928011 0.521224" quat="0.305844 0.00542328 0.214737 -0.927533" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.104302 0.0365557 0.001" pos="0.194304 -0.936252 0.571023" quat="0.862651 0.12067 -0.426666 -0.243368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.101639 0.0423261 0.001" pos="-0.0401844 -0.383819 0.620181" quat="0.212752 -0.179792 -0.0343355 0.959809" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0885048 0.0293742 0.001" pos="0.0612871 -0.340182 0.602633" quat="0.896412 0.113915 -0.168015 0.394005" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0566333 0.0217823 0.001" pos="-0.24424 -0.530805 0.875629" quat="0.216543 -0.0201216 0.222497 -0.950368" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117016 0.0404616 0.001" pos="0.0538718 -0.508174 0.76709" quat="0.539448 -0.438197 -0.19968 -0.69073" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0839503 0.0335917 0.001" pos="-0.287297 -0.833159 0.736066" quat="0.11229 0.0615327 0.0364564 -0.991098" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0693846 0.0244326 0.001" pos="0.00283855 -0.900561 0.586684" quat="0.114902 -0.316506 0.0299206 -0.94113" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0931121 0.0340491 0.001" pos="0.105161 -0.335453 0.660322" quat="0.825243 0.188266 0.10995 0.521" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107444 0.0451116 0.001" pos="0.0950994 -0.452907 0.691836" quat="0.487468 -0.0253832 -0.524452 0.697625" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0967291 0.0381222 0.001" pos="-0.0908027 -0.408073 0.484566" quat="0.101488 -0.247648 0.00992692 0.963469" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0448588 0.0178823 0.001" pos="-0.0586099 -0.423873 0.550574" quat="0.0567408 0.0584752 -0.338544 -0.937416" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0927441 0.0381945 0.001" pos="-0.128744 -0.740325 0.874732" quat="0.751879 0.350463 -0.256759 0.495911" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0955498 0.0390417 0.001" pos="-0.0692994 -0.779646 0.820829" quat="0.885197 0.401554 -0.1971 0.127796" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0563261 0.0181433 0.001" pos="-0.0145657 -0.375549 0.612499" quat="0.661906 0.249721 0.0451232 0.705325" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.076577 0.0293577 0.001" pos="-0.0695092 -0.371983 0.582901" quat="0.38452 -0.209477 -0.365895 0.821209" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.104323 0.0359734 0.001" pos="-0.279256 -0.801226 0.858498" quat="0.078284 0.41281 0.223147 0.879582" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0579502 0.0231559 0.001" pos="0.133212 -0.869691 0.540778" quat="0.962459 -0.0394668 -0.147822 -0.224197" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0581738 0.0176135 0.001" pos="0.159361 -0.596627 0.670938" quat="0.712751 -0.253373 -0.294923 -0.583788" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0784163 0.0265332 0.001" pos="-0.175803 -0.922266 0.741226" quat="0.788358 0.138033 0.133868 -0.584396" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0894185 0.0396539 0.001" pos="-0.0148988 -0.402097 0.600732" quat="0.190289 -0.190077 -0.151964 0.951088" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.10675 0.0364772 0.001" pos="-0.158502 -0.554082 0.74715" quat="0.167052 -0.291813 -0.0762985 -0.938678" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0517095 0.0195741 0.001" pos="-0.17407 -0.706179 0.572357" quat="0.159056 0.231006 -0.470083 -0.836875" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0574476 0.0191411 0.001" pos="-0.109543 -0.475584 0.8769" quat="0.901553 -0.0440128 -0.33133 0.274747" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0780104 0.0310743 0.001" pos="-0.0820653 -0.821224 0.800327" quat="0.972244 0.134866 -0.129703 -0.140459" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111698 0.0386954 0.001" pos="-0.0263903 -0.505627 0.718569" quat="0.339643 -0.22406 -0.0959763 -0.908421" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.076662 0.0263381 0.001" pos="-0.0732338 -0.434578 0.750628" quat="0.899611 -0.175036 -0.322762 0.236404" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0400561 0.0158486 0.001" pos="-0.169033 -0.779554 0.779958" quat="0.788485 0.093574 -0.579135 0.184765" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0927377 0.0378899 0.001" pos="0.154909 -0.933232 0.468991" quat="0.914555 0.0160524 0.286239 -0.285303" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0774661 0.0289399 0.001" pos="-0.152476 -0.556995 0.948016" quat="0.797697 0.0957909 -0.501095 -0.321572" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0923453 0.0406013 0.001" pos="-0.200783 -0.757714 0.830889" quat="0.438504 0.481686 -0.29745 0.698009" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0488052 0.0173185 0.001" pos="0.0431308 -0.5671 0.674483" quat="0.0557488 -0.175372 0.28805 -0.939768" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0576146 0.0192462 0.001" pos="-0.161526 -0.417942 0.688928" quat="0.616426 -0.0584496 0.017253 0.785051" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0612572 0.0184866 0.001" pos="-0.235649 -0.858888 0.710134" quat="0.341252 0.298566 -0.0733267 -0.888273" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0610631 0.0194517 0.001" pos="-0.0796408 -0.497546 0.838265" quat="0.907315 0.0938147 -0.327423 0.246522" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0447497 0.0157635 0.001" pos="-0.0606738 -0.408072 0.545514" quat="0.0318015 -0.119449 0.0466477 0.991234" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0450952 0.0163371 0.001" pos="-0.215995 -0.775948 0.818966" quat="0.204177 0.256262 -0.0639389 0.942631" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0421873 0.0175985 0.001" pos="0.124009 -0.514801 0.553296" quat="0.696582 -0.385892 -0.097638 0.596932" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.082876 0.0293277 0.001" pos="0.190731 -0.581671 0.683949" quat="0.948834 0.22245 -0.202912 -0.095164" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0725507 0.0262647 0.001" pos="0.0178626 -0.594286 0.661404" quat="0.304227 -0.191619 0.375543 -0.854222" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0451218 0.0172228 0.001" pos="-0.214584 -0.542424 0.856201" quat="0.297162 -0.0294394 0.0264291 -0.954007" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124562 0.05 0.001" pos="0.247796 -0.899143 0.554899" quat="0.925866 -0.267512 -0.196582 -0.180457" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0954859 0.0415143 0.001" pos="-0.143789 -0.892359 0.699665" quat="0.76452 0.325237 -0.0327291 -0.55557" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.122913 0.0388498 0.001" pos="-0.0225471 -0.596279 0.677811" quat="0.171257 -0.125725 -0.21905 -0.952303" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0621541 0.0219201 0.001" pos="-0.200299 -0.570001 0.81692" quat="0.330353 0.0847492 -0.365542 -0.866062" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.102871 0.0328184 0.001" pos="0.134988 -0.638818 0.705813" quat="0.713253 0.388573 -0.443806 -0.378573" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0942814 0.0386486 0.001" pos="0.131666 -0.626085 0.669379" quat="0.758029 -0.117537 -0.427603 -0.47826" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.052148 0.0157014 0.001" pos="-0.120194 -0.431718 0.65601" quat="0.611685 -0.291738 -0.274524 0.682178" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0937654 0.0305451 0.001" pos="0.246917 -0.534188 0.576274" quat="0.97953 0.0591696 0.18411 0.0558877" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0882516 0.0355654 0.001" pos="0.152268 -0.386819 0.65802" quat="0.910413 -0.189676 -0.227914 0.28849" material="leaf"/>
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
    <body name="avocado" pos="0.026571 -0.365153 0.527713" quat="0.986754 -0.159501 -0.0295872 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210937 0.0210937 0.0250049" pos="0 0 -0.00846245" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142439 0.0142439 0.0223386" pos="0 0 0.0111287" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0314673 -0.00159099 -2.85878e-05 0.062324" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00159099 -2.85878e-05 0.062324 -0.00636396 -0.000114351 0.0931808" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00636396 -0.000114351 0.0931808 -0.0143189 -0.00025729 0.124037" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0752732 -0.0377212 0.514242" xyaxes="-0.984607 0.174783 0 0.0194971 0.109834 0.993759" fovy="69.4"/>
  </worldbody>
</mujoco>
