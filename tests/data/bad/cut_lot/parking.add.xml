<?xml version="1.0" encoding="UTF-8"?>
<!-- A lot on edge c of cut.net.xml (netconvert from three edges), which no other edge leads to. -->
<additional>
    <parkingArea id="pa_city" lane="b_0" startPos="5.00" endPos="95.00" roadsideCapacity="20"/>
    <parkingArea id="pa_cut" lane="c_0" startPos="5.00" endPos="95.00" roadsideCapacity="30"/>
</additional>
