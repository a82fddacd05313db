<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="pa_cbd_0" lane="cA0_cA1_0" startPos="10.00" endPos="173.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_1" lane="cA1_cA2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_2" lane="cA2_cA3_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_3" lane="cA4_cA3_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_4" lane="cA5_cA4_0" startPos="10.00" endPos="173.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_5" lane="cB0_cC0_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_6" lane="cB1_cB2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_7" lane="cB2_cB1_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_8" lane="cB3_cB4_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_9" lane="cB4_cB3_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_10" lane="cB5_cB4_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_11" lane="cC0_cD0_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_12" lane="cC2_cB2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_13" lane="cC4_cB4_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_14" lane="cC5_cB5_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_15" lane="cD0_cE0_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_16" lane="cD1_cD2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_17" lane="cD2_cE2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_18" lane="cD4_cD5_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_19" lane="cD5_cE5_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_20" lane="cE1_cD1_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_21" lane="cE1_cF1_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_22" lane="cE2_cE3_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_23" lane="cE3_cE4_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_24" lane="cE4_cE5_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_25" lane="cE5_cF5_0" startPos="10.00" endPos="173.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_26" lane="cF1_cE1_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_27" lane="cF2_cE2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_28" lane="cF3_cF2_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_cbd_29" lane="cF4_cF3_0" startPos="10.00" endPos="169.20" roadsideCapacity="80"/>
    <parkingArea id="pa_s1_0" lane="s1ol0a_s1ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="400"/>
    <parkingArea id="pa_s1_1" lane="s1ol1a_s1ol1b_0" startPos="5.00" endPos="490.39" roadsideCapacity="400"/>
    <parkingArea id="pa_s2_0" lane="s2ol0a_s2ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="400"/>
    <parkingArea id="pa_s2_1" lane="s2ol1a_s2ol1b_0" startPos="5.00" endPos="490.39" roadsideCapacity="400"/>
    <parkingArea id="pa_s3_0" lane="s3ol0a_s3ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="400"/>
    <parkingArea id="pa_s3_1" lane="s3ol1a_s3ol1b_0" startPos="5.00" endPos="490.39" roadsideCapacity="400"/>
    <parkingArea id="pa_s4_0" lane="s4ol0a_s4ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="400"/>
    <parkingArea id="pa_s4_1" lane="s4ol1a_s4ol1b_0" startPos="5.00" endPos="490.39" roadsideCapacity="400"/>
    <chargingStation id="cs_s1_0" lane="s1ol0a_s1ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s1_1" lane="s1ol1a_s1ol1b_0" startPos="5.00" endPos="490.39" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s2_0" lane="s2ol0a_s2ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s2_1" lane="s2ol1a_s2ol1b_0" startPos="5.00" endPos="490.39" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s3_0" lane="s3ol0a_s3ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s3_1" lane="s3ol1a_s3ol1b_0" startPos="5.00" endPos="490.39" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s4_0" lane="s4ol0a_s4ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s4_1" lane="s4ol1a_s4ol1b_0" startPos="5.00" endPos="490.39" power="22000" efficiency="0.95" chargeDelay="0"/>
    <busStop id="bs_cbd_eb" lane="cC2_cD2_0" startPos="139.20" endPos="164.20" lines="L12"/>
    <busStop id="bs_cbd_nb" lane="cC2_cC3_0" startPos="139.20" endPos="164.20" lines="L43"/>
    <busStop id="bs_cbd_sb" lane="cD3_cD2_0" startPos="139.20" endPos="164.20" lines="L34"/>
    <busStop id="bs_cbd_wb" lane="cD3_cC3_0" startPos="139.20" endPos="164.20" lines="L21"/>
    <busStop id="bs_s1_in" lane="s1i_h1m_0" startPos="10.00" endPos="35.00" lines="L12"/>
    <busStop id="bs_s1_out" lane="h1m_s1i_0" startPos="1147.56" endPos="1172.56" lines="L21"/>
    <busStop id="bs_s2_in" lane="s2i_h2m_0" startPos="10.00" endPos="35.00" lines="L21"/>
    <busStop id="bs_s2_out" lane="h2m_s2i_0" startPos="1147.56" endPos="1172.56" lines="L12"/>
    <busStop id="bs_s3_in" lane="s3i_h3m_0" startPos="10.00" endPos="35.00" lines="L34"/>
    <busStop id="bs_s3_out" lane="h3m_s3i_0" startPos="1147.56" endPos="1172.56" lines="L43"/>
    <busStop id="bs_s4_in" lane="s4i_h4m_0" startPos="10.00" endPos="35.00" lines="L43"/>
    <busStop id="bs_s4_out" lane="h4m_s4i_0" startPos="1147.56" endPos="1172.56" lines="L34"/>
</additional>
