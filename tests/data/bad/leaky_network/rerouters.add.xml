<?xml version="1.0" encoding="UTF-8"?>
<!-- small's rerouters with two leaks: the City's sends searchers on to both suburbs, suburb1's to the
     City; suburb2's falls back to suburb1, which is allowed. -->
<additional>
    <rerouter id="rr_city" edges="cA0_cA1 cA3_cA2 cB1_cB2 cC0_cB0 cC2_cC1 cD1_cC1">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_cbd_0" visible="true"/>
            <parkingAreaReroute id="pa_s1" visible="true"/>
            <parkingAreaReroute id="pa_s2" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb1" edges="s1ol0a_s1ol0b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s1" visible="true"/>
            <parkingAreaReroute id="pa_cbd_3" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb2" edges="s2ol0a_s2ol0b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s2" visible="true"/>
            <parkingAreaReroute id="pa_s1" visible="true"/>
        </interval>
    </rerouter>
</additional>
