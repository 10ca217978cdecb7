<mujoco model="hard-v1-124">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.296769" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.296769 -0.0938985 -0.527004 0.546399" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0938985 -0.527004 0.546399 -0.21502 -0.471748 0.672865" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.21502 -0.471748 0.672865 -0.278851 -0.391416 0.739334" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.21502 -0.471748 0.672865 -0.326192 -0.471619 0.73225" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.21502 -0.471748 0.672865 -0.255577 -0.413877 0.785951" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0938985 -0.527004 0.546399 -0.240167 -0.496198 0.64065" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.240167 -0.496198 0.64065 -0.288784 -0.49674 0.734937" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.240167 -0.496198 0.64065 -0.32762 -0.431221 0.726451" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.296769 0.00249482 -0.595643 0.531422" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.00249482 -0.595643 0.531422 0.0574625 -0.650807 0.687847" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0574625 -0.650807 0.687847 0.033653 -0.684609 0.809882" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0574625 -0.650807 0.687847 0.118073 -0.646824 0.77965" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0574625 -0.650807 0.687847 0.0421513 -0.680794 0.809546" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.00249482 -0.595643 0.531422 -0.0101312 -0.741261 0.65294" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0101312 -0.741261 0.65294 -0.0643097 -0.836265 0.745155" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0101312 -0.741261 0.65294 -0.00288423 -0.868499 0.714875" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0101312 -0.741261 0.65294 -0.0252193 -0.798573 0.788305" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.296769 0.0790318 -0.520167 0.482976" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0790318 -0.520167 0.482976 0.194545 -0.535558 0.557489" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.194545 -0.535558 0.557489 0.258663 -0.502632 0.640479" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.194545 -0.535558 0.557489 0.277457 -0.581253 0.583714" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.194545 -0.535558 0.557489 0.243434 -0.542183 0.632143" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0790318 -0.520167 0.482976 0.167028 -0.582084 0.55532" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.167028 -0.582084 0.55532 0.233079 -0.622752 0.564165" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.167028 -0.582084 0.55532 0.247904 -0.586416 0.600484" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0790318 -0.520167 0.482976 0.0954639 -0.503804 0.612945" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0954639 -0.503804 0.612945 0.153305 -0.483312 0.693738" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0954639 -0.503804 0.612945 0.105981 -0.511896 0.696616" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0954639 -0.503804 0.612945 0.147969 -0.52245 0.698436" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.296769 -0.0288914 -0.382191 0.535619" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0288914 -0.382191 0.535619 -0.0230544 -0.26475 0.591953" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0288914 -0.382191 0.535619 0.0352767 -0.299558 0.715943" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.0352767 -0.299558 0.715943 0.0572912 -0.291059 0.739456" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.0352767 -0.299558 0.715943 0.0470392 -0.287616 0.728983" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.0200742 -0.319135 0.673222 0.0515266 -0.352165 0.677166" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.068203 0.0289743 0.001" pos="0.176463 -0.558967 0.683978" quat="0.792809 0.364268 -0.313359 -0.374925" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.086571 0.0367611 0.001" pos="-0.0550878 -0.640835 0.828884" quat="0.200119 0.141659 0.134277 0.960133" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0926657 0.0309498 0.001" pos="-0.357899 -0.377348 0.773475" quat="0.571258 -0.162522 -0.511744 0.620781" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0536847 0.0219238 0.001" pos="0.0412487 -0.515407 0.71346" quat="0.097909 -0.164475 -0.352988 -0.915839" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113899 0.047978 0.001" pos="-0.0179949 -0.576025 0.840929" quat="0.462279 0.206586 -0.0561181 0.860506" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0973803 0.0305717 0.001" pos="0.0781584 -0.782098 0.790471" quat="0.803627 -0.168973 0.0755878 -0.565614" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0549374 0.0235945 0.001" pos="-0.29066 -0.366319 0.677753" quat="0.521592 -0.155553 0.383318 0.746199" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0934141 0.0300841 0.001" pos="-0.154635 -0.422478 0.807677" quat="0.944974 0.00577339 -0.319628 0.0694966" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116163 0.0402763 0.001" pos="-0.10356 -0.902188 0.77013" quat="0.422553 0.15103 -0.150866 -0.880839" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0578778 0.0219316 0.001" pos="-0.0299534 -0.827109 0.677723" quat="0.623282 0.063403 0.0583172 -0.777238" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0426366 0.0177936 0.001" pos="0.0269868 -0.81448 0.766348" quat="0.95866 -0.057184 -0.071514 -0.269418" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0979908 0.0370211 0.001" pos="0.125049 -0.628499 0.729986" quat="0.631312 -0.00476494 -0.215525 -0.744964" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123824 0.0413292 0.001" pos="-0.0323816 -0.688192 0.866218" quat="0.589472 0.348985 -0.126408 0.717463" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116665 0.0407547 0.001" pos="-0.108183 -0.942834 0.688004" quat="0.315889 0.0184146 0.270017 -0.909377" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0826986 0.0252691 0.001" pos="-0.0592989 -0.273 0.669514" quat="0.221023 0.521593 -0.17521 0.805227" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111468 0.0422114 0.001" pos="-0.197167 -0.494287 0.818132" quat="0.80552 0.443472 -0.339189 0.198549" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114729 0.0370995 0.001" pos="-0.395121 -0.490074 0.666863" quat="0.0131773 -0.117281 -0.100821 0.98788" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0856943 0.035543 0.001" pos="0.275485 -0.450641 0.632688" quat="0.754186 -0.373392 -0.31882 0.436044" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119305 0.05 0.001" pos="-0.138222 -0.834919 0.72705" quat="0.234195 0.0113721 -0.00544663 -0.972108" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0867447 0.0349151 0.001" pos="-0.107624 -0.214482 0.574722" quat="0.280838 -0.0816398 -0.0152782 0.956155" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113493 0.049047 0.001" pos="0.0479378 -0.16808 0.734302" quat="0.71622 -0.0488916 -0.0962479 0.689474" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0752907 0.0245874 0.001" pos="0.0819901 -0.721363 0.80054" quat="0.632955 -0.0768891 -0.35418 -0.684114" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123676 0.05 0.001" pos="0.196287 -0.508629 0.764189" quat="0.167163 -0.497151 -0.231955 -0.819204" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.110272 0.0374145 0.001" pos="-0.150363 -0.372569 0.829254" quat="0.944541 0.0861 -0.222552 0.225612" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0624647 0.0232521 0.001" pos="-0.0588914 -0.876382 0.680699" quat="0.662556 0.0120075 0.3699 -0.651191" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109636 0.0419662 0.001" pos="0.206451 -0.730772 0.540336" quat="0.697191 -0.063586 0.181479 -0.690613" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0920368 0.0388705 0.001" pos="-0.295999 -0.345296 0.717628" quat="0.498923 -0.0446321 0.228245 0.834858" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0748462 0.0246411 0.001" pos="0.225242 -0.558338 0.669918" quat="0.958812 -0.103492 0.185836 -0.188238" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0665139 0.0214212 0.001" pos="-0.272037 -0.38817 0.750692" quat="0.842445 0.0508213 -0.299484 0.444986" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.046037 0.01658 0.001" pos="0.00742532 -0.625839 0.75913" quat="0.364103 0.100098 -0.210141 0.901804" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115617 0.0495685 0.001" pos="0.158327 -0.353367 0.705971" quat="0.712679 0.106356 0.0376121 0.69236" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0473666 0.0177941 0.001" pos="0.119759 -0.569687 0.72598" quat="0.519073 0.126205 -0.605099 -0.59033" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0640342 0.0197431 0.001" pos="0.268622 -0.481541 0.547572" quat="0.852258 -0.357606 0.0918839 0.370584" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.111687 0.0429846 0.001" pos="0.262395 -0.440549 0.645568" quat="0.928481 0.261672 0.237151 0.114939" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0747438 0.0326384 0.001" pos="0.00641766 -0.879832 0.757455" quat="0.915405 -0.0851059 -0.131188 -0.370917" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0454818 0.015 0.001" pos="-0.278242 -0.363322 0.764241" quat="0.518426 -0.179674 -0.0058341 0.836013" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0853909 0.0257747 0.001" pos="0.0762404 -0.792547 0.720468" quat="0.976395 0.00439253 -0.132141 -0.170798" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0621748 0.02024 0.001" pos="-0.064914 -0.868441 0.672987" quat="0.337394 0.0299082 0.304765 -0.890162" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0915857 0.0302385 0.001" pos="-0.337412 -0.426472 0.828148" quat="0.280525 0.607182 0.00535351 0.743375" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0861744 0.0359374 0.001" pos="-0.386978 -0.391942 0.659197" quat="0.244214 -0.317052 -0.0154195 0.916297" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106651 0.0367904 0.001" pos="0.20749 -0.578014 0.605717" quat="0.872647 0.354646 0.0348401 -0.333915" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116513 0.0423473 0.001" pos="-0.0331858 -0.804592 0.861448" quat="0.760247 0.122202 -0.606769 0.197288" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0803379 0.0354283 0.001" pos="-0.370036 -0.412081 0.646748" quat="0.334066 -0.173312 0.424994 0.823251" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0864007 0.0282197 0.001" pos="-0.386327 -0.544161 0.694787" quat="0.405408 0.19779 0.0203481 -0.89225" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.081587 0.0319134 0.001" pos="0.035141 -0.738833 0.823831" quat="0.891658 -0.0596836 -0.36324 0.263515" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.068755 0.0261967 0.001" pos="0.0829344 -0.589775 0.693562" quat="0.606152 -0.094221 -0.0294318 -0.7892" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0964255 0.0289402 0.001" pos="0.159388 -0.550298 0.757044" quat="0.833377 -0.219482 -0.112669 0.494588" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0571935 0.0236404 0.001" pos="-0.268531 -0.49462 0.763197" quat="0.375812 -0.337096 0.039718 -0.862296" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0625449 0.0204754 0.001" pos="0.247962 -0.643205 0.580094" quat="0.693735 -0.0934876 0.0475206 -0.712554" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0555292 0.0177835 0.001" pos="0.142434 -0.712025 0.791038" quat="0.661312 -0.485147 0.253986 -0.512631" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.047749 0.0159278 0.001" pos="0.281423 -0.626378 0.544836" quat="0.773349 -0.00736901 0.378222 -0.508748" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.122924 0.0445737 0.001" pos="-0.424809 -0.514989 0.777051" quat="0.362256 0.128237 -0.713684 -0.585646" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0859285 0.0357067 0.001" pos="0.045343 -0.77666 0.777206" quat="0.692164 -0.220002 0.216027 -0.652564" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.119113 0.049494 0.001" pos="0.284675 -0.483596 0.538688" quat="0.878215 -0.17121 0.0724755 0.44065" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122809 0.05 0.001" pos="0.0216 -0.817004 0.787639" quat="0.663634 -0.0672898 0.108827 -0.737034" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.072812 0.0301889 0.001" pos="-0.00763203 -0.761637 0.801986" quat="0.47201 0.204576 -0.261712 -0.816616" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0871218 0.0288484 0.001" pos="-0.0580694 -0.669987 0.825913" quat="0.039423 0.0880546 0.16118 0.982198" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.111907 0.03889 0.001" pos="-0.417424 -0.493902 0.646894" quat="-0.0581194 0.370376 -0.370394 -0.849854" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0479248 0.0172804 0.001" pos="0.229476 -0.633238 0.507039" quat="0.763849 -0.280063 0.579286 -0.0502682" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0590567 0.0220582 0.001" pos="0.00141487 -0.626093 0.838403" quat="0.448241 0.155065 -0.13363 0.87016" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122762 0.0473842 0.001" pos="-0.387092 -0.356225 0.634392" quat="0.441454 -0.18426 0.287604 0.829729" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0681455 0.0264665 0.001" pos="0.12808 -0.567612 0.777913" quat="0.691546 -0.372804 -0.375085 0.492029" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0456652 0.0153803 0.001" pos="0.300752 -0.553333 0.54067" quat="0.927033 0.161348 0.32989 0.0758192" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0895111 0.0306651 0.001" pos="0.109761 -0.537175 0.764766" quat="0.327573 -0.483381 -0.0520337 -0.810143" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0788987 0.0250688 0.001" pos="-0.0256633 -0.241612 0.50451" quat="0.703409 -0.0511694 0.468269 0.53228" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0650588 0.0235103 0.001" pos="-0.206083 -0.354403 0.784644" quat="0.860328 0.210268 0.0423443 0.462418" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0716169 0.0216493 0.001" pos="0.226061 -0.652069 0.490381" quat="0.775672 0.1368 0.446439 -0.424631" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0413147 0.0155143 0.001" pos="0.0300579 -0.630597 0.816345" quat="0.572503 0.319479 -0.021505 0.754792" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0622402 0.0255869 0.001" pos="0.0679377 -0.892405 0.734337" quat="0.931356 -0.30171 -0.0737088 -0.190038" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0925927 0.0405014 0.001" pos="-0.398917 -0.380948 0.664014" quat="0.241472 -0.327309 -0.0480913 0.912276" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.091204 0.0336297 0.001" pos="0.0686565 -0.250867 0.628755" quat="0.956575 0.141982 -0.190656 0.16869" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.105833 0.0389208 0.001" pos="0.322263 -0.414166 0.591619" quat="0.55823 -0.682278 -0.195414 0.429755" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.072482 0.0304647 0.001" pos="-0.148222 -0.83348 0.730512" quat="0.0329601 0.0456473 0.359331 -0.93151" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0625164 0.0190921 0.001" pos="-0.0354756 -0.864032 0.638842" quat="0.313574 0.461258 -0.201287 -0.80523" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0585576 0.0262091 0.001" pos="0.0231403 -0.917381 0.666461" quat="0.821172 -0.050757 0.424145 -0.37842" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0880163 0.0377307 0.001" pos="-0.0420964 -0.890142 0.625943" quat="0.542063 0.17209 0.341711 -0.748189" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106734 0.0377949 0.001" pos="0.346604 -0.562335 0.577444" quat="0.948963 0.253168 0.13644 -0.129458" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0851407 0.0271419 0.001" pos="-0.159273 -0.389732 0.770795" quat="0.933934 -0.117778 -0.232643 0.244483" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0720048 0.0259904 0.001" pos="-0.0345963 -0.221715 0.522271" quat="0.597855 -0.285309 0.249404 0.706375" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111621 0.0351239 0.001" pos="0.256838 -0.674199 0.686685" quat="0.737453 -0.126194 -0.388011 -0.538224" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0926151 0.0303802 0.001" pos="0.214608 -0.465155 0.701545" quat="0.402098 0.452093 0.0877988 0.791341" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.058432 0.0246329 0.001" pos="0.200721 -0.55743 0.689896" quat="0.16481 -0.426624 -0.0981089 -0.883858" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.114448 0.0495654 0.001" pos="-0.327708 -0.576369 0.786111" quat="0.509821 -0.347532 0.00947561 -0.786902" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0730915 0.0286544 0.001" pos="-0.343076 -0.406861 0.778553" quat="0.0530717 -0.0233214 0.386771 0.920352" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0719688 0.0216512 0.001" pos="-0.25482 -0.334927 0.755785" quat="0.51503 -0.463799 -0.357043 0.626223" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0407568 0.015 0.001" pos="0.150428 -0.541216 0.68631" quat="0.673018 -0.679889 0.175547 -0.23234" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0630845 0.0208687 0.001" pos="-0.03528 -0.681247 0.819615" quat="-0.00614976 -0.0643809 0.139453 -0.988115" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.097721 0.040025 0.001" pos="-0.292418 -0.494313 0.854072" quat="0.564961 -0.113588 -0.415566 -0.70372" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.094058 0.0352765 0.001" pos="-0.00982579 -0.93667 0.63361" quat="0.614322 0.305101 0.231894 -0.689745" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113398 0.0404388 0.001" pos="-0.285273 -0.336626 0.68282" quat="0.483615 -0.243987 -0.114083 0.83281" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124444 0.0492132 0.001" pos="0.0905995 -0.38255 0.761288" quat="0.538328 0.0654616 -0.409852 0.733444" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0959682 0.0404811 0.001" pos="-0.148296 -0.39545 0.782581" quat="0.93783 -0.136122 -0.26365 0.180095" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0671222 0.0277408 0.001" pos="-0.297447 -0.383771 0.660574" quat="0.606858 0.270491 0.511942 0.544494" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0959883 0.0291279 0.001" pos="-0.0624008 -0.707371 0.761261" quat="0.161886 0.0180397 -0.0468764 -0.98553" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0459326 0.015 0.001" pos="-0.369508 -0.45566 0.694622" quat="0.159223 0.0830316 0.409672 -0.894384" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0896748 0.0271194 0.001" pos="-0.303398 -0.428957 0.828259" quat="0.778194 0.100584 -0.612883 0.093115" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0411731 0.0155628 0.001" pos="-0.210719 -0.420887 0.813997" quat="0.928166 0.0761093 -0.364109 0.0118241" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0453687 0.0178035 0.001" pos="0.12055 -0.438879 0.707463" quat="0.536163 0.176279 -0.181278 0.805353" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0947512 0.0424039 0.001" pos="-0.121679 -0.266561 0.567078" quat="0.251323 -0.00470144 -0.0470603 0.966747" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.069112 0.0243385 0.001" pos="0.150276 -0.403072 0.685186" quat="0.695665 0.236534 0.179238 0.654199" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0874816 0.0319473 0.001" pos="0.0430002 -0.699173 0.812702" quat="0.475956 -0.21295 -0.455693 -0.721431" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100519 0.040602 0.001" pos="0.319456 -0.561766 0.538349" quat="0.963378 0.0693816 0.124153 0.227323" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0833788 0.028357 0.001" pos="0.0624137 -0.836978 0.805854" quat="0.97017 0.0429475 -0.122366 -0.20482" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.115085 0.0346652 0.001" pos="-0.0234333 -0.960318 0.625047" quat="0.582501 0.285848 0.238082 -0.722703" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0692738 0.0247164 0.001" pos="0.294308 -0.57781 0.577092" quat="0.929581 0.238785 0.0867882 -0.267075" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0703313 0.0282351 0.001" pos="-0.291383 -0.415712 0.761566" quat="0.605352 0.343977 0.142047 0.703599" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0749289 0.0282147 0.001" pos="0.219402 -0.614737 0.478783" quat="0.782834 -0.305132 0.540343 0.0457585" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0931733 0.0336494 0.001" pos="0.0930007 -0.195383 0.708588" quat="0.801059 -0.200515 0.014525 0.563815" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0872361 0.0266445 0.001" pos="0.0905272 -0.610841 0.705279" quat="0.632675 -0.17127 0.0713167 -0.751867" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0488314 0.015 0.001" pos="0.0367112 -0.627554 0.832518" quat="0.710963 0.0254287 -0.35634 0.605729" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.092481 0.0288032 0.001" pos="-0.101116 -0.23466 0.65943" quat="0.030103 0.368718 0.308075 0.876488" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0820377 0.0311115 0.001" pos="0.0366322 -0.890985 0.634308" quat="0.830133 0.162375 0.290327 -0.447464" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.109074 0.047892 0.001" pos="0.154932 -0.527973 0.690336" quat="-0.311883 -0.415056 0.522318 -0.676492" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.105403 0.0420255 0.001" pos="-0.353329 -0.395137 0.737676" quat="0.465945 0.121894 0.198873 0.853515" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0496613 0.017057 0.001" pos="0.0517076 -0.545128 0.678526" quat="0.338504 -0.0433986 -0.32303 -0.882713" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107656 0.0454295 0.001" pos="0.00652234 -0.576251 0.70466" quat="0.197736 -0.2649 0.392323 -0.858377" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0735106 0.0286523 0.001" pos="-0.000112485 -0.890302 0.756406" quat="0.831645 -0.378081 0.0496396 -0.40368" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0821479 0.0303307 0.001" pos="0.0446902 -0.908101 0.646891" quat="0.688529 0.526446 0.0497517 -0.496293" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0959353 0.0392211 0.001" pos="0.254896 -0.690286 0.478903" quat="0.506155 0.584925 0.0275207 -0.633177" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.098053 0.0311692 0.001" pos="-0.289111 -0.552635 0.634885" quat="0.37431 0.251803 -0.103077 -0.886489" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0883068 0.0377329 0.001" pos="0.038554 -0.235262 0.523025" quat="0.860476 0.256014 0.371066 0.237377" material="leaf"/>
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
    <body name="avocado" pos="0.0399955 -0.340736 0.59567" quat="0.99813 -0.0504971 -0.0344437 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198353 0.0198353 0.0279689" pos="0 0 -0.00138856" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186304 0.0186304 0.0275314" pos="0 0 0.00182605" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0273575 0.0018964 -0.00217172 0.0445523" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0018964 -0.00217172 0.0445523 0.00758559 -0.00868689 0.0617472" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00758559 -0.00868689 0.0617472 0.0170676 -0.0195455 0.078942" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0724765 0.00641748 0.607375" xyaxes="-0.995651 0.0931569 0 -0.00312553 -0.0334053 0.999437" fovy="69.4"/>
  </worldbody>
</mujoco>
