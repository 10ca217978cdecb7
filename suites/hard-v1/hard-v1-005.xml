<mujoco model="hard-v1-005">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307992" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307992 -0.0810092 -0.63796 0.536925" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0810092 -0.63796 0.536925 -0.1497 -0.775785 0.64049" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.1497 -0.775785 0.64049 -0.191189 -0.878761 0.670825" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.1497 -0.775785 0.64049 -0.236734 -0.813973 0.745456" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0810092 -0.63796 0.536925 -0.0954163 -0.756906 0.705988" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0954163 -0.756906 0.705988 -0.119685 -0.783736 0.845713" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0954163 -0.756906 0.705988 -0.152718 -0.774427 0.847005" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0954163 -0.756906 0.705988 -0.133117 -0.77986 0.824969" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.307992 0.0610973 -0.579458 0.481565" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0610973 -0.579458 0.481565 0.0482002 -0.594519 0.625754" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0482002 -0.594519 0.625754 0.0298039 -0.564084 0.718029" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0482002 -0.594519 0.625754 0.0413188 -0.563575 0.718582" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0482002 -0.594519 0.625754 0.0424796 -0.650726 0.724459" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0610973 -0.579458 0.481565 0.16865 -0.604392 0.544642" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.16865 -0.604392 0.544642 0.221231 -0.649332 0.612543" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.16865 -0.604392 0.544642 0.241259 -0.595188 0.567537" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.16865 -0.604392 0.544642 0.224572 -0.653095 0.573685" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.307992 0.076258 -0.473641 0.467442" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.076258 -0.473641 0.467442 0.120923 -0.384758 0.517806" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.120923 -0.384758 0.517806 0.129735 -0.31419 0.567741" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.120923 -0.384758 0.517806 0.164435 -0.344947 0.549686" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.120923 -0.384758 0.517806 0.17162 -0.357523 0.552264" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.076258 -0.473641 0.467442 0.17092 -0.424894 0.535953" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.17092 -0.424894 0.535953 0.214449 -0.345024 0.562276" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.17092 -0.424894 0.535953 0.201269 -0.404727 0.60421" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.307992 -0.0347986 -0.491287 0.512664" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0347986 -0.491287 0.512664 -0.104177 -0.490638 0.644957" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.104177 -0.490638 0.644957 -0.177187 -0.46729 0.702388" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.104177 -0.490638 0.644957 -0.121365 -0.437131 0.738519" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0347986 -0.491287 0.512664 -0.000139141 -0.483344 0.663978" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.000139141 -0.483344 0.663978 -0.00140965 -0.498109 0.779049" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.000139141 -0.483344 0.663978 0.0285261 -0.431794 0.751186" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0347986 -0.491287 0.512664 -0.0836253 -0.41392 0.605851" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0836253 -0.41392 0.605851 -0.0883708 -0.371116 0.675449" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0836253 -0.41392 0.605851 -0.0838296 -0.349799 0.674099" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0836253 -0.41392 0.605851 -0.138831 -0.396417 0.671518" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0837871 -0.363147 0.659891 -0.0517189 -0.308665 0.608799" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.095047 0.0420252 0.001" pos="-0.1861 -0.337022 0.70948" quat="0.0557025 0.17944 0.075776 0.979263" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0705651 0.0264007 0.001" pos="-0.0710719 -0.408147 0.711897" quat="0.831444 -0.15358 -0.522525 -0.109916" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0412739 0.015 0.001" pos="-0.238203 -0.867144 0.681897" quat="0.0326582 -0.146974 0.08547 -0.984899" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0776178 0.024607 0.001" pos="0.278742 -0.634948 0.642319" quat="0.615447 -0.568841 -0.179917 -0.515049" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0681328 0.0285235 0.001" pos="0.127829 -0.280811 0.580145" quat="0.496592 0.254399 0.009743 0.829809" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0460168 0.0172891 0.001" pos="-0.0506091 -0.467312 0.797864" quat="0.310262 0.0239547 -0.431561 0.846711" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.08766 0.0367573 0.001" pos="0.0053295 -0.299089 0.66983" quat="0.966262 0.0241519 0.0278865 0.254907" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0584278 0.0253759 0.001" pos="-0.216227 -0.754474 0.821551" quat="0.123596 -0.0448102 0.0426112 0.990404" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12111 0.0494316 0.001" pos="-0.0214245 -0.67379 0.773984" quat="0.483773 -0.265085 -0.0463855 -0.832791" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500131 0.0170066 0.001" pos="-0.106377 -0.7257 0.865974" quat="0.728182 0.240199 -0.119872 0.630624" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0579685 0.0189948 0.001" pos="-0.213324 -0.512712 0.664378" quat="0.247064 0.189175 -0.158541 -0.937036" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0464596 0.015 0.001" pos="-0.0127608 -0.443986 0.793261" quat="-0.0830885 -0.407303 0.374286 -0.828921" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0767804 0.0321844 0.001" pos="0.12323 -0.626561 0.747399" quat="0.897476 -0.357392 -0.256822 -0.0291458" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.121327 0.0484163 0.001" pos="0.0873347 -0.206716 0.495378" quat="0.57085 -0.13645 0.283667 0.758317" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.119401 0.0360484 0.001" pos="0.313866 -0.611462 0.665101" quat="0.791087 0.454282 -0.238741 0.332886" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0862777 0.03319 0.001" pos="0.146629 -0.707406 0.620175" quat="0.329654 -0.37759 0.332444 -0.798896" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.091086 0.0374646 0.001" pos="-0.0460111 -0.828034 0.846665" quat="0.841343 0.406783 -0.327967 -0.13823" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0890447 0.0386727 0.001" pos="0.125846 -0.450947 0.738611" quat="0.997573 0.0494329 -0.0324722 -0.0367309" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106321 0.0431352 0.001" pos="0.016229 -0.361253 0.737478" quat="0.927295 -0.228987 -0.278979 -0.0993013" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0956869 0.0329716 0.001" pos="0.277742 -0.639646 0.48172" quat="0.806749 0.411446 0.242279 -0.348094" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109824 0.0449831 0.001" pos="0.290247 -0.483322 0.541711" quat="0.787721 -0.275186 -0.0600689 0.547869" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0476497 0.0196205 0.001" pos="0.250842 -0.436997 0.591914" quat="0.76585 0.600362 -0.155649 -0.169742" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0717698 0.0298065 0.001" pos="0.279375 -0.648274 0.623921" quat="0.802042 -0.284528 -0.241465 -0.466333" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0751478 0.0324772 0.001" pos="-0.135332 -0.295655 0.630141" quat="0.454132 0.0887028 0.500934 0.731411" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106963 0.0348276 0.001" pos="-0.331994 -0.867126 0.69091" quat="0.283614 0.170395 0.240157 -0.912608" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.115779 0.05 0.001" pos="-0.0816145 -0.498054 0.704835" quat="0.268328 0.0135654 0.201272 0.941969" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0731142 0.0325505 0.001" pos="-0.166396 -0.822353 0.785894" quat="0.835452 -0.200926 -0.44691 -0.248837" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.111838 0.0416474 0.001" pos="0.181558 -0.755054 0.53336" quat="0.630811 0.152264 -0.00630099 -0.760824" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.102544 0.034136 0.001" pos="-0.0637083 -0.281185 0.584415" quat="0.753741 -0.130385 0.194053 0.61418" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0406888 0.0161834 0.001" pos="-0.114298 -0.807189 0.864988" quat="0.876454 0.20535 -0.343974 -0.267098" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0455577 0.0178734 0.001" pos="0.0536459 -0.477035 0.775005" quat="0.975941 0.00908592 -0.152494 0.15557" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0987803 0.0383809 0.001" pos="-0.241096 -0.524857 0.636793" quat="0.19647 0.213939 -0.107825 -0.950791" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0479551 0.015 0.001" pos="-0.149583 -0.361921 0.686932" quat="0.0255288 0.114844 0.437735 0.891374" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.101466 0.0334006 0.001" pos="0.0973028 -0.270344 0.467769" quat="0.621231 -0.0320548 0.417796 0.662187" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.04766 0.0177772 0.001" pos="-0.0288147 -0.364727 0.672809" quat="0.981268 -0.0525278 -0.128923 0.133162" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0709206 0.0250586 0.001" pos="-0.212837 -0.399822 0.631301" quat="-0.0548555 0.200396 -0.311312 -0.927317" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0470432 0.0169817 0.001" pos="-0.18263 -0.810312 0.799591" quat="0.33488 0.128112 -0.16838 -0.9182" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116173 0.035751 0.001" pos="-0.356903 -0.815864 0.692901" quat="0.132901 0.155821 0.607988 -0.767078" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.041245 0.0160552 0.001" pos="0.0935069 -0.598009 0.666036" quat="0.918278 0.281188 -0.278274 0.0162241" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105901 0.0389347 0.001" pos="0.224549 -0.745801 0.502291" quat="0.731275 0.039424 0.346285 -0.586319" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102289 0.0369552 0.001" pos="0.0892783 -0.425875 0.755953" quat="0.929845 0.138068 -0.132528 0.314264" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.110402 0.0459539 0.001" pos="0.274838 -0.424291 0.534911" quat="0.873858 -0.398351 0.171105 -0.220028" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.052254 0.0225816 0.001" pos="-0.108973 -0.725542 0.877679" quat="0.754929 -0.098573 -0.383097 0.523069" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0799481 0.0322764 0.001" pos="-0.199453 -0.693854 0.865415" quat="0.443396 0.239352 0.230695 0.8324" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0418888 0.015 0.001" pos="-0.151449 -0.443708 0.700513" quat="0.623499 0.018721 -0.428353 -0.653767" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0465868 0.0160381 0.001" pos="-0.212504 -0.509787 0.683799" quat="0.345473 -0.0099673 0.249314 -0.90465" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0674874 0.0248929 0.001" pos="-0.000400464 -0.696205 0.669716" quat="0.430108 0.204541 -0.170356 -0.862641" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.109144 0.0406516 0.001" pos="0.19364 -0.652325 0.671687" quat="0.553608 -0.480899 -0.369492 -0.570728" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0591058 0.0234002 0.001" pos="-0.165133 -0.868952 0.723322" quat="0.700697 -0.257053 -0.449292 -0.491003" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.055372 0.0239555 0.001" pos="-0.203921 -0.869485 0.760629" quat="0.807667 0.0154962 -0.263906 -0.527056" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0416483 0.015 0.001" pos="0.181054 -0.439201 0.644358" quat="0.562806 -0.0694383 -0.554495 -0.609068" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0773277 0.0304301 0.001" pos="-0.017964 -0.698152 0.67645" quat="0.28966 0.27974 -0.480779 -0.778905" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.123915 0.05 0.001" pos="0.127071 -0.538923 0.779314" quat="0.906676 -0.373105 -0.0386865 -0.192961" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.11044 0.0386962 0.001" pos="0.292117 -0.5551 0.592173" quat="0.91865 0.269172 -0.0151144 0.288792" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0958342 0.0391271 0.001" pos="0.0131592 -0.394452 0.805107" quat="0.751299 0.0221192 -0.232787 0.617147" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0623731 0.0260147 0.001" pos="0.0693498 -0.613797 0.758668" quat="0.819701 -0.272481 -0.228649 -0.448958" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0945201 0.0383013 0.001" pos="0.212599 -0.341732 0.45706" quat="0.673227 -0.624392 0.146932 0.367848" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112648 0.0475941 0.001" pos="0.0466611 -0.447272 0.680375" quat="0.724648 0.129374 0.153857 0.659148" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0688508 0.0259667 0.001" pos="-0.220385 -0.764226 0.798294" quat="-0.00474329 -0.0744643 -0.498485 0.863681" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124599 0.0407226 0.001" pos="0.29552 -0.729758 0.531974" quat="0.833558 -0.322998 0.384308 -0.230567" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0468478 0.0196252 0.001" pos="0.0498006 -0.530868 0.79043" quat="0.944716 0.146674 -0.137601 -0.258966" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0603641 0.0198482 0.001" pos="-0.249485 -0.88414 0.630693" quat="0.157048 0.233074 0.123419 -0.951725" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0818129 0.0360794 0.001" pos="-0.0257128 -0.381946 0.738264" quat="0.875092 -0.184968 -0.390561 -0.21786" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11116 0.0358986 0.001" pos="0.0441977 -0.765821 0.679447" quat="0.695771 0.141725 0.0481925 -0.702491" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0892251 0.0379358 0.001" pos="-0.101391 -0.517796 0.800936" quat="0.0496845 -0.133757 0.364242 -0.920309" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.100065 0.0328613 0.001" pos="0.237627 -0.305274 0.588502" quat="0.98058 0.117074 -0.116446 0.105818" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.044582 0.0173282 0.001" pos="0.10729 -0.269252 0.536719" quat="0.528213 -0.184981 0.193695 0.805764" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0827689 0.0294224 0.001" pos="-0.229592 -0.833391 0.833879" quat="0.321352 -0.0599004 0.370916 -0.869233" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101895 0.037592 0.001" pos="0.324223 -0.351727 0.596063" quat="0.922567 -0.354831 -0.135322 -0.0682181" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0792114 0.026568 0.001" pos="-0.183225 -0.390478 0.68955" quat="0.345176 -0.157809 -0.103424 0.919377" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0439988 0.0174273 0.001" pos="0.215953 -0.709603 0.559075" quat="0.619015 -0.20922 0.414179 -0.633643" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100728 0.0451999 0.001" pos="0.164771 -0.242113 0.557416" quat="0.623546 -0.285663 -0.332302 0.647428" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0873758 0.0384341 0.001" pos="0.048648 -0.262535 0.546371" quat="0.32032 -0.0904964 -0.0607295 0.941019" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0896583 0.0369462 0.001" pos="0.23602 -0.426608 0.594701" quat="0.752179 -0.501483 0.00676972 -0.42743" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.107259 0.0365026 0.001" pos="-0.111082 -0.456504 0.81162" quat="0.148019 0.171668 0.155566 0.961467" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123113 0.05 0.001" pos="0.116308 -0.255027 0.642818" quat="0.285607 0.494163 0.198208 0.796834" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0582573 0.0201128 0.001" pos="-0.155772 -0.701617 0.798009" quat="0.477473 0.259679 0.19711 0.815925" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0412119 0.0171489 0.001" pos="-0.018479 -0.546366 0.69965" quat="0.179882 -0.105933 -0.374647 0.90336" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0680423 0.0286425 0.001" pos="0.272062 -0.578058 0.49742" quat="0.888496 -0.0541244 0.427638 0.157389" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0628491 0.0280681 0.001" pos="-0.224742 -0.790181 0.827183" quat="0.0852751 0.104531 -0.239882 -0.961383" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121397 0.0377201 0.001" pos="-0.310492 -0.870749 0.711692" quat="0.0145007 -0.180013 0.173139 -0.968198" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.106008 0.0435448 0.001" pos="-0.0116015 -0.825122 0.862353" quat="0.875236 -0.403071 -0.0800798 -0.255113" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100202 0.0425433 0.001" pos="0.0805436 -0.576735 0.796065" quat="0.924902 -0.0132126 -0.0818225 -0.371062" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0651762 0.0233537 0.001" pos="-0.114659 -0.85821 0.821055" quat="0.686614 0.168587 -0.206132 -0.676497" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0810964 0.0297869 0.001" pos="0.275688 -0.325643 0.494933" quat="0.916915 0.0201236 0.370522 0.146885" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0822042 0.0263905 0.001" pos="0.255888 -0.375832 0.539712" quat="0.890918 -0.422054 0.114476 -0.122602" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0735801 0.0252507 0.001" pos="-0.0834184 -0.688603 0.774998" quat="0.776292 -0.063222 -0.38402 0.495885" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0474656 0.0201282 0.001" pos="-0.0930616 -0.825971 0.790158" quat="0.788199 -0.272463 0.0426925 -0.550167" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0419706 0.0167935 0.001" pos="-0.0252801 -0.575794 0.726647" quat="0.07157 -0.106936 0.336832 -0.932731" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111306 0.0339166 0.001" pos="-0.127283 -0.953651 0.603772" quat="0.777773 0.33889 0.0822127 -0.522937" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0754897 0.0332238 0.001" pos="-0.197582 -0.81488 0.827033" quat="0.844629 -0.0541501 -0.531103 -0.0399887" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0700844 0.0293043 0.001" pos="-0.186761 -0.339341 0.634793" quat="0.337196 -0.266827 -0.178291 0.885051" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0571705 0.0228826 0.001" pos="0.0638108 -0.502509 0.714185" quat="0.823447 -0.214148 -0.168244 0.497765" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106768 0.0391471 0.001" pos="-0.0262763 -0.616554 0.792468" quat="0.596426 0.205352 -0.333604 -0.700582" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0580362 0.0222501 0.001" pos="-0.128292 -0.833182 0.752565" quat="0.602295 0.167407 -0.260549 -0.735751" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123873 0.05 0.001" pos="0.1614 -0.338947 0.695675" quat="0.785266 -0.0347184 -0.609833 -0.10127" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.1213 0.0421233 0.001" pos="0.227906 -0.278738 0.452253" quat="0.806732 -0.320601 0.254923 0.425925" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0501377 0.0224195 0.001" pos="-0.0937078 -0.82665 0.847341" quat="0.881884 -0.15744 -0.118255 -0.428379" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117525 0.0394462 0.001" pos="0.00709149 -0.752877 0.845304" quat="0.961119 -0.119776 -0.244816 0.044372" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0808526 0.0295293 0.001" pos="0.035485 -0.715286 0.650821" quat="0.645003 -0.181733 0.387185 -0.633271" material="leaf"/>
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
    <body name="avocado" pos="-0.0258666 -0.331265 0.532224" quat="0.987826 -0.139355 -0.0691383 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205486 0.0205486 0.0215082" pos="0 0 -0.00692466" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141216 0.0141216 0.0193265" pos="0 0 0.0091064" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0264329 -0.00163445 1.57104e-05 0.0451626" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00163445 1.57104e-05 0.0451626 -0.00653781 6.28417e-05 0.0638922" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00653781 6.28417e-05 0.0638922 -0.0147101 0.000141394 0.0826219" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0464521 -0.00436321 0.561536" xyaxes="-0.998023 -0.0628469 0 0.00560178 -0.0889575 0.99602" fovy="69.4"/>
  </worldbody>
</mujoco>
