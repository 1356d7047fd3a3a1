<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>300</mass>
    <cog>0 0 0</cog>
    <geometryFile type="off">box.off</geometryFile>
</root>
