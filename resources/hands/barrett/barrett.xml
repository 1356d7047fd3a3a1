<?xml version="1.0" ?>
<robot type="Barrett" DBName="Barrett">
    <palm>palm.xml</palm>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+10</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>20</draggerScale>
    </dof>
    <dof type="b">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>20</draggerScale>
        <breakAwayTorque>0.5</breakAwayTorque>
    </dof>
    <dof type="b">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>20</draggerScale>
        <breakAwayTorque>0.5</breakAwayTorque>
    </dof>
    <dof type="b">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>20</draggerScale>
        <breakAwayTorque>0.5</breakAwayTorque>
    </dof>
    <chain>
        <transform>
            <translation>25 0 -1</translation>
            <rotation>180 y</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d0+90</theta>
            <d>0</d>
            <a>50</a>
            <alpha>-90</alpha>
            <minValue>0</minValue>
            <maxValue>180</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d1+5</theta>
            <d>0</d>
            <a>70</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d1*0.333333333+40</theta>
            <d>0</d>
            <a>55</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Revolute">link1.xml</link>
        <link dynamicJointType="Revolute">link2.xml</link>
        <link dynamicJointType="Revolute">link3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>-25 0 -1</translation>
        </transform>
        <joint type="Revolute">
            <theta>d0+90</theta>
            <d>0</d>
            <a>50</a>
            <alpha>90</alpha>
            <minValue>0</minValue>
            <maxValue>180</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d2+5</theta>
            <d>0</d>
            <a>70</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d2*0.333333333+40</theta>
            <d>0</d>
            <a>55</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Revolute">link1.xml</link>
        <link dynamicJointType="Revolute">link2.xml</link>
        <link dynamicJointType="Revolute">link3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>0 -50 -1</translation>
            <rotation>-90 y</rotation>
            <rotation>-90 z</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d3+5</theta>
            <d>0</d>
            <a>70</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d3*0.333333333+40</theta>
            <d>0</d>
            <a>55</a>
            <alpha>0</alpha>
            <minValue>0</minValue>
            <maxValue>144</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Revolute">link2.xml</link>
        <link dynamicJointType="Revolute">link3.xml</link>
    </chain>
    <approachDirection>
        <referenceLocation>0 0 0</referenceLocation>
        <direction>0 0 1</direction>
    </approachDirection>
    <eigenGrasps>eigen/barrett_eigen.xml</eigenGrasps>
    <virtualContacts>virtual/contacts.xml</virtualContacts>
</robot>
