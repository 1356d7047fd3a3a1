<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>500</mass>
    <cog>0 0 0</cog>
    <geometryFile type="off">spray_bottle.off</geometryFile>
</root>
