<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <flow id="bus_L12" type="bus" line="L12" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="h1f_s1o s1o_s1i s1i_h1m h1m_rW2 rW2_cA2 cA2_cB2 cB2_cC2 cC2_cD2 cD2_cD3 cD3_cE3 cE3_cF3 cF3_rE3 rE3_h2m h2m_s2i s2i_s2o s2o_h2f"/>
        <stop busStop="bs_s1_in" duration="20" until="148"/>
        <stop busStop="bs_cbd_eb" duration="20" until="437"/>
        <stop busStop="bs_s2_out" duration="20" until="732"/>
    </flow>
    <flow id="bus_L21" type="bus" line="L21" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="h2f_s2o s2o_s2i s2i_h2m h2m_rE3 rE3_cF3 cF3_cE3 cE3_cD3 cD3_cC3 cC3_cB3 cB3_cA3 cA3_cA2 cA2_rW2 rW2_h1m h1m_s1i s1i_s1o s1o_h1f"/>
        <stop busStop="bs_s2_in" duration="20" until="148"/>
        <stop busStop="bs_cbd_wb" duration="20" until="437"/>
        <stop busStop="bs_s1_out" duration="20" until="732"/>
    </flow>
    <flow id="bus_L34" type="bus" line="L34" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="h3f_s3o s3o_s3i s3i_h3m h3m_rN3 rN3_cD5 cD5_cD4 cD4_cD3 cD3_cD2 cD2_cC2 cC2_cC1 cC1_cC0 cC0_rS2 rS2_h4m h4m_s4i s4i_s4o s4o_h4f"/>
        <stop busStop="bs_s3_in" duration="20" until="148"/>
        <stop busStop="bs_cbd_sb" duration="20" until="437"/>
        <stop busStop="bs_s4_out" duration="20" until="732"/>
    </flow>
    <flow id="bus_L43" type="bus" line="L43" begin="0" end="86400" period="600" departLane="best" departSpeed="max">
        <route edges="h4f_s4o s4o_s4i s4i_h4m h4m_rS2 rS2_cC0 cC0_cC1 cC1_cC2 cC2_cC3 cC3_cC4 cC4_cC5 cC5_cD5 cD5_rN3 rN3_h3m h3m_s3i s3i_s3o s3o_h3f"/>
        <stop busStop="bs_s4_in" duration="20" until="148"/>
        <stop busStop="bs_cbd_nb" duration="20" until="437"/>
        <stop busStop="bs_s3_out" duration="20" until="732"/>
    </flow>
</routes>
