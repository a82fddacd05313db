<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 09:38:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="n.nod.xml"/>
        <edge-files value="n.edg.xml"/>
    </input>

    <output>
        <output-file value="cut.net.xml"/>
    </output>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,300.00" origBoundary="0.00,0.00,400.00,300.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="13.89" length="0.10" shape="200.00,-1.60 200.00,-1.60"/>
    </edge>

    <edge id="a" from="n0" to="n1" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="b" from="n1" to="n2" priority="-1">
        <lane id="b_0" index="0" speed="13.89" length="200.00" shape="200.00,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="c" from="n3" to="n4" priority="-1">
        <lane id="c_0" index="0" speed="13.89" length="200.00" shape="0.00,298.40 200.00,298.40"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="n1" type="priority" x="200.00" y="0.00" incLanes="a_0" intLanes=":n1_0_0" shape="200.00,0.00 200.00,-3.20 200.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="400.00" y="0.00" incLanes="b_0" intLanes="" shape="400.00,-3.20 400.00,0.00"/>
    <junction id="n3" type="dead_end" x="0.00" y="300.00" incLanes="" intLanes="" shape="0.00,300.00 0.00,296.80"/>
    <junction id="n4" type="dead_end" x="200.00" y="300.00" incLanes="c_0" intLanes="" shape="200.00,296.80 200.00,300.00"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>

    <connection from=":n1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
