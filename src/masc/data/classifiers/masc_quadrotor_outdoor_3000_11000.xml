<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>16</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.997</minHitRate>
    <maxFalseAlarm>0.45</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>80</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-2.06055093</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.277643204</internalNodes>
          <leafValues>0.95572108 -0.774328053</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.00494028302</internalNodes>
          <leafValues>-0.633522809 0.594362378</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.243933171</internalNodes>
          <leafValues>0.796724498 -0.233123198</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.00452701654</internalNodes>
          <leafValues>0.667609453 -0.119518943</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.00718502048</internalNodes>
          <leafValues>-0.196851388 0.405957371</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.030809259</internalNodes>
          <leafValues>0.2566728 -0.291431814</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.00143711222</internalNodes>
          <leafValues>-0.197436914 0.417382747</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.00985386781</internalNodes>
          <leafValues>-0.131178245 0.468912303</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0014400658</internalNodes>
          <leafValues>0.427803129 -0.151472867</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.00670968555</internalNodes>
          <leafValues>-0.163764492 0.373743653</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.00769435056</internalNodes>
          <leafValues>-0.127430066 0.422656387</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.00642528944</internalNodes>
          <leafValues>0.407248586 -0.154799998</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00219962234</internalNodes>
          <leafValues>-0.4546794 0.135420725</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00137270777</internalNodes>
          <leafValues>0.23586835 -0.227439806</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0955079421</internalNodes>
          <leafValues>-0.805628121 0.0593021065</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.118236363</internalNodes>
          <leafValues>0.0594303906 -0.733576477</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.80640721</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 16 -0.617386699</internalNodes>
          <leafValues>0.952047348 -0.764946997</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0973469168</internalNodes>
          <leafValues>0.871113062 -0.281185925</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.00467705121</internalNodes>
          <leafValues>0.506228507 -0.261904955</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.0111771263</internalNodes>
          <leafValues>-0.347317904 0.34625417</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.0154120419</internalNodes>
          <leafValues>0.589326322 -0.140236959</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.0116192792</internalNodes>
          <leafValues>-0.132120311 0.613753378</leafValues></_>
        <_>
          <internalNodes>0 -1 22 0.00482262298</internalNodes>
          <leafValues>-0.112507604 0.465708345</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.00130258012</internalNodes>
          <leafValues>-0.213624641 0.277035683</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0998592228</internalNodes>
          <leafValues>-0.693963945 0.0696508735</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.051923871</internalNodes>
          <leafValues>0.0479304828 -0.756980062</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.227660418</internalNodes>
          <leafValues>-0.729028165 0.0544637293</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0130942706</internalNodes>
          <leafValues>-0.125598013 0.478022605</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.0187799875</internalNodes>
          <leafValues>0.427631855 -0.133478522</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.279928863</internalNodes>
          <leafValues>-0.0682702512 0.554913282</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.00234026252</internalNodes>
          <leafValues>-0.13276957 0.369626492</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00425241049</internalNodes>
          <leafValues>0.276234597 -0.162563443</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.0293988511</internalNodes>
          <leafValues>0.0946961865 -0.472097158</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.00433365582</internalNodes>
          <leafValues>-0.150701568 0.299479604</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.0044226665</internalNodes>
          <leafValues>-0.179259166 0.224970728</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00635987613</internalNodes>
          <leafValues>0.366006404 -0.103196576</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.80592072</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 -0.572320938</internalNodes>
          <leafValues>0.882902563 -0.743886113</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.117893502</internalNodes>
          <leafValues>0.697004259 -0.335738629</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.272273004</internalNodes>
          <leafValues>0.466160178 -0.300249398</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.00733039016</internalNodes>
          <leafValues>-0.203883588 0.372387469</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.0175619125</internalNodes>
          <leafValues>-0.12475577 0.571826339</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.00638861023</internalNodes>
          <leafValues>0.516033947 -0.144222811</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.203780457</internalNodes>
          <leafValues>-0.278372884 0.218343303</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.00780451903</internalNodes>
          <leafValues>-0.131408721 0.40790382</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00977069419</internalNodes>
          <leafValues>0.352731287 -0.164921924</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.0257397443</internalNodes>
          <leafValues>-0.102932759 0.453072071</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.0020375622</internalNodes>
          <leafValues>0.249668866 -0.191991672</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0119543392</internalNodes>
          <leafValues>0.403264225 -0.101010211</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.00472902879</internalNodes>
          <leafValues>-0.13300553 0.283259183</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.0531532578</internalNodes>
          <leafValues>0.0458149724 -0.833098888</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.00191018754</internalNodes>
          <leafValues>0.317167222 -0.109247416</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.163987055</internalNodes>
          <leafValues>-0.507892489 0.0709724575</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.00433054985</internalNodes>
          <leafValues>0.375971466 -0.121998839</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.000603520835</internalNodes>
          <leafValues>-0.144304439 0.251883209</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00454660784</internalNodes>
          <leafValues>-0.526244044 0.0689743608</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0164088719</internalNodes>
          <leafValues>0.0456136279 -0.664886415</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0148001201</internalNodes>
          <leafValues>-0.556476891 0.0487423651</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.0665737763</internalNodes>
          <leafValues>-0.686638176 0.0377751328</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.028548561</internalNodes>
          <leafValues>0.497143358 -0.0620191842</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0514537469</internalNodes>
          <leafValues>-0.530480027 0.0559127517</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.00397912972</internalNodes>
          <leafValues>-0.13051632 0.231471643</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.00552100781</internalNodes>
          <leafValues>0.407737792 -0.0770003423</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.54718715</internalNodes>
          <leafValues>-0.899221718 0.0403121449</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.140764087</internalNodes>
          <leafValues>0.0267866645 -0.707796216</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.76440072</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 64 -0.150449976</internalNodes>
          <leafValues>0.846851945 -0.704460323</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.0799925625</internalNodes>
          <leafValues>0.822267592 -0.307563096</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.00649068225</internalNodes>
          <leafValues>-0.254299134 0.434136987</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.00123533758</internalNodes>
          <leafValues>-0.270383269 0.3300789</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.010884732</internalNodes>
          <leafValues>0.446953863 -0.161155835</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.0113327894</internalNodes>
          <leafValues>-0.115085982 0.468697637</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00406040624</internalNodes>
          <leafValues>0.370768905 -0.161757335</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.00166864845</internalNodes>
          <leafValues>-0.338483036 0.198825866</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00178558426</internalNodes>
          <leafValues>-0.124845736 0.456241518</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.000895506237</internalNodes>
          <leafValues>-0.131965101 0.316195637</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.0277403183</internalNodes>
          <leafValues>0.449998021 -0.0892394558</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.00388982031</internalNodes>
          <leafValues>0.246829063 -0.139016554</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0041729128</internalNodes>
          <leafValues>0.274003863 -0.117215723</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.150449976</internalNodes>
          <leafValues>-0.325373888 0.129812092</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.00733130425</internalNodes>
          <leafValues>-0.141109884 0.297074199</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.101656348</internalNodes>
          <leafValues>-0.0877166912 0.436517864</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.0120263482</internalNodes>
          <leafValues>-0.0744915307 0.476625562</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.0669770092</internalNodes>
          <leafValues>-0.685718238 0.0614128448</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0703832805</internalNodes>
          <leafValues>0.0513072982 -0.536591589</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00215829257</internalNodes>
          <leafValues>-0.129878595 0.240985557</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.00144907355</internalNodes>
          <leafValues>0.224887356 -0.145855635</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.0102772526</internalNodes>
          <leafValues>-0.71761024 0.0422532596</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0192157663</internalNodes>
          <leafValues>-0.932132542 0.0231515169</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00237740437</internalNodes>
          <leafValues>-0.144929618 0.187082514</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.02121903</internalNodes>
          <leafValues>0.0875129402 -0.325538963</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.0766658857</internalNodes>
          <leafValues>-0.633991539 0.044253502</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.00204363372</internalNodes>
          <leafValues>-0.105202787 0.256469131</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.000350833201</internalNodes>
          <leafValues>-0.13313134 0.222257257</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.014564449</internalNodes>
          <leafValues>-0.0942103565 0.319650531</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0253804047</internalNodes>
          <leafValues>-0.300559193 0.0913159475</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00251240609</internalNodes>
          <leafValues>0.133096695 -0.21594727</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.00281299837</internalNodes>
          <leafValues>0.390872777 -0.062413536</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.176109016</internalNodes>
          <leafValues>-0.622693658 0.0390943252</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.285712898</internalNodes>
          <leafValues>0.599788606 -0.0403371416</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00395942898</internalNodes>
          <leafValues>0.166181087 -0.146001399</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.74425423</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 99 -0.356070101</internalNodes>
          <leafValues>0.829169571 -0.707234919</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.025239408</internalNodes>
          <leafValues>-0.446022213 0.540366113</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00991516747</internalNodes>
          <leafValues>0.325024843 -0.342398733</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0154564399</internalNodes>
          <leafValues>0.210244745 -0.339734554</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00606246293</internalNodes>
          <leafValues>0.400410742 -0.148447618</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0128321145</internalNodes>
          <leafValues>-0.561524749 0.0951508433</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.00733499322</internalNodes>
          <leafValues>0.539167821 -0.0965499356</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.132616132</internalNodes>
          <leafValues>0.098681815 -0.481097788</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.000438523944</internalNodes>
          <leafValues>0.240802675 -0.200753883</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.000517075183</internalNodes>
          <leafValues>0.284603029 -0.153722182</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0746823549</internalNodes>
          <leafValues>0.505465508 -0.0846830755</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.00529239699</internalNodes>
          <leafValues>-0.500291765 0.0912492201</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.284519225</internalNodes>
          <leafValues>0.0846952051 -0.484203339</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.0894401222</internalNodes>
          <leafValues>-0.463583827 0.0859183446</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0102226222</internalNodes>
          <leafValues>-0.0900495052 0.50524199</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00558553729</internalNodes>
          <leafValues>0.208898991 -0.179601178</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.023598291</internalNodes>
          <leafValues>-0.535118282 0.0675544515</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.0063534705</internalNodes>
          <leafValues>0.0573681332 -0.526751161</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.00474500656</internalNodes>
          <leafValues>0.143947154 -0.211152598</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.00965776574</internalNodes>
          <leafValues>-0.10521128 0.337439209</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00468569389</internalNodes>
          <leafValues>0.0711555406 -0.527414739</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.000425452687</internalNodes>
          <leafValues>0.21798712 -0.14867644</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.00310718361</internalNodes>
          <leafValues>-0.562948823 0.061268311</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.00232974673</internalNodes>
          <leafValues>-0.156938553 0.195827097</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.0012866559</internalNodes>
          <leafValues>0.275179833 -0.105785646</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.000431979628</internalNodes>
          <leafValues>-0.135924011 0.216808081</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0206134729</internalNodes>
          <leafValues>0.397995174 -0.0656993836</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.00200441643</internalNodes>
          <leafValues>0.234878361 -0.103080355</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.0141996434</internalNodes>
          <leafValues>-0.450895816 0.0561288148</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.138743043</internalNodes>
          <leafValues>0.0211978387 -1</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00545945065</internalNodes>
          <leafValues>0.116761163 -0.226151824</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00267965067</internalNodes>
          <leafValues>-0.274696976 0.0912988409</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.00580336526</internalNodes>
          <leafValues>-0.104473159 0.230757132</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.77492225</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 132 -0.729933023</internalNodes>
          <leafValues>0.79548943 -0.635441959</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.0603948906</internalNodes>
          <leafValues>0.363773316 -0.502806485</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.00554062333</internalNodes>
          <leafValues>0.428757757 -0.229878694</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.00922048744</internalNodes>
          <leafValues>0.337123007 -0.234550491</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.000889364164</internalNodes>
          <leafValues>-0.322530687 0.189909682</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.66731298</internalNodes>
          <leafValues>0.578813672 -0.0933662355</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.00989511982</internalNodes>
          <leafValues>0.419465423 -0.0958585441</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.00908877887</internalNodes>
          <leafValues>-0.0914509743 0.507789552</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.000169857463</internalNodes>
          <leafValues>-0.188027486 0.226912975</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.00989588164</internalNodes>
          <leafValues>0.323991627 -0.111936934</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0188075956</internalNodes>
          <leafValues>-0.550817549 0.0752971098</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.0280948244</internalNodes>
          <leafValues>0.0665745661 -0.504489183</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0127548147</internalNodes>
          <leafValues>-0.112837233 0.338878691</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.000960479956</internalNodes>
          <leafValues>-0.140798539 0.252293348</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0471706092</internalNodes>
          <leafValues>0.593015194 -0.0577228777</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.063023828</internalNodes>
          <leafValues>0.043546088 -0.845922291</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.00512238545</internalNodes>
          <leafValues>-0.131743804 0.236562982</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.094159171</internalNodes>
          <leafValues>0.0561018772 -0.566693604</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.0155051202</internalNodes>
          <leafValues>0.0866163447 -0.329691231</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.000942223007</internalNodes>
          <leafValues>-0.303480566 0.103032634</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.00183471758</internalNodes>
          <leafValues>0.354552805 -0.0728153512</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0922452062</internalNodes>
          <leafValues>-0.156059399 0.164576873</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0109594744</internalNodes>
          <leafValues>0.255209655 -0.112717606</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00229868479</internalNodes>
          <leafValues>0.230756968 -0.106828213</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0222086683</internalNodes>
          <leafValues>0.250267535 -0.118006855</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.104362644</internalNodes>
          <leafValues>-0.397871166 0.071959883</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.0741824508</internalNodes>
          <leafValues>0.0404717326 -0.54133755</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.0710340142</internalNodes>
          <leafValues>-0.658472538 0.0331946984</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0109034497</internalNodes>
          <leafValues>0.245529324 -0.104098037</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0296479911</internalNodes>
          <leafValues>-0.601564169 0.0454828776</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.0195846278</internalNodes>
          <leafValues>-0.0763916373 0.349787623</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.00299771596</internalNodes>
          <leafValues>0.0619942434 -0.40855366</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.0808928385</internalNodes>
          <leafValues>-0.545824111 0.0380832627</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.156964675</internalNodes>
          <leafValues>0.0374160856 -0.551846445</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.00707408041</internalNodes>
          <leafValues>-0.0906277373 0.246034071</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00102912181</internalNodes>
          <leafValues>-0.10918922 0.192793295</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.0116228079</internalNodes>
          <leafValues>0.0385135375 -0.530997813</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.000797336746</internalNodes>
          <leafValues>-0.177353442 0.117989898</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.212192237</internalNodes>
          <leafValues>-0.705607235 0.0282123815</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.0279268082</internalNodes>
          <leafValues>0.145521387 -0.15795368</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00148158439</internalNodes>
          <leafValues>-0.122959472 0.174758926</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00785485469</internalNodes>
          <leafValues>0.301989257 -0.0803286433</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.245924726</internalNodes>
          <leafValues>-0.65664047 0.0333139673</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.0882911086</internalNodes>
          <leafValues>-0.338707298 0.0541890487</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00238992646</internalNodes>
          <leafValues>-0.516567051 0.0378125794</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.00725705922</internalNodes>
          <leafValues>-0.405001909 0.047659494</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.063452974</internalNodes>
          <leafValues>-0.0419207811 0.515940726</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.167444274</internalNodes>
          <leafValues>0.0701934248 -0.3625682</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.240241736</internalNodes>
          <leafValues>-0.763769686 0.0242795181</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.000511164777</internalNodes>
          <leafValues>0.14266023 -0.129709303</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>72</maxWeakCount>
      <stageThreshold>-1.70918834</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 182 -0.526180327</internalNodes>
          <leafValues>0.66784358 -0.557285011</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.108957097</internalNodes>
          <leafValues>0.317664266 -0.41863662</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.00216182414</internalNodes>
          <leafValues>-0.374079764 0.282315463</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.033192344</internalNodes>
          <leafValues>0.508713543 -0.13787666</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.0123875737</internalNodes>
          <leafValues>-0.113307022 0.488848418</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.00251648808</internalNodes>
          <leafValues>-0.15995717 0.287062705</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.117682427</internalNodes>
          <leafValues>0.0653548092 -0.678484678</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.0134455357</internalNodes>
          <leafValues>0.272823274 -0.153739244</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00229388615</internalNodes>
          <leafValues>0.181981131 -0.200426608</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.146766916</internalNodes>
          <leafValues>-0.673135817 0.0452172272</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0190012567</internalNodes>
          <leafValues>-0.741228521 0.0338269807</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.00626023207</internalNodes>
          <leafValues>0.320539296 -0.0983815789</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.0072216047</internalNodes>
          <leafValues>-0.0603968911 0.450842947</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.00531664118</internalNodes>
          <leafValues>-0.153900236 0.213021576</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.249778092</internalNodes>
          <leafValues>-0.785047114 0.0383326896</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.000882890541</internalNodes>
          <leafValues>0.264309078 -0.103182063</leafValues></_>
        <_>
          <internalNodes>0 -1 198 0.0404098704</internalNodes>
          <leafValues>-0.0915749669 0.297111928</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.110259578</internalNodes>
          <leafValues>-0.656290174 0.0411057286</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.138254791</internalNodes>
          <leafValues>0.0508460552 -0.490751445</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.0810581371</internalNodes>
          <leafValues>-0.336087584 0.0737597123</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0129339937</internalNodes>
          <leafValues>0.176074594 -0.1374259</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.066234678</internalNodes>
          <leafValues>-0.599292934 0.0355340764</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.000131827677</internalNodes>
          <leafValues>-0.284378171 0.0811070129</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.00418195175</internalNodes>
          <leafValues>-0.099087052 0.254618555</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00201595249</internalNodes>
          <leafValues>-0.110243216 0.247419193</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.307064891</internalNodes>
          <leafValues>0.0587791502 -0.493088037</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.000653742696</internalNodes>
          <leafValues>0.190833971 -0.122742258</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.0640798509</internalNodes>
          <leafValues>0.0648902655 -0.369189233</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.132250041</internalNodes>
          <leafValues>0.057661742 -0.382284671</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.00627347175</internalNodes>
          <leafValues>0.208858341 -0.146341249</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.0220129695</internalNodes>
          <leafValues>-0.0834320635 0.274864733</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.05428987</internalNodes>
          <leafValues>-0.575875163 0.0437649228</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.00955726765</internalNodes>
          <leafValues>-0.166262075 0.131070256</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.00433539227</internalNodes>
          <leafValues>0.0529871844 -0.397614002</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.526180327</internalNodes>
          <leafValues>-0.237889454 0.0987788737</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.100741319</internalNodes>
          <leafValues>-0.0717705488 0.326641828</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.737613738</internalNodes>
          <leafValues>0.0238967352 -0.932100534</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0976418033</internalNodes>
          <leafValues>0.0393319353 -0.440711677</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.0445990078</internalNodes>
          <leafValues>-0.03646807 0.585493863</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.102750875</internalNodes>
          <leafValues>0.0275556277 -0.837354362</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.542544425</internalNodes>
          <leafValues>-0.776346743 0.0191233959</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00837705657</internalNodes>
          <leafValues>-0.301835179 0.0610853322</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0112890732</internalNodes>
          <leafValues>0.0385814905 -0.498816043</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.00524044875</internalNodes>
          <leafValues>-0.749293625 0.0216432307</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.0219773352</internalNodes>
          <leafValues>0.173294961 -0.111353375</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.00663136598</internalNodes>
          <leafValues>0.234871209 -0.089416869</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.035980247</internalNodes>
          <leafValues>-0.49903357 0.043520309</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.00567263737</internalNodes>
          <leafValues>0.239299849 -0.112566315</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00503647234</internalNodes>
          <leafValues>0.12481761 -0.197413921</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.0019307629</internalNodes>
          <leafValues>0.0816733167 -0.237976</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.162092805</internalNodes>
          <leafValues>-0.750938237 0.0256743692</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.01640274</internalNodes>
          <leafValues>0.0302529261 -0.522637606</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.00153115974</internalNodes>
          <leafValues>-0.0872484818 0.213873163</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.0137333013</internalNodes>
          <leafValues>0.571466923 -0.030316852</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.081161201</internalNodes>
          <leafValues>-0.724424899 0.0278771315</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.0784053355</internalNodes>
          <leafValues>-0.70751822 0.0197782498</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.000604999252</internalNodes>
          <leafValues>0.108229533 -0.157690972</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.0145112816</internalNodes>
          <leafValues>-0.0286060236 0.644858956</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.00930707436</internalNodes>
          <leafValues>-0.410976499 0.0489314608</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.00164126966</internalNodes>
          <leafValues>-0.0872867703 0.213052526</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.00232856302</internalNodes>
          <leafValues>0.188463539 -0.0919814557</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.0279460177</internalNodes>
          <leafValues>-0.556593418 0.0313471481</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00218661502</internalNodes>
          <leafValues>0.0959240422 -0.18080616</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.00940416381</internalNodes>
          <leafValues>-0.0692735165 0.286183327</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.141999319</internalNodes>
          <leafValues>0.0603644289 -0.308603436</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.00277103391</internalNodes>
          <leafValues>-0.107556723 0.1856516</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00679682568</internalNodes>
          <leafValues>0.0333882459 -0.527629256</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.00204597507</internalNodes>
          <leafValues>-0.108598441 0.164904281</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.00177094666</internalNodes>
          <leafValues>0.254603565 -0.0648554564</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.121445566</internalNodes>
          <leafValues>0.0432505049 -0.385703176</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.138740003</internalNodes>
          <leafValues>-0.472126514 0.0356756411</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.00382350199</internalNodes>
          <leafValues>0.0333900154 -0.449854016</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.58627343</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 254 -0.162744015</internalNodes>
          <leafValues>0.604493976 -0.552231014</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.0109422086</internalNodes>
          <leafValues>0.257073641 -0.409195781</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0392466299</internalNodes>
          <leafValues>0.322826117 -0.299531192</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.00441455469</internalNodes>
          <leafValues>0.240441278 -0.271621227</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0158069525</internalNodes>
          <leafValues>-0.206908166 0.251134515</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.049280066</internalNodes>
          <leafValues>-0.912130594 0.041701071</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.00276497845</internalNodes>
          <leafValues>0.236327618 -0.141698807</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00525263324</internalNodes>
          <leafValues>0.126017526 -0.239023417</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.0246557612</internalNodes>
          <leafValues>-0.522623599 0.0745597184</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.000982241589</internalNodes>
          <leafValues>-0.117426485 0.241839394</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.0230056681</internalNodes>
          <leafValues>-0.0846569687 0.349620759</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0363461897</internalNodes>
          <leafValues>0.347143888 -0.103614263</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.148726463</internalNodes>
          <leafValues>0.0575376302 -0.443568856</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.0681715906</internalNodes>
          <leafValues>-0.379503816 0.058049567</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.00200869003</internalNodes>
          <leafValues>0.138065368 -0.161181822</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.00115054345</internalNodes>
          <leafValues>-0.14110148 0.157032713</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.00259445002</internalNodes>
          <leafValues>-0.0905799791 0.266448706</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.486714482</internalNodes>
          <leafValues>-0.55562526 0.038286373</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.241150737</internalNodes>
          <leafValues>-0.0357363969 0.587257862</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.00101349759</internalNodes>
          <leafValues>0.0874702558 -0.220027864</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.164254993</internalNodes>
          <leafValues>0.567296386 -0.0356611237</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.318430692</internalNodes>
          <leafValues>-0.602796078 0.038134791</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.0773575008</internalNodes>
          <leafValues>0.400917619 -0.0586720444</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0242986474</internalNodes>
          <leafValues>0.0600968972 -0.326771498</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.114772573</internalNodes>
          <leafValues>0.0492939614 -0.369171292</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.0755570531</internalNodes>
          <leafValues>-0.349234641 0.0673474222</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0150132701</internalNodes>
          <leafValues>-0.374050796 0.0539292619</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.0645834431</internalNodes>
          <leafValues>-0.356836677 0.0533535555</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.0152546857</internalNodes>
          <leafValues>0.2597965 -0.0679787174</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.00193712628</internalNodes>
          <leafValues>-0.106147185 0.204568282</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.169614688</internalNodes>
          <leafValues>0.0520926639 -0.358843297</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.16490826</internalNodes>
          <leafValues>0.0371714681 -0.486886144</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.324881315</internalNodes>
          <leafValues>-0.741283596 0.0220596362</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.00212507322</internalNodes>
          <leafValues>0.14609389 -0.116535485</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.0462910794</internalNodes>
          <leafValues>-0.38052848 0.0434981845</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00163615542</internalNodes>
          <leafValues>0.213115171 -0.0731196105</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00816959608</internalNodes>
          <leafValues>0.0375326313 -0.439855129</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00185584207</internalNodes>
          <leafValues>-0.129855812 0.11636316</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.000508586178</internalNodes>
          <leafValues>-0.143583462 0.128810182</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.000988840126</internalNodes>
          <leafValues>-0.0897913501 0.183288544</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.00808144175</internalNodes>
          <leafValues>0.0474276692 -0.373482376</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.0434768051</internalNodes>
          <leafValues>0.0402782038 -0.374127656</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.0103598572</internalNodes>
          <leafValues>0.0298533365 -0.452896327</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.106536388</internalNodes>
          <leafValues>0.0520857796 -0.27000609</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.0182860196</internalNodes>
          <leafValues>0.0264463052 -0.557728529</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.000113022557</internalNodes>
          <leafValues>-0.116750084 0.126902536</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.00680533471</internalNodes>
          <leafValues>-0.613358736 0.0259501431</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.155767113</internalNodes>
          <leafValues>0.0355003104 -0.396186292</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00196963735</internalNodes>
          <leafValues>0.126685441 -0.13554047</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.13329941</internalNodes>
          <leafValues>-0.017816443 0.801301718</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.00165768992</internalNodes>
          <leafValues>-0.372997046 0.0448001996</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.162744015</internalNodes>
          <leafValues>-0.178970352 0.0798905119</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.93768245</internalNodes>
          <leafValues>0.267488241 -0.0699152201</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.121162556</internalNodes>
          <leafValues>-0.518724203 0.0264274646</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00297915633</internalNodes>
          <leafValues>0.163891315 -0.0820592791</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.00209761574</internalNodes>
          <leafValues>-0.456655025 0.030404862</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0161767788</internalNodes>
          <leafValues>0.256987572 -0.0527630672</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.00095613359</internalNodes>
          <leafValues>0.163273945 -0.0859640464</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.00914980099</internalNodes>
          <leafValues>0.153404146 -0.0929977968</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.00113441073</internalNodes>
          <leafValues>-0.0973684043 0.167328387</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.00339515554</internalNodes>
          <leafValues>0.199719429 -0.0751171708</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.0298944954</internalNodes>
          <leafValues>-0.41653657 0.0399465375</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.0303951092</internalNodes>
          <leafValues>-0.858237863 0.0151726063</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.321751058</internalNodes>
          <leafValues>0.0428900458 -0.310771108</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.0353103727</internalNodes>
          <leafValues>-0.69453454 0.0202269461</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.00391762517</internalNodes>
          <leafValues>-0.218162626 0.0718328953</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.00105670886</internalNodes>
          <leafValues>-0.0915884003 0.151584446</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.0837171823</internalNodes>
          <leafValues>0.034959726 -0.459367007</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.000911131327</internalNodes>
          <leafValues>0.175336167 -0.0799961016</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.0024106903</internalNodes>
          <leafValues>0.0390975289 -0.339415997</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.0128077148</internalNodes>
          <leafValues>0.032329198 -0.370038956</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.0166890211</internalNodes>
          <leafValues>-0.0605477616 0.206565931</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0128698945</internalNodes>
          <leafValues>0.0417935513 -0.302310348</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.00131600746</internalNodes>
          <leafValues>0.121182077 -0.131756783</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.0511606932</internalNodes>
          <leafValues>0.0843566209 -0.154204607</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.00128592167</internalNodes>
          <leafValues>-0.0925857499 0.181268975</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0847444236</internalNodes>
          <leafValues>-0.780878127 0.0171189923</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.265788496</internalNodes>
          <leafValues>-0.997282028 0.00939625129</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.00799715333</internalNodes>
          <leafValues>-0.0508909859 0.277997226</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.00643328298</internalNodes>
          <leafValues>0.066219613 -0.177272737</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.66265512</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 334 -0.361810207</internalNodes>
          <leafValues>0.551181853 -0.530370176</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0301593225</internalNodes>
          <leafValues>0.270480633 -0.404252678</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.0216969475</internalNodes>
          <leafValues>0.300032258 -0.233211264</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0116323726</internalNodes>
          <leafValues>0.267869592 -0.200611815</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.00663634483</internalNodes>
          <leafValues>0.208608568 -0.185130879</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0337264314</internalNodes>
          <leafValues>0.304536134 -0.0996570066</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.00357983401</internalNodes>
          <leafValues>-0.0892573893 0.294689536</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.0875690132</internalNodes>
          <leafValues>-0.441656172 0.0647459403</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0224257875</internalNodes>
          <leafValues>-0.325775862 0.0726257563</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.115127407</internalNodes>
          <leafValues>0.0403884165 -0.646262705</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.00167343928</internalNodes>
          <leafValues>0.2730048 -0.100818962</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0452635586</internalNodes>
          <leafValues>0.186624274 -0.1506477</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.0997853801</internalNodes>
          <leafValues>0.0592007004 -0.501848936</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00185123831</internalNodes>
          <leafValues>0.1653229 -0.182933763</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.361810207</internalNodes>
          <leafValues>-0.212324023 0.134540528</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.114186205</internalNodes>
          <leafValues>0.156117916 -0.156630456</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0013220259</internalNodes>
          <leafValues>0.15763548 -0.134166226</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.23155354</internalNodes>
          <leafValues>-0.533515513 0.0367116146</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00789637305</internalNodes>
          <leafValues>0.295011818 -0.0668198317</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.00161245989</internalNodes>
          <leafValues>-0.0621466674 0.277860671</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0027290131</internalNodes>
          <leafValues>-0.453678906 0.0422195792</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0200825334</internalNodes>
          <leafValues>-0.0760226995 0.29711172</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00716511067</internalNodes>
          <leafValues>0.112213597 -0.213792592</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0368237495</internalNodes>
          <leafValues>-0.747501135 0.0212480556</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.031756632</internalNodes>
          <leafValues>0.224214107 -0.0819730759</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0192549042</internalNodes>
          <leafValues>0.0395803787 -0.44843179</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.00497511728</internalNodes>
          <leafValues>0.104705408 -0.181200534</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.077483803</internalNodes>
          <leafValues>-0.0350964703 0.466507673</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.0919408649</internalNodes>
          <leafValues>0.054722324 -0.326262712</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.0144419512</internalNodes>
          <leafValues>0.175421789 -0.123876557</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.385621846</internalNodes>
          <leafValues>-0.643073201 0.0265212506</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.00197299384</internalNodes>
          <leafValues>-0.48850438 0.0309806541</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.00541029871</internalNodes>
          <leafValues>-0.0957854539 0.185030773</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.0387933403</internalNodes>
          <leafValues>0.0305588245 -0.504612923</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.13493979</internalNodes>
          <leafValues>0.0436967388 -0.358066708</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.00760620134</internalNodes>
          <leafValues>-0.0695418641 0.235766023</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0324817821</internalNodes>
          <leafValues>0.0571165606 -0.262115389</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.0601984933</internalNodes>
          <leafValues>-0.407505035 0.041108381</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.0033290009</internalNodes>
          <leafValues>-0.0888271183 0.168425933</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0219324268</internalNodes>
          <leafValues>0.0538576581 -0.287544698</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.0089316275</internalNodes>
          <leafValues>-0.0846033841 0.199092746</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.0003628587</internalNodes>
          <leafValues>-0.101891793 0.150984034</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.00243395194</internalNodes>
          <leafValues>0.0232509989 -0.663681984</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.00927634817</internalNodes>
          <leafValues>0.0581993237 -0.242361486</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0120338723</internalNodes>
          <leafValues>-0.0591179654 0.270887285</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.0632354617</internalNodes>
          <leafValues>-0.953234375 0.0158469919</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.000852905912</internalNodes>
          <leafValues>0.167854518 -0.0838686004</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00208425592</internalNodes>
          <leafValues>-0.0934642628 0.150024995</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.136040598</internalNodes>
          <leafValues>0.0200945474 -0.806172967</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.00509219337</internalNodes>
          <leafValues>-0.741101444 0.0148691526</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.118865445</internalNodes>
          <leafValues>-0.592318058 0.0191343445</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0668902695</internalNodes>
          <leafValues>0.0616242513 -0.223924011</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0553243309</internalNodes>
          <leafValues>-0.387989581 0.0368758589</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.0339897797</internalNodes>
          <leafValues>-0.670769036 0.0193905104</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.0115550896</internalNodes>
          <leafValues>0.235940233 -0.0614891946</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.130736351</internalNodes>
          <leafValues>0.0735684261 -0.187614843</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.314962834</internalNodes>
          <leafValues>-0.549953222 0.0257252213</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.0746313781</internalNodes>
          <leafValues>0.281182498 -0.0578441583</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.00212367205</internalNodes>
          <leafValues>0.0726951882 -0.190736115</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.146347091</internalNodes>
          <leafValues>-0.557671428 0.0238318853</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.496048093</internalNodes>
          <leafValues>0.452124447 -0.0338762701</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.00160401862</internalNodes>
          <leafValues>-0.0794347972 0.182982937</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00335952686</internalNodes>
          <leafValues>0.169581875 -0.0903153941</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0870210528</internalNodes>
          <leafValues>-0.154886216 0.113066047</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.027520407</internalNodes>
          <leafValues>-0.353061199 0.0453480594</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.0912518576</internalNodes>
          <leafValues>0.822236478 -0.0203170795</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00422660867</internalNodes>
          <leafValues>-0.0771416873 0.182898924</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.102124393</internalNodes>
          <leafValues>0.0577093437 -0.218861133</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.00514847832</internalNodes>
          <leafValues>-0.434398085 0.029821923</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.0966268182</internalNodes>
          <leafValues>-0.612662733 0.0179129578</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.395999432</internalNodes>
          <leafValues>0.398141354 -0.0369774587</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.208297968</internalNodes>
          <leafValues>0.0344661847 -0.389669567</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.000100269564</internalNodes>
          <leafValues>0.122723654 -0.105465479</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.00313458079</internalNodes>
          <leafValues>0.0322234482 -0.371311903</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.0333467349</internalNodes>
          <leafValues>-0.215567544 0.0565772094</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00684955716</internalNodes>
          <leafValues>0.178950325 -0.0680578798</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.0051201391</internalNodes>
          <leafValues>0.034826681 -0.382147014</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.00467931572</internalNodes>
          <leafValues>0.104130305 -0.119455934</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00584835466</internalNodes>
          <leafValues>-0.106205031 0.132880792</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.151831478</internalNodes>
          <leafValues>0.439609081 -0.0329008996</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.71669006</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 414 -0.99176693</internalNodes>
          <leafValues>0.506307483 -0.517883956</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0628767535</internalNodes>
          <leafValues>0.418372303 -0.308087915</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.00145634403</internalNodes>
          <leafValues>-0.300071895 0.25987196</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.00201647496</internalNodes>
          <leafValues>0.181239471 -0.312705249</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.00696197757</internalNodes>
          <leafValues>0.16260922 -0.21877405</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00912474282</internalNodes>
          <leafValues>0.435428262 -0.0729486272</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0129712187</internalNodes>
          <leafValues>0.100752681 -0.295880675</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0763511509</internalNodes>
          <leafValues>-0.371263921 0.07352449</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.0311750155</internalNodes>
          <leafValues>-0.584623814 0.0464430414</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.00625261571</internalNodes>
          <leafValues>-0.173452288 0.166395724</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.000513767183</internalNodes>
          <leafValues>-0.116101407 0.211999163</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00219997158</internalNodes>
          <leafValues>-0.128739551 0.166940778</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.0118620656</internalNodes>
          <leafValues>-0.0666173548 0.35171172</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.00235924497</internalNodes>
          <leafValues>0.151722357 -0.141622081</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0691086948</internalNodes>
          <leafValues>0.360207736 -0.0588180795</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -1.37945473</internalNodes>
          <leafValues>0.335325927 -0.0643682778</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.0485923737</internalNodes>
          <leafValues>0.0507105179 -0.440244675</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.0683856308</internalNodes>
          <leafValues>0.0318633877 -0.508341312</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.00295448583</internalNodes>
          <leafValues>0.0277283862 -0.560928404</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.241086215</internalNodes>
          <leafValues>-0.334460318 0.0529266223</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.00339817256</internalNodes>
          <leafValues>0.0818575323 -0.220459223</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0188885108</internalNodes>
          <leafValues>-0.438434035 0.0418177731</leafValues></_>
        <_>
          <internalNodes>0 -1 436 0.00124756549</internalNodes>
          <leafValues>-0.0802921504 0.229501441</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.000826450763</internalNodes>
          <leafValues>0.175587699 -0.117987677</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.136144906</internalNodes>
          <leafValues>-0.499995172 0.0355691127</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.0010748324</internalNodes>
          <leafValues>0.162844047 -0.0929732174</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.0515046529</internalNodes>
          <leafValues>0.0383324809 -0.476635188</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.00103547215</internalNodes>
          <leafValues>0.202634737 -0.086116679</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.00137724238</internalNodes>
          <leafValues>0.100215629 -0.156273991</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.0153383613</internalNodes>
          <leafValues>0.437272221 -0.0501096807</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.0147664752</internalNodes>
          <leafValues>0.0392437018 -0.374866337</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.0147241596</internalNodes>
          <leafValues>-0.0695894063 0.19518277</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.0455103628</internalNodes>
          <leafValues>0.0260652956 -0.500644743</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.185403779</internalNodes>
          <leafValues>0.0576379187 -0.223035038</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.0196789801</internalNodes>
          <leafValues>0.210375354 -0.064841859</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.0224628933</internalNodes>
          <leafValues>0.051276572 -0.260009706</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.00100022065</internalNodes>
          <leafValues>-0.137216061 0.0917137265</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.144211859</internalNodes>
          <leafValues>-0.849922121 0.0147680175</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.00483935745</internalNodes>
          <leafValues>-0.0683219209 0.193418175</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.00829471927</internalNodes>
          <leafValues>0.0365171917 -0.398583859</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.00291522546</internalNodes>
          <leafValues>-0.0821536258 0.169867009</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.0303789116</internalNodes>
          <leafValues>0.0290149897 -0.489601433</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.117431678</internalNodes>
          <leafValues>-0.485740781 0.0254393164</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.335703254</internalNodes>
          <leafValues>0.0211927965 -0.561018705</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.0412040241</internalNodes>
          <leafValues>-0.535668671 0.0226001907</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.0412878767</internalNodes>
          <leafValues>-0.743316412 0.0151980966</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.0369701013</internalNodes>
          <leafValues>-0.385509819 0.0278971344</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0127610862</internalNodes>
          <leafValues>0.11970403 -0.100984506</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.165583134</internalNodes>
          <leafValues>-0.479017526 0.0247953981</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.112762772</internalNodes>
          <leafValues>0.030908484 -0.377451241</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.0098870229</internalNodes>
          <leafValues>-0.106107689 0.135214627</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.00839491654</internalNodes>
          <leafValues>0.244643226 -0.0563094579</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.00310259219</internalNodes>
          <leafValues>-0.429672331 0.0338356383</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.00850005914</internalNodes>
          <leafValues>-0.257188141 0.0465659127</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.0195572041</internalNodes>
          <leafValues>0.029546937 -0.407402307</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.000209036909</internalNodes>
          <leafValues>0.120015077 -0.101147123</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.0147607354</internalNodes>
          <leafValues>0.0771219581 -0.150445968</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.000530011195</internalNodes>
          <leafValues>0.134196371 -0.0881010741</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.00273749651</internalNodes>
          <leafValues>-0.693092287 0.0178957637</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.0758457109</internalNodes>
          <leafValues>-0.667404473 0.0142034348</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.00167322101</internalNodes>
          <leafValues>0.101321734 -0.114763252</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.0128036039</internalNodes>
          <leafValues>-0.0585916527 0.192605525</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.150987476</internalNodes>
          <leafValues>-0.0939485133 0.127364367</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0158857517</internalNodes>
          <leafValues>0.253352374 -0.0624958016</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0114459312</internalNodes>
          <leafValues>0.0392979346 -0.380425453</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.222566038</internalNodes>
          <leafValues>0.0168669913 -0.673068047</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.022887148</internalNodes>
          <leafValues>-0.704912424 0.0147332232</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.00274030678</internalNodes>
          <leafValues>0.0636236146 -0.174534783</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.153379098</internalNodes>
          <leafValues>0.0328386351 -0.324343741</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.00217868574</internalNodes>
          <leafValues>0.108799405 -0.135103032</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.109322183</internalNodes>
          <leafValues>-0.495852143 0.0250390824</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.00374621362</internalNodes>
          <leafValues>-0.951405168 0.00928625837</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.071499452</internalNodes>
          <leafValues>-0.458078891 0.0193960592</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.00295812776</internalNodes>
          <leafValues>0.016257422 -0.574039876</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.178025648</internalNodes>
          <leafValues>-0.767363489 0.0113738272</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.00571101159</internalNodes>
          <leafValues>0.212432206 -0.0563398413</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.00565864798</internalNodes>
          <leafValues>0.0579703636 -0.191316858</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00109000341</internalNodes>
          <leafValues>0.111091666 -0.106626555</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.00120311906</internalNodes>
          <leafValues>-0.0508430526 0.19614163</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.00906614214</internalNodes>
          <leafValues>0.0380479172 -0.267424792</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.79512966</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 494 -0.412906229</internalNodes>
          <leafValues>0.456400752 -0.533622563</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.00195740187</internalNodes>
          <leafValues>-0.389954299 0.201868981</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.0144180693</internalNodes>
          <leafValues>0.178728074 -0.315040916</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.00794938393</internalNodes>
          <leafValues>-0.206284463 0.244973555</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0514466166</internalNodes>
          <leafValues>0.297127157 -0.0956634656</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.0137706762</internalNodes>
          <leafValues>0.22929056 -0.109766312</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.000523321331</internalNodes>
          <leafValues>-0.11613071 0.229381531</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.0124366861</internalNodes>
          <leafValues>0.276339561 -0.100251704</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.0162504464</internalNodes>
          <leafValues>0.0817151368 -0.314985245</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.00122271082</internalNodes>
          <leafValues>-0.129540622 0.17254287</leafValues></_>
        <_>
          <internalNodes>0 -1 504 0.0348186418</internalNodes>
          <leafValues>-0.0624849424 0.375050187</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.106818214</internalNodes>
          <leafValues>0.197730333 -0.108480923</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.0224974267</internalNodes>
          <leafValues>0.0568880364 -0.392805398</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.113639422</internalNodes>
          <leafValues>0.0321964659 -0.552425206</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00783322752</internalNodes>
          <leafValues>-0.0915674046 0.200046882</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.00149424002</internalNodes>
          <leafValues>0.290424436 -0.0573797189</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.00350672938</internalNodes>
          <leafValues>0.0845362395 -0.216352776</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.000114090777</internalNodes>
          <leafValues>0.137196198 -0.114077374</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.000791597588</internalNodes>
          <leafValues>0.121287048 -0.128210083</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.025891684</internalNodes>
          <leafValues>-0.0619429015 0.249955311</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00187158352</internalNodes>
          <leafValues>-0.155006066 0.118186042</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.0730075762</internalNodes>
          <leafValues>0.0631137416 -0.276978552</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.0656725988</internalNodes>
          <leafValues>-0.28256914 0.0677398741</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.0366944931</internalNodes>
          <leafValues>-0.266359329 0.055155091</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.00309716025</internalNodes>
          <leafValues>0.108550034 -0.164814532</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.00480168033</internalNodes>
          <leafValues>-0.0782951862 0.213392094</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.113350034</internalNodes>
          <leafValues>0.0569240227 -0.281297684</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.00297402451</internalNodes>
          <leafValues>0.160273299 -0.124609716</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.00330400374</internalNodes>
          <leafValues>-0.852036953 0.0171292257</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.134107709</internalNodes>
          <leafValues>0.031638667 -0.403478712</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.00991404988</internalNodes>
          <leafValues>0.0340620242 -0.384498984</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.00438632816</internalNodes>
          <leafValues>0.0428775214 -0.305984855</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.0630108044</internalNodes>
          <leafValues>0.0312847681 -0.417569578</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.0278189853</internalNodes>
          <leafValues>-0.406236857 0.0315986462</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.0026125228</internalNodes>
          <leafValues>-0.0974660441 0.172073424</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.139596969</internalNodes>
          <leafValues>0.757753134 -0.015593634</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0173768885</internalNodes>
          <leafValues>-0.0619636253 0.19783254</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.00534938928</internalNodes>
          <leafValues>-0.109931581 0.128548577</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.127179712</internalNodes>
          <leafValues>0.045711372 -0.296683609</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.150128141</internalNodes>
          <leafValues>-0.32855466 0.0401072875</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.00733600743</internalNodes>
          <leafValues>0.037444748 -0.377377152</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.0271127149</internalNodes>
          <leafValues>0.127553359 -0.116097234</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.00407347176</internalNodes>
          <leafValues>-0.0783840045 0.223015472</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.069468528</internalNodes>
          <leafValues>-0.597892284 0.0257897824</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.0417401902</internalNodes>
          <leafValues>-0.0374582335 0.423858672</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.0185288358</internalNodes>
          <leafValues>0.133138299 -0.113808379</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.0185564235</internalNodes>
          <leafValues>0.0187420305 -0.680333555</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.606033206</internalNodes>
          <leafValues>-0.829135418 0.0116694756</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.0557741746</internalNodes>
          <leafValues>-0.213932961 0.0563828349</leafValues></_>
        <_>
          <internalNodes>0 -1 543 0.0214294214</internalNodes>
          <leafValues>0.0410715081 -0.276208729</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.024751462</internalNodes>
          <leafValues>-0.038722571 0.314654261</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.00459849928</internalNodes>
          <leafValues>0.0869262442 -0.14076224</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.00434103282</internalNodes>
          <leafValues>-0.35209471 0.0310345441</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.00359086087</internalNodes>
          <leafValues>0.223941833 -0.0548438951</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.0370344669</internalNodes>
          <leafValues>0.0393303558 -0.310749084</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.123919748</internalNodes>
          <leafValues>-0.704396844 0.0152107226</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.00094391522</internalNodes>
          <leafValues>0.116053276 -0.0988323241</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0118928645</internalNodes>
          <leafValues>-0.436345935 0.028145615</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.00903258473</internalNodes>
          <leafValues>0.284109116 -0.0430179238</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.000195791974</internalNodes>
          <leafValues>-0.151402339 0.0714869127</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.165752649</internalNodes>
          <leafValues>0.0662637427 -0.155550689</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.581928909</internalNodes>
          <leafValues>0.25397408 -0.0427034423</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.412906229</internalNodes>
          <leafValues>-0.137806788 0.0896070451</leafValues></_>
        <_>
          <internalNodes>0 -1 557 0.00795096718</internalNodes>
          <leafValues>-0.155010775 0.0857130066</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.0725005344</internalNodes>
          <leafValues>-0.0198971871 0.556220353</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.0212643538</internalNodes>
          <leafValues>-0.531487226 0.0231859852</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.00355958939</internalNodes>
          <leafValues>-0.0592197366 0.194761321</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.00195125339</internalNodes>
          <leafValues>0.193200544 -0.0618629158</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.039593868</internalNodes>
          <leafValues>0.0217487272 -0.52248621</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.122844942</internalNodes>
          <leafValues>-0.0223829467 0.514280617</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.0815140903</internalNodes>
          <leafValues>0.0310750976 -0.377608031</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.0176821947</internalNodes>
          <leafValues>0.0224485472 -0.443541288</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.00707840314</internalNodes>
          <leafValues>-0.030400753 0.37712577</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.012722848</internalNodes>
          <leafValues>0.0509298816 -0.207535744</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.00500360224</internalNodes>
          <leafValues>0.148659796 -0.0789721459</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.0938311219</internalNodes>
          <leafValues>-0.725781024 0.0142915063</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.00845496729</internalNodes>
          <leafValues>0.471107572 -0.023138836</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.00129947928</internalNodes>
          <leafValues>-0.062256068 0.153268397</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.0183543414</internalNodes>
          <leafValues>0.167558536 -0.0627570301</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.00241492921</internalNodes>
          <leafValues>0.100216836 -0.11418324</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.70206451</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 574 -1.02285171</internalNodes>
          <leafValues>0.403469503 -0.531766951</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.00202254043</internalNodes>
          <leafValues>0.183143035 -0.408596188</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.0517466739</internalNodes>
          <leafValues>0.306289256 -0.229758427</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.00381160108</internalNodes>
          <leafValues>-0.266756177 0.17888549</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.100707024</internalNodes>
          <leafValues>0.220835134 -0.174564436</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00107780809</internalNodes>
          <leafValues>-0.324667007 0.106778227</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.0304442123</internalNodes>
          <leafValues>-0.479849875 0.0592965037</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.0309398659</internalNodes>
          <leafValues>0.121654309 -0.216773793</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.0110231731</internalNodes>
          <leafValues>-0.10802871 0.19289805</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.0024788524</internalNodes>
          <leafValues>-0.0926927924 0.265324444</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0689173937</internalNodes>
          <leafValues>-0.620059609 0.0371609442</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.00419606688</internalNodes>
          <leafValues>0.145016193 -0.155086413</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.00587809924</internalNodes>
          <leafValues>0.251567781 -0.0833785236</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.176475912</internalNodes>
          <leafValues>-0.519333363 0.0399136022</leafValues></_>
        <_>
          <internalNodes>0 -1 588 0.00129989197</internalNodes>
          <leafValues>0.0611656867 -0.302658677</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.0208142214</internalNodes>
          <leafValues>-0.43229267 0.0440000817</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.0171769448</internalNodes>
          <leafValues>-0.071078524 0.248375401</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.0246601962</internalNodes>
          <leafValues>-0.069302775 0.278400838</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.00507479347</internalNodes>
          <leafValues>0.0849046186 -0.191506281</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.0181183554</internalNodes>
          <leafValues>-0.0612414889 0.262932748</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.0144604892</internalNodes>
          <leafValues>0.201621145 -0.0936569124</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.0389343351</internalNodes>
          <leafValues>-0.0369017534 0.456030607</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.0969393775</internalNodes>
          <leafValues>0.0543442592 -0.341413349</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.00742374081</internalNodes>
          <leafValues>-0.10939949 0.157775715</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.00359194493</internalNodes>
          <leafValues>-0.0746171772 0.205710858</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.276840448</internalNodes>
          <leafValues>-0.697054327 0.0211020391</leafValues></_>
        <_>
          <internalNodes>0 -1 600 0.0172415413</internalNodes>
          <leafValues>0.0502219945 -0.258216441</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.0314503163</internalNodes>
          <leafValues>0.169081137 -0.0907789692</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.226314545</internalNodes>
          <leafValues>-0.529607356 0.0308435895</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.0985575542</internalNodes>
          <leafValues>0.0485228561 -0.276835829</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.00375647261</internalNodes>
          <leafValues>-0.134254232 0.123704664</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0062693879</internalNodes>
          <leafValues>0.0556646138 -0.25116387</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.00751471054</internalNodes>
          <leafValues>0.0589189269 -0.239463598</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.0330283791</internalNodes>
          <leafValues>0.0522424206 -0.265032947</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0292341318</internalNodes>
          <leafValues>-0.614987493 0.0207359046</leafValues></_>
        <_>
          <internalNodes>0 -1 609 0.0116113387</internalNodes>
          <leafValues>0.0309205595 -0.396423399</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.00422744919</internalNodes>
          <leafValues>-0.0795181319 0.179050222</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.00141136604</internalNodes>
          <leafValues>-0.101039208 0.13059926</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.00207715901</internalNodes>
          <leafValues>0.205007434 -0.0622432306</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.020560896</internalNodes>
          <leafValues>-0.402543306 0.0361185893</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -1.02285171</internalNodes>
          <leafValues>-0.135845602 0.100959569</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.00204524305</internalNodes>
          <leafValues>-0.0671328157 0.219314367</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.0304109231</internalNodes>
          <leafValues>-0.0485888906 0.280708104</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.0187170766</internalNodes>
          <leafValues>0.17097652 -0.0864089653</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.0203931406</internalNodes>
          <leafValues>-0.683159113 0.0219172873</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.030339662</internalNodes>
          <leafValues>-0.298020035 0.0451347195</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0128027778</internalNodes>
          <leafValues>-0.544077933 0.0246542636</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.0315715298</internalNodes>
          <leafValues>-0.0534198172 0.258637846</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.0240712427</internalNodes>
          <leafValues>0.0194012914 -0.651092112</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.21945706</internalNodes>
          <leafValues>0.488115579 -0.0261336192</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.00284071895</internalNodes>
          <leafValues>-0.21391128 0.0563567802</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.0168288834</internalNodes>
          <leafValues>0.0383076407 -0.321137011</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.112920173</internalNodes>
          <leafValues>0.0468511507 -0.285138011</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.0943014547</internalNodes>
          <leafValues>-0.672484159 0.0156069016</leafValues></_>
        <_>
          <internalNodes>0 -1 628 0.0993639678</internalNodes>
          <leafValues>-0.0177988857 0.645721674</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.116479158</internalNodes>
          <leafValues>-0.0182741545 0.497950852</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.00183927896</internalNodes>
          <leafValues>0.0494706929 -0.247225702</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.171734035</internalNodes>
          <leafValues>-0.610924661 0.0161808413</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.0102471374</internalNodes>
          <leafValues>0.051597815 -0.213421211</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.150141597</internalNodes>
          <leafValues>0.0213998556 -0.523162067</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0144498814</internalNodes>
          <leafValues>0.30245176 -0.0385881029</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.00251049316</internalNodes>
          <leafValues>-0.112999797 0.0970500931</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.00327659934</internalNodes>
          <leafValues>-0.051517155 0.214858755</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0157147478</internalNodes>
          <leafValues>-0.442133099 0.0250750035</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.0225122906</internalNodes>
          <leafValues>-0.648198068 0.0140366005</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.0112436246</internalNodes>
          <leafValues>-0.0342593789 0.363198578</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.00769241434</internalNodes>
          <leafValues>-0.438951969 0.024828691</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.00120363315</internalNodes>
          <leafValues>0.127902165 -0.0833427683</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.0573537573</internalNodes>
          <leafValues>0.0411716066 -0.261024684</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.000490426668</internalNodes>
          <leafValues>-0.0991092026 0.104830436</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.0957567692</internalNodes>
          <leafValues>0.0392023437 -0.24521938</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.00599297602</internalNodes>
          <leafValues>0.0320524126 -0.316859871</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0025901671</internalNodes>
          <leafValues>0.292873591 -0.0379699953</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.105999827</internalNodes>
          <leafValues>0.0165941715 -0.634701192</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0121168848</internalNodes>
          <leafValues>-0.368813038 0.0251425598</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.00488068443</internalNodes>
          <leafValues>-0.0294639841 0.367180824</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.0243379213</internalNodes>
          <leafValues>0.0429233089 -0.248266101</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0884600878</internalNodes>
          <leafValues>-0.838974118 0.011123199</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.00294067548</internalNodes>
          <leafValues>-0.282120168 0.032956861</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0729939342</internalNodes>
          <leafValues>0.409687787 -0.0299757775</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.59428918</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 654 -0.451209724</internalNodes>
          <leafValues>0.410621762 -0.525704801</leafValues></_>
        <_>
          <internalNodes>0 -1 655 0.00242536049</internalNodes>
          <leafValues>-0.399295241 0.185842648</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.628850639</internalNodes>
          <leafValues>0.332117409 -0.164939106</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.00315736118</internalNodes>
          <leafValues>0.172083989 -0.27558279</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.00484814728</internalNodes>
          <leafValues>0.141510278 -0.209130093</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0105869276</internalNodes>
          <leafValues>-0.0900290161 0.28995505</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.00397498813</internalNodes>
          <leafValues>0.134481862 -0.171757698</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.00116029801</internalNodes>
          <leafValues>0.290651947 -0.0823926777</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.000641388644</internalNodes>
          <leafValues>-0.108637944 0.236285657</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.00249209371</internalNodes>
          <leafValues>0.130590588 -0.173699513</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.00247621583</internalNodes>
          <leafValues>-0.0552146174 0.366525352</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.00113813684</internalNodes>
          <leafValues>-0.25983882 0.0733352005</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.0170317292</internalNodes>
          <leafValues>-0.0998391882 0.206362054</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.000674962997</internalNodes>
          <leafValues>-0.103700005 0.185238808</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.201134339</internalNodes>
          <leafValues>0.136326611 -0.146268129</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.00876304042</internalNodes>
          <leafValues>0.0577641837 -0.288080126</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.0055328384</internalNodes>
          <leafValues>-0.061117027 0.272983432</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0129160509</internalNodes>
          <leafValues>0.241911039 -0.0617350973</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.276119769</internalNodes>
          <leafValues>-0.71790415 0.0223544817</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.0186482631</internalNodes>
          <leafValues>-0.296767324 0.0478074215</leafValues></_>
        <_>
          <internalNodes>0 -1 674 0.00112219504</internalNodes>
          <leafValues>0.0673912764 -0.232525796</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.00241624471</internalNodes>
          <leafValues>0.101124436 -0.157024801</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.405280113</internalNodes>
          <leafValues>0.356105775 -0.0419706032</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0196355823</internalNodes>
          <leafValues>0.345556915 -0.0449503548</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.0271257423</internalNodes>
          <leafValues>0.163374379 -0.0890637487</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.126304045</internalNodes>
          <leafValues>0.0399243981 -0.433039904</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.00529783126</internalNodes>
          <leafValues>-0.0476640016 0.334042579</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0545049831</internalNodes>
          <leafValues>-0.601492703 0.02566397</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.016623199</internalNodes>
          <leafValues>0.134073541 -0.109912381</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.0114052817</internalNodes>
          <leafValues>0.176563933 -0.0830395594</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0124512427</internalNodes>
          <leafValues>-0.589408457 0.0260307398</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.0733465254</internalNodes>
          <leafValues>0.0343582965 -0.409174234</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.00150914618</internalNodes>
          <leafValues>0.0357280932 -0.39644599</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0964813456</internalNodes>
          <leafValues>-0.478508532 0.0266863555</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0547646284</internalNodes>
          <leafValues>0.24668476 -0.0562172644</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.0613284148</internalNodes>
          <leafValues>-0.0361589976 0.360219181</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.0145725952</internalNodes>
          <leafValues>0.0483746491 -0.296201944</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.0659659505</internalNodes>
          <leafValues>0.0232397821 -0.534320235</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.00143946614</internalNodes>
          <leafValues>0.0431704894 -0.286873013</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.00165099546</internalNodes>
          <leafValues>0.15626654 -0.0761486441</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.00348730711</internalNodes>
          <leafValues>-0.074868843 0.158744916</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.00593347568</internalNodes>
          <leafValues>-0.381887823 0.0306519885</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.00227773399</internalNodes>
          <leafValues>0.236548141 -0.0588995814</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.00497648725</internalNodes>
          <leafValues>0.0327683128 -0.388684243</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.0605550185</internalNodes>
          <leafValues>-0.187897012 0.0587623604</leafValues></_>
        <_>
          <internalNodes>0 -1 699 0.974272132</internalNodes>
          <leafValues>0.0301743113 -0.382876813</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.000372131763</internalNodes>
          <leafValues>-0.10527838 0.128206685</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.00244696089</internalNodes>
          <leafValues>-0.502891302 0.0233640075</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.00731507968</internalNodes>
          <leafValues>0.228706643 -0.0530509688</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.0035324723</internalNodes>
          <leafValues>-0.0840797424 0.136541799</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.0159394033</internalNodes>
          <leafValues>-0.211781934 0.0544880964</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0251452997</internalNodes>
          <leafValues>0.110815026 -0.101767294</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.0349453315</internalNodes>
          <leafValues>0.0415225402 -0.31611228</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.00158390473</internalNodes>
          <leafValues>-0.49882108 0.0213946234</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.00270456006</internalNodes>
          <leafValues>0.136836618 -0.0807782114</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.0292313285</internalNodes>
          <leafValues>0.0196358748 -0.555738986</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.0485770106</internalNodes>
          <leafValues>-0.376523316 0.0287188683</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.0198541693</internalNodes>
          <leafValues>-0.513018787 0.019963203</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.168273211</internalNodes>
          <leafValues>-0.471150875 0.0205670577</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.0245685726</internalNodes>
          <leafValues>0.0385540575 -0.260590971</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.0129174925</internalNodes>
          <leafValues>0.30866763 -0.0387155563</leafValues></_>
        <_>
          <internalNodes>0 -1 715 0.107561529</internalNodes>
          <leafValues>0.0464599319 -0.266006202</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.00368197169</internalNodes>
          <leafValues>0.223217249 -0.058307983</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.00904701557</internalNodes>
          <leafValues>0.162573755 -0.0626618266</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.00385100464</internalNodes>
          <leafValues>0.104718916 -0.0993394479</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.00110141421</internalNodes>
          <leafValues>0.133948401 -0.0854049176</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.173650384</internalNodes>
          <leafValues>0.0380221084 -0.276650995</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.00128631736</internalNodes>
          <leafValues>-0.401308358 0.0247206539</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.0252708867</internalNodes>
          <leafValues>-0.296244264 0.0310145579</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.0124064572</internalNodes>
          <leafValues>-0.402986288 0.0232585315</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.00179866201</internalNodes>
          <leafValues>-0.0937344655 0.103492104</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.0157362148</internalNodes>
          <leafValues>-0.608829498 0.0161242913</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.00503804628</internalNodes>
          <leafValues>0.0241525378 -0.379976124</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.000472595711</internalNodes>
          <leafValues>0.128611907 -0.0878414512</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.00103756145</internalNodes>
          <leafValues>0.152685642 -0.0711878762</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.0239977203</internalNodes>
          <leafValues>0.0423314534 -0.225994065</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.00308139669</internalNodes>
          <leafValues>-0.0661841035 0.16490455</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.0111715235</internalNodes>
          <leafValues>-0.399112135 0.0224789456</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.160537839</internalNodes>
          <leafValues>0.0309743863 -0.298262775</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00759066409</internalNodes>
          <leafValues>0.146096036 -0.0602006875</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.63471997</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 734 -0.54949832</internalNodes>
          <leafValues>0.352296144 -0.436944187</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.0821394995</internalNodes>
          <leafValues>0.262958258 -0.260894865</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.00321945967</internalNodes>
          <leafValues>-0.332396597 0.19485189</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.0189421568</internalNodes>
          <leafValues>0.230853543 -0.17814742</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00108280231</internalNodes>
          <leafValues>0.122295551 -0.334136546</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.00103956659</internalNodes>
          <leafValues>0.187165394 -0.156124055</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.00489349198</internalNodes>
          <leafValues>0.204432353 -0.116925322</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.121223047</internalNodes>
          <leafValues>0.217397988 -0.119273923</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.114433974</internalNodes>
          <leafValues>0.0789972171 -0.34987694</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.0296492558</internalNodes>
          <leafValues>0.0464742146 -0.402914286</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0018322689</internalNodes>
          <leafValues>0.191092059 -0.114688024</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.0281522647</internalNodes>
          <leafValues>-0.0542685799 0.35619539</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.00184374908</internalNodes>
          <leafValues>0.104312241 -0.186821431</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.0379207432</internalNodes>
          <leafValues>-0.36893785 0.0545044206</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.00438655261</internalNodes>
          <leafValues>0.24920401 -0.0773904398</leafValues></_>
        <_>
          <internalNodes>0 -1 749 0.0131387115</internalNodes>
          <leafValues>-0.159617111 0.105034962</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.113001525</internalNodes>
          <leafValues>-0.395784795 0.0430072695</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.230931371</internalNodes>
          <leafValues>-0.466254234 0.0343920551</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.21895127</internalNodes>
          <leafValues>-0.381415665 0.0384630747</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.000577597646</internalNodes>
          <leafValues>0.168616399 -0.092544049</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.00198960374</internalNodes>
          <leafValues>-0.0762496665 0.198634461</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.150975138</internalNodes>
          <leafValues>0.0362176336 -0.531248391</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.123478435</internalNodes>
          <leafValues>0.0788445398 -0.195295841</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.0853710324</internalNodes>
          <leafValues>0.326956302 -0.0486050136</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.00207491149</internalNodes>
          <leafValues>-0.0974882618 0.15322049</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.00176801626</internalNodes>
          <leafValues>-0.0935929641 0.187520787</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.132242173</internalNodes>
          <leafValues>0.053964451 -0.307732463</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.00695196632</internalNodes>
          <leafValues>0.101482235 -0.161700666</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.0664771497</internalNodes>
          <leafValues>0.0478697047 -0.362285554</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.0494470447</internalNodes>
          <leafValues>-0.18551892 0.0693254694</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.00258903997</internalNodes>
          <leafValues>0.154917538 -0.0882583708</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.010166307</internalNodes>
          <leafValues>0.0611014403 -0.205127284</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.00151390524</internalNodes>
          <leafValues>0.191830873 -0.0684580356</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.0234887749</internalNodes>
          <leafValues>-0.111223727 0.115801007</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.15761891</internalNodes>
          <leafValues>-0.83856684 0.0149297295</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.0834531933</internalNodes>
          <leafValues>-0.0296045654 0.456717163</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.0016664979</internalNodes>
          <leafValues>-0.510076642 0.0249237288</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.000770049519</internalNodes>
          <leafValues>0.100238629 -0.116740853</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.280697167</internalNodes>
          <leafValues>-0.444376856 0.0306820087</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.064794153</internalNodes>
          <leafValues>-0.605227113 0.0181795005</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.0165059138</internalNodes>
          <leafValues>-0.28726089 0.0398593582</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.0283503942</internalNodes>
          <leafValues>0.0354661793 -0.338389069</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.031212531</internalNodes>
          <leafValues>0.125216365 -0.130666316</leafValues></_>
        <_>
          <internalNodes>0 -1 777 0.00253056758</internalNodes>
          <leafValues>-0.0913180038 0.141658604</leafValues></_>
        <_>
          <internalNodes>0 -1 778 0.00146684004</internalNodes>
          <leafValues>-0.0907592997 0.146855548</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.00538999401</internalNodes>
          <leafValues>-0.0999170467 0.137576669</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.00108600105</internalNodes>
          <leafValues>-0.0905720964 0.139696985</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.0105332676</internalNodes>
          <leafValues>-0.444912076 0.0263450835</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.0814442784</internalNodes>
          <leafValues>-0.639794409 0.0157923456</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.000104353472</internalNodes>
          <leafValues>0.118656188 -0.100145437</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.388926178</internalNodes>
          <leafValues>0.0424416289 -0.255427867</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0671338439</internalNodes>
          <leafValues>-0.257251918 0.0447817557</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.018997062</internalNodes>
          <leafValues>-0.476385891 0.0229229052</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.311577857</internalNodes>
          <leafValues>-0.832894146 0.0113680335</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.00477335462</internalNodes>
          <leafValues>0.0239501819 -0.394961119</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.0521488711</internalNodes>
          <leafValues>0.0617603324 -0.168789566</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.0185923502</internalNodes>
          <leafValues>-0.174263582 0.0651219487</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.400743097</internalNodes>
          <leafValues>0.283297449 -0.0476175994</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.0155756213</internalNodes>
          <leafValues>0.0335305333 -0.33882907</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.0616082996</internalNodes>
          <leafValues>-0.522619128 0.0204747524</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.00783336535</internalNodes>
          <leafValues>-0.0594988093 0.177674457</leafValues></_>
        <_>
          <internalNodes>0 -1 795 0.108048864</internalNodes>
          <leafValues>0.0244963076 -0.449638575</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.0126188379</internalNodes>
          <leafValues>0.0446500741 -0.224742159</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.288838923</internalNodes>
          <leafValues>-0.399750322 0.0262810774</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.113051966</internalNodes>
          <leafValues>-0.26234898 0.0430251062</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.0517788306</internalNodes>
          <leafValues>0.248018622 -0.0423672274</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.00100092054</internalNodes>
          <leafValues>0.14037019 -0.0871424824</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.000252625701</internalNodes>
          <leafValues>-0.0750797614 0.130523086</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.00170488586</internalNodes>
          <leafValues>-0.246230677 0.0459282547</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.0202020332</internalNodes>
          <leafValues>-0.38852036 0.0239219218</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.100709319</internalNodes>
          <leafValues>-0.0152248088 0.659288824</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.00422728807</internalNodes>
          <leafValues>0.105484806 -0.0934899747</leafValues></_>
        <_>
          <internalNodes>0 -1 806 0.0283558965</internalNodes>
          <leafValues>0.0366826542 -0.269588798</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.230242699</internalNodes>
          <leafValues>-0.0259326231 0.383103997</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.00345148565</internalNodes>
          <leafValues>-0.033605326 0.27432549</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.00387186906</internalNodes>
          <leafValues>0.0285548102 -0.365106612</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.00947933085</internalNodes>
          <leafValues>-0.520387053 0.0166862179</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.00196494348</internalNodes>
          <leafValues>-0.0676972792 0.136807948</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.0122561269</internalNodes>
          <leafValues>-0.924529016 0.0097787343</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.217284411</internalNodes>
          <leafValues>-0.435893595 0.0181237403</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.67929971</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 814 -0.849394619</internalNodes>
          <leafValues>0.355474293 -0.427395552</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.00177293853</internalNodes>
          <leafValues>0.169400901 -0.375494987</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.120155938</internalNodes>
          <leafValues>0.304357409 -0.213198766</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.00214134506</internalNodes>
          <leafValues>-0.347818494 0.151704088</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0147917867</internalNodes>
          <leafValues>0.120644256 -0.234301701</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0476601087</internalNodes>
          <leafValues>0.194500566 -0.168435395</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.00450243102</internalNodes>
          <leafValues>-0.16550152 0.159023479</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.0178537723</internalNodes>
          <leafValues>-0.0773120821 0.302712888</leafValues></_>
        <_>
          <internalNodes>0 -1 822 0.0636357367</internalNodes>
          <leafValues>0.0760931596 -0.296498626</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.0158420578</internalNodes>
          <leafValues>0.0651068911 -0.29267168</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.00240007462</internalNodes>
          <leafValues>-0.115315005 0.162365109</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.049920395</internalNodes>
          <leafValues>-0.0372976549 0.490784168</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.00138099969</internalNodes>
          <leafValues>0.122754462 -0.200713158</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.0289064758</internalNodes>
          <leafValues>0.102186091 -0.175700948</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.260579884</internalNodes>
          <leafValues>-0.490156919 0.0303550288</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.0768806338</internalNodes>
          <leafValues>-0.63122052 0.0222330224</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0128755411</internalNodes>
          <leafValues>0.0348722413 -0.41541931</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.0151185319</internalNodes>
          <leafValues>-0.0969049856 0.201068863</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.0186320841</internalNodes>
          <leafValues>0.209785476 -0.0778661594</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.0225727707</internalNodes>
          <leafValues>-0.648357332 0.025894979</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.00521475216</internalNodes>
          <leafValues>0.229514837 -0.0600470752</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.287426233</internalNodes>
          <leafValues>0.537886739 -0.0248872302</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.0513556898</internalNodes>
          <leafValues>-0.0879779682 0.168865785</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0147535158</internalNodes>
          <leafValues>0.112812445 -0.135245904</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.0476172566</internalNodes>
          <leafValues>-0.411212891 0.0352348611</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.00975694694</internalNodes>
          <leafValues>0.0367182866 -0.339044094</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.104725607</internalNodes>
          <leafValues>0.0229599923 -0.520610571</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.00440999307</internalNodes>
          <leafValues>-0.0634462684 0.216670796</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.144277036</internalNodes>
          <leafValues>-0.370361358 0.0344949067</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.0917680115</internalNodes>
          <leafValues>0.0391346104 -0.279425591</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.0560968928</internalNodes>
          <leafValues>-0.170386523 0.0790133253</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.00156694616</internalNodes>
          <leafValues>0.14552781 -0.0764106885</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.161551863</internalNodes>
          <leafValues>-0.504000187 0.0227987971</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.0193399098</internalNodes>
          <leafValues>-0.422797114 0.0254552346</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.139985591</internalNodes>
          <leafValues>-0.499681175 0.0202755034</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.018531248</internalNodes>
          <leafValues>0.283253878 -0.0463142283</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0473848581</internalNodes>
          <leafValues>0.0239405651 -0.484385312</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0476480536</internalNodes>
          <leafValues>-0.292219371 0.0364266001</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.00177212514</internalNodes>
          <leafValues>0.17415753 -0.0677631348</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.170902014</internalNodes>
          <leafValues>0.613093793 -0.0183244906</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.0696568787</internalNodes>
          <leafValues>0.0255604032 -0.469204366</leafValues></_>
        <_>
          <internalNodes>0 -1 855 0.00319581013</internalNodes>
          <leafValues>-0.133161917 0.0809253454</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.0876494721</internalNodes>
          <leafValues>0.0700029954 -0.182878152</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.185850337</internalNodes>
          <leafValues>-0.366866142 0.0288328752</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.0127817569</internalNodes>
          <leafValues>0.146291852 -0.0713316575</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.0459855869</internalNodes>
          <leafValues>-0.151070699 0.0648874417</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.00308583817</internalNodes>
          <leafValues>0.0348964706 -0.295266688</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.00209184922</internalNodes>
          <leafValues>0.0490677804 -0.20321174</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.0490472391</internalNodes>
          <leafValues>-0.0315659195 0.41331026</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.0104793441</internalNodes>
          <leafValues>0.182143927 -0.0524676442</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.0855370462</internalNodes>
          <leafValues>0.116127357 -0.0859953165</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.22372365</internalNodes>
          <leafValues>-0.639407456 0.0169653352</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.488500863</internalNodes>
          <leafValues>0.235346556 -0.0399123989</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0857224166</internalNodes>
          <leafValues>-0.11132288 0.0832162648</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.417292953</internalNodes>
          <leafValues>0.257224441 -0.0464695394</leafValues></_>
        <_>
          <internalNodes>0 -1 869 0.0143585</internalNodes>
          <leafValues>-0.0559002347 0.184430674</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.00285366736</internalNodes>
          <leafValues>0.0724022686 -0.162940994</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0751386732</internalNodes>
          <leafValues>-0.0728219822 0.172278568</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.00456454093</internalNodes>
          <leafValues>0.0988879651 -0.123082258</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.00245568762</internalNodes>
          <leafValues>0.173229992 -0.0592598021</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.0105859926</internalNodes>
          <leafValues>0.240496889 -0.0395069495</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.00256014615</internalNodes>
          <leafValues>-0.351959467 0.0301097948</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.0113798715</internalNodes>
          <leafValues>0.281473279 -0.035842102</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.00138298818</internalNodes>
          <leafValues>-0.159297466 0.0682289824</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.00379283354</internalNodes>
          <leafValues>-0.0741357803 0.137135684</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.0102634616</internalNodes>
          <leafValues>0.164557368 -0.0854848698</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.0486022346</internalNodes>
          <leafValues>-0.400999993 0.024749307</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.00039398548</internalNodes>
          <leafValues>0.135832563 -0.0750423074</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.0230286513</internalNodes>
          <leafValues>0.0296361223 -0.329389751</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.101651803</internalNodes>
          <leafValues>-0.0244468451 0.416832805</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.0113777556</internalNodes>
          <leafValues>0.0252829939 -0.456630886</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.386793315</internalNodes>
          <leafValues>-0.0165201314 0.544153869</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.0220806208</internalNodes>
          <leafValues>0.0517824404 -0.198315084</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.36248064</internalNodes>
          <leafValues>-0.371271491 0.0231091566</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.00228888984</internalNodes>
          <leafValues>0.0839764476 -0.126148626</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.0144680012</internalNodes>
          <leafValues>-0.234775394 0.0353225656</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.00216832943</internalNodes>
          <leafValues>-0.0779303759 0.114120618</leafValues></_>
        <_>
          <internalNodes>0 -1 891 0.00201186305</internalNodes>
          <leafValues>-0.115972847 0.0841641054</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.0900441706</internalNodes>
          <leafValues>-0.0245340709 0.398093134</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.204165086</internalNodes>
          <leafValues>0.0152587323 -0.779712677</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.67211342</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 894 -1.17032385</internalNodes>
          <leafValues>0.344288975 -0.383472264</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.00102388265</internalNodes>
          <leafValues>-0.485817909 0.142924219</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0128903184</internalNodes>
          <leafValues>0.14767769 -0.37397787</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.0148379402</internalNodes>
          <leafValues>0.103248924 -0.508822501</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.0145290531</internalNodes>
          <leafValues>0.188560635 -0.187772349</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0839366838</internalNodes>
          <leafValues>0.333967865 -0.105792478</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.00297283265</internalNodes>
          <leafValues>0.145322114 -0.182076916</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.00171496999</internalNodes>
          <leafValues>0.125247583 -0.156168282</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.258430392</internalNodes>
          <leafValues>-0.594264686 0.0311422516</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.000987621024</internalNodes>
          <leafValues>0.23965627 -0.0796650127</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.00424097292</internalNodes>
          <leafValues>-0.174962431 0.103764243</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.147631943</internalNodes>
          <leafValues>-0.568436027 0.0281141493</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.0210112296</internalNodes>
          <leafValues>-0.505969882 0.0286956299</leafValues></_>
        <_>
          <internalNodes>0 -1 907 0.0203045197</internalNodes>
          <leafValues>-0.0611825287 0.312662393</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.00988305174</internalNodes>
          <leafValues>0.147247538 -0.115525402</leafValues></_>
        <_>
          <internalNodes>0 -1 909 0.178470522</internalNodes>
          <leafValues>-0.0381518826 0.449278474</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.0781098753</internalNodes>
          <leafValues>0.0285649449 -0.586770535</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.00123935356</internalNodes>
          <leafValues>0.156385034 -0.0973523185</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.00592571497</internalNodes>
          <leafValues>-0.0478104278 0.302302718</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.0207011774</internalNodes>
          <leafValues>0.217493206 -0.0772305727</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.00183747732</internalNodes>
          <leafValues>0.147041574 -0.106568582</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.120498374</internalNodes>
          <leafValues>-0.408782214 0.033717595</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.12269485</internalNodes>
          <leafValues>0.210884184 -0.0699953809</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.105802387</internalNodes>
          <leafValues>0.0568271056 -0.267454982</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.29656285</internalNodes>
          <leafValues>-0.674119115 0.019609306</leafValues></_>
        <_>
          <internalNodes>0 -1 919 0.0138262995</internalNodes>
          <leafValues>0.0424612574 -0.289075851</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.00846374873</internalNodes>
          <leafValues>-0.105021037 0.120915301</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.0554324985</internalNodes>
          <leafValues>-0.245318308 0.0574720502</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.0322513953</internalNodes>
          <leafValues>-0.255691975 0.0525512882</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0193355065</internalNodes>
          <leafValues>0.0288839806 -0.446288943</leafValues></_>
        <_>
          <internalNodes>0 -1 924 0.0964351445</internalNodes>
          <leafValues>-0.0192767419 0.734314978</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0175742414</internalNodes>
          <leafValues>-0.72353214 0.0207937919</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.0190082956</internalNodes>
          <leafValues>-0.447062641 0.0248269718</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.00278190803</internalNodes>
          <leafValues>0.145179689 -0.098365657</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.00571834715</internalNodes>
          <leafValues>0.0814014599 -0.149449497</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.0453652591</internalNodes>
          <leafValues>-0.0875933841 0.203467727</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.0126212183</internalNodes>
          <leafValues>-0.0703296363 0.219405979</leafValues></_>
        <_>
          <internalNodes>0 -1 931 -0.0105176307</internalNodes>
          <leafValues>0.0738426 -0.193886101</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.0120334933</internalNodes>
          <leafValues>-0.0584654249 0.208599359</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.10325215</internalNodes>
          <leafValues>0.0229162648 -0.52928102</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.00155429309</internalNodes>
          <leafValues>-0.099593848 0.125984699</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.0153911598</internalNodes>
          <leafValues>-0.0745123476 0.1559439</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.138561979</internalNodes>
          <leafValues>0.60691011 -0.0193956196</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.0356425792</internalNodes>
          <leafValues>-0.537896812 0.0235271193</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.100559041</internalNodes>
          <leafValues>-0.275548846 0.0403722599</leafValues></_>
        <_>
          <internalNodes>0 -1 939 0.0476792604</internalNodes>
          <leafValues>0.0748440176 -0.180938482</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.0456300974</internalNodes>
          <leafValues>0.343210518 -0.0361354239</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.370817363</internalNodes>
          <leafValues>-0.555375397 0.0220010113</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.328531504</internalNodes>
          <leafValues>-0.363543391 0.0278291106</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.256246269</internalNodes>
          <leafValues>-0.396029145 0.0261562411</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.00894788466</internalNodes>
          <leafValues>0.0301882867 -0.35259673</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.0283641331</internalNodes>
          <leafValues>-0.0516359247 0.221100807</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.00524167996</internalNodes>
          <leafValues>0.0192433447 -0.56519419</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.0183264911</internalNodes>
          <leafValues>0.219417661 -0.0495083816</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.0019557639</internalNodes>
          <leafValues>0.0434904248 -0.260667652</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.0620674938</internalNodes>
          <leafValues>-0.026891876 0.407992899</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.00111432117</internalNodes>
          <leafValues>0.131808177 -0.0863137096</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.000312721415</internalNodes>
          <leafValues>0.0511368886 -0.225041747</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.0687211752</internalNodes>
          <leafValues>-0.621421516 0.0166702382</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.004726368</internalNodes>
          <leafValues>0.0164831933 -0.533242762</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.000709431304</internalNodes>
          <leafValues>-0.0560798422 0.190198526</leafValues></_>
        <_>
          <internalNodes>0 -1 955 0.0218293592</internalNodes>
          <leafValues>-0.0495508574 0.214928791</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.000391601207</internalNodes>
          <leafValues>-0.0809078366 0.12193092</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0015401186</internalNodes>
          <leafValues>0.116488732 -0.0886777863</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0208226964</internalNodes>
          <leafValues>0.232803673 -0.0448852926</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.150908411</internalNodes>
          <leafValues>0.0355598368 -0.320276439</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.0182014108</internalNodes>
          <leafValues>-0.833167315 0.0113130528</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0927425325</internalNodes>
          <leafValues>0.384266227 -0.0299209338</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.00419980194</internalNodes>
          <leafValues>0.0761334896 -0.156113252</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.0714996606</internalNodes>
          <leafValues>-0.0151552036 0.725511611</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.0102232033</internalNodes>
          <leafValues>-0.653887808 0.0175493248</leafValues></_>
        <_>
          <internalNodes>0 -1 965 0.129886359</internalNodes>
          <leafValues>0.0354309492 -0.259436756</leafValues></_>
        <_>
          <internalNodes>0 -1 966 0.00226762611</internalNodes>
          <leafValues>-0.0710172504 0.142859459</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.0237913039</internalNodes>
          <leafValues>0.0846748054 -0.125973821</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.0133956876</internalNodes>
          <leafValues>-0.259023011 0.0370222665</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.0360507853</internalNodes>
          <leafValues>-0.0249785502 0.398461699</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.213615075</internalNodes>
          <leafValues>0.474948615 -0.0194439515</leafValues></_>
        <_>
          <internalNodes>0 -1 971 -0.00581204426</internalNodes>
          <leafValues>0.0650122315 -0.162138849</leafValues></_>
        <_>
          <internalNodes>0 -1 972 -0.0539364442</internalNodes>
          <leafValues>-0.104450859 0.108936176</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.0234660916</internalNodes>
          <leafValues>0.026856726 -0.368081778</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.56325817</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 974 -0.172106579</internalNodes>
          <leafValues>0.307651877 -0.501832068</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.165967077</internalNodes>
          <leafValues>0.218830749 -0.351789534</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.0727798194</internalNodes>
          <leafValues>0.266658723 -0.197922006</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.00349799404</internalNodes>
          <leafValues>0.142525047 -0.247664601</leafValues></_>
        <_>
          <internalNodes>0 -1 978 0.0149793699</internalNodes>
          <leafValues>0.0805024579 -0.370738506</leafValues></_>
        <_>
          <internalNodes>0 -1 979 -0.0079506319</internalNodes>
          <leafValues>0.129006237 -0.221922055</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.00319059752</internalNodes>
          <leafValues>-0.137717664 0.151920915</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.0381206125</internalNodes>
          <leafValues>0.493100643 -0.0399937071</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.00225277897</internalNodes>
          <leafValues>-0.170195639 0.118830167</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.0132510681</internalNodes>
          <leafValues>-0.600995719 0.0279280227</leafValues></_>
        <_>
          <internalNodes>0 -1 984 0.0783229396</internalNodes>
          <leafValues>0.025995478 -0.544874489</leafValues></_>
        <_>
          <internalNodes>0 -1 985 0.000498986221</internalNodes>
          <leafValues>-0.0944330692 0.174449608</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.0125042964</internalNodes>
          <leafValues>-0.200320512 0.0845458657</leafValues></_>
        <_>
          <internalNodes>0 -1 987 -0.0979326367</internalNodes>
          <leafValues>-0.639652252 0.0272406526</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.00377979781</internalNodes>
          <leafValues>-0.157115057 0.100678265</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.123136058</internalNodes>
          <leafValues>-0.443081319 0.0310564302</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0202040263</internalNodes>
          <leafValues>-0.229756877 0.0620152615</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.284697145</internalNodes>
          <leafValues>0.243317157 -0.0684752837</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.350549608</internalNodes>
          <leafValues>-0.642288625 0.0230317973</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.00249860086</internalNodes>
          <leafValues>-0.0877247751 0.153154403</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.0133563513</internalNodes>
          <leafValues>-0.565772712 0.0275031086</leafValues></_>
        <_>
          <internalNodes>0 -1 995 0.0387565568</internalNodes>
          <leafValues>0.0269564111 -0.437846184</leafValues></_>
        <_>
          <internalNodes>0 -1 996 0.0527458191</internalNodes>
          <leafValues>0.06479536 -0.200066268</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.0324487612</internalNodes>
          <leafValues>0.0707308128 -0.199586004</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.161598146</internalNodes>
          <leafValues>-0.0315216705 0.482821316</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.0441520661</internalNodes>
          <leafValues>-0.0362524651 0.315579236</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.00388480397</internalNodes>
          <leafValues>0.119972184 -0.111209765</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.00648477999</internalNodes>
          <leafValues>0.139461339 -0.0934100077</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0818068981</internalNodes>
          <leafValues>0.0605808794 -0.219875455</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0314304493</internalNodes>
          <leafValues>0.151449203 -0.0849481747</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 0.0287845023</internalNodes>
          <leafValues>0.030344734 -0.463678658</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.000998205389</internalNodes>
          <leafValues>-0.0770748332 0.154468089</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 0.00299111521</internalNodes>
          <leafValues>-0.12695995 0.0899278</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.00062484201</internalNodes>
          <leafValues>-0.0757979751 0.154740527</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.00281399977</internalNodes>
          <leafValues>-0.0950200036 0.129775137</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.0101126423</internalNodes>
          <leafValues>0.0195938349 -0.629447222</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.109955847</internalNodes>
          <leafValues>-0.0189483482 0.773511052</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.0648415238</internalNodes>
          <leafValues>-0.607526183 0.02411725</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.0629407763</internalNodes>
          <leafValues>-0.217425317 0.0556645542</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.0314974561</internalNodes>
          <leafValues>0.118995957 -0.102956988</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.0100308489</internalNodes>
          <leafValues>-0.513440788 0.0264522471</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.0906161964</internalNodes>
          <leafValues>0.172762215 -0.0735756308</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.0273773484</internalNodes>
          <leafValues>-0.334759951 0.0350424461</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.0999342203</internalNodes>
          <leafValues>-0.787648976 0.0129054282</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.0031673694</internalNodes>
          <leafValues>0.0852291062 -0.123692356</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.00360219413</internalNodes>
          <leafValues>0.137357041 -0.076565221</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.0451470688</internalNodes>
          <leafValues>-0.0261655059 0.478391737</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.00556452107</internalNodes>
          <leafValues>0.212494776 -0.0521111526</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 0.000996272545</internalNodes>
          <leafValues>-0.0668323189 0.16569598</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.00114618242</internalNodes>
          <leafValues>-0.0836447999 0.127251968</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.0099682007</internalNodes>
          <leafValues>-0.551507056 0.0194235146</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.229947478</internalNodes>
          <leafValues>0.537807047 -0.0221605953</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 0.00203299592</internalNodes>
          <leafValues>-0.0971522778 0.114120334</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.00480195181</internalNodes>
          <leafValues>0.216956973 -0.0587948933</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 0.00428345054</internalNodes>
          <leafValues>0.0467021056 -0.240269929</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.0139750708</internalNodes>
          <leafValues>-0.511243105 0.0180471819</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.00103226444</internalNodes>
          <leafValues>-0.0804575682 0.118744701</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.0533470362</internalNodes>
          <leafValues>-0.329543948 0.033010833</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.113599338</internalNodes>
          <leafValues>-0.561351001 0.0165322591</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.000803838251</internalNodes>
          <leafValues>0.135950446 -0.0667019486</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.00157999736</internalNodes>
          <leafValues>-0.0943935141 0.159818843</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 -0.0267011598</internalNodes>
          <leafValues>-0.361847252 0.0279501788</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.0118839126</internalNodes>
          <leafValues>0.0224265736 -0.401878715</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.21201843</internalNodes>
          <leafValues>0.0158327892 -0.564614594</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.183940619</internalNodes>
          <leafValues>0.0377220176 -0.249486879</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.0226847082</internalNodes>
          <leafValues>-0.652525067 0.0142349312</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 0.00626143999</internalNodes>
          <leafValues>-0.0983279645 0.100545913</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 -0.19287391</internalNodes>
          <leafValues>-0.543821454 0.0179134179</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.126352578</internalNodes>
          <leafValues>0.0386479646 -0.248355508</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.0210464038</internalNodes>
          <leafValues>-0.0366998762 0.292002946</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.0822427198</internalNodes>
          <leafValues>-0.838087201 0.0115575511</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.0292705037</internalNodes>
          <leafValues>-0.266920328 0.0318628885</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.0157418083</internalNodes>
          <leafValues>0.0175220016 -0.500177741</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.0267062224</internalNodes>
          <leafValues>0.0162735078 -0.505865633</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 0.00232200557</internalNodes>
          <leafValues>0.0152569311 -0.549239516</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.115224659</internalNodes>
          <leafValues>-0.814600825 0.00935110729</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.0754725561</internalNodes>
          <leafValues>-0.613819897 0.011912927</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.00188583101</internalNodes>
          <leafValues>0.119581036 -0.0738407969</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 -0.00904637575</internalNodes>
          <leafValues>-0.524564981 0.0166258588</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.0039232336</internalNodes>
          <leafValues>-0.063151218 0.146375999</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.60862255</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1054 -0.242676929</internalNodes>
          <leafValues>0.33719483 -0.460574627</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.00110993232</internalNodes>
          <leafValues>0.138407692 -0.369612992</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.138382673</internalNodes>
          <leafValues>0.322814912 -0.177241296</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.00207819277</internalNodes>
          <leafValues>0.163767561 -0.310183704</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.0180942863</internalNodes>
          <leafValues>-0.341136783 0.0863189101</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 -0.0800842568</internalNodes>
          <leafValues>0.375208616 -0.0707253218</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.00172481046</internalNodes>
          <leafValues>0.264844269 -0.0859099701</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.000848872354</internalNodes>
          <leafValues>0.141145661 -0.146682769</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.0206570812</internalNodes>
          <leafValues>0.112122484 -0.170404777</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.0374680683</internalNodes>
          <leafValues>-0.0593314059 0.348896146</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.00356086157</internalNodes>
          <leafValues>-0.180799291 0.0939959288</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 -0.0100886598</internalNodes>
          <leafValues>0.330148727 -0.0529675521</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.00256142253</internalNodes>
          <leafValues>-0.106349975 0.191425622</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.00131544773</internalNodes>
          <leafValues>-0.134540603 0.12561512</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.00190761732</internalNodes>
          <leafValues>0.0378159545 -0.389563054</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.0450835377</internalNodes>
          <leafValues>-0.0402370058 0.389688283</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.0350112654</internalNodes>
          <leafValues>0.0726202056 -0.230232954</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 0.144983172</internalNodes>
          <leafValues>0.0368050039 -0.380328625</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.00291147456</internalNodes>
          <leafValues>0.0928377956 -0.153639168</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 -0.242676929</internalNodes>
          <leafValues>-0.134400144 0.134576738</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 -1.33304381</internalNodes>
          <leafValues>0.220325634 -0.0805494115</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.291090399</internalNodes>
          <leafValues>-0.516210914 0.0333524421</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.000337450649</internalNodes>
          <leafValues>0.118819952 -0.10864</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.0500889421</internalNodes>
          <leafValues>-0.183796912 0.0710046515</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.0249354672</internalNodes>
          <leafValues>0.0403121002 -0.314207077</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 0.0783873871</internalNodes>
          <leafValues>0.0369398259 -0.346584707</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 -0.0322973579</internalNodes>
          <leafValues>-0.525027156 0.0241488982</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 -0.0152421407</internalNodes>
          <leafValues>-0.485336691 0.0243042037</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.0798697472</internalNodes>
          <leafValues>-0.0807865486 0.1514768</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 0.0150780175</internalNodes>
          <leafValues>0.0321850665 -0.411360532</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.00883932784</internalNodes>
          <leafValues>0.296494782 -0.0475017764</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -0.00671169162</internalNodes>
          <leafValues>-0.844155848 0.0160516351</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.0444447026</internalNodes>
          <leafValues>0.0276348758 -0.405632436</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.166006446</internalNodes>
          <leafValues>0.013833533 -0.771614194</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.106676489</internalNodes>
          <leafValues>-0.0251185056 0.575007498</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.0195126198</internalNodes>
          <leafValues>-0.0969679579 0.126631051</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 -0.00755339116</internalNodes>
          <leafValues>0.319994152 -0.0429530777</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 -0.00140237412</internalNodes>
          <leafValues>0.101896912 -0.122810826</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 0.158297792</internalNodes>
          <leafValues>0.024424145 -0.481998235</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.0307914224</internalNodes>
          <leafValues>0.148412555 -0.0790989473</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.0049432423</internalNodes>
          <leafValues>-0.0839389041 0.14672567</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.0226838049</internalNodes>
          <leafValues>-0.43434602 0.0297212452</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.0189830568</internalNodes>
          <leafValues>-0.374899179 0.0322752036</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.00388977677</internalNodes>
          <leafValues>0.0962621048 -0.118158646</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.277107775</internalNodes>
          <leafValues>-0.375049382 0.0348154269</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.0349851139</internalNodes>
          <leafValues>-0.197133765 0.0608960651</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 0.0250528678</internalNodes>
          <leafValues>0.0306414347 -0.359730542</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 0.018641986</internalNodes>
          <leafValues>0.0371779613 -0.30077371</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.0102621093</internalNodes>
          <leafValues>0.315428197 -0.0384568013</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 0.00100153475</internalNodes>
          <leafValues>-0.16488713 0.0710336044</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 -0.00332092214</internalNodes>
          <leafValues>0.0825921372 -0.154874787</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.0082281502</internalNodes>
          <leafValues>-0.498506755 0.0230357219</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 0.0793895721</internalNodes>
          <leafValues>0.0298794098 -0.349118054</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.164355695</internalNodes>
          <leafValues>-0.0203323103 0.563380837</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.244270638</internalNodes>
          <leafValues>-0.363865316 0.0332182012</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0.186523005</internalNodes>
          <leafValues>0.0233883802 -0.417652518</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.000280079723</internalNodes>
          <leafValues>-0.107804894 0.099945806</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.00518920366</internalNodes>
          <leafValues>0.0313024782 -0.352024704</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.00428700354</internalNodes>
          <leafValues>-0.0712702125 0.141602769</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 0.00917964615</internalNodes>
          <leafValues>-0.0905033872 0.177091509</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.000638827565</internalNodes>
          <leafValues>-0.0692601278 0.157210395</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.00388210127</internalNodes>
          <leafValues>0.0326383449 -0.358159333</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.0100910449</internalNodes>
          <leafValues>-0.334498405 0.0273449067</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 0.00406546611</internalNodes>
          <leafValues>-0.0541724227 0.169720978</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.00823204219</internalNodes>
          <leafValues>0.162376985 -0.0681696981</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 0.00570201781</internalNodes>
          <leafValues>0.10807243 -0.0941576809</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.0895314515</internalNodes>
          <leafValues>-0.641133308 0.015299255</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 0.0023401198</internalNodes>
          <leafValues>-0.072615996 0.131049201</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.0113789383</internalNodes>
          <leafValues>0.0236465372 -0.421421379</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 0.00363332429</internalNodes>
          <leafValues>-0.0629893839 0.160858557</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 0.00257504592</internalNodes>
          <leafValues>0.0337771438 -0.285541117</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.0845923945</internalNodes>
          <leafValues>-0.595891535 0.0149753084</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.00356075331</internalNodes>
          <leafValues>0.0940663368 -0.114840031</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.0119832624</internalNodes>
          <leafValues>0.0574814565 -0.167055771</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 0.000624557666</internalNodes>
          <leafValues>-0.101040535 0.0935393944</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.00316743227</internalNodes>
          <leafValues>0.101060547 -0.0868606418</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 -0.0367681086</internalNodes>
          <leafValues>-0.477651864 0.0201771874</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 -0.000950542628</internalNodes>
          <leafValues>0.114214607 -0.0807315782</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.00285602594</internalNodes>
          <leafValues>-0.0870873332 0.128840074</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 0.00730708148</internalNodes>
          <leafValues>0.0174901187 -0.520596027</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.70632803</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1134 -0.839006662</internalNodes>
          <leafValues>0.278702438 -0.39239639</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 -0.0101740416</internalNodes>
          <leafValues>0.137240872 -0.422707647</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.0188984722</internalNodes>
          <leafValues>-0.28472355 0.167435989</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 0.00706239883</internalNodes>
          <leafValues>-0.212333679 0.175534949</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.0305448957</internalNodes>
          <leafValues>0.240961999 -0.136591122</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.00200780504</internalNodes>
          <leafValues>0.115551732 -0.283394754</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.000938852085</internalNodes>
          <leafValues>-0.312690347 0.0840312392</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 0.107670039</internalNodes>
          <leafValues>0.0337792598 -0.60574311</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 0.023493968</internalNodes>
          <leafValues>-0.0864047334 0.247018918</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.00123296177</internalNodes>
          <leafValues>0.167712539 -0.106332161</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.0186282992</internalNodes>
          <leafValues>0.0860648826 -0.199733257</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.00749454461</internalNodes>
          <leafValues>-0.0355830602 0.492652476</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.0108418604</internalNodes>
          <leafValues>-0.11391075 0.146597028</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.0105861891</internalNodes>
          <leafValues>-0.422878295 0.0401748829</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.0296845846</internalNodes>
          <leafValues>0.169614837 -0.109258331</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.00059516076</internalNodes>
          <leafValues>-0.106436521 0.180457801</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.130370319</internalNodes>
          <leafValues>-0.707317173 0.0233955439</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.35767895</internalNodes>
          <leafValues>0.598622441 -0.0314340964</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 -0.0184387751</internalNodes>
          <leafValues>0.202706844 -0.080392167</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.00169639383</internalNodes>
          <leafValues>0.200918078 -0.0773329511</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 0.00464201719</internalNodes>
          <leafValues>0.184590727 -0.101986349</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.00115682906</internalNodes>
          <leafValues>0.159870073 -0.102024004</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.0196511112</internalNodes>
          <leafValues>-0.26529339 0.0518564209</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.323796898</internalNodes>
          <leafValues>0.431040227 -0.0405268148</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.299051166</internalNodes>
          <leafValues>-0.482076973 0.0350812748</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 -0.00106348447</internalNodes>
          <leafValues>0.213404 -0.0821031705</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 0.0048008794</internalNodes>
          <leafValues>0.0766242817 -0.17942901</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.10631457</internalNodes>
          <leafValues>-0.517570555 0.0283746179</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.0187857635</internalNodes>
          <leafValues>0.0526178628 -0.222237408</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.00681476155</internalNodes>
          <leafValues>0.233581915 -0.0697534159</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.000875443104</internalNodes>
          <leafValues>-0.0963925272 0.154150113</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 0.00962079875</internalNodes>
          <leafValues>0.0350149088 -0.347421616</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.250078917</internalNodes>
          <leafValues>-0.393523514 0.0270036329</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 0.000674875453</internalNodes>
          <leafValues>0.0672749132 -0.167745799</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 -0.0157719757</internalNodes>
          <leafValues>0.186976418 -0.0577714965</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 0.000891690492</internalNodes>
          <leafValues>-0.0673716441 0.175915331</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0079551246</internalNodes>
          <leafValues>0.112126805 -0.115917355</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.0296415612</internalNodes>
          <leafValues>0.0667317584 -0.207355827</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0210372414</internalNodes>
          <leafValues>0.0447074734 -0.285507083</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.0821553543</internalNodes>
          <leafValues>-0.0169991199 0.735514164</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.00629714504</internalNodes>
          <leafValues>-0.615632474 0.0214068685</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 0.0610015094</internalNodes>
          <leafValues>0.0240024067 -0.412987411</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.0395586044</internalNodes>
          <leafValues>-0.425668418 0.0237952117</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.0254232064</internalNodes>
          <leafValues>0.033100497 -0.341998219</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.00136818935</internalNodes>
          <leafValues>-0.229182258 0.0502209961</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 0.0160532482</internalNodes>
          <leafValues>0.0170878917 -0.64402312</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.00761207705</internalNodes>
          <leafValues>-0.0625829101 0.192199096</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.354658961</internalNodes>
          <leafValues>-0.785721302 0.0136158308</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 0.00315118721</internalNodes>
          <leafValues>-0.0701845586 0.153259888</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 0.00435314793</internalNodes>
          <leafValues>-0.0977680832 0.127179682</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 0.0227920655</internalNodes>
          <leafValues>-0.0654097795 0.172563121</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.00319668162</internalNodes>
          <leafValues>-0.096811071 0.148330867</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.0674411654</internalNodes>
          <leafValues>0.0506493524 -0.24185884</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 -0.0253986362</internalNodes>
          <leafValues>-0.211605549 0.0577627011</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.402566284</internalNodes>
          <leafValues>0.242956802 -0.052216839</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.0204365589</internalNodes>
          <leafValues>-0.237992913 0.0461151898</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.0137745626</internalNodes>
          <leafValues>-0.0358550809 0.374169439</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.00166554376</internalNodes>
          <leafValues>-0.094085753 0.108965658</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -0.0133269671</internalNodes>
          <leafValues>-0.322742879 0.0319931693</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.00237759948</internalNodes>
          <leafValues>0.148921296 -0.0691520795</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 0.0408747345</internalNodes>
          <leafValues>0.0282792374 -0.353821248</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 0.022361476</internalNodes>
          <leafValues>0.0119779799 -0.731761932</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.0364597179</internalNodes>
          <leafValues>-0.401294023 0.022274822</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0334043428</internalNodes>
          <leafValues>-0.596168339 0.0158203132</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.0815550908</internalNodes>
          <leafValues>-0.0163535569 0.705278456</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 -0.137388378</internalNodes>
          <leafValues>0.165236503 -0.0599845722</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.00367501844</internalNodes>
          <leafValues>-0.0856970102 0.154329926</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.102924049</internalNodes>
          <leafValues>-0.208101228 0.0526321791</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 -0.0207878109</internalNodes>
          <leafValues>0.141392604 -0.0880481601</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.0394524708</internalNodes>
          <leafValues>-0.497053981 0.02208196</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.00310391001</internalNodes>
          <leafValues>0.122913115 -0.0832943246</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.00208861846</internalNodes>
          <leafValues>0.151548073 -0.0705284998</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.0490876287</internalNodes>
          <leafValues>-0.361758143 0.0271557998</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.0161817707</internalNodes>
          <leafValues>0.0437681712 -0.211640462</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 -0.0162499212</internalNodes>
          <leafValues>0.275583208 -0.0365869328</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.0742598176</internalNodes>
          <leafValues>-0.33368367 0.0319256224</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 0.180035219</internalNodes>
          <leafValues>0.0239803605 -0.424649447</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.0400550142</internalNodes>
          <leafValues>0.0972452834 -0.109919898</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -0.0106251342</internalNodes>
          <leafValues>-0.106425159 0.103791311</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.00740315625</internalNodes>
          <leafValues>0.132585555 -0.08333949</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.65965414</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1214 -0.173729807</internalNodes>
          <leafValues>0.262790024 -0.419852793</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.126999617</internalNodes>
          <leafValues>0.275129974 -0.207167372</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 -0.0020975736</internalNodes>
          <leafValues>0.164000899 -0.409500599</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 -0.00234181155</internalNodes>
          <leafValues>0.125060737 -0.2993204</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 0.00197044481</internalNodes>
          <leafValues>-0.342906892 0.0875495151</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 -0.0427055582</internalNodes>
          <leafValues>0.127601877 -0.232641578</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.0351394638</internalNodes>
          <leafValues>0.526490867 -0.0485492758</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.0169765763</internalNodes>
          <leafValues>-0.587695837 0.0433964729</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 0.00323379016</internalNodes>
          <leafValues>-0.188324153 0.119096898</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.174461141</internalNodes>
          <leafValues>0.179690078 -0.131932348</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 -0.0827286541</internalNodes>
          <leafValues>-0.682795703 0.0304874796</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 0.00905192085</internalNodes>
          <leafValues>-0.0580998249 0.37160331</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.00878108479</internalNodes>
          <leafValues>0.102449127 -0.21280247</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.0123474579</internalNodes>
          <leafValues>-0.0935941115 0.22122176</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 0.0143845547</internalNodes>
          <leafValues>-0.0945506319 0.216992125</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 0.0713817924</internalNodes>
          <leafValues>0.0575326048 -0.28557387</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 0.0145571195</internalNodes>
          <leafValues>-0.109696351 0.193088993</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 -0.0200028904</internalNodes>
          <leafValues>-0.547878265 0.0320015512</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 -0.0115797222</internalNodes>
          <leafValues>0.247317046 -0.0722793713</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 -0.00411373284</internalNodes>
          <leafValues>0.284511745 -0.0543078221</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.0286848322</internalNodes>
          <leafValues>-0.595284522 0.0267766342</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.0067515634</internalNodes>
          <leafValues>0.127084419 -0.110493675</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 0.000654395204</internalNodes>
          <leafValues>-0.0897323787 0.17778039</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 0.00450934796</internalNodes>
          <leafValues>-0.0668889582 0.212169126</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.0110571645</internalNodes>
          <leafValues>0.1475517 -0.0980014727</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 -0.00644588098</internalNodes>
          <leafValues>0.259463012 -0.0728672594</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 0.00282026059</internalNodes>
          <leafValues>-0.0927014649 0.17717427</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 0.0803301409</internalNodes>
          <leafValues>0.0584618561 -0.248251572</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.0537429824</internalNodes>
          <leafValues>0.0734109506 -0.250643164</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.295062542</internalNodes>
          <leafValues>-0.694427669 0.0179388449</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 0.00288450485</internalNodes>
          <leafValues>-0.124432467 0.10690672</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 -0.0881317258</internalNodes>
          <leafValues>-0.605006397 0.0208276697</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.131687701</internalNodes>
          <leafValues>-0.176582143 0.0748198405</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.342352509</internalNodes>
          <leafValues>0.708894849 -0.0192411318</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 -0.0902414918</internalNodes>
          <leafValues>-0.466796607 0.0264843926</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 0.0248030592</internalNodes>
          <leafValues>-0.0596768744 0.205967769</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 0.155074567</internalNodes>
          <leafValues>0.0219099484 -0.542021751</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.0168684535</internalNodes>
          <leafValues>-0.478992283 0.0215619039</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 0.0266095381</internalNodes>
          <leafValues>0.0245451555 -0.414416462</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 -0.235612094</internalNodes>
          <leafValues>-0.485350013 0.0206453465</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 0.026563853</internalNodes>
          <leafValues>-0.0324184559 0.35084331</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 0.00826997682</internalNodes>
          <leafValues>0.0337516144 -0.363092542</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.0813003629</internalNodes>
          <leafValues>-0.279988825 0.0350264907</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 0.0714018866</internalNodes>
          <leafValues>0.0402972549 -0.276789993</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.0162689798</internalNodes>
          <leafValues>0.088485308 -0.125243634</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 0.125912935</internalNodes>
          <leafValues>0.0246583335 -0.465049922</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 0.0101600243</internalNodes>
          <leafValues>0.0234847032 -0.410615981</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 0.00112391519</internalNodes>
          <leafValues>-0.0624106303 0.18948099</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 -0.0200465862</internalNodes>
          <leafValues>0.197824493 -0.0560519807</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 0.126679212</internalNodes>
          <leafValues>0.048505675 -0.29108724</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 0.0392904282</internalNodes>
          <leafValues>0.0451959781 -0.244456291</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 0.0017188054</internalNodes>
          <leafValues>0.0339259505 -0.310065478</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.00218277238</internalNodes>
          <leafValues>0.144803166 -0.0791701302</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 0.0117128883</internalNodes>
          <leafValues>0.0425440483 -0.276273727</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 -0.00170282787</internalNodes>
          <leafValues>0.100053541 -0.107352912</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 -0.00156981067</internalNodes>
          <leafValues>0.110515177 -0.0945127681</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 0.00110374193</internalNodes>
          <leafValues>-0.122656889 0.0866978616</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 -0.00255413307</internalNodes>
          <leafValues>0.182637602 -0.056023106</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.00983339921</internalNodes>
          <leafValues>-0.235450238 0.0434377603</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 0.00109960255</internalNodes>
          <leafValues>-0.0760864988 0.135877609</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0031735911</internalNodes>
          <leafValues>0.161545426 -0.0838331655</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 0.0245251227</internalNodes>
          <leafValues>0.031363491 -0.342543155</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.112599261</internalNodes>
          <leafValues>-0.385880589 0.0273173787</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 -0.0230035782</internalNodes>
          <leafValues>-0.692492843 0.0140019208</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 0.05864802</internalNodes>
          <leafValues>-0.0247638207 0.438840657</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 0.14993009</internalNodes>
          <leafValues>0.0227858294 -0.463387311</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 0.0732636675</internalNodes>
          <leafValues>-0.0335000567 0.329486221</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.00430874433</internalNodes>
          <leafValues>-0.0540978238 0.182184845</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 -0.0881171972</internalNodes>
          <leafValues>-0.656909466 0.0143606504</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 -0.0584576726</internalNodes>
          <leafValues>-0.243027642 0.0363074802</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 -0.00421028864</internalNodes>
          <leafValues>0.127794415 -0.0727703273</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 0.016744107</internalNodes>
          <leafValues>0.0259989481 -0.401764333</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 0.0151962843</internalNodes>
          <leafValues>-0.0468753912 0.203757912</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 -0.00198070216</internalNodes>
          <leafValues>-0.341714919 0.0305180587</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.0209761374</internalNodes>
          <leafValues>-0.714511454 0.0126076229</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 0.00410815515</internalNodes>
          <leafValues>-0.027037248 0.389307767</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.0179086924</internalNodes>
          <leafValues>0.0938379467 -0.136854976</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 0.0126973186</internalNodes>
          <leafValues>0.0282061659 -0.329924524</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 0.000770603307</internalNodes>
          <leafValues>-0.0711194947 0.147432789</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 0.0164551958</internalNodes>
          <leafValues>0.0155030349 -0.677754998</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 1 6 -1.0</_><_>7 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 9 -1.0</_><_>7 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 15 -1.0</_><_>12 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 3 -1.0</_><_>11 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 3 -1.0</_><_>3 8 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 2 -1.0</_><_>14 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 8 4 -1.0</_><_>1 4 4 2 2.0</_><_>5 6 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 3 -1.0</_><_>1 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 7 2 -1.0</_><_>1 0 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 9 -1.0</_><_>13 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 4 -1.0</_><_>3 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 6 -1.0</_><_>3 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 2 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 8 -1.0</_><_>11 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 3 -1.0</_><_>8 10 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 7 -1.0</_><_>0 1 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 9 9 -1.0</_><_>3 1 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 13 -1.0</_><_>2 2 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 7 10 -1.0</_><_>8 3 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 3 -1.0</_><_>4 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 11 3 -1.0</_><_>4 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 6 -1.0</_><_>1 1 15 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 5 2 -1.0</_><_>3 10 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 4 3 -1.0</_><_>3 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 14 -1.0</_><_>12 2 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 9 3 -1.0</_><_>0 11 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 6 -1.0</_><_>11 3 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 3 -1.0</_><_>1 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 8 15 -1.0</_><_>7 5 8 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 3 -1.0</_><_>0 5 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>4 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 2 -1.0</_><_>10 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 13 10 -1.0</_><_>2 0 13 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>2 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 8 3 -1.0</_><_>2 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 5 6 -1.0</_><_>5 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 5 3 -1.0</_><_>0 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 6 -1.0</_><_>13 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 9 -1.0</_><_>12 2 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 2 -1.0</_><_>12 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 6 12 -1.0</_><_>2 1 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 2 -1.0</_><_>3 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 2 -1.0</_><_>5 0 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 11 -1.0</_><_>3 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 16 -1.0</_><_>11 0 1 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 3 -1.0</_><_>2 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 6 -1.0</_><_>1 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 9 -1.0</_><_>12 2 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 3 -1.0</_><_>7 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 2 -1.0</_><_>6 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 14 10 -1.0</_><_>1 2 14 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 5 8 -1.0</_><_>3 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>7 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 1 15 -1.0</_><_>8 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 2 -1.0</_><_>4 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 3 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 5 3 -1.0</_><_>9 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 8 -1.0</_><_>2 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 1 4 -1.0</_><_>7 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 6 -1.0</_><_>12 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>7 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 3 6 -1.0</_><_>7 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 8 -1.0</_><_>6 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 10 -1.0</_><_>10 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 6 -1.0</_><_>4 6 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 3 -1.0</_><_>14 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 6 -1.0</_><_>1 8 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 11 -1.0</_><_>2 0 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 3 -1.0</_><_>5 10 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 0 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 0 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 2 -1.0</_><_>5 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 2 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 13 3 -1.0</_><_>2 9 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 10 -1.0</_><_>14 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 2 -1.0</_><_>1 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 15 -1.0</_><_>0 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 12 6 -1.0</_><_>5 3 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 5 3 -1.0</_><_>3 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 9 -1.0</_><_>7 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 4 -1.0</_><_>2 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 4 5 -1.0</_><_>8 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 12 -1.0</_><_>0 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 1 -1.0</_><_>12 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 1 3 -1.0</_><_>7 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 10 -1.0</_><_>2 5 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 4 -1.0</_><_>8 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 1 2.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 1 12 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 11 2 -1.0</_><_>1 1 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 8 -1.0</_><_>1 4 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 3 -1.0</_><_>0 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 9 1 -1.0</_><_>7 10 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 8 -1.0</_><_>2 1 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 10 -1.0</_><_>15 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 15 6 1 -1.0</_><_>0 15 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 1 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>6 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 5 2 -1.0</_><_>11 12 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 3 2 -1.0</_><_>8 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 4 2 -1.0</_><_>11 0 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 3 6 -1.0</_><_>9 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 2 -1.0</_><_>13 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 15 10 1 -1.0</_><_>6 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 3 -1.0</_><_>2 7 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 8 1 -1.0</_><_>1 3 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 6 -1.0</_><_>5 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 4 -1.0</_><_>12 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 8 -1.0</_><_>12 2 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 10 2 -1.0</_><_>3 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 7 -1.0</_><_>12 7 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 3 -1.0</_><_>4 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 6 -1.0</_><_>3 2 1 3 2.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 4 -1.0</_><_>2 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 8 -1.0</_><_>12 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 2 -1.0</_><_>11 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 10 -1.0</_><_>2 5 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 3 -1.0</_><_>3 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 6 -1.0</_><_>4 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 6 -1.0</_><_>7 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 8 -1.0</_><_>4 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 3 -1.0</_><_>1 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 6 -1.0</_><_>4 5 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 4 -1.0</_><_>1 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 2 -1.0</_><_>4 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 12 4 3 -1.0</_><_>10 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 3 9 -1.0</_><_>12 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 12 -1.0</_><_>0 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 11 -1.0</_><_>9 0 3 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 2 3 -1.0</_><_>1 13 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 6 3 -1.0</_><_>2 13 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 5 6 -1.0</_><_>1 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 13 8 -1.0</_><_>1 5 13 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 8 -1.0</_><_>8 4 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 1 -1.0</_><_>6 12 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 2 -1.0</_><_>10 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 4 -1.0</_><_>1 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 3 -1.0</_><_>2 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 8 -1.0</_><_>14 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 12 -1.0</_><_>11 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 9 -1.0</_><_>11 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 2 -1.0</_><_>1 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 2 -1.0</_><_>4 6 2 1 2.0</_><_>6 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 4 12 -1.0</_><_>2 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 3 -1.0</_><_>7 5 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 4 -1.0</_><_>0 7 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 8 -1.0</_><_>3 4 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 8 -1.0</_><_>0 1 2 4 2.0</_><_>2 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 6 -1.0</_><_>12 2 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 2 -1.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 8 -1.0</_><_>0 4 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 2 -1.0</_><_>5 1 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 9 12 -1.0</_><_>4 4 3 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 6 -1.0</_><_>3 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 11 6 -1.0</_><_>2 8 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 6 13 -1.0</_><_>3 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 10 6 -1.0</_><_>2 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 4 2 -1.0</_><_>3 13 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 10 -1.0</_><_>8 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 10 16 -1.0</_><_>2 0 10 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 3 -1.0</_><_>9 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 7 15 -1.0</_><_>9 6 7 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 9 -1.0</_><_>11 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 11 4 3 -1.0</_><_>11 11 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 2 -1.0</_><_>9 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 3 -1.0</_><_>0 7 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 5 3 -1.0</_><_>1 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 6 -1.0</_><_>0 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 2 -1.0</_><_>2 3 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 6 -1.0</_><_>3 7 6 3 2.0</_><_>9 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 10 -1.0</_><_>3 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 1 3 -1.0</_><_>10 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 2 10 -1.0</_><_>4 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 9 -1.0</_><_>14 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 1 -1.0</_><_>7 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 2 -1.0</_><_>12 3 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 4 -1.0</_><_>2 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 4 -1.0</_><_>0 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 4 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 8 -1.0</_><_>7 7 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 12 12 -1.0</_><_>3 4 12 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 2 -1.0</_><_>2 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 3 -1.0</_><_>13 12 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>5 8 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 15 -1.0</_><_>3 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 4 -1.0</_><_>14 12 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 2 -1.0</_><_>6 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 4 4 -1.0</_><_>6 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 3 -1.0</_><_>7 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 14 8 -1.0</_><_>0 5 7 4 2.0</_><_>7 9 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 6 -1.0</_><_>3 5 6 3 2.0</_><_>9 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>11 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 2 4 -1.0</_><_>10 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 15 -1.0</_><_>11 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 12 15 -1.0</_><_>1 5 12 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 3 -1.0</_><_>6 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 4 -1.0</_><_>5 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 3 -1.0</_><_>5 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 11 -1.0</_><_>2 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 5 -1.0</_><_>1 6 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 8 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 6 -1.0</_><_>2 7 6 3 2.0</_><_>8 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>1 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 2 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 11 8 -1.0</_><_>1 5 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 6 -1.0</_><_>3 9 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 15 -1.0</_><_>2 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 9 3 -1.0</_><_>7 12 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 11 -1.0</_><_>12 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 6 1 -1.0</_><_>2 11 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 8 2 -1.0</_><_>7 12 4 1 2.0</_><_>11 13 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>4 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 1 2 -1.0</_><_>4 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 15 10 1 -1.0</_><_>4 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 9 3 -1.0</_><_>1 14 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 10 -1.0</_><_>1 0 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 3 10 -1.0</_><_>3 2 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 13 -1.0</_><_>13 1 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 2 -1.0</_><_>3 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 2 -1.0</_><_>12 1 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 12 6 -1.0</_><_>0 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 2 2 -1.0</_><_>7 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 4 9 -1.0</_><_>5 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 12 12 -1.0</_><_>5 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 4 -1.0</_><_>7 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 6 4 -1.0</_><_>6 0 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 2 2 -1.0</_><_>0 13 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 6 -1.0</_><_>4 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 2 4 -1.0</_><_>3 3 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 12 2 -1.0</_><_>1 14 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 14 -1.0</_><_>3 0 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 5 16 -1.0</_><_>6 0 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 5 6 -1.0</_><_>8 11 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 3 1 -1.0</_><_>9 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 3 -1.0</_><_>3 0 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 3 3 -1.0</_><_>6 3 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 6 6 -1.0</_><_>10 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 6 -1.0</_><_>8 8 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 7 6 -1.0</_><_>7 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 3 2.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>12 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 2 -1.0</_><_>9 8 2 1 2.0</_><_>11 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>12 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 8 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>12 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 6 -1.0</_><_>2 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 3 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 7 -1.0</_><_>5 8 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 3 -1.0</_><_>6 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 16 10 -1.0</_><_>0 3 8 5 2.0</_><_>8 8 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 2 -1.0</_><_>8 6 3 1 2.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 4 2 -1.0</_><_>1 12 2 1 2.0</_><_>3 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 8 6 -1.0</_><_>4 10 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 12 -1.0</_><_>2 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 3 -1.0</_><_>0 9 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 7 6 -1.0</_><_>3 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 3 -1.0</_><_>5 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 8 -1.0</_><_>4 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 6 -1.0</_><_>4 6 4 3 2.0</_><_>8 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 6 -1.0</_><_>4 6 4 3 2.0</_><_>8 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 3 -1.0</_><_>2 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 11 -1.0</_><_>2 0 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 3 -1.0</_><_>0 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 8 4 -1.0</_><_>3 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 2 2 -1.0</_><_>13 12 1 1 2.0</_><_>14 13 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 4 -1.0</_><_>1 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 5 2 -1.0</_><_>3 1 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 6 -1.0</_><_>13 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 7 6 -1.0</_><_>6 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 2 2 -1.0</_><_>5 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 5 8 -1.0</_><_>10 3 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 6 -1.0</_><_>10 7 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 9 -1.0</_><_>15 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 11 9 -1.0</_><_>1 4 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 1 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 2 -1.0</_><_>0 3 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 8 -1.0</_><_>4 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 10 2 -1.0</_><_>5 4 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 6 6 -1.0</_><_>3 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 10 -1.0</_><_>1 6 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 4 1 -1.0</_><_>11 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 13 8 -1.0</_><_>3 8 13 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 11 6 -1.0</_><_>2 5 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 1 2 -1.0</_><_>7 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 11 4 2 -1.0</_><_>11 11 2 1 2.0</_><_>13 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 2 9 -1.0</_><_>13 10 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 13 3 3 -1.0</_><_>11 14 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 12 -1.0</_><_>14 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 3 -1.0</_><_>5 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>7 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 12 -1.0</_><_>5 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 3 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 4 -1.0</_><_>4 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 1 3 -1.0</_><_>6 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 11 -1.0</_><_>2 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 9 -1.0</_><_>13 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 6 -1.0</_><_>5 9 1 3 2.0</_><_>6 12 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 2 8 -1.0</_><_>6 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 3 -1.0</_><_>12 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 12 -1.0</_><_>5 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 13 3 -1.0</_><_>0 11 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 3 -1.0</_><_>13 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 9 -1.0</_><_>4 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>6 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 1 -1.0</_><_>9 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 1 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 8 -1.0</_><_>1 1 1 4 2.0</_><_>2 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 9 -1.0</_><_>0 5 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 6 3 -1.0</_><_>5 14 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 5 2 -1.0</_><_>7 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 4 5 -1.0</_><_>1 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 9 -1.0</_><_>1 4 14 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 12 -1.0</_><_>2 0 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 1 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 7 6 -1.0</_><_>0 4 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 3 3 -1.0</_><_>1 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 10 -1.0</_><_>10 6 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 4 -1.0</_><_>7 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 2 8 6 2.0</_><_>8 8 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 6 -1.0</_><_>0 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 11 3 -1.0</_><_>5 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 12 -1.0</_><_>2 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 3 -1.0</_><_>2 5 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 2 -1.0</_><_>9 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 1 3 -1.0</_><_>11 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 10 -1.0</_><_>11 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 2 -1.0</_><_>12 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 11 -1.0</_><_>4 3 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 6 2 -1.0</_><_>0 13 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 1 2 -1.0</_><_>10 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 10 -1.0</_><_>2 6 10 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 5 10 -1.0</_><_>4 3 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 3 3 -1.0</_><_>7 14 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 11 -1.0</_><_>8 5 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 6 -1.0</_><_>4 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 2 -1.0</_><_>7 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 10 -1.0</_><_>2 0 3 5 2.0</_><_>5 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 1 2 -1.0</_><_>9 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 6 -1.0</_><_>4 7 4 3 2.0</_><_>8 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 14 3 1 -1.0</_><_>7 14 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 11 6 -1.0</_><_>4 4 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 3 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 6 -1.0</_><_>15 0 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 2 -1.0</_><_>9 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 4 -1.0</_><_>15 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 5 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 7 -1.0</_><_>12 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 7 -1.0</_><_>5 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>3 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 6 -1.0</_><_>9 9 2 3 2.0</_><_>11 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 3 -1.0</_><_>11 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 10 -1.0</_><_>2 3 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 6 -1.0</_><_>10 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 10 2 -1.0</_><_>1 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 4 -1.0</_><_>2 9 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 1 -1.0</_><_>3 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 1 2 -1.0</_><_>13 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 5 -1.0</_><_>9 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 13 6 -1.0</_><_>1 9 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 1 -1.0</_><_>3 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 9 -1.0</_><_>3 6 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 6 -1.0</_><_>2 8 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 3 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 2 -1.0</_><_>15 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 10 -1.0</_><_>10 3 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 6 3 -1.0</_><_>3 13 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 3 -1.0</_><_>1 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 2 2.0</_><_>8 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 9 -1.0</_><_>15 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 12 2 -1.0</_><_>3 13 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 3 -1.0</_><_>5 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 6 -1.0</_><_>3 9 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 11 4 -1.0</_><_>4 9 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 2 -1.0</_><_>2 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 6 -1.0</_><_>3 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 10 -1.0</_><_>2 3 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 6 -1.0</_><_>6 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 5 2.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 11 -1.0</_><_>11 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 15 -1.0</_><_>11 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 8 -1.0</_><_>3 5 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 8 3 -1.0</_><_>5 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 6 -1.0</_><_>6 8 4 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 3 -1.0</_><_>1 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 1 -1.0</_><_>6 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 2 -1.0</_><_>2 4 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 9 9 -1.0</_><_>3 3 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 2 -1.0</_><_>1 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 1 -1.0</_><_>9 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 8 -1.0</_><_>14 0 1 4 2.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 9 -1.0</_><_>0 3 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 13 6 -1.0</_><_>0 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 8 3 -1.0</_><_>8 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 14 -1.0</_><_>14 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 2 -1.0</_><_>5 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 2 -1.0</_><_>5 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 7 -1.0</_><_>2 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 4 -1.0</_><_>4 3 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 8 6 -1.0</_><_>3 2 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 14 -1.0</_><_>14 1 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 9 -1.0</_><_>14 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 3 -1.0</_><_>7 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 16 4 -1.0</_><_>0 10 8 2 2.0</_><_>8 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 2 2 -1.0</_><_>9 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 3 2 -1.0</_><_>6 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 6 -1.0</_><_>8 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 12 3 -1.0</_><_>4 10 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 9 -1.0</_><_>1 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 5 -1.0</_><_>10 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 15 -1.0</_><_>1 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 9 -1.0</_><_>1 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 1 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 4 -1.0</_><_>9 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 2 -1.0</_><_>9 6 3 1 2.0</_><_>12 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 6 -1.0</_><_>4 3 4 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 1 -1.0</_><_>7 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 6 -1.0</_><_>6 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 7 3 -1.0</_><_>8 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 6 -1.0</_><_>6 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 6 -1.0</_><_>3 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 6 -1.0</_><_>1 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 12 -1.0</_><_>10 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 12 -1.0</_><_>0 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 6 -1.0</_><_>5 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 6 -1.0</_><_>3 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 2 -1.0</_><_>0 1 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 11 -1.0</_><_>1 1 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 7 -1.0</_><_>4 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 2 -1.0</_><_>12 6 2 1 2.0</_><_>14 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 9 -1.0</_><_>0 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 1 -1.0</_><_>5 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 3 -1.0</_><_>4 9 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 8 -1.0</_><_>6 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 4 -1.0</_><_>15 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 4 -1.0</_><_>6 2 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 6 -1.0</_><_>4 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 15 -1.0</_><_>5 1 4 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 2 -1.0</_><_>3 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 8 2 -1.0</_><_>0 13 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 8 10 -1.0</_><_>2 5 4 5 2.0</_><_>6 10 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 1 15 -1.0</_><_>4 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 3 -1.0</_><_>4 9 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 8 -1.0</_><_>0 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 2 -1.0</_><_>2 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 2 -1.0</_><_>5 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 9 -1.0</_><_>0 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 1 -1.0</_><_>5 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 6 -1.0</_><_>10 11 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 4 -1.0</_><_>4 4 1 2 2.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 8 -1.0</_><_>4 6 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 1 4 -1.0</_><_>2 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 3 -1.0</_><_>10 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 9 1 -1.0</_><_>5 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 3 2.0</_><_>8 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 3 -1.0</_><_>13 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 7 6 -1.0</_><_>9 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 3 -1.0</_><_>10 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 1 -1.0</_><_>5 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 11 -1.0</_><_>8 4 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 11 -1.0</_><_>12 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 3 -1.0</_><_>7 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 2 6 -1.0</_><_>8 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 9 5 -1.0</_><_>8 1 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 12 -1.0</_><_>7 5 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 10 -1.0</_><_>5 1 1 5 2.0</_><_>6 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 6 -1.0</_><_>12 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 1 2 -1.0</_><_>6 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 9 -1.0</_><_>2 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 13 -1.0</_><_>5 0 5 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 8 1 -1.0</_><_>0 12 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 9 -1.0</_><_>13 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 8 -1.0</_><_>2 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 10 3 -1.0</_><_>6 7 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 6 -1.0</_><_>0 6 6 3 2.0</_><_>6 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 1 6 -1.0</_><_>8 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 3 -1.0</_><_>10 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 3 -1.0</_><_>5 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 5 3 -1.0</_><_>11 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 3 -1.0</_><_>15 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 4 -1.0</_><_>3 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 7 3 -1.0</_><_>3 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 6 -1.0</_><_>7 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 4 -1.0</_><_>14 2 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 10 2 2 -1.0</_><_>14 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 5 -1.0</_><_>5 10 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 4 2 -1.0</_><_>1 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 6 1 -1.0</_><_>2 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 4 3 -1.0</_><_>3 1 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 10 -1.0</_><_>3 4 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 16 -1.0</_><_>0 0 16 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 16 2 -1.0</_><_>0 14 16 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 3 -1.0</_><_>15 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 1 -1.0</_><_>7 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 12 -1.0</_><_>13 1 1 6 2.0</_><_>14 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 12 -1.0</_><_>13 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 2 -1.0</_><_>3 4 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 14 2 2 -1.0</_><_>14 14 1 1 2.0</_><_>15 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 4 -1.0</_><_>8 0 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 5 -1.0</_><_>10 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 8 -1.0</_><_>10 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 14 -1.0</_><_>1 0 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 12 -1.0</_><_>2 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 11 -1.0</_><_>0 4 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 9 -1.0</_><_>4 8 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 6 5 -1.0</_><_>5 2 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 6 -1.0</_><_>10 9 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 10 12 -1.0</_><_>0 4 5 6 2.0</_><_>5 10 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 1 -1.0</_><_>5 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 2 7 -1.0</_><_>6 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 4 1 -1.0</_><_>2 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 13 6 1 -1.0</_><_>7 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 13 -1.0</_><_>12 0 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 3 -1.0</_><_>12 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 7 -1.0</_><_>14 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 7 8 -1.0</_><_>9 4 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>0 6 15 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 4 -1.0</_><_>7 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 1 -1.0</_><_>6 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 7 -1.0</_><_>2 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 6 -1.0</_><_>3 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 2 -1.0</_><_>3 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 8 6 -1.0</_><_>5 9 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 5 6 -1.0</_><_>7 11 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 10 -1.0</_><_>2 1 6 5 2.0</_><_>8 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 15 -1.0</_><_>0 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>4 3 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 4 -1.0</_><_>13 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>0 4 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 10 -1.0</_><_>1 4 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 12 6 -1.0</_><_>1 11 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 7 -1.0</_><_>2 8 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 4 4 -1.0</_><_>7 11 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 2 -1.0</_><_>4 6 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 12 -1.0</_><_>13 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 7 -1.0</_><_>5 7 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 1 2 -1.0</_><_>4 14 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 1 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 8 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 6 -1.0</_><_>14 2 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 9 -1.0</_><_>12 5 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 3 -1.0</_><_>12 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 3 -1.0</_><_>12 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 6 -1.0</_><_>15 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 2 -1.0</_><_>1 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 10 -1.0</_><_>0 2 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 6 -1.0</_><_>2 4 6 3 2.0</_><_>8 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 12 -1.0</_><_>11 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 3 15 -1.0</_><_>4 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 3 3 -1.0</_><_>4 14 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 6 -1.0</_><_>5 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 6 -1.0</_><_>5 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 8 -1.0</_><_>1 8 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 9 -1.0</_><_>0 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 2 -1.0</_><_>8 7 2 1 2.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 6 -1.0</_><_>2 6 5 3 2.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 6 10 -1.0</_><_>4 0 3 5 2.0</_><_>7 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>10 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 10 -1.0</_><_>7 5 4 5 2.0</_><_>11 10 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 3 -1.0</_><_>6 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 1 -1.0</_><_>2 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 5 4 -1.0</_><_>6 12 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 10 10 -1.0</_><_>0 0 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 6 -1.0</_><_>8 2 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>7 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 5 -1.0</_><_>13 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 4 -1.0</_><_>5 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 9 9 -1.0</_><_>5 5 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 3 -1.0</_><_>9 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 12 3 4 -1.0</_><_>10 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 3 -1.0</_><_>12 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 1 3 -1.0</_><_>1 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 12 7 -1.0</_><_>8 3 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 12 -1.0</_><_>2 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 10 -1.0</_><_>13 0 1 5 2.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 7 3 -1.0</_><_>6 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>2 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 2 -1.0</_><_>10 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 10 4 -1.0</_><_>4 10 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 1 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 15 -1.0</_><_>11 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 6 2 -1.0</_><_>1 9 3 1 2.0</_><_>4 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 9 10 -1.0</_><_>7 2 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 4 -1.0</_><_>12 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 7 -1.0</_><_>11 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 14 3 -1.0</_><_>2 14 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 6 -1.0</_><_>3 2 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 4 2 -1.0</_><_>2 5 2 1 2.0</_><_>4 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 10 -1.0</_><_>3 1 5 5 2.0</_><_>8 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 12 -1.0</_><_>4 0 6 6 2.0</_><_>10 6 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 4 -1.0</_><_>3 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 3 11 -1.0</_><_>13 3 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 13 -1.0</_><_>4 2 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 3 -1.0</_><_>4 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 4 6 -1.0</_><_>1 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 10 -1.0</_><_>14 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 1 2.0</_><_>11 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 12 3 -1.0</_><_>3 12 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 2 -1.0</_><_>3 9 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 4 6 -1.0</_><_>5 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 9 6 -1.0</_><_>6 11 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 5 -1.0</_><_>5 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 5 3 -1.0</_><_>3 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 6 -1.0</_><_>10 8 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 5 3 -1.0</_><_>9 1 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 4 -1.0</_><_>7 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 15 -1.0</_><_>5 5 5 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 6 -1.0</_><_>7 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 9 -1.0</_><_>0 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 9 -1.0</_><_>0 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 12 -1.0</_><_>7 8 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 11 6 -1.0</_><_>1 8 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 8 -1.0</_><_>1 6 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 2 -1.0</_><_>5 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 7 8 -1.0</_><_>3 7 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 10 2 -1.0</_><_>2 10 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 12 1 -1.0</_><_>0 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 1 -1.0</_><_>2 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 2 -1.0</_><_>2 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 11 -1.0</_><_>0 3 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 6 -1.0</_><_>1 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 4 -1.0</_><_>3 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 1 9 -1.0</_><_>5 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 15 -1.0</_><_>2 0 7 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 7 -1.0</_><_>2 6 7 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 8 -1.0</_><_>6 2 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 8 -1.0</_><_>5 1 1 4 2.0</_><_>6 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 1 -1.0</_><_>3 5 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 5 2.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 9 -1.0</_><_>7 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 11 6 -1.0</_><_>1 8 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 3 -1.0</_><_>8 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 12 -1.0</_><_>0 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 11 -1.0</_><_>1 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 4 -1.0</_><_>4 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 4 -1.0</_><_>5 4 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 4 -1.0</_><_>1 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 1 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 1 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 2 -1.0</_><_>7 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 6 -1.0</_><_>3 6 6 3 2.0</_><_>9 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>5 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 11 6 -1.0</_><_>4 9 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 3 -1.0</_><_>5 8 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 3 -1.0</_><_>0 12 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 7 3 -1.0</_><_>5 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 4 -1.0</_><_>8 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 6 -1.0</_><_>4 8 4 3 2.0</_><_>8 11 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>7 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 4 -1.0</_><_>7 5 1 2 2.0</_><_>8 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 2 -1.0</_><_>5 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 4 -1.0</_><_>6 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 4 10 -1.0</_><_>4 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 3 -1.0</_><_>7 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 15 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 6 -1.0</_><_>4 8 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 9 -1.0</_><_>3 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 3 -1.0</_><_>3 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 3 -1.0</_><_>6 3 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 10 14 -1.0</_><_>5 0 10 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 5 -1.0</_><_>5 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 12 -1.0</_><_>10 4 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 1 6 -1.0</_><_>0 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 3 12 -1.0</_><_>13 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 3 2 -1.0</_><_>3 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 6 6 -1.0</_><_>9 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 1 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 8 -1.0</_><_>7 1 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 1 -1.0</_><_>9 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 1 -1.0</_><_>8 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 5 -1.0</_><_>3 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 3 -1.0</_><_>13 11 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 4 1 -1.0</_><_>10 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 3 -1.0</_><_>9 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 11 2 -1.0</_><_>1 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 5 4 -1.0</_><_>1 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 6 4 -1.0</_><_>5 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 10 14 -1.0</_><_>0 2 5 7 2.0</_><_>5 9 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 3 4 -1.0</_><_>5 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 8 13 -1.0</_><_>0 2 4 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 4 -1.0</_><_>8 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 4 -1.0</_><_>4 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 7 2 -1.0</_><_>7 0 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 7 6 -1.0</_><_>0 6 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 4 -1.0</_><_>2 3 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 8 13 -1.0</_><_>5 2 4 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 2 4 -1.0</_><_>6 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 8 -1.0</_><_>6 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 14 2 -1.0</_><_>1 11 7 1 2.0</_><_>8 12 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>0 5 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 9 -1.0</_><_>14 4 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 8 -1.0</_><_>2 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>8 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 4 -1.0</_><_>10 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 3 6 -1.0</_><_>9 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 4 -1.0</_><_>4 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 4 -1.0</_><_>7 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 9 -1.0</_><_>2 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 8 5 -1.0</_><_>7 4 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 10 -1.0</_><_>6 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 5 12 -1.0</_><_>2 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 3 -1.0</_><_>3 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 4 5 -1.0</_><_>1 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 8 -1.0</_><_>3 5 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>13 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 8 8 -1.0</_><_>1 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 6 -1.0</_><_>6 2 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 2 -1.0</_><_>6 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 3 -1.0</_><_>7 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 7 6 -1.0</_><_>2 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 3 -1.0</_><_>1 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 8 2 6 -1.0</_><_>14 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 1 2.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 7 -1.0</_><_>0 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 3 7 -1.0</_><_>5 1 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 3 -1.0</_><_>15 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 12 -1.0</_><_>8 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 8 -1.0</_><_>3 5 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 8 8 -1.0</_><_>3 3 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 4 -1.0</_><_>0 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 5 6 -1.0</_><_>6 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 1 -1.0</_><_>8 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 3 -1.0</_><_>10 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>8 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 3 4 -1.0</_><_>5 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>8 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 10 1 3 -1.0</_><_>11 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 11 6 -1.0</_><_>2 10 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 13 10 3 -1.0</_><_>5 14 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 11 2 -1.0</_><_>0 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 4 2 -1.0</_><_>5 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 10 -1.0</_><_>3 5 4 5 2.0</_><_>7 10 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 9 -1.0</_><_>13 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 1 2 -1.0</_><_>14 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 1 6 -1.0</_><_>14 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 10 3 -1.0</_><_>1 1 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 6 12 -1.0</_><_>4 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 4 10 -1.0</_><_>5 2 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 10 -1.0</_><_>4 6 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>4 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 11 6 -1.0</_><_>3 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 7 2 -1.0</_><_>2 8 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 8 -1.0</_><_>2 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 5 -1.0</_><_>8 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 13 -1.0</_><_>7 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 2 1 -1.0</_><_>11 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 6 4 -1.0</_><_>0 8 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 2 -1.0</_><_>0 5 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 4 4 -1.0</_><_>0 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 2 -1.0</_><_>6 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 4 6 -1.0</_><_>4 1 2 3 2.0</_><_>6 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 4 2.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 7 -1.0</_><_>14 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 3 -1.0</_><_>3 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 6 -1.0</_><_>13 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 6 -1.0</_><_>6 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 11 -1.0</_><_>1 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 2 -1.0</_><_>12 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 5 -1.0</_><_>11 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 2 -1.0</_><_>15 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 14 4 -1.0</_><_>2 10 14 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 5 -1.0</_><_>5 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 6 -1.0</_><_>2 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 4 -1.0</_><_>7 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 1 4 -1.0</_><_>9 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 10 -1.0</_><_>3 5 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 8 -1.0</_><_>12 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>2 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 1 10 -1.0</_><_>14 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 4 2.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 9 -1.0</_><_>2 9 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 8 -1.0</_><_>3 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 1 -1.0</_><_>4 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 2 -1.0</_><_>14 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 7 -1.0</_><_>1 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 9 6 -1.0</_><_>5 8 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>3 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 5 6 -1.0</_><_>5 12 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 4 2 -1.0</_><_>7 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 2 -1.0</_><_>8 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 10 6 -1.0</_><_>0 8 5 3 2.0</_><_>5 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>3 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 6 -1.0</_><_>0 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 2 4 -1.0</_><_>0 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 10 -1.0</_><_>4 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 3 -1.0</_><_>9 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 5 12 -1.0</_><_>10 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 6 -1.0</_><_>0 6 7 3 2.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 6 -1.0</_><_>5 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 12 -1.0</_><_>0 2 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 1 -1.0</_><_>6 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 4 2 -1.0</_><_>0 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 8 6 -1.0</_><_>4 2 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 8 4 -1.0</_><_>4 3 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 3 -1.0</_><_>6 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 8 -1.0</_><_>2 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 10 2 -1.0</_><_>4 4 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 3 3 -1.0</_><_>12 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 5 3 -1.0</_><_>11 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 6 -1.0</_><_>1 10 15 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 2 -1.0</_><_>12 12 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 5 -1.0</_><_>14 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 2 4 -1.0</_><_>5 3 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 7 -1.0</_><_>4 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 4 6 -1.0</_><_>2 3 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 14 -1.0</_><_>12 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 5 -1.0</_><_>7 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 4 -1.0</_><_>7 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 3 -1.0</_><_>1 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 9 -1.0</_><_>14 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 9 -1.0</_><_>14 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 8 -1.0</_><_>0 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 1 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>7 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 3 -1.0</_><_>6 8 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 2 4 -1.0</_><_>7 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 4 -1.0</_><_>0 0 14 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 3 -1.0</_><_>0 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 8 -1.0</_><_>0 3 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 2 -1.0</_><_>4 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 1 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 5 -1.0</_><_>3 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 8 -1.0</_><_>10 0 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 1 -1.0</_><_>9 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>14 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 1 6 -1.0</_><_>7 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 6 -1.0</_><_>3 9 2 3 2.0</_><_>5 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 4 -1.0</_><_>15 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 3 -1.0</_><_>3 8 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 5 -1.0</_><_>3 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 4 -1.0</_><_>2 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 4 -1.0</_><_>13 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 10 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 10 -1.0</_><_>5 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 2 -1.0</_><_>10 5 1 1 2.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 8 -1.0</_><_>3 8 6 4 2.0</_><_>9 12 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 6 -1.0</_><_>4 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 11 -1.0</_><_>12 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 1 -1.0</_><_>9 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 6 1 -1.0</_><_>12 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 6 3 -1.0</_><_>8 2 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 3 15 -1.0</_><_>4 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 3 -1.0</_><_>2 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 2 -1.0</_><_>3 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 1 9 -1.0</_><_>1 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 1 8 -1.0</_><_>11 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 12 -1.0</_><_>1 2 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 6 -1.0</_><_>14 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 9 -1.0</_><_>11 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 2 -1.0</_><_>8 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 12 -1.0</_><_>0 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 2 -1.0</_><_>3 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 2 -1.0</_><_>4 7 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 6 -1.0</_><_>13 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 16 4 -1.0</_><_>0 12 16 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 13 8 -1.0</_><_>2 7 13 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 1 6 -1.0</_><_>9 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 8 -1.0</_><_>11 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 1 5 2.0</_><_>1 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 5 -1.0</_><_>3 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 4 -1.0</_><_>4 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 6 -1.0</_><_>7 2 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 4 6 -1.0</_><_>7 9 2 3 2.0</_><_>9 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 9 -1.0</_><_>15 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 4 -1.0</_><_>0 0 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 3 -1.0</_><_>8 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 4 2 -1.0</_><_>11 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 4 -1.0</_><_>4 8 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 3 -1.0</_><_>6 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 14 -1.0</_><_>9 1 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 2 -1.0</_><_>9 9 2 1 2.0</_><_>11 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 3 -1.0</_><_>8 12 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 8 -1.0</_><_>10 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 8 -1.0</_><_>15 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 2 -1.0</_><_>8 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 14 8 -1.0</_><_>0 5 7 4 2.0</_><_>7 9 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>13 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 1 8 -1.0</_><_>4 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 8 -1.0</_><_>4 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 12 -1.0</_><_>13 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 9 -1.0</_><_>0 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 3 -1.0</_><_>3 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 15 -1.0</_><_>0 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 6 -1.0</_><_>2 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 9 -1.0</_><_>2 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 3 3 -1.0</_><_>11 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 4 -1.0</_><_>10 5 1 2 2.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 12 3 -1.0</_><_>6 11 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 11 -1.0</_><_>11 4 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>8 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 2 -1.0</_><_>8 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 7 -1.0</_><_>2 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 10 -1.0</_><_>3 1 5 5 2.0</_><_>8 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 12 -1.0</_><_>11 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 9 -1.0</_><_>0 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 3 9 -1.0</_><_>13 10 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 11 -1.0</_><_>3 3 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 11 -1.0</_><_>3 3 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>0 4 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 6 -1.0</_><_>0 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 8 -1.0</_><_>4 5 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 6 -1.0</_><_>0 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 5 -1.0</_><_>12 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 5 12 -1.0</_><_>11 4 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 5 3 -1.0</_><_>2 2 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 3 2.0</_><_>8 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 3 2.0</_><_>8 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 2 -1.0</_><_>7 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 12 2 -1.0</_><_>3 1 6 1 2.0</_><_>9 2 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 2 -1.0</_><_>1 0 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 4 8 -1.0</_><_>2 5 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 3 -1.0</_><_>15 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 5 3 -1.0</_><_>2 10 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 6 -1.0</_><_>4 8 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 7 -1.0</_><_>6 6 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 4 -1.0</_><_>10 8 1 2 2.0</_><_>11 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 6 3 -1.0</_><_>12 11 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 4 4 -1.0</_><_>3 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 3 -1.0</_><_>13 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 3 -1.0</_><_>13 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 2 -1.0</_><_>4 7 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 4 -1.0</_><_>7 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 3 10 -1.0</_><_>4 4 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 2 -1.0</_><_>1 5 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 6 -1.0</_><_>4 8 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 3 4 -1.0</_><_>5 4 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 2 -1.0</_><_>11 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 5 -1.0</_><_>0 2 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 10 -1.0</_><_>3 0 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 9 -1.0</_><_>2 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 3 -1.0</_><_>15 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 8 -1.0</_><_>11 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 14 -1.0</_><_>12 1 2 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 4 -1.0</_><_>15 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 7 -1.0</_><_>11 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 9 -1.0</_><_>11 6 1 9 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
