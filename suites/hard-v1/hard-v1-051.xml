<mujoco model="hard-v1-051">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300726" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300726 0.0116842 -0.609681 0.451725" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0116842 -0.609681 0.451725 -0.07687 -0.65761 0.529428" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.07687 -0.65761 0.529428 -0.149356 -0.706599 0.553113" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.07687 -0.65761 0.529428 -0.123277 -0.721517 0.570349" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.07687 -0.65761 0.529428 -0.11653 -0.712057 0.57771" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0116842 -0.609681 0.451725 -0.0472105 -0.711601 0.515323" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0472105 -0.711601 0.515323 -0.0602384 -0.808674 0.52907" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0472105 -0.711601 0.515323 -0.0612442 -0.798516 0.548913" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0472105 -0.711601 0.515323 -0.0551043 -0.780417 0.57788" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0116842 -0.609681 0.451725 0.0214454 -0.725182 0.473644" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0214454 -0.725182 0.473644 0.0614227 -0.784371 0.486675" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0214454 -0.725182 0.473644 0.0229938 -0.808661 0.465007" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.300726 0.102404 -0.556237 0.531094" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.102404 -0.556237 0.531094 0.118905 -0.512604 0.724926" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.118905 -0.512604 0.724926 0.136589 -0.542088 0.872959" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.118905 -0.512604 0.724926 0.0853654 -0.485582 0.865094" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.118905 -0.512604 0.724926 0.199327 -0.501554 0.857345" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.102404 -0.556237 0.531094 0.130729 -0.579845 0.697886" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.130729 -0.579845 0.697886 0.177698 -0.613207 0.787298" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.130729 -0.579845 0.697886 0.21693 -0.584702 0.790546" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.130729 -0.579845 0.697886 0.187479 -0.617075 0.775083" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.102404 -0.556237 0.531094 0.197574 -0.511635 0.642758" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.197574 -0.511635 0.642758 0.277893 -0.513999 0.709631" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.197574 -0.511635 0.642758 0.230208 -0.493978 0.74273" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.300726 0.0652393 -0.499473 0.525206" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0652393 -0.499473 0.525206 0.181969 -0.458511 0.630294" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.181969 -0.458511 0.630294 0.265488 -0.475476 0.7103" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.181969 -0.458511 0.630294 0.289015 -0.421249 0.656075" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.181969 -0.458511 0.630294 0.261274 -0.395035 0.668896" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0652393 -0.499473 0.525206 0.0705217 -0.436677 0.660306" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0705217 -0.436677 0.660306 0.0822433 -0.433166 0.77234" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0705217 -0.436677 0.660306 0.0697975 -0.340643 0.730935" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0652393 -0.499473 0.525206 0.041512 -0.426058 0.675027" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.041512 -0.426058 0.675027 0.0475676 -0.347827 0.754068" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.041512 -0.426058 0.675027 0.00280904 -0.35095 0.766998" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.300726 -0.00901971 -0.449227 0.480068" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.00901971 -0.449227 0.480068 -0.00673423 -0.426862 0.627143" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.00673423 -0.426862 0.627143 0.0129012 -0.359076 0.712992" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.00673423 -0.426862 0.627143 -0.00130152 -0.349654 0.700477" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.00673423 -0.426862 0.627143 0.007998 -0.430634 0.725569" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.00901971 -0.449227 0.480068 -0.0622955 -0.347167 0.548687" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0622955 -0.347167 0.548687 -0.114228 -0.294218 0.621405" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0622955 -0.347167 0.548687 -0.0556851 -0.258591 0.57544" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.00901971 -0.449227 0.480068 0.0105594 -0.416865 0.620597" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0105594 -0.416865 0.620597 0.0446007 -0.362805 0.699582" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0105594 -0.416865 0.620597 0.0681114 -0.371513 0.70514" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.300726 -0.0861492 -0.559216 0.533495" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="-0.0861492 -0.559216 0.533495 -0.187364 -0.652572 0.677715" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="-0.187364 -0.652572 0.677715 -0.292459 -0.713235 0.734909" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.006" fromto="-0.187364 -0.652572 0.677715 -0.221402 -0.667961 0.830555" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00848528" fromto="-0.0861492 -0.559216 0.533495 -0.201594 -0.546896 0.637244" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="-0.201594 -0.546896 0.637244 -0.295699 -0.572653 0.700116" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.006" fromto="-0.201594 -0.546896 0.637244 -0.300986 -0.560386 0.686913" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="0.0279134 -0.389306 0.660863 0.0329314 -0.353646 0.634293" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.111076 0.042089 0.001" pos="0.162635 -0.329505 0.670353" quat="0.912926 -0.366976 0.0592507 0.168474" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122531 0.0400507 0.001" pos="-0.289995 -0.457883 0.745055" quat="0.313945 0.474723 0.246762 0.784338" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119549 0.0458858 0.001" pos="-0.00755545 -0.277788 0.654735" quat="0.515727 -0.336433 -0.0816428 0.783692" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0976805 0.0421542 0.001" pos="-0.141279 -0.229483 0.623626" quat="0.283946 0.216639 -0.155303 0.921044" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0864785 0.0265367 0.001" pos="-0.032498 -0.519804 0.739239" quat="0.521279 -0.198025 0.0512609 -0.828509" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0959133 0.0393987 0.001" pos="0.236297 -0.634072 0.684375" quat="0.9618 0.0434498 0.150075 -0.224791" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.1132 0.0411812 0.001" pos="0.377127 -0.449225 0.677665" quat="0.965659 0.139092 -0.0655784 -0.20942" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0457817 0.0168128 0.001" pos="0.102229 -0.591303 0.882531" quat="0.463942 0.0459004 -0.253582 -0.847553" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.118218 0.0446446 0.001" pos="-0.263285 -0.650927 0.518443" quat="0.179307 -0.165313 -0.176931 0.953528" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0706852 0.0249703 0.001" pos="-0.180604 -0.740384 0.816735" quat="0.737175 -0.384822 0.110021 -0.544409" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0915042 0.0369445 0.001" pos="-0.303082 -0.694634 0.830537" quat="0.0772943 0.616029 -0.0171746 0.783734" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.043813 0.017706 0.001" pos="0.314055 -0.393944 0.610398" quat="0.800409 0.268751 0.523515 0.114235" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0752368 0.0241707 0.001" pos="0.236766 -0.346762 0.731191" quat="0.463758 0.464075 -0.0610905 0.752217" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.089596 0.0399621 0.001" pos="-0.155009 -0.818735 0.525928" quat="0.111304 0.162803 -0.512384 -0.835805" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.103005 0.03529 0.001" pos="0.168489 -0.341162 0.682214" quat="0.608109 0.101187 -0.184074 0.76556" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0885949 0.0275184 0.001" pos="-0.0721671 -0.80845 0.565197" quat="0.853498 -0.00329786 0.0123315 -0.52094" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0637439 0.0261588 0.001" pos="-0.00683717 -0.357502 0.750712" quat="0.637025 -0.000884715 -0.251633 0.728615" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0571834 0.0181626 0.001" pos="0.205115 -0.569731 0.830925" quat="0.837461 -0.0111753 -0.0915638 -0.538656" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0619754 0.0228169 0.001" pos="-0.326368 -0.50076 0.725106" quat="0.450168 0.331663 0.0342356 0.828358" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0448119 0.0186746 0.001" pos="0.0573954 -0.380785 0.772776" quat="0.538964 0.122646 -0.0522961 0.83171" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0430341 0.015 0.001" pos="-0.181733 -0.666728 0.547836" quat="0.240271 -0.00588856 -0.056582 0.969038" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.117957 0.0470292 0.001" pos="0.105629 -0.295586 0.656866" quat="0.932714 -0.19264 0.0419643 0.30195" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0959343 0.0420775 0.001" pos="0.0517941 -0.395954 0.775407" quat="0.857668 -0.0981237 -0.464106 -0.19845" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.120713 0.0405076 0.001" pos="0.162291 -0.377849 0.775949" quat="0.721099 0.262983 0.129678 0.627726" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.122648 0.05 0.001" pos="0.357402 -0.42142 0.632566" quat="0.803631 -0.527655 0.068622 0.26655" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0570757 0.0190405 0.001" pos="-0.331754 -0.625542 0.666984" quat="0.475176 0.155223 0.209137 -0.840461" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0851181 0.0326707 0.001" pos="-0.111225 -0.822738 0.594602" quat="0.225231 -0.416564 0.0716097 -0.877848" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0952037 0.036937 0.001" pos="0.182713 -0.50465 0.903325" quat="0.848197 -0.448625 -0.206593 -0.191354" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0462881 0.017174 0.001" pos="0.29148 -0.401301 0.602668" quat="0.784746 -0.312808 0.326977 0.42357" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112498 0.0392627 0.001" pos="0.134011 -0.441932 0.733099" quat="0.993956 -0.0905703 -0.0385677 -0.0485982" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0888544 0.0287012 0.001" pos="0.294089 -0.643794 0.75434" quat="0.902405 -0.24257 0.257318 -0.246197" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0532346 0.0171966 0.001" pos="-0.132216 -0.771219 0.525514" quat="0.381431 0.529397 -0.180414 -0.736003" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0773776 0.0285692 0.001" pos="-0.313214 -0.478354 0.695301" quat="0.481557 0.178413 0.0466524 0.856793" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0933458 0.0355285 0.001" pos="-0.034396 -0.226328 0.674208" quat="0.616773 0.468103 -0.344578 0.530789" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.059369 0.0199646 0.001" pos="-0.189365 -0.697294 0.580529" quat="0.0981499 -0.0261511 -0.431894 0.896186" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0887046 0.0363841 0.001" pos="0.130258 -0.645308 0.877521" quat="0.651296 -0.213879 0.19106 -0.702542" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0563434 0.0222674 0.001" pos="0.0518051 -0.371481 0.791268" quat="0.500911 0.189121 0.0534129 0.842893" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0470855 0.015 0.001" pos="-0.279517 -0.504099 0.647725" quat="0.440926 -0.0110716 0.15138 0.884616" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.044963 0.01822 0.001" pos="-0.155878 -0.733784 0.504177" quat="0.589269 0.0360449 0.606039 -0.533085" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113412 0.0351094 0.001" pos="-0.0120195 -0.254969 0.68138" quat="0.36254 -0.223591 -0.0255396 0.904389" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.115819 0.038755 0.001" pos="0.0280176 -0.30567 0.738222" quat="0.709296 0.292718 0.0788929 0.636389" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0717938 0.0220433 0.001" pos="-0.187331 -0.592066 0.840504" quat="0.694643 0.422379 0.0421611 0.580766" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.056461 0.0177079 0.001" pos="0.0252225 -0.327399 0.677241" quat="0.428262 0.0536048 0.549015 0.715752" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.095349 0.0332921 0.001" pos="0.0401892 -0.217821 0.549931" quat="0.865525 -0.433406 -0.00412335 0.251015" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0977018 0.0338955 0.001" pos="-0.00734331 -0.399707 0.787537" quat="0.42927 -0.321374 -0.493859 -0.684507" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.111171 0.0479367 0.001" pos="-0.00837864 -0.250089 0.659048" quat="0.637638 -0.133396 0.1188 0.74934" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0472188 0.0212198 0.001" pos="0.0245103 -0.418334 0.781558" quat="0.142633 0.160604 -0.1017 0.971349" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103303 0.0372215 0.001" pos="-0.352565 -0.660089 0.650942" quat="0.52348 -0.0593737 0.372802 -0.763847" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0628507 0.024925 0.001" pos="0.0989793 -0.418244 0.816471" quat="0.699592 0.12464 0.0782845 0.699219" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0522935 0.0160146 0.001" pos="-0.00609488 -0.770037 0.615945" quat="0.905907 -0.186544 -0.372675 -0.0751541" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0538045 0.0183109 0.001" pos="0.176276 -0.526442 0.762016" quat="0.320102 -0.243527 -0.291412 -0.867933" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0433916 0.0188382 0.001" pos="-0.0673146 -0.248525 0.522618" quat="0.643835 -0.0490105 0.559183 0.519989" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0465374 0.0187126 0.001" pos="-0.104985 -0.79646 0.551731" quat="0.205487 0.196061 -0.356995 -0.889882" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.093476 0.0345514 0.001" pos="-0.0760846 -0.493395 0.730437" quat="0.366846 -0.0162366 -0.432721 -0.823355" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110887 0.0405569 0.001" pos="0.0549489 -0.239365 0.599827" quat="0.923627 -0.306995 -0.184787 0.13609" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0760648 0.0336439 0.001" pos="0.0977474 -0.305923 0.656247" quat="0.87305 -0.216171 0.12314 0.419394" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.078144 0.0348914 0.001" pos="0.297426 -0.471752 0.642502" quat="0.978628 0.00163258 0.0133015 -0.2052" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0439284 0.0182631 0.001" pos="0.252516 -0.482507 0.840591" quat="0.971073 0.0912177 0.160606 0.151333" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.121859 0.0446004 0.001" pos="0.186746 -0.749241 0.775325" quat="0.69693 0.217586 -0.145676 -0.667626" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0989354 0.0316924 0.001" pos="0.175858 -0.363945 0.668881" quat="0.95505 -0.246412 0.1478 0.072911" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0813326 0.0254263 0.001" pos="-0.307791 -0.792051 0.685743" quat="0.603362 0.168352 0.186483 -0.756859" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0456877 0.0160719 0.001" pos="0.180189 -0.677317 0.775996" quat="0.607835 -0.265473 0.289104 -0.690275" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0726702 0.0234089 0.001" pos="-0.368343 -0.677843 0.708927" quat="0.204651 -0.159169 -0.0268186 0.965435" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0745318 0.0238003 0.001" pos="-0.134191 -0.832261 0.513385" quat="0.21531 0.205922 -0.0337819 -0.95399" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0769388 0.0287006 0.001" pos="-0.312723 -0.737173 0.653404" quat="0.349101 0.32631 0.224128 -0.849363" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0467124 0.0153699 0.001" pos="0.21971 -0.550957 0.823308" quat="0.86273 -0.287821 0.140958 -0.391136" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112834 0.0346808 0.001" pos="0.254012 -0.660483 0.698004" quat="0.937607 0.142088 0.123535 -0.292307" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0660661 0.0226086 0.001" pos="0.00156606 -0.226815 0.532965" quat="0.923768 -0.0610175 0.247383 0.285887" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.080462 0.0288666 0.001" pos="-0.307042 -0.5821 0.5932" quat="0.357795 0.20148 0.539289 -0.735225" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0796889 0.0295871 0.001" pos="0.0102629 -0.431649 0.852603" quat="0.306128 0.0357066 0.208555 0.928179" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.101108 0.0305724 0.001" pos="-0.0506894 -0.377603 0.786207" quat="0.0584716 0.290719 -0.139414 0.94479" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0700928 0.025342 0.001" pos="-0.302858 -0.656237 0.820262" quat="0.0602122 0.0204483 0.0508391 0.99668" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.121359 0.0473061 0.001" pos="0.328006 -0.438318 0.770199" quat="0.885883 0.00168702 -0.441611 -0.142084" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0485875 0.015 0.001" pos="-0.00619308 -0.310925 0.720948" quat="0.580898 -0.182029 0.138691 0.781145" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109692 0.0444801 0.001" pos="0.272199 -0.377594 0.781356" quat="0.704399 0.243008 -0.226632 0.627222" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0537377 0.0180889 0.001" pos="0.285418 -0.422258 0.717223" quat="0.880566 0.0125457 -0.456265 -0.127546" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0429688 0.0188775 0.001" pos="0.122133 -0.371159 0.685937" quat="0.95612 0.250713 0.149194 -0.0267993" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0989593 0.0431752 0.001" pos="0.186109 -0.637499 0.845988" quat="0.852979 -0.0655687 0.0351248 -0.516617" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120196 0.045676 0.001" pos="-0.0425317 -0.420328 0.791539" quat="0.43393 -0.410379 -0.410154 -0.689251" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.109913 0.038986 0.001" pos="0.322804 -0.417438 0.77527" quat="0.846695 0.171457 -0.503681 -0.00391237" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119901 0.0451858 0.001" pos="-0.124801 -0.345999 0.728129" quat="0.0925244 0.200138 0.0693269 0.972922" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.12198 0.0390238 0.001" pos="-0.0615608 -0.315657 0.769925" quat="0.17437 0.293895 0.0520064 0.938358" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.065482 0.0205502 0.001" pos="-0.345575 -0.667823 0.774832" quat="0.353738 0.211855 -0.164498 0.896062" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0609279 0.0256773 0.001" pos="-0.026825 -0.320285 0.704843" quat="0.433055 -0.197058 0.117831 0.871635" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0782992 0.0254238 0.001" pos="-0.285113 -0.606037 0.786423" quat="0.735212 -0.121725 -0.574255 -0.338937" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.104356 0.0315208 0.001" pos="0.179984 -0.492855 0.749296" quat="0.863594 0.427124 -0.189624 -0.189244" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0688598 0.024697 0.001" pos="0.342714 -0.462057 0.70591" quat="0.877594 -0.223621 -0.251592 -0.341357" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0682272 0.0233245 0.001" pos="0.0334377 -0.420698 0.860584" quat="0.41484 0.126272 0.321535 0.841771" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.117649 0.0426093 0.001" pos="-0.166595 -0.55024 0.830996" quat="0.745678 0.32078 -0.0384938 0.582737" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0533141 0.0235644 0.001" pos="-0.0254122 -0.801307 0.430054" quat="0.195606 0.335388 -0.116033 -0.914215" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0481024 0.0160395 0.001" pos="-0.0603872 -0.225037 0.524159" quat="0.676443 -0.0901025 0.51377 0.519948" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0704037 0.0298528 0.001" pos="0.0388452 -0.353434 0.745123" quat="0.823715 0.0457113 -0.108195 0.554705" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118158 0.0457341 0.001" pos="-0.0422069 -0.420083 0.789275" quat="0.120888 -0.584134 0.0578128 -0.80052" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0625744 0.0264913 0.001" pos="0.159118 -0.432879 0.782731" quat="0.802514 -0.592842 -0.0550951 -0.0383936" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0465315 0.0156678 0.001" pos="0.013434 -0.348719 0.732301" quat="0.127227 0.15609 0.00775291 0.979484" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0688497 0.026418 0.001" pos="-0.290534 -0.624552 0.710499" quat="0.299905 0.109035 0.0851437 0.943885" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0753001 0.0275013 0.001" pos="-0.365374 -0.660996 0.745334" quat="0.308204 0.0356928 -0.0775593 0.947481" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0549203 0.0237116 0.001" pos="0.249505 -0.490218 0.760954" quat="0.520143 0.376829 -0.431814 0.633236" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114046 0.0415548 0.001" pos="0.192447 -0.398963 0.684163" quat="0.990727 0.0144755 0.0804524 -0.10853" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0813608 0.0280881 0.001" pos="0.307284 -0.342679 0.708786" quat="0.765971 0.0899131 -0.290589 0.566358" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0795362 0.0324304 0.001" pos="0.266066 -0.651657 0.753293" quat="0.858583 -0.297267 0.260368 -0.326612" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106949 0.0434528 0.001" pos="0.0871971 -0.551445 0.766253" quat="0.732851 -0.00107779 -0.183576 -0.655155" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106338 0.0357221 0.001" pos="-0.225346 -0.29256 0.578603" quat="0.119388 -0.0989001 0.646402 0.747081" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.116539 0.0378452 0.001" pos="0.0742059 -0.263958 0.651617" quat="0.861271 -0.00231617 0.225161 0.455532" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118771 0.05 0.001" pos="0.00816547 -0.730621 0.669869" quat="0.835818 -0.160728 -0.524937 -0.00404997" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.106514 0.0477201 0.001" pos="0.0289556 -0.265163 0.691166" quat="0.733196 -0.1072 0.139885 0.656783" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0735222 0.031066 0.001" pos="-0.0687379 -0.312098 0.666616" quat="0.321928 -0.152022 -0.161314 0.920451" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0827177 0.0336346 0.001" pos="-0.150322 -0.846043 0.535169" quat="0.182143 -0.0767167 0.23004 -0.952901" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.087596 0.0267948 0.001" pos="-0.0125984 -0.4167 0.763385" quat="0.565672 -0.370761 -0.467029 -0.569592" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0469426 0.0152762 0.001" pos="0.106252 -0.366626 0.65718" quat="0.893263 -0.373218 0.131588 0.213247" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.117347 0.0481585 0.001" pos="-0.25423 -0.637072 0.567391" quat="0.230615 0.105354 0.146899 0.956106" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0580208 0.0189729 0.001" pos="0.0222076 -0.519089 0.867736" quat="0.236309 0.0123513 -0.328464 -0.914394" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0492841 0.0216493 0.001" pos="0.13776 -0.463799 0.782923" quat="0.965131 -0.0181071 -0.0806279 -0.248383" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0590501 0.0243672 0.001" pos="-0.0518856 -0.338357 0.685541" quat="0.335902 -0.0193454 -0.160978 0.927837" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0903822 0.0297926 0.001" pos="0.323234 -0.428833 0.744054" quat="0.864042 -0.250099 -0.34285 -0.270805" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0713285 0.0223409 0.001" pos="0.155289 -0.69312 0.800253" quat="0.557356 0.0539668 -0.334936 -0.7578" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0767523 0.026024 0.001" pos="0.303704 -0.334558 0.682294" quat="0.75813 0.0727153 -0.127523 0.635365" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0815031 0.0269131 0.001" pos="0.164698 -0.690086 0.714182" quat="0.735432 0.107937 0.0154566 -0.668768" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0409244 0.0170408 0.001" pos="-0.0407137 -0.327049 0.74375" quat="0.213593 -0.228837 -0.171171 0.934191" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0663144 0.0287165 0.001" pos="0.0369149 -0.298661 0.714541" quat="0.569144 -0.0285421 -0.184482 0.800767" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0516657 0.0210849 0.001" pos="-0.0912666 -0.834434 0.477753" quat="0.142734 0.49309 -0.207827 -0.832644" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.11935 0.0364975 0.001" pos="0.0324232 -0.872433 0.583567" quat="0.907219 -0.113679 -0.189006 -0.3582" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0478928 0.0156405 0.001" pos="0.0183046 -0.298142 0.670185" quat="0.756712 -0.288541 0.0976823 0.578437" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0860422 0.0270287 0.001" pos="-0.182122 -0.258543 0.560978" quat="0.231764 -0.256644 -0.0172444 0.938148" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.124321 0.0477929 0.001" pos="0.257508 -0.712328 0.778182" quat="0.832839 0.0201423 -0.0225563 -0.552688" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0708621 0.0274936 0.001" pos="0.155413 -0.64932 0.789439" quat="0.634189 -0.161115 -0.298764 -0.694684" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0737938 0.028357 0.001" pos="-0.185651 -0.678535 0.62224" quat="0.16203 0.290735 0.128651 0.934167" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0816917 0.0292947 0.001" pos="0.0145725 -0.801715 0.378247" quat="0.445112 0.511948 0.268516 -0.683874" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.110736 0.0395821 0.001" pos="0.358912 -0.551546 0.628078" quat="0.947938 0.0233551 0.270417 -0.166564" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.054666 0.0194911 0.001" pos="-0.0500181 -0.823284 0.526684" quat="0.689242 -0.218478 0.519666 -0.455148" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0967594 0.0374282 0.001" pos="0.0671843 -0.411123 0.795664" quat="0.835689 0.210903 -0.482196 -0.156941" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0665412 0.0281295 0.001" pos="0.154224 -0.415024 0.722151" quat="0.87503 -0.46331 -0.115742 0.079185" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0840257 0.0338254 0.001" pos="0.0378923 -0.275203 0.660014" quat="0.664734 0.214965 0.412886 0.584331" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0659216 0.0254129 0.001" pos="0.164583 -0.567419 0.876183" quat="0.510648 -0.360378 -0.0167392 -0.78044" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.117405 0.05 0.001" pos="0.00630386 -0.854791 0.461368" quat="0.840012 -0.169602 0.400168 -0.324777" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0561413 0.0180554 0.001" pos="0.0824745 -0.363654 0.787476" quat="0.706374 -0.0515873 -0.200039 0.677022" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.101889 0.0415543 0.001" pos="-0.0611618 -0.749005 0.673795" quat="0.817237 -0.262612 -0.399526 -0.321773" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0996571 0.0363405 0.001" pos="-0.375661 -0.601343 0.610151" quat="0.31955 0.268779 0.338176 -0.843376" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.124089 0.05 0.001" pos="-0.0572992 -0.182796 0.578733" quat="0.590357 0.524982 0.444419 0.422332" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.124659 0.0410778 0.001" pos="0.326402 -0.522709 0.734369" quat="0.861201 -0.410519 0.0720786 0.290881" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0413332 0.0152543 0.001" pos="-0.150053 -0.329574 0.641721" quat="0.347883 -0.178876 -0.169997 -0.904479" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0579718 0.0212382 0.001" pos="0.272931 -0.441595 0.707571" quat="0.895224 0.00879659 -0.418031 -0.154098" material="leaf"/>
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
    <body name="avocado" pos="0.0176959 -0.349487 0.525966" quat="0.987526 0.0584998 0.146185 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019323 0.019323 0.0188608" pos="0 0 -0.00541359" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137887 0.0137887 0.0171551" pos="0 0 0.00711924" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0222744 -0.00186258 0.000960674 0.0507945" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00186258 0.000960674 0.0507945 -0.00745032 0.00384269 0.0793146" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00745032 0.00384269 0.0793146 -0.0167632 0.00864606 0.107835" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0359451 0.0265684 0.551736" xyaxes="-0.998825 0.048471 0 -0.00330989 -0.0682057 0.997666" fovy="69.4"/>
  </worldbody>
</mujoco>
