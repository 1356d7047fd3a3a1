<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>100</mass>
    <geometryFile type="off">link2.off</geometryFile>
</root>
