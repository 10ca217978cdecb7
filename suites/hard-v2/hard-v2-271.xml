<mujoco model="hard-v2-271">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.269687" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.269687 -0.0727925 -0.54073 0.39291" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0727925 -0.54073 0.39291 -0.0820071 -0.523584 0.489716" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0820071 -0.523584 0.489716 -0.0679121 -0.516728 0.547473" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0820071 -0.523584 0.489716 -0.121356 -0.518082 0.540341" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0820071 -0.523584 0.489716 -0.0664141 -0.492392 0.542918" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0727925 -0.54073 0.39291 -0.147855 -0.501759 0.431669" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.147855 -0.501759 0.431669 -0.192761 -0.495203 0.468962" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.147855 -0.501759 0.431669 -0.202615 -0.500906 0.47124" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.147855 -0.501759 0.431669 -0.197293 -0.453026 0.427868" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.269687 0.0383466 -0.633303 0.436535" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0383466 -0.633303 0.436535 0.1541 -0.683786 0.482405" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.1541 -0.683786 0.482405 0.222776 -0.726751 0.483986" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.1541 -0.683786 0.482405 0.234335 -0.670893 0.547784" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.1541 -0.683786 0.482405 0.231731 -0.739809 0.48149" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0383466 -0.633303 0.436535 0.0611037 -0.65109 0.576909" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0611037 -0.65109 0.576909 0.0563384 -0.698472 0.66808" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0611037 -0.65109 0.576909 0.124082 -0.662372 0.670236" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0383466 -0.633303 0.436535 0.157046 -0.692749 0.534405" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.157046 -0.692749 0.534405 0.210653 -0.748877 0.640767" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.157046 -0.692749 0.534405 0.24355 -0.698001 0.598324" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.269687 0.031327 -0.473171 0.492567" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.031327 -0.473171 0.492567 0.0616892 -0.358437 0.585681" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0616892 -0.358437 0.585681 0.0763856 -0.325943 0.669229" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0616892 -0.358437 0.585681 0.0773474 -0.313261 0.603646" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0616892 -0.358437 0.585681 0.0982008 -0.322287 0.646253" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.031327 -0.473171 0.492567 -0.00407954 -0.453727 0.661274" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.00407954 -0.453727 0.661274 -0.0587448 -0.483728 0.784418" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.00407954 -0.453727 0.661274 -0.0424194 -0.479302 0.77127" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.031327 -0.473171 0.492567 -0.0161901 -0.432635 0.630524" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0161901 -0.432635 0.630524 -0.0732457 -0.376161 0.697959" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0161901 -0.432635 0.630524 -0.0329113 -0.363545 0.690706" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0161901 -0.432635 0.630524 0.00556725 -0.410467 0.730215" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.00184705 -0.418021 0.696243 0.0441215 -0.363955 0.674188" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0567926 0.0218849 0.001" pos="-0.00435762 -0.485715 0.541525" quat="0.950028 0.215899 0.0644939 0.216043" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117909 0.0388928 0.001" pos="0.302954 -0.702474 0.385319" quat="0.848785 -0.33249 0.332309 0.242043" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0433391 0.015 0.001" pos="0.241544 -0.695456 0.450898" quat="0.87039 0.368404 0.323761 0.0433333" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0885288 0.0392916 0.001" pos="0.249824 -0.705438 0.395482" quat="0.826521 0.283777 0.466622 -0.136372" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.101527 0.0420871 0.001" pos="-0.120823 -0.554529 0.73786" quat="0.374012 0.00384042 0.192323 -0.907255" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0593195 0.0206722 0.001" pos="-0.0572749 -0.585601 0.573297" quat="0.736787 0.169439 -0.361311 -0.545793" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0493622 0.0206467 0.001" pos="-0.10426 -0.410725 0.742522" quat="0.305247 -0.407293 0.0142357 -0.860659" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113596 0.0485507 0.001" pos="0.207951 -0.346549 0.595435" quat="0.90217 0.420247 0.0703484 -0.0673238" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107483 0.0369062 0.001" pos="0.00102492 -0.387291 0.833204" quat="0.800212 -0.139011 -0.444909 0.37735" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.118954 0.0445168 0.001" pos="-0.11944 -0.371987 0.737162" quat="0.395386 -0.0183347 -0.260079 0.880734" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110795 0.036574 0.001" pos="-0.225299 -0.373965 0.477146" quat="0.581454 -0.180504 -0.285691 0.740074" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0530864 0.0218687 0.001" pos="-0.102795 -0.41197 0.747761" quat="0.308628 -0.433303 0.00378049 -0.846748" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0573806 0.019305 0.001" pos="0.0587775 -0.607843 0.65645" quat="0.28203 0.520279 0.196463 0.781774" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0877518 0.0301621 0.001" pos="0.210415 -0.775736 0.40435" quat="0.569067 0.486101 0.118719 -0.652514" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0708784 0.0248061 0.001" pos="-0.126279 -0.494577 0.760818" quat="0.0863323 0.065558 -0.0491053 -0.992894" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0815083 0.0330878 0.001" pos="-0.20549 -0.472414 0.342797" quat="0.0406356 -0.543207 -0.0442563 0.837447" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0913076 0.0316767 0.001" pos="-0.146306 -0.479943 0.756149" quat="0.0107699 0.0440461 0.0343552 -0.998381" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103607 0.0325455 0.001" pos="0.251597 -0.751211 0.451953" quat="0.930416 -0.101405 0.200255 -0.289727" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0606481 0.0234738 0.001" pos="0.108633 -0.394199 0.666485" quat="0.860531 -0.139568 -0.217237 -0.439107" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0651533 0.0223406 0.001" pos="-0.195901 -0.432982 0.499418" quat="0.508825 0.417735 0.111627 0.744402" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0959823 0.0366876 0.001" pos="0.0694616 -0.626333 0.759874" quat="-0.0215787 0.503447 0.356226 0.786879" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0527207 0.0209319 0.001" pos="0.239095 -0.727385 0.525042" quat="0.883699 -0.279028 0.337163 -0.165952" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0732902 0.0286593 0.001" pos="-0.132361 -0.46693 0.581397" quat="0.187508 0.316496 0.391954 0.843234" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0480936 0.0173404 0.001" pos="0.119762 -0.280959 0.660525" quat="0.916788 0.0569531 0.0990132 0.382692" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0738214 0.0230872 0.001" pos="-0.111954 -0.357216 0.662944" quat="0.151933 -0.0614541 -0.0378246 0.985753" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.104734 0.036208 0.001" pos="0.108642 -0.803455 0.634194" quat="0.355493 -0.229722 0.0739423 -0.902987" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121956 0.0448714 0.001" pos="0.188118 -0.27934 0.559359" quat="0.946614 0.0432588 0.223448 0.228302" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0444456 0.0197126 0.001" pos="-0.0490856 -0.395649 0.741004" quat="0.605613 -0.480582 -0.445311 -0.451632" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0457078 0.015 0.001" pos="-0.184079 -0.399037 0.403455" quat="0.762068 -0.167596 0.129264 0.611927" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.102999 0.0326999 0.001" pos="-0.0196368 -0.274444 0.724483" quat="0.797836 0.301023 0.0551109 0.519428" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123842 0.0381243 0.001" pos="0.211856 -0.718733 0.724876" quat="0.295828 -0.586127 -0.230437 -0.71822" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0672051 0.0292244 0.001" pos="0.22206 -0.801094 0.449178" quat="0.678832 0.189996 0.115982 -0.699741" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0802943 0.0285598 0.001" pos="-0.171716 -0.552965 0.531002" quat="0.649564 -0.304752 -0.369628 -0.590397" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0872386 0.0382813 0.001" pos="0.176468 -0.305183 0.671538" quat="0.994713 0.000333033 -0.0113203 0.102069" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122075 0.0466769 0.001" pos="0.277453 -0.769986 0.355838" quat="0.812929 -0.0769516 0.571501 -0.08131" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0782439 0.0323998 0.001" pos="0.255331 -0.684456 0.691247" quat="0.856952 -0.07218 -0.347364 0.373846" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0637465 0.0198984 0.001" pos="0.131176 -0.726578 0.645654" quat="0.0306982 -0.406928 0.023646 -0.912638" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0677305 0.0259028 0.001" pos="0.218197 -0.816274 0.47233" quat="0.5337 0.423952 -0.388041 -0.620366" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0799889 0.0277887 0.001" pos="0.0158549 -0.464246 0.512582" quat="0.967517 -0.133762 0.0628624 0.205105" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0471906 0.0160493 0.001" pos="0.130975 -0.298173 0.662554" quat="0.954463 -0.176776 -0.00830065 0.240169" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0932876 0.0357203 0.001" pos="-0.170711 -0.37585 0.364198" quat="0.729828 -0.229638 0.215873 0.606644" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100864 0.0366845 0.001" pos="-0.113387 -0.386918 0.793691" quat="0.417914 0.221552 0.146707 0.868757" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.107853 0.0479913 0.001" pos="0.0552991 -0.281539 0.675642" quat="0.923007 -0.0597972 0.0282542 0.379058" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0559927 0.0171501 0.001" pos="-0.258368 -0.517115 0.430389" quat="0.142722 0.294901 0.0689118 -0.942292" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.12427 0.0497549 0.001" pos="0.17882 -0.679456 0.731584" quat="0.948961 0.197995 -0.215842 0.116975" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11205 0.0391898 0.001" pos="-0.109709 -0.627668 0.578286" quat="0.463266 -0.38236 0.160802 -0.783153" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0844435 0.0306044 0.001" pos="-0.0640876 -0.578293 0.76684" quat="0.658984 0.0414827 -0.0401049 -0.749941" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0842878 0.0314497 0.001" pos="-0.0276414 -0.487076 0.783939" quat="0.525774 -0.237334 -0.152312 -0.802518" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102489 0.0390261 0.001" pos="0.331705 -0.672604 0.527936" quat="0.914342 -0.250632 0.257184 0.187132" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0782579 0.0297326 0.001" pos="0.0199163 -0.263741 0.65492" quat="0.398356 0.197669 -0.285125 0.849083" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0684928 0.0275245 0.001" pos="0.00517929 -0.550872 0.538545" quat="0.876288 0.437732 -0.121125 -0.160742" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0405494 0.015 0.001" pos="0.0331959 -0.457801 0.713523" quat="0.840429 -0.328088 -0.00877055 -0.431231" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0980777 0.0420675 0.001" pos="0.032712 -0.56737 0.557312" quat="0.964832 0.118458 -0.0724929 -0.223184" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.089351 0.0381307 0.001" pos="-0.0108545 -0.310634 0.720949" quat="0.661656 0.00205798 -0.0446767 0.748473" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.052644 0.0215727 0.001" pos="-0.0401143 -0.321015 0.718862" quat="0.808049 -0.303235 -0.333544 0.379279" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.111997 0.0449911 0.001" pos="0.209596 -0.734964 0.618878" quat="0.893396 -0.287499 0.234627 -0.253253" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104055 0.0399014 0.001" pos="0.326511 -0.669701 0.475803" quat="0.90694 -0.301959 0.275474 0.101951" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112626 0.043046 0.001" pos="0.000121757 -0.3691 0.802195" quat="0.768112 -0.132503 -0.453131 0.432573" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11668 0.0494077 0.001" pos="-0.0336101 -0.6321 0.732076" quat="0.260613 0.297805 -0.0189977 0.918168" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0774377 0.0289659 0.001" pos="-0.124011 -0.340359 0.634449" quat="0.312061 -0.261913 0.115404 0.905926" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0598284 0.0244316 0.001" pos="0.0476092 -0.765245 0.640186" quat="0.661352 -0.0259386 0.205617 -0.720876" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0522656 0.0183456 0.001" pos="-0.0348252 -0.326055 0.697364" quat="0.776369 -0.330628 -0.296659 0.447135" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.111333 0.0369345 0.001" pos="0.173919 -0.236434 0.592811" quat="0.890696 -0.0796153 0.201755 0.399521" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.108469 0.0395447 0.001" pos="0.261516 -0.745539 0.369269" quat="0.826844 -0.0940559 0.553813 -0.027824" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.101277 0.0318075 0.001" pos="0.0525015 -0.694305 0.751296" quat="0.266051 -0.385159 -0.221818 -0.855375" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0795454 0.0336503 0.001" pos="0.014423 -0.317881 0.724489" quat="0.733975 -0.124058 -0.115333 0.657715" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.102532 0.0341467 0.001" pos="0.00544478 -0.383676 0.743039" quat="0.274668 -0.350376 -0.000967935 -0.895429" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0695665 0.0234231 0.001" pos="-0.25496 -0.502493 0.415922" quat="0.159078 0.23765 0.424641 -0.859009" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0631652 0.0281774 0.001" pos="-0.168356 -0.397282 0.393986" quat="0.764614 0.144783 0.385347 0.495894" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0542153 0.0227613 0.001" pos="0.0649641 -0.387883 0.707761" quat="0.93836 -0.282065 -0.037532 0.196244" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0849516 0.036733 0.001" pos="0.0441893 -0.283419 0.68681" quat="0.379918 0.454037 -0.216775 0.776222" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0434548 0.0174739 0.001" pos="0.0949305 -0.373844 0.692114" quat="0.727879 -0.378579 -0.0884239 -0.564847" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0658795 0.0294379 0.001" pos="0.17304 -0.717173 0.700844" quat="0.268307 0.47056 -0.115911 0.832556" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.055966 0.018437 0.001" pos="-0.0981484 -0.494219 0.729883" quat="0.17333 0.0192496 0.304794 -0.936315" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0744701 0.0270831 0.001" pos="-0.0819324 -0.405006 0.801664" quat="0.451936 0.273746 0.132149 0.838662" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103863 0.0366844 0.001" pos="0.260779 -0.848841 0.600481" quat="0.772447 0.337911 -0.0157417 -0.537489" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0640929 0.0215678 0.001" pos="0.259257 -0.696461 0.432728" quat="0.928749 0.0757474 0.343837 0.116031" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0950206 0.0292004 0.001" pos="-0.0769977 -0.450565 0.612953" quat="0.710878 0.43012 -0.162548 0.532191" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0409241 0.0170337 0.001" pos="0.101706 -0.283871 0.562776" quat="0.783424 -0.322531 0.280753 0.450997" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0483505 0.0162896 0.001" pos="0.0356784 -0.309345 0.644951" quat="0.336025 0.248072 -0.135112 0.898494" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0410988 0.0179636 0.001" pos="-0.242562 -0.463979 0.396597" quat="0.142395 0.276133 0.131894 -0.941317" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115278 0.05 0.001" pos="0.194332 -0.635895 0.686183" quat="0.539455 0.498062 -0.0741522 0.674851" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0841809 0.026472 0.001" pos="-0.117768 -0.530841 0.720239" quat="0.327428 0.0149602 0.293419 -0.898038" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0946817 0.0395559 0.001" pos="0.159706 -0.75986 0.648308" quat="0.782496 0.312174 -0.166359 -0.512419" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.108765 0.0449368 0.001" pos="0.13199 -0.778738 0.648791" quat="0.769135 -0.154562 0.0754397 -0.615509" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0537561 0.0203985 0.001" pos="0.0537509 -0.318631 0.695058" quat="0.0662161 0.446017 -0.0139212 0.892463" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.046968 0.0162023 0.001" pos="-0.249722 -0.445791 0.4601" quat="0.188722 0.20335 -0.483441 0.830251" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.053794 0.0219674 0.001" pos="-0.00981053 -0.697485 0.684729" quat="-0.0161392 0.135073 0.117662 0.983692" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118186 0.0440271 0.001" pos="0.194034 -0.832087 0.413703" quat="0.681945 0.0863613 0.290862 -0.665501" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0843382 0.028945 0.001" pos="0.0222422 -0.45584 0.521321" quat="0.975146 -0.0258139 0.0874424 0.201937" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0969089 0.0364344 0.001" pos="0.304833 -0.604989 0.587521" quat="0.852084 0.218538 0.170517 0.44398" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0804131 0.0341571 0.001" pos="-0.190855 -0.573015 0.511478" quat="0.644262 0.0784049 -0.527015 -0.548666" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0900468 0.0343197 0.001" pos="0.0239882 -0.316274 0.693905" quat="0.750691 -0.244176 -0.177473 0.58766" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.077365 0.0319424 0.001" pos="-0.100363 -0.35544 0.631284" quat="0.295286 -0.0234487 0.448027 0.843521" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.04728 0.0176207 0.001" pos="0.0203495 -0.317281 0.694992" quat="0.127948 0.183732 -0.273067 0.935578" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0952123 0.0301701 0.001" pos="0.132093 -0.779816 0.711603" quat="0.208756 -0.316255 -0.158056 -0.911823" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.100277 0.0413874 0.001" pos="0.0515001 -0.288101 0.678854" quat="0.928704 0.00123368 0.041763 0.368462" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0629225 0.0254643 0.001" pos="0.0162554 -0.333281 0.730224" quat="0.711856 -0.248683 -0.216692 0.62005" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.104175 0.0382343 0.001" pos="-0.137305 -0.527384 0.630896" quat="0.231492 -0.389479 -0.15839 -0.877285" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.10766 0.047486 0.001" pos="0.324002 -0.629823 0.541412" quat="0.880071 -0.296149 0.116193 0.35252" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0802482 0.030999 0.001" pos="-0.0694875 -0.552418 0.604804" quat="0.796256 -0.271743 -0.408137 -0.35434" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.103737 0.0460726 0.001" pos="-0.172161 -0.435407 0.551454" quat="0.688835 0.215231 -0.43475 0.538678" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0455853 0.0199778 0.001" pos="-0.0329534 -0.471064 0.69354" quat="0.537905 -0.135772 -0.313328 -0.770746" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0485206 0.017054 0.001" pos="0.268039 -0.706743 0.444819" quat="0.899824 0.229982 0.362404 0.078027" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0660163 0.0254947 0.001" pos="-0.103162 -0.536275 0.594025" quat="0.428995 -0.337839 -0.326081 -0.771686" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0705692 0.0291078 0.001" pos="-0.191225 -0.41539 0.461803" quat="0.610276 -0.127019 -0.249536 0.741054" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.109756 0.0453227 0.001" pos="0.0708914 -0.744547 0.747581" quat="0.52161 -0.121435 -0.424288 -0.730175" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0771798 0.0245374 0.001" pos="0.245768 -0.747193 0.400335" quat="0.606732 0.543357 0.303562 -0.494459" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0641824 0.0227739 0.001" pos="0.272764 -0.771576 0.600117" quat="0.80479 -0.191788 0.116868 -0.549429" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0493901 0.0208145 0.001" pos="0.247198 -0.734332 0.575664" quat="0.93666 0.314633 0.089919 -0.124857" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.058001 0.0215566 0.001" pos="0.200112 -0.688285 0.600096" quat="0.165248 -0.627114 -0.04991 -0.759559" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0524853 0.0230262 0.001" pos="-0.00516927 -0.670628 0.646491" quat="-0.0479076 0.159163 0.50949 0.84427" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0469064 0.015 0.001" pos="0.271085 -0.743185 0.571579" quat="0.812399 -0.368121 0.336355 -0.302259" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0834559 0.0277024 0.001" pos="-0.00668703 -0.589922 0.545693" quat="0.913768 0.0130194 -0.104281 -0.392409" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0528187 0.0233008 0.001" pos="0.0317954 -0.275267 0.632902" quat="0.412831 0.0418345 -0.465532 0.781729" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.102653 0.0377069 0.001" pos="-0.153843 -0.429087 0.637033" quat="0.12469 0.015316 0.640368 -0.757725" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0526604 0.0214139 0.001" pos="-0.215498 -0.491914 0.38368" quat="0.128637 0.355992 0.138675 -0.915145" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.100058 0.0365082 0.001" pos="-0.00251846 -0.583593 0.774444" quat="0.794476 0.131774 -0.199644 -0.558199" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0800879 -0.311442 0.3" quat="0.934958 0 0 -0.354758" material="board"/>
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
    <body name="avocado" pos="0.0299121 -0.351442 0.578032" quat="0.993676 0.10935 -0.0255173 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185816 0.0185816 0.0248523" pos="0 0 -0.00461066" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148472 0.0148472 0.0233997" pos="0 0 0.00606333" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027463 0.00212634 0.000955879 0.0502189" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00212634 0.000955879 0.0502189 0.00850534 0.00382352 0.0729748" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00850534 0.00382352 0.0729748 0.019137 0.00860291 0.0957307" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.000773821 -0.0930407 0.547914" xyaxes="-0.989054 -0.147552 0 -0.026925 0.180481 0.98321" fovy="69.4"/>
  </worldbody>
</mujoco>
