<?xml version="1.0"?>
<!-- A 7-joint S-R-S arm with LBR-like link lengths (metres), written with the truncated
     angles published descriptions use. -->
<robot name="srs7">
  <link name="base"><visual><geometry><mesh filename="package://srs7/meshes/base.stl"/></geometry></visual></link>
  <link name="l1"><visual><geometry><mesh filename="package://srs7/meshes/l1.stl"/></geometry></visual></link>
  <link name="l2"><visual><geometry><mesh filename="package://srs7/meshes/l2.stl"/></geometry></visual></link>
  <link name="l3"><visual><geometry><mesh filename="package://srs7/meshes/l3.stl"/></geometry></visual></link>
  <link name="l4"><visual><geometry><mesh filename="package://srs7/meshes/l4.stl"/></geometry></visual></link>
  <link name="l5"><visual><geometry><mesh filename="package://srs7/meshes/l5.stl"/></geometry></visual></link>
  <link name="l6"><visual><geometry><mesh filename="package://srs7/meshes/l6.stl"/></geometry></visual></link>
  <link name="l7"><visual><geometry><mesh filename="package://srs7/meshes/l7.stl"/></geometry></visual></link>
  <link name="flange"><visual><geometry><mesh filename="package://srs7/meshes/flange.stl"/></geometry></visual></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.2025" rpy="1.5708 0 3.14159"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09" upper="2.09" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.2045 0" rpy="1.5708 0 3.14159"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09" upper="2.09" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0.1845 0" rpy="-1.5708 3.14159 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="l5"/><child link="l6"/>
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09" upper="2.09" effort="300" velocity="1.7"/>
  </joint>
  <joint name="j7" type="revolute">
    <parent link="l6"/><child link="l7"/>
    <origin xyz="0 0.081 0" rpy="-1.5708 3.14159 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" effort="300" velocity="1.7"/>
  </joint>
  <joint name="flange_fixed" type="fixed">
    <parent link="l7"/><child link="flange"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
</robot>
