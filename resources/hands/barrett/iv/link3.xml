<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>100</mass>
    <geometryFile type="off">link3.off</geometryFile>
</root>
