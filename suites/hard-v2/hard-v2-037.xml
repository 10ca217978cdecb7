<mujoco model="hard-v2-037">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305859" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305859 -0.0258759 -0.604223 0.51174" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0258759 -0.604223 0.51174 -0.0286401 -0.588946 0.683753" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0286401 -0.588946 0.683753 0.00126629 -0.575126 0.806307" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0286401 -0.588946 0.683753 -0.00499553 -0.564401 0.781738" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0258759 -0.604223 0.51174 -0.127004 -0.696375 0.604061" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.127004 -0.696375 0.604061 -0.215154 -0.755195 0.638645" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.127004 -0.696375 0.604061 -0.140752 -0.756045 0.690887" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.305859 0.070119 -0.542921 0.499922" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.070119 -0.542921 0.499922 0.152173 -0.481242 0.617918" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.152173 -0.481242 0.617918 0.173783 -0.405766 0.702377" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.152173 -0.481242 0.617918 0.187957 -0.46261 0.733049" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.152173 -0.481242 0.617918 0.222327 -0.468602 0.688934" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.070119 -0.542921 0.499922 0.0593203 -0.567805 0.632356" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0593203 -0.567805 0.632356 0.0159881 -0.578973 0.722674" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0593203 -0.567805 0.632356 0.021324 -0.611876 0.723265" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.305859 -0.0232855 -0.449519 0.454365" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0232855 -0.449519 0.454365 0.0178411 -0.382897 0.552237" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0178411 -0.382897 0.552237 0.00220839 -0.326721 0.608842" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0178411 -0.382897 0.552237 0.0808686 -0.344019 0.619623" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0178411 -0.382897 0.552237 0.0382126 -0.354248 0.637944" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0232855 -0.449519 0.454365 -0.0785696 -0.412593 0.53135" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0785696 -0.412593 0.53135 -0.118498 -0.366184 0.545115" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0785696 -0.412593 0.53135 -0.109796 -0.402394 0.584328" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0232855 -0.449519 0.454365 0.0103657 -0.412363 0.570522" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0103657 -0.412363 0.570522 0.0245226 -0.347142 0.6195" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0103657 -0.412363 0.570522 0.0318766 -0.344332 0.613778" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.16612 -0.432529 0.672429 -0.0376645 -0.335979 0.63829" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0923204 0.0320321 0.001" pos="0.0978587 -0.455506 0.789275" quat="0.0996486 0.273297 -0.210803 0.933242" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114455 0.046887 0.001" pos="0.0385301 -0.225126 0.628671" quat="0.691601 -0.151373 -0.101197 0.698951" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0931192 0.0379628 0.001" pos="0.181629 -0.570119 0.719086" quat="0.553024 -0.497937 0.205838 -0.635495" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.113145 0.0467918 0.001" pos="-0.11508 -0.529091 0.836917" quat="0.118716 0.237731 0.101397 0.958702" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0992624 0.0306032 0.001" pos="0.00554862 -0.253122 0.606562" quat="0.620051 -0.0679096 -0.0808636 0.777422" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0706991 0.022168 0.001" pos="-0.0319698 -0.641059 0.695294" quat="0.398733 0.124491 -0.119509 -0.900684" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0998168 0.038455 0.001" pos="-0.0458719 -0.279166 0.575898" quat="0.437811 -0.00866126 0.22023 0.871633" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0405641 0.017653 0.001" pos="0.0408269 -0.659442 0.70851" quat="0.78098 0.13519 -0.0795207 -0.604542" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10813 0.0445025 0.001" pos="-0.10513 -0.283011 0.634918" quat="0.51147 0.541002 -0.00684963 0.667584" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0891887 0.0294565 0.001" pos="-0.0739667 -0.605636 0.684257" quat="0.1738 0.035225 0.440343 -0.880143" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0673618 0.0279159 0.001" pos="0.0657926 -0.546952 0.779925" quat="0.768478 0.46021 -0.221386 0.385534" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104682 0.0330468 0.001" pos="-0.0752281 -0.671257 0.730261" quat="0.819726 -0.255981 -0.505737 0.082177" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0772863 0.0276836 0.001" pos="0.08502 -0.544928 0.79188" quat="0.966129 0.190474 0.046477 0.167791" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0664399 0.0296954 0.001" pos="0.162752 -0.387645 0.740382" quat="0.596937 -0.0842631 -0.278933 0.747504" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0667823 0.023541 0.001" pos="0.0224682 -0.365166 0.662105" quat="-0.162725 -0.563895 0.23265 -0.775511" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.065757 0.0224112 0.001" pos="-0.172647 -0.415097 0.538639" quat="0.064102 0.120897 0.119738 -0.98333" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0705464 0.0274665 0.001" pos="0.0118618 -0.317216 0.647976" quat="0.472302 0.232136 -0.386789 0.757257" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0486513 0.0160206 0.001" pos="0.17219 -0.519121 0.750185" quat="0.602548 -0.218771 -0.134749 -0.755592" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.051808 0.0184082 0.001" pos="0.233504 -0.447187 0.673573" quat="0.949005 0.251944 0.0949048 0.164033" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.11017 0.0437603 0.001" pos="-0.0783278 -0.322395 0.673561" quat="0.256139 0.189508 -0.361909 0.876071" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0923658 0.0339959 0.001" pos="0.294647 -0.453366 0.725359" quat="0.988556 0.140039 0.041562 0.0376615" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.055586 0.0223516 0.001" pos="0.139573 -0.501351 0.760454" quat="0.349722 -0.256359 -0.1928 -0.880229" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0449939 0.0150036 0.001" pos="-0.167297 -0.411875 0.570079" quat="0.069152 0.126481 -0.0858036 -0.985829" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0739433 0.0294223 0.001" pos="-0.0765833 -0.304314 0.583485" quat="0.184694 -0.088617 0.0060877 0.978774" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.124668 0.05 0.001" pos="0.169575 -0.393637 0.787372" quat="0.565742 0.164025 -0.503797 0.63184" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0651292 0.0262692 0.001" pos="-0.0264545 -0.288364 0.600338" quat="0.408335 -0.123163 0.0200837 0.904262" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0498922 0.0156464 0.001" pos="-0.200538 -0.744019 0.673635" quat="0.0254868 -0.0808194 0.279068 -0.956525" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117119 0.0399319 0.001" pos="0.171203 -0.32406 0.602824" quat="0.718528 0.115098 0.39988 0.557285" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120669 0.0451706 0.001" pos="-0.232284 -0.698269 0.77268" quat="0.0164809 0.402982 0.496965 0.768349" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0589259 0.0248033 0.001" pos="0.0369736 -0.299641 0.558893" quat="0.735737 -0.12867 0.340762 0.570979" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0834396 0.0374545 0.001" pos="0.0315698 -0.488748 0.731215" quat="0.844447 0.156157 0.141016 0.492584" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111184 0.0350759 0.001" pos="0.0298904 -0.470213 0.785127" quat="0.742738 -0.0585448 -0.376577 0.550547" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106135 0.0319233 0.001" pos="0.0990513 -0.312151 0.674127" quat="0.889086 0.318535 -0.265256 0.194168" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.085881 0.0353637 0.001" pos="-0.202443 -0.821181 0.650986" quat="0.425678 0.0631638 0.199724 -0.880295" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0962464 0.0425218 0.001" pos="-0.203088 -0.835492 0.573993" quat="0.657026 0.136317 0.234229 -0.70347" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.106993 0.0465982 0.001" pos="0.180745 -0.535057 0.770232" quat="0.536814 -0.357555 -0.322171 -0.692959" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112894 0.0404922 0.001" pos="-0.181887 -0.504974 0.594527" quat="0.445506 0.0587041 -0.263818 -0.85351" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0913774 0.0341972 0.001" pos="-0.209061 -0.408614 0.550808" quat="0.0171442 0.13433 -0.0546966 -0.989277" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0896821 0.0308273 0.001" pos="-0.0287102 -0.656044 0.670748" quat="0.417541 0.142148 -0.165358 -0.882106" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0860894 0.035805 0.001" pos="0.116726 -0.264734 0.57208" quat="0.78469 -0.292434 0.0648594 0.542713" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121553 0.039857 0.001" pos="-0.00595088 -0.346778 0.706655" quat="0.184024 0.527926 -0.150883 0.815269" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.109276 0.0385368 0.001" pos="-0.103928 -0.508509 0.64264" quat="0.688685 -0.165946 -0.233853 -0.665948" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0877892 0.0362899 0.001" pos="-0.0746297 -0.619673 0.825581" quat="0.314697 -0.285638 -0.117842 -0.897491" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0555325 0.0190593 0.001" pos="0.0219939 -0.628152 0.77523" quat="0.828254 -0.246266 -0.0730377 -0.49801" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.067416 0.0285523 0.001" pos="-0.0846295 -0.784427 0.62434" quat="0.878211 0.125845 0.00964247 -0.46132" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0702405 0.0248176 0.001" pos="-0.0799089 -0.573174 0.815667" quat="0.0152287 -0.275017 0.0763493 -0.958282" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0881385 0.0392845 0.001" pos="0.0235214 -0.47965 0.785626" quat="0.795573 0.0910701 0.0228032 0.59854" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106659 0.0408368 0.001" pos="0.0604991 -0.360053 0.701494" quat="0.807609 -0.266028 -0.463829 -0.248715" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0923366 0.0297252 0.001" pos="-0.289589 -0.705534 0.593266" quat="0.123918 -0.223713 -0.255549 0.932358" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.105282 0.031993 0.001" pos="0.0188021 -0.726668 0.694066" quat="0.687261 -0.0745118 0.211025 -0.691078" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0797966 0.0272292 0.001" pos="0.0956823 -0.583539 0.80742" quat="0.998929 -0.0115297 -0.0053659 -0.0444859" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0882217 0.030371 0.001" pos="0.0391255 -0.27302 0.549042" quat="0.732273 -0.0106952 0.108795 0.67218" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0988577 0.0375035 0.001" pos="0.0588904 -0.401524 0.689299" quat="0.772141 -0.296056 -0.50312 -0.251036" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0696766 0.0251271 0.001" pos="0.272491 -0.464256 0.728423" quat="0.933716 -0.356838 0.028997 0.000678259" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0636358 0.021981 0.001" pos="-0.0206947 -0.488108 0.783623" quat="0.635704 0.0254661 -0.0178842 0.771305" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0723036 0.026358 0.001" pos="-0.0698594 -0.331071 0.599924" quat="0.812968 0.0698391 -0.194426 0.54443" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0839227 0.0257066 0.001" pos="0.0481198 -0.667007 0.660797" quat="0.676981 -0.129198 0.0231746 -0.724202" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0721577 0.0267413 0.001" pos="0.100045 -0.381646 0.742095" quat="0.165179 0.222948 -0.0881505 0.956681" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0623097 0.0214828 0.001" pos="0.0707173 -0.57897 0.787404" quat="0.988336 -0.113421 -0.0257965 -0.0982971" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0579917 0.02602 0.001" pos="0.139046 -0.320878 0.582104" quat="0.932413 0.170668 0.296812 0.115674" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.04476 0.015 0.001" pos="0.200352 -0.430416 0.749892" quat="0.819197 -0.226322 -0.38626 -0.358468" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.104922 0.0414205 0.001" pos="-0.0164126 -0.520753 0.785748" quat="0.436177 0.369211 0.00904331 0.82058" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0549651 0.019323 0.001" pos="0.203008 -0.434899 0.758877" quat="0.833193 -0.121031 -0.439046 -0.313656" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0509165 0.0200413 0.001" pos="0.00141797 -0.665641 0.694816" quat="0.423082 0.373076 -0.331215 -0.756381" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.123633 0.0434464 0.001" pos="0.118844 -0.567944 0.80992" quat="0.90644 -0.176438 -0.382054 -0.035659" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.11917 0.0363624 0.001" pos="-0.332669 -0.690511 0.641414" quat="0.249031 0.00699574 -0.0142331 0.968366" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0543918 0.0213142 0.001" pos="-0.0650207 -0.327965 0.625986" quat="0.0596557 -0.109657 -0.409838 -0.903576" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109646 0.0490379 0.001" pos="0.231425 -0.347958 0.718914" quat="0.720414 0.132288 -0.0421571 0.679505" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0614819 0.0226702 0.001" pos="0.0630598 -0.534195 0.795683" quat="0.940509 -0.182936 -0.0424411 0.283153" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0761556 0.0253902 0.001" pos="0.201909 -0.505679 0.769666" quat="0.511932 -0.354863 -0.398268 -0.673335" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0404536 0.015 0.001" pos="0.0093748 -0.528576 0.726593" quat="0.829148 -0.227694 -0.0870566 0.503081" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0482449 0.0190402 0.001" pos="0.240251 -0.410288 0.680105" quat="0.821303 -0.0194274 0.0305811 0.569341" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0666471 0.0274463 0.001" pos="0.00975824 -0.281459 0.625244" quat="0.583447 -0.0823729 -0.133856 0.796798" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0642084 0.0220844 0.001" pos="0.247998 -0.417163 0.717846" quat="0.989301 -0.0179364 -0.13971 -0.0379927" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123729 0.0434686 0.001" pos="0.0347877 -0.448842 0.740649" quat="0.694219 -0.111709 -0.407291 0.582833" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0612402 0.0202888 0.001" pos="0.0252899 -0.296046 0.559304" quat="0.424035 -0.548664 -0.175644 0.698793" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.051285 0.0216626 0.001" pos="0.139296 -0.350924 0.688349" quat="0.473091 -0.126687 -0.00979091 0.871802" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0665988 0.0240694 0.001" pos="-0.104454 -0.479087 0.595416" quat="0.656754 -0.0694838 -0.279201 -0.697061" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0727053 0.0302145 0.001" pos="0.245709 -0.393773 0.659426" quat="0.837074 -0.135336 0.0116322 0.529959" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0496181 0.0219027 0.001" pos="-0.0760427 -0.358504 0.615142" quat="0.834756 -0.218306 -0.400301 0.308682" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0589764 0.0234775 0.001" pos="-0.0757733 -0.786456 0.698471" quat="0.961187 0.0947147 -0.117704 -0.230856" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0823018 0.0320258 0.001" pos="0.0744451 -0.362874 0.701524" quat="0.790773 -0.362232 -0.40186 -0.286312" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0537332 0.0182699 0.001" pos="-0.0723053 -0.548833 0.742633" quat="0.26698 0.234955 0.0733015 0.931743" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.114776 0.0344615 0.001" pos="0.268455 -0.367485 0.708631" quat="0.909416 -0.0279149 0.0282142 0.41399" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.059539 0.0188666 0.001" pos="-0.0306228 -0.329418 0.634436" quat="0.320248 0.149853 -0.295252 0.887588" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.101256 0.0355556 0.001" pos="-0.0455886 -0.260938 0.58661" quat="0.392885 -0.212052 -0.125724 0.885928" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0814678 0.0251085 0.001" pos="-0.0803183 -0.299318 0.587328" quat="0.774529 0.193947 -0.164319 0.579215" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0806245 0.0314927 0.001" pos="-0.0727697 -0.726511 0.744441" quat="0.917992 0.0505 -0.367545 0.140185" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0636528 0.0225494 0.001" pos="-0.244161 -0.798493 0.579737" quat="0.362088 0.429524 0.0550353 -0.825453" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0448255 0.015 0.001" pos="0.09818 -0.384471 0.658489" quat="0.78768 -0.198828 -0.308176 -0.49503" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100915 0.0375721 0.001" pos="0.0586629 -0.654538 0.803769" quat="0.884408 -0.0962869 -0.13908 -0.434981" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0740564 0.0255088 0.001" pos="0.0777352 -0.317009 0.644823" quat="0.937794 -0.163768 -0.296977 0.0743464" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0938377 0.0357158 0.001" pos="0.000135116 -0.469909 0.797973" quat="0.718288 0.0662983 -0.0284832 0.691994" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0625589 0.0272124 0.001" pos="-0.0706971 -0.613207 0.790456" quat="0.191467 -0.295564 0.0895991 -0.931641" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117759 0.0486077 0.001" pos="0.0685186 -0.423651 0.755329" quat="0.165107 0.270729 0.0617201 0.946381" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0714877 0.0318786 0.001" pos="-0.0319103 -0.507923 0.734411" quat="0.420215 0.215662 0.269273 0.839286" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103935 0.0312409 0.001" pos="-0.0513904 -0.242906 0.547127" quat="0.438782 -0.275736 0.00341118 0.855236" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0688413 0.0227678 0.001" pos="-0.274118 -0.733316 0.588769" quat="0.142744 -0.271144 0.147855 0.940342" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0741512 0.0223664 0.001" pos="-0.0423429 -0.409096 0.633802" quat="0.873199 0.221478 -0.424771 0.0896712" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0572823 0.0222588 0.001" pos="0.0315016 -0.299276 0.569293" quat="0.692046 -0.289011 0.163266 0.641007" material="leaf"/>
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
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0175764 -0.347642 0.533752" quat="0.997647 -0.000607503 -0.0685528 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019567 0.019567 0.0259126" pos="0 0 -0.00520845" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153614 0.0153614 0.0242716" pos="0 0 0.00684947" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029121 -0.000622152 0.00128154 0.0548529" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000622152 0.00128154 0.0548529 -0.00248861 0.00512618 0.0805848" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00248861 0.00512618 0.0805848 -0.00559937 0.0115339 0.106317" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0097426 0.0506027 0.5258" xyaxes="-0.994841 0.101449 0 0.00710065 0.0696314 0.997548" fovy="69.4"/>
  </worldbody>
</mujoco>
