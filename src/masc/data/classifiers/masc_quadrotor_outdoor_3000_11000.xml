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
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.79421341</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 99 -0.355029792</internalNodes>
          <leafValues>0.829411983 -0.707786918</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.0254935175</internalNodes>
          <leafValues>-0.444689482 0.538615108</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00982138421</internalNodes>
          <leafValues>0.327605516 -0.346758664</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0150254294</internalNodes>
          <leafValues>0.209481865 -0.338516086</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00587600935</internalNodes>
          <leafValues>0.388184488 -0.149148911</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0146135082</internalNodes>
          <leafValues>-0.613988936 0.0901290551</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.00722671021</internalNodes>
          <leafValues>0.538871527 -0.101136252</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.127061546</internalNodes>
          <leafValues>0.104282595 -0.486913651</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.000442435266</internalNodes>
          <leafValues>0.238506377 -0.198167562</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.00052515103</internalNodes>
          <leafValues>0.286877096 -0.153377742</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0802948922</internalNodes>
          <leafValues>0.556145906 -0.0778709948</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.283415377</internalNodes>
          <leafValues>0.0927735493 -0.458698034</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.025132006</internalNodes>
          <leafValues>-0.599312901 0.0653301775</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.0886822045</internalNodes>
          <leafValues>-0.457261503 0.0819370449</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.014472709</internalNodes>
          <leafValues>-0.0745781511 0.569294035</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00288733328</internalNodes>
          <leafValues>-0.570532322 0.0759709254</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00553404307</internalNodes>
          <leafValues>0.200929016 -0.198359042</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.00641327444</internalNodes>
          <leafValues>0.0598428436 -0.5045349</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.00470048282</internalNodes>
          <leafValues>0.143851385 -0.205812216</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.00962597504</internalNodes>
          <leafValues>-0.111845784 0.361978859</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00468196254</internalNodes>
          <leafValues>0.068182312 -0.510051012</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.000590318814</internalNodes>
          <leafValues>0.225518227 -0.12540029</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.00493568089</internalNodes>
          <leafValues>-0.415864289 0.0677002072</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00043100433</internalNodes>
          <leafValues>0.255003989 -0.163154766</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.00815110374</internalNodes>
          <leafValues>-0.145609885 0.211660549</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.000698572374</internalNodes>
          <leafValues>0.230438143 -0.11149653</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.000987652806</internalNodes>
          <leafValues>0.192241848 -0.132206291</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.0117883384</internalNodes>
          <leafValues>-0.709030867 0.0351375677</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.000511348946</internalNodes>
          <leafValues>-0.133039102 0.183819503</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0206695776</internalNodes>
          <leafValues>0.37911275 -0.0671883076</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00495971553</internalNodes>
          <leafValues>0.124679692 -0.218705446</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.000992363086</internalNodes>
          <leafValues>0.213868499 -0.118308283</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.00333087938</internalNodes>
          <leafValues>-0.798305333 0.0301783215</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.0141691305</internalNodes>
          <leafValues>-0.432996094 0.047572542</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.138281494</internalNodes>
          <leafValues>0.0209979527 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.7251358</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 134 -0.725667834</internalNodes>
          <leafValues>0.797309697 -0.639088333</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.0603839904</internalNodes>
          <leafValues>0.363428324 -0.501808882</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.00554259121</internalNodes>
          <leafValues>0.429745585 -0.230985567</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.0101268403</internalNodes>
          <leafValues>0.334938556 -0.225627258</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.00132780825</internalNodes>
          <leafValues>-0.298330069 0.201975867</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.66705668</internalNodes>
          <leafValues>0.584222198 -0.0923381746</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.00852226466</internalNodes>
          <leafValues>0.394538015 -0.103771314</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0109970495</internalNodes>
          <leafValues>-0.0758830607 0.519670248</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0196973328</internalNodes>
          <leafValues>-0.577469349 0.0804039165</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.00113147451</internalNodes>
          <leafValues>-0.150554046 0.258100718</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0488592312</internalNodes>
          <leafValues>0.609523177 -0.0569668747</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.00489643682</internalNodes>
          <leafValues>-0.124636471 0.259741992</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.000244512281</internalNodes>
          <leafValues>-0.179507449 0.195992246</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.00963758491</internalNodes>
          <leafValues>0.30770129 -0.102805972</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.0282058325</internalNodes>
          <leafValues>0.072584033 -0.487919331</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.00844787527</internalNodes>
          <leafValues>-0.119633816 0.286480099</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.116989896</internalNodes>
          <leafValues>0.0796503723 -0.432713687</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0949799195</internalNodes>
          <leafValues>0.0452043302 -0.563007593</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.0181933064</internalNodes>
          <leafValues>0.0790475011 -0.357084304</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0286880992</internalNodes>
          <leafValues>-0.591712475 0.0472584441</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0105415341</internalNodes>
          <leafValues>0.256946951 -0.115675986</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.276864171</internalNodes>
          <leafValues>-0.861358702 0.0331712291</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.00653554732</internalNodes>
          <leafValues>0.314155102 -0.0920502916</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.0883255303</internalNodes>
          <leafValues>-0.602388918 0.0454842858</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.246604621</internalNodes>
          <leafValues>-0.687000632 0.0322052948</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00249933312</internalNodes>
          <leafValues>-0.14733617 0.185879618</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.0115967365</internalNodes>
          <leafValues>0.0988201275 -0.238617912</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0253206193</internalNodes>
          <leafValues>-0.0662394091 0.420161009</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.00317711686</internalNodes>
          <leafValues>0.0587993674 -0.394298404</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.0730746686</internalNodes>
          <leafValues>0.0440345071 -0.518332243</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00284739817</internalNodes>
          <leafValues>-0.0793341175 0.273357719</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.00199710834</internalNodes>
          <leafValues>0.206243202 -0.0981206223</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00584373577</internalNodes>
          <leafValues>-0.525557339 0.0411237068</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.104087546</internalNodes>
          <leafValues>-0.0372725651 0.694614828</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0737516284</internalNodes>
          <leafValues>-0.649170637 0.0383593813</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.00200178334</internalNodes>
          <leafValues>0.0260592941 -0.691092432</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.00770199765</internalNodes>
          <leafValues>0.274630964 -0.0840028748</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.210940406</internalNodes>
          <leafValues>-0.635766923 0.0348106548</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.30723232</internalNodes>
          <leafValues>0.0242410675 -0.750626504</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.0147660431</internalNodes>
          <leafValues>-0.377309471 0.057345219</leafValues></_>
        <_>
          <internalNodes>0 -1 174 9.94489747e-05</internalNodes>
          <leafValues>-0.201753899 0.106594056</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.00199669227</internalNodes>
          <leafValues>-0.114028059 0.215716481</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.00119404099</internalNodes>
          <leafValues>-0.149785697 0.147870272</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.0458745398</internalNodes>
          <leafValues>-0.716179311 0.032982897</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0120738633</internalNodes>
          <leafValues>0.306173176 -0.0752610192</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.00107880367</internalNodes>
          <leafValues>-0.111896388 0.199299783</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.00333023397</internalNodes>
          <leafValues>0.183464885 -0.10304521</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0109766275</internalNodes>
          <leafValues>-0.380588561 0.0504405536</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.127092421</internalNodes>
          <leafValues>-0.555384219 0.0326514207</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-1.62239003</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 183 -0.485424936</internalNodes>
          <leafValues>0.617330074 -0.60473907</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.011572158</internalNodes>
          <leafValues>-0.407848954 0.321092546</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.0558292493</internalNodes>
          <leafValues>0.392616361 -0.25844121</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0146001596</internalNodes>
          <leafValues>0.253554165 -0.267064154</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.00552721042</internalNodes>
          <leafValues>-0.1377507 0.387521386</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00195227773</internalNodes>
          <leafValues>-0.162558466 0.243552208</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0110354237</internalNodes>
          <leafValues>-0.0973530412 0.374204308</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00565317599</internalNodes>
          <leafValues>0.268698007 -0.133768499</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00156085542</internalNodes>
          <leafValues>0.164606303 -0.213410169</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0118454974</internalNodes>
          <leafValues>0.0749151185 -0.460110754</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.147292674</internalNodes>
          <leafValues>-0.631599426 0.049747657</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.14056474</internalNodes>
          <leafValues>0.0617818311 -0.548432708</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.121273726</internalNodes>
          <leafValues>0.055929441 -0.575980961</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.00852099434</internalNodes>
          <leafValues>0.296377182 -0.102560312</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.139627919</internalNodes>
          <leafValues>0.0731070489 -0.429665983</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.0155251697</internalNodes>
          <leafValues>0.153382346 -0.184215173</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.00631365227</internalNodes>
          <leafValues>0.201226994 -0.141893104</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.0882355869</internalNodes>
          <leafValues>-0.0664075539 0.477976114</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.00279170158</internalNodes>
          <leafValues>0.303833634 -0.0875794366</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.00680548139</internalNodes>
          <leafValues>-0.0592318773 0.436756521</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0564262196</internalNodes>
          <leafValues>-0.617560685 0.0467821658</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.00504947454</internalNodes>
          <leafValues>-0.143610299 0.173366398</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.165216058</internalNodes>
          <leafValues>-0.732116342 0.0357894152</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00217341958</internalNodes>
          <leafValues>-0.187857568 0.14122197</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.0796008855</internalNodes>
          <leafValues>0.0654164702 -0.368749231</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.0679581612</internalNodes>
          <leafValues>-0.63749963 0.0366517529</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0589101389</internalNodes>
          <leafValues>-0.639837265 0.0292026699</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.156153589</internalNodes>
          <leafValues>-0.594128132 0.0334077328</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.137463033</internalNodes>
          <leafValues>0.0660079792 -0.382207662</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00354450429</internalNodes>
          <leafValues>0.236204863 -0.110770024</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.0286549442</internalNodes>
          <leafValues>0.367204905 -0.0598445274</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.0407963805</internalNodes>
          <leafValues>-0.605551064 0.0455520079</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.150940627</internalNodes>
          <leafValues>-0.645228982 0.0277200639</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.0284724906</internalNodes>
          <leafValues>0.0419906341 -0.49067542</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00182013516</internalNodes>
          <leafValues>0.049608238 -0.403844416</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.233866245</internalNodes>
          <leafValues>-0.862765372 0.0197403058</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.0143054388</internalNodes>
          <leafValues>0.230801448 -0.0921912789</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.104272917</internalNodes>
          <leafValues>0.0253811534 -0.779499292</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.0048376089</internalNodes>
          <leafValues>-0.112654597 0.190721899</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0123779122</internalNodes>
          <leafValues>-0.512935102 0.0384831131</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00204592617</internalNodes>
          <leafValues>0.242502078 -0.0797930732</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.123481452</internalNodes>
          <leafValues>0.0517063066 -0.389467239</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.125376731</internalNodes>
          <leafValues>0.02966558 -0.604696035</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00456846924</internalNodes>
          <leafValues>0.233963147 -0.0830750614</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.00731519144</internalNodes>
          <leafValues>-0.0651353598 0.337646067</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.087174356</internalNodes>
          <leafValues>-0.368565708 0.0490258709</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.0819306821</internalNodes>
          <leafValues>-0.75067538 0.0213228464</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.106095254</internalNodes>
          <leafValues>-0.519571364 0.0270020179</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00770751201</internalNodes>
          <leafValues>-0.3264893 0.0503013097</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.306046009</internalNodes>
          <leafValues>0.0434753932 -0.391239196</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.00543191191</internalNodes>
          <leafValues>0.262898594 -0.0704882145</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00273418985</internalNodes>
          <leafValues>0.173109367 -0.0976471528</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.00698530441</internalNodes>
          <leafValues>0.048300378 -0.393351257</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.000585691072</internalNodes>
          <leafValues>0.138557717 -0.126846641</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.00302971201</internalNodes>
          <leafValues>0.320392072 -0.0502904505</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0619458593</internalNodes>
          <leafValues>-0.599914014 0.0290241744</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.00375219481</internalNodes>
          <leafValues>-0.572232842 0.0258929525</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.0367069803</internalNodes>
          <leafValues>-0.508191764 0.0293932259</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0131302923</internalNodes>
          <leafValues>0.264248073 -0.0593289211</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.111853585</internalNodes>
          <leafValues>0.0653497577 -0.288885832</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -7.33875931e-05</internalNodes>
          <leafValues>0.113478713 -0.135007769</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.033292219</internalNodes>
          <leafValues>0.0356334336 -0.429812074</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.232079864</internalNodes>
          <leafValues>-0.575874686 0.0256633032</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.12253727</internalNodes>
          <leafValues>-0.40742892 0.0374053493</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.0211235173</internalNodes>
          <leafValues>0.157807007 -0.101793647</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.0093791429</internalNodes>
          <leafValues>-0.077480644 0.245651215</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0277360678</internalNodes>
          <leafValues>-0.544492841 0.0326941125</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.00486918818</internalNodes>
          <leafValues>0.120736495 -0.125774845</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.116290145</internalNodes>
          <leafValues>0.0262037516 -0.581214488</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.265208244</internalNodes>
          <leafValues>-0.381268203 0.0385551155</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.0041885511</internalNodes>
          <leafValues>-0.186933413 0.0836823657</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.00549004786</internalNodes>
          <leafValues>0.052752845 -0.271242827</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.00108125084</internalNodes>
          <leafValues>0.155484483 -0.0979000479</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.00214347756</internalNodes>
          <leafValues>-0.0968994871 0.154805288</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.69149554</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 257 -0.802175999</internalNodes>
          <leafValues>0.607840598 -0.532314003</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.0386715457</internalNodes>
          <leafValues>0.386107922 -0.357012242</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.00199552253</internalNodes>
          <leafValues>0.3084912 -0.372981936</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.00853678305</internalNodes>
          <leafValues>0.448703825 -0.109323673</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0813635886</internalNodes>
          <leafValues>0.280726373 -0.147019044</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.0230954196</internalNodes>
          <leafValues>0.0989197567 -0.450894326</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.00314113032</internalNodes>
          <leafValues>-0.105909564 0.339007318</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.0246312506</internalNodes>
          <leafValues>-0.506168723 0.0712688342</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0913834125</internalNodes>
          <leafValues>-0.395951271 0.0811940506</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.00560756307</internalNodes>
          <leafValues>0.174147189 -0.204733148</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00319979852</internalNodes>
          <leafValues>-0.135191709 0.249574482</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.0074263541</internalNodes>
          <leafValues>0.24510999 -0.123685651</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.0794638991</internalNodes>
          <leafValues>-0.483776361 0.0574483946</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.00114881946</internalNodes>
          <leafValues>-0.162488684 0.16436556</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0504976884</internalNodes>
          <leafValues>-0.864728689 0.0279581212</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.0415966548</internalNodes>
          <leafValues>-0.0531755462 0.501654267</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.0372452401</internalNodes>
          <leafValues>0.292029768 -0.0755994469</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.304785877</internalNodes>
          <leafValues>0.441777289 -0.0547449663</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00091991073</internalNodes>
          <leafValues>-0.118016951 0.257085711</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.0146384537</internalNodes>
          <leafValues>0.0391714498 -0.58363086</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0348610617</internalNodes>
          <leafValues>0.0484240614 -0.379532754</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0801560879</internalNodes>
          <leafValues>-0.432574064 0.0436291769</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00098967948</internalNodes>
          <leafValues>0.158111215 -0.135639206</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.53171277</internalNodes>
          <leafValues>-0.735295832 0.0267919172</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00370451831</internalNodes>
          <leafValues>0.0912643075 -0.214051798</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.163207531</internalNodes>
          <leafValues>0.556194365 -0.0340080746</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0857125819</internalNodes>
          <leafValues>-0.0292092022 0.573421955</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.00310398219</internalNodes>
          <leafValues>0.108110562 -0.173597947</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0613174662</internalNodes>
          <leafValues>0.0538056195 -0.31328702</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.0178730283</internalNodes>
          <leafValues>-0.0554577708 0.319453001</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.00149507308</internalNodes>
          <leafValues>-0.179145858 0.0996725336</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.176633894</internalNodes>
          <leafValues>-0.49930793 0.0332733616</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.000704223872</internalNodes>
          <leafValues>-0.103181876 0.158718362</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.167628109</internalNodes>
          <leafValues>0.0490261726 -0.335511804</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00637657009</internalNodes>
          <leafValues>-0.110528149 0.14916338</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.00465686433</internalNodes>
          <leafValues>-0.0678310618 0.256128579</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00833292864</internalNodes>
          <leafValues>0.0415109061 -0.4828192</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.0714319646</internalNodes>
          <leafValues>-0.672105849 0.021439122</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0106292143</internalNodes>
          <leafValues>-0.466639072 0.0311057866</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.146464229</internalNodes>
          <leafValues>0.0429076478 -0.379129618</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.204415724</internalNodes>
          <leafValues>0.0410571285 -0.42790255</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.011433864</internalNodes>
          <leafValues>0.202937722 -0.0734075829</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.00182191562</internalNodes>
          <leafValues>0.145981669 -0.103538699</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0137483459</internalNodes>
          <leafValues>0.20391053 -0.0833726674</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.0109664397</internalNodes>
          <leafValues>0.0268947408 -0.558175325</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.0230982415</internalNodes>
          <leafValues>-0.704329789 0.0174149517</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.0874041393</internalNodes>
          <leafValues>-0.870690882 0.0127612958</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.183150768</internalNodes>
          <leafValues>0.0284437016 -0.420525908</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.00112816528</internalNodes>
          <leafValues>0.179524153 -0.0953543857</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.000953676761</internalNodes>
          <leafValues>-0.0849712268 0.190719381</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.00829845108</internalNodes>
          <leafValues>0.197956204 -0.0793764442</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00533973519</internalNodes>
          <leafValues>0.0886480659 -0.162243858</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.00489753252</internalNodes>
          <leafValues>-0.110289067 0.152692735</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0723446459</internalNodes>
          <leafValues>-0.23219271 0.06608475</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.348358154</internalNodes>
          <leafValues>-0.854906559 0.0169545971</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.00317897834</internalNodes>
          <leafValues>0.193680868 -0.0777545497</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.00195288518</internalNodes>
          <leafValues>-0.124659896 0.148192078</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.026068911</internalNodes>
          <leafValues>0.0673778355 -0.257522702</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.00141199457</internalNodes>
          <leafValues>0.0575959831 -0.23599188</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.139690399</internalNodes>
          <leafValues>-0.332906425 0.040409375</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.00432783645</internalNodes>
          <leafValues>0.0160544142 -0.762979209</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.172140956</internalNodes>
          <leafValues>0.0263707861 -0.443931997</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.118334629</internalNodes>
          <leafValues>0.0257363189 -0.467601985</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.010417765</internalNodes>
          <leafValues>0.0291746818 -0.436462522</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.00225298409</internalNodes>
          <leafValues>-0.469923049 0.0272031724</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0387003124</internalNodes>
          <leafValues>-0.776885927 0.0147082526</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.55607456</internalNodes>
          <leafValues>0.019880116 -0.55036658</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0456764176</internalNodes>
          <leafValues>-0.677876174 0.0167683549</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.00752119161</internalNodes>
          <leafValues>0.194494247 -0.0679872409</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0675163418</internalNodes>
          <leafValues>0.0530626141 -0.279558897</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.00120525202</internalNodes>
          <leafValues>-0.312461615 0.0454318598</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.00255862344</internalNodes>
          <leafValues>0.240717605 -0.0546172448</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0140710622</internalNodes>
          <leafValues>0.0322667472 -0.417793632</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00202648225</internalNodes>
          <leafValues>0.156162933 -0.0824976489</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.0248918366</internalNodes>
          <leafValues>0.0348832868 -0.381992638</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.0113012595</internalNodes>
          <leafValues>-0.0697204322 0.187805742</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0010076738</internalNodes>
          <leafValues>0.0904045328 -0.177012146</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.101797797</internalNodes>
          <leafValues>-0.125145406 0.11552918</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.00178204325</internalNodes>
          <leafValues>0.0370101295 -0.445358843</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.0845262855</internalNodes>
          <leafValues>-0.0326900259 0.47394973</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.62587035</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 337 -0.541738331</internalNodes>
          <leafValues>0.535876334 -0.503040254</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.0147161745</internalNodes>
          <leafValues>-0.313331157 0.313333958</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.00401677378</internalNodes>
          <leafValues>-0.255791008 0.318499386</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.0143680973</internalNodes>
          <leafValues>0.2048738 -0.283310086</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.00252048881</internalNodes>
          <leafValues>0.222715229 -0.215314671</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0052674273</internalNodes>
          <leafValues>0.151077911 -0.248745009</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.00999312755</internalNodes>
          <leafValues>0.252500564 -0.126776814</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.114689231</internalNodes>
          <leafValues>0.0390796252 -0.610695839</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.009006368</internalNodes>
          <leafValues>-0.373175532 0.0571558923</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.307706147</internalNodes>
          <leafValues>-0.59662503 0.0385933593</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.00320862443</internalNodes>
          <leafValues>-0.113828614 0.199414536</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.00286539341</internalNodes>
          <leafValues>-0.127679974 0.218949273</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.0244568698</internalNodes>
          <leafValues>0.056726411 -0.457582355</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.387549281</internalNodes>
          <leafValues>-0.646575153 0.0302750934</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.0425988846</internalNodes>
          <leafValues>0.148173332 -0.134256244</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.0405560769</internalNodes>
          <leafValues>-0.0393122248 0.586917639</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.00146472303</internalNodes>
          <leafValues>-0.175857857 0.134789124</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0397714004</internalNodes>
          <leafValues>0.2510252 -0.076631695</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.0322051942</internalNodes>
          <leafValues>0.231813073 -0.0820785314</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.0022620419</internalNodes>
          <leafValues>-0.13844578 0.141689926</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.273061097</internalNodes>
          <leafValues>-0.751527429 0.0271965954</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.204543501</internalNodes>
          <leafValues>-0.602190733 0.022916371</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.0182987601</internalNodes>
          <leafValues>0.0995152965 -0.175819039</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.000808882818</internalNodes>
          <leafValues>-0.141386673 0.134794757</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.00450456934</internalNodes>
          <leafValues>-0.0588556565 0.323749781</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.00253266515</internalNodes>
          <leafValues>-0.0689971671 0.241319522</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.133401886</internalNodes>
          <leafValues>0.447384059 -0.0434534103</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.0975666642</internalNodes>
          <leafValues>0.0464044847 -0.383680999</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.0162170343</internalNodes>
          <leafValues>0.271330386 -0.0704574063</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0346937478</internalNodes>
          <leafValues>-0.747053802 0.0232785754</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.20648706</internalNodes>
          <leafValues>-0.638799727 0.0186058935</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.00187666412</internalNodes>
          <leafValues>-0.421249181 0.0319013111</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.277856082</internalNodes>
          <leafValues>0.551754296 -0.0297331959</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.0270901863</internalNodes>
          <leafValues>-0.35438183 0.0497548021</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.0163778011</internalNodes>
          <leafValues>0.0401867926 -0.333333999</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.152280241</internalNodes>
          <leafValues>-0.710785866 0.0190770924</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0106272027</internalNodes>
          <leafValues>0.0515654907 -0.253816813</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.00174256298</internalNodes>
          <leafValues>0.215194777 -0.0677666143</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.00166209892</internalNodes>
          <leafValues>-0.108087182 0.210571438</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.523951828</internalNodes>
          <leafValues>0.662985384 -0.0213223491</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0388690159</internalNodes>
          <leafValues>-0.296093941 0.0566160977</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.145434991</internalNodes>
          <leafValues>-0.0381420664 0.422385186</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.0234540906</internalNodes>
          <leafValues>0.0681614876 -0.239412531</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.0102127958</internalNodes>
          <leafValues>-0.453724831 0.0306363199</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00519012474</internalNodes>
          <leafValues>0.0528891943 -0.297630459</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.053126201</internalNodes>
          <leafValues>-0.0288564526 0.681312323</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.0136526898</internalNodes>
          <leafValues>0.139367029 -0.0999264419</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.00457385276</internalNodes>
          <leafValues>-0.0935546979 0.175917789</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0575874448</internalNodes>
          <leafValues>0.0755595118 -0.207078472</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0249287002</internalNodes>
          <leafValues>-0.660327792 0.0209046286</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.000352090923</internalNodes>
          <leafValues>0.126260221 -0.106280863</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00535668526</internalNodes>
          <leafValues>0.121824257 -0.13018012</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.201368302</internalNodes>
          <leafValues>-0.671918035 0.0248463135</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.0214602109</internalNodes>
          <leafValues>0.0481783785 -0.277816504</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.0011489134</internalNodes>
          <leafValues>-0.0990019888 0.138679057</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.056895759</internalNodes>
          <leafValues>-0.779370308 0.0182176679</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.0425961576</internalNodes>
          <leafValues>-0.0474298261 0.313342392</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0028662174</internalNodes>
          <leafValues>0.0491178073 -0.330940336</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.0997969881</internalNodes>
          <leafValues>-0.633494437 0.0202666707</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00135995867</internalNodes>
          <leafValues>-0.431250274 0.028005017</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.118147358</internalNodes>
          <leafValues>-0.019920921 0.765235543</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.00288568996</internalNodes>
          <leafValues>-0.302675605 0.042822808</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.0016373645</internalNodes>
          <leafValues>-0.0749935061 0.166048422</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.00316342898</internalNodes>
          <leafValues>0.186484754 -0.108076699</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.00856721867</internalNodes>
          <leafValues>-0.141474456 0.0985563174</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.175362766</internalNodes>
          <leafValues>0.208169073 -0.0642543137</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.541738331</internalNodes>
          <leafValues>-0.171096414 0.0861948356</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.00459585711</internalNodes>
          <leafValues>0.123259589 -0.110797964</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.018915996</internalNodes>
          <leafValues>0.0127653461 -0.977994382</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.00130397268</internalNodes>
          <leafValues>0.0378064141 -0.295638323</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.0223317556</internalNodes>
          <leafValues>0.566966295 -0.0230705421</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.0163307935</internalNodes>
          <leafValues>0.0402178243 -0.307554007</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.0131170768</internalNodes>
          <leafValues>-0.41179499 0.027572114</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.0376790911</internalNodes>
          <leafValues>-0.648279548 0.0155724268</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.0274202824</internalNodes>
          <leafValues>-0.212032497 0.0488435514</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00166508625</internalNodes>
          <leafValues>-0.112659581 0.0991359502</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.0076965848</internalNodes>
          <leafValues>0.0643220395 -0.182802275</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.0216172598</internalNodes>
          <leafValues>0.0155487293 -0.699260414</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0796745494</internalNodes>
          <leafValues>-0.0193882268 0.675238431</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.0197371617</internalNodes>
          <leafValues>-0.267780393 0.0490836613</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.64123535</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 417 -0.357434809</internalNodes>
          <leafValues>0.498391718 -0.525924087</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.0627500266</internalNodes>
          <leafValues>0.446605653 -0.30802393</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00194925978</internalNodes>
          <leafValues>0.216907695 -0.363768786</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00573529676</internalNodes>
          <leafValues>0.126676366 -0.310573429</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.00254870718</internalNodes>
          <leafValues>-0.253673792 0.153817683</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.000829421333</internalNodes>
          <leafValues>-0.116081834 0.279967159</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0320579596</internalNodes>
          <leafValues>-0.664061725 0.0390270241</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00217311736</internalNodes>
          <leafValues>0.16023834 -0.167932868</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.214785069</internalNodes>
          <leafValues>0.197084367 -0.128083527</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.0564729869</internalNodes>
          <leafValues>0.0468469597 -0.628418207</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.0141240768</internalNodes>
          <leafValues>-0.0833443254 0.313905925</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.0113993604</internalNodes>
          <leafValues>-0.0900219381 0.281753361</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.00339143421</internalNodes>
          <leafValues>0.153079495 -0.14521575</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.357434809</internalNodes>
          <leafValues>-0.18923448 0.139630586</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00131041859</internalNodes>
          <leafValues>-0.282938838 0.0749595538</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.00131607032</internalNodes>
          <leafValues>0.19914481 -0.118596524</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00108335132</internalNodes>
          <leafValues>0.187839031 -0.10719464</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.00147945061</internalNodes>
          <leafValues>0.255979359 -0.0811557323</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.036265865</internalNodes>
          <leafValues>-0.66794765 0.030462401</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.00934493355</internalNodes>
          <leafValues>0.20510377 -0.0932194516</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.0755091012</internalNodes>
          <leafValues>-0.725895286 0.0274613779</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.0363521241</internalNodes>
          <leafValues>-0.467456132 0.0354340076</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.00373458257</internalNodes>
          <leafValues>0.13839072 -0.134251073</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.0805011094</internalNodes>
          <leafValues>-0.0404101685 0.549218953</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.152429551</internalNodes>
          <leafValues>0.0528519042 -0.408763409</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.0110135246</internalNodes>
          <leafValues>-0.451552927 0.0306333173</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.0087781176</internalNodes>
          <leafValues>0.237971202 -0.0780031532</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.0474697724</internalNodes>
          <leafValues>0.027928289 -0.604299247</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.0034635081</internalNodes>
          <leafValues>-0.0881048813 0.19430916</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.0126896333</internalNodes>
          <leafValues>0.0389177762 -0.466527432</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.0243056696</internalNodes>
          <leafValues>0.0431112982 -0.33267951</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.113107853</internalNodes>
          <leafValues>-0.472251594 0.0313840769</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.326237172</internalNodes>
          <leafValues>-0.667319894 0.0203854516</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.0107022747</internalNodes>
          <leafValues>0.0364796408 -0.364722192</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.00286072865</internalNodes>
          <leafValues>-0.104436345 0.134794965</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.0183824189</internalNodes>
          <leafValues>-0.355212033 0.0360852703</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.00860758033</internalNodes>
          <leafValues>0.0367874168 -0.327721775</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.135637373</internalNodes>
          <leafValues>-0.322580695 0.0406104103</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.00182331633</internalNodes>
          <leafValues>0.0391531065 -0.33204487</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.113875315</internalNodes>
          <leafValues>0.0323126055 -0.404640198</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.844306588</internalNodes>
          <leafValues>0.037949767 -0.387473792</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.0773642212</internalNodes>
          <leafValues>-0.203063473 0.067104958</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.085975185</internalNodes>
          <leafValues>0.0868361816 -0.227761239</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.00738641061</internalNodes>
          <leafValues>-0.239336208 0.0635859072</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.00477540866</internalNodes>
          <leafValues>0.104389735 -0.116023384</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.0111764744</internalNodes>
          <leafValues>-0.25178951 0.0513460301</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.19409202</internalNodes>
          <leafValues>0.258629799 -0.0534591861</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.165004641</internalNodes>
          <leafValues>-0.633525014 0.0220676586</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.156161577</internalNodes>
          <leafValues>-0.442378342 0.0241655819</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.134126261</internalNodes>
          <leafValues>-0.0227883924 0.597813129</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.000938551093</internalNodes>
          <leafValues>-0.223863736 0.0514951982</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.00966010056</internalNodes>
          <leafValues>0.0391367115 -0.342247933</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.018964991</internalNodes>
          <leafValues>-0.433007121 0.0253021121</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.00313334819</internalNodes>
          <leafValues>0.0209384784 -0.490692526</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.00172784959</internalNodes>
          <leafValues>0.217723057 -0.0713868365</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0075413892</internalNodes>
          <leafValues>0.166267276 -0.0763046667</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.000545352756</internalNodes>
          <leafValues>0.0780903473 -0.154581666</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.133952677</internalNodes>
          <leafValues>-0.416157305 0.0312769637</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.00358608551</internalNodes>
          <leafValues>-0.109787926 0.118035294</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.248565286</internalNodes>
          <leafValues>-0.293694794 0.0460838154</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.00220426358</internalNodes>
          <leafValues>-0.502230406 0.0257559121</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.576821208</internalNodes>
          <leafValues>0.0181292929 -0.600062132</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.0202023219</internalNodes>
          <leafValues>-0.843605816 0.0114126382</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.00323788403</internalNodes>
          <leafValues>-0.0848757699 0.130851835</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.0142894778</internalNodes>
          <leafValues>0.199675202 -0.081167832</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.00407633651</internalNodes>
          <leafValues>0.0337702632 -0.339110821</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.00305144512</internalNodes>
          <leafValues>0.137889192 -0.0786378533</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.00388709363</internalNodes>
          <leafValues>0.023759529 -0.440833002</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.00195809966</internalNodes>
          <leafValues>-0.06858062 0.160101682</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.00881785434</internalNodes>
          <leafValues>-0.107921198 0.119599275</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0147320973</internalNodes>
          <leafValues>-0.152269125 0.0699848607</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.00772127789</internalNodes>
          <leafValues>-0.060799025 0.2046372</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0694342628</internalNodes>
          <leafValues>0.0278377142 -0.415918738</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0646002665</internalNodes>
          <leafValues>0.0137251429 -0.641502619</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.275395513</internalNodes>
          <leafValues>0.708944857 -0.0156653617</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.0212406777</internalNodes>
          <leafValues>-0.537407219 0.0227665566</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.00229115505</internalNodes>
          <leafValues>-0.530289292 0.0164082348</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.145543694</internalNodes>
          <leafValues>0.0237334669 -0.394018322</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.602099717</internalNodes>
          <leafValues>0.268448442 -0.0386879109</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.0154107921</internalNodes>
          <leafValues>-0.0632505119 0.184383973</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.70594847</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 497 -1.08658314</internalNodes>
          <leafValues>0.419596285 -0.481645405</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.00162393239</internalNodes>
          <leafValues>-0.419735432 0.202439249</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.201829329</internalNodes>
          <leafValues>0.322300285 -0.220483676</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.00326625863</internalNodes>
          <leafValues>0.211030409 -0.273443073</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.12131159</internalNodes>
          <leafValues>0.0813616142 -0.351769656</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.060261704</internalNodes>
          <leafValues>0.161458701 -0.170787781</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.0131733296</internalNodes>
          <leafValues>0.0844522044 -0.353982121</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.0129727852</internalNodes>
          <leafValues>0.247468844 -0.0961114094</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.00210955972</internalNodes>
          <leafValues>-0.124185108 0.207683086</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.176606283</internalNodes>
          <leafValues>-0.478329837 0.0478419326</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.00179316837</internalNodes>
          <leafValues>-0.125069186 0.162130207</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00105318415</internalNodes>
          <leafValues>-0.0908658281 0.20692426</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.0774805993</internalNodes>
          <leafValues>-0.363437235 0.0508432053</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.0458391011</internalNodes>
          <leafValues>0.0382195003 -0.492849886</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.00158146222</internalNodes>
          <leafValues>-0.0879498869 0.215845451</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.0140433181</internalNodes>
          <leafValues>0.154049665 -0.126924559</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0133930873</internalNodes>
          <leafValues>0.279770404 -0.0786005929</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.0813756436</internalNodes>
          <leafValues>-0.719171762 0.0269947909</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.012079183</internalNodes>
          <leafValues>-0.517280519 0.0309319701</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.00542567065</internalNodes>
          <leafValues>-0.0684427992 0.246883586</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.00418288168</internalNodes>
          <leafValues>0.198471233 -0.0898251534</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.0545606688</internalNodes>
          <leafValues>0.0567143559 -0.324364901</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.00290307822</internalNodes>
          <leafValues>0.144308522 -0.120884657</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.13057968</internalNodes>
          <leafValues>-0.662087381 0.0246032439</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.120751053</internalNodes>
          <leafValues>0.0931721628 -0.208716691</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.0611045584</internalNodes>
          <leafValues>-0.266253114 0.0711555481</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.211125553</internalNodes>
          <leafValues>-0.585331142 0.0271749645</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.00517996866</internalNodes>
          <leafValues>-0.141962141 0.117896862</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.00185302761</internalNodes>
          <leafValues>0.119643979 -0.12251164</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.00826122239</internalNodes>
          <leafValues>-0.0655194893 0.236249357</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.853018403</internalNodes>
          <leafValues>0.0294942372 -0.605350971</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.244826466</internalNodes>
          <leafValues>-0.630082369 0.0189865399</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.00397130521</internalNodes>
          <leafValues>-0.939590335 0.0123307724</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.00977963675</internalNodes>
          <leafValues>0.331234634 -0.0470143706</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.00578090968</internalNodes>
          <leafValues>0.038363561 -0.373682261</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.00156632299</internalNodes>
          <leafValues>-0.126359165 0.0996904671</leafValues></_>
        <_>
          <internalNodes>0 -1 533 0.00805704854</internalNodes>
          <leafValues>0.0353736803 -0.378920287</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.00833311304</internalNodes>
          <leafValues>0.107103601 -0.132018372</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.00839254074</internalNodes>
          <leafValues>-0.086410448 0.169530794</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.00177438941</internalNodes>
          <leafValues>-0.0923766643 0.176621526</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.0635911077</internalNodes>
          <leafValues>-0.517346263 0.0251015909</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.0512972958</internalNodes>
          <leafValues>0.0347044542 -0.357756376</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.000645140186</internalNodes>
          <leafValues>0.110728942 -0.112719849</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.0139659774</internalNodes>
          <leafValues>-0.277683228 0.0486114137</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.143104136</internalNodes>
          <leafValues>0.0361838117 -0.368115485</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.0891985893</internalNodes>
          <leafValues>-0.0190140102 0.735606015</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00356555916</internalNodes>
          <leafValues>0.0877122283 -0.157074913</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.020483138</internalNodes>
          <leafValues>0.0489119776 -0.26541701</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.00239434768</internalNodes>
          <leafValues>0.203894198 -0.0663633645</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.000838169246</internalNodes>
          <leafValues>0.136509225 -0.0929862186</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.00446859561</internalNodes>
          <leafValues>0.103456259 -0.129057586</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0479851291</internalNodes>
          <leafValues>-0.514759541 0.0245246328</leafValues></_>
        <_>
          <internalNodes>0 -1 549 0.0264391713</internalNodes>
          <leafValues>0.0426966362 -0.280248523</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00275256252</internalNodes>
          <leafValues>-0.0894998014 0.153982043</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.00561238127</internalNodes>
          <leafValues>-0.103780106 0.125038669</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0560860634</internalNodes>
          <leafValues>0.381669462 -0.039239753</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.037465658</internalNodes>
          <leafValues>0.0309687909 -0.414868444</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.0122371893</internalNodes>
          <leafValues>0.0245784167 -0.447522044</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.0367073342</internalNodes>
          <leafValues>-0.225613415 0.0531721041</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.114888005</internalNodes>
          <leafValues>0.0237016305 -0.519932151</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0210931152</internalNodes>
          <leafValues>-0.224317133 0.0652748346</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.00210675295</internalNodes>
          <leafValues>0.193737477 -0.0736483857</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.0498534963</internalNodes>
          <leafValues>0.0256320164 -0.474638999</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.00559069915</internalNodes>
          <leafValues>-0.0885286853 0.131930575</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0179244801</internalNodes>
          <leafValues>-0.523289204 0.0220024362</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.00569647131</internalNodes>
          <leafValues>-0.467627317 0.021416964</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.141168326</internalNodes>
          <leafValues>-0.530205309 0.0189571567</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.00982496701</internalNodes>
          <leafValues>-0.801760197 0.0105958097</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.000662388222</internalNodes>
          <leafValues>-0.0873009488 0.114339806</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.0634689927</internalNodes>
          <leafValues>0.0714941621 -0.154913992</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.00180440885</internalNodes>
          <leafValues>0.0244929213 -0.451696157</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.0868310034</internalNodes>
          <leafValues>0.0247187056 -0.395905197</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.121580958</internalNodes>
          <leafValues>-0.262260914 0.0357782803</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.00775918039</internalNodes>
          <leafValues>0.0255887043 -0.374888539</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.0376317501</internalNodes>
          <leafValues>-0.531772435 0.0172312036</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.003894225</internalNodes>
          <leafValues>0.0238495283 -0.370660424</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.0783357471</internalNodes>
          <leafValues>0.0362631083 -0.262802422</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.003590493</internalNodes>
          <leafValues>0.149787709 -0.0763760731</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.0435281545</internalNodes>
          <leafValues>-0.2265632 0.0526690707</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.017130848</internalNodes>
          <leafValues>-0.0840608403 0.149028495</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.53622019</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 577 -0.470662534</internalNodes>
          <leafValues>0.378885627 -0.498841703</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.0201655142</internalNodes>
          <leafValues>-0.381387234 0.216737852</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.00160799595</internalNodes>
          <leafValues>-0.333148897 0.190827474</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.0117116719</internalNodes>
          <leafValues>0.2259105 -0.198496044</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.0642565042</internalNodes>
          <leafValues>0.281527758 -0.145579562</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0018676396</internalNodes>
          <leafValues>0.126903132 -0.229559138</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.00263428758</internalNodes>
          <leafValues>-0.0824465007 0.287812024</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.00661216862</internalNodes>
          <leafValues>0.151990831 -0.154660776</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.00117776636</internalNodes>
          <leafValues>-0.236385763 0.0706365928</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.0240773633</internalNodes>
          <leafValues>-0.0727330819 0.264787197</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.0266637504</internalNodes>
          <leafValues>-0.0562230684 0.320372283</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.00401185965</internalNodes>
          <leafValues>0.1115724 -0.147954464</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.014125105</internalNodes>
          <leafValues>-0.446832925 0.0549483337</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.0314679891</internalNodes>
          <leafValues>0.180907309 -0.104694076</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.00516465167</internalNodes>
          <leafValues>-0.106051579 0.160474077</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.0456278212</internalNodes>
          <leafValues>-0.0332899652 0.504028678</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.0676567107</internalNodes>
          <leafValues>0.0666518062 -0.247057095</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0818559974</internalNodes>
          <leafValues>0.0632079616 -0.276176989</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.0231044516</internalNodes>
          <leafValues>-0.813267887 0.0197186787</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0125295017</internalNodes>
          <leafValues>-0.531779408 0.0227093194</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.00320500368</internalNodes>
          <leafValues>-0.144560501 0.113501981</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.010049846</internalNodes>
          <leafValues>-0.311021656 0.0506737493</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.00601964816</internalNodes>
          <leafValues>-0.0796157941 0.206463873</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.480668098</internalNodes>
          <leafValues>-0.52844739 0.0278999116</leafValues></_>
        <_>
          <internalNodes>0 -1 601 0.166887015</internalNodes>
          <leafValues>0.0502822995 -0.306484103</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.00367517909</internalNodes>
          <leafValues>-0.0708125159 0.204957709</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.0095899161</internalNodes>
          <leafValues>0.0599542297 -0.23804149</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.00222586491</internalNodes>
          <leafValues>0.0446451195 -0.307408094</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.000786256802</internalNodes>
          <leafValues>0.150792807 -0.093971841</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.332567304</internalNodes>
          <leafValues>0.0202570371 -0.751428604</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.00479405094</internalNodes>
          <leafValues>-0.0631248876 0.238607734</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0303247776</internalNodes>
          <leafValues>-0.702748716 0.0202907939</leafValues></_>
        <_>
          <internalNodes>0 -1 609 0.108638078</internalNodes>
          <leafValues>0.0477193221 -0.241920799</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.00348869804</internalNodes>
          <leafValues>-0.125877216 0.125233039</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.0336892009</internalNodes>
          <leafValues>0.030697329 -0.413538873</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0100161973</internalNodes>
          <leafValues>-0.395607382 0.0313301794</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0854419619</internalNodes>
          <leafValues>-0.61223346 0.0188645069</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.104546145</internalNodes>
          <leafValues>0.137387559 -0.0924548358</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.118549213</internalNodes>
          <leafValues>-0.0196854565 0.628393829</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.0100751091</internalNodes>
          <leafValues>-0.0842968076 0.148358241</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.071626395</internalNodes>
          <leafValues>-0.56659472 0.0235338248</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.00489572436</internalNodes>
          <leafValues>0.031927526 -0.359789163</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0165362209</internalNodes>
          <leafValues>-0.70002538 0.0160910431</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0130134085</internalNodes>
          <leafValues>0.169013977 -0.0842397809</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.00404123124</internalNodes>
          <leafValues>-0.0903861597 0.189034924</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.147705078</internalNodes>
          <leafValues>0.0244547687 -0.546883583</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.011110438</internalNodes>
          <leafValues>0.0413863026 -0.292818606</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.0101055801</internalNodes>
          <leafValues>0.03572331 -0.365735233</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.34259671</internalNodes>
          <leafValues>0.234915659 -0.0490931794</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.217658743</internalNodes>
          <leafValues>-0.45364815 0.0328100994</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.163555279</internalNodes>
          <leafValues>-0.0292827953 0.434536099</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00557912979</internalNodes>
          <leafValues>0.0706984103 -0.203997418</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.099972479</internalNodes>
          <leafValues>0.041108001 -0.301793307</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.0214110836</internalNodes>
          <leafValues>0.179849744 -0.0685465857</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.0175929442</internalNodes>
          <leafValues>-0.0419812687 0.311497539</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.00107691414</internalNodes>
          <leafValues>-0.0808193311 0.151915669</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00296997046</internalNodes>
          <leafValues>-0.0805522501 0.142549038</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0146419713</internalNodes>
          <leafValues>0.0971535519 -0.132161498</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.00264521874</internalNodes>
          <leafValues>0.180947036 -0.0636020303</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.00650781766</internalNodes>
          <leafValues>0.0469519161 -0.243265226</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0558968931</internalNodes>
          <leafValues>-0.281872958 0.0398300849</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.0810838491</internalNodes>
          <leafValues>0.0575848743 -0.200119272</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.0202237107</internalNodes>
          <leafValues>-0.439020395 0.0230659898</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.00264678942</internalNodes>
          <leafValues>0.274844974 -0.0408095978</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0646549538</internalNodes>
          <leafValues>-0.276622444 0.0415182114</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.0109066665</internalNodes>
          <leafValues>0.0600375906 -0.185390815</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.00580334011</internalNodes>
          <leafValues>0.188187644 -0.0621259362</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.00230370695</internalNodes>
          <leafValues>0.0978382453 -0.112525932</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.0020243125</internalNodes>
          <leafValues>0.0296005365 -0.346843392</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0434642509</internalNodes>
          <leafValues>-0.257153302 0.0381533466</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.0128006665</internalNodes>
          <leafValues>-0.0432600789 0.244218752</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0686731935</internalNodes>
          <leafValues>-0.565845728 0.0182086863</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.109558985</internalNodes>
          <leafValues>0.00866374187 -0.920144022</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.158234179</internalNodes>
          <leafValues>0.0114792101 -0.659379959</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.00251702452</internalNodes>
          <leafValues>-0.0779501423 0.131033674</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.00180173828</internalNodes>
          <leafValues>0.173645437 -0.0577663668</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0177161898</internalNodes>
          <leafValues>-0.555199087 0.0189638902</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.300804645</internalNodes>
          <leafValues>-0.254330695 0.0368964411</leafValues></_>
        <_>
          <internalNodes>0 -1 655 0.019377809</internalNodes>
          <leafValues>0.0235386156 -0.435144216</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.470662534</internalNodes>
          <leafValues>-0.112465136 0.087736614</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.73903823</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 657 -0.449495554</internalNodes>
          <leafValues>0.377019942 -0.515495002</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.0020158398</internalNodes>
          <leafValues>-0.432106882 0.18768318</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.63200438</internalNodes>
          <leafValues>0.335869342 -0.166696966</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.00312153483</internalNodes>
          <leafValues>0.167992949 -0.267467886</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.00390347792</internalNodes>
          <leafValues>0.190970287 -0.205085322</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.0114318375</internalNodes>
          <leafValues>0.235659227 -0.112876117</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.00324389059</internalNodes>
          <leafValues>0.138817474 -0.189590111</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.0025784513</internalNodes>
          <leafValues>0.135621905 -0.187814638</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.1124589</internalNodes>
          <leafValues>0.0823958367 -0.29323563</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.000720543729</internalNodes>
          <leafValues>-0.113014199 0.195450768</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.0125268903</internalNodes>
          <leafValues>-0.665811896 0.0319664404</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -1.00343871</internalNodes>
          <leafValues>0.249566644 -0.0862788633</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.00631235167</internalNodes>
          <leafValues>-0.0704439357 0.273057163</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.00150257687</internalNodes>
          <leafValues>0.272702813 -0.0649484918</leafValues></_>
        <_>
          <internalNodes>0 -1 671 0.000502504641</internalNodes>
          <leafValues>-0.0951132327 0.190994412</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.0102554113</internalNodes>
          <leafValues>0.127781227 -0.176648363</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.184392363</internalNodes>
          <leafValues>-0.0404920503 0.433764935</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.0188957248</internalNodes>
          <leafValues>0.088745065 -0.201728851</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.152960807</internalNodes>
          <leafValues>-0.436398536 0.0491135232</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.129150167</internalNodes>
          <leafValues>0.0344611257 -0.479191929</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.0702115521</internalNodes>
          <leafValues>0.0205525588 -0.634359479</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.00157714658</internalNodes>
          <leafValues>0.13090989 -0.11892873</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00470666587</internalNodes>
          <leafValues>-0.0967965648 0.167236328</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.00380065199</internalNodes>
          <leafValues>-0.0999380052 0.169425741</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0455496982</internalNodes>
          <leafValues>-0.459335893 0.0367500596</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.0753538311</internalNodes>
          <leafValues>0.522352159 -0.0342921093</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.0767114609</internalNodes>
          <leafValues>-0.377783865 0.038749665</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.249201462</internalNodes>
          <leafValues>-0.430501521 0.0306593291</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.0142275728</internalNodes>
          <leafValues>0.13059631 -0.118714646</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.00578622194</internalNodes>
          <leafValues>0.229091823 -0.0525701605</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.00354878674</internalNodes>
          <leafValues>0.16897352 -0.0790475383</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0186010115</internalNodes>
          <leafValues>-0.262700409 0.0499206521</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.163322374</internalNodes>
          <leafValues>-0.480532289 0.0265248232</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0285752341</internalNodes>
          <leafValues>-0.617844701 0.0176371504</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0397906937</internalNodes>
          <leafValues>0.183679149 -0.0689057559</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.0669769794</internalNodes>
          <leafValues>0.0391978845 -0.323228449</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.0421494804</internalNodes>
          <leafValues>-0.0374472365 0.344760239</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.0164846554</internalNodes>
          <leafValues>-0.43131125 0.0293528456</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.0149959112</internalNodes>
          <leafValues>-0.420354843 0.0256748386</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0241451506</internalNodes>
          <leafValues>0.0430886261 -0.274671286</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.000770054408</internalNodes>
          <leafValues>-0.190737307 0.0604916438</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.00169929559</internalNodes>
          <leafValues>-0.070272997 0.181825519</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0131315961</internalNodes>
          <leafValues>0.211132661 -0.0660853386</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.0240049995</internalNodes>
          <leafValues>0.0588732213 -0.193294093</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.177523553</internalNodes>
          <leafValues>-0.272920519 0.0411067978</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.0167374462</internalNodes>
          <leafValues>0.0844877958 -0.14348644</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0102574667</internalNodes>
          <leafValues>0.16045931 -0.0738627687</leafValues></_>
        <_>
          <internalNodes>0 -1 704 0.0116399266</internalNodes>
          <leafValues>0.0245662183 -0.463884801</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.000743298093</internalNodes>
          <leafValues>-0.0731701106 0.154884756</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.0412175283</internalNodes>
          <leafValues>0.0151182059 -0.846267402</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0216212347</internalNodes>
          <leafValues>-0.269503981 0.037294928</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.00751597201</internalNodes>
          <leafValues>-0.231948391 0.0469247513</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.0198056735</internalNodes>
          <leafValues>-0.763937473 0.0135341752</leafValues></_>
        <_>
          <internalNodes>0 -1 710 0.000818603206</internalNodes>
          <leafValues>-0.0750521123 0.141980171</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.176595926</internalNodes>
          <leafValues>-0.749366581 0.0139876148</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.0671282038</internalNodes>
          <leafValues>0.212033063 -0.0579911657</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.00150082295</internalNodes>
          <leafValues>-0.0664139092 0.162951186</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.0132216075</internalNodes>
          <leafValues>0.212155625 -0.0525350794</leafValues></_>
        <_>
          <internalNodes>0 -1 715 0.14867115</internalNodes>
          <leafValues>0.035610918 -0.29222247</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.0504266247</internalNodes>
          <leafValues>-0.0690734163 0.166093931</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.00495355716</internalNodes>
          <leafValues>-0.131422713 0.0941958055</leafValues></_>
        <_>
          <internalNodes>0 -1 718 0.00206900341</internalNodes>
          <leafValues>-0.103637755 0.0925586671</leafValues></_>
        <_>
          <internalNodes>0 -1 719 0.00646913331</internalNodes>
          <leafValues>-0.0357762426 0.292655945</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.00379571621</internalNodes>
          <leafValues>-0.432985961 0.0237305779</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.0025158138</internalNodes>
          <leafValues>0.0814955309 -0.121166594</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.000527548953</internalNodes>
          <leafValues>0.134628639 -0.0727354065</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.00843921956</internalNodes>
          <leafValues>-0.694173038 0.0140140383</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.00577057758</internalNodes>
          <leafValues>-0.52347362 0.0158924907</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.00118176523</internalNodes>
          <leafValues>-0.0530269518 0.180358514</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.0533799194</internalNodes>
          <leafValues>-0.505202293 0.0206033289</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.0426857658</internalNodes>
          <leafValues>-0.674321055 0.0121430513</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.012082763</internalNodes>
          <leafValues>0.0161583517 -0.502676904</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.138331622</internalNodes>
          <leafValues>0.0281634424 -0.326536685</leafValues></_>
        <_>
          <internalNodes>0 -1 730 -0.0499461964</internalNodes>
          <leafValues>0.220422566 -0.0512347072</leafValues></_>
        <_>
          <internalNodes>0 -1 731 0.00836504437</internalNodes>
          <leafValues>0.0300903749 -0.327073812</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.000466792379</internalNodes>
          <leafValues>-0.101853691 0.0967094153</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.0386070013</internalNodes>
          <leafValues>-0.644603848 0.0147156687</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.0256993398</internalNodes>
          <leafValues>0.0949923545 -0.0971213505</leafValues></_>
        <_>
          <internalNodes>0 -1 735 0.00248723989</internalNodes>
          <leafValues>-0.101410329 0.0974552333</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.00651903497</internalNodes>
          <leafValues>-0.0604268759 0.204607502</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.72896028</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 737 -0.132184833</internalNodes>
          <leafValues>0.314846188 -0.564990163</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.545052111</internalNodes>
          <leafValues>0.251379997 -0.322500169</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.00349073741</internalNodes>
          <leafValues>0.174959883 -0.271216154</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.0149318017</internalNodes>
          <leafValues>0.092751123 -0.404594928</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.792247176</internalNodes>
          <leafValues>0.272449195 -0.120841801</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.00591602735</internalNodes>
          <leafValues>0.345807374 -0.0803207532</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0192915462</internalNodes>
          <leafValues>0.187586606 -0.125491127</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0801618844</internalNodes>
          <leafValues>0.407289863 -0.0632895678</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.00923514366</internalNodes>
          <leafValues>0.107451022 -0.25254795</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.00544378394</internalNodes>
          <leafValues>0.144848034 -0.134050921</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.112542152</internalNodes>
          <leafValues>0.183535561 -0.111218497</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.0659453273</internalNodes>
          <leafValues>0.0784106255 -0.309992194</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.00118444022</internalNodes>
          <leafValues>0.162453011 -0.118271202</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.0973279625</internalNodes>
          <leafValues>-0.0294025727 0.569726348</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.00105310697</internalNodes>
          <leafValues>-0.237362429 0.0854409859</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.00132703804</internalNodes>
          <leafValues>0.0885549188 -0.179329917</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.0277063958</internalNodes>
          <leafValues>0.108697891 -0.183124974</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.00151018403</internalNodes>
          <leafValues>-0.0752232 0.205352962</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0519037768</internalNodes>
          <leafValues>-0.224946186 0.0732995346</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0569786355</internalNodes>
          <leafValues>0.0623294413 -0.236511037</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.00225193379</internalNodes>
          <leafValues>0.0259502828 -0.556690514</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.00201330194</internalNodes>
          <leafValues>-0.101730794 0.140190333</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.11343091</internalNodes>
          <leafValues>0.0375571065 -0.414880514</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.0911830068</internalNodes>
          <leafValues>0.226212382 -0.080575943</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.00539418496</internalNodes>
          <leafValues>0.0996090844 -0.17735</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.00106134289</internalNodes>
          <leafValues>-0.0908369869 0.158514246</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.135650665</internalNodes>
          <leafValues>-0.397533506 0.0417755879</leafValues></_>
        <_>
          <internalNodes>0 -1 764 0.0126154525</internalNodes>
          <leafValues>0.0346457846 -0.375252336</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.0549006611</internalNodes>
          <leafValues>-0.350040346 0.0395152792</leafValues></_>
        <_>
          <internalNodes>0 -1 766 0.0322761312</internalNodes>
          <leafValues>0.0187167879 -0.604094565</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.0162422284</internalNodes>
          <leafValues>-0.292007506 0.0404592939</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.186733752</internalNodes>
          <leafValues>-0.774759471 0.0136458082</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.00140677812</internalNodes>
          <leafValues>-0.107496671 0.107474215</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.217247844</internalNodes>
          <leafValues>-0.323255271 0.0345245861</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.00264225667</internalNodes>
          <leafValues>0.135913536 -0.0898381397</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.0156176453</internalNodes>
          <leafValues>-0.0548456199 0.223540992</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.00741668185</internalNodes>
          <leafValues>0.137217686 -0.113736816</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.161623508</internalNodes>
          <leafValues>-0.800987005 0.0158513095</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.00458922517</internalNodes>
          <leafValues>-0.459302068 0.0225214791</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.00257134717</internalNodes>
          <leafValues>-0.338765264 0.0318772271</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.00258352794</internalNodes>
          <leafValues>0.151231185 -0.0768064335</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.00102397474</internalNodes>
          <leafValues>0.159516811 -0.0678984448</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.000656360178</internalNodes>
          <leafValues>-0.0580347404 0.191464618</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.000720004551</internalNodes>
          <leafValues>0.0969789699 -0.114201888</leafValues></_>
        <_>
          <internalNodes>0 -1 781 0.0221004821</internalNodes>
          <leafValues>-0.0389842764 0.277362913</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.14563939</internalNodes>
          <leafValues>-0.020751046 0.503511786</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.00247232104</internalNodes>
          <leafValues>0.0558268018 -0.193033561</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.127822131</internalNodes>
          <leafValues>-0.0804208964 0.15840663</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.00584855117</internalNodes>
          <leafValues>-0.342549205 0.0344459936</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0530745536</internalNodes>
          <leafValues>-0.451820731 0.0243372247</leafValues></_>
        <_>
          <internalNodes>0 -1 787 0.00804444123</internalNodes>
          <leafValues>-0.0847328305 0.131165892</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.106715247</internalNodes>
          <leafValues>0.0253761355 -0.423625708</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.0177488737</internalNodes>
          <leafValues>-0.626039147 0.016135484</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.0325751156</internalNodes>
          <leafValues>0.0632783398 -0.175718978</leafValues></_>
        <_>
          <internalNodes>0 -1 791 0.000700332457</internalNodes>
          <leafValues>-0.0861159489 0.119381972</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.0605091527</internalNodes>
          <leafValues>0.0555990376 -0.170874789</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.0280957744</internalNodes>
          <leafValues>0.130815312 -0.0812330246</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.109499373</internalNodes>
          <leafValues>0.0581689849 -0.185523272</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.262724429</internalNodes>
          <leafValues>0.211096644 -0.0511702225</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.0472221971</internalNodes>
          <leafValues>-0.342126429 0.0293330345</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0127299577</internalNodes>
          <leafValues>-0.0899320692 0.12856327</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.0310687199</internalNodes>
          <leafValues>0.184663936 -0.0631507412</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.292899907</internalNodes>
          <leafValues>0.735616624 -0.0145446081</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.629522085</internalNodes>
          <leafValues>-0.780514538 0.015779078</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.202580437</internalNodes>
          <leafValues>0.0103351874 -0.769685507</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.00823150761</internalNodes>
          <leafValues>-0.0663288832 0.1516895</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.0103450231</internalNodes>
          <leafValues>0.142667621 -0.0706896335</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.00376887526</internalNodes>
          <leafValues>-0.127510473 0.083944276</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.0559920967</internalNodes>
          <leafValues>0.0275161956 -0.384832293</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.0147152282</internalNodes>
          <leafValues>-0.917719364 0.00964851491</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.163919404</internalNodes>
          <leafValues>-0.269390136 0.0317721702</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0100057553</internalNodes>
          <leafValues>-0.311746299 0.0283295847</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.103439897</internalNodes>
          <leafValues>-0.776131094 0.0106395893</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.00663604122</internalNodes>
          <leafValues>-0.394686043 0.020141907</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.00172109192</internalNodes>
          <leafValues>-0.0652127266 0.129082695</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.00237309979</internalNodes>
          <leafValues>-0.634339929 0.0135777444</leafValues></_>
        <_>
          <internalNodes>0 -1 813 0.001288509</internalNodes>
          <leafValues>-0.0648968145 0.128273949</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.00212630862</internalNodes>
          <leafValues>0.173675567 -0.0857450441</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.0189584866</internalNodes>
          <leafValues>0.0414718799 -0.221196875</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.00040179491</internalNodes>
          <leafValues>0.181116089 -0.0495388135</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.72115457</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 817 -0.866446376</internalNodes>
          <leafValues>0.390854985 -0.426800936</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0011967835</internalNodes>
          <leafValues>0.16439788 -0.417968839</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.119602993</internalNodes>
          <leafValues>0.320005417 -0.220690653</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.0189516526</internalNodes>
          <leafValues>0.203910813 -0.269378275</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.00368040893</internalNodes>
          <leafValues>-0.195095226 0.151317418</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0300257392</internalNodes>
          <leafValues>0.124587484 -0.212004185</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.00302904542</internalNodes>
          <leafValues>0.114790373 -0.242599532</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.23790209</internalNodes>
          <leafValues>0.604080141 -0.0452523418</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.000377786782</internalNodes>
          <leafValues>-0.0986802727 0.227682754</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.444016993</internalNodes>
          <leafValues>0.28318274 -0.0679935366</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.0473347194</internalNodes>
          <leafValues>-0.0449312031 0.443899214</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.00159062841</internalNodes>
          <leafValues>0.107829951 -0.174564764</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.00251007359</internalNodes>
          <leafValues>0.0787618458 -0.254932463</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0125773763</internalNodes>
          <leafValues>0.0396694466 -0.441609323</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.0771860182</internalNodes>
          <leafValues>-0.666991532 0.0237130113</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.0315719917</internalNodes>
          <leafValues>-0.0695348755 0.292118728</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.00318514602</internalNodes>
          <leafValues>-0.167065606 0.0894857943</leafValues></_>
        <_>
          <internalNodes>0 -1 834 0.093573615</internalNodes>
          <leafValues>-0.0321631543 0.461539418</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.00947441906</internalNodes>
          <leafValues>0.0445200689 -0.33418709</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.120069727</internalNodes>
          <leafValues>-0.215234518 0.0705273747</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0138429711</internalNodes>
          <leafValues>0.146745801 -0.0984242335</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.00118411123</internalNodes>
          <leafValues>-0.0820116028 0.171243384</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.0100978054</internalNodes>
          <leafValues>0.136508182 -0.112803049</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.0166934729</internalNodes>
          <leafValues>-0.0551887043 0.270438313</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.0291415788</internalNodes>
          <leafValues>0.0450057872 -0.283270955</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.0049750465</internalNodes>
          <leafValues>-0.0729881376 0.185920522</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.27350843</internalNodes>
          <leafValues>-0.45611167 0.0302227475</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.0213076249</internalNodes>
          <leafValues>-0.583245099 0.0189124178</leafValues></_>
        <_>
          <internalNodes>0 -1 845 0.00227992074</internalNodes>
          <leafValues>-0.0703743994 0.181672931</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.260549843</internalNodes>
          <leafValues>0.585121632 -0.0208796952</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.414099693</internalNodes>
          <leafValues>0.243613705 -0.0528316386</leafValues></_>
        <_>
          <internalNodes>0 -1 848 0.125177413</internalNodes>
          <leafValues>0.0501285605 -0.28471297</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0315176845</internalNodes>
          <leafValues>0.176666662 -0.072301589</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0925423354</internalNodes>
          <leafValues>-0.037458498 0.342547119</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0275067035</internalNodes>
          <leafValues>-0.317125857 0.0417125858</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.141532078</internalNodes>
          <leafValues>-0.388636231 0.0308487527</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.00115274871</internalNodes>
          <leafValues>0.114259429 -0.108652078</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.00496003125</internalNodes>
          <leafValues>0.0266806949 -0.429000527</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.00188882486</internalNodes>
          <leafValues>0.181703433 -0.0643093362</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.00385138113</internalNodes>
          <leafValues>-0.064499639 0.244074434</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0363236591</internalNodes>
          <leafValues>-0.190723345 0.0594756864</leafValues></_>
        <_>
          <internalNodes>0 -1 858 0.00202549389</internalNodes>
          <leafValues>-0.122680627 0.089690797</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.145561159</internalNodes>
          <leafValues>-0.0178704839 0.63687861</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.00979634933</internalNodes>
          <leafValues>0.0299487635 -0.39175415</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.0992998034</internalNodes>
          <leafValues>-0.0262670331 0.448861033</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.375629604</internalNodes>
          <leafValues>-0.428567916 0.0264186189</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.00245769182</internalNodes>
          <leafValues>0.0994586721 -0.125700206</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.0189825036</internalNodes>
          <leafValues>-0.353881925 0.0309572071</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.314719439</internalNodes>
          <leafValues>-0.862873316 0.0114791784</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.200751156</internalNodes>
          <leafValues>0.0141509566 -0.568035245</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.170656443</internalNodes>
          <leafValues>0.228975371 -0.0480872132</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.0465962477</internalNodes>
          <leafValues>0.0237270016 -0.407347977</leafValues></_>
        <_>
          <internalNodes>0 -1 869 0.00898371451</internalNodes>
          <leafValues>-0.0214367267 0.467079222</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.299303532</internalNodes>
          <leafValues>-0.726716459 0.013850389</leafValues></_>
        <_>
          <internalNodes>0 -1 871 0.137738258</internalNodes>
          <leafValues>0.0156536754 -0.523581803</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.288999975</internalNodes>
          <leafValues>-0.278544962 0.0321439207</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.320466101</internalNodes>
          <leafValues>0.163853675 -0.0594971552</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.00652207714</internalNodes>
          <leafValues>-0.0759560242 0.126471996</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0135148745</internalNodes>
          <leafValues>0.0896552727 -0.121111006</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.0231366754</internalNodes>
          <leafValues>-0.0467704348 0.229147375</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.0056361719</internalNodes>
          <leafValues>0.0527519584 -0.19083108</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.00116867665</internalNodes>
          <leafValues>0.140671566 -0.0710287541</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.00621088082</internalNodes>
          <leafValues>-0.420659453 0.0220841449</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.0945210829</internalNodes>
          <leafValues>-0.0760015324 0.119095206</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.00289724767</internalNodes>
          <leafValues>0.0299351793 -0.331175029</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.00211346941</internalNodes>
          <leafValues>-0.0562380888 0.166273251</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.000644801592</internalNodes>
          <leafValues>-0.0917225778 0.113760129</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.199949414</internalNodes>
          <leafValues>0.0195473861 -0.46985653</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.00175261335</internalNodes>
          <leafValues>0.132871136 -0.0691249445</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.00545442104</internalNodes>
          <leafValues>0.0173627604 -0.500711203</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.0226381756</internalNodes>
          <leafValues>-0.0502942018 0.174463928</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.0143440291</internalNodes>
          <leafValues>-0.0490564518 0.165293977</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.00497344043</internalNodes>
          <leafValues>0.0777645335 -0.148721233</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.0202516951</internalNodes>
          <leafValues>-0.013197111 0.688385367</leafValues></_>
        <_>
          <internalNodes>0 -1 891 0.00693699066</internalNodes>
          <leafValues>0.0493649878 -0.18639642</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.00368375238</internalNodes>
          <leafValues>0.197502136 -0.0498796999</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.00136098568</internalNodes>
          <leafValues>-0.368977606 0.0246199984</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.0573269948</internalNodes>
          <leafValues>0.582457125 -0.0163494702</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.00184418389</internalNodes>
          <leafValues>0.0221854653 -0.379653633</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.00237382529</internalNodes>
          <leafValues>0.111020051 -0.074060753</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.72249877</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 897 -0.45710057</internalNodes>
          <leafValues>0.394612491 -0.42889294</leafValues></_>
        <_>
          <internalNodes>0 -1 898 0.00238185422</internalNodes>
          <leafValues>-0.359321386 0.154163241</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0163372215</internalNodes>
          <leafValues>0.171540484 -0.305104792</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0179157499</internalNodes>
          <leafValues>0.144131735 -0.247455895</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.0254769828</internalNodes>
          <leafValues>0.243374065 -0.134923115</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.209538087</internalNodes>
          <leafValues>0.482273102 -0.0720689446</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.00357337762</internalNodes>
          <leafValues>-0.204075292 0.10905835</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.144689038</internalNodes>
          <leafValues>-0.607314885 0.0360301211</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.000548445736</internalNodes>
          <leafValues>0.220700368 -0.0973089784</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.00248943642</internalNodes>
          <leafValues>-0.164372459 0.114570469</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.0037506544</internalNodes>
          <leafValues>-0.111877471 0.193818226</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.046565216</internalNodes>
          <leafValues>0.101575717 -0.15981397</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.00457215402</internalNodes>
          <leafValues>0.238252863 -0.0703388378</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.0122863268</internalNodes>
          <leafValues>0.15585269 -0.108310267</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0206460282</internalNodes>
          <leafValues>0.226119816 -0.0795666352</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.0105047282</internalNodes>
          <leafValues>-0.0485905632 0.408071607</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.00697793439</internalNodes>
          <leafValues>0.108466052 -0.185790315</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.0571770184</internalNodes>
          <leafValues>-0.0881432593 0.181914702</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.135545507</internalNodes>
          <leafValues>0.255585074 -0.0665232167</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.0022432413</internalNodes>
          <leafValues>0.126143605 -0.128200084</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.036330618</internalNodes>
          <leafValues>-0.662276566 0.026661396</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.001798718</internalNodes>
          <leafValues>-0.115278997 0.133272693</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0211660527</internalNodes>
          <leafValues>-0.485512257 0.0285574198</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.00298549212</internalNodes>
          <leafValues>-0.0906344801 0.150378272</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.123968542</internalNodes>
          <leafValues>0.542841315 -0.0246746335</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.00688199466</internalNodes>
          <leafValues>0.230334342 -0.0651043504</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.064434886</internalNodes>
          <leafValues>-0.232503012 0.0624847561</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.0822792053</internalNodes>
          <leafValues>-0.2930426 0.0467317477</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0147533361</internalNodes>
          <leafValues>-0.339092106 0.035417214</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.00474903872</internalNodes>
          <leafValues>-0.148360759 0.0905104578</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.0261474326</internalNodes>
          <leafValues>-0.0336232483 0.379954666</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.276447713</internalNodes>
          <leafValues>-0.379449755 0.0339482389</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.00372202857</internalNodes>
          <leafValues>0.217137262 -0.0669619069</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.00593488058</internalNodes>
          <leafValues>-0.0524722673 0.225341469</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.130684093</internalNodes>
          <leafValues>0.0431993194 -0.301382869</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.0134071875</internalNodes>
          <leafValues>0.0218035132 -0.51180476</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.00924242474</internalNodes>
          <leafValues>-0.0668008626 0.190540835</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.00594461709</internalNodes>
          <leafValues>0.0802434608 -0.153246015</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.015508024</internalNodes>
          <leafValues>0.036620345 -0.337199152</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0134615023</internalNodes>
          <leafValues>-0.0586200021 0.208723962</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.0695626214</internalNodes>
          <leafValues>-0.527144492 0.0230785254</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.0186948813</internalNodes>
          <leafValues>0.0406301916 -0.265168369</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.00942220725</internalNodes>
          <leafValues>0.165541679 -0.0705755129</leafValues></_>
        <_>
          <internalNodes>0 -1 940 0.0144324489</internalNodes>
          <leafValues>0.0206771027 -0.540860772</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.0339647904</internalNodes>
          <leafValues>-0.0166560579 0.711944997</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0019024075</internalNodes>
          <leafValues>0.120219849 -0.088822417</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0239288397</internalNodes>
          <leafValues>-0.0701851547 0.159592062</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.00546356477</internalNodes>
          <leafValues>0.074803412 -0.203919724</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.00740638189</internalNodes>
          <leafValues>0.0203357097 -0.473385751</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.00242622942</internalNodes>
          <leafValues>0.141190678 -0.0788669959</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.00535388198</internalNodes>
          <leafValues>-0.423373729 0.0239506997</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.00168150337</internalNodes>
          <leafValues>-0.0808457881 0.138436437</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.0107805831</internalNodes>
          <leafValues>-0.0529222414 0.186130479</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.0161656104</internalNodes>
          <leafValues>0.018815713 -0.531764567</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.043623168</internalNodes>
          <leafValues>-0.544377565 0.0167710297</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.0781167746</internalNodes>
          <leafValues>-0.600854516 0.0141522866</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.00304336194</internalNodes>
          <leafValues>0.0893124864 -0.104274482</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.0172496364</internalNodes>
          <leafValues>-0.686190605 0.0144408206</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.00281061605</internalNodes>
          <leafValues>0.130167857 -0.0767300054</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.0268115513</internalNodes>
          <leafValues>-0.0365172327 0.30205521</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0303268619</internalNodes>
          <leafValues>-0.303818673 0.0397203304</leafValues></_>
        <_>
          <internalNodes>0 -1 958 0.154461086</internalNodes>
          <leafValues>0.0752731189 -0.153695375</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.0158906914</internalNodes>
          <leafValues>-0.329567224 0.0354056843</leafValues></_>
        <_>
          <internalNodes>0 -1 960 0.000531816506</internalNodes>
          <leafValues>-0.206203893 0.0520046912</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.000935673597</internalNodes>
          <leafValues>0.12903735 -0.0944257826</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.00565503445</internalNodes>
          <leafValues>-0.391510457 0.0254594553</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.0132186757</internalNodes>
          <leafValues>0.244803205 -0.039366249</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.00963931251</internalNodes>
          <leafValues>-0.456335664 0.0239198226</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.088970229</internalNodes>
          <leafValues>-0.434919178 0.0199731886</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0378059559</internalNodes>
          <leafValues>-0.574339688 0.0152315972</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.0126320925</internalNodes>
          <leafValues>0.023217462 -0.387411982</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.00728020445</internalNodes>
          <leafValues>-0.125948951 0.0902338848</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.0113957934</internalNodes>
          <leafValues>0.100983381 -0.0988795161</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.00269345613</internalNodes>
          <leafValues>0.114216372 -0.0881905928</leafValues></_>
        <_>
          <internalNodes>0 -1 971 -0.357258558</internalNodes>
          <leafValues>-0.309653223 0.0298918858</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.00299345329</internalNodes>
          <leafValues>-0.0643023029 0.15784274</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.0545555204</internalNodes>
          <leafValues>0.320145786 -0.0291835535</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0178647991</internalNodes>
          <leafValues>0.0446852706 -0.212688312</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.000687936903</internalNodes>
          <leafValues>0.116671875 -0.0855631232</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.0012154826</internalNodes>
          <leafValues>-0.0656230971 0.154270664</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.66321826</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 977 -0.387774676</internalNodes>
          <leafValues>0.370488942 -0.414908856</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.0564140156</internalNodes>
          <leafValues>0.228831604 -0.275410533</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.00257421564</internalNodes>
          <leafValues>-0.299424082 0.175895408</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.174402595</internalNodes>
          <leafValues>0.246188208 -0.192826018</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.00204392988</internalNodes>
          <leafValues>0.137171149 -0.295421779</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.00385076809</internalNodes>
          <leafValues>-0.179574326 0.141034648</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.00279829279</internalNodes>
          <leafValues>-0.125892743 0.175277174</leafValues></_>
        <_>
          <internalNodes>0 -1 984 0.0729523748</internalNodes>
          <leafValues>0.0429547802 -0.522836685</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.0588421077</internalNodes>
          <leafValues>-0.384971529 0.0502252728</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.0195187572</internalNodes>
          <leafValues>0.046730645 -0.394688964</leafValues></_>
        <_>
          <internalNodes>0 -1 987 -0.0819393173</internalNodes>
          <leafValues>0.519370735 -0.0402420126</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.0910974443</internalNodes>
          <leafValues>0.0436762683 -0.419883251</leafValues></_>
        <_>
          <internalNodes>0 -1 989 0.00812477432</internalNodes>
          <leafValues>-0.0696028024 0.262099236</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0102312621</internalNodes>
          <leafValues>-0.628765583 0.0301083233</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.0761031806</internalNodes>
          <leafValues>-0.354309976 0.0423942506</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.00942609645</internalNodes>
          <leafValues>-0.151249245 0.107089169</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.0522418693</internalNodes>
          <leafValues>0.0264173672 -0.53512603</leafValues></_>
        <_>
          <internalNodes>0 -1 994 0.00409333734</internalNodes>
          <leafValues>0.0338315405 -0.388564587</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.000697321084</internalNodes>
          <leafValues>0.175021186 -0.0778895393</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.081811741</internalNodes>
          <leafValues>-0.580703795 0.0197704136</leafValues></_>
        <_>
          <internalNodes>0 -1 997 0.0120375771</internalNodes>
          <leafValues>0.0243387651 -0.432103544</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.00288079865</internalNodes>
          <leafValues>0.0827987418 -0.135422215</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.0684852898</internalNodes>
          <leafValues>0.0507407077 -0.237499014</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.00695572933</internalNodes>
          <leafValues>0.0862345994 -0.159191787</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.00705537759</internalNodes>
          <leafValues>0.158471525 -0.0935349539</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0198420174</internalNodes>
          <leafValues>-0.0559535809 0.27094093</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0597487241</internalNodes>
          <leafValues>0.0966957882 -0.132128432</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.0202575065</internalNodes>
          <leafValues>-0.216244206 0.0605389439</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.0169444159</internalNodes>
          <leafValues>-0.437903464 0.0251641981</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 0.0693107769</internalNodes>
          <leafValues>-0.032845445 0.33847636</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.134105027</internalNodes>
          <leafValues>-0.420247674 0.0300912485</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.497105628</internalNodes>
          <leafValues>0.231932491 -0.0550367609</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.0136728575</internalNodes>
          <leafValues>-0.578469336 0.023915533</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.0153322611</internalNodes>
          <leafValues>0.033536762 -0.306893021</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.054920353</internalNodes>
          <leafValues>-0.0642809719 0.174497515</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.00544457883</internalNodes>
          <leafValues>0.0545681715 -0.207073525</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 -0.387774676</internalNodes>
          <leafValues>-0.145320699 0.0989699438</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.0119191734</internalNodes>
          <leafValues>-0.454776853 0.023579834</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.243904799</internalNodes>
          <leafValues>-0.0206266772 0.543397069</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.349583149</internalNodes>
          <leafValues>0.207853153 -0.0469164178</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.358292878</internalNodes>
          <leafValues>-0.712476373 0.0169848725</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.30925253</internalNodes>
          <leafValues>-0.481589496 0.0193032958</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 0.0189625174</internalNodes>
          <leafValues>-0.0527212881 0.19622542</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.00468890555</internalNodes>
          <leafValues>-0.0529658049 0.187660247</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.00278360024</internalNodes>
          <leafValues>0.321718782 -0.0309056658</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.078340441</internalNodes>
          <leafValues>-0.670778573 0.0160978399</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.000946761691</internalNodes>
          <leafValues>-0.0662747622 0.156676516</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.0143015422</internalNodes>
          <leafValues>0.101671807 -0.104826488</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.00100780744</internalNodes>
          <leafValues>-0.0746096522 0.129338384</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 0.0119877197</internalNodes>
          <leafValues>0.0262205396 -0.400427103</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.0121551622</internalNodes>
          <leafValues>-0.403905481 0.0209580157</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 0.00116439268</internalNodes>
          <leafValues>-0.0944772139 0.100302413</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.0216020048</internalNodes>
          <leafValues>0.0388739966 -0.244617149</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.000527809141</internalNodes>
          <leafValues>-0.0766478777 0.131885231</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.0851893649</internalNodes>
          <leafValues>0.165754065 -0.0653211027</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.00519862957</internalNodes>
          <leafValues>0.166069061 -0.0600838512</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 0.0596625395</internalNodes>
          <leafValues>0.0409732424 -0.276391923</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.0620326847</internalNodes>
          <leafValues>-0.0673800632 0.165782809</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.0413905233</internalNodes>
          <leafValues>-0.0270037446 0.395211875</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.00601369655</internalNodes>
          <leafValues>-0.104480788 0.111257128</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 -0.00257317349</internalNodes>
          <leafValues>-0.453539729 0.021016404</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 -0.00368586415</internalNodes>
          <leafValues>0.168212652 -0.0578720607</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.134290904</internalNodes>
          <leafValues>-0.695654094 0.0150319058</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 0.224356264</internalNodes>
          <leafValues>0.0127607873 -0.615319252</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.0556388944</internalNodes>
          <leafValues>-0.0343091674 0.384556442</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.108345442</internalNodes>
          <leafValues>-0.395817846 0.0244514439</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.0104934713</internalNodes>
          <leafValues>0.0203965604 -0.434466839</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 0.00699080294</internalNodes>
          <leafValues>-0.0581640825 0.160827562</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.00792236626</internalNodes>
          <leafValues>0.207164541 -0.0463765375</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.159708008</internalNodes>
          <leafValues>-0.288249403 0.0375408344</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.0664514378</internalNodes>
          <leafValues>0.0664519519 -0.14118956</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 0.23035121</internalNodes>
          <leafValues>0.0185690969 -0.530089319</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 0.00187908602</internalNodes>
          <leafValues>-0.0927176103 0.113739915</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 0.00935897138</internalNodes>
          <leafValues>0.0344267115 -0.264139712</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.000608067261</internalNodes>
          <leafValues>0.123571187 -0.0740878284</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 -0.021449998</internalNodes>
          <leafValues>0.13705799 -0.0678613409</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.000412181282</internalNodes>
          <leafValues>-0.101264589 0.106445178</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 0.0027949647</internalNodes>
          <leafValues>-0.0728261769 0.126103342</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.0047263517</internalNodes>
          <leafValues>0.0306434035 -0.296243608</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 0.00116965454</internalNodes>
          <leafValues>-0.138238996 0.0725228265</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.77414274</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1057 -0.637754679</internalNodes>
          <leafValues>0.309325457 -0.410485029</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.00191117218</internalNodes>
          <leafValues>-0.450228691 0.168146908</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 -0.136775538</internalNodes>
          <leafValues>0.319530308 -0.204340786</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.000994933303</internalNodes>
          <leafValues>0.12866354 -0.370381266</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.028720757</internalNodes>
          <leafValues>0.126224592 -0.274508983</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.00141387724</internalNodes>
          <leafValues>0.18061465 -0.170793876</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.0117888516</internalNodes>
          <leafValues>-0.208767086 0.144176856</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 -0.0114466529</internalNodes>
          <leafValues>-0.309458852 0.0709604174</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.00322377682</internalNodes>
          <leafValues>0.105250657 -0.20676282</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.0890075564</internalNodes>
          <leafValues>0.545250475 -0.0385169834</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.00494929869</internalNodes>
          <leafValues>-0.0409155712 0.442297518</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -0.00132564688</internalNodes>
          <leafValues>0.0835073739 -0.304286242</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.0830258876</internalNodes>
          <leafValues>0.0431713089 -0.40946883</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.00275972392</internalNodes>
          <leafValues>0.0890132263 -0.196190223</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.313479006</internalNodes>
          <leafValues>-0.696612656 0.0226277485</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.172520086</internalNodes>
          <leafValues>0.207694516 -0.0797783583</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 -0.00463615637</internalNodes>
          <leafValues>0.547595918 -0.0298114847</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.00456633931</internalNodes>
          <leafValues>-0.090877071 0.180072665</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.0225203782</internalNodes>
          <leafValues>-0.599077404 0.0322142988</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.113590784</internalNodes>
          <leafValues>-0.552069426 0.0303377006</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 0.0211683922</internalNodes>
          <leafValues>-0.0740686655 0.21154575</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 -0.012909526</internalNodes>
          <leafValues>0.191521794 -0.097788997</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.0116546648</internalNodes>
          <leafValues>0.244936213 -0.0575261489</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 -0.0161283053</internalNodes>
          <leafValues>0.0912247151 -0.159357548</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 -0.0189658701</internalNodes>
          <leafValues>-0.200114459 0.0673662722</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.00370464707</internalNodes>
          <leafValues>-0.0621800348 0.22562772</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 0.0159516223</internalNodes>
          <leafValues>-0.0626486614 0.213280886</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.20114094</internalNodes>
          <leafValues>-0.550641298 0.0238354951</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.0752491206</internalNodes>
          <leafValues>0.0353372581 -0.346470565</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 -0.0336075947</internalNodes>
          <leafValues>-0.486507475 0.0255372152</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.0150248073</internalNodes>
          <leafValues>0.0546191558 -0.215983555</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.0806984454</internalNodes>
          <leafValues>-0.0792849511 0.156480059</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.00223293109</internalNodes>
          <leafValues>-0.0701249838 0.183809459</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 -0.00142910425</internalNodes>
          <leafValues>0.156789884 -0.067644313</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.0232792012</internalNodes>
          <leafValues>0.0685170889 -0.15182808</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.00072647701</internalNodes>
          <leafValues>0.235668078 -0.0444043688</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 0.00207969733</internalNodes>
          <leafValues>-0.0837418213 0.129384995</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -0.0121796709</internalNodes>
          <leafValues>0.188438579 -0.0745153949</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.00282107014</internalNodes>
          <leafValues>-0.0853422135 0.16131711</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.0989299417</internalNodes>
          <leafValues>-0.242800444 0.0468258336</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.00347940903</internalNodes>
          <leafValues>0.0843302831 -0.129790828</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.131788671</internalNodes>
          <leafValues>0.0397531763 -0.335606456</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.000970743597</internalNodes>
          <leafValues>0.146337673 -0.0706421807</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.074862957</internalNodes>
          <leafValues>-0.198355183 0.0724870488</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0701936185</internalNodes>
          <leafValues>0.0873863474 -0.142340764</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.000297176332</internalNodes>
          <leafValues>-0.0671267286 0.171159968</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 0.0383283719</internalNodes>
          <leafValues>0.0337710716 -0.361910611</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.00347572658</internalNodes>
          <leafValues>-0.150350079 0.0745830014</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 0.00647354592</internalNodes>
          <leafValues>0.036178451 -0.288757443</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 0.00242998498</internalNodes>
          <leafValues>-0.0587015525 0.181980595</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 -0.000545979245</internalNodes>
          <leafValues>0.135309801 -0.0761257038</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.102593929</internalNodes>
          <leafValues>-0.107894972 0.091109328</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0.00977793522</internalNodes>
          <leafValues>0.0270766355 -0.408421129</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.0191200506</internalNodes>
          <leafValues>0.0124642681 -0.77811712</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 -0.00298253004</internalNodes>
          <leafValues>0.102008902 -0.100379996</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 -0.00328800594</internalNodes>
          <leafValues>0.11584495 -0.101914518</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.00328998943</internalNodes>
          <leafValues>0.120318957 -0.112532131</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 0.0435952768</internalNodes>
          <leafValues>-0.0297177415 0.365413636</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.0599230826</internalNodes>
          <leafValues>0.0174720846 -0.668783128</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.334595442</internalNodes>
          <leafValues>-0.334034473 0.0288836285</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.00827157404</internalNodes>
          <leafValues>0.130907848 -0.0855827704</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.0660036951</internalNodes>
          <leafValues>-0.311885685 0.0331506506</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 -0.0162948295</internalNodes>
          <leafValues>0.244493127 -0.046212364</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 0.00109413872</internalNodes>
          <leafValues>-0.0763712972 0.13692838</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 0.0203424823</internalNodes>
          <leafValues>-0.0426153503 0.250091493</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.00407363102</internalNodes>
          <leafValues>0.0317583755 -0.368086457</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 0.00280472473</internalNodes>
          <leafValues>-0.10543903 0.0997024029</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 0.0967800096</internalNodes>
          <leafValues>0.0253612548 -0.410057843</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.0459022075</internalNodes>
          <leafValues>-0.821359158 0.0108668413</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 0.000803367526</internalNodes>
          <leafValues>-0.0978498384 0.0997781754</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.00195266725</internalNodes>
          <leafValues>-0.130656779 0.0710934699</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.0438870713</internalNodes>
          <leafValues>-0.276098907 0.0347145088</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 0.0272918567</internalNodes>
          <leafValues>-0.0204037204 0.46859917</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.0107668564</internalNodes>
          <leafValues>0.0148310494 -0.756651402</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 -0.0133615211</internalNodes>
          <leafValues>0.119524434 -0.0848852471</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 -0.0303213969</internalNodes>
          <leafValues>-0.588888943 0.0168626644</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 0.0189833157</internalNodes>
          <leafValues>0.0136289261 -0.568992794</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.113604382</internalNodes>
          <leafValues>-0.0150484648 0.682107925</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.00118295732</internalNodes>
          <leafValues>0.0487776697 -0.190154657</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 -0.00714459084</internalNodes>
          <leafValues>0.209976301 -0.0449087657</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.66531265</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1137 -0.861442566</internalNodes>
          <leafValues>0.366156876 -0.406407297</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.00237981952</internalNodes>
          <leafValues>0.190600321 -0.292005807</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.0243822932</internalNodes>
          <leafValues>0.201387241 -0.187495127</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.00349729788</internalNodes>
          <leafValues>-0.22000958 0.155718222</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.00487253629</internalNodes>
          <leafValues>0.163617432 -0.182338938</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.00627978891</internalNodes>
          <leafValues>0.140235022 -0.18090342</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.0930231139</internalNodes>
          <leafValues>-0.319225132 0.0732902735</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.010653764</internalNodes>
          <leafValues>0.266252249 -0.0752503797</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.00327224331</internalNodes>
          <leafValues>-0.099191919 0.221316218</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.00777414721</internalNodes>
          <leafValues>0.196184829 -0.0913959295</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 0.00141998171</internalNodes>
          <leafValues>-0.0861953124 0.261769444</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 0.000968222041</internalNodes>
          <leafValues>-0.256586283 0.0735430345</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.00572641008</internalNodes>
          <leafValues>0.0436405763 -0.398477465</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 0.00267136097</internalNodes>
          <leafValues>-0.113033704 0.161399052</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.00117220846</internalNodes>
          <leafValues>0.207199946 -0.0893019587</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 -0.379127502</internalNodes>
          <leafValues>-0.551189303 0.0315391719</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.0193405077</internalNodes>
          <leafValues>0.317358792 -0.0533377267</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.00102380174</internalNodes>
          <leafValues>0.135707006 -0.110653967</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.00472779293</internalNodes>
          <leafValues>0.158225074 -0.112066999</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.257116705</internalNodes>
          <leafValues>-0.320792556 0.0482627675</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.279061913</internalNodes>
          <leafValues>0.568077803 -0.0282801297</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.00174997491</internalNodes>
          <leafValues>0.0769435093 -0.183863118</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.00106184673</internalNodes>
          <leafValues>-0.0890416801 0.161015332</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.0191878174</internalNodes>
          <leafValues>0.189674273 -0.0745940804</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 0.0253030304</internalNodes>
          <leafValues>0.0376252905 -0.362760305</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.0842256993</internalNodes>
          <leafValues>0.0613994077 -0.227127627</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.0186887141</internalNodes>
          <leafValues>0.301584661 -0.0456947833</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 -0.0374327712</internalNodes>
          <leafValues>0.105432183 -0.131309256</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 0.00633040722</internalNodes>
          <leafValues>0.0535005592 -0.323090762</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 0.0376192108</internalNodes>
          <leafValues>-0.0401519462 0.376948357</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.00515799271</internalNodes>
          <leafValues>0.0623944551 -0.246861205</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.0618160814</internalNodes>
          <leafValues>0.0577343069 -0.236415967</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 0.00275804847</internalNodes>
          <leafValues>-0.0937021822 0.144728735</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0263886917</internalNodes>
          <leafValues>-0.242318153 0.0556437783</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.00396816898</internalNodes>
          <leafValues>-0.104580551 0.124323785</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0999624953</internalNodes>
          <leafValues>0.048284132 -0.283120573</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 -0.0255171955</internalNodes>
          <leafValues>0.168049425 -0.0825732052</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.419554949</internalNodes>
          <leafValues>-0.470681012 0.029612137</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.0233915523</internalNodes>
          <leafValues>-0.778301179 0.0131869679</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 0.000729976338</internalNodes>
          <leafValues>-0.074145861 0.165067598</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.0152453315</internalNodes>
          <leafValues>-0.583485901 0.0199067872</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.0155945923</internalNodes>
          <leafValues>0.0651468635 -0.16437988</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 0.0638143122</internalNodes>
          <leafValues>-0.0242660958 0.470580965</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.0168286227</internalNodes>
          <leafValues>-0.0452745073 0.232117563</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.0632172599</internalNodes>
          <leafValues>-0.559993625 0.0210900586</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 0.0239473134</internalNodes>
          <leafValues>-0.0600056015 0.186856315</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 0.0256804489</internalNodes>
          <leafValues>0.0398736298 -0.278119206</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.00665098196</internalNodes>
          <leafValues>0.183243513 -0.0584017076</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 -0.00933682732</internalNodes>
          <leafValues>0.101778932 -0.112323344</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 -0.0337624177</internalNodes>
          <leafValues>0.255896926 -0.0456836633</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.128815472</internalNodes>
          <leafValues>0.0274771024 -0.433471829</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.0162127018</internalNodes>
          <leafValues>-0.205846965 0.0522191301</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 0.0077160513</internalNodes>
          <leafValues>0.0257146396 -0.395707488</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 -0.46518302</internalNodes>
          <leafValues>0.423327059 -0.0244376194</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.287871599</internalNodes>
          <leafValues>0.168935463 -0.0589631014</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -0.861442566</internalNodes>
          <leafValues>-0.129938856 0.0896252915</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 0.0178871062</internalNodes>
          <leafValues>-0.0500948057 0.220586881</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 0.00643598568</internalNodes>
          <leafValues>-0.332344145 0.034526635</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 0.0746863037</internalNodes>
          <leafValues>-0.0195545331 0.568736076</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 0.0211420096</internalNodes>
          <leafValues>0.0322294459 -0.398017913</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0196942426</internalNodes>
          <leafValues>0.303426683 -0.032178022</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.0081316866</internalNodes>
          <leafValues>0.0359768346 -0.30014047</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 -0.00745153241</internalNodes>
          <leafValues>0.129173085 -0.0803682506</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.330875874</internalNodes>
          <leafValues>0.0132582216 -0.740974903</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.16261071</internalNodes>
          <leafValues>-0.458426476 0.0195475109</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 0.0877693966</internalNodes>
          <leafValues>0.0119703393 -0.747891665</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 0.0235160142</internalNodes>
          <leafValues>-0.031802386 0.371346146</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 0.0228599161</internalNodes>
          <leafValues>-0.0240423288 0.409680039</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.00578999985</internalNodes>
          <leafValues>-0.555103123 0.018297771</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 0.0155160204</internalNodes>
          <leafValues>0.0452004708 -0.203250378</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.0381754003</internalNodes>
          <leafValues>0.0172326826 -0.527408242</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.0406903401</internalNodes>
          <leafValues>0.030947851 -0.293077201</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 0.11812336</internalNodes>
          <leafValues>0.0272801798 -0.335983187</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 0.00142821623</internalNodes>
          <leafValues>-0.0713450834 0.145386457</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.00813278742</internalNodes>
          <leafValues>-0.417336255 0.0228790827</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -0.00370513392</internalNodes>
          <leafValues>0.159997687 -0.0615612864</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.00268249004</internalNodes>
          <leafValues>-0.223921344 0.0438880734</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 0.0322399139</internalNodes>
          <leafValues>-0.0251557622 0.387902796</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.00271845376</internalNodes>
          <leafValues>0.0907293856 -0.108587712</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 0.0240655988</internalNodes>
          <leafValues>0.038266357 -0.254638404</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.66600502</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1217 -0.770006835</internalNodes>
          <leafValues>0.233632296 -0.452653259</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 -0.00319822459</internalNodes>
          <leafValues>0.165381998 -0.357229948</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 -0.137772441</internalNodes>
          <leafValues>0.328264326 -0.194734797</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 0.0108301742</internalNodes>
          <leafValues>0.101141512 -0.397601128</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.17194286</internalNodes>
          <leafValues>0.188160375 -0.167258501</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 -0.00336638675</internalNodes>
          <leafValues>0.130589724 -0.223173469</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.0240895413</internalNodes>
          <leafValues>0.169699624 -0.168399766</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 -0.076407969</internalNodes>
          <leafValues>-0.293033421 0.0686645806</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 0.0672939941</internalNodes>
          <leafValues>0.0397444367 -0.511882961</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.0199834518</internalNodes>
          <leafValues>0.169310704 -0.122628257</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.006698085</internalNodes>
          <leafValues>-0.0538345985 0.355958909</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 -0.00892407261</internalNodes>
          <leafValues>0.10652177 -0.22248067</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 0.0867996365</internalNodes>
          <leafValues>0.0442611799 -0.419405878</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.00664157094</internalNodes>
          <leafValues>0.251166314 -0.0720328689</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 -0.0316786617</internalNodes>
          <leafValues>0.175529823 -0.107753441</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 0.00361924199</internalNodes>
          <leafValues>-0.208787233 0.0864636898</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 -0.0408786088</internalNodes>
          <leafValues>-0.0699165314 0.281098217</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.00478602108</internalNodes>
          <leafValues>0.135878384 -0.151591852</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.0232435856</internalNodes>
          <leafValues>0.284952909 -0.0664979145</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 -0.0136631662</internalNodes>
          <leafValues>-0.347525597 0.046749644</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.163905352</internalNodes>
          <leafValues>-0.502788126 0.0300128143</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 0.00303141889</internalNodes>
          <leafValues>-0.166270405 0.0895268321</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 -0.0614094548</internalNodes>
          <leafValues>0.515282333 -0.0305267721</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.00448235823</internalNodes>
          <leafValues>0.125198409 -0.118589632</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -0.0709066391</internalNodes>
          <leafValues>-0.371455193 0.0425045229</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.03797324</internalNodes>
          <leafValues>-0.0332731754 0.528500497</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 0.0146346483</internalNodes>
          <leafValues>-0.0694125667 0.205869809</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 -0.00134886405</internalNodes>
          <leafValues>0.191605404 -0.079545401</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 0.00196040585</internalNodes>
          <leafValues>-0.0911696106 0.160570502</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 0.0267630033</internalNodes>
          <leafValues>-0.0319383964 0.391153544</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.0174859166</internalNodes>
          <leafValues>0.102638267 -0.130080134</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.104006812</internalNodes>
          <leafValues>-0.0276893675 0.553600848</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.134734333</internalNodes>
          <leafValues>0.090691261 -0.158412308</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 0.027012324</internalNodes>
          <leafValues>-0.0530485883 0.256211102</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 0.0218909644</internalNodes>
          <leafValues>0.0945361927 -0.14839685</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 0.00224983599</internalNodes>
          <leafValues>-0.109512024 0.119870208</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 0.00395765807</internalNodes>
          <leafValues>-0.157508314 0.0919388235</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.0135251414</internalNodes>
          <leafValues>-0.39966628 0.0322185457</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.770006835</internalNodes>
          <leafValues>-0.103113838 0.123570874</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.00169430068</internalNodes>
          <leafValues>0.0869250819 -0.182855964</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 0.00722517399</internalNodes>
          <leafValues>0.0297243409 -0.489614159</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.00549316872</internalNodes>
          <leafValues>-0.446579278 0.0307223517</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 -0.0149838263</internalNodes>
          <leafValues>-0.738384843 0.0161825269</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 -0.29844588</internalNodes>
          <leafValues>-0.69620496 0.0147832409</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 -0.054634247</internalNodes>
          <leafValues>0.390927613 -0.0371961072</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 -0.00165096903</internalNodes>
          <leafValues>0.150124237 -0.100514956</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 0.00103356224</internalNodes>
          <leafValues>-0.0922054201 0.155977681</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 -0.00813788176</internalNodes>
          <leafValues>-0.327587932 0.0398877859</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 -0.0856881738</internalNodes>
          <leafValues>-0.795567155 0.0153600406</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 0.039629478</internalNodes>
          <leafValues>0.0534947626 -0.221332356</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -0.0194839966</internalNodes>
          <leafValues>-0.314645529 0.0415489674</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 -0.00165075646</internalNodes>
          <leafValues>0.182301268 -0.0724286512</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 0.00445975643</internalNodes>
          <leafValues>-0.0750991926 0.206034869</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 -0.00373114669</internalNodes>
          <leafValues>-0.768649459 0.0167458542</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 0.0363728851</internalNodes>
          <leafValues>-0.0293171238 0.444060534</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 0.000649269787</internalNodes>
          <leafValues>-0.0980380774 0.11869663</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 0.0232393406</internalNodes>
          <leafValues>0.030889893 -0.36788708</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.149157152</internalNodes>
          <leafValues>0.327419937 -0.0371931717</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 -0.152934745</internalNodes>
          <leafValues>-0.274837315 0.0449156538</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.0545890629</internalNodes>
          <leafValues>-0.405163884 0.0276136268</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 0.0988041833</internalNodes>
          <leafValues>-0.0203227662 0.566506684</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 -0.0255071521</internalNodes>
          <leafValues>0.144020557 -0.0792014301</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 0.0228999145</internalNodes>
          <leafValues>-0.0538076647 0.212000459</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 0.000708040316</internalNodes>
          <leafValues>-0.0869131237 0.131924361</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.000736286689</internalNodes>
          <leafValues>-0.0846971422 0.126685351</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 0.0191924497</internalNodes>
          <leafValues>0.0300637111 -0.373832375</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 -0.0243219044</internalNodes>
          <leafValues>-0.367807001 0.0288395938</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 0.0499463417</internalNodes>
          <leafValues>-0.0272121336 0.390266418</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.239287466</internalNodes>
          <leafValues>0.18864204 -0.0550478734</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 -0.0843591839</internalNodes>
          <leafValues>-0.210324213 0.0594189167</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 -0.0191304088</internalNodes>
          <leafValues>-0.458650023 0.0231783837</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.0181135628</internalNodes>
          <leafValues>0.144566268 -0.0881817415</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 0.108275965</internalNodes>
          <leafValues>0.0441134721 -0.275274903</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.398912549</internalNodes>
          <leafValues>0.256100088 -0.0442133062</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 -0.000537091051</internalNodes>
          <leafValues>-0.0877007917 0.125528589</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 0.101703279</internalNodes>
          <leafValues>-0.0259245783 0.416680217</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 0.0249117874</internalNodes>
          <leafValues>-0.0825335011 0.157377526</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 -0.0300352834</internalNodes>
          <leafValues>-0.39473623 0.0255973376</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.00752013363</internalNodes>
          <leafValues>0.126993313 -0.0811225399</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 0.00317272707</internalNodes>
          <leafValues>-0.0562681481 0.180465356</leafValues></_>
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
    <_><rects><_>1 4 15 8 -1.0</_><_>1 4 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 10 -1.0</_><_>15 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 3 -1.0</_><_>0 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 9 1 -1.0</_><_>7 10 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 4 2 -1.0</_><_>11 0 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 8 -1.0</_><_>2 1 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 15 6 1 -1.0</_><_>0 15 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 1 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>6 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 5 2 -1.0</_><_>11 12 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 2 -1.0</_><_>0 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 11 2 -1.0</_><_>1 1 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 3 2 -1.0</_><_>8 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 6 -1.0</_><_>2 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 2 -1.0</_><_>13 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 9 3 7 -1.0</_><_>13 9 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 9 2 -1.0</_><_>2 14 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 8 3 -1.0</_><_>3 14 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 15 3 1 -1.0</_><_>2 15 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 3 -1.0</_><_>2 7 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 4 -1.0</_><_>12 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 8 -1.0</_><_>12 2 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 6 -1.0</_><_>3 2 1 3 2.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 10 2 -1.0</_><_>3 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 7 -1.0</_><_>12 7 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 3 -1.0</_><_>4 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 14 6 -1.0</_><_>0 5 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 4 -1.0</_><_>2 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 8 -1.0</_><_>4 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 9 -1.0</_><_>4 3 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 3 3 -1.0</_><_>10 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 6 -1.0</_><_>9 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 12 -1.0</_><_>0 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 3 -1.0</_><_>8 10 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 3 -1.0</_><_>1 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 6 -1.0</_><_>7 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 1 -1.0</_><_>0 12 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 7 6 -1.0</_><_>1 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 2 1 -1.0</_><_>13 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 4 16 -1.0</_><_>5 0 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 4 6 -1.0</_><_>10 0 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 3 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 1 6 -1.0</_><_>7 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 6 -1.0</_><_>0 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 2 -1.0</_><_>4 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 12 2 -1.0</_><_>3 13 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 5 -1.0</_><_>0 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 6 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 8 -1.0</_><_>12 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 2 -1.0</_><_>10 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 10 -1.0</_><_>3 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 15 -1.0</_><_>3 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 4 -1.0</_><_>0 7 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 6 -1.0</_><_>3 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 6 -1.0</_><_>3 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 7 8 -1.0</_><_>1 7 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 2 -1.0</_><_>3 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 2 -1.0</_><_>4 6 2 1 2.0</_><_>6 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 6 13 -1.0</_><_>3 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 12 -1.0</_><_>11 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 10 -1.0</_><_>3 0 5 5 2.0</_><_>8 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 4 8 -1.0</_><_>11 3 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>0 4 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 12 12 -1.0</_><_>3 4 12 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 4 -1.0</_><_>2 0 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 7 3 -1.0</_><_>1 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 6 -1.0</_><_>0 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 5 -1.0</_><_>7 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 3 -1.0</_><_>5 6 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 2 4 -1.0</_><_>0 12 1 2 2.0</_><_>1 14 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 9 -1.0</_><_>11 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 3 -1.0</_><_>8 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 9 2 -1.0</_><_>9 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 4 -1.0</_><_>2 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 1 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 10 6 -1.0</_><_>2 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 4 -1.0</_><_>1 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 2 -1.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 2 -1.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 9 -1.0</_><_>14 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 12 2 -1.0</_><_>4 13 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 8 -1.0</_><_>0 4 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 3 -1.0</_><_>3 10 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 5 3 -1.0</_><_>1 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 12 5 3 -1.0</_><_>10 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 2 -1.0</_><_>12 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 9 -1.0</_><_>2 0 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 2 -1.0</_><_>9 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 6 8 -1.0</_><_>11 7 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 6 -1.0</_><_>3 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 2 -1.0</_><_>8 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 5 -1.0</_><_>9 4 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 8 8 -1.0</_><_>3 4 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 8 -1.0</_><_>3 8 6 4 2.0</_><_>9 12 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 3 -1.0</_><_>0 7 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 3 -1.0</_><_>7 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 4 -1.0</_><_>0 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 4 -1.0</_><_>7 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 6 -1.0</_><_>4 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 6 9 -1.0</_><_>10 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 6 -1.0</_><_>12 2 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 3 -1.0</_><_>9 2 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 6 -1.0</_><_>4 0 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 2 -1.0</_><_>2 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 12 12 -1.0</_><_>5 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 2 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 15 2 -1.0</_><_>6 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 10 -1.0</_><_>2 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 2 4 -1.0</_><_>10 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 5 -1.0</_><_>1 6 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>1 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>1 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 6 -1.0</_><_>3 5 6 3 2.0</_><_>9 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>11 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 3 -1.0</_><_>7 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 8 -1.0</_><_>4 8 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 4 4 -1.0</_><_>6 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 3 3 -1.0</_><_>14 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 14 -1.0</_><_>12 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 6 -1.0</_><_>2 7 6 3 2.0</_><_>8 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 2 -1.0</_><_>6 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 7 15 -1.0</_><_>9 5 7 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 12 -1.0</_><_>2 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 3 -1.0</_><_>6 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 6 -1.0</_><_>6 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 5 -1.0</_><_>10 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 14 -1.0</_><_>12 0 2 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 10 -1.0</_><_>9 3 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 3 -1.0</_><_>3 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 11 8 -1.0</_><_>1 5 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>4 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 3 4 -1.0</_><_>6 10 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 8 2 -1.0</_><_>7 12 4 1 2.0</_><_>11 13 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 1 -1.0</_><_>0 9 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 3 -1.0</_><_>5 2 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 12 6 -1.0</_><_>0 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 14 6 -1.0</_><_>0 8 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 3 -1.0</_><_>8 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 9 3 -1.0</_><_>7 13 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 10 2 -1.0</_><_>1 14 5 1 2.0</_><_>6 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 3 13 -1.0</_><_>14 3 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 8 -1.0</_><_>0 6 6 4 2.0</_><_>6 10 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 15 10 1 -1.0</_><_>1 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 15 10 1 -1.0</_><_>4 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 2 -1.0</_><_>5 7 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 8 -1.0</_><_>9 1 1 4 2.0</_><_>10 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 6 -1.0</_><_>4 5 12 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 15 -1.0</_><_>2 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 2 -1.0</_><_>14 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 6 -1.0</_><_>7 5 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 3 1 -1.0</_><_>3 13 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 6 -1.0</_><_>3 9 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 5 8 -1.0</_><_>5 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 2 -1.0</_><_>1 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 13 10 -1.0</_><_>3 1 13 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 4 -1.0</_><_>13 5 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 3 -1.0</_><_>13 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 3 2.0</_><_>8 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 2 -1.0</_><_>12 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 3 3 -1.0</_><_>6 3 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>2 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 9 -1.0</_><_>10 4 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 10 6 -1.0</_><_>4 9 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 1 4 -1.0</_><_>7 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 5 10 -1.0</_><_>5 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 1 2 -1.0</_><_>3 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 3 -1.0</_><_>10 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 2 -1.0</_><_>5 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 7 -1.0</_><_>12 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 3 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 5 -1.0</_><_>9 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 14 2 -1.0</_><_>1 13 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 6 -1.0</_><_>13 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>12 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 3 -1.0</_><_>6 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 6 -1.0</_><_>6 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 3 -1.0</_><_>0 9 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 2 -1.0</_><_>10 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 8 -1.0</_><_>4 1 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 9 -1.0</_><_>1 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>11 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 1 6 -1.0</_><_>7 10 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 4 1 -1.0</_><_>8 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>7 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 3 -1.0</_><_>5 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 9 -1.0</_><_>15 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 4 -1.0</_><_>7 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 13 6 -1.0</_><_>2 10 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 6 -1.0</_><_>1 7 7 3 2.0</_><_>8 10 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 12 -1.0</_><_>0 4 8 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 10 8 -1.0</_><_>6 8 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 8 -1.0</_><_>4 6 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 3 -1.0</_><_>7 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 3 -1.0</_><_>7 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 4 -1.0</_><_>10 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 3 -1.0</_><_>5 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 14 -1.0</_><_>3 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 4 -1.0</_><_>14 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 12 -1.0</_><_>14 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 9 -1.0</_><_>11 5 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 11 -1.0</_><_>2 0 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 2 -1.0</_><_>4 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 4 -1.0</_><_>1 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 5 -1.0</_><_>6 1 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 3 -1.0</_><_>3 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 14 2 2 -1.0</_><_>6 14 1 1 2.0</_><_>7 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>6 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 1 8 -1.0</_><_>7 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 6 1 -1.0</_><_>9 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>7 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 1 2 -1.0</_><_>6 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 1 -1.0</_><_>7 4 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 9 -1.0</_><_>15 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 11 2 -1.0</_><_>2 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 4 -1.0</_><_>3 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 6 4 -1.0</_><_>1 10 3 2 2.0</_><_>4 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>12 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 13 -1.0</_><_>11 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 12 -1.0</_><_>7 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 9 2 -1.0</_><_>10 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 4 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 11 -1.0</_><_>0 4 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 8 -1.0</_><_>6 7 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 8 -1.0</_><_>1 1 1 4 2.0</_><_>2 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 8 -1.0</_><_>12 1 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 4 -1.0</_><_>11 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 1 -1.0</_><_>9 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 1 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 1 -1.0</_><_>6 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 6 -1.0</_><_>5 7 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 12 -1.0</_><_>3 4 9 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 4 5 -1.0</_><_>1 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 6 12 -1.0</_><_>6 1 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 4 -1.0</_><_>7 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 12 -1.0</_><_>1 8 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 6 2 -1.0</_><_>1 13 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 2 6 -1.0</_><_>10 12 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 11 3 -1.0</_><_>4 14 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 9 4 -1.0</_><_>4 9 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 2 -1.0</_><_>12 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 16 -1.0</_><_>2 0 14 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 10 -1.0</_><_>2 4 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 14 -1.0</_><_>2 0 6 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 10 -1.0</_><_>11 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 15 4 -1.0</_><_>5 11 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 3 -1.0</_><_>7 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>8 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 12 -1.0</_><_>9 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 7 4 -1.0</_><_>6 3 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 10 -1.0</_><_>2 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 3 -1.0</_><_>13 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 6 -1.0</_><_>12 2 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 8 6 -1.0</_><_>6 0 4 3 2.0</_><_>10 3 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 1 -1.0</_><_>7 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 3 -1.0</_><_>1 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 9 -1.0</_><_>4 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 1 -1.0</_><_>14 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 8 16 -1.0</_><_>5 0 8 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 10 2 3 -1.0</_><_>13 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 2 -1.0</_><_>0 2 3 1 2.0</_><_>3 3 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 14 -1.0</_><_>3 2 1 7 2.0</_><_>4 9 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 13 4 2 -1.0</_><_>10 13 2 1 2.0</_><_>12 14 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 9 4 -1.0</_><_>4 10 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 4 6 -1.0</_><_>6 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 8 10 -1.0</_><_>2 4 4 5 2.0</_><_>6 9 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 1 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 11 -1.0</_><_>8 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 15 4 -1.0</_><_>1 12 15 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 13 -1.0</_><_>4 0 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 14 1 2 -1.0</_><_>5 14 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 5 -1.0</_><_>1 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 6 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 5 2 -1.0</_><_>7 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 5 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 3 -1.0</_><_>11 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 14 8 -1.0</_><_>0 2 7 4 2.0</_><_>7 6 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 2 -1.0</_><_>5 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 1 2 -1.0</_><_>10 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 8 -1.0</_><_>5 5 4 4 2.0</_><_>9 9 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 4 4 -1.0</_><_>5 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 3 -1.0</_><_>5 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 3 -1.0</_><_>4 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 6 -1.0</_><_>7 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 3 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 3 -1.0</_><_>4 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 12 12 -1.0</_><_>1 3 6 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 6 -1.0</_><_>2 8 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 13 -1.0</_><_>1 0 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 10 4 -1.0</_><_>2 10 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 13 16 -1.0</_><_>1 0 13 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 2 -1.0</_><_>15 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 1 -1.0</_><_>9 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 3 -1.0</_><_>1 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 6 -1.0</_><_>11 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 2 -1.0</_><_>2 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 6 -1.0</_><_>2 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 2 -1.0</_><_>2 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 3 -1.0</_><_>1 11 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 4 -1.0</_><_>9 10 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 8 -1.0</_><_>3 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>7 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 6 -1.0</_><_>2 6 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 2 -1.0</_><_>5 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 4 -1.0</_><_>12 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 12 -1.0</_><_>14 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 3 -1.0</_><_>1 11 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 6 -1.0</_><_>14 2 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 3 -1.0</_><_>5 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 8 -1.0</_><_>11 1 2 4 2.0</_><_>13 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 6 -1.0</_><_>8 2 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 10 2 -1.0</_><_>1 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 9 -1.0</_><_>2 5 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 1 -1.0</_><_>6 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 8 3 -1.0</_><_>5 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 3 11 -1.0</_><_>4 4 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 10 6 -1.0</_><_>6 6 5 3 2.0</_><_>11 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 2 -1.0</_><_>15 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 6 9 -1.0</_><_>8 4 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 2 -1.0</_><_>14 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 8 6 -1.0</_><_>3 2 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 10 2 -1.0</_><_>3 14 5 1 2.0</_><_>8 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 9 -1.0</_><_>15 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 6 -1.0</_><_>5 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 4 6 -1.0</_><_>8 5 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 9 -1.0</_><_>0 8 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 15 -1.0</_><_>1 6 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 2 -1.0</_><_>3 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 5 -1.0</_><_>13 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 4 -1.0</_><_>4 4 1 2 2.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 10 -1.0</_><_>9 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 4 3 -1.0</_><_>9 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 6 -1.0</_><_>13 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 4 -1.0</_><_>6 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 9 6 -1.0</_><_>8 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 6 -1.0</_><_>3 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 9 -1.0</_><_>11 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 3 -1.0</_><_>7 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 12 8 -1.0</_><_>4 2 6 4 2.0</_><_>10 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 9 -1.0</_><_>0 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 1 -1.0</_><_>7 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 4 -1.0</_><_>1 1 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 10 -1.0</_><_>3 4 10 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 1 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 3 -1.0</_><_>4 10 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>2 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 15 -1.0</_><_>3 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 8 -1.0</_><_>0 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 9 -1.0</_><_>1 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 13 4 2 -1.0</_><_>12 13 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 12 -1.0</_><_>1 2 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 8 -1.0</_><_>2 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 4 12 -1.0</_><_>3 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 9 8 -1.0</_><_>7 8 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 4 -1.0</_><_>7 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 6 -1.0</_><_>5 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 3 -1.0</_><_>5 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 6 -1.0</_><_>2 4 2 3 2.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 8 4 -1.0</_><_>6 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 12 -1.0</_><_>2 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 4 1 3 2.0</_><_>13 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 15 3 -1.0</_><_>1 1 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 3 2.0</_><_>8 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 6 -1.0</_><_>9 10 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 12 -1.0</_><_>11 4 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 1 -1.0</_><_>5 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 9 -1.0</_><_>3 2 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 1 -1.0</_><_>5 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 2 -1.0</_><_>14 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 11 -1.0</_><_>12 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>7 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 8 -1.0</_><_>1 1 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 3 -1.0</_><_>3 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 6 -1.0</_><_>5 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 2 -1.0</_><_>12 6 2 1 2.0</_><_>14 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 8 -1.0</_><_>4 6 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 13 12 -1.0</_><_>3 2 13 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 15 -1.0</_><_>1 6 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 12 -1.0</_><_>7 5 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 5 3 -1.0</_><_>11 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 11 6 -1.0</_><_>1 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 12 -1.0</_><_>7 7 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 1 -1.0</_><_>7 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 8 -1.0</_><_>2 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>13 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>13 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 10 8 -1.0</_><_>1 5 5 4 2.0</_><_>6 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 6 1 -1.0</_><_>9 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 6 -1.0</_><_>13 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 4 -1.0</_><_>3 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 7 3 -1.0</_><_>6 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>8 7 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 15 -1.0</_><_>11 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 3 -1.0</_><_>5 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 6 2 -1.0</_><_>1 9 3 1 2.0</_><_>4 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 1 3 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 12 -1.0</_><_>2 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 2 -1.0</_><_>10 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 7 3 -1.0</_><_>3 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>2 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 13 -1.0</_><_>1 2 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 14 2 -1.0</_><_>0 12 7 1 2.0</_><_>7 13 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 1 -1.0</_><_>5 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 6 6 -1.0</_><_>4 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 7 -1.0</_><_>4 4 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 2 -1.0</_><_>5 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 5 -1.0</_><_>7 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 3 -1.0</_><_>10 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 5 -1.0</_><_>10 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 7 -1.0</_><_>11 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 8 -1.0</_><_>3 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 2 3 -1.0</_><_>6 11 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 8 -1.0</_><_>5 5 5 4 2.0</_><_>10 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 6 -1.0</_><_>7 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 7 8 -1.0</_><_>9 4 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 8 -1.0</_><_>5 6 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 5 6 -1.0</_><_>6 12 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 6 -1.0</_><_>2 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 0 1 6 2.0</_><_>1 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 4 1 -1.0</_><_>2 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 9 -1.0</_><_>13 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 1 4 -1.0</_><_>13 1 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 2 -1.0</_><_>0 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 3 -1.0</_><_>15 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 3 -1.0</_><_>10 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 4 2 -1.0</_><_>4 14 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 5 -1.0</_><_>1 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 6 -1.0</_><_>7 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 3 -1.0</_><_>3 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 1 -1.0</_><_>4 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 16 2 -1.0</_><_>0 11 8 1 2.0</_><_>8 12 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 12 -1.0</_><_>13 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 7 3 -1.0</_><_>6 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 1 9 -1.0</_><_>2 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>0 6 15 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 12 -1.0</_><_>7 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 12 -1.0</_><_>2 4 2 6 2.0</_><_>4 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 1 -1.0</_><_>6 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 7 -1.0</_><_>5 7 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 5 4 -1.0</_><_>5 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 1 2 -1.0</_><_>6 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 5 6 -1.0</_><_>6 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 4 -1.0</_><_>3 9 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 4 -1.0</_><_>2 12 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>9 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 8 -1.0</_><_>5 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 8 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 15 -1.0</_><_>11 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 2 -1.0</_><_>11 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>4 3 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 6 4 -1.0</_><_>7 11 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>2 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 3 4 -1.0</_><_>0 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 12 -1.0</_><_>13 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 3 -1.0</_><_>0 3 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 15 4 1 -1.0</_><_>12 15 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 1 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 4 -1.0</_><_>10 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 1 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 8 2 -1.0</_><_>1 8 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 10 6 -1.0</_><_>2 9 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 4 -1.0</_><_>8 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 8 -1.0</_><_>2 7 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 7 3 -1.0</_><_>2 13 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 10 -1.0</_><_>10 1 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 6 -1.0</_><_>2 6 5 3 2.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 3 -1.0</_><_>14 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 9 10 -1.0</_><_>9 2 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 1 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 6 -1.0</_><_>5 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 11 3 -1.0</_><_>3 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 13 6 -1.0</_><_>3 10 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 8 8 -1.0</_><_>6 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>9 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 12 5 -1.0</_><_>3 11 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 9 12 -1.0</_><_>0 7 9 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 7 8 -1.0</_><_>9 5 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 3 -1.0</_><_>12 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 3 -1.0</_><_>12 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 14 -1.0</_><_>1 2 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 10 -1.0</_><_>1 3 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 2 -1.0</_><_>9 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 12 -1.0</_><_>11 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 4 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 6 -1.0</_><_>3 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 12 3 4 -1.0</_><_>10 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 3 -1.0</_><_>12 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 2 -1.0</_><_>4 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 9 -1.0</_><_>12 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 2 -1.0</_><_>13 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 12 -1.0</_><_>2 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 10 -1.0</_><_>13 0 1 5 2.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 1 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 2 -1.0</_><_>10 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 12 -1.0</_><_>7 8 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 9 6 -1.0</_><_>6 8 9 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 4 -1.0</_><_>5 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 16 -1.0</_><_>0 0 1 16 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>4 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 14 3 -1.0</_><_>2 14 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 4 -1.0</_><_>3 8 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 13 2 -1.0</_><_>0 14 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 6 -1.0</_><_>13 5 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 14 -1.0</_><_>12 2 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 11 9 -1.0</_><_>3 4 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 3 -1.0</_><_>4 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 10 -1.0</_><_>2 6 10 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 3 -1.0</_><_>0 9 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 12 6 -1.0</_><_>3 10 12 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 4 -1.0</_><_>3 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 3 9 -1.0</_><_>9 0 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 3 -1.0</_><_>11 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 5 2.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 5 -1.0</_><_>6 1 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 12 -1.0</_><_>11 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 5 2 -1.0</_><_>7 10 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 9 -1.0</_><_>7 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 10 4 -1.0</_><_>0 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 9 3 6 -1.0</_><_>14 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 15 -1.0</_><_>4 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 8 -1.0</_><_>5 5 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 4 -1.0</_><_>6 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 8 -1.0</_><_>0 6 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 6 -1.0</_><_>14 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 13 6 -1.0</_><_>1 8 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 4 -1.0</_><_>5 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 3 2 -1.0</_><_>6 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 10 6 -1.0</_><_>1 7 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 2 2 -1.0</_><_>4 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 1 2.0</_><_>5 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 2 4 -1.0</_><_>4 10 1 2 2.0</_><_>5 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 8 -1.0</_><_>3 3 6 4 2.0</_><_>9 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 4 -1.0</_><_>3 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 3 3 -1.0</_><_>7 13 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 9 -1.0</_><_>12 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 2 -1.0</_><_>5 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 4 -1.0</_><_>3 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>12 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 3 4 -1.0</_><_>10 3 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 1 2 -1.0</_><_>4 14 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 4 6 -1.0</_><_>5 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 2 -1.0</_><_>14 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 3 7 -1.0</_><_>3 1 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 3 -1.0</_><_>8 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 13 -1.0</_><_>12 3 2 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 8 -1.0</_><_>6 8 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 11 -1.0</_><_>1 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 4 -1.0</_><_>4 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 3 -1.0</_><_>5 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 1 -1.0</_><_>5 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 12 -1.0</_><_>13 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 1 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 4 -1.0</_><_>4 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 12 -1.0</_><_>7 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>5 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 9 3 -1.0</_><_>10 11 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 3 -1.0</_><_>0 6 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 5 -1.0</_><_>2 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 8 -1.0</_><_>4 5 5 4 2.0</_><_>9 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 4 6 -1.0</_><_>6 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 5 -1.0</_><_>6 4 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 2 3 -1.0</_><_>9 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 3 -1.0</_><_>11 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 5 -1.0</_><_>6 3 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 4 -1.0</_><_>6 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 10 -1.0</_><_>7 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 11 2 -1.0</_><_>1 8 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 6 6 -1.0</_><_>9 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 3 3 -1.0</_><_>3 2 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 6 -1.0</_><_>2 0 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 2 4 -1.0</_><_>6 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 12 3 4 -1.0</_><_>10 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 10 3 -1.0</_><_>1 13 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 5 2 -1.0</_><_>0 14 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 8 3 -1.0</_><_>3 13 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 3 -1.0</_><_>4 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 4 -1.0</_><_>11 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 4 -1.0</_><_>7 5 1 2 2.0</_><_>8 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 2 -1.0</_><_>7 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 8 -1.0</_><_>7 7 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 5 -1.0</_><_>3 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 13 -1.0</_><_>0 0 7 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 14 2 -1.0</_><_>1 11 7 1 2.0</_><_>8 12 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 1 -1.0</_><_>9 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 3 4 -1.0</_><_>5 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 9 -1.0</_><_>3 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 1 4 -1.0</_><_>0 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 7 -1.0</_><_>3 5 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 3 3 -1.0</_><_>11 11 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 13 -1.0</_><_>11 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 4 8 -1.0</_><_>10 0 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 6 -1.0</_><_>12 4 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 6 -1.0</_><_>5 5 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 6 1 -1.0</_><_>2 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 3 -1.0</_><_>5 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>2 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 7 2 -1.0</_><_>1 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 1 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 7 -1.0</_><_>0 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 11 -1.0</_><_>14 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 4 -1.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 2 -1.0</_><_>5 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 3 -1.0</_><_>3 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 6 8 -1.0</_><_>1 2 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 4 -1.0</_><_>0 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 8 -1.0</_><_>3 6 5 4 2.0</_><_>8 10 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 6 6 -1.0</_><_>1 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 10 -1.0</_><_>0 6 2 5 2.0</_><_>2 11 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 3 -1.0</_><_>15 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 4 -1.0</_><_>10 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 1 -1.0</_><_>8 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 4 -1.0</_><_>5 7 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 9 6 -1.0</_><_>5 9 9 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 12 -1.0</_><_>14 4 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 5 6 -1.0</_><_>6 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 7 4 -1.0</_><_>6 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 10 -1.0</_><_>1 6 14 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 13 -1.0</_><_>7 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 6 -1.0</_><_>12 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 4 -1.0</_><_>7 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 3 -1.0</_><_>5 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 9 6 -1.0</_><_>5 5 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 8 -1.0</_><_>2 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 5 12 -1.0</_><_>2 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>10 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 4 -1.0</_><_>1 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 11 -1.0</_><_>2 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 14 6 2 -1.0</_><_>10 14 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>8 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 4 2 -1.0</_><_>1 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 1 2 2.0</_><_>5 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 8 -1.0</_><_>2 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 5 6 -1.0</_><_>6 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 6 -1.0</_><_>4 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 8 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 10 -1.0</_><_>0 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>4 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 2 2 -1.0</_><_>1 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 1 -1.0</_><_>0 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 5 8 -1.0</_><_>1 3 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 6 12 -1.0</_><_>4 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 4 -1.0</_><_>0 7 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 12 6 -1.0</_><_>3 9 6 3 2.0</_><_>9 12 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 3 -1.0</_><_>5 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 1 -1.0</_><_>4 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 1 -1.0</_><_>4 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 5 -1.0</_><_>4 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 10 9 -1.0</_><_>2 0 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 10 -1.0</_><_>8 3 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 6 3 -1.0</_><_>3 11 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 6 -1.0</_><_>14 2 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 4 -1.0</_><_>15 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 9 -1.0</_><_>13 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 3 -1.0</_><_>10 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 3 3 -1.0</_><_>11 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 4 6 -1.0</_><_>9 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 12 -1.0</_><_>6 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 12 -1.0</_><_>2 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 12 -1.0</_><_>12 0 2 6 2.0</_><_>14 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 3 -1.0</_><_>2 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 0 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 1 6 -1.0</_><_>8 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 6 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 1 -1.0</_><_>6 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 9 -1.0</_><_>8 6 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 1 -1.0</_><_>8 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 9 -1.0</_><_>4 3 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 1 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>14 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 14 -1.0</_><_>15 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 6 -1.0</_><_>6 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 12 -1.0</_><_>0 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>2 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 8 2 3 2.0</_><_>8 11 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>12 3 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 9 -1.0</_><_>2 9 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 2 -1.0</_><_>11 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>10 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 8 -1.0</_><_>14 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 2 1 -1.0</_><_>3 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 4 -1.0</_><_>5 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 4 -1.0</_><_>7 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 6 -1.0</_><_>2 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 15 8 1 -1.0</_><_>2 15 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 11 -1.0</_><_>2 4 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 15 -1.0</_><_>0 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 11 6 -1.0</_><_>3 10 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 11 -1.0</_><_>1 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 2 4 -1.0</_><_>0 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 3 -1.0</_><_>14 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 4 -1.0</_><_>2 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 8 -1.0</_><_>4 5 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 2 -1.0</_><_>2 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 9 -1.0</_><_>11 6 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 7 -1.0</_><_>6 6 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>7 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>8 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 3 -1.0</_><_>4 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 6 -1.0</_><_>4 5 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 7 -1.0</_><_>5 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 3 -1.0</_><_>9 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 10 -1.0</_><_>2 5 5 5 2.0</_><_>7 10 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 6 -1.0</_><_>4 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 3 -1.0</_><_>9 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 8 6 -1.0</_><_>6 9 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 2 -1.0</_><_>12 12 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 3 3 -1.0</_><_>5 5 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 6 -1.0</_><_>4 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 1 -1.0</_><_>8 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 2 -1.0</_><_>11 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 4 1 6 2.0</_><_>1 10 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 8 -1.0</_><_>14 7 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 3 -1.0</_><_>11 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 3 -1.0</_><_>15 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 3 -1.0</_><_>3 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 2 4 -1.0</_><_>0 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 6 -1.0</_><_>7 2 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 6 -1.0</_><_>3 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 3 -1.0</_><_>1 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 1 -1.0</_><_>4 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 3 -1.0</_><_>14 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 1 6 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 4 -1.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 5 -1.0</_><_>13 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 6 -1.0</_><_>9 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 9 -1.0</_><_>2 5 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 3 -1.0</_><_>2 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 2 -1.0</_><_>3 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 4 -1.0</_><_>15 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 6 -1.0</_><_>13 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 8 1 -1.0</_><_>1 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 1 -1.0</_><_>6 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 1 -1.0</_><_>7 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 5 -1.0</_><_>6 7 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 1 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 6 -1.0</_><_>0 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 9 -1.0</_><_>2 5 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 6 -1.0</_><_>10 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>13 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 4 -1.0</_><_>15 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 8 -1.0</_><_>6 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 4 -1.0</_><_>4 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 14 4 -1.0</_><_>1 12 14 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 6 -1.0</_><_>4 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 3 -1.0</_><_>6 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 9 -1.0</_><_>10 8 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 3 9 -1.0</_><_>4 5 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 4 2 -1.0</_><_>11 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 4 -1.0</_><_>15 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>14 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 8 -1.0</_><_>12 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 2 -1.0</_><_>7 4 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 6 6 -1.0</_><_>10 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 12 -1.0</_><_>2 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 12 4 -1.0</_><_>3 1 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 2 -1.0</_><_>4 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 6 -1.0</_><_>0 2 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 10 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 4 2 -1.0</_><_>11 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 8 -1.0</_><_>1 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 8 -1.0</_><_>5 6 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 1 8 -1.0</_><_>7 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 4 -1.0</_><_>0 2 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 2 -1.0</_><_>8 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 6 -1.0</_><_>7 2 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 7 -1.0</_><_>11 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 10 16 -1.0</_><_>6 0 5 8 2.0</_><_>11 8 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 8 10 -1.0</_><_>1 0 4 5 2.0</_><_>5 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 4 -1.0</_><_>4 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 2 -1.0</_><_>5 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 2 10 -1.0</_><_>4 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 3 2 -1.0</_><_>8 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 8 -1.0</_><_>15 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 7 -1.0</_><_>1 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 7 6 -1.0</_><_>0 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 3 -1.0</_><_>1 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 4 3 -1.0</_><_>7 3 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 6 3 -1.0</_><_>7 12 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 5 3 -1.0</_><_>1 12 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 12 -1.0</_><_>2 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 2 2.0</_><_>2 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 11 -1.0</_><_>12 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 7 -1.0</_><_>2 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 5 -1.0</_><_>12 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 7 -1.0</_><_>2 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 3 -1.0</_><_>3 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 2 -1.0</_><_>8 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 15 -1.0</_><_>0 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 6 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 2 -1.0</_><_>8 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 8 -1.0</_><_>0 7 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 8 3 2.0</_><_>8 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 6 6 -1.0</_><_>10 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 5 3 -1.0</_><_>4 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 12 3 -1.0</_><_>6 11 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 8 -1.0</_><_>3 1 5 4 2.0</_><_>8 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 4 -1.0</_><_>1 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 9 5 -1.0</_><_>9 1 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 4 -1.0</_><_>3 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 2 -1.0</_><_>7 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 12 -1.0</_><_>7 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 9 -1.0</_><_>13 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 10 2 -1.0</_><_>0 5 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 2 -1.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 13 -1.0</_><_>0 3 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 3 3 -1.0</_><_>14 4 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 4 -1.0</_><_>9 9 3 2 2.0</_><_>12 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 3 3 -1.0</_><_>0 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 5 3 -1.0</_><_>1 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 6 -1.0</_><_>2 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 12 -1.0</_><_>11 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 3 -1.0</_><_>13 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 3 -1.0</_><_>13 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 4 -1.0</_><_>15 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 8 -1.0</_><_>3 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 6 -1.0</_><_>9 10 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 6 -1.0</_><_>8 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 2 -1.0</_><_>14 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 3 -1.0</_><_>9 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 3 -1.0</_><_>14 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 5 -1.0</_><_>12 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 9 12 -1.0</_><_>8 1 3 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 12 -1.0</_><_>2 0 4 6 2.0</_><_>6 6 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 7 -1.0</_><_>12 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 3 -1.0</_><_>3 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 3 -1.0</_><_>6 8 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 6 -1.0</_><_>11 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 2 -1.0</_><_>13 6 1 1 2.0</_><_>14 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 4 -1.0</_><_>7 2 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 8 -1.0</_><_>7 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 4 -1.0</_><_>4 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 6 -1.0</_><_>4 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 8 -1.0</_><_>3 7 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 9 -1.0</_><_>11 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 8 6 -1.0</_><_>1 6 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 12 -1.0</_><_>2 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 3 -1.0</_><_>1 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 6 2 -1.0</_><_>7 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 6 2 -1.0</_><_>7 10 2 2 3.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
