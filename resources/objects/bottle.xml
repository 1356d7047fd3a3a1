<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>400</mass>
    <cog>0 0 0</cog>
    <geometryFile type="off">bottle.off</geometryFile>
</root>
