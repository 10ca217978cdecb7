<mujoco model="hard-v2-207">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.344419" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.344419 0.0944628 -0.453444 0.580278" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0944628 -0.453444 0.580278 0.179915 -0.48791 0.745263" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.179915 -0.48791 0.745263 0.294148 -0.512146 0.836234" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.179915 -0.48791 0.745263 0.292951 -0.480927 0.828414" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0944628 -0.453444 0.580278 0.199807 -0.366279 0.687949" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.199807 -0.366279 0.687949 0.222617 -0.324734 0.807524" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.199807 -0.366279 0.687949 0.309869 -0.326761 0.754071" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.344419 -0.047589 -0.428423 0.531715" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.047589 -0.428423 0.531715 -0.0123888 -0.360265 0.637233" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0123888 -0.360265 0.637233 -0.0189078 -0.338535 0.712908" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0123888 -0.360265 0.637233 -0.011343 -0.3458 0.725048" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0123888 -0.360265 0.637233 -0.036214 -0.317335 0.729201" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.047589 -0.428423 0.531715 -0.0590995 -0.303252 0.615849" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0590995 -0.303252 0.615849 -0.0929008 -0.249617 0.692072" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0590995 -0.303252 0.615849 -0.0314393 -0.238944 0.667734" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.047589 -0.428423 0.531715 -0.135234 -0.413827 0.633758" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.135234 -0.413827 0.633758 -0.154536 -0.399879 0.711871" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.135234 -0.413827 0.633758 -0.14503 -0.39103 0.713578" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.344419 -0.123241 -0.597036 0.589699" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.123241 -0.597036 0.589699 -0.232296 -0.718607 0.741087" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.232296 -0.718607 0.741087 -0.234713 -0.775461 0.85378" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.232296 -0.718607 0.741087 -0.291411 -0.804009 0.797407" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.123241 -0.597036 0.589699 -0.18887 -0.709815 0.751467" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.18887 -0.709815 0.751467 -0.178799 -0.750771 0.874713" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.18887 -0.709815 0.751467 -0.201559 -0.745819 0.888023" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.344419 0.0545912 -0.582023 0.534546" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0545912 -0.582023 0.534546 0.151235 -0.609343 0.635215" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.151235 -0.609343 0.635215 0.208803 -0.5911 0.696592" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.151235 -0.609343 0.635215 0.226548 -0.585782 0.685646" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0545912 -0.582023 0.534546 0.141293 -0.63136 0.615318" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.141293 -0.63136 0.615318 0.184964 -0.630822 0.690822" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.141293 -0.63136 0.615318 0.214933 -0.62342 0.672932" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.0118464 -0.352763 0.682779 -0.032762 -0.37863 0.687289" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.101937 0.0449601 0.001" pos="0.0662453 -0.2895 0.77208" quat="0.963208 0.0361125 -0.220924 0.148721" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0479807 0.0191272 0.001" pos="0.324109 -0.451754 0.786143" quat="0.685973 -0.623231 0.0293867 0.37438" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.111657 0.0421851 0.001" pos="0.280408 -0.625112 0.877834" quat="0.692369 -0.127236 -0.167644 -0.690168" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0604869 0.0226566 0.001" pos="-0.207571 -0.358159 0.681529" quat="0.326039 -0.0101041 0.062027 0.943265" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0911102 0.0367392 0.001" pos="-0.0887749 -0.469212 0.747541" quat="0.842264 -0.273007 -0.186073 -0.425953" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0459394 0.0173556 0.001" pos="0.247758 -0.531864 0.666762" quat="0.800844 0.180755 0.302729 0.484077" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0887491 0.0398756 0.001" pos="0.298592 -0.384795 0.844733" quat="0.924769 -0.104629 -0.156493 -0.330705" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0850222 0.031577 0.001" pos="0.0643594 -0.386274 0.723968" quat="0.949117 0.0134979 -0.247391 -0.194402" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.1 0.0301771 0.001" pos="0.205072 -0.678384 0.761538" quat="0.67258 -0.297226 -0.228049 -0.638189" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0812699 0.030297 0.001" pos="-0.256045 -0.690339 0.864561" quat="0.322001 0.141202 -0.41055 0.841324" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0662433 0.0288059 0.001" pos="-0.101859 -0.767965 0.869973" quat="0.918706 -0.368586 0.00386497 -0.141802" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0808974 0.0275005 0.001" pos="0.218104 -0.569004 0.779686" quat="0.496546 0.457621 -0.446148 0.587348" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.049307 0.0178044 0.001" pos="-0.167556 -0.800172 0.893025" quat="0.873662 -0.0330416 -0.0261816 -0.484704" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0577246 0.0245138 0.001" pos="0.315567 -0.453183 0.873025" quat="0.754604 0.278981 -0.120167 0.581638" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.058707 0.0198082 0.001" pos="0.262405 -0.27283 0.744679" quat="0.678034 0.207344 0.0218086 0.704843" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121603 0.0472589 0.001" pos="-0.226134 -0.92398 0.794966" quat="0.799318 -0.316258 0.197611 -0.471191" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.121109 0.0472438 0.001" pos="-0.271808 -0.458089 0.695511" quat="0.16981 -0.114602 0.327472 -0.922384" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0532971 0.0219732 0.001" pos="0.191273 -0.532844 0.724161" quat="0.614009 0.129413 -0.20899 0.750046" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111268 0.0379702 0.001" pos="0.207834 -0.536745 0.798406" quat="0.474293 0.462085 -0.283315 0.693727" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.046538 0.015 0.001" pos="-0.206227 -0.400151 0.672453" quat="0.0538431 0.00636553 0.269912 0.961357" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0638056 0.0260656 0.001" pos="-0.254713 -0.836799 0.855286" quat="0.779753 -0.324778 -0.314042 -0.433454" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0534467 0.0226525 0.001" pos="-0.170483 -0.775105 0.877431" quat="0.981811 0.0723984 -0.174826 0.015541" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0641258 0.0201582 0.001" pos="0.254998 -0.624706 0.659171" quat="0.977145 -0.157265 0.129435 0.0608449" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0530944 0.0230121 0.001" pos="-0.247727 -0.697118 0.879908" quat="0.372291 -7.87423e-06 -0.487433 0.789816" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0684554 0.0261928 0.001" pos="-0.232214 -0.812056 0.838894" quat="0.7662 -0.363695 -0.278856 -0.450448" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0642424 0.0220906 0.001" pos="0.155465 -0.290128 0.831448" quat="0.199135 0.191391 0.153781 0.948718" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0945262 0.0340409 0.001" pos="0.292675 -0.569306 0.880521" quat="0.728109 0.207079 -0.515835 -0.40111" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0903742 0.0312614 0.001" pos="-0.0930822 -0.698612 0.890523" quat="0.886187 -0.36049 -0.257786 0.135153" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0911792 0.0381542 0.001" pos="0.138925 -0.699117 0.757832" quat="0.348734 -0.401979 0.067921 -0.84391" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0437751 0.019322 0.001" pos="0.296327 -0.275129 0.761974" quat="0.680869 0.192969 -0.000873713 0.706526" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0808363 0.0270906 0.001" pos="-0.206158 -0.712053 0.918935" quat="0.790581 0.154224 -0.346346 0.480875" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0487977 0.0208266 0.001" pos="0.282606 -0.342341 0.820235" quat="0.92926 -0.326528 -0.0489753 -0.165701" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120588 0.0452955 0.001" pos="0.377823 -0.43356 0.751414" quat="0.768747 0.502407 -0.256647 -0.301244" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0556543 0.0232858 0.001" pos="0.217569 -0.554192 0.748204" quat="0.394167 0.530179 -0.128256 0.739658" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0753611 0.0327141 0.001" pos="-0.114714 -0.761986 0.851751" quat="0.958343 -0.177607 -0.0965524 -0.201771" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0483007 0.0171842 0.001" pos="0.307986 -0.325479 0.684247" quat="0.895457 -0.202139 0.324558 0.227946" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0997858 0.0426362 0.001" pos="0.257869 -0.397857 0.812914" quat="0.776907 0.305185 -0.0166513 0.550455" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0488851 0.0200968 0.001" pos="0.306599 -0.457807 0.859599" quat="0.766375 0.271374 -0.101609 0.573324" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0509864 0.0223233 0.001" pos="-0.171246 -0.816055 0.868787" quat="0.746437 -0.00769735 0.0669811 -0.662032" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0682928 0.0210484 0.001" pos="0.284038 -0.575593 0.889244" quat="0.561141 -0.35275 -0.100635 -0.741998" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123606 0.0467906 0.001" pos="-0.0298402 -0.140254 0.650572" quat="0.822571 0.094674 0.129924 0.545466" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0730295 0.0222516 0.001" pos="-0.153053 -0.810522 0.853042" quat="0.867185 -0.0412243 -0.0177991 -0.495957" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0755297 0.0303837 0.001" pos="-0.0812883 -0.379924 0.774683" quat="0.376008 -0.324667 0.0368643 -0.867093" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0613981 0.027082 0.001" pos="0.287076 -0.586673 0.639038" quat="0.942333 0.0902304 0.320172 -0.0368425" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.10142 0.0360177 0.001" pos="-0.307915 -0.71537 0.920108" quat="0.26806 0.336956 0.0331792 0.901944" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.116952 0.0438284 0.001" pos="0.383445 -0.454245 0.767184" quat="0.879547 0.363654 0.284208 0.115663" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.103635 0.0366428 0.001" pos="0.173205 -0.518513 0.701601" quat="0.670894 0.255798 0.0296933 0.695404" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0478068 0.0156925 0.001" pos="0.249649 -0.268706 0.798873" quat="0.642904 -0.549424 -0.280744 0.453861" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.089795 0.0384381 0.001" pos="-0.111908 -0.330146 0.74431" quat="0.00931251 0.14283 0.496785 0.855989" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0695155 0.0247669 0.001" pos="-0.264903 -0.852641 0.837207" quat="0.388801 0.412583 -0.467545 -0.678241" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0498117 0.0177144 0.001" pos="0.337251 -0.368629 0.795276" quat="0.843108 0.0204209 -0.386082 -0.373755" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.107616 0.0381869 0.001" pos="-0.0626872 -0.788894 0.884689" quat="0.970606 -0.177198 -0.0122636 -0.162401" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0509755 0.0222126 0.001" pos="0.286039 -0.326505 0.799659" quat="0.881032 -0.471451 -0.0389389 0.000811534" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0896247 0.0312692 0.001" pos="-0.112231 -0.716018 0.933617" quat="0.953534 -0.13292 -0.244579 0.115264" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0459486 0.0193946 0.001" pos="0.184979 -0.608724 0.715555" quat="0.415094 0.48879 -0.313497 0.700358" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0444226 0.0158233 0.001" pos="-0.342967 -0.803046 0.772509" quat="0.0234215 0.185275 -0.0766635 -0.979412" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0721973 0.0222986 0.001" pos="0.27698 -0.433129 0.893767" quat="0.373737 0.567866 0.00583753 0.733358" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0991966 0.0332902 0.001" pos="0.137729 -0.541779 0.732634" quat="0.543198 0.220438 -0.176814 0.79062" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11721 0.05 0.001" pos="-0.331561 -0.756825 0.903046" quat="0.0552702 -0.0633922 -0.145731 -0.985743" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102107 0.0408604 0.001" pos="0.363765 -0.558915 0.784261" quat="0.901749 0.157684 0.112378 -0.386466" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0824448 0.0350749 0.001" pos="0.150994 -0.556757 0.742879" quat="0.455136 0.353349 0.0234297 0.816974" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0916905 0.0277003 0.001" pos="-0.0659976 -0.217905 0.704514" quat="0.567022 -0.197248 -0.0730041 0.796398" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0965788 0.0403377 0.001" pos="-0.0846113 -0.810584 0.875723" quat="0.869441 -0.407601 0.114217 -0.254733" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113045 0.0429168 0.001" pos="0.335189 -0.446224 0.714482" quat="0.908862 0.239745 0.332696 0.0761959" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0691039 0.0306059 0.001" pos="0.353168 -0.44033 0.785996" quat="0.916633 -0.133314 0.23191 0.297032" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.104644 0.0399941 0.001" pos="0.256173 -0.421735 0.883271" quat="0.698388 0.265865 -0.304133 0.590824" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.111999 0.0418394 0.001" pos="0.214601 -0.425229 0.884759" quat="0.684194 0.0177698 -0.459139 -0.566351" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124825 0.0458935 0.001" pos="0.280522 -0.706339 0.729222" quat="0.851755 -0.180459 -0.0350356 -0.490633" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0980483 0.0320356 0.001" pos="-0.151033 -0.634754 0.853707" quat="0.73601 0.3327 -0.103454 0.580429" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0895864 0.0276439 0.001" pos="-0.277049 -0.76645 0.906899" quat="0.135823 -0.108933 -0.420984 -0.890201" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0514253 0.0222326 0.001" pos="0.164816 -0.300781 0.82983" quat="0.144609 0.209766 0.208616 0.944228" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0621434 0.0239166 0.001" pos="0.044128 -0.228276 0.657358" quat="0.975685 0.196438 0.0788905 0.0568043" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0646013 0.0246206 0.001" pos="0.283222 -0.582971 0.859174" quat="0.678124 -0.197492 -0.0871359 -0.702532" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0533602 0.0194389 0.001" pos="0.163761 -0.577287 0.727668" quat="0.446047 0.382049 0.0852057 0.804873" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0492961 0.0201574 0.001" pos="0.311734 -0.516575 0.772326" quat="0.943002 -0.0939846 0.312729 -0.0641485" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123541 0.05 0.001" pos="-0.0248753 -0.436143 0.749906" quat="0.908138 0.310197 -0.276263 -0.0523589" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0933713 0.0335059 0.001" pos="0.193017 -0.42046 0.835074" quat="0.609325 0.165516 -0.633329 -0.447461" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0685503 0.0265763 0.001" pos="0.256293 -0.624759 0.652813" quat="0.923975 -0.354914 0.115003 0.0841439" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0764499 0.0248804 0.001" pos="-0.161503 -0.662019 0.878718" quat="0.741121 0.256969 -0.164501 0.598035" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0796933 0.0297531 0.001" pos="-0.279842 -0.799056 0.890114" quat="0.258051 -0.141628 0.426588 -0.855204" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.042423 0.0176638 0.001" pos="0.00342701 -0.279084 0.724226" quat="0.901048 -0.0825889 -0.103145 0.413102" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0407232 0.015 0.001" pos="0.255732 -0.534317 0.80586" quat="0.797465 0.13621 -0.284643 -0.514271" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0712494 0.0265915 0.001" pos="0.0621114 -0.328246 0.740638" quat="0.740676 0.648906 -0.0828795 0.153138" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0599099 0.0202162 0.001" pos="0.21756 -0.672112 0.729797" quat="0.555762 -0.456795 -0.120738 -0.684024" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0549035 0.019047 0.001" pos="0.219262 -0.653237 0.655479" quat="0.897251 -0.211377 0.089891 -0.377067" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0516291 0.0201782 0.001" pos="0.249079 -0.609198 0.62819" quat="0.799394 0.518131 0.181435 -0.244111" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108244 0.0339475 0.001" pos="0.312979 -0.242169 0.793149" quat="0.930197 -0.0365008 0.0484896 0.362009" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120536 0.047354 0.001" pos="-0.277436 -0.455171 0.726307" quat="0.215491 0.0133679 -0.304682 -0.92766" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0550511 0.0198498 0.001" pos="0.0541204 -0.363905 0.723314" quat="0.979516 0.0979592 -0.150209 -0.0915937" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0452471 0.0175909 0.001" pos="-0.119689 -0.284255 0.733452" quat="0.280441 -0.446128 0.115019 -0.842077" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0791157 0.0259482 0.001" pos="-0.0676917 -0.159653 0.634451" quat="0.554482 0.0660057 0.391093 0.731601" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0437515 0.0155593 0.001" pos="-0.337985 -0.777291 0.799185" quat="0.0421989 0.138252 0.523857 0.839452" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0977491 0.0403022 0.001" pos="-0.101113 -0.671835 0.870087" quat="0.839213 0.398519 -0.0745129 0.362424" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.102293 0.0328227 0.001" pos="-0.163285 -0.169008 0.64405" quat="0.409989 -0.178538 0.112913 0.88729" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0956943 0.0324423 0.001" pos="0.10606 -0.689918 0.726597" quat="0.481464 -0.120559 -0.532993 -0.685256" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.071856 0.0246437 0.001" pos="-0.156229 -0.2348 0.638186" quat="0.219559 -0.134175 0.115469 0.959405" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113626 0.0379083 0.001" pos="0.334716 -0.441839 0.722791" quat="0.874584 0.290206 -0.152923 -0.357069" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109463 0.0349673 0.001" pos="0.10866 -0.358299 0.708605" quat="0.992128 0.00375879 -0.123749 -0.0187997" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0402465 0.0163604 0.001" pos="0.243808 -0.543805 0.762371" quat="0.844022 0.0845226 0.103016 -0.519491" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116663 0.047568 0.001" pos="0.295983 -0.565215 0.664261" quat="0.897147 -0.341661 0.0058281 0.279931" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0868954 0.0311209 0.001" pos="-0.276063 -0.698355 0.894828" quat="0.400475 0.36596 -0.0621821 0.837751" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0790345 0.0252893 0.001" pos="-0.341683 -0.799386 0.722973" quat="0.1686 0.293815 0.0430825 -0.939889" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.050137 0.0223116 0.001" pos="0.240066 -0.626342 0.660277" quat="0.989784 -0.0119276 0.137145 0.0371004" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0470706 0.0169187 0.001" pos="0.0234579 -0.379155 0.724037" quat="0.85466 -0.310883 -0.157493 -0.384843" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0906922 0.0345177 0.001" pos="0.308445 -0.643435 0.653538" quat="0.874424 0.358831 0.0359726 -0.324546" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.102849 0.0333178 0.001" pos="0.312857 -0.389135 0.847498" quat="0.938818 0.0384746 -0.192253 -0.283159" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0912266 0.030165 0.001" pos="0.160076 -0.242361 0.804205" quat="0.463642 -0.0533757 -0.203227 0.860747" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.114335 0.0495201 0.001" pos="-0.153431 -0.864139 0.885665" quat="0.781427 -0.269906 0.16218 -0.538721" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.055162 0.0227742 0.001" pos="-0.209724 -0.810256 0.862026" quat="0.535307 -0.00050935 0.0111218 -0.844584" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0703801 0.0305057 0.001" pos="0.294497 -0.50478 0.731745" quat="0.866483 0.383051 0.221277 -0.231334" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0460868 0.0164459 0.001" pos="-0.275803 -0.799348 0.848373" quat="0.62668 -0.395749 -0.506984 -0.440025" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0775661 0.0275186 0.001" pos="-0.328273 -0.859499 0.733577" quat="0.492502 0.235962 0.325009 -0.772097" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.123039 -0.320478 0.3" quat="0.936968 0 0 -0.349415" material="board"/>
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
    <body name="avocado" pos="-0.0130386 -0.360478 0.598305" quat="0.998659 0.0254866 -0.0450536 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196207 0.0196207 0.0204749" pos="0 0 -0.00441266" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015153 0.015153 0.0190846" pos="0 0 0.00580296" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228876 -0.00128826 -0.00150587 0.0456603" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00128826 -0.00150587 0.0456603 -0.00515304 -0.00602347 0.068433" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00515304 -0.00602347 0.068433 -0.0115943 -0.0135528 0.0912057" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0256227 -0.101087 0.631725" xyaxes="-0.992515 -0.12212 0 0.0112703 -0.0915982 0.995732" fovy="69.4"/>
  </worldbody>
</mujoco>
