<?xml version="1.0"?>
<!-- A fuzz seed: every way burstar reads a mesh, naming the files fuzz::meshDirectory() makes. -->
<robot name="fuzz_meshes">
  <link name="base">
    <visual><geometry><mesh filename="package://nobody/visual.dae"/></geometry></visual>
    <collision><geometry><mesh filename="box.stl"/></geometry></collision>
  </link>
  <link name="upper">
    <collision><origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/>
      <geometry><mesh filename="box_binary.stl" scale="0.1 0.1 0.3"/></geometry></collision>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="hand">
    <collision>
      <geometry><mesh filename="package://fuzz_meshes/block.obj" scale="-0.05 0.05 0.05"/></geometry>
    </collision>
    <collision><origin xyz="0.1 0 0"/><geometry><mesh filename="box.dae"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="upper"/><child link="hand"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/></joint>
</robot>
