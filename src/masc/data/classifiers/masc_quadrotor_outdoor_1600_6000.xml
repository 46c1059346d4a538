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
  <stageNum>30</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 0.228175431</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 -0.385425597</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 0.190365076</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 0.213003203</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 0.170052156</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 -0.527103186</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 -0.277934879</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 7 0.135913372</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.0475358404</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 0.254256368</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 10 -0.354227185</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 11 0.0823776424</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.08496237</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 12 -0.576872587</internalNodes>
          <leafValues>0.927562058 -0.776145101</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.0111634508</internalNodes>
          <leafValues>0.627889693 -0.565628052</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.239349559</internalNodes>
          <leafValues>0.793193161 -0.266492158</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.00804468617</internalNodes>
          <leafValues>0.636916995 -0.162770823</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00498352014</internalNodes>
          <leafValues>-0.142040715 0.663540781</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.00592744024</internalNodes>
          <leafValues>0.33298704 -0.287212729</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0849930048</internalNodes>
          <leafValues>-0.561048627 0.176220432</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.00108569977</internalNodes>
          <leafValues>-0.234250814 0.38872087</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.0147547331</internalNodes>
          <leafValues>-0.121816151 0.610205889</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.0010457302</internalNodes>
          <leafValues>-0.265227616 0.295174062</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.99543095</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 -0.296704978</internalNodes>
          <leafValues>0.913059115 -0.790144563</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.24305743</internalNodes>
          <leafValues>0.845769703 -0.311728299</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.00254571554</internalNodes>
          <leafValues>0.482852131 -0.287129939</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.00725486455</internalNodes>
          <leafValues>-0.22534588 0.655660212</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0061072493</internalNodes>
          <leafValues>0.617759764 -0.175787225</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.0348770954</internalNodes>
          <leafValues>0.344327003 -0.278148651</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.00323639205</internalNodes>
          <leafValues>0.40864259 -0.206995174</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00975162722</internalNodes>
          <leafValues>-0.138568029 0.577778637</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00455402397</internalNodes>
          <leafValues>0.377248228 -0.218742609</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00347123481</internalNodes>
          <leafValues>0.38044861 -0.208083123</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.0224880576</internalNodes>
          <leafValues>-0.112970501 0.549582601</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0155184381</internalNodes>
          <leafValues>0.449146986 -0.120009854</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.000392897113</internalNodes>
          <leafValues>0.144665584 -0.408814043</leafValues></_>
        <_>
          <internalNodes>0 -1 35 0.00237912266</internalNodes>
          <leafValues>-0.250965148 0.238307506</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.88848698</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 -0.598643601</internalNodes>
          <leafValues>0.85141778 -0.731572211</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.0745100752</internalNodes>
          <leafValues>0.761568844 -0.332672</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.00243473658</internalNodes>
          <leafValues>-0.454696834 0.347964793</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.263850361</internalNodes>
          <leafValues>0.630036294 -0.186240926</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.000947567401</internalNodes>
          <leafValues>-0.335386634 0.253999293</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.00989963859</internalNodes>
          <leafValues>-0.171959132 0.557751894</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.00917768478</internalNodes>
          <leafValues>0.539853036 -0.192518175</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.00511219399</internalNodes>
          <leafValues>-0.14399828 0.445214301</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00723179895</internalNodes>
          <leafValues>0.484494269 -0.208223343</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.000931318966</internalNodes>
          <leafValues>0.265804559 -0.235416502</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.0105710756</internalNodes>
          <leafValues>-0.128055036 0.48962459</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.00561506394</internalNodes>
          <leafValues>-0.425234407 0.144326642</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0047427481</internalNodes>
          <leafValues>0.375308931 -0.143597931</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0966670662</internalNodes>
          <leafValues>-0.873304129 0.0643351823</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.00254971767</internalNodes>
          <leafValues>-0.155924842 0.305021673</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.0038633768</internalNodes>
          <leafValues>-0.340817243 0.137687311</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.00842572749</internalNodes>
          <leafValues>0.365533561 -0.1263825</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00439893734</internalNodes>
          <leafValues>0.3660658 -0.116345279</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.000935731921</internalNodes>
          <leafValues>0.277525753 -0.171881855</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.67625189</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 55 -0.107202038</internalNodes>
          <leafValues>0.756627381 -0.758458138</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.181174576</internalNodes>
          <leafValues>0.679799557 -0.392004102</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00216639787</internalNodes>
          <leafValues>-0.226835161 0.372931123</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.107620008</internalNodes>
          <leafValues>0.140030652 -0.529105365</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -1.31159759</internalNodes>
          <leafValues>0.70488286 -0.105590254</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.000657019904</internalNodes>
          <leafValues>-0.124377616 0.4112643</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.00167312683</internalNodes>
          <leafValues>0.220543429 -0.254240513</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.00236829231</internalNodes>
          <leafValues>0.0740659609 -0.762017906</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.00250190217</internalNodes>
          <leafValues>0.372462809 -0.165609002</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.000858679996</internalNodes>
          <leafValues>-0.268556923 0.198093936</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.00563909253</internalNodes>
          <leafValues>-0.151769638 0.358192086</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.0116519574</internalNodes>
          <leafValues>0.397639275 -0.137665302</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.000719224219</internalNodes>
          <leafValues>0.242413655 -0.230248809</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.0550684333</internalNodes>
          <leafValues>-0.407224536 0.12778981</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.0174369421</internalNodes>
          <leafValues>0.0523860566 -0.811159074</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.014654329</internalNodes>
          <leafValues>-0.128740519 0.357849479</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0214648657</internalNodes>
          <leafValues>-0.922418416 0.0513583273</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00238480326</internalNodes>
          <leafValues>-0.156367689 0.270860672</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.000841289642</internalNodes>
          <leafValues>-0.15357849 0.260806561</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00735966349</internalNodes>
          <leafValues>0.503000259 -0.0887923986</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.000912564225</internalNodes>
          <leafValues>0.151462629 -0.253139317</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0159857199</internalNodes>
          <leafValues>-0.686133444 0.057750769</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.65326893</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 77 -1.00697708</internalNodes>
          <leafValues>0.775563598 -0.644178331</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0706571937</internalNodes>
          <leafValues>0.56607151 -0.37583074</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.00153611694</internalNodes>
          <leafValues>-0.296159804 0.310539484</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.0766761899</internalNodes>
          <leafValues>0.449716389 -0.194595978</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.00477906037</internalNodes>
          <leafValues>0.402771741 -0.172922</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0171706676</internalNodes>
          <leafValues>0.131054312 -0.539933622</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00692043733</internalNodes>
          <leafValues>-0.164204925 0.380627841</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0186969265</internalNodes>
          <leafValues>0.427500516 -0.217857182</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.00150593009</internalNodes>
          <leafValues>-0.147699177 0.368863732</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.105993748</internalNodes>
          <leafValues>-0.667394698 0.0868156031</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00687158434</internalNodes>
          <leafValues>-0.145750597 0.440854996</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.0020407273</internalNodes>
          <leafValues>-0.184296578 0.341102928</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.00179162272</internalNodes>
          <leafValues>0.313702762 -0.147080198</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.00471627153</internalNodes>
          <leafValues>-0.219514832 0.257208616</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.00493356306</internalNodes>
          <leafValues>-0.336639136 0.146060959</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.119286716</internalNodes>
          <leafValues>0.109748192 -0.442745537</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0352782682</internalNodes>
          <leafValues>-0.425487429 0.118453346</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.0609539449</internalNodes>
          <leafValues>-0.589099884 0.0680809915</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.2697846</internalNodes>
          <leafValues>0.0473526716 -0.799128652</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00273911888</internalNodes>
          <leafValues>0.0618021712 -0.582267165</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.0174400806</internalNodes>
          <leafValues>0.216177002 -0.21687296</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00451617874</internalNodes>
          <leafValues>0.413803816 -0.109019607</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.1011011</internalNodes>
          <leafValues>-0.454638243 0.0891588256</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0336918123</internalNodes>
          <leafValues>0.402212411 -0.133796483</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.0139242448</internalNodes>
          <leafValues>0.0860653669 -0.433842033</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00575993676</internalNodes>
          <leafValues>-0.0890379921 0.464492679</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00913879089</internalNodes>
          <leafValues>0.423339963 -0.0829823017</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.66362679</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 104 -1.09727716</internalNodes>
          <leafValues>0.72653532 -0.551451206</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0460835621</internalNodes>
          <leafValues>0.278031915 -0.587449789</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.00185346697</internalNodes>
          <leafValues>-0.420046777 0.321293771</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.00260467408</internalNodes>
          <leafValues>0.249387845 -0.276110739</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.00376649504</internalNodes>
          <leafValues>0.268958956 -0.210830405</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.244567648</internalNodes>
          <leafValues>-0.795173287 0.0605743676</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.00355404941</internalNodes>
          <leafValues>0.298127204 -0.181464285</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.00186717114</internalNodes>
          <leafValues>0.312123984 -0.149502277</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.00292622205</internalNodes>
          <leafValues>0.295966357 -0.151561782</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.00124954851</internalNodes>
          <leafValues>-0.139644429 0.316518158</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0329576656</internalNodes>
          <leafValues>0.18681173 -0.24608314</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.00570174307</internalNodes>
          <leafValues>-0.185306966 0.247383162</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.000650186557</internalNodes>
          <leafValues>-0.153943107 0.219682857</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.00257727038</internalNodes>
          <leafValues>-0.126801461 0.264753759</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.00209465646</internalNodes>
          <leafValues>0.161858752 -0.226018921</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.0496358499</internalNodes>
          <leafValues>0.0975122824 -0.380063266</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.00443961192</internalNodes>
          <leafValues>-0.155707195 0.295012921</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.144621044</internalNodes>
          <leafValues>-0.906188369 0.044066824</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00712864101</internalNodes>
          <leafValues>0.203961894 -0.163528621</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.00164637214</internalNodes>
          <leafValues>0.264730036 -0.136521578</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.0527858287</internalNodes>
          <leafValues>0.0757022202 -0.415677637</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0699539483</internalNodes>
          <leafValues>-0.332945347 0.0961012617</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.0187428761</internalNodes>
          <leafValues>-0.343337595 0.0934573188</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.0819176883</internalNodes>
          <leafValues>-0.4607189 0.0741351023</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.0191072654</internalNodes>
          <leafValues>-0.0756558478 0.461339295</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0217549391</internalNodes>
          <leafValues>-0.0568065196 0.54752475</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00469049998</internalNodes>
          <leafValues>0.146382317 -0.277493685</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0757744759</internalNodes>
          <leafValues>-0.901665211 0.0354807563</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.00131287111</internalNodes>
          <leafValues>-0.139776424 0.215350643</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00316204596</internalNodes>
          <leafValues>-0.0971567184 0.277728409</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.00188843091</internalNodes>
          <leafValues>0.289242655 -0.154935986</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0779593661</internalNodes>
          <leafValues>0.0736854821 -0.417076886</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.0292327162</internalNodes>
          <leafValues>0.197150141 -0.14427343</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.0180127565</internalNodes>
          <leafValues>0.0495584458 -0.546734631</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.138590306</internalNodes>
          <leafValues>0.0634867772 -0.431142211</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.199136913</internalNodes>
          <leafValues>-0.722269118 0.0346321352</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.0018745627</internalNodes>
          <leafValues>0.164492354 -0.157149017</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0493028462</internalNodes>
          <leafValues>-0.0567117818 0.467550337</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0107736737</internalNodes>
          <leafValues>-0.662271321 0.0427352041</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.0695602</internalNodes>
          <leafValues>0.384279966 -0.0705578104</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.000130311906</internalNodes>
          <leafValues>0.106677324 -0.231962353</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.53912127</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 145 -0.941445827</internalNodes>
          <leafValues>0.650918782 -0.50889045</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.00954042189</internalNodes>
          <leafValues>0.473168015 -0.252132356</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0711665973</internalNodes>
          <leafValues>0.435148358 -0.232043594</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00102515658</internalNodes>
          <leafValues>0.20810543 -0.408327967</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00215478684</internalNodes>
          <leafValues>0.203472883 -0.314636171</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.00627078256</internalNodes>
          <leafValues>0.136414468 -0.393881589</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.0533097759</internalNodes>
          <leafValues>0.471335083 -0.108531207</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.00488122506</internalNodes>
          <leafValues>-0.136655226 0.316342711</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0320521966</internalNodes>
          <leafValues>-0.422410637 0.106933855</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00671340991</internalNodes>
          <leafValues>-0.752658308 0.0493514352</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.0240657963</internalNodes>
          <leafValues>0.074372828 -0.453702152</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.00971843954</internalNodes>
          <leafValues>-0.118757077 0.328224212</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0112573402</internalNodes>
          <leafValues>-0.126165926 0.288303971</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.0123024397</internalNodes>
          <leafValues>-0.403229713 0.0853836834</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.105155021</internalNodes>
          <leafValues>-0.377986938 0.0943529308</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0137350298</internalNodes>
          <leafValues>0.274929762 -0.17281875</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.00400540093</internalNodes>
          <leafValues>-0.135947168 0.265370727</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.030839419</internalNodes>
          <leafValues>-0.634627402 0.0641230419</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.00832974724</internalNodes>
          <leafValues>-0.0986209139 0.401890516</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.000683577382</internalNodes>
          <leafValues>-0.438502371 0.0751190335</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0277122185</internalNodes>
          <leafValues>-0.385340303 0.0797584504</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.0808713585</internalNodes>
          <leafValues>0.102456324 -0.40235287</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.00170126301</internalNodes>
          <leafValues>0.251954138 -0.118533604</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0250441693</internalNodes>
          <leafValues>-0.466848582 0.062215209</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.00404324941</internalNodes>
          <leafValues>-0.115508929 0.249758571</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.00144913921</internalNodes>
          <leafValues>0.0940600634 -0.315831095</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00117940945</internalNodes>
          <leafValues>0.277293622 -0.0940311849</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.549901724</internalNodes>
          <leafValues>0.0353266895 -0.799047828</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.113357842</internalNodes>
          <leafValues>-0.808359206 0.0272604637</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.0560917035</internalNodes>
          <leafValues>0.0417229198 -0.573272407</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.116816312</internalNodes>
          <leafValues>-0.556155026 0.0447422415</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00405772496</internalNodes>
          <leafValues>0.26143685 -0.103765398</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.0422703102</internalNodes>
          <leafValues>-0.451175243 0.0580525361</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.0116229551</internalNodes>
          <leafValues>-0.0687021762 0.410204649</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.109787464</internalNodes>
          <leafValues>0.0740808249 -0.359772116</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.0086867176</internalNodes>
          <leafValues>-0.144316003 0.196838006</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0388306975</internalNodes>
          <leafValues>-0.380938321 0.0667633861</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0126201622</internalNodes>
          <leafValues>0.321595848 -0.0762811154</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.0738166422</internalNodes>
          <leafValues>-0.739136815 0.0359518118</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.119540796</internalNodes>
          <leafValues>-0.902235329 0.020176677</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.000773552107</internalNodes>
          <leafValues>0.294445515 -0.0875919908</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0133480225</internalNodes>
          <leafValues>0.112260334 -0.22674197</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.274491251</internalNodes>
          <leafValues>-0.886830926 0.0278320462</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00388372224</internalNodes>
          <leafValues>-0.28979975 0.0735811442</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.00352471415</internalNodes>
          <leafValues>0.26759544 -0.0958498493</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.044045426</internalNodes>
          <leafValues>-0.932852805 0.0255837366</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.0943003446</internalNodes>
          <leafValues>0.0439729095 -0.417316884</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0105268592</internalNodes>
          <leafValues>0.192287385 -0.150011271</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.032557182</internalNodes>
          <leafValues>0.0390076451 -0.606338203</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.0019896559</internalNodes>
          <leafValues>-0.0901606306 0.240748286</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>56</maxWeakCount>
      <stageThreshold>-1.52712357</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 195 -0.358746767</internalNodes>
          <leafValues>0.513353109 -0.587278903</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0286633</internalNodes>
          <leafValues>0.253285319 -0.46671322</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.102481648</internalNodes>
          <leafValues>0.210227147 -0.408165962</leafValues></_>
        <_>
          <internalNodes>0 -1 198 0.0112457108</internalNodes>
          <leafValues>-0.274631679 0.246510983</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.000726048194</internalNodes>
          <leafValues>0.153749853 -0.369421571</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.0237461887</internalNodes>
          <leafValues>0.0847803131 -0.432197809</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.00423490349</internalNodes>
          <leafValues>-0.126096442 0.283022076</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0114929024</internalNodes>
          <leafValues>0.400128543 -0.121459037</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.211008549</internalNodes>
          <leafValues>-0.148402125 0.2515755</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.000356467208</internalNodes>
          <leafValues>0.199217692 -0.18298088</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.0144721568</internalNodes>
          <leafValues>0.457713157 -0.0750536174</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00257005636</internalNodes>
          <leafValues>-0.287947148 0.123125844</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0243960768</internalNodes>
          <leafValues>0.139120311 -0.304252535</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.003872626</internalNodes>
          <leafValues>0.501567364 -0.0692347065</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.156895474</internalNodes>
          <leafValues>-0.762023807 0.0436024033</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.00689110812</internalNodes>
          <leafValues>0.09938737 -0.288940132</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.535005808</internalNodes>
          <leafValues>0.336796284 -0.0855444893</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.0360376798</internalNodes>
          <leafValues>0.466400921 -0.0626589432</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.128899992</internalNodes>
          <leafValues>0.062564835 -0.459566176</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.238488585</internalNodes>
          <leafValues>-0.627948463 0.040844366</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.158737183</internalNodes>
          <leafValues>-0.831401825 0.0276272763</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.154610455</internalNodes>
          <leafValues>0.0698684528 -0.348935306</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0121055432</internalNodes>
          <leafValues>-0.626945257 0.0388297699</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.00508825528</internalNodes>
          <leafValues>0.186685622 -0.132420629</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0200832393</internalNodes>
          <leafValues>-0.0456787646 0.547351241</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.0279673021</internalNodes>
          <leafValues>0.095066987 -0.292540342</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.127787977</internalNodes>
          <leafValues>0.0634237379 -0.410143375</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0789314657</internalNodes>
          <leafValues>-0.309633762 0.072622776</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.047101289</internalNodes>
          <leafValues>0.0585443079 -0.403569221</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00436926913</internalNodes>
          <leafValues>0.215935573 -0.123002477</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0035703741</internalNodes>
          <leafValues>-0.10728585 0.221848652</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00752236415</internalNodes>
          <leafValues>0.240369156 -0.113002069</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.0160290077</internalNodes>
          <leafValues>-0.538913488 0.0448663086</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00177071081</internalNodes>
          <leafValues>0.203293905 -0.1136958</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.000726642786</internalNodes>
          <leafValues>0.0980330035 -0.217770144</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00341949984</internalNodes>
          <leafValues>0.242507502 -0.0869122595</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.00675647892</internalNodes>
          <leafValues>-0.118323147 0.227567688</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0286738314</internalNodes>
          <leafValues>-0.0785009116 0.282471418</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.0189899486</internalNodes>
          <leafValues>-0.36844793 0.056900572</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.0553879403</internalNodes>
          <leafValues>-0.682471216 0.0278755743</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.00180739816</internalNodes>
          <leafValues>-0.468592882 0.0369855538</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0462085754</internalNodes>
          <leafValues>-0.680010855 0.0264158696</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.121415526</internalNodes>
          <leafValues>-0.249730721 0.0840490386</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.0154431127</internalNodes>
          <leafValues>-0.0859125331 0.268191755</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.0257408042</internalNodes>
          <leafValues>0.245101348 -0.0803109705</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.0876192749</internalNodes>
          <leafValues>0.158737719 -0.175802827</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.000852989033</internalNodes>
          <leafValues>-0.206082299 0.107007183</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.00148615451</internalNodes>
          <leafValues>0.0416486003 -0.518693566</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.144488588</internalNodes>
          <leafValues>0.0330285206 -0.528350532</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.128031686</internalNodes>
          <leafValues>0.0391945876 -0.470480978</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.00116316811</internalNodes>
          <leafValues>0.0553350151 -0.340896636</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0210650545</internalNodes>
          <leafValues>0.224695966 -0.0913932696</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.0020510524</internalNodes>
          <leafValues>-0.0668611526 0.269244403</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.00110850844</internalNodes>
          <leafValues>0.179644108 -0.0947670862</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0145350546</internalNodes>
          <leafValues>0.0883383602 -0.206874281</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.60110724</internalNodes>
          <leafValues>0.0296575129 -0.595827937</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 20 -->
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-1.38770068</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 251 -0.0490098558</internalNodes>
          <leafValues>0.396524101 -0.407886386</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.491837084</internalNodes>
          <leafValues>0.337324798 -0.340201259</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00146237598</internalNodes>
          <leafValues>0.200416729 -0.467606008</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.0043500755</internalNodes>
          <leafValues>-0.320673555 0.179838017</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00189637789</internalNodes>
          <leafValues>-0.325869292 0.164220691</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.000531806902</internalNodes>
          <leafValues>0.343852967 -0.136310413</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.018552959</internalNodes>
          <leafValues>0.122963965 -0.300973654</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0316416584</internalNodes>
          <leafValues>-0.08663176 0.44705537</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.0211333111</internalNodes>
          <leafValues>-0.432526886 0.0816030055</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.11909616</internalNodes>
          <leafValues>0.0557110608 -0.535405159</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0921818838</internalNodes>
          <leafValues>-0.644286215 0.0432011373</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.210370898</internalNodes>
          <leafValues>-0.732837737 0.0381827317</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.0180193111</internalNodes>
          <leafValues>0.0687354729 -0.460933059</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.00698156096</internalNodes>
          <leafValues>0.215896159 -0.157355502</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00517339818</internalNodes>
          <leafValues>-0.114787459 0.271891326</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.0474786013</internalNodes>
          <leafValues>0.0500768125 -0.530281663</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00454408955</internalNodes>
          <leafValues>-0.181728944 0.141728908</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.00437181257</internalNodes>
          <leafValues>-0.0956875905 0.247385964</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.063480705</internalNodes>
          <leafValues>0.391130775 -0.0896582752</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.0462892763</internalNodes>
          <leafValues>-0.772907257 0.0348339267</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0199603252</internalNodes>
          <leafValues>-0.723495007 0.0235460643</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.00208783965</internalNodes>
          <leafValues>0.0845758915 -0.250012815</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.309677184</internalNodes>
          <leafValues>-0.532123506 0.0408983044</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.000742230273</internalNodes>
          <leafValues>0.164408937 -0.120408423</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0489934571</internalNodes>
          <leafValues>-0.568858922 0.0341747515</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.0627633631</internalNodes>
          <leafValues>-0.496282697 0.0353471525</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.00240761833</internalNodes>
          <leafValues>-0.197230473 0.118912555</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0933167338</internalNodes>
          <leafValues>-0.0895149484 0.21803157</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.0106363874</internalNodes>
          <leafValues>0.0736485943 -0.330637157</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.00706873182</internalNodes>
          <leafValues>0.0552934892 -0.350647062</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00636959821</internalNodes>
          <leafValues>-0.636912942 0.0283500571</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.000675274408</internalNodes>
          <leafValues>0.0571757443 -0.300292075</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0150431171</internalNodes>
          <leafValues>0.0365471207 -0.454479545</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.0353180319</internalNodes>
          <leafValues>-0.484725982 0.0332338661</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0118319215</internalNodes>
          <leafValues>-0.096811682 0.189909831</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.0108161122</internalNodes>
          <leafValues>0.0669635311 -0.3537485</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.00480747921</internalNodes>
          <leafValues>-0.0701263845 0.302062064</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.00102077378</internalNodes>
          <leafValues>0.205659509 -0.0912163779</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.000995141454</internalNodes>
          <leafValues>-0.0930802152 0.22774449</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.199723139</internalNodes>
          <leafValues>0.132684022 -0.130079567</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.067471914</internalNodes>
          <leafValues>-0.396924287 0.0468867682</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.00272754929</internalNodes>
          <leafValues>-0.0846767724 0.212926865</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.00708314963</internalNodes>
          <leafValues>-0.44170928 0.0441788621</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.0899569988</internalNodes>
          <leafValues>0.070624873 -0.256374538</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.0151315778</internalNodes>
          <leafValues>0.0878100321 -0.188485444</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.000939596212</internalNodes>
          <leafValues>-0.0730433241 0.219877362</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.021603018</internalNodes>
          <leafValues>-0.288155437 0.0606829077</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00819772854</internalNodes>
          <leafValues>0.0599630848 -0.274791807</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.0401696488</internalNodes>
          <leafValues>0.273850232 -0.060171444</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.00687380694</internalNodes>
          <leafValues>0.0462414958 -0.375024498</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.323899686</internalNodes>
          <leafValues>0.0435091741 -0.392882586</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.116043694</internalNodes>
          <leafValues>-0.407311141 0.0437466837</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.123754762</internalNodes>
          <leafValues>0.0462731235 -0.387977839</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.00182358176</internalNodes>
          <leafValues>-0.109801367 0.166861713</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.00167967461</internalNodes>
          <leafValues>-0.118774198 0.161132127</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.00720149837</internalNodes>
          <leafValues>0.0612177774 -0.312141478</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.0013388748</internalNodes>
          <leafValues>-0.390417397 0.0406076238</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00712525845</internalNodes>
          <leafValues>-0.506413281 0.0293135364</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.239814684</internalNodes>
          <leafValues>0.0340951867 -0.435562819</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.00102911098</internalNodes>
          <leafValues>0.0864128321 -0.176900268</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0181294326</internalNodes>
          <leafValues>0.423740119 -0.0391957909</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.000937830308</internalNodes>
          <leafValues>0.155137211 -0.111496739</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.00146902283</internalNodes>
          <leafValues>-0.305500656 0.0556634292</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.0916655958</internalNodes>
          <leafValues>-0.754003406 0.0183080081</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.0416629761</internalNodes>
          <leafValues>0.0712002516 -0.201110974</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.10148342</internalNodes>
          <leafValues>-0.365487278 0.0489812307</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.00284169405</internalNodes>
          <leafValues>-0.10032554 0.160681173</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.00388023257</internalNodes>
          <leafValues>0.292981505 -0.0594307221</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.0179828964</internalNodes>
          <leafValues>0.0229068678 -0.710975647</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.156235576</internalNodes>
          <leafValues>-0.356674969 0.0374116376</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.00337620219</internalNodes>
          <leafValues>-0.101557359 0.153278396</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0881104991</internalNodes>
          <leafValues>-0.615876377 0.0235840473</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.0733746737</internalNodes>
          <leafValues>0.05516202 -0.265351534</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.00532927783</internalNodes>
          <leafValues>0.0231605079 -0.63879317</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0818312019</internalNodes>
          <leafValues>-0.705289185 0.0163424164</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.00238752272</internalNodes>
          <leafValues>-0.0607798137 0.262344331</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 21 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.43922341</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 327 -0.808069706</internalNodes>
          <leafValues>0.393152773 -0.454349488</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0156211182</internalNodes>
          <leafValues>0.275089532 -0.253555119</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.00348946312</internalNodes>
          <leafValues>0.192185804 -0.324377</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00124982861</internalNodes>
          <leafValues>0.221988812 -0.258962065</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.00373074226</internalNodes>
          <leafValues>-0.222482279 0.190096751</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.0320200399</internalNodes>
          <leafValues>0.143932983 -0.293303341</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.00337400287</internalNodes>
          <leafValues>-0.238960177 0.160899386</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.00175737264</internalNodes>
          <leafValues>0.259803265 -0.14137055</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.00231951918</internalNodes>
          <leafValues>0.187864929 -0.167672768</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.070936434</internalNodes>
          <leafValues>0.603922069 -0.0504704043</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.165757686</internalNodes>
          <leafValues>0.0449329354 -0.600753725</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.318844199</internalNodes>
          <leafValues>-0.741730928 0.0282778759</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.00367624266</internalNodes>
          <leafValues>-0.274233341 0.0872053355</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.163216278</internalNodes>
          <leafValues>-0.579702139 0.036475189</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.00968784653</internalNodes>
          <leafValues>-0.0943730921 0.244327933</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.130508363</internalNodes>
          <leafValues>0.0450464375 -0.520960748</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.0400220901</internalNodes>
          <leafValues>-0.249652758 0.0899886265</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.000663229963</internalNodes>
          <leafValues>0.154953584 -0.125890151</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.187965274</internalNodes>
          <leafValues>-0.837004185 0.0216373559</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.113922372</internalNodes>
          <leafValues>0.0347701646 -0.455649793</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00221333513</internalNodes>
          <leafValues>0.326975554 -0.0601539873</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.0255169868</internalNodes>
          <leafValues>0.052778583 -0.421641916</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0122044925</internalNodes>
          <leafValues>-0.415638804 0.0467689931</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.0416952558</internalNodes>
          <leafValues>0.0411781147 -0.416697234</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.102623209</internalNodes>
          <leafValues>-0.655725956 0.0270730145</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00266261399</internalNodes>
          <leafValues>0.479281247 -0.0418794639</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.014386462</internalNodes>
          <leafValues>-0.451706946 0.0398065597</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0138920369</internalNodes>
          <leafValues>-0.641724527 0.0218654294</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.00276949257</internalNodes>
          <leafValues>0.150264308 -0.100921914</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00591843016</internalNodes>
          <leafValues>0.206045479 -0.0855565444</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.00104472775</internalNodes>
          <leafValues>-0.108608134 0.181904107</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0358443782</internalNodes>
          <leafValues>0.205797791 -0.0752347484</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.343857586</internalNodes>
          <leafValues>-0.768057764 0.024264494</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.00291226385</internalNodes>
          <leafValues>-0.0913668498 0.186399996</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.00770535786</internalNodes>
          <leafValues>-0.544010937 0.0299789533</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.0204989426</internalNodes>
          <leafValues>-0.0767536983 0.212906986</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.0197873451</internalNodes>
          <leafValues>-0.570729852 0.0295468532</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.00463060196</internalNodes>
          <leafValues>0.0990649089 -0.182191491</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.0164650418</internalNodes>
          <leafValues>-0.135023117 0.180314213</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.393487215</internalNodes>
          <leafValues>0.0427936986 -0.444877505</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.426190853</internalNodes>
          <leafValues>0.543705344 -0.0321467444</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.017874686</internalNodes>
          <leafValues>0.223036155 -0.0769004896</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.0314226151</internalNodes>
          <leafValues>-0.706061423 0.025002908</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0241870228</internalNodes>
          <leafValues>-0.0394055247 0.447204471</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.038463179</internalNodes>
          <leafValues>0.0605213121 -0.293242216</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.0229658224</internalNodes>
          <leafValues>0.0288289096 -0.522592723</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.00059854344</internalNodes>
          <leafValues>-0.180386692 0.0915810913</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0027462882</internalNodes>
          <leafValues>0.160784334 -0.104272947</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.0179440752</internalNodes>
          <leafValues>0.0944589749 -0.192366734</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.00998508744</internalNodes>
          <leafValues>-0.533771276 0.031566292</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0203909464</internalNodes>
          <leafValues>-0.522248805 0.0283524841</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.000956960779</internalNodes>
          <leafValues>0.155624628 -0.119964629</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.0402638242</internalNodes>
          <leafValues>-0.0551351905 0.286616564</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.0257921182</internalNodes>
          <leafValues>-0.049296584 0.333537012</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0172878839</internalNodes>
          <leafValues>0.181658655 -0.0855810866</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.00548786763</internalNodes>
          <leafValues>-0.608961165 0.02612409</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.0118515063</internalNodes>
          <leafValues>0.0540078022 -0.2618303</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0249193683</internalNodes>
          <leafValues>-0.666242838 0.0202900432</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.38301602</internalNodes>
          <leafValues>-0.994339406 0.0110612372</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.0138326213</internalNodes>
          <leafValues>-0.0511426032 0.302052528</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.0272900499</internalNodes>
          <leafValues>0.0293663591 -0.512166262</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00129650231</internalNodes>
          <leafValues>0.103528924 -0.147482648</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0421697348</internalNodes>
          <leafValues>0.0454775803 -0.300572634</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0465829968</internalNodes>
          <leafValues>0.186107889 -0.080253914</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.131987363</internalNodes>
          <leafValues>-0.500436485 0.0312971063</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.00614484819</internalNodes>
          <leafValues>0.0464342199 -0.286361486</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.236816108</internalNodes>
          <leafValues>0.585944474 -0.024174951</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0053511369</internalNodes>
          <leafValues>-0.0937107429 0.139524847</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.0332370922</internalNodes>
          <leafValues>0.0830759779 -0.1852642</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.0022689919</internalNodes>
          <leafValues>0.0257295072 -0.512722492</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.029747624</internalNodes>
          <leafValues>0.0214233175 -0.556409001</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.123660028</internalNodes>
          <leafValues>0.017150959 -0.664457142</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.00505858008</internalNodes>
          <leafValues>0.162393868 -0.0909733176</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.0254542381</internalNodes>
          <leafValues>0.0162926037 -0.855137527</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.405905783</internalNodes>
          <leafValues>0.0110922772 -0.867934823</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.00274020666</internalNodes>
          <leafValues>-0.877547801 0.0109838266</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.170793027</internalNodes>
          <leafValues>-0.512924194 0.0226320699</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.00127070223</internalNodes>
          <leafValues>-0.0862102956 0.154062495</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.00278647104</internalNodes>
          <leafValues>0.065510273 -0.230861142</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.00157092221</internalNodes>
          <leafValues>0.183052823 -0.0692164749</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 22 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.41782296</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 407 -0.959783435</internalNodes>
          <leafValues>0.360759497 -0.325095057</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.00356886955</internalNodes>
          <leafValues>-0.364508361 0.215501904</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.177561134</internalNodes>
          <leafValues>0.384555757 -0.174746856</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.00214924337</internalNodes>
          <leafValues>0.164555445 -0.328485966</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.0103994012</internalNodes>
          <leafValues>0.163283348 -0.249628752</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00193680194</internalNodes>
          <leafValues>-0.124421954 0.311827868</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.000977187417</internalNodes>
          <leafValues>-0.237542406 0.160364971</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0259129573</internalNodes>
          <leafValues>0.162626013 -0.174785063</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0153756682</internalNodes>
          <leafValues>0.151346624 -0.164770544</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.267882466</internalNodes>
          <leafValues>-0.613795221 0.0393764861</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.0189680923</internalNodes>
          <leafValues>-0.440035284 0.0518476814</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.00190577866</internalNodes>
          <leafValues>0.212705091 -0.115941882</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00206330139</internalNodes>
          <leafValues>0.108514823 -0.258513242</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0013163978</internalNodes>
          <leafValues>-0.102450751 0.224544361</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.00639497023</internalNodes>
          <leafValues>0.196839124 -0.131802991</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.015003955</internalNodes>
          <leafValues>-0.390292436 0.055240348</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.00197494333</internalNodes>
          <leafValues>-0.102791846 0.201136708</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00104639097</internalNodes>
          <leafValues>0.0944458842 -0.225021526</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00816065818</internalNodes>
          <leafValues>-0.1043467 0.184017643</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.0806560814</internalNodes>
          <leafValues>0.0607800037 -0.336217731</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.0331666619</internalNodes>
          <leafValues>0.18297039 -0.10588932</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00134615763</internalNodes>
          <leafValues>-0.0949718878 0.211359993</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.158586621</internalNodes>
          <leafValues>-0.412594408 0.0466239527</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.0464080498</internalNodes>
          <leafValues>0.0418467261 -0.427545637</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.349100113</internalNodes>
          <leafValues>-0.42717582 0.0366051309</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.0756586343</internalNodes>
          <leafValues>-0.431656003 0.0388630927</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00685579842</internalNodes>
          <leafValues>-0.653660536 0.0228119269</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.047506012</internalNodes>
          <leafValues>0.0387179665 -0.38533926</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.00891737826</internalNodes>
          <leafValues>-0.0863278955 0.203805745</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0800435543</internalNodes>
          <leafValues>-0.502191544 0.0353453755</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00562822167</internalNodes>
          <leafValues>-0.0880634338 0.183802009</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.00591450743</internalNodes>
          <leafValues>-0.100390755 0.181041762</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.0264157057</internalNodes>
          <leafValues>-0.782527685 0.0196351446</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.00152433733</internalNodes>
          <leafValues>0.0401114821 -0.351401836</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.319070339</internalNodes>
          <leafValues>-0.767989337 0.0177422613</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0232924223</internalNodes>
          <leafValues>0.0304720867 -0.429104418</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.106563948</internalNodes>
          <leafValues>0.0519705899 -0.279670596</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.21014151</internalNodes>
          <leafValues>-0.425445139 0.0367760919</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.131368339</internalNodes>
          <leafValues>0.025249647 -0.538430989</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.0224103089</internalNodes>
          <leafValues>0.088711977 -0.173321739</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.00226509105</internalNodes>
          <leafValues>-0.0719831288 0.227461144</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.00106082205</internalNodes>
          <leafValues>0.134235874 -0.115794674</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.0881698728</internalNodes>
          <leafValues>0.215477392 -0.0799040794</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.0932963341</internalNodes>
          <leafValues>-0.528441906 0.0314459242</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.00968081504</internalNodes>
          <leafValues>0.0770898908 -0.186459094</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.0323804915</internalNodes>
          <leafValues>-0.0325503647 0.560186148</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.00901161693</internalNodes>
          <leafValues>0.0842991471 -0.196891621</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0106815007</internalNodes>
          <leafValues>-0.511468649 0.0304386038</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.0745140761</internalNodes>
          <leafValues>-0.631114542 0.020930659</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.0192077048</internalNodes>
          <leafValues>-0.479183316 0.0291545466</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.0061849039</internalNodes>
          <leafValues>0.0276527461 -0.461792111</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.00359583739</internalNodes>
          <leafValues>0.13030605 -0.0952641219</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.00310673425</internalNodes>
          <leafValues>-0.330781281 0.0424213</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.000325225614</internalNodes>
          <leafValues>-0.0824924037 0.170039535</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.0817036182</internalNodes>
          <leafValues>-0.0234960988 0.554399729</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0291986912</internalNodes>
          <leafValues>0.025471285 -0.57465589</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.0613673404</internalNodes>
          <leafValues>0.29318583 -0.0531168915</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.00255650352</internalNodes>
          <leafValues>-0.0982102975 0.139006495</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.016426824</internalNodes>
          <leafValues>-0.631316006 0.0207895879</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.0725499243</internalNodes>
          <leafValues>-0.669687212 0.0169270486</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.0140314959</internalNodes>
          <leafValues>-0.788126647 0.0131445294</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.00165734137</internalNodes>
          <leafValues>-0.0687338635 0.186417267</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.00595094729</internalNodes>
          <leafValues>-0.0780008733 0.172052339</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.0225457866</internalNodes>
          <leafValues>-0.485063523 0.0308413543</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.0999030769</internalNodes>
          <leafValues>-0.654740572 0.0179924574</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0135157052</internalNodes>
          <leafValues>-0.407807976 0.0318205915</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.0608576275</internalNodes>
          <leafValues>-0.0541907772 0.241347298</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.3420735</internalNodes>
          <leafValues>-0.67588073 0.020041829</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.2782107</internalNodes>
          <leafValues>0.342146218 -0.0400959812</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.53315115</internalNodes>
          <leafValues>0.62462461 -0.0204432402</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0789568424</internalNodes>
          <leafValues>-0.418625832 0.0356411897</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0183864012</internalNodes>
          <leafValues>0.053541813 -0.267531931</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.00119825988</internalNodes>
          <leafValues>-0.518847346 0.0241943672</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.000393451977</internalNodes>
          <leafValues>0.134025291 -0.100099348</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.0699782521</internalNodes>
          <leafValues>-0.0162886232 0.752592921</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.00310849887</internalNodes>
          <leafValues>-0.150353298 0.0928848684</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0206593759</internalNodes>
          <leafValues>0.13157557 -0.111450955</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.0114979707</internalNodes>
          <leafValues>-0.0827991068 0.18178235</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0673485175</internalNodes>
          <leafValues>0.196038336 -0.0725466833</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.223329112</internalNodes>
          <leafValues>-0.244483784 0.0597299859</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 23 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.37054813</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 487 -0.161629051</internalNodes>
          <leafValues>0.25341171 -0.485842466</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.128631413</internalNodes>
          <leafValues>0.175868958 -0.362693876</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.111412667</internalNodes>
          <leafValues>0.249264628 -0.202522874</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.00803850964</internalNodes>
          <leafValues>0.116278924 -0.383225918</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.000979043427</internalNodes>
          <leafValues>-0.355188996 0.104131863</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.00374935009</internalNodes>
          <leafValues>0.201221898 -0.213043034</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0138438176</internalNodes>
          <leafValues>-0.465419888 0.0657882318</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.00527840666</internalNodes>
          <leafValues>0.130290836 -0.225316331</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.0931896269</internalNodes>
          <leafValues>0.0628300756 -0.380336225</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.00251259329</internalNodes>
          <leafValues>-0.115227945 0.206356183</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.00503920717</internalNodes>
          <leafValues>-0.181258604 0.125875428</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.394651294</internalNodes>
          <leafValues>0.319184273 -0.0706262961</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.036545258</internalNodes>
          <leafValues>-0.632880747 0.0335999914</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.00043556781</internalNodes>
          <leafValues>-0.108332574 0.167948052</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.0163366459</internalNodes>
          <leafValues>0.0431577973 -0.403232336</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.037569847</internalNodes>
          <leafValues>-0.789922774 0.0191536639</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.00261744368</internalNodes>
          <leafValues>-0.102845892 0.164902017</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.00324912393</internalNodes>
          <leafValues>0.180806071 -0.13796258</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.0754418895</internalNodes>
          <leafValues>0.0632797629 -0.291109532</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.00520881172</internalNodes>
          <leafValues>0.10263706 -0.192016229</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.00147729134</internalNodes>
          <leafValues>-0.0766912922 0.225460485</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0185391605</internalNodes>
          <leafValues>-0.421583384 0.0411236398</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.00333811482</internalNodes>
          <leafValues>0.173546225 -0.102929145</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.0751634613</internalNodes>
          <leafValues>-0.360839874 0.0455315262</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.086984098</internalNodes>
          <leafValues>0.0601849034 -0.268813431</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.000617408543</internalNodes>
          <leafValues>0.196942478 -0.0867401138</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.102916017</internalNodes>
          <leafValues>-0.0719848722 0.226478934</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00297615072</internalNodes>
          <leafValues>-0.195759401 0.0980476812</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.00212744647</internalNodes>
          <leafValues>0.128003195 -0.136312261</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.00234367698</internalNodes>
          <leafValues>0.039370738 -0.389511079</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.00159489189</internalNodes>
          <leafValues>-0.101854287 0.152210832</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.0453071781</internalNodes>
          <leafValues>0.184913263 -0.0804974958</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.0197042655</internalNodes>
          <leafValues>-0.361108094 0.0411985107</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.00428665057</internalNodes>
          <leafValues>0.15646033 -0.0885748044</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.118601859</internalNodes>
          <leafValues>0.0593885221 -0.323933244</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.00275450433</internalNodes>
          <leafValues>0.0918619111 -0.174282923</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.019004073</internalNodes>
          <leafValues>-0.573580027 0.0244392343</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.192484438</internalNodes>
          <leafValues>-0.352551848 0.0364048816</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.18416366</internalNodes>
          <leafValues>0.336051524 -0.0561196394</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.0499941222</internalNodes>
          <leafValues>-0.425599992 0.033632841</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.000515084714</internalNodes>
          <leafValues>0.222200111 -0.0666768253</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.14091596</internalNodes>
          <leafValues>0.0161759984 -0.88327378</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.0122934226</internalNodes>
          <leafValues>-0.136752397 0.0914391279</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.541373551</internalNodes>
          <leafValues>-0.02134455 0.639141321</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.00151416357</internalNodes>
          <leafValues>0.0738415718 -0.177282125</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.000499568239</internalNodes>
          <leafValues>-0.0934111625 0.154786572</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.047356315</internalNodes>
          <leafValues>-0.769735694 0.0186131652</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.0160735697</internalNodes>
          <leafValues>0.0126011875 -0.786301911</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -9.01749809e-05</internalNodes>
          <leafValues>0.110795557 -0.118428133</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.00392280566</internalNodes>
          <leafValues>0.167984203 -0.0755687654</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.12417756</internalNodes>
          <leafValues>-0.295025557 0.0448090807</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.00242548389</internalNodes>
          <leafValues>0.107229188 -0.117439531</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.00141515187</internalNodes>
          <leafValues>0.123211876 -0.111626878</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.0275466554</internalNodes>
          <leafValues>-0.0580693297 0.193263024</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.0524419844</internalNodes>
          <leafValues>0.0584110692 -0.246533141</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.00441778637</internalNodes>
          <leafValues>-0.0844441205 0.211438462</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.0221908838</internalNodes>
          <leafValues>0.147021353 -0.113002732</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.0999132618</internalNodes>
          <leafValues>0.0714389607 -0.203880832</leafValues></_>
        <_>
          <internalNodes>0 -1 545 0.206499368</internalNodes>
          <leafValues>-0.0885359272 0.161004856</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.00470335037</internalNodes>
          <leafValues>-0.0851453841 0.153226927</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.019296173</internalNodes>
          <leafValues>-0.500591755 0.031440571</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.0822216421</internalNodes>
          <leafValues>0.0492631122 -0.260514677</leafValues></_>
        <_>
          <internalNodes>0 -1 549 0.0111453077</internalNodes>
          <leafValues>-0.0775061771 0.17144078</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.0486694202</internalNodes>
          <leafValues>-0.594423532 0.0226056706</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.030734811</internalNodes>
          <leafValues>0.0152134318 -0.672167242</leafValues></_>
        <_>
          <internalNodes>0 -1 552 0.050417237</internalNodes>
          <leafValues>0.0270194374 -0.416001886</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.171109274</internalNodes>
          <leafValues>-0.207800522 0.0543112494</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.0124169141</internalNodes>
          <leafValues>0.0297277868 -0.396138936</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.334065944</internalNodes>
          <leafValues>0.271061808 -0.0448284671</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.00400413014</internalNodes>
          <leafValues>-0.100712836 0.149736494</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0179409198</internalNodes>
          <leafValues>-0.136456728 0.103030205</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.00851689093</internalNodes>
          <leafValues>0.175649524 -0.0866442695</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.0025796683</internalNodes>
          <leafValues>-0.102222137 0.134512067</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.00209509954</internalNodes>
          <leafValues>0.258085668 -0.056071952</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0410144329</internalNodes>
          <leafValues>-0.630455434 0.021067597</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.000875564234</internalNodes>
          <leafValues>-0.306918204 0.0377170257</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.56330657</internalNodes>
          <leafValues>-0.542286158 0.0202450156</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.0254189093</internalNodes>
          <leafValues>0.0311767869 -0.352526814</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.0219336897</internalNodes>
          <leafValues>0.0209032241 -0.49821505</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.00196053647</internalNodes>
          <leafValues>-0.133130386 0.0913340151</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 24 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.55198407</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 567 -1.02198887</internalNodes>
          <leafValues>0.246856719 -0.467936963</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.00281745568</internalNodes>
          <leafValues>0.140889511 -0.324098647</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.000965812884</internalNodes>
          <leafValues>-0.312058508 0.125958592</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.0168419927</internalNodes>
          <leafValues>0.128208712 -0.33889854</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.00763405021</internalNodes>
          <leafValues>0.168029428 -0.184051514</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.00225479808</internalNodes>
          <leafValues>0.132623598 -0.241429791</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.0444120094</internalNodes>
          <leafValues>0.309285015 -0.0864010975</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.0435096249</internalNodes>
          <leafValues>0.0870006755 -0.300910026</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.000455204223</internalNodes>
          <leafValues>-0.164259642 0.139100596</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.000402188161</internalNodes>
          <leafValues>-0.107015096 0.216335669</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.3287673</internalNodes>
          <leafValues>0.271153539 -0.0820620358</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.00359271117</internalNodes>
          <leafValues>0.0609344877 -0.35943687</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.0841827542</internalNodes>
          <leafValues>0.0679164827 -0.35844633</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.00348107913</internalNodes>
          <leafValues>0.0959452987 -0.199169725</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.00102877314</internalNodes>
          <leafValues>0.132991254 -0.121167086</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0686928779</internalNodes>
          <leafValues>-0.239317715 0.0703712255</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.00960576814</internalNodes>
          <leafValues>0.0214443821 -0.776329041</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.133924142</internalNodes>
          <leafValues>-0.443743497 0.0289266985</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.588877141</internalNodes>
          <leafValues>0.393875837 -0.0433266014</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -1.41792226</internalNodes>
          <leafValues>-0.552531302 0.0288735367</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.0101015884</internalNodes>
          <leafValues>-0.374162495 0.0388392508</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.130175367</internalNodes>
          <leafValues>0.576113701 -0.0357540697</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.000889005023</internalNodes>
          <leafValues>-0.0931722596 0.163081601</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.0045211101</internalNodes>
          <leafValues>-0.152192205 0.104611717</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.18877244</internalNodes>
          <leafValues>0.210248873 -0.0774154589</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.292083144</internalNodes>
          <leafValues>-0.597267151 0.0266414527</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.0765419155</internalNodes>
          <leafValues>-0.71389538 0.0173443891</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.251461774</internalNodes>
          <leafValues>-0.456499338 0.0283569284</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.0216127038</internalNodes>
          <leafValues>-0.0263592042 0.596288264</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0376594216</internalNodes>
          <leafValues>0.192139283 -0.0711205304</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.0152474158</internalNodes>
          <leafValues>-0.0356178395 0.391370207</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.0200791266</internalNodes>
          <leafValues>-0.059574388 0.222118661</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.0132999048</internalNodes>
          <leafValues>0.0380923301 -0.479820669</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.117090501</internalNodes>
          <leafValues>-0.598686218 0.0199685805</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00396554731</internalNodes>
          <leafValues>0.0676449835 -0.216248363</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.0381381586</internalNodes>
          <leafValues>0.219228134 -0.0688479543</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.104794979</internalNodes>
          <leafValues>-0.0530470572 0.273934811</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.00712362863</internalNodes>
          <leafValues>0.0567438975 -0.238875568</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.00396213122</internalNodes>
          <leafValues>-0.0781583041 0.170101807</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.00346950162</internalNodes>
          <leafValues>-0.475671053 0.028421713</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.0133347418</internalNodes>
          <leafValues>-0.0614390001 0.21561043</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.0122083854</internalNodes>
          <leafValues>0.0331151038 -0.503719926</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0305592231</internalNodes>
          <leafValues>-0.584437191 0.0204975419</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.0123476349</internalNodes>
          <leafValues>-0.0988342687 0.175900236</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.0112441257</internalNodes>
          <leafValues>-0.062431857 0.235153809</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.000561358524</internalNodes>
          <leafValues>0.0649656653 -0.215880483</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0925706923</internalNodes>
          <leafValues>-0.761549652 0.017557703</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.00106109399</internalNodes>
          <leafValues>0.0855024159 -0.168391794</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.00118602696</internalNodes>
          <leafValues>-0.323837727 0.0407406539</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.00232163561</internalNodes>
          <leafValues>0.249036774 -0.0542150401</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.000854911399</internalNodes>
          <leafValues>-0.0709762052 0.174733564</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.00480862148</internalNodes>
          <leafValues>0.0319303498 -0.455021709</leafValues></_>
        <_>
          <internalNodes>0 -1 619 0.00201271614</internalNodes>
          <leafValues>0.0521796942 -0.233685538</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.0434459075</internalNodes>
          <leafValues>0.0515995622 -0.223110348</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.00475406414</internalNodes>
          <leafValues>-0.132902041 0.0958178267</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.000779923052</internalNodes>
          <leafValues>0.214966699 -0.0552530736</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.0207570493</internalNodes>
          <leafValues>0.0283026844 -0.426641166</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.449157715</internalNodes>
          <leafValues>0.783765137 -0.0184985213</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.113547549</internalNodes>
          <leafValues>-0.837814093 0.0184057783</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.0294737257</internalNodes>
          <leafValues>-0.588925302 0.0158705749</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.0943915695</internalNodes>
          <leafValues>0.0371634178 -0.316053212</leafValues></_>
        <_>
          <internalNodes>0 -1 628 0.362508059</internalNodes>
          <leafValues>0.0277888309 -0.380856931</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.0289032795</internalNodes>
          <leafValues>0.0165493358 -0.618937194</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.202132791</internalNodes>
          <leafValues>-0.783330202 0.012224949</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.0253519416</internalNodes>
          <leafValues>0.0273507573 -0.364425004</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.00363049516</internalNodes>
          <leafValues>0.290958703 -0.042172946</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00269828644</internalNodes>
          <leafValues>0.0277811065 -0.471365809</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.0301865861</internalNodes>
          <leafValues>0.040951822 -0.254257411</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.0880662948</internalNodes>
          <leafValues>-0.0773688406 0.15094851</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.00393245835</internalNodes>
          <leafValues>0.131208003 -0.0796167254</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.172188014</internalNodes>
          <leafValues>-0.589964688 0.0176260527</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.0499902889</internalNodes>
          <leafValues>-0.108457915 0.105662376</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.00147707644</internalNodes>
          <leafValues>-0.0852675363 0.1767077</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.00194016309</internalNodes>
          <leafValues>0.0358933471 -0.306836724</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0848234445</internalNodes>
          <leafValues>-0.720713913 0.0136302793</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.00101551181</internalNodes>
          <leafValues>-0.0747834742 0.144071117</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.0218537338</internalNodes>
          <leafValues>-0.32650426 0.0295654945</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.00168256392</internalNodes>
          <leafValues>-0.097725153 0.0990825221</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.0549870059</internalNodes>
          <leafValues>-0.0335664563 0.307133526</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0147705721</internalNodes>
          <leafValues>0.270699561 -0.036165487</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 25 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.27218378</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 647 -0.562402844</internalNodes>
          <leafValues>0.299794465 -0.354653716</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.00572959427</internalNodes>
          <leafValues>0.155897021 -0.381033242</leafValues></_>
        <_>
          <internalNodes>0 -1 649 -0.00503901392</internalNodes>
          <leafValues>0.261770815 -0.161534235</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.230966508</internalNodes>
          <leafValues>0.230959266 -0.147370607</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0013213933</internalNodes>
          <leafValues>0.115118712 -0.368184745</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.00139581971</internalNodes>
          <leafValues>-0.268929064 0.0972289219</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0162471645</internalNodes>
          <leafValues>0.255454183 -0.113038898</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.0126892887</internalNodes>
          <leafValues>0.149671391 -0.15227592</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.00654340815</internalNodes>
          <leafValues>0.268214494 -0.0905733854</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.00945496093</internalNodes>
          <leafValues>-0.11502438 0.166639447</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.00170357386</internalNodes>
          <leafValues>0.110945486 -0.181847572</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.01462931</internalNodes>
          <leafValues>-0.327192217 0.0613864921</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.00478258729</internalNodes>
          <leafValues>0.100283422 -0.215190336</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.00202947902</internalNodes>
          <leafValues>0.249878272 -0.0853038207</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.137238085</internalNodes>
          <leafValues>-0.259120613 0.0810821801</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.00355363637</internalNodes>
          <leafValues>0.179733351 -0.110656738</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.0629796237</internalNodes>
          <leafValues>-0.613493383 0.0307720639</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.0659514442</internalNodes>
          <leafValues>0.0571153462 -0.289968342</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.0161903929</internalNodes>
          <leafValues>-0.654289305 0.0243803281</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.00496558379</internalNodes>
          <leafValues>-0.126184374 0.132408947</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.0652038157</internalNodes>
          <leafValues>-0.0669747964 0.281263083</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.0196883194</internalNodes>
          <leafValues>0.137379214 -0.120593317</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.0165685676</internalNodes>
          <leafValues>-0.0255494248 0.693144917</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.00810832903</internalNodes>
          <leafValues>0.275108188 -0.0555510744</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0275494047</internalNodes>
          <leafValues>-0.614648163 0.0251362827</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.14988175</internalNodes>
          <leafValues>-0.224528164 0.0645490736</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.0186523013</internalNodes>
          <leafValues>0.041586265 -0.405649602</leafValues></_>
        <_>
          <internalNodes>0 -1 674 0.00289967516</internalNodes>
          <leafValues>-0.162563771 0.0919598565</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.25171113</internalNodes>
          <leafValues>-0.425484478 0.0397890881</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.00770990737</internalNodes>
          <leafValues>-0.069812201 0.201916873</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.027571762</internalNodes>
          <leafValues>0.0261150915 -0.52379173</leafValues></_>
        <_>
          <internalNodes>0 -1 678 0.00809955038</internalNodes>
          <leafValues>-0.0659328178 0.242080495</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.00425428431</internalNodes>
          <leafValues>0.161493585 -0.109645098</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.0147218127</internalNodes>
          <leafValues>-0.181890011 0.0806269571</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.059671957</internalNodes>
          <leafValues>-0.254846305 0.0541314669</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.0132162534</internalNodes>
          <leafValues>-0.273564458 0.0498828217</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.0254246425</internalNodes>
          <leafValues>-0.410457343 0.0350812078</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0044021029</internalNodes>
          <leafValues>-0.359563023 0.0365483724</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.0396897681</internalNodes>
          <leafValues>-0.512063444 0.0250992831</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.117239445</internalNodes>
          <leafValues>0.0373295099 -0.34475708</leafValues></_>
        <_>
          <internalNodes>0 -1 687 0.00148984371</internalNodes>
          <leafValues>0.0431239083 -0.342237979</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0144292815</internalNodes>
          <leafValues>-0.419561148 0.0278250873</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.0629446507</internalNodes>
          <leafValues>-0.273446262 0.0458406657</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.00144101866</internalNodes>
          <leafValues>-0.103174686 0.132492185</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.342766702</internalNodes>
          <leafValues>0.262278289 -0.0514681228</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.00761206448</internalNodes>
          <leafValues>-0.220839679 0.0596285015</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.0159309469</internalNodes>
          <leafValues>0.245634139 -0.0607435852</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.24080497</internalNodes>
          <leafValues>-0.508711815 0.0282349531</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.0884998143</internalNodes>
          <leafValues>-0.820644736 0.0130225504</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.216762722</internalNodes>
          <leafValues>0.0195052251 -0.514225304</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.169808239</internalNodes>
          <leafValues>-0.0801466033 0.154055774</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.00951388665</internalNodes>
          <leafValues>0.1221314 -0.120346494</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0145733114</internalNodes>
          <leafValues>0.162304983 -0.080218263</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.00142800552</internalNodes>
          <leafValues>0.0625693575 -0.222900018</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.00153090386</internalNodes>
          <leafValues>0.103972912 -0.133037552</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.0254031755</internalNodes>
          <leafValues>-0.0503960177 0.268261701</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.00986119546</internalNodes>
          <leafValues>0.0341475941 -0.35132286</leafValues></_>
        <_>
          <internalNodes>0 -1 704 0.014079541</internalNodes>
          <leafValues>-0.0774788857 0.164217219</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.00604661833</internalNodes>
          <leafValues>0.184907317 -0.0957050845</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0582895353</internalNodes>
          <leafValues>-0.653204203 0.0201323368</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0414950401</internalNodes>
          <leafValues>-0.446894735 0.0251370221</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.00642153062</internalNodes>
          <leafValues>-0.0384813696 0.314161062</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.0003954313</internalNodes>
          <leafValues>0.106662206 -0.108972311</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.00592503371</internalNodes>
          <leafValues>-0.453941733 0.0252479706</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.000264421105</internalNodes>
          <leafValues>0.130429998 -0.0979749113</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.0247231293</internalNodes>
          <leafValues>0.343050182 -0.0353272036</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.00389554864</internalNodes>
          <leafValues>0.0652232915 -0.191215575</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.015976049</internalNodes>
          <leafValues>-0.0343512595 0.365624547</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0504420549</internalNodes>
          <leafValues>-0.413767546 0.0295586176</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.00708673242</internalNodes>
          <leafValues>0.583995461 -0.0194389075</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.0968831778</internalNodes>
          <leafValues>0.0263174586 -0.46366781</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.577955425</internalNodes>
          <leafValues>0.796670556 -0.015232347</leafValues></_>
        <_>
          <internalNodes>0 -1 719 0.0131850215</internalNodes>
          <leafValues>0.0540477931 -0.242559344</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.0415296704</internalNodes>
          <leafValues>0.227019221 -0.0517064519</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.000721534831</internalNodes>
          <leafValues>0.0625319481 -0.212063551</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.0251818616</internalNodes>
          <leafValues>0.0411423929 -0.293076515</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.0138302445</internalNodes>
          <leafValues>-0.506052315 0.0215576664</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.00121548446</internalNodes>
          <leafValues>-0.109781116 0.10841082</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.000755969668</internalNodes>
          <leafValues>-0.0700075328 0.180908978</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.00278725754</internalNodes>
          <leafValues>0.036281649 -0.316597223</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 26 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.33697832</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 727 -0.823871374</internalNodes>
          <leafValues>0.255579561 -0.380711675</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.00284862006</internalNodes>
          <leafValues>-0.309204489 0.174616709</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.126838073</internalNodes>
          <leafValues>0.121835224 -0.399515063</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.00575947296</internalNodes>
          <leafValues>-0.174721137 0.249548495</leafValues></_>
        <_>
          <internalNodes>0 -1 731 0.0570145026</internalNodes>
          <leafValues>-0.041334372 0.656245291</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.00308477506</internalNodes>
          <leafValues>0.109357156 -0.2097193</leafValues></_>
        <_>
          <internalNodes>0 -1 733 0.0010436239</internalNodes>
          <leafValues>-0.122945301 0.181129888</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.0786120445</internalNodes>
          <leafValues>0.0806700513 -0.244960979</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.253576458</internalNodes>
          <leafValues>0.21413587 -0.116117671</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.394906342</internalNodes>
          <leafValues>-0.627190292 0.0294480026</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.125641495</internalNodes>
          <leafValues>0.0850072652 -0.230004668</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00407672767</internalNodes>
          <leafValues>0.18231684 -0.0944226235</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.00608552573</internalNodes>
          <leafValues>-0.143340841 0.122907862</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.0404604152</internalNodes>
          <leafValues>-0.112367116 0.148648053</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.00624933885</internalNodes>
          <leafValues>-0.0690800995 0.247590944</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.0232257545</internalNodes>
          <leafValues>-0.571721315 0.0295877103</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0598270148</internalNodes>
          <leafValues>-0.230874181 0.065261811</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0346036926</internalNodes>
          <leafValues>-0.409446299 0.0421379767</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.00155451056</internalNodes>
          <leafValues>-0.138934493 0.121989481</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.0295575522</internalNodes>
          <leafValues>-0.198847994 0.0938135609</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.0572856367</internalNodes>
          <leafValues>0.577153683 -0.029554585</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0023639549</internalNodes>
          <leafValues>0.435955167 -0.0314525254</leafValues></_>
        <_>
          <internalNodes>0 -1 749 0.0760630444</internalNodes>
          <leafValues>0.0215405244 -0.686948121</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.006424936</internalNodes>
          <leafValues>0.19933866 -0.06922324</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.0194901936</internalNodes>
          <leafValues>-0.140192062 0.110457599</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.175872564</internalNodes>
          <leafValues>0.387070864 -0.0382146612</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.0728012845</internalNodes>
          <leafValues>0.220622122 -0.0631180257</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.0220826864</internalNodes>
          <leafValues>-0.338317961 0.0539336465</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.000665079569</internalNodes>
          <leafValues>-0.296072125 0.0536309816</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0215332247</internalNodes>
          <leafValues>-0.0567958616 0.272296488</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.00410691136</internalNodes>
          <leafValues>-0.0761217922 0.189367265</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.0107065514</internalNodes>
          <leafValues>-0.0940955207 0.153476745</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.000910147151</internalNodes>
          <leafValues>-0.0543776304 0.237818435</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.0668414533</internalNodes>
          <leafValues>0.0537705645 -0.258055449</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.0323010087</internalNodes>
          <leafValues>-0.325073391 0.0449025296</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.0179801136</internalNodes>
          <leafValues>0.0709269792 -0.223223045</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.308707356</internalNodes>
          <leafValues>-0.286191076 0.054284744</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.00294089667</internalNodes>
          <leafValues>0.109979071 -0.129562616</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0903205723</internalNodes>
          <leafValues>-0.0226207264 0.639144838</leafValues></_>
        <_>
          <internalNodes>0 -1 766 0.247541308</internalNodes>
          <leafValues>0.0191477723 -0.838359416</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.110851988</internalNodes>
          <leafValues>-0.0297946371 0.575654924</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.00563955214</internalNodes>
          <leafValues>0.0815387294 -0.168452248</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.000767047983</internalNodes>
          <leafValues>0.120683573 -0.103152387</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.138737693</internalNodes>
          <leafValues>0.0134159848 -0.958115637</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.0632572621</internalNodes>
          <leafValues>-0.0697739422 0.197625458</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.0284086876</internalNodes>
          <leafValues>0.0535810962 -0.25723815</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.00334688788</internalNodes>
          <leafValues>-0.155344516 0.0872021243</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0034555872</internalNodes>
          <leafValues>0.0261101872 -0.553531349</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.0137962364</internalNodes>
          <leafValues>0.0256181005 -0.44528693</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.0690024644</internalNodes>
          <leafValues>-0.717511892 0.0154393148</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.119919971</internalNodes>
          <leafValues>-0.452523977 0.0237639658</leafValues></_>
        <_>
          <internalNodes>0 -1 778 0.086941123</internalNodes>
          <leafValues>0.0237988736 -0.488590956</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.0129320109</internalNodes>
          <leafValues>0.358222485 -0.0363224596</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.0614239872</internalNodes>
          <leafValues>-0.0852404162 0.153320119</leafValues></_>
        <_>
          <internalNodes>0 -1 781 0.0148885269</internalNodes>
          <leafValues>-0.128363818 0.101215176</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0138212461</internalNodes>
          <leafValues>-0.0641730577 0.184211448</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.00955499057</internalNodes>
          <leafValues>-0.787071943 0.0171339978</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.0112734521</internalNodes>
          <leafValues>-0.0977070555 0.133038595</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.1266101</internalNodes>
          <leafValues>-0.364647508 0.0341324732</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.028961705</internalNodes>
          <leafValues>-0.726088703 0.0146882255</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.0354630388</internalNodes>
          <leafValues>-0.875427544 0.0104940347</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.0409616381</internalNodes>
          <leafValues>0.0778221264 -0.151519611</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.00473466143</internalNodes>
          <leafValues>0.058231961 -0.305007756</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.00113736908</internalNodes>
          <leafValues>-0.0618614964 0.245492369</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.00410118001</internalNodes>
          <leafValues>-0.804475963 0.0167456213</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.00494794175</internalNodes>
          <leafValues>0.149107382 -0.0807304606</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.0104382951</internalNodes>
          <leafValues>0.0338393897 -0.376123577</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.0381761305</internalNodes>
          <leafValues>-0.268700033 0.0457719378</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.178679347</internalNodes>
          <leafValues>-0.381693393 0.0332940817</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.00201559905</internalNodes>
          <leafValues>0.124706075 -0.100750722</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.000198835187</internalNodes>
          <leafValues>0.088233389 -0.141497716</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.295965731</internalNodes>
          <leafValues>0.0194324832 -0.627376914</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.051734373</internalNodes>
          <leafValues>-0.801279724 0.0119703496</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.171425506</internalNodes>
          <leafValues>-0.496275812 0.0205078181</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.00389341847</internalNodes>
          <leafValues>0.0330553539 -0.359490335</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.00779964821</internalNodes>
          <leafValues>-0.303891629 0.0415806621</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.0512640178</internalNodes>
          <leafValues>0.53644824 -0.0241012983</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.00118197175</internalNodes>
          <leafValues>0.0441914573 -0.274726421</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.00312853651</internalNodes>
          <leafValues>0.121210694 -0.104067817</leafValues></_>
        <_>
          <internalNodes>0 -1 806 0.173421651</internalNodes>
          <leafValues>0.0196787026 -0.662192047</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 27 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.37957513</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 807 -0.483365774</internalNodes>
          <leafValues>0.219674915 -0.341086984</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0156935565</internalNodes>
          <leafValues>0.223978356 -0.245987073</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.0137113668</internalNodes>
          <leafValues>0.139038742 -0.287846208</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.00128824473</internalNodes>
          <leafValues>-0.323538482 0.112738185</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.0116975913</internalNodes>
          <leafValues>0.100572295 -0.339672357</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.00436153077</internalNodes>
          <leafValues>0.140235066 -0.219501913</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.521848559</internalNodes>
          <leafValues>0.362695724 -0.0758042559</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.00185456942</internalNodes>
          <leafValues>0.135947332 -0.199628696</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.0216598902</internalNodes>
          <leafValues>-0.0874005705 0.321586907</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.124202132</internalNodes>
          <leafValues>-0.0865731984 0.274862021</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.0216284562</internalNodes>
          <leafValues>-0.180734009 0.134190246</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.00182917947</internalNodes>
          <leafValues>-0.122944117 0.158603057</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0169931799</internalNodes>
          <leafValues>0.164878219 -0.112722404</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.0859227926</internalNodes>
          <leafValues>0.0857375786 -0.270487815</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.00760888308</internalNodes>
          <leafValues>0.0525720231 -0.387998044</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0620878972</internalNodes>
          <leafValues>0.331994742 -0.0593463443</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.0254475772</internalNodes>
          <leafValues>0.0490158759 -0.372799903</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.000911113108</internalNodes>
          <leafValues>-0.102362365 0.177322716</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.125164837</internalNodes>
          <leafValues>0.128246918 -0.160775647</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.0165595822</internalNodes>
          <leafValues>-0.384255022 0.0546785481</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00187011436</internalNodes>
          <leafValues>-0.16502206 0.110503353</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.173416212</internalNodes>
          <leafValues>-0.571246982 0.0289819743</leafValues></_>
        <_>
          <internalNodes>0 -1 829 0.00178105675</internalNodes>
          <leafValues>-0.121240921 0.160366163</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.0363609269</internalNodes>
          <leafValues>-0.659878373 0.024648793</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.0172203854</internalNodes>
          <leafValues>-0.273900062 0.056720823</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.0268117189</internalNodes>
          <leafValues>-0.702871919 0.0221191533</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.0773047656</internalNodes>
          <leafValues>0.225332379 -0.0773530677</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0135424007</internalNodes>
          <leafValues>0.0799034536 -0.190740898</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.00558760483</internalNodes>
          <leafValues>0.0390474908 -0.401328504</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.00102880527</internalNodes>
          <leafValues>0.176353231 -0.0864547417</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.000816417509</internalNodes>
          <leafValues>0.136791185 -0.115592808</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.0715822577</internalNodes>
          <leafValues>0.0567456931 -0.26962316</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.0029208106</internalNodes>
          <leafValues>-0.0863660499 0.17735073</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.0160155743</internalNodes>
          <leafValues>-0.563416719 0.0264017005</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.439027518</internalNodes>
          <leafValues>-0.629530132 0.0195382573</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.185501814</internalNodes>
          <leafValues>0.0226459112 -0.539431989</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.00143626437</internalNodes>
          <leafValues>-0.0521040447 0.319613606</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.0363318361</internalNodes>
          <leafValues>0.0267140437 -0.570533037</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.0876284093</internalNodes>
          <leafValues>-0.226617798 0.0659707934</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.136255562</internalNodes>
          <leafValues>0.636209965 -0.0241569318</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.0279961899</internalNodes>
          <leafValues>-0.119888954 0.116028033</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.158726841</internalNodes>
          <leafValues>0.171521619 -0.0897555351</leafValues></_>
        <_>
          <internalNodes>0 -1 849 0.100647092</internalNodes>
          <leafValues>0.0500317588 -0.347206652</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0775619447</internalNodes>
          <leafValues>0.0659936294 -0.22206071</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.03680389</internalNodes>
          <leafValues>-0.759064615 0.0177181121</leafValues></_>
        <_>
          <internalNodes>0 -1 852 0.00402196404</internalNodes>
          <leafValues>-0.156666234 0.0892055705</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.00357714784</internalNodes>
          <leafValues>0.396658868 -0.0378247947</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.00471722288</internalNodes>
          <leafValues>0.0514759794 -0.301617503</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.00245993515</internalNodes>
          <leafValues>-0.0830039531 0.200507045</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.000146376406</internalNodes>
          <leafValues>-0.104152694 0.15274857</leafValues></_>
        <_>
          <internalNodes>0 -1 857 0.00138091773</internalNodes>
          <leafValues>0.04993359 -0.327107608</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.0174352042</internalNodes>
          <leafValues>-0.517237484 0.0285240896</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.0013295</internalNodes>
          <leafValues>-0.0614273399 0.241932735</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -0.204221964</internalNodes>
          <leafValues>-0.494545609 0.0310236271</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.0605811179</internalNodes>
          <leafValues>0.658793271 -0.0225977115</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.000522625865</internalNodes>
          <leafValues>-0.0719131008 0.182072878</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.00689696195</internalNodes>
          <leafValues>0.0408325605 -0.325960755</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.00420942251</internalNodes>
          <leafValues>0.0806294233 -0.169878513</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.0170973092</internalNodes>
          <leafValues>-0.454759568 0.0344159082</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.00794893596</internalNodes>
          <leafValues>-0.0363239422 0.356784582</leafValues></_>
        <_>
          <internalNodes>0 -1 867 0.000219700189</internalNodes>
          <leafValues>-0.0878983513 0.142495304</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.0150602022</internalNodes>
          <leafValues>0.0412961394 -0.31497708</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.0304290261</internalNodes>
          <leafValues>0.25684008 -0.0555686019</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.00319805974</internalNodes>
          <leafValues>-0.117639303 0.118602149</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0715841204</internalNodes>
          <leafValues>-0.0871366039 0.179008216</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.00927857589</internalNodes>
          <leafValues>0.123497456 -0.139016032</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.043180339</internalNodes>
          <leafValues>-0.0534387603 0.312868744</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.195988953</internalNodes>
          <leafValues>-0.0608694255 0.231809691</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.03804731</internalNodes>
          <leafValues>0.0496316217 -0.29360041</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.000720795244</internalNodes>
          <leafValues>-0.210668594 0.0630507097</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.220608607</internalNodes>
          <leafValues>-0.559671342 0.0228435472</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.0212721284</internalNodes>
          <leafValues>0.0487048216 -0.276521087</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.0371256024</internalNodes>
          <leafValues>-0.305838823 0.0465744175</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.0533845089</internalNodes>
          <leafValues>-0.0808641464 0.166594446</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.0383755602</internalNodes>
          <leafValues>0.0223825593 -0.673253179</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.00927285478</internalNodes>
          <leafValues>0.0154067101 -0.721949756</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.000163502729</internalNodes>
          <leafValues>0.117395587 -0.112290278</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.106066152</internalNodes>
          <leafValues>0.0875204057 -0.155143917</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.0756150484</internalNodes>
          <leafValues>0.117388926 -0.121436074</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.00777564291</internalNodes>
          <leafValues>0.0369226485 -0.376794428</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 28 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.33370352</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 887 -0.454343051</internalNodes>
          <leafValues>0.197865129 -0.371043026</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.00194846303</internalNodes>
          <leafValues>-0.347814888 0.115491509</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.00328408973</internalNodes>
          <leafValues>-0.145914674 0.257868767</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.00785355736</internalNodes>
          <leafValues>0.109063633 -0.323019117</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0219404977</internalNodes>
          <leafValues>0.140341565 -0.200237811</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.00181170832</internalNodes>
          <leafValues>-0.162859991 0.142827868</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.00427880138</internalNodes>
          <leafValues>-0.15041469 0.154617295</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.20605664</internalNodes>
          <leafValues>-0.427606851 0.0530930161</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.0110184215</internalNodes>
          <leafValues>0.113025516 -0.255031586</leafValues></_>
        <_>
          <internalNodes>0 -1 896 0.0124724777</internalNodes>
          <leafValues>0.0390983485 -0.531297982</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00217376905</internalNodes>
          <leafValues>-0.10539937 0.203447118</leafValues></_>
        <_>
          <internalNodes>0 -1 898 0.00652775075</internalNodes>
          <leafValues>-0.0864949301 0.252025306</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0200815368</internalNodes>
          <leafValues>0.359696656 -0.0732852519</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0115079526</internalNodes>
          <leafValues>0.328863651 -0.0638362914</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.00136295985</internalNodes>
          <leafValues>-0.23798044 0.0898318067</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.0145846391</internalNodes>
          <leafValues>-0.0612628721 0.321674168</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.0383289903</internalNodes>
          <leafValues>0.224194482 -0.0831593573</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.00758625939</internalNodes>
          <leafValues>0.0653873682 -0.285580754</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.0460363179</internalNodes>
          <leafValues>-0.040439602 0.600172877</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.00996738579</internalNodes>
          <leafValues>-0.307827979 0.0643582195</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.00526971556</internalNodes>
          <leafValues>0.214351326 -0.0833572671</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.0117718261</internalNodes>
          <leafValues>-0.123009689 0.186761409</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.0111094359</internalNodes>
          <leafValues>-0.564836442 0.0328833908</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.0141808474</internalNodes>
          <leafValues>0.0733923167 -0.231209904</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0348178968</internalNodes>
          <leafValues>-0.322158754 0.06303031</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.0191759914</internalNodes>
          <leafValues>0.402139068 -0.0537651218</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.0303112362</internalNodes>
          <leafValues>-0.717199564 0.0259189364</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.00851313025</internalNodes>
          <leafValues>-0.22544603 0.0699453279</leafValues></_>
        <_>
          <internalNodes>0 -1 915 0.00902872067</internalNodes>
          <leafValues>0.0220538992 -0.750063479</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.00733160786</internalNodes>
          <leafValues>0.0421746559 -0.352498531</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.0020236033</internalNodes>
          <leafValues>-0.0916797742 0.179190755</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.187876448</internalNodes>
          <leafValues>0.0201758854 -0.803308785</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0198993701</internalNodes>
          <leafValues>-0.693838954 0.0191269461</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.000241995818</internalNodes>
          <leafValues>0.0883053988 -0.185720786</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.057537213</internalNodes>
          <leafValues>0.0257738773 -0.630763352</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.00330638443</internalNodes>
          <leafValues>-0.0677090436 0.280215144</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.00148938585</internalNodes>
          <leafValues>-0.205071792 0.0775957406</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.302767813</internalNodes>
          <leafValues>0.744892061 -0.0262390748</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -1.20207965</internalNodes>
          <leafValues>-0.642756581 0.0288456865</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.00805312861</internalNodes>
          <leafValues>-0.0766585693 0.207001954</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.0223722011</internalNodes>
          <leafValues>0.0372926742 -0.471209437</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.021749476</internalNodes>
          <leafValues>0.292834282 -0.0564072356</leafValues></_>
        <_>
          <internalNodes>0 -1 929 0.00238994323</internalNodes>
          <leafValues>0.0167535823 -0.929569304</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.0196730588</internalNodes>
          <leafValues>-0.424402595 0.0290824305</leafValues></_>
        <_>
          <internalNodes>0 -1 931 -0.033622317</internalNodes>
          <leafValues>-0.785672903 0.0164472014</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.00077663688</internalNodes>
          <leafValues>0.18549493 -0.0808869749</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.000886237947</internalNodes>
          <leafValues>-0.242137834 0.0621030442</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.00214447686</internalNodes>
          <leafValues>-0.0576296821 0.256308556</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.0112100821</internalNodes>
          <leafValues>0.0368276313 -0.495365858</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0436974615</internalNodes>
          <leafValues>0.029484082 -0.478373706</leafValues></_>
        <_>
          <internalNodes>0 -1 937 0.00693013147</internalNodes>
          <leafValues>0.036421217 -0.378554463</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.0508772209</internalNodes>
          <leafValues>-0.332732558 0.0444131345</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.00318476139</internalNodes>
          <leafValues>0.134387836 -0.121539526</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.0222115014</internalNodes>
          <leafValues>0.339258492 -0.0481456816</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.005615375</internalNodes>
          <leafValues>0.0288977232 -0.596609771</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0245701969</internalNodes>
          <leafValues>-0.707987845 0.0159375817</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.00134708802</internalNodes>
          <leafValues>-0.218092412 0.059943933</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.0112326462</internalNodes>
          <leafValues>0.106547974 -0.196734518</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.00347129768</internalNodes>
          <leafValues>-0.0315104648 0.50352633</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.00279780058</internalNodes>
          <leafValues>0.0514987409 -0.29192397</leafValues></_>
        <_>
          <internalNodes>0 -1 947 0.02386586</internalNodes>
          <leafValues>0.0789222121 -0.218631029</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.000853486592</internalNodes>
          <leafValues>-0.13137503 0.150683329</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.152128816</internalNodes>
          <leafValues>0.022427503 -0.649604857</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.257308424</internalNodes>
          <leafValues>-0.0233224053 0.778048277</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.00216337899</internalNodes>
          <leafValues>-0.0770711526 0.188740358</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.144161239</internalNodes>
          <leafValues>-0.378561527 0.0482283533</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.00249457825</internalNodes>
          <leafValues>-0.109271184 0.146393567</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.319023788</internalNodes>
          <leafValues>0.0262928102 -0.571363389</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.194691211</internalNodes>
          <leafValues>-0.29308939 0.0543718971</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.035526596</internalNodes>
          <leafValues>-0.0240658559 0.754245877</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.00122928969</internalNodes>
          <leafValues>0.130763978 -0.127582967</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.00104637037</internalNodes>
          <leafValues>0.0994397625 -0.174631715</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.1476693</internalNodes>
          <leafValues>-0.0875379518 0.170772165</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.00804668479</internalNodes>
          <leafValues>0.135459378 -0.158570692</leafValues></_>
        <_>
          <internalNodes>0 -1 961 0.0676264316</internalNodes>
          <leafValues>-0.037750341 0.4327209</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.0171257332</internalNodes>
          <leafValues>0.0887495503 -0.1859072</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.0593850911</internalNodes>
          <leafValues>-1 0.0148328384</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.00279127667</internalNodes>
          <leafValues>-0.160350263 0.0968961641</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.00582487462</internalNodes>
          <leafValues>0.216152623 -0.0763014182</leafValues></_>
        <_>
          <internalNodes>0 -1 966 0.155759543</internalNodes>
          <leafValues>0.0873697475 -0.184762537</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 29 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.4210062</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 967 -0.036695376</internalNodes>
          <leafValues>0.223048955 -0.330944806</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.00228839554</internalNodes>
          <leafValues>0.144400463 -0.361474156</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.131056592</internalNodes>
          <leafValues>0.424948663 -0.117786504</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.0564819239</internalNodes>
          <leafValues>0.200477436 -0.208120108</leafValues></_>
        <_>
          <internalNodes>0 -1 971 -0.00601891428</internalNodes>
          <leafValues>0.196350738 -0.160130396</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.00241249474</internalNodes>
          <leafValues>-0.153062716 0.199811935</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.0186791383</internalNodes>
          <leafValues>-0.540459871 0.0606582277</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.000772060477</internalNodes>
          <leafValues>-0.165836155 0.191848114</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.0257602502</internalNodes>
          <leafValues>0.309039503 -0.0906107724</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.00609257398</internalNodes>
          <leafValues>-0.108030945 0.226872906</leafValues></_>
        <_>
          <internalNodes>0 -1 977 0.00703419792</internalNodes>
          <leafValues>0.0924147889 -0.252993196</leafValues></_>
        <_>
          <internalNodes>0 -1 978 0.00771935983</internalNodes>
          <leafValues>-0.114886746 0.26696381</leafValues></_>
        <_>
          <internalNodes>0 -1 979 -0.0146657508</internalNodes>
          <leafValues>0.412719816 -0.0574385263</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.00799995847</internalNodes>
          <leafValues>0.0884901583 -0.258810699</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.0387130193</internalNodes>
          <leafValues>0.0951106921 -0.276826054</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.00264759921</internalNodes>
          <leafValues>-0.101278543 0.238627881</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.0081569925</internalNodes>
          <leafValues>-0.134855807 0.161113456</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.0896650553</internalNodes>
          <leafValues>-0.534332275 0.0348810889</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.315129399</internalNodes>
          <leafValues>0.294946283 -0.065501079</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.016793102</internalNodes>
          <leafValues>-0.757540703 0.0265253223</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.108528286</internalNodes>
          <leafValues>0.0512824766 -0.330327511</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.0739714652</internalNodes>
          <leafValues>-0.0413177274 0.460779995</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.00123036141</internalNodes>
          <leafValues>0.136927381 -0.121097378</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.0177892931</internalNodes>
          <leafValues>0.125036851 -0.137832642</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.000352827541</internalNodes>
          <leafValues>-0.373613924 0.0459201224</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.00557714142</internalNodes>
          <leafValues>-0.0735833347 0.228573844</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.0236015134</internalNodes>
          <leafValues>0.165167749 -0.153282046</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.00120201567</internalNodes>
          <leafValues>0.156842142 -0.108586356</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.0215406977</internalNodes>
          <leafValues>0.364629686 -0.0468602329</leafValues></_>
        <_>
          <internalNodes>0 -1 996 0.0846253783</internalNodes>
          <leafValues>-0.0263822153 0.573247433</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.00633189362</internalNodes>
          <leafValues>0.140290171 -0.12592794</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.000527648546</internalNodes>
          <leafValues>-0.0656953678 0.272558928</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.00934050046</internalNodes>
          <leafValues>-0.449883193 0.0460789725</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.270329982</internalNodes>
          <leafValues>-0.538995326 0.0248846579</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0513920076</internalNodes>
          <leafValues>0.0807694122 -0.204608202</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0562424064</internalNodes>
          <leafValues>-0.0306220781 0.6535151</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0454644859</internalNodes>
          <leafValues>-0.763052762 0.0241111331</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.001187569</internalNodes>
          <leafValues>-0.348887026 0.0383829549</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.0293055661</internalNodes>
          <leafValues>-0.499846399 0.0291865207</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.0215999745</internalNodes>
          <leafValues>0.623020291 -0.0292848181</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.00039936247</internalNodes>
          <leafValues>0.158224925 -0.0974949598</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.00253390521</internalNodes>
          <leafValues>0.152977064 -0.095172286</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.0121879019</internalNodes>
          <leafValues>0.0325699486 -0.462898463</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.0176129229</internalNodes>
          <leafValues>-0.805703044 0.0156255532</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.082408838</internalNodes>
          <leafValues>0.0229188502 -0.543623626</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 0.0216199346</internalNodes>
          <leafValues>0.0517333001 -0.275025576</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.00963216741</internalNodes>
          <leafValues>-0.259632349 0.0624502487</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.164403856</internalNodes>
          <leafValues>-0.70780623 0.0208903644</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.0239364505</internalNodes>
          <leafValues>-0.0858326852 0.228935689</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 0.00247024093</internalNodes>
          <leafValues>-0.0921536759 0.209374294</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.000153966947</internalNodes>
          <leafValues>0.100333534 -0.175636739</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.033455126</internalNodes>
          <leafValues>-0.934758663 0.0157319065</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 0.0130498698</internalNodes>
          <leafValues>-0.0497603193 0.374143809</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.0402732119</internalNodes>
          <leafValues>0.0331591107 -0.509115815</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.000950663933</internalNodes>
          <leafValues>-0.300834179 0.045909673</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 0.00242118584</internalNodes>
          <leafValues>-0.0456203818 0.33683756</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 -0.00845037401</internalNodes>
          <leafValues>-1 0.0157859679</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.0268676132</internalNodes>
          <leafValues>-0.103354916 0.131452188</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.0226708204</internalNodes>
          <leafValues>0.253587395 -0.0737803802</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 0.0141400471</internalNodes>
          <leafValues>0.0397402979 -0.422612667</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.0127373524</internalNodes>
          <leafValues>-0.400441885 0.0297353491</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.240121245</internalNodes>
          <leafValues>0.189443767 -0.0807954296</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.0589325018</internalNodes>
          <leafValues>0.108517252 -0.161276653</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 -0.0104413256</internalNodes>
          <leafValues>0.131104887 -0.133746415</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.0201602038</internalNodes>
          <leafValues>0.316665262 -0.047531765</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.0655739903</internalNodes>
          <leafValues>-0.89652276 0.0164287984</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.289928854</internalNodes>
          <leafValues>-0.597363234 0.0181090217</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.00109558669</internalNodes>
          <leafValues>-0.108963825 0.135856375</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 -0.0152840931</internalNodes>
          <leafValues>0.159747228 -0.0853084624</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.00131189974</internalNodes>
          <leafValues>-0.100564495 0.148725376</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 -0.0326132514</internalNodes>
          <leafValues>-0.734467387 0.0198410358</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.00799995847</internalNodes>
          <leafValues>0.0664824843 -0.218317911</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.286353886</internalNodes>
          <leafValues>-0.363166541 0.0437554158</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.00361545663</internalNodes>
          <leafValues>0.22198832 -0.0700894445</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 -0.0181914195</internalNodes>
          <leafValues>-0.41026476 0.0369904339</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.140799433</internalNodes>
          <leafValues>-0.76444912 0.016523635</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.00105820759</internalNodes>
          <leafValues>-0.232222572 0.057720229</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.00150833186</internalNodes>
          <leafValues>0.181385532 -0.0832540467</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 0.0801471472</internalNodes>
          <leafValues>0.0368855558 -0.407437712</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.00798045564</internalNodes>
          <leafValues>-0.0998412669 0.157402709</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>1 4 15 11 -1.0</_><_>6 4 5 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 10 -1.0</_><_>0 0 16 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 15 -1.0</_><_>7 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 10 9 -1.0</_><_>4 1 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 12 -1.0</_><_>12 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 16 10 -1.0</_><_>0 1 8 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 16 -1.0</_><_>4 0 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 4 15 -1.0</_><_>3 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 2 -1.0</_><_>10 1 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 8 10 -1.0</_><_>4 4 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 5 14 -1.0</_><_>10 2 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 9 3 -1.0</_><_>3 2 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>7 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 11 9 -1.0</_><_>4 6 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 10 -1.0</_><_>2 3 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 1 3 -1.0</_><_>9 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 11 3 -1.0</_><_>0 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 5 12 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 2 -1.0</_><_>2 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 4 9 -1.0</_><_>11 6 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 3 -1.0</_><_>2 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>6 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 2 3 -1.0</_><_>8 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 11 6 -1.0</_><_>4 7 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 3 -1.0</_><_>9 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 2 -1.0</_><_>13 2 1 1 2.0</_><_>14 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 4 -1.0</_><_>4 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 1 15 -1.0</_><_>7 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 1 6 -1.0</_><_>3 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 9 9 -1.0</_><_>5 6 9 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 7 3 -1.0</_><_>3 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 3 -1.0</_><_>14 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 3 -1.0</_><_>9 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 12 2 -1.0</_><_>2 13 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 8 2 -1.0</_><_>2 8 4 1 2.0</_><_>6 9 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 6 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 8 -1.0</_><_>11 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 2 -1.0</_><_>10 5 3 1 2.0</_><_>13 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 12 -1.0</_><_>8 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 2 -1.0</_><_>5 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 4 -1.0</_><_>0 7 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 1 3 -1.0</_><_>11 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 12 -1.0</_><_>11 0 1 6 2.0</_><_>12 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 3 -1.0</_><_>4 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 4 2 -1.0</_><_>8 10 2 1 2.0</_><_>10 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 9 -1.0</_><_>4 5 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 15 -1.0</_><_>14 1 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 3 -1.0</_><_>4 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 8 -1.0</_><_>11 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 2 -1.0</_><_>7 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 2 -1.0</_><_>6 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 15 -1.0</_><_>14 1 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 9 -1.0</_><_>7 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 3 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 9 -1.0</_><_>11 5 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 2 -1.0</_><_>9 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 3 -1.0</_><_>2 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>5 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 6 4 -1.0</_><_>3 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 8 -1.0</_><_>4 5 5 4 2.0</_><_>9 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 4 3 -1.0</_><_>9 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 4 -1.0</_><_>9 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 10 -1.0</_><_>1 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 8 -1.0</_><_>12 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 14 7 -1.0</_><_>1 4 7 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 10 -1.0</_><_>2 5 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 3 6 -1.0</_><_>0 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 8 11 -1.0</_><_>0 0 4 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 1 -1.0</_><_>12 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 7 -1.0</_><_>7 7 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 4 -1.0</_><_>5 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 14 3 -1.0</_><_>0 8 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 8 2 -1.0</_><_>0 13 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 6 -1.0</_><_>7 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 5 3 -1.0</_><_>3 10 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 5 -1.0</_><_>13 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 1 6 -1.0</_><_>1 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 12 -1.0</_><_>0 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>2 5 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>3 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 4 -1.0</_><_>9 0 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 12 2 -1.0</_><_>4 14 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 12 -1.0</_><_>12 4 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 2 2 -1.0</_><_>8 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 4 -1.0</_><_>11 7 1 2 2.0</_><_>12 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 13 -1.0</_><_>14 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 6 -1.0</_><_>3 6 5 3 2.0</_><_>8 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 7 3 -1.0</_><_>2 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 6 -1.0</_><_>8 4 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 4 -1.0</_><_>0 4 2 2 2.0</_><_>2 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 3 4 -1.0</_><_>13 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 12 3 -1.0</_><_>2 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 8 -1.0</_><_>2 6 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 9 13 -1.0</_><_>10 2 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 1 -1.0</_><_>6 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 8 -1.0</_><_>7 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 9 4 -1.0</_><_>7 9 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 9 -1.0</_><_>0 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 8 4 -1.0</_><_>1 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 3 -1.0</_><_>12 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 3 -1.0</_><_>12 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 10 -1.0</_><_>7 0 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 10 3 -1.0</_><_>6 2 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 7 -1.0</_><_>2 5 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>0 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>9 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 6 7 -1.0</_><_>8 1 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 7 3 -1.0</_><_>2 14 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 2 -1.0</_><_>14 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 1 12 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 7 -1.0</_><_>14 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 10 -1.0</_><_>0 0 1 5 2.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 3 -1.0</_><_>6 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 3 -1.0</_><_>2 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 7 3 -1.0</_><_>7 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 9 -1.0</_><_>2 5 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 7 2 -1.0</_><_>9 0 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 3 -1.0</_><_>10 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 3 -1.0</_><_>9 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 9 -1.0</_><_>0 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>1 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 1 2 -1.0</_><_>10 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 4 -1.0</_><_>3 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 8 -1.0</_><_>3 4 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 4 -1.0</_><_>11 4 1 2 2.0</_><_>12 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 8 -1.0</_><_>0 1 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 3 3 -1.0</_><_>12 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 3 3 -1.0</_><_>4 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 14 -1.0</_><_>3 1 10 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 12 -1.0</_><_>13 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 6 -1.0</_><_>4 6 3 3 2.0</_><_>7 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 9 -1.0</_><_>12 4 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>1 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>7 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 6 -1.0</_><_>3 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 14 3 -1.0</_><_>1 10 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 8 5 -1.0</_><_>8 0 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 9 6 -1.0</_><_>6 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 3 8 -1.0</_><_>3 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 12 -1.0</_><_>13 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 12 -1.0</_><_>0 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 15 2 -1.0</_><_>1 14 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>2 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 6 -1.0</_><_>6 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 15 2 -1.0</_><_>0 10 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 10 3 -1.0</_><_>0 12 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 10 2 -1.0</_><_>4 14 5 1 2.0</_><_>9 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 12 -1.0</_><_>1 6 9 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 4 -1.0</_><_>7 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 12 -1.0</_><_>12 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 2 -1.0</_><_>4 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>2 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 14 12 -1.0</_><_>2 4 14 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 2 4 -1.0</_><_>6 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 6 2 -1.0</_><_>5 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 2 -1.0</_><_>4 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 12 -1.0</_><_>2 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 2 -1.0</_><_>1 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 12 -1.0</_><_>0 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 8 -1.0</_><_>12 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 12 -1.0</_><_>7 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 6 -1.0</_><_>8 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 6 -1.0</_><_>5 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 9 -1.0</_><_>4 6 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 6 -1.0</_><_>10 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 7 -1.0</_><_>1 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 12 12 -1.0</_><_>7 0 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 12 5 -1.0</_><_>3 9 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 9 -1.0</_><_>5 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 1 3 -1.0</_><_>6 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 3 -1.0</_><_>2 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 4 2 -1.0</_><_>1 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 6 -1.0</_><_>0 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 4 -1.0</_><_>13 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 4 3 -1.0</_><_>3 1 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 2 -1.0</_><_>2 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 2 -1.0</_><_>2 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 9 5 -1.0</_><_>9 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 6 -1.0</_><_>7 5 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 2 2 -1.0</_><_>1 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 14 8 -1.0</_><_>2 4 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 6 3 -1.0</_><_>9 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 3 -1.0</_><_>9 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 9 -1.0</_><_>7 3 9 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 10 -1.0</_><_>0 6 1 5 2.0</_><_>1 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 2 -1.0</_><_>15 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 14 8 -1.0</_><_>1 2 7 4 2.0</_><_>8 6 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 3 -1.0</_><_>1 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 2 2 -1.0</_><_>0 10 1 1 2.0</_><_>1 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 3 -1.0</_><_>3 9 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 4 -1.0</_><_>2 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 9 -1.0</_><_>3 6 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 10 -1.0</_><_>1 1 14 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 8 15 -1.0</_><_>2 6 8 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 5 -1.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 13 -1.0</_><_>0 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>13 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 2 -1.0</_><_>6 5 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 6 -1.0</_><_>0 6 7 3 2.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 15 -1.0</_><_>12 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>12 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 3 -1.0</_><_>3 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 9 -1.0</_><_>0 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 6 -1.0</_><_>12 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>12 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 6 -1.0</_><_>15 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 2 -1.0</_><_>8 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 4 -1.0</_><_>1 1 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 3 4 -1.0</_><_>13 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 16 -1.0</_><_>2 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 5 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 10 -1.0</_><_>1 6 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 14 2 -1.0</_><_>1 12 7 1 2.0</_><_>8 13 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 3 -1.0</_><_>14 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 4 2 -1.0</_><_>11 0 2 1 2.0</_><_>13 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 10 -1.0</_><_>3 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 13 -1.0</_><_>8 3 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 9 -1.0</_><_>5 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 1 2.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 10 -1.0</_><_>5 6 5 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 5 -1.0</_><_>4 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 4 -1.0</_><_>6 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 13 4 2 -1.0</_><_>10 13 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 10 -1.0</_><_>2 4 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 9 9 -1.0</_><_>9 6 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 1 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 2 -1.0</_><_>10 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 3 -1.0</_><_>1 2 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 3 -1.0</_><_>10 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 3 -1.0</_><_>4 1 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>0 3 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 4 -1.0</_><_>5 7 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 10 6 -1.0</_><_>5 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 2 -1.0</_><_>12 6 2 1 2.0</_><_>14 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 4 4 -1.0</_><_>3 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 2 2 -1.0</_><_>3 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 6 3 -1.0</_><_>3 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 8 8 -1.0</_><_>8 3 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 4 2.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 4 2 -1.0</_><_>5 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 4 -1.0</_><_>14 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 2 -1.0</_><_>13 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 5 6 -1.0</_><_>8 4 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 7 -1.0</_><_>10 5 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 9 13 -1.0</_><_>9 3 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>11 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 6 -1.0</_><_>10 3 1 3 2.0</_><_>11 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 5 -1.0</_><_>8 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>0 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 6 -1.0</_><_>6 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 3 -1.0</_><_>2 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>12 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 4 2 -1.0</_><_>9 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 8 -1.0</_><_>14 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 1 -1.0</_><_>9 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 7 -1.0</_><_>5 8 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 2 12 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 7 -1.0</_><_>0 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 4 -1.0</_><_>9 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 8 -1.0</_><_>0 5 6 4 2.0</_><_>6 9 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 5 12 -1.0</_><_>1 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 6 -1.0</_><_>4 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 8 -1.0</_><_>4 5 6 4 2.0</_><_>10 9 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 2 4 -1.0</_><_>5 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 8 4 -1.0</_><_>2 6 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 12 -1.0</_><_>14 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 1 -1.0</_><_>9 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 3 12 -1.0</_><_>3 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 6 -1.0</_><_>2 2 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 2 -1.0</_><_>12 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 7 -1.0</_><_>11 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 5 -1.0</_><_>4 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 4 -1.0</_><_>3 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 6 -1.0</_><_>15 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 7 3 -1.0</_><_>9 3 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 9 -1.0</_><_>13 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 3 -1.0</_><_>13 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 3 -1.0</_><_>13 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 6 -1.0</_><_>2 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>0 5 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 14 7 2 -1.0</_><_>5 14 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 2 -1.0</_><_>4 7 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 4 -1.0</_><_>6 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 1 12 -1.0</_><_>5 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 11 12 -1.0</_><_>5 2 11 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 8 -1.0</_><_>2 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 7 -1.0</_><_>6 7 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 12 3 -1.0</_><_>7 12 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 1 9 -1.0</_><_>1 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 3 1 3 2.0</_><_>15 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 7 4 -1.0</_><_>0 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>1 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 4 -1.0</_><_>9 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 9 6 -1.0</_><_>7 0 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 8 -1.0</_><_>1 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 11 3 -1.0</_><_>5 9 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 4 2 -1.0</_><_>0 10 2 1 2.0</_><_>2 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 11 -1.0</_><_>13 1 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 15 -1.0</_><_>0 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 8 -1.0</_><_>8 6 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 5 -1.0</_><_>7 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 6 -1.0</_><_>4 6 3 3 2.0</_><_>7 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>9 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 9 -1.0</_><_>11 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 6 -1.0</_><_>8 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 3 -1.0</_><_>8 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 4 3 -1.0</_><_>8 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 6 -1.0</_><_>9 10 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 1 2 -1.0</_><_>1 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 12 2 -1.0</_><_>1 11 6 1 2.0</_><_>7 12 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 7 6 -1.0</_><_>3 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 5 -1.0</_><_>7 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 10 -1.0</_><_>1 2 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 1 2 -1.0</_><_>1 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 6 -1.0</_><_>4 7 6 3 2.0</_><_>10 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 8 4 -1.0</_><_>0 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 4 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 1 2 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 12 -1.0</_><_>6 7 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 7 -1.0</_><_>1 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 6 -1.0</_><_>7 6 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 5 -1.0</_><_>13 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>1 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 1 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 12 -1.0</_><_>14 4 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 15 -1.0</_><_>11 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 10 -1.0</_><_>15 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 4 -1.0</_><_>10 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 7 -1.0</_><_>14 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 1 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 4 2.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 5 3 -1.0</_><_>2 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>8 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 3 -1.0</_><_>4 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 1 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 6 -1.0</_><_>4 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 5 -1.0</_><_>4 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 4 -1.0</_><_>3 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 2 -1.0</_><_>10 1 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 3 -1.0</_><_>1 11 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>10 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 6 -1.0</_><_>4 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 1 3 -1.0</_><_>7 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 2 -1.0</_><_>2 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 5 12 -1.0</_><_>10 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 8 4 -1.0</_><_>0 12 4 2 2.0</_><_>4 14 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 6 -1.0</_><_>5 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 5 12 -1.0</_><_>0 4 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 6 -1.0</_><_>0 7 8 3 2.0</_><_>8 10 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 12 -1.0</_><_>13 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 11 6 -1.0</_><_>4 10 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 2 4 -1.0</_><_>0 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>0 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>10 6 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 11 -1.0</_><_>2 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 7 -1.0</_><_>2 5 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 3 -1.0</_><_>10 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 3 11 -1.0</_><_>12 2 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 1 -1.0</_><_>12 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 3 -1.0</_><_>12 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 5 -1.0</_><_>6 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 5 -1.0</_><_>10 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 5 -1.0</_><_>6 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 4 -1.0</_><_>7 3 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 10 2 3 -1.0</_><_>11 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 16 -1.0</_><_>11 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 4 -1.0</_><_>15 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 2 1 -1.0</_><_>4 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 6 -1.0</_><_>0 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 6 -1.0</_><_>4 5 5 3 2.0</_><_>9 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 7 -1.0</_><_>7 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 5 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 7 9 -1.0</_><_>9 6 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 6 -1.0</_><_>7 6 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 12 -1.0</_><_>0 4 8 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 7 -1.0</_><_>3 5 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 7 -1.0</_><_>12 6 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 2 -1.0</_><_>2 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 2 -1.0</_><_>0 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 16 -1.0</_><_>0 0 1 16 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 6 -1.0</_><_>3 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 5 2 -1.0</_><_>4 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 1 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>12 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 2 -1.0</_><_>9 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 9 -1.0</_><_>14 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 5 -1.0</_><_>2 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 1 -1.0</_><_>7 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 4 -1.0</_><_>4 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 10 -1.0</_><_>3 6 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 4 -1.0</_><_>7 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 8 -1.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 7 4 -1.0</_><_>5 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 5 -1.0</_><_>3 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 10 10 -1.0</_><_>3 2 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 1 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 8 10 -1.0</_><_>2 6 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 7 -1.0</_><_>1 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 8 -1.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>12 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 3 -1.0</_><_>10 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 9 6 -1.0</_><_>5 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 4 2 -1.0</_><_>7 9 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 4 -1.0</_><_>6 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 8 -1.0</_><_>2 1 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 1 -1.0</_><_>3 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 5 -1.0</_><_>3 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 5 2 -1.0</_><_>6 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 8 -1.0</_><_>0 0 16 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 14 -1.0</_><_>14 2 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 10 4 -1.0</_><_>0 12 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 6 3 -1.0</_><_>5 13 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 2 -1.0</_><_>12 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 5 -1.0</_><_>10 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 8 9 -1.0</_><_>8 0 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 3 -1.0</_><_>8 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 3 -1.0</_><_>11 6 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 2 -1.0</_><_>5 7 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 12 12 -1.0</_><_>0 4 12 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 14 2 -1.0</_><_>0 8 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 11 3 -1.0</_><_>1 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 9 6 -1.0</_><_>9 10 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 9 -1.0</_><_>1 10 15 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 3 -1.0</_><_>4 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 1 3 -1.0</_><_>7 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 6 -1.0</_><_>4 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 5 2 -1.0</_><_>3 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 6 3 -1.0</_><_>4 12 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 11 7 3 -1.0</_><_>9 12 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 6 -1.0</_><_>4 2 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 12 -1.0</_><_>8 4 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 11 8 -1.0</_><_>2 8 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 9 -1.0</_><_>2 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 1 14 -1.0</_><_>5 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 2 -1.0</_><_>12 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 2 -1.0</_><_>12 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 9 3 -1.0</_><_>0 11 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 12 -1.0</_><_>10 8 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 4 -1.0</_><_>0 3 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 1 6 -1.0</_><_>5 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 3 6 -1.0</_><_>3 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 6 -1.0</_><_>1 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 12 -1.0</_><_>4 0 2 6 2.0</_><_>6 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 10 -1.0</_><_>9 6 1 5 2.0</_><_>10 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 11 -1.0</_><_>2 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 3 -1.0</_><_>2 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 6 -1.0</_><_>6 6 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 4 -1.0</_><_>7 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 11 -1.0</_><_>12 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 4 -1.0</_><_>10 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 9 -1.0</_><_>2 6 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 3 -1.0</_><_>15 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 4 -1.0</_><_>4 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>5 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 13 2 -1.0</_><_>3 13 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 11 9 -1.0</_><_>3 10 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 6 -1.0</_><_>1 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 3 -1.0</_><_>7 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 4 -1.0</_><_>5 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 11 -1.0</_><_>12 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 12 11 -1.0</_><_>8 3 4 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 6 -1.0</_><_>8 9 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 4 -1.0</_><_>12 1 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>2 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 8 -1.0</_><_>4 5 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 4 -1.0</_><_>2 7 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 9 7 -1.0</_><_>5 0 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 8 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 4 -1.0</_><_>3 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 4 6 -1.0</_><_>4 1 2 3 2.0</_><_>6 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 3 -1.0</_><_>8 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 3 -1.0</_><_>2 6 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 6 -1.0</_><_>1 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 10 2 -1.0</_><_>0 8 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 5 -1.0</_><_>13 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 5 4 -1.0</_><_>11 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 1 2 -1.0</_><_>12 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 2 -1.0</_><_>15 4 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 4 3 -1.0</_><_>10 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 11 -1.0</_><_>1 1 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 12 -1.0</_><_>0 1 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 3 2 -1.0</_><_>5 4 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>7 7 3 3 2.0</_><_>10 10 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 14 11 -1.0</_><_>1 5 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 9 -1.0</_><_>15 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 8 -1.0</_><_>0 3 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 3 -1.0</_><_>12 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 11 9 -1.0</_><_>5 3 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 3 13 -1.0</_><_>10 2 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 2 -1.0</_><_>1 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 1 3 -1.0</_><_>1 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 9 -1.0</_><_>0 10 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 9 -1.0</_><_>2 10 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 5 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 10 4 -1.0</_><_>6 6 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 8 6 -1.0</_><_>1 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 2 2 -1.0</_><_>0 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 8 -1.0</_><_>11 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 4 -1.0</_><_>1 6 2 2 2.0</_><_>3 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 2 -1.0</_><_>1 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 4 -1.0</_><_>8 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 6 2 -1.0</_><_>7 11 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 13 12 -1.0</_><_>2 6 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 8 -1.0</_><_>2 3 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 7 -1.0</_><_>0 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 2 -1.0</_><_>9 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>9 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 4 -1.0</_><_>12 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 2 8 -1.0</_><_>5 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 12 -1.0</_><_>15 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 13 -1.0</_><_>12 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 4 -1.0</_><_>7 1 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 10 4 -1.0</_><_>2 8 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 7 -1.0</_><_>3 2 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 10 -1.0</_><_>2 1 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 8 -1.0</_><_>2 7 6 4 2.0</_><_>8 11 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 6 -1.0</_><_>4 7 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 3 -1.0</_><_>5 5 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 10 -1.0</_><_>12 6 2 5 2.0</_><_>14 11 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 6 -1.0</_><_>7 8 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 3 12 -1.0</_><_>5 0 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 8 -1.0</_><_>4 5 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 3 -1.0</_><_>5 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 10 -1.0</_><_>1 6 1 5 2.0</_><_>2 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 15 -1.0</_><_>1 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 4 3 -1.0</_><_>8 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 4 4 -1.0</_><_>1 7 2 2 2.0</_><_>3 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 1 6 -1.0</_><_>1 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 11 6 -1.0</_><_>1 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 1 12 -1.0</_><_>10 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 8 -1.0</_><_>3 7 4 4 2.0</_><_>7 11 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 9 -1.0</_><_>15 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 9 3 -1.0</_><_>0 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 6 -1.0</_><_>4 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 10 2 2 -1.0</_><_>13 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 9 -1.0</_><_>11 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 3 -1.0</_><_>1 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 8 -1.0</_><_>1 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 11 2 -1.0</_><_>3 12 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 6 4 -1.0</_><_>4 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 8 -1.0</_><_>4 5 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>9 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 10 -1.0</_><_>9 3 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 8 -1.0</_><_>4 6 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 1 -1.0</_><_>8 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 2 -1.0</_><_>8 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>3 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 6 -1.0</_><_>3 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 10 3 -1.0</_><_>2 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 1 -1.0</_><_>12 4 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 5 2 -1.0</_><_>8 0 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 7 2 -1.0</_><_>6 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 9 3 -1.0</_><_>0 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 3 -1.0</_><_>11 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 4 7 -1.0</_><_>11 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 2 4 -1.0</_><_>0 8 1 2 2.0</_><_>1 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 4 -1.0</_><_>0 8 8 2 2.0</_><_>8 10 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 13 -1.0</_><_>0 2 8 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 15 -1.0</_><_>8 0 4 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 10 -1.0</_><_>5 1 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 2 -1.0</_><_>2 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>2 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 10 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 1 6 -1.0</_><_>10 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 9 -1.0</_><_>12 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 3 3 -1.0</_><_>5 12 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 2 -1.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 5 2 -1.0</_><_>5 5 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 9 -1.0</_><_>13 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 1 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 6 -1.0</_><_>4 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>7 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 7 12 -1.0</_><_>0 7 7 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 7 -1.0</_><_>1 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 12 -1.0</_><_>1 4 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 6 -1.0</_><_>12 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 2 -1.0</_><_>9 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 7 -1.0</_><_>2 8 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 5 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 1 6 -1.0</_><_>5 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 16 4 -1.0</_><_>0 11 16 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 2 -1.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 6 -1.0</_><_>5 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 2 -1.0</_><_>12 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 2 -1.0</_><_>4 6 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 12 -1.0</_><_>0 0 7 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 7 -1.0</_><_>6 1 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 6 -1.0</_><_>7 4 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 7 3 -1.0</_><_>5 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>6 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 9 4 -1.0</_><_>9 3 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 9 1 2 -1.0</_><_>11 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 10 10 -1.0</_><_>5 4 5 5 2.0</_><_>10 9 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 9 4 -1.0</_><_>10 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 12 -1.0</_><_>8 0 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 7 -1.0</_><_>5 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 12 -1.0</_><_>7 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 6 -1.0</_><_>2 8 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 15 -1.0</_><_>14 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 2 4 -1.0</_><_>6 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 10 12 -1.0</_><_>1 5 10 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 5 8 -1.0</_><_>4 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 12 6 -1.0</_><_>3 4 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 11 -1.0</_><_>0 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 2 2 -1.0</_><_>2 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 6 -1.0</_><_>0 10 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 6 -1.0</_><_>3 6 6 3 2.0</_><_>9 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 7 6 -1.0</_><_>5 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 4 2 -1.0</_><_>9 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 9 12 -1.0</_><_>7 0 3 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 3 -1.0</_><_>4 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 12 -1.0</_><_>13 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 2 -1.0</_><_>12 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 2 -1.0</_><_>5 7 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 3 -1.0</_><_>0 3 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 3 3 -1.0</_><_>11 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 7 4 -1.0</_><_>6 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 7 2 -1.0</_><_>4 11 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 2 -1.0</_><_>14 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 12 -1.0</_><_>12 4 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 4 -1.0</_><_>3 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 8 -1.0</_><_>1 6 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 4 9 -1.0</_><_>9 8 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 4 -1.0</_><_>13 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 2 -1.0</_><_>9 10 3 1 2.0</_><_>12 11 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 7 12 -1.0</_><_>9 3 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 7 3 -1.0</_><_>8 11 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 4 10 -1.0</_><_>9 4 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 13 4 2 -1.0</_><_>9 13 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 13 2 -1.0</_><_>1 13 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 12 4 -1.0</_><_>4 12 6 2 2.0</_><_>10 14 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 2 2 -1.0</_><_>3 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 11 6 -1.0</_><_>1 8 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 9 -1.0</_><_>7 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 5 2.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 6 -1.0</_><_>8 7 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 12 -1.0</_><_>14 4 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 6 -1.0</_><_>5 6 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 12 -1.0</_><_>0 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>2 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 8 -1.0</_><_>4 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 4 -1.0</_><_>4 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 3 -1.0</_><_>11 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 6 -1.0</_><_>5 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 6 -1.0</_><_>7 2 1 3 2.0</_><_>8 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 7 -1.0</_><_>6 0 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 3 -1.0</_><_>10 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 1 6 -1.0</_><_>5 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 4 -1.0</_><_>3 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 9 -1.0</_><_>14 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 10 -1.0</_><_>7 0 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 10 -1.0</_><_>3 2 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 8 6 -1.0</_><_>6 2 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 15 -1.0</_><_>14 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 1 -1.0</_><_>2 12 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 4 -1.0</_><_>13 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 5 -1.0</_><_>2 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 3 -1.0</_><_>13 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 6 -1.0</_><_>15 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 4 12 -1.0</_><_>10 2 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 5 2 -1.0</_><_>8 11 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 9 -1.0</_><_>6 6 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 11 -1.0</_><_>2 3 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 9 -1.0</_><_>6 4 3 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 4 6 -1.0</_><_>3 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 7 6 -1.0</_><_>5 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 6 -1.0</_><_>6 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 9 -1.0</_><_>14 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 1 -1.0</_><_>3 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>6 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 10 6 -1.0</_><_>0 8 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 1 -1.0</_><_>11 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 2 -1.0</_><_>0 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 2 4 -1.0</_><_>8 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 2 -1.0</_><_>4 4 1 1 2.0</_><_>5 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 15 -1.0</_><_>1 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 5 2 -1.0</_><_>3 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 13 6 2 -1.0</_><_>9 13 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 3 -1.0</_><_>2 1 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 10 -1.0</_><_>12 6 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 2 -1.0</_><_>0 4 3 1 2.0</_><_>3 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 6 1 -1.0</_><_>5 14 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 10 7 -1.0</_><_>5 3 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 6 -1.0</_><_>5 1 4 3 2.0</_><_>9 4 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 6 -1.0</_><_>4 7 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 3 -1.0</_><_>0 8 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 4 10 -1.0</_><_>7 0 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 2 -1.0</_><_>3 4 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 8 -1.0</_><_>1 6 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>12 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 4 3 -1.0</_><_>3 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 9 6 -1.0</_><_>1 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 6 -1.0</_><_>7 5 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 9 -1.0</_><_>7 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 1 -1.0</_><_>11 0 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 2 2 -1.0</_><_>4 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 8 9 -1.0</_><_>3 4 8 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 2 -1.0</_><_>6 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 4 3 -1.0</_><_>10 11 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 15 -1.0</_><_>1 5 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 4 -1.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 6 1 -1.0</_><_>3 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 9 -1.0</_><_>12 6 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 1 -1.0</_><_>11 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 0 1 6 2.0</_><_>15 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 12 -1.0</_><_>1 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 1 -1.0</_><_>5 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 3 -1.0</_><_>1 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 3 -1.0</_><_>1 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 4 -1.0</_><_>2 9 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 14 -1.0</_><_>4 2 4 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 15 -1.0</_><_>5 1 5 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 3 -1.0</_><_>2 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 9 -1.0</_><_>2 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 6 -1.0</_><_>2 8 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 11 -1.0</_><_>2 0 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 4 7 -1.0</_><_>11 2 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 3 -1.0</_><_>10 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 2 4 -1.0</_><_>0 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 10 -1.0</_><_>11 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 3 -1.0</_><_>0 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 7 -1.0</_><_>3 8 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 8 5 -1.0</_><_>1 8 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 6 -1.0</_><_>15 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 1 -1.0</_><_>1 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 6 -1.0</_><_>5 5 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 2 -1.0</_><_>10 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 10 6 -1.0</_><_>2 8 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 16 7 -1.0</_><_>0 6 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>6 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 1 6 -1.0</_><_>12 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 2 -1.0</_><_>3 4 5 1 2.0</_><_>8 5 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 6 5 -1.0</_><_>9 2 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 2 -1.0</_><_>11 0 1 1 2.0</_><_>12 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 1 3 -1.0</_><_>5 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 4 -1.0</_><_>2 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 4 6 -1.0</_><_>7 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 8 -1.0</_><_>10 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 9 -1.0</_><_>0 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 9 4 4 -1.0</_><_>12 9 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 10 -1.0</_><_>11 4 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 6 -1.0</_><_>12 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 3 -1.0</_><_>14 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 3 13 -1.0</_><_>4 3 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 6 -1.0</_><_>1 2 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 6 -1.0</_><_>1 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 6 -1.0</_><_>6 8 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 4 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 3 -1.0</_><_>4 10 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 1 3 -1.0</_><_>6 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 10 8 -1.0</_><_>1 5 5 4 2.0</_><_>6 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 9 6 -1.0</_><_>8 5 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 13 2 -1.0</_><_>3 8 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 9 4 -1.0</_><_>3 9 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 9 3 -1.0</_><_>1 12 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 10 10 -1.0</_><_>2 3 10 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 10 -1.0</_><_>4 2 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 6 2 -1.0</_><_>1 2 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 9 -1.0</_><_>6 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 5 -1.0</_><_>7 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 6 -1.0</_><_>7 8 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 3 -1.0</_><_>5 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 6 -1.0</_><_>10 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 4 -1.0</_><_>0 4 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 9 -1.0</_><_>13 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 6 -1.0</_><_>3 5 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 11 -1.0</_><_>0 1 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 8 -1.0</_><_>7 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 9 -1.0</_><_>14 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 5 6 -1.0</_><_>7 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 1 6 -1.0</_><_>1 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 3 5 -1.0</_><_>10 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 4 2 -1.0</_><_>3 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 7 2 -1.0</_><_>7 7 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>2 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 8 -1.0</_><_>2 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 2 -1.0</_><_>2 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 3 -1.0</_><_>12 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 8 -1.0</_><_>8 4 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 3 -1.0</_><_>0 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 12 -1.0</_><_>14 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 8 -1.0</_><_>2 6 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 2 -1.0</_><_>14 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 6 -1.0</_><_>4 9 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 3 -1.0</_><_>4 9 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 2 -1.0</_><_>6 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 8 -1.0</_><_>2 6 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 10 -1.0</_><_>12 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 9 -1.0</_><_>14 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 4 -1.0</_><_>1 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 5 -1.0</_><_>2 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 2 -1.0</_><_>2 5 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 15 3 -1.0</_><_>5 11 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 15 3 1 -1.0</_><_>9 15 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 15 2 -1.0</_><_>0 14 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 3 -1.0</_><_>6 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 2 -1.0</_><_>6 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 12 -1.0</_><_>14 0 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 5 -1.0</_><_>7 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 2 -1.0</_><_>3 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 12 2 -1.0</_><_>3 4 6 1 2.0</_><_>9 5 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 2 -1.0</_><_>9 6 3 1 2.0</_><_>12 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 2 -1.0</_><_>7 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 4 -1.0</_><_>10 9 1 2 2.0</_><_>11 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 6 -1.0</_><_>0 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 4 -1.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 2 -1.0</_><_>5 4 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 3 2.0</_><_>7 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 6 -1.0</_><_>1 2 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 6 -1.0</_><_>11 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>13 8 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 4 -1.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 3 12 -1.0</_><_>12 2 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 4 13 -1.0</_><_>9 2 2 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 2 -1.0</_><_>0 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 2 4 -1.0</_><_>6 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 1 10 -1.0</_><_>8 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 6 10 -1.0</_><_>6 1 3 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 3 -1.0</_><_>6 4 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 2 2 -1.0</_><_>5 4 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 2 -1.0</_><_>14 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>6 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 3 -1.0</_><_>5 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 3 -1.0</_><_>5 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 11 3 -1.0</_><_>5 11 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 3 -1.0</_><_>5 8 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 6 -1.0</_><_>5 10 1 3 2.0</_><_>6 13 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>3 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 8 4 -1.0</_><_>0 6 4 2 2.0</_><_>4 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 1 12 -1.0</_><_>6 1 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 4 15 -1.0</_><_>2 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 6 -1.0</_><_>5 1 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 3 14 -1.0</_><_>12 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 2 12 -1.0</_><_>4 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 7 -1.0</_><_>0 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 9 2 -1.0</_><_>2 0 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 3 -1.0</_><_>6 4 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>13 8 1 2 9.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
