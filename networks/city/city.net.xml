<?xml version="1.0" encoding="UTF-8"?>

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-6500.00,-6500.00,7500.00,7500.00" origBoundary="-6500.00,-6500.00,7500.00,7500.00" projParameter="!"/>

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
        <lane id=":cA2_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,410.40 -5.15,407.95 -6.20,406.20 -7.95,405.15 -10.40,404.80"/>
    </edge>
    <edge id=":cA2_1" function="internal">
        <lane id=":cA2_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":cA2_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":cA2_3" function="internal">
        <lane id=":cA2_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":cA2_4" function="internal">
        <lane id=":cA2_4_0" index="0" speed="3.65" length="1.44" shape="-1.60,410.40 -0.80,409.20"/>
    </edge>
    <edge id=":cA2_20" function="internal">
        <lane id=":cA2_20_0" index="0" speed="9.26" length="14.34" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":cA2_21" function="internal">
        <lane id=":cA2_21_0" index="0" speed="3.65" length="3.23" shape="-0.80,409.20 0.00,408.80 0.80,409.20 1.60,410.40"/>
    </edge>
    <edge id=":cA2_5" function="internal">
        <lane id=":cA2_5_0" index="0" speed="6.51" length="9.03" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
    </edge>
    <edge id=":cA2_6" function="internal">
        <lane id=":cA2_6_0" index="0" speed="13.89" length="20.80" shape="10.40,404.80 -10.40,404.80"/>
        <lane id=":cA2_6_1" index="1" speed="13.89" length="20.80" shape="10.40,401.60 -10.40,401.60"/>
    </edge>
    <edge id=":cA2_8" function="internal">
        <lane id=":cA2_8_0" index="0" speed="9.26" length="5.01" shape="10.40,401.60 5.44,400.89"/>
    </edge>
    <edge id=":cA2_9" function="internal">
        <lane id=":cA2_9_0" index="0" speed="3.65" length="1.44" shape="10.40,401.60 9.20,400.80"/>
    </edge>
    <edge id=":cA2_22" function="internal">
        <lane id=":cA2_22_0" index="0" speed="9.26" length="14.34" shape="5.44,400.89 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":cA2_23" function="internal">
        <lane id=":cA2_23_0" index="0" speed="3.65" length="3.23" shape="9.20,400.80 8.80,400.00 9.20,399.20 10.40,398.40"/>
    </edge>
    <edge id=":cA2_10" function="internal">
        <lane id=":cA2_10_0" index="0" speed="6.51" length="9.03" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":cA2_11" function="internal">
        <lane id=":cA2_11_0" index="0" speed="13.89" length="20.80" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":cA2_11_1" index="1" speed="13.89" length="20.80" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":cA2_13" function="internal">
        <lane id=":cA2_13_0" index="0" speed="9.26" length="5.01" shape="1.60,389.60 0.89,394.56"/>
    </edge>
    <edge id=":cA2_14" function="internal">
        <lane id=":cA2_14_0" index="0" speed="3.65" length="1.44" shape="1.60,389.60 0.80,390.80"/>
    </edge>
    <edge id=":cA2_24" function="internal">
        <lane id=":cA2_24_0" index="0" speed="9.26" length="14.34" shape="0.89,394.56 0.85,394.85 -1.40,398.60 -5.15,400.85 -10.40,401.60"/>
    </edge>
    <edge id=":cA2_25" function="internal">
        <lane id=":cA2_25_0" index="0" speed="3.65" length="3.23" shape="0.80,390.80 0.00,391.20 -0.80,390.80 -1.60,389.60"/>
    </edge>
    <edge id=":cA2_15" function="internal">
        <lane id=":cA2_15_0" index="0" speed="6.51" length="9.03" shape="-10.40,395.20 -7.95,394.85 -6.20,393.80 -5.15,392.05 -4.80,389.60"/>
    </edge>
    <edge id=":cA2_16" function="internal">
        <lane id=":cA2_16_0" index="0" speed="13.89" length="20.80" shape="-10.40,395.20 10.40,395.20"/>
        <lane id=":cA2_16_1" index="1" speed="13.89" length="20.80" shape="-10.40,398.40 10.40,398.40"/>
    </edge>
    <edge id=":cA2_18" function="internal">
        <lane id=":cA2_18_0" index="0" speed="9.26" length="5.01" shape="-10.40,398.40 -5.44,399.11"/>
    </edge>
    <edge id=":cA2_19" function="internal">
        <lane id=":cA2_19_0" index="0" speed="3.65" length="1.44" shape="-10.40,398.40 -9.20,399.20"/>
    </edge>
    <edge id=":cA2_26" function="internal">
        <lane id=":cA2_26_0" index="0" speed="9.26" length="14.34" shape="-5.44,399.11 -5.15,399.15 -1.40,401.40 0.85,405.15 1.60,410.40"/>
    </edge>
    <edge id=":cA2_27" function="internal">
        <lane id=":cA2_27_0" index="0" speed="3.65" length="3.23" shape="-9.20,399.20 -8.80,400.00 -9.20,400.80 -10.40,401.60"/>
    </edge>
    <edge id=":cA3_0" function="internal">
        <lane id=":cA3_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,610.40 -5.15,607.95 -6.20,606.20 -7.95,605.15 -10.40,604.80"/>
    </edge>
    <edge id=":cA3_1" function="internal">
        <lane id=":cA3_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,610.40 -4.80,589.60"/>
        <lane id=":cA3_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,610.40 -1.60,589.60"/>
    </edge>
    <edge id=":cA3_3" function="internal">
        <lane id=":cA3_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,610.40 -0.89,605.44"/>
    </edge>
    <edge id=":cA3_4" function="internal">
        <lane id=":cA3_4_0" index="0" speed="3.65" length="1.44" shape="-1.60,610.40 -0.80,609.20"/>
    </edge>
    <edge id=":cA3_20" function="internal">
        <lane id=":cA3_20_0" index="0" speed="9.26" length="14.34" shape="-0.89,605.44 -0.85,605.15 1.40,601.40 5.15,599.15 10.40,598.40"/>
    </edge>
    <edge id=":cA3_21" function="internal">
        <lane id=":cA3_21_0" index="0" speed="3.65" length="3.23" shape="-0.80,609.20 0.00,608.80 0.80,609.20 1.60,610.40"/>
    </edge>
    <edge id=":cA3_5" function="internal">
        <lane id=":cA3_5_0" index="0" speed="6.51" length="9.03" shape="10.40,604.80 7.95,605.15 6.20,606.20 5.15,607.95 4.80,610.40"/>
    </edge>
    <edge id=":cA3_6" function="internal">
        <lane id=":cA3_6_0" index="0" speed="13.89" length="20.80" shape="10.40,604.80 -10.40,604.80"/>
        <lane id=":cA3_6_1" index="1" speed="13.89" length="20.80" shape="10.40,601.60 -10.40,601.60"/>
    </edge>
    <edge id=":cA3_8" function="internal">
        <lane id=":cA3_8_0" index="0" speed="9.26" length="5.01" shape="10.40,601.60 5.44,600.89"/>
    </edge>
    <edge id=":cA3_9" function="internal">
        <lane id=":cA3_9_0" index="0" speed="3.65" length="1.44" shape="10.40,601.60 9.20,600.80"/>
    </edge>
    <edge id=":cA3_22" function="internal">
        <lane id=":cA3_22_0" index="0" speed="9.26" length="14.34" shape="5.44,600.89 5.15,600.85 1.40,598.60 -0.85,594.85 -1.60,589.60"/>
    </edge>
    <edge id=":cA3_23" function="internal">
        <lane id=":cA3_23_0" index="0" speed="3.65" length="3.23" shape="9.20,600.80 8.80,600.00 9.20,599.20 10.40,598.40"/>
    </edge>
    <edge id=":cA3_10" function="internal">
        <lane id=":cA3_10_0" index="0" speed="6.51" length="9.03" shape="4.80,589.60 5.15,592.05 6.20,593.80 7.95,594.85 10.40,595.20"/>
    </edge>
    <edge id=":cA3_11" function="internal">
        <lane id=":cA3_11_0" index="0" speed="13.89" length="20.80" shape="4.80,589.60 4.80,610.40"/>
        <lane id=":cA3_11_1" index="1" speed="13.89" length="20.80" shape="1.60,589.60 1.60,610.40"/>
    </edge>
    <edge id=":cA3_13" function="internal">
        <lane id=":cA3_13_0" index="0" speed="9.26" length="5.01" shape="1.60,589.60 0.89,594.56"/>
    </edge>
    <edge id=":cA3_14" function="internal">
        <lane id=":cA3_14_0" index="0" speed="3.65" length="1.44" shape="1.60,589.60 0.80,590.80"/>
    </edge>
    <edge id=":cA3_24" function="internal">
        <lane id=":cA3_24_0" index="0" speed="9.26" length="14.34" shape="0.89,594.56 0.85,594.85 -1.40,598.60 -5.15,600.85 -10.40,601.60"/>
    </edge>
    <edge id=":cA3_25" function="internal">
        <lane id=":cA3_25_0" index="0" speed="3.65" length="3.23" shape="0.80,590.80 0.00,591.20 -0.80,590.80 -1.60,589.60"/>
    </edge>
    <edge id=":cA3_15" function="internal">
        <lane id=":cA3_15_0" index="0" speed="6.51" length="9.03" shape="-10.40,595.20 -7.95,594.85 -6.20,593.80 -5.15,592.05 -4.80,589.60"/>
    </edge>
    <edge id=":cA3_16" function="internal">
        <lane id=":cA3_16_0" index="0" speed="13.89" length="20.80" shape="-10.40,595.20 10.40,595.20"/>
        <lane id=":cA3_16_1" index="1" speed="13.89" length="20.80" shape="-10.40,598.40 10.40,598.40"/>
    </edge>
    <edge id=":cA3_18" function="internal">
        <lane id=":cA3_18_0" index="0" speed="9.26" length="5.01" shape="-10.40,598.40 -5.44,599.11"/>
    </edge>
    <edge id=":cA3_19" function="internal">
        <lane id=":cA3_19_0" index="0" speed="3.65" length="1.44" shape="-10.40,598.40 -9.20,599.20"/>
    </edge>
    <edge id=":cA3_26" function="internal">
        <lane id=":cA3_26_0" index="0" speed="9.26" length="14.34" shape="-5.44,599.11 -5.15,599.15 -1.40,601.40 0.85,605.15 1.60,610.40"/>
    </edge>
    <edge id=":cA3_27" function="internal">
        <lane id=":cA3_27_0" index="0" speed="3.65" length="3.23" shape="-9.20,599.20 -8.80,600.00 -9.20,600.80 -10.40,601.60"/>
    </edge>
    <edge id=":cA4_0" function="internal">
        <lane id=":cA4_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,810.40 -5.15,807.95 -6.20,806.20 -7.95,805.15 -10.40,804.80"/>
    </edge>
    <edge id=":cA4_1" function="internal">
        <lane id=":cA4_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,810.40 -4.80,789.60"/>
        <lane id=":cA4_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,810.40 -1.60,789.60"/>
    </edge>
    <edge id=":cA4_3" function="internal">
        <lane id=":cA4_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,810.40 -0.89,805.44"/>
    </edge>
    <edge id=":cA4_4" function="internal">
        <lane id=":cA4_4_0" index="0" speed="3.65" length="1.44" shape="-1.60,810.40 -0.80,809.20"/>
    </edge>
    <edge id=":cA4_20" function="internal">
        <lane id=":cA4_20_0" index="0" speed="9.26" length="14.34" shape="-0.89,805.44 -0.85,805.15 1.40,801.40 5.15,799.15 10.40,798.40"/>
    </edge>
    <edge id=":cA4_21" function="internal">
        <lane id=":cA4_21_0" index="0" speed="3.65" length="3.23" shape="-0.80,809.20 0.00,808.80 0.80,809.20 1.60,810.40"/>
    </edge>
    <edge id=":cA4_5" function="internal">
        <lane id=":cA4_5_0" index="0" speed="6.51" length="9.03" shape="10.40,804.80 7.95,805.15 6.20,806.20 5.15,807.95 4.80,810.40"/>
    </edge>
    <edge id=":cA4_6" function="internal">
        <lane id=":cA4_6_0" index="0" speed="13.89" length="20.80" shape="10.40,804.80 -10.40,804.80"/>
        <lane id=":cA4_6_1" index="1" speed="13.89" length="20.80" shape="10.40,801.60 -10.40,801.60"/>
    </edge>
    <edge id=":cA4_8" function="internal">
        <lane id=":cA4_8_0" index="0" speed="9.26" length="5.01" shape="10.40,801.60 5.44,800.89"/>
    </edge>
    <edge id=":cA4_9" function="internal">
        <lane id=":cA4_9_0" index="0" speed="3.65" length="1.44" shape="10.40,801.60 9.20,800.80"/>
    </edge>
    <edge id=":cA4_22" function="internal">
        <lane id=":cA4_22_0" index="0" speed="9.26" length="14.34" shape="5.44,800.89 5.15,800.85 1.40,798.60 -0.85,794.85 -1.60,789.60"/>
    </edge>
    <edge id=":cA4_23" function="internal">
        <lane id=":cA4_23_0" index="0" speed="3.65" length="3.23" shape="9.20,800.80 8.80,800.00 9.20,799.20 10.40,798.40"/>
    </edge>
    <edge id=":cA4_10" function="internal">
        <lane id=":cA4_10_0" index="0" speed="6.51" length="9.03" shape="4.80,789.60 5.15,792.05 6.20,793.80 7.95,794.85 10.40,795.20"/>
    </edge>
    <edge id=":cA4_11" function="internal">
        <lane id=":cA4_11_0" index="0" speed="13.89" length="20.80" shape="4.80,789.60 4.80,810.40"/>
        <lane id=":cA4_11_1" index="1" speed="13.89" length="20.80" shape="1.60,789.60 1.60,810.40"/>
    </edge>
    <edge id=":cA4_13" function="internal">
        <lane id=":cA4_13_0" index="0" speed="9.26" length="5.01" shape="1.60,789.60 0.89,794.56"/>
    </edge>
    <edge id=":cA4_14" function="internal">
        <lane id=":cA4_14_0" index="0" speed="3.65" length="1.44" shape="1.60,789.60 0.80,790.80"/>
    </edge>
    <edge id=":cA4_24" function="internal">
        <lane id=":cA4_24_0" index="0" speed="9.26" length="14.34" shape="0.89,794.56 0.85,794.85 -1.40,798.60 -5.15,800.85 -10.40,801.60"/>
    </edge>
    <edge id=":cA4_25" function="internal">
        <lane id=":cA4_25_0" index="0" speed="3.65" length="3.23" shape="0.80,790.80 0.00,791.20 -0.80,790.80 -1.60,789.60"/>
    </edge>
    <edge id=":cA4_15" function="internal">
        <lane id=":cA4_15_0" index="0" speed="6.51" length="9.03" shape="-10.40,795.20 -7.95,794.85 -6.20,793.80 -5.15,792.05 -4.80,789.60"/>
    </edge>
    <edge id=":cA4_16" function="internal">
        <lane id=":cA4_16_0" index="0" speed="13.89" length="20.80" shape="-10.40,795.20 10.40,795.20"/>
        <lane id=":cA4_16_1" index="1" speed="13.89" length="20.80" shape="-10.40,798.40 10.40,798.40"/>
    </edge>
    <edge id=":cA4_18" function="internal">
        <lane id=":cA4_18_0" index="0" speed="9.26" length="5.01" shape="-10.40,798.40 -5.44,799.11"/>
    </edge>
    <edge id=":cA4_19" function="internal">
        <lane id=":cA4_19_0" index="0" speed="3.65" length="1.44" shape="-10.40,798.40 -9.20,799.20"/>
    </edge>
    <edge id=":cA4_26" function="internal">
        <lane id=":cA4_26_0" index="0" speed="9.26" length="14.34" shape="-5.44,799.11 -5.15,799.15 -1.40,801.40 0.85,805.15 1.60,810.40"/>
    </edge>
    <edge id=":cA4_27" function="internal">
        <lane id=":cA4_27_0" index="0" speed="3.65" length="3.23" shape="-9.20,799.20 -8.80,800.00 -9.20,800.80 -10.40,801.60"/>
    </edge>
    <edge id=":cA5_0" function="internal">
        <lane id=":cA5_0_0" index="0" speed="8.96" length="18.06" shape="6.40,1004.80 1.50,1004.10 -2.00,1002.00 -4.10,998.50 -4.80,993.60"/>
        <lane id=":cA5_0_1" index="1" speed="7.66" length="12.90" shape="6.40,1001.60 2.90,1001.10 0.40,999.60 -1.10,997.10 -1.60,993.60"/>
    </edge>
    <edge id=":cA5_2" function="internal">
        <lane id=":cA5_2_0" index="0" speed="3.90" length="2.58" shape="4.80,993.60 4.90,994.30 5.20,994.80 5.70,995.10 6.40,995.20"/>
        <lane id=":cA5_2_1" index="1" speed="6.08" length="7.74" shape="1.60,993.60 1.90,995.70 2.80,997.20 4.30,998.10 6.40,998.40"/>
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
        <lane id=":cB3_0_0" index="0" speed="6.51" length="9.03" shape="195.20,610.40 194.85,607.95 193.80,606.20 192.05,605.15 189.60,604.80"/>
    </edge>
    <edge id=":cB3_1" function="internal">
        <lane id=":cB3_1_0" index="0" speed="13.89" length="20.80" shape="195.20,610.40 195.20,589.60"/>
        <lane id=":cB3_1_1" index="1" speed="13.89" length="20.80" shape="198.40,610.40 198.40,589.60"/>
    </edge>
    <edge id=":cB3_3" function="internal">
        <lane id=":cB3_3_0" index="0" speed="9.26" length="5.01" shape="198.40,610.40 199.11,605.44"/>
    </edge>
    <edge id=":cB3_4" function="internal">
        <lane id=":cB3_4_0" index="0" speed="3.65" length="1.44" shape="198.40,610.40 199.20,609.20"/>
    </edge>
    <edge id=":cB3_20" function="internal">
        <lane id=":cB3_20_0" index="0" speed="9.26" length="14.34" shape="199.11,605.44 199.15,605.15 201.40,601.40 205.15,599.15 210.40,598.40"/>
    </edge>
    <edge id=":cB3_21" function="internal">
        <lane id=":cB3_21_0" index="0" speed="3.65" length="3.23" shape="199.20,609.20 200.00,608.80 200.80,609.20 201.60,610.40"/>
    </edge>
    <edge id=":cB3_5" function="internal">
        <lane id=":cB3_5_0" index="0" speed="6.51" length="9.03" shape="210.40,604.80 207.95,605.15 206.20,606.20 205.15,607.95 204.80,610.40"/>
    </edge>
    <edge id=":cB3_6" function="internal">
        <lane id=":cB3_6_0" index="0" speed="13.89" length="20.80" shape="210.40,604.80 189.60,604.80"/>
        <lane id=":cB3_6_1" index="1" speed="13.89" length="20.80" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":cB3_8" function="internal">
        <lane id=":cB3_8_0" index="0" speed="9.26" length="5.01" shape="210.40,601.60 205.44,600.89"/>
    </edge>
    <edge id=":cB3_9" function="internal">
        <lane id=":cB3_9_0" index="0" speed="3.65" length="1.44" shape="210.40,601.60 209.20,600.80"/>
    </edge>
    <edge id=":cB3_22" function="internal">
        <lane id=":cB3_22_0" index="0" speed="9.26" length="14.34" shape="205.44,600.89 205.15,600.85 201.40,598.60 199.15,594.85 198.40,589.60"/>
    </edge>
    <edge id=":cB3_23" function="internal">
        <lane id=":cB3_23_0" index="0" speed="3.65" length="3.23" shape="209.20,600.80 208.80,600.00 209.20,599.20 210.40,598.40"/>
    </edge>
    <edge id=":cB3_10" function="internal">
        <lane id=":cB3_10_0" index="0" speed="6.51" length="9.03" shape="204.80,589.60 205.15,592.05 206.20,593.80 207.95,594.85 210.40,595.20"/>
    </edge>
    <edge id=":cB3_11" function="internal">
        <lane id=":cB3_11_0" index="0" speed="13.89" length="20.80" shape="204.80,589.60 204.80,610.40"/>
        <lane id=":cB3_11_1" index="1" speed="13.89" length="20.80" shape="201.60,589.60 201.60,610.40"/>
    </edge>
    <edge id=":cB3_13" function="internal">
        <lane id=":cB3_13_0" index="0" speed="9.26" length="5.01" shape="201.60,589.60 200.89,594.56"/>
    </edge>
    <edge id=":cB3_14" function="internal">
        <lane id=":cB3_14_0" index="0" speed="3.65" length="1.44" shape="201.60,589.60 200.80,590.80"/>
    </edge>
    <edge id=":cB3_24" function="internal">
        <lane id=":cB3_24_0" index="0" speed="9.26" length="14.34" shape="200.89,594.56 200.85,594.85 198.60,598.60 194.85,600.85 189.60,601.60"/>
    </edge>
    <edge id=":cB3_25" function="internal">
        <lane id=":cB3_25_0" index="0" speed="3.65" length="3.23" shape="200.80,590.80 200.00,591.20 199.20,590.80 198.40,589.60"/>
    </edge>
    <edge id=":cB3_15" function="internal">
        <lane id=":cB3_15_0" index="0" speed="6.51" length="9.03" shape="189.60,595.20 192.05,594.85 193.80,593.80 194.85,592.05 195.20,589.60"/>
    </edge>
    <edge id=":cB3_16" function="internal">
        <lane id=":cB3_16_0" index="0" speed="13.89" length="20.80" shape="189.60,595.20 210.40,595.20"/>
        <lane id=":cB3_16_1" index="1" speed="13.89" length="20.80" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":cB3_18" function="internal">
        <lane id=":cB3_18_0" index="0" speed="9.26" length="5.01" shape="189.60,598.40 194.56,599.11"/>
    </edge>
    <edge id=":cB3_19" function="internal">
        <lane id=":cB3_19_0" index="0" speed="3.65" length="1.44" shape="189.60,598.40 190.80,599.20"/>
    </edge>
    <edge id=":cB3_26" function="internal">
        <lane id=":cB3_26_0" index="0" speed="9.26" length="14.34" shape="194.56,599.11 194.85,599.15 198.60,601.40 200.85,605.15 201.60,610.40"/>
    </edge>
    <edge id=":cB3_27" function="internal">
        <lane id=":cB3_27_0" index="0" speed="3.65" length="3.23" shape="190.80,599.20 191.20,600.00 190.80,600.80 189.60,601.60"/>
    </edge>
    <edge id=":cB4_0" function="internal">
        <lane id=":cB4_0_0" index="0" speed="6.51" length="9.03" shape="195.20,810.40 194.85,807.95 193.80,806.20 192.05,805.15 189.60,804.80"/>
    </edge>
    <edge id=":cB4_1" function="internal">
        <lane id=":cB4_1_0" index="0" speed="13.89" length="20.80" shape="195.20,810.40 195.20,789.60"/>
        <lane id=":cB4_1_1" index="1" speed="13.89" length="20.80" shape="198.40,810.40 198.40,789.60"/>
    </edge>
    <edge id=":cB4_3" function="internal">
        <lane id=":cB4_3_0" index="0" speed="9.26" length="5.01" shape="198.40,810.40 199.11,805.44"/>
    </edge>
    <edge id=":cB4_4" function="internal">
        <lane id=":cB4_4_0" index="0" speed="3.65" length="1.44" shape="198.40,810.40 199.20,809.20"/>
    </edge>
    <edge id=":cB4_20" function="internal">
        <lane id=":cB4_20_0" index="0" speed="9.26" length="14.34" shape="199.11,805.44 199.15,805.15 201.40,801.40 205.15,799.15 210.40,798.40"/>
    </edge>
    <edge id=":cB4_21" function="internal">
        <lane id=":cB4_21_0" index="0" speed="3.65" length="3.23" shape="199.20,809.20 200.00,808.80 200.80,809.20 201.60,810.40"/>
    </edge>
    <edge id=":cB4_5" function="internal">
        <lane id=":cB4_5_0" index="0" speed="6.51" length="9.03" shape="210.40,804.80 207.95,805.15 206.20,806.20 205.15,807.95 204.80,810.40"/>
    </edge>
    <edge id=":cB4_6" function="internal">
        <lane id=":cB4_6_0" index="0" speed="13.89" length="20.80" shape="210.40,804.80 189.60,804.80"/>
        <lane id=":cB4_6_1" index="1" speed="13.89" length="20.80" shape="210.40,801.60 189.60,801.60"/>
    </edge>
    <edge id=":cB4_8" function="internal">
        <lane id=":cB4_8_0" index="0" speed="9.26" length="5.01" shape="210.40,801.60 205.44,800.89"/>
    </edge>
    <edge id=":cB4_9" function="internal">
        <lane id=":cB4_9_0" index="0" speed="3.65" length="1.44" shape="210.40,801.60 209.20,800.80"/>
    </edge>
    <edge id=":cB4_22" function="internal">
        <lane id=":cB4_22_0" index="0" speed="9.26" length="14.34" shape="205.44,800.89 205.15,800.85 201.40,798.60 199.15,794.85 198.40,789.60"/>
    </edge>
    <edge id=":cB4_23" function="internal">
        <lane id=":cB4_23_0" index="0" speed="3.65" length="3.23" shape="209.20,800.80 208.80,800.00 209.20,799.20 210.40,798.40"/>
    </edge>
    <edge id=":cB4_10" function="internal">
        <lane id=":cB4_10_0" index="0" speed="6.51" length="9.03" shape="204.80,789.60 205.15,792.05 206.20,793.80 207.95,794.85 210.40,795.20"/>
    </edge>
    <edge id=":cB4_11" function="internal">
        <lane id=":cB4_11_0" index="0" speed="13.89" length="20.80" shape="204.80,789.60 204.80,810.40"/>
        <lane id=":cB4_11_1" index="1" speed="13.89" length="20.80" shape="201.60,789.60 201.60,810.40"/>
    </edge>
    <edge id=":cB4_13" function="internal">
        <lane id=":cB4_13_0" index="0" speed="9.26" length="5.01" shape="201.60,789.60 200.89,794.56"/>
    </edge>
    <edge id=":cB4_14" function="internal">
        <lane id=":cB4_14_0" index="0" speed="3.65" length="1.44" shape="201.60,789.60 200.80,790.80"/>
    </edge>
    <edge id=":cB4_24" function="internal">
        <lane id=":cB4_24_0" index="0" speed="9.26" length="14.34" shape="200.89,794.56 200.85,794.85 198.60,798.60 194.85,800.85 189.60,801.60"/>
    </edge>
    <edge id=":cB4_25" function="internal">
        <lane id=":cB4_25_0" index="0" speed="3.65" length="3.23" shape="200.80,790.80 200.00,791.20 199.20,790.80 198.40,789.60"/>
    </edge>
    <edge id=":cB4_15" function="internal">
        <lane id=":cB4_15_0" index="0" speed="6.51" length="9.03" shape="189.60,795.20 192.05,794.85 193.80,793.80 194.85,792.05 195.20,789.60"/>
    </edge>
    <edge id=":cB4_16" function="internal">
        <lane id=":cB4_16_0" index="0" speed="13.89" length="20.80" shape="189.60,795.20 210.40,795.20"/>
        <lane id=":cB4_16_1" index="1" speed="13.89" length="20.80" shape="189.60,798.40 210.40,798.40"/>
    </edge>
    <edge id=":cB4_18" function="internal">
        <lane id=":cB4_18_0" index="0" speed="9.26" length="5.01" shape="189.60,798.40 194.56,799.11"/>
    </edge>
    <edge id=":cB4_19" function="internal">
        <lane id=":cB4_19_0" index="0" speed="3.65" length="1.44" shape="189.60,798.40 190.80,799.20"/>
    </edge>
    <edge id=":cB4_26" function="internal">
        <lane id=":cB4_26_0" index="0" speed="9.26" length="14.34" shape="194.56,799.11 194.85,799.15 198.60,801.40 200.85,805.15 201.60,810.40"/>
    </edge>
    <edge id=":cB4_27" function="internal">
        <lane id=":cB4_27_0" index="0" speed="3.65" length="3.23" shape="190.80,799.20 191.20,800.00 190.80,800.80 189.60,801.60"/>
    </edge>
    <edge id=":cB5_0" function="internal">
        <lane id=":cB5_0_0" index="0" speed="6.51" length="9.03" shape="195.20,1010.40 194.85,1007.95 193.80,1006.20 192.05,1005.15 189.60,1004.80"/>
    </edge>
    <edge id=":cB5_1" function="internal">
        <lane id=":cB5_1_0" index="0" speed="13.89" length="20.80" shape="195.20,1010.40 195.20,989.60"/>
        <lane id=":cB5_1_1" index="1" speed="13.89" length="20.80" shape="198.40,1010.40 198.40,989.60"/>
    </edge>
    <edge id=":cB5_3" function="internal">
        <lane id=":cB5_3_0" index="0" speed="9.26" length="5.01" shape="198.40,1010.40 199.11,1005.44"/>
    </edge>
    <edge id=":cB5_4" function="internal">
        <lane id=":cB5_4_0" index="0" speed="3.65" length="1.44" shape="198.40,1010.40 199.20,1009.20"/>
    </edge>
    <edge id=":cB5_20" function="internal">
        <lane id=":cB5_20_0" index="0" speed="9.26" length="14.34" shape="199.11,1005.44 199.15,1005.15 201.40,1001.40 205.15,999.15 210.40,998.40"/>
    </edge>
    <edge id=":cB5_21" function="internal">
        <lane id=":cB5_21_0" index="0" speed="3.65" length="3.23" shape="199.20,1009.20 200.00,1008.80 200.80,1009.20 201.60,1010.40"/>
    </edge>
    <edge id=":cB5_5" function="internal">
        <lane id=":cB5_5_0" index="0" speed="6.51" length="9.03" shape="210.40,1004.80 207.95,1005.15 206.20,1006.20 205.15,1007.95 204.80,1010.40"/>
    </edge>
    <edge id=":cB5_6" function="internal">
        <lane id=":cB5_6_0" index="0" speed="13.89" length="20.80" shape="210.40,1004.80 189.60,1004.80"/>
        <lane id=":cB5_6_1" index="1" speed="13.89" length="20.80" shape="210.40,1001.60 189.60,1001.60"/>
    </edge>
    <edge id=":cB5_8" function="internal">
        <lane id=":cB5_8_0" index="0" speed="9.26" length="5.01" shape="210.40,1001.60 205.44,1000.89"/>
    </edge>
    <edge id=":cB5_9" function="internal">
        <lane id=":cB5_9_0" index="0" speed="3.65" length="1.44" shape="210.40,1001.60 209.20,1000.80"/>
    </edge>
    <edge id=":cB5_22" function="internal">
        <lane id=":cB5_22_0" index="0" speed="9.26" length="14.34" shape="205.44,1000.89 205.15,1000.85 201.40,998.60 199.15,994.85 198.40,989.60"/>
    </edge>
    <edge id=":cB5_23" function="internal">
        <lane id=":cB5_23_0" index="0" speed="3.65" length="3.23" shape="209.20,1000.80 208.80,1000.00 209.20,999.20 210.40,998.40"/>
    </edge>
    <edge id=":cB5_10" function="internal">
        <lane id=":cB5_10_0" index="0" speed="6.51" length="9.03" shape="204.80,989.60 205.15,992.05 206.20,993.80 207.95,994.85 210.40,995.20"/>
    </edge>
    <edge id=":cB5_11" function="internal">
        <lane id=":cB5_11_0" index="0" speed="13.89" length="20.80" shape="204.80,989.60 204.80,1010.40"/>
        <lane id=":cB5_11_1" index="1" speed="13.89" length="20.80" shape="201.60,989.60 201.60,1010.40"/>
    </edge>
    <edge id=":cB5_13" function="internal">
        <lane id=":cB5_13_0" index="0" speed="9.26" length="5.01" shape="201.60,989.60 200.89,994.56"/>
    </edge>
    <edge id=":cB5_14" function="internal">
        <lane id=":cB5_14_0" index="0" speed="3.65" length="1.44" shape="201.60,989.60 200.80,990.80"/>
    </edge>
    <edge id=":cB5_24" function="internal">
        <lane id=":cB5_24_0" index="0" speed="9.26" length="14.34" shape="200.89,994.56 200.85,994.85 198.60,998.60 194.85,1000.85 189.60,1001.60"/>
    </edge>
    <edge id=":cB5_25" function="internal">
        <lane id=":cB5_25_0" index="0" speed="3.65" length="3.23" shape="200.80,990.80 200.00,991.20 199.20,990.80 198.40,989.60"/>
    </edge>
    <edge id=":cB5_15" function="internal">
        <lane id=":cB5_15_0" index="0" speed="6.51" length="9.03" shape="189.60,995.20 192.05,994.85 193.80,993.80 194.85,992.05 195.20,989.60"/>
    </edge>
    <edge id=":cB5_16" function="internal">
        <lane id=":cB5_16_0" index="0" speed="13.89" length="20.80" shape="189.60,995.20 210.40,995.20"/>
        <lane id=":cB5_16_1" index="1" speed="13.89" length="20.80" shape="189.60,998.40 210.40,998.40"/>
    </edge>
    <edge id=":cB5_18" function="internal">
        <lane id=":cB5_18_0" index="0" speed="9.26" length="5.01" shape="189.60,998.40 194.56,999.11"/>
    </edge>
    <edge id=":cB5_19" function="internal">
        <lane id=":cB5_19_0" index="0" speed="3.65" length="1.44" shape="189.60,998.40 190.80,999.20"/>
    </edge>
    <edge id=":cB5_26" function="internal">
        <lane id=":cB5_26_0" index="0" speed="9.26" length="14.34" shape="194.56,999.11 194.85,999.15 198.60,1001.40 200.85,1005.15 201.60,1010.40"/>
    </edge>
    <edge id=":cB5_27" function="internal">
        <lane id=":cB5_27_0" index="0" speed="3.65" length="3.23" shape="190.80,999.20 191.20,1000.00 190.80,1000.80 189.60,1001.60"/>
    </edge>
    <edge id=":cC0_0" function="internal">
        <lane id=":cC0_0_0" index="0" speed="6.51" length="9.03" shape="395.20,10.40 394.85,7.95 393.80,6.20 392.05,5.15 389.60,4.80"/>
    </edge>
    <edge id=":cC0_1" function="internal">
        <lane id=":cC0_1_0" index="0" speed="13.89" length="20.80" shape="395.20,10.40 395.20,-10.40"/>
        <lane id=":cC0_1_1" index="1" speed="13.89" length="20.80" shape="398.40,10.40 398.40,-10.40"/>
    </edge>
    <edge id=":cC0_3" function="internal">
        <lane id=":cC0_3_0" index="0" speed="9.26" length="5.01" shape="398.40,10.40 399.11,5.44"/>
    </edge>
    <edge id=":cC0_4" function="internal">
        <lane id=":cC0_4_0" index="0" speed="3.65" length="1.44" shape="398.40,10.40 399.20,9.20"/>
    </edge>
    <edge id=":cC0_20" function="internal">
        <lane id=":cC0_20_0" index="0" speed="9.26" length="14.34" shape="399.11,5.44 399.15,5.15 401.40,1.40 405.15,-0.85 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_21" function="internal">
        <lane id=":cC0_21_0" index="0" speed="3.65" length="3.23" shape="399.20,9.20 400.00,8.80 400.80,9.20 401.60,10.40"/>
    </edge>
    <edge id=":cC0_5" function="internal">
        <lane id=":cC0_5_0" index="0" speed="6.51" length="9.03" shape="410.40,4.80 407.95,5.15 406.20,6.20 405.15,7.95 404.80,10.40"/>
    </edge>
    <edge id=":cC0_6" function="internal">
        <lane id=":cC0_6_0" index="0" speed="13.89" length="20.80" shape="410.40,4.80 389.60,4.80"/>
        <lane id=":cC0_6_1" index="1" speed="13.89" length="20.80" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":cC0_8" function="internal">
        <lane id=":cC0_8_0" index="0" speed="9.26" length="5.01" shape="410.40,1.60 405.44,0.89"/>
    </edge>
    <edge id=":cC0_9" function="internal">
        <lane id=":cC0_9_0" index="0" speed="3.65" length="1.44" shape="410.40,1.60 409.20,0.80"/>
    </edge>
    <edge id=":cC0_22" function="internal">
        <lane id=":cC0_22_0" index="0" speed="9.26" length="14.34" shape="405.44,0.89 405.15,0.85 401.40,-1.40 399.15,-5.15 398.40,-10.40"/>
    </edge>
    <edge id=":cC0_23" function="internal">
        <lane id=":cC0_23_0" index="0" speed="3.65" length="3.23" shape="409.20,0.80 408.80,0.00 409.20,-0.80 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_10" function="internal">
        <lane id=":cC0_10_0" index="0" speed="6.51" length="9.03" shape="404.80,-10.40 405.15,-7.95 406.20,-6.20 407.95,-5.15 410.40,-4.80"/>
    </edge>
    <edge id=":cC0_11" function="internal">
        <lane id=":cC0_11_0" index="0" speed="13.89" length="20.80" shape="404.80,-10.40 404.80,10.40"/>
        <lane id=":cC0_11_1" index="1" speed="13.89" length="20.80" shape="401.60,-10.40 401.60,10.40"/>
    </edge>
    <edge id=":cC0_13" function="internal">
        <lane id=":cC0_13_0" index="0" speed="9.26" length="5.01" shape="401.60,-10.40 400.89,-5.44"/>
    </edge>
    <edge id=":cC0_14" function="internal">
        <lane id=":cC0_14_0" index="0" speed="3.65" length="1.44" shape="401.60,-10.40 400.80,-9.20"/>
    </edge>
    <edge id=":cC0_24" function="internal">
        <lane id=":cC0_24_0" index="0" speed="9.26" length="14.34" shape="400.89,-5.44 400.85,-5.15 398.60,-1.40 394.85,0.85 389.60,1.60"/>
    </edge>
    <edge id=":cC0_25" function="internal">
        <lane id=":cC0_25_0" index="0" speed="3.65" length="3.23" shape="400.80,-9.20 400.00,-8.80 399.20,-9.20 398.40,-10.40"/>
    </edge>
    <edge id=":cC0_15" function="internal">
        <lane id=":cC0_15_0" index="0" speed="6.51" length="9.03" shape="389.60,-4.80 392.05,-5.15 393.80,-6.20 394.85,-7.95 395.20,-10.40"/>
    </edge>
    <edge id=":cC0_16" function="internal">
        <lane id=":cC0_16_0" index="0" speed="13.89" length="20.80" shape="389.60,-4.80 410.40,-4.80"/>
        <lane id=":cC0_16_1" index="1" speed="13.89" length="20.80" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":cC0_18" function="internal">
        <lane id=":cC0_18_0" index="0" speed="9.26" length="5.01" shape="389.60,-1.60 394.56,-0.89"/>
    </edge>
    <edge id=":cC0_19" function="internal">
        <lane id=":cC0_19_0" index="0" speed="3.65" length="1.44" shape="389.60,-1.60 390.80,-0.80"/>
    </edge>
    <edge id=":cC0_26" function="internal">
        <lane id=":cC0_26_0" index="0" speed="9.26" length="14.34" shape="394.56,-0.89 394.85,-0.85 398.60,1.40 400.85,5.15 401.60,10.40"/>
    </edge>
    <edge id=":cC0_27" function="internal">
        <lane id=":cC0_27_0" index="0" speed="3.65" length="3.23" shape="390.80,-0.80 391.20,0.00 390.80,0.80 389.60,1.60"/>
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
    <edge id=":cC4_0" function="internal">
        <lane id=":cC4_0_0" index="0" speed="6.51" length="9.03" shape="395.20,810.40 394.85,807.95 393.80,806.20 392.05,805.15 389.60,804.80"/>
    </edge>
    <edge id=":cC4_1" function="internal">
        <lane id=":cC4_1_0" index="0" speed="13.89" length="20.80" shape="395.20,810.40 395.20,789.60"/>
        <lane id=":cC4_1_1" index="1" speed="13.89" length="20.80" shape="398.40,810.40 398.40,789.60"/>
    </edge>
    <edge id=":cC4_3" function="internal">
        <lane id=":cC4_3_0" index="0" speed="9.26" length="5.01" shape="398.40,810.40 399.11,805.44"/>
    </edge>
    <edge id=":cC4_4" function="internal">
        <lane id=":cC4_4_0" index="0" speed="3.65" length="1.44" shape="398.40,810.40 399.20,809.20"/>
    </edge>
    <edge id=":cC4_20" function="internal">
        <lane id=":cC4_20_0" index="0" speed="9.26" length="14.34" shape="399.11,805.44 399.15,805.15 401.40,801.40 405.15,799.15 410.40,798.40"/>
    </edge>
    <edge id=":cC4_21" function="internal">
        <lane id=":cC4_21_0" index="0" speed="3.65" length="3.23" shape="399.20,809.20 400.00,808.80 400.80,809.20 401.60,810.40"/>
    </edge>
    <edge id=":cC4_5" function="internal">
        <lane id=":cC4_5_0" index="0" speed="6.51" length="9.03" shape="410.40,804.80 407.95,805.15 406.20,806.20 405.15,807.95 404.80,810.40"/>
    </edge>
    <edge id=":cC4_6" function="internal">
        <lane id=":cC4_6_0" index="0" speed="13.89" length="20.80" shape="410.40,804.80 389.60,804.80"/>
        <lane id=":cC4_6_1" index="1" speed="13.89" length="20.80" shape="410.40,801.60 389.60,801.60"/>
    </edge>
    <edge id=":cC4_8" function="internal">
        <lane id=":cC4_8_0" index="0" speed="9.26" length="5.01" shape="410.40,801.60 405.44,800.89"/>
    </edge>
    <edge id=":cC4_9" function="internal">
        <lane id=":cC4_9_0" index="0" speed="3.65" length="1.44" shape="410.40,801.60 409.20,800.80"/>
    </edge>
    <edge id=":cC4_22" function="internal">
        <lane id=":cC4_22_0" index="0" speed="9.26" length="14.34" shape="405.44,800.89 405.15,800.85 401.40,798.60 399.15,794.85 398.40,789.60"/>
    </edge>
    <edge id=":cC4_23" function="internal">
        <lane id=":cC4_23_0" index="0" speed="3.65" length="3.23" shape="409.20,800.80 408.80,800.00 409.20,799.20 410.40,798.40"/>
    </edge>
    <edge id=":cC4_10" function="internal">
        <lane id=":cC4_10_0" index="0" speed="6.51" length="9.03" shape="404.80,789.60 405.15,792.05 406.20,793.80 407.95,794.85 410.40,795.20"/>
    </edge>
    <edge id=":cC4_11" function="internal">
        <lane id=":cC4_11_0" index="0" speed="13.89" length="20.80" shape="404.80,789.60 404.80,810.40"/>
        <lane id=":cC4_11_1" index="1" speed="13.89" length="20.80" shape="401.60,789.60 401.60,810.40"/>
    </edge>
    <edge id=":cC4_13" function="internal">
        <lane id=":cC4_13_0" index="0" speed="9.26" length="5.01" shape="401.60,789.60 400.89,794.56"/>
    </edge>
    <edge id=":cC4_14" function="internal">
        <lane id=":cC4_14_0" index="0" speed="3.65" length="1.44" shape="401.60,789.60 400.80,790.80"/>
    </edge>
    <edge id=":cC4_24" function="internal">
        <lane id=":cC4_24_0" index="0" speed="9.26" length="14.34" shape="400.89,794.56 400.85,794.85 398.60,798.60 394.85,800.85 389.60,801.60"/>
    </edge>
    <edge id=":cC4_25" function="internal">
        <lane id=":cC4_25_0" index="0" speed="3.65" length="3.23" shape="400.80,790.80 400.00,791.20 399.20,790.80 398.40,789.60"/>
    </edge>
    <edge id=":cC4_15" function="internal">
        <lane id=":cC4_15_0" index="0" speed="6.51" length="9.03" shape="389.60,795.20 392.05,794.85 393.80,793.80 394.85,792.05 395.20,789.60"/>
    </edge>
    <edge id=":cC4_16" function="internal">
        <lane id=":cC4_16_0" index="0" speed="13.89" length="20.80" shape="389.60,795.20 410.40,795.20"/>
        <lane id=":cC4_16_1" index="1" speed="13.89" length="20.80" shape="389.60,798.40 410.40,798.40"/>
    </edge>
    <edge id=":cC4_18" function="internal">
        <lane id=":cC4_18_0" index="0" speed="9.26" length="5.01" shape="389.60,798.40 394.56,799.11"/>
    </edge>
    <edge id=":cC4_19" function="internal">
        <lane id=":cC4_19_0" index="0" speed="3.65" length="1.44" shape="389.60,798.40 390.80,799.20"/>
    </edge>
    <edge id=":cC4_26" function="internal">
        <lane id=":cC4_26_0" index="0" speed="9.26" length="14.34" shape="394.56,799.11 394.85,799.15 398.60,801.40 400.85,805.15 401.60,810.40"/>
    </edge>
    <edge id=":cC4_27" function="internal">
        <lane id=":cC4_27_0" index="0" speed="3.65" length="3.23" shape="390.80,799.20 391.20,800.00 390.80,800.80 389.60,801.60"/>
    </edge>
    <edge id=":cC5_0" function="internal">
        <lane id=":cC5_0_0" index="0" speed="6.51" length="9.03" shape="395.20,1010.40 394.85,1007.95 393.80,1006.20 392.05,1005.15 389.60,1004.80"/>
    </edge>
    <edge id=":cC5_1" function="internal">
        <lane id=":cC5_1_0" index="0" speed="13.89" length="20.80" shape="395.20,1010.40 395.20,989.60"/>
        <lane id=":cC5_1_1" index="1" speed="13.89" length="20.80" shape="398.40,1010.40 398.40,989.60"/>
    </edge>
    <edge id=":cC5_3" function="internal">
        <lane id=":cC5_3_0" index="0" speed="9.26" length="5.01" shape="398.40,1010.40 399.11,1005.44"/>
    </edge>
    <edge id=":cC5_4" function="internal">
        <lane id=":cC5_4_0" index="0" speed="3.65" length="1.44" shape="398.40,1010.40 399.20,1009.20"/>
    </edge>
    <edge id=":cC5_20" function="internal">
        <lane id=":cC5_20_0" index="0" speed="9.26" length="14.34" shape="399.11,1005.44 399.15,1005.15 401.40,1001.40 405.15,999.15 410.40,998.40"/>
    </edge>
    <edge id=":cC5_21" function="internal">
        <lane id=":cC5_21_0" index="0" speed="3.65" length="3.23" shape="399.20,1009.20 400.00,1008.80 400.80,1009.20 401.60,1010.40"/>
    </edge>
    <edge id=":cC5_5" function="internal">
        <lane id=":cC5_5_0" index="0" speed="6.51" length="9.03" shape="410.40,1004.80 407.95,1005.15 406.20,1006.20 405.15,1007.95 404.80,1010.40"/>
    </edge>
    <edge id=":cC5_6" function="internal">
        <lane id=":cC5_6_0" index="0" speed="13.89" length="20.80" shape="410.40,1004.80 389.60,1004.80"/>
        <lane id=":cC5_6_1" index="1" speed="13.89" length="20.80" shape="410.40,1001.60 389.60,1001.60"/>
    </edge>
    <edge id=":cC5_8" function="internal">
        <lane id=":cC5_8_0" index="0" speed="9.26" length="5.01" shape="410.40,1001.60 405.44,1000.89"/>
    </edge>
    <edge id=":cC5_9" function="internal">
        <lane id=":cC5_9_0" index="0" speed="3.65" length="1.44" shape="410.40,1001.60 409.20,1000.80"/>
    </edge>
    <edge id=":cC5_22" function="internal">
        <lane id=":cC5_22_0" index="0" speed="9.26" length="14.34" shape="405.44,1000.89 405.15,1000.85 401.40,998.60 399.15,994.85 398.40,989.60"/>
    </edge>
    <edge id=":cC5_23" function="internal">
        <lane id=":cC5_23_0" index="0" speed="3.65" length="3.23" shape="409.20,1000.80 408.80,1000.00 409.20,999.20 410.40,998.40"/>
    </edge>
    <edge id=":cC5_10" function="internal">
        <lane id=":cC5_10_0" index="0" speed="6.51" length="9.03" shape="404.80,989.60 405.15,992.05 406.20,993.80 407.95,994.85 410.40,995.20"/>
    </edge>
    <edge id=":cC5_11" function="internal">
        <lane id=":cC5_11_0" index="0" speed="13.89" length="20.80" shape="404.80,989.60 404.80,1010.40"/>
        <lane id=":cC5_11_1" index="1" speed="13.89" length="20.80" shape="401.60,989.60 401.60,1010.40"/>
    </edge>
    <edge id=":cC5_13" function="internal">
        <lane id=":cC5_13_0" index="0" speed="9.26" length="5.01" shape="401.60,989.60 400.89,994.56"/>
    </edge>
    <edge id=":cC5_14" function="internal">
        <lane id=":cC5_14_0" index="0" speed="3.65" length="1.44" shape="401.60,989.60 400.80,990.80"/>
    </edge>
    <edge id=":cC5_24" function="internal">
        <lane id=":cC5_24_0" index="0" speed="9.26" length="14.34" shape="400.89,994.56 400.85,994.85 398.60,998.60 394.85,1000.85 389.60,1001.60"/>
    </edge>
    <edge id=":cC5_25" function="internal">
        <lane id=":cC5_25_0" index="0" speed="3.65" length="3.23" shape="400.80,990.80 400.00,991.20 399.20,990.80 398.40,989.60"/>
    </edge>
    <edge id=":cC5_15" function="internal">
        <lane id=":cC5_15_0" index="0" speed="6.51" length="9.03" shape="389.60,995.20 392.05,994.85 393.80,993.80 394.85,992.05 395.20,989.60"/>
    </edge>
    <edge id=":cC5_16" function="internal">
        <lane id=":cC5_16_0" index="0" speed="13.89" length="20.80" shape="389.60,995.20 410.40,995.20"/>
        <lane id=":cC5_16_1" index="1" speed="13.89" length="20.80" shape="389.60,998.40 410.40,998.40"/>
    </edge>
    <edge id=":cC5_18" function="internal">
        <lane id=":cC5_18_0" index="0" speed="9.26" length="5.01" shape="389.60,998.40 394.56,999.11"/>
    </edge>
    <edge id=":cC5_19" function="internal">
        <lane id=":cC5_19_0" index="0" speed="3.65" length="1.44" shape="389.60,998.40 390.80,999.20"/>
    </edge>
    <edge id=":cC5_26" function="internal">
        <lane id=":cC5_26_0" index="0" speed="9.26" length="14.34" shape="394.56,999.11 394.85,999.15 398.60,1001.40 400.85,1005.15 401.60,1010.40"/>
    </edge>
    <edge id=":cC5_27" function="internal">
        <lane id=":cC5_27_0" index="0" speed="3.65" length="3.23" shape="390.80,999.20 391.20,1000.00 390.80,1000.80 389.60,1001.60"/>
    </edge>
    <edge id=":cD0_0" function="internal">
        <lane id=":cD0_0_0" index="0" speed="6.51" length="9.03" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
    </edge>
    <edge id=":cD0_1" function="internal">
        <lane id=":cD0_1_0" index="0" speed="13.89" length="20.80" shape="595.20,10.40 595.20,-10.40"/>
        <lane id=":cD0_1_1" index="1" speed="13.89" length="20.80" shape="598.40,10.40 598.40,-10.40"/>
    </edge>
    <edge id=":cD0_3" function="internal">
        <lane id=":cD0_3_0" index="0" speed="9.26" length="5.01" shape="598.40,10.40 599.11,5.44"/>
    </edge>
    <edge id=":cD0_4" function="internal">
        <lane id=":cD0_4_0" index="0" speed="3.65" length="1.44" shape="598.40,10.40 599.20,9.20"/>
    </edge>
    <edge id=":cD0_20" function="internal">
        <lane id=":cD0_20_0" index="0" speed="9.26" length="14.34" shape="599.11,5.44 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":cD0_21" function="internal">
        <lane id=":cD0_21_0" index="0" speed="3.65" length="3.23" shape="599.20,9.20 600.00,8.80 600.80,9.20 601.60,10.40"/>
    </edge>
    <edge id=":cD0_5" function="internal">
        <lane id=":cD0_5_0" index="0" speed="6.51" length="9.03" shape="610.40,4.80 607.95,5.15 606.20,6.20 605.15,7.95 604.80,10.40"/>
    </edge>
    <edge id=":cD0_6" function="internal">
        <lane id=":cD0_6_0" index="0" speed="13.89" length="20.80" shape="610.40,4.80 589.60,4.80"/>
        <lane id=":cD0_6_1" index="1" speed="13.89" length="20.80" shape="610.40,1.60 589.60,1.60"/>
    </edge>
    <edge id=":cD0_8" function="internal">
        <lane id=":cD0_8_0" index="0" speed="9.26" length="5.01" shape="610.40,1.60 605.44,0.89"/>
    </edge>
    <edge id=":cD0_9" function="internal">
        <lane id=":cD0_9_0" index="0" speed="3.65" length="1.44" shape="610.40,1.60 609.20,0.80"/>
    </edge>
    <edge id=":cD0_22" function="internal">
        <lane id=":cD0_22_0" index="0" speed="9.26" length="14.34" shape="605.44,0.89 605.15,0.85 601.40,-1.40 599.15,-5.15 598.40,-10.40"/>
    </edge>
    <edge id=":cD0_23" function="internal">
        <lane id=":cD0_23_0" index="0" speed="3.65" length="3.23" shape="609.20,0.80 608.80,0.00 609.20,-0.80 610.40,-1.60"/>
    </edge>
    <edge id=":cD0_10" function="internal">
        <lane id=":cD0_10_0" index="0" speed="6.51" length="9.03" shape="604.80,-10.40 605.15,-7.95 606.20,-6.20 607.95,-5.15 610.40,-4.80"/>
    </edge>
    <edge id=":cD0_11" function="internal">
        <lane id=":cD0_11_0" index="0" speed="13.89" length="20.80" shape="604.80,-10.40 604.80,10.40"/>
        <lane id=":cD0_11_1" index="1" speed="13.89" length="20.80" shape="601.60,-10.40 601.60,10.40"/>
    </edge>
    <edge id=":cD0_13" function="internal">
        <lane id=":cD0_13_0" index="0" speed="9.26" length="5.01" shape="601.60,-10.40 600.89,-5.44"/>
    </edge>
    <edge id=":cD0_14" function="internal">
        <lane id=":cD0_14_0" index="0" speed="3.65" length="1.44" shape="601.60,-10.40 600.80,-9.20"/>
    </edge>
    <edge id=":cD0_24" function="internal">
        <lane id=":cD0_24_0" index="0" speed="9.26" length="14.34" shape="600.89,-5.44 600.85,-5.15 598.60,-1.40 594.85,0.85 589.60,1.60"/>
    </edge>
    <edge id=":cD0_25" function="internal">
        <lane id=":cD0_25_0" index="0" speed="3.65" length="3.23" shape="600.80,-9.20 600.00,-8.80 599.20,-9.20 598.40,-10.40"/>
    </edge>
    <edge id=":cD0_15" function="internal">
        <lane id=":cD0_15_0" index="0" speed="6.51" length="9.03" shape="589.60,-4.80 592.05,-5.15 593.80,-6.20 594.85,-7.95 595.20,-10.40"/>
    </edge>
    <edge id=":cD0_16" function="internal">
        <lane id=":cD0_16_0" index="0" speed="13.89" length="20.80" shape="589.60,-4.80 610.40,-4.80"/>
        <lane id=":cD0_16_1" index="1" speed="13.89" length="20.80" shape="589.60,-1.60 610.40,-1.60"/>
    </edge>
    <edge id=":cD0_18" function="internal">
        <lane id=":cD0_18_0" index="0" speed="9.26" length="5.01" shape="589.60,-1.60 594.56,-0.89"/>
    </edge>
    <edge id=":cD0_19" function="internal">
        <lane id=":cD0_19_0" index="0" speed="3.65" length="1.44" shape="589.60,-1.60 590.80,-0.80"/>
    </edge>
    <edge id=":cD0_26" function="internal">
        <lane id=":cD0_26_0" index="0" speed="9.26" length="14.34" shape="594.56,-0.89 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>
    <edge id=":cD0_27" function="internal">
        <lane id=":cD0_27_0" index="0" speed="3.65" length="3.23" shape="590.80,-0.80 591.20,0.00 590.80,0.80 589.60,1.60"/>
    </edge>
    <edge id=":cD1_0" function="internal">
        <lane id=":cD1_0_0" index="0" speed="6.51" length="9.03" shape="595.20,210.40 594.85,207.95 593.80,206.20 592.05,205.15 589.60,204.80"/>
    </edge>
    <edge id=":cD1_1" function="internal">
        <lane id=":cD1_1_0" index="0" speed="13.89" length="20.80" shape="595.20,210.40 595.20,189.60"/>
        <lane id=":cD1_1_1" index="1" speed="13.89" length="20.80" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":cD1_3" function="internal">
        <lane id=":cD1_3_0" index="0" speed="9.26" length="5.01" shape="598.40,210.40 599.11,205.44"/>
    </edge>
    <edge id=":cD1_4" function="internal">
        <lane id=":cD1_4_0" index="0" speed="3.65" length="1.44" shape="598.40,210.40 599.20,209.20"/>
    </edge>
    <edge id=":cD1_20" function="internal">
        <lane id=":cD1_20_0" index="0" speed="9.26" length="14.34" shape="599.11,205.44 599.15,205.15 601.40,201.40 605.15,199.15 610.40,198.40"/>
    </edge>
    <edge id=":cD1_21" function="internal">
        <lane id=":cD1_21_0" index="0" speed="3.65" length="3.23" shape="599.20,209.20 600.00,208.80 600.80,209.20 601.60,210.40"/>
    </edge>
    <edge id=":cD1_5" function="internal">
        <lane id=":cD1_5_0" index="0" speed="6.51" length="9.03" shape="610.40,204.80 607.95,205.15 606.20,206.20 605.15,207.95 604.80,210.40"/>
    </edge>
    <edge id=":cD1_6" function="internal">
        <lane id=":cD1_6_0" index="0" speed="13.89" length="20.80" shape="610.40,204.80 589.60,204.80"/>
        <lane id=":cD1_6_1" index="1" speed="13.89" length="20.80" shape="610.40,201.60 589.60,201.60"/>
    </edge>
    <edge id=":cD1_8" function="internal">
        <lane id=":cD1_8_0" index="0" speed="9.26" length="5.01" shape="610.40,201.60 605.44,200.89"/>
    </edge>
    <edge id=":cD1_9" function="internal">
        <lane id=":cD1_9_0" index="0" speed="3.65" length="1.44" shape="610.40,201.60 609.20,200.80"/>
    </edge>
    <edge id=":cD1_22" function="internal">
        <lane id=":cD1_22_0" index="0" speed="9.26" length="14.34" shape="605.44,200.89 605.15,200.85 601.40,198.60 599.15,194.85 598.40,189.60"/>
    </edge>
    <edge id=":cD1_23" function="internal">
        <lane id=":cD1_23_0" index="0" speed="3.65" length="3.23" shape="609.20,200.80 608.80,200.00 609.20,199.20 610.40,198.40"/>
    </edge>
    <edge id=":cD1_10" function="internal">
        <lane id=":cD1_10_0" index="0" speed="6.51" length="9.03" shape="604.80,189.60 605.15,192.05 606.20,193.80 607.95,194.85 610.40,195.20"/>
    </edge>
    <edge id=":cD1_11" function="internal">
        <lane id=":cD1_11_0" index="0" speed="13.89" length="20.80" shape="604.80,189.60 604.80,210.40"/>
        <lane id=":cD1_11_1" index="1" speed="13.89" length="20.80" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":cD1_13" function="internal">
        <lane id=":cD1_13_0" index="0" speed="9.26" length="5.01" shape="601.60,189.60 600.89,194.56"/>
    </edge>
    <edge id=":cD1_14" function="internal">
        <lane id=":cD1_14_0" index="0" speed="3.65" length="1.44" shape="601.60,189.60 600.80,190.80"/>
    </edge>
    <edge id=":cD1_24" function="internal">
        <lane id=":cD1_24_0" index="0" speed="9.26" length="14.34" shape="600.89,194.56 600.85,194.85 598.60,198.60 594.85,200.85 589.60,201.60"/>
    </edge>
    <edge id=":cD1_25" function="internal">
        <lane id=":cD1_25_0" index="0" speed="3.65" length="3.23" shape="600.80,190.80 600.00,191.20 599.20,190.80 598.40,189.60"/>
    </edge>
    <edge id=":cD1_15" function="internal">
        <lane id=":cD1_15_0" index="0" speed="6.51" length="9.03" shape="589.60,195.20 592.05,194.85 593.80,193.80 594.85,192.05 595.20,189.60"/>
    </edge>
    <edge id=":cD1_16" function="internal">
        <lane id=":cD1_16_0" index="0" speed="13.89" length="20.80" shape="589.60,195.20 610.40,195.20"/>
        <lane id=":cD1_16_1" index="1" speed="13.89" length="20.80" shape="589.60,198.40 610.40,198.40"/>
    </edge>
    <edge id=":cD1_18" function="internal">
        <lane id=":cD1_18_0" index="0" speed="9.26" length="5.01" shape="589.60,198.40 594.56,199.11"/>
    </edge>
    <edge id=":cD1_19" function="internal">
        <lane id=":cD1_19_0" index="0" speed="3.65" length="1.44" shape="589.60,198.40 590.80,199.20"/>
    </edge>
    <edge id=":cD1_26" function="internal">
        <lane id=":cD1_26_0" index="0" speed="9.26" length="14.34" shape="594.56,199.11 594.85,199.15 598.60,201.40 600.85,205.15 601.60,210.40"/>
    </edge>
    <edge id=":cD1_27" function="internal">
        <lane id=":cD1_27_0" index="0" speed="3.65" length="3.23" shape="590.80,199.20 591.20,200.00 590.80,200.80 589.60,201.60"/>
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
        <lane id=":cD3_0_0" index="0" speed="6.51" length="9.03" shape="595.20,610.40 594.85,607.95 593.80,606.20 592.05,605.15 589.60,604.80"/>
    </edge>
    <edge id=":cD3_1" function="internal">
        <lane id=":cD3_1_0" index="0" speed="13.89" length="20.80" shape="595.20,610.40 595.20,589.60"/>
        <lane id=":cD3_1_1" index="1" speed="13.89" length="20.80" shape="598.40,610.40 598.40,589.60"/>
    </edge>
    <edge id=":cD3_3" function="internal">
        <lane id=":cD3_3_0" index="0" speed="9.26" length="5.01" shape="598.40,610.40 599.11,605.44"/>
    </edge>
    <edge id=":cD3_4" function="internal">
        <lane id=":cD3_4_0" index="0" speed="3.65" length="1.44" shape="598.40,610.40 599.20,609.20"/>
    </edge>
    <edge id=":cD3_20" function="internal">
        <lane id=":cD3_20_0" index="0" speed="9.26" length="14.34" shape="599.11,605.44 599.15,605.15 601.40,601.40 605.15,599.15 610.40,598.40"/>
    </edge>
    <edge id=":cD3_21" function="internal">
        <lane id=":cD3_21_0" index="0" speed="3.65" length="3.23" shape="599.20,609.20 600.00,608.80 600.80,609.20 601.60,610.40"/>
    </edge>
    <edge id=":cD3_5" function="internal">
        <lane id=":cD3_5_0" index="0" speed="6.51" length="9.03" shape="610.40,604.80 607.95,605.15 606.20,606.20 605.15,607.95 604.80,610.40"/>
    </edge>
    <edge id=":cD3_6" function="internal">
        <lane id=":cD3_6_0" index="0" speed="13.89" length="20.80" shape="610.40,604.80 589.60,604.80"/>
        <lane id=":cD3_6_1" index="1" speed="13.89" length="20.80" shape="610.40,601.60 589.60,601.60"/>
    </edge>
    <edge id=":cD3_8" function="internal">
        <lane id=":cD3_8_0" index="0" speed="9.26" length="5.01" shape="610.40,601.60 605.44,600.89"/>
    </edge>
    <edge id=":cD3_9" function="internal">
        <lane id=":cD3_9_0" index="0" speed="3.65" length="1.44" shape="610.40,601.60 609.20,600.80"/>
    </edge>
    <edge id=":cD3_22" function="internal">
        <lane id=":cD3_22_0" index="0" speed="9.26" length="14.34" shape="605.44,600.89 605.15,600.85 601.40,598.60 599.15,594.85 598.40,589.60"/>
    </edge>
    <edge id=":cD3_23" function="internal">
        <lane id=":cD3_23_0" index="0" speed="3.65" length="3.23" shape="609.20,600.80 608.80,600.00 609.20,599.20 610.40,598.40"/>
    </edge>
    <edge id=":cD3_10" function="internal">
        <lane id=":cD3_10_0" index="0" speed="6.51" length="9.03" shape="604.80,589.60 605.15,592.05 606.20,593.80 607.95,594.85 610.40,595.20"/>
    </edge>
    <edge id=":cD3_11" function="internal">
        <lane id=":cD3_11_0" index="0" speed="13.89" length="20.80" shape="604.80,589.60 604.80,610.40"/>
        <lane id=":cD3_11_1" index="1" speed="13.89" length="20.80" shape="601.60,589.60 601.60,610.40"/>
    </edge>
    <edge id=":cD3_13" function="internal">
        <lane id=":cD3_13_0" index="0" speed="9.26" length="5.01" shape="601.60,589.60 600.89,594.56"/>
    </edge>
    <edge id=":cD3_14" function="internal">
        <lane id=":cD3_14_0" index="0" speed="3.65" length="1.44" shape="601.60,589.60 600.80,590.80"/>
    </edge>
    <edge id=":cD3_24" function="internal">
        <lane id=":cD3_24_0" index="0" speed="9.26" length="14.34" shape="600.89,594.56 600.85,594.85 598.60,598.60 594.85,600.85 589.60,601.60"/>
    </edge>
    <edge id=":cD3_25" function="internal">
        <lane id=":cD3_25_0" index="0" speed="3.65" length="3.23" shape="600.80,590.80 600.00,591.20 599.20,590.80 598.40,589.60"/>
    </edge>
    <edge id=":cD3_15" function="internal">
        <lane id=":cD3_15_0" index="0" speed="6.51" length="9.03" shape="589.60,595.20 592.05,594.85 593.80,593.80 594.85,592.05 595.20,589.60"/>
    </edge>
    <edge id=":cD3_16" function="internal">
        <lane id=":cD3_16_0" index="0" speed="13.89" length="20.80" shape="589.60,595.20 610.40,595.20"/>
        <lane id=":cD3_16_1" index="1" speed="13.89" length="20.80" shape="589.60,598.40 610.40,598.40"/>
    </edge>
    <edge id=":cD3_18" function="internal">
        <lane id=":cD3_18_0" index="0" speed="9.26" length="5.01" shape="589.60,598.40 594.56,599.11"/>
    </edge>
    <edge id=":cD3_19" function="internal">
        <lane id=":cD3_19_0" index="0" speed="3.65" length="1.44" shape="589.60,598.40 590.80,599.20"/>
    </edge>
    <edge id=":cD3_26" function="internal">
        <lane id=":cD3_26_0" index="0" speed="9.26" length="14.34" shape="594.56,599.11 594.85,599.15 598.60,601.40 600.85,605.15 601.60,610.40"/>
    </edge>
    <edge id=":cD3_27" function="internal">
        <lane id=":cD3_27_0" index="0" speed="3.65" length="3.23" shape="590.80,599.20 591.20,600.00 590.80,600.80 589.60,601.60"/>
    </edge>
    <edge id=":cD4_0" function="internal">
        <lane id=":cD4_0_0" index="0" speed="6.51" length="9.03" shape="595.20,810.40 594.85,807.95 593.80,806.20 592.05,805.15 589.60,804.80"/>
    </edge>
    <edge id=":cD4_1" function="internal">
        <lane id=":cD4_1_0" index="0" speed="13.89" length="20.80" shape="595.20,810.40 595.20,789.60"/>
        <lane id=":cD4_1_1" index="1" speed="13.89" length="20.80" shape="598.40,810.40 598.40,789.60"/>
    </edge>
    <edge id=":cD4_3" function="internal">
        <lane id=":cD4_3_0" index="0" speed="9.26" length="5.01" shape="598.40,810.40 599.11,805.44"/>
    </edge>
    <edge id=":cD4_4" function="internal">
        <lane id=":cD4_4_0" index="0" speed="3.65" length="1.44" shape="598.40,810.40 599.20,809.20"/>
    </edge>
    <edge id=":cD4_20" function="internal">
        <lane id=":cD4_20_0" index="0" speed="9.26" length="14.34" shape="599.11,805.44 599.15,805.15 601.40,801.40 605.15,799.15 610.40,798.40"/>
    </edge>
    <edge id=":cD4_21" function="internal">
        <lane id=":cD4_21_0" index="0" speed="3.65" length="3.23" shape="599.20,809.20 600.00,808.80 600.80,809.20 601.60,810.40"/>
    </edge>
    <edge id=":cD4_5" function="internal">
        <lane id=":cD4_5_0" index="0" speed="6.51" length="9.03" shape="610.40,804.80 607.95,805.15 606.20,806.20 605.15,807.95 604.80,810.40"/>
    </edge>
    <edge id=":cD4_6" function="internal">
        <lane id=":cD4_6_0" index="0" speed="13.89" length="20.80" shape="610.40,804.80 589.60,804.80"/>
        <lane id=":cD4_6_1" index="1" speed="13.89" length="20.80" shape="610.40,801.60 589.60,801.60"/>
    </edge>
    <edge id=":cD4_8" function="internal">
        <lane id=":cD4_8_0" index="0" speed="9.26" length="5.01" shape="610.40,801.60 605.44,800.89"/>
    </edge>
    <edge id=":cD4_9" function="internal">
        <lane id=":cD4_9_0" index="0" speed="3.65" length="1.44" shape="610.40,801.60 609.20,800.80"/>
    </edge>
    <edge id=":cD4_22" function="internal">
        <lane id=":cD4_22_0" index="0" speed="9.26" length="14.34" shape="605.44,800.89 605.15,800.85 601.40,798.60 599.15,794.85 598.40,789.60"/>
    </edge>
    <edge id=":cD4_23" function="internal">
        <lane id=":cD4_23_0" index="0" speed="3.65" length="3.23" shape="609.20,800.80 608.80,800.00 609.20,799.20 610.40,798.40"/>
    </edge>
    <edge id=":cD4_10" function="internal">
        <lane id=":cD4_10_0" index="0" speed="6.51" length="9.03" shape="604.80,789.60 605.15,792.05 606.20,793.80 607.95,794.85 610.40,795.20"/>
    </edge>
    <edge id=":cD4_11" function="internal">
        <lane id=":cD4_11_0" index="0" speed="13.89" length="20.80" shape="604.80,789.60 604.80,810.40"/>
        <lane id=":cD4_11_1" index="1" speed="13.89" length="20.80" shape="601.60,789.60 601.60,810.40"/>
    </edge>
    <edge id=":cD4_13" function="internal">
        <lane id=":cD4_13_0" index="0" speed="9.26" length="5.01" shape="601.60,789.60 600.89,794.56"/>
    </edge>
    <edge id=":cD4_14" function="internal">
        <lane id=":cD4_14_0" index="0" speed="3.65" length="1.44" shape="601.60,789.60 600.80,790.80"/>
    </edge>
    <edge id=":cD4_24" function="internal">
        <lane id=":cD4_24_0" index="0" speed="9.26" length="14.34" shape="600.89,794.56 600.85,794.85 598.60,798.60 594.85,800.85 589.60,801.60"/>
    </edge>
    <edge id=":cD4_25" function="internal">
        <lane id=":cD4_25_0" index="0" speed="3.65" length="3.23" shape="600.80,790.80 600.00,791.20 599.20,790.80 598.40,789.60"/>
    </edge>
    <edge id=":cD4_15" function="internal">
        <lane id=":cD4_15_0" index="0" speed="6.51" length="9.03" shape="589.60,795.20 592.05,794.85 593.80,793.80 594.85,792.05 595.20,789.60"/>
    </edge>
    <edge id=":cD4_16" function="internal">
        <lane id=":cD4_16_0" index="0" speed="13.89" length="20.80" shape="589.60,795.20 610.40,795.20"/>
        <lane id=":cD4_16_1" index="1" speed="13.89" length="20.80" shape="589.60,798.40 610.40,798.40"/>
    </edge>
    <edge id=":cD4_18" function="internal">
        <lane id=":cD4_18_0" index="0" speed="9.26" length="5.01" shape="589.60,798.40 594.56,799.11"/>
    </edge>
    <edge id=":cD4_19" function="internal">
        <lane id=":cD4_19_0" index="0" speed="3.65" length="1.44" shape="589.60,798.40 590.80,799.20"/>
    </edge>
    <edge id=":cD4_26" function="internal">
        <lane id=":cD4_26_0" index="0" speed="9.26" length="14.34" shape="594.56,799.11 594.85,799.15 598.60,801.40 600.85,805.15 601.60,810.40"/>
    </edge>
    <edge id=":cD4_27" function="internal">
        <lane id=":cD4_27_0" index="0" speed="3.65" length="3.23" shape="590.80,799.20 591.20,800.00 590.80,800.80 589.60,801.60"/>
    </edge>
    <edge id=":cD5_0" function="internal">
        <lane id=":cD5_0_0" index="0" speed="6.51" length="9.03" shape="595.20,1010.40 594.85,1007.95 593.80,1006.20 592.05,1005.15 589.60,1004.80"/>
    </edge>
    <edge id=":cD5_1" function="internal">
        <lane id=":cD5_1_0" index="0" speed="13.89" length="20.80" shape="595.20,1010.40 595.20,989.60"/>
        <lane id=":cD5_1_1" index="1" speed="13.89" length="20.80" shape="598.40,1010.40 598.40,989.60"/>
    </edge>
    <edge id=":cD5_3" function="internal">
        <lane id=":cD5_3_0" index="0" speed="9.26" length="5.01" shape="598.40,1010.40 599.11,1005.44"/>
    </edge>
    <edge id=":cD5_4" function="internal">
        <lane id=":cD5_4_0" index="0" speed="3.65" length="1.44" shape="598.40,1010.40 599.20,1009.20"/>
    </edge>
    <edge id=":cD5_20" function="internal">
        <lane id=":cD5_20_0" index="0" speed="9.26" length="14.34" shape="599.11,1005.44 599.15,1005.15 601.40,1001.40 605.15,999.15 610.40,998.40"/>
    </edge>
    <edge id=":cD5_21" function="internal">
        <lane id=":cD5_21_0" index="0" speed="3.65" length="3.23" shape="599.20,1009.20 600.00,1008.80 600.80,1009.20 601.60,1010.40"/>
    </edge>
    <edge id=":cD5_5" function="internal">
        <lane id=":cD5_5_0" index="0" speed="6.51" length="9.03" shape="610.40,1004.80 607.95,1005.15 606.20,1006.20 605.15,1007.95 604.80,1010.40"/>
    </edge>
    <edge id=":cD5_6" function="internal">
        <lane id=":cD5_6_0" index="0" speed="13.89" length="20.80" shape="610.40,1004.80 589.60,1004.80"/>
        <lane id=":cD5_6_1" index="1" speed="13.89" length="20.80" shape="610.40,1001.60 589.60,1001.60"/>
    </edge>
    <edge id=":cD5_8" function="internal">
        <lane id=":cD5_8_0" index="0" speed="9.26" length="5.01" shape="610.40,1001.60 605.44,1000.89"/>
    </edge>
    <edge id=":cD5_9" function="internal">
        <lane id=":cD5_9_0" index="0" speed="3.65" length="1.44" shape="610.40,1001.60 609.20,1000.80"/>
    </edge>
    <edge id=":cD5_22" function="internal">
        <lane id=":cD5_22_0" index="0" speed="9.26" length="14.34" shape="605.44,1000.89 605.15,1000.85 601.40,998.60 599.15,994.85 598.40,989.60"/>
    </edge>
    <edge id=":cD5_23" function="internal">
        <lane id=":cD5_23_0" index="0" speed="3.65" length="3.23" shape="609.20,1000.80 608.80,1000.00 609.20,999.20 610.40,998.40"/>
    </edge>
    <edge id=":cD5_10" function="internal">
        <lane id=":cD5_10_0" index="0" speed="6.51" length="9.03" shape="604.80,989.60 605.15,992.05 606.20,993.80 607.95,994.85 610.40,995.20"/>
    </edge>
    <edge id=":cD5_11" function="internal">
        <lane id=":cD5_11_0" index="0" speed="13.89" length="20.80" shape="604.80,989.60 604.80,1010.40"/>
        <lane id=":cD5_11_1" index="1" speed="13.89" length="20.80" shape="601.60,989.60 601.60,1010.40"/>
    </edge>
    <edge id=":cD5_13" function="internal">
        <lane id=":cD5_13_0" index="0" speed="9.26" length="5.01" shape="601.60,989.60 600.89,994.56"/>
    </edge>
    <edge id=":cD5_14" function="internal">
        <lane id=":cD5_14_0" index="0" speed="3.65" length="1.44" shape="601.60,989.60 600.80,990.80"/>
    </edge>
    <edge id=":cD5_24" function="internal">
        <lane id=":cD5_24_0" index="0" speed="9.26" length="14.34" shape="600.89,994.56 600.85,994.85 598.60,998.60 594.85,1000.85 589.60,1001.60"/>
    </edge>
    <edge id=":cD5_25" function="internal">
        <lane id=":cD5_25_0" index="0" speed="3.65" length="3.23" shape="600.80,990.80 600.00,991.20 599.20,990.80 598.40,989.60"/>
    </edge>
    <edge id=":cD5_15" function="internal">
        <lane id=":cD5_15_0" index="0" speed="6.51" length="9.03" shape="589.60,995.20 592.05,994.85 593.80,993.80 594.85,992.05 595.20,989.60"/>
    </edge>
    <edge id=":cD5_16" function="internal">
        <lane id=":cD5_16_0" index="0" speed="13.89" length="20.80" shape="589.60,995.20 610.40,995.20"/>
        <lane id=":cD5_16_1" index="1" speed="13.89" length="20.80" shape="589.60,998.40 610.40,998.40"/>
    </edge>
    <edge id=":cD5_18" function="internal">
        <lane id=":cD5_18_0" index="0" speed="9.26" length="5.01" shape="589.60,998.40 594.56,999.11"/>
    </edge>
    <edge id=":cD5_19" function="internal">
        <lane id=":cD5_19_0" index="0" speed="3.65" length="1.44" shape="589.60,998.40 590.80,999.20"/>
    </edge>
    <edge id=":cD5_26" function="internal">
        <lane id=":cD5_26_0" index="0" speed="9.26" length="14.34" shape="594.56,999.11 594.85,999.15 598.60,1001.40 600.85,1005.15 601.60,1010.40"/>
    </edge>
    <edge id=":cD5_27" function="internal">
        <lane id=":cD5_27_0" index="0" speed="3.65" length="3.23" shape="590.80,999.20 591.20,1000.00 590.80,1000.80 589.60,1001.60"/>
    </edge>
    <edge id=":cE0_0" function="internal">
        <lane id=":cE0_0_0" index="0" speed="6.51" length="9.03" shape="795.20,10.40 794.85,7.95 793.80,6.20 792.05,5.15 789.60,4.80"/>
    </edge>
    <edge id=":cE0_1" function="internal">
        <lane id=":cE0_1_0" index="0" speed="13.89" length="20.80" shape="795.20,10.40 795.20,-10.40"/>
        <lane id=":cE0_1_1" index="1" speed="13.89" length="20.80" shape="798.40,10.40 798.40,-10.40"/>
    </edge>
    <edge id=":cE0_3" function="internal">
        <lane id=":cE0_3_0" index="0" speed="9.26" length="5.01" shape="798.40,10.40 799.11,5.44"/>
    </edge>
    <edge id=":cE0_4" function="internal">
        <lane id=":cE0_4_0" index="0" speed="3.65" length="1.44" shape="798.40,10.40 799.20,9.20"/>
    </edge>
    <edge id=":cE0_20" function="internal">
        <lane id=":cE0_20_0" index="0" speed="9.26" length="14.34" shape="799.11,5.44 799.15,5.15 801.40,1.40 805.15,-0.85 810.40,-1.60"/>
    </edge>
    <edge id=":cE0_21" function="internal">
        <lane id=":cE0_21_0" index="0" speed="3.65" length="3.23" shape="799.20,9.20 800.00,8.80 800.80,9.20 801.60,10.40"/>
    </edge>
    <edge id=":cE0_5" function="internal">
        <lane id=":cE0_5_0" index="0" speed="6.51" length="9.03" shape="810.40,4.80 807.95,5.15 806.20,6.20 805.15,7.95 804.80,10.40"/>
    </edge>
    <edge id=":cE0_6" function="internal">
        <lane id=":cE0_6_0" index="0" speed="13.89" length="20.80" shape="810.40,4.80 789.60,4.80"/>
        <lane id=":cE0_6_1" index="1" speed="13.89" length="20.80" shape="810.40,1.60 789.60,1.60"/>
    </edge>
    <edge id=":cE0_8" function="internal">
        <lane id=":cE0_8_0" index="0" speed="9.26" length="5.01" shape="810.40,1.60 805.44,0.89"/>
    </edge>
    <edge id=":cE0_9" function="internal">
        <lane id=":cE0_9_0" index="0" speed="3.65" length="1.44" shape="810.40,1.60 809.20,0.80"/>
    </edge>
    <edge id=":cE0_22" function="internal">
        <lane id=":cE0_22_0" index="0" speed="9.26" length="14.34" shape="805.44,0.89 805.15,0.85 801.40,-1.40 799.15,-5.15 798.40,-10.40"/>
    </edge>
    <edge id=":cE0_23" function="internal">
        <lane id=":cE0_23_0" index="0" speed="3.65" length="3.23" shape="809.20,0.80 808.80,0.00 809.20,-0.80 810.40,-1.60"/>
    </edge>
    <edge id=":cE0_10" function="internal">
        <lane id=":cE0_10_0" index="0" speed="6.51" length="9.03" shape="804.80,-10.40 805.15,-7.95 806.20,-6.20 807.95,-5.15 810.40,-4.80"/>
    </edge>
    <edge id=":cE0_11" function="internal">
        <lane id=":cE0_11_0" index="0" speed="13.89" length="20.80" shape="804.80,-10.40 804.80,10.40"/>
        <lane id=":cE0_11_1" index="1" speed="13.89" length="20.80" shape="801.60,-10.40 801.60,10.40"/>
    </edge>
    <edge id=":cE0_13" function="internal">
        <lane id=":cE0_13_0" index="0" speed="9.26" length="5.01" shape="801.60,-10.40 800.89,-5.44"/>
    </edge>
    <edge id=":cE0_14" function="internal">
        <lane id=":cE0_14_0" index="0" speed="3.65" length="1.44" shape="801.60,-10.40 800.80,-9.20"/>
    </edge>
    <edge id=":cE0_24" function="internal">
        <lane id=":cE0_24_0" index="0" speed="9.26" length="14.34" shape="800.89,-5.44 800.85,-5.15 798.60,-1.40 794.85,0.85 789.60,1.60"/>
    </edge>
    <edge id=":cE0_25" function="internal">
        <lane id=":cE0_25_0" index="0" speed="3.65" length="3.23" shape="800.80,-9.20 800.00,-8.80 799.20,-9.20 798.40,-10.40"/>
    </edge>
    <edge id=":cE0_15" function="internal">
        <lane id=":cE0_15_0" index="0" speed="6.51" length="9.03" shape="789.60,-4.80 792.05,-5.15 793.80,-6.20 794.85,-7.95 795.20,-10.40"/>
    </edge>
    <edge id=":cE0_16" function="internal">
        <lane id=":cE0_16_0" index="0" speed="13.89" length="20.80" shape="789.60,-4.80 810.40,-4.80"/>
        <lane id=":cE0_16_1" index="1" speed="13.89" length="20.80" shape="789.60,-1.60 810.40,-1.60"/>
    </edge>
    <edge id=":cE0_18" function="internal">
        <lane id=":cE0_18_0" index="0" speed="9.26" length="5.01" shape="789.60,-1.60 794.56,-0.89"/>
    </edge>
    <edge id=":cE0_19" function="internal">
        <lane id=":cE0_19_0" index="0" speed="3.65" length="1.44" shape="789.60,-1.60 790.80,-0.80"/>
    </edge>
    <edge id=":cE0_26" function="internal">
        <lane id=":cE0_26_0" index="0" speed="9.26" length="14.34" shape="794.56,-0.89 794.85,-0.85 798.60,1.40 800.85,5.15 801.60,10.40"/>
    </edge>
    <edge id=":cE0_27" function="internal">
        <lane id=":cE0_27_0" index="0" speed="3.65" length="3.23" shape="790.80,-0.80 791.20,0.00 790.80,0.80 789.60,1.60"/>
    </edge>
    <edge id=":cE1_0" function="internal">
        <lane id=":cE1_0_0" index="0" speed="6.51" length="9.03" shape="795.20,210.40 794.85,207.95 793.80,206.20 792.05,205.15 789.60,204.80"/>
    </edge>
    <edge id=":cE1_1" function="internal">
        <lane id=":cE1_1_0" index="0" speed="13.89" length="20.80" shape="795.20,210.40 795.20,189.60"/>
        <lane id=":cE1_1_1" index="1" speed="13.89" length="20.80" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":cE1_3" function="internal">
        <lane id=":cE1_3_0" index="0" speed="9.26" length="5.01" shape="798.40,210.40 799.11,205.44"/>
    </edge>
    <edge id=":cE1_4" function="internal">
        <lane id=":cE1_4_0" index="0" speed="3.65" length="1.44" shape="798.40,210.40 799.20,209.20"/>
    </edge>
    <edge id=":cE1_20" function="internal">
        <lane id=":cE1_20_0" index="0" speed="9.26" length="14.34" shape="799.11,205.44 799.15,205.15 801.40,201.40 805.15,199.15 810.40,198.40"/>
    </edge>
    <edge id=":cE1_21" function="internal">
        <lane id=":cE1_21_0" index="0" speed="3.65" length="3.23" shape="799.20,209.20 800.00,208.80 800.80,209.20 801.60,210.40"/>
    </edge>
    <edge id=":cE1_5" function="internal">
        <lane id=":cE1_5_0" index="0" speed="6.51" length="9.03" shape="810.40,204.80 807.95,205.15 806.20,206.20 805.15,207.95 804.80,210.40"/>
    </edge>
    <edge id=":cE1_6" function="internal">
        <lane id=":cE1_6_0" index="0" speed="13.89" length="20.80" shape="810.40,204.80 789.60,204.80"/>
        <lane id=":cE1_6_1" index="1" speed="13.89" length="20.80" shape="810.40,201.60 789.60,201.60"/>
    </edge>
    <edge id=":cE1_8" function="internal">
        <lane id=":cE1_8_0" index="0" speed="9.26" length="5.01" shape="810.40,201.60 805.44,200.89"/>
    </edge>
    <edge id=":cE1_9" function="internal">
        <lane id=":cE1_9_0" index="0" speed="3.65" length="1.44" shape="810.40,201.60 809.20,200.80"/>
    </edge>
    <edge id=":cE1_22" function="internal">
        <lane id=":cE1_22_0" index="0" speed="9.26" length="14.34" shape="805.44,200.89 805.15,200.85 801.40,198.60 799.15,194.85 798.40,189.60"/>
    </edge>
    <edge id=":cE1_23" function="internal">
        <lane id=":cE1_23_0" index="0" speed="3.65" length="3.23" shape="809.20,200.80 808.80,200.00 809.20,199.20 810.40,198.40"/>
    </edge>
    <edge id=":cE1_10" function="internal">
        <lane id=":cE1_10_0" index="0" speed="6.51" length="9.03" shape="804.80,189.60 805.15,192.05 806.20,193.80 807.95,194.85 810.40,195.20"/>
    </edge>
    <edge id=":cE1_11" function="internal">
        <lane id=":cE1_11_0" index="0" speed="13.89" length="20.80" shape="804.80,189.60 804.80,210.40"/>
        <lane id=":cE1_11_1" index="1" speed="13.89" length="20.80" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":cE1_13" function="internal">
        <lane id=":cE1_13_0" index="0" speed="9.26" length="5.01" shape="801.60,189.60 800.89,194.56"/>
    </edge>
    <edge id=":cE1_14" function="internal">
        <lane id=":cE1_14_0" index="0" speed="3.65" length="1.44" shape="801.60,189.60 800.80,190.80"/>
    </edge>
    <edge id=":cE1_24" function="internal">
        <lane id=":cE1_24_0" index="0" speed="9.26" length="14.34" shape="800.89,194.56 800.85,194.85 798.60,198.60 794.85,200.85 789.60,201.60"/>
    </edge>
    <edge id=":cE1_25" function="internal">
        <lane id=":cE1_25_0" index="0" speed="3.65" length="3.23" shape="800.80,190.80 800.00,191.20 799.20,190.80 798.40,189.60"/>
    </edge>
    <edge id=":cE1_15" function="internal">
        <lane id=":cE1_15_0" index="0" speed="6.51" length="9.03" shape="789.60,195.20 792.05,194.85 793.80,193.80 794.85,192.05 795.20,189.60"/>
    </edge>
    <edge id=":cE1_16" function="internal">
        <lane id=":cE1_16_0" index="0" speed="13.89" length="20.80" shape="789.60,195.20 810.40,195.20"/>
        <lane id=":cE1_16_1" index="1" speed="13.89" length="20.80" shape="789.60,198.40 810.40,198.40"/>
    </edge>
    <edge id=":cE1_18" function="internal">
        <lane id=":cE1_18_0" index="0" speed="9.26" length="5.01" shape="789.60,198.40 794.56,199.11"/>
    </edge>
    <edge id=":cE1_19" function="internal">
        <lane id=":cE1_19_0" index="0" speed="3.65" length="1.44" shape="789.60,198.40 790.80,199.20"/>
    </edge>
    <edge id=":cE1_26" function="internal">
        <lane id=":cE1_26_0" index="0" speed="9.26" length="14.34" shape="794.56,199.11 794.85,199.15 798.60,201.40 800.85,205.15 801.60,210.40"/>
    </edge>
    <edge id=":cE1_27" function="internal">
        <lane id=":cE1_27_0" index="0" speed="3.65" length="3.23" shape="790.80,199.20 791.20,200.00 790.80,200.80 789.60,201.60"/>
    </edge>
    <edge id=":cE2_0" function="internal">
        <lane id=":cE2_0_0" index="0" speed="6.51" length="9.03" shape="795.20,410.40 794.85,407.95 793.80,406.20 792.05,405.15 789.60,404.80"/>
    </edge>
    <edge id=":cE2_1" function="internal">
        <lane id=":cE2_1_0" index="0" speed="13.89" length="20.80" shape="795.20,410.40 795.20,389.60"/>
        <lane id=":cE2_1_1" index="1" speed="13.89" length="20.80" shape="798.40,410.40 798.40,389.60"/>
    </edge>
    <edge id=":cE2_3" function="internal">
        <lane id=":cE2_3_0" index="0" speed="9.26" length="5.01" shape="798.40,410.40 799.11,405.44"/>
    </edge>
    <edge id=":cE2_4" function="internal">
        <lane id=":cE2_4_0" index="0" speed="3.65" length="1.44" shape="798.40,410.40 799.20,409.20"/>
    </edge>
    <edge id=":cE2_20" function="internal">
        <lane id=":cE2_20_0" index="0" speed="9.26" length="14.34" shape="799.11,405.44 799.15,405.15 801.40,401.40 805.15,399.15 810.40,398.40"/>
    </edge>
    <edge id=":cE2_21" function="internal">
        <lane id=":cE2_21_0" index="0" speed="3.65" length="3.23" shape="799.20,409.20 800.00,408.80 800.80,409.20 801.60,410.40"/>
    </edge>
    <edge id=":cE2_5" function="internal">
        <lane id=":cE2_5_0" index="0" speed="6.51" length="9.03" shape="810.40,404.80 807.95,405.15 806.20,406.20 805.15,407.95 804.80,410.40"/>
    </edge>
    <edge id=":cE2_6" function="internal">
        <lane id=":cE2_6_0" index="0" speed="13.89" length="20.80" shape="810.40,404.80 789.60,404.80"/>
        <lane id=":cE2_6_1" index="1" speed="13.89" length="20.80" shape="810.40,401.60 789.60,401.60"/>
    </edge>
    <edge id=":cE2_8" function="internal">
        <lane id=":cE2_8_0" index="0" speed="9.26" length="5.01" shape="810.40,401.60 805.44,400.89"/>
    </edge>
    <edge id=":cE2_9" function="internal">
        <lane id=":cE2_9_0" index="0" speed="3.65" length="1.44" shape="810.40,401.60 809.20,400.80"/>
    </edge>
    <edge id=":cE2_22" function="internal">
        <lane id=":cE2_22_0" index="0" speed="9.26" length="14.34" shape="805.44,400.89 805.15,400.85 801.40,398.60 799.15,394.85 798.40,389.60"/>
    </edge>
    <edge id=":cE2_23" function="internal">
        <lane id=":cE2_23_0" index="0" speed="3.65" length="3.23" shape="809.20,400.80 808.80,400.00 809.20,399.20 810.40,398.40"/>
    </edge>
    <edge id=":cE2_10" function="internal">
        <lane id=":cE2_10_0" index="0" speed="6.51" length="9.03" shape="804.80,389.60 805.15,392.05 806.20,393.80 807.95,394.85 810.40,395.20"/>
    </edge>
    <edge id=":cE2_11" function="internal">
        <lane id=":cE2_11_0" index="0" speed="13.89" length="20.80" shape="804.80,389.60 804.80,410.40"/>
        <lane id=":cE2_11_1" index="1" speed="13.89" length="20.80" shape="801.60,389.60 801.60,410.40"/>
    </edge>
    <edge id=":cE2_13" function="internal">
        <lane id=":cE2_13_0" index="0" speed="9.26" length="5.01" shape="801.60,389.60 800.89,394.56"/>
    </edge>
    <edge id=":cE2_14" function="internal">
        <lane id=":cE2_14_0" index="0" speed="3.65" length="1.44" shape="801.60,389.60 800.80,390.80"/>
    </edge>
    <edge id=":cE2_24" function="internal">
        <lane id=":cE2_24_0" index="0" speed="9.26" length="14.34" shape="800.89,394.56 800.85,394.85 798.60,398.60 794.85,400.85 789.60,401.60"/>
    </edge>
    <edge id=":cE2_25" function="internal">
        <lane id=":cE2_25_0" index="0" speed="3.65" length="3.23" shape="800.80,390.80 800.00,391.20 799.20,390.80 798.40,389.60"/>
    </edge>
    <edge id=":cE2_15" function="internal">
        <lane id=":cE2_15_0" index="0" speed="6.51" length="9.03" shape="789.60,395.20 792.05,394.85 793.80,393.80 794.85,392.05 795.20,389.60"/>
    </edge>
    <edge id=":cE2_16" function="internal">
        <lane id=":cE2_16_0" index="0" speed="13.89" length="20.80" shape="789.60,395.20 810.40,395.20"/>
        <lane id=":cE2_16_1" index="1" speed="13.89" length="20.80" shape="789.60,398.40 810.40,398.40"/>
    </edge>
    <edge id=":cE2_18" function="internal">
        <lane id=":cE2_18_0" index="0" speed="9.26" length="5.01" shape="789.60,398.40 794.56,399.11"/>
    </edge>
    <edge id=":cE2_19" function="internal">
        <lane id=":cE2_19_0" index="0" speed="3.65" length="1.44" shape="789.60,398.40 790.80,399.20"/>
    </edge>
    <edge id=":cE2_26" function="internal">
        <lane id=":cE2_26_0" index="0" speed="9.26" length="14.34" shape="794.56,399.11 794.85,399.15 798.60,401.40 800.85,405.15 801.60,410.40"/>
    </edge>
    <edge id=":cE2_27" function="internal">
        <lane id=":cE2_27_0" index="0" speed="3.65" length="3.23" shape="790.80,399.20 791.20,400.00 790.80,400.80 789.60,401.60"/>
    </edge>
    <edge id=":cE3_0" function="internal">
        <lane id=":cE3_0_0" index="0" speed="6.51" length="9.03" shape="795.20,610.40 794.85,607.95 793.80,606.20 792.05,605.15 789.60,604.80"/>
    </edge>
    <edge id=":cE3_1" function="internal">
        <lane id=":cE3_1_0" index="0" speed="13.89" length="20.80" shape="795.20,610.40 795.20,589.60"/>
        <lane id=":cE3_1_1" index="1" speed="13.89" length="20.80" shape="798.40,610.40 798.40,589.60"/>
    </edge>
    <edge id=":cE3_3" function="internal">
        <lane id=":cE3_3_0" index="0" speed="9.26" length="5.01" shape="798.40,610.40 799.11,605.44"/>
    </edge>
    <edge id=":cE3_4" function="internal">
        <lane id=":cE3_4_0" index="0" speed="3.65" length="1.44" shape="798.40,610.40 799.20,609.20"/>
    </edge>
    <edge id=":cE3_20" function="internal">
        <lane id=":cE3_20_0" index="0" speed="9.26" length="14.34" shape="799.11,605.44 799.15,605.15 801.40,601.40 805.15,599.15 810.40,598.40"/>
    </edge>
    <edge id=":cE3_21" function="internal">
        <lane id=":cE3_21_0" index="0" speed="3.65" length="3.23" shape="799.20,609.20 800.00,608.80 800.80,609.20 801.60,610.40"/>
    </edge>
    <edge id=":cE3_5" function="internal">
        <lane id=":cE3_5_0" index="0" speed="6.51" length="9.03" shape="810.40,604.80 807.95,605.15 806.20,606.20 805.15,607.95 804.80,610.40"/>
    </edge>
    <edge id=":cE3_6" function="internal">
        <lane id=":cE3_6_0" index="0" speed="13.89" length="20.80" shape="810.40,604.80 789.60,604.80"/>
        <lane id=":cE3_6_1" index="1" speed="13.89" length="20.80" shape="810.40,601.60 789.60,601.60"/>
    </edge>
    <edge id=":cE3_8" function="internal">
        <lane id=":cE3_8_0" index="0" speed="9.26" length="5.01" shape="810.40,601.60 805.44,600.89"/>
    </edge>
    <edge id=":cE3_9" function="internal">
        <lane id=":cE3_9_0" index="0" speed="3.65" length="1.44" shape="810.40,601.60 809.20,600.80"/>
    </edge>
    <edge id=":cE3_22" function="internal">
        <lane id=":cE3_22_0" index="0" speed="9.26" length="14.34" shape="805.44,600.89 805.15,600.85 801.40,598.60 799.15,594.85 798.40,589.60"/>
    </edge>
    <edge id=":cE3_23" function="internal">
        <lane id=":cE3_23_0" index="0" speed="3.65" length="3.23" shape="809.20,600.80 808.80,600.00 809.20,599.20 810.40,598.40"/>
    </edge>
    <edge id=":cE3_10" function="internal">
        <lane id=":cE3_10_0" index="0" speed="6.51" length="9.03" shape="804.80,589.60 805.15,592.05 806.20,593.80 807.95,594.85 810.40,595.20"/>
    </edge>
    <edge id=":cE3_11" function="internal">
        <lane id=":cE3_11_0" index="0" speed="13.89" length="20.80" shape="804.80,589.60 804.80,610.40"/>
        <lane id=":cE3_11_1" index="1" speed="13.89" length="20.80" shape="801.60,589.60 801.60,610.40"/>
    </edge>
    <edge id=":cE3_13" function="internal">
        <lane id=":cE3_13_0" index="0" speed="9.26" length="5.01" shape="801.60,589.60 800.89,594.56"/>
    </edge>
    <edge id=":cE3_14" function="internal">
        <lane id=":cE3_14_0" index="0" speed="3.65" length="1.44" shape="801.60,589.60 800.80,590.80"/>
    </edge>
    <edge id=":cE3_24" function="internal">
        <lane id=":cE3_24_0" index="0" speed="9.26" length="14.34" shape="800.89,594.56 800.85,594.85 798.60,598.60 794.85,600.85 789.60,601.60"/>
    </edge>
    <edge id=":cE3_25" function="internal">
        <lane id=":cE3_25_0" index="0" speed="3.65" length="3.23" shape="800.80,590.80 800.00,591.20 799.20,590.80 798.40,589.60"/>
    </edge>
    <edge id=":cE3_15" function="internal">
        <lane id=":cE3_15_0" index="0" speed="6.51" length="9.03" shape="789.60,595.20 792.05,594.85 793.80,593.80 794.85,592.05 795.20,589.60"/>
    </edge>
    <edge id=":cE3_16" function="internal">
        <lane id=":cE3_16_0" index="0" speed="13.89" length="20.80" shape="789.60,595.20 810.40,595.20"/>
        <lane id=":cE3_16_1" index="1" speed="13.89" length="20.80" shape="789.60,598.40 810.40,598.40"/>
    </edge>
    <edge id=":cE3_18" function="internal">
        <lane id=":cE3_18_0" index="0" speed="9.26" length="5.01" shape="789.60,598.40 794.56,599.11"/>
    </edge>
    <edge id=":cE3_19" function="internal">
        <lane id=":cE3_19_0" index="0" speed="3.65" length="1.44" shape="789.60,598.40 790.80,599.20"/>
    </edge>
    <edge id=":cE3_26" function="internal">
        <lane id=":cE3_26_0" index="0" speed="9.26" length="14.34" shape="794.56,599.11 794.85,599.15 798.60,601.40 800.85,605.15 801.60,610.40"/>
    </edge>
    <edge id=":cE3_27" function="internal">
        <lane id=":cE3_27_0" index="0" speed="3.65" length="3.23" shape="790.80,599.20 791.20,600.00 790.80,600.80 789.60,601.60"/>
    </edge>
    <edge id=":cE4_0" function="internal">
        <lane id=":cE4_0_0" index="0" speed="6.51" length="9.03" shape="795.20,810.40 794.85,807.95 793.80,806.20 792.05,805.15 789.60,804.80"/>
    </edge>
    <edge id=":cE4_1" function="internal">
        <lane id=":cE4_1_0" index="0" speed="13.89" length="20.80" shape="795.20,810.40 795.20,789.60"/>
        <lane id=":cE4_1_1" index="1" speed="13.89" length="20.80" shape="798.40,810.40 798.40,789.60"/>
    </edge>
    <edge id=":cE4_3" function="internal">
        <lane id=":cE4_3_0" index="0" speed="9.26" length="5.01" shape="798.40,810.40 799.11,805.44"/>
    </edge>
    <edge id=":cE4_4" function="internal">
        <lane id=":cE4_4_0" index="0" speed="3.65" length="1.44" shape="798.40,810.40 799.20,809.20"/>
    </edge>
    <edge id=":cE4_20" function="internal">
        <lane id=":cE4_20_0" index="0" speed="9.26" length="14.34" shape="799.11,805.44 799.15,805.15 801.40,801.40 805.15,799.15 810.40,798.40"/>
    </edge>
    <edge id=":cE4_21" function="internal">
        <lane id=":cE4_21_0" index="0" speed="3.65" length="3.23" shape="799.20,809.20 800.00,808.80 800.80,809.20 801.60,810.40"/>
    </edge>
    <edge id=":cE4_5" function="internal">
        <lane id=":cE4_5_0" index="0" speed="6.51" length="9.03" shape="810.40,804.80 807.95,805.15 806.20,806.20 805.15,807.95 804.80,810.40"/>
    </edge>
    <edge id=":cE4_6" function="internal">
        <lane id=":cE4_6_0" index="0" speed="13.89" length="20.80" shape="810.40,804.80 789.60,804.80"/>
        <lane id=":cE4_6_1" index="1" speed="13.89" length="20.80" shape="810.40,801.60 789.60,801.60"/>
    </edge>
    <edge id=":cE4_8" function="internal">
        <lane id=":cE4_8_0" index="0" speed="9.26" length="5.01" shape="810.40,801.60 805.44,800.89"/>
    </edge>
    <edge id=":cE4_9" function="internal">
        <lane id=":cE4_9_0" index="0" speed="3.65" length="1.44" shape="810.40,801.60 809.20,800.80"/>
    </edge>
    <edge id=":cE4_22" function="internal">
        <lane id=":cE4_22_0" index="0" speed="9.26" length="14.34" shape="805.44,800.89 805.15,800.85 801.40,798.60 799.15,794.85 798.40,789.60"/>
    </edge>
    <edge id=":cE4_23" function="internal">
        <lane id=":cE4_23_0" index="0" speed="3.65" length="3.23" shape="809.20,800.80 808.80,800.00 809.20,799.20 810.40,798.40"/>
    </edge>
    <edge id=":cE4_10" function="internal">
        <lane id=":cE4_10_0" index="0" speed="6.51" length="9.03" shape="804.80,789.60 805.15,792.05 806.20,793.80 807.95,794.85 810.40,795.20"/>
    </edge>
    <edge id=":cE4_11" function="internal">
        <lane id=":cE4_11_0" index="0" speed="13.89" length="20.80" shape="804.80,789.60 804.80,810.40"/>
        <lane id=":cE4_11_1" index="1" speed="13.89" length="20.80" shape="801.60,789.60 801.60,810.40"/>
    </edge>
    <edge id=":cE4_13" function="internal">
        <lane id=":cE4_13_0" index="0" speed="9.26" length="5.01" shape="801.60,789.60 800.89,794.56"/>
    </edge>
    <edge id=":cE4_14" function="internal">
        <lane id=":cE4_14_0" index="0" speed="3.65" length="1.44" shape="801.60,789.60 800.80,790.80"/>
    </edge>
    <edge id=":cE4_24" function="internal">
        <lane id=":cE4_24_0" index="0" speed="9.26" length="14.34" shape="800.89,794.56 800.85,794.85 798.60,798.60 794.85,800.85 789.60,801.60"/>
    </edge>
    <edge id=":cE4_25" function="internal">
        <lane id=":cE4_25_0" index="0" speed="3.65" length="3.23" shape="800.80,790.80 800.00,791.20 799.20,790.80 798.40,789.60"/>
    </edge>
    <edge id=":cE4_15" function="internal">
        <lane id=":cE4_15_0" index="0" speed="6.51" length="9.03" shape="789.60,795.20 792.05,794.85 793.80,793.80 794.85,792.05 795.20,789.60"/>
    </edge>
    <edge id=":cE4_16" function="internal">
        <lane id=":cE4_16_0" index="0" speed="13.89" length="20.80" shape="789.60,795.20 810.40,795.20"/>
        <lane id=":cE4_16_1" index="1" speed="13.89" length="20.80" shape="789.60,798.40 810.40,798.40"/>
    </edge>
    <edge id=":cE4_18" function="internal">
        <lane id=":cE4_18_0" index="0" speed="9.26" length="5.01" shape="789.60,798.40 794.56,799.11"/>
    </edge>
    <edge id=":cE4_19" function="internal">
        <lane id=":cE4_19_0" index="0" speed="3.65" length="1.44" shape="789.60,798.40 790.80,799.20"/>
    </edge>
    <edge id=":cE4_26" function="internal">
        <lane id=":cE4_26_0" index="0" speed="9.26" length="14.34" shape="794.56,799.11 794.85,799.15 798.60,801.40 800.85,805.15 801.60,810.40"/>
    </edge>
    <edge id=":cE4_27" function="internal">
        <lane id=":cE4_27_0" index="0" speed="3.65" length="3.23" shape="790.80,799.20 791.20,800.00 790.80,800.80 789.60,801.60"/>
    </edge>
    <edge id=":cE5_0" function="internal">
        <lane id=":cE5_0_0" index="0" speed="6.51" length="9.03" shape="795.20,1010.40 794.85,1007.95 793.80,1006.20 792.05,1005.15 789.60,1004.80"/>
    </edge>
    <edge id=":cE5_1" function="internal">
        <lane id=":cE5_1_0" index="0" speed="13.89" length="20.80" shape="795.20,1010.40 795.20,989.60"/>
        <lane id=":cE5_1_1" index="1" speed="13.89" length="20.80" shape="798.40,1010.40 798.40,989.60"/>
    </edge>
    <edge id=":cE5_3" function="internal">
        <lane id=":cE5_3_0" index="0" speed="9.26" length="5.01" shape="798.40,1010.40 799.11,1005.44"/>
    </edge>
    <edge id=":cE5_4" function="internal">
        <lane id=":cE5_4_0" index="0" speed="3.65" length="1.44" shape="798.40,1010.40 799.20,1009.20"/>
    </edge>
    <edge id=":cE5_20" function="internal">
        <lane id=":cE5_20_0" index="0" speed="9.26" length="14.34" shape="799.11,1005.44 799.15,1005.15 801.40,1001.40 805.15,999.15 810.40,998.40"/>
    </edge>
    <edge id=":cE5_21" function="internal">
        <lane id=":cE5_21_0" index="0" speed="3.65" length="3.23" shape="799.20,1009.20 800.00,1008.80 800.80,1009.20 801.60,1010.40"/>
    </edge>
    <edge id=":cE5_5" function="internal">
        <lane id=":cE5_5_0" index="0" speed="6.51" length="9.03" shape="810.40,1004.80 807.95,1005.15 806.20,1006.20 805.15,1007.95 804.80,1010.40"/>
    </edge>
    <edge id=":cE5_6" function="internal">
        <lane id=":cE5_6_0" index="0" speed="13.89" length="20.80" shape="810.40,1004.80 789.60,1004.80"/>
        <lane id=":cE5_6_1" index="1" speed="13.89" length="20.80" shape="810.40,1001.60 789.60,1001.60"/>
    </edge>
    <edge id=":cE5_8" function="internal">
        <lane id=":cE5_8_0" index="0" speed="9.26" length="5.01" shape="810.40,1001.60 805.44,1000.89"/>
    </edge>
    <edge id=":cE5_9" function="internal">
        <lane id=":cE5_9_0" index="0" speed="3.65" length="1.44" shape="810.40,1001.60 809.20,1000.80"/>
    </edge>
    <edge id=":cE5_22" function="internal">
        <lane id=":cE5_22_0" index="0" speed="9.26" length="14.34" shape="805.44,1000.89 805.15,1000.85 801.40,998.60 799.15,994.85 798.40,989.60"/>
    </edge>
    <edge id=":cE5_23" function="internal">
        <lane id=":cE5_23_0" index="0" speed="3.65" length="3.23" shape="809.20,1000.80 808.80,1000.00 809.20,999.20 810.40,998.40"/>
    </edge>
    <edge id=":cE5_10" function="internal">
        <lane id=":cE5_10_0" index="0" speed="6.51" length="9.03" shape="804.80,989.60 805.15,992.05 806.20,993.80 807.95,994.85 810.40,995.20"/>
    </edge>
    <edge id=":cE5_11" function="internal">
        <lane id=":cE5_11_0" index="0" speed="13.89" length="20.80" shape="804.80,989.60 804.80,1010.40"/>
        <lane id=":cE5_11_1" index="1" speed="13.89" length="20.80" shape="801.60,989.60 801.60,1010.40"/>
    </edge>
    <edge id=":cE5_13" function="internal">
        <lane id=":cE5_13_0" index="0" speed="9.26" length="5.01" shape="801.60,989.60 800.89,994.56"/>
    </edge>
    <edge id=":cE5_14" function="internal">
        <lane id=":cE5_14_0" index="0" speed="3.65" length="1.44" shape="801.60,989.60 800.80,990.80"/>
    </edge>
    <edge id=":cE5_24" function="internal">
        <lane id=":cE5_24_0" index="0" speed="9.26" length="14.34" shape="800.89,994.56 800.85,994.85 798.60,998.60 794.85,1000.85 789.60,1001.60"/>
    </edge>
    <edge id=":cE5_25" function="internal">
        <lane id=":cE5_25_0" index="0" speed="3.65" length="3.23" shape="800.80,990.80 800.00,991.20 799.20,990.80 798.40,989.60"/>
    </edge>
    <edge id=":cE5_15" function="internal">
        <lane id=":cE5_15_0" index="0" speed="6.51" length="9.03" shape="789.60,995.20 792.05,994.85 793.80,993.80 794.85,992.05 795.20,989.60"/>
    </edge>
    <edge id=":cE5_16" function="internal">
        <lane id=":cE5_16_0" index="0" speed="13.89" length="20.80" shape="789.60,995.20 810.40,995.20"/>
        <lane id=":cE5_16_1" index="1" speed="13.89" length="20.80" shape="789.60,998.40 810.40,998.40"/>
    </edge>
    <edge id=":cE5_18" function="internal">
        <lane id=":cE5_18_0" index="0" speed="9.26" length="5.01" shape="789.60,998.40 794.56,999.11"/>
    </edge>
    <edge id=":cE5_19" function="internal">
        <lane id=":cE5_19_0" index="0" speed="3.65" length="1.44" shape="789.60,998.40 790.80,999.20"/>
    </edge>
    <edge id=":cE5_26" function="internal">
        <lane id=":cE5_26_0" index="0" speed="9.26" length="14.34" shape="794.56,999.11 794.85,999.15 798.60,1001.40 800.85,1005.15 801.60,1010.40"/>
    </edge>
    <edge id=":cE5_27" function="internal">
        <lane id=":cE5_27_0" index="0" speed="3.65" length="3.23" shape="790.80,999.20 791.20,1000.00 790.80,1000.80 789.60,1001.60"/>
    </edge>
    <edge id=":cF0_0" function="internal">
        <lane id=":cF0_0_0" index="0" speed="3.90" length="2.58" shape="995.20,6.40 995.10,5.70 994.80,5.20 994.30,4.90 993.60,4.80"/>
        <lane id=":cF0_0_1" index="1" speed="6.08" length="7.74" shape="998.40,6.40 998.10,4.30 997.20,2.80 995.70,1.90 993.60,1.60"/>
    </edge>
    <edge id=":cF0_2" function="internal">
        <lane id=":cF0_2_0" index="0" speed="8.96" length="18.06" shape="993.60,-4.80 998.50,-4.10 1002.00,-2.00 1004.10,1.50 1004.80,6.40"/>
        <lane id=":cF0_2_1" index="1" speed="7.66" length="12.90" shape="993.60,-1.60 997.10,-1.10 999.60,0.40 1001.10,2.90 1001.60,6.40"/>
    </edge>
    <edge id=":cF1_0" function="internal">
        <lane id=":cF1_0_0" index="0" speed="6.51" length="9.03" shape="995.20,210.40 994.85,207.95 993.80,206.20 992.05,205.15 989.60,204.80"/>
    </edge>
    <edge id=":cF1_1" function="internal">
        <lane id=":cF1_1_0" index="0" speed="13.89" length="20.80" shape="995.20,210.40 995.20,189.60"/>
        <lane id=":cF1_1_1" index="1" speed="13.89" length="20.80" shape="998.40,210.40 998.40,189.60"/>
    </edge>
    <edge id=":cF1_3" function="internal">
        <lane id=":cF1_3_0" index="0" speed="9.26" length="5.01" shape="998.40,210.40 999.11,205.44"/>
    </edge>
    <edge id=":cF1_4" function="internal">
        <lane id=":cF1_4_0" index="0" speed="3.65" length="1.44" shape="998.40,210.40 999.20,209.20"/>
    </edge>
    <edge id=":cF1_20" function="internal">
        <lane id=":cF1_20_0" index="0" speed="9.26" length="14.34" shape="999.11,205.44 999.15,205.15 1001.40,201.40 1005.15,199.15 1010.40,198.40"/>
    </edge>
    <edge id=":cF1_21" function="internal">
        <lane id=":cF1_21_0" index="0" speed="3.65" length="3.23" shape="999.20,209.20 1000.00,208.80 1000.80,209.20 1001.60,210.40"/>
    </edge>
    <edge id=":cF1_5" function="internal">
        <lane id=":cF1_5_0" index="0" speed="6.51" length="9.03" shape="1010.40,204.80 1007.95,205.15 1006.20,206.20 1005.15,207.95 1004.80,210.40"/>
    </edge>
    <edge id=":cF1_6" function="internal">
        <lane id=":cF1_6_0" index="0" speed="13.89" length="20.80" shape="1010.40,204.80 989.60,204.80"/>
        <lane id=":cF1_6_1" index="1" speed="13.89" length="20.80" shape="1010.40,201.60 989.60,201.60"/>
    </edge>
    <edge id=":cF1_8" function="internal">
        <lane id=":cF1_8_0" index="0" speed="9.26" length="5.01" shape="1010.40,201.60 1005.44,200.89"/>
    </edge>
    <edge id=":cF1_9" function="internal">
        <lane id=":cF1_9_0" index="0" speed="3.65" length="1.44" shape="1010.40,201.60 1009.20,200.80"/>
    </edge>
    <edge id=":cF1_22" function="internal">
        <lane id=":cF1_22_0" index="0" speed="9.26" length="14.34" shape="1005.44,200.89 1005.15,200.85 1001.40,198.60 999.15,194.85 998.40,189.60"/>
    </edge>
    <edge id=":cF1_23" function="internal">
        <lane id=":cF1_23_0" index="0" speed="3.65" length="3.23" shape="1009.20,200.80 1008.80,200.00 1009.20,199.20 1010.40,198.40"/>
    </edge>
    <edge id=":cF1_10" function="internal">
        <lane id=":cF1_10_0" index="0" speed="6.51" length="9.03" shape="1004.80,189.60 1005.15,192.05 1006.20,193.80 1007.95,194.85 1010.40,195.20"/>
    </edge>
    <edge id=":cF1_11" function="internal">
        <lane id=":cF1_11_0" index="0" speed="13.89" length="20.80" shape="1004.80,189.60 1004.80,210.40"/>
        <lane id=":cF1_11_1" index="1" speed="13.89" length="20.80" shape="1001.60,189.60 1001.60,210.40"/>
    </edge>
    <edge id=":cF1_13" function="internal">
        <lane id=":cF1_13_0" index="0" speed="9.26" length="5.01" shape="1001.60,189.60 1000.89,194.56"/>
    </edge>
    <edge id=":cF1_14" function="internal">
        <lane id=":cF1_14_0" index="0" speed="3.65" length="1.44" shape="1001.60,189.60 1000.80,190.80"/>
    </edge>
    <edge id=":cF1_24" function="internal">
        <lane id=":cF1_24_0" index="0" speed="9.26" length="14.34" shape="1000.89,194.56 1000.85,194.85 998.60,198.60 994.85,200.85 989.60,201.60"/>
    </edge>
    <edge id=":cF1_25" function="internal">
        <lane id=":cF1_25_0" index="0" speed="3.65" length="3.23" shape="1000.80,190.80 1000.00,191.20 999.20,190.80 998.40,189.60"/>
    </edge>
    <edge id=":cF1_15" function="internal">
        <lane id=":cF1_15_0" index="0" speed="6.51" length="9.03" shape="989.60,195.20 992.05,194.85 993.80,193.80 994.85,192.05 995.20,189.60"/>
    </edge>
    <edge id=":cF1_16" function="internal">
        <lane id=":cF1_16_0" index="0" speed="13.89" length="20.80" shape="989.60,195.20 1010.40,195.20"/>
        <lane id=":cF1_16_1" index="1" speed="13.89" length="20.80" shape="989.60,198.40 1010.40,198.40"/>
    </edge>
    <edge id=":cF1_18" function="internal">
        <lane id=":cF1_18_0" index="0" speed="9.26" length="5.01" shape="989.60,198.40 994.56,199.11"/>
    </edge>
    <edge id=":cF1_19" function="internal">
        <lane id=":cF1_19_0" index="0" speed="3.65" length="1.44" shape="989.60,198.40 990.80,199.20"/>
    </edge>
    <edge id=":cF1_26" function="internal">
        <lane id=":cF1_26_0" index="0" speed="9.26" length="14.34" shape="994.56,199.11 994.85,199.15 998.60,201.40 1000.85,205.15 1001.60,210.40"/>
    </edge>
    <edge id=":cF1_27" function="internal">
        <lane id=":cF1_27_0" index="0" speed="3.65" length="3.23" shape="990.80,199.20 991.20,200.00 990.80,200.80 989.60,201.60"/>
    </edge>
    <edge id=":cF2_0" function="internal">
        <lane id=":cF2_0_0" index="0" speed="6.51" length="9.03" shape="995.20,410.40 994.85,407.95 993.80,406.20 992.05,405.15 989.60,404.80"/>
    </edge>
    <edge id=":cF2_1" function="internal">
        <lane id=":cF2_1_0" index="0" speed="13.89" length="20.80" shape="995.20,410.40 995.20,389.60"/>
        <lane id=":cF2_1_1" index="1" speed="13.89" length="20.80" shape="998.40,410.40 998.40,389.60"/>
    </edge>
    <edge id=":cF2_3" function="internal">
        <lane id=":cF2_3_0" index="0" speed="9.26" length="5.01" shape="998.40,410.40 999.11,405.44"/>
    </edge>
    <edge id=":cF2_4" function="internal">
        <lane id=":cF2_4_0" index="0" speed="3.65" length="1.44" shape="998.40,410.40 999.20,409.20"/>
    </edge>
    <edge id=":cF2_20" function="internal">
        <lane id=":cF2_20_0" index="0" speed="9.26" length="14.34" shape="999.11,405.44 999.15,405.15 1001.40,401.40 1005.15,399.15 1010.40,398.40"/>
    </edge>
    <edge id=":cF2_21" function="internal">
        <lane id=":cF2_21_0" index="0" speed="3.65" length="3.23" shape="999.20,409.20 1000.00,408.80 1000.80,409.20 1001.60,410.40"/>
    </edge>
    <edge id=":cF2_5" function="internal">
        <lane id=":cF2_5_0" index="0" speed="6.51" length="9.03" shape="1010.40,404.80 1007.95,405.15 1006.20,406.20 1005.15,407.95 1004.80,410.40"/>
    </edge>
    <edge id=":cF2_6" function="internal">
        <lane id=":cF2_6_0" index="0" speed="13.89" length="20.80" shape="1010.40,404.80 989.60,404.80"/>
        <lane id=":cF2_6_1" index="1" speed="13.89" length="20.80" shape="1010.40,401.60 989.60,401.60"/>
    </edge>
    <edge id=":cF2_8" function="internal">
        <lane id=":cF2_8_0" index="0" speed="9.26" length="5.01" shape="1010.40,401.60 1005.44,400.89"/>
    </edge>
    <edge id=":cF2_9" function="internal">
        <lane id=":cF2_9_0" index="0" speed="3.65" length="1.44" shape="1010.40,401.60 1009.20,400.80"/>
    </edge>
    <edge id=":cF2_22" function="internal">
        <lane id=":cF2_22_0" index="0" speed="9.26" length="14.34" shape="1005.44,400.89 1005.15,400.85 1001.40,398.60 999.15,394.85 998.40,389.60"/>
    </edge>
    <edge id=":cF2_23" function="internal">
        <lane id=":cF2_23_0" index="0" speed="3.65" length="3.23" shape="1009.20,400.80 1008.80,400.00 1009.20,399.20 1010.40,398.40"/>
    </edge>
    <edge id=":cF2_10" function="internal">
        <lane id=":cF2_10_0" index="0" speed="6.51" length="9.03" shape="1004.80,389.60 1005.15,392.05 1006.20,393.80 1007.95,394.85 1010.40,395.20"/>
    </edge>
    <edge id=":cF2_11" function="internal">
        <lane id=":cF2_11_0" index="0" speed="13.89" length="20.80" shape="1004.80,389.60 1004.80,410.40"/>
        <lane id=":cF2_11_1" index="1" speed="13.89" length="20.80" shape="1001.60,389.60 1001.60,410.40"/>
    </edge>
    <edge id=":cF2_13" function="internal">
        <lane id=":cF2_13_0" index="0" speed="9.26" length="5.01" shape="1001.60,389.60 1000.89,394.56"/>
    </edge>
    <edge id=":cF2_14" function="internal">
        <lane id=":cF2_14_0" index="0" speed="3.65" length="1.44" shape="1001.60,389.60 1000.80,390.80"/>
    </edge>
    <edge id=":cF2_24" function="internal">
        <lane id=":cF2_24_0" index="0" speed="9.26" length="14.34" shape="1000.89,394.56 1000.85,394.85 998.60,398.60 994.85,400.85 989.60,401.60"/>
    </edge>
    <edge id=":cF2_25" function="internal">
        <lane id=":cF2_25_0" index="0" speed="3.65" length="3.23" shape="1000.80,390.80 1000.00,391.20 999.20,390.80 998.40,389.60"/>
    </edge>
    <edge id=":cF2_15" function="internal">
        <lane id=":cF2_15_0" index="0" speed="6.51" length="9.03" shape="989.60,395.20 992.05,394.85 993.80,393.80 994.85,392.05 995.20,389.60"/>
    </edge>
    <edge id=":cF2_16" function="internal">
        <lane id=":cF2_16_0" index="0" speed="13.89" length="20.80" shape="989.60,395.20 1010.40,395.20"/>
        <lane id=":cF2_16_1" index="1" speed="13.89" length="20.80" shape="989.60,398.40 1010.40,398.40"/>
    </edge>
    <edge id=":cF2_18" function="internal">
        <lane id=":cF2_18_0" index="0" speed="9.26" length="5.01" shape="989.60,398.40 994.56,399.11"/>
    </edge>
    <edge id=":cF2_19" function="internal">
        <lane id=":cF2_19_0" index="0" speed="3.65" length="1.44" shape="989.60,398.40 990.80,399.20"/>
    </edge>
    <edge id=":cF2_26" function="internal">
        <lane id=":cF2_26_0" index="0" speed="9.26" length="14.34" shape="994.56,399.11 994.85,399.15 998.60,401.40 1000.85,405.15 1001.60,410.40"/>
    </edge>
    <edge id=":cF2_27" function="internal">
        <lane id=":cF2_27_0" index="0" speed="3.65" length="3.23" shape="990.80,399.20 991.20,400.00 990.80,400.80 989.60,401.60"/>
    </edge>
    <edge id=":cF3_0" function="internal">
        <lane id=":cF3_0_0" index="0" speed="6.51" length="9.03" shape="995.20,610.40 994.85,607.95 993.80,606.20 992.05,605.15 989.60,604.80"/>
    </edge>
    <edge id=":cF3_1" function="internal">
        <lane id=":cF3_1_0" index="0" speed="13.89" length="20.80" shape="995.20,610.40 995.20,589.60"/>
        <lane id=":cF3_1_1" index="1" speed="13.89" length="20.80" shape="998.40,610.40 998.40,589.60"/>
    </edge>
    <edge id=":cF3_3" function="internal">
        <lane id=":cF3_3_0" index="0" speed="9.26" length="5.01" shape="998.40,610.40 999.11,605.44"/>
    </edge>
    <edge id=":cF3_4" function="internal">
        <lane id=":cF3_4_0" index="0" speed="3.65" length="1.44" shape="998.40,610.40 999.20,609.20"/>
    </edge>
    <edge id=":cF3_20" function="internal">
        <lane id=":cF3_20_0" index="0" speed="9.26" length="14.34" shape="999.11,605.44 999.15,605.15 1001.40,601.40 1005.15,599.15 1010.40,598.40"/>
    </edge>
    <edge id=":cF3_21" function="internal">
        <lane id=":cF3_21_0" index="0" speed="3.65" length="3.23" shape="999.20,609.20 1000.00,608.80 1000.80,609.20 1001.60,610.40"/>
    </edge>
    <edge id=":cF3_5" function="internal">
        <lane id=":cF3_5_0" index="0" speed="6.51" length="9.03" shape="1010.40,604.80 1007.95,605.15 1006.20,606.20 1005.15,607.95 1004.80,610.40"/>
    </edge>
    <edge id=":cF3_6" function="internal">
        <lane id=":cF3_6_0" index="0" speed="13.89" length="20.80" shape="1010.40,604.80 989.60,604.80"/>
        <lane id=":cF3_6_1" index="1" speed="13.89" length="20.80" shape="1010.40,601.60 989.60,601.60"/>
    </edge>
    <edge id=":cF3_8" function="internal">
        <lane id=":cF3_8_0" index="0" speed="9.26" length="5.01" shape="1010.40,601.60 1005.44,600.89"/>
    </edge>
    <edge id=":cF3_9" function="internal">
        <lane id=":cF3_9_0" index="0" speed="3.65" length="1.44" shape="1010.40,601.60 1009.20,600.80"/>
    </edge>
    <edge id=":cF3_22" function="internal">
        <lane id=":cF3_22_0" index="0" speed="9.26" length="14.34" shape="1005.44,600.89 1005.15,600.85 1001.40,598.60 999.15,594.85 998.40,589.60"/>
    </edge>
    <edge id=":cF3_23" function="internal">
        <lane id=":cF3_23_0" index="0" speed="3.65" length="3.23" shape="1009.20,600.80 1008.80,600.00 1009.20,599.20 1010.40,598.40"/>
    </edge>
    <edge id=":cF3_10" function="internal">
        <lane id=":cF3_10_0" index="0" speed="6.51" length="9.03" shape="1004.80,589.60 1005.15,592.05 1006.20,593.80 1007.95,594.85 1010.40,595.20"/>
    </edge>
    <edge id=":cF3_11" function="internal">
        <lane id=":cF3_11_0" index="0" speed="13.89" length="20.80" shape="1004.80,589.60 1004.80,610.40"/>
        <lane id=":cF3_11_1" index="1" speed="13.89" length="20.80" shape="1001.60,589.60 1001.60,610.40"/>
    </edge>
    <edge id=":cF3_13" function="internal">
        <lane id=":cF3_13_0" index="0" speed="9.26" length="5.01" shape="1001.60,589.60 1000.89,594.56"/>
    </edge>
    <edge id=":cF3_14" function="internal">
        <lane id=":cF3_14_0" index="0" speed="3.65" length="1.44" shape="1001.60,589.60 1000.80,590.80"/>
    </edge>
    <edge id=":cF3_24" function="internal">
        <lane id=":cF3_24_0" index="0" speed="9.26" length="14.34" shape="1000.89,594.56 1000.85,594.85 998.60,598.60 994.85,600.85 989.60,601.60"/>
    </edge>
    <edge id=":cF3_25" function="internal">
        <lane id=":cF3_25_0" index="0" speed="3.65" length="3.23" shape="1000.80,590.80 1000.00,591.20 999.20,590.80 998.40,589.60"/>
    </edge>
    <edge id=":cF3_15" function="internal">
        <lane id=":cF3_15_0" index="0" speed="6.51" length="9.03" shape="989.60,595.20 992.05,594.85 993.80,593.80 994.85,592.05 995.20,589.60"/>
    </edge>
    <edge id=":cF3_16" function="internal">
        <lane id=":cF3_16_0" index="0" speed="13.89" length="20.80" shape="989.60,595.20 1010.40,595.20"/>
        <lane id=":cF3_16_1" index="1" speed="13.89" length="20.80" shape="989.60,598.40 1010.40,598.40"/>
    </edge>
    <edge id=":cF3_18" function="internal">
        <lane id=":cF3_18_0" index="0" speed="9.26" length="5.01" shape="989.60,598.40 994.56,599.11"/>
    </edge>
    <edge id=":cF3_19" function="internal">
        <lane id=":cF3_19_0" index="0" speed="3.65" length="1.44" shape="989.60,598.40 990.80,599.20"/>
    </edge>
    <edge id=":cF3_26" function="internal">
        <lane id=":cF3_26_0" index="0" speed="9.26" length="14.34" shape="994.56,599.11 994.85,599.15 998.60,601.40 1000.85,605.15 1001.60,610.40"/>
    </edge>
    <edge id=":cF3_27" function="internal">
        <lane id=":cF3_27_0" index="0" speed="3.65" length="3.23" shape="990.80,599.20 991.20,600.00 990.80,600.80 989.60,601.60"/>
    </edge>
    <edge id=":cF4_0" function="internal">
        <lane id=":cF4_0_0" index="0" speed="6.51" length="9.03" shape="995.20,810.40 994.85,807.95 993.80,806.20 992.05,805.15 989.60,804.80"/>
    </edge>
    <edge id=":cF4_1" function="internal">
        <lane id=":cF4_1_0" index="0" speed="13.89" length="20.80" shape="995.20,810.40 995.20,789.60"/>
        <lane id=":cF4_1_1" index="1" speed="13.89" length="20.80" shape="998.40,810.40 998.40,789.60"/>
    </edge>
    <edge id=":cF4_3" function="internal">
        <lane id=":cF4_3_0" index="0" speed="9.26" length="5.01" shape="998.40,810.40 999.11,805.44"/>
    </edge>
    <edge id=":cF4_4" function="internal">
        <lane id=":cF4_4_0" index="0" speed="3.65" length="1.44" shape="998.40,810.40 999.20,809.20"/>
    </edge>
    <edge id=":cF4_20" function="internal">
        <lane id=":cF4_20_0" index="0" speed="9.26" length="14.34" shape="999.11,805.44 999.15,805.15 1001.40,801.40 1005.15,799.15 1010.40,798.40"/>
    </edge>
    <edge id=":cF4_21" function="internal">
        <lane id=":cF4_21_0" index="0" speed="3.65" length="3.23" shape="999.20,809.20 1000.00,808.80 1000.80,809.20 1001.60,810.40"/>
    </edge>
    <edge id=":cF4_5" function="internal">
        <lane id=":cF4_5_0" index="0" speed="6.51" length="9.03" shape="1010.40,804.80 1007.95,805.15 1006.20,806.20 1005.15,807.95 1004.80,810.40"/>
    </edge>
    <edge id=":cF4_6" function="internal">
        <lane id=":cF4_6_0" index="0" speed="13.89" length="20.80" shape="1010.40,804.80 989.60,804.80"/>
        <lane id=":cF4_6_1" index="1" speed="13.89" length="20.80" shape="1010.40,801.60 989.60,801.60"/>
    </edge>
    <edge id=":cF4_8" function="internal">
        <lane id=":cF4_8_0" index="0" speed="9.26" length="5.01" shape="1010.40,801.60 1005.44,800.89"/>
    </edge>
    <edge id=":cF4_9" function="internal">
        <lane id=":cF4_9_0" index="0" speed="3.65" length="1.44" shape="1010.40,801.60 1009.20,800.80"/>
    </edge>
    <edge id=":cF4_22" function="internal">
        <lane id=":cF4_22_0" index="0" speed="9.26" length="14.34" shape="1005.44,800.89 1005.15,800.85 1001.40,798.60 999.15,794.85 998.40,789.60"/>
    </edge>
    <edge id=":cF4_23" function="internal">
        <lane id=":cF4_23_0" index="0" speed="3.65" length="3.23" shape="1009.20,800.80 1008.80,800.00 1009.20,799.20 1010.40,798.40"/>
    </edge>
    <edge id=":cF4_10" function="internal">
        <lane id=":cF4_10_0" index="0" speed="6.51" length="9.03" shape="1004.80,789.60 1005.15,792.05 1006.20,793.80 1007.95,794.85 1010.40,795.20"/>
    </edge>
    <edge id=":cF4_11" function="internal">
        <lane id=":cF4_11_0" index="0" speed="13.89" length="20.80" shape="1004.80,789.60 1004.80,810.40"/>
        <lane id=":cF4_11_1" index="1" speed="13.89" length="20.80" shape="1001.60,789.60 1001.60,810.40"/>
    </edge>
    <edge id=":cF4_13" function="internal">
        <lane id=":cF4_13_0" index="0" speed="9.26" length="5.01" shape="1001.60,789.60 1000.89,794.56"/>
    </edge>
    <edge id=":cF4_14" function="internal">
        <lane id=":cF4_14_0" index="0" speed="3.65" length="1.44" shape="1001.60,789.60 1000.80,790.80"/>
    </edge>
    <edge id=":cF4_24" function="internal">
        <lane id=":cF4_24_0" index="0" speed="9.26" length="14.34" shape="1000.89,794.56 1000.85,794.85 998.60,798.60 994.85,800.85 989.60,801.60"/>
    </edge>
    <edge id=":cF4_25" function="internal">
        <lane id=":cF4_25_0" index="0" speed="3.65" length="3.23" shape="1000.80,790.80 1000.00,791.20 999.20,790.80 998.40,789.60"/>
    </edge>
    <edge id=":cF4_15" function="internal">
        <lane id=":cF4_15_0" index="0" speed="6.51" length="9.03" shape="989.60,795.20 992.05,794.85 993.80,793.80 994.85,792.05 995.20,789.60"/>
    </edge>
    <edge id=":cF4_16" function="internal">
        <lane id=":cF4_16_0" index="0" speed="13.89" length="20.80" shape="989.60,795.20 1010.40,795.20"/>
        <lane id=":cF4_16_1" index="1" speed="13.89" length="20.80" shape="989.60,798.40 1010.40,798.40"/>
    </edge>
    <edge id=":cF4_18" function="internal">
        <lane id=":cF4_18_0" index="0" speed="9.26" length="5.01" shape="989.60,798.40 994.56,799.11"/>
    </edge>
    <edge id=":cF4_19" function="internal">
        <lane id=":cF4_19_0" index="0" speed="3.65" length="1.44" shape="989.60,798.40 990.80,799.20"/>
    </edge>
    <edge id=":cF4_26" function="internal">
        <lane id=":cF4_26_0" index="0" speed="9.26" length="14.34" shape="994.56,799.11 994.85,799.15 998.60,801.40 1000.85,805.15 1001.60,810.40"/>
    </edge>
    <edge id=":cF4_27" function="internal">
        <lane id=":cF4_27_0" index="0" speed="3.65" length="3.23" shape="990.80,799.20 991.20,800.00 990.80,800.80 989.60,801.60"/>
    </edge>
    <edge id=":cF5_0" function="internal">
        <lane id=":cF5_0_0" index="0" speed="8.96" length="18.06" shape="1004.80,993.60 1004.10,998.50 1002.00,1002.00 998.50,1004.10 993.60,1004.80"/>
        <lane id=":cF5_0_1" index="1" speed="7.66" length="12.90" shape="1001.60,993.60 1001.10,997.10 999.60,999.60 997.10,1001.10 993.60,1001.60"/>
    </edge>
    <edge id=":cF5_2" function="internal">
        <lane id=":cF5_2_0" index="0" speed="3.90" length="2.58" shape="993.60,995.20 994.30,995.10 994.80,994.80 995.10,994.30 995.20,993.60"/>
        <lane id=":cF5_2_1" index="1" speed="6.08" length="7.74" shape="993.60,998.40 995.70,998.10 997.20,997.20 998.10,995.70 998.40,993.60"/>
    </edge>
    <edge id=":h1f_0" function="internal">
        <lane id=":h1f_0_0" index="0" speed="18.05" length="8.81" shape="-5996.00,404.80 -5998.46,404.30 -6000.00,403.20 -6001.54,402.10 -6004.00,401.60"/>
    </edge>
    <edge id=":h1f_1" function="internal">
        <lane id=":h1f_1_0" index="0" speed="18.05" length="8.40" shape="-6004.00,398.40 -6001.54,397.90 -6000.00,396.80 -5998.46,395.70 -5996.00,395.20"/>
        <lane id=":h1f_1_1" index="1" speed="18.05" length="8.40" shape="-6004.00,398.40 -5996.00,398.40"/>
    </edge>
    <edge id=":h1fa_0" function="internal">
        <lane id=":h1fa_0_0" index="0" speed="13.89" length="14.40" shape="-6192.80,401.60 -6207.20,401.60"/>
    </edge>
    <edge id=":h1fa_1" function="internal">
        <lane id=":h1fa_1_0" index="0" speed="8.00" length="4.07" shape="-6192.80,401.60 -6196.65,401.05 -6196.80,400.96"/>
    </edge>
    <edge id=":h1fa_2" function="internal">
        <lane id=":h1fa_2_0" index="0" speed="3.65" length="1.44" shape="-6192.80,401.60 -6194.00,400.80"/>
    </edge>
    <edge id=":h1fa_9" function="internal">
        <lane id=":h1fa_9_0" index="0" speed="8.00" length="10.13" shape="-6196.80,400.96 -6199.40,399.40 -6201.05,396.65 -6201.60,392.80"/>
    </edge>
    <edge id=":h1fa_10" function="internal">
        <lane id=":h1fa_10_0" index="0" speed="3.65" length="3.23" shape="-6194.00,400.80 -6194.40,400.00 -6194.00,399.20 -6192.80,398.40"/>
    </edge>
    <edge id=":h1fa_3" function="internal">
        <lane id=":h1fa_3_0" index="0" speed="6.51" length="9.03" shape="-6198.40,392.80 -6198.05,395.25 -6197.00,397.00 -6195.25,398.05 -6192.80,398.40"/>
    </edge>
    <edge id=":h1fa_4" function="internal">
        <lane id=":h1fa_4_0" index="0" speed="8.00" length="14.19" shape="-6198.40,392.80 -6198.95,396.65 -6200.60,399.40 -6203.35,401.05 -6207.20,401.60"/>
    </edge>
    <edge id=":h1fa_5" function="internal">
        <lane id=":h1fa_5_0" index="0" speed="3.65" length="4.67" shape="-6198.40,392.80 -6199.20,394.00 -6200.00,394.40 -6200.80,394.00 -6201.60,392.80"/>
    </edge>
    <edge id=":h1fa_6" function="internal">
        <lane id=":h1fa_6_0" index="0" speed="6.51" length="9.03" shape="-6207.20,398.40 -6204.75,398.05 -6203.00,397.00 -6201.95,395.25 -6201.60,392.80"/>
    </edge>
    <edge id=":h1fa_7" function="internal">
        <lane id=":h1fa_7_0" index="0" speed="13.89" length="14.40" shape="-6207.20,398.40 -6192.80,398.40"/>
    </edge>
    <edge id=":h1fa_8" function="internal">
        <lane id=":h1fa_8_0" index="0" speed="3.65" length="1.44" shape="-6207.20,398.40 -6206.00,399.20"/>
    </edge>
    <edge id=":h1fa_11" function="internal">
        <lane id=":h1fa_11_0" index="0" speed="3.65" length="3.23" shape="-6206.00,399.20 -6205.60,400.00 -6206.00,400.80 -6207.20,401.60"/>
    </edge>
    <edge id=":h1fb_0" function="internal">
        <lane id=":h1fb_0_0" index="0" speed="3.90" length="2.58" shape="-6201.60,103.20 -6201.70,102.50 -6202.00,102.00 -6202.50,101.70 -6203.20,101.60"/>
    </edge>
    <edge id=":h1fb_1" function="internal">
        <lane id=":h1fb_1_0" index="0" speed="6.08" length="7.74" shape="-6203.20,98.40 -6201.10,98.70 -6199.60,99.60 -6198.70,101.10 -6198.40,103.20"/>
    </edge>
    <edge id=":h1fc_0" function="internal">
        <lane id=":h1fc_0_0" index="0" speed="6.08" length="7.74" shape="-6501.60,103.20 -6501.30,101.10 -6500.40,99.60 -6498.90,98.70 -6496.80,98.40"/>
    </edge>
    <edge id=":h1fc_1" function="internal">
        <lane id=":h1fc_1_0" index="0" speed="3.90" length="2.58" shape="-6496.80,101.60 -6497.50,101.70 -6498.00,102.00 -6498.30,102.50 -6498.40,103.20"/>
    </edge>
    <edge id=":h1fe_0" function="internal">
        <lane id=":h1fe_0_0" index="0" speed="6.08" length="7.74" shape="-6496.80,401.60 -6498.90,401.30 -6500.40,400.40 -6501.30,398.90 -6501.60,396.80"/>
    </edge>
    <edge id=":h1fe_1" function="internal">
        <lane id=":h1fe_1_0" index="0" speed="3.90" length="2.58" shape="-6498.40,396.80 -6498.30,397.50 -6498.00,398.00 -6497.50,398.30 -6496.80,398.40"/>
    </edge>
    <edge id=":h1m_0" function="internal">
        <lane id=":h1m_0_0" index="0" speed="22.22" length="14.40" shape="-2492.80,404.80 -2507.20,404.80"/>
        <lane id=":h1m_0_1" index="1" speed="22.22" length="14.40" shape="-2492.80,401.60 -2507.20,401.60"/>
    </edge>
    <edge id=":h1m_2" function="internal">
        <lane id=":h1m_2_0" index="0" speed="8.67" length="3.71" shape="-2492.80,401.60 -2496.44,400.89"/>
    </edge>
    <edge id=":h1m_3" function="internal">
        <lane id=":h1m_3_0" index="0" speed="3.65" length="1.44" shape="-2492.80,401.60 -2494.00,400.80"/>
    </edge>
    <edge id=":h1m_11" function="internal">
        <lane id=":h1m_11_0" index="0" speed="8.67" length="13.14" shape="-2496.44,400.89 -2496.65,400.85 -2499.40,398.60 -2501.05,394.85 -2501.60,389.60"/>
    </edge>
    <edge id=":h1m_12" function="internal">
        <lane id=":h1m_12_0" index="0" speed="3.65" length="3.23" shape="-2494.00,400.80 -2494.40,400.00 -2494.00,399.20 -2492.80,398.40"/>
    </edge>
    <edge id=":h1m_4" function="internal">
        <lane id=":h1m_4_0" index="0" speed="6.51" length="9.03" shape="-2498.40,389.60 -2498.05,392.05 -2497.00,393.80 -2495.25,394.85 -2492.80,395.20"/>
    </edge>
    <edge id=":h1m_5" function="internal">
        <lane id=":h1m_5_0" index="0" speed="8.67" length="16.85" shape="-2498.40,389.60 -2498.95,394.85 -2500.60,398.60 -2503.35,400.85 -2507.20,401.60"/>
    </edge>
    <edge id=":h1m_6" function="internal">
        <lane id=":h1m_6_0" index="0" speed="3.65" length="4.67" shape="-2498.40,389.60 -2499.20,390.80 -2500.00,391.20 -2500.80,390.80 -2501.60,389.60"/>
    </edge>
    <edge id=":h1m_7" function="internal">
        <lane id=":h1m_7_0" index="0" speed="6.51" length="9.03" shape="-2507.20,395.20 -2504.75,394.85 -2503.00,393.80 -2501.95,392.05 -2501.60,389.60"/>
    </edge>
    <edge id=":h1m_8" function="internal">
        <lane id=":h1m_8_0" index="0" speed="22.22" length="14.40" shape="-2507.20,395.20 -2492.80,395.20"/>
        <lane id=":h1m_8_1" index="1" speed="22.22" length="14.40" shape="-2507.20,398.40 -2492.80,398.40"/>
    </edge>
    <edge id=":h1m_10" function="internal">
        <lane id=":h1m_10_0" index="0" speed="3.65" length="1.44" shape="-2507.20,398.40 -2506.00,399.20"/>
    </edge>
    <edge id=":h1m_13" function="internal">
        <lane id=":h1m_13_0" index="0" speed="3.65" length="3.23" shape="-2506.00,399.20 -2505.60,400.00 -2506.00,400.80 -2507.20,401.60"/>
    </edge>
    <edge id=":h1ma_0" function="internal">
        <lane id=":h1ma_0_0" index="0" speed="13.89" length="14.40" shape="-2501.60,207.20 -2501.60,192.80"/>
    </edge>
    <edge id=":h1ma_1" function="internal">
        <lane id=":h1ma_1_0" index="0" speed="8.00" length="4.07" shape="-2501.60,207.20 -2501.05,203.35 -2500.96,203.20"/>
    </edge>
    <edge id=":h1ma_2" function="internal">
        <lane id=":h1ma_2_0" index="0" speed="3.65" length="1.44" shape="-2501.60,207.20 -2500.80,206.00"/>
    </edge>
    <edge id=":h1ma_9" function="internal">
        <lane id=":h1ma_9_0" index="0" speed="8.00" length="10.13" shape="-2500.96,203.20 -2499.40,200.60 -2496.65,198.95 -2492.80,198.40"/>
    </edge>
    <edge id=":h1ma_10" function="internal">
        <lane id=":h1ma_10_0" index="0" speed="3.65" length="3.23" shape="-2500.80,206.00 -2500.00,205.60 -2499.20,206.00 -2498.40,207.20"/>
    </edge>
    <edge id=":h1ma_3" function="internal">
        <lane id=":h1ma_3_0" index="0" speed="6.51" length="9.03" shape="-2492.80,201.60 -2495.25,201.95 -2497.00,203.00 -2498.05,204.75 -2498.40,207.20"/>
    </edge>
    <edge id=":h1ma_4" function="internal">
        <lane id=":h1ma_4_0" index="0" speed="8.00" length="14.19" shape="-2492.80,201.60 -2496.65,201.05 -2499.40,199.40 -2501.05,196.65 -2501.60,192.80"/>
    </edge>
    <edge id=":h1ma_5" function="internal">
        <lane id=":h1ma_5_0" index="0" speed="3.65" length="4.67" shape="-2492.80,201.60 -2494.00,200.80 -2494.40,200.00 -2494.00,199.20 -2492.80,198.40"/>
    </edge>
    <edge id=":h1ma_6" function="internal">
        <lane id=":h1ma_6_0" index="0" speed="6.51" length="9.03" shape="-2498.40,192.80 -2498.05,195.25 -2497.00,197.00 -2495.25,198.05 -2492.80,198.40"/>
    </edge>
    <edge id=":h1ma_7" function="internal">
        <lane id=":h1ma_7_0" index="0" speed="13.89" length="14.40" shape="-2498.40,192.80 -2498.40,207.20"/>
    </edge>
    <edge id=":h1ma_8" function="internal">
        <lane id=":h1ma_8_0" index="0" speed="3.65" length="1.44" shape="-2498.40,192.80 -2499.20,194.00"/>
    </edge>
    <edge id=":h1ma_11" function="internal">
        <lane id=":h1ma_11_0" index="0" speed="3.65" length="3.23" shape="-2499.20,194.00 -2500.00,194.40 -2500.80,194.00 -2501.60,192.80"/>
    </edge>
    <edge id=":h1mb_0" function="internal">
        <lane id=":h1mb_0_0" index="0" speed="6.08" length="7.74" shape="-2198.40,196.80 -2198.70,198.90 -2199.60,200.40 -2201.10,201.30 -2203.20,201.60"/>
    </edge>
    <edge id=":h1mb_1" function="internal">
        <lane id=":h1mb_1_0" index="0" speed="3.90" length="2.58" shape="-2203.20,198.40 -2202.50,198.30 -2202.00,198.00 -2201.70,197.50 -2201.60,196.80"/>
    </edge>
    <edge id=":h1mc_0" function="internal">
        <lane id=":h1mc_0_0" index="0" speed="3.90" length="2.58" shape="-2201.60,-96.80 -2201.70,-97.50 -2202.00,-98.00 -2202.50,-98.30 -2203.20,-98.40"/>
    </edge>
    <edge id=":h1mc_1" function="internal">
        <lane id=":h1mc_1_0" index="0" speed="6.08" length="7.74" shape="-2203.20,-101.60 -2201.10,-101.30 -2199.60,-100.40 -2198.70,-98.90 -2198.40,-96.80"/>
    </edge>
    <edge id=":h1me_0" function="internal">
        <lane id=":h1me_0_0" index="0" speed="6.08" length="7.74" shape="-2501.60,-96.80 -2501.30,-98.90 -2500.40,-100.40 -2498.90,-101.30 -2496.80,-101.60"/>
    </edge>
    <edge id=":h1me_1" function="internal">
        <lane id=":h1me_1_0" index="0" speed="3.90" length="2.58" shape="-2496.80,-98.40 -2497.50,-98.30 -2498.00,-98.00 -2498.30,-97.50 -2498.40,-96.80"/>
    </edge>
    <edge id=":h2f_0" function="internal">
        <lane id=":h2f_0_0" index="0" speed="18.05" length="8.40" shape="7004.00,601.60 7001.54,602.10 7000.00,603.20 6998.46,604.30 6996.00,604.80"/>
        <lane id=":h2f_0_1" index="1" speed="18.05" length="8.40" shape="7004.00,601.60 6996.00,601.60"/>
    </edge>
    <edge id=":h2f_2" function="internal">
        <lane id=":h2f_2_0" index="0" speed="18.05" length="8.81" shape="6996.00,595.20 6998.46,595.70 7000.00,596.80 7001.54,597.90 7004.00,598.40"/>
    </edge>
    <edge id=":h2fa_0" function="internal">
        <lane id=":h2fa_0_0" index="0" speed="6.51" length="9.03" shape="7198.40,607.20 7198.05,604.75 7197.00,603.00 7195.25,601.95 7192.80,601.60"/>
    </edge>
    <edge id=":h2fa_1" function="internal">
        <lane id=":h2fa_1_0" index="0" speed="8.00" length="14.19" shape="7198.40,607.20 7198.95,603.35 7200.60,600.60 7203.35,598.95 7207.20,598.40"/>
    </edge>
    <edge id=":h2fa_2" function="internal">
        <lane id=":h2fa_2_0" index="0" speed="3.65" length="4.67" shape="7198.40,607.20 7199.20,606.00 7200.00,605.60 7200.80,606.00 7201.60,607.20"/>
    </edge>
    <edge id=":h2fa_3" function="internal">
        <lane id=":h2fa_3_0" index="0" speed="6.51" length="9.03" shape="7207.20,601.60 7204.75,601.95 7203.00,603.00 7201.95,604.75 7201.60,607.20"/>
    </edge>
    <edge id=":h2fa_4" function="internal">
        <lane id=":h2fa_4_0" index="0" speed="13.89" length="14.40" shape="7207.20,601.60 7192.80,601.60"/>
    </edge>
    <edge id=":h2fa_5" function="internal">
        <lane id=":h2fa_5_0" index="0" speed="3.65" length="1.44" shape="7207.20,601.60 7206.00,600.80"/>
    </edge>
    <edge id=":h2fa_9" function="internal">
        <lane id=":h2fa_9_0" index="0" speed="3.65" length="3.23" shape="7206.00,600.80 7205.60,600.00 7206.00,599.20 7207.20,598.40"/>
    </edge>
    <edge id=":h2fa_6" function="internal">
        <lane id=":h2fa_6_0" index="0" speed="13.89" length="14.40" shape="7192.80,598.40 7207.20,598.40"/>
    </edge>
    <edge id=":h2fa_7" function="internal">
        <lane id=":h2fa_7_0" index="0" speed="8.00" length="4.07" shape="7192.80,598.40 7196.65,598.95 7196.80,599.04"/>
    </edge>
    <edge id=":h2fa_8" function="internal">
        <lane id=":h2fa_8_0" index="0" speed="3.65" length="1.44" shape="7192.80,598.40 7194.00,599.20"/>
    </edge>
    <edge id=":h2fa_10" function="internal">
        <lane id=":h2fa_10_0" index="0" speed="8.00" length="10.13" shape="7196.80,599.04 7199.40,600.60 7201.05,603.35 7201.60,607.20"/>
    </edge>
    <edge id=":h2fa_11" function="internal">
        <lane id=":h2fa_11_0" index="0" speed="3.65" length="3.23" shape="7194.00,599.20 7194.40,600.00 7194.00,600.80 7192.80,601.60"/>
    </edge>
    <edge id=":h2fb_0" function="internal">
        <lane id=":h2fb_0_0" index="0" speed="6.08" length="7.74" shape="7203.20,901.60 7201.10,901.30 7199.60,900.40 7198.70,898.90 7198.40,896.80"/>
    </edge>
    <edge id=":h2fb_1" function="internal">
        <lane id=":h2fb_1_0" index="0" speed="3.90" length="2.58" shape="7201.60,896.80 7201.70,897.50 7202.00,898.00 7202.50,898.30 7203.20,898.40"/>
    </edge>
    <edge id=":h2fc_0" function="internal">
        <lane id=":h2fc_0_0" index="0" speed="6.08" length="7.74" shape="7501.60,896.80 7501.30,898.90 7500.40,900.40 7498.90,901.30 7496.80,901.60"/>
    </edge>
    <edge id=":h2fc_1" function="internal">
        <lane id=":h2fc_1_0" index="0" speed="3.90" length="2.58" shape="7496.80,898.40 7497.50,898.30 7498.00,898.00 7498.30,897.50 7498.40,896.80"/>
    </edge>
    <edge id=":h2fe_0" function="internal">
        <lane id=":h2fe_0_0" index="0" speed="3.90" length="2.58" shape="7498.40,603.20 7498.30,602.50 7498.00,602.00 7497.50,601.70 7496.80,601.60"/>
    </edge>
    <edge id=":h2fe_1" function="internal">
        <lane id=":h2fe_1_0" index="0" speed="6.08" length="7.74" shape="7496.80,598.40 7498.90,598.70 7500.40,599.60 7501.30,601.10 7501.60,603.20"/>
    </edge>
    <edge id=":h2m_0" function="internal">
        <lane id=":h2m_0_0" index="0" speed="6.51" length="9.03" shape="3498.40,610.40 3498.05,607.95 3497.00,606.20 3495.25,605.15 3492.80,604.80"/>
    </edge>
    <edge id=":h2m_1" function="internal">
        <lane id=":h2m_1_0" index="0" speed="8.67" length="16.85" shape="3498.40,610.40 3498.95,605.15 3500.60,601.40 3503.35,599.15 3507.20,598.40"/>
    </edge>
    <edge id=":h2m_2" function="internal">
        <lane id=":h2m_2_0" index="0" speed="3.65" length="4.67" shape="3498.40,610.40 3499.20,609.20 3500.00,608.80 3500.80,609.20 3501.60,610.40"/>
    </edge>
    <edge id=":h2m_3" function="internal">
        <lane id=":h2m_3_0" index="0" speed="6.51" length="9.03" shape="3507.20,604.80 3504.75,605.15 3503.00,606.20 3501.95,607.95 3501.60,610.40"/>
    </edge>
    <edge id=":h2m_4" function="internal">
        <lane id=":h2m_4_0" index="0" speed="22.22" length="14.40" shape="3507.20,604.80 3492.80,604.80"/>
        <lane id=":h2m_4_1" index="1" speed="22.22" length="14.40" shape="3507.20,601.60 3492.80,601.60"/>
    </edge>
    <edge id=":h2m_6" function="internal">
        <lane id=":h2m_6_0" index="0" speed="3.65" length="1.44" shape="3507.20,601.60 3506.00,600.80"/>
    </edge>
    <edge id=":h2m_11" function="internal">
        <lane id=":h2m_11_0" index="0" speed="3.65" length="3.23" shape="3506.00,600.80 3505.60,600.00 3506.00,599.20 3507.20,598.40"/>
    </edge>
    <edge id=":h2m_7" function="internal">
        <lane id=":h2m_7_0" index="0" speed="22.22" length="14.40" shape="3492.80,595.20 3507.20,595.20"/>
        <lane id=":h2m_7_1" index="1" speed="22.22" length="14.40" shape="3492.80,598.40 3507.20,598.40"/>
    </edge>
    <edge id=":h2m_9" function="internal">
        <lane id=":h2m_9_0" index="0" speed="8.67" length="3.71" shape="3492.80,598.40 3496.44,599.11"/>
    </edge>
    <edge id=":h2m_10" function="internal">
        <lane id=":h2m_10_0" index="0" speed="3.65" length="1.44" shape="3492.80,598.40 3494.00,599.20"/>
    </edge>
    <edge id=":h2m_12" function="internal">
        <lane id=":h2m_12_0" index="0" speed="8.67" length="13.14" shape="3496.44,599.11 3496.65,599.15 3499.40,601.40 3501.05,605.15 3501.60,610.40"/>
    </edge>
    <edge id=":h2m_13" function="internal">
        <lane id=":h2m_13_0" index="0" speed="3.65" length="3.23" shape="3494.00,599.20 3494.40,600.00 3494.00,600.80 3492.80,601.60"/>
    </edge>
    <edge id=":h2ma_0" function="internal">
        <lane id=":h2ma_0_0" index="0" speed="6.51" length="9.03" shape="3498.40,807.20 3498.05,804.75 3497.00,803.00 3495.25,801.95 3492.80,801.60"/>
    </edge>
    <edge id=":h2ma_1" function="internal">
        <lane id=":h2ma_1_0" index="0" speed="13.89" length="14.40" shape="3498.40,807.20 3498.40,792.80"/>
    </edge>
    <edge id=":h2ma_2" function="internal">
        <lane id=":h2ma_2_0" index="0" speed="3.65" length="1.44" shape="3498.40,807.20 3499.20,806.00"/>
    </edge>
    <edge id=":h2ma_9" function="internal">
        <lane id=":h2ma_9_0" index="0" speed="3.65" length="3.23" shape="3499.20,806.00 3500.00,805.60 3500.80,806.00 3501.60,807.20"/>
    </edge>
    <edge id=":h2ma_3" function="internal">
        <lane id=":h2ma_3_0" index="0" speed="13.89" length="14.40" shape="3501.60,792.80 3501.60,807.20"/>
    </edge>
    <edge id=":h2ma_4" function="internal">
        <lane id=":h2ma_4_0" index="0" speed="8.00" length="4.07" shape="3501.60,792.80 3501.05,796.65 3500.96,796.80"/>
    </edge>
    <edge id=":h2ma_5" function="internal">
        <lane id=":h2ma_5_0" index="0" speed="3.65" length="1.44" shape="3501.60,792.80 3500.80,794.00"/>
    </edge>
    <edge id=":h2ma_10" function="internal">
        <lane id=":h2ma_10_0" index="0" speed="8.00" length="10.13" shape="3500.96,796.80 3499.40,799.40 3496.65,801.05 3492.80,801.60"/>
    </edge>
    <edge id=":h2ma_11" function="internal">
        <lane id=":h2ma_11_0" index="0" speed="3.65" length="3.23" shape="3500.80,794.00 3500.00,794.40 3499.20,794.00 3498.40,792.80"/>
    </edge>
    <edge id=":h2ma_6" function="internal">
        <lane id=":h2ma_6_0" index="0" speed="6.51" length="9.03" shape="3492.80,798.40 3495.25,798.05 3497.00,797.00 3498.05,795.25 3498.40,792.80"/>
    </edge>
    <edge id=":h2ma_7" function="internal">
        <lane id=":h2ma_7_0" index="0" speed="8.00" length="14.19" shape="3492.80,798.40 3496.65,798.95 3499.40,800.60 3501.05,803.35 3501.60,807.20"/>
    </edge>
    <edge id=":h2ma_8" function="internal">
        <lane id=":h2ma_8_0" index="0" speed="3.65" length="4.67" shape="3492.80,798.40 3494.00,799.20 3494.40,800.00 3494.00,800.80 3492.80,801.60"/>
    </edge>
    <edge id=":h2mb_0" function="internal">
        <lane id=":h2mb_0_0" index="0" speed="6.08" length="7.74" shape="3198.40,803.20 3198.70,801.10 3199.60,799.60 3201.10,798.70 3203.20,798.40"/>
    </edge>
    <edge id=":h2mb_1" function="internal">
        <lane id=":h2mb_1_0" index="0" speed="3.90" length="2.58" shape="3203.20,801.60 3202.50,801.70 3202.00,802.00 3201.70,802.50 3201.60,803.20"/>
    </edge>
    <edge id=":h2mc_0" function="internal">
        <lane id=":h2mc_0_0" index="0" speed="6.08" length="7.74" shape="3203.20,1101.60 3201.10,1101.30 3199.60,1100.40 3198.70,1098.90 3198.40,1096.80"/>
    </edge>
    <edge id=":h2mc_1" function="internal">
        <lane id=":h2mc_1_0" index="0" speed="3.90" length="2.58" shape="3201.60,1096.80 3201.70,1097.50 3202.00,1098.00 3202.50,1098.30 3203.20,1098.40"/>
    </edge>
    <edge id=":h2me_0" function="internal">
        <lane id=":h2me_0_0" index="0" speed="6.08" length="7.74" shape="3501.60,1096.80 3501.30,1098.90 3500.40,1100.40 3498.90,1101.30 3496.80,1101.60"/>
    </edge>
    <edge id=":h2me_1" function="internal">
        <lane id=":h2me_1_0" index="0" speed="3.90" length="2.58" shape="3496.80,1098.40 3497.50,1098.30 3498.00,1098.00 3498.30,1097.50 3498.40,1096.80"/>
    </edge>
    <edge id=":h3f_0" function="internal">
        <lane id=":h3f_0_0" index="0" speed="18.05" length="8.40" shape="598.40,7004.00 597.90,7001.54 596.80,7000.00 595.70,6998.46 595.20,6996.00"/>
        <lane id=":h3f_0_1" index="1" speed="18.05" length="8.40" shape="598.40,7004.00 598.40,6996.00"/>
    </edge>
    <edge id=":h3f_2" function="internal">
        <lane id=":h3f_2_0" index="0" speed="18.05" length="8.81" shape="604.80,6996.00 604.30,6998.46 603.20,7000.00 602.10,7001.54 601.60,7004.00"/>
    </edge>
    <edge id=":h3fa_0" function="internal">
        <lane id=":h3fa_0_0" index="0" speed="6.51" length="9.03" shape="598.40,7207.20 598.05,7204.75 597.00,7203.00 595.25,7201.95 592.80,7201.60"/>
    </edge>
    <edge id=":h3fa_1" function="internal">
        <lane id=":h3fa_1_0" index="0" speed="13.89" length="14.40" shape="598.40,7207.20 598.40,7192.80"/>
    </edge>
    <edge id=":h3fa_2" function="internal">
        <lane id=":h3fa_2_0" index="0" speed="3.65" length="1.44" shape="598.40,7207.20 599.20,7206.00"/>
    </edge>
    <edge id=":h3fa_9" function="internal">
        <lane id=":h3fa_9_0" index="0" speed="3.65" length="3.23" shape="599.20,7206.00 600.00,7205.60 600.80,7206.00 601.60,7207.20"/>
    </edge>
    <edge id=":h3fa_3" function="internal">
        <lane id=":h3fa_3_0" index="0" speed="13.89" length="14.40" shape="601.60,7192.80 601.60,7207.20"/>
    </edge>
    <edge id=":h3fa_4" function="internal">
        <lane id=":h3fa_4_0" index="0" speed="8.00" length="4.07" shape="601.60,7192.80 601.05,7196.65 600.96,7196.80"/>
    </edge>
    <edge id=":h3fa_5" function="internal">
        <lane id=":h3fa_5_0" index="0" speed="3.65" length="1.44" shape="601.60,7192.80 600.80,7194.00"/>
    </edge>
    <edge id=":h3fa_10" function="internal">
        <lane id=":h3fa_10_0" index="0" speed="8.00" length="10.13" shape="600.96,7196.80 599.40,7199.40 596.65,7201.05 592.80,7201.60"/>
    </edge>
    <edge id=":h3fa_11" function="internal">
        <lane id=":h3fa_11_0" index="0" speed="3.65" length="3.23" shape="600.80,7194.00 600.00,7194.40 599.20,7194.00 598.40,7192.80"/>
    </edge>
    <edge id=":h3fa_6" function="internal">
        <lane id=":h3fa_6_0" index="0" speed="6.51" length="9.03" shape="592.80,7198.40 595.25,7198.05 597.00,7197.00 598.05,7195.25 598.40,7192.80"/>
    </edge>
    <edge id=":h3fa_7" function="internal">
        <lane id=":h3fa_7_0" index="0" speed="8.00" length="14.19" shape="592.80,7198.40 596.65,7198.95 599.40,7200.60 601.05,7203.35 601.60,7207.20"/>
    </edge>
    <edge id=":h3fa_8" function="internal">
        <lane id=":h3fa_8_0" index="0" speed="3.65" length="4.67" shape="592.80,7198.40 594.00,7199.20 594.40,7200.00 594.00,7200.80 592.80,7201.60"/>
    </edge>
    <edge id=":h3fb_0" function="internal">
        <lane id=":h3fb_0_0" index="0" speed="6.08" length="7.74" shape="298.40,7203.20 298.70,7201.10 299.60,7199.60 301.10,7198.70 303.20,7198.40"/>
    </edge>
    <edge id=":h3fb_1" function="internal">
        <lane id=":h3fb_1_0" index="0" speed="3.90" length="2.58" shape="303.20,7201.60 302.50,7201.70 302.00,7202.00 301.70,7202.50 301.60,7203.20"/>
    </edge>
    <edge id=":h3fc_0" function="internal">
        <lane id=":h3fc_0_0" index="0" speed="6.08" length="7.74" shape="303.20,7501.60 301.10,7501.30 299.60,7500.40 298.70,7498.90 298.40,7496.80"/>
    </edge>
    <edge id=":h3fc_1" function="internal">
        <lane id=":h3fc_1_0" index="0" speed="3.90" length="2.58" shape="301.60,7496.80 301.70,7497.50 302.00,7498.00 302.50,7498.30 303.20,7498.40"/>
    </edge>
    <edge id=":h3fe_0" function="internal">
        <lane id=":h3fe_0_0" index="0" speed="6.08" length="7.74" shape="601.60,7496.80 601.30,7498.90 600.40,7500.40 598.90,7501.30 596.80,7501.60"/>
    </edge>
    <edge id=":h3fe_1" function="internal">
        <lane id=":h3fe_1_0" index="0" speed="3.90" length="2.58" shape="596.80,7498.40 597.50,7498.30 598.00,7498.00 598.30,7497.50 598.40,7496.80"/>
    </edge>
    <edge id=":h3m_0" function="internal">
        <lane id=":h3m_0_0" index="0" speed="6.51" length="9.03" shape="595.20,3507.20 594.85,3504.75 593.80,3503.00 592.05,3501.95 589.60,3501.60"/>
    </edge>
    <edge id=":h3m_1" function="internal">
        <lane id=":h3m_1_0" index="0" speed="22.22" length="14.40" shape="595.20,3507.20 595.20,3492.80"/>
        <lane id=":h3m_1_1" index="1" speed="22.22" length="14.40" shape="598.40,3507.20 598.40,3492.80"/>
    </edge>
    <edge id=":h3m_3" function="internal">
        <lane id=":h3m_3_0" index="0" speed="3.65" length="1.44" shape="598.40,3507.20 599.20,3506.00"/>
    </edge>
    <edge id=":h3m_11" function="internal">
        <lane id=":h3m_11_0" index="0" speed="3.65" length="3.23" shape="599.20,3506.00 600.00,3505.60 600.80,3506.00 601.60,3507.20"/>
    </edge>
    <edge id=":h3m_4" function="internal">
        <lane id=":h3m_4_0" index="0" speed="22.22" length="14.40" shape="604.80,3492.80 604.80,3507.20"/>
        <lane id=":h3m_4_1" index="1" speed="22.22" length="14.40" shape="601.60,3492.80 601.60,3507.20"/>
    </edge>
    <edge id=":h3m_6" function="internal">
        <lane id=":h3m_6_0" index="0" speed="8.67" length="3.71" shape="601.60,3492.80 600.89,3496.44"/>
    </edge>
    <edge id=":h3m_7" function="internal">
        <lane id=":h3m_7_0" index="0" speed="3.65" length="1.44" shape="601.60,3492.80 600.80,3494.00"/>
    </edge>
    <edge id=":h3m_12" function="internal">
        <lane id=":h3m_12_0" index="0" speed="8.67" length="13.14" shape="600.89,3496.44 600.85,3496.65 598.60,3499.40 594.85,3501.05 589.60,3501.60"/>
    </edge>
    <edge id=":h3m_13" function="internal">
        <lane id=":h3m_13_0" index="0" speed="3.65" length="3.23" shape="600.80,3494.00 600.00,3494.40 599.20,3494.00 598.40,3492.80"/>
    </edge>
    <edge id=":h3m_8" function="internal">
        <lane id=":h3m_8_0" index="0" speed="6.51" length="9.03" shape="589.60,3498.40 592.05,3498.05 593.80,3497.00 594.85,3495.25 595.20,3492.80"/>
    </edge>
    <edge id=":h3m_9" function="internal">
        <lane id=":h3m_9_0" index="0" speed="8.67" length="16.85" shape="589.60,3498.40 594.85,3498.95 598.60,3500.60 600.85,3503.35 601.60,3507.20"/>
    </edge>
    <edge id=":h3m_10" function="internal">
        <lane id=":h3m_10_0" index="0" speed="3.65" length="4.67" shape="589.60,3498.40 590.80,3499.20 591.20,3500.00 590.80,3500.80 589.60,3501.60"/>
    </edge>
    <edge id=":h3ma_0" function="internal">
        <lane id=":h3ma_0_0" index="0" speed="13.89" length="14.40" shape="407.20,3501.60 392.80,3501.60"/>
    </edge>
    <edge id=":h3ma_1" function="internal">
        <lane id=":h3ma_1_0" index="0" speed="8.00" length="4.07" shape="407.20,3501.60 403.35,3501.05 403.20,3500.96"/>
    </edge>
    <edge id=":h3ma_2" function="internal">
        <lane id=":h3ma_2_0" index="0" speed="3.65" length="1.44" shape="407.20,3501.60 406.00,3500.80"/>
    </edge>
    <edge id=":h3ma_9" function="internal">
        <lane id=":h3ma_9_0" index="0" speed="8.00" length="10.13" shape="403.20,3500.96 400.60,3499.40 398.95,3496.65 398.40,3492.80"/>
    </edge>
    <edge id=":h3ma_10" function="internal">
        <lane id=":h3ma_10_0" index="0" speed="3.65" length="3.23" shape="406.00,3500.80 405.60,3500.00 406.00,3499.20 407.20,3498.40"/>
    </edge>
    <edge id=":h3ma_3" function="internal">
        <lane id=":h3ma_3_0" index="0" speed="6.51" length="9.03" shape="401.60,3492.80 401.95,3495.25 403.00,3497.00 404.75,3498.05 407.20,3498.40"/>
    </edge>
    <edge id=":h3ma_4" function="internal">
        <lane id=":h3ma_4_0" index="0" speed="8.00" length="14.19" shape="401.60,3492.80 401.05,3496.65 399.40,3499.40 396.65,3501.05 392.80,3501.60"/>
    </edge>
    <edge id=":h3ma_5" function="internal">
        <lane id=":h3ma_5_0" index="0" speed="3.65" length="4.67" shape="401.60,3492.80 400.80,3494.00 400.00,3494.40 399.20,3494.00 398.40,3492.80"/>
    </edge>
    <edge id=":h3ma_6" function="internal">
        <lane id=":h3ma_6_0" index="0" speed="6.51" length="9.03" shape="392.80,3498.40 395.25,3498.05 397.00,3497.00 398.05,3495.25 398.40,3492.80"/>
    </edge>
    <edge id=":h3ma_7" function="internal">
        <lane id=":h3ma_7_0" index="0" speed="13.89" length="14.40" shape="392.80,3498.40 407.20,3498.40"/>
    </edge>
    <edge id=":h3ma_8" function="internal">
        <lane id=":h3ma_8_0" index="0" speed="3.65" length="1.44" shape="392.80,3498.40 394.00,3499.20"/>
    </edge>
    <edge id=":h3ma_11" function="internal">
        <lane id=":h3ma_11_0" index="0" speed="3.65" length="3.23" shape="394.00,3499.20 394.40,3500.00 394.00,3500.80 392.80,3501.60"/>
    </edge>
    <edge id=":h3mb_0" function="internal">
        <lane id=":h3mb_0_0" index="0" speed="3.90" length="2.58" shape="398.40,3203.20 398.30,3202.50 398.00,3202.00 397.50,3201.70 396.80,3201.60"/>
    </edge>
    <edge id=":h3mb_1" function="internal">
        <lane id=":h3mb_1_0" index="0" speed="6.08" length="7.74" shape="396.80,3198.40 398.90,3198.70 400.40,3199.60 401.30,3201.10 401.60,3203.20"/>
    </edge>
    <edge id=":h3mc_0" function="internal">
        <lane id=":h3mc_0_0" index="0" speed="6.08" length="7.74" shape="98.40,3203.20 98.70,3201.10 99.60,3199.60 101.10,3198.70 103.20,3198.40"/>
    </edge>
    <edge id=":h3mc_1" function="internal">
        <lane id=":h3mc_1_0" index="0" speed="3.90" length="2.58" shape="103.20,3201.60 102.50,3201.70 102.00,3202.00 101.70,3202.50 101.60,3203.20"/>
    </edge>
    <edge id=":h3me_0" function="internal">
        <lane id=":h3me_0_0" index="0" speed="6.08" length="7.74" shape="103.20,3501.60 101.10,3501.30 99.60,3500.40 98.70,3498.90 98.40,3496.80"/>
    </edge>
    <edge id=":h3me_1" function="internal">
        <lane id=":h3me_1_0" index="0" speed="3.90" length="2.58" shape="101.60,3496.80 101.70,3497.50 102.00,3498.00 102.50,3498.30 103.20,3498.40"/>
    </edge>
    <edge id=":h4f_0" function="internal">
        <lane id=":h4f_0_0" index="0" speed="18.05" length="8.81" shape="395.20,-5996.00 395.70,-5998.46 396.80,-6000.00 397.90,-6001.54 398.40,-6004.00"/>
    </edge>
    <edge id=":h4f_1" function="internal">
        <lane id=":h4f_1_0" index="0" speed="18.05" length="8.40" shape="401.60,-6004.00 402.10,-6001.54 403.20,-6000.00 404.30,-5998.46 404.80,-5996.00"/>
        <lane id=":h4f_1_1" index="1" speed="18.05" length="8.40" shape="401.60,-6004.00 401.60,-5996.00"/>
    </edge>
    <edge id=":h4fa_0" function="internal">
        <lane id=":h4fa_0_0" index="0" speed="13.89" length="14.40" shape="398.40,-6192.80 398.40,-6207.20"/>
    </edge>
    <edge id=":h4fa_1" function="internal">
        <lane id=":h4fa_1_0" index="0" speed="8.00" length="4.07" shape="398.40,-6192.80 398.95,-6196.65 399.04,-6196.80"/>
    </edge>
    <edge id=":h4fa_2" function="internal">
        <lane id=":h4fa_2_0" index="0" speed="3.65" length="1.44" shape="398.40,-6192.80 399.20,-6194.00"/>
    </edge>
    <edge id=":h4fa_9" function="internal">
        <lane id=":h4fa_9_0" index="0" speed="8.00" length="10.13" shape="399.04,-6196.80 400.60,-6199.40 403.35,-6201.05 407.20,-6201.60"/>
    </edge>
    <edge id=":h4fa_10" function="internal">
        <lane id=":h4fa_10_0" index="0" speed="3.65" length="3.23" shape="399.20,-6194.00 400.00,-6194.40 400.80,-6194.00 401.60,-6192.80"/>
    </edge>
    <edge id=":h4fa_3" function="internal">
        <lane id=":h4fa_3_0" index="0" speed="6.51" length="9.03" shape="407.20,-6198.40 404.75,-6198.05 403.00,-6197.00 401.95,-6195.25 401.60,-6192.80"/>
    </edge>
    <edge id=":h4fa_4" function="internal">
        <lane id=":h4fa_4_0" index="0" speed="8.00" length="14.19" shape="407.20,-6198.40 403.35,-6198.95 400.60,-6200.60 398.95,-6203.35 398.40,-6207.20"/>
    </edge>
    <edge id=":h4fa_5" function="internal">
        <lane id=":h4fa_5_0" index="0" speed="3.65" length="4.67" shape="407.20,-6198.40 406.00,-6199.20 405.60,-6200.00 406.00,-6200.80 407.20,-6201.60"/>
    </edge>
    <edge id=":h4fa_6" function="internal">
        <lane id=":h4fa_6_0" index="0" speed="6.51" length="9.03" shape="401.60,-6207.20 401.95,-6204.75 403.00,-6203.00 404.75,-6201.95 407.20,-6201.60"/>
    </edge>
    <edge id=":h4fa_7" function="internal">
        <lane id=":h4fa_7_0" index="0" speed="13.89" length="14.40" shape="401.60,-6207.20 401.60,-6192.80"/>
    </edge>
    <edge id=":h4fa_8" function="internal">
        <lane id=":h4fa_8_0" index="0" speed="3.65" length="1.44" shape="401.60,-6207.20 400.80,-6206.00"/>
    </edge>
    <edge id=":h4fa_11" function="internal">
        <lane id=":h4fa_11_0" index="0" speed="3.65" length="3.23" shape="400.80,-6206.00 400.00,-6205.60 399.20,-6206.00 398.40,-6207.20"/>
    </edge>
    <edge id=":h4fb_0" function="internal">
        <lane id=":h4fb_0_0" index="0" speed="6.08" length="7.74" shape="701.60,-6203.20 701.30,-6201.10 700.40,-6199.60 698.90,-6198.70 696.80,-6198.40"/>
    </edge>
    <edge id=":h4fb_1" function="internal">
        <lane id=":h4fb_1_0" index="0" speed="3.90" length="2.58" shape="696.80,-6201.60 697.50,-6201.70 698.00,-6202.00 698.30,-6202.50 698.40,-6203.20"/>
    </edge>
    <edge id=":h4fc_0" function="internal">
        <lane id=":h4fc_0_0" index="0" speed="3.90" length="2.58" shape="698.40,-6496.80 698.30,-6497.50 698.00,-6498.00 697.50,-6498.30 696.80,-6498.40"/>
    </edge>
    <edge id=":h4fc_1" function="internal">
        <lane id=":h4fc_1_0" index="0" speed="6.08" length="7.74" shape="696.80,-6501.60 698.90,-6501.30 700.40,-6500.40 701.30,-6498.90 701.60,-6496.80"/>
    </edge>
    <edge id=":h4fe_0" function="internal">
        <lane id=":h4fe_0_0" index="0" speed="6.08" length="7.74" shape="398.40,-6496.80 398.70,-6498.90 399.60,-6500.40 401.10,-6501.30 403.20,-6501.60"/>
    </edge>
    <edge id=":h4fe_1" function="internal">
        <lane id=":h4fe_1_0" index="0" speed="3.90" length="2.58" shape="403.20,-6498.40 402.50,-6498.30 402.00,-6498.00 401.70,-6497.50 401.60,-6496.80"/>
    </edge>
    <edge id=":h4m_0" function="internal">
        <lane id=":h4m_0_0" index="0" speed="22.22" length="14.40" shape="395.20,-2492.80 395.20,-2507.20"/>
        <lane id=":h4m_0_1" index="1" speed="22.22" length="14.40" shape="398.40,-2492.80 398.40,-2507.20"/>
    </edge>
    <edge id=":h4m_2" function="internal">
        <lane id=":h4m_2_0" index="0" speed="8.67" length="3.71" shape="398.40,-2492.80 399.11,-2496.44"/>
    </edge>
    <edge id=":h4m_3" function="internal">
        <lane id=":h4m_3_0" index="0" speed="3.65" length="1.44" shape="398.40,-2492.80 399.20,-2494.00"/>
    </edge>
    <edge id=":h4m_11" function="internal">
        <lane id=":h4m_11_0" index="0" speed="8.67" length="13.14" shape="399.11,-2496.44 399.15,-2496.65 401.40,-2499.40 405.15,-2501.05 410.40,-2501.60"/>
    </edge>
    <edge id=":h4m_12" function="internal">
        <lane id=":h4m_12_0" index="0" speed="3.65" length="3.23" shape="399.20,-2494.00 400.00,-2494.40 400.80,-2494.00 401.60,-2492.80"/>
    </edge>
    <edge id=":h4m_4" function="internal">
        <lane id=":h4m_4_0" index="0" speed="6.51" length="9.03" shape="410.40,-2498.40 407.95,-2498.05 406.20,-2497.00 405.15,-2495.25 404.80,-2492.80"/>
    </edge>
    <edge id=":h4m_5" function="internal">
        <lane id=":h4m_5_0" index="0" speed="8.67" length="16.85" shape="410.40,-2498.40 405.15,-2498.95 401.40,-2500.60 399.15,-2503.35 398.40,-2507.20"/>
    </edge>
    <edge id=":h4m_6" function="internal">
        <lane id=":h4m_6_0" index="0" speed="3.65" length="4.67" shape="410.40,-2498.40 409.20,-2499.20 408.80,-2500.00 409.20,-2500.80 410.40,-2501.60"/>
    </edge>
    <edge id=":h4m_7" function="internal">
        <lane id=":h4m_7_0" index="0" speed="6.51" length="9.03" shape="404.80,-2507.20 405.15,-2504.75 406.20,-2503.00 407.95,-2501.95 410.40,-2501.60"/>
    </edge>
    <edge id=":h4m_8" function="internal">
        <lane id=":h4m_8_0" index="0" speed="22.22" length="14.40" shape="404.80,-2507.20 404.80,-2492.80"/>
        <lane id=":h4m_8_1" index="1" speed="22.22" length="14.40" shape="401.60,-2507.20 401.60,-2492.80"/>
    </edge>
    <edge id=":h4m_10" function="internal">
        <lane id=":h4m_10_0" index="0" speed="3.65" length="1.44" shape="401.60,-2507.20 400.80,-2506.00"/>
    </edge>
    <edge id=":h4m_13" function="internal">
        <lane id=":h4m_13_0" index="0" speed="3.65" length="3.23" shape="400.80,-2506.00 400.00,-2505.60 399.20,-2506.00 398.40,-2507.20"/>
    </edge>
    <edge id=":h4ma_0" function="internal">
        <lane id=":h4ma_0_0" index="0" speed="6.51" length="9.03" shape="598.40,-2492.80 598.05,-2495.25 597.00,-2497.00 595.25,-2498.05 592.80,-2498.40"/>
    </edge>
    <edge id=":h4ma_1" function="internal">
        <lane id=":h4ma_1_0" index="0" speed="8.00" length="14.19" shape="598.40,-2492.80 598.95,-2496.65 600.60,-2499.40 603.35,-2501.05 607.20,-2501.60"/>
    </edge>
    <edge id=":h4ma_2" function="internal">
        <lane id=":h4ma_2_0" index="0" speed="3.65" length="4.67" shape="598.40,-2492.80 599.20,-2494.00 600.00,-2494.40 600.80,-2494.00 601.60,-2492.80"/>
    </edge>
    <edge id=":h4ma_3" function="internal">
        <lane id=":h4ma_3_0" index="0" speed="6.51" length="9.03" shape="607.20,-2498.40 604.75,-2498.05 603.00,-2497.00 601.95,-2495.25 601.60,-2492.80"/>
    </edge>
    <edge id=":h4ma_4" function="internal">
        <lane id=":h4ma_4_0" index="0" speed="13.89" length="14.40" shape="607.20,-2498.40 592.80,-2498.40"/>
    </edge>
    <edge id=":h4ma_5" function="internal">
        <lane id=":h4ma_5_0" index="0" speed="3.65" length="1.44" shape="607.20,-2498.40 606.00,-2499.20"/>
    </edge>
    <edge id=":h4ma_9" function="internal">
        <lane id=":h4ma_9_0" index="0" speed="3.65" length="3.23" shape="606.00,-2499.20 605.60,-2500.00 606.00,-2500.80 607.20,-2501.60"/>
    </edge>
    <edge id=":h4ma_6" function="internal">
        <lane id=":h4ma_6_0" index="0" speed="13.89" length="14.40" shape="592.80,-2501.60 607.20,-2501.60"/>
    </edge>
    <edge id=":h4ma_7" function="internal">
        <lane id=":h4ma_7_0" index="0" speed="8.00" length="4.07" shape="592.80,-2501.60 596.65,-2501.05 596.80,-2500.96"/>
    </edge>
    <edge id=":h4ma_8" function="internal">
        <lane id=":h4ma_8_0" index="0" speed="3.65" length="1.44" shape="592.80,-2501.60 594.00,-2500.80"/>
    </edge>
    <edge id=":h4ma_10" function="internal">
        <lane id=":h4ma_10_0" index="0" speed="8.00" length="10.13" shape="596.80,-2500.96 599.40,-2499.40 601.05,-2496.65 601.60,-2492.80"/>
    </edge>
    <edge id=":h4ma_11" function="internal">
        <lane id=":h4ma_11_0" index="0" speed="3.65" length="3.23" shape="594.00,-2500.80 594.40,-2500.00 594.00,-2499.20 592.80,-2498.40"/>
    </edge>
    <edge id=":h4mb_0" function="internal">
        <lane id=":h4mb_0_0" index="0" speed="6.08" length="7.74" shape="603.20,-2198.40 601.10,-2198.70 599.60,-2199.60 598.70,-2201.10 598.40,-2203.20"/>
    </edge>
    <edge id=":h4mb_1" function="internal">
        <lane id=":h4mb_1_0" index="0" speed="3.90" length="2.58" shape="601.60,-2203.20 601.70,-2202.50 602.00,-2202.00 602.50,-2201.70 603.20,-2201.60"/>
    </edge>
    <edge id=":h4mc_0" function="internal">
        <lane id=":h4mc_0_0" index="0" speed="6.08" length="7.74" shape="901.60,-2203.20 901.30,-2201.10 900.40,-2199.60 898.90,-2198.70 896.80,-2198.40"/>
    </edge>
    <edge id=":h4mc_1" function="internal">
        <lane id=":h4mc_1_0" index="0" speed="3.90" length="2.58" shape="896.80,-2201.60 897.50,-2201.70 898.00,-2202.00 898.30,-2202.50 898.40,-2203.20"/>
    </edge>
    <edge id=":h4me_0" function="internal">
        <lane id=":h4me_0_0" index="0" speed="3.90" length="2.58" shape="898.40,-2496.80 898.30,-2497.50 898.00,-2498.00 897.50,-2498.30 896.80,-2498.40"/>
    </edge>
    <edge id=":h4me_1" function="internal">
        <lane id=":h4me_1_0" index="0" speed="6.08" length="7.74" shape="896.80,-2501.60 898.90,-2501.30 900.40,-2500.40 901.30,-2498.90 901.60,-2496.80"/>
    </edge>
    <edge id=":hdNE_0" function="internal">
        <lane id=":hdNE_0_0" index="0" speed="18.05" length="8.40" shape="3101.70,3103.96 3099.60,3102.57 3097.74,3102.26 3095.87,3101.95 3093.78,3100.57"/>
        <lane id=":hdNE_0_1" index="1" speed="18.05" length="8.40" shape="3101.70,3103.96 3096.04,3098.30"/>
    </edge>
    <edge id=":hdNE_2" function="internal">
        <lane id=":hdNE_2_0" index="0" speed="18.05" length="8.81" shape="3100.57,3093.78 3101.95,3095.87 3102.26,3097.74 3102.57,3099.60 3103.96,3101.70"/>
    </edge>
    <edge id=":hdNEa_0" function="internal">
        <lane id=":hdNEa_0_0" index="0" speed="6.51" length="9.03" shape="3245.38,3247.64 3243.40,3246.16 3241.42,3245.66 3239.44,3246.16 3237.46,3247.64"/>
    </edge>
    <edge id=":hdNEa_1" function="internal">
        <lane id=":hdNEa_1_0" index="0" speed="13.89" length="14.40" shape="3245.38,3247.64 3235.20,3237.46"/>
    </edge>
    <edge id=":hdNEa_2" function="internal">
        <lane id=":hdNEa_2_0" index="0" speed="3.65" length="1.44" shape="3245.38,3247.64 3245.10,3246.23"/>
    </edge>
    <edge id=":hdNEa_9" function="internal">
        <lane id=":hdNEa_9_0" index="0" speed="3.65" length="3.23" shape="3245.10,3246.23 3245.38,3245.38 3246.23,3245.10 3247.64,3245.38"/>
    </edge>
    <edge id=":hdNEa_3" function="internal">
        <lane id=":hdNEa_3_0" index="0" speed="13.89" length="14.40" shape="3237.46,3235.20 3247.64,3245.38"/>
    </edge>
    <edge id=":hdNEa_4" function="internal">
        <lane id=":hdNEa_4_0" index="0" speed="8.00" length="4.07" shape="3237.46,3235.20 3239.79,3238.31 3239.84,3238.48"/>
    </edge>
    <edge id=":hdNEa_5" function="internal">
        <lane id=":hdNEa_5_0" index="0" speed="3.65" length="1.44" shape="3237.46,3235.20 3237.74,3236.61"/>
    </edge>
    <edge id=":hdNEa_10" function="internal">
        <lane id=":hdNEa_10_0" index="0" speed="8.00" length="10.13" shape="3239.84,3238.48 3240.57,3241.42 3239.79,3244.53 3237.46,3247.64"/>
    </edge>
    <edge id=":hdNEa_11" function="internal">
        <lane id=":hdNEa_11_0" index="0" speed="3.65" length="3.23" shape="3237.74,3236.61 3237.46,3237.46 3236.61,3237.74 3235.20,3237.46"/>
    </edge>
    <edge id=":hdNEa_6" function="internal">
        <lane id=":hdNEa_6_0" index="0" speed="6.51" length="9.03" shape="3235.20,3245.38 3236.68,3243.40 3237.18,3241.42 3236.68,3239.44 3235.20,3237.46"/>
    </edge>
    <edge id=":hdNEa_7" function="internal">
        <lane id=":hdNEa_7_0" index="0" speed="8.00" length="14.19" shape="3235.20,3245.38 3238.31,3243.05 3241.42,3242.27 3244.53,3243.05 3247.64,3245.38"/>
    </edge>
    <edge id=":hdNEa_8" function="internal">
        <lane id=":hdNEa_8_0" index="0" speed="3.65" length="4.67" shape="3235.20,3245.38 3236.61,3245.10 3237.46,3245.38 3237.74,3246.23 3237.46,3247.64"/>
    </edge>
    <edge id=":hdNEb_0" function="internal">
        <lane id=":hdNEb_0_0" index="0" speed="6.08" length="7.74" shape="3030.42,3456.94 3029.15,3455.25 3028.72,3453.55 3029.15,3451.85 3030.42,3450.16"/>
    </edge>
    <edge id=":hdNEb_1" function="internal">
        <lane id=":hdNEb_1_0" index="0" speed="3.90" length="2.58" shape="3032.68,3452.42 3032.26,3452.98 3032.12,3453.55 3032.26,3454.12 3032.68,3454.68"/>
    </edge>
    <edge id=":hdNEc_0" function="internal">
        <lane id=":hdNEc_0_0" index="0" speed="6.08" length="7.74" shape="3244.81,3664.55 3243.12,3665.82 3241.42,3666.25 3239.72,3665.82 3238.03,3664.55"/>
    </edge>
    <edge id=":hdNEc_1" function="internal">
        <lane id=":hdNEc_1_0" index="0" speed="3.90" length="2.58" shape="3240.29,3662.29 3240.85,3662.71 3241.42,3662.85 3241.99,3662.71 3242.55,3662.29"/>
    </edge>
    <edge id=":hdNEe_0" function="internal">
        <lane id=":hdNEe_0_0" index="0" speed="6.08" length="7.74" shape="3452.42,3450.16 3453.69,3451.85 3454.12,3453.55 3453.69,3455.25 3452.42,3456.94"/>
    </edge>
    <edge id=":hdNEe_1" function="internal">
        <lane id=":hdNEe_1_0" index="0" speed="3.90" length="2.58" shape="3450.16,3454.68 3450.58,3454.12 3450.72,3453.55 3450.58,3452.98 3450.16,3452.42"/>
    </edge>
    <edge id=":hdNW_0" function="internal">
        <lane id=":hdNW_0_0" index="0" speed="18.05" length="8.81" shape="-2093.78,3100.57 -2095.87,3101.95 -2097.74,3102.26 -2099.60,3102.57 -2101.70,3103.96"/>
    </edge>
    <edge id=":hdNW_1" function="internal">
        <lane id=":hdNW_1_0" index="0" speed="18.05" length="8.40" shape="-2103.96,3101.70 -2102.57,3099.60 -2102.26,3097.74 -2101.95,3095.87 -2100.57,3093.78"/>
        <lane id=":hdNW_1_1" index="1" speed="18.05" length="8.40" shape="-2103.96,3101.70 -2098.30,3096.04"/>
    </edge>
    <edge id=":hdNWa_0" function="internal">
        <lane id=":hdNWa_0_0" index="0" speed="13.89" length="14.40" shape="-2235.20,3237.46 -2245.38,3247.64"/>
    </edge>
    <edge id=":hdNWa_1" function="internal">
        <lane id=":hdNWa_1_0" index="0" speed="8.00" length="4.07" shape="-2235.20,3237.46 -2238.31,3239.79 -2238.48,3239.84"/>
    </edge>
    <edge id=":hdNWa_2" function="internal">
        <lane id=":hdNWa_2_0" index="0" speed="3.65" length="1.44" shape="-2235.20,3237.46 -2236.61,3237.74"/>
    </edge>
    <edge id=":hdNWa_9" function="internal">
        <lane id=":hdNWa_9_0" index="0" speed="8.00" length="10.13" shape="-2238.48,3239.84 -2241.42,3240.57 -2244.53,3239.79 -2247.64,3237.46"/>
    </edge>
    <edge id=":hdNWa_10" function="internal">
        <lane id=":hdNWa_10_0" index="0" speed="3.65" length="3.23" shape="-2236.61,3237.74 -2237.46,3237.46 -2237.74,3236.61 -2237.46,3235.20"/>
    </edge>
    <edge id=":hdNWa_3" function="internal">
        <lane id=":hdNWa_3_0" index="0" speed="6.51" length="9.03" shape="-2245.38,3235.20 -2243.40,3236.68 -2241.42,3237.18 -2239.44,3236.68 -2237.46,3235.20"/>
    </edge>
    <edge id=":hdNWa_4" function="internal">
        <lane id=":hdNWa_4_0" index="0" speed="8.00" length="14.19" shape="-2245.38,3235.20 -2243.05,3238.31 -2242.27,3241.42 -2243.05,3244.53 -2245.38,3247.64"/>
    </edge>
    <edge id=":hdNWa_5" function="internal">
        <lane id=":hdNWa_5_0" index="0" speed="3.65" length="4.67" shape="-2245.38,3235.20 -2245.10,3236.61 -2245.38,3237.46 -2246.23,3237.74 -2247.64,3237.46"/>
    </edge>
    <edge id=":hdNWa_6" function="internal">
        <lane id=":hdNWa_6_0" index="0" speed="6.51" length="9.03" shape="-2247.64,3245.38 -2246.16,3243.40 -2245.66,3241.42 -2246.16,3239.44 -2247.64,3237.46"/>
    </edge>
    <edge id=":hdNWa_7" function="internal">
        <lane id=":hdNWa_7_0" index="0" speed="13.89" length="14.40" shape="-2247.64,3245.38 -2237.46,3235.20"/>
    </edge>
    <edge id=":hdNWa_8" function="internal">
        <lane id=":hdNWa_8_0" index="0" speed="3.65" length="1.44" shape="-2247.64,3245.38 -2246.23,3245.10"/>
    </edge>
    <edge id=":hdNWa_11" function="internal">
        <lane id=":hdNWa_11_0" index="0" speed="3.65" length="3.23" shape="-2246.23,3245.10 -2245.38,3245.38 -2245.10,3246.23 -2245.38,3247.64"/>
    </edge>
    <edge id=":hdNWb_0" function="internal">
        <lane id=":hdNWb_0_0" index="0" speed="3.90" length="2.58" shape="-2452.42,3032.68 -2452.98,3032.26 -2453.55,3032.12 -2454.12,3032.26 -2454.68,3032.68"/>
    </edge>
    <edge id=":hdNWb_1" function="internal">
        <lane id=":hdNWb_1_0" index="0" speed="6.08" length="7.74" shape="-2456.94,3030.42 -2455.25,3029.15 -2453.55,3028.72 -2451.85,3029.15 -2450.16,3030.42"/>
    </edge>
    <edge id=":hdNWc_0" function="internal">
        <lane id=":hdNWc_0_0" index="0" speed="6.08" length="7.74" shape="-2664.55,3244.81 -2665.82,3243.12 -2666.25,3241.42 -2665.82,3239.72 -2664.55,3238.03"/>
    </edge>
    <edge id=":hdNWc_1" function="internal">
        <lane id=":hdNWc_1_0" index="0" speed="3.90" length="2.58" shape="-2662.29,3240.29 -2662.71,3240.85 -2662.85,3241.42 -2662.71,3241.99 -2662.29,3242.55"/>
    </edge>
    <edge id=":hdNWe_0" function="internal">
        <lane id=":hdNWe_0_0" index="0" speed="6.08" length="7.74" shape="-2450.16,3452.42 -2451.85,3453.69 -2453.55,3454.12 -2455.25,3453.69 -2456.94,3452.42"/>
    </edge>
    <edge id=":hdNWe_1" function="internal">
        <lane id=":hdNWe_1_0" index="0" speed="3.90" length="2.58" shape="-2454.68,3450.16 -2454.12,3450.58 -2453.55,3450.72 -2452.98,3450.58 -2452.42,3450.16"/>
    </edge>
    <edge id=":hdSE_0" function="internal">
        <lane id=":hdSE_0_0" index="0" speed="18.05" length="8.40" shape="3103.96,-2101.70 3102.57,-2099.60 3102.26,-2097.74 3101.95,-2095.87 3100.57,-2093.78"/>
        <lane id=":hdSE_0_1" index="1" speed="18.05" length="8.40" shape="3103.96,-2101.70 3098.30,-2096.04"/>
    </edge>
    <edge id=":hdSE_2" function="internal">
        <lane id=":hdSE_2_0" index="0" speed="18.05" length="8.81" shape="3093.78,-2100.57 3095.87,-2101.95 3097.74,-2102.26 3099.60,-2102.57 3101.70,-2103.96"/>
    </edge>
    <edge id=":hdSEa_0" function="internal">
        <lane id=":hdSEa_0_0" index="0" speed="6.51" length="9.03" shape="3245.38,-2235.20 3243.40,-2236.68 3241.42,-2237.18 3239.44,-2236.68 3237.46,-2235.20"/>
    </edge>
    <edge id=":hdSEa_1" function="internal">
        <lane id=":hdSEa_1_0" index="0" speed="8.00" length="14.19" shape="3245.38,-2235.20 3243.05,-2238.31 3242.27,-2241.42 3243.05,-2244.53 3245.38,-2247.64"/>
    </edge>
    <edge id=":hdSEa_2" function="internal">
        <lane id=":hdSEa_2_0" index="0" speed="3.65" length="4.67" shape="3245.38,-2235.20 3245.10,-2236.61 3245.38,-2237.46 3246.23,-2237.74 3247.64,-2237.46"/>
    </edge>
    <edge id=":hdSEa_3" function="internal">
        <lane id=":hdSEa_3_0" index="0" speed="6.51" length="9.03" shape="3247.64,-2245.38 3246.16,-2243.40 3245.66,-2241.42 3246.16,-2239.44 3247.64,-2237.46"/>
    </edge>
    <edge id=":hdSEa_4" function="internal">
        <lane id=":hdSEa_4_0" index="0" speed="13.89" length="14.40" shape="3247.64,-2245.38 3237.46,-2235.20"/>
    </edge>
    <edge id=":hdSEa_5" function="internal">
        <lane id=":hdSEa_5_0" index="0" speed="3.65" length="1.44" shape="3247.64,-2245.38 3246.23,-2245.10"/>
    </edge>
    <edge id=":hdSEa_9" function="internal">
        <lane id=":hdSEa_9_0" index="0" speed="3.65" length="3.23" shape="3246.23,-2245.10 3245.38,-2245.38 3245.10,-2246.23 3245.38,-2247.64"/>
    </edge>
    <edge id=":hdSEa_6" function="internal">
        <lane id=":hdSEa_6_0" index="0" speed="13.89" length="14.40" shape="3235.20,-2237.46 3245.38,-2247.64"/>
    </edge>
    <edge id=":hdSEa_7" function="internal">
        <lane id=":hdSEa_7_0" index="0" speed="8.00" length="4.07" shape="3235.20,-2237.46 3238.31,-2239.79 3238.48,-2239.84"/>
    </edge>
    <edge id=":hdSEa_8" function="internal">
        <lane id=":hdSEa_8_0" index="0" speed="3.65" length="1.44" shape="3235.20,-2237.46 3236.61,-2237.74"/>
    </edge>
    <edge id=":hdSEa_10" function="internal">
        <lane id=":hdSEa_10_0" index="0" speed="8.00" length="10.13" shape="3238.48,-2239.84 3241.42,-2240.57 3244.53,-2239.79 3247.64,-2237.46"/>
    </edge>
    <edge id=":hdSEa_11" function="internal">
        <lane id=":hdSEa_11_0" index="0" speed="3.65" length="3.23" shape="3236.61,-2237.74 3237.46,-2237.46 3237.74,-2236.61 3237.46,-2235.20"/>
    </edge>
    <edge id=":hdSEb_0" function="internal">
        <lane id=":hdSEb_0_0" index="0" speed="6.08" length="7.74" shape="3456.94,-2030.42 3455.25,-2029.15 3453.55,-2028.72 3451.85,-2029.15 3450.16,-2030.42"/>
    </edge>
    <edge id=":hdSEb_1" function="internal">
        <lane id=":hdSEb_1_0" index="0" speed="3.90" length="2.58" shape="3452.42,-2032.68 3452.98,-2032.26 3453.55,-2032.12 3454.12,-2032.26 3454.68,-2032.68"/>
    </edge>
    <edge id=":hdSEc_0" function="internal">
        <lane id=":hdSEc_0_0" index="0" speed="6.08" length="7.74" shape="3664.55,-2244.81 3665.82,-2243.12 3666.25,-2241.42 3665.82,-2239.72 3664.55,-2238.03"/>
    </edge>
    <edge id=":hdSEc_1" function="internal">
        <lane id=":hdSEc_1_0" index="0" speed="3.90" length="2.58" shape="3662.29,-2240.29 3662.71,-2240.85 3662.85,-2241.42 3662.71,-2241.99 3662.29,-2242.55"/>
    </edge>
    <edge id=":hdSEe_0" function="internal">
        <lane id=":hdSEe_0_0" index="0" speed="3.90" length="2.58" shape="3454.68,-2450.16 3454.12,-2450.58 3453.55,-2450.72 3452.98,-2450.58 3452.42,-2450.16"/>
    </edge>
    <edge id=":hdSEe_1" function="internal">
        <lane id=":hdSEe_1_0" index="0" speed="6.08" length="7.74" shape="3450.16,-2452.42 3451.85,-2453.69 3453.55,-2454.12 3455.25,-2453.69 3456.94,-2452.42"/>
    </edge>
    <edge id=":hdSW_0" function="internal">
        <lane id=":hdSW_0_0" index="0" speed="18.05" length="8.81" shape="-2100.57,-2093.78 -2101.95,-2095.87 -2102.26,-2097.74 -2102.57,-2099.60 -2103.96,-2101.70"/>
    </edge>
    <edge id=":hdSW_1" function="internal">
        <lane id=":hdSW_1_0" index="0" speed="18.05" length="8.40" shape="-2101.70,-2103.96 -2099.60,-2102.57 -2097.74,-2102.26 -2095.87,-2101.95 -2093.78,-2100.57"/>
        <lane id=":hdSW_1_1" index="1" speed="18.05" length="8.40" shape="-2101.70,-2103.96 -2096.04,-2098.30"/>
    </edge>
    <edge id=":hdSWa_0" function="internal">
        <lane id=":hdSWa_0_0" index="0" speed="13.89" length="14.40" shape="-2237.46,-2235.20 -2247.64,-2245.38"/>
    </edge>
    <edge id=":hdSWa_1" function="internal">
        <lane id=":hdSWa_1_0" index="0" speed="8.00" length="4.07" shape="-2237.46,-2235.20 -2239.79,-2238.31 -2239.84,-2238.48"/>
    </edge>
    <edge id=":hdSWa_2" function="internal">
        <lane id=":hdSWa_2_0" index="0" speed="3.65" length="1.44" shape="-2237.46,-2235.20 -2237.74,-2236.61"/>
    </edge>
    <edge id=":hdSWa_9" function="internal">
        <lane id=":hdSWa_9_0" index="0" speed="8.00" length="10.13" shape="-2239.84,-2238.48 -2240.57,-2241.42 -2239.79,-2244.53 -2237.46,-2247.64"/>
    </edge>
    <edge id=":hdSWa_10" function="internal">
        <lane id=":hdSWa_10_0" index="0" speed="3.65" length="3.23" shape="-2237.74,-2236.61 -2237.46,-2237.46 -2236.61,-2237.74 -2235.20,-2237.46"/>
    </edge>
    <edge id=":hdSWa_3" function="internal">
        <lane id=":hdSWa_3_0" index="0" speed="6.51" length="9.03" shape="-2235.20,-2245.38 -2236.68,-2243.40 -2237.18,-2241.42 -2236.68,-2239.44 -2235.20,-2237.46"/>
    </edge>
    <edge id=":hdSWa_4" function="internal">
        <lane id=":hdSWa_4_0" index="0" speed="8.00" length="14.19" shape="-2235.20,-2245.38 -2238.31,-2243.05 -2241.42,-2242.27 -2244.53,-2243.05 -2247.64,-2245.38"/>
    </edge>
    <edge id=":hdSWa_5" function="internal">
        <lane id=":hdSWa_5_0" index="0" speed="3.65" length="4.67" shape="-2235.20,-2245.38 -2236.61,-2245.10 -2237.46,-2245.38 -2237.74,-2246.23 -2237.46,-2247.64"/>
    </edge>
    <edge id=":hdSWa_6" function="internal">
        <lane id=":hdSWa_6_0" index="0" speed="6.51" length="9.03" shape="-2245.38,-2247.64 -2243.40,-2246.16 -2241.42,-2245.66 -2239.44,-2246.16 -2237.46,-2247.64"/>
    </edge>
    <edge id=":hdSWa_7" function="internal">
        <lane id=":hdSWa_7_0" index="0" speed="13.89" length="14.40" shape="-2245.38,-2247.64 -2235.20,-2237.46"/>
    </edge>
    <edge id=":hdSWa_8" function="internal">
        <lane id=":hdSWa_8_0" index="0" speed="3.65" length="1.44" shape="-2245.38,-2247.64 -2245.10,-2246.23"/>
    </edge>
    <edge id=":hdSWa_11" function="internal">
        <lane id=":hdSWa_11_0" index="0" speed="3.65" length="3.23" shape="-2245.10,-2246.23 -2245.38,-2245.38 -2246.23,-2245.10 -2247.64,-2245.38"/>
    </edge>
    <edge id=":hdSWb_0" function="internal">
        <lane id=":hdSWb_0_0" index="0" speed="6.08" length="7.74" shape="-2030.42,-2456.94 -2029.15,-2455.25 -2028.72,-2453.55 -2029.15,-2451.85 -2030.42,-2450.16"/>
    </edge>
    <edge id=":hdSWb_1" function="internal">
        <lane id=":hdSWb_1_0" index="0" speed="3.90" length="2.58" shape="-2032.68,-2452.42 -2032.26,-2452.98 -2032.12,-2453.55 -2032.26,-2454.12 -2032.68,-2454.68"/>
    </edge>
    <edge id=":hdSWc_0" function="internal">
        <lane id=":hdSWc_0_0" index="0" speed="3.90" length="2.58" shape="-2240.29,-2662.29 -2240.85,-2662.71 -2241.42,-2662.85 -2241.99,-2662.71 -2242.55,-2662.29"/>
    </edge>
    <edge id=":hdSWc_1" function="internal">
        <lane id=":hdSWc_1_0" index="0" speed="6.08" length="7.74" shape="-2244.81,-2664.55 -2243.12,-2665.82 -2241.42,-2666.25 -2239.72,-2665.82 -2238.03,-2664.55"/>
    </edge>
    <edge id=":hdSWe_0" function="internal">
        <lane id=":hdSWe_0_0" index="0" speed="6.08" length="7.74" shape="-2452.42,-2450.16 -2453.69,-2451.85 -2454.12,-2453.55 -2453.69,-2455.25 -2452.42,-2456.94"/>
    </edge>
    <edge id=":hdSWe_1" function="internal">
        <lane id=":hdSWe_1_0" index="0" speed="3.90" length="2.58" shape="-2450.16,-2454.68 -2450.58,-2454.12 -2450.72,-2453.55 -2450.58,-2452.98 -2450.16,-2452.42"/>
    </edge>
    <edge id=":rE1_0" function="internal">
        <lane id=":rE1_0_0" index="0" speed="6.51" length="9.03" shape="1595.20,210.40 1594.85,207.95 1593.80,206.20 1592.05,205.15 1589.60,204.80"/>
    </edge>
    <edge id=":rE1_1" function="internal">
        <lane id=":rE1_1_0" index="0" speed="16.67" length="20.80" shape="1595.20,210.40 1595.20,189.60"/>
        <lane id=":rE1_1_1" index="1" speed="16.67" length="20.80" shape="1598.40,210.40 1598.40,189.60"/>
    </edge>
    <edge id=":rE1_3" function="internal">
        <lane id=":rE1_3_0" index="0" speed="3.65" length="1.44" shape="1598.40,210.40 1599.20,209.20"/>
    </edge>
    <edge id=":rE1_12" function="internal">
        <lane id=":rE1_12_0" index="0" speed="3.65" length="3.23" shape="1599.20,209.20 1600.00,208.80 1600.80,209.20 1601.60,210.40"/>
    </edge>
    <edge id=":rE1_4" function="internal">
        <lane id=":rE1_4_0" index="0" speed="16.67" length="20.80" shape="1604.80,189.60 1604.80,210.40"/>
        <lane id=":rE1_4_1" index="1" speed="16.67" length="20.80" shape="1601.60,189.60 1601.60,210.40"/>
    </edge>
    <edge id=":rE1_6" function="internal">
        <lane id=":rE1_6_0" index="0" speed="9.26" length="5.01" shape="1601.60,189.60 1600.89,194.56"/>
    </edge>
    <edge id=":rE1_7" function="internal">
        <lane id=":rE1_7_0" index="0" speed="3.65" length="1.44" shape="1601.60,189.60 1600.80,190.80"/>
    </edge>
    <edge id=":rE1_13" function="internal">
        <lane id=":rE1_13_0" index="0" speed="9.26" length="14.34" shape="1600.89,194.56 1600.85,194.85 1598.60,198.60 1594.85,200.85 1589.60,201.60"/>
    </edge>
    <edge id=":rE1_14" function="internal">
        <lane id=":rE1_14_0" index="0" speed="3.65" length="3.23" shape="1600.80,190.80 1600.00,191.20 1599.20,190.80 1598.40,189.60"/>
    </edge>
    <edge id=":rE1_8" function="internal">
        <lane id=":rE1_8_0" index="0" speed="6.51" length="9.03" shape="1589.60,195.20 1592.05,194.85 1593.80,193.80 1594.85,192.05 1595.20,189.60"/>
        <lane id=":rE1_8_1" index="1" speed="8.00" length="14.19" shape="1589.60,198.40 1593.45,197.85 1596.20,196.20 1597.85,193.45 1598.40,189.60"/>
    </edge>
    <edge id=":rE1_10" function="internal">
        <lane id=":rE1_10_0" index="0" speed="9.26" length="19.35" shape="1589.60,198.40 1594.85,199.15 1598.60,201.40 1600.85,205.15 1601.60,210.40"/>
    </edge>
    <edge id=":rE1_11" function="internal">
        <lane id=":rE1_11_0" index="0" speed="3.65" length="2.34" shape="1589.60,198.40 1590.80,199.20 1591.20,200.00"/>
    </edge>
    <edge id=":rE1_15" function="internal">
        <lane id=":rE1_15_0" index="0" speed="3.65" length="2.34" shape="1591.20,200.00 1590.80,200.80 1589.60,201.60"/>
    </edge>
    <edge id=":rE2_0" function="internal">
        <lane id=":rE2_0_0" index="0" speed="6.51" length="9.03" shape="1595.20,410.40 1594.85,407.95 1593.80,406.20 1592.05,405.15 1589.60,404.80"/>
    </edge>
    <edge id=":rE2_1" function="internal">
        <lane id=":rE2_1_0" index="0" speed="16.67" length="20.80" shape="1595.20,410.40 1595.20,389.60"/>
        <lane id=":rE2_1_1" index="1" speed="16.67" length="20.80" shape="1598.40,410.40 1598.40,389.60"/>
    </edge>
    <edge id=":rE2_3" function="internal">
        <lane id=":rE2_3_0" index="0" speed="3.65" length="1.44" shape="1598.40,410.40 1599.20,409.20"/>
    </edge>
    <edge id=":rE2_12" function="internal">
        <lane id=":rE2_12_0" index="0" speed="3.65" length="3.23" shape="1599.20,409.20 1600.00,408.80 1600.80,409.20 1601.60,410.40"/>
    </edge>
    <edge id=":rE2_4" function="internal">
        <lane id=":rE2_4_0" index="0" speed="16.67" length="20.80" shape="1604.80,389.60 1604.80,410.40"/>
        <lane id=":rE2_4_1" index="1" speed="16.67" length="20.80" shape="1601.60,389.60 1601.60,410.40"/>
    </edge>
    <edge id=":rE2_6" function="internal">
        <lane id=":rE2_6_0" index="0" speed="9.26" length="5.01" shape="1601.60,389.60 1600.89,394.56"/>
    </edge>
    <edge id=":rE2_7" function="internal">
        <lane id=":rE2_7_0" index="0" speed="3.65" length="1.44" shape="1601.60,389.60 1600.80,390.80"/>
    </edge>
    <edge id=":rE2_13" function="internal">
        <lane id=":rE2_13_0" index="0" speed="9.26" length="14.34" shape="1600.89,394.56 1600.85,394.85 1598.60,398.60 1594.85,400.85 1589.60,401.60"/>
    </edge>
    <edge id=":rE2_14" function="internal">
        <lane id=":rE2_14_0" index="0" speed="3.65" length="3.23" shape="1600.80,390.80 1600.00,391.20 1599.20,390.80 1598.40,389.60"/>
    </edge>
    <edge id=":rE2_8" function="internal">
        <lane id=":rE2_8_0" index="0" speed="6.51" length="9.03" shape="1589.60,395.20 1592.05,394.85 1593.80,393.80 1594.85,392.05 1595.20,389.60"/>
        <lane id=":rE2_8_1" index="1" speed="8.00" length="14.19" shape="1589.60,398.40 1593.45,397.85 1596.20,396.20 1597.85,393.45 1598.40,389.60"/>
    </edge>
    <edge id=":rE2_10" function="internal">
        <lane id=":rE2_10_0" index="0" speed="9.26" length="19.35" shape="1589.60,398.40 1594.85,399.15 1598.60,401.40 1600.85,405.15 1601.60,410.40"/>
    </edge>
    <edge id=":rE2_11" function="internal">
        <lane id=":rE2_11_0" index="0" speed="3.65" length="2.34" shape="1589.60,398.40 1590.80,399.20 1591.20,400.00"/>
    </edge>
    <edge id=":rE2_15" function="internal">
        <lane id=":rE2_15_0" index="0" speed="3.65" length="2.34" shape="1591.20,400.00 1590.80,400.80 1589.60,401.60"/>
    </edge>
    <edge id=":rE3_0" function="internal">
        <lane id=":rE3_0_0" index="0" speed="6.51" length="9.03" shape="1595.20,610.40 1594.85,607.95 1593.80,606.20 1592.05,605.15 1589.60,604.80"/>
    </edge>
    <edge id=":rE3_1" function="internal">
        <lane id=":rE3_1_0" index="0" speed="16.67" length="20.80" shape="1595.20,610.40 1595.20,589.60"/>
        <lane id=":rE3_1_1" index="1" speed="16.67" length="20.80" shape="1598.40,610.40 1598.40,589.60"/>
    </edge>
    <edge id=":rE3_3" function="internal">
        <lane id=":rE3_3_0" index="0" speed="9.26" length="5.01" shape="1598.40,610.40 1599.11,605.44"/>
    </edge>
    <edge id=":rE3_4" function="internal">
        <lane id=":rE3_4_0" index="0" speed="3.65" length="1.44" shape="1598.40,610.40 1599.20,609.20"/>
    </edge>
    <edge id=":rE3_20" function="internal">
        <lane id=":rE3_20_0" index="0" speed="9.26" length="14.34" shape="1599.11,605.44 1599.15,605.15 1601.40,601.40 1605.15,599.15 1610.40,598.40"/>
    </edge>
    <edge id=":rE3_21" function="internal">
        <lane id=":rE3_21_0" index="0" speed="3.65" length="3.23" shape="1599.20,609.20 1600.00,608.80 1600.80,609.20 1601.60,610.40"/>
    </edge>
    <edge id=":rE3_5" function="internal">
        <lane id=":rE3_5_0" index="0" speed="6.51" length="9.03" shape="1610.40,604.80 1607.95,605.15 1606.20,606.20 1605.15,607.95 1604.80,610.40"/>
    </edge>
    <edge id=":rE3_6" function="internal">
        <lane id=":rE3_6_0" index="0" speed="18.05" length="20.80" shape="1610.40,604.80 1589.60,604.80"/>
        <lane id=":rE3_6_1" index="1" speed="18.05" length="20.80" shape="1610.40,601.60 1589.60,601.60"/>
    </edge>
    <edge id=":rE3_8" function="internal">
        <lane id=":rE3_8_0" index="0" speed="9.26" length="5.01" shape="1610.40,601.60 1605.44,600.89"/>
    </edge>
    <edge id=":rE3_9" function="internal">
        <lane id=":rE3_9_0" index="0" speed="3.65" length="1.44" shape="1610.40,601.60 1609.20,600.80"/>
    </edge>
    <edge id=":rE3_22" function="internal">
        <lane id=":rE3_22_0" index="0" speed="9.26" length="14.34" shape="1605.44,600.89 1605.15,600.85 1601.40,598.60 1599.15,594.85 1598.40,589.60"/>
    </edge>
    <edge id=":rE3_23" function="internal">
        <lane id=":rE3_23_0" index="0" speed="3.65" length="3.23" shape="1609.20,600.80 1608.80,600.00 1609.20,599.20 1610.40,598.40"/>
    </edge>
    <edge id=":rE3_10" function="internal">
        <lane id=":rE3_10_0" index="0" speed="6.51" length="9.03" shape="1604.80,589.60 1605.15,592.05 1606.20,593.80 1607.95,594.85 1610.40,595.20"/>
    </edge>
    <edge id=":rE3_11" function="internal">
        <lane id=":rE3_11_0" index="0" speed="16.67" length="20.80" shape="1604.80,589.60 1604.80,610.40"/>
        <lane id=":rE3_11_1" index="1" speed="16.67" length="20.80" shape="1601.60,589.60 1601.60,610.40"/>
    </edge>
    <edge id=":rE3_13" function="internal">
        <lane id=":rE3_13_0" index="0" speed="9.26" length="5.01" shape="1601.60,589.60 1600.89,594.56"/>
    </edge>
    <edge id=":rE3_14" function="internal">
        <lane id=":rE3_14_0" index="0" speed="3.65" length="1.44" shape="1601.60,589.60 1600.80,590.80"/>
    </edge>
    <edge id=":rE3_24" function="internal">
        <lane id=":rE3_24_0" index="0" speed="9.26" length="14.34" shape="1600.89,594.56 1600.85,594.85 1598.60,598.60 1594.85,600.85 1589.60,601.60"/>
    </edge>
    <edge id=":rE3_25" function="internal">
        <lane id=":rE3_25_0" index="0" speed="3.65" length="3.23" shape="1600.80,590.80 1600.00,591.20 1599.20,590.80 1598.40,589.60"/>
    </edge>
    <edge id=":rE3_15" function="internal">
        <lane id=":rE3_15_0" index="0" speed="6.51" length="9.03" shape="1589.60,595.20 1592.05,594.85 1593.80,593.80 1594.85,592.05 1595.20,589.60"/>
    </edge>
    <edge id=":rE3_16" function="internal">
        <lane id=":rE3_16_0" index="0" speed="18.05" length="20.80" shape="1589.60,595.20 1610.40,595.20"/>
        <lane id=":rE3_16_1" index="1" speed="18.05" length="20.80" shape="1589.60,598.40 1610.40,598.40"/>
    </edge>
    <edge id=":rE3_18" function="internal">
        <lane id=":rE3_18_0" index="0" speed="9.26" length="5.01" shape="1589.60,598.40 1594.56,599.11"/>
    </edge>
    <edge id=":rE3_19" function="internal">
        <lane id=":rE3_19_0" index="0" speed="3.65" length="1.44" shape="1589.60,598.40 1590.80,599.20"/>
    </edge>
    <edge id=":rE3_26" function="internal">
        <lane id=":rE3_26_0" index="0" speed="9.26" length="14.34" shape="1594.56,599.11 1594.85,599.15 1598.60,601.40 1600.85,605.15 1601.60,610.40"/>
    </edge>
    <edge id=":rE3_27" function="internal">
        <lane id=":rE3_27_0" index="0" speed="3.65" length="3.23" shape="1590.80,599.20 1591.20,600.00 1590.80,600.80 1589.60,601.60"/>
    </edge>
    <edge id=":rE4_0" function="internal">
        <lane id=":rE4_0_0" index="0" speed="6.51" length="9.03" shape="1595.20,810.40 1594.85,807.95 1593.80,806.20 1592.05,805.15 1589.60,804.80"/>
    </edge>
    <edge id=":rE4_1" function="internal">
        <lane id=":rE4_1_0" index="0" speed="16.67" length="20.80" shape="1595.20,810.40 1595.20,789.60"/>
        <lane id=":rE4_1_1" index="1" speed="16.67" length="20.80" shape="1598.40,810.40 1598.40,789.60"/>
    </edge>
    <edge id=":rE4_3" function="internal">
        <lane id=":rE4_3_0" index="0" speed="3.65" length="1.44" shape="1598.40,810.40 1599.20,809.20"/>
    </edge>
    <edge id=":rE4_12" function="internal">
        <lane id=":rE4_12_0" index="0" speed="3.65" length="3.23" shape="1599.20,809.20 1600.00,808.80 1600.80,809.20 1601.60,810.40"/>
    </edge>
    <edge id=":rE4_4" function="internal">
        <lane id=":rE4_4_0" index="0" speed="16.67" length="20.80" shape="1604.80,789.60 1604.80,810.40"/>
        <lane id=":rE4_4_1" index="1" speed="16.67" length="20.80" shape="1601.60,789.60 1601.60,810.40"/>
    </edge>
    <edge id=":rE4_6" function="internal">
        <lane id=":rE4_6_0" index="0" speed="9.26" length="5.01" shape="1601.60,789.60 1600.89,794.56"/>
    </edge>
    <edge id=":rE4_7" function="internal">
        <lane id=":rE4_7_0" index="0" speed="3.65" length="1.44" shape="1601.60,789.60 1600.80,790.80"/>
    </edge>
    <edge id=":rE4_13" function="internal">
        <lane id=":rE4_13_0" index="0" speed="9.26" length="14.34" shape="1600.89,794.56 1600.85,794.85 1598.60,798.60 1594.85,800.85 1589.60,801.60"/>
    </edge>
    <edge id=":rE4_14" function="internal">
        <lane id=":rE4_14_0" index="0" speed="3.65" length="3.23" shape="1600.80,790.80 1600.00,791.20 1599.20,790.80 1598.40,789.60"/>
    </edge>
    <edge id=":rE4_8" function="internal">
        <lane id=":rE4_8_0" index="0" speed="6.51" length="9.03" shape="1589.60,795.20 1592.05,794.85 1593.80,793.80 1594.85,792.05 1595.20,789.60"/>
        <lane id=":rE4_8_1" index="1" speed="8.00" length="14.19" shape="1589.60,798.40 1593.45,797.85 1596.20,796.20 1597.85,793.45 1598.40,789.60"/>
    </edge>
    <edge id=":rE4_10" function="internal">
        <lane id=":rE4_10_0" index="0" speed="9.26" length="19.35" shape="1589.60,798.40 1594.85,799.15 1598.60,801.40 1600.85,805.15 1601.60,810.40"/>
    </edge>
    <edge id=":rE4_11" function="internal">
        <lane id=":rE4_11_0" index="0" speed="3.65" length="2.34" shape="1589.60,798.40 1590.80,799.20 1591.20,800.00"/>
    </edge>
    <edge id=":rE4_15" function="internal">
        <lane id=":rE4_15_0" index="0" speed="3.65" length="2.34" shape="1591.20,800.00 1590.80,800.80 1589.60,801.60"/>
    </edge>
    <edge id=":rN1_0" function="internal">
        <lane id=":rN1_0_0" index="0" speed="16.67" length="20.80" shape="210.40,1604.80 189.60,1604.80"/>
        <lane id=":rN1_0_1" index="1" speed="16.67" length="20.80" shape="210.40,1601.60 189.60,1601.60"/>
    </edge>
    <edge id=":rN1_2" function="internal">
        <lane id=":rN1_2_0" index="0" speed="9.26" length="5.01" shape="210.40,1601.60 205.44,1600.89"/>
    </edge>
    <edge id=":rN1_3" function="internal">
        <lane id=":rN1_3_0" index="0" speed="3.65" length="1.44" shape="210.40,1601.60 209.20,1600.80"/>
    </edge>
    <edge id=":rN1_12" function="internal">
        <lane id=":rN1_12_0" index="0" speed="9.26" length="14.34" shape="205.44,1600.89 205.15,1600.85 201.40,1598.60 199.15,1594.85 198.40,1589.60"/>
    </edge>
    <edge id=":rN1_13" function="internal">
        <lane id=":rN1_13_0" index="0" speed="3.65" length="3.23" shape="209.20,1600.80 208.80,1600.00 209.20,1599.20 210.40,1598.40"/>
    </edge>
    <edge id=":rN1_4" function="internal">
        <lane id=":rN1_4_0" index="0" speed="6.51" length="9.03" shape="204.80,1589.60 205.15,1592.05 206.20,1593.80 207.95,1594.85 210.40,1595.20"/>
        <lane id=":rN1_4_1" index="1" speed="8.00" length="14.19" shape="201.60,1589.60 202.15,1593.45 203.80,1596.20 206.55,1597.85 210.40,1598.40"/>
    </edge>
    <edge id=":rN1_6" function="internal">
        <lane id=":rN1_6_0" index="0" speed="9.26" length="19.35" shape="201.60,1589.60 200.85,1594.85 198.60,1598.60 194.85,1600.85 189.60,1601.60"/>
    </edge>
    <edge id=":rN1_7" function="internal">
        <lane id=":rN1_7_0" index="0" speed="3.65" length="2.34" shape="201.60,1589.60 200.80,1590.80 200.00,1591.20"/>
    </edge>
    <edge id=":rN1_14" function="internal">
        <lane id=":rN1_14_0" index="0" speed="3.65" length="2.34" shape="200.00,1591.20 199.20,1590.80 198.40,1589.60"/>
    </edge>
    <edge id=":rN1_8" function="internal">
        <lane id=":rN1_8_0" index="0" speed="6.51" length="9.03" shape="189.60,1595.20 192.05,1594.85 193.80,1593.80 194.85,1592.05 195.20,1589.60"/>
    </edge>
    <edge id=":rN1_9" function="internal">
        <lane id=":rN1_9_0" index="0" speed="16.67" length="20.80" shape="189.60,1595.20 210.40,1595.20"/>
        <lane id=":rN1_9_1" index="1" speed="16.67" length="20.80" shape="189.60,1598.40 210.40,1598.40"/>
    </edge>
    <edge id=":rN1_11" function="internal">
        <lane id=":rN1_11_0" index="0" speed="3.65" length="1.44" shape="189.60,1598.40 190.80,1599.20"/>
    </edge>
    <edge id=":rN1_15" function="internal">
        <lane id=":rN1_15_0" index="0" speed="3.65" length="3.23" shape="190.80,1599.20 191.20,1600.00 190.80,1600.80 189.60,1601.60"/>
    </edge>
    <edge id=":rN2_0" function="internal">
        <lane id=":rN2_0_0" index="0" speed="16.67" length="20.80" shape="410.40,1604.80 389.60,1604.80"/>
        <lane id=":rN2_0_1" index="1" speed="16.67" length="20.80" shape="410.40,1601.60 389.60,1601.60"/>
    </edge>
    <edge id=":rN2_2" function="internal">
        <lane id=":rN2_2_0" index="0" speed="9.26" length="5.01" shape="410.40,1601.60 405.44,1600.89"/>
    </edge>
    <edge id=":rN2_3" function="internal">
        <lane id=":rN2_3_0" index="0" speed="3.65" length="1.44" shape="410.40,1601.60 409.20,1600.80"/>
    </edge>
    <edge id=":rN2_12" function="internal">
        <lane id=":rN2_12_0" index="0" speed="9.26" length="14.34" shape="405.44,1600.89 405.15,1600.85 401.40,1598.60 399.15,1594.85 398.40,1589.60"/>
    </edge>
    <edge id=":rN2_13" function="internal">
        <lane id=":rN2_13_0" index="0" speed="3.65" length="3.23" shape="409.20,1600.80 408.80,1600.00 409.20,1599.20 410.40,1598.40"/>
    </edge>
    <edge id=":rN2_4" function="internal">
        <lane id=":rN2_4_0" index="0" speed="6.51" length="9.03" shape="404.80,1589.60 405.15,1592.05 406.20,1593.80 407.95,1594.85 410.40,1595.20"/>
        <lane id=":rN2_4_1" index="1" speed="8.00" length="14.19" shape="401.60,1589.60 402.15,1593.45 403.80,1596.20 406.55,1597.85 410.40,1598.40"/>
    </edge>
    <edge id=":rN2_6" function="internal">
        <lane id=":rN2_6_0" index="0" speed="9.26" length="19.35" shape="401.60,1589.60 400.85,1594.85 398.60,1598.60 394.85,1600.85 389.60,1601.60"/>
    </edge>
    <edge id=":rN2_7" function="internal">
        <lane id=":rN2_7_0" index="0" speed="3.65" length="2.34" shape="401.60,1589.60 400.80,1590.80 400.00,1591.20"/>
    </edge>
    <edge id=":rN2_14" function="internal">
        <lane id=":rN2_14_0" index="0" speed="3.65" length="2.34" shape="400.00,1591.20 399.20,1590.80 398.40,1589.60"/>
    </edge>
    <edge id=":rN2_8" function="internal">
        <lane id=":rN2_8_0" index="0" speed="6.51" length="9.03" shape="389.60,1595.20 392.05,1594.85 393.80,1593.80 394.85,1592.05 395.20,1589.60"/>
    </edge>
    <edge id=":rN2_9" function="internal">
        <lane id=":rN2_9_0" index="0" speed="16.67" length="20.80" shape="389.60,1595.20 410.40,1595.20"/>
        <lane id=":rN2_9_1" index="1" speed="16.67" length="20.80" shape="389.60,1598.40 410.40,1598.40"/>
    </edge>
    <edge id=":rN2_11" function="internal">
        <lane id=":rN2_11_0" index="0" speed="3.65" length="1.44" shape="389.60,1598.40 390.80,1599.20"/>
    </edge>
    <edge id=":rN2_15" function="internal">
        <lane id=":rN2_15_0" index="0" speed="3.65" length="3.23" shape="390.80,1599.20 391.20,1600.00 390.80,1600.80 389.60,1601.60"/>
    </edge>
    <edge id=":rN3_0" function="internal">
        <lane id=":rN3_0_0" index="0" speed="6.51" length="9.03" shape="595.20,1610.40 594.85,1607.95 593.80,1606.20 592.05,1605.15 589.60,1604.80"/>
    </edge>
    <edge id=":rN3_1" function="internal">
        <lane id=":rN3_1_0" index="0" speed="18.05" length="20.80" shape="595.20,1610.40 595.20,1589.60"/>
        <lane id=":rN3_1_1" index="1" speed="18.05" length="20.80" shape="598.40,1610.40 598.40,1589.60"/>
    </edge>
    <edge id=":rN3_3" function="internal">
        <lane id=":rN3_3_0" index="0" speed="9.26" length="5.01" shape="598.40,1610.40 599.11,1605.44"/>
    </edge>
    <edge id=":rN3_4" function="internal">
        <lane id=":rN3_4_0" index="0" speed="3.65" length="1.44" shape="598.40,1610.40 599.20,1609.20"/>
    </edge>
    <edge id=":rN3_20" function="internal">
        <lane id=":rN3_20_0" index="0" speed="9.26" length="14.34" shape="599.11,1605.44 599.15,1605.15 601.40,1601.40 605.15,1599.15 610.40,1598.40"/>
    </edge>
    <edge id=":rN3_21" function="internal">
        <lane id=":rN3_21_0" index="0" speed="3.65" length="3.23" shape="599.20,1609.20 600.00,1608.80 600.80,1609.20 601.60,1610.40"/>
    </edge>
    <edge id=":rN3_5" function="internal">
        <lane id=":rN3_5_0" index="0" speed="6.51" length="9.03" shape="610.40,1604.80 607.95,1605.15 606.20,1606.20 605.15,1607.95 604.80,1610.40"/>
    </edge>
    <edge id=":rN3_6" function="internal">
        <lane id=":rN3_6_0" index="0" speed="16.67" length="20.80" shape="610.40,1604.80 589.60,1604.80"/>
        <lane id=":rN3_6_1" index="1" speed="16.67" length="20.80" shape="610.40,1601.60 589.60,1601.60"/>
    </edge>
    <edge id=":rN3_8" function="internal">
        <lane id=":rN3_8_0" index="0" speed="9.26" length="5.01" shape="610.40,1601.60 605.44,1600.89"/>
    </edge>
    <edge id=":rN3_9" function="internal">
        <lane id=":rN3_9_0" index="0" speed="3.65" length="1.44" shape="610.40,1601.60 609.20,1600.80"/>
    </edge>
    <edge id=":rN3_22" function="internal">
        <lane id=":rN3_22_0" index="0" speed="9.26" length="14.34" shape="605.44,1600.89 605.15,1600.85 601.40,1598.60 599.15,1594.85 598.40,1589.60"/>
    </edge>
    <edge id=":rN3_23" function="internal">
        <lane id=":rN3_23_0" index="0" speed="3.65" length="3.23" shape="609.20,1600.80 608.80,1600.00 609.20,1599.20 610.40,1598.40"/>
    </edge>
    <edge id=":rN3_10" function="internal">
        <lane id=":rN3_10_0" index="0" speed="6.51" length="9.03" shape="604.80,1589.60 605.15,1592.05 606.20,1593.80 607.95,1594.85 610.40,1595.20"/>
    </edge>
    <edge id=":rN3_11" function="internal">
        <lane id=":rN3_11_0" index="0" speed="18.05" length="20.80" shape="604.80,1589.60 604.80,1610.40"/>
        <lane id=":rN3_11_1" index="1" speed="18.05" length="20.80" shape="601.60,1589.60 601.60,1610.40"/>
    </edge>
    <edge id=":rN3_13" function="internal">
        <lane id=":rN3_13_0" index="0" speed="9.26" length="5.01" shape="601.60,1589.60 600.89,1594.56"/>
    </edge>
    <edge id=":rN3_14" function="internal">
        <lane id=":rN3_14_0" index="0" speed="3.65" length="1.44" shape="601.60,1589.60 600.80,1590.80"/>
    </edge>
    <edge id=":rN3_24" function="internal">
        <lane id=":rN3_24_0" index="0" speed="9.26" length="14.34" shape="600.89,1594.56 600.85,1594.85 598.60,1598.60 594.85,1600.85 589.60,1601.60"/>
    </edge>
    <edge id=":rN3_25" function="internal">
        <lane id=":rN3_25_0" index="0" speed="3.65" length="3.23" shape="600.80,1590.80 600.00,1591.20 599.20,1590.80 598.40,1589.60"/>
    </edge>
    <edge id=":rN3_15" function="internal">
        <lane id=":rN3_15_0" index="0" speed="6.51" length="9.03" shape="589.60,1595.20 592.05,1594.85 593.80,1593.80 594.85,1592.05 595.20,1589.60"/>
    </edge>
    <edge id=":rN3_16" function="internal">
        <lane id=":rN3_16_0" index="0" speed="16.67" length="20.80" shape="589.60,1595.20 610.40,1595.20"/>
        <lane id=":rN3_16_1" index="1" speed="16.67" length="20.80" shape="589.60,1598.40 610.40,1598.40"/>
    </edge>
    <edge id=":rN3_18" function="internal">
        <lane id=":rN3_18_0" index="0" speed="9.26" length="5.01" shape="589.60,1598.40 594.56,1599.11"/>
    </edge>
    <edge id=":rN3_19" function="internal">
        <lane id=":rN3_19_0" index="0" speed="3.65" length="1.44" shape="589.60,1598.40 590.80,1599.20"/>
    </edge>
    <edge id=":rN3_26" function="internal">
        <lane id=":rN3_26_0" index="0" speed="9.26" length="14.34" shape="594.56,1599.11 594.85,1599.15 598.60,1601.40 600.85,1605.15 601.60,1610.40"/>
    </edge>
    <edge id=":rN3_27" function="internal">
        <lane id=":rN3_27_0" index="0" speed="3.65" length="3.23" shape="590.80,1599.20 591.20,1600.00 590.80,1600.80 589.60,1601.60"/>
    </edge>
    <edge id=":rN4_0" function="internal">
        <lane id=":rN4_0_0" index="0" speed="16.67" length="20.80" shape="810.40,1604.80 789.60,1604.80"/>
        <lane id=":rN4_0_1" index="1" speed="16.67" length="20.80" shape="810.40,1601.60 789.60,1601.60"/>
    </edge>
    <edge id=":rN4_2" function="internal">
        <lane id=":rN4_2_0" index="0" speed="9.26" length="5.01" shape="810.40,1601.60 805.44,1600.89"/>
    </edge>
    <edge id=":rN4_3" function="internal">
        <lane id=":rN4_3_0" index="0" speed="3.65" length="1.44" shape="810.40,1601.60 809.20,1600.80"/>
    </edge>
    <edge id=":rN4_12" function="internal">
        <lane id=":rN4_12_0" index="0" speed="9.26" length="14.34" shape="805.44,1600.89 805.15,1600.85 801.40,1598.60 799.15,1594.85 798.40,1589.60"/>
    </edge>
    <edge id=":rN4_13" function="internal">
        <lane id=":rN4_13_0" index="0" speed="3.65" length="3.23" shape="809.20,1600.80 808.80,1600.00 809.20,1599.20 810.40,1598.40"/>
    </edge>
    <edge id=":rN4_4" function="internal">
        <lane id=":rN4_4_0" index="0" speed="6.51" length="9.03" shape="804.80,1589.60 805.15,1592.05 806.20,1593.80 807.95,1594.85 810.40,1595.20"/>
        <lane id=":rN4_4_1" index="1" speed="8.00" length="14.19" shape="801.60,1589.60 802.15,1593.45 803.80,1596.20 806.55,1597.85 810.40,1598.40"/>
    </edge>
    <edge id=":rN4_6" function="internal">
        <lane id=":rN4_6_0" index="0" speed="9.26" length="19.35" shape="801.60,1589.60 800.85,1594.85 798.60,1598.60 794.85,1600.85 789.60,1601.60"/>
    </edge>
    <edge id=":rN4_7" function="internal">
        <lane id=":rN4_7_0" index="0" speed="3.65" length="2.34" shape="801.60,1589.60 800.80,1590.80 800.00,1591.20"/>
    </edge>
    <edge id=":rN4_14" function="internal">
        <lane id=":rN4_14_0" index="0" speed="3.65" length="2.34" shape="800.00,1591.20 799.20,1590.80 798.40,1589.60"/>
    </edge>
    <edge id=":rN4_8" function="internal">
        <lane id=":rN4_8_0" index="0" speed="6.51" length="9.03" shape="789.60,1595.20 792.05,1594.85 793.80,1593.80 794.85,1592.05 795.20,1589.60"/>
    </edge>
    <edge id=":rN4_9" function="internal">
        <lane id=":rN4_9_0" index="0" speed="16.67" length="20.80" shape="789.60,1595.20 810.40,1595.20"/>
        <lane id=":rN4_9_1" index="1" speed="16.67" length="20.80" shape="789.60,1598.40 810.40,1598.40"/>
    </edge>
    <edge id=":rN4_11" function="internal">
        <lane id=":rN4_11_0" index="0" speed="3.65" length="1.44" shape="789.60,1598.40 790.80,1599.20"/>
    </edge>
    <edge id=":rN4_15" function="internal">
        <lane id=":rN4_15_0" index="0" speed="3.65" length="3.23" shape="790.80,1599.20 791.20,1600.00 790.80,1600.80 789.60,1601.60"/>
    </edge>
    <edge id=":rNE_0" function="internal">
        <lane id=":rNE_0_0" index="0" speed="11.62" length="12.44" shape="1601.31,1608.10 1599.34,1606.65 1596.73,1605.62 1593.49,1605.01 1589.60,1604.80"/>
        <lane id=":rNE_0_1" index="1" speed="12.84" length="15.27" shape="1603.57,1605.83 1600.24,1603.00 1597.39,1601.78 1594.14,1601.54 1589.60,1601.60"/>
    </edge>
    <edge id=":rNE_2" function="internal">
        <lane id=":rNE_2_0" index="0" speed="13.70" length="17.45" shape="1603.57,1605.83 1601.31,1602.88 1599.69,1599.19 1598.72,1594.76 1598.40,1589.60"/>
    </edge>
    <edge id=":rNE_3" function="internal">
        <lane id=":rNE_3_0" index="0" speed="3.65" length="1.44" shape="1603.57,1605.83 1603.29,1604.42"/>
    </edge>
    <edge id=":rNE_12" function="internal">
        <lane id=":rNE_12_0" index="0" speed="3.65" length="3.23" shape="1603.29,1604.42 1603.57,1603.57 1604.42,1603.29 1605.83,1603.57"/>
    </edge>
    <edge id=":rNE_4" function="internal">
        <lane id=":rNE_4_0" index="0" speed="11.62" length="12.44" shape="1604.80,1589.60 1605.01,1593.49 1605.62,1596.73 1606.65,1599.34 1608.10,1601.31"/>
        <lane id=":rNE_4_1" index="1" speed="12.84" length="15.27" shape="1601.60,1589.60 1601.54,1594.14 1601.78,1597.39 1603.00,1600.24 1605.83,1603.57"/>
    </edge>
    <edge id=":rNE_6" function="internal">
        <lane id=":rNE_6_0" index="0" speed="9.26" length="3.51" shape="1601.60,1589.60 1601.10,1593.07"/>
    </edge>
    <edge id=":rNE_7" function="internal">
        <lane id=":rNE_7_0" index="0" speed="3.65" length="1.44" shape="1601.60,1589.60 1600.80,1590.80"/>
    </edge>
    <edge id=":rNE_13" function="internal">
        <lane id=":rNE_13_0" index="0" speed="9.26" length="15.84" shape="1601.10,1593.07 1600.85,1594.85 1598.60,1598.60 1594.85,1600.85 1589.60,1601.60"/>
    </edge>
    <edge id=":rNE_14" function="internal">
        <lane id=":rNE_14_0" index="0" speed="3.65" length="3.23" shape="1600.80,1590.80 1600.00,1591.20 1599.20,1590.80 1598.40,1589.60"/>
    </edge>
    <edge id=":rNE_8" function="internal">
        <lane id=":rNE_8_0" index="0" speed="6.51" length="9.03" shape="1589.60,1595.20 1592.05,1594.85 1593.80,1593.80 1594.85,1592.05 1595.20,1589.60"/>
    </edge>
    <edge id=":rNE_9" function="internal">
        <lane id=":rNE_9_0" index="0" speed="14.63" length="19.96" shape="1589.60,1595.20 1595.40,1595.58 1600.42,1596.73 1604.65,1598.64 1608.10,1601.31"/>
        <lane id=":rNE_9_1" index="1" speed="13.70" length="17.45" shape="1589.60,1598.40 1594.76,1598.72 1599.19,1599.69 1602.88,1601.31 1605.83,1603.57"/>
    </edge>
    <edge id=":rNE_11" function="internal">
        <lane id=":rNE_11_0" index="0" speed="3.65" length="1.44" shape="1589.60,1598.40 1590.80,1599.20"/>
    </edge>
    <edge id=":rNE_15" function="internal">
        <lane id=":rNE_15_0" index="0" speed="3.65" length="3.23" shape="1590.80,1599.20 1591.20,1600.00 1590.80,1600.80 1589.60,1601.60"/>
    </edge>
    <edge id=":rNW_0" function="internal">
        <lane id=":rNW_0_0" index="0" speed="11.62" length="12.44" shape="-589.60,1604.80 -593.49,1605.01 -596.73,1605.62 -599.34,1606.65 -601.31,1608.10"/>
        <lane id=":rNW_0_1" index="1" speed="12.84" length="15.27" shape="-589.60,1601.60 -594.14,1601.54 -597.39,1601.78 -600.24,1603.00 -603.57,1605.83"/>
    </edge>
    <edge id=":rNW_2" function="internal">
        <lane id=":rNW_2_0" index="0" speed="9.26" length="3.51" shape="-589.60,1601.60 -593.07,1601.10"/>
    </edge>
    <edge id=":rNW_3" function="internal">
        <lane id=":rNW_3_0" index="0" speed="3.65" length="1.44" shape="-589.60,1601.60 -590.80,1600.80"/>
    </edge>
    <edge id=":rNW_12" function="internal">
        <lane id=":rNW_12_0" index="0" speed="9.26" length="15.84" shape="-593.07,1601.10 -594.85,1600.85 -598.60,1598.60 -600.85,1594.85 -601.60,1589.60"/>
    </edge>
    <edge id=":rNW_13" function="internal">
        <lane id=":rNW_13_0" index="0" speed="3.65" length="3.23" shape="-590.80,1600.80 -591.20,1600.00 -590.80,1599.20 -589.60,1598.40"/>
    </edge>
    <edge id=":rNW_4" function="internal">
        <lane id=":rNW_4_0" index="0" speed="6.51" length="9.03" shape="-595.20,1589.60 -594.85,1592.05 -593.80,1593.80 -592.05,1594.85 -589.60,1595.20"/>
    </edge>
    <edge id=":rNW_5" function="internal">
        <lane id=":rNW_5_0" index="0" speed="14.63" length="19.96" shape="-595.20,1589.60 -595.58,1595.40 -596.73,1600.42 -598.64,1604.65 -601.31,1608.10"/>
        <lane id=":rNW_5_1" index="1" speed="13.70" length="17.45" shape="-598.40,1589.60 -598.72,1594.76 -599.69,1599.19 -601.31,1602.88 -603.57,1605.83"/>
    </edge>
    <edge id=":rNW_7" function="internal">
        <lane id=":rNW_7_0" index="0" speed="3.65" length="1.44" shape="-598.40,1589.60 -599.20,1590.80"/>
    </edge>
    <edge id=":rNW_14" function="internal">
        <lane id=":rNW_14_0" index="0" speed="3.65" length="3.23" shape="-599.20,1590.80 -600.00,1591.20 -600.80,1590.80 -601.60,1589.60"/>
    </edge>
    <edge id=":rNW_8" function="internal">
        <lane id=":rNW_8_0" index="0" speed="11.62" length="12.44" shape="-608.10,1601.31 -606.65,1599.34 -605.62,1596.73 -605.01,1593.49 -604.80,1589.60"/>
        <lane id=":rNW_8_1" index="1" speed="12.84" length="15.27" shape="-605.83,1603.57 -603.00,1600.24 -601.78,1597.39 -601.54,1594.14 -601.60,1589.60"/>
    </edge>
    <edge id=":rNW_10" function="internal">
        <lane id=":rNW_10_0" index="0" speed="13.70" length="17.45" shape="-605.83,1603.57 -602.88,1601.31 -599.19,1599.69 -594.76,1598.72 -589.60,1598.40"/>
    </edge>
    <edge id=":rNW_11" function="internal">
        <lane id=":rNW_11_0" index="0" speed="3.65" length="1.44" shape="-605.83,1603.57 -604.42,1603.29"/>
    </edge>
    <edge id=":rNW_15" function="internal">
        <lane id=":rNW_15_0" index="0" speed="3.65" length="3.23" shape="-604.42,1603.29 -603.57,1603.57 -603.29,1604.42 -603.57,1605.83"/>
    </edge>
    <edge id=":rS1_0" function="internal">
        <lane id=":rS1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,-589.60 194.85,-592.05 193.80,-593.80 192.05,-594.85 189.60,-595.20"/>
        <lane id=":rS1_0_1" index="1" speed="8.00" length="14.19" shape="198.40,-589.60 197.85,-593.45 196.20,-596.20 193.45,-597.85 189.60,-598.40"/>
    </edge>
    <edge id=":rS1_2" function="internal">
        <lane id=":rS1_2_0" index="0" speed="9.26" length="19.35" shape="198.40,-589.60 199.15,-594.85 201.40,-598.60 205.15,-600.85 210.40,-601.60"/>
    </edge>
    <edge id=":rS1_3" function="internal">
        <lane id=":rS1_3_0" index="0" speed="3.65" length="2.34" shape="198.40,-589.60 199.20,-590.80 200.00,-591.20"/>
    </edge>
    <edge id=":rS1_12" function="internal">
        <lane id=":rS1_12_0" index="0" speed="3.65" length="2.34" shape="200.00,-591.20 200.80,-590.80 201.60,-589.60"/>
    </edge>
    <edge id=":rS1_4" function="internal">
        <lane id=":rS1_4_0" index="0" speed="6.51" length="9.03" shape="210.40,-595.20 207.95,-594.85 206.20,-593.80 205.15,-592.05 204.80,-589.60"/>
    </edge>
    <edge id=":rS1_5" function="internal">
        <lane id=":rS1_5_0" index="0" speed="16.67" length="20.80" shape="210.40,-595.20 189.60,-595.20"/>
        <lane id=":rS1_5_1" index="1" speed="16.67" length="20.80" shape="210.40,-598.40 189.60,-598.40"/>
    </edge>
    <edge id=":rS1_7" function="internal">
        <lane id=":rS1_7_0" index="0" speed="3.65" length="1.44" shape="210.40,-598.40 209.20,-599.20"/>
    </edge>
    <edge id=":rS1_13" function="internal">
        <lane id=":rS1_13_0" index="0" speed="3.65" length="3.23" shape="209.20,-599.20 208.80,-600.00 209.20,-600.80 210.40,-601.60"/>
    </edge>
    <edge id=":rS1_8" function="internal">
        <lane id=":rS1_8_0" index="0" speed="16.67" length="20.80" shape="189.60,-604.80 210.40,-604.80"/>
        <lane id=":rS1_8_1" index="1" speed="16.67" length="20.80" shape="189.60,-601.60 210.40,-601.60"/>
    </edge>
    <edge id=":rS1_10" function="internal">
        <lane id=":rS1_10_0" index="0" speed="9.26" length="5.01" shape="189.60,-601.60 194.56,-600.89"/>
    </edge>
    <edge id=":rS1_11" function="internal">
        <lane id=":rS1_11_0" index="0" speed="3.65" length="1.44" shape="189.60,-601.60 190.80,-600.80"/>
    </edge>
    <edge id=":rS1_14" function="internal">
        <lane id=":rS1_14_0" index="0" speed="9.26" length="14.34" shape="194.56,-600.89 194.85,-600.85 198.60,-598.60 200.85,-594.85 201.60,-589.60"/>
    </edge>
    <edge id=":rS1_15" function="internal">
        <lane id=":rS1_15_0" index="0" speed="3.65" length="3.23" shape="190.80,-600.80 191.20,-600.00 190.80,-599.20 189.60,-598.40"/>
    </edge>
    <edge id=":rS2_0" function="internal">
        <lane id=":rS2_0_0" index="0" speed="6.51" length="9.03" shape="395.20,-589.60 394.85,-592.05 393.80,-593.80 392.05,-594.85 389.60,-595.20"/>
    </edge>
    <edge id=":rS2_1" function="internal">
        <lane id=":rS2_1_0" index="0" speed="18.05" length="20.80" shape="395.20,-589.60 395.20,-610.40"/>
        <lane id=":rS2_1_1" index="1" speed="18.05" length="20.80" shape="398.40,-589.60 398.40,-610.40"/>
    </edge>
    <edge id=":rS2_3" function="internal">
        <lane id=":rS2_3_0" index="0" speed="9.26" length="5.01" shape="398.40,-589.60 399.11,-594.56"/>
    </edge>
    <edge id=":rS2_4" function="internal">
        <lane id=":rS2_4_0" index="0" speed="3.65" length="1.44" shape="398.40,-589.60 399.20,-590.80"/>
    </edge>
    <edge id=":rS2_20" function="internal">
        <lane id=":rS2_20_0" index="0" speed="9.26" length="14.34" shape="399.11,-594.56 399.15,-594.85 401.40,-598.60 405.15,-600.85 410.40,-601.60"/>
    </edge>
    <edge id=":rS2_21" function="internal">
        <lane id=":rS2_21_0" index="0" speed="3.65" length="3.23" shape="399.20,-590.80 400.00,-591.20 400.80,-590.80 401.60,-589.60"/>
    </edge>
    <edge id=":rS2_5" function="internal">
        <lane id=":rS2_5_0" index="0" speed="6.51" length="9.03" shape="410.40,-595.20 407.95,-594.85 406.20,-593.80 405.15,-592.05 404.80,-589.60"/>
    </edge>
    <edge id=":rS2_6" function="internal">
        <lane id=":rS2_6_0" index="0" speed="16.67" length="20.80" shape="410.40,-595.20 389.60,-595.20"/>
        <lane id=":rS2_6_1" index="1" speed="16.67" length="20.80" shape="410.40,-598.40 389.60,-598.40"/>
    </edge>
    <edge id=":rS2_8" function="internal">
        <lane id=":rS2_8_0" index="0" speed="9.26" length="5.01" shape="410.40,-598.40 405.44,-599.11"/>
    </edge>
    <edge id=":rS2_9" function="internal">
        <lane id=":rS2_9_0" index="0" speed="3.65" length="1.44" shape="410.40,-598.40 409.20,-599.20"/>
    </edge>
    <edge id=":rS2_22" function="internal">
        <lane id=":rS2_22_0" index="0" speed="9.26" length="14.34" shape="405.44,-599.11 405.15,-599.15 401.40,-601.40 399.15,-605.15 398.40,-610.40"/>
    </edge>
    <edge id=":rS2_23" function="internal">
        <lane id=":rS2_23_0" index="0" speed="3.65" length="3.23" shape="409.20,-599.20 408.80,-600.00 409.20,-600.80 410.40,-601.60"/>
    </edge>
    <edge id=":rS2_10" function="internal">
        <lane id=":rS2_10_0" index="0" speed="6.51" length="9.03" shape="404.80,-610.40 405.15,-607.95 406.20,-606.20 407.95,-605.15 410.40,-604.80"/>
    </edge>
    <edge id=":rS2_11" function="internal">
        <lane id=":rS2_11_0" index="0" speed="18.05" length="20.80" shape="404.80,-610.40 404.80,-589.60"/>
        <lane id=":rS2_11_1" index="1" speed="18.05" length="20.80" shape="401.60,-610.40 401.60,-589.60"/>
    </edge>
    <edge id=":rS2_13" function="internal">
        <lane id=":rS2_13_0" index="0" speed="9.26" length="5.01" shape="401.60,-610.40 400.89,-605.44"/>
    </edge>
    <edge id=":rS2_14" function="internal">
        <lane id=":rS2_14_0" index="0" speed="3.65" length="1.44" shape="401.60,-610.40 400.80,-609.20"/>
    </edge>
    <edge id=":rS2_24" function="internal">
        <lane id=":rS2_24_0" index="0" speed="9.26" length="14.34" shape="400.89,-605.44 400.85,-605.15 398.60,-601.40 394.85,-599.15 389.60,-598.40"/>
    </edge>
    <edge id=":rS2_25" function="internal">
        <lane id=":rS2_25_0" index="0" speed="3.65" length="3.23" shape="400.80,-609.20 400.00,-608.80 399.20,-609.20 398.40,-610.40"/>
    </edge>
    <edge id=":rS2_15" function="internal">
        <lane id=":rS2_15_0" index="0" speed="6.51" length="9.03" shape="389.60,-604.80 392.05,-605.15 393.80,-606.20 394.85,-607.95 395.20,-610.40"/>
    </edge>
    <edge id=":rS2_16" function="internal">
        <lane id=":rS2_16_0" index="0" speed="16.67" length="20.80" shape="389.60,-604.80 410.40,-604.80"/>
        <lane id=":rS2_16_1" index="1" speed="16.67" length="20.80" shape="389.60,-601.60 410.40,-601.60"/>
    </edge>
    <edge id=":rS2_18" function="internal">
        <lane id=":rS2_18_0" index="0" speed="9.26" length="5.01" shape="389.60,-601.60 394.56,-600.89"/>
    </edge>
    <edge id=":rS2_19" function="internal">
        <lane id=":rS2_19_0" index="0" speed="3.65" length="1.44" shape="389.60,-601.60 390.80,-600.80"/>
    </edge>
    <edge id=":rS2_26" function="internal">
        <lane id=":rS2_26_0" index="0" speed="9.26" length="14.34" shape="394.56,-600.89 394.85,-600.85 398.60,-598.60 400.85,-594.85 401.60,-589.60"/>
    </edge>
    <edge id=":rS2_27" function="internal">
        <lane id=":rS2_27_0" index="0" speed="3.65" length="3.23" shape="390.80,-600.80 391.20,-600.00 390.80,-599.20 389.60,-598.40"/>
    </edge>
    <edge id=":rS3_0" function="internal">
        <lane id=":rS3_0_0" index="0" speed="6.51" length="9.03" shape="595.20,-589.60 594.85,-592.05 593.80,-593.80 592.05,-594.85 589.60,-595.20"/>
        <lane id=":rS3_0_1" index="1" speed="8.00" length="14.19" shape="598.40,-589.60 597.85,-593.45 596.20,-596.20 593.45,-597.85 589.60,-598.40"/>
    </edge>
    <edge id=":rS3_2" function="internal">
        <lane id=":rS3_2_0" index="0" speed="9.26" length="19.35" shape="598.40,-589.60 599.15,-594.85 601.40,-598.60 605.15,-600.85 610.40,-601.60"/>
    </edge>
    <edge id=":rS3_3" function="internal">
        <lane id=":rS3_3_0" index="0" speed="3.65" length="2.34" shape="598.40,-589.60 599.20,-590.80 600.00,-591.20"/>
    </edge>
    <edge id=":rS3_12" function="internal">
        <lane id=":rS3_12_0" index="0" speed="3.65" length="2.34" shape="600.00,-591.20 600.80,-590.80 601.60,-589.60"/>
    </edge>
    <edge id=":rS3_4" function="internal">
        <lane id=":rS3_4_0" index="0" speed="6.51" length="9.03" shape="610.40,-595.20 607.95,-594.85 606.20,-593.80 605.15,-592.05 604.80,-589.60"/>
    </edge>
    <edge id=":rS3_5" function="internal">
        <lane id=":rS3_5_0" index="0" speed="16.67" length="20.80" shape="610.40,-595.20 589.60,-595.20"/>
        <lane id=":rS3_5_1" index="1" speed="16.67" length="20.80" shape="610.40,-598.40 589.60,-598.40"/>
    </edge>
    <edge id=":rS3_7" function="internal">
        <lane id=":rS3_7_0" index="0" speed="3.65" length="1.44" shape="610.40,-598.40 609.20,-599.20"/>
    </edge>
    <edge id=":rS3_13" function="internal">
        <lane id=":rS3_13_0" index="0" speed="3.65" length="3.23" shape="609.20,-599.20 608.80,-600.00 609.20,-600.80 610.40,-601.60"/>
    </edge>
    <edge id=":rS3_8" function="internal">
        <lane id=":rS3_8_0" index="0" speed="16.67" length="20.80" shape="589.60,-604.80 610.40,-604.80"/>
        <lane id=":rS3_8_1" index="1" speed="16.67" length="20.80" shape="589.60,-601.60 610.40,-601.60"/>
    </edge>
    <edge id=":rS3_10" function="internal">
        <lane id=":rS3_10_0" index="0" speed="9.26" length="5.01" shape="589.60,-601.60 594.56,-600.89"/>
    </edge>
    <edge id=":rS3_11" function="internal">
        <lane id=":rS3_11_0" index="0" speed="3.65" length="1.44" shape="589.60,-601.60 590.80,-600.80"/>
    </edge>
    <edge id=":rS3_14" function="internal">
        <lane id=":rS3_14_0" index="0" speed="9.26" length="14.34" shape="594.56,-600.89 594.85,-600.85 598.60,-598.60 600.85,-594.85 601.60,-589.60"/>
    </edge>
    <edge id=":rS3_15" function="internal">
        <lane id=":rS3_15_0" index="0" speed="3.65" length="3.23" shape="590.80,-600.80 591.20,-600.00 590.80,-599.20 589.60,-598.40"/>
    </edge>
    <edge id=":rS4_0" function="internal">
        <lane id=":rS4_0_0" index="0" speed="6.51" length="9.03" shape="795.20,-589.60 794.85,-592.05 793.80,-593.80 792.05,-594.85 789.60,-595.20"/>
        <lane id=":rS4_0_1" index="1" speed="8.00" length="14.19" shape="798.40,-589.60 797.85,-593.45 796.20,-596.20 793.45,-597.85 789.60,-598.40"/>
    </edge>
    <edge id=":rS4_2" function="internal">
        <lane id=":rS4_2_0" index="0" speed="9.26" length="19.35" shape="798.40,-589.60 799.15,-594.85 801.40,-598.60 805.15,-600.85 810.40,-601.60"/>
    </edge>
    <edge id=":rS4_3" function="internal">
        <lane id=":rS4_3_0" index="0" speed="3.65" length="2.34" shape="798.40,-589.60 799.20,-590.80 800.00,-591.20"/>
    </edge>
    <edge id=":rS4_12" function="internal">
        <lane id=":rS4_12_0" index="0" speed="3.65" length="2.34" shape="800.00,-591.20 800.80,-590.80 801.60,-589.60"/>
    </edge>
    <edge id=":rS4_4" function="internal">
        <lane id=":rS4_4_0" index="0" speed="6.51" length="9.03" shape="810.40,-595.20 807.95,-594.85 806.20,-593.80 805.15,-592.05 804.80,-589.60"/>
    </edge>
    <edge id=":rS4_5" function="internal">
        <lane id=":rS4_5_0" index="0" speed="16.67" length="20.80" shape="810.40,-595.20 789.60,-595.20"/>
        <lane id=":rS4_5_1" index="1" speed="16.67" length="20.80" shape="810.40,-598.40 789.60,-598.40"/>
    </edge>
    <edge id=":rS4_7" function="internal">
        <lane id=":rS4_7_0" index="0" speed="3.65" length="1.44" shape="810.40,-598.40 809.20,-599.20"/>
    </edge>
    <edge id=":rS4_13" function="internal">
        <lane id=":rS4_13_0" index="0" speed="3.65" length="3.23" shape="809.20,-599.20 808.80,-600.00 809.20,-600.80 810.40,-601.60"/>
    </edge>
    <edge id=":rS4_8" function="internal">
        <lane id=":rS4_8_0" index="0" speed="16.67" length="20.80" shape="789.60,-604.80 810.40,-604.80"/>
        <lane id=":rS4_8_1" index="1" speed="16.67" length="20.80" shape="789.60,-601.60 810.40,-601.60"/>
    </edge>
    <edge id=":rS4_10" function="internal">
        <lane id=":rS4_10_0" index="0" speed="9.26" length="5.01" shape="789.60,-601.60 794.56,-600.89"/>
    </edge>
    <edge id=":rS4_11" function="internal">
        <lane id=":rS4_11_0" index="0" speed="3.65" length="1.44" shape="789.60,-601.60 790.80,-600.80"/>
    </edge>
    <edge id=":rS4_14" function="internal">
        <lane id=":rS4_14_0" index="0" speed="9.26" length="14.34" shape="794.56,-600.89 794.85,-600.85 798.60,-598.60 800.85,-594.85 801.60,-589.60"/>
    </edge>
    <edge id=":rS4_15" function="internal">
        <lane id=":rS4_15_0" index="0" speed="3.65" length="3.23" shape="790.80,-600.80 791.20,-600.00 790.80,-599.20 789.60,-598.40"/>
    </edge>
    <edge id=":rSE_0" function="internal">
        <lane id=":rSE_0_0" index="0" speed="6.51" length="9.03" shape="1595.20,-589.60 1594.85,-592.05 1593.80,-593.80 1592.05,-594.85 1589.60,-595.20"/>
    </edge>
    <edge id=":rSE_1" function="internal">
        <lane id=":rSE_1_0" index="0" speed="14.63" length="19.96" shape="1595.20,-589.60 1595.58,-595.40 1596.73,-600.42 1598.64,-604.65 1601.31,-608.10"/>
        <lane id=":rSE_1_1" index="1" speed="13.70" length="17.45" shape="1598.40,-589.60 1598.72,-594.76 1599.69,-599.19 1601.31,-602.88 1603.57,-605.83"/>
    </edge>
    <edge id=":rSE_3" function="internal">
        <lane id=":rSE_3_0" index="0" speed="3.65" length="1.44" shape="1598.40,-589.60 1599.20,-590.80"/>
    </edge>
    <edge id=":rSE_12" function="internal">
        <lane id=":rSE_12_0" index="0" speed="3.65" length="3.23" shape="1599.20,-590.80 1600.00,-591.20 1600.80,-590.80 1601.60,-589.60"/>
    </edge>
    <edge id=":rSE_4" function="internal">
        <lane id=":rSE_4_0" index="0" speed="11.62" length="12.44" shape="1608.10,-601.31 1606.65,-599.34 1605.62,-596.73 1605.01,-593.49 1604.80,-589.60"/>
        <lane id=":rSE_4_1" index="1" speed="12.70" length="14.95" shape="1605.83,-603.57 1603.98,-601.11 1602.66,-597.96 1601.86,-594.12 1601.60,-589.60"/>
    </edge>
    <edge id=":rSE_6" function="internal">
        <lane id=":rSE_6_0" index="0" speed="13.70" length="2.70" shape="1605.83,-603.57 1603.69,-601.93"/>
    </edge>
    <edge id=":rSE_7" function="internal">
        <lane id=":rSE_7_0" index="0" speed="3.65" length="1.31" shape="1605.83,-603.57 1604.55,-603.31"/>
    </edge>
    <edge id=":rSE_13" function="internal">
        <lane id=":rSE_13_0" index="0" speed="13.70" length="14.75" shape="1603.69,-601.93 1602.88,-601.31 1599.19,-599.69 1594.76,-598.72 1589.60,-598.40"/>
    </edge>
    <edge id=":rSE_14" function="internal">
        <lane id=":rSE_14_0" index="0" speed="3.65" length="3.36" shape="1604.55,-603.31 1604.42,-603.29 1603.57,-603.57 1603.29,-604.42 1603.57,-605.83"/>
    </edge>
    <edge id=":rSE_8" function="internal">
        <lane id=":rSE_8_0" index="0" speed="11.62" length="12.44" shape="1589.60,-604.80 1593.49,-605.01 1596.73,-605.62 1599.34,-606.65 1601.31,-608.10"/>
        <lane id=":rSE_8_1" index="1" speed="12.84" length="15.27" shape="1589.60,-601.60 1594.14,-601.54 1597.39,-601.78 1600.24,-603.00 1603.57,-605.83"/>
    </edge>
    <edge id=":rSE_10" function="internal">
        <lane id=":rSE_10_0" index="0" speed="9.26" length="19.35" shape="1589.60,-601.60 1594.85,-600.85 1598.60,-598.60 1600.85,-594.85 1601.60,-589.60"/>
    </edge>
    <edge id=":rSE_11" function="internal">
        <lane id=":rSE_11_0" index="0" speed="3.65" length="2.34" shape="1589.60,-601.60 1590.80,-600.80 1591.20,-600.00"/>
    </edge>
    <edge id=":rSE_15" function="internal">
        <lane id=":rSE_15_0" index="0" speed="3.65" length="2.34" shape="1591.20,-600.00 1590.80,-599.20 1589.60,-598.40"/>
    </edge>
    <edge id=":rSW_0" function="internal">
        <lane id=":rSW_0_0" index="0" speed="11.62" length="12.44" shape="-604.80,-589.60 -605.01,-593.49 -605.62,-596.73 -606.65,-599.34 -608.10,-601.31"/>
        <lane id=":rSW_0_1" index="1" speed="12.70" length="14.95" shape="-601.60,-589.60 -601.86,-594.12 -602.66,-597.96 -603.98,-601.11 -605.83,-603.57"/>
    </edge>
    <edge id=":rSW_2" function="internal">
        <lane id=":rSW_2_0" index="0" speed="9.26" length="3.51" shape="-601.60,-589.60 -601.10,-593.07"/>
    </edge>
    <edge id=":rSW_3" function="internal">
        <lane id=":rSW_3_0" index="0" speed="3.65" length="1.44" shape="-601.60,-589.60 -600.80,-590.80"/>
    </edge>
    <edge id=":rSW_12" function="internal">
        <lane id=":rSW_12_0" index="0" speed="9.26" length="15.84" shape="-601.10,-593.07 -600.85,-594.85 -598.60,-598.60 -594.85,-600.85 -589.60,-601.60"/>
    </edge>
    <edge id=":rSW_13" function="internal">
        <lane id=":rSW_13_0" index="0" speed="3.65" length="3.23" shape="-600.80,-590.80 -600.00,-591.20 -599.20,-590.80 -598.40,-589.60"/>
    </edge>
    <edge id=":rSW_4" function="internal">
        <lane id=":rSW_4_0" index="0" speed="6.51" length="9.03" shape="-589.60,-595.20 -592.05,-594.85 -593.80,-593.80 -594.85,-592.05 -595.20,-589.60"/>
    </edge>
    <edge id=":rSW_5" function="internal">
        <lane id=":rSW_5_0" index="0" speed="14.63" length="19.96" shape="-589.60,-595.20 -595.40,-595.58 -600.42,-596.73 -604.65,-598.64 -608.10,-601.31"/>
        <lane id=":rSW_5_1" index="1" speed="13.70" length="17.45" shape="-589.60,-598.40 -594.76,-598.72 -599.19,-599.69 -602.88,-601.31 -605.83,-603.57"/>
    </edge>
    <edge id=":rSW_7" function="internal">
        <lane id=":rSW_7_0" index="0" speed="3.65" length="1.44" shape="-589.60,-598.40 -590.80,-599.20"/>
    </edge>
    <edge id=":rSW_14" function="internal">
        <lane id=":rSW_14_0" index="0" speed="3.65" length="3.23" shape="-590.80,-599.20 -591.20,-600.00 -590.80,-600.80 -589.60,-601.60"/>
    </edge>
    <edge id=":rSW_8" function="internal">
        <lane id=":rSW_8_0" index="0" speed="11.62" length="12.44" shape="-601.31,-608.10 -599.34,-606.65 -596.73,-605.62 -593.49,-605.01 -589.60,-604.80"/>
        <lane id=":rSW_8_1" index="1" speed="12.84" length="15.27" shape="-603.57,-605.83 -600.24,-603.00 -597.39,-601.78 -594.14,-601.54 -589.60,-601.60"/>
    </edge>
    <edge id=":rSW_10" function="internal">
        <lane id=":rSW_10_0" index="0" speed="13.70" length="17.45" shape="-603.57,-605.83 -601.31,-602.88 -599.69,-599.19 -598.72,-594.76 -598.40,-589.60"/>
    </edge>
    <edge id=":rSW_11" function="internal">
        <lane id=":rSW_11_0" index="0" speed="3.65" length="1.44" shape="-603.57,-605.83 -603.29,-604.42"/>
    </edge>
    <edge id=":rSW_15" function="internal">
        <lane id=":rSW_15_0" index="0" speed="3.65" length="3.23" shape="-603.29,-604.42 -603.57,-603.57 -604.42,-603.29 -605.83,-603.57"/>
    </edge>
    <edge id=":rW1_0" function="internal">
        <lane id=":rW1_0_0" index="0" speed="16.67" length="20.80" shape="-604.80,210.40 -604.80,189.60"/>
        <lane id=":rW1_0_1" index="1" speed="16.67" length="20.80" shape="-601.60,210.40 -601.60,189.60"/>
    </edge>
    <edge id=":rW1_2" function="internal">
        <lane id=":rW1_2_0" index="0" speed="9.26" length="5.01" shape="-601.60,210.40 -600.89,205.44"/>
    </edge>
    <edge id=":rW1_3" function="internal">
        <lane id=":rW1_3_0" index="0" speed="3.65" length="1.44" shape="-601.60,210.40 -600.80,209.20"/>
    </edge>
    <edge id=":rW1_12" function="internal">
        <lane id=":rW1_12_0" index="0" speed="9.26" length="14.34" shape="-600.89,205.44 -600.85,205.15 -598.60,201.40 -594.85,199.15 -589.60,198.40"/>
    </edge>
    <edge id=":rW1_13" function="internal">
        <lane id=":rW1_13_0" index="0" speed="3.65" length="3.23" shape="-600.80,209.20 -600.00,208.80 -599.20,209.20 -598.40,210.40"/>
    </edge>
    <edge id=":rW1_4" function="internal">
        <lane id=":rW1_4_0" index="0" speed="6.51" length="9.03" shape="-589.60,204.80 -592.05,205.15 -593.80,206.20 -594.85,207.95 -595.20,210.40"/>
        <lane id=":rW1_4_1" index="1" speed="8.00" length="14.19" shape="-589.60,201.60 -593.45,202.15 -596.20,203.80 -597.85,206.55 -598.40,210.40"/>
    </edge>
    <edge id=":rW1_6" function="internal">
        <lane id=":rW1_6_0" index="0" speed="9.26" length="19.35" shape="-589.60,201.60 -594.85,200.85 -598.60,198.60 -600.85,194.85 -601.60,189.60"/>
    </edge>
    <edge id=":rW1_7" function="internal">
        <lane id=":rW1_7_0" index="0" speed="3.65" length="2.34" shape="-589.60,201.60 -590.80,200.80 -591.20,200.00"/>
    </edge>
    <edge id=":rW1_14" function="internal">
        <lane id=":rW1_14_0" index="0" speed="3.65" length="2.34" shape="-591.20,200.00 -590.80,199.20 -589.60,198.40"/>
    </edge>
    <edge id=":rW1_8" function="internal">
        <lane id=":rW1_8_0" index="0" speed="6.51" length="9.03" shape="-595.20,189.60 -594.85,192.05 -593.80,193.80 -592.05,194.85 -589.60,195.20"/>
    </edge>
    <edge id=":rW1_9" function="internal">
        <lane id=":rW1_9_0" index="0" speed="16.67" length="20.80" shape="-595.20,189.60 -595.20,210.40"/>
        <lane id=":rW1_9_1" index="1" speed="16.67" length="20.80" shape="-598.40,189.60 -598.40,210.40"/>
    </edge>
    <edge id=":rW1_11" function="internal">
        <lane id=":rW1_11_0" index="0" speed="3.65" length="1.44" shape="-598.40,189.60 -599.20,190.80"/>
    </edge>
    <edge id=":rW1_15" function="internal">
        <lane id=":rW1_15_0" index="0" speed="3.65" length="3.23" shape="-599.20,190.80 -600.00,191.20 -600.80,190.80 -601.60,189.60"/>
    </edge>
    <edge id=":rW2_0" function="internal">
        <lane id=":rW2_0_0" index="0" speed="6.51" length="9.03" shape="-604.80,410.40 -605.15,407.95 -606.20,406.20 -607.95,405.15 -610.40,404.80"/>
    </edge>
    <edge id=":rW2_1" function="internal">
        <lane id=":rW2_1_0" index="0" speed="16.67" length="20.80" shape="-604.80,410.40 -604.80,389.60"/>
        <lane id=":rW2_1_1" index="1" speed="16.67" length="20.80" shape="-601.60,410.40 -601.60,389.60"/>
    </edge>
    <edge id=":rW2_3" function="internal">
        <lane id=":rW2_3_0" index="0" speed="9.26" length="5.01" shape="-601.60,410.40 -600.89,405.44"/>
    </edge>
    <edge id=":rW2_4" function="internal">
        <lane id=":rW2_4_0" index="0" speed="3.65" length="1.44" shape="-601.60,410.40 -600.80,409.20"/>
    </edge>
    <edge id=":rW2_20" function="internal">
        <lane id=":rW2_20_0" index="0" speed="9.26" length="14.34" shape="-600.89,405.44 -600.85,405.15 -598.60,401.40 -594.85,399.15 -589.60,398.40"/>
    </edge>
    <edge id=":rW2_21" function="internal">
        <lane id=":rW2_21_0" index="0" speed="3.65" length="3.23" shape="-600.80,409.20 -600.00,408.80 -599.20,409.20 -598.40,410.40"/>
    </edge>
    <edge id=":rW2_5" function="internal">
        <lane id=":rW2_5_0" index="0" speed="6.51" length="9.03" shape="-589.60,404.80 -592.05,405.15 -593.80,406.20 -594.85,407.95 -595.20,410.40"/>
    </edge>
    <edge id=":rW2_6" function="internal">
        <lane id=":rW2_6_0" index="0" speed="18.05" length="20.80" shape="-589.60,404.80 -610.40,404.80"/>
        <lane id=":rW2_6_1" index="1" speed="18.05" length="20.80" shape="-589.60,401.60 -610.40,401.60"/>
    </edge>
    <edge id=":rW2_8" function="internal">
        <lane id=":rW2_8_0" index="0" speed="9.26" length="5.01" shape="-589.60,401.60 -594.56,400.89"/>
    </edge>
    <edge id=":rW2_9" function="internal">
        <lane id=":rW2_9_0" index="0" speed="3.65" length="1.44" shape="-589.60,401.60 -590.80,400.80"/>
    </edge>
    <edge id=":rW2_22" function="internal">
        <lane id=":rW2_22_0" index="0" speed="9.26" length="14.34" shape="-594.56,400.89 -594.85,400.85 -598.60,398.60 -600.85,394.85 -601.60,389.60"/>
    </edge>
    <edge id=":rW2_23" function="internal">
        <lane id=":rW2_23_0" index="0" speed="3.65" length="3.23" shape="-590.80,400.80 -591.20,400.00 -590.80,399.20 -589.60,398.40"/>
    </edge>
    <edge id=":rW2_10" function="internal">
        <lane id=":rW2_10_0" index="0" speed="6.51" length="9.03" shape="-595.20,389.60 -594.85,392.05 -593.80,393.80 -592.05,394.85 -589.60,395.20"/>
    </edge>
    <edge id=":rW2_11" function="internal">
        <lane id=":rW2_11_0" index="0" speed="16.67" length="20.80" shape="-595.20,389.60 -595.20,410.40"/>
        <lane id=":rW2_11_1" index="1" speed="16.67" length="20.80" shape="-598.40,389.60 -598.40,410.40"/>
    </edge>
    <edge id=":rW2_13" function="internal">
        <lane id=":rW2_13_0" index="0" speed="9.26" length="5.01" shape="-598.40,389.60 -599.11,394.56"/>
    </edge>
    <edge id=":rW2_14" function="internal">
        <lane id=":rW2_14_0" index="0" speed="3.65" length="1.44" shape="-598.40,389.60 -599.20,390.80"/>
    </edge>
    <edge id=":rW2_24" function="internal">
        <lane id=":rW2_24_0" index="0" speed="9.26" length="14.34" shape="-599.11,394.56 -599.15,394.85 -601.40,398.60 -605.15,400.85 -610.40,401.60"/>
    </edge>
    <edge id=":rW2_25" function="internal">
        <lane id=":rW2_25_0" index="0" speed="3.65" length="3.23" shape="-599.20,390.80 -600.00,391.20 -600.80,390.80 -601.60,389.60"/>
    </edge>
    <edge id=":rW2_15" function="internal">
        <lane id=":rW2_15_0" index="0" speed="6.51" length="9.03" shape="-610.40,395.20 -607.95,394.85 -606.20,393.80 -605.15,392.05 -604.80,389.60"/>
    </edge>
    <edge id=":rW2_16" function="internal">
        <lane id=":rW2_16_0" index="0" speed="18.05" length="20.80" shape="-610.40,395.20 -589.60,395.20"/>
        <lane id=":rW2_16_1" index="1" speed="18.05" length="20.80" shape="-610.40,398.40 -589.60,398.40"/>
    </edge>
    <edge id=":rW2_18" function="internal">
        <lane id=":rW2_18_0" index="0" speed="9.26" length="5.01" shape="-610.40,398.40 -605.44,399.11"/>
    </edge>
    <edge id=":rW2_19" function="internal">
        <lane id=":rW2_19_0" index="0" speed="3.65" length="1.44" shape="-610.40,398.40 -609.20,399.20"/>
    </edge>
    <edge id=":rW2_26" function="internal">
        <lane id=":rW2_26_0" index="0" speed="9.26" length="14.34" shape="-605.44,399.11 -605.15,399.15 -601.40,401.40 -599.15,405.15 -598.40,410.40"/>
    </edge>
    <edge id=":rW2_27" function="internal">
        <lane id=":rW2_27_0" index="0" speed="3.65" length="3.23" shape="-609.20,399.20 -608.80,400.00 -609.20,400.80 -610.40,401.60"/>
    </edge>
    <edge id=":rW3_0" function="internal">
        <lane id=":rW3_0_0" index="0" speed="16.67" length="20.80" shape="-604.80,610.40 -604.80,589.60"/>
        <lane id=":rW3_0_1" index="1" speed="16.67" length="20.80" shape="-601.60,610.40 -601.60,589.60"/>
    </edge>
    <edge id=":rW3_2" function="internal">
        <lane id=":rW3_2_0" index="0" speed="9.26" length="5.01" shape="-601.60,610.40 -600.89,605.44"/>
    </edge>
    <edge id=":rW3_3" function="internal">
        <lane id=":rW3_3_0" index="0" speed="3.65" length="1.44" shape="-601.60,610.40 -600.80,609.20"/>
    </edge>
    <edge id=":rW3_12" function="internal">
        <lane id=":rW3_12_0" index="0" speed="9.26" length="14.34" shape="-600.89,605.44 -600.85,605.15 -598.60,601.40 -594.85,599.15 -589.60,598.40"/>
    </edge>
    <edge id=":rW3_13" function="internal">
        <lane id=":rW3_13_0" index="0" speed="3.65" length="3.23" shape="-600.80,609.20 -600.00,608.80 -599.20,609.20 -598.40,610.40"/>
    </edge>
    <edge id=":rW3_4" function="internal">
        <lane id=":rW3_4_0" index="0" speed="6.51" length="9.03" shape="-589.60,604.80 -592.05,605.15 -593.80,606.20 -594.85,607.95 -595.20,610.40"/>
        <lane id=":rW3_4_1" index="1" speed="8.00" length="14.19" shape="-589.60,601.60 -593.45,602.15 -596.20,603.80 -597.85,606.55 -598.40,610.40"/>
    </edge>
    <edge id=":rW3_6" function="internal">
        <lane id=":rW3_6_0" index="0" speed="9.26" length="19.35" shape="-589.60,601.60 -594.85,600.85 -598.60,598.60 -600.85,594.85 -601.60,589.60"/>
    </edge>
    <edge id=":rW3_7" function="internal">
        <lane id=":rW3_7_0" index="0" speed="3.65" length="2.34" shape="-589.60,601.60 -590.80,600.80 -591.20,600.00"/>
    </edge>
    <edge id=":rW3_14" function="internal">
        <lane id=":rW3_14_0" index="0" speed="3.65" length="2.34" shape="-591.20,600.00 -590.80,599.20 -589.60,598.40"/>
    </edge>
    <edge id=":rW3_8" function="internal">
        <lane id=":rW3_8_0" index="0" speed="6.51" length="9.03" shape="-595.20,589.60 -594.85,592.05 -593.80,593.80 -592.05,594.85 -589.60,595.20"/>
    </edge>
    <edge id=":rW3_9" function="internal">
        <lane id=":rW3_9_0" index="0" speed="16.67" length="20.80" shape="-595.20,589.60 -595.20,610.40"/>
        <lane id=":rW3_9_1" index="1" speed="16.67" length="20.80" shape="-598.40,589.60 -598.40,610.40"/>
    </edge>
    <edge id=":rW3_11" function="internal">
        <lane id=":rW3_11_0" index="0" speed="3.65" length="1.44" shape="-598.40,589.60 -599.20,590.80"/>
    </edge>
    <edge id=":rW3_15" function="internal">
        <lane id=":rW3_15_0" index="0" speed="3.65" length="3.23" shape="-599.20,590.80 -600.00,591.20 -600.80,590.80 -601.60,589.60"/>
    </edge>
    <edge id=":rW4_0" function="internal">
        <lane id=":rW4_0_0" index="0" speed="16.67" length="20.80" shape="-604.80,810.40 -604.80,789.60"/>
        <lane id=":rW4_0_1" index="1" speed="16.67" length="20.80" shape="-601.60,810.40 -601.60,789.60"/>
    </edge>
    <edge id=":rW4_2" function="internal">
        <lane id=":rW4_2_0" index="0" speed="9.26" length="5.01" shape="-601.60,810.40 -600.89,805.44"/>
    </edge>
    <edge id=":rW4_3" function="internal">
        <lane id=":rW4_3_0" index="0" speed="3.65" length="1.44" shape="-601.60,810.40 -600.80,809.20"/>
    </edge>
    <edge id=":rW4_12" function="internal">
        <lane id=":rW4_12_0" index="0" speed="9.26" length="14.34" shape="-600.89,805.44 -600.85,805.15 -598.60,801.40 -594.85,799.15 -589.60,798.40"/>
    </edge>
    <edge id=":rW4_13" function="internal">
        <lane id=":rW4_13_0" index="0" speed="3.65" length="3.23" shape="-600.80,809.20 -600.00,808.80 -599.20,809.20 -598.40,810.40"/>
    </edge>
    <edge id=":rW4_4" function="internal">
        <lane id=":rW4_4_0" index="0" speed="6.51" length="9.03" shape="-589.60,804.80 -592.05,805.15 -593.80,806.20 -594.85,807.95 -595.20,810.40"/>
        <lane id=":rW4_4_1" index="1" speed="8.00" length="14.19" shape="-589.60,801.60 -593.45,802.15 -596.20,803.80 -597.85,806.55 -598.40,810.40"/>
    </edge>
    <edge id=":rW4_6" function="internal">
        <lane id=":rW4_6_0" index="0" speed="9.26" length="19.35" shape="-589.60,801.60 -594.85,800.85 -598.60,798.60 -600.85,794.85 -601.60,789.60"/>
    </edge>
    <edge id=":rW4_7" function="internal">
        <lane id=":rW4_7_0" index="0" speed="3.65" length="2.34" shape="-589.60,801.60 -590.80,800.80 -591.20,800.00"/>
    </edge>
    <edge id=":rW4_14" function="internal">
        <lane id=":rW4_14_0" index="0" speed="3.65" length="2.34" shape="-591.20,800.00 -590.80,799.20 -589.60,798.40"/>
    </edge>
    <edge id=":rW4_8" function="internal">
        <lane id=":rW4_8_0" index="0" speed="6.51" length="9.03" shape="-595.20,789.60 -594.85,792.05 -593.80,793.80 -592.05,794.85 -589.60,795.20"/>
    </edge>
    <edge id=":rW4_9" function="internal">
        <lane id=":rW4_9_0" index="0" speed="16.67" length="20.80" shape="-595.20,789.60 -595.20,810.40"/>
        <lane id=":rW4_9_1" index="1" speed="16.67" length="20.80" shape="-598.40,789.60 -598.40,810.40"/>
    </edge>
    <edge id=":rW4_11" function="internal">
        <lane id=":rW4_11_0" index="0" speed="3.65" length="1.44" shape="-598.40,789.60 -599.20,790.80"/>
    </edge>
    <edge id=":rW4_15" function="internal">
        <lane id=":rW4_15_0" index="0" speed="3.65" length="3.23" shape="-599.20,790.80 -600.00,791.20 -600.80,790.80 -601.60,789.60"/>
    </edge>
    <edge id=":s1i_0" function="internal">
        <lane id=":s1i_0_0" index="0" speed="22.22" length="14.75" shape="-3694.76,404.80 -3709.51,404.80"/>
        <lane id=":s1i_0_1" index="1" speed="22.22" length="14.75" shape="-3694.76,401.60 -3709.51,401.60"/>
    </edge>
    <edge id=":s1i_2" function="internal">
        <lane id=":s1i_2_0" index="0" speed="3.65" length="1.44" shape="-3694.76,401.60 -3695.96,400.80"/>
    </edge>
    <edge id=":s1i_10" function="internal">
        <lane id=":s1i_10_0" index="0" speed="3.65" length="3.23" shape="-3695.96,400.80 -3696.36,400.00 -3695.96,399.20 -3694.76,398.40"/>
    </edge>
    <edge id=":s1i_3" function="internal">
        <lane id=":s1i_3_0" index="0" speed="7.73" length="9.94" shape="-3701.88,389.30 -3700.70,391.88 -3699.12,393.72 -3697.14,394.83 -3694.76,395.20"/>
    </edge>
    <edge id=":s1i_4" function="internal">
        <lane id=":s1i_4_0" index="0" speed="8.08" length="18.07" shape="-3701.88,389.30 -3700.82,394.68 -3701.74,398.52 -3704.63,400.83 -3709.51,401.60"/>
    </edge>
    <edge id=":s1i_5" function="internal">
        <lane id=":s1i_5_0" index="0" speed="22.22" length="14.75" shape="-3709.51,395.20 -3694.76,395.20"/>
        <lane id=":s1i_5_1" index="1" speed="22.22" length="14.75" shape="-3709.51,398.40 -3694.76,398.40"/>
    </edge>
    <edge id=":s1i_7" function="internal">
        <lane id=":s1i_7_0" index="0" speed="3.65" length="1.44" shape="-3709.51,398.40 -3708.31,399.20"/>
    </edge>
    <edge id=":s1i_11" function="internal">
        <lane id=":s1i_11_0" index="0" speed="3.65" length="3.23" shape="-3708.31,399.20 -3707.91,400.00 -3708.31,400.80 -3709.51,401.60"/>
    </edge>
    <edge id=":s1i_8" function="internal">
        <lane id=":s1i_8_0" index="0" speed="5.92" length="9.10" shape="-3705.25,410.70 -3704.78,408.12 -3705.33,406.28 -3706.91,405.17 -3709.51,404.80"/>
    </edge>
    <edge id=":s1i_9" function="internal">
        <lane id=":s1i_9_0" index="0" speed="9.99" length="17.14" shape="-3705.25,410.70 -3703.06,405.32 -3700.58,401.48 -3697.81,399.17 -3694.76,398.40"/>
    </edge>
    <edge id=":s1o_0" function="internal">
        <lane id=":s1o_0_0" index="0" speed="5.92" length="9.10" shape="-4290.49,404.80 -4293.09,405.17 -4294.67,406.28 -4295.22,408.12 -4294.75,410.70"/>
    </edge>
    <edge id=":s1o_1" function="internal">
        <lane id=":s1o_1_0" index="0" speed="22.22" length="14.75" shape="-4290.49,404.80 -4305.24,404.80"/>
        <lane id=":s1o_1_1" index="1" speed="22.22" length="14.75" shape="-4290.49,401.60 -4305.24,401.60"/>
    </edge>
    <edge id=":s1o_3" function="internal">
        <lane id=":s1o_3_0" index="0" speed="8.08" length="4.56" shape="-4290.49,401.60 -4295.00,400.89"/>
    </edge>
    <edge id=":s1o_4" function="internal">
        <lane id=":s1o_4_0" index="0" speed="3.65" length="1.44" shape="-4290.49,401.60 -4291.69,400.80"/>
    </edge>
    <edge id=":s1o_10" function="internal">
        <lane id=":s1o_10_0" index="0" speed="8.08" length="13.51" shape="-4295.00,400.89 -4295.37,400.83 -4298.26,398.52 -4299.18,394.68 -4298.12,389.30"/>
    </edge>
    <edge id=":s1o_11" function="internal">
        <lane id=":s1o_11_0" index="0" speed="3.65" length="3.23" shape="-4291.69,400.80 -4292.09,400.00 -4291.69,399.20 -4290.49,398.40"/>
    </edge>
    <edge id=":s1o_5" function="internal">
        <lane id=":s1o_5_0" index="0" speed="7.73" length="9.94" shape="-4305.24,395.20 -4302.86,394.83 -4300.88,393.72 -4299.30,391.88 -4298.12,389.30"/>
    </edge>
    <edge id=":s1o_6" function="internal">
        <lane id=":s1o_6_0" index="0" speed="22.22" length="14.75" shape="-4305.24,395.20 -4290.49,395.20"/>
        <lane id=":s1o_6_1" index="1" speed="22.22" length="14.75" shape="-4305.24,398.40 -4290.49,398.40"/>
    </edge>
    <edge id=":s1o_8" function="internal">
        <lane id=":s1o_8_0" index="0" speed="9.99" length="2.96" shape="-4305.24,398.40 -4302.37,399.12"/>
    </edge>
    <edge id=":s1o_9" function="internal">
        <lane id=":s1o_9_0" index="0" speed="3.65" length="1.44" shape="-4305.24,398.40 -4304.04,399.20"/>
    </edge>
    <edge id=":s1o_12" function="internal">
        <lane id=":s1o_12_0" index="0" speed="9.99" length="14.18" shape="-4302.37,399.12 -4302.19,399.17 -4299.42,401.48 -4296.94,405.32 -4294.75,410.70"/>
    </edge>
    <edge id=":s1o_13" function="internal">
        <lane id=":s1o_13_0" index="0" speed="3.65" length="3.23" shape="-4304.04,399.20 -4303.64,400.00 -4304.04,400.80 -4305.24,401.60"/>
    </edge>
    <edge id=":s1ol0a_0" function="internal">
        <lane id=":s1ol0a_0_0" index="0" speed="3.95" length="2.01" shape="-4251.52,249.49 -4251.29,249.02 -4250.96,248.67 -4250.53,248.47 -4250.00,248.40"/>
    </edge>
    <edge id=":s1ol0b_0" function="internal">
        <lane id=":s1ol0b_0_0" index="0" speed="3.95" length="2.01" shape="-3750.00,248.40 -3749.47,248.47 -3749.04,248.67 -3748.71,249.02 -3748.48,249.49"/>
    </edge>
    <edge id=":s1ol1a_0" function="internal">
        <lane id=":s1ol1a_0_0" index="0" speed="3.95" length="2.01" shape="-4249.21,547.31 -4248.98,547.78 -4248.65,548.13 -4248.22,548.33 -4247.69,548.40"/>
    </edge>
    <edge id=":s1ol1b_0" function="internal">
        <lane id=":s1ol1b_0_0" index="0" speed="3.95" length="2.01" shape="-3752.31,548.40 -3751.78,548.33 -3751.35,548.13 -3751.02,547.78 -3750.79,547.31"/>
    </edge>
    <edge id=":s2i_0" function="internal">
        <lane id=":s2i_0_0" index="0" speed="7.73" length="9.94" shape="4701.88,610.70 4700.70,608.12 4699.12,606.28 4697.14,605.17 4694.76,604.80"/>
    </edge>
    <edge id=":s2i_1" function="internal">
        <lane id=":s2i_1_0" index="0" speed="8.08" length="18.07" shape="4701.88,610.70 4700.82,605.32 4701.74,601.48 4704.63,599.17 4709.51,598.40"/>
    </edge>
    <edge id=":s2i_2" function="internal">
        <lane id=":s2i_2_0" index="0" speed="22.22" length="14.75" shape="4709.51,604.80 4694.76,604.80"/>
        <lane id=":s2i_2_1" index="1" speed="22.22" length="14.75" shape="4709.51,601.60 4694.76,601.60"/>
    </edge>
    <edge id=":s2i_4" function="internal">
        <lane id=":s2i_4_0" index="0" speed="3.65" length="1.44" shape="4709.51,601.60 4708.31,600.80"/>
    </edge>
    <edge id=":s2i_10" function="internal">
        <lane id=":s2i_10_0" index="0" speed="3.65" length="3.23" shape="4708.31,600.80 4707.91,600.00 4708.31,599.20 4709.51,598.40"/>
    </edge>
    <edge id=":s2i_5" function="internal">
        <lane id=":s2i_5_0" index="0" speed="5.92" length="9.10" shape="4705.25,589.30 4704.78,591.88 4705.33,593.72 4706.91,594.83 4709.51,595.20"/>
    </edge>
    <edge id=":s2i_6" function="internal">
        <lane id=":s2i_6_0" index="0" speed="9.99" length="17.14" shape="4705.25,589.30 4703.06,594.68 4700.58,598.52 4697.81,600.83 4694.76,601.60"/>
    </edge>
    <edge id=":s2i_7" function="internal">
        <lane id=":s2i_7_0" index="0" speed="22.22" length="14.75" shape="4694.76,595.20 4709.51,595.20"/>
        <lane id=":s2i_7_1" index="1" speed="22.22" length="14.75" shape="4694.76,598.40 4709.51,598.40"/>
    </edge>
    <edge id=":s2i_9" function="internal">
        <lane id=":s2i_9_0" index="0" speed="3.65" length="1.44" shape="4694.76,598.40 4695.96,599.20"/>
    </edge>
    <edge id=":s2i_11" function="internal">
        <lane id=":s2i_11_0" index="0" speed="3.65" length="3.23" shape="4695.96,599.20 4696.36,600.00 4695.96,600.80 4694.76,601.60"/>
    </edge>
    <edge id=":s2o_0" function="internal">
        <lane id=":s2o_0_0" index="0" speed="7.73" length="9.94" shape="5305.24,604.80 5302.86,605.17 5300.88,606.28 5299.30,608.12 5298.12,610.70"/>
    </edge>
    <edge id=":s2o_1" function="internal">
        <lane id=":s2o_1_0" index="0" speed="22.22" length="14.75" shape="5305.24,604.80 5290.49,604.80"/>
        <lane id=":s2o_1_1" index="1" speed="22.22" length="14.75" shape="5305.24,601.60 5290.49,601.60"/>
    </edge>
    <edge id=":s2o_3" function="internal">
        <lane id=":s2o_3_0" index="0" speed="9.99" length="2.96" shape="5305.24,601.60 5302.37,600.88"/>
    </edge>
    <edge id=":s2o_4" function="internal">
        <lane id=":s2o_4_0" index="0" speed="3.65" length="1.44" shape="5305.24,601.60 5304.04,600.80"/>
    </edge>
    <edge id=":s2o_10" function="internal">
        <lane id=":s2o_10_0" index="0" speed="9.99" length="14.18" shape="5302.37,600.88 5302.19,600.83 5299.42,598.52 5296.94,594.68 5294.75,589.30"/>
    </edge>
    <edge id=":s2o_11" function="internal">
        <lane id=":s2o_11_0" index="0" speed="3.65" length="3.23" shape="5304.04,600.80 5303.64,600.00 5304.04,599.20 5305.24,598.40"/>
    </edge>
    <edge id=":s2o_5" function="internal">
        <lane id=":s2o_5_0" index="0" speed="5.92" length="9.10" shape="5290.49,595.20 5293.09,594.83 5294.67,593.72 5295.22,591.88 5294.75,589.30"/>
    </edge>
    <edge id=":s2o_6" function="internal">
        <lane id=":s2o_6_0" index="0" speed="22.22" length="14.75" shape="5290.49,595.20 5305.24,595.20"/>
        <lane id=":s2o_6_1" index="1" speed="22.22" length="14.75" shape="5290.49,598.40 5305.24,598.40"/>
    </edge>
    <edge id=":s2o_8" function="internal">
        <lane id=":s2o_8_0" index="0" speed="8.08" length="4.56" shape="5290.49,598.40 5295.00,599.11"/>
    </edge>
    <edge id=":s2o_9" function="internal">
        <lane id=":s2o_9_0" index="0" speed="3.65" length="1.44" shape="5290.49,598.40 5291.69,599.20"/>
    </edge>
    <edge id=":s2o_12" function="internal">
        <lane id=":s2o_12_0" index="0" speed="8.08" length="13.51" shape="5295.00,599.11 5295.37,599.17 5298.26,601.48 5299.18,605.32 5298.12,610.70"/>
    </edge>
    <edge id=":s2o_13" function="internal">
        <lane id=":s2o_13_0" index="0" speed="3.65" length="3.23" shape="5291.69,599.20 5292.09,600.00 5291.69,600.80 5290.49,601.60"/>
    </edge>
    <edge id=":s2ol0a_0" function="internal">
        <lane id=":s2ol0a_0_0" index="0" speed="3.95" length="2.01" shape="5251.52,750.51 5251.29,750.98 5250.96,751.33 5250.53,751.53 5250.00,751.60"/>
    </edge>
    <edge id=":s2ol0b_0" function="internal">
        <lane id=":s2ol0b_0_0" index="0" speed="3.95" length="2.01" shape="4750.00,751.60 4749.47,751.53 4749.04,751.33 4748.71,750.98 4748.48,750.51"/>
    </edge>
    <edge id=":s2ol1a_0" function="internal">
        <lane id=":s2ol1a_0_0" index="0" speed="3.95" length="2.01" shape="5249.21,452.69 5248.98,452.22 5248.65,451.87 5248.22,451.67 5247.69,451.60"/>
    </edge>
    <edge id=":s2ol1b_0" function="internal">
        <lane id=":s2ol1b_0_0" index="0" speed="3.95" length="2.01" shape="4752.31,451.60 4751.78,451.67 4751.35,451.87 4751.02,452.22 4750.79,452.69"/>
    </edge>
    <edge id=":s3i_0" function="internal">
        <lane id=":s3i_0_0" index="0" speed="22.22" length="14.75" shape="595.20,4709.51 595.20,4694.76"/>
        <lane id=":s3i_0_1" index="1" speed="22.22" length="14.75" shape="598.40,4709.51 598.40,4694.76"/>
    </edge>
    <edge id=":s3i_2" function="internal">
        <lane id=":s3i_2_0" index="0" speed="3.65" length="1.44" shape="598.40,4709.51 599.20,4708.31"/>
    </edge>
    <edge id=":s3i_10" function="internal">
        <lane id=":s3i_10_0" index="0" speed="3.65" length="3.23" shape="599.20,4708.31 600.00,4707.91 600.80,4708.31 601.60,4709.51"/>
    </edge>
    <edge id=":s3i_3" function="internal">
        <lane id=":s3i_3_0" index="0" speed="5.92" length="9.10" shape="610.70,4705.25 608.12,4704.78 606.28,4705.33 605.17,4706.91 604.80,4709.51"/>
    </edge>
    <edge id=":s3i_4" function="internal">
        <lane id=":s3i_4_0" index="0" speed="9.99" length="17.14" shape="610.70,4705.25 605.32,4703.06 601.48,4700.58 599.17,4697.81 598.40,4694.76"/>
    </edge>
    <edge id=":s3i_5" function="internal">
        <lane id=":s3i_5_0" index="0" speed="22.22" length="14.75" shape="604.80,4694.76 604.80,4709.51"/>
        <lane id=":s3i_5_1" index="1" speed="22.22" length="14.75" shape="601.60,4694.76 601.60,4709.51"/>
    </edge>
    <edge id=":s3i_7" function="internal">
        <lane id=":s3i_7_0" index="0" speed="3.65" length="1.44" shape="601.60,4694.76 600.80,4695.96"/>
    </edge>
    <edge id=":s3i_11" function="internal">
        <lane id=":s3i_11_0" index="0" speed="3.65" length="3.23" shape="600.80,4695.96 600.00,4696.36 599.20,4695.96 598.40,4694.76"/>
    </edge>
    <edge id=":s3i_8" function="internal">
        <lane id=":s3i_8_0" index="0" speed="7.73" length="9.94" shape="589.30,4701.88 591.88,4700.70 593.72,4699.12 594.83,4697.14 595.20,4694.76"/>
    </edge>
    <edge id=":s3i_9" function="internal">
        <lane id=":s3i_9_0" index="0" speed="8.08" length="18.07" shape="589.30,4701.88 594.68,4700.82 598.52,4701.74 600.83,4704.63 601.60,4709.51"/>
    </edge>
    <edge id=":s3o_0" function="internal">
        <lane id=":s3o_0_0" index="0" speed="7.73" length="9.94" shape="595.20,5305.24 594.83,5302.86 593.72,5300.88 591.88,5299.30 589.30,5298.12"/>
    </edge>
    <edge id=":s3o_1" function="internal">
        <lane id=":s3o_1_0" index="0" speed="22.22" length="14.75" shape="595.20,5305.24 595.20,5290.49"/>
        <lane id=":s3o_1_1" index="1" speed="22.22" length="14.75" shape="598.40,5305.24 598.40,5290.49"/>
    </edge>
    <edge id=":s3o_3" function="internal">
        <lane id=":s3o_3_0" index="0" speed="9.99" length="2.96" shape="598.40,5305.24 599.12,5302.37"/>
    </edge>
    <edge id=":s3o_4" function="internal">
        <lane id=":s3o_4_0" index="0" speed="3.65" length="1.44" shape="598.40,5305.24 599.20,5304.04"/>
    </edge>
    <edge id=":s3o_10" function="internal">
        <lane id=":s3o_10_0" index="0" speed="9.99" length="14.18" shape="599.12,5302.37 599.17,5302.19 601.48,5299.42 605.32,5296.94 610.70,5294.75"/>
    </edge>
    <edge id=":s3o_11" function="internal">
        <lane id=":s3o_11_0" index="0" speed="3.65" length="3.23" shape="599.20,5304.04 600.00,5303.64 600.80,5304.04 601.60,5305.24"/>
    </edge>
    <edge id=":s3o_5" function="internal">
        <lane id=":s3o_5_0" index="0" speed="5.92" length="9.10" shape="604.80,5290.49 605.17,5293.09 606.28,5294.67 608.12,5295.22 610.70,5294.75"/>
    </edge>
    <edge id=":s3o_6" function="internal">
        <lane id=":s3o_6_0" index="0" speed="22.22" length="14.75" shape="604.80,5290.49 604.80,5305.24"/>
        <lane id=":s3o_6_1" index="1" speed="22.22" length="14.75" shape="601.60,5290.49 601.60,5305.24"/>
    </edge>
    <edge id=":s3o_8" function="internal">
        <lane id=":s3o_8_0" index="0" speed="8.08" length="4.56" shape="601.60,5290.49 600.89,5295.00"/>
    </edge>
    <edge id=":s3o_9" function="internal">
        <lane id=":s3o_9_0" index="0" speed="3.65" length="1.44" shape="601.60,5290.49 600.80,5291.69"/>
    </edge>
    <edge id=":s3o_12" function="internal">
        <lane id=":s3o_12_0" index="0" speed="8.08" length="13.51" shape="600.89,5295.00 600.83,5295.37 598.52,5298.26 594.68,5299.18 589.30,5298.12"/>
    </edge>
    <edge id=":s3o_13" function="internal">
        <lane id=":s3o_13_0" index="0" speed="3.65" length="3.23" shape="600.80,5291.69 600.00,5292.09 599.20,5291.69 598.40,5290.49"/>
    </edge>
    <edge id=":s3ol0a_0" function="internal">
        <lane id=":s3ol0a_0_0" index="0" speed="3.95" length="2.01" shape="449.49,5251.52 449.02,5251.29 448.67,5250.96 448.47,5250.53 448.40,5250.00"/>
    </edge>
    <edge id=":s3ol0b_0" function="internal">
        <lane id=":s3ol0b_0_0" index="0" speed="3.95" length="2.01" shape="448.40,4750.00 448.47,4749.47 448.67,4749.04 449.02,4748.71 449.49,4748.48"/>
    </edge>
    <edge id=":s3ol1a_0" function="internal">
        <lane id=":s3ol1a_0_0" index="0" speed="3.95" length="2.01" shape="747.31,5249.21 747.78,5248.98 748.13,5248.65 748.33,5248.22 748.40,5247.69"/>
    </edge>
    <edge id=":s3ol1b_0" function="internal">
        <lane id=":s3ol1b_0_0" index="0" speed="3.95" length="2.01" shape="748.40,4752.31 748.33,4751.78 748.13,4751.35 747.78,4751.02 747.31,4750.79"/>
    </edge>
    <edge id=":s4i_0" function="internal">
        <lane id=":s4i_0_0" index="0" speed="22.22" length="14.75" shape="395.20,-3694.76 395.20,-3709.51"/>
        <lane id=":s4i_0_1" index="1" speed="22.22" length="14.75" shape="398.40,-3694.76 398.40,-3709.51"/>
    </edge>
    <edge id=":s4i_2" function="internal">
        <lane id=":s4i_2_0" index="0" speed="3.65" length="1.44" shape="398.40,-3694.76 399.20,-3695.96"/>
    </edge>
    <edge id=":s4i_10" function="internal">
        <lane id=":s4i_10_0" index="0" speed="3.65" length="3.23" shape="399.20,-3695.96 400.00,-3696.36 400.80,-3695.96 401.60,-3694.76"/>
    </edge>
    <edge id=":s4i_3" function="internal">
        <lane id=":s4i_3_0" index="0" speed="7.73" length="9.94" shape="410.70,-3701.88 408.12,-3700.70 406.28,-3699.12 405.17,-3697.14 404.80,-3694.76"/>
    </edge>
    <edge id=":s4i_4" function="internal">
        <lane id=":s4i_4_0" index="0" speed="8.08" length="18.07" shape="410.70,-3701.88 405.32,-3700.82 401.48,-3701.74 399.17,-3704.63 398.40,-3709.51"/>
    </edge>
    <edge id=":s4i_5" function="internal">
        <lane id=":s4i_5_0" index="0" speed="22.22" length="14.75" shape="404.80,-3709.51 404.80,-3694.76"/>
        <lane id=":s4i_5_1" index="1" speed="22.22" length="14.75" shape="401.60,-3709.51 401.60,-3694.76"/>
    </edge>
    <edge id=":s4i_7" function="internal">
        <lane id=":s4i_7_0" index="0" speed="3.65" length="1.44" shape="401.60,-3709.51 400.80,-3708.31"/>
    </edge>
    <edge id=":s4i_11" function="internal">
        <lane id=":s4i_11_0" index="0" speed="3.65" length="3.23" shape="400.80,-3708.31 400.00,-3707.91 399.20,-3708.31 398.40,-3709.51"/>
    </edge>
    <edge id=":s4i_8" function="internal">
        <lane id=":s4i_8_0" index="0" speed="5.92" length="9.10" shape="389.30,-3705.25 391.88,-3704.78 393.72,-3705.33 394.83,-3706.91 395.20,-3709.51"/>
    </edge>
    <edge id=":s4i_9" function="internal">
        <lane id=":s4i_9_0" index="0" speed="9.99" length="17.14" shape="389.30,-3705.25 394.68,-3703.06 398.52,-3700.58 400.83,-3697.81 401.60,-3694.76"/>
    </edge>
    <edge id=":s4o_0" function="internal">
        <lane id=":s4o_0_0" index="0" speed="5.92" length="9.10" shape="395.20,-4290.49 394.83,-4293.09 393.72,-4294.67 391.88,-4295.22 389.30,-4294.75"/>
    </edge>
    <edge id=":s4o_1" function="internal">
        <lane id=":s4o_1_0" index="0" speed="22.22" length="14.75" shape="395.20,-4290.49 395.20,-4305.24"/>
        <lane id=":s4o_1_1" index="1" speed="22.22" length="14.75" shape="398.40,-4290.49 398.40,-4305.24"/>
    </edge>
    <edge id=":s4o_3" function="internal">
        <lane id=":s4o_3_0" index="0" speed="8.08" length="4.56" shape="398.40,-4290.49 399.11,-4295.00"/>
    </edge>
    <edge id=":s4o_4" function="internal">
        <lane id=":s4o_4_0" index="0" speed="3.65" length="1.44" shape="398.40,-4290.49 399.20,-4291.69"/>
    </edge>
    <edge id=":s4o_10" function="internal">
        <lane id=":s4o_10_0" index="0" speed="8.08" length="13.51" shape="399.11,-4295.00 399.17,-4295.37 401.48,-4298.26 405.32,-4299.18 410.70,-4298.12"/>
    </edge>
    <edge id=":s4o_11" function="internal">
        <lane id=":s4o_11_0" index="0" speed="3.65" length="3.23" shape="399.20,-4291.69 400.00,-4292.09 400.80,-4291.69 401.60,-4290.49"/>
    </edge>
    <edge id=":s4o_5" function="internal">
        <lane id=":s4o_5_0" index="0" speed="7.73" length="9.94" shape="404.80,-4305.24 405.17,-4302.86 406.28,-4300.88 408.12,-4299.30 410.70,-4298.12"/>
    </edge>
    <edge id=":s4o_6" function="internal">
        <lane id=":s4o_6_0" index="0" speed="22.22" length="14.75" shape="404.80,-4305.24 404.80,-4290.49"/>
        <lane id=":s4o_6_1" index="1" speed="22.22" length="14.75" shape="401.60,-4305.24 401.60,-4290.49"/>
    </edge>
    <edge id=":s4o_8" function="internal">
        <lane id=":s4o_8_0" index="0" speed="9.99" length="2.96" shape="401.60,-4305.24 400.88,-4302.37"/>
    </edge>
    <edge id=":s4o_9" function="internal">
        <lane id=":s4o_9_0" index="0" speed="3.65" length="1.44" shape="401.60,-4305.24 400.80,-4304.04"/>
    </edge>
    <edge id=":s4o_12" function="internal">
        <lane id=":s4o_12_0" index="0" speed="9.99" length="14.18" shape="400.88,-4302.37 400.83,-4302.19 398.52,-4299.42 394.68,-4296.94 389.30,-4294.75"/>
    </edge>
    <edge id=":s4o_13" function="internal">
        <lane id=":s4o_13_0" index="0" speed="3.65" length="3.23" shape="400.80,-4304.04 400.00,-4303.64 399.20,-4304.04 398.40,-4305.24"/>
    </edge>
    <edge id=":s4ol0a_0" function="internal">
        <lane id=":s4ol0a_0_0" index="0" speed="3.95" length="2.01" shape="550.51,-4251.52 550.98,-4251.29 551.33,-4250.96 551.53,-4250.53 551.60,-4250.00"/>
    </edge>
    <edge id=":s4ol0b_0" function="internal">
        <lane id=":s4ol0b_0_0" index="0" speed="3.95" length="2.01" shape="551.60,-3750.00 551.53,-3749.47 551.33,-3749.04 550.98,-3748.71 550.51,-3748.48"/>
    </edge>
    <edge id=":s4ol1a_0" function="internal">
        <lane id=":s4ol1a_0_0" index="0" speed="3.95" length="2.01" shape="252.69,-4249.21 252.22,-4248.98 251.87,-4248.65 251.67,-4248.22 251.60,-4247.69"/>
    </edge>
    <edge id=":s4ol1b_0" function="internal">
        <lane id=":s4ol1b_0_0" index="0" speed="3.95" length="2.01" shape="251.60,-3752.31 251.67,-3751.78 251.87,-3751.35 252.22,-3751.02 252.69,-3750.79"/>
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
    <edge id="cA1_rW1" from="cA1" to="rW1" priority="6" type="cbd">
        <lane id="cA1_rW1_0" index="0" speed="13.89" length="579.20" shape="-10.40,204.80 -589.60,204.80"/>
        <lane id="cA1_rW1_1" index="1" speed="13.89" length="579.20" shape="-10.40,201.60 -589.60,201.60"/>
    </edge>
    <edge id="cA2_cA1" from="cA2" to="cA1" priority="6" type="cbd">
        <lane id="cA2_cA1_0" index="0" speed="13.89" length="179.20" shape="-4.80,389.60 -4.80,210.40"/>
        <lane id="cA2_cA1_1" index="1" speed="13.89" length="179.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="cA2_cA3" from="cA2" to="cA3" priority="6" type="cbd">
        <lane id="cA2_cA3_0" index="0" speed="13.89" length="179.20" shape="4.80,410.40 4.80,589.60"/>
        <lane id="cA2_cA3_1" index="1" speed="13.89" length="179.20" shape="1.60,410.40 1.60,589.60"/>
    </edge>
    <edge id="cA2_cB2" from="cA2" to="cB2" priority="6" type="cbd">
        <lane id="cA2_cB2_0" index="0" speed="13.89" length="179.20" shape="10.40,395.20 189.60,395.20"/>
        <lane id="cA2_cB2_1" index="1" speed="13.89" length="179.20" shape="10.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="cA2_rW2" from="cA2" to="rW2" priority="6" type="cbd">
        <lane id="cA2_rW2_0" index="0" speed="13.89" length="579.20" shape="-10.40,404.80 -589.60,404.80"/>
        <lane id="cA2_rW2_1" index="1" speed="13.89" length="579.20" shape="-10.40,401.60 -589.60,401.60"/>
    </edge>
    <edge id="cA3_cA2" from="cA3" to="cA2" priority="6" type="cbd">
        <lane id="cA3_cA2_0" index="0" speed="13.89" length="179.20" shape="-4.80,589.60 -4.80,410.40"/>
        <lane id="cA3_cA2_1" index="1" speed="13.89" length="179.20" shape="-1.60,589.60 -1.60,410.40"/>
    </edge>
    <edge id="cA3_cA4" from="cA3" to="cA4" priority="6" type="cbd">
        <lane id="cA3_cA4_0" index="0" speed="13.89" length="179.20" shape="4.80,610.40 4.80,789.60"/>
        <lane id="cA3_cA4_1" index="1" speed="13.89" length="179.20" shape="1.60,610.40 1.60,789.60"/>
    </edge>
    <edge id="cA3_cB3" from="cA3" to="cB3" priority="6" type="cbd">
        <lane id="cA3_cB3_0" index="0" speed="13.89" length="179.20" shape="10.40,595.20 189.60,595.20"/>
        <lane id="cA3_cB3_1" index="1" speed="13.89" length="179.20" shape="10.40,598.40 189.60,598.40"/>
    </edge>
    <edge id="cA3_rW3" from="cA3" to="rW3" priority="6" type="cbd">
        <lane id="cA3_rW3_0" index="0" speed="13.89" length="579.20" shape="-10.40,604.80 -589.60,604.80"/>
        <lane id="cA3_rW3_1" index="1" speed="13.89" length="579.20" shape="-10.40,601.60 -589.60,601.60"/>
    </edge>
    <edge id="cA4_cA3" from="cA4" to="cA3" priority="6" type="cbd">
        <lane id="cA4_cA3_0" index="0" speed="13.89" length="179.20" shape="-4.80,789.60 -4.80,610.40"/>
        <lane id="cA4_cA3_1" index="1" speed="13.89" length="179.20" shape="-1.60,789.60 -1.60,610.40"/>
    </edge>
    <edge id="cA4_cA5" from="cA4" to="cA5" priority="6" type="cbd">
        <lane id="cA4_cA5_0" index="0" speed="13.89" length="183.20" shape="4.80,810.40 4.80,993.60"/>
        <lane id="cA4_cA5_1" index="1" speed="13.89" length="183.20" shape="1.60,810.40 1.60,993.60"/>
    </edge>
    <edge id="cA4_cB4" from="cA4" to="cB4" priority="6" type="cbd">
        <lane id="cA4_cB4_0" index="0" speed="13.89" length="179.20" shape="10.40,795.20 189.60,795.20"/>
        <lane id="cA4_cB4_1" index="1" speed="13.89" length="179.20" shape="10.40,798.40 189.60,798.40"/>
    </edge>
    <edge id="cA4_rW4" from="cA4" to="rW4" priority="6" type="cbd">
        <lane id="cA4_rW4_0" index="0" speed="13.89" length="579.20" shape="-10.40,804.80 -589.60,804.80"/>
        <lane id="cA4_rW4_1" index="1" speed="13.89" length="579.20" shape="-10.40,801.60 -589.60,801.60"/>
    </edge>
    <edge id="cA5_cA4" from="cA5" to="cA4" priority="6" type="cbd">
        <lane id="cA5_cA4_0" index="0" speed="13.89" length="183.20" shape="-4.80,993.60 -4.80,810.40"/>
        <lane id="cA5_cA4_1" index="1" speed="13.89" length="183.20" shape="-1.60,993.60 -1.60,810.40"/>
    </edge>
    <edge id="cA5_cB5" from="cA5" to="cB5" priority="6" type="cbd">
        <lane id="cA5_cB5_0" index="0" speed="13.89" length="183.20" shape="6.40,995.20 189.60,995.20"/>
        <lane id="cA5_cB5_1" index="1" speed="13.89" length="183.20" shape="6.40,998.40 189.60,998.40"/>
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
    <edge id="cB0_rS1" from="cB0" to="rS1" priority="6" type="cbd">
        <lane id="cB0_rS1_0" index="0" speed="13.89" length="579.20" shape="195.20,-10.40 195.20,-589.60"/>
        <lane id="cB0_rS1_1" index="1" speed="13.89" length="579.20" shape="198.40,-10.40 198.40,-589.60"/>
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
        <lane id="cB3_cA3_0" index="0" speed="13.89" length="179.20" shape="189.60,604.80 10.40,604.80"/>
        <lane id="cB3_cA3_1" index="1" speed="13.89" length="179.20" shape="189.60,601.60 10.40,601.60"/>
    </edge>
    <edge id="cB3_cB2" from="cB3" to="cB2" priority="6" type="cbd">
        <lane id="cB3_cB2_0" index="0" speed="13.89" length="179.20" shape="195.20,589.60 195.20,410.40"/>
        <lane id="cB3_cB2_1" index="1" speed="13.89" length="179.20" shape="198.40,589.60 198.40,410.40"/>
    </edge>
    <edge id="cB3_cB4" from="cB3" to="cB4" priority="6" type="cbd">
        <lane id="cB3_cB4_0" index="0" speed="13.89" length="179.20" shape="204.80,610.40 204.80,789.60"/>
        <lane id="cB3_cB4_1" index="1" speed="13.89" length="179.20" shape="201.60,610.40 201.60,789.60"/>
    </edge>
    <edge id="cB3_cC3" from="cB3" to="cC3" priority="6" type="cbd">
        <lane id="cB3_cC3_0" index="0" speed="13.89" length="179.20" shape="210.40,595.20 389.60,595.20"/>
        <lane id="cB3_cC3_1" index="1" speed="13.89" length="179.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="cB4_cA4" from="cB4" to="cA4" priority="6" type="cbd">
        <lane id="cB4_cA4_0" index="0" speed="13.89" length="179.20" shape="189.60,804.80 10.40,804.80"/>
        <lane id="cB4_cA4_1" index="1" speed="13.89" length="179.20" shape="189.60,801.60 10.40,801.60"/>
    </edge>
    <edge id="cB4_cB3" from="cB4" to="cB3" priority="6" type="cbd">
        <lane id="cB4_cB3_0" index="0" speed="13.89" length="179.20" shape="195.20,789.60 195.20,610.40"/>
        <lane id="cB4_cB3_1" index="1" speed="13.89" length="179.20" shape="198.40,789.60 198.40,610.40"/>
    </edge>
    <edge id="cB4_cB5" from="cB4" to="cB5" priority="6" type="cbd">
        <lane id="cB4_cB5_0" index="0" speed="13.89" length="179.20" shape="204.80,810.40 204.80,989.60"/>
        <lane id="cB4_cB5_1" index="1" speed="13.89" length="179.20" shape="201.60,810.40 201.60,989.60"/>
    </edge>
    <edge id="cB4_cC4" from="cB4" to="cC4" priority="6" type="cbd">
        <lane id="cB4_cC4_0" index="0" speed="13.89" length="179.20" shape="210.40,795.20 389.60,795.20"/>
        <lane id="cB4_cC4_1" index="1" speed="13.89" length="179.20" shape="210.40,798.40 389.60,798.40"/>
    </edge>
    <edge id="cB5_cA5" from="cB5" to="cA5" priority="6" type="cbd">
        <lane id="cB5_cA5_0" index="0" speed="13.89" length="183.20" shape="189.60,1004.80 6.40,1004.80"/>
        <lane id="cB5_cA5_1" index="1" speed="13.89" length="183.20" shape="189.60,1001.60 6.40,1001.60"/>
    </edge>
    <edge id="cB5_cB4" from="cB5" to="cB4" priority="6" type="cbd">
        <lane id="cB5_cB4_0" index="0" speed="13.89" length="179.20" shape="195.20,989.60 195.20,810.40"/>
        <lane id="cB5_cB4_1" index="1" speed="13.89" length="179.20" shape="198.40,989.60 198.40,810.40"/>
    </edge>
    <edge id="cB5_cC5" from="cB5" to="cC5" priority="6" type="cbd">
        <lane id="cB5_cC5_0" index="0" speed="13.89" length="179.20" shape="210.40,995.20 389.60,995.20"/>
        <lane id="cB5_cC5_1" index="1" speed="13.89" length="179.20" shape="210.40,998.40 389.60,998.40"/>
    </edge>
    <edge id="cB5_rN1" from="cB5" to="rN1" priority="6" type="cbd">
        <lane id="cB5_rN1_0" index="0" speed="13.89" length="579.20" shape="204.80,1010.40 204.80,1589.60"/>
        <lane id="cB5_rN1_1" index="1" speed="13.89" length="579.20" shape="201.60,1010.40 201.60,1589.60"/>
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
        <lane id="cC0_cD0_0" index="0" speed="13.89" length="179.20" shape="410.40,-4.80 589.60,-4.80"/>
        <lane id="cC0_cD0_1" index="1" speed="13.89" length="179.20" shape="410.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="cC0_rS2" from="cC0" to="rS2" priority="6" type="cbd">
        <lane id="cC0_rS2_0" index="0" speed="13.89" length="579.20" shape="395.20,-10.40 395.20,-589.60"/>
        <lane id="cC0_rS2_1" index="1" speed="13.89" length="579.20" shape="398.40,-10.40 398.40,-589.60"/>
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
    <edge id="cC3_cC4" from="cC3" to="cC4" priority="6" type="cbd">
        <lane id="cC3_cC4_0" index="0" speed="13.89" length="179.20" shape="404.80,610.40 404.80,789.60"/>
        <lane id="cC3_cC4_1" index="1" speed="13.89" length="179.20" shape="401.60,610.40 401.60,789.60"/>
    </edge>
    <edge id="cC3_cD3" from="cC3" to="cD3" priority="6" type="cbd">
        <lane id="cC3_cD3_0" index="0" speed="13.89" length="179.20" shape="410.40,595.20 589.60,595.20"/>
        <lane id="cC3_cD3_1" index="1" speed="13.89" length="179.20" shape="410.40,598.40 589.60,598.40"/>
    </edge>
    <edge id="cC4_cB4" from="cC4" to="cB4" priority="6" type="cbd">
        <lane id="cC4_cB4_0" index="0" speed="13.89" length="179.20" shape="389.60,804.80 210.40,804.80"/>
        <lane id="cC4_cB4_1" index="1" speed="13.89" length="179.20" shape="389.60,801.60 210.40,801.60"/>
    </edge>
    <edge id="cC4_cC3" from="cC4" to="cC3" priority="6" type="cbd">
        <lane id="cC4_cC3_0" index="0" speed="13.89" length="179.20" shape="395.20,789.60 395.20,610.40"/>
        <lane id="cC4_cC3_1" index="1" speed="13.89" length="179.20" shape="398.40,789.60 398.40,610.40"/>
    </edge>
    <edge id="cC4_cC5" from="cC4" to="cC5" priority="6" type="cbd">
        <lane id="cC4_cC5_0" index="0" speed="13.89" length="179.20" shape="404.80,810.40 404.80,989.60"/>
        <lane id="cC4_cC5_1" index="1" speed="13.89" length="179.20" shape="401.60,810.40 401.60,989.60"/>
    </edge>
    <edge id="cC4_cD4" from="cC4" to="cD4" priority="6" type="cbd">
        <lane id="cC4_cD4_0" index="0" speed="13.89" length="179.20" shape="410.40,795.20 589.60,795.20"/>
        <lane id="cC4_cD4_1" index="1" speed="13.89" length="179.20" shape="410.40,798.40 589.60,798.40"/>
    </edge>
    <edge id="cC5_cB5" from="cC5" to="cB5" priority="6" type="cbd">
        <lane id="cC5_cB5_0" index="0" speed="13.89" length="179.20" shape="389.60,1004.80 210.40,1004.80"/>
        <lane id="cC5_cB5_1" index="1" speed="13.89" length="179.20" shape="389.60,1001.60 210.40,1001.60"/>
    </edge>
    <edge id="cC5_cC4" from="cC5" to="cC4" priority="6" type="cbd">
        <lane id="cC5_cC4_0" index="0" speed="13.89" length="179.20" shape="395.20,989.60 395.20,810.40"/>
        <lane id="cC5_cC4_1" index="1" speed="13.89" length="179.20" shape="398.40,989.60 398.40,810.40"/>
    </edge>
    <edge id="cC5_cD5" from="cC5" to="cD5" priority="6" type="cbd">
        <lane id="cC5_cD5_0" index="0" speed="13.89" length="179.20" shape="410.40,995.20 589.60,995.20"/>
        <lane id="cC5_cD5_1" index="1" speed="13.89" length="179.20" shape="410.40,998.40 589.60,998.40"/>
    </edge>
    <edge id="cC5_rN2" from="cC5" to="rN2" priority="6" type="cbd">
        <lane id="cC5_rN2_0" index="0" speed="13.89" length="579.20" shape="404.80,1010.40 404.80,1589.60"/>
        <lane id="cC5_rN2_1" index="1" speed="13.89" length="579.20" shape="401.60,1010.40 401.60,1589.60"/>
    </edge>
    <edge id="cD0_cC0" from="cD0" to="cC0" priority="6" type="cbd">
        <lane id="cD0_cC0_0" index="0" speed="13.89" length="179.20" shape="589.60,4.80 410.40,4.80"/>
        <lane id="cD0_cC0_1" index="1" speed="13.89" length="179.20" shape="589.60,1.60 410.40,1.60"/>
    </edge>
    <edge id="cD0_cD1" from="cD0" to="cD1" priority="6" type="cbd">
        <lane id="cD0_cD1_0" index="0" speed="13.89" length="179.20" shape="604.80,10.40 604.80,189.60"/>
        <lane id="cD0_cD1_1" index="1" speed="13.89" length="179.20" shape="601.60,10.40 601.60,189.60"/>
    </edge>
    <edge id="cD0_cE0" from="cD0" to="cE0" priority="6" type="cbd">
        <lane id="cD0_cE0_0" index="0" speed="13.89" length="179.20" shape="610.40,-4.80 789.60,-4.80"/>
        <lane id="cD0_cE0_1" index="1" speed="13.89" length="179.20" shape="610.40,-1.60 789.60,-1.60"/>
    </edge>
    <edge id="cD0_rS3" from="cD0" to="rS3" priority="6" type="cbd">
        <lane id="cD0_rS3_0" index="0" speed="13.89" length="579.20" shape="595.20,-10.40 595.20,-589.60"/>
        <lane id="cD0_rS3_1" index="1" speed="13.89" length="579.20" shape="598.40,-10.40 598.40,-589.60"/>
    </edge>
    <edge id="cD1_cC1" from="cD1" to="cC1" priority="6" type="cbd">
        <lane id="cD1_cC1_0" index="0" speed="13.89" length="179.20" shape="589.60,204.80 410.40,204.80"/>
        <lane id="cD1_cC1_1" index="1" speed="13.89" length="179.20" shape="589.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="cD1_cD0" from="cD1" to="cD0" priority="6" type="cbd">
        <lane id="cD1_cD0_0" index="0" speed="13.89" length="179.20" shape="595.20,189.60 595.20,10.40"/>
        <lane id="cD1_cD0_1" index="1" speed="13.89" length="179.20" shape="598.40,189.60 598.40,10.40"/>
    </edge>
    <edge id="cD1_cD2" from="cD1" to="cD2" priority="6" type="cbd">
        <lane id="cD1_cD2_0" index="0" speed="13.89" length="179.20" shape="604.80,210.40 604.80,389.60"/>
        <lane id="cD1_cD2_1" index="1" speed="13.89" length="179.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="cD1_cE1" from="cD1" to="cE1" priority="6" type="cbd">
        <lane id="cD1_cE1_0" index="0" speed="13.89" length="179.20" shape="610.40,195.20 789.60,195.20"/>
        <lane id="cD1_cE1_1" index="1" speed="13.89" length="179.20" shape="610.40,198.40 789.60,198.40"/>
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
        <lane id="cD2_cD3_0" index="0" speed="13.89" length="179.20" shape="604.80,410.40 604.80,589.60"/>
        <lane id="cD2_cD3_1" index="1" speed="13.89" length="179.20" shape="601.60,410.40 601.60,589.60"/>
    </edge>
    <edge id="cD2_cE2" from="cD2" to="cE2" priority="6" type="cbd">
        <lane id="cD2_cE2_0" index="0" speed="13.89" length="179.20" shape="610.40,395.20 789.60,395.20"/>
        <lane id="cD2_cE2_1" index="1" speed="13.89" length="179.20" shape="610.40,398.40 789.60,398.40"/>
    </edge>
    <edge id="cD3_cC3" from="cD3" to="cC3" priority="6" type="cbd">
        <lane id="cD3_cC3_0" index="0" speed="13.89" length="179.20" shape="589.60,604.80 410.40,604.80"/>
        <lane id="cD3_cC3_1" index="1" speed="13.89" length="179.20" shape="589.60,601.60 410.40,601.60"/>
    </edge>
    <edge id="cD3_cD2" from="cD3" to="cD2" priority="6" type="cbd">
        <lane id="cD3_cD2_0" index="0" speed="13.89" length="179.20" shape="595.20,589.60 595.20,410.40"/>
        <lane id="cD3_cD2_1" index="1" speed="13.89" length="179.20" shape="598.40,589.60 598.40,410.40"/>
    </edge>
    <edge id="cD3_cD4" from="cD3" to="cD4" priority="6" type="cbd">
        <lane id="cD3_cD4_0" index="0" speed="13.89" length="179.20" shape="604.80,610.40 604.80,789.60"/>
        <lane id="cD3_cD4_1" index="1" speed="13.89" length="179.20" shape="601.60,610.40 601.60,789.60"/>
    </edge>
    <edge id="cD3_cE3" from="cD3" to="cE3" priority="6" type="cbd">
        <lane id="cD3_cE3_0" index="0" speed="13.89" length="179.20" shape="610.40,595.20 789.60,595.20"/>
        <lane id="cD3_cE3_1" index="1" speed="13.89" length="179.20" shape="610.40,598.40 789.60,598.40"/>
    </edge>
    <edge id="cD4_cC4" from="cD4" to="cC4" priority="6" type="cbd">
        <lane id="cD4_cC4_0" index="0" speed="13.89" length="179.20" shape="589.60,804.80 410.40,804.80"/>
        <lane id="cD4_cC4_1" index="1" speed="13.89" length="179.20" shape="589.60,801.60 410.40,801.60"/>
    </edge>
    <edge id="cD4_cD3" from="cD4" to="cD3" priority="6" type="cbd">
        <lane id="cD4_cD3_0" index="0" speed="13.89" length="179.20" shape="595.20,789.60 595.20,610.40"/>
        <lane id="cD4_cD3_1" index="1" speed="13.89" length="179.20" shape="598.40,789.60 598.40,610.40"/>
    </edge>
    <edge id="cD4_cD5" from="cD4" to="cD5" priority="6" type="cbd">
        <lane id="cD4_cD5_0" index="0" speed="13.89" length="179.20" shape="604.80,810.40 604.80,989.60"/>
        <lane id="cD4_cD5_1" index="1" speed="13.89" length="179.20" shape="601.60,810.40 601.60,989.60"/>
    </edge>
    <edge id="cD4_cE4" from="cD4" to="cE4" priority="6" type="cbd">
        <lane id="cD4_cE4_0" index="0" speed="13.89" length="179.20" shape="610.40,795.20 789.60,795.20"/>
        <lane id="cD4_cE4_1" index="1" speed="13.89" length="179.20" shape="610.40,798.40 789.60,798.40"/>
    </edge>
    <edge id="cD5_cC5" from="cD5" to="cC5" priority="6" type="cbd">
        <lane id="cD5_cC5_0" index="0" speed="13.89" length="179.20" shape="589.60,1004.80 410.40,1004.80"/>
        <lane id="cD5_cC5_1" index="1" speed="13.89" length="179.20" shape="589.60,1001.60 410.40,1001.60"/>
    </edge>
    <edge id="cD5_cD4" from="cD5" to="cD4" priority="6" type="cbd">
        <lane id="cD5_cD4_0" index="0" speed="13.89" length="179.20" shape="595.20,989.60 595.20,810.40"/>
        <lane id="cD5_cD4_1" index="1" speed="13.89" length="179.20" shape="598.40,989.60 598.40,810.40"/>
    </edge>
    <edge id="cD5_cE5" from="cD5" to="cE5" priority="6" type="cbd">
        <lane id="cD5_cE5_0" index="0" speed="13.89" length="179.20" shape="610.40,995.20 789.60,995.20"/>
        <lane id="cD5_cE5_1" index="1" speed="13.89" length="179.20" shape="610.40,998.40 789.60,998.40"/>
    </edge>
    <edge id="cD5_rN3" from="cD5" to="rN3" priority="6" type="cbd">
        <lane id="cD5_rN3_0" index="0" speed="13.89" length="579.20" shape="604.80,1010.40 604.80,1589.60"/>
        <lane id="cD5_rN3_1" index="1" speed="13.89" length="579.20" shape="601.60,1010.40 601.60,1589.60"/>
    </edge>
    <edge id="cE0_cD0" from="cE0" to="cD0" priority="6" type="cbd">
        <lane id="cE0_cD0_0" index="0" speed="13.89" length="179.20" shape="789.60,4.80 610.40,4.80"/>
        <lane id="cE0_cD0_1" index="1" speed="13.89" length="179.20" shape="789.60,1.60 610.40,1.60"/>
    </edge>
    <edge id="cE0_cE1" from="cE0" to="cE1" priority="6" type="cbd">
        <lane id="cE0_cE1_0" index="0" speed="13.89" length="179.20" shape="804.80,10.40 804.80,189.60"/>
        <lane id="cE0_cE1_1" index="1" speed="13.89" length="179.20" shape="801.60,10.40 801.60,189.60"/>
    </edge>
    <edge id="cE0_cF0" from="cE0" to="cF0" priority="6" type="cbd">
        <lane id="cE0_cF0_0" index="0" speed="13.89" length="183.20" shape="810.40,-4.80 993.60,-4.80"/>
        <lane id="cE0_cF0_1" index="1" speed="13.89" length="183.20" shape="810.40,-1.60 993.60,-1.60"/>
    </edge>
    <edge id="cE0_rS4" from="cE0" to="rS4" priority="6" type="cbd">
        <lane id="cE0_rS4_0" index="0" speed="13.89" length="579.20" shape="795.20,-10.40 795.20,-589.60"/>
        <lane id="cE0_rS4_1" index="1" speed="13.89" length="579.20" shape="798.40,-10.40 798.40,-589.60"/>
    </edge>
    <edge id="cE1_cD1" from="cE1" to="cD1" priority="6" type="cbd">
        <lane id="cE1_cD1_0" index="0" speed="13.89" length="179.20" shape="789.60,204.80 610.40,204.80"/>
        <lane id="cE1_cD1_1" index="1" speed="13.89" length="179.20" shape="789.60,201.60 610.40,201.60"/>
    </edge>
    <edge id="cE1_cE0" from="cE1" to="cE0" priority="6" type="cbd">
        <lane id="cE1_cE0_0" index="0" speed="13.89" length="179.20" shape="795.20,189.60 795.20,10.40"/>
        <lane id="cE1_cE0_1" index="1" speed="13.89" length="179.20" shape="798.40,189.60 798.40,10.40"/>
    </edge>
    <edge id="cE1_cE2" from="cE1" to="cE2" priority="6" type="cbd">
        <lane id="cE1_cE2_0" index="0" speed="13.89" length="179.20" shape="804.80,210.40 804.80,389.60"/>
        <lane id="cE1_cE2_1" index="1" speed="13.89" length="179.20" shape="801.60,210.40 801.60,389.60"/>
    </edge>
    <edge id="cE1_cF1" from="cE1" to="cF1" priority="6" type="cbd">
        <lane id="cE1_cF1_0" index="0" speed="13.89" length="179.20" shape="810.40,195.20 989.60,195.20"/>
        <lane id="cE1_cF1_1" index="1" speed="13.89" length="179.20" shape="810.40,198.40 989.60,198.40"/>
    </edge>
    <edge id="cE2_cD2" from="cE2" to="cD2" priority="6" type="cbd">
        <lane id="cE2_cD2_0" index="0" speed="13.89" length="179.20" shape="789.60,404.80 610.40,404.80"/>
        <lane id="cE2_cD2_1" index="1" speed="13.89" length="179.20" shape="789.60,401.60 610.40,401.60"/>
    </edge>
    <edge id="cE2_cE1" from="cE2" to="cE1" priority="6" type="cbd">
        <lane id="cE2_cE1_0" index="0" speed="13.89" length="179.20" shape="795.20,389.60 795.20,210.40"/>
        <lane id="cE2_cE1_1" index="1" speed="13.89" length="179.20" shape="798.40,389.60 798.40,210.40"/>
    </edge>
    <edge id="cE2_cE3" from="cE2" to="cE3" priority="6" type="cbd">
        <lane id="cE2_cE3_0" index="0" speed="13.89" length="179.20" shape="804.80,410.40 804.80,589.60"/>
        <lane id="cE2_cE3_1" index="1" speed="13.89" length="179.20" shape="801.60,410.40 801.60,589.60"/>
    </edge>
    <edge id="cE2_cF2" from="cE2" to="cF2" priority="6" type="cbd">
        <lane id="cE2_cF2_0" index="0" speed="13.89" length="179.20" shape="810.40,395.20 989.60,395.20"/>
        <lane id="cE2_cF2_1" index="1" speed="13.89" length="179.20" shape="810.40,398.40 989.60,398.40"/>
    </edge>
    <edge id="cE3_cD3" from="cE3" to="cD3" priority="6" type="cbd">
        <lane id="cE3_cD3_0" index="0" speed="13.89" length="179.20" shape="789.60,604.80 610.40,604.80"/>
        <lane id="cE3_cD3_1" index="1" speed="13.89" length="179.20" shape="789.60,601.60 610.40,601.60"/>
    </edge>
    <edge id="cE3_cE2" from="cE3" to="cE2" priority="6" type="cbd">
        <lane id="cE3_cE2_0" index="0" speed="13.89" length="179.20" shape="795.20,589.60 795.20,410.40"/>
        <lane id="cE3_cE2_1" index="1" speed="13.89" length="179.20" shape="798.40,589.60 798.40,410.40"/>
    </edge>
    <edge id="cE3_cE4" from="cE3" to="cE4" priority="6" type="cbd">
        <lane id="cE3_cE4_0" index="0" speed="13.89" length="179.20" shape="804.80,610.40 804.80,789.60"/>
        <lane id="cE3_cE4_1" index="1" speed="13.89" length="179.20" shape="801.60,610.40 801.60,789.60"/>
    </edge>
    <edge id="cE3_cF3" from="cE3" to="cF3" priority="6" type="cbd">
        <lane id="cE3_cF3_0" index="0" speed="13.89" length="179.20" shape="810.40,595.20 989.60,595.20"/>
        <lane id="cE3_cF3_1" index="1" speed="13.89" length="179.20" shape="810.40,598.40 989.60,598.40"/>
    </edge>
    <edge id="cE4_cD4" from="cE4" to="cD4" priority="6" type="cbd">
        <lane id="cE4_cD4_0" index="0" speed="13.89" length="179.20" shape="789.60,804.80 610.40,804.80"/>
        <lane id="cE4_cD4_1" index="1" speed="13.89" length="179.20" shape="789.60,801.60 610.40,801.60"/>
    </edge>
    <edge id="cE4_cE3" from="cE4" to="cE3" priority="6" type="cbd">
        <lane id="cE4_cE3_0" index="0" speed="13.89" length="179.20" shape="795.20,789.60 795.20,610.40"/>
        <lane id="cE4_cE3_1" index="1" speed="13.89" length="179.20" shape="798.40,789.60 798.40,610.40"/>
    </edge>
    <edge id="cE4_cE5" from="cE4" to="cE5" priority="6" type="cbd">
        <lane id="cE4_cE5_0" index="0" speed="13.89" length="179.20" shape="804.80,810.40 804.80,989.60"/>
        <lane id="cE4_cE5_1" index="1" speed="13.89" length="179.20" shape="801.60,810.40 801.60,989.60"/>
    </edge>
    <edge id="cE4_cF4" from="cE4" to="cF4" priority="6" type="cbd">
        <lane id="cE4_cF4_0" index="0" speed="13.89" length="179.20" shape="810.40,795.20 989.60,795.20"/>
        <lane id="cE4_cF4_1" index="1" speed="13.89" length="179.20" shape="810.40,798.40 989.60,798.40"/>
    </edge>
    <edge id="cE5_cD5" from="cE5" to="cD5" priority="6" type="cbd">
        <lane id="cE5_cD5_0" index="0" speed="13.89" length="179.20" shape="789.60,1004.80 610.40,1004.80"/>
        <lane id="cE5_cD5_1" index="1" speed="13.89" length="179.20" shape="789.60,1001.60 610.40,1001.60"/>
    </edge>
    <edge id="cE5_cE4" from="cE5" to="cE4" priority="6" type="cbd">
        <lane id="cE5_cE4_0" index="0" speed="13.89" length="179.20" shape="795.20,989.60 795.20,810.40"/>
        <lane id="cE5_cE4_1" index="1" speed="13.89" length="179.20" shape="798.40,989.60 798.40,810.40"/>
    </edge>
    <edge id="cE5_cF5" from="cE5" to="cF5" priority="6" type="cbd">
        <lane id="cE5_cF5_0" index="0" speed="13.89" length="183.20" shape="810.40,995.20 993.60,995.20"/>
        <lane id="cE5_cF5_1" index="1" speed="13.89" length="183.20" shape="810.40,998.40 993.60,998.40"/>
    </edge>
    <edge id="cE5_rN4" from="cE5" to="rN4" priority="6" type="cbd">
        <lane id="cE5_rN4_0" index="0" speed="13.89" length="579.20" shape="804.80,1010.40 804.80,1589.60"/>
        <lane id="cE5_rN4_1" index="1" speed="13.89" length="579.20" shape="801.60,1010.40 801.60,1589.60"/>
    </edge>
    <edge id="cF0_cE0" from="cF0" to="cE0" priority="6" type="cbd">
        <lane id="cF0_cE0_0" index="0" speed="13.89" length="183.20" shape="993.60,4.80 810.40,4.80"/>
        <lane id="cF0_cE0_1" index="1" speed="13.89" length="183.20" shape="993.60,1.60 810.40,1.60"/>
    </edge>
    <edge id="cF0_cF1" from="cF0" to="cF1" priority="6" type="cbd">
        <lane id="cF0_cF1_0" index="0" speed="13.89" length="183.20" shape="1004.80,6.40 1004.80,189.60"/>
        <lane id="cF0_cF1_1" index="1" speed="13.89" length="183.20" shape="1001.60,6.40 1001.60,189.60"/>
    </edge>
    <edge id="cF1_cE1" from="cF1" to="cE1" priority="6" type="cbd">
        <lane id="cF1_cE1_0" index="0" speed="13.89" length="179.20" shape="989.60,204.80 810.40,204.80"/>
        <lane id="cF1_cE1_1" index="1" speed="13.89" length="179.20" shape="989.60,201.60 810.40,201.60"/>
    </edge>
    <edge id="cF1_cF0" from="cF1" to="cF0" priority="6" type="cbd">
        <lane id="cF1_cF0_0" index="0" speed="13.89" length="183.20" shape="995.20,189.60 995.20,6.40"/>
        <lane id="cF1_cF0_1" index="1" speed="13.89" length="183.20" shape="998.40,189.60 998.40,6.40"/>
    </edge>
    <edge id="cF1_cF2" from="cF1" to="cF2" priority="6" type="cbd">
        <lane id="cF1_cF2_0" index="0" speed="13.89" length="179.20" shape="1004.80,210.40 1004.80,389.60"/>
        <lane id="cF1_cF2_1" index="1" speed="13.89" length="179.20" shape="1001.60,210.40 1001.60,389.60"/>
    </edge>
    <edge id="cF1_rE1" from="cF1" to="rE1" priority="6" type="cbd">
        <lane id="cF1_rE1_0" index="0" speed="13.89" length="579.20" shape="1010.40,195.20 1589.60,195.20"/>
        <lane id="cF1_rE1_1" index="1" speed="13.89" length="579.20" shape="1010.40,198.40 1589.60,198.40"/>
    </edge>
    <edge id="cF2_cE2" from="cF2" to="cE2" priority="6" type="cbd">
        <lane id="cF2_cE2_0" index="0" speed="13.89" length="179.20" shape="989.60,404.80 810.40,404.80"/>
        <lane id="cF2_cE2_1" index="1" speed="13.89" length="179.20" shape="989.60,401.60 810.40,401.60"/>
    </edge>
    <edge id="cF2_cF1" from="cF2" to="cF1" priority="6" type="cbd">
        <lane id="cF2_cF1_0" index="0" speed="13.89" length="179.20" shape="995.20,389.60 995.20,210.40"/>
        <lane id="cF2_cF1_1" index="1" speed="13.89" length="179.20" shape="998.40,389.60 998.40,210.40"/>
    </edge>
    <edge id="cF2_cF3" from="cF2" to="cF3" priority="6" type="cbd">
        <lane id="cF2_cF3_0" index="0" speed="13.89" length="179.20" shape="1004.80,410.40 1004.80,589.60"/>
        <lane id="cF2_cF3_1" index="1" speed="13.89" length="179.20" shape="1001.60,410.40 1001.60,589.60"/>
    </edge>
    <edge id="cF2_rE2" from="cF2" to="rE2" priority="6" type="cbd">
        <lane id="cF2_rE2_0" index="0" speed="13.89" length="579.20" shape="1010.40,395.20 1589.60,395.20"/>
        <lane id="cF2_rE2_1" index="1" speed="13.89" length="579.20" shape="1010.40,398.40 1589.60,398.40"/>
    </edge>
    <edge id="cF3_cE3" from="cF3" to="cE3" priority="6" type="cbd">
        <lane id="cF3_cE3_0" index="0" speed="13.89" length="179.20" shape="989.60,604.80 810.40,604.80"/>
        <lane id="cF3_cE3_1" index="1" speed="13.89" length="179.20" shape="989.60,601.60 810.40,601.60"/>
    </edge>
    <edge id="cF3_cF2" from="cF3" to="cF2" priority="6" type="cbd">
        <lane id="cF3_cF2_0" index="0" speed="13.89" length="179.20" shape="995.20,589.60 995.20,410.40"/>
        <lane id="cF3_cF2_1" index="1" speed="13.89" length="179.20" shape="998.40,589.60 998.40,410.40"/>
    </edge>
    <edge id="cF3_cF4" from="cF3" to="cF4" priority="6" type="cbd">
        <lane id="cF3_cF4_0" index="0" speed="13.89" length="179.20" shape="1004.80,610.40 1004.80,789.60"/>
        <lane id="cF3_cF4_1" index="1" speed="13.89" length="179.20" shape="1001.60,610.40 1001.60,789.60"/>
    </edge>
    <edge id="cF3_rE3" from="cF3" to="rE3" priority="6" type="cbd">
        <lane id="cF3_rE3_0" index="0" speed="13.89" length="579.20" shape="1010.40,595.20 1589.60,595.20"/>
        <lane id="cF3_rE3_1" index="1" speed="13.89" length="579.20" shape="1010.40,598.40 1589.60,598.40"/>
    </edge>
    <edge id="cF4_cE4" from="cF4" to="cE4" priority="6" type="cbd">
        <lane id="cF4_cE4_0" index="0" speed="13.89" length="179.20" shape="989.60,804.80 810.40,804.80"/>
        <lane id="cF4_cE4_1" index="1" speed="13.89" length="179.20" shape="989.60,801.60 810.40,801.60"/>
    </edge>
    <edge id="cF4_cF3" from="cF4" to="cF3" priority="6" type="cbd">
        <lane id="cF4_cF3_0" index="0" speed="13.89" length="179.20" shape="995.20,789.60 995.20,610.40"/>
        <lane id="cF4_cF3_1" index="1" speed="13.89" length="179.20" shape="998.40,789.60 998.40,610.40"/>
    </edge>
    <edge id="cF4_cF5" from="cF4" to="cF5" priority="6" type="cbd">
        <lane id="cF4_cF5_0" index="0" speed="13.89" length="183.20" shape="1004.80,810.40 1004.80,993.60"/>
        <lane id="cF4_cF5_1" index="1" speed="13.89" length="183.20" shape="1001.60,810.40 1001.60,993.60"/>
    </edge>
    <edge id="cF4_rE4" from="cF4" to="rE4" priority="6" type="cbd">
        <lane id="cF4_rE4_0" index="0" speed="13.89" length="579.20" shape="1010.40,795.20 1589.60,795.20"/>
        <lane id="cF4_rE4_1" index="1" speed="13.89" length="579.20" shape="1010.40,798.40 1589.60,798.40"/>
    </edge>
    <edge id="cF5_cE5" from="cF5" to="cE5" priority="6" type="cbd">
        <lane id="cF5_cE5_0" index="0" speed="13.89" length="183.20" shape="993.60,1004.80 810.40,1004.80"/>
        <lane id="cF5_cE5_1" index="1" speed="13.89" length="183.20" shape="993.60,1001.60 810.40,1001.60"/>
    </edge>
    <edge id="cF5_cF4" from="cF5" to="cF4" priority="6" type="cbd">
        <lane id="cF5_cF4_0" index="0" speed="13.89" length="183.20" shape="995.20,993.60 995.20,810.40"/>
        <lane id="cF5_cF4_1" index="1" speed="13.89" length="183.20" shape="998.40,993.60 998.40,810.40"/>
    </edge>
    <edge id="h1f_h1fa" from="h1f" to="h1fa" priority="3" type="residential">
        <lane id="h1f_h1fa_0" index="0" speed="13.89" length="188.80" shape="-6004.00,401.60 -6192.80,401.60"/>
    </edge>
    <edge id="h1f_s1o" from="h1f" to="s1o" priority="9" type="arterial">
        <lane id="h1f_s1o_0" index="0" speed="22.22" length="1690.76" shape="-5996.00,395.20 -4305.24,395.20"/>
        <lane id="h1f_s1o_1" index="1" speed="22.22" length="1690.76" shape="-5996.00,398.40 -4305.24,398.40"/>
    </edge>
    <edge id="h1fa_h1f" from="h1fa" to="h1f" priority="3" type="residential">
        <lane id="h1fa_h1f_0" index="0" speed="13.89" length="188.80" shape="-6192.80,398.40 -6004.00,398.40"/>
    </edge>
    <edge id="h1fa_h1fb" from="h1fa" to="h1fb" priority="3" type="residential">
        <lane id="h1fa_h1fb_0" index="0" speed="13.89" length="289.60" shape="-6201.60,392.80 -6201.60,103.20"/>
    </edge>
    <edge id="h1fa_h1fe" from="h1fa" to="h1fe" priority="3" type="residential">
        <lane id="h1fa_h1fe_0" index="0" speed="13.89" length="289.60" shape="-6207.20,401.60 -6496.80,401.60"/>
    </edge>
    <edge id="h1fb_h1fa" from="h1fb" to="h1fa" priority="3" type="residential">
        <lane id="h1fb_h1fa_0" index="0" speed="13.89" length="289.60" shape="-6198.40,103.20 -6198.40,392.80"/>
    </edge>
    <edge id="h1fb_h1fc" from="h1fb" to="h1fc" priority="3" type="residential">
        <lane id="h1fb_h1fc_0" index="0" speed="13.89" length="293.60" shape="-6203.20,101.60 -6496.80,101.60"/>
    </edge>
    <edge id="h1fc_h1fb" from="h1fc" to="h1fb" priority="3" type="residential">
        <lane id="h1fc_h1fb_0" index="0" speed="13.89" length="293.60" shape="-6496.80,98.40 -6203.20,98.40"/>
    </edge>
    <edge id="h1fc_h1fe" from="h1fc" to="h1fe" priority="3" type="residential">
        <lane id="h1fc_h1fe_0" index="0" speed="13.89" length="293.60" shape="-6498.40,103.20 -6498.40,396.80"/>
    </edge>
    <edge id="h1fe_h1fa" from="h1fe" to="h1fa" priority="3" type="residential">
        <lane id="h1fe_h1fa_0" index="0" speed="13.89" length="289.60" shape="-6496.80,398.40 -6207.20,398.40"/>
    </edge>
    <edge id="h1fe_h1fc" from="h1fe" to="h1fc" priority="3" type="residential">
        <lane id="h1fe_h1fc_0" index="0" speed="13.89" length="293.60" shape="-6501.60,396.80 -6501.60,103.20"/>
    </edge>
    <edge id="h1m_h1ma" from="h1m" to="h1ma" priority="3" type="residential">
        <lane id="h1m_h1ma_0" index="0" speed="13.89" length="182.40" shape="-2501.60,389.60 -2501.60,207.20"/>
    </edge>
    <edge id="h1m_rW2" from="h1m" to="rW2" priority="9" type="arterial">
        <lane id="h1m_rW2_0" index="0" speed="22.22" length="1882.40" shape="-2492.80,395.20 -610.40,395.20"/>
        <lane id="h1m_rW2_1" index="1" speed="22.22" length="1882.40" shape="-2492.80,398.40 -610.40,398.40"/>
    </edge>
    <edge id="h1m_s1i" from="h1m" to="s1i" priority="9" type="arterial">
        <lane id="h1m_s1i_0" index="0" speed="22.22" length="1187.56" shape="-2507.20,404.80 -3694.76,404.80"/>
        <lane id="h1m_s1i_1" index="1" speed="22.22" length="1187.56" shape="-2507.20,401.60 -3694.76,401.60"/>
    </edge>
    <edge id="h1ma_h1m" from="h1ma" to="h1m" priority="3" type="residential">
        <lane id="h1ma_h1m_0" index="0" speed="13.89" length="182.40" shape="-2498.40,207.20 -2498.40,389.60"/>
    </edge>
    <edge id="h1ma_h1mb" from="h1ma" to="h1mb" priority="3" type="residential">
        <lane id="h1ma_h1mb_0" index="0" speed="13.89" length="289.60" shape="-2492.80,198.40 -2203.20,198.40"/>
    </edge>
    <edge id="h1ma_h1me" from="h1ma" to="h1me" priority="3" type="residential">
        <lane id="h1ma_h1me_0" index="0" speed="13.89" length="289.60" shape="-2501.60,192.80 -2501.60,-96.80"/>
    </edge>
    <edge id="h1mb_h1ma" from="h1mb" to="h1ma" priority="3" type="residential">
        <lane id="h1mb_h1ma_0" index="0" speed="13.89" length="289.60" shape="-2203.20,201.60 -2492.80,201.60"/>
    </edge>
    <edge id="h1mb_h1mc" from="h1mb" to="h1mc" priority="3" type="residential">
        <lane id="h1mb_h1mc_0" index="0" speed="13.89" length="293.60" shape="-2201.60,196.80 -2201.60,-96.80"/>
    </edge>
    <edge id="h1mc_h1mb" from="h1mc" to="h1mb" priority="3" type="residential">
        <lane id="h1mc_h1mb_0" index="0" speed="13.89" length="293.60" shape="-2198.40,-96.80 -2198.40,196.80"/>
    </edge>
    <edge id="h1mc_h1me" from="h1mc" to="h1me" priority="3" type="residential">
        <lane id="h1mc_h1me_0" index="0" speed="13.89" length="293.60" shape="-2203.20,-98.40 -2496.80,-98.40"/>
    </edge>
    <edge id="h1me_h1ma" from="h1me" to="h1ma" priority="3" type="residential">
        <lane id="h1me_h1ma_0" index="0" speed="13.89" length="289.60" shape="-2498.40,-96.80 -2498.40,192.80"/>
    </edge>
    <edge id="h1me_h1mc" from="h1me" to="h1mc" priority="3" type="residential">
        <lane id="h1me_h1mc_0" index="0" speed="13.89" length="293.60" shape="-2496.80,-101.60 -2203.20,-101.60"/>
    </edge>
    <edge id="h2f_h2fa" from="h2f" to="h2fa" priority="3" type="residential">
        <lane id="h2f_h2fa_0" index="0" speed="13.89" length="188.80" shape="7004.00,598.40 7192.80,598.40"/>
    </edge>
    <edge id="h2f_s2o" from="h2f" to="s2o" priority="9" type="arterial">
        <lane id="h2f_s2o_0" index="0" speed="22.22" length="1690.76" shape="6996.00,604.80 5305.24,604.80"/>
        <lane id="h2f_s2o_1" index="1" speed="22.22" length="1690.76" shape="6996.00,601.60 5305.24,601.60"/>
    </edge>
    <edge id="h2fa_h2f" from="h2fa" to="h2f" priority="3" type="residential">
        <lane id="h2fa_h2f_0" index="0" speed="13.89" length="188.80" shape="7192.80,601.60 7004.00,601.60"/>
    </edge>
    <edge id="h2fa_h2fb" from="h2fa" to="h2fb" priority="3" type="residential">
        <lane id="h2fa_h2fb_0" index="0" speed="13.89" length="289.60" shape="7201.60,607.20 7201.60,896.80"/>
    </edge>
    <edge id="h2fa_h2fe" from="h2fa" to="h2fe" priority="3" type="residential">
        <lane id="h2fa_h2fe_0" index="0" speed="13.89" length="289.60" shape="7207.20,598.40 7496.80,598.40"/>
    </edge>
    <edge id="h2fb_h2fa" from="h2fb" to="h2fa" priority="3" type="residential">
        <lane id="h2fb_h2fa_0" index="0" speed="13.89" length="289.60" shape="7198.40,896.80 7198.40,607.20"/>
    </edge>
    <edge id="h2fb_h2fc" from="h2fb" to="h2fc" priority="3" type="residential">
        <lane id="h2fb_h2fc_0" index="0" speed="13.89" length="293.60" shape="7203.20,898.40 7496.80,898.40"/>
    </edge>
    <edge id="h2fc_h2fb" from="h2fc" to="h2fb" priority="3" type="residential">
        <lane id="h2fc_h2fb_0" index="0" speed="13.89" length="293.60" shape="7496.80,901.60 7203.20,901.60"/>
    </edge>
    <edge id="h2fc_h2fe" from="h2fc" to="h2fe" priority="3" type="residential">
        <lane id="h2fc_h2fe_0" index="0" speed="13.89" length="293.60" shape="7498.40,896.80 7498.40,603.20"/>
    </edge>
    <edge id="h2fe_h2fa" from="h2fe" to="h2fa" priority="3" type="residential">
        <lane id="h2fe_h2fa_0" index="0" speed="13.89" length="289.60" shape="7496.80,601.60 7207.20,601.60"/>
    </edge>
    <edge id="h2fe_h2fc" from="h2fe" to="h2fc" priority="3" type="residential">
        <lane id="h2fe_h2fc_0" index="0" speed="13.89" length="293.60" shape="7501.60,603.20 7501.60,896.80"/>
    </edge>
    <edge id="h2m_h2ma" from="h2m" to="h2ma" priority="3" type="residential">
        <lane id="h2m_h2ma_0" index="0" speed="13.89" length="182.40" shape="3501.60,610.40 3501.60,792.80"/>
    </edge>
    <edge id="h2m_rE3" from="h2m" to="rE3" priority="9" type="arterial">
        <lane id="h2m_rE3_0" index="0" speed="22.22" length="1882.40" shape="3492.80,604.80 1610.40,604.80"/>
        <lane id="h2m_rE3_1" index="1" speed="22.22" length="1882.40" shape="3492.80,601.60 1610.40,601.60"/>
    </edge>
    <edge id="h2m_s2i" from="h2m" to="s2i" priority="9" type="arterial">
        <lane id="h2m_s2i_0" index="0" speed="22.22" length="1187.56" shape="3507.20,595.20 4694.76,595.20"/>
        <lane id="h2m_s2i_1" index="1" speed="22.22" length="1187.56" shape="3507.20,598.40 4694.76,598.40"/>
    </edge>
    <edge id="h2ma_h2m" from="h2ma" to="h2m" priority="3" type="residential">
        <lane id="h2ma_h2m_0" index="0" speed="13.89" length="182.40" shape="3498.40,792.80 3498.40,610.40"/>
    </edge>
    <edge id="h2ma_h2mb" from="h2ma" to="h2mb" priority="3" type="residential">
        <lane id="h2ma_h2mb_0" index="0" speed="13.89" length="289.60" shape="3492.80,801.60 3203.20,801.60"/>
    </edge>
    <edge id="h2ma_h2me" from="h2ma" to="h2me" priority="3" type="residential">
        <lane id="h2ma_h2me_0" index="0" speed="13.89" length="289.60" shape="3501.60,807.20 3501.60,1096.80"/>
    </edge>
    <edge id="h2mb_h2ma" from="h2mb" to="h2ma" priority="3" type="residential">
        <lane id="h2mb_h2ma_0" index="0" speed="13.89" length="289.60" shape="3203.20,798.40 3492.80,798.40"/>
    </edge>
    <edge id="h2mb_h2mc" from="h2mb" to="h2mc" priority="3" type="residential">
        <lane id="h2mb_h2mc_0" index="0" speed="13.89" length="293.60" shape="3201.60,803.20 3201.60,1096.80"/>
    </edge>
    <edge id="h2mc_h2mb" from="h2mc" to="h2mb" priority="3" type="residential">
        <lane id="h2mc_h2mb_0" index="0" speed="13.89" length="293.60" shape="3198.40,1096.80 3198.40,803.20"/>
    </edge>
    <edge id="h2mc_h2me" from="h2mc" to="h2me" priority="3" type="residential">
        <lane id="h2mc_h2me_0" index="0" speed="13.89" length="293.60" shape="3203.20,1098.40 3496.80,1098.40"/>
    </edge>
    <edge id="h2me_h2ma" from="h2me" to="h2ma" priority="3" type="residential">
        <lane id="h2me_h2ma_0" index="0" speed="13.89" length="289.60" shape="3498.40,1096.80 3498.40,807.20"/>
    </edge>
    <edge id="h2me_h2mc" from="h2me" to="h2mc" priority="3" type="residential">
        <lane id="h2me_h2mc_0" index="0" speed="13.89" length="293.60" shape="3496.80,1101.60 3203.20,1101.60"/>
    </edge>
    <edge id="h3f_h3fa" from="h3f" to="h3fa" priority="3" type="residential">
        <lane id="h3f_h3fa_0" index="0" speed="13.89" length="188.80" shape="601.60,7004.00 601.60,7192.80"/>
    </edge>
    <edge id="h3f_s3o" from="h3f" to="s3o" priority="9" type="arterial">
        <lane id="h3f_s3o_0" index="0" speed="22.22" length="1690.76" shape="595.20,6996.00 595.20,5305.24"/>
        <lane id="h3f_s3o_1" index="1" speed="22.22" length="1690.76" shape="598.40,6996.00 598.40,5305.24"/>
    </edge>
    <edge id="h3fa_h3f" from="h3fa" to="h3f" priority="3" type="residential">
        <lane id="h3fa_h3f_0" index="0" speed="13.89" length="188.80" shape="598.40,7192.80 598.40,7004.00"/>
    </edge>
    <edge id="h3fa_h3fb" from="h3fa" to="h3fb" priority="3" type="residential">
        <lane id="h3fa_h3fb_0" index="0" speed="13.89" length="289.60" shape="592.80,7201.60 303.20,7201.60"/>
    </edge>
    <edge id="h3fa_h3fe" from="h3fa" to="h3fe" priority="3" type="residential">
        <lane id="h3fa_h3fe_0" index="0" speed="13.89" length="289.60" shape="601.60,7207.20 601.60,7496.80"/>
    </edge>
    <edge id="h3fb_h3fa" from="h3fb" to="h3fa" priority="3" type="residential">
        <lane id="h3fb_h3fa_0" index="0" speed="13.89" length="289.60" shape="303.20,7198.40 592.80,7198.40"/>
    </edge>
    <edge id="h3fb_h3fc" from="h3fb" to="h3fc" priority="3" type="residential">
        <lane id="h3fb_h3fc_0" index="0" speed="13.89" length="293.60" shape="301.60,7203.20 301.60,7496.80"/>
    </edge>
    <edge id="h3fc_h3fb" from="h3fc" to="h3fb" priority="3" type="residential">
        <lane id="h3fc_h3fb_0" index="0" speed="13.89" length="293.60" shape="298.40,7496.80 298.40,7203.20"/>
    </edge>
    <edge id="h3fc_h3fe" from="h3fc" to="h3fe" priority="3" type="residential">
        <lane id="h3fc_h3fe_0" index="0" speed="13.89" length="293.60" shape="303.20,7498.40 596.80,7498.40"/>
    </edge>
    <edge id="h3fe_h3fa" from="h3fe" to="h3fa" priority="3" type="residential">
        <lane id="h3fe_h3fa_0" index="0" speed="13.89" length="289.60" shape="598.40,7496.80 598.40,7207.20"/>
    </edge>
    <edge id="h3fe_h3fc" from="h3fe" to="h3fc" priority="3" type="residential">
        <lane id="h3fe_h3fc_0" index="0" speed="13.89" length="293.60" shape="596.80,7501.60 303.20,7501.60"/>
    </edge>
    <edge id="h3m_h3ma" from="h3m" to="h3ma" priority="3" type="residential">
        <lane id="h3m_h3ma_0" index="0" speed="13.89" length="182.40" shape="589.60,3501.60 407.20,3501.60"/>
    </edge>
    <edge id="h3m_rN3" from="h3m" to="rN3" priority="9" type="arterial">
        <lane id="h3m_rN3_0" index="0" speed="22.22" length="1882.40" shape="595.20,3492.80 595.20,1610.40"/>
        <lane id="h3m_rN3_1" index="1" speed="22.22" length="1882.40" shape="598.40,3492.80 598.40,1610.40"/>
    </edge>
    <edge id="h3m_s3i" from="h3m" to="s3i" priority="9" type="arterial">
        <lane id="h3m_s3i_0" index="0" speed="22.22" length="1187.56" shape="604.80,3507.20 604.80,4694.76"/>
        <lane id="h3m_s3i_1" index="1" speed="22.22" length="1187.56" shape="601.60,3507.20 601.60,4694.76"/>
    </edge>
    <edge id="h3ma_h3m" from="h3ma" to="h3m" priority="3" type="residential">
        <lane id="h3ma_h3m_0" index="0" speed="13.89" length="182.40" shape="407.20,3498.40 589.60,3498.40"/>
    </edge>
    <edge id="h3ma_h3mb" from="h3ma" to="h3mb" priority="3" type="residential">
        <lane id="h3ma_h3mb_0" index="0" speed="13.89" length="289.60" shape="398.40,3492.80 398.40,3203.20"/>
    </edge>
    <edge id="h3ma_h3me" from="h3ma" to="h3me" priority="3" type="residential">
        <lane id="h3ma_h3me_0" index="0" speed="13.89" length="289.60" shape="392.80,3501.60 103.20,3501.60"/>
    </edge>
    <edge id="h3mb_h3ma" from="h3mb" to="h3ma" priority="3" type="residential">
        <lane id="h3mb_h3ma_0" index="0" speed="13.89" length="289.60" shape="401.60,3203.20 401.60,3492.80"/>
    </edge>
    <edge id="h3mb_h3mc" from="h3mb" to="h3mc" priority="3" type="residential">
        <lane id="h3mb_h3mc_0" index="0" speed="13.89" length="293.60" shape="396.80,3201.60 103.20,3201.60"/>
    </edge>
    <edge id="h3mc_h3mb" from="h3mc" to="h3mb" priority="3" type="residential">
        <lane id="h3mc_h3mb_0" index="0" speed="13.89" length="293.60" shape="103.20,3198.40 396.80,3198.40"/>
    </edge>
    <edge id="h3mc_h3me" from="h3mc" to="h3me" priority="3" type="residential">
        <lane id="h3mc_h3me_0" index="0" speed="13.89" length="293.60" shape="101.60,3203.20 101.60,3496.80"/>
    </edge>
    <edge id="h3me_h3ma" from="h3me" to="h3ma" priority="3" type="residential">
        <lane id="h3me_h3ma_0" index="0" speed="13.89" length="289.60" shape="103.20,3498.40 392.80,3498.40"/>
    </edge>
    <edge id="h3me_h3mc" from="h3me" to="h3mc" priority="3" type="residential">
        <lane id="h3me_h3mc_0" index="0" speed="13.89" length="293.60" shape="98.40,3496.80 98.40,3203.20"/>
    </edge>
    <edge id="h4f_h4fa" from="h4f" to="h4fa" priority="3" type="residential">
        <lane id="h4f_h4fa_0" index="0" speed="13.89" length="188.80" shape="398.40,-6004.00 398.40,-6192.80"/>
    </edge>
    <edge id="h4f_s4o" from="h4f" to="s4o" priority="9" type="arterial">
        <lane id="h4f_s4o_0" index="0" speed="22.22" length="1690.76" shape="404.80,-5996.00 404.80,-4305.24"/>
        <lane id="h4f_s4o_1" index="1" speed="22.22" length="1690.76" shape="401.60,-5996.00 401.60,-4305.24"/>
    </edge>
    <edge id="h4fa_h4f" from="h4fa" to="h4f" priority="3" type="residential">
        <lane id="h4fa_h4f_0" index="0" speed="13.89" length="188.80" shape="401.60,-6192.80 401.60,-6004.00"/>
    </edge>
    <edge id="h4fa_h4fb" from="h4fa" to="h4fb" priority="3" type="residential">
        <lane id="h4fa_h4fb_0" index="0" speed="13.89" length="289.60" shape="407.20,-6201.60 696.80,-6201.60"/>
    </edge>
    <edge id="h4fa_h4fe" from="h4fa" to="h4fe" priority="3" type="residential">
        <lane id="h4fa_h4fe_0" index="0" speed="13.89" length="289.60" shape="398.40,-6207.20 398.40,-6496.80"/>
    </edge>
    <edge id="h4fb_h4fa" from="h4fb" to="h4fa" priority="3" type="residential">
        <lane id="h4fb_h4fa_0" index="0" speed="13.89" length="289.60" shape="696.80,-6198.40 407.20,-6198.40"/>
    </edge>
    <edge id="h4fb_h4fc" from="h4fb" to="h4fc" priority="3" type="residential">
        <lane id="h4fb_h4fc_0" index="0" speed="13.89" length="293.60" shape="698.40,-6203.20 698.40,-6496.80"/>
    </edge>
    <edge id="h4fc_h4fb" from="h4fc" to="h4fb" priority="3" type="residential">
        <lane id="h4fc_h4fb_0" index="0" speed="13.89" length="293.60" shape="701.60,-6496.80 701.60,-6203.20"/>
    </edge>
    <edge id="h4fc_h4fe" from="h4fc" to="h4fe" priority="3" type="residential">
        <lane id="h4fc_h4fe_0" index="0" speed="13.89" length="293.60" shape="696.80,-6498.40 403.20,-6498.40"/>
    </edge>
    <edge id="h4fe_h4fa" from="h4fe" to="h4fa" priority="3" type="residential">
        <lane id="h4fe_h4fa_0" index="0" speed="13.89" length="289.60" shape="401.60,-6496.80 401.60,-6207.20"/>
    </edge>
    <edge id="h4fe_h4fc" from="h4fe" to="h4fc" priority="3" type="residential">
        <lane id="h4fe_h4fc_0" index="0" speed="13.89" length="293.60" shape="403.20,-6501.60 696.80,-6501.60"/>
    </edge>
    <edge id="h4m_h4ma" from="h4m" to="h4ma" priority="3" type="residential">
        <lane id="h4m_h4ma_0" index="0" speed="13.89" length="182.40" shape="410.40,-2501.60 592.80,-2501.60"/>
    </edge>
    <edge id="h4m_rS2" from="h4m" to="rS2" priority="9" type="arterial">
        <lane id="h4m_rS2_0" index="0" speed="22.22" length="1882.40" shape="404.80,-2492.80 404.80,-610.40"/>
        <lane id="h4m_rS2_1" index="1" speed="22.22" length="1882.40" shape="401.60,-2492.80 401.60,-610.40"/>
    </edge>
    <edge id="h4m_s4i" from="h4m" to="s4i" priority="9" type="arterial">
        <lane id="h4m_s4i_0" index="0" speed="22.22" length="1187.56" shape="395.20,-2507.20 395.20,-3694.76"/>
        <lane id="h4m_s4i_1" index="1" speed="22.22" length="1187.56" shape="398.40,-2507.20 398.40,-3694.76"/>
    </edge>
    <edge id="h4ma_h4m" from="h4ma" to="h4m" priority="3" type="residential">
        <lane id="h4ma_h4m_0" index="0" speed="13.89" length="182.40" shape="592.80,-2498.40 410.40,-2498.40"/>
    </edge>
    <edge id="h4ma_h4mb" from="h4ma" to="h4mb" priority="3" type="residential">
        <lane id="h4ma_h4mb_0" index="0" speed="13.89" length="289.60" shape="601.60,-2492.80 601.60,-2203.20"/>
    </edge>
    <edge id="h4ma_h4me" from="h4ma" to="h4me" priority="3" type="residential">
        <lane id="h4ma_h4me_0" index="0" speed="13.89" length="289.60" shape="607.20,-2501.60 896.80,-2501.60"/>
    </edge>
    <edge id="h4mb_h4ma" from="h4mb" to="h4ma" priority="3" type="residential">
        <lane id="h4mb_h4ma_0" index="0" speed="13.89" length="289.60" shape="598.40,-2203.20 598.40,-2492.80"/>
    </edge>
    <edge id="h4mb_h4mc" from="h4mb" to="h4mc" priority="3" type="residential">
        <lane id="h4mb_h4mc_0" index="0" speed="13.89" length="293.60" shape="603.20,-2201.60 896.80,-2201.60"/>
    </edge>
    <edge id="h4mc_h4mb" from="h4mc" to="h4mb" priority="3" type="residential">
        <lane id="h4mc_h4mb_0" index="0" speed="13.89" length="293.60" shape="896.80,-2198.40 603.20,-2198.40"/>
    </edge>
    <edge id="h4mc_h4me" from="h4mc" to="h4me" priority="3" type="residential">
        <lane id="h4mc_h4me_0" index="0" speed="13.89" length="293.60" shape="898.40,-2203.20 898.40,-2496.80"/>
    </edge>
    <edge id="h4me_h4ma" from="h4me" to="h4ma" priority="3" type="residential">
        <lane id="h4me_h4ma_0" index="0" speed="13.89" length="289.60" shape="896.80,-2498.40 607.20,-2498.40"/>
    </edge>
    <edge id="h4me_h4mc" from="h4me" to="h4mc" priority="3" type="residential">
        <lane id="h4me_h4mc_0" index="0" speed="13.89" length="293.60" shape="901.60,-2496.80 901.60,-2203.20"/>
    </edge>
    <edge id="hdNE_hdNEa" from="hdNE" to="hdNEa" priority="3" type="residential">
        <lane id="hdNE_hdNEa_0" index="0" speed="13.89" length="188.80" shape="3103.96,3101.70 3237.46,3235.20"/>
    </edge>
    <edge id="hdNE_rNE" from="hdNE" to="rNE" priority="9" type="arterial">
        <lane id="hdNE_rNE_0" index="0" speed="22.22" length="2110.67" shape="3093.78,3100.57 1601.31,1608.10"/>
        <lane id="hdNE_rNE_1" index="1" speed="22.22" length="2110.67" shape="3096.04,3098.30 1603.57,1605.83"/>
    </edge>
    <edge id="hdNEa_hdNE" from="hdNEa" to="hdNE" priority="3" type="residential">
        <lane id="hdNEa_hdNE_0" index="0" speed="13.89" length="188.80" shape="3235.20,3237.46 3101.70,3103.96"/>
    </edge>
    <edge id="hdNEa_hdNEb" from="hdNEa" to="hdNEb" priority="3" type="residential">
        <lane id="hdNEa_hdNEb_0" index="0" speed="13.89" length="289.60" shape="3237.46,3247.64 3032.68,3452.42"/>
    </edge>
    <edge id="hdNEa_hdNEe" from="hdNEa" to="hdNEe" priority="3" type="residential">
        <lane id="hdNEa_hdNEe_0" index="0" speed="13.89" length="289.60" shape="3247.64,3245.38 3452.42,3450.16"/>
    </edge>
    <edge id="hdNEb_hdNEa" from="hdNEb" to="hdNEa" priority="3" type="residential">
        <lane id="hdNEb_hdNEa_0" index="0" speed="13.89" length="289.60" shape="3030.42,3450.16 3235.20,3245.38"/>
    </edge>
    <edge id="hdNEb_hdNEc" from="hdNEb" to="hdNEc" priority="3" type="residential">
        <lane id="hdNEb_hdNEc_0" index="0" speed="13.89" length="293.60" shape="3032.68,3454.68 3240.29,3662.29"/>
    </edge>
    <edge id="hdNEc_hdNEb" from="hdNEc" to="hdNEb" priority="3" type="residential">
        <lane id="hdNEc_hdNEb_0" index="0" speed="13.89" length="293.60" shape="3238.03,3664.55 3030.42,3456.94"/>
    </edge>
    <edge id="hdNEc_hdNEe" from="hdNEc" to="hdNEe" priority="3" type="residential">
        <lane id="hdNEc_hdNEe_0" index="0" speed="13.89" length="293.60" shape="3242.55,3662.29 3450.16,3454.68"/>
    </edge>
    <edge id="hdNEe_hdNEa" from="hdNEe" to="hdNEa" priority="3" type="residential">
        <lane id="hdNEe_hdNEa_0" index="0" speed="13.89" length="289.60" shape="3450.16,3452.42 3245.38,3247.64"/>
    </edge>
    <edge id="hdNEe_hdNEc" from="hdNEe" to="hdNEc" priority="3" type="residential">
        <lane id="hdNEe_hdNEc_0" index="0" speed="13.89" length="293.60" shape="3452.42,3456.94 3244.81,3664.55"/>
    </edge>
    <edge id="hdNW_hdNWa" from="hdNW" to="hdNWa" priority="3" type="residential">
        <lane id="hdNW_hdNWa_0" index="0" speed="13.89" length="188.80" shape="-2101.70,3103.96 -2235.20,3237.46"/>
    </edge>
    <edge id="hdNW_rNW" from="hdNW" to="rNW" priority="9" type="arterial">
        <lane id="hdNW_rNW_0" index="0" speed="22.22" length="2110.67" shape="-2100.57,3093.78 -608.10,1601.31"/>
        <lane id="hdNW_rNW_1" index="1" speed="22.22" length="2110.67" shape="-2098.30,3096.04 -605.83,1603.57"/>
    </edge>
    <edge id="hdNWa_hdNW" from="hdNWa" to="hdNW" priority="3" type="residential">
        <lane id="hdNWa_hdNW_0" index="0" speed="13.89" length="188.80" shape="-2237.46,3235.20 -2103.96,3101.70"/>
    </edge>
    <edge id="hdNWa_hdNWb" from="hdNWa" to="hdNWb" priority="3" type="residential">
        <lane id="hdNWa_hdNWb_0" index="0" speed="13.89" length="289.60" shape="-2247.64,3237.46 -2452.42,3032.68"/>
    </edge>
    <edge id="hdNWa_hdNWe" from="hdNWa" to="hdNWe" priority="3" type="residential">
        <lane id="hdNWa_hdNWe_0" index="0" speed="13.89" length="289.60" shape="-2245.38,3247.64 -2450.16,3452.42"/>
    </edge>
    <edge id="hdNWb_hdNWa" from="hdNWb" to="hdNWa" priority="3" type="residential">
        <lane id="hdNWb_hdNWa_0" index="0" speed="13.89" length="289.60" shape="-2450.16,3030.42 -2245.38,3235.20"/>
    </edge>
    <edge id="hdNWb_hdNWc" from="hdNWb" to="hdNWc" priority="3" type="residential">
        <lane id="hdNWb_hdNWc_0" index="0" speed="13.89" length="293.60" shape="-2454.68,3032.68 -2662.29,3240.29"/>
    </edge>
    <edge id="hdNWc_hdNWb" from="hdNWc" to="hdNWb" priority="3" type="residential">
        <lane id="hdNWc_hdNWb_0" index="0" speed="13.89" length="293.60" shape="-2664.55,3238.03 -2456.94,3030.42"/>
    </edge>
    <edge id="hdNWc_hdNWe" from="hdNWc" to="hdNWe" priority="3" type="residential">
        <lane id="hdNWc_hdNWe_0" index="0" speed="13.89" length="293.60" shape="-2662.29,3242.55 -2454.68,3450.16"/>
    </edge>
    <edge id="hdNWe_hdNWa" from="hdNWe" to="hdNWa" priority="3" type="residential">
        <lane id="hdNWe_hdNWa_0" index="0" speed="13.89" length="289.60" shape="-2452.42,3450.16 -2247.64,3245.38"/>
    </edge>
    <edge id="hdNWe_hdNWc" from="hdNWe" to="hdNWc" priority="3" type="residential">
        <lane id="hdNWe_hdNWc_0" index="0" speed="13.89" length="293.60" shape="-2456.94,3452.42 -2664.55,3244.81"/>
    </edge>
    <edge id="hdSE_hdSEa" from="hdSE" to="hdSEa" priority="3" type="residential">
        <lane id="hdSE_hdSEa_0" index="0" speed="13.89" length="188.80" shape="3101.70,-2103.96 3235.20,-2237.46"/>
    </edge>
    <edge id="hdSE_rSE" from="hdSE" to="rSE" priority="9" type="arterial">
        <lane id="hdSE_rSE_0" index="0" speed="22.22" length="2110.67" shape="3100.57,-2093.78 1608.10,-601.31"/>
        <lane id="hdSE_rSE_1" index="1" speed="22.22" length="2110.67" shape="3098.30,-2096.04 1605.83,-603.57"/>
    </edge>
    <edge id="hdSEa_hdSE" from="hdSEa" to="hdSE" priority="3" type="residential">
        <lane id="hdSEa_hdSE_0" index="0" speed="13.89" length="188.80" shape="3237.46,-2235.20 3103.96,-2101.70"/>
    </edge>
    <edge id="hdSEa_hdSEb" from="hdSEa" to="hdSEb" priority="3" type="residential">
        <lane id="hdSEa_hdSEb_0" index="0" speed="13.89" length="289.60" shape="3247.64,-2237.46 3452.42,-2032.68"/>
    </edge>
    <edge id="hdSEa_hdSEe" from="hdSEa" to="hdSEe" priority="3" type="residential">
        <lane id="hdSEa_hdSEe_0" index="0" speed="13.89" length="289.60" shape="3245.38,-2247.64 3450.16,-2452.42"/>
    </edge>
    <edge id="hdSEb_hdSEa" from="hdSEb" to="hdSEa" priority="3" type="residential">
        <lane id="hdSEb_hdSEa_0" index="0" speed="13.89" length="289.60" shape="3450.16,-2030.42 3245.38,-2235.20"/>
    </edge>
    <edge id="hdSEb_hdSEc" from="hdSEb" to="hdSEc" priority="3" type="residential">
        <lane id="hdSEb_hdSEc_0" index="0" speed="13.89" length="293.60" shape="3454.68,-2032.68 3662.29,-2240.29"/>
    </edge>
    <edge id="hdSEc_hdSEb" from="hdSEc" to="hdSEb" priority="3" type="residential">
        <lane id="hdSEc_hdSEb_0" index="0" speed="13.89" length="293.60" shape="3664.55,-2238.03 3456.94,-2030.42"/>
    </edge>
    <edge id="hdSEc_hdSEe" from="hdSEc" to="hdSEe" priority="3" type="residential">
        <lane id="hdSEc_hdSEe_0" index="0" speed="13.89" length="293.60" shape="3662.29,-2242.55 3454.68,-2450.16"/>
    </edge>
    <edge id="hdSEe_hdSEa" from="hdSEe" to="hdSEa" priority="3" type="residential">
        <lane id="hdSEe_hdSEa_0" index="0" speed="13.89" length="289.60" shape="3452.42,-2450.16 3247.64,-2245.38"/>
    </edge>
    <edge id="hdSEe_hdSEc" from="hdSEe" to="hdSEc" priority="3" type="residential">
        <lane id="hdSEe_hdSEc_0" index="0" speed="13.89" length="293.60" shape="3456.94,-2452.42 3664.55,-2244.81"/>
    </edge>
    <edge id="hdSW_hdSWa" from="hdSW" to="hdSWa" priority="3" type="residential">
        <lane id="hdSW_hdSWa_0" index="0" speed="13.89" length="188.80" shape="-2103.96,-2101.70 -2237.46,-2235.20"/>
    </edge>
    <edge id="hdSW_rSW" from="hdSW" to="rSW" priority="9" type="arterial">
        <lane id="hdSW_rSW_0" index="0" speed="22.22" length="2110.67" shape="-2093.78,-2100.57 -601.31,-608.10"/>
        <lane id="hdSW_rSW_1" index="1" speed="22.22" length="2110.67" shape="-2096.04,-2098.30 -603.57,-605.83"/>
    </edge>
    <edge id="hdSWa_hdSW" from="hdSWa" to="hdSW" priority="3" type="residential">
        <lane id="hdSWa_hdSW_0" index="0" speed="13.89" length="188.80" shape="-2235.20,-2237.46 -2101.70,-2103.96"/>
    </edge>
    <edge id="hdSWa_hdSWb" from="hdSWa" to="hdSWb" priority="3" type="residential">
        <lane id="hdSWa_hdSWb_0" index="0" speed="13.89" length="289.60" shape="-2237.46,-2247.64 -2032.68,-2452.42"/>
    </edge>
    <edge id="hdSWa_hdSWe" from="hdSWa" to="hdSWe" priority="3" type="residential">
        <lane id="hdSWa_hdSWe_0" index="0" speed="13.89" length="289.60" shape="-2247.64,-2245.38 -2452.42,-2450.16"/>
    </edge>
    <edge id="hdSWb_hdSWa" from="hdSWb" to="hdSWa" priority="3" type="residential">
        <lane id="hdSWb_hdSWa_0" index="0" speed="13.89" length="289.60" shape="-2030.42,-2450.16 -2235.20,-2245.38"/>
    </edge>
    <edge id="hdSWb_hdSWc" from="hdSWb" to="hdSWc" priority="3" type="residential">
        <lane id="hdSWb_hdSWc_0" index="0" speed="13.89" length="293.60" shape="-2032.68,-2454.68 -2240.29,-2662.29"/>
    </edge>
    <edge id="hdSWc_hdSWb" from="hdSWc" to="hdSWb" priority="3" type="residential">
        <lane id="hdSWc_hdSWb_0" index="0" speed="13.89" length="293.60" shape="-2238.03,-2664.55 -2030.42,-2456.94"/>
    </edge>
    <edge id="hdSWc_hdSWe" from="hdSWc" to="hdSWe" priority="3" type="residential">
        <lane id="hdSWc_hdSWe_0" index="0" speed="13.89" length="293.60" shape="-2242.55,-2662.29 -2450.16,-2454.68"/>
    </edge>
    <edge id="hdSWe_hdSWa" from="hdSWe" to="hdSWa" priority="3" type="residential">
        <lane id="hdSWe_hdSWa_0" index="0" speed="13.89" length="289.60" shape="-2450.16,-2452.42 -2245.38,-2247.64"/>
    </edge>
    <edge id="hdSWe_hdSWc" from="hdSWe" to="hdSWc" priority="3" type="residential">
        <lane id="hdSWe_hdSWc_0" index="0" speed="13.89" length="293.60" shape="-2452.42,-2456.94 -2244.81,-2664.55"/>
    </edge>
    <edge id="rE1_cF1" from="rE1" to="cF1" priority="6" type="cbd">
        <lane id="rE1_cF1_0" index="0" speed="13.89" length="579.20" shape="1589.60,204.80 1010.40,204.80"/>
        <lane id="rE1_cF1_1" index="1" speed="13.89" length="579.20" shape="1589.60,201.60 1010.40,201.60"/>
    </edge>
    <edge id="rE1_rE2" from="rE1" to="rE2" priority="8" type="ring">
        <lane id="rE1_rE2_0" index="0" speed="16.67" length="179.20" shape="1604.80,210.40 1604.80,389.60"/>
        <lane id="rE1_rE2_1" index="1" speed="16.67" length="179.20" shape="1601.60,210.40 1601.60,389.60"/>
    </edge>
    <edge id="rE1_rSE" from="rE1" to="rSE" priority="8" type="ring">
        <lane id="rE1_rSE_0" index="0" speed="16.67" length="779.20" shape="1595.20,189.60 1595.20,-589.60"/>
        <lane id="rE1_rSE_1" index="1" speed="16.67" length="779.20" shape="1598.40,189.60 1598.40,-589.60"/>
    </edge>
    <edge id="rE2_cF2" from="rE2" to="cF2" priority="6" type="cbd">
        <lane id="rE2_cF2_0" index="0" speed="13.89" length="579.20" shape="1589.60,404.80 1010.40,404.80"/>
        <lane id="rE2_cF2_1" index="1" speed="13.89" length="579.20" shape="1589.60,401.60 1010.40,401.60"/>
    </edge>
    <edge id="rE2_rE1" from="rE2" to="rE1" priority="8" type="ring">
        <lane id="rE2_rE1_0" index="0" speed="16.67" length="179.20" shape="1595.20,389.60 1595.20,210.40"/>
        <lane id="rE2_rE1_1" index="1" speed="16.67" length="179.20" shape="1598.40,389.60 1598.40,210.40"/>
    </edge>
    <edge id="rE2_rE3" from="rE2" to="rE3" priority="8" type="ring">
        <lane id="rE2_rE3_0" index="0" speed="16.67" length="179.20" shape="1604.80,410.40 1604.80,589.60"/>
        <lane id="rE2_rE3_1" index="1" speed="16.67" length="179.20" shape="1601.60,410.40 1601.60,589.60"/>
    </edge>
    <edge id="rE3_cF3" from="rE3" to="cF3" priority="6" type="cbd">
        <lane id="rE3_cF3_0" index="0" speed="13.89" length="579.20" shape="1589.60,604.80 1010.40,604.80"/>
        <lane id="rE3_cF3_1" index="1" speed="13.89" length="579.20" shape="1589.60,601.60 1010.40,601.60"/>
    </edge>
    <edge id="rE3_h2m" from="rE3" to="h2m" priority="9" type="arterial">
        <lane id="rE3_h2m_0" index="0" speed="22.22" length="1882.40" shape="1610.40,595.20 3492.80,595.20"/>
        <lane id="rE3_h2m_1" index="1" speed="22.22" length="1882.40" shape="1610.40,598.40 3492.80,598.40"/>
    </edge>
    <edge id="rE3_rE2" from="rE3" to="rE2" priority="8" type="ring">
        <lane id="rE3_rE2_0" index="0" speed="16.67" length="179.20" shape="1595.20,589.60 1595.20,410.40"/>
        <lane id="rE3_rE2_1" index="1" speed="16.67" length="179.20" shape="1598.40,589.60 1598.40,410.40"/>
    </edge>
    <edge id="rE3_rE4" from="rE3" to="rE4" priority="8" type="ring">
        <lane id="rE3_rE4_0" index="0" speed="16.67" length="179.20" shape="1604.80,610.40 1604.80,789.60"/>
        <lane id="rE3_rE4_1" index="1" speed="16.67" length="179.20" shape="1601.60,610.40 1601.60,789.60"/>
    </edge>
    <edge id="rE4_cF4" from="rE4" to="cF4" priority="6" type="cbd">
        <lane id="rE4_cF4_0" index="0" speed="13.89" length="579.20" shape="1589.60,804.80 1010.40,804.80"/>
        <lane id="rE4_cF4_1" index="1" speed="13.89" length="579.20" shape="1589.60,801.60 1010.40,801.60"/>
    </edge>
    <edge id="rE4_rE3" from="rE4" to="rE3" priority="8" type="ring">
        <lane id="rE4_rE3_0" index="0" speed="16.67" length="179.20" shape="1595.20,789.60 1595.20,610.40"/>
        <lane id="rE4_rE3_1" index="1" speed="16.67" length="179.20" shape="1598.40,789.60 1598.40,610.40"/>
    </edge>
    <edge id="rE4_rNE" from="rE4" to="rNE" priority="8" type="ring">
        <lane id="rE4_rNE_0" index="0" speed="16.67" length="779.20" shape="1604.80,810.40 1604.80,1589.60"/>
        <lane id="rE4_rNE_1" index="1" speed="16.67" length="779.20" shape="1601.60,810.40 1601.60,1589.60"/>
    </edge>
    <edge id="rN1_cB5" from="rN1" to="cB5" priority="6" type="cbd">
        <lane id="rN1_cB5_0" index="0" speed="13.89" length="579.20" shape="195.20,1589.60 195.20,1010.40"/>
        <lane id="rN1_cB5_1" index="1" speed="13.89" length="579.20" shape="198.40,1589.60 198.40,1010.40"/>
    </edge>
    <edge id="rN1_rN2" from="rN1" to="rN2" priority="8" type="ring">
        <lane id="rN1_rN2_0" index="0" speed="16.67" length="179.20" shape="210.40,1595.20 389.60,1595.20"/>
        <lane id="rN1_rN2_1" index="1" speed="16.67" length="179.20" shape="210.40,1598.40 389.60,1598.40"/>
    </edge>
    <edge id="rN1_rNW" from="rN1" to="rNW" priority="8" type="ring">
        <lane id="rN1_rNW_0" index="0" speed="16.67" length="779.20" shape="189.60,1604.80 -589.60,1604.80"/>
        <lane id="rN1_rNW_1" index="1" speed="16.67" length="779.20" shape="189.60,1601.60 -589.60,1601.60"/>
    </edge>
    <edge id="rN2_cC5" from="rN2" to="cC5" priority="6" type="cbd">
        <lane id="rN2_cC5_0" index="0" speed="13.89" length="579.20" shape="395.20,1589.60 395.20,1010.40"/>
        <lane id="rN2_cC5_1" index="1" speed="13.89" length="579.20" shape="398.40,1589.60 398.40,1010.40"/>
    </edge>
    <edge id="rN2_rN1" from="rN2" to="rN1" priority="8" type="ring">
        <lane id="rN2_rN1_0" index="0" speed="16.67" length="179.20" shape="389.60,1604.80 210.40,1604.80"/>
        <lane id="rN2_rN1_1" index="1" speed="16.67" length="179.20" shape="389.60,1601.60 210.40,1601.60"/>
    </edge>
    <edge id="rN2_rN3" from="rN2" to="rN3" priority="8" type="ring">
        <lane id="rN2_rN3_0" index="0" speed="16.67" length="179.20" shape="410.40,1595.20 589.60,1595.20"/>
        <lane id="rN2_rN3_1" index="1" speed="16.67" length="179.20" shape="410.40,1598.40 589.60,1598.40"/>
    </edge>
    <edge id="rN3_cD5" from="rN3" to="cD5" priority="6" type="cbd">
        <lane id="rN3_cD5_0" index="0" speed="13.89" length="579.20" shape="595.20,1589.60 595.20,1010.40"/>
        <lane id="rN3_cD5_1" index="1" speed="13.89" length="579.20" shape="598.40,1589.60 598.40,1010.40"/>
    </edge>
    <edge id="rN3_h3m" from="rN3" to="h3m" priority="9" type="arterial">
        <lane id="rN3_h3m_0" index="0" speed="22.22" length="1882.40" shape="604.80,1610.40 604.80,3492.80"/>
        <lane id="rN3_h3m_1" index="1" speed="22.22" length="1882.40" shape="601.60,1610.40 601.60,3492.80"/>
    </edge>
    <edge id="rN3_rN2" from="rN3" to="rN2" priority="8" type="ring">
        <lane id="rN3_rN2_0" index="0" speed="16.67" length="179.20" shape="589.60,1604.80 410.40,1604.80"/>
        <lane id="rN3_rN2_1" index="1" speed="16.67" length="179.20" shape="589.60,1601.60 410.40,1601.60"/>
    </edge>
    <edge id="rN3_rN4" from="rN3" to="rN4" priority="8" type="ring">
        <lane id="rN3_rN4_0" index="0" speed="16.67" length="179.20" shape="610.40,1595.20 789.60,1595.20"/>
        <lane id="rN3_rN4_1" index="1" speed="16.67" length="179.20" shape="610.40,1598.40 789.60,1598.40"/>
    </edge>
    <edge id="rN4_cE5" from="rN4" to="cE5" priority="6" type="cbd">
        <lane id="rN4_cE5_0" index="0" speed="13.89" length="579.20" shape="795.20,1589.60 795.20,1010.40"/>
        <lane id="rN4_cE5_1" index="1" speed="13.89" length="579.20" shape="798.40,1589.60 798.40,1010.40"/>
    </edge>
    <edge id="rN4_rN3" from="rN4" to="rN3" priority="8" type="ring">
        <lane id="rN4_rN3_0" index="0" speed="16.67" length="179.20" shape="789.60,1604.80 610.40,1604.80"/>
        <lane id="rN4_rN3_1" index="1" speed="16.67" length="179.20" shape="789.60,1601.60 610.40,1601.60"/>
    </edge>
    <edge id="rN4_rNE" from="rN4" to="rNE" priority="8" type="ring">
        <lane id="rN4_rNE_0" index="0" speed="16.67" length="779.20" shape="810.40,1595.20 1589.60,1595.20"/>
        <lane id="rN4_rNE_1" index="1" speed="16.67" length="779.20" shape="810.40,1598.40 1589.60,1598.40"/>
    </edge>
    <edge id="rNE_hdNE" from="rNE" to="hdNE" priority="9" type="arterial">
        <lane id="rNE_hdNE_0" index="0" speed="22.22" length="2110.67" shape="1608.10,1601.31 3100.57,3093.78"/>
        <lane id="rNE_hdNE_1" index="1" speed="22.22" length="2110.67" shape="1605.83,1603.57 3098.30,3096.04"/>
    </edge>
    <edge id="rNE_rE4" from="rNE" to="rE4" priority="8" type="ring">
        <lane id="rNE_rE4_0" index="0" speed="16.67" length="779.20" shape="1595.20,1589.60 1595.20,810.40"/>
        <lane id="rNE_rE4_1" index="1" speed="16.67" length="779.20" shape="1598.40,1589.60 1598.40,810.40"/>
    </edge>
    <edge id="rNE_rN4" from="rNE" to="rN4" priority="8" type="ring">
        <lane id="rNE_rN4_0" index="0" speed="16.67" length="779.20" shape="1589.60,1604.80 810.40,1604.80"/>
        <lane id="rNE_rN4_1" index="1" speed="16.67" length="779.20" shape="1589.60,1601.60 810.40,1601.60"/>
    </edge>
    <edge id="rNW_hdNW" from="rNW" to="hdNW" priority="9" type="arterial">
        <lane id="rNW_hdNW_0" index="0" speed="22.22" length="2110.67" shape="-601.31,1608.10 -2093.78,3100.57"/>
        <lane id="rNW_hdNW_1" index="1" speed="22.22" length="2110.67" shape="-603.57,1605.83 -2096.04,3098.30"/>
    </edge>
    <edge id="rNW_rN1" from="rNW" to="rN1" priority="8" type="ring">
        <lane id="rNW_rN1_0" index="0" speed="16.67" length="779.20" shape="-589.60,1595.20 189.60,1595.20"/>
        <lane id="rNW_rN1_1" index="1" speed="16.67" length="779.20" shape="-589.60,1598.40 189.60,1598.40"/>
    </edge>
    <edge id="rNW_rW4" from="rNW" to="rW4" priority="8" type="ring">
        <lane id="rNW_rW4_0" index="0" speed="16.67" length="779.20" shape="-604.80,1589.60 -604.80,810.40"/>
        <lane id="rNW_rW4_1" index="1" speed="16.67" length="779.20" shape="-601.60,1589.60 -601.60,810.40"/>
    </edge>
    <edge id="rS1_cB0" from="rS1" to="cB0" priority="6" type="cbd">
        <lane id="rS1_cB0_0" index="0" speed="13.89" length="579.20" shape="204.80,-589.60 204.80,-10.40"/>
        <lane id="rS1_cB0_1" index="1" speed="13.89" length="579.20" shape="201.60,-589.60 201.60,-10.40"/>
    </edge>
    <edge id="rS1_rS2" from="rS1" to="rS2" priority="8" type="ring">
        <lane id="rS1_rS2_0" index="0" speed="16.67" length="179.20" shape="210.40,-604.80 389.60,-604.80"/>
        <lane id="rS1_rS2_1" index="1" speed="16.67" length="179.20" shape="210.40,-601.60 389.60,-601.60"/>
    </edge>
    <edge id="rS1_rSW" from="rS1" to="rSW" priority="8" type="ring">
        <lane id="rS1_rSW_0" index="0" speed="16.67" length="779.20" shape="189.60,-595.20 -589.60,-595.20"/>
        <lane id="rS1_rSW_1" index="1" speed="16.67" length="779.20" shape="189.60,-598.40 -589.60,-598.40"/>
    </edge>
    <edge id="rS2_cC0" from="rS2" to="cC0" priority="6" type="cbd">
        <lane id="rS2_cC0_0" index="0" speed="13.89" length="579.20" shape="404.80,-589.60 404.80,-10.40"/>
        <lane id="rS2_cC0_1" index="1" speed="13.89" length="579.20" shape="401.60,-589.60 401.60,-10.40"/>
    </edge>
    <edge id="rS2_h4m" from="rS2" to="h4m" priority="9" type="arterial">
        <lane id="rS2_h4m_0" index="0" speed="22.22" length="1882.40" shape="395.20,-610.40 395.20,-2492.80"/>
        <lane id="rS2_h4m_1" index="1" speed="22.22" length="1882.40" shape="398.40,-610.40 398.40,-2492.80"/>
    </edge>
    <edge id="rS2_rS1" from="rS2" to="rS1" priority="8" type="ring">
        <lane id="rS2_rS1_0" index="0" speed="16.67" length="179.20" shape="389.60,-595.20 210.40,-595.20"/>
        <lane id="rS2_rS1_1" index="1" speed="16.67" length="179.20" shape="389.60,-598.40 210.40,-598.40"/>
    </edge>
    <edge id="rS2_rS3" from="rS2" to="rS3" priority="8" type="ring">
        <lane id="rS2_rS3_0" index="0" speed="16.67" length="179.20" shape="410.40,-604.80 589.60,-604.80"/>
        <lane id="rS2_rS3_1" index="1" speed="16.67" length="179.20" shape="410.40,-601.60 589.60,-601.60"/>
    </edge>
    <edge id="rS3_cD0" from="rS3" to="cD0" priority="6" type="cbd">
        <lane id="rS3_cD0_0" index="0" speed="13.89" length="579.20" shape="604.80,-589.60 604.80,-10.40"/>
        <lane id="rS3_cD0_1" index="1" speed="13.89" length="579.20" shape="601.60,-589.60 601.60,-10.40"/>
    </edge>
    <edge id="rS3_rS2" from="rS3" to="rS2" priority="8" type="ring">
        <lane id="rS3_rS2_0" index="0" speed="16.67" length="179.20" shape="589.60,-595.20 410.40,-595.20"/>
        <lane id="rS3_rS2_1" index="1" speed="16.67" length="179.20" shape="589.60,-598.40 410.40,-598.40"/>
    </edge>
    <edge id="rS3_rS4" from="rS3" to="rS4" priority="8" type="ring">
        <lane id="rS3_rS4_0" index="0" speed="16.67" length="179.20" shape="610.40,-604.80 789.60,-604.80"/>
        <lane id="rS3_rS4_1" index="1" speed="16.67" length="179.20" shape="610.40,-601.60 789.60,-601.60"/>
    </edge>
    <edge id="rS4_cE0" from="rS4" to="cE0" priority="6" type="cbd">
        <lane id="rS4_cE0_0" index="0" speed="13.89" length="579.20" shape="804.80,-589.60 804.80,-10.40"/>
        <lane id="rS4_cE0_1" index="1" speed="13.89" length="579.20" shape="801.60,-589.60 801.60,-10.40"/>
    </edge>
    <edge id="rS4_rS3" from="rS4" to="rS3" priority="8" type="ring">
        <lane id="rS4_rS3_0" index="0" speed="16.67" length="179.20" shape="789.60,-595.20 610.40,-595.20"/>
        <lane id="rS4_rS3_1" index="1" speed="16.67" length="179.20" shape="789.60,-598.40 610.40,-598.40"/>
    </edge>
    <edge id="rS4_rSE" from="rS4" to="rSE" priority="8" type="ring">
        <lane id="rS4_rSE_0" index="0" speed="16.67" length="779.20" shape="810.40,-604.80 1589.60,-604.80"/>
        <lane id="rS4_rSE_1" index="1" speed="16.67" length="779.20" shape="810.40,-601.60 1589.60,-601.60"/>
    </edge>
    <edge id="rSE_hdSE" from="rSE" to="hdSE" priority="9" type="arterial">
        <lane id="rSE_hdSE_0" index="0" speed="22.22" length="2110.67" shape="1601.31,-608.10 3093.78,-2100.57"/>
        <lane id="rSE_hdSE_1" index="1" speed="22.22" length="2110.67" shape="1603.57,-605.83 3096.04,-2098.30"/>
    </edge>
    <edge id="rSE_rE1" from="rSE" to="rE1" priority="8" type="ring">
        <lane id="rSE_rE1_0" index="0" speed="16.67" length="779.20" shape="1604.80,-589.60 1604.80,189.60"/>
        <lane id="rSE_rE1_1" index="1" speed="16.67" length="779.20" shape="1601.60,-589.60 1601.60,189.60"/>
    </edge>
    <edge id="rSE_rS4" from="rSE" to="rS4" priority="8" type="ring">
        <lane id="rSE_rS4_0" index="0" speed="16.67" length="779.20" shape="1589.60,-595.20 810.40,-595.20"/>
        <lane id="rSE_rS4_1" index="1" speed="16.67" length="779.20" shape="1589.60,-598.40 810.40,-598.40"/>
    </edge>
    <edge id="rSW_hdSW" from="rSW" to="hdSW" priority="9" type="arterial">
        <lane id="rSW_hdSW_0" index="0" speed="22.22" length="2110.67" shape="-608.10,-601.31 -2100.57,-2093.78"/>
        <lane id="rSW_hdSW_1" index="1" speed="22.22" length="2110.67" shape="-605.83,-603.57 -2098.30,-2096.04"/>
    </edge>
    <edge id="rSW_rS1" from="rSW" to="rS1" priority="8" type="ring">
        <lane id="rSW_rS1_0" index="0" speed="16.67" length="779.20" shape="-589.60,-604.80 189.60,-604.80"/>
        <lane id="rSW_rS1_1" index="1" speed="16.67" length="779.20" shape="-589.60,-601.60 189.60,-601.60"/>
    </edge>
    <edge id="rSW_rW1" from="rSW" to="rW1" priority="8" type="ring">
        <lane id="rSW_rW1_0" index="0" speed="16.67" length="779.20" shape="-595.20,-589.60 -595.20,189.60"/>
        <lane id="rSW_rW1_1" index="1" speed="16.67" length="779.20" shape="-598.40,-589.60 -598.40,189.60"/>
    </edge>
    <edge id="rW1_cA1" from="rW1" to="cA1" priority="6" type="cbd">
        <lane id="rW1_cA1_0" index="0" speed="13.89" length="579.20" shape="-589.60,195.20 -10.40,195.20"/>
        <lane id="rW1_cA1_1" index="1" speed="13.89" length="579.20" shape="-589.60,198.40 -10.40,198.40"/>
    </edge>
    <edge id="rW1_rSW" from="rW1" to="rSW" priority="8" type="ring">
        <lane id="rW1_rSW_0" index="0" speed="16.67" length="779.20" shape="-604.80,189.60 -604.80,-589.60"/>
        <lane id="rW1_rSW_1" index="1" speed="16.67" length="779.20" shape="-601.60,189.60 -601.60,-589.60"/>
    </edge>
    <edge id="rW1_rW2" from="rW1" to="rW2" priority="8" type="ring">
        <lane id="rW1_rW2_0" index="0" speed="16.67" length="179.20" shape="-595.20,210.40 -595.20,389.60"/>
        <lane id="rW1_rW2_1" index="1" speed="16.67" length="179.20" shape="-598.40,210.40 -598.40,389.60"/>
    </edge>
    <edge id="rW2_cA2" from="rW2" to="cA2" priority="6" type="cbd">
        <lane id="rW2_cA2_0" index="0" speed="13.89" length="579.20" shape="-589.60,395.20 -10.40,395.20"/>
        <lane id="rW2_cA2_1" index="1" speed="13.89" length="579.20" shape="-589.60,398.40 -10.40,398.40"/>
    </edge>
    <edge id="rW2_h1m" from="rW2" to="h1m" priority="9" type="arterial">
        <lane id="rW2_h1m_0" index="0" speed="22.22" length="1882.40" shape="-610.40,404.80 -2492.80,404.80"/>
        <lane id="rW2_h1m_1" index="1" speed="22.22" length="1882.40" shape="-610.40,401.60 -2492.80,401.60"/>
    </edge>
    <edge id="rW2_rW1" from="rW2" to="rW1" priority="8" type="ring">
        <lane id="rW2_rW1_0" index="0" speed="16.67" length="179.20" shape="-604.80,389.60 -604.80,210.40"/>
        <lane id="rW2_rW1_1" index="1" speed="16.67" length="179.20" shape="-601.60,389.60 -601.60,210.40"/>
    </edge>
    <edge id="rW2_rW3" from="rW2" to="rW3" priority="8" type="ring">
        <lane id="rW2_rW3_0" index="0" speed="16.67" length="179.20" shape="-595.20,410.40 -595.20,589.60"/>
        <lane id="rW2_rW3_1" index="1" speed="16.67" length="179.20" shape="-598.40,410.40 -598.40,589.60"/>
    </edge>
    <edge id="rW3_cA3" from="rW3" to="cA3" priority="6" type="cbd">
        <lane id="rW3_cA3_0" index="0" speed="13.89" length="579.20" shape="-589.60,595.20 -10.40,595.20"/>
        <lane id="rW3_cA3_1" index="1" speed="13.89" length="579.20" shape="-589.60,598.40 -10.40,598.40"/>
    </edge>
    <edge id="rW3_rW2" from="rW3" to="rW2" priority="8" type="ring">
        <lane id="rW3_rW2_0" index="0" speed="16.67" length="179.20" shape="-604.80,589.60 -604.80,410.40"/>
        <lane id="rW3_rW2_1" index="1" speed="16.67" length="179.20" shape="-601.60,589.60 -601.60,410.40"/>
    </edge>
    <edge id="rW3_rW4" from="rW3" to="rW4" priority="8" type="ring">
        <lane id="rW3_rW4_0" index="0" speed="16.67" length="179.20" shape="-595.20,610.40 -595.20,789.60"/>
        <lane id="rW3_rW4_1" index="1" speed="16.67" length="179.20" shape="-598.40,610.40 -598.40,789.60"/>
    </edge>
    <edge id="rW4_cA4" from="rW4" to="cA4" priority="6" type="cbd">
        <lane id="rW4_cA4_0" index="0" speed="13.89" length="579.20" shape="-589.60,795.20 -10.40,795.20"/>
        <lane id="rW4_cA4_1" index="1" speed="13.89" length="579.20" shape="-589.60,798.40 -10.40,798.40"/>
    </edge>
    <edge id="rW4_rNW" from="rW4" to="rNW" priority="8" type="ring">
        <lane id="rW4_rNW_0" index="0" speed="16.67" length="779.20" shape="-595.20,810.40 -595.20,1589.60"/>
        <lane id="rW4_rNW_1" index="1" speed="16.67" length="779.20" shape="-598.40,810.40 -598.40,1589.60"/>
    </edge>
    <edge id="rW4_rW3" from="rW4" to="rW3" priority="8" type="ring">
        <lane id="rW4_rW3_0" index="0" speed="16.67" length="179.20" shape="-604.80,789.60 -604.80,610.40"/>
        <lane id="rW4_rW3_1" index="1" speed="16.67" length="179.20" shape="-601.60,789.60 -601.60,610.40"/>
    </edge>
    <edge id="s1i_h1m" from="s1i" to="h1m" priority="9" type="arterial">
        <lane id="s1i_h1m_0" index="0" speed="22.22" length="1187.56" shape="-3694.76,395.20 -2507.20,395.20"/>
        <lane id="s1i_h1m_1" index="1" speed="22.22" length="1187.56" shape="-3694.76,398.40 -2507.20,398.40"/>
    </edge>
    <edge id="s1i_s1o" from="s1i" to="s1o" priority="9" type="arterial">
        <lane id="s1i_s1o_0" index="0" speed="22.22" length="580.99" shape="-3709.51,404.80 -4290.49,404.80"/>
        <lane id="s1i_s1o_1" index="1" speed="22.22" length="580.99" shape="-3709.51,401.60 -4290.49,401.60"/>
    </edge>
    <edge id="s1o_h1f" from="s1o" to="h1f" priority="9" type="arterial">
        <lane id="s1o_h1f_0" index="0" speed="22.22" length="1690.76" shape="-4305.24,404.80 -5996.00,404.80"/>
        <lane id="s1o_h1f_1" index="1" speed="22.22" length="1690.76" shape="-4305.24,401.60 -5996.00,401.60"/>
    </edge>
    <edge id="s1o_s1i" from="s1o" to="s1i" priority="9" type="arterial">
        <lane id="s1o_s1i_0" index="0" speed="22.22" length="580.99" shape="-4290.49,395.20 -3709.51,395.20"/>
        <lane id="s1o_s1i_1" index="1" speed="22.22" length="580.99" shape="-4290.49,398.40 -3709.51,398.40"/>
    </edge>
    <edge id="s1o_s1ol0a" from="s1o" to="s1ol0a" priority="2" type="lot">
        <lane id="s1o_s1ol0a_0" index="0" speed="8.33" length="147.37" shape="-4298.12,389.30 -4251.52,249.49"/>
    </edge>
    <edge id="s1o_s1ol1a" from="s1o" to="s1ol1a" priority="2" type="lot">
        <lane id="s1o_s1ol1a_0" index="0" speed="8.33" length="143.99" shape="-4294.75,410.70 -4249.21,547.31"/>
    </edge>
    <edge id="s1ol0a_s1ol0b" from="s1ol0a" to="s1ol0b" priority="2" type="lot">
        <lane id="s1ol0a_s1ol0b_0" index="0" speed="8.33" length="500.00" shape="-4250.00,248.40 -3750.00,248.40"/>
    </edge>
    <edge id="s1ol0b_s1i" from="s1ol0b" to="s1i" priority="2" type="lot">
        <lane id="s1ol0b_s1i_0" index="0" speed="8.33" length="147.37" shape="-3748.48,249.49 -3701.88,389.30"/>
    </edge>
    <edge id="s1ol1a_s1ol1b" from="s1ol1a" to="s1ol1b" priority="2" type="lot">
        <lane id="s1ol1a_s1ol1b_0" index="0" speed="8.33" length="495.39" shape="-4247.69,548.40 -3752.31,548.40"/>
    </edge>
    <edge id="s1ol1b_s1i" from="s1ol1b" to="s1i" priority="2" type="lot">
        <lane id="s1ol1b_s1i_0" index="0" speed="8.33" length="143.99" shape="-3750.79,547.31 -3705.25,410.70"/>
    </edge>
    <edge id="s2i_h2m" from="s2i" to="h2m" priority="9" type="arterial">
        <lane id="s2i_h2m_0" index="0" speed="22.22" length="1187.56" shape="4694.76,604.80 3507.20,604.80"/>
        <lane id="s2i_h2m_1" index="1" speed="22.22" length="1187.56" shape="4694.76,601.60 3507.20,601.60"/>
    </edge>
    <edge id="s2i_s2o" from="s2i" to="s2o" priority="9" type="arterial">
        <lane id="s2i_s2o_0" index="0" speed="22.22" length="580.99" shape="4709.51,595.20 5290.49,595.20"/>
        <lane id="s2i_s2o_1" index="1" speed="22.22" length="580.99" shape="4709.51,598.40 5290.49,598.40"/>
    </edge>
    <edge id="s2o_h2f" from="s2o" to="h2f" priority="9" type="arterial">
        <lane id="s2o_h2f_0" index="0" speed="22.22" length="1690.76" shape="5305.24,595.20 6996.00,595.20"/>
        <lane id="s2o_h2f_1" index="1" speed="22.22" length="1690.76" shape="5305.24,598.40 6996.00,598.40"/>
    </edge>
    <edge id="s2o_s2i" from="s2o" to="s2i" priority="9" type="arterial">
        <lane id="s2o_s2i_0" index="0" speed="22.22" length="580.99" shape="5290.49,604.80 4709.51,604.80"/>
        <lane id="s2o_s2i_1" index="1" speed="22.22" length="580.99" shape="5290.49,601.60 4709.51,601.60"/>
    </edge>
    <edge id="s2o_s2ol0a" from="s2o" to="s2ol0a" priority="2" type="lot">
        <lane id="s2o_s2ol0a_0" index="0" speed="8.33" length="147.37" shape="5298.12,610.70 5251.52,750.51"/>
    </edge>
    <edge id="s2o_s2ol1a" from="s2o" to="s2ol1a" priority="2" type="lot">
        <lane id="s2o_s2ol1a_0" index="0" speed="8.33" length="143.99" shape="5294.75,589.30 5249.21,452.69"/>
    </edge>
    <edge id="s2ol0a_s2ol0b" from="s2ol0a" to="s2ol0b" priority="2" type="lot">
        <lane id="s2ol0a_s2ol0b_0" index="0" speed="8.33" length="500.00" shape="5250.00,751.60 4750.00,751.60"/>
    </edge>
    <edge id="s2ol0b_s2i" from="s2ol0b" to="s2i" priority="2" type="lot">
        <lane id="s2ol0b_s2i_0" index="0" speed="8.33" length="147.37" shape="4748.48,750.51 4701.88,610.70"/>
    </edge>
    <edge id="s2ol1a_s2ol1b" from="s2ol1a" to="s2ol1b" priority="2" type="lot">
        <lane id="s2ol1a_s2ol1b_0" index="0" speed="8.33" length="495.39" shape="5247.69,451.60 4752.31,451.60"/>
    </edge>
    <edge id="s2ol1b_s2i" from="s2ol1b" to="s2i" priority="2" type="lot">
        <lane id="s2ol1b_s2i_0" index="0" speed="8.33" length="143.99" shape="4750.79,452.69 4705.25,589.30"/>
    </edge>
    <edge id="s3i_h3m" from="s3i" to="h3m" priority="9" type="arterial">
        <lane id="s3i_h3m_0" index="0" speed="22.22" length="1187.56" shape="595.20,4694.76 595.20,3507.20"/>
        <lane id="s3i_h3m_1" index="1" speed="22.22" length="1187.56" shape="598.40,4694.76 598.40,3507.20"/>
    </edge>
    <edge id="s3i_s3o" from="s3i" to="s3o" priority="9" type="arterial">
        <lane id="s3i_s3o_0" index="0" speed="22.22" length="580.99" shape="604.80,4709.51 604.80,5290.49"/>
        <lane id="s3i_s3o_1" index="1" speed="22.22" length="580.99" shape="601.60,4709.51 601.60,5290.49"/>
    </edge>
    <edge id="s3o_h3f" from="s3o" to="h3f" priority="9" type="arterial">
        <lane id="s3o_h3f_0" index="0" speed="22.22" length="1690.76" shape="604.80,5305.24 604.80,6996.00"/>
        <lane id="s3o_h3f_1" index="1" speed="22.22" length="1690.76" shape="601.60,5305.24 601.60,6996.00"/>
    </edge>
    <edge id="s3o_s3i" from="s3o" to="s3i" priority="9" type="arterial">
        <lane id="s3o_s3i_0" index="0" speed="22.22" length="580.99" shape="595.20,5290.49 595.20,4709.51"/>
        <lane id="s3o_s3i_1" index="1" speed="22.22" length="580.99" shape="598.40,5290.49 598.40,4709.51"/>
    </edge>
    <edge id="s3o_s3ol0a" from="s3o" to="s3ol0a" priority="2" type="lot">
        <lane id="s3o_s3ol0a_0" index="0" speed="8.33" length="147.37" shape="589.30,5298.12 449.49,5251.52"/>
    </edge>
    <edge id="s3o_s3ol1a" from="s3o" to="s3ol1a" priority="2" type="lot">
        <lane id="s3o_s3ol1a_0" index="0" speed="8.33" length="143.99" shape="610.70,5294.75 747.31,5249.21"/>
    </edge>
    <edge id="s3ol0a_s3ol0b" from="s3ol0a" to="s3ol0b" priority="2" type="lot">
        <lane id="s3ol0a_s3ol0b_0" index="0" speed="8.33" length="500.00" shape="448.40,5250.00 448.40,4750.00"/>
    </edge>
    <edge id="s3ol0b_s3i" from="s3ol0b" to="s3i" priority="2" type="lot">
        <lane id="s3ol0b_s3i_0" index="0" speed="8.33" length="147.37" shape="449.49,4748.48 589.30,4701.88"/>
    </edge>
    <edge id="s3ol1a_s3ol1b" from="s3ol1a" to="s3ol1b" priority="2" type="lot">
        <lane id="s3ol1a_s3ol1b_0" index="0" speed="8.33" length="495.39" shape="748.40,5247.69 748.40,4752.31"/>
    </edge>
    <edge id="s3ol1b_s3i" from="s3ol1b" to="s3i" priority="2" type="lot">
        <lane id="s3ol1b_s3i_0" index="0" speed="8.33" length="143.99" shape="747.31,4750.79 610.70,4705.25"/>
    </edge>
    <edge id="s4i_h4m" from="s4i" to="h4m" priority="9" type="arterial">
        <lane id="s4i_h4m_0" index="0" speed="22.22" length="1187.56" shape="404.80,-3694.76 404.80,-2507.20"/>
        <lane id="s4i_h4m_1" index="1" speed="22.22" length="1187.56" shape="401.60,-3694.76 401.60,-2507.20"/>
    </edge>
    <edge id="s4i_s4o" from="s4i" to="s4o" priority="9" type="arterial">
        <lane id="s4i_s4o_0" index="0" speed="22.22" length="580.99" shape="395.20,-3709.51 395.20,-4290.49"/>
        <lane id="s4i_s4o_1" index="1" speed="22.22" length="580.99" shape="398.40,-3709.51 398.40,-4290.49"/>
    </edge>
    <edge id="s4o_h4f" from="s4o" to="h4f" priority="9" type="arterial">
        <lane id="s4o_h4f_0" index="0" speed="22.22" length="1690.76" shape="395.20,-4305.24 395.20,-5996.00"/>
        <lane id="s4o_h4f_1" index="1" speed="22.22" length="1690.76" shape="398.40,-4305.24 398.40,-5996.00"/>
    </edge>
    <edge id="s4o_s4i" from="s4o" to="s4i" priority="9" type="arterial">
        <lane id="s4o_s4i_0" index="0" speed="22.22" length="580.99" shape="404.80,-4290.49 404.80,-3709.51"/>
        <lane id="s4o_s4i_1" index="1" speed="22.22" length="580.99" shape="401.60,-4290.49 401.60,-3709.51"/>
    </edge>
    <edge id="s4o_s4ol0a" from="s4o" to="s4ol0a" priority="2" type="lot">
        <lane id="s4o_s4ol0a_0" index="0" speed="8.33" length="147.37" shape="410.70,-4298.12 550.51,-4251.52"/>
    </edge>
    <edge id="s4o_s4ol1a" from="s4o" to="s4ol1a" priority="2" type="lot">
        <lane id="s4o_s4ol1a_0" index="0" speed="8.33" length="143.99" shape="389.30,-4294.75 252.69,-4249.21"/>
    </edge>
    <edge id="s4ol0a_s4ol0b" from="s4ol0a" to="s4ol0b" priority="2" type="lot">
        <lane id="s4ol0a_s4ol0b_0" index="0" speed="8.33" length="500.00" shape="551.60,-4250.00 551.60,-3750.00"/>
    </edge>
    <edge id="s4ol0b_s4i" from="s4ol0b" to="s4i" priority="2" type="lot">
        <lane id="s4ol0b_s4i_0" index="0" speed="8.33" length="147.37" shape="550.51,-3748.48 410.70,-3701.88"/>
    </edge>
    <edge id="s4ol1a_s4ol1b" from="s4ol1a" to="s4ol1b" priority="2" type="lot">
        <lane id="s4ol1a_s4ol1b_0" index="0" speed="8.33" length="495.39" shape="251.60,-4247.69 251.60,-3752.31"/>
    </edge>
    <edge id="s4ol1b_s4i" from="s4ol1b" to="s4i" priority="2" type="lot">
        <lane id="s4ol1b_s4i_0" index="0" speed="8.33" length="143.99" shape="252.69,-3750.79 389.30,-3705.25"/>
    </edge>

    <tlLogic id="cA1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cA2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cA3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cA4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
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
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cB4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cB5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cC0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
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
    <tlLogic id="cC4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cC5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cD5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cE5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cF1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cF2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cF3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="cF4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="rE1" type="static" programID="0" offset="0">
        <phase duration="41" state="GGGgGGggrrrr"/>
        <phase duration="4"  state="yyyyyyyyrrrr"/>
        <phase duration="41" state="GrrrrrrrGGGg"/>
        <phase duration="4"  state="yrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="rE2" type="static" programID="0" offset="0">
        <phase duration="41" state="GGGgGGggrrrr"/>
        <phase duration="4"  state="yyyyyyyyrrrr"/>
        <phase duration="41" state="GrrrrrrrGGGg"/>
        <phase duration="4"  state="yrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="rE3" type="static" programID="0" offset="0">
        <phase duration="40" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="5"  state="rrrrryyyyyrrrrryyyyy"/>
        <phase duration="40" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="5"  state="yyyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="rE4" type="static" programID="0" offset="0">
        <phase duration="41" state="GGGgGGggrrrr"/>
        <phase duration="4"  state="yyyyyyyyrrrr"/>
        <phase duration="41" state="GrrrrrrrGGGg"/>
        <phase duration="4"  state="yrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="rN1" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="rN2" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="rN3" type="static" programID="0" offset="0">
        <phase duration="40" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="5"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="40" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="5"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="rN4" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="rNE" type="static" programID="0" offset="0">
        <phase duration="40" state="GGGgGGggrrrr"/>
        <phase duration="5"  state="yyyyyyyyrrrr"/>
        <phase duration="40" state="GGrrrrrrGGGg"/>
        <phase duration="5"  state="yyrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="rNW" type="static" programID="0" offset="0">
        <phase duration="40" state="GGggrrrrGGGg"/>
        <phase duration="5"  state="yyyyrrrryyyy"/>
        <phase duration="40" state="rrrrGGGgGGrr"/>
        <phase duration="5"  state="rrrryyyyyyrr"/>
    </tlLogic>
    <tlLogic id="rS1" type="static" programID="0" offset="0">
        <phase duration="41" state="rrrrGGGgGGgg"/>
        <phase duration="4"  state="rrrryyyyyyyy"/>
        <phase duration="41" state="GGGgGrrrrrrr"/>
        <phase duration="4"  state="yyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="rS2" type="static" programID="0" offset="0">
        <phase duration="40" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="5"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="40" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="5"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="rS3" type="static" programID="0" offset="0">
        <phase duration="41" state="rrrrGGGgGGgg"/>
        <phase duration="4"  state="rrrryyyyyyyy"/>
        <phase duration="41" state="GGGgGrrrrrrr"/>
        <phase duration="4"  state="yyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="rS4" type="static" programID="0" offset="0">
        <phase duration="41" state="rrrrGGGgGGgg"/>
        <phase duration="4"  state="rrrryyyyyyyy"/>
        <phase duration="41" state="GGGgGrrrrrrr"/>
        <phase duration="4"  state="yyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="rSE" type="static" programID="0" offset="0">
        <phase duration="35" state="GGGgGGrrrrrr"/>
        <phase duration="5"  state="yyyyyyrrrrrr"/>
        <phase duration="6"  state="rrrrGGGGrrrr"/>
        <phase duration="5"  state="rrrryyyyrrrr"/>
        <phase duration="34" state="GrrrrrrrGGGg"/>
        <phase duration="5"  state="yrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="rSW" type="static" programID="0" offset="0">
        <phase duration="40" state="GGggrrrrGGGg"/>
        <phase duration="5"  state="yyyyrrrryyyy"/>
        <phase duration="40" state="rrrrGGGgGGrr"/>
        <phase duration="5"  state="rrrryyyyyyrr"/>
    </tlLogic>
    <tlLogic id="rW1" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="rW2" type="static" programID="0" offset="0">
        <phase duration="40" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="5"  state="rrrrryyyyyrrrrryyyyy"/>
        <phase duration="40" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="5"  state="yyyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="rW3" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="rW4" type="static" programID="0" offset="0">
        <phase duration="41" state="GGggrrrrGGGg"/>
        <phase duration="4"  state="yyyyrrrryyyy"/>
        <phase duration="41" state="rrrrGGGgGrrr"/>
        <phase duration="4"  state="rrrryyyyyrrr"/>
    </tlLogic>

    <junction id="cA0" type="priority" x="0.00" y="0.00" incLanes="cA1_cA0_0 cA1_cA0_1 cB0_cA0_0 cB0_cA0_1" intLanes=":cA0_0_0 :cA0_0_1 :cA0_2_0 :cA0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cA1" type="traffic_light" x="0.00" y="200.00" incLanes="cA2_cA1_0 cA2_cA1_1 cB1_cA1_0 cB1_cA1_1 cA0_cA1_0 cA0_cA1_1 rW1_cA1_0 rW1_cA1_1" intLanes=":cA1_0_0 :cA1_1_0 :cA1_1_1 :cA1_20_0 :cA1_21_0 :cA1_5_0 :cA1_6_0 :cA1_6_1 :cA1_22_0 :cA1_23_0 :cA1_10_0 :cA1_11_0 :cA1_11_1 :cA1_24_0 :cA1_25_0 :cA1_15_0 :cA1_16_0 :cA1_16_1 :cA1_26_0 :cA1_27_0" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60 -6.84,191.82 -7.40,192.60 -8.18,193.16 -9.18,193.49 -10.40,193.60 -10.40,206.40 -8.18,206.84 -7.40,207.40 -6.84,208.18 -6.51,209.18">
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
    <junction id="cA2" type="traffic_light" x="0.00" y="400.00" incLanes="cA3_cA2_0 cA3_cA2_1 cB2_cA2_0 cB2_cA2_1 cA1_cA2_0 cA1_cA2_1 rW2_cA2_0 rW2_cA2_1" intLanes=":cA2_0_0 :cA2_1_0 :cA2_1_1 :cA2_20_0 :cA2_21_0 :cA2_5_0 :cA2_6_0 :cA2_6_1 :cA2_22_0 :cA2_23_0 :cA2_10_0 :cA2_11_0 :cA2_11_1 :cA2_24_0 :cA2_25_0 :cA2_15_0 :cA2_16_0 :cA2_16_1 :cA2_26_0 :cA2_27_0" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60 -6.84,391.82 -7.40,392.60 -8.18,393.16 -9.18,393.49 -10.40,393.60 -10.40,406.40 -8.18,406.84 -7.40,407.40 -6.84,408.18 -6.51,409.18">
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
    <junction id="cA3" type="traffic_light" x="0.00" y="600.00" incLanes="cA4_cA3_0 cA4_cA3_1 cB3_cA3_0 cB3_cA3_1 cA2_cA3_0 cA2_cA3_1 rW3_cA3_0 rW3_cA3_1" intLanes=":cA3_0_0 :cA3_1_0 :cA3_1_1 :cA3_20_0 :cA3_21_0 :cA3_5_0 :cA3_6_0 :cA3_6_1 :cA3_22_0 :cA3_23_0 :cA3_10_0 :cA3_11_0 :cA3_11_1 :cA3_24_0 :cA3_25_0 :cA3_15_0 :cA3_16_0 :cA3_16_1 :cA3_26_0 :cA3_27_0" shape="-6.40,610.40 6.40,610.40 6.84,608.18 7.40,607.40 8.18,606.84 9.18,606.51 10.40,606.40 10.40,593.60 8.18,593.16 7.40,592.60 6.84,591.82 6.51,590.82 6.40,589.60 -6.40,589.60 -6.84,591.82 -7.40,592.60 -8.18,593.16 -9.18,593.49 -10.40,593.60 -10.40,606.40 -8.18,606.84 -7.40,607.40 -6.84,608.18 -6.51,609.18">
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
    <junction id="cA4" type="traffic_light" x="0.00" y="800.00" incLanes="cA5_cA4_0 cA5_cA4_1 cB4_cA4_0 cB4_cA4_1 cA3_cA4_0 cA3_cA4_1 rW4_cA4_0 rW4_cA4_1" intLanes=":cA4_0_0 :cA4_1_0 :cA4_1_1 :cA4_20_0 :cA4_21_0 :cA4_5_0 :cA4_6_0 :cA4_6_1 :cA4_22_0 :cA4_23_0 :cA4_10_0 :cA4_11_0 :cA4_11_1 :cA4_24_0 :cA4_25_0 :cA4_15_0 :cA4_16_0 :cA4_16_1 :cA4_26_0 :cA4_27_0" shape="-6.40,810.40 6.40,810.40 6.84,808.18 7.40,807.40 8.18,806.84 9.18,806.51 10.40,806.40 10.40,793.60 8.18,793.16 7.40,792.60 6.84,791.82 6.51,790.82 6.40,789.60 -6.40,789.60 -6.84,791.82 -7.40,792.60 -8.18,793.16 -9.18,793.49 -10.40,793.60 -10.40,806.40 -8.18,806.84 -7.40,807.40 -6.84,808.18 -6.51,809.18">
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
    <junction id="cA5" type="priority" x="0.00" y="1000.00" incLanes="cB5_cA5_0 cB5_cA5_1 cA4_cA5_0 cA4_cA5_1" intLanes=":cA5_0_0 :cA5_0_1 :cA5_2_0 :cA5_2_1" shape="6.40,1006.40 6.40,993.60 -6.40,993.60 -6.04,997.51 -4.98,1000.71 -3.20,1003.20 -0.71,1004.98 2.49,1006.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cB0" type="traffic_light" x="200.00" y="0.00" incLanes="cB1_cB0_0 cB1_cB0_1 cC0_cB0_0 cC0_cB0_1 rS1_cB0_0 rS1_cB0_1 cA0_cB0_0 cA0_cB0_1" intLanes=":cB0_0_0 :cB0_1_0 :cB0_1_1 :cB0_20_0 :cB0_21_0 :cB0_5_0 :cB0_6_0 :cB0_6_1 :cB0_22_0 :cB0_23_0 :cB0_10_0 :cB0_11_0 :cB0_11_1 :cB0_24_0 :cB0_25_0 :cB0_15_0 :cB0_16_0 :cB0_16_1 :cB0_26_0 :cB0_27_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 208.18,-6.84 207.40,-7.40 206.84,-8.18 206.51,-9.18 206.40,-10.40 193.60,-10.40 193.16,-8.18 192.60,-7.40 191.82,-6.84 190.82,-6.51 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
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
    <junction id="cB3" type="traffic_light" x="200.00" y="600.00" incLanes="cB4_cB3_0 cB4_cB3_1 cC3_cB3_0 cC3_cB3_1 cB2_cB3_0 cB2_cB3_1 cA3_cB3_0 cA3_cB3_1" intLanes=":cB3_0_0 :cB3_1_0 :cB3_1_1 :cB3_20_0 :cB3_21_0 :cB3_5_0 :cB3_6_0 :cB3_6_1 :cB3_22_0 :cB3_23_0 :cB3_10_0 :cB3_11_0 :cB3_11_1 :cB3_24_0 :cB3_25_0 :cB3_15_0 :cB3_16_0 :cB3_16_1 :cB3_26_0 :cB3_27_0" shape="193.60,610.40 206.40,610.40 206.84,608.18 207.40,607.40 208.18,606.84 209.18,606.51 210.40,606.40 210.40,593.60 208.18,593.16 207.40,592.60 206.84,591.82 206.51,590.82 206.40,589.60 193.60,589.60 193.16,591.82 192.60,592.60 191.82,593.16 190.82,593.49 189.60,593.60 189.60,606.40 191.82,606.84 192.60,607.40 193.16,608.18 193.49,609.18">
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
    <junction id="cB4" type="traffic_light" x="200.00" y="800.00" incLanes="cB5_cB4_0 cB5_cB4_1 cC4_cB4_0 cC4_cB4_1 cB3_cB4_0 cB3_cB4_1 cA4_cB4_0 cA4_cB4_1" intLanes=":cB4_0_0 :cB4_1_0 :cB4_1_1 :cB4_20_0 :cB4_21_0 :cB4_5_0 :cB4_6_0 :cB4_6_1 :cB4_22_0 :cB4_23_0 :cB4_10_0 :cB4_11_0 :cB4_11_1 :cB4_24_0 :cB4_25_0 :cB4_15_0 :cB4_16_0 :cB4_16_1 :cB4_26_0 :cB4_27_0" shape="193.60,810.40 206.40,810.40 206.84,808.18 207.40,807.40 208.18,806.84 209.18,806.51 210.40,806.40 210.40,793.60 208.18,793.16 207.40,792.60 206.84,791.82 206.51,790.82 206.40,789.60 193.60,789.60 193.16,791.82 192.60,792.60 191.82,793.16 190.82,793.49 189.60,793.60 189.60,806.40 191.82,806.84 192.60,807.40 193.16,808.18 193.49,809.18">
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
    <junction id="cB5" type="traffic_light" x="200.00" y="1000.00" incLanes="rN1_cB5_0 rN1_cB5_1 cC5_cB5_0 cC5_cB5_1 cB4_cB5_0 cB4_cB5_1 cA5_cB5_0 cA5_cB5_1" intLanes=":cB5_0_0 :cB5_1_0 :cB5_1_1 :cB5_20_0 :cB5_21_0 :cB5_5_0 :cB5_6_0 :cB5_6_1 :cB5_22_0 :cB5_23_0 :cB5_10_0 :cB5_11_0 :cB5_11_1 :cB5_24_0 :cB5_25_0 :cB5_15_0 :cB5_16_0 :cB5_16_1 :cB5_26_0 :cB5_27_0" shape="193.60,1010.40 206.40,1010.40 206.84,1008.18 207.40,1007.40 208.18,1006.84 209.18,1006.51 210.40,1006.40 210.40,993.60 208.18,993.16 207.40,992.60 206.84,991.82 206.51,990.82 206.40,989.60 193.60,989.60 193.16,991.82 192.60,992.60 191.82,993.16 190.82,993.49 189.60,993.60 189.60,1006.40 191.82,1006.84 192.60,1007.40 193.16,1008.18 193.49,1009.18">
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
    <junction id="cC0" type="traffic_light" x="400.00" y="0.00" incLanes="cC1_cC0_0 cC1_cC0_1 cD0_cC0_0 cD0_cC0_1 rS2_cC0_0 rS2_cC0_1 cB0_cC0_0 cB0_cC0_1" intLanes=":cC0_0_0 :cC0_1_0 :cC0_1_1 :cC0_20_0 :cC0_21_0 :cC0_5_0 :cC0_6_0 :cC0_6_1 :cC0_22_0 :cC0_23_0 :cC0_10_0 :cC0_11_0 :cC0_11_1 :cC0_24_0 :cC0_25_0 :cC0_15_0 :cC0_16_0 :cC0_16_1 :cC0_26_0 :cC0_27_0" shape="393.60,10.40 406.40,10.40 406.84,8.18 407.40,7.40 408.18,6.84 409.18,6.51 410.40,6.40 410.40,-6.40 408.18,-6.84 407.40,-7.40 406.84,-8.18 406.51,-9.18 406.40,-10.40 393.60,-10.40 393.16,-8.18 392.60,-7.40 391.82,-6.84 390.82,-6.51 389.60,-6.40 389.60,6.40 391.82,6.84 392.60,7.40 393.16,8.18 393.49,9.18">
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
    <junction id="cC3" type="traffic_light" x="400.00" y="600.00" incLanes="cC4_cC3_0 cC4_cC3_1 cD3_cC3_0 cD3_cC3_1 cC2_cC3_0 cC2_cC3_1 cB3_cC3_0 cB3_cC3_1" intLanes=":cC3_0_0 :cC3_1_0 :cC3_1_1 :cC3_20_0 :cC3_21_0 :cC3_5_0 :cC3_6_0 :cC3_6_1 :cC3_22_0 :cC3_23_0 :cC3_10_0 :cC3_11_0 :cC3_11_1 :cC3_24_0 :cC3_25_0 :cC3_15_0 :cC3_16_0 :cC3_16_1 :cC3_26_0 :cC3_27_0" shape="393.60,610.40 406.40,610.40 406.84,608.18 407.40,607.40 408.18,606.84 409.18,606.51 410.40,606.40 410.40,593.60 408.18,593.16 407.40,592.60 406.84,591.82 406.51,590.82 406.40,589.60 393.60,589.60 393.16,591.82 392.60,592.60 391.82,593.16 390.82,593.49 389.60,593.60 389.60,606.40 391.82,606.84 392.60,607.40 393.16,608.18 393.49,609.18">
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
    <junction id="cC4" type="traffic_light" x="400.00" y="800.00" incLanes="cC5_cC4_0 cC5_cC4_1 cD4_cC4_0 cD4_cC4_1 cC3_cC4_0 cC3_cC4_1 cB4_cC4_0 cB4_cC4_1" intLanes=":cC4_0_0 :cC4_1_0 :cC4_1_1 :cC4_20_0 :cC4_21_0 :cC4_5_0 :cC4_6_0 :cC4_6_1 :cC4_22_0 :cC4_23_0 :cC4_10_0 :cC4_11_0 :cC4_11_1 :cC4_24_0 :cC4_25_0 :cC4_15_0 :cC4_16_0 :cC4_16_1 :cC4_26_0 :cC4_27_0" shape="393.60,810.40 406.40,810.40 406.84,808.18 407.40,807.40 408.18,806.84 409.18,806.51 410.40,806.40 410.40,793.60 408.18,793.16 407.40,792.60 406.84,791.82 406.51,790.82 406.40,789.60 393.60,789.60 393.16,791.82 392.60,792.60 391.82,793.16 390.82,793.49 389.60,793.60 389.60,806.40 391.82,806.84 392.60,807.40 393.16,808.18 393.49,809.18">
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
    <junction id="cC5" type="traffic_light" x="400.00" y="1000.00" incLanes="rN2_cC5_0 rN2_cC5_1 cD5_cC5_0 cD5_cC5_1 cC4_cC5_0 cC4_cC5_1 cB5_cC5_0 cB5_cC5_1" intLanes=":cC5_0_0 :cC5_1_0 :cC5_1_1 :cC5_20_0 :cC5_21_0 :cC5_5_0 :cC5_6_0 :cC5_6_1 :cC5_22_0 :cC5_23_0 :cC5_10_0 :cC5_11_0 :cC5_11_1 :cC5_24_0 :cC5_25_0 :cC5_15_0 :cC5_16_0 :cC5_16_1 :cC5_26_0 :cC5_27_0" shape="393.60,1010.40 406.40,1010.40 406.84,1008.18 407.40,1007.40 408.18,1006.84 409.18,1006.51 410.40,1006.40 410.40,993.60 408.18,993.16 407.40,992.60 406.84,991.82 406.51,990.82 406.40,989.60 393.60,989.60 393.16,991.82 392.60,992.60 391.82,993.16 390.82,993.49 389.60,993.60 389.60,1006.40 391.82,1006.84 392.60,1007.40 393.16,1008.18 393.49,1009.18">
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
    <junction id="cD0" type="traffic_light" x="600.00" y="0.00" incLanes="cD1_cD0_0 cD1_cD0_1 cE0_cD0_0 cE0_cD0_1 rS3_cD0_0 rS3_cD0_1 cC0_cD0_0 cC0_cD0_1" intLanes=":cD0_0_0 :cD0_1_0 :cD0_1_1 :cD0_20_0 :cD0_21_0 :cD0_5_0 :cD0_6_0 :cD0_6_1 :cD0_22_0 :cD0_23_0 :cD0_10_0 :cD0_11_0 :cD0_11_1 :cD0_24_0 :cD0_25_0 :cD0_15_0 :cD0_16_0 :cD0_16_1 :cD0_26_0 :cD0_27_0" shape="593.60,10.40 606.40,10.40 606.84,8.18 607.40,7.40 608.18,6.84 609.18,6.51 610.40,6.40 610.40,-6.40 608.18,-6.84 607.40,-7.40 606.84,-8.18 606.51,-9.18 606.40,-10.40 593.60,-10.40 593.16,-8.18 592.60,-7.40 591.82,-6.84 590.82,-6.51 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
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
    <junction id="cD1" type="traffic_light" x="600.00" y="200.00" incLanes="cD2_cD1_0 cD2_cD1_1 cE1_cD1_0 cE1_cD1_1 cD0_cD1_0 cD0_cD1_1 cC1_cD1_0 cC1_cD1_1" intLanes=":cD1_0_0 :cD1_1_0 :cD1_1_1 :cD1_20_0 :cD1_21_0 :cD1_5_0 :cD1_6_0 :cD1_6_1 :cD1_22_0 :cD1_23_0 :cD1_10_0 :cD1_11_0 :cD1_11_1 :cD1_24_0 :cD1_25_0 :cD1_15_0 :cD1_16_0 :cD1_16_1 :cD1_26_0 :cD1_27_0" shape="593.60,210.40 606.40,210.40 606.84,208.18 607.40,207.40 608.18,206.84 609.18,206.51 610.40,206.40 610.40,193.60 608.18,193.16 607.40,192.60 606.84,191.82 606.51,190.82 606.40,189.60 593.60,189.60 593.16,191.82 592.60,192.60 591.82,193.16 590.82,193.49 589.60,193.60 589.60,206.40 591.82,206.84 592.60,207.40 593.16,208.18 593.49,209.18">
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
    <junction id="cD2" type="traffic_light" x="600.00" y="400.00" incLanes="cD3_cD2_0 cD3_cD2_1 cE2_cD2_0 cE2_cD2_1 cD1_cD2_0 cD1_cD2_1 cC2_cD2_0 cC2_cD2_1" intLanes=":cD2_0_0 :cD2_1_0 :cD2_1_1 :cD2_20_0 :cD2_21_0 :cD2_5_0 :cD2_6_0 :cD2_6_1 :cD2_22_0 :cD2_23_0 :cD2_10_0 :cD2_11_0 :cD2_11_1 :cD2_24_0 :cD2_25_0 :cD2_15_0 :cD2_16_0 :cD2_16_1 :cD2_26_0 :cD2_27_0" shape="593.60,410.40 606.40,410.40 606.84,408.18 607.40,407.40 608.18,406.84 609.18,406.51 610.40,406.40 610.40,393.60 608.18,393.16 607.40,392.60 606.84,391.82 606.51,390.82 606.40,389.60 593.60,389.60 593.16,391.82 592.60,392.60 591.82,393.16 590.82,393.49 589.60,393.60 589.60,406.40 591.82,406.84 592.60,407.40 593.16,408.18 593.49,409.18">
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
    <junction id="cD3" type="traffic_light" x="600.00" y="600.00" incLanes="cD4_cD3_0 cD4_cD3_1 cE3_cD3_0 cE3_cD3_1 cD2_cD3_0 cD2_cD3_1 cC3_cD3_0 cC3_cD3_1" intLanes=":cD3_0_0 :cD3_1_0 :cD3_1_1 :cD3_20_0 :cD3_21_0 :cD3_5_0 :cD3_6_0 :cD3_6_1 :cD3_22_0 :cD3_23_0 :cD3_10_0 :cD3_11_0 :cD3_11_1 :cD3_24_0 :cD3_25_0 :cD3_15_0 :cD3_16_0 :cD3_16_1 :cD3_26_0 :cD3_27_0" shape="593.60,610.40 606.40,610.40 606.84,608.18 607.40,607.40 608.18,606.84 609.18,606.51 610.40,606.40 610.40,593.60 608.18,593.16 607.40,592.60 606.84,591.82 606.51,590.82 606.40,589.60 593.60,589.60 593.16,591.82 592.60,592.60 591.82,593.16 590.82,593.49 589.60,593.60 589.60,606.40 591.82,606.84 592.60,607.40 593.16,608.18 593.49,609.18">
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
    <junction id="cD4" type="traffic_light" x="600.00" y="800.00" incLanes="cD5_cD4_0 cD5_cD4_1 cE4_cD4_0 cE4_cD4_1 cD3_cD4_0 cD3_cD4_1 cC4_cD4_0 cC4_cD4_1" intLanes=":cD4_0_0 :cD4_1_0 :cD4_1_1 :cD4_20_0 :cD4_21_0 :cD4_5_0 :cD4_6_0 :cD4_6_1 :cD4_22_0 :cD4_23_0 :cD4_10_0 :cD4_11_0 :cD4_11_1 :cD4_24_0 :cD4_25_0 :cD4_15_0 :cD4_16_0 :cD4_16_1 :cD4_26_0 :cD4_27_0" shape="593.60,810.40 606.40,810.40 606.84,808.18 607.40,807.40 608.18,806.84 609.18,806.51 610.40,806.40 610.40,793.60 608.18,793.16 607.40,792.60 606.84,791.82 606.51,790.82 606.40,789.60 593.60,789.60 593.16,791.82 592.60,792.60 591.82,793.16 590.82,793.49 589.60,793.60 589.60,806.40 591.82,806.84 592.60,807.40 593.16,808.18 593.49,809.18">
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
    <junction id="cD5" type="traffic_light" x="600.00" y="1000.00" incLanes="rN3_cD5_0 rN3_cD5_1 cE5_cD5_0 cE5_cD5_1 cD4_cD5_0 cD4_cD5_1 cC5_cD5_0 cC5_cD5_1" intLanes=":cD5_0_0 :cD5_1_0 :cD5_1_1 :cD5_20_0 :cD5_21_0 :cD5_5_0 :cD5_6_0 :cD5_6_1 :cD5_22_0 :cD5_23_0 :cD5_10_0 :cD5_11_0 :cD5_11_1 :cD5_24_0 :cD5_25_0 :cD5_15_0 :cD5_16_0 :cD5_16_1 :cD5_26_0 :cD5_27_0" shape="593.60,1010.40 606.40,1010.40 606.84,1008.18 607.40,1007.40 608.18,1006.84 609.18,1006.51 610.40,1006.40 610.40,993.60 608.18,993.16 607.40,992.60 606.84,991.82 606.51,990.82 606.40,989.60 593.60,989.60 593.16,991.82 592.60,992.60 591.82,993.16 590.82,993.49 589.60,993.60 589.60,1006.40 591.82,1006.84 592.60,1007.40 593.16,1008.18 593.49,1009.18">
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
    <junction id="cE0" type="traffic_light" x="800.00" y="0.00" incLanes="cE1_cE0_0 cE1_cE0_1 cF0_cE0_0 cF0_cE0_1 rS4_cE0_0 rS4_cE0_1 cD0_cE0_0 cD0_cE0_1" intLanes=":cE0_0_0 :cE0_1_0 :cE0_1_1 :cE0_20_0 :cE0_21_0 :cE0_5_0 :cE0_6_0 :cE0_6_1 :cE0_22_0 :cE0_23_0 :cE0_10_0 :cE0_11_0 :cE0_11_1 :cE0_24_0 :cE0_25_0 :cE0_15_0 :cE0_16_0 :cE0_16_1 :cE0_26_0 :cE0_27_0" shape="793.60,10.40 806.40,10.40 806.84,8.18 807.40,7.40 808.18,6.84 809.18,6.51 810.40,6.40 810.40,-6.40 808.18,-6.84 807.40,-7.40 806.84,-8.18 806.51,-9.18 806.40,-10.40 793.60,-10.40 793.16,-8.18 792.60,-7.40 791.82,-6.84 790.82,-6.51 789.60,-6.40 789.60,6.40 791.82,6.84 792.60,7.40 793.16,8.18 793.49,9.18">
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
    <junction id="cE1" type="traffic_light" x="800.00" y="200.00" incLanes="cE2_cE1_0 cE2_cE1_1 cF1_cE1_0 cF1_cE1_1 cE0_cE1_0 cE0_cE1_1 cD1_cE1_0 cD1_cE1_1" intLanes=":cE1_0_0 :cE1_1_0 :cE1_1_1 :cE1_20_0 :cE1_21_0 :cE1_5_0 :cE1_6_0 :cE1_6_1 :cE1_22_0 :cE1_23_0 :cE1_10_0 :cE1_11_0 :cE1_11_1 :cE1_24_0 :cE1_25_0 :cE1_15_0 :cE1_16_0 :cE1_16_1 :cE1_26_0 :cE1_27_0" shape="793.60,210.40 806.40,210.40 806.84,208.18 807.40,207.40 808.18,206.84 809.18,206.51 810.40,206.40 810.40,193.60 808.18,193.16 807.40,192.60 806.84,191.82 806.51,190.82 806.40,189.60 793.60,189.60 793.16,191.82 792.60,192.60 791.82,193.16 790.82,193.49 789.60,193.60 789.60,206.40 791.82,206.84 792.60,207.40 793.16,208.18 793.49,209.18">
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
    <junction id="cE2" type="traffic_light" x="800.00" y="400.00" incLanes="cE3_cE2_0 cE3_cE2_1 cF2_cE2_0 cF2_cE2_1 cE1_cE2_0 cE1_cE2_1 cD2_cE2_0 cD2_cE2_1" intLanes=":cE2_0_0 :cE2_1_0 :cE2_1_1 :cE2_20_0 :cE2_21_0 :cE2_5_0 :cE2_6_0 :cE2_6_1 :cE2_22_0 :cE2_23_0 :cE2_10_0 :cE2_11_0 :cE2_11_1 :cE2_24_0 :cE2_25_0 :cE2_15_0 :cE2_16_0 :cE2_16_1 :cE2_26_0 :cE2_27_0" shape="793.60,410.40 806.40,410.40 806.84,408.18 807.40,407.40 808.18,406.84 809.18,406.51 810.40,406.40 810.40,393.60 808.18,393.16 807.40,392.60 806.84,391.82 806.51,390.82 806.40,389.60 793.60,389.60 793.16,391.82 792.60,392.60 791.82,393.16 790.82,393.49 789.60,393.60 789.60,406.40 791.82,406.84 792.60,407.40 793.16,408.18 793.49,409.18">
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
    <junction id="cE3" type="traffic_light" x="800.00" y="600.00" incLanes="cE4_cE3_0 cE4_cE3_1 cF3_cE3_0 cF3_cE3_1 cE2_cE3_0 cE2_cE3_1 cD3_cE3_0 cD3_cE3_1" intLanes=":cE3_0_0 :cE3_1_0 :cE3_1_1 :cE3_20_0 :cE3_21_0 :cE3_5_0 :cE3_6_0 :cE3_6_1 :cE3_22_0 :cE3_23_0 :cE3_10_0 :cE3_11_0 :cE3_11_1 :cE3_24_0 :cE3_25_0 :cE3_15_0 :cE3_16_0 :cE3_16_1 :cE3_26_0 :cE3_27_0" shape="793.60,610.40 806.40,610.40 806.84,608.18 807.40,607.40 808.18,606.84 809.18,606.51 810.40,606.40 810.40,593.60 808.18,593.16 807.40,592.60 806.84,591.82 806.51,590.82 806.40,589.60 793.60,589.60 793.16,591.82 792.60,592.60 791.82,593.16 790.82,593.49 789.60,593.60 789.60,606.40 791.82,606.84 792.60,607.40 793.16,608.18 793.49,609.18">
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
    <junction id="cE4" type="traffic_light" x="800.00" y="800.00" incLanes="cE5_cE4_0 cE5_cE4_1 cF4_cE4_0 cF4_cE4_1 cE3_cE4_0 cE3_cE4_1 cD4_cE4_0 cD4_cE4_1" intLanes=":cE4_0_0 :cE4_1_0 :cE4_1_1 :cE4_20_0 :cE4_21_0 :cE4_5_0 :cE4_6_0 :cE4_6_1 :cE4_22_0 :cE4_23_0 :cE4_10_0 :cE4_11_0 :cE4_11_1 :cE4_24_0 :cE4_25_0 :cE4_15_0 :cE4_16_0 :cE4_16_1 :cE4_26_0 :cE4_27_0" shape="793.60,810.40 806.40,810.40 806.84,808.18 807.40,807.40 808.18,806.84 809.18,806.51 810.40,806.40 810.40,793.60 808.18,793.16 807.40,792.60 806.84,791.82 806.51,790.82 806.40,789.60 793.60,789.60 793.16,791.82 792.60,792.60 791.82,793.16 790.82,793.49 789.60,793.60 789.60,806.40 791.82,806.84 792.60,807.40 793.16,808.18 793.49,809.18">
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
    <junction id="cE5" type="traffic_light" x="800.00" y="1000.00" incLanes="rN4_cE5_0 rN4_cE5_1 cF5_cE5_0 cF5_cE5_1 cE4_cE5_0 cE4_cE5_1 cD5_cE5_0 cD5_cE5_1" intLanes=":cE5_0_0 :cE5_1_0 :cE5_1_1 :cE5_20_0 :cE5_21_0 :cE5_5_0 :cE5_6_0 :cE5_6_1 :cE5_22_0 :cE5_23_0 :cE5_10_0 :cE5_11_0 :cE5_11_1 :cE5_24_0 :cE5_25_0 :cE5_15_0 :cE5_16_0 :cE5_16_1 :cE5_26_0 :cE5_27_0" shape="793.60,1010.40 806.40,1010.40 806.84,1008.18 807.40,1007.40 808.18,1006.84 809.18,1006.51 810.40,1006.40 810.40,993.60 808.18,993.16 807.40,992.60 806.84,991.82 806.51,990.82 806.40,989.60 793.60,989.60 793.16,991.82 792.60,992.60 791.82,993.16 790.82,993.49 789.60,993.60 789.60,1006.40 791.82,1006.84 792.60,1007.40 793.16,1008.18 793.49,1009.18">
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
    <junction id="cF0" type="priority" x="1000.00" y="0.00" incLanes="cF1_cF0_0 cF1_cF0_1 cE0_cF0_0 cE0_cF0_1" intLanes=":cF0_0_0 :cF0_0_1 :cF0_2_0 :cF0_2_1" shape="993.60,6.40 1006.40,6.40 1006.04,2.49 1004.98,-0.71 1003.20,-3.20 1000.71,-4.98 997.51,-6.04 993.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cF1" type="traffic_light" x="1000.00" y="200.00" incLanes="cF2_cF1_0 cF2_cF1_1 rE1_cF1_0 rE1_cF1_1 cF0_cF1_0 cF0_cF1_1 cE1_cF1_0 cE1_cF1_1" intLanes=":cF1_0_0 :cF1_1_0 :cF1_1_1 :cF1_20_0 :cF1_21_0 :cF1_5_0 :cF1_6_0 :cF1_6_1 :cF1_22_0 :cF1_23_0 :cF1_10_0 :cF1_11_0 :cF1_11_1 :cF1_24_0 :cF1_25_0 :cF1_15_0 :cF1_16_0 :cF1_16_1 :cF1_26_0 :cF1_27_0" shape="993.60,210.40 1006.40,210.40 1006.84,208.18 1007.40,207.40 1008.18,206.84 1009.18,206.51 1010.40,206.40 1010.40,193.60 1008.18,193.16 1007.40,192.60 1006.84,191.82 1006.51,190.82 1006.40,189.60 993.60,189.60 993.16,191.82 992.60,192.60 991.82,193.16 990.82,193.49 989.60,193.60 989.60,206.40 991.82,206.84 992.60,207.40 993.16,208.18 993.49,209.18">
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
    <junction id="cF2" type="traffic_light" x="1000.00" y="400.00" incLanes="cF3_cF2_0 cF3_cF2_1 rE2_cF2_0 rE2_cF2_1 cF1_cF2_0 cF1_cF2_1 cE2_cF2_0 cE2_cF2_1" intLanes=":cF2_0_0 :cF2_1_0 :cF2_1_1 :cF2_20_0 :cF2_21_0 :cF2_5_0 :cF2_6_0 :cF2_6_1 :cF2_22_0 :cF2_23_0 :cF2_10_0 :cF2_11_0 :cF2_11_1 :cF2_24_0 :cF2_25_0 :cF2_15_0 :cF2_16_0 :cF2_16_1 :cF2_26_0 :cF2_27_0" shape="993.60,410.40 1006.40,410.40 1006.84,408.18 1007.40,407.40 1008.18,406.84 1009.18,406.51 1010.40,406.40 1010.40,393.60 1008.18,393.16 1007.40,392.60 1006.84,391.82 1006.51,390.82 1006.40,389.60 993.60,389.60 993.16,391.82 992.60,392.60 991.82,393.16 990.82,393.49 989.60,393.60 989.60,406.40 991.82,406.84 992.60,407.40 993.16,408.18 993.49,409.18">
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
    <junction id="cF3" type="traffic_light" x="1000.00" y="600.00" incLanes="cF4_cF3_0 cF4_cF3_1 rE3_cF3_0 rE3_cF3_1 cF2_cF3_0 cF2_cF3_1 cE3_cF3_0 cE3_cF3_1" intLanes=":cF3_0_0 :cF3_1_0 :cF3_1_1 :cF3_20_0 :cF3_21_0 :cF3_5_0 :cF3_6_0 :cF3_6_1 :cF3_22_0 :cF3_23_0 :cF3_10_0 :cF3_11_0 :cF3_11_1 :cF3_24_0 :cF3_25_0 :cF3_15_0 :cF3_16_0 :cF3_16_1 :cF3_26_0 :cF3_27_0" shape="993.60,610.40 1006.40,610.40 1006.84,608.18 1007.40,607.40 1008.18,606.84 1009.18,606.51 1010.40,606.40 1010.40,593.60 1008.18,593.16 1007.40,592.60 1006.84,591.82 1006.51,590.82 1006.40,589.60 993.60,589.60 993.16,591.82 992.60,592.60 991.82,593.16 990.82,593.49 989.60,593.60 989.60,606.40 991.82,606.84 992.60,607.40 993.16,608.18 993.49,609.18">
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
    <junction id="cF4" type="traffic_light" x="1000.00" y="800.00" incLanes="cF5_cF4_0 cF5_cF4_1 rE4_cF4_0 rE4_cF4_1 cF3_cF4_0 cF3_cF4_1 cE4_cF4_0 cE4_cF4_1" intLanes=":cF4_0_0 :cF4_1_0 :cF4_1_1 :cF4_20_0 :cF4_21_0 :cF4_5_0 :cF4_6_0 :cF4_6_1 :cF4_22_0 :cF4_23_0 :cF4_10_0 :cF4_11_0 :cF4_11_1 :cF4_24_0 :cF4_25_0 :cF4_15_0 :cF4_16_0 :cF4_16_1 :cF4_26_0 :cF4_27_0" shape="993.60,810.40 1006.40,810.40 1006.84,808.18 1007.40,807.40 1008.18,806.84 1009.18,806.51 1010.40,806.40 1010.40,793.60 1008.18,793.16 1007.40,792.60 1006.84,791.82 1006.51,790.82 1006.40,789.60 993.60,789.60 993.16,791.82 992.60,792.60 991.82,793.16 990.82,793.49 989.60,793.60 989.60,806.40 991.82,806.84 992.60,807.40 993.16,808.18 993.49,809.18">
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
    <junction id="cF5" type="priority" x="1000.00" y="1000.00" incLanes="cF4_cF5_0 cF4_cF5_1 cE5_cF5_0 cE5_cF5_1" intLanes=":cF5_0_0 :cF5_0_1 :cF5_2_0 :cF5_2_1" shape="1006.40,993.60 993.60,993.60 993.60,1006.40 997.51,1006.04 1000.71,1004.98 1003.20,1003.20 1004.98,1000.71 1006.04,997.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="h1f" type="priority" x="-6000.00" y="400.00" incLanes="s1o_h1f_0 s1o_h1f_1 h1fa_h1f_0" intLanes=":h1f_0_0 :h1f_1_0 :h1f_1_1" shape="-5996.00,406.40 -5996.00,393.60 -5999.03,394.43 -6000.97,395.97 -6002.21,396.56 -6004.00,396.80 -6004.00,403.20 -6000.97,404.03 -5999.03,405.57 -5997.79,406.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="h1fa" type="priority" x="-6200.00" y="400.00" incLanes="h1f_h1fa_0 h1fb_h1fa_0 h1fe_h1fa_0" intLanes=":h1fa_0_0 :h1fa_9_0 :h1fa_10_0 :h1fa_3_0 :h1fa_4_0 :h1fa_5_0 :h1fa_6_0 :h1fa_7_0 :h1fa_11_0" shape="-6192.80,403.20 -6192.80,396.80 -6195.02,396.36 -6195.80,395.80 -6196.36,395.02 -6196.69,394.02 -6196.80,392.80 -6203.20,392.80 -6203.64,395.02 -6204.20,395.80 -6204.98,396.36 -6205.98,396.69 -6207.20,396.80 -6207.20,403.20">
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
    <junction id="h1fb" type="priority" x="-6200.00" y="100.00" incLanes="h1fa_h1fb_0 h1fc_h1fb_0" intLanes=":h1fb_0_0 :h1fb_1_0" shape="-6203.20,103.20 -6196.80,103.20 -6197.51,99.64 -6198.40,98.40 -6199.64,97.51 -6201.24,96.98 -6203.20,96.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1fc" type="priority" x="-6500.00" y="100.00" incLanes="h1fe_h1fc_0 h1fb_h1fc_0" intLanes=":h1fc_0_0 :h1fc_1_0" shape="-6503.20,103.20 -6496.80,103.20 -6496.80,96.80 -6500.36,97.51 -6501.60,98.40 -6502.49,99.64 -6503.02,101.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1fe" type="priority" x="-6500.00" y="400.00" incLanes="h1fa_h1fe_0 h1fc_h1fe_0" intLanes=":h1fe_0_0 :h1fe_1_0" shape="-6496.80,403.20 -6496.80,396.80 -6503.20,396.80 -6502.49,400.36 -6501.60,401.60 -6500.36,402.49 -6498.76,403.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1m" type="priority" x="-2500.00" y="400.00" incLanes="rW2_h1m_0 rW2_h1m_1 h1ma_h1m_0 s1i_h1m_0 s1i_h1m_1" intLanes=":h1m_0_0 :h1m_0_1 :h1m_11_0 :h1m_12_0 :h1m_4_0 :h1m_5_0 :h1m_6_0 :h1m_7_0 :h1m_8_0 :h1m_8_1 :h1m_13_0" shape="-2492.80,406.40 -2492.80,393.60 -2495.02,393.16 -2495.80,392.60 -2496.36,391.82 -2496.69,390.82 -2496.80,389.60 -2503.20,389.60 -2503.64,391.82 -2504.20,392.60 -2504.98,393.16 -2505.98,393.49 -2507.20,393.60 -2507.20,406.40">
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
    <junction id="h1ma" type="priority" x="-2500.00" y="200.00" incLanes="h1m_h1ma_0 h1mb_h1ma_0 h1me_h1ma_0" intLanes=":h1ma_0_0 :h1ma_9_0 :h1ma_10_0 :h1ma_3_0 :h1ma_4_0 :h1ma_5_0 :h1ma_6_0 :h1ma_7_0 :h1ma_11_0" shape="-2503.20,207.20 -2496.80,207.20 -2496.36,204.98 -2495.80,204.20 -2495.02,203.64 -2494.02,203.31 -2492.80,203.20 -2492.80,196.80 -2495.02,196.36 -2495.80,195.80 -2496.36,195.02 -2496.69,194.02 -2496.80,192.80 -2503.20,192.80">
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
    <junction id="h1mb" type="priority" x="-2200.00" y="200.00" incLanes="h1mc_h1mb_0 h1ma_h1mb_0" intLanes=":h1mb_0_0 :h1mb_1_0" shape="-2196.80,196.80 -2203.20,196.80 -2203.20,203.20 -2199.64,202.49 -2198.40,201.60 -2197.51,200.36 -2196.98,198.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1mc" type="priority" x="-2200.00" y="-100.00" incLanes="h1mb_h1mc_0 h1me_h1mc_0" intLanes=":h1mc_0_0 :h1mc_1_0" shape="-2203.20,-96.80 -2196.80,-96.80 -2197.51,-100.36 -2198.40,-101.60 -2199.64,-102.49 -2201.24,-103.02 -2203.20,-103.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1me" type="priority" x="-2500.00" y="-100.00" incLanes="h1ma_h1me_0 h1mc_h1me_0" intLanes=":h1me_0_0 :h1me_1_0" shape="-2503.20,-96.80 -2496.80,-96.80 -2496.80,-103.20 -2500.36,-102.49 -2501.60,-101.60 -2502.49,-100.36 -2503.02,-98.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2f" type="priority" x="7000.00" y="600.00" incLanes="h2fa_h2f_0 s2o_h2f_0 s2o_h2f_1" intLanes=":h2f_0_0 :h2f_0_1 :h2f_2_0" shape="7004.00,603.20 7004.00,596.80 7000.97,595.97 6999.03,594.43 6997.79,593.84 6996.00,593.60 6996.00,606.40 6999.03,605.57 7000.97,604.03 7002.21,603.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="h2fa" type="priority" x="7200.00" y="600.00" incLanes="h2fb_h2fa_0 h2fe_h2fa_0 h2f_h2fa_0" intLanes=":h2fa_0_0 :h2fa_1_0 :h2fa_2_0 :h2fa_3_0 :h2fa_4_0 :h2fa_9_0 :h2fa_6_0 :h2fa_10_0 :h2fa_11_0" shape="7196.80,607.20 7203.20,607.20 7203.64,604.98 7204.20,604.20 7204.98,603.64 7205.98,603.31 7207.20,603.20 7207.20,596.80 7192.80,596.80 7192.80,603.20 7195.02,603.64 7195.80,604.20 7196.36,604.98 7196.69,605.98">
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
    <junction id="h2fb" type="priority" x="7200.00" y="900.00" incLanes="h2fc_h2fb_0 h2fa_h2fb_0" intLanes=":h2fb_0_0 :h2fb_1_0" shape="7203.20,903.20 7203.20,896.80 7196.80,896.80 7197.51,900.36 7198.40,901.60 7199.64,902.49 7201.24,903.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2fc" type="priority" x="7500.00" y="900.00" incLanes="h2fe_h2fc_0 h2fb_h2fc_0" intLanes=":h2fc_0_0 :h2fc_1_0" shape="7503.20,896.80 7496.80,896.80 7496.80,903.20 7500.36,902.49 7501.60,901.60 7502.49,900.36 7503.02,898.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2fe" type="priority" x="7500.00" y="600.00" incLanes="h2fc_h2fe_0 h2fa_h2fe_0" intLanes=":h2fe_0_0 :h2fe_1_0" shape="7496.80,603.20 7503.20,603.20 7502.49,599.64 7501.60,598.40 7500.36,597.51 7498.76,596.98 7496.80,596.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2m" type="priority" x="3500.00" y="600.00" incLanes="h2ma_h2m_0 s2i_h2m_0 s2i_h2m_1 rE3_h2m_0 rE3_h2m_1" intLanes=":h2m_0_0 :h2m_1_0 :h2m_2_0 :h2m_3_0 :h2m_4_0 :h2m_4_1 :h2m_11_0 :h2m_7_0 :h2m_7_1 :h2m_12_0 :h2m_13_0" shape="3496.80,610.40 3503.20,610.40 3503.64,608.18 3504.20,607.40 3504.98,606.84 3505.98,606.51 3507.20,606.40 3507.20,593.60 3492.80,593.60 3492.80,606.40 3495.02,606.84 3495.80,607.40 3496.36,608.18 3496.69,609.18">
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
    <junction id="h2ma" type="priority" x="3500.00" y="800.00" incLanes="h2me_h2ma_0 h2m_h2ma_0 h2mb_h2ma_0" intLanes=":h2ma_0_0 :h2ma_1_0 :h2ma_9_0 :h2ma_3_0 :h2ma_10_0 :h2ma_11_0 :h2ma_6_0 :h2ma_7_0 :h2ma_8_0" shape="3496.80,807.20 3503.20,807.20 3503.20,792.80 3496.80,792.80 3496.36,795.02 3495.80,795.80 3495.02,796.36 3494.02,796.69 3492.80,796.80 3492.80,803.20 3495.02,803.64 3495.80,804.20 3496.36,804.98 3496.69,805.98">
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
    <junction id="h2mb" type="priority" x="3200.00" y="800.00" incLanes="h2mc_h2mb_0 h2ma_h2mb_0" intLanes=":h2mb_0_0 :h2mb_1_0" shape="3196.80,803.20 3203.20,803.20 3203.20,796.80 3199.64,797.51 3198.40,798.40 3197.51,799.64 3196.98,801.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2mc" type="priority" x="3200.00" y="1100.00" incLanes="h2me_h2mc_0 h2mb_h2mc_0" intLanes=":h2mc_0_0 :h2mc_1_0" shape="3203.20,1103.20 3203.20,1096.80 3196.80,1096.80 3197.51,1100.36 3198.40,1101.60 3199.64,1102.49 3201.24,1103.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h2me" type="priority" x="3500.00" y="1100.00" incLanes="h2ma_h2me_0 h2mc_h2me_0" intLanes=":h2me_0_0 :h2me_1_0" shape="3503.20,1096.80 3496.80,1096.80 3496.80,1103.20 3500.36,1102.49 3501.60,1101.60 3502.49,1100.36 3503.02,1098.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3f" type="priority" x="600.00" y="7000.00" incLanes="h3fa_h3f_0 s3o_h3f_0 s3o_h3f_1" intLanes=":h3f_0_0 :h3f_0_1 :h3f_2_0" shape="596.80,7004.00 603.20,7004.00 604.03,7000.97 605.57,6999.03 606.16,6997.79 606.40,6996.00 593.60,6996.00 594.43,6999.03 595.97,7000.97 596.56,7002.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="h3fa" type="priority" x="600.00" y="7200.00" incLanes="h3fe_h3fa_0 h3f_h3fa_0 h3fb_h3fa_0" intLanes=":h3fa_0_0 :h3fa_1_0 :h3fa_9_0 :h3fa_3_0 :h3fa_10_0 :h3fa_11_0 :h3fa_6_0 :h3fa_7_0 :h3fa_8_0" shape="596.80,7207.20 603.20,7207.20 603.20,7192.80 596.80,7192.80 596.36,7195.02 595.80,7195.80 595.02,7196.36 594.02,7196.69 592.80,7196.80 592.80,7203.20 595.02,7203.64 595.80,7204.20 596.36,7204.98 596.69,7205.98">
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
    <junction id="h3fb" type="priority" x="300.00" y="7200.00" incLanes="h3fc_h3fb_0 h3fa_h3fb_0" intLanes=":h3fb_0_0 :h3fb_1_0" shape="296.80,7203.20 303.20,7203.20 303.20,7196.80 299.64,7197.51 298.40,7198.40 297.51,7199.64 296.98,7201.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3fc" type="priority" x="300.00" y="7500.00" incLanes="h3fe_h3fc_0 h3fb_h3fc_0" intLanes=":h3fc_0_0 :h3fc_1_0" shape="303.20,7503.20 303.20,7496.80 296.80,7496.80 297.51,7500.36 298.40,7501.60 299.64,7502.49 301.24,7503.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3fe" type="priority" x="600.00" y="7500.00" incLanes="h3fa_h3fe_0 h3fc_h3fe_0" intLanes=":h3fe_0_0 :h3fe_1_0" shape="603.20,7496.80 596.80,7496.80 596.80,7503.20 600.36,7502.49 601.60,7501.60 602.49,7500.36 603.02,7498.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3m" type="priority" x="600.00" y="3500.00" incLanes="s3i_h3m_0 s3i_h3m_1 rN3_h3m_0 rN3_h3m_1 h3ma_h3m_0" intLanes=":h3m_0_0 :h3m_1_0 :h3m_1_1 :h3m_11_0 :h3m_4_0 :h3m_4_1 :h3m_12_0 :h3m_13_0 :h3m_8_0 :h3m_9_0 :h3m_10_0" shape="593.60,3507.20 606.40,3507.20 606.40,3492.80 593.60,3492.80 593.16,3495.02 592.60,3495.80 591.82,3496.36 590.82,3496.69 589.60,3496.80 589.60,3503.20 591.82,3503.64 592.60,3504.20 593.16,3504.98 593.49,3505.98">
        <request index="0"  response="00000000000" foes="10001000000" cont="0"/>
        <request index="1"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="3"  response="01000110000" foes="01000110000" cont="1"/>
        <request index="4"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="5"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="6"  response="00000000111" foes="11000000111" cont="1"/>
        <request index="7"  response="00000000110" foes="00000000110" cont="1"/>
        <request index="8"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="9"  response="00001110110" foes="00001111110" cont="0"/>
        <request index="10" response="00001000001" foes="00001000001" cont="0"/>
    </junction>
    <junction id="h3ma" type="priority" x="400.00" y="3500.00" incLanes="h3m_h3ma_0 h3mb_h3ma_0 h3me_h3ma_0" intLanes=":h3ma_0_0 :h3ma_9_0 :h3ma_10_0 :h3ma_3_0 :h3ma_4_0 :h3ma_5_0 :h3ma_6_0 :h3ma_7_0 :h3ma_11_0" shape="407.20,3503.20 407.20,3496.80 404.98,3496.36 404.20,3495.80 403.64,3495.02 403.31,3494.02 403.20,3492.80 396.80,3492.80 396.36,3495.02 395.80,3495.80 395.02,3496.36 394.02,3496.69 392.80,3496.80 392.80,3503.20">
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
    <junction id="h3mb" type="priority" x="400.00" y="3200.00" incLanes="h3ma_h3mb_0 h3mc_h3mb_0" intLanes=":h3mb_0_0 :h3mb_1_0" shape="396.80,3203.20 403.20,3203.20 402.49,3199.64 401.60,3198.40 400.36,3197.51 398.76,3196.98 396.80,3196.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3mc" type="priority" x="100.00" y="3200.00" incLanes="h3me_h3mc_0 h3mb_h3mc_0" intLanes=":h3mc_0_0 :h3mc_1_0" shape="96.80,3203.20 103.20,3203.20 103.20,3196.80 99.64,3197.51 98.40,3198.40 97.51,3199.64 96.98,3201.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3me" type="priority" x="100.00" y="3500.00" incLanes="h3ma_h3me_0 h3mc_h3me_0" intLanes=":h3me_0_0 :h3me_1_0" shape="103.20,3503.20 103.20,3496.80 96.80,3496.80 97.51,3500.36 98.40,3501.60 99.64,3502.49 101.24,3503.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4f" type="priority" x="400.00" y="-6000.00" incLanes="s4o_h4f_0 s4o_h4f_1 h4fa_h4f_0" intLanes=":h4f_0_0 :h4f_1_0 :h4f_1_1" shape="393.60,-5996.00 406.40,-5996.00 405.57,-5999.03 404.03,-6000.97 403.44,-6002.21 403.20,-6004.00 396.80,-6004.00 395.97,-6000.97 394.43,-5999.03 393.84,-5997.79">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="h4fa" type="priority" x="400.00" y="-6200.00" incLanes="h4f_h4fa_0 h4fb_h4fa_0 h4fe_h4fa_0" intLanes=":h4fa_0_0 :h4fa_9_0 :h4fa_10_0 :h4fa_3_0 :h4fa_4_0 :h4fa_5_0 :h4fa_6_0 :h4fa_7_0 :h4fa_11_0" shape="396.80,-6192.80 403.20,-6192.80 403.64,-6195.02 404.20,-6195.80 404.98,-6196.36 405.98,-6196.69 407.20,-6196.80 407.20,-6203.20 404.98,-6203.64 404.20,-6204.20 403.64,-6204.98 403.31,-6205.98 403.20,-6207.20 396.80,-6207.20">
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
    <junction id="h4fb" type="priority" x="700.00" y="-6200.00" incLanes="h4fc_h4fb_0 h4fa_h4fb_0" intLanes=":h4fb_0_0 :h4fb_1_0" shape="703.20,-6203.20 696.80,-6203.20 696.80,-6196.80 700.36,-6197.51 701.60,-6198.40 702.49,-6199.64 703.02,-6201.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4fc" type="priority" x="700.00" y="-6500.00" incLanes="h4fb_h4fc_0 h4fe_h4fc_0" intLanes=":h4fc_0_0 :h4fc_1_0" shape="696.80,-6496.80 703.20,-6496.80 702.49,-6500.36 701.60,-6501.60 700.36,-6502.49 698.76,-6503.02 696.80,-6503.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4fe" type="priority" x="400.00" y="-6500.00" incLanes="h4fa_h4fe_0 h4fc_h4fe_0" intLanes=":h4fe_0_0 :h4fe_1_0" shape="396.80,-6496.80 403.20,-6496.80 403.20,-6503.20 399.64,-6502.49 398.40,-6501.60 397.51,-6500.36 396.98,-6498.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4m" type="priority" x="400.00" y="-2500.00" incLanes="rS2_h4m_0 rS2_h4m_1 h4ma_h4m_0 s4i_h4m_0 s4i_h4m_1" intLanes=":h4m_0_0 :h4m_0_1 :h4m_11_0 :h4m_12_0 :h4m_4_0 :h4m_5_0 :h4m_6_0 :h4m_7_0 :h4m_8_0 :h4m_8_1 :h4m_13_0" shape="393.60,-2492.80 406.40,-2492.80 406.84,-2495.02 407.40,-2495.80 408.18,-2496.36 409.18,-2496.69 410.40,-2496.80 410.40,-2503.20 408.18,-2503.64 407.40,-2504.20 406.84,-2504.98 406.51,-2505.98 406.40,-2507.20 393.60,-2507.20">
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
    <junction id="h4ma" type="priority" x="600.00" y="-2500.00" incLanes="h4mb_h4ma_0 h4me_h4ma_0 h4m_h4ma_0" intLanes=":h4ma_0_0 :h4ma_1_0 :h4ma_2_0 :h4ma_3_0 :h4ma_4_0 :h4ma_9_0 :h4ma_6_0 :h4ma_10_0 :h4ma_11_0" shape="596.80,-2492.80 603.20,-2492.80 603.64,-2495.02 604.20,-2495.80 604.98,-2496.36 605.98,-2496.69 607.20,-2496.80 607.20,-2503.20 592.80,-2503.20 592.80,-2496.80 595.02,-2496.36 595.80,-2495.80 596.36,-2495.02 596.69,-2494.02">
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
    <junction id="h4mb" type="priority" x="600.00" y="-2200.00" incLanes="h4mc_h4mb_0 h4ma_h4mb_0" intLanes=":h4mb_0_0 :h4mb_1_0" shape="603.20,-2196.80 603.20,-2203.20 596.80,-2203.20 597.51,-2199.64 598.40,-2198.40 599.64,-2197.51 601.24,-2196.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4mc" type="priority" x="900.00" y="-2200.00" incLanes="h4me_h4mc_0 h4mb_h4mc_0" intLanes=":h4mc_0_0 :h4mc_1_0" shape="903.20,-2203.20 896.80,-2203.20 896.80,-2196.80 900.36,-2197.51 901.60,-2198.40 902.49,-2199.64 903.02,-2201.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4me" type="priority" x="900.00" y="-2500.00" incLanes="h4mc_h4me_0 h4ma_h4me_0" intLanes=":h4me_0_0 :h4me_1_0" shape="896.80,-2496.80 903.20,-2496.80 902.49,-2500.36 901.60,-2501.60 900.36,-2502.49 898.76,-2503.02 896.80,-2503.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNE" type="priority" x="3100.00" y="3100.00" incLanes="hdNEa_hdNE_0 rNE_hdNE_0 rNE_hdNE_1" intLanes=":hdNE_0_0 :hdNE_0_1 :hdNE_2_0" shape="3100.57,3105.09 3105.09,3100.57 3103.53,3097.84 3103.25,3095.38 3102.79,3094.08 3101.70,3092.65 3092.65,3101.70 3095.38,3103.25 3097.84,3103.53 3099.13,3103.99">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hdNEa" type="priority" x="3241.42" y="3241.42" incLanes="hdNEe_hdNEa_0 hdNE_hdNEa_0 hdNEb_hdNEa_0" intLanes=":hdNEa_0_0 :hdNEa_1_0 :hdNEa_9_0 :hdNEa_3_0 :hdNEa_10_0 :hdNEa_11_0 :hdNEa_6_0 :hdNEa_7_0 :hdNEa_8_0" shape="3244.25,3248.77 3248.77,3244.25 3238.59,3234.07 3234.07,3238.59 3235.32,3240.48 3235.48,3241.42 3235.32,3242.36 3234.85,3243.31 3234.07,3244.25 3238.59,3248.77 3240.48,3247.52 3241.42,3247.36 3242.36,3247.52 3243.31,3247.99">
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
    <junction id="hdNEb" type="priority" x="3029.29" y="3453.55" incLanes="hdNEc_hdNEb_0 hdNEa_hdNEb_0" intLanes=":hdNEb_0_0 :hdNEb_1_0" shape="3029.29,3458.08 3033.82,3453.55 3029.29,3449.02 3027.28,3452.04 3027.03,3453.55 3027.28,3455.06 3028.03,3456.57">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNEc" type="priority" x="3241.42" y="3665.68" incLanes="hdNEe_hdNEc_0 hdNEb_hdNEc_0" intLanes=":hdNEc_0_0 :hdNEc_1_0" shape="3245.95,3665.68 3241.42,3661.15 3236.89,3665.68 3239.91,3667.69 3241.42,3667.94 3242.93,3667.69 3244.44,3666.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNEe" type="priority" x="3453.55" y="3453.55" incLanes="hdNEa_hdNEe_0 hdNEc_hdNEe_0" intLanes=":hdNEe_0_0 :hdNEe_1_0" shape="3453.55,3449.02 3449.02,3453.55 3453.55,3458.08 3455.56,3455.06 3455.81,3453.55 3455.56,3452.04 3454.81,3450.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNW" type="priority" x="-2100.00" y="3100.00" incLanes="rNW_hdNW_0 rNW_hdNW_1 hdNWa_hdNW_0" intLanes=":hdNW_0_0 :hdNW_1_0 :hdNW_1_1" shape="-2092.65,3101.70 -2101.70,3092.65 -2103.25,3095.38 -2103.53,3097.84 -2103.99,3099.13 -2105.09,3100.57 -2100.57,3105.09 -2097.84,3103.53 -2095.38,3103.25 -2094.08,3102.79">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hdNWa" type="priority" x="-2241.42" y="3241.42" incLanes="hdNW_hdNWa_0 hdNWb_hdNWa_0 hdNWe_hdNWa_0" intLanes=":hdNWa_0_0 :hdNWa_9_0 :hdNWa_10_0 :hdNWa_3_0 :hdNWa_4_0 :hdNWa_5_0 :hdNWa_6_0 :hdNWa_7_0 :hdNWa_11_0" shape="-2234.07,3238.59 -2238.59,3234.07 -2240.48,3235.32 -2241.42,3235.48 -2242.36,3235.32 -2243.31,3234.85 -2244.25,3234.07 -2248.77,3238.59 -2247.52,3240.48 -2247.36,3241.42 -2247.52,3242.36 -2247.99,3243.31 -2248.77,3244.25 -2244.25,3248.77">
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
    <junction id="hdNWb" type="priority" x="-2453.55" y="3029.29" incLanes="hdNWa_hdNWb_0 hdNWc_hdNWb_0" intLanes=":hdNWb_0_0 :hdNWb_1_0" shape="-2453.55,3033.82 -2449.02,3029.29 -2452.04,3027.28 -2453.55,3027.03 -2455.06,3027.28 -2456.57,3028.03 -2458.08,3029.29">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNWc" type="priority" x="-2665.68" y="3241.42" incLanes="hdNWe_hdNWc_0 hdNWb_hdNWc_0" intLanes=":hdNWc_0_0 :hdNWc_1_0" shape="-2665.68,3245.95 -2661.15,3241.42 -2665.68,3236.89 -2667.69,3239.91 -2667.94,3241.42 -2667.69,3242.93 -2666.94,3244.44">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdNWe" type="priority" x="-2453.55" y="3453.55" incLanes="hdNWa_hdNWe_0 hdNWc_hdNWe_0" intLanes=":hdNWe_0_0 :hdNWe_1_0" shape="-2449.02,3453.55 -2453.55,3449.02 -2458.08,3453.55 -2455.06,3455.56 -2453.55,3455.81 -2452.04,3455.56 -2450.53,3454.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSE" type="priority" x="3100.00" y="-2100.00" incLanes="hdSEa_hdSE_0 rSE_hdSE_0 rSE_hdSE_1" intLanes=":hdSE_0_0 :hdSE_0_1 :hdSE_2_0" shape="3105.09,-2100.57 3100.57,-2105.09 3097.84,-2103.53 3095.38,-2103.25 3094.08,-2102.79 3092.65,-2101.70 3101.70,-2092.65 3103.25,-2095.38 3103.53,-2097.84 3103.99,-2099.13">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hdSEa" type="priority" x="3241.42" y="-2241.42" incLanes="hdSEb_hdSEa_0 hdSEe_hdSEa_0 hdSE_hdSEa_0" intLanes=":hdSEa_0_0 :hdSEa_1_0 :hdSEa_2_0 :hdSEa_3_0 :hdSEa_4_0 :hdSEa_9_0 :hdSEa_6_0 :hdSEa_10_0 :hdSEa_11_0" shape="3244.25,-2234.07 3248.77,-2238.59 3247.52,-2240.48 3247.36,-2241.42 3247.52,-2242.36 3247.99,-2243.31 3248.77,-2244.25 3244.25,-2248.77 3234.07,-2238.59 3238.59,-2234.07 3240.48,-2235.32 3241.42,-2235.48 3242.36,-2235.32 3243.31,-2234.85">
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
    <junction id="hdSEb" type="priority" x="3453.55" y="-2029.29" incLanes="hdSEc_hdSEb_0 hdSEa_hdSEb_0" intLanes=":hdSEb_0_0 :hdSEb_1_0" shape="3458.08,-2029.29 3453.55,-2033.82 3449.02,-2029.29 3452.04,-2027.28 3453.55,-2027.03 3455.06,-2027.28 3456.57,-2028.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSEc" type="priority" x="3665.68" y="-2241.42" incLanes="hdSEe_hdSEc_0 hdSEb_hdSEc_0" intLanes=":hdSEc_0_0 :hdSEc_1_0" shape="3665.68,-2245.95 3661.15,-2241.42 3665.68,-2236.89 3667.69,-2239.91 3667.94,-2241.42 3667.69,-2242.93 3666.94,-2244.44">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSEe" type="priority" x="3453.55" y="-2453.55" incLanes="hdSEc_hdSEe_0 hdSEa_hdSEe_0" intLanes=":hdSEe_0_0 :hdSEe_1_0" shape="3453.55,-2449.02 3458.08,-2453.55 3455.06,-2455.56 3453.55,-2455.81 3452.04,-2455.56 3450.53,-2454.81 3449.02,-2453.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSW" type="priority" x="-2100.00" y="-2100.00" incLanes="rSW_hdSW_0 rSW_hdSW_1 hdSWa_hdSW_0" intLanes=":hdSW_0_0 :hdSW_1_0 :hdSW_1_1" shape="-2101.70,-2092.65 -2092.65,-2101.70 -2095.38,-2103.25 -2097.84,-2103.53 -2099.13,-2103.99 -2100.57,-2105.09 -2105.09,-2100.57 -2103.53,-2097.84 -2103.25,-2095.38 -2102.79,-2094.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="hdSWa" type="priority" x="-2241.42" y="-2241.42" incLanes="hdSW_hdSWa_0 hdSWb_hdSWa_0 hdSWe_hdSWa_0" intLanes=":hdSWa_0_0 :hdSWa_9_0 :hdSWa_10_0 :hdSWa_3_0 :hdSWa_4_0 :hdSWa_5_0 :hdSWa_6_0 :hdSWa_7_0 :hdSWa_11_0" shape="-2238.59,-2234.07 -2234.07,-2238.59 -2235.32,-2240.48 -2235.48,-2241.42 -2235.32,-2242.36 -2234.85,-2243.31 -2234.07,-2244.25 -2238.59,-2248.77 -2240.48,-2247.52 -2241.42,-2247.36 -2242.36,-2247.52 -2243.31,-2247.99 -2244.25,-2248.77 -2248.77,-2244.25">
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
    <junction id="hdSWb" type="priority" x="-2029.29" y="-2453.55" incLanes="hdSWc_hdSWb_0 hdSWa_hdSWb_0" intLanes=":hdSWb_0_0 :hdSWb_1_0" shape="-2029.29,-2458.08 -2033.82,-2453.55 -2029.29,-2449.02 -2027.28,-2452.04 -2027.03,-2453.55 -2027.28,-2455.06 -2028.03,-2456.57">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSWc" type="priority" x="-2241.42" y="-2665.68" incLanes="hdSWb_hdSWc_0 hdSWe_hdSWc_0" intLanes=":hdSWc_0_0 :hdSWc_1_0" shape="-2241.42,-2661.15 -2236.89,-2665.68 -2239.91,-2667.69 -2241.42,-2667.94 -2242.93,-2667.69 -2244.44,-2666.94 -2245.95,-2665.68">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hdSWe" type="priority" x="-2453.55" y="-2453.55" incLanes="hdSWa_hdSWe_0 hdSWc_hdSWe_0" intLanes=":hdSWe_0_0 :hdSWe_1_0" shape="-2453.55,-2449.02 -2449.02,-2453.55 -2453.55,-2458.08 -2455.56,-2455.06 -2455.81,-2453.55 -2455.56,-2452.04 -2454.81,-2450.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="rE1" type="traffic_light" x="1600.00" y="200.00" incLanes="rE2_rE1_0 rE2_rE1_1 rSE_rE1_0 rSE_rE1_1 cF1_rE1_0 cF1_rE1_1" intLanes=":rE1_0_0 :rE1_1_0 :rE1_1_1 :rE1_12_0 :rE1_4_0 :rE1_4_1 :rE1_13_0 :rE1_14_0 :rE1_8_0 :rE1_8_1 :rE1_10_0 :rE1_15_0" shape="1593.60,210.40 1606.40,210.40 1606.40,189.60 1593.60,189.60 1593.16,191.82 1592.60,192.60 1591.82,193.16 1590.82,193.49 1589.60,193.60 1589.60,206.40 1591.82,206.84 1592.60,207.40 1593.16,208.18 1593.49,209.18">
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
    <junction id="rE2" type="traffic_light" x="1600.00" y="400.00" incLanes="rE3_rE2_0 rE3_rE2_1 rE1_rE2_0 rE1_rE2_1 cF2_rE2_0 cF2_rE2_1" intLanes=":rE2_0_0 :rE2_1_0 :rE2_1_1 :rE2_12_0 :rE2_4_0 :rE2_4_1 :rE2_13_0 :rE2_14_0 :rE2_8_0 :rE2_8_1 :rE2_10_0 :rE2_15_0" shape="1593.60,410.40 1606.40,410.40 1606.40,389.60 1593.60,389.60 1593.16,391.82 1592.60,392.60 1591.82,393.16 1590.82,393.49 1589.60,393.60 1589.60,406.40 1591.82,406.84 1592.60,407.40 1593.16,408.18 1593.49,409.18">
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
    <junction id="rE3" type="traffic_light" x="1600.00" y="600.00" incLanes="rE4_rE3_0 rE4_rE3_1 h2m_rE3_0 h2m_rE3_1 rE2_rE3_0 rE2_rE3_1 cF3_rE3_0 cF3_rE3_1" intLanes=":rE3_0_0 :rE3_1_0 :rE3_1_1 :rE3_20_0 :rE3_21_0 :rE3_5_0 :rE3_6_0 :rE3_6_1 :rE3_22_0 :rE3_23_0 :rE3_10_0 :rE3_11_0 :rE3_11_1 :rE3_24_0 :rE3_25_0 :rE3_15_0 :rE3_16_0 :rE3_16_1 :rE3_26_0 :rE3_27_0" shape="1593.60,610.40 1606.40,610.40 1606.84,608.18 1607.40,607.40 1608.18,606.84 1609.18,606.51 1610.40,606.40 1610.40,593.60 1608.18,593.16 1607.40,592.60 1606.84,591.82 1606.51,590.82 1606.40,589.60 1593.60,589.60 1593.16,591.82 1592.60,592.60 1591.82,593.16 1590.82,593.49 1589.60,593.60 1589.60,606.40 1591.82,606.84 1592.60,607.40 1593.16,608.18 1593.49,609.18">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="rE4" type="traffic_light" x="1600.00" y="800.00" incLanes="rNE_rE4_0 rNE_rE4_1 rE3_rE4_0 rE3_rE4_1 cF4_rE4_0 cF4_rE4_1" intLanes=":rE4_0_0 :rE4_1_0 :rE4_1_1 :rE4_12_0 :rE4_4_0 :rE4_4_1 :rE4_13_0 :rE4_14_0 :rE4_8_0 :rE4_8_1 :rE4_10_0 :rE4_15_0" shape="1593.60,810.40 1606.40,810.40 1606.40,789.60 1593.60,789.60 1593.16,791.82 1592.60,792.60 1591.82,793.16 1590.82,793.49 1589.60,793.60 1589.60,806.40 1591.82,806.84 1592.60,807.40 1593.16,808.18 1593.49,809.18">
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
    <junction id="rN1" type="traffic_light" x="200.00" y="1600.00" incLanes="rN2_rN1_0 rN2_rN1_1 cB5_rN1_0 cB5_rN1_1 rNW_rN1_0 rNW_rN1_1" intLanes=":rN1_0_0 :rN1_0_1 :rN1_12_0 :rN1_13_0 :rN1_4_0 :rN1_4_1 :rN1_6_0 :rN1_14_0 :rN1_8_0 :rN1_9_0 :rN1_9_1 :rN1_15_0" shape="210.40,1606.40 210.40,1593.60 208.18,1593.16 207.40,1592.60 206.84,1591.82 206.51,1590.82 206.40,1589.60 193.60,1589.60 193.16,1591.82 192.60,1592.60 191.82,1593.16 190.82,1593.49 189.60,1593.60 189.60,1606.40">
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
    <junction id="rN2" type="traffic_light" x="400.00" y="1600.00" incLanes="rN3_rN2_0 rN3_rN2_1 cC5_rN2_0 cC5_rN2_1 rN1_rN2_0 rN1_rN2_1" intLanes=":rN2_0_0 :rN2_0_1 :rN2_12_0 :rN2_13_0 :rN2_4_0 :rN2_4_1 :rN2_6_0 :rN2_14_0 :rN2_8_0 :rN2_9_0 :rN2_9_1 :rN2_15_0" shape="410.40,1606.40 410.40,1593.60 408.18,1593.16 407.40,1592.60 406.84,1591.82 406.51,1590.82 406.40,1589.60 393.60,1589.60 393.16,1591.82 392.60,1592.60 391.82,1593.16 390.82,1593.49 389.60,1593.60 389.60,1606.40">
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
    <junction id="rN3" type="traffic_light" x="600.00" y="1600.00" incLanes="h3m_rN3_0 h3m_rN3_1 rN4_rN3_0 rN4_rN3_1 cD5_rN3_0 cD5_rN3_1 rN2_rN3_0 rN2_rN3_1" intLanes=":rN3_0_0 :rN3_1_0 :rN3_1_1 :rN3_20_0 :rN3_21_0 :rN3_5_0 :rN3_6_0 :rN3_6_1 :rN3_22_0 :rN3_23_0 :rN3_10_0 :rN3_11_0 :rN3_11_1 :rN3_24_0 :rN3_25_0 :rN3_15_0 :rN3_16_0 :rN3_16_1 :rN3_26_0 :rN3_27_0" shape="593.60,1610.40 606.40,1610.40 606.84,1608.18 607.40,1607.40 608.18,1606.84 609.18,1606.51 610.40,1606.40 610.40,1593.60 608.18,1593.16 607.40,1592.60 606.84,1591.82 606.51,1590.82 606.40,1589.60 593.60,1589.60 593.16,1591.82 592.60,1592.60 591.82,1593.16 590.82,1593.49 589.60,1593.60 589.60,1606.40 591.82,1606.84 592.60,1607.40 593.16,1608.18 593.49,1609.18">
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
    <junction id="rN4" type="traffic_light" x="800.00" y="1600.00" incLanes="rNE_rN4_0 rNE_rN4_1 cE5_rN4_0 cE5_rN4_1 rN3_rN4_0 rN3_rN4_1" intLanes=":rN4_0_0 :rN4_0_1 :rN4_12_0 :rN4_13_0 :rN4_4_0 :rN4_4_1 :rN4_6_0 :rN4_14_0 :rN4_8_0 :rN4_9_0 :rN4_9_1 :rN4_15_0" shape="810.40,1606.40 810.40,1593.60 808.18,1593.16 807.40,1592.60 806.84,1591.82 806.51,1590.82 806.40,1589.60 793.60,1589.60 793.16,1591.82 792.60,1592.60 791.82,1593.16 790.82,1593.49 789.60,1593.60 789.60,1606.40">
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
    <junction id="rNE" type="traffic_light" x="1600.00" y="1600.00" incLanes="hdNE_rNE_0 hdNE_rNE_1 rE4_rNE_0 rE4_rNE_1 rN4_rNE_0 rN4_rNE_1" intLanes=":rNE_0_0 :rNE_0_1 :rNE_2_0 :rNE_12_0 :rNE_4_0 :rNE_4_1 :rNE_13_0 :rNE_14_0 :rNE_8_0 :rNE_9_0 :rNE_9_1 :rNE_15_0" shape="1600.18,1609.23 1609.23,1600.18 1607.66,1597.75 1607.11,1596.12 1606.71,1594.22 1606.48,1592.05 1606.40,1589.60 1593.60,1589.60 1593.16,1591.82 1592.60,1592.60 1591.82,1593.16 1590.82,1593.49 1589.60,1593.60 1589.60,1606.40 1592.02,1606.34 1593.92,1606.27 1595.49,1606.36 1596.93,1606.77 1598.43,1607.67">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011011000000" cont="0"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="000000000111" foes="111000000111" cont="1"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000001110100" foes="000001111100" cont="0"/>
        <request index="10" response="000001110100" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="rNW" type="traffic_light" x="-600.00" y="1600.00" incLanes="rN1_rNW_0 rN1_rNW_1 rW4_rNW_0 rW4_rNW_1 hdNW_rNW_0 hdNW_rNW_1" intLanes=":rNW_0_0 :rNW_0_1 :rNW_12_0 :rNW_13_0 :rNW_4_0 :rNW_5_0 :rNW_5_1 :rNW_14_0 :rNW_8_0 :rNW_8_1 :rNW_10_0 :rNW_15_0" shape="-589.60,1606.40 -589.60,1593.60 -591.82,1593.16 -592.60,1592.60 -593.16,1591.82 -593.49,1590.82 -593.60,1589.60 -606.40,1589.60 -606.48,1592.05 -606.71,1594.22 -607.11,1596.12 -607.66,1597.75 -608.36,1599.10 -609.23,1600.18 -600.18,1609.23 -598.43,1607.67 -596.93,1606.77 -595.49,1606.36 -593.92,1606.27 -592.02,1606.34">
        <request index="0"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="1"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="010000000111" foes="110000000111" cont="0"/>
        <request index="6"  response="010000000111" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000000000000" foes="000001101100" cont="0"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="rS1" type="traffic_light" x="200.00" y="-600.00" incLanes="cB0_rS1_0 cB0_rS1_1 rS2_rS1_0 rS2_rS1_1 rSW_rS1_0 rSW_rS1_1" intLanes=":rS1_0_0 :rS1_0_1 :rS1_2_0 :rS1_12_0 :rS1_4_0 :rS1_5_0 :rS1_5_1 :rS1_13_0 :rS1_8_0 :rS1_8_1 :rS1_14_0 :rS1_15_0" shape="193.60,-589.60 206.40,-589.60 206.84,-591.82 207.40,-592.60 208.18,-593.16 209.18,-593.49 210.40,-593.60 210.40,-606.40 189.60,-606.40 189.60,-593.60 191.82,-593.16 192.60,-592.60 193.16,-591.82 193.49,-590.82">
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
    <junction id="rS2" type="traffic_light" x="400.00" y="-600.00" incLanes="cC0_rS2_0 cC0_rS2_1 rS3_rS2_0 rS3_rS2_1 h4m_rS2_0 h4m_rS2_1 rS1_rS2_0 rS1_rS2_1" intLanes=":rS2_0_0 :rS2_1_0 :rS2_1_1 :rS2_20_0 :rS2_21_0 :rS2_5_0 :rS2_6_0 :rS2_6_1 :rS2_22_0 :rS2_23_0 :rS2_10_0 :rS2_11_0 :rS2_11_1 :rS2_24_0 :rS2_25_0 :rS2_15_0 :rS2_16_0 :rS2_16_1 :rS2_26_0 :rS2_27_0" shape="393.60,-589.60 406.40,-589.60 406.84,-591.82 407.40,-592.60 408.18,-593.16 409.18,-593.49 410.40,-593.60 410.40,-606.40 408.18,-606.84 407.40,-607.40 406.84,-608.18 406.51,-609.18 406.40,-610.40 393.60,-610.40 393.16,-608.18 392.60,-607.40 391.82,-606.84 390.82,-606.51 389.60,-606.40 389.60,-593.60 391.82,-593.16 392.60,-592.60 393.16,-591.82 393.49,-590.82">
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
    <junction id="rS3" type="traffic_light" x="600.00" y="-600.00" incLanes="cD0_rS3_0 cD0_rS3_1 rS4_rS3_0 rS4_rS3_1 rS2_rS3_0 rS2_rS3_1" intLanes=":rS3_0_0 :rS3_0_1 :rS3_2_0 :rS3_12_0 :rS3_4_0 :rS3_5_0 :rS3_5_1 :rS3_13_0 :rS3_8_0 :rS3_8_1 :rS3_14_0 :rS3_15_0" shape="593.60,-589.60 606.40,-589.60 606.84,-591.82 607.40,-592.60 608.18,-593.16 609.18,-593.49 610.40,-593.60 610.40,-606.40 589.60,-606.40 589.60,-593.60 591.82,-593.16 592.60,-592.60 593.16,-591.82 593.49,-590.82">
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
    <junction id="rS4" type="traffic_light" x="800.00" y="-600.00" incLanes="cE0_rS4_0 cE0_rS4_1 rSE_rS4_0 rSE_rS4_1 rS3_rS4_0 rS3_rS4_1" intLanes=":rS4_0_0 :rS4_0_1 :rS4_2_0 :rS4_12_0 :rS4_4_0 :rS4_5_0 :rS4_5_1 :rS4_13_0 :rS4_8_0 :rS4_8_1 :rS4_14_0 :rS4_15_0" shape="793.60,-589.60 806.40,-589.60 806.84,-591.82 807.40,-592.60 808.18,-593.16 809.18,-593.49 810.40,-593.60 810.40,-606.40 789.60,-606.40 789.60,-593.60 791.82,-593.16 792.60,-592.60 793.16,-591.82 793.49,-590.82">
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
    <junction id="rSE" type="traffic_light" x="1600.00" y="-600.00" incLanes="rE1_rSE_0 rE1_rSE_1 hdSE_rSE_0 hdSE_rSE_1 rS4_rSE_0 rS4_rSE_1" intLanes=":rSE_0_0 :rSE_1_0 :rSE_1_1 :rSE_12_0 :rSE_4_0 :rSE_4_1 :rSE_13_0 :rSE_14_0 :rSE_8_0 :rSE_8_1 :rSE_10_0 :rSE_15_0" shape="1593.60,-589.60 1606.40,-589.60 1606.34,-592.02 1606.27,-593.92 1606.36,-595.49 1606.77,-596.93 1607.67,-598.43 1609.23,-600.18 1600.18,-609.23 1598.43,-607.67 1596.93,-606.77 1595.49,-606.36 1593.92,-606.27 1592.02,-606.34 1589.60,-606.40 1589.60,-593.60 1591.82,-593.16 1592.60,-592.60 1593.16,-591.82 1593.49,-590.82">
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
    <junction id="rSW" type="traffic_light" x="-600.00" y="-600.00" incLanes="rW1_rSW_0 rW1_rSW_1 rS1_rSW_0 rS1_rSW_1 hdSW_rSW_0 hdSW_rSW_1" intLanes=":rSW_0_0 :rSW_0_1 :rSW_12_0 :rSW_13_0 :rSW_4_0 :rSW_5_0 :rSW_5_1 :rSW_14_0 :rSW_8_0 :rSW_8_1 :rSW_10_0 :rSW_15_0" shape="-606.40,-589.60 -593.60,-589.60 -593.16,-591.82 -592.60,-592.60 -591.82,-593.16 -590.82,-593.49 -589.60,-593.60 -589.60,-606.40 -592.02,-606.34 -593.92,-606.27 -595.49,-606.36 -596.93,-606.77 -598.43,-607.67 -600.18,-609.23 -609.23,-600.18 -607.67,-598.43 -606.77,-596.93 -606.36,-595.49 -606.27,-593.92 -606.34,-592.02">
        <request index="0"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="1"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="010000000111" foes="110000000111" cont="0"/>
        <request index="6"  response="010000000111" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000000000000" foes="000001101100" cont="0"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="rW1" type="traffic_light" x="-600.00" y="200.00" incLanes="rW2_rW1_0 rW2_rW1_1 cA1_rW1_0 cA1_rW1_1 rSW_rW1_0 rSW_rW1_1" intLanes=":rW1_0_0 :rW1_0_1 :rW1_12_0 :rW1_13_0 :rW1_4_0 :rW1_4_1 :rW1_6_0 :rW1_14_0 :rW1_8_0 :rW1_9_0 :rW1_9_1 :rW1_15_0" shape="-606.40,210.40 -593.60,210.40 -593.16,208.18 -592.60,207.40 -591.82,206.84 -590.82,206.51 -589.60,206.40 -589.60,193.60 -591.82,193.16 -592.60,192.60 -593.16,191.82 -593.49,190.82 -593.60,189.60 -606.40,189.60">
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
    <junction id="rW2" type="traffic_light" x="-600.00" y="400.00" incLanes="rW3_rW2_0 rW3_rW2_1 cA2_rW2_0 cA2_rW2_1 rW1_rW2_0 rW1_rW2_1 h1m_rW2_0 h1m_rW2_1" intLanes=":rW2_0_0 :rW2_1_0 :rW2_1_1 :rW2_20_0 :rW2_21_0 :rW2_5_0 :rW2_6_0 :rW2_6_1 :rW2_22_0 :rW2_23_0 :rW2_10_0 :rW2_11_0 :rW2_11_1 :rW2_24_0 :rW2_25_0 :rW2_15_0 :rW2_16_0 :rW2_16_1 :rW2_26_0 :rW2_27_0" shape="-606.40,410.40 -593.60,410.40 -593.16,408.18 -592.60,407.40 -591.82,406.84 -590.82,406.51 -589.60,406.40 -589.60,393.60 -591.82,393.16 -592.60,392.60 -593.16,391.82 -593.49,390.82 -593.60,389.60 -606.40,389.60 -606.84,391.82 -607.40,392.60 -608.18,393.16 -609.18,393.49 -610.40,393.60 -610.40,406.40 -608.18,406.84 -607.40,407.40 -606.84,408.18 -606.51,409.18">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="rW3" type="traffic_light" x="-600.00" y="600.00" incLanes="rW4_rW3_0 rW4_rW3_1 cA3_rW3_0 cA3_rW3_1 rW2_rW3_0 rW2_rW3_1" intLanes=":rW3_0_0 :rW3_0_1 :rW3_12_0 :rW3_13_0 :rW3_4_0 :rW3_4_1 :rW3_6_0 :rW3_14_0 :rW3_8_0 :rW3_9_0 :rW3_9_1 :rW3_15_0" shape="-606.40,610.40 -593.60,610.40 -593.16,608.18 -592.60,607.40 -591.82,606.84 -590.82,606.51 -589.60,606.40 -589.60,593.60 -591.82,593.16 -592.60,592.60 -593.16,591.82 -593.49,590.82 -593.60,589.60 -606.40,589.60">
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
    <junction id="rW4" type="traffic_light" x="-600.00" y="800.00" incLanes="rNW_rW4_0 rNW_rW4_1 cA4_rW4_0 cA4_rW4_1 rW3_rW4_0 rW3_rW4_1" intLanes=":rW4_0_0 :rW4_0_1 :rW4_12_0 :rW4_13_0 :rW4_4_0 :rW4_4_1 :rW4_6_0 :rW4_14_0 :rW4_8_0 :rW4_9_0 :rW4_9_1 :rW4_15_0" shape="-606.40,810.40 -593.60,810.40 -593.16,808.18 -592.60,807.40 -591.82,806.84 -590.82,806.51 -589.60,806.40 -589.60,793.60 -591.82,793.16 -592.60,792.60 -593.16,791.82 -593.49,790.82 -593.60,789.60 -606.40,789.60">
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
    <junction id="s1i" type="priority" x="-3700.00" y="400.00" incLanes="h1m_s1i_0 h1m_s1i_1 s1ol0b_s1i_0 s1o_s1i_0 s1o_s1i_1 s1ol1b_s1i_0" intLanes=":s1i_0_0 :s1i_0_1 :s1i_10_0 :s1i_3_0 :s1i_4_0 :s1i_5_0 :s1i_5_1 :s1i_11_0 :s1i_8_0 :s1i_9_0" shape="-3694.76,406.40 -3694.76,393.60 -3697.16,393.07 -3698.16,392.40 -3699.03,391.46 -3699.76,390.26 -3700.36,388.79 -3703.40,389.81 -3703.51,391.91 -3704.29,392.65 -3705.55,393.18 -3707.29,393.49 -3709.51,393.60 -3709.51,406.40 -3707.42,406.82 -3706.82,407.35 -3706.51,408.09 -3706.50,409.04 -3706.77,410.19 -3703.74,411.21 -3702.03,408.54 -3700.69,407.60 -3699.03,406.93 -3697.06,406.53">
        <request index="0" response="0000000000" foes="1110010000" cont="0"/>
        <request index="1" response="0000000000" foes="1110010000" cont="0"/>
        <request index="2" response="1001100000" foes="1001100000" cont="1"/>
        <request index="3" response="0001100000" foes="0001100000" cont="0"/>
        <request index="4" response="0001100011" foes="0011100011" cont="0"/>
        <request index="5" response="0000000000" foes="1000011100" cont="0"/>
        <request index="6" response="0000000000" foes="1000011100" cont="0"/>
        <request index="7" response="0000010011" foes="0000010011" cont="1"/>
        <request index="8" response="0000000011" foes="0000000011" cont="0"/>
        <request index="9" response="0001100011" foes="0001100111" cont="0"/>
    </junction>
    <junction id="s1o" type="priority" x="-4300.00" y="400.00" incLanes="s1i_s1o_0 s1i_s1o_1 h1f_s1o_0 h1f_s1o_1" intLanes=":s1o_0_0 :s1o_1_0 :s1o_1_1 :s1o_10_0 :s1o_11_0 :s1o_5_0 :s1o_6_0 :s1o_6_1 :s1o_12_0 :s1o_13_0" shape="-4296.26,411.21 -4293.23,410.19 -4293.49,408.09 -4293.18,407.35 -4292.58,406.82 -4291.68,406.51 -4290.49,406.40 -4290.49,393.60 -4292.71,393.49 -4294.45,393.18 -4295.71,392.65 -4296.49,391.91 -4296.78,390.96 -4296.60,389.81 -4299.64,388.79 -4300.97,391.46 -4301.84,392.40 -4302.84,393.07 -4303.97,393.47 -4305.24,393.60 -4305.24,406.40 -4302.94,406.53 -4300.97,406.93 -4299.31,407.60 -4297.97,408.54 -4296.96,409.74">
        <request index="0" response="0000000000" foes="0100000000" cont="0"/>
        <request index="1" response="0000000000" foes="1100000000" cont="0"/>
        <request index="2" response="0000000000" foes="1100000000" cont="0"/>
        <request index="3" response="0011100000" foes="0011100000" cont="1"/>
        <request index="4" response="0011000000" foes="0011000000" cont="1"/>
        <request index="5" response="0000000000" foes="0000001000" cont="0"/>
        <request index="6" response="0000000000" foes="0000011000" cont="0"/>
        <request index="7" response="0000000000" foes="0000011000" cont="0"/>
        <request index="8" response="0000000111" foes="0000000111" cont="1"/>
        <request index="9" response="0000000110" foes="0000000110" cont="1"/>
    </junction>
    <junction id="s1ol0a" type="priority" x="-4250.00" y="250.00" incLanes="s1o_s1ol0a_0" intLanes=":s1ol0a_0_0" shape="-4250.00,250.00 -4250.00,246.80 -4251.36,247.04 -4251.91,247.35 -4252.37,247.77 -4252.75,248.32 -4253.04,248.99">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1ol0b" type="priority" x="-3750.00" y="250.00" incLanes="s1ol0a_s1ol0b_0" intLanes=":s1ol0b_0_0" shape="-3750.00,250.00 -3746.96,248.99 -3747.63,247.77 -3748.09,247.35 -3748.64,247.04 -3749.27,246.86 -3750.00,246.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1ol1a" type="priority" x="-4250.00" y="550.00" incLanes="s1o_s1ol1a_0" intLanes=":s1ol1a_0_0" shape="-4247.69,550.00 -4247.69,546.80 -4250.73,547.81 -4250.07,549.03 -4249.61,549.45 -4249.06,549.76 -4248.42,549.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1ol1b" type="priority" x="-3750.00" y="550.00" incLanes="s1ol1a_s1ol1b_0" intLanes=":s1ol1b_0_0" shape="-3749.27,547.81 -3752.31,546.80 -3752.31,550.00 -3750.94,549.76 -3750.39,549.45 -3749.93,549.03 -3749.56,548.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2i" type="priority" x="4700.00" y="600.00" incLanes="s2ol0b_s2i_0 s2o_s2i_0 s2o_s2i_1 s2ol1b_s2i_0 h2m_s2i_0 h2m_s2i_1" intLanes=":s2i_0_0 :s2i_1_0 :s2i_2_0 :s2i_2_1 :s2i_10_0 :s2i_5_0 :s2i_6_0 :s2i_7_0 :s2i_7_1 :s2i_11_0" shape="4700.36,611.21 4703.40,610.19 4703.51,608.09 4704.29,607.35 4705.55,606.82 4707.29,606.51 4709.51,606.40 4709.51,593.60 4707.42,593.18 4706.82,592.65 4706.51,591.91 4706.50,590.96 4706.77,589.81 4703.74,588.79 4702.03,591.46 4700.69,592.40 4699.03,593.07 4697.06,593.47 4694.76,593.60 4694.76,606.40 4697.16,606.93 4698.16,607.60 4699.03,608.54 4699.76,609.74">
        <request index="0" response="0000001100" foes="0000001100" cont="0"/>
        <request index="1" response="0110001100" foes="0110011100" cont="0"/>
        <request index="2" response="0000000000" foes="1001000011" cont="0"/>
        <request index="3" response="0000000000" foes="1001000011" cont="0"/>
        <request index="4" response="0110000010" foes="0110000010" cont="1"/>
        <request index="5" response="0110000000" foes="0110000000" cont="0"/>
        <request index="6" response="0110001100" foes="1110001100" cont="0"/>
        <request index="7" response="0000000000" foes="0001110010" cont="0"/>
        <request index="8" response="0000000000" foes="0001110010" cont="0"/>
        <request index="9" response="0001001100" foes="0001001100" cont="1"/>
    </junction>
    <junction id="s2o" type="priority" x="5300.00" y="600.00" incLanes="h2f_s2o_0 h2f_s2o_1 s2i_s2o_0 s2i_s2o_1" intLanes=":s2o_0_0 :s2o_1_0 :s2o_1_1 :s2o_10_0 :s2o_11_0 :s2o_5_0 :s2o_6_0 :s2o_6_1 :s2o_12_0 :s2o_13_0" shape="5305.24,606.40 5305.24,593.60 5302.94,593.47 5300.97,593.07 5299.31,592.40 5297.97,591.46 5296.96,590.26 5296.26,588.79 5293.23,589.81 5293.49,591.91 5293.18,592.65 5292.58,593.18 5291.68,593.49 5290.49,593.60 5290.49,606.40 5292.71,606.51 5294.45,606.82 5295.71,607.35 5296.49,608.09 5296.78,609.04 5296.60,610.19 5299.64,611.21 5300.97,608.54 5301.84,607.60 5302.84,606.93 5303.97,606.53">
        <request index="0" response="0000000000" foes="0100000000" cont="0"/>
        <request index="1" response="0000000000" foes="1100000000" cont="0"/>
        <request index="2" response="0000000000" foes="1100000000" cont="0"/>
        <request index="3" response="0011100000" foes="0011100000" cont="1"/>
        <request index="4" response="0011000000" foes="0011000000" cont="1"/>
        <request index="5" response="0000000000" foes="0000001000" cont="0"/>
        <request index="6" response="0000000000" foes="0000011000" cont="0"/>
        <request index="7" response="0000000000" foes="0000011000" cont="0"/>
        <request index="8" response="0000000111" foes="0000000111" cont="1"/>
        <request index="9" response="0000000110" foes="0000000110" cont="1"/>
    </junction>
    <junction id="s2ol0a" type="priority" x="5250.00" y="750.00" incLanes="s2o_s2ol0a_0" intLanes=":s2ol0a_0_0" shape="5253.04,751.01 5250.00,750.00 5250.00,753.20 5251.36,752.96 5251.91,752.65 5252.37,752.23 5252.75,751.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2ol0b" type="priority" x="4750.00" y="750.00" incLanes="s2ol0a_s2ol0b_0" intLanes=":s2ol0b_0_0" shape="4750.00,753.20 4750.00,750.00 4746.96,751.01 4747.63,752.23 4748.09,752.65 4748.64,752.96 4749.27,753.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2ol1a" type="priority" x="5250.00" y="450.00" incLanes="s2o_s2ol1a_0" intLanes=":s2ol1a_0_0" shape="5247.69,453.20 5250.73,452.19 5250.07,450.97 5249.61,450.55 5249.06,450.24 5248.42,450.06 5247.69,450.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2ol1b" type="priority" x="4750.00" y="450.00" incLanes="s2ol1a_s2ol1b_0" intLanes=":s2ol1b_0_0" shape="4752.31,453.20 4752.31,450.00 4750.94,450.24 4750.39,450.55 4749.93,450.97 4749.56,451.52 4749.27,452.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s3i" type="priority" x="600.00" y="4700.00" incLanes="s3o_s3i_0 s3o_s3i_1 s3ol1b_s3i_0 h3m_s3i_0 h3m_s3i_1 s3ol0b_s3i_0" intLanes=":s3i_0_0 :s3i_0_1 :s3i_10_0 :s3i_3_0 :s3i_4_0 :s3i_5_0 :s3i_5_1 :s3i_11_0 :s3i_8_0 :s3i_9_0" shape="593.60,4709.51 606.40,4709.51 606.82,4707.42 607.35,4706.82 608.09,4706.51 609.04,4706.50 610.19,4706.77 611.21,4703.74 608.54,4702.03 607.60,4700.69 606.93,4699.03 606.53,4697.06 606.40,4694.76 593.60,4694.76 593.07,4697.16 592.40,4698.16 591.46,4699.03 590.26,4699.76 588.79,4700.36 589.81,4703.40 591.91,4703.51 592.65,4704.29 593.18,4705.55 593.49,4707.29">
        <request index="0" response="0000000000" foes="1110010000" cont="0"/>
        <request index="1" response="0000000000" foes="1110010000" cont="0"/>
        <request index="2" response="1001100000" foes="1001100000" cont="1"/>
        <request index="3" response="0001100000" foes="0001100000" cont="0"/>
        <request index="4" response="0001100011" foes="0011100011" cont="0"/>
        <request index="5" response="0000000000" foes="1000011100" cont="0"/>
        <request index="6" response="0000000000" foes="1000011100" cont="0"/>
        <request index="7" response="0000010011" foes="0000010011" cont="1"/>
        <request index="8" response="0000000011" foes="0000000011" cont="0"/>
        <request index="9" response="0001100011" foes="0001100111" cont="0"/>
    </junction>
    <junction id="s3o" type="priority" x="600.00" y="5300.00" incLanes="h3f_s3o_0 h3f_s3o_1 s3i_s3o_0 s3i_s3o_1" intLanes=":s3o_0_0 :s3o_1_0 :s3o_1_1 :s3o_10_0 :s3o_11_0 :s3o_5_0 :s3o_6_0 :s3o_6_1 :s3o_12_0 :s3o_13_0" shape="593.60,5305.24 606.40,5305.24 606.53,5302.94 606.93,5300.97 607.60,5299.31 608.54,5297.97 609.74,5296.96 611.21,5296.26 610.19,5293.23 608.09,5293.49 607.35,5293.18 606.82,5292.58 606.51,5291.68 606.40,5290.49 593.60,5290.49 593.49,5292.71 593.18,5294.45 592.65,5295.71 591.91,5296.49 590.96,5296.78 589.81,5296.60 588.79,5299.64 591.46,5300.97 592.40,5301.84 593.07,5302.84 593.47,5303.97">
        <request index="0" response="0000000000" foes="0100000000" cont="0"/>
        <request index="1" response="0000000000" foes="1100000000" cont="0"/>
        <request index="2" response="0000000000" foes="1100000000" cont="0"/>
        <request index="3" response="0011100000" foes="0011100000" cont="1"/>
        <request index="4" response="0011000000" foes="0011000000" cont="1"/>
        <request index="5" response="0000000000" foes="0000001000" cont="0"/>
        <request index="6" response="0000000000" foes="0000011000" cont="0"/>
        <request index="7" response="0000000000" foes="0000011000" cont="0"/>
        <request index="8" response="0000000111" foes="0000000111" cont="1"/>
        <request index="9" response="0000000110" foes="0000000110" cont="1"/>
    </junction>
    <junction id="s3ol0a" type="priority" x="450.00" y="5250.00" incLanes="s3o_s3ol0a_0" intLanes=":s3ol0a_0_0" shape="448.99,5253.04 450.00,5250.00 446.80,5250.00 447.04,5251.36 447.35,5251.91 447.77,5252.37 448.32,5252.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s3ol0b" type="priority" x="450.00" y="4750.00" incLanes="s3ol0a_s3ol0b_0" intLanes=":s3ol0b_0_0" shape="446.80,4750.00 450.00,4750.00 448.99,4746.96 447.77,4747.63 447.35,4748.09 447.04,4748.64 446.86,4749.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s3ol1a" type="priority" x="750.00" y="5250.00" incLanes="s3o_s3ol1a_0" intLanes=":s3ol1a_0_0" shape="750.00,5247.69 746.80,5247.69 747.81,5250.73 749.03,5250.07 749.45,5249.61 749.76,5249.06 749.94,5248.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s3ol1b" type="priority" x="750.00" y="4750.00" incLanes="s3ol1a_s3ol1b_0" intLanes=":s3ol1b_0_0" shape="746.80,4752.31 750.00,4752.31 749.76,4750.94 749.45,4750.39 749.03,4749.93 748.48,4749.56 747.81,4749.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s4i" type="priority" x="400.00" y="-3700.00" incLanes="h4m_s4i_0 h4m_s4i_1 s4ol0b_s4i_0 s4o_s4i_0 s4o_s4i_1 s4ol1b_s4i_0" intLanes=":s4i_0_0 :s4i_0_1 :s4i_10_0 :s4i_3_0 :s4i_4_0 :s4i_5_0 :s4i_5_1 :s4i_11_0 :s4i_8_0 :s4i_9_0" shape="393.60,-3694.76 406.40,-3694.76 406.93,-3697.16 407.60,-3698.16 408.54,-3699.03 409.74,-3699.76 411.21,-3700.36 410.19,-3703.40 408.09,-3703.51 407.35,-3704.29 406.82,-3705.55 406.51,-3707.29 406.40,-3709.51 393.60,-3709.51 393.18,-3707.42 392.65,-3706.82 391.91,-3706.51 390.96,-3706.50 389.81,-3706.77 388.79,-3703.74 391.46,-3702.03 392.40,-3700.69 393.07,-3699.03 393.47,-3697.06">
        <request index="0" response="0000000000" foes="1110010000" cont="0"/>
        <request index="1" response="0000000000" foes="1110010000" cont="0"/>
        <request index="2" response="1001100000" foes="1001100000" cont="1"/>
        <request index="3" response="0001100000" foes="0001100000" cont="0"/>
        <request index="4" response="0001100011" foes="0011100011" cont="0"/>
        <request index="5" response="0000000000" foes="1000011100" cont="0"/>
        <request index="6" response="0000000000" foes="1000011100" cont="0"/>
        <request index="7" response="0000010011" foes="0000010011" cont="1"/>
        <request index="8" response="0000000011" foes="0000000011" cont="0"/>
        <request index="9" response="0001100011" foes="0001100111" cont="0"/>
    </junction>
    <junction id="s4o" type="priority" x="400.00" y="-4300.00" incLanes="s4i_s4o_0 s4i_s4o_1 h4f_s4o_0 h4f_s4o_1" intLanes=":s4o_0_0 :s4o_1_0 :s4o_1_1 :s4o_10_0 :s4o_11_0 :s4o_5_0 :s4o_6_0 :s4o_6_1 :s4o_12_0 :s4o_13_0" shape="393.60,-4290.49 406.40,-4290.49 406.51,-4292.71 406.82,-4294.45 407.35,-4295.71 408.09,-4296.49 409.04,-4296.78 410.19,-4296.60 411.21,-4299.64 408.54,-4300.97 407.60,-4301.84 406.93,-4302.84 406.53,-4303.97 406.40,-4305.24 393.60,-4305.24 393.47,-4302.94 393.07,-4300.97 392.40,-4299.31 391.46,-4297.97 390.26,-4296.96 388.79,-4296.26 389.81,-4293.23 391.91,-4293.49 392.65,-4293.18 393.18,-4292.58 393.49,-4291.68">
        <request index="0" response="0000000000" foes="0100000000" cont="0"/>
        <request index="1" response="0000000000" foes="1100000000" cont="0"/>
        <request index="2" response="0000000000" foes="1100000000" cont="0"/>
        <request index="3" response="0011100000" foes="0011100000" cont="1"/>
        <request index="4" response="0011000000" foes="0011000000" cont="1"/>
        <request index="5" response="0000000000" foes="0000001000" cont="0"/>
        <request index="6" response="0000000000" foes="0000011000" cont="0"/>
        <request index="7" response="0000000000" foes="0000011000" cont="0"/>
        <request index="8" response="0000000111" foes="0000000111" cont="1"/>
        <request index="9" response="0000000110" foes="0000000110" cont="1"/>
    </junction>
    <junction id="s4ol0a" type="priority" x="550.00" y="-4250.00" incLanes="s4o_s4ol0a_0" intLanes=":s4ol0a_0_0" shape="550.00,-4250.00 553.20,-4250.00 552.96,-4251.36 552.65,-4251.91 552.23,-4252.37 551.68,-4252.75 551.01,-4253.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s4ol0b" type="priority" x="550.00" y="-3750.00" incLanes="s4ol0a_s4ol0b_0" intLanes=":s4ol0b_0_0" shape="553.20,-3750.00 550.00,-3750.00 551.01,-3746.96 552.23,-3747.63 552.65,-3748.09 552.96,-3748.64 553.14,-3749.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s4ol1a" type="priority" x="250.00" y="-4250.00" incLanes="s4o_s4ol1a_0" intLanes=":s4ol1a_0_0" shape="250.00,-4247.69 253.20,-4247.69 252.19,-4250.73 250.97,-4250.07 250.55,-4249.61 250.24,-4249.06 250.06,-4248.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s4ol1b" type="priority" x="250.00" y="-3750.00" incLanes="s4ol1a_s4ol1b_0" intLanes=":s4ol1b_0_0" shape="252.19,-3749.27 253.20,-3752.31 250.00,-3752.31 250.24,-3750.94 250.55,-3750.39 250.97,-3749.93 251.52,-3749.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":cA1_20_0" type="internal" x="-0.89" y="205.44" incLanes=":cA1_3_0 cA0_cA1_0 cA0_cA1_1" intLanes=":cA1_6_0 :cA1_6_1 :cA1_8_0 :cA1_9_0 :cA1_10_0 :cA1_11_0 :cA1_11_1 :cA1_16_0 :cA1_16_1 :cA1_18_0"/>
    <junction id=":cA1_21_0" type="internal" x="-0.80" y="209.20" incLanes=":cA1_4_0 cA0_cA1_0 cA0_cA1_1 cB1_cA1_0 rW1_cA1_1" intLanes=":cA1_5_0 :cA1_11_0 :cA1_11_1 :cA1_18_0"/>
    <junction id=":cA1_22_0" type="internal" x="5.44" y="200.89" incLanes=":cA1_8_0 rW1_cA1_0 rW1_cA1_1" intLanes=":cA1_1_0 :cA1_1_1 :cA1_3_0 :cA1_11_0 :cA1_11_1 :cA1_13_0 :cA1_14_0 :cA1_15_0 :cA1_16_0 :cA1_16_1"/>
    <junction id=":cA1_23_0" type="internal" x="9.20" y="200.80" incLanes=":cA1_9_0 cA0_cA1_0 cA2_cA1_1 rW1_cA1_0 rW1_cA1_1" intLanes=":cA1_3_0 :cA1_10_0 :cA1_16_0 :cA1_16_1"/>
    <junction id=":cA1_24_0" type="internal" x="0.89" y="194.56" incLanes=":cA1_13_0 cA2_cA1_0 cA2_cA1_1" intLanes=":cA1_0_0 :cA1_1_0 :cA1_1_1 :cA1_6_0 :cA1_6_1 :cA1_8_0 :cA1_16_0 :cA1_16_1 :cA1_18_0 :cA1_19_0"/>
    <junction id=":cA1_25_0" type="internal" x="0.80" y="190.80" incLanes=":cA1_14_0 cA2_cA1_0 cA2_cA1_1 cB1_cA1_1 rW1_cA1_0" intLanes=":cA1_1_0 :cA1_1_1 :cA1_8_0 :cA1_15_0"/>
    <junction id=":cA1_26_0" type="internal" x="-5.44" y="199.11" incLanes=":cA1_18_0 cB1_cA1_0 cB1_cA1_1" intLanes=":cA1_1_0 :cA1_1_1 :cA1_3_0 :cA1_4_0 :cA1_5_0 :cA1_6_0 :cA1_6_1 :cA1_11_0 :cA1_11_1 :cA1_13_0"/>
    <junction id=":cA1_27_0" type="internal" x="-9.20" y="199.20" incLanes=":cA1_19_0 cA0_cA1_1 cA2_cA1_0 cB1_cA1_0 cB1_cA1_1" intLanes=":cA1_0_0 :cA1_6_0 :cA1_6_1 :cA1_13_0"/>
    <junction id=":cA2_20_0" type="internal" x="-0.89" y="405.44" incLanes=":cA2_3_0 cA1_cA2_0 cA1_cA2_1" intLanes=":cA2_6_0 :cA2_6_1 :cA2_8_0 :cA2_9_0 :cA2_10_0 :cA2_11_0 :cA2_11_1 :cA2_16_0 :cA2_16_1 :cA2_18_0"/>
    <junction id=":cA2_21_0" type="internal" x="-0.80" y="409.20" incLanes=":cA2_4_0 cA1_cA2_0 cA1_cA2_1 cB2_cA2_0 rW2_cA2_1" intLanes=":cA2_5_0 :cA2_11_0 :cA2_11_1 :cA2_18_0"/>
    <junction id=":cA2_22_0" type="internal" x="5.44" y="400.89" incLanes=":cA2_8_0 rW2_cA2_0 rW2_cA2_1" intLanes=":cA2_1_0 :cA2_1_1 :cA2_3_0 :cA2_11_0 :cA2_11_1 :cA2_13_0 :cA2_14_0 :cA2_15_0 :cA2_16_0 :cA2_16_1"/>
    <junction id=":cA2_23_0" type="internal" x="9.20" y="400.80" incLanes=":cA2_9_0 cA1_cA2_0 cA3_cA2_1 rW2_cA2_0 rW2_cA2_1" intLanes=":cA2_3_0 :cA2_10_0 :cA2_16_0 :cA2_16_1"/>
    <junction id=":cA2_24_0" type="internal" x="0.89" y="394.56" incLanes=":cA2_13_0 cA3_cA2_0 cA3_cA2_1" intLanes=":cA2_0_0 :cA2_1_0 :cA2_1_1 :cA2_6_0 :cA2_6_1 :cA2_8_0 :cA2_16_0 :cA2_16_1 :cA2_18_0 :cA2_19_0"/>
    <junction id=":cA2_25_0" type="internal" x="0.80" y="390.80" incLanes=":cA2_14_0 cA3_cA2_0 cA3_cA2_1 cB2_cA2_1 rW2_cA2_0" intLanes=":cA2_1_0 :cA2_1_1 :cA2_8_0 :cA2_15_0"/>
    <junction id=":cA2_26_0" type="internal" x="-5.44" y="399.11" incLanes=":cA2_18_0 cB2_cA2_0 cB2_cA2_1" intLanes=":cA2_1_0 :cA2_1_1 :cA2_3_0 :cA2_4_0 :cA2_5_0 :cA2_6_0 :cA2_6_1 :cA2_11_0 :cA2_11_1 :cA2_13_0"/>
    <junction id=":cA2_27_0" type="internal" x="-9.20" y="399.20" incLanes=":cA2_19_0 cA1_cA2_1 cA3_cA2_0 cB2_cA2_0 cB2_cA2_1" intLanes=":cA2_0_0 :cA2_6_0 :cA2_6_1 :cA2_13_0"/>
    <junction id=":cA3_20_0" type="internal" x="-0.89" y="605.44" incLanes=":cA3_3_0 cA2_cA3_0 cA2_cA3_1" intLanes=":cA3_6_0 :cA3_6_1 :cA3_8_0 :cA3_9_0 :cA3_10_0 :cA3_11_0 :cA3_11_1 :cA3_16_0 :cA3_16_1 :cA3_18_0"/>
    <junction id=":cA3_21_0" type="internal" x="-0.80" y="609.20" incLanes=":cA3_4_0 cA2_cA3_0 cA2_cA3_1 cB3_cA3_0 rW3_cA3_1" intLanes=":cA3_5_0 :cA3_11_0 :cA3_11_1 :cA3_18_0"/>
    <junction id=":cA3_22_0" type="internal" x="5.44" y="600.89" incLanes=":cA3_8_0 rW3_cA3_0 rW3_cA3_1" intLanes=":cA3_1_0 :cA3_1_1 :cA3_3_0 :cA3_11_0 :cA3_11_1 :cA3_13_0 :cA3_14_0 :cA3_15_0 :cA3_16_0 :cA3_16_1"/>
    <junction id=":cA3_23_0" type="internal" x="9.20" y="600.80" incLanes=":cA3_9_0 cA2_cA3_0 cA4_cA3_1 rW3_cA3_0 rW3_cA3_1" intLanes=":cA3_3_0 :cA3_10_0 :cA3_16_0 :cA3_16_1"/>
    <junction id=":cA3_24_0" type="internal" x="0.89" y="594.56" incLanes=":cA3_13_0 cA4_cA3_0 cA4_cA3_1" intLanes=":cA3_0_0 :cA3_1_0 :cA3_1_1 :cA3_6_0 :cA3_6_1 :cA3_8_0 :cA3_16_0 :cA3_16_1 :cA3_18_0 :cA3_19_0"/>
    <junction id=":cA3_25_0" type="internal" x="0.80" y="590.80" incLanes=":cA3_14_0 cA4_cA3_0 cA4_cA3_1 cB3_cA3_1 rW3_cA3_0" intLanes=":cA3_1_0 :cA3_1_1 :cA3_8_0 :cA3_15_0"/>
    <junction id=":cA3_26_0" type="internal" x="-5.44" y="599.11" incLanes=":cA3_18_0 cB3_cA3_0 cB3_cA3_1" intLanes=":cA3_1_0 :cA3_1_1 :cA3_3_0 :cA3_4_0 :cA3_5_0 :cA3_6_0 :cA3_6_1 :cA3_11_0 :cA3_11_1 :cA3_13_0"/>
    <junction id=":cA3_27_0" type="internal" x="-9.20" y="599.20" incLanes=":cA3_19_0 cA2_cA3_1 cA4_cA3_0 cB3_cA3_0 cB3_cA3_1" intLanes=":cA3_0_0 :cA3_6_0 :cA3_6_1 :cA3_13_0"/>
    <junction id=":cA4_20_0" type="internal" x="-0.89" y="805.44" incLanes=":cA4_3_0 cA3_cA4_0 cA3_cA4_1" intLanes=":cA4_6_0 :cA4_6_1 :cA4_8_0 :cA4_9_0 :cA4_10_0 :cA4_11_0 :cA4_11_1 :cA4_16_0 :cA4_16_1 :cA4_18_0"/>
    <junction id=":cA4_21_0" type="internal" x="-0.80" y="809.20" incLanes=":cA4_4_0 cA3_cA4_0 cA3_cA4_1 cB4_cA4_0 rW4_cA4_1" intLanes=":cA4_5_0 :cA4_11_0 :cA4_11_1 :cA4_18_0"/>
    <junction id=":cA4_22_0" type="internal" x="5.44" y="800.89" incLanes=":cA4_8_0 rW4_cA4_0 rW4_cA4_1" intLanes=":cA4_1_0 :cA4_1_1 :cA4_3_0 :cA4_11_0 :cA4_11_1 :cA4_13_0 :cA4_14_0 :cA4_15_0 :cA4_16_0 :cA4_16_1"/>
    <junction id=":cA4_23_0" type="internal" x="9.20" y="800.80" incLanes=":cA4_9_0 cA3_cA4_0 cA5_cA4_1 rW4_cA4_0 rW4_cA4_1" intLanes=":cA4_3_0 :cA4_10_0 :cA4_16_0 :cA4_16_1"/>
    <junction id=":cA4_24_0" type="internal" x="0.89" y="794.56" incLanes=":cA4_13_0 cA5_cA4_0 cA5_cA4_1" intLanes=":cA4_0_0 :cA4_1_0 :cA4_1_1 :cA4_6_0 :cA4_6_1 :cA4_8_0 :cA4_16_0 :cA4_16_1 :cA4_18_0 :cA4_19_0"/>
    <junction id=":cA4_25_0" type="internal" x="0.80" y="790.80" incLanes=":cA4_14_0 cA5_cA4_0 cA5_cA4_1 cB4_cA4_1 rW4_cA4_0" intLanes=":cA4_1_0 :cA4_1_1 :cA4_8_0 :cA4_15_0"/>
    <junction id=":cA4_26_0" type="internal" x="-5.44" y="799.11" incLanes=":cA4_18_0 cB4_cA4_0 cB4_cA4_1" intLanes=":cA4_1_0 :cA4_1_1 :cA4_3_0 :cA4_4_0 :cA4_5_0 :cA4_6_0 :cA4_6_1 :cA4_11_0 :cA4_11_1 :cA4_13_0"/>
    <junction id=":cA4_27_0" type="internal" x="-9.20" y="799.20" incLanes=":cA4_19_0 cA3_cA4_1 cA5_cA4_0 cB4_cA4_0 cB4_cA4_1" intLanes=":cA4_0_0 :cA4_6_0 :cA4_6_1 :cA4_13_0"/>
    <junction id=":cB0_20_0" type="internal" x="199.11" y="5.44" incLanes=":cB0_3_0 rS1_cB0_0 rS1_cB0_1" intLanes=":cB0_6_0 :cB0_6_1 :cB0_8_0 :cB0_9_0 :cB0_10_0 :cB0_11_0 :cB0_11_1 :cB0_16_0 :cB0_16_1 :cB0_18_0"/>
    <junction id=":cB0_21_0" type="internal" x="199.20" y="9.20" incLanes=":cB0_4_0 cA0_cB0_1 cC0_cB0_0 rS1_cB0_0 rS1_cB0_1" intLanes=":cB0_5_0 :cB0_11_0 :cB0_11_1 :cB0_18_0"/>
    <junction id=":cB0_22_0" type="internal" x="205.44" y="0.89" incLanes=":cB0_8_0 cA0_cB0_0 cA0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_3_0 :cB0_11_0 :cB0_11_1 :cB0_13_0 :cB0_14_0 :cB0_15_0 :cB0_16_0 :cB0_16_1"/>
    <junction id=":cB0_23_0" type="internal" x="209.20" y="0.80" incLanes=":cB0_9_0 cA0_cB0_0 cA0_cB0_1 cB1_cB0_1 rS1_cB0_0" intLanes=":cB0_3_0 :cB0_10_0 :cB0_16_0 :cB0_16_1"/>
    <junction id=":cB0_24_0" type="internal" x="200.89" y="-5.44" incLanes=":cB0_13_0 cB1_cB0_0 cB1_cB0_1" intLanes=":cB0_0_0 :cB0_1_0 :cB0_1_1 :cB0_6_0 :cB0_6_1 :cB0_8_0 :cB0_16_0 :cB0_16_1 :cB0_18_0 :cB0_19_0"/>
    <junction id=":cB0_25_0" type="internal" x="200.80" y="-9.20" incLanes=":cB0_14_0 cA0_cB0_0 cB1_cB0_0 cB1_cB0_1 cC0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_8_0 :cB0_15_0"/>
    <junction id=":cB0_26_0" type="internal" x="194.56" y="-0.89" incLanes=":cB0_18_0 cC0_cB0_0 cC0_cB0_1" intLanes=":cB0_1_0 :cB0_1_1 :cB0_3_0 :cB0_4_0 :cB0_5_0 :cB0_6_0 :cB0_6_1 :cB0_11_0 :cB0_11_1 :cB0_13_0"/>
    <junction id=":cB0_27_0" type="internal" x="190.80" y="-0.80" incLanes=":cB0_19_0 cB1_cB0_0 cC0_cB0_0 cC0_cB0_1 rS1_cB0_1" intLanes=":cB0_0_0 :cB0_6_0 :cB0_6_1 :cB0_13_0"/>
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
    <junction id=":cB3_20_0" type="internal" x="199.11" y="605.44" incLanes=":cB3_3_0 cB2_cB3_0 cB2_cB3_1" intLanes=":cB3_6_0 :cB3_6_1 :cB3_8_0 :cB3_9_0 :cB3_10_0 :cB3_11_0 :cB3_11_1 :cB3_16_0 :cB3_16_1 :cB3_18_0"/>
    <junction id=":cB3_21_0" type="internal" x="199.20" y="609.20" incLanes=":cB3_4_0 cA3_cB3_1 cB2_cB3_0 cB2_cB3_1 cC3_cB3_0" intLanes=":cB3_5_0 :cB3_11_0 :cB3_11_1 :cB3_18_0"/>
    <junction id=":cB3_22_0" type="internal" x="205.44" y="600.89" incLanes=":cB3_8_0 cA3_cB3_0 cA3_cB3_1" intLanes=":cB3_1_0 :cB3_1_1 :cB3_3_0 :cB3_11_0 :cB3_11_1 :cB3_13_0 :cB3_14_0 :cB3_15_0 :cB3_16_0 :cB3_16_1"/>
    <junction id=":cB3_23_0" type="internal" x="209.20" y="600.80" incLanes=":cB3_9_0 cA3_cB3_0 cA3_cB3_1 cB2_cB3_0 cB4_cB3_1" intLanes=":cB3_3_0 :cB3_10_0 :cB3_16_0 :cB3_16_1"/>
    <junction id=":cB3_24_0" type="internal" x="200.89" y="594.56" incLanes=":cB3_13_0 cB4_cB3_0 cB4_cB3_1" intLanes=":cB3_0_0 :cB3_1_0 :cB3_1_1 :cB3_6_0 :cB3_6_1 :cB3_8_0 :cB3_16_0 :cB3_16_1 :cB3_18_0 :cB3_19_0"/>
    <junction id=":cB3_25_0" type="internal" x="200.80" y="590.80" incLanes=":cB3_14_0 cA3_cB3_0 cB4_cB3_0 cB4_cB3_1 cC3_cB3_1" intLanes=":cB3_1_0 :cB3_1_1 :cB3_8_0 :cB3_15_0"/>
    <junction id=":cB3_26_0" type="internal" x="194.56" y="599.11" incLanes=":cB3_18_0 cC3_cB3_0 cC3_cB3_1" intLanes=":cB3_1_0 :cB3_1_1 :cB3_3_0 :cB3_4_0 :cB3_5_0 :cB3_6_0 :cB3_6_1 :cB3_11_0 :cB3_11_1 :cB3_13_0"/>
    <junction id=":cB3_27_0" type="internal" x="190.80" y="599.20" incLanes=":cB3_19_0 cB2_cB3_1 cB4_cB3_0 cC3_cB3_0 cC3_cB3_1" intLanes=":cB3_0_0 :cB3_6_0 :cB3_6_1 :cB3_13_0"/>
    <junction id=":cB4_20_0" type="internal" x="199.11" y="805.44" incLanes=":cB4_3_0 cB3_cB4_0 cB3_cB4_1" intLanes=":cB4_6_0 :cB4_6_1 :cB4_8_0 :cB4_9_0 :cB4_10_0 :cB4_11_0 :cB4_11_1 :cB4_16_0 :cB4_16_1 :cB4_18_0"/>
    <junction id=":cB4_21_0" type="internal" x="199.20" y="809.20" incLanes=":cB4_4_0 cA4_cB4_1 cB3_cB4_0 cB3_cB4_1 cC4_cB4_0" intLanes=":cB4_5_0 :cB4_11_0 :cB4_11_1 :cB4_18_0"/>
    <junction id=":cB4_22_0" type="internal" x="205.44" y="800.89" incLanes=":cB4_8_0 cA4_cB4_0 cA4_cB4_1" intLanes=":cB4_1_0 :cB4_1_1 :cB4_3_0 :cB4_11_0 :cB4_11_1 :cB4_13_0 :cB4_14_0 :cB4_15_0 :cB4_16_0 :cB4_16_1"/>
    <junction id=":cB4_23_0" type="internal" x="209.20" y="800.80" incLanes=":cB4_9_0 cA4_cB4_0 cA4_cB4_1 cB3_cB4_0 cB5_cB4_1" intLanes=":cB4_3_0 :cB4_10_0 :cB4_16_0 :cB4_16_1"/>
    <junction id=":cB4_24_0" type="internal" x="200.89" y="794.56" incLanes=":cB4_13_0 cB5_cB4_0 cB5_cB4_1" intLanes=":cB4_0_0 :cB4_1_0 :cB4_1_1 :cB4_6_0 :cB4_6_1 :cB4_8_0 :cB4_16_0 :cB4_16_1 :cB4_18_0 :cB4_19_0"/>
    <junction id=":cB4_25_0" type="internal" x="200.80" y="790.80" incLanes=":cB4_14_0 cA4_cB4_0 cB5_cB4_0 cB5_cB4_1 cC4_cB4_1" intLanes=":cB4_1_0 :cB4_1_1 :cB4_8_0 :cB4_15_0"/>
    <junction id=":cB4_26_0" type="internal" x="194.56" y="799.11" incLanes=":cB4_18_0 cC4_cB4_0 cC4_cB4_1" intLanes=":cB4_1_0 :cB4_1_1 :cB4_3_0 :cB4_4_0 :cB4_5_0 :cB4_6_0 :cB4_6_1 :cB4_11_0 :cB4_11_1 :cB4_13_0"/>
    <junction id=":cB4_27_0" type="internal" x="190.80" y="799.20" incLanes=":cB4_19_0 cB3_cB4_1 cB5_cB4_0 cC4_cB4_0 cC4_cB4_1" intLanes=":cB4_0_0 :cB4_6_0 :cB4_6_1 :cB4_13_0"/>
    <junction id=":cB5_20_0" type="internal" x="199.11" y="1005.44" incLanes=":cB5_3_0 cB4_cB5_0 cB4_cB5_1" intLanes=":cB5_6_0 :cB5_6_1 :cB5_8_0 :cB5_9_0 :cB5_10_0 :cB5_11_0 :cB5_11_1 :cB5_16_0 :cB5_16_1 :cB5_18_0"/>
    <junction id=":cB5_21_0" type="internal" x="199.20" y="1009.20" incLanes=":cB5_4_0 cA5_cB5_1 cB4_cB5_0 cB4_cB5_1 cC5_cB5_0" intLanes=":cB5_5_0 :cB5_11_0 :cB5_11_1 :cB5_18_0"/>
    <junction id=":cB5_22_0" type="internal" x="205.44" y="1000.89" incLanes=":cB5_8_0 cA5_cB5_0 cA5_cB5_1" intLanes=":cB5_1_0 :cB5_1_1 :cB5_3_0 :cB5_11_0 :cB5_11_1 :cB5_13_0 :cB5_14_0 :cB5_15_0 :cB5_16_0 :cB5_16_1"/>
    <junction id=":cB5_23_0" type="internal" x="209.20" y="1000.80" incLanes=":cB5_9_0 cA5_cB5_0 cA5_cB5_1 cB4_cB5_0 rN1_cB5_1" intLanes=":cB5_3_0 :cB5_10_0 :cB5_16_0 :cB5_16_1"/>
    <junction id=":cB5_24_0" type="internal" x="200.89" y="994.56" incLanes=":cB5_13_0 rN1_cB5_0 rN1_cB5_1" intLanes=":cB5_0_0 :cB5_1_0 :cB5_1_1 :cB5_6_0 :cB5_6_1 :cB5_8_0 :cB5_16_0 :cB5_16_1 :cB5_18_0 :cB5_19_0"/>
    <junction id=":cB5_25_0" type="internal" x="200.80" y="990.80" incLanes=":cB5_14_0 cA5_cB5_0 cC5_cB5_1 rN1_cB5_0 rN1_cB5_1" intLanes=":cB5_1_0 :cB5_1_1 :cB5_8_0 :cB5_15_0"/>
    <junction id=":cB5_26_0" type="internal" x="194.56" y="999.11" incLanes=":cB5_18_0 cC5_cB5_0 cC5_cB5_1" intLanes=":cB5_1_0 :cB5_1_1 :cB5_3_0 :cB5_4_0 :cB5_5_0 :cB5_6_0 :cB5_6_1 :cB5_11_0 :cB5_11_1 :cB5_13_0"/>
    <junction id=":cB5_27_0" type="internal" x="190.80" y="999.20" incLanes=":cB5_19_0 cB4_cB5_1 cC5_cB5_0 cC5_cB5_1 rN1_cB5_0" intLanes=":cB5_0_0 :cB5_6_0 :cB5_6_1 :cB5_13_0"/>
    <junction id=":cC0_20_0" type="internal" x="399.11" y="5.44" incLanes=":cC0_3_0 rS2_cC0_0 rS2_cC0_1" intLanes=":cC0_6_0 :cC0_6_1 :cC0_8_0 :cC0_9_0 :cC0_10_0 :cC0_11_0 :cC0_11_1 :cC0_16_0 :cC0_16_1 :cC0_18_0"/>
    <junction id=":cC0_21_0" type="internal" x="399.20" y="9.20" incLanes=":cC0_4_0 cB0_cC0_1 cD0_cC0_0 rS2_cC0_0 rS2_cC0_1" intLanes=":cC0_5_0 :cC0_11_0 :cC0_11_1 :cC0_18_0"/>
    <junction id=":cC0_22_0" type="internal" x="405.44" y="0.89" incLanes=":cC0_8_0 cB0_cC0_0 cB0_cC0_1" intLanes=":cC0_1_0 :cC0_1_1 :cC0_3_0 :cC0_11_0 :cC0_11_1 :cC0_13_0 :cC0_14_0 :cC0_15_0 :cC0_16_0 :cC0_16_1"/>
    <junction id=":cC0_23_0" type="internal" x="409.20" y="0.80" incLanes=":cC0_9_0 cB0_cC0_0 cB0_cC0_1 cC1_cC0_1 rS2_cC0_0" intLanes=":cC0_3_0 :cC0_10_0 :cC0_16_0 :cC0_16_1"/>
    <junction id=":cC0_24_0" type="internal" x="400.89" y="-5.44" incLanes=":cC0_13_0 cC1_cC0_0 cC1_cC0_1" intLanes=":cC0_0_0 :cC0_1_0 :cC0_1_1 :cC0_6_0 :cC0_6_1 :cC0_8_0 :cC0_16_0 :cC0_16_1 :cC0_18_0 :cC0_19_0"/>
    <junction id=":cC0_25_0" type="internal" x="400.80" y="-9.20" incLanes=":cC0_14_0 cB0_cC0_0 cC1_cC0_0 cC1_cC0_1 cD0_cC0_1" intLanes=":cC0_1_0 :cC0_1_1 :cC0_8_0 :cC0_15_0"/>
    <junction id=":cC0_26_0" type="internal" x="394.56" y="-0.89" incLanes=":cC0_18_0 cD0_cC0_0 cD0_cC0_1" intLanes=":cC0_1_0 :cC0_1_1 :cC0_3_0 :cC0_4_0 :cC0_5_0 :cC0_6_0 :cC0_6_1 :cC0_11_0 :cC0_11_1 :cC0_13_0"/>
    <junction id=":cC0_27_0" type="internal" x="390.80" y="-0.80" incLanes=":cC0_19_0 cC1_cC0_0 cD0_cC0_0 cD0_cC0_1 rS2_cC0_1" intLanes=":cC0_0_0 :cC0_6_0 :cC0_6_1 :cC0_13_0"/>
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
    <junction id=":cC3_23_0" type="internal" x="409.20" y="600.80" incLanes=":cC3_9_0 cB3_cC3_0 cB3_cC3_1 cC2_cC3_0 cC4_cC3_1" intLanes=":cC3_3_0 :cC3_10_0 :cC3_16_0 :cC3_16_1"/>
    <junction id=":cC3_24_0" type="internal" x="400.89" y="594.56" incLanes=":cC3_13_0 cC4_cC3_0 cC4_cC3_1" intLanes=":cC3_0_0 :cC3_1_0 :cC3_1_1 :cC3_6_0 :cC3_6_1 :cC3_8_0 :cC3_16_0 :cC3_16_1 :cC3_18_0 :cC3_19_0"/>
    <junction id=":cC3_25_0" type="internal" x="400.80" y="590.80" incLanes=":cC3_14_0 cB3_cC3_0 cC4_cC3_0 cC4_cC3_1 cD3_cC3_1" intLanes=":cC3_1_0 :cC3_1_1 :cC3_8_0 :cC3_15_0"/>
    <junction id=":cC3_26_0" type="internal" x="394.56" y="599.11" incLanes=":cC3_18_0 cD3_cC3_0 cD3_cC3_1" intLanes=":cC3_1_0 :cC3_1_1 :cC3_3_0 :cC3_4_0 :cC3_5_0 :cC3_6_0 :cC3_6_1 :cC3_11_0 :cC3_11_1 :cC3_13_0"/>
    <junction id=":cC3_27_0" type="internal" x="390.80" y="599.20" incLanes=":cC3_19_0 cC2_cC3_1 cC4_cC3_0 cD3_cC3_0 cD3_cC3_1" intLanes=":cC3_0_0 :cC3_6_0 :cC3_6_1 :cC3_13_0"/>
    <junction id=":cC4_20_0" type="internal" x="399.11" y="805.44" incLanes=":cC4_3_0 cC3_cC4_0 cC3_cC4_1" intLanes=":cC4_6_0 :cC4_6_1 :cC4_8_0 :cC4_9_0 :cC4_10_0 :cC4_11_0 :cC4_11_1 :cC4_16_0 :cC4_16_1 :cC4_18_0"/>
    <junction id=":cC4_21_0" type="internal" x="399.20" y="809.20" incLanes=":cC4_4_0 cB4_cC4_1 cC3_cC4_0 cC3_cC4_1 cD4_cC4_0" intLanes=":cC4_5_0 :cC4_11_0 :cC4_11_1 :cC4_18_0"/>
    <junction id=":cC4_22_0" type="internal" x="405.44" y="800.89" incLanes=":cC4_8_0 cB4_cC4_0 cB4_cC4_1" intLanes=":cC4_1_0 :cC4_1_1 :cC4_3_0 :cC4_11_0 :cC4_11_1 :cC4_13_0 :cC4_14_0 :cC4_15_0 :cC4_16_0 :cC4_16_1"/>
    <junction id=":cC4_23_0" type="internal" x="409.20" y="800.80" incLanes=":cC4_9_0 cB4_cC4_0 cB4_cC4_1 cC3_cC4_0 cC5_cC4_1" intLanes=":cC4_3_0 :cC4_10_0 :cC4_16_0 :cC4_16_1"/>
    <junction id=":cC4_24_0" type="internal" x="400.89" y="794.56" incLanes=":cC4_13_0 cC5_cC4_0 cC5_cC4_1" intLanes=":cC4_0_0 :cC4_1_0 :cC4_1_1 :cC4_6_0 :cC4_6_1 :cC4_8_0 :cC4_16_0 :cC4_16_1 :cC4_18_0 :cC4_19_0"/>
    <junction id=":cC4_25_0" type="internal" x="400.80" y="790.80" incLanes=":cC4_14_0 cB4_cC4_0 cC5_cC4_0 cC5_cC4_1 cD4_cC4_1" intLanes=":cC4_1_0 :cC4_1_1 :cC4_8_0 :cC4_15_0"/>
    <junction id=":cC4_26_0" type="internal" x="394.56" y="799.11" incLanes=":cC4_18_0 cD4_cC4_0 cD4_cC4_1" intLanes=":cC4_1_0 :cC4_1_1 :cC4_3_0 :cC4_4_0 :cC4_5_0 :cC4_6_0 :cC4_6_1 :cC4_11_0 :cC4_11_1 :cC4_13_0"/>
    <junction id=":cC4_27_0" type="internal" x="390.80" y="799.20" incLanes=":cC4_19_0 cC3_cC4_1 cC5_cC4_0 cD4_cC4_0 cD4_cC4_1" intLanes=":cC4_0_0 :cC4_6_0 :cC4_6_1 :cC4_13_0"/>
    <junction id=":cC5_20_0" type="internal" x="399.11" y="1005.44" incLanes=":cC5_3_0 cC4_cC5_0 cC4_cC5_1" intLanes=":cC5_6_0 :cC5_6_1 :cC5_8_0 :cC5_9_0 :cC5_10_0 :cC5_11_0 :cC5_11_1 :cC5_16_0 :cC5_16_1 :cC5_18_0"/>
    <junction id=":cC5_21_0" type="internal" x="399.20" y="1009.20" incLanes=":cC5_4_0 cB5_cC5_1 cC4_cC5_0 cC4_cC5_1 cD5_cC5_0" intLanes=":cC5_5_0 :cC5_11_0 :cC5_11_1 :cC5_18_0"/>
    <junction id=":cC5_22_0" type="internal" x="405.44" y="1000.89" incLanes=":cC5_8_0 cB5_cC5_0 cB5_cC5_1" intLanes=":cC5_1_0 :cC5_1_1 :cC5_3_0 :cC5_11_0 :cC5_11_1 :cC5_13_0 :cC5_14_0 :cC5_15_0 :cC5_16_0 :cC5_16_1"/>
    <junction id=":cC5_23_0" type="internal" x="409.20" y="1000.80" incLanes=":cC5_9_0 cB5_cC5_0 cB5_cC5_1 cC4_cC5_0 rN2_cC5_1" intLanes=":cC5_3_0 :cC5_10_0 :cC5_16_0 :cC5_16_1"/>
    <junction id=":cC5_24_0" type="internal" x="400.89" y="994.56" incLanes=":cC5_13_0 rN2_cC5_0 rN2_cC5_1" intLanes=":cC5_0_0 :cC5_1_0 :cC5_1_1 :cC5_6_0 :cC5_6_1 :cC5_8_0 :cC5_16_0 :cC5_16_1 :cC5_18_0 :cC5_19_0"/>
    <junction id=":cC5_25_0" type="internal" x="400.80" y="990.80" incLanes=":cC5_14_0 cB5_cC5_0 cD5_cC5_1 rN2_cC5_0 rN2_cC5_1" intLanes=":cC5_1_0 :cC5_1_1 :cC5_8_0 :cC5_15_0"/>
    <junction id=":cC5_26_0" type="internal" x="394.56" y="999.11" incLanes=":cC5_18_0 cD5_cC5_0 cD5_cC5_1" intLanes=":cC5_1_0 :cC5_1_1 :cC5_3_0 :cC5_4_0 :cC5_5_0 :cC5_6_0 :cC5_6_1 :cC5_11_0 :cC5_11_1 :cC5_13_0"/>
    <junction id=":cC5_27_0" type="internal" x="390.80" y="999.20" incLanes=":cC5_19_0 cC4_cC5_1 cD5_cC5_0 cD5_cC5_1 rN2_cC5_0" intLanes=":cC5_0_0 :cC5_6_0 :cC5_6_1 :cC5_13_0"/>
    <junction id=":cD0_20_0" type="internal" x="599.11" y="5.44" incLanes=":cD0_3_0 rS3_cD0_0 rS3_cD0_1" intLanes=":cD0_6_0 :cD0_6_1 :cD0_8_0 :cD0_9_0 :cD0_10_0 :cD0_11_0 :cD0_11_1 :cD0_16_0 :cD0_16_1 :cD0_18_0"/>
    <junction id=":cD0_21_0" type="internal" x="599.20" y="9.20" incLanes=":cD0_4_0 cC0_cD0_1 cE0_cD0_0 rS3_cD0_0 rS3_cD0_1" intLanes=":cD0_5_0 :cD0_11_0 :cD0_11_1 :cD0_18_0"/>
    <junction id=":cD0_22_0" type="internal" x="605.44" y="0.89" incLanes=":cD0_8_0 cC0_cD0_0 cC0_cD0_1" intLanes=":cD0_1_0 :cD0_1_1 :cD0_3_0 :cD0_11_0 :cD0_11_1 :cD0_13_0 :cD0_14_0 :cD0_15_0 :cD0_16_0 :cD0_16_1"/>
    <junction id=":cD0_23_0" type="internal" x="609.20" y="0.80" incLanes=":cD0_9_0 cC0_cD0_0 cC0_cD0_1 cD1_cD0_1 rS3_cD0_0" intLanes=":cD0_3_0 :cD0_10_0 :cD0_16_0 :cD0_16_1"/>
    <junction id=":cD0_24_0" type="internal" x="600.89" y="-5.44" incLanes=":cD0_13_0 cD1_cD0_0 cD1_cD0_1" intLanes=":cD0_0_0 :cD0_1_0 :cD0_1_1 :cD0_6_0 :cD0_6_1 :cD0_8_0 :cD0_16_0 :cD0_16_1 :cD0_18_0 :cD0_19_0"/>
    <junction id=":cD0_25_0" type="internal" x="600.80" y="-9.20" incLanes=":cD0_14_0 cC0_cD0_0 cD1_cD0_0 cD1_cD0_1 cE0_cD0_1" intLanes=":cD0_1_0 :cD0_1_1 :cD0_8_0 :cD0_15_0"/>
    <junction id=":cD0_26_0" type="internal" x="594.56" y="-0.89" incLanes=":cD0_18_0 cE0_cD0_0 cE0_cD0_1" intLanes=":cD0_1_0 :cD0_1_1 :cD0_3_0 :cD0_4_0 :cD0_5_0 :cD0_6_0 :cD0_6_1 :cD0_11_0 :cD0_11_1 :cD0_13_0"/>
    <junction id=":cD0_27_0" type="internal" x="590.80" y="-0.80" incLanes=":cD0_19_0 cD1_cD0_0 cE0_cD0_0 cE0_cD0_1 rS3_cD0_1" intLanes=":cD0_0_0 :cD0_6_0 :cD0_6_1 :cD0_13_0"/>
    <junction id=":cD1_20_0" type="internal" x="599.11" y="205.44" incLanes=":cD1_3_0 cD0_cD1_0 cD0_cD1_1" intLanes=":cD1_6_0 :cD1_6_1 :cD1_8_0 :cD1_9_0 :cD1_10_0 :cD1_11_0 :cD1_11_1 :cD1_16_0 :cD1_16_1 :cD1_18_0"/>
    <junction id=":cD1_21_0" type="internal" x="599.20" y="209.20" incLanes=":cD1_4_0 cC1_cD1_1 cD0_cD1_0 cD0_cD1_1 cE1_cD1_0" intLanes=":cD1_5_0 :cD1_11_0 :cD1_11_1 :cD1_18_0"/>
    <junction id=":cD1_22_0" type="internal" x="605.44" y="200.89" incLanes=":cD1_8_0 cC1_cD1_0 cC1_cD1_1" intLanes=":cD1_1_0 :cD1_1_1 :cD1_3_0 :cD1_11_0 :cD1_11_1 :cD1_13_0 :cD1_14_0 :cD1_15_0 :cD1_16_0 :cD1_16_1"/>
    <junction id=":cD1_23_0" type="internal" x="609.20" y="200.80" incLanes=":cD1_9_0 cC1_cD1_0 cC1_cD1_1 cD0_cD1_0 cD2_cD1_1" intLanes=":cD1_3_0 :cD1_10_0 :cD1_16_0 :cD1_16_1"/>
    <junction id=":cD1_24_0" type="internal" x="600.89" y="194.56" incLanes=":cD1_13_0 cD2_cD1_0 cD2_cD1_1" intLanes=":cD1_0_0 :cD1_1_0 :cD1_1_1 :cD1_6_0 :cD1_6_1 :cD1_8_0 :cD1_16_0 :cD1_16_1 :cD1_18_0 :cD1_19_0"/>
    <junction id=":cD1_25_0" type="internal" x="600.80" y="190.80" incLanes=":cD1_14_0 cC1_cD1_0 cD2_cD1_0 cD2_cD1_1 cE1_cD1_1" intLanes=":cD1_1_0 :cD1_1_1 :cD1_8_0 :cD1_15_0"/>
    <junction id=":cD1_26_0" type="internal" x="594.56" y="199.11" incLanes=":cD1_18_0 cE1_cD1_0 cE1_cD1_1" intLanes=":cD1_1_0 :cD1_1_1 :cD1_3_0 :cD1_4_0 :cD1_5_0 :cD1_6_0 :cD1_6_1 :cD1_11_0 :cD1_11_1 :cD1_13_0"/>
    <junction id=":cD1_27_0" type="internal" x="590.80" y="199.20" incLanes=":cD1_19_0 cD0_cD1_1 cD2_cD1_0 cE1_cD1_0 cE1_cD1_1" intLanes=":cD1_0_0 :cD1_6_0 :cD1_6_1 :cD1_13_0"/>
    <junction id=":cD2_20_0" type="internal" x="599.11" y="405.44" incLanes=":cD2_3_0 cD1_cD2_0 cD1_cD2_1" intLanes=":cD2_6_0 :cD2_6_1 :cD2_8_0 :cD2_9_0 :cD2_10_0 :cD2_11_0 :cD2_11_1 :cD2_16_0 :cD2_16_1 :cD2_18_0"/>
    <junction id=":cD2_21_0" type="internal" x="599.20" y="409.20" incLanes=":cD2_4_0 cC2_cD2_1 cD1_cD2_0 cD1_cD2_1 cE2_cD2_0" intLanes=":cD2_5_0 :cD2_11_0 :cD2_11_1 :cD2_18_0"/>
    <junction id=":cD2_22_0" type="internal" x="605.44" y="400.89" incLanes=":cD2_8_0 cC2_cD2_0 cC2_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_3_0 :cD2_11_0 :cD2_11_1 :cD2_13_0 :cD2_14_0 :cD2_15_0 :cD2_16_0 :cD2_16_1"/>
    <junction id=":cD2_23_0" type="internal" x="609.20" y="400.80" incLanes=":cD2_9_0 cC2_cD2_0 cC2_cD2_1 cD1_cD2_0 cD3_cD2_1" intLanes=":cD2_3_0 :cD2_10_0 :cD2_16_0 :cD2_16_1"/>
    <junction id=":cD2_24_0" type="internal" x="600.89" y="394.56" incLanes=":cD2_13_0 cD3_cD2_0 cD3_cD2_1" intLanes=":cD2_0_0 :cD2_1_0 :cD2_1_1 :cD2_6_0 :cD2_6_1 :cD2_8_0 :cD2_16_0 :cD2_16_1 :cD2_18_0 :cD2_19_0"/>
    <junction id=":cD2_25_0" type="internal" x="600.80" y="390.80" incLanes=":cD2_14_0 cC2_cD2_0 cD3_cD2_0 cD3_cD2_1 cE2_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_8_0 :cD2_15_0"/>
    <junction id=":cD2_26_0" type="internal" x="594.56" y="399.11" incLanes=":cD2_18_0 cE2_cD2_0 cE2_cD2_1" intLanes=":cD2_1_0 :cD2_1_1 :cD2_3_0 :cD2_4_0 :cD2_5_0 :cD2_6_0 :cD2_6_1 :cD2_11_0 :cD2_11_1 :cD2_13_0"/>
    <junction id=":cD2_27_0" type="internal" x="590.80" y="399.20" incLanes=":cD2_19_0 cD1_cD2_1 cD3_cD2_0 cE2_cD2_0 cE2_cD2_1" intLanes=":cD2_0_0 :cD2_6_0 :cD2_6_1 :cD2_13_0"/>
    <junction id=":cD3_20_0" type="internal" x="599.11" y="605.44" incLanes=":cD3_3_0 cD2_cD3_0 cD2_cD3_1" intLanes=":cD3_6_0 :cD3_6_1 :cD3_8_0 :cD3_9_0 :cD3_10_0 :cD3_11_0 :cD3_11_1 :cD3_16_0 :cD3_16_1 :cD3_18_0"/>
    <junction id=":cD3_21_0" type="internal" x="599.20" y="609.20" incLanes=":cD3_4_0 cC3_cD3_1 cD2_cD3_0 cD2_cD3_1 cE3_cD3_0" intLanes=":cD3_5_0 :cD3_11_0 :cD3_11_1 :cD3_18_0"/>
    <junction id=":cD3_22_0" type="internal" x="605.44" y="600.89" incLanes=":cD3_8_0 cC3_cD3_0 cC3_cD3_1" intLanes=":cD3_1_0 :cD3_1_1 :cD3_3_0 :cD3_11_0 :cD3_11_1 :cD3_13_0 :cD3_14_0 :cD3_15_0 :cD3_16_0 :cD3_16_1"/>
    <junction id=":cD3_23_0" type="internal" x="609.20" y="600.80" incLanes=":cD3_9_0 cC3_cD3_0 cC3_cD3_1 cD2_cD3_0 cD4_cD3_1" intLanes=":cD3_3_0 :cD3_10_0 :cD3_16_0 :cD3_16_1"/>
    <junction id=":cD3_24_0" type="internal" x="600.89" y="594.56" incLanes=":cD3_13_0 cD4_cD3_0 cD4_cD3_1" intLanes=":cD3_0_0 :cD3_1_0 :cD3_1_1 :cD3_6_0 :cD3_6_1 :cD3_8_0 :cD3_16_0 :cD3_16_1 :cD3_18_0 :cD3_19_0"/>
    <junction id=":cD3_25_0" type="internal" x="600.80" y="590.80" incLanes=":cD3_14_0 cC3_cD3_0 cD4_cD3_0 cD4_cD3_1 cE3_cD3_1" intLanes=":cD3_1_0 :cD3_1_1 :cD3_8_0 :cD3_15_0"/>
    <junction id=":cD3_26_0" type="internal" x="594.56" y="599.11" incLanes=":cD3_18_0 cE3_cD3_0 cE3_cD3_1" intLanes=":cD3_1_0 :cD3_1_1 :cD3_3_0 :cD3_4_0 :cD3_5_0 :cD3_6_0 :cD3_6_1 :cD3_11_0 :cD3_11_1 :cD3_13_0"/>
    <junction id=":cD3_27_0" type="internal" x="590.80" y="599.20" incLanes=":cD3_19_0 cD2_cD3_1 cD4_cD3_0 cE3_cD3_0 cE3_cD3_1" intLanes=":cD3_0_0 :cD3_6_0 :cD3_6_1 :cD3_13_0"/>
    <junction id=":cD4_20_0" type="internal" x="599.11" y="805.44" incLanes=":cD4_3_0 cD3_cD4_0 cD3_cD4_1" intLanes=":cD4_6_0 :cD4_6_1 :cD4_8_0 :cD4_9_0 :cD4_10_0 :cD4_11_0 :cD4_11_1 :cD4_16_0 :cD4_16_1 :cD4_18_0"/>
    <junction id=":cD4_21_0" type="internal" x="599.20" y="809.20" incLanes=":cD4_4_0 cC4_cD4_1 cD3_cD4_0 cD3_cD4_1 cE4_cD4_0" intLanes=":cD4_5_0 :cD4_11_0 :cD4_11_1 :cD4_18_0"/>
    <junction id=":cD4_22_0" type="internal" x="605.44" y="800.89" incLanes=":cD4_8_0 cC4_cD4_0 cC4_cD4_1" intLanes=":cD4_1_0 :cD4_1_1 :cD4_3_0 :cD4_11_0 :cD4_11_1 :cD4_13_0 :cD4_14_0 :cD4_15_0 :cD4_16_0 :cD4_16_1"/>
    <junction id=":cD4_23_0" type="internal" x="609.20" y="800.80" incLanes=":cD4_9_0 cC4_cD4_0 cC4_cD4_1 cD3_cD4_0 cD5_cD4_1" intLanes=":cD4_3_0 :cD4_10_0 :cD4_16_0 :cD4_16_1"/>
    <junction id=":cD4_24_0" type="internal" x="600.89" y="794.56" incLanes=":cD4_13_0 cD5_cD4_0 cD5_cD4_1" intLanes=":cD4_0_0 :cD4_1_0 :cD4_1_1 :cD4_6_0 :cD4_6_1 :cD4_8_0 :cD4_16_0 :cD4_16_1 :cD4_18_0 :cD4_19_0"/>
    <junction id=":cD4_25_0" type="internal" x="600.80" y="790.80" incLanes=":cD4_14_0 cC4_cD4_0 cD5_cD4_0 cD5_cD4_1 cE4_cD4_1" intLanes=":cD4_1_0 :cD4_1_1 :cD4_8_0 :cD4_15_0"/>
    <junction id=":cD4_26_0" type="internal" x="594.56" y="799.11" incLanes=":cD4_18_0 cE4_cD4_0 cE4_cD4_1" intLanes=":cD4_1_0 :cD4_1_1 :cD4_3_0 :cD4_4_0 :cD4_5_0 :cD4_6_0 :cD4_6_1 :cD4_11_0 :cD4_11_1 :cD4_13_0"/>
    <junction id=":cD4_27_0" type="internal" x="590.80" y="799.20" incLanes=":cD4_19_0 cD3_cD4_1 cD5_cD4_0 cE4_cD4_0 cE4_cD4_1" intLanes=":cD4_0_0 :cD4_6_0 :cD4_6_1 :cD4_13_0"/>
    <junction id=":cD5_20_0" type="internal" x="599.11" y="1005.44" incLanes=":cD5_3_0 cD4_cD5_0 cD4_cD5_1" intLanes=":cD5_6_0 :cD5_6_1 :cD5_8_0 :cD5_9_0 :cD5_10_0 :cD5_11_0 :cD5_11_1 :cD5_16_0 :cD5_16_1 :cD5_18_0"/>
    <junction id=":cD5_21_0" type="internal" x="599.20" y="1009.20" incLanes=":cD5_4_0 cC5_cD5_1 cD4_cD5_0 cD4_cD5_1 cE5_cD5_0" intLanes=":cD5_5_0 :cD5_11_0 :cD5_11_1 :cD5_18_0"/>
    <junction id=":cD5_22_0" type="internal" x="605.44" y="1000.89" incLanes=":cD5_8_0 cC5_cD5_0 cC5_cD5_1" intLanes=":cD5_1_0 :cD5_1_1 :cD5_3_0 :cD5_11_0 :cD5_11_1 :cD5_13_0 :cD5_14_0 :cD5_15_0 :cD5_16_0 :cD5_16_1"/>
    <junction id=":cD5_23_0" type="internal" x="609.20" y="1000.80" incLanes=":cD5_9_0 cC5_cD5_0 cC5_cD5_1 cD4_cD5_0 rN3_cD5_1" intLanes=":cD5_3_0 :cD5_10_0 :cD5_16_0 :cD5_16_1"/>
    <junction id=":cD5_24_0" type="internal" x="600.89" y="994.56" incLanes=":cD5_13_0 rN3_cD5_0 rN3_cD5_1" intLanes=":cD5_0_0 :cD5_1_0 :cD5_1_1 :cD5_6_0 :cD5_6_1 :cD5_8_0 :cD5_16_0 :cD5_16_1 :cD5_18_0 :cD5_19_0"/>
    <junction id=":cD5_25_0" type="internal" x="600.80" y="990.80" incLanes=":cD5_14_0 cC5_cD5_0 cE5_cD5_1 rN3_cD5_0 rN3_cD5_1" intLanes=":cD5_1_0 :cD5_1_1 :cD5_8_0 :cD5_15_0"/>
    <junction id=":cD5_26_0" type="internal" x="594.56" y="999.11" incLanes=":cD5_18_0 cE5_cD5_0 cE5_cD5_1" intLanes=":cD5_1_0 :cD5_1_1 :cD5_3_0 :cD5_4_0 :cD5_5_0 :cD5_6_0 :cD5_6_1 :cD5_11_0 :cD5_11_1 :cD5_13_0"/>
    <junction id=":cD5_27_0" type="internal" x="590.80" y="999.20" incLanes=":cD5_19_0 cD4_cD5_1 cE5_cD5_0 cE5_cD5_1 rN3_cD5_0" intLanes=":cD5_0_0 :cD5_6_0 :cD5_6_1 :cD5_13_0"/>
    <junction id=":cE0_20_0" type="internal" x="799.11" y="5.44" incLanes=":cE0_3_0 rS4_cE0_0 rS4_cE0_1" intLanes=":cE0_6_0 :cE0_6_1 :cE0_8_0 :cE0_9_0 :cE0_10_0 :cE0_11_0 :cE0_11_1 :cE0_16_0 :cE0_16_1 :cE0_18_0"/>
    <junction id=":cE0_21_0" type="internal" x="799.20" y="9.20" incLanes=":cE0_4_0 cD0_cE0_1 cF0_cE0_0 rS4_cE0_0 rS4_cE0_1" intLanes=":cE0_5_0 :cE0_11_0 :cE0_11_1 :cE0_18_0"/>
    <junction id=":cE0_22_0" type="internal" x="805.44" y="0.89" incLanes=":cE0_8_0 cD0_cE0_0 cD0_cE0_1" intLanes=":cE0_1_0 :cE0_1_1 :cE0_3_0 :cE0_11_0 :cE0_11_1 :cE0_13_0 :cE0_14_0 :cE0_15_0 :cE0_16_0 :cE0_16_1"/>
    <junction id=":cE0_23_0" type="internal" x="809.20" y="0.80" incLanes=":cE0_9_0 cD0_cE0_0 cD0_cE0_1 cE1_cE0_1 rS4_cE0_0" intLanes=":cE0_3_0 :cE0_10_0 :cE0_16_0 :cE0_16_1"/>
    <junction id=":cE0_24_0" type="internal" x="800.89" y="-5.44" incLanes=":cE0_13_0 cE1_cE0_0 cE1_cE0_1" intLanes=":cE0_0_0 :cE0_1_0 :cE0_1_1 :cE0_6_0 :cE0_6_1 :cE0_8_0 :cE0_16_0 :cE0_16_1 :cE0_18_0 :cE0_19_0"/>
    <junction id=":cE0_25_0" type="internal" x="800.80" y="-9.20" incLanes=":cE0_14_0 cD0_cE0_0 cE1_cE0_0 cE1_cE0_1 cF0_cE0_1" intLanes=":cE0_1_0 :cE0_1_1 :cE0_8_0 :cE0_15_0"/>
    <junction id=":cE0_26_0" type="internal" x="794.56" y="-0.89" incLanes=":cE0_18_0 cF0_cE0_0 cF0_cE0_1" intLanes=":cE0_1_0 :cE0_1_1 :cE0_3_0 :cE0_4_0 :cE0_5_0 :cE0_6_0 :cE0_6_1 :cE0_11_0 :cE0_11_1 :cE0_13_0"/>
    <junction id=":cE0_27_0" type="internal" x="790.80" y="-0.80" incLanes=":cE0_19_0 cE1_cE0_0 cF0_cE0_0 cF0_cE0_1 rS4_cE0_1" intLanes=":cE0_0_0 :cE0_6_0 :cE0_6_1 :cE0_13_0"/>
    <junction id=":cE1_20_0" type="internal" x="799.11" y="205.44" incLanes=":cE1_3_0 cE0_cE1_0 cE0_cE1_1" intLanes=":cE1_6_0 :cE1_6_1 :cE1_8_0 :cE1_9_0 :cE1_10_0 :cE1_11_0 :cE1_11_1 :cE1_16_0 :cE1_16_1 :cE1_18_0"/>
    <junction id=":cE1_21_0" type="internal" x="799.20" y="209.20" incLanes=":cE1_4_0 cD1_cE1_1 cE0_cE1_0 cE0_cE1_1 cF1_cE1_0" intLanes=":cE1_5_0 :cE1_11_0 :cE1_11_1 :cE1_18_0"/>
    <junction id=":cE1_22_0" type="internal" x="805.44" y="200.89" incLanes=":cE1_8_0 cD1_cE1_0 cD1_cE1_1" intLanes=":cE1_1_0 :cE1_1_1 :cE1_3_0 :cE1_11_0 :cE1_11_1 :cE1_13_0 :cE1_14_0 :cE1_15_0 :cE1_16_0 :cE1_16_1"/>
    <junction id=":cE1_23_0" type="internal" x="809.20" y="200.80" incLanes=":cE1_9_0 cD1_cE1_0 cD1_cE1_1 cE0_cE1_0 cE2_cE1_1" intLanes=":cE1_3_0 :cE1_10_0 :cE1_16_0 :cE1_16_1"/>
    <junction id=":cE1_24_0" type="internal" x="800.89" y="194.56" incLanes=":cE1_13_0 cE2_cE1_0 cE2_cE1_1" intLanes=":cE1_0_0 :cE1_1_0 :cE1_1_1 :cE1_6_0 :cE1_6_1 :cE1_8_0 :cE1_16_0 :cE1_16_1 :cE1_18_0 :cE1_19_0"/>
    <junction id=":cE1_25_0" type="internal" x="800.80" y="190.80" incLanes=":cE1_14_0 cD1_cE1_0 cE2_cE1_0 cE2_cE1_1 cF1_cE1_1" intLanes=":cE1_1_0 :cE1_1_1 :cE1_8_0 :cE1_15_0"/>
    <junction id=":cE1_26_0" type="internal" x="794.56" y="199.11" incLanes=":cE1_18_0 cF1_cE1_0 cF1_cE1_1" intLanes=":cE1_1_0 :cE1_1_1 :cE1_3_0 :cE1_4_0 :cE1_5_0 :cE1_6_0 :cE1_6_1 :cE1_11_0 :cE1_11_1 :cE1_13_0"/>
    <junction id=":cE1_27_0" type="internal" x="790.80" y="199.20" incLanes=":cE1_19_0 cE0_cE1_1 cE2_cE1_0 cF1_cE1_0 cF1_cE1_1" intLanes=":cE1_0_0 :cE1_6_0 :cE1_6_1 :cE1_13_0"/>
    <junction id=":cE2_20_0" type="internal" x="799.11" y="405.44" incLanes=":cE2_3_0 cE1_cE2_0 cE1_cE2_1" intLanes=":cE2_6_0 :cE2_6_1 :cE2_8_0 :cE2_9_0 :cE2_10_0 :cE2_11_0 :cE2_11_1 :cE2_16_0 :cE2_16_1 :cE2_18_0"/>
    <junction id=":cE2_21_0" type="internal" x="799.20" y="409.20" incLanes=":cE2_4_0 cD2_cE2_1 cE1_cE2_0 cE1_cE2_1 cF2_cE2_0" intLanes=":cE2_5_0 :cE2_11_0 :cE2_11_1 :cE2_18_0"/>
    <junction id=":cE2_22_0" type="internal" x="805.44" y="400.89" incLanes=":cE2_8_0 cD2_cE2_0 cD2_cE2_1" intLanes=":cE2_1_0 :cE2_1_1 :cE2_3_0 :cE2_11_0 :cE2_11_1 :cE2_13_0 :cE2_14_0 :cE2_15_0 :cE2_16_0 :cE2_16_1"/>
    <junction id=":cE2_23_0" type="internal" x="809.20" y="400.80" incLanes=":cE2_9_0 cD2_cE2_0 cD2_cE2_1 cE1_cE2_0 cE3_cE2_1" intLanes=":cE2_3_0 :cE2_10_0 :cE2_16_0 :cE2_16_1"/>
    <junction id=":cE2_24_0" type="internal" x="800.89" y="394.56" incLanes=":cE2_13_0 cE3_cE2_0 cE3_cE2_1" intLanes=":cE2_0_0 :cE2_1_0 :cE2_1_1 :cE2_6_0 :cE2_6_1 :cE2_8_0 :cE2_16_0 :cE2_16_1 :cE2_18_0 :cE2_19_0"/>
    <junction id=":cE2_25_0" type="internal" x="800.80" y="390.80" incLanes=":cE2_14_0 cD2_cE2_0 cE3_cE2_0 cE3_cE2_1 cF2_cE2_1" intLanes=":cE2_1_0 :cE2_1_1 :cE2_8_0 :cE2_15_0"/>
    <junction id=":cE2_26_0" type="internal" x="794.56" y="399.11" incLanes=":cE2_18_0 cF2_cE2_0 cF2_cE2_1" intLanes=":cE2_1_0 :cE2_1_1 :cE2_3_0 :cE2_4_0 :cE2_5_0 :cE2_6_0 :cE2_6_1 :cE2_11_0 :cE2_11_1 :cE2_13_0"/>
    <junction id=":cE2_27_0" type="internal" x="790.80" y="399.20" incLanes=":cE2_19_0 cE1_cE2_1 cE3_cE2_0 cF2_cE2_0 cF2_cE2_1" intLanes=":cE2_0_0 :cE2_6_0 :cE2_6_1 :cE2_13_0"/>
    <junction id=":cE3_20_0" type="internal" x="799.11" y="605.44" incLanes=":cE3_3_0 cE2_cE3_0 cE2_cE3_1" intLanes=":cE3_6_0 :cE3_6_1 :cE3_8_0 :cE3_9_0 :cE3_10_0 :cE3_11_0 :cE3_11_1 :cE3_16_0 :cE3_16_1 :cE3_18_0"/>
    <junction id=":cE3_21_0" type="internal" x="799.20" y="609.20" incLanes=":cE3_4_0 cD3_cE3_1 cE2_cE3_0 cE2_cE3_1 cF3_cE3_0" intLanes=":cE3_5_0 :cE3_11_0 :cE3_11_1 :cE3_18_0"/>
    <junction id=":cE3_22_0" type="internal" x="805.44" y="600.89" incLanes=":cE3_8_0 cD3_cE3_0 cD3_cE3_1" intLanes=":cE3_1_0 :cE3_1_1 :cE3_3_0 :cE3_11_0 :cE3_11_1 :cE3_13_0 :cE3_14_0 :cE3_15_0 :cE3_16_0 :cE3_16_1"/>
    <junction id=":cE3_23_0" type="internal" x="809.20" y="600.80" incLanes=":cE3_9_0 cD3_cE3_0 cD3_cE3_1 cE2_cE3_0 cE4_cE3_1" intLanes=":cE3_3_0 :cE3_10_0 :cE3_16_0 :cE3_16_1"/>
    <junction id=":cE3_24_0" type="internal" x="800.89" y="594.56" incLanes=":cE3_13_0 cE4_cE3_0 cE4_cE3_1" intLanes=":cE3_0_0 :cE3_1_0 :cE3_1_1 :cE3_6_0 :cE3_6_1 :cE3_8_0 :cE3_16_0 :cE3_16_1 :cE3_18_0 :cE3_19_0"/>
    <junction id=":cE3_25_0" type="internal" x="800.80" y="590.80" incLanes=":cE3_14_0 cD3_cE3_0 cE4_cE3_0 cE4_cE3_1 cF3_cE3_1" intLanes=":cE3_1_0 :cE3_1_1 :cE3_8_0 :cE3_15_0"/>
    <junction id=":cE3_26_0" type="internal" x="794.56" y="599.11" incLanes=":cE3_18_0 cF3_cE3_0 cF3_cE3_1" intLanes=":cE3_1_0 :cE3_1_1 :cE3_3_0 :cE3_4_0 :cE3_5_0 :cE3_6_0 :cE3_6_1 :cE3_11_0 :cE3_11_1 :cE3_13_0"/>
    <junction id=":cE3_27_0" type="internal" x="790.80" y="599.20" incLanes=":cE3_19_0 cE2_cE3_1 cE4_cE3_0 cF3_cE3_0 cF3_cE3_1" intLanes=":cE3_0_0 :cE3_6_0 :cE3_6_1 :cE3_13_0"/>
    <junction id=":cE4_20_0" type="internal" x="799.11" y="805.44" incLanes=":cE4_3_0 cE3_cE4_0 cE3_cE4_1" intLanes=":cE4_6_0 :cE4_6_1 :cE4_8_0 :cE4_9_0 :cE4_10_0 :cE4_11_0 :cE4_11_1 :cE4_16_0 :cE4_16_1 :cE4_18_0"/>
    <junction id=":cE4_21_0" type="internal" x="799.20" y="809.20" incLanes=":cE4_4_0 cD4_cE4_1 cE3_cE4_0 cE3_cE4_1 cF4_cE4_0" intLanes=":cE4_5_0 :cE4_11_0 :cE4_11_1 :cE4_18_0"/>
    <junction id=":cE4_22_0" type="internal" x="805.44" y="800.89" incLanes=":cE4_8_0 cD4_cE4_0 cD4_cE4_1" intLanes=":cE4_1_0 :cE4_1_1 :cE4_3_0 :cE4_11_0 :cE4_11_1 :cE4_13_0 :cE4_14_0 :cE4_15_0 :cE4_16_0 :cE4_16_1"/>
    <junction id=":cE4_23_0" type="internal" x="809.20" y="800.80" incLanes=":cE4_9_0 cD4_cE4_0 cD4_cE4_1 cE3_cE4_0 cE5_cE4_1" intLanes=":cE4_3_0 :cE4_10_0 :cE4_16_0 :cE4_16_1"/>
    <junction id=":cE4_24_0" type="internal" x="800.89" y="794.56" incLanes=":cE4_13_0 cE5_cE4_0 cE5_cE4_1" intLanes=":cE4_0_0 :cE4_1_0 :cE4_1_1 :cE4_6_0 :cE4_6_1 :cE4_8_0 :cE4_16_0 :cE4_16_1 :cE4_18_0 :cE4_19_0"/>
    <junction id=":cE4_25_0" type="internal" x="800.80" y="790.80" incLanes=":cE4_14_0 cD4_cE4_0 cE5_cE4_0 cE5_cE4_1 cF4_cE4_1" intLanes=":cE4_1_0 :cE4_1_1 :cE4_8_0 :cE4_15_0"/>
    <junction id=":cE4_26_0" type="internal" x="794.56" y="799.11" incLanes=":cE4_18_0 cF4_cE4_0 cF4_cE4_1" intLanes=":cE4_1_0 :cE4_1_1 :cE4_3_0 :cE4_4_0 :cE4_5_0 :cE4_6_0 :cE4_6_1 :cE4_11_0 :cE4_11_1 :cE4_13_0"/>
    <junction id=":cE4_27_0" type="internal" x="790.80" y="799.20" incLanes=":cE4_19_0 cE3_cE4_1 cE5_cE4_0 cF4_cE4_0 cF4_cE4_1" intLanes=":cE4_0_0 :cE4_6_0 :cE4_6_1 :cE4_13_0"/>
    <junction id=":cE5_20_0" type="internal" x="799.11" y="1005.44" incLanes=":cE5_3_0 cE4_cE5_0 cE4_cE5_1" intLanes=":cE5_6_0 :cE5_6_1 :cE5_8_0 :cE5_9_0 :cE5_10_0 :cE5_11_0 :cE5_11_1 :cE5_16_0 :cE5_16_1 :cE5_18_0"/>
    <junction id=":cE5_21_0" type="internal" x="799.20" y="1009.20" incLanes=":cE5_4_0 cD5_cE5_1 cE4_cE5_0 cE4_cE5_1 cF5_cE5_0" intLanes=":cE5_5_0 :cE5_11_0 :cE5_11_1 :cE5_18_0"/>
    <junction id=":cE5_22_0" type="internal" x="805.44" y="1000.89" incLanes=":cE5_8_0 cD5_cE5_0 cD5_cE5_1" intLanes=":cE5_1_0 :cE5_1_1 :cE5_3_0 :cE5_11_0 :cE5_11_1 :cE5_13_0 :cE5_14_0 :cE5_15_0 :cE5_16_0 :cE5_16_1"/>
    <junction id=":cE5_23_0" type="internal" x="809.20" y="1000.80" incLanes=":cE5_9_0 cD5_cE5_0 cD5_cE5_1 cE4_cE5_0 rN4_cE5_1" intLanes=":cE5_3_0 :cE5_10_0 :cE5_16_0 :cE5_16_1"/>
    <junction id=":cE5_24_0" type="internal" x="800.89" y="994.56" incLanes=":cE5_13_0 rN4_cE5_0 rN4_cE5_1" intLanes=":cE5_0_0 :cE5_1_0 :cE5_1_1 :cE5_6_0 :cE5_6_1 :cE5_8_0 :cE5_16_0 :cE5_16_1 :cE5_18_0 :cE5_19_0"/>
    <junction id=":cE5_25_0" type="internal" x="800.80" y="990.80" incLanes=":cE5_14_0 cD5_cE5_0 cF5_cE5_1 rN4_cE5_0 rN4_cE5_1" intLanes=":cE5_1_0 :cE5_1_1 :cE5_8_0 :cE5_15_0"/>
    <junction id=":cE5_26_0" type="internal" x="794.56" y="999.11" incLanes=":cE5_18_0 cF5_cE5_0 cF5_cE5_1" intLanes=":cE5_1_0 :cE5_1_1 :cE5_3_0 :cE5_4_0 :cE5_5_0 :cE5_6_0 :cE5_6_1 :cE5_11_0 :cE5_11_1 :cE5_13_0"/>
    <junction id=":cE5_27_0" type="internal" x="790.80" y="999.20" incLanes=":cE5_19_0 cE4_cE5_1 cF5_cE5_0 cF5_cE5_1 rN4_cE5_0" intLanes=":cE5_0_0 :cE5_6_0 :cE5_6_1 :cE5_13_0"/>
    <junction id=":cF1_20_0" type="internal" x="999.11" y="205.44" incLanes=":cF1_3_0 cF0_cF1_0 cF0_cF1_1" intLanes=":cF1_6_0 :cF1_6_1 :cF1_8_0 :cF1_9_0 :cF1_10_0 :cF1_11_0 :cF1_11_1 :cF1_16_0 :cF1_16_1 :cF1_18_0"/>
    <junction id=":cF1_21_0" type="internal" x="999.20" y="209.20" incLanes=":cF1_4_0 cE1_cF1_1 cF0_cF1_0 cF0_cF1_1 rE1_cF1_0" intLanes=":cF1_5_0 :cF1_11_0 :cF1_11_1 :cF1_18_0"/>
    <junction id=":cF1_22_0" type="internal" x="1005.44" y="200.89" incLanes=":cF1_8_0 cE1_cF1_0 cE1_cF1_1" intLanes=":cF1_1_0 :cF1_1_1 :cF1_3_0 :cF1_11_0 :cF1_11_1 :cF1_13_0 :cF1_14_0 :cF1_15_0 :cF1_16_0 :cF1_16_1"/>
    <junction id=":cF1_23_0" type="internal" x="1009.20" y="200.80" incLanes=":cF1_9_0 cE1_cF1_0 cE1_cF1_1 cF0_cF1_0 cF2_cF1_1" intLanes=":cF1_3_0 :cF1_10_0 :cF1_16_0 :cF1_16_1"/>
    <junction id=":cF1_24_0" type="internal" x="1000.89" y="194.56" incLanes=":cF1_13_0 cF2_cF1_0 cF2_cF1_1" intLanes=":cF1_0_0 :cF1_1_0 :cF1_1_1 :cF1_6_0 :cF1_6_1 :cF1_8_0 :cF1_16_0 :cF1_16_1 :cF1_18_0 :cF1_19_0"/>
    <junction id=":cF1_25_0" type="internal" x="1000.80" y="190.80" incLanes=":cF1_14_0 cE1_cF1_0 cF2_cF1_0 cF2_cF1_1 rE1_cF1_1" intLanes=":cF1_1_0 :cF1_1_1 :cF1_8_0 :cF1_15_0"/>
    <junction id=":cF1_26_0" type="internal" x="994.56" y="199.11" incLanes=":cF1_18_0 rE1_cF1_0 rE1_cF1_1" intLanes=":cF1_1_0 :cF1_1_1 :cF1_3_0 :cF1_4_0 :cF1_5_0 :cF1_6_0 :cF1_6_1 :cF1_11_0 :cF1_11_1 :cF1_13_0"/>
    <junction id=":cF1_27_0" type="internal" x="990.80" y="199.20" incLanes=":cF1_19_0 cF0_cF1_1 cF2_cF1_0 rE1_cF1_0 rE1_cF1_1" intLanes=":cF1_0_0 :cF1_6_0 :cF1_6_1 :cF1_13_0"/>
    <junction id=":cF2_20_0" type="internal" x="999.11" y="405.44" incLanes=":cF2_3_0 cF1_cF2_0 cF1_cF2_1" intLanes=":cF2_6_0 :cF2_6_1 :cF2_8_0 :cF2_9_0 :cF2_10_0 :cF2_11_0 :cF2_11_1 :cF2_16_0 :cF2_16_1 :cF2_18_0"/>
    <junction id=":cF2_21_0" type="internal" x="999.20" y="409.20" incLanes=":cF2_4_0 cE2_cF2_1 cF1_cF2_0 cF1_cF2_1 rE2_cF2_0" intLanes=":cF2_5_0 :cF2_11_0 :cF2_11_1 :cF2_18_0"/>
    <junction id=":cF2_22_0" type="internal" x="1005.44" y="400.89" incLanes=":cF2_8_0 cE2_cF2_0 cE2_cF2_1" intLanes=":cF2_1_0 :cF2_1_1 :cF2_3_0 :cF2_11_0 :cF2_11_1 :cF2_13_0 :cF2_14_0 :cF2_15_0 :cF2_16_0 :cF2_16_1"/>
    <junction id=":cF2_23_0" type="internal" x="1009.20" y="400.80" incLanes=":cF2_9_0 cE2_cF2_0 cE2_cF2_1 cF1_cF2_0 cF3_cF2_1" intLanes=":cF2_3_0 :cF2_10_0 :cF2_16_0 :cF2_16_1"/>
    <junction id=":cF2_24_0" type="internal" x="1000.89" y="394.56" incLanes=":cF2_13_0 cF3_cF2_0 cF3_cF2_1" intLanes=":cF2_0_0 :cF2_1_0 :cF2_1_1 :cF2_6_0 :cF2_6_1 :cF2_8_0 :cF2_16_0 :cF2_16_1 :cF2_18_0 :cF2_19_0"/>
    <junction id=":cF2_25_0" type="internal" x="1000.80" y="390.80" incLanes=":cF2_14_0 cE2_cF2_0 cF3_cF2_0 cF3_cF2_1 rE2_cF2_1" intLanes=":cF2_1_0 :cF2_1_1 :cF2_8_0 :cF2_15_0"/>
    <junction id=":cF2_26_0" type="internal" x="994.56" y="399.11" incLanes=":cF2_18_0 rE2_cF2_0 rE2_cF2_1" intLanes=":cF2_1_0 :cF2_1_1 :cF2_3_0 :cF2_4_0 :cF2_5_0 :cF2_6_0 :cF2_6_1 :cF2_11_0 :cF2_11_1 :cF2_13_0"/>
    <junction id=":cF2_27_0" type="internal" x="990.80" y="399.20" incLanes=":cF2_19_0 cF1_cF2_1 cF3_cF2_0 rE2_cF2_0 rE2_cF2_1" intLanes=":cF2_0_0 :cF2_6_0 :cF2_6_1 :cF2_13_0"/>
    <junction id=":cF3_20_0" type="internal" x="999.11" y="605.44" incLanes=":cF3_3_0 cF2_cF3_0 cF2_cF3_1" intLanes=":cF3_6_0 :cF3_6_1 :cF3_8_0 :cF3_9_0 :cF3_10_0 :cF3_11_0 :cF3_11_1 :cF3_16_0 :cF3_16_1 :cF3_18_0"/>
    <junction id=":cF3_21_0" type="internal" x="999.20" y="609.20" incLanes=":cF3_4_0 cE3_cF3_1 cF2_cF3_0 cF2_cF3_1 rE3_cF3_0" intLanes=":cF3_5_0 :cF3_11_0 :cF3_11_1 :cF3_18_0"/>
    <junction id=":cF3_22_0" type="internal" x="1005.44" y="600.89" incLanes=":cF3_8_0 cE3_cF3_0 cE3_cF3_1" intLanes=":cF3_1_0 :cF3_1_1 :cF3_3_0 :cF3_11_0 :cF3_11_1 :cF3_13_0 :cF3_14_0 :cF3_15_0 :cF3_16_0 :cF3_16_1"/>
    <junction id=":cF3_23_0" type="internal" x="1009.20" y="600.80" incLanes=":cF3_9_0 cE3_cF3_0 cE3_cF3_1 cF2_cF3_0 cF4_cF3_1" intLanes=":cF3_3_0 :cF3_10_0 :cF3_16_0 :cF3_16_1"/>
    <junction id=":cF3_24_0" type="internal" x="1000.89" y="594.56" incLanes=":cF3_13_0 cF4_cF3_0 cF4_cF3_1" intLanes=":cF3_0_0 :cF3_1_0 :cF3_1_1 :cF3_6_0 :cF3_6_1 :cF3_8_0 :cF3_16_0 :cF3_16_1 :cF3_18_0 :cF3_19_0"/>
    <junction id=":cF3_25_0" type="internal" x="1000.80" y="590.80" incLanes=":cF3_14_0 cE3_cF3_0 cF4_cF3_0 cF4_cF3_1 rE3_cF3_1" intLanes=":cF3_1_0 :cF3_1_1 :cF3_8_0 :cF3_15_0"/>
    <junction id=":cF3_26_0" type="internal" x="994.56" y="599.11" incLanes=":cF3_18_0 rE3_cF3_0 rE3_cF3_1" intLanes=":cF3_1_0 :cF3_1_1 :cF3_3_0 :cF3_4_0 :cF3_5_0 :cF3_6_0 :cF3_6_1 :cF3_11_0 :cF3_11_1 :cF3_13_0"/>
    <junction id=":cF3_27_0" type="internal" x="990.80" y="599.20" incLanes=":cF3_19_0 cF2_cF3_1 cF4_cF3_0 rE3_cF3_0 rE3_cF3_1" intLanes=":cF3_0_0 :cF3_6_0 :cF3_6_1 :cF3_13_0"/>
    <junction id=":cF4_20_0" type="internal" x="999.11" y="805.44" incLanes=":cF4_3_0 cF3_cF4_0 cF3_cF4_1" intLanes=":cF4_6_0 :cF4_6_1 :cF4_8_0 :cF4_9_0 :cF4_10_0 :cF4_11_0 :cF4_11_1 :cF4_16_0 :cF4_16_1 :cF4_18_0"/>
    <junction id=":cF4_21_0" type="internal" x="999.20" y="809.20" incLanes=":cF4_4_0 cE4_cF4_1 cF3_cF4_0 cF3_cF4_1 rE4_cF4_0" intLanes=":cF4_5_0 :cF4_11_0 :cF4_11_1 :cF4_18_0"/>
    <junction id=":cF4_22_0" type="internal" x="1005.44" y="800.89" incLanes=":cF4_8_0 cE4_cF4_0 cE4_cF4_1" intLanes=":cF4_1_0 :cF4_1_1 :cF4_3_0 :cF4_11_0 :cF4_11_1 :cF4_13_0 :cF4_14_0 :cF4_15_0 :cF4_16_0 :cF4_16_1"/>
    <junction id=":cF4_23_0" type="internal" x="1009.20" y="800.80" incLanes=":cF4_9_0 cE4_cF4_0 cE4_cF4_1 cF3_cF4_0 cF5_cF4_1" intLanes=":cF4_3_0 :cF4_10_0 :cF4_16_0 :cF4_16_1"/>
    <junction id=":cF4_24_0" type="internal" x="1000.89" y="794.56" incLanes=":cF4_13_0 cF5_cF4_0 cF5_cF4_1" intLanes=":cF4_0_0 :cF4_1_0 :cF4_1_1 :cF4_6_0 :cF4_6_1 :cF4_8_0 :cF4_16_0 :cF4_16_1 :cF4_18_0 :cF4_19_0"/>
    <junction id=":cF4_25_0" type="internal" x="1000.80" y="790.80" incLanes=":cF4_14_0 cE4_cF4_0 cF5_cF4_0 cF5_cF4_1 rE4_cF4_1" intLanes=":cF4_1_0 :cF4_1_1 :cF4_8_0 :cF4_15_0"/>
    <junction id=":cF4_26_0" type="internal" x="994.56" y="799.11" incLanes=":cF4_18_0 rE4_cF4_0 rE4_cF4_1" intLanes=":cF4_1_0 :cF4_1_1 :cF4_3_0 :cF4_4_0 :cF4_5_0 :cF4_6_0 :cF4_6_1 :cF4_11_0 :cF4_11_1 :cF4_13_0"/>
    <junction id=":cF4_27_0" type="internal" x="990.80" y="799.20" incLanes=":cF4_19_0 cF3_cF4_1 cF5_cF4_0 rE4_cF4_0 rE4_cF4_1" intLanes=":cF4_0_0 :cF4_6_0 :cF4_6_1 :cF4_13_0"/>
    <junction id=":h1fa_9_0" type="internal" x="-6196.80" y="400.96" incLanes=":h1fa_1_0 h1fe_h1fa_0" intLanes=":h1fa_4_0 :h1fa_5_0 :h1fa_6_0 :h1fa_7_0"/>
    <junction id=":h1fa_10_0" type="internal" x="-6194.00" y="400.80" incLanes=":h1fa_2_0 h1fb_h1fa_0 h1fe_h1fa_0" intLanes=":h1fa_3_0 :h1fa_7_0"/>
    <junction id=":h1fa_11_0" type="internal" x="-6206.00" y="399.20" incLanes=":h1fa_8_0 h1f_h1fa_0 h1fb_h1fa_0" intLanes=":h1fa_0_0 :h1fa_4_0"/>
    <junction id=":h1m_11_0" type="internal" x="-2496.44" y="400.89" incLanes=":h1m_2_0 s1i_h1m_0 s1i_h1m_1" intLanes=":h1m_5_0 :h1m_6_0 :h1m_7_0 :h1m_8_0 :h1m_8_1"/>
    <junction id=":h1m_12_0" type="internal" x="-2494.00" y="400.80" incLanes=":h1m_3_0 h1ma_h1m_0 s1i_h1m_0 s1i_h1m_1" intLanes=":h1m_4_0 :h1m_8_0 :h1m_8_1"/>
    <junction id=":h1m_13_0" type="internal" x="-2506.00" y="399.20" incLanes=":h1m_10_0 h1ma_h1m_0 rW2_h1m_0 rW2_h1m_1" intLanes=":h1m_0_0 :h1m_0_1 :h1m_5_0"/>
    <junction id=":h1ma_9_0" type="internal" x="-2500.96" y="203.20" incLanes=":h1ma_1_0 h1me_h1ma_0" intLanes=":h1ma_4_0 :h1ma_5_0 :h1ma_6_0 :h1ma_7_0"/>
    <junction id=":h1ma_10_0" type="internal" x="-2500.80" y="206.00" incLanes=":h1ma_2_0 h1mb_h1ma_0 h1me_h1ma_0" intLanes=":h1ma_3_0 :h1ma_7_0"/>
    <junction id=":h1ma_11_0" type="internal" x="-2499.20" y="194.00" incLanes=":h1ma_8_0 h1m_h1ma_0 h1mb_h1ma_0" intLanes=":h1ma_0_0 :h1ma_4_0"/>
    <junction id=":h2fa_9_0" type="internal" x="7206.00" y="600.80" incLanes=":h2fa_5_0 h2f_h2fa_0 h2fb_h2fa_0" intLanes=":h2fa_1_0 :h2fa_6_0"/>
    <junction id=":h2fa_10_0" type="internal" x="7196.80" y="599.04" incLanes=":h2fa_7_0 h2fe_h2fa_0" intLanes=":h2fa_1_0 :h2fa_2_0 :h2fa_3_0 :h2fa_4_0"/>
    <junction id=":h2fa_11_0" type="internal" x="7194.00" y="599.20" incLanes=":h2fa_8_0 h2fb_h2fa_0 h2fe_h2fa_0" intLanes=":h2fa_0_0 :h2fa_4_0"/>
    <junction id=":h2m_11_0" type="internal" x="3506.00" y="600.80" incLanes=":h2m_6_0 h2ma_h2m_0 rE3_h2m_0 rE3_h2m_1" intLanes=":h2m_1_0 :h2m_7_0 :h2m_7_1"/>
    <junction id=":h2m_12_0" type="internal" x="3496.44" y="599.11" incLanes=":h2m_9_0 s2i_h2m_0 s2i_h2m_1" intLanes=":h2m_1_0 :h2m_2_0 :h2m_3_0 :h2m_4_0 :h2m_4_1"/>
    <junction id=":h2m_13_0" type="internal" x="3494.00" y="599.20" incLanes=":h2m_10_0 h2ma_h2m_0 s2i_h2m_0 s2i_h2m_1" intLanes=":h2m_0_0 :h2m_4_0 :h2m_4_1"/>
    <junction id=":h2ma_9_0" type="internal" x="3499.20" y="806.00" incLanes=":h2ma_2_0 h2m_h2ma_0 h2mb_h2ma_0" intLanes=":h2ma_3_0 :h2ma_7_0"/>
    <junction id=":h2ma_10_0" type="internal" x="3500.96" y="796.80" incLanes=":h2ma_4_0 h2me_h2ma_0" intLanes=":h2ma_0_0 :h2ma_1_0 :h2ma_7_0 :h2ma_8_0"/>
    <junction id=":h2ma_11_0" type="internal" x="3500.80" y="794.00" incLanes=":h2ma_5_0 h2mb_h2ma_0 h2me_h2ma_0" intLanes=":h2ma_1_0 :h2ma_6_0"/>
    <junction id=":h3fa_9_0" type="internal" x="599.20" y="7206.00" incLanes=":h3fa_2_0 h3f_h3fa_0 h3fb_h3fa_0" intLanes=":h3fa_3_0 :h3fa_7_0"/>
    <junction id=":h3fa_10_0" type="internal" x="600.96" y="7196.80" incLanes=":h3fa_4_0 h3fe_h3fa_0" intLanes=":h3fa_0_0 :h3fa_1_0 :h3fa_7_0 :h3fa_8_0"/>
    <junction id=":h3fa_11_0" type="internal" x="600.80" y="7194.00" incLanes=":h3fa_5_0 h3fb_h3fa_0 h3fe_h3fa_0" intLanes=":h3fa_1_0 :h3fa_6_0"/>
    <junction id=":h3m_11_0" type="internal" x="599.20" y="3506.00" incLanes=":h3m_3_0 h3ma_h3m_0 rN3_h3m_0 rN3_h3m_1" intLanes=":h3m_4_0 :h3m_4_1 :h3m_9_0"/>
    <junction id=":h3m_12_0" type="internal" x="600.89" y="3496.44" incLanes=":h3m_6_0 s3i_h3m_0 s3i_h3m_1" intLanes=":h3m_0_0 :h3m_1_0 :h3m_1_1 :h3m_9_0 :h3m_10_0"/>
    <junction id=":h3m_13_0" type="internal" x="600.80" y="3494.00" incLanes=":h3m_7_0 h3ma_h3m_0 s3i_h3m_0 s3i_h3m_1" intLanes=":h3m_1_0 :h3m_1_1 :h3m_8_0"/>
    <junction id=":h3ma_9_0" type="internal" x="403.20" y="3500.96" incLanes=":h3ma_1_0 h3me_h3ma_0" intLanes=":h3ma_4_0 :h3ma_5_0 :h3ma_6_0 :h3ma_7_0"/>
    <junction id=":h3ma_10_0" type="internal" x="406.00" y="3500.80" incLanes=":h3ma_2_0 h3mb_h3ma_0 h3me_h3ma_0" intLanes=":h3ma_3_0 :h3ma_7_0"/>
    <junction id=":h3ma_11_0" type="internal" x="394.00" y="3499.20" incLanes=":h3ma_8_0 h3m_h3ma_0 h3mb_h3ma_0" intLanes=":h3ma_0_0 :h3ma_4_0"/>
    <junction id=":h4fa_9_0" type="internal" x="399.04" y="-6196.80" incLanes=":h4fa_1_0 h4fe_h4fa_0" intLanes=":h4fa_4_0 :h4fa_5_0 :h4fa_6_0 :h4fa_7_0"/>
    <junction id=":h4fa_10_0" type="internal" x="399.20" y="-6194.00" incLanes=":h4fa_2_0 h4fb_h4fa_0 h4fe_h4fa_0" intLanes=":h4fa_3_0 :h4fa_7_0"/>
    <junction id=":h4fa_11_0" type="internal" x="400.80" y="-6206.00" incLanes=":h4fa_8_0 h4f_h4fa_0 h4fb_h4fa_0" intLanes=":h4fa_0_0 :h4fa_4_0"/>
    <junction id=":h4m_11_0" type="internal" x="399.11" y="-2496.44" incLanes=":h4m_2_0 s4i_h4m_0 s4i_h4m_1" intLanes=":h4m_5_0 :h4m_6_0 :h4m_7_0 :h4m_8_0 :h4m_8_1"/>
    <junction id=":h4m_12_0" type="internal" x="399.20" y="-2494.00" incLanes=":h4m_3_0 h4ma_h4m_0 s4i_h4m_0 s4i_h4m_1" intLanes=":h4m_4_0 :h4m_8_0 :h4m_8_1"/>
    <junction id=":h4m_13_0" type="internal" x="400.80" y="-2506.00" incLanes=":h4m_10_0 h4ma_h4m_0 rS2_h4m_0 rS2_h4m_1" intLanes=":h4m_0_0 :h4m_0_1 :h4m_5_0"/>
    <junction id=":h4ma_9_0" type="internal" x="606.00" y="-2499.20" incLanes=":h4ma_5_0 h4m_h4ma_0 h4mb_h4ma_0" intLanes=":h4ma_1_0 :h4ma_6_0"/>
    <junction id=":h4ma_10_0" type="internal" x="596.80" y="-2500.96" incLanes=":h4ma_7_0 h4me_h4ma_0" intLanes=":h4ma_1_0 :h4ma_2_0 :h4ma_3_0 :h4ma_4_0"/>
    <junction id=":h4ma_11_0" type="internal" x="594.00" y="-2500.80" incLanes=":h4ma_8_0 h4mb_h4ma_0 h4me_h4ma_0" intLanes=":h4ma_0_0 :h4ma_4_0"/>
    <junction id=":hdNEa_9_0" type="internal" x="3245.10" y="3246.23" incLanes=":hdNEa_2_0 hdNE_hdNEa_0 hdNEb_hdNEa_0" intLanes=":hdNEa_3_0 :hdNEa_7_0"/>
    <junction id=":hdNEa_10_0" type="internal" x="3239.84" y="3238.48" incLanes=":hdNEa_4_0 hdNEe_hdNEa_0" intLanes=":hdNEa_0_0 :hdNEa_1_0 :hdNEa_7_0 :hdNEa_8_0"/>
    <junction id=":hdNEa_11_0" type="internal" x="3237.74" y="3236.61" incLanes=":hdNEa_5_0 hdNEb_hdNEa_0 hdNEe_hdNEa_0" intLanes=":hdNEa_1_0 :hdNEa_6_0"/>
    <junction id=":hdNWa_9_0" type="internal" x="-2238.48" y="3239.84" incLanes=":hdNWa_1_0 hdNWe_hdNWa_0" intLanes=":hdNWa_4_0 :hdNWa_5_0 :hdNWa_6_0 :hdNWa_7_0"/>
    <junction id=":hdNWa_10_0" type="internal" x="-2236.61" y="3237.74" incLanes=":hdNWa_2_0 hdNWb_hdNWa_0 hdNWe_hdNWa_0" intLanes=":hdNWa_3_0 :hdNWa_7_0"/>
    <junction id=":hdNWa_11_0" type="internal" x="-2246.23" y="3245.10" incLanes=":hdNWa_8_0 hdNW_hdNWa_0 hdNWb_hdNWa_0" intLanes=":hdNWa_0_0 :hdNWa_4_0"/>
    <junction id=":hdSEa_9_0" type="internal" x="3246.23" y="-2245.10" incLanes=":hdSEa_5_0 hdSE_hdSEa_0 hdSEb_hdSEa_0" intLanes=":hdSEa_1_0 :hdSEa_6_0"/>
    <junction id=":hdSEa_10_0" type="internal" x="3238.48" y="-2239.84" incLanes=":hdSEa_7_0 hdSEe_hdSEa_0" intLanes=":hdSEa_1_0 :hdSEa_2_0 :hdSEa_3_0 :hdSEa_4_0"/>
    <junction id=":hdSEa_11_0" type="internal" x="3236.61" y="-2237.74" incLanes=":hdSEa_8_0 hdSEb_hdSEa_0 hdSEe_hdSEa_0" intLanes=":hdSEa_0_0 :hdSEa_4_0"/>
    <junction id=":hdSWa_9_0" type="internal" x="-2239.84" y="-2238.48" incLanes=":hdSWa_1_0 hdSWe_hdSWa_0" intLanes=":hdSWa_4_0 :hdSWa_5_0 :hdSWa_6_0 :hdSWa_7_0"/>
    <junction id=":hdSWa_10_0" type="internal" x="-2237.74" y="-2236.61" incLanes=":hdSWa_2_0 hdSWb_hdSWa_0 hdSWe_hdSWa_0" intLanes=":hdSWa_3_0 :hdSWa_7_0"/>
    <junction id=":hdSWa_11_0" type="internal" x="-2245.10" y="-2246.23" incLanes=":hdSWa_8_0 hdSW_hdSWa_0 hdSWb_hdSWa_0" intLanes=":hdSWa_0_0 :hdSWa_4_0"/>
    <junction id=":rE1_12_0" type="internal" x="1599.20" y="209.20" incLanes=":rE1_3_0 cF1_rE1_1 rSE_rE1_0 rSE_rE1_1" intLanes=":rE1_4_0 :rE1_4_1 :rE1_10_0"/>
    <junction id=":rE1_13_0" type="internal" x="1600.89" y="194.56" incLanes=":rE1_6_0 rE2_rE1_0 rE2_rE1_1" intLanes=":rE1_0_0 :rE1_1_0 :rE1_1_1 :rE1_10_0 :rE1_11_0"/>
    <junction id=":rE1_14_0" type="internal" x="1600.80" y="190.80" incLanes=":rE1_7_0 cF1_rE1_0 cF1_rE1_1 rE2_rE1_0 rE2_rE1_1" intLanes=":rE1_1_0 :rE1_1_1 :rE1_8_0 :rE1_8_1"/>
    <junction id=":rE1_15_0" type="internal" x="1591.20" y="200.00" incLanes=":rE1_11_0 rE2_rE1_0 rSE_rE1_1" intLanes=":rE1_0_0 :rE1_6_0"/>
    <junction id=":rE2_12_0" type="internal" x="1599.20" y="409.20" incLanes=":rE2_3_0 cF2_rE2_1 rE1_rE2_0 rE1_rE2_1" intLanes=":rE2_4_0 :rE2_4_1 :rE2_10_0"/>
    <junction id=":rE2_13_0" type="internal" x="1600.89" y="394.56" incLanes=":rE2_6_0 rE3_rE2_0 rE3_rE2_1" intLanes=":rE2_0_0 :rE2_1_0 :rE2_1_1 :rE2_10_0 :rE2_11_0"/>
    <junction id=":rE2_14_0" type="internal" x="1600.80" y="390.80" incLanes=":rE2_7_0 cF2_rE2_0 cF2_rE2_1 rE3_rE2_0 rE3_rE2_1" intLanes=":rE2_1_0 :rE2_1_1 :rE2_8_0 :rE2_8_1"/>
    <junction id=":rE2_15_0" type="internal" x="1591.20" y="400.00" incLanes=":rE2_11_0 rE1_rE2_1 rE3_rE2_0" intLanes=":rE2_0_0 :rE2_6_0"/>
    <junction id=":rE3_20_0" type="internal" x="1599.11" y="605.44" incLanes=":rE3_3_0 rE2_rE3_0 rE2_rE3_1" intLanes=":rE3_6_0 :rE3_6_1 :rE3_8_0 :rE3_9_0 :rE3_10_0 :rE3_11_0 :rE3_11_1 :rE3_16_0 :rE3_16_1 :rE3_18_0"/>
    <junction id=":rE3_21_0" type="internal" x="1599.20" y="609.20" incLanes=":rE3_4_0 cF3_rE3_1 h2m_rE3_0 rE2_rE3_0 rE2_rE3_1" intLanes=":rE3_5_0 :rE3_11_0 :rE3_11_1 :rE3_18_0"/>
    <junction id=":rE3_22_0" type="internal" x="1605.44" y="600.89" incLanes=":rE3_8_0 cF3_rE3_0 cF3_rE3_1" intLanes=":rE3_1_0 :rE3_1_1 :rE3_3_0 :rE3_11_0 :rE3_11_1 :rE3_13_0 :rE3_14_0 :rE3_15_0 :rE3_16_0 :rE3_16_1"/>
    <junction id=":rE3_23_0" type="internal" x="1609.20" y="600.80" incLanes=":rE3_9_0 cF3_rE3_0 cF3_rE3_1 rE2_rE3_0 rE4_rE3_1" intLanes=":rE3_3_0 :rE3_10_0 :rE3_16_0 :rE3_16_1"/>
    <junction id=":rE3_24_0" type="internal" x="1600.89" y="594.56" incLanes=":rE3_13_0 rE4_rE3_0 rE4_rE3_1" intLanes=":rE3_0_0 :rE3_1_0 :rE3_1_1 :rE3_6_0 :rE3_6_1 :rE3_8_0 :rE3_16_0 :rE3_16_1 :rE3_18_0 :rE3_19_0"/>
    <junction id=":rE3_25_0" type="internal" x="1600.80" y="590.80" incLanes=":rE3_14_0 cF3_rE3_0 h2m_rE3_1 rE4_rE3_0 rE4_rE3_1" intLanes=":rE3_1_0 :rE3_1_1 :rE3_8_0 :rE3_15_0"/>
    <junction id=":rE3_26_0" type="internal" x="1594.56" y="599.11" incLanes=":rE3_18_0 h2m_rE3_0 h2m_rE3_1" intLanes=":rE3_1_0 :rE3_1_1 :rE3_3_0 :rE3_4_0 :rE3_5_0 :rE3_6_0 :rE3_6_1 :rE3_11_0 :rE3_11_1 :rE3_13_0"/>
    <junction id=":rE3_27_0" type="internal" x="1590.80" y="599.20" incLanes=":rE3_19_0 h2m_rE3_0 h2m_rE3_1 rE2_rE3_1 rE4_rE3_0" intLanes=":rE3_0_0 :rE3_6_0 :rE3_6_1 :rE3_13_0"/>
    <junction id=":rE4_12_0" type="internal" x="1599.20" y="809.20" incLanes=":rE4_3_0 cF4_rE4_1 rE3_rE4_0 rE3_rE4_1" intLanes=":rE4_4_0 :rE4_4_1 :rE4_10_0"/>
    <junction id=":rE4_13_0" type="internal" x="1600.89" y="794.56" incLanes=":rE4_6_0 rNE_rE4_0 rNE_rE4_1" intLanes=":rE4_0_0 :rE4_1_0 :rE4_1_1 :rE4_10_0 :rE4_11_0"/>
    <junction id=":rE4_14_0" type="internal" x="1600.80" y="790.80" incLanes=":rE4_7_0 cF4_rE4_0 cF4_rE4_1 rNE_rE4_0 rNE_rE4_1" intLanes=":rE4_1_0 :rE4_1_1 :rE4_8_0 :rE4_8_1"/>
    <junction id=":rE4_15_0" type="internal" x="1591.20" y="800.00" incLanes=":rE4_11_0 rE3_rE4_1 rNE_rE4_0" intLanes=":rE4_0_0 :rE4_6_0"/>
    <junction id=":rN1_12_0" type="internal" x="205.44" y="1600.89" incLanes=":rN1_2_0 rNW_rN1_0 rNW_rN1_1" intLanes=":rN1_6_0 :rN1_7_0 :rN1_8_0 :rN1_9_0 :rN1_9_1"/>
    <junction id=":rN1_13_0" type="internal" x="209.20" y="1600.80" incLanes=":rN1_3_0 cB5_rN1_0 cB5_rN1_1 rNW_rN1_0 rNW_rN1_1" intLanes=":rN1_4_0 :rN1_4_1 :rN1_9_0 :rN1_9_1"/>
    <junction id=":rN1_14_0" type="internal" x="200.00" y="1591.20" incLanes=":rN1_7_0 rN2_rN1_1 rNW_rN1_0" intLanes=":rN1_2_0 :rN1_8_0"/>
    <junction id=":rN1_15_0" type="internal" x="190.80" y="1599.20" incLanes=":rN1_11_0 cB5_rN1_1 rN2_rN1_0 rN2_rN1_1" intLanes=":rN1_0_0 :rN1_0_1 :rN1_6_0"/>
    <junction id=":rN2_12_0" type="internal" x="405.44" y="1600.89" incLanes=":rN2_2_0 rN1_rN2_0 rN1_rN2_1" intLanes=":rN2_6_0 :rN2_7_0 :rN2_8_0 :rN2_9_0 :rN2_9_1"/>
    <junction id=":rN2_13_0" type="internal" x="409.20" y="1600.80" incLanes=":rN2_3_0 cC5_rN2_0 cC5_rN2_1 rN1_rN2_0 rN1_rN2_1" intLanes=":rN2_4_0 :rN2_4_1 :rN2_9_0 :rN2_9_1"/>
    <junction id=":rN2_14_0" type="internal" x="400.00" y="1591.20" incLanes=":rN2_7_0 rN1_rN2_0 rN3_rN2_1" intLanes=":rN2_2_0 :rN2_8_0"/>
    <junction id=":rN2_15_0" type="internal" x="390.80" y="1599.20" incLanes=":rN2_11_0 cC5_rN2_1 rN3_rN2_0 rN3_rN2_1" intLanes=":rN2_0_0 :rN2_0_1 :rN2_6_0"/>
    <junction id=":rN3_20_0" type="internal" x="599.11" y="1605.44" incLanes=":rN3_3_0 cD5_rN3_0 cD5_rN3_1" intLanes=":rN3_6_0 :rN3_6_1 :rN3_8_0 :rN3_9_0 :rN3_10_0 :rN3_11_0 :rN3_11_1 :rN3_16_0 :rN3_16_1 :rN3_18_0"/>
    <junction id=":rN3_21_0" type="internal" x="599.20" y="1609.20" incLanes=":rN3_4_0 cD5_rN3_0 cD5_rN3_1 rN2_rN3_1 rN4_rN3_0" intLanes=":rN3_5_0 :rN3_11_0 :rN3_11_1 :rN3_18_0"/>
    <junction id=":rN3_22_0" type="internal" x="605.44" y="1600.89" incLanes=":rN3_8_0 rN2_rN3_0 rN2_rN3_1" intLanes=":rN3_1_0 :rN3_1_1 :rN3_3_0 :rN3_11_0 :rN3_11_1 :rN3_13_0 :rN3_14_0 :rN3_15_0 :rN3_16_0 :rN3_16_1"/>
    <junction id=":rN3_23_0" type="internal" x="609.20" y="1600.80" incLanes=":rN3_9_0 cD5_rN3_0 h3m_rN3_1 rN2_rN3_0 rN2_rN3_1" intLanes=":rN3_3_0 :rN3_10_0 :rN3_16_0 :rN3_16_1"/>
    <junction id=":rN3_24_0" type="internal" x="600.89" y="1594.56" incLanes=":rN3_13_0 h3m_rN3_0 h3m_rN3_1" intLanes=":rN3_0_0 :rN3_1_0 :rN3_1_1 :rN3_6_0 :rN3_6_1 :rN3_8_0 :rN3_16_0 :rN3_16_1 :rN3_18_0 :rN3_19_0"/>
    <junction id=":rN3_25_0" type="internal" x="600.80" y="1590.80" incLanes=":rN3_14_0 h3m_rN3_0 h3m_rN3_1 rN2_rN3_0 rN4_rN3_1" intLanes=":rN3_1_0 :rN3_1_1 :rN3_8_0 :rN3_15_0"/>
    <junction id=":rN3_26_0" type="internal" x="594.56" y="1599.11" incLanes=":rN3_18_0 rN4_rN3_0 rN4_rN3_1" intLanes=":rN3_1_0 :rN3_1_1 :rN3_3_0 :rN3_4_0 :rN3_5_0 :rN3_6_0 :rN3_6_1 :rN3_11_0 :rN3_11_1 :rN3_13_0"/>
    <junction id=":rN3_27_0" type="internal" x="590.80" y="1599.20" incLanes=":rN3_19_0 cD5_rN3_1 h3m_rN3_0 rN4_rN3_0 rN4_rN3_1" intLanes=":rN3_0_0 :rN3_6_0 :rN3_6_1 :rN3_13_0"/>
    <junction id=":rN4_12_0" type="internal" x="805.44" y="1600.89" incLanes=":rN4_2_0 rN3_rN4_0 rN3_rN4_1" intLanes=":rN4_6_0 :rN4_7_0 :rN4_8_0 :rN4_9_0 :rN4_9_1"/>
    <junction id=":rN4_13_0" type="internal" x="809.20" y="1600.80" incLanes=":rN4_3_0 cE5_rN4_0 cE5_rN4_1 rN3_rN4_0 rN3_rN4_1" intLanes=":rN4_4_0 :rN4_4_1 :rN4_9_0 :rN4_9_1"/>
    <junction id=":rN4_14_0" type="internal" x="800.00" y="1591.20" incLanes=":rN4_7_0 rN3_rN4_0 rNE_rN4_1" intLanes=":rN4_2_0 :rN4_8_0"/>
    <junction id=":rN4_15_0" type="internal" x="790.80" y="1599.20" incLanes=":rN4_11_0 cE5_rN4_1 rNE_rN4_0 rNE_rN4_1" intLanes=":rN4_0_0 :rN4_0_1 :rN4_6_0"/>
    <junction id=":rNE_12_0" type="internal" x="1603.29" y="1604.42" incLanes=":rNE_3_0 rE4_rNE_0 rE4_rNE_1 rN4_rNE_0 rN4_rNE_1" intLanes=":rNE_4_0 :rNE_4_1 :rNE_9_0 :rNE_9_1"/>
    <junction id=":rNE_13_0" type="internal" x="1601.10" y="1593.07" incLanes=":rNE_6_0 hdNE_rNE_0 hdNE_rNE_1" intLanes=":rNE_0_0 :rNE_0_1 :rNE_2_0 :rNE_9_0 :rNE_9_1 :rNE_11_0"/>
    <junction id=":rNE_14_0" type="internal" x="1600.80" y="1590.80" incLanes=":rNE_7_0 hdNE_rNE_1 rN4_rNE_0" intLanes=":rNE_2_0 :rNE_8_0"/>
    <junction id=":rNE_15_0" type="internal" x="1590.80" y="1599.20" incLanes=":rNE_11_0 hdNE_rNE_0 hdNE_rNE_1 rE4_rNE_1" intLanes=":rNE_0_0 :rNE_0_1 :rNE_6_0"/>
    <junction id=":rNW_12_0" type="internal" x="-593.07" y="1601.10" incLanes=":rNW_2_0 hdNW_rNW_0 hdNW_rNW_1" intLanes=":rNW_5_0 :rNW_5_1 :rNW_7_0 :rNW_8_0 :rNW_8_1 :rNW_10_0"/>
    <junction id=":rNW_13_0" type="internal" x="-590.80" y="1600.80" incLanes=":rNW_3_0 hdNW_rNW_1 rW4_rNW_0" intLanes=":rNW_4_0 :rNW_10_0"/>
    <junction id=":rNW_14_0" type="internal" x="-599.20" y="1590.80" incLanes=":rNW_7_0 hdNW_rNW_0 hdNW_rNW_1 rN1_rNW_1" intLanes=":rNW_2_0 :rNW_8_0 :rNW_8_1"/>
    <junction id=":rNW_15_0" type="internal" x="-604.42" y="1603.29" incLanes=":rNW_11_0 rN1_rNW_0 rN1_rNW_1 rW4_rNW_0 rW4_rNW_1" intLanes=":rNW_0_0 :rNW_0_1 :rNW_5_0 :rNW_5_1"/>
    <junction id=":rS1_12_0" type="internal" x="200.00" y="-591.20" incLanes=":rS1_3_0 rS2_rS1_0 rSW_rS1_1" intLanes=":rS1_4_0 :rS1_10_0"/>
    <junction id=":rS1_13_0" type="internal" x="209.20" y="-599.20" incLanes=":rS1_7_0 cB0_rS1_1 rSW_rS1_0 rSW_rS1_1" intLanes=":rS1_2_0 :rS1_8_0 :rS1_8_1"/>
    <junction id=":rS1_14_0" type="internal" x="194.56" y="-600.89" incLanes=":rS1_10_0 rS2_rS1_0 rS2_rS1_1" intLanes=":rS1_2_0 :rS1_3_0 :rS1_4_0 :rS1_5_0 :rS1_5_1"/>
    <junction id=":rS1_15_0" type="internal" x="190.80" y="-600.80" incLanes=":rS1_11_0 cB0_rS1_0 cB0_rS1_1 rS2_rS1_0 rS2_rS1_1" intLanes=":rS1_0_0 :rS1_0_1 :rS1_5_0 :rS1_5_1"/>
    <junction id=":rS2_20_0" type="internal" x="399.11" y="-594.56" incLanes=":rS2_3_0 h4m_rS2_0 h4m_rS2_1" intLanes=":rS2_6_0 :rS2_6_1 :rS2_8_0 :rS2_9_0 :rS2_10_0 :rS2_11_0 :rS2_11_1 :rS2_16_0 :rS2_16_1 :rS2_18_0"/>
    <junction id=":rS2_21_0" type="internal" x="399.20" y="-590.80" incLanes=":rS2_4_0 h4m_rS2_0 h4m_rS2_1 rS1_rS2_1 rS3_rS2_0" intLanes=":rS2_5_0 :rS2_11_0 :rS2_11_1 :rS2_18_0"/>
    <junction id=":rS2_22_0" type="internal" x="405.44" y="-599.11" incLanes=":rS2_8_0 rS1_rS2_0 rS1_rS2_1" intLanes=":rS2_1_0 :rS2_1_1 :rS2_3_0 :rS2_11_0 :rS2_11_1 :rS2_13_0 :rS2_14_0 :rS2_15_0 :rS2_16_0 :rS2_16_1"/>
    <junction id=":rS2_23_0" type="internal" x="409.20" y="-599.20" incLanes=":rS2_9_0 cC0_rS2_1 h4m_rS2_0 rS1_rS2_0 rS1_rS2_1" intLanes=":rS2_3_0 :rS2_10_0 :rS2_16_0 :rS2_16_1"/>
    <junction id=":rS2_24_0" type="internal" x="400.89" y="-605.44" incLanes=":rS2_13_0 cC0_rS2_0 cC0_rS2_1" intLanes=":rS2_0_0 :rS2_1_0 :rS2_1_1 :rS2_6_0 :rS2_6_1 :rS2_8_0 :rS2_16_0 :rS2_16_1 :rS2_18_0 :rS2_19_0"/>
    <junction id=":rS2_25_0" type="internal" x="400.80" y="-609.20" incLanes=":rS2_14_0 cC0_rS2_0 cC0_rS2_1 rS1_rS2_0 rS3_rS2_1" intLanes=":rS2_1_0 :rS2_1_1 :rS2_8_0 :rS2_15_0"/>
    <junction id=":rS2_26_0" type="internal" x="394.56" y="-600.89" incLanes=":rS2_18_0 rS3_rS2_0 rS3_rS2_1" intLanes=":rS2_1_0 :rS2_1_1 :rS2_3_0 :rS2_4_0 :rS2_5_0 :rS2_6_0 :rS2_6_1 :rS2_11_0 :rS2_11_1 :rS2_13_0"/>
    <junction id=":rS2_27_0" type="internal" x="390.80" y="-600.80" incLanes=":rS2_19_0 cC0_rS2_0 h4m_rS2_1 rS3_rS2_0 rS3_rS2_1" intLanes=":rS2_0_0 :rS2_6_0 :rS2_6_1 :rS2_13_0"/>
    <junction id=":rS3_12_0" type="internal" x="600.00" y="-591.20" incLanes=":rS3_3_0 rS2_rS3_1 rS4_rS3_0" intLanes=":rS3_4_0 :rS3_10_0"/>
    <junction id=":rS3_13_0" type="internal" x="609.20" y="-599.20" incLanes=":rS3_7_0 cD0_rS3_1 rS2_rS3_0 rS2_rS3_1" intLanes=":rS3_2_0 :rS3_8_0 :rS3_8_1"/>
    <junction id=":rS3_14_0" type="internal" x="594.56" y="-600.89" incLanes=":rS3_10_0 rS4_rS3_0 rS4_rS3_1" intLanes=":rS3_2_0 :rS3_3_0 :rS3_4_0 :rS3_5_0 :rS3_5_1"/>
    <junction id=":rS3_15_0" type="internal" x="590.80" y="-600.80" incLanes=":rS3_11_0 cD0_rS3_0 cD0_rS3_1 rS4_rS3_0 rS4_rS3_1" intLanes=":rS3_0_0 :rS3_0_1 :rS3_5_0 :rS3_5_1"/>
    <junction id=":rS4_12_0" type="internal" x="800.00" y="-591.20" incLanes=":rS4_3_0 rS3_rS4_1 rSE_rS4_0" intLanes=":rS4_4_0 :rS4_10_0"/>
    <junction id=":rS4_13_0" type="internal" x="809.20" y="-599.20" incLanes=":rS4_7_0 cE0_rS4_1 rS3_rS4_0 rS3_rS4_1" intLanes=":rS4_2_0 :rS4_8_0 :rS4_8_1"/>
    <junction id=":rS4_14_0" type="internal" x="794.56" y="-600.89" incLanes=":rS4_10_0 rSE_rS4_0 rSE_rS4_1" intLanes=":rS4_2_0 :rS4_3_0 :rS4_4_0 :rS4_5_0 :rS4_5_1"/>
    <junction id=":rS4_15_0" type="internal" x="790.80" y="-600.80" incLanes=":rS4_11_0 cE0_rS4_0 cE0_rS4_1 rSE_rS4_0 rSE_rS4_1" intLanes=":rS4_0_0 :rS4_0_1 :rS4_5_0 :rS4_5_1"/>
    <junction id=":rSE_12_0" type="internal" x="1599.20" y="-590.80" incLanes=":rSE_3_0 hdSE_rSE_0 hdSE_rSE_1 rS4_rSE_1" intLanes=":rSE_4_0 :rSE_4_1 :rSE_10_0"/>
    <junction id=":rSE_13_0" type="internal" x="1603.69" y="-601.93" incLanes=":rSE_6_0 rE1_rSE_0 rE1_rSE_1" intLanes=":rSE_0_0 :rSE_1_0 :rSE_1_1 :rSE_10_0 :rSE_11_0"/>
    <junction id=":rSE_14_0" type="internal" x="1604.55" y="-603.31" incLanes=":rSE_7_0 rE1_rSE_0 rE1_rSE_1 rS4_rSE_0 rS4_rSE_1" intLanes=":rSE_1_0 :rSE_1_1 :rSE_8_0 :rSE_8_1"/>
    <junction id=":rSE_15_0" type="internal" x="1591.20" y="-600.00" incLanes=":rSE_11_0 hdSE_rSE_1 rE1_rSE_0" intLanes=":rSE_0_0 :rSE_6_0"/>
    <junction id=":rSW_12_0" type="internal" x="-601.10" y="-593.07" incLanes=":rSW_2_0 hdSW_rSW_0 hdSW_rSW_1" intLanes=":rSW_5_0 :rSW_5_1 :rSW_7_0 :rSW_8_0 :rSW_8_1 :rSW_10_0"/>
    <junction id=":rSW_13_0" type="internal" x="-600.80" y="-590.80" incLanes=":rSW_3_0 hdSW_rSW_1 rS1_rSW_0" intLanes=":rSW_4_0 :rSW_10_0"/>
    <junction id=":rSW_14_0" type="internal" x="-590.80" y="-599.20" incLanes=":rSW_7_0 hdSW_rSW_0 hdSW_rSW_1 rW1_rSW_1" intLanes=":rSW_2_0 :rSW_8_0 :rSW_8_1"/>
    <junction id=":rSW_15_0" type="internal" x="-603.29" y="-604.42" incLanes=":rSW_11_0 rS1_rSW_0 rS1_rSW_1 rW1_rSW_0 rW1_rSW_1" intLanes=":rSW_0_0 :rSW_0_1 :rSW_5_0 :rSW_5_1"/>
    <junction id=":rW1_12_0" type="internal" x="-600.89" y="205.44" incLanes=":rW1_2_0 rSW_rW1_0 rSW_rW1_1" intLanes=":rW1_6_0 :rW1_7_0 :rW1_8_0 :rW1_9_0 :rW1_9_1"/>
    <junction id=":rW1_13_0" type="internal" x="-600.80" y="209.20" incLanes=":rW1_3_0 cA1_rW1_0 cA1_rW1_1 rSW_rW1_0 rSW_rW1_1" intLanes=":rW1_4_0 :rW1_4_1 :rW1_9_0 :rW1_9_1"/>
    <junction id=":rW1_14_0" type="internal" x="-591.20" y="200.00" incLanes=":rW1_7_0 rSW_rW1_0 rW2_rW1_1" intLanes=":rW1_2_0 :rW1_8_0"/>
    <junction id=":rW1_15_0" type="internal" x="-599.20" y="190.80" incLanes=":rW1_11_0 cA1_rW1_1 rW2_rW1_0 rW2_rW1_1" intLanes=":rW1_0_0 :rW1_0_1 :rW1_6_0"/>
    <junction id=":rW2_20_0" type="internal" x="-600.89" y="405.44" incLanes=":rW2_3_0 rW1_rW2_0 rW1_rW2_1" intLanes=":rW2_6_0 :rW2_6_1 :rW2_8_0 :rW2_9_0 :rW2_10_0 :rW2_11_0 :rW2_11_1 :rW2_16_0 :rW2_16_1 :rW2_18_0"/>
    <junction id=":rW2_21_0" type="internal" x="-600.80" y="409.20" incLanes=":rW2_4_0 cA2_rW2_0 h1m_rW2_1 rW1_rW2_0 rW1_rW2_1" intLanes=":rW2_5_0 :rW2_11_0 :rW2_11_1 :rW2_18_0"/>
    <junction id=":rW2_22_0" type="internal" x="-594.56" y="400.89" incLanes=":rW2_8_0 h1m_rW2_0 h1m_rW2_1" intLanes=":rW2_1_0 :rW2_1_1 :rW2_3_0 :rW2_11_0 :rW2_11_1 :rW2_13_0 :rW2_14_0 :rW2_15_0 :rW2_16_0 :rW2_16_1"/>
    <junction id=":rW2_23_0" type="internal" x="-590.80" y="400.80" incLanes=":rW2_9_0 h1m_rW2_0 h1m_rW2_1 rW1_rW2_0 rW3_rW2_1" intLanes=":rW2_3_0 :rW2_10_0 :rW2_16_0 :rW2_16_1"/>
    <junction id=":rW2_24_0" type="internal" x="-599.11" y="394.56" incLanes=":rW2_13_0 rW3_rW2_0 rW3_rW2_1" intLanes=":rW2_0_0 :rW2_1_0 :rW2_1_1 :rW2_6_0 :rW2_6_1 :rW2_8_0 :rW2_16_0 :rW2_16_1 :rW2_18_0 :rW2_19_0"/>
    <junction id=":rW2_25_0" type="internal" x="-599.20" y="390.80" incLanes=":rW2_14_0 cA2_rW2_1 h1m_rW2_0 rW3_rW2_0 rW3_rW2_1" intLanes=":rW2_1_0 :rW2_1_1 :rW2_8_0 :rW2_15_0"/>
    <junction id=":rW2_26_0" type="internal" x="-605.44" y="399.11" incLanes=":rW2_18_0 cA2_rW2_0 cA2_rW2_1" intLanes=":rW2_1_0 :rW2_1_1 :rW2_3_0 :rW2_4_0 :rW2_5_0 :rW2_6_0 :rW2_6_1 :rW2_11_0 :rW2_11_1 :rW2_13_0"/>
    <junction id=":rW2_27_0" type="internal" x="-609.20" y="399.20" incLanes=":rW2_19_0 cA2_rW2_0 cA2_rW2_1 rW1_rW2_1 rW3_rW2_0" intLanes=":rW2_0_0 :rW2_6_0 :rW2_6_1 :rW2_13_0"/>
    <junction id=":rW3_12_0" type="internal" x="-600.89" y="605.44" incLanes=":rW3_2_0 rW2_rW3_0 rW2_rW3_1" intLanes=":rW3_6_0 :rW3_7_0 :rW3_8_0 :rW3_9_0 :rW3_9_1"/>
    <junction id=":rW3_13_0" type="internal" x="-600.80" y="609.20" incLanes=":rW3_3_0 cA3_rW3_0 cA3_rW3_1 rW2_rW3_0 rW2_rW3_1" intLanes=":rW3_4_0 :rW3_4_1 :rW3_9_0 :rW3_9_1"/>
    <junction id=":rW3_14_0" type="internal" x="-591.20" y="600.00" incLanes=":rW3_7_0 rW2_rW3_0 rW4_rW3_1" intLanes=":rW3_2_0 :rW3_8_0"/>
    <junction id=":rW3_15_0" type="internal" x="-599.20" y="590.80" incLanes=":rW3_11_0 cA3_rW3_1 rW4_rW3_0 rW4_rW3_1" intLanes=":rW3_0_0 :rW3_0_1 :rW3_6_0"/>
    <junction id=":rW4_12_0" type="internal" x="-600.89" y="805.44" incLanes=":rW4_2_0 rW3_rW4_0 rW3_rW4_1" intLanes=":rW4_6_0 :rW4_7_0 :rW4_8_0 :rW4_9_0 :rW4_9_1"/>
    <junction id=":rW4_13_0" type="internal" x="-600.80" y="809.20" incLanes=":rW4_3_0 cA4_rW4_0 cA4_rW4_1 rW3_rW4_0 rW3_rW4_1" intLanes=":rW4_4_0 :rW4_4_1 :rW4_9_0 :rW4_9_1"/>
    <junction id=":rW4_14_0" type="internal" x="-591.20" y="800.00" incLanes=":rW4_7_0 rNW_rW4_1 rW3_rW4_0" intLanes=":rW4_2_0 :rW4_8_0"/>
    <junction id=":rW4_15_0" type="internal" x="-599.20" y="790.80" incLanes=":rW4_11_0 cA4_rW4_1 rNW_rW4_0 rNW_rW4_1" intLanes=":rW4_0_0 :rW4_0_1 :rW4_6_0"/>
    <junction id=":s1i_10_0" type="internal" x="-3695.96" y="400.80" incLanes=":s1i_2_0 s1o_s1i_0 s1o_s1i_1 s1ol0b_s1i_0 s1ol1b_s1i_0" intLanes=":s1i_3_0 :s1i_5_0 :s1i_5_1 :s1i_9_0"/>
    <junction id=":s1i_11_0" type="internal" x="-3708.31" y="399.20" incLanes=":s1i_7_0 h1m_s1i_0 h1m_s1i_1 s1ol0b_s1i_0 s1ol1b_s1i_0" intLanes=":s1i_0_0 :s1i_0_1 :s1i_4_0 :s1i_8_0"/>
    <junction id=":s1o_10_0" type="internal" x="-4295.00" y="400.89" incLanes=":s1o_3_0 h1f_s1o_0 h1f_s1o_1" intLanes=":s1o_5_0 :s1o_6_0 :s1o_6_1"/>
    <junction id=":s1o_11_0" type="internal" x="-4291.69" y="400.80" incLanes=":s1o_4_0 h1f_s1o_0 h1f_s1o_1" intLanes=":s1o_6_0 :s1o_6_1"/>
    <junction id=":s1o_12_0" type="internal" x="-4302.37" y="399.12" incLanes=":s1o_8_0 s1i_s1o_0 s1i_s1o_1" intLanes=":s1o_0_0 :s1o_1_0 :s1o_1_1"/>
    <junction id=":s1o_13_0" type="internal" x="-4304.04" y="399.20" incLanes=":s1o_9_0 s1i_s1o_0 s1i_s1o_1" intLanes=":s1o_1_0 :s1o_1_1"/>
    <junction id=":s2i_10_0" type="internal" x="4708.31" y="600.80" incLanes=":s2i_4_0 h2m_s2i_0 h2m_s2i_1 s2ol0b_s2i_0 s2ol1b_s2i_0" intLanes=":s2i_1_0 :s2i_5_0 :s2i_7_0 :s2i_7_1"/>
    <junction id=":s2i_11_0" type="internal" x="4695.96" y="599.20" incLanes=":s2i_9_0 s2o_s2i_0 s2o_s2i_1 s2ol0b_s2i_0 s2ol1b_s2i_0" intLanes=":s2i_0_0 :s2i_2_0 :s2i_2_1 :s2i_6_0"/>
    <junction id=":s2o_10_0" type="internal" x="5302.37" y="600.88" incLanes=":s2o_3_0 s2i_s2o_0 s2i_s2o_1" intLanes=":s2o_5_0 :s2o_6_0 :s2o_6_1"/>
    <junction id=":s2o_11_0" type="internal" x="5304.04" y="600.80" incLanes=":s2o_4_0 s2i_s2o_0 s2i_s2o_1" intLanes=":s2o_6_0 :s2o_6_1"/>
    <junction id=":s2o_12_0" type="internal" x="5295.00" y="599.11" incLanes=":s2o_8_0 h2f_s2o_0 h2f_s2o_1" intLanes=":s2o_0_0 :s2o_1_0 :s2o_1_1"/>
    <junction id=":s2o_13_0" type="internal" x="5291.69" y="599.20" incLanes=":s2o_9_0 h2f_s2o_0 h2f_s2o_1" intLanes=":s2o_1_0 :s2o_1_1"/>
    <junction id=":s3i_10_0" type="internal" x="599.20" y="4708.31" incLanes=":s3i_2_0 h3m_s3i_0 h3m_s3i_1 s3ol0b_s3i_0 s3ol1b_s3i_0" intLanes=":s3i_3_0 :s3i_5_0 :s3i_5_1 :s3i_9_0"/>
    <junction id=":s3i_11_0" type="internal" x="600.80" y="4695.96" incLanes=":s3i_7_0 s3o_s3i_0 s3o_s3i_1 s3ol0b_s3i_0 s3ol1b_s3i_0" intLanes=":s3i_0_0 :s3i_0_1 :s3i_4_0 :s3i_8_0"/>
    <junction id=":s3o_10_0" type="internal" x="599.12" y="5302.37" incLanes=":s3o_3_0 s3i_s3o_0 s3i_s3o_1" intLanes=":s3o_5_0 :s3o_6_0 :s3o_6_1"/>
    <junction id=":s3o_11_0" type="internal" x="599.20" y="5304.04" incLanes=":s3o_4_0 s3i_s3o_0 s3i_s3o_1" intLanes=":s3o_6_0 :s3o_6_1"/>
    <junction id=":s3o_12_0" type="internal" x="600.89" y="5295.00" incLanes=":s3o_8_0 h3f_s3o_0 h3f_s3o_1" intLanes=":s3o_0_0 :s3o_1_0 :s3o_1_1"/>
    <junction id=":s3o_13_0" type="internal" x="600.80" y="5291.69" incLanes=":s3o_9_0 h3f_s3o_0 h3f_s3o_1" intLanes=":s3o_1_0 :s3o_1_1"/>
    <junction id=":s4i_10_0" type="internal" x="399.20" y="-3695.96" incLanes=":s4i_2_0 s4o_s4i_0 s4o_s4i_1 s4ol0b_s4i_0 s4ol1b_s4i_0" intLanes=":s4i_3_0 :s4i_5_0 :s4i_5_1 :s4i_9_0"/>
    <junction id=":s4i_11_0" type="internal" x="400.80" y="-3708.31" incLanes=":s4i_7_0 h4m_s4i_0 h4m_s4i_1 s4ol0b_s4i_0 s4ol1b_s4i_0" intLanes=":s4i_0_0 :s4i_0_1 :s4i_4_0 :s4i_8_0"/>
    <junction id=":s4o_10_0" type="internal" x="399.11" y="-4295.00" incLanes=":s4o_3_0 h4f_s4o_0 h4f_s4o_1" intLanes=":s4o_5_0 :s4o_6_0 :s4o_6_1"/>
    <junction id=":s4o_11_0" type="internal" x="399.20" y="-4291.69" incLanes=":s4o_4_0 h4f_s4o_0 h4f_s4o_1" intLanes=":s4o_6_0 :s4o_6_1"/>
    <junction id=":s4o_12_0" type="internal" x="400.88" y="-4302.37" incLanes=":s4o_8_0 s4i_s4o_0 s4i_s4o_1" intLanes=":s4o_0_0 :s4o_1_0 :s4o_1_1"/>
    <junction id=":s4o_13_0" type="internal" x="400.80" y="-4304.04" incLanes=":s4o_9_0 s4i_s4o_0 s4i_s4o_1" intLanes=":s4o_1_0 :s4o_1_1"/>

    <connection from="cA0_cA1" to="cA1_cB1" fromLane="0" toLane="0" via=":cA1_10_0" tl="cA1" linkIndex="10" dir="r" state="O"/>
    <connection from="cA0_cA1" to="cA1_cA2" fromLane="0" toLane="0" via=":cA1_11_0" tl="cA1" linkIndex="11" dir="s" state="O"/>
    <connection from="cA0_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_11_1" tl="cA1" linkIndex="12" dir="s" state="O"/>
    <connection from="cA0_cA1" to="cA1_rW1" fromLane="1" toLane="1" via=":cA1_13_0" tl="cA1" linkIndex="13" dir="l" state="o"/>
    <connection from="cA0_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_14_0" tl="cA1" linkIndex="14" dir="t" state="o"/>
    <connection from="cA0_cB0" to="cB0_rS1" fromLane="0" toLane="0" via=":cB0_15_0" tl="cB0" linkIndex="15" dir="r" state="o"/>
    <connection from="cA0_cB0" to="cB0_cC0" fromLane="0" toLane="0" via=":cB0_16_0" tl="cB0" linkIndex="16" dir="s" state="o"/>
    <connection from="cA0_cB0" to="cB0_cC0" fromLane="1" toLane="1" via=":cB0_16_1" tl="cB0" linkIndex="17" dir="s" state="o"/>
    <connection from="cA0_cB0" to="cB0_cB1" fromLane="1" toLane="1" via=":cB0_18_0" tl="cB0" linkIndex="18" dir="l" state="o"/>
    <connection from="cA0_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_19_0" tl="cB0" linkIndex="19" dir="t" state="o"/>
    <connection from="cA1_cA0" to="cA0_cB0" fromLane="0" toLane="0" via=":cA0_0_0" dir="l" state="M"/>
    <connection from="cA1_cA0" to="cA0_cB0" fromLane="1" toLane="1" via=":cA0_0_1" dir="l" state="M"/>
    <connection from="cA1_cA2" to="cA2_cB2" fromLane="0" toLane="0" via=":cA2_10_0" tl="cA2" linkIndex="10" dir="r" state="O"/>
    <connection from="cA1_cA2" to="cA2_cA3" fromLane="0" toLane="0" via=":cA2_11_0" tl="cA2" linkIndex="11" dir="s" state="O"/>
    <connection from="cA1_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_11_1" tl="cA2" linkIndex="12" dir="s" state="O"/>
    <connection from="cA1_cA2" to="cA2_rW2" fromLane="1" toLane="1" via=":cA2_13_0" tl="cA2" linkIndex="13" dir="l" state="o"/>
    <connection from="cA1_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_14_0" tl="cA2" linkIndex="14" dir="t" state="o"/>
    <connection from="cA1_cB1" to="cB1_cB0" fromLane="0" toLane="0" via=":cB1_15_0" tl="cB1" linkIndex="15" dir="r" state="o"/>
    <connection from="cA1_cB1" to="cB1_cC1" fromLane="0" toLane="0" via=":cB1_16_0" tl="cB1" linkIndex="16" dir="s" state="o"/>
    <connection from="cA1_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_16_1" tl="cB1" linkIndex="17" dir="s" state="o"/>
    <connection from="cA1_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_18_0" tl="cB1" linkIndex="18" dir="l" state="o"/>
    <connection from="cA1_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_19_0" tl="cB1" linkIndex="19" dir="t" state="o"/>
    <connection from="cA1_rW1" to="rW1_rW2" fromLane="0" toLane="0" via=":rW1_4_0" tl="rW1" linkIndex="4" dir="r" state="o"/>
    <connection from="cA1_rW1" to="rW1_rW2" fromLane="1" toLane="1" via=":rW1_4_1" tl="rW1" linkIndex="5" dir="r" state="o"/>
    <connection from="cA1_rW1" to="rW1_rSW" fromLane="1" toLane="1" via=":rW1_6_0" tl="rW1" linkIndex="6" dir="l" state="o"/>
    <connection from="cA1_rW1" to="rW1_cA1" fromLane="1" toLane="1" via=":rW1_7_0" tl="rW1" linkIndex="7" dir="t" state="o"/>
    <connection from="cA2_cA1" to="cA1_rW1" fromLane="0" toLane="0" via=":cA1_0_0" tl="cA1" linkIndex="0" dir="r" state="O"/>
    <connection from="cA2_cA1" to="cA1_cA0" fromLane="0" toLane="0" via=":cA1_1_0" tl="cA1" linkIndex="1" dir="s" state="O"/>
    <connection from="cA2_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_1_1" tl="cA1" linkIndex="2" dir="s" state="O"/>
    <connection from="cA2_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_3_0" tl="cA1" linkIndex="3" dir="l" state="o"/>
    <connection from="cA2_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_4_0" tl="cA1" linkIndex="4" dir="t" state="o"/>
    <connection from="cA2_cA3" to="cA3_cB3" fromLane="0" toLane="0" via=":cA3_10_0" tl="cA3" linkIndex="10" dir="r" state="O"/>
    <connection from="cA2_cA3" to="cA3_cA4" fromLane="0" toLane="0" via=":cA3_11_0" tl="cA3" linkIndex="11" dir="s" state="O"/>
    <connection from="cA2_cA3" to="cA3_cA4" fromLane="1" toLane="1" via=":cA3_11_1" tl="cA3" linkIndex="12" dir="s" state="O"/>
    <connection from="cA2_cA3" to="cA3_rW3" fromLane="1" toLane="1" via=":cA3_13_0" tl="cA3" linkIndex="13" dir="l" state="o"/>
    <connection from="cA2_cA3" to="cA3_cA2" fromLane="1" toLane="1" via=":cA3_14_0" tl="cA3" linkIndex="14" dir="t" state="o"/>
    <connection from="cA2_cB2" to="cB2_cB1" fromLane="0" toLane="0" via=":cB2_15_0" tl="cB2" linkIndex="15" dir="r" state="o"/>
    <connection from="cA2_cB2" to="cB2_cC2" fromLane="0" toLane="0" via=":cB2_16_0" tl="cB2" linkIndex="16" dir="s" state="o"/>
    <connection from="cA2_cB2" to="cB2_cC2" fromLane="1" toLane="1" via=":cB2_16_1" tl="cB2" linkIndex="17" dir="s" state="o"/>
    <connection from="cA2_cB2" to="cB2_cB3" fromLane="1" toLane="1" via=":cB2_18_0" tl="cB2" linkIndex="18" dir="l" state="o"/>
    <connection from="cA2_cB2" to="cB2_cA2" fromLane="1" toLane="1" via=":cB2_19_0" tl="cB2" linkIndex="19" dir="t" state="o"/>
    <connection from="cA2_rW2" to="rW2_rW3" fromLane="0" toLane="0" via=":rW2_5_0" tl="rW2" linkIndex="5" dir="r" state="O"/>
    <connection from="cA2_rW2" to="rW2_h1m" fromLane="0" toLane="0" via=":rW2_6_0" tl="rW2" linkIndex="6" dir="s" state="O"/>
    <connection from="cA2_rW2" to="rW2_h1m" fromLane="1" toLane="1" via=":rW2_6_1" tl="rW2" linkIndex="7" dir="s" state="O"/>
    <connection from="cA2_rW2" to="rW2_rW1" fromLane="1" toLane="1" via=":rW2_8_0" tl="rW2" linkIndex="8" dir="l" state="o"/>
    <connection from="cA2_rW2" to="rW2_cA2" fromLane="1" toLane="1" via=":rW2_9_0" tl="rW2" linkIndex="9" dir="t" state="o"/>
    <connection from="cA3_cA2" to="cA2_rW2" fromLane="0" toLane="0" via=":cA2_0_0" tl="cA2" linkIndex="0" dir="r" state="O"/>
    <connection from="cA3_cA2" to="cA2_cA1" fromLane="0" toLane="0" via=":cA2_1_0" tl="cA2" linkIndex="1" dir="s" state="O"/>
    <connection from="cA3_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_1_1" tl="cA2" linkIndex="2" dir="s" state="O"/>
    <connection from="cA3_cA2" to="cA2_cB2" fromLane="1" toLane="1" via=":cA2_3_0" tl="cA2" linkIndex="3" dir="l" state="o"/>
    <connection from="cA3_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_4_0" tl="cA2" linkIndex="4" dir="t" state="o"/>
    <connection from="cA3_cA4" to="cA4_cB4" fromLane="0" toLane="0" via=":cA4_10_0" tl="cA4" linkIndex="10" dir="r" state="O"/>
    <connection from="cA3_cA4" to="cA4_cA5" fromLane="0" toLane="0" via=":cA4_11_0" tl="cA4" linkIndex="11" dir="s" state="O"/>
    <connection from="cA3_cA4" to="cA4_cA5" fromLane="1" toLane="1" via=":cA4_11_1" tl="cA4" linkIndex="12" dir="s" state="O"/>
    <connection from="cA3_cA4" to="cA4_rW4" fromLane="1" toLane="1" via=":cA4_13_0" tl="cA4" linkIndex="13" dir="l" state="o"/>
    <connection from="cA3_cA4" to="cA4_cA3" fromLane="1" toLane="1" via=":cA4_14_0" tl="cA4" linkIndex="14" dir="t" state="o"/>
    <connection from="cA3_cB3" to="cB3_cB2" fromLane="0" toLane="0" via=":cB3_15_0" tl="cB3" linkIndex="15" dir="r" state="o"/>
    <connection from="cA3_cB3" to="cB3_cC3" fromLane="0" toLane="0" via=":cB3_16_0" tl="cB3" linkIndex="16" dir="s" state="o"/>
    <connection from="cA3_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_16_1" tl="cB3" linkIndex="17" dir="s" state="o"/>
    <connection from="cA3_cB3" to="cB3_cB4" fromLane="1" toLane="1" via=":cB3_18_0" tl="cB3" linkIndex="18" dir="l" state="o"/>
    <connection from="cA3_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_19_0" tl="cB3" linkIndex="19" dir="t" state="o"/>
    <connection from="cA3_rW3" to="rW3_rW4" fromLane="0" toLane="0" via=":rW3_4_0" tl="rW3" linkIndex="4" dir="r" state="o"/>
    <connection from="cA3_rW3" to="rW3_rW4" fromLane="1" toLane="1" via=":rW3_4_1" tl="rW3" linkIndex="5" dir="r" state="o"/>
    <connection from="cA3_rW3" to="rW3_rW2" fromLane="1" toLane="1" via=":rW3_6_0" tl="rW3" linkIndex="6" dir="l" state="o"/>
    <connection from="cA3_rW3" to="rW3_cA3" fromLane="1" toLane="1" via=":rW3_7_0" tl="rW3" linkIndex="7" dir="t" state="o"/>
    <connection from="cA4_cA3" to="cA3_rW3" fromLane="0" toLane="0" via=":cA3_0_0" tl="cA3" linkIndex="0" dir="r" state="O"/>
    <connection from="cA4_cA3" to="cA3_cA2" fromLane="0" toLane="0" via=":cA3_1_0" tl="cA3" linkIndex="1" dir="s" state="O"/>
    <connection from="cA4_cA3" to="cA3_cA2" fromLane="1" toLane="1" via=":cA3_1_1" tl="cA3" linkIndex="2" dir="s" state="O"/>
    <connection from="cA4_cA3" to="cA3_cB3" fromLane="1" toLane="1" via=":cA3_3_0" tl="cA3" linkIndex="3" dir="l" state="o"/>
    <connection from="cA4_cA3" to="cA3_cA4" fromLane="1" toLane="1" via=":cA3_4_0" tl="cA3" linkIndex="4" dir="t" state="o"/>
    <connection from="cA4_cA5" to="cA5_cB5" fromLane="0" toLane="0" via=":cA5_2_0" dir="r" state="M"/>
    <connection from="cA4_cA5" to="cA5_cB5" fromLane="1" toLane="1" via=":cA5_2_1" dir="r" state="M"/>
    <connection from="cA4_cB4" to="cB4_cB3" fromLane="0" toLane="0" via=":cB4_15_0" tl="cB4" linkIndex="15" dir="r" state="o"/>
    <connection from="cA4_cB4" to="cB4_cC4" fromLane="0" toLane="0" via=":cB4_16_0" tl="cB4" linkIndex="16" dir="s" state="o"/>
    <connection from="cA4_cB4" to="cB4_cC4" fromLane="1" toLane="1" via=":cB4_16_1" tl="cB4" linkIndex="17" dir="s" state="o"/>
    <connection from="cA4_cB4" to="cB4_cB5" fromLane="1" toLane="1" via=":cB4_18_0" tl="cB4" linkIndex="18" dir="l" state="o"/>
    <connection from="cA4_cB4" to="cB4_cA4" fromLane="1" toLane="1" via=":cB4_19_0" tl="cB4" linkIndex="19" dir="t" state="o"/>
    <connection from="cA4_rW4" to="rW4_rNW" fromLane="0" toLane="0" via=":rW4_4_0" tl="rW4" linkIndex="4" dir="r" state="o"/>
    <connection from="cA4_rW4" to="rW4_rNW" fromLane="1" toLane="1" via=":rW4_4_1" tl="rW4" linkIndex="5" dir="r" state="o"/>
    <connection from="cA4_rW4" to="rW4_rW3" fromLane="1" toLane="1" via=":rW4_6_0" tl="rW4" linkIndex="6" dir="l" state="o"/>
    <connection from="cA4_rW4" to="rW4_cA4" fromLane="1" toLane="1" via=":rW4_7_0" tl="rW4" linkIndex="7" dir="t" state="o"/>
    <connection from="cA5_cA4" to="cA4_rW4" fromLane="0" toLane="0" via=":cA4_0_0" tl="cA4" linkIndex="0" dir="r" state="O"/>
    <connection from="cA5_cA4" to="cA4_cA3" fromLane="0" toLane="0" via=":cA4_1_0" tl="cA4" linkIndex="1" dir="s" state="O"/>
    <connection from="cA5_cA4" to="cA4_cA3" fromLane="1" toLane="1" via=":cA4_1_1" tl="cA4" linkIndex="2" dir="s" state="O"/>
    <connection from="cA5_cA4" to="cA4_cB4" fromLane="1" toLane="1" via=":cA4_3_0" tl="cA4" linkIndex="3" dir="l" state="o"/>
    <connection from="cA5_cA4" to="cA4_cA5" fromLane="1" toLane="1" via=":cA4_4_0" tl="cA4" linkIndex="4" dir="t" state="o"/>
    <connection from="cA5_cB5" to="cB5_cB4" fromLane="0" toLane="0" via=":cB5_15_0" tl="cB5" linkIndex="15" dir="r" state="o"/>
    <connection from="cA5_cB5" to="cB5_cC5" fromLane="0" toLane="0" via=":cB5_16_0" tl="cB5" linkIndex="16" dir="s" state="o"/>
    <connection from="cA5_cB5" to="cB5_cC5" fromLane="1" toLane="1" via=":cB5_16_1" tl="cB5" linkIndex="17" dir="s" state="o"/>
    <connection from="cA5_cB5" to="cB5_rN1" fromLane="1" toLane="1" via=":cB5_18_0" tl="cB5" linkIndex="18" dir="l" state="o"/>
    <connection from="cA5_cB5" to="cB5_cA5" fromLane="1" toLane="1" via=":cB5_19_0" tl="cB5" linkIndex="19" dir="t" state="o"/>
    <connection from="cB0_cA0" to="cA0_cA1" fromLane="0" toLane="0" via=":cA0_2_0" dir="r" state="M"/>
    <connection from="cB0_cA0" to="cA0_cA1" fromLane="1" toLane="1" via=":cA0_2_1" dir="r" state="M"/>
    <connection from="cB0_cB1" to="cB1_cC1" fromLane="0" toLane="0" via=":cB1_10_0" tl="cB1" linkIndex="10" dir="r" state="O"/>
    <connection from="cB0_cB1" to="cB1_cB2" fromLane="0" toLane="0" via=":cB1_11_0" tl="cB1" linkIndex="11" dir="s" state="O"/>
    <connection from="cB0_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_11_1" tl="cB1" linkIndex="12" dir="s" state="O"/>
    <connection from="cB0_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_13_0" tl="cB1" linkIndex="13" dir="l" state="o"/>
    <connection from="cB0_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_14_0" tl="cB1" linkIndex="14" dir="t" state="o"/>
    <connection from="cB0_cC0" to="cC0_rS2" fromLane="0" toLane="0" via=":cC0_15_0" tl="cC0" linkIndex="15" dir="r" state="o"/>
    <connection from="cB0_cC0" to="cC0_cD0" fromLane="0" toLane="0" via=":cC0_16_0" tl="cC0" linkIndex="16" dir="s" state="o"/>
    <connection from="cB0_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_16_1" tl="cC0" linkIndex="17" dir="s" state="o"/>
    <connection from="cB0_cC0" to="cC0_cC1" fromLane="1" toLane="1" via=":cC0_18_0" tl="cC0" linkIndex="18" dir="l" state="o"/>
    <connection from="cB0_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_19_0" tl="cC0" linkIndex="19" dir="t" state="o"/>
    <connection from="cB0_rS1" to="rS1_rSW" fromLane="0" toLane="0" via=":rS1_0_0" tl="rS1" linkIndex="0" dir="r" state="o"/>
    <connection from="cB0_rS1" to="rS1_rSW" fromLane="1" toLane="1" via=":rS1_0_1" tl="rS1" linkIndex="1" dir="r" state="o"/>
    <connection from="cB0_rS1" to="rS1_rS2" fromLane="1" toLane="1" via=":rS1_2_0" tl="rS1" linkIndex="2" dir="l" state="o"/>
    <connection from="cB0_rS1" to="rS1_cB0" fromLane="1" toLane="1" via=":rS1_3_0" tl="rS1" linkIndex="3" dir="t" state="o"/>
    <connection from="cB1_cA1" to="cA1_cA2" fromLane="0" toLane="0" via=":cA1_5_0" tl="cA1" linkIndex="5" dir="r" state="o"/>
    <connection from="cB1_cA1" to="cA1_rW1" fromLane="0" toLane="0" via=":cA1_6_0" tl="cA1" linkIndex="6" dir="s" state="o"/>
    <connection from="cB1_cA1" to="cA1_rW1" fromLane="1" toLane="1" via=":cA1_6_1" tl="cA1" linkIndex="7" dir="s" state="o"/>
    <connection from="cB1_cA1" to="cA1_cA0" fromLane="1" toLane="1" via=":cA1_8_0" tl="cA1" linkIndex="8" dir="l" state="o"/>
    <connection from="cB1_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_9_0" tl="cA1" linkIndex="9" dir="t" state="o"/>
    <connection from="cB1_cB0" to="cB0_cA0" fromLane="0" toLane="0" via=":cB0_0_0" tl="cB0" linkIndex="0" dir="r" state="O"/>
    <connection from="cB1_cB0" to="cB0_rS1" fromLane="0" toLane="0" via=":cB0_1_0" tl="cB0" linkIndex="1" dir="s" state="O"/>
    <connection from="cB1_cB0" to="cB0_rS1" fromLane="1" toLane="1" via=":cB0_1_1" tl="cB0" linkIndex="2" dir="s" state="O"/>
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
    <connection from="cB2_cA2" to="cA2_cA3" fromLane="0" toLane="0" via=":cA2_5_0" tl="cA2" linkIndex="5" dir="r" state="o"/>
    <connection from="cB2_cA2" to="cA2_rW2" fromLane="0" toLane="0" via=":cA2_6_0" tl="cA2" linkIndex="6" dir="s" state="o"/>
    <connection from="cB2_cA2" to="cA2_rW2" fromLane="1" toLane="1" via=":cA2_6_1" tl="cA2" linkIndex="7" dir="s" state="o"/>
    <connection from="cB2_cA2" to="cA2_cA1" fromLane="1" toLane="1" via=":cA2_8_0" tl="cA2" linkIndex="8" dir="l" state="o"/>
    <connection from="cB2_cA2" to="cA2_cB2" fromLane="1" toLane="1" via=":cA2_9_0" tl="cA2" linkIndex="9" dir="t" state="o"/>
    <connection from="cB2_cB1" to="cB1_cA1" fromLane="0" toLane="0" via=":cB1_0_0" tl="cB1" linkIndex="0" dir="r" state="O"/>
    <connection from="cB2_cB1" to="cB1_cB0" fromLane="0" toLane="0" via=":cB1_1_0" tl="cB1" linkIndex="1" dir="s" state="O"/>
    <connection from="cB2_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_1_1" tl="cB1" linkIndex="2" dir="s" state="O"/>
    <connection from="cB2_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_3_0" tl="cB1" linkIndex="3" dir="l" state="o"/>
    <connection from="cB2_cB1" to="cB1_cB2" fromLane="1" toLane="1" via=":cB1_4_0" tl="cB1" linkIndex="4" dir="t" state="o"/>
    <connection from="cB2_cB3" to="cB3_cC3" fromLane="0" toLane="0" via=":cB3_10_0" tl="cB3" linkIndex="10" dir="r" state="O"/>
    <connection from="cB2_cB3" to="cB3_cB4" fromLane="0" toLane="0" via=":cB3_11_0" tl="cB3" linkIndex="11" dir="s" state="O"/>
    <connection from="cB2_cB3" to="cB3_cB4" fromLane="1" toLane="1" via=":cB3_11_1" tl="cB3" linkIndex="12" dir="s" state="O"/>
    <connection from="cB2_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_13_0" tl="cB3" linkIndex="13" dir="l" state="o"/>
    <connection from="cB2_cB3" to="cB3_cB2" fromLane="1" toLane="1" via=":cB3_14_0" tl="cB3" linkIndex="14" dir="t" state="o"/>
    <connection from="cB2_cC2" to="cC2_cC1" fromLane="0" toLane="0" via=":cC2_15_0" tl="cC2" linkIndex="15" dir="r" state="o"/>
    <connection from="cB2_cC2" to="cC2_cD2" fromLane="0" toLane="0" via=":cC2_16_0" tl="cC2" linkIndex="16" dir="s" state="o"/>
    <connection from="cB2_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_16_1" tl="cC2" linkIndex="17" dir="s" state="o"/>
    <connection from="cB2_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_18_0" tl="cC2" linkIndex="18" dir="l" state="o"/>
    <connection from="cB2_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_19_0" tl="cC2" linkIndex="19" dir="t" state="o"/>
    <connection from="cB3_cA3" to="cA3_cA4" fromLane="0" toLane="0" via=":cA3_5_0" tl="cA3" linkIndex="5" dir="r" state="o"/>
    <connection from="cB3_cA3" to="cA3_rW3" fromLane="0" toLane="0" via=":cA3_6_0" tl="cA3" linkIndex="6" dir="s" state="o"/>
    <connection from="cB3_cA3" to="cA3_rW3" fromLane="1" toLane="1" via=":cA3_6_1" tl="cA3" linkIndex="7" dir="s" state="o"/>
    <connection from="cB3_cA3" to="cA3_cA2" fromLane="1" toLane="1" via=":cA3_8_0" tl="cA3" linkIndex="8" dir="l" state="o"/>
    <connection from="cB3_cA3" to="cA3_cB3" fromLane="1" toLane="1" via=":cA3_9_0" tl="cA3" linkIndex="9" dir="t" state="o"/>
    <connection from="cB3_cB2" to="cB2_cA2" fromLane="0" toLane="0" via=":cB2_0_0" tl="cB2" linkIndex="0" dir="r" state="O"/>
    <connection from="cB3_cB2" to="cB2_cB1" fromLane="0" toLane="0" via=":cB2_1_0" tl="cB2" linkIndex="1" dir="s" state="O"/>
    <connection from="cB3_cB2" to="cB2_cB1" fromLane="1" toLane="1" via=":cB2_1_1" tl="cB2" linkIndex="2" dir="s" state="O"/>
    <connection from="cB3_cB2" to="cB2_cC2" fromLane="1" toLane="1" via=":cB2_3_0" tl="cB2" linkIndex="3" dir="l" state="o"/>
    <connection from="cB3_cB2" to="cB2_cB3" fromLane="1" toLane="1" via=":cB2_4_0" tl="cB2" linkIndex="4" dir="t" state="o"/>
    <connection from="cB3_cB4" to="cB4_cC4" fromLane="0" toLane="0" via=":cB4_10_0" tl="cB4" linkIndex="10" dir="r" state="O"/>
    <connection from="cB3_cB4" to="cB4_cB5" fromLane="0" toLane="0" via=":cB4_11_0" tl="cB4" linkIndex="11" dir="s" state="O"/>
    <connection from="cB3_cB4" to="cB4_cB5" fromLane="1" toLane="1" via=":cB4_11_1" tl="cB4" linkIndex="12" dir="s" state="O"/>
    <connection from="cB3_cB4" to="cB4_cA4" fromLane="1" toLane="1" via=":cB4_13_0" tl="cB4" linkIndex="13" dir="l" state="o"/>
    <connection from="cB3_cB4" to="cB4_cB3" fromLane="1" toLane="1" via=":cB4_14_0" tl="cB4" linkIndex="14" dir="t" state="o"/>
    <connection from="cB3_cC3" to="cC3_cC2" fromLane="0" toLane="0" via=":cC3_15_0" tl="cC3" linkIndex="15" dir="r" state="o"/>
    <connection from="cB3_cC3" to="cC3_cD3" fromLane="0" toLane="0" via=":cC3_16_0" tl="cC3" linkIndex="16" dir="s" state="o"/>
    <connection from="cB3_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_16_1" tl="cC3" linkIndex="17" dir="s" state="o"/>
    <connection from="cB3_cC3" to="cC3_cC4" fromLane="1" toLane="1" via=":cC3_18_0" tl="cC3" linkIndex="18" dir="l" state="o"/>
    <connection from="cB3_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_19_0" tl="cC3" linkIndex="19" dir="t" state="o"/>
    <connection from="cB4_cA4" to="cA4_cA5" fromLane="0" toLane="0" via=":cA4_5_0" tl="cA4" linkIndex="5" dir="r" state="o"/>
    <connection from="cB4_cA4" to="cA4_rW4" fromLane="0" toLane="0" via=":cA4_6_0" tl="cA4" linkIndex="6" dir="s" state="o"/>
    <connection from="cB4_cA4" to="cA4_rW4" fromLane="1" toLane="1" via=":cA4_6_1" tl="cA4" linkIndex="7" dir="s" state="o"/>
    <connection from="cB4_cA4" to="cA4_cA3" fromLane="1" toLane="1" via=":cA4_8_0" tl="cA4" linkIndex="8" dir="l" state="o"/>
    <connection from="cB4_cA4" to="cA4_cB4" fromLane="1" toLane="1" via=":cA4_9_0" tl="cA4" linkIndex="9" dir="t" state="o"/>
    <connection from="cB4_cB3" to="cB3_cA3" fromLane="0" toLane="0" via=":cB3_0_0" tl="cB3" linkIndex="0" dir="r" state="O"/>
    <connection from="cB4_cB3" to="cB3_cB2" fromLane="0" toLane="0" via=":cB3_1_0" tl="cB3" linkIndex="1" dir="s" state="O"/>
    <connection from="cB4_cB3" to="cB3_cB2" fromLane="1" toLane="1" via=":cB3_1_1" tl="cB3" linkIndex="2" dir="s" state="O"/>
    <connection from="cB4_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_3_0" tl="cB3" linkIndex="3" dir="l" state="o"/>
    <connection from="cB4_cB3" to="cB3_cB4" fromLane="1" toLane="1" via=":cB3_4_0" tl="cB3" linkIndex="4" dir="t" state="o"/>
    <connection from="cB4_cB5" to="cB5_cC5" fromLane="0" toLane="0" via=":cB5_10_0" tl="cB5" linkIndex="10" dir="r" state="O"/>
    <connection from="cB4_cB5" to="cB5_rN1" fromLane="0" toLane="0" via=":cB5_11_0" tl="cB5" linkIndex="11" dir="s" state="O"/>
    <connection from="cB4_cB5" to="cB5_rN1" fromLane="1" toLane="1" via=":cB5_11_1" tl="cB5" linkIndex="12" dir="s" state="O"/>
    <connection from="cB4_cB5" to="cB5_cA5" fromLane="1" toLane="1" via=":cB5_13_0" tl="cB5" linkIndex="13" dir="l" state="o"/>
    <connection from="cB4_cB5" to="cB5_cB4" fromLane="1" toLane="1" via=":cB5_14_0" tl="cB5" linkIndex="14" dir="t" state="o"/>
    <connection from="cB4_cC4" to="cC4_cC3" fromLane="0" toLane="0" via=":cC4_15_0" tl="cC4" linkIndex="15" dir="r" state="o"/>
    <connection from="cB4_cC4" to="cC4_cD4" fromLane="0" toLane="0" via=":cC4_16_0" tl="cC4" linkIndex="16" dir="s" state="o"/>
    <connection from="cB4_cC4" to="cC4_cD4" fromLane="1" toLane="1" via=":cC4_16_1" tl="cC4" linkIndex="17" dir="s" state="o"/>
    <connection from="cB4_cC4" to="cC4_cC5" fromLane="1" toLane="1" via=":cC4_18_0" tl="cC4" linkIndex="18" dir="l" state="o"/>
    <connection from="cB4_cC4" to="cC4_cB4" fromLane="1" toLane="1" via=":cC4_19_0" tl="cC4" linkIndex="19" dir="t" state="o"/>
    <connection from="cB5_cA5" to="cA5_cA4" fromLane="0" toLane="0" via=":cA5_0_0" dir="l" state="M"/>
    <connection from="cB5_cA5" to="cA5_cA4" fromLane="1" toLane="1" via=":cA5_0_1" dir="l" state="M"/>
    <connection from="cB5_cB4" to="cB4_cA4" fromLane="0" toLane="0" via=":cB4_0_0" tl="cB4" linkIndex="0" dir="r" state="O"/>
    <connection from="cB5_cB4" to="cB4_cB3" fromLane="0" toLane="0" via=":cB4_1_0" tl="cB4" linkIndex="1" dir="s" state="O"/>
    <connection from="cB5_cB4" to="cB4_cB3" fromLane="1" toLane="1" via=":cB4_1_1" tl="cB4" linkIndex="2" dir="s" state="O"/>
    <connection from="cB5_cB4" to="cB4_cC4" fromLane="1" toLane="1" via=":cB4_3_0" tl="cB4" linkIndex="3" dir="l" state="o"/>
    <connection from="cB5_cB4" to="cB4_cB5" fromLane="1" toLane="1" via=":cB4_4_0" tl="cB4" linkIndex="4" dir="t" state="o"/>
    <connection from="cB5_cC5" to="cC5_cC4" fromLane="0" toLane="0" via=":cC5_15_0" tl="cC5" linkIndex="15" dir="r" state="o"/>
    <connection from="cB5_cC5" to="cC5_cD5" fromLane="0" toLane="0" via=":cC5_16_0" tl="cC5" linkIndex="16" dir="s" state="o"/>
    <connection from="cB5_cC5" to="cC5_cD5" fromLane="1" toLane="1" via=":cC5_16_1" tl="cC5" linkIndex="17" dir="s" state="o"/>
    <connection from="cB5_cC5" to="cC5_rN2" fromLane="1" toLane="1" via=":cC5_18_0" tl="cC5" linkIndex="18" dir="l" state="o"/>
    <connection from="cB5_cC5" to="cC5_cB5" fromLane="1" toLane="1" via=":cC5_19_0" tl="cC5" linkIndex="19" dir="t" state="o"/>
    <connection from="cB5_rN1" to="rN1_rN2" fromLane="0" toLane="0" via=":rN1_4_0" tl="rN1" linkIndex="4" dir="r" state="o"/>
    <connection from="cB5_rN1" to="rN1_rN2" fromLane="1" toLane="1" via=":rN1_4_1" tl="rN1" linkIndex="5" dir="r" state="o"/>
    <connection from="cB5_rN1" to="rN1_rNW" fromLane="1" toLane="1" via=":rN1_6_0" tl="rN1" linkIndex="6" dir="l" state="o"/>
    <connection from="cB5_rN1" to="rN1_cB5" fromLane="1" toLane="1" via=":rN1_7_0" tl="rN1" linkIndex="7" dir="t" state="o"/>
    <connection from="cC0_cB0" to="cB0_cB1" fromLane="0" toLane="0" via=":cB0_5_0" tl="cB0" linkIndex="5" dir="r" state="o"/>
    <connection from="cC0_cB0" to="cB0_cA0" fromLane="0" toLane="0" via=":cB0_6_0" tl="cB0" linkIndex="6" dir="s" state="o"/>
    <connection from="cC0_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_6_1" tl="cB0" linkIndex="7" dir="s" state="o"/>
    <connection from="cC0_cB0" to="cB0_rS1" fromLane="1" toLane="1" via=":cB0_8_0" tl="cB0" linkIndex="8" dir="l" state="o"/>
    <connection from="cC0_cB0" to="cB0_cC0" fromLane="1" toLane="1" via=":cB0_9_0" tl="cB0" linkIndex="9" dir="t" state="o"/>
    <connection from="cC0_cC1" to="cC1_cD1" fromLane="0" toLane="0" via=":cC1_10_0" tl="cC1" linkIndex="10" dir="r" state="O"/>
    <connection from="cC0_cC1" to="cC1_cC2" fromLane="0" toLane="0" via=":cC1_11_0" tl="cC1" linkIndex="11" dir="s" state="O"/>
    <connection from="cC0_cC1" to="cC1_cC2" fromLane="1" toLane="1" via=":cC1_11_1" tl="cC1" linkIndex="12" dir="s" state="O"/>
    <connection from="cC0_cC1" to="cC1_cB1" fromLane="1" toLane="1" via=":cC1_13_0" tl="cC1" linkIndex="13" dir="l" state="o"/>
    <connection from="cC0_cC1" to="cC1_cC0" fromLane="1" toLane="1" via=":cC1_14_0" tl="cC1" linkIndex="14" dir="t" state="o"/>
    <connection from="cC0_cD0" to="cD0_rS3" fromLane="0" toLane="0" via=":cD0_15_0" tl="cD0" linkIndex="15" dir="r" state="o"/>
    <connection from="cC0_cD0" to="cD0_cE0" fromLane="0" toLane="0" via=":cD0_16_0" tl="cD0" linkIndex="16" dir="s" state="o"/>
    <connection from="cC0_cD0" to="cD0_cE0" fromLane="1" toLane="1" via=":cD0_16_1" tl="cD0" linkIndex="17" dir="s" state="o"/>
    <connection from="cC0_cD0" to="cD0_cD1" fromLane="1" toLane="1" via=":cD0_18_0" tl="cD0" linkIndex="18" dir="l" state="o"/>
    <connection from="cC0_cD0" to="cD0_cC0" fromLane="1" toLane="1" via=":cD0_19_0" tl="cD0" linkIndex="19" dir="t" state="o"/>
    <connection from="cC0_rS2" to="rS2_rS1" fromLane="0" toLane="0" via=":rS2_0_0" tl="rS2" linkIndex="0" dir="r" state="O"/>
    <connection from="cC0_rS2" to="rS2_h4m" fromLane="0" toLane="0" via=":rS2_1_0" tl="rS2" linkIndex="1" dir="s" state="O"/>
    <connection from="cC0_rS2" to="rS2_h4m" fromLane="1" toLane="1" via=":rS2_1_1" tl="rS2" linkIndex="2" dir="s" state="O"/>
    <connection from="cC0_rS2" to="rS2_rS3" fromLane="1" toLane="1" via=":rS2_3_0" tl="rS2" linkIndex="3" dir="l" state="o"/>
    <connection from="cC0_rS2" to="rS2_cC0" fromLane="1" toLane="1" via=":rS2_4_0" tl="rS2" linkIndex="4" dir="t" state="o"/>
    <connection from="cC1_cB1" to="cB1_cB2" fromLane="0" toLane="0" via=":cB1_5_0" tl="cB1" linkIndex="5" dir="r" state="o"/>
    <connection from="cC1_cB1" to="cB1_cA1" fromLane="0" toLane="0" via=":cB1_6_0" tl="cB1" linkIndex="6" dir="s" state="o"/>
    <connection from="cC1_cB1" to="cB1_cA1" fromLane="1" toLane="1" via=":cB1_6_1" tl="cB1" linkIndex="7" dir="s" state="o"/>
    <connection from="cC1_cB1" to="cB1_cB0" fromLane="1" toLane="1" via=":cB1_8_0" tl="cB1" linkIndex="8" dir="l" state="o"/>
    <connection from="cC1_cB1" to="cB1_cC1" fromLane="1" toLane="1" via=":cB1_9_0" tl="cB1" linkIndex="9" dir="t" state="o"/>
    <connection from="cC1_cC0" to="cC0_cB0" fromLane="0" toLane="0" via=":cC0_0_0" tl="cC0" linkIndex="0" dir="r" state="O"/>
    <connection from="cC1_cC0" to="cC0_rS2" fromLane="0" toLane="0" via=":cC0_1_0" tl="cC0" linkIndex="1" dir="s" state="O"/>
    <connection from="cC1_cC0" to="cC0_rS2" fromLane="1" toLane="1" via=":cC0_1_1" tl="cC0" linkIndex="2" dir="s" state="O"/>
    <connection from="cC1_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_3_0" tl="cC0" linkIndex="3" dir="l" state="o"/>
    <connection from="cC1_cC0" to="cC0_cC1" fromLane="1" toLane="1" via=":cC0_4_0" tl="cC0" linkIndex="4" dir="t" state="o"/>
    <connection from="cC1_cC2" to="cC2_cD2" fromLane="0" toLane="0" via=":cC2_10_0" tl="cC2" linkIndex="10" dir="r" state="O"/>
    <connection from="cC1_cC2" to="cC2_cC3" fromLane="0" toLane="0" via=":cC2_11_0" tl="cC2" linkIndex="11" dir="s" state="O"/>
    <connection from="cC1_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_11_1" tl="cC2" linkIndex="12" dir="s" state="O"/>
    <connection from="cC1_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_13_0" tl="cC2" linkIndex="13" dir="l" state="o"/>
    <connection from="cC1_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_14_0" tl="cC2" linkIndex="14" dir="t" state="o"/>
    <connection from="cC1_cD1" to="cD1_cD0" fromLane="0" toLane="0" via=":cD1_15_0" tl="cD1" linkIndex="15" dir="r" state="o"/>
    <connection from="cC1_cD1" to="cD1_cE1" fromLane="0" toLane="0" via=":cD1_16_0" tl="cD1" linkIndex="16" dir="s" state="o"/>
    <connection from="cC1_cD1" to="cD1_cE1" fromLane="1" toLane="1" via=":cD1_16_1" tl="cD1" linkIndex="17" dir="s" state="o"/>
    <connection from="cC1_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_18_0" tl="cD1" linkIndex="18" dir="l" state="o"/>
    <connection from="cC1_cD1" to="cD1_cC1" fromLane="1" toLane="1" via=":cD1_19_0" tl="cD1" linkIndex="19" dir="t" state="o"/>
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
    <connection from="cC2_cC3" to="cC3_cC4" fromLane="0" toLane="0" via=":cC3_11_0" tl="cC3" linkIndex="11" dir="s" state="O"/>
    <connection from="cC2_cC3" to="cC3_cC4" fromLane="1" toLane="1" via=":cC3_11_1" tl="cC3" linkIndex="12" dir="s" state="O"/>
    <connection from="cC2_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_13_0" tl="cC3" linkIndex="13" dir="l" state="o"/>
    <connection from="cC2_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_14_0" tl="cC3" linkIndex="14" dir="t" state="o"/>
    <connection from="cC2_cD2" to="cD2_cD1" fromLane="0" toLane="0" via=":cD2_15_0" tl="cD2" linkIndex="15" dir="r" state="o"/>
    <connection from="cC2_cD2" to="cD2_cE2" fromLane="0" toLane="0" via=":cD2_16_0" tl="cD2" linkIndex="16" dir="s" state="o"/>
    <connection from="cC2_cD2" to="cD2_cE2" fromLane="1" toLane="1" via=":cD2_16_1" tl="cD2" linkIndex="17" dir="s" state="o"/>
    <connection from="cC2_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_18_0" tl="cD2" linkIndex="18" dir="l" state="o"/>
    <connection from="cC2_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_19_0" tl="cD2" linkIndex="19" dir="t" state="o"/>
    <connection from="cC3_cB3" to="cB3_cB4" fromLane="0" toLane="0" via=":cB3_5_0" tl="cB3" linkIndex="5" dir="r" state="o"/>
    <connection from="cC3_cB3" to="cB3_cA3" fromLane="0" toLane="0" via=":cB3_6_0" tl="cB3" linkIndex="6" dir="s" state="o"/>
    <connection from="cC3_cB3" to="cB3_cA3" fromLane="1" toLane="1" via=":cB3_6_1" tl="cB3" linkIndex="7" dir="s" state="o"/>
    <connection from="cC3_cB3" to="cB3_cB2" fromLane="1" toLane="1" via=":cB3_8_0" tl="cB3" linkIndex="8" dir="l" state="o"/>
    <connection from="cC3_cB3" to="cB3_cC3" fromLane="1" toLane="1" via=":cB3_9_0" tl="cB3" linkIndex="9" dir="t" state="o"/>
    <connection from="cC3_cC2" to="cC2_cB2" fromLane="0" toLane="0" via=":cC2_0_0" tl="cC2" linkIndex="0" dir="r" state="O"/>
    <connection from="cC3_cC2" to="cC2_cC1" fromLane="0" toLane="0" via=":cC2_1_0" tl="cC2" linkIndex="1" dir="s" state="O"/>
    <connection from="cC3_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_1_1" tl="cC2" linkIndex="2" dir="s" state="O"/>
    <connection from="cC3_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_3_0" tl="cC2" linkIndex="3" dir="l" state="o"/>
    <connection from="cC3_cC2" to="cC2_cC3" fromLane="1" toLane="1" via=":cC2_4_0" tl="cC2" linkIndex="4" dir="t" state="o"/>
    <connection from="cC3_cC4" to="cC4_cD4" fromLane="0" toLane="0" via=":cC4_10_0" tl="cC4" linkIndex="10" dir="r" state="O"/>
    <connection from="cC3_cC4" to="cC4_cC5" fromLane="0" toLane="0" via=":cC4_11_0" tl="cC4" linkIndex="11" dir="s" state="O"/>
    <connection from="cC3_cC4" to="cC4_cC5" fromLane="1" toLane="1" via=":cC4_11_1" tl="cC4" linkIndex="12" dir="s" state="O"/>
    <connection from="cC3_cC4" to="cC4_cB4" fromLane="1" toLane="1" via=":cC4_13_0" tl="cC4" linkIndex="13" dir="l" state="o"/>
    <connection from="cC3_cC4" to="cC4_cC3" fromLane="1" toLane="1" via=":cC4_14_0" tl="cC4" linkIndex="14" dir="t" state="o"/>
    <connection from="cC3_cD3" to="cD3_cD2" fromLane="0" toLane="0" via=":cD3_15_0" tl="cD3" linkIndex="15" dir="r" state="o"/>
    <connection from="cC3_cD3" to="cD3_cE3" fromLane="0" toLane="0" via=":cD3_16_0" tl="cD3" linkIndex="16" dir="s" state="o"/>
    <connection from="cC3_cD3" to="cD3_cE3" fromLane="1" toLane="1" via=":cD3_16_1" tl="cD3" linkIndex="17" dir="s" state="o"/>
    <connection from="cC3_cD3" to="cD3_cD4" fromLane="1" toLane="1" via=":cD3_18_0" tl="cD3" linkIndex="18" dir="l" state="o"/>
    <connection from="cC3_cD3" to="cD3_cC3" fromLane="1" toLane="1" via=":cD3_19_0" tl="cD3" linkIndex="19" dir="t" state="o"/>
    <connection from="cC4_cB4" to="cB4_cB5" fromLane="0" toLane="0" via=":cB4_5_0" tl="cB4" linkIndex="5" dir="r" state="o"/>
    <connection from="cC4_cB4" to="cB4_cA4" fromLane="0" toLane="0" via=":cB4_6_0" tl="cB4" linkIndex="6" dir="s" state="o"/>
    <connection from="cC4_cB4" to="cB4_cA4" fromLane="1" toLane="1" via=":cB4_6_1" tl="cB4" linkIndex="7" dir="s" state="o"/>
    <connection from="cC4_cB4" to="cB4_cB3" fromLane="1" toLane="1" via=":cB4_8_0" tl="cB4" linkIndex="8" dir="l" state="o"/>
    <connection from="cC4_cB4" to="cB4_cC4" fromLane="1" toLane="1" via=":cB4_9_0" tl="cB4" linkIndex="9" dir="t" state="o"/>
    <connection from="cC4_cC3" to="cC3_cB3" fromLane="0" toLane="0" via=":cC3_0_0" tl="cC3" linkIndex="0" dir="r" state="O"/>
    <connection from="cC4_cC3" to="cC3_cC2" fromLane="0" toLane="0" via=":cC3_1_0" tl="cC3" linkIndex="1" dir="s" state="O"/>
    <connection from="cC4_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_1_1" tl="cC3" linkIndex="2" dir="s" state="O"/>
    <connection from="cC4_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_3_0" tl="cC3" linkIndex="3" dir="l" state="o"/>
    <connection from="cC4_cC3" to="cC3_cC4" fromLane="1" toLane="1" via=":cC3_4_0" tl="cC3" linkIndex="4" dir="t" state="o"/>
    <connection from="cC4_cC5" to="cC5_cD5" fromLane="0" toLane="0" via=":cC5_10_0" tl="cC5" linkIndex="10" dir="r" state="O"/>
    <connection from="cC4_cC5" to="cC5_rN2" fromLane="0" toLane="0" via=":cC5_11_0" tl="cC5" linkIndex="11" dir="s" state="O"/>
    <connection from="cC4_cC5" to="cC5_rN2" fromLane="1" toLane="1" via=":cC5_11_1" tl="cC5" linkIndex="12" dir="s" state="O"/>
    <connection from="cC4_cC5" to="cC5_cB5" fromLane="1" toLane="1" via=":cC5_13_0" tl="cC5" linkIndex="13" dir="l" state="o"/>
    <connection from="cC4_cC5" to="cC5_cC4" fromLane="1" toLane="1" via=":cC5_14_0" tl="cC5" linkIndex="14" dir="t" state="o"/>
    <connection from="cC4_cD4" to="cD4_cD3" fromLane="0" toLane="0" via=":cD4_15_0" tl="cD4" linkIndex="15" dir="r" state="o"/>
    <connection from="cC4_cD4" to="cD4_cE4" fromLane="0" toLane="0" via=":cD4_16_0" tl="cD4" linkIndex="16" dir="s" state="o"/>
    <connection from="cC4_cD4" to="cD4_cE4" fromLane="1" toLane="1" via=":cD4_16_1" tl="cD4" linkIndex="17" dir="s" state="o"/>
    <connection from="cC4_cD4" to="cD4_cD5" fromLane="1" toLane="1" via=":cD4_18_0" tl="cD4" linkIndex="18" dir="l" state="o"/>
    <connection from="cC4_cD4" to="cD4_cC4" fromLane="1" toLane="1" via=":cD4_19_0" tl="cD4" linkIndex="19" dir="t" state="o"/>
    <connection from="cC5_cB5" to="cB5_rN1" fromLane="0" toLane="0" via=":cB5_5_0" tl="cB5" linkIndex="5" dir="r" state="o"/>
    <connection from="cC5_cB5" to="cB5_cA5" fromLane="0" toLane="0" via=":cB5_6_0" tl="cB5" linkIndex="6" dir="s" state="o"/>
    <connection from="cC5_cB5" to="cB5_cA5" fromLane="1" toLane="1" via=":cB5_6_1" tl="cB5" linkIndex="7" dir="s" state="o"/>
    <connection from="cC5_cB5" to="cB5_cB4" fromLane="1" toLane="1" via=":cB5_8_0" tl="cB5" linkIndex="8" dir="l" state="o"/>
    <connection from="cC5_cB5" to="cB5_cC5" fromLane="1" toLane="1" via=":cB5_9_0" tl="cB5" linkIndex="9" dir="t" state="o"/>
    <connection from="cC5_cC4" to="cC4_cB4" fromLane="0" toLane="0" via=":cC4_0_0" tl="cC4" linkIndex="0" dir="r" state="O"/>
    <connection from="cC5_cC4" to="cC4_cC3" fromLane="0" toLane="0" via=":cC4_1_0" tl="cC4" linkIndex="1" dir="s" state="O"/>
    <connection from="cC5_cC4" to="cC4_cC3" fromLane="1" toLane="1" via=":cC4_1_1" tl="cC4" linkIndex="2" dir="s" state="O"/>
    <connection from="cC5_cC4" to="cC4_cD4" fromLane="1" toLane="1" via=":cC4_3_0" tl="cC4" linkIndex="3" dir="l" state="o"/>
    <connection from="cC5_cC4" to="cC4_cC5" fromLane="1" toLane="1" via=":cC4_4_0" tl="cC4" linkIndex="4" dir="t" state="o"/>
    <connection from="cC5_cD5" to="cD5_cD4" fromLane="0" toLane="0" via=":cD5_15_0" tl="cD5" linkIndex="15" dir="r" state="o"/>
    <connection from="cC5_cD5" to="cD5_cE5" fromLane="0" toLane="0" via=":cD5_16_0" tl="cD5" linkIndex="16" dir="s" state="o"/>
    <connection from="cC5_cD5" to="cD5_cE5" fromLane="1" toLane="1" via=":cD5_16_1" tl="cD5" linkIndex="17" dir="s" state="o"/>
    <connection from="cC5_cD5" to="cD5_rN3" fromLane="1" toLane="1" via=":cD5_18_0" tl="cD5" linkIndex="18" dir="l" state="o"/>
    <connection from="cC5_cD5" to="cD5_cC5" fromLane="1" toLane="1" via=":cD5_19_0" tl="cD5" linkIndex="19" dir="t" state="o"/>
    <connection from="cC5_rN2" to="rN2_rN3" fromLane="0" toLane="0" via=":rN2_4_0" tl="rN2" linkIndex="4" dir="r" state="o"/>
    <connection from="cC5_rN2" to="rN2_rN3" fromLane="1" toLane="1" via=":rN2_4_1" tl="rN2" linkIndex="5" dir="r" state="o"/>
    <connection from="cC5_rN2" to="rN2_rN1" fromLane="1" toLane="1" via=":rN2_6_0" tl="rN2" linkIndex="6" dir="l" state="o"/>
    <connection from="cC5_rN2" to="rN2_cC5" fromLane="1" toLane="1" via=":rN2_7_0" tl="rN2" linkIndex="7" dir="t" state="o"/>
    <connection from="cD0_cC0" to="cC0_cC1" fromLane="0" toLane="0" via=":cC0_5_0" tl="cC0" linkIndex="5" dir="r" state="o"/>
    <connection from="cD0_cC0" to="cC0_cB0" fromLane="0" toLane="0" via=":cC0_6_0" tl="cC0" linkIndex="6" dir="s" state="o"/>
    <connection from="cD0_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_6_1" tl="cC0" linkIndex="7" dir="s" state="o"/>
    <connection from="cD0_cC0" to="cC0_rS2" fromLane="1" toLane="1" via=":cC0_8_0" tl="cC0" linkIndex="8" dir="l" state="o"/>
    <connection from="cD0_cC0" to="cC0_cD0" fromLane="1" toLane="1" via=":cC0_9_0" tl="cC0" linkIndex="9" dir="t" state="o"/>
    <connection from="cD0_cD1" to="cD1_cE1" fromLane="0" toLane="0" via=":cD1_10_0" tl="cD1" linkIndex="10" dir="r" state="O"/>
    <connection from="cD0_cD1" to="cD1_cD2" fromLane="0" toLane="0" via=":cD1_11_0" tl="cD1" linkIndex="11" dir="s" state="O"/>
    <connection from="cD0_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_11_1" tl="cD1" linkIndex="12" dir="s" state="O"/>
    <connection from="cD0_cD1" to="cD1_cC1" fromLane="1" toLane="1" via=":cD1_13_0" tl="cD1" linkIndex="13" dir="l" state="o"/>
    <connection from="cD0_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_14_0" tl="cD1" linkIndex="14" dir="t" state="o"/>
    <connection from="cD0_cE0" to="cE0_rS4" fromLane="0" toLane="0" via=":cE0_15_0" tl="cE0" linkIndex="15" dir="r" state="o"/>
    <connection from="cD0_cE0" to="cE0_cF0" fromLane="0" toLane="0" via=":cE0_16_0" tl="cE0" linkIndex="16" dir="s" state="o"/>
    <connection from="cD0_cE0" to="cE0_cF0" fromLane="1" toLane="1" via=":cE0_16_1" tl="cE0" linkIndex="17" dir="s" state="o"/>
    <connection from="cD0_cE0" to="cE0_cE1" fromLane="1" toLane="1" via=":cE0_18_0" tl="cE0" linkIndex="18" dir="l" state="o"/>
    <connection from="cD0_cE0" to="cE0_cD0" fromLane="1" toLane="1" via=":cE0_19_0" tl="cE0" linkIndex="19" dir="t" state="o"/>
    <connection from="cD0_rS3" to="rS3_rS2" fromLane="0" toLane="0" via=":rS3_0_0" tl="rS3" linkIndex="0" dir="r" state="o"/>
    <connection from="cD0_rS3" to="rS3_rS2" fromLane="1" toLane="1" via=":rS3_0_1" tl="rS3" linkIndex="1" dir="r" state="o"/>
    <connection from="cD0_rS3" to="rS3_rS4" fromLane="1" toLane="1" via=":rS3_2_0" tl="rS3" linkIndex="2" dir="l" state="o"/>
    <connection from="cD0_rS3" to="rS3_cD0" fromLane="1" toLane="1" via=":rS3_3_0" tl="rS3" linkIndex="3" dir="t" state="o"/>
    <connection from="cD1_cC1" to="cC1_cC2" fromLane="0" toLane="0" via=":cC1_5_0" tl="cC1" linkIndex="5" dir="r" state="o"/>
    <connection from="cD1_cC1" to="cC1_cB1" fromLane="0" toLane="0" via=":cC1_6_0" tl="cC1" linkIndex="6" dir="s" state="o"/>
    <connection from="cD1_cC1" to="cC1_cB1" fromLane="1" toLane="1" via=":cC1_6_1" tl="cC1" linkIndex="7" dir="s" state="o"/>
    <connection from="cD1_cC1" to="cC1_cC0" fromLane="1" toLane="1" via=":cC1_8_0" tl="cC1" linkIndex="8" dir="l" state="o"/>
    <connection from="cD1_cC1" to="cC1_cD1" fromLane="1" toLane="1" via=":cC1_9_0" tl="cC1" linkIndex="9" dir="t" state="o"/>
    <connection from="cD1_cD0" to="cD0_cC0" fromLane="0" toLane="0" via=":cD0_0_0" tl="cD0" linkIndex="0" dir="r" state="O"/>
    <connection from="cD1_cD0" to="cD0_rS3" fromLane="0" toLane="0" via=":cD0_1_0" tl="cD0" linkIndex="1" dir="s" state="O"/>
    <connection from="cD1_cD0" to="cD0_rS3" fromLane="1" toLane="1" via=":cD0_1_1" tl="cD0" linkIndex="2" dir="s" state="O"/>
    <connection from="cD1_cD0" to="cD0_cE0" fromLane="1" toLane="1" via=":cD0_3_0" tl="cD0" linkIndex="3" dir="l" state="o"/>
    <connection from="cD1_cD0" to="cD0_cD1" fromLane="1" toLane="1" via=":cD0_4_0" tl="cD0" linkIndex="4" dir="t" state="o"/>
    <connection from="cD1_cD2" to="cD2_cE2" fromLane="0" toLane="0" via=":cD2_10_0" tl="cD2" linkIndex="10" dir="r" state="O"/>
    <connection from="cD1_cD2" to="cD2_cD3" fromLane="0" toLane="0" via=":cD2_11_0" tl="cD2" linkIndex="11" dir="s" state="O"/>
    <connection from="cD1_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_11_1" tl="cD2" linkIndex="12" dir="s" state="O"/>
    <connection from="cD1_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_13_0" tl="cD2" linkIndex="13" dir="l" state="o"/>
    <connection from="cD1_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_14_0" tl="cD2" linkIndex="14" dir="t" state="o"/>
    <connection from="cD1_cE1" to="cE1_cE0" fromLane="0" toLane="0" via=":cE1_15_0" tl="cE1" linkIndex="15" dir="r" state="o"/>
    <connection from="cD1_cE1" to="cE1_cF1" fromLane="0" toLane="0" via=":cE1_16_0" tl="cE1" linkIndex="16" dir="s" state="o"/>
    <connection from="cD1_cE1" to="cE1_cF1" fromLane="1" toLane="1" via=":cE1_16_1" tl="cE1" linkIndex="17" dir="s" state="o"/>
    <connection from="cD1_cE1" to="cE1_cE2" fromLane="1" toLane="1" via=":cE1_18_0" tl="cE1" linkIndex="18" dir="l" state="o"/>
    <connection from="cD1_cE1" to="cE1_cD1" fromLane="1" toLane="1" via=":cE1_19_0" tl="cE1" linkIndex="19" dir="t" state="o"/>
    <connection from="cD2_cC2" to="cC2_cC3" fromLane="0" toLane="0" via=":cC2_5_0" tl="cC2" linkIndex="5" dir="r" state="o"/>
    <connection from="cD2_cC2" to="cC2_cB2" fromLane="0" toLane="0" via=":cC2_6_0" tl="cC2" linkIndex="6" dir="s" state="o"/>
    <connection from="cD2_cC2" to="cC2_cB2" fromLane="1" toLane="1" via=":cC2_6_1" tl="cC2" linkIndex="7" dir="s" state="o"/>
    <connection from="cD2_cC2" to="cC2_cC1" fromLane="1" toLane="1" via=":cC2_8_0" tl="cC2" linkIndex="8" dir="l" state="o"/>
    <connection from="cD2_cC2" to="cC2_cD2" fromLane="1" toLane="1" via=":cC2_9_0" tl="cC2" linkIndex="9" dir="t" state="o"/>
    <connection from="cD2_cD1" to="cD1_cC1" fromLane="0" toLane="0" via=":cD1_0_0" tl="cD1" linkIndex="0" dir="r" state="O"/>
    <connection from="cD2_cD1" to="cD1_cD0" fromLane="0" toLane="0" via=":cD1_1_0" tl="cD1" linkIndex="1" dir="s" state="O"/>
    <connection from="cD2_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_1_1" tl="cD1" linkIndex="2" dir="s" state="O"/>
    <connection from="cD2_cD1" to="cD1_cE1" fromLane="1" toLane="1" via=":cD1_3_0" tl="cD1" linkIndex="3" dir="l" state="o"/>
    <connection from="cD2_cD1" to="cD1_cD2" fromLane="1" toLane="1" via=":cD1_4_0" tl="cD1" linkIndex="4" dir="t" state="o"/>
    <connection from="cD2_cD3" to="cD3_cE3" fromLane="0" toLane="0" via=":cD3_10_0" tl="cD3" linkIndex="10" dir="r" state="O"/>
    <connection from="cD2_cD3" to="cD3_cD4" fromLane="0" toLane="0" via=":cD3_11_0" tl="cD3" linkIndex="11" dir="s" state="O"/>
    <connection from="cD2_cD3" to="cD3_cD4" fromLane="1" toLane="1" via=":cD3_11_1" tl="cD3" linkIndex="12" dir="s" state="O"/>
    <connection from="cD2_cD3" to="cD3_cC3" fromLane="1" toLane="1" via=":cD3_13_0" tl="cD3" linkIndex="13" dir="l" state="o"/>
    <connection from="cD2_cD3" to="cD3_cD2" fromLane="1" toLane="1" via=":cD3_14_0" tl="cD3" linkIndex="14" dir="t" state="o"/>
    <connection from="cD2_cE2" to="cE2_cE1" fromLane="0" toLane="0" via=":cE2_15_0" tl="cE2" linkIndex="15" dir="r" state="o"/>
    <connection from="cD2_cE2" to="cE2_cF2" fromLane="0" toLane="0" via=":cE2_16_0" tl="cE2" linkIndex="16" dir="s" state="o"/>
    <connection from="cD2_cE2" to="cE2_cF2" fromLane="1" toLane="1" via=":cE2_16_1" tl="cE2" linkIndex="17" dir="s" state="o"/>
    <connection from="cD2_cE2" to="cE2_cE3" fromLane="1" toLane="1" via=":cE2_18_0" tl="cE2" linkIndex="18" dir="l" state="o"/>
    <connection from="cD2_cE2" to="cE2_cD2" fromLane="1" toLane="1" via=":cE2_19_0" tl="cE2" linkIndex="19" dir="t" state="o"/>
    <connection from="cD3_cC3" to="cC3_cC4" fromLane="0" toLane="0" via=":cC3_5_0" tl="cC3" linkIndex="5" dir="r" state="o"/>
    <connection from="cD3_cC3" to="cC3_cB3" fromLane="0" toLane="0" via=":cC3_6_0" tl="cC3" linkIndex="6" dir="s" state="o"/>
    <connection from="cD3_cC3" to="cC3_cB3" fromLane="1" toLane="1" via=":cC3_6_1" tl="cC3" linkIndex="7" dir="s" state="o"/>
    <connection from="cD3_cC3" to="cC3_cC2" fromLane="1" toLane="1" via=":cC3_8_0" tl="cC3" linkIndex="8" dir="l" state="o"/>
    <connection from="cD3_cC3" to="cC3_cD3" fromLane="1" toLane="1" via=":cC3_9_0" tl="cC3" linkIndex="9" dir="t" state="o"/>
    <connection from="cD3_cD2" to="cD2_cC2" fromLane="0" toLane="0" via=":cD2_0_0" tl="cD2" linkIndex="0" dir="r" state="O"/>
    <connection from="cD3_cD2" to="cD2_cD1" fromLane="0" toLane="0" via=":cD2_1_0" tl="cD2" linkIndex="1" dir="s" state="O"/>
    <connection from="cD3_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_1_1" tl="cD2" linkIndex="2" dir="s" state="O"/>
    <connection from="cD3_cD2" to="cD2_cE2" fromLane="1" toLane="1" via=":cD2_3_0" tl="cD2" linkIndex="3" dir="l" state="o"/>
    <connection from="cD3_cD2" to="cD2_cD3" fromLane="1" toLane="1" via=":cD2_4_0" tl="cD2" linkIndex="4" dir="t" state="o"/>
    <connection from="cD3_cD4" to="cD4_cE4" fromLane="0" toLane="0" via=":cD4_10_0" tl="cD4" linkIndex="10" dir="r" state="O"/>
    <connection from="cD3_cD4" to="cD4_cD5" fromLane="0" toLane="0" via=":cD4_11_0" tl="cD4" linkIndex="11" dir="s" state="O"/>
    <connection from="cD3_cD4" to="cD4_cD5" fromLane="1" toLane="1" via=":cD4_11_1" tl="cD4" linkIndex="12" dir="s" state="O"/>
    <connection from="cD3_cD4" to="cD4_cC4" fromLane="1" toLane="1" via=":cD4_13_0" tl="cD4" linkIndex="13" dir="l" state="o"/>
    <connection from="cD3_cD4" to="cD4_cD3" fromLane="1" toLane="1" via=":cD4_14_0" tl="cD4" linkIndex="14" dir="t" state="o"/>
    <connection from="cD3_cE3" to="cE3_cE2" fromLane="0" toLane="0" via=":cE3_15_0" tl="cE3" linkIndex="15" dir="r" state="o"/>
    <connection from="cD3_cE3" to="cE3_cF3" fromLane="0" toLane="0" via=":cE3_16_0" tl="cE3" linkIndex="16" dir="s" state="o"/>
    <connection from="cD3_cE3" to="cE3_cF3" fromLane="1" toLane="1" via=":cE3_16_1" tl="cE3" linkIndex="17" dir="s" state="o"/>
    <connection from="cD3_cE3" to="cE3_cE4" fromLane="1" toLane="1" via=":cE3_18_0" tl="cE3" linkIndex="18" dir="l" state="o"/>
    <connection from="cD3_cE3" to="cE3_cD3" fromLane="1" toLane="1" via=":cE3_19_0" tl="cE3" linkIndex="19" dir="t" state="o"/>
    <connection from="cD4_cC4" to="cC4_cC5" fromLane="0" toLane="0" via=":cC4_5_0" tl="cC4" linkIndex="5" dir="r" state="o"/>
    <connection from="cD4_cC4" to="cC4_cB4" fromLane="0" toLane="0" via=":cC4_6_0" tl="cC4" linkIndex="6" dir="s" state="o"/>
    <connection from="cD4_cC4" to="cC4_cB4" fromLane="1" toLane="1" via=":cC4_6_1" tl="cC4" linkIndex="7" dir="s" state="o"/>
    <connection from="cD4_cC4" to="cC4_cC3" fromLane="1" toLane="1" via=":cC4_8_0" tl="cC4" linkIndex="8" dir="l" state="o"/>
    <connection from="cD4_cC4" to="cC4_cD4" fromLane="1" toLane="1" via=":cC4_9_0" tl="cC4" linkIndex="9" dir="t" state="o"/>
    <connection from="cD4_cD3" to="cD3_cC3" fromLane="0" toLane="0" via=":cD3_0_0" tl="cD3" linkIndex="0" dir="r" state="O"/>
    <connection from="cD4_cD3" to="cD3_cD2" fromLane="0" toLane="0" via=":cD3_1_0" tl="cD3" linkIndex="1" dir="s" state="O"/>
    <connection from="cD4_cD3" to="cD3_cD2" fromLane="1" toLane="1" via=":cD3_1_1" tl="cD3" linkIndex="2" dir="s" state="O"/>
    <connection from="cD4_cD3" to="cD3_cE3" fromLane="1" toLane="1" via=":cD3_3_0" tl="cD3" linkIndex="3" dir="l" state="o"/>
    <connection from="cD4_cD3" to="cD3_cD4" fromLane="1" toLane="1" via=":cD3_4_0" tl="cD3" linkIndex="4" dir="t" state="o"/>
    <connection from="cD4_cD5" to="cD5_cE5" fromLane="0" toLane="0" via=":cD5_10_0" tl="cD5" linkIndex="10" dir="r" state="O"/>
    <connection from="cD4_cD5" to="cD5_rN3" fromLane="0" toLane="0" via=":cD5_11_0" tl="cD5" linkIndex="11" dir="s" state="O"/>
    <connection from="cD4_cD5" to="cD5_rN3" fromLane="1" toLane="1" via=":cD5_11_1" tl="cD5" linkIndex="12" dir="s" state="O"/>
    <connection from="cD4_cD5" to="cD5_cC5" fromLane="1" toLane="1" via=":cD5_13_0" tl="cD5" linkIndex="13" dir="l" state="o"/>
    <connection from="cD4_cD5" to="cD5_cD4" fromLane="1" toLane="1" via=":cD5_14_0" tl="cD5" linkIndex="14" dir="t" state="o"/>
    <connection from="cD4_cE4" to="cE4_cE3" fromLane="0" toLane="0" via=":cE4_15_0" tl="cE4" linkIndex="15" dir="r" state="o"/>
    <connection from="cD4_cE4" to="cE4_cF4" fromLane="0" toLane="0" via=":cE4_16_0" tl="cE4" linkIndex="16" dir="s" state="o"/>
    <connection from="cD4_cE4" to="cE4_cF4" fromLane="1" toLane="1" via=":cE4_16_1" tl="cE4" linkIndex="17" dir="s" state="o"/>
    <connection from="cD4_cE4" to="cE4_cE5" fromLane="1" toLane="1" via=":cE4_18_0" tl="cE4" linkIndex="18" dir="l" state="o"/>
    <connection from="cD4_cE4" to="cE4_cD4" fromLane="1" toLane="1" via=":cE4_19_0" tl="cE4" linkIndex="19" dir="t" state="o"/>
    <connection from="cD5_cC5" to="cC5_rN2" fromLane="0" toLane="0" via=":cC5_5_0" tl="cC5" linkIndex="5" dir="r" state="o"/>
    <connection from="cD5_cC5" to="cC5_cB5" fromLane="0" toLane="0" via=":cC5_6_0" tl="cC5" linkIndex="6" dir="s" state="o"/>
    <connection from="cD5_cC5" to="cC5_cB5" fromLane="1" toLane="1" via=":cC5_6_1" tl="cC5" linkIndex="7" dir="s" state="o"/>
    <connection from="cD5_cC5" to="cC5_cC4" fromLane="1" toLane="1" via=":cC5_8_0" tl="cC5" linkIndex="8" dir="l" state="o"/>
    <connection from="cD5_cC5" to="cC5_cD5" fromLane="1" toLane="1" via=":cC5_9_0" tl="cC5" linkIndex="9" dir="t" state="o"/>
    <connection from="cD5_cD4" to="cD4_cC4" fromLane="0" toLane="0" via=":cD4_0_0" tl="cD4" linkIndex="0" dir="r" state="O"/>
    <connection from="cD5_cD4" to="cD4_cD3" fromLane="0" toLane="0" via=":cD4_1_0" tl="cD4" linkIndex="1" dir="s" state="O"/>
    <connection from="cD5_cD4" to="cD4_cD3" fromLane="1" toLane="1" via=":cD4_1_1" tl="cD4" linkIndex="2" dir="s" state="O"/>
    <connection from="cD5_cD4" to="cD4_cE4" fromLane="1" toLane="1" via=":cD4_3_0" tl="cD4" linkIndex="3" dir="l" state="o"/>
    <connection from="cD5_cD4" to="cD4_cD5" fromLane="1" toLane="1" via=":cD4_4_0" tl="cD4" linkIndex="4" dir="t" state="o"/>
    <connection from="cD5_cE5" to="cE5_cE4" fromLane="0" toLane="0" via=":cE5_15_0" tl="cE5" linkIndex="15" dir="r" state="o"/>
    <connection from="cD5_cE5" to="cE5_cF5" fromLane="0" toLane="0" via=":cE5_16_0" tl="cE5" linkIndex="16" dir="s" state="o"/>
    <connection from="cD5_cE5" to="cE5_cF5" fromLane="1" toLane="1" via=":cE5_16_1" tl="cE5" linkIndex="17" dir="s" state="o"/>
    <connection from="cD5_cE5" to="cE5_rN4" fromLane="1" toLane="1" via=":cE5_18_0" tl="cE5" linkIndex="18" dir="l" state="o"/>
    <connection from="cD5_cE5" to="cE5_cD5" fromLane="1" toLane="1" via=":cE5_19_0" tl="cE5" linkIndex="19" dir="t" state="o"/>
    <connection from="cD5_rN3" to="rN3_rN4" fromLane="0" toLane="0" via=":rN3_10_0" tl="rN3" linkIndex="10" dir="r" state="O"/>
    <connection from="cD5_rN3" to="rN3_h3m" fromLane="0" toLane="0" via=":rN3_11_0" tl="rN3" linkIndex="11" dir="s" state="O"/>
    <connection from="cD5_rN3" to="rN3_h3m" fromLane="1" toLane="1" via=":rN3_11_1" tl="rN3" linkIndex="12" dir="s" state="O"/>
    <connection from="cD5_rN3" to="rN3_rN2" fromLane="1" toLane="1" via=":rN3_13_0" tl="rN3" linkIndex="13" dir="l" state="o"/>
    <connection from="cD5_rN3" to="rN3_cD5" fromLane="1" toLane="1" via=":rN3_14_0" tl="rN3" linkIndex="14" dir="t" state="o"/>
    <connection from="cE0_cD0" to="cD0_cD1" fromLane="0" toLane="0" via=":cD0_5_0" tl="cD0" linkIndex="5" dir="r" state="o"/>
    <connection from="cE0_cD0" to="cD0_cC0" fromLane="0" toLane="0" via=":cD0_6_0" tl="cD0" linkIndex="6" dir="s" state="o"/>
    <connection from="cE0_cD0" to="cD0_cC0" fromLane="1" toLane="1" via=":cD0_6_1" tl="cD0" linkIndex="7" dir="s" state="o"/>
    <connection from="cE0_cD0" to="cD0_rS3" fromLane="1" toLane="1" via=":cD0_8_0" tl="cD0" linkIndex="8" dir="l" state="o"/>
    <connection from="cE0_cD0" to="cD0_cE0" fromLane="1" toLane="1" via=":cD0_9_0" tl="cD0" linkIndex="9" dir="t" state="o"/>
    <connection from="cE0_cE1" to="cE1_cF1" fromLane="0" toLane="0" via=":cE1_10_0" tl="cE1" linkIndex="10" dir="r" state="O"/>
    <connection from="cE0_cE1" to="cE1_cE2" fromLane="0" toLane="0" via=":cE1_11_0" tl="cE1" linkIndex="11" dir="s" state="O"/>
    <connection from="cE0_cE1" to="cE1_cE2" fromLane="1" toLane="1" via=":cE1_11_1" tl="cE1" linkIndex="12" dir="s" state="O"/>
    <connection from="cE0_cE1" to="cE1_cD1" fromLane="1" toLane="1" via=":cE1_13_0" tl="cE1" linkIndex="13" dir="l" state="o"/>
    <connection from="cE0_cE1" to="cE1_cE0" fromLane="1" toLane="1" via=":cE1_14_0" tl="cE1" linkIndex="14" dir="t" state="o"/>
    <connection from="cE0_cF0" to="cF0_cF1" fromLane="0" toLane="0" via=":cF0_2_0" dir="l" state="M"/>
    <connection from="cE0_cF0" to="cF0_cF1" fromLane="1" toLane="1" via=":cF0_2_1" dir="l" state="M"/>
    <connection from="cE0_rS4" to="rS4_rS3" fromLane="0" toLane="0" via=":rS4_0_0" tl="rS4" linkIndex="0" dir="r" state="o"/>
    <connection from="cE0_rS4" to="rS4_rS3" fromLane="1" toLane="1" via=":rS4_0_1" tl="rS4" linkIndex="1" dir="r" state="o"/>
    <connection from="cE0_rS4" to="rS4_rSE" fromLane="1" toLane="1" via=":rS4_2_0" tl="rS4" linkIndex="2" dir="l" state="o"/>
    <connection from="cE0_rS4" to="rS4_cE0" fromLane="1" toLane="1" via=":rS4_3_0" tl="rS4" linkIndex="3" dir="t" state="o"/>
    <connection from="cE1_cD1" to="cD1_cD2" fromLane="0" toLane="0" via=":cD1_5_0" tl="cD1" linkIndex="5" dir="r" state="o"/>
    <connection from="cE1_cD1" to="cD1_cC1" fromLane="0" toLane="0" via=":cD1_6_0" tl="cD1" linkIndex="6" dir="s" state="o"/>
    <connection from="cE1_cD1" to="cD1_cC1" fromLane="1" toLane="1" via=":cD1_6_1" tl="cD1" linkIndex="7" dir="s" state="o"/>
    <connection from="cE1_cD1" to="cD1_cD0" fromLane="1" toLane="1" via=":cD1_8_0" tl="cD1" linkIndex="8" dir="l" state="o"/>
    <connection from="cE1_cD1" to="cD1_cE1" fromLane="1" toLane="1" via=":cD1_9_0" tl="cD1" linkIndex="9" dir="t" state="o"/>
    <connection from="cE1_cE0" to="cE0_cD0" fromLane="0" toLane="0" via=":cE0_0_0" tl="cE0" linkIndex="0" dir="r" state="O"/>
    <connection from="cE1_cE0" to="cE0_rS4" fromLane="0" toLane="0" via=":cE0_1_0" tl="cE0" linkIndex="1" dir="s" state="O"/>
    <connection from="cE1_cE0" to="cE0_rS4" fromLane="1" toLane="1" via=":cE0_1_1" tl="cE0" linkIndex="2" dir="s" state="O"/>
    <connection from="cE1_cE0" to="cE0_cF0" fromLane="1" toLane="1" via=":cE0_3_0" tl="cE0" linkIndex="3" dir="l" state="o"/>
    <connection from="cE1_cE0" to="cE0_cE1" fromLane="1" toLane="1" via=":cE0_4_0" tl="cE0" linkIndex="4" dir="t" state="o"/>
    <connection from="cE1_cE2" to="cE2_cF2" fromLane="0" toLane="0" via=":cE2_10_0" tl="cE2" linkIndex="10" dir="r" state="O"/>
    <connection from="cE1_cE2" to="cE2_cE3" fromLane="0" toLane="0" via=":cE2_11_0" tl="cE2" linkIndex="11" dir="s" state="O"/>
    <connection from="cE1_cE2" to="cE2_cE3" fromLane="1" toLane="1" via=":cE2_11_1" tl="cE2" linkIndex="12" dir="s" state="O"/>
    <connection from="cE1_cE2" to="cE2_cD2" fromLane="1" toLane="1" via=":cE2_13_0" tl="cE2" linkIndex="13" dir="l" state="o"/>
    <connection from="cE1_cE2" to="cE2_cE1" fromLane="1" toLane="1" via=":cE2_14_0" tl="cE2" linkIndex="14" dir="t" state="o"/>
    <connection from="cE1_cF1" to="cF1_cF0" fromLane="0" toLane="0" via=":cF1_15_0" tl="cF1" linkIndex="15" dir="r" state="o"/>
    <connection from="cE1_cF1" to="cF1_rE1" fromLane="0" toLane="0" via=":cF1_16_0" tl="cF1" linkIndex="16" dir="s" state="o"/>
    <connection from="cE1_cF1" to="cF1_rE1" fromLane="1" toLane="1" via=":cF1_16_1" tl="cF1" linkIndex="17" dir="s" state="o"/>
    <connection from="cE1_cF1" to="cF1_cF2" fromLane="1" toLane="1" via=":cF1_18_0" tl="cF1" linkIndex="18" dir="l" state="o"/>
    <connection from="cE1_cF1" to="cF1_cE1" fromLane="1" toLane="1" via=":cF1_19_0" tl="cF1" linkIndex="19" dir="t" state="o"/>
    <connection from="cE2_cD2" to="cD2_cD3" fromLane="0" toLane="0" via=":cD2_5_0" tl="cD2" linkIndex="5" dir="r" state="o"/>
    <connection from="cE2_cD2" to="cD2_cC2" fromLane="0" toLane="0" via=":cD2_6_0" tl="cD2" linkIndex="6" dir="s" state="o"/>
    <connection from="cE2_cD2" to="cD2_cC2" fromLane="1" toLane="1" via=":cD2_6_1" tl="cD2" linkIndex="7" dir="s" state="o"/>
    <connection from="cE2_cD2" to="cD2_cD1" fromLane="1" toLane="1" via=":cD2_8_0" tl="cD2" linkIndex="8" dir="l" state="o"/>
    <connection from="cE2_cD2" to="cD2_cE2" fromLane="1" toLane="1" via=":cD2_9_0" tl="cD2" linkIndex="9" dir="t" state="o"/>
    <connection from="cE2_cE1" to="cE1_cD1" fromLane="0" toLane="0" via=":cE1_0_0" tl="cE1" linkIndex="0" dir="r" state="O"/>
    <connection from="cE2_cE1" to="cE1_cE0" fromLane="0" toLane="0" via=":cE1_1_0" tl="cE1" linkIndex="1" dir="s" state="O"/>
    <connection from="cE2_cE1" to="cE1_cE0" fromLane="1" toLane="1" via=":cE1_1_1" tl="cE1" linkIndex="2" dir="s" state="O"/>
    <connection from="cE2_cE1" to="cE1_cF1" fromLane="1" toLane="1" via=":cE1_3_0" tl="cE1" linkIndex="3" dir="l" state="o"/>
    <connection from="cE2_cE1" to="cE1_cE2" fromLane="1" toLane="1" via=":cE1_4_0" tl="cE1" linkIndex="4" dir="t" state="o"/>
    <connection from="cE2_cE3" to="cE3_cF3" fromLane="0" toLane="0" via=":cE3_10_0" tl="cE3" linkIndex="10" dir="r" state="O"/>
    <connection from="cE2_cE3" to="cE3_cE4" fromLane="0" toLane="0" via=":cE3_11_0" tl="cE3" linkIndex="11" dir="s" state="O"/>
    <connection from="cE2_cE3" to="cE3_cE4" fromLane="1" toLane="1" via=":cE3_11_1" tl="cE3" linkIndex="12" dir="s" state="O"/>
    <connection from="cE2_cE3" to="cE3_cD3" fromLane="1" toLane="1" via=":cE3_13_0" tl="cE3" linkIndex="13" dir="l" state="o"/>
    <connection from="cE2_cE3" to="cE3_cE2" fromLane="1" toLane="1" via=":cE3_14_0" tl="cE3" linkIndex="14" dir="t" state="o"/>
    <connection from="cE2_cF2" to="cF2_cF1" fromLane="0" toLane="0" via=":cF2_15_0" tl="cF2" linkIndex="15" dir="r" state="o"/>
    <connection from="cE2_cF2" to="cF2_rE2" fromLane="0" toLane="0" via=":cF2_16_0" tl="cF2" linkIndex="16" dir="s" state="o"/>
    <connection from="cE2_cF2" to="cF2_rE2" fromLane="1" toLane="1" via=":cF2_16_1" tl="cF2" linkIndex="17" dir="s" state="o"/>
    <connection from="cE2_cF2" to="cF2_cF3" fromLane="1" toLane="1" via=":cF2_18_0" tl="cF2" linkIndex="18" dir="l" state="o"/>
    <connection from="cE2_cF2" to="cF2_cE2" fromLane="1" toLane="1" via=":cF2_19_0" tl="cF2" linkIndex="19" dir="t" state="o"/>
    <connection from="cE3_cD3" to="cD3_cD4" fromLane="0" toLane="0" via=":cD3_5_0" tl="cD3" linkIndex="5" dir="r" state="o"/>
    <connection from="cE3_cD3" to="cD3_cC3" fromLane="0" toLane="0" via=":cD3_6_0" tl="cD3" linkIndex="6" dir="s" state="o"/>
    <connection from="cE3_cD3" to="cD3_cC3" fromLane="1" toLane="1" via=":cD3_6_1" tl="cD3" linkIndex="7" dir="s" state="o"/>
    <connection from="cE3_cD3" to="cD3_cD2" fromLane="1" toLane="1" via=":cD3_8_0" tl="cD3" linkIndex="8" dir="l" state="o"/>
    <connection from="cE3_cD3" to="cD3_cE3" fromLane="1" toLane="1" via=":cD3_9_0" tl="cD3" linkIndex="9" dir="t" state="o"/>
    <connection from="cE3_cE2" to="cE2_cD2" fromLane="0" toLane="0" via=":cE2_0_0" tl="cE2" linkIndex="0" dir="r" state="O"/>
    <connection from="cE3_cE2" to="cE2_cE1" fromLane="0" toLane="0" via=":cE2_1_0" tl="cE2" linkIndex="1" dir="s" state="O"/>
    <connection from="cE3_cE2" to="cE2_cE1" fromLane="1" toLane="1" via=":cE2_1_1" tl="cE2" linkIndex="2" dir="s" state="O"/>
    <connection from="cE3_cE2" to="cE2_cF2" fromLane="1" toLane="1" via=":cE2_3_0" tl="cE2" linkIndex="3" dir="l" state="o"/>
    <connection from="cE3_cE2" to="cE2_cE3" fromLane="1" toLane="1" via=":cE2_4_0" tl="cE2" linkIndex="4" dir="t" state="o"/>
    <connection from="cE3_cE4" to="cE4_cF4" fromLane="0" toLane="0" via=":cE4_10_0" tl="cE4" linkIndex="10" dir="r" state="O"/>
    <connection from="cE3_cE4" to="cE4_cE5" fromLane="0" toLane="0" via=":cE4_11_0" tl="cE4" linkIndex="11" dir="s" state="O"/>
    <connection from="cE3_cE4" to="cE4_cE5" fromLane="1" toLane="1" via=":cE4_11_1" tl="cE4" linkIndex="12" dir="s" state="O"/>
    <connection from="cE3_cE4" to="cE4_cD4" fromLane="1" toLane="1" via=":cE4_13_0" tl="cE4" linkIndex="13" dir="l" state="o"/>
    <connection from="cE3_cE4" to="cE4_cE3" fromLane="1" toLane="1" via=":cE4_14_0" tl="cE4" linkIndex="14" dir="t" state="o"/>
    <connection from="cE3_cF3" to="cF3_cF2" fromLane="0" toLane="0" via=":cF3_15_0" tl="cF3" linkIndex="15" dir="r" state="o"/>
    <connection from="cE3_cF3" to="cF3_rE3" fromLane="0" toLane="0" via=":cF3_16_0" tl="cF3" linkIndex="16" dir="s" state="o"/>
    <connection from="cE3_cF3" to="cF3_rE3" fromLane="1" toLane="1" via=":cF3_16_1" tl="cF3" linkIndex="17" dir="s" state="o"/>
    <connection from="cE3_cF3" to="cF3_cF4" fromLane="1" toLane="1" via=":cF3_18_0" tl="cF3" linkIndex="18" dir="l" state="o"/>
    <connection from="cE3_cF3" to="cF3_cE3" fromLane="1" toLane="1" via=":cF3_19_0" tl="cF3" linkIndex="19" dir="t" state="o"/>
    <connection from="cE4_cD4" to="cD4_cD5" fromLane="0" toLane="0" via=":cD4_5_0" tl="cD4" linkIndex="5" dir="r" state="o"/>
    <connection from="cE4_cD4" to="cD4_cC4" fromLane="0" toLane="0" via=":cD4_6_0" tl="cD4" linkIndex="6" dir="s" state="o"/>
    <connection from="cE4_cD4" to="cD4_cC4" fromLane="1" toLane="1" via=":cD4_6_1" tl="cD4" linkIndex="7" dir="s" state="o"/>
    <connection from="cE4_cD4" to="cD4_cD3" fromLane="1" toLane="1" via=":cD4_8_0" tl="cD4" linkIndex="8" dir="l" state="o"/>
    <connection from="cE4_cD4" to="cD4_cE4" fromLane="1" toLane="1" via=":cD4_9_0" tl="cD4" linkIndex="9" dir="t" state="o"/>
    <connection from="cE4_cE3" to="cE3_cD3" fromLane="0" toLane="0" via=":cE3_0_0" tl="cE3" linkIndex="0" dir="r" state="O"/>
    <connection from="cE4_cE3" to="cE3_cE2" fromLane="0" toLane="0" via=":cE3_1_0" tl="cE3" linkIndex="1" dir="s" state="O"/>
    <connection from="cE4_cE3" to="cE3_cE2" fromLane="1" toLane="1" via=":cE3_1_1" tl="cE3" linkIndex="2" dir="s" state="O"/>
    <connection from="cE4_cE3" to="cE3_cF3" fromLane="1" toLane="1" via=":cE3_3_0" tl="cE3" linkIndex="3" dir="l" state="o"/>
    <connection from="cE4_cE3" to="cE3_cE4" fromLane="1" toLane="1" via=":cE3_4_0" tl="cE3" linkIndex="4" dir="t" state="o"/>
    <connection from="cE4_cE5" to="cE5_cF5" fromLane="0" toLane="0" via=":cE5_10_0" tl="cE5" linkIndex="10" dir="r" state="O"/>
    <connection from="cE4_cE5" to="cE5_rN4" fromLane="0" toLane="0" via=":cE5_11_0" tl="cE5" linkIndex="11" dir="s" state="O"/>
    <connection from="cE4_cE5" to="cE5_rN4" fromLane="1" toLane="1" via=":cE5_11_1" tl="cE5" linkIndex="12" dir="s" state="O"/>
    <connection from="cE4_cE5" to="cE5_cD5" fromLane="1" toLane="1" via=":cE5_13_0" tl="cE5" linkIndex="13" dir="l" state="o"/>
    <connection from="cE4_cE5" to="cE5_cE4" fromLane="1" toLane="1" via=":cE5_14_0" tl="cE5" linkIndex="14" dir="t" state="o"/>
    <connection from="cE4_cF4" to="cF4_cF3" fromLane="0" toLane="0" via=":cF4_15_0" tl="cF4" linkIndex="15" dir="r" state="o"/>
    <connection from="cE4_cF4" to="cF4_rE4" fromLane="0" toLane="0" via=":cF4_16_0" tl="cF4" linkIndex="16" dir="s" state="o"/>
    <connection from="cE4_cF4" to="cF4_rE4" fromLane="1" toLane="1" via=":cF4_16_1" tl="cF4" linkIndex="17" dir="s" state="o"/>
    <connection from="cE4_cF4" to="cF4_cF5" fromLane="1" toLane="1" via=":cF4_18_0" tl="cF4" linkIndex="18" dir="l" state="o"/>
    <connection from="cE4_cF4" to="cF4_cE4" fromLane="1" toLane="1" via=":cF4_19_0" tl="cF4" linkIndex="19" dir="t" state="o"/>
    <connection from="cE5_cD5" to="cD5_rN3" fromLane="0" toLane="0" via=":cD5_5_0" tl="cD5" linkIndex="5" dir="r" state="o"/>
    <connection from="cE5_cD5" to="cD5_cC5" fromLane="0" toLane="0" via=":cD5_6_0" tl="cD5" linkIndex="6" dir="s" state="o"/>
    <connection from="cE5_cD5" to="cD5_cC5" fromLane="1" toLane="1" via=":cD5_6_1" tl="cD5" linkIndex="7" dir="s" state="o"/>
    <connection from="cE5_cD5" to="cD5_cD4" fromLane="1" toLane="1" via=":cD5_8_0" tl="cD5" linkIndex="8" dir="l" state="o"/>
    <connection from="cE5_cD5" to="cD5_cE5" fromLane="1" toLane="1" via=":cD5_9_0" tl="cD5" linkIndex="9" dir="t" state="o"/>
    <connection from="cE5_cE4" to="cE4_cD4" fromLane="0" toLane="0" via=":cE4_0_0" tl="cE4" linkIndex="0" dir="r" state="O"/>
    <connection from="cE5_cE4" to="cE4_cE3" fromLane="0" toLane="0" via=":cE4_1_0" tl="cE4" linkIndex="1" dir="s" state="O"/>
    <connection from="cE5_cE4" to="cE4_cE3" fromLane="1" toLane="1" via=":cE4_1_1" tl="cE4" linkIndex="2" dir="s" state="O"/>
    <connection from="cE5_cE4" to="cE4_cF4" fromLane="1" toLane="1" via=":cE4_3_0" tl="cE4" linkIndex="3" dir="l" state="o"/>
    <connection from="cE5_cE4" to="cE4_cE5" fromLane="1" toLane="1" via=":cE4_4_0" tl="cE4" linkIndex="4" dir="t" state="o"/>
    <connection from="cE5_cF5" to="cF5_cF4" fromLane="0" toLane="0" via=":cF5_2_0" dir="r" state="M"/>
    <connection from="cE5_cF5" to="cF5_cF4" fromLane="1" toLane="1" via=":cF5_2_1" dir="r" state="M"/>
    <connection from="cE5_rN4" to="rN4_rNE" fromLane="0" toLane="0" via=":rN4_4_0" tl="rN4" linkIndex="4" dir="r" state="o"/>
    <connection from="cE5_rN4" to="rN4_rNE" fromLane="1" toLane="1" via=":rN4_4_1" tl="rN4" linkIndex="5" dir="r" state="o"/>
    <connection from="cE5_rN4" to="rN4_rN3" fromLane="1" toLane="1" via=":rN4_6_0" tl="rN4" linkIndex="6" dir="l" state="o"/>
    <connection from="cE5_rN4" to="rN4_cE5" fromLane="1" toLane="1" via=":rN4_7_0" tl="rN4" linkIndex="7" dir="t" state="o"/>
    <connection from="cF0_cE0" to="cE0_cE1" fromLane="0" toLane="0" via=":cE0_5_0" tl="cE0" linkIndex="5" dir="r" state="o"/>
    <connection from="cF0_cE0" to="cE0_cD0" fromLane="0" toLane="0" via=":cE0_6_0" tl="cE0" linkIndex="6" dir="s" state="o"/>
    <connection from="cF0_cE0" to="cE0_cD0" fromLane="1" toLane="1" via=":cE0_6_1" tl="cE0" linkIndex="7" dir="s" state="o"/>
    <connection from="cF0_cE0" to="cE0_rS4" fromLane="1" toLane="1" via=":cE0_8_0" tl="cE0" linkIndex="8" dir="l" state="o"/>
    <connection from="cF0_cE0" to="cE0_cF0" fromLane="1" toLane="1" via=":cE0_9_0" tl="cE0" linkIndex="9" dir="t" state="o"/>
    <connection from="cF0_cF1" to="cF1_rE1" fromLane="0" toLane="0" via=":cF1_10_0" tl="cF1" linkIndex="10" dir="r" state="O"/>
    <connection from="cF0_cF1" to="cF1_cF2" fromLane="0" toLane="0" via=":cF1_11_0" tl="cF1" linkIndex="11" dir="s" state="O"/>
    <connection from="cF0_cF1" to="cF1_cF2" fromLane="1" toLane="1" via=":cF1_11_1" tl="cF1" linkIndex="12" dir="s" state="O"/>
    <connection from="cF0_cF1" to="cF1_cE1" fromLane="1" toLane="1" via=":cF1_13_0" tl="cF1" linkIndex="13" dir="l" state="o"/>
    <connection from="cF0_cF1" to="cF1_cF0" fromLane="1" toLane="1" via=":cF1_14_0" tl="cF1" linkIndex="14" dir="t" state="o"/>
    <connection from="cF1_cE1" to="cE1_cE2" fromLane="0" toLane="0" via=":cE1_5_0" tl="cE1" linkIndex="5" dir="r" state="o"/>
    <connection from="cF1_cE1" to="cE1_cD1" fromLane="0" toLane="0" via=":cE1_6_0" tl="cE1" linkIndex="6" dir="s" state="o"/>
    <connection from="cF1_cE1" to="cE1_cD1" fromLane="1" toLane="1" via=":cE1_6_1" tl="cE1" linkIndex="7" dir="s" state="o"/>
    <connection from="cF1_cE1" to="cE1_cE0" fromLane="1" toLane="1" via=":cE1_8_0" tl="cE1" linkIndex="8" dir="l" state="o"/>
    <connection from="cF1_cE1" to="cE1_cF1" fromLane="1" toLane="1" via=":cE1_9_0" tl="cE1" linkIndex="9" dir="t" state="o"/>
    <connection from="cF1_cF0" to="cF0_cE0" fromLane="0" toLane="0" via=":cF0_0_0" dir="r" state="M"/>
    <connection from="cF1_cF0" to="cF0_cE0" fromLane="1" toLane="1" via=":cF0_0_1" dir="r" state="M"/>
    <connection from="cF1_cF2" to="cF2_rE2" fromLane="0" toLane="0" via=":cF2_10_0" tl="cF2" linkIndex="10" dir="r" state="O"/>
    <connection from="cF1_cF2" to="cF2_cF3" fromLane="0" toLane="0" via=":cF2_11_0" tl="cF2" linkIndex="11" dir="s" state="O"/>
    <connection from="cF1_cF2" to="cF2_cF3" fromLane="1" toLane="1" via=":cF2_11_1" tl="cF2" linkIndex="12" dir="s" state="O"/>
    <connection from="cF1_cF2" to="cF2_cE2" fromLane="1" toLane="1" via=":cF2_13_0" tl="cF2" linkIndex="13" dir="l" state="o"/>
    <connection from="cF1_cF2" to="cF2_cF1" fromLane="1" toLane="1" via=":cF2_14_0" tl="cF2" linkIndex="14" dir="t" state="o"/>
    <connection from="cF1_rE1" to="rE1_rSE" fromLane="0" toLane="0" via=":rE1_8_0" tl="rE1" linkIndex="8" dir="r" state="o"/>
    <connection from="cF1_rE1" to="rE1_rSE" fromLane="1" toLane="1" via=":rE1_8_1" tl="rE1" linkIndex="9" dir="r" state="o"/>
    <connection from="cF1_rE1" to="rE1_rE2" fromLane="1" toLane="1" via=":rE1_10_0" tl="rE1" linkIndex="10" dir="l" state="o"/>
    <connection from="cF1_rE1" to="rE1_cF1" fromLane="1" toLane="1" via=":rE1_11_0" tl="rE1" linkIndex="11" dir="t" state="o"/>
    <connection from="cF2_cE2" to="cE2_cE3" fromLane="0" toLane="0" via=":cE2_5_0" tl="cE2" linkIndex="5" dir="r" state="o"/>
    <connection from="cF2_cE2" to="cE2_cD2" fromLane="0" toLane="0" via=":cE2_6_0" tl="cE2" linkIndex="6" dir="s" state="o"/>
    <connection from="cF2_cE2" to="cE2_cD2" fromLane="1" toLane="1" via=":cE2_6_1" tl="cE2" linkIndex="7" dir="s" state="o"/>
    <connection from="cF2_cE2" to="cE2_cE1" fromLane="1" toLane="1" via=":cE2_8_0" tl="cE2" linkIndex="8" dir="l" state="o"/>
    <connection from="cF2_cE2" to="cE2_cF2" fromLane="1" toLane="1" via=":cE2_9_0" tl="cE2" linkIndex="9" dir="t" state="o"/>
    <connection from="cF2_cF1" to="cF1_cE1" fromLane="0" toLane="0" via=":cF1_0_0" tl="cF1" linkIndex="0" dir="r" state="O"/>
    <connection from="cF2_cF1" to="cF1_cF0" fromLane="0" toLane="0" via=":cF1_1_0" tl="cF1" linkIndex="1" dir="s" state="O"/>
    <connection from="cF2_cF1" to="cF1_cF0" fromLane="1" toLane="1" via=":cF1_1_1" tl="cF1" linkIndex="2" dir="s" state="O"/>
    <connection from="cF2_cF1" to="cF1_rE1" fromLane="1" toLane="1" via=":cF1_3_0" tl="cF1" linkIndex="3" dir="l" state="o"/>
    <connection from="cF2_cF1" to="cF1_cF2" fromLane="1" toLane="1" via=":cF1_4_0" tl="cF1" linkIndex="4" dir="t" state="o"/>
    <connection from="cF2_cF3" to="cF3_rE3" fromLane="0" toLane="0" via=":cF3_10_0" tl="cF3" linkIndex="10" dir="r" state="O"/>
    <connection from="cF2_cF3" to="cF3_cF4" fromLane="0" toLane="0" via=":cF3_11_0" tl="cF3" linkIndex="11" dir="s" state="O"/>
    <connection from="cF2_cF3" to="cF3_cF4" fromLane="1" toLane="1" via=":cF3_11_1" tl="cF3" linkIndex="12" dir="s" state="O"/>
    <connection from="cF2_cF3" to="cF3_cE3" fromLane="1" toLane="1" via=":cF3_13_0" tl="cF3" linkIndex="13" dir="l" state="o"/>
    <connection from="cF2_cF3" to="cF3_cF2" fromLane="1" toLane="1" via=":cF3_14_0" tl="cF3" linkIndex="14" dir="t" state="o"/>
    <connection from="cF2_rE2" to="rE2_rE1" fromLane="0" toLane="0" via=":rE2_8_0" tl="rE2" linkIndex="8" dir="r" state="o"/>
    <connection from="cF2_rE2" to="rE2_rE1" fromLane="1" toLane="1" via=":rE2_8_1" tl="rE2" linkIndex="9" dir="r" state="o"/>
    <connection from="cF2_rE2" to="rE2_rE3" fromLane="1" toLane="1" via=":rE2_10_0" tl="rE2" linkIndex="10" dir="l" state="o"/>
    <connection from="cF2_rE2" to="rE2_cF2" fromLane="1" toLane="1" via=":rE2_11_0" tl="rE2" linkIndex="11" dir="t" state="o"/>
    <connection from="cF3_cE3" to="cE3_cE4" fromLane="0" toLane="0" via=":cE3_5_0" tl="cE3" linkIndex="5" dir="r" state="o"/>
    <connection from="cF3_cE3" to="cE3_cD3" fromLane="0" toLane="0" via=":cE3_6_0" tl="cE3" linkIndex="6" dir="s" state="o"/>
    <connection from="cF3_cE3" to="cE3_cD3" fromLane="1" toLane="1" via=":cE3_6_1" tl="cE3" linkIndex="7" dir="s" state="o"/>
    <connection from="cF3_cE3" to="cE3_cE2" fromLane="1" toLane="1" via=":cE3_8_0" tl="cE3" linkIndex="8" dir="l" state="o"/>
    <connection from="cF3_cE3" to="cE3_cF3" fromLane="1" toLane="1" via=":cE3_9_0" tl="cE3" linkIndex="9" dir="t" state="o"/>
    <connection from="cF3_cF2" to="cF2_cE2" fromLane="0" toLane="0" via=":cF2_0_0" tl="cF2" linkIndex="0" dir="r" state="O"/>
    <connection from="cF3_cF2" to="cF2_cF1" fromLane="0" toLane="0" via=":cF2_1_0" tl="cF2" linkIndex="1" dir="s" state="O"/>
    <connection from="cF3_cF2" to="cF2_cF1" fromLane="1" toLane="1" via=":cF2_1_1" tl="cF2" linkIndex="2" dir="s" state="O"/>
    <connection from="cF3_cF2" to="cF2_rE2" fromLane="1" toLane="1" via=":cF2_3_0" tl="cF2" linkIndex="3" dir="l" state="o"/>
    <connection from="cF3_cF2" to="cF2_cF3" fromLane="1" toLane="1" via=":cF2_4_0" tl="cF2" linkIndex="4" dir="t" state="o"/>
    <connection from="cF3_cF4" to="cF4_rE4" fromLane="0" toLane="0" via=":cF4_10_0" tl="cF4" linkIndex="10" dir="r" state="O"/>
    <connection from="cF3_cF4" to="cF4_cF5" fromLane="0" toLane="0" via=":cF4_11_0" tl="cF4" linkIndex="11" dir="s" state="O"/>
    <connection from="cF3_cF4" to="cF4_cF5" fromLane="1" toLane="1" via=":cF4_11_1" tl="cF4" linkIndex="12" dir="s" state="O"/>
    <connection from="cF3_cF4" to="cF4_cE4" fromLane="1" toLane="1" via=":cF4_13_0" tl="cF4" linkIndex="13" dir="l" state="o"/>
    <connection from="cF3_cF4" to="cF4_cF3" fromLane="1" toLane="1" via=":cF4_14_0" tl="cF4" linkIndex="14" dir="t" state="o"/>
    <connection from="cF3_rE3" to="rE3_rE2" fromLane="0" toLane="0" via=":rE3_15_0" tl="rE3" linkIndex="15" dir="r" state="O"/>
    <connection from="cF3_rE3" to="rE3_h2m" fromLane="0" toLane="0" via=":rE3_16_0" tl="rE3" linkIndex="16" dir="s" state="O"/>
    <connection from="cF3_rE3" to="rE3_h2m" fromLane="1" toLane="1" via=":rE3_16_1" tl="rE3" linkIndex="17" dir="s" state="O"/>
    <connection from="cF3_rE3" to="rE3_rE4" fromLane="1" toLane="1" via=":rE3_18_0" tl="rE3" linkIndex="18" dir="l" state="o"/>
    <connection from="cF3_rE3" to="rE3_cF3" fromLane="1" toLane="1" via=":rE3_19_0" tl="rE3" linkIndex="19" dir="t" state="o"/>
    <connection from="cF4_cE4" to="cE4_cE5" fromLane="0" toLane="0" via=":cE4_5_0" tl="cE4" linkIndex="5" dir="r" state="o"/>
    <connection from="cF4_cE4" to="cE4_cD4" fromLane="0" toLane="0" via=":cE4_6_0" tl="cE4" linkIndex="6" dir="s" state="o"/>
    <connection from="cF4_cE4" to="cE4_cD4" fromLane="1" toLane="1" via=":cE4_6_1" tl="cE4" linkIndex="7" dir="s" state="o"/>
    <connection from="cF4_cE4" to="cE4_cE3" fromLane="1" toLane="1" via=":cE4_8_0" tl="cE4" linkIndex="8" dir="l" state="o"/>
    <connection from="cF4_cE4" to="cE4_cF4" fromLane="1" toLane="1" via=":cE4_9_0" tl="cE4" linkIndex="9" dir="t" state="o"/>
    <connection from="cF4_cF3" to="cF3_cE3" fromLane="0" toLane="0" via=":cF3_0_0" tl="cF3" linkIndex="0" dir="r" state="O"/>
    <connection from="cF4_cF3" to="cF3_cF2" fromLane="0" toLane="0" via=":cF3_1_0" tl="cF3" linkIndex="1" dir="s" state="O"/>
    <connection from="cF4_cF3" to="cF3_cF2" fromLane="1" toLane="1" via=":cF3_1_1" tl="cF3" linkIndex="2" dir="s" state="O"/>
    <connection from="cF4_cF3" to="cF3_rE3" fromLane="1" toLane="1" via=":cF3_3_0" tl="cF3" linkIndex="3" dir="l" state="o"/>
    <connection from="cF4_cF3" to="cF3_cF4" fromLane="1" toLane="1" via=":cF3_4_0" tl="cF3" linkIndex="4" dir="t" state="o"/>
    <connection from="cF4_cF5" to="cF5_cE5" fromLane="0" toLane="0" via=":cF5_0_0" dir="l" state="M"/>
    <connection from="cF4_cF5" to="cF5_cE5" fromLane="1" toLane="1" via=":cF5_0_1" dir="l" state="M"/>
    <connection from="cF4_rE4" to="rE4_rE3" fromLane="0" toLane="0" via=":rE4_8_0" tl="rE4" linkIndex="8" dir="r" state="o"/>
    <connection from="cF4_rE4" to="rE4_rE3" fromLane="1" toLane="1" via=":rE4_8_1" tl="rE4" linkIndex="9" dir="r" state="o"/>
    <connection from="cF4_rE4" to="rE4_rNE" fromLane="1" toLane="1" via=":rE4_10_0" tl="rE4" linkIndex="10" dir="l" state="o"/>
    <connection from="cF4_rE4" to="rE4_cF4" fromLane="1" toLane="1" via=":rE4_11_0" tl="rE4" linkIndex="11" dir="t" state="o"/>
    <connection from="cF5_cE5" to="cE5_rN4" fromLane="0" toLane="0" via=":cE5_5_0" tl="cE5" linkIndex="5" dir="r" state="o"/>
    <connection from="cF5_cE5" to="cE5_cD5" fromLane="0" toLane="0" via=":cE5_6_0" tl="cE5" linkIndex="6" dir="s" state="o"/>
    <connection from="cF5_cE5" to="cE5_cD5" fromLane="1" toLane="1" via=":cE5_6_1" tl="cE5" linkIndex="7" dir="s" state="o"/>
    <connection from="cF5_cE5" to="cE5_cE4" fromLane="1" toLane="1" via=":cE5_8_0" tl="cE5" linkIndex="8" dir="l" state="o"/>
    <connection from="cF5_cE5" to="cE5_cF5" fromLane="1" toLane="1" via=":cE5_9_0" tl="cE5" linkIndex="9" dir="t" state="o"/>
    <connection from="cF5_cF4" to="cF4_cE4" fromLane="0" toLane="0" via=":cF4_0_0" tl="cF4" linkIndex="0" dir="r" state="O"/>
    <connection from="cF5_cF4" to="cF4_cF3" fromLane="0" toLane="0" via=":cF4_1_0" tl="cF4" linkIndex="1" dir="s" state="O"/>
    <connection from="cF5_cF4" to="cF4_cF3" fromLane="1" toLane="1" via=":cF4_1_1" tl="cF4" linkIndex="2" dir="s" state="O"/>
    <connection from="cF5_cF4" to="cF4_rE4" fromLane="1" toLane="1" via=":cF4_3_0" tl="cF4" linkIndex="3" dir="l" state="o"/>
    <connection from="cF5_cF4" to="cF4_cF5" fromLane="1" toLane="1" via=":cF4_4_0" tl="cF4" linkIndex="4" dir="t" state="o"/>
    <connection from="h1f_h1fa" to="h1fa_h1fe" fromLane="0" toLane="0" via=":h1fa_0_0" dir="s" state="M"/>
    <connection from="h1f_h1fa" to="h1fa_h1fb" fromLane="0" toLane="0" via=":h1fa_1_0" dir="l" state="m"/>
    <connection from="h1f_h1fa" to="h1fa_h1f" fromLane="0" toLane="0" via=":h1fa_2_0" dir="t" state="m"/>
    <connection from="h1f_s1o" to="s1o_s1ol0a" fromLane="0" toLane="0" via=":s1o_5_0" dir="r" state="M"/>
    <connection from="h1f_s1o" to="s1o_s1i" fromLane="0" toLane="0" via=":s1o_6_0" dir="s" state="M"/>
    <connection from="h1f_s1o" to="s1o_s1i" fromLane="1" toLane="1" via=":s1o_6_1" dir="s" state="M"/>
    <connection from="h1f_s1o" to="s1o_s1ol1a" fromLane="1" toLane="0" via=":s1o_8_0" dir="l" state="m"/>
    <connection from="h1f_s1o" to="s1o_h1f" fromLane="1" toLane="1" via=":s1o_9_0" dir="t" state="m"/>
    <connection from="h1fa_h1f" to="h1f_s1o" fromLane="0" toLane="0" via=":h1f_1_0" dir="s" state="M"/>
    <connection from="h1fa_h1f" to="h1f_s1o" fromLane="0" toLane="1" via=":h1f_1_1" dir="s" state="M"/>
    <connection from="h1fa_h1fb" to="h1fb_h1fc" fromLane="0" toLane="0" via=":h1fb_0_0" dir="r" state="M"/>
    <connection from="h1fa_h1fe" to="h1fe_h1fc" fromLane="0" toLane="0" via=":h1fe_0_0" dir="l" state="M"/>
    <connection from="h1fb_h1fa" to="h1fa_h1f" fromLane="0" toLane="0" via=":h1fa_3_0" dir="r" state="m"/>
    <connection from="h1fb_h1fa" to="h1fa_h1fe" fromLane="0" toLane="0" via=":h1fa_4_0" dir="l" state="m"/>
    <connection from="h1fb_h1fa" to="h1fa_h1fb" fromLane="0" toLane="0" via=":h1fa_5_0" dir="t" state="m"/>
    <connection from="h1fb_h1fc" to="h1fc_h1fe" fromLane="0" toLane="0" via=":h1fc_1_0" dir="r" state="M"/>
    <connection from="h1fc_h1fb" to="h1fb_h1fa" fromLane="0" toLane="0" via=":h1fb_1_0" dir="l" state="M"/>
    <connection from="h1fc_h1fe" to="h1fe_h1fa" fromLane="0" toLane="0" via=":h1fe_1_0" dir="r" state="M"/>
    <connection from="h1fe_h1fa" to="h1fa_h1fb" fromLane="0" toLane="0" via=":h1fa_6_0" dir="r" state="M"/>
    <connection from="h1fe_h1fa" to="h1fa_h1f" fromLane="0" toLane="0" via=":h1fa_7_0" dir="s" state="M"/>
    <connection from="h1fe_h1fa" to="h1fa_h1fe" fromLane="0" toLane="0" via=":h1fa_8_0" dir="t" state="m"/>
    <connection from="h1fe_h1fc" to="h1fc_h1fb" fromLane="0" toLane="0" via=":h1fc_0_0" dir="l" state="M"/>
    <connection from="h1m_h1ma" to="h1ma_h1me" fromLane="0" toLane="0" via=":h1ma_0_0" dir="s" state="M"/>
    <connection from="h1m_h1ma" to="h1ma_h1mb" fromLane="0" toLane="0" via=":h1ma_1_0" dir="l" state="m"/>
    <connection from="h1m_h1ma" to="h1ma_h1m" fromLane="0" toLane="0" via=":h1ma_2_0" dir="t" state="m"/>
    <connection from="h1m_rW2" to="rW2_rW1" fromLane="0" toLane="0" via=":rW2_15_0" tl="rW2" linkIndex="15" dir="r" state="O"/>
    <connection from="h1m_rW2" to="rW2_cA2" fromLane="0" toLane="0" via=":rW2_16_0" tl="rW2" linkIndex="16" dir="s" state="O"/>
    <connection from="h1m_rW2" to="rW2_cA2" fromLane="1" toLane="1" via=":rW2_16_1" tl="rW2" linkIndex="17" dir="s" state="O"/>
    <connection from="h1m_rW2" to="rW2_rW3" fromLane="1" toLane="1" via=":rW2_18_0" tl="rW2" linkIndex="18" dir="l" state="o"/>
    <connection from="h1m_rW2" to="rW2_h1m" fromLane="1" toLane="1" via=":rW2_19_0" tl="rW2" linkIndex="19" dir="t" state="o"/>
    <connection from="h1m_s1i" to="s1i_s1o" fromLane="0" toLane="0" via=":s1i_0_0" dir="s" state="M"/>
    <connection from="h1m_s1i" to="s1i_s1o" fromLane="1" toLane="1" via=":s1i_0_1" dir="s" state="M"/>
    <connection from="h1m_s1i" to="s1i_h1m" fromLane="1" toLane="1" via=":s1i_2_0" dir="t" state="m"/>
    <connection from="h1ma_h1m" to="h1m_rW2" fromLane="0" toLane="0" via=":h1m_4_0" dir="r" state="m"/>
    <connection from="h1ma_h1m" to="h1m_s1i" fromLane="0" toLane="1" via=":h1m_5_0" dir="l" state="m"/>
    <connection from="h1ma_h1m" to="h1m_h1ma" fromLane="0" toLane="0" via=":h1m_6_0" dir="t" state="m"/>
    <connection from="h1ma_h1mb" to="h1mb_h1mc" fromLane="0" toLane="0" via=":h1mb_1_0" dir="r" state="M"/>
    <connection from="h1ma_h1me" to="h1me_h1mc" fromLane="0" toLane="0" via=":h1me_0_0" dir="l" state="M"/>
    <connection from="h1mb_h1ma" to="h1ma_h1m" fromLane="0" toLane="0" via=":h1ma_3_0" dir="r" state="m"/>
    <connection from="h1mb_h1ma" to="h1ma_h1me" fromLane="0" toLane="0" via=":h1ma_4_0" dir="l" state="m"/>
    <connection from="h1mb_h1ma" to="h1ma_h1mb" fromLane="0" toLane="0" via=":h1ma_5_0" dir="t" state="m"/>
    <connection from="h1mb_h1mc" to="h1mc_h1me" fromLane="0" toLane="0" via=":h1mc_0_0" dir="r" state="M"/>
    <connection from="h1mc_h1mb" to="h1mb_h1ma" fromLane="0" toLane="0" via=":h1mb_0_0" dir="l" state="M"/>
    <connection from="h1mc_h1me" to="h1me_h1ma" fromLane="0" toLane="0" via=":h1me_1_0" dir="r" state="M"/>
    <connection from="h1me_h1ma" to="h1ma_h1mb" fromLane="0" toLane="0" via=":h1ma_6_0" dir="r" state="M"/>
    <connection from="h1me_h1ma" to="h1ma_h1m" fromLane="0" toLane="0" via=":h1ma_7_0" dir="s" state="M"/>
    <connection from="h1me_h1ma" to="h1ma_h1me" fromLane="0" toLane="0" via=":h1ma_8_0" dir="t" state="m"/>
    <connection from="h1me_h1mc" to="h1mc_h1mb" fromLane="0" toLane="0" via=":h1mc_1_0" dir="l" state="M"/>
    <connection from="h2f_h2fa" to="h2fa_h2fe" fromLane="0" toLane="0" via=":h2fa_6_0" dir="s" state="M"/>
    <connection from="h2f_h2fa" to="h2fa_h2fb" fromLane="0" toLane="0" via=":h2fa_7_0" dir="l" state="m"/>
    <connection from="h2f_h2fa" to="h2fa_h2f" fromLane="0" toLane="0" via=":h2fa_8_0" dir="t" state="m"/>
    <connection from="h2f_s2o" to="s2o_s2ol0a" fromLane="0" toLane="0" via=":s2o_0_0" dir="r" state="M"/>
    <connection from="h2f_s2o" to="s2o_s2i" fromLane="0" toLane="0" via=":s2o_1_0" dir="s" state="M"/>
    <connection from="h2f_s2o" to="s2o_s2i" fromLane="1" toLane="1" via=":s2o_1_1" dir="s" state="M"/>
    <connection from="h2f_s2o" to="s2o_s2ol1a" fromLane="1" toLane="0" via=":s2o_3_0" dir="l" state="m"/>
    <connection from="h2f_s2o" to="s2o_h2f" fromLane="1" toLane="1" via=":s2o_4_0" dir="t" state="m"/>
    <connection from="h2fa_h2f" to="h2f_s2o" fromLane="0" toLane="0" via=":h2f_0_0" dir="s" state="M"/>
    <connection from="h2fa_h2f" to="h2f_s2o" fromLane="0" toLane="1" via=":h2f_0_1" dir="s" state="M"/>
    <connection from="h2fa_h2fb" to="h2fb_h2fc" fromLane="0" toLane="0" via=":h2fb_1_0" dir="r" state="M"/>
    <connection from="h2fa_h2fe" to="h2fe_h2fc" fromLane="0" toLane="0" via=":h2fe_1_0" dir="l" state="M"/>
    <connection from="h2fb_h2fa" to="h2fa_h2f" fromLane="0" toLane="0" via=":h2fa_0_0" dir="r" state="m"/>
    <connection from="h2fb_h2fa" to="h2fa_h2fe" fromLane="0" toLane="0" via=":h2fa_1_0" dir="l" state="m"/>
    <connection from="h2fb_h2fa" to="h2fa_h2fb" fromLane="0" toLane="0" via=":h2fa_2_0" dir="t" state="m"/>
    <connection from="h2fb_h2fc" to="h2fc_h2fe" fromLane="0" toLane="0" via=":h2fc_1_0" dir="r" state="M"/>
    <connection from="h2fc_h2fb" to="h2fb_h2fa" fromLane="0" toLane="0" via=":h2fb_0_0" dir="l" state="M"/>
    <connection from="h2fc_h2fe" to="h2fe_h2fa" fromLane="0" toLane="0" via=":h2fe_0_0" dir="r" state="M"/>
    <connection from="h2fe_h2fa" to="h2fa_h2fb" fromLane="0" toLane="0" via=":h2fa_3_0" dir="r" state="M"/>
    <connection from="h2fe_h2fa" to="h2fa_h2f" fromLane="0" toLane="0" via=":h2fa_4_0" dir="s" state="M"/>
    <connection from="h2fe_h2fa" to="h2fa_h2fe" fromLane="0" toLane="0" via=":h2fa_5_0" dir="t" state="m"/>
    <connection from="h2fe_h2fc" to="h2fc_h2fb" fromLane="0" toLane="0" via=":h2fc_0_0" dir="l" state="M"/>
    <connection from="h2m_h2ma" to="h2ma_h2me" fromLane="0" toLane="0" via=":h2ma_3_0" dir="s" state="M"/>
    <connection from="h2m_h2ma" to="h2ma_h2mb" fromLane="0" toLane="0" via=":h2ma_4_0" dir="l" state="m"/>
    <connection from="h2m_h2ma" to="h2ma_h2m" fromLane="0" toLane="0" via=":h2ma_5_0" dir="t" state="m"/>
    <connection from="h2m_rE3" to="rE3_rE4" fromLane="0" toLane="0" via=":rE3_5_0" tl="rE3" linkIndex="5" dir="r" state="O"/>
    <connection from="h2m_rE3" to="rE3_cF3" fromLane="0" toLane="0" via=":rE3_6_0" tl="rE3" linkIndex="6" dir="s" state="O"/>
    <connection from="h2m_rE3" to="rE3_cF3" fromLane="1" toLane="1" via=":rE3_6_1" tl="rE3" linkIndex="7" dir="s" state="O"/>
    <connection from="h2m_rE3" to="rE3_rE2" fromLane="1" toLane="1" via=":rE3_8_0" tl="rE3" linkIndex="8" dir="l" state="o"/>
    <connection from="h2m_rE3" to="rE3_h2m" fromLane="1" toLane="1" via=":rE3_9_0" tl="rE3" linkIndex="9" dir="t" state="o"/>
    <connection from="h2m_s2i" to="s2i_s2o" fromLane="0" toLane="0" via=":s2i_7_0" dir="s" state="M"/>
    <connection from="h2m_s2i" to="s2i_s2o" fromLane="1" toLane="1" via=":s2i_7_1" dir="s" state="M"/>
    <connection from="h2m_s2i" to="s2i_h2m" fromLane="1" toLane="1" via=":s2i_9_0" dir="t" state="m"/>
    <connection from="h2ma_h2m" to="h2m_rE3" fromLane="0" toLane="0" via=":h2m_0_0" dir="r" state="m"/>
    <connection from="h2ma_h2m" to="h2m_s2i" fromLane="0" toLane="1" via=":h2m_1_0" dir="l" state="m"/>
    <connection from="h2ma_h2m" to="h2m_h2ma" fromLane="0" toLane="0" via=":h2m_2_0" dir="t" state="m"/>
    <connection from="h2ma_h2mb" to="h2mb_h2mc" fromLane="0" toLane="0" via=":h2mb_1_0" dir="r" state="M"/>
    <connection from="h2ma_h2me" to="h2me_h2mc" fromLane="0" toLane="0" via=":h2me_0_0" dir="l" state="M"/>
    <connection from="h2mb_h2ma" to="h2ma_h2m" fromLane="0" toLane="0" via=":h2ma_6_0" dir="r" state="m"/>
    <connection from="h2mb_h2ma" to="h2ma_h2me" fromLane="0" toLane="0" via=":h2ma_7_0" dir="l" state="m"/>
    <connection from="h2mb_h2ma" to="h2ma_h2mb" fromLane="0" toLane="0" via=":h2ma_8_0" dir="t" state="m"/>
    <connection from="h2mb_h2mc" to="h2mc_h2me" fromLane="0" toLane="0" via=":h2mc_1_0" dir="r" state="M"/>
    <connection from="h2mc_h2mb" to="h2mb_h2ma" fromLane="0" toLane="0" via=":h2mb_0_0" dir="l" state="M"/>
    <connection from="h2mc_h2me" to="h2me_h2ma" fromLane="0" toLane="0" via=":h2me_1_0" dir="r" state="M"/>
    <connection from="h2me_h2ma" to="h2ma_h2mb" fromLane="0" toLane="0" via=":h2ma_0_0" dir="r" state="M"/>
    <connection from="h2me_h2ma" to="h2ma_h2m" fromLane="0" toLane="0" via=":h2ma_1_0" dir="s" state="M"/>
    <connection from="h2me_h2ma" to="h2ma_h2me" fromLane="0" toLane="0" via=":h2ma_2_0" dir="t" state="m"/>
    <connection from="h2me_h2mc" to="h2mc_h2mb" fromLane="0" toLane="0" via=":h2mc_0_0" dir="l" state="M"/>
    <connection from="h3f_h3fa" to="h3fa_h3fe" fromLane="0" toLane="0" via=":h3fa_3_0" dir="s" state="M"/>
    <connection from="h3f_h3fa" to="h3fa_h3fb" fromLane="0" toLane="0" via=":h3fa_4_0" dir="l" state="m"/>
    <connection from="h3f_h3fa" to="h3fa_h3f" fromLane="0" toLane="0" via=":h3fa_5_0" dir="t" state="m"/>
    <connection from="h3f_s3o" to="s3o_s3ol0a" fromLane="0" toLane="0" via=":s3o_0_0" dir="r" state="M"/>
    <connection from="h3f_s3o" to="s3o_s3i" fromLane="0" toLane="0" via=":s3o_1_0" dir="s" state="M"/>
    <connection from="h3f_s3o" to="s3o_s3i" fromLane="1" toLane="1" via=":s3o_1_1" dir="s" state="M"/>
    <connection from="h3f_s3o" to="s3o_s3ol1a" fromLane="1" toLane="0" via=":s3o_3_0" dir="l" state="m"/>
    <connection from="h3f_s3o" to="s3o_h3f" fromLane="1" toLane="1" via=":s3o_4_0" dir="t" state="m"/>
    <connection from="h3fa_h3f" to="h3f_s3o" fromLane="0" toLane="0" via=":h3f_0_0" dir="s" state="M"/>
    <connection from="h3fa_h3f" to="h3f_s3o" fromLane="0" toLane="1" via=":h3f_0_1" dir="s" state="M"/>
    <connection from="h3fa_h3fb" to="h3fb_h3fc" fromLane="0" toLane="0" via=":h3fb_1_0" dir="r" state="M"/>
    <connection from="h3fa_h3fe" to="h3fe_h3fc" fromLane="0" toLane="0" via=":h3fe_0_0" dir="l" state="M"/>
    <connection from="h3fb_h3fa" to="h3fa_h3f" fromLane="0" toLane="0" via=":h3fa_6_0" dir="r" state="m"/>
    <connection from="h3fb_h3fa" to="h3fa_h3fe" fromLane="0" toLane="0" via=":h3fa_7_0" dir="l" state="m"/>
    <connection from="h3fb_h3fa" to="h3fa_h3fb" fromLane="0" toLane="0" via=":h3fa_8_0" dir="t" state="m"/>
    <connection from="h3fb_h3fc" to="h3fc_h3fe" fromLane="0" toLane="0" via=":h3fc_1_0" dir="r" state="M"/>
    <connection from="h3fc_h3fb" to="h3fb_h3fa" fromLane="0" toLane="0" via=":h3fb_0_0" dir="l" state="M"/>
    <connection from="h3fc_h3fe" to="h3fe_h3fa" fromLane="0" toLane="0" via=":h3fe_1_0" dir="r" state="M"/>
    <connection from="h3fe_h3fa" to="h3fa_h3fb" fromLane="0" toLane="0" via=":h3fa_0_0" dir="r" state="M"/>
    <connection from="h3fe_h3fa" to="h3fa_h3f" fromLane="0" toLane="0" via=":h3fa_1_0" dir="s" state="M"/>
    <connection from="h3fe_h3fa" to="h3fa_h3fe" fromLane="0" toLane="0" via=":h3fa_2_0" dir="t" state="m"/>
    <connection from="h3fe_h3fc" to="h3fc_h3fb" fromLane="0" toLane="0" via=":h3fc_0_0" dir="l" state="M"/>
    <connection from="h3m_h3ma" to="h3ma_h3me" fromLane="0" toLane="0" via=":h3ma_0_0" dir="s" state="M"/>
    <connection from="h3m_h3ma" to="h3ma_h3mb" fromLane="0" toLane="0" via=":h3ma_1_0" dir="l" state="m"/>
    <connection from="h3m_h3ma" to="h3ma_h3m" fromLane="0" toLane="0" via=":h3ma_2_0" dir="t" state="m"/>
    <connection from="h3m_rN3" to="rN3_rN2" fromLane="0" toLane="0" via=":rN3_0_0" tl="rN3" linkIndex="0" dir="r" state="O"/>
    <connection from="h3m_rN3" to="rN3_cD5" fromLane="0" toLane="0" via=":rN3_1_0" tl="rN3" linkIndex="1" dir="s" state="O"/>
    <connection from="h3m_rN3" to="rN3_cD5" fromLane="1" toLane="1" via=":rN3_1_1" tl="rN3" linkIndex="2" dir="s" state="O"/>
    <connection from="h3m_rN3" to="rN3_rN4" fromLane="1" toLane="1" via=":rN3_3_0" tl="rN3" linkIndex="3" dir="l" state="o"/>
    <connection from="h3m_rN3" to="rN3_h3m" fromLane="1" toLane="1" via=":rN3_4_0" tl="rN3" linkIndex="4" dir="t" state="o"/>
    <connection from="h3m_s3i" to="s3i_s3o" fromLane="0" toLane="0" via=":s3i_5_0" dir="s" state="M"/>
    <connection from="h3m_s3i" to="s3i_s3o" fromLane="1" toLane="1" via=":s3i_5_1" dir="s" state="M"/>
    <connection from="h3m_s3i" to="s3i_h3m" fromLane="1" toLane="1" via=":s3i_7_0" dir="t" state="m"/>
    <connection from="h3ma_h3m" to="h3m_rN3" fromLane="0" toLane="0" via=":h3m_8_0" dir="r" state="m"/>
    <connection from="h3ma_h3m" to="h3m_s3i" fromLane="0" toLane="1" via=":h3m_9_0" dir="l" state="m"/>
    <connection from="h3ma_h3m" to="h3m_h3ma" fromLane="0" toLane="0" via=":h3m_10_0" dir="t" state="m"/>
    <connection from="h3ma_h3mb" to="h3mb_h3mc" fromLane="0" toLane="0" via=":h3mb_0_0" dir="r" state="M"/>
    <connection from="h3ma_h3me" to="h3me_h3mc" fromLane="0" toLane="0" via=":h3me_0_0" dir="l" state="M"/>
    <connection from="h3mb_h3ma" to="h3ma_h3m" fromLane="0" toLane="0" via=":h3ma_3_0" dir="r" state="m"/>
    <connection from="h3mb_h3ma" to="h3ma_h3me" fromLane="0" toLane="0" via=":h3ma_4_0" dir="l" state="m"/>
    <connection from="h3mb_h3ma" to="h3ma_h3mb" fromLane="0" toLane="0" via=":h3ma_5_0" dir="t" state="m"/>
    <connection from="h3mb_h3mc" to="h3mc_h3me" fromLane="0" toLane="0" via=":h3mc_1_0" dir="r" state="M"/>
    <connection from="h3mc_h3mb" to="h3mb_h3ma" fromLane="0" toLane="0" via=":h3mb_1_0" dir="l" state="M"/>
    <connection from="h3mc_h3me" to="h3me_h3ma" fromLane="0" toLane="0" via=":h3me_1_0" dir="r" state="M"/>
    <connection from="h3me_h3ma" to="h3ma_h3mb" fromLane="0" toLane="0" via=":h3ma_6_0" dir="r" state="M"/>
    <connection from="h3me_h3ma" to="h3ma_h3m" fromLane="0" toLane="0" via=":h3ma_7_0" dir="s" state="M"/>
    <connection from="h3me_h3ma" to="h3ma_h3me" fromLane="0" toLane="0" via=":h3ma_8_0" dir="t" state="m"/>
    <connection from="h3me_h3mc" to="h3mc_h3mb" fromLane="0" toLane="0" via=":h3mc_0_0" dir="l" state="M"/>
    <connection from="h4f_h4fa" to="h4fa_h4fe" fromLane="0" toLane="0" via=":h4fa_0_0" dir="s" state="M"/>
    <connection from="h4f_h4fa" to="h4fa_h4fb" fromLane="0" toLane="0" via=":h4fa_1_0" dir="l" state="m"/>
    <connection from="h4f_h4fa" to="h4fa_h4f" fromLane="0" toLane="0" via=":h4fa_2_0" dir="t" state="m"/>
    <connection from="h4f_s4o" to="s4o_s4ol0a" fromLane="0" toLane="0" via=":s4o_5_0" dir="r" state="M"/>
    <connection from="h4f_s4o" to="s4o_s4i" fromLane="0" toLane="0" via=":s4o_6_0" dir="s" state="M"/>
    <connection from="h4f_s4o" to="s4o_s4i" fromLane="1" toLane="1" via=":s4o_6_1" dir="s" state="M"/>
    <connection from="h4f_s4o" to="s4o_s4ol1a" fromLane="1" toLane="0" via=":s4o_8_0" dir="l" state="m"/>
    <connection from="h4f_s4o" to="s4o_h4f" fromLane="1" toLane="1" via=":s4o_9_0" dir="t" state="m"/>
    <connection from="h4fa_h4f" to="h4f_s4o" fromLane="0" toLane="0" via=":h4f_1_0" dir="s" state="M"/>
    <connection from="h4fa_h4f" to="h4f_s4o" fromLane="0" toLane="1" via=":h4f_1_1" dir="s" state="M"/>
    <connection from="h4fa_h4fb" to="h4fb_h4fc" fromLane="0" toLane="0" via=":h4fb_1_0" dir="r" state="M"/>
    <connection from="h4fa_h4fe" to="h4fe_h4fc" fromLane="0" toLane="0" via=":h4fe_0_0" dir="l" state="M"/>
    <connection from="h4fb_h4fa" to="h4fa_h4f" fromLane="0" toLane="0" via=":h4fa_3_0" dir="r" state="m"/>
    <connection from="h4fb_h4fa" to="h4fa_h4fe" fromLane="0" toLane="0" via=":h4fa_4_0" dir="l" state="m"/>
    <connection from="h4fb_h4fa" to="h4fa_h4fb" fromLane="0" toLane="0" via=":h4fa_5_0" dir="t" state="m"/>
    <connection from="h4fb_h4fc" to="h4fc_h4fe" fromLane="0" toLane="0" via=":h4fc_0_0" dir="r" state="M"/>
    <connection from="h4fc_h4fb" to="h4fb_h4fa" fromLane="0" toLane="0" via=":h4fb_0_0" dir="l" state="M"/>
    <connection from="h4fc_h4fe" to="h4fe_h4fa" fromLane="0" toLane="0" via=":h4fe_1_0" dir="r" state="M"/>
    <connection from="h4fe_h4fa" to="h4fa_h4fb" fromLane="0" toLane="0" via=":h4fa_6_0" dir="r" state="M"/>
    <connection from="h4fe_h4fa" to="h4fa_h4f" fromLane="0" toLane="0" via=":h4fa_7_0" dir="s" state="M"/>
    <connection from="h4fe_h4fa" to="h4fa_h4fe" fromLane="0" toLane="0" via=":h4fa_8_0" dir="t" state="m"/>
    <connection from="h4fe_h4fc" to="h4fc_h4fb" fromLane="0" toLane="0" via=":h4fc_1_0" dir="l" state="M"/>
    <connection from="h4m_h4ma" to="h4ma_h4me" fromLane="0" toLane="0" via=":h4ma_6_0" dir="s" state="M"/>
    <connection from="h4m_h4ma" to="h4ma_h4mb" fromLane="0" toLane="0" via=":h4ma_7_0" dir="l" state="m"/>
    <connection from="h4m_h4ma" to="h4ma_h4m" fromLane="0" toLane="0" via=":h4ma_8_0" dir="t" state="m"/>
    <connection from="h4m_rS2" to="rS2_rS3" fromLane="0" toLane="0" via=":rS2_10_0" tl="rS2" linkIndex="10" dir="r" state="O"/>
    <connection from="h4m_rS2" to="rS2_cC0" fromLane="0" toLane="0" via=":rS2_11_0" tl="rS2" linkIndex="11" dir="s" state="O"/>
    <connection from="h4m_rS2" to="rS2_cC0" fromLane="1" toLane="1" via=":rS2_11_1" tl="rS2" linkIndex="12" dir="s" state="O"/>
    <connection from="h4m_rS2" to="rS2_rS1" fromLane="1" toLane="1" via=":rS2_13_0" tl="rS2" linkIndex="13" dir="l" state="o"/>
    <connection from="h4m_rS2" to="rS2_h4m" fromLane="1" toLane="1" via=":rS2_14_0" tl="rS2" linkIndex="14" dir="t" state="o"/>
    <connection from="h4m_s4i" to="s4i_s4o" fromLane="0" toLane="0" via=":s4i_0_0" dir="s" state="M"/>
    <connection from="h4m_s4i" to="s4i_s4o" fromLane="1" toLane="1" via=":s4i_0_1" dir="s" state="M"/>
    <connection from="h4m_s4i" to="s4i_h4m" fromLane="1" toLane="1" via=":s4i_2_0" dir="t" state="m"/>
    <connection from="h4ma_h4m" to="h4m_rS2" fromLane="0" toLane="0" via=":h4m_4_0" dir="r" state="m"/>
    <connection from="h4ma_h4m" to="h4m_s4i" fromLane="0" toLane="1" via=":h4m_5_0" dir="l" state="m"/>
    <connection from="h4ma_h4m" to="h4m_h4ma" fromLane="0" toLane="0" via=":h4m_6_0" dir="t" state="m"/>
    <connection from="h4ma_h4mb" to="h4mb_h4mc" fromLane="0" toLane="0" via=":h4mb_1_0" dir="r" state="M"/>
    <connection from="h4ma_h4me" to="h4me_h4mc" fromLane="0" toLane="0" via=":h4me_1_0" dir="l" state="M"/>
    <connection from="h4mb_h4ma" to="h4ma_h4m" fromLane="0" toLane="0" via=":h4ma_0_0" dir="r" state="m"/>
    <connection from="h4mb_h4ma" to="h4ma_h4me" fromLane="0" toLane="0" via=":h4ma_1_0" dir="l" state="m"/>
    <connection from="h4mb_h4ma" to="h4ma_h4mb" fromLane="0" toLane="0" via=":h4ma_2_0" dir="t" state="m"/>
    <connection from="h4mb_h4mc" to="h4mc_h4me" fromLane="0" toLane="0" via=":h4mc_1_0" dir="r" state="M"/>
    <connection from="h4mc_h4mb" to="h4mb_h4ma" fromLane="0" toLane="0" via=":h4mb_0_0" dir="l" state="M"/>
    <connection from="h4mc_h4me" to="h4me_h4ma" fromLane="0" toLane="0" via=":h4me_0_0" dir="r" state="M"/>
    <connection from="h4me_h4ma" to="h4ma_h4mb" fromLane="0" toLane="0" via=":h4ma_3_0" dir="r" state="M"/>
    <connection from="h4me_h4ma" to="h4ma_h4m" fromLane="0" toLane="0" via=":h4ma_4_0" dir="s" state="M"/>
    <connection from="h4me_h4ma" to="h4ma_h4me" fromLane="0" toLane="0" via=":h4ma_5_0" dir="t" state="m"/>
    <connection from="h4me_h4mc" to="h4mc_h4mb" fromLane="0" toLane="0" via=":h4mc_0_0" dir="l" state="M"/>
    <connection from="hdNE_hdNEa" to="hdNEa_hdNEe" fromLane="0" toLane="0" via=":hdNEa_3_0" dir="s" state="M"/>
    <connection from="hdNE_hdNEa" to="hdNEa_hdNEb" fromLane="0" toLane="0" via=":hdNEa_4_0" dir="l" state="m"/>
    <connection from="hdNE_hdNEa" to="hdNEa_hdNE" fromLane="0" toLane="0" via=":hdNEa_5_0" dir="t" state="m"/>
    <connection from="hdNE_rNE" to="rNE_rN4" fromLane="0" toLane="0" via=":rNE_0_0" tl="rNE" linkIndex="0" dir="r" state="O"/>
    <connection from="hdNE_rNE" to="rNE_rN4" fromLane="1" toLane="1" via=":rNE_0_1" tl="rNE" linkIndex="1" dir="r" state="O"/>
    <connection from="hdNE_rNE" to="rNE_rE4" fromLane="1" toLane="1" via=":rNE_2_0" tl="rNE" linkIndex="2" dir="l" state="O"/>
    <connection from="hdNE_rNE" to="rNE_hdNE" fromLane="1" toLane="1" via=":rNE_3_0" tl="rNE" linkIndex="3" dir="t" state="o"/>
    <connection from="hdNEa_hdNE" to="hdNE_rNE" fromLane="0" toLane="0" via=":hdNE_0_0" dir="s" state="M"/>
    <connection from="hdNEa_hdNE" to="hdNE_rNE" fromLane="0" toLane="1" via=":hdNE_0_1" dir="s" state="M"/>
    <connection from="hdNEa_hdNEb" to="hdNEb_hdNEc" fromLane="0" toLane="0" via=":hdNEb_1_0" dir="r" state="M"/>
    <connection from="hdNEa_hdNEe" to="hdNEe_hdNEc" fromLane="0" toLane="0" via=":hdNEe_0_0" dir="l" state="M"/>
    <connection from="hdNEb_hdNEa" to="hdNEa_hdNE" fromLane="0" toLane="0" via=":hdNEa_6_0" dir="r" state="m"/>
    <connection from="hdNEb_hdNEa" to="hdNEa_hdNEe" fromLane="0" toLane="0" via=":hdNEa_7_0" dir="l" state="m"/>
    <connection from="hdNEb_hdNEa" to="hdNEa_hdNEb" fromLane="0" toLane="0" via=":hdNEa_8_0" dir="t" state="m"/>
    <connection from="hdNEb_hdNEc" to="hdNEc_hdNEe" fromLane="0" toLane="0" via=":hdNEc_1_0" dir="r" state="M"/>
    <connection from="hdNEc_hdNEb" to="hdNEb_hdNEa" fromLane="0" toLane="0" via=":hdNEb_0_0" dir="l" state="M"/>
    <connection from="hdNEc_hdNEe" to="hdNEe_hdNEa" fromLane="0" toLane="0" via=":hdNEe_1_0" dir="r" state="M"/>
    <connection from="hdNEe_hdNEa" to="hdNEa_hdNEb" fromLane="0" toLane="0" via=":hdNEa_0_0" dir="r" state="M"/>
    <connection from="hdNEe_hdNEa" to="hdNEa_hdNE" fromLane="0" toLane="0" via=":hdNEa_1_0" dir="s" state="M"/>
    <connection from="hdNEe_hdNEa" to="hdNEa_hdNEe" fromLane="0" toLane="0" via=":hdNEa_2_0" dir="t" state="m"/>
    <connection from="hdNEe_hdNEc" to="hdNEc_hdNEb" fromLane="0" toLane="0" via=":hdNEc_0_0" dir="l" state="M"/>
    <connection from="hdNW_hdNWa" to="hdNWa_hdNWe" fromLane="0" toLane="0" via=":hdNWa_0_0" dir="s" state="M"/>
    <connection from="hdNW_hdNWa" to="hdNWa_hdNWb" fromLane="0" toLane="0" via=":hdNWa_1_0" dir="l" state="m"/>
    <connection from="hdNW_hdNWa" to="hdNWa_hdNW" fromLane="0" toLane="0" via=":hdNWa_2_0" dir="t" state="m"/>
    <connection from="hdNW_rNW" to="rNW_rW4" fromLane="0" toLane="0" via=":rNW_8_0" tl="rNW" linkIndex="8" dir="r" state="O"/>
    <connection from="hdNW_rNW" to="rNW_rW4" fromLane="1" toLane="1" via=":rNW_8_1" tl="rNW" linkIndex="9" dir="r" state="O"/>
    <connection from="hdNW_rNW" to="rNW_rN1" fromLane="1" toLane="1" via=":rNW_10_0" tl="rNW" linkIndex="10" dir="l" state="O"/>
    <connection from="hdNW_rNW" to="rNW_hdNW" fromLane="1" toLane="1" via=":rNW_11_0" tl="rNW" linkIndex="11" dir="t" state="o"/>
    <connection from="hdNWa_hdNW" to="hdNW_rNW" fromLane="0" toLane="0" via=":hdNW_1_0" dir="s" state="M"/>
    <connection from="hdNWa_hdNW" to="hdNW_rNW" fromLane="0" toLane="1" via=":hdNW_1_1" dir="s" state="M"/>
    <connection from="hdNWa_hdNWb" to="hdNWb_hdNWc" fromLane="0" toLane="0" via=":hdNWb_0_0" dir="r" state="M"/>
    <connection from="hdNWa_hdNWe" to="hdNWe_hdNWc" fromLane="0" toLane="0" via=":hdNWe_0_0" dir="l" state="M"/>
    <connection from="hdNWb_hdNWa" to="hdNWa_hdNW" fromLane="0" toLane="0" via=":hdNWa_3_0" dir="r" state="m"/>
    <connection from="hdNWb_hdNWa" to="hdNWa_hdNWe" fromLane="0" toLane="0" via=":hdNWa_4_0" dir="l" state="m"/>
    <connection from="hdNWb_hdNWa" to="hdNWa_hdNWb" fromLane="0" toLane="0" via=":hdNWa_5_0" dir="t" state="m"/>
    <connection from="hdNWb_hdNWc" to="hdNWc_hdNWe" fromLane="0" toLane="0" via=":hdNWc_1_0" dir="r" state="M"/>
    <connection from="hdNWc_hdNWb" to="hdNWb_hdNWa" fromLane="0" toLane="0" via=":hdNWb_1_0" dir="l" state="M"/>
    <connection from="hdNWc_hdNWe" to="hdNWe_hdNWa" fromLane="0" toLane="0" via=":hdNWe_1_0" dir="r" state="M"/>
    <connection from="hdNWe_hdNWa" to="hdNWa_hdNWb" fromLane="0" toLane="0" via=":hdNWa_6_0" dir="r" state="M"/>
    <connection from="hdNWe_hdNWa" to="hdNWa_hdNW" fromLane="0" toLane="0" via=":hdNWa_7_0" dir="s" state="M"/>
    <connection from="hdNWe_hdNWa" to="hdNWa_hdNWe" fromLane="0" toLane="0" via=":hdNWa_8_0" dir="t" state="m"/>
    <connection from="hdNWe_hdNWc" to="hdNWc_hdNWb" fromLane="0" toLane="0" via=":hdNWc_0_0" dir="l" state="M"/>
    <connection from="hdSE_hdSEa" to="hdSEa_hdSEe" fromLane="0" toLane="0" via=":hdSEa_6_0" dir="s" state="M"/>
    <connection from="hdSE_hdSEa" to="hdSEa_hdSEb" fromLane="0" toLane="0" via=":hdSEa_7_0" dir="l" state="m"/>
    <connection from="hdSE_hdSEa" to="hdSEa_hdSE" fromLane="0" toLane="0" via=":hdSEa_8_0" dir="t" state="m"/>
    <connection from="hdSE_rSE" to="rSE_rE1" fromLane="0" toLane="0" via=":rSE_4_0" tl="rSE" linkIndex="4" dir="r" state="O"/>
    <connection from="hdSE_rSE" to="rSE_rE1" fromLane="1" toLane="1" via=":rSE_4_1" tl="rSE" linkIndex="5" dir="r" state="O"/>
    <connection from="hdSE_rSE" to="rSE_rS4" fromLane="1" toLane="1" via=":rSE_6_0" tl="rSE" linkIndex="6" dir="l" state="o"/>
    <connection from="hdSE_rSE" to="rSE_hdSE" fromLane="1" toLane="1" via=":rSE_7_0" tl="rSE" linkIndex="7" dir="t" state="o"/>
    <connection from="hdSEa_hdSE" to="hdSE_rSE" fromLane="0" toLane="0" via=":hdSE_0_0" dir="s" state="M"/>
    <connection from="hdSEa_hdSE" to="hdSE_rSE" fromLane="0" toLane="1" via=":hdSE_0_1" dir="s" state="M"/>
    <connection from="hdSEa_hdSEb" to="hdSEb_hdSEc" fromLane="0" toLane="0" via=":hdSEb_1_0" dir="r" state="M"/>
    <connection from="hdSEa_hdSEe" to="hdSEe_hdSEc" fromLane="0" toLane="0" via=":hdSEe_1_0" dir="l" state="M"/>
    <connection from="hdSEb_hdSEa" to="hdSEa_hdSE" fromLane="0" toLane="0" via=":hdSEa_0_0" dir="r" state="m"/>
    <connection from="hdSEb_hdSEa" to="hdSEa_hdSEe" fromLane="0" toLane="0" via=":hdSEa_1_0" dir="l" state="m"/>
    <connection from="hdSEb_hdSEa" to="hdSEa_hdSEb" fromLane="0" toLane="0" via=":hdSEa_2_0" dir="t" state="m"/>
    <connection from="hdSEb_hdSEc" to="hdSEc_hdSEe" fromLane="0" toLane="0" via=":hdSEc_1_0" dir="r" state="M"/>
    <connection from="hdSEc_hdSEb" to="hdSEb_hdSEa" fromLane="0" toLane="0" via=":hdSEb_0_0" dir="l" state="M"/>
    <connection from="hdSEc_hdSEe" to="hdSEe_hdSEa" fromLane="0" toLane="0" via=":hdSEe_0_0" dir="r" state="M"/>
    <connection from="hdSEe_hdSEa" to="hdSEa_hdSEb" fromLane="0" toLane="0" via=":hdSEa_3_0" dir="r" state="M"/>
    <connection from="hdSEe_hdSEa" to="hdSEa_hdSE" fromLane="0" toLane="0" via=":hdSEa_4_0" dir="s" state="M"/>
    <connection from="hdSEe_hdSEa" to="hdSEa_hdSEe" fromLane="0" toLane="0" via=":hdSEa_5_0" dir="t" state="m"/>
    <connection from="hdSEe_hdSEc" to="hdSEc_hdSEb" fromLane="0" toLane="0" via=":hdSEc_0_0" dir="l" state="M"/>
    <connection from="hdSW_hdSWa" to="hdSWa_hdSWe" fromLane="0" toLane="0" via=":hdSWa_0_0" dir="s" state="M"/>
    <connection from="hdSW_hdSWa" to="hdSWa_hdSWb" fromLane="0" toLane="0" via=":hdSWa_1_0" dir="l" state="m"/>
    <connection from="hdSW_hdSWa" to="hdSWa_hdSW" fromLane="0" toLane="0" via=":hdSWa_2_0" dir="t" state="m"/>
    <connection from="hdSW_rSW" to="rSW_rS1" fromLane="0" toLane="0" via=":rSW_8_0" tl="rSW" linkIndex="8" dir="r" state="O"/>
    <connection from="hdSW_rSW" to="rSW_rS1" fromLane="1" toLane="1" via=":rSW_8_1" tl="rSW" linkIndex="9" dir="r" state="O"/>
    <connection from="hdSW_rSW" to="rSW_rW1" fromLane="1" toLane="1" via=":rSW_10_0" tl="rSW" linkIndex="10" dir="l" state="O"/>
    <connection from="hdSW_rSW" to="rSW_hdSW" fromLane="1" toLane="1" via=":rSW_11_0" tl="rSW" linkIndex="11" dir="t" state="o"/>
    <connection from="hdSWa_hdSW" to="hdSW_rSW" fromLane="0" toLane="0" via=":hdSW_1_0" dir="s" state="M"/>
    <connection from="hdSWa_hdSW" to="hdSW_rSW" fromLane="0" toLane="1" via=":hdSW_1_1" dir="s" state="M"/>
    <connection from="hdSWa_hdSWb" to="hdSWb_hdSWc" fromLane="0" toLane="0" via=":hdSWb_1_0" dir="r" state="M"/>
    <connection from="hdSWa_hdSWe" to="hdSWe_hdSWc" fromLane="0" toLane="0" via=":hdSWe_0_0" dir="l" state="M"/>
    <connection from="hdSWb_hdSWa" to="hdSWa_hdSW" fromLane="0" toLane="0" via=":hdSWa_3_0" dir="r" state="m"/>
    <connection from="hdSWb_hdSWa" to="hdSWa_hdSWe" fromLane="0" toLane="0" via=":hdSWa_4_0" dir="l" state="m"/>
    <connection from="hdSWb_hdSWa" to="hdSWa_hdSWb" fromLane="0" toLane="0" via=":hdSWa_5_0" dir="t" state="m"/>
    <connection from="hdSWb_hdSWc" to="hdSWc_hdSWe" fromLane="0" toLane="0" via=":hdSWc_0_0" dir="r" state="M"/>
    <connection from="hdSWc_hdSWb" to="hdSWb_hdSWa" fromLane="0" toLane="0" via=":hdSWb_0_0" dir="l" state="M"/>
    <connection from="hdSWc_hdSWe" to="hdSWe_hdSWa" fromLane="0" toLane="0" via=":hdSWe_1_0" dir="r" state="M"/>
    <connection from="hdSWe_hdSWa" to="hdSWa_hdSWb" fromLane="0" toLane="0" via=":hdSWa_6_0" dir="r" state="M"/>
    <connection from="hdSWe_hdSWa" to="hdSWa_hdSW" fromLane="0" toLane="0" via=":hdSWa_7_0" dir="s" state="M"/>
    <connection from="hdSWe_hdSWa" to="hdSWa_hdSWe" fromLane="0" toLane="0" via=":hdSWa_8_0" dir="t" state="m"/>
    <connection from="hdSWe_hdSWc" to="hdSWc_hdSWb" fromLane="0" toLane="0" via=":hdSWc_1_0" dir="l" state="M"/>
    <connection from="rE1_cF1" to="cF1_cF2" fromLane="0" toLane="0" via=":cF1_5_0" tl="cF1" linkIndex="5" dir="r" state="o"/>
    <connection from="rE1_cF1" to="cF1_cE1" fromLane="0" toLane="0" via=":cF1_6_0" tl="cF1" linkIndex="6" dir="s" state="o"/>
    <connection from="rE1_cF1" to="cF1_cE1" fromLane="1" toLane="1" via=":cF1_6_1" tl="cF1" linkIndex="7" dir="s" state="o"/>
    <connection from="rE1_cF1" to="cF1_cF0" fromLane="1" toLane="1" via=":cF1_8_0" tl="cF1" linkIndex="8" dir="l" state="o"/>
    <connection from="rE1_cF1" to="cF1_rE1" fromLane="1" toLane="1" via=":cF1_9_0" tl="cF1" linkIndex="9" dir="t" state="o"/>
    <connection from="rE1_rE2" to="rE2_rE3" fromLane="0" toLane="0" via=":rE2_4_0" tl="rE2" linkIndex="4" dir="s" state="O"/>
    <connection from="rE1_rE2" to="rE2_rE3" fromLane="1" toLane="1" via=":rE2_4_1" tl="rE2" linkIndex="5" dir="s" state="O"/>
    <connection from="rE1_rE2" to="rE2_cF2" fromLane="1" toLane="1" via=":rE2_6_0" tl="rE2" linkIndex="6" dir="l" state="o"/>
    <connection from="rE1_rE2" to="rE2_rE1" fromLane="1" toLane="1" via=":rE2_7_0" tl="rE2" linkIndex="7" dir="t" state="o"/>
    <connection from="rE1_rSE" to="rSE_rS4" fromLane="0" toLane="0" via=":rSE_0_0" tl="rSE" linkIndex="0" dir="r" state="O"/>
    <connection from="rE1_rSE" to="rSE_hdSE" fromLane="0" toLane="0" via=":rSE_1_0" tl="rSE" linkIndex="1" dir="l" state="O"/>
    <connection from="rE1_rSE" to="rSE_hdSE" fromLane="1" toLane="1" via=":rSE_1_1" tl="rSE" linkIndex="2" dir="l" state="O"/>
    <connection from="rE1_rSE" to="rSE_rE1" fromLane="1" toLane="1" via=":rSE_3_0" tl="rSE" linkIndex="3" dir="t" state="o"/>
    <connection from="rE2_cF2" to="cF2_cF3" fromLane="0" toLane="0" via=":cF2_5_0" tl="cF2" linkIndex="5" dir="r" state="o"/>
    <connection from="rE2_cF2" to="cF2_cE2" fromLane="0" toLane="0" via=":cF2_6_0" tl="cF2" linkIndex="6" dir="s" state="o"/>
    <connection from="rE2_cF2" to="cF2_cE2" fromLane="1" toLane="1" via=":cF2_6_1" tl="cF2" linkIndex="7" dir="s" state="o"/>
    <connection from="rE2_cF2" to="cF2_cF1" fromLane="1" toLane="1" via=":cF2_8_0" tl="cF2" linkIndex="8" dir="l" state="o"/>
    <connection from="rE2_cF2" to="cF2_rE2" fromLane="1" toLane="1" via=":cF2_9_0" tl="cF2" linkIndex="9" dir="t" state="o"/>
    <connection from="rE2_rE1" to="rE1_cF1" fromLane="0" toLane="0" via=":rE1_0_0" tl="rE1" linkIndex="0" dir="r" state="O"/>
    <connection from="rE2_rE1" to="rE1_rSE" fromLane="0" toLane="0" via=":rE1_1_0" tl="rE1" linkIndex="1" dir="s" state="O"/>
    <connection from="rE2_rE1" to="rE1_rSE" fromLane="1" toLane="1" via=":rE1_1_1" tl="rE1" linkIndex="2" dir="s" state="O"/>
    <connection from="rE2_rE1" to="rE1_rE2" fromLane="1" toLane="1" via=":rE1_3_0" tl="rE1" linkIndex="3" dir="t" state="o"/>
    <connection from="rE2_rE3" to="rE3_h2m" fromLane="0" toLane="0" via=":rE3_10_0" tl="rE3" linkIndex="10" dir="r" state="o"/>
    <connection from="rE2_rE3" to="rE3_rE4" fromLane="0" toLane="0" via=":rE3_11_0" tl="rE3" linkIndex="11" dir="s" state="o"/>
    <connection from="rE2_rE3" to="rE3_rE4" fromLane="1" toLane="1" via=":rE3_11_1" tl="rE3" linkIndex="12" dir="s" state="o"/>
    <connection from="rE2_rE3" to="rE3_cF3" fromLane="1" toLane="1" via=":rE3_13_0" tl="rE3" linkIndex="13" dir="l" state="o"/>
    <connection from="rE2_rE3" to="rE3_rE2" fromLane="1" toLane="1" via=":rE3_14_0" tl="rE3" linkIndex="14" dir="t" state="o"/>
    <connection from="rE3_cF3" to="cF3_cF4" fromLane="0" toLane="0" via=":cF3_5_0" tl="cF3" linkIndex="5" dir="r" state="o"/>
    <connection from="rE3_cF3" to="cF3_cE3" fromLane="0" toLane="0" via=":cF3_6_0" tl="cF3" linkIndex="6" dir="s" state="o"/>
    <connection from="rE3_cF3" to="cF3_cE3" fromLane="1" toLane="1" via=":cF3_6_1" tl="cF3" linkIndex="7" dir="s" state="o"/>
    <connection from="rE3_cF3" to="cF3_cF2" fromLane="1" toLane="1" via=":cF3_8_0" tl="cF3" linkIndex="8" dir="l" state="o"/>
    <connection from="rE3_cF3" to="cF3_rE3" fromLane="1" toLane="1" via=":cF3_9_0" tl="cF3" linkIndex="9" dir="t" state="o"/>
    <connection from="rE3_h2m" to="h2m_s2i" fromLane="0" toLane="0" via=":h2m_7_0" dir="s" state="M"/>
    <connection from="rE3_h2m" to="h2m_s2i" fromLane="1" toLane="1" via=":h2m_7_1" dir="s" state="M"/>
    <connection from="rE3_h2m" to="h2m_h2ma" fromLane="1" toLane="0" via=":h2m_9_0" dir="l" state="m"/>
    <connection from="rE3_h2m" to="h2m_rE3" fromLane="1" toLane="1" via=":h2m_10_0" dir="t" state="m"/>
    <connection from="rE3_rE2" to="rE2_cF2" fromLane="0" toLane="0" via=":rE2_0_0" tl="rE2" linkIndex="0" dir="r" state="O"/>
    <connection from="rE3_rE2" to="rE2_rE1" fromLane="0" toLane="0" via=":rE2_1_0" tl="rE2" linkIndex="1" dir="s" state="O"/>
    <connection from="rE3_rE2" to="rE2_rE1" fromLane="1" toLane="1" via=":rE2_1_1" tl="rE2" linkIndex="2" dir="s" state="O"/>
    <connection from="rE3_rE2" to="rE2_rE3" fromLane="1" toLane="1" via=":rE2_3_0" tl="rE2" linkIndex="3" dir="t" state="o"/>
    <connection from="rE3_rE4" to="rE4_rNE" fromLane="0" toLane="0" via=":rE4_4_0" tl="rE4" linkIndex="4" dir="s" state="O"/>
    <connection from="rE3_rE4" to="rE4_rNE" fromLane="1" toLane="1" via=":rE4_4_1" tl="rE4" linkIndex="5" dir="s" state="O"/>
    <connection from="rE3_rE4" to="rE4_cF4" fromLane="1" toLane="1" via=":rE4_6_0" tl="rE4" linkIndex="6" dir="l" state="o"/>
    <connection from="rE3_rE4" to="rE4_rE3" fromLane="1" toLane="1" via=":rE4_7_0" tl="rE4" linkIndex="7" dir="t" state="o"/>
    <connection from="rE4_cF4" to="cF4_cF5" fromLane="0" toLane="0" via=":cF4_5_0" tl="cF4" linkIndex="5" dir="r" state="o"/>
    <connection from="rE4_cF4" to="cF4_cE4" fromLane="0" toLane="0" via=":cF4_6_0" tl="cF4" linkIndex="6" dir="s" state="o"/>
    <connection from="rE4_cF4" to="cF4_cE4" fromLane="1" toLane="1" via=":cF4_6_1" tl="cF4" linkIndex="7" dir="s" state="o"/>
    <connection from="rE4_cF4" to="cF4_cF3" fromLane="1" toLane="1" via=":cF4_8_0" tl="cF4" linkIndex="8" dir="l" state="o"/>
    <connection from="rE4_cF4" to="cF4_rE4" fromLane="1" toLane="1" via=":cF4_9_0" tl="cF4" linkIndex="9" dir="t" state="o"/>
    <connection from="rE4_rE3" to="rE3_cF3" fromLane="0" toLane="0" via=":rE3_0_0" tl="rE3" linkIndex="0" dir="r" state="o"/>
    <connection from="rE4_rE3" to="rE3_rE2" fromLane="0" toLane="0" via=":rE3_1_0" tl="rE3" linkIndex="1" dir="s" state="o"/>
    <connection from="rE4_rE3" to="rE3_rE2" fromLane="1" toLane="1" via=":rE3_1_1" tl="rE3" linkIndex="2" dir="s" state="o"/>
    <connection from="rE4_rE3" to="rE3_h2m" fromLane="1" toLane="1" via=":rE3_3_0" tl="rE3" linkIndex="3" dir="l" state="o"/>
    <connection from="rE4_rE3" to="rE3_rE4" fromLane="1" toLane="1" via=":rE3_4_0" tl="rE3" linkIndex="4" dir="t" state="o"/>
    <connection from="rE4_rNE" to="rNE_hdNE" fromLane="0" toLane="0" via=":rNE_4_0" tl="rNE" linkIndex="4" dir="r" state="O"/>
    <connection from="rE4_rNE" to="rNE_hdNE" fromLane="1" toLane="1" via=":rNE_4_1" tl="rNE" linkIndex="5" dir="r" state="O"/>
    <connection from="rE4_rNE" to="rNE_rN4" fromLane="1" toLane="1" via=":rNE_6_0" tl="rNE" linkIndex="6" dir="l" state="o"/>
    <connection from="rE4_rNE" to="rNE_rE4" fromLane="1" toLane="1" via=":rNE_7_0" tl="rNE" linkIndex="7" dir="t" state="o"/>
    <connection from="rN1_cB5" to="cB5_cA5" fromLane="0" toLane="0" via=":cB5_0_0" tl="cB5" linkIndex="0" dir="r" state="O"/>
    <connection from="rN1_cB5" to="cB5_cB4" fromLane="0" toLane="0" via=":cB5_1_0" tl="cB5" linkIndex="1" dir="s" state="O"/>
    <connection from="rN1_cB5" to="cB5_cB4" fromLane="1" toLane="1" via=":cB5_1_1" tl="cB5" linkIndex="2" dir="s" state="O"/>
    <connection from="rN1_cB5" to="cB5_cC5" fromLane="1" toLane="1" via=":cB5_3_0" tl="cB5" linkIndex="3" dir="l" state="o"/>
    <connection from="rN1_cB5" to="cB5_rN1" fromLane="1" toLane="1" via=":cB5_4_0" tl="cB5" linkIndex="4" dir="t" state="o"/>
    <connection from="rN1_rN2" to="rN2_cC5" fromLane="0" toLane="0" via=":rN2_8_0" tl="rN2" linkIndex="8" dir="r" state="O"/>
    <connection from="rN1_rN2" to="rN2_rN3" fromLane="0" toLane="0" via=":rN2_9_0" tl="rN2" linkIndex="9" dir="s" state="O"/>
    <connection from="rN1_rN2" to="rN2_rN3" fromLane="1" toLane="1" via=":rN2_9_1" tl="rN2" linkIndex="10" dir="s" state="O"/>
    <connection from="rN1_rN2" to="rN2_rN1" fromLane="1" toLane="1" via=":rN2_11_0" tl="rN2" linkIndex="11" dir="t" state="o"/>
    <connection from="rN1_rNW" to="rNW_hdNW" fromLane="0" toLane="0" via=":rNW_0_0" tl="rNW" linkIndex="0" dir="r" state="O"/>
    <connection from="rN1_rNW" to="rNW_hdNW" fromLane="1" toLane="1" via=":rNW_0_1" tl="rNW" linkIndex="1" dir="r" state="O"/>
    <connection from="rN1_rNW" to="rNW_rW4" fromLane="1" toLane="1" via=":rNW_2_0" tl="rNW" linkIndex="2" dir="l" state="o"/>
    <connection from="rN1_rNW" to="rNW_rN1" fromLane="1" toLane="1" via=":rNW_3_0" tl="rNW" linkIndex="3" dir="t" state="o"/>
    <connection from="rN2_cC5" to="cC5_cB5" fromLane="0" toLane="0" via=":cC5_0_0" tl="cC5" linkIndex="0" dir="r" state="O"/>
    <connection from="rN2_cC5" to="cC5_cC4" fromLane="0" toLane="0" via=":cC5_1_0" tl="cC5" linkIndex="1" dir="s" state="O"/>
    <connection from="rN2_cC5" to="cC5_cC4" fromLane="1" toLane="1" via=":cC5_1_1" tl="cC5" linkIndex="2" dir="s" state="O"/>
    <connection from="rN2_cC5" to="cC5_cD5" fromLane="1" toLane="1" via=":cC5_3_0" tl="cC5" linkIndex="3" dir="l" state="o"/>
    <connection from="rN2_cC5" to="cC5_rN2" fromLane="1" toLane="1" via=":cC5_4_0" tl="cC5" linkIndex="4" dir="t" state="o"/>
    <connection from="rN2_rN1" to="rN1_rNW" fromLane="0" toLane="0" via=":rN1_0_0" tl="rN1" linkIndex="0" dir="s" state="O"/>
    <connection from="rN2_rN1" to="rN1_rNW" fromLane="1" toLane="1" via=":rN1_0_1" tl="rN1" linkIndex="1" dir="s" state="O"/>
    <connection from="rN2_rN1" to="rN1_cB5" fromLane="1" toLane="1" via=":rN1_2_0" tl="rN1" linkIndex="2" dir="l" state="o"/>
    <connection from="rN2_rN1" to="rN1_rN2" fromLane="1" toLane="1" via=":rN1_3_0" tl="rN1" linkIndex="3" dir="t" state="o"/>
    <connection from="rN2_rN3" to="rN3_cD5" fromLane="0" toLane="0" via=":rN3_15_0" tl="rN3" linkIndex="15" dir="r" state="o"/>
    <connection from="rN2_rN3" to="rN3_rN4" fromLane="0" toLane="0" via=":rN3_16_0" tl="rN3" linkIndex="16" dir="s" state="o"/>
    <connection from="rN2_rN3" to="rN3_rN4" fromLane="1" toLane="1" via=":rN3_16_1" tl="rN3" linkIndex="17" dir="s" state="o"/>
    <connection from="rN2_rN3" to="rN3_h3m" fromLane="1" toLane="1" via=":rN3_18_0" tl="rN3" linkIndex="18" dir="l" state="o"/>
    <connection from="rN2_rN3" to="rN3_rN2" fromLane="1" toLane="1" via=":rN3_19_0" tl="rN3" linkIndex="19" dir="t" state="o"/>
    <connection from="rN3_cD5" to="cD5_cC5" fromLane="0" toLane="0" via=":cD5_0_0" tl="cD5" linkIndex="0" dir="r" state="O"/>
    <connection from="rN3_cD5" to="cD5_cD4" fromLane="0" toLane="0" via=":cD5_1_0" tl="cD5" linkIndex="1" dir="s" state="O"/>
    <connection from="rN3_cD5" to="cD5_cD4" fromLane="1" toLane="1" via=":cD5_1_1" tl="cD5" linkIndex="2" dir="s" state="O"/>
    <connection from="rN3_cD5" to="cD5_cE5" fromLane="1" toLane="1" via=":cD5_3_0" tl="cD5" linkIndex="3" dir="l" state="o"/>
    <connection from="rN3_cD5" to="cD5_rN3" fromLane="1" toLane="1" via=":cD5_4_0" tl="cD5" linkIndex="4" dir="t" state="o"/>
    <connection from="rN3_h3m" to="h3m_s3i" fromLane="0" toLane="0" via=":h3m_4_0" dir="s" state="M"/>
    <connection from="rN3_h3m" to="h3m_s3i" fromLane="1" toLane="1" via=":h3m_4_1" dir="s" state="M"/>
    <connection from="rN3_h3m" to="h3m_h3ma" fromLane="1" toLane="0" via=":h3m_6_0" dir="l" state="m"/>
    <connection from="rN3_h3m" to="h3m_rN3" fromLane="1" toLane="1" via=":h3m_7_0" dir="t" state="m"/>
    <connection from="rN3_rN2" to="rN2_rN1" fromLane="0" toLane="0" via=":rN2_0_0" tl="rN2" linkIndex="0" dir="s" state="O"/>
    <connection from="rN3_rN2" to="rN2_rN1" fromLane="1" toLane="1" via=":rN2_0_1" tl="rN2" linkIndex="1" dir="s" state="O"/>
    <connection from="rN3_rN2" to="rN2_cC5" fromLane="1" toLane="1" via=":rN2_2_0" tl="rN2" linkIndex="2" dir="l" state="o"/>
    <connection from="rN3_rN2" to="rN2_rN3" fromLane="1" toLane="1" via=":rN2_3_0" tl="rN2" linkIndex="3" dir="t" state="o"/>
    <connection from="rN3_rN4" to="rN4_cE5" fromLane="0" toLane="0" via=":rN4_8_0" tl="rN4" linkIndex="8" dir="r" state="O"/>
    <connection from="rN3_rN4" to="rN4_rNE" fromLane="0" toLane="0" via=":rN4_9_0" tl="rN4" linkIndex="9" dir="s" state="O"/>
    <connection from="rN3_rN4" to="rN4_rNE" fromLane="1" toLane="1" via=":rN4_9_1" tl="rN4" linkIndex="10" dir="s" state="O"/>
    <connection from="rN3_rN4" to="rN4_rN3" fromLane="1" toLane="1" via=":rN4_11_0" tl="rN4" linkIndex="11" dir="t" state="o"/>
    <connection from="rN4_cE5" to="cE5_cD5" fromLane="0" toLane="0" via=":cE5_0_0" tl="cE5" linkIndex="0" dir="r" state="O"/>
    <connection from="rN4_cE5" to="cE5_cE4" fromLane="0" toLane="0" via=":cE5_1_0" tl="cE5" linkIndex="1" dir="s" state="O"/>
    <connection from="rN4_cE5" to="cE5_cE4" fromLane="1" toLane="1" via=":cE5_1_1" tl="cE5" linkIndex="2" dir="s" state="O"/>
    <connection from="rN4_cE5" to="cE5_cF5" fromLane="1" toLane="1" via=":cE5_3_0" tl="cE5" linkIndex="3" dir="l" state="o"/>
    <connection from="rN4_cE5" to="cE5_rN4" fromLane="1" toLane="1" via=":cE5_4_0" tl="cE5" linkIndex="4" dir="t" state="o"/>
    <connection from="rN4_rN3" to="rN3_h3m" fromLane="0" toLane="0" via=":rN3_5_0" tl="rN3" linkIndex="5" dir="r" state="o"/>
    <connection from="rN4_rN3" to="rN3_rN2" fromLane="0" toLane="0" via=":rN3_6_0" tl="rN3" linkIndex="6" dir="s" state="o"/>
    <connection from="rN4_rN3" to="rN3_rN2" fromLane="1" toLane="1" via=":rN3_6_1" tl="rN3" linkIndex="7" dir="s" state="o"/>
    <connection from="rN4_rN3" to="rN3_cD5" fromLane="1" toLane="1" via=":rN3_8_0" tl="rN3" linkIndex="8" dir="l" state="o"/>
    <connection from="rN4_rN3" to="rN3_rN4" fromLane="1" toLane="1" via=":rN3_9_0" tl="rN3" linkIndex="9" dir="t" state="o"/>
    <connection from="rN4_rNE" to="rNE_rE4" fromLane="0" toLane="0" via=":rNE_8_0" tl="rNE" linkIndex="8" dir="r" state="O"/>
    <connection from="rN4_rNE" to="rNE_hdNE" fromLane="0" toLane="0" via=":rNE_9_0" tl="rNE" linkIndex="9" dir="l" state="o"/>
    <connection from="rN4_rNE" to="rNE_hdNE" fromLane="1" toLane="1" via=":rNE_9_1" tl="rNE" linkIndex="10" dir="l" state="o"/>
    <connection from="rN4_rNE" to="rNE_rN4" fromLane="1" toLane="1" via=":rNE_11_0" tl="rNE" linkIndex="11" dir="t" state="o"/>
    <connection from="rNE_hdNE" to="hdNE_hdNEa" fromLane="0" toLane="0" via=":hdNE_2_0" dir="s" state="M"/>
    <connection from="rNE_rE4" to="rE4_cF4" fromLane="0" toLane="0" via=":rE4_0_0" tl="rE4" linkIndex="0" dir="r" state="O"/>
    <connection from="rNE_rE4" to="rE4_rE3" fromLane="0" toLane="0" via=":rE4_1_0" tl="rE4" linkIndex="1" dir="s" state="O"/>
    <connection from="rNE_rE4" to="rE4_rE3" fromLane="1" toLane="1" via=":rE4_1_1" tl="rE4" linkIndex="2" dir="s" state="O"/>
    <connection from="rNE_rE4" to="rE4_rNE" fromLane="1" toLane="1" via=":rE4_3_0" tl="rE4" linkIndex="3" dir="t" state="o"/>
    <connection from="rNE_rN4" to="rN4_rN3" fromLane="0" toLane="0" via=":rN4_0_0" tl="rN4" linkIndex="0" dir="s" state="O"/>
    <connection from="rNE_rN4" to="rN4_rN3" fromLane="1" toLane="1" via=":rN4_0_1" tl="rN4" linkIndex="1" dir="s" state="O"/>
    <connection from="rNE_rN4" to="rN4_cE5" fromLane="1" toLane="1" via=":rN4_2_0" tl="rN4" linkIndex="2" dir="l" state="o"/>
    <connection from="rNE_rN4" to="rN4_rNE" fromLane="1" toLane="1" via=":rN4_3_0" tl="rN4" linkIndex="3" dir="t" state="o"/>
    <connection from="rNW_hdNW" to="hdNW_hdNWa" fromLane="0" toLane="0" via=":hdNW_0_0" dir="s" state="M"/>
    <connection from="rNW_rN1" to="rN1_cB5" fromLane="0" toLane="0" via=":rN1_8_0" tl="rN1" linkIndex="8" dir="r" state="O"/>
    <connection from="rNW_rN1" to="rN1_rN2" fromLane="0" toLane="0" via=":rN1_9_0" tl="rN1" linkIndex="9" dir="s" state="O"/>
    <connection from="rNW_rN1" to="rN1_rN2" fromLane="1" toLane="1" via=":rN1_9_1" tl="rN1" linkIndex="10" dir="s" state="O"/>
    <connection from="rNW_rN1" to="rN1_rNW" fromLane="1" toLane="1" via=":rN1_11_0" tl="rN1" linkIndex="11" dir="t" state="o"/>
    <connection from="rNW_rW4" to="rW4_rW3" fromLane="0" toLane="0" via=":rW4_0_0" tl="rW4" linkIndex="0" dir="s" state="O"/>
    <connection from="rNW_rW4" to="rW4_rW3" fromLane="1" toLane="1" via=":rW4_0_1" tl="rW4" linkIndex="1" dir="s" state="O"/>
    <connection from="rNW_rW4" to="rW4_cA4" fromLane="1" toLane="1" via=":rW4_2_0" tl="rW4" linkIndex="2" dir="l" state="o"/>
    <connection from="rNW_rW4" to="rW4_rNW" fromLane="1" toLane="1" via=":rW4_3_0" tl="rW4" linkIndex="3" dir="t" state="o"/>
    <connection from="rS1_cB0" to="cB0_cC0" fromLane="0" toLane="0" via=":cB0_10_0" tl="cB0" linkIndex="10" dir="r" state="O"/>
    <connection from="rS1_cB0" to="cB0_cB1" fromLane="0" toLane="0" via=":cB0_11_0" tl="cB0" linkIndex="11" dir="s" state="O"/>
    <connection from="rS1_cB0" to="cB0_cB1" fromLane="1" toLane="1" via=":cB0_11_1" tl="cB0" linkIndex="12" dir="s" state="O"/>
    <connection from="rS1_cB0" to="cB0_cA0" fromLane="1" toLane="1" via=":cB0_13_0" tl="cB0" linkIndex="13" dir="l" state="o"/>
    <connection from="rS1_cB0" to="cB0_rS1" fromLane="1" toLane="1" via=":cB0_14_0" tl="cB0" linkIndex="14" dir="t" state="o"/>
    <connection from="rS1_rS2" to="rS2_h4m" fromLane="0" toLane="0" via=":rS2_15_0" tl="rS2" linkIndex="15" dir="r" state="o"/>
    <connection from="rS1_rS2" to="rS2_rS3" fromLane="0" toLane="0" via=":rS2_16_0" tl="rS2" linkIndex="16" dir="s" state="o"/>
    <connection from="rS1_rS2" to="rS2_rS3" fromLane="1" toLane="1" via=":rS2_16_1" tl="rS2" linkIndex="17" dir="s" state="o"/>
    <connection from="rS1_rS2" to="rS2_cC0" fromLane="1" toLane="1" via=":rS2_18_0" tl="rS2" linkIndex="18" dir="l" state="o"/>
    <connection from="rS1_rS2" to="rS2_rS1" fromLane="1" toLane="1" via=":rS2_19_0" tl="rS2" linkIndex="19" dir="t" state="o"/>
    <connection from="rS1_rSW" to="rSW_rW1" fromLane="0" toLane="0" via=":rSW_4_0" tl="rSW" linkIndex="4" dir="r" state="O"/>
    <connection from="rS1_rSW" to="rSW_hdSW" fromLane="0" toLane="0" via=":rSW_5_0" tl="rSW" linkIndex="5" dir="l" state="o"/>
    <connection from="rS1_rSW" to="rSW_hdSW" fromLane="1" toLane="1" via=":rSW_5_1" tl="rSW" linkIndex="6" dir="l" state="o"/>
    <connection from="rS1_rSW" to="rSW_rS1" fromLane="1" toLane="1" via=":rSW_7_0" tl="rSW" linkIndex="7" dir="t" state="o"/>
    <connection from="rS2_cC0" to="cC0_cD0" fromLane="0" toLane="0" via=":cC0_10_0" tl="cC0" linkIndex="10" dir="r" state="O"/>
    <connection from="rS2_cC0" to="cC0_cC1" fromLane="0" toLane="0" via=":cC0_11_0" tl="cC0" linkIndex="11" dir="s" state="O"/>
    <connection from="rS2_cC0" to="cC0_cC1" fromLane="1" toLane="1" via=":cC0_11_1" tl="cC0" linkIndex="12" dir="s" state="O"/>
    <connection from="rS2_cC0" to="cC0_cB0" fromLane="1" toLane="1" via=":cC0_13_0" tl="cC0" linkIndex="13" dir="l" state="o"/>
    <connection from="rS2_cC0" to="cC0_rS2" fromLane="1" toLane="1" via=":cC0_14_0" tl="cC0" linkIndex="14" dir="t" state="o"/>
    <connection from="rS2_h4m" to="h4m_s4i" fromLane="0" toLane="0" via=":h4m_0_0" dir="s" state="M"/>
    <connection from="rS2_h4m" to="h4m_s4i" fromLane="1" toLane="1" via=":h4m_0_1" dir="s" state="M"/>
    <connection from="rS2_h4m" to="h4m_h4ma" fromLane="1" toLane="0" via=":h4m_2_0" dir="l" state="m"/>
    <connection from="rS2_h4m" to="h4m_rS2" fromLane="1" toLane="1" via=":h4m_3_0" dir="t" state="m"/>
    <connection from="rS2_rS1" to="rS1_cB0" fromLane="0" toLane="0" via=":rS1_4_0" tl="rS1" linkIndex="4" dir="r" state="O"/>
    <connection from="rS2_rS1" to="rS1_rSW" fromLane="0" toLane="0" via=":rS1_5_0" tl="rS1" linkIndex="5" dir="s" state="O"/>
    <connection from="rS2_rS1" to="rS1_rSW" fromLane="1" toLane="1" via=":rS1_5_1" tl="rS1" linkIndex="6" dir="s" state="O"/>
    <connection from="rS2_rS1" to="rS1_rS2" fromLane="1" toLane="1" via=":rS1_7_0" tl="rS1" linkIndex="7" dir="t" state="o"/>
    <connection from="rS2_rS3" to="rS3_rS4" fromLane="0" toLane="0" via=":rS3_8_0" tl="rS3" linkIndex="8" dir="s" state="O"/>
    <connection from="rS2_rS3" to="rS3_rS4" fromLane="1" toLane="1" via=":rS3_8_1" tl="rS3" linkIndex="9" dir="s" state="O"/>
    <connection from="rS2_rS3" to="rS3_cD0" fromLane="1" toLane="1" via=":rS3_10_0" tl="rS3" linkIndex="10" dir="l" state="o"/>
    <connection from="rS2_rS3" to="rS3_rS2" fromLane="1" toLane="1" via=":rS3_11_0" tl="rS3" linkIndex="11" dir="t" state="o"/>
    <connection from="rS3_cD0" to="cD0_cE0" fromLane="0" toLane="0" via=":cD0_10_0" tl="cD0" linkIndex="10" dir="r" state="O"/>
    <connection from="rS3_cD0" to="cD0_cD1" fromLane="0" toLane="0" via=":cD0_11_0" tl="cD0" linkIndex="11" dir="s" state="O"/>
    <connection from="rS3_cD0" to="cD0_cD1" fromLane="1" toLane="1" via=":cD0_11_1" tl="cD0" linkIndex="12" dir="s" state="O"/>
    <connection from="rS3_cD0" to="cD0_cC0" fromLane="1" toLane="1" via=":cD0_13_0" tl="cD0" linkIndex="13" dir="l" state="o"/>
    <connection from="rS3_cD0" to="cD0_rS3" fromLane="1" toLane="1" via=":cD0_14_0" tl="cD0" linkIndex="14" dir="t" state="o"/>
    <connection from="rS3_rS2" to="rS2_cC0" fromLane="0" toLane="0" via=":rS2_5_0" tl="rS2" linkIndex="5" dir="r" state="o"/>
    <connection from="rS3_rS2" to="rS2_rS1" fromLane="0" toLane="0" via=":rS2_6_0" tl="rS2" linkIndex="6" dir="s" state="o"/>
    <connection from="rS3_rS2" to="rS2_rS1" fromLane="1" toLane="1" via=":rS2_6_1" tl="rS2" linkIndex="7" dir="s" state="o"/>
    <connection from="rS3_rS2" to="rS2_h4m" fromLane="1" toLane="1" via=":rS2_8_0" tl="rS2" linkIndex="8" dir="l" state="o"/>
    <connection from="rS3_rS2" to="rS2_rS3" fromLane="1" toLane="1" via=":rS2_9_0" tl="rS2" linkIndex="9" dir="t" state="o"/>
    <connection from="rS3_rS4" to="rS4_rSE" fromLane="0" toLane="0" via=":rS4_8_0" tl="rS4" linkIndex="8" dir="s" state="O"/>
    <connection from="rS3_rS4" to="rS4_rSE" fromLane="1" toLane="1" via=":rS4_8_1" tl="rS4" linkIndex="9" dir="s" state="O"/>
    <connection from="rS3_rS4" to="rS4_cE0" fromLane="1" toLane="1" via=":rS4_10_0" tl="rS4" linkIndex="10" dir="l" state="o"/>
    <connection from="rS3_rS4" to="rS4_rS3" fromLane="1" toLane="1" via=":rS4_11_0" tl="rS4" linkIndex="11" dir="t" state="o"/>
    <connection from="rS4_cE0" to="cE0_cF0" fromLane="0" toLane="0" via=":cE0_10_0" tl="cE0" linkIndex="10" dir="r" state="O"/>
    <connection from="rS4_cE0" to="cE0_cE1" fromLane="0" toLane="0" via=":cE0_11_0" tl="cE0" linkIndex="11" dir="s" state="O"/>
    <connection from="rS4_cE0" to="cE0_cE1" fromLane="1" toLane="1" via=":cE0_11_1" tl="cE0" linkIndex="12" dir="s" state="O"/>
    <connection from="rS4_cE0" to="cE0_cD0" fromLane="1" toLane="1" via=":cE0_13_0" tl="cE0" linkIndex="13" dir="l" state="o"/>
    <connection from="rS4_cE0" to="cE0_rS4" fromLane="1" toLane="1" via=":cE0_14_0" tl="cE0" linkIndex="14" dir="t" state="o"/>
    <connection from="rS4_rS3" to="rS3_cD0" fromLane="0" toLane="0" via=":rS3_4_0" tl="rS3" linkIndex="4" dir="r" state="O"/>
    <connection from="rS4_rS3" to="rS3_rS2" fromLane="0" toLane="0" via=":rS3_5_0" tl="rS3" linkIndex="5" dir="s" state="O"/>
    <connection from="rS4_rS3" to="rS3_rS2" fromLane="1" toLane="1" via=":rS3_5_1" tl="rS3" linkIndex="6" dir="s" state="O"/>
    <connection from="rS4_rS3" to="rS3_rS4" fromLane="1" toLane="1" via=":rS3_7_0" tl="rS3" linkIndex="7" dir="t" state="o"/>
    <connection from="rS4_rSE" to="rSE_hdSE" fromLane="0" toLane="0" via=":rSE_8_0" tl="rSE" linkIndex="8" dir="r" state="o"/>
    <connection from="rS4_rSE" to="rSE_hdSE" fromLane="1" toLane="1" via=":rSE_8_1" tl="rSE" linkIndex="9" dir="r" state="o"/>
    <connection from="rS4_rSE" to="rSE_rE1" fromLane="1" toLane="1" via=":rSE_10_0" tl="rSE" linkIndex="10" dir="l" state="o"/>
    <connection from="rS4_rSE" to="rSE_rS4" fromLane="1" toLane="1" via=":rSE_11_0" tl="rSE" linkIndex="11" dir="t" state="o"/>
    <connection from="rSE_hdSE" to="hdSE_hdSEa" fromLane="0" toLane="0" via=":hdSE_2_0" dir="s" state="M"/>
    <connection from="rSE_rE1" to="rE1_rE2" fromLane="0" toLane="0" via=":rE1_4_0" tl="rE1" linkIndex="4" dir="s" state="O"/>
    <connection from="rSE_rE1" to="rE1_rE2" fromLane="1" toLane="1" via=":rE1_4_1" tl="rE1" linkIndex="5" dir="s" state="O"/>
    <connection from="rSE_rE1" to="rE1_cF1" fromLane="1" toLane="1" via=":rE1_6_0" tl="rE1" linkIndex="6" dir="l" state="o"/>
    <connection from="rSE_rE1" to="rE1_rSE" fromLane="1" toLane="1" via=":rE1_7_0" tl="rE1" linkIndex="7" dir="t" state="o"/>
    <connection from="rSE_rS4" to="rS4_cE0" fromLane="0" toLane="0" via=":rS4_4_0" tl="rS4" linkIndex="4" dir="r" state="O"/>
    <connection from="rSE_rS4" to="rS4_rS3" fromLane="0" toLane="0" via=":rS4_5_0" tl="rS4" linkIndex="5" dir="s" state="O"/>
    <connection from="rSE_rS4" to="rS4_rS3" fromLane="1" toLane="1" via=":rS4_5_1" tl="rS4" linkIndex="6" dir="s" state="O"/>
    <connection from="rSE_rS4" to="rS4_rSE" fromLane="1" toLane="1" via=":rS4_7_0" tl="rS4" linkIndex="7" dir="t" state="o"/>
    <connection from="rSW_hdSW" to="hdSW_hdSWa" fromLane="0" toLane="0" via=":hdSW_0_0" dir="s" state="M"/>
    <connection from="rSW_rS1" to="rS1_rS2" fromLane="0" toLane="0" via=":rS1_8_0" tl="rS1" linkIndex="8" dir="s" state="O"/>
    <connection from="rSW_rS1" to="rS1_rS2" fromLane="1" toLane="1" via=":rS1_8_1" tl="rS1" linkIndex="9" dir="s" state="O"/>
    <connection from="rSW_rS1" to="rS1_cB0" fromLane="1" toLane="1" via=":rS1_10_0" tl="rS1" linkIndex="10" dir="l" state="o"/>
    <connection from="rSW_rS1" to="rS1_rSW" fromLane="1" toLane="1" via=":rS1_11_0" tl="rS1" linkIndex="11" dir="t" state="o"/>
    <connection from="rSW_rW1" to="rW1_cA1" fromLane="0" toLane="0" via=":rW1_8_0" tl="rW1" linkIndex="8" dir="r" state="O"/>
    <connection from="rSW_rW1" to="rW1_rW2" fromLane="0" toLane="0" via=":rW1_9_0" tl="rW1" linkIndex="9" dir="s" state="O"/>
    <connection from="rSW_rW1" to="rW1_rW2" fromLane="1" toLane="1" via=":rW1_9_1" tl="rW1" linkIndex="10" dir="s" state="O"/>
    <connection from="rSW_rW1" to="rW1_rSW" fromLane="1" toLane="1" via=":rW1_11_0" tl="rW1" linkIndex="11" dir="t" state="o"/>
    <connection from="rW1_cA1" to="cA1_cA0" fromLane="0" toLane="0" via=":cA1_15_0" tl="cA1" linkIndex="15" dir="r" state="o"/>
    <connection from="rW1_cA1" to="cA1_cB1" fromLane="0" toLane="0" via=":cA1_16_0" tl="cA1" linkIndex="16" dir="s" state="o"/>
    <connection from="rW1_cA1" to="cA1_cB1" fromLane="1" toLane="1" via=":cA1_16_1" tl="cA1" linkIndex="17" dir="s" state="o"/>
    <connection from="rW1_cA1" to="cA1_cA2" fromLane="1" toLane="1" via=":cA1_18_0" tl="cA1" linkIndex="18" dir="l" state="o"/>
    <connection from="rW1_cA1" to="cA1_rW1" fromLane="1" toLane="1" via=":cA1_19_0" tl="cA1" linkIndex="19" dir="t" state="o"/>
    <connection from="rW1_rSW" to="rSW_hdSW" fromLane="0" toLane="0" via=":rSW_0_0" tl="rSW" linkIndex="0" dir="r" state="O"/>
    <connection from="rW1_rSW" to="rSW_hdSW" fromLane="1" toLane="1" via=":rSW_0_1" tl="rSW" linkIndex="1" dir="r" state="O"/>
    <connection from="rW1_rSW" to="rSW_rS1" fromLane="1" toLane="1" via=":rSW_2_0" tl="rSW" linkIndex="2" dir="l" state="o"/>
    <connection from="rW1_rSW" to="rSW_rW1" fromLane="1" toLane="1" via=":rSW_3_0" tl="rSW" linkIndex="3" dir="t" state="o"/>
    <connection from="rW1_rW2" to="rW2_cA2" fromLane="0" toLane="0" via=":rW2_10_0" tl="rW2" linkIndex="10" dir="r" state="o"/>
    <connection from="rW1_rW2" to="rW2_rW3" fromLane="0" toLane="0" via=":rW2_11_0" tl="rW2" linkIndex="11" dir="s" state="o"/>
    <connection from="rW1_rW2" to="rW2_rW3" fromLane="1" toLane="1" via=":rW2_11_1" tl="rW2" linkIndex="12" dir="s" state="o"/>
    <connection from="rW1_rW2" to="rW2_h1m" fromLane="1" toLane="1" via=":rW2_13_0" tl="rW2" linkIndex="13" dir="l" state="o"/>
    <connection from="rW1_rW2" to="rW2_rW1" fromLane="1" toLane="1" via=":rW2_14_0" tl="rW2" linkIndex="14" dir="t" state="o"/>
    <connection from="rW2_cA2" to="cA2_cA1" fromLane="0" toLane="0" via=":cA2_15_0" tl="cA2" linkIndex="15" dir="r" state="o"/>
    <connection from="rW2_cA2" to="cA2_cB2" fromLane="0" toLane="0" via=":cA2_16_0" tl="cA2" linkIndex="16" dir="s" state="o"/>
    <connection from="rW2_cA2" to="cA2_cB2" fromLane="1" toLane="1" via=":cA2_16_1" tl="cA2" linkIndex="17" dir="s" state="o"/>
    <connection from="rW2_cA2" to="cA2_cA3" fromLane="1" toLane="1" via=":cA2_18_0" tl="cA2" linkIndex="18" dir="l" state="o"/>
    <connection from="rW2_cA2" to="cA2_rW2" fromLane="1" toLane="1" via=":cA2_19_0" tl="cA2" linkIndex="19" dir="t" state="o"/>
    <connection from="rW2_h1m" to="h1m_s1i" fromLane="0" toLane="0" via=":h1m_0_0" dir="s" state="M"/>
    <connection from="rW2_h1m" to="h1m_s1i" fromLane="1" toLane="1" via=":h1m_0_1" dir="s" state="M"/>
    <connection from="rW2_h1m" to="h1m_h1ma" fromLane="1" toLane="0" via=":h1m_2_0" dir="l" state="m"/>
    <connection from="rW2_h1m" to="h1m_rW2" fromLane="1" toLane="1" via=":h1m_3_0" dir="t" state="m"/>
    <connection from="rW2_rW1" to="rW1_rSW" fromLane="0" toLane="0" via=":rW1_0_0" tl="rW1" linkIndex="0" dir="s" state="O"/>
    <connection from="rW2_rW1" to="rW1_rSW" fromLane="1" toLane="1" via=":rW1_0_1" tl="rW1" linkIndex="1" dir="s" state="O"/>
    <connection from="rW2_rW1" to="rW1_cA1" fromLane="1" toLane="1" via=":rW1_2_0" tl="rW1" linkIndex="2" dir="l" state="o"/>
    <connection from="rW2_rW1" to="rW1_rW2" fromLane="1" toLane="1" via=":rW1_3_0" tl="rW1" linkIndex="3" dir="t" state="o"/>
    <connection from="rW2_rW3" to="rW3_cA3" fromLane="0" toLane="0" via=":rW3_8_0" tl="rW3" linkIndex="8" dir="r" state="O"/>
    <connection from="rW2_rW3" to="rW3_rW4" fromLane="0" toLane="0" via=":rW3_9_0" tl="rW3" linkIndex="9" dir="s" state="O"/>
    <connection from="rW2_rW3" to="rW3_rW4" fromLane="1" toLane="1" via=":rW3_9_1" tl="rW3" linkIndex="10" dir="s" state="O"/>
    <connection from="rW2_rW3" to="rW3_rW2" fromLane="1" toLane="1" via=":rW3_11_0" tl="rW3" linkIndex="11" dir="t" state="o"/>
    <connection from="rW3_cA3" to="cA3_cA2" fromLane="0" toLane="0" via=":cA3_15_0" tl="cA3" linkIndex="15" dir="r" state="o"/>
    <connection from="rW3_cA3" to="cA3_cB3" fromLane="0" toLane="0" via=":cA3_16_0" tl="cA3" linkIndex="16" dir="s" state="o"/>
    <connection from="rW3_cA3" to="cA3_cB3" fromLane="1" toLane="1" via=":cA3_16_1" tl="cA3" linkIndex="17" dir="s" state="o"/>
    <connection from="rW3_cA3" to="cA3_cA4" fromLane="1" toLane="1" via=":cA3_18_0" tl="cA3" linkIndex="18" dir="l" state="o"/>
    <connection from="rW3_cA3" to="cA3_rW3" fromLane="1" toLane="1" via=":cA3_19_0" tl="cA3" linkIndex="19" dir="t" state="o"/>
    <connection from="rW3_rW2" to="rW2_h1m" fromLane="0" toLane="0" via=":rW2_0_0" tl="rW2" linkIndex="0" dir="r" state="o"/>
    <connection from="rW3_rW2" to="rW2_rW1" fromLane="0" toLane="0" via=":rW2_1_0" tl="rW2" linkIndex="1" dir="s" state="o"/>
    <connection from="rW3_rW2" to="rW2_rW1" fromLane="1" toLane="1" via=":rW2_1_1" tl="rW2" linkIndex="2" dir="s" state="o"/>
    <connection from="rW3_rW2" to="rW2_cA2" fromLane="1" toLane="1" via=":rW2_3_0" tl="rW2" linkIndex="3" dir="l" state="o"/>
    <connection from="rW3_rW2" to="rW2_rW3" fromLane="1" toLane="1" via=":rW2_4_0" tl="rW2" linkIndex="4" dir="t" state="o"/>
    <connection from="rW3_rW4" to="rW4_cA4" fromLane="0" toLane="0" via=":rW4_8_0" tl="rW4" linkIndex="8" dir="r" state="O"/>
    <connection from="rW3_rW4" to="rW4_rNW" fromLane="0" toLane="0" via=":rW4_9_0" tl="rW4" linkIndex="9" dir="s" state="O"/>
    <connection from="rW3_rW4" to="rW4_rNW" fromLane="1" toLane="1" via=":rW4_9_1" tl="rW4" linkIndex="10" dir="s" state="O"/>
    <connection from="rW3_rW4" to="rW4_rW3" fromLane="1" toLane="1" via=":rW4_11_0" tl="rW4" linkIndex="11" dir="t" state="o"/>
    <connection from="rW4_cA4" to="cA4_cA3" fromLane="0" toLane="0" via=":cA4_15_0" tl="cA4" linkIndex="15" dir="r" state="o"/>
    <connection from="rW4_cA4" to="cA4_cB4" fromLane="0" toLane="0" via=":cA4_16_0" tl="cA4" linkIndex="16" dir="s" state="o"/>
    <connection from="rW4_cA4" to="cA4_cB4" fromLane="1" toLane="1" via=":cA4_16_1" tl="cA4" linkIndex="17" dir="s" state="o"/>
    <connection from="rW4_cA4" to="cA4_cA5" fromLane="1" toLane="1" via=":cA4_18_0" tl="cA4" linkIndex="18" dir="l" state="o"/>
    <connection from="rW4_cA4" to="cA4_rW4" fromLane="1" toLane="1" via=":cA4_19_0" tl="cA4" linkIndex="19" dir="t" state="o"/>
    <connection from="rW4_rNW" to="rNW_rN1" fromLane="0" toLane="0" via=":rNW_4_0" tl="rNW" linkIndex="4" dir="r" state="O"/>
    <connection from="rW4_rNW" to="rNW_hdNW" fromLane="0" toLane="0" via=":rNW_5_0" tl="rNW" linkIndex="5" dir="l" state="o"/>
    <connection from="rW4_rNW" to="rNW_hdNW" fromLane="1" toLane="1" via=":rNW_5_1" tl="rNW" linkIndex="6" dir="l" state="o"/>
    <connection from="rW4_rNW" to="rNW_rW4" fromLane="1" toLane="1" via=":rNW_7_0" tl="rNW" linkIndex="7" dir="t" state="o"/>
    <connection from="rW4_rW3" to="rW3_rW2" fromLane="0" toLane="0" via=":rW3_0_0" tl="rW3" linkIndex="0" dir="s" state="O"/>
    <connection from="rW4_rW3" to="rW3_rW2" fromLane="1" toLane="1" via=":rW3_0_1" tl="rW3" linkIndex="1" dir="s" state="O"/>
    <connection from="rW4_rW3" to="rW3_cA3" fromLane="1" toLane="1" via=":rW3_2_0" tl="rW3" linkIndex="2" dir="l" state="o"/>
    <connection from="rW4_rW3" to="rW3_rW4" fromLane="1" toLane="1" via=":rW3_3_0" tl="rW3" linkIndex="3" dir="t" state="o"/>
    <connection from="s1i_h1m" to="h1m_h1ma" fromLane="0" toLane="0" via=":h1m_7_0" dir="r" state="M"/>
    <connection from="s1i_h1m" to="h1m_rW2" fromLane="0" toLane="0" via=":h1m_8_0" dir="s" state="M"/>
    <connection from="s1i_h1m" to="h1m_rW2" fromLane="1" toLane="1" via=":h1m_8_1" dir="s" state="M"/>
    <connection from="s1i_h1m" to="h1m_s1i" fromLane="1" toLane="1" via=":h1m_10_0" dir="t" state="m"/>
    <connection from="s1i_s1o" to="s1o_s1ol1a" fromLane="0" toLane="0" via=":s1o_0_0" dir="r" state="M"/>
    <connection from="s1i_s1o" to="s1o_h1f" fromLane="0" toLane="0" via=":s1o_1_0" dir="s" state="M"/>
    <connection from="s1i_s1o" to="s1o_h1f" fromLane="1" toLane="1" via=":s1o_1_1" dir="s" state="M"/>
    <connection from="s1i_s1o" to="s1o_s1ol0a" fromLane="1" toLane="0" via=":s1o_3_0" dir="l" state="m"/>
    <connection from="s1i_s1o" to="s1o_s1i" fromLane="1" toLane="1" via=":s1o_4_0" dir="t" state="m"/>
    <connection from="s1o_h1f" to="h1f_h1fa" fromLane="0" toLane="0" via=":h1f_0_0" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_h1m" fromLane="0" toLane="0" via=":s1i_5_0" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_h1m" fromLane="1" toLane="1" via=":s1i_5_1" dir="s" state="M"/>
    <connection from="s1o_s1i" to="s1i_s1o" fromLane="1" toLane="1" via=":s1i_7_0" dir="t" state="m"/>
    <connection from="s1o_s1ol0a" to="s1ol0a_s1ol0b" fromLane="0" toLane="0" via=":s1ol0a_0_0" dir="l" state="M"/>
    <connection from="s1o_s1ol1a" to="s1ol1a_s1ol1b" fromLane="0" toLane="0" via=":s1ol1a_0_0" dir="r" state="M"/>
    <connection from="s1ol0a_s1ol0b" to="s1ol0b_s1i" fromLane="0" toLane="0" via=":s1ol0b_0_0" dir="l" state="M"/>
    <connection from="s1ol0b_s1i" to="s1i_h1m" fromLane="0" toLane="0" via=":s1i_3_0" dir="r" state="m"/>
    <connection from="s1ol0b_s1i" to="s1i_s1o" fromLane="0" toLane="1" via=":s1i_4_0" dir="l" state="m"/>
    <connection from="s1ol1a_s1ol1b" to="s1ol1b_s1i" fromLane="0" toLane="0" via=":s1ol1b_0_0" dir="r" state="M"/>
    <connection from="s1ol1b_s1i" to="s1i_s1o" fromLane="0" toLane="0" via=":s1i_8_0" dir="r" state="m"/>
    <connection from="s1ol1b_s1i" to="s1i_h1m" fromLane="0" toLane="1" via=":s1i_9_0" dir="l" state="m"/>
    <connection from="s2i_h2m" to="h2m_h2ma" fromLane="0" toLane="0" via=":h2m_3_0" dir="r" state="M"/>
    <connection from="s2i_h2m" to="h2m_rE3" fromLane="0" toLane="0" via=":h2m_4_0" dir="s" state="M"/>
    <connection from="s2i_h2m" to="h2m_rE3" fromLane="1" toLane="1" via=":h2m_4_1" dir="s" state="M"/>
    <connection from="s2i_h2m" to="h2m_s2i" fromLane="1" toLane="1" via=":h2m_6_0" dir="t" state="m"/>
    <connection from="s2i_s2o" to="s2o_s2ol1a" fromLane="0" toLane="0" via=":s2o_5_0" dir="r" state="M"/>
    <connection from="s2i_s2o" to="s2o_h2f" fromLane="0" toLane="0" via=":s2o_6_0" dir="s" state="M"/>
    <connection from="s2i_s2o" to="s2o_h2f" fromLane="1" toLane="1" via=":s2o_6_1" dir="s" state="M"/>
    <connection from="s2i_s2o" to="s2o_s2ol0a" fromLane="1" toLane="0" via=":s2o_8_0" dir="l" state="m"/>
    <connection from="s2i_s2o" to="s2o_s2i" fromLane="1" toLane="1" via=":s2o_9_0" dir="t" state="m"/>
    <connection from="s2o_h2f" to="h2f_h2fa" fromLane="0" toLane="0" via=":h2f_2_0" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_h2m" fromLane="0" toLane="0" via=":s2i_2_0" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_h2m" fromLane="1" toLane="1" via=":s2i_2_1" dir="s" state="M"/>
    <connection from="s2o_s2i" to="s2i_s2o" fromLane="1" toLane="1" via=":s2i_4_0" dir="t" state="m"/>
    <connection from="s2o_s2ol0a" to="s2ol0a_s2ol0b" fromLane="0" toLane="0" via=":s2ol0a_0_0" dir="l" state="M"/>
    <connection from="s2o_s2ol1a" to="s2ol1a_s2ol1b" fromLane="0" toLane="0" via=":s2ol1a_0_0" dir="r" state="M"/>
    <connection from="s2ol0a_s2ol0b" to="s2ol0b_s2i" fromLane="0" toLane="0" via=":s2ol0b_0_0" dir="l" state="M"/>
    <connection from="s2ol0b_s2i" to="s2i_h2m" fromLane="0" toLane="0" via=":s2i_0_0" dir="r" state="m"/>
    <connection from="s2ol0b_s2i" to="s2i_s2o" fromLane="0" toLane="1" via=":s2i_1_0" dir="l" state="m"/>
    <connection from="s2ol1a_s2ol1b" to="s2ol1b_s2i" fromLane="0" toLane="0" via=":s2ol1b_0_0" dir="r" state="M"/>
    <connection from="s2ol1b_s2i" to="s2i_s2o" fromLane="0" toLane="0" via=":s2i_5_0" dir="r" state="m"/>
    <connection from="s2ol1b_s2i" to="s2i_h2m" fromLane="0" toLane="1" via=":s2i_6_0" dir="l" state="m"/>
    <connection from="s3i_h3m" to="h3m_h3ma" fromLane="0" toLane="0" via=":h3m_0_0" dir="r" state="M"/>
    <connection from="s3i_h3m" to="h3m_rN3" fromLane="0" toLane="0" via=":h3m_1_0" dir="s" state="M"/>
    <connection from="s3i_h3m" to="h3m_rN3" fromLane="1" toLane="1" via=":h3m_1_1" dir="s" state="M"/>
    <connection from="s3i_h3m" to="h3m_s3i" fromLane="1" toLane="1" via=":h3m_3_0" dir="t" state="m"/>
    <connection from="s3i_s3o" to="s3o_s3ol1a" fromLane="0" toLane="0" via=":s3o_5_0" dir="r" state="M"/>
    <connection from="s3i_s3o" to="s3o_h3f" fromLane="0" toLane="0" via=":s3o_6_0" dir="s" state="M"/>
    <connection from="s3i_s3o" to="s3o_h3f" fromLane="1" toLane="1" via=":s3o_6_1" dir="s" state="M"/>
    <connection from="s3i_s3o" to="s3o_s3ol0a" fromLane="1" toLane="0" via=":s3o_8_0" dir="l" state="m"/>
    <connection from="s3i_s3o" to="s3o_s3i" fromLane="1" toLane="1" via=":s3o_9_0" dir="t" state="m"/>
    <connection from="s3o_h3f" to="h3f_h3fa" fromLane="0" toLane="0" via=":h3f_2_0" dir="s" state="M"/>
    <connection from="s3o_s3i" to="s3i_h3m" fromLane="0" toLane="0" via=":s3i_0_0" dir="s" state="M"/>
    <connection from="s3o_s3i" to="s3i_h3m" fromLane="1" toLane="1" via=":s3i_0_1" dir="s" state="M"/>
    <connection from="s3o_s3i" to="s3i_s3o" fromLane="1" toLane="1" via=":s3i_2_0" dir="t" state="m"/>
    <connection from="s3o_s3ol0a" to="s3ol0a_s3ol0b" fromLane="0" toLane="0" via=":s3ol0a_0_0" dir="l" state="M"/>
    <connection from="s3o_s3ol1a" to="s3ol1a_s3ol1b" fromLane="0" toLane="0" via=":s3ol1a_0_0" dir="r" state="M"/>
    <connection from="s3ol0a_s3ol0b" to="s3ol0b_s3i" fromLane="0" toLane="0" via=":s3ol0b_0_0" dir="l" state="M"/>
    <connection from="s3ol0b_s3i" to="s3i_h3m" fromLane="0" toLane="0" via=":s3i_8_0" dir="r" state="m"/>
    <connection from="s3ol0b_s3i" to="s3i_s3o" fromLane="0" toLane="1" via=":s3i_9_0" dir="l" state="m"/>
    <connection from="s3ol1a_s3ol1b" to="s3ol1b_s3i" fromLane="0" toLane="0" via=":s3ol1b_0_0" dir="r" state="M"/>
    <connection from="s3ol1b_s3i" to="s3i_s3o" fromLane="0" toLane="0" via=":s3i_3_0" dir="r" state="m"/>
    <connection from="s3ol1b_s3i" to="s3i_h3m" fromLane="0" toLane="1" via=":s3i_4_0" dir="l" state="m"/>
    <connection from="s4i_h4m" to="h4m_h4ma" fromLane="0" toLane="0" via=":h4m_7_0" dir="r" state="M"/>
    <connection from="s4i_h4m" to="h4m_rS2" fromLane="0" toLane="0" via=":h4m_8_0" dir="s" state="M"/>
    <connection from="s4i_h4m" to="h4m_rS2" fromLane="1" toLane="1" via=":h4m_8_1" dir="s" state="M"/>
    <connection from="s4i_h4m" to="h4m_s4i" fromLane="1" toLane="1" via=":h4m_10_0" dir="t" state="m"/>
    <connection from="s4i_s4o" to="s4o_s4ol1a" fromLane="0" toLane="0" via=":s4o_0_0" dir="r" state="M"/>
    <connection from="s4i_s4o" to="s4o_h4f" fromLane="0" toLane="0" via=":s4o_1_0" dir="s" state="M"/>
    <connection from="s4i_s4o" to="s4o_h4f" fromLane="1" toLane="1" via=":s4o_1_1" dir="s" state="M"/>
    <connection from="s4i_s4o" to="s4o_s4ol0a" fromLane="1" toLane="0" via=":s4o_3_0" dir="l" state="m"/>
    <connection from="s4i_s4o" to="s4o_s4i" fromLane="1" toLane="1" via=":s4o_4_0" dir="t" state="m"/>
    <connection from="s4o_h4f" to="h4f_h4fa" fromLane="0" toLane="0" via=":h4f_0_0" dir="s" state="M"/>
    <connection from="s4o_s4i" to="s4i_h4m" fromLane="0" toLane="0" via=":s4i_5_0" dir="s" state="M"/>
    <connection from="s4o_s4i" to="s4i_h4m" fromLane="1" toLane="1" via=":s4i_5_1" dir="s" state="M"/>
    <connection from="s4o_s4i" to="s4i_s4o" fromLane="1" toLane="1" via=":s4i_7_0" dir="t" state="m"/>
    <connection from="s4o_s4ol0a" to="s4ol0a_s4ol0b" fromLane="0" toLane="0" via=":s4ol0a_0_0" dir="l" state="M"/>
    <connection from="s4o_s4ol1a" to="s4ol1a_s4ol1b" fromLane="0" toLane="0" via=":s4ol1a_0_0" dir="r" state="M"/>
    <connection from="s4ol0a_s4ol0b" to="s4ol0b_s4i" fromLane="0" toLane="0" via=":s4ol0b_0_0" dir="l" state="M"/>
    <connection from="s4ol0b_s4i" to="s4i_h4m" fromLane="0" toLane="0" via=":s4i_3_0" dir="r" state="m"/>
    <connection from="s4ol0b_s4i" to="s4i_s4o" fromLane="0" toLane="1" via=":s4i_4_0" dir="l" state="m"/>
    <connection from="s4ol1a_s4ol1b" to="s4ol1b_s4i" fromLane="0" toLane="0" via=":s4ol1b_0_0" dir="r" state="M"/>
    <connection from="s4ol1b_s4i" to="s4i_s4o" fromLane="0" toLane="0" via=":s4i_8_0" dir="r" state="m"/>
    <connection from="s4ol1b_s4i" to="s4i_h4m" fromLane="0" toLane="1" via=":s4i_9_0" dir="l" state="m"/>

    <connection from=":cA0_0" to="cA0_cB0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cA0_0" to="cA0_cB0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cA0_2" to="cA0_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA0_2" to="cA0_cA1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cA1_0" to="cA1_rW1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_1" to="cA1_cA0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_1" to="cA1_cA0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_3" to="cA1_cB1" fromLane="0" toLane="1" via=":cA1_20_0" dir="l" state="m"/>
    <connection from=":cA1_20" to="cA1_cB1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_4" to="cA1_cA2" fromLane="0" toLane="1" via=":cA1_21_0" dir="t" state="m"/>
    <connection from=":cA1_21" to="cA1_cA2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_5" to="cA1_cA2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_6" to="cA1_rW1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_6" to="cA1_rW1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_8" to="cA1_cA0" fromLane="0" toLane="1" via=":cA1_22_0" dir="l" state="m"/>
    <connection from=":cA1_22" to="cA1_cA0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_9" to="cA1_cB1" fromLane="0" toLane="1" via=":cA1_23_0" dir="t" state="m"/>
    <connection from=":cA1_23" to="cA1_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_10" to="cA1_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_11" to="cA1_cA2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_11" to="cA1_cA2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_13" to="cA1_rW1" fromLane="0" toLane="1" via=":cA1_24_0" dir="l" state="m"/>
    <connection from=":cA1_24" to="cA1_rW1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_14" to="cA1_cA0" fromLane="0" toLane="1" via=":cA1_25_0" dir="t" state="m"/>
    <connection from=":cA1_25" to="cA1_cA0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA1_15" to="cA1_cA0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA1_16" to="cA1_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA1_16" to="cA1_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA1_18" to="cA1_cA2" fromLane="0" toLane="1" via=":cA1_26_0" dir="l" state="m"/>
    <connection from=":cA1_26" to="cA1_cA2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA1_19" to="cA1_rW1" fromLane="0" toLane="1" via=":cA1_27_0" dir="t" state="m"/>
    <connection from=":cA1_27" to="cA1_rW1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_0" to="cA2_rW2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_1" to="cA2_cA1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_1" to="cA2_cA1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_3" to="cA2_cB2" fromLane="0" toLane="1" via=":cA2_20_0" dir="l" state="m"/>
    <connection from=":cA2_20" to="cA2_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_4" to="cA2_cA3" fromLane="0" toLane="1" via=":cA2_21_0" dir="t" state="m"/>
    <connection from=":cA2_21" to="cA2_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_5" to="cA2_cA3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_6" to="cA2_rW2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_6" to="cA2_rW2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_8" to="cA2_cA1" fromLane="0" toLane="1" via=":cA2_22_0" dir="l" state="m"/>
    <connection from=":cA2_22" to="cA2_cA1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_9" to="cA2_cB2" fromLane="0" toLane="1" via=":cA2_23_0" dir="t" state="m"/>
    <connection from=":cA2_23" to="cA2_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_10" to="cA2_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_11" to="cA2_cA3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_11" to="cA2_cA3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_13" to="cA2_rW2" fromLane="0" toLane="1" via=":cA2_24_0" dir="l" state="m"/>
    <connection from=":cA2_24" to="cA2_rW2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_14" to="cA2_cA1" fromLane="0" toLane="1" via=":cA2_25_0" dir="t" state="m"/>
    <connection from=":cA2_25" to="cA2_cA1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA2_15" to="cA2_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA2_16" to="cA2_cB2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA2_16" to="cA2_cB2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA2_18" to="cA2_cA3" fromLane="0" toLane="1" via=":cA2_26_0" dir="l" state="m"/>
    <connection from=":cA2_26" to="cA2_cA3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA2_19" to="cA2_rW2" fromLane="0" toLane="1" via=":cA2_27_0" dir="t" state="m"/>
    <connection from=":cA2_27" to="cA2_rW2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA3_0" to="cA3_rW3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA3_1" to="cA3_cA2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA3_1" to="cA3_cA2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA3_3" to="cA3_cB3" fromLane="0" toLane="1" via=":cA3_20_0" dir="l" state="m"/>
    <connection from=":cA3_20" to="cA3_cB3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA3_4" to="cA3_cA4" fromLane="0" toLane="1" via=":cA3_21_0" dir="t" state="m"/>
    <connection from=":cA3_21" to="cA3_cA4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA3_5" to="cA3_cA4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA3_6" to="cA3_rW3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA3_6" to="cA3_rW3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA3_8" to="cA3_cA2" fromLane="0" toLane="1" via=":cA3_22_0" dir="l" state="m"/>
    <connection from=":cA3_22" to="cA3_cA2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA3_9" to="cA3_cB3" fromLane="0" toLane="1" via=":cA3_23_0" dir="t" state="m"/>
    <connection from=":cA3_23" to="cA3_cB3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA3_10" to="cA3_cB3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA3_11" to="cA3_cA4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA3_11" to="cA3_cA4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA3_13" to="cA3_rW3" fromLane="0" toLane="1" via=":cA3_24_0" dir="l" state="m"/>
    <connection from=":cA3_24" to="cA3_rW3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA3_14" to="cA3_cA2" fromLane="0" toLane="1" via=":cA3_25_0" dir="t" state="m"/>
    <connection from=":cA3_25" to="cA3_cA2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA3_15" to="cA3_cA2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA3_16" to="cA3_cB3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA3_16" to="cA3_cB3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA3_18" to="cA3_cA4" fromLane="0" toLane="1" via=":cA3_26_0" dir="l" state="m"/>
    <connection from=":cA3_26" to="cA3_cA4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA3_19" to="cA3_rW3" fromLane="0" toLane="1" via=":cA3_27_0" dir="t" state="m"/>
    <connection from=":cA3_27" to="cA3_rW3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA4_0" to="cA4_rW4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA4_1" to="cA4_cA3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA4_1" to="cA4_cA3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA4_3" to="cA4_cB4" fromLane="0" toLane="1" via=":cA4_20_0" dir="l" state="m"/>
    <connection from=":cA4_20" to="cA4_cB4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA4_4" to="cA4_cA5" fromLane="0" toLane="1" via=":cA4_21_0" dir="t" state="m"/>
    <connection from=":cA4_21" to="cA4_cA5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA4_5" to="cA4_cA5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA4_6" to="cA4_rW4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA4_6" to="cA4_rW4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA4_8" to="cA4_cA3" fromLane="0" toLane="1" via=":cA4_22_0" dir="l" state="m"/>
    <connection from=":cA4_22" to="cA4_cA3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA4_9" to="cA4_cB4" fromLane="0" toLane="1" via=":cA4_23_0" dir="t" state="m"/>
    <connection from=":cA4_23" to="cA4_cB4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA4_10" to="cA4_cB4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA4_11" to="cA4_cA5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA4_11" to="cA4_cA5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA4_13" to="cA4_rW4" fromLane="0" toLane="1" via=":cA4_24_0" dir="l" state="m"/>
    <connection from=":cA4_24" to="cA4_rW4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA4_14" to="cA4_cA3" fromLane="0" toLane="1" via=":cA4_25_0" dir="t" state="m"/>
    <connection from=":cA4_25" to="cA4_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA4_15" to="cA4_cA3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA4_16" to="cA4_cB4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cA4_16" to="cA4_cB4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cA4_18" to="cA4_cA5" fromLane="0" toLane="1" via=":cA4_26_0" dir="l" state="m"/>
    <connection from=":cA4_26" to="cA4_cA5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cA4_19" to="cA4_rW4" fromLane="0" toLane="1" via=":cA4_27_0" dir="t" state="m"/>
    <connection from=":cA4_27" to="cA4_rW4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cA5_0" to="cA5_cA4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cA5_0" to="cA5_cA4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cA5_2" to="cA5_cB5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cA5_2" to="cA5_cB5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cB0_0" to="cB0_cA0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_1" to="cB0_rS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_1" to="cB0_rS1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_3" to="cB0_cC0" fromLane="0" toLane="1" via=":cB0_20_0" dir="l" state="m"/>
    <connection from=":cB0_20" to="cB0_cC0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_4" to="cB0_cB1" fromLane="0" toLane="1" via=":cB0_21_0" dir="t" state="m"/>
    <connection from=":cB0_21" to="cB0_cB1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_5" to="cB0_cB1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_6" to="cB0_cA0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_6" to="cB0_cA0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_8" to="cB0_rS1" fromLane="0" toLane="1" via=":cB0_22_0" dir="l" state="m"/>
    <connection from=":cB0_22" to="cB0_rS1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_9" to="cB0_cC0" fromLane="0" toLane="1" via=":cB0_23_0" dir="t" state="m"/>
    <connection from=":cB0_23" to="cB0_cC0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_10" to="cB0_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB0_11" to="cB0_cB1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB0_11" to="cB0_cB1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB0_13" to="cB0_cA0" fromLane="0" toLane="1" via=":cB0_24_0" dir="l" state="m"/>
    <connection from=":cB0_24" to="cB0_cA0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB0_14" to="cB0_rS1" fromLane="0" toLane="1" via=":cB0_25_0" dir="t" state="m"/>
    <connection from=":cB0_25" to="cB0_rS1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB0_15" to="cB0_rS1" fromLane="0" toLane="0" dir="r" state="M"/>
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
    <connection from=":cB3_0" to="cB3_cA3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_1" to="cB3_cB2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_1" to="cB3_cB2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_3" to="cB3_cC3" fromLane="0" toLane="1" via=":cB3_20_0" dir="l" state="m"/>
    <connection from=":cB3_20" to="cB3_cC3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_4" to="cB3_cB4" fromLane="0" toLane="1" via=":cB3_21_0" dir="t" state="m"/>
    <connection from=":cB3_21" to="cB3_cB4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_5" to="cB3_cB4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_6" to="cB3_cA3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_6" to="cB3_cA3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_8" to="cB3_cB2" fromLane="0" toLane="1" via=":cB3_22_0" dir="l" state="m"/>
    <connection from=":cB3_22" to="cB3_cB2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_9" to="cB3_cC3" fromLane="0" toLane="1" via=":cB3_23_0" dir="t" state="m"/>
    <connection from=":cB3_23" to="cB3_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_10" to="cB3_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_11" to="cB3_cB4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_11" to="cB3_cB4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_13" to="cB3_cA3" fromLane="0" toLane="1" via=":cB3_24_0" dir="l" state="m"/>
    <connection from=":cB3_24" to="cB3_cA3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_14" to="cB3_cB2" fromLane="0" toLane="1" via=":cB3_25_0" dir="t" state="m"/>
    <connection from=":cB3_25" to="cB3_cB2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB3_15" to="cB3_cB2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB3_16" to="cB3_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB3_16" to="cB3_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB3_18" to="cB3_cB4" fromLane="0" toLane="1" via=":cB3_26_0" dir="l" state="m"/>
    <connection from=":cB3_26" to="cB3_cB4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB3_19" to="cB3_cA3" fromLane="0" toLane="1" via=":cB3_27_0" dir="t" state="m"/>
    <connection from=":cB3_27" to="cB3_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB4_0" to="cB4_cA4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB4_1" to="cB4_cB3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB4_1" to="cB4_cB3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB4_3" to="cB4_cC4" fromLane="0" toLane="1" via=":cB4_20_0" dir="l" state="m"/>
    <connection from=":cB4_20" to="cB4_cC4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB4_4" to="cB4_cB5" fromLane="0" toLane="1" via=":cB4_21_0" dir="t" state="m"/>
    <connection from=":cB4_21" to="cB4_cB5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB4_5" to="cB4_cB5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB4_6" to="cB4_cA4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB4_6" to="cB4_cA4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB4_8" to="cB4_cB3" fromLane="0" toLane="1" via=":cB4_22_0" dir="l" state="m"/>
    <connection from=":cB4_22" to="cB4_cB3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB4_9" to="cB4_cC4" fromLane="0" toLane="1" via=":cB4_23_0" dir="t" state="m"/>
    <connection from=":cB4_23" to="cB4_cC4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB4_10" to="cB4_cC4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB4_11" to="cB4_cB5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB4_11" to="cB4_cB5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB4_13" to="cB4_cA4" fromLane="0" toLane="1" via=":cB4_24_0" dir="l" state="m"/>
    <connection from=":cB4_24" to="cB4_cA4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB4_14" to="cB4_cB3" fromLane="0" toLane="1" via=":cB4_25_0" dir="t" state="m"/>
    <connection from=":cB4_25" to="cB4_cB3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB4_15" to="cB4_cB3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB4_16" to="cB4_cC4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB4_16" to="cB4_cC4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB4_18" to="cB4_cB5" fromLane="0" toLane="1" via=":cB4_26_0" dir="l" state="m"/>
    <connection from=":cB4_26" to="cB4_cB5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB4_19" to="cB4_cA4" fromLane="0" toLane="1" via=":cB4_27_0" dir="t" state="m"/>
    <connection from=":cB4_27" to="cB4_cA4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB5_0" to="cB5_cA5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB5_1" to="cB5_cB4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB5_1" to="cB5_cB4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB5_3" to="cB5_cC5" fromLane="0" toLane="1" via=":cB5_20_0" dir="l" state="m"/>
    <connection from=":cB5_20" to="cB5_cC5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB5_4" to="cB5_rN1" fromLane="0" toLane="1" via=":cB5_21_0" dir="t" state="m"/>
    <connection from=":cB5_21" to="cB5_rN1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB5_5" to="cB5_rN1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB5_6" to="cB5_cA5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB5_6" to="cB5_cA5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB5_8" to="cB5_cB4" fromLane="0" toLane="1" via=":cB5_22_0" dir="l" state="m"/>
    <connection from=":cB5_22" to="cB5_cB4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB5_9" to="cB5_cC5" fromLane="0" toLane="1" via=":cB5_23_0" dir="t" state="m"/>
    <connection from=":cB5_23" to="cB5_cC5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB5_10" to="cB5_cC5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB5_11" to="cB5_rN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB5_11" to="cB5_rN1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB5_13" to="cB5_cA5" fromLane="0" toLane="1" via=":cB5_24_0" dir="l" state="m"/>
    <connection from=":cB5_24" to="cB5_cA5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB5_14" to="cB5_cB4" fromLane="0" toLane="1" via=":cB5_25_0" dir="t" state="m"/>
    <connection from=":cB5_25" to="cB5_cB4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cB5_15" to="cB5_cB4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cB5_16" to="cB5_cC5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cB5_16" to="cB5_cC5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cB5_18" to="cB5_rN1" fromLane="0" toLane="1" via=":cB5_26_0" dir="l" state="m"/>
    <connection from=":cB5_26" to="cB5_rN1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cB5_19" to="cB5_cA5" fromLane="0" toLane="1" via=":cB5_27_0" dir="t" state="m"/>
    <connection from=":cB5_27" to="cB5_cA5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_0" to="cC0_cB0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_1" to="cC0_rS2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_1" to="cC0_rS2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_3" to="cC0_cD0" fromLane="0" toLane="1" via=":cC0_20_0" dir="l" state="m"/>
    <connection from=":cC0_20" to="cC0_cD0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_4" to="cC0_cC1" fromLane="0" toLane="1" via=":cC0_21_0" dir="t" state="m"/>
    <connection from=":cC0_21" to="cC0_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_5" to="cC0_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_6" to="cC0_cB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_6" to="cC0_cB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_8" to="cC0_rS2" fromLane="0" toLane="1" via=":cC0_22_0" dir="l" state="m"/>
    <connection from=":cC0_22" to="cC0_rS2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_9" to="cC0_cD0" fromLane="0" toLane="1" via=":cC0_23_0" dir="t" state="m"/>
    <connection from=":cC0_23" to="cC0_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_10" to="cC0_cD0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_11" to="cC0_cC1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_11" to="cC0_cC1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_13" to="cC0_cB0" fromLane="0" toLane="1" via=":cC0_24_0" dir="l" state="m"/>
    <connection from=":cC0_24" to="cC0_cB0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_14" to="cC0_rS2" fromLane="0" toLane="1" via=":cC0_25_0" dir="t" state="m"/>
    <connection from=":cC0_25" to="cC0_rS2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC0_15" to="cC0_rS2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC0_16" to="cC0_cD0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC0_16" to="cC0_cD0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC0_18" to="cC0_cC1" fromLane="0" toLane="1" via=":cC0_26_0" dir="l" state="m"/>
    <connection from=":cC0_26" to="cC0_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC0_19" to="cC0_cB0" fromLane="0" toLane="1" via=":cC0_27_0" dir="t" state="m"/>
    <connection from=":cC0_27" to="cC0_cB0" fromLane="0" toLane="1" dir="t" state="M"/>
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
    <connection from=":cC3_4" to="cC3_cC4" fromLane="0" toLane="1" via=":cC3_21_0" dir="t" state="m"/>
    <connection from=":cC3_21" to="cC3_cC4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_5" to="cC3_cC4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_6" to="cC3_cB3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_6" to="cC3_cB3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_8" to="cC3_cC2" fromLane="0" toLane="1" via=":cC3_22_0" dir="l" state="m"/>
    <connection from=":cC3_22" to="cC3_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_9" to="cC3_cD3" fromLane="0" toLane="1" via=":cC3_23_0" dir="t" state="m"/>
    <connection from=":cC3_23" to="cC3_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_10" to="cC3_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_11" to="cC3_cC4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_11" to="cC3_cC4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_13" to="cC3_cB3" fromLane="0" toLane="1" via=":cC3_24_0" dir="l" state="m"/>
    <connection from=":cC3_24" to="cC3_cB3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_14" to="cC3_cC2" fromLane="0" toLane="1" via=":cC3_25_0" dir="t" state="m"/>
    <connection from=":cC3_25" to="cC3_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC3_15" to="cC3_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC3_16" to="cC3_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC3_16" to="cC3_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC3_18" to="cC3_cC4" fromLane="0" toLane="1" via=":cC3_26_0" dir="l" state="m"/>
    <connection from=":cC3_26" to="cC3_cC4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC3_19" to="cC3_cB3" fromLane="0" toLane="1" via=":cC3_27_0" dir="t" state="m"/>
    <connection from=":cC3_27" to="cC3_cB3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC4_0" to="cC4_cB4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC4_1" to="cC4_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC4_1" to="cC4_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC4_3" to="cC4_cD4" fromLane="0" toLane="1" via=":cC4_20_0" dir="l" state="m"/>
    <connection from=":cC4_20" to="cC4_cD4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC4_4" to="cC4_cC5" fromLane="0" toLane="1" via=":cC4_21_0" dir="t" state="m"/>
    <connection from=":cC4_21" to="cC4_cC5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC4_5" to="cC4_cC5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC4_6" to="cC4_cB4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC4_6" to="cC4_cB4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC4_8" to="cC4_cC3" fromLane="0" toLane="1" via=":cC4_22_0" dir="l" state="m"/>
    <connection from=":cC4_22" to="cC4_cC3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC4_9" to="cC4_cD4" fromLane="0" toLane="1" via=":cC4_23_0" dir="t" state="m"/>
    <connection from=":cC4_23" to="cC4_cD4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC4_10" to="cC4_cD4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC4_11" to="cC4_cC5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC4_11" to="cC4_cC5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC4_13" to="cC4_cB4" fromLane="0" toLane="1" via=":cC4_24_0" dir="l" state="m"/>
    <connection from=":cC4_24" to="cC4_cB4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC4_14" to="cC4_cC3" fromLane="0" toLane="1" via=":cC4_25_0" dir="t" state="m"/>
    <connection from=":cC4_25" to="cC4_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC4_15" to="cC4_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC4_16" to="cC4_cD4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC4_16" to="cC4_cD4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC4_18" to="cC4_cC5" fromLane="0" toLane="1" via=":cC4_26_0" dir="l" state="m"/>
    <connection from=":cC4_26" to="cC4_cC5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC4_19" to="cC4_cB4" fromLane="0" toLane="1" via=":cC4_27_0" dir="t" state="m"/>
    <connection from=":cC4_27" to="cC4_cB4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC5_0" to="cC5_cB5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC5_1" to="cC5_cC4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC5_1" to="cC5_cC4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC5_3" to="cC5_cD5" fromLane="0" toLane="1" via=":cC5_20_0" dir="l" state="m"/>
    <connection from=":cC5_20" to="cC5_cD5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC5_4" to="cC5_rN2" fromLane="0" toLane="1" via=":cC5_21_0" dir="t" state="m"/>
    <connection from=":cC5_21" to="cC5_rN2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC5_5" to="cC5_rN2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC5_6" to="cC5_cB5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC5_6" to="cC5_cB5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC5_8" to="cC5_cC4" fromLane="0" toLane="1" via=":cC5_22_0" dir="l" state="m"/>
    <connection from=":cC5_22" to="cC5_cC4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC5_9" to="cC5_cD5" fromLane="0" toLane="1" via=":cC5_23_0" dir="t" state="m"/>
    <connection from=":cC5_23" to="cC5_cD5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC5_10" to="cC5_cD5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC5_11" to="cC5_rN2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC5_11" to="cC5_rN2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC5_13" to="cC5_cB5" fromLane="0" toLane="1" via=":cC5_24_0" dir="l" state="m"/>
    <connection from=":cC5_24" to="cC5_cB5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC5_14" to="cC5_cC4" fromLane="0" toLane="1" via=":cC5_25_0" dir="t" state="m"/>
    <connection from=":cC5_25" to="cC5_cC4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cC5_15" to="cC5_cC4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cC5_16" to="cC5_cD5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cC5_16" to="cC5_cD5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cC5_18" to="cC5_rN2" fromLane="0" toLane="1" via=":cC5_26_0" dir="l" state="m"/>
    <connection from=":cC5_26" to="cC5_rN2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cC5_19" to="cC5_cB5" fromLane="0" toLane="1" via=":cC5_27_0" dir="t" state="m"/>
    <connection from=":cC5_27" to="cC5_cB5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD0_0" to="cD0_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD0_1" to="cD0_rS3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD0_1" to="cD0_rS3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD0_3" to="cD0_cE0" fromLane="0" toLane="1" via=":cD0_20_0" dir="l" state="m"/>
    <connection from=":cD0_20" to="cD0_cE0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD0_4" to="cD0_cD1" fromLane="0" toLane="1" via=":cD0_21_0" dir="t" state="m"/>
    <connection from=":cD0_21" to="cD0_cD1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD0_5" to="cD0_cD1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD0_6" to="cD0_cC0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD0_6" to="cD0_cC0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD0_8" to="cD0_rS3" fromLane="0" toLane="1" via=":cD0_22_0" dir="l" state="m"/>
    <connection from=":cD0_22" to="cD0_rS3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD0_9" to="cD0_cE0" fromLane="0" toLane="1" via=":cD0_23_0" dir="t" state="m"/>
    <connection from=":cD0_23" to="cD0_cE0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD0_10" to="cD0_cE0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD0_11" to="cD0_cD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD0_11" to="cD0_cD1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD0_13" to="cD0_cC0" fromLane="0" toLane="1" via=":cD0_24_0" dir="l" state="m"/>
    <connection from=":cD0_24" to="cD0_cC0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD0_14" to="cD0_rS3" fromLane="0" toLane="1" via=":cD0_25_0" dir="t" state="m"/>
    <connection from=":cD0_25" to="cD0_rS3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD0_15" to="cD0_rS3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD0_16" to="cD0_cE0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD0_16" to="cD0_cE0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD0_18" to="cD0_cD1" fromLane="0" toLane="1" via=":cD0_26_0" dir="l" state="m"/>
    <connection from=":cD0_26" to="cD0_cD1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD0_19" to="cD0_cC0" fromLane="0" toLane="1" via=":cD0_27_0" dir="t" state="m"/>
    <connection from=":cD0_27" to="cD0_cC0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_0" to="cD1_cC1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_1" to="cD1_cD0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_1" to="cD1_cD0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_3" to="cD1_cE1" fromLane="0" toLane="1" via=":cD1_20_0" dir="l" state="m"/>
    <connection from=":cD1_20" to="cD1_cE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_4" to="cD1_cD2" fromLane="0" toLane="1" via=":cD1_21_0" dir="t" state="m"/>
    <connection from=":cD1_21" to="cD1_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_5" to="cD1_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_6" to="cD1_cC1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_6" to="cD1_cC1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_8" to="cD1_cD0" fromLane="0" toLane="1" via=":cD1_22_0" dir="l" state="m"/>
    <connection from=":cD1_22" to="cD1_cD0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_9" to="cD1_cE1" fromLane="0" toLane="1" via=":cD1_23_0" dir="t" state="m"/>
    <connection from=":cD1_23" to="cD1_cE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_10" to="cD1_cE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_11" to="cD1_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_11" to="cD1_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_13" to="cD1_cC1" fromLane="0" toLane="1" via=":cD1_24_0" dir="l" state="m"/>
    <connection from=":cD1_24" to="cD1_cC1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_14" to="cD1_cD0" fromLane="0" toLane="1" via=":cD1_25_0" dir="t" state="m"/>
    <connection from=":cD1_25" to="cD1_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD1_15" to="cD1_cD0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD1_16" to="cD1_cE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD1_16" to="cD1_cE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD1_18" to="cD1_cD2" fromLane="0" toLane="1" via=":cD1_26_0" dir="l" state="m"/>
    <connection from=":cD1_26" to="cD1_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD1_19" to="cD1_cC1" fromLane="0" toLane="1" via=":cD1_27_0" dir="t" state="m"/>
    <connection from=":cD1_27" to="cD1_cC1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_0" to="cD2_cC2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_1" to="cD2_cD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_1" to="cD2_cD1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_3" to="cD2_cE2" fromLane="0" toLane="1" via=":cD2_20_0" dir="l" state="m"/>
    <connection from=":cD2_20" to="cD2_cE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_4" to="cD2_cD3" fromLane="0" toLane="1" via=":cD2_21_0" dir="t" state="m"/>
    <connection from=":cD2_21" to="cD2_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_5" to="cD2_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_6" to="cD2_cC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_6" to="cD2_cC2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_8" to="cD2_cD1" fromLane="0" toLane="1" via=":cD2_22_0" dir="l" state="m"/>
    <connection from=":cD2_22" to="cD2_cD1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_9" to="cD2_cE2" fromLane="0" toLane="1" via=":cD2_23_0" dir="t" state="m"/>
    <connection from=":cD2_23" to="cD2_cE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_10" to="cD2_cE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_11" to="cD2_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_11" to="cD2_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_13" to="cD2_cC2" fromLane="0" toLane="1" via=":cD2_24_0" dir="l" state="m"/>
    <connection from=":cD2_24" to="cD2_cC2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_14" to="cD2_cD1" fromLane="0" toLane="1" via=":cD2_25_0" dir="t" state="m"/>
    <connection from=":cD2_25" to="cD2_cD1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD2_15" to="cD2_cD1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD2_16" to="cD2_cE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD2_16" to="cD2_cE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD2_18" to="cD2_cD3" fromLane="0" toLane="1" via=":cD2_26_0" dir="l" state="m"/>
    <connection from=":cD2_26" to="cD2_cD3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD2_19" to="cD2_cC2" fromLane="0" toLane="1" via=":cD2_27_0" dir="t" state="m"/>
    <connection from=":cD2_27" to="cD2_cC2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD3_0" to="cD3_cC3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD3_1" to="cD3_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD3_1" to="cD3_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD3_3" to="cD3_cE3" fromLane="0" toLane="1" via=":cD3_20_0" dir="l" state="m"/>
    <connection from=":cD3_20" to="cD3_cE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD3_4" to="cD3_cD4" fromLane="0" toLane="1" via=":cD3_21_0" dir="t" state="m"/>
    <connection from=":cD3_21" to="cD3_cD4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD3_5" to="cD3_cD4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD3_6" to="cD3_cC3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD3_6" to="cD3_cC3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD3_8" to="cD3_cD2" fromLane="0" toLane="1" via=":cD3_22_0" dir="l" state="m"/>
    <connection from=":cD3_22" to="cD3_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD3_9" to="cD3_cE3" fromLane="0" toLane="1" via=":cD3_23_0" dir="t" state="m"/>
    <connection from=":cD3_23" to="cD3_cE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD3_10" to="cD3_cE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD3_11" to="cD3_cD4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD3_11" to="cD3_cD4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD3_13" to="cD3_cC3" fromLane="0" toLane="1" via=":cD3_24_0" dir="l" state="m"/>
    <connection from=":cD3_24" to="cD3_cC3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD3_14" to="cD3_cD2" fromLane="0" toLane="1" via=":cD3_25_0" dir="t" state="m"/>
    <connection from=":cD3_25" to="cD3_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD3_15" to="cD3_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD3_16" to="cD3_cE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD3_16" to="cD3_cE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD3_18" to="cD3_cD4" fromLane="0" toLane="1" via=":cD3_26_0" dir="l" state="m"/>
    <connection from=":cD3_26" to="cD3_cD4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD3_19" to="cD3_cC3" fromLane="0" toLane="1" via=":cD3_27_0" dir="t" state="m"/>
    <connection from=":cD3_27" to="cD3_cC3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD4_0" to="cD4_cC4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD4_1" to="cD4_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD4_1" to="cD4_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD4_3" to="cD4_cE4" fromLane="0" toLane="1" via=":cD4_20_0" dir="l" state="m"/>
    <connection from=":cD4_20" to="cD4_cE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD4_4" to="cD4_cD5" fromLane="0" toLane="1" via=":cD4_21_0" dir="t" state="m"/>
    <connection from=":cD4_21" to="cD4_cD5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD4_5" to="cD4_cD5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD4_6" to="cD4_cC4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD4_6" to="cD4_cC4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD4_8" to="cD4_cD3" fromLane="0" toLane="1" via=":cD4_22_0" dir="l" state="m"/>
    <connection from=":cD4_22" to="cD4_cD3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD4_9" to="cD4_cE4" fromLane="0" toLane="1" via=":cD4_23_0" dir="t" state="m"/>
    <connection from=":cD4_23" to="cD4_cE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD4_10" to="cD4_cE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD4_11" to="cD4_cD5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD4_11" to="cD4_cD5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD4_13" to="cD4_cC4" fromLane="0" toLane="1" via=":cD4_24_0" dir="l" state="m"/>
    <connection from=":cD4_24" to="cD4_cC4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD4_14" to="cD4_cD3" fromLane="0" toLane="1" via=":cD4_25_0" dir="t" state="m"/>
    <connection from=":cD4_25" to="cD4_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD4_15" to="cD4_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD4_16" to="cD4_cE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD4_16" to="cD4_cE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD4_18" to="cD4_cD5" fromLane="0" toLane="1" via=":cD4_26_0" dir="l" state="m"/>
    <connection from=":cD4_26" to="cD4_cD5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD4_19" to="cD4_cC4" fromLane="0" toLane="1" via=":cD4_27_0" dir="t" state="m"/>
    <connection from=":cD4_27" to="cD4_cC4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD5_0" to="cD5_cC5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD5_1" to="cD5_cD4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD5_1" to="cD5_cD4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD5_3" to="cD5_cE5" fromLane="0" toLane="1" via=":cD5_20_0" dir="l" state="m"/>
    <connection from=":cD5_20" to="cD5_cE5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD5_4" to="cD5_rN3" fromLane="0" toLane="1" via=":cD5_21_0" dir="t" state="m"/>
    <connection from=":cD5_21" to="cD5_rN3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD5_5" to="cD5_rN3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD5_6" to="cD5_cC5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD5_6" to="cD5_cC5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD5_8" to="cD5_cD4" fromLane="0" toLane="1" via=":cD5_22_0" dir="l" state="m"/>
    <connection from=":cD5_22" to="cD5_cD4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD5_9" to="cD5_cE5" fromLane="0" toLane="1" via=":cD5_23_0" dir="t" state="m"/>
    <connection from=":cD5_23" to="cD5_cE5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD5_10" to="cD5_cE5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD5_11" to="cD5_rN3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD5_11" to="cD5_rN3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD5_13" to="cD5_cC5" fromLane="0" toLane="1" via=":cD5_24_0" dir="l" state="m"/>
    <connection from=":cD5_24" to="cD5_cC5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD5_14" to="cD5_cD4" fromLane="0" toLane="1" via=":cD5_25_0" dir="t" state="m"/>
    <connection from=":cD5_25" to="cD5_cD4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cD5_15" to="cD5_cD4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cD5_16" to="cD5_cE5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cD5_16" to="cD5_cE5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cD5_18" to="cD5_rN3" fromLane="0" toLane="1" via=":cD5_26_0" dir="l" state="m"/>
    <connection from=":cD5_26" to="cD5_rN3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cD5_19" to="cD5_cC5" fromLane="0" toLane="1" via=":cD5_27_0" dir="t" state="m"/>
    <connection from=":cD5_27" to="cD5_cC5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE0_0" to="cE0_cD0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE0_1" to="cE0_rS4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE0_1" to="cE0_rS4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE0_3" to="cE0_cF0" fromLane="0" toLane="1" via=":cE0_20_0" dir="l" state="m"/>
    <connection from=":cE0_20" to="cE0_cF0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE0_4" to="cE0_cE1" fromLane="0" toLane="1" via=":cE0_21_0" dir="t" state="m"/>
    <connection from=":cE0_21" to="cE0_cE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE0_5" to="cE0_cE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE0_6" to="cE0_cD0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE0_6" to="cE0_cD0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE0_8" to="cE0_rS4" fromLane="0" toLane="1" via=":cE0_22_0" dir="l" state="m"/>
    <connection from=":cE0_22" to="cE0_rS4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE0_9" to="cE0_cF0" fromLane="0" toLane="1" via=":cE0_23_0" dir="t" state="m"/>
    <connection from=":cE0_23" to="cE0_cF0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE0_10" to="cE0_cF0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE0_11" to="cE0_cE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE0_11" to="cE0_cE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE0_13" to="cE0_cD0" fromLane="0" toLane="1" via=":cE0_24_0" dir="l" state="m"/>
    <connection from=":cE0_24" to="cE0_cD0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE0_14" to="cE0_rS4" fromLane="0" toLane="1" via=":cE0_25_0" dir="t" state="m"/>
    <connection from=":cE0_25" to="cE0_rS4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE0_15" to="cE0_rS4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE0_16" to="cE0_cF0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE0_16" to="cE0_cF0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE0_18" to="cE0_cE1" fromLane="0" toLane="1" via=":cE0_26_0" dir="l" state="m"/>
    <connection from=":cE0_26" to="cE0_cE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE0_19" to="cE0_cD0" fromLane="0" toLane="1" via=":cE0_27_0" dir="t" state="m"/>
    <connection from=":cE0_27" to="cE0_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE1_0" to="cE1_cD1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE1_1" to="cE1_cE0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE1_1" to="cE1_cE0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE1_3" to="cE1_cF1" fromLane="0" toLane="1" via=":cE1_20_0" dir="l" state="m"/>
    <connection from=":cE1_20" to="cE1_cF1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE1_4" to="cE1_cE2" fromLane="0" toLane="1" via=":cE1_21_0" dir="t" state="m"/>
    <connection from=":cE1_21" to="cE1_cE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE1_5" to="cE1_cE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE1_6" to="cE1_cD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE1_6" to="cE1_cD1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE1_8" to="cE1_cE0" fromLane="0" toLane="1" via=":cE1_22_0" dir="l" state="m"/>
    <connection from=":cE1_22" to="cE1_cE0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE1_9" to="cE1_cF1" fromLane="0" toLane="1" via=":cE1_23_0" dir="t" state="m"/>
    <connection from=":cE1_23" to="cE1_cF1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE1_10" to="cE1_cF1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE1_11" to="cE1_cE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE1_11" to="cE1_cE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE1_13" to="cE1_cD1" fromLane="0" toLane="1" via=":cE1_24_0" dir="l" state="m"/>
    <connection from=":cE1_24" to="cE1_cD1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE1_14" to="cE1_cE0" fromLane="0" toLane="1" via=":cE1_25_0" dir="t" state="m"/>
    <connection from=":cE1_25" to="cE1_cE0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE1_15" to="cE1_cE0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE1_16" to="cE1_cF1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE1_16" to="cE1_cF1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE1_18" to="cE1_cE2" fromLane="0" toLane="1" via=":cE1_26_0" dir="l" state="m"/>
    <connection from=":cE1_26" to="cE1_cE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE1_19" to="cE1_cD1" fromLane="0" toLane="1" via=":cE1_27_0" dir="t" state="m"/>
    <connection from=":cE1_27" to="cE1_cD1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE2_0" to="cE2_cD2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE2_1" to="cE2_cE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE2_1" to="cE2_cE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE2_3" to="cE2_cF2" fromLane="0" toLane="1" via=":cE2_20_0" dir="l" state="m"/>
    <connection from=":cE2_20" to="cE2_cF2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE2_4" to="cE2_cE3" fromLane="0" toLane="1" via=":cE2_21_0" dir="t" state="m"/>
    <connection from=":cE2_21" to="cE2_cE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE2_5" to="cE2_cE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE2_6" to="cE2_cD2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE2_6" to="cE2_cD2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE2_8" to="cE2_cE1" fromLane="0" toLane="1" via=":cE2_22_0" dir="l" state="m"/>
    <connection from=":cE2_22" to="cE2_cE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE2_9" to="cE2_cF2" fromLane="0" toLane="1" via=":cE2_23_0" dir="t" state="m"/>
    <connection from=":cE2_23" to="cE2_cF2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE2_10" to="cE2_cF2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE2_11" to="cE2_cE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE2_11" to="cE2_cE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE2_13" to="cE2_cD2" fromLane="0" toLane="1" via=":cE2_24_0" dir="l" state="m"/>
    <connection from=":cE2_24" to="cE2_cD2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE2_14" to="cE2_cE1" fromLane="0" toLane="1" via=":cE2_25_0" dir="t" state="m"/>
    <connection from=":cE2_25" to="cE2_cE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE2_15" to="cE2_cE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE2_16" to="cE2_cF2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE2_16" to="cE2_cF2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE2_18" to="cE2_cE3" fromLane="0" toLane="1" via=":cE2_26_0" dir="l" state="m"/>
    <connection from=":cE2_26" to="cE2_cE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE2_19" to="cE2_cD2" fromLane="0" toLane="1" via=":cE2_27_0" dir="t" state="m"/>
    <connection from=":cE2_27" to="cE2_cD2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE3_0" to="cE3_cD3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE3_1" to="cE3_cE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE3_1" to="cE3_cE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE3_3" to="cE3_cF3" fromLane="0" toLane="1" via=":cE3_20_0" dir="l" state="m"/>
    <connection from=":cE3_20" to="cE3_cF3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE3_4" to="cE3_cE4" fromLane="0" toLane="1" via=":cE3_21_0" dir="t" state="m"/>
    <connection from=":cE3_21" to="cE3_cE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE3_5" to="cE3_cE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE3_6" to="cE3_cD3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE3_6" to="cE3_cD3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE3_8" to="cE3_cE2" fromLane="0" toLane="1" via=":cE3_22_0" dir="l" state="m"/>
    <connection from=":cE3_22" to="cE3_cE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE3_9" to="cE3_cF3" fromLane="0" toLane="1" via=":cE3_23_0" dir="t" state="m"/>
    <connection from=":cE3_23" to="cE3_cF3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE3_10" to="cE3_cF3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE3_11" to="cE3_cE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE3_11" to="cE3_cE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE3_13" to="cE3_cD3" fromLane="0" toLane="1" via=":cE3_24_0" dir="l" state="m"/>
    <connection from=":cE3_24" to="cE3_cD3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE3_14" to="cE3_cE2" fromLane="0" toLane="1" via=":cE3_25_0" dir="t" state="m"/>
    <connection from=":cE3_25" to="cE3_cE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE3_15" to="cE3_cE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE3_16" to="cE3_cF3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE3_16" to="cE3_cF3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE3_18" to="cE3_cE4" fromLane="0" toLane="1" via=":cE3_26_0" dir="l" state="m"/>
    <connection from=":cE3_26" to="cE3_cE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE3_19" to="cE3_cD3" fromLane="0" toLane="1" via=":cE3_27_0" dir="t" state="m"/>
    <connection from=":cE3_27" to="cE3_cD3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE4_0" to="cE4_cD4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE4_1" to="cE4_cE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE4_1" to="cE4_cE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE4_3" to="cE4_cF4" fromLane="0" toLane="1" via=":cE4_20_0" dir="l" state="m"/>
    <connection from=":cE4_20" to="cE4_cF4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE4_4" to="cE4_cE5" fromLane="0" toLane="1" via=":cE4_21_0" dir="t" state="m"/>
    <connection from=":cE4_21" to="cE4_cE5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE4_5" to="cE4_cE5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE4_6" to="cE4_cD4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE4_6" to="cE4_cD4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE4_8" to="cE4_cE3" fromLane="0" toLane="1" via=":cE4_22_0" dir="l" state="m"/>
    <connection from=":cE4_22" to="cE4_cE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE4_9" to="cE4_cF4" fromLane="0" toLane="1" via=":cE4_23_0" dir="t" state="m"/>
    <connection from=":cE4_23" to="cE4_cF4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE4_10" to="cE4_cF4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE4_11" to="cE4_cE5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE4_11" to="cE4_cE5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE4_13" to="cE4_cD4" fromLane="0" toLane="1" via=":cE4_24_0" dir="l" state="m"/>
    <connection from=":cE4_24" to="cE4_cD4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE4_14" to="cE4_cE3" fromLane="0" toLane="1" via=":cE4_25_0" dir="t" state="m"/>
    <connection from=":cE4_25" to="cE4_cE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE4_15" to="cE4_cE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE4_16" to="cE4_cF4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE4_16" to="cE4_cF4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE4_18" to="cE4_cE5" fromLane="0" toLane="1" via=":cE4_26_0" dir="l" state="m"/>
    <connection from=":cE4_26" to="cE4_cE5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE4_19" to="cE4_cD4" fromLane="0" toLane="1" via=":cE4_27_0" dir="t" state="m"/>
    <connection from=":cE4_27" to="cE4_cD4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE5_0" to="cE5_cD5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE5_1" to="cE5_cE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE5_1" to="cE5_cE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE5_3" to="cE5_cF5" fromLane="0" toLane="1" via=":cE5_20_0" dir="l" state="m"/>
    <connection from=":cE5_20" to="cE5_cF5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE5_4" to="cE5_rN4" fromLane="0" toLane="1" via=":cE5_21_0" dir="t" state="m"/>
    <connection from=":cE5_21" to="cE5_rN4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE5_5" to="cE5_rN4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE5_6" to="cE5_cD5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE5_6" to="cE5_cD5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE5_8" to="cE5_cE4" fromLane="0" toLane="1" via=":cE5_22_0" dir="l" state="m"/>
    <connection from=":cE5_22" to="cE5_cE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE5_9" to="cE5_cF5" fromLane="0" toLane="1" via=":cE5_23_0" dir="t" state="m"/>
    <connection from=":cE5_23" to="cE5_cF5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE5_10" to="cE5_cF5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE5_11" to="cE5_rN4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE5_11" to="cE5_rN4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE5_13" to="cE5_cD5" fromLane="0" toLane="1" via=":cE5_24_0" dir="l" state="m"/>
    <connection from=":cE5_24" to="cE5_cD5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE5_14" to="cE5_cE4" fromLane="0" toLane="1" via=":cE5_25_0" dir="t" state="m"/>
    <connection from=":cE5_25" to="cE5_cE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cE5_15" to="cE5_cE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cE5_16" to="cE5_cF5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cE5_16" to="cE5_cF5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cE5_18" to="cE5_rN4" fromLane="0" toLane="1" via=":cE5_26_0" dir="l" state="m"/>
    <connection from=":cE5_26" to="cE5_rN4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cE5_19" to="cE5_cD5" fromLane="0" toLane="1" via=":cE5_27_0" dir="t" state="m"/>
    <connection from=":cE5_27" to="cE5_cD5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF0_0" to="cF0_cE0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF0_0" to="cF0_cE0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cF0_2" to="cF0_cF1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cF0_2" to="cF0_cF1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cF1_0" to="cF1_cE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF1_1" to="cF1_cF0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF1_1" to="cF1_cF0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF1_3" to="cF1_rE1" fromLane="0" toLane="1" via=":cF1_20_0" dir="l" state="m"/>
    <connection from=":cF1_20" to="cF1_rE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF1_4" to="cF1_cF2" fromLane="0" toLane="1" via=":cF1_21_0" dir="t" state="m"/>
    <connection from=":cF1_21" to="cF1_cF2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF1_5" to="cF1_cF2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF1_6" to="cF1_cE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF1_6" to="cF1_cE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF1_8" to="cF1_cF0" fromLane="0" toLane="1" via=":cF1_22_0" dir="l" state="m"/>
    <connection from=":cF1_22" to="cF1_cF0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF1_9" to="cF1_rE1" fromLane="0" toLane="1" via=":cF1_23_0" dir="t" state="m"/>
    <connection from=":cF1_23" to="cF1_rE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF1_10" to="cF1_rE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF1_11" to="cF1_cF2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF1_11" to="cF1_cF2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF1_13" to="cF1_cE1" fromLane="0" toLane="1" via=":cF1_24_0" dir="l" state="m"/>
    <connection from=":cF1_24" to="cF1_cE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF1_14" to="cF1_cF0" fromLane="0" toLane="1" via=":cF1_25_0" dir="t" state="m"/>
    <connection from=":cF1_25" to="cF1_cF0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF1_15" to="cF1_cF0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF1_16" to="cF1_rE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF1_16" to="cF1_rE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF1_18" to="cF1_cF2" fromLane="0" toLane="1" via=":cF1_26_0" dir="l" state="m"/>
    <connection from=":cF1_26" to="cF1_cF2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF1_19" to="cF1_cE1" fromLane="0" toLane="1" via=":cF1_27_0" dir="t" state="m"/>
    <connection from=":cF1_27" to="cF1_cE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF2_0" to="cF2_cE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF2_1" to="cF2_cF1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF2_1" to="cF2_cF1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF2_3" to="cF2_rE2" fromLane="0" toLane="1" via=":cF2_20_0" dir="l" state="m"/>
    <connection from=":cF2_20" to="cF2_rE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF2_4" to="cF2_cF3" fromLane="0" toLane="1" via=":cF2_21_0" dir="t" state="m"/>
    <connection from=":cF2_21" to="cF2_cF3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF2_5" to="cF2_cF3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF2_6" to="cF2_cE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF2_6" to="cF2_cE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF2_8" to="cF2_cF1" fromLane="0" toLane="1" via=":cF2_22_0" dir="l" state="m"/>
    <connection from=":cF2_22" to="cF2_cF1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF2_9" to="cF2_rE2" fromLane="0" toLane="1" via=":cF2_23_0" dir="t" state="m"/>
    <connection from=":cF2_23" to="cF2_rE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF2_10" to="cF2_rE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF2_11" to="cF2_cF3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF2_11" to="cF2_cF3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF2_13" to="cF2_cE2" fromLane="0" toLane="1" via=":cF2_24_0" dir="l" state="m"/>
    <connection from=":cF2_24" to="cF2_cE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF2_14" to="cF2_cF1" fromLane="0" toLane="1" via=":cF2_25_0" dir="t" state="m"/>
    <connection from=":cF2_25" to="cF2_cF1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF2_15" to="cF2_cF1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF2_16" to="cF2_rE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF2_16" to="cF2_rE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF2_18" to="cF2_cF3" fromLane="0" toLane="1" via=":cF2_26_0" dir="l" state="m"/>
    <connection from=":cF2_26" to="cF2_cF3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF2_19" to="cF2_cE2" fromLane="0" toLane="1" via=":cF2_27_0" dir="t" state="m"/>
    <connection from=":cF2_27" to="cF2_cE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF3_0" to="cF3_cE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF3_1" to="cF3_cF2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF3_1" to="cF3_cF2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF3_3" to="cF3_rE3" fromLane="0" toLane="1" via=":cF3_20_0" dir="l" state="m"/>
    <connection from=":cF3_20" to="cF3_rE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF3_4" to="cF3_cF4" fromLane="0" toLane="1" via=":cF3_21_0" dir="t" state="m"/>
    <connection from=":cF3_21" to="cF3_cF4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF3_5" to="cF3_cF4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF3_6" to="cF3_cE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF3_6" to="cF3_cE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF3_8" to="cF3_cF2" fromLane="0" toLane="1" via=":cF3_22_0" dir="l" state="m"/>
    <connection from=":cF3_22" to="cF3_cF2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF3_9" to="cF3_rE3" fromLane="0" toLane="1" via=":cF3_23_0" dir="t" state="m"/>
    <connection from=":cF3_23" to="cF3_rE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF3_10" to="cF3_rE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF3_11" to="cF3_cF4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF3_11" to="cF3_cF4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF3_13" to="cF3_cE3" fromLane="0" toLane="1" via=":cF3_24_0" dir="l" state="m"/>
    <connection from=":cF3_24" to="cF3_cE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF3_14" to="cF3_cF2" fromLane="0" toLane="1" via=":cF3_25_0" dir="t" state="m"/>
    <connection from=":cF3_25" to="cF3_cF2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF3_15" to="cF3_cF2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF3_16" to="cF3_rE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF3_16" to="cF3_rE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF3_18" to="cF3_cF4" fromLane="0" toLane="1" via=":cF3_26_0" dir="l" state="m"/>
    <connection from=":cF3_26" to="cF3_cF4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF3_19" to="cF3_cE3" fromLane="0" toLane="1" via=":cF3_27_0" dir="t" state="m"/>
    <connection from=":cF3_27" to="cF3_cE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF4_0" to="cF4_cE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF4_1" to="cF4_cF3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF4_1" to="cF4_cF3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF4_3" to="cF4_rE4" fromLane="0" toLane="1" via=":cF4_20_0" dir="l" state="m"/>
    <connection from=":cF4_20" to="cF4_rE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF4_4" to="cF4_cF5" fromLane="0" toLane="1" via=":cF4_21_0" dir="t" state="m"/>
    <connection from=":cF4_21" to="cF4_cF5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF4_5" to="cF4_cF5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF4_6" to="cF4_cE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF4_6" to="cF4_cE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF4_8" to="cF4_cF3" fromLane="0" toLane="1" via=":cF4_22_0" dir="l" state="m"/>
    <connection from=":cF4_22" to="cF4_cF3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF4_9" to="cF4_rE4" fromLane="0" toLane="1" via=":cF4_23_0" dir="t" state="m"/>
    <connection from=":cF4_23" to="cF4_rE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF4_10" to="cF4_rE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF4_11" to="cF4_cF5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF4_11" to="cF4_cF5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF4_13" to="cF4_cE4" fromLane="0" toLane="1" via=":cF4_24_0" dir="l" state="m"/>
    <connection from=":cF4_24" to="cF4_cE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF4_14" to="cF4_cF3" fromLane="0" toLane="1" via=":cF4_25_0" dir="t" state="m"/>
    <connection from=":cF4_25" to="cF4_cF3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF4_15" to="cF4_cF3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF4_16" to="cF4_rE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cF4_16" to="cF4_rE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cF4_18" to="cF4_cF5" fromLane="0" toLane="1" via=":cF4_26_0" dir="l" state="m"/>
    <connection from=":cF4_26" to="cF4_cF5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cF4_19" to="cF4_cE4" fromLane="0" toLane="1" via=":cF4_27_0" dir="t" state="m"/>
    <connection from=":cF4_27" to="cF4_cE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cF5_0" to="cF5_cE5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cF5_0" to="cF5_cE5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cF5_2" to="cF5_cF4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cF5_2" to="cF5_cF4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h1f_0" to="h1f_h1fa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1f_1" to="h1f_s1o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1f_1" to="h1f_s1o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h1fa_0" to="h1fa_h1fe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1fa_1" to="h1fa_h1fb" fromLane="0" toLane="0" via=":h1fa_9_0" dir="l" state="m"/>
    <connection from=":h1fa_9" to="h1fa_h1fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1fa_2" to="h1fa_h1f" fromLane="0" toLane="0" via=":h1fa_10_0" dir="t" state="m"/>
    <connection from=":h1fa_10" to="h1fa_h1f" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1fa_3" to="h1fa_h1f" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1fa_4" to="h1fa_h1fe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1fa_5" to="h1fa_h1fb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1fa_6" to="h1fa_h1fb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1fa_7" to="h1fa_h1f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1fa_8" to="h1fa_h1fe" fromLane="0" toLane="0" via=":h1fa_11_0" dir="t" state="m"/>
    <connection from=":h1fa_11" to="h1fa_h1fe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1fb_0" to="h1fb_h1fc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1fb_1" to="h1fb_h1fa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1fc_0" to="h1fc_h1fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1fc_1" to="h1fc_h1fe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1fe_0" to="h1fe_h1fc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1fe_1" to="h1fe_h1fa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1m_0" to="h1m_s1i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1m_0" to="h1m_s1i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h1m_2" to="h1m_h1ma" fromLane="0" toLane="0" via=":h1m_11_0" dir="l" state="m"/>
    <connection from=":h1m_11" to="h1m_h1ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1m_3" to="h1m_rW2" fromLane="0" toLane="1" via=":h1m_12_0" dir="t" state="m"/>
    <connection from=":h1m_12" to="h1m_rW2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h1m_4" to="h1m_rW2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1m_5" to="h1m_s1i" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h1m_6" to="h1m_h1ma" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1m_7" to="h1m_h1ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1m_8" to="h1m_rW2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1m_8" to="h1m_rW2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h1m_10" to="h1m_s1i" fromLane="0" toLane="1" via=":h1m_13_0" dir="t" state="m"/>
    <connection from=":h1m_13" to="h1m_s1i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h1ma_0" to="h1ma_h1me" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1ma_1" to="h1ma_h1mb" fromLane="0" toLane="0" via=":h1ma_9_0" dir="l" state="m"/>
    <connection from=":h1ma_9" to="h1ma_h1mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1ma_2" to="h1ma_h1m" fromLane="0" toLane="0" via=":h1ma_10_0" dir="t" state="m"/>
    <connection from=":h1ma_10" to="h1ma_h1m" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1ma_3" to="h1ma_h1m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1ma_4" to="h1ma_h1me" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1ma_5" to="h1ma_h1mb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1ma_6" to="h1ma_h1mb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1ma_7" to="h1ma_h1m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1ma_8" to="h1ma_h1me" fromLane="0" toLane="0" via=":h1ma_11_0" dir="t" state="m"/>
    <connection from=":h1ma_11" to="h1ma_h1me" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h1mb_0" to="h1mb_h1ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1mb_1" to="h1mb_h1mc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1mc_0" to="h1mc_h1me" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1mc_1" to="h1mc_h1mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1me_0" to="h1me_h1mc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1me_1" to="h1me_h1ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2f_0" to="h2f_s2o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2f_0" to="h2f_s2o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2f_2" to="h2f_h2fa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2fa_0" to="h2fa_h2f" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2fa_1" to="h2fa_h2fe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2fa_2" to="h2fa_h2fb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2fa_3" to="h2fa_h2fb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2fa_4" to="h2fa_h2f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2fa_5" to="h2fa_h2fe" fromLane="0" toLane="0" via=":h2fa_9_0" dir="t" state="m"/>
    <connection from=":h2fa_9" to="h2fa_h2fe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2fa_6" to="h2fa_h2fe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2fa_7" to="h2fa_h2fb" fromLane="0" toLane="0" via=":h2fa_10_0" dir="l" state="m"/>
    <connection from=":h2fa_10" to="h2fa_h2fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2fa_8" to="h2fa_h2f" fromLane="0" toLane="0" via=":h2fa_11_0" dir="t" state="m"/>
    <connection from=":h2fa_11" to="h2fa_h2f" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2fb_0" to="h2fb_h2fa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2fb_1" to="h2fb_h2fc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2fc_0" to="h2fc_h2fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2fc_1" to="h2fc_h2fe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2fe_0" to="h2fe_h2fa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2fe_1" to="h2fe_h2fc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2m_0" to="h2m_rE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2m_1" to="h2m_s2i" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h2m_2" to="h2m_h2ma" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2m_3" to="h2m_h2ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2m_4" to="h2m_rE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2m_4" to="h2m_rE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2m_6" to="h2m_s2i" fromLane="0" toLane="1" via=":h2m_11_0" dir="t" state="m"/>
    <connection from=":h2m_11" to="h2m_s2i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h2m_7" to="h2m_s2i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2m_7" to="h2m_s2i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2m_9" to="h2m_h2ma" fromLane="0" toLane="0" via=":h2m_12_0" dir="l" state="m"/>
    <connection from=":h2m_12" to="h2m_h2ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2m_10" to="h2m_rE3" fromLane="0" toLane="1" via=":h2m_13_0" dir="t" state="m"/>
    <connection from=":h2m_13" to="h2m_rE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h2ma_0" to="h2ma_h2mb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2ma_1" to="h2ma_h2m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2ma_2" to="h2ma_h2me" fromLane="0" toLane="0" via=":h2ma_9_0" dir="t" state="m"/>
    <connection from=":h2ma_9" to="h2ma_h2me" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2ma_3" to="h2ma_h2me" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2ma_4" to="h2ma_h2mb" fromLane="0" toLane="0" via=":h2ma_10_0" dir="l" state="m"/>
    <connection from=":h2ma_10" to="h2ma_h2mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2ma_5" to="h2ma_h2m" fromLane="0" toLane="0" via=":h2ma_11_0" dir="t" state="m"/>
    <connection from=":h2ma_11" to="h2ma_h2m" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2ma_6" to="h2ma_h2m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2ma_7" to="h2ma_h2me" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2ma_8" to="h2ma_h2mb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h2mb_0" to="h2mb_h2ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2mb_1" to="h2mb_h2mc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2mc_0" to="h2mc_h2mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2mc_1" to="h2mc_h2me" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2me_0" to="h2me_h2mc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2me_1" to="h2me_h2ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3f_0" to="h3f_s3o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3f_0" to="h3f_s3o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3f_2" to="h3f_h3fa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3fa_0" to="h3fa_h3fb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3fa_1" to="h3fa_h3f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3fa_2" to="h3fa_h3fe" fromLane="0" toLane="0" via=":h3fa_9_0" dir="t" state="m"/>
    <connection from=":h3fa_9" to="h3fa_h3fe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3fa_3" to="h3fa_h3fe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3fa_4" to="h3fa_h3fb" fromLane="0" toLane="0" via=":h3fa_10_0" dir="l" state="m"/>
    <connection from=":h3fa_10" to="h3fa_h3fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3fa_5" to="h3fa_h3f" fromLane="0" toLane="0" via=":h3fa_11_0" dir="t" state="m"/>
    <connection from=":h3fa_11" to="h3fa_h3f" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3fa_6" to="h3fa_h3f" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3fa_7" to="h3fa_h3fe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3fa_8" to="h3fa_h3fb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3fb_0" to="h3fb_h3fa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3fb_1" to="h3fb_h3fc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3fc_0" to="h3fc_h3fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3fc_1" to="h3fc_h3fe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3fe_0" to="h3fe_h3fc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3fe_1" to="h3fe_h3fa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3m_0" to="h3m_h3ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3m_1" to="h3m_rN3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3m_1" to="h3m_rN3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3m_3" to="h3m_s3i" fromLane="0" toLane="1" via=":h3m_11_0" dir="t" state="m"/>
    <connection from=":h3m_11" to="h3m_s3i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h3m_4" to="h3m_s3i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3m_4" to="h3m_s3i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3m_6" to="h3m_h3ma" fromLane="0" toLane="0" via=":h3m_12_0" dir="l" state="m"/>
    <connection from=":h3m_12" to="h3m_h3ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3m_7" to="h3m_rN3" fromLane="0" toLane="1" via=":h3m_13_0" dir="t" state="m"/>
    <connection from=":h3m_13" to="h3m_rN3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h3m_8" to="h3m_rN3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3m_9" to="h3m_s3i" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h3m_10" to="h3m_h3ma" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3ma_0" to="h3ma_h3me" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3ma_1" to="h3ma_h3mb" fromLane="0" toLane="0" via=":h3ma_9_0" dir="l" state="m"/>
    <connection from=":h3ma_9" to="h3ma_h3mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3ma_2" to="h3ma_h3m" fromLane="0" toLane="0" via=":h3ma_10_0" dir="t" state="m"/>
    <connection from=":h3ma_10" to="h3ma_h3m" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3ma_3" to="h3ma_h3m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3ma_4" to="h3ma_h3me" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3ma_5" to="h3ma_h3mb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3ma_6" to="h3ma_h3mb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3ma_7" to="h3ma_h3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3ma_8" to="h3ma_h3me" fromLane="0" toLane="0" via=":h3ma_11_0" dir="t" state="m"/>
    <connection from=":h3ma_11" to="h3ma_h3me" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h3mb_0" to="h3mb_h3mc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3mb_1" to="h3mb_h3ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3mc_0" to="h3mc_h3mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3mc_1" to="h3mc_h3me" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3me_0" to="h3me_h3mc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3me_1" to="h3me_h3ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4f_0" to="h4f_h4fa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4f_1" to="h4f_s4o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4f_1" to="h4f_s4o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4fa_0" to="h4fa_h4fe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4fa_1" to="h4fa_h4fb" fromLane="0" toLane="0" via=":h4fa_9_0" dir="l" state="m"/>
    <connection from=":h4fa_9" to="h4fa_h4fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4fa_2" to="h4fa_h4f" fromLane="0" toLane="0" via=":h4fa_10_0" dir="t" state="m"/>
    <connection from=":h4fa_10" to="h4fa_h4f" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4fa_3" to="h4fa_h4f" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4fa_4" to="h4fa_h4fe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4fa_5" to="h4fa_h4fb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4fa_6" to="h4fa_h4fb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4fa_7" to="h4fa_h4f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4fa_8" to="h4fa_h4fe" fromLane="0" toLane="0" via=":h4fa_11_0" dir="t" state="m"/>
    <connection from=":h4fa_11" to="h4fa_h4fe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4fb_0" to="h4fb_h4fa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4fb_1" to="h4fb_h4fc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4fc_0" to="h4fc_h4fe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4fc_1" to="h4fc_h4fb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4fe_0" to="h4fe_h4fc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4fe_1" to="h4fe_h4fa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4m_0" to="h4m_s4i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4m_0" to="h4m_s4i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4m_2" to="h4m_h4ma" fromLane="0" toLane="0" via=":h4m_11_0" dir="l" state="m"/>
    <connection from=":h4m_11" to="h4m_h4ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4m_3" to="h4m_rS2" fromLane="0" toLane="1" via=":h4m_12_0" dir="t" state="m"/>
    <connection from=":h4m_12" to="h4m_rS2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h4m_4" to="h4m_rS2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4m_5" to="h4m_s4i" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h4m_6" to="h4m_h4ma" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4m_7" to="h4m_h4ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4m_8" to="h4m_rS2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4m_8" to="h4m_rS2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4m_10" to="h4m_s4i" fromLane="0" toLane="1" via=":h4m_13_0" dir="t" state="m"/>
    <connection from=":h4m_13" to="h4m_s4i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":h4ma_0" to="h4ma_h4m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4ma_1" to="h4ma_h4me" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4ma_2" to="h4ma_h4mb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4ma_3" to="h4ma_h4mb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4ma_4" to="h4ma_h4m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4ma_5" to="h4ma_h4me" fromLane="0" toLane="0" via=":h4ma_9_0" dir="t" state="m"/>
    <connection from=":h4ma_9" to="h4ma_h4me" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4ma_6" to="h4ma_h4me" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4ma_7" to="h4ma_h4mb" fromLane="0" toLane="0" via=":h4ma_10_0" dir="l" state="m"/>
    <connection from=":h4ma_10" to="h4ma_h4mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4ma_8" to="h4ma_h4m" fromLane="0" toLane="0" via=":h4ma_11_0" dir="t" state="m"/>
    <connection from=":h4ma_11" to="h4ma_h4m" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":h4mb_0" to="h4mb_h4ma" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4mb_1" to="h4mb_h4mc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4mc_0" to="h4mc_h4mb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4mc_1" to="h4mc_h4me" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4me_0" to="h4me_h4ma" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4me_1" to="h4me_h4mc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNE_0" to="hdNE_rNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNE_0" to="hdNE_rNE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hdNE_2" to="hdNE_hdNEa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNEa_0" to="hdNEa_hdNEb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNEa_1" to="hdNEa_hdNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNEa_2" to="hdNEa_hdNEe" fromLane="0" toLane="0" via=":hdNEa_9_0" dir="t" state="m"/>
    <connection from=":hdNEa_9" to="hdNEa_hdNEe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNEa_3" to="hdNEa_hdNEe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNEa_4" to="hdNEa_hdNEb" fromLane="0" toLane="0" via=":hdNEa_10_0" dir="l" state="m"/>
    <connection from=":hdNEa_10" to="hdNEa_hdNEb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNEa_5" to="hdNEa_hdNE" fromLane="0" toLane="0" via=":hdNEa_11_0" dir="t" state="m"/>
    <connection from=":hdNEa_11" to="hdNEa_hdNE" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNEa_6" to="hdNEa_hdNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNEa_7" to="hdNEa_hdNEe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNEa_8" to="hdNEa_hdNEb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNEb_0" to="hdNEb_hdNEa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNEb_1" to="hdNEb_hdNEc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNEc_0" to="hdNEc_hdNEb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNEc_1" to="hdNEc_hdNEe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNEe_0" to="hdNEe_hdNEc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNEe_1" to="hdNEe_hdNEa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNW_0" to="hdNW_hdNWa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNW_1" to="hdNW_rNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNW_1" to="hdNW_rNW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hdNWa_0" to="hdNWa_hdNWe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNWa_1" to="hdNWa_hdNWb" fromLane="0" toLane="0" via=":hdNWa_9_0" dir="l" state="m"/>
    <connection from=":hdNWa_9" to="hdNWa_hdNWb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNWa_2" to="hdNWa_hdNW" fromLane="0" toLane="0" via=":hdNWa_10_0" dir="t" state="m"/>
    <connection from=":hdNWa_10" to="hdNWa_hdNW" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNWa_3" to="hdNWa_hdNW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNWa_4" to="hdNWa_hdNWe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNWa_5" to="hdNWa_hdNWb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNWa_6" to="hdNWa_hdNWb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNWa_7" to="hdNWa_hdNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdNWa_8" to="hdNWa_hdNWe" fromLane="0" toLane="0" via=":hdNWa_11_0" dir="t" state="m"/>
    <connection from=":hdNWa_11" to="hdNWa_hdNWe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdNWb_0" to="hdNWb_hdNWc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNWb_1" to="hdNWb_hdNWa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNWc_0" to="hdNWc_hdNWb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNWc_1" to="hdNWc_hdNWe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdNWe_0" to="hdNWe_hdNWc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdNWe_1" to="hdNWe_hdNWa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSE_0" to="hdSE_rSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSE_0" to="hdSE_rSE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hdSE_2" to="hdSE_hdSEa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSEa_0" to="hdSEa_hdSE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSEa_1" to="hdSEa_hdSEe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSEa_2" to="hdSEa_hdSEb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSEa_3" to="hdSEa_hdSEb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSEa_4" to="hdSEa_hdSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSEa_5" to="hdSEa_hdSEe" fromLane="0" toLane="0" via=":hdSEa_9_0" dir="t" state="m"/>
    <connection from=":hdSEa_9" to="hdSEa_hdSEe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSEa_6" to="hdSEa_hdSEe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSEa_7" to="hdSEa_hdSEb" fromLane="0" toLane="0" via=":hdSEa_10_0" dir="l" state="m"/>
    <connection from=":hdSEa_10" to="hdSEa_hdSEb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSEa_8" to="hdSEa_hdSE" fromLane="0" toLane="0" via=":hdSEa_11_0" dir="t" state="m"/>
    <connection from=":hdSEa_11" to="hdSEa_hdSE" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSEb_0" to="hdSEb_hdSEa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSEb_1" to="hdSEb_hdSEc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSEc_0" to="hdSEc_hdSEb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSEc_1" to="hdSEc_hdSEe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSEe_0" to="hdSEe_hdSEa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSEe_1" to="hdSEe_hdSEc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSW_0" to="hdSW_hdSWa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSW_1" to="hdSW_rSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSW_1" to="hdSW_rSW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":hdSWa_0" to="hdSWa_hdSWe" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSWa_1" to="hdSWa_hdSWb" fromLane="0" toLane="0" via=":hdSWa_9_0" dir="l" state="m"/>
    <connection from=":hdSWa_9" to="hdSWa_hdSWb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSWa_2" to="hdSWa_hdSW" fromLane="0" toLane="0" via=":hdSWa_10_0" dir="t" state="m"/>
    <connection from=":hdSWa_10" to="hdSWa_hdSW" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSWa_3" to="hdSWa_hdSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSWa_4" to="hdSWa_hdSWe" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSWa_5" to="hdSWa_hdSWb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSWa_6" to="hdSWa_hdSWb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSWa_7" to="hdSWa_hdSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hdSWa_8" to="hdSWa_hdSWe" fromLane="0" toLane="0" via=":hdSWa_11_0" dir="t" state="m"/>
    <connection from=":hdSWa_11" to="hdSWa_hdSWe" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":hdSWb_0" to="hdSWb_hdSWa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSWb_1" to="hdSWb_hdSWc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSWc_0" to="hdSWc_hdSWe" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":hdSWc_1" to="hdSWc_hdSWb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSWe_0" to="hdSWe_hdSWc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hdSWe_1" to="hdSWe_hdSWa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE1_0" to="rE1_cF1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE1_1" to="rE1_rSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE1_1" to="rE1_rSE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE1_3" to="rE1_rE2" fromLane="0" toLane="1" via=":rE1_12_0" dir="t" state="m"/>
    <connection from=":rE1_12" to="rE1_rE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE1_4" to="rE1_rE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE1_4" to="rE1_rE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE1_6" to="rE1_cF1" fromLane="0" toLane="1" via=":rE1_13_0" dir="l" state="m"/>
    <connection from=":rE1_13" to="rE1_cF1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE1_7" to="rE1_rSE" fromLane="0" toLane="1" via=":rE1_14_0" dir="t" state="m"/>
    <connection from=":rE1_14" to="rE1_rSE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE1_8" to="rE1_rSE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE1_8" to="rE1_rSE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rE1_10" to="rE1_rE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE1_11" to="rE1_cF1" fromLane="0" toLane="1" via=":rE1_15_0" dir="t" state="m"/>
    <connection from=":rE1_15" to="rE1_cF1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE2_0" to="rE2_cF2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE2_1" to="rE2_rE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE2_1" to="rE2_rE1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE2_3" to="rE2_rE3" fromLane="0" toLane="1" via=":rE2_12_0" dir="t" state="m"/>
    <connection from=":rE2_12" to="rE2_rE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE2_4" to="rE2_rE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE2_4" to="rE2_rE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE2_6" to="rE2_cF2" fromLane="0" toLane="1" via=":rE2_13_0" dir="l" state="m"/>
    <connection from=":rE2_13" to="rE2_cF2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE2_7" to="rE2_rE1" fromLane="0" toLane="1" via=":rE2_14_0" dir="t" state="m"/>
    <connection from=":rE2_14" to="rE2_rE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE2_8" to="rE2_rE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE2_8" to="rE2_rE1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rE2_10" to="rE2_rE3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE2_11" to="rE2_cF2" fromLane="0" toLane="1" via=":rE2_15_0" dir="t" state="m"/>
    <connection from=":rE2_15" to="rE2_cF2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE3_0" to="rE3_cF3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE3_1" to="rE3_rE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE3_1" to="rE3_rE2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE3_3" to="rE3_h2m" fromLane="0" toLane="1" via=":rE3_20_0" dir="l" state="m"/>
    <connection from=":rE3_20" to="rE3_h2m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE3_4" to="rE3_rE4" fromLane="0" toLane="1" via=":rE3_21_0" dir="t" state="m"/>
    <connection from=":rE3_21" to="rE3_rE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE3_5" to="rE3_rE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE3_6" to="rE3_cF3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE3_6" to="rE3_cF3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE3_8" to="rE3_rE2" fromLane="0" toLane="1" via=":rE3_22_0" dir="l" state="m"/>
    <connection from=":rE3_22" to="rE3_rE2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE3_9" to="rE3_h2m" fromLane="0" toLane="1" via=":rE3_23_0" dir="t" state="m"/>
    <connection from=":rE3_23" to="rE3_h2m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE3_10" to="rE3_h2m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE3_11" to="rE3_rE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE3_11" to="rE3_rE4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE3_13" to="rE3_cF3" fromLane="0" toLane="1" via=":rE3_24_0" dir="l" state="m"/>
    <connection from=":rE3_24" to="rE3_cF3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE3_14" to="rE3_rE2" fromLane="0" toLane="1" via=":rE3_25_0" dir="t" state="m"/>
    <connection from=":rE3_25" to="rE3_rE2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE3_15" to="rE3_rE2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE3_16" to="rE3_h2m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE3_16" to="rE3_h2m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE3_18" to="rE3_rE4" fromLane="0" toLane="1" via=":rE3_26_0" dir="l" state="m"/>
    <connection from=":rE3_26" to="rE3_rE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE3_19" to="rE3_cF3" fromLane="0" toLane="1" via=":rE3_27_0" dir="t" state="m"/>
    <connection from=":rE3_27" to="rE3_cF3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE4_0" to="rE4_cF4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE4_1" to="rE4_rE3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE4_1" to="rE4_rE3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE4_3" to="rE4_rNE" fromLane="0" toLane="1" via=":rE4_12_0" dir="t" state="m"/>
    <connection from=":rE4_12" to="rE4_rNE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE4_4" to="rE4_rNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE4_4" to="rE4_rNE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rE4_6" to="rE4_cF4" fromLane="0" toLane="1" via=":rE4_13_0" dir="l" state="m"/>
    <connection from=":rE4_13" to="rE4_cF4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE4_7" to="rE4_rE3" fromLane="0" toLane="1" via=":rE4_14_0" dir="t" state="m"/>
    <connection from=":rE4_14" to="rE4_rE3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rE4_8" to="rE4_rE3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE4_8" to="rE4_rE3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rE4_10" to="rE4_rNE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rE4_11" to="rE4_cF4" fromLane="0" toLane="1" via=":rE4_15_0" dir="t" state="m"/>
    <connection from=":rE4_15" to="rE4_cF4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN1_0" to="rN1_rNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN1_0" to="rN1_rNW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN1_2" to="rN1_cB5" fromLane="0" toLane="1" via=":rN1_12_0" dir="l" state="m"/>
    <connection from=":rN1_12" to="rN1_cB5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN1_3" to="rN1_rN2" fromLane="0" toLane="1" via=":rN1_13_0" dir="t" state="m"/>
    <connection from=":rN1_13" to="rN1_rN2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN1_4" to="rN1_rN2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN1_4" to="rN1_rN2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rN1_6" to="rN1_rNW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN1_7" to="rN1_cB5" fromLane="0" toLane="1" via=":rN1_14_0" dir="t" state="m"/>
    <connection from=":rN1_14" to="rN1_cB5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN1_8" to="rN1_cB5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN1_9" to="rN1_rN2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN1_9" to="rN1_rN2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN1_11" to="rN1_rNW" fromLane="0" toLane="1" via=":rN1_15_0" dir="t" state="m"/>
    <connection from=":rN1_15" to="rN1_rNW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN2_0" to="rN2_rN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN2_0" to="rN2_rN1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN2_2" to="rN2_cC5" fromLane="0" toLane="1" via=":rN2_12_0" dir="l" state="m"/>
    <connection from=":rN2_12" to="rN2_cC5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN2_3" to="rN2_rN3" fromLane="0" toLane="1" via=":rN2_13_0" dir="t" state="m"/>
    <connection from=":rN2_13" to="rN2_rN3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN2_4" to="rN2_rN3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN2_4" to="rN2_rN3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rN2_6" to="rN2_rN1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN2_7" to="rN2_cC5" fromLane="0" toLane="1" via=":rN2_14_0" dir="t" state="m"/>
    <connection from=":rN2_14" to="rN2_cC5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN2_8" to="rN2_cC5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN2_9" to="rN2_rN3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN2_9" to="rN2_rN3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN2_11" to="rN2_rN1" fromLane="0" toLane="1" via=":rN2_15_0" dir="t" state="m"/>
    <connection from=":rN2_15" to="rN2_rN1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN3_0" to="rN3_rN2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN3_1" to="rN3_cD5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN3_1" to="rN3_cD5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN3_3" to="rN3_rN4" fromLane="0" toLane="1" via=":rN3_20_0" dir="l" state="m"/>
    <connection from=":rN3_20" to="rN3_rN4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN3_4" to="rN3_h3m" fromLane="0" toLane="1" via=":rN3_21_0" dir="t" state="m"/>
    <connection from=":rN3_21" to="rN3_h3m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN3_5" to="rN3_h3m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN3_6" to="rN3_rN2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN3_6" to="rN3_rN2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN3_8" to="rN3_cD5" fromLane="0" toLane="1" via=":rN3_22_0" dir="l" state="m"/>
    <connection from=":rN3_22" to="rN3_cD5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN3_9" to="rN3_rN4" fromLane="0" toLane="1" via=":rN3_23_0" dir="t" state="m"/>
    <connection from=":rN3_23" to="rN3_rN4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN3_10" to="rN3_rN4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN3_11" to="rN3_h3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN3_11" to="rN3_h3m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN3_13" to="rN3_rN2" fromLane="0" toLane="1" via=":rN3_24_0" dir="l" state="m"/>
    <connection from=":rN3_24" to="rN3_rN2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN3_14" to="rN3_cD5" fromLane="0" toLane="1" via=":rN3_25_0" dir="t" state="m"/>
    <connection from=":rN3_25" to="rN3_cD5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN3_15" to="rN3_cD5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN3_16" to="rN3_rN4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN3_16" to="rN3_rN4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN3_18" to="rN3_h3m" fromLane="0" toLane="1" via=":rN3_26_0" dir="l" state="m"/>
    <connection from=":rN3_26" to="rN3_h3m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN3_19" to="rN3_rN2" fromLane="0" toLane="1" via=":rN3_27_0" dir="t" state="m"/>
    <connection from=":rN3_27" to="rN3_rN2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN4_0" to="rN4_rN3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN4_0" to="rN4_rN3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN4_2" to="rN4_cE5" fromLane="0" toLane="1" via=":rN4_12_0" dir="l" state="m"/>
    <connection from=":rN4_12" to="rN4_cE5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN4_3" to="rN4_rNE" fromLane="0" toLane="1" via=":rN4_13_0" dir="t" state="m"/>
    <connection from=":rN4_13" to="rN4_rNE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN4_4" to="rN4_rNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN4_4" to="rN4_rNE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rN4_6" to="rN4_rN3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rN4_7" to="rN4_cE5" fromLane="0" toLane="1" via=":rN4_14_0" dir="t" state="m"/>
    <connection from=":rN4_14" to="rN4_cE5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rN4_8" to="rN4_cE5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN4_9" to="rN4_rNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN4_9" to="rN4_rNE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rN4_11" to="rN4_rN3" fromLane="0" toLane="1" via=":rN4_15_0" dir="t" state="m"/>
    <connection from=":rN4_15" to="rN4_rN3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNE_0" to="rNE_rN4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNE_0" to="rNE_rN4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rNE_2" to="rNE_rE4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rNE_3" to="rNE_hdNE" fromLane="0" toLane="1" via=":rNE_12_0" dir="t" state="m"/>
    <connection from=":rNE_12" to="rNE_hdNE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNE_4" to="rNE_hdNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNE_4" to="rNE_hdNE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rNE_6" to="rNE_rN4" fromLane="0" toLane="1" via=":rNE_13_0" dir="l" state="m"/>
    <connection from=":rNE_13" to="rNE_rN4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rNE_7" to="rNE_rE4" fromLane="0" toLane="1" via=":rNE_14_0" dir="t" state="m"/>
    <connection from=":rNE_14" to="rNE_rE4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNE_8" to="rNE_rE4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNE_9" to="rNE_hdNE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":rNE_9" to="rNE_hdNE" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":rNE_11" to="rNE_rN4" fromLane="0" toLane="1" via=":rNE_15_0" dir="t" state="m"/>
    <connection from=":rNE_15" to="rNE_rN4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNW_0" to="rNW_hdNW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNW_0" to="rNW_hdNW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rNW_2" to="rNW_rW4" fromLane="0" toLane="1" via=":rNW_12_0" dir="l" state="m"/>
    <connection from=":rNW_12" to="rNW_rW4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rNW_3" to="rNW_rN1" fromLane="0" toLane="1" via=":rNW_13_0" dir="t" state="m"/>
    <connection from=":rNW_13" to="rNW_rN1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNW_4" to="rNW_rN1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNW_5" to="rNW_hdNW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":rNW_5" to="rNW_hdNW" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":rNW_7" to="rNW_rW4" fromLane="0" toLane="1" via=":rNW_14_0" dir="t" state="m"/>
    <connection from=":rNW_14" to="rNW_rW4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rNW_8" to="rNW_rW4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNW_8" to="rNW_rW4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rNW_10" to="rNW_rN1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rNW_11" to="rNW_hdNW" fromLane="0" toLane="1" via=":rNW_15_0" dir="t" state="m"/>
    <connection from=":rNW_15" to="rNW_hdNW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS1_0" to="rS1_rSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS1_0" to="rS1_rSW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rS1_2" to="rS1_rS2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS1_3" to="rS1_cB0" fromLane="0" toLane="1" via=":rS1_12_0" dir="t" state="m"/>
    <connection from=":rS1_12" to="rS1_cB0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS1_4" to="rS1_cB0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS1_5" to="rS1_rSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS1_5" to="rS1_rSW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS1_7" to="rS1_rS2" fromLane="0" toLane="1" via=":rS1_13_0" dir="t" state="m"/>
    <connection from=":rS1_13" to="rS1_rS2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS1_8" to="rS1_rS2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS1_8" to="rS1_rS2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS1_10" to="rS1_cB0" fromLane="0" toLane="1" via=":rS1_14_0" dir="l" state="m"/>
    <connection from=":rS1_14" to="rS1_cB0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS1_11" to="rS1_rSW" fromLane="0" toLane="1" via=":rS1_15_0" dir="t" state="m"/>
    <connection from=":rS1_15" to="rS1_rSW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS2_0" to="rS2_rS1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS2_1" to="rS2_h4m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS2_1" to="rS2_h4m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS2_3" to="rS2_rS3" fromLane="0" toLane="1" via=":rS2_20_0" dir="l" state="m"/>
    <connection from=":rS2_20" to="rS2_rS3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS2_4" to="rS2_cC0" fromLane="0" toLane="1" via=":rS2_21_0" dir="t" state="m"/>
    <connection from=":rS2_21" to="rS2_cC0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS2_5" to="rS2_cC0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS2_6" to="rS2_rS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS2_6" to="rS2_rS1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS2_8" to="rS2_h4m" fromLane="0" toLane="1" via=":rS2_22_0" dir="l" state="m"/>
    <connection from=":rS2_22" to="rS2_h4m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS2_9" to="rS2_rS3" fromLane="0" toLane="1" via=":rS2_23_0" dir="t" state="m"/>
    <connection from=":rS2_23" to="rS2_rS3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS2_10" to="rS2_rS3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS2_11" to="rS2_cC0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS2_11" to="rS2_cC0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS2_13" to="rS2_rS1" fromLane="0" toLane="1" via=":rS2_24_0" dir="l" state="m"/>
    <connection from=":rS2_24" to="rS2_rS1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS2_14" to="rS2_h4m" fromLane="0" toLane="1" via=":rS2_25_0" dir="t" state="m"/>
    <connection from=":rS2_25" to="rS2_h4m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS2_15" to="rS2_h4m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS2_16" to="rS2_rS3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS2_16" to="rS2_rS3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS2_18" to="rS2_cC0" fromLane="0" toLane="1" via=":rS2_26_0" dir="l" state="m"/>
    <connection from=":rS2_26" to="rS2_cC0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS2_19" to="rS2_rS1" fromLane="0" toLane="1" via=":rS2_27_0" dir="t" state="m"/>
    <connection from=":rS2_27" to="rS2_rS1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS3_0" to="rS3_rS2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS3_0" to="rS3_rS2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rS3_2" to="rS3_rS4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS3_3" to="rS3_cD0" fromLane="0" toLane="1" via=":rS3_12_0" dir="t" state="m"/>
    <connection from=":rS3_12" to="rS3_cD0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS3_4" to="rS3_cD0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS3_5" to="rS3_rS2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS3_5" to="rS3_rS2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS3_7" to="rS3_rS4" fromLane="0" toLane="1" via=":rS3_13_0" dir="t" state="m"/>
    <connection from=":rS3_13" to="rS3_rS4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS3_8" to="rS3_rS4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS3_8" to="rS3_rS4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS3_10" to="rS3_cD0" fromLane="0" toLane="1" via=":rS3_14_0" dir="l" state="m"/>
    <connection from=":rS3_14" to="rS3_cD0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS3_11" to="rS3_rS2" fromLane="0" toLane="1" via=":rS3_15_0" dir="t" state="m"/>
    <connection from=":rS3_15" to="rS3_rS2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS4_0" to="rS4_rS3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS4_0" to="rS4_rS3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rS4_2" to="rS4_rSE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS4_3" to="rS4_cE0" fromLane="0" toLane="1" via=":rS4_12_0" dir="t" state="m"/>
    <connection from=":rS4_12" to="rS4_cE0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS4_4" to="rS4_cE0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS4_5" to="rS4_rS3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS4_5" to="rS4_rS3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS4_7" to="rS4_rSE" fromLane="0" toLane="1" via=":rS4_13_0" dir="t" state="m"/>
    <connection from=":rS4_13" to="rS4_rSE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rS4_8" to="rS4_rSE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS4_8" to="rS4_rSE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rS4_10" to="rS4_cE0" fromLane="0" toLane="1" via=":rS4_14_0" dir="l" state="m"/>
    <connection from=":rS4_14" to="rS4_cE0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rS4_11" to="rS4_rS3" fromLane="0" toLane="1" via=":rS4_15_0" dir="t" state="m"/>
    <connection from=":rS4_15" to="rS4_rS3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSE_0" to="rSE_rS4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSE_1" to="rSE_hdSE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":rSE_1" to="rSE_hdSE" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":rSE_3" to="rSE_rE1" fromLane="0" toLane="1" via=":rSE_12_0" dir="t" state="m"/>
    <connection from=":rSE_12" to="rSE_rE1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSE_4" to="rSE_rE1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSE_4" to="rSE_rE1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rSE_6" to="rSE_rS4" fromLane="0" toLane="1" via=":rSE_13_0" dir="l" state="m"/>
    <connection from=":rSE_13" to="rSE_rS4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rSE_7" to="rSE_hdSE" fromLane="0" toLane="1" via=":rSE_14_0" dir="t" state="m"/>
    <connection from=":rSE_14" to="rSE_hdSE" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSE_8" to="rSE_hdSE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSE_8" to="rSE_hdSE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rSE_10" to="rSE_rE1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rSE_11" to="rSE_rS4" fromLane="0" toLane="1" via=":rSE_15_0" dir="t" state="m"/>
    <connection from=":rSE_15" to="rSE_rS4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSW_0" to="rSW_hdSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSW_0" to="rSW_hdSW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rSW_2" to="rSW_rS1" fromLane="0" toLane="1" via=":rSW_12_0" dir="l" state="m"/>
    <connection from=":rSW_12" to="rSW_rS1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rSW_3" to="rSW_rW1" fromLane="0" toLane="1" via=":rSW_13_0" dir="t" state="m"/>
    <connection from=":rSW_13" to="rSW_rW1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSW_4" to="rSW_rW1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSW_5" to="rSW_hdSW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":rSW_5" to="rSW_hdSW" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":rSW_7" to="rSW_rS1" fromLane="0" toLane="1" via=":rSW_14_0" dir="t" state="m"/>
    <connection from=":rSW_14" to="rSW_rS1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rSW_8" to="rSW_rS1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rSW_8" to="rSW_rS1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rSW_10" to="rSW_rW1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rSW_11" to="rSW_hdSW" fromLane="0" toLane="1" via=":rSW_15_0" dir="t" state="m"/>
    <connection from=":rSW_15" to="rSW_hdSW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW1_0" to="rW1_rSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW1_0" to="rW1_rSW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW1_2" to="rW1_cA1" fromLane="0" toLane="1" via=":rW1_12_0" dir="l" state="m"/>
    <connection from=":rW1_12" to="rW1_cA1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW1_3" to="rW1_rW2" fromLane="0" toLane="1" via=":rW1_13_0" dir="t" state="m"/>
    <connection from=":rW1_13" to="rW1_rW2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW1_4" to="rW1_rW2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW1_4" to="rW1_rW2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rW1_6" to="rW1_rSW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW1_7" to="rW1_cA1" fromLane="0" toLane="1" via=":rW1_14_0" dir="t" state="m"/>
    <connection from=":rW1_14" to="rW1_cA1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW1_8" to="rW1_cA1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW1_9" to="rW1_rW2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW1_9" to="rW1_rW2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW1_11" to="rW1_rSW" fromLane="0" toLane="1" via=":rW1_15_0" dir="t" state="m"/>
    <connection from=":rW1_15" to="rW1_rSW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW2_0" to="rW2_h1m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW2_1" to="rW2_rW1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW2_1" to="rW2_rW1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW2_3" to="rW2_cA2" fromLane="0" toLane="1" via=":rW2_20_0" dir="l" state="m"/>
    <connection from=":rW2_20" to="rW2_cA2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW2_4" to="rW2_rW3" fromLane="0" toLane="1" via=":rW2_21_0" dir="t" state="m"/>
    <connection from=":rW2_21" to="rW2_rW3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW2_5" to="rW2_rW3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW2_6" to="rW2_h1m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW2_6" to="rW2_h1m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW2_8" to="rW2_rW1" fromLane="0" toLane="1" via=":rW2_22_0" dir="l" state="m"/>
    <connection from=":rW2_22" to="rW2_rW1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW2_9" to="rW2_cA2" fromLane="0" toLane="1" via=":rW2_23_0" dir="t" state="m"/>
    <connection from=":rW2_23" to="rW2_cA2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW2_10" to="rW2_cA2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW2_11" to="rW2_rW3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW2_11" to="rW2_rW3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW2_13" to="rW2_h1m" fromLane="0" toLane="1" via=":rW2_24_0" dir="l" state="m"/>
    <connection from=":rW2_24" to="rW2_h1m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW2_14" to="rW2_rW1" fromLane="0" toLane="1" via=":rW2_25_0" dir="t" state="m"/>
    <connection from=":rW2_25" to="rW2_rW1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW2_15" to="rW2_rW1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW2_16" to="rW2_cA2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW2_16" to="rW2_cA2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW2_18" to="rW2_rW3" fromLane="0" toLane="1" via=":rW2_26_0" dir="l" state="m"/>
    <connection from=":rW2_26" to="rW2_rW3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW2_19" to="rW2_h1m" fromLane="0" toLane="1" via=":rW2_27_0" dir="t" state="m"/>
    <connection from=":rW2_27" to="rW2_h1m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW3_0" to="rW3_rW2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW3_0" to="rW3_rW2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW3_2" to="rW3_cA3" fromLane="0" toLane="1" via=":rW3_12_0" dir="l" state="m"/>
    <connection from=":rW3_12" to="rW3_cA3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW3_3" to="rW3_rW4" fromLane="0" toLane="1" via=":rW3_13_0" dir="t" state="m"/>
    <connection from=":rW3_13" to="rW3_rW4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW3_4" to="rW3_rW4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW3_4" to="rW3_rW4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rW3_6" to="rW3_rW2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW3_7" to="rW3_cA3" fromLane="0" toLane="1" via=":rW3_14_0" dir="t" state="m"/>
    <connection from=":rW3_14" to="rW3_cA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW3_8" to="rW3_cA3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW3_9" to="rW3_rW4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW3_9" to="rW3_rW4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW3_11" to="rW3_rW2" fromLane="0" toLane="1" via=":rW3_15_0" dir="t" state="m"/>
    <connection from=":rW3_15" to="rW3_rW2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW4_0" to="rW4_rW3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW4_0" to="rW4_rW3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW4_2" to="rW4_cA4" fromLane="0" toLane="1" via=":rW4_12_0" dir="l" state="m"/>
    <connection from=":rW4_12" to="rW4_cA4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW4_3" to="rW4_rNW" fromLane="0" toLane="1" via=":rW4_13_0" dir="t" state="m"/>
    <connection from=":rW4_13" to="rW4_rNW" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW4_4" to="rW4_rNW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW4_4" to="rW4_rNW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rW4_6" to="rW4_rW3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":rW4_7" to="rW4_cA4" fromLane="0" toLane="1" via=":rW4_14_0" dir="t" state="m"/>
    <connection from=":rW4_14" to="rW4_cA4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":rW4_8" to="rW4_cA4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW4_9" to="rW4_rNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW4_9" to="rW4_rNW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rW4_11" to="rW4_rW3" fromLane="0" toLane="1" via=":rW4_15_0" dir="t" state="m"/>
    <connection from=":rW4_15" to="rW4_rW3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1i_0" to="s1i_s1o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1i_0" to="s1i_s1o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1i_2" to="s1i_h1m" fromLane="0" toLane="1" via=":s1i_10_0" dir="t" state="m"/>
    <connection from=":s1i_10" to="s1i_h1m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1i_3" to="s1i_h1m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1i_4" to="s1i_s1o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s1i_5" to="s1i_h1m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1i_5" to="s1i_h1m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1i_7" to="s1i_s1o" fromLane="0" toLane="1" via=":s1i_11_0" dir="t" state="m"/>
    <connection from=":s1i_11" to="s1i_s1o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1i_8" to="s1i_s1o" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1i_9" to="s1i_h1m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s1o_0" to="s1o_s1ol1a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1o_1" to="s1o_h1f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1o_1" to="s1o_h1f" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1o_3" to="s1o_s1ol0a" fromLane="0" toLane="0" via=":s1o_10_0" dir="l" state="m"/>
    <connection from=":s1o_10" to="s1o_s1ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1o_4" to="s1o_s1i" fromLane="0" toLane="1" via=":s1o_11_0" dir="t" state="m"/>
    <connection from=":s1o_11" to="s1o_s1i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1o_5" to="s1o_s1ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1o_6" to="s1o_s1i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1o_6" to="s1o_s1i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s1o_8" to="s1o_s1ol1a" fromLane="0" toLane="0" via=":s1o_12_0" dir="l" state="m"/>
    <connection from=":s1o_12" to="s1o_s1ol1a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1o_9" to="s1o_h1f" fromLane="0" toLane="1" via=":s1o_13_0" dir="t" state="m"/>
    <connection from=":s1o_13" to="s1o_h1f" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1ol0a_0" to="s1ol0a_s1ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1ol0b_0" to="s1ol0b_s1i" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1ol1a_0" to="s1ol1a_s1ol1b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1ol1b_0" to="s1ol1b_s1i" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2i_0" to="s2i_h2m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2i_1" to="s2i_s2o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s2i_2" to="s2i_h2m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2i_2" to="s2i_h2m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2i_4" to="s2i_s2o" fromLane="0" toLane="1" via=":s2i_10_0" dir="t" state="m"/>
    <connection from=":s2i_10" to="s2i_s2o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2i_5" to="s2i_s2o" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2i_6" to="s2i_h2m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s2i_7" to="s2i_s2o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2i_7" to="s2i_s2o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2i_9" to="s2i_h2m" fromLane="0" toLane="1" via=":s2i_11_0" dir="t" state="m"/>
    <connection from=":s2i_11" to="s2i_h2m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2o_0" to="s2o_s2ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2o_1" to="s2o_s2i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2o_1" to="s2o_s2i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2o_3" to="s2o_s2ol1a" fromLane="0" toLane="0" via=":s2o_10_0" dir="l" state="m"/>
    <connection from=":s2o_10" to="s2o_s2ol1a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2o_4" to="s2o_h2f" fromLane="0" toLane="1" via=":s2o_11_0" dir="t" state="m"/>
    <connection from=":s2o_11" to="s2o_h2f" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2o_5" to="s2o_s2ol1a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2o_6" to="s2o_h2f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2o_6" to="s2o_h2f" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s2o_8" to="s2o_s2ol0a" fromLane="0" toLane="0" via=":s2o_12_0" dir="l" state="m"/>
    <connection from=":s2o_12" to="s2o_s2ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2o_9" to="s2o_s2i" fromLane="0" toLane="1" via=":s2o_13_0" dir="t" state="m"/>
    <connection from=":s2o_13" to="s2o_s2i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2ol0a_0" to="s2ol0a_s2ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2ol0b_0" to="s2ol0b_s2i" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2ol1a_0" to="s2ol1a_s2ol1b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2ol1b_0" to="s2ol1b_s2i" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3i_0" to="s3i_h3m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3i_0" to="s3i_h3m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s3i_2" to="s3i_s3o" fromLane="0" toLane="1" via=":s3i_10_0" dir="t" state="m"/>
    <connection from=":s3i_10" to="s3i_s3o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s3i_3" to="s3i_s3o" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3i_4" to="s3i_h3m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s3i_5" to="s3i_s3o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3i_5" to="s3i_s3o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s3i_7" to="s3i_h3m" fromLane="0" toLane="1" via=":s3i_11_0" dir="t" state="m"/>
    <connection from=":s3i_11" to="s3i_h3m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s3i_8" to="s3i_h3m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3i_9" to="s3i_s3o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s3o_0" to="s3o_s3ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3o_1" to="s3o_s3i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3o_1" to="s3o_s3i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s3o_3" to="s3o_s3ol1a" fromLane="0" toLane="0" via=":s3o_10_0" dir="l" state="m"/>
    <connection from=":s3o_10" to="s3o_s3ol1a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3o_4" to="s3o_h3f" fromLane="0" toLane="1" via=":s3o_11_0" dir="t" state="m"/>
    <connection from=":s3o_11" to="s3o_h3f" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s3o_5" to="s3o_s3ol1a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3o_6" to="s3o_h3f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3o_6" to="s3o_h3f" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s3o_8" to="s3o_s3ol0a" fromLane="0" toLane="0" via=":s3o_12_0" dir="l" state="m"/>
    <connection from=":s3o_12" to="s3o_s3ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3o_9" to="s3o_s3i" fromLane="0" toLane="1" via=":s3o_13_0" dir="t" state="m"/>
    <connection from=":s3o_13" to="s3o_s3i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s3ol0a_0" to="s3ol0a_s3ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3ol0b_0" to="s3ol0b_s3i" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3ol1a_0" to="s3ol1a_s3ol1b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3ol1b_0" to="s3ol1b_s3i" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4i_0" to="s4i_s4o" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4i_0" to="s4i_s4o" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s4i_2" to="s4i_h4m" fromLane="0" toLane="1" via=":s4i_10_0" dir="t" state="m"/>
    <connection from=":s4i_10" to="s4i_h4m" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s4i_3" to="s4i_h4m" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4i_4" to="s4i_s4o" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s4i_5" to="s4i_h4m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4i_5" to="s4i_h4m" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s4i_7" to="s4i_s4o" fromLane="0" toLane="1" via=":s4i_11_0" dir="t" state="m"/>
    <connection from=":s4i_11" to="s4i_s4o" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s4i_8" to="s4i_s4o" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4i_9" to="s4i_h4m" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s4o_0" to="s4o_s4ol1a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4o_1" to="s4o_h4f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4o_1" to="s4o_h4f" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s4o_3" to="s4o_s4ol0a" fromLane="0" toLane="0" via=":s4o_10_0" dir="l" state="m"/>
    <connection from=":s4o_10" to="s4o_s4ol0a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4o_4" to="s4o_s4i" fromLane="0" toLane="1" via=":s4o_11_0" dir="t" state="m"/>
    <connection from=":s4o_11" to="s4o_s4i" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s4o_5" to="s4o_s4ol0a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4o_6" to="s4o_s4i" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4o_6" to="s4o_s4i" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s4o_8" to="s4o_s4ol1a" fromLane="0" toLane="0" via=":s4o_12_0" dir="l" state="m"/>
    <connection from=":s4o_12" to="s4o_s4ol1a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4o_9" to="s4o_h4f" fromLane="0" toLane="1" via=":s4o_13_0" dir="t" state="m"/>
    <connection from=":s4o_13" to="s4o_h4f" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s4ol0a_0" to="s4ol0a_s4ol0b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4ol0b_0" to="s4ol0b_s4i" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4ol1a_0" to="s4ol1a_s4ol1b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4ol1b_0" to="s4ol1b_s4i" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
