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
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.64227974</stageThreshold>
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
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-2.10719085</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 -0.579930484</internalNodes>
          <leafValues>0.956795156 -0.777100503</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0810132995</internalNodes>
          <leafValues>0.857011914 -0.318009347</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00482969219</internalNodes>
          <leafValues>0.580255687 -0.251160502</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.00891358219</internalNodes>
          <leafValues>-0.362886488 0.388939261</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.00467297994</internalNodes>
          <leafValues>0.478782743 -0.223883599</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.00716380402</internalNodes>
          <leafValues>-0.174150124 0.609480321</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.98815191</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 -0.501088917</internalNodes>
          <leafValues>0.936270416 -0.777321756</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.107161164</internalNodes>
          <leafValues>0.858884573 -0.352859557</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0756948292</internalNodes>
          <leafValues>-0.403303355 0.507796347</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00365614449</internalNodes>
          <leafValues>0.578855097 -0.268844366</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.00880311616</internalNodes>
          <leafValues>-0.1321785 0.679450452</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.0146819158</internalNodes>
          <leafValues>-0.126837164 0.682087481</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0137294875</internalNodes>
          <leafValues>0.517425716 -0.183342814</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.345202953</internalNodes>
          <leafValues>0.343034714 -0.24064976</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.0116422996</internalNodes>
          <leafValues>-0.153160408 0.477662593</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.118340388</internalNodes>
          <leafValues>-0.558364332 0.119239844</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00212201802</internalNodes>
          <leafValues>0.295536071 -0.183556214</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.0638979673</internalNodes>
          <leafValues>-0.612995386 0.0838393196</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.80289519</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.304498494</internalNodes>
          <leafValues>0.930356979 -0.76227361</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0580737516</internalNodes>
          <leafValues>0.823352277 -0.363301784</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.00744392723</internalNodes>
          <leafValues>-0.285844356 0.524980962</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.00223923475</internalNodes>
          <leafValues>0.446807325 -0.249589548</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.00566161238</internalNodes>
          <leafValues>0.592224956 -0.138905957</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0158365145</internalNodes>
          <leafValues>0.600508451 -0.142836362</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.0127395857</internalNodes>
          <leafValues>0.494842798 -0.152964681</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.00406224094</internalNodes>
          <leafValues>-0.170646071 0.49247247</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00448865443</internalNodes>
          <leafValues>-0.33199051 0.308431536</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00746219186</internalNodes>
          <leafValues>0.486564964 -0.136002228</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.000935921038</internalNodes>
          <leafValues>-0.122616373 0.469447434</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0015337267</internalNodes>
          <leafValues>0.431339681 -0.124085121</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.160306424</internalNodes>
          <leafValues>0.079462789 -0.571369648</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00200689188</internalNodes>
          <leafValues>-0.0918335989 0.496639848</leafValues></_>
        <_>
          <internalNodes>0 -1 35 0.0144503443</internalNodes>
          <leafValues>-0.186640397 0.273531586</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.0739985406</internalNodes>
          <leafValues>-0.73471415 0.059095908</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.00153368595</internalNodes>
          <leafValues>-0.145413518 0.293732584</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.004883972</internalNodes>
          <leafValues>-0.147138536 0.282953143</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.8749218</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 39 -0.331960678</internalNodes>
          <leafValues>0.899157941 -0.735224485</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.344264388</internalNodes>
          <leafValues>0.784253478 -0.346343607</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.00508925598</internalNodes>
          <leafValues>-0.278186768 0.451461941</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.00398723036</internalNodes>
          <leafValues>-0.30451417 0.313056201</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.0288516972</internalNodes>
          <leafValues>0.487597883 -0.155539379</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00367688201</internalNodes>
          <leafValues>0.57302916 -0.138869911</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.0204887222</internalNodes>
          <leafValues>0.519856513 -0.131440967</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.00147533475</internalNodes>
          <leafValues>-0.141191512 0.407541782</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.00448058452</internalNodes>
          <leafValues>0.358783156 -0.148159146</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0041471594</internalNodes>
          <leafValues>0.488329291 -0.123639412</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.00178997742</internalNodes>
          <leafValues>-0.118121773 0.365535736</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.190527022</internalNodes>
          <leafValues>-0.0729756206 0.554094434</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.025687743</internalNodes>
          <leafValues>0.422494918 -0.095324263</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.0441143028</internalNodes>
          <leafValues>-0.664098322 0.0581922531</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00407340378</internalNodes>
          <leafValues>0.402242392 -0.123225167</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00564644439</internalNodes>
          <leafValues>-0.532506943 0.0759876147</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0124274129</internalNodes>
          <leafValues>-0.11273104 0.337277949</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0648084581</internalNodes>
          <leafValues>-0.665066898 0.0553162992</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.00333012035</internalNodes>
          <leafValues>0.328839183 -0.104086734</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.1758174</internalNodes>
          <leafValues>-0.107219689 0.312912315</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.000473534863</internalNodes>
          <leafValues>-0.128691778 0.210313186</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.0100198071</internalNodes>
          <leafValues>0.356123179 -0.0750528499</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.0231155418</internalNodes>
          <leafValues>0.0781004205 -0.36218372</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0115007432</internalNodes>
          <leafValues>0.0475748666 -0.530682087</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.0134196747</internalNodes>
          <leafValues>0.457329363 -0.068751961</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.00365230441</internalNodes>
          <leafValues>0.225797042 -0.14520444</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.0284908675</internalNodes>
          <leafValues>0.0596597455 -0.476131022</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.155006349</internalNodes>
          <leafValues>-0.421924472 0.0667535737</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.74563766</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 67 -0.45796904</internalNodes>
          <leafValues>0.909755051 -0.667191923</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.222734824</internalNodes>
          <leafValues>0.78227818 -0.319882482</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.0101805069</internalNodes>
          <leafValues>0.399984241 -0.289691627</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00791068189</internalNodes>
          <leafValues>0.346982151 -0.25529021</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.000999568263</internalNodes>
          <leafValues>-0.274688214 0.227525264</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.00921712443</internalNodes>
          <leafValues>0.488332927 -0.119476609</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.0113089122</internalNodes>
          <leafValues>-0.120842338 0.50138092</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00065491331</internalNodes>
          <leafValues>-0.356094062 0.188086316</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.0115021691</internalNodes>
          <leafValues>0.458189517 -0.114874572</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.00658820476</internalNodes>
          <leafValues>-0.115086012 0.412910461</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.0112755494</internalNodes>
          <leafValues>-0.397390097 0.0944648758</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0112157241</internalNodes>
          <leafValues>0.365022808 -0.122082099</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.00249023922</internalNodes>
          <leafValues>-0.156542331 0.265565336</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.0733678341</internalNodes>
          <leafValues>-0.450991392 0.0870235637</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.00157209102</internalNodes>
          <leafValues>-0.0961327776 0.368502557</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.00155861606</internalNodes>
          <leafValues>-0.10734234 0.293772906</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.144475996</internalNodes>
          <leafValues>0.0884573236 -0.436063945</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.45796904</internalNodes>
          <leafValues>-0.387499273 0.0953461155</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -1.24194837</internalNodes>
          <leafValues>0.623215556 -0.0577293336</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0110497531</internalNodes>
          <leafValues>0.358001798 -0.0850943774</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00355275813</internalNodes>
          <leafValues>-0.160384893 0.280350536</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.0491177514</internalNodes>
          <leafValues>-0.500712574 0.0614284649</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.0542021468</internalNodes>
          <leafValues>0.0357550569 -0.712643743</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.0158419162</internalNodes>
          <leafValues>0.408543617 -0.0731145665</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.264592469</internalNodes>
          <leafValues>-0.75552702 0.0379785299</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.00436110329</internalNodes>
          <leafValues>-0.0883007795 0.333912462</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.0440934971</internalNodes>
          <leafValues>0.0568304174 -0.515313566</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.0106790382</internalNodes>
          <leafValues>0.310340703 -0.0919060558</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.137815207</internalNodes>
          <leafValues>-0.845668435 0.0334036127</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.134005174</internalNodes>
          <leafValues>-0.0460515022 0.681411624</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.00556239486</internalNodes>
          <leafValues>-0.391414404 0.0678543523</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0228436664</internalNodes>
          <leafValues>0.280194968 -0.101120263</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.80790734</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 99 -0.387854993</internalNodes>
          <leafValues>0.864809155 -0.746591032</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.0229576714</internalNodes>
          <leafValues>-0.472336024 0.595608115</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.058113534</internalNodes>
          <leafValues>0.800038099 -0.218031541</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.749232054</internalNodes>
          <leafValues>0.855572343 -0.0473053567</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.0162353646</internalNodes>
          <leafValues>-0.0930015445 0.657726705</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0144908978</internalNodes>
          <leafValues>0.384363592 -0.154414088</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.00364978658</internalNodes>
          <leafValues>-0.140061945 0.427111655</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.00812611543</internalNodes>
          <leafValues>-0.163186818 0.381083071</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.165891677</internalNodes>
          <leafValues>0.0972348154 -0.564919174</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00724559883</internalNodes>
          <leafValues>-0.207275346 0.256422251</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.000226317556</internalNodes>
          <leafValues>0.269465119 -0.177500501</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.00654055178</internalNodes>
          <leafValues>-0.124249525 0.460152686</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.207030594</internalNodes>
          <leafValues>-0.759660721 0.0668680519</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.0153161734</internalNodes>
          <leafValues>0.223545045 -0.196203277</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0546838492</internalNodes>
          <leafValues>0.0568923838 -0.601091862</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00920418464</internalNodes>
          <leafValues>-0.110694468 0.334571093</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.254671752</internalNodes>
          <leafValues>-0.876559258 0.04540243</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.000184405857</internalNodes>
          <leafValues>0.206590578 -0.177998438</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0168636926</internalNodes>
          <leafValues>-0.663161695 0.0512948968</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.051085379</internalNodes>
          <leafValues>0.0677694529 -0.496791482</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00336363586</internalNodes>
          <leafValues>0.0777088329 -0.431042194</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0116914269</internalNodes>
          <leafValues>-0.0491064414 0.718012154</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.0224915389</internalNodes>
          <leafValues>-0.966977417 0.0406899489</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.164654762</internalNodes>
          <leafValues>0.754821181 -0.052962739</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.387854993</internalNodes>
          <leafValues>-0.328829885 0.108534336</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0017496394</internalNodes>
          <leafValues>0.238650098 -0.172829166</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.80330133</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 125 -0.680265188</internalNodes>
          <leafValues>0.722858071 -0.665231287</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.00567170978</internalNodes>
          <leafValues>0.449912876 -0.469214767</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.00201974297</internalNodes>
          <leafValues>0.319724143 -0.386625886</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0170371216</internalNodes>
          <leafValues>0.608702064 -0.123557389</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.00767617673</internalNodes>
          <leafValues>-0.130838379 0.509061694</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.22137332</internalNodes>
          <leafValues>0.606465101 -0.0965226889</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.00372573826</internalNodes>
          <leafValues>0.2089535 -0.22164093</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.0246761702</internalNodes>
          <leafValues>-0.0898171961 0.56310761</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.0209479611</internalNodes>
          <leafValues>0.357134253 -0.125677779</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.151975065</internalNodes>
          <leafValues>-0.71807754 0.068259649</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0158426128</internalNodes>
          <leafValues>-0.170235738 0.281039774</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.00650207372</internalNodes>
          <leafValues>-0.110755526 0.398843199</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.0202492997</internalNodes>
          <leafValues>-0.545365095 0.0649230555</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.00592753012</internalNodes>
          <leafValues>-0.0755954832 0.413930297</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.152227312</internalNodes>
          <leafValues>-0.498701334 0.0642037168</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.339258075</internalNodes>
          <leafValues>-0.431045175 0.063749291</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.143347293</internalNodes>
          <leafValues>-0.716763258 0.0374063402</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.0410161577</internalNodes>
          <leafValues>0.0383688509 -0.628179908</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00727166189</internalNodes>
          <leafValues>0.452280611 -0.0647197738</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0225768294</internalNodes>
          <leafValues>0.0716839656 -0.380371422</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00198477437</internalNodes>
          <leafValues>0.243826777 -0.117185093</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.101510055</internalNodes>
          <leafValues>0.0712897331 -0.37758866</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.108676687</internalNodes>
          <leafValues>0.0906802043 -0.298409432</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00432527252</internalNodes>
          <leafValues>0.117002502 -0.22812821</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.000568434596</internalNodes>
          <leafValues>-0.127458617 0.19366768</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.0449860841</internalNodes>
          <leafValues>-0.0353732184 0.769908667</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0116624255</internalNodes>
          <leafValues>-0.0836037695 0.273384333</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0500147454</internalNodes>
          <leafValues>0.359191298 -0.064142786</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.00326686306</internalNodes>
          <leafValues>-0.658517838 0.041268453</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0422908664</internalNodes>
          <leafValues>-0.303854227 0.0775159001</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.0013433462</internalNodes>
          <leafValues>-0.159835368 0.155267224</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0306083858</internalNodes>
          <leafValues>-0.56747973 0.0430787504</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.110646024</internalNodes>
          <leafValues>0.0596819893 -0.419304401</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.250861764</internalNodes>
          <leafValues>-0.702032804 0.0305375345</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.0614860356</internalNodes>
          <leafValues>0.0784330443 -0.279214501</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.00518285483</internalNodes>
          <leafValues>-0.0696059167 0.378085017</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.117414251</internalNodes>
          <leafValues>0.032467939 -0.716272175</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.0889099389</internalNodes>
          <leafValues>0.0348387808 -0.534175277</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.00747568347</internalNodes>
          <leafValues>-0.0862780884 0.267047137</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00324638933</internalNodes>
          <leafValues>-0.144933894 0.155898646</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.00741691981</internalNodes>
          <leafValues>-0.0912251025 0.263395995</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00946475752</internalNodes>
          <leafValues>-0.628598809 0.0368345566</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.0196068492</internalNodes>
          <leafValues>-0.043325197 0.546405315</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.00564879831</internalNodes>
          <leafValues>0.0796068907 -0.331045479</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.00493208924</internalNodes>
          <leafValues>0.271473616 -0.0773719549</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0445269011</internalNodes>
          <leafValues>0.698087633 -0.0300598498</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.0051015038</internalNodes>
          <leafValues>-0.0609648786 0.356235892</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.0186055508</internalNodes>
          <leafValues>0.211244985 -0.0966423824</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.0162927546</internalNodes>
          <leafValues>0.058426898 -0.394018471</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.112412535</internalNodes>
          <leafValues>0.0452063829 -0.455490321</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.69970095</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 175 -0.484614134</internalNodes>
          <leafValues>0.758945525 -0.634118557</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.0309434794</internalNodes>
          <leafValues>0.441242397 -0.390341818</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.0118718231</internalNodes>
          <leafValues>0.265654653 -0.330662072</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0284549631</internalNodes>
          <leafValues>0.514985859 -0.14589265</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.0146664735</internalNodes>
          <leafValues>-0.175424084 0.282356799</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.0252934434</internalNodes>
          <leafValues>-0.0851698369 0.502266407</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.00893318467</internalNodes>
          <leafValues>-0.477795422 0.0969162732</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.0906935483</internalNodes>
          <leafValues>0.0610171035 -0.523716629</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.00151035725</internalNodes>
          <leafValues>0.335352302 -0.109075829</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0211830102</internalNodes>
          <leafValues>0.573760748 -0.0565057434</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.00425123842</internalNodes>
          <leafValues>0.154347956 -0.235837877</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.40236485</internalNodes>
          <leafValues>-0.826186717 0.0386753753</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0183962472</internalNodes>
          <leafValues>0.140547246 -0.211944833</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00532928482</internalNodes>
          <leafValues>-0.113228902 0.280132145</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.343985558</internalNodes>
          <leafValues>-0.332970142 0.0948074758</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.0101938592</internalNodes>
          <leafValues>0.559188068 -0.0589797087</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.00763228629</internalNodes>
          <leafValues>-0.110278614 0.245240793</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.278843224</internalNodes>
          <leafValues>-0.813876927 0.0305243321</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.00228118803</internalNodes>
          <leafValues>-0.156750634 0.163643911</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00195317576</internalNodes>
          <leafValues>0.288449138 -0.105949394</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.00189349067</internalNodes>
          <leafValues>-0.49773252 0.0510352291</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0261766277</internalNodes>
          <leafValues>0.136454016 -0.194844738</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0142269339</internalNodes>
          <leafValues>0.430399239 -0.0658108741</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.0201707408</internalNodes>
          <leafValues>0.295729876 -0.0842545703</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.230288893</internalNodes>
          <leafValues>0.0576106906 -0.573964894</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.0045364527</internalNodes>
          <leafValues>0.0419821478 -0.560396373</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.000956236385</internalNodes>
          <leafValues>-0.515479863 0.0454893932</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.0978478342</internalNodes>
          <leafValues>0.0482249074 -0.494843721</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.0124473274</internalNodes>
          <leafValues>-0.102222376 0.243541747</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0145192929</internalNodes>
          <leafValues>-0.390204608 0.0697507039</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.0164968427</internalNodes>
          <leafValues>-0.0533647574 0.494875401</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.00040022211</internalNodes>
          <leafValues>-0.156036347 0.149501473</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0030829655</internalNodes>
          <leafValues>0.132900566 -0.152384564</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.146706015</internalNodes>
          <leafValues>0.0711067542 -0.36607486</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0248617269</internalNodes>
          <leafValues>-0.225826547 0.0928962007</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00204392616</internalNodes>
          <leafValues>0.190699726 -0.128001034</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.00683196168</internalNodes>
          <leafValues>-0.335608214 0.0614451431</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.0208333954</internalNodes>
          <leafValues>-0.346118659 0.0567870401</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.00289057847</internalNodes>
          <leafValues>0.194230586 -0.113153487</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.107029177</internalNodes>
          <leafValues>0.0780560747 -0.305533826</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.0492434502</internalNodes>
          <leafValues>-0.468010396 0.0409081541</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.00172844436</internalNodes>
          <leafValues>-0.109102473 0.186980337</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.00323607679</internalNodes>
          <leafValues>-0.450439751 0.0448793322</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.0162674468</internalNodes>
          <leafValues>0.194125414 -0.100584418</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.484614134</internalNodes>
          <leafValues>-0.243530765 0.0906135514</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.6777637</internalNodes>
          <leafValues>0.526180804 -0.0473441742</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.00205582147</internalNodes>
          <leafValues>0.198091209 -0.0924305767</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0428489856</internalNodes>
          <leafValues>-0.260760486 0.0796390772</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.167770743</internalNodes>
          <leafValues>-0.54620105 0.033864975</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0306908153</internalNodes>
          <leafValues>0.0405894741 -0.416133493</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.0480489731</internalNodes>
          <leafValues>-0.549745619 0.0321183838</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.156839833</internalNodes>
          <leafValues>0.770723522 -0.0275420323</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.146447182</internalNodes>
          <leafValues>-0.0372201502 0.433919132</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.0156479627</internalNodes>
          <leafValues>0.168734252 -0.121563137</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.0764043778</internalNodes>
          <leafValues>0.0653759912 -0.355497569</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.175386101</internalNodes>
          <leafValues>0.0259014219 -0.710775614</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.127215147</internalNodes>
          <leafValues>-0.0262212921 0.808737695</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0748258382</internalNodes>
          <leafValues>0.0544617139 -0.352285296</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.00428681867</internalNodes>
          <leafValues>0.174037531 -0.113167182</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.0122935213</internalNodes>
          <leafValues>-0.0465277843 0.419959038</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0220452007</internalNodes>
          <leafValues>0.0628832504 -0.351176083</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.00304864394</internalNodes>
          <leafValues>-0.7754035 0.0205550119</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.111070752</internalNodes>
          <leafValues>-0.715519428 0.0197081584</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-1.56313407</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 238 -0.361466289</internalNodes>
          <leafValues>0.686666667 -0.561818182</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.0600939542</internalNodes>
          <leafValues>0.564623654 -0.30959931</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.00724241044</internalNodes>
          <leafValues>0.324885249 -0.299478054</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.00348707056</internalNodes>
          <leafValues>-0.268708557 0.238277197</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.186463177</internalNodes>
          <leafValues>0.257601261 -0.166957512</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.0131102931</internalNodes>
          <leafValues>-0.0967242867 0.422870189</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00242768787</internalNodes>
          <leafValues>-0.362134725 0.121661484</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.0158612095</internalNodes>
          <leafValues>-0.101417325 0.369474232</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0137499813</internalNodes>
          <leafValues>-0.468121469 0.0704718754</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.00219339714</internalNodes>
          <leafValues>0.203091502 -0.160657525</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00444178563</internalNodes>
          <leafValues>-0.102653898 0.288398355</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0108675314</internalNodes>
          <leafValues>0.0677133054 -0.474944055</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.0865567848</internalNodes>
          <leafValues>-0.305873275 0.0914709568</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0629042238</internalNodes>
          <leafValues>0.473124743 -0.0649552569</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.000206530764</internalNodes>
          <leafValues>0.164708316 -0.151391134</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.0013759071</internalNodes>
          <leafValues>0.18272385 -0.132660493</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.00181939802</internalNodes>
          <leafValues>-0.0699107945 0.378144413</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00191220292</internalNodes>
          <leafValues>-0.260320693 0.100970566</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.194735974</internalNodes>
          <leafValues>-0.686199903 0.0393739194</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.0530927405</internalNodes>
          <leafValues>0.0340640582 -0.592431009</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.00813827198</internalNodes>
          <leafValues>-0.114366673 0.249744117</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.0322356969</internalNodes>
          <leafValues>-0.605009973 0.0390921012</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00134872051</internalNodes>
          <leafValues>-0.113418773 0.207711831</leafValues></_>
        <_>
          <internalNodes>0 -1 261 0.00163516053</internalNodes>
          <leafValues>0.052558735 -0.476997495</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00919521786</internalNodes>
          <leafValues>0.451253593 -0.0542412177</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.0140952673</internalNodes>
          <leafValues>0.246088549 -0.0838746876</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.00518301968</internalNodes>
          <leafValues>-0.104110636 0.207239434</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00135718682</internalNodes>
          <leafValues>-0.116214484 0.188427985</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.117439568</internalNodes>
          <leafValues>0.0376759842 -0.524251699</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.0368472077</internalNodes>
          <leafValues>-0.679570973 0.0275344849</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.333010077</internalNodes>
          <leafValues>-0.584521949 0.0298912823</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -1.31275964</internalNodes>
          <leafValues>0.401348293 -0.0568504706</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.361466289</internalNodes>
          <leafValues>-0.275483191 0.102508418</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0039619673</internalNodes>
          <leafValues>0.152452439 -0.153065532</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.0126936547</internalNodes>
          <leafValues>0.0451487154 -0.461016655</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.00461206166</internalNodes>
          <leafValues>-0.570409 0.0335401744</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.114284769</internalNodes>
          <leafValues>-0.648468077 0.0272717196</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.00193116523</internalNodes>
          <leafValues>0.229240879 -0.083214052</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.107315958</internalNodes>
          <leafValues>-0.312798858 0.0620995201</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.229670823</internalNodes>
          <leafValues>-0.662257791 0.0256503746</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.000830939389</internalNodes>
          <leafValues>0.0970010012 -0.190037265</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.00209474098</internalNodes>
          <leafValues>-0.104390077 0.167200327</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.00127417478</internalNodes>
          <leafValues>-0.50969702 0.0349724665</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.00136092212</internalNodes>
          <leafValues>-0.0916825831 0.194701508</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.0069237086</internalNodes>
          <leafValues>-0.294177562 0.0590862334</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0767962113</internalNodes>
          <leafValues>0.0394839272 -0.400073171</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.00693906564</internalNodes>
          <leafValues>0.16655308 -0.109450407</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.0027478626</internalNodes>
          <leafValues>-0.487084508 0.0358726531</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.14452067</internalNodes>
          <leafValues>-0.024760494 0.796897113</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.000966480526</internalNodes>
          <leafValues>-0.136858851 0.123645246</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0680063516</internalNodes>
          <leafValues>0.0235870313 -0.711385369</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.0234723631</internalNodes>
          <leafValues>-0.228897318 0.0746369883</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.0229616202</internalNodes>
          <leafValues>0.0976468325 -0.20781678</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00268611033</internalNodes>
          <leafValues>-0.102302715 0.18105498</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.00132462988</internalNodes>
          <leafValues>-0.415121734 0.0434802212</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.133918226</internalNodes>
          <leafValues>-0.510385275 0.0323213153</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.00826614164</internalNodes>
          <leafValues>0.0313825198 -0.477048576</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.0045641507</internalNodes>
          <leafValues>-0.0797798038 0.215400025</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.00500175916</internalNodes>
          <leafValues>-0.143227294 0.133038864</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0198357347</internalNodes>
          <leafValues>-0.660501719 0.0289485492</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00802212022</internalNodes>
          <leafValues>0.0660232231 -0.255695492</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.2115753</internalNodes>
          <leafValues>-0.502437115 0.0335292555</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0945121422</internalNodes>
          <leafValues>-0.43584612 0.040829502</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.176315188</internalNodes>
          <leafValues>0.051909212 -0.321290255</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00577179529</internalNodes>
          <leafValues>0.18218416 -0.11108809</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.164276928</internalNodes>
          <leafValues>-0.794050038 0.02245019</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.141569063</internalNodes>
          <leafValues>0.0478873625 -0.322223455</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-1.56333232</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 305 -1.10120547</internalNodes>
          <leafValues>0.618714511 -0.52538383</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.175801605</internalNodes>
          <leafValues>0.423072755 -0.282381684</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.0021374519</internalNodes>
          <leafValues>-0.389375806 0.262357652</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00273332838</internalNodes>
          <leafValues>0.203853935 -0.278556794</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.000958903751</internalNodes>
          <leafValues>-0.131186143 0.360824436</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0578719303</internalNodes>
          <leafValues>-0.206853837 0.210307837</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.11819198</internalNodes>
          <leafValues>0.094402276 -0.428370714</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.00173877971</internalNodes>
          <leafValues>-0.146820575 0.222418785</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.00249415613</internalNodes>
          <leafValues>0.353364885 -0.0868999511</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.0234413482</internalNodes>
          <leafValues>0.0689615458 -0.44347167</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.0019758339</internalNodes>
          <leafValues>0.331034601 -0.0929739028</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.00126946357</internalNodes>
          <leafValues>-0.159079686 0.237522334</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.238268256</internalNodes>
          <leafValues>-0.700268328 0.0447971486</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.00314175733</internalNodes>
          <leafValues>0.138458222 -0.19871138</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.00313195214</internalNodes>
          <leafValues>-0.109837949 0.272817284</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.030483555</internalNodes>
          <leafValues>-0.0633175224 0.452419668</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.0398170501</internalNodes>
          <leafValues>-0.82885021 0.0372682735</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00584950717</internalNodes>
          <leafValues>0.0458232202 -0.497980237</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.011754632</internalNodes>
          <leafValues>0.13558571 -0.189858913</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.00817709789</internalNodes>
          <leafValues>-0.114760138 0.239064872</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0189451445</internalNodes>
          <leafValues>-0.440791517 0.0526101291</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.0654771328</internalNodes>
          <leafValues>-0.28638345 0.0917425081</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.00278682518</internalNodes>
          <leafValues>0.212391287 -0.104186356</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.00130842277</internalNodes>
          <leafValues>-0.112746052 0.283858091</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.00778926443</internalNodes>
          <leafValues>0.125189707 -0.181462511</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.000427984924</internalNodes>
          <leafValues>0.22014983 -0.0993857533</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.0166979693</internalNodes>
          <leafValues>0.0362252556 -0.553194523</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.0179585665</internalNodes>
          <leafValues>-0.576975882 0.0305265728</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.00631258683</internalNodes>
          <leafValues>0.208171546 -0.095281139</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.0299397521</internalNodes>
          <leafValues>-0.0559681021 0.40012911</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.00232722517</internalNodes>
          <leafValues>0.169608295 -0.117874816</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.00303658308</internalNodes>
          <leafValues>0.206632853 -0.092783466</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0400493033</internalNodes>
          <leafValues>-0.286255568 0.069446288</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.0175452158</internalNodes>
          <leafValues>0.0473251007 -0.401205212</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0033064303</internalNodes>
          <leafValues>0.304341972 -0.0720732063</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.0953494981</internalNodes>
          <leafValues>-0.66567719 0.0334860273</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.0503882244</internalNodes>
          <leafValues>-0.777177036 0.0218948554</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0613424629</internalNodes>
          <leafValues>-0.56917274 0.0257733427</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.000560318003</internalNodes>
          <leafValues>-0.136185214 0.121726193</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.21400702</internalNodes>
          <leafValues>-0.680040479 0.0254043099</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.12138769</internalNodes>
          <leafValues>-0.666776419 0.0211276654</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00154896022</internalNodes>
          <leafValues>0.083410807 -0.205869764</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.000928997295</internalNodes>
          <leafValues>0.186740413 -0.103944398</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00319484249</internalNodes>
          <leafValues>-0.78803134 0.024852708</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.31036371</internalNodes>
          <leafValues>-0.0277354475 0.779332161</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.00156547595</internalNodes>
          <leafValues>-0.116564557 0.162955895</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.0559963509</internalNodes>
          <leafValues>0.477670044 -0.042123124</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.203683689</internalNodes>
          <leafValues>0.0334382132 -0.621067405</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.000292435172</internalNodes>
          <leafValues>0.08231543 -0.207371116</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.00469688978</internalNodes>
          <leafValues>-0.553689361 0.0311174467</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0038767769</internalNodes>
          <leafValues>-0.0833978802 0.227784842</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00674825162</internalNodes>
          <leafValues>-0.246475041 0.0777804255</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.103951171</internalNodes>
          <leafValues>-0.793239176 0.0207787864</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.00385990553</internalNodes>
          <leafValues>0.0206133798 -0.672719598</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.102239139</internalNodes>
          <leafValues>-0.488640368 0.0318964869</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.35337621</internalNodes>
          <leafValues>0.230425537 -0.0706867427</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.0179466084</internalNodes>
          <leafValues>-0.0857710242 0.263418943</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0619252548</internalNodes>
          <leafValues>-0.274597377 0.0699013248</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.0521381721</internalNodes>
          <leafValues>0.0767913014 -0.241511419</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.00529934978</internalNodes>
          <leafValues>0.0905600637 -0.188595802</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.0415016264</internalNodes>
          <leafValues>-0.0218199342 0.727768898</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0203008819</internalNodes>
          <leafValues>-0.617233336 0.0336059257</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.143493235</internalNodes>
          <leafValues>0.0330908708 -0.392302126</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.0249136277</internalNodes>
          <leafValues>0.204878956 -0.105005056</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.0215586871</internalNodes>
          <leafValues>-0.0593491867 0.251498461</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.103304878</internalNodes>
          <leafValues>0.0524647273 -0.289033175</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.00302192103</internalNodes>
          <leafValues>-0.435005397 0.0332599469</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.00304781343</internalNodes>
          <leafValues>0.216746643 -0.0709719881</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.183810696</internalNodes>
          <leafValues>-0.847113907 0.0192156695</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.00856119953</internalNodes>
          <leafValues>0.0316072069 -0.431421191</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.122041434</internalNodes>
          <leafValues>0.0461973287 -0.310674578</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.0141913053</internalNodes>
          <leafValues>-0.0605697259 0.264695078</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.00328554888</internalNodes>
          <leafValues>0.214037791 -0.0645059049</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.116300404</internalNodes>
          <leafValues>-0.0233539548 0.621245503</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.00564368768</internalNodes>
          <leafValues>-0.412918001 0.041160509</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.017890323</internalNodes>
          <leafValues>0.228351802 -0.0640439093</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.66813242</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 381 -0.463757753</internalNodes>
          <leafValues>0.512993276 -0.554630578</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.021508811</internalNodes>
          <leafValues>-0.410487741 0.344310075</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.00713863969</internalNodes>
          <leafValues>0.245899811 -0.264674693</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0612239912</internalNodes>
          <leafValues>0.379478693 -0.171897352</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.00875942875</internalNodes>
          <leafValues>0.166731909 -0.30722636</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.103527449</internalNodes>
          <leafValues>0.293820113 -0.157293558</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.000905477558</internalNodes>
          <leafValues>-0.292832643 0.0991288796</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.0159267318</internalNodes>
          <leafValues>-0.0868688151 0.382859617</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.0145791806</internalNodes>
          <leafValues>0.31025818 -0.120036133</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.00297374092</internalNodes>
          <leafValues>-0.106340267 0.23329857</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.118962198</internalNodes>
          <leafValues>0.0505834185 -0.518408</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.0226147771</internalNodes>
          <leafValues>-0.839061081 0.024474347</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.00865097158</internalNodes>
          <leafValues>-0.124059632 0.207906336</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.00245353556</internalNodes>
          <leafValues>0.251331627 -0.114529639</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.00209803926</internalNodes>
          <leafValues>0.294667482 -0.0731437132</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.0169967897</internalNodes>
          <leafValues>0.0999206975 -0.216642365</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.014189465</internalNodes>
          <leafValues>-0.453118563 0.0537740774</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.0107440948</internalNodes>
          <leafValues>0.070287697 -0.284278244</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.463757753</internalNodes>
          <leafValues>-0.184237778 0.129622087</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.152267367</internalNodes>
          <leafValues>0.346569568 -0.0824958682</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.142505258</internalNodes>
          <leafValues>0.0376881696 -0.609314978</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.00368394982</internalNodes>
          <leafValues>-0.0814978257 0.253765702</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.0117677264</internalNodes>
          <leafValues>0.047044985 -0.464650989</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.00146502571</internalNodes>
          <leafValues>-0.108772852 0.188019559</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.0117418896</internalNodes>
          <leafValues>-0.495799035 0.042984996</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.00385968271</internalNodes>
          <leafValues>0.32636863 -0.0636846274</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.160060793</internalNodes>
          <leafValues>-0.456739485 0.0432622097</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.00161862664</internalNodes>
          <leafValues>-0.13359727 0.136319846</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.00175788859</internalNodes>
          <leafValues>-0.104513817 0.18820478</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00256237201</internalNodes>
          <leafValues>-0.13201423 0.127433047</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.00674101431</internalNodes>
          <leafValues>0.425907224 -0.0414080657</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.0219195485</internalNodes>
          <leafValues>-0.670987129 0.0280543342</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.00303551904</internalNodes>
          <leafValues>-0.0980332643 0.176888108</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0288860723</internalNodes>
          <leafValues>0.275028288 -0.062153101</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.171510279</internalNodes>
          <leafValues>0.0742828697 -0.235324621</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.00216952711</internalNodes>
          <leafValues>0.0830451623 -0.207902357</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.00438572094</internalNodes>
          <leafValues>0.11330425 -0.146996841</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.0121291466</internalNodes>
          <leafValues>-0.488471061 0.0333408564</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00766889006</internalNodes>
          <leafValues>0.185649857 -0.0880598947</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.11036171</internalNodes>
          <leafValues>0.0561302193 -0.326291889</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0306112058</internalNodes>
          <leafValues>0.245736599 -0.101400912</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0229767449</internalNodes>
          <leafValues>-0.0539789759 0.321317822</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0107386466</internalNodes>
          <leafValues>-0.517199755 0.035676714</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.085714899</internalNodes>
          <leafValues>-0.508534491 0.028773088</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.006187425</internalNodes>
          <leafValues>-0.409387797 0.0342460424</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.00764398556</internalNodes>
          <leafValues>0.0356639363 -0.435064018</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.118052311</internalNodes>
          <leafValues>0.0395048931 -0.402479023</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0764376223</internalNodes>
          <leafValues>-0.699135602 0.0217082333</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.0550659485</internalNodes>
          <leafValues>-0.765635192 0.0166393388</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.385367811</internalNodes>
          <leafValues>-0.876374185 0.0137159573</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0213174559</internalNodes>
          <leafValues>-0.770450056 0.0152945649</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.00191192282</internalNodes>
          <leafValues>-0.0597232468 0.269267142</leafValues></_>
        <_>
          <internalNodes>0 -1 433 0.0221156254</internalNodes>
          <leafValues>0.0476831719 -0.421625048</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.00262392731</internalNodes>
          <leafValues>-0.0965120643 0.160382941</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.124353245</internalNodes>
          <leafValues>0.0540351793 -0.3163248</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0302475579</internalNodes>
          <leafValues>-0.718414366 0.0217708461</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00293443212</internalNodes>
          <leafValues>-0.0908230543 0.179258764</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.0336762741</internalNodes>
          <leafValues>0.0350566246 -0.471133232</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.0078831939</internalNodes>
          <leafValues>-0.361063033 0.0378271937</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.00677572843</internalNodes>
          <leafValues>0.141221553 -0.0977095217</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.00101266394</internalNodes>
          <leafValues>0.0670286417 -0.227743492</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0250228923</internalNodes>
          <leafValues>-0.0532225072 0.279218525</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.0223957226</internalNodes>
          <leafValues>-0.306120306 0.0499605611</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00396057358</internalNodes>
          <leafValues>-0.0398356356 0.348316401</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.039882496</internalNodes>
          <leafValues>0.0287428107 -0.504678905</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.00337680709</internalNodes>
          <leafValues>0.0538587384 -0.23538065</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.00831495784</internalNodes>
          <leafValues>0.105280094 -0.144913614</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.00463443762</internalNodes>
          <leafValues>0.267385423 -0.0599261522</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.00215654797</internalNodes>
          <leafValues>-0.093542859 0.157131433</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.00313648721</internalNodes>
          <leafValues>-0.0547799319 0.249190584</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.00631818827</internalNodes>
          <leafValues>0.0590888523 -0.226533636</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.0541628748</internalNodes>
          <leafValues>-0.02178289 0.623768806</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.00156082388</internalNodes>
          <leafValues>0.1397506 -0.091526106</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.0172790289</internalNodes>
          <leafValues>0.0364107005 -0.348691791</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.129945159</internalNodes>
          <leafValues>-0.782944262 0.0152220652</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.0364290029</internalNodes>
          <leafValues>0.312791824 -0.0471497439</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.137582392</internalNodes>
          <leafValues>-0.0333437286 0.37525323</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.00256858999</internalNodes>
          <leafValues>0.15183939 -0.098836787</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.110275015</internalNodes>
          <leafValues>-0.659952283 0.0214599632</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.00324394903</internalNodes>
          <leafValues>-0.351217866 0.0324606411</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.67299962</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 461 -0.452331603</internalNodes>
          <leafValues>0.456982285 -0.534824073</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.00302668428</internalNodes>
          <leafValues>-0.390372902 0.29812476</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.00403622258</internalNodes>
          <leafValues>0.254907131 -0.245398417</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.00324425753</internalNodes>
          <leafValues>0.20120658 -0.286374867</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.0661929548</internalNodes>
          <leafValues>0.435489476 -0.134407476</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.00119694276</internalNodes>
          <leafValues>-0.134810314 0.366500318</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.00623658765</internalNodes>
          <leafValues>-0.0868492126 0.429317147</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.146777734</internalNodes>
          <leafValues>0.242457062 -0.150803864</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0223530978</internalNodes>
          <leafValues>0.147746637 -0.212337628</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.0109351352</internalNodes>
          <leafValues>-0.63057518 0.0558765903</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.00571417529</internalNodes>
          <leafValues>0.350986719 -0.0807486922</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0125311464</internalNodes>
          <leafValues>0.264467955 -0.0963891372</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.000814715168</internalNodes>
          <leafValues>-0.0983220264 0.240477204</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.0567707978</internalNodes>
          <leafValues>-0.266188204 0.0997963697</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.116547853</internalNodes>
          <leafValues>0.0775774419 -0.315647036</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.00104231201</internalNodes>
          <leafValues>0.232018754 -0.101617426</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0121143442</internalNodes>
          <leafValues>0.141263068 -0.155587882</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.262008548</internalNodes>
          <leafValues>-0.482152253 0.0523560531</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.00130345137</internalNodes>
          <leafValues>0.0701470748 -0.298392802</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.00457929447</internalNodes>
          <leafValues>-0.111193873 0.185368016</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.26714167</internalNodes>
          <leafValues>-0.746118069 0.0274968781</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.0102247484</internalNodes>
          <leafValues>-0.0488552675 0.414435625</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.0712159574</internalNodes>
          <leafValues>0.0501625538 -0.409548104</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.0402159914</internalNodes>
          <leafValues>-0.0475212745 0.410291851</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0128987599</internalNodes>
          <leafValues>0.476869345 -0.0384029299</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.00114577473</internalNodes>
          <leafValues>-0.276572406 0.0679912716</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0191685688</internalNodes>
          <leafValues>0.265921086 -0.0706355125</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0196011439</internalNodes>
          <leafValues>-0.15195024 0.125275925</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0236454494</internalNodes>
          <leafValues>0.0556910113 -0.336264044</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.000489267521</internalNodes>
          <leafValues>0.133111387 -0.174222544</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.0213412065</internalNodes>
          <leafValues>-0.357158035 0.0548860691</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.0753892809</internalNodes>
          <leafValues>0.0376868583 -0.455805928</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.00282316376</internalNodes>
          <leafValues>-0.112663299 0.154831961</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.0281739905</internalNodes>
          <leafValues>0.0423012041 -0.40963608</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.0670937449</internalNodes>
          <leafValues>0.0435550921 -0.374967515</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.00184190762</internalNodes>
          <leafValues>0.164408401 -0.109283276</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.0129077043</internalNodes>
          <leafValues>-0.481818467 0.0370906033</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0896865055</internalNodes>
          <leafValues>-0.806314766 0.0174672157</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.271281183</internalNodes>
          <leafValues>-0.111388549 0.144007146</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.00966653042</internalNodes>
          <leafValues>0.14925687 -0.112811871</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.00372073427</internalNodes>
          <leafValues>-0.0884562731 0.174556717</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.0449721999</internalNodes>
          <leafValues>-0.635443211 0.0252323616</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.214256108</internalNodes>
          <leafValues>-0.514957845 0.0258326344</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.00279855635</internalNodes>
          <leafValues>-0.42877546 0.0321627595</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.237150297</internalNodes>
          <leafValues>-0.759385526 0.0164253525</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.00190694747</internalNodes>
          <leafValues>0.0992562845 -0.141238585</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.138080522</internalNodes>
          <leafValues>0.050112851 -0.33084631</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0247586034</internalNodes>
          <leafValues>-0.466246516 0.03009752</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.000841674395</internalNodes>
          <leafValues>0.135501742 -0.10731744</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.00371081708</internalNodes>
          <leafValues>-0.0480352677 0.301899046</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.109449267</internalNodes>
          <leafValues>-0.0233434625 0.551158845</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.0153291486</internalNodes>
          <leafValues>0.0787766203 -0.18353641</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.213233858</internalNodes>
          <leafValues>0.525227308 -0.0259981416</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00144796679</internalNodes>
          <leafValues>-0.0730301663 0.189575672</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.00245357957</internalNodes>
          <leafValues>0.0418732837 -0.395609379</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.00157885836</internalNodes>
          <leafValues>0.185487688 -0.0722289756</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.0509073436</internalNodes>
          <leafValues>0.0328904763 -0.425128341</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.00161612197</internalNodes>
          <leafValues>-0.0827041641 0.166634515</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.00480127148</internalNodes>
          <leafValues>0.0343590975 -0.448147237</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.00449466938</internalNodes>
          <leafValues>-0.079746604 0.195046991</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.00494343508</internalNodes>
          <leafValues>0.193236768 -0.0793393478</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.00498786196</internalNodes>
          <leafValues>0.18804428 -0.0969362855</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.00139610213</internalNodes>
          <leafValues>0.122883819 -0.131835476</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.0105230175</internalNodes>
          <leafValues>-0.436395556 0.0353691056</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.00703253038</internalNodes>
          <leafValues>-0.0797492489 0.183767185</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.00874657556</internalNodes>
          <leafValues>0.0752454624 -0.190404788</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.00570349116</internalNodes>
          <leafValues>-0.0479911231 0.317626357</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.125924677</internalNodes>
          <leafValues>0.0430568047 -0.334226191</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.0548579991</internalNodes>
          <leafValues>-0.0645546243 0.227334857</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.070918873</internalNodes>
          <leafValues>0.197532639 -0.0722178444</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.000213293853</internalNodes>
          <leafValues>-0.0972509161 0.142203793</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.0038769301</internalNodes>
          <leafValues>0.0584168322 -0.23699002</leafValues></_>
        <_>
          <internalNodes>0 -1 533 0.0308467802</internalNodes>
          <leafValues>0.0341951326 -0.395114511</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.00103965995</internalNodes>
          <leafValues>-0.0746990219 0.202994451</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.0206521675</internalNodes>
          <leafValues>-0.234194174 0.0561937355</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.0395442583</internalNodes>
          <leafValues>-0.438378721 0.0319752097</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.001260477</internalNodes>
          <leafValues>-0.26935637 0.0452736542</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.423278391</internalNodes>
          <leafValues>0.364050388 -0.036582116</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.240207523</internalNodes>
          <leafValues>-0.731235623 0.0209454037</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.153330654</internalNodes>
          <leafValues>-0.0298087504 0.450685471</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.69929218</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 541 -0.539273858</internalNodes>
          <leafValues>0.487362683 -0.505137444</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.170276433</internalNodes>
          <leafValues>0.286675334 -0.399064898</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00320765353</internalNodes>
          <leafValues>0.225559816 -0.26875326</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.0195327271</internalNodes>
          <leafValues>0.3282713 -0.184328705</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.105660617</internalNodes>
          <leafValues>0.272359788 -0.176326334</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.0662639961</internalNodes>
          <leafValues>0.106653303 -0.378576487</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.0124385413</internalNodes>
          <leafValues>0.101627342 -0.327839136</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0795231164</internalNodes>
          <leafValues>0.461147994 -0.0702570155</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.334164321</internalNodes>
          <leafValues>-0.732869208 0.0466195866</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00791772362</internalNodes>
          <leafValues>-0.0809932724 0.3689349</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.0194604527</internalNodes>
          <leafValues>-0.0880106911 0.340976506</leafValues></_>
        <_>
          <internalNodes>0 -1 552 0.00195900397</internalNodes>
          <leafValues>-0.145806774 0.229853138</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.00201655203</internalNodes>
          <leafValues>0.311584651 -0.0812962651</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.00277000805</internalNodes>
          <leafValues>0.173807576 -0.135415345</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.112602651</internalNodes>
          <leafValues>0.0568976402 -0.535018086</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.247991472</internalNodes>
          <leafValues>-0.551289678 0.0381481536</leafValues></_>
        <_>
          <internalNodes>0 -1 557 0.0381660536</internalNodes>
          <leafValues>0.0374203585 -0.485396296</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.349717945</internalNodes>
          <leafValues>-0.721497715 0.0219193082</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.00105006469</internalNodes>
          <leafValues>-0.0575730093 0.349994034</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.814121842</internalNodes>
          <leafValues>0.280259162 -0.0741195902</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.323031306</internalNodes>
          <leafValues>-0.806741178 0.0268692169</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.11018312</internalNodes>
          <leafValues>0.0358396955 -0.52154994</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.010641709</internalNodes>
          <leafValues>-0.537641883 0.0299459975</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.00233014137</internalNodes>
          <leafValues>0.199340299 -0.0852832198</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.00227566808</internalNodes>
          <leafValues>-0.117670067 0.162966356</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.178897291</internalNodes>
          <leafValues>0.0311068483 -0.55959934</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.00832304358</internalNodes>
          <leafValues>0.0308434255 -0.482137352</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.269166887</internalNodes>
          <leafValues>0.0455925129 -0.363265961</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.0133091621</internalNodes>
          <leafValues>0.377444476 -0.0442957021</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.180899948</internalNodes>
          <leafValues>-0.79507792 0.0219681244</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.0673579127</internalNodes>
          <leafValues>-0.419182241 0.0370289609</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.0845838413</internalNodes>
          <leafValues>-0.760273337 0.018792795</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.144364506</internalNodes>
          <leafValues>0.264854401 -0.0756484047</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.00347677316</internalNodes>
          <leafValues>0.315868914 -0.0508202426</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.2256926</internalNodes>
          <leafValues>-0.726952791 0.0238744449</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.00167054136</internalNodes>
          <leafValues>-0.183053941 0.0917174071</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.0546745546</internalNodes>
          <leafValues>-0.405960649 0.0363531262</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.250923753</internalNodes>
          <leafValues>0.642853081 -0.0264386553</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00572553929</internalNodes>
          <leafValues>0.256306946 -0.0582749434</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.00186590676</internalNodes>
          <leafValues>-0.487347275 0.0344857797</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.0305855013</internalNodes>
          <leafValues>0.204408124 -0.0745321289</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.00983841624</internalNodes>
          <leafValues>0.294873804 -0.0508446842</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.01362844</internalNodes>
          <leafValues>-0.077382341 0.199837998</leafValues></_>
        <_>
          <internalNodes>0 -1 584 0.000362004124</internalNodes>
          <leafValues>-0.213927761 0.066531539</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.0020123343</internalNodes>
          <leafValues>0.117300123 -0.126262233</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.00592131354</internalNodes>
          <leafValues>-0.0779865086 0.182098404</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.138513386</internalNodes>
          <leafValues>-0.682127714 0.0225800872</leafValues></_>
        <_>
          <internalNodes>0 -1 588 0.0938566178</internalNodes>
          <leafValues>0.0310757514 -0.416114688</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.0206144266</internalNodes>
          <leafValues>-0.153536633 0.0900554955</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.0525592566</internalNodes>
          <leafValues>0.056638442 -0.299718499</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.280919194</internalNodes>
          <leafValues>-0.519670665 0.0254499521</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.0944260135</internalNodes>
          <leafValues>0.0256472491 -0.456204057</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.0171393678</internalNodes>
          <leafValues>0.036388021 -0.353689879</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.00465735979</internalNodes>
          <leafValues>0.0295106601 -0.426807523</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.102319255</internalNodes>
          <leafValues>-0.0283086728 0.489059418</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.00279810466</internalNodes>
          <leafValues>-0.0799156204 0.166111991</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.00609393977</internalNodes>
          <leafValues>0.205696911 -0.082964085</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.0182093885</internalNodes>
          <leafValues>0.0162229817 -0.797226191</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.103788942</internalNodes>
          <leafValues>0.0100111868 -0.93093425</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.000832231133</internalNodes>
          <leafValues>0.139686629 -0.0915651396</leafValues></_>
        <_>
          <internalNodes>0 -1 601 0.0148591306</internalNodes>
          <leafValues>0.0365004838 -0.343675345</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.00298629701</internalNodes>
          <leafValues>-0.113930315 0.118257575</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.0195940677</internalNodes>
          <leafValues>0.0877383575 -0.142809525</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.00191601785</internalNodes>
          <leafValues>-0.0804109573 0.170330122</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.00490162661</internalNodes>
          <leafValues>0.0862340778 -0.198167652</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.058245901</internalNodes>
          <leafValues>-0.244444117 0.0602302179</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.0164698921</internalNodes>
          <leafValues>-0.317352861 0.0456960984</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.00182027044</internalNodes>
          <leafValues>0.170549482 -0.0861541107</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.00842667557</internalNodes>
          <leafValues>0.178867698 -0.0793727562</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.00548654143</internalNodes>
          <leafValues>0.0230013598 -0.589093566</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.080514431</internalNodes>
          <leafValues>0.0672064647 -0.193748847</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.00332478713</internalNodes>
          <leafValues>0.199452713 -0.0651503131</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.00107287162</internalNodes>
          <leafValues>-0.079688929 0.168911859</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.00110237044</internalNodes>
          <leafValues>0.0951177627 -0.1378389</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.262902617</internalNodes>
          <leafValues>-0.619813323 0.0215229057</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.124339379</internalNodes>
          <leafValues>0.0389290489 -0.293263584</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.0296806674</internalNodes>
          <leafValues>0.0280295108 -0.459178537</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.00668011606</internalNodes>
          <leafValues>0.0380991027 -0.342499465</leafValues></_>
        <_>
          <internalNodes>0 -1 619 0.00230174232</internalNodes>
          <leafValues>-0.0765556246 0.16741845</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.00398560381</internalNodes>
          <leafValues>-0.446959555 0.0291328058</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.80290675</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 621 -0.824136496</internalNodes>
          <leafValues>0.490717173 -0.502678514</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.108469531</internalNodes>
          <leafValues>0.36067 -0.25723213</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0829671621</internalNodes>
          <leafValues>0.253611118 -0.342821926</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.00136083644</internalNodes>
          <leafValues>0.191191301 -0.355217457</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.00216661673</internalNodes>
          <leafValues>-0.278358102 0.143683925</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.00909155328</internalNodes>
          <leafValues>-0.0902198032 0.343706191</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.00901655294</internalNodes>
          <leafValues>0.254596621 -0.142204553</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00300550787</internalNodes>
          <leafValues>0.235830948 -0.107616618</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.00363129424</internalNodes>
          <leafValues>-0.110187501 0.224145472</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.00253643841</internalNodes>
          <leafValues>0.204159692 -0.127238661</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.0306833163</internalNodes>
          <leafValues>-0.0716377795 0.363275111</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.0194459707</internalNodes>
          <leafValues>0.276229858 -0.11111781</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00376463123</internalNodes>
          <leafValues>-0.104287073 0.284702986</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.216521308</internalNodes>
          <leafValues>0.59957099 -0.0427218676</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.0271752886</internalNodes>
          <leafValues>-0.0651381463 0.312613934</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.00250305003</internalNodes>
          <leafValues>-0.0871202052 0.273629516</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0199690163</internalNodes>
          <leafValues>-0.663084686 0.0381692462</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.00148880633</internalNodes>
          <leafValues>0.104323387 -0.193828255</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.125531361</internalNodes>
          <leafValues>-0.277605861 0.0750501528</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.479973763</internalNodes>
          <leafValues>0.367192805 -0.0565193221</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0161524191</internalNodes>
          <leafValues>0.353799611 -0.0477163158</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.0531492382</internalNodes>
          <leafValues>-0.428306192 0.0432276614</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.000379122474</internalNodes>
          <leafValues>-0.110589609 0.148248136</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.00378798926</internalNodes>
          <leafValues>-0.210487917 0.0877403989</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.124813676</internalNodes>
          <leafValues>0.0408491232 -0.460766077</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.0108991871</internalNodes>
          <leafValues>0.0500867441 -0.340742648</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.00244950131</internalNodes>
          <leafValues>0.0352586694 -0.440343827</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.00258303899</internalNodes>
          <leafValues>-0.80436933 0.0175106004</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.157464266</internalNodes>
          <leafValues>0.0367304534 -0.405100018</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.0839726925</internalNodes>
          <leafValues>-0.743585706 0.0182806645</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.00503894174</internalNodes>
          <leafValues>0.0835787356 -0.191585407</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.156801373</internalNodes>
          <leafValues>-0.106067277 0.179277644</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.0150204599</internalNodes>
          <leafValues>0.0750527084 -0.258666426</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.195496172</internalNodes>
          <leafValues>0.371749282 -0.039501708</leafValues></_>
        <_>
          <internalNodes>0 -1 655 0.0298726819</internalNodes>
          <leafValues>0.0394707024 -0.420463055</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.0207235552</internalNodes>
          <leafValues>0.379670769 -0.0461988635</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.00224170089</internalNodes>
          <leafValues>0.228376269 -0.0645428225</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.00253163441</internalNodes>
          <leafValues>0.0486286022 -0.313270539</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.0428506583</internalNodes>
          <leafValues>-0.266760409 0.0536766276</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.0284693651</internalNodes>
          <leafValues>0.378648728 -0.051943548</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.0112174852</internalNodes>
          <leafValues>0.0297535956 -0.559185743</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.0767383724</internalNodes>
          <leafValues>-0.034673579 0.49896571</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.000429381325</internalNodes>
          <leafValues>0.16907683 -0.0920116678</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.0104018366</internalNodes>
          <leafValues>0.187912375 -0.0986149237</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.00747249229</internalNodes>
          <leafValues>-0.108257666 0.156867296</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.0257745087</internalNodes>
          <leafValues>0.311764956 -0.0622043274</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.00158361986</internalNodes>
          <leafValues>0.141701847 -0.107213385</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.0840494335</internalNodes>
          <leafValues>0.0343583971 -0.401544124</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.0100156069</internalNodes>
          <leafValues>0.0376830474 -0.353827</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.769943058</internalNodes>
          <leafValues>0.0315844044 -0.415667981</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.120971538</internalNodes>
          <leafValues>-0.263247848 0.0639175847</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.0913910791</internalNodes>
          <leafValues>-0.442900538 0.0313552916</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.00260675745</internalNodes>
          <leafValues>0.157668456 -0.0911926851</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.631637573</internalNodes>
          <leafValues>-0.502628267 0.0281735901</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.0024882243</internalNodes>
          <leafValues>0.128740624 -0.116158888</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.156463027</internalNodes>
          <leafValues>-0.108454272 0.114012547</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.16163668</internalNodes>
          <leafValues>0.0257948916 -0.564699054</leafValues></_>
        <_>
          <internalNodes>0 -1 678 0.0216582268</internalNodes>
          <leafValues>0.0277357139 -0.417883575</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.0434072167</internalNodes>
          <leafValues>-0.886358678 0.0113884425</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0171547756</internalNodes>
          <leafValues>-0.295952946 0.0355999172</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0241252929</internalNodes>
          <leafValues>0.0991689935 -0.122431293</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.00281697838</internalNodes>
          <leafValues>0.0525716841 -0.269638181</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.000864401809</internalNodes>
          <leafValues>-0.0657925382 0.197261825</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0570012517</internalNodes>
          <leafValues>-0.886118591 0.0136824381</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.0158053506</internalNodes>
          <leafValues>0.114273697 -0.102533758</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.0026169538</internalNodes>
          <leafValues>0.230588034 -0.0531347357</leafValues></_>
        <_>
          <internalNodes>0 -1 687 0.0487504154</internalNodes>
          <leafValues>0.0262215156 -0.457200259</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.211783931</internalNodes>
          <leafValues>-0.631456256 0.0177951138</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.107616246</internalNodes>
          <leafValues>0.0193865821 -0.521156013</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.00533944648</internalNodes>
          <leafValues>0.11957711 -0.0983054191</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0234446563</internalNodes>
          <leafValues>0.202415213 -0.0735710412</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.000337538688</internalNodes>
          <leafValues>-0.0944403037 0.14160414</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.0104849692</internalNodes>
          <leafValues>0.16904135 -0.0733159631</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.00200790912</internalNodes>
          <leafValues>-0.11444883 0.168832496</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.00517483614</internalNodes>
          <leafValues>0.132211134 -0.10026291</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.00395097071</internalNodes>
          <leafValues>0.116793171 -0.107155092</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.00449938374</internalNodes>
          <leafValues>-0.11558871 0.124549374</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.00475825462</internalNodes>
          <leafValues>-0.1137871 0.129471466</leafValues></_>
        <_>
          <internalNodes>0 -1 699 0.00275116786</internalNodes>
          <leafValues>-0.0539453365 0.250990927</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.0826455206</internalNodes>
          <leafValues>-0.291915387 0.0410273336</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.68157578</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 701 -0.50763309</internalNodes>
          <leafValues>0.467734337 -0.431936532</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.0386096165</internalNodes>
          <leafValues>0.27502194 -0.367697686</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.00294474373</internalNodes>
          <leafValues>0.232832089 -0.292403579</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.0253698379</internalNodes>
          <leafValues>0.340034723 -0.166669011</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.00228742254</internalNodes>
          <leafValues>-0.282009721 0.171089262</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.000928987807</internalNodes>
          <leafValues>0.212554663 -0.153990448</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0350680575</internalNodes>
          <leafValues>0.124833502 -0.239182189</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.00379994093</internalNodes>
          <leafValues>0.444983542 -0.0808748528</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.0203956757</internalNodes>
          <leafValues>0.302714556 -0.0928524733</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.174242064</internalNodes>
          <leafValues>-0.594707847 0.0422666892</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.0188811831</internalNodes>
          <leafValues>-0.0551756062 0.441049308</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.00512531865</internalNodes>
          <leafValues>-0.16060546 0.143373594</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.197919965</internalNodes>
          <leafValues>-0.820159256 0.0258482061</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.00219235197</internalNodes>
          <leafValues>0.233568043 -0.103748992</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.00274637877</internalNodes>
          <leafValues>0.16691801 -0.134570479</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.0158732831</internalNodes>
          <leafValues>-0.0659798235 0.314425617</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.00342307752</internalNodes>
          <leafValues>0.191500723 -0.103917778</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.269340336</internalNodes>
          <leafValues>-0.534960747 0.0391078591</leafValues></_>
        <_>
          <internalNodes>0 -1 719 0.00388930645</internalNodes>
          <leafValues>0.0297312066 -0.621281803</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.00103528623</internalNodes>
          <leafValues>0.187402204 -0.100131199</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.00283229281</internalNodes>
          <leafValues>0.197540104 -0.0992542729</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.00559537578</internalNodes>
          <leafValues>-0.0626733452 0.278300315</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.0029010172</internalNodes>
          <leafValues>0.135379851 -0.137043849</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.00437424844</internalNodes>
          <leafValues>-0.291567534 0.0694039837</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.00248339493</internalNodes>
          <leafValues>-0.0928334668 0.19612062</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.0075644888</internalNodes>
          <leafValues>0.166604921 -0.143097386</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.362738848</internalNodes>
          <leafValues>-0.883761704 0.0203767586</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.023802232</internalNodes>
          <leafValues>0.326278567 -0.0541181415</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.356337041</internalNodes>
          <leafValues>-0.441440821 0.0421473794</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.00260460842</internalNodes>
          <leafValues>0.0383874774 -0.444332749</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.121076077</internalNodes>
          <leafValues>-0.616100192 0.0269136429</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.0016466974</internalNodes>
          <leafValues>-0.0931603834 0.177510932</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00573802693</internalNodes>
          <leafValues>0.250597537 -0.0650283992</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.178891003</internalNodes>
          <leafValues>0.390633553 -0.0369712785</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.123160005</internalNodes>
          <leafValues>-0.461040437 0.0390161276</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.0855547711</internalNodes>
          <leafValues>-0.335948199 0.0446186438</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.0120370816</internalNodes>
          <leafValues>0.0270120725 -0.553797185</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.000872309436</internalNodes>
          <leafValues>0.152476475 -0.097037144</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.000961852842</internalNodes>
          <leafValues>0.13113074 -0.117265634</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.00845581852</internalNodes>
          <leafValues>-0.0530639626 0.302328646</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.0138389096</internalNodes>
          <leafValues>-0.119569682 0.122478254</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.00445816666</internalNodes>
          <leafValues>0.0425116047 -0.338536829</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0286800768</internalNodes>
          <leafValues>0.396532297 -0.0363940559</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.079656437</internalNodes>
          <leafValues>-0.0999704152 0.160735935</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.00059153873</internalNodes>
          <leafValues>0.108725488 -0.139865577</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.0135467127</internalNodes>
          <leafValues>-0.0701048002 0.222248122</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.00218161405</internalNodes>
          <leafValues>0.116276883 -0.136985064</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0662591904</internalNodes>
          <leafValues>-0.986290991 0.0148892859</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0047751856</internalNodes>
          <leafValues>0.218837038 -0.0746843517</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.119675443</internalNodes>
          <leafValues>0.029564729 -0.513308644</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.016824048</internalNodes>
          <leafValues>0.0449853651 -0.332571357</leafValues></_>
        <_>
          <internalNodes>0 -1 752 0.0328187495</internalNodes>
          <leafValues>0.033025831 -0.458896726</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.0509063751</internalNodes>
          <leafValues>-0.423948735 0.0326643623</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.0160916783</internalNodes>
          <leafValues>-0.048458036 0.280961812</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.00471052527</internalNodes>
          <leafValues>0.0857446268 -0.187925592</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.00240716478</internalNodes>
          <leafValues>0.168056712 -0.0839791894</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.111892678</internalNodes>
          <leafValues>-0.309424251 0.0492638536</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.0821741596</internalNodes>
          <leafValues>0.2701599 -0.0634978116</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.00350828562</internalNodes>
          <leafValues>0.414157838 -0.0300599169</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.00308003835</internalNodes>
          <leafValues>-0.0924870446 0.145162076</leafValues></_>
        <_>
          <internalNodes>0 -1 761 0.00953340717</internalNodes>
          <leafValues>0.0385730006 -0.374733299</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.00533849653</internalNodes>
          <leafValues>0.0241526309 -0.525687277</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.00223652227</internalNodes>
          <leafValues>-0.398808956 0.0313808471</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.0437506437</internalNodes>
          <leafValues>-0.457370758 0.0273065753</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.00377834635</internalNodes>
          <leafValues>0.168970406 -0.0801629871</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0142515339</internalNodes>
          <leafValues>0.226849779 -0.0575110763</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.00762946671</internalNodes>
          <leafValues>-0.110174961 0.140751183</leafValues></_>
        <_>
          <internalNodes>0 -1 768 0.00120715634</internalNodes>
          <leafValues>-0.0734057873 0.167841971</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.00446731038</internalNodes>
          <leafValues>-0.0776641443 0.17902118</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.0110417837</internalNodes>
          <leafValues>0.0897695646 -0.1533176</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.116899088</internalNodes>
          <leafValues>-0.0871547386 0.155399367</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.0068798014</internalNodes>
          <leafValues>0.108000971 -0.135166243</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.0520160571</internalNodes>
          <leafValues>-0.708984673 0.0187763795</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0447247326</internalNodes>
          <leafValues>-0.0307360236 0.452416927</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.0618129298</internalNodes>
          <leafValues>-0.22630617 0.0547068007</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.110774413</internalNodes>
          <leafValues>-0.493712276 0.0246826857</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0176378898</internalNodes>
          <leafValues>-0.24319002 0.0474657118</leafValues></_>
        <_>
          <internalNodes>0 -1 778 0.316786349</internalNodes>
          <leafValues>-0.0199334249 0.69607693</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.0319629163</internalNodes>
          <leafValues>0.0705342591 -0.204064772</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.034645617</internalNodes>
          <leafValues>-0.80347991 0.0141511085</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.63873482</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 781 -0.180404007</internalNodes>
          <leafValues>0.450849593 -0.415700436</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.0654014349</internalNodes>
          <leafValues>0.353951395 -0.279336154</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.00948491599</internalNodes>
          <leafValues>-0.422146618 0.187803045</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.026529476</internalNodes>
          <leafValues>0.225336358 -0.23586902</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.00191331026</internalNodes>
          <leafValues>0.154257521 -0.302650213</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.173752412</internalNodes>
          <leafValues>0.281373262 -0.170816824</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.0380750485</internalNodes>
          <leafValues>0.653854609 -0.0450894125</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.161814392</internalNodes>
          <leafValues>-0.41707319 0.0916000158</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.00434281304</internalNodes>
          <leafValues>-0.106989458 0.254903764</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.00774885807</internalNodes>
          <leafValues>-0.0806914419 0.261141926</leafValues></_>
        <_>
          <internalNodes>0 -1 791 0.00462905224</internalNodes>
          <leafValues>-0.232693449 0.095863007</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.0131018758</internalNodes>
          <leafValues>0.196255878 -0.110082783</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.256141365</internalNodes>
          <leafValues>-0.532545269 0.0385333002</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.00479424698</internalNodes>
          <leafValues>0.250317752 -0.0767324045</leafValues></_>
        <_>
          <internalNodes>0 -1 795 0.00342591712</internalNodes>
          <leafValues>-0.121184483 0.182897136</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.219322264</internalNodes>
          <leafValues>0.174403191 -0.122318916</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.0427801162</internalNodes>
          <leafValues>0.0389702506 -0.524496913</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.00234710844</internalNodes>
          <leafValues>-0.0453725159 0.456804425</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.0693992376</internalNodes>
          <leafValues>0.0405470505 -0.484693199</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.101349056</internalNodes>
          <leafValues>-0.24200958 0.0740873218</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.019723909</internalNodes>
          <leafValues>0.0566421449 -0.312593043</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.0174228586</internalNodes>
          <leafValues>-0.0707995594 0.261543006</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.00355027104</internalNodes>
          <leafValues>-0.144789532 0.126330599</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.016038049</internalNodes>
          <leafValues>0.256022215 -0.0710114762</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.00757818483</internalNodes>
          <leafValues>-0.0472583771 0.371515334</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.00277055334</internalNodes>
          <leafValues>0.0946858004 -0.184650332</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.0232663564</internalNodes>
          <leafValues>-0.0296852775 0.563731432</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0222712792</internalNodes>
          <leafValues>-0.394509733 0.047227107</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.0463767163</internalNodes>
          <leafValues>0.0459172018 -0.348923743</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.00246383203</internalNodes>
          <leafValues>0.100953132 -0.146645278</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.110276245</internalNodes>
          <leafValues>0.05746812 -0.255141407</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.185909241</internalNodes>
          <leafValues>-0.0395172648 0.373196363</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.0765303969</internalNodes>
          <leafValues>-0.632014632 0.0261506252</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.00396226253</internalNodes>
          <leafValues>-0.118696891 0.151768357</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.142054617</internalNodes>
          <leafValues>-0.696536958 0.0215576813</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0118091637</internalNodes>
          <leafValues>-0.589773417 0.0224543381</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.0098120328</internalNodes>
          <leafValues>0.299773782 -0.0486827604</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.0279462636</internalNodes>
          <leafValues>0.0229906607 -0.637040019</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.000353712647</internalNodes>
          <leafValues>0.119830675 -0.129872009</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.11109475</internalNodes>
          <leafValues>-0.04789868 0.329086632</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.026135724</internalNodes>
          <leafValues>-0.449254572 0.0336180218</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.104321688</internalNodes>
          <leafValues>-0.0864928812 0.172731712</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.00757983886</internalNodes>
          <leafValues>0.101737 -0.221929669</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.0800815523</internalNodes>
          <leafValues>-0.0292290859 0.497404009</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.0128211444</internalNodes>
          <leafValues>0.17697826 -0.081686601</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.00520572904</internalNodes>
          <leafValues>-0.0881993771 0.175631151</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00627564732</internalNodes>
          <leafValues>0.0276198238 -0.528151512</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.0151535748</internalNodes>
          <leafValues>0.0550724976 -0.244321018</leafValues></_>
        <_>
          <internalNodes>0 -1 829 0.0171474218</internalNodes>
          <leafValues>-0.111022443 0.125320256</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.280698478</internalNodes>
          <leafValues>-0.401317716 0.0346113853</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.0715342909</internalNodes>
          <leafValues>-0.742756605 0.0164744463</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.324028313</internalNodes>
          <leafValues>-0.457259327 0.0264402442</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.0105101187</internalNodes>
          <leafValues>0.169420645 -0.0891404375</leafValues></_>
        <_>
          <internalNodes>0 -1 834 0.0626690611</internalNodes>
          <leafValues>0.0621498302 -0.276375443</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.0045286119</internalNodes>
          <leafValues>0.163544163 -0.133306399</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.00268330052</internalNodes>
          <leafValues>0.14593029 -0.0926093757</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.00629483536</internalNodes>
          <leafValues>0.0413411036 -0.368867666</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.01462337</internalNodes>
          <leafValues>0.185252324 -0.0783280954</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.102310129</internalNodes>
          <leafValues>-0.799629629 0.0183971729</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.123786479</internalNodes>
          <leafValues>-0.510824978 0.022385316</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.00218964461</internalNodes>
          <leafValues>0.0250357129 -0.490598977</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.000551760371</internalNodes>
          <leafValues>0.108051866 -0.120644897</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.0199183878</internalNodes>
          <leafValues>-0.0538549088 0.264118969</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.0111685488</internalNodes>
          <leafValues>-0.449854046 0.0333828069</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.308696568</internalNodes>
          <leafValues>-0.8707968 0.0135348812</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.225868315</internalNodes>
          <leafValues>-0.459744394 0.0247882307</leafValues></_>
        <_>
          <internalNodes>0 -1 847 0.0420717597</internalNodes>
          <leafValues>0.0127082141 -0.878338099</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.0220455155</internalNodes>
          <leafValues>-0.552720487 0.0197965018</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0491405651</internalNodes>
          <leafValues>0.461946398 -0.0304527022</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.0175510533</internalNodes>
          <leafValues>-0.834283233 0.0183437467</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0336317271</internalNodes>
          <leafValues>-0.397010744 0.0265379902</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.00724198949</internalNodes>
          <leafValues>0.310163468 -0.0446434692</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.00732678967</internalNodes>
          <leafValues>-0.482405514 0.0261575114</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.201086074</internalNodes>
          <leafValues>0.0103113111 -0.967714131</leafValues></_>
        <_>
          <internalNodes>0 -1 855 0.00925702043</internalNodes>
          <leafValues>0.0496467724 -0.218026415</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.0598852634</internalNodes>
          <leafValues>-0.200353667 0.0598712675</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.591692209</internalNodes>
          <leafValues>0.790337265 -0.0161090046</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.329642355</internalNodes>
          <leafValues>0.185697556 -0.0654850379</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.0749119967</internalNodes>
          <leafValues>0.0476451479 -0.342324346</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.0762661323</internalNodes>
          <leafValues>-0.0692289323 0.230251461</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.68382835</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 861 -0.115332946</internalNodes>
          <leafValues>0.390558451 -0.539039314</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.12083742</internalNodes>
          <leafValues>0.331988305 -0.234767914</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.0154117253</internalNodes>
          <leafValues>-0.337487489 0.193462133</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.00261325529</internalNodes>
          <leafValues>0.144847289 -0.351613581</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.00131434062</internalNodes>
          <leafValues>-0.294011891 0.149903044</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.00257064961</internalNodes>
          <leafValues>0.439971447 -0.0965447947</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.00739937369</internalNodes>
          <leafValues>0.351444274 -0.10650938</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -1.3005724</internalNodes>
          <leafValues>0.268069029 -0.102687672</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.012189921</internalNodes>
          <leafValues>0.295897454 -0.108748578</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.00224378053</internalNodes>
          <leafValues>0.239866629 -0.135170117</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.015609609</internalNodes>
          <leafValues>0.294770241 -0.0894089043</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.00915189181</internalNodes>
          <leafValues>0.42195341 -0.0621798262</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.00334842131</internalNodes>
          <leafValues>0.171676502 -0.13382937</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.000813830702</internalNodes>
          <leafValues>0.25245592 -0.0885425583</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.16000104</internalNodes>
          <leafValues>-0.0252380967 0.804371655</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.00203870237</internalNodes>
          <leafValues>-0.0531976819 0.374384284</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.0144834751</internalNodes>
          <leafValues>-0.0896259546 0.220436379</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0280685686</internalNodes>
          <leafValues>0.226501107 -0.115474634</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.0383432731</internalNodes>
          <leafValues>-0.0567763969 0.393349528</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.0846926719</internalNodes>
          <leafValues>0.0528042912 -0.431927502</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.115107119</internalNodes>
          <leafValues>0.0647599697 -0.334383011</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.00145106274</internalNodes>
          <leafValues>0.152717069 -0.122992799</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.00155134941</internalNodes>
          <leafValues>0.1106297 -0.186848447</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.0843333304</internalNodes>
          <leafValues>-0.0447431505 0.515004456</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.000987850712</internalNodes>
          <leafValues>0.119894259 -0.148928165</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.0032825761</internalNodes>
          <leafValues>-0.127564624 0.128060058</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.0048489715</internalNodes>
          <leafValues>-0.0872245058 0.186681226</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.30815798</internalNodes>
          <leafValues>-0.704556406 0.0239693541</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.00368282618</internalNodes>
          <leafValues>0.0423520021 -0.363176256</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.100837722</internalNodes>
          <leafValues>-0.548402488 0.0304444749</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.00662067113</internalNodes>
          <leafValues>0.200610131 -0.0890773013</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.0367136747</internalNodes>
          <leafValues>-0.0502116978 0.371848941</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.00204028375</internalNodes>
          <leafValues>0.0352506042 -0.557995796</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.0204716995</internalNodes>
          <leafValues>-0.565949559 0.0269938819</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.0395781621</internalNodes>
          <leafValues>-0.0566743538 0.286345184</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0487266108</internalNodes>
          <leafValues>-0.458677232 0.0363882743</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.00406138785</internalNodes>
          <leafValues>-0.0667318404 0.219058737</leafValues></_>
        <_>
          <internalNodes>0 -1 898 0.0318038091</internalNodes>
          <leafValues>0.0480517372 -0.329915255</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.00383916358</internalNodes>
          <leafValues>0.255347908 -0.0591105968</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.00953375921</internalNodes>
          <leafValues>-0.650957346 0.0234850273</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.142143756</internalNodes>
          <leafValues>0.0550430901 -0.246765405</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.00176295592</internalNodes>
          <leafValues>-0.0866545662 0.18783167</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.0240610652</internalNodes>
          <leafValues>-0.437936544 0.0347119756</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.022520721</internalNodes>
          <leafValues>-0.0702048242 0.227271125</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.00124528271</internalNodes>
          <leafValues>0.107527465 -0.139012054</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.045282796</internalNodes>
          <leafValues>-0.0281747635 0.523348987</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.00194015179</internalNodes>
          <leafValues>0.141326085 -0.107911013</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.0927389413</internalNodes>
          <leafValues>0.030233603 -0.544808626</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.102974385</internalNodes>
          <leafValues>-0.510310411 0.0264793597</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.0182706211</internalNodes>
          <leafValues>0.0164816398 -0.821345448</leafValues></_>
        <_>
          <internalNodes>0 -1 911 0.000807298406</internalNodes>
          <leafValues>0.0388362966 -0.353539139</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.0277960598</internalNodes>
          <leafValues>-0.0436480753 0.372289389</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.00173374941</internalNodes>
          <leafValues>0.0686882585 -0.247363716</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.00461137714</internalNodes>
          <leafValues>-0.0858431235 0.190875441</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.0017704427</internalNodes>
          <leafValues>0.162763178 -0.102736853</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.0926187411</internalNodes>
          <leafValues>0.0306154862 -0.544922411</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.0235351734</internalNodes>
          <leafValues>0.414136291 -0.0416058376</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.00041723816</internalNodes>
          <leafValues>-0.107539997 0.144936696</leafValues></_>
        <_>
          <internalNodes>0 -1 919 0.00332185556</internalNodes>
          <leafValues>-0.0842405036 0.172587186</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.00722610857</internalNodes>
          <leafValues>0.0323986225 -0.46089527</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.00631285924</internalNodes>
          <leafValues>-0.919972181 0.0128520187</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.0131658018</internalNodes>
          <leafValues>0.0312458947 -0.393615067</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0138699086</internalNodes>
          <leafValues>0.0329866335 -0.417742401</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.0603217855</internalNodes>
          <leafValues>-0.331510812 0.0405686013</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.00242931442</internalNodes>
          <leafValues>0.123895898 -0.115172707</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.000789659098</internalNodes>
          <leafValues>0.166024998 -0.0861674547</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.00763805117</internalNodes>
          <leafValues>0.151465282 -0.0904861465</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.0698112398</internalNodes>
          <leafValues>-0.0374916643 0.446161866</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.00751836412</internalNodes>
          <leafValues>0.204348668 -0.0690931007</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.0215125307</internalNodes>
          <leafValues>-0.514852822 0.0287305601</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.000847955467</internalNodes>
          <leafValues>-0.222888902 0.0708320811</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.00489042047</internalNodes>
          <leafValues>0.0507438295 -0.288063258</leafValues></_>
        <_>
          <internalNodes>0 -1 933 -0.0573318675</internalNodes>
          <leafValues>-0.265022814 0.0572634712</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.00185650075</internalNodes>
          <leafValues>0.116902202 -0.148802057</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.00814999267</internalNodes>
          <leafValues>0.0193471443 -0.688704252</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0909475163</internalNodes>
          <leafValues>0.048239734 -0.26501134</leafValues></_>
        <_>
          <internalNodes>0 -1 937 0.0101906452</internalNodes>
          <leafValues>0.0336043537 -0.394582361</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.00546571333</internalNodes>
          <leafValues>-0.379130602 0.0348020196</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.0213145111</internalNodes>
          <leafValues>-0.416808367 0.0359579958</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.00152584957</internalNodes>
          <leafValues>0.0968854278 -0.155853912</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.73811591</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 941 -0.657603383</internalNodes>
          <leafValues>0.329383314 -0.460461318</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0230504796</internalNodes>
          <leafValues>0.24338232 -0.348749548</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0103941783</internalNodes>
          <leafValues>0.165278181 -0.40367651</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.0382059142</internalNodes>
          <leafValues>0.402249455 -0.148884237</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.00190721545</internalNodes>
          <leafValues>-0.29835397 0.141340509</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.0269891657</internalNodes>
          <leafValues>-0.190289974 0.186723307</leafValues></_>
        <_>
          <internalNodes>0 -1 947 0.0117667457</internalNodes>
          <leafValues>-0.0715681389 0.420552909</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.0236750674</internalNodes>
          <leafValues>-0.0853744149 0.388513118</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.0104478188</internalNodes>
          <leafValues>-0.0760084689 0.384667695</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.0154087283</internalNodes>
          <leafValues>-0.0766048208 0.327753067</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.311997175</internalNodes>
          <leafValues>0.635198534 -0.0376362167</leafValues></_>
        <_>
          <internalNodes>0 -1 952 0.0807339996</internalNodes>
          <leafValues>0.0525834225 -0.49716717</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.0693005472</internalNodes>
          <leafValues>-0.224454433 0.111479156</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.000975757022</internalNodes>
          <leafValues>0.196850657 -0.121130168</leafValues></_>
        <_>
          <internalNodes>0 -1 955 0.00389963738</internalNodes>
          <leafValues>-0.193362415 0.121878408</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.0156731755</internalNodes>
          <leafValues>-0.0551312342 0.456241757</leafValues></_>
        <_>
          <internalNodes>0 -1 957 0.00110738457</internalNodes>
          <leafValues>-0.0946685597 0.261422247</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0106875058</internalNodes>
          <leafValues>-0.491786808 0.0481559262</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.0148638543</internalNodes>
          <leafValues>-0.690656424 0.0272956919</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.0218285508</internalNodes>
          <leafValues>0.200159758 -0.118543968</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.310822785</internalNodes>
          <leafValues>-0.699799776 0.0335575864</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.00101404055</internalNodes>
          <leafValues>-0.106344268 0.193212733</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.0458373614</internalNodes>
          <leafValues>0.166679963 -0.145648167</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.0137964878</internalNodes>
          <leafValues>0.0801570788 -0.317162782</leafValues></_>
        <_>
          <internalNodes>0 -1 965 0.0474744141</internalNodes>
          <leafValues>0.035640575 -0.508364975</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0420300588</internalNodes>
          <leafValues>0.490772158 -0.0486509316</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.000863536261</internalNodes>
          <leafValues>-0.250966638 0.0833165273</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.0176687986</internalNodes>
          <leafValues>0.235010043 -0.0853692293</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.0006919601</internalNodes>
          <leafValues>-0.134095669 0.213246092</leafValues></_>
        <_>
          <internalNodes>0 -1 970 0.00704457704</internalNodes>
          <leafValues>-0.115556337 0.156629518</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.00132002565</internalNodes>
          <leafValues>-0.0677849278 0.30593574</leafValues></_>
        <_>
          <internalNodes>0 -1 972 -0.0669857711</internalNodes>
          <leafValues>-0.324451506 0.0563204773</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.179401129</internalNodes>
          <leafValues>0.037415456 -0.514319658</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.00781907421</internalNodes>
          <leafValues>-0.12312568 0.153005451</leafValues></_>
        <_>
          <internalNodes>0 -1 975 0.00472975336</internalNodes>
          <leafValues>0.0314348489 -0.516346931</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.440337539</internalNodes>
          <leafValues>0.832411349 -0.0230890829</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.00115972466</internalNodes>
          <leafValues>0.234052256 -0.0709293336</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.00385043118</internalNodes>
          <leafValues>0.123673491 -0.130260453</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.0657943413</internalNodes>
          <leafValues>0.0680899844 -0.299283624</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.0153064812</internalNodes>
          <leafValues>-0.230564609 0.0689354688</leafValues></_>
        <_>
          <internalNodes>0 -1 981 0.00134188449</internalNodes>
          <leafValues>-0.110471524 0.149370462</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.0021737793</internalNodes>
          <leafValues>0.354377091 -0.0466348231</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.367022276</internalNodes>
          <leafValues>0.231253326 -0.0820721388</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.00420188578</internalNodes>
          <leafValues>0.154987067 -0.102804899</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.00361298583</internalNodes>
          <leafValues>0.147871673 -0.113879941</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.0278344527</internalNodes>
          <leafValues>-0.0921474099 0.191030607</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.00130468956</internalNodes>
          <leafValues>-0.079065986 0.202588543</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.0264930874</internalNodes>
          <leafValues>0.052821856 -0.296877116</leafValues></_>
        <_>
          <internalNodes>0 -1 989 0.00129478658</internalNodes>
          <leafValues>-0.0874810517 0.198254257</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.00328671793</internalNodes>
          <leafValues>-0.09246777 0.182318881</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.00658789976</internalNodes>
          <leafValues>-0.0917917043 0.246218339</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.183517814</internalNodes>
          <leafValues>0.0400096551 -0.435710669</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.00431675278</internalNodes>
          <leafValues>0.204732195 -0.0872677118</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.0356980786</internalNodes>
          <leafValues>-0.266200066 0.0629901886</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.00229712809</internalNodes>
          <leafValues>0.165552825 -0.101500325</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.135757312</internalNodes>
          <leafValues>-0.739916146 0.0207339488</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.0026352494</internalNodes>
          <leafValues>-0.360643417 0.0399802066</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.00374311232</internalNodes>
          <leafValues>0.157244012 -0.0993900001</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.00332895992</internalNodes>
          <leafValues>0.205650926 -0.0772494227</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0981866866</internalNodes>
          <leafValues>-0.680638194 0.0248701368</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 0.00174317439</internalNodes>
          <leafValues>0.0409152359 -0.337483704</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0249596238</internalNodes>
          <leafValues>0.0486514606 -0.310554117</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 0.0351249911</internalNodes>
          <leafValues>0.023416616 -0.567035079</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.000508165918</internalNodes>
          <leafValues>0.163358271 -0.0893652737</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.00469928607</internalNodes>
          <leafValues>0.0211674832 -0.679732621</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 0.0018702395</internalNodes>
          <leafValues>-0.0925474316 0.150005952</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.00998433121</internalNodes>
          <leafValues>-0.0808850303 0.257249266</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.00552507211</internalNodes>
          <leafValues>0.105591774 -0.135782257</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.297852933</internalNodes>
          <leafValues>-0.307511747 0.0575407259</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.00124929799</internalNodes>
          <leafValues>-0.126450285 0.11481788</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.0341868252</internalNodes>
          <leafValues>0.204088002 -0.0800977126</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.0801729262</internalNodes>
          <leafValues>-0.165628925 0.112612322</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.200229421</internalNodes>
          <leafValues>-0.0181652009 0.82499516</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.00834072754</internalNodes>
          <leafValues>0.0532616973 -0.357881308</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.10858085</internalNodes>
          <leafValues>-0.553597033 0.0252156593</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.400323808</internalNodes>
          <leafValues>-0.590995073 0.0206935722</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.00218848744</internalNodes>
          <leafValues>0.0295964051 -0.441098511</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.00128053827</internalNodes>
          <leafValues>-0.136464 0.10541936</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.0489635319</internalNodes>
          <leafValues>-0.404692471 0.0358352996</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.376019955</internalNodes>
          <leafValues>0.294068545 -0.0577221736</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.68538988</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1021 -0.855247736</internalNodes>
          <leafValues>0.371262401 -0.415683478</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.139048606</internalNodes>
          <leafValues>0.407505214 -0.201094016</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 -0.00324261235</internalNodes>
          <leafValues>0.200510383 -0.318523586</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.00753681269</internalNodes>
          <leafValues>0.126298457 -0.391308188</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.173113227</internalNodes>
          <leafValues>0.238286719 -0.181139097</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.00823595561</internalNodes>
          <leafValues>0.142087087 -0.273949862</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.0397124514</internalNodes>
          <leafValues>0.484881401 -0.0727232546</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.113489829</internalNodes>
          <leafValues>-0.551263154 0.063967146</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.00707562501</internalNodes>
          <leafValues>-0.133138776 0.222176239</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.00356423017</internalNodes>
          <leafValues>-0.111005291 0.267821431</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 0.00224817824</internalNodes>
          <leafValues>-0.0771164149 0.354885429</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.0719283447</internalNodes>
          <leafValues>-0.316273779 0.0876102373</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 0.00252716942</internalNodes>
          <leafValues>-0.1990612 0.129415408</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.00108168204</internalNodes>
          <leafValues>0.213238209 -0.113970779</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 -0.00122418918</internalNodes>
          <leafValues>0.187141106 -0.124075383</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.185180873</internalNodes>
          <leafValues>0.387884498 -0.0647449121</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 -0.0284397919</internalNodes>
          <leafValues>-0.638232052 0.041079808</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.0308637209</internalNodes>
          <leafValues>-0.0674854964 0.360396236</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 0.0797041059</internalNodes>
          <leafValues>0.0573348999 -0.445099086</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 0.00664006639</internalNodes>
          <leafValues>-0.0677896142 0.329986334</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.0784123689</internalNodes>
          <leafValues>0.0273004193 -0.808555245</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.0305934902</internalNodes>
          <leafValues>0.230849579 -0.0947391391</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 -0.00796497986</internalNodes>
          <leafValues>-0.490491897 0.0417518876</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 0.00363268727</internalNodes>
          <leafValues>-0.0595836565 0.342653066</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.000470069586</internalNodes>
          <leafValues>0.213531688 -0.0918078944</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.0224639475</internalNodes>
          <leafValues>-0.246250197 0.0863734186</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.10976693</internalNodes>
          <leafValues>0.0495402887 -0.396741062</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 0.127185792</internalNodes>
          <leafValues>0.059156552 -0.30645141</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.0214651544</internalNodes>
          <leafValues>0.34311837 -0.0672735497</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.00945281982</internalNodes>
          <leafValues>0.180331796 -0.125355333</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.0171547495</internalNodes>
          <leafValues>-0.492217362 0.0408112146</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 -0.0732544586</internalNodes>
          <leafValues>-0.679969966 0.0214032568</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.0313834883</internalNodes>
          <leafValues>0.0771573111 -0.225563556</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 0.0841846913</internalNodes>
          <leafValues>0.0330886245 -0.502972305</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.0444879085</internalNodes>
          <leafValues>0.0577272028 -0.297293484</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 0.0102339089</internalNodes>
          <leafValues>0.0313170813 -0.545890152</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 0.0269429814</internalNodes>
          <leafValues>-0.0379130095 0.508742154</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.00962969847</internalNodes>
          <leafValues>-0.298631489 0.0605277419</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 -0.304174721</internalNodes>
          <leafValues>-0.798657238 0.0202901307</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.0667968541</internalNodes>
          <leafValues>-0.540019274 0.0279241782</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.0200114734</internalNodes>
          <leafValues>0.0301616043 -0.54851985</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.00363646075</internalNodes>
          <leafValues>0.246900126 -0.0878749564</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 -0.000966651423</internalNodes>
          <leafValues>0.166507736 -0.10260725</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.187383145</internalNodes>
          <leafValues>0.0310851391 -0.522013903</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 -0.0184201524</internalNodes>
          <leafValues>0.129855707 -0.128776968</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.0372130908</internalNodes>
          <leafValues>0.659245312 -0.0259971395</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.104002006</internalNodes>
          <leafValues>0.0377301872 -0.479322433</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -1.18345642</internalNodes>
          <leafValues>0.512039244 -0.0343670957</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.00229830621</internalNodes>
          <leafValues>0.174977273 -0.100728363</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.00129738357</internalNodes>
          <leafValues>0.169135526 -0.099621594</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.439605176</internalNodes>
          <leafValues>-0.537659645 0.0321251638</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 0.0241557788</internalNodes>
          <leafValues>0.0415579341 -0.366904229</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.00934639573</internalNodes>
          <leafValues>-0.0438723341 0.45195809</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 -0.00862698536</internalNodes>
          <leafValues>-0.758165598 0.0229343195</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.0300132744</internalNodes>
          <leafValues>-0.487041295 0.0285292584</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 0.00246030465</internalNodes>
          <leafValues>0.0257684477 -0.599226356</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.00131392654</internalNodes>
          <leafValues>0.179428264 -0.0880577564</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.000714750204</internalNodes>
          <leafValues>-0.109601133 0.165918276</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.227664232</internalNodes>
          <leafValues>0.703134 -0.0213746503</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.100253358</internalNodes>
          <leafValues>0.0393838622 -0.448593646</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.00349928369</internalNodes>
          <leafValues>0.0297961775 -0.466563195</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.219528794</internalNodes>
          <leafValues>-0.0193781387 0.850809693</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 0.0682586432</internalNodes>
          <leafValues>0.0248328019 -0.706869602</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.0010422559</internalNodes>
          <leafValues>0.217682436 -0.0661235154</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -0.000641430262</internalNodes>
          <leafValues>0.0921281129 -0.164999709</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.00280544348</internalNodes>
          <leafValues>-0.0566901043 0.340018004</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 -0.136902437</internalNodes>
          <leafValues>-0.581198573 0.0292771533</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 -0.129199132</internalNodes>
          <leafValues>-0.626246929 0.017525468</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.00401392393</internalNodes>
          <leafValues>0.0222444963 -0.513656735</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.0428732783</internalNodes>
          <leafValues>-0.0402427614 0.385589331</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 -0.000925608445</internalNodes>
          <leafValues>0.174680158 -0.0787139237</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.0562191978</internalNodes>
          <leafValues>-0.602506995 0.0227214936</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.113914616</internalNodes>
          <leafValues>0.307554632 -0.0489385687</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.00380301848</internalNodes>
          <leafValues>-0.12075159 0.132965878</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.0132234935</internalNodes>
          <leafValues>0.142885387 -0.114408858</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.01707053</internalNodes>
          <leafValues>-0.456327081 0.0353188701</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.0175945014</internalNodes>
          <leafValues>-0.750741005 0.0178118981</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.119970217</internalNodes>
          <leafValues>-0.0227897838 0.751923144</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.217992067</internalNodes>
          <leafValues>-0.674411535 0.0237655211</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.159912258</internalNodes>
          <leafValues>-0.484204888 0.0254931282</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 1 6 -1.0</_><_>7 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 9 -1.0</_><_>8 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 2 -1.0</_><_>8 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 8 -1.0</_><_>11 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 4 3 -1.0</_><_>3 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 9 -1.0</_><_>5 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 13 6 -1.0</_><_>3 2 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 4 2 -1.0</_><_>7 9 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 5 3 -1.0</_><_>4 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>4 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 3 -1.0</_><_>4 7 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 15 -1.0</_><_>0 5 14 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 11 3 -1.0</_><_>4 9 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 3 12 -1.0</_><_>8 3 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 6 -1.0</_><_>14 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 8 7 -1.0</_><_>4 4 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 1 15 -1.0</_><_>8 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 5 -1.0</_><_>0 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 8 3 -1.0</_><_>8 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 3 -1.0</_><_>5 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 3 -1.0</_><_>5 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 8 -1.0</_><_>2 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 4 3 -1.0</_><_>9 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 1 2 -1.0</_><_>6 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 1 2 -1.0</_><_>6 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 14 10 -1.0</_><_>2 5 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 2 -1.0</_><_>8 9 1 1 2.0</_><_>9 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 6 -1.0</_><_>12 2 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 5 -1.0</_><_>3 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 9 -1.0</_><_>7 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>5 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 2 -1.0</_><_>4 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 1 6 -1.0</_><_>3 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 3 -1.0</_><_>1 7 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 3 -1.0</_><_>4 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 5 2 -1.0</_><_>7 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 1 6 -1.0</_><_>7 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 8 6 -1.0</_><_>7 1 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 3 -1.0</_><_>1 9 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 1 12 -1.0</_><_>10 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 3 2 -1.0</_><_>11 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 2 -1.0</_><_>2 0 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 11 3 -1.0</_><_>1 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 9 -1.0</_><_>0 2 3 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 2 -1.0</_><_>3 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 11 6 -1.0</_><_>1 2 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 2 -1.0</_><_>3 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 10 2 -1.0</_><_>1 8 5 1 2.0</_><_>6 9 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 9 -1.0</_><_>2 2 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 9 -1.0</_><_>12 4 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 2 -1.0</_><_>7 6 4 1 2.0</_><_>11 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 1 8 -1.0</_><_>11 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 5 10 -1.0</_><_>9 4 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 9 -1.0</_><_>6 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 2 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 2 -1.0</_><_>1 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 8 -1.0</_><_>12 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 3 -1.0</_><_>9 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 3 -1.0</_><_>8 10 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 5 -1.0</_><_>2 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 2 2 -1.0</_><_>7 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 2 -1.0</_><_>4 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 8 -1.0</_><_>4 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 5 3 -1.0</_><_>7 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 13 -1.0</_><_>12 1 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 11 3 -1.0</_><_>4 4 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 6 12 -1.0</_><_>4 1 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 4 -1.0</_><_>7 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 3 -1.0</_><_>4 6 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 5 3 -1.0</_><_>10 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 15 -1.0</_><_>1 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 4 6 -1.0</_><_>6 2 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 15 2 -1.0</_><_>1 1 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 4 -1.0</_><_>3 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 6 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 9 -1.0</_><_>6 6 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 3 -1.0</_><_>7 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 7 -1.0</_><_>2 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 3 -1.0</_><_>5 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 7 -1.0</_><_>0 7 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 10 6 -1.0</_><_>2 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 2 -1.0</_><_>10 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 9 2 -1.0</_><_>7 9 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 14 -1.0</_><_>12 0 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 10 3 -1.0</_><_>6 13 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 3 -1.0</_><_>8 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>0 4 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 4 -1.0</_><_>3 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 4 -1.0</_><_>2 12 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 1 12 -1.0</_><_>5 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 1 -1.0</_><_>0 2 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 4 2 -1.0</_><_>4 6 2 1 2.0</_><_>6 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 12 2 -1.0</_><_>1 0 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 12 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 2 -1.0</_><_>7 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 12 12 -1.0</_><_>5 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 7 -1.0</_><_>14 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>1 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 3 -1.0</_><_>1 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 3 12 -1.0</_><_>9 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 7 3 -1.0</_><_>7 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 4 -1.0</_><_>3 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 2 8 -1.0</_><_>6 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 10 -1.0</_><_>4 4 6 5 2.0</_><_>10 9 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 9 12 -1.0</_><_>3 8 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 9 -1.0</_><_>12 7 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 10 -1.0</_><_>2 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 2 -1.0</_><_>6 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 11 6 -1.0</_><_>5 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 10 -1.0</_><_>12 2 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 15 -1.0</_><_>14 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 11 2 -1.0</_><_>4 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 3 -1.0</_><_>4 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>4 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 3 2 -1.0</_><_>3 14 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 4 8 -1.0</_><_>7 4 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 5 3 -1.0</_><_>7 10 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 5 -1.0</_><_>1 6 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 12 -1.0</_><_>0 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 12 -1.0</_><_>2 4 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 4 2 -1.0</_><_>5 10 2 1 2.0</_><_>7 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 6 -1.0</_><_>8 4 4 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 4 -1.0</_><_>0 7 6 2 2.0</_><_>6 9 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 3 -1.0</_><_>10 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 6 -1.0</_><_>11 3 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 6 -1.0</_><_>12 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 10 2 -1.0</_><_>6 0 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 1 4 -1.0</_><_>5 1 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 5 2 -1.0</_><_>0 2 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 2 -1.0</_><_>2 6 2 1 2.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 2 -1.0</_><_>6 2 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 2 -1.0</_><_>2 6 2 1 2.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 11 3 -1.0</_><_>5 8 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 1 6 -1.0</_><_>11 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 10 -1.0</_><_>3 1 5 5 2.0</_><_>8 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 2 -1.0</_><_>7 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 7 -1.0</_><_>12 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 5 3 -1.0</_><_>4 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 4 -1.0</_><_>0 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>5 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 14 2 -1.0</_><_>1 13 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 2 -1.0</_><_>5 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 9 -1.0</_><_>1 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 3 -1.0</_><_>11 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 10 14 -1.0</_><_>0 2 10 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 2 -1.0</_><_>7 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 6 -1.0</_><_>5 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 2 -1.0</_><_>10 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 2 -1.0</_><_>10 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 8 4 -1.0</_><_>1 4 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 3 -1.0</_><_>3 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 14 6 -1.0</_><_>0 5 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 2 3 -1.0</_><_>0 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 1 -1.0</_><_>0 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 6 -1.0</_><_>5 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 9 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 10 -1.0</_><_>4 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 7 2 -1.0</_><_>5 9 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 6 -1.0</_><_>6 10 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 7 6 -1.0</_><_>7 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>10 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 3 -1.0</_><_>0 2 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 9 -1.0</_><_>0 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 10 -1.0</_><_>1 6 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 8 -1.0</_><_>13 4 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 3 3 -1.0</_><_>1 13 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 7 3 -1.0</_><_>5 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 2 -1.0</_><_>9 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>0 4 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 14 2 -1.0</_><_>2 14 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 10 8 -1.0</_><_>6 8 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 6 4 -1.0</_><_>3 9 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 9 6 -1.0</_><_>7 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 8 3 2.0</_><_>8 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>6 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 6 -1.0</_><_>5 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 3 -1.0</_><_>5 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 2 -1.0</_><_>0 6 3 1 2.0</_><_>3 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 11 -1.0</_><_>2 0 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 2 2 -1.0</_><_>13 12 1 1 2.0</_><_>14 13 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 8 -1.0</_><_>13 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 11 -1.0</_><_>0 4 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 8 -1.0</_><_>6 7 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 8 -1.0</_><_>12 1 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 8 3 -1.0</_><_>2 7 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 1 4 -1.0</_><_>2 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 4 6 -1.0</_><_>6 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 6 2 -1.0</_><_>1 13 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 6 -1.0</_><_>0 9 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 3 -1.0</_><_>12 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 1 4 -1.0</_><_>9 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 2 -1.0</_><_>9 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 2 -1.0</_><_>9 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 1 10 -1.0</_><_>2 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 15 -1.0</_><_>1 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 2 -1.0</_><_>3 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 2 -1.0</_><_>3 9 4 1 2.0</_><_>7 10 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 6 -1.0</_><_>3 2 1 3 2.0</_><_>4 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 3 -1.0</_><_>13 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 1 3 -1.0</_><_>6 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>10 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 4 2 -1.0</_><_>3 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>10 5 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 12 -1.0</_><_>5 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 5 15 -1.0</_><_>5 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 2 4 -1.0</_><_>6 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 12 3 3 -1.0</_><_>14 12 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 7 6 -1.0</_><_>9 4 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 6 1 -1.0</_><_>3 11 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 4 -1.0</_><_>0 9 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 12 7 -1.0</_><_>8 3 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 11 6 3 -1.0</_><_>11 11 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 2 1 -1.0</_><_>4 14 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 3 -1.0</_><_>13 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 16 3 -1.0</_><_>0 13 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 6 -1.0</_><_>2 2 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 3 6 -1.0</_><_>13 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 12 -1.0</_><_>6 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 1 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 6 -1.0</_><_>3 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 6 -1.0</_><_>5 9 1 3 2.0</_><_>6 12 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 1 -1.0</_><_>14 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 6 3 -1.0</_><_>1 14 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 6 -1.0</_><_>1 4 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 13 2 -1.0</_><_>1 2 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 9 -1.0</_><_>0 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 15 -1.0</_><_>11 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>10 5 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 8 -1.0</_><_>1 5 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 9 -1.0</_><_>11 10 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 13 -1.0</_><_>4 1 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 6 -1.0</_><_>0 9 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>6 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 6 -1.0</_><_>7 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 7 -1.0</_><_>14 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 10 8 -1.0</_><_>6 3 5 4 2.0</_><_>11 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 2 -1.0</_><_>5 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 2 -1.0</_><_>5 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 7 -1.0</_><_>12 3 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 4 2 -1.0</_><_>2 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 9 -1.0</_><_>15 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 5 3 -1.0</_><_>1 1 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 6 -1.0</_><_>7 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 14 10 -1.0</_><_>0 4 7 5 2.0</_><_>7 9 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 3 -1.0</_><_>6 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 3 2 -1.0</_><_>6 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 10 -1.0</_><_>0 0 2 5 2.0</_><_>2 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 2 3 -1.0</_><_>2 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 3 12 -1.0</_><_>3 2 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 14 -1.0</_><_>14 1 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 3 -1.0</_><_>7 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 5 3 -1.0</_><_>2 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 3 8 -1.0</_><_>9 2 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 4 6 -1.0</_><_>9 0 2 3 2.0</_><_>11 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 7 -1.0</_><_>10 5 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 13 6 3 -1.0</_><_>12 14 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 2 -1.0</_><_>10 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 4 -1.0</_><_>8 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 2 -1.0</_><_>3 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 12 -1.0</_><_>12 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 15 -1.0</_><_>14 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 4 -1.0</_><_>12 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 1 2 -1.0</_><_>13 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 8 -1.0</_><_>3 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 1 -1.0</_><_>8 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 4 1 -1.0</_><_>0 12 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 9 1 -1.0</_><_>3 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 4 6 -1.0</_><_>0 8 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 3 -1.0</_><_>13 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 6 -1.0</_><_>2 4 6 3 2.0</_><_>8 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 8 -1.0</_><_>1 7 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 9 6 -1.0</_><_>5 9 9 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 6 -1.0</_><_>2 8 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 14 4 -1.0</_><_>0 10 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 4 -1.0</_><_>5 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 2 4 -1.0</_><_>10 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 14 2 -1.0</_><_>1 2 7 1 2.0</_><_>8 3 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 11 6 -1.0</_><_>2 9 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>3 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 6 -1.0</_><_>2 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 9 6 -1.0</_><_>3 7 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 14 2 2 -1.0</_><_>5 14 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 3 3 -1.0</_><_>8 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 12 -1.0</_><_>12 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 3 -1.0</_><_>1 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 13 6 -1.0</_><_>0 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 8 2 -1.0</_><_>8 8 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 2 -1.0</_><_>9 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 10 -1.0</_><_>12 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 5 3 -1.0</_><_>2 2 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 15 -1.0</_><_>1 6 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 2 -1.0</_><_>3 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 8 -1.0</_><_>2 1 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 11 -1.0</_><_>12 3 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 2 -1.0</_><_>10 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 6 -1.0</_><_>5 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 6 -1.0</_><_>1 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 3 -1.0</_><_>3 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 2 -1.0</_><_>3 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 12 -1.0</_><_>0 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 15 -1.0</_><_>1 6 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 2 12 -1.0</_><_>8 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 3 -1.0</_><_>3 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 1 -1.0</_><_>10 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 10 4 -1.0</_><_>5 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 5 -1.0</_><_>5 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 8 4 -1.0</_><_>6 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 16 -1.0</_><_>1 0 1 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 3 -1.0</_><_>7 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 4 -1.0</_><_>6 2 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 12 10 -1.0</_><_>0 0 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 2 -1.0</_><_>0 3 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 14 10 2 -1.0</_><_>5 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 3 -1.0</_><_>5 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 3 -1.0</_><_>2 8 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 4 3 -1.0</_><_>9 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 3 2.0</_><_>8 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 3 -1.0</_><_>10 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 3 -1.0</_><_>10 1 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 7 6 -1.0</_><_>0 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 2 8 -1.0</_><_>4 3 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 5 15 -1.0</_><_>11 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 2 -1.0</_><_>10 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 10 -1.0</_><_>10 5 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 3 -1.0</_><_>11 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 10 12 -1.0</_><_>5 4 10 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>2 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 12 2 -1.0</_><_>4 13 6 1 2.0</_><_>10 14 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 3 -1.0</_><_>5 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 6 -1.0</_><_>2 7 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 2 -1.0</_><_>10 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 3 1 -1.0</_><_>7 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 13 3 -1.0</_><_>3 3 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 3 -1.0</_><_>11 2 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 12 -1.0</_><_>13 4 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 4 1 3 2.0</_><_>13 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 6 -1.0</_><_>12 4 1 3 2.0</_><_>13 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 4 -1.0</_><_>4 4 1 2 2.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 4 -1.0</_><_>14 1 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 4 -1.0</_><_>10 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 4 -1.0</_><_>4 4 1 2 2.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 3 12 -1.0</_><_>4 3 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 9 -1.0</_><_>3 2 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 9 4 -1.0</_><_>4 2 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 9 8 -1.0</_><_>7 8 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 4 2 -1.0</_><_>3 10 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 12 2 -1.0</_><_>3 9 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 2 -1.0</_><_>9 0 3 1 2.0</_><_>12 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 4 -1.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 3 -1.0</_><_>9 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 6 -1.0</_><_>7 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 1 -1.0</_><_>7 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 6 -1.0</_><_>6 8 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 6 2 -1.0</_><_>1 9 3 1 2.0</_><_>4 10 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 5 3 -1.0</_><_>11 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 10 -1.0</_><_>3 4 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 7 -1.0</_><_>0 5 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 5 12 -1.0</_><_>1 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 2 6 -1.0</_><_>13 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 7 3 -1.0</_><_>8 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 3 -1.0</_><_>7 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 10 6 -1.0</_><_>4 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 9 -1.0</_><_>5 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 2 2.0</_><_>8 9 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 10 3 6 -1.0</_><_>14 12 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 3 -1.0</_><_>10 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 3 -1.0</_><_>7 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 7 -1.0</_><_>11 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 10 -1.0</_><_>12 2 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 9 -1.0</_><_>5 8 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>12 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 11 4 -1.0</_><_>5 0 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 9 -1.0</_><_>4 1 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 4 2 -1.0</_><_>1 12 2 1 2.0</_><_>3 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 9 -1.0</_><_>11 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 3 2 -1.0</_><_>8 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 11 6 -1.0</_><_>1 10 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 9 -1.0</_><_>0 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 1 2.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 7 6 -1.0</_><_>2 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>13 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 3 -1.0</_><_>4 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 3 -1.0</_><_>15 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 2 -1.0</_><_>4 7 1 1 2.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 4 -1.0</_><_>3 9 5 2 2.0</_><_>8 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 5 4 -1.0</_><_>6 12 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 13 6 1 -1.0</_><_>7 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 3 -1.0</_><_>10 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>8 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 9 5 -1.0</_><_>9 0 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 5 10 -1.0</_><_>5 4 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 8 -1.0</_><_>1 7 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>0 7 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 1 2 -1.0</_><_>4 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 4 -1.0</_><_>7 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 4 12 -1.0</_><_>10 2 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 3 -1.0</_><_>10 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 13 12 2 -1.0</_><_>4 13 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 3 -1.0</_><_>15 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 8 -1.0</_><_>2 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>0 8 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 6 -1.0</_><_>6 5 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>0 6 15 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 7 -1.0</_><_>5 7 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 5 -1.0</_><_>13 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 3 -1.0</_><_>7 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 7 -1.0</_><_>6 2 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 3 -1.0</_><_>4 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 3 15 -1.0</_><_>4 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>10 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 2 1 -1.0</_><_>10 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 12 -1.0</_><_>7 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 6 -1.0</_><_>2 6 7 3 2.0</_><_>9 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 6 -1.0</_><_>15 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 5 -1.0</_><_>5 9 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 10 4 -1.0</_><_>1 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 13 5 3 -1.0</_><_>11 14 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 14 8 -1.0</_><_>2 4 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 4 4 -1.0</_><_>9 5 2 2 2.0</_><_>11 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 9 -1.0</_><_>0 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 6 -1.0</_><_>4 5 5 3 2.0</_><_>9 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 1 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 12 -1.0</_><_>12 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 10 -1.0</_><_>0 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 10 -1.0</_><_>11 5 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 14 4 -1.0</_><_>2 12 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 13 3 -1.0</_><_>1 9 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 1 3 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 9 4 -1.0</_><_>5 3 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 1 6 -1.0</_><_>12 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 3 15 -1.0</_><_>6 0 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 3 -1.0</_><_>8 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 12 -1.0</_><_>13 8 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 10 6 -1.0</_><_>2 2 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 6 -1.0</_><_>1 9 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 6 -1.0</_><_>6 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 12 -1.0</_><_>4 4 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 6 -1.0</_><_>9 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 9 -1.0</_><_>0 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 6 -1.0</_><_>4 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 3 -1.0</_><_>12 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 3 -1.0</_><_>12 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 8 -1.0</_><_>1 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 10 -1.0</_><_>8 3 3 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 2 -1.0</_><_>0 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 13 -1.0</_><_>7 1 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 11 3 -1.0</_><_>4 6 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 6 -1.0</_><_>9 5 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 2 9 -1.0</_><_>3 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 8 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 3 -1.0</_><_>3 10 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>3 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 3 3 -1.0</_><_>3 12 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 14 -1.0</_><_>2 1 6 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 5 -1.0</_><_>8 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 5 12 -1.0</_><_>1 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 6 -1.0</_><_>3 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 1 8 -1.0</_><_>4 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 5 -1.0</_><_>14 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 1 3 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 3 -1.0</_><_>0 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 15 -1.0</_><_>2 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 6 -1.0</_><_>14 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 3 -1.0</_><_>11 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 4 -1.0</_><_>13 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 3 -1.0</_><_>12 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 5 -1.0</_><_>4 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>13 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 9 6 -1.0</_><_>3 9 9 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 3 -1.0</_><_>11 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 4 -1.0</_><_>3 8 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 12 -1.0</_><_>7 8 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 6 2 -1.0</_><_>10 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 4 12 -1.0</_><_>10 0 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 13 2 -1.0</_><_>0 14 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 6 -1.0</_><_>2 7 5 3 2.0</_><_>7 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 6 -1.0</_><_>0 6 6 3 2.0</_><_>6 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 1 3 -1.0</_><_>14 13 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 1 2 -1.0</_><_>14 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 4 -1.0</_><_>7 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 10 -1.0</_><_>3 6 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 8 -1.0</_><_>15 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 8 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 6 -1.0</_><_>2 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 3 -1.0</_><_>4 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 2 -1.0</_><_>11 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 3 -1.0</_><_>1 1 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 6 -1.0</_><_>10 4 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 9 2 -1.0</_><_>9 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 5 -1.0</_><_>7 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 4 -1.0</_><_>7 4 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 4 -1.0</_><_>3 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>4 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 6 -1.0</_><_>1 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 6 1 -1.0</_><_>9 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 10 -1.0</_><_>9 0 3 5 2.0</_><_>12 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 14 3 -1.0</_><_>2 14 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 12 16 -1.0</_><_>3 0 12 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>0 2 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>3 8 6 2 2.0</_><_>9 10 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 8 -1.0</_><_>12 7 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 9 12 -1.0</_><_>10 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 1 4 -1.0</_><_>8 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 12 -1.0</_><_>7 8 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 11 6 -1.0</_><_>1 8 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 3 -1.0</_><_>2 2 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 4 -1.0</_><_>2 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 8 -1.0</_><_>15 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 3 12 -1.0</_><_>2 4 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 3 -1.0</_><_>1 3 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 1 2 -1.0</_><_>2 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 9 2 -1.0</_><_>3 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>1 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 2 -1.0</_><_>4 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 9 3 6 -1.0</_><_>14 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 9 -1.0</_><_>0 6 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 9 -1.0</_><_>1 1 3 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 2 -1.0</_><_>5 8 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 3 -1.0</_><_>6 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 14 8 2 -1.0</_><_>8 14 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 12 3 -1.0</_><_>6 11 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 4 -1.0</_><_>8 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 10 -1.0</_><_>13 0 1 5 2.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 3 -1.0</_><_>4 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 1 2.0</_><_>5 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 8 15 -1.0</_><_>2 6 8 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 1 -1.0</_><_>9 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 12 -1.0</_><_>11 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 4 1 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 1 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 4 12 -1.0</_><_>1 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 3 -1.0</_><_>4 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 12 -1.0</_><_>1 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 3 -1.0</_><_>4 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 3 1 -1.0</_><_>6 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>7 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 6 -1.0</_><_>12 4 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 15 -1.0</_><_>11 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 2 -1.0</_><_>12 1 2 1 2.0</_><_>14 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 2 -1.0</_><_>2 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 1 -1.0</_><_>6 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 1 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 6 -1.0</_><_>1 8 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>0 5 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 6 4 -1.0</_><_>5 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 6 -1.0</_><_>5 5 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 3 -1.0</_><_>0 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 5 6 -1.0</_><_>11 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 1 3 -1.0</_><_>12 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 1 3 -1.0</_><_>12 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>5 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 6 -1.0</_><_>3 6 6 3 2.0</_><_>9 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 3 -1.0</_><_>13 3 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 4 2 -1.0</_><_>7 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 2 -1.0</_><_>7 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 4 -1.0</_><_>7 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 11 6 -1.0</_><_>4 12 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 7 3 -1.0</_><_>7 1 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 14 8 -1.0</_><_>0 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 11 2 -1.0</_><_>1 8 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 4 -1.0</_><_>1 5 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 4 -1.0</_><_>3 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 8 6 -1.0</_><_>8 6 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 8 2 -1.0</_><_>0 13 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 2 4 -1.0</_><_>6 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 6 -1.0</_><_>4 6 1 3 2.0</_><_>5 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 4 -1.0</_><_>4 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 8 -1.0</_><_>7 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 1 3 -1.0</_><_>13 12 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 2 3 -1.0</_><_>1 13 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 4 -1.0</_><_>2 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 7 3 -1.0</_><_>5 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 1 -1.0</_><_>12 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 9 -1.0</_><_>13 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 1 12 -1.0</_><_>13 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 10 -1.0</_><_>2 6 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 4 -1.0</_><_>4 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 6 -1.0</_><_>0 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 5 3 -1.0</_><_>9 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 13 -1.0</_><_>8 2 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 2 12 -1.0</_><_>10 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 5 -1.0</_><_>3 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 9 -1.0</_><_>7 6 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 12 11 -1.0</_><_>3 5 6 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 3 3 -1.0</_><_>3 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 3 -1.0</_><_>7 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 7 -1.0</_><_>0 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 12 -1.0</_><_>14 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 10 10 -1.0</_><_>6 5 5 5 2.0</_><_>11 10 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 2 -1.0</_><_>8 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 6 -1.0</_><_>12 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 3 -1.0</_><_>9 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 15 -1.0</_><_>11 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 7 -1.0</_><_>6 6 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 7 -1.0</_><_>1 2 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 1 -1.0</_><_>9 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 6 -1.0</_><_>4 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 9 -1.0</_><_>12 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 3 -1.0</_><_>2 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 4 6 -1.0</_><_>9 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 6 6 -1.0</_><_>9 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 2 4 -1.0</_><_>6 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 6 -1.0</_><_>0 3 2 3 2.0</_><_>2 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 3 -1.0</_><_>10 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 12 6 -1.0</_><_>3 9 6 3 2.0</_><_>9 12 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 5 8 -1.0</_><_>1 3 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 9 6 -1.0</_><_>5 5 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 2 -1.0</_><_>7 7 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 4 -1.0</_><_>10 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 8 -1.0</_><_>3 6 5 4 2.0</_><_>8 10 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 4 -1.0</_><_>0 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 1 -1.0</_><_>4 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 4 -1.0</_><_>8 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 8 -1.0</_><_>6 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 1 -1.0</_><_>0 2 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 11 10 -1.0</_><_>5 6 11 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 4 -1.0</_><_>6 9 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 4 15 -1.0</_><_>4 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 3 -1.0</_><_>15 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 8 -1.0</_><_>2 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 2 -1.0</_><_>4 6 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 15 -1.0</_><_>2 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 7 -1.0</_><_>2 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 3 -1.0</_><_>6 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 2 -1.0</_><_>6 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 9 3 -1.0</_><_>7 12 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 6 2 -1.0</_><_>3 13 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 3 -1.0</_><_>4 9 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 12 -1.0</_><_>14 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 8 -1.0</_><_>10 3 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 1 2 -1.0</_><_>4 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 4 -1.0</_><_>0 3 1 2 2.0</_><_>1 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 3 -1.0</_><_>3 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 10 -1.0</_><_>4 1 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>13 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 8 2 -1.0</_><_>3 3 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 4 -1.0</_><_>13 2 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 2 -1.0</_><_>6 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 5 -1.0</_><_>2 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 13 -1.0</_><_>7 2 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 4 4 -1.0</_><_>3 10 2 2 2.0</_><_>5 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 10 1 3 -1.0</_><_>11 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 5 10 -1.0</_><_>3 4 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 8 -1.0</_><_>3 5 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 14 12 -1.0</_><_>2 4 7 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 6 -1.0</_><_>6 7 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 5 6 -1.0</_><_>4 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 13 12 -1.0</_><_>2 8 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 8 -1.0</_><_>5 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 9 -1.0</_><_>0 5 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 2 3 -1.0</_><_>5 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 12 -1.0</_><_>6 7 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 3 -1.0</_><_>12 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 10 -1.0</_><_>3 4 1 5 2.0</_><_>4 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 5 3 -1.0</_><_>11 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 1 -1.0</_><_>4 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 8 -1.0</_><_>13 5 1 4 2.0</_><_>14 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 8 4 -1.0</_><_>4 3 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 2 2 -1.0</_><_>8 10 1 1 2.0</_><_>9 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 5 3 -1.0</_><_>1 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>3 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 3 -1.0</_><_>8 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 6 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 9 6 -1.0</_><_>4 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 2 -1.0</_><_>9 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 1 4 2.0</_><_>1 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 7 15 -1.0</_><_>2 6 7 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 2 -1.0</_><_>8 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 10 6 6 -1.0</_><_>10 12 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 4 -1.0</_><_>5 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 3 -1.0</_><_>15 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 5 6 -1.0</_><_>11 5 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 1 3 -1.0</_><_>5 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 2 4 -1.0</_><_>0 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 6 -1.0</_><_>6 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 6 -1.0</_><_>2 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 2 4 -1.0</_><_>5 3 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 16 -1.0</_><_>12 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>10 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 4 3 -1.0</_><_>2 1 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 11 -1.0</_><_>1 1 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 4 1 -1.0</_><_>6 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 1 8 -1.0</_><_>1 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 3 -1.0</_><_>3 9 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 4 -1.0</_><_>7 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 6 -1.0</_><_>2 0 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 3 -1.0</_><_>6 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 5 -1.0</_><_>1 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>2 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 9 -1.0</_><_>11 6 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 2 -1.0</_><_>0 2 1 1 2.0</_><_>1 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 8 -1.0</_><_>6 7 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 4 -1.0</_><_>5 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>1 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 4 -1.0</_><_>1 0 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 3 -1.0</_><_>3 7 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 1 -1.0</_><_>8 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 16 2 -1.0</_><_>0 14 16 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>10 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 3 3 -1.0</_><_>12 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 2 -1.0</_><_>14 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 3 3 -1.0</_><_>3 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 12 -1.0</_><_>8 3 3 6 2.0</_><_>11 9 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 1 3 -1.0</_><_>6 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 1 2.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 3 -1.0</_><_>10 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 6 -1.0</_><_>6 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 5 -1.0</_><_>5 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 3 -1.0</_><_>1 2 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 6 -1.0</_><_>9 9 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 3 -1.0</_><_>9 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 3 -1.0</_><_>0 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 6 -1.0</_><_>0 6 7 3 2.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 16 2 -1.0</_><_>0 14 8 1 2.0</_><_>8 15 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 3 -1.0</_><_>15 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 1 6 -1.0</_><_>5 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 4 -1.0</_><_>7 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 15 -1.0</_><_>0 6 15 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 4 -1.0</_><_>8 7 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 6 -1.0</_><_>4 7 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 3 -1.0</_><_>5 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 1 -1.0</_><_>9 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>3 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 14 2 -1.0</_><_>1 9 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 14 13 -1.0</_><_>1 0 7 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 7 -1.0</_><_>3 1 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 11 -1.0</_><_>1 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 4 -1.0</_><_>7 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 3 1 -1.0</_><_>4 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 14 12 2 -1.0</_><_>1 14 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 4 -1.0</_><_>15 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 3 -1.0</_><_>6 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 12 -1.0</_><_>0 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 2 -1.0</_><_>10 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>13 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 8 -1.0</_><_>15 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 4 7 -1.0</_><_>1 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 2 -1.0</_><_>4 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 3 -1.0</_><_>1 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 12 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 1 4 -1.0</_><_>7 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 6 -1.0</_><_>3 5 5 3 2.0</_><_>8 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 14 8 -1.0</_><_>0 5 7 4 2.0</_><_>7 9 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 3 -1.0</_><_>6 5 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 13 2 3 -1.0</_><_>13 14 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 16 6 -1.0</_><_>0 10 8 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 3 1 -1.0</_><_>4 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 2 2 -1.0</_><_>6 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 10 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 4 -1.0</_><_>11 9 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 3 1 -1.0</_><_>4 10 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 8 -1.0</_><_>0 6 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 5 -1.0</_><_>7 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 3 7 -1.0</_><_>6 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 10 -1.0</_><_>5 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 15 10 1 -1.0</_><_>6 15 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 11 -1.0</_><_>12 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 3 2 -1.0</_><_>12 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 3 -1.0</_><_>11 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 7 10 -1.0</_><_>8 4 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 4 -1.0</_><_>12 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>12 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 8 -1.0</_><_>3 0 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 9 -1.0</_><_>13 8 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 3 -1.0</_><_>2 1 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>13 0 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 9 -1.0</_><_>5 6 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 5 -1.0</_><_>4 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 2 4 -1.0</_><_>0 12 1 2 2.0</_><_>1 14 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 12 -1.0</_><_>2 4 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 3 3 -1.0</_><_>4 11 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 2 -1.0</_><_>11 1 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 2 -1.0</_><_>2 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 4 3 -1.0</_><_>1 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 12 -1.0</_><_>3 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 4 4 -1.0</_><_>1 9 2 2 2.0</_><_>3 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 2 6 -1.0</_><_>8 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 3 -1.0</_><_>8 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 6 -1.0</_><_>7 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 4 6 -1.0</_><_>11 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 13 2 2 -1.0</_><_>13 13 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 5 3 -1.0</_><_>4 11 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 8 2 -1.0</_><_>3 10 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 8 -1.0</_><_>1 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 10 -1.0</_><_>1 0 1 5 2.0</_><_>2 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 7 -1.0</_><_>12 3 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 15 -1.0</_><_>0 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 9 3 -1.0</_><_>3 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 6 -1.0</_><_>0 7 8 3 2.0</_><_>8 10 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 2 -1.0</_><_>11 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 7 -1.0</_><_>2 5 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 9 -1.0</_><_>0 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 10 -1.0</_><_>11 0 1 5 2.0</_><_>12 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 4 3 -1.0</_><_>7 11 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 8 6 -1.0</_><_>1 6 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>5 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 6 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 2 6 -1.0</_><_>7 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 16 1 -1.0</_><_>0 10 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 8 3 -1.0</_><_>5 2 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 1 2 -1.0</_><_>3 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 1 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 6 -1.0</_><_>0 7 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 3 -1.0</_><_>9 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>8 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 2 -1.0</_><_>0 2 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 11 -1.0</_><_>2 4 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 6 -1.0</_><_>9 10 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 6 -1.0</_><_>10 5 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 4 12 -1.0</_><_>2 2 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 9 3 -1.0</_><_>0 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 6 5 -1.0</_><_>6 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 4 4 -1.0</_><_>3 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 5 12 -1.0</_><_>11 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 3 10 -1.0</_><_>2 1 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 6 -1.0</_><_>4 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 6 -1.0</_><_>3 8 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 1 1 2.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 8 -1.0</_><_>3 3 6 4 2.0</_><_>9 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 2 -1.0</_><_>7 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 4 -1.0</_><_>6 5 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 4 -1.0</_><_>3 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 15 -1.0</_><_>6 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 5 4 -1.0</_><_>3 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 9 1 -1.0</_><_>5 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 9 -1.0</_><_>5 7 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 2 6 8 -1.0</_><_>9 2 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 4 1 -1.0</_><_>9 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 2 -1.0</_><_>13 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 4 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 12 1 2 -1.0</_><_>15 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 8 -1.0</_><_>11 3 1 4 2.0</_><_>12 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 6 -1.0</_><_>11 1 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 8 14 -1.0</_><_>5 0 4 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 11 -1.0</_><_>8 0 4 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 2 -1.0</_><_>1 2 2 1 2.0</_><_>3 3 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 10 6 -1.0</_><_>3 4 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 6 -1.0</_><_>6 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 1 -1.0</_><_>10 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 5 -1.0</_><_>8 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 2 -1.0</_><_>8 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 9 13 -1.0</_><_>9 3 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 4 -1.0</_><_>14 11 1 2 2.0</_><_>15 13 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 7 6 -1.0</_><_>7 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 3 1 -1.0</_><_>13 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 5 -1.0</_><_>2 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>7 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 3 -1.0</_><_>6 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 6 -1.0</_><_>13 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 2 -1.0</_><_>2 0 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 4 -1.0</_><_>1 0 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 5 9 -1.0</_><_>0 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
