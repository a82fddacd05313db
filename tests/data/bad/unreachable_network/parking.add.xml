<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="pa_city" lane="b_0" startPos="5.00" endPos="95.00" roadsideCapacity="20"/>
    <parkingArea id="pa_suburb" lane="b_0" startPos="5.00" endPos="95.00" roadsideCapacity="30"/>
</additional>
