<?xml version="1.0" encoding="UTF-8"?>
<!-- Only what `check` reads of a net (edges, lanes, connections), not one SUMO could load: cars reach the
     parking edge b from a; c leads nowhere; d is a footpath into b (its lane forbids cars). -->
<net>
    <edge id="a" from="n0" to="n1"><lane id="a_0" index="0" speed="13.89" length="100.00"/></edge>
    <edge id="b" from="n1" to="n2"><lane id="b_0" index="0" speed="13.89" length="100.00"/></edge>
    <edge id="c" from="n3" to="n4"><lane id="c_0" index="0" speed="13.89" length="100.00"/></edge>
    <edge id="d" from="n5" to="n1"><lane id="d_0" index="0" allow="pedestrian" speed="1.39" length="100.00"/></edge>
    <connection from="a" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
