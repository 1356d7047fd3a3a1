<?xml version="1.0" ?>
<root>
    <material>wood</material>
    <mass>200</mass>
    <geometryFile type="off">link1.off</geometryFile>
</root>
