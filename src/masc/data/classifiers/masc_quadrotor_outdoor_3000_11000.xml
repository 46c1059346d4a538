<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>16</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>16</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.77265286</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.274787903</internalNodes>
          <leafValues>0.956795156 -0.777100503</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.00491454732</internalNodes>
          <leafValues>-0.632080436 0.595983624</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0370387845</internalNodes>
          <leafValues>0.84622854 -0.233098641</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.00873856153</internalNodes>
          <leafValues>0.62949115 -0.136846527</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.0075733359</internalNodes>
          <leafValues>-0.194812253 0.631476521</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00214957492</internalNodes>
          <leafValues>0.394865692 -0.214474782</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.0542016029</internalNodes>
          <leafValues>0.563220322 -0.136456102</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.00448275032</internalNodes>
          <leafValues>0.573107481 -0.126103848</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.027760338</internalNodes>
          <leafValues>0.235809192 -0.278723329</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.0014345505</internalNodes>
          <leafValues>-0.176353291 0.386430085</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.0157876089</internalNodes>
          <leafValues>-0.0946670994 0.628221273</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.74975789</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 11 -0.189318329</internalNodes>
          <leafValues>0.902764738 -0.696979463</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.280057549</internalNodes>
          <leafValues>0.822856128 -0.399625063</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.00508157536</internalNodes>
          <leafValues>-0.325126976 0.507820785</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.0179358907</internalNodes>
          <leafValues>-0.177635267 0.636201024</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.00209544785</internalNodes>
          <leafValues>0.534602284 -0.202946857</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00738475844</internalNodes>
          <leafValues>-0.324108481 0.250467271</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.00525913341</internalNodes>
          <leafValues>-0.166139886 0.545636833</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.0150215738</internalNodes>
          <leafValues>-0.120445564 0.606871724</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.00913444161</internalNodes>
          <leafValues>-0.116064191 0.50128448</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.00307395286</internalNodes>
          <leafValues>-0.308620542 0.218003303</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.0137521122</internalNodes>
          <leafValues>-0.13861376 0.489798665</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.000538612483</internalNodes>
          <leafValues>0.206549153 -0.244313523</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.00471374393</internalNodes>
          <leafValues>-0.145869672 0.332286</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.00924884155</internalNodes>
          <leafValues>-0.0986166298 0.431623399</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.224960387</internalNodes>
          <leafValues>-0.0764021054 0.571557462</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.00884355046</internalNodes>
          <leafValues>-0.10030067 0.452075303</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0166613832</internalNodes>
          <leafValues>-0.0659595728 0.644415557</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.111953355</internalNodes>
          <leafValues>0.535548031 -0.0757533461</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00224009878</internalNodes>
          <leafValues>-0.131611288 0.27517575</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.110207349</internalNodes>
          <leafValues>0.102252394 -0.36112994</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.70773351</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 31 -0.33093065</internalNodes>
          <leafValues>0.937231541 -0.728643775</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0974311084</internalNodes>
          <leafValues>0.814717054 -0.306588113</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.077466771</internalNodes>
          <leafValues>0.503337264 -0.259793729</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00482072914</internalNodes>
          <leafValues>-0.336909264 0.259533882</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00325957802</internalNodes>
          <leafValues>0.578837156 -0.162001282</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.0164661743</internalNodes>
          <leafValues>0.40324682 -0.149011344</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0101507567</internalNodes>
          <leafValues>-0.153192788 0.454044163</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0774533898</internalNodes>
          <leafValues>-0.63748461 0.0955828428</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.00564907305</internalNodes>
          <leafValues>0.527551234 -0.118482009</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.00543259736</internalNodes>
          <leafValues>0.453397751 -0.111363329</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0162015036</internalNodes>
          <leafValues>-0.199138328 0.272406369</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0101625826</internalNodes>
          <leafValues>0.372613221 -0.12442144</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00136097404</internalNodes>
          <leafValues>0.455673605 -0.0872304812</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.000496317632</internalNodes>
          <leafValues>-0.244589299 0.181113794</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.00626865728</internalNodes>
          <leafValues>-0.431650132 0.0925244614</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.00768385362</internalNodes>
          <leafValues>-0.115900911 0.355423272</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0762402937</internalNodes>
          <leafValues>-0.537129521 0.0719193593</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0928061008</internalNodes>
          <leafValues>0.0480901971 -0.76632458</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.23687622</internalNodes>
          <leafValues>-0.493046194 0.0816237926</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0378376469</internalNodes>
          <leafValues>0.0548794344 -0.636676073</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00659372471</internalNodes>
          <leafValues>0.458843768 -0.0904017165</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.000744703808</internalNodes>
          <leafValues>-0.192846015 0.230061963</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.180064991</internalNodes>
          <leafValues>0.0415245518 -0.898144424</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.0220337771</internalNodes>
          <leafValues>0.0643152595 -0.429022521</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0233864412</internalNodes>
          <leafValues>-0.0670467392 0.570275307</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.173005417</internalNodes>
          <leafValues>-0.749158859 0.0544328168</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.66418481</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 57 -0.324119598</internalNodes>
          <leafValues>0.885692 -0.66022265</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.0109906532</internalNodes>
          <leafValues>-0.482843459 0.617688715</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.362850487</internalNodes>
          <leafValues>0.659822524 -0.230886534</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.00837480277</internalNodes>
          <leafValues>0.322565734 -0.22485958</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0212157872</internalNodes>
          <leafValues>0.359699696 -0.149728596</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0237601921</internalNodes>
          <leafValues>-0.10970255 0.584870338</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.00378590333</internalNodes>
          <leafValues>0.34741351 -0.124213256</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.00625242852</internalNodes>
          <leafValues>0.377835482 -0.14773877</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.00454326812</internalNodes>
          <leafValues>-0.517832577 0.0887183771</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.0196890738</internalNodes>
          <leafValues>0.452684253 -0.104916342</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.436698079</internalNodes>
          <leafValues>0.0989097804 -0.470945388</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.000997171854</internalNodes>
          <leafValues>-0.303740442 0.152700379</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.00615383452</internalNodes>
          <leafValues>-0.127722695 0.365142375</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.0160875209</internalNodes>
          <leafValues>-0.352263778 0.142288357</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.0244881622</internalNodes>
          <leafValues>0.0943481997 -0.508145154</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00567416148</internalNodes>
          <leafValues>-0.154475465 0.303722411</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00337950769</internalNodes>
          <leafValues>-0.621039927 0.0720309541</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00451553799</internalNodes>
          <leafValues>0.408832163 -0.112305552</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.00984011963</internalNodes>
          <leafValues>-0.53391397 0.0734182298</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0745318905</internalNodes>
          <leafValues>-0.956494212 0.0282651987</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.0107468544</internalNodes>
          <leafValues>-0.0987501219 0.347379446</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.184957087</internalNodes>
          <leafValues>0.766621649 -0.0356576256</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.00102905836</internalNodes>
          <leafValues>0.0665255859 -0.516720414</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.00260015996</internalNodes>
          <leafValues>0.284146637 -0.102691948</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.0054173572</internalNodes>
          <leafValues>-0.433680505 0.0668910295</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00337330229</internalNodes>
          <leafValues>0.300417304 -0.0976797268</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00212740991</internalNodes>
          <leafValues>-0.116823152 0.226206869</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.0251288898</internalNodes>
          <leafValues>-0.110517547 0.257178277</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.014523685</internalNodes>
          <leafValues>-0.058576189 0.462838054</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.0189188179</internalNodes>
          <leafValues>0.0424210802 -0.696073711</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0543262213</internalNodes>
          <leafValues>0.136909649 -0.175008222</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.0701722428</internalNodes>
          <leafValues>-0.0484461226 0.506079435</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.77178109</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 89 -0.727756977</internalNodes>
          <leafValues>0.819531798 -0.645940006</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.010779988</internalNodes>
          <leafValues>0.455994755 -0.497402579</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.00624074601</internalNodes>
          <leafValues>0.281227469 -0.375562042</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.0167828687</internalNodes>
          <leafValues>0.558000803 -0.149742872</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.0133756492</internalNodes>
          <leafValues>-0.0788741559 0.727077723</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.00125263887</internalNodes>
          <leafValues>-0.287376046 0.229873732</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0144481212</internalNodes>
          <leafValues>0.436154425 -0.132851034</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00109937927</internalNodes>
          <leafValues>-0.124071971 0.463716</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.00972291082</internalNodes>
          <leafValues>0.390038937 -0.121472888</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.00100983877</internalNodes>
          <leafValues>-0.396657556 0.119108424</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.11875245</internalNodes>
          <leafValues>-0.608364522 0.0874825716</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0180853754</internalNodes>
          <leafValues>0.557196498 -0.102215007</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.0207416043</internalNodes>
          <leafValues>-0.0896067768 0.508249164</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0209395066</internalNodes>
          <leafValues>0.38514936 -0.15467158</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.00485065905</internalNodes>
          <leafValues>-0.129699737 0.329645783</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0111333346</internalNodes>
          <leafValues>0.320731044 -0.12521863</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.318491757</internalNodes>
          <leafValues>-0.0527835116 0.699033797</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.0027705105</internalNodes>
          <leafValues>-0.0948271602 0.348314881</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.127624661</internalNodes>
          <leafValues>0.11327593 -0.289499074</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00716000237</internalNodes>
          <leafValues>-0.163927332 0.248957574</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0105828783</internalNodes>
          <leafValues>0.33812499 -0.114761554</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.225986481</internalNodes>
          <leafValues>-0.794234276 0.0524509437</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.100678056</internalNodes>
          <leafValues>0.0787920281 -0.398005307</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.00258864951</internalNodes>
          <leafValues>-0.14548938 0.249962777</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.0841759145</internalNodes>
          <leafValues>-0.661239445 0.0537239052</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00162286009</internalNodes>
          <leafValues>0.242665738 -0.13586463</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.137876555</internalNodes>
          <leafValues>-0.863301039 0.0373081714</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0115229748</internalNodes>
          <leafValues>0.26983881 -0.128434613</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0159241483</internalNodes>
          <leafValues>0.213175923 -0.161042482</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0832552463</internalNodes>
          <leafValues>-0.611639202 0.0607251227</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00566211296</internalNodes>
          <leafValues>0.351058066 -0.0903346613</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.0103115309</internalNodes>
          <leafValues>0.249883577 -0.131319761</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.00659876456</internalNodes>
          <leafValues>-0.429730415 0.0653044432</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.0833249092</internalNodes>
          <leafValues>-0.555410087 0.0456067473</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.00511533208</internalNodes>
          <leafValues>-0.117920086 0.24890019</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0983952284</internalNodes>
          <leafValues>-0.819552779 0.0473444462</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0738426596</internalNodes>
          <leafValues>-0.902092516 0.0195215158</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.60232055</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 126 -0.664814115</internalNodes>
          <leafValues>0.788325548 -0.586188674</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.17634511</internalNodes>
          <leafValues>0.429662198 -0.371844471</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0025222227</internalNodes>
          <leafValues>0.373434603 -0.354372621</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.0411729291</internalNodes>
          <leafValues>0.546507239 -0.138179496</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00650921604</internalNodes>
          <leafValues>0.265911043 -0.246287197</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.00488016428</internalNodes>
          <leafValues>-0.12453489 0.459838659</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.00288636005</internalNodes>
          <leafValues>0.16975446 -0.31755197</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.002656203</internalNodes>
          <leafValues>-0.295686901 0.175715014</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.111433744</internalNodes>
          <leafValues>-0.445805639 0.109586023</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.00102052034</internalNodes>
          <leafValues>-0.151131287 0.322987646</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.00349270203</internalNodes>
          <leafValues>-0.154497296 0.298604846</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.00295945629</internalNodes>
          <leafValues>-0.186464489 0.21367608</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.0433675125</internalNodes>
          <leafValues>0.0686558411 -0.615598857</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.127002791</internalNodes>
          <leafValues>-0.720227361 0.037550319</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.00838758424</internalNodes>
          <leafValues>-0.108571194 0.311698735</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.136096328</internalNodes>
          <leafValues>-0.423078358 0.0745821074</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0940980166</internalNodes>
          <leafValues>-0.571629167 0.0536778346</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.0995451957</internalNodes>
          <leafValues>-0.475937277 0.0569528528</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.00190312567</internalNodes>
          <leafValues>0.447035193 -0.0724702477</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.000742426259</internalNodes>
          <leafValues>-0.170616135 0.171747729</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.0200161543</internalNodes>
          <leafValues>0.0966781229 -0.320915729</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.00771500263</internalNodes>
          <leafValues>-0.566149354 0.0509641096</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00119107298</internalNodes>
          <leafValues>0.209064618 -0.126673996</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0180981681</internalNodes>
          <leafValues>0.0750503913 -0.371445179</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.00295230071</internalNodes>
          <leafValues>-0.0842590928 0.340174615</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00161940057</internalNodes>
          <leafValues>-0.125809759 0.197796866</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.00242485269</internalNodes>
          <leafValues>0.315168917 -0.0835636482</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.00392644154</internalNodes>
          <leafValues>0.167619422 -0.154538348</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00267786463</internalNodes>
          <leafValues>0.372722208 -0.0740509704</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.00392996939</internalNodes>
          <leafValues>-0.109662145 0.230733275</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.354373634</internalNodes>
          <leafValues>-0.770460784 0.0345078148</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.0107923355</internalNodes>
          <leafValues>0.13172543 -0.197148561</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.172571614</internalNodes>
          <leafValues>-0.531587243 0.0475092083</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00464712735</internalNodes>
          <leafValues>0.0507513024 -0.432889521</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0116878496</internalNodes>
          <leafValues>-0.563708723 0.0397458151</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.00174708432</internalNodes>
          <leafValues>-0.125074327 0.227118105</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.00436651148</internalNodes>
          <leafValues>0.236640692 -0.121163435</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.111767963</internalNodes>
          <leafValues>-0.740022898 0.0426295139</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.0383194536</internalNodes>
          <leafValues>0.0373906158 -0.6059165</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.00751122087</internalNodes>
          <leafValues>-0.392189562 0.0620398745</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.0888306648</internalNodes>
          <leafValues>0.0528284125 -0.449365467</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00154945045</internalNodes>
          <leafValues>-0.168848008 0.152979344</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.116551802</internalNodes>
          <leafValues>0.0431768782 -0.55750674</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.153780252</internalNodes>
          <leafValues>-0.0328506194 0.80802387</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0120590851</internalNodes>
          <leafValues>-0.217841446 0.130427778</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00269564521</internalNodes>
          <leafValues>-0.641146243 0.0375954583</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.0207455046</internalNodes>
          <leafValues>-0.0387440398 0.715699196</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.0186444707</internalNodes>
          <leafValues>0.05368549 -0.46780619</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.61317837</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 174 -0.414064348</internalNodes>
          <leafValues>0.613825798 -0.62729001</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.641560316</internalNodes>
          <leafValues>0.473897278 -0.357024968</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00702947285</internalNodes>
          <leafValues>0.431019664 -0.22247988</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.00218398846</internalNodes>
          <leafValues>-0.350279033 0.235910103</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0250897277</internalNodes>
          <leafValues>0.357533246 -0.173709601</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.0152630387</internalNodes>
          <leafValues>-0.608225524 0.0766071007</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0041328948</internalNodes>
          <leafValues>0.361376226 -0.155372053</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.00225101085</internalNodes>
          <leafValues>0.19467169 -0.218163863</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.0285833701</internalNodes>
          <leafValues>-0.0869155303 0.483662188</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.0045445282</internalNodes>
          <leafValues>0.28878817 -0.13113147</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0038471627</internalNodes>
          <leafValues>0.193671182 -0.165042073</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.0147303287</internalNodes>
          <leafValues>-0.0889867768 0.39400667</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.00156299351</internalNodes>
          <leafValues>0.198801607 -0.181036055</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.000352205883</internalNodes>
          <leafValues>-0.145092919 0.242918968</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.0170643311</internalNodes>
          <leafValues>0.44372648 -0.0756891519</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0036150727</internalNodes>
          <leafValues>-0.168923005 0.236617669</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.0370081514</internalNodes>
          <leafValues>-0.0446128994 0.661921382</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.122531191</internalNodes>
          <leafValues>0.0720086098 -0.444211096</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.00219807262</internalNodes>
          <leafValues>-0.12253993 0.228020728</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.00868937559</internalNodes>
          <leafValues>0.328041732 -0.112199865</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.104084671</internalNodes>
          <leafValues>-0.566140294 0.0506944545</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.00220030267</internalNodes>
          <leafValues>0.03522994 -0.679337978</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0230649412</internalNodes>
          <leafValues>0.135981485 -0.180397794</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.152734965</internalNodes>
          <leafValues>-0.628901899 0.0496533364</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00590097997</internalNodes>
          <leafValues>-0.60343796 0.0374451913</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.0176031403</internalNodes>
          <leafValues>0.223812044 -0.120660894</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.00878927484</internalNodes>
          <leafValues>-0.119168088 0.224696636</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.00777018676</internalNodes>
          <leafValues>-0.0661491007 0.41081661</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00855674129</internalNodes>
          <leafValues>0.308058172 -0.0803145245</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.00301877502</internalNodes>
          <leafValues>-0.125112906 0.289863408</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0723718777</internalNodes>
          <leafValues>-0.437030286 0.0604234189</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.0456984863</internalNodes>
          <leafValues>-0.0374719873 0.722022116</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.0310294814</internalNodes>
          <leafValues>0.0572605059 -0.442205936</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.092757687</internalNodes>
          <leafValues>-0.0444713868 0.578157842</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.115309522</internalNodes>
          <leafValues>0.388210237 -0.0565463342</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0272702016</internalNodes>
          <leafValues>-0.466412038 0.0578524582</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00201560929</internalNodes>
          <leafValues>0.170941308 -0.129462585</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.127948672</internalNodes>
          <leafValues>0.087669909 -0.290058702</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.00665012375</internalNodes>
          <leafValues>-0.169962406 0.152164176</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.00139399618</internalNodes>
          <leafValues>0.0506415479 -0.493393928</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.0719162971</internalNodes>
          <leafValues>0.0584636703 -0.369295269</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.0037662792</internalNodes>
          <leafValues>0.0494676307 -0.434744805</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.332392097</internalNodes>
          <leafValues>-0.63325268 0.032361012</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.451979846</internalNodes>
          <leafValues>0.0261186715 -0.730076849</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.00231343415</internalNodes>
          <leafValues>-0.150423586 0.162849516</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0147063499</internalNodes>
          <leafValues>0.0605150722 -0.350226611</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.00659783743</internalNodes>
          <leafValues>-0.118367076 0.197216362</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.00805849209</internalNodes>
          <leafValues>0.092783384 -0.229881361</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.00283159991</internalNodes>
          <leafValues>-0.43809399 0.0515680574</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.000413257512</internalNodes>
          <leafValues>-0.258879125 0.0731423721</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.0669528991</internalNodes>
          <leafValues>-0.848996639 0.0228708349</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0189219434</internalNodes>
          <leafValues>-0.0441629365 0.486006677</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.00136264181</internalNodes>
          <leafValues>0.0632946193 -0.31420058</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.00330980401</internalNodes>
          <leafValues>0.165018529 -0.115813009</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00409063976</internalNodes>
          <leafValues>0.195959657 -0.0968054309</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.023723904</internalNodes>
          <leafValues>0.457105666 -0.0486792997</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.220813781</internalNodes>
          <leafValues>-0.83404392 0.027046103</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00700124167</internalNodes>
          <leafValues>0.195870414 -0.103289209</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.243098497</internalNodes>
          <leafValues>0.479974449 -0.0414032191</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.00711520761</internalNodes>
          <leafValues>0.0460330099 -0.469911009</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.48528564</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 234 -0.169170469</internalNodes>
          <leafValues>0.480664194 -0.585826695</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.558613896</internalNodes>
          <leafValues>0.472323656 -0.341000617</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.11147517</internalNodes>
          <leafValues>0.463487089 -0.211477593</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.00201952085</internalNodes>
          <leafValues>0.248227254 -0.340326995</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0462517068</internalNodes>
          <leafValues>0.182835609 -0.363943219</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.0128932856</internalNodes>
          <leafValues>0.287559777 -0.15472652</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.108018883</internalNodes>
          <leafValues>0.132622927 -0.416075677</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.00480926223</internalNodes>
          <leafValues>-0.111214705 0.391985565</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.0206909385</internalNodes>
          <leafValues>-0.112738989 0.447459012</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.00162933883</internalNodes>
          <leafValues>0.373251319 -0.101471059</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.00229551876</internalNodes>
          <leafValues>-0.184367701 0.183451951</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.0255881045</internalNodes>
          <leafValues>0.0641820803 -0.504502118</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0105688125</internalNodes>
          <leafValues>-0.622937441 0.0427698269</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.019827459</internalNodes>
          <leafValues>0.0708741099 -0.362990081</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.036182113</internalNodes>
          <leafValues>0.492587835 -0.0614629053</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0938538611</internalNodes>
          <leafValues>-0.610918045 0.0476561747</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.108889401</internalNodes>
          <leafValues>-0.372718632 0.070707716</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.0151496548</internalNodes>
          <leafValues>-0.0804306194 0.33552295</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.325970173</internalNodes>
          <leafValues>0.332617581 -0.101900198</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.0267402604</internalNodes>
          <leafValues>0.122206919 -0.242267698</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.0175702386</internalNodes>
          <leafValues>0.322053343 -0.0893896148</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.087122038</internalNodes>
          <leafValues>0.0588833056 -0.491476804</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0371832401</internalNodes>
          <leafValues>-0.429752588 0.0639096797</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.00472794613</internalNodes>
          <leafValues>-0.622658253 0.0362367295</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.042694822</internalNodes>
          <leafValues>0.0373078212 -0.565539062</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.00127069722</internalNodes>
          <leafValues>0.322311848 -0.0729919448</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.0371857099</internalNodes>
          <leafValues>0.0828970596 -0.31123817</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.169170469</internalNodes>
          <leafValues>-0.19906421 0.124125011</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.0166634135</internalNodes>
          <leafValues>-0.547794163 0.0416164473</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.00112096826</internalNodes>
          <leafValues>-0.159968928 0.144450665</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.162041306</internalNodes>
          <leafValues>0.0643013865 -0.35783574</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.00662505347</internalNodes>
          <leafValues>-0.717140317 0.0307546388</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.0160969961</internalNodes>
          <leafValues>0.278522521 -0.0901123956</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00250772154</internalNodes>
          <leafValues>-0.114464074 0.214090481</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.00338097522</internalNodes>
          <leafValues>0.0619531833 -0.399796009</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.0552586168</internalNodes>
          <leafValues>-0.620827913 0.0354315266</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.00332007604</internalNodes>
          <leafValues>0.142151639 -0.163672417</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.0137492083</internalNodes>
          <leafValues>0.0430043824 -0.465571582</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.013344788</internalNodes>
          <leafValues>-0.456580848 0.0437481068</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.00512442738</internalNodes>
          <leafValues>-0.0960383862 0.290892631</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.0178841688</internalNodes>
          <leafValues>-0.1941517 0.12754333</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0584304705</internalNodes>
          <leafValues>-0.541606784 0.0428235419</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.00159676559</internalNodes>
          <leafValues>0.041838415 -0.42579636</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.00351899536</internalNodes>
          <leafValues>0.278754562 -0.0760834143</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.000706552411</internalNodes>
          <leafValues>-0.116522253 0.167648181</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.0095779011</internalNodes>
          <leafValues>0.0558988564 -0.361993283</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.289898276</internalNodes>
          <leafValues>0.259330213 -0.0829071626</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.00425168592</internalNodes>
          <leafValues>-0.113744959 0.184703082</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.00136174075</internalNodes>
          <leafValues>-0.111613534 0.219503969</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0126968101</internalNodes>
          <leafValues>0.531605303 -0.0360207409</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.00182971009</internalNodes>
          <leafValues>-0.112644665 0.181899875</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0553516932</internalNodes>
          <leafValues>0.0381169431 -0.5585199</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.125721157</internalNodes>
          <leafValues>0.0593220629 -0.332023591</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.00330449454</internalNodes>
          <leafValues>-0.414160669 0.0508477539</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.000288049458</internalNodes>
          <leafValues>-0.111278713 0.168652803</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00986875594</internalNodes>
          <leafValues>0.089226909 -0.218591243</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.000883914763</internalNodes>
          <leafValues>0.168648347 -0.110648163</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.000752742693</internalNodes>
          <leafValues>0.189012021 -0.114409529</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.00240702811</internalNodes>
          <leafValues>-0.76153338 0.026033327</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.029569421</internalNodes>
          <leafValues>-0.0483716205 0.420580953</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.63582218</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 294 -0.507046878</internalNodes>
          <leafValues>0.459973603 -0.564812303</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.177475423</internalNodes>
          <leafValues>0.374248356 -0.34577629</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.00286534615</internalNodes>
          <leafValues>-0.344592452 0.255940944</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0127817579</internalNodes>
          <leafValues>0.453990906 -0.12835364</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.00352397794</internalNodes>
          <leafValues>0.352673709 -0.171936482</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.00768851163</internalNodes>
          <leafValues>0.155941427 -0.322992742</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.00119885127</internalNodes>
          <leafValues>-0.127920315 0.329562783</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0343031101</internalNodes>
          <leafValues>-0.550941348 0.0718076006</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00999878347</internalNodes>
          <leafValues>0.511098087 -0.074424535</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.00297865411</internalNodes>
          <leafValues>-0.101450391 0.302079082</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.00440396182</internalNodes>
          <leafValues>0.222659633 -0.125737309</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0072533451</internalNodes>
          <leafValues>-0.413001031 0.0592789128</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.00631982088</internalNodes>
          <leafValues>-0.156275213 0.158523113</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.00268504838</internalNodes>
          <leafValues>0.198857993 -0.138802812</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.131221265</internalNodes>
          <leafValues>-0.609163105 0.0434877351</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0271433797</internalNodes>
          <leafValues>-0.0628683344 0.439296842</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.00116856548</internalNodes>
          <leafValues>-0.131567255 0.214699998</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0945881456</internalNodes>
          <leafValues>-0.639324307 0.0426894724</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.210649282</internalNodes>
          <leafValues>-0.722504616 0.0322979316</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.0749648213</internalNodes>
          <leafValues>-0.790884554 0.0283739734</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.0154045047</internalNodes>
          <leafValues>0.372040331 -0.0665886551</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.00286596362</internalNodes>
          <leafValues>0.184321538 -0.146042421</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.0540792122</internalNodes>
          <leafValues>0.0612518378 -0.369504243</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.0293544084</internalNodes>
          <leafValues>0.241210848 -0.124976449</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.0498370156</internalNodes>
          <leafValues>-0.882227778 0.0264066495</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.00797936693</internalNodes>
          <leafValues>0.0452801138 -0.44004783</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.0462127849</internalNodes>
          <leafValues>-0.590452313 0.037842121</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.019072894</internalNodes>
          <leafValues>-0.441968203 0.0455013216</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00736083463</internalNodes>
          <leafValues>-0.0764953196 0.320569932</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.0674767196</internalNodes>
          <leafValues>-0.526874661 0.043056082</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.000946382293</internalNodes>
          <leafValues>-0.0880313739 0.267374814</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.00276332465</internalNodes>
          <leafValues>0.219938636 -0.112527549</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.1299555</internalNodes>
          <leafValues>-0.561515987 0.0403620303</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0154614188</internalNodes>
          <leafValues>-0.0796072483 0.317627519</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0119245946</internalNodes>
          <leafValues>0.258776188 -0.0912641585</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.126680732</internalNodes>
          <leafValues>-0.655744255 0.0353910662</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.00175504922</internalNodes>
          <leafValues>0.0403000452 -0.480234653</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.203322008</internalNodes>
          <leafValues>-0.648519158 0.0294462573</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.168892846</internalNodes>
          <leafValues>0.0206034854 -0.797411442</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0080355946</internalNodes>
          <leafValues>0.0978532284 -0.178979933</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.153462037</internalNodes>
          <leafValues>0.0471712872 -0.415920734</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0325990617</internalNodes>
          <leafValues>0.223823801 -0.0997082591</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.267413855</internalNodes>
          <leafValues>-0.111766823 0.196363851</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0322857425</internalNodes>
          <leafValues>0.128458798 -0.180606321</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.000878851686</internalNodes>
          <leafValues>-0.105235167 0.213023558</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.16002658</internalNodes>
          <leafValues>0.0553068481 -0.339163393</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.0697340593</internalNodes>
          <leafValues>-0.123748392 0.226285934</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.346351683</internalNodes>
          <leafValues>0.233454019 -0.08357054</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.00515197217</internalNodes>
          <leafValues>0.0314308964 -0.594988167</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.00984996278</internalNodes>
          <leafValues>-0.422022104 0.036412932</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.00883820467</internalNodes>
          <leafValues>0.280992508 -0.0659846291</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.0297122039</internalNodes>
          <leafValues>0.0682651773 -0.325941473</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00548258238</internalNodes>
          <leafValues>-0.699707627 0.0237403139</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00162645173</internalNodes>
          <leafValues>0.169526398 -0.116580635</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.0429070666</internalNodes>
          <leafValues>-0.023323087 0.778229594</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.00468847621</internalNodes>
          <leafValues>0.193719164 -0.0895731226</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0201220494</internalNodes>
          <leafValues>-0.648399234 0.0296086911</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.09206976</internalNodes>
          <leafValues>-0.0374389179 0.479968131</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00224389858</internalNodes>
          <leafValues>-0.773931921 0.0232841745</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.106997505</internalNodes>
          <leafValues>-0.931466281 0.0132520525</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.66748095</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 354 -0.152440861</internalNodes>
          <leafValues>0.342475325 -0.638233244</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.47863245</internalNodes>
          <leafValues>0.329391241 -0.347866297</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00316306506</internalNodes>
          <leafValues>0.210717455 -0.331846803</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0175715219</internalNodes>
          <leafValues>0.226762593 -0.28641066</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.000606609974</internalNodes>
          <leafValues>0.322033584 -0.130564287</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.0130457459</internalNodes>
          <leafValues>0.247140199 -0.159924716</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.00149218156</internalNodes>
          <leafValues>-0.16011323 0.228442609</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.010135496</internalNodes>
          <leafValues>-0.0997373238 0.408633888</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0614259355</internalNodes>
          <leafValues>-0.806236506 0.043356549</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00453064684</internalNodes>
          <leafValues>0.169005111 -0.188673601</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.00146674365</internalNodes>
          <leafValues>0.222956553 -0.125413418</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.000979109202</internalNodes>
          <leafValues>0.28670153 -0.102694958</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0762585998</internalNodes>
          <leafValues>-0.350106329 0.0872162133</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.0134914694</internalNodes>
          <leafValues>-0.219979256 0.131833598</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.0189933665</internalNodes>
          <leafValues>-0.0653038248 0.504468799</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.00839726906</internalNodes>
          <leafValues>0.312150598 -0.0796219334</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.221919537</internalNodes>
          <leafValues>-0.805249512 0.0344098099</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.280739814</internalNodes>
          <leafValues>-0.801359534 0.0248976722</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.0278561991</internalNodes>
          <leafValues>0.201027557 -0.134661004</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.00306794746</internalNodes>
          <leafValues>0.294617146 -0.085557647</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0156448148</internalNodes>
          <leafValues>-0.695382535 0.0351708159</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.00108672853</internalNodes>
          <leafValues>0.269882411 -0.0942605734</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.263933599</internalNodes>
          <leafValues>-0.628097296 0.0361296795</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0895074084</internalNodes>
          <leafValues>0.150946975 -0.155015275</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0208957903</internalNodes>
          <leafValues>0.0634757429 -0.331591517</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.00482258108</internalNodes>
          <leafValues>0.143737942 -0.149329245</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.0813368857</internalNodes>
          <leafValues>0.0707643628 -0.282241613</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.00501408428</internalNodes>
          <leafValues>0.22823377 -0.136047184</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.00581442378</internalNodes>
          <leafValues>-0.163085878 0.128314763</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.00189561769</internalNodes>
          <leafValues>0.0365707204 -0.574557602</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.144203722</internalNodes>
          <leafValues>-0.608361781 0.0276814569</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0385264829</internalNodes>
          <leafValues>0.0287763085 -0.611929953</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.0129269157</internalNodes>
          <leafValues>-0.0664779395 0.314663708</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.103641897</internalNodes>
          <leafValues>0.030662233 -0.652676702</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00925282761</internalNodes>
          <leafValues>0.120335855 -0.165902734</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.0118919313</internalNodes>
          <leafValues>-0.505183041 0.039506644</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0854632854</internalNodes>
          <leafValues>-0.386630714 0.0481831729</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.153638005</internalNodes>
          <leafValues>-0.657137156 0.0307505988</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.00917541236</internalNodes>
          <leafValues>-0.596337736 0.0300662443</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.0253292844</internalNodes>
          <leafValues>0.33855167 -0.0543930978</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0395800136</internalNodes>
          <leafValues>-0.0315936022 0.512914538</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.0139558781</internalNodes>
          <leafValues>-0.511206508 0.0343458243</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.00262844656</internalNodes>
          <leafValues>-0.099884674 0.172991887</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.124987081</internalNodes>
          <leafValues>0.0215664897 -0.785607755</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.0715958923</internalNodes>
          <leafValues>-0.839814484 0.0156651065</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.0456619039</internalNodes>
          <leafValues>0.026991792 -0.522274852</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.0878680646</internalNodes>
          <leafValues>0.460735053 -0.0399805196</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.00789495278</internalNodes>
          <leafValues>-0.0652307346 0.305663735</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.0720270574</internalNodes>
          <leafValues>-0.582168221 0.0322267935</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.0116201993</internalNodes>
          <leafValues>0.183161676 -0.0977808535</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.000685800565</internalNodes>
          <leafValues>-0.0995999575 0.200295627</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.184273198</internalNodes>
          <leafValues>-0.552157342 0.0358343013</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.0216300152</internalNodes>
          <leafValues>-0.817415237 0.0194143709</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.00560675981</internalNodes>
          <leafValues>0.14674668 -0.123426773</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.0118454155</internalNodes>
          <leafValues>-0.261056244 0.0814719871</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.321036547</internalNodes>
          <leafValues>0.525773585 -0.0354897976</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00164181157</internalNodes>
          <leafValues>-0.0816965848 0.221904948</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.00251451577</internalNodes>
          <leafValues>0.0392651483 -0.413005501</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00367207732</internalNodes>
          <leafValues>0.0292047989 -0.504817784</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.135353506</internalNodes>
          <leafValues>-0.0464519337 0.433502823</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.58237219</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 414 -0.247140229</internalNodes>
          <leafValues>0.467374563 -0.496693552</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0197557919</internalNodes>
          <leafValues>0.22069177 -0.396722227</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.484878719</internalNodes>
          <leafValues>0.299741805 -0.274357349</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.00101017184</internalNodes>
          <leafValues>-0.421427161 0.169237122</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.0142638013</internalNodes>
          <leafValues>-0.134913877 0.394295782</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0114215072</internalNodes>
          <leafValues>-0.150226608 0.271285504</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.00472705252</internalNodes>
          <leafValues>-0.149821654 0.238330811</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.00650982186</internalNodes>
          <leafValues>-0.108242437 0.289473087</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.00505055767</internalNodes>
          <leafValues>-0.175084054 0.188466311</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0169059336</internalNodes>
          <leafValues>0.151650727 -0.213276669</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.00203854265</internalNodes>
          <leafValues>-0.136716262 0.249817044</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.131830677</internalNodes>
          <leafValues>0.050120838 -0.703278959</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.0457046442</internalNodes>
          <leafValues>-0.0881988704 0.360622555</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.00983857643</internalNodes>
          <leafValues>-0.092206724 0.298936933</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.00985664967</internalNodes>
          <leafValues>0.242111191 -0.115876712</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.0138146374</internalNodes>
          <leafValues>-0.686787307 0.0366656259</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.0118178669</internalNodes>
          <leafValues>0.310833693 -0.107036076</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.0044523403</internalNodes>
          <leafValues>-0.0857903734 0.291973025</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.000276856415</internalNodes>
          <leafValues>0.0951927155 -0.262079298</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0598261133</internalNodes>
          <leafValues>0.698782146 -0.0417811908</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.011380285</internalNodes>
          <leafValues>-0.548759282 0.048637338</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.00168698304</internalNodes>
          <leafValues>-0.136027142 0.1756991</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.000669864588</internalNodes>
          <leafValues>0.371652484 -0.077206865</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.0200829636</internalNodes>
          <leafValues>0.0667662472 -0.356783509</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.263123095</internalNodes>
          <leafValues>-0.600001395 0.0377052613</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.00243114145</internalNodes>
          <leafValues>-0.136895254 0.1719089</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.080345571</internalNodes>
          <leafValues>0.0799175724 -0.309759676</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.00137492316</internalNodes>
          <leafValues>0.0607067235 -0.392365128</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0238410421</internalNodes>
          <leafValues>-0.0512824133 0.456442863</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.00585995428</internalNodes>
          <leafValues>0.0417158566 -0.493184835</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00559298601</internalNodes>
          <leafValues>-0.30486542 0.0611275695</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.0232339762</internalNodes>
          <leafValues>-0.0592963733 0.379903436</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.00142820948</internalNodes>
          <leafValues>0.169126824 -0.120549195</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.00192039507</internalNodes>
          <leafValues>0.0979697928 -0.206511304</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.00900124386</internalNodes>
          <leafValues>0.334162056 -0.0587304197</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.0141175035</internalNodes>
          <leafValues>0.181371644 -0.113764137</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.103303947</internalNodes>
          <leafValues>0.0829923004 -0.319188148</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0222905204</internalNodes>
          <leafValues>0.0530919917 -0.394124269</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.0297000688</internalNodes>
          <leafValues>0.0955662429 -0.203743577</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.018253915</internalNodes>
          <leafValues>-0.639827192 0.032982979</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.000503042771</internalNodes>
          <leafValues>0.18781139 -0.1048043</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.0151325585</internalNodes>
          <leafValues>-0.388992876 0.0499111973</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.073930271</internalNodes>
          <leafValues>-0.730869889 0.0236387923</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.00197420968</internalNodes>
          <leafValues>0.192965746 -0.0961124226</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.0271387789</internalNodes>
          <leafValues>-0.56837225 0.0346123651</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.0090242289</internalNodes>
          <leafValues>0.34071517 -0.0572739579</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.113898903</internalNodes>
          <leafValues>-0.30306077 0.0585571639</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.00146602897</internalNodes>
          <leafValues>0.13095513 -0.147770897</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.0143071786</internalNodes>
          <leafValues>0.322179914 -0.0583763979</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.00382118346</internalNodes>
          <leafValues>0.0730205923 -0.272235602</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.0120810512</internalNodes>
          <leafValues>-0.0450735986 0.438949645</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.00225050654</internalNodes>
          <leafValues>-0.173807815 0.120441176</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.0141788898</internalNodes>
          <leafValues>-0.70397979 0.0271923356</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.031500794</internalNodes>
          <leafValues>0.219546333 -0.0845229104</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.0201213844</internalNodes>
          <leafValues>-0.073744446 0.253559798</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.0185880251</internalNodes>
          <leafValues>-0.0557964928 0.326147109</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.0464888066</internalNodes>
          <leafValues>-0.328503877 0.058643233</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.0982114822</internalNodes>
          <leafValues>-0.818526268 0.0208195373</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0188585594</internalNodes>
          <leafValues>-0.590221763 0.0246499516</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.000497530331</internalNodes>
          <leafValues>-0.134991124 0.132989079</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.69523668</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 474 -0.129750639</internalNodes>
          <leafValues>0.355497599 -0.490149975</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.0689031929</internalNodes>
          <leafValues>0.383703917 -0.286128938</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.0157603864</internalNodes>
          <leafValues>-0.401676536 0.248876274</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0202381331</internalNodes>
          <leafValues>0.237671182 -0.282268465</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0063927751</internalNodes>
          <leafValues>0.183324382 -0.324520379</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.00534770638</internalNodes>
          <leafValues>-0.264061987 0.206618398</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.0133581869</internalNodes>
          <leafValues>-0.10591536 0.357831746</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.00220021652</internalNodes>
          <leafValues>0.15144895 -0.251902997</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.0165636651</internalNodes>
          <leafValues>-0.0864993706 0.464654088</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0021282956</internalNodes>
          <leafValues>0.257522047 -0.145751655</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.00603530044</internalNodes>
          <leafValues>-0.131420121 0.253763318</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0145183094</internalNodes>
          <leafValues>0.122580536 -0.241650656</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.0194502957</internalNodes>
          <leafValues>-0.6726771 0.0487600751</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.151678875</internalNodes>
          <leafValues>0.0654456466 -0.484224379</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0758085549</internalNodes>
          <leafValues>0.0506107137 -0.535495043</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0359406918</internalNodes>
          <leafValues>-0.0703774691 0.471780717</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.00265584327</internalNodes>
          <leafValues>0.294153988 -0.0837926641</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00533435773</internalNodes>
          <leafValues>0.0906764045 -0.286318094</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.00125133817</internalNodes>
          <leafValues>0.214534059 -0.123741962</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.111165166</internalNodes>
          <leafValues>0.0292795654 -0.856399357</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00270856172</internalNodes>
          <leafValues>-0.0598782897 0.477447897</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.00981657021</internalNodes>
          <leafValues>0.0657270104 -0.405678421</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.0024632907</internalNodes>
          <leafValues>0.0436999202 -0.502767622</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.00601660926</internalNodes>
          <leafValues>-0.624458313 0.0334486328</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.273173034</internalNodes>
          <leafValues>-0.823129058 0.0214182492</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.0154965911</internalNodes>
          <leafValues>0.0524770766 -0.38360545</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.00157616229</internalNodes>
          <leafValues>-0.109979227 0.240225881</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.00698461756</internalNodes>
          <leafValues>0.0419853367 -0.526272178</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.00574942306</internalNodes>
          <leafValues>-0.0742423162 0.300201267</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.00418091472</internalNodes>
          <leafValues>0.13399367 -0.171102777</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.0979186967</internalNodes>
          <leafValues>-0.288844794 0.0896484181</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.00323399622</internalNodes>
          <leafValues>-0.14752394 0.155857354</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.112659469</internalNodes>
          <leafValues>0.763483405 -0.0268040933</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.00144774257</internalNodes>
          <leafValues>0.0797077119 -0.284629583</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0119223483</internalNodes>
          <leafValues>0.265710294 -0.077080287</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.147575378</internalNodes>
          <leafValues>0.0653315037 -0.392979681</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.0198474899</internalNodes>
          <leafValues>0.319368809 -0.0685237721</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.0613522455</internalNodes>
          <leafValues>0.0698827356 -0.28779301</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.00612177607</internalNodes>
          <leafValues>-0.085084565 0.223080233</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0253167301</internalNodes>
          <leafValues>-0.446420968 0.0414611474</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.0456045866</internalNodes>
          <leafValues>0.484076381 -0.0415103175</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.331640661</internalNodes>
          <leafValues>-0.533883989 0.0350620486</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.0997938067</internalNodes>
          <leafValues>-0.767869592 0.020191092</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.0084206406</internalNodes>
          <leafValues>0.0790409818 -0.238422081</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.152198419</internalNodes>
          <leafValues>0.0279729571 -0.597615242</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.00440759817</internalNodes>
          <leafValues>0.284571648 -0.0672450736</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.0213993806</internalNodes>
          <leafValues>-0.0586897247 0.301118821</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.00141125382</internalNodes>
          <leafValues>0.122190669 -0.167089239</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.0544635132</internalNodes>
          <leafValues>0.0493704602 -0.362002492</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.000115838426</internalNodes>
          <leafValues>0.139371142 -0.144873694</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.143400133</internalNodes>
          <leafValues>-0.579024732 0.0339957923</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.00430252217</internalNodes>
          <leafValues>-0.545650125 0.0306999199</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.00324816559</internalNodes>
          <leafValues>0.0412761606 -0.401970178</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.00259174174</internalNodes>
          <leafValues>0.183737785 -0.114921682</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.0123232063</internalNodes>
          <leafValues>0.259347171 -0.063672848</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.00608388241</internalNodes>
          <leafValues>0.247641087 -0.0675156415</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.0740660429</internalNodes>
          <leafValues>0.445601195 -0.0410690196</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.166034952</internalNodes>
          <leafValues>-0.94991082 0.0212902762</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.00478213094</internalNodes>
          <leafValues>0.118493713 -0.134352446</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.0878771767</internalNodes>
          <leafValues>-0.393261552 0.0401302613</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.67749035</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 534 -1.04192567</internalNodes>
          <leafValues>0.339024752 -0.51639235</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.00206596358</internalNodes>
          <leafValues>0.220745534 -0.416071981</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.0124043655</internalNodes>
          <leafValues>0.285894603 -0.198611408</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.00333227543</internalNodes>
          <leafValues>-0.31066668 0.208990663</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.0191668272</internalNodes>
          <leafValues>0.163676992 -0.292988658</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.0131047238</internalNodes>
          <leafValues>0.251355052 -0.163343728</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.0035872024</internalNodes>
          <leafValues>0.272041887 -0.125926927</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.0101235602</internalNodes>
          <leafValues>0.208445668 -0.163062528</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.00464522978</internalNodes>
          <leafValues>0.296256512 -0.106142551</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00454364112</internalNodes>
          <leafValues>0.337182313 -0.0865590498</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.00356819318</internalNodes>
          <leafValues>-0.156175062 0.239408046</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.00458509568</internalNodes>
          <leafValues>0.222421348 -0.125164375</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.122578308</internalNodes>
          <leafValues>0.0563632511 -0.500464499</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.181780666</internalNodes>
          <leafValues>-0.0700472295 0.453634113</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0105752032</internalNodes>
          <leafValues>-0.66592294 0.0455270857</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.128959432</internalNodes>
          <leafValues>-0.508671761 0.0446948074</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.0239119343</internalNodes>
          <leafValues>0.225358501 -0.135824934</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0711602867</internalNodes>
          <leafValues>-0.580033362 0.0456512235</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0810401738</internalNodes>
          <leafValues>0.286747009 -0.0922796503</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.03831999</internalNodes>
          <leafValues>-0.0445821919 0.548442781</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.00138784735</internalNodes>
          <leafValues>0.152098507 -0.165055454</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.0643454045</internalNodes>
          <leafValues>-0.0614023246 0.406905681</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.176493287</internalNodes>
          <leafValues>-0.393137515 0.0627952516</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.253079653</internalNodes>
          <leafValues>-0.769083321 0.0262643341</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.281706184</internalNodes>
          <leafValues>0.331391543 -0.0896374509</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.0164248925</internalNodes>
          <leafValues>-0.0860417187 0.298063248</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.00257664616</internalNodes>
          <leafValues>-0.0414563939 0.49975273</leafValues></_>
        <_>
          <internalNodes>0 -1 561 0.0560499802</internalNodes>
          <leafValues>0.0443300828 -0.509493768</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.00216938462</internalNodes>
          <leafValues>-0.247866437 0.100020379</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.0181329679</internalNodes>
          <leafValues>0.0575425588 -0.399932444</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.016903121</internalNodes>
          <leafValues>-0.488878995 0.0383440964</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.0367979333</internalNodes>
          <leafValues>0.194829941 -0.109114878</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.000544075679</internalNodes>
          <leafValues>0.229172021 -0.0888321772</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.0533620827</internalNodes>
          <leafValues>-0.529187799 0.0396171659</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.133800358</internalNodes>
          <leafValues>-0.265256375 0.0803118348</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.00159998541</internalNodes>
          <leafValues>0.222932398 -0.0969785005</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.00658870302</internalNodes>
          <leafValues>0.183639571 -0.118546553</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.0289794691</internalNodes>
          <leafValues>-0.499081612 0.0442814007</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.0154084694</internalNodes>
          <leafValues>0.0608395077 -0.350571036</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.0186995547</internalNodes>
          <leafValues>0.0431573577 -0.480009943</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.00147748028</internalNodes>
          <leafValues>-0.0788659155 0.24032627</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.00663111592</internalNodes>
          <leafValues>0.0604802929 -0.330634803</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.00694950391</internalNodes>
          <leafValues>-0.315368652 0.0601889603</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.0743265301</internalNodes>
          <leafValues>-0.186498985 0.105993882</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.127517283</internalNodes>
          <leafValues>0.0657562017 -0.31213519</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00726668909</internalNodes>
          <leafValues>0.267265081 -0.0757732615</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0017628537</internalNodes>
          <leafValues>-0.122882932 0.174216852</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.00259505375</internalNodes>
          <leafValues>0.185733318 -0.107243031</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0214693882</internalNodes>
          <leafValues>0.370453238 -0.0504911132</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.00137427542</internalNodes>
          <leafValues>-0.188030243 0.0995834395</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.119964495</internalNodes>
          <leafValues>-0.305101097 0.053822346</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.00263046008</internalNodes>
          <leafValues>0.161114037 -0.117043838</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.010820087</internalNodes>
          <leafValues>0.268578559 -0.0728515983</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.0089346515</internalNodes>
          <leafValues>0.040293403 -0.434316128</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0114324735</internalNodes>
          <leafValues>-0.607082307 0.0256139971</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.124492355</internalNodes>
          <leafValues>0.0543338992 -0.300087482</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.0147679849</internalNodes>
          <leafValues>0.209051788 -0.0824648589</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.00167216151</internalNodes>
          <leafValues>-0.0921937376 0.186905712</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.000417971809</internalNodes>
          <leafValues>-0.106282115 0.168245643</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.00106411101</internalNodes>
          <leafValues>0.120024972 -0.136489525</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.64485633</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 594 -0.848528206</internalNodes>
          <leafValues>0.403943658 -0.479489207</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.190758377</internalNodes>
          <leafValues>0.233340561 -0.3474195</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0294198543</internalNodes>
          <leafValues>0.191203356 -0.379918754</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.00984539464</internalNodes>
          <leafValues>-0.390584677 0.142744184</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.309829921</internalNodes>
          <leafValues>0.369938463 -0.126816779</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.00110693998</internalNodes>
          <leafValues>0.291379303 -0.12773405</leafValues></_>
        <_>
          <internalNodes>0 -1 600 0.161406502</internalNodes>
          <leafValues>0.0756509602 -0.446213156</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.107846349</internalNodes>
          <leafValues>0.223080054 -0.156692147</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.112842649</internalNodes>
          <leafValues>-0.36975652 0.10943383</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.000967796484</internalNodes>
          <leafValues>-0.187552139 0.186756492</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.00165492878</internalNodes>
          <leafValues>0.263589889 -0.125574827</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0286251418</internalNodes>
          <leafValues>-0.074567914 0.363128871</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.00408026669</internalNodes>
          <leafValues>-0.112884641 0.258184701</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.189775631</internalNodes>
          <leafValues>0.0440202504 -0.756542265</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0479864404</internalNodes>
          <leafValues>-0.639760137 0.0384108536</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0479046069</internalNodes>
          <leafValues>-0.848061383 0.0284090787</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.408835232</internalNodes>
          <leafValues>0.206390768 -0.144373834</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.108954042</internalNodes>
          <leafValues>-0.0509457961 0.544987559</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0250202827</internalNodes>
          <leafValues>0.632544875 -0.0387241505</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.0287693813</internalNodes>
          <leafValues>-0.0522696972 0.47737959</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.00220618513</internalNodes>
          <leafValues>-0.0974037573 0.279185444</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.00888618082</internalNodes>
          <leafValues>0.349278271 -0.0752967596</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.00216256105</internalNodes>
          <leafValues>-0.132668957 0.223901242</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.00437328778</internalNodes>
          <leafValues>-0.134118527 0.202064171</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.00352615351</internalNodes>
          <leafValues>-0.141688436 0.158741698</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0301918201</internalNodes>
          <leafValues>-0.623165905 0.0395941176</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.257058561</internalNodes>
          <leafValues>0.255526692 -0.0988811553</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.00798431505</internalNodes>
          <leafValues>-0.868606448 0.0288502797</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.00261716475</internalNodes>
          <leafValues>0.17619884 -0.142823413</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.114607461</internalNodes>
          <leafValues>0.0701921657 -0.420284092</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.138901517</internalNodes>
          <leafValues>0.0492579974 -0.52159673</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.166799754</internalNodes>
          <leafValues>-0.568662167 0.045447547</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.0161122419</internalNodes>
          <leafValues>-0.166637719 0.141671881</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.00171069498</internalNodes>
          <leafValues>-0.0744633079 0.330284566</leafValues></_>
        <_>
          <internalNodes>0 -1 628 0.00615535211</internalNodes>
          <leafValues>0.0597524233 -0.34136036</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.0139164627</internalNodes>
          <leafValues>-0.0861751288 0.237222999</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.0053733401</internalNodes>
          <leafValues>-0.153484315 0.135892779</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.205206558</internalNodes>
          <leafValues>-0.508786559 0.0416464433</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.00386861758</internalNodes>
          <leafValues>0.10441152 -0.19033502</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.0408772677</internalNodes>
          <leafValues>0.137145162 -0.151555017</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.00115062646</internalNodes>
          <leafValues>-0.137879401 0.156773806</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.00822676718</internalNodes>
          <leafValues>0.0506689064 -0.398579329</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.123588592</internalNodes>
          <leafValues>0.0621916652 -0.318031698</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0110401306</internalNodes>
          <leafValues>0.218405679 -0.103287116</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.000932616764</internalNodes>
          <leafValues>-0.346496552 0.0578314662</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.0195947178</internalNodes>
          <leafValues>0.330678463 -0.0633780062</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.103923172</internalNodes>
          <leafValues>0.0331020206 -0.647229552</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.0113896383</internalNodes>
          <leafValues>-0.0994029343 0.186544031</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.00207054545</internalNodes>
          <leafValues>0.131390199 -0.145501077</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.000940486323</internalNodes>
          <leafValues>-0.127088517 0.162969977</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.0162793212</internalNodes>
          <leafValues>0.0572143793 -0.323595732</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.00385229941</internalNodes>
          <leafValues>0.116891399 -0.173132643</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.00469967443</internalNodes>
          <leafValues>-0.0572635569 0.342933476</leafValues></_>
        <_>
          <internalNodes>0 -1 647 -0.0245173927</internalNodes>
          <leafValues>-0.972164392 0.0211847294</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.00413170084</internalNodes>
          <leafValues>-0.516933203 0.0287361201</leafValues></_>
        <_>
          <internalNodes>0 -1 649 -0.240476161</internalNodes>
          <leafValues>-0.52305305 0.0310163107</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.0471720845</internalNodes>
          <leafValues>-0.350394666 0.0513317995</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0401783884</internalNodes>
          <leafValues>-0.612324715 0.0277305525</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0149159208</internalNodes>
          <leafValues>0.0289621484 -0.554491818</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.0132122822</internalNodes>
          <leafValues>0.0359923057 -0.436987072</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.54477096</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 654 -1.16417885</internalNodes>
          <leafValues>0.459550083 -0.406791747</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.0539519116</internalNodes>
          <leafValues>0.327245533 -0.325955003</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.0169476531</internalNodes>
          <leafValues>0.293986291 -0.317136616</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.0204256549</internalNodes>
          <leafValues>0.22484684 -0.314323127</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.0130250584</internalNodes>
          <leafValues>0.184798211 -0.36681363</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0359457359</internalNodes>
          <leafValues>-0.0586594753 0.770771027</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.00759804808</internalNodes>
          <leafValues>-0.115331993 0.307822526</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.00303253205</internalNodes>
          <leafValues>-0.143604651 0.336711824</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.0152629949</internalNodes>
          <leafValues>0.098992385 -0.425099194</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.000727303326</internalNodes>
          <leafValues>-0.134116217 0.226880208</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.00260244752</internalNodes>
          <leafValues>0.210527897 -0.135555714</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.00237722136</internalNodes>
          <leafValues>0.052072268 -0.586870193</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.00523115415</internalNodes>
          <leafValues>0.221624851 -0.12531814</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.0130505888</internalNodes>
          <leafValues>-0.110598922 0.300086409</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.00309273298</internalNodes>
          <leafValues>0.310598254 -0.0951378345</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.0105870925</internalNodes>
          <leafValues>-0.15617539 0.20168753</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.000815304869</internalNodes>
          <leafValues>-0.171797857 0.162694618</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.00740373787</internalNodes>
          <leafValues>0.407634467 -0.0696340278</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.0121939126</internalNodes>
          <leafValues>0.0665147901 -0.396209329</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.1767551</internalNodes>
          <leafValues>0.0292628892 -0.743948638</leafValues></_>
        <_>
          <internalNodes>0 -1 674 0.00154435728</internalNodes>
          <leafValues>-0.147236943 0.149320081</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.00294058607</internalNodes>
          <leafValues>0.376691818 -0.119800717</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.00730066281</internalNodes>
          <leafValues>0.0566657148 -0.425247967</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.00926533435</internalNodes>
          <leafValues>-0.0772485882 0.284620166</leafValues></_>
        <_>
          <internalNodes>0 -1 678 0.00196156139</internalNodes>
          <leafValues>0.0515341088 -0.450024545</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00245428178</internalNodes>
          <leafValues>-0.100662179 0.232506856</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0370537005</internalNodes>
          <leafValues>-0.288828254 0.0874409527</leafValues></_>
        <_>
          <internalNodes>0 -1 681 0.024413649</internalNodes>
          <leafValues>0.0649131909 -0.366791755</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.000130016444</internalNodes>
          <leafValues>0.0853706002 -0.265619814</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.00500000175</internalNodes>
          <leafValues>-0.108916223 0.194731072</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.0117498105</internalNodes>
          <leafValues>-0.0596775822 0.382588416</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.00137126003</internalNodes>
          <leafValues>-0.149726063 0.157280087</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.00255599245</internalNodes>
          <leafValues>0.172699481 -0.130210698</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0137621313</internalNodes>
          <leafValues>-0.436986268 0.0504094362</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0159857273</internalNodes>
          <leafValues>0.129692331 -0.180763856</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.0326141044</internalNodes>
          <leafValues>-0.0463922098 0.469587564</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.00104258291</internalNodes>
          <leafValues>-0.115859762 0.185241714</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.0941419825</internalNodes>
          <leafValues>0.0648922548 -0.347293317</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.00489507429</internalNodes>
          <leafValues>0.245851994 -0.11708118</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.0624733344</internalNodes>
          <leafValues>-0.390533179 0.0629633889</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.00249305903</internalNodes>
          <leafValues>-0.166133523 0.124875024</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.0266596116</internalNodes>
          <leafValues>-0.0397350341 0.520944536</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.204279989</internalNodes>
          <leafValues>-0.0164445117 1</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.324358642</internalNodes>
          <leafValues>-0.416901529 0.0557073243</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.0582159981</internalNodes>
          <leafValues>0.23796767 -0.104276307</leafValues></_>
        <_>
          <internalNodes>0 -1 699 0.000832710473</internalNodes>
          <leafValues>0.217832059 -0.102630764</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.0148231257</internalNodes>
          <leafValues>-0.346757501 0.0675583631</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0725205913</internalNodes>
          <leafValues>0.0505936146 -0.414239943</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.269198537</internalNodes>
          <leafValues>-0.726397514 0.0281494148</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0194970146</internalNodes>
          <leafValues>0.334234059 -0.0733320788</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.0128641268</internalNodes>
          <leafValues>-0.621649206 0.0335453711</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0380585194</internalNodes>
          <leafValues>-0.701357961 0.0247462336</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.204032242</internalNodes>
          <leafValues>0.203860447 -0.107403241</leafValues></_>
        <_>
          <internalNodes>0 -1 707 0.133620918</internalNodes>
          <leafValues>0.0590667315 -0.425614536</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.0843367279</internalNodes>
          <leafValues>-0.0442220308 0.543956101</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.00418858184</internalNodes>
          <leafValues>0.0336915366 -0.609117329</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.00464668032</internalNodes>
          <leafValues>0.0986376256 -0.189180776</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.00569383521</internalNodes>
          <leafValues>-0.464550465 0.0393142477</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.0962507278</internalNodes>
          <leafValues>0.0531009175 -0.320625752</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.121704146</internalNodes>
          <leafValues>0.0504108928 -0.361159414</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.6516217</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 714 -0.149823397</internalNodes>
          <leafValues>0.293708414 -0.499485582</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0232876912</internalNodes>
          <leafValues>0.300478041 -0.280191183</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.00917154551</internalNodes>
          <leafValues>0.190640301 -0.488990694</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.0101097329</internalNodes>
          <leafValues>-0.467648804 0.155983567</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.0105959736</internalNodes>
          <leafValues>0.281475365 -0.210405514</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.00102113304</internalNodes>
          <leafValues>0.381434292 -0.131098658</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.256971598</internalNodes>
          <leafValues>0.401240736 -0.0963405371</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.0153935561</internalNodes>
          <leafValues>0.242848143 -0.182647839</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.00579096144</internalNodes>
          <leafValues>-0.0719835907 0.51872021</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.0748072714</internalNodes>
          <leafValues>0.111265242 -0.31572485</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.00145416101</internalNodes>
          <leafValues>-0.418473125 0.0836616904</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.339588434</internalNodes>
          <leafValues>-0.482029915 0.0660998821</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.00200893404</internalNodes>
          <leafValues>0.205636531 -0.158617347</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.0017284638</internalNodes>
          <leafValues>-0.239931077 0.130639255</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.00666211545</internalNodes>
          <leafValues>-0.0843170211 0.356804758</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.00194193027</internalNodes>
          <leafValues>-0.125422299 0.227947995</leafValues></_>
        <_>
          <internalNodes>0 -1 730 -0.0321764313</internalNodes>
          <leafValues>-0.752318203 0.037059281</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.0029652419</internalNodes>
          <leafValues>0.242532313 -0.138144284</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.0943977982</internalNodes>
          <leafValues>-0.121463701 0.231889322</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.0260144062</internalNodes>
          <leafValues>0.318226188 -0.0818640292</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.0208465941</internalNodes>
          <leafValues>-0.0558111891 0.436627656</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00719720591</internalNodes>
          <leafValues>0.120883472 -0.23288922</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.00755376741</internalNodes>
          <leafValues>-0.104133412 0.254397511</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.0478482768</internalNodes>
          <leafValues>-0.608334303 0.0484247655</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.261179566</internalNodes>
          <leafValues>0.29839766 -0.106398389</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.00143525936</internalNodes>
          <leafValues>0.128818288 -0.193493888</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.111886717</internalNodes>
          <leafValues>-0.869730175 0.0269867498</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.035199374</internalNodes>
          <leafValues>-0.0514673628 0.61009568</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.0151733039</internalNodes>
          <leafValues>-0.481764883 0.0568323582</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.000378680648</internalNodes>
          <leafValues>0.0887450203 -0.281549305</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0122734765</internalNodes>
          <leafValues>-0.56224525 0.0426192097</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.0172403492</internalNodes>
          <leafValues>0.0522802807 -0.426597804</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.0185647495</internalNodes>
          <leafValues>-0.0700225607 0.359617591</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.00250104861</internalNodes>
          <leafValues>-0.0818164572 0.300144702</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0136267217</internalNodes>
          <leafValues>0.216828972 -0.116780281</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.247810766</internalNodes>
          <leafValues>-0.666703939 0.0362211131</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.0661249459</internalNodes>
          <leafValues>-0.393586278 0.0536678545</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.00330293505</internalNodes>
          <leafValues>0.167600572 -0.129151866</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.265960455</internalNodes>
          <leafValues>-0.610400915 0.0377526842</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.0033823587</internalNodes>
          <leafValues>0.206295088 -0.11510358</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.0164246336</internalNodes>
          <leafValues>-0.623438716 0.0404947512</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.00299352827</internalNodes>
          <leafValues>0.0550386719 -0.3761774</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.0140441004</internalNodes>
          <leafValues>-0.885062695 0.0224133246</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.00230316957</internalNodes>
          <leafValues>0.297899634 -0.0780752823</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.0103026517</internalNodes>
          <leafValues>0.288588345 -0.0792353973</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.0826251209</internalNodes>
          <leafValues>0.0651302636 -0.336403668</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.00668277591</internalNodes>
          <leafValues>0.138128176 -0.175981775</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.0105540827</internalNodes>
          <leafValues>0.324697405 -0.0791170448</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.0013406754</internalNodes>
          <leafValues>-0.0998695418 0.224148095</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.00185405649</internalNodes>
          <leafValues>0.205991656 -0.102859929</leafValues></_>
        <_>
          <internalNodes>0 -1 764 0.00601430703</internalNodes>
          <leafValues>0.0640011579 -0.338362902</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.00134076108</internalNodes>
          <leafValues>0.207047373 -0.108980007</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.00274289539</internalNodes>
          <leafValues>0.158960417 -0.139387876</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.00154973404</internalNodes>
          <leafValues>-0.116755359 0.208878189</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.0735540316</internalNodes>
          <leafValues>-0.468398958 0.046293065</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.00362750888</internalNodes>
          <leafValues>0.197856829 -0.121304177</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.0335175954</internalNodes>
          <leafValues>0.243114695 -0.088462308</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.00605169963</internalNodes>
          <leafValues>0.15417996 -0.145358175</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.00720764138</internalNodes>
          <leafValues>-0.484066695 0.0447473191</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.0679818317</internalNodes>
          <leafValues>0.0653059706 -0.295876712</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 1 6 -1.0</_><_>7 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 9 -1.0</_><_>8 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 3 -1.0</_><_>1 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 4 9 -1.0</_><_>6 3 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 15 -1.0</_><_>12 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 3 -1.0</_><_>11 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 5 3 -1.0</_><_>3 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>8 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 9 -1.0</_><_>6 6 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 2 -1.0</_><_>5 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 2 -1.0</_><_>9 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 2 8 -1.0</_><_>12 1 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 3 -1.0</_><_>5 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 3 -1.0</_><_>2 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 8 -1.0</_><_>1 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 9 3 -1.0</_><_>2 9 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 11 -1.0</_><_>14 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 5 3 -1.0</_><_>8 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 10 2 -1.0</_><_>5 8 5 1 2.0</_><_>10 9 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 10 6 -1.0</_><_>6 1 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 4 4 -1.0</_><_>5 10 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 8 2 -1.0</_><_>3 6 4 1 2.0</_><_>7 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 8 -1.0</_><_>7 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 2 -1.0</_><_>3 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 11 12 -1.0</_><_>1 4 11 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>7 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 8 -1.0</_><_>6 7 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 8 -1.0</_><_>2 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>4 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 3 -1.0</_><_>1 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 12 -1.0</_><_>13 2 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 5 2 -1.0</_><_>9 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 4 2 -1.0</_><_>11 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 6 -1.0</_><_>11 2 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 5 3 -1.0</_><_>8 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 1 2 -1.0</_><_>10 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 11 -1.0</_><_>0 0 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 5 4 -1.0</_><_>11 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 3 -1.0</_><_>5 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 10 -1.0</_><_>8 4 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 10 -1.0</_><_>12 0 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 2 -1.0</_><_>1 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 1 2 -1.0</_><_>7 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 9 -1.0</_><_>4 1 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 10 -1.0</_><_>2 6 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 8 -1.0</_><_>4 4 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 3 -1.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 9 -1.0</_><_>7 6 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 4 -1.0</_><_>12 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>1 7 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 3 -1.0</_><_>4 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 11 2 -1.0</_><_>3 0 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 7 3 -1.0</_><_>1 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 10 -1.0</_><_>0 3 15 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 1 6 -1.0</_><_>12 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 4 -1.0</_><_>10 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 12 -1.0</_><_>2 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 2 -1.0</_><_>2 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 3 3 -1.0</_><_>14 12 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 13 -1.0</_><_>2 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 10 -1.0</_><_>3 1 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 2 -1.0</_><_>7 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 6 -1.0</_><_>1 3 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 1 -1.0</_><_>11 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 2 -1.0</_><_>8 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 12 3 3 -1.0</_><_>9 13 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 1 6 -1.0</_><_>8 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 4 -1.0</_><_>1 3 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 2 -1.0</_><_>4 9 4 1 2.0</_><_>8 10 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 14 -1.0</_><_>2 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 12 -1.0</_><_>11 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 6 6 -1.0</_><_>3 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 2 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 1 6 -1.0</_><_>3 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 10 -1.0</_><_>2 0 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 16 4 -1.0</_><_>0 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>6 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 3 -1.0</_><_>7 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 4 -1.0</_><_>8 2 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 6 -1.0</_><_>0 0 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 13 6 -1.0</_><_>1 5 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>4 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 5 3 -1.0</_><_>10 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 8 -1.0</_><_>8 4 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 11 6 -1.0</_><_>5 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 2 -1.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 6 -1.0</_><_>9 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 6 2 -1.0</_><_>5 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 15 -1.0</_><_>1 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 3 -1.0</_><_>3 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>1 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 8 -1.0</_><_>13 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 3 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>7 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 14 10 2 -1.0</_><_>6 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 6 -1.0</_><_>4 5 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>7 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 5 6 -1.0</_><_>9 4 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>6 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 9 -1.0</_><_>5 6 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 3 -1.0</_><_>4 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 10 -1.0</_><_>2 0 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 1 3 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 4 -1.0</_><_>7 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 6 -1.0</_><_>2 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 7 -1.0</_><_>1 8 7 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 2 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 2 6 -1.0</_><_>9 3 1 3 2.0</_><_>10 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 10 -1.0</_><_>12 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 15 -1.0</_><_>1 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 3 -1.0</_><_>3 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 16 10 -1.0</_><_>0 1 8 5 2.0</_><_>8 6 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 8 -1.0</_><_>11 3 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 3 12 -1.0</_><_>0 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 2 2 -1.0</_><_>3 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 2 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 12 3 -1.0</_><_>0 13 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 8 3 -1.0</_><_>7 1 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 4 -1.0</_><_>13 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 4 -1.0</_><_>4 5 1 2 2.0</_><_>5 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 9 4 -1.0</_><_>4 12 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 4 -1.0</_><_>10 3 1 2 2.0</_><_>11 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 1 -1.0</_><_>6 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 5 -1.0</_><_>5 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 3 -1.0</_><_>11 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 12 -1.0</_><_>10 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 4 10 -1.0</_><_>4 1 2 5 2.0</_><_>6 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 5 -1.0</_><_>5 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 8 2 -1.0</_><_>1 14 4 1 2.0</_><_>5 15 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 4 -1.0</_><_>15 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 9 -1.0</_><_>13 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 6 -1.0</_><_>4 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 10 -1.0</_><_>11 5 1 5 2.0</_><_>12 10 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 7 6 -1.0</_><_>6 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 6 -1.0</_><_>4 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 6 -1.0</_><_>9 5 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>7 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 4 -1.0</_><_>3 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 2 -1.0</_><_>14 3 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 1 4 -1.0</_><_>5 1 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 13 3 -1.0</_><_>1 1 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 9 -1.0</_><_>7 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 15 -1.0</_><_>0 5 15 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 4 -1.0</_><_>12 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 9 -1.0</_><_>0 4 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 1 -1.0</_><_>6 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 6 -1.0</_><_>14 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 9 3 -1.0</_><_>6 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 1 3 -1.0</_><_>9 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>7 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 6 -1.0</_><_>9 10 3 3 2.0</_><_>12 13 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 3 -1.0</_><_>2 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 6 -1.0</_><_>3 9 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 3 -1.0</_><_>11 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 3 1 -1.0</_><_>5 14 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 3 -1.0</_><_>4 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 5 -1.0</_><_>7 1 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 2 -1.0</_><_>9 8 2 1 2.0</_><_>11 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 6 -1.0</_><_>3 5 5 3 2.0</_><_>8 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 3 -1.0</_><_>9 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>12 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 6 6 -1.0</_><_>2 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>7 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 9 -1.0</_><_>5 4 8 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 9 -1.0</_><_>12 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 1 2 -1.0</_><_>13 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 7 -1.0</_><_>4 5 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 3 -1.0</_><_>9 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 5 15 -1.0</_><_>1 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 16 -1.0</_><_>5 0 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 6 3 -1.0</_><_>1 11 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 6 3 -1.0</_><_>0 13 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 13 6 -1.0</_><_>2 10 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 3 -1.0</_><_>1 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 10 -1.0</_><_>3 1 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 3 -1.0</_><_>3 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 3 -1.0</_><_>15 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 11 -1.0</_><_>3 2 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 9 -1.0</_><_>0 5 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 12 6 -1.0</_><_>8 3 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 8 2 -1.0</_><_>6 1 4 1 2.0</_><_>10 2 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 12 -1.0</_><_>2 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 5 -1.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 6 -1.0</_><_>3 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 3 -1.0</_><_>4 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 3 -1.0</_><_>4 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 2 -1.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 7 -1.0</_><_>12 4 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 5 3 -1.0</_><_>7 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 6 -1.0</_><_>4 5 6 3 2.0</_><_>10 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 5 -1.0</_><_>1 7 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 5 6 -1.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 6 -1.0</_><_>6 7 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 3 12 -1.0</_><_>12 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 6 7 -1.0</_><_>5 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 10 8 -1.0</_><_>4 2 5 4 2.0</_><_>9 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 4 1 -1.0</_><_>0 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 4 6 -1.0</_><_>1 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 7 -1.0</_><_>0 9 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 2 3 -1.0</_><_>12 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 3 -1.0</_><_>13 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 15 -1.0</_><_>0 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 2 -1.0</_><_>10 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 6 -1.0</_><_>6 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 3 -1.0</_><_>1 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 4 -1.0</_><_>11 5 1 2 2.0</_><_>12 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 13 2 -1.0</_><_>2 14 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 13 3 -1.0</_><_>1 14 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 13 8 -1.0</_><_>0 8 13 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>2 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 2 -1.0</_><_>12 6 2 1 2.0</_><_>14 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 2 -1.0</_><_>11 6 2 1 2.0</_><_>13 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 8 -1.0</_><_>4 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 13 6 -1.0</_><_>2 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 3 -1.0</_><_>0 1 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 1 -1.0</_><_>10 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 4 -1.0</_><_>0 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 2 5 -1.0</_><_>4 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 1 2 -1.0</_><_>8 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 4 -1.0</_><_>12 2 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 10 15 -1.0</_><_>1 6 10 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 4 -1.0</_><_>10 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 9 -1.0</_><_>12 1 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 2 -1.0</_><_>12 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 2 -1.0</_><_>10 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 7 -1.0</_><_>2 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 10 2 -1.0</_><_>3 13 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 7 -1.0</_><_>5 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 7 -1.0</_><_>3 2 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 8 -1.0</_><_>4 5 5 4 2.0</_><_>9 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 3 -1.0</_><_>10 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 4 -1.0</_><_>8 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 10 -1.0</_><_>2 3 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 3 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 6 -1.0</_><_>7 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 3 -1.0</_><_>4 7 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 11 4 4 -1.0</_><_>12 11 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 5 -1.0</_><_>11 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 6 -1.0</_><_>3 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 13 -1.0</_><_>12 2 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 2 -1.0</_><_>1 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 6 -1.0</_><_>0 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 3 -1.0</_><_>2 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 5 3 -1.0</_><_>2 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 3 -1.0</_><_>4 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 3 -1.0</_><_>13 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 12 -1.0</_><_>11 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 6 -1.0</_><_>4 8 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 6 -1.0</_><_>4 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 3 -1.0</_><_>0 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 12 -1.0</_><_>6 8 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 8 8 -1.0</_><_>2 2 4 4 2.0</_><_>6 6 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 1 2 -1.0</_><_>10 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 11 8 -1.0</_><_>5 5 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 10 -1.0</_><_>3 6 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 11 10 -1.0</_><_>0 6 11 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 3 3 -1.0</_><_>3 12 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 2 -1.0</_><_>0 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 5 4 -1.0</_><_>1 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 2 4 -1.0</_><_>10 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 14 -1.0</_><_>14 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 3 -1.0</_><_>10 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 1 2 -1.0</_><_>10 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 5 -1.0</_><_>5 7 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 15 -1.0</_><_>1 5 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 1 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 2 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 6 -1.0</_><_>3 8 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 5 -1.0</_><_>2 8 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 9 6 -1.0</_><_>4 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 1 3 -1.0</_><_>5 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 12 -1.0</_><_>12 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 12 -1.0</_><_>0 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 3 -1.0</_><_>3 8 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 4 1 3 2.0</_><_>13 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 2 2 -1.0</_><_>5 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 12 -1.0</_><_>11 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 12 -1.0</_><_>11 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 13 -1.0</_><_>2 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 5 -1.0</_><_>9 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 6 -1.0</_><_>6 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 3 -1.0</_><_>7 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 6 -1.0</_><_>3 4 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 13 1 2 -1.0</_><_>15 13 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 6 -1.0</_><_>0 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 10 -1.0</_><_>10 4 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 1 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 6 7 -1.0</_><_>1 3 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 4 -1.0</_><_>5 7 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 4 -1.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 3 2.0</_><_>8 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 3 -1.0</_><_>8 6 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 1 4 -1.0</_><_>0 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 3 -1.0</_><_>9 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>11 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 12 2 -1.0</_><_>0 14 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 6 4 -1.0</_><_>4 11 3 2 2.0</_><_>7 13 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 6 -1.0</_><_>10 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 2 -1.0</_><_>4 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 1 -1.0</_><_>6 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 9 -1.0</_><_>0 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 12 -1.0</_><_>12 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 2 -1.0</_><_>0 2 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 5 2 -1.0</_><_>6 10 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 1 6 -1.0</_><_>6 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 8 -1.0</_><_>4 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 8 -1.0</_><_>2 2 1 4 2.0</_><_>3 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 2 -1.0</_><_>15 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 4 -1.0</_><_>14 12 1 2 2.0</_><_>15 14 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 14 6 -1.0</_><_>1 10 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 15 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 6 -1.0</_><_>5 7 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>3 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 6 -1.0</_><_>12 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 3 5 -1.0</_><_>5 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 3 -1.0</_><_>3 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 3 -1.0</_><_>6 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 13 -1.0</_><_>12 1 2 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 3 -1.0</_><_>11 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>1 6 6 3 2.0</_><_>7 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 14 6 -1.0</_><_>1 10 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 1 -1.0</_><_>7 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 1 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 3 -1.0</_><_>6 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 12 2 -1.0</_><_>4 14 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 9 -1.0</_><_>2 4 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 15 -1.0</_><_>1 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 6 2 -1.0</_><_>2 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 7 -1.0</_><_>2 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 2 -1.0</_><_>4 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 13 4 3 -1.0</_><_>11 14 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 5 10 -1.0</_><_>10 0 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 3 -1.0</_><_>9 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 13 -1.0</_><_>14 0 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 1 -1.0</_><_>7 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 6 3 -1.0</_><_>4 3 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 12 -1.0</_><_>2 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 11 4 2 -1.0</_><_>12 11 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 1 4 -1.0</_><_>8 1 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 15 -1.0</_><_>11 0 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 10 -1.0</_><_>2 2 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 4 2 -1.0</_><_>0 7 2 1 2.0</_><_>2 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 4 -1.0</_><_>0 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 3 -1.0</_><_>8 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 4 -1.0</_><_>11 6 2 2 2.0</_><_>13 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 4 -1.0</_><_>7 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 3 -1.0</_><_>7 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 5 6 -1.0</_><_>8 12 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 4 -1.0</_><_>15 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 3 -1.0</_><_>1 9 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 12 6 -1.0</_><_>1 9 12 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>3 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 6 -1.0</_><_>4 6 4 3 2.0</_><_>8 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 6 -1.0</_><_>4 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 3 -1.0</_><_>0 1 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 3 -1.0</_><_>4 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>8 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 1 2 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 7 -1.0</_><_>12 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 12 -1.0</_><_>0 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 4 -1.0</_><_>5 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 3 -1.0</_><_>7 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 10 -1.0</_><_>0 0 1 5 2.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 3 -1.0</_><_>4 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 5 -1.0</_><_>9 9 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 12 -1.0</_><_>13 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 13 6 -1.0</_><_>2 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>2 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 4 -1.0</_><_>7 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 6 -1.0</_><_>11 2 1 3 2.0</_><_>12 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 2 -1.0</_><_>9 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 2 2 -1.0</_><_>0 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 4 2 -1.0</_><_>0 13 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 12 -1.0</_><_>0 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 2 -1.0</_><_>2 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 3 -1.0</_><_>1 1 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 4 -1.0</_><_>9 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 16 -1.0</_><_>3 0 5 16 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 8 -1.0</_><_>13 2 1 4 2.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 3 -1.0</_><_>3 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 4 3 -1.0</_><_>0 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 12 6 -1.0</_><_>0 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 8 1 -1.0</_><_>6 5 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 3 -1.0</_><_>6 3 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 8 -1.0</_><_>6 1 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 14 4 -1.0</_><_>2 10 7 2 2.0</_><_>9 12 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 12 -1.0</_><_>4 0 6 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 6 -1.0</_><_>0 2 16 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 1 2 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 2 -1.0</_><_>6 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 1 4 2.0</_><_>1 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 12 -1.0</_><_>10 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 2 2 -1.0</_><_>8 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 4 -1.0</_><_>14 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 2 3 -1.0</_><_>12 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 6 3 -1.0</_><_>7 11 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 1 -1.0</_><_>5 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 9 6 -1.0</_><_>8 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 11 -1.0</_><_>4 2 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 6 8 -1.0</_><_>9 2 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 5 -1.0</_><_>8 7 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 5 -1.0</_><_>2 3 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 4 -1.0</_><_>12 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 6 -1.0</_><_>13 4 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 6 -1.0</_><_>3 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 9 6 -1.0</_><_>7 4 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 1 4 -1.0</_><_>0 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 10 -1.0</_><_>11 3 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 9 -1.0</_><_>12 4 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 15 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 6 -1.0</_><_>6 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 3 -1.0</_><_>9 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 14 10 -1.0</_><_>2 5 7 5 2.0</_><_>9 10 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 11 3 -1.0</_><_>2 7 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 6 1 -1.0</_><_>3 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 3 -1.0</_><_>0 12 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 8 -1.0</_><_>3 5 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 1 -1.0</_><_>5 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 6 6 -1.0</_><_>5 9 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 3 4 -1.0</_><_>7 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 5 -1.0</_><_>8 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 4 -1.0</_><_>12 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 10 12 -1.0</_><_>6 0 5 6 2.0</_><_>11 6 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 11 6 -1.0</_><_>1 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 4 -1.0</_><_>2 0 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 6 4 -1.0</_><_>8 2 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 14 4 -1.0</_><_>2 9 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 8 3 -1.0</_><_>7 12 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 3 -1.0</_><_>4 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 3 3 -1.0</_><_>3 2 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 9 3 -1.0</_><_>0 2 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 12 6 -1.0</_><_>0 11 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 3 -1.0</_><_>9 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 1 3 -1.0</_><_>12 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 10 4 -1.0</_><_>2 12 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 2 -1.0</_><_>7 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>7 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 9 -1.0</_><_>0 2 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 6 -1.0</_><_>6 6 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 10 10 -1.0</_><_>1 5 5 5 2.0</_><_>6 10 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 1 2 -1.0</_><_>11 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 1 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 2 4 -1.0</_><_>6 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 10 4 -1.0</_><_>1 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 5 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 10 -1.0</_><_>1 6 15 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 13 6 -1.0</_><_>1 9 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 2 3 -1.0</_><_>6 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 3 -1.0</_><_>2 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 4 6 -1.0</_><_>8 0 2 3 2.0</_><_>10 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>10 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 1 6 -1.0</_><_>12 3 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 3 -1.0</_><_>1 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 10 6 -1.0</_><_>5 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 14 6 -1.0</_><_>2 5 7 3 2.0</_><_>9 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 3 12 -1.0</_><_>11 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 2 -1.0</_><_>5 6 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 2 -1.0</_><_>10 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 13 3 -1.0</_><_>2 1 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>9 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 16 -1.0</_><_>0 0 1 16 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 7 -1.0</_><_>4 4 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 4 -1.0</_><_>7 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 6 -1.0</_><_>3 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 1 2 2.0</_><_>5 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 13 3 -1.0</_><_>3 14 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 12 6 -1.0</_><_>2 11 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 2 6 -1.0</_><_>4 2 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 6 -1.0</_><_>5 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 10 -1.0</_><_>10 1 3 5 2.0</_><_>13 6 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 9 -1.0</_><_>12 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 6 6 -1.0</_><_>7 10 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 9 -1.0</_><_>11 6 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 4 -1.0</_><_>4 8 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 14 -1.0</_><_>14 2 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 3 3 -1.0</_><_>7 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 0 1 6 2.0</_><_>1 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 2 -1.0</_><_>0 1 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>0 6 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 6 -1.0</_><_>3 9 5 3 2.0</_><_>8 12 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 6 -1.0</_><_>7 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 12 -1.0</_><_>2 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>8 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 1 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 7 -1.0</_><_>12 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 2 -1.0</_><_>6 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 4 3 -1.0</_><_>0 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 7 -1.0</_><_>2 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 6 2 -1.0</_><_>5 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 12 1 3 -1.0</_><_>15 13 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 4 -1.0</_><_>13 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 2 -1.0</_><_>8 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 1 -1.0</_><_>5 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 6 -1.0</_><_>2 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 1 -1.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 4 4 -1.0</_><_>6 2 2 2 2.0</_><_>8 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 14 3 -1.0</_><_>0 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>7 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 2 -1.0</_><_>7 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 11 1 3 -1.0</_><_>15 12 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 7 4 -1.0</_><_>6 12 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 12 11 -1.0</_><_>1 3 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>12 3 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 9 -1.0</_><_>2 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 6 1 -1.0</_><_>8 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 4 -1.0</_><_>9 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 15 -1.0</_><_>0 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 1 3 -1.0</_><_>4 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 1 15 -1.0</_><_>3 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 8 2 -1.0</_><_>2 9 4 1 2.0</_><_>6 10 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 10 4 -1.0</_><_>2 3 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 8 -1.0</_><_>6 0 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 4 5 -1.0</_><_>4 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 4 10 -1.0</_><_>10 0 2 5 2.0</_><_>12 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 4 -1.0</_><_>1 8 7 2 2.0</_><_>8 10 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 16 10 -1.0</_><_>0 3 8 5 2.0</_><_>8 8 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 4 -1.0</_><_>3 1 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 6 -1.0</_><_>2 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 5 6 -1.0</_><_>0 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 3 -1.0</_><_>15 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 5 3 -1.0</_><_>2 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 7 6 -1.0</_><_>7 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 5 8 -1.0</_><_>2 4 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 8 -1.0</_><_>5 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 1 -1.0</_><_>6 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 7 -1.0</_><_>12 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 7 -1.0</_><_>0 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 2 -1.0</_><_>9 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 1 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>0 6 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 6 -1.0</_><_>3 4 1 3 2.0</_><_>4 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 6 -1.0</_><_>6 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 8 -1.0</_><_>4 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 9 -1.0</_><_>3 8 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 2 -1.0</_><_>9 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 1 5 2.0</_><_>1 10 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>8 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 2 -1.0</_><_>4 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 9 6 -1.0</_><_>5 5 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 1 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>6 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 6 -1.0</_><_>14 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 12 -1.0</_><_>7 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>8 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 1 -1.0</_><_>7 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 3 -1.0</_><_>9 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 1 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 10 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 5 2 -1.0</_><_>10 9 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 9 -1.0</_><_>0 5 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 4 -1.0</_><_>0 8 8 2 2.0</_><_>8 10 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 9 -1.0</_><_>6 6 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>4 3 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 5 -1.0</_><_>3 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 8 -1.0</_><_>3 0 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 5 3 -1.0</_><_>1 14 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 5 3 -1.0</_><_>11 1 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 3 2 -1.0</_><_>4 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 6 -1.0</_><_>7 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 4 -1.0</_><_>3 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 2 -1.0</_><_>6 9 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 2 -1.0</_><_>7 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 11 -1.0</_><_>11 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 3 4 -1.0</_><_>8 10 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 11 3 3 -1.0</_><_>13 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 6 -1.0</_><_>10 9 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 12 -1.0</_><_>1 1 1 6 2.0</_><_>2 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 3 -1.0</_><_>0 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 9 7 -1.0</_><_>3 6 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 6 4 -1.0</_><_>7 12 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 3 -1.0</_><_>4 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 11 -1.0</_><_>13 4 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 10 2 -1.0</_><_>2 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
