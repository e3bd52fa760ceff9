<?xml version='1.0' encoding='utf-8'?>
<robot name="coman">
  <!-- COMAN humanoid (IIT), floating base. Written by model/coman/convert_reference.py from
     the BSD-3 upstream model (see LICENSE beside this file); collision meshes replaced by
     their capsule fits, visuals dropped. Velocity and effort limits are the upstream
     placeholders (50 Nm, 5 Nm forearm/wrist; 4 rad/s). -->
  <link name="gaze" />
  <joint name="gaze_joint" type="fixed">
    <parent link="torso" />
    <child link="gaze" />
    <origin rpy="0 0 0" xyz="0 0 0.1" />
  </joint>
  <link name="world" />
  <joint name="reference" type="floating">
    <origin xyz="0.0 0.0 0.5168" />
    <parent link="world" />
    <child link="Waist" />
  </joint>
  <link name="Waist">
    <inertial>
      <origin rpy="0.0 0.0 0.0" xyz="-0.026391145 -5.8216364E-4 0.052632312" />
      <mass value="1.8008695" />
      <inertia ixx="0.0051032982" ixy="-5.7170981E-5" ixz="0.0016920543" iyy="0.006241636" iyz="1.7225949E-5" izz="0.0024517762" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.033316845 1.756870999e-05 0.0599415" rpy="3.141248682 -0.4552173225 0.0014850525" />
      <geometry>
        <cylinder radius="0.0716302" length="0.1100654675" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00912129 3.457069998e-05 0.010513" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0716302" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.0575124 5.667200068e-07 0.10937" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0716302" />
      </geometry>
    </collision>
  </link>
  <link name="torso" />
  <link name="DWL">
    <inertial>
      <origin rpy="0 0 0" xyz="4.2999707E-4 -0.0097650317 0.033011157" />
      <mass value="0.54588774" />
      <inertia ixx="9.7126578E-4" ixy="-7.2101244E-7" ixz="1.1440119E-6" iyy="7.4686706E-4" iyz="-1.7450917E-4" izz="6.2196235E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-1.7454e-05 9.557110004e-06 0.00124947" rpy="-0.02952459994 0.5763843811 3.132839652" />
      <geometry>
        <cylinder radius="0.055065" length="0.001207531729" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.000346504 -5.386679996e-06 0.00175547" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.055065" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.000311596 2.45009e-05 0.00074347" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.055065" />
      </geometry>
    </collision>
  </link>
  <link name="DWS">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0021273416 0.0033575235 -0.0010076896" />
      <mass value="0.75398402" />
      <inertia ixx="3.4093348E-4" ixy="-6.2120042E-6" ixz="-1.3863473E-6" iyy="3.9581916E-4" iyz="1.443019E-6" izz="3.7449753E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="2.3496e-05 5.00000042e-08 0.00608047" rpy="1.570796327 -0 -3.141592654" />
      <geometry>
        <cylinder radius="0.0514548" length="0.0381365" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="2.3496e-05 0.0190683 0.00608047" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0514548" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="2.3496e-05 -0.0190682 0.00608047" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0514548" />
      </geometry>
    </collision>
  </link>
  <link name="DWYTorso">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0358501 1.8286043E-5 0.117557148" />
      <mass value="6.3617175" />
      <inertia ixx="0.034089342" ixy="-9.8308572E-6" ixz="-7.5649290E-4" iyy="0.030117357" iyz="6.2443771E-6" izz="0.025296582" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.031894424 -0.00044196125 0.12045097" rpy="0.01432065034 0.2581458023 -3.139733881" />
      <geometry>
        <cylinder radius="0.127681" length="0.05905152709" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.039432004 -3.315750004e-05 0.14899547" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.127681" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.024356844 -0.000850765 0.09190647" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.127681" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <parent link="DWYTorso" />
    <child link="torso" />
    <origin rpy="0 0 0" xyz="-0.014976503999999998 0 0.15770847" />
  </joint>
  <joint name="WaistLat" type="revolute">
    <parent link="Waist" />
    <child link="DWL" />
    <origin rpy="0 0 0" xyz="0.020281504 0 0.11912053" />
    <axis xyz="0.93969262078 0 0.34202014332" />
    <limit effort="50" lower="-0.5236" upper="0.5235" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="WaistSag" type="revolute">
    <parent link="DWL" />
    <child link="DWS" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-0.3491" upper="0.8727" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="WaistYaw" type="revolute">
    <parent link="DWS" />
    <child link="DWYTorso" />
    <origin rpy="0 0 0" xyz="0 0 0.04749999" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-1.3963" upper="1.3962" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <link name="l_ankle" />
  <link name="r_ankle" />
  <link name="l_sole" />
  <link name="r_sole" />
  <link name="l_toe" />
  <link name="r_toe" />
  <link name="RHipMot">
    <inertial>
      <origin rpy="0 0 0" xyz="-3.269678E-4 -0.023587321 -2.6496509E-4" />
      <mass value="0.89258227" />
      <inertia ixx="4.7672294E-4" ixy="-3.9936567E-6" ixz="-2.4802574E-6" iyy="5.458038E-4" iyz="-3.3389575E-6" izz="5.126859E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.009100305 -0.0462221 0.023993" rpy="1.096838731 1.547957032 -2.064970436" />
      <geometry>
        <cylinder radius="0.0501148" length="0.03760839847" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0278996 -0.04584 0.024189" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0501148" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00969899 -0.0466042 0.023797" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0501148" />
      </geometry>
    </collision>
  </link>
  <link name="RThighUpLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0012591632 -0.016896372 -0.058903336" />
      <mass value="1.0246101" />
      <inertia ixx="9.165719E-4" ixy="-1.4449904E-6" ixz="-1.6685011E-5" iyy="0.00104849584" iyz="2.5492874E-5" izz="6.8637197E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.004455715 -0.00216775 -0.0296915" rpy="-0.01792784498 0.108338944 3.140620535" />
      <geometry>
        <cylinder radius="0.069314" length="0.05961806067" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00767888 -0.002699 -6.2e-05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.069314" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.00123255 -0.0016365 -0.059321" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.069314" />
      </geometry>
    </collision>
  </link>
  <link name="RThighLowLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="9.8720058E-4 6.7037262E-4 -0.075716843" />
      <mass value="1.7001134" />
      <inertia ixx="0.0038979546" ixy="1.7802399E-6" ixz="2.6403262E-5" iyy="0.0039360845" iyz="4.522711E-5" izz="9.0218711E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.00225776525 0.0005286 -0.064165" rpy="-0.03275496254 0.04755341153 3.140813632" />
      <geometry>
        <cylinder radius="0.058131" length="0.09769478294" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-6.421949998e-05 -0.0010693 -0.015399" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.058131" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00457975 0.0021265 -0.112931" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.058131" />
      </geometry>
    </collision>
  </link>
  <link name="RLowLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0024612666 -0.0053099614 -0.08598948" />
      <mass value="1.4098179" />
      <inertia ixx="0.0040604004" ixy="1.1227206E-5" ixz="1.2260973E-5" iyy="0.004005652855" iyz="5.1899176E-4" izz="0.0012414054" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.000523106 -0.00259805 -0.088466" rpy="3.131024127 0.01550042967 -1.196832391" />
      <geometry>
        <cylinder radius="0.0608736" length="0.1797756349" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00191635 -0.0016482 -0.178338" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0608736" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.0008701380004 -0.0035479 0.001406" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0608736" />
      </geometry>
    </collision>
  </link>
  <link name="RFootmot">
    <inertial>
      <origin rpy="0 0 0" xyz="8.8067281E-4 -9.2224881E-4 2.3038476E-4" />
      <mass value="0.72992131" />
      <inertia ixx="3.2034425E-4" ixy="7.6346303E-6" ixz="2.5430158E-7" iyy="3.6584358E-4" iyz="-3.6889276E-6" izz="3.6065156E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.0006588915 -0.00757645 0.00183105" rpy="-1.264560043 -1.223055465 -2.192490564" />
      <geometry>
        <cylinder radius="0.0547565" length="0.002596021977" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="0.00187921 -0.0079982 0.0019644" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547565" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.000561427 -0.0071547 0.0016977" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547565" />
      </geometry>
    </collision>
  </link>
  <link name="RFoot">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00969210464 -0.0090460227 -0.043062308" />
      <mass value="0.66646684" />
      <inertia ixx="0.0012944808" ixy="-9.2387693E-5" ixz="2.0080105E-4" iyy="0.0015851846" iyz="2.7599327E-4" izz="0.0013326766" />
    </inertial>
    <collision>
      <origin rpy="0 0 0" xyz="0.03 0 -0.07" />
      <geometry>
        <box size="0.2 0.1 0.04" />
      </geometry>
    </collision>
  </link>
  <link name="LHipMot">
    <inertial>
      <origin rpy="0 0 0" xyz="-3.269678E-4 0.023587321 -2.6496509E-4" />
      <mass value="0.89258227" />
      <inertia ixx="4.7672294E-4" ixy="3.9936567E-6" ixz="-2.4802574E-6" iyy="5.458038E-4" iyz="3.3389575E-6" izz="5.126859E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.009100305 0.0462221 0.023993" rpy="-1.096838731 1.547957032 2.064970436" />
      <geometry>
        <cylinder radius="0.0501148" length="0.03760839847" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0278996 0.04584 0.024189" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0501148" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00969899 0.0466042 0.023797" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0501148" />
      </geometry>
    </collision>
  </link>
  <link name="LThighUpLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0012591632 0.016896372 -0.058903336" />
      <mass value="1.0246101" />
      <inertia ixx="9.165719E-4" ixy="1.4449904E-6" ixz="-1.6685011E-5" iyy="0.00104849584" iyz="-2.5492874E-5" izz="6.8637197E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.004455715 0.00216775 -0.0296915" rpy="0.01792784498 0.108338944 -3.140620535" />
      <geometry>
        <cylinder radius="0.069314" length="0.05961806067" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00767888 0.002699 -6.2e-05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.069314" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.00123255 0.0016365 -0.059321" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.069314" />
      </geometry>
    </collision>
  </link>
  <link name="LThighLowLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="9.8720058E-4 -6.7037262E-4 -0.075716843" />
      <mass value="1.7001134" />
      <inertia ixx="0.0038979546" ixy="-1.7802399E-6" ixz="2.6403262E-5" iyy="0.0039360845" iyz="-4.5227110E-5" izz="9.0218711E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.00225776525 -0.0005286 -0.064165" rpy="0.03275496254 0.04755341153 -3.140813632" />
      <geometry>
        <cylinder radius="0.058131" length="0.09769478294" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-6.42195e-05 0.0010693 -0.015399" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.058131" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00457975 -0.0021265 -0.112931" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.058131" />
      </geometry>
    </collision>
  </link>
  <link name="LLowLeg">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0024612666 0.0053099614 -0.085989484" />
      <mass value="1.4098179" />
      <inertia ixx="0.0040604004" ixy="-1.1227206E-5" ixz="1.2260973E-5" iyy="0.004005652855" iyz="-5.1899176E-4" izz="0.0012414054" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.000523106 0.00259805 -0.088466" rpy="-3.131024127 0.01550042967 1.196832391" />
      <geometry>
        <cylinder radius="0.0608736" length="0.1797756349" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00191635 0.0016482 -0.178338" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0608736" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.0008701380004 0.0035479 0.001406" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0608736" />
      </geometry>
    </collision>
  </link>
  <link name="LFootmot">
    <inertial>
      <origin rpy="0 0 0" xyz="8.8067281E-4 9.2224881E-4 2.3038476E-4" />
      <mass value="0.72992131" />
      <inertia ixx="3.2034425E-4" ixy="-7.6346303E-6" ixz="2.5430158E-7" iyy="3.6584358E-4" iyz="3.6889276E-6" izz="3.6065156E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.0006563355 0.0074793 0.0016633" rpy="1.275243829 -1.237897222 2.170427438" />
      <geometry>
        <cylinder radius="0.0548151" length="0.003191781188" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="0.00216461 0.0079782 0.0018152" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0548151" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.000851939 0.0069804 0.0015114" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0548151" />
      </geometry>
    </collision>
  </link>
  <link name="LFoot">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096921046 0.0090460227 -0.043062308" />
      <mass value="0.66646684" />
      <inertia ixx="0.0012944808" ixy="9.2387693E-5" ixz="2.0080105E-4" iyy="0.0015851846" iyz="-2.7599327E-4" izz="0.0013326766" />
    </inertial>
    <collision>
      <origin rpy="0 0 0" xyz="0.03 0 -0.07" />
      <geometry>
        <box size="0.2 0.1 0.04" />
      </geometry>
    </collision>
  </link>
  <joint name="RHipSag" type="revolute">
    <parent link="Waist" />
    <child link="RHipMot" />
    <origin rpy="0 0 0" xyz="0.0 -0.023 0.0" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-1.9199" upper="0.7854" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RHipLat" type="revolute">
    <parent link="RHipMot" />
    <child link="RThighUpLeg" />
    <origin rpy="0 0 0" xyz="0.0 -0.0496 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-1.0472" upper="0.4363" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RHipYaw" type="revolute">
    <parent link="RThighUpLeg" />
    <child link="RThighLowLeg" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.1024" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-0.8727" upper="0.8727" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RKneeSag" type="revolute">
    <parent link="RThighLowLeg" />
    <child link="RLowLeg" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.1234" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-0.1745" upper="1.9199" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RAnkLat" type="revolute">
    <parent link="RLowLeg" />
    <child link="RFootmot" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.201" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-0.6109" upper="0.6109" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RAnkSag" type="revolute">
    <parent link="RFootmot" />
    <child link="RFoot" />
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-1.2217" upper="1.2217" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LHipSag" type="revolute">
    <parent link="Waist" />
    <child link="LHipMot" />
    <origin rpy="0 0 0" xyz="0.0 0.023 0.0" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-1.9199" upper="0.7854" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LHipLat" type="revolute">
    <parent link="LHipMot" />
    <child link="LThighUpLeg" />
    <origin rpy="0 0 0" xyz="0.0 0.0496 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-0.4363" upper="1.0472" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LHipYaw" type="revolute">
    <parent link="LThighUpLeg" />
    <child link="LThighLowLeg" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.1024" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-0.8727" upper="0.8727" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LKneeSag" type="revolute">
    <parent link="LThighLowLeg" />
    <child link="LLowLeg" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.1234" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-0.1745" upper="1.9199" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LAnkLat" type="revolute">
    <parent link="LLowLeg" />
    <child link="LFootmot" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.201" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-0.6109" upper="0.6109" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LAnkSag" type="revolute">
    <parent link="LFootmot" />
    <child link="LFoot" />
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-1.2217" upper="1.2217" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="l_ankle_joint" type="fixed">
    <parent link="LFoot" />
    <child link="l_ankle" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="r_ankle_joint" type="fixed">
    <parent link="RFoot" />
    <child link="r_ankle" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="l_sole_joint" type="fixed">
    <parent link="LFoot" />
    <child link="l_sole" />
    <origin rpy="0 0 0" xyz="0 0 -0.09" />
  </joint>
  <joint name="r_sole_joint" type="fixed">
    <parent link="RFoot" />
    <child link="r_sole" />
    <origin rpy="0 0 0" xyz="0 0 -0.09" />
  </joint>
  <joint name="l_toe_joint" type="fixed">
    <parent link="l_sole" />
    <child link="l_toe" />
    <origin rpy="0 0 0" xyz="0.13 0 0" />
  </joint>
  <joint name="r_toe_joint" type="fixed">
    <parent link="r_sole" />
    <child link="r_toe" />
    <origin rpy="0 0 0" xyz="0.13 0 0" />
  </joint>
  <link name="l_foot_upper_right_link" />
  <joint name="l_foot_upper_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.13 -0.05 0" />
    <parent link="l_sole" />
    <child link="l_foot_upper_right_link" />
  </joint>
  <link name="l_foot_upper_left_link" />
  <joint name="l_foot_upper_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.13 0.05 0" />
    <parent link="l_sole" />
    <child link="l_foot_upper_left_link" />
  </joint>
  <link name="l_foot_lower_right_link" />
  <joint name="l_foot_lower_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.07 -0.05 0" />
    <parent link="l_sole" />
    <child link="l_foot_lower_right_link" />
  </joint>
  <link name="l_foot_lower_left_link" />
  <joint name="l_foot_lower_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.07 0.05 0" />
    <parent link="l_sole" />
    <child link="l_foot_lower_left_link" />
  </joint>
  <link name="r_foot_upper_right_link" />
  <joint name="r_foot_upper_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.13 -0.05 0" />
    <parent link="r_sole" />
    <child link="r_foot_upper_right_link" />
  </joint>
  <link name="r_foot_upper_left_link" />
  <joint name="r_foot_upper_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.13 0.05 0" />
    <parent link="r_sole" />
    <child link="r_foot_upper_left_link" />
  </joint>
  <link name="r_foot_lower_right_link" />
  <joint name="r_foot_lower_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.07 -0.05 0" />
    <parent link="r_sole" />
    <child link="r_foot_lower_right_link" />
  </joint>
  <link name="r_foot_lower_left_link" />
  <joint name="r_foot_lower_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.07 0.05 0" />
    <parent link="r_sole" />
    <child link="r_foot_lower_left_link" />
  </joint>
  <link name="RShp">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0099500565 -0.038682024 1.6446924E-4" />
      <mass value="0.56782202" />
      <inertia ixx="7.8337456E-4" ixy="1.9035768E-4" ixz="-3.0037676E-6" iyy="6.3399921E-4" iyz="4.3840774E-6" izz="0.001008054" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.007836438 -0.049178 0.0017515" rpy="1.862562252 -1.095928586 1.767315154" />
      <geometry>
        <cylinder radius="0.079599" length="0.005421360145" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.005425686 -0.047991 0.001395" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.079599" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.01024719 -0.050365 0.002108" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.079599" />
      </geometry>
    </collision>
  </link>
  <link name="RShr">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0038936743 2.2022151E-6 -0.0048616005" />
      <mass value="0.77683752" />
      <inertia ixx="4.5812904E-4" ixy="-2.4111086E-7" ixz="9.2521185E-6" iyy="4.3089204E-4" iyz="-4.7216950E-7" izz="3.4174855E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.00580910625 -0.0032445 -0.003419" rpy="0.5529853392 -0.07309538265 3.120842554" />
      <geometry>
        <cylinder radius="0.0547674" length="0.01347962932" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0053168955 0.000286 0.002301" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547674" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.006301317 -0.006775 -0.009139" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547674" />
      </geometry>
    </collision>
  </link>
  <link name="RShy">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0022714213 -0.0071091517 -0.057455221" />
      <mass value="1.0462304" />
      <inertia ixx="0.0030934574" ixy="6.6702837E-5" ixz="3.0222291E-4" iyy="0.0029181573" iyz="-5.2663661E-4" izz="8.0830389E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.004301115 -0.006696 -0.08463803" rpy="0.02425863571 0.195631487 -3.139212065" />
      <geometry>
        <cylinder radius="0.0571513" length="0.09784155505" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.01381063 -0.005532 -0.03666453" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0571513" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.0052084 -0.00786 -0.13261153" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0571513" />
      </geometry>
    </collision>
  </link>
  <link name="RElb">
    <inertial>
      <origin rpy="0 0 0" xyz="-6.5553403E-4 -9.3464748E-4 -9.3101289E-4" />
      <mass value="0.63306933" />
      <inertia ixx="2.2599075E-4" ixy="-2.6376470E-7" ixz="-9.8007285E-6" iyy="2.7781302E-4" iyz="-2.0435288E-6" izz="2.1878992E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.00636137 -0.0001229735 -0.01132083" rpy="2.701616238 0.2229945659 -1.130819911" />
      <geometry>
        <cylinder radius="0.0431983" length="0.03393938943" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0143469 -0.00012931 -0.0262942" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0431983" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00162416 -0.000116637 0.00365254" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0431983" />
      </geometry>
    </collision>
  </link>
  <link name="LShp">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0099500565 0.038682024 1.6446924E-4" />
      <mass value="0.56782202" />
      <inertia ixx="7.8337456E-4" ixy="-1.9035768E-4" ixz="-3.0037676E-6" iyy="6.3399921E-4" iyz="-4.3840774E-6" izz="0.001008054" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.007836438 0.049178 0.0017515" rpy="-1.862562252 -1.095928586 -1.767315154" />
      <geometry>
        <cylinder radius="0.079599" length="0.005421360145" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.005425686 0.047991 0.001395" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.079599" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.01024719 0.050365 0.002108" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.079599" />
      </geometry>
    </collision>
  </link>
  <link name="LShr">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0038936743 -2.2022151E-6 -0.0048616005" />
      <mass value="0.77683752" />
      <inertia ixx="4.5812904E-4" ixy="2.4111086E-7" ixz="9.2521185E-6" iyy="4.3089204E-4" iyz="4.721695E-7" izz="3.4174855E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.00580910625 0.0032445 -0.003419" rpy="-0.5529853392 -0.07309538265 -3.120842554" />
      <geometry>
        <cylinder radius="0.0547674" length="0.01347962932" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0053168955 -0.000286 0.002301" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547674" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.006301317 0.006775 -0.009139" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0547674" />
      </geometry>
    </collision>
  </link>
  <link name="LShy">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0022714213 0.0071091517 -0.057455221" />
      <mass value="1.0462304" />
      <inertia ixx="0.0030934574" ixy="-6.6702837E-5" ixz="3.0222291E-4" iyy="0.0029181573" iyz="5.2663661E-4" izz="8.0830389E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.004301115 0.006696 -0.08463803" rpy="-0.02425863571 0.195631487 3.139212065" />
      <geometry>
        <cylinder radius="0.0571513" length="0.09784155505" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.01381063 0.005532 -0.03666453" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0571513" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.0052084 0.00786 -0.13261153" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0571513" />
      </geometry>
    </collision>
  </link>
  <link name="LElb">
    <inertial>
      <origin rpy="0 0 0" xyz="-6.5553403E-4 9.3464748E-4 -9.3101289E-4" />
      <mass value="0.63306933" />
      <inertia ixx="2.2599075E-4" ixy="2.6376470E-7" ixz="-9.8007285E-6" iyy="2.7781302E-4" iyz="2.0435288E-6" izz="2.1878992E-4" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.00636137 -0.0001229735 -0.01132083" rpy="2.701616238 0.2229945659 -1.130819911" />
      <geometry>
        <cylinder radius="0.0431983" length="0.03393938943" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0143469 -0.00012931 -0.0262942" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0431983" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00162416 -0.000116637 0.00365254" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0431983" />
      </geometry>
    </collision>
  </link>
  <joint name="RShSag" type="revolute">
    <parent link="DWYTorso" />
    <child link="RShp" />
    <origin rpy="0 0 0" xyz="-0.014976503999999998 -0.0825 0.15770847" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-3.4034" upper="1.6581" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RShLat" type="revolute">
    <parent link="RShp" />
    <child link="RShr" />
    <origin rpy="0 0 0" xyz="0.0 -0.07329999999999999 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-2.094" upper="0.31415" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RShYaw" type="revolute">
    <parent link="RShr" />
    <child link="RShy" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.04480846999999999" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-1.5708" upper="1.5708" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="RElbj" type="revolute">
    <parent link="RShy" />
    <child link="RElb" />
    <origin rpy="0 0 0" xyz="0.015 0.0 -0.13519152999999998" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-2.3562" upper="0.0" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LShSag" type="revolute">
    <parent link="DWYTorso" />
    <child link="LShp" />
    <origin rpy="0 0 0" xyz="-0.014976503999999998 0.0825 0.15770847" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-3.4034" upper="1.6581" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LShLat" type="revolute">
    <parent link="LShp" />
    <child link="LShr" />
    <origin rpy="0 0 0" xyz="0.0 0.07329999999999999 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="50" lower="-0.31415" upper="2.094" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LShYaw" type="revolute">
    <parent link="LShr" />
    <child link="LShy" />
    <origin rpy="0 0 0" xyz="0.0 0.0 -0.04480846999999999" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-1.5708" upper="1.5708" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <joint name="LElbj" type="revolute">
    <parent link="LShy" />
    <child link="LElb" />
    <origin rpy="0 0 0" xyz="0.015 0.0 -0.13519152999999998" />
    <axis xyz="0 1 0" />
    <limit effort="50" lower="-2.3562" upper="0.0" velocity="4.0" />
    <dynamics damping="3.0" friction="0" />
  </joint>
  <link name="l_wrist" />
  <link name="r_wrist" />
  <link name="LForearm">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.0282" />
      <mass value="0.93351655" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.006284315 -0.0008637815 -0.0091406" rpy="0.05925263799 0.01222597231 -1.977646845" />
      <geometry>
        <cylinder radius="0.0626269" length="0.04962158413" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00775345 -0.000560453 0.0156248" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0626269" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.00481518 -0.00116711 -0.033906" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0626269" />
      </geometry>
    </collision>
  </link>
  <link name="LWrMot2">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.26070556" />
      <inertia ixx="0.000132" ixy="0" ixz="0" iyy="0.000132" iyz="0" izz="5.213E-5" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.005355755 0.0024572765 0.0004229155" rpy="3.089015227 1.540981758 0.05257742613" />
      <geometry>
        <cylinder radius="0.0237975" length="0.03682624753" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0129475 0.000525043 -0.000125224" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0237975" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.02365901 0.00438951 0.000971055" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0237975" />
      </geometry>
    </collision>
  </link>
  <link name="LWrMot3">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.054007518" />
      <inertia ixx="2.16E-5" ixy="0" ixz="0" iyy="2.16E-5" iyz="0" izz="2.16E-5" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.003050957 2.237793284e-16 -0.00794705" rpy="-1.477368178 -2.068231071e-13 -1.570796327" />
      <geometry>
        <cylinder radius="0.0287441" length="0.04564257202" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="0.025772714 1.119232183e-13 -0.005818" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0287441" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.0196708 -1.114756596e-13 -0.0100761" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0287441" />
      </geometry>
    </collision>
  </link>
  <link name="RForearm">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.0282" />
      <mass value="0.93351655" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="-0.006284315 -0.0008637815 -0.0091406" rpy="0.05925263799 0.01222597231 -1.977646845" />
      <geometry>
        <cylinder radius="0.0626269" length="0.04962158413" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00775345 -0.000560453 0.0156248" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0626269" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.00481518 -0.00116711 -0.033906" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0626269" />
      </geometry>
    </collision>
  </link>
  <link name="RWrMot2">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.26070556" />
      <inertia ixx="0.000132" ixy="0" ixz="0" iyy="0.000132" iyz="0" izz="5.213E-5" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.005355755 0.0024572765 0.0004229155" rpy="3.089015227 1.540981758 0.05257742613" />
      <geometry>
        <cylinder radius="0.0237975" length="0.03682624753" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.0129475 0.000525043 -0.000125224" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0237975" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.02365901 0.00438951 0.000971055" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0237975" />
      </geometry>
    </collision>
  </link>
  <link name="RWrMot3">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.054007518" />
      <inertia ixx="2.16E-5" ixy="0" ixz="0" iyy="2.16E-5" iyz="0" izz="2.16E-5" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.003050957 2.237793284e-16 -0.00794705" rpy="-1.477368178 -2.068231071e-13 -1.570796327" />
      <geometry>
        <cylinder radius="0.0287441" length="0.04564257202" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="0.025772714 1.119232183e-13 -0.005818" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0287441" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="-0.0196708 -1.114756596e-13 -0.0100761" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0287441" />
      </geometry>
    </collision>
  </link>
  <joint name="LForearmPlate" type="revolute">
    <parent link="LElb" />
    <child link="LForearm" />
    <origin rpy="0 0 0" xyz="-0.015 0.0 -0.1078" />
    <axis xyz="0 0 1" />
    <limit effort="5" lower="-1.5708" upper="1.5708" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="LWrj1" type="revolute">
    <parent link="LForearm" />
    <child link="LWrMot2" />
    <origin rpy="0 0 0" xyz="0 0 -0.08688" />
    <axis xyz="0 1 0" />
    <limit effort="5" lower="-0.524" upper="0.524" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="LWrj2" type="revolute">
    <parent link="LWrMot2" />
    <child link="LWrMot3" />
    <origin rpy="0 0 0" xyz="0 0 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="5" lower="-0.785375" upper="1.395" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="l_wrist_joint" type="fixed">
    <parent link="LWrMot3" />
    <child link="l_wrist" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="RForearmPlate" type="revolute">
    <parent link="RElb" />
    <child link="RForearm" />
    <origin rpy="0 0 0" xyz="-0.015 0.0 -0.1078" />
    <axis xyz="0 0 1" />
    <limit effort="5" lower="-1.5708" upper="1.5708" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="RWrj1" type="revolute">
    <parent link="RForearm" />
    <child link="RWrMot2" />
    <origin rpy="0 0 0" xyz="0 0 -0.08688" />
    <axis xyz="0 1 0" />
    <limit effort="5" lower="-0.524" upper="0.524" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="RWrj2" type="revolute">
    <parent link="RWrMot2" />
    <child link="RWrMot3" />
    <origin rpy="0 0 0" xyz="0 0 0.0" />
    <axis xyz="1 0 0" />
    <limit effort="5" lower="-1.395" upper="0.785375" velocity="4.0" />
    <dynamics damping="0.03" friction="0" />
  </joint>
  <joint name="r_wrist_joint" type="fixed">
    <parent link="RWrMot3" />
    <child link="r_wrist" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="l_arm_ft" />
  <link name="r_arm_ft" />
  <joint name="l_arm_ft_joint" type="fixed">
    <parent link="LForearm" />
    <child link="l_arm_ft" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="r_arm_ft_joint" type="fixed">
    <parent link="RForearm" />
    <child link="r_arm_ft" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="l_leg_ft" />
  <link name="r_leg_ft" />
  <joint name="l_leg_ft_joint" type="fixed">
    <parent link="LFoot" />
    <child link="l_leg_ft" />
    <origin rpy="0 0 0" xyz="0 0 -0.065" />
  </joint>
  <joint name="r_leg_ft_joint" type="fixed">
    <parent link="RFoot" />
    <child link="r_leg_ft" />
    <origin rpy="0 0 0" xyz="0 0 -0.065" />
  </joint>
  <link name="RSoftHand">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.01249006 0.00211918 -0.0254188" rpy="-3.056657714 0.6765556439 0.2404099546" />
      <geometry>
        <cylinder radius="0.0843427" length="0.05869770114" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="-0.00588558 0.00017784 -0.0482206" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0843427" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.0308657 0.00406052 -0.002617" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0843427" />
      </geometry>
    </collision>
  </link>
  <link name="LSoftHand">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
    <collision name="capsule_cylinder">
      <origin xyz="0.01995553 -0.00244339 -0.025148475" rpy="0.1053245257 0.6524506657 0.03566182885" />
      <geometry>
        <cylinder radius="0.0841797" length="0.05988768355" />
      </geometry>
    </collision>
    <collision name="capsule_end_a">
      <origin xyz="0.0381355 -0.00494478 -0.001487" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0841797" />
      </geometry>
    </collision>
    <collision name="capsule_end_b">
      <origin xyz="0.00177556 5.8e-05 -0.04880995" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0841797" />
      </geometry>
    </collision>
  </link>
  <joint name="r_handj" type="fixed">
    <parent link="RWrMot3" />
    <child link="RSoftHand" />
    <origin rpy="0 0 0" xyz="0 0 -0.07" />
  </joint>
  <joint name="l_handj" type="fixed">
    <parent link="LWrMot3" />
    <child link="LSoftHand" />
    <origin rpy="0 0 0" xyz="0 0 -0.07" />
  </joint>
  <link name="l_hand_upper_right_link" />
  <joint name="l_hand_upper_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.04 0 -0.03" />
    <parent link="LSoftHand" />
    <child link="l_hand_upper_right_link" />
  </joint>
  <link name="l_hand_upper_left_link" />
  <joint name="l_hand_upper_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.04 0 0.03" />
    <parent link="LSoftHand" />
    <child link="l_hand_upper_left_link" />
  </joint>
  <link name="l_hand_lower_right_link" />
  <joint name="l_hand_lower_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.04 0 -0.03" />
    <parent link="LSoftHand" />
    <child link="l_hand_lower_right_link" />
  </joint>
  <link name="l_hand_lower_left_link" />
  <joint name="l_hand_lower_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.04 0 0.03" />
    <parent link="LSoftHand" />
    <child link="l_hand_lower_left_link" />
  </joint>
  <link name="r_hand_upper_right_link" />
  <joint name="r_hand_upper_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.04 0 -0.03" />
    <parent link="RSoftHand" />
    <child link="r_hand_upper_right_link" />
  </joint>
  <link name="r_hand_upper_left_link" />
  <joint name="r_hand_upper_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.04 0 0.03" />
    <parent link="RSoftHand" />
    <child link="r_hand_upper_left_link" />
  </joint>
  <link name="r_hand_lower_right_link" />
  <joint name="r_hand_lower_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.04 0 -0.03" />
    <parent link="RSoftHand" />
    <child link="r_hand_lower_right_link" />
  </joint>
  <link name="r_hand_lower_left_link" />
  <joint name="r_hand_lower_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.04 0 0.03" />
    <parent link="RSoftHand" />
    <child link="r_hand_lower_left_link" />
  </joint>
  <link name="imu_link">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="1.0E-6" ixy="0" ixz="0" iyy="1.0E-6" iyz="0" izz="1.0E-6" />
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="Waist" />
    <child link="imu_link" />
    <origin rpy="1.57079632679 0 1.57079632679" xyz="-0.072 -0.0068 0.044" />
  </joint>
</robot>