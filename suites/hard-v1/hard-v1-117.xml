<mujoco model="hard-v1-117">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.27959" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.27959 -0.0590004 -0.538569 0.449895" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0590004 -0.538569 0.449895 -0.0841217 -0.570442 0.590426" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0841217 -0.570442 0.590426 -0.0895223 -0.531338 0.700182" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0841217 -0.570442 0.590426 -0.146369 -0.560507 0.652019" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0841217 -0.570442 0.590426 -0.101473 -0.620095 0.680533" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0590004 -0.538569 0.449895 -0.162157 -0.55659 0.524469" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.162157 -0.55659 0.524469 -0.198073 -0.538298 0.600584" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.162157 -0.55659 0.524469 -0.247103 -0.539822 0.54995" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0590004 -0.538569 0.449895 -0.153895 -0.6037 0.521563" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.153895 -0.6037 0.521563 -0.23035 -0.586632 0.555053" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.153895 -0.6037 0.521563 -0.246942 -0.590806 0.554594" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.153895 -0.6037 0.521563 -0.205882 -0.610523 0.588279" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.27959 0.00839887 -0.601364 0.430468" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00839887 -0.601364 0.430468 0.0952306 -0.659316 0.52059" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0952306 -0.659316 0.52059 0.176658 -0.658246 0.587855" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0952306 -0.659316 0.52059 0.172991 -0.672142 0.554868" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00839887 -0.601364 0.430468 -0.0502014 -0.718731 0.470217" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0502014 -0.718731 0.470217 -0.0626896 -0.804229 0.484737" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0502014 -0.718731 0.470217 -0.0643655 -0.794127 0.541416" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00839887 -0.601364 0.430468 -0.00115087 -0.560758 0.536229" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.00115087 -0.560758 0.536229 0.0294813 -0.543873 0.620177" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.00115087 -0.560758 0.536229 -0.0111183 -0.550442 0.608105" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.00115087 -0.560758 0.536229 0.00397824 -0.55946 0.619231" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.27959 0.123483 -0.574609 0.496541" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.123483 -0.574609 0.496541 0.136725 -0.565334 0.697712" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.136725 -0.565334 0.697712 0.0980093 -0.596176 0.835125" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.136725 -0.565334 0.697712 0.175755 -0.595184 0.81145" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.136725 -0.565334 0.697712 0.199185 -0.583878 0.841261" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.123483 -0.574609 0.496541 0.229771 -0.494015 0.63498" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.229771 -0.494015 0.63498 0.26578 -0.382252 0.730567" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.229771 -0.494015 0.63498 0.256054 -0.441643 0.751672" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.229771 -0.494015 0.63498 0.315342 -0.498779 0.727121" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.123483 -0.574609 0.496541 0.285052 -0.603333 0.560286" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.285052 -0.603333 0.560286 0.365296 -0.663832 0.595587" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.285052 -0.603333 0.560286 0.405905 -0.554647 0.58003" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.285052 -0.603333 0.560286 0.39338 -0.587916 0.553932" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.27959 0.0572156 -0.509537 0.454517" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0572156 -0.509537 0.454517 0.152939 -0.513353 0.545913" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.152939 -0.513353 0.545913 0.238381 -0.505346 0.575695" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.152939 -0.513353 0.545913 0.243815 -0.526002 0.597282" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.0572156 -0.509537 0.454517 0.163034 -0.491412 0.520614" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.163034 -0.491412 0.520614 0.22449 -0.447819 0.538099" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.163034 -0.491412 0.520614 0.256958 -0.491456 0.540611" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.27959 -0.0186542 -0.465245 0.52181" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.0186542 -0.465245 0.52181 -0.103003 -0.39466 0.621697" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.103003 -0.39466 0.621697 -0.166654 -0.367724 0.716131" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.103003 -0.39466 0.621697 -0.161975 -0.333491 0.657209" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.103003 -0.39466 0.621697 -0.181532 -0.323756 0.662408" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.0069282" fromto="-0.0186542 -0.465245 0.52181 -0.0461526 -0.33354 0.652814" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.0461526 -0.33354 0.652814 -0.0408538 -0.286028 0.670975" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.0461526 -0.33354 0.652814 -0.0576042 -0.306303 0.738461" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="-0.0186542 -0.465245 0.52181 -0.112229 -0.410287 0.637826" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.112229 -0.410287 0.637826 -0.137592 -0.408372 0.735272" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="-0.112229 -0.410287 0.637826 -0.15311 -0.404762 0.725783" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="0.01 -0.5 0.27959 -0.0262204 -0.337258 0.720245" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0766644 0.0332547 0.001" pos="0.432802 -0.618506 0.627964" quat="0.909592 -0.280357 -0.261688 0.159881" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0508573 0.0175104 0.001" pos="-0.194058 -0.359339 0.609064" quat="-0.0304809 0.259537 -0.116768 -0.958163" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.10783 0.0438771 0.001" pos="0.465806 -0.532454 0.684942" quat="0.774127 0.380216 -0.398277 0.312313" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0522529 0.0206551 0.001" pos="-0.0917561 -0.367368 0.758908" quat="0.903695 -0.113303 -0.280383 0.303123" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.120198 0.0476255 0.001" pos="0.308935 -0.32174 0.720281" quat="0.834558 -0.0222319 0.117267 0.537836" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106926 0.0379268 0.001" pos="-0.00170917 -0.612309 0.706192" quat="0.915241 -0.104734 -0.24731 -0.300336" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0791659 0.0246493 0.001" pos="0.275319 -0.40927 0.543636" quat="0.85997 0.0137727 -0.0457535 0.508103" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0583838 0.023591 0.001" pos="-0.0343691 -0.506231 0.606824" quat="0.409771 0.0802586 -0.344975 0.840618" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.098141 0.0335678 0.001" pos="-0.161674 -0.240259 0.594516" quat="0.703124 -0.0207952 0.370519 0.606547" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0508518 0.020798 0.001" pos="0.417349 -0.528872 0.542006" quat="0.833624 -0.043923 0.080972 0.544597" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101401 0.0335028 0.001" pos="0.34379 -0.502921 0.797461" quat="0.741143 -0.572343 0.00556189 -0.350856" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108458 0.0421149 0.001" pos="0.299096 -0.586055 0.514446" quat="0.899962 0.0090357 0.247189 -0.359006" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.117274 0.0380189 0.001" pos="-0.115547 -0.457456 0.721388" quat="0.724829 0.240304 -0.204277 0.612494" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0609873 0.0224535 0.001" pos="-0.14701 -0.270506 0.689366" quat="0.792718 -0.127043 -0.354609 0.479282" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0706111 0.0253199 0.001" pos="-0.195019 -0.470289 0.53651" quat="0.576965 0.160914 0.274179 0.752359" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0902423 0.0338511 0.001" pos="0.00700729 -0.498574 0.700979" quat="0.976204 -0.035485 -0.101747 0.188184" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0548278 0.0204912 0.001" pos="0.308876 -0.348009 0.691312" quat="0.77646 0.471515 0.392531 0.143886" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0532086 0.022689 0.001" pos="0.258773 -0.394442 0.797311" quat="0.397447 -0.539139 -0.326054 -0.667124" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112836 0.0353372 0.001" pos="-0.0342071 -0.42393 0.671133" quat="0.843576 -0.0169914 0.0168325 0.536477" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.119707 0.0421091 0.001" pos="0.0334116 -0.883088 0.5228" quat="0.926113 0.0566526 0.0409131 -0.370718" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0795857 0.0329599 0.001" pos="0.089975 -0.591757 0.617189" quat="0.975868 0.0935405 -0.111843 -0.162551" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116203 0.0397731 0.001" pos="0.146308 -0.699701 0.812604" quat="0.612336 -0.168584 -0.00265159 -0.77241" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0489245 0.0202605 0.001" pos="-0.0259823 -0.499381 0.552733" quat="0.546525 -0.14529 -0.259306 0.782919" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.120789 0.05 0.001" pos="-0.115781 -0.613211 0.773367" quat="0.713338 -0.32215 -0.418224 -0.46093" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0696363 0.0311169 0.001" pos="-0.172776 -0.61736 0.606966" quat="0.660073 -0.308208 -0.123807 -0.673783" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0499393 0.0217597 0.001" pos="0.356681 -0.726345 0.583488" quat="0.656297 -0.113481 0.256395 -0.700469" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0573086 0.0193419 0.001" pos="0.21887 -0.715269 0.573884" quat="0.785449 0.418277 -0.112448 -0.44212" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119636 0.05 0.001" pos="-0.207887 -0.49023 0.659142" quat="0.226603 0.00164345 -0.134355 0.964675" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0562052 0.0192951 0.001" pos="0.244674 -0.577293 0.811974" quat="0.99193 -0.00437904 -0.00426437 0.126636" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0678512 0.0276578 0.001" pos="0.0654682 -0.549583 0.637939" quat="0.968899 -0.145749 -0.198741 -0.0222106" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0656812 0.0214863 0.001" pos="-0.150525 -0.640548 0.628711" quat="0.848694 0.096954 -0.48736 -0.181102" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0831574 0.0353116 0.001" pos="-0.150932 -0.467046 0.68167" quat="0.566157 0.395256 0.215333 0.690558" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.11265 0.0464719 0.001" pos="0.389734 -0.384684 0.760965" quat="0.984424 0.128185 -0.120173 0.00597082" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0684021 0.022643 0.001" pos="-0.13354 -0.741355 0.51264" quat="0.0449253 -0.141515 -0.166026 -0.97488" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0620686 0.0244712 0.001" pos="0.226063 -0.38014 0.501266" quat="0.686241 -0.198182 0.150857 0.683403" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.111188 0.0364768 0.001" pos="0.247121 -0.758813 0.563005" quat="0.844738 0.272998 -0.0403387 -0.458544" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0692989 0.0276242 0.001" pos="0.464755 -0.587104 0.529142" quat="0.866345 0.313847 0.236811 -0.308005" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0998275 0.0384015 0.001" pos="-0.31111 -0.685327 0.566151" quat="0.377801 0.279027 -0.606806 -0.641247" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0816579 0.0364661 0.001" pos="-0.00497715 -0.250973 0.594762" quat="0.805321 -0.223396 0.308848 0.454055" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.109944 0.0399192 0.001" pos="0.144893 -0.684728 0.891186" quat="0.509473 -0.152226 -0.142724 -0.834802" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0946381 0.0375752 0.001" pos="-0.126866 -0.70118 0.615254" quat="0.582918 0.117092 0.0765192 -0.800401" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116605 0.0448136 0.001" pos="0.260011 -0.462267 0.419793" quat="0.829225 -0.294481 0.389524 0.271915" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0468058 0.0192917 0.001" pos="-0.0441063 -0.502218 0.593789" quat="0.46111 -0.039568 -0.120458 0.878238" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0686597 0.0297511 0.001" pos="-0.286033 -0.651653 0.596646" quat="0.451694 -0.249682 -0.0853189 -0.852263" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0739462 0.0323485 0.001" pos="0.230179 -0.52813 0.676502" quat="0.717271 0.0621806 -0.693563 0.0250104" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0890661 0.0276752 0.001" pos="0.00658861 -0.504208 0.685069" quat="0.94601 0.242372 -0.0431968 0.210841" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116832 0.0445843 0.001" pos="0.0580406 -0.253047 0.750392" quat="0.941632 0.203686 -0.0754064 0.257206" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0845567 0.0375613 0.001" pos="-0.0503249 -0.635869 0.640916" quat="0.493213 -0.244612 0.0780985 -0.831148" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0560634 0.017992 0.001" pos="-0.0267459 -0.516917 0.650731" quat="0.106884 0.329246 0.31501 0.883709" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0860142 0.0281176 0.001" pos="0.306622 -0.493593 0.51428" quat="0.939466 -0.252775 0.158682 -0.168309" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116833 0.0488257 0.001" pos="0.49238 -0.611573 0.637713" quat="0.917198 0.184996 -0.351856 -0.0268541" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0741808 0.0272388 0.001" pos="0.456717 -0.574007 0.511854" quat="0.878602 -0.202459 0.432373 -0.0110461" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0563555 0.0247403 0.001" pos="-0.0548017 -0.469039 0.697964" quat="0.861698 0.0277416 0.0343089 0.5055" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0770939 0.0309086 0.001" pos="-0.235656 -0.458977 0.54348" quat="0.598534 -0.0279986 -0.0803739 0.796563" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.049884 0.0193545 0.001" pos="0.329251 -0.490474 0.650744" quat="0.959526 -0.150943 0.223064 0.0822733" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0690658 0.0232164 0.001" pos="-0.0395301 -0.59367 0.725539" quat="0.923372 0.0656898 -0.343193 0.159024" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0709124 0.0296619 0.001" pos="-0.0143234 -0.509893 0.641243" quat="0.953324 0.0950319 -0.0337476 0.284613" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0513072 0.0191234 0.001" pos="0.287348 -0.485159 0.570695" quat="0.875255 0.285717 0.298546 0.251327" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117787 0.05 0.001" pos="0.25589 -0.43036 0.671925" quat="0.75998 0.236208 -0.355328 0.490284" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0715782 0.0286223 0.001" pos="-0.0967645 -0.243891 0.693785" quat="0.45332 0.199927 0.433093 0.752968" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0951927 0.0340803 0.001" pos="0.0235474 -0.668693 0.807699" quat="0.295461 0.234016 -0.457684 -0.805273" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0600975 0.0264699 0.001" pos="0.187467 -0.417533 0.73088" quat="0.257567 0.188386 0.205925 0.925076" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.12033 0.0418043 0.001" pos="-0.136888 -0.645467 0.739037" quat="0.459615 -0.327313 -0.0172227 -0.825423" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0910008 0.0286146 0.001" pos="-0.232944 -0.515096 0.567369" quat="0.477877 -0.173343 -0.379902 0.772826" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0740242 0.0284331 0.001" pos="0.186409 -0.696037 0.639569" quat="0.405456 -0.641069 -0.185712 -0.624618" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.089522 0.0400307 0.001" pos="-0.17456 -0.263166 0.584579" quat="0.501572 -0.401726 0.0480247 0.76468" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0910026 0.0286358 0.001" pos="-0.303986 -0.502177 0.46881" quat="0.0560125 -0.478073 -0.273863 0.832651" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0559642 0.019162 0.001" pos="0.148461 -0.609443 0.883799" quat="0.14689 -0.347901 0.130701 -0.916682" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0811811 0.0247866 0.001" pos="0.353464 -0.732082 0.662316" quat="0.630665 -0.201876 -0.335574 -0.669998" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110072 0.0462437 0.001" pos="-0.0931808 -0.277739 0.737611" quat="0.795684 0.258959 -0.107621 0.536885" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.040166 0.015 0.001" pos="0.00496015 -0.497053 0.635986" quat="0.49664 0.17635 0.0132214 0.84975" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0804209 0.034703 0.001" pos="0.354159 -0.395946 0.725425" quat="0.969117 -0.237534 -0.0647206 0.0142062" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0579698 0.0258867 0.001" pos="-0.259572 -0.575791 0.597957" quat="0.259039 0.0272338 -0.119239 -0.958092" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0555005 0.0176507 0.001" pos="-0.113128 -0.354747 0.74718" quat="0.847555 0.136352 -0.223082 0.461837" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.090428 0.0310843 0.001" pos="-0.179674 -0.465409 0.633371" quat="0.533123 -0.139976 -0.121802 0.82544" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0959853 0.0361322 0.001" pos="0.142851 -0.692749 0.820974" quat="0.811878 0.0572751 -0.134422 -0.565247" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0979325 0.0424803 0.001" pos="0.278726 -0.590793 0.628531" quat="0.792835 -0.301497 -0.116549 -0.516652" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0497977 0.0218418 0.001" pos="-0.118718 -0.424748 0.710256" quat="0.733797 -0.22139 -0.345958 -0.541149" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.123718 0.0395843 0.001" pos="0.065614 -0.256188 0.77781" quat="0.884663 -0.401876 -0.209785 0.108888" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.071028 0.0248533 0.001" pos="0.202785 -0.504131 0.866948" quat="0.704625 0.213547 -0.0772068 0.672265" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119998 0.0401553 0.001" pos="0.253295 -0.766994 0.564936" quat="0.884611 -0.0361585 0.11438 -0.450636" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10895 0.0369601 0.001" pos="0.0711769 -0.702578 0.781502" quat="0.56451 0.137889 -0.152103 -0.799487" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0731158 0.0289078 0.001" pos="-0.232233 -0.541708 0.483381" quat="0.38385 -0.318912 0.0237354 0.866251" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116972 0.0371686 0.001" pos="0.0358933 -0.701937 0.7976" quat="0.414719 0.254543 -0.378923 -0.787168" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0645681 0.0265933 0.001" pos="0.066551 -0.515044 0.607898" quat="0.949614 -0.0375431 -0.106528 0.292362" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0970917 0.0394816 0.001" pos="-0.115013 -0.514914 0.729644" quat="0.743786 0.00817664 -0.218215 -0.631742" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102921 0.0438431 0.001" pos="0.463816 -0.598094 0.65665" quat="0.91415 0.0132943 -0.373798 -0.156294" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0409224 0.015 0.001" pos="-0.192512 -0.285943 0.623607" quat="0.553101 -0.289511 0.224188 0.748333" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101978 0.034569 0.001" pos="-0.302083 -0.644219 0.535524" quat="0.0975259 0.229776 -0.244234 -0.937039" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0933164 0.0315436 0.001" pos="-0.0176585 -0.205627 0.739598" quat="0.826862 0.0263291 0.0115373 0.56167" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.122821 0.0415866 0.001" pos="0.189427 -0.691525 0.740932" quat="0.815841 0.206468 -0.240519 -0.483659" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0910983 0.0300942 0.001" pos="0.126216 -0.694019 0.821853" quat="0.69161 0.349476 -0.344113 -0.530215" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0834596 0.037309 0.001" pos="0.260668 -0.642389 0.795455" quat="0.963955 -0.0446625 0.0955797 -0.244254" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0883037 0.0299458 0.001" pos="0.171827 -0.388592 0.779295" quat="0.298031 0.0592596 -0.266754 0.914608" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117572 0.0384069 0.001" pos="0.311089 -0.643922 0.810097" quat="0.951353 -0.173144 0.13183 -0.218104" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0897343 0.0276032 0.001" pos="0.0839882 -0.586211 0.849898" quat="0.137813 0.290328 -0.374329 0.869825" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0768843 0.0336603 0.001" pos="0.248226 -0.684634 0.538202" quat="0.949974 -0.0200289 0.275824 -0.145153" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105765 0.0356254 0.001" pos="0.229896 -0.424635 0.427866" quat="0.831408 -0.0163641 0.485765 0.269304" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0490321 0.018736 0.001" pos="0.279107 -0.507079 0.526314" quat="0.830785 0.357508 0.385698 -0.18227" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0696445 0.0280594 0.001" pos="-0.114396 -0.840572 0.428431" quat="0.11909 0.424719 -0.265045 -0.857428" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0684366 0.0293462 0.001" pos="0.185931 -0.402748 0.754357" quat="0.268114 0.176706 0.16795 0.932032" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0689129 0.0252908 0.001" pos="-0.266686 -0.570658 0.571521" quat="0.146122 0.0829096 -0.266248 -0.94915" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0735792 0.027292 0.001" pos="0.34179 -0.410252 0.703608" quat="0.958944 0.277523 -0.0117304 0.0571837" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0477904 0.0188003 0.001" pos="0.449231 -0.577467 0.540726" quat="0.908209 -0.141975 0.366919 -0.142725" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0786122 0.0243899 0.001" pos="0.0143253 -0.362777 0.745637" quat="0.887895 -0.254345 -0.214458 -0.317741" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.124591 0.0475667 0.001" pos="-0.0937574 -0.650883 0.648222" quat="0.330088 -0.209428 0.122276 -0.912267" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.103474 0.0452306 0.001" pos="-0.320396 -0.630494 0.538227" quat="0.39021 -0.162389 0.445888 -0.789018" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.114023 0.0361795 0.001" pos="0.0343452 -0.806146 0.623628" quat="0.927494 -0.149285 -0.326945 -0.102841" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0783102 0.0241481 0.001" pos="0.126172 -0.524592 0.887941" quat="0.764772 0.256964 -0.181087 0.562406" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.106016 0.0392872 0.001" pos="0.324441 -0.48201 0.523259" quat="0.811354 -0.462114 0.170761 0.314637" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0526744 0.0165429 0.001" pos="-0.196048 -0.553438 0.616723" quat="0.713561 0.100912 -0.302133 0.62399" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0914117 0.0335735 0.001" pos="0.289063 -0.540375 0.495289" quat="0.892058 -0.163986 0.408964 -0.100452" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0898767 0.039043 0.001" pos="0.0233476 -0.362898 0.758666" quat="0.908497 -0.193841 -0.234164 -0.286751" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0814342 0.0282818 0.001" pos="-0.271937 -0.46647 0.500672" quat="0.541094 -0.089903 0.303751 0.779019" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0493012 0.0171367 0.001" pos="-0.0241 -0.504051 0.635849" quat="0.323292 0.42089 0.495498 0.687616" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0505488 0.0204362 0.001" pos="0.248876 -0.493408 0.78631" quat="0.356025 -0.580821 0.180221 -0.709517" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0493945 0.0222201 0.001" pos="-0.213445 -0.488379 0.540561" quat="0.584362 0.143104 0.113378 0.790689" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.104701 0.0356123 0.001" pos="-0.250185 -0.311812 0.579252" quat="0.0372207 -0.36077 -0.156221 0.918725" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0951511 0.0380999 0.001" pos="0.258658 -0.663241 0.518802" quat="0.945799 -0.142514 0.291093 0.0204829" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109682 0.0483703 0.001" pos="0.181754 -0.465631 0.85115" quat="0.651607 0.285625 -0.0212971 0.702405" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0675312 0.0224103 0.001" pos="-0.139095 -0.308417 0.748723" quat="0.00466164 -0.0715688 0.0757133 -0.994547" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0969315 0.0303493 0.001" pos="0.294373 -0.442664 0.504545" quat="0.831215 -0.285847 0.229118 0.418184" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0778264 0.0255203 0.001" pos="0.0260346 -0.632314 0.792261" quat="0.246103 0.032732 0.0788753 -0.965474" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0662444 0.0252075 0.001" pos="-0.223215 -0.323937 0.598246" quat="0.0445965 -0.383238 -0.113463 0.915569" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0864975 0.0370197 0.001" pos="0.323683 -0.391748 0.637736" quat="0.936387 0.0698207 0.233764 0.252308" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0575834 0.0243334 0.001" pos="-0.194837 -0.674108 0.621497" quat="0.755771 -0.0699377 -0.247022 -0.602411" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.09799 0.0307383 0.001" pos="0.136194 -0.498127 0.863319" quat="0.200829 0.517161 0.400971 0.728996" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0493346 0.0184845 0.001" pos="-0.177183 -0.418026 0.642009" quat="0.255634 0.0120855 0.161603 -0.953095" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0934747 0.0403405 0.001" pos="-0.247283 -0.434834 0.689344" quat="0.102708 0.118195 -0.310784 -0.937494" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0931985 0.0322352 0.001" pos="0.194361 -0.557683 0.585967" quat="0.81636 -0.0586492 -0.118818 0.562138" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0430224 0.0190004 0.001" pos="-0.255836 -0.619984 0.508583" quat="0.28645 0.295109 0.141425 -0.900476" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.114438 0.0391367 0.001" pos="0.321568 -0.496088 0.602156" quat="0.872178 0.366916 -0.317184 -0.0638171" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.106462 0.0430784 0.001" pos="0.412495 -0.553847 0.679352" quat="0.896622 -0.309838 0.273966 -0.158151" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.119044 0.05 0.001" pos="-0.173851 -0.36319 0.734572" quat="0.148609 -0.157569 0.141768 -0.965914" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0447747 0.0191377 0.001" pos="-0.244202 -0.577629 0.503627" quat="0.287346 0.289913 0.0558122 -0.91119" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0661457 0.0258439 0.001" pos="-0.165529 -0.562115 0.629818" quat="0.802603 -0.0790424 -0.506065 0.305743" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0807231 0.0336061 0.001" pos="-0.301446 -0.609342 0.587054" quat="0.442106 -0.143831 -0.154777 -0.871722" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.124823 0.05 0.001" pos="0.404374 -0.519026 0.455556" quat="0.81894 0.145 0.532217 0.158296" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0867451 0.0373411 0.001" pos="-0.296277 -0.58379 0.47917" quat="0.156052 -0.36751 0.317184 0.86022" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0775254 0.0245779 0.001" pos="0.0346059 -0.534334 0.817314" quat="0.314052 0.0771567 -0.0580991 0.94448" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0737498 0.0287943 0.001" pos="-0.305834 -0.575285 0.493652" quat="0.274526 0.306191 0.153133 -0.898572" material="leaf"/>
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
    <body name="avocado" pos="-0.0151572 -0.342213 0.590003" quat="0.999923 0.00267309 -0.0121046 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218771 0.0218771 0.0324207" pos="0 0 -0.00300837" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0194914 0.0194914 0.0314729" pos="0 0 0.00395621" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0334291 -0.000878608 0.000628035 0.0657671" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000878608 0.000628035 0.0657671 -0.00351443 0.00251214 0.0981051" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00351443 0.00251214 0.0981051 -0.00790747 0.00565232 0.130443" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0243014 -0.0521756 0.591584" xyaxes="-0.990872 0.134805 0 -0.000727833 -0.00534988 0.999985" fovy="69.4"/>
  </worldbody>
</mujoco>
