<?xml version="1.0"?>
<!-- dual-arm: a fixed torso carrying two 7-DoF arms with parallel grippers (14 DoF),
     mounted upright on its shoulders 0.7 m apart. -->
<!-- Joint origins, axes and limits: the Franka Emika Panda as published in
     franka_description (Franka Emika GmbH, Apache-2.0). Collision geometry: capsules,
     a cylinder and boxes written for leadplan (approximate, no meshes). The fingers are
     fixed half open (0.04 m each): grasps in leadplan are kinematic, the gripper is not
     planned. `tcp` is the tool centre point between the finger tips. -->
<robot name="dual-arm">
  <link name="torso">
    <collision><origin xyz="0 0 0.45" rpy="0 0 0"/><geometry><box size="0.25 0.4 0.9"/></geometry></collision>
    <collision><origin xyz="0 0 0.55" rpy="0 0 0"/><geometry><box size="0.25 0.9 0.1"/></geometry></collision>
  </link>
  <link name="left_link0">
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.14"/></geometry></collision>
  </link>
  <link name="left_link1">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.16"/></geometry></collision>
  </link>
  <link name="left_link2">
    <collision><origin xyz="0 -0.075 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.07" length="0.15"/></geometry></collision>
  </link>
  <link name="left_link3">
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><capsule radius="0.065" length="0.14"/></geometry></collision>
    <collision><origin xyz="0.04125 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.0825"/></geometry></collision>
  </link>
  <link name="left_link4">
    <collision><origin xyz="0 0.05 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.065" length="0.1"/></geometry></collision>
  </link>
  <link name="left_link5">
    <collision><origin xyz="0 0 -0.195" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <link name="left_link6">
    <collision><origin xyz="0.044 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.088"/></geometry></collision>
  </link>
  <link name="left_link7">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><capsule radius="0.05" length="0.06"/></geometry></collision>
  </link>
  <joint name="left_mount" type="fixed">
    <parent link="torso"/><child link="left_link0"/>
    <origin xyz="0 0.35 0.6" rpy="0 0 0"/>
  </joint>
  <joint name="left_joint1" type="revolute">
    <parent link="left_link0"/><child link="left_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/><child link="left_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="left_joint3" type="revolute">
    <parent link="left_link2"/><child link="left_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="left_joint4" type="revolute">
    <parent link="left_link3"/><child link="left_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="left_joint5" type="revolute">
    <parent link="left_link4"/><child link="left_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="left_joint6" type="revolute">
    <parent link="left_link5"/><child link="left_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="left_joint7" type="revolute">
    <parent link="left_link6"/><child link="left_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="left_flange"/>
  <joint name="left_flange_joint" type="fixed">
    <parent link="left_link7"/><child link="left_flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="left_hand">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></collision>
  </link>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_flange"/><child link="left_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981634"/>
  </joint>
  <link name="left_left_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <link name="left_right_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <joint name="left_left_finger_joint" type="fixed">
    <parent link="left_hand"/><child link="left_left_finger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="left_right_finger_joint" type="fixed">
    <parent link="left_hand"/><child link="left_right_finger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 3.1415926536"/>
  </joint>
  <link name="left_tcp"/>
  <joint name="left_tcp_joint" type="fixed">
    <parent link="left_hand"/><child link="left_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="right_link0">
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.14"/></geometry></collision>
  </link>
  <link name="right_link1">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.16"/></geometry></collision>
  </link>
  <link name="right_link2">
    <collision><origin xyz="0 -0.075 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.07" length="0.15"/></geometry></collision>
  </link>
  <link name="right_link3">
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><capsule radius="0.065" length="0.14"/></geometry></collision>
    <collision><origin xyz="0.04125 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.0825"/></geometry></collision>
  </link>
  <link name="right_link4">
    <collision><origin xyz="0 0.05 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.065" length="0.1"/></geometry></collision>
  </link>
  <link name="right_link5">
    <collision><origin xyz="0 0 -0.195" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <link name="right_link6">
    <collision><origin xyz="0.044 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.088"/></geometry></collision>
  </link>
  <link name="right_link7">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><capsule radius="0.05" length="0.06"/></geometry></collision>
  </link>
  <joint name="right_mount" type="fixed">
    <parent link="torso"/><child link="right_link0"/>
    <origin xyz="0 -0.35 0.6" rpy="0 0 0"/>
  </joint>
  <joint name="right_joint1" type="revolute">
    <parent link="right_link0"/><child link="right_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/><child link="right_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="right_joint3" type="revolute">
    <parent link="right_link2"/><child link="right_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="right_joint4" type="revolute">
    <parent link="right_link3"/><child link="right_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="right_joint5" type="revolute">
    <parent link="right_link4"/><child link="right_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="right_joint6" type="revolute">
    <parent link="right_link5"/><child link="right_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="right_joint7" type="revolute">
    <parent link="right_link6"/><child link="right_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="right_flange"/>
  <joint name="right_flange_joint" type="fixed">
    <parent link="right_link7"/><child link="right_flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="right_hand">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></collision>
  </link>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_flange"/><child link="right_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981634"/>
  </joint>
  <link name="right_left_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <link name="right_right_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <joint name="right_left_finger_joint" type="fixed">
    <parent link="right_hand"/><child link="right_left_finger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="right_right_finger_joint" type="fixed">
    <parent link="right_hand"/><child link="right_right_finger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 3.1415926536"/>
  </joint>
  <link name="right_tcp"/>
  <joint name="right_tcp_joint" type="fixed">
    <parent link="right_hand"/><child link="right_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
