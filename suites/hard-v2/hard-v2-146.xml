<mujoco model="hard-v2-146">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.308237" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.308237 0.0427359 -0.604543 0.431013" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0427359 -0.604543 0.431013 -0.0172857 -0.674222 0.515477" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0172857 -0.674222 0.515477 -0.0323181 -0.739847 0.567391" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0172857 -0.674222 0.515477 -0.0898091 -0.697374 0.565992" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0172857 -0.674222 0.515477 -0.034316 -0.735937 0.557816" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0427359 -0.604543 0.431013 0.0748732 -0.724762 0.424432" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0748732 -0.724762 0.424432 0.0895598 -0.789832 0.461379" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0748732 -0.724762 0.424432 0.0681897 -0.80558 0.384329" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.308237 0.151052 -0.538518 0.518234" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.151052 -0.538518 0.518234 0.293997 -0.591797 0.598826" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.293997 -0.591797 0.598826 0.354844 -0.585172 0.710107" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.293997 -0.591797 0.598826 0.396894 -0.571324 0.67905" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.151052 -0.538518 0.518234 0.305847 -0.584155 0.616943" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.305847 -0.584155 0.616943 0.428676 -0.616365 0.643196" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.305847 -0.584155 0.616943 0.382533 -0.565758 0.705778" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.305847 -0.584155 0.616943 0.388718 -0.650471 0.67005" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.308237 0.0425041 -0.469479 0.478" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0425041 -0.469479 0.478 0.00211658 -0.449447 0.608801" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.00211658 -0.449447 0.608801 -0.0106897 -0.370371 0.675227" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.00211658 -0.449447 0.608801 0.0337949 -0.411961 0.707602" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0425041 -0.469479 0.478 0.108935 -0.417312 0.542411" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.108935 -0.417312 0.542411 0.127237 -0.372071 0.611765" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.108935 -0.417312 0.542411 0.158271 -0.39891 0.601564" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.108935 -0.417312 0.542411 0.114966 -0.359729 0.587416" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0425041 -0.469479 0.478 0.00382274 -0.403289 0.585459" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.00382274 -0.403289 0.585459 -0.0268147 -0.309393 0.619676" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.00382274 -0.403289 0.585459 0.0234773 -0.355555 0.662062" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.00382274 -0.403289 0.585459 0.0222013 -0.373467 0.66555" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.308237 -0.121309 -0.50626 0.584022" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.121309 -0.50626 0.584022 -0.139227 -0.561746 0.820457" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.139227 -0.561746 0.820457 -0.188485 -0.649459 0.944519" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.139227 -0.561746 0.820457 -0.230713 -0.552844 0.958344" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.139227 -0.561746 0.820457 -0.163266 -0.501282 0.952341" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.121309 -0.50626 0.584022 -0.272955 -0.43013 0.719932" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.272955 -0.43013 0.719932 -0.287155 -0.393741 0.754307" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.272955 -0.43013 0.719932 -0.344425 -0.443551 0.791939" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.272955 -0.43013 0.719932 -0.297706 -0.396825 0.75047" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.308237 -0.0437983 -0.602515 0.426579" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0437983 -0.602515 0.426579 -0.0207534 -0.683672 0.48295" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0207534 -0.683672 0.48295 -0.0179354 -0.718222 0.541424" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0207534 -0.683672 0.48295 0.0237801 -0.737034 0.523007" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0207534 -0.683672 0.48295 0.00772574 -0.720079 0.540808" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0437983 -0.602515 0.426579 -0.131084 -0.698682 0.421119" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.131084 -0.698682 0.421119 -0.194883 -0.744988 0.384405" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.131084 -0.698682 0.421119 -0.173362 -0.771 0.398816" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0437983 -0.602515 0.426579 -0.0802865 -0.708301 0.424745" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0802865 -0.708301 0.424745 -0.123496 -0.769815 0.391017" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0802865 -0.708301 0.424745 -0.0851281 -0.779586 0.406714" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.0100381 -0.374395 0.671847 -0.000165105 -0.363979 0.661351" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.100341 0.0428365 0.001" pos="-0.268132 -0.823398 0.438524" quat="0.276615 -0.112514 -0.247354 -0.92176" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124452 0.05 0.001" pos="-0.194574 -0.688253 0.9193" quat="0.58454 -0.290924 0.0897319 -0.75208" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0611529 0.0261463 0.001" pos="0.0580982 -0.352089 0.619101" quat="0.13472 0.243392 0.365684 0.888193" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0808991 0.026575 0.001" pos="-0.202717 -0.468828 0.871405" quat="0.571941 -0.0358158 -0.0952914 0.813954" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0738515 0.0261639 0.001" pos="-0.106468 -0.775859 0.53693" quat="0.565521 0.168351 -0.0226157 -0.807052" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124315 0.05 0.001" pos="0.15923 -0.823169 0.299349" quat="0.901373 0.0806656 0.371479 -0.207422" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0537585 0.0234095 0.001" pos="-0.0412962 -0.335538 0.667357" quat="0.459497 0.302072 -0.59086 0.590339" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0696599 0.0211984 0.001" pos="0.422089 -0.664672 0.582052" quat="0.775136 -0.287168 0.500165 -0.257942" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.088562 0.0309139 0.001" pos="-0.0291502 -0.283842 0.672994" quat="0.401734 -0.301137 -0.574217 0.646685" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0875688 0.0328696 0.001" pos="0.342749 -0.713933 0.721429" quat="0.525988 0.278372 -0.738834 -0.316179" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0813814 0.0346391 0.001" pos="0.0188854 -0.335525 0.646423" quat="0.628892 -0.335036 -0.263735 0.650146" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.047582 0.0172431 0.001" pos="0.0792552 -0.389457 0.652482" quat="0.962879 -0.25522 -0.0351307 -0.0805804" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110675 0.0345602 0.001" pos="0.491024 -0.587322 0.602205" quat="0.944671 -0.146079 0.293374 -0.0137477" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0497889 0.0195234 0.001" pos="0.447402 -0.556235 0.641382" quat="0.915539 0.22711 0.328829 0.045617" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0813885 0.0341796 0.001" pos="-0.276975 -0.558589 0.859359" quat="0.0961856 0.134105 0.539087 -0.825923" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0767883 0.0310376 0.001" pos="0.401431 -0.506136 0.707285" quat="0.860633 -0.114394 -0.0477876 0.493904" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0771131 0.028124 0.001" pos="0.0312568 -0.805009 0.553357" quat="0.863049 -0.316603 0.210309 -0.332684" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0582181 0.0198939 0.001" pos="-0.0788478 -0.757379 0.517738" quat="0.376432 0.0575728 0.434297 -0.816315" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.072072 0.0316994 0.001" pos="-0.235237 -0.533399 0.879837" quat="0.0405849 0.0326122 -0.343401 0.937745" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0532339 0.0206999 0.001" pos="0.369005 -0.684724 0.721943" quat="0.521383 -0.340623 -0.295864 -0.724293" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115901 0.0388957 0.001" pos="-0.27218 -0.80655 0.435693" quat="0.348379 -0.0513171 -0.298264 -0.887151" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0764628 0.0256857 0.001" pos="0.0130423 -0.817501 0.485792" quat="0.141243 -0.285961 0.419338 -0.849961" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0996192 0.0429155 0.001" pos="0.465497 -0.617831 0.607788" quat="0.934635 -0.182619 0.270439 -0.141314" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0594078 0.0232604 0.001" pos="0.391087 -0.611343 0.564894" quat="0.859693 -0.132681 0.491637 -0.0402124" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.108298 0.0477936 0.001" pos="-0.111067 -0.815259 0.509824" quat="0.373432 0.202991 0.138932 -0.89445" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.112787 0.0369072 0.001" pos="-0.0875175 -0.427905 0.726249" quat="0.143493 0.275067 -0.376973 0.87272" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107504 0.0471135 0.001" pos="-0.0635721 -0.41332 0.781932" quat="0.0579369 -0.315024 -0.154287 -0.934665" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0715027 0.0298677 0.001" pos="0.0673057 -0.34948 0.686884" quat="0.914928 0.317531 -0.0631754 0.241019" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0912989 0.0284406 0.001" pos="-0.381941 -0.356199 0.724213" quat="0.0879645 -0.215444 -0.472596 0.85" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0547822 0.0228406 0.001" pos="-0.027722 -0.312499 0.655902" quat="0.35391 -0.169388 -0.47988 0.784711" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0428487 0.0184806 0.001" pos="-0.0744145 -0.290785 0.592574" quat="0.137129 -0.264157 -0.116983 0.947487" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0733788 0.0289187 0.001" pos="0.141861 -0.789082 0.532617" quat="0.864132 -0.221743 -0.438761 -0.107681" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0429451 0.015 0.001" pos="-0.246437 -0.515865 0.908931" quat="0.326334 -0.20199 -0.246589 0.889888" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0658428 0.0270863 0.001" pos="-0.131403 -0.574106 0.945607" quat="0.8139 0.141627 -0.486593 0.284142" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0416454 0.0183605 0.001" pos="-0.124323 -0.463335 0.945834" quat="0.907715 -0.0568674 -0.0625713 0.41098" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.110427 0.0475721 0.001" pos="-0.098383 -0.256274 0.533298" quat="0.277754 -0.364746 0.056898 0.886891" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0801677 0.0357192 0.001" pos="-0.280367 -0.456968 0.848241" quat="0.803817 0.175084 -0.568526 -0.00119221" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0446587 0.0178121 0.001" pos="-0.155074 -0.773274 0.418899" quat="0.277933 -0.0626257 -0.196381 -0.938225" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.105808 0.0345135 0.001" pos="-0.129572 -0.272727 0.5678" quat="0.128463 -0.241258 -0.120863 0.954298" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.041965 0.0165061 0.001" pos="0.0234896 -0.359634 0.693542" quat="0.574785 -0.331505 -0.337206 0.667846" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0750382 0.022764 0.001" pos="-0.246365 -0.472367 0.941985" quat="0.179352 0.0189167 0.237543 0.954489" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0746443 0.022407 0.001" pos="-0.244978 -0.464975 0.945941" quat="0.209204 -0.0217756 0.0691285 0.975182" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0532664 0.0214327 0.001" pos="-0.221577 -0.532093 0.933958" quat="0.126577 -0.103685 -0.135679 -0.977148" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0663162 0.0283668 0.001" pos="0.378947 -0.725917 0.646596" quat="0.591861 0.333433 -0.180411 -0.711319" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0433733 0.015 0.001" pos="0.0898307 -0.380798 0.628064" quat="0.0703774 -0.54239 -0.029945 -0.836638" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0670986 0.024805 0.001" pos="0.453797 -0.547215 0.669477" quat="0.965936 0.0313993 0.232428 0.109359" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117185 0.0357017 0.001" pos="0.336665 -0.475392 0.789338" quat="0.519034 0.250437 -0.245357 0.779541" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110822 0.0364116 0.001" pos="-0.0863689 -0.56416 1.02304" quat="0.887575 -0.0901075 -0.346951 -0.289339" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11635 0.0470349 0.001" pos="0.16585 -0.879461 0.344637" quat="0.918428 -0.164394 0.223024 -0.282355" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0843111 0.0345529 0.001" pos="-0.155143 -0.711039 0.871483" quat="0.736646 0.178406 0.0219698 -0.651952" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102076 0.0331116 0.001" pos="0.0316793 -0.724095 0.634446" quat="0.740363 0.0891429 -0.655839 0.117433" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121868 0.05 0.001" pos="0.241563 -0.504902 0.620046" quat="0.893125 0.111836 -0.135373 -0.41412" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116618 0.0452045 0.001" pos="0.505572 -0.603985 0.612375" quat="0.93698 0.186882 0.234581 -0.17921" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0753074 0.0305006 0.001" pos="-0.0242706 -0.430348 0.712064" quat="0.338507 -0.380688 -0.00950105 -0.860465" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101602 0.0350176 0.001" pos="0.180863 -0.287587 0.585076" quat="0.54105 -0.567686 -0.403797 0.471111" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106866 0.0338875 0.001" pos="-0.161547 -0.523495 1.05429" quat="0.86485 0.18924 -0.405308 0.227921" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123687 0.0386147 0.001" pos="0.1296 -0.662368 0.573213" quat="0.955474 0.162654 -0.0828012 0.231856" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0976876 0.0378944 0.001" pos="-0.296109 -0.585582 0.867647" quat="0.152232 0.126469 0.148936 -0.968839" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0783208 0.0310239 0.001" pos="-0.0632241 -0.322463 0.620753" quat="0.325477 -0.315994 -0.157855 0.877094" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0859194 0.034056 0.001" pos="-0.259164 -0.540476 0.827324" quat="0.0706529 -0.177428 -0.135095 0.972253" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0837869 0.0306809 0.001" pos="0.451781 -0.706654 0.616491" quat="0.798635 -0.010244 0.171032 -0.57691" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0658353 0.0271781 0.001" pos="0.191577 -0.341405 0.590314" quat="0.949467 0.274905 -8.56665e-05 0.151462" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0758337 0.023104 0.001" pos="0.0255422 -0.297963 0.635242" quat="0.83409 0.0497895 0.284136 0.470193" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0650526 0.0215579 0.001" pos="-0.047662 -0.353661 0.699243" quat="0.0418377 0.248778 0.345224 0.90398" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0725458 0.0294551 0.001" pos="-0.0907592 -0.725419 0.623905" quat="-0.0959028 0.410412 0.342573 0.839648" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.10301 0.033887 0.001" pos="-0.366205 -0.556908 0.790508" quat="0.557541 0.265328 -0.367844 -0.695298" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0822389 0.0250612 0.001" pos="0.356721 -0.495951 0.703275" quat="0.678276 -0.114584 -0.481955 0.542708" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0514073 0.0184171 0.001" pos="0.00447837 -0.785145 0.487911" quat="0.625875 0.202897 0.0666203 -0.750117" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0686895 0.0228535 0.001" pos="0.0601101 -0.736834 0.533274" quat="0.955507 -0.239985 0.000517116 -0.171504" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.122011 0.0410884 0.001" pos="-0.295077 -0.324342 0.814561" quat="0.568945 0.367217 -0.0643055 0.73302" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0954146 0.0403186 0.001" pos="0.0883707 -0.341778 0.694233" quat="0.966645 -0.0590604 -0.158176 0.192584" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0778249 0.03372 0.001" pos="0.066174 -0.742012 0.523015" quat="0.949551 0.238958 -0.0681543 -0.191329" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0866186 0.0388497 0.001" pos="-0.354778 -0.34793 0.699543" quat="0.38017 -0.0506928 0.474717 0.792177" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.122728 0.05 0.001" pos="-0.110323 -0.833561 0.564926" quat="0.633895 0.153966 -0.173123 -0.737903" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0677317 0.0232161 0.001" pos="-0.303278 -0.586939 0.937938" quat="0.236008 0.0757718 0.219599 -0.943576" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0923779 0.0339582 0.001" pos="-0.0580886 -0.778213 0.466982" quat="0.429632 0.400169 -0.0270768 -0.809042" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.123681 0.0429885 0.001" pos="0.505454 -0.599255 0.652968" quat="0.879403 -0.420297 0.221646 -0.0295395" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0717203 0.0223787 0.001" pos="0.383882 -0.641909 0.73562" quat="0.709629 -0.27758 -0.111875 -0.637856" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0811661 0.033991 0.001" pos="0.481515 -0.600254 0.56673" quat="0.874946 0.187369 0.446436 -0.00762953" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0621797 0.019815 0.001" pos="0.459718 -0.625353 0.654005" quat="0.977938 0.0759456 0.116949 0.155536" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110033 0.0444377 0.001" pos="0.00342775 -0.321874 0.623431" quat="0.189122 0.141005 -0.107846 0.965774" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0495923 0.0196019 0.001" pos="0.407459 -0.506784 0.697241" quat="0.825298 -0.10876 0.00704562 0.55408" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.120666 0.0382348 0.001" pos="0.0141752 -0.837836 0.340386" quat="0.926003 0.0847292 0.244126 -0.275213" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0906355 0.0323119 0.001" pos="-0.130827 -0.608602 0.577492" quat="0.367932 0.275231 0.298494 0.836526" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.1061 0.0451016 0.001" pos="-0.275803 -0.525065 0.92974" quat="0.0456294 -0.0586243 -0.335958 -0.938943" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0803755 0.0319051 0.001" pos="0.319118 -0.704361 0.668659" quat="0.580513 0.139707 -0.399274 -0.69575" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.062208 0.0255894 0.001" pos="0.33347 -0.654212 0.723759" quat="0.66187 0.0492999 -0.398785 -0.632825" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0589494 0.0190397 0.001" pos="-0.321567 -0.427278 0.809966" quat="0.329615 -0.455059 -0.197255 -0.803347" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0565175 0.0183731 0.001" pos="-0.19548 -0.756094 0.340029" quat="-0.103099 0.515865 -0.19114 -0.828685" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0630503 0.0192416 0.001" pos="0.059351 -0.769847 0.509988" quat="0.908616 -0.0716627 0.243454 -0.331681" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0801236 0.0316702 0.001" pos="0.23265 -0.360891 0.557597" quat="0.925738 -0.208432 0.178843 0.259961" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0968054 0.0421559 0.001" pos="0.397181 -0.596643 0.544577" quat="0.948004 -0.117746 0.295655 0.00360074" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.086824 0.0346514 0.001" pos="-0.115143 -0.30516 0.584803" quat="0.160749 -0.0893458 0.324083 0.92798" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.105662 0.0462998 0.001" pos="0.132614 -0.257779 0.573455" quat="0.721239 -0.0457957 0.177694 0.667939" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.105323 0.0370654 0.001" pos="0.00909999 -0.39482 0.790122" quat="0.761127 0.0393917 -0.641233 -0.0891855" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.116414 0.0446512 0.001" pos="-0.30312 -0.784224 0.382766" quat="0.0726719 0.0319224 0.449436 -0.889779" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109131 0.0391363 0.001" pos="-0.177471 -0.432214 0.822185" quat="0.556222 -0.238958 -0.146131 0.782408" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109866 0.0359175 0.001" pos="-0.150551 -0.512376 0.949035" quat="0.628659 0.307055 -0.385625 0.601497" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0471964 0.0184891 0.001" pos="-0.0945993 -0.750372 0.552724" quat="0.101306 0.0715266 -0.270058 -0.954824" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0525471 0.0195039 0.001" pos="-0.328309 -0.42675 0.799503" quat="0.331819 -0.377085 -0.223229 -0.835387" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.101151 0.0426815 0.001" pos="-0.0208432 -0.829788 0.490724" quat="0.736601 0.124158 0.291365 -0.597587" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0890487 0.0355766 0.001" pos="-0.0761727 -0.52068 1.00001" quat="0.937216 -0.176816 -0.272449 -0.127019" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0972608 0.0370547 0.001" pos="0.0164136 -0.837065 0.472589" quat="0.538437 0.421042 -0.142721 -0.71585" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0818526 0.029416 0.001" pos="-0.102596 -0.786747 0.511593" quat="0.369626 0.104311 0.412467 -0.826055" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0725441 0.0226808 0.001" pos="0.449244 -0.521484 0.670374" quat="0.928127 -0.13998 0.17284 0.298518" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0813886 0.0252543 0.001" pos="0.116361 -0.353382 0.652377" quat="0.717796 0.694423 0.0265837 0.0428865" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.123481 0.0386528 0.001" pos="-0.0716247 -0.422177 0.720062" quat="0.186897 -0.405169 -0.0723345 -0.892006" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0868959 0.0378643 0.001" pos="0.0805288 -0.340973 0.690967" quat="0.942978 0.220456 -0.0806272 0.235989" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0881188 0.0347535 0.001" pos="0.46857 -0.675173 0.569413" quat="0.831214 -0.104262 0.464314 -0.287446" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0655488 0.0226173 0.001" pos="-0.0973345 -0.698657 0.566535" quat="0.00492077 0.197175 -0.00110185 0.980355" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0803777 0.025605 0.001" pos="-0.286946 -0.723539 0.371705" quat="0.108028 -0.0755453 -0.0749257 0.988438" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0703587 0.0298141 0.001" pos="-0.208197 -0.769892 0.323104" quat="0.0262161 0.531452 0.0127214 -0.846587" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.063506 0.022334 0.001" pos="0.0366937 -0.795779 0.32182" quat="0.209039 0.496768 0.247177 -0.80525" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.117131 0.0410966 0.001" pos="0.0307127 -0.628661 0.624696" quat="0.782978 -0.0491947 -0.502204 0.363753" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.118835 0.0467521 0.001" pos="-0.446871 -0.394808 0.728411" quat="0.153662 -0.220427 -0.121641 0.955512" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0481255 0.0186702 0.001" pos="-0.100676 -0.747619 0.535451" quat="0.504381 0.239508 -0.0545503 -0.827804" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0474352 0.0192315 0.001" pos="0.0845279 -0.342815 0.659114" quat="0.981898 0.157442 0.0396785 0.0975374" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0892041 0.0312555 0.001" pos="0.455697 -0.716022 0.629165" quat="0.76826 -0.198574 0.232949 -0.56221" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0445587 0.0182575 0.001" pos="-0.237678 -0.367461 0.759514" quat="0.931811 -0.132341 -0.1656 0.294604" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.110284 0.0448846 0.001" pos="0.0588432 -0.476143 0.7195" quat="0.780927 -0.221617 -0.190014 -0.552208" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0810937 0.0328957 0.001" pos="-0.38417 -0.368005 0.758891" quat="0.404921 0.0393614 0.193743 0.892722" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0533666 0.0203433 0.001" pos="-0.272637 -0.499667 0.948935" quat="0.422396 -0.122359 -0.0957793 0.892993" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0643711 0.0274175 0.001" pos="-0.0677162 -0.303891 0.682978" quat="0.0696198 0.473598 0.0295922 0.877486" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0804179 0.0292895 0.001" pos="0.190144 -0.362475 0.646113" quat="0.874754 0.358814 -0.306751 0.109372" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.08569 0.0280721 0.001" pos="-0.264684 -0.53991 0.836055" quat="0.109092 -0.156896 0.0875857 0.977656" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0942459 0.0390074 0.001" pos="0.175549 -0.803103 0.40736" quat="0.691866 0.668528 -0.0218863 -0.27187" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.115243 0.0468996 0.001" pos="0.415088 -0.697754 0.71152" quat="0.866882 -0.0102822 -0.0432315 -0.496528" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.102838 0.0422682 0.001" pos="-0.00694131 -0.264412 0.600085" quat="0.638456 0.0231176 0.2114 0.739695" material="leaf"/>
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
    <body name="avocado" pos="0.0213475 -0.351678 0.564252" quat="0.997196 0.0459957 -0.0590326 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189134 0.0189134 0.0246675" pos="0 0 -0.00857671" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0126469 0.0126469 0.0219652" pos="0 0 0.011279" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312442 -0.001096 -0.000358364 0.0540537" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.001096 -0.000358364 0.0540537 -0.00438399 -0.00143346 0.0768633" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00438399 -0.00143346 0.0768633 -0.00986397 -0.00322528 0.0996729" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0330137 -0.0125096 0.542436" xyaxes="-0.999998 0.00183358 0 -3.00365e-05 -0.0163813 0.999866" fovy="69.4"/>
  </worldbody>
</mujoco>
