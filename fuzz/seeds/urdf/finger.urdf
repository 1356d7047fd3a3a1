<robot name="finger">
  <link name="palm"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <link name="a"><collision><origin xyz="0.02 0 0"/><geometry><cylinder radius="0.005" length="0.03"/></geometry></collision></link>
  <link name="b"><collision><geometry><mesh filename="box.off" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <link name="tip"><visual><geometry><box size="0.01 0.01 0.01"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/>
    <origin xyz="0.03 0.01 -0.02" rpy="0.3 -0.2 0.5"/><axis xyz="0 1 1"/>
    <limit lower="-1" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0.04 0 0.005"/><axis xyz="1 0 0"/>
    <mimic joint="j1" multiplier="-0.5" offset="0.25"/></joint>
  <joint name="t" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="0 0 0.01"/></joint>
</robot>
