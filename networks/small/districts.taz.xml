<?xml version="1.0" encoding="UTF-8"?>
<tazs>
    <taz id="homes" edges="hwb_hwa hwe_hwa hwc_hwb hwc_hwe hxb_hxa hxe_hxa hxc_hxb hxc_hxe heb_hea hee_hea hec_heb hec_hee hyb_hya hye_hya hyc_hyb hyc_hye hnb_hna hne_hna hnc_hnb hnc_hne hsb_hsa hse_hsa hsc_hsb hsc_hse"/>
    <taz id="cbd" edges="cA0_cB0 cB0_cA0 cA0_cA1 cA1_cA0 cA1_cB1 cB1_cA1 cA1_cA2 cA2_cA1 cA2_cB2 cB2_cA2 cA2_cA3 cA3_cA2 cA3_cB3 cB3_cA3 cB0_cC0 cC0_cB0 cB0_cB1 cB1_cB0 cB1_cC1 cC1_cB1 cB1_cB2 cB2_cB1 cB2_cC2 cC2_cB2 cB2_cB3 cB3_cB2 cB3_cC3 cC3_cB3 cC0_cD0 cD0_cC0 cC0_cC1 cC1_cC0 cC1_cD1 cD1_cC1 cC1_cC2 cC2_cC1 cC2_cD2 cD2_cC2 cC2_cC3 cC3_cC2 cC3_cD3 cD3_cC3 cD0_cD1 cD1_cD0 cD1_cD2 cD2_cD1 cD2_cD3 cD3_cD2"/>
</tazs>
