<?xml version="1.0"?>
<!--
  UR5 (CB3) on a horizontal linear slider, with a stereo camera at the flange.
  Written for fvp from the published UR5 dimensions (standard DH, Universal
  Robots: d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915,
  d5 = 0.09465, d6 = 0.0823 m; alpha = pi/2, 0, 0, pi/2, -pi/2, 0; joint
  ranges +-2 pi; joint speed 180 deg/s).

  Frames. Link "base_link" is DH frame 0 and "tool0" is DH frame 6. Each arm
  link frame is DH frame i-1 turned by joint i, so joint i+1's origin is the
  DH step Tz(d_i) Tx(a_i) Rx(alpha_i): xyz = (a_i, 0, d_i), rpy = (alpha_i, 0, 0),
  axis z. fvp's analytic IK checks this chain against the DH table at load.

  The slider rail ("slider_base", the root, placed in the world by the base
  pose) runs along its x axis; the carriage travels +-0.5 m. The camera's
  left optical frame (x right, y down, z forward) looks along the flange z;
  the right lens is 0.060 m along its +x.

  Collision geometry: boxes and cylinders sized from the UR5's outline, kept
  slightly inside it so that links not joined by a joint do not touch in the
  straight poses.
-->
<robot name="ur5_slider">

  <!-- Slider -->
  <link name="slider_base">
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="1.30 0.20 0.08"/></geometry>
    </collision>
  </link>

  <joint name="slider_joint" type="prismatic">
    <parent link="slider_base"/>
    <child link="slider_carriage"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="1000" velocity="0.5"/>
  </joint>

  <link name="slider_carriage">
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.03"/></geometry>
    </collision>
  </link>

  <joint name="carriage_to_arm" type="fixed">
    <parent link="slider_carriage"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>

  <!-- UR5 -->
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 0 turned by q1; the shoulder column around the pan axis. -->
  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 1 turned by q2: z along the shoulder axis, the arm along -x.
       The upper arm tube is offset 0.136 m along the axis, as on the UR5. -->
  <link name="upper_arm_link">
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.305"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.425 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 2 turned by q3: the forearm runs along -x at 0.016 m on the axis. -->
  <link name="forearm_link">
    <collision>
      <origin xyz="-0.20 0 0.016" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 3 turned by q4: the wrist 1 housing around its axis. -->
  <link name="wrist_1_link">
    <collision>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 4 turned by q5: the wrist 2 housing around its axis. -->
  <link name="wrist_2_link">
    <collision>
      <origin xyz="0 0 0.0925" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.095"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>

  <!-- DH frame 5 turned by q6: the wrist 3 housing up to the flange. -->
  <link name="wrist_3_link">
    <collision>
      <origin xyz="0 0 0.06475" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
  </link>

  <joint name="flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>

  <!-- DH frame 6, the tool flange. -->
  <link name="tool0"/>

  <!-- Stereo camera with flash: one box over the flange. -->
  <joint name="camera_mount" type="fixed">
    <parent link="tool0"/>
    <child link="camera_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="camera_link">
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.16 0.06 0.06"/></geometry>
    </collision>
  </link>

  <!-- Left lens at the front face, 0.030 m left of the camera centre. -->
  <joint name="camera_left_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_left_optical_frame"/>
    <origin xyz="-0.03 0 0.06" rpy="0 0 0"/>
  </joint>

  <link name="camera_left_optical_frame"/>

</robot>
