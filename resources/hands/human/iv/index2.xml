<?xml version="1.0" ?>
<root>
    <material>plastic</material>
    <mass>150</mass>
    <geometryFile type="off">index2.off</geometryFile>
</root>
