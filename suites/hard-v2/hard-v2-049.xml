<mujoco model="hard-v2-049">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264336" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264336 0.0988664 -0.535123 0.454913" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0988664 -0.535123 0.454913 0.221104 -0.527636 0.518348" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.221104 -0.527636 0.518348 0.276947 -0.521575 0.606201" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.221104 -0.527636 0.518348 0.307103 -0.533887 0.526754" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0988664 -0.535123 0.454913 0.177416 -0.578056 0.552338" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.177416 -0.578056 0.552338 0.246359 -0.557752 0.613054" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.177416 -0.578056 0.552338 0.2329 -0.618655 0.59788" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.264336 0.0288502 -0.434156 0.419613" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0288502 -0.434156 0.419613 0.091896 -0.375231 0.494875" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.091896 -0.375231 0.494875 0.103566 -0.317801 0.533963" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.091896 -0.375231 0.494875 0.0968004 -0.317231 0.534163" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0288502 -0.434156 0.419613 0.0258579 -0.323639 0.463713" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0258579 -0.323639 0.463713 0.0281695 -0.31586 0.47059" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.264336 -0.0746026 -0.495664 0.450587" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0746026 -0.495664 0.450587 -0.15857 -0.407432 0.547218" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.15857 -0.407432 0.547218 -0.242799 -0.347863 0.569626" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.15857 -0.407432 0.547218 -0.219274 -0.340409 0.562172" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.15857 -0.407432 0.547218 -0.2071 -0.368088 0.640093" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0746026 -0.495664 0.450587 -0.051324 -0.486416 0.61171" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.051324 -0.486416 0.61171 -0.0615775 -0.431934 0.693482" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.051324 -0.486416 0.61171 -0.0105507 -0.46322 0.708572" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.051324 -0.486416 0.61171 -0.0253574 -0.495191 0.72776" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.264336 -0.0201807 -0.582363 0.420146" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0201807 -0.582363 0.420146 -0.0456953 -0.541291 0.541403" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0456953 -0.541291 0.541403 -0.0773994 -0.540433 0.623213" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0456953 -0.541291 0.541403 -0.0466689 -0.477795 0.611155" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0456953 -0.541291 0.541403 -0.116312 -0.520264 0.611428" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0201807 -0.582363 0.420146 -0.120172 -0.618418 0.472031" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.120172 -0.618418 0.472031 -0.174386 -0.600584 0.521752" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.120172 -0.618418 0.472031 -0.18871 -0.676402 0.486947" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.264336 0.0568807 -0.596814 0.415129" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0568807 -0.596814 0.415129 0.0790965 -0.69189 0.473903" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0790965 -0.69189 0.473903 0.101984 -0.755361 0.489515" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0790965 -0.69189 0.473903 0.1257 -0.744126 0.475255" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0790965 -0.69189 0.473903 0.088863 -0.726261 0.537632" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0568807 -0.596814 0.415129 0.0309181 -0.626961 0.537854" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0309181 -0.626961 0.537854 -0.0127911 -0.655071 0.617728" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0309181 -0.626961 0.537854 0.0502558 -0.5958 0.621101" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0309181 -0.626961 0.537854 -0.00172797 -0.598263 0.621002" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0568807 -0.596814 0.415129 0.165592 -0.609044 0.466339" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.165592 -0.609044 0.466339 0.229241 -0.579938 0.506866" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.165592 -0.609044 0.466339 0.217149 -0.603144 0.517081" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.0105507 -0.46322 0.708572 0.0350181 -0.392445 0.687382" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0908976 0.0372794 0.001" pos="-0.0373826 -0.345175 0.64452" quat="0.776509 -0.0202222 0.170363 0.606301" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102018 0.0425048 0.001" pos="0.220979 -0.734234 0.584002" quat="0.540174 0.396584 -0.364805 -0.646414" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119609 0.0395103 0.001" pos="-0.180573 -0.460734 0.749432" quat="0.0210647 -0.239904 0.367016 -0.8985" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.068977 0.0249638 0.001" pos="-0.187868 -0.290345 0.627301" quat="0.758868 0.000227487 0.0031426 0.651236" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0535766 0.0168601 0.001" pos="0.233387 -0.480646 0.630718" quat="0.233735 0.467678 0.252258 0.814255" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0418308 0.015 0.001" pos="-0.228538 -0.311153 0.535519" quat="0.681626 -0.124596 0.260628 0.672261" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0425642 0.015 0.001" pos="-0.0549781 -0.594026 0.606023" quat="0.732261 -0.177341 -0.0860954 -0.651867" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124099 0.05 0.001" pos="0.407885 -0.545813 0.565996" quat="0.876148 -0.450585 0.170891 -0.0115567" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0553122 0.0225204 0.001" pos="0.0277601 -0.608248 0.642726" quat="0.771162 0.274785 -0.347648 0.457103" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0682577 0.0300625 0.001" pos="0.349403 -0.588579 0.573137" quat="0.843644 0.205647 -0.401237 -0.291518" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.109614 0.047417 0.001" pos="-0.111891 -0.477224 0.769251" quat="-0.0261782 -0.364113 0.157971 -0.917487" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0582643 0.0221346 0.001" pos="-0.262964 -0.385031 0.543045" quat="0.0620358 0.118373 -0.376047 -0.916912" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.106486 0.0380451 0.001" pos="0.331022 -0.607428 0.550385" quat="0.9582 0.0826624 0.181113 -0.205471" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0770653 0.0298124 0.001" pos="0.0546543 -0.623333 0.661016" quat="0.879517 0.0394277 -0.450057 0.149479" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116963 0.0368769 0.001" pos="0.243054 -0.479082 0.509432" quat="0.806441 0.0249828 -0.0102203 0.590698" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0634433 0.025252 0.001" pos="0.110061 -0.324401 0.611857" quat="0.716703 -0.166551 -0.644326 -0.208426" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0900472 0.0401605 0.001" pos="0.00974157 -0.291592 0.587062" quat="0.194733 0.218402 -0.261357 0.919822" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.120171 0.0367717 0.001" pos="-0.296422 -0.460986 0.67255" quat="0.362279 -0.158698 0.00139194 -0.918459" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0654353 0.0280453 0.001" pos="-0.208181 -0.357752 0.62149" quat="0.3606 0.430104 -0.258081 0.786367" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116533 0.0375869 0.001" pos="-0.0585676 -0.397696 0.511671" quat="0.572807 -0.352875 -0.0617269 0.737266" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0526604 0.0199211 0.001" pos="0.0260907 -0.706987 0.541717" quat="0.0683741 0.256811 -0.170842 0.948781" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0780876 0.0282563 0.001" pos="-0.110305 -0.492525 0.758202" quat="-0.0116246 0.245509 0.0810865 0.965927" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.091947 0.0307951 0.001" pos="0.24743 -0.488456 0.461884" quat="0.747395 0.263576 0.405396 0.455613" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0545356 0.024018 0.001" pos="0.140001 -0.772042 0.437619" quat="0.89222 0.0293553 0.392971 -0.220579" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0940723 0.0344201 0.001" pos="0.225356 -0.586344 0.610819" quat="0.716249 -0.0724576 -0.68852 -0.0876195" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0941981 0.0392247 0.001" pos="-0.244058 -0.683942 0.532772" quat="0.403152 -0.135839 0.174078 -0.888095" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0608389 0.0269827 0.001" pos="0.122345 -0.609341 0.616249" quat="0.861902 -0.501212 -0.0127317 -0.0758216" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10358 0.0457784 0.001" pos="0.308156 -0.654185 0.465642" quat="0.954246 -0.0183545 0.20346 -0.218363" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0898789 0.0384359 0.001" pos="-0.061223 -0.332761 0.659362" quat="0.708288 0.00423819 0.233642 0.666124" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119273 0.05 0.001" pos="0.157846 -0.520064 0.598973" quat="0.633742 -0.708503 -0.176046 0.255739" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.117619 0.0481421 0.001" pos="-0.325574 -0.394514 0.562957" quat="0.0860754 -0.0709946 0.448621 -0.88673" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0755458 0.0284897 0.001" pos="0.225705 -0.476059 0.603245" quat="0.656103 -0.316262 -0.384759 0.566982" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108716 0.039175 0.001" pos="0.0124676 -0.352389 0.669336" quat="0.797055 -0.0965116 -0.0269042 0.595537" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0466102 0.0185959 0.001" pos="0.105959 -0.590956 0.599287" quat="0.981507 -0.16225 -0.00143 0.101577" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0879514 0.0305084 0.001" pos="-0.25616 -0.301519 0.474274" quat="0.44851 -0.345973 0.393063 0.724323" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10341 0.0429976 0.001" pos="0.0686247 -0.535089 0.659038" quat="0.90557 0.377087 -0.0766633 -0.178526" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0529934 0.0159452 0.001" pos="0.00273359 -0.40766 0.672203" quat="0.819539 -0.129721 -0.0250745 0.557584" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.121188 0.0412366 0.001" pos="0.320457 -0.4705 0.544511" quat="0.892395 -0.0699345 0.222911 0.386072" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0932534 0.0321487 0.001" pos="0.0789425 -0.547047 0.671875" quat="0.933926 -0.019553 -0.256786 0.247913" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0974462 0.042742 0.001" pos="-0.141684 -0.508198 0.564847" quat="0.729226 0.244875 -0.119503 0.627682" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0859657 0.0359815 0.001" pos="-0.281015 -0.353578 0.575879" quat="0.190761 -0.0888795 0.340461 0.916404" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116467 0.0497541 0.001" pos="-0.0649517 -0.379601 0.768344" quat="0.58855 -0.115243 -0.467347 0.649549" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0971363 0.0348285 0.001" pos="0.326684 -0.628804 0.53725" quat="0.957861 -0.0259737 0.283304 -0.0395648" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.114733 0.0455802 0.001" pos="-0.1961 -0.482298 0.488052" quat="0.57999 0.159287 0.336656 0.724501" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0430397 0.015 0.001" pos="-0.0345824 -0.570786 0.581372" quat="0.31449 -0.173631 -0.136136 0.923263" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0771938 0.0306084 0.001" pos="0.0361386 -0.563794 0.731157" quat="0.867454 -0.284672 0.107895 -0.393502" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0473464 0.0194436 0.001" pos="0.238587 -0.551598 0.496132" quat="0.86676 -0.0267407 0.087796 0.490208" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0575439 0.0215117 0.001" pos="-0.264729 -0.355551 0.514838" quat="0.181524 0.268208 0.493888 -0.806962" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0938369 0.0362707 0.001" pos="0.364049 -0.472536 0.457194" quat="0.847674 0.207508 0.432467 0.22663" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.100218 0.0437319 0.001" pos="-0.249927 -0.665126 0.474709" quat="0.22968 0.184978 -0.203355 -0.933636" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0781064 0.0322142 0.001" pos="-0.078627 -0.556438 0.593881" quat="0.247934 -0.110948 0.0206976 0.96218" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.105584 0.0401375 0.001" pos="0.0450975 -0.380986 0.711603" quat="0.967905 0.0630486 -0.0749917 0.231431" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.103109 0.0443777 0.001" pos="0.208387 -0.479139 0.559372" quat="0.656742 0.0250144 -0.332296 0.676493" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0429044 0.015 0.001" pos="-0.114973 -0.529147 0.567849" quat="0.047639 -0.110436 -0.571809 0.811523" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0509914 0.0209564 0.001" pos="0.294123 -0.583098 0.622777" quat="0.776773 -0.16358 -0.0338085 -0.607225" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0492306 0.0194985 0.001" pos="0.101472 -0.798883 0.468632" quat="0.456543 -0.384023 0.578242 -0.556535" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100355 0.037826 0.001" pos="0.184773 -0.334564 0.590978" quat="0.925916 0.179639 -0.320738 0.0868129" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0915371 0.0382508 0.001" pos="-0.10176 -0.421657 0.642388" quat="0.730305 -0.116711 -0.322354 0.590864" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0981132 0.0397171 0.001" pos="-0.124619 -0.462195 0.758491" quat="0.136686 0.257794 0.0275026 0.956087" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.055676 0.0223782 0.001" pos="-0.227662 -0.301958 0.608577" quat="0.684327 0.188729 -0.262525 0.653573" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122919 0.05 0.001" pos="0.282092 -0.654547 0.610122" quat="0.824278 0.110306 -0.489288 -0.262669" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0671277 0.0211602 0.001" pos="-0.248705 -0.322014 0.497887" quat="0.26516 -0.516546 -0.0616785 0.811829" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.114165 0.0450339 0.001" pos="0.325874 -0.402074 0.609216" quat="0.812614 0.170458 0.100621 0.548158" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0725453 0.0277251 0.001" pos="0.176145 -0.281108 0.526179" quat="0.925178 -0.311782 -0.0232238 0.215171" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0796771 0.035567 0.001" pos="0.129824 -0.771386 0.390405" quat="0.761359 0.035018 0.572391 -0.302449" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.094409 0.0287751 0.001" pos="0.303492 -0.655737 0.530032" quat="0.916265 -0.0835172 -0.085695 -0.382282" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109661 0.0364787 0.001" pos="0.205956 -0.760909 0.436874" quat="0.932224 -0.283117 0.219058 -0.0530699" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0730085 0.0236828 0.001" pos="0.293687 -0.60658 0.473893" quat="0.889656 0.379771 0.224575 -0.117696" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.117348 0.0456295 0.001" pos="-0.315977 -0.385717 0.609514" quat="0.0808852 -0.203858 -0.0162329 -0.975518" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0957588 0.0406874 0.001" pos="-0.298157 -0.371193 0.650647" quat="0.0371635 -0.427702 0.059153 -0.901216" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.078072 0.0268759 0.001" pos="-0.197897 -0.276602 0.505224" quat="0.74979 0.0266572 0.409417 0.519116" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0842965 0.0341649 0.001" pos="0.0214377 -0.604471 0.696008" quat="0.800518 0.177557 -0.402024 0.407456" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0599733 0.0269035 0.001" pos="-0.0056524 -0.446727 0.741175" quat="0.888723 0.288338 -0.356387 0.00462252" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0904368 0.0277889 0.001" pos="-0.176655 -0.571303 0.609281" quat="0.0889204 0.13097 -0.569 -0.806957" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118765 0.05 0.001" pos="-0.289557 -0.417649 0.601647" quat="0.183233 -0.111592 -0.586962 -0.780672" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0764753 0.0282482 0.001" pos="0.306417 -0.617063 0.47472" quat="0.959351 0.0385316 0.174378 -0.218527" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0405811 0.015 0.001" pos="0.00930864 -0.639262 0.654987" quat="0.372439 -0.668999 0.192547 -0.613723" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0421269 0.015 0.001" pos="-0.181932 -0.348058 0.508782" quat="0.581622 -0.367085 0.216218 0.692975" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0780769 0.0312891 0.001" pos="0.292978 -0.578904 0.547102" quat="0.979082 -0.036676 0.159023 0.121515" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0853419 0.0316841 0.001" pos="0.175679 -0.772879 0.524354" quat="0.881873 0.396788 -0.0555892 -0.248535" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0975009 0.0410801 0.001" pos="0.25961 -0.704708 0.534913" quat="0.735123 0.326485 0.0881467 -0.587564" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0429865 0.0151676 0.001" pos="0.12214 -0.773324 0.513406" quat="0.739212 -0.16 -0.326324 -0.566991" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0710431 0.0231997 0.001" pos="0.22423 -0.495788 0.524102" quat="0.629773 0.272523 0.149056 0.711969" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.088617 0.0269404 0.001" pos="-0.0635743 -0.341617 0.648177" quat="0.688022 -0.101013 0.135473 0.70574" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0922661 0.0361213 0.001" pos="-0.20961 -0.516297 0.558815" quat="0.0489776 -0.248471 0.11379 0.960685" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0808899 0.0279819 0.001" pos="-0.0124625 -0.525011 0.636921" quat="0.367121 0.19542 0.241943 0.876639" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11091 0.034953 0.001" pos="0.0323041 -0.69668 0.679885" quat="0.749744 -0.176359 -0.325252 -0.548627" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.107943 0.0391646 0.001" pos="0.15915 -0.234607 0.46252" quat="0.711894 -0.468259 0.0666742 0.519129" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124825 0.0419395 0.001" pos="0.0989598 -0.545579 0.704229" quat="0.7697 -0.60942 0.11642 -0.150385" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0885269 0.0362838 0.001" pos="0.365837 -0.534803 0.61094" quat="0.773056 0.438718 -0.401153 0.22133" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0824995 0.028039 0.001" pos="0.170398 -0.539175 0.558693" quat="0.623653 0.0914685 -0.467572 0.619732" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.12145 0.0439984 0.001" pos="-0.365658 -0.405787 0.556623" quat="0.184783 0.125128 -0.356497 -0.907253" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0546627 0.0186137 0.001" pos="0.0169031 -0.548426 0.722563" quat="0.836947 -0.340542 0.139309 -0.405146" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0633271 0.0230553 0.001" pos="0.285023 -0.582186 0.454898" quat="0.870459 -0.369672 0.29785 0.130112" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.118779 0.0452478 0.001" pos="-0.30628 -0.641535 0.433482" quat="0.156238 -0.190189 0.106218 0.963398" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0936644 0.0396661 0.001" pos="0.181202 -0.777382 0.519657" quat="0.960771 -0.0785656 0.0771988 -0.254533" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0738639 0.0243706 0.001" pos="-0.138857 -0.594389 0.595663" quat="0.304506 -0.0972857 0.349627 -0.880666" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0997488 0.0391143 0.001" pos="0.0227225 -0.565977 0.731759" quat="0.824353 -0.0356968 -0.203043 -0.527201" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0577723 0.022483 0.001" pos="0.238518 -0.586818 0.595883" quat="0.659503 -0.0944451 -0.290047 -0.687029" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0854834 0.0297156 0.001" pos="-0.26103 -0.335961 0.654683" quat="0.398231 0.397201 -0.407018 0.719707" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0600489 0.018672 0.001" pos="0.128492 -0.787425 0.519718" quat="0.836232 -0.254438 0.266334 -0.406256" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.065902 0.0204186 0.001" pos="0.0359812 -0.528508 0.637046" quat="0.829666 0.211447 0.0121259 0.516525" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0870426 0.0264197 0.001" pos="-0.109509 -0.422716 0.637653" quat="0.724014 0.0337881 -0.157131 0.670799" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0803065 0.0260201 0.001" pos="0.0940837 -0.250388 0.469714" quat="0.659295 -0.23363 0.230547 0.676458" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0872493 0.0349975 0.001" pos="-0.158014 -0.481242 0.610478" quat="0.299688 0.0625021 0.292762 0.905854" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0672125 0.0202455 0.001" pos="0.00412042 -0.543996 0.685786" quat="0.81846 -0.218612 -0.0625482 -0.527655" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0410149 0.015 0.001" pos="0.140704 -0.285541 0.507174" quat="0.899222 -0.151351 0.206181 0.354939" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0796953 0.0311496 0.001" pos="-0.100221 -0.572874 0.682817" quat="0.488534 -0.547711 -0.115077 -0.669406" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0786676 0.0351842 0.001" pos="0.134646 -0.269862 0.468533" quat="0.762925 0.358791 0.480632 0.241262" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.11766 0.0486108 0.001" pos="0.175956 -0.799902 0.478237" quat="0.918161 -0.0683883 0.132979 -0.366906" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0491337 0.020186 0.001" pos="0.197227 -0.611206 0.577506" quat="0.333703 -0.483038 -0.368001 -0.721035" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0516933 0.0191149 0.001" pos="0.130795 -0.337346 0.579016" quat="0.794747 -0.366135 -0.428109 -0.225931" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.103352 0.04443 0.001" pos="-0.23337 -0.649536 0.391023" quat="-0.0691362 0.404493 -0.171431 -0.895666" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0879814 0.0364476 0.001" pos="0.189925 -0.699448 0.634753" quat="0.544909 -0.181054 -0.117093 -0.810298" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0655917 0.0284347 0.001" pos="0.305726 -0.584752 0.591401" quat="0.969881 -0.105611 0.0176185 0.218787" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108996 0.0364904 0.001" pos="-0.112626 -0.388588 0.561429" quat="0.398371 -0.2737 -0.163981 0.859942" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0974629 0.0337384 0.001" pos="0.28943 -0.627491 0.628143" quat="0.747337 -0.180539 -0.0515266 -0.637368" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0801715 0.0307696 0.001" pos="-0.0589678 -0.581037 0.699446" quat="0.476199 -0.395849 0.338023 -0.708716" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0928568 0.0371879 0.001" pos="-0.267105 -0.669408 0.413201" quat="0.0610928 -0.36448 0.066393 0.92683" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.066402 0.0238075 0.001" pos="0.0867144 -0.319255 0.613588" quat="-0.254172 -0.5761 0.326501 -0.704913" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0823527 0.0289477 0.001" pos="0.026065 -0.400981 0.6876" quat="0.965317 0.0688859 -0.0632222 0.243763" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0875153 0.0389122 0.001" pos="-0.200048 -0.692959 0.514233" quat="0.430883 -0.180775 0.119535 -0.875998" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0475682 0.0202549 0.001" pos="0.112192 -0.794754 0.441063" quat="0.580141 0.235553 0.161239 -0.762859" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0898532 0.040142 0.001" pos="-0.271404 -0.4123 0.498258" quat="0.217987 0.218262 0.34668 -0.885808" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.075431 0.0255096 0.001" pos="0.0290824 -0.424789 0.74381" quat="0.879536 0.165587 -0.0169759 0.445769" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0658199 0.0230649 0.001" pos="0.234977 -0.675712 0.500398" quat="0.815599 -0.286989 0.131532 -0.484908" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0584262 0.0188214 0.001" pos="0.279975 -0.582024 0.553179" quat="0.92681 -0.269621 0.258516 -0.0387022" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0641704 0.0223179 0.001" pos="0.181019 -0.721622 0.432922" quat="0.919404 0.271283 0.284434 -0.0141118" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.110631 0.0408849 0.001" pos="-0.0224855 -0.704643 0.575728" quat="-0.0110309 0.270554 0.142476 0.95204" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.114326 0.05 0.001" pos="0.204798 -0.47395 0.453913" quat="0.719647 -0.227704 -0.0672836 0.652481" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.101036 0.0453003 0.001" pos="-0.121185 -0.434192 0.634269" quat="0.480195 0.277418 0.323429 0.766711" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0777625 0.0286426 0.001" pos="0.142949 -0.781058 0.391928" quat="0.687302 0.347259 0.404008 -0.493765" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0502214 0.0203885 0.001" pos="-0.028398 -0.562969 0.657298" quat="0.890641 -0.259127 -0.259358 -0.268972" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0618263 0.0186159 0.001" pos="-0.0292405 -0.581788 0.666488" quat="0.883382 0.181834 -0.36603 -0.229338" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.120282 0.0427985 0.001" pos="-0.283734 -0.317453 0.673223" quat="0.416163 0.263161 -0.597466 0.632922" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0941499 0.0386058 0.001" pos="0.314489 -0.635001 0.592294" quat="0.863128 -0.346369 0.183912 -0.318144" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0730397 0.0307637 0.001" pos="-0.0772787 -0.455492 0.765481" quat="0.127864 0.323551 -0.224109 0.910352" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.104808 0.0340992 0.001" pos="-0.148751 -0.424063 0.593052" quat="0.269817 0.0256333 0.23115 0.934404" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0695629 0.0305238 0.001" pos="-0.221121 -0.274373 0.553677" quat="0.727826 0.128004 0.212038 0.639472" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.073483 0.0329633 0.001" pos="-0.192588 -0.280804 0.640413" quat="0.706987 0.286667 0.240744 0.600029" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0982823 0.0364482 0.001" pos="-0.0260378 -0.386705 0.744029" quat="0.703649 0.150412 -0.086542 0.689032" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0429949 0.015 0.001" pos="-0.0356402 -0.561024 0.657551" quat="0.849924 -0.368971 -0.220665 -0.304624" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0917037 0.03574 0.001" pos="-0.257232 -0.456864 0.639879" quat="0.412841 -0.0903 -0.205465 -0.882719" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.116283 0.0356328 0.001" pos="-0.184276 -0.245928 0.629804" quat="0.751865 0.142557 -0.245374 0.59512" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0550736 0.0236054 0.001" pos="0.0583272 -0.56153 0.579343" quat="0.869915 0.0847319 -0.0937249 0.476742" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0868712 0.0376182 0.001" pos="0.110572 -0.652888 0.600243" quat="0.764068 0.172434 -0.34513 0.51706" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0491193 0.0175364 0.001" pos="0.071029 -0.329454 0.579519" quat="0.0600553 0.518709 -0.0235605 0.852513" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0536366 0.0188849 0.001" pos="-0.235024 -0.648854 0.515254" quat="0.189407 0.188677 -0.272818 0.924173" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.115441 0.0405451 0.001" pos="-0.11805 -0.392176 0.636034" quat="0.671973 -0.204433 -0.331925 0.629671" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0452418 0.0191268 0.001" pos="-0.136912 -0.535381 0.615352" quat="0.063295 -0.045218 0.36915 0.926109" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0554535 0.0217487 0.001" pos="-0.00909845 -0.564036 0.632257" quat="0.215972 0.220731 0.242559 0.919674" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0939943 0.0413265 0.001" pos="-0.068123 -0.37592 0.712117" quat="0.535491 0.0429581 -0.198413 0.819778" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0491231 0.0219085 0.001" pos="-0.204341 -0.652729 0.544009" quat="0.503835 -0.11214 -0.157058 -0.841967" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0676756 0.0220484 0.001" pos="-0.190712 -0.671448 0.547747" quat="0.497607 -0.2604 -0.0417116 -0.826341" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0642987 0.0242136 0.001" pos="0.0187851 -0.402954 0.669237" quat="0.870683 0.0140769 0.0926193 0.482841" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0856704 0.0267269 0.001" pos="-0.115375 -0.529934 0.739388" quat="0.20471 -0.215071 -0.0499305 -0.953596" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.075393 0.0263778 0.001" pos="-0.279577 -0.332211 0.495334" quat="0.114775 -0.391497 0.148275 0.900872" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0909299 0.0312622 0.001" pos="-0.164677 -0.561697 0.569652" quat="0.113809 0.0237347 0.336727 -0.934398" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0502788 0.0225372 0.001" pos="-0.0440095 -0.371631 0.675701" quat="0.77945 0.164374 0.286936 0.532078" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0413426 0.015 0.001" pos="0.265941 -0.559429 0.469356" quat="0.907992 0.0351618 0.373803 0.185973" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0690179 0.0278025 0.001" pos="-0.00822122 -0.515862 0.656103" quat="0.892023 0.273904 -0.262447 0.245749" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0758904 -0.345709 0.3" quat="0.965261 0 0 -0.261286" material="board"/>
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
    <body name="avocado" pos="0.0341096 -0.385709 0.598653" quat="0.994671 0.0937497 -0.0429037 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220291 0.0220291 0.0239316" pos="0 0 -0.00288842" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0189823 0.0189823 0.0230216" pos="0 0 0.00379847" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248201 0.000948046 0.0011025 0.0458874" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000948046 0.0011025 0.0458874 0.00379218 0.00441002 0.0669548" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00379218 0.00441002 0.0669548 0.00853241 0.00992254 0.0880222" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0304243 0.00719124 0.59447" xyaxes="-0.998939 -0.0460582 0 -0.00371353 0.0805412 0.996744" fovy="69.4"/>
  </worldbody>
</mujoco>
