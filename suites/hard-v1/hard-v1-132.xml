<mujoco model="hard-v1-132">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.294934" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.294934 0.0558008 -0.628139 0.424905" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0558008 -0.628139 0.424905 0.168932 -0.673981 0.482886" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.168932 -0.673981 0.482886 0.214422 -0.714233 0.544547" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.168932 -0.673981 0.482886 0.233743 -0.658681 0.557136" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0558008 -0.628139 0.424905 0.165548 -0.653388 0.506526" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.165548 -0.653388 0.506526 0.240718 -0.686831 0.536089" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.165548 -0.653388 0.506526 0.238306 -0.702763 0.548359" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.165548 -0.653388 0.506526 0.269044 -0.670291 0.535948" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.294934 0.0725608 -0.441851 0.550338" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0725608 -0.441851 0.550338 0.126536 -0.345482 0.627281" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0725608 -0.441851 0.550338 0.0555227 -0.453319 0.72698" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0555227 -0.453319 0.72698 0.0229886 -0.417218 0.793355" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0555227 -0.453319 0.72698 0.072644 -0.415666 0.788569" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0555227 -0.453319 0.72698 0.0502732 -0.50244 0.852966" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0725608 -0.441851 0.550338 0.0664273 -0.455395 0.716496" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0664273 -0.455395 0.716496 0.0845663 -0.420489 0.793663" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0664273 -0.455395 0.716496 0.0682674 -0.494357 0.83846" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0664273 -0.455395 0.716496 0.0337904 -0.462882 0.826209" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.294934 -0.0993632 -0.583453 0.544799" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0993632 -0.583453 0.544799 -0.145559 -0.509474 0.754925" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.145559 -0.509474 0.754925 -0.178664 -0.462986 0.820491" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.145559 -0.509474 0.754925 -0.190452 -0.465906 0.820286" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.145559 -0.509474 0.754925 -0.164482 -0.456727 0.817697" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0993632 -0.583453 0.544799 -0.259491 -0.515535 0.677765" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.259491 -0.515535 0.677765 -0.384055 -0.481246 0.719294" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.259491 -0.515535 0.677765 -0.302291 -0.436648 0.742248" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.259491 -0.515535 0.677765 -0.393189 -0.481951 0.742044" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0993632 -0.583453 0.544799 -0.242141 -0.572208 0.658687" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.242141 -0.572208 0.658687 -0.301841 -0.505308 0.746786" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.242141 -0.572208 0.658687 -0.307415 -0.523929 0.765184" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.242141 -0.572208 0.658687 -0.29167 -0.52429 0.774056" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0607744 -0.449784 0.672533 0.0473476 -0.391865 0.674999" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.109796 0.0422511 0.001" pos="-0.0570582 -0.431978 0.863914" quat="0.900808 -0.319999 -0.287485 0.0591404" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.108784 0.0402116 0.001" pos="-0.442212 -0.543681 0.805674" quat="0.358504 -0.346865 -0.165181 -0.850809" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0499322 0.0220776 0.001" pos="-0.359119 -0.520819 0.729873" quat="0.117653 -0.132534 0.267044 0.947249" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0506217 0.0184336 0.001" pos="0.293133 -0.660991 0.52932" quat="0.973476 0.0697226 0.215318 -0.0334961" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0563879 0.0228857 0.001" pos="0.27453 -0.62862 0.510481" quat="0.857699 -0.391767 0.0973483 0.318424" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.105885 0.0372702 0.001" pos="-0.307603 -0.335164 0.676782" quat="0.615356 -0.315228 0.0717699 0.7189" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.046759 0.0208262 0.001" pos="-0.23182 -0.486047 0.810804" quat="0.089109 -0.0692841 0.340961 -0.933276" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118769 0.0478718 0.001" pos="0.199836 -0.475565 0.828777" quat="0.865716 -0.430271 -0.0448701 -0.251773" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0747376 0.0297692 0.001" pos="0.273862 -0.658024 0.609236" quat="0.829312 -0.192056 -0.522245 0.0511539" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0403588 0.015 0.001" pos="0.0763215 -0.444485 0.856496" quat="0.909744 -0.237712 -0.326141 0.0974225" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0816594 0.0260042 0.001" pos="0.282909 -0.719732 0.607896" quat="0.654199 -0.470883 -0.202482 -0.556141" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.121194 0.0460188 0.001" pos="-0.0399679 -0.510092 0.870555" quat="0.496214 -0.15048 -0.332234 -0.787876" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.119164 0.0436628 0.001" pos="-0.214475 -0.347279 0.758353" quat="0.501353 -0.249665 0.0288382 0.827938" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0856976 0.0369401 0.001" pos="0.141916 -0.481396 0.797754" quat="0.908563 0.257774 -0.286085 -0.161927" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108177 0.0363567 0.001" pos="0.319482 -0.608562 0.623865" quat="0.845334 0.147847 -0.370721 0.35513" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113826 0.0428562 0.001" pos="0.143363 -0.809173 0.511418" quat="0.546674 -0.210139 0.238412 -0.774692" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120443 0.0425582 0.001" pos="-0.0582674 -0.456265 0.891969" quat="0.924102 0.15017 -0.335838 0.103431" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0725737 0.0314058 0.001" pos="0.146898 -0.4712 0.869284" quat="0.904724 0.361131 -0.117472 0.193026" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0736896 0.0263508 0.001" pos="0.024984 -0.459194 0.840574" quat="0.209667 -0.370735 -0.0128935 -0.904671" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0556206 0.0189084 0.001" pos="-0.42281 -0.458631 0.66476" quat="0.159314 -0.447473 -0.0449318 0.878845" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0475806 0.0210157 0.001" pos="0.226007 -0.762477 0.562476" quat="0.627581 -0.0887141 -0.0708455 -0.770229" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0404982 0.0151914 0.001" pos="0.0285283 -0.409177 0.790963" quat="0.517923 0.23744 0.152714 0.8075" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0898405 0.0290446 0.001" pos="0.317147 -0.637236 0.501762" quat="0.959705 0.111925 0.242603 0.0870821" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109926 0.0462634 0.001" pos="-0.373227 -0.423518 0.684975" quat="0.230633 -0.401363 -0.346883 0.815713" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0697617 0.0289991 0.001" pos="0.0108274 -0.42759 0.854325" quat="0.454382 0.222672 -0.201837 0.83858" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0789062 0.0241246 0.001" pos="-0.0224445 -0.46633 0.787759" quat="-0.0402075 0.147415 0.353406 0.922906" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0810527 0.027973 0.001" pos="-0.2489 -0.512625 0.840512" quat="0.873245 -0.205033 -0.440572 -0.0360619" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0439347 0.0165809 0.001" pos="-0.122058 -0.468094 0.829293" quat="0.89526 -0.226167 -0.379796 0.0558002" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.098129 0.0319897 0.001" pos="-0.0792767 -0.476942 0.87601" quat="0.914412 -0.0954224 -0.391018 -0.0430071" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109116 0.0411707 0.001" pos="-0.40642 -0.566945 0.713798" quat="0.10025 0.088232 -0.152981 -0.979164" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110943 0.0425933 0.001" pos="0.305257 -0.708736 0.434833" quat="0.891752 -0.0797115 0.438023 -0.0809912" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0795176 0.0244798 0.001" pos="-0.450251 -0.555677 0.757598" quat="0.421643 -0.142684 0.105757 -0.889198" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0688423 0.0239245 0.001" pos="-0.185278 -0.390655 0.790286" quat="0.701301 -0.0550227 0.125475 0.699575" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0811776 0.0270739 0.001" pos="0.267102 -0.763953 0.486164" quat="0.860245 0.282622 0.149848 -0.397051" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.116977 0.0415185 0.001" pos="0.241779 -0.309205 0.574167" quat="0.741951 0.621377 0.250585 -0.024627" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0680377 0.0221754 0.001" pos="0.230478 -0.592454 0.502606" quat="0.833216 0.0900685 0.145633 0.525766" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0402064 0.0169436 0.001" pos="0.0385322 -0.516385 0.836035" quat="0.718465 -0.141825 -0.0205718 -0.680639" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123361 0.05 0.001" pos="-0.493409 -0.566783 0.69842" quat="0.310546 0.203445 -0.0973111 -0.923419" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112802 0.046201 0.001" pos="0.25503 -0.547817 0.510232" quat="0.777962 -0.289396 -0.122185 0.544147" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117911 0.0479906 0.001" pos="-0.165952 -0.514332 0.937468" quat="0.685208 -0.157982 -0.555131 -0.444253" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0409354 0.0151886 0.001" pos="0.0531011 -0.429035 0.838361" quat="0.873509 -0.0333289 -0.467285 -0.132349" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0783428 0.0242043 0.001" pos="-0.218699 -0.471048 0.731273" quat="0.814674 0.293679 0.0574134 0.496751" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0961376 0.0341755 0.001" pos="-0.394585 -0.516075 0.741539" quat="0.0848064 -0.0654475 0.290243 0.950938" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.113285 0.04412 0.001" pos="0.332367 -0.663867 0.547601" quat="0.962809 0.180828 0.0250435 0.199183" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108845 0.0416567 0.001" pos="-0.336851 -0.526517 0.821163" quat="0.348618 -0.522965 -0.295299 -0.719563" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101382 0.0333312 0.001" pos="-0.394833 -0.518988 0.693714" quat="0.0322642 -0.183373 -0.31405 0.93097" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124042 0.05 0.001" pos="-0.195803 -0.499331 0.826535" quat="0.847353 0.317999 -0.309057 0.292152" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.116442 0.0448606 0.001" pos="-0.372682 -0.427692 0.736873" quat="0.436262 -0.038796 0.247352 0.864284" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.093452 0.0396251 0.001" pos="-0.225609 -0.456127 0.796115" quat="0.889605 0.153287 -0.256817 0.345184" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0473719 0.0212509 0.001" pos="0.126935 -0.475895 0.819563" quat="0.857853 0.488781 -0.103634 0.120175" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0660821 0.0224481 0.001" pos="-0.344953 -0.493854 0.699001" quat="0.333901 -0.154622 0.146593 0.918212" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0675419 0.0294 0.001" pos="-0.225868 -0.44969 0.763369" quat="0.135641 -0.218299 -0.460171 0.849818" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104371 0.0367606 0.001" pos="-0.0757262 -0.509922 0.819671" quat="0.198145 -0.0448828 0.345723 -0.916078" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0642662 0.0214187 0.001" pos="-0.401925 -0.406798 0.762253" quat="0.623647 0.208965 0.0381858 0.75229" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.123907 0.0412021 0.001" pos="-0.0688437 -0.506155 0.839571" quat="0.301619 -0.252674 0.113744 -0.912274" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0942338 0.0360081 0.001" pos="-0.459879 -0.440374 0.666177" quat="0.198873 -0.393939 -0.0303442 0.896851" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117634 0.0497496 0.001" pos="0.0762535 -0.29308 0.743175" quat="0.712498 0.114845 0.303895 0.621937" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0917646 0.0278377 0.001" pos="0.317854 -0.618093 0.559979" quat="0.924412 -0.114045 -0.163805 0.325" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0523836 0.0181073 0.001" pos="-0.327669 -0.484969 0.636243" quat="0.373945 -0.294353 0.424982 0.770008" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0612052 0.0255543 0.001" pos="-0.0381845 -0.437856 0.825444" quat="0.165196 0.0215963 0.157644 0.973341" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0661322 0.0229315 0.001" pos="-0.0490461 -0.451888 0.807193" quat="0.234235 -0.0346389 -0.224281 -0.945321" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102828 0.0313175 0.001" pos="-0.454173 -0.522217 0.639657" quat="0.205523 0.330563 0.0866418 -0.91705" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0956484 0.0331215 0.001" pos="0.215808 -0.349581 0.572864" quat="0.945915 0.266011 0.179613 0.0471412" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.108361 0.0405032 0.001" pos="-0.279701 -0.518925 0.862771" quat="0.211198 -0.210076 0.114876 -0.947664" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.105823 0.0463264 0.001" pos="-0.408404 -0.483748 0.698027" quat="0.0569782 -0.207675 -0.237959 0.947101" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0763183 0.0323026 0.001" pos="-0.0901947 -0.419989 0.786557" quat="0.921368 0.0497278 0.00655431 0.38544" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0550693 0.018165 0.001" pos="0.0356376 -0.570054 0.842984" quat="0.628267 -0.0252644 0.136277 -0.765553" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11238 0.0475732 0.001" pos="-0.327981 -0.400896 0.73988" quat="0.62673 0.160553 0.332436 0.686235" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0650809 0.027725 0.001" pos="0.101653 -0.435055 0.88067" quat="0.841641 0.00954244 -0.308103 0.443421" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11881 0.05 0.001" pos="-0.385049 -0.440633 0.858005" quat="0.564988 0.374022 -0.435057 0.592977" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0988054 0.0425812 0.001" pos="-0.401474 -0.464995 0.79032" quat="0.188319 -0.169645 -0.290223 -0.922782" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0714454 0.0245026 0.001" pos="-0.408241 -0.48863 0.826906" quat="-0.162389 -0.621747 0.251188 -0.723855" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117172 0.0399636 0.001" pos="0.0546701 -0.234741 0.620871" quat="0.460043 -0.128437 -0.186949 0.858438" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.116114 0.0354423 0.001" pos="0.103368 -0.523207 0.866499" quat="0.75563 -0.109863 -0.352838 -0.540795" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0739143 0.0293714 0.001" pos="-0.406283 -0.434126 0.674324" quat="0.35911 -0.341199 -0.00720622 0.868661" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.072691 0.0290797 0.001" pos="-0.235552 -0.405349 0.693289" quat="0.778922 0.370414 0.29102 0.413983" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0788385 0.0297194 0.001" pos="0.120148 -0.461991 0.900789" quat="0.876796 0.321784 -0.176621 0.310626" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0936674 0.0387453 0.001" pos="-0.392539 -0.556932 0.645646" quat="0.364035 0.0981192 0.415807 -0.827621" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0434864 0.0185863 0.001" pos="-0.135097 -0.442893 0.795622" quat="0.823262 -0.258421 -0.280325 0.420567" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0827551 0.0267238 0.001" pos="-0.363048 -0.562951 0.792207" quat="0.345686 -0.228078 -0.145003 -0.898585" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0996911 0.0345851 0.001" pos="-0.0824208 -0.453242 0.897746" quat="0.924244 0.0593387 -0.37498 0.0405144" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.111025 0.0490707 0.001" pos="-0.374667 -0.371246 0.688823" quat="0.614104 0.0339999 0.153375 0.773431" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.112687 0.0471688 0.001" pos="0.20747 -0.446964 0.815974" quat="0.990556 0.0082526 -0.0890636 -0.103919" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103824 0.034167 0.001" pos="0.0728117 -0.319327 0.729988" quat="0.0376139 0.522032 0.150396 0.838718" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0746097 0.0334687 0.001" pos="-0.360724 -0.459757 0.732472" quat="0.443791 -0.0748193 0.267655 0.851946" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0842007 0.0320425 0.001" pos="-0.027164 -0.385687 0.839107" quat="0.434091 -0.0658626 -0.279324 0.853935" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0922007 0.0304045 0.001" pos="0.219151 -0.799979 0.524251" quat="0.683818 0.0300041 0.0840154 -0.724178" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104429 0.0331641 0.001" pos="0.283148 -0.741608 0.455404" quat="0.933494 -0.141992 0.276262 -0.179185" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0443698 0.0164899 0.001" pos="-0.324479 -0.444728 0.701318" quat="0.616602 -0.0859291 -0.090923 0.777271" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0506376 0.0203396 0.001" pos="0.111022 -0.494189 0.87264" quat="0.94413 -0.264254 -0.19691 -0.00385135" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0781122 0.0256164 0.001" pos="0.00587801 -0.379252 0.813565" quat="0.127099 0.266407 0.518078 0.802788" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0506099 0.0194531 0.001" pos="-0.253401 -0.433654 0.673759" quat="0.78324 0.173006 0.334766 0.494507" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0999662 0.0367081 0.001" pos="0.278115 -0.781532 0.474684" quat="0.814829 -0.0958336 0.436645 -0.369068" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0766992 0.0279426 0.001" pos="-0.383981 -0.398632 0.70247" quat="0.613246 -0.0769921 -0.0134656 0.786015" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0595245 0.0225492 0.001" pos="0.189205 -0.665188 0.609032" quat="-0.333363 -0.428598 0.54631 -0.637745" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0489108 0.0180547 0.001" pos="-0.32709 -0.490419 0.713376" quat="0.298755 -0.345627 -0.343016 0.820748" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10258 0.0328018 0.001" pos="-0.460036 -0.523274 0.643515" quat="0.229486 0.311949 0.123018 -0.913724" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104398 0.0397883 0.001" pos="-0.259649 -0.418621 0.741601" quat="0.637359 -0.419078 -0.339533 0.550331" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0585988 0.0181117 0.001" pos="0.0590936 -0.574931 0.843804" quat="0.731946 -0.155489 0.218125 -0.626497" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0430872 0.0158846 0.001" pos="0.0954802 -0.537719 0.812033" quat="0.757545 -0.404353 0.261362 -0.440811" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0549666 0.0198509 0.001" pos="0.0739749 -0.325134 0.657599" quat="0.36848 0.210592 -0.319392 0.847268" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.097596 0.0409118 0.001" pos="0.111257 -0.534464 0.851952" quat="0.892159 0.135746 -0.288462 -0.320025" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0565181 0.0237172 0.001" pos="-0.311227 -0.457217 0.758774" quat="0.602252 0.0237486 0.207775 0.770428" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.120039 0.0377822 0.001" pos="-0.245807 -0.416271 0.720857" quat="0.779816 -0.0192687 -0.0552196 0.623271" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.096832 0.0343935 0.001" pos="0.190162 -0.730641 0.61671" quat="0.503303 -0.405133 -0.189735 -0.739293" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0598813 0.0238543 0.001" pos="-0.302112 -0.604772 0.748948" quat="0.507792 0.0288651 -0.496912 -0.703131" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.091028 0.0362474 0.001" pos="-0.237207 -0.518728 0.838921" quat="0.891031 -0.0859352 -0.445638 0.00925062" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0636281 0.0237443 0.001" pos="-0.439993 -0.516582 0.676812" quat="0.142431 0.352138 -0.28173 -0.881102" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0447739 0.0158424 0.001" pos="0.285723 -0.669814 0.560027" quat="0.890507 0.341467 -0.00268832 0.300649" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0698323 0.0278555 0.001" pos="-0.266708 -0.423549 0.818135" quat="0.792347 0.286199 -0.468214 0.266556" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0940182 0.0376697 0.001" pos="0.136698 -0.334428 0.754182" quat="0.860761 0.229928 0.278948 0.358347" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0746969 0.0330961 0.001" pos="0.0682131 -0.589709 0.842583" quat="0.69754 0.336809 -0.205789 -0.598037" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0673431 0.0297228 0.001" pos="-0.193921 -0.531482 0.851157" quat="0.231019 -0.513813 0.203517 -0.800754" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.109301 0.0366382 0.001" pos="-0.389249 -0.45608 0.825589" quat="0.40759 0.450448 -0.352228 0.711971" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0724451 0.0237326 0.001" pos="0.00973948 -0.382728 0.800025" quat="0.300015 0.0737014 -0.224475 0.924213" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0464878 0.0154976 0.001" pos="0.0563397 -0.357524 0.776974" quat="0.605595 -0.0259494 0.122023 0.785934" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.054811 0.0179542 0.001" pos="-0.195584 -0.399335 0.7999" quat="0.663394 -0.152179 0.0524637 0.730752" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0819945 0.0293956 0.001" pos="-0.146346 -0.382939 0.823521" quat="0.788725 0.27783 0.115822 0.536012" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.043404 0.015 0.001" pos="-0.425628 -0.507777 0.688007" quat="0.215473 0.312514 -0.0920938 -0.920557" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.122032 0.0442593 0.001" pos="-0.0686001 -0.361341 0.814368" quat="0.916033 0.0755966 0.0275078 0.392953" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0854954 0.0282116 0.001" pos="0.258727 -0.784611 0.494262" quat="0.754625 -0.187748 0.460736 -0.427801" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0898401 0.0373703 0.001" pos="-0.382474 -0.514581 0.696285" quat="0.101863 -0.183816 -0.0972251 0.972822" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114628 0.0401373 0.001" pos="0.307774 -0.621115 0.599719" quat="0.914951 -0.114281 -0.298916 0.245873" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0607882 0.0211702 0.001" pos="-0.252301 -0.453661 0.805181" quat="0.0744999 -0.0929421 0.127395 0.984674" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0873429 0.0272819 0.001" pos="-0.258446 -0.430181 0.758278" quat="0.202364 -0.27314 -0.135147 0.930687" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0508136 0.0227396 0.001" pos="0.0284294 -0.47257 0.819786" quat="0.659307 -0.140791 -0.447827 -0.587319" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0844484 0.0285493 0.001" pos="0.160524 -0.457684 0.801915" quat="0.968096 -0.178202 -0.169748 0.0471247" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0552596 0.0174203 0.001" pos="-0.307396 -0.569852 0.818357" quat="0.358179 -0.609788 0.127466 -0.695427" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0930357 0.0415412 0.001" pos="0.23499 -0.767275 0.600964" quat="0.644646 0.307187 -0.631727 -0.301645" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0656274 0.0221678 0.001" pos="-0.255776 -0.449573 0.780249" quat="0.139296 -0.20527 0.00620406 0.968722" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0568373 0.0250781 0.001" pos="-0.407383 -0.419834 0.690226" quat="0.553384 -0.177197 0.107275 0.806759" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0870988 0.0289578 0.001" pos="-0.0494619 -0.480775 0.8123" quat="0.337526 0.00802856 -0.482709 -0.808086" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0425698 0.015 0.001" pos="0.209636 -0.658453 0.609415" quat="0.0321396 0.538135 -0.046543 0.840958" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.114302 0.0466017 0.001" pos="-0.248703 -0.389737 0.744192" quat="0.79858 0.234259 0.145703 0.534942" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.119597 0.0461253 0.001" pos="0.187571 -0.360675 0.752965" quat="0.967327 0.00370723 0.104868 0.230798" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0908193 0.0369914 0.001" pos="0.116127 -0.430459 0.884236" quat="0.941534 -0.0505915 -0.299084 0.146639" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0653111 0.0227797 0.001" pos="-0.00761722 -0.485741 0.858415" quat="0.0318244 0.164564 0.0668346 0.983585" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.117981 0.05 0.001" pos="0.146783 -0.275428 0.523339" quat="0.76462 -0.229843 0.229419 0.556683" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0627803 0.0191059 0.001" pos="0.00391572 -0.388078 0.791067" quat="0.303779 0.0257833 -0.3907 0.868566" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0812547 0.0334455 0.001" pos="-0.319334 -0.456743 0.713362" quat="0.515411 -0.103812 0.0801636 0.846846" material="leaf"/>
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
    <body name="avocado" pos="0.0268312 -0.380069 0.593539" quat="0.988674 0.143268 0.0446999 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198299 0.0198299 0.0232723" pos="0 0 -0.00731433" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01374 0.01374 0.0209678" pos="0 0 0.00961885" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0285867 0.0014537 0.00133642 0.0467059" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0014537 0.00133642 0.0467059 0.00581482 0.00534568 0.0648252" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00581482 0.00534568 0.0648252 0.0130833 0.0120278 0.0829445" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00477745 -0.11665 0.622716" xyaxes="-0.992878 -0.119139 0 0.0130234 -0.108533 0.994007" fovy="69.4"/>
  </worldbody>
</mujoco>
