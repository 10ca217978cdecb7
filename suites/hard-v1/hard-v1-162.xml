<mujoco model="hard-v1-162">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278864" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278864 0.0997882 -0.472258 0.429808" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0997882 -0.472258 0.429808 0.173263 -0.471302 0.520635" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.173263 -0.471302 0.520635 0.218625 -0.417132 0.57188" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.173263 -0.471302 0.520635 0.235068 -0.432488 0.56591" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0997882 -0.472258 0.429808 0.198801 -0.421863 0.492458" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.198801 -0.421863 0.492458 0.256175 -0.363739 0.509173" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.198801 -0.421863 0.492458 0.277391 -0.397429 0.513287" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0997882 -0.472258 0.429808 0.199872 -0.422617 0.460936" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.199872 -0.422617 0.460936 0.269486 -0.388138 0.441708" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.199872 -0.422617 0.460936 0.248126 -0.358511 0.507315" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.278864 -0.0149947 -0.473098 0.482275" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0149947 -0.473098 0.482275 -0.0900697 -0.406085 0.602737" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0900697 -0.406085 0.602737 -0.171459 -0.336304 0.665354" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0900697 -0.406085 0.602737 -0.16237 -0.357136 0.654583" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0900697 -0.406085 0.602737 -0.103751 -0.385027 0.715617" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0149947 -0.473098 0.482275 0.0096993 -0.367663 0.59475" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0096993 -0.367663 0.59475 0.0597951 -0.289576 0.653757" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0096993 -0.367663 0.59475 -0.0180521 -0.314511 0.689122" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0096993 -0.367663 0.59475 0.0475972 -0.293639 0.638044" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0149947 -0.473098 0.482275 -0.0874751 -0.419006 0.605347" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0874751 -0.419006 0.605347 -0.139616 -0.335743 0.674384" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0874751 -0.419006 0.605347 -0.134168 -0.4041 0.708169" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0874751 -0.419006 0.605347 -0.0886644 -0.377796 0.69061" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.278864 -0.0756348 -0.53791 0.419701" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0756348 -0.53791 0.419701 -0.187057 -0.543913 0.479187" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.187057 -0.543913 0.479187 -0.242085 -0.563825 0.533787" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.187057 -0.543913 0.479187 -0.23444 -0.5547 0.547008" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.187057 -0.543913 0.479187 -0.254698 -0.507493 0.514723" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0756348 -0.53791 0.419701 -0.137691 -0.588948 0.523559" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.137691 -0.588948 0.523559 -0.206267 -0.619909 0.560533" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.137691 -0.588948 0.523559 -0.155998 -0.593858 0.600493" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.278864 -0.0593093 -0.668838 0.497193" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0593093 -0.668838 0.497193 -0.0296912 -0.809976 0.611699" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.0296912 -0.809976 0.611699 -0.0330672 -0.85337 0.750554" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.0296912 -0.809976 0.611699 -0.0260965 -0.855288 0.71357" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0593093 -0.668838 0.497193 -0.0791541 -0.708741 0.682462" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0791541 -0.708741 0.682462 -0.142594 -0.75032 0.795372" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.0791541 -0.708741 0.682462 -0.0697343 -0.68259 0.815425" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.278864 0.0808811 -0.594363 0.485999" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0808811 -0.594363 0.485999 0.235919 -0.63899 0.583723" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.235919 -0.63899 0.583723 0.328776 -0.710744 0.655698" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.235919 -0.63899 0.583723 0.358392 -0.637075 0.622764" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.235919 -0.63899 0.583723 0.281477 -0.675709 0.685196" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0808811 -0.594363 0.485999 0.172767 -0.711452 0.595045" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.172767 -0.711452 0.595045 0.268086 -0.790504 0.625538" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.172767 -0.711452 0.595045 0.26617 -0.81727 0.637168" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0808811 -0.594363 0.485999 0.0678109 -0.674295 0.63483" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0678109 -0.674295 0.63483 0.0997749 -0.723562 0.725283" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0678109 -0.674295 0.63483 0.0755592 -0.758328 0.710069" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.0678109 -0.674295 0.63483 0.109197 -0.74606 0.70626" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0879534 -0.402433 0.639635 -0.0508901 -0.382025 0.630288" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0514593 0.0157596 0.001" pos="0.349268 -0.709244 0.592667" quat="0.664343 0.646276 0.133327 -0.350999" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0678063 0.0277459 0.001" pos="-0.177393 -0.406789 0.666062" quat="0.0322081 -0.09336 0.332431 -0.937943" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0870319 0.03235 0.001" pos="0.387367 -0.748441 0.584533" quat="0.86233 0.27221 0.273394 -0.32794" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111524 0.0375442 0.001" pos="0.388047 -0.404796 0.482623" quat="0.917715 -0.355433 -0.129048 -0.121712" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.1126 0.0400598 0.001" pos="-0.0925031 -0.572008 0.742856" quat="0.642726 -0.140689 -0.201955 0.725481" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0662346 0.0286312 0.001" pos="0.115767 -0.709726 0.748571" quat="0.824122 0.293549 -0.401574 0.270906" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114987 0.0449784 0.001" pos="0.358761 -0.442229 0.473839" quat="0.981638 0.08088 -0.101742 -0.139619" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.091866 0.032522 0.001" pos="0.243816 -0.316471 0.385698" quat="0.714873 -0.0344142 0.389813 0.579498" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0851726 0.0336108 0.001" pos="0.283971 -0.3532 0.593431" quat="0.580605 0.606687 -0.259052 0.477201" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.067831 0.0235225 0.001" pos="0.297081 -0.348022 0.576294" quat="0.779145 0.124108 -0.417574 0.450735" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.100953 0.0422166 0.001" pos="0.265986 -0.28446 0.419345" quat="0.721772 0.19042 0.315798 0.58571" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0470405 0.0184445 0.001" pos="-0.182239 -0.793886 0.775894" quat="0.422232 0.0470765 0.275643 -0.862279" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0817012 0.033079 0.001" pos="0.124242 -0.320499 0.677694" quat="0.943226 -0.20183 -0.231667 -0.126176" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0561386 0.0205519 0.001" pos="-0.154061 -0.335812 0.709475" quat="0.562349 0.209624 0.265002 0.754716" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0652056 0.0212315 0.001" pos="0.0425414 -0.347145 0.720091" quat="0.906778 0.0780828 -0.405478 -0.0851122" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0785395 0.029281 0.001" pos="0.317331 -0.816858 0.715475" quat="0.869763 0.130342 -0.470312 0.0730119" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0819287 0.0304485 0.001" pos="-0.0505487 -0.587991 0.816819" quat="0.721304 0.281626 0.210745 0.596652" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.113345 0.0450188 0.001" pos="-0.131919 -0.236109 0.664066" quat="0.766812 -0.0788679 -0.135033 0.622532" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0736045 0.029317 0.001" pos="-0.16348 -0.661678 0.608095" quat="0.725118 -0.122132 -0.431364 -0.522697" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0843149 0.034437 0.001" pos="-0.25745 -0.651244 0.550628" quat="0.591263 0.185908 -0.263271 -0.739279" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0793979 0.025621 0.001" pos="0.237262 -0.493 0.607804" quat="0.766137 -0.415793 -0.260797 -0.414892" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0842585 0.0348623 0.001" pos="-0.116083 -0.299916 0.683727" quat="0.0731781 0.0287526 0.663647 0.743902" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11 0.0345282 0.001" pos="-0.174171 -0.650421 0.580739" quat="0.718731 -0.377953 -0.0443359 -0.581903" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117072 0.05 0.001" pos="0.261327 -0.875055 0.721629" quat="0.670881 -0.209262 -0.360157 -0.613526" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0562225 0.0199891 0.001" pos="0.317201 -0.377256 0.543316" quat="0.942606 -0.199782 -0.222934 -0.147924" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0908359 0.0395372 0.001" pos="0.310756 -0.596323 0.687169" quat="0.45975 0.673057 -0.0952498 0.571447" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0459228 0.015 0.001" pos="0.201957 -0.804365 0.619467" quat="0.620266 -0.125265 0.00814308 -0.774282" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0969298 0.0404443 0.001" pos="0.216975 -0.761358 0.691829" quat="0.447966 -0.233013 0.160673 -0.848066" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0713325 0.0284661 0.001" pos="0.316878 -0.841246 0.571539" quat="0.880657 0.134624 0.398192 -0.218549" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0480458 0.0177267 0.001" pos="0.0853536 -0.742504 0.617539" quat="0.735631 0.177798 0.191029 -0.625094" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0759822 0.0254448 0.001" pos="0.348461 -0.732086 0.660448" quat="0.881701 -0.301198 0.245631 -0.267486" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0640356 0.0204137 0.001" pos="-0.24328 -0.435416 0.500542" quat="0.626301 -0.320571 -0.260039 0.661333" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.121401 0.05 0.001" pos="0.389264 -0.798532 0.570612" quat="0.847306 -0.0616475 0.393653 -0.351155" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.123024 0.0476205 0.001" pos="-0.12333 -0.21135 0.677891" quat="0.782686 0.196965 0.0670326 0.586612" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0715247 0.0315593 0.001" pos="-0.277436 -0.526811 0.593659" quat="0.208243 -0.553625 -0.116679 -0.797822" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124574 0.0420343 0.001" pos="0.208292 -0.817316 0.638558" quat="0.924562 0.0134414 0.25825 -0.279843" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0605903 0.0209598 0.001" pos="0.254447 -0.853215 0.577707" quat="0.728889 -0.0174189 0.483655 -0.484247" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119915 0.0386557 0.001" pos="0.300541 -0.467436 0.458633" quat="0.872793 -0.402504 0.257134 0.100521" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100857 0.0348541 0.001" pos="-0.00394648 -0.233508 0.7326" quat="0.240746 0.408599 0.0753707 0.877159" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.110685 0.0444344 0.001" pos="-0.118491 -0.709618 0.591525" quat="0.761001 -0.177359 -0.0211014 -0.623679" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0954626 0.028764 0.001" pos="0.412376 -0.733269 0.616889" quat="0.843272 0.182337 -0.0765318 -0.499789" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102221 0.0371187 0.001" pos="-0.0991054 -0.57119 0.813411" quat="0.574407 -0.218669 -0.332128 0.715494" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0893621 0.0297064 0.001" pos="-0.111194 -0.487006 0.715113" quat="0.654639 -0.098941 -0.215514 -0.717783" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.111401 0.0455894 0.001" pos="0.0973905 -0.339987 0.726009" quat="0.851974 -0.18987 -0.457977 -0.168364" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.116411 0.0366303 0.001" pos="0.301161 -0.8392 0.658007" quat="0.626084 -0.0542715 0.0532375 -0.776041" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0863232 0.0343446 0.001" pos="-0.22902 -0.767849 0.75158" quat="0.11457 0.150856 0.00878191 -0.981855" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.123824 0.0375535 0.001" pos="0.062001 -0.944552 0.664356" quat="0.846963 -0.323381 0.197075 -0.373149" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110729 0.0384965 0.001" pos="0.246327 -0.250999 0.442154" quat="0.63916 0.290377 0.587968 0.401807" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0729626 0.0271349 0.001" pos="0.363235 -0.681408 0.659524" quat="0.985768 -0.129834 0.0992951 -0.0392971" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0820888 0.0357505 0.001" pos="0.206772 -0.345101 0.579152" quat="0.631815 0.0404829 -0.112833 0.765793" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0829581 0.0362416 0.001" pos="-0.238831 -0.53716 0.554127" quat="0.337345 0.141574 0.161986 0.916469" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.041295 0.0174339 0.001" pos="-0.149593 -0.365547 0.66095" quat="0.445693 0.00935693 0.147889 0.882836" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.050887 0.0202854 0.001" pos="-0.152918 -0.351659 0.686623" quat="0.259049 0.176543 0.491767 0.812337" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0833004 0.0262319 0.001" pos="-0.27446 -0.64017 0.527828" quat="0.519394 0.0417968 0.0505853 -0.852012" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10832 0.0375771 0.001" pos="-0.242972 -0.550328 0.608633" quat="-0.0108581 -0.605392 0.140017 -0.78344" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.118579 0.0370107 0.001" pos="-0.331196 -0.466126 0.538466" quat="0.367452 -0.145522 -0.402377 0.825769" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110467 0.0415784 0.001" pos="0.185148 -0.797729 0.680452" quat="0.966942 0.0893648 0.0376054 -0.235845" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.058663 0.0216107 0.001" pos="-0.00352894 -0.246531 0.641618" quat="0.370918 0.219834 0.330711 0.839478" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0695015 0.020922 0.001" pos="0.00278379 -0.235532 0.648345" quat="0.461358 -0.103616 -0.274208 0.83739" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0778406 0.029156 0.001" pos="-0.264635 -0.496026 0.606315" quat="0.367214 0.558247 -0.328488 0.66754" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0475505 0.0190096 0.001" pos="0.0751356 -0.775548 0.660954" quat="0.56431 0.192377 -0.0224692 -0.802521" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100647 0.0341574 0.001" pos="0.0244037 -0.805258 0.751309" quat="0.339747 -0.17664 -0.168244 -0.90833" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0502779 0.0210759 0.001" pos="0.215639 -0.357255 0.546053" quat="0.644707 -0.247961 0.0289526 0.722517" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.045815 0.015 0.001" pos="0.0293641 -0.876243 0.711313" quat="0.974515 0.0909561 -0.0567855 -0.197036" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0610342 0.0255114 0.001" pos="0.287902 -0.725146 0.568237" quat="0.793506 -0.0201521 0.347873 -0.498925" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0892676 0.0335303 0.001" pos="-0.12416 -0.368842 0.734932" quat="0.610396 0.393891 -0.537947 0.427643" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107936 0.0346347 0.001" pos="-0.222832 -0.40204 0.721911" quat="0.041409 -0.0882824 0.221048 -0.970376" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100318 0.044489 0.001" pos="-0.239863 -0.317613 0.578878" quat="0.227096 -0.335309 0.104156 0.908376" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111436 0.0371556 0.001" pos="-0.105202 -0.800992 0.819574" quat="0.612197 -0.00548823 -0.368106 -0.699773" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0492595 0.0176967 0.001" pos="0.14731 -0.755514 0.699959" quat="0.940097 0.0793997 0.122729 -0.307978" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108153 0.0460525 0.001" pos="0.330544 -0.455796 0.499126" quat="0.91839 0.305029 0.209981 -0.139375" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.10196 0.0458716 0.001" pos="0.290774 -0.299499 0.566715" quat="0.769021 -0.0412427 -0.338371 0.540751" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116766 0.0443903 0.001" pos="-0.154155 -0.819985 0.77688" quat="0.153724 0.124108 -0.29226 0.935708" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120624 0.0372691 0.001" pos="-0.114667 -0.758532 0.788158" quat="0.40014 0.191437 -0.173252 0.879331" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.114421 0.05 0.001" pos="0.316272 -0.698958 0.558409" quat="0.921975 0.312501 0.216008 0.0751323" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0522701 0.016354 0.001" pos="0.293179 -0.741319 0.676052" quat="0.764439 -0.0511406 0.131006 -0.62917" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115917 0.0382501 0.001" pos="0.398792 -0.52296 0.601068" quat="0.744739 0.425906 0.31041 0.409407" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0730966 0.0238206 0.001" pos="0.330133 -0.396681 0.442727" quat="0.803818 -0.391433 0.400632 0.200376" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0421822 0.0181964 0.001" pos="0.109573 -0.778894 0.671689" quat="0.845396 -0.312232 0.330735 -0.280055" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0995557 0.0323851 0.001" pos="-0.174689 -0.649578 0.820327" quat="0.510216 0.186779 -0.135938 0.828441" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114585 0.0441379 0.001" pos="0.0478967 -0.176642 0.591333" quat="0.571581 -0.356912 -0.0393161 0.73781" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0903659 0.0345506 0.001" pos="0.0480203 -0.846493 0.659368" quat="0.477442 0.375988 -0.114893 -0.7858" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.113485 0.0389914 0.001" pos="-0.108303 -0.86793 0.780473" quat="0.761922 0.0187476 -0.062551 -0.644368" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0765201 0.0294744 0.001" pos="0.115142 -0.736641 0.789686" quat="0.786963 -0.31135 -0.529416 -0.058897" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.108415 0.0441796 0.001" pos="0.267997 -0.577383 0.749364" quat="0.601851 0.341051 -0.154962 0.705299" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0984986 0.041476 0.001" pos="-0.0875506 -0.386763 0.732554" quat="0.352898 -0.225485 -0.147499 -0.896027" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0872028 0.0286413 0.001" pos="-0.17819 -0.401316 0.733938" quat="0.1751 -0.177086 -0.269923 -0.930119" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0482648 0.0189035 0.001" pos="-0.0131069 -0.65502 0.821397" quat="0.965785 0.121666 -0.0201277 0.22815" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0443155 0.0152073 0.001" pos="-0.205836 -0.362923 0.705702" quat="0.351705 -0.294137 -0.255068 -0.851309" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0896888 0.0323871 0.001" pos="-0.185974 -0.497291 0.583979" quat="0.550806 -0.0882244 -0.327348 0.762675" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0939314 0.0301451 0.001" pos="-0.152984 -0.482417 0.68361" quat="0.387028 -0.292372 0.197177 -0.851968" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0638226 0.0251627 0.001" pos="0.232069 -0.354253 0.556783" quat="0.693006 -0.0267604 0.0558064 0.71827" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114643 0.05 0.001" pos="-0.0481257 -0.274238 0.631156" quat="0.807689 0.045072 0.142201 0.570427" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0924744 0.0301651 0.001" pos="-0.176758 -0.238623 0.620845" quat="0.67719 -0.129448 0.171238 0.7038" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0559879 0.0194048 0.001" pos="-0.0301929 -0.405795 0.711056" quat="0.951768 -0.067758 -0.243445 -0.174014" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0605593 0.0242596 0.001" pos="0.180005 -0.334339 0.485654" quat="0.500406 0.0598695 -0.00353225 0.863711" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0655121 0.0209455 0.001" pos="0.02951 -0.694537 0.7104" quat="0.0316127 -0.479407 0.0914385 -0.872243" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0654299 0.0205448 0.001" pos="0.0508793 -0.287531 0.718175" quat="0.65916 0.293106 -0.609576 0.328655" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0853718 0.0328844 0.001" pos="-0.0513824 -0.941445 0.675736" quat="0.587311 -0.181749 0.350088 -0.706734" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0738165 0.0245991 0.001" pos="-0.0128995 -0.92201 0.688077" quat="0.766463 -0.13479 0.14242 -0.611623" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.106724 0.0438104 0.001" pos="0.0408529 -0.767135 0.804757" quat="0.0922627 -0.45908 0.0110061 -0.883522" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0951423 0.0400189 0.001" pos="0.346737 -0.720384 0.608519" quat="0.926244 -0.183606 0.198484 -0.262612" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122896 0.0392218 0.001" pos="-0.250517 -0.452167 0.663332" quat="0.139086 0.0978843 -0.275854 -0.946033" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0451373 0.0193999 0.001" pos="0.319279 -0.778728 0.59626" quat="0.929233 -0.249305 0.218003 0.16385" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0570058 0.0248775 0.001" pos="0.285642 -0.778306 0.561239" quat="0.897755 0.0564126 0.423994 -0.105271" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.094437 0.0361889 0.001" pos="0.411338 -0.571779 0.55751" quat="0.814779 -0.342504 0.166829 0.437028" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0480083 0.0175874 0.001" pos="0.121591 -0.717154 0.716857" quat="0.894693 0.301646 -0.294729 0.147203" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0651972 0.0225142 0.001" pos="0.0309179 -0.749339 0.776084" quat="-0.0110211 0.470698 0.139467 0.871132" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0843752 0.0314004 0.001" pos="0.330352 -0.804987 0.624214" quat="0.712591 -0.0118805 0.233331 -0.661536" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0671153 0.0239931 0.001" pos="0.0511932 -0.789519 0.744858" quat="0.287343 -0.253478 -0.00311306 -0.923674" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0560093 0.0222561 0.001" pos="0.210459 -0.814982 0.670058" quat="0.603609 -0.213761 -0.371471 -0.672289" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.139822 -0.348328 0.3" quat="0.92403 0 0 -0.382319" material="board"/>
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
    <body name="avocado" pos="-0.0298221 -0.388328 0.551806" quat="0.988684 -0.0219332 -0.148402 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215826 0.0215826 0.0243274" pos="0 0 -0.00674659" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155647 0.0155647 0.0222017" pos="0 0 0.00887223" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029074 0.000325712 0.00030616 0.0465179" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000325712 0.00030616 0.0465179 0.00130285 0.00122464 0.0639619" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00130285 0.00122464 0.0639619 0.00293141 0.00275544 0.0814059" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0159379 -0.127504 0.549376" xyaxes="-0.998586 0.053157 0 0.000494506 0.00928958 0.999957" fovy="69.4"/>
  </worldbody>
</mujoco>
