<?xml version="1.0" ?>
<root>
    <material>plastic</material>
    <mass>150</mass>
    <geometryFile type="off">mid1.off</geometryFile>
</root>
