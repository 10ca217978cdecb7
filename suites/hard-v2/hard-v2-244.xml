<mujoco model="hard-v2-244">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315653" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315653 -0.0843611 -0.578845 0.547608" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0843611 -0.578845 0.547608 -0.0984334 -0.656145 0.693102" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0984334 -0.656145 0.693102 -0.157465 -0.721253 0.757569" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0984334 -0.656145 0.693102 -0.110486 -0.645362 0.798885" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0843611 -0.578845 0.547608 -0.111295 -0.627578 0.739868" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.111295 -0.627578 0.739868 -0.118135 -0.613038 0.874661" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.111295 -0.627578 0.739868 -0.174955 -0.674608 0.831296" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.315653 0.102471 -0.591971 0.48192" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.102471 -0.591971 0.48192 0.109293 -0.638544 0.635862" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.109293 -0.638544 0.635862 0.135832 -0.712972 0.726974" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.109293 -0.638544 0.635862 0.16724 -0.629607 0.748357" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.102471 -0.591971 0.48192 0.142876 -0.702356 0.578738" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.142876 -0.702356 0.578738 0.213475 -0.747388 0.641001" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.142876 -0.702356 0.578738 0.139327 -0.811792 0.631177" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.142876 -0.702356 0.578738 0.212287 -0.767139 0.627652" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.102471 -0.591971 0.48192 0.170781 -0.705124 0.520216" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.170781 -0.705124 0.520216 0.187419 -0.792144 0.54603" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.170781 -0.705124 0.520216 0.22725 -0.76125 0.591455" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.315653 0.0146966 -0.431666 0.492788" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0146966 -0.431666 0.492788 -0.0353817 -0.38168 0.602096" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0353817 -0.38168 0.602096 -0.085381 -0.342358 0.650641" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0353817 -0.38168 0.602096 -0.0948009 -0.357074 0.666007" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0146966 -0.431666 0.492788 0.044089 -0.325948 0.561733" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.044089 -0.325948 0.561733 0.0372179 -0.245645 0.577947" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.044089 -0.325948 0.561733 0.0885138 -0.285626 0.631973" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.044089 -0.325948 0.561733 0.0725267 -0.237046 0.585414" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.111295 -0.627578 0.739868 0.028777 -0.354277 0.663281" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113858 0.0374269 0.001" pos="0.055062 -0.887955 0.570326" quat="0.344737 0.232782 0.0728403 -0.906456" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100369 0.0394204 0.001" pos="0.308623 -0.701862 0.545096" quat="0.936271 -0.323775 -0.00599096 0.13613" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.118467 0.0406144 0.001" pos="-0.120131 -0.739862 0.902642" quat="0.669855 0.200316 -0.434839 -0.567523" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0802387 0.0322997 0.001" pos="-0.166915 -0.786686 0.694834" quat="0.53187 0.326409 0.0146153 -0.781254" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0514622 0.0190579 0.001" pos="-0.127927 -0.409936 0.688929" quat="0.422868 -0.268272 0.134632 -0.855036" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0813528 0.0248574 0.001" pos="-0.0897114 -0.408884 0.747085" quat="0.713699 -0.130552 -0.503752 -0.468853" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0974212 0.0295174 0.001" pos="-0.239513 -0.765119 0.694463" quat="0.195175 0.311434 -0.044269 -0.928954" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0898515 0.0396307 0.001" pos="0.187666 -0.319662 0.629933" quat="0.904917 -0.392364 0.0745115 -0.147053" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.112996 0.0436141 0.001" pos="-0.295415 -0.65956 0.795313" quat="0.0837772 -0.107154 0.271721 0.952716" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0691501 0.0310613 0.001" pos="0.281057 -0.734653 0.597534" quat="0.973589 0.00389513 0.223494 0.0464709" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0696091 0.0216757 0.001" pos="-0.235887 -0.71562 0.730072" quat="0.016673 -0.14892 -0.00841383 0.988673" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0830722 0.0257017 0.001" pos="0.166372 -0.770052 0.697583" quat="0.686637 -0.396273 -0.473101 -0.384281" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0965334 0.0330003 0.001" pos="0.154172 -0.84602 0.595589" quat="0.595372 0.152218 -0.121414 -0.7795" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0664855 0.0229406 0.001" pos="0.214611 -0.836797 0.587037" quat="0.711446 0.134608 0.216469 -0.654878" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0942982 0.0422921 0.001" pos="-0.0141022 -0.607582 0.83394" quat="0.950813 -0.192034 -0.197322 0.141921" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0470554 0.0188402 0.001" pos="0.242521 -0.793809 0.582243" quat="0.829367 0.283519 0.288469 -0.385425" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0999379 0.0366829 0.001" pos="0.135387 -0.857175 0.472395" quat="0.393735 0.35726 0.00960853 -0.846904" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.045735 0.0185927 0.001" pos="0.185571 -0.713329 0.693731" quat="0.936527 -0.298751 0.126245 -0.133143" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121228 0.05 0.001" pos="-0.265581 -0.653621 0.751942" quat="0.177812 0.0445182 -0.0656295 0.980864" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0783238 0.023615 0.001" pos="0.171656 -0.817858 0.685438" quat="0.575647 0.0553645 -0.649156 -0.494127" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.110896 0.0380315 0.001" pos="0.151582 -0.218541 0.552732" quat="0.9022 -0.0296466 0.22395 0.367427" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0658862 0.0264471 0.001" pos="-0.094461 -0.75277 0.778785" quat="0.866712 -0.127159 -0.244138 -0.415977" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0486093 0.0202191 0.001" pos="0.190963 -0.798037 0.628211" quat="0.383731 -0.263842 -0.161566 -0.870077" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0534381 0.0174571 0.001" pos="0.241605 -0.738774 0.676835" quat="0.83978 0.239491 -0.382351 0.302027" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0422974 0.0163038 0.001" pos="0.153064 -0.835047 0.584228" quat="0.782894 0.0474919 0.406238 -0.46882" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0965709 0.0355082 0.001" pos="-0.0900914 -0.746841 0.840529" quat="0.730014 -0.241823 -0.044412 -0.637674" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.074161 0.0296988 0.001" pos="0.163875 -0.303426 0.5956" quat="0.945768 0.306092 0.0835313 -0.0696621" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.064346 0.0268606 0.001" pos="0.173089 -0.843242 0.572269" quat="0.774952 0.328146 0.176655 -0.510453" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0439018 0.018986 0.001" pos="0.0596556 -0.289914 0.683142" quat="0.00483034 -0.504983 0.0638487 -0.860751" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.103226 0.0337415 0.001" pos="0.155657 -0.80913 0.666281" quat="0.3551 -0.310143 -0.238758 -0.848947" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0669317 0.0238983 0.001" pos="0.138575 -0.689769 0.79532" quat="0.556803 0.136821 -0.650099 -0.49862" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0858595 0.0310825 0.001" pos="-0.19799 -0.553888 0.882756" quat="0.320145 -0.0164074 -0.256329 0.911885" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0845891 0.0368224 0.001" pos="0.175563 -0.839038 0.626031" quat="0.484089 0.0784702 -0.476844 -0.729465" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.10681 0.0384267 0.001" pos="0.0355639 -0.774677 0.747106" quat="0.299409 -0.0780574 -0.113729 -0.944101" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105911 0.0379219 0.001" pos="0.217022 -0.876382 0.559317" quat="0.679599 0.0535223 0.125767 -0.720738" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0847011 0.0313311 0.001" pos="0.128413 -0.215229 0.512553" quat="0.896397 -0.0639047 0.364878 0.243419" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0857902 0.0268104 0.001" pos="0.304078 -0.757232 0.587218" quat="0.976143 0.0500327 0.207521 0.0397106" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.117648 0.046118 0.001" pos="-0.29908 -0.629306 0.819622" quat="0.172302 -0.0493861 -0.0265067 0.983448" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0629514 0.0253837 0.001" pos="0.183509 -0.811749 0.631617" quat="0.454423 -0.113725 -0.365599 -0.804303" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0786056 0.0279431 0.001" pos="-0.18623 -0.69671 0.818591" quat="0.282691 -0.124488 0.0459876 -0.949986" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0888811 0.0330342 0.001" pos="-0.198594 -0.64484 0.793508" quat="0.0945949 0.414456 0.376727 0.823015" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0964023 0.0311973 0.001" pos="-0.198832 -0.683576 0.898451" quat="0.308595 -0.202219 0.147385 -0.91769" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105036 0.0438494 0.001" pos="0.188737 -0.347729 0.654492" quat="0.918634 -0.271267 -0.0174346 -0.286745" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0612216 0.0200647 0.001" pos="0.10969 -0.765542 0.682541" quat="0.587659 0.152418 0.0563785 -0.79262" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0609505 0.0225938 0.001" pos="-0.137667 -0.359284 0.604893" quat="0.0932606 -0.227954 0.168817 0.95438" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0508555 0.0179514 0.001" pos="0.124035 -0.241378 0.554603" quat="0.857748 -0.455769 0.109798 0.21092" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0653807 0.0198268 0.001" pos="0.157039 -0.790201 0.660491" quat="0.555709 0.124525 -0.617945 -0.542056" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0620567 0.0230038 0.001" pos="0.15317 -0.695147 0.785318" quat="0.471064 -0.438093 0.165036 -0.74762" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110151 0.0430627 0.001" pos="0.289344 -0.809738 0.500691" quat="0.892005 0.175934 0.226519 -0.349376" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104922 0.0407005 0.001" pos="-0.190949 -0.418879 0.638701" quat="0.186886 0.198581 -0.441589 -0.854774" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0825282 0.0328095 0.001" pos="0.239597 -0.774182 0.552356" quat="0.833944 0.345576 0.194552 -0.383749" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0708541 0.0311342 0.001" pos="0.182648 -0.545966 0.760089" quat="0.754989 -0.140438 -0.203471 0.607345" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0489356 0.0220131 0.001" pos="0.216938 -0.590885 0.737473" quat="0.906029 -0.260326 -0.00193273 0.333674" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0820099 0.0303526 0.001" pos="0.230465 -0.720246 0.722479" quat="0.992941 0.101354 -0.0120694 -0.0604141" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0911164 0.0396967 0.001" pos="0.172785 -0.857359 0.667156" quat="0.345705 -0.440866 0.392081 -0.729656" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100852 0.0304877 0.001" pos="0.169715 -0.855073 0.689917" quat="0.493807 -0.269111 -0.0966574 -0.821213" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0657642 0.0291196 0.001" pos="-0.199897 -0.656985 0.733031" quat="0.181352 0.0657866 -0.011341 0.98115" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0438041 0.0151034 0.001" pos="-0.0783932 -0.575394 0.819571" quat="0.799266 0.41286 0.0995534 0.425217" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0421559 0.015 0.001" pos="0.0499472 -0.251909 0.623661" quat="0.448081 0.468336 -0.196308 0.735764" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.120978 0.05 0.001" pos="0.244678 -0.889057 0.593477" quat="0.93844 0.0819346 0.120368 -0.313254" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0912436 0.0382243 0.001" pos="-0.126966 -0.76399 0.83848" quat="0.821358 -0.0598565 -0.0835682 -0.561075" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0642589 0.028667 0.001" pos="0.203132 -0.793488 0.579534" quat="0.874825 0.352523 0.0205714 -0.331642" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.124779 0.0408526 0.001" pos="0.293378 -0.715588 0.727876" quat="0.880372 -0.139435 -0.432352 0.136293" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11201 0.040583 0.001" pos="0.194701 -0.748692 0.761252" quat="0.760397 0.256957 -0.32746 -0.498537" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0795895 0.0258763 0.001" pos="0.148742 -0.835271 0.620805" quat="0.472215 -0.269376 -0.423747 -0.724492" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0906429 0.0369267 0.001" pos="-0.185454 -0.607319 0.912058" quat="0.552802 0.380422 -0.200196 0.71387" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113184 0.0419684 0.001" pos="0.115735 -0.178874 0.654156" quat="0.65934 0.60954 -0.0461952 0.437719" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0812851 0.0308113 0.001" pos="-0.207723 -0.638469 0.860627" quat="0.0791522 -0.13859 0.26741 -0.950273" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0579518 0.0259217 0.001" pos="0.1595 -0.299784 0.622893" quat="0.974741 -0.19081 0.0802637 -0.0838371" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0865267 0.0323036 0.001" pos="-0.0929993 -0.258578 0.600646" quat="0.639744 -0.0718097 0.230018 0.729837" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0792955 0.02667 0.001" pos="-0.0891807 -0.749549 0.799535" quat="0.859827 -0.135438 -0.334553 -0.36115" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.110721 0.0411392 0.001" pos="0.233081 -0.840624 0.535078" quat="0.737627 0.32098 0.19313 -0.561764" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116887 0.0377911 0.001" pos="0.207283 -0.332914 0.618214" quat="0.980018 -0.11805 0.0332097 -0.156607" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0695901 0.0244913 0.001" pos="-0.0502325 -0.299305 0.695377" quat="0.800459 0.163489 -0.238625 0.524971" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0412625 0.015 0.001" pos="0.11101 -0.59599 0.723846" quat="0.45689 0.212215 -0.211302 0.837596" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0405752 0.015 0.001" pos="-0.147438 -0.738276 0.700386" quat="0.585159 0.159305 0.259466 -0.751591" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120974 0.05 0.001" pos="-0.120754 -0.772616 0.845681" quat="0.679691 0.0162651 -0.269488 -0.682005" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11067 0.0470904 0.001" pos="0.315991 -0.712793 0.672569" quat="0.601794 0.742982 0.0561673 0.287518" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106506 0.0449995 0.001" pos="0.259184 -0.864875 0.536631" quat="0.470065 0.640663 -0.264715 -0.546367" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0859941 0.0300842 0.001" pos="0.283043 -0.682623 0.675142" quat="0.860953 0.321215 -0.0503625 0.391208" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0793469 0.0335546 0.001" pos="0.225493 -0.555936 0.739381" quat="0.89917 0.0143737 0.0598291 0.433252" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110631 0.0364307 0.001" pos="0.190315 -0.511533 0.733581" quat="0.796047 0.0928944 0.020505 0.597712" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0791549 0.0346552 0.001" pos="0.318338 -0.749917 0.571068" quat="0.990322 0.0644054 0.111235 0.052362" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.121857 0.0466547 0.001" pos="-0.0804162 -0.517026 0.780095" quat="0.766535 0.0708481 -0.0492839 0.636377" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.113368 0.0405126 0.001" pos="0.0532012 -0.162235 0.63445" quat="0.578182 -0.167815 -0.23791 0.762196" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0900775 0.0360351 0.001" pos="-0.258193 -0.720422 0.78642" quat="0.229817 0.226068 -0.00200376 -0.946611" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0805311 0.0318396 0.001" pos="0.230673 -0.63574 0.669229" quat="0.980904 -0.157213 0.114077 0.00991126" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124509 0.039421 0.001" pos="0.0112623 -0.863308 0.651382" quat="0.152292 -0.133502 0.332081 -0.921253" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0577375 0.0193951 0.001" pos="0.255781 -0.807185 0.54623" quat="0.975914 -0.160107 0.00993212 -0.14785" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.092594 0.0340594 0.001" pos="0.0205759 -0.250392 0.707601" quat="-0.0267167 0.428453 0.431621 0.793358" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0665285 0.0204253 0.001" pos="-0.159147 -0.552782 0.816182" quat="0.475006 0.0400422 -0.0525598 0.877498" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0416908 0.0162468 0.001" pos="0.127863 -0.225816 0.580356" quat="0.927211 -0.358242 0.0059509 0.10912" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0900052 0.0379369 0.001" pos="0.108043 -0.209027 0.521613" quat="0.806857 -0.420218 0.0935678 0.40453" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0642346 0.0230599 0.001" pos="-0.0350227 -0.213263 0.581243" quat="0.147256 0.149834 0.624309 0.752398" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117339 0.0482967 0.001" pos="0.327132 -0.680281 0.636591" quat="0.744209 0.614497 0.178291 0.191725" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0447723 0.0163091 0.001" pos="0.115404 -0.216376 0.549261" quat="0.92232 -0.0894163 0.306833 0.21722" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0641608 0.0203495 0.001" pos="-0.224107 -0.71284 0.722546" quat="0.0239587 0.166448 0.123476 -0.977995" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113662 0.0367114 0.001" pos="-0.0595394 -0.24226 0.697537" quat="0.77372 -0.0128337 -0.221352 0.593461" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0460674 0.015 0.001" pos="0.265069 -0.71955 0.629603" quat="0.953289 0.195558 0.115972 0.198866" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0958872 0.0416663 0.001" pos="0.210607 -0.826216 0.707029" quat="0.879102 -0.216646 -0.362322 -0.221287" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0551979 0.0174461 0.001" pos="-0.0186241 -0.312516 0.630661" quat="0.800758 -0.202146 -0.298758 0.478191" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0945359 0.0415001 0.001" pos="0.268236 -0.613613 0.714591" quat="0.93829 -0.315855 0.0875017 0.11041" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0904429 0.0290994 0.001" pos="0.272555 -0.813188 0.554403" quat="0.854824 0.234657 0.312645 -0.34127" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0792896 0.0356332 0.001" pos="0.16459 -0.780835 0.673141" quat="0.819921 0.0203 0.250916 -0.514158" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0921056 0.0370744 0.001" pos="-0.00256181 -0.167488 0.571309" quat="0.399463 0.051006 0.250748 0.880314" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0889097 0.0329082 0.001" pos="0.207719 -0.762268 0.677189" quat="0.765009 -0.530467 0.329434 -0.157604" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0922388 0.0379616 0.001" pos="0.145091 -0.531559 0.782051" quat="0.526707 0.359045 0.177458 0.749784" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.113641 0.0397972 0.001" pos="-0.0230274 -0.169517 0.604699" quat="0.378241 -0.116118 -0.496826 0.772408" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.118367 0.039091 0.001" pos="0.21601 -0.744476 0.623232" quat="0.929501 0.0227789 0.174467 -0.324145" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110059 0.0478316 0.001" pos="0.160784 -0.644916 0.823371" quat="0.760549 0.180517 -0.456771 0.424663" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0609007 0.0238368 0.001" pos="0.16124 -0.661281 0.767066" quat="0.756166 0.363494 -0.295557 0.456871" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0590524 0.0232171 0.001" pos="0.153601 -0.773272 0.690446" quat="0.700143 0.37237 -0.0152054 -0.609023" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0466363 0.0195029 0.001" pos="-0.164828 -0.650497 0.87048" quat="0.332998 -0.0417002 -0.295157 -0.89457" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.10302 0.0313953 0.001" pos="0.214916 -0.823844 0.531158" quat="0.771421 0.208662 0.267911 -0.538138" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0703128 0.0273499 0.001" pos="-0.0547005 -0.70392 0.815134" quat="0.849233 -0.306147 -0.0843426 -0.421858" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0480809 0.0184232 0.001" pos="-0.119529 -0.407237 0.695186" quat="0.55121 0.0129835 -0.436343 -0.711058" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.103687 0.0382758 0.001" pos="0.118439 -0.798565 0.595506" quat="0.446703 -0.148159 -0.267362 -0.840847" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0429353 0.0177511 0.001" pos="0.249916 -0.707023 0.641653" quat="0.934426 -0.147106 -0.128672 0.297745" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.102835 0.0383827 0.001" pos="-0.252185 -0.625883 0.755959" quat="0.119979 -0.0679333 0.293979 0.945815" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0716364 0.0222546 0.001" pos="0.214881 -0.69846 0.707639" quat="0.997885 0.046102 -0.0330709 -0.0317095" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.111034 0.0427353 0.001" pos="0.00749353 -0.626978 0.804573" quat="0.988201 -0.00962899 -0.152491 -0.0106375" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.118796 0.044754 0.001" pos="0.00773316 -0.259623 0.652183" quat="0.811987 0.171755 -0.0806374 0.551974" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0405539 0.0163009 0.001" pos="0.0647513 -0.235895 0.629711" quat="0.61835 0.335171 -0.421647 0.572292" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.118775 0.0458682 0.001" pos="-0.0237916 -0.173057 0.622879" quat="0.294575 0.291514 0.28891 0.863004" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0727922 0.0240629 0.001" pos="-0.201734 -0.626654 0.859053" quat="0.0261571 -0.115924 0.274661 -0.954169" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.061399 0.0240947 0.001" pos="0.161711 -0.560631 0.702565" quat="0.799284 -0.0196938 -0.0658615 0.597009" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0743585 0.0319967 0.001" pos="-0.0649497 -0.288801 0.715329" quat="0.760289 0.298313 -0.143717 0.558852" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0805665 0.0281777 0.001" pos="0.318738 -0.735751 0.583829" quat="0.934202 -0.329265 -0.00893666 0.137012" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0819531 0.0357888 0.001" pos="0.204874 -0.717079 0.764425" quat="0.822368 -0.145425 -0.0114397 -0.549938" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0482046 0.0211759 0.001" pos="0.015464 -0.233822 0.57126" quat="0.381251 0.105121 0.297763 0.86887" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0896672 0.0369211 0.001" pos="-0.157743 -0.408048 0.673408" quat="0.299332 -0.158544 0.00658434 -0.940862" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0773647 0.0322142 0.001" pos="0.229006 -0.561833 0.73727" quat="0.804558 -0.432483 -0.132297 0.384892" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0508586 0.020248 0.001" pos="0.254902 -0.789965 0.582927" quat="0.808226 -0.412685 0.420074 8.07536e-05" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.118603 0.05 0.001" pos="-0.0490914 -0.757083 0.79886" quat="0.695491 -0.528841 -0.0807269 -0.479691" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0934783 0.0298652 0.001" pos="0.0251967 -0.205301 0.619292" quat="0.54309 0.0145962 -0.123342 0.830438" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0878852 0.0301094 0.001" pos="0.0927294 -0.647832 0.811651" quat="0.170823 -0.370247 -0.185125 -0.894128" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0983656 0.0424674 0.001" pos="0.205551 -0.711708 0.620329" quat="0.947323 0.066419 0.134814 -0.282832" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.041187 0.015 0.001" pos="0.126115 -0.588457 0.738184" quat="0.476123 0.278764 -0.0163373 0.833865" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0505066 0.0161775 0.001" pos="0.256321 -0.787736 0.583744" quat="0.875182 0.26488 0.300995 -0.270734" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.043162 0.0193307 0.001" pos="0.115899 -0.85009 0.594202" quat="0.42772 0.340073 0.0803427 -0.833637" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0648616 0.0197599 0.001" pos="-0.198916 -0.657178 0.732404" quat="0.17868 0.0689866 0.0151083 0.98137" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0629902 0.0219095 0.001" pos="-0.221946 -0.727572 0.798599" quat="0.365081 0.255843 -0.0520554 -0.893616" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0499568 0.0183539 0.001" pos="0.139161 -0.761703 0.687738" quat="0.61465 0.418298 -0.109252 -0.65977" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0725387 0.0296733 0.001" pos="-0.186884 -0.759172 0.812069" quat="0.654717 -0.0566574 0.229854 -0.717846" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0659833 0.0238688 0.001" pos="-0.121143 -0.329345 0.593128" quat="0.173686 -0.331644 -0.303605 0.876168" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0702556 0.0241211 0.001" pos="0.198881 -0.819629 0.608654" quat="0.701477 0.161969 -0.020369 -0.693744" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0831952 0.0355285 0.001" pos="-0.114047 -0.521071 0.838005" quat="0.667845 0.24895 0.155983 0.683868" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0595156 0.0198185 0.001" pos="0.223106 -0.833084 0.572085" quat="0.683119 0.0744206 0.112063 -0.71781" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.089756 0.0399729 0.001" pos="0.11208 -0.188817 0.502178" quat="0.820424 -0.136606 0.420956 0.361994" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.119867 0.0406216 0.001" pos="0.29835 -0.624789 0.717185" quat="0.869702 0.479382 0.110399 -0.0402926" material="leaf"/>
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
    <body name="avocado" pos="-0.012638 -0.334499 0.568153" quat="0.985839 0.0344413 0.164122 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201532 0.0201532 0.0221472" pos="0 0 -0.0053557" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151132 0.0151132 0.0204598" pos="0 0 0.00704311" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0255029 0.000908588 -0.0014226 0.0518427" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000908588 -0.0014226 0.0518427 0.00363435 -0.00569041 0.0781824" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00363435 -0.00569041 0.0781824 0.0081773 -0.0128034 0.104522" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0557062 0.000351002 0.555384" xyaxes="-0.980323 -0.1974 0 -0.0145775 0.0723943 0.99727" fovy="69.4"/>
  </worldbody>
</mujoco>
