<mujoco model="hard-v1-035">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.274616" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.274616 -0.11396 -0.561359 0.518224" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.11396 -0.561359 0.518224 -0.216036 -0.498862 0.672301" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.216036 -0.498862 0.672301 -0.294499 -0.511505 0.771591" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.216036 -0.498862 0.672301 -0.230493 -0.442615 0.782947" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.11396 -0.561359 0.518224 -0.273049 -0.554285 0.609894" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.273049 -0.554285 0.609894 -0.402515 -0.568772 0.644095" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.273049 -0.554285 0.609894 -0.361567 -0.593153 0.718567" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.11396 -0.561359 0.518224 -0.226129 -0.633399 0.635073" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.226129 -0.633399 0.635073 -0.255521 -0.665838 0.735231" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.226129 -0.633399 0.635073 -0.259906 -0.680504 0.730345" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.274616 0.0016646 -0.678209 0.485686" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0016646 -0.678209 0.485686 -0.0945521 -0.803478 0.594092" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0945521 -0.803478 0.594092 -0.101008 -0.903309 0.640638" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0945521 -0.803478 0.594092 -0.154027 -0.897751 0.626188" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0016646 -0.678209 0.485686 0.0428915 -0.872342 0.548654" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0428915 -0.872342 0.548654 0.041641 -0.917808 0.597559" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0428915 -0.872342 0.548654 0.066602 -0.920791 0.557211" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0016646 -0.678209 0.485686 0.0989615 -0.826016 0.604833" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0989615 -0.826016 0.604833 0.100983 -0.8996 0.664777" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0989615 -0.826016 0.604833 0.140649 -0.865362 0.742103" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.274616 0.0860179 -0.502246 0.466621" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0860179 -0.502246 0.466621 0.0876179 -0.474862 0.619889" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0876179 -0.474862 0.619889 0.0606349 -0.426904 0.695458" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0876179 -0.474862 0.619889 0.085978 -0.411499 0.696746" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0860179 -0.502246 0.466621 0.124233 -0.402646 0.567123" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.124233 -0.402646 0.567123 0.19539 -0.333785 0.605692" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.124233 -0.402646 0.567123 0.1911 -0.346923 0.604941" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0860179 -0.502246 0.466621 0.15041 -0.420837 0.559974" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.15041 -0.420837 0.559974 0.151193 -0.35316 0.610157" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.15041 -0.420837 0.559974 0.211371 -0.359145 0.588372" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.15041 -0.420837 0.559974 0.18515 -0.328332 0.604682" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.274616 0.000178697 -0.412097 0.463632" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.000178697 -0.412097 0.463632 -0.0434994 -0.288026 0.555527" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0434994 -0.288026 0.555527 -0.0406451 -0.226614 0.585771" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0434994 -0.288026 0.555527 -0.080299 -0.22906 0.579443" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0434994 -0.288026 0.555527 -0.0212392 -0.23146 0.622942" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.000178697 -0.412097 0.463632 0.0479529 -0.308956 0.558935" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0479529 -0.308956 0.558935 0.050324 -0.226304 0.587585" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0479529 -0.308956 0.558935 0.0440706 -0.230888 0.619301" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0479529 -0.308956 0.558935 0.100777 -0.238882 0.58626" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.085978 -0.411499 0.696746 -0.00328515 -0.327574 0.701524" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108964 0.0488479 0.001" pos="-0.051936 -0.246449 0.683448" quat="-0.0436681 0.327769 0.142968 0.932856" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0604168 0.0255628 0.001" pos="0.00419594 -0.23895 0.682804" quat="0.02651 -0.484701 0.0625776 -0.872036" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0794596 0.0272162 0.001" pos="-0.361381 -0.679203 0.691324" quat="0.634797 0.126777 -0.0826414 -0.757714" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0459842 0.0203392 0.001" pos="-0.314399 -0.678538 0.728378" quat="0.0865683 0.0794963 -0.342865 -0.932003" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0826902 0.0286689 0.001" pos="-0.360712 -0.571064 0.735727" quat="0.319845 0.189352 -0.0651463 -0.926067" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0947818 0.0362429 0.001" pos="0.129305 -0.974539 0.744047" quat="0.644361 0.182021 -0.214608 -0.711063" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0935888 0.0308696 0.001" pos="0.0329139 -0.998604 0.489374" quat="0.587168 0.0107543 0.520618 -0.619738" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.088695 0.031184 0.001" pos="-0.169175 -0.230555 0.533959" quat="0.0614696 -0.200163 0.113249 0.971252" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0781893 0.0307522 0.001" pos="0.209812 -0.31698 0.670743" quat="0.677016 0.193016 -0.516584 0.487376" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0693091 0.0258309 0.001" pos="0.0576171 -0.872943 0.659696" quat="0.743717 0.198552 -0.508711 0.385584" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0520329 0.0179907 0.001" pos="-0.0419763 -0.928647 0.643441" quat="0.874282 -0.41561 0.0647357 -0.242297" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0606568 0.0213595 0.001" pos="0.0695006 -0.206798 0.522042" quat="0.786972 -0.112024 0.407496 0.449524" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.102549 0.0434782 0.001" pos="-0.0631318 -0.188613 0.613116" quat="0.168691 -0.120119 -0.532156 0.820929" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.102047 0.0434821 0.001" pos="0.102632 -0.250791 0.634316" quat="0.354059 0.14881 0.0303161 0.92281" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123631 0.0458539 0.001" pos="0.316891 -0.333026 0.607657" quat="0.969509 0.238504 -0.0278115 0.0489318" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0934831 0.0382391 0.001" pos="-0.0612772 -0.943298 0.616515" quat="0.117809 -0.107516 0.0861651 -0.983431" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0519974 0.0188582 0.001" pos="-0.345045 -0.554047 0.765474" quat="0.631109 0.413619 -0.266585 0.599627" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.064088 0.0208167 0.001" pos="0.209665 -0.860872 0.705476" quat="0.954097 -0.296715 0.0350959 -0.0206814" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0467296 0.0179977 0.001" pos="0.189753 -0.285118 0.560843" quat="0.591555 -0.43283 0.108973 0.67145" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116421 0.0363653 0.001" pos="-0.286686 -0.534021 0.851499" quat="0.505048 -0.155737 -0.387843 -0.75515" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.1055 0.0325726 0.001" pos="0.072422 -0.283686 0.708059" quat="0.719178 -0.305098 -0.532735 -0.325411" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0657435 0.0225568 0.001" pos="0.117443 -0.216427 0.608789" quat="0.959276 -0.166388 -0.0742621 0.215847" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106099 0.0407952 0.001" pos="0.19805 -0.967423 0.639422" quat="0.924732 0.213653 0.0410477 -0.312311" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.052785 0.0222632 0.001" pos="0.0131625 -0.973125 0.570655" quat="0.511026 0.16967 0.110991 -0.835312" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0563104 0.0246745 0.001" pos="0.254138 -0.36089 0.587969" quat="0.986109 0.0442418 0.085615 -0.135282" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120718 0.0450143 0.001" pos="0.281267 -0.316479 0.48208" quat="0.870458 0.105944 0.460532 0.137802" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.117843 0.05 0.001" pos="-0.349522 -0.491426 0.751322" quat="0.053472 -0.130515 0.0455999 -0.988953" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113332 0.0398895 0.001" pos="-0.277996 -0.785791 0.706309" quat="0.585193 -0.230766 0.36565 -0.686" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.09401 0.0327843 0.001" pos="0.147998 -0.246925 0.586587" quat="0.535531 -0.283507 -0.309823 0.732694" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0951661 0.0334344 0.001" pos="0.204691 -0.780199 0.728288" quat="0.917285 0.0962735 -0.108164 0.370973" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0454652 0.015 0.001" pos="0.232182 -0.340171 0.537902" quat="0.844027 0.119671 0.490117 0.181885" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0740321 0.0267406 0.001" pos="-0.144178 -0.958958 0.586175" quat="0.474066 0.181162 0.343155 -0.790371" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.12117 0.041946 0.001" pos="0.0913174 -0.988709 0.741664" quat="0.563904 0.134412 -0.279945 -0.76523" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0409979 0.0161755 0.001" pos="0.115946 -0.367099 0.680428" quat="0.874989 -0.0444016 0.143162 0.460355" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111543 0.0408768 0.001" pos="0.223205 -0.77718 0.779808" quat="0.897755 0.142234 -0.101905 0.404253" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0847416 0.0327455 0.001" pos="-0.439382 -0.658755 0.627735" quat="0.520098 0.178587 -0.132007 -0.824729" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0734636 0.0312223 0.001" pos="0.127136 -0.196179 0.5707" quat="0.967144 -0.0242908 0.0698964 0.243221" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111748 0.0475417 0.001" pos="0.0439027 -0.792845 0.765688" quat="0.34653 0.260923 -0.289396 0.853279" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108351 0.0432854 0.001" pos="-0.472162 -0.572756 0.672063" quat="0.0666583 -0.175594 -0.0575462 0.980516" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0555028 0.0175192 0.001" pos="-0.0387054 -0.927648 0.647022" quat="0.968304 -0.022961 -0.0686733 -0.239048" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101718 0.0363218 0.001" pos="0.063723 -0.177499 0.570837" quat="0.917328 0.198917 0.240486 0.247202" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0575168 0.0181869 0.001" pos="0.00698309 -0.462757 0.728531" quat="0.235544 -0.273045 0.105676 -0.926714" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115722 0.05 0.001" pos="-0.188803 -0.977331 0.578181" quat="0.0440792 0.402798 -0.630452 -0.662074" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0903856 0.0348437 0.001" pos="0.222676 -0.803606 0.761144" quat="0.929199 -0.17573 -0.16801 0.278352" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0508056 0.0163238 0.001" pos="-0.011701 -0.911269 0.635536" quat="0.151007 0.268136 -0.319443 0.896245" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0960209 0.037445 0.001" pos="0.125067 -0.87806 0.770992" quat="0.713942 0.314251 -0.511174 0.36088" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0407446 0.015 0.001" pos="-0.000615433 -0.235711 0.647009" quat="0.0290773 0.308852 -0.0371276 0.94994" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0820706 0.0335251 0.001" pos="0.0539536 -0.335545 0.664425" quat="0.675802 -0.0823911 0.140231 0.718915" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0936211 0.0388476 0.001" pos="-0.0225363 -0.969185 0.604567" quat="0.926848 0.0465844 0.162293 -0.335326" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0962901 0.0427998 0.001" pos="0.218855 -0.313422 0.505297" quat="0.852404 -0.118138 0.399418 0.316094" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0954094 0.0313556 0.001" pos="0.283946 -0.399008 0.611575" quat="0.966329 0.131684 -0.0772658 -0.207115" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0797436 0.0347841 0.001" pos="0.0398823 -0.205813 0.558114" quat="0.936971 -0.022316 0.177468 0.300154" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0782639 0.0244738 0.001" pos="-0.273439 -0.396902 0.704248" quat="0.438192 -0.190384 -0.138932 0.867433" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0489742 0.0158917 0.001" pos="-0.120959 -0.230737 0.628389" quat="0.000114326 -0.424199 0.0220629 -0.9053" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.059486 0.0212225 0.001" pos="-0.227786 -0.891345 0.634356" quat="0.0491713 0.0496099 -0.115284 0.990874" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0511855 0.0173207 0.001" pos="0.211035 -0.329057 0.544952" quat="0.869158 -0.13596 0.38778 0.275146" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0838848 0.0332121 0.001" pos="0.235657 -0.838613 0.748118" quat="0.908395 0.393975 0.026167 0.137541" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0471246 0.0160825 0.001" pos="0.0986791 -0.382606 0.683682" quat="0.871518 -0.102556 -0.0632937 0.475324" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0897531 0.0280394 0.001" pos="0.157296 -0.246912 0.544949" quat="0.557084 -0.238131 0.180597 0.774813" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.078153 0.0259206 0.001" pos="-0.43237 -0.639892 0.599713" quat="0.280475 0.445313 -0.400613 -0.750026" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0948637 0.0300115 0.001" pos="-0.35462 -0.426047 0.753149" quat="0.407714 0.103024 0.270902 0.865891" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102457 0.0311691 0.001" pos="0.084695 -0.250275 0.724404" quat="0.817592 0.0573271 -0.572067 -0.0315691" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0969352 0.0381209 0.001" pos="-0.384638 -0.497724 0.712986" quat="0.0197624 -0.1998 -0.166621 0.965364" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117918 0.0439639 0.001" pos="-0.434558 -0.488325 0.729734" quat="0.392218 0.173469 0.156492 0.88971" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0403679 0.0168538 0.001" pos="0.102113 -0.921997 0.519473" quat="0.91644 0.161917 0.32389 -0.170341" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0564722 0.0244694 0.001" pos="0.100216 -0.231269 0.657996" quat="0.935343 -0.124312 -0.331124 0.00604063" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0700133 0.0283712 0.001" pos="0.0224505 -0.923332 0.677699" quat="0.196957 0.00817313 -0.531709 -0.823666" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0786237 0.0305004 0.001" pos="-0.0403924 -0.186996 0.506447" quat="0.6106 -0.367549 0.170024 0.680563" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0944393 0.0327373 0.001" pos="-0.192919 -0.907814 0.532127" quat="0.351641 0.335017 0.311249 -0.816845" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111988 0.0494956 0.001" pos="0.266951 -0.305546 0.610839" quat="0.972924 -0.0969532 -0.036378 0.206631" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0647238 0.0196279 0.001" pos="0.111335 -0.871278 0.732096" quat="0.734282 0.166984 -0.598814 0.272706" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.072957 0.0307727 0.001" pos="-0.154583 -0.404338 0.782988" quat="0.922815 -0.263923 -0.152777 0.235406" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0978717 0.0382075 0.001" pos="0.083407 -0.191266 0.679973" quat="0.551505 0.385199 -0.311674 0.671062" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.115608 0.05 0.001" pos="0.105691 -0.296953 0.640066" quat="0.683637 -0.328282 -0.0185663 0.651557" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0831405 0.0331805 0.001" pos="0.0988778 -0.228254 0.492571" quat="0.622522 -0.513865 0.16491 0.566757" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.119998 0.0430222 0.001" pos="0.275321 -0.871739 0.735229" quat="0.931826 0.361239 0.0152079 -0.0312412" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0936173 0.0289402 0.001" pos="0.185902 -0.397278 0.68867" quat="0.776531 -0.241795 -0.530663 -0.238602" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0429799 0.015 0.001" pos="-0.148616 -0.916823 0.670846" quat="0.115876 -0.27571 0.021754 -0.953983" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.109958 0.0483064 0.001" pos="0.00312971 -0.510522 0.759327" quat="0.487852 -0.105389 -0.488634 -0.715633" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121921 0.0416496 0.001" pos="-0.223023 -0.780811 0.666553" quat="0.679707 -0.293733 0.280083 -0.610961" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0847212 0.0295588 0.001" pos="-0.427161 -0.486348 0.617009" quat="0.436504 0.125003 0.431342 0.779604" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0467394 0.015027 0.001" pos="0.180622 -0.344704 0.539186" quat="0.741401 -0.407427 0.222777 0.484457" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.05777 0.0210902 0.001" pos="-0.197632 -0.712811 0.720725" quat="0.916961 0.119985 -0.19426 -0.327182" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0614476 0.0274695 0.001" pos="-0.248381 -0.496932 0.824127" quat="0.815137 -0.251239 -0.518761 -0.0575987" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0460798 0.0169562 0.001" pos="-0.42615 -0.600787 0.600947" quat="0.347746 0.355525 0.0883744 -0.863055" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0688832 0.0234129 0.001" pos="-0.163982 -0.894189 0.588093" quat="0.137532 0.292734 -0.492332 -0.808085" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10713 0.034706 0.001" pos="-0.170703 -0.25859 0.638891" quat="0.0696812 -0.28122 -0.0684413 -0.95466" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114152 0.0381981 0.001" pos="0.209321 -0.260908 0.649827" quat="0.961211 -0.0508014 -0.254467 -0.0934815" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0472836 0.0177398 0.001" pos="0.176242 -0.365582 0.662138" quat="0.821432 0.164102 -0.543985 0.0489935" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0431333 0.01786 0.001" pos="-0.312653 -0.655925 0.737345" quat="0.085225 -0.018488 -0.446936 0.890305" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0887872 0.0369057 0.001" pos="0.193905 -0.270736 0.530531" quat="0.753717 0.0253324 0.442155 0.485559" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0943334 0.0349788 0.001" pos="0.237673 -0.889447 0.706485" quat="0.965338 -0.211308 0.0847157 -0.12765" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0481142 0.0161634 0.001" pos="-0.240328 -0.74043 0.727349" quat="0.803354 0.0986006 -0.0423536 -0.585753" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0909886 0.0408554 0.001" pos="-0.0382754 -0.408843 0.670734" quat="0.122799 -0.0578182 0.147113 0.979763" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0549322 0.017343 0.001" pos="0.0883563 -0.906523 0.753915" quat="0.263574 -0.284704 0.311575 -0.867406" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0656175 0.0254566 0.001" pos="0.170779 -0.287876 0.655929" quat="0.582393 0.186497 -0.309856 0.728029" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.112111 0.0367013 0.001" pos="0.112145 -0.993348 0.584645" quat="0.738296 -0.000221221 0.379907 -0.557306" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119477 0.0475047 0.001" pos="-0.179534 -0.976319 0.520072" quat="0.062432 0.633454 -0.395925 -0.661877" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101101 0.0356208 0.001" pos="0.198594 -0.256496 0.535654" quat="0.622521 -0.239673 0.0795117 0.740744" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120338 0.05 0.001" pos="0.0572261 -0.472307 0.81406" quat="0.281242 -0.560948 0.00895895 -0.778562" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0785719 0.0262383 0.001" pos="-0.434811 -0.651253 0.674253" quat="0.423441 -0.384868 0.309651 -0.759401" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100999 0.0385004 0.001" pos="0.147802 -0.357075 0.726789" quat="0.929933 0.104642 -0.107441 0.335756" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0520041 0.0216976 0.001" pos="0.195445 -0.365353 0.544787" quat="0.860079 0.308693 0.304906 0.268337" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.114436 0.0466705 0.001" pos="0.165864 -0.195399 0.604873" quat="0.959076 -0.16968 -0.13128 0.184788" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0453967 0.0187341 0.001" pos="0.215367 -0.345479 0.533286" quat="0.811421 -0.139115 0.412011 0.3905" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0865809 0.0388319 0.001" pos="-0.228674 -0.918324 0.560828" quat="0.05703 0.35719 -0.144161 -0.921076" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0906008 0.0375951 0.001" pos="-0.139809 -0.927814 0.532904" quat="0.581458 0.341665 0.246178 -0.696109" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.064162 0.0257612 0.001" pos="0.212714 -0.308514 0.543214" quat="0.825378 -0.11536 0.375975 0.405075" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0531393 0.0224492 0.001" pos="-0.104814 -0.929045 0.637024" quat="0.832942 -0.229417 -0.031338 -0.502588" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0694698 0.0302399 0.001" pos="-0.339923 -0.662502 0.734636" quat="0.0174412 -0.00991071 -0.333733 0.942454" material="leaf"/>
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
    <body name="avocado" pos="-0.010016 -0.345105 0.582817" quat="0.999974 -0.00593563 0.00397692 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021145 0.021145 0.0269557" pos="0 0 -0.00400858" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176295 0.0176295 0.0256927" pos="0 0 0.00527156" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0289643 0.000642856 0.00179115 0.0589618" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000642856 0.00179115 0.0589618 0.00257142 0.0071646 0.0889594" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00257142 0.0071646 0.0889594 0.0057857 0.0161203 0.118957" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0665362 0.0467392 0.546654" xyaxes="-0.989757 -0.142764 0 -0.0129864 0.0900326 0.995854" fovy="69.4"/>
  </worldbody>
</mujoco>
