<mujoco model="hard-v1-189">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277103" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277103 -0.050651 -0.517771 0.516493" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.050651 -0.517771 0.516493 -0.159625 -0.50096 0.639726" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.159625 -0.50096 0.639726 -0.242919 -0.439185 0.695638" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.159625 -0.50096 0.639726 -0.250613 -0.468945 0.689221" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.159625 -0.50096 0.639726 -0.207029 -0.435142 0.722531" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.050651 -0.517771 0.516493 -0.0156163 -0.495413 0.669069" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0156163 -0.495413 0.669069 -0.0423949 -0.462568 0.770759" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0156163 -0.495413 0.669069 0.00703345 -0.436041 0.750044" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0156163 -0.495413 0.669069 0.0244715 -0.521606 0.77783" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.050651 -0.517771 0.516493 -0.000668104 -0.534313 0.703452" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.000668104 -0.534313 0.703452 -0.0189614 -0.565718 0.850844" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.000668104 -0.534313 0.703452 0.0820066 -0.510101 0.798421" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.277103 -0.0649576 -0.640303 0.535481" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0649576 -0.640303 0.535481 -0.0831687 -0.662465 0.729711" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0831687 -0.662465 0.729711 -0.0680276 -0.704997 0.867312" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0831687 -0.662465 0.729711 -0.112968 -0.606427 0.871107" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0831687 -0.662465 0.729711 -0.138943 -0.632149 0.870387" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0649576 -0.640303 0.535481 -0.121994 -0.782239 0.672373" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.121994 -0.782239 0.672373 -0.124238 -0.912771 0.761557" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.121994 -0.782239 0.672373 -0.207545 -0.815256 0.772753" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0649576 -0.640303 0.535481 -0.134274 -0.596032 0.699253" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.134274 -0.596032 0.699253 -0.129141 -0.559673 0.804607" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.134274 -0.596032 0.699253 -0.192277 -0.52112 0.801104" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.134274 -0.596032 0.699253 -0.162065 -0.531324 0.800681" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.277103 0.100208 -0.678102 0.492534" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.100208 -0.678102 0.492534 0.124935 -0.804437 0.639067" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.124935 -0.804437 0.639067 0.145658 -0.840155 0.754388" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.124935 -0.804437 0.639067 0.121065 -0.851149 0.766554" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.124935 -0.804437 0.639067 0.148016 -0.931536 0.716153" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.100208 -0.678102 0.492534 0.151906 -0.841703 0.594871" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.151906 -0.841703 0.594871 0.148493 -0.969062 0.637991" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.151906 -0.841703 0.594871 0.21349 -0.971595 0.613459" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.277103 0.0746874 -0.470203 0.447223" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0746874 -0.470203 0.447223 0.0553636 -0.454394 0.571565" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0553636 -0.454394 0.571565 0.0692923 -0.453021 0.652737" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0553636 -0.454394 0.571565 0.0125796 -0.424094 0.652428" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0553636 -0.454394 0.571565 0.052084 -0.387284 0.64105" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0746874 -0.470203 0.447223 0.0582462 -0.392188 0.545085" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0582462 -0.392188 0.545085 0.025332 -0.343932 0.61793" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0582462 -0.392188 0.545085 0.0801774 -0.339275 0.62257" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0582462 -0.392188 0.545085 0.0909418 -0.33767 0.594978" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.000332708 -0.45535 0.723709 0.0108264 -0.401196 0.680881" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0775336 0.0237792 0.001" pos="-0.265368 -0.388523 0.626963" quat="0.534823 -0.131999 0.421647 0.720246" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0918172 0.0296585 0.001" pos="-0.211455 -0.89528 0.702193" quat="0.522327 0.174291 -0.04674 -0.833434" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0722298 0.0231379 0.001" pos="0.253201 -0.953507 0.666954" quat="0.843029 -0.360203 -0.284184 -0.280704" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0862434 0.0290147 0.001" pos="-0.0963563 -0.544895 0.765751" quat="0.223412 -0.361272 0.464796 -0.776875" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0508741 0.0201752 0.001" pos="-0.196659 -0.568663 0.842496" quat="0.262001 -0.410825 0.140159 -0.861936" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0526817 0.0166237 0.001" pos="0.102076 -0.91333 0.753012" quat="0.533913 0.270613 -0.280694 -0.750277" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0579348 0.0214141 0.001" pos="0.270888 -0.987023 0.655731" quat="0.930192 -0.168033 -0.281806 -0.164603" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0829796 0.0336555 0.001" pos="0.0111026 -0.647271 0.793214" quat="0.780049 -0.0655002 0.00935639 -0.62221" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0796328 0.0287288 0.001" pos="0.0376169 -0.811086 0.75914" quat="0.187004 0.132171 -0.311299 0.922309" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0728984 0.0325931 0.001" pos="0.160055 -0.30247 0.553619" quat="0.861559 0.388402 0.31402 0.0908392" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119869 0.0394937 0.001" pos="-0.145997 -0.530301 0.868919" quat="0.130862 0.0914037 -0.0423888 0.986268" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0781385 0.0271094 0.001" pos="0.0825374 -0.963505 0.57849" quat="0.323436 0.182703 0.161092 -0.914362" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0987483 0.0424091 0.001" pos="-0.198088 -0.624965 0.833238" quat="0.535714 -0.225457 -0.417601 -0.698419" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114866 0.0463196 0.001" pos="-0.193417 -0.457794 0.767106" quat="0.50656 -0.0487096 -0.0587421 0.858821" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116265 0.0408553 0.001" pos="-0.18912 -0.48017 0.843939" quat="0.675817 -0.33084 -0.457672 -0.473659" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122593 0.0382141 0.001" pos="-0.27326 -0.429565 0.737927" quat="0.377331 -0.251671 0.0140801 0.891114" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0494237 0.0180832 0.001" pos="-0.0141768 -0.477884 0.665751" quat="0.433085 -0.23858 0.0309198 -0.868655" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.101677 0.0315116 0.001" pos="0.19483 -0.35014 0.641111" quat="0.995005 -0.0371584 -0.0783226 -0.0495044" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117227 0.0488127 0.001" pos="0.124365 -1.02525 0.556606" quat="0.493425 0.0950315 0.219901 -0.836149" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10973 0.0378806 0.001" pos="0.0210846 -0.776733 0.750297" quat="0.288217 0.0885461 -0.467556 0.830952" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0969418 0.0303451 0.001" pos="-0.215329 -0.908589 0.696003" quat="0.289552 0.0663066 0.122441 -0.94698" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11744 0.0442673 0.001" pos="-0.193743 -0.995048 0.690346" quat="0.486491 0.0160116 0.474068 -0.733709" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0760149 0.0327939 0.001" pos="0.0426835 -0.472491 0.871379" quat="0.465351 0.259659 -0.467877 0.705065" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0965959 0.0362646 0.001" pos="0.134272 -1.02567 0.624311" quat="0.363592 -0.304995 0.439481 -0.762651" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.113637 0.0494576 0.001" pos="-0.0990029 -0.679105 0.823807" quat="0.693372 0.382753 -0.551623 -0.261624" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0954002 0.0291443 0.001" pos="-0.238781 -0.589814 0.847427" quat="0.289203 -0.239474 -0.116691 -0.919455" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0607597 0.0253783 0.001" pos="0.115779 -0.921907 0.63098" quat="0.20495 0.571739 -0.437532 -0.66308" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0884657 0.0356788 0.001" pos="0.121622 -0.486036 0.779122" quat="0.970281 -0.167446 -0.0359337 0.170953" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0888828 0.0324208 0.001" pos="-0.0493975 -0.97729 0.729496" quat="0.915962 0.145698 0.111715 -0.356799" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.123124 0.0442283 0.001" pos="-0.0392797 -0.29162 0.660672" quat="0.203832 0.195255 0.0320773 0.958801" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107828 0.0433158 0.001" pos="-0.0282307 -0.533892 0.809986" quat="0.884464 0.0439661 -0.0214456 0.464037" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0464346 0.0163388 0.001" pos="-0.114925 -0.960689 0.724255" quat="0.61929 0.438495 0.0295293 -0.650639" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.104111 0.0398892 0.001" pos="-0.0749848 -0.461136 0.777822" quat="0.898488 0.156849 0.0412882 0.407936" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0877774 0.0347699 0.001" pos="0.22349 -0.978624 0.668921" quat="0.916375 -0.180379 0.276654 -0.226237" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0452817 0.0184906 0.001" pos="-0.131817 -0.583152 0.812538" quat="0.814039 0.0461776 -0.521126 -0.25226" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108962 0.0449964 0.001" pos="-0.156796 -0.437034 0.74242" quat="0.134243 0.00731131 0.322951 0.936818" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0989733 0.0333363 0.001" pos="-0.139692 -0.898954 0.780228" quat="0.793981 -0.100144 -0.20247 -0.564421" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119775 0.05 0.001" pos="-0.193 -0.704032 0.913712" quat="-0.0508251 -0.189856 0.267149 -0.9434" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.052803 0.0201916 0.001" pos="-0.261327 -0.410321 0.641139" quat="0.513622 -0.0223869 0.626307 0.58603" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0828039 0.0298858 0.001" pos="0.0622449 -0.387328 0.705846" quat="0.239733 -0.592328 0.106412 -0.761809" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0840813 0.0328035 0.001" pos="-0.261927 -0.770859 0.702602" quat="0.0524425 -0.211142 -0.532059 0.81828" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0506219 0.0208754 0.001" pos="0.113234 -0.980111 0.689006" quat="0.470702 0.115855 0.231852 -0.843363" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0800464 0.0278411 0.001" pos="-0.11218 -0.543092 0.889102" quat="0.745371 -0.289567 -0.331253 0.500844" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0953164 0.0346747 0.001" pos="-0.107657 -0.50184 0.845365" quat="0.714592 -0.0410468 0.0452452 0.696869" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0689203 0.0305305 0.001" pos="-0.101906 -0.847441 0.801578" quat="0.79149 -0.0212907 -0.610343 0.0239214" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110603 0.0400608 0.001" pos="0.278775 -0.955014 0.520246" quat="0.885836 0.242989 0.331071 -0.215971" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.114874 0.0361816 0.001" pos="0.334556 -0.988336 0.657393" quat="0.982848 -0.00987151 -0.171415 -0.0672955" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0589309 0.0234838 0.001" pos="-0.133887 -0.647258 0.815947" quat="0.254117 0.236881 -0.131378 0.928467" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0437775 0.0177491 0.001" pos="-0.0687432 -0.538286 0.864861" quat="0.274296 0.0174111 -0.408281 0.870497" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0926107 0.0284341 0.001" pos="0.0948448 -0.394708 0.711591" quat="0.937498 -0.213748 0.0665905 0.266412" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124938 0.0468676 0.001" pos="-0.0144024 -0.600915 0.906982" quat="0.93846 -0.0505371 -0.312635 0.137831" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.120127 0.0428258 0.001" pos="0.0388327 -0.939219 0.71125" quat="0.435319 -0.0276763 0.114035 -0.892596" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0507338 0.0203161 0.001" pos="0.0664571 -0.400231 0.671909" quat="0.914454 -0.0143953 -0.317651 0.250327" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0842655 0.0315963 0.001" pos="0.14982 -0.942367 0.748341" quat="0.756538 -0.266532 0.249265 -0.542659" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0682791 0.0307026 0.001" pos="-0.256252 -0.86686 0.732976" quat="0.392895 0.142034 0.187847 -0.888917" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0703988 0.0292323 0.001" pos="-0.140765 -0.906108 0.845076" quat="0.303212 0.557941 -0.313713 0.705938" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104736 0.0424122 0.001" pos="-0.247138 -0.339202 0.664743" quat="0.554735 -0.140446 0.218994 0.790307" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0743388 0.0226184 0.001" pos="-0.190469 -0.469232 0.72759" quat="0.624594 -0.0333042 0.285768 0.726023" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0596953 0.0252638 0.001" pos="-0.0599298 -0.572271 0.796015" quat="0.752615 -0.422673 -0.266239 0.428994" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105156 0.0414961 0.001" pos="0.170557 -0.467489 0.734591" quat="0.949667 -0.0678174 0.218458 0.214033" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0584738 0.0244444 0.001" pos="0.0088221 -0.464718 0.821618" quat="0.555202 0.291985 -0.133172 0.767308" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0560696 0.0209373 0.001" pos="-0.241158 -0.469437 0.645201" quat="0.0623126 -0.148716 -0.152739 0.975024" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0732929 0.0277146 0.001" pos="0.195964 -1.03223 0.675201" quat="0.453867 -0.441308 -0.017871 -0.773907" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.1088 0.036264 0.001" pos="-0.0375921 -0.509036 0.883753" quat="0.881028 0.167976 0.0261964 0.441461" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0810716 0.0285214 0.001" pos="0.0731112 -0.401133 0.694626" quat="0.866141 -0.364947 0.0265498 0.340453" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0988501 0.0324208 0.001" pos="0.296412 -0.961527 0.665134" quat="0.929572 0.249925 -0.27014 -0.0213739" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0860946 0.0355575 0.001" pos="-0.25903 -0.475601 0.778635" quat="0.101888 -0.580829 0.0763871 -0.804003" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0912613 0.0321921 0.001" pos="-0.108216 -0.904698 0.866293" quat="0.75832 0.0184053 -0.648289 0.0658311" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0868417 0.0334208 0.001" pos="-0.0778679 -0.936158 0.67422" quat="0.849116 0.0483679 0.277357 -0.446918" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0831701 0.0267126 0.001" pos="-0.248836 -0.507807 0.770494" quat="0.188668 -0.0190256 0.292843 0.937169" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0592476 0.0239484 0.001" pos="-0.25409 -0.76045 0.77036" quat="0.379158 -0.0681932 -0.235992 0.89213" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0897925 0.0386201 0.001" pos="0.218858 -0.994363 0.518853" quat="0.481322 0.594574 0.118432 -0.633075" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0792658 0.0329853 0.001" pos="-0.225418 -0.737412 0.816966" quat="0.580389 0.193023 -0.213564 0.761762" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0959872 0.0323323 0.001" pos="-0.28695 -0.401567 0.659986" quat="0.253636 -0.179193 0.147833 0.938991" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0611742 0.0239218 0.001" pos="0.0334454 -0.451533 0.796412" quat="0.651281 0.416496 0.05547 0.631891" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0692509 0.0276001 0.001" pos="-0.195346 -0.459577 0.771648" quat="0.523931 -0.167291 0.0629526 0.832795" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0976222 0.0422877 0.001" pos="-0.311091 -0.802198 0.730427" quat="0.102978 -0.172309 0.232329 0.951698" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0470458 0.020089 0.001" pos="-0.183001 -0.810455 0.829535" quat="0.835168 0.0169053 -0.54673 0.0573916" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.106382 0.0449096 0.001" pos="0.107932 -0.956197 0.712624" quat="0.661215 0.0607197 0.0176711 -0.747526" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0995546 0.0398524 0.001" pos="0.248873 -0.977857 0.68778" quat="0.939435 -0.240154 0.175381 -0.170381" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0686292 0.0227317 0.001" pos="-0.156768 -0.551207 0.865951" quat="0.599534 0.168001 0.229622 0.74807" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0487344 0.0187779 0.001" pos="0.132928 -0.304021 0.560816" quat="0.910429 0.022416 0.30132 0.282528" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0937348 0.0321323 0.001" pos="-0.107283 -0.84892 0.830831" quat="0.756829 -0.0279488 -0.652484 0.0263154" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0438556 0.0153122 0.001" pos="-0.166912 -0.680953 0.887704" quat="0.509028 0.057306 -0.375944 -0.772187" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.061946 0.0274995 0.001" pos="0.173412 -0.914354 0.533842" quat="0.592013 0.432631 0.264001 -0.626621" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0785349 0.0321339 0.001" pos="-0.0989835 -0.535305 0.736952" quat="0.318197 -0.111396 -0.105114 -0.935571" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.104899 0.0320156 0.001" pos="0.0474496 -0.391962 0.806525" quat="0.908515 -0.220585 -0.231939 0.268603" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0754802 0.0230927 0.001" pos="0.104653 -0.260506 0.58706" quat="0.774555 -0.197133 0.0857921 0.594846" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0959508 0.0406374 0.001" pos="0.177511 -0.921538 0.818674" quat="0.781859 -0.164541 -0.592042 -0.105401" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.104887 0.0430593 0.001" pos="-0.26985 -0.505381 0.773838" quat="0.0652044 -0.519121 0.267387 -0.809176" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0866784 0.0350235 0.001" pos="0.222758 -0.964544 0.682782" quat="0.79071 0.484064 -0.374663 -0.00939902" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0932516 0.0393312 0.001" pos="-0.145331 -0.430319 0.761671" quat="0.0933706 -0.125834 -0.603761 0.781614" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0736425 0.0232255 0.001" pos="-0.243999 -0.576835 0.838328" quat="0.190942 -0.374115 0.291499 -0.859423" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.071462 0.028187 0.001" pos="-0.234017 -0.368763 0.677194" quat="0.503186 -0.271627 0.0194542 0.820149" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0561037 0.024443 0.001" pos="-0.0955604 -0.934753 0.702182" quat="0.833209 0.0606523 0.288551 -0.467784" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0935077 0.0314916 0.001" pos="0.0270023 -0.662626 0.792919" quat="0.869094 -0.480845 -0.11599 0.00326282" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0692314 0.024282 0.001" pos="-0.0724467 -0.68024 0.878977" quat="0.762959 -0.311994 -0.229512 -0.517569" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0468673 0.015 0.001" pos="-0.299018 -0.454239 0.674334" quat="0.16403 0.140402 0.239385 -0.946613" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101568 0.0369963 0.001" pos="-0.243383 -0.588317 0.861731" quat="0.281481 -0.268263 -0.0537703 -0.919735" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110829 0.0421448 0.001" pos="-0.112069 -0.489348 0.880003" quat="0.289887 0.204639 0.138718 0.924578" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0486945 0.0152544 0.001" pos="-0.167437 -0.850276 0.798259" quat="0.818262 -0.192714 -0.292429 -0.455845" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121635 0.0366627 0.001" pos="-0.270543 -0.646751 0.846761" quat="0.0266857 0.0645765 -0.323521 -0.943638" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0644653 0.0273604 0.001" pos="0.15486 -0.339786 0.554913" quat="0.936211 0.299709 0.178451 0.0428816" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0558871 0.0179577 0.001" pos="0.0217171 -0.305029 0.643417" quat="0.2786 0.100172 -0.191313 0.935814" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0628444 0.0198475 0.001" pos="-0.04395 -0.463059 0.618734" quat="0.16739 0.0671139 -0.265416 -0.947117" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.1194 0.0422982 0.001" pos="0.120011 -0.938266 0.847341" quat="0.312683 -0.546021 -0.350448 -0.693741" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.064451 0.0286398 0.001" pos="0.213901 -1.00192 0.668883" quat="0.888245 -0.350208 -0.109975 -0.27619" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105821 0.0338495 0.001" pos="-0.156099 -0.649898 0.927954" quat="0.192485 0.315139 0.156631 0.916026" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0474567 0.0152982 0.001" pos="-0.170018 -0.512951 0.804933" quat="0.404234 -0.0997576 -0.252305 0.87349" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0918172 0.0324688 0.001" pos="-0.0418124 -0.469944 0.884692" quat="0.608907 0.122636 -0.203431 0.756841" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112068 0.0342332 0.001" pos="0.0414735 -0.99382 0.746412" quat="0.262736 -0.108333 -0.0585996 -0.956974" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.120341 0.0396587 0.001" pos="0.12691 -1.00671 0.61363" quat="0.524523 0.407865 0.0172667 -0.747144" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0737279 0.0256519 0.001" pos="-0.082833 -0.950741 0.698392" quat="0.851204 -0.0787143 0.334374 -0.3968" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104905 0.0456497 0.001" pos="0.0439352 -0.747585 0.87259" quat="0.748069 0.63818 -0.134244 -0.122873" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.084442 0.0355505 0.001" pos="-0.208606 -0.439726 0.773823" quat="0.655301 0.31803 -0.54176 0.419446" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0700077 0.0225286 0.001" pos="0.206781 -0.898524 0.746215" quat="0.927292 -0.0076393 0.0524068 -0.370574" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0756433 0.0263183 0.001" pos="0.147109 -0.967513 0.63712" quat="0.67059 0.278576 0.218425 -0.651917" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.1154 0.0347146 0.001" pos="0.145933 -0.493866 0.75342" quat="0.992695 -0.0765221 0.0173366 0.09165" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0776433 0.0325394 0.001" pos="-0.295632 -0.533725 0.734648" quat="0.329841 -0.363256 0.170852 -0.854435" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.121901 0.05 0.001" pos="0.0803978 -0.312527 0.682563" quat="0.686162 0.508945 0.157773 0.495242" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0450562 0.0183089 0.001" pos="-0.0412015 -0.506393 0.816954" quat="0.483293 0.150872 -0.125193 0.853224" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0917799 0.0324243 0.001" pos="-0.266962 -0.512017 0.795597" quat="0.093346 0.0102226 0.356819 0.929442" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0855857 0.0270675 0.001" pos="0.171104 -0.545133 0.767567" quat="0.919955 0.310764 0.0922456 -0.220451" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0564129 0.0220984 0.001" pos="-0.135236 -0.674957 0.867753" quat="0.497384 -0.190781 -0.214049 -0.818777" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0974351 0.0436824 0.001" pos="-0.200188 -0.721285 0.864757" quat="0.402164 -0.128461 0.0416689 -0.905553" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0574366 0.0247341 0.001" pos="0.073641 -0.416617 0.681577" quat="0.540109 0.743617 -0.128146 0.372686" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0944951 0.0324648 0.001" pos="0.104452 -1.00626 0.653925" quat="0.524064 -0.184049 0.668447 -0.494632" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0509675 0.0219308 0.001" pos="-0.00404062 -0.578811 0.794149" quat="0.530853 -0.0456904 -0.161501 -0.830677" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0865832 0.0307101 0.001" pos="0.0443681 -0.436745 0.816852" quat="0.711878 0.648292 -0.0853251 0.256254" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0641691 0.0225228 0.001" pos="-0.283425 -0.506366 0.633019" quat="0.124387 0.294673 -0.182103 -0.929803" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0707135 0.0285313 0.001" pos="0.0735472 -0.979978 0.653276" quat="0.190661 -0.151483 0.068202 -0.967497" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0898201 0.0272013 0.001" pos="-0.0734741 -0.328161 0.592176" quat="0.0750277 -0.11363 -0.145953 0.979876" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0403998 0.0167094 0.001" pos="0.11357 -0.935266 0.658242" quat="0.0926168 -0.404604 0.197785 -0.888031" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.119272 0.0492945 0.001" pos="0.0334246 -1.02046 0.608898" quat="0.127848 0.232183 -0.619132 -0.739203" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.122393 0.05 0.001" pos="-0.14053 -0.49627 0.87227" quat="0.664961 0.209089 0.176598 0.694926" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.109806 0.034164 0.001" pos="0.164463 -0.301697 0.541021" quat="0.925026 -0.188036 0.0844911 0.319108" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.117956 0.0479977 0.001" pos="-0.257788 -0.556254 0.792575" quat="0.0650778 0.144359 0.0806734 0.984082" material="leaf"/>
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
    <body name="avocado" pos="0.0244772 -0.389708 0.580252" quat="0.999375 -0.0288678 0.0203852 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181739 0.0181739 0.0249012" pos="0 0 -0.0076157" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127076 0.0127076 0.0225017" pos="0 0 0.0100152" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0305169 -0.00196956 -0.00191759 0.0533976" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00196956 -0.00191759 0.0533976 -0.00787825 -0.00767038 0.0762784" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00787825 -0.00767038 0.0762784 -0.0177261 -0.0172583 0.0991592" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00855855 -0.0406038 0.606349" xyaxes="-0.998962 -0.0455513 0 0.00339222 -0.0743931 0.997223" fovy="69.4"/>
  </worldbody>
</mujoco>
