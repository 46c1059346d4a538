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
  <stageNum>34</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 0.261021644</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 -0.127329424</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 0.145459741</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 0.0509336442</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 -0.145359889</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 -0.1604819</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 0.356455505</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 7 0.21327281</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.211395323</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 0.153923869</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 10 -0.169780284</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 11 -0.295486063</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.15314698</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 12 -0.621085107</internalNodes>
          <leafValues>0.919739723 -0.786641955</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.192524686</internalNodes>
          <leafValues>0.832555056 -0.349685162</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0134118609</internalNodes>
          <leafValues>0.673869133 -0.188078389</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0114434073</internalNodes>
          <leafValues>0.631142497 -0.218511626</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00150611938</internalNodes>
          <leafValues>-0.305814117 0.377283394</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.00463091023</internalNodes>
          <leafValues>-0.329784721 0.264124602</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.00309001072</internalNodes>
          <leafValues>0.400500387 -0.230036333</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.0074574491</internalNodes>
          <leafValues>0.807444751 -0.103800423</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00739090517</internalNodes>
          <leafValues>0.458696336 -0.139517143</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.00583736133</internalNodes>
          <leafValues>-0.131813481 0.509741902</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.88982987</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 -0.150429994</internalNodes>
          <leafValues>0.91667521 -0.728926957</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.213131055</internalNodes>
          <leafValues>0.842092037 -0.376948237</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.00377622247</internalNodes>
          <leafValues>-0.319118023 0.444672585</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.160750613</internalNodes>
          <leafValues>-0.438492298 0.334814429</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0054412731</internalNodes>
          <leafValues>0.615688205 -0.185657501</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.00111158029</internalNodes>
          <leafValues>-0.233566791 0.342089444</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.00434660818</internalNodes>
          <leafValues>-0.114594981 0.630619407</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.0266804211</internalNodes>
          <leafValues>0.462751538 -0.135254696</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.00459300727</internalNodes>
          <leafValues>-0.137008339 0.414752245</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00203320268</internalNodes>
          <leafValues>0.262616277 -0.217040852</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0750371292</internalNodes>
          <leafValues>0.610716879 -0.0820728838</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0336674415</internalNodes>
          <leafValues>0.373414546 -0.11885912</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00139890448</internalNodes>
          <leafValues>-0.148893133 0.308059365</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00116387394</internalNodes>
          <leafValues>0.493579 -0.138438925</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.0241806358</internalNodes>
          <leafValues>0.104708135 -0.500410736</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.00100619695</internalNodes>
          <leafValues>0.304041624 -0.156762525</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-2.03876019</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 38 -0.842772603</internalNodes>
          <leafValues>0.889517307 -0.760143876</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.1003213</internalNodes>
          <leafValues>0.762357235 -0.368022144</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0215211101</internalNodes>
          <leafValues>0.62455976 -0.15442501</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.012436186</internalNodes>
          <leafValues>-0.122893803 0.70146513</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.0111132842</internalNodes>
          <leafValues>-0.438902497 0.222636297</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00632276852</internalNodes>
          <leafValues>0.38538146 -0.194625273</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00487461174</internalNodes>
          <leafValues>0.323174804 -0.197362065</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.00163084536</internalNodes>
          <leafValues>0.245491013 -0.294878453</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00762524595</internalNodes>
          <leafValues>0.566708267 -0.103258073</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0106656868</internalNodes>
          <leafValues>0.144687817 -0.36145556</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0102319084</internalNodes>
          <leafValues>-0.0699965581 0.626582742</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00176394847</internalNodes>
          <leafValues>0.436130077 -0.0732070431</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.00128565473</internalNodes>
          <leafValues>-0.150703266 0.298115164</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00428664871</internalNodes>
          <leafValues>-0.689097762 0.0514963455</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.000697894604</internalNodes>
          <leafValues>0.171617985 -0.194235235</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00613206998</internalNodes>
          <leafValues>0.582312167 -0.0537651964</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0128443278</internalNodes>
          <leafValues>0.272295564 -0.122855872</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.0852362067</internalNodes>
          <leafValues>-0.448955178 0.0826444477</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.00509209093</internalNodes>
          <leafValues>0.374976695 -0.0884236544</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.00449754111</internalNodes>
          <leafValues>-0.45429197 0.0676864013</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0255205762</internalNodes>
          <leafValues>0.207725972 -0.148720458</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.0034403177</internalNodes>
          <leafValues>0.0787724927 -0.387676805</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.0643119365</internalNodes>
          <leafValues>0.500722528 -0.0660615563</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0131080672</internalNodes>
          <leafValues>0.439430654 -0.0634757876</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.86564136</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 62 -0.489748955</internalNodes>
          <leafValues>0.871702492 -0.763622403</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.0680006519</internalNodes>
          <leafValues>0.519322038 -0.474046588</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.181825429</internalNodes>
          <leafValues>0.621053815 -0.160365522</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.0117592737</internalNodes>
          <leafValues>0.358974159 -0.205661491</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.0157802068</internalNodes>
          <leafValues>0.567183077 -0.123223521</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.0125272442</internalNodes>
          <leafValues>0.139918327 -0.46365574</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.00576402154</internalNodes>
          <leafValues>-0.180626839 0.295180589</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.012637916</internalNodes>
          <leafValues>-0.119383715 0.466463894</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00392341986</internalNodes>
          <leafValues>-0.145515248 0.30912748</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0341110453</internalNodes>
          <leafValues>-0.801272094 0.0556940697</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.0139244888</internalNodes>
          <leafValues>-0.130072966 0.395425439</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.033987388</internalNodes>
          <leafValues>0.0725236759 -0.634812713</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.722543836</internalNodes>
          <leafValues>0.0419598892 -0.739129305</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.0911247581</internalNodes>
          <leafValues>-0.583993554 0.0527867153</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.0511985868</internalNodes>
          <leafValues>0.0659405217 -0.509107888</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.00587454159</internalNodes>
          <leafValues>-0.197678566 0.179862291</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0878106803</internalNodes>
          <leafValues>-0.695880175 0.058379326</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.00557742734</internalNodes>
          <leafValues>-0.135124102 0.281371653</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.0233811215</internalNodes>
          <leafValues>0.0853386 -0.421243697</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.0686979145</internalNodes>
          <leafValues>-0.625242352 0.0486862771</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.00142599444</internalNodes>
          <leafValues>0.0648849308 -0.475478709</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00182605302</internalNodes>
          <leafValues>0.0457336642 -0.556526065</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.00488579087</internalNodes>
          <leafValues>-0.123711355 0.24155353</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.00111569208</internalNodes>
          <leafValues>0.126474351 -0.259677827</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0468340814</internalNodes>
          <leafValues>-0.292776227 0.0959419161</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.00128354272</internalNodes>
          <leafValues>0.163683638 -0.223428249</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.0136057474</internalNodes>
          <leafValues>-0.096909523 0.382906467</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.112443894</internalNodes>
          <leafValues>0.0462578051 -0.651367545</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.0173290297</internalNodes>
          <leafValues>-0.088690035 0.381713063</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.8572911</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 91 -0.955257177</internalNodes>
          <leafValues>0.68251431 -0.61477983</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.0587171242</internalNodes>
          <leafValues>0.534526348 -0.4031789</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.00759216212</internalNodes>
          <leafValues>0.277730823 -0.342157066</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.00402217545</internalNodes>
          <leafValues>-0.20751144 0.440617234</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.00234146346</internalNodes>
          <leafValues>-0.304683387 0.237561062</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.172522396</internalNodes>
          <leafValues>-0.797336996 0.0844903365</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.0155835953</internalNodes>
          <leafValues>0.245644927 -0.239178926</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.00183730037</internalNodes>
          <leafValues>-0.202817723 0.263650388</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.00196276652</internalNodes>
          <leafValues>-0.132820666 0.355126619</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.126111224</internalNodes>
          <leafValues>-0.456521362 0.100089036</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.00628950028</internalNodes>
          <leafValues>-0.168436944 0.253257394</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.015545141</internalNodes>
          <leafValues>-0.0895061493 0.453076452</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00513907243</internalNodes>
          <leafValues>0.305476308 -0.114122696</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.0111493757</internalNodes>
          <leafValues>-0.0817008466 0.439017326</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.0588011891</internalNodes>
          <leafValues>0.105746716 -0.362397343</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.000422685291</internalNodes>
          <leafValues>-0.206440061 0.162766278</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.00421630125</internalNodes>
          <leafValues>-0.210139409 0.147380099</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.417786092</internalNodes>
          <leafValues>-0.75060004 0.0462947562</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.0215248056</internalNodes>
          <leafValues>0.0709939525 -0.446610808</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.00219067326</internalNodes>
          <leafValues>-0.107170172 0.358961612</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.00889784284</internalNodes>
          <leafValues>0.284880698 -0.116807751</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.1045551</internalNodes>
          <leafValues>-0.706279099 0.0469886661</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00523007195</internalNodes>
          <leafValues>0.384072453 -0.0983704478</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.148875087</internalNodes>
          <leafValues>-0.927017272 0.0327070579</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.0153936343</internalNodes>
          <leafValues>0.204247475 -0.158353746</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0245219767</internalNodes>
          <leafValues>0.166813597 -0.195402414</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0215516314</internalNodes>
          <leafValues>-0.369897962 0.0791613013</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.0176371895</internalNodes>
          <leafValues>0.069030948 -0.367655456</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.000714240945</internalNodes>
          <leafValues>0.181734398 -0.155713856</leafValues></_>
        <_>
          <internalNodes>0 -1 120 8.46295516e-05</internalNodes>
          <leafValues>-0.147717625 0.189286128</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00620136131</internalNodes>
          <leafValues>-0.112885498 0.247974202</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.0365987122</internalNodes>
          <leafValues>0.126569659 -0.231602922</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.329194844</internalNodes>
          <leafValues>-0.71759665 0.0357435085</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.00692114001</internalNodes>
          <leafValues>-0.170870826 0.143710688</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.0527585037</internalNodes>
          <leafValues>0.0427910648 -0.689921439</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0011001972</internalNodes>
          <leafValues>-0.114453532 0.252656341</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.183559626</internalNodes>
          <leafValues>-0.662642777 0.0411048494</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00217123237</internalNodes>
          <leafValues>0.0552815571 -0.439136088</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0724955946</internalNodes>
          <leafValues>0.0481822863 -0.422459841</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.0782905892</internalNodes>
          <leafValues>-0.696055472 0.0302586947</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.81889403</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 131 -0.100926757</internalNodes>
          <leafValues>0.765506148 -0.68485719</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.727279544</internalNodes>
          <leafValues>0.627072275 -0.352552623</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.00197808724</internalNodes>
          <leafValues>0.296829373 -0.343797147</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.140251368</internalNodes>
          <leafValues>0.502322197 -0.201304123</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.879266024</internalNodes>
          <leafValues>0.582171857 -0.0886952505</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.00737873837</internalNodes>
          <leafValues>-0.118927687 0.438107938</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.00177206204</internalNodes>
          <leafValues>-0.12349724 0.306623727</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.0387145057</internalNodes>
          <leafValues>0.0571581386 -0.748849392</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.0129574277</internalNodes>
          <leafValues>-0.113419481 0.412590861</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.00121397525</internalNodes>
          <leafValues>0.175289571 -0.201868638</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.00619478337</internalNodes>
          <leafValues>-0.126031816 0.28268519</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.0419713855</internalNodes>
          <leafValues>-0.182806253 0.185721472</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00872336049</internalNodes>
          <leafValues>0.132572949 -0.276620626</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0117201526</internalNodes>
          <leafValues>-0.0853853971 0.441528171</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00430970453</internalNodes>
          <leafValues>0.298751414 -0.119189098</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.100926757</internalNodes>
          <leafValues>-0.263079852 0.140398949</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0401765443</internalNodes>
          <leafValues>0.231211275 -0.144943133</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.0213607028</internalNodes>
          <leafValues>0.0673670173 -0.419813424</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00495778304</internalNodes>
          <leafValues>-0.596223354 0.0402655639</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.180370703</internalNodes>
          <leafValues>0.0454675071 -0.519917428</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.0758889839</internalNodes>
          <leafValues>-0.433399975 0.0530768111</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0861811936</internalNodes>
          <leafValues>-0.438845813 0.0583508983</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.0126900133</internalNodes>
          <leafValues>-0.12854296 0.198644742</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.106653184</internalNodes>
          <leafValues>0.0482212715 -0.591353655</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.00750908535</internalNodes>
          <leafValues>-0.0846806765 0.28454271</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.163766354</internalNodes>
          <leafValues>0.0662621409 -0.382620007</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.00778563973</internalNodes>
          <leafValues>-0.088280417 0.302688688</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.00686798338</internalNodes>
          <leafValues>-0.168239877 0.146464229</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.192148969</internalNodes>
          <leafValues>0.739664257 -0.0329129808</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0082985647</internalNodes>
          <leafValues>0.148817748 -0.167856365</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.00572892185</internalNodes>
          <leafValues>-0.0930755883 0.282019526</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.0943590701</internalNodes>
          <leafValues>-0.0463435575 0.528388441</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.00158041739</internalNodes>
          <leafValues>0.0496062078 -0.50763756</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.126025736</internalNodes>
          <leafValues>-0.0434254296 0.625664175</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.0029759584</internalNodes>
          <leafValues>0.0483689345 -0.514448941</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.000722449739</internalNodes>
          <leafValues>-0.0844698697 0.260813177</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.001209824</internalNodes>
          <leafValues>0.13414593 -0.212084591</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.00105981959</internalNodes>
          <leafValues>-0.0962166861 0.244847909</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.0439684018</internalNodes>
          <leafValues>0.0762479529 -0.315229386</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0414028764</internalNodes>
          <leafValues>-0.779519737 0.0245974436</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.0649923831</internalNodes>
          <leafValues>-0.282430917 0.0714890584</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.00178941968</internalNodes>
          <leafValues>-0.264610887 0.0850219429</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.000578252017</internalNodes>
          <leafValues>-0.112666972 0.21455881</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0283508375</internalNodes>
          <leafValues>0.133180499 -0.163898006</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.00359207112</internalNodes>
          <leafValues>0.274961025 -0.0837820321</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.0517905578</internalNodes>
          <leafValues>-0.824146628 0.0280077383</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.00188813731</internalNodes>
          <leafValues>0.0418016538 -0.428714067</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.000642876839</internalNodes>
          <leafValues>0.231893867 -0.0865334123</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.82633257</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 179 -0.875403285</internalNodes>
          <leafValues>0.531096995 -0.619444609</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.164345115</internalNodes>
          <leafValues>0.440543264 -0.388424397</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.00197407324</internalNodes>
          <leafValues>-0.423296064 0.254507631</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0151745016</internalNodes>
          <leafValues>0.358457059 -0.197992504</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0195607506</internalNodes>
          <leafValues>0.118298694 -0.489870131</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.00521044806</internalNodes>
          <leafValues>-0.237231195 0.239091262</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.0660190582</internalNodes>
          <leafValues>-0.689321876 0.0720745996</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.00931100082</internalNodes>
          <leafValues>-0.137000158 0.322064102</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.00350134587</internalNodes>
          <leafValues>0.19009462 -0.202227056</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00398868043</internalNodes>
          <leafValues>-0.0904341862 0.408306539</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0114163086</internalNodes>
          <leafValues>-0.0768409595 0.414556324</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00100720394</internalNodes>
          <leafValues>0.28202489 -0.11952173</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.00456483429</internalNodes>
          <leafValues>-0.145120144 0.229605049</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.144075394</internalNodes>
          <leafValues>0.0461549461 -0.6971699</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0178349428</internalNodes>
          <leafValues>-0.731048107 0.0330716074</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.0174228661</internalNodes>
          <leafValues>0.0773361251 -0.343339711</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.322711796</internalNodes>
          <leafValues>-0.792232692 0.0298731718</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.00245724362</internalNodes>
          <leafValues>-0.119001023 0.272909939</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.00134463096</internalNodes>
          <leafValues>0.236165836 -0.139066696</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00061764702</internalNodes>
          <leafValues>0.188324764 -0.136352822</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.00387153681</internalNodes>
          <leafValues>0.164536729 -0.167568415</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0131390393</internalNodes>
          <leafValues>-0.553030968 0.0439222381</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.11546015</internalNodes>
          <leafValues>-0.535925567 0.0436393954</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.201631069</internalNodes>
          <leafValues>-0.616912007 0.0368899517</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.00166361383</internalNodes>
          <leafValues>-0.109509118 0.234744087</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.00180559885</internalNodes>
          <leafValues>-0.143331856 0.253629506</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.00227202522</internalNodes>
          <leafValues>0.232386693 -0.099591352</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.0013224401</internalNodes>
          <leafValues>-0.113042101 0.211097211</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.00542132929</internalNodes>
          <leafValues>0.317937165 -0.0722488165</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.00164744677</internalNodes>
          <leafValues>-0.0944484696 0.254693866</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.00469049346</internalNodes>
          <leafValues>0.058723826 -0.403862357</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.0518447943</internalNodes>
          <leafValues>-0.60781014 0.0329898931</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.0889998674</internalNodes>
          <leafValues>-0.0434697196 0.537187338</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00453129876</internalNodes>
          <leafValues>-0.569098413 0.0414151885</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.00194331794</internalNodes>
          <leafValues>0.256635845 -0.0797746778</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.119063705</internalNodes>
          <leafValues>-0.338413447 0.0615260899</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.157677278</internalNodes>
          <leafValues>-0.695021451 0.0270930268</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.00442578923</internalNodes>
          <leafValues>0.0829895511 -0.228641376</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0123000219</internalNodes>
          <leafValues>-0.469712257 0.0437394902</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.299203277</internalNodes>
          <leafValues>0.0240327921 -0.769957542</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.0336874425</internalNodes>
          <leafValues>-0.725562096 0.0222851317</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.114525661</internalNodes>
          <leafValues>-0.324434131 0.0602937117</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.00629526284</internalNodes>
          <leafValues>0.0407771431 -0.432611555</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.0647412017</internalNodes>
          <leafValues>0.0439185835 -0.425239384</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.000252040627</internalNodes>
          <leafValues>0.165836453 -0.128815353</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.114307031</internalNodes>
          <leafValues>-0.754085898 0.0257352553</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.00150418258</internalNodes>
          <leafValues>-0.106357478 0.197727948</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.00626489054</internalNodes>
          <leafValues>-0.0764024034 0.247175217</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.0079865139</internalNodes>
          <leafValues>-0.0632188097 0.32409662</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.205941945</internalNodes>
          <leafValues>0.0372576043 -0.52229625</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.00167295674</internalNodes>
          <leafValues>0.0463418216 -0.388413191</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.0100696981</internalNodes>
          <leafValues>0.147344917 -0.117874503</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00244143978</internalNodes>
          <leafValues>0.128795326 -0.140310735</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.124089308</internalNodes>
          <leafValues>-0.364516824 0.0494564958</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.0422941595</internalNodes>
          <leafValues>0.0471085124 -0.425074041</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00202899706</internalNodes>
          <leafValues>0.214790657 -0.0938129351</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.00478276424</internalNodes>
          <leafValues>-0.570308983 0.0341817178</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.00237781182</internalNodes>
          <leafValues>-0.763193965 0.0185186639</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.00341670867</internalNodes>
          <leafValues>0.166753605 -0.100284807</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.12569201</internalNodes>
          <leafValues>-0.566864908 0.02773441</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.0250449181</internalNodes>
          <leafValues>0.16212973 -0.0967048332</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.0207615942</internalNodes>
          <leafValues>-0.291012406 0.0596416704</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.00711876387</internalNodes>
          <leafValues>0.0916934758 -0.21045284</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.010893615</internalNodes>
          <leafValues>-0.403237343 0.0459046401</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>77</maxWeakCount>
      <stageThreshold>-1.66722512</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 243 -0.246098787</internalNodes>
          <leafValues>0.578594029 -0.530854166</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.0856083184</internalNodes>
          <leafValues>0.253344297 -0.50236398</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.00744080357</internalNodes>
          <leafValues>0.25720486 -0.389865786</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.000410441018</internalNodes>
          <leafValues>0.215920776 -0.38152194</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.0215760283</internalNodes>
          <leafValues>0.506489992 -0.112458237</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00272563426</internalNodes>
          <leafValues>-0.138753131 0.289230943</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.00972036831</internalNodes>
          <leafValues>0.327012002 -0.127362534</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.00184868427</internalNodes>
          <leafValues>-0.259000242 0.145265028</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.00173630123</internalNodes>
          <leafValues>-0.143619776 0.221883297</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.00115624047</internalNodes>
          <leafValues>-0.100204825 0.327441365</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00735459384</internalNodes>
          <leafValues>0.210329041 -0.15205656</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.165506005</internalNodes>
          <leafValues>0.0784355551 -0.395727903</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.000646487344</internalNodes>
          <leafValues>-0.129343987 0.206089348</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.0823575854</internalNodes>
          <leafValues>0.0479501262 -0.556347728</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.00406381581</internalNodes>
          <leafValues>0.286966562 -0.114532515</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.260007262</internalNodes>
          <leafValues>-0.707075715 0.0407781154</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.00583498832</internalNodes>
          <leafValues>0.114101306 -0.204522252</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00374530442</internalNodes>
          <leafValues>-0.0821386874 0.301170677</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0263562147</internalNodes>
          <leafValues>-0.329713404 0.0729083791</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00135115092</internalNodes>
          <leafValues>0.393797129 -0.0644590855</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.00865889341</internalNodes>
          <leafValues>-0.542020679 0.048891969</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.00147883059</internalNodes>
          <leafValues>0.214670613 -0.117743567</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0115413871</internalNodes>
          <leafValues>-0.564711213 0.0418576263</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.00557083357</internalNodes>
          <leafValues>-0.145270437 0.150426283</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.000979972421</internalNodes>
          <leafValues>-0.33312884 0.0604756102</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.00017086888</internalNodes>
          <leafValues>0.220605388 -0.0971077159</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.00222458364</internalNodes>
          <leafValues>-0.0990797505 0.209004149</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.00436285511</internalNodes>
          <leafValues>0.176092789 -0.11024335</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.00931493659</internalNodes>
          <leafValues>0.05727892 -0.356843412</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.0814566761</internalNodes>
          <leafValues>-0.444512129 0.0403317846</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.105183706</internalNodes>
          <leafValues>0.0272633936 -0.62050575</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.115123391</internalNodes>
          <leafValues>0.0339277498 -0.489989161</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00518936198</internalNodes>
          <leafValues>-0.103276514 0.207410619</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.246098787</internalNodes>
          <leafValues>-0.199598357 0.108476438</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0515490621</internalNodes>
          <leafValues>-0.0612119325 0.305698425</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.00865277834</internalNodes>
          <leafValues>0.195098519 -0.0971245542</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00109385862</internalNodes>
          <leafValues>-0.253059238 0.0698165447</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0081666261</internalNodes>
          <leafValues>-0.808878541 0.0185449235</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.266569793</internalNodes>
          <leafValues>-0.619152725 0.0206903592</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.308071375</internalNodes>
          <leafValues>0.265199989 -0.0668570772</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.122901827</internalNodes>
          <leafValues>-0.708963275 0.0276238769</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.00132999988</internalNodes>
          <leafValues>0.0549792014 -0.277484447</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.0266309399</internalNodes>
          <leafValues>0.226242721 -0.0796667486</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.0591291487</internalNodes>
          <leafValues>-0.221930861 0.078504622</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0159897581</internalNodes>
          <leafValues>0.185646147 -0.0819129795</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0087828273</internalNodes>
          <leafValues>-0.0965994522 0.183525681</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.0620841607</internalNodes>
          <leafValues>0.0722617283 -0.251533866</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.00108762085</internalNodes>
          <leafValues>0.272238582 -0.0593753941</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00561080407</internalNodes>
          <leafValues>-0.25321424 0.0766331777</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.122545898</internalNodes>
          <leafValues>-0.0312714688 0.601404488</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.0323116556</internalNodes>
          <leafValues>-0.630917728 0.0383153521</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.0129957451</internalNodes>
          <leafValues>-0.140450805 0.113065869</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.195986077</internalNodes>
          <leafValues>-0.484934062 0.0355366431</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.00497710612</internalNodes>
          <leafValues>-0.15893127 0.0936187506</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.00211039931</internalNodes>
          <leafValues>-0.0612344928 0.306296915</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00361523731</internalNodes>
          <leafValues>0.0203242581 -0.780346811</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.00184411509</internalNodes>
          <leafValues>-0.0603108406 0.255764276</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.00916789193</internalNodes>
          <leafValues>0.135084242 -0.121260494</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0177591648</internalNodes>
          <leafValues>0.259247899 -0.0648654774</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.087950334</internalNodes>
          <leafValues>-0.935646594 0.0170955826</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.00180888816</internalNodes>
          <leafValues>-0.0923302323 0.160356745</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.0805945992</internalNodes>
          <leafValues>0.0378239267 -0.407286644</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.35633719</internalNodes>
          <leafValues>0.336043715 -0.0442633815</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.0632220432</internalNodes>
          <leafValues>-0.77657795 0.0186453536</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.0285285953</internalNodes>
          <leafValues>0.0427961648 -0.306109697</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.157520682</internalNodes>
          <leafValues>0.0116818184 -1</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.0035771816</internalNodes>
          <leafValues>-0.454368144 0.0244972352</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.064725548</internalNodes>
          <leafValues>-0.588706553 0.020948451</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.000765705016</internalNodes>
          <leafValues>-0.0926589966 0.141938373</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.0462458357</internalNodes>
          <leafValues>0.0165679511 -0.832735777</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0046402989</internalNodes>
          <leafValues>-0.061436601 0.208705023</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.00333162677</internalNodes>
          <leafValues>-0.0838261768 0.19201833</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.0089927623</internalNodes>
          <leafValues>0.0399028063 -0.332703054</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.00433165859</internalNodes>
          <leafValues>0.0696758851 -0.190857008</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.0268492661</internalNodes>
          <leafValues>-0.0280822627 0.545908868</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.00106203812</internalNodes>
          <leafValues>0.0652239323 -0.239996463</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0648510158</internalNodes>
          <leafValues>-0.861358881 0.0162509494</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 20 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.65290594</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 320 -0.141173154</internalNodes>
          <leafValues>0.409477144 -0.568502545</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.549507022</internalNodes>
          <leafValues>0.369254857 -0.372940928</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.000783584546</internalNodes>
          <leafValues>0.206405237 -0.44763419</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00215187785</internalNodes>
          <leafValues>-0.303350061 0.198762268</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0113074239</internalNodes>
          <leafValues>0.332797945 -0.175328881</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.0167507753</internalNodes>
          <leafValues>0.109033272 -0.473206937</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.00691344496</internalNodes>
          <leafValues>-0.298041075 0.154056385</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0219222978</internalNodes>
          <leafValues>-0.453602552 0.0803130642</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.0197599232</internalNodes>
          <leafValues>-0.073189415 0.377723396</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0253235847</internalNodes>
          <leafValues>-0.0587412938 0.449447215</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.0781481415</internalNodes>
          <leafValues>0.0820322931 -0.33145982</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.00351027679</internalNodes>
          <leafValues>-0.198692262 0.120723352</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.0116329901</internalNodes>
          <leafValues>0.0509414412 -0.455483943</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.00123198098</internalNodes>
          <leafValues>-0.0994302854 0.224936083</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.00356141548</internalNodes>
          <leafValues>0.274253666 -0.0997110084</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.00360742165</internalNodes>
          <leafValues>0.324029952 -0.0676876083</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.00100979512</internalNodes>
          <leafValues>-0.102611057 0.190478951</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.140904129</internalNodes>
          <leafValues>0.0791170821 -0.297771186</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.0136104831</internalNodes>
          <leafValues>-0.149216086 0.139946863</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.00308271777</internalNodes>
          <leafValues>0.0455023609 -0.398688525</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.142628282</internalNodes>
          <leafValues>-0.516408026 0.0338293016</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.00875891373</internalNodes>
          <leafValues>-0.0573905893 0.339288384</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0150576392</internalNodes>
          <leafValues>-0.508740425 0.0350202098</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.236955747</internalNodes>
          <leafValues>-0.441650212 0.0347051509</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.00272380421</internalNodes>
          <leafValues>0.0921100751 -0.176741779</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.00336132012</internalNodes>
          <leafValues>-0.09914013 0.188419253</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.000840144348</internalNodes>
          <leafValues>0.155894548 -0.106401972</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.00214895885</internalNodes>
          <leafValues>-0.0871419087 0.189260051</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.199723184</internalNodes>
          <leafValues>0.0536926985 -0.33689779</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.111674979</internalNodes>
          <leafValues>0.0527850688 -0.388056993</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.117305666</internalNodes>
          <leafValues>-0.0287790764 0.5732252</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.00829974189</internalNodes>
          <leafValues>0.0475409217 -0.365784585</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00283542974</internalNodes>
          <leafValues>0.277853549 -0.0586413592</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.000972857408</internalNodes>
          <leafValues>0.105594903 -0.154132932</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0106862839</internalNodes>
          <leafValues>-0.390211433 0.0375336409</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.149736911</internalNodes>
          <leafValues>0.0331323296 -0.44626534</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.0551989228</internalNodes>
          <leafValues>-0.237591371 0.0765354186</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0191412643</internalNodes>
          <leafValues>-0.588038445 0.0248470642</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.0163526423</internalNodes>
          <leafValues>-0.100782566 0.140342996</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.0749728382</internalNodes>
          <leafValues>-0.520284712 0.0294758528</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.189228028</internalNodes>
          <leafValues>0.811104774 -0.0214111116</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.00331354607</internalNodes>
          <leafValues>0.0316349119 -0.527411461</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.00658327108</internalNodes>
          <leafValues>-0.0962522253 0.15305309</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00994526409</internalNodes>
          <leafValues>0.22153075 -0.0652458221</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.0938864797</internalNodes>
          <leafValues>0.453871012 -0.029762866</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.00396610331</internalNodes>
          <leafValues>0.0461307056 -0.310937196</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.302450359</internalNodes>
          <leafValues>-0.0245716553 0.55011189</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00390719995</internalNodes>
          <leafValues>-0.0620867424 0.222035691</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.0163567513</internalNodes>
          <leafValues>-0.764855981 0.0205824301</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.0163072459</internalNodes>
          <leafValues>-0.521091819 0.02352966</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.00431490038</internalNodes>
          <leafValues>-0.421605825 0.0276941229</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.066352345</internalNodes>
          <leafValues>-0.0246765781 0.557362974</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.00560828391</internalNodes>
          <leafValues>0.135547325 -0.0953455865</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0164887253</internalNodes>
          <leafValues>0.0454468764 -0.296860665</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.00472661061</internalNodes>
          <leafValues>0.203725353 -0.0677535012</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.00381288771</internalNodes>
          <leafValues>0.124738045 -0.111514695</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.0574684143</internalNodes>
          <leafValues>0.0709834397 -0.207683817</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.0293934233</internalNodes>
          <leafValues>0.0321067385 -0.379446</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.000887052156</internalNodes>
          <leafValues>0.196708441 -0.0627363771</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.00141111086</internalNodes>
          <leafValues>-0.0844523162 0.142010346</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.00979417283</internalNodes>
          <leafValues>0.0849732608 -0.139459923</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00124104263</internalNodes>
          <leafValues>-0.100829579 0.119462743</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0349682644</internalNodes>
          <leafValues>-0.0762044936 0.154635802</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.249547482</internalNodes>
          <leafValues>-0.431973904 0.0322533809</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.0102593182</internalNodes>
          <leafValues>-0.0404539332 0.300311208</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.0673127323</internalNodes>
          <leafValues>-0.416613132 0.0316048414</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.020952547</internalNodes>
          <leafValues>0.0143266562 -0.716717243</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.183196098</internalNodes>
          <leafValues>-0.427121907 0.022367822</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.00822649151</internalNodes>
          <leafValues>-0.21772331 0.0522978157</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.176281869</internalNodes>
          <leafValues>0.0484846979 -0.261206985</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.000435125083</internalNodes>
          <leafValues>-0.0822976902 0.163461193</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.0165114105</internalNodes>
          <leafValues>0.0931811109 -0.125944868</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0601809099</internalNodes>
          <leafValues>0.0179327969 -0.660228729</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.0011160404</internalNodes>
          <leafValues>0.0343644395 -0.3243559</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.00151481561</internalNodes>
          <leafValues>0.11902149 -0.0996330008</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.00268383883</internalNodes>
          <leafValues>-0.0608864836 0.201885656</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00616296334</internalNodes>
          <leafValues>-0.305384308 0.0382299349</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.00405459758</internalNodes>
          <leafValues>0.166130871 -0.0761709139</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.0106042391</internalNodes>
          <leafValues>0.035640914 -0.327274352</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.0101437103</internalNodes>
          <leafValues>-0.060991995 0.187489688</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 21 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.68717682</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 400 -0.852989733</internalNodes>
          <leafValues>0.479799956 -0.491306067</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.108940423</internalNodes>
          <leafValues>0.355598241 -0.253719151</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.00307617639</internalNodes>
          <leafValues>0.26871115 -0.32617408</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.00226661609</internalNodes>
          <leafValues>0.194919497 -0.326544762</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.115831167</internalNodes>
          <leafValues>0.248936474 -0.148881018</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.0202138573</internalNodes>
          <leafValues>0.175702423 -0.23766911</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.109438643</internalNodes>
          <leafValues>0.0973978713 -0.347492814</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.00382450502</internalNodes>
          <leafValues>-0.209605291 0.148119941</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.085528329</internalNodes>
          <leafValues>-0.624788225 0.0485733971</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.036761649</internalNodes>
          <leafValues>0.647102356 -0.0534310415</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.00589335989</internalNodes>
          <leafValues>0.19413501 -0.145862162</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.0268908441</internalNodes>
          <leafValues>-0.357818425 0.0765174255</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00287103839</internalNodes>
          <leafValues>-0.183768362 0.140642017</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.106617048</internalNodes>
          <leafValues>0.0524725728 -0.489379406</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.0386618301</internalNodes>
          <leafValues>-0.061517708 0.359521657</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0201913267</internalNodes>
          <leafValues>0.304169506 -0.0734108984</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.199052483</internalNodes>
          <leafValues>-0.668354571 0.0318149403</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.0209917985</internalNodes>
          <leafValues>-0.0770483837 0.264964521</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.000542948022</internalNodes>
          <leafValues>0.126812935 -0.158981085</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0153985247</internalNodes>
          <leafValues>-0.259509295 0.0790263563</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0427230895</internalNodes>
          <leafValues>0.0343032479 -0.6091609</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.128587544</internalNodes>
          <leafValues>-0.0378482454 0.595305502</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0031798142</internalNodes>
          <leafValues>0.0793195963 -0.229268432</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0192754343</internalNodes>
          <leafValues>-0.36324507 0.0508070737</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00194675126</internalNodes>
          <leafValues>0.136497483 -0.137482584</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.036408402</internalNodes>
          <leafValues>-0.674699545 0.0258167274</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.000847539108</internalNodes>
          <leafValues>-0.0625500381 0.271613151</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.00397675857</internalNodes>
          <leafValues>-0.0941285789 0.167494938</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.002545672</internalNodes>
          <leafValues>-0.0972490385 0.184456021</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.02375089</internalNodes>
          <leafValues>0.0542775877 -0.296252936</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.056939438</internalNodes>
          <leafValues>-0.509003818 0.0274942778</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.0174856819</internalNodes>
          <leafValues>-0.146654189 0.097514376</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.125858977</internalNodes>
          <leafValues>0.055316776 -0.306945622</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0116519546</internalNodes>
          <leafValues>-0.434707552 0.0346661583</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.121093638</internalNodes>
          <leafValues>-0.430349767 0.0344517455</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0105433296</internalNodes>
          <leafValues>0.223316267 -0.0732403547</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.00415912969</internalNodes>
          <leafValues>-0.541646004 0.0292855501</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.0065914616</internalNodes>
          <leafValues>0.125659257 -0.118018955</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.0860413313</internalNodes>
          <leafValues>0.0320957303 -0.458685845</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.00796725415</internalNodes>
          <leafValues>-0.107284836 0.133293942</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0133815166</internalNodes>
          <leafValues>-0.509975314 0.028410105</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.00158453849</internalNodes>
          <leafValues>0.147734359 -0.0924562737</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.00862415694</internalNodes>
          <leafValues>0.043455217 -0.342762321</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.00708601903</internalNodes>
          <leafValues>0.0369274803 -0.346735775</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.196312115</internalNodes>
          <leafValues>0.382654339 -0.0392000861</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.000384459505</internalNodes>
          <leafValues>-0.083048366 0.166602969</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.0202230457</internalNodes>
          <leafValues>0.217520475 -0.0732655525</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.0066534658</internalNodes>
          <leafValues>-0.405769616 0.0351533331</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0180314835</internalNodes>
          <leafValues>0.0212862026 -0.591196895</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.637360096</internalNodes>
          <leafValues>-0.508253992 0.0222940836</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.0579986945</internalNodes>
          <leafValues>-0.209777549 0.0584389381</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.655225515</internalNodes>
          <leafValues>0.0324535109 -0.439747185</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.00132840849</internalNodes>
          <leafValues>-0.082471624 0.157426476</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.00360354199</internalNodes>
          <leafValues>-0.462719798 0.0289756507</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0148369335</internalNodes>
          <leafValues>-0.4552885 0.0286184456</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.00793177076</internalNodes>
          <leafValues>0.15932253 -0.0912638456</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.0100413039</internalNodes>
          <leafValues>-0.064272739 0.212311849</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.14759478</internalNodes>
          <leafValues>0.0225223955 -0.600203931</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.00300060026</internalNodes>
          <leafValues>-0.575249851 0.019469073</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.00110807957</internalNodes>
          <leafValues>0.176043585 -0.0755730197</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.017872192</internalNodes>
          <leafValues>-0.0704318434 0.206796914</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.017306447</internalNodes>
          <leafValues>-0.390468061 0.0335284062</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0062432941</internalNodes>
          <leafValues>-0.0984623581 0.130421162</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.0235549547</internalNodes>
          <leafValues>0.0251144432 -0.512850046</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.000562957139</internalNodes>
          <leafValues>0.146377325 -0.0878817216</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.00412834715</internalNodes>
          <leafValues>0.0825346112 -0.142028719</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.133112699</internalNodes>
          <leafValues>0.029719647 -0.400699377</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.0396156013</internalNodes>
          <leafValues>0.121981561 -0.0953133106</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.016672302</internalNodes>
          <leafValues>0.0378429405 -0.301399857</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.329810113</internalNodes>
          <leafValues>-0.737549365 0.014676882</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.135584056</internalNodes>
          <leafValues>-0.670192003 0.0133082606</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.00544997631</internalNodes>
          <leafValues>-0.0990126953 0.114261456</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.0857758969</internalNodes>
          <leafValues>0.0414010733 -0.27011466</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.0134993168</internalNodes>
          <leafValues>-0.0279112495 0.431578219</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.000469028368</internalNodes>
          <leafValues>0.058188241 -0.195058778</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.000463813194</internalNodes>
          <leafValues>0.169239268 -0.0869913027</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.0071522342</internalNodes>
          <leafValues>0.0434854217 -0.275439918</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0244827792</internalNodes>
          <leafValues>0.332141906 -0.0335196331</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0920311064</internalNodes>
          <leafValues>0.035497129 -0.333323509</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.0539774597</internalNodes>
          <leafValues>-0.502636135 0.0214543305</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 22 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.71109152</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 480 -0.713820815</internalNodes>
          <leafValues>0.481012672 -0.433460087</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.145330995</internalNodes>
          <leafValues>0.287059098 -0.303857207</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.00253929943</internalNodes>
          <leafValues>0.187895983 -0.357636899</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0121922949</internalNodes>
          <leafValues>0.288082093 -0.179206699</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.00189851923</internalNodes>
          <leafValues>-0.356586128 0.150120884</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.00403683912</internalNodes>
          <leafValues>0.149754331 -0.226331905</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.0136696119</internalNodes>
          <leafValues>0.296406388 -0.0972880125</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.00131304795</internalNodes>
          <leafValues>0.258231759 -0.105890341</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.00642287778</internalNodes>
          <leafValues>-0.303891957 0.0755019411</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.0124426261</internalNodes>
          <leafValues>0.139091179 -0.15609017</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.118788481</internalNodes>
          <leafValues>0.0466810577 -0.551015079</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00253904099</internalNodes>
          <leafValues>0.1573558 -0.140893266</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.0506380796</internalNodes>
          <leafValues>-0.861657381 0.0238098819</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.0016423011</internalNodes>
          <leafValues>-0.0955320746 0.21017082</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00853634346</internalNodes>
          <leafValues>-0.217142478 0.100001618</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.114379369</internalNodes>
          <leafValues>-0.315245509 0.0792059898</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.0133642368</internalNodes>
          <leafValues>-0.369209975 0.048387181</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.200838804</internalNodes>
          <leafValues>0.178323686 -0.101645485</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.0193440542</internalNodes>
          <leafValues>0.0572113581 -0.371840537</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.0674899071</internalNodes>
          <leafValues>0.0400982909 -0.361306816</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.00573305227</internalNodes>
          <leafValues>0.200395525 -0.0848919079</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.0168026946</internalNodes>
          <leafValues>-0.0704952627 0.216965586</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.0763713047</internalNodes>
          <leafValues>-0.753230631 0.0218611062</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.0381487682</internalNodes>
          <leafValues>-0.0446654744 0.357315272</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.00199793186</internalNodes>
          <leafValues>0.107248023 -0.174740002</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.00913870148</internalNodes>
          <leafValues>0.0714667514 -0.250413984</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.0162021425</internalNodes>
          <leafValues>0.306242198 -0.0513731614</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.0514880344</internalNodes>
          <leafValues>-0.330128223 0.0561656766</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.0056002452</internalNodes>
          <leafValues>-0.13224031 0.111863054</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.14950189</internalNodes>
          <leafValues>-0.0334778503 0.505058348</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.00356908143</internalNodes>
          <leafValues>0.247383818 -0.0604842342</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.00135916134</internalNodes>
          <leafValues>-0.0717274919 0.22464624</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.0256896578</internalNodes>
          <leafValues>0.0315768607 -0.468051165</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.00142854906</internalNodes>
          <leafValues>-0.0958367065 0.153812915</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.00273888884</internalNodes>
          <leafValues>0.156706721 -0.0931471884</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.0182686839</internalNodes>
          <leafValues>0.0892382413 -0.168057784</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.0769961923</internalNodes>
          <leafValues>-0.34809199 0.0413710475</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.264059424</internalNodes>
          <leafValues>-0.547174633 0.0227899384</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.0335450023</internalNodes>
          <leafValues>-0.358914882 0.033040259</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.00307815219</internalNodes>
          <leafValues>-0.0726821199 0.189964265</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.0169921704</internalNodes>
          <leafValues>0.192686662 -0.0788284838</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.00807207916</internalNodes>
          <leafValues>0.0732317865 -0.178650603</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.0446713194</internalNodes>
          <leafValues>0.0310275778 -0.449819207</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.00215190277</internalNodes>
          <leafValues>-0.0929132551 0.143434152</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.0696051419</internalNodes>
          <leafValues>0.0723209679 -0.186186627</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.0149088055</internalNodes>
          <leafValues>-0.651988089 0.0205259919</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.796162188</internalNodes>
          <leafValues>0.0207086075 -0.51990515</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.00501114409</internalNodes>
          <leafValues>-0.0818855911 0.175251454</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.266670555</internalNodes>
          <leafValues>0.329838783 -0.0411861204</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.0492515936</internalNodes>
          <leafValues>-0.422310472 0.0386959799</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.00193525106</internalNodes>
          <leafValues>-0.460064083 0.0246656407</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.0171887055</internalNodes>
          <leafValues>0.0251092892 -0.406397521</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.000841313915</internalNodes>
          <leafValues>0.1204395 -0.0938065276</leafValues></_>
        <_>
          <internalNodes>0 -1 533 0.000326520065</internalNodes>
          <leafValues>-0.153836742 0.0690987036</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.00334415445</internalNodes>
          <leafValues>-0.0425907001 0.311140984</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.00968994945</internalNodes>
          <leafValues>0.0782782137 -0.144214332</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.00209718128</internalNodes>
          <leafValues>-0.0364299342 0.337522149</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.291675508</internalNodes>
          <leafValues>0.418639332 -0.0282344949</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.127257496</internalNodes>
          <leafValues>-0.0160952322 0.735774696</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.00449825451</internalNodes>
          <leafValues>0.0318514667 -0.386743516</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.0484343208</internalNodes>
          <leafValues>-0.432418883 0.0250880774</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.0488199145</internalNodes>
          <leafValues>-0.0357964821 0.312485725</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.0127036525</internalNodes>
          <leafValues>0.0795263499 -0.161733612</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.713820815</internalNodes>
          <leafValues>-0.160469845 0.0816417709</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.235308275</internalNodes>
          <leafValues>0.161446959 -0.0748194382</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.00227013812</internalNodes>
          <leafValues>-0.129728153 0.0927248225</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.002648097</internalNodes>
          <leafValues>-0.683346331 0.0154784443</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.0201612301</internalNodes>
          <leafValues>0.25189063 -0.0464585163</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.00642237626</internalNodes>
          <leafValues>0.0256202593 -0.480470717</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0296300407</internalNodes>
          <leafValues>-0.793563604 0.0111662457</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00875098724</internalNodes>
          <leafValues>-0.0713018849 0.1444965</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.127562225</internalNodes>
          <leafValues>0.0193812139 -0.550349712</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.000709580141</internalNodes>
          <leafValues>0.0615581498 -0.16522646</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.00214823685</internalNodes>
          <leafValues>0.019727705 -0.509289145</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.00861082226</internalNodes>
          <leafValues>-0.726964712 0.0118988901</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.126840472</internalNodes>
          <leafValues>0.0197531972 -0.437189877</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.0258924328</internalNodes>
          <leafValues>0.136920124 -0.073218964</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.00442590099</internalNodes>
          <leafValues>-0.286736429 0.0368617624</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.00283663534</internalNodes>
          <leafValues>0.127545282 -0.0796171129</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.00940087996</internalNodes>
          <leafValues>0.0275247842 -0.355830222</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 23 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.67581558</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 560 -0.843266368</internalNodes>
          <leafValues>0.399689227 -0.444508463</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.185522348</internalNodes>
          <leafValues>0.277941078 -0.288516462</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.00278386404</internalNodes>
          <leafValues>-0.346273929 0.234529004</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.0018602591</internalNodes>
          <leafValues>0.149440184 -0.342627198</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.00511213858</internalNodes>
          <leafValues>-0.236831143 0.156562388</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.0702418536</internalNodes>
          <leafValues>0.063232556 -0.499118537</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.0470325053</internalNodes>
          <leafValues>0.137311131 -0.238628924</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.0200962387</internalNodes>
          <leafValues>-0.521675289 0.0565222874</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.0147900255</internalNodes>
          <leafValues>-0.127388895 0.244529605</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.00304620992</internalNodes>
          <leafValues>-0.207743526 0.113975212</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.00479920208</internalNodes>
          <leafValues>0.225074261 -0.0951436907</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.00167316443</internalNodes>
          <leafValues>-0.190824851 0.108737908</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.0139856618</internalNodes>
          <leafValues>0.228521064 -0.0804407075</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.146302819</internalNodes>
          <leafValues>0.477836251 -0.04121029</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.0221634582</internalNodes>
          <leafValues>-0.662333906 0.0303189512</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.00263073714</internalNodes>
          <leafValues>0.136407793 -0.131815642</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.0259965621</internalNodes>
          <leafValues>0.0521317609 -0.328208625</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.000512698316</internalNodes>
          <leafValues>0.127814963 -0.127068073</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.0157344565</internalNodes>
          <leafValues>0.113703407 -0.139958888</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00355272531</internalNodes>
          <leafValues>0.182112977 -0.10378702</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0955415368</internalNodes>
          <leafValues>0.0682164282 -0.271063924</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.0329184346</internalNodes>
          <leafValues>0.187790096 -0.106047168</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.00891655311</internalNodes>
          <leafValues>-0.0541256666 0.384370863</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.17625773</internalNodes>
          <leafValues>-0.42507112 0.0418493114</leafValues></_>
        <_>
          <internalNodes>0 -1 584 0.00170285429</internalNodes>
          <leafValues>-0.113613941 0.142213047</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.000985119026</internalNodes>
          <leafValues>0.247321174 -0.0902845934</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.00989313982</internalNodes>
          <leafValues>0.0851031467 -0.202154219</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.0400803089</internalNodes>
          <leafValues>-0.673593163 0.0231050178</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0783251375</internalNodes>
          <leafValues>-0.326547652 0.0413238294</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.00468272157</internalNodes>
          <leafValues>-0.0763213933 0.187605679</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.220014796</internalNodes>
          <leafValues>-0.728389323 0.0187243856</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00816325098</internalNodes>
          <leafValues>0.0952955261 -0.145376921</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.0601370409</internalNodes>
          <leafValues>0.0490128659 -0.301198095</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.019583473</internalNodes>
          <leafValues>0.0640015155 -0.236288071</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0512223616</internalNodes>
          <leafValues>0.0231321175 -0.558806837</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.0144547038</internalNodes>
          <leafValues>0.0415927991 -0.301743209</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.00566928694</internalNodes>
          <leafValues>-0.210239887 0.0661324039</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.000781942275</internalNodes>
          <leafValues>-0.0958919525 0.14655</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.00322317565</internalNodes>
          <leafValues>0.145439237 -0.102975801</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.101501442</internalNodes>
          <leafValues>0.0540951341 -0.251793027</leafValues></_>
        <_>
          <internalNodes>0 -1 600 0.0251774192</internalNodes>
          <leafValues>0.0318449177 -0.417496115</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00354752364</internalNodes>
          <leafValues>0.0652837306 -0.218731344</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.843266368</internalNodes>
          <leafValues>-0.156772092 0.100272827</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.0271252096</internalNodes>
          <leafValues>0.0735143945 -0.197356805</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.0453698635</internalNodes>
          <leafValues>0.457179219 -0.029545838</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.00344555639</internalNodes>
          <leafValues>0.164533705 -0.0785027891</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.0730444193</internalNodes>
          <leafValues>-0.583827019 0.0221230313</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.00652617496</internalNodes>
          <leafValues>-0.495580524 0.024029877</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.0131117664</internalNodes>
          <leafValues>0.0589984991 -0.219734997</leafValues></_>
        <_>
          <internalNodes>0 -1 609 0.0467955396</internalNodes>
          <leafValues>-0.0392355397 0.297793478</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.0122417025</internalNodes>
          <leafValues>0.0290777814 -0.402939558</leafValues></_>
        <_>
          <internalNodes>0 -1 611 -0.0209328085</internalNodes>
          <leafValues>-0.350027055 0.030772645</leafValues></_>
        <_>
          <internalNodes>0 -1 612 0.032073088</internalNodes>
          <leafValues>-0.0691587701 0.184759587</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.0125691239</internalNodes>
          <leafValues>0.0229974315 -0.466097027</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.036522314</internalNodes>
          <leafValues>0.0192703921 -0.501555443</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.0014044625</internalNodes>
          <leafValues>0.169567719 -0.0702296123</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.00475954451</internalNodes>
          <leafValues>0.11705678 -0.100703053</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.205247849</internalNodes>
          <leafValues>0.0402189717 -0.305632621</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.00153921219</internalNodes>
          <leafValues>0.162940636 -0.0695976466</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0223338604</internalNodes>
          <leafValues>-0.726918995 0.0149359433</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.00195665983</internalNodes>
          <leafValues>0.0135340746 -0.651164293</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.505957365</internalNodes>
          <leafValues>0.0105743883 -0.804206073</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.0770041496</internalNodes>
          <leafValues>-0.212714314 0.0466232486</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0174982343</internalNodes>
          <leafValues>-0.634054363 0.017559927</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.00785374548</internalNodes>
          <leafValues>-0.372585893 0.0251266807</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.0789846778</internalNodes>
          <leafValues>0.0394824669 -0.254836679</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.104014978</internalNodes>
          <leafValues>-0.0174498279 0.593784153</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.00205453183</internalNodes>
          <leafValues>-0.0920926258 0.111322902</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.446905792</internalNodes>
          <leafValues>0.214397505 -0.0482682176</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.0201043524</internalNodes>
          <leafValues>-0.0622024238 0.188052163</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.00199934701</internalNodes>
          <leafValues>-0.0722965747 0.142564341</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.347399265</internalNodes>
          <leafValues>-0.36013329 0.029920131</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.0113608744</internalNodes>
          <leafValues>0.0242072158 -0.408761203</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.000851860386</internalNodes>
          <leafValues>0.126267508 -0.0852877498</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0741527826</internalNodes>
          <leafValues>-0.752761483 0.013927334</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.35646379</internalNodes>
          <leafValues>-0.509327888 0.0181443691</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.00899192318</internalNodes>
          <leafValues>0.270373195 -0.0430561267</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.00275767548</internalNodes>
          <leafValues>-0.757296801 0.0148689663</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.00424307678</internalNodes>
          <leafValues>0.169790819 -0.0618165284</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.00625923742</internalNodes>
          <leafValues>0.0515222736 -0.243183643</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 24 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.5431236</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 640 -1.1541357</internalNodes>
          <leafValues>0.400596738 -0.385298848</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.627031326</internalNodes>
          <leafValues>0.31225881 -0.295004725</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.00202122657</internalNodes>
          <leafValues>-0.413352758 0.179745868</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.010531202</internalNodes>
          <leafValues>0.228502303 -0.182108387</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.0124959331</internalNodes>
          <leafValues>0.101869002 -0.325909227</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.00690301089</internalNodes>
          <leafValues>-0.179372907 0.198343113</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.00497822743</internalNodes>
          <leafValues>-0.192552701 0.147288099</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.00106387853</internalNodes>
          <leafValues>-0.0905590504 0.299310416</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0260533206</internalNodes>
          <leafValues>0.0858204737 -0.298066467</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.108653285</internalNodes>
          <leafValues>0.0768010542 -0.317250848</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.00175672839</internalNodes>
          <leafValues>0.285642147 -0.0892958194</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0118911033</internalNodes>
          <leafValues>0.239680201 -0.0910258368</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.00461810734</internalNodes>
          <leafValues>-0.0953075737 0.205563724</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.00488504348</internalNodes>
          <leafValues>-0.100660622 0.194977343</leafValues></_>
        <_>
          <internalNodes>0 -1 654 0.0595456138</internalNodes>
          <leafValues>0.0425943434 -0.405060649</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.0620014444</internalNodes>
          <leafValues>0.122220866 -0.144664615</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.00720968097</internalNodes>
          <leafValues>-0.0562330335 0.344374001</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.0254981294</internalNodes>
          <leafValues>0.0764439851 -0.269224048</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.060224697</internalNodes>
          <leafValues>0.0762858614 -0.245009914</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.0443318263</internalNodes>
          <leafValues>-0.623417318 0.0319951028</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.306088418</internalNodes>
          <leafValues>-0.741424918 0.0198540557</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.0143183833</internalNodes>
          <leafValues>0.060291376 -0.262706906</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.00230606366</internalNodes>
          <leafValues>-0.0917176679 0.177099854</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.00150795514</internalNodes>
          <leafValues>0.0398337804 -0.372912347</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.000338208687</internalNodes>
          <leafValues>0.138537794 -0.119742796</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.00314927427</internalNodes>
          <leafValues>-0.0871095657 0.171720907</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.196196824</internalNodes>
          <leafValues>-0.751379788 0.0199600402</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.0131233148</internalNodes>
          <leafValues>0.0300666485 -0.43459487</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.00817317795</internalNodes>
          <leafValues>-0.779254615 0.0173262171</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.00608240813</internalNodes>
          <leafValues>0.0862059146 -0.169674814</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.0141700339</internalNodes>
          <leafValues>-0.375256628 0.04388538</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0436434597</internalNodes>
          <leafValues>-0.347791582 0.042396754</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.166276664</internalNodes>
          <leafValues>-0.566245556 0.024133781</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.0102898413</internalNodes>
          <leafValues>-0.120184936 0.111051723</leafValues></_>
        <_>
          <internalNodes>0 -1 674 0.00220038625</internalNodes>
          <leafValues>-0.0540603809 0.276057571</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.00196353719</internalNodes>
          <leafValues>0.0780079365 -0.170591787</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.0183068402</internalNodes>
          <leafValues>-0.371490806 0.0362820923</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.282284558</internalNodes>
          <leafValues>-0.513621032 0.022798866</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.0249861032</internalNodes>
          <leafValues>0.195027009 -0.069724299</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00240597688</internalNodes>
          <leafValues>0.0517143384 -0.25426954</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0037827827</internalNodes>
          <leafValues>0.204680368 -0.0734679624</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0220117867</internalNodes>
          <leafValues>-0.563491464 0.0246629231</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.00216888497</internalNodes>
          <leafValues>-0.127869025 0.0995913222</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.12534602</internalNodes>
          <leafValues>0.0326457061 -0.395098448</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.00366278482</internalNodes>
          <leafValues>-0.455808759 0.0258446839</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.0595456474</internalNodes>
          <leafValues>-0.0302027836 0.445167691</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.00228179991</internalNodes>
          <leafValues>-0.0836264715 0.144098967</leafValues></_>
        <_>
          <internalNodes>0 -1 687 0.0976876244</internalNodes>
          <leafValues>-0.0372104645 0.32250312</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.00122295308</internalNodes>
          <leafValues>0.0943588987 -0.125812083</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.0757417455</internalNodes>
          <leafValues>0.0547488295 -0.22448875</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.0779741406</internalNodes>
          <leafValues>0.0290937666 -0.452257782</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.0154686924</internalNodes>
          <leafValues>-0.0747749805 0.151241452</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.0220179148</internalNodes>
          <leafValues>0.0627720878 -0.215706423</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.000779449474</internalNodes>
          <leafValues>0.195155367 -0.0667884573</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.196474895</internalNodes>
          <leafValues>0.0356576182 -0.333969295</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.0005800894</internalNodes>
          <leafValues>0.140739992 -0.0827817172</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.0244434737</internalNodes>
          <leafValues>-0.412938893 0.0257181469</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.00572507177</internalNodes>
          <leafValues>-0.0701678693 0.15076074</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.276347786</internalNodes>
          <leafValues>0.0278683323 -0.439243793</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.00924133416</internalNodes>
          <leafValues>-0.258994818 0.0423384234</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.00323570659</internalNodes>
          <leafValues>0.192779019 -0.0580227785</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.0526642278</internalNodes>
          <leafValues>-0.4043051 0.0280095637</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.0126643758</internalNodes>
          <leafValues>0.0573117211 -0.189924896</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.00396024203</internalNodes>
          <leafValues>-0.0697313026 0.165789932</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.00155092624</internalNodes>
          <leafValues>0.0666862279 -0.157608688</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.00674383203</internalNodes>
          <leafValues>0.040918123 -0.26475805</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.00536755286</internalNodes>
          <leafValues>-0.0993646905 0.111141026</leafValues></_>
        <_>
          <internalNodes>0 -1 707 0.127395064</internalNodes>
          <leafValues>0.0758717731 -0.176313564</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.0703334063</internalNodes>
          <leafValues>-0.214953646 0.0511581972</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.00629681582</internalNodes>
          <leafValues>0.152681306 -0.0905621499</leafValues></_>
        <_>
          <internalNodes>0 -1 710 0.000498954556</internalNodes>
          <leafValues>-0.1072018 0.109012455</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.181633681</internalNodes>
          <leafValues>0.0739289299 -0.154945329</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.00107015995</internalNodes>
          <leafValues>-0.10379944 0.100463204</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.00500494847</internalNodes>
          <leafValues>-0.11079175 0.0958170518</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.00725135673</internalNodes>
          <leafValues>0.173064277 -0.0613317192</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0408702493</internalNodes>
          <leafValues>-0.722769558 0.0148792127</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.0195754021</internalNodes>
          <leafValues>-0.0530601479 0.204531699</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.13048695</internalNodes>
          <leafValues>-0.207584739 0.0524991639</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.00797322951</internalNodes>
          <leafValues>-0.466728538 0.0243420172</leafValues></_>
        <_>
          <internalNodes>0 -1 719 0.00429451931</internalNodes>
          <leafValues>0.0258216597 -0.393402994</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 25 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.79669297</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 720 -1.05926943</internalNodes>
          <leafValues>0.292762876 -0.48690325</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.00255596964</internalNodes>
          <leafValues>0.194556341 -0.352053195</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.0175997801</internalNodes>
          <leafValues>0.247601569 -0.21414572</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.00751452427</internalNodes>
          <leafValues>0.122461922 -0.373303831</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.10903047</internalNodes>
          <leafValues>0.249742225 -0.207617655</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.0815197974</internalNodes>
          <leafValues>0.079687342 -0.462077349</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.0237140916</internalNodes>
          <leafValues>0.132378876 -0.200184569</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.00839411467</internalNodes>
          <leafValues>-0.104985185 0.234465212</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.0179040004</internalNodes>
          <leafValues>-0.293114662 0.0786454529</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.00228338409</internalNodes>
          <leafValues>-0.192716196 0.0941825211</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0163238365</internalNodes>
          <leafValues>-0.0632453635 0.304564983</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.027623184</internalNodes>
          <leafValues>-0.356060058 0.0517937988</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.00199389225</internalNodes>
          <leafValues>0.205707043 -0.0874056667</leafValues></_>
        <_>
          <internalNodes>0 -1 733 0.0110979946</internalNodes>
          <leafValues>-0.0716166496 0.243955329</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.016258873</internalNodes>
          <leafValues>-0.0620996132 0.318105012</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00978514832</internalNodes>
          <leafValues>0.108691432 -0.170633495</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.00185981218</internalNodes>
          <leafValues>-0.148693532 0.129429981</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.0276066083</internalNodes>
          <leafValues>-0.0407126471 0.360843241</leafValues></_>
        <_>
          <internalNodes>0 -1 738 0.0247696191</internalNodes>
          <leafValues>-0.191650778 0.0895308182</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.00296287239</internalNodes>
          <leafValues>0.150103897 -0.104673013</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.183918029</internalNodes>
          <leafValues>0.359188944 -0.0368439369</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.314112186</internalNodes>
          <leafValues>-0.335394353 0.0448007323</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.267649353</internalNodes>
          <leafValues>0.226637766 -0.0803070292</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0188833103</internalNodes>
          <leafValues>0.142758474 -0.118077263</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.130016193</internalNodes>
          <leafValues>0.0656241477 -0.288959175</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.00363490731</internalNodes>
          <leafValues>0.163940281 -0.0956822485</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.00192669197</internalNodes>
          <leafValues>-0.0751942918 0.175963774</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -1.15710187</internalNodes>
          <leafValues>0.353442878 -0.0414747782</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.196756482</internalNodes>
          <leafValues>-0.317417115 0.042692963</leafValues></_>
        <_>
          <internalNodes>0 -1 749 0.117328405</internalNodes>
          <leafValues>0.0296421796 -0.435385585</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.00106314418</internalNodes>
          <leafValues>-0.0817935541 0.156691402</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.0404424407</internalNodes>
          <leafValues>0.0803183019 -0.186610565</leafValues></_>
        <_>
          <internalNodes>0 -1 752 0.00966644473</internalNodes>
          <leafValues>-0.0707185715 0.167854652</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -1.05926943</internalNodes>
          <leafValues>-0.105814271 0.113729581</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.00841651671</internalNodes>
          <leafValues>0.0629351065 -0.237185687</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0831110254</internalNodes>
          <leafValues>-0.314093173 0.0415562466</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0360517167</internalNodes>
          <leafValues>0.0271350499 -0.412858874</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.012609683</internalNodes>
          <leafValues>-0.662736535 0.0166388527</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.00205548992</internalNodes>
          <leafValues>0.10349068 -0.101595052</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.0215173326</internalNodes>
          <leafValues>0.0268546939 -0.43755886</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.000251872698</internalNodes>
          <leafValues>0.135836601 -0.0905812532</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.00867428817</internalNodes>
          <leafValues>-0.387381554 0.029427411</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.00301359408</internalNodes>
          <leafValues>0.178473219 -0.0678775087</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.00596424565</internalNodes>
          <leafValues>-0.0806835219 0.137369305</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.345750302</internalNodes>
          <leafValues>-0.639920354 0.0175013151</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0345430933</internalNodes>
          <leafValues>0.0132573601 -0.6927948</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0466742516</internalNodes>
          <leafValues>-0.436541647 0.0229137782</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.00288633513</internalNodes>
          <leafValues>0.166527942 -0.0673042908</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.00254830997</internalNodes>
          <leafValues>0.0860833973 -0.138429865</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.000651863113</internalNodes>
          <leafValues>0.0520345308 -0.197829843</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.020530073</internalNodes>
          <leafValues>-0.183091342 0.0609088987</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.0101627931</internalNodes>
          <leafValues>-0.0623877943 0.170921355</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.00701930933</internalNodes>
          <leafValues>0.184875712 -0.0596427731</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.0130246133</internalNodes>
          <leafValues>0.14377968 -0.0790457502</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0325532258</internalNodes>
          <leafValues>0.0409323573 -0.286211044</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.0158696137</internalNodes>
          <leafValues>0.0180906132 -0.571293116</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.006457482</internalNodes>
          <leafValues>-0.054493513 0.199329391</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0179557614</internalNodes>
          <leafValues>0.250174046 -0.0498536788</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.0461386293</internalNodes>
          <leafValues>-0.279522747 0.0374234691</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.000468274287</internalNodes>
          <leafValues>-0.0724831372 0.140812397</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.00507750502</internalNodes>
          <leafValues>-0.109447651 0.091986008</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.0401013084</internalNodes>
          <leafValues>-0.243731365 0.0485769175</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0416516289</internalNodes>
          <leafValues>-0.0401854664 0.327711612</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.00285781128</internalNodes>
          <leafValues>0.030414125 -0.429208785</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.0275159664</internalNodes>
          <leafValues>0.0379506648 -0.266384929</leafValues></_>
        <_>
          <internalNodes>0 -1 785 0.104598664</internalNodes>
          <leafValues>-0.0182185024 0.551198006</leafValues></_>
        <_>
          <internalNodes>0 -1 786 0.129434049</internalNodes>
          <leafValues>0.0169295538 -0.69235456</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.00248937123</internalNodes>
          <leafValues>-0.179633707 0.0499314144</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.00279983738</internalNodes>
          <leafValues>-0.0630207136 0.189431548</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.0165061764</internalNodes>
          <leafValues>0.0464194529 -0.202846989</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.275760233</internalNodes>
          <leafValues>-0.217951134 0.0447800346</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.00937804207</internalNodes>
          <leafValues>-0.382315159 0.0265949145</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.114093706</internalNodes>
          <leafValues>-0.257678241 0.035848029</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.000112903253</internalNodes>
          <leafValues>0.0919150487 -0.102088943</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.00548177771</internalNodes>
          <leafValues>0.0457095355 -0.214096844</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.000953162904</internalNodes>
          <leafValues>0.139870673 -0.070324257</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.00110663404</internalNodes>
          <leafValues>-0.0536980927 0.175574243</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.161209568</internalNodes>
          <leafValues>0.0283821542 -0.410861194</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.010034943</internalNodes>
          <leafValues>0.032643009 -0.295271397</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.00201299344</internalNodes>
          <leafValues>-0.442223817 0.0203404799</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 26 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.71753359</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 800 -0.622619987</internalNodes>
          <leafValues>0.392303079 -0.361807734</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.0273156799</internalNodes>
          <leafValues>-0.484647751 0.153112471</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.00327036856</internalNodes>
          <leafValues>0.161420226 -0.329593867</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.00777501334</internalNodes>
          <leafValues>0.227623105 -0.216991365</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.00202001585</internalNodes>
          <leafValues>-0.309595048 0.121328287</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.0141335828</internalNodes>
          <leafValues>-0.144503087 0.214169696</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.0421121083</internalNodes>
          <leafValues>-0.465111881 0.0539960861</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.00190428959</internalNodes>
          <leafValues>0.115951031 -0.216112107</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.0606845915</internalNodes>
          <leafValues>0.0956707746 -0.258566022</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.0116293747</internalNodes>
          <leafValues>-0.0891849995 0.256681144</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.00715386868</internalNodes>
          <leafValues>-0.152060971 0.140582025</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.00483343983</internalNodes>
          <leafValues>-0.0874217674 0.259795785</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.00192196132</internalNodes>
          <leafValues>0.167347595 -0.133288801</leafValues></_>
        <_>
          <internalNodes>0 -1 813 0.0237234458</internalNodes>
          <leafValues>0.0601568259 -0.353619635</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.000332700205</internalNodes>
          <leafValues>-0.107841201 0.199112371</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.00581914745</internalNodes>
          <leafValues>0.0716122761 -0.317559034</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0122604556</internalNodes>
          <leafValues>-0.629475892 0.0298107173</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.0175230615</internalNodes>
          <leafValues>-0.0511118025 0.390784055</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.00235757185</internalNodes>
          <leafValues>-0.141317382 0.128550068</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.07851547</internalNodes>
          <leafValues>0.152774453 -0.11103376</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.81488657</internalNodes>
          <leafValues>-0.653310955 0.0273006596</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.0148545932</internalNodes>
          <leafValues>-0.307396412 0.0516729876</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0136394976</internalNodes>
          <leafValues>0.235485852 -0.0713251308</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.0783484727</internalNodes>
          <leafValues>0.0429804996 -0.418164194</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.0868653506</internalNodes>
          <leafValues>-0.375406891 0.0387939475</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.0200646184</internalNodes>
          <leafValues>-0.0511260144 0.301477313</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.0785308182</internalNodes>
          <leafValues>-0.538661122 0.0277797468</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.0378522053</internalNodes>
          <leafValues>0.0322526023 -0.410067886</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.0162981991</internalNodes>
          <leafValues>-0.0637374669 0.241426304</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.0140000265</internalNodes>
          <leafValues>0.124889292 -0.117620625</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0193595439</internalNodes>
          <leafValues>-0.0736788735 0.216834813</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.0252619982</internalNodes>
          <leafValues>0.0345221981 -0.450216204</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.00967338961</internalNodes>
          <leafValues>0.0261627156 -0.502022386</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.0159287583</internalNodes>
          <leafValues>-0.497341633 0.0263508279</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0118765915</internalNodes>
          <leafValues>0.256619185 -0.0538103022</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.0462225713</internalNodes>
          <leafValues>0.512001753 -0.0280158762</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.0768093169</internalNodes>
          <leafValues>0.0582381599 -0.241023734</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.0021942514</internalNodes>
          <leafValues>-0.117014296 0.120565914</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.00300850766</internalNodes>
          <leafValues>-0.0926258415 0.150266334</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.0375867113</internalNodes>
          <leafValues>-0.388698786 0.0392861441</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.0114338603</internalNodes>
          <leafValues>0.0522663668 -0.253640443</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.00198929524</internalNodes>
          <leafValues>0.116033785 -0.10926348</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.00572976237</internalNodes>
          <leafValues>-0.29252097 0.0453551337</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.00294993632</internalNodes>
          <leafValues>0.100496083 -0.135835931</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.622619987</internalNodes>
          <leafValues>-0.161410019 0.0919484347</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.271801561</internalNodes>
          <leafValues>0.244038388 -0.0553293377</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.00769205065</internalNodes>
          <leafValues>0.210689321 -0.0578771122</leafValues></_>
        <_>
          <internalNodes>0 -1 847 0.00247576786</internalNodes>
          <leafValues>-0.0867331699 0.17842412</leafValues></_>
        <_>
          <internalNodes>0 -1 848 0.0165474378</internalNodes>
          <leafValues>0.0296572484 -0.461358935</leafValues></_>
        <_>
          <internalNodes>0 -1 849 0.00615482545</internalNodes>
          <leafValues>0.0302270297 -0.377830744</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.01662351</internalNodes>
          <leafValues>0.0180046316 -0.601607442</leafValues></_>
        <_>
          <internalNodes>0 -1 851 0.0250112973</internalNodes>
          <leafValues>-0.0272565316 0.478800863</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.000864988251</internalNodes>
          <leafValues>0.129353136 -0.0890143365</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.107501894</internalNodes>
          <leafValues>0.0214315709 -0.556768298</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.00577612361</internalNodes>
          <leafValues>-0.0765613616 0.149725571</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0138867889</internalNodes>
          <leafValues>0.121279873 -0.134148791</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.0414475873</internalNodes>
          <leafValues>0.0475175083 -0.246834978</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0403676741</internalNodes>
          <leafValues>-0.586940467 0.0200086255</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.028222084</internalNodes>
          <leafValues>-0.766090572 0.0117930323</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.0014828362</internalNodes>
          <leafValues>-0.0377846174 0.300888062</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.00547461864</internalNodes>
          <leafValues>0.0260480233 -0.42296803</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.11772956</internalNodes>
          <leafValues>0.04318396 -0.256769508</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.0026710052</internalNodes>
          <leafValues>0.0760150403 -0.147318944</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.00153973652</internalNodes>
          <leafValues>-0.0659479275 0.186719939</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.228947878</internalNodes>
          <leafValues>0.178804725 -0.0891589224</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.0873568505</internalNodes>
          <leafValues>0.0647846758 -0.197980016</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.0533770174</internalNodes>
          <leafValues>0.0857240036 -0.129534677</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.14146021</internalNodes>
          <leafValues>-0.492787391 0.0268873218</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.0125221293</internalNodes>
          <leafValues>-0.067319952 0.188582793</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.011022998</internalNodes>
          <leafValues>0.354346365 -0.0316151455</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.00153112574</internalNodes>
          <leafValues>-0.083717905 0.145704731</leafValues></_>
        <_>
          <internalNodes>0 -1 871 0.0129323304</internalNodes>
          <leafValues>0.0437910408 -0.297053814</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.0238370672</internalNodes>
          <leafValues>-0.796185791 0.0129306028</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.000566381728</internalNodes>
          <leafValues>-0.0968213007 0.121411145</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.0371191502</internalNodes>
          <leafValues>0.0213924348 -0.520120621</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.000764849188</internalNodes>
          <leafValues>-0.133574188 0.0770713761</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.0059903115</internalNodes>
          <leafValues>0.30796504 -0.0330015905</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.0535959527</internalNodes>
          <leafValues>0.0233954024 -0.488829881</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0633898079</internalNodes>
          <leafValues>0.072416991 -0.137486577</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.12383467</internalNodes>
          <leafValues>-0.234506622 0.0450344905</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 27 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.72700775</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 880 -0.235399783</internalNodes>
          <leafValues>0.305219948 -0.370892882</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.126698047</internalNodes>
          <leafValues>0.178748459 -0.335841507</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.00274687912</internalNodes>
          <leafValues>-0.332606941 0.185199231</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.0110378377</internalNodes>
          <leafValues>0.191422924 -0.212769017</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.0132793486</internalNodes>
          <leafValues>-0.307286203 0.1271559</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.000507756602</internalNodes>
          <leafValues>0.24178116 -0.147752136</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.00538400747</internalNodes>
          <leafValues>0.170869321 -0.194665685</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.00805959571</internalNodes>
          <leafValues>0.180290088 -0.141046226</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.00413763616</internalNodes>
          <leafValues>-0.0805091932 0.334796131</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.0457009226</internalNodes>
          <leafValues>0.147913232 -0.169678017</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.0057216296</internalNodes>
          <leafValues>0.115743689 -0.225235641</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0594452396</internalNodes>
          <leafValues>0.647677541 -0.0333702117</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.0185033977</internalNodes>
          <leafValues>-0.324952573 0.0613499619</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.00383851118</internalNodes>
          <leafValues>0.169000596 -0.102469258</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.0145179322</internalNodes>
          <leafValues>-0.161217421 0.103144974</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.1190148</internalNodes>
          <leafValues>-0.294946253 0.0686128587</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.00331284618</internalNodes>
          <leafValues>0.198598564 -0.0967077091</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.00503193866</internalNodes>
          <leafValues>-0.0889325365 0.205054983</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.00856748782</internalNodes>
          <leafValues>0.204320341 -0.0974279717</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.133614212</internalNodes>
          <leafValues>-0.688707173 0.0218981411</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.00474451669</internalNodes>
          <leafValues>0.106532961 -0.126843452</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.0069284793</internalNodes>
          <leafValues>-0.106114849 0.155219853</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.0379559845</internalNodes>
          <leafValues>0.0420825332 -0.365976006</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.135412186</internalNodes>
          <leafValues>-0.47965458 0.0289009325</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.0304450933</internalNodes>
          <leafValues>-0.560974479 0.021571761</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.0138781257</internalNodes>
          <leafValues>-0.0712867454 0.201738551</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.00416145939</internalNodes>
          <leafValues>0.0739888623 -0.185834184</leafValues></_>
        <_>
          <internalNodes>0 -1 907 0.00208216882</internalNodes>
          <leafValues>-0.0452669859 0.338338792</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.00110927958</internalNodes>
          <leafValues>0.0651618913 -0.25826776</leafValues></_>
        <_>
          <internalNodes>0 -1 909 0.00111885357</internalNodes>
          <leafValues>-0.0782786608 0.196701109</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.00171653647</internalNodes>
          <leafValues>0.144016877 -0.0936509818</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.121060468</internalNodes>
          <leafValues>-0.374088377 0.0356043689</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.000933309377</internalNodes>
          <leafValues>-0.223911792 0.0580546781</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.00512487674</internalNodes>
          <leafValues>0.193041429 -0.0711981654</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.109881818</internalNodes>
          <leafValues>0.0489265546 -0.286566645</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.805832624</internalNodes>
          <leafValues>0.180083647 -0.0758594722</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.00245361077</internalNodes>
          <leafValues>-0.0783298463 0.200929567</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.0612244047</internalNodes>
          <leafValues>-0.800058484 0.0170104951</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.0786478221</internalNodes>
          <leafValues>0.0683270097 -0.18506667</leafValues></_>
        <_>
          <internalNodes>0 -1 919 0.0104806162</internalNodes>
          <leafValues>0.0310034435 -0.426736325</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.0191546977</internalNodes>
          <leafValues>-0.631658316 0.0189501792</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.0979079679</internalNodes>
          <leafValues>-0.720892966 0.0134967212</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.00120435748</internalNodes>
          <leafValues>-0.0936444774 0.130557865</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.0024668742</internalNodes>
          <leafValues>0.204473048 -0.0574560165</leafValues></_>
        <_>
          <internalNodes>0 -1 924 0.0256142393</internalNodes>
          <leafValues>-0.0530534945 0.229775637</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.134672567</internalNodes>
          <leafValues>0.242126614 -0.0655583143</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.0216852184</internalNodes>
          <leafValues>0.0497526489 -0.260422796</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.00110690179</internalNodes>
          <leafValues>-0.084016107 0.143443078</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.00137769838</internalNodes>
          <leafValues>-0.0669082925 0.168383569</leafValues></_>
        <_>
          <internalNodes>0 -1 929 0.00701461453</internalNodes>
          <leafValues>0.0431741104 -0.274884224</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.268323898</internalNodes>
          <leafValues>-0.382405788 0.0305876788</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.0201637056</internalNodes>
          <leafValues>-0.0591904297 0.1917492</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.0189519189</internalNodes>
          <leafValues>0.0496636033 -0.310574949</leafValues></_>
        <_>
          <internalNodes>0 -1 933 -0.00162998564</internalNodes>
          <leafValues>0.140326679 -0.0767179802</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.000302045257</internalNodes>
          <leafValues>-0.163442761 0.0644271076</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.000975404284</internalNodes>
          <leafValues>-0.0757595003 0.14417021</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.181069642</internalNodes>
          <leafValues>-0.0149448495 0.70276016</leafValues></_>
        <_>
          <internalNodes>0 -1 937 0.0171032436</internalNodes>
          <leafValues>0.0192014221 -0.577984154</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.0776845813</internalNodes>
          <leafValues>-0.025899129 0.455960393</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.0866354778</internalNodes>
          <leafValues>-0.224228308 0.0493978187</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.00959711429</internalNodes>
          <leafValues>-0.551679194 0.0187751763</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.00461613806</internalNodes>
          <leafValues>-0.0741416961 0.139834493</leafValues></_>
        <_>
          <internalNodes>0 -1 942 0.00618087407</internalNodes>
          <leafValues>-0.0905139744 0.122336559</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.165557683</internalNodes>
          <leafValues>0.0232990347 -0.463530064</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.00871699397</internalNodes>
          <leafValues>0.163544655 -0.0626948029</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.00141955586</internalNodes>
          <leafValues>0.0912761912 -0.117566258</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.00172029738</internalNodes>
          <leafValues>0.12123397 -0.0852086842</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.419148445</internalNodes>
          <leafValues>-0.477494687 0.0205274299</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.00036993355</internalNodes>
          <leafValues>0.0457885489 -0.218779266</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.00335508329</internalNodes>
          <leafValues>-0.190946713 0.0522404052</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.00317896949</internalNodes>
          <leafValues>-0.074714385 0.134275198</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.089097932</internalNodes>
          <leafValues>-0.0268809758 0.364487022</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.057030417</internalNodes>
          <leafValues>-0.435727239 0.0244483128</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.0081813354</internalNodes>
          <leafValues>-0.523881316 0.0165008903</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.0286943875</internalNodes>
          <leafValues>-0.600117147 0.0134841865</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.000643179519</internalNodes>
          <leafValues>0.0996554568 -0.0912960172</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.0308173113</internalNodes>
          <leafValues>-0.270107448 0.0343765542</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0713084191</internalNodes>
          <leafValues>-0.704086542 0.0124610644</leafValues></_>
        <_>
          <internalNodes>0 -1 958 0.0506281145</internalNodes>
          <leafValues>0.0290582664 -0.290504903</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.14095521</internalNodes>
          <leafValues>-0.0235535577 0.400663584</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 28 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.71434104</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 960 -0.776063025</internalNodes>
          <leafValues>0.253750175 -0.485392183</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0136354808</internalNodes>
          <leafValues>0.136553392 -0.377344221</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.00385670317</internalNodes>
          <leafValues>-0.364411563 0.138723016</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.00214665779</internalNodes>
          <leafValues>-0.317764997 0.14856419</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.00476240274</internalNodes>
          <leafValues>0.196486562 -0.218804732</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.0122643141</internalNodes>
          <leafValues>0.15410541 -0.235706434</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0185135268</internalNodes>
          <leafValues>-0.290122241 0.0912925228</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.00511548668</internalNodes>
          <leafValues>0.192827538 -0.119364582</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.223706022</internalNodes>
          <leafValues>0.329067439 -0.0636130199</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.107095197</internalNodes>
          <leafValues>0.0883935243 -0.260925621</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.0472625941</internalNodes>
          <leafValues>-0.444975555 0.0385526232</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.00697543751</internalNodes>
          <leafValues>-0.0698415115 0.247067049</leafValues></_>
        <_>
          <internalNodes>0 -1 972 -0.022069728</internalNodes>
          <leafValues>-0.47121495 0.038894318</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.00206127623</internalNodes>
          <leafValues>-0.164807037 0.112350143</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0207137764</internalNodes>
          <leafValues>-0.0616347827 0.279005945</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.0823420435</internalNodes>
          <leafValues>-0.294213593 0.0563368425</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.019673273</internalNodes>
          <leafValues>-0.299513787 0.0598706752</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.00106960069</internalNodes>
          <leafValues>0.13122648 -0.137694776</leafValues></_>
        <_>
          <internalNodes>0 -1 978 0.0269238073</internalNodes>
          <leafValues>-0.0416975729 0.456476986</leafValues></_>
        <_>
          <internalNodes>0 -1 979 -0.00402614009</internalNodes>
          <leafValues>0.131148666 -0.132199392</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.0120462589</internalNodes>
          <leafValues>0.0689483285 -0.246951401</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.0344579741</internalNodes>
          <leafValues>0.351876706 -0.0522584915</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.0107832644</internalNodes>
          <leafValues>-0.098224543 0.16522184</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.171314627</internalNodes>
          <leafValues>0.0329592265 -0.511155665</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.000600561383</internalNodes>
          <leafValues>0.110640593 -0.145947292</leafValues></_>
        <_>
          <internalNodes>0 -1 985 0.0348763391</internalNodes>
          <leafValues>-0.0410162546 0.33684057</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.096294567</internalNodes>
          <leafValues>0.0457821339 -0.365872592</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.0112344082</internalNodes>
          <leafValues>0.0558065921 -0.229475588</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.00952284876</internalNodes>
          <leafValues>0.114394672 -0.13636069</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.276205957</internalNodes>
          <leafValues>-0.346781522 0.0448608659</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.135700628</internalNodes>
          <leafValues>0.0652046949 -0.224408269</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.00247535994</internalNodes>
          <leafValues>-0.0652819648 0.206428006</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.0305501632</internalNodes>
          <leafValues>0.176870257 -0.0828377083</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.00293939165</internalNodes>
          <leafValues>-0.08461532 0.191231787</leafValues></_>
        <_>
          <internalNodes>0 -1 994 0.00559014035</internalNodes>
          <leafValues>-0.065792352 0.23689203</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.0439483412</internalNodes>
          <leafValues>-0.451749057 0.0361250937</leafValues></_>
        <_>
          <internalNodes>0 -1 996 0.00149016362</internalNodes>
          <leafValues>-0.116448127 0.126521707</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.0100605637</internalNodes>
          <leafValues>-0.897583067 0.0157585368</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.0222762823</internalNodes>
          <leafValues>-0.0305583738 0.459862471</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.00452812668</internalNodes>
          <leafValues>0.196713105 -0.0651301593</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0282847453</internalNodes>
          <leafValues>0.118210405 -0.105410807</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0620884858</internalNodes>
          <leafValues>0.288293749 -0.0431359448</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.119662814</internalNodes>
          <leafValues>-0.38050428 0.0369750448</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.328184307</internalNodes>
          <leafValues>0.160951287 -0.0763724595</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.793637037</internalNodes>
          <leafValues>-0.635757923 0.0187004972</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.0251650419</internalNodes>
          <leafValues>-0.0511544608 0.230452344</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.250060916</internalNodes>
          <leafValues>-0.227824196 0.050856486</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.00590072665</internalNodes>
          <leafValues>-0.475667715 0.0251300167</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.00239961594</internalNodes>
          <leafValues>-0.382075697 0.0269367788</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.316026896</internalNodes>
          <leafValues>-0.62697953 0.0154774543</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.0280304346</internalNodes>
          <leafValues>-0.72298485 0.0118380152</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.00232702657</internalNodes>
          <leafValues>0.0928972811 -0.11272575</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 0.00555682555</internalNodes>
          <leafValues>-0.0576313883 0.223263681</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 -0.00103995134</internalNodes>
          <leafValues>0.114688911 -0.0918044075</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.0197675787</internalNodes>
          <leafValues>0.0421878025 -0.280631006</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.0097639747</internalNodes>
          <leafValues>-0.0555620454 0.252686232</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.00965566002</internalNodes>
          <leafValues>-0.271917254 0.0432215519</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.192497715</internalNodes>
          <leafValues>-0.0556476116 0.224312216</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.000843864982</internalNodes>
          <leafValues>0.048458878 -0.226175934</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.0363291726</internalNodes>
          <leafValues>0.383826166 -0.0278811418</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.0120752919</internalNodes>
          <leafValues>-0.674796402 0.0207522623</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 0.0285933856</internalNodes>
          <leafValues>0.00814813934 -0.973924816</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.00193609949</internalNodes>
          <leafValues>0.122977719 -0.0878213793</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.151911825</internalNodes>
          <leafValues>0.0206979811 -0.486261845</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.0364342332</internalNodes>
          <leafValues>0.224704683 -0.049590081</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.0360777676</internalNodes>
          <leafValues>0.0756674856 -0.14472492</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.0114551624</internalNodes>
          <leafValues>-0.492747992 0.0200963132</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.00799319707</internalNodes>
          <leafValues>0.18570666 -0.0603244938</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.00134465226</internalNodes>
          <leafValues>0.147557944 -0.0716564432</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.00109269191</internalNodes>
          <leafValues>-0.0897059217 0.13203828</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 -0.0145524805</internalNodes>
          <leafValues>-0.0908243805 0.11979457</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 0.00312129525</internalNodes>
          <leafValues>0.0488268808 -0.205366105</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.0527708605</internalNodes>
          <leafValues>0.234653935 -0.0507939048</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 0.0015906815</internalNodes>
          <leafValues>-0.106655739 0.0963297859</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.00457887724</internalNodes>
          <leafValues>-0.0884737894 0.125963181</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.0799686313</internalNodes>
          <leafValues>0.13078171 -0.0831989199</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.0118821729</internalNodes>
          <leafValues>0.0304885656 -0.328522563</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.158065259</internalNodes>
          <leafValues>0.0607201122 -0.175334349</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 -0.0130622275</internalNodes>
          <leafValues>-0.32681796 0.0327004045</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.0016867246</internalNodes>
          <leafValues>0.110045597 -0.101229966</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 29 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.74309659</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1040 -0.545798898</internalNodes>
          <leafValues>0.315671384 -0.351682663</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 -0.138472348</internalNodes>
          <leafValues>0.139875188 -0.401263118</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.013750175</internalNodes>
          <leafValues>0.11250861 -0.407040447</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.00104893523</internalNodes>
          <leafValues>-0.445148915 0.109818608</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.124353394</internalNodes>
          <leafValues>0.300285995 -0.110525213</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 0.00242487853</internalNodes>
          <leafValues>-0.211297378 0.133127242</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.000390687259</internalNodes>
          <leafValues>0.222486883 -0.118313029</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.10727255</internalNodes>
          <leafValues>-0.209019884 0.119799159</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.00208235835</internalNodes>
          <leafValues>0.106680542 -0.21870923</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.0152792465</internalNodes>
          <leafValues>-0.269604176 0.0841477662</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.0231591519</internalNodes>
          <leafValues>0.155250549 -0.159802288</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 0.0010672519</internalNodes>
          <leafValues>-0.101009279 0.239837125</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.0859140903</internalNodes>
          <leafValues>0.0724672079 -0.307821423</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.00137409801</internalNodes>
          <leafValues>-0.319915742 0.0736887604</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 0.0264686514</internalNodes>
          <leafValues>-0.0699717253 0.311519921</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.00170554826</internalNodes>
          <leafValues>-0.137072802 0.144864276</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 0.0040704296</internalNodes>
          <leafValues>-0.157503635 0.122498751</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.0140795056</internalNodes>
          <leafValues>0.246601596 -0.0699848086</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.0964840055</internalNodes>
          <leafValues>-0.52607286 0.0327634327</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.0086071007</internalNodes>
          <leafValues>-0.070921205 0.236818776</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.00153508794</internalNodes>
          <leafValues>0.194152951 -0.0804329887</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.00154158159</internalNodes>
          <leafValues>0.301619768 -0.0490367264</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 0.00449699908</internalNodes>
          <leafValues>-0.154022291 0.090957351</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.0138993394</internalNodes>
          <leafValues>-0.089131631 0.155970991</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.0838172585</internalNodes>
          <leafValues>0.0484934971 -0.325482309</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.00198413618</internalNodes>
          <leafValues>-0.0996482819 0.190407574</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.00626788568</internalNodes>
          <leafValues>-0.125096202 0.13124989</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.00235322444</internalNodes>
          <leafValues>-0.119405858 0.122892469</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -0.0779146105</internalNodes>
          <leafValues>0.529626608 -0.0262476131</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.154653132</internalNodes>
          <leafValues>0.0219311379 -0.764336705</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 0.0227311328</internalNodes>
          <leafValues>-0.0440835431 0.337364167</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.0645624697</internalNodes>
          <leafValues>0.168723196 -0.0844146386</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.0685015023</internalNodes>
          <leafValues>-0.499247938 0.0291129407</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 -0.204806</internalNodes>
          <leafValues>-0.731767356 0.0138884215</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.0328915492</internalNodes>
          <leafValues>0.0267781224 -0.405101687</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.01578857</internalNodes>
          <leafValues>0.319276512 -0.037047483</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.124504402</internalNodes>
          <leafValues>-0.576886594 0.0238788612</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.0275354013</internalNodes>
          <leafValues>-0.488007545 0.0203294847</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 -0.0964790285</internalNodes>
          <leafValues>-0.254223555 0.0447435528</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.124234125</internalNodes>
          <leafValues>-0.213309303 0.0583268665</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 -0.0127685964</internalNodes>
          <leafValues>0.116814919 -0.122356899</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 -0.0194630064</internalNodes>
          <leafValues>-0.131698579 0.0946301967</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.00598313287</internalNodes>
          <leafValues>-0.0571957678 0.235566631</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.000634900643</internalNodes>
          <leafValues>0.16032207 -0.083495982</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.0588004515</internalNodes>
          <leafValues>-0.578145564 0.0223461278</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -0.00385720725</internalNodes>
          <leafValues>0.199458614 -0.0689027533</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.00119833474</internalNodes>
          <leafValues>-0.237817064 0.0498774797</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.0224572271</internalNodes>
          <leafValues>-0.0656572729 0.199314669</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.023647733</internalNodes>
          <leafValues>0.0425002165 -0.278219134</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.0279157702</internalNodes>
          <leafValues>0.155910328 -0.0788964182</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.10425555</internalNodes>
          <leafValues>0.0315440446 -0.383341074</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 -0.0144729475</internalNodes>
          <leafValues>-0.423437983 0.0259848293</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 0.00215967069</internalNodes>
          <leafValues>-0.106773786 0.121652953</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 0.00198229402</internalNodes>
          <leafValues>-0.0742729232 0.166844875</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.00475141034</internalNodes>
          <leafValues>0.0434381589 -0.275228977</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.0249102451</internalNodes>
          <leafValues>0.0307067167 -0.399943143</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 0.0063853329</internalNodes>
          <leafValues>0.0472736359 -0.240223244</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.00587796327</internalNodes>
          <leafValues>0.583130658 -0.0196320359</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.267414778</internalNodes>
          <leafValues>0.246515363 -0.0423561707</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.0135038849</internalNodes>
          <leafValues>0.114354782 -0.112575211</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 0.465676844</internalNodes>
          <leafValues>-0.0148715852 0.819983065</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0132510681</internalNodes>
          <leafValues>-0.517573714 0.0245770048</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.0412646458</internalNodes>
          <leafValues>0.0125151202 -0.74943459</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.229445398</internalNodes>
          <leafValues>-0.743023574 0.0105554257</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 -0.00194455555</internalNodes>
          <leafValues>0.187306285 -0.059140332</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 0.0102094291</internalNodes>
          <leafValues>-0.11084561 0.108270749</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 0.00993820466</internalNodes>
          <leafValues>-0.0621497333 0.205927849</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 -0.00765107572</internalNodes>
          <leafValues>-0.455407113 0.0267280526</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.0200837385</internalNodes>
          <leafValues>-0.502651393 0.0187934283</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.00190919114</internalNodes>
          <leafValues>0.0857415721 -0.122357383</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.000125141567</internalNodes>
          <leafValues>-0.116105162 0.087564528</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 -0.016803408</internalNodes>
          <leafValues>0.306972116 -0.0365305953</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.0499987528</internalNodes>
          <leafValues>-0.032297153 0.327490449</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 0.0116584962</internalNodes>
          <leafValues>-0.016209092 0.560134649</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.0120616723</internalNodes>
          <leafValues>-0.596239805 0.0177010205</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 -0.00216740929</internalNodes>
          <leafValues>-0.292972237 0.0315882824</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.0599552989</internalNodes>
          <leafValues>0.70537132 -0.0181542635</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.000467511592</internalNodes>
          <leafValues>0.11065308 -0.0839582756</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.00895070098</internalNodes>
          <leafValues>0.175052643 -0.0528259426</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 0.00564759457</internalNodes>
          <leafValues>0.0432228111 -0.237855837</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 30 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.61559057</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1120 -0.70781678</internalNodes>
          <leafValues>0.276904851 -0.410677582</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.0020677615</internalNodes>
          <leafValues>0.158975393 -0.443295896</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.0154112848</internalNodes>
          <leafValues>-0.339101493 0.173806831</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.267276198</internalNodes>
          <leafValues>0.282867551 -0.141162097</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.00941349845</internalNodes>
          <leafValues>0.204811558 -0.173916787</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.00115581905</internalNodes>
          <leafValues>-0.11266569 0.289822817</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.00116743823</internalNodes>
          <leafValues>0.163918361 -0.174078345</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.0169107672</internalNodes>
          <leafValues>0.0681781247 -0.391336173</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 0.0461053327</internalNodes>
          <leafValues>0.0564815253 -0.408406436</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 0.0651387125</internalNodes>
          <leafValues>-0.239750311 0.0966823474</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.0772025734</internalNodes>
          <leafValues>0.0604650527 -0.344530284</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 0.00685276929</internalNodes>
          <leafValues>0.0587730967 -0.413531691</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 -0.0152447214</internalNodes>
          <leafValues>0.171823844 -0.125102162</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.0187354386</internalNodes>
          <leafValues>-0.440084815 0.0407918431</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 -0.00348287961</internalNodes>
          <leafValues>0.15521194 -0.13806951</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.0046408996</internalNodes>
          <leafValues>-0.0994678363 0.231489763</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.00105525285</internalNodes>
          <leafValues>-0.0799155459 0.206307024</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 0.00370269432</internalNodes>
          <leafValues>-0.170482397 0.0973275676</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.000417992123</internalNodes>
          <leafValues>0.224413201 -0.0780068785</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.0018596428</internalNodes>
          <leafValues>0.0687181354 -0.255386055</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.0672338605</internalNodes>
          <leafValues>0.0663079098 -0.243364885</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 0.000347775611</internalNodes>
          <leafValues>-0.282120049 0.0547115281</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 0.00140930736</internalNodes>
          <leafValues>-0.046500463 0.353370935</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.084258534</internalNodes>
          <leafValues>-0.379275292 0.0419861525</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.0518029854</internalNodes>
          <leafValues>-0.086968489 0.181225345</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.0300235413</internalNodes>
          <leafValues>-0.476832151 0.0343092866</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.00934202876</internalNodes>
          <leafValues>0.108862385 -0.158882126</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.00956143811</internalNodes>
          <leafValues>-0.836548924 0.0174937975</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.0149936881</internalNodes>
          <leafValues>0.137634665 -0.10990379</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.0451469123</internalNodes>
          <leafValues>0.057876341 -0.309657276</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 0.0276406426</internalNodes>
          <leafValues>-0.0344596505 0.408409923</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 0.0286872387</internalNodes>
          <leafValues>-0.0604952499 0.224653393</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 -0.0195695013</internalNodes>
          <leafValues>0.229725569 -0.0647451058</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.0603039414</internalNodes>
          <leafValues>-0.827755332 0.0183460489</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.00130692427</internalNodes>
          <leafValues>-0.544778883 0.0190907363</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.0578006841</internalNodes>
          <leafValues>-0.550083935 0.021232646</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.454961568</internalNodes>
          <leafValues>-0.584985435 0.0199076198</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.36980176</internalNodes>
          <leafValues>0.449024349 -0.0308291521</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.120038167</internalNodes>
          <leafValues>-0.36087811 0.044875171</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.00170991686</internalNodes>
          <leafValues>0.0288127661 -0.416936338</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 0.0025979483</internalNodes>
          <leafValues>0.0470458195 -0.274175823</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 0.0652778372</internalNodes>
          <leafValues>-0.0330919847 0.499011934</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.0850860327</internalNodes>
          <leafValues>0.0463313796 -0.316377014</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 0.00157888688</internalNodes>
          <leafValues>-0.0478772521 0.290358156</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.0112083908</internalNodes>
          <leafValues>-0.100886427 0.130932614</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.652658522</internalNodes>
          <leafValues>0.250147462 -0.0507840849</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.0154840909</internalNodes>
          <leafValues>-0.359762371 0.0416559987</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.00157563679</internalNodes>
          <leafValues>0.0990073532 -0.150110051</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.00189717975</internalNodes>
          <leafValues>-0.0659182966 0.190941483</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 -0.154478118</internalNodes>
          <leafValues>-0.550970137 0.0250706617</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.00409412105</internalNodes>
          <leafValues>0.08654847 -0.147860155</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 -0.0557865091</internalNodes>
          <leafValues>-0.484536409 0.0304105803</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 -0.00957756862</internalNodes>
          <leafValues>0.217959061 -0.0600407533</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.0183815807</internalNodes>
          <leafValues>0.056829419 -0.280784398</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.0017133475</internalNodes>
          <leafValues>0.153279662 -0.0803999901</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.0595808923</internalNodes>
          <leafValues>0.18202135 -0.0736316666</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.0504193231</internalNodes>
          <leafValues>-0.161428437 0.0997624621</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.0559815839</internalNodes>
          <leafValues>-0.533634007 0.0222488623</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.015370585</internalNodes>
          <leafValues>-0.51041019 0.0219840035</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 0.00332328165</internalNodes>
          <leafValues>-0.122664846 0.0978182703</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.330223829</internalNodes>
          <leafValues>0.0128954155 -0.891963005</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 0.290545702</internalNodes>
          <leafValues>0.01826372 -0.541514993</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 -0.0268934295</internalNodes>
          <leafValues>-0.329933524 0.0374628082</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 0.0118854158</internalNodes>
          <leafValues>0.0496997423 -0.253803521</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.0107111176</internalNodes>
          <leafValues>0.207886457 -0.0558592454</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.00807299651</internalNodes>
          <leafValues>0.0214445051 -0.554831266</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.118766472</internalNodes>
          <leafValues>0.0250146929 -0.411156356</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.0429160148</internalNodes>
          <leafValues>-0.0421633199 0.297795027</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 0.114522651</internalNodes>
          <leafValues>0.018629536 -0.705363572</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.0294598341</internalNodes>
          <leafValues>0.0979667678 -0.139502063</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 -0.0821129531</internalNodes>
          <leafValues>-0.737951815 0.0154095693</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.223419428</internalNodes>
          <leafValues>-0.663052797 0.0145105524</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 0.0425075218</internalNodes>
          <leafValues>0.0335689187 -0.333903253</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.284978479</internalNodes>
          <leafValues>-0.362050027 0.0336487368</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.0204634238</internalNodes>
          <leafValues>-0.24397096 0.0442235768</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.037913885</internalNodes>
          <leafValues>-0.558413565 0.0187298078</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 0.00371003617</internalNodes>
          <leafValues>-0.0730948001 0.153644815</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.00542721152</internalNodes>
          <leafValues>0.167420849 -0.0811419338</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.0024876222</internalNodes>
          <leafValues>-0.0708475262 0.162733465</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.027046239</internalNodes>
          <leafValues>-0.102326922 0.108619712</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 31 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.65787399</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1200 -0.515617609</internalNodes>
          <leafValues>0.301530153 -0.410036713</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.0133410376</internalNodes>
          <leafValues>0.147432253 -0.328001857</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 -0.0190058276</internalNodes>
          <leafValues>0.187728465 -0.233498856</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 0.0041024955</internalNodes>
          <leafValues>-0.187701494 0.202297658</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.00200490351</internalNodes>
          <leafValues>0.113695681 -0.289566278</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.00579749793</internalNodes>
          <leafValues>0.148041978 -0.227755353</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.0345909074</internalNodes>
          <leafValues>-0.412093401 0.065678522</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.0009129151</internalNodes>
          <leafValues>-0.108696118 0.262838304</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.00282158051</internalNodes>
          <leafValues>-0.115423754 0.248624206</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 0.00251277303</internalNodes>
          <leafValues>-0.0877321661 0.224370867</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 -0.00688582193</internalNodes>
          <leafValues>0.134148538 -0.188963771</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.177529573</internalNodes>
          <leafValues>0.175362229 -0.137234852</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -0.00778781809</internalNodes>
          <leafValues>0.144290075 -0.153881177</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 0.00399905257</internalNodes>
          <leafValues>-0.210524142 0.115746021</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 0.00375747122</internalNodes>
          <leafValues>-0.0810546204 0.259901047</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 0.00103047513</internalNodes>
          <leafValues>-0.203161165 0.0889598951</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 -0.0439985059</internalNodes>
          <leafValues>-0.383772641 0.0506690741</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 -0.0297973901</internalNodes>
          <leafValues>-0.266059369 0.0677049458</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 -0.0113407345</internalNodes>
          <leafValues>0.0972403139 -0.162338212</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.00869565643</internalNodes>
          <leafValues>-0.0331478678 0.598591745</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.103774443</internalNodes>
          <leafValues>0.428409666 -0.0353484303</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 0.0211877897</internalNodes>
          <leafValues>-0.146555394 0.118579648</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 0.00256514782</internalNodes>
          <leafValues>-0.0784092993 0.200286925</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.00406031869</internalNodes>
          <leafValues>0.167498499 -0.10035897</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 0.00196507992</internalNodes>
          <leafValues>-0.179781795 0.0852758586</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 -0.424262077</internalNodes>
          <leafValues>-0.425675094 0.0420629382</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 0.0259920992</internalNodes>
          <leafValues>-0.0594893992 0.287916243</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.0426019281</internalNodes>
          <leafValues>0.271875679 -0.0665308908</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 -0.00564651005</internalNodes>
          <leafValues>0.186414674 -0.0882568657</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 -0.0636138245</internalNodes>
          <leafValues>-0.477690071 0.0369564891</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.00414546393</internalNodes>
          <leafValues>0.432178468 -0.0368058681</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 0.133978561</internalNodes>
          <leafValues>0.0520071611 -0.302868694</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 -0.0132359918</internalNodes>
          <leafValues>-0.593658626 0.0254781675</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 -0.0184874497</internalNodes>
          <leafValues>0.158756986 -0.0944541022</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 0.001103002</internalNodes>
          <leafValues>-0.0938290209 0.179746121</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.0120836962</internalNodes>
          <leafValues>0.0687810183 -0.249727324</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 -0.0256977119</internalNodes>
          <leafValues>-0.614678204 0.0218982603</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.102422051</internalNodes>
          <leafValues>-0.418531895 0.0279028118</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 0.0154026644</internalNodes>
          <leafValues>0.0512044579 -0.255136937</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 -0.000536899082</internalNodes>
          <leafValues>0.0832507089 -0.148361683</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.000522877497</internalNodes>
          <leafValues>0.169752091 -0.080222927</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -0.202737093</internalNodes>
          <leafValues>-0.920732439 0.0147607336</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 -0.0436342731</internalNodes>
          <leafValues>-0.621443748 0.0147631103</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 0.0121945329</internalNodes>
          <leafValues>0.0335948803 -0.337357432</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 0.0226278901</internalNodes>
          <leafValues>0.0639488474 -0.198636919</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 -0.000991746085</internalNodes>
          <leafValues>0.166471452 -0.0745144561</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.0801316723</internalNodes>
          <leafValues>-0.149544716 0.0806133896</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.0203035623</internalNodes>
          <leafValues>-0.409042358 0.0293845944</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.00121483579</internalNodes>
          <leafValues>-0.102807671 0.140481874</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.0222118385</internalNodes>
          <leafValues>0.102360204 -0.140453354</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 0.00098908646</internalNodes>
          <leafValues>-0.068582207 0.185836062</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 0.00164860126</internalNodes>
          <leafValues>-0.0920566916 0.140329957</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.00233803317</internalNodes>
          <leafValues>0.235287786 -0.0684670657</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 0.0022369877</internalNodes>
          <leafValues>-0.576658547 0.0211151056</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 0.0986959934</internalNodes>
          <leafValues>0.0477418117 -0.240022689</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.00851241034</internalNodes>
          <leafValues>0.085571073 -0.161492676</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 0.0334572606</internalNodes>
          <leafValues>-0.0411483906 0.312575817</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 -0.0457310453</internalNodes>
          <leafValues>-0.309545755 0.0431618132</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 0.0675067604</internalNodes>
          <leafValues>0.0188590512 -0.592874765</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 -0.0287983827</internalNodes>
          <leafValues>0.246530458 -0.0570500828</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 0.10557574</internalNodes>
          <leafValues>0.0441736169 -0.280950218</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 0.00285504665</internalNodes>
          <leafValues>-0.0839218572 0.165925398</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 0.038675908</internalNodes>
          <leafValues>0.0244646091 -0.505340576</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 -0.00586156361</internalNodes>
          <leafValues>-0.403921604 0.0297565199</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 0.118538454</internalNodes>
          <leafValues>0.0150812007 -0.699982882</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 -0.0153518664</internalNodes>
          <leafValues>-0.362571299 0.0296594966</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.00170326047</internalNodes>
          <leafValues>0.275031507 -0.0475034602</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 0.100033268</internalNodes>
          <leafValues>0.0472097062 -0.249219403</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 -0.269728422</internalNodes>
          <leafValues>-0.289160818 0.0444375165</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 0.00177964731</internalNodes>
          <leafValues>-0.122026846 0.102641076</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 0.149471909</internalNodes>
          <leafValues>-0.0235358644 0.535883069</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 0.222535223</internalNodes>
          <leafValues>0.015576656 -0.911044419</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.0953080803</internalNodes>
          <leafValues>-0.696394026 0.0132901985</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 0.0669913217</internalNodes>
          <leafValues>-0.0355138779 0.361730635</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0395871885</internalNodes>
          <leafValues>-0.878489435 0.0148461713</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 0.0349014215</internalNodes>
          <leafValues>-0.0347074531 0.359864384</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 0.0491139367</internalNodes>
          <leafValues>0.0400089771 -0.316958159</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 0.0200334881</internalNodes>
          <leafValues>-0.094357796 0.125834644</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 0.000344645523</internalNodes>
          <leafValues>-0.0847635046 0.132378802</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 -0.0398817807</internalNodes>
          <leafValues>-0.221560508 0.0484646633</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 32 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.65505719</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1280 -0.0629287511</internalNodes>
          <leafValues>0.302262306 -0.326602668</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 -0.661063015</internalNodes>
          <leafValues>0.186564371 -0.359806687</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 -0.0474310964</internalNodes>
          <leafValues>0.0993936285 -0.453271717</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 0.00274001947</internalNodes>
          <leafValues>-0.317598999 0.118282884</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 -0.00438397191</internalNodes>
          <leafValues>0.124210283 -0.288101822</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.0176945254</internalNodes>
          <leafValues>0.128592655 -0.242953688</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 -0.135988355</internalNodes>
          <leafValues>0.204312742 -0.120728225</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 -0.0108921304</internalNodes>
          <leafValues>0.418271065 -0.0664694235</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.148305878</internalNodes>
          <leafValues>-0.544964671 0.0534267277</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 -0.0146783367</internalNodes>
          <leafValues>0.110545434 -0.217834607</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 0.000328830152</internalNodes>
          <leafValues>-0.0975437984 0.222038448</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 0.0232722312</internalNodes>
          <leafValues>-0.0647813007 0.29778713</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 -0.00210492662</internalNodes>
          <leafValues>0.106656857 -0.182723954</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 0.0112705305</internalNodes>
          <leafValues>0.0478144214 -0.394326717</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 -0.00185503927</internalNodes>
          <leafValues>0.124184355 -0.147767335</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.0367206074</internalNodes>
          <leafValues>-0.573994815 0.0379527695</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 -0.0487346426</internalNodes>
          <leafValues>0.53892535 -0.0386497267</leafValues></_>
        <_>
          <internalNodes>0 -1 1297 -0.000505917473</internalNodes>
          <leafValues>0.130782992 -0.13371031</leafValues></_>
        <_>
          <internalNodes>0 -1 1298 -0.0864531547</internalNodes>
          <leafValues>0.524306834 -0.0329737216</leafValues></_>
        <_>
          <internalNodes>0 -1 1299 0.0637498349</internalNodes>
          <leafValues>0.0548083037 -0.346470296</leafValues></_>
        <_>
          <internalNodes>0 -1 1300 -0.0158797279</internalNodes>
          <leafValues>0.323122263 -0.0508291312</leafValues></_>
        <_>
          <internalNodes>0 -1 1301 -0.000814043451</internalNodes>
          <leafValues>0.108302549 -0.162782609</leafValues></_>
        <_>
          <internalNodes>0 -1 1302 -0.0645241067</internalNodes>
          <leafValues>0.297984987 -0.0592395961</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 -0.113784216</internalNodes>
          <leafValues>-0.337523788 0.0538667776</leafValues></_>
        <_>
          <internalNodes>0 -1 1304 0.00925274752</internalNodes>
          <leafValues>-0.0674267113 0.283703029</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 0.137244731</internalNodes>
          <leafValues>0.078848213 -0.197031513</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 0.427771926</internalNodes>
          <leafValues>-0.0234026872 0.735850275</leafValues></_>
        <_>
          <internalNodes>0 -1 1307 -0.108510971</internalNodes>
          <leafValues>0.141372338 -0.121529303</leafValues></_>
        <_>
          <internalNodes>0 -1 1308 0.0332738161</internalNodes>
          <leafValues>0.0479331054 -0.329060912</leafValues></_>
        <_>
          <internalNodes>0 -1 1309 -0.0132335313</internalNodes>
          <leafValues>0.246812284 -0.0738112703</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 -0.114588812</internalNodes>
          <leafValues>-0.932898879 0.0164645165</leafValues></_>
        <_>
          <internalNodes>0 -1 1311 -0.179007739</internalNodes>
          <leafValues>-0.337780744 0.0390101932</leafValues></_>
        <_>
          <internalNodes>0 -1 1312 0.00892254151</internalNodes>
          <leafValues>-0.123461783 0.136785492</leafValues></_>
        <_>
          <internalNodes>0 -1 1313 0.0115772719</internalNodes>
          <leafValues>0.0437738039 -0.426484764</leafValues></_>
        <_>
          <internalNodes>0 -1 1314 0.00594695704</internalNodes>
          <leafValues>-0.0442277752 0.407276928</leafValues></_>
        <_>
          <internalNodes>0 -1 1315 -0.000996856252</internalNodes>
          <leafValues>0.120288581 -0.123392239</leafValues></_>
        <_>
          <internalNodes>0 -1 1316 0.109558694</internalNodes>
          <leafValues>0.0691374317 -0.214301646</leafValues></_>
        <_>
          <internalNodes>0 -1 1317 0.0186629202</internalNodes>
          <leafValues>0.0268849265 -0.536756277</leafValues></_>
        <_>
          <internalNodes>0 -1 1318 -0.000357439276</internalNodes>
          <leafValues>-0.0967308879 0.15791142</leafValues></_>
        <_>
          <internalNodes>0 -1 1319 -0.26015684</internalNodes>
          <leafValues>0.180345818 -0.0928725004</leafValues></_>
        <_>
          <internalNodes>0 -1 1320 0.032369934</internalNodes>
          <leafValues>-0.0433386564 0.318039149</leafValues></_>
        <_>
          <internalNodes>0 -1 1321 0.182185024</internalNodes>
          <leafValues>-0.0401899479 0.362456441</leafValues></_>
        <_>
          <internalNodes>0 -1 1322 0.0192832425</internalNodes>
          <leafValues>0.0636961535 -0.214766368</leafValues></_>
        <_>
          <internalNodes>0 -1 1323 0.0364085585</internalNodes>
          <leafValues>0.018218914 -0.662982821</leafValues></_>
        <_>
          <internalNodes>0 -1 1324 0.117083877</internalNodes>
          <leafValues>0.041216474 -0.293528259</leafValues></_>
        <_>
          <internalNodes>0 -1 1325 0.104235411</internalNodes>
          <leafValues>0.0572653972 -0.237147212</leafValues></_>
        <_>
          <internalNodes>0 -1 1326 0.00343964808</internalNodes>
          <leafValues>-0.0928355902 0.146571815</leafValues></_>
        <_>
          <internalNodes>0 -1 1327 0.103989676</internalNodes>
          <leafValues>0.0422865003 -0.360496402</leafValues></_>
        <_>
          <internalNodes>0 -1 1328 -0.189545706</internalNodes>
          <leafValues>0.577886641 -0.0228095856</leafValues></_>
        <_>
          <internalNodes>0 -1 1329 -0.00111978792</internalNodes>
          <leafValues>-0.128536388 0.109276213</leafValues></_>
        <_>
          <internalNodes>0 -1 1330 -0.000936307188</internalNodes>
          <leafValues>0.129611358 -0.10063605</leafValues></_>
        <_>
          <internalNodes>0 -1 1331 -0.00214835908</internalNodes>
          <leafValues>0.0725261644 -0.18304576</leafValues></_>
        <_>
          <internalNodes>0 -1 1332 -0.0189848132</internalNodes>
          <leafValues>0.165995777 -0.0788062885</leafValues></_>
        <_>
          <internalNodes>0 -1 1333 -0.0266073309</internalNodes>
          <leafValues>0.338819772 -0.0388996229</leafValues></_>
        <_>
          <internalNodes>0 -1 1334 -0.0350262485</internalNodes>
          <leafValues>-0.248018906 0.0561026521</leafValues></_>
        <_>
          <internalNodes>0 -1 1335 -0.204206884</internalNodes>
          <leafValues>-0.711238384 0.0172936041</leafValues></_>
        <_>
          <internalNodes>0 -1 1336 -0.00170808937</internalNodes>
          <leafValues>-0.514792621 0.0206731167</leafValues></_>
        <_>
          <internalNodes>0 -1 1337 -0.0415170603</internalNodes>
          <leafValues>-0.443924725 0.024996154</leafValues></_>
        <_>
          <internalNodes>0 -1 1338 -0.0462918356</internalNodes>
          <leafValues>-0.236003771 0.0525542609</leafValues></_>
        <_>
          <internalNodes>0 -1 1339 -0.201727092</internalNodes>
          <leafValues>-0.695095599 0.0172477271</leafValues></_>
        <_>
          <internalNodes>0 -1 1340 -0.00201698067</internalNodes>
          <leafValues>0.23080565 -0.0536155812</leafValues></_>
        <_>
          <internalNodes>0 -1 1341 0.00302058691</internalNodes>
          <leafValues>0.0738691464 -0.154224947</leafValues></_>
        <_>
          <internalNodes>0 -1 1342 0.0014290954</internalNodes>
          <leafValues>-0.111004345 0.103058837</leafValues></_>
        <_>
          <internalNodes>0 -1 1343 0.0179674644</internalNodes>
          <leafValues>-0.0410165973 0.314138979</leafValues></_>
        <_>
          <internalNodes>0 -1 1344 0.256984949</internalNodes>
          <leafValues>-0.0169160254 0.719184756</leafValues></_>
        <_>
          <internalNodes>0 -1 1345 0.0170921199</internalNodes>
          <leafValues>0.0256244224 -0.515432239</leafValues></_>
        <_>
          <internalNodes>0 -1 1346 -0.0594106987</internalNodes>
          <leafValues>0.678572953 -0.017860651</leafValues></_>
        <_>
          <internalNodes>0 -1 1347 0.0344011448</internalNodes>
          <leafValues>-0.200048879 0.0627242103</leafValues></_>
        <_>
          <internalNodes>0 -1 1348 0.0505948737</internalNodes>
          <leafValues>-0.0228301864 0.489479065</leafValues></_>
        <_>
          <internalNodes>0 -1 1349 -0.0195654389</internalNodes>
          <leafValues>-0.434445858 0.0303048473</leafValues></_>
        <_>
          <internalNodes>0 -1 1350 0.00453508785</internalNodes>
          <leafValues>0.0206965357 -0.541591108</leafValues></_>
        <_>
          <internalNodes>0 -1 1351 0.0123141259</internalNodes>
          <leafValues>0.162741289 -0.0761045963</leafValues></_>
        <_>
          <internalNodes>0 -1 1352 -0.00344541436</internalNodes>
          <leafValues>0.165264875 -0.0735056996</leafValues></_>
        <_>
          <internalNodes>0 -1 1353 0.00167427165</internalNodes>
          <leafValues>-0.0952497497 0.133623376</leafValues></_>
        <_>
          <internalNodes>0 -1 1354 0.0509604886</internalNodes>
          <leafValues>0.0196428392 -0.624162853</leafValues></_>
        <_>
          <internalNodes>0 -1 1355 0.091338627</internalNodes>
          <leafValues>-0.0302511845 0.381063968</leafValues></_>
        <_>
          <internalNodes>0 -1 1356 0.000543052854</internalNodes>
          <leafValues>-0.0787051544 0.14081414</leafValues></_>
        <_>
          <internalNodes>0 -1 1357 0.000140736898</internalNodes>
          <leafValues>-0.0900756195 0.115834303</leafValues></_>
        <_>
          <internalNodes>0 -1 1358 -0.560714126</internalNodes>
          <leafValues>0.880875587 -0.011671463</leafValues></_>
        <_>
          <internalNodes>0 -1 1359 0.027890753</internalNodes>
          <leafValues>0.0514332056 -0.214824259</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 33 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.58587825</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1360 -0.761648118</internalNodes>
          <leafValues>0.352843106 -0.32438755</leafValues></_>
        <_>
          <internalNodes>0 -1 1361 0.00109705771</internalNodes>
          <leafValues>-0.513735712 0.128375947</leafValues></_>
        <_>
          <internalNodes>0 -1 1362 -0.0777269974</internalNodes>
          <leafValues>0.127044097 -0.419505626</leafValues></_>
        <_>
          <internalNodes>0 -1 1363 0.0151058417</internalNodes>
          <leafValues>0.083032161 -0.513558447</leafValues></_>
        <_>
          <internalNodes>0 -1 1364 0.00875693373</internalNodes>
          <leafValues>-0.181921795 0.149644718</leafValues></_>
        <_>
          <internalNodes>0 -1 1365 -0.00244355481</internalNodes>
          <leafValues>0.112970434 -0.23452805</leafValues></_>
        <_>
          <internalNodes>0 -1 1366 -0.00324741472</internalNodes>
          <leafValues>0.111649141 -0.225135207</leafValues></_>
        <_>
          <internalNodes>0 -1 1367 -0.0134159233</internalNodes>
          <leafValues>0.144794539 -0.170597568</leafValues></_>
        <_>
          <internalNodes>0 -1 1368 -0.00561303552</internalNodes>
          <leafValues>0.123503856 -0.174152419</leafValues></_>
        <_>
          <internalNodes>0 -1 1369 0.00704717636</internalNodes>
          <leafValues>-0.100411326 0.226781607</leafValues></_>
        <_>
          <internalNodes>0 -1 1370 -0.27727887</internalNodes>
          <leafValues>0.678518474 -0.0338797979</leafValues></_>
        <_>
          <internalNodes>0 -1 1371 0.00870799832</internalNodes>
          <leafValues>-0.16454418 0.16622594</leafValues></_>
        <_>
          <internalNodes>0 -1 1372 0.00502158515</internalNodes>
          <leafValues>-0.207850695 0.105337352</leafValues></_>
        <_>
          <internalNodes>0 -1 1373 0.00113122724</internalNodes>
          <leafValues>-0.0876169354 0.227030635</leafValues></_>
        <_>
          <internalNodes>0 -1 1374 0.0120230392</internalNodes>
          <leafValues>-0.0761623532 0.262633055</leafValues></_>
        <_>
          <internalNodes>0 -1 1375 -0.326422036</internalNodes>
          <leafValues>0.445984453 -0.0457967035</leafValues></_>
        <_>
          <internalNodes>0 -1 1376 0.0391990729</internalNodes>
          <leafValues>0.0342978761 -0.604015708</leafValues></_>
        <_>
          <internalNodes>0 -1 1377 -0.0740700364</internalNodes>
          <leafValues>-0.60792315 0.0262520723</leafValues></_>
        <_>
          <internalNodes>0 -1 1378 -0.000613913173</internalNodes>
          <leafValues>0.183552191 -0.100825325</leafValues></_>
        <_>
          <internalNodes>0 -1 1379 0.00362889981</internalNodes>
          <leafValues>-0.295021236 0.0624396168</leafValues></_>
        <_>
          <internalNodes>0 -1 1380 0.00117635156</internalNodes>
          <leafValues>-0.0832320973 0.208407894</leafValues></_>
        <_>
          <internalNodes>0 -1 1381 -0.319275647</internalNodes>
          <leafValues>-0.336883515 0.0494388416</leafValues></_>
        <_>
          <internalNodes>0 -1 1382 0.00272177532</internalNodes>
          <leafValues>-0.0944191813 0.18953757</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 0.0011326957</internalNodes>
          <leafValues>-0.0644964874 0.227320716</leafValues></_>
        <_>
          <internalNodes>0 -1 1384 0.00185865257</internalNodes>
          <leafValues>0.0300695449 -0.554575145</leafValues></_>
        <_>
          <internalNodes>0 -1 1385 0.0541718304</internalNodes>
          <leafValues>-0.0329226404 0.556185722</leafValues></_>
        <_>
          <internalNodes>0 -1 1386 -0.401603222</internalNodes>
          <leafValues>0.208503649 -0.0745977685</leafValues></_>
        <_>
          <internalNodes>0 -1 1387 0.0918694288</internalNodes>
          <leafValues>0.0299804807 -0.549736857</leafValues></_>
        <_>
          <internalNodes>0 -1 1388 -0.0812255293</internalNodes>
          <leafValues>-0.261099458 0.0611390658</leafValues></_>
        <_>
          <internalNodes>0 -1 1389 -0.00375913735</internalNodes>
          <leafValues>0.145917624 -0.121618301</leafValues></_>
        <_>
          <internalNodes>0 -1 1390 -0.011884382</internalNodes>
          <leafValues>0.346414208 -0.0448497981</leafValues></_>
        <_>
          <internalNodes>0 -1 1391 -0.000360196747</internalNodes>
          <leafValues>0.137905657 -0.101873256</leafValues></_>
        <_>
          <internalNodes>0 -1 1392 -0.00464827847</internalNodes>
          <leafValues>-0.199411094 0.0698147938</leafValues></_>
        <_>
          <internalNodes>0 -1 1393 0.00318336487</internalNodes>
          <leafValues>-0.0470761061 0.288505465</leafValues></_>
        <_>
          <internalNodes>0 -1 1394 0.00166917965</internalNodes>
          <leafValues>-0.0607324205 0.219468296</leafValues></_>
        <_>
          <internalNodes>0 -1 1395 0.0251574405</internalNodes>
          <leafValues>0.0426348709 -0.324663192</leafValues></_>
        <_>
          <internalNodes>0 -1 1396 -0.00330816675</internalNodes>
          <leafValues>0.11358124 -0.112900086</leafValues></_>
        <_>
          <internalNodes>0 -1 1397 -0.124231882</internalNodes>
          <leafValues>-0.549730003 0.0268827099</leafValues></_>
        <_>
          <internalNodes>0 -1 1398 -0.907432675</internalNodes>
          <leafValues>-0.602561116 0.0193412695</leafValues></_>
        <_>
          <internalNodes>0 -1 1399 -0.0235402621</internalNodes>
          <leafValues>0.217364043 -0.0683132261</leafValues></_>
        <_>
          <internalNodes>0 -1 1400 -0.0486278459</internalNodes>
          <leafValues>0.25034526 -0.0701934695</leafValues></_>
        <_>
          <internalNodes>0 -1 1401 0.0578196794</internalNodes>
          <leafValues>-0.0248893462 0.5477314</leafValues></_>
        <_>
          <internalNodes>0 -1 1402 -0.0410085768</internalNodes>
          <leafValues>0.0784965828 -0.187668636</leafValues></_>
        <_>
          <internalNodes>0 -1 1403 -0.0766427517</internalNodes>
          <leafValues>-0.273206264 0.0491920337</leafValues></_>
        <_>
          <internalNodes>0 -1 1404 0.138738692</internalNodes>
          <leafValues>0.0297581982 -0.461030841</leafValues></_>
        <_>
          <internalNodes>0 -1 1405 0.211462498</internalNodes>
          <leafValues>0.0244890563 -0.494749039</leafValues></_>
        <_>
          <internalNodes>0 -1 1406 -0.00178418751</internalNodes>
          <leafValues>0.156076789 -0.0852512568</leafValues></_>
        <_>
          <internalNodes>0 -1 1407 0.0111888107</internalNodes>
          <leafValues>0.0363072343 -0.35644725</leafValues></_>
        <_>
          <internalNodes>0 -1 1408 -0.139860541</internalNodes>
          <leafValues>-0.362897038 0.0333270133</leafValues></_>
        <_>
          <internalNodes>0 -1 1409 -0.0162248872</internalNodes>
          <leafValues>-0.210318848 0.0696307719</leafValues></_>
        <_>
          <internalNodes>0 -1 1410 -0.0510730371</internalNodes>
          <leafValues>0.250074178 -0.0484325923</leafValues></_>
        <_>
          <internalNodes>0 -1 1411 -0.0420852527</internalNodes>
          <leafValues>-0.13911739 0.126139432</leafValues></_>
        <_>
          <internalNodes>0 -1 1412 -0.0222004242</internalNodes>
          <leafValues>0.154457822 -0.0917112455</leafValues></_>
        <_>
          <internalNodes>0 -1 1413 -0.500877798</internalNodes>
          <leafValues>0.871195674 -0.0144158788</leafValues></_>
        <_>
          <internalNodes>0 -1 1414 0.00186676462</internalNodes>
          <leafValues>0.0420074612 -0.304439813</leafValues></_>
        <_>
          <internalNodes>0 -1 1415 -0.138383538</internalNodes>
          <leafValues>-0.51794821 0.022567831</leafValues></_>
        <_>
          <internalNodes>0 -1 1416 0.0178589001</internalNodes>
          <leafValues>0.0159937572 -0.677326858</leafValues></_>
        <_>
          <internalNodes>0 -1 1417 -0.0310690198</internalNodes>
          <leafValues>-0.434010327 0.0252927095</leafValues></_>
        <_>
          <internalNodes>0 -1 1418 -0.00308648404</internalNodes>
          <leafValues>0.132672235 -0.0903741941</leafValues></_>
        <_>
          <internalNodes>0 -1 1419 -0.00479768729</internalNodes>
          <leafValues>0.0740896985 -0.17090635</leafValues></_>
        <_>
          <internalNodes>0 -1 1420 -0.0329599492</internalNodes>
          <leafValues>-0.248773098 0.0569943301</leafValues></_>
        <_>
          <internalNodes>0 -1 1421 -0.0550174154</internalNodes>
          <leafValues>-0.508081317 0.0243563335</leafValues></_>
        <_>
          <internalNodes>0 -1 1422 -0.0160794221</internalNodes>
          <leafValues>0.356247783 -0.0365853161</leafValues></_>
        <_>
          <internalNodes>0 -1 1423 0.0147580318</internalNodes>
          <leafValues>-0.103171304 0.139733002</leafValues></_>
        <_>
          <internalNodes>0 -1 1424 0.0287882425</internalNodes>
          <leafValues>0.0263091326 -0.502503693</leafValues></_>
        <_>
          <internalNodes>0 -1 1425 -0.0162177198</internalNodes>
          <leafValues>-0.33956933 0.0338639021</leafValues></_>
        <_>
          <internalNodes>0 -1 1426 -0.00426390301</internalNodes>
          <leafValues>0.101620942 -0.118953921</leafValues></_>
        <_>
          <internalNodes>0 -1 1427 0.00458175875</internalNodes>
          <leafValues>-0.0756911784 0.170626372</leafValues></_>
        <_>
          <internalNodes>0 -1 1428 0.0180871636</internalNodes>
          <leafValues>-0.0700015277 0.202702269</leafValues></_>
        <_>
          <internalNodes>0 -1 1429 0.269737542</internalNodes>
          <leafValues>0.014519874 -0.888938546</leafValues></_>
        <_>
          <internalNodes>0 -1 1430 -0.0146091916</internalNodes>
          <leafValues>0.251166373 -0.0526295602</leafValues></_>
        <_>
          <internalNodes>0 -1 1431 0.53939569</internalNodes>
          <leafValues>-0.016910078 0.746847212</leafValues></_>
        <_>
          <internalNodes>0 -1 1432 -0.0349873453</internalNodes>
          <leafValues>0.155209467 -0.0842032731</leafValues></_>
        <_>
          <internalNodes>0 -1 1433 0.00200341409</internalNodes>
          <leafValues>-0.0580987372 0.247144237</leafValues></_>
        <_>
          <internalNodes>0 -1 1434 -0.0069413241</internalNodes>
          <leafValues>-0.577092946 0.0250026211</leafValues></_>
        <_>
          <internalNodes>0 -1 1435 0.110013045</internalNodes>
          <leafValues>0.0863004774 -0.14724876</leafValues></_>
        <_>
          <internalNodes>0 -1 1436 0.0110420594</internalNodes>
          <leafValues>0.032471858 -0.41121304</leafValues></_>
        <_>
          <internalNodes>0 -1 1437 -0.00071806577</internalNodes>
          <leafValues>0.0959503204 -0.132491976</leafValues></_>
        <_>
          <internalNodes>0 -1 1438 0.00359042385</internalNodes>
          <leafValues>-0.0574982949 0.215729699</leafValues></_>
        <_>
          <internalNodes>0 -1 1439 -0.013767668</internalNodes>
          <leafValues>-0.482989162 0.0260269437</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>0 7 15 9 -1.0</_><_>5 7 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 12 -1.0</_><_>9 0 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 4 -1.0</_><_>2 6 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 12 -1.0</_><_>8 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 10 6 -1.0</_><_>2 3 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 11 -1.0</_><_>4 0 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 11 15 -1.0</_><_>5 6 11 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 12 12 -1.0</_><_>4 0 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 14 -1.0</_><_>4 0 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 8 12 -1.0</_><_>2 1 4 6 2.0</_><_>6 7 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 4 8 -1.0</_><_>0 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 10 7 -1.0</_><_>5 0 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>5 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 3 -1.0</_><_>5 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 9 -1.0</_><_>0 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 8 -1.0</_><_>12 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 4 -1.0</_><_>9 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 5 2 -1.0</_><_>4 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 12 -1.0</_><_>8 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 9 -1.0</_><_>6 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 1 -1.0</_><_>3 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 8 -1.0</_><_>1 1 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 4 2 -1.0</_><_>11 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 1 6 -1.0</_><_>8 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 13 3 -1.0</_><_>3 8 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 3 -1.0</_><_>4 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 4 6 -1.0</_><_>6 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 6 -1.0</_><_>8 5 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 2 -1.0</_><_>4 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 2 -1.0</_><_>4 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 10 -1.0</_><_>2 6 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 1 3 -1.0</_><_>6 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>5 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 8 3 -1.0</_><_>6 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 3 -1.0</_><_>9 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 8 -1.0</_><_>11 1 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 2 -1.0</_><_>0 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 6 2 -1.0</_><_>2 10 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 2 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 2 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 5 2 -1.0</_><_>10 0 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 6 -1.0</_><_>9 10 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 5 2 -1.0</_><_>5 5 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 9 -1.0</_><_>2 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 12 -1.0</_><_>1 2 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 3 -1.0</_><_>4 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 6 1 -1.0</_><_>0 14 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>10 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 1 -1.0</_><_>0 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 8 6 -1.0</_><_>2 3 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 12 -1.0</_><_>6 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 1 6 -1.0</_><_>12 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 3 -1.0</_><_>3 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>2 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 3 -1.0</_><_>3 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 12 3 -1.0</_><_>6 13 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 10 16 -1.0</_><_>1 0 10 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 6 -1.0</_><_>3 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 3 -1.0</_><_>3 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 6 -1.0</_><_>3 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 8 -1.0</_><_>0 3 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 3 -1.0</_><_>9 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 10 -1.0</_><_>12 0 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 1 2 -1.0</_><_>4 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 4 -1.0</_><_>8 2 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 6 1 -1.0</_><_>7 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 3 -1.0</_><_>0 7 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 8 -1.0</_><_>9 8 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>9 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 5 6 -1.0</_><_>10 5 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 8 3 -1.0</_><_>8 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 12 15 -1.0</_><_>5 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 6 -1.0</_><_>8 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 3 -1.0</_><_>5 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 15 -1.0</_><_>0 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 4 -1.0</_><_>6 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 16 6 -1.0</_><_>0 6 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 2 14 -1.0</_><_>10 0 1 7 2.0</_><_>11 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>2 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 7 -1.0</_><_>2 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 2 -1.0</_><_>9 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 9 -1.0</_><_>2 6 7 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 8 1 -1.0</_><_>2 9 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>10 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 4 -1.0</_><_>0 12 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 8 -1.0</_><_>11 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 11 3 -1.0</_><_>4 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 9 -1.0</_><_>12 5 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 4 -1.0</_><_>1 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 14 2 -1.0</_><_>1 14 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 15 -1.0</_><_>1 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>0 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 10 6 -1.0</_><_>0 10 5 3 2.0</_><_>5 13 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 4 6 -1.0</_><_>1 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 4 -1.0</_><_>11 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 8 -1.0</_><_>0 4 8 4 2.0</_><_>8 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 1 2 -1.0</_><_>13 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 6 -1.0</_><_>3 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 0 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 15 -1.0</_><_>6 5 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 5 -1.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 9 -1.0</_><_>6 8 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 6 -1.0</_><_>3 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 3 -1.0</_><_>3 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 3 -1.0</_><_>1 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 1 4 2.0</_><_>1 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 8 3 -1.0</_><_>8 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 14 -1.0</_><_>7 1 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 12 -1.0</_><_>13 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>9 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 1 3 -1.0</_><_>9 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 2 -1.0</_><_>0 1 3 1 2.0</_><_>3 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 6 -1.0</_><_>1 10 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 9 -1.0</_><_>10 4 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 5 -1.0</_><_>2 5 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 6 -1.0</_><_>3 9 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 3 -1.0</_><_>9 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 11 8 -1.0</_><_>2 5 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 2 -1.0</_><_>3 6 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 14 3 -1.0</_><_>2 13 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>1 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 2 -1.0</_><_>4 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 5 4 -1.0</_><_>5 4 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 2 1 -1.0</_><_>0 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 10 6 -1.0</_><_>1 9 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 2 -1.0</_><_>12 12 2 1 2.0</_><_>14 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 5 -1.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 7 -1.0</_><_>13 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 1 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 6 -1.0</_><_>2 7 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 13 6 -1.0</_><_>3 5 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 8 9 -1.0</_><_>0 1 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 4 1 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 12 -1.0</_><_>2 0 4 6 2.0</_><_>6 6 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 3 -1.0</_><_>3 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 12 -1.0</_><_>14 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 2 -1.0</_><_>14 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 12 15 -1.0</_><_>7 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 4 -1.0</_><_>0 6 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 8 -1.0</_><_>12 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 5 -1.0</_><_>5 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 4 3 -1.0</_><_>11 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 10 -1.0</_><_>14 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 2 6 -1.0</_><_>6 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 3 -1.0</_><_>3 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 4 -1.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 8 -1.0</_><_>1 4 6 4 2.0</_><_>7 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 5 -1.0</_><_>4 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 12 -1.0</_><_>0 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 3 -1.0</_><_>3 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 2 -1.0</_><_>0 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 4 -1.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 8 5 -1.0</_><_>7 4 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 12 -1.0</_><_>11 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 3 -1.0</_><_>11 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 1 2 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 7 -1.0</_><_>10 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 1 -1.0</_><_>10 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 6 1 -1.0</_><_>0 13 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>2 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 10 6 -1.0</_><_>5 10 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 3 4 -1.0</_><_>1 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 2 -1.0</_><_>5 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 6 -1.0</_><_>1 8 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 6 -1.0</_><_>10 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 2 -1.0</_><_>12 3 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 7 10 -1.0</_><_>3 3 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 10 -1.0</_><_>0 0 8 5 2.0</_><_>8 5 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 13 5 3 -1.0</_><_>11 14 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 2 -1.0</_><_>2 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 6 -1.0</_><_>3 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 3 -1.0</_><_>2 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 6 -1.0</_><_>7 8 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 9 12 -1.0</_><_>3 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 2 -1.0</_><_>15 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 4 -1.0</_><_>9 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 10 -1.0</_><_>9 5 3 5 2.0</_><_>12 10 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 5 -1.0</_><_>10 9 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 5 2 -1.0</_><_>0 0 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 2 1 -1.0</_><_>0 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 9 10 -1.0</_><_>9 5 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>1 8 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 9 -1.0</_><_>10 5 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 3 -1.0</_><_>12 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 3 -1.0</_><_>2 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 1 6 -1.0</_><_>12 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 9 -1.0</_><_>0 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 4 1 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>5 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 6 -1.0</_><_>4 5 12 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 3 -1.0</_><_>11 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 2 -1.0</_><_>9 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 15 -1.0</_><_>0 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 12 -1.0</_><_>0 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 3 -1.0</_><_>2 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 3 -1.0</_><_>3 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 1 2 -1.0</_><_>10 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 10 2 -1.0</_><_>4 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 5 -1.0</_><_>10 9 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 8 -1.0</_><_>1 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 10 -1.0</_><_>12 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 2 -1.0</_><_>7 4 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 6 3 -1.0</_><_>7 11 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 15 3 -1.0</_><_>1 14 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 6 -1.0</_><_>9 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 4 8 -1.0</_><_>4 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 1 2 -1.0</_><_>7 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>6 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 8 4 -1.0</_><_>7 4 4 2 2.0</_><_>11 6 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 3 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 2 -1.0</_><_>4 0 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 8 -1.0</_><_>3 8 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 5 6 -1.0</_><_>0 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 10 3 -1.0</_><_>2 9 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 6 -1.0</_><_>5 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 6 -1.0</_><_>2 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 6 -1.0</_><_>5 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 1 -1.0</_><_>3 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 8 3 -1.0</_><_>2 6 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 8 -1.0</_><_>0 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 6 -1.0</_><_>2 3 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 7 -1.0</_><_>4 3 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 9 6 -1.0</_><_>7 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 1 6 -1.0</_><_>9 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 2 -1.0</_><_>13 11 1 1 2.0</_><_>14 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 1 -1.0</_><_>5 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 6 7 -1.0</_><_>5 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 9 -1.0</_><_>12 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 1 6 -1.0</_><_>14 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 10 -1.0</_><_>10 0 3 5 2.0</_><_>13 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 8 -1.0</_><_>3 8 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 6 10 -1.0</_><_>3 2 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 11 -1.0</_><_>2 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 2 -1.0</_><_>0 9 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 3 -1.0</_><_>7 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 10 2 -1.0</_><_>1 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 8 -1.0</_><_>10 6 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 3 -1.0</_><_>4 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 12 2 -1.0</_><_>2 12 6 1 2.0</_><_>8 13 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 7 4 -1.0</_><_>6 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 6 -1.0</_><_>15 0 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 1 2 -1.0</_><_>14 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 1 12 -1.0</_><_>3 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>0 6 15 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 4 -1.0</_><_>10 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 4 3 -1.0</_><_>7 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>10 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 11 -1.0</_><_>1 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 9 -1.0</_><_>3 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 2 4 -1.0</_><_>10 4 1 2 2.0</_><_>11 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 6 1 -1.0</_><_>8 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 9 -1.0</_><_>0 5 8 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 3 -1.0</_><_>4 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 3 -1.0</_><_>10 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 10 3 -1.0</_><_>5 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 8 -1.0</_><_>0 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 15 -1.0</_><_>12 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 4 -1.0</_><_>3 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 2 -1.0</_><_>13 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 16 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 10 6 -1.0</_><_>5 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 10 6 -1.0</_><_>5 8 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 6 1 -1.0</_><_>2 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 5 -1.0</_><_>8 7 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 4 3 -1.0</_><_>11 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 5 -1.0</_><_>2 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 8 -1.0</_><_>3 4 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>14 0 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 8 -1.0</_><_>12 2 2 4 2.0</_><_>14 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 6 -1.0</_><_>10 6 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 12 3 -1.0</_><_>3 12 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 13 2 2 -1.0</_><_>14 13 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 9 5 -1.0</_><_>5 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 5 -1.0</_><_>5 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 3 -1.0</_><_>2 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 3 -1.0</_><_>8 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 13 6 -1.0</_><_>0 0 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 14 2 -1.0</_><_>1 14 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 3 -1.0</_><_>8 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 3 -1.0</_><_>6 3 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 8 -1.0</_><_>9 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 4 -1.0</_><_>2 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 2 -1.0</_><_>4 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 12 -1.0</_><_>6 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 3 1 -1.0</_><_>11 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 2 -1.0</_><_>11 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 7 -1.0</_><_>11 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 3 -1.0</_><_>11 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 9 -1.0</_><_>12 9 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 12 -1.0</_><_>10 4 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 2 -1.0</_><_>9 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 4 -1.0</_><_>3 7 5 2 2.0</_><_>8 9 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 10 -1.0</_><_>1 1 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 12 -1.0</_><_>12 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 5 8 -1.0</_><_>1 2 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 10 -1.0</_><_>0 2 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 9 -1.0</_><_>10 6 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 11 -1.0</_><_>10 5 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 8 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 2 1 -1.0</_><_>3 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 4 -1.0</_><_>4 6 1 2 2.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 4 -1.0</_><_>4 6 1 2 2.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 3 -1.0</_><_>2 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 10 2 -1.0</_><_>2 13 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 7 -1.0</_><_>8 2 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 6 -1.0</_><_>11 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 10 -1.0</_><_>0 0 1 5 2.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 12 -1.0</_><_>0 4 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 6 -1.0</_><_>1 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 4 -1.0</_><_>10 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 3 -1.0</_><_>5 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 7 3 -1.0</_><_>6 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 5 3 -1.0</_><_>0 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 15 -1.0</_><_>1 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 9 8 -1.0</_><_>7 0 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 1 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 4 8 -1.0</_><_>10 2 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 10 2 -1.0</_><_>4 9 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 8 -1.0</_><_>3 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 8 -1.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 8 -1.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 1 -1.0</_><_>10 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 3 -1.0</_><_>2 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 13 -1.0</_><_>2 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 12 -1.0</_><_>4 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 8 6 -1.0</_><_>7 3 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 6 -1.0</_><_>7 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 3 -1.0</_><_>5 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 14 -1.0</_><_>13 1 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 3 -1.0</_><_>4 5 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 2 11 -1.0</_><_>3 3 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 10 2 -1.0</_><_>0 13 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 7 3 -1.0</_><_>0 14 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 12 6 -1.0</_><_>2 10 12 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 6 4 -1.0</_><_>6 11 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 7 3 -1.0</_><_>1 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 7 3 -1.0</_><_>0 14 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 2 -1.0</_><_>6 7 2 1 2.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 9 12 -1.0</_><_>10 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 13 14 -1.0</_><_>3 1 13 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 4 2 -1.0</_><_>11 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 2 -1.0</_><_>15 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 6 -1.0</_><_>3 8 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 3 -1.0</_><_>0 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 1 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 6 -1.0</_><_>7 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 13 -1.0</_><_>11 3 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 6 -1.0</_><_>4 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 9 2 -1.0</_><_>6 14 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 4 -1.0</_><_>13 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 15 6 -1.0</_><_>1 2 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 5 6 -1.0</_><_>1 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>10 8 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 4 -1.0</_><_>4 7 1 2 2.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 3 -1.0</_><_>0 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 2 -1.0</_><_>0 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 5 -1.0</_><_>7 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 1 -1.0</_><_>3 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 6 8 -1.0</_><_>1 3 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 12 -1.0</_><_>6 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 4 -1.0</_><_>6 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 10 -1.0</_><_>14 2 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 2 3 -1.0</_><_>8 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 8 -1.0</_><_>0 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 4 -1.0</_><_>9 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 3 8 -1.0</_><_>12 1 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 2 -1.0</_><_>6 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 1 3 -1.0</_><_>9 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 8 -1.0</_><_>3 2 1 4 2.0</_><_>4 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 8 6 -1.0</_><_>6 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 4 -1.0</_><_>5 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 4 -1.0</_><_>7 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 5 2 -1.0</_><_>4 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 8 -1.0</_><_>5 8 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 1 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 6 2 -1.0</_><_>10 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 7 -1.0</_><_>10 5 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 12 -1.0</_><_>1 2 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 14 -1.0</_><_>5 0 5 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 8 -1.0</_><_>5 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 5 2 -1.0</_><_>1 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 7 4 -1.0</_><_>4 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>0 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 8 -1.0</_><_>3 6 5 4 2.0</_><_>8 10 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 12 -1.0</_><_>11 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 2 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 9 -1.0</_><_>12 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 4 -1.0</_><_>4 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 9 6 -1.0</_><_>9 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 10 1 4 -1.0</_><_>14 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 14 -1.0</_><_>1 1 15 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 15 6 -1.0</_><_>0 10 15 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 8 -1.0</_><_>5 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 6 -1.0</_><_>6 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 1 -1.0</_><_>13 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 11 -1.0</_><_>3 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 6 -1.0</_><_>14 2 1 3 2.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 10 -1.0</_><_>14 2 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 8 -1.0</_><_>7 8 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 1 -1.0</_><_>9 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 7 4 -1.0</_><_>5 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 13 3 3 -1.0</_><_>12 14 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 4 6 -1.0</_><_>3 4 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 6 -1.0</_><_>3 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 9 -1.0</_><_>2 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 12 -1.0</_><_>6 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 5 -1.0</_><_>11 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 1 2 -1.0</_><_>9 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 6 3 -1.0</_><_>5 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 1 -1.0</_><_>7 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 3 3 -1.0</_><_>2 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 3 -1.0</_><_>8 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 8 6 -1.0</_><_>6 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 10 -1.0</_><_>13 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 1 -1.0</_><_>11 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 2 -1.0</_><_>0 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 4 -1.0</_><_>1 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 1 -1.0</_><_>6 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 1 -1.0</_><_>7 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 6 -1.0</_><_>3 6 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 6 -1.0</_><_>15 2 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 5 -1.0</_><_>5 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 4 -1.0</_><_>3 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 12 -1.0</_><_>12 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 15 -1.0</_><_>1 0 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 4 -1.0</_><_>12 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 2 -1.0</_><_>10 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 5 3 -1.0</_><_>0 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 3 -1.0</_><_>5 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>12 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 4 -1.0</_><_>8 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 11 6 -1.0</_><_>0 9 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 3 -1.0</_><_>5 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 10 4 -1.0</_><_>6 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 2 6 -1.0</_><_>0 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 6 -1.0</_><_>4 6 5 3 2.0</_><_>9 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 2 -1.0</_><_>9 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 5 9 -1.0</_><_>0 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>8 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 12 4 -1.0</_><_>1 9 6 2 2.0</_><_>7 11 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 6 -1.0</_><_>9 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 4 6 -1.0</_><_>1 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 10 -1.0</_><_>1 1 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 1 3 -1.0</_><_>12 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 6 -1.0</_><_>13 6 1 3 2.0</_><_>14 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 6 -1.0</_><_>6 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 6 3 -1.0</_><_>6 13 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 4 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 12 -1.0</_><_>2 0 4 6 2.0</_><_>6 6 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 5 -1.0</_><_>0 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 6 -1.0</_><_>3 7 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 4 -1.0</_><_>1 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 4 -1.0</_><_>15 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 8 -1.0</_><_>15 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 4 -1.0</_><_>6 3 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 12 2 -1.0</_><_>4 12 6 1 2.0</_><_>10 13 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 10 -1.0</_><_>0 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 9 -1.0</_><_>2 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 4 -1.0</_><_>8 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 7 -1.0</_><_>6 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 4 3 -1.0</_><_>3 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 4 -1.0</_><_>9 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 12 -1.0</_><_>0 4 6 6 2.0</_><_>6 10 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 3 4 -1.0</_><_>10 2 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 9 -1.0</_><_>4 6 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 2 -1.0</_><_>0 0 1 1 2.0</_><_>1 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 13 10 -1.0</_><_>0 3 13 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 7 -1.0</_><_>2 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 3 -1.0</_><_>14 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 12 8 3 -1.0</_><_>8 13 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 7 6 -1.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 9 3 -1.0</_><_>10 11 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 6 -1.0</_><_>6 6 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>5 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 1 -1.0</_><_>9 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 7 -1.0</_><_>5 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 3 -1.0</_><_>14 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 2 -1.0</_><_>8 7 3 1 2.0</_><_>11 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 12 -1.0</_><_>10 4 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 1 -1.0</_><_>9 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 1 2 -1.0</_><_>10 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 3 -1.0</_><_>14 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 4 -1.0</_><_>15 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 9 -1.0</_><_>6 6 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 6 -1.0</_><_>13 5 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 14 -1.0</_><_>12 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 7 -1.0</_><_>1 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 1 6 -1.0</_><_>13 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 3 -1.0</_><_>8 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 6 -1.0</_><_>8 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 15 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>9 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 12 -1.0</_><_>15 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 5 12 -1.0</_><_>1 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 6 -1.0</_><_>4 8 5 3 2.0</_><_>9 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 3 -1.0</_><_>5 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 2 -1.0</_><_>0 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 8 -1.0</_><_>3 0 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 12 -1.0</_><_>12 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 12 -1.0</_><_>0 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 9 -1.0</_><_>12 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 4 -1.0</_><_>10 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 6 -1.0</_><_>4 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 7 3 -1.0</_><_>7 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 8 -1.0</_><_>5 0 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 6 2 -1.0</_><_>11 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 8 6 -1.0</_><_>0 3 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 4 1 -1.0</_><_>1 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 6 -1.0</_><_>6 8 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 2 -1.0</_><_>10 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 6 -1.0</_><_>7 2 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>8 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 8 -1.0</_><_>3 7 3 4 2.0</_><_>6 11 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 7 6 -1.0</_><_>3 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 9 -1.0</_><_>2 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 9 -1.0</_><_>5 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 3 -1.0</_><_>3 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 7 10 -1.0</_><_>9 3 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 4 -1.0</_><_>13 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 2 4 -1.0</_><_>0 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 4 2 -1.0</_><_>1 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 8 10 -1.0</_><_>0 3 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 8 -1.0</_><_>11 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 4 -1.0</_><_>11 5 1 2 2.0</_><_>12 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 7 -1.0</_><_>12 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 11 -1.0</_><_>2 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 3 -1.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 8 -1.0</_><_>13 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 11 3 -1.0</_><_>2 14 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 3 -1.0</_><_>6 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 9 -1.0</_><_>4 4 9 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 6 2 -1.0</_><_>5 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 2 1 -1.0</_><_>6 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 13 -1.0</_><_>0 2 6 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 8 -1.0</_><_>5 0 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 10 3 -1.0</_><_>1 5 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 5 -1.0</_><_>5 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 6 -1.0</_><_>4 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 10 3 -1.0</_><_>1 7 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 4 -1.0</_><_>3 8 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 3 3 -1.0</_><_>6 2 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 13 6 2 -1.0</_><_>10 13 3 1 2.0</_><_>13 14 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>5 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 4 -1.0</_><_>2 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 12 -1.0</_><_>2 4 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 9 -1.0</_><_>13 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 10 -1.0</_><_>2 4 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 7 -1.0</_><_>0 6 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 3 -1.0</_><_>4 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 4 2 -1.0</_><_>9 5 2 1 2.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>6 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 12 -1.0</_><_>0 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 4 -1.0</_><_>10 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 5 6 -1.0</_><_>4 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 8 -1.0</_><_>3 7 3 4 2.0</_><_>6 11 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 5 -1.0</_><_>13 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 3 -1.0</_><_>4 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 5 -1.0</_><_>6 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 3 -1.0</_><_>6 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 3 -1.0</_><_>3 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 6 -1.0</_><_>1 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>3 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 8 4 -1.0</_><_>2 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 12 -1.0</_><_>4 4 6 6 2.0</_><_>10 10 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 8 -1.0</_><_>3 7 4 4 2.0</_><_>7 11 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 5 9 -1.0</_><_>10 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>3 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>5 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 10 -1.0</_><_>3 1 5 5 2.0</_><_>8 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 1 8 -1.0</_><_>3 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 4 -1.0</_><_>15 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 5 -1.0</_><_>12 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 6 -1.0</_><_>10 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 2 -1.0</_><_>7 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>10 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 8 -1.0</_><_>5 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 5 -1.0</_><_>11 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 6 4 -1.0</_><_>6 1 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 1 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 1 10 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 2 3 -1.0</_><_>13 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 9 -1.0</_><_>14 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 5 -1.0</_><_>7 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 5 -1.0</_><_>10 0 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 6 4 -1.0</_><_>9 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 7 -1.0</_><_>11 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 4 6 -1.0</_><_>2 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 8 5 3 2.0</_><_>8 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 8 6 -1.0</_><_>7 9 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 2 -1.0</_><_>12 12 2 1 2.0</_><_>14 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 13 -1.0</_><_>2 2 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 3 -1.0</_><_>3 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 7 6 -1.0</_><_>3 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 8 -1.0</_><_>15 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 9 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 5 -1.0</_><_>6 7 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 5 -1.0</_><_>6 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 11 3 -1.0</_><_>5 13 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 6 -1.0</_><_>1 8 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 2 -1.0</_><_>12 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 8 3 -1.0</_><_>1 2 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 3 3 -1.0</_><_>6 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 1 4 -1.0</_><_>3 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 8 -1.0</_><_>5 5 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 6 -1.0</_><_>14 2 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 2 2 -1.0</_><_>2 11 1 1 2.0</_><_>3 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 6 16 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 4 -1.0</_><_>3 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 11 -1.0</_><_>14 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 4 -1.0</_><_>9 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>5 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 15 -1.0</_><_>15 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 14 -1.0</_><_>3 0 5 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 6 -1.0</_><_>12 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 6 -1.0</_><_>2 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 10 -1.0</_><_>2 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 6 -1.0</_><_>11 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 4 -1.0</_><_>7 8 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 4 -1.0</_><_>15 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 6 -1.0</_><_>2 4 2 3 2.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 6 -1.0</_><_>13 3 1 3 2.0</_><_>14 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>5 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 12 -1.0</_><_>4 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 8 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 3 -1.0</_><_>0 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 6 -1.0</_><_>5 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 10 -1.0</_><_>3 0 5 5 2.0</_><_>8 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 8 -1.0</_><_>1 6 2 4 2.0</_><_>3 10 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>2 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>5 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 5 3 -1.0</_><_>10 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 4 3 -1.0</_><_>11 13 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 6 -1.0</_><_>15 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 6 3 -1.0</_><_>9 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 10 6 -1.0</_><_>0 6 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 10 -1.0</_><_>2 1 6 5 2.0</_><_>8 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 2 -1.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 13 6 -1.0</_><_>0 3 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 7 -1.0</_><_>2 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 9 2 -1.0</_><_>6 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 9 2 -1.0</_><_>4 13 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 6 2 -1.0</_><_>3 10 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 6 16 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 6 -1.0</_><_>0 6 15 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 3 -1.0</_><_>1 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 2 -1.0</_><_>3 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 10 -1.0</_><_>0 6 1 5 2.0</_><_>1 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 3 3 -1.0</_><_>2 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 5 -1.0</_><_>8 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 4 6 -1.0</_><_>4 0 2 3 2.0</_><_>6 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 8 2 -1.0</_><_>0 1 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 6 -1.0</_><_>0 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 9 -1.0</_><_>14 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 14 2 -1.0</_><_>2 4 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 8 3 -1.0</_><_>3 6 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 10 3 3 -1.0</_><_>12 11 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 1 -1.0</_><_>10 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 3 -1.0</_><_>11 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 10 6 -1.0</_><_>5 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 8 -1.0</_><_>13 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 10 2 -1.0</_><_>4 12 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 7 8 -1.0</_><_>3 7 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 10 6 -1.0</_><_>6 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 12 -1.0</_><_>0 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 12 -1.0</_><_>0 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 3 -1.0</_><_>7 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 8 1 -1.0</_><_>1 10 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 2 2.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 4 -1.0</_><_>6 8 3 2 2.0</_><_>9 10 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 2 3 -1.0</_><_>0 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 6 -1.0</_><_>11 1 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 10 -1.0</_><_>6 6 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 1 6 -1.0</_><_>3 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 2 -1.0</_><_>1 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 3 6 -1.0</_><_>1 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 8 12 -1.0</_><_>8 1 4 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 8 8 -1.0</_><_>8 2 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 7 10 -1.0</_><_>2 6 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 5 2.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 10 -1.0</_><_>0 1 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 6 -1.0</_><_>13 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 3 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 7 6 -1.0</_><_>4 10 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 15 -1.0</_><_>14 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 3 -1.0</_><_>6 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 4 -1.0</_><_>2 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 8 6 -1.0</_><_>0 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 1 3 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 14 2 -1.0</_><_>2 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 2 3 -1.0</_><_>6 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 2 -1.0</_><_>4 9 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 4 -1.0</_><_>4 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 3 -1.0</_><_>9 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 15 -1.0</_><_>1 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 1 6 -1.0</_><_>7 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>7 7 3 3 2.0</_><_>10 10 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 10 -1.0</_><_>2 5 6 5 2.0</_><_>8 10 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 8 -1.0</_><_>0 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 1 3 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 6 -1.0</_><_>3 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 12 -1.0</_><_>7 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 7 4 -1.0</_><_>6 12 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 6 5 -1.0</_><_>10 9 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 9 6 -1.0</_><_>6 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 12 -1.0</_><_>2 2 1 6 2.0</_><_>3 8 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 6 -1.0</_><_>4 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 2 -1.0</_><_>13 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 2 -1.0</_><_>13 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 2 -1.0</_><_>5 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>5 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>12 3 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 4 2 -1.0</_><_>7 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 5 -1.0</_><_>5 1 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 3 -1.0</_><_>0 1 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 4 -1.0</_><_>6 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>2 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 12 1 -1.0</_><_>1 14 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 5 -1.0</_><_>1 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 1 -1.0</_><_>11 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 4 -1.0</_><_>6 1 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 10 -1.0</_><_>11 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 6 -1.0</_><_>9 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 7 -1.0</_><_>2 7 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 5 3 -1.0</_><_>3 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 3 -1.0</_><_>2 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 2 -1.0</_><_>2 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 7 9 -1.0</_><_>0 4 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 6 6 -1.0</_><_>1 0 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 1 2 -1.0</_><_>7 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 6 3 -1.0</_><_>7 11 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>10 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 6 -1.0</_><_>2 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 3 -1.0</_><_>5 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 3 -1.0</_><_>8 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 3 -1.0</_><_>11 2 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 13 -1.0</_><_>2 0 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 1 -1.0</_><_>6 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 6 -1.0</_><_>10 3 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 9 -1.0</_><_>14 10 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 4 11 -1.0</_><_>2 5 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 6 10 -1.0</_><_>3 3 3 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 7 -1.0</_><_>12 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 4 -1.0</_><_>9 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 12 -1.0</_><_>14 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 7 -1.0</_><_>2 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 10 -1.0</_><_>6 6 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 6 -1.0</_><_>4 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 4 -1.0</_><_>10 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>8 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 9 -1.0</_><_>0 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 1 4 2.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 6 -1.0</_><_>2 5 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>6 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 3 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 1 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 4 -1.0</_><_>3 9 2 2 2.0</_><_>5 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 8 6 -1.0</_><_>1 5 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 1 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 3 -1.0</_><_>3 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 9 -1.0</_><_>0 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 3 6 -1.0</_><_>0 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 15 -1.0</_><_>2 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 7 -1.0</_><_>1 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 2 -1.0</_><_>4 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>5 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 2 -1.0</_><_>2 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 1 -1.0</_><_>6 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 3 -1.0</_><_>14 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 3 -1.0</_><_>6 8 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 2 -1.0</_><_>13 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 7 -1.0</_><_>7 8 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 6 -1.0</_><_>7 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 8 6 -1.0</_><_>7 3 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 8 -1.0</_><_>1 6 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 12 -1.0</_><_>7 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 6 4 -1.0</_><_>2 10 3 2 2.0</_><_>5 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>0 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 1 -1.0</_><_>2 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 14 4 2 -1.0</_><_>9 14 2 1 2.0</_><_>11 15 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 12 -1.0</_><_>10 4 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>8 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 1 3 -1.0</_><_>6 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 1 -1.0</_><_>5 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 1 -1.0</_><_>10 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 10 -1.0</_><_>12 0 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 5 -1.0</_><_>11 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 8 -1.0</_><_>7 2 1 4 2.0</_><_>8 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 9 -1.0</_><_>2 9 12 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 1 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 6 -1.0</_><_>12 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 4 -1.0</_><_>15 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>14 1 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 1 3 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 8 5 -1.0</_><_>0 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 5 -1.0</_><_>4 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 8 -1.0</_><_>13 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 3 -1.0</_><_>5 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 2 -1.0</_><_>5 1 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 8 9 -1.0</_><_>5 0 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 2 -1.0</_><_>7 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 1 -1.0</_><_>6 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 2 -1.0</_><_>11 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 7 9 -1.0</_><_>7 3 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 6 -1.0</_><_>0 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 7 -1.0</_><_>0 3 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 2 -1.0</_><_>9 10 3 1 2.0</_><_>12 11 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 2 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 6 -1.0</_><_>7 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 3 6 -1.0</_><_>9 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 4 -1.0</_><_>3 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 10 6 -1.0</_><_>0 6 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 9 -1.0</_><_>14 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 10 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 4 -1.0</_><_>11 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 7 -1.0</_><_>2 3 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 9 -1.0</_><_>13 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 2 -1.0</_><_>5 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 10 -1.0</_><_>13 0 1 5 2.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 10 -1.0</_><_>10 6 3 5 2.0</_><_>13 11 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 2 -1.0</_><_>7 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 1 -1.0</_><_>9 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 12 -1.0</_><_>1 1 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 6 -1.0</_><_>12 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 6 -1.0</_><_>1 6 7 3 2.0</_><_>8 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 2 -1.0</_><_>2 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 7 3 -1.0</_><_>3 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 6 1 -1.0</_><_>3 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 7 3 -1.0</_><_>3 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 6 -1.0</_><_>5 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 8 -1.0</_><_>6 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 3 -1.0</_><_>8 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 7 6 -1.0</_><_>9 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 14 -1.0</_><_>0 0 2 7 2.0</_><_>2 7 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 6 2 -1.0</_><_>5 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 11 -1.0</_><_>4 3 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 12 -1.0</_><_>2 0 6 6 2.0</_><_>8 6 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 4 -1.0</_><_>4 8 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 2 -1.0</_><_>1 10 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 11 6 -1.0</_><_>1 9 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 2 -1.0</_><_>10 5 1 1 2.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 2 -1.0</_><_>10 6 2 1 2.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 6 -1.0</_><_>11 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 3 -1.0</_><_>3 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 6 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 14 2 -1.0</_><_>0 12 7 1 2.0</_><_>7 13 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 5 3 -1.0</_><_>11 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 8 4 -1.0</_><_>7 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 9 3 7 -1.0</_><_>14 9 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 11 -1.0</_><_>4 3 4 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 8 -1.0</_><_>6 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 14 11 -1.0</_><_>0 5 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 11 7 3 -1.0</_><_>9 12 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 4 12 -1.0</_><_>1 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 8 2 -1.0</_><_>1 10 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 9 -1.0</_><_>0 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 3 -1.0</_><_>4 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 3 -1.0</_><_>6 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 3 13 -1.0</_><_>14 3 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 6 -1.0</_><_>14 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 1 3 -1.0</_><_>4 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 2 -1.0</_><_>3 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 8 -1.0</_><_>3 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 11 -1.0</_><_>13 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 13 8 2 -1.0</_><_>5 13 4 1 2.0</_><_>9 14 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 4 6 -1.0</_><_>5 4 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 7 2 -1.0</_><_>2 6 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 2 -1.0</_><_>11 1 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 6 4 -1.0</_><_>10 2 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 6 -1.0</_><_>8 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>6 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 3 -1.0</_><_>6 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 9 -1.0</_><_>1 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 1 -1.0</_><_>9 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 5 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 9 -1.0</_><_>1 3 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 8 7 -1.0</_><_>1 6 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 7 -1.0</_><_>3 5 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 4 -1.0</_><_>0 2 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 6 -1.0</_><_>12 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 1 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 13 -1.0</_><_>0 3 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 2 -1.0</_><_>2 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 6 -1.0</_><_>0 4 8 3 2.0</_><_>8 7 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 8 -1.0</_><_>2 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 1 -1.0</_><_>9 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 7 -1.0</_><_>9 3 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 9 -1.0</_><_>12 8 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 2 -1.0</_><_>0 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 6 -1.0</_><_>9 10 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 7 4 -1.0</_><_>6 10 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 4 3 -1.0</_><_>1 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 5 -1.0</_><_>3 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 2 -1.0</_><_>11 0 1 1 2.0</_><_>12 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 16 3 -1.0</_><_>0 11 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 9 -1.0</_><_>5 7 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 8 -1.0</_><_>3 8 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 7 4 -1.0</_><_>6 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 3 -1.0</_><_>12 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 9 -1.0</_><_>7 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>4 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 6 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 2 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 3 9 -1.0</_><_>4 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 10 -1.0</_><_>13 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 3 -1.0</_><_>10 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 2 4 -1.0</_><_>10 2 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 3 -1.0</_><_>3 10 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 8 -1.0</_><_>6 0 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 9 -1.0</_><_>6 2 3 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 6 10 -1.0</_><_>10 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 4 2.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 9 3 6 -1.0</_><_>12 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 8 8 -1.0</_><_>7 3 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 4 16 -1.0</_><_>3 0 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 11 -1.0</_><_>3 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 2 -1.0</_><_>4 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 3 -1.0</_><_>1 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 6 -1.0</_><_>2 7 5 3 2.0</_><_>7 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 9 -1.0</_><_>2 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 6 -1.0</_><_>5 8 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 12 -1.0</_><_>0 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 9 -1.0</_><_>11 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 12 -1.0</_><_>0 3 2 6 2.0</_><_>2 9 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 15 -1.0</_><_>2 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 3 -1.0</_><_>0 5 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 1 -1.0</_><_>6 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 4 -1.0</_><_>10 1 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 12 -1.0</_><_>0 2 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 15 -1.0</_><_>1 6 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 9 -1.0</_><_>12 6 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 6 -1.0</_><_>2 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 4 -1.0</_><_>5 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 4 -1.0</_><_>9 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 1 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 3 -1.0</_><_>13 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 9 -1.0</_><_>14 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 3 -1.0</_><_>6 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 13 -1.0</_><_>1 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 3 -1.0</_><_>4 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 7 -1.0</_><_>11 6 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 4 -1.0</_><_>4 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 15 -1.0</_><_>0 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 1 6 -1.0</_><_>7 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 2 -1.0</_><_>4 6 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 10 2 -1.0</_><_>6 13 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 8 4 -1.0</_><_>6 12 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 10 -1.0</_><_>0 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 2 -1.0</_><_>5 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 3 6 -1.0</_><_>2 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 3 -1.0</_><_>13 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 1 2 -1.0</_><_>12 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 8 10 -1.0</_><_>7 0 4 5 2.0</_><_>11 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 3 -1.0</_><_>0 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 3 -1.0</_><_>1 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 8 -1.0</_><_>7 5 4 4 2.0</_><_>11 9 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 4 -1.0</_><_>7 7 3 2 2.0</_><_>10 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 2 -1.0</_><_>4 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 6 -1.0</_><_>3 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 6 -1.0</_><_>2 4 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 3 -1.0</_><_>1 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 12 13 -1.0</_><_>3 0 6 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 15 9 1 -1.0</_><_>8 15 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 8 11 -1.0</_><_>5 3 4 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 1 6 -1.0</_><_>13 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 9 -1.0</_><_>12 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 4 -1.0</_><_>11 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 1 8 -1.0</_><_>8 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 7 6 -1.0</_><_>6 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>8 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 3 -1.0</_><_>9 10 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 11 -1.0</_><_>12 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 11 -1.0</_><_>1 2 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 6 -1.0</_><_>6 0 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 8 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 1 3 -1.0</_><_>2 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 12 3 -1.0</_><_>3 3 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 5 2 -1.0</_><_>4 13 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 14 8 -1.0</_><_>0 2 7 4 2.0</_><_>7 6 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 14 -1.0</_><_>14 0 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 6 -1.0</_><_>4 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 7 -1.0</_><_>5 2 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 6 -1.0</_><_>5 3 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 8 -1.0</_><_>3 5 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 6 -1.0</_><_>2 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 3 -1.0</_><_>5 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 6 -1.0</_><_>9 9 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 9 -1.0</_><_>12 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 8 5 3 2.0</_><_>8 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 15 -1.0</_><_>1 6 15 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 4 -1.0</_><_>4 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 2 12 -1.0</_><_>5 0 1 6 2.0</_><_>6 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 11 -1.0</_><_>12 4 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 1 -1.0</_><_>12 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 6 -1.0</_><_>8 4 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 5 2.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 5 4 -1.0</_><_>6 12 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 4 3 -1.0</_><_>9 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 8 -1.0</_><_>14 6 1 4 2.0</_><_>15 10 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 6 -1.0</_><_>0 0 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 12 -1.0</_><_>15 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 12 -1.0</_><_>15 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 2 -1.0</_><_>8 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 1 -1.0</_><_>6 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 3 -1.0</_><_>5 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 6 -1.0</_><_>4 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 2 -1.0</_><_>7 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 7 3 -1.0</_><_>2 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 4 -1.0</_><_>4 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 12 10 -1.0</_><_>1 1 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 13 -1.0</_><_>0 2 8 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 14 -1.0</_><_>1 2 2 7 2.0</_><_>3 9 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 15 3 -1.0</_><_>5 1 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 6 -1.0</_><_>7 9 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 16 12 -1.0</_><_>0 1 8 6 2.0</_><_>8 7 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 9 -1.0</_><_>2 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 1 8 -1.0</_><_>8 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 2 -1.0</_><_>8 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 11 6 -1.0</_><_>3 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 10 -1.0</_><_>11 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 6 -1.0</_><_>1 7 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 9 -1.0</_><_>2 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 10 4 -1.0</_><_>4 4 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 6 -1.0</_><_>9 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 3 -1.0</_><_>5 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 8 7 -1.0</_><_>0 2 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 10 6 -1.0</_><_>1 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 2 -1.0</_><_>3 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 7 6 -1.0</_><_>0 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 9 -1.0</_><_>6 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 3 -1.0</_><_>5 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 2 5 -1.0</_><_>8 10 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 13 -1.0</_><_>14 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 6 -1.0</_><_>8 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 4 -1.0</_><_>5 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 8 -1.0</_><_>0 1 6 4 2.0</_><_>6 5 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 1 -1.0</_><_>12 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 6 -1.0</_><_>14 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 5 -1.0</_><_>4 7 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>10 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 1 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 3 -1.0</_><_>2 5 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 6 3 -1.0</_><_>4 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 6 -1.0</_><_>7 5 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 7 -1.0</_><_>4 9 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 4 -1.0</_><_>0 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 8 8 -1.0</_><_>1 7 4 4 2.0</_><_>5 11 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 2 -1.0</_><_>6 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 3 -1.0</_><_>12 2 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 1 3 -1.0</_><_>13 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 1 6 -1.0</_><_>8 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 2 -1.0</_><_>9 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 6 1 -1.0</_><_>3 11 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 4 6 -1.0</_><_>4 9 2 3 2.0</_><_>6 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>4 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 13 2 -1.0</_><_>1 14 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 4 2 -1.0</_><_>12 7 2 1 2.0</_><_>14 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 15 -1.0</_><_>2 0 7 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 8 -1.0</_><_>3 8 6 4 2.0</_><_>9 12 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 9 12 -1.0</_><_>7 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 5 -1.0</_><_>6 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 9 -1.0</_><_>5 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 2 -1.0</_><_>8 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 3 -1.0</_><_>8 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 2 -1.0</_><_>6 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 6 -1.0</_><_>9 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 15 9 1 -1.0</_><_>9 15 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 8 -1.0</_><_>3 8 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 11 -1.0</_><_>6 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 5 -1.0</_><_>3 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 1 -1.0</_><_>3 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 1 -1.0</_><_>4 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 7 -1.0</_><_>5 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 10 2 -1.0</_><_>1 12 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 2 1 -1.0</_><_>11 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 4 -1.0</_><_>7 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 6 -1.0</_><_>6 6 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 10 12 -1.0</_><_>3 2 5 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 7 -1.0</_><_>9 9 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 2 -1.0</_><_>9 5 3 1 2.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 1 4 -1.0</_><_>9 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 11 4 4 -1.0</_><_>11 11 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 2 2 -1.0</_><_>4 10 1 1 2.0</_><_>5 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 3 3 -1.0</_><_>11 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 6 3 -1.0</_><_>6 4 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 8 -1.0</_><_>7 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>7 7 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 9 -1.0</_><_>4 8 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 6 3 -1.0</_><_>1 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 7 3 -1.0</_><_>3 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 7 -1.0</_><_>6 8 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>4 3 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 4 -1.0</_><_>4 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 10 10 -1.0</_><_>1 4 5 5 2.0</_><_>6 9 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 10 -1.0</_><_>10 3 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 9 3 -1.0</_><_>9 2 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 6 -1.0</_><_>7 3 1 3 2.0</_><_>8 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 8 12 -1.0</_><_>8 4 4 6 2.0</_><_>12 10 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 5 -1.0</_><_>6 2 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 12 -1.0</_><_>6 2 3 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 2 -1.0</_><_>6 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 12 -1.0</_><_>3 3 10 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 3 -1.0</_><_>13 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 1 -1.0</_><_>5 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 6 -1.0</_><_>0 4 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 9 -1.0</_><_>0 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 6 -1.0</_><_>12 6 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 15 -1.0</_><_>1 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 8 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 2 -1.0</_><_>10 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 8 -1.0</_><_>7 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 5 -1.0</_><_>14 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 3 -1.0</_><_>2 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 6 -1.0</_><_>0 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 6 -1.0</_><_>1 8 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 4 -1.0</_><_>2 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 10 12 -1.0</_><_>1 0 10 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 11 3 -1.0</_><_>1 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 11 3 4 -1.0</_><_>9 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 3 -1.0</_><_>12 13 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 8 9 -1.0</_><_>3 4 8 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 3 3 -1.0</_><_>5 3 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 2 -1.0</_><_>3 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 4 -1.0</_><_>15 7 1 2 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
