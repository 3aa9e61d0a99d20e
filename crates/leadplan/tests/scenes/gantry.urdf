<?xml version="1.0"?>
<!-- gantry: a test robot for touching-grasp-3d.toml. A hand on a Cartesian gantry
     (prismatic x, y, z), turned by a yaw joint (about z) and a roll joint (about the
     hand's x axis). The hand frame is the tool centre point on the roll axis; its palm is
     0.04 to 0.08 above it, and its two fingers have their inner faces 0.02 either side of
     it (y = +-0.02), from 0.005 below it to the palm: a rod of radius 0.02 held with its
     axis on the hand's x axis touches both fingers, at every turn about that axis. -->
<robot name="gantry">
  <link name="world"/>
  <link name="carriage_x"/>
  <link name="carriage_y"/>
  <link name="carriage_z"/>
  <link name="wrist"/>
  <link name="hand">
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.04 0.1 0.04"/></geometry></collision>
    <collision><origin xyz="0 0.025 0.0175" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.045"/></geometry></collision>
    <collision><origin xyz="0 -0.025 0.0175" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.045"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="carriage_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.0" effort="10" velocity="1"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="carriage_x"/><child link="carriage_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="10" velocity="1"/>
  </joint>
  <joint name="z" type="prismatic">
    <parent link="carriage_y"/><child link="carriage_z"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.15" upper="0.8" effort="10" velocity="1"/>
  </joint>
  <joint name="yaw" type="continuous">
    <parent link="carriage_z"/><child link="wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="roll" type="continuous">
    <parent link="wrist"/><child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
