<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="pa_cbd_0" lane="cA0_cA1_0" startPos="10.00" endPos="173.20" roadsideCapacity="25"/>
    <parkingArea id="pa_cbd_1" lane="cA3_cA2_0" startPos="10.00" endPos="173.20" roadsideCapacity="25"/>
    <parkingArea id="pa_cbd_2" lane="cB1_cB2_0" startPos="10.00" endPos="169.20" roadsideCapacity="25"/>
    <parkingArea id="pa_cbd_3" lane="cC0_cB0_0" startPos="10.00" endPos="169.20" roadsideCapacity="25"/>
    <parkingArea id="pa_cbd_4" lane="cC2_cC1_0" startPos="10.00" endPos="169.20" roadsideCapacity="25"/>
    <parkingArea id="pa_cbd_5" lane="cD1_cC1_0" startPos="10.00" endPos="169.20" roadsideCapacity="25"/>
    <parkingArea id="pa_s1" lane="s1ol0a_s1ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="250"/>
    <parkingArea id="pa_s2" lane="s2ol0a_s2ol0b_0" startPos="5.00" endPos="495.00" roadsideCapacity="250"/>
    <chargingStation id="cs_s1" lane="s1ol0a_s1ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <chargingStation id="cs_s2" lane="s2ol0a_s2ol0b_0" startPos="5.00" endPos="495.00" power="22000" efficiency="0.95" chargeDelay="0"/>
    <busStop id="bs_cbd_eb" lane="cB1_cC1_0" startPos="139.20" endPos="164.20" lines="L12"/>
    <busStop id="bs_cbd_wb" lane="cC2_cB2_0" startPos="139.20" endPos="164.20" lines="L21"/>
    <busStop id="bs_s1_in" lane="s1i_hwm_0" startPos="10.00" endPos="35.00" lines="L12"/>
    <busStop id="bs_s1_out" lane="hwm_s1i_0" startPos="948.68" endPos="973.68" lines="L21"/>
    <busStop id="bs_s2_in" lane="s2i_hem_0" startPos="10.00" endPos="35.00" lines="L21"/>
    <busStop id="bs_s2_out" lane="hem_s2i_0" startPos="948.68" endPos="973.68" lines="L12"/>
</additional>
