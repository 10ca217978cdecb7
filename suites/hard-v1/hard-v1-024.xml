<mujoco model="hard-v1-024">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318974" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318974 0.0357516 -0.485923 0.481193" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0357516 -0.485923 0.481193 0.0884784 -0.403334 0.539877" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0884784 -0.403334 0.539877 0.093149 -0.341978 0.601189" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0884784 -0.403334 0.539877 0.141768 -0.361666 0.595181" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0884784 -0.403334 0.539877 0.0905631 -0.341926 0.579703" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0357516 -0.485923 0.481193 0.00455752 -0.429915 0.560072" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.00455752 -0.429915 0.560072 0.012517 -0.366688 0.590353" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.00455752 -0.429915 0.560072 0.0148646 -0.376567 0.590262" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0357516 -0.485923 0.481193 0.100068 -0.477288 0.558168" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.100068 -0.477288 0.558168 0.108218 -0.450688 0.620935" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.100068 -0.477288 0.558168 0.129501 -0.493155 0.620277" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.318974 -0.0662613 -0.538707 0.577659" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0662613 -0.538707 0.577659 -0.138037 -0.461197 0.724401" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.138037 -0.461197 0.724401 -0.190149 -0.375306 0.787409" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.138037 -0.461197 0.724401 -0.222027 -0.379778 0.779079" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0662613 -0.538707 0.577659 -0.162094 -0.465183 0.712401" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.162094 -0.465183 0.712401 -0.186699 -0.450307 0.818532" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.162094 -0.465183 0.712401 -0.193917 -0.375883 0.767941" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.162094 -0.465183 0.712401 -0.182494 -0.444184 0.842866" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0662613 -0.538707 0.577659 -0.08274 -0.444609 0.755255" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.08274 -0.444609 0.755255 -0.0600973 -0.378273 0.831628" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.08274 -0.444609 0.755255 -0.110602 -0.426077 0.886532" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.08274 -0.444609 0.755255 -0.099318 -0.372606 0.814741" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.318974 -0.0428954 -0.662684 0.574644" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0428954 -0.662684 0.574644 -0.18601 -0.696751 0.715907" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.18601 -0.696751 0.715907 -0.291812 -0.671846 0.791114" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.18601 -0.696751 0.715907 -0.24402 -0.657155 0.830616" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.18601 -0.696751 0.715907 -0.214819 -0.713494 0.843646" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0428954 -0.662684 0.574644 -0.0791096 -0.798808 0.715954" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0791096 -0.798808 0.715954 -0.0633213 -0.867391 0.831138" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0791096 -0.798808 0.715954 -0.0756303 -0.86036 0.853506" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0428954 -0.662684 0.574644 -0.128729 -0.817484 0.725182" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.128729 -0.817484 0.725182 -0.238992 -0.919479 0.817778" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.128729 -0.817484 0.725182 -0.209305 -0.866562 0.876146" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.318974 0.14199 -0.606162 0.503539" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.14199 -0.606162 0.503539 0.292051 -0.665705 0.564351" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.292051 -0.665705 0.564351 0.38963 -0.67568 0.655948" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.292051 -0.665705 0.564351 0.390726 -0.679339 0.656204" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.292051 -0.665705 0.564351 0.413745 -0.65908 0.594921" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.14199 -0.606162 0.503539 0.272772 -0.580515 0.619392" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.272772 -0.580515 0.619392 0.371293 -0.54534 0.652105" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.272772 -0.580515 0.619392 0.345256 -0.517417 0.700571" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.272772 -0.580515 0.619392 0.389952 -0.541309 0.663814" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0754513 -0.486229 0.676702 -0.0352152 -0.399658 0.634567" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0529634 0.0195823 0.001" pos="-0.237838 -0.43897 0.778714" quat="0.121683 0.0121494 -0.116286 0.985659" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123933 0.0403922 0.001" pos="-0.103867 -0.914931 0.94048" quat="0.889647 0.214347 -0.380752 -0.132708" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0900072 0.0333934 0.001" pos="-0.0205107 -0.425001 0.916927" quat="0.690147 -0.460643 -0.258267 -0.494776" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.063075 0.0231981 0.001" pos="0.443343 -0.709994 0.551155" quat="0.857608 -0.223226 0.371008 -0.277547" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0553311 0.0222818 0.001" pos="0.0838106 -0.341231 0.616299" quat="0.408287 0.320115 -0.17169 0.837467" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0764048 0.0325098 0.001" pos="-0.0881376 -0.504455 0.92785" quat="0.751176 0.242116 -0.439219 -0.429187" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0694101 0.0311097 0.001" pos="0.369335 -0.749931 0.683554" quat="0.651785 0.209751 -0.541846 -0.487426" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123835 0.0454144 0.001" pos="0.443403 -0.441792 0.583101" quat="0.801375 0.224267 0.452452 0.320608" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0704187 0.0222418 0.001" pos="-0.208749 -0.377207 0.781175" quat="0.496419 -0.203009 -0.343667 0.770875" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0587816 0.0205576 0.001" pos="-0.230484 -0.43908 0.756309" quat="0.0463985 -0.0771553 0.378707 -0.921127" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0979796 0.0299108 0.001" pos="-0.25663 -0.394469 0.674543" quat="0.134619 -0.363701 -0.00370979 0.92173" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0816486 0.034923 0.001" pos="0.375424 -0.763242 0.607522" quat="0.81979 0.0270381 0.00225757 -0.572021" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0754269 0.0229051 0.001" pos="-0.193989 -0.392953 0.882998" quat="0.186503 -0.0292324 -0.130903 0.973256" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0970049 0.0434848 0.001" pos="0.0158785 -0.943274 0.808462" quat="0.882076 -0.274768 0.213657 -0.317483" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0538459 0.0190416 0.001" pos="-0.141845 -0.862653 0.848018" quat="0.0910598 -0.122062 -0.00936109 -0.988292" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124359 0.0421491 0.001" pos="-0.0943529 -0.859618 0.938309" quat="0.905997 -0.108592 -0.402301 -0.0743735" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0693586 0.0295131 0.001" pos="-0.134331 -0.830494 0.844886" quat="-0.0284154 0.328675 0.348521 0.877325" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0972095 0.0381898 0.001" pos="0.402104 -0.467837 0.623414" quat="0.887689 -0.163634 0.244476 0.35421" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108216 0.0415603 0.001" pos="-0.171955 -1.0086 0.843652" quat="0.783811 -0.294695 -0.00433123 -0.546604" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0870567 0.0349422 0.001" pos="0.0300685 -0.846777 0.866761" quat="0.957202 0.203231 -0.153027 0.138" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0633154 0.0254115 0.001" pos="-0.254908 -0.468592 0.844133" quat="0.151536 -0.0661241 -0.0602575 -0.984395" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0460663 0.0163629 0.001" pos="0.383265 -0.727993 0.692345" quat="0.495692 -0.439545 0.0647504 -0.746256" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0906236 0.0348283 0.001" pos="0.105985 -0.284364 0.516427" quat="0.75647 -0.0231004 0.304223 0.578505" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.088747 0.0301366 0.001" pos="0.109395 -0.342853 0.614289" quat="0.980833 -0.0795542 -0.13289 0.118225" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0619563 0.0267339 0.001" pos="-0.164861 -0.37368 0.879714" quat="0.360686 -0.0948393 -0.22343 0.90055" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11267 0.0347837 0.001" pos="0.057398 -0.401437 0.813978" quat="0.997674 -0.0375374 -0.055026 0.0144997" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.124679 0.0449279 0.001" pos="-0.250932 -0.995609 0.848365" quat="0.580112 0.0770247 0.036324 -0.810073" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0558763 0.0213555 0.001" pos="-0.276939 -0.881247 0.772848" quat="-0.0333016 -0.1664 -0.639599 0.749744" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119034 0.0391977 0.001" pos="0.0951953 -0.387615 0.688601" quat="0.895935 -0.0774297 -0.436246 -0.0315452" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0976809 0.032493 0.001" pos="-0.279545 -0.673322 0.902016" quat="0.662865 0.327118 -0.606723 0.292389" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0985112 0.0415521 0.001" pos="-0.277407 -0.444203 0.765465" quat="-0.00611413 -0.171423 0.107425 -0.979304" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0942889 0.0354524 0.001" pos="0.130166 -0.400795 0.675376" quat="0.65637 0.289511 -0.118519 0.686524" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.067137 0.0287857 0.001" pos="-0.0114693 -0.909031 0.846191" quat="0.934013 -0.137914 0.0605067 -0.323943" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0804922 0.0323032 0.001" pos="-0.315136 -0.738854 0.855027" quat="0.614661 0.0082191 -0.551975 -0.563425" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0863264 0.0291934 0.001" pos="0.461942 -0.734163 0.642948" quat="0.84558 -0.15109 -0.195731 -0.473134" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0626428 0.0194784 0.001" pos="0.423067 -0.70958 0.63684" quat="0.8401 -0.153035 -0.293646 -0.429632" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.067405 0.0300829 0.001" pos="-0.166377 -0.3442 0.726041" quat="0.753125 -0.0856279 0.127107 0.639777" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0645042 0.0197075 0.001" pos="-0.301561 -0.596668 0.782994" quat="0.599277 -0.153943 -0.17762 0.765258" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0645723 0.0214382 0.001" pos="-0.124786 -0.502513 0.88049" quat="0.579211 -0.176787 -0.0511074 -0.794134" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0833102 0.032601 0.001" pos="-0.195521 -0.577726 0.862297" quat="0.856045 -0.117699 -0.248408 0.437753" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0821282 0.0360619 0.001" pos="-0.113666 -0.341705 0.786302" quat="0.918697 -0.16916 -0.230062 0.272857" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0647721 0.0228737 0.001" pos="-0.221615 -0.945053 0.868983" quat="0.509789 -0.403677 0.523799 -0.550268" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116239 0.0403021 0.001" pos="-0.304413 -0.345185 0.685901" quat="0.139555 -0.386196 -0.0563384 0.910056" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0468759 0.0178769 0.001" pos="-0.159289 -0.836134 0.891887" quat="0.872098 -0.000906036 -0.454559 0.181167" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.123107 0.05 0.001" pos="0.0638084 -0.844494 0.783435" quat="0.992218 0.0900909 -0.068535 -0.0518697" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0518908 0.0165342 0.001" pos="-0.182394 -0.337587 0.794631" quat="0.823962 0.0676678 -0.186595 0.530745" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0616197 0.0211286 0.001" pos="-0.14637 -0.710017 0.874258" quat="0.964587 0.0818815 -0.247715 0.0387918" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119346 0.0459109 0.001" pos="0.0428717 -0.930447 0.790189" quat="0.877813 0.368326 -0.044882 -0.302929" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0974247 0.0364011 0.001" pos="0.032447 -0.881565 0.868282" quat="0.967208 0.213824 -0.10873 -0.0834617" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0581184 0.0191226 0.001" pos="0.360203 -0.675932 0.718536" quat="0.202188 -0.557191 -0.263443 -0.761089" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124812 0.05 0.001" pos="-0.09389 -0.920627 0.911828" quat="0.885094 0.209925 -0.36965 -0.189471" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100945 0.0432988 0.001" pos="-0.0978473 -0.443005 0.889918" quat="0.374452 -0.566366 -0.264584 -0.684843" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0976279 0.0392232 0.001" pos="-0.0237782 -0.284769 0.780414" quat="0.74128 -0.334273 0.0450345 0.58029" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0675373 0.0213554 0.001" pos="-0.324867 -0.656196 0.814024" quat="0.0363478 -0.0944468 0.303146 0.947555" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0782677 0.0326097 0.001" pos="0.419514 -0.582223 0.722909" quat="0.861182 -0.129894 -0.3971 -0.289491" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.114906 0.047153 0.001" pos="-0.129751 -0.285042 0.730755" quat="0.820132 0.000991572 0.178303 0.543683" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0867342 0.0296748 0.001" pos="-0.30438 -0.758051 0.835253" quat="0.229422 0.00521814 0.0191383 -0.973125" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0703993 0.0231143 0.001" pos="0.342629 -0.730257 0.687283" quat="0.479574 -0.423597 -0.0677509 -0.765496" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0552076 0.0177492 0.001" pos="-0.231814 -0.620437 0.741504" quat="0.633598 -0.0169992 -0.0526887 0.771679" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.086087 0.0318805 0.001" pos="-0.000211663 -0.310127 0.610806" quat="0.210592 0.081596 -0.383553 0.895478" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112541 0.0362877 0.001" pos="-0.162943 -0.574507 0.808742" quat="0.727427 0.0786675 -0.352993 -0.583144" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.1048 0.0439991 0.001" pos="0.480041 -0.660868 0.496353" quat="0.886906 -0.040786 0.459949 0.0134503" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10162 0.0349592 0.001" pos="0.37791 -0.589698 0.717437" quat="0.516632 0.501862 0.0321552 0.692959" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0889044 0.0352276 0.001" pos="-0.117125 -0.368827 0.808243" quat="0.805904 0.350309 0.0754092 0.471292" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0832857 0.0298546 0.001" pos="-0.302089 -0.842004 0.860162" quat="0.136118 -0.0101768 0.400872 0.905908" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117064 0.0398268 0.001" pos="0.47343 -0.762696 0.600202" quat="0.895661 0.177763 0.13918 -0.383173" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.063472 0.0281791 0.001" pos="-0.184529 -0.3749 0.693199" quat="0.619012 -0.0929048 0.420337 0.656894" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124205 0.05 0.001" pos="-0.267465 -0.839625 0.83695" quat="0.548487 -0.0247229 0.00506714 -0.835778" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0957501 0.0305943 0.001" pos="-0.206934 -0.348867 0.786596" quat="0.594477 0.12543 0.121469 0.784926" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0786377 0.0242735 0.001" pos="0.416884 -0.769148 0.660462" quat="0.789933 0.125231 -0.121963 -0.587748" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0500626 0.0162279 0.001" pos="-0.241053 -0.915692 0.882698" quat="0.407407 0.56408 -0.385895 0.605738" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0510128 0.0216681 0.001" pos="0.364853 -0.516732 0.60151" quat="0.840514 -0.0769252 0.342119 0.413006" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0768742 0.0341615 0.001" pos="-0.179132 -0.630732 0.890049" quat="0.923652 0.000308305 -0.350132 0.155803" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0879252 0.0368749 0.001" pos="0.0157697 -0.879821 0.805741" quat="0.974149 0.042194 -0.0445285 -0.217419" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0854361 0.0301086 0.001" pos="-0.269899 -0.903213 0.805858" quat="0.275631 0.128666 0.108436 -0.946422" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0858508 0.0341092 0.001" pos="-0.272971 -0.843775 0.7892" quat="0.000918808 -0.108755 -0.0641687 0.991995" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0634733 0.0248141 0.001" pos="-0.190412 -0.783597 0.811982" quat="0.762254 0.0989842 -0.190889 -0.610517" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0973869 0.03407 0.001" pos="0.383491 -0.509645 0.749358" quat="0.766338 0.162537 -0.51725 0.344617" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0548447 0.0170636 0.001" pos="0.392452 -0.711784 0.581824" quat="0.92213 0.0721092 0.206034 -0.319416" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0776904 0.0247072 0.001" pos="-0.143686 -0.346277 0.859772" quat="0.531998 0.0713765 0.0879258 0.839138" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0984137 0.0355058 0.001" pos="-0.148971 -0.963645 0.842475" quat="0.842298 0.0182226 -0.325067 -0.429573" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0968548 0.0429149 0.001" pos="-0.0566738 -0.291667 0.544572" quat="0.380155 -0.214927 0.0300009 0.899104" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0523975 0.0189942 0.001" pos="0.416809 -0.717738 0.581699" quat="0.875034 0.00357174 0.0403832 -0.48236" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0885907 0.033027 0.001" pos="-0.030399 -0.466014 0.938528" quat="0.855986 0.392941 -0.327543 -0.0748322" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0727221 0.0237965 0.001" pos="-0.300415 -0.586809 0.799318" quat="0.644052 -0.108777 -0.221738 0.724014" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.116877 0.0452226 0.001" pos="0.449134 -0.645675 0.661217" quat="0.889522 -0.24649 0.0618918 -0.379688" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0431415 0.0180274 0.001" pos="0.133374 -0.326672 0.548909" quat="0.931183 0.0804281 0.198929 0.294715" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104583 0.0458621 0.001" pos="-0.329656 -0.772965 0.826993" quat="0.508048 -0.164583 -0.102557 -0.839215" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0842387 0.0323042 0.001" pos="-0.275739 -0.566689 0.808664" quat="0.534676 -0.214823 -0.146389 0.804079" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.058299 0.0216632 0.001" pos="-0.213306 -0.646127 0.871607" quat="0.703921 0.113275 -0.174181 0.679209" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0832728 0.0282262 0.001" pos="-0.118437 -0.51658 0.923117" quat="0.463211 -0.494156 0.300475 -0.671536" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.041811 0.0179558 0.001" pos="0.130973 -0.445906 0.651786" quat="0.68108 0.221552 -0.188596 0.671919" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119799 0.05 0.001" pos="0.0267576 -0.291514 0.777357" quat="0.798662 -0.431347 0.0182209 0.419221" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0851053 0.0357951 0.001" pos="-0.0891847 -0.329945 0.899714" quat="0.729062 0.268647 0.116507 0.618646" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.066193 0.0208365 0.001" pos="0.382044 -0.722951 0.544472" quat="0.882892 0.0212871 0.20653 -0.421183" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0549496 0.0199821 0.001" pos="-0.0862115 -0.313591 0.77955" quat="0.761668 -0.116396 0.240014 0.590515" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0977303 0.04157 0.001" pos="-0.00469496 -0.317605 0.824781" quat="0.904088 -0.309067 -0.160804 0.247475" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0702598 0.0305071 0.001" pos="-0.191837 -0.314261 0.824523" quat="0.799714 -0.193677 -0.424695 0.377599" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0504075 0.0205664 0.001" pos="0.433034 -0.638168 0.629003" quat="0.911744 0.222627 0.236766 0.251201" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110711 0.0349994 0.001" pos="-0.10798 -0.528017 0.895947" quat="0.807715 -0.374091 -0.0859722 -0.447505" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.101185 0.0409128 0.001" pos="-0.29446 -0.374242 0.695674" quat="0.0741239 -0.342342 -0.0528653 0.935154" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0556756 0.0177446 0.001" pos="-0.215511 -0.32756 0.721104" quat="0.560908 -0.180593 0.357458 0.724563" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.119692 0.043263 0.001" pos="0.143891 -0.353973 0.621626" quat="0.979729 0.138201 -0.104681 0.100372" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0465646 0.015 0.001" pos="-0.152464 -0.376158 0.728984" quat="0.763175 0.141045 0.245792 0.580737" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.123927 0.0399686 0.001" pos="-0.315723 -0.355639 0.73504" quat="0.0275644 -0.200111 -0.284379 0.93719" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113462 0.0376352 0.001" pos="0.0968318 -0.378542 0.686382" quat="0.811879 0.40343 -0.374344 0.194843" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0833004 0.0352951 0.001" pos="-0.279071 -0.595687 0.732042" quat="0.523641 0.192177 0.478363 0.678261" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0613025 0.0184492 0.001" pos="-0.264528 -0.724997 0.846031" quat="0.549843 -0.0422903 -0.346507 -0.758826" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0627259 0.0188572 0.001" pos="-0.105309 -0.91234 0.799222" quat="0.560426 0.0458115 0.0552621 -0.825088" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0694145 0.0297968 0.001" pos="-0.252375 -0.39732 0.816322" quat="0.330117 -0.0448661 -0.0879333 0.938764" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.120393 0.039109 0.001" pos="-0.197636 -0.320248 0.651208" quat="0.652578 -0.0443539 0.463681 0.597641" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0906763 0.0280265 0.001" pos="0.227608 -0.455249 0.613201" quat="0.968195 0.169817 0.0605364 0.173483" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.119387 -0.349073 0.3" quat="0.965863 0 0 -0.259055" material="board"/>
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
    <body name="avocado" pos="-0.00938735 -0.389073 0.537645" quat="0.997669 -0.0355488 -0.0582452 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210545 0.0210545 0.0250541" pos="0 0 -0.00801783" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144992 0.0144992 0.022528" pos="0 0 0.010544" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.031072 -0.00160359 -0.00194895 0.0534713" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00160359 -0.00194895 0.0534713 -0.00641436 -0.00779581 0.0758706" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00641436 -0.00779581 0.0758706 -0.0144323 -0.0175406 0.0982699" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0259594 -0.0298294 0.514734" xyaxes="-0.998938 -0.0460813 0 -0.00292982 0.0635117 0.997977" fovy="69.4"/>
  </worldbody>
</mujoco>
