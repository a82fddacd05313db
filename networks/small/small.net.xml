<?xml version="1.0" encoding="UTF-8"?>

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-5500.00,-1900.00,6100.00,2500.00" origBoundary="-5500.00,-1900.00,6100.00,2500.00" projParameter="!"/>

    <type id="arterial" priority="9" numLanes="2" speed="22.22"/>
    <type id="cbd" priority="6" numLanes="2" speed="13.89"/>
    <type id="lot" priority="2" numLanes="1" speed="8.33"/>
    <type id="residential" priority="3" numLanes="1" speed="13.89"/>
    <type id="ring" priority="8" numLanes="2" speed="16.67"/>

    <edge id=":cA0_0" function="internal">
        <lane id=":cA0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":cA0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":cA0_2" function="internal">
        <lane id=":cA0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":cA0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":cA1_0" function="internal">
        <lane id=":cA1_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,210.40 -5.15,207.95 -6.20,206.20 -7.95,205.15 -10.40,204.80"/>
    </edge>
    <edge id=":cA1_1" function="internal">
        <lane id=":cA1_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,210.40 -4.80,189.60"/>
        <lane id=":cA1_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":cA1_3" function="internal">
        <lane id=":cA1_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,210.40 -0.89,205.44"/>
    </edge>
    <edge id=":cA1_4" function="internal">
        <lane id=":cA1_4_0" index="0" speed="3.65" length="1.44" shape="-1.60,210.40 -0.80,209.20"/>
    </edge>
    <edge id=":cA1_20" function="internal">
        <lane id=":cA1_20_0" index="0" speed="9.26" length="14.34" shape="-0.89,205.44 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":cA1_21" function="internal">
        <lane id=":cA1_21_0" index="0" speed="3.65" length="3.23" shape="-0.80,209.20 0.00,208.80 0.80,209.20 1.60,210.40"/>
    </edge>
    <edge id=":cA1_5" function="internal">
        <lane id=":cA1_5_0" index="0" speed="6.51" length="9.03" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
    </edge>
    <edge id=":cA1_6" function="internal">
        <lane id=":cA1_6_0" index="0" speed="13.89" length="20.80" shape="10.40,204.80 -10.40,204.80"/>
        <lane id=":cA1_6_1" index="1" speed="13.89" length="20.80" shape="10.40,201.60 -10.40,201.60"/>
    </edge>
    <edge id=":cA1_8" function="internal">
        <lane id=":cA1_8_0" index="0" speed="9.26" length="5.01" shape="10.40,201.60 5.44,200.89"/>
    </edge>
    <edge id=":cA1_9" function="internal">
        <lane id=":cA1_9_0" index="0" speed="3.65" length="1.44" shape="10.40,201.60 9.20,200.80"/>
    </edge>
    <edge id=":cA1_22" function="internal">
        <lane id=":cA1_22_0" index="0" speed="9.26" length="14.34" shape="5.44,200.89 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":cA1_23" function="internal">
        <lane id=":cA1_23_0" index="0" speed="3.65" length="3.23" shape="9.20,200.80 8.80,200.00 9.20,199.20 10.40,198.40"/>
    </edge>
    <edge id=":cA1_10" function="internal">
        <lane id=":cA1_10_0" index="0" speed="6.51" length="9.03" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":cA1_11" function="internal">
        <lane id=":cA1_11_0" index="0" speed="13.89" length="20.80" shape="4.80,189.60 4.80,210.40"/>
        <lane id=":cA1_11_1" index="1" speed="13.89" length="20.80" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":cA1_13" function="internal">
        <lane id=":cA1_13_0" index="0" speed="9.26" length="5.01" shape="1.60,189.60 0.89,194.56"/>
    </edge>
    <edge id=":cA1_14" function="internal">
        <lane id=":cA1_14_0" index="0" speed="3.65" length="1.44" shape="1.60,189.60 0.80,190.80"/>
    </edge>
    <edge id=":cA1_24" function="internal">
        <lane id=":cA1_24_0" index="0" speed="9.26" length="14.34" shape="0.89,194.56 0.85,194.85 -1.40,198.60 -5.15,200.85 -10.40,201.60"/>
    </edge>
    <edge id=":cA1_25" function="internal">
        <lane id=":cA1_25_0" index="0" speed="3.65" length="3.23" shape="0.80,190.80 0.00,191.20 -0.80,190.80 -1.60,189.60"/>
    </edge>
    <edge id=":cA1_15" function="internal">
        <lane id=":cA1_15_0" index="0" speed="6.51" length="9.03" shape="-10.40,195.20 -7.95,194.85 -6.20,193.80 -5.15,192.05 -4.80,189.60"/>
    </edge>
    <edge id=":cA1_16" function="internal">
        <lane id=":cA1_16_0" index="0" speed="13.89" length="20.80" shape="-10.40,195.20 10.40,195.20"/>
        <lane id=":cA1_16_1" index="1" speed="13.89" length="20.80" shape="-10.40,198.40 10.40,198.40"/>
    </edge>
    <edge id=":cA1_18" function="internal">
        <lane id=":cA1_18_0" index="0" speed="9.26" length="5.01" shape="-10.40,198.40 -5.44,199.11"/>
    </edge>
    <edge id=":cA1_19" function="internal">
        <lane id=":cA1_19_0" index="0" speed="3.65" length="1.44" shape="-10.40,198.40 -9.20,199.20"/>
    </edge>
    <edge id=":cA1_26" function="internal">
        <lane id=":cA1_26_0" index="0" speed="9.26" length="14.34" shape="-5.44,199.11 -5.15,199.15 -1.40,201.40 0.85,205.15 1.60,210.40"/>
    </edge>
    <edge id=":cA1_27" function="internal">
        <lane id=":cA1_27_0" index="0" speed="3.65" length="3.23" shape="-9.20,199.20 -8.80,200.00 -9.20,200.80 -10.40,201.60"/>
    </edge>
    <edge id=":cA2_0" function="internal">
        <lane id=":cA2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":cA2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":cA2_2" function="internal">
        <lane id=":cA2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":cA2_3" function="internal">
        <lane id=":cA2_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,410.40 -0.80,409.20"/>
    </edge>
    <edge id=":cA2_12" function="internal">
        <lane id=":cA2_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":cA2_13" function="internal">
        <lane id=":cA2_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,409.20 0.00,408.80 0.80,409.20 1.60,410.40"/>
    </edge>
    <edge id=":cA2_4" function="internal">
        <lane id=":cA2_4_0" index="0" speed="6.51" length="9.03" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
        <lane id=":cA2_4_1" index="1" speed="8.00" length="14.19" shape="10.40,401.60 6.55,402.15 3.80,403.80 2.15,406.55 1.60,410.40"/>
    </edge>
    <edge id=":cA2_6" function="internal">
        <lane id=":cA2_6_0" index="0" speed="9.26" length="19.35" shape="10.40,401.60 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":cA2_7" function="internal">
        <lane id=":cA2_7_0" index="0" speed="3.65" length="2.34" shape="10.40,401.60 9.20,400.80 8.80,400.00"/>
    </edge>
    <edge id=":cA2_14" function="internal">
        <lane id=":cA2_14_0" index="0" speed="3.65" length="2.34" shape="8.80,400.00 9.20,399.20 10.40,398.40"/>
    </edge>
    <edge id=":cA2_8" function="internal">
        <lane id=":cA2_8_0" index="0" speed="6.51" length="9.03" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":cA2_9" function="internal">
        <lane id=":cA2_9_0" index="0" speed="13.89" length="20.80" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":cA2_9_1" index="1" speed="13.89" length="20.80" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":cA2_11" function="internal">
        <lane id=":cA2_11_0" index="0" speed="3.65" length="1.44" shape="1.60,389.60 0.80,390.80"/>
    </edge>
    <edge id=":cA2_15" function="internal">
        <lane id=":cA2_15_0" index="0" speed="3.65" length="3.23" shape="0.80,390.80 0.00,391.20 -0.80,390.80 -1.60,389.60"/>
    </edge>
    <edge id=":cA3_0" function="internal">
        <lane id=":cA3_0_0" index="0" speed="8.96" length="18.06" shape="6.40,604.80 1.50,604.10 -2.00,602.00 -4.10,598.50 -4.80,593.60"/>
        <lane id=":cA3_0_1" index="1" speed="7.66" length="12.90" shape="6.40,601.60 2.90,601.10 0.40,599.60 -1.10,597.10 -1.60,593.60"/>
    </edge>
    <edge id=":cA3_2" function="internal">
        <lane id=":cA3_2_0" index="0" speed="3.90" length="2.58" shape="4.80,593.60 4.90,594.30 5.20,594.80 5.70,595.10 6.40,595.20"/>
        <lane id=":cA3_2_1" index="1" speed="6.08" length="7.74" shape="1.60,593.60 1.90,595.70 2.80,597.20 4.30,598.10 6.40,598.40"/>
    </edge>
    <edge id=":cB0_0" function="internal">
        <lane id=":cB0_0_0" index="0" speed="6.51" length="9.03" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
    </edge>
    <edge id=":cB0_1" function="internal">
        <lane id=":cB0_1_0" index="0" speed="13.89" length="20.80" shape="195.20,10.40 195.20,-10.40"/>
        <lane id=":cB0_1_1" index="1" speed="13.89" length="20.80" shape="198.40,10.40 198.40,-10.40"/>
    </edge>
    <edge id=":cB0_3" function="internal">
        <lane id=":cB0_3_0" index="0" speed="9.26" length="5.01" shape="198.40,10.40 199.11,5.44"/>
    </edge>
    <edge id=":cB0_4" function="internal">
        <lane id=":cB0_4_0" index="0" speed="3.65" length="1.44" shape="198.40,10.40 199.20,9.20"/>
    </edge>
    <edge id=":cB0_20" function="internal">
        <lane id=":cB0_20_0" index="0" speed="9.26" length="14.34" shape="199.11,5.44 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":cB0_21" function="internal">
        <lane id=":cB0_21_0" index="0" speed="3.65" length="3.23" shape="199.20,9.20 200.00,8.80 200.80,9.20 201.60,10.40"/>
    </edge>
    <edge id=":cB0_5" function="internal">
        <lane id=":cB0_5_0" index="0" speed="6.51" length="9.03" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":cB0_6" function="internal">
        <lane id=":cB0_6_0" index="0" speed="13.89" length="20.80" shape="210.40,4.80 189.60,4.80"/>
        <lane id=":cB0_6_1" index="1" speed="13.89" length="20.80" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":cB0_8" function="internal">
        <lane id=":cB0_8_0" index="0" speed="9.26" length="5.01" shape="210.40,1.60 205.44,0.89"/>
    </edge>
    <edge id=":cB0_9" function="internal">
        <lane id=":cB0_9_0" index="0" speed="3.65" length="1.44" shape="210.40,1.60 209.20,0.80"/>
    </edge>
    <edge id=":cB0_22" function="internal">
        <lane id=":cB0_22_0" index="0" speed="9.26" length="14.34" shape="205.44,0.89 205.15,0.85 201.40,-1.40 199.15,-5.15 198.40,-10.40"/>
    </edge>
    <edge id=":cB0_23" function="internal">
        <lane id=":cB0_23_0" index="0" speed="3.65" length="3.23" shape="209.20,0.80 208.80,0.00 209.20,-0.80 210.40,-1.60"/>
    </edge>
    <edge id=":cB0_10" function="internal">
        <lane id=":cB0_10_0" index="0" speed="6.51" length="9.03" shape="204.80,-10.40 205.15,-7.95 206.20,-6.20 207.95,-5.15 210.40,-4.80"/>
    </edge>
    <edge id=":cB0_11" function="internal">
        <lane id=":cB0_11_0" index="0" speed="13.89" length="20.80" shape="204.80,-10.40 204.80,10.40"/>
        <lane id=":cB0_11_1" index="1" speed="13.89" length="20.80" shape="201.60,-10.40 201.60,10.40"/>
    </edge>
    <edge id=":cB0_13" function="internal">
        <lane id=":cB0_13_0" index="0" speed="9.26" length="5.01" shape="201.60,-10.40 200.89,-5.44"/>
    </edge>
    <edge id=":cB0_14" function="internal">
        <lane id=":cB0_14_0" index="0" speed="3.65" length="1.44" shape="201.60,-10.40 200.80,-9.20"/>
    </edge>
    <edge id=":cB0_24" function="internal">
        <lane id=":cB0_24_0" index="0" speed="9.26" length="14.34" shape="200.89,-5.44 200.85,-5.15 198.60,-1.40 194.85,0.85 189.60,1.60"/>
    </edge>
    <edge id=":cB0_25" function="internal">
        <lane id=":cB0_25_0" index="0" speed="3.65" length="3.23" shape="200.80,-9.20 200.00,-8.80 199.20,-9.20 198.40,-10.40"/>
    </edge>
    <edge id=":cB0_15" function="internal">
        <lane id=":cB0_15_0" index="0" speed="6.51" length="9.03" shape="189.60,-4.80 192.05,-5.15 193.80,-6.20 194.85,-7.95 195.20,-10.40"/>
    </edge>
    <edge id=":cB0_16" function="internal">
        <lane id=":cB0_16_0" index="0" speed="13.89" length="20.80" shape="189.60,-4.80 210.40,-4.80"/>
        <lane id=":cB0_16_1" index="1" speed="13.89" length="20.80" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":cB0_18" function="internal">
        <lane id=":cB0_18_0" index="0" speed="9.26" length="5.01" shape="189.60,-1.60 194.56,-0.89"/>
    </edge>
    <edge id=":cB0_19" function="internal">
        <lane id=":cB0_19_0" index="0" speed="3.65" length="1.44" shape="189.60,-1.60 190.80,-0.80"/>
    </edge>
    <edge id=":cB0_26" function="internal">
        <lane id=":cB0_26_0" index="0" speed="9.26" length="14.34" shape="194.56,-0.89 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":cB0_27" function="internal">
        <lane id=":cB0_27_0" index="0" speed="3.65" length="3.23" shape="190.80,-0.80 191.20,0.00 190.80,0.80 189.60,1.60"/>
    </edge>
    <edge id=":cB1_0" function="internal">
        <lane id=":cB1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":cB1_1" function="internal">
        <lane id=":cB1_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":cB1_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":cB1_3" function="internal">
        <lane id=":cB1_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":cB1_4" function="internal">
        <lane id=":cB1_4_0" index="0" speed="3.65" length="1.44" shape="198.40,210.40 199.20,209.20"/>
    </edge>
    <edge id=":cB1_20" function="internal">
        <lane id=":cB1_20_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":cB1_21" function="internal">
        <lane id=":cB1_21_0" index="0" speed="3.65" length="3.23" shape="199.20,209.20 200.00,208.80 200.80,209.20 201.60,210.40"/>
    </edge>
    <edge id=":cB1_5" function="internal">
        <lane id=":cB1_5_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":cB1_6" function="internal">
        <lane id=":cB1_6_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":cB1_6_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":cB1_8" function="internal">
        <lane id=":cB1_8_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":cB1_9" function="internal">
        <lane id=":cB1_9_0" index="0" speed="3.65" length="1.44" shape="210.40,201.60 209.20,200.80"/>
    </edge>
    <edge id=":cB1_22" function="internal">
        <lane id=":cB1_22_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":cB1_23" function="internal">
        <lane id=":cB1_23_0" index="0" speed="3.65" length="3.23" shape="209.20,200.80 208.80,200.00 209.20,199.20 210.40,198.40"/>
    </edge>
    <edge id=":cB1_10" function="internal">
        <lane id=":cB1_10_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":cB1_11" function="internal">
        <lane id=":cB1_11_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":cB1_11_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":cB1_13" function="internal">
        <lane id=":cB1_13_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":cB1_14" function="internal">
        <lane id=":cB1_14_0" index="0" speed="3.65" length="1.44" shape="201.60,189.60 200.80,190.80"/>
    </edge>
    <edge id=":cB1_24" function="internal">
        <lane id=":cB1_24_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":cB1_25" function="internal">
        <lane id=":cB1_25_0" index="0" speed="3.65" length="3.23" shape="200.80,190.80 200.00,191.20 199.20,190.80 198.40,189.60"/>
    </edge>
    <edge id=":cB1_15" function="internal">
        <lane id=":cB1_15_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":cB1_16" function="internal">
        <lane id=":cB1_16_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":cB1_16_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":cB1_18" function="internal">
        <lane id=":cB1_18_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":cB1_19" function="internal">
        <lane id=":cB1_19_0" index="0" speed="3.65" length="1.44" shape="189.60,198.40 190.80,199.20"/>
    </edge>
    <edge id=":cB1_26" function="internal">
        <lane id=":cB1_26_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":cB1_27" function="internal">
        <lane id=":cB1_27_0" index="0" speed="3.65" length="3.23" shape="190.80,199.20 191.20,200.00 190.80,200.80 189.60,201.60"/>
    </edge>
    <edge id=":cB2_0" function="internal">
        <lane id=":cB2_0_0" index="0" speed="6.51" length="9.03" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":cB2_1" function="internal">
        <lane id=":cB2_1_0" index="0" speed="13.89" length="20.80" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":cB2_1_1" index="1" speed="13.89" length="20.80" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":cB2_3" function="internal">
        <lane id=":cB2_3_0" index="0" speed="9.26" length="5.01" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":cB2_4" function="internal">
        <lane id=":cB2_4_0" index="0" speed="3.65" length="1.44" shape="198.40,410.40 199.20,409.20"/>
    </edge>
    <edge id=":cB2_20" function="internal">
        <lane id=":cB2_20_0" index="0" speed="9.26" length="14.34" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":cB2_21" function="internal">
        <lane id=":cB2_21_0" index="0" speed="3.65" length="3.23" shape="199.20,409.20 200.00,408.80 200.80,409.20 201.60,410.40"/>
    </edge>
    <edge id=":cB2_5" function="internal">
        <lane id=":cB2_5_0" index="0" speed="6.51" length="9.03" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":cB2_6" function="internal">
        <lane id=":cB2_6_0" index="0" speed="13.89" length="20.80" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":cB2_6_1" index="1" speed="13.89" length="20.80" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":cB2_8" function="internal">
        <lane id=":cB2_8_0" index="0" speed="9.26" length="5.01" shape="210.40,401.60 205.44,400.89"/>
    </edge>
    <edge id=":cB2_9" function="internal">
        <lane id=":cB2_9_0" index="0" speed="3.65" length="1.44" shape="210.40,401.60 209.20,400.80"/>
    </edge>
    <edge id=":cB2_22" function="internal">
        <lane id=":cB2_22_0" index="0" speed="9.26" length="14.34" shape="205.44,400.89 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":cB2_23" function="internal">
        <lane id=":cB2_23_0" index="0" speed="3.65" length="3.23" shape="209.20,400.80 208.80,400.00 209.20,399.20 210.40,398.40"/>
    </edge>
    <edge id=":cB2_10" function="internal">
        <lane id=":cB2_10_0" index="0" speed="6.51" length="9.03" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":cB2_11" function="internal">
        <lane id=":cB2_11_0" index="0" speed="13.89" length="20.80" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":cB2_11_1" index="1" speed="13.89" length="20.80" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":cB2_13" function="internal">
        <lane id=":cB2_13_0" index="0" speed="9.26" length="5.01" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":cB2_14" function="internal">
        <lane id=":cB2_14_0" index="0" speed="3.65" length="1.44" shape="201.60,389.60 200.80,390.80"/>
    </edge>
    <edge id=":cB2_24" function="internal">
        <lane id=":cB2_24_0" index="0" speed="9.26" length="14.34" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":cB2_25" function="internal">
        <lane id=":cB2_25_0" index="0" speed="3.65" length="3.23" shape="200.80,390.80 200.00,391.20 199.20,390.80 198.40,389.60"/>
    </edge>
    <edge id=":cB2_15" function="internal">
        <lane id=":cB2_15_0" index="0" speed="6.51" length="9.03" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":cB2_16" function="internal">
        <lane id=":cB2_16_0" index="0" speed="13.89" length="20.80" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":cB2_16_1" index="1" speed="13.89" length="20.80" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":cB2_18" function="internal">
        <lane id=":cB2_18_0" index="0" speed="9.26" length="5.01" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":cB2_19" function="internal">
        <lane id=":cB2_19_0" index="0" speed="3.65" length="1.44" shape="189.60,398.40 190.80,399.20"/>
    </edge>
    <edge id=":cB2_26" function="internal">
        <lane id=":cB2_26_0" index="0" speed="9.26" length="14.34" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":cB2_27" function="internal">
        <lane id=":cB2_27_0" index="0" speed="3.65" length="3.23" shape="190.80,399.20 191.20,400.00 190.80,400.80 189.60,401.60"/>
    </edge>
    <edge id=":cB3_0" function="internal">
        <lane id=":cB3_0_0" index="0" speed="13.89" length="20.80" shape="210.40,604.80 189.60,604.80"/>
        <lane id=":cB3_0_1" index="1" speed="13.89" length="20.80" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":cB3_2" function="internal">
        <lane id=":cB3_2_0" index="0" speed="9.26" length="5.01" shape="210.40,601.60 205.44,600.89"/>
    </edge>
    <edge id=":cB3_3" function="internal">
        <lane id=":cB3_3_0" index="0" speed="3.65" length="1.44" shape="210.40,601.60 209.20,600.80"/>
    </edge>
    <edge id=":cB3_12" function="internal">
        <lane id=":cB3_12_0" index="0" speed="9.26" length="14.34" shape="205.44,600.89 205.15,600.85 201.40,598.60 199.15,594.85 198.40,589.60"/>
    </edge>
    <edge id=":cB3_13" function="internal">
        <lane id=":cB3_13_0" index="0" speed="3.65" length="3.23" shape="209.20,600.80 208.80,600.00 209.20,599.20 210.40,598.40"/>
    </edge>
    <edge id=":cB3_4" function="internal">
        <lane id=":cB3_4_0" index="0" speed="6.51" length="9.03" shape="204.80,589.60 205.15,592.05 206.20,593.80 207.95,594.85 210.40,595.20"/>
        <lane id=":cB3_4_1" index="1" speed="8.00" length="14.19" shape="201.60,589.60 202.15,593.45 203.80,596.20 206.55,597.85 210.40,598.40"/>
    </edge>
    <edge id=":cB3_6" function="internal">
        <lane id=":cB3_6_0" index="0" speed="9.26" length="19.35" shape="201.60,589.60 200.85,594.85 198.60,598.60 194.85,600.85 189.60,601.60"/>
    </edge>
    <edge id=":cB3_7" function="internal">
        <lane id=":cB3_7_0" index="0" speed="3.65" length="2.34" shape="201.60,589.60 200.80,590.80 200.00,591.20"/>
    </edge>
    <edge id=":cB3_14" function="internal">
        <lane id=":cB3_14_0" index="0" speed="3.65" length="2.34" shape="200.00,591.20 199.20,590.80 198.40,589.60"/>
    </edge>
    <edge id=":cB3_8" function="internal">
        <lane id=":cB3_8_0" index="0" speed="6.51" length="9.03" shape="189.60,595.20 192.05,594.85 193.80,593.80 194.85,592.05 195.20,589.60"/>
    </edge>
    <edge id=":cB3_9" function="internal">
        <lane id=":cB3_9_0" index="0" speed="13.89" length="20.80" shape="189.60,595.20 210.40,595.20"/>
        <lane id=":cB3_9_1" index="1" speed="13.89" length="20.80" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":cB3_11" function="internal">
        <lane id=":cB3_11_0" index="0" speed="3.65" length="1.44" shape="189.60,598.40 190.80,599.20"/>
    </edge>
    <edge id=":cB3_15" function="internal">
        <lane id=":cB3_15_0" index="0" speed="3.65" length="3.23" shape="190.80,599.20 191.20,600.00 190.80,600.80 189.60,601.60"/>
    </edge>
    <edge id=":cC0_0" function="internal">
        <lane id=":cC0_0_0" index="0" speed="6.51" length="9.03" shape="395.20,10.40 394.85,7.95 393.80,6.20 392.05,5.15 389.60,4.80"/>
        <lane id=":cC0_0_1" index="1" speed="8.00" length="14.19" shape="398.40,10.40 397.85,6.55 396.20,3.80 393.45,2.15 389.60,1.60"/>
    </edge>
    <edge id=":cC0_2" function="internal">
        <lane id=":cC0_2_0" index="0" speed="9.26" length="19.35" shape="398.40,10.40 399.15,5.15 401.40,1.40 405.15,-0.85 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_3" function="internal">
        <lane id=":cC0_3_0" index="0" speed="3.65" length="2.34" shape="398.40,10.40 399.20,9.20 400.00,8.80"/>
    </edge>
    <edge id=":cC0_12" function="internal">
        <lane id=":cC0_12_0" index="0" speed="3.65" length="2.34" shape="400.00,8.80 400.80,9.20 401.60,10.40"/>
    </edge>
    <edge id=":cC0_4" function="internal">
        <lane id=":cC0_4_0" index="0" speed="6.51" length="9.03" shape="410.40,4.80 407.95,5.15 406.20,6.20 405.15,7.95 404.80,10.40"/>
    </edge>
    <edge id=":cC0_5" function="internal">
        <lane id=":cC0_5_0" index="0" speed="13.89" length="20.80" shape="410.40,4.80 389.60,4.80"/>
        <lane id=":cC0_5_1" index="1" speed="13.89" length="20.80" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":cC0_7" function="internal">
        <lane id=":cC0_7_0" index="0" speed="3.65" length="1.44" shape="410.40,1.60 409.20,0.80"/>
    </edge>
    <edge id=":cC0_13" function="internal">
        <lane id=":cC0_13_0" index="0" speed="3.65" length="3.23" shape="409.20,0.80 408.80,0.00 409.20,-0.80 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_8" function="internal">
        <lane id=":cC0_8_0" index="0" speed="13.89" length="20.80" shape="389.60,-4.80 410.40,-4.80"/>
        <lane id=":cC0_8_1" index="1" speed="13.89" length="20.80" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_10" function="internal">
        <lane id=":cC0_10_0" index="0" speed="9.26" length="5.01" shape="389.60,-1.60 394.56,-0.89"/>
    </edge>
    <edge id=":cC0_11" function="internal">
        <lane id=":cC0_11_0" index="0" speed="3.65" length="1.44" shape="389.60,-1.60 390.80,-0.80"/>
    </edge>
    <edge id=":cC0_14" function="internal">
        <lane id=":cC0_14_0" index="0" speed="9.26" length="14.34" shape="394.56,-0.89 394.85,-0.85 398.60,1.40 400.85,5.15 401.60,10.40"/>
    </edge>
    <edge id=":cC0_15" function="internal">
        <lane id=":cC0_15_0" index="0" speed="3.65" length="3.23" shape="390.80,-0.80 391.20,0.00 390.80,0.80 389.60,1.60"/>
    </edge>
    <edge id=":cC1_0" function="internal">
        <lane id=":cC1_0_0" index="0" speed="6.51" length="9.03" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":cC1_1" function="internal">
        <lane id=":cC1_1_0" index="0" speed="13.89" length="20.80" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":cC1_1_1" index="1" speed="13.89" length="20.80" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":cC1_3" function="internal">
        <lane id=":cC1_3_0" index="0" speed="9.26" length="5.01" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":cC1_4" function="internal">
        <lane id=":cC1_4_0" index="0" speed="3.65" length="1.44" shape="398.40,210.40 399.20,209.20"/>
    </edge>
    <edge id=":cC1_20" function="internal">
        <lane id=":cC1_20_0" index="0" speed="9.26" length="14.34" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":cC1_21" function="internal">
        <lane id=":cC1_21_0" index="0" speed="3.65" length="3.23" shape="399.20,209.20 400.00,208.80 400.80,209.20 401.60,210.40"/>
    </edge>
    <edge id=":cC1_5" function="internal">
        <lane id=":cC1_5_0" index="0" speed="6.51" length="9.03" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":cC1_6" function="internal">
        <lane id=":cC1_6_0" index="0" speed="13.89" length="20.80" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":cC1_6_1" index="1" speed="13.89" length="20.80" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":cC1_8" function="internal">
        <lane id=":cC1_8_0" index="0" speed="9.26" length="5.01" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":cC1_9" function="internal">
        <lane id=":cC1_9_0" index="0" speed="3.65" length="1.44" shape="410.40,201.60 409.20,200.80"/>
    </edge>
    <edge id=":cC1_22" function="internal">
        <lane id=":cC1_22_0" index="0" speed="9.26" length="14.34" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":cC1_23" function="internal">
        <lane id=":cC1_23_0" index="0" speed="3.65" length="3.23" shape="409.20,200.80 408.80,200.00 409.20,199.20 410.40,198.40"/>
    </edge>
    <edge id=":cC1_10" function="internal">
        <lane id=":cC1_10_0" index="0" speed="6.51" length="9.03" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":cC1_11" function="internal">
        <lane id=":cC1_11_0" index="0" speed="13.89" length="20.80" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":cC1_11_1" index="1" speed="13.89" length="20.80" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":cC1_13" function="internal">
        <lane id=":cC1_13_0" index="0" speed="9.26" length="5.01" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":cC1_14" function="internal">
        <lane id=":cC1_14_0" index="0" speed="3.65" length="1.44" shape="401.60,189.60 400.80,190.80"/>
    </edge>
    <edge id=":cC1_24" function="internal">
        <lane id=":cC1_24_0" index="0" speed="9.26" length="14.34" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":cC1_25" function="internal">
        <lane id=":cC1_25_0" index="0" speed="3.65" length="3.23" shape="400.80,190.80 400.00,191.20 399.20,190.80 398.40,189.60"/>
    </edge>
    <edge id=":cC1_15" function="internal">
        <lane id=":cC1_15_0" index="0" speed="6.51" length="9.03" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":cC1_16" function="internal">
        <lane id=":cC1_16_0" index="0" speed="13.89" length="20.80" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":cC1_16_1" index="1" speed="13.89" length="20.80" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":cC1_18" function="internal">
        <lane id=":cC1_18_0" index="0" speed="9.26" length="5.01" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":cC1_19" function="internal">
        <lane id=":cC1_19_0" index="0" speed="3.65" length="1.44" shape="389.60,198.40 390.80,199.20"/>
    </edge>
    <edge id=":cC1_26" function="internal">
        <lane id=":cC1_26_0" index="0" speed="9.26" length="14.34" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":cC1_27" function="internal">
        <lane id=":cC1_27_0" index="0" speed="3.65" length="3.23" shape="390.80,199.20 391.20,200.00 390.80,200.80 389.60,201.60"/>
    </edge>
    <edge id=":cC2_0" function="internal">
        <lane id=":cC2_0_0" index="0" speed="6.51" length="9.03" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":cC2_1" function="internal">
        <lane id=":cC2_1_0" index="0" speed="13.89" length="20.80" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":cC2_1_1" index="1" speed="13.89" length="20.80" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":cC2_3" function="internal">
        <lane id=":cC2_3_0" index="0" speed="9.26" length="5.01" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":cC2_4" function="internal">
        <lane id=":cC2_4_0" index="0" speed="3.65" length="1.44" shape="398.40,410.40 399.20,409.20"/>
    </edge>
    <edge id=":cC2_20" function="internal">
        <lane id=":cC2_20_0" index="0" speed="9.26" length="14.34" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":cC2_21" function="internal">
        <lane id=":cC2_21_0" index="0" speed="3.65" length="3.23" shape="399.20,409.20 400.00,408.80 400.80,409.20 401.60,410.40"/>
    </edge>
    <edge id=":cC2_5" function="internal">
        <lane id=":cC2_5_0" index="0" speed="6.51" length="9.03" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":cC2_6" function="internal">
        <lane id=":cC2_6_0" index="0" speed="13.89" length="20.80" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":cC2_6_1" index="1" speed="13.89" length="20.80" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":cC2_8" function="internal">
        <lane id=":cC2_8_0" index="0" speed="9.26" length="5.01" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":cC2_9" function="internal">
        <lane id=":cC2_9_0" index="0" speed="3.65" length="1.44" shape="410.40,401.60 409.20,400.80"/>
    </edge>
    <edge id=":cC2_22" function="internal">
        <lane id=":cC2_22_0" index="0" speed="9.26" length="14.34" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":cC2_23" function="internal">
        <lane id=":cC2_23_0" index="0" speed="3.65" length="3.23" shape="409.20,400.80 408.80,400.00 409.20,399.20 410.40,398.40"/>
    </edge>
    <edge id=":cC2_10" function="internal">
        <lane id=":cC2_10_0" index="0" speed="6.51" length="9.03" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":cC2_11" function="internal">
        <lane id=":cC2_11_0" index="0" speed="13.89" length="20.80" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":cC2_11_1" index="1" speed="13.89" length="20.80" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":cC2_13" function="internal">
        <lane id=":cC2_13_0" index="0" speed="9.26" length="5.01" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":cC2_14" function="internal">
        <lane id=":cC2_14_0" index="0" speed="3.65" length="1.44" shape="401.60,389.60 400.80,390.80"/>
    </edge>
    <edge id=":cC2_24" function="internal">
        <lane id=":cC2_24_0" index="0" speed="9.26" length="14.34" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":cC2_25" function="internal">
        <lane id=":cC2_25_0" index="0" speed="3.65" length="3.23" shape="400.80,390.80 400.00,391.20 399.20,390.80 398.40,389.60"/>
    </edge>
    <edge id=":cC2_15" function="internal">
        <lane id=":cC2_15_0" index="0" speed="6.51" length="9.03" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":cC2_16" function="internal">
        <lane id=":cC2_16_0" index="0" speed="13.89" length="20.80" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":cC2_16_1" index="1" speed="13.89" length="20.80" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":cC2_18" function="internal">
        <lane id=":cC2_18_0" index="0" speed="9.26" length="5.01" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":cC2_19" function="internal">
        <lane id=":cC2_19_0" index="0" speed="3.65" length="1.44" shape="389.60,398.40 390.80,399.20"/>
    </edge>
    <edge id=":cC2_26" function="internal">
        <lane id=":cC2_26_0" index="0" speed="9.26" length="14.34" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":cC2_27" function="internal">
        <lane id=":cC2_27_0" index="0" speed="3.65" length="3.23" shape="390.80,399.20 391.20,400.00 390.80,400.80 389.60,401.60"/>
    </edge>
    <edge id=":cC3_0" function="internal">
        <lane id=":cC3_0_0" index="0" speed="6.51" length="9.03" shape="395.20,610.40 394.85,607.95 393.80,606.20 392.05,605.15 389.60,604.80"/>
    </edge>
    <edge id=":cC3_1" function="internal">
        <lane id=":cC3_1_0" index="0" speed="13.89" length="20.80" shape="395.20,610.40 395.20,589.60"/>
        <lane id=":cC3_1_1" index="1" speed="13.89" length="20.80" shape="398.40,610.40 398.40,589.60"/>
    </edge>
    <edge id=":cC3_3" function="internal">
        <lane id=":cC3_3_0" index="0" speed="9.26" length="5.01" shape="398.40,610.40 399.11,605.44"/>
    </edge>
    <edge id=":cC3_4" function="internal">
        <lane id=":cC3_4_0" index="0" speed="3.65" length="1.44" shape="398.40,610.40 399.20,609.20"/>
    </edge>
    <edge id=":cC3_20" function="internal">
        <lane id=":cC3_20_0" index="0" speed="9.26" length="14.34" shape="399.11,605.44 399.15,605.15 401.40,601.40 405.15,599.15 410.40,598.40"/>
    </edge>
    <edge id=":cC3_21" function="internal">
        <lane id=":cC3_21_0" index="0" speed="3.65" length="3.23" shape="399.20,609.20 400.00,608.80 400.80,609.20 401.60,610.40"/>
    </edge>
    <edge id=":cC3_5" function="internal">
        <lane id=":cC3_5_0" index="0" speed="6.51" length="9.03" shape="410.40,604.80 407.95,605.15 406.20,606.20 405.15,607.95 404.80,610.40"/>
    </edge>
    <edge id=":cC3_6" function="internal">
        <lane id=":cC3_6_0" index="0" speed="13.89" length="20.80" shape="410.40,604.80 389.60,604.80"/>
        <lane id=":cC3_6_1" index="1" speed="13.89" length="20.80" shape="410.40,601.60 389.60,601.60"/>
    </edge>
    <edge id=":cC3_8" function="internal">
        <lane id=":cC3_8_0" index="0" speed="9.26" length="5.01" shape="410.40,601.60 405.44,600.89"/>
    </edge>
    <edge id=":cC3_9" function="internal">
        <lane id=":cC3_9_0" index="0" speed="3.65" length="1.44" shape="410.40,601.60 409.20,600.80"/>
    </edge>
    <edge id=":cC3_22" function="internal">
        <lane id=":cC3_22_0" index="0" speed="9.26" length="14.34" shape="405.44,600.89 405.15,600.85 401.40,598.60 399.15,594.85 398.40,589.60"/>
    </edge>
    <edge id=":cC3_23" function="internal">
        <lane id=":cC3_23_0" index="0" speed="3.65" length="3.23" shape="409.20,600.80 408.80,600.00 409.20,599.20 410.40,598.40"/>
    </edge>
    <edge id=":cC3_10" function="internal">
        <lane id=":cC3_10_0" index="0" speed="6.51" length="9.03" shape="404.80,589.60 405.15,592.05 406.20,593.80 407.95,594.85 410.40,595.20"/>
    </edge>
    <edge id=":cC3_11" function="internal">
        <lane id=":cC3_11_0" index="0" speed="13.89" length="20.80" shape="404.80,589.60 404.80,610.40"/>
        <lane id=":cC3_11_1" index="1" speed="13.89" length="20.80" shape="401.60,589.60 401.60,610.40"/>
    </edge>
    <edge id=":cC3_13" function="internal">
        <lane id=":cC3_13_0" index="0" speed="9.26" length="5.01" shape="401.60,589.60 400.89,594.56"/>
    </edge>
    <edge id=":cC3_14" function="internal">
        <lane id=":cC3_14_0" index="0" speed="3.65" length="1.44" shape="401.60,589.60 400.80,590.80"/>
    </edge>
    <edge id=":cC3_24" function="internal">
        <lane id=":cC3_24_0" index="0" speed="9.26" length="14.34" shape="400.89,594.56 400.85,594.85 398.60,598.60 394.85,600.85 389.60,601.60"/>
    </edge>
    <edge id=":cC3_25" function="internal">
        <lane id=":cC3_25_0" index="0" speed="3.65" length="3.23" shape="400.80,590.80 400.00,591.20 399.20,590.80 398.40,589.60"/>
    </edge>
    <edge id=":cC3_15" function="internal">
        <lane id=":cC3_15_0" index="0" speed="6.51" length="9.03" shape="389.60,595.20 392.05,594.85 393.80,593.80 394.85,592.05 395.20,589.60"/>
    </edge>
    <edge id=":cC3_16" function="internal">
        <lane id=":cC3_16_0" index="0" speed="13.89" length="20.80" shape="389.60,595.20 410.40,595.20"/>
        <lane id=":cC3_16_1" index="1" speed="13.89" length="20.80" shape="389.60,598.40 410.40,598.40"/>
    </edge>
    <edge id=":cC3_18" function="internal">
        <lane id=":cC3_18_0" index="0" speed="9.26" length="5.01" shape="389.60,598.40 394.56,599.11"/>
    </edge>
    <edge id=":cC3_19" function="internal">
        <lane id=":cC3_19_0" index="0" speed="3.65" length="1.44" shape="389.60,598.40 390.80,599.20"/>
    </edge>
    <edge id=":cC3_26" function="internal">
        <lane id=":cC3_26_0" index="0" speed="9.26" length="14.34" shape="394.56,599.11 394.85,599.15 398.60,601.40 400.85,605.15 401.60,610.40"/>
    </edge>
    <edge id=":cC3_27" function="internal">
        <lane id=":cC3_27_0" index="0" speed="3.65" length="3.23" shape="390.80,599.20 391.20,600.00 390.80,600.80 389.60,601.60"/>
    </edge>
    <edge id=":cD0_0" function="internal">
        <lane id=":cD0_0_0" index="0" speed="3.90" length="2.58" shape="595.20,6.40 595.10,5.70 594.80,5.20 594.30,4.90 593.60,4.80"/>
        <lane id=":cD0_0_1" index="1" speed="6.08" length="7.74" shape="598.40,6.40 598.10,4.30 597.20,2.80 595.70,1.90 593.60,1.60"/>
    </edge>
    <edge id=":cD0_2" function="internal">
        <lane id=":cD0_2_0" index="0" speed="8.96" length="18.06" shape="593.60,-4.80 598.50,-4.10 602.00,-2.00 604.10,1.50 604.80,6.40"/>
        <lane id=":cD0_2_1" index="1" speed="7.66" length="12.90" shape="593.60,-1.60 597.10,-1.10 599.60,0.40 601.10,2.90 601.60,6.40"/>
    </edge>
    <edge id=":cD1_0" function="internal">
        <lane id=":cD1_0_0" index="0" speed="6.51" length="9.03" shape="595.20,210.40 594.85,207.95 593.80,206.20 592.05,205.15 589.60,204.80"/>
    </edge>
    <edge id=":cD1_1" function="internal">
        <lane id=":cD1_1_0" index="0" speed="13.89" length="20.80" shape="595.20,210.40 595.20,189.60"/>
        <lane id=":cD1_1_1" index="1" speed="13.89" length="20.80" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":cD1_3" function="internal">
        <lane id=":cD1_3_0" index="0" speed="3.65" length="1.44" shape="598.40,210.40 599.20,209.20"/>
    </edge>
    <edge id=":cD1_12" function="internal">
        <lane id=":cD1_12_0" index="0" speed="3.65" length="3.23" shape="599.20,209.20 600.00,208.80 600.80,209.20 601.60,210.40"/>
    </edge>
    <edge id=":cD1_4" function="internal">
        <lane id=":cD1_4_0" index="0" speed="13.89" length="20.80" shape="604.80,189.60 604.80,210.40"/>
        <lane id=":cD1_4_1" index="1" speed="13.89" length="20.80" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":cD1_6" function="internal">
        <lane id=":cD1_6_0" index="0" speed="9.26" length="5.01" shape="601.60,189.60 600.89,194.56"/>
    </edge>
    <edge id=":cD1_7" function="internal">
        <lane id=":cD1_7_0" index="0" speed="3.65" length="1.44" shape="601.60,189.60 600.80,190.80"/>
    </edge>
    <edge id=":cD1_13" function="internal">
        <lane id=":cD1_13_0" index="0" speed="9.26" length="14.34" shape="600.89,194.56 600.85,194.85 598.60,198.60 594.85,200.85 589.60,201.60"/>
    </edge>
    <edge id=":cD1_14" function="internal">
        <lane id=":cD1_14_0" index="0" speed="3.65" length="3.23" shape="600.80,190.80 600.00,191.20 599.20,190.80 598.40,189.60"/>
    </edge>
    <edge id=":cD1_8" function="internal">
        <lane id=":cD1_8_0" index="0" speed="6.51" length="9.03" shape="589.60,195.20 592.05,194.85 593.80,193.80 594.85,192.05 595.20,189.60"/>
        <lane id=":cD1_8_1" index="1" speed="8.00" length="14.19" shape="589.60,198.40 593.45,197.85 596.20,196.20 597.85,193.45 598.40,189.60"/>
    </edge>
    <edge id=":cD1_10" function="internal">
        <lane id=":cD1_10_0" index="0" speed="9.26" length="19.35" shape="589.60,198.40 594.85,199.15 598.60,201.40 600.85,205.15 601.60,210.40"/>
    </edge>
    <edge id=":cD1_11" function="internal">
        <lane id=":cD1_11_0" index="0" speed="3.65" length="2.34" shape="589.60,198.40 590.80,199.20 591.20,200.00"/>
    </edge>
    <edge id=":cD1_15" function="internal">
        <lane id=":cD1_15_0" index="0" speed="3.65" length="2.34" shape="591.20,200.00 590.80,200.80 589.60,201.60"/>
    </edge>
    <edge id=":cD2_0" function="internal">
        <lane id=":cD2_0_0" index="0" speed="6.51" length="9.03" shape="595.20,410.40 594.85,407.95 593.80,406.20 592.05,405.15 589.60,404.80"/>
    </edge>
    <edge id=":cD2_1" function="internal">
        <lane id=":cD2_1_0" index="0" speed="13.89" length="20.80" shape="595.20,410.40 595.20,389.60"/>
        <lane id=":cD2_1_1" index="1" speed="13.89" length="20.80" shape="598.40,410.40 598.40,389.60"/>
    </edge>
    <edge id=":cD2_3" function="internal">
        <lane id=":cD2_3_0" index="0" speed="9.26" length="5.01" shape="598.40,410.40 599.11,405.44"/>
    </edge>
    <edge id=":cD2_4" function="internal">
        <lane id=":cD2_4_0" index="0" speed="3.65" length="1.44" shape="598.40,410.40 599.20,409.20"/>
    </edge>
    <edge id=":cD2_20" function="internal">
        <lane id=":cD2_20_0" index="0" speed="9.26" length="14.34" shape="599.11,405.44 599.15,405.15 601.40,401.40 605.15,399.15 610.40,398.40"/>
    </edge>
    <edge id=":cD2_21" function="internal">
        <lane id=":cD2_21_0" index="0" speed="3.65" length="3.23" shape="599.20,409.20 600.00,408.80 600.80,409.20 601.60,410.40"/>
    </edge>
    <edge id=":cD2_5" function="internal">
        <lane id=":cD2_5_0" index="0" speed="6.51" length="9.03" shape="610.40,404.80 607.95,405.15 606.20,406.20 605.15,407.95 604.80,410.40"/>
    </edge>
    <edge id=":cD2_6" function="internal">
        <lane id=":cD2_6_0" index="0" speed="13.89" length="20.80" shape="610.40,404.80 589.60,404.80"/>
        <lane id=":cD2_6_1" index="1" speed="13.89" length="20.80" shape="610.40,401.60 589.60,401.60"/>
    </edge>
    <edge id=":cD2_8" function="internal">
        <lane id=":cD2_8_0" index="0" speed="9.26" length="5.01" shape="610.40,401.60 605.44,400.89"/>
    </edge>
    <edge id=":cD2_9" function="internal">
        <lane id=":cD2_9_0" index="0" speed="3.65" length="1.44" shape="610.40,401.60 609.20,400.80"/>
    </edge>
    <edge id=":cD2_22" function="internal">
        <lane id=":cD2_22_0" index="0" speed="9.26" length="14.34" shape="605.44,400.89 605.15,400.85 601.40,398.60 599.15,394.85 598.40,389.60"/>
    </edge>
    <edge id=":cD2_23" function="internal">
        <lane id=":cD2_23_0" index="0" speed="3.65" length="3.23" shape="609.20,400.80 608.80,400.00 609.20,399.20 610.40,398.40"/>
    </edge>
    <edge id=":cD2_10" function="internal">
        <lane id=":cD2_10_0" index="0" speed="6.51" length="9.03" shape="604.80,389.60 605.15,392.05 606.20,393.80 607.95,394.85 610.40,395.20"/>
    </edge>
    <edge id=":cD2_11" function="internal">
        <lane id=":cD2_11_0" index="0" speed="13.89" length="20.80" shape="604.80,389.60 604.80,410.40"/>
        <lane id=":cD2_11_1" index="1" speed="13.89" length="20.80" shape="601.60,389.60 601.60,410.40"/>
    </edge>
    <edge id=":cD2_13" function="internal">
        <lane id=":cD2_13_0" index="0" speed="9.26" length="5.01" shape="601.60,389.60 600.89,394.56"/>
    </edge>
    <edge id=":cD2_14" function="internal">
        <lane id=":cD2_14_0" index="0" speed="3.65" length="1.44" shape="601.60,389.60 600.80,390.80"/>
    </edge>
    <edge id=":cD2_24" function="internal">
        <lane id=":cD2_24_0" index="0" speed="9.26" length="14.34" shape="600.89,394.56 600.85,394.85 598.60,398.60 594.85,400.85 589.60,401.60"/>
    </edge>
    <edge id=":cD2_25" function="internal">
        <lane id=":cD2_25_0" index="0" speed="3.65" length="3.23" shape="600.80,390.80 600.00,391.20 599.20,390.80 598.40,389.60"/>
    </edge>
    <edge id=":cD2_15" function="internal">
        <lane id=":cD2_15_0" index="0" speed="6.51" length="9.03" shape="589.60,395.20 592.05,394.85 593.80,393.80 594.85,392.05 595.20,389.60"/>
    </edge>
    <edge id=":cD2_16" function="internal">
        <lane id=":cD2_16_0" index="0" speed="13.89" length="20.80" shape="589.60,395.20 610.40,395.20"/>
        <lane id=":cD2_16_1" index="1" speed="13.89" length="20.80" shape="589.60,398.40 610.40,398.40"/>
    </edge>
    <edge id=":cD2_18" function="internal">
        <lane id=":cD2_18_0" index="0" speed="9.26" length="5.01" shape="589.60,398.40 594.56,399.11"/>
    </edge>
    <edge id=":cD2_19" function="internal">
        <lane id=":cD2_19_0" index="0" speed="3.65" length="1.44" shape="589.60,398.40 590.80,399.20"/>
    </edge>
    <edge id=":cD2_26" function="internal">
        <lane id=":cD2_26_0" index="0" speed="9.26" length="14.34" shape="594.56,399.11 594.85,399.15 598.60,401.40 600.85,405.15 601.60,410.40"/>
    </edge>
    <edge id=":cD2_27" function="internal">
        <lane id=":cD2_27_0" index="0" speed="3.65" length="3.23" shape="590.80,399.20 591.20,400.00 590.80,400.80 589.60,401.60"/>
    </edge>
    <edge id=":cD3_0" function="internal">
        <lane id=":cD3_0_0" index="0" speed="8.96" length="18.06" shape="604.80,593.60 604.10,598.50 602.00,602.00 598.50,604.10 593.60,604.80"/>
        <lane id=":cD3_0_1" index="1" speed="7.66" length="12.90" shape="601.60,593.60 601.10,597.10 599.60,599.60 597.10,601.10 593.60,601.60"/>
    </edge>
    <edge id=":cD3_2" function="internal">
        <lane id=":cD3_2_0" index="0" speed="3.90" length="2.58" shape="593.60,595.20 594.30,595.10 594.80,594.80 595.10,594.30 595.20,593.60"/>
        <lane id=":cD3_2_1" index="1" speed="6.08" length="7.74" shape="593.60,598.40 595.70,598.10 597.20,597.20 598.10,595.70 598.40,593.60"/>
    </edge>
    <edge id=":hea_0" function="internal">
        <lane id=":hea_0_0" index="0" speed="13.89" length="14.40" shape="2298.40,207.20 2298.40,192.80"/>
    </edge>
    <edge id=":hea_1" function="internal">
        <lane id=":hea_1_0" index="0" speed="8.00" length="4.07" shape="2298.40,207.20 2298.95,203.35 2299.04,203.20"/>
    </edge>
    <edge id=":hea_2" function="internal">
        <lane id=":hea_2_0" index="0" speed="3.65" length="1.44" shape="2298.40,207.20 2299.20,206.00"/>
    </edge>
    <edge id=":hea_9" function="internal">
        <lane id=":hea_9_0" index="0" speed="8.00" length="10.13" shape="2299.04,203.20 2300.60,200.60 2303.35,198.95 2307.20,198.40"/>
    </edge>
    <edge id=":hea_10" function="internal">
        <lane id=":hea_10_0" index="0" speed="3.65" length="3.23" shape="2299.20,206.00 2300.00,205.60 2300.80,206.00 2301.60,207.20"/>
    </edge>
    <edge id=":hea_3" function="internal">
        <lane id=":hea_3_0" index="0" speed="6.51" length="9.03" shape="2307.20,201.60 2304.75,201.95 2303.00,203.00 2301.95,204.75 2301.60,207.20"/>
    </edge>
    <edge id=":hea_4" function="internal">
        <lane id=":hea_4_0" index="0" speed="8.00" length="14.19" shape="2307.20,201.60 2303.35,201.05 2300.60,199.40 2298.95,196.65 2298.40,192.80"/>
    </edge>
    <edge id=":hea_5" function="internal">
        <lane id=":hea_5_0" index="0" speed="3.65" length="4.67" shape="2307.20,201.60 2306.00,200.80 2305.60,200.00 2306.00,199.20 2307.20,198.40"/>
    </edge>
    <edge id=":hea_6" function="internal">
        <lane id=":hea_6_0" index="0" speed="6.51" length="9.03" shape="2301.60,192.80 2301.95,195.25 2303.00,197.00 2304.75,198.05 2307.20,198.40"/>
    </edge>
    <edge id=":hea_7" function="internal">
        <lane id=":hea_7_0" index="0" speed="13.89" length="14.40" shape="2301.60,192.80 2301.60,207.20"/>
    </edge>
    <edge id=":hea_8" function="internal">
        <lane id=":hea_8_0" index="0" speed="3.65" length="1.44" shape="2301.60,192.80 2300.80,194.00"/>
    </edge>
    <edge id=":hea_11" function="internal">
        <lane id=":hea_11_0" index="0" speed="3.65" length="3.23" shape="2300.80,194.00 2300.00,194.40 2299.20,194.00 2298.40,192.80"/>
    </edge>
    <edge id=":heb_0" function="internal">
        <lane id=":heb_0_0" index="0" speed="6.08" length="7.74" shape="2601.60,196.80 2601.30,198.90 2600.40,200.40 2598.90,201.30 2596.80,201.60"/>
    </edge>
    <edge id=":heb_1" function="internal">
        <lane id=":heb_1_0" index="0" speed="3.90" length="2.58" shape="2596.80,198.40 2597.50,198.30 2598.00,198.00 2598.30,197.50 2598.40,196.80"/>
    </edge>
    <edge id=":hec_0" function="internal">
        <lane id=":hec_0_0" index="0" speed="3.90" length="2.58" shape="2598.40,-96.80 2598.30,-97.50 2598.00,-98.00 2597.50,-98.30 2596.80,-98.40"/>
    </edge>
    <edge id=":hec_1" function="internal">
        <lane id=":hec_1_0" index="0" speed="6.08" length="7.74" shape="2596.80,-101.60 2598.90,-101.30 2600.40,-100.40 2601.30,-98.90 2601.60,-96.80"/>
    </edge>
    <edge id=":hee_0" function="internal">
        <lane id=":hee_0_0" index="0" speed="6.08" length="7.74" shape="2298.40,-96.80 2298.70,-98.90 2299.60,-100.40 2301.10,-101.30 2303.20,-101.60"/>
    </edge>
    <edge id=":hee_1" function="internal">
        <lane id=":hee_1_0" index="0" speed="3.90" length="2.58" shape="2303.20,-98.40 2302.50,-98.30 2302.00,-98.00 2301.70,-97.50 2301.60,-96.80"/>
    </edge>
    <edge id=":hef_0" function="internal">
        <lane id=":hef_0_0" index="0" speed="18.05" length="8.40" shape="5604.00,401.60 5601.54,402.10 5600.00,403.20 5598.46,404.30 5596.00,404.80"/>
        <lane id=":hef_0_1" index="1" speed="18.05" length="8.40" shape="5604.00,401.60 5596.00,401.60"/>
    </edge>
    <edge id=":hef_2" function="internal">
        <lane id=":hef_2_0" index="0" speed="18.05" length="8.81" shape="5596.00,395.20 5598.46,395.70 5600.00,396.80 5601.54,397.90 5604.00,398.40"/>
    </edge>
    <edge id=":hem_0" function="internal">
        <lane id=":hem_0_0" index="0" speed="22.22" length="14.40" shape="2307.20,404.80 2292.80,404.80"/>
        <lane id=":hem_0_1" index="1" speed="22.22" length="14.40" shape="2307.20,401.60 2292.80,401.60"/>
    </edge>
    <edge id=":hem_2" function="internal">
        <lane id=":hem_2_0" index="0" speed="8.67" length="3.71" shape="2307.20,401.60 2303.56,400.89"/>
    </edge>
    <edge id=":hem_3" function="internal">
        <lane id=":hem_3_0" index="0" speed="3.65" length="1.44" shape="2307.20,401.60 2306.00,400.80"/>
    </edge>
    <edge id=":hem_11" function="internal">
        <lane id=":hem_11_0" index="0" speed="8.67" length="13.14" shape="2303.56,400.89 2303.35,400.85 2300.60,398.60 2298.95,394.85 2298.40,389.60"/>
    </edge>
    <edge id=":hem_12" function="internal">
        <lane id=":hem_12_0" index="0" speed="3.65" length="3.23" shape="2306.00,400.80 2305.60,400.00 2306.00,399.20 2307.20,398.40"/>
    </edge>
    <edge id=":hem_4" function="internal">
        <lane id=":hem_4_0" index="0" speed="6.51" length="9.03" shape="2301.60,389.60 2301.95,392.05 2303.00,393.80 2304.75,394.85 2307.20,395.20"/>
    </edge>
    <edge id=":hem_5" function="internal">
        <lane id=":hem_5_0" index="0" speed="8.67" length="16.85" shape="2301.60,389.60 2301.05,394.85 2299.40,398.60 2296.65,400.85 2292.80,401.60"/>
    </edge>
    <edge id=":hem_6" function="internal">
        <lane id=":hem_6_0" index="0" speed="3.65" length="4.67" shape="2301.60,389.60 2300.80,390.80 2300.00,391.20 2299.20,390.80 2298.40,389.60"/>
    </edge>
    <edge id=":hem_7" function="internal">
        <lane id=":hem_7_0" index="0" speed="6.51" length="9.03" shape="2292.80,395.20 2295.25,394.85 2297.00,393.80 2298.05,392.05 2298.40,389.60"/>
    </edge>
    <edge id=":hem_8" function="internal">
        <lane id=":hem_8_0" index="0" speed="22.22" length="14.40" shape="2292.80,395.20 2307.20,395.20"/>
        <lane id=":hem_8_1" index="1" speed="22.22" length="14.40" shape="2292.80,398.40 2307.20,398.40"/>
    </edge>
    <edge id=":hem_10" function="internal">
        <lane id=":hem_10_0" index="0" speed="3.65" length="1.44" shape="2292.80,398.40 2294.00,399.20"/>
    </edge>
    <edge id=":hem_13" function="internal">
        <lane id=":hem_13_0" index="0" speed="3.65" length="3.23" shape="2294.00,399.20 2294.40,400.00 2294.00,400.80 2292.80,401.60"/>
    </edge>
    <edge id=":hn_0" function="internal">
        <lane id=":hn_0_0" index="0" speed="18.05" length="8.40" shape="398.40,2004.00 397.90,2001.54 396.80,2000.00 395.70,1998.46 395.20,1996.00"/>
        <lane id=":hn_0_1" index="1" speed="18.05" length="8.40" shape="398.40,2004.00 398.40,1996.00"/>
    </edge>
    <edge id=":hn_2" function="internal">
        <lane id=":hn_2_0" index="0" speed="18.05" length="8.81" shape="404.80,1996.00 404.30,1998.46 403.20,2000.00 402.10,2001.54 401.60,2004.00"/>
    </edge>
    <edge id=":hna_0" function="internal">
        <lane id=":hna_0_0" index="0" speed="6.51" length="9.03" shape="398.40,2207.20 398.05,2204.75 397.00,2203.00 395.25,2201.95 392.80,2201.60"/>
    </edge>
    <edge id=":hna_1" function="internal">
        <lane id=":hna_1_0" index="0" speed="13.89" length="14.40" shape="398.40,2207.20 398.40,2192.80"/>
    </edge>
    <edge id=":hna_2" function="internal">
        <lane id=":hna_2_0" index="0" speed="3.65" length="1.44" shape="398.40,2207.20 399.20,2206.00"/>
    </edge>
    <edge id=":hna_9" function="internal">
        <lane id=":hna_9_0" index="0" speed="3.65" length="3.23" shape="399.20,2206.00 400.00,2205.60 400.80,2206.00 401.60,2207.20"/>
    </edge>
    <edge id=":hna_3" function="internal">
        <lane id=":hna_3_0" index="0" speed="13.89" length="14.40" shape="401.60,2192.80 401.60,2207.20"/>
    </edge>
    <edge id=":hna_4" function="internal">
        <lane id=":hna_4_0" index="0" speed="8.00" length="4.07" shape="401.60,2192.80 401.05,2196.65 400.96,2196.80"/>
    </edge>
    <edge id=":hna_5" function="internal">
        <lane id=":hna_5_0" index="0" speed="3.65" length="1.44" shape="401.60,2192.80 400.80,2194.00"/>
    </edge>
    <edge id=":hna_10" function="internal">
        <lane id=":hna_10_0" index="0" speed="8.00" length="10.13" shape="400.96,2196.80 399.40,2199.40 396.65,2201.05 392.80,2201.60"/>
    </edge>
    <edge id=":hna_11" function="internal">
        <lane id=":hna_11_0" index="0" speed="3.65" length="3.23" shape="400.80,2194.00 400.00,2194.40 399.20,2194.00 398.40,2192.80"/>
    </edge>
    <edge id=":hna_6" function="internal">
        <lane id=":hna_6_0" index="0" speed="6.51" length="9.03" shape="392.80,2198.40 395.25,2198.05 397.00,2197.00 398.05,2195.25 398.40,2192.80"/>
    </edge>
    <edge id=":hna_7" function="internal">
        <lane id=":hna_7_0" index="0" speed="8.00" length="14.19" shape="392.80,2198.40 396.65,2198.95 399.40,2200.60 401.05,2203.35 401.60,2207.20"/>
    </edge>
    <edge id=":hna_8" function="internal">
        <lane id=":hna_8_0" index="0" speed="3.65" length="4.67" shape="392.80,2198.40 394.00,2199.20 394.40,2200.00 394.00,2200.80 392.80,2201.60"/>
    </edge>
    <edge id=":hnb_0" function="internal">
        <lane id=":hnb_0_0" index="0" speed="6.08" length="7.74" shape="98.40,2203.20 98.70,2201.10 99.60,2199.60 101.10,2198.70 103.20,2198.40"/>
    </edge>
    <edge id=":hnb_1" function="internal">
        <lane id=":hnb_1_0" index="0" speed="3.90" length="2.58" shape="103.20,2201.60 102.50,2201.70 102.00,2202.00 101.70,2202.50 101.60,2203.20"/>
    </edge>
    <edge id=":hnc_0" function="internal">
        <lane id=":hnc_0_0" index="0" speed="6.08" length="7.74" shape="103.20,2501.60 101.10,2501.30 99.60,2500.40 98.70,2498.90 98.40,2496.80"/>
    </edge>
    <edge id=":hnc_1" function="internal">
        <lane id=":hnc_1_0" index="0" speed="3.90" length="2.58" shape="101.60,2496.80 101.70,2497.50 102.00,2498.00 102.50,2498.30 103.20,2498.40"/>
    </edge>
    <edge id=":hne_0" function="internal">
        <lane id=":hne_0_0" index="0" speed="6.08" length="7.74" shape="401.60,2496.80 401.30,2498.90 400.40,2500.40 398.90,2501.30 396.80,2501.60"/>
    </edge>
    <edge id=":hne_1" function="internal">
        <lane id=":hne_1_0" index="0" speed="3.90" length="2.58" shape="396.80,2498.40 397.50,2498.30 398.00,2498.00 398.30,2497.50 398.40,2496.80"/>
    </edge>
    <edge id=":hs_0" function="internal">
        <lane id=":hs_0_0" index="0" speed="18.05" length="8.81" shape="195.20,-1396.00 195.70,-1398.46 196.80,-1400.00 197.90,-1401.54 198.40,-1404.00"/>
    </edge>
    <edge id=":hs_1" function="internal">
        <lane id=":hs_1_0" index="0" speed="18.05" length="8.40" shape="201.60,-1404.00 202.10,-1401.54 203.20,-1400.00 204.30,-1398.46 204.80,-1396.00"/>
        <lane id=":hs_1_1" index="1" speed="18.05" length="8.40" shape="201.60,-1404.00 201.60,-1396.00"/>
    </edge>
    <edge id=":hsa_0" function="internal">
        <lane id=":hsa_0_0" index="0" speed="13.89" length="14.40" shape="198.40,-1592.80 198.40,-1607.20"/>
    </edge>
    <edge id=":hsa_1" function="internal">
        <lane id=":hsa_1_0" index="0" speed="8.00" length="4.07" shape="198.40,-1592.80 198.95,-1596.65 199.04,-1596.80"/>
    </edge>
    <edge id=":hsa_2" function="internal">
        <lane id=":hsa_2_0" index="0" speed="3.65" length="1.44" shape="198.40,-1592.80 199.20,-1594.00"/>
    </edge>
    <edge id=":hsa_9" function="internal">
        <lane id=":hsa_9_0" index="0" speed="8.00" length="10.13" shape="199.04,-1596.80 200.60,-1599.40 203.35,-1601.05 207.20,-1601.60"/>
    </edge>
    <edge id=":hsa_10" function="internal">
        <lane id=":hsa_10_0" index="0" speed="3.65" length="3.23" shape="199.20,-1594.00 200.00,-1594.40 200.80,-1594.00 201.60,-1592.80"/>
    </edge>
    <edge id=":hsa_3" function="internal">
        <lane id=":hsa_3_0" index="0" speed="6.51" length="9.03" shape="207.20,-1598.40 204.75,-1598.05 203.00,-1597.00 201.95,-1595.25 201.60,-1592.80"/>
    </edge>
    <edge id=":hsa_4" function="internal">
        <lane id=":hsa_4_0" index="0" speed="8.00" length="14.19" shape="207.20,-1598.40 203.35,-1598.95 200.60,-1600.60 198.95,-1603.35 198.40,-1607.20"/>
    </edge>
    <edge id=":hsa_5" function="internal">
        <lane id=":hsa_5_0" index="0" speed="3.65" length="4.67" shape="207.20,-1598.40 206.00,-1599.20 205.60,-1600.00 206.00,-1600.80 207.20,-1601.60"/>
    </edge>
    <edge id=":hsa_6" function="internal">
        <lane id=":hsa_6_0" index="0" speed="6.51" length="9.03" shape="201.60,-1607.20 201.95,-1604.75 203.00,-1603.00 204.75,-1601.95 207.20,-1601.60"/>
    </edge>
    <edge id=":hsa_7" function="internal">
        <lane id=":hsa_7_0" index="0" speed="13.89" length="14.40" shape="201.60,-1607.20 201.60,-1592.80"/>
    </edge>
    <edge id=":hsa_8" function="internal">
        <lane id=":hsa_8_0" index="0" speed="3.65" length="1.44" shape="201.60,-1607.20 200.80,-1606.00"/>
    </edge>
    <edge id=":hsa_11" function="internal">
        <lane id=":hsa_11_0" index="0" speed="3.65" length="3.23" shape="200.80,-1606.00 200.00,-1605.60 199.20,-1606.00 198.40,-1607.20"/>
    </edge>
    <edge id=":hsb_0" function="internal">
        <lane id=":hsb_0_0" index="0" speed="6.08" length="7.74" shape="501.60,-1603.20 501.30,-1601.10 500.40,-1599.60 498.90,-1598.70 496.80,-1598.40"/>
    </edge>
    <edge id=":hsb_1" function="internal">
        <lane id=":hsb_1_0" index="0" speed="3.90" length="2.58" shape="496.80,-1601.60 497.50,-1601.70 498.00,-1602.00 498.30,-1602.50 498.40,-1603.20"/>
    </edge>
    <edge id=":hsc_0" function="internal">
        <lane id=":hsc_0_0" index="0" speed="3.90" length="2.58" shape="498.40,-1896.80 498.30,-1897.50 498.00,-1898.00 497.50,-1898.30 496.80,-1898.40"/>
    </edge>
    <edge id=":hsc_1" function="internal">
        <lane id=":hsc_1_0" index="0" speed="6.08" length="7.74" shape="496.80,-1901.60 498.90,-1901.30 500.40,-1900.40 501.30,-1898.90 501.60,-1896.80"/>
    </edge>
    <edge id=":hse_0" function="internal">
        <lane id=":hse_0_0" index="0" speed="6.08" length="7.74" shape="198.40,-1896.80 198.70,-1898.90 199.60,-1900.40 201.10,-1901.30 203.20,-1901.60"/>
    </edge>
    <edge id=":hse_1" function="internal">
        <lane id=":hse_1_0" index="0" speed="3.90" length="2.58" shape="203.20,-1898.40 202.50,-1898.30 202.00,-1898.00 201.70,-1897.50 201.60,-1896.80"/>
    </edge>
    <edge id=":hwa_0" function="internal">
        <lane id=":hwa_0_0" index="0" speed="6.51" length="9.03" shape="-1701.60,407.20 -1701.95,404.75 -1703.00,403.00 -1704.75,401.95 -1707.20,401.60"/>
    </edge>
    <edge id=":hwa_1" function="internal">
        <lane id=":hwa_1_0" index="0" speed="13.89" length="14.40" shape="-1701.60,407.20 -1701.60,392.80"/>
    </edge>
    <edge id=":hwa_2" function="internal">
        <lane id=":hwa_2_0" index="0" speed="3.65" length="1.44" shape="-1701.60,407.20 -1700.80,406.00"/>
    </edge>
    <edge id=":hwa_9" function="internal">
        <lane id=":hwa_9_0" index="0" speed="3.65" length="3.23" shape="-1700.80,406.00 -1700.00,405.60 -1699.20,406.00 -1698.40,407.20"/>
    </edge>
    <edge id=":hwa_3" function="internal">
        <lane id=":hwa_3_0" index="0" speed="13.89" length="14.40" shape="-1698.40,392.80 -1698.40,407.20"/>
    </edge>
    <edge id=":hwa_4" function="internal">
        <lane id=":hwa_4_0" index="0" speed="8.00" length="4.07" shape="-1698.40,392.80 -1698.95,396.65 -1699.04,396.80"/>
    </edge>
    <edge id=":hwa_5" function="internal">
        <lane id=":hwa_5_0" index="0" speed="3.65" length="1.44" shape="-1698.40,392.80 -1699.20,394.00"/>
    </edge>
    <edge id=":hwa_10" function="internal">
        <lane id=":hwa_10_0" index="0" speed="8.00" length="10.13" shape="-1699.04,396.80 -1700.60,399.40 -1703.35,401.05 -1707.20,401.60"/>
    </edge>
    <edge id=":hwa_11" function="internal">
        <lane id=":hwa_11_0" index="0" speed="3.65" length="3.23" shape="-1699.20,394.00 -1700.00,394.40 -1700.80,394.00 -1701.60,392.80"/>
    </edge>
    <edge id=":hwa_6" function="internal">
        <lane id=":hwa_6_0" index="0" speed="6.51" length="9.03" shape="-1707.20,398.40 -1704.75,398.05 -1703.00,397.00 -1701.95,395.25 -1701.60,392.80"/>
    </edge>
    <edge id=":hwa_7" function="internal">
        <lane id=":hwa_7_0" index="0" speed="8.00" length="14.19" shape="-1707.20,398.40 -1703.35,398.95 -1700.60,400.60 -1698.95,403.35 -1698.40,407.20"/>
    </edge>
    <edge id=":hwa_8" function="internal">
        <lane id=":hwa_8_0" index="0" speed="3.65" length="4.67" shape="-1707.20,398.40 -1706.00,399.20 -1705.60,400.00 -1706.00,400.80 -1707.20,401.60"/>
    </edge>
    <edge id=":hwb_0" function="internal">
        <lane id=":hwb_0_0" index="0" speed="6.08" length="7.74" shape="-2001.60,403.20 -2001.30,401.10 -2000.40,399.60 -1998.90,398.70 -1996.80,398.40"/>
    </edge>
    <edge id=":hwb_1" function="internal">
        <lane id=":hwb_1_0" index="0" speed="3.90" length="2.58" shape="-1996.80,401.60 -1997.50,401.70 -1998.00,402.00 -1998.30,402.50 -1998.40,403.20"/>
    </edge>
    <edge id=":hwc_0" function="internal">
        <lane id=":hwc_0_0" index="0" speed="6.08" length="7.74" shape="-1996.80,701.60 -1998.90,701.30 -2000.40,700.40 -2001.30,698.90 -2001.60,696.80"/>
    </edge>
    <edge id=":hwc_1" function="internal">
        <lane id=":hwc_1_0" index="0" speed="3.90" length="2.58" shape="-1998.40,696.80 -1998.30,697.50 -1998.00,698.00 -1997.50,698.30 -1996.80,698.40"/>
    </edge>
    <edge id=":hwe_0" function="internal">
        <lane id=":hwe_0_0" index="0" speed="6.08" length="7.74" shape="-1698.40,696.80 -1698.70,698.90 -1699.60,700.40 -1701.10,701.30 -1703.20,701.60"/>
    </edge>
    <edge id=":hwe_1" function="internal">
        <lane id=":hwe_1_0" index="0" speed="3.90" length="2.58" shape="-1703.20,698.40 -1702.50,698.30 -1702.00,698.00 -1701.70,697.50 -1701.60,696.80"/>
    </edge>
    <edge id=":hwf_0" function="internal">
        <lane id=":hwf_0_0" index="0" speed="18.05" length="8.81" shape="-4996.00,204.80 -4998.46,204.30 -5000.00,203.20 -5001.54,202.10 -5004.00,201.60"/>
    </edge>
    <edge id=":hwf_1" function="internal">
        <lane id=":hwf_1_0" index="0" speed="18.05" length="8.40" shape="-5004.00,198.40 -5001.54,197.90 -5000.00,196.80 -4998.46,195.70 -4996.00,195.20"/>
        <lane id=":hwf_1_1" index="1" speed="18.05" length="8.40" shape="-5004.00,198.40 -4996.00,198.40"/>
    </edge>
    <edge id=":hwm_0" function="internal">
        <lane id=":hwm_0_0" index="0" speed="6.51" length="9.03" shape="-1701.60,210.40 -1701.95,207.95 -1703.00,206.20 -1704.75,205.15 -1707.20,204.80"/>
    </edge>
    <edge id=":hwm_1" function="internal">
        <lane id=":hwm_1_0" index="0" speed="8.67" length="16.85" shape="-1701.60,210.40 -1701.05,205.15 -1699.40,201.40 -1696.65,199.15 -1692.80,198.40"/>
    </edge>
    <edge id=":hwm_2" function="internal">
        <lane id=":hwm_2_0" index="0" speed="3.65" length="4.67" shape="-1701.60,210.40 -1700.80,209.20 -1700.00,208.80 -1699.20,209.20 -1698.40,210.40"/>
    </edge>
    <edge id=":hwm_3" function="internal">
        <lane id=":hwm_3_0" index="0" speed="6.51" length="9.03" shape="-1692.80,204.80 -1695.25,205.15 -1697.00,206.20 -1698.05,207.95 -1698.40,210.40"/>
    </edge>
    <edge id=":hwm_4" function="internal">
        <lane id=":hwm_4_0" index="0" speed="22.22" length="14.40" shape="-1692.80,204.80 -1707.20,204.80"/>
        <lane id=":hwm_4_1" index="1" speed="22.22" length="14.40" shape="-1692.80,201.60 -1707.20,201.60"/>
    </edge>
    <edge id=":hwm_6" function="internal">
        <lane id=":hwm_6_0" index="0" speed="3.65" length="1.44" shape="-1692.80,201.60 -1694.00,200.80"/>
    </edge>
    <edge id=":hwm_11" function="internal">
        <lane id=":hwm_11_0" index="0" speed="3.65" length="3.23" shape="-1694.00,200.80 -1694.40,200.00 -1694.00,199.20 -1692.80,198.40"/>
    </edge>
    <edge id=":hwm_7" function="internal">
        <lane id=":hwm_7_0" index="0" speed="22.22" length="14.40" shape="-1707.20,195.20 -1692.80,195.20"/>
        <lane id=":hwm_7_1" index="1" speed="22.22" length="14.40" shape="-1707.20,198.40 -1692.80,198.40"/>
    </edge>
    <edge id=":hwm_9" function="internal">
        <lane id=":hwm_9_0" index="0" speed="8.67" length="3.71" shape="-1707.20,198.40 -1703.56,199.11"/>
    </edge>
    <edge id=":hwm_10" function="internal">
        <lane id=":hwm_10_0" index="0" speed="3.65" length="1.44" shape="-1707.20,198.40 -1706.00,199.20"/>
    </edge>
    <edge id=":hwm_12" function="internal">
        <lane id=":hwm_12_0" index="0" speed="8.67" length="13.14" shape="-1703.56,199.11 -1703.35,199.15 -1700.60,201.40 -1698.95,205.15 -1698.40,210.40"/>
    </edge>
    <edge id=":hwm_13" function="internal">
        <lane id=":hwm_13_0" index="0" speed="3.65" length="3.23" shape="-1706.00,199.20 -1705.60,200.00 -1706.00,200.80 -1707.20,201.60"/>
    </edge>
    <edge id=":hxa_0" function="internal">
        <lane id=":hxa_0_0" index="0" speed="13.89" length="14.40" shape="-5192.80,201.60 -5207.20,201.60"/>
    </edge>
    <edge id=":hxa_1" function="internal">
        <lane id=":hxa_1_0" index="0" speed="8.00" length="4.07" shape="-5192.80,201.60 -5196.65,201.05 -5196.80,200.96"/>
    </edge>
    <edge id=":hxa_2" function="internal">
        <lane id=":hxa_2_0" index="0" speed="3.65" length="1.44" shape="-5192.80,201.60 -5194.00,200.80"/>
    </edge>
    <edge id=":hxa_9" function="internal">
        <lane id=":hxa_9_0" index="0" speed="8.00" length="10.13" shape="-5196.80,200.96 -5199.40,199.40 -5201.05,196.65 -5201.60,192.80"/>
    </edge>
    <edge id=":hxa_10" function="internal">
        <lane id=":hxa_10_0" index="0" speed="3.65" length="3.23" shape="-5194.00,200.80 -5194.40,200.00 -5194.00,199.20 -5192.80,198.40"/>
    </edge>
    <edge id=":hxa_3" function="internal">
        <lane id=":hxa_3_0" index="0" speed="6.51" length="9.03" shape="-5198.40,192.80 -5198.05,195.25 -5197.00,197.00 -5195.25,198.05 -5192.80,198.40"/>
    </edge>
    <edge id=":hxa_4" function="internal">
        <lane id=":hxa_4_0" index="0" speed="8.00" length="14.19" shape="-5198.40,192.80 -5198.95,196.65 -5200.60,199.40 -5203.35,201.05 -5207.20,201.60"/>
    </edge>
    <edge id=":hxa_5" function="internal">
        <lane id=":hxa_5_0" index="0" speed="3.65" length="4.67" shape="-5198.40,192.80 -5199.20,194.00 -5200.00,194.40 -5200.80,194.00 -5201.60,192.80"/>
    </edge>
    <edge id=":hxa_6" function="internal">
        <lane id=":hxa_6_0" index="0" speed="6.51" length="9.03" shape="-5207.20,198.40 -5204.75,198.05 -5203.00,197.00 -5201.95,195.25 -5201.60,192.80"/>
    </edge>
    <edge id=":hxa_7" function="internal">
        <lane id=":hxa_7_0" index="0" speed="13.89" length="14.40" shape="-5207.20,198.40 -5192.80,198.40"/>
    </edge>
    <edge id=":hxa_8" function="internal">
        <lane id=":hxa_8_0" index="0" speed="3.65" length="1.44" shape="-5207.20,198.40 -5206.00,199.20"/>
    </edge>
    <edge id=":hxa_11" function="internal">
        <lane id=":hxa_11_0" index="0" speed="3.65" length="3.23" shape="-5206.00,199.20 -5205.60,200.00 -5206.00,200.80 -5207.20,201.60"/>
    </edge>
    <edge id=":hxb_0" function="internal">
        <lane id=":hxb_0_0" index="0" speed="3.90" length="2.58" shape="-5201.60,-96.80 -5201.70,-97.50 -5202.00,-98.00 -5202.50,-98.30 -5203.20,-98.40"/>
    </edge>
    <edge id=":hxb_1" function="internal">
        <lane id=":hxb_1_0" index="0" speed="6.08" length="7.74" shape="-5203.20,-101.60 -5201.10,-101.30 -5199.60,-100.40 -5198.70,-98.90 -5198.40,-96.80"/>
    </edge>
    <edge id=":hxc_0" function="internal">
        <lane id=":hxc_0_0" index="0" speed="6.08" length="7.74" shape="-5501.60,-96.80 -5501.30,-98.90 -5500.40,-100.40 -5498.90,-101.30 -5496.80,-101.60"/>
    </edge>
    <edge id=":hxc_1" function="internal">
        <lane id=":hxc_1_0" index="0" speed="3.90" length="2.58" shape="-5496.80,-98.40 -5497.50,-98.30 -5498.00,-98.00 -5498.30,-97.50 -5498.40,-96.80"/>
    </edge>
    <edge id=":hxe_0" function="internal">
        <lane id=":hxe_0_0" index="0" speed="6.08" length="7.74" shape="-5496.80,201.60 -5498.90,201.30 -5500.40,200.40 -5501.30,198.90 -5501.60,196.80"/>
    </edge>
    <edge id=":hxe_1" function="internal">
        <lane id=":hxe_1_0" index="0" speed="3.90" length="2.58" shape="-5498.40,196.80 -5498.30,197.50 -5498.00,198.00 -5497.50,198.30 -5496.80,198.40"/>
    </edge>
    <edge id=":hya_0" function="internal">
        <lane id=":hya_0_0" index="0" speed="6.51" length="9.03" shape="5798.40,407.20 5798.05,404.75 5797.00,403.00 5795.25,401.95 5792.80,401.60"/>
    </edge>
    <edge id=":hya_1" function="internal">
        <lane id=":hya_1_0" index="0" speed="8.00" length="14.19" shape="5798.40,407.20 5798.95,403.35 5800.60,400.60 5803.35,398.95 5807.20,398.40"/>
    </edge>
    <edge id=":hya_2" function="internal">
        <lane id=":hya_2_0" index="0" speed="3.65" length="4.67" shape="5798.40,407.20 5799.20,406.00 5800.00,405.60 5800.80,406.00 5801.60,407.20"/>
    </edge>
    <edge id=":hya_3" function="internal">
        <lane id=":hya_3_0" index="0" speed="6.51" length="9.03" shape="5807.20,401.60 5804.75,401.95 5803.00,403.00 5801.95,404.75 5801.60,407.20"/>
    </edge>
    <edge id=":hya_4" function="internal">
        <lane id=":hya_4_0" index="0" speed="13.89" length="14.40" shape="5807.20,401.60 5792.80,401.60"/>
    </edge>
    <edge id=":hya_5" function="internal">
        <lane id=":hya_5_0" index="0" speed="3.65" length="1.44" shape="5807.20,401.60 5806.00,400.80"/>
    </edge>
    <edge id=":hya_9" function="internal">
        <lane id=":hya_9_0" index="0" speed="3.65" length="3.23" shape="5806.00,400.80 5805.60,400.00 5806.00,399.20 5807.20,398.40"/>
    </edge>
    <edge id=":hya_6" function="internal">
        <lane id=":hya_6_0" index="0" speed="13.89" length="14.40" shape="5792.80,398.40 5807.20,398.40"/>
    </edge>
    <edge id=":hya_7" function="internal">
        <lane id=":hya_7_0" index="0" speed="8.00" length="4.07" shape="5792.80,398.40 5796.65,398.95 5796.80,399.04"/>
    </edge>
    <edge id=":hya_8" function="internal">
        <lane id=":hya_8_0" index="0" speed="3.65" length="1.44" shape="5792.80,398.40 5794.00,399.20"/>
    </edge>
    <edge id=":hya_10" function="internal">
        <lane id=":hya_10_0" index="0" speed="8.00" length="10.13" shape="5796.80,399.04 5799.40,400.60 5801.05,403.35 5801.60,407.20"/>
    </edge>
    <edge id=":hya_11" function="internal">
        <lane id=":hya_11_0" index="0" speed="3.65" length="3.23" shape="5794.00,399.20 5794.40,400.00 5794.00,400.80 5792.80,401.60"/>
    </edge>
    <edge id=":hyb_0" function="internal">
        <lane id=":hyb_0_0" index="0" speed="6.08" length="7.74" shape="5803.20,701.60 5801.10,701.30 5799.60,700.40 5798.70,698.90 5798.40,696.80"/>
    </edge>
    <edge id=":hyb_1" function="internal">
        <lane id=":hyb_1_0" index="0" speed="3.90" length="2.58" shape="5801.60,696.80 5801.70,697.50 5802.00,698.00 5802.50,698.30 5803.20,698.40"/>
    </edge>
    <edge id=":hyc_0" function="internal">
        <lane id=":hyc_0_0" index="0" speed="6.08" length="7.74" shape="6101.60,696.80 6101.30,698.90 6100.40,700.40 6098.90,701.30 6096.80,701.60"/>
    </edge>
    <edge id=":hyc_1" function="internal">
        <lane id=":hyc_1_0" index="0" speed="3.90" length="2.58" shape="6096.80,698.40 6097.50,698.30 6098.00,698.00 6098.30,697.50 6098.40,696.80"/>
    </edge>
    <edge id=":hye_0" function="internal">
        <lane id=":hye_0_0" index="0" speed="3.90" length="2.58" shape="6098.40,403.20 6098.30,402.50 6098.00,402.00 6097.50,401.70 6096.80,401.60"/>
    </edge>
    <edge id=":hye_1" function="internal">
        <lane id=":hye_1_0" index="0" speed="6.08" length="7.74" shape="6096.80,398.40 6098.90,398.70 6100.40,399.60 6101.30,401.10 6101.60,403.20"/>
    </edge>
    <edge id=":re_0" function="internal">
        <lane id=":re_0_0" index="0" speed="15.10" length="21.30" shape="1006.65,404.80 1003.84,405.57 1000.07,407.89 995.33,411.75 989.64,417.15"/>
    </edge>
    <edge id=":re_1" function="internal">
        <lane id=":re_1_0" index="0" speed="18.05" length="26.10" shape="1006.65,404.80 980.55,404.80"/>
        <lane id=":re_1_1" index="1" speed="18.05" length="26.10" shape="1006.65,401.60 980.55,401.60"/>
    </edge>
    <edge id=":re_3" function="internal">
        <lane id=":re_3_0" index="0" speed="16.74" length="3.39" shape="1006.65,401.60 1003.34,400.88"/>
    </edge>
    <edge id=":re_4" function="internal">
        <lane id=":re_4_0" index="0" speed="3.65" length="1.44" shape="1006.65,401.60 1005.45,400.80"/>
    </edge>
    <edge id=":re_18" function="internal">
        <lane id=":re_18_0" index="0" speed="16.74" length="22.87" shape="1003.34,400.88 1002.56,400.71 997.61,398.04 991.79,393.60 985.11,387.38"/>
    </edge>
    <edge id=":re_19" function="internal">
        <lane id=":re_19_0" index="0" speed="3.65" length="3.23" shape="1005.45,400.80 1005.05,400.00 1005.45,399.20 1006.65,398.40"/>
    </edge>
    <edge id=":re_5" function="internal">
        <lane id=":re_5_0" index="0" speed="15.10" length="21.30" shape="989.64,382.85 995.33,388.25 1000.07,392.11 1003.84,394.43 1006.65,395.20"/>
    </edge>
    <edge id=":re_6" function="internal">
        <lane id=":re_6_0" index="0" speed="12.13" length="33.95" shape="987.38,385.11 992.96,392.56 994.82,400.00 992.96,407.44 987.38,414.89"/>
    </edge>
    <edge id=":re_7" function="internal">
        <lane id=":re_7_0" index="0" speed="8.14" length="6.43" shape="987.38,385.11 990.66,390.65"/>
    </edge>
    <edge id=":re_8" function="internal">
        <lane id=":re_8_0" index="0" speed="3.65" length="1.44" shape="987.38,385.11 987.66,386.53"/>
    </edge>
    <edge id=":re_20" function="internal">
        <lane id=":re_20_0" index="0" speed="8.14" length="17.13" shape="990.66,390.65 990.31,395.99 986.78,400.01 980.55,401.60"/>
    </edge>
    <edge id=":re_21" function="internal">
        <lane id=":re_21_0" index="0" speed="3.65" length="3.23" shape="987.66,386.53 987.38,387.38 986.53,387.66 985.11,387.38"/>
    </edge>
    <edge id=":re_9" function="internal">
        <lane id=":re_9_0" index="0" speed="5.47" length="9.74" shape="980.55,395.20 983.64,394.85 985.06,393.81 984.79,392.07 982.85,389.64"/>
    </edge>
    <edge id=":re_10" function="internal">
        <lane id=":re_10_0" index="0" speed="18.05" length="26.10" shape="980.55,395.20 1006.65,395.20"/>
        <lane id=":re_10_1" index="1" speed="18.05" length="26.10" shape="980.55,398.40 1006.65,398.40"/>
    </edge>
    <edge id=":re_12" function="internal">
        <lane id=":re_12_0" index="0" speed="8.14" length="2.95" shape="980.55,398.40 983.40,399.13"/>
    </edge>
    <edge id=":re_13" function="internal">
        <lane id=":re_13_0" index="0" speed="3.65" length="1.44" shape="980.55,398.40 981.75,399.20"/>
    </edge>
    <edge id=":re_22" function="internal">
        <lane id=":re_22_0" index="0" speed="8.14" length="20.62" shape="983.40,399.13 986.78,399.99 990.31,404.01 990.66,409.35 987.38,414.89"/>
    </edge>
    <edge id=":re_23" function="internal">
        <lane id=":re_23_0" index="0" speed="3.65" length="3.23" shape="981.75,399.20 982.15,400.00 981.75,400.80 980.55,401.60"/>
    </edge>
    <edge id=":re_14" function="internal">
        <lane id=":re_14_0" index="0" speed="5.47" length="9.74" shape="982.85,410.36 984.79,407.93 985.06,406.19 983.64,405.15 980.55,404.80"/>
    </edge>
    <edge id=":re_15" function="internal">
        <lane id=":re_15_0" index="0" speed="10.71" length="26.26" shape="982.85,410.36 987.73,404.19 989.73,398.30 988.86,392.70 985.11,387.38"/>
    </edge>
    <edge id=":re_16" function="internal">
        <lane id=":re_16_0" index="0" speed="16.74" length="3.87" shape="985.11,412.62 987.94,409.99"/>
    </edge>
    <edge id=":re_17" function="internal">
        <lane id=":re_17_0" index="0" speed="3.65" length="1.30" shape="985.11,412.62 986.39,412.37"/>
    </edge>
    <edge id=":re_24" function="internal">
        <lane id=":re_24_0" index="0" speed="16.74" length="22.39" shape="987.94,409.99 991.79,406.40 997.61,401.96 1002.56,399.29 1006.65,398.40"/>
    </edge>
    <edge id=":re_25" function="internal">
        <lane id=":re_25_0" index="0" speed="3.65" length="3.37" shape="986.39,412.37 986.53,412.34 987.38,412.62 987.66,413.47 987.38,414.89"/>
    </edge>
    <edge id=":rn_0" function="internal">
        <lane id=":rn_0_0" index="0" speed="15.10" length="21.30" shape="395.20,1006.65 394.43,1003.84 392.11,1000.07 388.25,995.33 382.85,989.64"/>
    </edge>
    <edge id=":rn_1" function="internal">
        <lane id=":rn_1_0" index="0" speed="18.05" length="26.10" shape="395.20,1006.65 395.20,980.55"/>
        <lane id=":rn_1_1" index="1" speed="18.05" length="26.10" shape="398.40,1006.65 398.40,980.55"/>
    </edge>
    <edge id=":rn_3" function="internal">
        <lane id=":rn_3_0" index="0" speed="16.86" length="3.90" shape="398.40,1006.65 399.12,1002.81"/>
    </edge>
    <edge id=":rn_4" function="internal">
        <lane id=":rn_4_0" index="0" speed="3.65" length="1.44" shape="398.40,1006.65 399.20,1005.45"/>
    </edge>
    <edge id=":rn_18" function="internal">
        <lane id=":rn_18_0" index="0" speed="16.86" length="22.73" shape="399.12,1002.81 399.63,1000.06 402.86,994.78 407.42,990.06 412.62,985.11"/>
    </edge>
    <edge id=":rn_19" function="internal">
        <lane id=":rn_19_0" index="0" speed="3.65" length="3.23" shape="399.20,1005.45 400.00,1005.05 400.80,1005.45 401.60,1006.65"/>
    </edge>
    <edge id=":rn_5" function="internal">
        <lane id=":rn_5_0" index="0" speed="15.10" length="21.30" shape="417.15,989.64 411.75,995.33 407.89,1000.07 405.57,1003.84 404.80,1006.65"/>
    </edge>
    <edge id=":rn_6" function="internal">
        <lane id=":rn_6_0" index="0" speed="12.13" length="33.95" shape="414.89,987.38 407.44,992.96 400.00,994.82 392.56,992.96 385.11,987.38"/>
    </edge>
    <edge id=":rn_7" function="internal">
        <lane id=":rn_7_0" index="0" speed="8.14" length="6.43" shape="414.89,987.38 409.35,990.66"/>
    </edge>
    <edge id=":rn_8" function="internal">
        <lane id=":rn_8_0" index="0" speed="3.65" length="1.44" shape="414.89,987.38 413.47,987.66"/>
    </edge>
    <edge id=":rn_20" function="internal">
        <lane id=":rn_20_0" index="0" speed="8.14" length="17.13" shape="409.35,990.66 404.01,990.31 399.99,986.78 398.40,980.55"/>
    </edge>
    <edge id=":rn_21" function="internal">
        <lane id=":rn_21_0" index="0" speed="3.65" length="3.23" shape="413.47,987.66 412.62,987.38 412.34,986.53 412.62,985.11"/>
    </edge>
    <edge id=":rn_9" function="internal">
        <lane id=":rn_9_0" index="0" speed="5.47" length="9.74" shape="404.80,980.55 405.15,983.64 406.19,985.06 407.93,984.79 410.36,982.85"/>
    </edge>
    <edge id=":rn_10" function="internal">
        <lane id=":rn_10_0" index="0" speed="18.05" length="26.10" shape="404.80,980.55 404.80,1006.65"/>
        <lane id=":rn_10_1" index="1" speed="18.05" length="26.10" shape="401.60,980.55 401.60,1006.65"/>
    </edge>
    <edge id=":rn_12" function="internal">
        <lane id=":rn_12_0" index="0" speed="8.14" length="2.95" shape="401.60,980.55 400.87,983.40"/>
    </edge>
    <edge id=":rn_13" function="internal">
        <lane id=":rn_13_0" index="0" speed="3.65" length="1.44" shape="401.60,980.55 400.80,981.75"/>
    </edge>
    <edge id=":rn_22" function="internal">
        <lane id=":rn_22_0" index="0" speed="8.14" length="20.62" shape="400.87,983.40 400.01,986.78 395.99,990.31 390.65,990.66 385.11,987.38"/>
    </edge>
    <edge id=":rn_23" function="internal">
        <lane id=":rn_23_0" index="0" speed="3.65" length="3.23" shape="400.80,981.75 400.00,982.15 399.20,981.75 398.40,980.55"/>
    </edge>
    <edge id=":rn_14" function="internal">
        <lane id=":rn_14_0" index="0" speed="5.47" length="9.74" shape="389.64,982.85 392.07,984.79 393.81,985.06 394.85,983.64 395.20,980.55"/>
    </edge>
    <edge id=":rn_15" function="internal">
        <lane id=":rn_15_0" index="0" speed="10.71" length="26.26" shape="389.64,982.85 395.81,987.73 401.70,989.73 407.30,988.86 412.62,985.11"/>
    </edge>
    <edge id=":rn_16" function="internal">
        <lane id=":rn_16_0" index="0" speed="16.74" length="3.87" shape="387.38,985.11 390.01,987.94"/>
    </edge>
    <edge id=":rn_17" function="internal">
        <lane id=":rn_17_0" index="0" speed="3.65" length="1.30" shape="387.38,985.11 387.63,986.39"/>
    </edge>
    <edge id=":rn_24" function="internal">
        <lane id=":rn_24_0" index="0" speed="16.74" length="22.39" shape="390.01,987.94 393.60,991.79 398.04,997.61 400.71,1002.56 401.60,1006.65"/>
    </edge>
    <edge id=":rn_25" function="internal">
        <lane id=":rn_25_0" index="0" speed="3.65" length="3.37" shape="387.63,986.39 387.66,986.53 387.38,987.38 386.53,987.66 385.11,987.38"/>
    </edge>
    <edge id=":rs_0" function="internal">
        <lane id=":rs_0_0" index="0" speed="5.47" length="9.74" shape="195.20,-380.55 194.85,-383.64 193.81,-385.06 192.07,-384.79 189.64,-382.85"/>
    </edge>
    <edge id=":rs_1" function="internal">
        <lane id=":rs_1_0" index="0" speed="18.05" length="26.10" shape="195.20,-380.55 195.20,-406.65"/>
        <lane id=":rs_1_1" index="1" speed="18.05" length="26.10" shape="198.40,-380.55 198.40,-406.65"/>
    </edge>
    <edge id=":rs_3" function="internal">
        <lane id=":rs_3_0" index="0" speed="8.14" length="2.95" shape="198.40,-380.55 199.13,-383.40"/>
    </edge>
    <edge id=":rs_4" function="internal">
        <lane id=":rs_4_0" index="0" speed="3.65" length="1.44" shape="198.40,-380.55 199.20,-381.75"/>
    </edge>
    <edge id=":rs_18" function="internal">
        <lane id=":rs_18_0" index="0" speed="8.14" length="20.62" shape="199.13,-383.40 199.99,-386.78 204.01,-390.31 209.35,-390.66 214.89,-387.38"/>
    </edge>
    <edge id=":rs_19" function="internal">
        <lane id=":rs_19_0" index="0" speed="3.65" length="3.23" shape="199.20,-381.75 200.00,-382.15 200.80,-381.75 201.60,-380.55"/>
    </edge>
    <edge id=":rs_5" function="internal">
        <lane id=":rs_5_0" index="0" speed="5.47" length="9.74" shape="210.36,-382.85 207.93,-384.79 206.19,-385.06 205.15,-383.64 204.80,-380.55"/>
    </edge>
    <edge id=":rs_6" function="internal">
        <lane id=":rs_6_0" index="0" speed="10.71" length="26.26" shape="210.36,-382.85 204.19,-387.73 198.30,-389.73 192.70,-388.86 187.38,-385.11"/>
    </edge>
    <edge id=":rs_7" function="internal">
        <lane id=":rs_7_0" index="0" speed="16.74" length="3.87" shape="212.62,-385.11 209.99,-387.94"/>
    </edge>
    <edge id=":rs_8" function="internal">
        <lane id=":rs_8_0" index="0" speed="3.65" length="1.30" shape="212.62,-385.11 212.37,-386.39"/>
    </edge>
    <edge id=":rs_20" function="internal">
        <lane id=":rs_20_0" index="0" speed="16.74" length="22.39" shape="209.99,-387.94 206.40,-391.79 201.96,-397.61 199.29,-402.56 198.40,-406.65"/>
    </edge>
    <edge id=":rs_21" function="internal">
        <lane id=":rs_21_0" index="0" speed="3.65" length="3.37" shape="212.37,-386.39 212.34,-386.53 212.62,-387.38 213.47,-387.66 214.89,-387.38"/>
    </edge>
    <edge id=":rs_9" function="internal">
        <lane id=":rs_9_0" index="0" speed="15.10" length="21.30" shape="204.80,-406.65 205.57,-403.84 207.89,-400.07 211.75,-395.33 217.15,-389.64"/>
    </edge>
    <edge id=":rs_10" function="internal">
        <lane id=":rs_10_0" index="0" speed="18.05" length="26.10" shape="204.80,-406.65 204.80,-380.55"/>
        <lane id=":rs_10_1" index="1" speed="18.05" length="26.10" shape="201.60,-406.65 201.60,-380.55"/>
    </edge>
    <edge id=":rs_12" function="internal">
        <lane id=":rs_12_0" index="0" speed="16.74" length="3.39" shape="201.60,-406.65 200.88,-403.34"/>
    </edge>
    <edge id=":rs_13" function="internal">
        <lane id=":rs_13_0" index="0" speed="3.65" length="1.44" shape="201.60,-406.65 200.80,-405.45"/>
    </edge>
    <edge id=":rs_22" function="internal">
        <lane id=":rs_22_0" index="0" speed="16.74" length="22.87" shape="200.88,-403.34 200.71,-402.56 198.04,-397.61 193.60,-391.79 187.38,-385.11"/>
    </edge>
    <edge id=":rs_23" function="internal">
        <lane id=":rs_23_0" index="0" speed="3.65" length="3.23" shape="200.80,-405.45 200.00,-405.05 199.20,-405.45 198.40,-406.65"/>
    </edge>
    <edge id=":rs_14" function="internal">
        <lane id=":rs_14_0" index="0" speed="15.10" length="21.30" shape="182.85,-389.64 188.25,-395.33 192.11,-400.07 194.43,-403.84 195.20,-406.65"/>
    </edge>
    <edge id=":rs_15" function="internal">
        <lane id=":rs_15_0" index="0" speed="12.13" length="33.95" shape="185.11,-387.38 192.56,-392.96 200.00,-394.82 207.44,-392.96 214.89,-387.38"/>
    </edge>
    <edge id=":rs_16" function="internal">
        <lane id=":rs_16_0" index="0" speed="8.14" length="6.43" shape="185.11,-387.38 190.65,-390.66"/>
    </edge>
    <edge id=":rs_17" function="internal">
        <lane id=":rs_17_0" index="0" speed="3.65" length="1.44" shape="185.11,-387.38 186.53,-387.66"/>
    </edge>
    <edge id=":rs_24" function="internal">
        <lane id=":rs_24_0" index="0" speed="8.14" length="17.13" shape="190.65,-390.66 195.99,-390.31 200.01,-386.78 201.60,-380.55"/>
    </edge>
    <edge id=":rs_25" function="internal">
        <lane id=":rs_25_0" index="0" speed="3.65" length="3.23" shape="186.53,-387.66 187.38,-387.38 187.66,-386.53 187.38,-385.11"/>
    </edge>
    <edge id=":rw_0" function="internal">
        <lane id=":rw_0_0" index="0" speed="15.10" length="21.30" shape="-389.64,217.15 -395.33,211.75 -400.07,207.89 -403.84,205.57 -406.65,204.80"/>
    </edge>
    <edge id=":rw_1" function="internal">
        <lane id=":rw_1_0" index="0" speed="12.13" length="33.95" shape="-387.38,214.89 -392.96,207.44 -394.82,200.00 -392.96,192.56 -387.38,185.11"/>
    </edge>
    <edge id=":rw_2" function="internal">
        <lane id=":rw_2_0" index="0" speed="8.14" length="6.43" shape="-387.38,214.89 -390.66,209.35"/>
    </edge>
    <edge id=":rw_3" function="internal">
        <lane id=":rw_3_0" index="0" speed="3.65" length="1.44" shape="-387.38,214.89 -387.66,213.47"/>
    </edge>
    <edge id=":rw_18" function="internal">
        <lane id=":rw_18_0" index="0" speed="8.14" length="17.13" shape="-390.66,209.35 -390.31,204.01 -386.78,199.99 -380.55,198.40"/>
    </edge>
    <edge id=":rw_19" function="internal">
        <lane id=":rw_19_0" index="0" speed="3.65" length="3.23" shape="-387.66,213.47 -387.38,212.62 -386.53,212.34 -385.11,212.62"/>
    </edge>
    <edge id=":rw_4" function="internal">
        <lane id=":rw_4_0" index="0" speed="5.47" length="9.74" shape="-380.55,204.80 -383.64,205.15 -385.06,206.19 -384.79,207.93 -382.85,210.36"/>
    </edge>
    <edge id=":rw_5" function="internal">
        <lane id=":rw_5_0" index="0" speed="18.05" length="26.10" shape="-380.55,204.80 -406.65,204.80"/>
        <lane id=":rw_5_1" index="1" speed="18.05" length="26.10" shape="-380.55,201.60 -406.65,201.60"/>
    </edge>
    <edge id=":rw_7" function="internal">
        <lane id=":rw_7_0" index="0" speed="8.14" length="2.95" shape="-380.55,201.60 -383.40,200.87"/>
    </edge>
    <edge id=":rw_8" function="internal">
        <lane id=":rw_8_0" index="0" speed="3.65" length="1.44" shape="-380.55,201.60 -381.75,200.80"/>
    </edge>
    <edge id=":rw_20" function="internal">
        <lane id=":rw_20_0" index="0" speed="8.14" length="20.62" shape="-383.40,200.87 -386.78,200.01 -390.31,195.99 -390.66,190.65 -387.38,185.11"/>
    </edge>
    <edge id=":rw_21" function="internal">
        <lane id=":rw_21_0" index="0" speed="3.65" length="3.23" shape="-381.75,200.80 -382.15,200.00 -381.75,199.20 -380.55,198.40"/>
    </edge>
    <edge id=":rw_9" function="internal">
        <lane id=":rw_9_0" index="0" speed="5.47" length="9.74" shape="-382.85,189.64 -384.79,192.07 -385.06,193.81 -383.64,194.85 -380.55,195.20"/>
    </edge>
    <edge id=":rw_10" function="internal">
        <lane id=":rw_10_0" index="0" speed="10.71" length="26.26" shape="-382.85,189.64 -387.73,195.81 -389.73,201.70 -388.86,207.30 -385.11,212.62"/>
    </edge>
    <edge id=":rw_11" function="internal">
        <lane id=":rw_11_0" index="0" speed="16.74" length="3.87" shape="-385.11,187.38 -387.94,190.01"/>
    </edge>
    <edge id=":rw_12" function="internal">
        <lane id=":rw_12_0" index="0" speed="3.65" length="1.30" shape="-385.11,187.38 -386.39,187.63"/>
    </edge>
    <edge id=":rw_22" function="internal">
        <lane id=":rw_22_0" index="0" speed="16.74" length="22.39" shape="-387.94,190.01 -391.79,193.60 -397.61,198.04 -402.56,200.71 -406.65,201.60"/>
    </edge>
    <edge id=":rw_23" function="internal">
        <lane id=":rw_23_0" index="0" speed="3.65" length="3.37" shape="-386.39,187.63 -386.53,187.66 -387.38,187.38 -387.66,186.53 -387.38,185.11"/>
    </edge>
    <edge id=":rw_13" function="internal">
        <lane id=":rw_13_0" index="0" speed="15.10" length="21.30" shape="-406.65,195.20 -403.84,194.43 -400.07,192.11 -395.33,188.25 -389.64,182.85"/>
    </edge>
    <edge id=":rw_14" function="internal">
        <lane id=":rw_14_0" index="0" speed="18.05" length="26.10" shape="-406.65,195.20 -380.55,195.20"/>
        <lane id=":rw_14_1" index="1" speed="18.05" length="26.10" shape="-406.65,198.40 -380.55,198.40"/>
    </edge>
    <edge id=":rw_16" function="internal">
        <lane id=":rw_16_0" index="0" speed="16.74" length="3.39" shape="-406.65,198.40 -403.34,199.12"/>
    </edge>
    <edge id=":rw_17" function="internal">
        <lane id=":rw_17_0" index="0" speed="3.65" length="1.44" shape="-406.65,198.40 -405.45,199.20"/>
    </edge>
    <edge id=":rw_24" function="internal">
        <lane id=":rw_24_0" index="0" speed="16.74" length="22.87" shape="-403.34,199.12 -402.56,199.29 -397.61,201.96 -391.79,206.40 -385.11,212.62"/>
    </edge>
    <edge id=":rw_25" function="internal">
        <lane id=":rw_25_0" index="0" speed="3.65" length="3.23" shape="-405.45,199.20 -405.05,200.00 -405.45,200.80 -406.65,201.60"/>
    </edge>
    <edge id=":s1i_0" function="internal">
        <lane id=":s1i_0_0" index="0" speed="22.22" length="9.14" shape="-2695.88,204.80 -2705.02,204.80"/>
        <lane id=":s1i_0_1" index="1" speed="22.22" length="9.14" shape="-2695.88,201.60 -2705.02,201.60"/>
    </edge>
    <edge id=":s1i_2" function="internal">
        <lane id=":s1i_2_0" index="0" speed="3.65" length="1.44" shape="-2695.88,201.60 -2697.08,200.80"/>
    </edge>
    <edge id=":s1i_8" function="internal">
        <lane id=":s1i_8_0" index="0" speed="3.65" length="3.23" shape="-2697.08,200.80 -2697.48,200.00 -2697.08,199.20 -2695.88,198.40"/>
    </edge>
    <edge id=":s1i_3" function="internal">
        <lane id=":s1i_3_0" index="0" speed="7.00" length="7.99" shape="-2701.53,190.36 -2700.57,192.48 -2699.31,193.99 -2697.74,194.90 -2695.88,195.20"/>
    </edge>
    <edge id=":s1i_4" function="internal">
        <lane id=":s1i_4_0" index="0" speed="7.23" length="14.21" shape="-2701.53,190.36 -2700.34,195.28 -2700.53,198.79 -2702.08,200.90 -2705.02,201.60"/>
    </edge>
    <edge id=":s1i_5" function="internal">
        <lane id=":s1i_5_0" index="0" speed="22.22" length="9.14" shape="-2705.02,195.20 -2695.88,195.20"/>
        <lane id=":s1i_5_1" index="1" speed="22.22" length="9.14" shape="-2705.02,198.40 -2695.88,198.40"/>
    </edge>
    <edge id=":s1i_7" function="internal">
        <lane id=":s1i_7_0" index="0" speed="3.65" length="1.44" shape="-2705.02,198.40 -2703.82,199.20"/>
    </edge>
    <edge id=":s1i_9" function="internal">
        <lane id=":s1i_9_0" index="0" speed="3.65" length="3.23" shape="-2703.82,199.20 -2703.42,200.00 -2703.82,200.80 -2705.02,201.60"/>
    </edge>
    <edge id=":s1o_0" function="internal">
        <lane id=":s1o_0_0" index="0" speed="22.22" length="9.14" shape="-3294.98,204.80 -3304.12,204.80"/>
        <lane id=":s1o_0_1" index="1" speed="22.22" length="9.14" shape="-3294.98,201.60 -3304.12,201.60"/>
    </edge>
    <edge id=":s1o_2" function="internal">
        <lane id=":s1o_2_0" index="0" speed="7.23" length="2.81" shape="-3294.98,201.60 -3297.72,200.95"/>
    </edge>
    <edge id=":s1o_3" function="internal">
        <lane id=":s1o_3_0" index="0" speed="3.65" length="1.44" shape="-3294.98,201.60 -3296.18,200.80"/>
    </edge>
    <edge id=":s1o_8" function="internal">
        <lane id=":s1o_8_0" index="0" speed="7.23" length="11.40" shape="-3297.72,200.95 -3297.92,200.90 -3299.47,198.79 -3299.66,195.28 -3298.47,190.36"/>
    </edge>
    <edge id=":s1o_9" function="internal">
        <lane id=":s1o_9_0" index="0" speed="3.65" length="3.23" shape="-3296.18,200.80 -3296.58,200.00 -3296.18,199.20 -3294.98,198.40"/>
    </edge>
    <edge id=":s1o_4" function="internal">
        <lane id=":s1o_4_0" index="0" speed="7.00" length="7.99" shape="-3304.12,195.20 -3302.26,194.90 -3300.69,193.99 -3299.43,192.48 -3298.47,190.36"/>
    </edge>
    <edge id=":s1o_5" function="internal">
        <lane id=":s1o_5_0" index="0" speed="22.22" length="9.14" shape="-3304.12,195.20 -3294.98,195.20"/>
        <lane id=":s1o_5_1" index="1" speed="22.22" length="9.14" shape="-3304.12,198.40 -3294.98,198.40"/>
    </edge>
    <edge id=":s1o_7" function="internal">
        <lane id=":s1o_7_0" index="0" speed="3.65" length="1.44" shape="-3304.12,198.40 -3302.92,199.20"/>
    </edge>
    <edge id=":s1o_10" function="internal">
        <lane id=":s1o_10_0" index="0" speed="3.65" length="3.23" shape="-3302.92,199.20 -3302.52,200.00 -3302.92,200.80 -3304.12,201.60"/>
    </edge>
    <edge id=":s1ol0a_0" function="internal">
        <lane id=":s1ol0a_0_0" index="0" speed="3.95" length="2.01" shape="-3251.52,49.49 -3251.29,49.02 -3250.96,48.67 -3250.53,48.47 -3250.00,48.40"/>
    </edge>
    <edge id=":s1ol0b_0" function="internal">
        <lane id=":s1ol0b_0_0" index="0" speed="3.95" length="2.01" shape="-2750.00,48.40 -2749.47,48.47 -2749.04,48.67 -2748.71,49.02 -2748.48,49.49"/>
    </edge>
    <edge id=":s2i_0" function="internal">
        <lane id=":s2i_0_0" index="0" speed="7.00" length="7.99" shape="3301.53,409.64 3300.57,407.52 3299.31,406.01 3297.74,405.10 3295.88,404.80"/>
    </edge>
    <edge id=":s2i_1" function="internal">
        <lane id=":s2i_1_0" index="0" speed="7.23" length="14.21" shape="3301.53,409.64 3300.34,404.72 3300.53,401.21 3302.08,399.10 3305.02,398.40"/>
    </edge>
    <edge id=":s2i_2" function="internal">
        <lane id=":s2i_2_0" index="0" speed="22.22" length="9.14" shape="3305.02,404.80 3295.88,404.80"/>
        <lane id=":s2i_2_1" index="1" speed="22.22" length="9.14" shape="3305.02,401.60 3295.88,401.60"/>
    </edge>
    <edge id=":s2i_4" function="internal">
        <lane id=":s2i_4_0" index="0" speed="3.65" length="1.44" shape="3305.02,401.60 3303.82,400.80"/>
    </edge>
    <edge id=":s2i_8" function="internal">
        <lane id=":s2i_8_0" index="0" speed="3.65" length="3.23" shape="3303.82,400.80 3303.42,400.00 3303.82,399.20 3305.02,398.40"/>
    </edge>
    <edge id=":s2i_5" function="internal">
        <lane id=":s2i_5_0" index="0" speed="22.22" length="9.14" shape="3295.88,395.20 3305.02,395.20"/>
        <lane id=":s2i_5_1" index="1" speed="22.22" length="9.14" shape="3295.88,398.40 3305.02,398.40"/>
    </edge>
    <edge id=":s2i_7" function="internal">
        <lane id=":s2i_7_0" index="0" speed="3.65" length="1.44" shape="3295.88,398.40 3297.08,399.20"/>
    </edge>
    <edge id=":s2i_9" function="internal">
        <lane id=":s2i_9_0" index="0" speed="3.65" length="3.23" shape="3297.08,399.20 3297.48,400.00 3297.08,400.80 3295.88,401.60"/>
    </edge>
    <edge id=":s2o_0" function="internal">
        <lane id=":s2o_0_0" index="0" speed="7.00" length="7.99" shape="3904.12,404.80 3902.26,405.10 3900.69,406.01 3899.43,407.52 3898.47,409.64"/>
    </edge>
    <edge id=":s2o_1" function="internal">
        <lane id=":s2o_1_0" index="0" speed="22.22" length="9.14" shape="3904.12,404.80 3894.98,404.80"/>
        <lane id=":s2o_1_1" index="1" speed="22.22" length="9.14" shape="3904.12,401.60 3894.98,401.60"/>
    </edge>
    <edge id=":s2o_3" function="internal">
        <lane id=":s2o_3_0" index="0" speed="3.65" length="1.44" shape="3904.12,401.60 3902.92,400.80"/>
    </edge>
    <edge id=":s2o_8" function="internal">
        <lane id=":s2o_8_0" index="0" speed="3.65" length="3.23" shape="3902.92,400.80 3902.52,400.00 3902.92,399.20 3904.12,398.40"/>
    </edge>
    <edge id=":s2o_4" function="internal">
        <lane id=":s2o_4_0" index="0" speed="22.22" length="9.14" shape="3894.98,395.20 3904.12,395.20"/>
        <lane id=":s2o_4_1" index="1" speed="22.22" length="9.14" shape="3894.98,398.40 3904.12,398.40"/>
    </edge>
    <edge id=":s2o_6" function="internal">
        <lane id=":s2o_6_0" index="0" speed="7.23" length="2.81" shape="3894.98,398.40 3897.72,399.05"/>
    </edge>
    <edge id=":s2o_7" function="internal">
        <lane id=":s2o_7_0" index="0" speed="3.65" length="1.44" shape="3894.98,398.40 3896.18,399.20"/>
    </edge>
    <edge id=":s2o_9" function="internal">
        <lane id=":s2o_9_0" index="0" speed="7.23" length="11.40" shape="3897.72,399.05 3897.92,399.10 3899.47,401.21 3899.66,404.72 3898.47,409.64"/>
    </edge>
    <edge id=":s2o_10" function="internal">
        <lane id=":s2o_10_0" index="0" speed="3.65" length="3.23" shape="3896.18,399.20 3896.58,400.00 3896.18,400.80 3894.98,401.60"/>
    </edge>
    <edge id=":s2ol0a_0" function="internal">
        <lane id=":s2ol0a_0_0" index="0" speed="3.95" length="2.01" shape="3851.52,550.51 3851.29,550.98 3850.96,551.33 3850.53,551.53 3850.00,551.60"/>
    </edge>
    <edge id=":s2ol0b_0" function="internal">
        <lane id=":s2ol0b_0_0" index="0" speed="3.95" length="2.01" shape="3350.00,551.60 3349.47,551.53 3349.04,551.33 3348.71,550.98 3348.48,550.51"/>
    </edge>

    <edge id="cA0_cA1" from="cA0" to="cA1" priority="6" type="cbd">
        <lane id="cA0_cA1_0" index="0" speed="13.89" length="183.20" shape="4.80,6.40 4.80,189.60"/>
        <lane id="cA0_cA1_1" index="1" speed="13.89" length="183.20" shape="1.60,6.40 1.60,189.60"/>
    </edge>
    <edge id="cA0_cB0" from="cA0" to="cB0" priority="6" type="cbd">
        <lane id="cA0_cB0_0" index="0" speed="13.89" length="183.20" shape="6.40,-4.80 189.60,-4.80"/>
        <lane id="cA0_cB0_1" index="1" speed="13.89" length="183.20" shape="6.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="cA1_cA0" from="cA1" to="cA0" priority="6" type="cbd">
        <lane id="cA1_cA0_0" index="0" speed="13.89" length="183.20" shape="-4.80,189.60 -4.80,6.40"/>
        <lane id="cA1_cA0_1" index="1" speed="13.89" length="183.20" shape="-1.60,189.60 -1.60,6.40"/>
    </edge>
    <edge id="cA1_cA2" from="cA1" to="cA2" priority="6" type="cbd">
        <lane id="cA1_cA2_0" index="0" speed="13.89" length="179.20" shape="4.80,210.40 4.80,389.60"/>
        <lane id="cA1_cA2_1" index="1" speed="13.89" length="179.20" shape="1.60,210.40 1.60,389.60"/>
    </edge>
    <edge id="cA1_cB1" from="cA1" to="cB1" priority="6" type="cbd">
        <lane id="cA1_cB1_0" index="0" speed="13.89" length="179.20" shape="10.40,195.20 189.60,195.20"/>
        <lane id="cA1_cB1_1" index="1" speed="13.89" length="179.20" shape="10.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="cA1_rw" from="cA1" to="rw" priority="6" type="cbd">
        <lane id="cA1_rw_0" index="0" speed="13.89" length="370.15" shape="-10.40,204.80 -380.55,204.80"/>
        <lane id="cA1_rw_1" index="1" speed="13.89" length="370.15" shape="-10.40,201.60 -380.55,201.60"/>
    </edge>
    <edge id="cA2_cA1" from="cA2" to="cA1" priority="6" type="cbd">
        <lane id="cA2_cA1_0" index="0" speed="13.89" length="179.20" shape="-4.80,389.60 -4.80,210.40"/>
        <lane id="cA2_cA1_1" index="1" speed="13.89" length="179.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="cA2_cA3" from="cA2" to="cA3" priority="6" type="cbd">
        <lane id="cA2_cA3_0" index="0" speed="13.89" length="183.20" shape="4.80,410.40 4.80,593.60"/>
        <lane id="cA2_cA3_1" index="1" speed="13.89" length="183.20" shape="1.60,410.40 1.60,593.60"/>
    </edge>
    <edge id="cA2_cB2" from="cA2" to="cB2" priority="6" type="cbd">
        <lane id="cA2_cB2_0" index="0" speed="13.89" length="179.20" shape="10.40,395.20 189.60,395.20"/>
        <lane id="cA2_cB2_1" index="1" speed="13.89" length="179.20" shape="10.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="cA3_cA2" from="cA3" to="cA2" priority="6" type="cbd">
        <lane id="cA3_cA2_0" index="0" speed="13.89" length="183.20" shape="-4.80,593.60 -4.80,410.40"/>
        <lane id="cA3_cA2_1" index="1" speed="13.89" length="183.20" shape="-1.60,593.60 -1.60,410.40"/>
    </edge>
    <edge id="cA3_cB3" from="cA3" to="cB3" priority="6" type="cbd">
        <lane id="cA3_cB3_0" index="0" speed="13.89" length="183.20" shape="6.40,595.20 189.60,595.20"/>
        <lane id="cA3_cB3_1" index="1" speed="13.89" length="183.20" shape="6.40,598.40 189.60,598.40"/>
    </edge>
    <edge id="cB0_cA0" from="cB0" to="cA0" priority="6" type="cbd">
        <lane id="cB0_cA0_0" index="0" speed="13.89" length="183.20" shape="189.60,4.80 6.40,4.80"/>
        <lane id="cB0_cA0_1" index="1" speed="13.89" length="183.20" shape="189.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="cB0_cB1" from="cB0" to="cB1" priority="6" type="cbd">
        <lane id="cB0_cB1_0" index="0" speed="13.89" length="179.20" shape="204.80,10.40 204.80,189.60"/>
        <lane id="cB0_cB1_1" index="1" speed="13.89" length="179.20" shape="201.60,10.40 201.60,189.60"/>
    </edge>
    <edge id="cB0_cC0" from="cB0" to="cC0" priority="6" type="cbd">
        <lane id="cB0_cC0_0" index="0" speed="13.89" length="179.20" shape="210.40,-4.80 389.60,-4.80"/>
        <lane id="cB0_cC0_1" index="1" speed="13.89" length="179.20" shape="210.40,-1.60 389.60,-1.60"/>
    </edge>
    <edge id="cB0_rs" from="cB0" to="rs" priority="6" type="cbd">
        <lane id="cB0_rs_0" index="0" speed="13.89" length="370.15" shape="195.20,-10.40 195.20,-380.55"/>
        <lane id="cB0_rs_1" index="1" speed="13.89" length="370.15" shape="198.40,-10.40 198.40,-380.55"/>
    </edge>
    <edge id="cB1_cA1" from="cB1" to="cA1" priority="6" type="cbd">
        <lane id="cB1_cA1_0" index="0" speed="13.89" length="179.20" shape="189.60,204.80 10.40,204.80"/>
        <lane id="cB1_cA1_1" index="1" speed="13.89" length="179.20" shape="189.60,201.60 10.40,201.60"/>
    </edge>
    <edge id="cB1_cB0" from="cB1" to="cB0" priority="6" type="cbd">
        <lane id="cB1_cB0_0" index="0" speed="13.89" length="179.20" shape="195.20,189.60 195.20,10.40"/>
        <lane id="cB1_cB0_1" index="1" speed="13.89" length="179.20" shape="198.40,189.60 198.40,10.40"/>
    </edge>
    <edge id="cB1_cB2" from="cB1" to="cB2" priority="6" type="cbd">
        <lane id="cB1_cB2_0" index="0" speed="13.89" length="179.20" shape="204.80,210.40 204.80,389.60"/>
        <lane id="cB1_cB2_1" index="1" speed="13.89" length="179.20" shape="201.60,210.40 201.60,389.60"/>
    </edge>
    <edge id="cB1_cC1" from="cB1" to="cC1" priority="6" type="cbd">
        <lane id="cB1_cC1_0" index="0" speed="13.89" length="179.20" shape="210.40,195.20 389.60,195.20"/>
        <lane id="cB1_cC1_1" index="1" speed="13.89" length="179.20" shape="210.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="cB2_cA2" from="cB2" to="cA2" priority="6" type="cbd">
        <lane id="cB2_cA2_0" index="0" speed="13.89" length="179.20" shape="189.60,404.80 10.40,404.80"/>
        <lane id="cB2_cA2_1" index="1" speed="13.89" length="179.20" shape="189.60,401.60 10.40,401.60"/>
    </edge>
    <edge id="cB2_cB1" from="cB2" to="cB1" priority="6" type="cbd">
        <lane id="cB2_cB1_0" index="0" speed="13.89" length="179.20" shape="195.20,389.60 195.20,210.40"/>
        <lane id="cB2_cB1_1" index="1" speed="13.89" length="179.20" shape="198.40,389.60 198.40,210.40"/>
    </edge>
    <edge id="cB2_cB3" from="cB2" to="cB3" priority="6" type="cbd">
        <lane id="cB2_cB3_0" index="0" speed="13.89" length="179.20" shape="204.80,410.40 204.80,589.60"/>
        <lane id="cB2_cB3_1" index="1" speed="13.89" length="179.20" shape="201.60,410.40 201.60,589.60"/>
    </edge>
    <edge id="cB2_cC2" from="cB2" to="cC2" priority="6" type="cbd">
        <lane id="cB2_cC2_0" index="0" speed="13.89" length="179.20" shape="210.40,395.20 389.60,395.20"/>
        <lane id="cB2_cC2_1" index="1" speed="13.89" length="179.20" shape="210.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="cB3_cA3" from="cB3" to="cA3" priority="6" type="cbd">
        <lane id="cB3_cA3_0" index="0" speed="13.89" length="183.20" shape="189.60,604.80 6.40,604.80"/>
        <lane id="cB3_cA3_1" index="1" speed="13.89" length="183.20" shape="189.60,601.60 6.40,601.60"/>
    </edge>
    <edge id="cB3_cB2" from="cB3" to="cB2" priority="6" type="cbd">
        <lane id="cB3_cB2_0" index="0" speed="13.89" length="179.20" shape="195.20,589.60 195.20,410.40"/>
        <lane id="cB3_cB2_1" index="1" speed="13.89" length="179.20" shape="198.40,589.60 198.40,410.40"/>
    </edge>
    <edge id="cB3_cC3" from="cB3" to="cC3" priority="6" type="cbd">
        <lane id="cB3_cC3_0" index="0" speed="13.89" length="179.20" shape="210.40,595.20 389.60,595.20"/>
        <lane id="cB3_cC3_1" index="1" speed="13.89" length="179.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="cC0_cB0" from="cC0" to="cB0" priority="6" type="cbd">
        <lane id="cC0_cB0_0" index="0" speed="13.89" length="179.20" shape="389.60,4.80 210.40,4.80"/>
        <lane id="cC0_cB0_1" index="1" speed="13.89" length="179.20" shape="389.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="cC0_cC1" from="cC0" to="cC1" priority="6" type="cbd">
        <lane id="cC0_cC1_0" index="0" speed="13.89" length="179.20" shape="404.80,10.40 404.80,189.60"/>
        <lane id="cC0_cC1_1" index="1" speed="13.89" length="179.20" shape="401.60,10.40 401.60,189.60"/>
    </edge>
    <edge id="cC0_cD0" from="cC0" to="cD0" priority="6" type="cbd">
        <lane id="cC0_cD0_0" index="0" speed="13.89" length="183.20" shape="410.40,-4.80 593.60,-4.80"/>
        <lane id="cC0_cD0_1" index="1" speed="13.89" length="183.20" shape="410.40,-1.60 593.60,-1.60"/>
    </edge>
    <edge id="cC1_cB1" from="cC1" to="cB1" priority="6" type="cbd">
        <lane id="cC1_cB1_0" index="0" speed="13.89" length="179.20" shape="389.60,204.80 210.40,204.80"/>
        <lane id="cC1_cB1_1" index="1" speed="13.89" length="179.20" shape="389.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="cC1_cC0" from="cC1" to="cC0" priority="6" type="cbd">
        <lane id="cC1_cC0_0" index="0" speed="13.89" length="179.20" shape="395.20,189.60 395.20,10.40"/>
        <lane id="cC1_cC0_1" index="1" speed="13.89" length="179.20" shape="398.40,189.60 398.40,10.40"/>
    </edge>
    <edge id="cC1_cC2" from="cC1" to="cC2" priority="6" type="cbd">
        <lane id="cC1_cC2_0" index="0" speed="13.89" length="179.20" shape="404.80,210.40 404.80,389.60"/>
        <lane id="cC1_cC2_1" index="1" speed="13.89" length="179.20" shape="401.60,210.40 401.60,389.60"/>
    </edge>
    <edge id="cC1_cD1" from="cC1" to="cD1" priority="6" type="cbd">
        <lane id="cC1_cD1_0" index="0" speed="13.89" length="179.20" shape="410.40,195.20 589.60,195.20"/>
        <lane id="cC1_cD1_1" index="1" speed="13.89" length="179.20" shape="410.40,198.40 589.60,198.40"/>
    </edge>
    <edge id="cC2_cB2" from="cC2" to="cB2" priority="6" type="cbd">
        <lane id="cC2_cB2_0" index="0" speed="13.89" length="179.20" shape="389.60,404.80 210.40,404.80"/>
        <lane id="cC2_cB2_1" index="1" speed="13.89" length="179.20" shape="389.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="cC2_cC1" from="cC2" to="cC1" priority="6" type="cbd">
        <lane id="cC2_cC1_0" index="0" speed="13.89" length="179.20" shape="395.20,389.60 395.20,210.40"/>
        <lane id="cC2_cC1_1" index="1" speed="13.89" length="179.20" shape="398.40,389.60 398.40,210.40"/>
    </edge>
    <edge id="cC2_cC3" from="cC2" to="cC3" priority="6" type="cbd">
        <lane id="cC2_cC3_0" index="0" speed="13.89" length="179.20" shape="404.80,410.40 404.80,589.60"/>
        <lane id="cC2_cC3_1" index="1" speed="13.89" length="179.20" shape="401.60,410.40 401.60,589.60"/>
    </edge>
    <edge id="cC2_cD2" from="cC2" to="cD2" priority="6" type="cbd">
        <lane id="cC2_cD2_0" index="0" speed="13.89" length="179.20" shape="410.40,395.20 589.60,395.20"/>
        <lane id="cC2_cD2_1" index="1" speed="13.89" length="179.20" shape="410.40,398.40 589.60,398.40"/>
    </edge>
    <edge id="cC3_cB3" from="cC3" to="cB3" priority="6" type="cbd">
        <lane id="cC3_cB3_0" index="0" speed="13.89" length="179.20" shape="389.60,604.80 210.40,604.80"/>
        <lane id="cC3_cB3_1" index="1" speed="13.89" length="179.20" shape="389.60,601.60 210.40,601.60"/>
    </edge>
    <edge id="cC3_cC2" from="cC3" to="cC2" priority="6" type="cbd">
        <lane id="cC3_cC2_0" index="0" speed="13.89" length="179.20" shape="395.20,589.60 395.20,410.40"/>
        <lane id="cC3_cC2_1" index="1" speed="13.89" length="179.20" shape="398.40,589.60 398.40,410.40"/>
    </edge>
    <edge id="cC3_cD3" from="cC3" to="cD3" priority="6" type="cbd">
        <lane id="cC3_cD3_0" index="0" speed="13.89" length="183.20" shape="410.40,595.20 593.60,595.20"/>
        <lane id="cC3_cD3_1" index="1" speed="13.89" length="183.20" shape="410.40,598.40 593.60,598.40"/>
    </edge>
    <edge id="cC3_rn" from="cC3" to="rn" priority="6" type="cbd">
        <lane id="cC3_rn_0" index="0" speed="13.89" length="370.15" shape="404.80,610.40 404.80,980.55"/>
        <lane id="cC3_rn_1" index="1" speed="13.89" length="370.15" shape="401.60,610.40 401.60,980.55"/>
    </edge>
    <edge id="cD0_cC0" from="cD0" to="cC0" priority="6" type="cbd">
        <lane id="cD0_cC0_0" index="0" speed="13.89" length="183.20" shape="593.60,4.80 410.40,4.80"/>
        <lane id="cD0_cC0_1" index="1" speed="13.89" length="183.20" shape="593.60,1.60 410.40,1.60"/>
    </edge>
    <edge id="cD0_cD1" from="cD0" to="cD1" priority="6" type="cbd">
        <lane id="cD0_cD1_0" index="0" speed="13.89" length="183.20" shape="604.80,6.40 604.80,189.60"/>
        <lane id="cD0_cD1_1" index="1" speed="13.89" length="183.20" shape="601.60,6.40 601.60,189.60"/>
    </edge>
    <edge id="cD1_cC1" from="cD1" to="cC1" priority="6" type="cbd">
        <lane id="cD1_cC1_0" index="0" speed="13.89" length="179.20" shape="589.60,204.80 410.40,204.80"/>
        <lane id="cD1_cC1_1" index="1" speed="13.89" length="179.20" shape="589.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="cD1_cD0" from="cD1" to="cD0" priority="6" type="cbd">
        <lane id="cD1_cD0_0" index="0" speed="13.89" length="183.20" shape="595.20,189.60 595.20,6.40"/>
        <lane id="cD1_cD0_1" index="1" speed="13.89" length="183.20" shape="598.40,189.60 598.40,6.40"/>
    </edge>
    <edge id="cD1_cD2" from="cD1" to="cD2" priority="6" type="cbd">
        <lane id="cD1_cD2_0" index="0" speed="13.89" length="179.20" shape="604.80,210.40 604.80,389.60"/>
        <lane id="cD1_cD2_1" index="1" speed="13.89" length="179.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="cD2_cC2" from="cD2" to="cC2" priority="6" type="cbd">
        <lane id="cD2_cC2_0" index="0" speed="13.89" length="179.20" shape="589.60,404.80 410.40,404.80"/>
        <lane id="cD2_cC2_1" index="1" speed="13.89" length="179.20" shape="589.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="cD2_cD1" from="cD2" to="cD1" priority="6" type="cbd">
        <lane id="cD2_cD1_0" index="0" speed="13.89" length="179.20" shape="595.20,389.60 595.20,210.40"/>
        <lane id="cD2_cD1_1" index="1" speed="13.89" length="179.20" shape="598.40,389.60 598.40,210.40"/>
    </edge>
    <edge id="cD2_cD3" from="cD2" to="cD3" priority="6" type="cbd">
        <lane id="cD2_cD3_0" index="0" speed="13.89" length="183.20" shape="604.80,410.40 604.80,593.60"/>
        <lane id="cD2_cD3_1" index="1" speed="13.89" length="183.20" shape="601.60,410.40 601.60,593.60"/>
    </edge>
    <edge id="cD2_re" from="cD2" to="re" priority="6" type="cbd">
        <lane id="cD2_re_0" index="0" speed="13.89" length="370.15" shape="610.40,395.20 980.55,395.20"/>
        <lane id="cD2_re_1" index="1" speed="13.89" length="370.15" shape="610.40,398.40 980.55,398.40"/>
    </edge>
    <edge id="cD3_cC3" from="cD3" to="cC3" priority="6" type="cbd">
        <lane id="cD3_cC3_0" index="0" speed="13.89" length="183.20" shape="593.60,604.80 410.40,604.80"/>
        <lane id="cD3_cC3_1" index="1" speed="13.89" length="183.20" shape="593.60,601.60 410.40,601.60"/>
    </edge>
    <edge id="cD3_cD2" from="cD3" to="cD2" priority="6" type="cbd">
        <lane id="cD3_cD2_0" index="0" speed="13.89" length="183.20" shape="595.20,593.60 595.20,410.40"/>
        <lane id="cD3_cD2_1" index="1" speed="13.89" length="183.20" shape="598.40,593.60 598.40,410.40"/>
    </edge>
    <edge id="hea_heb" from="hea" to="heb" priority="3" type="residential">
        <lane id="hea_heb_0" index="0" speed="13.89" length="289.60" shape="2307.20,198.40 2596.80,198.40"/>
    </edge>
    <edge id="hea_hee" from="hea" to="hee" priority="3" type="residential">
        <lane id="hea_hee_0" index="0" speed="13.89" length="289.60" shape="2298.40,192.80 2298.40,-96.80"/>
    </edge>
    <edge id="hea_hem" from="hea" to="hem" priority="3" type="residential">
        <lane id="hea_hem_0" index="0" speed="13.89" length="182.40" shape="2301.60,207.20 2301.60,389.60"/>
    </edge>
    <edge id="heb_hea" from="heb" to="hea" priority="3" type="residential">
        <lane id="heb_hea_0" index="0" speed="13.89" length="289.60" shape="2596.80,201.60 2307.20,201.60"/>
    </edge>
    <edge id="heb_hec" from="heb" to="hec" priority="3" type="residential">
        <lane id="heb_hec_0" index="0" speed="13.89" length="293.60" shape="2598.40,196.80 2598.40,-96.80"/>
    </edge>
    <edge id="hec_heb" from="hec" to="heb" priority="3" type="residential">
        <lane id="hec_heb_0" index="0" speed="13.89" length="293.60" shape="2601.60,-96.80 2601.60,196.80"/>
    </edge>
    <edge id="hec_hee" from="hec" to="hee" priority="3" type="residential">
        <lane id="hec_hee_0" index="0" speed="13.89" length="293.60" shape="2596.80,-98.40 2303.20,-98.40"/>
    </edge>
    <edge id="hee_hea" from="hee" to="hea" priority="3" type="residential">
        <lane id="hee_hea_0" index="0" speed="13.89" length="289.60" shape="2301.60,-96.80 2301.60,192.80"/>
    </edge>
    <edge id="hee_hec" from="hee" to="hec" priority="3" type="residential">
        <lane id="hee_hec_0" index="0" speed="13.89" length="293.60" shape="2303.20,-101.60 2596.80,-101.60"/>
    </edge>
    <edge id="hef_hya" from="hef" to="hya" priority="3" type="residential">
        <lane id="hef_hya_0" index="0" speed="13.89" length="188.80" shape="5604.00,398.40 5792.80,398.40"/>
    </edge>
    <edge id="hef_s2o" from="hef" to="s2o" priority="9" type="arterial">
        <lane id="hef_s2o_0" index="0" speed="22.22" length="1691.88" shape="5596.00,404.80 3904.12,404.80"/>
        <lane id="hef_s2o_1" index="1" speed="22.22" length="1691.88" shape="5596.00,401.60 3904.12,401.60"/>
    </edge>
    <edge id="hem_hea" from="hem" to="hea" priority="3" type="residential">
        <lane id="hem_hea_0" index="0" speed="13.89" length="182.40" shape="2298.40,389.60 2298.40,207.20"/>
    </edge>
    <edge id="hem_re" from="hem" to="re" priority="9" type="arterial">
        <lane id="hem_re_0" index="0" speed="22.22" length="1286.15" shape="2292.80,404.80 1006.65,404.80"/>
        <lane id="hem_re_1" index="1" speed="22.22" length="1286.15" shape="2292.80,401.60 1006.65,401.60"/>
    </edge>
    <edge id="hem_s2i" from="hem" to="s2i" priority="9" type="arterial">
        <lane id="hem_s2i_0" index="0" speed="22.22" length="988.68" shape="2307.20,395.20 3295.88,395.20"/>
        <lane id="hem_s2i_1" index="1" speed="22.22" length="988.68" shape="2307.20,398.40 3295.88,398.40"/>
    </edge>
    <edge id="hn_hna" from="hn" to="hna" priority="3" type="residential">
        <lane id="hn_hna_0" index="0" speed="13.89" length="188.80" shape="401.60,2004.00 401.60,2192.80"/>
    </edge>
    <edge id="hn_rn" from="hn" to="rn" priority="9" type="arterial">
        <lane id="hn_rn_0" index="0" speed="22.22" length="989.35" shape="395.20,1996.00 395.20,1006.65"/>
        <lane id="hn_rn_1" index="1" speed="22.22" length="989.35" shape="398.40,1996.00 398.40,1006.65"/>
    </edge>
    <edge id="hna_hn" from="hna" to="hn" priority="3" type="residential">
        <lane id="hna_hn_0" index="0" speed="13.89" length="188.80" shape="398.40,2192.80 398.40,2004.00"/>
    </edge>
    <edge id="hna_hnb" from="hna" to="hnb" priority="3" type="residential">
        <lane id="hna_hnb_0" index="0" speed="13.89" length="289.60" shape="392.80,2201.60 103.20,2201.60"/>
    </edge>
    <edge id="hna_hne" from="hna" to="hne" priority="3" type="residential">
        <lane id="hna_hne_0" index="0" speed="13.89" length="289.60" shape="401.60,2207.20 401.60,2496.80"/>
    </edge>
    <edge id="hnb_hna" from="hnb" to="hna" priority="3" type="residential">
        <lane id="hnb_hna_0" index="0" speed="13.89" length="289.60" shape="103.20,2198.40 392.80,2198.40"/>
    </edge>
    <edge id="hnb_hnc" from="hnb" to="hnc" priority="3" type="residential">
        <lane id="hnb_hnc_0" index="0" speed="13.89" length="293.60" shape="101.60,2203.20 101.60,2496.80"/>
    </edge>
    <edge id="hnc_hnb" from="hnc" to="hnb" priority="3" type="residential">
        <lane id="hnc_hnb_0" index="0" speed="13.89" length="293.60" shape="98.40,2496.80 98.40,2203.20"/>
    </edge>
    <edge id="hnc_hne" from="hnc" to="hne" priority="3" type="residential">
        <lane id="hnc_hne_0" index="0" speed="13.89" length="293.60" shape="103.20,2498.40 396.80,2498.40"/>
    </edge>
    <edge id="hne_hna" from="hne" to="hna" priority="3" type="residential">
        <lane id="hne_hna_0" index="0" speed="13.89" length="289.60" shape="398.40,2496.80 398.40,2207.20"/>
    </edge>
    <edge id="hne_hnc" from="hne" to="hnc" priority="3" type="residential">
        <lane id="hne_hnc_0" index="0" speed="13.89" length="293.60" shape="396.80,2501.60 103.20,2501.60"/>
    </edge>
    <edge id="hs_hsa" from="hs" to="hsa" priority="3" type="residential">
        <lane id="hs_hsa_0" index="0" speed="13.89" length="188.80" shape="198.40,-1404.00 198.40,-1592.80"/>
    </edge>
    <edge id="hs_rs" from="hs" to="rs" priority="9" type="arterial">
        <lane id="hs_rs_0" index="0" speed="22.22" length="989.35" shape="204.80,-1396.00 204.80,-406.65"/>
        <lane id="hs_rs_1" index="1" speed="22.22" length="989.35" shape="201.60,-1396.00 201.60,-406.65"/>
    </edge>
    <edge id="hsa_hs" from="hsa" to="hs" priority="3" type="residential">
        <lane id="hsa_hs_0" index="0" speed="13.89" length="188.80" shape="201.60,-1592.80 201.60,-1404.00"/>
    </edge>
    <edge id="hsa_hsb" from="hsa" to="hsb" priority="3" type="residential">
        <lane id="hsa_hsb_0" index="0" speed="13.89" length="289.60" shape="207.20,-1601.60 496.80,-1601.60"/>
    </edge>
    <edge id="hsa_hse" from="hsa" to="hse" priority="3" type="residential">
        <lane id="hsa_hse_0" index="0" speed="13.89" length="289.60" shape="198.40,-1607.20 198.40,-1896.80"/>
    </edge>
    <edge id="hsb_hsa" from="hsb" to="hsa" priority="3" type="residential">
        <lane id="hsb_hsa_0" index="0" speed="13.89" length="289.60" shape="496.80,-1598.40 207.20,-1598.40"/>
    </edge>
    <edge id="hsb_hsc" from="hsb" to="hsc" priority="3" type="residential">
        <lane id="hsb_hsc_0" index="0" speed="13.89" length="293.60" shape="498.40,-1603.20 498.40,-1896.80"/>
    </edge>
    <edge id="hsc_hsb" from="hsc" to="hsb" priority="3" type="residential">
        <lane id="hsc_hsb_0" index="0" speed="13.89" length="293.60" shape="501.60,-1896.80 501.60,-1603.20"/>
    </edge>
    <edge id="hsc_hse" from="hsc" to="hse" priority="3" type="residential">
        <lane id="hsc_hse_0" index="0" speed="13.89" length="293.60" shape="496.80,-1898.40 203.20,-1898.40"/>
    </edge>
    <edge id="hse_hsa" from="hse" to="hsa" priority="3" type="residential">
        <lane id="hse_hsa_0" index="0" speed="13.89" length="289.60" shape="201.60,-1896.80 201.60,-1607.20"/>
    </edge>
    <edge id="hse_hsc" from="hse" to="hsc" priority="3" type="residential">
        <lane id="hse_hsc_0" index="0" speed="13.89" length="293.60" shape="203.20,-1901.60 496.80,-1901.60"/>
    </edge>
    <edge id="hwa_hwb" from="hwa" to="hwb" priority="3" type="residential">
        <lane id="hwa_hwb_0" index="0" speed="13.89" length="289.60" shape="-1707.20,401.60 -1996.80,401.60"/>
    </edge>
    <edge id="hwa_hwe" from="hwa" to="hwe" priority="3" type="residential">
        <lane id="hwa_hwe_0" index="0" speed="13.89" length="289.60" shape="-1698.40,407.20 -1698.40,696.80"/>
    </edge>
    <edge id="hwa_hwm" from="hwa" to="hwm" priority="3" type="residential">
        <lane id="hwa_hwm_0" index="0" speed="13.89" length="182.40" shape="-1701.60,392.80 -1701.60,210.40"/>
    </edge>
    <edge id="hwb_hwa" from="hwb" to="hwa" priority="3" type="residential">
        <lane id="hwb_hwa_0" index="0" speed="13.89" length="289.60" shape="-1996.80,398.40 -1707.20,398.40"/>
    </edge>
    <edge id="hwb_hwc" from="hwb" to="hwc" priority="3" type="residential">
        <lane id="hwb_hwc_0" index="0" speed="13.89" length="293.60" shape="-1998.40,403.20 -1998.40,696.80"/>
    </edge>
    <edge id="hwc_hwb" from="hwc" to="hwb" priority="3" type="residential">
        <lane id="hwc_hwb_0" index="0" speed="13.89" length="293.60" shape="-2001.60,696.80 -2001.60,403.20"/>
    </edge>
    <edge id="hwc_hwe" from="hwc" to="hwe" priority="3" type="residential">
        <lane id="hwc_hwe_0" index="0" speed="13.89" length="293.60" shape="-1996.80,698.40 -1703.20,698.40"/>
    </edge>
    <edge id="hwe_hwa" from="hwe" to="hwa" priority="3" type="residential">
        <lane id="hwe_hwa_0" index="0" speed="13.89" length="289.60" shape="-1701.60,696.80 -1701.60,407.20"/>
    </edge>
    <edge id="hwe_hwc" from="hwe" to="hwc" priority="3" type="residential">
        <lane id="hwe_hwc_0" index="0" speed="13.89" length="293.60" shape="-1703.20,701.60 -1996.80,701.60"/>
    </edge>
    <edge id="hwf_hxa" from="hwf" to="hxa" priority="3" type="residential">
        <lane id="hwf_hxa_0" index="0" speed="13.89" length="188.80" shape="-5004.00,201.60 -5192.80,201.60"/>
    </edge>
    <edge id="hwf_s1o" from="hwf" to="s1o" priority="9" type="arterial">
        <lane id="hwf_s1o_0" index="0" speed="22.22" length="1691.88" shape="-4996.00,195.20 -3304.12,195.20"/>
        <lane id="hwf_s1o_1" index="1" speed="22.22" length="1691.88" shape="-4996.00,198.40 -3304.12,198.40"/>
    </edge>
    <edge id="hwm_hwa" from="hwm" to="hwa" priority="3" type="residential">
        <lane id="hwm_hwa_0" index="0" speed="13.89" length="182.40" shape="-1698.40,210.40 -1698.40,392.80"/>
    </edge>
    <edge id="hwm_rw" from="hwm" to="rw" priority="9" type="arterial">
        <lane id="hwm_rw_0" index="0" speed="22.22" length="1286.15" shape="-1692.80,195.20 -406.65,195.20"/>
        <lane id="hwm_rw_1" index="1" speed="22.22" length="1286.15" shape="-1692.80,198.40 -406.65,198.40"/>
    </edge>
    <edge id="hwm_s1i" from="hwm" to="s1i" priority="9" type="arterial">
        <lane id="hwm_s1i_0" index="0" speed="22.22" length="988.68" shape="-1707.20,204.80 -2695.88,204.80"/>
        <lane id="hwm_s1i_1" index="1" speed="22.22" length="988.68" shape="-1707.20,201.60 -2695.88,201.60"/>
    </edge>
    <edge id="hxa_hwf" from="hxa" to="hwf" priority="3" type="residential">
        <lane id="hxa_hwf_0" index="0" speed="13.89" length="188.80" shape="-5192.80,198.40 -5004.00,198.40"/>
    </edge>
    <edge id="hxa_hxb" from="hxa" to="hxb" priority="3" type="residential">
        <lane id="hxa_hxb_0" index="0" speed="13.89" length="289.60" shape="-5201.60,192.80 -5201.60,-96.80"/>
    </edge>
    <edge id="hxa_hxe" from="hxa" to="hxe" priority="3" type="residential">
        <lane id="hxa_hxe_0" index="0" speed="13.89" length="289.60" shape="-5207.20,201.60 -5496.80,201.60"/>
    </edge>
    <edge id="hxb_hxa" from="hxb" to="hxa" priority="3" type="residential">
        <lane id="hxb_hxa_0" index="0" speed="13.89" length="289.60" shape="-5198.40,-96.80 -5198.40,192.80"/>
    </edge>
    <edge id="hxb_hxc" from="hxb" to="hxc" priority="3" type="residential">
        <lane id="hxb_hxc_0" index="0" speed="13.89" length="293.60" shape="-5203.20,-98.40 -5496.80,-98.40"/>
    </edge>
    <edge id="hxc_hxb" from="hxc" to="hxb" priority="3" type="residential">
        <lane id="hxc_hxb_0" index="0" speed="13.89" length="293.60" shape="-5496.80,-101.60 -5203.20,-101.60"/>
    </edge>
    <edge id="hxc_hxe" from="hxc" to="hxe" priority="3" type="residential">
        <lane id="hxc_hxe_0" index="0" speed="13.89" length="293.60" shape="-5498.40,-96.80 -5498.40,196.80"/>
    </edge>
    <edge id="hxe_hxa" from="hxe" to="hxa" priority="3" type="residential">
        <lane id="hxe_hxa_0" index="0" speed="13.89" length="289.60" shape="-5496.80,198.40 -5207.20,198.40"/>
    </edge>
    <edge id="hxe_hxc" from="hxe" to="hxc" priority="3" type="residential">
        <lane id="hxe_hxc_0" index="0" speed="13.89" length="293.60" shape="-5501.60,196.80 -5501.60,-96.80"/>
    </edge>
    <edge id="hya_hef" from="hya" to="hef" priority="3" type="residential">
        <lane id="hya_hef_0" index="0" speed="13.89" length="188.80" shape="5792.80,401.60 5604.00,401.60"/>
    </edge>
    <edge id="hya_hyb" from="hya" to="hyb" priority="3" type="residential">
        <lane id="hya_hyb_0" index="0" speed="13.89" length="289.60" shape="5801.60,407.20 5801.60,696.80"/>
    </edge>
    <edge id="hya_hye" from="hya" to="hye" priority="3" type="residential">
        <lane id="hya_hye_0" index="0" speed="13.89" length="289.60" shape="5807.20,398.40 6096.80,398.40"/>
    </edge>
    <edge id="hyb_hya" from="hyb" to="hya" priority="3" type="residential">
        <lane id="hyb_hya_0" index="0" speed="13.89" length="289.60" shape="5798.40,696.80 5798.40,407.20"/>
    </edge>
    <edge id="hyb_hyc" from="hyb" to="hyc" priority="3" type="residential">
        <lane id="hyb_hyc_0" index="0" speed="13.89" length="293.60" shape="5803.20,698.40 6096.80,698.40"/>
    </edge>
    <edge id="hyc_hyb" from="hyc" to="hyb" priority="3" type="residential">
        <lane id="hyc_hyb_0" index="0" speed="13.89" length="293.60" shape="6096.80,701.60 5803.20,701.60"/>
    </edge>
    <edge id="hyc_hye" from="hyc" to="hye" priority="3" type="residential">
        <lane id="hyc_hye_0" index="0" speed="13.89" length="293.60" shape="6098.40,696.80 6098.40,403.20"/>
    </edge>
    <edge id="hye_hya" from="hye" to="hya" priority="3" type="residential">
        <lane id="hye_hya_0" index="0" speed="13.89" length="289.60" shape="6096.80,401.60 5807.20,401.60"/>
    </edge>
    <edge id="hye_hyc" from="hye" to="hyc" priority="3" type="residential">
        <lane id="hye_hyc_0" index="0" speed="13.89" length="293.60" shape="6101.60,403.20 6101.60,696.80"/>
    </edge>
    <edge id="re_cD2" from="re" to="cD2" priority="6" type="cbd">
        <lane id="re_cD2_0" index="0" speed="13.89" length="370.15" shape="980.55,404.80 610.40,404.80"/>
        <lane id="re_cD2_1" index="1" speed="13.89" length="370.15" shape="980.55,401.60 610.40,401.60"/>
    </edge>
    <edge id="re_hem" from="re" to="hem" priority="9" type="arterial">
        <lane id="re_hem_0" index="0" speed="22.22" length="1286.15" shape="1006.65,395.20 2292.80,395.20"/>
        <lane id="re_hem_1" index="1" speed="22.22" length="1286.15" shape="1006.65,398.40 2292.80,398.40"/>
    </edge>
    <edge id="re_rn" from="re" to="rn" priority="8" type="ring">
        <lane id="re_rn_0" index="0" speed="16.67" length="809.63" shape="989.64,417.15 417.15,989.64"/>
        <lane id="re_rn_1" index="1" speed="16.67" length="809.63" shape="987.38,414.89 414.89,987.38"/>
    </edge>
    <edge id="re_rs" from="re" to="rs" priority="8" type="ring">
        <lane id="re_rs_0" index="0" speed="16.67" length="1092.47" shape="982.85,389.64 210.36,-382.85"/>
        <lane id="re_rs_1" index="1" speed="16.67" length="1092.47" shape="985.11,387.38 212.62,-385.11"/>
    </edge>
    <edge id="rn_cC3" from="rn" to="cC3" priority="6" type="cbd">
        <lane id="rn_cC3_0" index="0" speed="13.89" length="370.15" shape="395.20,980.55 395.20,610.40"/>
        <lane id="rn_cC3_1" index="1" speed="13.89" length="370.15" shape="398.40,980.55 398.40,610.40"/>
    </edge>
    <edge id="rn_hn" from="rn" to="hn" priority="9" type="arterial">
        <lane id="rn_hn_0" index="0" speed="22.22" length="989.35" shape="404.80,1006.65 404.80,1996.00"/>
        <lane id="rn_hn_1" index="1" speed="22.22" length="989.35" shape="401.60,1006.65 401.60,1996.00"/>
    </edge>
    <edge id="rn_re" from="rn" to="re" priority="8" type="ring">
        <lane id="rn_re_0" index="0" speed="16.67" length="809.63" shape="410.36,982.85 982.85,410.36"/>
        <lane id="rn_re_1" index="1" speed="16.67" length="809.63" shape="412.62,985.11 985.11,412.62"/>
    </edge>
    <edge id="rn_rw" from="rn" to="rw" priority="8" type="ring">
        <lane id="rn_rw_0" index="0" speed="16.67" length="1092.47" shape="382.85,989.64 -389.64,217.15"/>
        <lane id="rn_rw_1" index="1" speed="16.67" length="1092.47" shape="385.11,987.38 -387.38,214.89"/>
    </edge>
    <edge id="rs_cB0" from="rs" to="cB0" priority="6" type="cbd">
        <lane id="rs_cB0_0" index="0" speed="13.89" length="370.15" shape="204.80,-380.55 204.80,-10.40"/>
        <lane id="rs_cB0_1" index="1" speed="13.89" length="370.15" shape="201.60,-380.55 201.60,-10.40"/>
    </edge>
    <edge id="rs_hs" from="rs" to="hs" priority="9" type="arterial">
        <lane id="rs_hs_0" index="0" speed="22.22" length="989.35" shape="195.20,-406.65 195.20,-1396.00"/>
        <lane id="rs_hs_1" index="1" speed="22.22" length="989.35" shape="198.40,-406.65 198.40,-1396.00"/>
    </edge>
    <edge id="rs_re" from="rs" to="re" priority="8" type="ring">
        <lane id="rs_re_0" index="0" speed="16.67" length="1092.47" shape="217.15,-389.64 989.64,382.85"/>
        <lane id="rs_re_1" index="1" speed="16.67" length="1092.47" shape="214.89,-387.38 987.38,385.11"/>
    </edge>
    <edge id="rs_rw" from="rs" to="rw" priority="8" type="ring">
        <lane id="rs_rw_0" index="0" speed="16.67" length="809.63" shape="189.64,-382.85 -382.85,189.64"/>
        <lane id="rs_rw_1" index="1" speed="16.67" length="809.63" shape="187.38,-385.11 -385.11,187.38"/>
    </edge>
    <edge id="rw_cA1" from="rw" to="cA1" priority="6" type="cbd">
        <lane id="rw_cA1_0" index="0" speed="13.89" length="370.15" shape="-380.55,195.20 -10.40,195.20"/>
        <lane id="rw_cA1_1" index="1" speed="13.89" length="370.15" shape="-380.55,198.40 -10.40,198.40"/>
    </edge>
    <edge id="rw_hwm" from="rw" to="hwm" priority="9" type="arterial">
        <lane id="rw_hwm_0" index="0" speed="22.22" length="1286.15" shape="-406.65,204.80 -1692.80,204.80"/>
        <lane id="rw_hwm_1" index="1" speed="22.22" length="1286.15" shape="-406.65,201.60 -1692.80,201.60"/>
    </edge>
    <edge id="rw_rn" from="rw" to="rn" priority="8" type="ring">
        <lane id="rw_rn_0" index="0" speed="16.67" length="1092.47" shape="-382.85,210.36 389.64,982.85"/>
        <lane id="rw_rn_1" index="1" speed="16.67" length="1092.47" shape="-385.11,212.62 387.38,985.11"/>
    </edge>
    <edge id="rw_rs" from="rw" to="rs" priority="8" type="ring">
        <lane id="rw_rs_0" index="0" speed="16.67" length="809.63" shape="-389.64,182.85 182.85,-389.64"/>
        <lane id="rw_rs_1" index="1" speed="16.67" length="809.63" shape="-387.38,185.11 185.11,-387.38"/>
    </edge>
    <edge id="s1i_hwm" from="s1i" to="hwm" priority="9" type="arterial">
        <lane id="s1i_hwm_0" index="0" speed="22.22" length="988.68" shape="-2695.88,195.20 -1707.20,195.20"/>
        <lane id="s1i_hwm_1" index="1" speed="22.22" length="988.68" shape="-2695.88,198.40 -1707.20,198.40"/>
    </edge>
    <edge id="s1i_s1o" from="s1i" to="s1o" priority="9" type="arterial">
        <lane id="s1i_s1o_0" index="0" speed="22.22" length="589.97" shape="-2705.02,204.80 -3294.98,204.80"/>
        <lane id="s1i_s1o_1" index="1" speed="22.22" length="589.97" shape="-2705.02,201.60 -3294.98,201.60"/>
    </edge>
    <edge id="s1o_hwf" from="s1o" to="hwf" priority="9" type="arterial">
        <lane id="s1o_hwf_0" index="0" speed="22.22" length="1691.88" shape="-3304.12,204.80 -4996.00,204.80"/>
        <lane id="s1o_hwf_1" index="1" speed="22.22" length="1691.88" shape="-3304.12,201.60 -4996.00,201.60"/>
    </edge>
    <edge id="s1o_s1i" from="s1o" to="s1i" priority="9" type="arterial">
        <lane id="s1o_s1i_0" index="0" speed="22.22" length="589.97" shape="-3294.98,195.20 -2705.02,195.20"/>
        <lane id="s1o_s1i_1" index="1" speed="22.22" length="589.97" shape="-3294.98,198.40 -2705.02,198.40"/>
    </edge>
    <edge id="s1o_s1ol0a" from="s1o" to="s1ol0a" priority="2" type="lot">
        <lane id="s1o_s1ol0a_0" index="0" speed="8.33" length="148.48" shape="-3298.47,190.36 -3251.52,49.49"/>
    </edge>
    <edge id="s1ol0a_s1ol0b" from="s1ol0a" to="s1ol0b" priority="2" type="lot">
        <lane id="s1ol0a_s1ol0b_0" index="0" speed="8.33" length="500.00" shape="-3250.00,48.40 -2750.00,48.40"/>
    </edge>
    <edge id="s1ol0b_s1i" from="s1ol0b" to="s1i" priority="2" type="lot">
        <lane id="s1ol0b_s1i_0" index="0" speed="8.33" length="148.48" shape="-2748.48,49.49 -2701.53,190.36"/>
    </edge>
    <edge id="s2i_hem" from="s2i" to="hem" priority="9" type="arterial">
        <lane id="s2i_hem_0" index="0" speed="22.22" length="988.68" shape="3295.88,404.80 2307.20,404.80"/>
        <lane id="s2i_hem_1" index="1" speed="22.22" length="988.68" shape="3295.88,401.60 2307.20,401.60"/>
    </edge>
    <edge id="s2i_s2o" from="s2i" to="s2o" priority="9" type="arterial">
        <lane id="s2i_s2o_0" index="0" speed="22.22" length="589.97" shape="3305.02,395.20 3894.98,395.20"/>
        <lane id="s2i_s2o_1" index="1" speed="22.22" length="589.97" shape="3305.02,398.40 3894.98,398.40"/>
    </edge>
    <edge id="s2o_hef" from="s2o" to="hef" priority="9" type="arterial">
        <lane id="s2o_hef_0" index="0" speed="22.22" length="1691.88" shape="3904.12,395.20 5596.00,395.20"/>
        <lane id="s2o_hef_1" index="1" speed="22.22" length="1691.88" shape="3904.12,398.40 5596.00,398.40"/>
    </edge>
    <edge id="s2o_s2i" from="s2o" to="s2i" priority="9" type="arterial">
        <lane id="s2o_s2i_0" index="0" speed="22.22" length="589.97" shape="3894.98,404.80 3305.02,404.80"/>
        <lane id="s2o_s2i_1" index="1" speed="22.22" length="589.97" shape="3894.98,401.60 3305.02,401.60"/>
    </edge>
    <edge id="s2o_s2ol0a" from="s2o" to="s2ol0a" priority="2" type="lot">
        <lane id="s2o_s2ol0a_0" index="0" speed="8.33" length="148.48" shape="3898.47,409.64 3851.52,550.51"/>
    </edge>
    <edge id="s2ol0a_s2ol0b" from="s2ol0a" to="s2ol0b" priority="2" type="lot">
        <lane id="s2ol0a_s2ol0b_0" index="0" speed="8.33" length="500.00" shape="3850.00,551.60 3350.00,551.60"/>
    </edge>
    <edge id="s2ol0b_s2i" from="s2ol0b" to="s2i" priority="2" type="lot">
        <lane id="s2ol0b_s2i_0" index="0" speed="8.33" length="148.48" shape="3348.48,550.51 3301.53,409.64"/>
    </edge>

    <tlLogic id="cA1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cA2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrryyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="cB0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cB1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cB2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cB3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrryyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="cC0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgGGgg"/>
        <phase duration="3"  state="rrrryyyyyyyy"/>
        <phase duration="42" state="GGGgGrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="cC1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cC2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cC3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="yyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="yrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="cD2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="re" type="static" programID="0" offset="0">
        <phase duration="35" state="GGGggrrrrGGGggrrrr"/>
        <phase duration="5"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="34" state="rrrrrGGggrrrrrGGgg"/>
        <phase duration="5"  state="rrrrryyggrrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG"/>
        <phase duration="5"  state="rrrrrrryyrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="rn" type="static" programID="0" offset="0">
        <phase duration="35" state="GGGggrrrrGGGggrrrr"/>
        <phase duration="5"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="34" state="rrrrrGGggrrrrrGGgg"/>
        <phase duration="5"  state="rrrrryyggrrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG"/>
        <phase duration="5"  state="rrrrrrryyrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="rs" type="static" programID="0" offset="0">
        <phase duration="35" state="GGGggrrrrGGGggrrrr"/>
        <phase duration="5"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="34" state="rrrrrGGggrrrrrGGgg"/>
        <phase duration="5"  state="rrrrryyggrrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG"/>
        <phase duration="5"  state="rrrrrrryyrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="rw" type="static" programID="0" offset="0">
        <phase duration="35" state="rrrrGGGggrrrrGGGgg"/>
        <phase duration="5"  state="rrrryyyyyrrrryyyyy"/>
        <phase duration="34" state="GGggrrrrrGGggrrrrr"/>
        <phase duration="5"  state="yyggrrrrryyggrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGGrrrrr"/>
        <phase duration="5"  state="rryyrrrrrrryyrrrrr"/>
    </tlLogic>

    <junction id="cA0" type="priority" x="0.00" y="0.00" incLanes="cA1_cA0_0 cA1_cA0_1 cB0_cA0_0 cB0_cA0_1" intLanes=":cA0_0_0 :cA0_0_1 :cA0_2_0 :cA0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cA1" type="traffic_light" x="0.00" y="200.00" incLanes="cA2_cA1_0 cA2_cA1_1 cB1_cA1_0 cB1_cA1_1 cA0_cA1_0 cA0_cA1_1 rw_cA1_0 rw_cA1_1" intLanes=":cA1_0_0 :cA1_1_0 :cA1_1_1 :cA1_20_0 :cA1_21_0 :cA1_5_0 :cA1_6_0 :cA1_6_1 :cA1_22_0 :cA1_23_0 :cA1_10_0 :cA1_11_0 :cA1_11_1 :cA1_24_0 :cA1_25_0 :cA1_15_0 :cA1_16_0 :cA1_16_1 :cA1_26_0 :cA1_27_0" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60 -6.84,191.82 -7.40,192.60 -8.18,193.16 -9.18,193.49 -10.40,193.60 -10.40,206.40 -8.18,206.84 -7.40,207.40 -6.84,208.18 -6.51,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cA2" type="traffic_light" x="0.00" y="400.00" incLanes="cA3_cA2_0 cA3_cA2_1 cB2_cA2_0 cB2_cA2_1 cA1_cA2_0 cA1_cA2_1" intLanes=":cA2_0_0 :cA2_0_1 :cA2_12_0 :cA2_13_0 :cA2_4_0 :cA2_4_1 :cA2_6_0 :cA2_14_0 :cA2_8_0 :cA2_9_0 :cA2_9_1 :cA2_15_0" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="cA3" type="priority" x="0.00" y="600.00" incLanes="cB3_cA3_0 cB3_cA3_1 cA2_cA3_0 cA2_cA3_1" intLanes=":cA3_0_0 :cA3_0_1 :cA3_2_0 :cA3_2_1" shape="6.40,606.40 6.40,593.60 -6.40,593.60 -6.04,597.51 -4.98,600.71 -3.20,603.20 -0.71,604.98 2.49,606.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cB0" type="traffic_light" x="200.00" y="0.00" incLanes="cB1_cB0_0 cB1_cB0_1 cC0_cB0_0 cC0_cB0_1 rs_cB0_0 rs_cB0_1 cA0_cB0_0 cA0_cB0_1" intLanes=":cB0_0_0 :cB0_1_0 :cB0_1_1 :cB0_20_0 :cB0_21_0 :cB0_5_0 :cB0_6_0 :cB0_6_1 :cB0_22_0 :cB0_23_0 :cB0_10_0 :cB0_11_0 :cB0_11_1 :cB0_24_0 :cB0_25_0 :cB0_15_0 :cB0_16_0 :cB0_16_1 :cB0_26_0 :cB0_27_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 208.18,-6.84 207.40,-7.40 206.84,-8.18 206.51,-9.18 206.40,-10.40 193.60,-10.40 193.16,-8.18 192.60,-7.40 191.82,-6.84 190.82,-6.51 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cB1" type="traffic_light" x="200.00" y="200.00" incLanes="cB2_cB1_0 cB2_cB1_1 cC1_cB1_0 cC1_cB1_1 cB0_cB1_0 cB0_cB1_1 cA1_cB1_0 cA1_cB1_1" intLanes=":cB1_0_0 :cB1_1_0 :cB1_1_1 :cB1_20_0 :cB1_21_0 :cB1_5_0 :cB1_6_0 :cB1_6_1 :cB1_22_0 :cB1_23_0 :cB1_10_0 :cB1_11_0 :cB1_11_1 :cB1_24_0 :cB1_25_0 :cB1_15_0 :cB1_16_0 :cB1_16_1 :cB1_26_0 :cB1_27_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cB2" type="traffic_light" x="200.00" y="400.00" incLanes="cB3_cB2_0 cB3_cB2_1 cC2_cB2_0 cC2_cB2_1 cB1_cB2_0 cB1_cB2_1 cA2_cB2_0 cA2_cB2_1" intLanes=":cB2_0_0 :cB2_1_0 :cB2_1_1 :cB2_20_0 :cB2_21_0 :cB2_5_0 :cB2_6_0 :cB2_6_1 :cB2_22_0 :cB2_23_0 :cB2_10_0 :cB2_11_0 :cB2_11_1 :cB2_24_0 :cB2_25_0 :cB2_15_0 :cB2_16_0 :cB2_16_1 :cB2_26_0 :cB2_27_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cB3" type="traffic_light" x="200.00" y="600.00" incLanes="cC3_cB3_0 cC3_cB3_1 cB2_cB3_0 cB2_cB3_1 cA3_cB3_0 cA3_cB3_1" intLanes=":cB3_0_0 :cB3_0_1 :cB3_12_0 :cB3_13_0 :cB3_4_0 :cB3_4_1 :cB3_6_0 :cB3_14_0 :cB3_8_0 :cB3_9_0 :cB3_9_1 :cB3_15_0" shape="210.40,606.40 210.40,593.60 208.18,593.16 207.40,592.60 206.84,591.82 206.51,590.82 206.40,589.60 193.60,589.60 193.16,591.82 192.60,592.60 191.82,593.16 190.82,593.49 189.60,593.60 189.60,606.40">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="cC0" type="traffic_light" x="400.00" y="0.00" incLanes="cC1_cC0_0 cC1_cC0_1 cD0_cC0_0 cD0_cC0_1 cB0_cC0_0 cB0_cC0_1" intLanes=":cC0_0_0 :cC0_0_1 :cC0_2_0 :cC0_12_0 :cC0_4_0 :cC0_5_0 :cC0_5_1 :cC0_13_0 :cC0_8_0 :cC0_8_1 :cC0_14_0 :cC0_15_0" shape="393.60,10.40 406.40,10.40 406.84,8.18 407.40,7.40 408.18,6.84 409.18,6.51 410.40,6.40 410.40,-6.40 389.60,-6.40 389.60,6.40 391.82,6.84 392.60,7.40 393.16,8.18 393.49,9.18">
        <request index="0"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="1"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="2"  response="011101100000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="1"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="cC1" type="traffic_light" x="400.00" y="200.00" incLanes="cC2_cC1_0 cC2_cC1_1 cD1_cC1_0 cD1_cC1_1 cC0_cC1_0 cC0_cC1_1 cB1_cC1_0 cB1_cC1_1" intLanes=":cC1_0_0 :cC1_1_0 :cC1_1_1 :cC1_20_0 :cC1_21_0 :cC1_5_0 :cC1_6_0 :cC1_6_1 :cC1_22_0 :cC1_23_0 :cC1_10_0 :cC1_11_0 :cC1_11_1 :cC1_24_0 :cC1_25_0 :cC1_15_0 :cC1_16_0 :cC1_16_1 :cC1_26_0 :cC1_27_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cC2" type="traffic_light" x="400.00" y="400.00" incLanes="cC3_cC2_0 cC3_cC2_1 cD2_cC2_0 cD2_cC2_1 cC1_cC2_0 cC1_cC2_1 cB2_cC2_0 cB2_cC2_1" intLanes=":cC2_0_0 :cC2_1_0 :cC2_1_1 :cC2_20_0 :cC2_21_0 :cC2_5_0 :cC2_6_0 :cC2_6_1 :cC2_22_0 :cC2_23_0 :cC2_10_0 :cC2_11_0 :cC2_11_1 :cC2_24_0 :cC2_25_0 :cC2_15_0 :cC2_16_0 :cC2_16_1 :cC2_26_0 :cC2_27_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cC3" type="traffic_light" x="400.00" y="600.00" incLanes="rn_cC3_0 rn_cC3_1 cD3_cC3_0 cD3_cC3_1 cC2_cC3_0 cC2_cC3_1 cB3_cC3_0 cB3_cC3_1" intLanes=":cC3_0_0 :cC3_1_0 :cC3_1_1 :cC3_20_0 :cC3_21_0 :cC3_5_0 :cC3_6_0 :cC3_6_1 :cC3_22_0 :cC3_23_0 :cC3_10_0 :cC3_11_0 :cC3_11_1 :cC3_24_0 :cC3_25_0 :cC3_15_0 :cC3_16_0 :cC3_16_1 :cC3_26_0 :cC3_27_0" shape="393.60,610.40 406.40,610.40 406.84,608.18 407.40,607.40 408.18,606.84 409.18,606.51 410.40,606.40 410.40,593.60 408.18,593.16 407.40,592.60 406.84,591.82 406.51,590.82 406.40,589.60 393.60,589.60 393.16,591.82 392.60,592.60 391.82,593.16 390.82,593.49 389.60,593.60 389.60,606.40 391.82,606.84 392.60,607.40 393.16,608.18 393.49,609.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cD0" type="priority" x="600.00" y="0.00" incLanes="cD1_cD0_0 cD1_cD0_1 cC0_cD0_0 cC0_cD0_1" intLanes=":cD0_0_0 :cD0_0_1 :cD0_2_0 :cD0_2_1" shape="593.60,6.40 606.40,6.40 606.04,2.49 604.98,-0.71 603.20,-3.20 600.71,-4.98 597.51,-6.04 593.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cD1" type="traffic_light" x="600.00" y="200.00" incLanes="cD2_cD1_0 cD2_cD1_1 cD0_cD1_0 cD0_cD1_1 cC1_cD1_0 cC1_cD1_1" intLanes=":cD1_0_0 :cD1_1_0 :cD1_1_1 :cD1_12_0 :cD1_4_0 :cD1_4_1 :cD1_13_0 :cD1_14_0 :cD1_8_0 :cD1_8_1 :cD1_10_0 :cD1_15_0" shape="593.60,210.40 606.40,210.40 606.40,189.60 593.60,189.60 593.16,191.82 592.60,192.60 591.82,193.16 590.82,193.49 589.60,193.60 589.60,206.40 591.82,206.84 592.60,207.40 593.16,208.18 593.49,209.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="cD2" type="traffic_light" x="600.00" y="400.00" incLanes="cD3_cD2_0 cD3_cD2_1 re_cD2_0 re_cD2_1 cD1_cD2_0 cD1_cD2_1 cC2_cD2_0 cC2_cD2_1" intLanes=":cD2_0_0 :cD2_1_0 :cD2_1_1 :cD2_20_0 :cD2_21_0 :cD2_5_0 :cD2_6_0 :cD2_6_1 :cD2_22_0 :cD2_23_0 :cD2_10_0 :cD2_11_0 :cD2_11_1 :cD2_24_0 :cD2_25_0 :cD2_15_0 :cD2_16_0 :cD2_16_1 :cD2_26_0 :cD2_27_0" shape="593.60,410.40 606.40,410.40 606.84,408.18 607.40,407.40 608.18,406.84 609.18,406.51 610.40,406.40 610.40,393.60 608.18,393.16 607.40,392.60 606.84,391.82 606.51,390.82 606.40,389.60 593.60,389.60 593.16,391.82 592.60,392.60 591.82,393.16 590.82,393.49 589.60,393.60 589.60,406.40 591.82,406.84 592.60,407.40 593.16,408.18 593.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cD3" type="priority" x="600.00" y="600.00" incLanes="cD2_cD3_0 cD2_cD3_1 cC3_cD3_0 cC3_cD3_1" intLanes=":cD3_0_0 :cD3_0_1 :cD3_2_0 :cD3_2_1" shape="606.40,593.60 593.60,593.60 593.60,606.40 597.51,606.04 600.71,604.98 603.20,603.20 604.98,600.71 606.04,597.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="hea" type="priority" x="2300.00" y="200.00" incLanes="hem_hea_0 heb_hea_0 hee_hea_0" intLanes=":hea_0_0 :hea_9_0 :hea_10_0 :hea_3_0 :hea_4_0 :hea_5_0 :hea_6_0 :hea_7_0 :hea_11_0" shape="2296.80,207.20 2303.20,207.20 2303.64,204.98 2304.20,204.20 2304.98,203.64 2305.98,203.31 2307.20,203.20 2307.20,196.80 2304.98,196.36 2304.20,195.80 2303.64,195.02 2303.31,194.02 2303.20,192.80 2296.80,192.80">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="heb" type="priority" x="2600.00" y="200.00" incLanes="hec_heb_0 hea_heb_0" intLanes=":heb_0_0 :heb_1_0" shape="2603.20,196.80 2596.80,196.80 2596.80,203.20 2600.36,202.49 2601.60,201.60 2602.49,200.36 2603.02,198.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hec" type="priority" x="2600.00" y="-100.00" incLanes="heb_hec_0 hee_hec_0" intLanes=":hec_0_0 :hec_1_0" shape="2596.80,-96.80 2603.20,-96.80 2602.49,-100.36 2601.60,-101.60 2600.36,-102.49 2598.76,-103.02 2596.80,-103.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hee" type="priority" x="2300.00" y="-100.00" incLanes="hea_hee_0 hec_hee_0" intLanes=":hee_0_0 :hee_1_0" shape="2296.80,-96.80 2303.20,-96.80 2303.20,-103.20 2299.64,-102.49 2298.40,-101.60 2297.51,-100.36 2296.98,-98.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hef" type="priority" x="5600.00" y="400.00" incLanes="hya_hef_0 s2o_hef_0 s2o_hef_1" intLanes=":hef_0_0 :hef_0_1 :hef_2_0" shape="5604.00,403.20 5604.00,396.80 5600.97,395.97 5599.03,394.43 5597.79,393.84 5596.00,393.60 5596.00,406.40 5599.03,405.57 5600.97,404.03 5602.21,403.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hem" type="priority" x="2300.00" y="400.00" incLanes="s2i_hem_0 s2i_hem_1 hea_hem_0 re_hem_0 re_hem_1" intLanes=":hem_0_0 :hem_0_1 :hem_11_0 :hem_12_0 :hem_4_0 :hem_5_0 :hem_6_0 :hem_7_0 :hem_8_0 :hem_8_1 :hem_13_0" shape="2307.20,406.40 2307.20,393.60 2304.98,393.16 2304.20,392.60 2303.64,391.82 2303.31,390.82 2303.20,389.60 2296.80,389.60 2296.36,391.82 2295.80,392.60 2295.02,393.16 2294.02,393.49 2292.80,393.60 2292.80,406.40">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00010000100" foes="00010000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00001000100" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="hn" type="priority" x="400.00" y="2000.00" incLanes="hna_hn_0 rn_hn_0 rn_hn_1" intLanes=":hn_0_0 :hn_0_1 :hn_2_0" shape="396.80,2004.00 403.20,2004.00 404.03,2000.97 405.57,1999.03 406.16,1997.79 406.40,1996.00 393.60,1996.00 394.43,1999.03 395.97,2000.97 396.56,2002.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hna" type="priority" x="400.00" y="2200.00" incLanes="hne_hna_0 hn_hna_0 hnb_hna_0" intLanes=":hna_0_0 :hna_1_0 :hna_9_0 :hna_3_0 :hna_10_0 :hna_11_0 :hna_6_0 :hna_7_0 :hna_8_0" shape="396.80,2207.20 403.20,2207.20 403.20,2192.80 396.80,2192.80 396.36,2195.02 395.80,2195.80 395.02,2196.36 394.02,2196.69 392.80,2196.80 392.80,2203.20 395.02,2203.64 395.80,2204.20 396.36,2204.98 396.69,2205.98">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="hnb" type="priority" x="100.00" y="2200.00" incLanes="hnc_hnb_0 hna_hnb_0" intLanes=":hnb_0_0 :hnb_1_0" shape="96.80,2203.20 103.20,2203.20 103.20,2196.80 99.64,2197.51 98.40,2198.40 97.51,2199.64 96.98,2201.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hnc" type="priority" x="100.00" y="2500.00" incLanes="hne_hnc_0 hnb_hnc_0" intLanes=":hnc_0_0 :hnc_1_0" shape="103.20,2503.20 103.20,2496.80 96.80,2496.80 97.51,2500.36 98.40,2501.60 99.64,2502.49 101.24,2503.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hne" type="priority" x="400.00" y="2500.00" incLanes="hna_hne_0 hnc_hne_0" intLanes=":hne_0_0 :hne_1_0" shape="403.20,2496.80 396.80,2496.80 396.80,2503.20 400.36,2502.49 401.60,2501.60 402.49,2500.36 403.02,2498.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hs" type="priority" x="200.00" y="-1400.00" incLanes="rs_hs_0 rs_hs_1 hsa_hs_0" intLanes=":hs_0_0 :hs_1_0 :hs_1_1" shape="193.60,-1396.00 206.40,-1396.00 205.57,-1399.03 204.03,-1400.97 203.44,-1402.21 203.20,-1404.00 196.80,-1404.00 195.97,-1400.97 194.43,-1399.03 193.84,-1397.79">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hsa" type="priority" x="200.00" y="-1600.00" incLanes="hs_hsa_0 hsb_hsa_0 hse_hsa_0" intLanes=":hsa_0_0 :hsa_9_0 :hsa_10_0 :hsa_3_0 :hsa_4_0 :hsa_5_0 :hsa_6_0 :hsa_7_0 :hsa_11_0" shape="196.80,-1592.80 203.20,-1592.80 203.64,-1595.02 204.20,-1595.80 204.98,-1596.36 205.98,-1596.69 207.20,-1596.80 207.20,-1603.20 204.98,-1603.64 204.20,-1604.20 203.64,-1604.98 203.31,-1605.98 203.20,-1607.20 196.80,-1607.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="hsb" type="priority" x="500.00" y="-1600.00" incLanes="hsc_hsb_0 hsa_hsb_0" intLanes=":hsb_0_0 :hsb_1_0" shape="503.20,-1603.20 496.80,-1603.20 496.80,-1596.80 500.36,-1597.51 501.60,-1598.40 502.49,-1599.64 503.02,-1601.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hsc" type="priority" x="500.00" y="-1900.00" incLanes="hsb_hsc_0 hse_hsc_0" intLanes=":hsc_0_0 :hsc_1_0" shape="496.80,-1896.80 503.20,-1896.80 502.49,-1900.36 501.60,-1901.60 500.36,-1902.49 498.76,-1903.02 496.80,-1903.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hse" type="priority" x="200.00" y="-1900.00" incLanes="hsa_hse_0 hsc_hse_0" intLanes=":hse_0_0 :hse_1_0" shape="196.80,-1896.80 203.20,-1896.80 203.20,-1903.20 199.64,-1902.49 198.40,-1901.60 197.51,-1900.36 196.98,-1898.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hwa" type="priority" x="-1700.00" y="400.00" incLanes="hwe_hwa_0 hwm_hwa_0 hwb_hwa_0" intLanes=":hwa_0_0 :hwa_1_0 :hwa_9_0 :hwa_3_0 :hwa_10_0 :hwa_11_0 :hwa_6_0 :hwa_7_0 :hwa_8_0" shape="-1703.20,407.20 -1696.80,407.20 -1696.80,392.80 -1703.20,392.80 -1703.64,395.02 -1704.20,395.80 -1704.98,396.36 -1705.98,396.69 -1707.20,396.80 -1707.20,403.20 -1704.98,403.64 -1704.20,404.20 -1703.64,404.98 -1703.31,405.98">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="hwb" type="priority" x="-2000.00" y="400.00" incLanes="hwc_hwb_0 hwa_hwb_0" intLanes=":hwb_0_0 :hwb_1_0" shape="-2003.20,403.20 -1996.80,403.20 -1996.80,396.80 -2000.36,397.51 -2001.60,398.40 -2002.49,399.64 -2003.02,401.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hwc" type="priority" x="-2000.00" y="700.00" incLanes="hwe_hwc_0 hwb_hwc_0" intLanes=":hwc_0_0 :hwc_1_0" shape="-1996.80,703.20 -1996.80,696.80 -2003.20,696.80 -2002.49,700.36 -2001.60,701.60 -2000.36,702.49 -1998.76,703.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hwe" type="priority" x="-1700.00" y="700.00" incLanes="hwa_hwe_0 hwc_hwe_0" intLanes=":hwe_0_0 :hwe_1_0" shape="-1696.80,696.80 -1703.20,696.80 -1703.20,703.20 -1699.64,702.49 -1698.40,701.60 -1697.51,700.36 -1696.98,698.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hwf" type="priority" x="-5000.00" y="200.00" incLanes="s1o_hwf_0 s1o_hwf_1 hxa_hwf_0" intLanes=":hwf_0_0 :hwf_1_0 :hwf_1_1" shape="-4996.00,206.40 -4996.00,193.60 -4999.03,194.43 -5000.97,195.97 -5002.21,196.56 -5004.00,196.80 -5004.00,203.20 -5000.97,204.03 -4999.03,205.57 -4997.79,206.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hwm" type="priority" x="-1700.00" y="200.00" incLanes="hwa_hwm_0 rw_hwm_0 rw_hwm_1 s1i_hwm_0 s1i_hwm_1" intLanes=":hwm_0_0 :hwm_1_0 :hwm_2_0 :hwm_3_0 :hwm_4_0 :hwm_4_1 :hwm_11_0 :hwm_7_0 :hwm_7_1 :hwm_12_0 :hwm_13_0" shape="-1703.20,210.40 -1696.80,210.40 -1696.36,208.18 -1695.80,207.40 -1695.02,206.84 -1694.02,206.51 -1692.80,206.40 -1692.80,193.60 -1707.20,193.60 -1707.20,206.40 -1704.98,206.84 -1704.20,207.40 -1703.64,208.18 -1703.31,209.18">
        <request index="0"  response="00000110000" foes="00000110000" cont="0"/>
        <request index="1"  response="01110110000" foes="01111110000" cont="0"/>
        <request index="2"  response="01000001000" foes="01000001000" cont="0"/>
        <request index="3"  response="00000000000" foes="01000000100" cont="0"/>
        <request index="4"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="6"  response="00110000010" foes="00110000010" cont="1"/>
        <request index="7"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="8"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="9"  response="00000111000" foes="00000111110" cont="1"/>
        <request index="10" response="00000110000" foes="00000110000" cont="1"/>
    </junction>
    <junction id="hxa" type="priority" x="-5200.00" y="200.00" incLanes="hwf_hxa_0 hxb_hxa_0 hxe_hxa_0" intLanes=":hxa_0_0 :hxa_9_0 :hxa_10_0 :hxa_3_0 :hxa_4_0 :hxa_5_0 :hxa_6_0 :hxa_7_0 :hxa_11_0" shape="-5192.80,203.20 -5192.80,196.80 -5195.02,196.36 -5195.80,195.80 -5196.36,195.02 -5196.69,194.02 -5196.80,192.80 -5203.20,192.80 -5203.64,195.02 -5204.20,195.80 -5204.98,196.36 -5205.98,196.69 -5207.20,196.80 -5207.20,203.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="hxb" type="priority" x="-5200.00" y="-100.00" incLanes="hxa_hxb_0 hxc_hxb_0" intLanes=":hxb_0_0 :hxb_1_0" shape="-5203.20,-96.80 -5196.80,-96.80 -5197.51,-100.36 -5198.40,-101.60 -5199.64,-102.49 -5201.24,-103.02 -5203.20,-103.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hxc" type="priority" x="-5500.00" y="-100.00" incLanes="hxe_hxc_0 hxb_hxc_0" intLanes=":hxc_0_0 :hxc_1_0" shape="-5503.20,-96.80 -5496.80,-96.80 -5496.80,-103.20 -5500.36,-102.49 -5501.60,-101.60 -5502.49,-100.36 -5503.02,-98.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hxe" type="priority" x="-5500.00" y="200.00" incLanes="hxa_hxe_0 hxc_hxe_0" intLanes=":hxe_0_0 :hxe_1_0" shape="-5496.80,203.20 -5496.80,196.80 -5503.20,196.80 -5502.49,200.36 -5501.60,201.60 -5500.36,202.49 -5498.76,203.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hya" type="priority" x="5800.00" y="400.00" incLanes="hyb_hya_0 hye_hya_0 hef_hya_0" intLanes=":hya_0_0 :hya_1_0 :hya_2_0 :hya_3_0 :hya_4_0 :hya_9_0 :hya_6_0 :hya_10_0 :hya_11_0" shape="5796.80,407.20 5803.20,407.20 5803.64,404.98 5804.20,404.20 5804.98,403.64 5805.98,403.31 5807.20,403.20 5807.20,396.80 5792.80,396.80 5792.80,403.20 5795.02,403.64 5795.80,404.20 5796.36,404.98 5796.69,405.98">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="hyb" type="priority" x="5800.00" y="700.00" incLanes="hyc_hyb_0 hya_hyb_0" intLanes=":hyb_0_0 :hyb_1_0" shape="5803.20,703.20 5803.20,696.80 5796.80,696.80 5797.51,700.36 5798.40,701.60 5799.64,702.49 5801.24,703.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hyc" type="priority" x="6100.00" y="700.00" incLanes="hye_hyc_0 hyb_hyc_0" intLanes=":hyc_0_0 :hyc_1_0" shape="6103.20,696.80 6096.80,696.80 6096.80,703.20 6100.36,702.49 6101.60,701.60 6102.49,700.36 6103.02,698.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hye" type="priority" x="6100.00" y="400.00" incLanes="hyc_hye_0 hya_hye_0" intLanes=":hye_0_0 :hye_1_0" shape="6096.80,403.20 6103.20,403.20 6102.49,399.64 6101.60,398.40 6100.36,397.51 6098.76,396.98 6096.80,396.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="re" type="traffic_light" x="1000.00" y="400.00" incLanes="hem_re_0 hem_re_1 rs_re_0 rs_re_1 cD2_re_0 cD2_re_1 rn_re_0 rn_re_1" intLanes=":re_0_0 :re_1_0 :re_1_1 :re_18_0 :re_19_0 :re_5_0 :re_6_0 :re_20_0 :re_21_0 :re_9_0 :re_10_0 :re_10_1 :re_22_0 :re_23_0 :re_14_0 :re_15_0 :re_24_0 :re_25_0" shape="1006.65,406.40 1006.65,393.60 1002.52,393.21 999.69,392.08 997.62,390.29 995.80,387.92 993.69,385.04 990.77,381.72 981.72,390.77 982.85,392.34 982.84,392.89 982.46,393.29 981.69,393.52 980.55,393.60 980.55,406.40 982.46,406.71 982.84,407.11 982.85,407.66 982.47,408.36 981.72,409.23 990.77,418.28 994.51,414.65 997.82,411.68 1000.68,409.37 1003.11,407.72 1005.10,406.73">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="010000110010000000" foes="011000110111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001110" foes="110001110000001110" cont="0"/>
        <request index="7"  response="001001110000001110" foes="001011110000001110" cont="1"/>
        <request index="8"  response="001000000000001000" foes="001000000000001000" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="010000000010000110" foes="111000000011000110" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001110000001110" foes="000001110110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110001011110" cont="1"/>
        <request index="17" response="000001000001000000" foes="000001000001000000" cont="1"/>
    </junction>
    <junction id="rn" type="traffic_light" x="400.00" y="1000.00" incLanes="hn_rn_0 hn_rn_1 re_rn_0 re_rn_1 cC3_rn_0 cC3_rn_1 rw_rn_0 rw_rn_1" intLanes=":rn_0_0 :rn_1_0 :rn_1_1 :rn_18_0 :rn_19_0 :rn_5_0 :rn_6_0 :rn_20_0 :rn_21_0 :rn_9_0 :rn_10_0 :rn_10_1 :rn_22_0 :rn_23_0 :rn_14_0 :rn_15_0 :rn_24_0 :rn_25_0" shape="393.60,1006.65 406.40,1006.65 406.79,1002.52 407.92,999.69 409.71,997.62 412.08,995.80 414.96,993.69 418.28,990.77 409.23,981.72 407.66,982.85 407.11,982.84 406.71,982.46 406.48,981.69 406.40,980.55 393.60,980.55 393.29,982.46 392.89,982.84 392.34,982.85 391.64,982.47 390.77,981.72 381.72,990.77 385.35,994.51 388.32,997.82 390.63,1000.68 392.28,1003.11 393.27,1005.10">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="010000110010000000" foes="011000110111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001110" foes="110001110000001110" cont="0"/>
        <request index="7"  response="001001110000001110" foes="001011110000001110" cont="1"/>
        <request index="8"  response="001000000000001000" foes="001000000000001000" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="010000000010000110" foes="111000000011000110" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001110000001110" foes="000001110110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110001011110" cont="1"/>
        <request index="17" response="000001000001000000" foes="000001000001000000" cont="1"/>
    </junction>
    <junction id="rs" type="traffic_light" x="200.00" y="-400.00" incLanes="cB0_rs_0 cB0_rs_1 re_rs_0 re_rs_1 hs_rs_0 hs_rs_1 rw_rs_0 rw_rs_1" intLanes=":rs_0_0 :rs_1_0 :rs_1_1 :rs_18_0 :rs_19_0 :rs_5_0 :rs_6_0 :rs_20_0 :rs_21_0 :rs_9_0 :rs_10_0 :rs_10_1 :rs_22_0 :rs_23_0 :rs_14_0 :rs_15_0 :rs_24_0 :rs_25_0" shape="193.60,-380.55 206.40,-380.55 206.71,-382.46 207.11,-382.84 207.66,-382.85 208.36,-382.47 209.23,-381.72 218.28,-390.77 214.65,-394.51 211.68,-397.82 209.37,-400.68 207.72,-403.11 206.73,-405.10 206.40,-406.65 193.60,-406.65 192.28,-403.11 190.63,-400.68 188.32,-397.82 185.35,-394.51 181.72,-390.77 190.77,-381.72 192.34,-382.85 192.89,-382.84 193.29,-382.46 193.52,-381.69">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="010000110010000000" foes="011000110111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001110" foes="110001110000001110" cont="0"/>
        <request index="7"  response="001001110000001110" foes="001011110000001110" cont="1"/>
        <request index="8"  response="001000000000001000" foes="001000000000001000" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="010000000010000110" foes="111000000011000110" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001110000001110" foes="000001110110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110001011110" cont="1"/>
        <request index="17" response="000001000001000000" foes="000001000001000000" cont="1"/>
    </junction>
    <junction id="rw" type="traffic_light" x="-400.00" y="200.00" incLanes="rn_rw_0 rn_rw_1 cA1_rw_0 cA1_rw_1 rs_rw_0 rs_rw_1 hwm_rw_0 hwm_rw_1" intLanes=":rw_0_0 :rw_1_0 :rw_18_0 :rw_19_0 :rw_4_0 :rw_5_0 :rw_5_1 :rw_20_0 :rw_21_0 :rw_9_0 :rw_10_0 :rw_22_0 :rw_23_0 :rw_13_0 :rw_14_0 :rw_14_1 :rw_24_0 :rw_25_0" shape="-390.77,218.28 -381.72,209.23 -382.85,207.66 -382.84,207.11 -382.46,206.71 -381.69,206.48 -380.55,206.40 -380.55,193.60 -382.46,193.29 -382.84,192.89 -382.85,192.34 -382.47,191.64 -381.72,190.77 -390.77,181.72 -394.51,185.35 -397.82,188.32 -400.68,190.63 -403.11,192.28 -405.10,193.27 -406.65,193.60 -406.65,206.40 -403.11,207.72 -400.68,209.37 -397.82,211.68 -394.51,214.65">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011100000011100000" foes="011101100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="1"/>
        <request index="3"  response="010000010000000000" foes="010000010000000000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="5"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001100100000000100" foes="001101110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011100000" foes="011100000011101100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="1"/>
        <request index="12" response="000000000010000010" foes="000000000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="14" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000100001100100" foes="000000110001101110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="s1i" type="priority" x="-2700.00" y="200.00" incLanes="hwm_s1i_0 hwm_s1i_1 s1ol0b_s1i_0 s1o_s1i_0 s1o_s1i_1" intLanes=":s1i_0_0 :s1i_0_1 :s1i_8_0 :s1i_3_0 :s1i_4_0 :s1i_5_0 :s1i_5_1 :s1i_9_0" shape="-2695.88,206.40 -2695.88,193.60 -2697.62,193.18 -2698.35,192.66 -2699.00,191.93 -2699.55,191.00 -2700.01,189.85 -2703.05,190.86 -2702.86,192.38 -2703.08,192.92 -2703.52,193.30 -2704.16,193.52 -2705.02,193.60 -2705.02,206.40">
        <request index="0" response="00000000" foes="10010000" cont="0"/>
        <request index="1" response="00000000" foes="10010000" cont="0"/>
        <request index="2" response="01100000" foes="01100000" cont="1"/>
        <request index="3" response="01100000" foes="01100000" cont="0"/>
        <request index="4" response="01100011" foes="11100011" cont="0"/>
        <request index="5" response="00000000" foes="00011100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00010011" foes="00010011" cont="1"/>
    </junction>
    <junction id="s1o" type="priority" x="-3300.00" y="200.00" incLanes="s1i_s1o_0 s1i_s1o_1 hwf_s1o_0 hwf_s1o_1" intLanes=":s1o_0_0 :s1o_0_1 :s1o_8_0 :s1o_9_0 :s1o_4_0 :s1o_5_0 :s1o_5_1 :s1o_10_0" shape="-3294.98,206.40 -3294.98,193.60 -3296.48,193.30 -3296.92,192.92 -3297.14,192.38 -3297.15,191.70 -3296.95,190.86 -3299.99,189.85 -3301.00,191.93 -3301.65,192.66 -3302.38,193.18 -3303.21,193.50 -3304.12,193.60 -3304.12,206.40">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="01110000" foes="01110000" cont="1"/>
        <request index="3" response="01100000" foes="01100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000000" foes="00001100" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="1"/>
    </junction>
    <junction id="s1ol0a" type="priority" x="-3250.00" y="50.00" incLanes="s1o_s1ol0a_0" intLanes=":s1ol0a_0_0" shape="-3250.00,50.00 -3250.00,46.80 -3251.36,47.04 -3251.91,47.35 -3252.37,47.77 -3252.75,48.32 -3253.04,48.99">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1ol0b" type="priority" x="-2750.00" y="50.00" incLanes="s1ol0a_s1ol0b_0" intLanes=":s1ol0b_0_0" shape="-2750.00,50.00 -2746.96,48.99 -2747.63,47.77 -2748.09,47.35 -2748.64,47.04 -2749.27,46.86 -2750.00,46.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2i" type="priority" x="3300.00" y="400.00" incLanes="s2ol0b_s2i_0 s2o_s2i_0 s2o_s2i_1 hem_s2i_0 hem_s2i_1" intLanes=":s2i_0_0 :s2i_1_0 :s2i_2_0 :s2i_2_1 :s2i_8_0 :s2i_5_0 :s2i_5_1 :s2i_9_0" shape="3300.01,410.15 3303.05,409.14 3302.86,407.62 3303.08,407.08 3303.52,406.70 3304.16,406.48 3305.02,406.40 3305.02,393.60 3295.88,393.60 3295.88,406.40 3297.62,406.82 3298.35,407.34 3299.00,408.07 3299.55,409.00">
        <request index="0" response="00001100" foes="00001100" cont="0"/>
        <request index="1" response="01101100" foes="01111100" cont="0"/>
        <request index="2" response="00000000" foes="10000011" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="01100010" foes="01100010" cont="1"/>
        <request index="5" response="00000000" foes="00010010" cont="0"/>
        <request index="6" response="00000000" foes="00010010" cont="0"/>
        <request index="7" response="00001100" foes="00001100" cont="1"/>
    </junction>
    <junction id="s2o" type="priority" x="3900.00" y="400.00" incLanes="hef_s2o_0 hef_s2o_1 s2i_s2o_0 s2i_s2o_1" intLanes=":s2o_0_0 :s2o_1_0 :s2o_1_1 :s2o_8_0 :s2o_4_0 :s2o_4_1 :s2o_9_0 :s2o_10_0" shape="3904.12,406.40 3904.12,393.60 3894.98,393.60 3894.98,406.40 3896.48,406.70 3896.92,407.08 3897.14,407.62 3897.15,408.30 3896.95,409.14 3899.99,410.15 3901.00,408.07 3901.65,407.34 3902.38,406.82 3903.21,406.50">
        <request index="0" response="00000000" foes="01000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00000000" foes="11000000" cont="0"/>
        <request index="3" response="00110000" foes="00110000" cont="1"/>
        <request index="4" response="00000000" foes="00001000" cont="0"/>
        <request index="5" response="00000000" foes="00001000" cont="0"/>
        <request index="6" response="00000111" foes="00000111" cont="1"/>
        <request index="7" response="00000110" foes="00000110" cont="1"/>
    </junction>
    <junction id="s2ol0a" type="priority" x="3850.00" y="550.00" incLanes="s2o_s2ol0a_0" intLanes=":s2ol0a_0_0" shape="3853.04,551.01 3850.00,550.00 3850.00,553.20 3851.36,552.96 3851.91,552.65 3852.37,552.23 3852.75,551.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2ol0b" type="priority" x="3350.00" y="550.00" incLanes="s2ol0a_s2ol0b_0" intLanes=":s2ol0b_0_0" shape="3350.00,553.20 3350.00,550.00 3346.96,551.01 3347.63,552.23 3348.09,552.65 3348.64,552.96 3349.27,553.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":cA1_20_0" type="internal" x="-0.89" y="205.44" incLanes=":cA1_3_0 cA0_cA1_0 cA0_cA1_1" intLanes=":cA1_6_0 :cA1_6_1 :cA1_8_0 :cA1_9_0 :cA1_10_0 :cA1_11_0 :cA1_11_1 :cA1_16_0 :cA1_16_1 :cA1_18_0"/>
    <junction id=":cA1_21_0" type="internal" x="-0.80" y="209.20" incLanes=":cA1_4_0 cA0_cA1_0 cA0_cA1_1 cB1_cA1_0 rw_cA1_1" intLanes=":cA1_5_0 :cA1_11_0 :cA1_11_1 :cA1_18_0"/>
    <junction id=":cA1_22_0" type="internal" x="5.44" y="200.89" incLanes=":cA1_8_0 rw_cA1_0 rw_cA1_1" intLanes=":cA1_1_0 :cA1_1_1 :cA1_3_0 :cA1_11_0 :cA1_11_1 :cA1_13_0 :cA1_14_0 :cA1_15_0 :cA1_16_0 :cA1_16_1"/>
    <junction id=":cA1_23_0" type="internal" x="9.20" y="200.80" incLanes=":cA1_9_0 cA0_cA1_0 cA2_cA1_1 rw_cA1_0 rw_cA1_1" intLanes=":cA1_3_0 :cA1_10_0 :cA1_16_0 :cA1_16_1"/>
    <junction id=":cA1_24_0" type="internal" x="0.89" y="194.56" incLanes=":cA1_13_0 cA2_cA1_0 cA2_cA1_1" intLanes=":cA1_0_0 :cA1_1_0 :cA1_1_1 :cA1_6_0 :cA1_6_1 :cA1_8_0 :cA1_16_0 :cA1_16_1 :cA1_18_0 :cA1_19_0"/>
    <junction id=":cA1_25_0" type="internal" x="0.80" y="190.80" incLanes=":cA1_14_0 cA2_cA1_0 cA2_cA1_1 cB1_cA1_1 rw_cA1_0" intLanes=":cA1_1_0 :cA1_1_1 :cA1_8_0 :cA1_15_0"/>
    <junction id=":cA1_26_0" type="internal" x="-5.44" y="199.11" incLanes=":cA1_18_0 cB1_cA1_0 cB1_cA1_1" intLanes=":cA1_1_0 :cA1_1_1 :cA1_3_0 :cA1_4_0 :cA1_5_0 :cA1_6_0 :cA1_6_1 :cA1_11_0 :cA1_11_1 :cA1_13_0"/>
    <junction id=":cA1_27_0" type="internal" x="-9.20" y="199.20" incLanes=":cA1_19_0 cA0_cA1_1 cA2_cA1_0 cB1_cA1_0 cB1_cA1_1" intLanes=":cA1_0_0 :cA1_6_0 :cA1_6_1 :cA1_13_0"/>
    <junction id=":cA2_12_0" type="internal" x="-0.89" y="405.44" incLanes=":cA2_2_0 cA1_cA2_0 cA1_cA2_1" intLanes=":cA2_6_0 :cA2_7_0 :cA2_8_0 :cA2_9_0 :cA2_9_1"/>
    <junction id=":cA2_13_0" type="internal" x="-0.80" y="409.20" incLanes=":cA2_3_0 cA1_cA2_0 cA1_cA2_1 cB2_cA2_0 cB2_cA2_1" intLanes=":cA2_4_0 :cA2_4_1 :cA2_9_0 :cA2_9_1"/>
    <junction id=":cA2_14_0" type="internal" x="8.80" y="400.00" incLanes=":cA2_7_0 cA1_cA2_0 cA3_cA2_1" intLanes=":cA2_2_0 :cA2_8_0"/>
    <junction id=":cA2_15_0" type="internal" x="0.80" y="390.80" incLanes=":cA2_11_0 cA3_cA2_0 cA3_cA2_1 cB2_cA2_1" intLanes=":cA2_0_0 :cA2_0_1 :cA2_6_0"/>
    <junction id=":cB0_20_0" type="internal" x="199.11" y="5.44" incLanes=":cB0_3_0 rs_cB0_0 rs_cB0_1" intLanes=":cB0_6_0 :cB0_6_1 :cB0_8_0 :cB0_9_0 :cB0_10_0 :cB0_11_0 :cB0_11_1 :cB0_16_0 :cB0_16_1 :cB0_18_0"/>
    <junction id=":cB0_21_0" type="internal" x="199.20" y="9.20" incLanes=":cB0_4_0 cA0_cB0_1 cC0_cB0_0 rs_cB0_0 rs_cB0_1" intLanes=":cB0_5_0 :cB0_11_0 :cB0_11_1 :cB0_18_0"/>
    <junction id=":cB0_22_0" type="internal" x="205.44" y="0.89" incLanes=":cB0_8_0 cA0_cB0_0 cA0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_3_0 :cB0_11_0 :cB0_11_1 :cB0_13_0 :cB0_14_0 :cB0_15_0 :cB0_16_0 :cB0_16_1"/>
    <junction id=":cB0_23_0" type="internal" x="209.20" y="0.80" incLanes=":cB0_9_0 cA0_cB0_0 cA0_cB0_1 cB1_cB0_1 rs_cB0_0" intLanes=":cB0_3_0 :cB0_10_0 :cB0_16_0 :cB0_16_1"/>
    <junction id=":cB0_24_0" type="internal" x="200.89" y="-5.44" incLanes=":cB0_13_0 cB1_cB0_0 cB1_cB0_1" intLanes=":cB0_0_0 :cB0_1_0 :cB0_1_1 :cB0_6_0 :cB0_6_1 :cB0_8_0 :cB0_16_0 :cB0_16_1 :cB0_18_0 :cB0_19_0"/>
    <junction id=":cB0_25_0" type="internal" x="200.80" y="-9.20" incLanes=":cB0_14_0 cA0_cB0_0 cB1_cB0_0 cB1_cB0_1 cC0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_8_0 :cB0_15_0"/>
    <junction id=":cB0_26_0" type="internal" x="194.56" y="-0.89" incLanes=":cB0_18_0 cC0_cB0_0 cC0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_3_0 :cB0_4_0 :cB0_5_0 :cB0_6_0 :cB0_6_1 :cB0_11_0 :cB0_11_1 :cB0_13_0"/>
    <junction id=":cB0_27_0" type="internal" x="190.80" y="-0.80" incLanes=":cB0_19_0 cB1_cB0_0 cC0_cB0_0 cC0_cB0_1 rs_cB0_1" intLanes=":cB0_0_0 :cB0_6_0 :cB0_6_1 :cB0_13_0"/>
    <junction id=":cB1_20_0" type="internal" x="199.11" y="205.44" incLanes=":cB1_3_0 cB0_cB1_0 cB0_cB1_1" intLanes=":cB1_6_0 :cB1_6_1 :cB1_8_0 :cB1_9_0 :cB1_10_0 :cB1_11_0 :cB1_11_1 :cB1_16_0 :cB1_16_1 :cB1_18_0"/>
    <junction id=":cB1_21_0" type="internal" x="199.20" y="209.20" incLanes=":cB1_4_0 cA1_cB1_1 cB0_cB1_0 cB0_cB1_1 cC1_cB1_0" intLanes=":cB1_5_0 :cB1_11_0 :cB1_11_1 :cB1_18_0"/>
    <junction id=":cB1_22_0" type="internal" x="205.44" y="200.89" incLanes=":cB1_8_0 cA1_cB1_0 cA1_cB1_1" intLanes=":cB1_1_0 :cB1_1_1 :cB1_3_0 :cB1_11_0 :cB1_11_1 :cB1_13_0 :cB1_14_0 :cB1_15_0 :cB1_16_0 :cB1_16_1"/>
    <junction id=":cB1_23_0" type="internal" x="209.20" y="200.80" incLanes=":cB1_9_0 cA1_cB1_0 cA1_cB1_1 cB0_cB1_0 cB2_cB1_1" intLanes=":cB1_3_0 :cB1_10_0 :cB1_16_0 :cB1_16_1"/>
    <junction id=":cB1_24_0" type="internal" x="200.89" y="194.56" incLanes=":cB1_13_0 cB2_cB1_0 cB2_cB1_1" intLanes=":cB1_0_0 :cB1_1_0 :cB1_1_1 :cB1_6_0 :cB1_6_1 :cB1_8_0 :cB1_16_0 :cB1_16_1 :cB1_18_0 :cB1_19_0"/>
    <junction id=":cB1_25_0" type="internal" x="200.80" y="190.80" incLanes=":cB1_14_0 cA1_cB1_0 cB2_cB1_0 cB2_cB1_1 cC1_cB1_1" intLanes=":cB1_1_0 :cB1_1_1 :cB1_8_0 :cB1_15_0"/>
    <junction id=":cB1_26_0" type="internal" x="194.56" y="199.11" incLanes=":cB1_18_0 cC1_cB1_0 cC1_cB1_1" intLanes=":cB1_1_0 :cB1_1_1 :cB1_3_0 :cB1_4_0 :cB1_5_0 :cB1_6_0 :cB1_6_1 :cB1_11_0 :cB1_11_1 :cB1_13_0"/>
    <junction id=":cB1_27_0" type="internal" x="190.80" y="199.20" incLanes=":cB1_19_0 cB0_cB1_1 cB2_cB1_0 cC1_cB1_0 cC1_cB1_1" intLanes=":cB1_0_0 :cB1_6_0 :cB1_6_1 :cB1_13_0"/>
    <junction id=":cB2_20_0" type="internal" x="199.11" y="405.44" incLanes=":cB2_3_0 cB1_cB2_0 cB1_cB2_1" intLanes=":cB2_6_0 :cB2_6_1 :cB2_8_0 :cB2_9_0 :cB2_10_0 :cB2_11_0 :cB2_11_1 :cB2_16_0 :cB2_16_1 :cB2_18_0"/>
    <junction id=":cB2_21_0" type="internal" x="199.20" y="409.20" incLanes=":cB2_4_0 cA2_cB2_1 cB1_cB2_0 cB1_cB2_1 cC2_cB2_0" intLanes=":cB2_5_0 :cB2_11_0 :cB2_11_1 :cB2_18_0"/>
    <junction id=":cB2_22_0" type="internal" x="205.44" y="400.89" incLanes=":cB2_8_0 cA2_cB2_0 cA2_cB2_1" intLanes=":cB2_1_0 :cB2_1_1 :cB2_3_0 :cB2_11_0 :cB2_11_1 :cB2_13_0 :cB2_14_0 :cB2_15_0 :cB2_16_0 :cB2_16_1"/>
    <junction id=":cB2_23_0" type="internal" x="209.20" y="400.80" incLanes=":cB2_9_0 cA2_cB2_0 cA2_cB2_1 cB1_cB2_0 cB3_cB2_1" intLanes=":cB2_3_0 :cB2_10_0 :cB2_16_0 :cB2_16_1"/>
    <junction id=":cB2_24_0" type="internal" x="200.89" y="394.56" incLanes=":cB2_13_0 cB3_cB2_0 cB3_cB2_1" intLanes=":cB2_0_0 :cB2_1_0 :cB2_1_1 :cB2_6_0 :cB2_6_1 :cB2_8_0 :cB2_16_0 :cB2_16_1 :cB2_18_0 :cB2_19_0"/>
    <junction id=":cB2_25_0" type="internal" x="200.80" y="390.80" incLanes=":cB2_14_0 cA2_cB2_0 cB3_cB2_0 cB3_cB2_1 cC2_cB2_1" intLanes=":cB2_1_0 :cB2_1_1 :cB2_8_0 :cB2_15_0"/>
    <junction id=":cB2_26_0" type="internal" x="194.56" y="399.11" incLanes=":cB2_18_0 cC2_cB2_0 cC2_cB2_1" intLanes=":cB2_1_0 :cB2_1_1 :cB2_3_0 :cB2_4_0 :cB2_5_0 :cB2_6_0 :cB2_6_1 :cB2_11_0 :cB2_11_1 :cB2_13_0"/>
    <junction id=":cB2_27_0" type="internal" x="190.80" y="399.20" incLanes=":cB2_19_0 cB1_cB2_1 cB3_cB2_0 cC2_cB2_0 cC2_cB2_1" intLanes=":cB2_0_0 :cB2_6_0 :cB2_6_1 :cB2_13_0"/>
    <junction id=":cB3_12_0" type="internal" x="205.44" y="600.89" incLanes=":cB3_2_0 cA3_cB3_0 cA3_cB3_1" intLanes=":cB3_6_0 :cB3_7_0 :cB3_8_0 :cB3_9_0 :cB3_9_1"/>
    <junction id=":cB3_13_0" type="internal" x="209.20" y="600.80" incLanes=":cB3_3_0 cA3_cB3_0 cA3_cB3_1 cB2_cB3_0 cB2_cB3_1" intLanes=":cB3_4_0 :cB3_4_1 :cB3_9_0 :cB3_9_1"/>
    <junction id=":cB3_14_0" type="internal" x="200.00" y="591.20" incLanes=":cB3_7_0 cA3_cB3_0 cC3_cB3_1" intLanes=":cB3_2_0 :cB3_8_0"/>
    <junction id=":cB3_15_0" type="internal" x="190.80" y="599.20" incLanes=":cB3_11_0 cB2_cB3_1 cC3_cB3_0 cC3_cB3_1" intLanes=":cB3_0_0 :cB3_0_1 :cB3_6_0"/>
    <junction id=":cC0_12_0" type="internal" x="400.00" y="8.80" incLanes=":cC0_3_0 cB0_cC0_1 cD0_cC0_0" intLanes=":cC0_4_0 :cC0_10_0"/>
    <junction id=":cC0_13_0" type="internal" x="409.20" y="0.80" incLanes=":cC0_7_0 cB0_cC0_0 cB0_cC0_1 cC1_cC0_1" intLanes=":cC0_2_0 :cC0_8_0 :cC0_8_1"/>
    <junction id=":cC0_14_0" type="internal" x="394.56" y="-0.89" incLanes=":cC0_10_0 cD0_cC0_0 cD0_cC0_1" intLanes=":cC0_2_0 :cC0_3_0 :cC0_4_0 :cC0_5_0 :cC0_5_1"/>
    <junction id=":cC0_15_0" type="internal" x="390.80" y="-0.80" incLanes=":cC0_11_0 cC1_cC0_0 cC1_cC0_1 cD0_cC0_0 cD0_cC0_1" intLanes=":cC0_0_0 :cC0_0_1 :cC0_5_0 :cC0_5_1"/>
    <junction id=":cC1_20_0" type="internal" x="399.11" y="205.44" incLanes=":cC1_3_0 cC0_cC1_0 cC0_cC1_1" intLanes=":cC1_6_0 :cC1_6_1 :cC1_8_0 :cC1_9_0 :cC1_10_0 :cC1_11_0 :cC1_11_1 :cC1_16_0 :cC1_16_1 :cC1_18_0"/>
    <junction id=":cC1_21_0" type="internal" x="399.20" y="209.20" incLanes=":cC1_4_0 cB1_cC1_1 cC0_cC1_0 cC0_cC1_1 cD1_cC1_0" intLanes=":cC1_5_0 :cC1_11_0 :cC1_11_1 :cC1_18_0"/>
    <junction id=":cC1_22_0" type="internal" x="405.44" y="200.89" incLanes=":cC1_8_0 cB1_cC1_0 cB1_cC1_1" intLanes=":cC1_1_0 :cC1_1_1 :cC1_3_0 :cC1_11_0 :cC1_11_1 :cC1_13_0 :cC1_14_0 :cC1_15_0 :cC1_16_0 :cC1_16_1"/>
    <junction id=":cC1_23_0" type="internal" x="409.20" y="200.80" incLanes=":cC1_9_0 cB1_cC1_0 cB1_cC1_1 cC0_cC1_0 cC2_cC1_1" intLanes=":cC1_3_0 :cC1_10_0 :cC1_16_0 :cC1_16_1"/>
    <junction id=":cC1_24_0" type="internal" x="400.89" y="194.56" incLanes=":cC1_13_0 cC2_cC1_0 cC2_cC1_1" intLanes=":cC1_0_0 :cC1_1_0 :cC1_1_1 :cC1_6_0 :cC1_6_1 :cC1_8_0 :cC1_16_0 :cC1_16_1 :cC1_18_0 :cC1_19_0"/>
    <junction id=":cC1_25_0" type="internal" x="400.80" y="190.80" incLanes=":cC1_14_0 cB1_cC1_0 cC2_cC1_0 cC2_cC1_1 cD1_cC1_1" intLanes=":cC1_1_0 :cC1_1_1 :cC1_8_0 :cC1_15_0"/>
    <junction id=":cC1_26_0" type="internal" x="394.56" y="199.11" incLanes=":cC1_18_0 cD1_cC1_0 cD1_cC1_1" intLanes=":cC1_1_0 :cC1_1_1 :cC1_3_0 :cC1_4_0 :cC1_5_0 :cC1_6_0 :cC1_6_1 :cC1_11_0 :cC1_11_1 :cC1_13_0"/>
    <junction id=":cC1_27_0" type="internal" x="390.80" y="199.20" incLanes=":cC1_19_0 cC0_cC1_1 cC2_cC1_0 cD1_cC1_0 cD1_cC1_1" intLanes=":cC1_0_0 :cC1_6_0 :cC1_6_1 :cC1_13_0"/>
    <junction id=":cC2_20_0" type="internal" x="399.11" y="405.44" incLanes=":cC2_3_0 cC1_cC2_0 cC1_cC2_1" intLanes=":cC2_6_0 :cC2_6_1 :cC2_8_0 :cC2_9_0 :cC2_10_0 :cC2_11_0 :cC2_11_1 :cC2_16_0 :cC2_16_1 :cC2_18_0"/>
    <junction id=":cC2_21_0" type="internal" x="399.20" y="409.20" incLanes=":cC2_4_0 cB2_cC2_1 cC1_cC2_0 cC1_cC2_1 cD2_cC2_0" intLanes=":cC2_5_0 :cC2_11_0 :cC2_11_1 :cC2_18_0"/>
    <junction id=":cC2_22_0" type="internal" x="405.44" y="400.89" incLanes=":cC2_8_0 cB2_cC2_0 cB2_cC2_1" intLanes=":cC2_1_0 :cC2_1_1 :cC2_3_0 :cC2_11_0 :cC2_11_1 :cC2_13_0 :cC2_14_0 :cC2_15_0 :cC2_16_0 :cC2_16_1"/>
    <junction id=":cC2_23_0" type="internal" x="409.20" y="400.80" incLanes=":cC2_9_0 cB2_cC2_0 cB2_cC2_1 cC1_cC2_0 cC3_cC2_1" intLanes=":cC2_3_0 :cC2_10_0 :cC2_16_0 :cC2_16_1"/>
    <junction id=":cC2_24_0" type="internal" x="400.89" y="394.56" incLanes=":cC2_13_0 cC3_cC2_0 cC3_cC2_1" intLanes=":cC2_0_0 :cC2_1_0 :cC2_1_1 :cC2_6_0 :cC2_6_1 :cC2_8_0 :cC2_16_0 :cC2_16_1 :cC2_18_0 :cC2_19_0"/>
    <junction id=":cC2_25_0" type="internal" x="400.80" y="390.80" incLanes=":cC2_14_0 cB2_cC2_0 cC3_cC2_0 cC3_cC2_1 cD2_cC2_1" intLanes=":cC2_1_0 :cC2_1_1 :cC2_8_0 :cC2_15_0"/>
    <junction id=":cC2_26_0" type="internal" x="394.56" y="399.11" incLanes=":cC2_18_0 cD2_cC2_0 cD2_cC2_1" intLanes=":cC2_1_0 :cC2_1_1 :cC2_3_0 :cC2_4_0 :cC2_5_0 :cC2_6_0 :cC2_6_1 :cC2_11_0 :cC2_11_1 :cC2_13_0"/>
    <junction id=":cC2_27_0" type="internal" x="390.80" y="399.20" incLanes=":cC2_19_0 cC1_cC2_1 cC3_cC2_0 cD2_cC2_0 cD2_cC2_1" intLanes=":cC2_0_0 :cC2_6_0 :cC2_6_1 :cC2_13_0"/>
    <junction id=":cC3_20_0" type="internal" x="399.11" y="605.44" incLanes=":cC3_3_0 cC2_cC3_0 cC2_cC3_1" intLanes=":cC3_6_0 :cC3_6_1 :cC3_8_0 :cC3_9_0 :cC3_10_0 :cC3_11_0 :cC3_11_1 :cC3_16_0 :cC3_16_1 :cC3_18_0"/>
    <junction id=":cC3_21_0" type="internal" x="399.20" y="609.20" incLanes=":cC3_4_0 cB3_cC3_1 cC2_cC3_0 cC2_cC3_1 cD3_cC3_0" intLanes=":cC3_5_0 :cC3_11_0 :cC3_11_1 :cC3_18_0"/>
    <junction id=":cC3_22_0" type="internal" x="405.44" y="600.89" incLanes=":cC3_8_0 cB3_cC3_0 cB3_cC3_1" intLanes=":cC3_1_0 :cC3_1_1 :cC3_3_0 :cC3_11_0 :cC3_11_1 :cC3_13_0 :cC3_14_0 :cC3_15_0 :cC3_16_0 :cC3_16_1"/>
    <junction id=":cC3_23_0" type="internal" x="409.20" y="600.80" incLanes=":cC3_9_0 cB3_cC3_0 cB3_cC3_1 cC2_cC3_0 rn_cC3_1" intLanes=":cC3_3_0 :cC3_10_0 :cC3_16_0 :cC3_16_1"/>
    <junction id=":cC3_24_0" type="internal" x="400.89" y="594.56" incLanes=":cC3_13_0 rn_cC3_0 rn_cC3_1" intLanes=":cC3_0_0 :cC3_1_0 :cC3_1_1 :cC3_6_0 :cC3_6_1 :cC3_8_0 :cC3_16_0 :cC3_16_1 :cC3_18_0 :cC3_19_0"/>
    <junction id=":cC3_25_0" type="internal" x="400.80" y="590.80" incLanes=":cC3_14_0 cB3_cC3_0 cD3_cC3_1 rn_cC3_0 rn_cC3_1" intLanes=":cC3_1_0 :cC3_1_1 :cC3_8_0 :cC3_15_0"/>
    <junction id=":cC3_26_0" type="internal" x="394.56" y="599.11" incLanes=":cC3_18_0 cD3_cC3_0 cD3_cC3_1" intLanes=":cC3_1_0 :cC3_1_1 :cC3_3_0 :cC3_4_0 :cC3_5_0 :cC3_6_0 :cC3_6_1 :cC3_11_0 :cC3_11_1 :cC3_13_0"/>
    <junction id=":cC3_27_0" type="internal" x="390.80" y="599.20" incLanes=":cC3_19_0 cC2_cC3_1 cD3_cC3_0 cD3_cC3_1 rn_cC3_0" intLanes=":cC3_0_0 :cC3_6_0 :cC3_6_1 :cC3_13_0"/>
    <junction id=":cD1_12_0" type="internal" x="599.20" y="209.20" incLanes=":cD1_3_0 cC1_cD1_1 cD0_cD1_0 cD0_cD1_1" intLanes=":cD1_4_0 :cD1_4_1 :cD1_10_0"/>
    <junction id=":cD1_13_0" type="internal" x="600.89" y="194.56" incLanes=":cD1_6_0 cD2_cD1_0 cD2_cD1_1" intLanes=":cD1_0_0 :cD1_1_0 :cD1_1_1 :cD1_10_0 :cD1_11_0"/>
    <junction id=":cD1_14_0" type="internal" x="600.80" y="190.80" incLanes=":cD1_7_0 cC1_cD1_0 cC1_cD1_1 cD2_cD1_0 cD2_cD1_1" intLanes=":cD1_1_0 :cD1_1_1 :cD1_8_0 :cD1_8_1"/>
    <junction id=":cD1_15_0" type="internal" x="591.20" y="200.00" incLanes=":cD1_11_0 cD0_cD1_1 cD2_cD1_0" intLanes=":cD1_0_0 :cD1_6_0"/>
    <junction id=":cD2_20_0" type="internal" x="599.11" y="405.44" incLanes=":cD2_3_0 cD1_cD2_0 cD1_cD2_1" intLanes=":cD2_6_0 :cD2_6_1 :cD2_8_0 :cD2_9_0 :cD2_10_0 :cD2_11_0 :cD2_11_1 :cD2_16_0 :cD2_16_1 :cD2_18_0"/>
    <junction id=":cD2_21_0" type="internal" x="599.20" y="409.20" incLanes=":cD2_4_0 cC2_cD2_1 cD1_cD2_0 cD1_cD2_1 re_cD2_0" intLanes=":cD2_5_0 :cD2_11_0 :cD2_11_1 :cD2_18_0"/>
    <junction id=":cD2_22_0" type="internal" x="605.44" y="400.89" incLanes=":cD2_8_0 cC2_cD2_0 cC2_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_3_0 :cD2_11_0 :cD2_11_1 :cD2_13_0 :cD2_14_0 :cD2_15_0 :cD2_16_0 :cD2_16_1"/>
    <junction id=":cD2_23_0" type="internal" x="609.20" y="400.80" incLanes=":cD2_9_0 cC2_cD2_0 cC2_cD2_1 cD1_cD2_0 cD3_cD2_1" intLanes=":cD2_3_0 :cD2_10_0 :cD2_16_0 :cD2_16_1"/>
    <junction id=":cD2_24_0" type="internal" x="600.89" y="394.56" incLanes=":cD2_13_0 cD3_cD2_0 cD3_cD2_1" intLanes=":cD2_0_0 :cD2_1_0 :cD2_1_1 :cD2_6_0 :cD2_6_1 :cD2_8_0 :cD2_16_0 :cD2_16_1 :cD2_18_0 :cD2_19_0"/>
    <junction id=":cD2_25_0" type="internal" x="600.80" y="390.80" incLanes=":cD2_14_0 cC2_cD2_0 cD3_cD2_0 cD3_cD2_1 re_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_8_0 :cD2_15_0"/>
    <junction id=":cD2_26_0" type="internal" x="594.56" y="399.11" incLanes=":cD2_18_0 re_cD2_0 re_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_3_0 :cD2_4_0 :cD2_5_0 :cD2_6_0 :cD2_6_1 :cD2_11_0 :cD2_11_1 :cD2_13_0"/>
    <junction id=":cD2_27_0" type="internal" x="590.80" y="399.20" incLanes=":cD2_19_0 cD1_cD2_1 cD3_cD2_0 re_cD2_0 re_cD2_1" intLanes=":cD2_0_0 :cD2_6_0 :cD2_6_1 :cD2_13_0"/>
    <junction id=":hea_9_0" type="internal" x="2299.04" y="203.20" incLanes=":hea_1_0 hee_hea_0" intLanes=":hea_4_0 :hea_5_0 :hea_6_0 :hea_7_0"/>
    <junction id=":hea_10_0" type="internal" x="2299.20" y="206.00" incLanes=":hea_2_0 heb_hea_0 hee_hea_0" intLanes=":hea_3_0 :hea_7_0"/>
    <junction id=":hea_11_0" type="internal" x="2300.80" y="194.00" incLanes=":hea_8_0 heb_hea_0 hem_hea_0" intLanes=":hea_0_0 :hea_4_0"/>
    <junction id=":hem_11_0" type="internal" x="2303.56" y="400.89" incLanes=":hem_2_0 re_hem_0 re_hem_1" intLanes=":hem_5_0 :hem_6_0 :hem_7_0 :hem_8_0 :hem_8_1"/>
    <junction id=":hem_12_0" type="internal" x="2306.00" y="400.80" incLanes=":hem_3_0 hea_hem_0 re_hem_0 re_hem_1" intLanes=":hem_4_0 :hem_8_0 :hem_8_1"/>
    <junction id=":hem_13_0" type="internal" x="2294.00" y="399.20" incLanes=":hem_10_0 hea_hem_0 s2i_hem_0 s2i_hem_1" intLanes=":hem_0_0 :hem_0_1 :hem_5_0"/>
    <junction id=":hna_9_0" type="internal" x="399.20" y="2206.00" incLanes=":hna_2_0 hn_hna_0 hnb_hna_0" intLanes=":hna_3_0 :hna_7_0"/>
    <junction id=":hna_10_0" type="internal" x="400.96" y="2196.80" incLanes=":hna_4_0 hne_hna_0" intLanes=":hna_0_0 :hna_1_0 :hna_7_0 :hna_8_0"/>
    <junction id=":hna_11_0" type="internal" x="400.80" y="2194.00" incLanes=":hna_5_0 hnb_hna_0 hne_hna_0" intLanes=":hna_1_0 :hna_6_0"/>
    <junction id=":hsa_9_0" type="internal" x="199.04" y="-1596.80" incLanes=":hsa_1_0 hse_hsa_0" intLanes=":hsa_4_0 :hsa_5_0 :hsa_6_0 :hsa_7_0"/>
    <junction id=":hsa_10_0" type="internal" x="199.20" y="-1594.00" incLanes=":hsa_2_0 hsb_hsa_0 hse_hsa_0" intLanes=":hsa_3_0 :hsa_7_0"/>
    <junction id=":hsa_11_0" type="internal" x="200.80" y="-1606.00" incLanes=":hsa_8_0 hs_hsa_0 hsb_hsa_0" intLanes=":hsa_0_0 :hsa_4_0"/>
    <junction id=":hwa_9_0" type="internal" x="-1700.80" y="406.00" incLanes=":hwa_2_0 hwb_hwa_0 hwm_hwa_0" intLanes=":hwa_3_0 :hwa_7_0"/>
    <junction id=":hwa_10_0" type="internal" x="-1699.04" y="396.80" incLanes=":hwa_4_0 hwe_hwa_0" intLanes=":hwa_0_0 :hwa_1_0 :hwa_7_0 :hwa_8_0"/>
    <junction id=":hwa_11_0" type="internal" x="-1699.20" y="394.00" incLanes=":hwa_5_0 hwb_hwa_0 hwe_hwa_0" intLanes=":hwa_1_0 :hwa_6_0"/>
    <junction id=":hwm_11_0" type="internal" x="-1694.00" y="200.80" incLanes=":hwm_6_0 hwa_hwm_0 s1i_hwm_0 s1i_hwm_1" intLanes=":hwm_1_0 :hwm_7_0 :hwm_7_1"/>
    <junction id=":hwm_12_0" type="internal" x="-1703.56" y="199.11" incLanes=":hwm_9_0 rw_hwm_0 rw_hwm_1" intLanes=":hwm_1_0 :hwm_2_0 :hwm_3_0 :hwm_4_0 :hwm_4_1"/>
    <junction id=":hwm_13_0" type="internal" x="-1706.00" y="199.20" incLanes=":hwm_10_0 hwa_hwm_0 rw_hwm_0 rw_hwm_1" intLanes=":hwm_0_0 :hwm_4_0 :hwm_4_1"/>
    <junction id=":hxa_9_0" type="internal" x="-5196.80" y="200.96" incLanes=":hxa_1_0 hxe_hxa_0" intLanes=":hxa_4_0 :hxa_5_0 :hxa_6_0 :hxa_7_0"/>
    <junction id=":hxa_10_0" type="internal" x="-5194.00" y="200.80" incLanes=":hxa_2_0 hxb_hxa_0 hxe_hxa_0" intLanes=":hxa_3_0 :hxa_7_0"/>
    <junction id=":hxa_11_0" type="internal" x="-5206.00" y="199.20" incLanes=":hxa_8_0 hwf_hxa_0 hxb_hxa_0" intLanes=":hxa_0_0 :hxa_4_0"/>
    <junction id=":hya_9_0" type="internal" x="5806.00" y="400.80" incLanes=":hya_5_0 hef_hya_0 hyb_hya_0" intLanes=":hya_1_0 :hya_6_0"/>
    <junction id=":hya_10_0" type="internal" x="5796.80" y="399.04" incLanes=":hya_7_0 hye_hya_0" intLanes=":hya_1_0 :hya_2_0 :hya_3_0 :hya_4_0"/>
    <junction id=":hya_11_0" type="internal" x="5794.00" y="399.20" incLanes=":hya_8_0 hyb_hya_0 hye_hya_0" intLanes=":hya_0_0 :hya_4_0"/>
    <junction id=":re_18_0" type="internal" x="1003.34" y="400.88" incLanes=":re_3_0 cD2_re_0 cD2_re_1" intLanes=":re_6_0 :re_7_0 :re_8_0 :re_9_0 :re_10_0 :re_10_1 :re_15_0 :re_16_0"/>
    <junction id=":re_19_0" type="internal" x="1005.45" y="400.80" incLanes=":re_4_0 cD2_re_0 cD2_re_1 rn_re_1 rs_re_0" intLanes=":re_5_0 :re_10_0 :re_10_1 :re_16_0"/>
    <junction id=":re_20_0" type="internal" x="990.66" y="390.65" incLanes=":re_7_0 rn_re_0" intLanes=":re_1_0 :re_1_1 :re_3_0 :re_10_0 :re_10_1 :re_12_0 :re_13_0 :re_14_0 :re_15_0"/>
    <junction id=":re_21_0" type="internal" x="987.66" y="386.53" incLanes=":re_8_0 cD2_re_0 hem_re_1 rn_re_0" intLanes=":re_3_0 :re_9_0 :re_15_0"/>
    <junction id=":re_22_0" type="internal" x="983.40" y="399.13" incLanes=":re_12_0 hem_re_0 hem_re_1" intLanes=":re_0_0 :re_1_0 :re_1_1 :re_6_0 :re_7_0 :re_15_0 :re_16_0 :re_17_0"/>
    <junction id=":re_23_0" type="internal" x="981.75" y="399.20" incLanes=":re_13_0 hem_re_0 hem_re_1 rn_re_0 rs_re_1" intLanes=":re_1_0 :re_1_1 :re_7_0 :re_14_0"/>
    <junction id=":re_24_0" type="internal" x="987.94" y="409.99" incLanes=":re_16_0 rs_re_0 rs_re_1" intLanes=":re_1_0 :re_1_1 :re_3_0 :re_4_0 :re_5_0 :re_6_0 :re_10_0 :re_10_1 :re_12_0"/>
    <junction id=":re_25_0" type="internal" x="986.39" y="412.37" incLanes=":re_17_0 cD2_re_1 hem_re_0 rs_re_1" intLanes=":re_0_0 :re_6_0 :re_12_0"/>
    <junction id=":rn_18_0" type="internal" x="399.12" y="1002.81" incLanes=":rn_3_0 cC3_rn_0 cC3_rn_1" intLanes=":rn_6_0 :rn_7_0 :rn_8_0 :rn_9_0 :rn_10_0 :rn_10_1 :rn_15_0 :rn_16_0"/>
    <junction id=":rn_19_0" type="internal" x="399.20" y="1005.45" incLanes=":rn_4_0 cC3_rn_0 cC3_rn_1 re_rn_0 rw_rn_1" intLanes=":rn_5_0 :rn_10_0 :rn_10_1 :rn_16_0"/>
    <junction id=":rn_20_0" type="internal" x="409.35" y="990.66" incLanes=":rn_7_0 rw_rn_0" intLanes=":rn_1_0 :rn_1_1 :rn_3_0 :rn_10_0 :rn_10_1 :rn_12_0 :rn_13_0 :rn_14_0 :rn_15_0"/>
    <junction id=":rn_21_0" type="internal" x="413.47" y="987.66" incLanes=":rn_8_0 cC3_rn_0 hn_rn_1 rw_rn_0" intLanes=":rn_3_0 :rn_9_0 :rn_15_0"/>
    <junction id=":rn_22_0" type="internal" x="400.87" y="983.40" incLanes=":rn_12_0 hn_rn_0 hn_rn_1" intLanes=":rn_0_0 :rn_1_0 :rn_1_1 :rn_6_0 :rn_7_0 :rn_15_0 :rn_16_0 :rn_17_0"/>
    <junction id=":rn_23_0" type="internal" x="400.80" y="981.75" incLanes=":rn_13_0 hn_rn_0 hn_rn_1 re_rn_1 rw_rn_0" intLanes=":rn_1_0 :rn_1_1 :rn_7_0 :rn_14_0"/>
    <junction id=":rn_24_0" type="internal" x="390.01" y="987.94" incLanes=":rn_16_0 re_rn_0 re_rn_1" intLanes=":rn_1_0 :rn_1_1 :rn_3_0 :rn_4_0 :rn_5_0 :rn_6_0 :rn_10_0 :rn_10_1 :rn_12_0"/>
    <junction id=":rn_25_0" type="internal" x="387.63" y="986.39" incLanes=":rn_17_0 cC3_rn_1 hn_rn_0 re_rn_1" intLanes=":rn_0_0 :rn_6_0 :rn_12_0"/>
    <junction id=":rs_18_0" type="internal" x="199.13" y="-383.40" incLanes=":rs_3_0 hs_rs_0 hs_rs_1" intLanes=":rs_6_0 :rs_7_0 :rs_8_0 :rs_9_0 :rs_10_0 :rs_10_1 :rs_15_0 :rs_16_0"/>
    <junction id=":rs_19_0" type="internal" x="199.20" y="-381.75" incLanes=":rs_4_0 hs_rs_0 hs_rs_1 re_rs_0 rw_rs_1" intLanes=":rs_5_0 :rs_10_0 :rs_10_1 :rs_16_0"/>
    <junction id=":rs_20_0" type="internal" x="209.99" y="-387.94" incLanes=":rs_7_0 rw_rs_0 rw_rs_1" intLanes=":rs_1_0 :rs_1_1 :rs_3_0 :rs_10_0 :rs_10_1 :rs_12_0 :rs_13_0 :rs_14_0 :rs_15_0"/>
    <junction id=":rs_21_0" type="internal" x="212.37" y="-386.39" incLanes=":rs_8_0 cB0_rs_1 hs_rs_0 rw_rs_1" intLanes=":rs_3_0 :rs_9_0 :rs_15_0"/>
    <junction id=":rs_22_0" type="internal" x="200.88" y="-403.34" incLanes=":rs_12_0 cB0_rs_0 cB0_rs_1" intLanes=":rs_0_0 :rs_1_0 :rs_1_1 :rs_6_0 :rs_7_0 :rs_15_0 :rs_16_0 :rs_17_0"/>
    <junction id=":rs_23_0" type="internal" x="200.80" y="-405.45" incLanes=":rs_13_0 cB0_rs_0 cB0_rs_1 re_rs_1 rw_rs_0" intLanes=":rs_1_0 :rs_1_1 :rs_7_0 :rs_14_0"/>
    <junction id=":rs_24_0" type="internal" x="190.65" y="-390.66" incLanes=":rs_16_0 re_rs_0" intLanes=":rs_1_0 :rs_1_1 :rs_3_0 :rs_4_0 :rs_5_0 :rs_6_0 :rs_10_0 :rs_10_1 :rs_12_0"/>
    <junction id=":rs_25_0" type="internal" x="186.53" y="-387.66" incLanes=":rs_17_0 cB0_rs_0 hs_rs_1 re_rs_0" intLanes=":rs_0_0 :rs_6_0 :rs_12_0"/>
    <junction id=":rw_18_0" type="internal" x="-390.66" y="209.35" incLanes=":rw_2_0 rs_rw_0" intLanes=":rw_5_0 :rw_5_1 :rw_7_0 :rw_8_0 :rw_9_0 :rw_10_0 :rw_14_0 :rw_14_1 :rw_16_0"/>
    <junction id=":rw_19_0" type="internal" x="-387.66" y="213.47" incLanes=":rw_3_0 cA1_rw_0 hwm_rw_1 rs_rw_0" intLanes=":rw_4_0 :rw_10_0 :rw_16_0"/>
    <junction id=":rw_20_0" type="internal" x="-383.40" y="200.87" incLanes=":rw_7_0 hwm_rw_0 hwm_rw_1" intLanes=":rw_1_0 :rw_2_0 :rw_10_0 :rw_11_0 :rw_12_0 :rw_13_0 :rw_14_0 :rw_14_1"/>
    <junction id=":rw_21_0" type="internal" x="-381.75" y="200.80" incLanes=":rw_8_0 hwm_rw_0 hwm_rw_1 rn_rw_1 rs_rw_0" intLanes=":rw_2_0 :rw_9_0 :rw_14_0 :rw_14_1"/>
    <junction id=":rw_22_0" type="internal" x="-387.94" y="190.01" incLanes=":rw_11_0 rn_rw_0 rn_rw_1" intLanes=":rw_0_0 :rw_1_0 :rw_5_0 :rw_5_1 :rw_7_0 :rw_14_0 :rw_14_1 :rw_16_0 :rw_17_0"/>
    <junction id=":rw_23_0" type="internal" x="-386.39" y="187.63" incLanes=":rw_12_0 cA1_rw_1 hwm_rw_0 rn_rw_1" intLanes=":rw_1_0 :rw_7_0 :rw_13_0"/>
    <junction id=":rw_24_0" type="internal" x="-403.34" y="199.12" incLanes=":rw_16_0 cA1_rw_0 cA1_rw_1" intLanes=":rw_1_0 :rw_2_0 :rw_3_0 :rw_4_0 :rw_5_0 :rw_5_1 :rw_10_0 :rw_11_0"/>
    <junction id=":rw_25_0" type="internal" x="-405.45" y="199.20" incLanes=":rw_17_0 cA1_rw_0 cA1_rw_1 rn_rw_0 rs_rw_1" intLanes=":rw_0_0 :rw_5_0 :rw_5_1 :rw_11_0"/>
    <junction id=":s1i_8_0" type="internal" x="-2697.08" y="200.80" incLanes=":s1i_2_0 s1o_s1i_0 s1o_s1i_1 s1ol0b_s1i_0" intLanes=":s1i_3_0 :s1i_5_0 :s1i_5_1"/>
    <junction id=":s1i_9_0" type="internal" x="-2703.82" y="199.20" incLanes=":s1i_7_0 hwm_s1i_0 hwm_s1i_1 s1ol0b_s1i_0" intLanes=":s1i_0_0 :s1i_0_1 :s1i_4_0"/>
    <junction id=":s1o_8_0" type="internal" x="-3297.72" y="200.95" incLanes=":s1o_2_0 hwf_s1o_0 hwf_s1o_1" intLanes=":s1o_4_0 :s1o_5_0 :s1o_5_1"/>
    <junction id=":s1o_9_0" type="internal" x="-3296.18" y="200.80" incLanes=":s1o_3_0 hwf_s1o_0 hwf_s1o_1" intLanes=":s1o_5_0 :s1o_5_1"/>
    <junction id=":s1o_10_0" type="internal" x="-3302.92" y="199.20" incLanes=":s1o_7_0 s1i_s1o_0 s1i_s1o_1" intLanes=":s1o_0_0 :s1o_0_1"/>
    <junction id=":s2i_8_0" type="internal" x="3303.82" y="400.80" incLanes=":s2i_4_0 hem_s2i_0 hem_s2i_1 s2ol0b_s2i_0" intLanes=":s2i_1_0 :s2i_5_0 :s2i_5_1"/>
    <junction id=":s2i_9_0" type="internal" x="3297.08" y="399.20" incLanes=":s2i_7_0 s2o_s2i_0 s2o_s2i_1 s2ol0b_s2i_0" intLanes=":s2i_0_0 :s2i_2_0 :s2i_2_1"/>
    <junction id=":s2o_8_0" type="internal" x="3902.92" y="400.80" incLanes=":s2o_3_0 s2i_s2o_0 s2i_s2o_1" intLanes=":s2o_4_0 :s2o_4_1"/>
    <junction id=":s2o_9_0" type="internal" x="3897.72" y="399.05" incLanes=":s2o_6_0 hef_s2o_0 hef_s2o_1" intLanes=":s2o_0_0 :s2o_1_0 :s2o_1_1"/>
    <junction id=":s2o_10_0" type="internal" x="3896.18" y="399.20" incLanes=":s2o_7_0 hef_s2o_0 hef_s2o_1" intLanes=":s2o_1_0 :s2o_1_1"/>

    <connection from="cA0_cA1" to="cA1_cB1" fromLane="0" toLane="0" via=":cA1_10_0" tl="cA1" linkIndex="10" dir="r" state="O"/>
    <connection from="cA0_cA1" to="cA1_cA2" fromLane="0" toLane="0" via=":cA1_11_0" tl="cA1" linkIndex="11" dir="s" state="O"/>
    <connection from="cA0_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_11_1" tl="cA1" linkIndex="12" dir="s" state="O"/>
    <connection from="cA0_cA1" to="cA1_rw" fromLane="1" toLane="1" via=":cA1_13_0" tl="cA1" linkIndex="13" dir="l" state="o"/>
    <connection from="cA0_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_14_0" tl="cA1" linkIndex="14" dir="t" state="o"/>
    <connection from="cA0_cB0" to="cB0_rs" fromLane="0" toLane="0" via=":cB0_15_0" tl="cB0" linkIndex="15" dir="r" state="o"/>
    <connection from="cA0_cB0" to="cB0_cC0" fromLane="0" toLane="0" via=":cB0_16_0" tl="cB0" linkIndex="16" dir="s" state="o"/>
    <connection from="cA0_cB0" to="cB0_cC0" fromLane="1" toLane="1" via=":cB0_16_1" tl="cB0" linkIndex="17" dir="s" state="o"/>
    <connection from="cA0_cB0" to="cB0_cB1" fromLane="1" toLane="1" via=":cB0_18_0" tl="cB0" linkIndex="18" dir="l" state="o"/>
    <connection from="cA0_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_19_0" tl="cB0" linkIndex="19" dir="t" state="o"/>
    <connection from="cA1_cA0" to="cA0_cB0" fromLane="0" toLane="0" via=":cA0_0_0" dir="l" state="M"/>
    <connection from="cA1_cA0" to="cA0_cB0" fromLane="1" toLane="1" via=":cA0_0_1" dir="l" state="M"/>
    <connection from="cA1_cA2" to="cA2_cB2" fromLane="0" toLane="0" via=":cA2_8_0" tl="cA2" linkIndex="8" dir="r" state="O"/>
    <connection from="cA1_cA2" to="cA2_cA3" fromLane="0" toLane="0" via=":cA2_9_0" tl="cA2" linkIndex="9" dir="s" state="O"/>
    <connection from="cA1_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_9_1" tl="cA2" linkIndex="10" dir="s" state="O"/>
    <connection from="cA1_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_11_0" tl="cA2" linkIndex="11" dir="t" state="o"/>
    <connection from="cA1_cB1" to="cB1_cB0" fromLane="0" toLane="0" via=":cB1_15_0" tl="cB1" linkIndex="15" dir="r" state="o"/>
    <connection from="cA1_cB1" to="cB1_cC1" fromLane="0" toLane="0" via=":cB1_16_0" tl="cB1" linkIndex="16" dir="s" state="o"/>
    <connection from="cA1_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_16_1" tl="cB1" linkIndex="17" dir="s" state="o"/>
    <connection from="cA1_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_18_0" tl="cB1" linkIndex="18" dir="l" state="o"/>
    <connection from="cA1_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_19_0" tl="cB1" linkIndex="19" dir="t" state="o"/>
    <connection from="cA1_rw" to="rw_rn" fromLane="0" toLane="0" via=":rw_4_0" tl="rw" linkIndex="4" dir="r" state="O"/>
    <connection from="cA1_rw" to="rw_hwm" fromLane="0" toLane="0" via=":rw_5_0" tl="rw" linkIndex="5" dir="s" state="O"/>
    <connection from="cA1_rw" to="rw_hwm" fromLane="1" toLane="1" via=":rw_5_1" tl="rw" linkIndex="6" dir="s" state="O"/>
    <connection from="cA1_rw" to="rw_rs" fromLane="1" toLane="1" via=":rw_7_0" tl="rw" linkIndex="7" dir="l" state="o"/>
    <connection from="cA1_rw" to="rw_cA1" fromLane="1" toLane="1" via=":rw_8_0" tl="rw" linkIndex="8" dir="t" state="o"/>
    <connection from="cA2_cA1" to="cA1_rw" fromLane="0" toLane="0" via=":cA1_0_0" tl="cA1" linkIndex="0" dir="r" state="O"/>
    <connection from="cA2_cA1" to="cA1_cA0" fromLane="0" toLane="0" via=":cA1_1_0" tl="cA1" linkIndex="1" dir="s" state="O"/>
    <connection from="cA2_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_1_1" tl="cA1" linkIndex="2" dir="s" state="O"/>
    <connection from="cA2_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_3_0" tl="cA1" linkIndex="3" dir="l" state="o"/>
    <connection from="cA2_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_4_0" tl="cA1" linkIndex="4" dir="t" state="o"/>
    <connection from="cA2_cA3" to="cA3_cB3" fromLane="0" toLane="0" via=":cA3_2_0" dir="r" state="M"/>
    <connection from="cA2_cA3" to="cA3_cB3" fromLane="1" toLane="1" via=":cA3_2_1" dir="r" state="M"/>
    <connection from="cA2_cB2" to="cB2_cB1" fromLane="0" toLane="0" via=":cB2_15_0" tl="cB2" linkIndex="15" dir="r" state="o"/>
    <connection from="cA2_cB2" to="cB2_cC2" fromLane="0" toLane="0" via=":cB2_16_0" tl="cB2" linkIndex="16" dir="s" state="o"/>
    <connection from="cA2_cB2" to="cB2_cC2" fromLane="1" toLane="1" via=":cB2_16_1" tl="cB2" linkIndex="17" dir="s" state="o"/>
    <connection from="cA2_cB2" to="cB2_cB3" fromLane="1" toLane="1" via=":cB2_18_0" tl="cB2" linkIndex="18" dir="l" state="o"/>
    <connection from="cA2_cB2" to="cB2_cA2" fromLane="1" toLane="1" via=":cB2_19_0" tl="cB2" linkIndex="19" dir="t" state="o"/>
    <connection from="cA3_cA2" to="cA2_cA1" fromLane="0" toLane="0" via=":cA2_0_0" tl="cA2" linkIndex="0" dir="s" state="O"/>
    <connection from="cA3_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_0_1" tl="cA2" linkIndex="1" dir="s" state="O"/>
    <connection from="cA3_cA2" to="cA2_cB2" fromLane="1" toLane="1" via=":cA2_2_0" tl="cA2" linkIndex="2" dir="l" state="o"/>
    <connection from="cA3_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_3_0" tl="cA2" linkIndex="3" dir="t" state="o"/>
    <connection from="cA3_cB3" to="cB3_cB2" fromLane="0" toLane="0" via=":cB3_8_0" tl="cB3" linkIndex="8" dir="r" state="O"/>
    <connection from="cA3_cB3" to="cB3_cC3" fromLane="0" toLane="0" via=":cB3_9_0" tl="cB3" linkIndex="9" dir="s" state="O"/>
    <connection from="cA3_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_9_1" tl="cB3" linkIndex="10" dir="s" state="O"/>
    <connection from="cA3_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_11_0" tl="cB3" linkIndex="11" dir="t" state="o"/>
    <connection from="cB0_cA0" to="cA0_cA1" fromLane="0" toLane="0" via=":cA0_2_0" dir="r" state="M"/>
    <connection from="cB0_cA0" to="cA0_cA1" fromLane="1" toLane="1" via=":cA0_2_1" dir="r" state="M"/>
    <connection from="cB0_cB1" to="cB1_cC1" fromLane="0" toLane="0" via=":cB1_10_0" tl="cB1" linkIndex="10" dir="r" state="O"/>
    <connection from="cB0_cB1" to="cB1_cB2" fromLane="0" toLane="0" via=":cB1_11_0" tl="cB1" linkIndex="11" dir="s" state="O"/>
    <connection from="cB0_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_11_1" tl="cB1" linkIndex="12" dir="s" state="O"/>
    <connection from="cB0_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_13_0" tl="cB1" linkIndex="13" dir="l" state="o"/>
    <connection from="cB0_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_14_0" tl="cB1" linkIndex="14" dir="t" state="o"/>
    <connection from="cB0_cC0" to="cC0_cD0" fromLane="0" toLane="0" via=":cC0_8_0" tl="cC0" linkIndex="8" dir="s" state="O"/>
    <connection from="cB0_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_8_1" tl="cC0" linkIndex="9" dir="s" state="O"/>
    <connection from="cB0_cC0" to="cC0_cC1" fromLane="1" toLane="1" via=":cC0_10_0" tl="cC0" linkIndex="10" dir="l" state="o"/>
    <connection from="cB0_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_11_0" tl="cC0" linkIndex="11" dir="t" state="o"/>
    <connection from="cB0_rs" to="rs_rw" fromLane="0" toLane="0" via=":rs_0_0" tl="rs" linkIndex="0" dir="r" state="O"/>
    <connection from="cB0_rs" to="rs_hs" fromLane="0" toLane="0" via=":rs_1_0" tl="rs" linkIndex="1" dir="s" state="O"/>
    <connection from="cB0_rs" to="rs_hs" fromLane="1" toLane="1" via=":rs_1_1" tl="rs" linkIndex="2" dir="s" state="O"/>
    <connection from="cB0_rs" to="rs_re" fromLane="1" toLane="1" via=":rs_3_0" tl="rs" linkIndex="3" dir="l" state="o"/>
    <connection from="cB0_rs" to="rs_cB0" fromLane="1" toLane="1" via=":rs_4_0" tl="rs" linkIndex="4" dir="t" state="o"/>
    <connection from="cB1_cA1" to="cA1_cA2" fromLane="0" toLane="0" via=":cA1_5_0" tl="cA1" linkIndex="5" dir="r" state="o"/>
    <connection from="cB1_cA1" to="cA1_rw" fromLane="0" toLane="0" via=":cA1_6_0" tl="cA1" linkIndex="6" dir="s" state="o"/>
    <connection from="cB1_cA1" to="cA1_rw" fromLane="1" toLane="1" via=":cA1_6_1" tl="cA1" linkIndex="7" dir="s" state="o"/>
    <connection from="cB1_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_8_0" tl="cA1" linkIndex="8" dir="l" state="o"/>
    <connection from="cB1_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_9_0" tl="cA1" linkIndex="9" dir="t" state="o"/>
    <connection from="cB1_cB0" to="cB0_cA0" fromLane="0" toLane="0" via=":cB0_0_0" tl="cB0" linkIndex="0" dir="r" state="O"/>
    <connection from="cB1_cB0" to="cB0_rs" fromLane="0" toLane="0" via=":cB0_1_0" tl="cB0" linkIndex="1" dir="s" state="O"/>
    <connection from="cB1_cB0" to="cB0_rs" fromLane="1" toLane="1" via=":cB0_1_1" tl="cB0" linkIndex="2" dir="s" state="O"/>
    <connection from="cB1_cB0" to="cB0_cC0" fromLane="1" toLane="1" via=":cB0_3_0" tl="cB0" linkIndex="3" dir="l" state="o"/>
    <connection from="cB1_cB0" to="cB0_cB1" fromLane="1" toLane="1" via=":cB0_4_0" tl="cB0" linkIndex="4" dir="t" state="o"/>
    <connection from="cB1_cB2" to="cB2_cC2" fromLane="0" toLane="0" via=":cB2_10_0" tl="cB2" linkIndex="10" dir="r" state="O"/>
    <connection from="cB1_cB2" to="cB2_cB3" fromLane="0" toLane="0" via=":cB2_11_0" tl="cB2" linkIndex="11" dir="s" state="O"/>
    <connection from="cB1_cB2" to="cB2_cB3" fromLane="1" toLane="1" via=":cB2_11_1" tl="cB2" linkIndex="12" dir="s" state="O"/>
    <connection from="cB1_cB2" to="cB2_cA2" fromLane="1" toLane="1" via=":cB2_13_0" tl="cB2" linkIndex="13" dir="l" state="o"/>
    <connection from="cB1_cB2" to="cB2_cB1" fromLane="1" toLane="1" via=":cB2_14_0" tl="cB2" linkIndex="14" dir="t" state="o"/>
    <connection from="cB1_cC1" to="cC1_cC0" fromLane="0" toLane="0" via=":cC1_15_0" tl="cC1" linkIndex="15" dir="r" state="o"/>
    <connection from="cB1_cC1" to="cC1_cD1" fromLane="0" toLane="0" via=":cC1_16_0" tl="cC1" linkIndex="16" dir="s" state="o"/>
    <connection from="cB1_cC1" to="cC1_cD1" fromLane="1" toLane="1" via=":cC1_16_1" tl="cC1" linkIndex="17" dir="s" state="o"/>
    <connection from="cB1_cC1" to="cC1_cC2" fromLane="1" toLane="1" via=":cC1_18_0" tl="cC1" linkIndex="18" dir="l" state="o"/>
    <connection from="cB1_cC1" to="cC1_cB1" fromLane="1" toLane="1" via=":cC1_19_0" tl="cC1" linkIndex="19" dir="t" state="o"/>
    <connection from="cB2_cA2" to="cA2_cA3" fromLane="0" toLane="0" via=":cA2_4_0" tl="cA2" linkIndex="4" dir="r" state="o"/>
    <connection from="cB2_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_4_1" tl="cA2" linkIndex="5" dir="r" state="o"/>
    <connection from="cB2_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_6_0" tl="cA2" linkIndex="6" dir="l" state="o"/>
    <connection from="cB2_cA2" to="cA2_cB2" fromLane="1" toLane="1" via=":cA2_7_0" tl="cA2" linkIndex="7" dir="t" state="o"/>
    <connection from="cB2_cB1" to="cB1_cA1" fromLane="0" toLane="0" via=":cB1_0_0" tl="cB1" linkIndex="0" dir="r" state="O"/>
    <connection from="cB2_cB1" to="cB1_cB0" fromLane="0" toLane="0" via=":cB1_1_0" tl="cB1" linkIndex="1" dir="s" state="O"/>
    <connection from="cB2_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_1_1" tl="cB1" linkIndex="2" dir="s" state="O"/>
    <connection from="cB2_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_3_0" tl="cB1" linkIndex="3" dir="l" state="o"/>
    <connection from="cB2_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_4_0" tl="cB1" linkIndex="4" dir="t" state="o"/>
    <connection from="cB2_cB3" to="cB3_cC3" fromLane="0" toLane="0" via=":cB3_4_0" tl="cB3" linkIndex="4" dir="r" state="o"/>
    <connection from="cB2_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_4_1" tl="cB3" linkIndex="5" dir="r" state="o"/>
    <connection from="cB2_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_6_0" tl="cB3" linkIndex="6" dir="l" state="o"/>
    <connection from="cB2_cB3" to="cB3_cB2" fromLane="1" toLane="1" via=":cB3_7_0" tl="cB3" linkIndex="7" dir="t" state="o"/>
    <connection from="cB2_cC2" to="cC2_cC1" fromLane="0" toLane="0" via=":cC2_15_0" tl="cC2" linkIndex="15" dir="r" state="o"/>
    <connection from="cB2_cC2" to="cC2_cD2" fromLane="0" toLane="0" via=":cC2_16_0" tl="cC2" linkIndex="16" dir="s" state="o"/>
    <connection from="cB2_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_16_1" tl="cC2" linkIndex="17" dir="s" state="o"/>
    <connection from="cB2_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_18_0" tl="cC2" linkIndex="18" dir="l" state="o"/>
    <connection from="cB2_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_19_0" tl="cC2" linkIndex="19" dir="t" state="o"/>
    <connection from="cB3_cA3" to="cA3_cA2" fromLane="0" toLane="0" via=":cA3_0_0" dir="l" state="M"/>
    <connection from="cB3_cA3" to="cA3_cA2" fromLane="1" toLane="1" via=":cA3_0_1" dir="l" state="M"/>
    <connection from="cB3_cB2" to="cB2_cA2" fromLane="0" toLane="0" via=":cB2_0_0" tl="cB2" linkIndex="0" dir="r" state="O"/>
    <connection from="cB3_cB2" to="cB2_cB1" fromLane="0" toLane="0" via=":cB2_1_0" tl="cB2" linkIndex="1" dir="s" state="O"/>
    <connection from="cB3_cB2" to="cB2_cB1" fromLane="1" toLane="1" via=":cB2_1_1" tl="cB2" linkIndex="2" dir="s" state="O"/>
    <connection from="cB3_cB2" to="cB2_cC2" fromLane="1" toLane="1" via=":cB2_3_0" tl="cB2" linkIndex="3" dir="l" state="o"/>
    <connection from="cB3_cB2" to="cB2_cB3" fromLane="1" toLane="1" via=":cB2_4_0" tl="cB2" linkIndex="4" dir="t" state="o"/>
    <connection from="cB3_cC3" to="cC3_cC2" fromLane="0" toLane="0" via=":cC3_15_0" tl="cC3" linkIndex="15" dir="r" state="o"/>
    <connection from="cB3_cC3" to="cC3_cD3" fromLane="0" toLane="0" via=":cC3_16_0" tl="cC3" linkIndex="16" dir="s" state="o"/>
    <connection from="cB3_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_16_1" tl="cC3" linkIndex="17" dir="s" state="o"/>
    <connection from="cB3_cC3" to="cC3_rn" fromLane="1" toLane="1" via=":cC3_18_0" tl="cC3" linkIndex="18" dir="l" state="o"/>
    <connection from="cB3_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_19_0" tl="cC3" linkIndex="19" dir="t" state="o"/>
    <connection from="cC0_cB0" to="cB0_cB1" fromLane="0" toLane="0" via=":cB0_5_0" tl="cB0" linkIndex="5" dir="r" state="o"/>
    <connection from="cC0_cB0" to="cB0_cA0" fromLane="0" toLane="0" via=":cB0_6_0" tl="cB0" linkIndex="6" dir="s" state="o"/>
    <connection from="cC0_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_6_1" tl="cB0" linkIndex="7" dir="s" state="o"/>
    <connection from="cC0_cB0" to="cB0_rs" fromLane="1" toLane="1" via=":cB0_8_0" tl="cB0" linkIndex="8" dir="l" state="o"/>
    <connection from="cC0_cB0" to="cB0_cC0" fromLane="1" toLane="1" via=":cB0_9_0" tl="cB0" linkIndex="9" dir="t" state="o"/>
    <connection from="cC0_cC1" to="cC1_cD1" fromLane="0" toLane="0" via=":cC1_10_0" tl="cC1" linkIndex="10" dir="r" state="O"/>
    <connection from="cC0_cC1" to="cC1_cC2" fromLane="0" toLane="0" via=":cC1_11_0" tl="cC1" linkIndex="11" dir="s" state="O"/>
    <connection from="cC0_cC1" to="cC1_cC2" fromLane="1" toLane="1" via=":cC1_11_1" tl="cC1" linkIndex="12" dir="s" state="O"/>
    <connection from="cC0_cC1" to="cC1_cB1" fromLane="1" toLane="1" via=":cC1_13_0" tl="cC1" linkIndex="13" dir="l" state="o"/>
    <connection from="cC0_cC1" to="cC1_cC0" fromLane="1" toLane="1" via=":cC1_14_0" tl="cC1" linkIndex="14" dir="t" state="o"/>
    <connection from="cC0_cD0" to="cD0_cD1" fromLane="0" toLane="0" via=":cD0_2_0" dir="l" state="M"/>
    <connection from="cC0_cD0" to="cD0_cD1" fromLane="1" toLane="1" via=":cD0_2_1" dir="l" state="M"/>
    <connection from="cC1_cB1" to="cB1_cB2" fromLane="0" toLane="0" via=":cB1_5_0" tl="cB1" linkIndex="5" dir="r" state="o"/>
    <connection from="cC1_cB1" to="cB1_cA1" fromLane="0" toLane="0" via=":cB1_6_0" tl="cB1" linkIndex="6" dir="s" state="o"/>
    <connection from="cC1_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_6_1" tl="cB1" linkIndex="7" dir="s" state="o"/>
    <connection from="cC1_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_8_0" tl="cB1" linkIndex="8" dir="l" state="o"/>
    <connection from="cC1_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_9_0" tl="cB1" linkIndex="9" dir="t" state="o"/>
    <connection from="cC1_cC0" to="cC0_cB0" fromLane="0" toLane="0" via=":cC0_0_0" tl="cC0" linkIndex="0" dir="r" state="o"/>
    <connection from="cC1_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_0_1" tl="cC0" linkIndex="1" dir="r" state="o"/>
    <connection from="cC1_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_2_0" tl="cC0" linkIndex="2" dir="l" state="o"/>
    <connection from="cC1_cC0" to="cC0_cC1" fromLane="1" toLane="1" via=":cC0_3_0" tl="cC0" linkIndex="3" dir="t" state="o"/>
    <connection from="cC1_cC2" to="cC2_cD2" fromLane="0" toLane="0" via=":cC2_10_0" tl="cC2" linkIndex="10" dir="r" state="O"/>
    <connection from="cC1_cC2" to="cC2_cC3" fromLane="0" toLane="0" via=":cC2_11_0" tl="cC2" linkIndex="11" dir="s" state="O"/>
    <connection from="cC1_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_11_1" tl="cC2" linkIndex="12" dir="s" state="O"/>
    <connection from="cC1_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_13_0" tl="cC2" linkIndex="13" dir="l" state="o"/>
    <connection from="cC1_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_14_0" tl="cC2" linkIndex="14" dir="t" state="o"/>
    <connection from="cC1_cD1" to="cD1_cD0" fromLane="0" toLane="0" via=":cD1_8_0" tl="cD1" linkIndex="8" dir="r" state="o"/>
    <connection from="cC1_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_8_1" tl="cD1" linkIndex="9" dir="r" state="o"/>
    <connection from="cC1_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_10_0" tl="cD1" linkIndex="10" dir="l" state="o"/>
    <connection from="cC1_cD1" to="cD1_cC1" fromLane="1" toLane="1" via=":cD1_11_0" tl="cD1" linkIndex="11" dir="t" state="o"/>
    <connection from="cC2_cB2" to="cB2_cB3" fromLane="0" toLane="0" via=":cB2_5_0" tl="cB2" linkIndex="5" dir="r" state="o"/>
    <connection from="cC2_cB2" to="cB2_cA2" fromLane="0" toLane="0" via=":cB2_6_0" tl="cB2" linkIndex="6" dir="s" state="o"/>
    <connection from="cC2_cB2" to="cB2_cA2" fromLane="1" toLane="1" via=":cB2_6_1" tl="cB2" linkIndex="7" dir="s" state="o"/>
    <connection from="cC2_cB2" to="cB2_cB1" fromLane="1" toLane="1" via=":cB2_8_0" tl="cB2" linkIndex="8" dir="l" state="o"/>
    <connection from="cC2_cB2" to="cB2_cC2" fromLane="1" toLane="1" via=":cB2_9_0" tl="cB2" linkIndex="9" dir="t" state="o"/>
    <connection from="cC2_cC1" to="cC1_cB1" fromLane="0" toLane="0" via=":cC1_0_0" tl="cC1" linkIndex="0" dir="r" state="O"/>
    <connection from="cC2_cC1" to="cC1_cC0" fromLane="0" toLane="0" via=":cC1_1_0" tl="cC1" linkIndex="1" dir="s" state="O"/>
    <connection from="cC2_cC1" to="cC1_cC0" fromLane="1" toLane="1" via=":cC1_1_1" tl="cC1" linkIndex="2" dir="s" state="O"/>
    <connection from="cC2_cC1" to="cC1_cD1" fromLane="1" toLane="1" via=":cC1_3_0" tl="cC1" linkIndex="3" dir="l" state="o"/>
    <connection from="cC2_cC1" to="cC1_cC2" fromLane="1" toLane="1" via=":cC1_4_0" tl="cC1" linkIndex="4" dir="t" state="o"/>
    <connection from="cC2_cC3" to="cC3_cD3" fromLane="0" toLane="0" via=":cC3_10_0" tl="cC3" linkIndex="10" dir="r" state="O"/>
    <connection from="cC2_cC3" to="cC3_rn" fromLane="0" toLane="0" via=":cC3_11_0" tl="cC3" linkIndex="11" dir="s" state="O"/>
    <connection from="cC2_cC3" to="cC3_rn" fromLane="1" toLane="1" via=":cC3_11_1" tl="cC3" linkIndex="12" dir="s" state="O"/>
    <connection from="cC2_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_13_0" tl="cC3" linkIndex="13" dir="l" state="o"/>
    <connection from="cC2_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_14_0" tl="cC3" linkIndex="14" dir="t" state="o"/>
    <connection from="cC2_cD2" to="cD2_cD1" fromLane="0" toLane="0" via=":cD2_15_0" tl="cD2" linkIndex="15" dir="r" state="o"/>
    <connection from="cC2_cD2" to="cD2_re" fromLane="0" toLane="0" via=":cD2_16_0" tl="cD2" linkIndex="16" dir="s" state="o"/>
    <connection from="cC2_cD2" to="cD2_re" fromLane="1" toLane="1" via=":cD2_16_1" tl="cD2" linkIndex="17" dir="s" state="o"/>
    <connection from="cC2_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_18_0" tl="cD2" linkIndex="18" dir="l" state="o"/>
    <connection from="cC2_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_19_0" tl="cD2" linkIndex="19" dir="t" state="o"/>
    <connection from="cC3_cB3" to="cB3_cA3" fromLane="0" toLane="0" via=":cB3_0_0" tl="cB3" linkIndex="0" dir="s" state="O"/>
    <connection from="cC3_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_0_1" tl="cB3" linkIndex="1" dir="s" state="O"/>
    <connection from="cC3_cB3" to="cB3_cB2" fromLane="1" toLane="1" via=":cB3_2_0" tl="cB3" linkIndex="2" dir="l" state="o"/>
    <connection from="cC3_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_3_0" tl="cB3" linkIndex="3" dir="t" state="o"/>
    <connection from="cC3_cC2" to="cC2_cB2" fromLane="0" toLane="0" via=":cC2_0_0" tl="cC2" linkIndex="0" dir="r" state="O"/>
    <connection from="cC3_cC2" to="cC2_cC1" fromLane="0" toLane="0" via=":cC2_1_0" tl="cC2" linkIndex="1" dir="s" state="O"/>
    <connection from="cC3_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_1_1" tl="cC2" linkIndex="2" dir="s" state="O"/>
    <connection from="cC3_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_3_0" tl="cC2" linkIndex="3" dir="l" state="o"/>
    <connection from="cC3_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_4_0" tl="cC2" linkIndex="4" dir="t" state="o"/>
    <connection from="cC3_cD3" to="cD3_cD2" fromLane="0" toLane="0" via=":cD3_2_0" dir="r" state="M"/>
    <connection from="cC3_cD3" to="cD3_cD2" fromLane="1" toLane="1" via=":cD3_2_1" dir="r" state="M"/>
    <connection from="cC3_rn" to="rn_re" fromLane="0" toLane="0" via=":rn_9_0" tl="rn" linkIndex="9" dir="r" state="O"/>
    <connection from="cC3_rn" to="rn_hn" fromLane="0" toLane="0" via=":rn_10_0" tl="rn" linkIndex="10" dir="s" state="O"/>
    <connection from="cC3_rn" to="rn_hn" fromLane="1" toLane="1" via=":rn_10_1" tl="rn" linkIndex="11" dir="s" state="O"/>
    <connection from="cC3_rn" to="rn_rw" fromLane="1" toLane="1" via=":rn_12_0" tl="rn" linkIndex="12" dir="l" state="o"/>
    <connection from="cC3_rn" to="rn_cC3" fromLane="1" toLane="1" via=":rn_13_0" tl="rn" linkIndex="13" dir="t" state="o"/>
    <connection from="cD0_cC0" to="cC0_cC1" fromLane="0" toLane="0" via=":cC0_4_0" tl="cC0" linkIndex="4" dir="r" state="O"/>
    <connection from="cD0_cC0" to="cC0_cB0" fromLane="0" toLane="0" via=":cC0_5_0" tl="cC0" linkIndex="5" dir="s" state="O"/>
    <connection from="cD0_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_5_1" tl="cC0" linkIndex="6" dir="s" state="O"/>
    <connection from="cD0_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_7_0" tl="cC0" linkIndex="7" dir="t" state="o"/>
    <connection from="cD0_cD1" to="cD1_cD2" fromLane="0" toLane="0" via=":cD1_4_0" tl="cD1" linkIndex="4" dir="s" state="O"/>
    <connection from="cD0_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_4_1" tl="cD1" linkIndex="5" dir="s" state="O"/>
    <connection from="cD0_cD1" to="cD1_cC1" fromLane="1" toLane="1" via=":cD1_6_0" tl="cD1" linkIndex="6" dir="l" state="o"/>
    <connection from="cD0_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_7_0" tl="cD1" linkIndex="7" dir="t" state="o"/>
    <connection from="cD1_cC1" to="cC1_cC2" fromLane="0" toLane="0" via=":cC1_5_0" tl="cC1" linkIndex="5" dir="r" state="o"/>
    <connection from="cD1_cC1" to="cC1_cB1" fromLane="0" toLane="0" via=":cC1_6_0" tl="cC1" linkIndex="6" dir="s" state="o"/>
    <connection from="cD1_cC1" to="cC1_cB1" fromLane="1" toLane="1" via=":cC1_6_1" tl="cC1" linkIndex="7" dir="s" state="o"/>
    <connection from="cD1_cC1" to="cC1_cC0" fromLane="1" toLane="1" via=":cC1_8_0" tl="cC1" linkIndex="8" dir="l" state="o"/>
    <connection from="cD1_cC1" to="cC1_cD1" fromLane="1" toLane="1" via=":cC1_9_0" tl="cC1" linkIndex="9" dir="t" state="o"/>
    <connection from="cD1_cD0" to="cD0_cC0" fromLane="0" toLane="0" via=":cD0_0_0" dir="r" state="M"/>
    <connection from="cD1_cD0" to="cD0_cC0" fromLane="1" toLane="1" via=":cD0_0_1" dir="r" state="M"/>
    <connection from="cD1_cD2" to="cD2_re" fromLane="0" toLane="0" via=":cD2_10_0" tl="cD2" linkIndex="10" dir="r" state="O"/>
    <connection from="cD1_cD2" to="cD2_cD3" fromLane="0" toLane="0" via=":cD2_11_0" tl="cD2" linkIndex="11" dir="s" state="O"/>
    <connection from="cD1_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_11_1" tl="cD2" linkIndex="12" dir="s" state="O"/>
    <connection from="cD1_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_13_0" tl="cD2" linkIndex="13" dir="l" state="o"/>
    <connection from="cD1_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_14_0" tl="cD2" linkIndex="14" dir="t" state="o"/>
    <connection from="cD2_cC2" to="cC2_cC3" fromLane="0" toLane="0" via=":cC2_5_0" tl="cC2" linkIndex="5" dir="r" state="o"/>
    <connection from="cD2_cC2" to="cC2_cB2" fromLane="0" toLane="0" via=":cC2_6_0" tl="cC2" linkIndex="6" dir="s" state="o"/>
    <connection from="cD2_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_6_1" tl="cC2" linkIndex="7" dir="s" state="o"/>
    <connection from="cD2_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_8_0" tl="cC2" linkIndex="8" dir="l" state="o"/>
    <connection from="cD2_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_9_0" tl="cC2" linkIndex="9" dir="t" state="o"/>
    <connection from="cD2_cD1" to="cD1_cC1" fromLane="0" toLane="0" via=":cD1_0_0" tl="cD1" linkIndex="0" dir="r" state="O"/>
    <connection from="cD2_cD1" to="cD1_cD0" fromLane="0" toLane="0" via=":cD1_1_0" tl="cD1" linkIndex="1" dir="s" state="O"/>
    <connection from="cD2_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_1_1" tl="cD1" linkIndex="2" dir="s" state="O"/>
    <connection from="cD2_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_3_0" tl="cD1" linkIndex="3" dir="t" state="o"/>
    <connection from="cD2_cD3" to="cD3_cC3" fromLane="0" toLane="0" via=":cD3_0_0" dir="l" state="M"/>
    <connection from="cD2_cD3" to="cD3_cC3" fromLane="1" toLane="1" via=":cD3_0_1" dir="l" state="M"/>
    <connection from="cD2_re" to="re_rs" fromLane="0" toLane="0" via=":re_9_0" tl="re" linkIndex="9" dir="r" state="O"/>
    <connection from="cD2_re" to="re_hem" fromLane="0" toLane="0" via=":re_10_0" tl="re" linkIndex="10" dir="s" state="O"/>
    <connection from="cD2_re" to="re_hem" fromLane="1" toLane="1" via=":re_10_1" tl="re" linkIndex="11" dir="s" state="O"/>
    <connection from="cD2_re" to="re_rn" fromLane="1" toLane="1" via=":re_12_0" tl="re" linkIndex="12" dir="l" state="o"/>
    <connection from="cD2_re" to="re_cD2" fromLane="1" toLane="1" via=":re_13_0" tl="re" linkIndex="13" dir="t" state="o"/>
    <connection from="cD3_cC3" to="cC3_rn" fromLane="0" toLane="0" via=":cC3_5_0" tl="cC3" linkIndex="5" dir="r" state="o"/>
    <connection from="cD3_cC3" to="cC3_cB3" fromLane="0" toLane="0" via=":cC3_6_0" tl="cC3" linkIndex="6" dir="s" state="o"/>
    <connection from="cD3_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_6_1" tl="cC3" linkIndex="7" dir="s" state="o"/>
    <connection from="cD3_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_8_0" tl="cC3" linkIndex="8" dir="l" state="o"/>
    <connection from="cD3_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_9_0" tl="cC3" linkIndex="9" dir="t" state="o"/>
    <connection from="cD3_cD2" to="cD2_cC2" fromLane="0" toLane="0" via=":cD2_0_0" tl="cD2" linkIndex="0" dir="r" state="O"/>
    <connection from="cD3_cD2" to="cD2_cD1" fromLane="0" toLane="0" via=":cD2_1_0" tl="cD2" linkIndex="1" dir="s" state="O"/>
    <connection from="cD3_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_1_1" tl="cD2" linkIndex="2" dir="s" state="O"/>
    <connection from="cD3_cD2" to="cD2_re" fromLane="1" toLane="1" via=":cD2_3_0" tl="cD2" linkIndex="3" dir="l" state="o"/>
    <connection from="cD3_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_4_0" tl="cD2" linkIndex="4" dir="t" state="o"/>
    <connection from="hea_heb" to="heb_hec" fromLane="0" toLane="0" via=":heb_1_0" dir="r" state="M"/>
    <connection from="hea_hee" to="hee_hec" fromLane="0" toLane="0" via=":hee_0_0" dir="l" state="M"/>
    <connection from="hea_hem" to="hem_s2i" fromLane="0" toLane="0" via=":hem_4_0" dir="r" state="m"/>
    <connection from="hea_hem" to="hem_re" fromLane="0" toLane="1" via=":hem_5_0" dir="l" state="m"/>
    <connection from="hea_hem" to="hem_hea" fromLane="0" toLane="0" via=":hem_6_0" dir="t" state="m"/>
    <connection from="heb_hea" to="hea_hem" fromLane="0" toLane="0" via=":hea_3_0" dir="r" state="m"/>
    <connection from="heb_hea" to="hea_hee" fromLane="0" toLane="0" via=":hea_4_0" dir="l" state="m"/>
    <connection from="heb_hea" to="hea_heb" fromLane="0" toLane="0" via=":hea_5_0" dir="t" state="m"/>
    <connection from="heb_hec" to="hec_hee" fromLane="0" toLane="0" via=":hec_0_0" dir="r" state="M"/>
    <connection from="hec_heb" to="heb_hea" fromLane="0" toLane="0" via=":heb_0_0" dir="l" state="M"/>
    <connection from="hec_hee" to="hee_hea" fromLane="0" toLane="0" via=":hee_1_0" dir="r" state="M"/>
    <connection from="hee_hea" to="hea_heb" fromLane="0" toLane="0" via=":hea_6_0" dir="r" state="M"/>
    <connection from="hee_hea" to="hea_hem" fromLane="0" toLane="0" via=":hea_7_0" dir="s" state="M"/>
    <connection from="hee_hea" to="hea_hee" fromLane="0" toLane="0" via=":hea_8_0" dir="t" state="m"/>
    <connection from="hee_hec" to="hec_heb" fromLane="0" toLane="0" via=":hec_1_0" dir="l" state="M"/>
    <connection from="hef_hya" to="hya_hye" fromLane="0" toLane="0" via=":hya_6_0" dir="s" state="M"/>
    <connection from="hef_hya" to="hya_hyb" fromLane="0" toLane="0" via=":hya_7_0" dir="l" state="m"/>
    <connection from="hef_hya" to="hya_hef" fromLane="0" toLane="0" via=":hya_8_0" dir="t" state="m"/>
    <connection from="hef_s2o" to="s2o_s2ol0a" fromLane="0" toLane="0" via=":s2o_0_0" dir="r" state="M"/>
    <connection from="hef_s2o" to="s2o_s2i" fromLane="0" toLane="0" via=":s2o_1_0" dir="s" state="M"/>
    <connection from="hef_s2o" to="s2o_s2i" fromLane="1" toLane="1" via=":s2o_1_1" dir="s" state="M"/>
    <connection from="hef_s2o" to="s2o_hef" fromLane="1" toLane="1" via=":s2o_3_0" dir="t" state="m"/>
    <connection from="hem_hea" to="hea_hee" fromLane="0" toLane="0" via=":hea_0_0" dir="s" state="M"/>
    <connection from="hem_hea" to="hea_heb" fromLane="0" toLane="0" via=":hea_1_0" dir="l" state="m"/>
    <connection from="hem_hea" to="hea_hem" fromLane="0" toLane="0" via=":hea_2_0" dir="t" state="m"/>
    <connection from="hem_re" to="re_rn" fromLane="0" toLane="0" via=":re_0_0" tl="re" linkIndex="0" dir="r" state="O"/>
    <connection from="hem_re" to="re_cD2" fromLane="0" toLane="0" via=":re_1_0" tl="re" linkIndex="1" dir="s" state="O"/>
    <connection from="hem_re" to="re_cD2" fromLane="1" toLane="1" via=":re_1_1" tl="re" linkIndex="2" dir="s" state="O"/>
    <connection from="hem_re" to="re_rs" fromLane="1" toLane="1" via=":re_3_0" tl="re" linkIndex="3" dir="l" state="o"/>
    <connection from="hem_re" to="re_hem" fromLane="1" toLane="1" via=":re_4_0" tl="re" linkIndex="4" dir="t" state="o"/>
    <connection from="hem_s2i" to="s2i_s2o" fromLane="0" toLane="0" via=":s2i_5_0" dir="s" state="M"/>
    <connection from="hem_s2i" to="s2i_s2o" fromLane="1" toLane="1" via=":s2i_5_1" dir="s" state="M"/>
    <connection from="hem_s2i" to="s2i_hem" fromLane="1" toLane="1" via=":s2i_7_0" dir="t" state="m"/>
    <connection from="hn_hna" to="hna_hne" fromLane="0" toLane="0" via=":hna_3_0" dir="s" state="M"/>
    <connection from="hn_hna" to="hna_hnb" fromLane="0" toLane="0" via=":hna_4_0" dir="l" state="m"/>
    <connection from="hn_hna" to="hna_hn" fromLane="0" toLane="0" via=":hna_5_0" dir="t" state="m"/>
    <connection from="hn_rn" to="rn_rw" fromLane="0" toLane="0" via=":rn_0_0" tl="rn" linkIndex="0" dir="r" state="O"/>
    <connection from="hn_rn" to="rn_cC3" fromLane="0" toLane="0" via=":rn_1_0" tl="rn" linkIndex="1" dir="s" state="O"/>
    <connection from="hn_rn" to="rn_cC3" fromLane="1" toLane="1" via=":rn_1_1" tl="rn" linkIndex="2" dir="s" state="O"/>
    <connection from="hn_rn" to="rn_re" fromLane="1" toLane="1" via=":rn_3_0" tl="rn" linkIndex="3" dir="l" state="o"/>
    <connection from="hn_rn" to="rn_hn" fromLane="1" toLane="1" via=":rn_4_0" tl="rn" linkIndex="4" dir="t" state="o"/>
    <connection from="hna_hn" to="hn_rn" fromLane="0" toLane="0" via=":hn_0_0" dir="s" state="M"/>
    <connection from="hna_hn" to="hn_rn" fromLane="0" toLane="1" via=":hn_0_1" dir="s" state="M"/>
    <connection from="hna_hnb" to="hnb_hnc" fromLane="0" toLane="0" via=":hnb_1_0" dir="r" state="M"/>
    <connection from="hna_hne" to="hne_hnc" fromLane="0" toLane="0" via=":hne_0_0" dir="l" state="M"/>
    <connection from="hnb_hna" to="hna_hn" fromLane="0" toLane="0" via=":hna_6_0" dir="r" state="m"/>
    <connection from="hnb_hna" to="hna_hne" fromLane="0" toLane="0" via=":hna_7_0" dir="l" state="m"/>
    <connection from="hnb_hna" to="hna_hnb" fromLane="0" toLane="0" via=":hna_8_0" dir="t" state="m"/>
    <connection from="hnb_hnc" to="hnc_hne" fromLane="0" toLane="0" via=":hnc_1_0" dir="r" state="M"/>
    <connection from="hnc_hnb" to="hnb_hna" fromLane="0" toLane="0" via=":hnb_0_0" dir="l" state="M"/>
    <connection from="hnc_hne" to="hne_hna" fromLane="0" toLane="0" via=":hne_1_0" dir="r" state="M"/>
    <connection from="hne_hna" to="hna_hnb" fromLane="0" toLane="0" via=":hna_0_0" dir="r" state="M"/>
    <connection from="hne_hna" to="hna_hn" fromLane="0" toLane="0" via=":hna_1_0" dir="s" state="M"/>
    <connection from="hne_hna" to="hna_hne" fromLane="0" toLane="0" via=":hna_2_0" dir="t" state="m"/>
    <connection from="hne_hnc" to="hnc_hnb" fromLane="0" toLane="0" via=":hnc_0_0" dir="l" state="M"/>
    <connection from="hs_hsa" to="hsa_hse" fromLane="0" toLane="0" via=":hsa_0_0" dir="s" state="M"/>
    <connection from="hs_hsa" to="hsa_hsb" fromLane="0" toLane="0" via=":hsa_1_0" dir="l" state="m"/>
    <connection from="hs_hsa" to="hsa_hs" fromLane="0" toLane="0" via=":hsa_2_0" dir="t" state="m"/>
    <connection from="hs_rs" to="rs_re" fromLane="0" toLane="0" via=":rs_9_0" tl="rs" linkIndex="9" dir="r" state="O"/>
    <connection from="hs_rs" to="rs_cB0" fromLane="0" toLane="0" via=":rs_10_0" tl="rs" linkIndex="10" dir="s" state="O"/>
    <connection from="hs_rs" to="rs_cB0" fromLane="1" toLane="1" via=":rs_10_1" tl="rs" linkIndex="11" dir="s" state="O"/>
    <connection from="hs_rs" to="rs_rw" fromLane="1" toLane="1" via=":rs_12_0" tl="rs" linkIndex="12" dir="l" state="o"/>
    <connection from="hs_rs" to="rs_hs" fromLane="1" toLane="1" via=":rs_13_0" tl="rs" linkIndex="13" dir="t" state="o"/>
    <connection from="hsa_hs" to="hs_rs" fromLane="0" toLane="0" via=":hs_1_0" dir="s" state="M"/>
    <connection from="hsa_hs" to="hs_rs" fromLane="0" toLane="1" via=":hs_1_1" dir="s" state="M"/>
    <connection from="hsa_hsb" to="hsb_hsc" fromLane="0" toLane="0" via=":hsb_1_0" dir="r" state="M"/>
    <connection from="hsa_hse" to="hse_hsc" fromLane="0" toLane="0" via=":hse_0_0" dir="l" state="M"/>
    <connection from="hsb_hsa" to="hsa_hs" fromLane="0" toLane="0" via=":hsa_3_0" dir="r" state="m"/>
    <connection from="hsb_hsa" to="hsa_hse" fromLane="0" toLane="0" via=":hsa_4_0" dir="l" state="m"/>
    <connection from="hsb_hsa" to="hsa_hsb" fromLane="0" toLane="0" via=":hsa_5_0" dir="t" state="m"/>
    <connection from="hsb_hsc" to="hsc_hse" fromLane="0" toLane="0" via=":hsc_0_0" dir="r" state="M"/>
    <connection from="hsc_hsb" to="hsb_hsa" fromLane="0" toLane="0" via=":hsb_0_0" dir="l" state="M"/>
    <connection from="hsc_hse" to="hse_hsa" fromLane="0" toLane="0" via=":hse_1_0" dir="r" state="M"/>
    <connection from="hse_hsa" to="hsa_hsb" fromLane="0" toLane="0" via=":hsa_6_0" dir="r" state="M"/>
    <connection from="hse_hsa" to="hsa_hs" fromLane="0" toLane="0" via=":hsa_7_0" dir="s" state="M"/>
    <connection from="hse_hsa" to="hsa_hse" fromLane="0" toLane="0" via=":hsa_8_0" dir="t" state="m"/>
    <connection from="hse_hsc" to="hsc_hsb" fromLane="0" toLane="0" via=":hsc_1_0" dir="l" state="M"/>
    <connection from="hwa_hwb" to="hwb_hwc" fromLane="0" toLane="0" via=":hwb_1_0" dir="r" state="M"/>
    <connection from="hwa_hwe" to="hwe_hwc" fromLane="0" toLane="0" via=":hwe_0_0" dir="l" state="M"/>
    <connection from="hwa_hwm" to="hwm_s1i" fromLane="0" toLane="0" via=":hwm_0_0" dir="r" state="m"/>
    <connection from="hwa_hwm" to="hwm_rw" fromLane="0" toLane="1" via=":hwm_1_0" dir="l" state="m"/>
    <connection from="hwa_hwm" to="hwm_hwa" fromLane="0" toLane="0" via=":hwm_2_0" dir="t" state="m"/>
    <connection from="hwb_hwa" to="hwa_hwm" fromLane="0" toLane="0" via=":hwa_6_0" dir="r" state="m"/>
    <connection from="hwb_hwa" to="hwa_hwe" fromLane="0" toLane="0" via=":hwa_7_0" dir="l" state="m"/>
    <connection from="hwb_hwa" to="hwa_hwb" fromLane="0" toLane="0" via=":hwa_8_0" dir="t" state="m"/>
    <connection from="hwb_hwc" to="hwc_hwe" fromLane="0" toLane="0" via=":hwc_1_0" dir="r" state="M"/>
    <connection from="hwc_hwb" to="hwb_hwa" fromLane="0" toLane="0" via=":hwb_0_0" dir="l" state="M"/>
    <connection from="hwc_hwe" to="hwe_hwa" fromLane="0" toLane="0" via=":hwe_1_0" dir="r" state="M"/>
    <connection from="hwe_hwa" to="hwa_hwb" fromLane="0" toLane="0" via=":hwa_0_0" dir="r" state="M"/>
    <connection from="hwe_hwa" to="hwa_hwm" fromLane="0" toLane="0" via=":hwa_1_0" dir="s" state="M"/>
    <connection from="hwe_hwa" to="hwa_hwe" fromLane="0" toLane="0" via=":hwa_2_0" dir="t" state="m"/>
    <connection from="hwe_hwc" to="hwc_hwb" fromLane="0" toLane="0" via=":hwc_0_0" dir="l" state="M"/>
    <connection from="hwf_hxa" to="hxa_hxe" fromLane="0" toLane="0" via=":hxa_0_0" dir="s" state="M"/>
    <connection from="hwf_hxa" to="hxa_hxb" fromLane="0" toLane="0" via=":hxa_1_0" dir="l" state="m"/>
    <connection from="hwf_hxa" to="hxa_hwf" fromLane="0" toLane="0" via=":hxa_2_0" dir="t" state="m"/>
    <connection from="hwf_s1o" to="s1o_s1ol0a" fromLane="0" toLane="0" via=":s1o_4_0" dir="r" state="M"/>
    <connection from="hwf_s1o" to="s1o_s1i" fromLane="0" toLane="0" via=":s1o_5_0" dir="s" state="M"/>
    <connection from="hwf_s1o" to="s1o_s1i" fromLane="1" toLane="1" via=":s1o_5_1" dir="s" state="M"/>
    <connection from="hwf_s1o" to="s1o_hwf" fromLane="1" toLane="1" via=":s1o_7_0" dir="t" state="m"/>
    <connection from="hwm_hwa" to="hwa_hwe" fromLane="0" toLane="0" via=":hwa_3_0" dir="s" state="M"/>
    <connection from="hwm_hwa" to="hwa_hwb" fromLane="0" toLane="0" via=":hwa_4_0" dir="l" state="m"/>
    <connection from="hwm_hwa" to="hwa_hwm" fromLane="0" toLane="0" via=":hwa_5_0" dir="t" state="m"/>
    <connection from="hwm_rw" to="rw_rs" fromLane="0" toLane="0" via=":rw_13_0" tl="rw" linkIndex="13" dir="r" state="O"/>
    <connection from="hwm_rw" to="rw_cA1" fromLane="0" toLane="0" via=":rw_14_0" tl="rw" linkIndex="14" dir="s" state="O"/>
    <connection from="hwm_rw" to="rw_cA1" fromLane="1" toLane="1" via=":rw_14_1" tl="rw" linkIndex="15" dir="s" state="O"/>
    <connection from="hwm_rw" to="rw_rn" fromLane="1" toLane="1" via=":rw_16_0" tl="rw" linkIndex="16" dir="l" state="o"/>
    <connection from="hwm_rw" to="rw_hwm" fromLane="1" toLane="1" via=":rw_17_0" tl="rw" linkIndex="17" dir="t" state="o"/>
    <connection from="hwm_s1i" to="s1i_s1o" fromLane="0" toLane="0" via=":s1i_0_0" dir="s" state="M"/>
    <connection from="hwm_s1i" to="s1i_s1o" fromLane="1" toLane="1" via=":s1i_0_1" dir="s" state="M"/>
    <connection from="hwm_s1i" to="s1i_hwm" fromLane="1" toLane="1" via=":s1i_2_0" dir="t" state="m"/>
    <connection from="hxa_hwf" to="hwf_s1o" fromLane="0" toLane="0" via=":hwf_1_0" dir="s" state="M"/>
    <connection from="hxa_hwf" to="hwf_s1o" fromLane="0" toLane="1" via=":hwf_1_1" dir="s" state="M"/>
    <connection from="hxa_hxb" to="hxb_hxc" fromLane="0" toLane="0" via=":hxb_0_0" dir="r" state="M"/>
    <connection from="hxa_hxe" to="hxe_hxc" fromLane="0" toLane="0" via=":hxe_0_0" dir="l" state="M"/>
    <connection from="hxb_hxa" to="hxa_hwf" fromLane="0" toLane="0" via=":hxa_3_0" dir="r" state="m"/>
    <connection from="hxb_hxa" to="hxa_hxe" fromLane="0" toLane="0" via=":hxa_4_0" dir="l" state="m"/>
    <connection from="hxb_hxa" to="hxa_hxb" fromLane="0" toLane="0" via=":hxa_5_0" dir="t" state="m"/>
    <connection from="hxb_hxc" to="hxc_hxe" fromLane="0" toLane="0" via=":hxc_1_0" dir="r" state="M"/>
    <connection from="hxc_hxb" to="hxb_hxa" fromLane="0" toLane="0" via=":hxb_1_0" dir="l" state="M"/>
    <connection from="hxc_hxe" to="hxe_hxa" fromLane="0" toLane="0" via=":hxe_1_0" dir="r" state="M"/>
    <connection from="hxe_hxa" to="hxa_hxb" fromLane="0" toLane="0" via=":hxa_6_0" dir="r" state="M"/>
    <connection from="hxe_hxa" to="hxa_hwf" fromLane="0" toLane="0" via=":hxa_7_0" dir="s" state="M"/>
    <connection from="hxe_hxa" to="hxa_hxe" fromLane="0" toLane="0" via=":hxa_8_0" dir="t" state="m"/>
    <connection from="hxe_hxc" to="hxc_hxb" fromLane="0" toLane="0" via=":hxc_0_0" dir="l" state="M"/>
    <connection from="hya_hef" to="hef_s2o" fromLane="0" toLane="0" via=":hef_0_0" dir="s" state="M"/>
    <connection from="hya_hef" to="hef_s2o" fromLane="0" toLane="1" via=":hef_0_1" dir="s" state="M"/>
    <connection from="hya_hyb" to="hyb_hyc" fromLane="0" toLane="0" via=":hyb_1_0" dir="r" state="M"/>
    <connection from="hya_hye" to="hye_hyc" fromLane="0" toLane="0" via=":hye_1_0" dir="l" state="M"/>
    <connection from="hyb_hya" to="hya_hef" fromLane="0" toLane="0" via=":hya_0_0" dir="r" state="m"/>
    <connection from="hyb_hya" to="hya_hye" fromLane="0" toLane="0" via=":hya_1_0" dir="l" state="m"/>
    <connection from="hyb_hya" to="hya_hyb" fromLane="0" toLane="0" via=":hya_2_0" dir="t" state="m"/>
    <connection from="hyb_hyc" to="hyc_hye" fromLane="0" toLane="0" via=":hyc_1_0" dir="r" state="M"/>
    <connection from="hyc_hyb" to="hyb_hya" fromLane="0" toLane="0" via=":hyb_0_0" dir="l" state="M"/>
    <connection from="hyc_hye" to="hye_hya" fromLane="0" toLane="0" via=":hye_0_0" dir="r" state="M"/>
    <connection from="hye_hya" to="hya_hyb" fromLane="0" toLane="0" via=":hya_3_0" dir="r" state="M"/>
    <connection from="hye_hya" to="hya_hef" fromLane="0" toLane="0" via=":hya_4_0" dir="s" state="M"/>
    <connection from="hye_hya" to="hya_hye" fromLane="0" toLane="0" via=":hya_5_0" dir="t" state="m"/>
    <connection from="hye_hyc" to="hyc_hyb" fromLane="0" toLane="0" via=":hyc_0_0" dir="l" state="M"/>
    <connection from="re_cD2" to="cD2_cD3" fromLane="0" toLane="0" via=":cD2_5_0" tl="cD2" linkIndex="5" dir="r" state="o"/>
    <connection from="re_cD2" to="cD2_cC2" fromLane="0" toLane="0" via=":cD2_6_0" tl="cD2" linkIndex="6" dir="s" state="o"/>
    <connection from="re_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_6_1" tl="cD2" linkIndex="7" dir="s" state="o"/>
    <connection from="re_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_8_0" tl="cD2" linkIndex="8" dir="l" state="o"/>
    <connection from="re_cD2" to="cD2_re" fromLane="1" toLane="1" via=":cD2_9_0" tl="cD2" linkIndex="9" dir="t" state="o"/>
    <connection from="re_hem" to="hem_hea" fromLane="0" toLane="0" via=":hem_7_0" dir="r" state="M"/>
    <connection from="re_hem" to="hem_s2i" fromLane="0" toLane="0" via=":hem_8_0" dir="s" state="M"/>
    <connection from="re_hem" to="hem_s2i" fromLane="1" toLane="1" via=":hem_8_1" dir="s" state="M"/>
    <connection from="re_hem" to="hem_re" fromLane="1" toLane="1" via=":hem_10_0" dir="t" state="m"/>
    <connection from="re_rn" to="rn_hn" fromLane="0" toLane="0" via=":rn_5_0" tl="rn" linkIndex="5" dir="r" state="o"/>
    <connection from="re_rn" to="rn_rw" fromLane="1" toLane="1" via=":rn_6_0" tl="rn" linkIndex="6" dir="L" state="o"/>
    <connection from="re_rn" to="rn_cC3" fromLane="1" toLane="1" via=":rn_7_0" tl="rn" linkIndex="7" dir="l" state="o"/>
    <connection from="re_rn" to="rn_re" fromLane="1" toLane="1" via=":rn_8_0" tl="rn" linkIndex="8" dir="t" state="o"/>
    <connection from="re_rs" to="rs_cB0" fromLane="0" toLane="0" via=":rs_5_0" tl="rs" linkIndex="5" dir="r" state="o"/>
    <connection from="re_rs" to="rs_rw" fromLane="0" toLane="1" via=":rs_6_0" tl="rs" linkIndex="6" dir="R" state="o"/>
    <connection from="re_rs" to="rs_hs" fromLane="1" toLane="1" via=":rs_7_0" tl="rs" linkIndex="7" dir="l" state="o"/>
    <connection from="re_rs" to="rs_re" fromLane="1" toLane="1" via=":rs_8_0" tl="rs" linkIndex="8" dir="t" state="o"/>
    <connection from="rn_cC3" to="cC3_cB3" fromLane="0" toLane="0" via=":cC3_0_0" tl="cC3" linkIndex="0" dir="r" state="O"/>
    <connection from="rn_cC3" to="cC3_cC2" fromLane="0" toLane="0" via=":cC3_1_0" tl="cC3" linkIndex="1" dir="s" state="O"/>
    <connection from="rn_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_1_1" tl="cC3" linkIndex="2" dir="s" state="O"/>
    <connection from="rn_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_3_0" tl="cC3" linkIndex="3" dir="l" state="o"/>
    <connection from="rn_cC3" to="cC3_rn" fromLane="1" toLane="1" via=":cC3_4_0" tl="cC3" linkIndex="4" dir="t" state="o"/>
    <connection from="rn_hn" to="hn_hna" fromLane="0" toLane="0" via=":hn_2_0" dir="s" state="M"/>
    <connection from="rn_re" to="re_cD2" fromLane="0" toLane="0" via=":re_14_0" tl="re" linkIndex="14" dir="r" state="o"/>
    <connection from="rn_re" to="re_rs" fromLane="0" toLane="1" via=":re_15_0" tl="re" linkIndex="15" dir="R" state="o"/>
    <connection from="rn_re" to="re_hem" fromLane="1" toLane="1" via=":re_16_0" tl="re" linkIndex="16" dir="l" state="o"/>
    <connection from="rn_re" to="re_rn" fromLane="1" toLane="1" via=":re_17_0" tl="re" linkIndex="17" dir="t" state="o"/>
    <connection from="rn_rw" to="rw_hwm" fromLane="0" toLane="0" via=":rw_0_0" tl="rw" linkIndex="0" dir="r" state="o"/>
    <connection from="rn_rw" to="rw_rs" fromLane="1" toLane="1" via=":rw_1_0" tl="rw" linkIndex="1" dir="L" state="o"/>
    <connection from="rn_rw" to="rw_cA1" fromLane="1" toLane="1" via=":rw_2_0" tl="rw" linkIndex="2" dir="l" state="o"/>
    <connection from="rn_rw" to="rw_rn" fromLane="1" toLane="1" via=":rw_3_0" tl="rw" linkIndex="3" dir="t" state="o"/>
    <connection from="rs_cB0" to="cB0_cC0" fromLane="0" toLane="0" via=":cB0_10_0" tl="cB0" linkIndex="10" dir="r" state="O"/>
    <connection from="rs_cB0" to="cB0_cB1" fromLane="0" toLane="0" via=":cB0_11_0" tl="cB0" linkIndex="11" dir="s" state="O"/>
    <connection from="rs_cB0" to="cB0_cB1" fromLane="1" toLane="1" via=":cB0_11_1" tl="cB0" linkIndex="12" dir="s" state="O"/>
    <connection from="rs_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_13_0" tl="cB0" linkIndex="13" dir="l" state="o"/>
    <connection from="rs_cB0" to="cB0_rs" fromLane="1" toLane="1" via=":cB0_14_0" tl="cB0" linkIndex="14" dir="t" state="o"/>
    <connection from="rs_hs" to="hs_hsa" fromLane="0" toLane="0" via=":hs_0_0" dir="s" state="M"/>
    <connection from="rs_re" to="re_hem" fromLane="0" toLane="0" via=":re_5_0" tl="re" linkIndex="5" dir="r" state="o"/>
    <connection from="rs_re" to="re_rn" fromLane="1" toLane="1" via=":re_6_0" tl="re" linkIndex="6" dir="L" state="o"/>
    <connection from="rs_re" to="re_cD2" fromLane="1" toLane="1" via=":re_7_0" tl="re" linkIndex="7" dir="l" state="o"/>
    <connection from="rs_re" to="re_rs" fromLane="1" toLane="1" via=":re_8_0" tl="re" linkIndex="8" dir="t" state="o"/>
    <connection from="rs_rw" to="rw_cA1" fromLane="0" toLane="0" via=":rw_9_0" tl="rw" linkIndex="9" dir="r" state="o"/>
    <connection from="rs_rw" to="rw_rn" fromLane="0" toLane="1" via=":rw_10_0" tl="rw" linkIndex="10" dir="R" state="o"/>
    <connection from="rs_rw" to="rw_hwm" fromLane="1" toLane="1" via=":rw_11_0" tl="rw" linkIndex="11" dir="l" state="o"/>
    <connection from="rs_rw" to="rw_rs" fromLane="1" toLane="1" via=":rw_12_0" tl="rw" linkIndex="12" dir="t" state="o"/>
    <connection from="rw_cA1" to="cA1_cA0" fromLane="0" toLane="0" via=":cA1_15_0" tl="cA1" linkIndex="15" dir="r" state="o"/>
    <connection from="rw_cA1" to="cA1_cB1" fromLane="0" toLane="0" via=":cA1_16_0" tl="cA1" linkIndex="16" dir="s" state="o"/>
    <connection from="rw_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_16_1" tl="cA1" linkIndex="17" dir="s" state="o"/>
    <connection from="rw_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_18_0" tl="cA1" linkIndex="18" dir="l" state="o"/>
    <connection from="rw_cA1" to="cA1_rw" fromLane="1" toLane="1" via=":cA1_19_0" tl="cA1" linkIndex="19" dir="t" state="o"/>
    <connection from="rw_hwm" to="hwm_hwa" fromLane="0" toLane="0" via=":hwm_3_0" dir="r" state="M"/>
    <connection from="rw_hwm" to="hwm_s1i" fromLane="0" toLane="0" via=":hwm_4_0" dir="s" state="M"/>
    <connection from="rw_hwm" to="hwm_s1i" fromLane="1" toLane="1" via=":hwm_4_1" dir="s" state="M"/>
    <connection from="rw_hwm" to="hwm_rw" fromLane="1" toLane="1" via=":hwm_6_0" dir="t" state="m"/>
    <connection from="rw_rn" to="rn_cC3" fromLane="0" toLane="0" via=":rn_14_0" tl="rn" linkIndex="14" dir="r" state="o"/>
    <connection from="rw_rn" to="rn_re" fromLane="0" toLane="1" via=":rn_15_0" tl="rn" linkIndex="15" dir="R" state="o"/>
    <connection from="rw_rn" to="rn_hn" fromLane="1" toLane="1" via=":rn_16_0" tl="rn" linkIndex="16" dir="l" state="o"/>
    <connection from="rw_rn" to="rn_rw" fromLane="1" toLane="1" via=":rn_17_0" tl="rn" linkIndex="17" dir="t" state="o"/>
    <connection from="rw_rs" to="rs_hs" fromLane="0" toLane="0" via=":rs_14_0" tl="rs" linkIndex="14" dir="r" state="o"/>
    <connection from="rw_rs" to="rs_re" fromLane="1" toLane="1" via=":rs_15_0" tl="rs" linkIndex="15" dir="L" state="o"/>
    <connection from="rw_rs" to="rs_cB0" fromLane="1" toLane="1" via=":rs_16_0" tl="rs" linkIndex="16" dir="l" state="o"/>
    <connection from="rw_rs" to="rs_rw" fromLane="1" toLane="1" via=":rs_17_0" tl="rs" linkIndex="17" dir="t" state="o"/>
    <connection from="s1i_hwm" to="hwm_rw" fromLane="0" toLane="0" via=":hwm_7_0" dir="s" state="M"/>
    <connection from="s1i_hwm" to="hwm_rw" fromLane="1" toLane="1" via=":hwm_7_1" dir="s" state="M"/>
    <connection from="s1i_hwm" to="hwm_hwa" fromLane="1" toLane="0" via=":hwm_9_0" dir="l" state="m"/>
    <connection from="s1i_hwm" to="hwm_s1i" fromLane="1" toLane="1" via=":hwm_10_0" dir="t" state="m"/>
    <connection from="s1i_s1o" to="s1o_hwf" fromLane="0" toLane="0" via=":s1o_0_0" dir="s" state="M"/>
    <connection from="s1i_s1o" to="s1o_hwf" fromLane="1" toLane="1" via=":s1o_0_1" dir="s" state="M"/>
    <connection from="s1i_s1o" to="s1o_s1ol0a" fromLane="1" toLane="0" via=":s1o_2_0" dir="l" state="m"/>
    <connection from="s1i_s1o" to="s1o_s1i" fromLane="1" toLane="1" via=":s1o_3_0" dir="t" state="m"/>
    <connection from="s1o_hwf" to="hwf_hxa" fromLane="0" toLane="0" via=":hwf_0_0" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_hwm" fromLane="0" toLane="0" via=":s1i_5_0" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_hwm" fromLane="1" toLane="1" via=":s1i_5_1" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_s1o" fromLane="1" toLane="1" via=":s1i_7_0" dir="t" state="m"/>
    <connection from="s1o_s1ol0a" to="s1ol0a_s1ol0b" fromLane="0" toLane="0" via=":s1ol0a_0_0" dir="l" state="M"/>
    <connection from="s1ol0a_s1ol0b" to="s1ol0b_s1i" fromLane="0" toLane="0" via=":s1ol0b_0_0" dir="l" state="M"/>
    <connection from="s1ol0b_s1i" to="s1i_hwm" fromLane="0" toLane="0" via=":s1i_3_0" dir="r" state="m"/>
    <connection from="s1ol0b_s1i" to="s1i_s1o" fromLane="0" toLane="1" via=":s1i_4_0" dir="l" state="m"/>
    <connection from="s2i_hem" to="hem_re" fromLane="0" toLane="0" via=":hem_0_0" dir="s" state="M"/>
    <connection from="s2i_hem" to="hem_re" fromLane="1" toLane="1" via=":hem_0_1" dir="s" state="M"/>
    <connection from="s2i_hem" to="hem_hea" fromLane="1" toLane="0" via=":hem_2_0" dir="l" state="m"/>
    <connection from="s2i_hem" to="hem_s2i" fromLane="1" toLane="1" via=":hem_3_0" dir="t" state="m"/>
    <connection from="s2i_s2o" to="s2o_hef" fromLane="0" toLane="0" via=":s2o_4_0" dir="s" state="M"/>
    <connection from="s2i_s2o" to="s2o_hef" fromLane="1" toLane="1" via=":s2o_4_1" dir="s" state="M"/>
    <connection from="s2i_s2o" to="s2o_s2ol0a" fromLane="1" toLane="0" via=":s2o_6_0" dir="l" state="m"/>
    <connection from="s2i_s2o" to="s2o_s2i" fromLane="1" toLane="1" via=":s2o_7_0" dir="t" state="m"/>
    <connection from="s2o_hef" to="hef_hya" fromLane="0" toLane="0" via=":hef_2_0" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_hem" fromLane="0" toLane="0" via=":s2i_2_0" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_hem" fromLane="1" toLane="1" via=":s2i_2_1" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_s2o" fromLane="1" toLane="1" via=":s2i_4_0" dir="t" state="m"/>
    <connection from="s2o_s2ol0a" to="s2ol0a_s2ol0b" fromLane="0" toLane="0" via=":s2ol0a_0_0" dir="l" state="M"/>
    <connection from="s2ol0a_s2ol0b" to="s2ol0b_s2i" fromLane="0" toLane="0" via=":s2ol0b_0_0" dir="l" state="M"/>
    <connection from="s2ol0b_s2i" to="s2i_hem" fromLane="0" toLane="0" via=":s2i_0_0" dir="r" state="m"/>
    <connection from="s2ol0b_s2i" to="s2i_s2o" fromLane="0" toLane="1" via=":s2i_1_0" dir="l" state="m"/>

    <connection from=":cA0_0" to="cA0_cB0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cA0_0" to="cA0_cB0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cA0_2" to="cA0_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA0_2" to="cA0_cA1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cA1_0" to="cA1_rw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_1" to="cA1_cA0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_1" to="cA1_cA0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_3" to="cA1_cB1" fromLane="0" toLane="1" via=":cA1_20_0" dir="l" state="m"/>
    <connection from=":cA1_20" to="cA1_cB1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_4" to="cA1_cA2" fromLane="0" toLane="1" via=":cA1_21_0" dir="t" state="m"/>
    <connection from=":cA1_21" to="cA1_cA2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_5" to="cA1_cA2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_6" to="cA1_rw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_6" to="cA1_rw" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_8" to="cA1_cA0" fromLane="0" toLane="1" via=":cA1_22_0" dir="l" state="m"/>
    <connection from=":cA1_22" to="cA1_cA0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_9" to="cA1_cB1" fromLane="0" toLane="1" via=":cA1_23_0" dir="t" state="m"/>
    <connection from=":cA1_23" to="cA1_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_10" to="cA1_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_11" to="cA1_cA2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_11" to="cA1_cA2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_13" to="cA1_rw" fromLane="0" toLane="1" via=":cA1_24_0" dir="l" state="m"/>
    <connection from=":cA1_24" to="cA1_rw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_14" to="cA1_cA0" fromLane="0" toLane="1" via=":cA1_25_0" dir="t" state="m"/>
    <connection from=":cA1_25" to="cA1_cA0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_15" to="cA1_cA0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_16" to="cA1_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_16" to="cA1_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_18" to="cA1_cA2" fromLane="0" toLane="1" via=":cA1_26_0" dir="l" state="m"/>
    <connection from=":cA1_26" to="cA1_cA2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_19" to="cA1_rw" fromLane="0" toLane="1" via=":cA1_27_0" dir="t" state="m"/>
    <connection from=":cA1_27" to="cA1_rw" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_0" to="cA2_cA1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_0" to="cA2_cA1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_2" to="cA2_cB2" fromLane="0" toLane="1" via=":cA2_12_0" dir="l" state="m"/>
    <connection from=":cA2_12" to="cA2_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_3" to="cA2_cA3" fromLane="0" toLane="1" via=":cA2_13_0" dir="t" state="m"/>
    <connection from=":cA2_13" to="cA2_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_4" to="cA2_cA3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_4" to="cA2_cA3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cA2_6" to="cA2_cA1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_7" to="cA2_cB2" fromLane="0" toLane="1" via=":cA2_14_0" dir="t" state="m"/>
    <connection from=":cA2_14" to="cA2_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_8" to="cA2_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_9" to="cA2_cA3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_9" to="cA2_cA3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_11" to="cA2_cA1" fromLane="0" toLane="1" via=":cA2_15_0" dir="t" state="m"/>
    <connection from=":cA2_15" to="cA2_cA1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA3_0" to="cA3_cA2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cA3_0" to="cA3_cA2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cA3_2" to="cA3_cB3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA3_2" to="cA3_cB3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cB0_0" to="cB0_cA0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_1" to="cB0_rs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_1" to="cB0_rs" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_3" to="cB0_cC0" fromLane="0" toLane="1" via=":cB0_20_0" dir="l" state="m"/>
    <connection from=":cB0_20" to="cB0_cC0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_4" to="cB0_cB1" fromLane="0" toLane="1" via=":cB0_21_0" dir="t" state="m"/>
    <connection from=":cB0_21" to="cB0_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_5" to="cB0_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_6" to="cB0_cA0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_6" to="cB0_cA0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_8" to="cB0_rs" fromLane="0" toLane="1" via=":cB0_22_0" dir="l" state="m"/>
    <connection from=":cB0_22" to="cB0_rs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_9" to="cB0_cC0" fromLane="0" toLane="1" via=":cB0_23_0" dir="t" state="m"/>
    <connection from=":cB0_23" to="cB0_cC0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_10" to="cB0_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_11" to="cB0_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_11" to="cB0_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_13" to="cB0_cA0" fromLane="0" toLane="1" via=":cB0_24_0" dir="l" state="m"/>
    <connection from=":cB0_24" to="cB0_cA0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_14" to="cB0_rs" fromLane="0" toLane="1" via=":cB0_25_0" dir="t" state="m"/>
    <connection from=":cB0_25" to="cB0_rs" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_15" to="cB0_rs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_16" to="cB0_cC0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_16" to="cB0_cC0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_18" to="cB0_cB1" fromLane="0" toLane="1" via=":cB0_26_0" dir="l" state="m"/>
    <connection from=":cB0_26" to="cB0_cB1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_19" to="cB0_cA0" fromLane="0" toLane="1" via=":cB0_27_0" dir="t" state="m"/>
    <connection from=":cB0_27" to="cB0_cA0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB1_0" to="cB1_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB1_1" to="cB1_cB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB1_1" to="cB1_cB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB1_3" to="cB1_cC1" fromLane="0" toLane="1" via=":cB1_20_0" dir="l" state="m"/>
    <connection from=":cB1_20" to="cB1_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB1_4" to="cB1_cB2" fromLane="0" toLane="1" via=":cB1_21_0" dir="t" state="m"/>
    <connection from=":cB1_21" to="cB1_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB1_5" to="cB1_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB1_6" to="cB1_cA1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB1_6" to="cB1_cA1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB1_8" to="cB1_cB0" fromLane="0" toLane="1" via=":cB1_22_0" dir="l" state="m"/>
    <connection from=":cB1_22" to="cB1_cB0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB1_9" to="cB1_cC1" fromLane="0" toLane="1" via=":cB1_23_0" dir="t" state="m"/>
    <connection from=":cB1_23" to="cB1_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB1_10" to="cB1_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB1_11" to="cB1_cB2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB1_11" to="cB1_cB2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB1_13" to="cB1_cA1" fromLane="0" toLane="1" via=":cB1_24_0" dir="l" state="m"/>
    <connection from=":cB1_24" to="cB1_cA1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB1_14" to="cB1_cB0" fromLane="0" toLane="1" via=":cB1_25_0" dir="t" state="m"/>
    <connection from=":cB1_25" to="cB1_cB0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB1_15" to="cB1_cB0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB1_16" to="cB1_cC1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB1_16" to="cB1_cC1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB1_18" to="cB1_cB2" fromLane="0" toLane="1" via=":cB1_26_0" dir="l" state="m"/>
    <connection from=":cB1_26" to="cB1_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB1_19" to="cB1_cA1" fromLane="0" toLane="1" via=":cB1_27_0" dir="t" state="m"/>
    <connection from=":cB1_27" to="cB1_cA1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB2_0" to="cB2_cA2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB2_1" to="cB2_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB2_1" to="cB2_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB2_3" to="cB2_cC2" fromLane="0" toLane="1" via=":cB2_20_0" dir="l" state="m"/>
    <connection from=":cB2_20" to="cB2_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB2_4" to="cB2_cB3" fromLane="0" toLane="1" via=":cB2_21_0" dir="t" state="m"/>
    <connection from=":cB2_21" to="cB2_cB3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB2_5" to="cB2_cB3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB2_6" to="cB2_cA2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB2_6" to="cB2_cA2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB2_8" to="cB2_cB1" fromLane="0" toLane="1" via=":cB2_22_0" dir="l" state="m"/>
    <connection from=":cB2_22" to="cB2_cB1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB2_9" to="cB2_cC2" fromLane="0" toLane="1" via=":cB2_23_0" dir="t" state="m"/>
    <connection from=":cB2_23" to="cB2_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB2_10" to="cB2_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB2_11" to="cB2_cB3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB2_11" to="cB2_cB3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB2_13" to="cB2_cA2" fromLane="0" toLane="1" via=":cB2_24_0" dir="l" state="m"/>
    <connection from=":cB2_24" to="cB2_cA2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB2_14" to="cB2_cB1" fromLane="0" toLane="1" via=":cB2_25_0" dir="t" state="m"/>
    <connection from=":cB2_25" to="cB2_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB2_15" to="cB2_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB2_16" to="cB2_cC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB2_16" to="cB2_cC2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB2_18" to="cB2_cB3" fromLane="0" toLane="1" via=":cB2_26_0" dir="l" state="m"/>
    <connection from=":cB2_26" to="cB2_cB3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB2_19" to="cB2_cA2" fromLane="0" toLane="1" via=":cB2_27_0" dir="t" state="m"/>
    <connection from=":cB2_27" to="cB2_cA2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_0" to="cB3_cA3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_0" to="cB3_cA3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_2" to="cB3_cB2" fromLane="0" toLane="1" via=":cB3_12_0" dir="l" state="m"/>
    <connection from=":cB3_12" to="cB3_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_3" to="cB3_cC3" fromLane="0" toLane="1" via=":cB3_13_0" dir="t" state="m"/>
    <connection from=":cB3_13" to="cB3_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_4" to="cB3_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_4" to="cB3_cC3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cB3_6" to="cB3_cA3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_7" to="cB3_cB2" fromLane="0" toLane="1" via=":cB3_14_0" dir="t" state="m"/>
    <connection from=":cB3_14" to="cB3_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_8" to="cB3_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_9" to="cB3_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_9" to="cB3_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_11" to="cB3_cA3" fromLane="0" toLane="1" via=":cB3_15_0" dir="t" state="m"/>
    <connection from=":cB3_15" to="cB3_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_0" to="cC0_cB0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_0" to="cC0_cB0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cC0_2" to="cC0_cD0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_3" to="cC0_cC1" fromLane="0" toLane="1" via=":cC0_12_0" dir="t" state="m"/>
    <connection from=":cC0_12" to="cC0_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_4" to="cC0_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_5" to="cC0_cB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_5" to="cC0_cB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_7" to="cC0_cD0" fromLane="0" toLane="1" via=":cC0_13_0" dir="t" state="m"/>
    <connection from=":cC0_13" to="cC0_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_8" to="cC0_cD0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_8" to="cC0_cD0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_10" to="cC0_cC1" fromLane="0" toLane="1" via=":cC0_14_0" dir="l" state="m"/>
    <connection from=":cC0_14" to="cC0_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_11" to="cC0_cB0" fromLane="0" toLane="1" via=":cC0_15_0" dir="t" state="m"/>
    <connection from=":cC0_15" to="cC0_cB0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC1_0" to="cC1_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC1_1" to="cC1_cC0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC1_1" to="cC1_cC0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC1_3" to="cC1_cD1" fromLane="0" toLane="1" via=":cC1_20_0" dir="l" state="m"/>
    <connection from=":cC1_20" to="cC1_cD1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC1_4" to="cC1_cC2" fromLane="0" toLane="1" via=":cC1_21_0" dir="t" state="m"/>
    <connection from=":cC1_21" to="cC1_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC1_5" to="cC1_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC1_6" to="cC1_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC1_6" to="cC1_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC1_8" to="cC1_cC0" fromLane="0" toLane="1" via=":cC1_22_0" dir="l" state="m"/>
    <connection from=":cC1_22" to="cC1_cC0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC1_9" to="cC1_cD1" fromLane="0" toLane="1" via=":cC1_23_0" dir="t" state="m"/>
    <connection from=":cC1_23" to="cC1_cD1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC1_10" to="cC1_cD1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC1_11" to="cC1_cC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC1_11" to="cC1_cC2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC1_13" to="cC1_cB1" fromLane="0" toLane="1" via=":cC1_24_0" dir="l" state="m"/>
    <connection from=":cC1_24" to="cC1_cB1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC1_14" to="cC1_cC0" fromLane="0" toLane="1" via=":cC1_25_0" dir="t" state="m"/>
    <connection from=":cC1_25" to="cC1_cC0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC1_15" to="cC1_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC1_16" to="cC1_cD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC1_16" to="cC1_cD1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC1_18" to="cC1_cC2" fromLane="0" toLane="1" via=":cC1_26_0" dir="l" state="m"/>
    <connection from=":cC1_26" to="cC1_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC1_19" to="cC1_cB1" fromLane="0" toLane="1" via=":cC1_27_0" dir="t" state="m"/>
    <connection from=":cC1_27" to="cC1_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC2_0" to="cC2_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC2_1" to="cC2_cC1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC2_1" to="cC2_cC1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC2_3" to="cC2_cD2" fromLane="0" toLane="1" via=":cC2_20_0" dir="l" state="m"/>
    <connection from=":cC2_20" to="cC2_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC2_4" to="cC2_cC3" fromLane="0" toLane="1" via=":cC2_21_0" dir="t" state="m"/>
    <connection from=":cC2_21" to="cC2_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC2_5" to="cC2_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC2_6" to="cC2_cB2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC2_6" to="cC2_cB2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC2_8" to="cC2_cC1" fromLane="0" toLane="1" via=":cC2_22_0" dir="l" state="m"/>
    <connection from=":cC2_22" to="cC2_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC2_9" to="cC2_cD2" fromLane="0" toLane="1" via=":cC2_23_0" dir="t" state="m"/>
    <connection from=":cC2_23" to="cC2_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC2_10" to="cC2_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC2_11" to="cC2_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC2_11" to="cC2_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC2_13" to="cC2_cB2" fromLane="0" toLane="1" via=":cC2_24_0" dir="l" state="m"/>
    <connection from=":cC2_24" to="cC2_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC2_14" to="cC2_cC1" fromLane="0" toLane="1" via=":cC2_25_0" dir="t" state="m"/>
    <connection from=":cC2_25" to="cC2_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC2_15" to="cC2_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC2_16" to="cC2_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC2_16" to="cC2_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC2_18" to="cC2_cC3" fromLane="0" toLane="1" via=":cC2_26_0" dir="l" state="m"/>
    <connection from=":cC2_26" to="cC2_cC3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC2_19" to="cC2_cB2" fromLane="0" toLane="1" via=":cC2_27_0" dir="t" state="m"/>
    <connection from=":cC2_27" to="cC2_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_0" to="cC3_cB3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_1" to="cC3_cC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_1" to="cC3_cC2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_3" to="cC3_cD3" fromLane="0" toLane="1" via=":cC3_20_0" dir="l" state="m"/>
    <connection from=":cC3_20" to="cC3_cD3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_4" to="cC3_rn" fromLane="0" toLane="1" via=":cC3_21_0" dir="t" state="m"/>
    <connection from=":cC3_21" to="cC3_rn" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_5" to="cC3_rn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_6" to="cC3_cB3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_6" to="cC3_cB3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_8" to="cC3_cC2" fromLane="0" toLane="1" via=":cC3_22_0" dir="l" state="m"/>
    <connection from=":cC3_22" to="cC3_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_9" to="cC3_cD3" fromLane="0" toLane="1" via=":cC3_23_0" dir="t" state="m"/>
    <connection from=":cC3_23" to="cC3_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_10" to="cC3_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_11" to="cC3_rn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_11" to="cC3_rn" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_13" to="cC3_cB3" fromLane="0" toLane="1" via=":cC3_24_0" dir="l" state="m"/>
    <connection from=":cC3_24" to="cC3_cB3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_14" to="cC3_cC2" fromLane="0" toLane="1" via=":cC3_25_0" dir="t" state="m"/>
    <connection from=":cC3_25" to="cC3_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_15" to="cC3_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_16" to="cC3_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_16" to="cC3_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_18" to="cC3_rn" fromLane="0" toLane="1" via=":cC3_26_0" dir="l" state="m"/>
    <connection from=":cC3_26" to="cC3_rn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_19" to="cC3_cB3" fromLane="0" toLane="1" via=":cC3_27_0" dir="t" state="m"/>
    <connection from=":cC3_27" to="cC3_cB3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD0_0" to="cD0_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD0_0" to="cD0_cC0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cD0_2" to="cD0_cD1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cD0_2" to="cD0_cD1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_0" to="cD1_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_1" to="cD1_cD0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_1" to="cD1_cD0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_3" to="cD1_cD2" fromLane="0" toLane="1" via=":cD1_12_0" dir="t" state="m"/>
    <connection from=":cD1_12" to="cD1_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_4" to="cD1_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_4" to="cD1_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_6" to="cD1_cC1" fromLane="0" toLane="1" via=":cD1_13_0" dir="l" state="m"/>
    <connection from=":cD1_13" to="cD1_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_7" to="cD1_cD0" fromLane="0" toLane="1" via=":cD1_14_0" dir="t" state="m"/>
    <connection from=":cD1_14" to="cD1_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_8" to="cD1_cD0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_8" to="cD1_cD0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cD1_10" to="cD1_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_11" to="cD1_cC1" fromLane="0" toLane="1" via=":cD1_15_0" dir="t" state="m"/>
    <connection from=":cD1_15" to="cD1_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_0" to="cD2_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_1" to="cD2_cD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_1" to="cD2_cD1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_3" to="cD2_re" fromLane="0" toLane="1" via=":cD2_20_0" dir="l" state="m"/>
    <connection from=":cD2_20" to="cD2_re" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_4" to="cD2_cD3" fromLane="0" toLane="1" via=":cD2_21_0" dir="t" state="m"/>
    <connection from=":cD2_21" to="cD2_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_5" to="cD2_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_6" to="cD2_cC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_6" to="cD2_cC2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_8" to="cD2_cD1" fromLane="0" toLane="1" via=":cD2_22_0" dir="l" state="m"/>
    <connection from=":cD2_22" to="cD2_cD1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_9" to="cD2_re" fromLane="0" toLane="1" via=":cD2_23_0" dir="t" state="m"/>
    <connection from=":cD2_23" to="cD2_re" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_10" to="cD2_re" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_11" to="cD2_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_11" to="cD2_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_13" to="cD2_cC2" fromLane="0" toLane="1" via=":cD2_24_0" dir="l" state="m"/>
    <connection from=":cD2_24" to="cD2_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_14" to="cD2_cD1" fromLane="0" toLane="1" via=":cD2_25_0" dir="t" state="m"/>
    <connection from=":cD2_25" to="cD2_cD1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_15" to="cD2_cD1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_16" to="cD2_re" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_16" to="cD2_re" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_18" to="cD2_cD3" fromLane="0" toLane="1" via=":cD2_26_0" dir="l" state="m"/>
    <connection from=":cD2_26" to="cD2_cD3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_19" to="cD2_cC2" fromLane="0" toLane="1" via=":cD2_27_0" dir="t" state="m"/>
    <connection from=":cD2_27" to="cD2_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD3_0" to="cD3_cC3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cD3_0" to="cD3_cC3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cD3_2" to="cD3_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD3_2" to="cD3_cD2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":hea_0" to="hea_hee" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hea_1" to="hea_heb" fromLane="0" toLane="0" via=":hea_9_0" dir="l" state="m"/>
    <connection from=":hea_9" to="hea_heb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hea_2" to="hea_hem" fromLane="0" toLane="0" via=":hea_10_0" dir="t" state="m"/>
    <connection from=":hea_10" to="hea_hem" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hea_3" to="hea_hem" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hea_4" to="hea_hee" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hea_5" to="hea_heb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hea_6" to="hea_heb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hea_7" to="hea_hem" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hea_8" to="hea_hee" fromLane="0" toLane="0" via=":hea_11_0" dir="t" state="m"/>
    <connection from=":hea_11" to="hea_hee" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":heb_0" to="heb_hea" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":heb_1" to="heb_hec" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hec_0" to="hec_hee" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hec_1" to="hec_heb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hee_0" to="hee_hec" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hee_1" to="hee_hea" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hef_0" to="hef_s2o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hef_0" to="hef_s2o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hef_2" to="hef_hya" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hem_0" to="hem_re" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hem_0" to="hem_re" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hem_2" to="hem_hea" fromLane="0" toLane="0" via=":hem_11_0" dir="l" state="m"/>
    <connection from=":hem_11" to="hem_hea" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hem_3" to="hem_s2i" fromLane="0" toLane="1" via=":hem_12_0" dir="t" state="m"/>
    <connection from=":hem_12" to="hem_s2i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":hem_4" to="hem_s2i" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hem_5" to="hem_re" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":hem_6" to="hem_hea" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hem_7" to="hem_hea" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hem_8" to="hem_s2i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hem_8" to="hem_s2i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hem_10" to="hem_re" fromLane="0" toLane="1" via=":hem_13_0" dir="t" state="m"/>
    <connection from=":hem_13" to="hem_re" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":hn_0" to="hn_rn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hn_0" to="hn_rn" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hn_2" to="hn_hna" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hna_0" to="hna_hnb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hna_1" to="hna_hn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hna_2" to="hna_hne" fromLane="0" toLane="0" via=":hna_9_0" dir="t" state="m"/>
    <connection from=":hna_9" to="hna_hne" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hna_3" to="hna_hne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hna_4" to="hna_hnb" fromLane="0" toLane="0" via=":hna_10_0" dir="l" state="m"/>
    <connection from=":hna_10" to="hna_hnb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hna_5" to="hna_hn" fromLane="0" toLane="0" via=":hna_11_0" dir="t" state="m"/>
    <connection from=":hna_11" to="hna_hn" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hna_6" to="hna_hn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hna_7" to="hna_hne" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hna_8" to="hna_hnb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hnb_0" to="hnb_hna" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hnb_1" to="hnb_hnc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hnc_0" to="hnc_hnb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hnc_1" to="hnc_hne" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hne_0" to="hne_hnc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hne_1" to="hne_hna" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hs_0" to="hs_hsa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hs_1" to="hs_rs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hs_1" to="hs_rs" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hsa_0" to="hsa_hse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hsa_1" to="hsa_hsb" fromLane="0" toLane="0" via=":hsa_9_0" dir="l" state="m"/>
    <connection from=":hsa_9" to="hsa_hsb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hsa_2" to="hsa_hs" fromLane="0" toLane="0" via=":hsa_10_0" dir="t" state="m"/>
    <connection from=":hsa_10" to="hsa_hs" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hsa_3" to="hsa_hs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hsa_4" to="hsa_hse" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hsa_5" to="hsa_hsb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hsa_6" to="hsa_hsb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hsa_7" to="hsa_hs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hsa_8" to="hsa_hse" fromLane="0" toLane="0" via=":hsa_11_0" dir="t" state="m"/>
    <connection from=":hsa_11" to="hsa_hse" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hsb_0" to="hsb_hsa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hsb_1" to="hsb_hsc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hsc_0" to="hsc_hse" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hsc_1" to="hsc_hsb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hse_0" to="hse_hsc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hse_1" to="hse_hsa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwa_0" to="hwa_hwb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwa_1" to="hwa_hwm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwa_2" to="hwa_hwe" fromLane="0" toLane="0" via=":hwa_9_0" dir="t" state="m"/>
    <connection from=":hwa_9" to="hwa_hwe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hwa_3" to="hwa_hwe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwa_4" to="hwa_hwb" fromLane="0" toLane="0" via=":hwa_10_0" dir="l" state="m"/>
    <connection from=":hwa_10" to="hwa_hwb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwa_5" to="hwa_hwm" fromLane="0" toLane="0" via=":hwa_11_0" dir="t" state="m"/>
    <connection from=":hwa_11" to="hwa_hwm" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hwa_6" to="hwa_hwm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwa_7" to="hwa_hwe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwa_8" to="hwa_hwb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hwb_0" to="hwb_hwa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwb_1" to="hwb_hwc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwc_0" to="hwc_hwb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwc_1" to="hwc_hwe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwe_0" to="hwe_hwc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwe_1" to="hwe_hwa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwf_0" to="hwf_hxa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwf_1" to="hwf_s1o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwf_1" to="hwf_s1o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hwm_0" to="hwm_s1i" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwm_1" to="hwm_rw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":hwm_2" to="hwm_hwa" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hwm_3" to="hwm_hwa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hwm_4" to="hwm_s1i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwm_4" to="hwm_s1i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hwm_6" to="hwm_rw" fromLane="0" toLane="1" via=":hwm_11_0" dir="t" state="m"/>
    <connection from=":hwm_11" to="hwm_rw" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":hwm_7" to="hwm_rw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hwm_7" to="hwm_rw" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hwm_9" to="hwm_hwa" fromLane="0" toLane="0" via=":hwm_12_0" dir="l" state="m"/>
    <connection from=":hwm_12" to="hwm_hwa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hwm_10" to="hwm_s1i" fromLane="0" toLane="1" via=":hwm_13_0" dir="t" state="m"/>
    <connection from=":hwm_13" to="hwm_s1i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":hxa_0" to="hxa_hxe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hxa_1" to="hxa_hxb" fromLane="0" toLane="0" via=":hxa_9_0" dir="l" state="m"/>
    <connection from=":hxa_9" to="hxa_hxb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hxa_2" to="hxa_hwf" fromLane="0" toLane="0" via=":hxa_10_0" dir="t" state="m"/>
    <connection from=":hxa_10" to="hxa_hwf" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hxa_3" to="hxa_hwf" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hxa_4" to="hxa_hxe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hxa_5" to="hxa_hxb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hxa_6" to="hxa_hxb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hxa_7" to="hxa_hwf" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hxa_8" to="hxa_hxe" fromLane="0" toLane="0" via=":hxa_11_0" dir="t" state="m"/>
    <connection from=":hxa_11" to="hxa_hxe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hxb_0" to="hxb_hxc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hxb_1" to="hxb_hxa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hxc_0" to="hxc_hxb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hxc_1" to="hxc_hxe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hxe_0" to="hxe_hxc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hxe_1" to="hxe_hxa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hya_0" to="hya_hef" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hya_1" to="hya_hye" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hya_2" to="hya_hyb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hya_3" to="hya_hyb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hya_4" to="hya_hef" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hya_5" to="hya_hye" fromLane="0" toLane="0" via=":hya_9_0" dir="t" state="m"/>
    <connection from=":hya_9" to="hya_hye" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hya_6" to="hya_hye" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hya_7" to="hya_hyb" fromLane="0" toLane="0" via=":hya_10_0" dir="l" state="m"/>
    <connection from=":hya_10" to="hya_hyb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hya_8" to="hya_hef" fromLane="0" toLane="0" via=":hya_11_0" dir="t" state="m"/>
    <connection from=":hya_11" to="hya_hef" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hyb_0" to="hyb_hya" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hyb_1" to="hyb_hyc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hyc_0" to="hyc_hyb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hyc_1" to="hyc_hye" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hye_0" to="hye_hya" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hye_1" to="hye_hyc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":re_0" to="re_rn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":re_1" to="re_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":re_1" to="re_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":re_3" to="re_rs" fromLane="0" toLane="1" via=":re_18_0" dir="l" state="m"/>
    <connection from=":re_18" to="re_rs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":re_4" to="re_hem" fromLane="0" toLane="1" via=":re_19_0" dir="t" state="m"/>
    <connection from=":re_19" to="re_hem" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":re_5" to="re_hem" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":re_6" to="re_rn" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":re_7" to="re_cD2" fromLane="0" toLane="1" via=":re_20_0" dir="l" state="m"/>
    <connection from=":re_20" to="re_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":re_8" to="re_rs" fromLane="0" toLane="1" via=":re_21_0" dir="t" state="m"/>
    <connection from=":re_21" to="re_rs" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":re_9" to="re_rs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":re_10" to="re_hem" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":re_10" to="re_hem" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":re_12" to="re_rn" fromLane="0" toLane="1" via=":re_22_0" dir="l" state="m"/>
    <connection from=":re_22" to="re_rn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":re_13" to="re_cD2" fromLane="0" toLane="1" via=":re_23_0" dir="t" state="m"/>
    <connection from=":re_23" to="re_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":re_14" to="re_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":re_15" to="re_rs" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":re_16" to="re_hem" fromLane="0" toLane="1" via=":re_24_0" dir="l" state="m"/>
    <connection from=":re_24" to="re_hem" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":re_17" to="re_rn" fromLane="0" toLane="1" via=":re_25_0" dir="t" state="m"/>
    <connection from=":re_25" to="re_rn" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rn_0" to="rn_rw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rn_1" to="rn_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rn_1" to="rn_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rn_3" to="rn_re" fromLane="0" toLane="1" via=":rn_18_0" dir="l" state="m"/>
    <connection from=":rn_18" to="rn_re" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rn_4" to="rn_hn" fromLane="0" toLane="1" via=":rn_19_0" dir="t" state="m"/>
    <connection from=":rn_19" to="rn_hn" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rn_5" to="rn_hn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rn_6" to="rn_rw" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":rn_7" to="rn_cC3" fromLane="0" toLane="1" via=":rn_20_0" dir="l" state="m"/>
    <connection from=":rn_20" to="rn_cC3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rn_8" to="rn_re" fromLane="0" toLane="1" via=":rn_21_0" dir="t" state="m"/>
    <connection from=":rn_21" to="rn_re" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rn_9" to="rn_re" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rn_10" to="rn_hn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rn_10" to="rn_hn" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rn_12" to="rn_rw" fromLane="0" toLane="1" via=":rn_22_0" dir="l" state="m"/>
    <connection from=":rn_22" to="rn_rw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rn_13" to="rn_cC3" fromLane="0" toLane="1" via=":rn_23_0" dir="t" state="m"/>
    <connection from=":rn_23" to="rn_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rn_14" to="rn_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rn_15" to="rn_re" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":rn_16" to="rn_hn" fromLane="0" toLane="1" via=":rn_24_0" dir="l" state="m"/>
    <connection from=":rn_24" to="rn_hn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rn_17" to="rn_rw" fromLane="0" toLane="1" via=":rn_25_0" dir="t" state="m"/>
    <connection from=":rn_25" to="rn_rw" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rs_0" to="rs_rw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rs_1" to="rs_hs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rs_1" to="rs_hs" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rs_3" to="rs_re" fromLane="0" toLane="1" via=":rs_18_0" dir="l" state="m"/>
    <connection from=":rs_18" to="rs_re" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rs_4" to="rs_cB0" fromLane="0" toLane="1" via=":rs_19_0" dir="t" state="m"/>
    <connection from=":rs_19" to="rs_cB0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rs_5" to="rs_cB0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rs_6" to="rs_rw" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":rs_7" to="rs_hs" fromLane="0" toLane="1" via=":rs_20_0" dir="l" state="m"/>
    <connection from=":rs_20" to="rs_hs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rs_8" to="rs_re" fromLane="0" toLane="1" via=":rs_21_0" dir="t" state="m"/>
    <connection from=":rs_21" to="rs_re" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rs_9" to="rs_re" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rs_10" to="rs_cB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rs_10" to="rs_cB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rs_12" to="rs_rw" fromLane="0" toLane="1" via=":rs_22_0" dir="l" state="m"/>
    <connection from=":rs_22" to="rs_rw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rs_13" to="rs_hs" fromLane="0" toLane="1" via=":rs_23_0" dir="t" state="m"/>
    <connection from=":rs_23" to="rs_hs" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rs_14" to="rs_hs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rs_15" to="rs_re" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":rs_16" to="rs_cB0" fromLane="0" toLane="1" via=":rs_24_0" dir="l" state="m"/>
    <connection from=":rs_24" to="rs_cB0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rs_17" to="rs_rw" fromLane="0" toLane="1" via=":rs_25_0" dir="t" state="m"/>
    <connection from=":rs_25" to="rs_rw" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rw_0" to="rw_hwm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rw_1" to="rw_rs" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":rw_2" to="rw_cA1" fromLane="0" toLane="1" via=":rw_18_0" dir="l" state="m"/>
    <connection from=":rw_18" to="rw_cA1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rw_3" to="rw_rn" fromLane="0" toLane="1" via=":rw_19_0" dir="t" state="m"/>
    <connection from=":rw_19" to="rw_rn" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rw_4" to="rw_rn" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rw_5" to="rw_hwm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rw_5" to="rw_hwm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rw_7" to="rw_rs" fromLane="0" toLane="1" via=":rw_20_0" dir="l" state="m"/>
    <connection from=":rw_20" to="rw_rs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rw_8" to="rw_cA1" fromLane="0" toLane="1" via=":rw_21_0" dir="t" state="m"/>
    <connection from=":rw_21" to="rw_cA1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rw_9" to="rw_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rw_10" to="rw_rn" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":rw_11" to="rw_hwm" fromLane="0" toLane="1" via=":rw_22_0" dir="l" state="m"/>
    <connection from=":rw_22" to="rw_hwm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rw_12" to="rw_rs" fromLane="0" toLane="1" via=":rw_23_0" dir="t" state="m"/>
    <connection from=":rw_23" to="rw_rs" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rw_13" to="rw_rs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rw_14" to="rw_cA1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rw_14" to="rw_cA1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rw_16" to="rw_rn" fromLane="0" toLane="1" via=":rw_24_0" dir="l" state="m"/>
    <connection from=":rw_24" to="rw_rn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rw_17" to="rw_hwm" fromLane="0" toLane="1" via=":rw_25_0" dir="t" state="m"/>
    <connection from=":rw_25" to="rw_hwm" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1i_0" to="s1i_s1o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1i_0" to="s1i_s1o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1i_2" to="s1i_hwm" fromLane="0" toLane="1" via=":s1i_8_0" dir="t" state="m"/>
    <connection from=":s1i_8" to="s1i_hwm" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1i_3" to="s1i_hwm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1i_4" to="s1i_s1o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s1i_5" to="s1i_hwm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1i_5" to="s1i_hwm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1i_7" to="s1i_s1o" fromLane="0" toLane="1" via=":s1i_9_0" dir="t" state="m"/>
    <connection from=":s1i_9" to="s1i_s1o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1o_0" to="s1o_hwf" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1o_0" to="s1o_hwf" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1o_2" to="s1o_s1ol0a" fromLane="0" toLane="0" via=":s1o_8_0" dir="l" state="m"/>
    <connection from=":s1o_8" to="s1o_s1ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1o_3" to="s1o_s1i" fromLane="0" toLane="1" via=":s1o_9_0" dir="t" state="m"/>
    <connection from=":s1o_9" to="s1o_s1i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1o_4" to="s1o_s1ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1o_5" to="s1o_s1i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1o_5" to="s1o_s1i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1o_7" to="s1o_hwf" fromLane="0" toLane="1" via=":s1o_10_0" dir="t" state="m"/>
    <connection from=":s1o_10" to="s1o_hwf" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1ol0a_0" to="s1ol0a_s1ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1ol0b_0" to="s1ol0b_s1i" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2i_0" to="s2i_hem" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2i_1" to="s2i_s2o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s2i_2" to="s2i_hem" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2i_2" to="s2i_hem" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2i_4" to="s2i_s2o" fromLane="0" toLane="1" via=":s2i_8_0" dir="t" state="m"/>
    <connection from=":s2i_8" to="s2i_s2o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2i_5" to="s2i_s2o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2i_5" to="s2i_s2o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2i_7" to="s2i_hem" fromLane="0" toLane="1" via=":s2i_9_0" dir="t" state="m"/>
    <connection from=":s2i_9" to="s2i_hem" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2o_0" to="s2o_s2ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2o_1" to="s2o_s2i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2o_1" to="s2o_s2i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2o_3" to="s2o_hef" fromLane="0" toLane="1" via=":s2o_8_0" dir="t" state="m"/>
    <connection from=":s2o_8" to="s2o_hef" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2o_4" to="s2o_hef" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2o_4" to="s2o_hef" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2o_6" to="s2o_s2ol0a" fromLane="0" toLane="0" via=":s2o_9_0" dir="l" state="m"/>
    <connection from=":s2o_9" to="s2o_s2ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2o_7" to="s2o_s2i" fromLane="0" toLane="1" via=":s2o_10_0" dir="t" state="m"/>
    <connection from=":s2o_10" to="s2o_s2i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2ol0a_0" to="s2ol0a_s2ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2ol0b_0" to="s2ol0b_s2i" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
