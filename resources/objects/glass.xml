<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>200</mass>
    <cog>0 0 0</cog>
    <geometryFile type="off">glass.off</geometryFile>
</root>
