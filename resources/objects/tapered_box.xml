<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>250</mass>
    <cog>0 0 0</cog>
    <geometryFile type="off">tapered_box.off</geometryFile>
</root>
