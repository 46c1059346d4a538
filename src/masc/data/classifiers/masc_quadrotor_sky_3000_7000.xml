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
  <stageNum>22</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.34202978</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 0.00435629813</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 0.115210392</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 -0.0312302373</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 -0.113779522</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 -0.524606347</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 -0.00389578007</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 7 0.0103475656</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.178139523</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 -0.066057466</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 10 0.0801375359</internalNodes>
          <leafValues>1 -1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 11 -0.0287013631</internalNodes>
          <leafValues>-1 1</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.34234858</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 12 -0.50442338</internalNodes>
          <leafValues>0.532051027 -0.692999303</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.157964528</internalNodes>
          <leafValues>0.390482783 -0.577908695</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.00237441622</internalNodes>
          <leafValues>-0.584672332 0.361368209</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00538371503</internalNodes>
          <leafValues>-0.4573735 0.377707481</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00330133736</internalNodes>
          <leafValues>0.303482056 -0.516689897</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0605413765</internalNodes>
          <leafValues>0.498484701 -0.273765594</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0184212327</internalNodes>
          <leafValues>0.259991795 -0.494732887</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.0105917845</internalNodes>
          <leafValues>-0.216237321 0.492979586</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00336906407</internalNodes>
          <leafValues>0.27060914 -0.340514809</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.0181763992</internalNodes>
          <leafValues>0.148315832 -0.614957273</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.86653984</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 -0.558848619</internalNodes>
          <leafValues>0.509408057 -0.552016675</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0422019213</internalNodes>
          <leafValues>0.354047656 -0.516492903</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.00153056241</internalNodes>
          <leafValues>0.337825477 -0.629051328</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.00797640905</internalNodes>
          <leafValues>-0.600889206 0.265161574</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0100816991</internalNodes>
          <leafValues>0.170877472 -0.651571691</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.0247554816</internalNodes>
          <leafValues>0.166757956 -0.649608493</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.0104679931</internalNodes>
          <leafValues>0.323871434 -0.308724493</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.116026275</internalNodes>
          <leafValues>0.4199242 -0.273247659</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.00225504953</internalNodes>
          <leafValues>-0.434644639 0.253416538</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00437053293</internalNodes>
          <leafValues>0.422662646 -0.214608759</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.00404148828</internalNodes>
          <leafValues>-0.137022153 0.584214091</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0223844144</internalNodes>
          <leafValues>0.388067394 -0.195523933</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00596917607</internalNodes>
          <leafValues>-0.184629679 0.487479478</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00793975033</internalNodes>
          <leafValues>0.426045805 -0.173064306</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.0346722379</internalNodes>
          <leafValues>-0.504610419 0.153213099</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.00102488382</internalNodes>
          <leafValues>0.551634967 -0.133517876</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.82213795</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 38 -0.834943593</internalNodes>
          <leafValues>0.385792524 -0.558014929</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.00360149657</internalNodes>
          <leafValues>0.291723788 -0.484258085</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0696719587</internalNodes>
          <leafValues>0.320259631 -0.412246615</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.00999093801</internalNodes>
          <leafValues>0.43666032 -0.304723561</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.000927359099</internalNodes>
          <leafValues>-0.207614154 0.537944078</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.0133157484</internalNodes>
          <leafValues>0.156695709 -0.702087045</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0051435614</internalNodes>
          <leafValues>-0.414171964 0.256682515</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.00925024599</internalNodes>
          <leafValues>-0.437273234 0.210595116</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.0057240827</internalNodes>
          <leafValues>-0.641247094 0.153115734</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0164219514</internalNodes>
          <leafValues>-0.172993794 0.526174664</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0640930086</internalNodes>
          <leafValues>0.328723788 -0.272735119</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0111293271</internalNodes>
          <leafValues>0.228917509 -0.306516886</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.137601897</internalNodes>
          <leafValues>0.627402127 -0.110462554</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.0129768942</internalNodes>
          <leafValues>-0.37359339 0.177247182</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.00793617405</internalNodes>
          <leafValues>0.125149697 -0.500511467</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0193777308</internalNodes>
          <leafValues>-0.495097071 0.103707187</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.0224660374</internalNodes>
          <leafValues>0.0784159303 -0.718512177</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0217600521</internalNodes>
          <leafValues>-0.115793027 0.48456949</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0258041322</internalNodes>
          <leafValues>0.156486407 -0.415754348</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.0153808296</internalNodes>
          <leafValues>-0.505734086 0.101527907</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.0780231506</internalNodes>
          <leafValues>0.126841873 -0.394818127</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.00148029393</internalNodes>
          <leafValues>-0.191309899 0.262234688</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.000640100334</internalNodes>
          <leafValues>0.500809014 -0.0941669196</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.00368992821</internalNodes>
          <leafValues>-0.379937619 0.124448627</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.6162343</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 62 -0.355056584</internalNodes>
          <leafValues>0.339150488 -0.465431541</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.00214336114</internalNodes>
          <leafValues>-0.5370121 0.282771975</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.10833855</internalNodes>
          <leafValues>0.349647701 -0.354502887</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.0925529972</internalNodes>
          <leafValues>0.20455426 -0.706121206</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.0344754197</internalNodes>
          <leafValues>0.13744539 -0.613798916</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.188191891</internalNodes>
          <leafValues>0.174124017 -0.463797897</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.00112145906</internalNodes>
          <leafValues>0.149327755 -0.493157029</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.0705623329</internalNodes>
          <leafValues>0.116340078 -0.624418736</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.017488569</internalNodes>
          <leafValues>-0.171662822 0.455464274</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0572319627</internalNodes>
          <leafValues>0.175902396 -0.49340263</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.0134893041</internalNodes>
          <leafValues>0.376226753 -0.194031954</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00928671844</internalNodes>
          <leafValues>0.19707869 -0.366720885</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00718015386</internalNodes>
          <leafValues>-0.213219509 0.303078592</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.0354960151</internalNodes>
          <leafValues>-0.0866998285 0.589305162</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0173112378</internalNodes>
          <leafValues>0.158843011 -0.338809669</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.0020429045</internalNodes>
          <leafValues>0.339377761 -0.182512671</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.0039486615</internalNodes>
          <leafValues>-0.174691871 0.309788138</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.0192431547</internalNodes>
          <leafValues>0.109084032 -0.402267456</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.00188502762</internalNodes>
          <leafValues>-0.146457911 0.30495438</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.0012399907</internalNodes>
          <leafValues>-0.108881712 0.392588049</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00948750228</internalNodes>
          <leafValues>0.122021958 -0.406132668</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.27872476</internalNodes>
          <leafValues>0.321262747 -0.140091509</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.00117088808</internalNodes>
          <leafValues>-0.147907838 0.314888537</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.0743858144</internalNodes>
          <leafValues>-0.641514778 0.0816480368</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.00851987116</internalNodes>
          <leafValues>0.0626737624 -0.600062668</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0100236237</internalNodes>
          <leafValues>-0.82893455 0.0414067321</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.00150254124</internalNodes>
          <leafValues>-0.185986355 0.211554781</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.139004618</internalNodes>
          <leafValues>0.0781440586 -0.495709002</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.0530569181</internalNodes>
          <leafValues>-0.589343667 0.0619848967</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.158091605</internalNodes>
          <leafValues>-0.787275672 0.0398041047</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.00135664688</internalNodes>
          <leafValues>-0.190717444 0.206188709</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.222185388</internalNodes>
          <leafValues>0.575951397 -0.0716868341</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.71295667</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 94 0.00215559313</internalNodes>
          <leafValues>-0.542309999 0.206761599</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -1.01609623</internalNodes>
          <leafValues>0.333181918 -0.361637145</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.0145597011</internalNodes>
          <leafValues>0.257708937 -0.382689536</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.0438210592</internalNodes>
          <leafValues>-0.195122346 0.453891218</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0269795731</internalNodes>
          <leafValues>0.181300282 -0.462025762</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.113134086</internalNodes>
          <leafValues>0.299276799 -0.318161905</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0013758844</internalNodes>
          <leafValues>0.184345976 -0.48096624</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.037440069</internalNodes>
          <leafValues>-0.133993179 0.546096861</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00560815725</internalNodes>
          <leafValues>-0.288113475 0.207690671</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.00161970803</internalNodes>
          <leafValues>-0.14925614 0.416818917</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0468526147</internalNodes>
          <leafValues>0.212744921 -0.280751288</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.157985538</internalNodes>
          <leafValues>-0.530463874 0.108942494</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.165440515</internalNodes>
          <leafValues>-0.673050284 0.0461391434</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.0247554313</internalNodes>
          <leafValues>-0.471894145 0.0717798248</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.0202479549</internalNodes>
          <leafValues>0.157883331 -0.264359057</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.00322319055</internalNodes>
          <leafValues>-0.114376448 0.294928879</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.012052875</internalNodes>
          <leafValues>0.193227738 -0.197605729</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.129458651</internalNodes>
          <leafValues>0.111562043 -0.363440305</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.0289293975</internalNodes>
          <leafValues>0.15635626 -0.254194289</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.0207981411</internalNodes>
          <leafValues>0.244266018 -0.165979296</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0128838941</internalNodes>
          <leafValues>0.121849261 -0.349533409</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.0391746461</internalNodes>
          <leafValues>0.655355394 -0.0616945475</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.00264202687</internalNodes>
          <leafValues>-0.363682061 0.110795066</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.0118736848</internalNodes>
          <leafValues>0.0823707432 -0.440756202</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.1953668</internalNodes>
          <leafValues>-0.390051544 0.0752990544</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.0171355717</internalNodes>
          <leafValues>0.0598584339 -0.494203657</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.00253648381</internalNodes>
          <leafValues>-0.174604878 0.173338279</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00434001489</internalNodes>
          <leafValues>-0.106589869 0.285238534</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.142668396</internalNodes>
          <leafValues>0.0449235402 -0.697945714</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0978904068</internalNodes>
          <leafValues>0.0454902165 -0.566194117</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0253507048</internalNodes>
          <leafValues>0.203458965 -0.153450951</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.26681447</internalNodes>
          <leafValues>-0.515275896 0.0649196953</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0192799345</internalNodes>
          <leafValues>0.0346758999 -0.662816703</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.0052549094</internalNodes>
          <leafValues>0.190967351 -0.148049757</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.000755151967</internalNodes>
          <leafValues>-0.0721794441 0.384883463</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00362331979</internalNodes>
          <leafValues>0.218784094 -0.126467183</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.0182295851</internalNodes>
          <leafValues>0.076605089 -0.387066513</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0624188781</internalNodes>
          <leafValues>-0.719196916 0.0370220579</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.0198863111</internalNodes>
          <leafValues>0.0530811809 -0.489306837</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00256524538</internalNodes>
          <leafValues>-0.150360733 0.173082992</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.77959859</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 134 -0.489317238</internalNodes>
          <leafValues>0.200086281 -0.503214836</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0280505624</internalNodes>
          <leafValues>-0.509081721 0.171535149</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.00111105107</internalNodes>
          <leafValues>0.162680522 -0.512462676</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.00147628807</internalNodes>
          <leafValues>-0.468530774 0.154250607</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0189897623</internalNodes>
          <leafValues>0.159866214 -0.456514388</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.0286047515</internalNodes>
          <leafValues>0.142730817 -0.440402985</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.0100685172</internalNodes>
          <leafValues>0.11798957 -0.449632078</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.18725507</internalNodes>
          <leafValues>0.319940627 -0.194977269</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0211859606</internalNodes>
          <leafValues>0.175863296 -0.304032385</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.179260716</internalNodes>
          <leafValues>0.236276835 -0.252479017</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.078416571</internalNodes>
          <leafValues>0.146463677 -0.311666965</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.0897131115</internalNodes>
          <leafValues>0.492983997 -0.0869283751</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.0951667354</internalNodes>
          <leafValues>0.115234166 -0.429392844</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.00580646005</internalNodes>
          <leafValues>-0.19554083 0.192857236</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.201307207</internalNodes>
          <leafValues>0.396336228 -0.103197269</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.00147046056</internalNodes>
          <leafValues>-0.0945624933 0.375652462</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.015722964</internalNodes>
          <leafValues>0.0684147328 -0.590950787</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.00897809863</internalNodes>
          <leafValues>0.0886112079 -0.349792451</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0914520696</internalNodes>
          <leafValues>-0.436865628 0.0756452903</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.01953559</internalNodes>
          <leafValues>0.0549502894 -0.50777185</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.012315983</internalNodes>
          <leafValues>-0.0743211806 0.512418211</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0322218314</internalNodes>
          <leafValues>0.314037532 -0.11317452</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.00522084907</internalNodes>
          <leafValues>0.251204818 -0.114946425</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.00107441505</internalNodes>
          <leafValues>0.224313974 -0.122989371</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00269271201</internalNodes>
          <leafValues>0.107249252 -0.288945735</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00819785148</internalNodes>
          <leafValues>-0.173662588 0.168310463</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.39907968</internalNodes>
          <leafValues>-0.575027108 0.0514633097</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0501857437</internalNodes>
          <leafValues>0.0427282006 -0.623660505</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.0255433246</internalNodes>
          <leafValues>0.319565803 -0.0923916325</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.0140184471</internalNodes>
          <leafValues>-0.0749425367 0.359382421</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.00300311763</internalNodes>
          <leafValues>0.326112747 -0.0990393683</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0270363539</internalNodes>
          <leafValues>-0.63021791 0.0440342948</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.00325679011</internalNodes>
          <leafValues>-0.238271028 0.114279635</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.00781530328</internalNodes>
          <leafValues>-0.340863198 0.0819433704</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.0166626796</internalNodes>
          <leafValues>0.0613618232 -0.453176856</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.00425260887</internalNodes>
          <leafValues>-0.207696438 0.131108776</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0151908481</internalNodes>
          <leafValues>-0.211895242 0.134358987</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.0150877517</internalNodes>
          <leafValues>0.45584923 -0.0612036623</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00359880459</internalNodes>
          <leafValues>-0.227181539 0.116823338</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00396954967</internalNodes>
          <leafValues>0.295636386 -0.0851706639</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0411554165</internalNodes>
          <leafValues>0.424697042 -0.0595446043</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.00181682548</internalNodes>
          <leafValues>-0.200211316 0.117923878</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.197125822</internalNodes>
          <leafValues>-0.386844218 0.0713346675</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.352188766</internalNodes>
          <leafValues>-0.454862356 0.0551486649</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.0285794903</internalNodes>
          <leafValues>0.0547788665 -0.398207426</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.120309174</internalNodes>
          <leafValues>0.0490425155 -0.48858878</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.038268093</internalNodes>
          <leafValues>0.0248063691 -0.801657319</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.00309408596</internalNodes>
          <leafValues>-0.125440195 0.183192775</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.52607262</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 182 -0.594929636</internalNodes>
          <leafValues>0.232285991 -0.394587994</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0219215229</internalNodes>
          <leafValues>-0.404446095 0.235533163</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.0128601408</internalNodes>
          <leafValues>-0.471295148 0.156293556</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.00867029466</internalNodes>
          <leafValues>0.238792583 -0.257585794</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.00103060273</internalNodes>
          <leafValues>0.105313241 -0.533308625</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.021066945</internalNodes>
          <leafValues>0.137948051 -0.365409166</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.0434063151</internalNodes>
          <leafValues>0.167917043 -0.266776025</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.0194467343</internalNodes>
          <leafValues>0.146212488 -0.323085874</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.00339573855</internalNodes>
          <leafValues>-0.181384563 0.232666031</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.104406148</internalNodes>
          <leafValues>0.0944638401 -0.44323498</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0247121342</internalNodes>
          <leafValues>-0.369508177 0.0992951021</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.00177425914</internalNodes>
          <leafValues>-0.334410608 0.0998457149</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.00281226472</internalNodes>
          <leafValues>-0.159164488 0.250730574</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.0140391113</internalNodes>
          <leafValues>0.386755198 -0.124052182</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0159310214</internalNodes>
          <leafValues>0.197624505 -0.18017441</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.012145021</internalNodes>
          <leafValues>-0.163003668 0.256668836</leafValues></_>
        <_>
          <internalNodes>0 -1 198 0.00199663686</internalNodes>
          <leafValues>-0.131672665 0.332514346</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.0028594269</internalNodes>
          <leafValues>0.206816733 -0.154746816</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.002354756</internalNodes>
          <leafValues>-0.0712876245 0.420457393</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.013666681</internalNodes>
          <leafValues>0.0650584921 -0.498044461</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.00474882778</internalNodes>
          <leafValues>-0.142910942 0.224174604</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.00180999143</internalNodes>
          <leafValues>-0.22640726 0.127034023</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0317264721</internalNodes>
          <leafValues>-0.454014212 0.0611769818</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.0243473314</internalNodes>
          <leafValues>0.0632225871 -0.43864271</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.0650558397</internalNodes>
          <leafValues>-0.552761257 0.0474154018</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00243752496</internalNodes>
          <leafValues>-0.0943902805 0.296856672</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.200074703</internalNodes>
          <leafValues>0.652749002 -0.0381074585</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.0115106767</internalNodes>
          <leafValues>-0.146190077 0.21711278</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.154327601</internalNodes>
          <leafValues>-0.521056831 0.0492349863</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.0550931022</internalNodes>
          <leafValues>0.229360268 -0.110840507</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.0107526481</internalNodes>
          <leafValues>0.157730147 -0.151329234</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.106608689</internalNodes>
          <leafValues>0.0931567177 -0.308176368</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.0021608097</internalNodes>
          <leafValues>-0.0751830861 0.43123278</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.00226873322</internalNodes>
          <leafValues>-0.255308449 0.117055617</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.00648301141</internalNodes>
          <leafValues>-0.0779519975 0.337566614</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0307074748</internalNodes>
          <leafValues>-0.420327425 0.0657463595</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.463761151</internalNodes>
          <leafValues>-0.612645566 0.0386592597</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.00970541686</internalNodes>
          <leafValues>0.107110396 -0.20425427</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.0436087102</internalNodes>
          <leafValues>0.308411121 -0.0771844015</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.00923050195</internalNodes>
          <leafValues>0.0375176109 -0.612966657</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0726956949</internalNodes>
          <leafValues>0.332892478 -0.0792851672</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.188637614</internalNodes>
          <leafValues>-0.0546550788 0.426274389</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.0251741633</internalNodes>
          <leafValues>-0.737099648 0.0332856998</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.0133635271</internalNodes>
          <leafValues>0.0442322269 -0.424653322</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.121051505</internalNodes>
          <leafValues>0.0665018633 -0.358129054</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.000629550952</internalNodes>
          <leafValues>0.0960784182 -0.208266899</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.00926025491</internalNodes>
          <leafValues>0.0322968028 -0.589482844</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.0223901756</internalNodes>
          <leafValues>0.0663925335 -0.304297596</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.00455075549</internalNodes>
          <leafValues>-0.178710654 0.119171821</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00977653358</internalNodes>
          <leafValues>0.0662641898 -0.295137614</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.00188793475</internalNodes>
          <leafValues>-0.133751452 0.157010823</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.0501899831</internalNodes>
          <leafValues>0.0498488247 -0.389865696</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00126687088</internalNodes>
          <leafValues>0.199523464 -0.0932896882</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0983549953</internalNodes>
          <leafValues>0.0447874069 -0.427156299</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.117979869</internalNodes>
          <leafValues>0.0308725871 -0.575664818</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.00689772516</internalNodes>
          <leafValues>-0.473767132 0.0405593291</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.0762959719</internalNodes>
          <leafValues>0.0383912846 -0.506378114</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.121472687</internalNodes>
          <leafValues>-0.467197835 0.0457357988</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.162505776</internalNodes>
          <leafValues>-0.0509788357 0.433217704</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.0331998169</internalNodes>
          <leafValues>0.0608758405 -0.327393681</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0137421023</internalNodes>
          <leafValues>0.287608057 -0.0793686733</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.00361687178</internalNodes>
          <leafValues>-0.15668413 0.130854458</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.0306108408</internalNodes>
          <leafValues>-0.0397031829 0.537103534</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.00360783562</internalNodes>
          <leafValues>0.10482607 -0.214882374</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>68</maxWeakCount>
      <stageThreshold>-1.43037593</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 246 -0.831239581</internalNodes>
          <leafValues>0.197973266 -0.494875431</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.00112461252</internalNodes>
          <leafValues>-0.536764264 0.109763533</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.150763124</internalNodes>
          <leafValues>0.1591205 -0.441366017</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.00452799769</internalNodes>
          <leafValues>0.194754317 -0.311433017</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.0116553064</internalNodes>
          <leafValues>0.262034595 -0.226390108</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0381866433</internalNodes>
          <leafValues>0.263249785 -0.194094822</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.0132077336</internalNodes>
          <leafValues>0.14862664 -0.359584779</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00234779716</internalNodes>
          <leafValues>0.243523449 -0.200539127</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.0206584185</internalNodes>
          <leafValues>-0.482032746 0.0834003389</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -9.53683193e-05</internalNodes>
          <leafValues>0.289914191 -0.156084552</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.0793196261</internalNodes>
          <leafValues>0.0807683691 -0.501846254</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.012309067</internalNodes>
          <leafValues>-0.223979235 0.171910524</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0068979729</internalNodes>
          <leafValues>0.12903443 -0.289904237</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.00104988215</internalNodes>
          <leafValues>0.162227049 -0.226081342</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.0118176825</internalNodes>
          <leafValues>0.0672617927 -0.565823555</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0357596762</internalNodes>
          <leafValues>-0.664450228 0.0471018665</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00162163004</internalNodes>
          <leafValues>0.379064709 -0.0979740173</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.00115491613</internalNodes>
          <leafValues>-0.110400595 0.328469753</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.00155910663</internalNodes>
          <leafValues>0.065350391 -0.473935783</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.101271234</internalNodes>
          <leafValues>-0.59813261 0.0488999151</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.0379745886</internalNodes>
          <leafValues>-0.106935576 0.299549639</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00504298741</internalNodes>
          <leafValues>-0.147244856 0.260239303</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.0146564711</internalNodes>
          <leafValues>-0.698936641 0.0606753826</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.0139579559</internalNodes>
          <leafValues>0.084490791 -0.339523524</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.000424620812</internalNodes>
          <leafValues>-0.100536339 0.349114478</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.00699860789</internalNodes>
          <leafValues>-0.121780552 0.223587498</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.00859534927</internalNodes>
          <leafValues>-0.413800001 0.078249082</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.0057651205</internalNodes>
          <leafValues>0.186321601 -0.156959161</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.00104101421</internalNodes>
          <leafValues>0.428702325 -0.0698726103</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.037816897</internalNodes>
          <leafValues>0.0556207187 -0.481907308</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.0842886344</internalNodes>
          <leafValues>-0.0756388009 0.345525473</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0906195119</internalNodes>
          <leafValues>-0.0390562229 0.587237835</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0256527737</internalNodes>
          <leafValues>0.17184338 -0.158550382</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.00490715355</internalNodes>
          <leafValues>-0.124587305 0.250125289</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0043006381</internalNodes>
          <leafValues>0.139197171 -0.214141801</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.0470432527</internalNodes>
          <leafValues>-0.356264621 0.0799176395</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.0137633337</internalNodes>
          <leafValues>-0.414119869 0.062174622</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.000661183556</internalNodes>
          <leafValues>0.169970304 -0.131355256</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.0628760457</internalNodes>
          <leafValues>-0.317284733 0.0712894648</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.00372743118</internalNodes>
          <leafValues>0.302189499 -0.0791260526</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.000558895641</internalNodes>
          <leafValues>0.0761229023 -0.325717688</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0113558024</internalNodes>
          <leafValues>0.344564945 -0.0724962577</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.00478040986</internalNodes>
          <leafValues>0.313870728 -0.0686085746</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.0581025779</internalNodes>
          <leafValues>0.185154796 -0.12886332</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00178731629</internalNodes>
          <leafValues>-0.0577911697 0.36188063</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.00352860522</internalNodes>
          <leafValues>0.180529684 -0.138923034</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.281552225</internalNodes>
          <leafValues>-0.482844234 0.0554827489</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.126812235</internalNodes>
          <leafValues>-0.207736 0.104016006</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.118467271</internalNodes>
          <leafValues>0.105898537 -0.261068642</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.00100326829</internalNodes>
          <leafValues>0.0673823655 -0.322550654</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.187809289</internalNodes>
          <leafValues>0.18156153 -0.127640605</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0362785012</internalNodes>
          <leafValues>0.246566117 -0.0919694602</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.178918108</internalNodes>
          <leafValues>-0.0501000062 0.426976323</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.0290981904</internalNodes>
          <leafValues>0.0442202501 -0.518283308</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.12614052</internalNodes>
          <leafValues>0.0465386957 -0.466662556</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.0266965553</internalNodes>
          <leafValues>-0.0774097294 0.273491472</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00585050508</internalNodes>
          <leafValues>0.265091062 -0.0881362036</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.000815377338</internalNodes>
          <leafValues>-0.253248394 0.0952451527</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.00821360294</internalNodes>
          <leafValues>0.0591284186 -0.340798914</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.0163748916</internalNodes>
          <leafValues>0.0373179018 -0.529456258</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.0434600413</internalNodes>
          <leafValues>0.0435732268 -0.449234575</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.00595546141</internalNodes>
          <leafValues>-0.0973472372 0.228901461</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00440906361</internalNodes>
          <leafValues>0.293151379 -0.0781391189</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0128097069</internalNodes>
          <leafValues>0.044233337 -0.497995675</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0217364859</internalNodes>
          <leafValues>0.0357605666 -0.561111331</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.01889842</internalNodes>
          <leafValues>-0.0593098626 0.372896016</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.279533237</internalNodes>
          <leafValues>-0.487639666 0.0468461514</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.000746971928</internalNodes>
          <leafValues>-0.0984070674 0.243761197</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 20 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.43300307</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 314 -0.0748661757</internalNodes>
          <leafValues>0.17472668 -0.464580864</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.181469709</internalNodes>
          <leafValues>0.174597576 -0.498149008</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.0331919976</internalNodes>
          <leafValues>0.159230202 -0.468531847</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.0191491581</internalNodes>
          <leafValues>-0.192959398 0.259564936</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.0034124658</internalNodes>
          <leafValues>-0.296680242 0.159712777</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.00661067013</internalNodes>
          <leafValues>-0.197164953 0.215800211</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.0249203257</internalNodes>
          <leafValues>-0.11684864 0.374297619</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.00544993021</internalNodes>
          <leafValues>0.173801288 -0.254991144</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.02803245</internalNodes>
          <leafValues>-0.156190306 0.29224351</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00360847916</internalNodes>
          <leafValues>-0.142237693 0.286494792</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.0194286071</internalNodes>
          <leafValues>-0.285510778 0.13725087</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0008325362</internalNodes>
          <leafValues>0.116477862 -0.29522714</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0119446199</internalNodes>
          <leafValues>0.0804492086 -0.511472523</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0902336985</internalNodes>
          <leafValues>-0.455377012 0.0661309063</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.00880999677</internalNodes>
          <leafValues>0.124410413 -0.287270218</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.0107868947</internalNodes>
          <leafValues>-0.514272451 0.059816841</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.00120437855</internalNodes>
          <leafValues>-0.205193982 0.155643031</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.0754915178</internalNodes>
          <leafValues>0.0519840382 -0.548514247</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.0206522644</internalNodes>
          <leafValues>-0.518099129 0.0511787646</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0019475189</internalNodes>
          <leafValues>0.0916492492 -0.318830997</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.132398754</internalNodes>
          <leafValues>0.0872635245 -0.370062768</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0194145255</internalNodes>
          <leafValues>-0.591177404 0.0457568429</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.0618363395</internalNodes>
          <leafValues>0.0661732256 -0.398372859</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0427465066</internalNodes>
          <leafValues>-0.578491092 0.0453864671</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.0732658654</internalNodes>
          <leafValues>0.0926662087 -0.310985893</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.00336798839</internalNodes>
          <leafValues>-0.0904754028 0.334601402</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.00365985231</internalNodes>
          <leafValues>0.0419652984 -0.693659425</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.158664376</internalNodes>
          <leafValues>-0.448316097 0.0589222424</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0204878896</internalNodes>
          <leafValues>0.202228487 -0.154129937</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.00580130285</internalNodes>
          <leafValues>-0.282225639 0.115887374</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.0477476679</internalNodes>
          <leafValues>-0.0850903466 0.374384344</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.15627858</internalNodes>
          <leafValues>-0.0579030402 0.506317437</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.0150425108</internalNodes>
          <leafValues>-0.557488918 0.048123043</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00592982583</internalNodes>
          <leafValues>0.420587331 -0.0642352328</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.0186443012</internalNodes>
          <leafValues>0.108673334 -0.226385489</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.187495917</internalNodes>
          <leafValues>-0.453169554 0.0532862991</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.00193122972</internalNodes>
          <leafValues>0.470492035 -0.057274498</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.11637105</internalNodes>
          <leafValues>0.543568552 -0.040210098</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.134661645</internalNodes>
          <leafValues>-0.0218779668 0.83213371</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.09635555</internalNodes>
          <leafValues>-0.573263466 0.0484421812</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.0830399916</internalNodes>
          <leafValues>0.0424885005 -0.558439732</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.00581311248</internalNodes>
          <leafValues>0.0294140708 -0.604795933</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.265193492</internalNodes>
          <leafValues>-0.351558179 0.0555862784</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.140320212</internalNodes>
          <leafValues>0.0591627993 -0.389566571</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00919964537</internalNodes>
          <leafValues>0.147652149 -0.157472923</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.0846492574</internalNodes>
          <leafValues>0.447395384 -0.0587501042</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.000775218825</internalNodes>
          <leafValues>-0.274014056 0.0823181495</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.074788183</internalNodes>
          <leafValues>0.292212129 -0.0844305009</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.00204808731</internalNodes>
          <leafValues>0.128814757 -0.196743324</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.159878105</internalNodes>
          <leafValues>-0.0401692651 0.594981551</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.0362061486</internalNodes>
          <leafValues>0.206726983 -0.113238998</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.0533421561</internalNodes>
          <leafValues>-0.08033932 0.28695634</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0287810788</internalNodes>
          <leafValues>-0.830676913 0.0305121802</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00344362808</internalNodes>
          <leafValues>-0.241400123 0.0858223066</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.0381195545</internalNodes>
          <leafValues>-0.4570553 0.0454962924</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.0020890797</internalNodes>
          <leafValues>-0.0730156451 0.299840897</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0178840533</internalNodes>
          <leafValues>-0.0692391396 0.301924497</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.0932471752</internalNodes>
          <leafValues>-0.0483821742 0.49266699</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.00681070797</internalNodes>
          <leafValues>-0.153548345 0.142762274</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.222863257</internalNodes>
          <leafValues>0.200057641 -0.112870552</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.0629482642</internalNodes>
          <leafValues>0.0957318172 -0.240243584</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.0456879288</internalNodes>
          <leafValues>-0.539321423 0.0433341712</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.000869274023</internalNodes>
          <leafValues>-0.096569486 0.220553026</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.333307505</internalNodes>
          <leafValues>-0.693412781 0.0297815055</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0222219862</internalNodes>
          <leafValues>-0.382379234 0.0467159413</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.00568109192</internalNodes>
          <leafValues>-0.0605659522 0.354718</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.0183787309</internalNodes>
          <leafValues>0.0365876444 -0.594499946</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0870337412</internalNodes>
          <leafValues>-0.586220384 0.0323853455</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.00184461591</internalNodes>
          <leafValues>0.0393725261 -0.47194314</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.066584602</internalNodes>
          <leafValues>0.0455337241 -0.433425993</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0138065387</internalNodes>
          <leafValues>0.225700736 -0.0869243518</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.0991101116</internalNodes>
          <leafValues>-0.592197239 0.0341766067</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.0323824957</internalNodes>
          <leafValues>0.0638562068 -0.32531628</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.00482709799</internalNodes>
          <leafValues>-0.0806416795 0.265093088</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.00340541988</internalNodes>
          <leafValues>-0.213836357 0.100484118</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0222380459</internalNodes>
          <leafValues>-0.0719187111 0.281268209</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -9.60589095e-05</internalNodes>
          <leafValues>0.155782595 -0.131471366</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.0303918794</internalNodes>
          <leafValues>-0.310946256 0.067346558</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.0289971232</internalNodes>
          <leafValues>-0.0388623402 0.527770877</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.0213097185</internalNodes>
          <leafValues>-0.166317508 0.127658889</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 21 -->
    <_>
      <maxWeakCount>77</maxWeakCount>
      <stageThreshold>-1.33707881</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 394 -0.783427238</internalNodes>
          <leafValues>0.28654781 -0.31958288</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -1.341712</internalNodes>
          <leafValues>0.410887808 -0.160973296</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.00220682821</internalNodes>
          <leafValues>-0.352059454 0.158255443</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.00541580189</internalNodes>
          <leafValues>0.180237859 -0.30807817</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.00474090129</internalNodes>
          <leafValues>-0.534983099 0.0861141905</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.00476082321</internalNodes>
          <leafValues>0.153352648 -0.297840983</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.053442955</internalNodes>
          <leafValues>-0.0901813954 0.442486763</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.0011989323</internalNodes>
          <leafValues>-0.208838731 0.191094041</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.0595615357</internalNodes>
          <leafValues>0.34443295 -0.118051976</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.00366061088</internalNodes>
          <leafValues>-0.171004981 0.237423837</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.108020984</internalNodes>
          <leafValues>0.0845190287 -0.485099941</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.283634484</internalNodes>
          <leafValues>0.253749162 -0.159358084</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.00375204207</internalNodes>
          <leafValues>0.194012091 -0.265705049</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.135925412</internalNodes>
          <leafValues>0.0627609566 -0.553117096</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.0152098769</internalNodes>
          <leafValues>0.0617298521 -0.505738735</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.0235248506</internalNodes>
          <leafValues>-0.0959865078 0.376754016</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.0150200464</internalNodes>
          <leafValues>-0.130555511 0.334712803</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.00265089958</internalNodes>
          <leafValues>-0.334784985 0.139851436</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00434496952</internalNodes>
          <leafValues>-0.112491243 0.344949782</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.0884566009</internalNodes>
          <leafValues>0.707419634 -0.0411350578</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.019731557</internalNodes>
          <leafValues>0.157306924 -0.220217943</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0847743154</internalNodes>
          <leafValues>-0.0604539961 0.465584725</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.00240574125</internalNodes>
          <leafValues>-0.0904082432 0.307271153</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.00658855122</internalNodes>
          <leafValues>0.357852697 -0.0731062442</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.0149969282</internalNodes>
          <leafValues>-0.113778971 0.233276501</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0130843781</internalNodes>
          <leafValues>-0.255929083 0.117504939</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00294458773</internalNodes>
          <leafValues>0.149702415 -0.185776606</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0236191675</internalNodes>
          <leafValues>0.432064146 -0.0649518222</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.00121033483</internalNodes>
          <leafValues>0.211612716 -0.133502379</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.00769238267</internalNodes>
          <leafValues>0.0536176935 -0.553124011</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.0489298329</internalNodes>
          <leafValues>-0.0362056307 0.852400243</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.00636849925</internalNodes>
          <leafValues>0.0707911849 -0.398548275</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.0576258004</internalNodes>
          <leafValues>-0.045239564 0.562272727</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.0228172969</internalNodes>
          <leafValues>-0.187332347 0.145679384</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00167903595</internalNodes>
          <leafValues>0.0847044364 -0.276914507</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.0238506123</internalNodes>
          <leafValues>0.0545269549 -0.417822033</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.0708672032</internalNodes>
          <leafValues>-0.212544411 0.137065932</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00181666715</internalNodes>
          <leafValues>0.0608919822 -0.383102834</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.00467499439</internalNodes>
          <leafValues>0.12910606 -0.187056094</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.093028605</internalNodes>
          <leafValues>-0.737962544 0.0323682167</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.0403851271</internalNodes>
          <leafValues>-0.0928930864 0.294135273</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.115725338</internalNodes>
          <leafValues>-0.0792945549 0.387036949</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0131684989</internalNodes>
          <leafValues>0.313023627 -0.0796329454</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.0309250206</internalNodes>
          <leafValues>-0.0573924817 0.428639501</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.00376466452</internalNodes>
          <leafValues>0.0451559648 -0.552567422</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.0359605998</internalNodes>
          <leafValues>-0.056047637 0.485229045</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.00429730024</internalNodes>
          <leafValues>0.0523321591 -0.431641132</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.0290923174</internalNodes>
          <leafValues>0.452986568 -0.055882141</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0115527865</internalNodes>
          <leafValues>0.0830816478 -0.268680423</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.0522549972</internalNodes>
          <leafValues>-0.609060168 0.0339120403</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.000724725192</internalNodes>
          <leafValues>0.39925459 -0.0585017428</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.00161426549</internalNodes>
          <leafValues>-0.407442629 0.0617687926</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.00135192485</internalNodes>
          <leafValues>-0.192540646 0.11760024</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.0259529389</internalNodes>
          <leafValues>-0.0610683896 0.387227058</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.0181143228</internalNodes>
          <leafValues>0.186131582 -0.14169614</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.00725977588</internalNodes>
          <leafValues>0.555668592 -0.0393621176</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.00850664079</internalNodes>
          <leafValues>-0.0698258281 0.341161668</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.0263839066</internalNodes>
          <leafValues>0.0707546845 -0.353755146</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.120309494</internalNodes>
          <leafValues>0.0271723699 -0.764885485</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.0243492648</internalNodes>
          <leafValues>0.0200832784 -0.905631185</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.308555424</internalNodes>
          <leafValues>-0.437385827 0.0496736616</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.018441882</internalNodes>
          <leafValues>0.36954242 -0.0679452196</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.0100952154</internalNodes>
          <leafValues>0.0409638993 -0.576332152</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.0183988437</internalNodes>
          <leafValues>0.0951471999 -0.230756685</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.0024412577</internalNodes>
          <leafValues>-0.25979346 0.109186448</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.0283020921</internalNodes>
          <leafValues>0.86115551 -0.0275537279</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.0293368474</internalNodes>
          <leafValues>-0.807745993 0.033120539</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.00361834513</internalNodes>
          <leafValues>-0.474135488 0.0392912105</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.170243531</internalNodes>
          <leafValues>-0.425801456 0.0553946346</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.0157262646</internalNodes>
          <leafValues>0.0520294011 -0.459771514</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.087905243</internalNodes>
          <leafValues>-0.875478923 0.0230414607</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.0133537855</internalNodes>
          <leafValues>0.682569623 -0.0406205915</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.00129920524</internalNodes>
          <leafValues>-0.263924867 0.0894563422</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.00326891011</internalNodes>
          <leafValues>0.250705212 -0.0892892927</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.0109121222</internalNodes>
          <leafValues>-0.0992614776 0.237644508</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.0126970438</internalNodes>
          <leafValues>-0.121259518 0.210091084</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.112244576</internalNodes>
          <leafValues>0.637743652 -0.0378239304</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 6 -1.0</_><_>6 3 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 10 -1.0</_><_>0 5 15 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 8 12 -1.0</_><_>6 6 8 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>5 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 8 3 -1.0</_><_>7 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 3 -1.0</_><_>0 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 14 -1.0</_><_>4 1 3 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 8 2 8 -1.0</_><_>14 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 14 -1.0</_><_>13 2 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 12 -1.0</_><_>2 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 3 -1.0</_><_>4 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>12 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>8 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 10 -1.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 2 -1.0</_><_>7 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 4 -1.0</_><_>7 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 13 12 -1.0</_><_>1 6 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 3 -1.0</_><_>8 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 15 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 9 -1.0</_><_>0 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 9 -1.0</_><_>13 4 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 2 -1.0</_><_>8 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 5 6 -1.0</_><_>5 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 2 -1.0</_><_>12 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 10 -1.0</_><_>0 6 6 5 2.0</_><_>6 11 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 2 -1.0</_><_>2 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 6 -1.0</_><_>8 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 4 -1.0</_><_>2 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 5 -1.0</_><_>4 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 9 -1.0</_><_>5 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 8 -1.0</_><_>12 1 2 4 2.0</_><_>14 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 5 3 -1.0</_><_>8 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 1 9 -1.0</_><_>2 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 3 -1.0</_><_>6 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 9 -1.0</_><_>5 4 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 9 -1.0</_><_>12 3 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 10 -1.0</_><_>0 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 6 -1.0</_><_>2 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 15 -1.0</_><_>2 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 8 -1.0</_><_>3 7 3 4 2.0</_><_>6 11 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 6 -1.0</_><_>6 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 4 -1.0</_><_>11 9 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 2 2 -1.0</_><_>8 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 7 6 -1.0</_><_>1 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 9 -1.0</_><_>7 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 7 -1.0</_><_>0 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 15 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 6 -1.0</_><_>6 6 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 11 -1.0</_><_>14 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 5 -1.0</_><_>3 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 2 -1.0</_><_>7 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 2 -1.0</_><_>6 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 2 -1.0</_><_>12 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 8 -1.0</_><_>0 2 2 4 2.0</_><_>2 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 6 -1.0</_><_>2 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 6 -1.0</_><_>10 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>13 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 5 4 -1.0</_><_>7 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 4 -1.0</_><_>4 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 6 -1.0</_><_>11 8 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 8 -1.0</_><_>12 5 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 14 2 -1.0</_><_>1 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 3 -1.0</_><_>6 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 14 9 2 -1.0</_><_>6 14 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 7 -1.0</_><_>11 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 12 -1.0</_><_>2 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 3 -1.0</_><_>5 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 12 -1.0</_><_>6 7 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 8 -1.0</_><_>12 6 2 4 2.0</_><_>14 10 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 4 -1.0</_><_>7 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>0 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 8 3 -1.0</_><_>7 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 11 -1.0</_><_>1 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 4 -1.0</_><_>11 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 5 -1.0</_><_>3 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 6 -1.0</_><_>1 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 5 2 -1.0</_><_>3 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>9 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 11 6 -1.0</_><_>2 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>7 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 14 -1.0</_><_>12 2 2 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 3 3 -1.0</_><_>5 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 6 -1.0</_><_>8 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 6 -1.0</_><_>4 7 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 9 -1.0</_><_>4 4 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 12 -1.0</_><_>0 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 3 1 3 2.0</_><_>15 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 6 -1.0</_><_>13 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 13 6 -1.0</_><_>2 2 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 6 -1.0</_><_>1 8 7 3 2.0</_><_>8 11 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 9 -1.0</_><_>14 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 12 -1.0</_><_>0 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 9 -1.0</_><_>15 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 2 2 -1.0</_><_>12 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 5 -1.0</_><_>3 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 8 -1.0</_><_>12 2 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 9 9 -1.0</_><_>2 3 9 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 8 4 -1.0</_><_>6 6 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 3 -1.0</_><_>5 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 10 15 -1.0</_><_>0 6 10 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 2 -1.0</_><_>2 7 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 10 -1.0</_><_>14 6 1 5 2.0</_><_>15 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 4 -1.0</_><_>8 7 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 2 12 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 7 -1.0</_><_>2 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>5 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 11 -1.0</_><_>12 2 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 12 -1.0</_><_>0 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 6 -1.0</_><_>5 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 8 6 -1.0</_><_>6 6 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 5 2.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 4 -1.0</_><_>1 7 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 4 -1.0</_><_>6 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 11 6 -1.0</_><_>4 7 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 9 -1.0</_><_>2 6 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 11 2 -1.0</_><_>0 2 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 0 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 5 -1.0</_><_>5 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 9 -1.0</_><_>6 1 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 1 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 2 6 -1.0</_><_>10 2 1 3 2.0</_><_>11 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 6 -1.0</_><_>4 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 8 6 -1.0</_><_>3 7 4 3 2.0</_><_>7 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 4 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 11 -1.0</_><_>0 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 2 -1.0</_><_>4 6 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 2 2.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 9 -1.0</_><_>12 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 3 -1.0</_><_>10 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 9 6 -1.0</_><_>5 0 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 6 -1.0</_><_>9 12 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 9 -1.0</_><_>8 4 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 6 -1.0</_><_>4 7 5 3 2.0</_><_>9 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 8 4 -1.0</_><_>0 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 6 3 -1.0</_><_>2 12 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 3 -1.0</_><_>2 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 14 12 -1.0</_><_>1 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 3 -1.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 6 -1.0</_><_>9 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 12 -1.0</_><_>1 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 3 7 -1.0</_><_>4 5 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 10 -1.0</_><_>2 5 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 12 -1.0</_><_>0 1 7 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 11 -1.0</_><_>0 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 9 -1.0</_><_>2 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 6 -1.0</_><_>10 9 1 3 2.0</_><_>11 12 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 3 -1.0</_><_>10 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 6 -1.0</_><_>0 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 3 -1.0</_><_>7 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 9 -1.0</_><_>2 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 4 -1.0</_><_>10 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 8 -1.0</_><_>3 7 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 3 -1.0</_><_>5 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 2 -1.0</_><_>1 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 8 10 -1.0</_><_>1 0 4 5 2.0</_><_>5 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 9 6 -1.0</_><_>7 2 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>8 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 6 -1.0</_><_>3 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 10 4 -1.0</_><_>2 11 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 10 -1.0</_><_>1 6 1 5 2.0</_><_>2 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 1 6 -1.0</_><_>3 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 12 -1.0</_><_>15 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 11 -1.0</_><_>5 5 5 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 3 -1.0</_><_>10 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 4 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 7 3 -1.0</_><_>5 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 6 16 -1.0</_><_>6 0 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 6 3 -1.0</_><_>9 13 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 10 4 -1.0</_><_>1 9 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 9 6 -1.0</_><_>3 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 9 -1.0</_><_>8 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 2 -1.0</_><_>0 1 6 1 2.0</_><_>6 2 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 10 -1.0</_><_>5 5 4 5 2.0</_><_>9 10 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 11 -1.0</_><_>0 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 9 -1.0</_><_>11 0 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 10 -1.0</_><_>1 1 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 7 2 -1.0</_><_>9 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 10 -1.0</_><_>0 3 6 5 2.0</_><_>6 8 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 10 -1.0</_><_>3 6 3 5 2.0</_><_>6 11 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 6 6 -1.0</_><_>6 2 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 8 4 -1.0</_><_>6 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 11 8 -1.0</_><_>5 7 11 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 4 -1.0</_><_>2 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 2 4 -1.0</_><_>1 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 3 -1.0</_><_>5 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 8 -1.0</_><_>0 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 6 -1.0</_><_>9 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 10 -1.0</_><_>12 6 2 5 2.0</_><_>14 11 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 5 -1.0</_><_>3 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 1 -1.0</_><_>3 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 1 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 10 -1.0</_><_>4 4 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>11 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 6 -1.0</_><_>13 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 14 -1.0</_><_>2 2 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 1 -1.0</_><_>11 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 3 -1.0</_><_>7 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 6 6 -1.0</_><_>10 11 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 6 -1.0</_><_>14 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 3 2 -1.0</_><_>8 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 10 -1.0</_><_>4 6 5 5 2.0</_><_>9 11 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 8 -1.0</_><_>7 4 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>3 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 11 3 -1.0</_><_>1 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 6 -1.0</_><_>0 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 1 9 -1.0</_><_>1 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 12 -1.0</_><_>0 0 7 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 2 -1.0</_><_>9 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 8 -1.0</_><_>1 5 6 4 2.0</_><_>7 9 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 1 -1.0</_><_>5 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 10 -1.0</_><_>0 0 1 5 2.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 7 -1.0</_><_>2 5 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 4 2 -1.0</_><_>4 9 2 1 2.0</_><_>6 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 2 -1.0</_><_>7 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 2 -1.0</_><_>10 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 9 -1.0</_><_>0 10 15 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 6 -1.0</_><_>1 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 11 -1.0</_><_>14 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 3 -1.0</_><_>5 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 13 3 -1.0</_><_>0 9 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 11 6 -1.0</_><_>1 4 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 5 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 10 -1.0</_><_>2 1 6 5 2.0</_><_>8 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 9 2 -1.0</_><_>9 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 4 -1.0</_><_>0 9 3 2 2.0</_><_>3 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 3 5 -1.0</_><_>5 3 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 8 2 2 -1.0</_><_>14 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 8 -1.0</_><_>7 7 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 9 -1.0</_><_>2 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 4 -1.0</_><_>5 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 1 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 15 -1.0</_><_>12 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 12 -1.0</_><_>2 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 3 -1.0</_><_>10 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 5 2.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 4 -1.0</_><_>8 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 6 -1.0</_><_>13 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 6 16 -1.0</_><_>4 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 3 -1.0</_><_>2 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 11 -1.0</_><_>0 5 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 1 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 8 -1.0</_><_>10 2 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 13 2 -1.0</_><_>2 13 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 6 1 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 12 -1.0</_><_>7 2 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 13 6 -1.0</_><_>1 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 8 -1.0</_><_>2 4 5 4 2.0</_><_>7 8 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 8 -1.0</_><_>0 2 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 2 6 -1.0</_><_>3 3 1 3 2.0</_><_>4 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 4 -1.0</_><_>7 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 6 -1.0</_><_>4 7 6 3 2.0</_><_>10 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 4 3 -1.0</_><_>5 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 5 6 -1.0</_><_>2 11 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 11 6 -1.0</_><_>2 7 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 6 -1.0</_><_>6 5 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 6 -1.0</_><_>0 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 2 -1.0</_><_>7 3 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 9 -1.0</_><_>12 2 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 6 -1.0</_><_>5 4 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 4 2 -1.0</_><_>3 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 11 -1.0</_><_>3 2 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 4 -1.0</_><_>6 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 3 3 -1.0</_><_>2 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 5 -1.0</_><_>5 4 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>5 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 6 -1.0</_><_>2 5 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 4 -1.0</_><_>6 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 12 -1.0</_><_>14 3 1 6 2.0</_><_>15 9 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 4 10 -1.0</_><_>6 3 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 8 3 -1.0</_><_>5 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 3 -1.0</_><_>10 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 6 -1.0</_><_>0 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 6 6 -1.0</_><_>7 12 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 14 2 -1.0</_><_>2 10 7 1 2.0</_><_>9 11 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 10 -1.0</_><_>2 1 1 5 2.0</_><_>3 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 6 -1.0</_><_>7 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 9 3 -1.0</_><_>4 5 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 7 -1.0</_><_>1 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 6 -1.0</_><_>8 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 4 6 -1.0</_><_>5 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 4 6 -1.0</_><_>5 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 9 1 -1.0</_><_>9 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 5 -1.0</_><_>5 4 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 8 7 -1.0</_><_>1 3 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 2 -1.0</_><_>7 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 4 6 -1.0</_><_>7 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 3 -1.0</_><_>7 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 2 3 -1.0</_><_>7 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 6 -1.0</_><_>6 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 1 -1.0</_><_>6 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 4 -1.0</_><_>3 9 5 2 2.0</_><_>8 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 2 -1.0</_><_>9 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 1 6 -1.0</_><_>13 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 6 -1.0</_><_>11 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 1 2 -1.0</_><_>3 14 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 15 -1.0</_><_>0 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 8 8 -1.0</_><_>7 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 9 2 -1.0</_><_>6 6 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 15 -1.0</_><_>0 6 15 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 15 -1.0</_><_>6 5 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 1 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 8 2 -1.0</_><_>0 13 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 9 -1.0</_><_>13 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 13 -1.0</_><_>10 0 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 5 -1.0</_><_>4 7 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 6 -1.0</_><_>12 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 2 -1.0</_><_>5 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 8 4 -1.0</_><_>2 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 10 -1.0</_><_>14 6 1 5 2.0</_><_>15 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 5 -1.0</_><_>6 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 6 -1.0</_><_>11 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 6 -1.0</_><_>12 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 5 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 1 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 7 3 -1.0</_><_>5 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 1 12 -1.0</_><_>2 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 3 -1.0</_><_>10 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 1 -1.0</_><_>6 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 8 6 -1.0</_><_>3 0 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 12 -1.0</_><_>12 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 8 -1.0</_><_>4 8 2 4 2.0</_><_>6 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 0 1 6 2.0</_><_>1 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 1 -1.0</_><_>3 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 8 2 -1.0</_><_>0 4 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 6 -1.0</_><_>15 12 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 4 4 -1.0</_><_>10 7 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 10 -1.0</_><_>7 6 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 11 -1.0</_><_>3 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 10 -1.0</_><_>0 1 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 6 -1.0</_><_>1 0 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 4 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 4 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 3 3 -1.0</_><_>1 11 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 8 -1.0</_><_>14 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 5 4 -1.0</_><_>11 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 4 -1.0</_><_>6 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 7 6 -1.0</_><_>7 4 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 3 -1.0</_><_>12 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 9 3 -1.0</_><_>3 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 12 7 -1.0</_><_>5 3 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 2 -1.0</_><_>7 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 8 6 -1.0</_><_>5 2 4 3 2.0</_><_>9 5 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 0 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 10 -1.0</_><_>0 1 2 5 2.0</_><_>2 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 2 -1.0</_><_>4 5 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 1 9 -1.0</_><_>6 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 8 -1.0</_><_>13 0 1 4 2.0</_><_>14 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 6 -1.0</_><_>12 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 2 -1.0</_><_>7 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 10 6 -1.0</_><_>0 2 5 3 2.0</_><_>5 5 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 5 -1.0</_><_>7 6 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 6 -1.0</_><_>4 2 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 9 2 -1.0</_><_>2 10 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 8 -1.0</_><_>6 1 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 2 -1.0</_><_>7 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 6 -1.0</_><_>0 2 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 4 -1.0</_><_>6 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 5 6 -1.0</_><_>8 12 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 3 -1.0</_><_>12 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 4 2 -1.0</_><_>1 10 2 1 2.0</_><_>3 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 5 -1.0</_><_>8 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 9 -1.0</_><_>3 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 8 -1.0</_><_>3 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 2 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 8 2 2 -1.0</_><_>14 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 3 -1.0</_><_>1 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 6 -1.0</_><_>8 7 3 6 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
