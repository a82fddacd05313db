<?xml version="1.0"?>
<osm version="0.6">
<node id="1" lat="50" lon="9"/>
<way id="2"><nd ref="1"/><nd ref="3"/><tag k="highway" v="primary"/></way>
</osmm>
