<?xml version="1.0" ?>
<robot type="Hand" DBName="HumanHand">
    <palm>palm.xml</palm>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>2.5e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>0.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <dof type="r">
        <defaultVelocity>1.0</defaultVelocity>
        <maxEffort>5.0e+9</maxEffort>
        <Kp>1.0e+11</Kp>
        <Kd>1.0e+7</Kd>
        <draggerScale>15</draggerScale>
    </dof>
    <chain>
        <transform>
            <translation>88 -27 0</translation>
            <rotation>-6 z</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d0</theta>
            <d>0</d>
            <a>0</a>
            <alpha>90</alpha>
            <minValue>-20</minValue>
            <maxValue>20</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d1</theta>
            <d>0</d>
            <a>45</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d2</theta>
            <d>0</d>
            <a>25</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d3</theta>
            <d>0</d>
            <a>20</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Universal">index1.xml</link>
        <link dynamicJointType="Revolute">index2.xml</link>
        <link dynamicJointType="Revolute">index3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>92 -8 0</translation>
        </transform>
        <joint type="Revolute">
            <theta>d4</theta>
            <d>0</d>
            <a>0</a>
            <alpha>90</alpha>
            <minValue>-10</minValue>
            <maxValue>10</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d5</theta>
            <d>0</d>
            <a>50</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d6</theta>
            <d>0</d>
            <a>30</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d7</theta>
            <d>0</d>
            <a>22</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Universal">mid1.xml</link>
        <link dynamicJointType="Revolute">mid2.xml</link>
        <link dynamicJointType="Revolute">mid3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>88 11 0</translation>
            <rotation>6 z</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d8</theta>
            <d>0</d>
            <a>0</a>
            <alpha>90</alpha>
            <minValue>-20</minValue>
            <maxValue>20</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d9</theta>
            <d>0</d>
            <a>47</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d10</theta>
            <d>0</d>
            <a>28</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d11</theta>
            <d>0</d>
            <a>21</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Universal">ring1.xml</link>
        <link dynamicJointType="Revolute">ring2.xml</link>
        <link dynamicJointType="Revolute">ring3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>80 29 0</translation>
            <rotation>12 z</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d12</theta>
            <d>0</d>
            <a>0</a>
            <alpha>90</alpha>
            <minValue>-30</minValue>
            <maxValue>30</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d13</theta>
            <d>0</d>
            <a>37</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d14</theta>
            <d>0</d>
            <a>21</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d15</theta>
            <d>0</d>
            <a>18</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Universal">pinky1.xml</link>
        <link dynamicJointType="Revolute">pinky2.xml</link>
        <link dynamicJointType="Revolute">pinky3.xml</link>
    </chain>
    <chain>
        <transform>
            <translation>22 -26 -2</translation>
            <rotation>-45 z</rotation>
            <rotation>-16.23 y</rotation>
        </transform>
        <joint type="Revolute">
            <theta>d16</theta>
            <d>0</d>
            <a>0</a>
            <alpha>90</alpha>
            <minValue>-20</minValue>
            <maxValue>50</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d17</theta>
            <d>0</d>
            <a>46</a>
            <alpha>-117</alpha>
            <minValue>-20</minValue>
            <maxValue>60</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d18</theta>
            <d>0</d>
            <a>32</a>
            <alpha>0</alpha>
            <minValue>-10</minValue>
            <maxValue>80</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <joint type="Revolute">
            <theta>d19</theta>
            <d>0</d>
            <a>27</a>
            <alpha>0</alpha>
            <minValue>-15</minValue>
            <maxValue>90</maxValue>
            <viscousFriction>5.0e+7</viscousFriction>
        </joint>
        <link dynamicJointType="Universal">thumb1.xml</link>
        <link dynamicJointType="Revolute">thumb2.xml</link>
        <link dynamicJointType="Revolute">thumb3.xml</link>
    </chain>
    <approachDirection>
        <referenceLocation>40.5 -0.5 13</referenceLocation>
        <direction>0 0 1</direction>
    </approachDirection>
    <eigenGrasps>eigen/human_eigen.xml</eigenGrasps>
    <virtualContacts>virtual/contacts.xml</virtualContacts>
</robot>
