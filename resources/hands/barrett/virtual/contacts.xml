<?xml version="1.0" ?>
<virtual_contacts>
  <robot_name>Barrett</robot_name>
  <num_contacts>19</num_contacts>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-22.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-22.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-52.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-52.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-14.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-14.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-42.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-42.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>8</num_friction_edges>
    <friction_edges>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
    </friction_edges>
    <location>-2.050253 7.949747 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.270598 0.653281 0.270598 0.653281</rotation>
    <!--x, y, z -->
    <translation>-2.050253 7.949747 0.000000</translation>
    <!--x, y, z -->
    <normal>0.707107 0.707107 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-22.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-22.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-52.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-52.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-14.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-14.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-42.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-42.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>8</num_friction_edges>
    <friction_edges>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
    </friction_edges>
    <location>-2.050253 7.949747 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.270598 0.653281 0.270598 0.653281</rotation>
    <!--x, y, z -->
    <translation>-2.050253 7.949747 0.000000</translation>
    <!--x, y, z -->
    <normal>0.707107 0.707107 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-22.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-22.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-52.000000 11.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-52.000000 11.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-14.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-14.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-42.000000 10.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-42.000000 10.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>8</num_friction_edges>
    <friction_edges>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
    </friction_edges>
    <location>-2.050253 7.949747 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.270598 0.653281 0.270598 0.653281</rotation>
    <!--x, y, z -->
    <translation>-2.050253 7.949747 0.000000</translation>
    <!--x, y, z -->
    <normal>0.707107 0.707107 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>20.000000 -12.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>20.000000 -12.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>20.000000 12.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>20.000000 12.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-20.000000 -12.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>-20.000000 -12.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.640000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 0.853796</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.853796 0.000000 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>-0.690736 -0.501849 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.263838 -0.812008 0.000000 0.000000 0.000000 -0.853796</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.640000</friction_edge>
    </friction_edges>
    <location>-20.000000 12.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>-20.000000 12.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
</virtual_contacts>
