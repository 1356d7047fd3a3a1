<?xml version="1.0" ?>
<root>
    <material>rubber</material>
    <youngs>1.5e6</youngs>
    <mass>150</mass>
    <geometryFile type="off">pinky3.off</geometryFile>
</root>
