<?xml version="1.0" ?>
<virtual_contacts>
  <robot_name>HumanHand</robot_name>
  <num_contacts>18</num_contacts>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-22.500000 8.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-22.500000 8.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-12.500000 7.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-12.500000 7.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>0</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 2.100000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -2.100000</friction_edge>
    </friction_edges>
    <location>-9.000000 7.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-9.000000 7.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-25.000000 8.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-25.000000 8.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-15.000000 7.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-15.000000 7.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>1</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 2.100000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -2.100000</friction_edge>
    </friction_edges>
    <location>-9.900000 7.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-9.900000 7.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-23.500000 8.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-23.500000 8.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-14.000000 7.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-14.000000 7.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>2</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 2.100000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -2.100000</friction_edge>
    </friction_edges>
    <location>-9.450000 6.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-9.450000 6.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>3</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-18.500000 7.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-18.500000 7.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>3</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-10.500000 6.500000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-10.500000 6.500000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>3</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 2.100000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -2.100000</friction_edge>
    </friction_edges>
    <location>-8.100000 6.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-8.100000 6.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>4</finger_number>
    <link_number>1</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>-16.000000 9.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-16.000000 9.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>4</finger_number>
    <link_number>2</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 2.100000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 0.902861</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.902861 0.000000 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>-0.730430 -0.530688 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.278999 -0.858671 0.000000 0.000000 0.000000 -0.902861</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -2.100000</friction_edge>
    </friction_edges>
    <location>-12.150000 8.000000 0.000000</location>
    <!--w, x, y, z -->
    <rotation>-0.500000 0.500000 0.500000 0.500000</rotation>
    <!--x, y, z -->
    <translation>-12.150000 8.000000 0.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 1.000000 0.000000</normal>
    <sCof>1.000000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>22.000000 -20.000000 13.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>22.000000 -20.000000 13.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>22.000000 18.000000 13.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>22.000000 18.000000 13.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>62.000000 -20.000000 13.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>62.000000 -20.000000 13.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
  <virtual_contact>
    <finger_number>-1</finger_number>
    <link_number>0</link_number>
    <num_friction_edges>20</num_friction_edges>
    <friction_edges>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 1.550000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 0.840297</friction_edge>
      <friction_edge>1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-1.000000 0.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>-0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.000000 -1.000000 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.707107 -0.707107 0.000000 0.000000 0.000000 0.000000</friction_edge>
      <friction_edge>0.840297 0.000000 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>-0.679814 -0.493914 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.259666 -0.799170 0.000000 0.000000 0.000000 -0.840297</friction_edge>
      <friction_edge>0.000000 0.000000 0.000000 0.000000 0.000000 -1.550000</friction_edge>
    </friction_edges>
    <location>62.000000 18.000000 13.000000</location>
    <!--w, x, y, z -->
    <rotation>0.707107 0.000000 0.000000 -0.707107</rotation>
    <!--x, y, z -->
    <translation>62.000000 18.000000 13.000000</translation>
    <!--x, y, z -->
    <normal>0.000000 0.000000 1.000000</normal>
    <sCof>0.200000</sCof>
  </virtual_contact>
</virtual_contacts>
