<?xml version="1.0" ?>
<EigenGrasps dimensions="4">
    <EG>
        <EigenValue value="0.6"/>
        <DimVals d0="1"/>
    </EG>
    <EG>
        <EigenValue value="0.4"/>
        <DimVals d1="0.57735" d2="0.57735" d3="0.57735"/>
    </EG>
    <ORIGIN>
        <EigenValue value="0.0"/>
        <DimVals d0="1.047198" d1="0.8" d2="0.8" d3="0.8"/>
    </ORIGIN>
</EigenGrasps>
