<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <rerouter id="rr_city" edges="cA0_cA1 cA1_cA2 cA2_cA3 cA4_cA3 cA5_cA4 cB0_cC0 cB1_cB2 cB2_cB1 cB3_cB4 cB4_cB3 cB5_cB4 cC0_cD0 cC2_cB2 cC4_cB4 cC5_cB5 cD0_cE0 cD1_cD2 cD2_cE2 cD4_cD5 cD5_cE5 cE1_cD1 cE1_cF1 cE2_cE3 cE3_cE4 cE4_cE5 cE5_cF5 cF1_cE1 cF2_cE2 cF3_cF2 cF4_cF3">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_cbd_0" visible="true"/>
            <parkingAreaReroute id="pa_cbd_1" visible="true"/>
            <parkingAreaReroute id="pa_cbd_2" visible="true"/>
            <parkingAreaReroute id="pa_cbd_3" visible="true"/>
            <parkingAreaReroute id="pa_cbd_4" visible="true"/>
            <parkingAreaReroute id="pa_cbd_5" visible="true"/>
            <parkingAreaReroute id="pa_cbd_6" visible="true"/>
            <parkingAreaReroute id="pa_cbd_7" visible="true"/>
            <parkingAreaReroute id="pa_cbd_8" visible="true"/>
            <parkingAreaReroute id="pa_cbd_9" visible="true"/>
            <parkingAreaReroute id="pa_cbd_10" visible="true"/>
            <parkingAreaReroute id="pa_cbd_11" visible="true"/>
            <parkingAreaReroute id="pa_cbd_12" visible="true"/>
            <parkingAreaReroute id="pa_cbd_13" visible="true"/>
            <parkingAreaReroute id="pa_cbd_14" visible="true"/>
            <parkingAreaReroute id="pa_cbd_15" visible="true"/>
            <parkingAreaReroute id="pa_cbd_16" visible="true"/>
            <parkingAreaReroute id="pa_cbd_17" visible="true"/>
            <parkingAreaReroute id="pa_cbd_18" visible="true"/>
            <parkingAreaReroute id="pa_cbd_19" visible="true"/>
            <parkingAreaReroute id="pa_cbd_20" visible="true"/>
            <parkingAreaReroute id="pa_cbd_21" visible="true"/>
            <parkingAreaReroute id="pa_cbd_22" visible="true"/>
            <parkingAreaReroute id="pa_cbd_23" visible="true"/>
            <parkingAreaReroute id="pa_cbd_24" visible="true"/>
            <parkingAreaReroute id="pa_cbd_25" visible="true"/>
            <parkingAreaReroute id="pa_cbd_26" visible="true"/>
            <parkingAreaReroute id="pa_cbd_27" visible="true"/>
            <parkingAreaReroute id="pa_cbd_28" visible="true"/>
            <parkingAreaReroute id="pa_cbd_29" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb1" edges="s1ol0a_s1ol0b s1ol1a_s1ol1b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s1_0" visible="true"/>
            <parkingAreaReroute id="pa_s1_1" visible="true"/>
            <parkingAreaReroute id="pa_s2_0" visible="true"/>
            <parkingAreaReroute id="pa_s2_1" visible="true"/>
            <parkingAreaReroute id="pa_s3_0" visible="true"/>
            <parkingAreaReroute id="pa_s3_1" visible="true"/>
            <parkingAreaReroute id="pa_s4_0" visible="true"/>
            <parkingAreaReroute id="pa_s4_1" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb2" edges="s2ol0a_s2ol0b s2ol1a_s2ol1b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s2_0" visible="true"/>
            <parkingAreaReroute id="pa_s2_1" visible="true"/>
            <parkingAreaReroute id="pa_s1_0" visible="true"/>
            <parkingAreaReroute id="pa_s1_1" visible="true"/>
            <parkingAreaReroute id="pa_s3_0" visible="true"/>
            <parkingAreaReroute id="pa_s3_1" visible="true"/>
            <parkingAreaReroute id="pa_s4_0" visible="true"/>
            <parkingAreaReroute id="pa_s4_1" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb3" edges="s3ol0a_s3ol0b s3ol1a_s3ol1b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s3_0" visible="true"/>
            <parkingAreaReroute id="pa_s3_1" visible="true"/>
            <parkingAreaReroute id="pa_s1_0" visible="true"/>
            <parkingAreaReroute id="pa_s1_1" visible="true"/>
            <parkingAreaReroute id="pa_s2_0" visible="true"/>
            <parkingAreaReroute id="pa_s2_1" visible="true"/>
            <parkingAreaReroute id="pa_s4_0" visible="true"/>
            <parkingAreaReroute id="pa_s4_1" visible="true"/>
        </interval>
    </rerouter>
    <rerouter id="rr_suburb4" edges="s4ol0a_s4ol0b s4ol1a_s4ol1b">
        <interval begin="0" end="1000000">
            <parkingAreaReroute id="pa_s4_0" visible="true"/>
            <parkingAreaReroute id="pa_s4_1" visible="true"/>
            <parkingAreaReroute id="pa_s1_0" visible="true"/>
            <parkingAreaReroute id="pa_s1_1" visible="true"/>
            <parkingAreaReroute id="pa_s2_0" visible="true"/>
            <parkingAreaReroute id="pa_s2_1" visible="true"/>
            <parkingAreaReroute id="pa_s3_0" visible="true"/>
            <parkingAreaReroute id="pa_s3_1" visible="true"/>
        </interval>
    </rerouter>
</additional>
