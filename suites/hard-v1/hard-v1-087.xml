<mujoco model="hard-v1-087">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299947" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299947 -0.0561914 -0.657325 0.526511" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0561914 -0.657325 0.526511 -0.0963492 -0.689234 0.689672" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0963492 -0.689234 0.689672 -0.0970909 -0.692625 0.811694" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0963492 -0.689234 0.689672 -0.14749 -0.66146 0.803699" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0561914 -0.657325 0.526511 -0.168111 -0.680442 0.714752" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.168111 -0.680442 0.714752 -0.26535 -0.741456 0.803644" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.168111 -0.680442 0.714752 -0.167528 -0.71658 0.855995" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.299947 0.0908069 -0.546855 0.526802" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0908069 -0.546855 0.526802 0.0736334 -0.521836 0.714187" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0736334 -0.521836 0.714187 0.0833906 -0.448091 0.83204" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0736334 -0.521836 0.714187 0.120444 -0.516754 0.820001" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0736334 -0.521836 0.714187 0.113585 -0.461021 0.841229" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0908069 -0.546855 0.526802 0.133493 -0.506074 0.713856" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.133493 -0.506074 0.713856 0.143628 -0.415214 0.839377" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.133493 -0.506074 0.713856 0.142861 -0.517388 0.836288" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.299947 0.000926963 -0.459609 0.442511" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.000926963 -0.459609 0.442511 0.0285969 -0.439056 0.536559" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0285969 -0.439056 0.536559 0.0687187 -0.413777 0.583238" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0285969 -0.439056 0.536559 0.0666714 -0.38685 0.573777" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.000926963 -0.459609 0.442511 0.0190078 -0.463403 0.531712" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0190078 -0.463403 0.531712 0.00672235 -0.474848 0.587206" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0190078 -0.463403 0.531712 0.00294337 -0.455229 0.593821" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.000926963 -0.459609 0.442511 -0.0211715 -0.446152 0.548468" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0211715 -0.446152 0.548468 -0.0123272 -0.398887 0.593893" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0211715 -0.446152 0.548468 -0.0634733 -0.400173 0.59467" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0211715 -0.446152 0.548468 -0.0426142 -0.398108 0.604763" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.139625 -0.451108 0.789791 0.0657661 -0.332623 0.709988" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.045883 0.015 0.001" pos="-0.0967107 -0.632704 0.780393" quat="0.707169 -0.0254175 -0.21632 0.67266" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120101 0.036378 0.001" pos="0.114396 -0.548886 0.586361" quat="0.892392 0.259335 -0.251586 -0.270345" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0453056 0.015457 0.001" pos="0.0573207 -0.492163 0.83929" quat="0.0672756 -0.37657 0.0649328 -0.921658" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0809488 0.0316144 0.001" pos="0.157538 -0.416934 0.781679" quat="0.932554 0.183252 0.119634 0.287139" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0459623 0.0197641 0.001" pos="-0.066235 -0.376603 0.598591" quat="0.258201 -0.0308104 -0.445546 0.856663" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0893007 0.0355625 0.001" pos="-0.0394899 -0.608287 0.77495" quat="0.779571 0.408052 0.0724882 0.469583" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0593949 0.0188515 0.001" pos="0.0802135 -0.568503 0.848088" quat="0.463078 -0.237816 -0.181125 -0.834384" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.10307 0.0378625 0.001" pos="-0.058511 -0.683946 0.8634" quat="0.895182 -0.401042 -0.191805 0.0320094" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0570649 0.0245015 0.001" pos="-0.0894765 -0.383219 0.53175" quat="-0.00768294 -0.435716 -0.605213 0.66619" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.100327 0.0308895 0.001" pos="-0.103469 -0.468843 0.66435" quat="0.221048 -0.45799 0.0747064 -0.857789" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0793084 0.0240488 0.001" pos="0.0415507 -0.526282 0.855612" quat="0.31515 -0.447249 -0.0205962 -0.836794" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0930028 0.030739 0.001" pos="0.134054 -0.338423 0.504647" quat="0.808441 -0.39796 0.208773 0.380085" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0754109 0.0249514 0.001" pos="0.167737 -0.457867 0.861293" quat="0.980576 -0.0756701 -0.16995 -0.0621418" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0518493 0.0200096 0.001" pos="0.16458 -0.566941 0.821444" quat="0.90018 -0.140691 0.0519184 -0.408884" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0622745 0.020161 0.001" pos="0.134403 -0.409653 0.603169" quat="0.96396 -0.095044 -0.180441 -0.170848" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0891326 0.0286103 0.001" pos="0.0759517 -0.337638 0.823711" quat="0.38551 -0.162565 -0.180263 0.890202" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107641 0.0384197 0.001" pos="-0.3771 -0.707504 0.766909" quat="0.18787 -0.0854817 0.377715 0.902623" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0703639 0.0258362 0.001" pos="-0.178307 -0.710066 0.831361" quat="0.14617 -0.0541363 -0.46539 -0.871272" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11988 0.0491127 0.001" pos="-0.00236815 -0.402927 0.830543" quat="0.332551 0.127465 -0.0655442 0.93213" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0751402 0.0269432 0.001" pos="-0.0231034 -0.435762 0.66935" quat="0.553476 -0.380929 -0.461784 -0.579062" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.118482 0.0397548 0.001" pos="0.174896 -0.365865 0.518058" quat="0.871078 -0.37275 0.162388 0.27552" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0884898 0.0337632 0.001" pos="0.162716 -0.386394 0.812918" quat="0.934179 0.110703 0.11484 0.319165" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0832051 0.0333965 0.001" pos="-0.00766193 -0.430757 0.68598" quat="0.61775 -0.378378 -0.44513 -0.526379" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0704313 0.0239664 0.001" pos="0.0964541 -0.404272 0.650911" quat="0.823361 -0.0442729 -0.547163 -0.143974" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10098 0.0336026 0.001" pos="0.211232 -0.475854 0.778573" quat="0.993814 0.0939235 0.0346827 0.0480585" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0899819 0.0272053 0.001" pos="0.216413 -0.462179 0.832546" quat="0.986198 0.165016 0.0108058 0.00815141" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116311 0.0492762 0.001" pos="0.155258 -0.390937 0.841884" quat="0.737385 0.120456 -0.117772 0.654128" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0859239 0.0275299 0.001" pos="0.0525132 -0.299725 0.526936" quat="0.614203 -0.246047 0.0660103 0.746899" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120497 0.045575 0.001" pos="-0.0257326 -0.486499 0.891167" quat="0.184831 -0.26253 -0.26595 -0.908948" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108872 0.033039 0.001" pos="-0.0678015 -0.58523 0.85695" quat="0.901619 0.0257149 -0.248306 0.353223" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0834188 0.0335235 0.001" pos="-0.158237 -0.414855 0.574841" quat="0.0816494 0.0876279 0.119534 -0.985579" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105911 0.0379987 0.001" pos="-0.124934 -0.450304 0.673595" quat="0.355668 -0.167264 -0.464922 -0.793329" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0458717 0.0157226 0.001" pos="-0.268819 -0.78353 0.763612" quat="0.505676 0.299078 -0.0556333 -0.80731" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0642748 0.0268341 0.001" pos="0.125198 -0.590076 0.80384" quat="0.639661 -0.0373345 -0.0842928 -0.763108" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102896 0.0446836 0.001" pos="-0.207567 -0.723729 0.838656" quat="0.153844 -0.0883081 -0.188851 -0.965852" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0740553 0.0313633 0.001" pos="-0.25763 -0.667638 0.837376" quat="0.439856 0.380209 -0.169396 0.795785" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.123261 0.0498111 0.001" pos="-0.138115 -0.382548 0.619505" quat="0.110622 0.226163 0.233904 0.939096" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.045876 0.0170871 0.001" pos="-0.113827 -0.691586 0.854226" quat="0.912005 -0.331795 -0.223271 0.0911542" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108099 0.0389009 0.001" pos="-0.0843041 -0.536304 0.586497" quat="0.339475 0.0630667 -0.373035 -0.861176" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111336 0.0417609 0.001" pos="0.162685 -0.506145 0.911376" quat="0.886996 -0.164594 -0.296162 -0.313742" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0734437 0.0260566 0.001" pos="-0.193032 -0.717317 0.724682" quat="0.212704 0.0240134 -0.0719577 -0.974167" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0518406 0.017855 0.001" pos="-0.00716061 -0.415687 0.653663" quat="0.841309 0.179119 -0.509636 0.0196566" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0645104 0.0257894 0.001" pos="-0.260048 -0.725494 0.881356" quat="0.536136 0.495886 -0.397919 0.555262" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.091765 0.0383595 0.001" pos="-0.32662 -0.805076 0.743668" quat="0.277127 0.369135 -0.150856 -0.874175" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0510873 0.0164997 0.001" pos="0.163994 -0.510176 0.761083" quat="0.968383 -0.223091 0.0716581 0.0856188" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0585323 0.0198332 0.001" pos="-0.091471 -0.65785 0.84904" quat="0.931357 -0.025511 -0.362425 0.0239195" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0483745 0.0176164 0.001" pos="0.062281 -0.487284 0.615044" quat="0.926864 0.281531 -0.246377 -0.0310218" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.122689 0.0465 0.001" pos="-0.377251 -0.768733 0.728197" quat="0.205518 0.226732 0.361457 -0.880741" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.117037 0.0419234 0.001" pos="0.186443 -0.434098 0.53313" quat="0.981299 0.0731403 0.161029 -0.0759777" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0901162 0.0280838 0.001" pos="-0.26931 -0.710723 0.831087" quat="-0.0452501 -0.121711 0.580056 -0.80416" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0887256 0.0389407 0.001" pos="-0.0934349 -0.644956 0.846225" quat="0.922385 -0.0861292 -0.251749 0.280019" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.114235 0.0497745 0.001" pos="-0.233481 -0.734674 0.736069" quat="0.225807 0.00917964 -0.0285372 -0.973711" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0472457 0.0159594 0.001" pos="-0.226434 -0.709172 0.874696" quat="0.0341691 0.160184 0.163986 0.97277" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0463992 0.0206332 0.001" pos="-0.206788 -0.674363 0.869331" quat="0.397513 0.150785 -0.223166 0.87718" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.088632 0.0364972 0.001" pos="0.212736 -0.589675 0.828809" quat="0.915591 -0.0782223 -0.0311144 -0.393201" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0972844 0.0297735 0.001" pos="-0.0063251 -0.503442 0.853051" quat="0.0807484 -0.333271 0.126415 -0.930822" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0566257 0.0247658 0.001" pos="-0.135387 -0.635085 0.829378" quat="0.473629 -0.0910605 -0.42533 0.765818" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0454521 0.0185901 0.001" pos="-0.0644157 -0.740361 0.769349" quat="0.875922 -0.0146509 -0.118788 -0.46737" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.107196 0.0357455 0.001" pos="-0.122079 -0.335605 0.542729" quat="0.201467 -0.338017 -0.394191 0.830524" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123858 0.0493328 0.001" pos="-0.0529907 -0.793728 0.870528" quat="0.903032 0.311379 -0.146591 -0.257075" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0998116 0.0334377 0.001" pos="0.135262 -0.323024 0.777976" quat="0.658774 -0.191916 0.0583554 0.725107" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0986117 0.0381112 0.001" pos="-0.21971 -0.826875 0.750469" quat="0.703897 0.114929 -0.0314493 -0.700236" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.110047 0.0397442 0.001" pos="0.144029 -0.558141 0.906223" quat="0.732919 -0.319775 -0.181656 -0.572342" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.115311 0.0377725 0.001" pos="-0.103952 -0.470248 0.684665" quat="0.12923 -0.47589 0.254623 -0.831862" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0532857 0.0231656 0.001" pos="0.133482 -0.418895 0.799521" quat="0.931902 -0.10881 0.0403302 0.343645" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113311 0.0453251 0.001" pos="0.026215 -0.485115 0.87382" quat="0.109318 0.188649 0.0901852 0.971765" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0470557 0.0203052 0.001" pos="0.0957047 -0.458527 0.839755" quat="0.220349 -0.302556 -0.269833 -0.887184" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0785784 0.0266217 0.001" pos="-0.180756 -0.656522 0.743673" quat="0.203262 0.0932145 -0.169001 0.959914" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0935668 0.0398879 0.001" pos="0.0462842 -0.542917 0.633687" quat="0.824577 0.0645199 -0.330957 -0.454289" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0425889 0.0191395 0.001" pos="0.192064 -0.401473 0.814901" quat="0.911465 -0.322022 -0.0452204 0.251971" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0720594 0.0269244 0.001" pos="-0.240073 -0.706459 0.867767" quat="0.23167 0.681182 -0.057745 0.692088" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0734523 0.0303323 0.001" pos="0.0359709 -0.488414 0.893505" quat="0.372477 -0.307222 -0.289177 -0.826591" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.095758 0.031275 0.001" pos="-0.232399 -0.705864 0.750488" quat="0.153324 0.0293372 0.0352251 -0.987112" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0874296 0.0360198 0.001" pos="-0.26225 -0.739521 0.824942" quat="0.190494 -0.048075 -0.206841 -0.958445" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0718314 0.0287846 0.001" pos="-0.180715 -0.704437 0.831871" quat="0.0817982 -0.108511 -0.114956 -0.984032" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.117417 0.0483478 0.001" pos="-0.147319 -0.811616 0.832282" quat="0.553373 -0.062808 -0.0990647 -0.824633" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0669582 0.0216707 0.001" pos="-0.173252 -0.637854 0.8654" quat="0.668515 0.137733 -0.234411 0.69222" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.05289 0.0162509 0.001" pos="0.11608 -0.458101 0.752762" quat="0.834571 0.0606912 0.00391244 0.547533" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116813 0.0466994 0.001" pos="0.144829 -0.512114 0.595389" quat="0.905733 0.181713 -0.199529 -0.326826" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0691457 0.0275766 0.001" pos="0.118824 -0.444355 0.741566" quat="0.838518 -0.0711479 -0.0766998 0.534736" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0888916 0.0288202 0.001" pos="0.113326 -0.358827 0.822523" quat="0.695558 -0.122278 0.00496775 0.707971" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0891961 0.0399942 0.001" pos="0.205099 -0.354243 0.788218" quat="0.893082 -0.080373 0.110427 0.428662" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0540876 0.017606 0.001" pos="0.159681 -0.475702 0.767729" quat="0.834225 0.534613 0.116664 0.0681743" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0714873 0.0266068 0.001" pos="-0.202355 -0.746978 0.849064" quat="0.723315 -0.375756 -0.395774 -0.423067" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0970221 0.0410761 0.001" pos="-0.040427 -0.600874 0.842026" quat="0.866854 -0.0384457 -0.17678 0.46458" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0732487 0.0304422 0.001" pos="0.0106318 -0.502736 0.828879" quat="0.147902 -0.303248 -0.0860226 -0.937425" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10635 0.0381012 0.001" pos="0.224817 -0.576498 0.807288" quat="0.965782 0.0153013 0.0433621 -0.255246" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0669843 0.0244571 0.001" pos="0.04754 -0.414768 0.61895" quat="0.82779 0.215761 -0.203283 0.476326" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.052389 0.0200585 0.001" pos="0.0832447 -0.433612 0.749216" quat="0.563536 -0.383759 -0.311257 0.662024" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0974195 0.0302221 0.001" pos="-0.0816323 -0.52738 0.610536" quat="0.350075 -0.0358699 -0.117213 -0.928667" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0799356 0.0294085 0.001" pos="-0.125504 -0.570966 0.816647" quat="0.739749 -0.247107 -0.29855 0.55007" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.108643 0.0457074 0.001" pos="0.111591 -0.450346 0.644181" quat="0.818814 0.49749 -0.179585 0.223151" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0905817 0.0320715 0.001" pos="-0.0511126 -0.392945 0.620289" quat="0.46034 0.119163 -0.114554 0.872218" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.111363 0.0431853 0.001" pos="0.0148821 -0.507295 0.916595" quat="0.355809 -0.323271 -0.251086 -0.84015" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.10167 0.0355476 0.001" pos="-0.0981481 -0.630395 0.875588" quat="0.886065 0.113123 -0.200783 0.402217" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0876979 0.0364318 0.001" pos="-0.0218611 -0.320925 0.546848" quat="0.714005 0.229902 0.418626 0.511952" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0839246 0.0351988 0.001" pos="-0.216535 -0.784529 0.787487" quat="0.494866 0.0942583 -0.184319 -0.843949" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104691 0.0404841 0.001" pos="-0.22731 -0.839745 0.762732" quat="0.703781 0.157703 -0.0912272 -0.686659" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0855361 0.026011 0.001" pos="0.0808062 -0.402843 0.628736" quat="0.815387 -0.547966 -0.149516 -0.111908" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116893 0.05 0.001" pos="0.0411456 -0.363888 0.643129" quat="0.687586 0.384193 -0.0309578 0.615356" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105302 0.043759 0.001" pos="-0.0765348 -0.808302 0.83756" quat="0.764874 -0.0200855 -0.123956 -0.631822" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0961988 0.0323956 0.001" pos="0.00341036 -0.731706 0.799716" quat="0.939433 0.261371 -0.167128 -0.145669" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0586946 0.0241824 0.001" pos="-0.212513 -0.757049 0.840325" quat="0.791009 -0.231767 -0.405923 -0.394734" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0423811 0.0175349 0.001" pos="0.133223 -0.482599 0.804936" quat="0.864958 0.468731 -0.174546 0.0408954" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0866374 0.0284416 0.001" pos="0.0677871 -0.579638 0.880027" quat="0.388597 -0.299917 -0.0911704 -0.866447" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.120084 0.0386539 0.001" pos="-0.00589282 -0.494426 0.922203" quat="0.287861 -0.294387 -0.268859 -0.870739" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106876 0.0324147 0.001" pos="0.18386 -0.61636 0.810541" quat="0.819597 -0.345579 0.144641 -0.433491" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105086 0.039082 0.001" pos="-0.155666 -0.410701 0.58949" quat="0.0152755 0.00886949 -0.256005 0.966514" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.078359 0.0241983 0.001" pos="0.226113 -0.371865 0.833628" quat="0.914198 -0.325582 -0.0503736 0.236011" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0400827 0.0157767 0.001" pos="-0.0176471 -0.407542 0.652947" quat="0.824127 -0.217824 -0.470398 -0.228237" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0680907 0.0279502 0.001" pos="0.0407456 -0.536776 0.829389" quat="0.126857 -0.355836 -0.0286449 -0.925455" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.110525 0.0460882 0.001" pos="-0.162376 -0.393517 0.584646" quat="0.0483117 -0.0473315 -0.278876 0.957943" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.105341 0.0425649 0.001" pos="0.0080208 -0.743479 0.812462" quat="0.876201 -0.410243 -0.0162833 -0.252402" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0846511 0.0357875 0.001" pos="0.205317 -0.593069 0.841151" quat="0.887116 -0.170443 0.0157775 -0.428633" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0824288 0.0342914 0.001" pos="0.0770587 -0.405931 0.632684" quat="0.914372 -0.206948 -0.273082 0.215692" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.080353 0.0247514 0.001" pos="0.0234739 -0.431892 0.791633" quat="0.375424 0.0714966 -0.137549 0.913797" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0467164 0.0196327 0.001" pos="0.202323 -0.396556 0.843339" quat="0.984898 -0.0741348 -0.0438942 0.150175" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0604289 0.0184257 0.001" pos="0.217036 -0.5129 0.849226" quat="0.995813 0.00682381 -0.0859144 0.0304614" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.123198 0.0379657 0.001" pos="0.0207257 -0.364903 0.831975" quat="0.239817 0.0613172 0.0525241 0.967455" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.105028 0.0460722 0.001" pos="0.0289638 -0.57028 0.862549" quat="0.270392 -0.329739 -0.0830898 -0.900698" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.102188 0.0381521 0.001" pos="-0.164346 -0.827325 0.829301" quat="0.704136 -0.134939 0.141372 -0.682641" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.117841 0.0384386 0.001" pos="0.132947 -0.332923 0.811855" quat="0.756344 0.0286421 0.170073 0.63103" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.105434 0.0346313 0.001" pos="0.0468551 -0.465612 0.870738" quat="0.0170354 -0.334707 0.20095 -0.920489" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0829953 0.0294195 0.001" pos="0.0717351 -0.455517 0.846056" quat="0.335838 0.185784 -0.0352105 0.922744" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0707762 0.0231387 0.001" pos="-0.103978 -0.744955 0.787501" quat="0.722784 0.228817 -0.537853 -0.368701" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0839132 0.0277917 0.001" pos="-0.0997143 -0.581847 0.837801" quat="0.814431 0.279656 -0.0375568 0.507034" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.110745 0.0420198 0.001" pos="-0.0559817 -0.617974 0.878177" quat="0.807298 0.460581 -0.184561 0.319487" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.113655 0.05 0.001" pos="0.126424 -0.528883 0.917199" quat="0.590773 0.567011 -0.571027 0.0584333" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.085124 0.0313341 0.001" pos="-0.0268722 -0.760124 0.827135" quat="0.885953 -0.255978 -0.0165117 -0.38638" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0531931 0.019057 0.001" pos="-0.0397004 -0.659479 0.804676" quat="0.959001 -0.000944953 -0.137174 0.247992" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0869076 0.0290984 0.001" pos="0.214646 -0.481637 0.803331" quat="0.951662 -0.237769 0.0383222 0.190623" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0508413 0.022644 0.001" pos="0.124758 -0.398126 0.55242" quat="0.948945 -0.158334 0.219607 0.161883" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0707268 0.0303641 0.001" pos="-0.219234 -0.657698 0.885241" quat="0.398558 0.199495 -0.120412 0.887048" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0771229 0.0300144 0.001" pos="0.0418635 -0.557765 0.591588" quat="0.823777 -0.0272681 -0.0726639 -0.561576" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.107895 0.0386878 0.001" pos="-0.0982044 -0.554517 0.838872" quat="0.836967 -0.0025572 -0.172562 0.519328" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0969599 0.0309029 0.001" pos="0.129055 -0.325176 0.780919" quat="0.662364 -0.0567944 0.200931 0.719497" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0943835 0.0384205 0.001" pos="0.107583 -0.430234 0.653679" quat="0.854911 0.109207 -0.50104 -0.0784861" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.120543 0.0421166 0.001" pos="-0.0574093 -0.568387 0.848602" quat="0.793121 -0.131676 -0.260418 0.534605" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.121372 0.0439142 0.001" pos="0.00148163 -0.439417 0.915817" quat="-0.0510834 0.293888 0.418622 0.857774" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0667604 -0.292756 0.3" quat="0.962393 0 0 -0.271661" material="board"/>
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
    <body name="avocado" pos="0.0432396 -0.332756 0.590941" quat="0.997357 -0.0412942 0.059785 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218303 0.0218303 0.0254548" pos="0 0 -0.0097845" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.014046 0.014046 0.022372" pos="0 0 0.0128673" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0332393 0.000907549 -0.00108727 0.0623221" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000907549 -0.00108727 0.0623221 0.0036302 -0.00434907 0.0914049" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0036302 -0.00434907 0.0914049 0.00816794 -0.00978541 0.120488" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0987216 0.0512035 0.594621" xyaxes="-0.989721 0.143014 0 -0.00135679 -0.00938958 0.999955" fovy="69.4"/>
  </worldbody>
</mujoco>
