<mujoco model="hard-v1-111">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.252871" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.252871 -0.00512871 -0.469595 0.46987" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00512871 -0.469595 0.46987 -0.0230565 -0.369733 0.556685" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0230565 -0.369733 0.556685 -0.07231 -0.305415 0.614006" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0230565 -0.369733 0.556685 -0.0314257 -0.286382 0.577368" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.00512871 -0.469595 0.46987 -0.0840782 -0.394262 0.580549" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0840782 -0.394262 0.580549 -0.0992174 -0.307002 0.650383" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0840782 -0.394262 0.580549 -0.0960872 -0.329794 0.663584" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.252871 -0.0748971 -0.542445 0.393499" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0748971 -0.542445 0.393499 -0.101451 -0.530855 0.520531" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.101451 -0.530855 0.520531 -0.118918 -0.484448 0.604364" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.101451 -0.530855 0.520531 -0.0926966 -0.536301 0.6167" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0748971 -0.542445 0.393499 -0.0779453 -0.573229 0.512519" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0779453 -0.573229 0.512519 -0.120358 -0.603995 0.58711" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0779453 -0.573229 0.512519 -0.103184 -0.616727 0.577343" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0748971 -0.542445 0.393499 -0.147912 -0.60704 0.469575" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.147912 -0.60704 0.469575 -0.21734 -0.606406 0.503352" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.147912 -0.60704 0.469575 -0.20238 -0.595394 0.523129" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.252871 -0.036441 -0.659218 0.504095" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.036441 -0.659218 0.504095 -0.0115868 -0.78549 0.645893" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0115868 -0.78549 0.645893 0.00863009 -0.905576 0.717751" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0115868 -0.78549 0.645893 0.0535242 -0.840917 0.766088" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.036441 -0.659218 0.504095 -0.00857048 -0.797197 0.679655" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.00857048 -0.797197 0.679655 0.0438136 -0.824296 0.80225" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.00857048 -0.797197 0.679655 0.0432507 -0.883623 0.778042" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.00857048 -0.797197 0.679655 -0.058951 -0.837257 0.80043" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.252871 0.0491218 -0.568112 0.400947" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0491218 -0.568112 0.400947 0.151451 -0.617964 0.471715" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.151451 -0.617964 0.471715 0.225659 -0.692408 0.488636" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.151451 -0.617964 0.471715 0.197141 -0.665058 0.544322" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.151451 -0.617964 0.471715 0.241216 -0.615685 0.511558" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0491218 -0.568112 0.400947 0.135376 -0.551387 0.486929" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.135376 -0.551387 0.486929 0.211856 -0.51624 0.511598" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.135376 -0.551387 0.486929 0.178127 -0.491586 0.53948" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.135376 -0.551387 0.486929 0.208986 -0.509394 0.517667" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.252871 0.0768718 -0.486071 0.46429" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0768718 -0.486071 0.46429 0.0948992 -0.389427 0.594199" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0948992 -0.389427 0.594199 0.0630784 -0.354396 0.702807" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0948992 -0.389427 0.594199 0.0840945 -0.341842 0.694483" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0768718 -0.486071 0.46429 0.192086 -0.454594 0.563079" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.192086 -0.454594 0.563079 0.294233 -0.429817 0.609334" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.192086 -0.454594 0.563079 0.264088 -0.390958 0.595945" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.192086 -0.454594 0.563079 0.268603 -0.379232 0.600194" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.0689859 -0.3609 0.682644 -0.00249748 -0.397449 0.673489" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.116768 0.03516 0.001" pos="0.0142894 -0.467474 0.730811" quat="0.498463 -0.18212 -0.135032 -0.83674" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0529693 0.0223547 0.001" pos="0.266159 -0.701442 0.434804" quat="0.885227 0.11959 0.429373 -0.133079" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115819 0.0487398 0.001" pos="-0.0835204 -0.722824 0.845539" quat="0.340012 0.505503 0.323149 0.724177" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0488671 0.0198424 0.001" pos="0.295587 -0.432351 0.594063" quat="0.982796 0.000271528 -0.076882 -0.167929" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0419362 0.0179954 0.001" pos="-0.0430716 -0.25719 0.621826" quat="0.863439 -0.106005 -0.13768 0.473582" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0700871 0.0219575 0.001" pos="0.164708 -0.602302 0.581538" quat="0.368132 0.562792 -0.0870995 0.734954" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.052142 0.0156626 0.001" pos="-0.236342 -0.547006 0.493606" quat="0.512222 0.0893502 0.202721 0.829788" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0995785 0.0392383 0.001" pos="-0.150934 -0.630877 0.644845" quat="0.495728 -0.0108175 -0.229474 -0.837543" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0562685 0.0253132 0.001" pos="0.289741 -0.669484 0.481474" quat="0.965687 0.22032 0.0714047 0.117509" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.123744 0.0414497 0.001" pos="0.0716212 -0.213324 0.529071" quat="0.931728 -0.0100244 0.175053 0.318024" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121341 0.0410345 0.001" pos="-0.29908 -0.682225 0.490596" quat="0.339718 0.0868034 0.0472954 -0.935318" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110035 0.0463925 0.001" pos="0.318826 -0.334217 0.498899" quat="0.841508 -0.103701 0.421538 0.321582" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0487027 0.0162607 0.001" pos="0.184739 -0.558512 0.54698" quat="0.864183 -0.0207924 -0.47361 -0.16867" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0683714 0.0271876 0.001" pos="0.2174 -0.559251 0.549233" quat="0.786252 0.0150388 -0.426299 0.447048" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0608633 0.0185532 0.001" pos="0.0250858 -0.950439 0.751282" quat="0.629256 0.00667796 0.224927 -0.743908" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.051028 0.0170468 0.001" pos="-0.120633 -0.426177 0.577553" quat="0.683053 -0.0709501 0.114306 0.717871" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120557 0.0480628 0.001" pos="0.0126383 -0.765782 0.864997" quat="0.305873 0.529536 0.0267586 0.79077" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118232 0.0383401 0.001" pos="-0.052676 -0.873724 0.81055" quat="-0.183061 -0.516045 0.377319 -0.746871" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0507225 0.0164402 0.001" pos="-0.245304 -0.565433 0.486591" quat="0.287454 -0.20868 0.133702 0.925174" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120092 0.0436472 0.001" pos="-0.0423968 -0.367669 0.72814" quat="0.118878 -0.12401 -0.229926 -0.957927" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0677397 0.0269916 0.001" pos="0.00501903 -0.90019 0.797388" quat="0.335617 -0.306988 0.224668 -0.861768" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0765528 0.0254068 0.001" pos="-0.048337 -0.237024 0.502806" quat="0.478549 -0.421672 0.188685 0.746714" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0990049 0.038076 0.001" pos="0.06315 -0.748558 0.820865" quat="0.750502 -0.168343 -0.523706 0.366251" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0710715 0.0219811 0.001" pos="0.236557 -0.554153 0.571177" quat="0.886319 0.0390913 -0.419034 -0.193186" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121814 0.0402808 0.001" pos="-0.0366544 -0.209191 0.464983" quat="0.538865 -0.436056 0.200207 0.692385" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.113971 0.0346395 0.001" pos="0.202847 -0.293049 0.63849" quat="0.583683 -0.0667602 -0.416853 0.693606" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0787443 0.0348985 0.001" pos="0.0161999 -0.250233 0.643441" quat="0.833048 -0.235999 -0.477913 0.148101" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0503326 0.0207815 0.001" pos="0.327013 -0.398356 0.58458" quat="0.980242 0.11204 0.0935853 -0.133472" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.079338 0.0347689 0.001" pos="-0.0673787 -0.247493 0.630279" quat="0.769314 -0.240369 0.0218354 0.591525" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108167 0.0339024 0.001" pos="0.256217 -0.720676 0.591229" quat="0.806244 0.18587 -0.554393 -0.0898368" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.10793 0.045527 0.001" pos="0.118825 -0.23164 0.661886" quat="0.792186 0.0866349 0.158508 0.582932" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0521933 0.0192406 0.001" pos="-0.137115 -0.305097 0.596253" quat="-0.00644996 -0.133162 -0.0657162 0.988892" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0502622 0.0164241 0.001" pos="0.0109321 -0.85791 0.760361" quat="0.904307 0.0890461 -0.249407 -0.334807" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.103031 0.0330978 0.001" pos="0.0429202 -0.895714 0.779593" quat="0.889898 -0.158105 -0.137619 -0.405148" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.04774 0.0159445 0.001" pos="0.324215 -0.473798 0.642546" quat="0.847669 -0.142806 -0.235891 -0.453231" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0965176 0.0330436 0.001" pos="0.0231329 -0.928683 0.786704" quat="0.662296 0.147115 -0.23655 -0.695532" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.083556 0.0272688 0.001" pos="0.257694 -0.731324 0.573327" quat="0.810159 -0.0784979 -0.502015 -0.292337" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.105836 0.03768 0.001" pos="-0.036807 -0.640274 0.618324" quat="0.74019 0.435229 -0.32956 -0.392536" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109642 0.0359783 0.001" pos="0.146674 -0.268389 0.73672" quat="0.911408 -0.0683987 -0.17668 0.365295" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0811915 0.0321807 0.001" pos="-0.00527509 -0.362606 0.716473" quat="0.121353 -0.130171 -0.197729 -0.963967" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0758605 0.0338626 0.001" pos="0.324271 -0.356718 0.532538" quat="0.898588 0.0567266 0.41932 0.116159" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100527 0.0317247 0.001" pos="0.127853 -0.411938 0.779225" quat="0.86686 0.169999 -0.421657 -0.204597" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0820007 0.0303987 0.001" pos="0.345766 -0.433008 0.588475" quat="0.877354 0.445214 -0.0651336 -0.166708" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0572295 0.0172875 0.001" pos="-0.0205581 -0.280344 0.645735" quat="0.727891 0.501271 -0.112315 0.45419" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.106408 0.0357311 0.001" pos="0.129511 -0.741676 0.49679" quat="0.58973 -0.164598 0.0584085 -0.788489" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0522382 0.0206629 0.001" pos="0.326603 -0.409866 0.579964" quat="0.974402 0.124157 0.10192 -0.157286" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.062507 0.0267599 0.001" pos="0.167108 -0.461136 0.477297" quat="0.72486 0.02281 0.209342 0.655922" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0909994 0.0337787 0.001" pos="0.146347 -0.842801 0.78275" quat="0.905194 0.405311 0.048681 -0.118226" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0969205 0.0310671 0.001" pos="0.0119521 -0.955016 0.623369" quat="0.733339 -0.0513073 0.484198 -0.474483" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0897572 0.0314897 0.001" pos="-0.196597 -0.538414 0.641571" quat="0.33777 -0.0685934 -0.514867 -0.784932" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0400411 0.0178063 0.001" pos="-0.102626 -0.344795 0.581829" quat="0.0791534 0.0267683 0.160568 -0.983482" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0739155 0.0243383 0.001" pos="-0.0610426 -0.630473 0.647827" quat="0.912464 -0.0309445 -0.36823 -0.175668" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.103147 0.0461615 0.001" pos="-0.297293 -0.57742 0.458411" quat="0.0397088 -0.271795 -0.159335 0.948242" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108739 0.0362964 0.001" pos="-0.00548422 -0.929045 0.744692" quat="0.65501 -0.0316421 -0.0703794 -0.75167" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0906395 0.0323459 0.001" pos="0.135821 -0.785083 0.779823" quat="0.985121 0.00523509 0.0254789 0.16988" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.102199 0.044433 0.001" pos="0.0119639 -0.97499 0.629391" quat="0.507249 0.519745 -0.0517938 -0.685479" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109807 0.0372673 0.001" pos="-0.0253678 -0.300368 0.721417" quat="0.788508 0.175929 -0.551664 0.207296" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0590258 0.0241687 0.001" pos="-0.0899117 -0.845338 0.705168" quat="0.245011 0.106226 0.0609129 -0.961756" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0757564 0.0262446 0.001" pos="0.0352547 -0.42833 0.747487" quat="0.367074 -0.460401 0.280272 -0.758113" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0712537 0.0296056 0.001" pos="0.223663 -0.539838 0.515943" quat="0.747813 0.333896 0.0591465 0.570781" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0869973 0.0357932 0.001" pos="0.0155228 -0.265594 0.686805" quat="0.511333 0.0735995 0.270344 0.812426" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0856488 0.0378471 0.001" pos="0.00946501 -0.901712 0.82722" quat="0.670484 -0.606496 0.0974579 -0.416072" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106279 0.0346876 0.001" pos="0.183371 -0.734571 0.564828" quat="0.709498 -0.0161036 -0.48841 -0.507748" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.05116 0.0225008 0.001" pos="-0.144572 -0.527072 0.647978" quat="0.457193 -0.311604 -0.164375 -0.816614" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0509577 0.0206295 0.001" pos="-0.0928026 -0.287669 0.613999" quat="0.620339 -0.337134 -0.0714436 0.704568" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.088439 0.0338541 0.001" pos="0.282837 -0.330457 0.518112" quat="0.780031 -0.129987 0.382359 0.477972" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.108141 0.0406123 0.001" pos="0.122176 -0.862524 0.677213" quat="0.959333 0.186314 0.127544 -0.16941" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0608997 0.0207741 0.001" pos="0.149755 -0.672997 0.599928" quat="0.148985 -0.43203 -0.132148 -0.879597" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114739 0.05 0.001" pos="-0.0632794 -0.858293 0.800119" quat="0.243764 -0.310597 -0.197897 -0.897187" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0688769 0.0206749 0.001" pos="0.173462 -0.445449 0.495475" quat="0.697688 0.0759827 0.143319 0.697795" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0811424 0.0354159 0.001" pos="0.30892 -0.409272 0.523833" quat="0.863904 0.3829 0.308618 -0.108686" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0949263 0.0338842 0.001" pos="0.11048 -0.941052 0.70292" quat="0.982361 -0.0134602 0.0640103 -0.175181" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.114878 0.0468872 0.001" pos="0.298241 -0.574908 0.410416" quat="0.785041 -0.461505 0.23358 0.340829" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.116442 0.0438496 0.001" pos="0.325854 -0.364125 0.489322" quat="0.883342 0.0807427 0.443953 0.126856" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110221 0.0405107 0.001" pos="-0.162064 -0.373526 0.640465" quat="0.218903 -0.158351 -0.160776 -0.949293" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0644991 0.0215765 0.001" pos="-0.251582 -0.534682 0.505147" quat="0.519978 0.119428 0.168647 0.828805" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120585 0.0487164 0.001" pos="0.320908 -0.329736 0.490325" quat="0.833834 0.182132 0.498429 0.152041" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0625589 0.0268581 0.001" pos="0.0790621 -0.817865 0.784756" quat="0.499729 0.777443 0.0364504 0.380166" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0557279 0.0215808 0.001" pos="0.231898 -0.356601 0.640763" quat="0.613977 0.177895 -0.411719 0.649517" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0640328 0.0228361 0.001" pos="0.236498 -0.708114 0.553118" quat="0.798007 -0.166183 -0.467301 -0.342341" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0972983 0.0346441 0.001" pos="0.36521 -0.414621 0.525398" quat="0.911569 0.0445749 0.40445 0.0589511" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110157 0.043125 0.001" pos="-0.227168 -0.555926 0.558001" quat="0.164513 0.00474711 0.24048 0.956599" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0713185 0.0258253 0.001" pos="0.188758 -0.710696 0.542959" quat="0.717364 -0.0590037 -0.470341 -0.510574" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.112675 0.0403256 0.001" pos="0.317248 -0.314052 0.501776" quat="0.815479 0.159675 0.514213 0.212327" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0646466 0.0210245 0.001" pos="0.321983 -0.4289 0.571937" quat="0.982857 0.021559 0.102171 -0.151949" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0485061 0.0179821 0.001" pos="0.0901392 -0.794497 0.783121" quat="0.899106 -0.078378 -0.234553 0.361179" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0869886 0.0339944 0.001" pos="-0.168768 -0.547794 0.666196" quat="0.424153 -0.273166 -0.183661 -0.843648" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123108 0.0446423 0.001" pos="0.239624 -0.533887 0.628469" quat="0.835207 0.0777241 -0.543543 0.0308049" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0731048 0.0315748 0.001" pos="0.346702 -0.419964 0.586143" quat="0.722329 -0.668639 0.155079 -0.0843387" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0892858 0.0377055 0.001" pos="0.014866 -0.233538 0.504888" quat="0.737536 -0.416315 0.171414 0.503329" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0413411 0.015484 0.001" pos="-0.0383547 -0.524634 0.625929" quat="0.366884 -0.920681 -0.127636 -0.0380913" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0731224 0.0326975 0.001" pos="-0.0962429 -0.535649 0.672407" quat="0.649976 -0.454081 -0.189327 -0.579221" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.106199 0.0385531 0.001" pos="-0.001597 -0.615576 0.628098" quat="0.900269 0.253644 -0.353241 0.0200405" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0702757 0.0213693 0.001" pos="0.0445993 -0.851934 0.857199" quat="0.562813 0.437206 -0.354362 0.605409" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100258 0.0309209 0.001" pos="-0.269543 -0.672501 0.433422" quat="0.316697 0.285141 0.0021567 -0.904651" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123443 0.0443275 0.001" pos="0.335786 -0.525937 0.684024" quat="0.822694 -0.215118 -0.246522 -0.464893" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0781125 0.0320129 0.001" pos="0.217964 -0.523464 0.617369" quat="0.743015 -0.402303 -0.338836 -0.413849" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0519082 0.0166016 0.001" pos="-0.0898941 -0.58576 0.634944" quat="0.771077 -0.0607564 -0.581628 0.251909" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0410228 0.0168977 0.001" pos="-0.0748898 -0.623747 0.604976" quat="0.773025 0.479353 -0.413009 -0.0455616" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0667802 0.02619 0.001" pos="-0.148104 -0.376357 0.658186" quat="0.215394 -0.302391 -0.400508 -0.83771" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0439762 0.015 0.001" pos="0.031723 -0.876056 0.77347" quat="0.592355 -0.403678 0.359422 -0.597474" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114728 0.0353552 0.001" pos="-0.0587943 -0.654576 0.574756" quat="0.791304 -0.16259 0.0208718 -0.589039" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0989451 0.0344099 0.001" pos="-0.249774 -0.510892 0.472041" quat="0.456983 -0.117157 0.117047 0.873922" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.102174 0.0340244 0.001" pos="0.283629 -0.718739 0.587002" quat="0.83058 -0.239795 -0.430429 -0.25955" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0445025 0.0184978 0.001" pos="-0.148556 -0.435476 0.588118" quat="0.500485 -0.0216937 0.236668 0.832486" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.116464 0.0430637 0.001" pos="-0.213446 -0.566321 0.659138" quat="-0.00138791 -0.201859 0.571097 -0.795675" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0783245 0.0238963 0.001" pos="-0.060923 -0.527316 0.65655" quat="0.861525 0.227815 -0.442961 -0.0982856" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0658962 0.0263167 0.001" pos="-0.0157142 -0.820463 0.856894" quat="0.0845018 0.353457 -0.152694 0.919028" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.068238 0.0207176 0.001" pos="-0.143408 -0.332554 0.709288" quat="0.231221 -0.411759 -0.261529 -0.84178" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0428029 0.0183149 0.001" pos="-0.169605 -0.627047 0.567501" quat="0.191644 0.193089 -0.0810199 -0.958867" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.041293 0.015 0.001" pos="0.0526861 -0.858936 0.698817" quat="0.945404 -0.285462 -0.101555 -0.120039" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0719932 0.029992 0.001" pos="0.339395 -0.378466 0.549641" quat="0.946143 0.108155 0.303665 -0.0300614" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0575774 0.0178885 0.001" pos="0.118973 -0.313659 0.71473" quat="0.874634 0.312381 -0.0505574 0.367258" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0780554 0.0255511 0.001" pos="-0.217442 -0.680969 0.52921" quat="0.484704 -0.259239 0.136231 -0.824195" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0412329 0.0165278 0.001" pos="-0.0535783 -0.283295 0.637176" quat="0.924385 -0.183087 -0.0278208 0.333494" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.11852 0.0473622 0.001" pos="-0.191249 -0.839305 0.782523" quat="0.0273676 0.0618656 0.297358 -0.952367" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0798229 0.027342 0.001" pos="0.200971 -0.783479 0.47926" quat="0.605216 0.0594377 0.00373291 -0.793831" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.052617 0.0184478 0.001" pos="0.303298 -0.378787 0.57319" quat="0.778006 -0.305166 0.0526505 0.546633" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.115016 0.0451667 0.001" pos="0.0282841 -0.243362 0.481137" quat="0.755044 0.38215 0.515026 0.13645" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0776901 0.0344947 0.001" pos="0.0550077 -0.883648 0.783552" quat="0.873002 0.082223 -0.47779 0.0531344" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.101012 0.0328313 0.001" pos="0.140588 -0.811194 0.743499" quat="0.975551 0.206918 0.0740524 0.00111773" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0878022 0.0367952 0.001" pos="-0.118564 -0.910347 0.76568" quat="0.432763 0.0262119 0.215186 -0.875057" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0725652 0.0299724 0.001" pos="0.133536 -0.819458 0.746952" quat="0.967535 0.227595 0.0730034 0.0821439" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.065467 0.021419 0.001" pos="-0.0163451 -0.518364 0.617553" quat="0.98246 -0.127283 -0.0961744 0.0965543" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0432202 0.017851 0.001" pos="0.0119594 -0.849195 0.803528" quat="0.148783 -0.375692 -0.123815 -0.906305" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.11196 0.0378654 0.001" pos="0.192086 -0.814766 0.484151" quat="0.577319 0.18569 -0.215572 -0.765343" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0607135 0.0272816 0.001" pos="0.112996 -0.879573 0.739605" quat="0.920711 -0.212206 0.24105 -0.22171" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0832549 0.0362508 0.001" pos="-0.284956 -0.57552 0.473731" quat="0.23867 -0.151066 0.560479 0.778511" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0442095 0.0181034 0.001" pos="0.0796302 -0.779517 0.803977" quat="0.913016 0.000464036 -0.0955901 0.396566" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0749135 0.0252049 0.001" pos="-0.036428 -0.586716 0.617776" quat="0.872349 0.213223 -0.408541 0.163211" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0845424 0.0271901 0.001" pos="-0.0246744 -0.912063 0.845019" quat="0.234143 -0.322476 -0.205927 -0.893745" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.100859 0.0378263 0.001" pos="-0.179454 -0.560623 0.659502" quat="0.374279 -0.29452 -0.101352 -0.873442" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.113627 0.041335 0.001" pos="0.170612 -0.83023 0.781467" quat="0.993834 0.0720053 0.0791941 -0.0289492" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.117151 0.05 0.001" pos="0.245269 -0.58221 0.635338" quat="0.823982 -0.0560946 -0.441776 0.350345" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0912374 0.0353153 0.001" pos="0.110956 -0.427608 0.586077" quat="0.432545 0.103377 -0.349478 0.824672" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.103927 0.042087 0.001" pos="-0.125537 -0.425818 0.711966" quat="0.455388 -0.373101 -0.272673 -0.760964" material="leaf"/>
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
    <body name="avocado" pos="0.0154497 -0.382034 0.56479" quat="0.993352 0.0622861 -0.0968133 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019853 0.019853 0.0314194" pos="0 0 -0.00046457" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194815 0.0194815 0.031273" pos="0 0 0.000610942" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298839 0.000386928 -0.000180919 0.0569819" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000386928 -0.000180919 0.0569819 0.00154771 -0.000723676 0.0840798" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00154771 -0.000723676 0.0840798 0.00348235 -0.00162827 0.111178" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0362915 5.44702e-05 0.546983" xyaxes="-0.990955 -0.134192 0 -0.00619086 0.0457171 0.998935" fovy="69.4"/>
  </worldbody>
</mujoco>
