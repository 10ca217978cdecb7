<mujoco model="hard-v1-121">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.332668" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.332668 0.1345 -0.439151 0.569314" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.1345 -0.439151 0.569314 0.288602 -0.337209 0.652166" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.288602 -0.337209 0.652166 0.314603 -0.304761 0.687312" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.288602 -0.337209 0.652166 0.357563 -0.3303 0.717078" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.1345 -0.439151 0.569314 0.176547 -0.432003 0.7333" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.176547 -0.432003 0.7333 0.151131 -0.419073 0.848965" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.176547 -0.432003 0.7333 0.186654 -0.385412 0.839633" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.176547 -0.432003 0.7333 0.16156 -0.399572 0.835289" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.1345 -0.439151 0.569314 0.242116 -0.475505 0.734977" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.242116 -0.475505 0.734977 0.257211 -0.515865 0.87752" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.242116 -0.475505 0.734977 0.350627 -0.467331 0.807623" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.242116 -0.475505 0.734977 0.277493 -0.475254 0.874536" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.332668 -0.0453795 -0.463785 0.522146" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0453795 -0.463785 0.522146 -0.0502655 -0.369857 0.631404" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0502655 -0.369857 0.631404 -0.102049 -0.322667 0.698404" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0502655 -0.369857 0.631404 -0.0887236 -0.286841 0.691766" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0502655 -0.369857 0.631404 -0.0412341 -0.327557 0.712767" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0453795 -0.463785 0.522146 -0.102073 -0.342203 0.592067" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.102073 -0.342203 0.592067 -0.176401 -0.268823 0.602444" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.102073 -0.342203 0.592067 -0.135479 -0.282809 0.683282" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.332668 -0.0859431 -0.573205 0.536025" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0859431 -0.573205 0.536025 -0.183404 -0.662977 0.604194" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.183404 -0.662977 0.604194 -0.278348 -0.677404 0.640919" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.183404 -0.662977 0.604194 -0.266231 -0.708646 0.626597" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.183404 -0.662977 0.604194 -0.221672 -0.703979 0.693489" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0859431 -0.573205 0.536025 -0.125022 -0.54279 0.693254" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.125022 -0.54279 0.693254 -0.187995 -0.560973 0.767822" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.125022 -0.54279 0.693254 -0.136948 -0.493858 0.799884" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0859431 -0.573205 0.536025 -0.224292 -0.588317 0.602353" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.224292 -0.588317 0.602353 -0.299779 -0.545457 0.672716" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.224292 -0.588317 0.602353 -0.328113 -0.646318 0.633854" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.332668 0.0619281 -0.573915 0.544566" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0619281 -0.573915 0.544566 0.158017 -0.578915 0.683486" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.158017 -0.578915 0.683486 0.174925 -0.545373 0.807603" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.158017 -0.578915 0.683486 0.218813 -0.633874 0.76205" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.158017 -0.578915 0.683486 0.19499 -0.548934 0.785208" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0619281 -0.573915 0.544566 0.137836 -0.660387 0.6347" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.137836 -0.660387 0.6347 0.164066 -0.739953 0.713553" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.137836 -0.660387 0.6347 0.168151 -0.738559 0.672826" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.130213 -0.521494 0.739662 -0.0229679 -0.390143 0.69138" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0792581 0.0241794 0.001" pos="-0.0687863 -0.545397 0.827323" quat="0.634097 -0.664884 -0.0673057 -0.388999" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119017 0.0469358 0.001" pos="-0.412051 -0.652899 0.530034" quat="-0.0465009 0.426161 -0.158679 -0.889407" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0456274 0.0183454 0.001" pos="-0.282132 -0.630814 0.664978" quat="0.37663 0.367949 0.101112 0.844121" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0442423 0.015 0.001" pos="0.112193 -0.689946 0.711405" quat="0.0609272 -0.444967 -0.118686 -0.885554" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0581098 0.0242454 0.001" pos="0.39231 -0.375915 0.676805" quat="0.928343 0.104804 0.121794 -0.335204" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0905818 0.0375229 0.001" pos="0.0778935 -0.769111 0.670602" quat="0.388628 0.00515109 -0.238693 -0.889925" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0638632 0.0214606 0.001" pos="0.212773 -0.479518 0.812923" quat="0.88659 -0.0420809 -0.252698 -0.385139" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0643197 0.0233301 0.001" pos="0.334498 -0.293855 0.782146" quat="0.281521 0.538068 0.0139756 0.794377" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0478288 0.0163046 0.001" pos="0.184873 -0.600346 0.833175" quat="0.752671 -0.137182 -0.220185 -0.605134" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.108993 0.0381504 0.001" pos="-0.0392656 -0.225612 0.743268" quat="0.68729 0.529912 0.110271 0.484423" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0582298 0.0247161 0.001" pos="-0.359848 -0.621019 0.685772" quat="0.133862 0.426956 0.0154803 0.894175" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117745 0.05 0.001" pos="-0.054624 -0.307926 0.782934" quat="0.840377 -0.303348 -0.381554 -0.236988" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0808985 0.026248 0.001" pos="0.34373 -0.46281 0.903166" quat="-0.0515691 0.679252 0.089869 0.726554" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112763 0.0492172 0.001" pos="-0.375528 -0.663048 0.751307" quat="0.00465236 -0.560731 0.109955 -0.820651" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0477223 0.0208865 0.001" pos="-0.186787 -0.505809 0.72441" quat="0.18231 0.0398096 0.181845 0.965459" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.120386 0.05 0.001" pos="0.325835 -0.613989 0.818136" quat="0.81385 0.334207 -0.154252 -0.449623" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0760721 0.0292363 0.001" pos="-0.0791647 -0.235882 0.618278" quat="0.78142 -0.29442 -0.135152 0.533324" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0862479 0.0324592 0.001" pos="-0.23254 -0.512638 0.803051" quat="0.022846 -0.126055 0.184204 -0.974504" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108055 0.0379164 0.001" pos="-0.321411 -0.765134 0.574815" quat="0.498938 -0.117274 0.627725 -0.585891" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.096827 0.041802 0.001" pos="-0.142344 -0.324874 0.760462" quat="0.104005 0.192613 -0.414646 0.883262" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0945045 0.0387441 0.001" pos="-0.319874 -0.588144 0.616811" quat="0.349152 -0.267958 -0.422196 0.792491" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0977225 0.0372782 0.001" pos="0.192291 -0.655969 0.805378" quat="0.582016 0.522353 -0.592475 -0.193336" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0637201 0.0217523 0.001" pos="0.39517 -0.408177 0.78091" quat="0.882104 -0.0693585 0.157878 0.438356" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0971149 0.029529 0.001" pos="0.147254 -0.700123 0.804817" quat="0.462345 -0.109534 -0.346379 -0.808864" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0974379 0.0361762 0.001" pos="0.102173 -0.432525 0.889955" quat="0.134293 -0.334234 0.184613 -0.914424" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0768064 0.0250588 0.001" pos="0.131131 -0.505245 0.8557" quat="0.506845 0.329225 -0.624956 -0.494114" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109652 0.0420961 0.001" pos="-0.334356 -0.743166 0.564117" quat="0.645573 0.0777872 0.326114 -0.686174" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.051915 0.0163884 0.001" pos="0.113847 -0.545669 0.834935" quat="-0.0238627 -0.207483 0.122271 -0.970274" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0413399 0.0169499 0.001" pos="0.107315 -0.410289 0.846098" quat="0.116033 -0.0716225 -0.232233 -0.963055" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0511399 0.0179944 0.001" pos="0.337198 -0.500341 0.869211" quat="0.963709 0.184159 -0.0405577 -0.188961" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.101744 0.0326432 0.001" pos="-0.331583 -0.624809 0.744941" quat="0.366741 -0.438284 0.0414446 -0.819567" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124299 0.0390734 0.001" pos="-0.199803 -0.841207 0.683771" quat="0.704857 0.28579 -0.200835 -0.617386" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0993681 0.0420108 0.001" pos="0.239928 -0.714548 0.743492" quat="0.880542 -0.275242 -0.371007 -0.106028" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0789932 0.0342768 0.001" pos="-0.149536 -0.239356 0.638548" quat="0.322565 -0.266134 0.127685 0.899345" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0772919 0.0341166 0.001" pos="-0.233867 -0.493284 0.733686" quat="0.356208 -0.00176706 0.100374 0.928998" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0744373 0.0297199 0.001" pos="-0.318788 -0.46232 0.645772" quat="0.61286 0.13466 0.393419 0.671931" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0712515 0.023734 0.001" pos="0.196507 -0.574115 0.877742" quat="0.393478 0.00818891 -0.185053 -0.900479" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0479297 0.0177796 0.001" pos="0.251459 -0.53766 0.76471" quat="0.815653 -0.561601 -0.0039609 0.138922" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104731 0.0324349 0.001" pos="-0.0506441 -0.237864 0.591259" quat="0.718385 0.205179 0.491678 0.447299" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0423572 0.015 0.001" pos="0.130226 -0.744784 0.627215" quat="0.450262 0.315848 -0.0723785 -0.832025" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0644224 0.0284374 0.001" pos="0.266729 -0.547552 0.757255" quat="0.992965 0.0938383 0.0612707 0.0382133" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0547627 0.0189149 0.001" pos="0.241751 -0.673623 0.713108" quat="0.756856 0.417709 0.0456074 -0.500608" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0617053 0.0253945 0.001" pos="0.314811 -0.467945 0.870551" quat="0.947569 0.01088 -0.173639 0.268037" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.102429 0.0456531 0.001" pos="-0.267073 -0.825637 0.616501" quat="0.662833 -0.23889 0.297116 -0.644443" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0680274 0.0218219 0.001" pos="0.411744 -0.46751 0.753239" quat="0.931469 -0.149979 0.327156 0.0533066" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0923931 0.028913 0.001" pos="-0.319771 -0.58642 0.645577" quat="0.438655 0.165217 0.197729 0.860923" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.082891 0.0367502 0.001" pos="0.157665 -0.30201 0.828278" quat="0.583483 -0.373705 -0.344359 0.633489" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102251 0.0445074 0.001" pos="-0.213806 -0.414795 0.769256" quat="0.39813 0.0834749 0.352588 0.842737" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.065574 0.0264849 0.001" pos="0.0832199 -0.375712 0.848574" quat="0.275283 -0.0529162 -0.172698 0.944243" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0578395 0.019834 0.001" pos="-0.141583 -0.231055 0.631855" quat="0.640334 0.379506 0.0394798 0.666625" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0967979 0.0366782 0.001" pos="-0.312074 -0.774771 0.608587" quat="0.551398 0.0222982 0.198179 -0.810055" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.059286 0.0243762 0.001" pos="-0.253536 -0.493735 0.674793" quat="0.797715 0.0145335 -0.211364 0.564593" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.119014 0.0412963 0.001" pos="-0.303828 -0.594004 0.709072" quat="0.188034 0.180214 0.280197 -0.923935" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0645352 0.0240882 0.001" pos="0.325572 -0.542118 0.850286" quat="0.965862 0.129315 -0.0463129 -0.219644" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108042 0.0342321 0.001" pos="-0.279201 -0.506025 0.71584" quat="0.214746 -0.131935 0.0262365 0.967362" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0447134 0.0153659 0.001" pos="-0.239856 -0.535709 0.7524" quat="0.242717 -0.0826908 0.210626 0.943338" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.114462 0.045281 0.001" pos="-0.352234 -0.70997 0.542272" quat="0.0420147 0.436523 -0.211843 -0.873387" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.12385 0.0373323 0.001" pos="0.043546 -0.534114 0.832041" quat="0.0464754 0.194613 0.109648 0.973624" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0575963 0.0202028 0.001" pos="0.139553 -0.767276 0.645719" quat="0.554379 0.32896 -0.0667458 -0.761573" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0711157 0.0235136 0.001" pos="-0.0755374 -0.223772 0.692419" quat="0.914866 -0.0417114 -0.103456 0.388043" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.062514 0.0219188 0.001" pos="0.42423 -0.32976 0.677535" quat="0.955854 0.12796 0.262632 -0.0315166" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0406713 0.0172544 0.001" pos="0.25397 -0.655098 0.727354" quat="0.928011 -0.0615142 0.28278 -0.234622" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0731405 0.0254014 0.001" pos="0.306721 -0.453342 0.915047" quat="0.8678 -0.166688 -0.312297 0.348726" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0761778 0.0289038 0.001" pos="0.348096 -0.527954 0.867858" quat="0.729696 -0.138921 -0.412497 -0.527343" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0726339 0.024029 0.001" pos="0.223724 -0.403775 0.845533" quat="0.511651 0.147129 -0.131692 0.836196" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.104598 0.038387 0.001" pos="0.373 -0.478264 0.778175" quat="0.999893 -0.00590476 0.0063273 -0.0118344" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0486906 0.0181878 0.001" pos="-0.263339 -0.660365 0.702615" quat="0.352759 0.10231 -0.190329 0.910422" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0867287 0.0388519 0.001" pos="-0.131957 -0.198253 0.564567" quat="0.771657 -0.102199 0.139837 0.612003" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.105759 0.0448249 0.001" pos="-0.153463 -0.376595 0.776231" quat="0.655608 -0.0424141 0.101047 0.747107" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0866175 0.0375203 0.001" pos="0.167371 -0.497304 0.921228" quat="0.149451 0.188723 -0.257194 0.935895" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0553049 0.0187004 0.001" pos="-0.199993 -0.251886 0.540307" quat="0.305607 -0.463278 0.21801 0.802776" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0628125 0.0205786 0.001" pos="-0.194572 -0.606628 0.695647" quat="0.415059 -0.169316 0.639515 -0.624563" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.10696 0.0361896 0.001" pos="0.119854 -0.283497 0.83461" quat="0.470749 0.0673455 0.167295 0.863639" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0443372 0.015 0.001" pos="-0.356824 -0.616121 0.666021" quat="0.366927 0.138263 -0.545989 0.740367" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0648006 0.0213852 0.001" pos="0.224865 -0.575278 0.82289" quat="0.577913 -0.0237128 0.0177514 -0.81556" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0455221 0.0175991 0.001" pos="-0.0761212 -0.498206 0.750384" quat="0.875161 -0.422818 -0.190351 0.138147" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124128 0.0378719 0.001" pos="0.409328 -0.430802 0.874689" quat="0.930689 0.328038 0.0532904 0.152867" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0587767 0.0232338 0.001" pos="-0.0739355 -0.257473 0.709279" quat="0.93904 0.13656 -0.200608 0.24354" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0658804 0.0277634 0.001" pos="-0.356172 -0.660384 0.708396" quat="0.416204 -0.391556 -0.483078 -0.663396" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113018 0.0391855 0.001" pos="0.132883 -0.631845 0.850979" quat="0.444988 -0.298867 -0.213646 -0.816713" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121508 0.0499519 0.001" pos="0.18736 -0.290991 0.867785" quat="0.739062 -0.281017 -0.334527 0.512746" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0935834 0.0343771 0.001" pos="-0.29298 -0.728004 0.591376" quat="0.644437 0.247598 -0.0606433 -0.720915" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0711466 0.0272105 0.001" pos="0.315266 -0.399398 0.739512" quat="0.853515 0.106233 0.173806 0.479603" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0662983 0.0228824 0.001" pos="-0.202823 -0.29587 0.64023" quat="0.0704291 -0.0325984 0.215131 0.973497" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106238 0.0342173 0.001" pos="0.307757 -0.690287 0.702006" quat="0.929003 0.0613833 0.248919 -0.26688" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0911663 0.0275975 0.001" pos="-0.0360219 -0.258647 0.741831" quat="0.880618 0.00848658 -0.280587 0.381721" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0576169 0.0239575 0.001" pos="0.0876089 -0.453343 0.856945" quat="0.248195 -0.0319709 -0.0973143 -0.963279" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0696097 0.0210572 0.001" pos="0.321122 -0.335156 0.786976" quat="0.0381079 -0.592923 -0.0148417 -0.80422" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0681543 0.0229627 0.001" pos="-0.137831 -0.297205 0.629715" quat="0.235254 -0.323708 -0.169511 0.90063" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11368 0.0468714 0.001" pos="-0.236887 -0.812006 0.633485" quat="0.618041 0.0905414 0.07188 -0.7776" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0705252 0.0231036 0.001" pos="-0.236649 -0.605862 0.718709" quat="0.352179 0.121193 0.249289 -0.893945" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0568826 0.0209899 0.001" pos="0.0294721 -0.32 0.723285" quat="0.913593 0.39644 -0.0463771 0.0776637" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0496144 0.0157992 0.001" pos="0.203124 -0.432644 0.880535" quat="0.773771 -0.169492 -0.291588 -0.536216" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0419064 0.015 0.001" pos="0.218401 -0.577179 0.825948" quat="0.866824 -0.361402 -0.0439094 -0.3407" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0895727 0.0334725 0.001" pos="-0.188027 -0.288265 0.649826" quat="0.210225 -0.211456 0.157994 0.941345" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.053706 0.0186865 0.001" pos="-0.129187 -0.316102 0.729347" quat="0.191905 -0.348446 -0.177571 -0.900126" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0608452 0.0236822 0.001" pos="-0.219108 -0.73763 0.599958" quat="0.548445 -0.101181 0.384103 -0.735824" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0958765 0.0305021 0.001" pos="-0.188439 -0.230432 0.603377" quat="0.270273 -0.350038 -0.38108 0.811914" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.079675 0.0357106 0.001" pos="-0.267951 -0.292879 0.600684" quat="0.127214 -0.0177941 0.208673 -0.969513" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0425828 0.0162816 0.001" pos="0.161155 -0.333987 0.83505" quat="0.397369 -0.347405 -0.500067 0.686542" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118804 0.0358689 0.001" pos="-0.36932 -0.635772 0.552069" quat="0.219527 -0.334459 0.130297 0.907176" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138493 -0.336699 0.3" quat="0.952179 0 0 -0.30554" material="board"/>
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
    <body name="avocado" pos="-0.0284925 -0.376699 0.571115" quat="0.997871 0.0650559 -0.00449772 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214678 0.0214678 0.0316901" pos="0 0 -0.00313806" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0189837 0.0189837 0.0307014" pos="0 0 0.00412677" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328282 0.000734639 0.000253473 0.0621984" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000734639 0.000253473 0.0621984 0.00293856 0.00101389 0.0915687" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00293856 0.00101389 0.0915687 0.00661175 0.00228126 0.120939" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0304864 -0.0841681 0.529078" xyaxes="-0.999977 -0.00681576 0 -0.000969436 0.142231 0.989833" fovy="69.4"/>
  </worldbody>
</mujoco>
