<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <flow id="bus_L12" type="bus" line="L12" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="hwf_s1o s1o_s1i s1i_hwm hwm_rw rw_cA1 cA1_cB1 cB1_cC1 cC1_cC2 cC2_cD2 cD2_re re_hem hem_s2i s2i_s2o s2o_hef"/>
        <stop busStop="bs_s1_in" duration="20" until="149"/>
        <stop busStop="bs_cbd_eb" duration="20" until="358"/>
        <stop busStop="bs_s2_out" duration="20" until="573"/>
    </flow>
    <flow id="bus_L21" type="bus" line="L21" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="hef_s2o s2o_s2i s2i_hem hem_re re_cD2 cD2_cC2 cC2_cB2 cB2_cA2 cA2_cA1 cA1_rw rw_hwm hwm_s1i s1i_s1o s1o_hwf"/>
        <stop busStop="bs_s2_in" duration="20" until="149"/>
        <stop busStop="bs_cbd_wb" duration="20" until="358"/>
        <stop busStop="bs_s1_out" duration="20" until="573"/>
    </flow>
</routes>
