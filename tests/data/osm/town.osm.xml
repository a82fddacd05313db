<?xml version="1.0" encoding="UTF-8"?>
<!-- A synthetic town for tests (made up, not OpenStreetMap data):
     a primary road W-E, three cross streets, two rings, spurs N and S, four amenity=parking lots,
     a bus line along the primary road (one route relation per direction, three stop positions). -->
<osm version="0.6" generator="ergopark tests">
  <node id="1" lat="48.0000000" lon="11.0000000" version="1"/>
  <node id="2" lat="48.0000000" lon="11.0050000" version="1"/>
  <node id="3" lat="48.0000000" lon="11.0100000" version="1"/>
  <node id="4" lat="48.0000000" lon="11.0150000" version="1"/>
  <node id="5" lat="48.0000000" lon="11.0200000" version="1"/>
  <node id="6" lat="48.0000000" lon="11.0250000" version="1"/>
  <node id="7" lat="48.0000000" lon="11.0300000" version="1"/>
  <node id="8" lat="48.0000000" lon="11.0350000" version="1"/>
  <node id="9" lat="48.0000000" lon="11.0400000" version="1"/>
  <node id="13" lat="48.0040000" lon="11.0100000" version="1"/>
  <node id="23" lat="47.9960000" lon="11.0100000" version="1"/>
  <node id="15" lat="48.0040000" lon="11.0200000" version="1"/>
  <node id="25" lat="47.9960000" lon="11.0200000" version="1"/>
  <node id="17" lat="48.0040000" lon="11.0300000" version="1"/>
  <node id="27" lat="47.9960000" lon="11.0300000" version="1"/>
  <node id="31" lat="48.0100000" lon="11.0200000" version="1"/>
  <node id="32" lat="47.9900000" lon="11.0200000" version="1"/>
  <node id="1010" lat="48.0010000" lon="11.0195000" version="1"/>
  <node id="1011" lat="48.0010000" lon="11.0205000" version="1"/>
  <node id="1012" lat="48.0015000" lon="11.0205000" version="1"/>
  <node id="1013" lat="48.0015000" lon="11.0195000" version="1"/>
  <node id="1020" lat="47.9985000" lon="11.0040000" version="1"/>
  <node id="1021" lat="47.9985000" lon="11.0060000" version="1"/>
  <node id="1022" lat="47.9990000" lon="11.0060000" version="1"/>
  <node id="1023" lat="47.9990000" lon="11.0040000" version="1"/>
  <node id="1030" lat="47.9985000" lon="11.0340000" version="1"/>
  <node id="1031" lat="47.9985000" lon="11.0360000" version="1"/>
  <node id="1032" lat="47.9990000" lon="11.0360000" version="1"/>
  <node id="1033" lat="47.9990000" lon="11.0340000" version="1"/>
  <node id="41" lat="48.0000000" lon="11.0060000" version="1">
    <tag k="public_transport" v="stop_position"/>
    <tag k="bus" v="yes"/>
    <tag k="name" v="P+R West"/>
  </node>
  <node id="42" lat="48.0000000" lon="11.0215000" version="1">
    <tag k="public_transport" v="stop_position"/>
    <tag k="bus" v="yes"/>
    <tag k="name" v="Markt"/>
  </node>
  <node id="43" lat="48.0000000" lon="11.0340000" version="1">
    <tag k="public_transport" v="stop_position"/>
    <tag k="bus" v="yes"/>
    <tag k="name" v="P+R Ost"/>
  </node>
  <node id="301" lat="48.0008000" lon="11.0250000" version="1">
    <tag k="amenity" v="parking"/>
    <tag k="capacity" v="15"/>
    <tag k="name" v="Am Rathaus"/>
  </node>
  <way id="100" version="1">
    <nd ref="1"/>
    <nd ref="2"/>
    <nd ref="41"/>
    <nd ref="3"/>
    <nd ref="4"/>
    <nd ref="5"/>
    <tag k="highway" v="primary"/>
    <tag k="name" v="Hauptstrasse"/>
  </way>
  <way id="106" version="1">
    <nd ref="5"/>
    <nd ref="42"/>
    <nd ref="6"/>
    <nd ref="7"/>
    <nd ref="43"/>
    <nd ref="8"/>
    <nd ref="9"/>
    <tag k="highway" v="primary"/>
    <tag k="name" v="Hauptstrasse"/>
  </way>
  <way id="103" version="1">
    <nd ref="23"/>
    <nd ref="3"/>
    <nd ref="13"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Querstrasse 3"/>
  </way>
  <way id="105" version="1">
    <nd ref="25"/>
    <nd ref="5"/>
    <nd ref="15"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Querstrasse 5"/>
  </way>
  <way id="107" version="1">
    <nd ref="27"/>
    <nd ref="7"/>
    <nd ref="17"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Querstrasse 7"/>
  </way>
  <way id="110" version="1">
    <nd ref="13"/>
    <nd ref="15"/>
    <nd ref="17"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Nordring"/>
  </way>
  <way id="120" version="1">
    <nd ref="23"/>
    <nd ref="25"/>
    <nd ref="27"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Suedring"/>
  </way>
  <way id="131" version="1">
    <nd ref="15"/>
    <nd ref="31"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Nordweg"/>
  </way>
  <way id="132" version="1">
    <nd ref="25"/>
    <nd ref="32"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Suedweg"/>
  </way>
  <way id="201" version="1">
    <nd ref="1010"/>
    <nd ref="1011"/>
    <nd ref="1012"/>
    <nd ref="1013"/>
    <nd ref="1010"/>
    <tag k="amenity" v="parking"/>
    <tag k="capacity" v="40"/>
    <tag k="name" v="Marktplatz"/>
  </way>
  <way id="202" version="1">
    <nd ref="1020"/>
    <nd ref="1021"/>
    <nd ref="1022"/>
    <nd ref="1023"/>
    <nd ref="1020"/>
    <tag k="amenity" v="parking"/>
    <tag k="name" v="P+R West"/>
  </way>
  <way id="203" version="1">
    <nd ref="1030"/>
    <nd ref="1031"/>
    <nd ref="1032"/>
    <nd ref="1033"/>
    <nd ref="1030"/>
    <tag k="amenity" v="parking"/>
    <tag k="capacity" v="120"/>
    <tag k="name" v="P+R Ost"/>
  </way>
  <relation id="501" version="1">
    <member type="node" ref="41" role="stop"/>
    <member type="node" ref="42" role="stop"/>
    <member type="node" ref="43" role="stop"/>
    <member type="way" ref="100" role=""/>
    <member type="way" ref="106" role=""/>
    <tag k="type" v="route"/>
    <tag k="route" v="bus"/>
    <tag k="ref" v="1"/>
    <tag k="name" v="Bus 1: West =&gt; Ost"/>
    <tag k="public_transport:version" v="2"/>
  </relation>
  <relation id="502" version="1">
    <member type="node" ref="43" role="stop"/>
    <member type="node" ref="42" role="stop"/>
    <member type="node" ref="41" role="stop"/>
    <member type="way" ref="106" role=""/>
    <member type="way" ref="100" role=""/>
    <tag k="type" v="route"/>
    <tag k="route" v="bus"/>
    <tag k="ref" v="1"/>
    <tag k="name" v="Bus 1: Ost =&gt; West"/>
    <tag k="public_transport:version" v="2"/>
  </relation>
</osm>
