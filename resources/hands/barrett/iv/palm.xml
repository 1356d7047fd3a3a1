<?xml version="1.0" ?>
<root>
    <material>plastic</material>
    <mass>1000</mass>
    <geometryFile type="off">palm.off</geometryFile>
</root>
