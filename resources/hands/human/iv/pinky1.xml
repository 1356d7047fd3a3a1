<?xml version="1.0" ?>
<root>
    <material>plastic</material>
    <mass>150</mass>
    <geometryFile type="off">pinky1.off</geometryFile>
</root>
