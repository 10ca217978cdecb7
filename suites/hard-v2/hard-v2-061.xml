<mujoco model="hard-v2-061">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315308" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315308 0.102586 -0.536396 0.456028" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.102586 -0.536396 0.456028 0.187751 -0.583482 0.524236" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.187751 -0.583482 0.524236 0.220313 -0.595329 0.590408" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.187751 -0.583482 0.524236 0.229162 -0.632727 0.57311" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.102586 -0.536396 0.456028 0.118185 -0.571045 0.569188" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.118185 -0.571045 0.569188 0.0975394 -0.596757 0.658499" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.118185 -0.571045 0.569188 0.109843 -0.579131 0.651779" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.118185 -0.571045 0.569188 0.170675 -0.580662 0.621259" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.102586 -0.536396 0.456028 0.148538 -0.548376 0.577828" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.148538 -0.548376 0.577828 0.180058 -0.508764 0.645024" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.148538 -0.548376 0.577828 0.16042 -0.580187 0.663709" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.148538 -0.548376 0.577828 0.155906 -0.507162 0.666484" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.315308 -0.0408195 -0.41711 0.538365" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0408195 -0.41711 0.538365 -0.093229 -0.393979 0.690647" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.093229 -0.393979 0.690647 -0.123398 -0.36009 0.733778" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.093229 -0.393979 0.690647 -0.155354 -0.389625 0.777467" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.093229 -0.393979 0.690647 -0.120961 -0.361596 0.738024" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0408195 -0.41711 0.538365 -0.0790914 -0.419444 0.712329" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0790914 -0.419444 0.712329 -0.163534 -0.413462 0.806168" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0790914 -0.419444 0.712329 -0.0862466 -0.378345 0.779778" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0790914 -0.419444 0.712329 -0.159497 -0.422182 0.816152" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0408195 -0.41711 0.538365 0.0011365 -0.323876 0.637044" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.315308 -0.112217 -0.561603 0.559519" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.112217 -0.561603 0.559519 -0.161717 -0.524559 0.723609" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.161717 -0.524559 0.723609 -0.235404 -0.504805 0.797019" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.161717 -0.524559 0.723609 -0.155016 -0.528826 0.841646" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.161717 -0.524559 0.723609 -0.259269 -0.505128 0.808029" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.112217 -0.561603 0.559519 -0.133004 -0.596838 0.765273" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.133004 -0.596838 0.765273 -0.217515 -0.648747 0.89625" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.133004 -0.596838 0.765273 -0.164304 -0.672924 0.866151" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.133004 -0.596838 0.765273 -0.189799 -0.568212 0.8857" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.112217 -0.561603 0.559519 -0.25889 -0.53378 0.673583" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.25889 -0.53378 0.673583 -0.330662 -0.478064 0.745508" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.25889 -0.53378 0.673583 -0.360444 -0.502581 0.715873" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.315308 0.0384849 -0.593589 0.469963" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0384849 -0.593589 0.469963 0.048444 -0.565322 0.596053" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.048444 -0.565322 0.596053 0.0531738 -0.579756 0.672747" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.048444 -0.565322 0.596053 0.0889271 -0.562711 0.680408" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0384849 -0.593589 0.469963 0.136388 -0.637516 0.519571" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.136388 -0.637516 0.519571 0.198564 -0.618687 0.563679" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.136388 -0.637516 0.519571 0.18909 -0.628805 0.573084" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.136388 -0.637516 0.519571 0.194266 -0.692991 0.537021" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.093229 -0.393979 0.690647 0.02853 -0.348499 0.65292" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.119957 0.05 0.001" pos="-0.196743 -0.280131 0.65791" quat="0.419692 -0.181327 0.233393 0.8582" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.109884 0.0366933 0.001" pos="-0.370359 -0.441915 0.615438" quat="0.475481 -0.196426 0.35118 0.782309" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0413198 0.0154092 0.001" pos="-0.125171 -0.379872 0.824005" quat="0.516302 -0.708088 -0.35761 -0.322735" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11775 0.042331 0.001" pos="-0.327092 -0.520123 0.699152" quat="0.102666 0.256437 0.278697 -0.919798" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124956 0.0493622 0.001" pos="0.0541527 -0.457441 0.689391" quat="0.482882 0.257769 0.13357 0.826159" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0678899 0.0212709 0.001" pos="-0.156656 -0.502749 0.817692" quat="0.694912 0.100755 0.0619667 0.709299" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108778 0.0405743 0.001" pos="0.237937 -0.519894 0.508945" quat="0.841654 0.0363797 0.240827 0.481973" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124585 0.0410305 0.001" pos="0.0742797 -0.470408 0.696382" quat="0.465805 0.416889 0.153049 0.765379" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0737506 0.0284185 0.001" pos="-0.0695722 -0.29827 0.715567" quat="0.842811 0.00767707 -0.030877 0.537268" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0933379 0.0376197 0.001" pos="-0.299404 -0.445212 0.73868" quat="0.340991 -0.199761 0.114076 0.911486" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0759583 0.0285114 0.001" pos="0.157941 -0.657647 0.649621" quat="0.292957 -0.527088 -0.146022 -0.784239" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111998 0.0410692 0.001" pos="-0.297103 -0.558802 0.692129" quat="0.161077 0.234269 -0.013141 -0.958645" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0810255 0.0273567 0.001" pos="-0.108819 -0.338945 0.840918" quat="0.632663 0.564854 -0.110346 0.518171" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0551865 0.0204469 0.001" pos="-0.156463 -0.685395 0.885826" quat="0.818392 -0.277503 -0.0982346 -0.493534" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110427 0.0463123 0.001" pos="-0.0921891 -0.493261 0.881107" quat="0.88232 0.00527471 -0.242616 0.403263" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0584703 0.0239531 0.001" pos="-0.180984 -0.360273 0.788643" quat="0.469622 -0.0651225 -0.077625 0.877034" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0936067 0.038989 0.001" pos="-0.142691 -0.718984 0.90509" quat="0.838585 -0.18687 -0.135059 -0.493572" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0963186 0.029745 0.001" pos="0.19184 -0.587176 0.73208" quat="0.768377 -0.270399 -0.229071 -0.532923" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0910957 0.0327819 0.001" pos="-0.22031 -0.616902 0.933814" quat="0.46423 0.119181 -0.556785 0.678437" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0496187 0.019082 0.001" pos="-0.301738 -0.437393 0.786555" quat="0.842556 0.117909 -0.318457 0.418069" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121265 0.0386691 0.001" pos="-0.13793 -0.292851 0.802455" quat="0.648702 0.0172426 -0.21769 0.72904" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0753851 0.0280835 0.001" pos="0.141425 -0.585052 0.680351" quat="0.952119 0.29056 -0.0944866 -0.010786" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0837813 0.0293956 0.001" pos="0.0627554 -0.488885 0.66025" quat="0.128708 0.155292 0.249386 0.947167" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.086142 0.0264178 0.001" pos="0.142298 -0.544705 0.708521" quat="0.142966 0.60166 0.103415 0.779019" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116828 0.0448213 0.001" pos="0.127574 -0.605237 0.743317" quat="0.352396 -0.522293 0.150776 -0.76177" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0403142 0.0169944 0.001" pos="0.152584 -0.58014 0.673529" quat="0.0154443 0.579859 -0.0135476 0.814458" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.110638 0.038339 0.001" pos="0.116791 -0.286029 0.605795" quat="0.945546 0.257318 0.162815 0.114985" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0605877 0.0263721 0.001" pos="0.130955 -0.507682 0.644487" quat="0.78491 -0.0040733 -0.238598 0.571814" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0451918 0.0166942 0.001" pos="-0.202739 -0.458291 0.797426" quat="0.404263 0.104447 -0.0546976 -0.907012" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0671075 0.0237895 0.001" pos="-0.202107 -0.429914 0.724864" quat="0.258806 0.106549 0.105286 -0.954244" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.101957 0.0313315 0.001" pos="0.172409 -0.417949 0.592682" quat="0.766083 0.0407905 0.162301 0.620573" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112235 0.0482201 0.001" pos="0.219932 -0.413272 0.618249" quat="0.865607 0.105951 0.152242 0.465103" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.109693 0.0431417 0.001" pos="-0.0473356 -0.269724 0.750241" quat="0.875564 0.0120501 -0.131441 0.464721" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0469207 0.0155011 0.001" pos="-0.248051 -0.565429 0.798657" quat="0.475749 -0.288625 0.144426 -0.81823" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.119226 0.05 0.001" pos="-0.254528 -0.373623 0.797521" quat="0.641324 -0.0586225 -0.094105 0.759218" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0610105 0.0243016 0.001" pos="-0.362139 -0.43093 0.72571" quat="0.65638 -0.061971 -0.201351 0.724419" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119682 0.047315 0.001" pos="0.256559 -0.503567 0.717452" quat="0.92331 -0.072812 -0.245631 0.286118" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.113175 0.0448997 0.001" pos="-0.00679081 -0.685118 0.640239" quat="0.484959 0.20469 -0.418665 -0.740024" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.075135 0.0313455 0.001" pos="-0.266642 -0.578906 0.914451" quat="0.416947 0.150653 -0.033522 0.895731" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0420617 0.015 0.001" pos="-0.243603 -0.696572 0.879272" quat="0.502594 -0.137133 0.487231 -0.700856" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123909 0.0450124 0.001" pos="-0.148568 -0.54532 0.794149" quat="0.60645 -0.115861 -0.0958937 -0.780768" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122507 0.05 0.001" pos="-0.171025 -0.767874 0.863667" quat="0.690853 -0.304976 0.222195 -0.616718" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.080014 0.0338538 0.001" pos="0.0289517 -0.495855 0.695882" quat="0.418079 0.313025 0.00318775 0.852769" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0900204 0.0297333 0.001" pos="-0.153218 -0.631228 0.852686" quat="0.707772 -0.102149 -0.0436172 -0.697655" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0940828 0.0396648 0.001" pos="-0.221844 -0.754584 0.822713" quat="0.48036 0.0697481 0.290426 -0.824646" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0558441 0.0242058 0.001" pos="-0.136218 -0.478914 0.843031" quat="0.68241 -0.357584 -0.0804538 -0.632437" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0975101 0.0434191 0.001" pos="0.151552 -0.633191 0.683927" quat="0.886084 -0.389937 0.0518272 -0.24519" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121774 0.05 0.001" pos="0.201614 -0.486487 0.598622" quat="0.688221 0.193653 0.0111004 0.69909" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0718165 0.0278581 0.001" pos="-0.122869 -0.471224 0.874367" quat="0.778252 -0.283127 -0.300299 -0.473269" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0802429 0.0291345 0.001" pos="-0.122419 -0.392532 0.887538" quat="0.79019 -0.275412 -0.545242 -0.0495903" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0526923 0.0201089 0.001" pos="-0.219507 -0.441324 0.791361" quat="0.211078 0.110407 0.406068 -0.88225" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116463 0.0431513 0.001" pos="0.28099 -0.542349 0.646562" quat="0.954989 -0.264793 -0.123887 0.0503282" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0867352 0.0285204 0.001" pos="-0.277541 -0.536184 0.851298" quat="0.141611 -0.15685 -0.221586 0.951968" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0574616 0.0194547 0.001" pos="0.0467742 -0.614028 0.659208" quat="0.251165 -0.0415608 -0.0442431 -0.966039" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0875507 0.0282402 0.001" pos="0.213133 -0.672799 0.606267" quat="0.805402 0.241536 -0.0702 -0.536712" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0872044 0.0311302 0.001" pos="-0.166773 -0.623971 0.978587" quat="0.693484 0.500203 -0.331503 0.398727" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104722 0.0434673 0.001" pos="0.135992 -0.404949 0.619998" quat="0.583768 0.093024 0.181999 0.785772" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0812883 0.0335741 0.001" pos="-0.289257 -0.402255 0.786495" quat="0.818035 0.200457 -0.139477 0.520751" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0508422 0.0225909 0.001" pos="0.0354355 -0.57876 0.661705" quat="0.11623 0.080605 0.156487 0.977499" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112908 0.0432669 0.001" pos="-0.212803 -0.430973 0.786392" quat="0.309247 -0.206485 -0.105877 -0.922236" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0461732 0.016502 0.001" pos="-0.179958 -0.480724 0.808765" quat="0.779655 0.235865 -0.354367 0.459271" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.08326 0.0368071 0.001" pos="0.106386 -0.46317 0.688389" quat="0.284606 0.229 -0.0923842 0.926296" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0630087 0.0270665 0.001" pos="0.122934 -0.489662 0.694364" quat="0.146679 0.336684 -0.0374705 0.929368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0477165 0.0174382 0.001" pos="-0.139313 -0.424845 0.862888" quat="0.724018 -0.410971 -0.418557 -0.36292" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0588731 0.017882 0.001" pos="-0.203503 -0.463054 0.777807" quat="0.301581 0.139053 0.0325968 -0.942683" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.110255 0.0384147 0.001" pos="0.20872 -0.699947 0.617691" quat="0.805764 0.0511357 -0.0197445 -0.589695" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0425803 0.0151648 0.001" pos="-0.298573 -0.472895 0.780979" quat="0.332337 -0.219675 0.104437 0.911256" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0562562 0.0240576 0.001" pos="0.072154 -0.325916 0.642503" quat="0.915707 0.399758 -0.0408665 0.0022021" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101888 0.0383743 0.001" pos="-0.375834 -0.52264 0.819729" quat="0.170958 -0.574212 -0.126217 -0.790648" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0924523 0.0377599 0.001" pos="-0.185037 -0.465099 0.858162" quat="0.588848 0.524889 -0.208904 0.578022" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120346 0.0410012 0.001" pos="-0.243671 -0.333692 0.679997" quat="0.103464 -0.196554 -0.0192631 0.974829" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0615877 0.0251215 0.001" pos="-0.121179 -0.462931 0.750541" quat="0.678402 0.00683618 -0.289125 -0.675375" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0495728 0.0220728 0.001" pos="-0.239134 -0.570419 0.783121" quat="0.489018 -0.209199 0.0943192 -0.841547" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0935277 0.0311206 0.001" pos="0.0798706 -0.641385 0.627607" quat="0.358495 -0.174104 0.284017 -0.872069" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106349 0.04759 0.001" pos="-0.262253 -0.386472 0.766844" quat="0.18539 -0.145074 0.204839 0.950066" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.105103 0.0465397 0.001" pos="0.135139 -0.452769 0.686724" quat="0.834702 0.0224306 -0.0288299 0.549489" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0940612 0.0407943 0.001" pos="0.236698 -0.558045 0.719189" quat="0.908542 0.212017 -0.309043 -0.184642" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0623056 0.027724 0.001" pos="-0.169383 -0.34028 0.804098" quat="0.596496 -0.155928 -0.318624 0.71997" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112783 0.0460879 0.001" pos="-0.331166 -0.604596 0.869104" quat="0.142961 -0.0988035 -0.196089 0.965064" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122625 0.05 0.001" pos="0.0415922 -0.466084 0.690544" quat="0.443472 0.235312 0.13565 0.854143" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.107294 0.0454097 0.001" pos="-0.2759 -0.641747 0.900727" quat="0.109048 0.165762 0.0613819 0.978194" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0631312 0.0213966 0.001" pos="-0.184671 -0.459227 0.844484" quat="0.434913 0.358591 0.291335 0.772908" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0907461 0.0358838 0.001" pos="-0.174772 -0.323478 0.802368" quat="0.564704 -0.0747649 -0.225418 0.790383" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0892546 0.0381179 0.001" pos="0.16093 -0.548742 0.659789" quat="0.170059 0.445359 0.161914 0.864013" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119168 0.0487428 0.001" pos="-0.360822 -0.376534 0.7207" quat="0.498798 0.420718 0.429642 0.624183" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105246 0.0419361 0.001" pos="-0.196133 -0.4501 0.676463" quat="0.0853442 0.235421 -0.214048 -0.944181" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0647801 0.0286532 0.001" pos="0.176478 -0.58992 0.628964" quat="0.648109 -0.0471488 -0.71624 0.254425" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0909831 0.0313394 0.001" pos="-0.217412 -0.610293 0.868149" quat="0.445206 -0.0861705 -0.109642 -0.884503" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101861 0.0346869 0.001" pos="0.0851624 -0.41427 0.661697" quat="0.390062 0.212531 0.468583 0.763618" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.119991 0.0496608 0.001" pos="-0.364479 -0.486856 0.72884" quat="0.0988909 -0.279804 0.0786552 0.951706" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0578956 0.0179778 0.001" pos="0.209525 -0.631088 0.651165" quat="0.88593 0.237787 -0.0465798 -0.395495" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0756672 0.0339095 0.001" pos="-0.153367 -0.491325 0.848275" quat="0.753733 -0.0444452 -0.132072 0.642237" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110976 0.0452596 0.001" pos="-0.290783 -0.553512 0.920633" quat="0.427624 0.0260723 -0.266671 0.863333" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0590129 0.0232179 0.001" pos="0.0248168 -0.610422 0.65689" quat="0.0898639 0.0253154 -0.156047 -0.983328" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0783479 0.0339478 0.001" pos="-0.00606826 -0.352969 0.72545" quat="0.619992 -0.277524 -0.542544 -0.494204" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0726354 0.0281357 0.001" pos="-0.223205 -0.441356 0.758813" quat="0.328631 -0.0328786 0.393542 -0.857931" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103003 0.0397008 0.001" pos="-0.234373 -0.507516 0.78966" quat="0.392792 0.117231 -0.0346106 -0.911467" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0483144 0.0186902 0.001" pos="0.13185 -0.483337 0.674933" quat="0.230038 0.277835 -0.000558354 0.932679" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0780502 0.0251482 0.001" pos="-0.283475 -0.41731 0.79941" quat="0.56361 -0.178465 -0.196853 0.78214" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120509 0.041204 0.001" pos="-0.340492 -0.609971 0.795687" quat="0.339868 0.252693 -0.487172 -0.76374" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.107792 0.0402076 0.001" pos="0.175769 -0.773008 0.455692" quat="0.701152 -0.0454667 0.476889 -0.528105" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0968934 0.0358743 0.001" pos="-0.142883 -0.684601 0.965938" quat="0.876049 -0.197522 -0.340457 -0.278589" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0413422 0.015 0.001" pos="-0.192857 -0.436102 0.76473" quat="0.191102 0.199383 -0.0288063 -0.960675" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0974126 0.0429966 0.001" pos="0.193922 -0.581943 0.709508" quat="0.944371 -0.166467 -0.283535 0.00772374" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.11564 0.0361249 0.001" pos="0.122485 -0.564694 0.739819" quat="0.187104 -0.524577 0.038995 -0.829633" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.118114 0.0421076 0.001" pos="-0.418715 -0.536677 0.674381" quat="0.083446 0.150107 -0.20869 -0.962784" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0676238 0.0279888 0.001" pos="-0.151229 -0.336126 0.79465" quat="0.639889 -0.0496095 -0.230076 0.731537" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.117002 0.0353515 0.001" pos="-0.316465 -0.615454 0.821013" quat="0.0660341 -0.117437 0.0427101 0.989962" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.049124 0.0172787 0.001" pos="0.139541 -0.579566 0.64729" quat="0.954135 -0.25489 0.121131 -0.0999241" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102427 0.0429627 0.001" pos="0.0817618 -0.664317 0.66391" quat="0.407349 -0.0708716 0.0517147 -0.909049" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0660572 0.0206662 0.001" pos="-0.317872 -0.464722 0.641741" quat="0.4696 -0.286884 0.0571597 0.83301" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.103628 0.0400376 0.001" pos="-0.256963 -0.406176 0.739311" quat="0.0710831 -0.222232 0.15249 0.960368" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.122705 0.0391138 0.001" pos="0.0334785 -0.619593 0.64669" quat="0.245962 -0.0666503 -0.255903 -0.93251" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.119156 0.0480567 0.001" pos="-0.163662 -0.659653 0.867884" quat="0.493339 -0.474125 0.383563 -0.620244" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0553397 0.0170481 0.001" pos="-0.389983 -0.529894 0.663672" quat="0.210873 0.295026 0.162845 -0.917591" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.06088 0.0191728 0.001" pos="-0.0976261 -0.48664 0.781638" quat="0.580184 -0.458651 0.113641 -0.663409" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.107429 0.035161 0.001" pos="-0.00961257 -0.60134 0.666813" quat="0.103051 -0.0390416 -0.229417 -0.96707" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0595936 0.022908 0.001" pos="0.217477 -0.529926 0.622906" quat="0.652412 0.267643 -0.0964339 0.702443" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0923669 0.0288207 0.001" pos="-0.204233 -0.349104 0.67826" quat="0.126505 -0.180921 -0.0501449 0.974038" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.11388 0.0475031 0.001" pos="-0.228503 -0.495489 0.774417" quat="0.459439 -0.0615178 0.138845 -0.87513" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.122671 0.0470565 0.001" pos="0.145509 -0.791252 0.473992" quat="0.633422 0.145 0.143229 -0.746483" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0724709 0.0317361 0.001" pos="-0.130246 -0.509161 0.890145" quat="0.870893 0.00339515 -0.226993 0.4359" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0514075 0.0177274 0.001" pos="0.177106 -0.756455 0.546385" quat="0.536617 -0.287819 0.26887 -0.746265" material="leaf"/>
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
    <body name="avocado" pos="-0.0120679 -0.355783 0.560151" quat="0.993295 0.0355355 0.110013 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208074 0.0208074 0.0271274" pos="0 0 -0.0103164" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0134451 0.0134451 0.023877" pos="0 0 0.0135668" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0354438 0.00215527 0.00157028 0.0565118" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00215527 0.00157028 0.0565118 0.00862107 0.00628111 0.0775799" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00862107 0.00628111 0.0775799 0.0193974 0.0141325 0.0986479" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0517563 -0.0408509 0.518463" xyaxes="-0.990996 -0.133893 0 -0.0229705 0.170014 0.985174" fovy="69.4"/>
  </worldbody>
</mujoco>
