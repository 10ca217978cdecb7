<mujoco model="hard-v1-103">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277493" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277493 0.147638 -0.530042 0.532333" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.147638 -0.530042 0.532333 0.163111 -0.491552 0.74564" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.163111 -0.491552 0.74564 0.143957 -0.505711 0.878067" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.163111 -0.491552 0.74564 0.232544 -0.462624 0.855544" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.163111 -0.491552 0.74564 0.238079 -0.455687 0.88653" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.147638 -0.530042 0.532333 0.307199 -0.468537 0.638369" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.307199 -0.468537 0.638369 0.383306 -0.431269 0.759471" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.307199 -0.468537 0.638369 0.452707 -0.447638 0.655136" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.147638 -0.530042 0.532333 0.250715 -0.602711 0.684745" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.250715 -0.602711 0.684745 0.372392 -0.611242 0.781062" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.250715 -0.602711 0.684745 0.263693 -0.663136 0.795577" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.277493 0.0393323 -0.421513 0.470936" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0393323 -0.421513 0.470936 0.0113299 -0.335738 0.561111" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0113299 -0.335738 0.561111 0.00265517 -0.298346 0.653391" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0113299 -0.335738 0.561111 -0.029346 -0.311174 0.641284" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0113299 -0.335738 0.561111 0.0386093 -0.289373 0.627576" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0393323 -0.421513 0.470936 0.046383 -0.309768 0.561085" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.046383 -0.309768 0.561085 0.0821877 -0.264574 0.652683" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.046383 -0.309768 0.561085 0.0327665 -0.25724 0.628083" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.277493 -0.0931709 -0.49113 0.468203" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0931709 -0.49113 0.468203 -0.13255 -0.394834 0.568494" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.13255 -0.394834 0.568494 -0.197533 -0.332442 0.600867" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.13255 -0.394834 0.568494 -0.218055 -0.337216 0.613535" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.13255 -0.394834 0.568494 -0.160786 -0.307823 0.598847" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0931709 -0.49113 0.468203 -0.149542 -0.418032 0.571257" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.149542 -0.418032 0.571257 -0.202902 -0.411128 0.640343" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.149542 -0.418032 0.571257 -0.224758 -0.40308 0.640455" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.149542 -0.418032 0.571257 -0.160289 -0.337867 0.61928" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0931709 -0.49113 0.468203 -0.20432 -0.550082 0.568964" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.20432 -0.550082 0.568964 -0.315549 -0.528356 0.620511" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.20432 -0.550082 0.568964 -0.288867 -0.550291 0.619775" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.277493 -0.0802876 -0.591152 0.464943" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0802876 -0.591152 0.464943 -0.128223 -0.706198 0.586223" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.128223 -0.706198 0.586223 -0.132466 -0.795317 0.670583" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.128223 -0.706198 0.586223 -0.15714 -0.804888 0.631692" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0802876 -0.591152 0.464943 -0.0997567 -0.684504 0.567173" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0997567 -0.684504 0.567173 -0.0734862 -0.728621 0.637779" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0997567 -0.684504 0.567173 -0.155995 -0.724443 0.615081" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0997567 -0.684504 0.567173 -0.0876427 -0.718816 0.654082" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.277493 0.0602983 -0.570893 0.395047" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.0602983 -0.570893 0.395047 0.141742 -0.582118 0.43381" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.141742 -0.582118 0.43381 0.188421 -0.592202 0.474697" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.141742 -0.582118 0.43381 0.196641 -0.594971 0.431409" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.141742 -0.582118 0.43381 0.194441 -0.571921 0.449181" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0602983 -0.570893 0.395047 0.0416626 -0.622049 0.47877" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.0416626 -0.622049 0.47877 0.0464432 -0.629789 0.540178" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="0.0416626 -0.622049 0.47877 0.0647295 -0.675602 0.521006" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.162131 -0.49399 0.732132 0.0212555 -0.352449 0.716811" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0973963 0.0310046 0.001" pos="0.374397 -0.359178 0.646981" quat="0.841175 -0.0243665 0.110839 0.52872" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.113916 0.0481644 0.001" pos="-0.0284906 -0.849822 0.633817" quat="0.947306 0.0441737 0.0535218 -0.312724" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.105157 0.0459398 0.001" pos="-0.362809 -0.619964 0.674453" quat="0.51532 0.0777292 -0.56113 -0.643068" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0452646 0.0165022 0.001" pos="0.0614678 -0.21009 0.645081" quat="0.519025 -0.278353 -0.359261 0.723923" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0530191 0.0184367 0.001" pos="-0.206106 -0.724198 0.572979" quat="0.159291 0.22446 0.438416 -0.855591" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0867625 0.0293541 0.001" pos="-0.272801 -0.385728 0.554801" quat="0.164041 -0.253693 0.138502 0.943158" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0640983 0.0239181 0.001" pos="0.17804 -0.435499 0.873418" quat="0.73907 0.368121 0.00539266 0.564121" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.078581 0.0350152 0.001" pos="-0.0219963 -0.220003 0.636217" quat="0.389908 0.174439 0.23324 0.87358" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0495059 0.0155621 0.001" pos="-0.195713 -0.290493 0.583361" quat="0.62124 -0.336694 -0.14618 0.692336" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.105612 0.0428753 0.001" pos="-0.266957 -0.310349 0.62338" quat="0.480123 0.0627745 0.255866 0.836705" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0919567 0.0341657 0.001" pos="-0.0349776 -0.819001 0.597221" quat="0.804963 0.189614 0.0918663 -0.554655" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109665 0.0424371 0.001" pos="0.0314708 -0.468845 0.846496" quat="0.114851 0.0883107 0.174539 0.973934" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0581826 0.0189537 0.001" pos="-0.325525 -0.612855 0.609893" quat="0.497739 0.0423964 0.0620394 -0.864066" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124498 0.05 0.001" pos="0.0366058 -0.769852 0.632846" quat="0.976616 -0.0237322 0.0169947 -0.213" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0571863 0.022524 0.001" pos="0.216747 -0.512672 0.856655" quat="0.945416 0.248386 -0.20811 -0.0343789" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0987805 0.0382304 0.001" pos="0.441277 -0.520333 0.730958" quat="0.929737 0.0366888 -0.0694084 -0.359757" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0967992 0.0358809 0.001" pos="0.321018 -0.597669 0.865768" quat="0.827169 0.268644 -0.239306 0.431688" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0964255 0.0363858 0.001" pos="-0.0886786 -0.261215 0.581704" quat="0.906206 -0.0114001 0.181262 0.381844" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103362 0.0439546 0.001" pos="-0.116565 -0.826261 0.660775" quat="0.815773 0.0328755 -0.257443 -0.516872" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.077255 0.0297857 0.001" pos="0.0162471 -0.238062 0.674252" quat="0.862391 -0.0581866 -0.237116 0.443477" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0670089 0.0268522 0.001" pos="-0.165597 -0.291309 0.651335" quat="0.776688 -0.0116876 -0.4612 0.428852" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106425 0.0392277 0.001" pos="-0.250895 -0.309071 0.608493" quat="0.496734 0.0271527 0.167474 0.851158" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0750033 0.0227529 0.001" pos="0.498925 -0.461636 0.579186" quat="0.866491 -0.0771382 0.491044 -0.0460311" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0953135 0.0318294 0.001" pos="0.272839 -0.596286 0.407984" quat="0.956651 -0.0728537 0.281906 -0.00643018" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0798003 0.035833 0.001" pos="0.00272052 -0.188358 0.575489" quat="0.470113 -0.323815 -0.132109 0.810361" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.059353 0.0226228 0.001" pos="0.0662966 -0.731114 0.474466" quat="0.652078 0.318937 0.101187 -0.680319" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0838988 0.0254533 0.001" pos="0.235461 -0.541639 0.914951" quat="0.68493 -0.213579 -0.233887 -0.656165" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0886924 0.0348517 0.001" pos="-0.26473 -0.582211 0.676545" quat="0.491295 -0.355841 -0.414124 -0.678608" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0616929 0.0223872 0.001" pos="-0.0876426 -0.316775 0.592107" quat="0.0166154 -0.112959 -0.102892 0.988118" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0722761 0.025024 0.001" pos="-0.108418 -0.756466 0.676375" quat="0.756862 -0.28577 -0.458039 -0.368369" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0770922 0.0266727 0.001" pos="-0.114206 -0.346751 0.637528" quat="0.198162 -0.000107079 0.103411 -0.974699" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0889382 0.0375634 0.001" pos="0.258295 -0.609831 0.807932" quat="0.0862432 -0.63278 -0.0646242 -0.766796" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0975099 0.0342028 0.001" pos="-0.230388 -0.304908 0.67757" quat="0.222444 0.349579 -0.334174 0.846546" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0571563 0.017909 0.001" pos="0.216544 -0.53669 0.394962" quat="0.830464 0.233239 0.471773 0.182645" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0610726 0.0271749 0.001" pos="0.448238 -0.470805 0.756674" quat="0.895645 -0.352984 0.116734 -0.244124" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0802384 0.0338419 0.001" pos="0.288111 -0.556912 0.777129" quat="0.818247 0.0993443 -0.36329 0.434307" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0459551 0.01811 0.001" pos="0.13854 -0.281403 0.647671" quat="0.783233 0.612104 -0.085173 -0.0679734" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0784681 0.0281302 0.001" pos="0.0974339 -0.427772 0.862106" quat="0.43904 0.165788 0.041188 0.882078" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.111216 0.042362 0.001" pos="-0.276861 -0.390608 0.658623" quat="0.0894231 -0.315188 0.232412 -0.915775" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0639798 0.0193507 0.001" pos="-0.245476 -0.28503 0.560976" quat="0.481401 -0.307665 0.179326 0.800898" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120679 0.0480835 0.001" pos="0.0236578 -0.172972 0.616968" quat="0.749687 0.0930014 0.162449 0.634769" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0697904 0.0222882 0.001" pos="0.272518 -0.646719 0.784313" quat="0.341097 -0.55992 -0.0211999 -0.75478" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0474348 0.0202489 0.001" pos="0.240168 -0.40085 0.854783" quat="0.564458 -0.495267 -0.433949 0.497781" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0586456 0.0224735 0.001" pos="0.121751 -0.234187 0.597602" quat="0.898085 -0.223571 0.0734015 0.37158" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0530784 0.0171236 0.001" pos="-0.171536 -0.26902 0.544898" quat="0.256572 -0.591824 -0.186043 0.74115" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.046894 0.015 0.001" pos="0.330735 -0.581619 0.808114" quat="0.657953 0.13798 -0.583693 0.45537" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0644721 0.0212611 0.001" pos="-0.341829 -0.490812 0.561052" quat="0.311924 -0.343601 0.0476935 0.884515" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0599776 0.023547 0.001" pos="-0.0890566 -0.349577 0.627438" quat="0.230924 -0.0395574 0.163524 -0.958316" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104548 0.0346339 0.001" pos="-0.168342 -0.306723 0.666201" quat="0.729255 0.174781 -0.13921 0.64673" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.100145 0.0425135 0.001" pos="0.0177054 -0.696973 0.567046" quat="0.998176 -0.0372447 0.0349203 -0.0322192" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103623 0.0451707 0.001" pos="0.317218 -0.667929 0.851689" quat="0.491959 -0.434849 -0.234973 -0.716708" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.107263 0.0433452 0.001" pos="-0.158338 -0.25983 0.530558" quat="0.599115 -0.37579 0.109142 0.69852" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0445944 0.015 0.001" pos="0.0855692 -0.501602 0.878875" quat="0.03711 0.0470376 -0.14848 0.987099" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113034 0.040206 0.001" pos="-0.158326 -0.211619 0.60975" quat="0.80112 0.0842224 0.0163441 0.592323" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0741062 0.0326379 0.001" pos="-0.0792018 -0.678481 0.710869" quat="0.666763 0.157112 -0.49437 0.535108" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0579306 0.0236863 0.001" pos="0.095212 -0.293993 0.635743" quat="0.801004 -0.478902 -0.289666 -0.212459" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.115107 0.0362531 0.001" pos="0.484959 -0.457056 0.68933" quat="0.978286 0.15354 0.117475 -0.0747046" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0621586 0.026624 0.001" pos="-0.273426 -0.376009 0.650719" quat="0.283383 -0.24674 -0.0443281 -0.925661" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.046294 0.0167814 0.001" pos="0.0719924 -0.245955 0.601263" quat="0.881872 -0.0179938 0.219137 0.417082" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0537623 0.0222559 0.001" pos="-0.126308 -0.719476 0.674354" quat="-0.172609 0.346168 0.434177 0.81355" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0996383 0.0359044 0.001" pos="0.017225 -0.384572 0.727517" quat="0.686424 -0.303922 -0.190977 -0.63244" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121765 0.05 0.001" pos="0.361272 -0.298689 0.77562" quat="0.644395 0.116948 0.0220776 0.755374" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.091191 0.0339774 0.001" pos="-0.0310997 -0.198968 0.637235" quat="0.583172 0.0312248 0.172911 0.793118" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.041869 0.015 0.001" pos="-0.0920061 -0.819773 0.643894" quat="0.91873 -0.0766943 0.159733 -0.352901" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0759058 0.0333589 0.001" pos="0.22885 -0.607241 0.347291" quat="0.811463 0.136685 0.540813 -0.17426" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0712978 0.0286646 0.001" pos="-0.143404 -0.397703 0.692212" quat="0.860583 0.0941927 -0.475352 0.156734" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0641903 0.0286393 0.001" pos="-0.0993516 -0.777314 0.740228" quat="0.817273 -0.202844 -0.539344 0.00522404" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.106983 0.0386372 0.001" pos="-0.0647656 -0.877454 0.659204" quat="0.885215 -0.302955 -0.0124259 -0.352786" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0889713 0.0289442 0.001" pos="0.196425 -0.372094 0.886322" quat="0.449477 0.373847 0.256362 0.769732" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.053767 0.0188591 0.001" pos="0.395045 -0.598538 0.716327" quat="0.904612 0.301845 0.300457 -0.0171181" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0655271 0.0279813 0.001" pos="-0.12481 -0.669142 0.705421" quat="0.434333 0.283862 -0.189057 0.833687" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0892407 0.0322862 0.001" pos="0.0929796 -0.173593 0.612473" quat="0.874161 -0.157036 0.00309791 0.459535" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100269 0.040919 0.001" pos="0.492934 -0.352281 0.696001" quat="0.825349 0.157429 -0.118224 0.529186" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114421 0.0494046 0.001" pos="0.516469 -0.55121 0.648818" quat="0.899244 -0.0530377 0.044278 -0.431956" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.093912 0.0333016 0.001" pos="-0.085235 -0.399011 0.631719" quat="0.400363 0.0800038 -0.429081 -0.805729" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0429091 0.0157293 0.001" pos="-0.0789084 -0.3076 0.615288" quat="0.0591661 -0.122237 -0.0381704 0.99" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110865 0.0346504 0.001" pos="-0.0759526 -0.759027 0.771447" quat="0.849402 0.0364656 -0.50475 0.149711" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0620374 0.0274763 0.001" pos="0.416257 -0.552951 0.761941" quat="0.734782 0.522712 0.333727 0.274761" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0686862 0.0245914 0.001" pos="-0.288805 -0.351437 0.571161" quat="0.216978 0.173807 0.519682 -0.807863" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0624731 0.020554 0.001" pos="-0.112595 -0.677296 0.671346" quat="0.312441 0.475606 -0.108163 0.815157" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112383 0.0385824 0.001" pos="0.229953 -0.689923 0.41539" quat="0.832546 0.244 0.0400115 -0.495712" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0451248 0.0162449 0.001" pos="-0.00111034 -0.26242 0.618386" quat="0.761298 -0.156452 -0.210288 0.593066" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.063584 0.0200908 0.001" pos="-0.196661 -0.296783 0.567238" quat="0.494485 -0.123272 0.39952 0.762019" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.091543 0.0370618 0.001" pos="-0.253204 -0.400515 0.629893" quat="0.0902764 -0.269725 0.320095 -0.90368" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0664634 0.0230344 0.001" pos="-0.237373 -0.818052 0.636758" quat="0.0863669 0.00966675 -0.458999 -0.884176" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0594544 0.0178619 0.001" pos="-0.21958 -0.310932 0.563743" quat="0.0722014 -0.221372 -0.314791 0.920156" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0726673 0.0224735 0.001" pos="-0.162736 -0.407221 0.690184" quat="0.793629 0.105576 -0.590414 0.102067" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0502563 0.0151615 0.001" pos="-0.116895 -0.323748 0.665928" quat="0.911962 -0.0285558 -0.395248 0.106254" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0976536 0.0413751 0.001" pos="-0.360386 -0.437308 0.574703" quat="0.4409 -0.302799 -0.128121 0.835168" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0442188 0.0157493 0.001" pos="0.360358 -0.629005 0.835224" quat="0.263997 -0.585619 -0.0855232 -0.761605" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106169 0.0327445 0.001" pos="-0.289862 -0.374334 0.533781" quat="0.128691 0.255873 0.193716 -0.938319" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.10323 0.0319478 0.001" pos="-0.377377 -0.625081 0.633318" quat="0.447105 -0.114409 0.0785106 -0.883653" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0709468 0.0314043 0.001" pos="-0.201048 -0.851266 0.574177" quat="0.229575 0.438018 -0.169143 -0.852541" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0692284 0.0242441 0.001" pos="0.0732268 -0.186913 0.628503" quat="0.686943 0.0150865 0.130383 0.71476" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0488576 0.0162523 0.001" pos="0.337999 -0.437251 0.798197" quat="0.0646426 -0.45467 -0.0932887 -0.883399" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0766148 0.028468 0.001" pos="0.421009 -0.503032 0.583391" quat="0.834925 -0.288533 0.450755 -0.128332" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0642066 0.023506 0.001" pos="0.291454 -0.509957 0.879578" quat="0.938577 0.00211903 -0.0421044 -0.342484" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101882 0.0392179 0.001" pos="-0.338549 -0.551973 0.731552" quat="0.320118 -0.540143 -0.252044 -0.736372" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0827995 0.0301152 0.001" pos="-0.115536 -0.876427 0.620302" quat="0.754445 0.129503 0.221345 -0.604192" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116665 0.0364849 0.001" pos="0.45932 -0.386026 0.551483" quat="0.83623 -0.0962049 0.404273 0.357809" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0823412 -0.303069 0.3" quat="0.941065 0 0 -0.338225" material="board"/>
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
    <body name="avocado" pos="0.0276588 -0.343069 0.60746" quat="0.997954 0.0486271 0.0415124 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210358 0.0210358 0.0225007" pos="0 0 -0.00496626" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161512 0.0161512 0.020936" pos="0 0 0.00653097" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.025467 -0.00171994 0.000139054 0.053257" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00171994 0.000139054 0.053257 -0.00687974 0.000556216 0.081047" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00687974 0.000556216 0.081047 -0.0154794 0.00125149 0.108837" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0109227 -0.0779418 0.609136" xyaxes="-0.998014 -0.0629997 0 0.000397415 -0.00629568 0.99998" fovy="69.4"/>
  </worldbody>
</mujoco>
