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
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.98204958</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.756595016</internalNodes>
          <leafValues>0.96487695 -0.950375736</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.0727775544</internalNodes>
          <leafValues>0.877139688 -0.790712476</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.294479012</internalNodes>
          <leafValues>0.597290814 -0.678748667</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.0365975648</internalNodes>
          <leafValues>0.437787473 -0.613899708</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.82423067</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 -0.812759042</internalNodes>
          <leafValues>0.935449183 -0.887615442</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.558654666</internalNodes>
          <leafValues>0.79043889 -0.758862317</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.144938543</internalNodes>
          <leafValues>0.564912438 -0.607427716</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.00143739302</internalNodes>
          <leafValues>-0.598958611 0.429674894</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-2.27531862</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.25386253</internalNodes>
          <leafValues>0.886720121 -0.832602382</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.619174182</internalNodes>
          <leafValues>0.766544521 -0.744551361</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.013499435</internalNodes>
          <leafValues>0.380716234 -0.717913687</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.0221184902</internalNodes>
          <leafValues>0.292803347 -0.639857054</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.00455368543</internalNodes>
          <leafValues>-0.439023912 0.424609721</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.32226443</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 13 -0.106418706</internalNodes>
          <leafValues>0.896809518 -0.852412581</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.943398714</internalNodes>
          <leafValues>0.661452651 -0.709224761</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00591327064</internalNodes>
          <leafValues>-0.351908743 0.833242416</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00280062482</internalNodes>
          <leafValues>-0.699449658 0.374771297</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0565529764</internalNodes>
          <leafValues>0.871418834 -0.284856081</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0327219516</internalNodes>
          <leafValues>0.913725495 -0.207250237</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.0100292452</internalNodes>
          <leafValues>-0.168553308 0.882858574</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.0113621969</internalNodes>
          <leafValues>-0.174241751 0.905874729</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.84139919</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.228795648</internalNodes>
          <leafValues>0.628489614 -0.714983702</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0522253439</internalNodes>
          <leafValues>0.425393611 -0.626909554</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.00917023793</internalNodes>
          <leafValues>0.371691912 -0.716731727</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0523928702</internalNodes>
          <leafValues>0.22049132 -0.776123405</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.192434415</internalNodes>
          <leafValues>0.514662921 -0.304514587</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.00243508257</internalNodes>
          <leafValues>-0.447953403 0.297437668</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0115405302</internalNodes>
          <leafValues>-0.559310198 0.173583925</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.00252846186</internalNodes>
          <leafValues>0.223495096 -0.421900839</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.00986733474</internalNodes>
          <leafValues>0.358970344 -0.243722692</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00563298259</internalNodes>
          <leafValues>0.138123021 -0.734330237</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00502348645</internalNodes>
          <leafValues>-0.641323507 0.119668357</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.315180272</internalNodes>
          <leafValues>-0.899643838 0.0692110658</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0162778553</internalNodes>
          <leafValues>0.384873897 -0.206787094</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.84665632</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 34 -0.897269785</internalNodes>
          <leafValues>0.491512984 -0.688657701</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00343019422</internalNodes>
          <leafValues>0.41076836 -0.572618365</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.239904523</internalNodes>
          <leafValues>0.492033988 -0.307233959</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.00611640513</internalNodes>
          <leafValues>-0.551953852 0.258121341</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0115123186</internalNodes>
          <leafValues>0.343973219 -0.316772997</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.0161717311</internalNodes>
          <leafValues>0.238951683 -0.519059479</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0208034869</internalNodes>
          <leafValues>0.33684954 -0.317067891</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0147439186</internalNodes>
          <leafValues>-0.650068164 0.168995664</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.00147257419</internalNodes>
          <leafValues>0.543147624 -0.159458771</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.023382768</internalNodes>
          <leafValues>0.182211399 -0.44336164</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.0248868801</internalNodes>
          <leafValues>0.11682713 -0.555352986</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.0104273669</internalNodes>
          <leafValues>0.29376474 -0.210154414</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.106501848</internalNodes>
          <leafValues>0.1462394 -0.479983062</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0168665517</internalNodes>
          <leafValues>0.12844637 -0.425373822</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.229623079</internalNodes>
          <leafValues>0.517431974 -0.12660569</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00508255605</internalNodes>
          <leafValues>0.254552454 -0.253059477</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.00796453096</internalNodes>
          <leafValues>-0.18289949 0.293664932</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00748396292</internalNodes>
          <leafValues>0.152656958 -0.407392889</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.00145291979</internalNodes>
          <leafValues>-0.112336263 0.49826774</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0267825313</internalNodes>
          <leafValues>-0.587596297 0.102091275</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00235778093</internalNodes>
          <leafValues>0.194382951 -0.305370897</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.7529819</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 55 -0.555571914</internalNodes>
          <leafValues>0.36707288 -0.582604408</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.0159768909</internalNodes>
          <leafValues>-0.56112659 0.246586546</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00262911757</internalNodes>
          <leafValues>-0.530113757 0.273239136</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0101473518</internalNodes>
          <leafValues>0.21867311 -0.471402079</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0115481922</internalNodes>
          <leafValues>0.256463408 -0.505926669</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.0286405347</internalNodes>
          <leafValues>0.14988105 -0.471210063</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0181557685</internalNodes>
          <leafValues>0.120107159 -0.615443826</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0235014949</internalNodes>
          <leafValues>0.0918584093 -0.614370525</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.0154688545</internalNodes>
          <leafValues>0.336521387 -0.194535881</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.0014696978</internalNodes>
          <leafValues>0.16034697 -0.398067504</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.0218854472</internalNodes>
          <leafValues>-0.616637647 0.100224987</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.00121182669</internalNodes>
          <leafValues>0.349336296 -0.175071597</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.0736490786</internalNodes>
          <leafValues>0.281481355 -0.188005462</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.00344649516</internalNodes>
          <leafValues>-0.301100194 0.219099298</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.0127223236</internalNodes>
          <leafValues>0.134738356 -0.416359395</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00666895136</internalNodes>
          <leafValues>-0.149898916 0.351717323</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.00441484619</internalNodes>
          <leafValues>0.256918728 -0.198697627</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.0178342462</internalNodes>
          <leafValues>-0.151122257 0.443949282</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.0155306999</internalNodes>
          <leafValues>0.299148798 -0.195425034</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00103822839</internalNodes>
          <leafValues>-0.120246179 0.410781384</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.00346546946</internalNodes>
          <leafValues>-0.352967948 0.150739208</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.0686188266</internalNodes>
          <leafValues>0.0624246821 -0.663595498</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.00487896008</internalNodes>
          <leafValues>-0.163916752 0.304911226</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.293187499</internalNodes>
          <leafValues>0.579291642 -0.0770308822</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.324291229</internalNodes>
          <leafValues>-0.5511567 0.0969842672</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.0171825103</internalNodes>
          <leafValues>0.0622266307 -0.640344918</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.101101652</internalNodes>
          <leafValues>0.181088224 -0.221740857</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0116324695</internalNodes>
          <leafValues>0.111630037 -0.365380019</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00295921182</internalNodes>
          <leafValues>-0.215582624 0.198401511</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0367460512</internalNodes>
          <leafValues>-0.441553801 0.080643177</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.00235259207</internalNodes>
          <leafValues>0.290201873 -0.138921753</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.0236474127</internalNodes>
          <leafValues>0.0437560566 -0.886226892</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.55617166</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 87 -1.02021205</internalNodes>
          <leafValues>0.444624871 -0.468675107</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.00210970407</internalNodes>
          <leafValues>0.290713221 -0.452571452</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.0144334137</internalNodes>
          <leafValues>-0.335492224 0.265318453</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.00949685834</internalNodes>
          <leafValues>0.188288897 -0.493869275</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.0049277544</internalNodes>
          <leafValues>0.358466625 -0.196619481</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.0304578319</internalNodes>
          <leafValues>0.138744235 -0.566192329</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.00135975773</internalNodes>
          <leafValues>-0.495177597 0.137207508</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00864016544</internalNodes>
          <leafValues>-0.510989845 0.133381829</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.0232076123</internalNodes>
          <leafValues>-0.15720129 0.437122375</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.000998156378</internalNodes>
          <leafValues>0.37585333 -0.134500578</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.0240274817</internalNodes>
          <leafValues>-0.618562639 0.088185519</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.0229881369</internalNodes>
          <leafValues>-0.542713106 0.0926396325</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.00397685636</internalNodes>
          <leafValues>-0.238815606 0.204797819</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0838291571</internalNodes>
          <leafValues>0.34879294 -0.149094775</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.011283664</internalNodes>
          <leafValues>0.135146931 -0.352360398</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.246002287</internalNodes>
          <leafValues>0.244175524 -0.192538098</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00363414828</internalNodes>
          <leafValues>0.270754755 -0.181863487</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.00337346783</internalNodes>
          <leafValues>-0.188446745 0.2354334</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.164019823</internalNodes>
          <leafValues>0.0782486424 -0.514283359</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.00416421797</internalNodes>
          <leafValues>-0.303175986 0.133372217</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.126354709</internalNodes>
          <leafValues>0.0788857788 -0.454328448</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.0329791605</internalNodes>
          <leafValues>0.169713646 -0.238537565</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0939198434</internalNodes>
          <leafValues>0.0828495473 -0.426636577</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.00255380664</internalNodes>
          <leafValues>-0.109742634 0.33666113</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.000563861686</internalNodes>
          <leafValues>0.260675222 -0.149708837</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.0335437171</internalNodes>
          <leafValues>-0.0819189101 0.418098092</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00316382665</internalNodes>
          <leafValues>0.139726132 -0.278471291</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0720717609</internalNodes>
          <leafValues>0.0497248732 -0.626879215</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.0275721587</internalNodes>
          <leafValues>0.0609156452 -0.468064517</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0522578545</internalNodes>
          <leafValues>0.617981076 -0.0547104478</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.0192757659</internalNodes>
          <leafValues>-0.124284051 0.299585551</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0320805609</internalNodes>
          <leafValues>0.2431155 -0.156319439</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.0216374472</internalNodes>
          <leafValues>-0.0687949657 0.448148251</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.00343764108</internalNodes>
          <leafValues>0.0778954625 -0.438119888</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00133613287</internalNodes>
          <leafValues>-0.0841454789 0.398825139</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.00331382779</internalNodes>
          <leafValues>-0.154644877 0.196256489</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0445244983</internalNodes>
          <leafValues>0.0488932133 -0.618421614</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.0137456544</internalNodes>
          <leafValues>0.0705974177 -0.386903971</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.61763048</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 125 -0.620321035</internalNodes>
          <leafValues>0.313703567 -0.389517516</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.11721538</internalNodes>
          <leafValues>0.359797686 -0.301911473</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.00265813805</internalNodes>
          <leafValues>-0.465540379 0.219009817</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0491449386</internalNodes>
          <leafValues>0.237037361 -0.32315141</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00357932481</internalNodes>
          <leafValues>0.256413162 -0.329250664</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.079216294</internalNodes>
          <leafValues>-0.568184614 0.101669639</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0475012101</internalNodes>
          <leafValues>0.0991204008 -0.55793184</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.0196919888</internalNodes>
          <leafValues>0.185567737 -0.32220301</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00098946318</internalNodes>
          <leafValues>-0.120508529 0.441344589</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.0296253376</internalNodes>
          <leafValues>0.0936478153 -0.619096279</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0254611466</internalNodes>
          <leafValues>0.0557887964 -0.727899134</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.0191269107</internalNodes>
          <leafValues>0.0871753767 -0.533992052</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.00341380504</internalNodes>
          <leafValues>-0.183483005 0.262293398</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.00363749242</internalNodes>
          <leafValues>-0.2934241 0.157208994</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.00983451679</internalNodes>
          <leafValues>-0.135807231 0.34925428</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.0424690507</internalNodes>
          <leafValues>0.3228181 -0.17692709</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0101884995</internalNodes>
          <leafValues>-0.161942914 0.276723206</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.043761231</internalNodes>
          <leafValues>-0.0801739991 0.515659332</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.00491590798</internalNodes>
          <leafValues>-0.22259967 0.182315156</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.00451153237</internalNodes>
          <leafValues>-0.145965233 0.250605971</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.0156123582</internalNodes>
          <leafValues>0.118224531 -0.306516916</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.00409960607</internalNodes>
          <leafValues>-0.180276722 0.229169354</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.00746122655</internalNodes>
          <leafValues>0.361043692 -0.0954796076</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.0184636433</internalNodes>
          <leafValues>-0.551798701 0.0734855682</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.0553456768</internalNodes>
          <leafValues>0.0853152722 -0.397824556</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.334506333</internalNodes>
          <leafValues>-0.757280707 0.0443697348</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0114130517</internalNodes>
          <leafValues>0.0481461547 -0.573088467</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.000539720873</internalNodes>
          <leafValues>0.119998053 -0.260615617</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.534049869</internalNodes>
          <leafValues>-0.466630459 0.0757508203</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.00149690267</internalNodes>
          <leafValues>-0.182747021 0.176474586</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.00787561759</internalNodes>
          <leafValues>-0.344964653 0.096116133</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.000481901632</internalNodes>
          <leafValues>0.0849029571 -0.310283482</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.00619974826</internalNodes>
          <leafValues>-0.350088567 0.0879653618</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.188301235</internalNodes>
          <leafValues>-0.414074957 0.068710953</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.00379241747</internalNodes>
          <leafValues>0.2010791 -0.148057193</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0188811198</internalNodes>
          <leafValues>0.197732866 -0.148612171</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.091203846</internalNodes>
          <leafValues>0.133287162 -0.284630865</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.00209901715</internalNodes>
          <leafValues>-0.111765534 0.253902137</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.00301760877</internalNodes>
          <leafValues>-0.143965378 0.202624753</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.00394613855</internalNodes>
          <leafValues>0.159367755 -0.188249826</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.0191328172</internalNodes>
          <leafValues>-0.0927368775 0.294199586</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0174545683</internalNodes>
          <leafValues>0.195858508 -0.136925161</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.000325340778</internalNodes>
          <leafValues>0.121788748 -0.242561623</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.00879246369</internalNodes>
          <leafValues>-0.0855448171 0.309578151</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.239328742</internalNodes>
          <leafValues>-0.843804657 0.0347910188</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0158878211</internalNodes>
          <leafValues>0.0409241319 -0.555866599</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.0162523501</internalNodes>
          <leafValues>0.0271605588 -0.811842561</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.0132274479</internalNodes>
          <leafValues>0.0876216963 -0.288993776</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.0181497782</internalNodes>
          <leafValues>-0.50072962 0.0463495329</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -1.16562724</internalNodes>
          <leafValues>-0.605040073 0.0385513529</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.00214638747</internalNodes>
          <leafValues>-0.116072297 0.233353361</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.56937659</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 176 -0.543074965</internalNodes>
          <leafValues>0.286388576 -0.404302984</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.164138153</internalNodes>
          <leafValues>0.215817392 -0.551673353</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0593134388</internalNodes>
          <leafValues>0.148877695 -0.503531277</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.014579108</internalNodes>
          <leafValues>0.18039228 -0.481974095</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.00103897601</internalNodes>
          <leafValues>-0.56643939 0.129986525</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.00518278498</internalNodes>
          <leafValues>-0.299820304 0.189714238</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0143246166</internalNodes>
          <leafValues>0.138908282 -0.41280508</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0118982699</internalNodes>
          <leafValues>0.0963564515 -0.565792263</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.0154623743</internalNodes>
          <leafValues>-0.245634407 0.181657076</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.00139433576</internalNodes>
          <leafValues>-0.1352925 0.316164255</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.116127104</internalNodes>
          <leafValues>-0.432530046 0.0893402621</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0174248405</internalNodes>
          <leafValues>-0.459853262 0.0773251429</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00204871548</internalNodes>
          <leafValues>0.141012967 -0.268336803</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0992862284</internalNodes>
          <leafValues>0.0392951593 -0.829494476</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00148268486</internalNodes>
          <leafValues>0.106382705 -0.335040361</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.0925467014</internalNodes>
          <leafValues>0.491945773 -0.074319981</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0298691131</internalNodes>
          <leafValues>0.106687598 -0.406412035</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0868315548</internalNodes>
          <leafValues>0.317598075 -0.122274734</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.0158724375</internalNodes>
          <leafValues>0.165578172 -0.20441927</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.0662586167</internalNodes>
          <leafValues>0.138231918 -0.307584822</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.114073053</internalNodes>
          <leafValues>-0.516151726 0.0637449548</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0158590227</internalNodes>
          <leafValues>0.116893835 -0.259994149</leafValues></_>
        <_>
          <internalNodes>0 -1 198 0.0804842263</internalNodes>
          <leafValues>0.0487271473 -0.657663107</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00653987564</internalNodes>
          <leafValues>-0.114241317 0.254308015</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0120177604</internalNodes>
          <leafValues>0.318346918 -0.099463582</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0154011967</internalNodes>
          <leafValues>0.0539773367 -0.589541376</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.172699258</internalNodes>
          <leafValues>-0.673557997 0.0339566097</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0128314821</internalNodes>
          <leafValues>-0.722786665 0.0334326141</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.00928360224</internalNodes>
          <leafValues>-0.111052088 0.240808725</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.00157854171</internalNodes>
          <leafValues>-0.169654906 0.204738557</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.00609037187</internalNodes>
          <leafValues>0.144767597 -0.186344564</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.00305447495</internalNodes>
          <leafValues>0.161153466 -0.151856974</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.0254975799</internalNodes>
          <leafValues>0.239024013 -0.103615299</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.0826372206</internalNodes>
          <leafValues>0.0847572908 -0.310446233</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00298462203</internalNodes>
          <leafValues>0.0417974554 -0.571351588</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.0398181975</internalNodes>
          <leafValues>0.31524244 -0.0818997696</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.0127812941</internalNodes>
          <leafValues>0.0580634214 -0.433693379</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.00514931418</internalNodes>
          <leafValues>-0.056186188 0.443194896</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.0232460517</internalNodes>
          <leafValues>0.440659404 -0.0528106838</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.00305517251</internalNodes>
          <leafValues>-0.194458067 0.129707649</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.0171496291</internalNodes>
          <leafValues>-0.105878368 0.227953911</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0682013929</internalNodes>
          <leafValues>0.325496584 -0.0975599736</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.0906797647</internalNodes>
          <leafValues>-0.500921249 0.0544952042</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0660204738</internalNodes>
          <leafValues>0.075696148 -0.284608841</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.0410499498</internalNodes>
          <leafValues>0.248716176 -0.0885945186</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.344701231</internalNodes>
          <leafValues>-0.438584149 0.0500248037</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.017257629</internalNodes>
          <leafValues>0.0623089448 -0.379505485</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.129658043</internalNodes>
          <leafValues>-0.0387496613 0.576314747</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0114929806</internalNodes>
          <leafValues>0.0523936525 -0.419356316</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0173738766</internalNodes>
          <leafValues>-0.0480672829 0.457942843</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.0262212716</internalNodes>
          <leafValues>-0.505251348 0.0447359905</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.0011524728</internalNodes>
          <leafValues>-0.0994703546 0.21948348</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.0221034624</internalNodes>
          <leafValues>0.0561650731 -0.364346474</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.0828080997</internalNodes>
          <leafValues>0.053910207 -0.375532776</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.0217353757</internalNodes>
          <leafValues>-0.899816096 0.0214092694</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.160193324</internalNodes>
          <leafValues>0.0347933546 -0.510977387</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.111172639</internalNodes>
          <leafValues>0.0385315865 -0.501316845</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.0186286606</internalNodes>
          <leafValues>0.0584720485 -0.327139407</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.184947804</internalNodes>
          <leafValues>0.0198874399 -0.932725966</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.0177618042</internalNodes>
          <leafValues>0.233424813 -0.0866744295</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.219246373</internalNodes>
          <leafValues>-0.848743498 0.0272614714</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>75</maxWeakCount>
      <stageThreshold>-1.4020493</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 237 -1.25424957</internalNodes>
          <leafValues>0.268638611 -0.352922648</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.00236608554</internalNodes>
          <leafValues>0.157144308 -0.455393642</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.729470313</internalNodes>
          <leafValues>0.207142547 -0.276225418</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.170489997</internalNodes>
          <leafValues>0.336625397 -0.145929605</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.00354812248</internalNodes>
          <leafValues>-0.339750946 0.176989928</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0123053724</internalNodes>
          <leafValues>0.238520592 -0.187720671</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.132512257</internalNodes>
          <leafValues>-0.478166252 0.106604986</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.0102951042</internalNodes>
          <leafValues>-0.178295985 0.201256603</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.00577221625</internalNodes>
          <leafValues>-0.219892308 0.166138291</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.00811072625</internalNodes>
          <leafValues>-0.157875508 0.244226754</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.01248038</internalNodes>
          <leafValues>0.105822422 -0.358321369</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.0748673156</internalNodes>
          <leafValues>0.375188738 -0.114490129</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0143557414</internalNodes>
          <leafValues>0.20915699 -0.183204934</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.0190757457</internalNodes>
          <leafValues>0.147940636 -0.290155262</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.0015898589</internalNodes>
          <leafValues>-0.13152805 0.288048744</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.0144942384</internalNodes>
          <leafValues>0.0457186177 -0.685065806</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.0107851019</internalNodes>
          <leafValues>0.187958732 -0.166199967</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.00911758374</internalNodes>
          <leafValues>0.10907907 -0.303095669</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00104588619</internalNodes>
          <leafValues>-0.111061826 0.287660658</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.0950891227</internalNodes>
          <leafValues>0.0794740468 -0.395853639</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.252323687</internalNodes>
          <leafValues>0.197165355 -0.163395867</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.00802433863</internalNodes>
          <leafValues>0.0811822042 -0.369491428</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0531895086</internalNodes>
          <leafValues>0.0424711071 -0.620779037</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.0119492952</internalNodes>
          <leafValues>0.043216262 -0.527392328</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00117755937</internalNodes>
          <leafValues>0.061606206 -0.388682634</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.0525054559</internalNodes>
          <leafValues>-0.0758263245 0.346490979</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.297433615</internalNodes>
          <leafValues>-0.432178557 0.0726520866</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.0509617478</internalNodes>
          <leafValues>-0.823743641 0.0269944724</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0395318046</internalNodes>
          <leafValues>-0.499315977 0.0421991162</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.145334691</internalNodes>
          <leafValues>-0.0454499424 0.556560278</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00216227584</internalNodes>
          <leafValues>-0.10055016 0.221083328</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.127958059</internalNodes>
          <leafValues>0.0664353371 -0.360474974</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.196608409</internalNodes>
          <leafValues>-0.374213576 0.0554010011</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.00488499459</internalNodes>
          <leafValues>-0.237449944 0.0994133577</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0231896527</internalNodes>
          <leafValues>-0.905932963 0.0235095751</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.0622497015</internalNodes>
          <leafValues>-0.117947973 0.171589762</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.00968952104</internalNodes>
          <leafValues>0.0791580901 -0.255597591</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.0106861219</internalNodes>
          <leafValues>0.0418437123 -0.478938848</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00239095814</internalNodes>
          <leafValues>-0.0809367448 0.255093604</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.00168608548</internalNodes>
          <leafValues>0.0727192685 -0.308918923</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0289073959</internalNodes>
          <leafValues>0.0463832319 -0.492191881</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0302534439</internalNodes>
          <leafValues>0.0601801611 -0.299656332</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00220408384</internalNodes>
          <leafValues>0.281287223 -0.0769886002</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.1972076</internalNodes>
          <leafValues>0.552172661 -0.0396376811</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.0105116898</internalNodes>
          <leafValues>-0.205828249 0.103039861</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.362342477</internalNodes>
          <leafValues>-0.576000273 0.0399177633</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.115212515</internalNodes>
          <leafValues>0.0711584091 -0.301084161</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.0026073847</internalNodes>
          <leafValues>-0.155037642 0.121926114</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.0168106668</internalNodes>
          <leafValues>0.127230734 -0.165010139</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.308686137</internalNodes>
          <leafValues>-0.631325006 0.0325920694</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0101343822</internalNodes>
          <leafValues>0.0465057194 -0.358795464</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.00308190938</internalNodes>
          <leafValues>-0.115647614 0.167206392</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00213820348</internalNodes>
          <leafValues>0.425851703 -0.0412723944</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00772751588</internalNodes>
          <leafValues>-0.032326404 0.526623189</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.226770535</internalNodes>
          <leafValues>0.885809183 -0.0164802782</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.000590240699</internalNodes>
          <leafValues>-0.290750772 0.0662923306</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00213011075</internalNodes>
          <leafValues>-0.103898361 0.174372703</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.0043757488</internalNodes>
          <leafValues>0.227959126 -0.118524015</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.00248661777</internalNodes>
          <leafValues>0.0869562551 -0.207277939</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0106282542</internalNodes>
          <leafValues>0.314304352 -0.055306837</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.092699945</internalNodes>
          <leafValues>0.164413929 -0.114267975</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.102195576</internalNodes>
          <leafValues>0.0310104154 -0.60122633</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.00938072987</internalNodes>
          <leafValues>-0.772813559 0.0190511234</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0732811391</internalNodes>
          <leafValues>-0.672302008 0.0227497518</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0455623716</internalNodes>
          <leafValues>0.0177328084 -0.812133193</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.0239365734</internalNodes>
          <leafValues>-0.0827138871 0.220879406</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.01825561</internalNodes>
          <leafValues>-0.0925371423 0.201821193</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.00172453187</internalNodes>
          <leafValues>0.0738364309 -0.239462167</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.000781695126</internalNodes>
          <leafValues>0.214646697 -0.0855971277</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.328589916</internalNodes>
          <leafValues>-0.583398283 0.0297462065</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.0231078118</internalNodes>
          <leafValues>0.0416758098 -0.395801812</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.00389360194</internalNodes>
          <leafValues>-0.0624751933 0.276461184</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.013601942</internalNodes>
          <leafValues>0.0505474955 -0.318510205</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0564087853</internalNodes>
          <leafValues>0.234663114 -0.0742110536</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0301877558</internalNodes>
          <leafValues>0.516358197 -0.037366759</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>77</maxWeakCount>
      <stageThreshold>-1.36335969</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 312 -0.245130613</internalNodes>
          <leafValues>0.416276246 -0.208297715</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.05543264</internalNodes>
          <leafValues>0.128222838 -0.459953904</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.02444686</internalNodes>
          <leafValues>0.227471918 -0.301270515</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.00199270342</internalNodes>
          <leafValues>-0.420459509 0.123959564</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.0746081322</internalNodes>
          <leafValues>0.317029655 -0.182374388</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.000577143393</internalNodes>
          <leafValues>-0.331316382 0.143741637</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.0666962266</internalNodes>
          <leafValues>0.108185925 -0.370092839</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0204247646</internalNodes>
          <leafValues>-0.725859344 0.0517479554</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.0321300477</internalNodes>
          <leafValues>0.0998123586 -0.355716884</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.0181824639</internalNodes>
          <leafValues>0.142403051 -0.276162714</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.000601235428</internalNodes>
          <leafValues>-0.15726085 0.276092499</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.196307749</internalNodes>
          <leafValues>0.319854647 -0.126716271</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0226120614</internalNodes>
          <leafValues>-0.726599216 0.0468802676</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.00378813269</internalNodes>
          <leafValues>-0.132218152 0.252609849</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.00187529169</internalNodes>
          <leafValues>-0.183799833 0.171006486</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0111712888</internalNodes>
          <leafValues>-0.358059943 0.0849971771</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0034243376</internalNodes>
          <leafValues>0.0968485177 -0.295344681</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.0188762117</internalNodes>
          <leafValues>0.202659681 -0.145352617</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0440601148</internalNodes>
          <leafValues>0.516120851 -0.0612448864</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.00303999893</internalNodes>
          <leafValues>0.124390371 -0.273928136</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.00698075537</internalNodes>
          <leafValues>-0.180792093 0.184880331</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.00197337708</internalNodes>
          <leafValues>-0.0908885822 0.326438189</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.0191854201</internalNodes>
          <leafValues>0.0502908379 -0.547609687</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0366064832</internalNodes>
          <leafValues>-0.722089648 0.0361096449</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.00163550209</internalNodes>
          <leafValues>0.231268927 -0.110378452</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0705530196</internalNodes>
          <leafValues>-0.28746891 0.0933812484</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.37319535</internalNodes>
          <leafValues>-0.582227647 0.0486082919</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0403197184</internalNodes>
          <leafValues>0.368562043 -0.0859255716</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.0126892952</internalNodes>
          <leafValues>0.0561419167 -0.521447361</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.0298798848</internalNodes>
          <leafValues>-0.158018947 0.195416018</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0798621997</internalNodes>
          <leafValues>-0.611595273 0.0434204563</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.0309248175</internalNodes>
          <leafValues>-0.560659289 0.0416707732</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.019647615</internalNodes>
          <leafValues>0.216476351 -0.148298234</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.0361173525</internalNodes>
          <leafValues>-0.376543373 0.0701423883</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.104923092</internalNodes>
          <leafValues>-0.264068782 0.109856077</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00687474525</internalNodes>
          <leafValues>0.0426252969 -0.627647817</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.013771316</internalNodes>
          <leafValues>0.0370194614 -0.499394238</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.015702283</internalNodes>
          <leafValues>0.379245043 -0.0578133129</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.00369974552</internalNodes>
          <leafValues>0.228938252 -0.107272655</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.0013227202</internalNodes>
          <leafValues>0.0750612691 -0.285680145</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.0359660462</internalNodes>
          <leafValues>-0.278882444 0.076561667</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00245929556</internalNodes>
          <leafValues>0.0733847693 -0.293804795</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.0599202812</internalNodes>
          <leafValues>0.0644307211 -0.386301398</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.00981874485</internalNodes>
          <leafValues>-0.325706482 0.0635551363</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.0414060764</internalNodes>
          <leafValues>-0.488231868 0.0447647758</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.0100648664</internalNodes>
          <leafValues>0.0405337811 -0.465003431</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00831481442</internalNodes>
          <leafValues>0.190667063 -0.104850315</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0137010347</internalNodes>
          <leafValues>-0.0788808241 0.263073236</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.0237067901</internalNodes>
          <leafValues>0.220177963 -0.101479247</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.000230350823</internalNodes>
          <leafValues>-0.337894738 0.0672714263</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0227867216</internalNodes>
          <leafValues>0.0459338278 -0.49546659</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.0100534484</internalNodes>
          <leafValues>0.175135791 -0.113064036</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.00106393732</internalNodes>
          <leafValues>-0.0875509903 0.279960543</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.370193958</internalNodes>
          <leafValues>0.666959703 -0.0282718465</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.211087823</internalNodes>
          <leafValues>0.25059849 -0.0754090622</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.0210399739</internalNodes>
          <leafValues>0.153605819 -0.149432868</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.131175131</internalNodes>
          <leafValues>0.0540575758 -0.440017849</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.0201974045</internalNodes>
          <leafValues>-0.477467895 0.0440953895</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0125184553</internalNodes>
          <leafValues>0.0454315543 -0.407189399</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.000763148069</internalNodes>
          <leafValues>0.486244112 -0.0434833281</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.0489534959</internalNodes>
          <leafValues>0.0829652026 -0.263811946</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.027130004</internalNodes>
          <leafValues>-0.0680159852 0.422602415</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.000679019024</internalNodes>
          <leafValues>0.0679579228 -0.304636359</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.356897056</internalNodes>
          <leafValues>0.614866912 -0.0416240431</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.137644708</internalNodes>
          <leafValues>-0.0292231403 0.515350461</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.00534507399</internalNodes>
          <leafValues>0.0298812874 -0.653023601</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0551512018</internalNodes>
          <leafValues>-0.0293128584 0.692097425</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.0128550166</internalNodes>
          <leafValues>0.161947429 -0.11101374</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.000587865419</internalNodes>
          <leafValues>0.0883383453 -0.20121105</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0704967156</internalNodes>
          <leafValues>-0.303329527 0.0642574057</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0106227659</internalNodes>
          <leafValues>-0.0704446137 0.301510572</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.015094731</internalNodes>
          <leafValues>-0.140411109 0.151205644</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.00270011113</internalNodes>
          <leafValues>0.0862570256 -0.244367972</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.00977578573</internalNodes>
          <leafValues>0.1081485 -0.181636393</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.12941882</internalNodes>
          <leafValues>0.0242079739 -0.727913678</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.414573371</internalNodes>
          <leafValues>-0.856222272 0.0158696659</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.000475820794</internalNodes>
          <leafValues>0.0760630816 -0.218371719</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-1.40369916</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 389 -0.667833388</internalNodes>
          <leafValues>0.334318906 -0.261005759</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0412352197</internalNodes>
          <leafValues>0.165725693 -0.391268462</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.00271212962</internalNodes>
          <leafValues>-0.376157761 0.1609115</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0102812629</internalNodes>
          <leafValues>0.105009608 -0.486506939</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.132291436</internalNodes>
          <leafValues>0.105300061 -0.451517999</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0148986019</internalNodes>
          <leafValues>0.0833289325 -0.517339408</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.000154815672</internalNodes>
          <leafValues>0.326019645 -0.146557763</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.0158435572</internalNodes>
          <leafValues>0.0754123107 -0.543940663</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0213743858</internalNodes>
          <leafValues>-0.666219056 0.0545687862</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.186430201</internalNodes>
          <leafValues>0.224219844 -0.14834781</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.0142773129</internalNodes>
          <leafValues>-0.220701545 0.175302282</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00435540406</internalNodes>
          <leafValues>-0.239253581 0.139991805</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.0830468982</internalNodes>
          <leafValues>0.4080998 -0.0839374363</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.0204027742</internalNodes>
          <leafValues>-0.0626526102 0.556581438</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.0383777767</internalNodes>
          <leafValues>-0.0458285585 0.637467802</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.185848892</internalNodes>
          <leafValues>0.191003665 -0.179751188</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.180775881</internalNodes>
          <leafValues>-0.309162289 0.0961609259</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.0615236163</internalNodes>
          <leafValues>0.104030184 -0.319218874</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.0225834604</internalNodes>
          <leafValues>-0.158208981 0.201945588</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.0387092717</internalNodes>
          <leafValues>0.317225546 -0.111410111</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00435957778</internalNodes>
          <leafValues>-0.123921849 0.230354309</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.0467437133</internalNodes>
          <leafValues>-0.666843593 0.0402447283</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.00612188224</internalNodes>
          <leafValues>0.101622187 -0.311036229</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.0153146144</internalNodes>
          <leafValues>0.0434076823 -0.599429786</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.0224688165</internalNodes>
          <leafValues>0.320269942 -0.0888592228</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0133349728</internalNodes>
          <leafValues>0.426455617 -0.0633871704</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.00281374599</internalNodes>
          <leafValues>0.042791415 -0.678963184</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.0013692471</internalNodes>
          <leafValues>0.231112793 -0.123140723</leafValues></_>
        <_>
          <internalNodes>0 -1 417 4.71173698e-05</internalNodes>
          <leafValues>-0.335201919 0.0849074125</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.00199173461</internalNodes>
          <leafValues>-0.123171054 0.254526854</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0145638157</internalNodes>
          <leafValues>0.362275332 -0.078164652</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.889795542</internalNodes>
          <leafValues>0.274010926 -0.105884261</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.00788075291</internalNodes>
          <leafValues>-0.112586409 0.25415498</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0549077243</internalNodes>
          <leafValues>0.0907985121 -0.296531141</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0010652137</internalNodes>
          <leafValues>-0.268432081 0.101455018</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.00142863509</internalNodes>
          <leafValues>-0.13809742 0.180556387</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.0409327038</internalNodes>
          <leafValues>0.342708081 -0.0723792017</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.00413316209</internalNodes>
          <leafValues>0.32930848 -0.0647476837</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.074901849</internalNodes>
          <leafValues>0.072817944 -0.365647286</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.00879907701</internalNodes>
          <leafValues>0.204983726 -0.122067742</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.0126493108</internalNodes>
          <leafValues>-0.131216675 0.169381633</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.00367903477</internalNodes>
          <leafValues>-0.121981561 0.199829191</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0265776962</internalNodes>
          <leafValues>-0.450636208 0.0528782606</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.0285256058</internalNodes>
          <leafValues>0.0470720083 -0.460364252</leafValues></_>
        <_>
          <internalNodes>0 -1 433 0.071339488</internalNodes>
          <leafValues>-0.0302773584 0.899944246</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.0412989631</internalNodes>
          <leafValues>0.0603705011 -0.444766641</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.00221801316</internalNodes>
          <leafValues>-0.0879310891 0.284739524</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0158085227</internalNodes>
          <leafValues>-0.73444277 0.0384386666</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.00353721157</internalNodes>
          <leafValues>-0.428410351 0.0564048439</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.0211354531</internalNodes>
          <leafValues>-0.875761986 0.0269452035</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.052606836</internalNodes>
          <leafValues>-0.0755487457 0.286006778</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.00487973634</internalNodes>
          <leafValues>0.0984472558 -0.219342962</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.0655927733</internalNodes>
          <leafValues>-0.0707035363 0.338123232</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.00758815836</internalNodes>
          <leafValues>0.295123816 -0.0810335129</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.103735805</internalNodes>
          <leafValues>0.104397096 -0.224739999</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.0103463214</internalNodes>
          <leafValues>0.0737219825 -0.368334562</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0269281976</internalNodes>
          <leafValues>0.204086214 -0.139753431</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.0283764955</internalNodes>
          <leafValues>0.276329845 -0.0811803713</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.00467024557</internalNodes>
          <leafValues>-0.127292991 0.158944994</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0135279167</internalNodes>
          <leafValues>-0.0488708764 0.486489564</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.0265901051</internalNodes>
          <leafValues>-0.142643005 0.144379437</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.00320524909</internalNodes>
          <leafValues>-0.164286703 0.146707416</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.00840527192</internalNodes>
          <leafValues>0.180470109 -0.145104602</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.329873234</internalNodes>
          <leafValues>-0.308521062 0.0778336674</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.00205772044</internalNodes>
          <leafValues>0.132608101 -0.170974985</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0579912737</internalNodes>
          <leafValues>0.229252443 -0.098290883</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.022558447</internalNodes>
          <leafValues>-0.0505791791 0.418223441</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.00123742409</internalNodes>
          <leafValues>0.157293662 -0.130815834</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.111615464</internalNodes>
          <leafValues>-0.94632113 0.0225763898</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.000710121822</internalNodes>
          <leafValues>-0.168041229 0.121410921</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.232026249</internalNodes>
          <leafValues>-0.56939292 0.0341638066</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.113405734</internalNodes>
          <leafValues>0.694241047 -0.0348406211</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.122836024</internalNodes>
          <leafValues>-0.0255359709 0.651608109</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.131714419</internalNodes>
          <leafValues>-0.612864316 0.03717421</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>68</maxWeakCount>
      <stageThreshold>-1.34660161</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 463 0.0421573594</internalNodes>
          <leafValues>-0.552123845 0.144037485</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.00359133026</internalNodes>
          <leafValues>-0.39786005 0.144149423</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.173551142</internalNodes>
          <leafValues>0.219356805 -0.237017855</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.00258231442</internalNodes>
          <leafValues>0.144116029 -0.417498231</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.00133007148</internalNodes>
          <leafValues>-0.441833705 0.113254659</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.0542287789</internalNodes>
          <leafValues>-0.583095491 0.0819550678</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0667738467</internalNodes>
          <leafValues>0.107662685 -0.494224042</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.0163413472</internalNodes>
          <leafValues>-0.538581192 0.0867363811</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.0293794014</internalNodes>
          <leafValues>0.0625769645 -0.596383572</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0138279703</internalNodes>
          <leafValues>0.376691103 -0.108506039</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.13425751</internalNodes>
          <leafValues>0.0833324865 -0.504994452</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.00696234172</internalNodes>
          <leafValues>0.161922544 -0.256147921</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.0294592865</internalNodes>
          <leafValues>0.144992262 -0.308712572</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.0162377991</internalNodes>
          <leafValues>-0.0909438729 0.335770756</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.236841962</internalNodes>
          <leafValues>0.277112573 -0.109673224</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.00295381621</internalNodes>
          <leafValues>0.154308766 -0.216327652</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.0158326924</internalNodes>
          <leafValues>0.137747183 -0.276504099</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.00330892019</internalNodes>
          <leafValues>-0.462869227 0.0709536523</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.00607238431</internalNodes>
          <leafValues>-0.0972963497 0.358292431</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.0151182506</internalNodes>
          <leafValues>0.278512239 -0.153062597</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.00759837357</internalNodes>
          <leafValues>-0.06611453 0.40165484</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.00547629781</internalNodes>
          <leafValues>-0.220382988 0.128198922</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.00208877819</internalNodes>
          <leafValues>0.613516808 -0.0451494008</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.00170541788</internalNodes>
          <leafValues>0.0985297412 -0.316420913</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0876104385</internalNodes>
          <leafValues>0.715155661 -0.0385508388</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.00820657052</internalNodes>
          <leafValues>0.247668862 -0.126506463</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.00939536933</internalNodes>
          <leafValues>0.436229765 -0.0642863289</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0143339075</internalNodes>
          <leafValues>0.0457509644 -0.679337204</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.00257401518</internalNodes>
          <leafValues>-0.122482657 0.227759495</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.0204430949</internalNodes>
          <leafValues>0.0674905255 -0.430393487</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0424308553</internalNodes>
          <leafValues>0.218647778 -0.165600404</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.0175261684</internalNodes>
          <leafValues>0.52594763 -0.0553557463</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.191709667</internalNodes>
          <leafValues>0.04550834 -0.710194826</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.00992713869</internalNodes>
          <leafValues>0.0875988677 -0.261216789</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.0121755591</internalNodes>
          <leafValues>0.100271031 -0.288841605</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.119230561</internalNodes>
          <leafValues>0.0553064719 -0.540078759</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.00876659341</internalNodes>
          <leafValues>-0.292841703 0.0866657048</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.00280551473</internalNodes>
          <leafValues>-0.065689683 0.408964753</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.0140544083</internalNodes>
          <leafValues>0.0482250825 -0.546492517</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.0714976341</internalNodes>
          <leafValues>-0.336501628 0.0726298243</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.0227450319</internalNodes>
          <leafValues>-0.105787486 0.233295396</leafValues></_>
        <_>
          <internalNodes>0 -1 504 0.0206008069</internalNodes>
          <leafValues>-0.0858417451 0.367454171</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.000534546212</internalNodes>
          <leafValues>0.0725751445 -0.419326872</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.0125538446</internalNodes>
          <leafValues>0.0443946533 -0.562624514</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.0279741194</internalNodes>
          <leafValues>-0.871811926 0.0228421353</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.015912056</internalNodes>
          <leafValues>0.0428179651 -0.493892938</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.0543023795</internalNodes>
          <leafValues>0.103357516 -0.256097585</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.0354015157</internalNodes>
          <leafValues>-0.297853112 0.0834702924</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.230947986</internalNodes>
          <leafValues>-0.743557572 0.0308893211</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.00560044823</internalNodes>
          <leafValues>0.0618187301 -0.379073292</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.010951234</internalNodes>
          <leafValues>-0.110329583 0.211489037</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.0398001075</internalNodes>
          <leafValues>0.368947893 -0.0963625759</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.0406921506</internalNodes>
          <leafValues>-0.0690426528 0.359314948</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.0318043008</internalNodes>
          <leafValues>0.0541057102 -0.452800393</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.00299142348</internalNodes>
          <leafValues>-0.138296857 0.186350986</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.00815513916</internalNodes>
          <leafValues>0.045024354 -0.60468173</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.00267552584</internalNodes>
          <leafValues>0.162691683 -0.150705174</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.0111010894</internalNodes>
          <leafValues>0.0423952118 -0.656998634</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.0225400254</internalNodes>
          <leafValues>-0.423095554 0.0530915298</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.1603764</internalNodes>
          <leafValues>-0.0329292528 0.768875659</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.00170207582</internalNodes>
          <leafValues>0.324542999 -0.072379075</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.0412578322</internalNodes>
          <leafValues>-0.569522262 0.0405037403</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.11533384</internalNodes>
          <leafValues>0.0603298657 -0.366519153</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.0302932411</internalNodes>
          <leafValues>-0.0877182856 0.295381904</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.0250217076</internalNodes>
          <leafValues>-0.0495468713 0.410085499</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.0378164351</internalNodes>
          <leafValues>-0.370093852 0.0605519637</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.25556919</internalNodes>
          <leafValues>0.0257251989 -0.784389496</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.00365371211</internalNodes>
          <leafValues>0.109032296 -0.21249868</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 9 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 9 -1.0</_><_>6 6 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 12 -1.0</_><_>12 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 12 15 -1.0</_><_>5 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 10 9 -1.0</_><_>5 6 10 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 5 -1.0</_><_>0 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 6 12 -1.0</_><_>4 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 9 -1.0</_><_>6 7 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 2 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 10 -1.0</_><_>8 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 1 6 -1.0</_><_>13 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 12 -1.0</_><_>7 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 3 -1.0</_><_>5 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 6 -1.0</_><_>10 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 14 3 -1.0</_><_>0 8 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 3 -1.0</_><_>2 8 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 3 -1.0</_><_>0 7 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 5 -1.0</_><_>12 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 6 -1.0</_><_>8 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 12 -1.0</_><_>0 2 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 8 10 -1.0</_><_>2 2 4 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 9 -1.0</_><_>13 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 5 -1.0</_><_>2 3 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 2 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 12 9 -1.0</_><_>1 3 12 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 15 -1.0</_><_>0 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 1 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 12 -1.0</_><_>7 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 4 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 4 5 -1.0</_><_>8 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 9 -1.0</_><_>1 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 4 -1.0</_><_>3 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 10 -1.0</_><_>12 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 3 -1.0</_><_>6 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 6 -1.0</_><_>5 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 14 -1.0</_><_>2 1 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 6 -1.0</_><_>6 6 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 1 -1.0</_><_>8 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 5 3 -1.0</_><_>7 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 11 -1.0</_><_>12 0 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 3 -1.0</_><_>11 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 6 -1.0</_><_>1 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 6 16 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 3 -1.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 9 -1.0</_><_>0 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 2 -1.0</_><_>8 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 15 -1.0</_><_>2 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 10 -1.0</_><_>0 1 6 5 2.0</_><_>6 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 6 -1.0</_><_>5 7 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>12 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 9 -1.0</_><_>14 4 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 2 4 -1.0</_><_>4 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 2 6 -1.0</_><_>8 12 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 10 -1.0</_><_>2 1 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 3 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 2 -1.0</_><_>6 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 4 -1.0</_><_>1 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 1 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 7 6 -1.0</_><_>0 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 3 -1.0</_><_>2 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 1 6 -1.0</_><_>13 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 5 -1.0</_><_>5 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 9 -1.0</_><_>0 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>6 8 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>12 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 12 -1.0</_><_>1 3 1 6 2.0</_><_>2 9 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 6 -1.0</_><_>2 5 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 1 -1.0</_><_>2 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 10 4 -1.0</_><_>5 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 3 -1.0</_><_>14 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 2 -1.0</_><_>6 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 12 -1.0</_><_>2 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 5 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 7 -1.0</_><_>6 7 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 7 -1.0</_><_>0 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>1 6 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 4 -1.0</_><_>9 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 8 -1.0</_><_>0 7 6 4 2.0</_><_>6 11 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 6 -1.0</_><_>5 12 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 6 -1.0</_><_>7 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 12 -1.0</_><_>12 4 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 11 -1.0</_><_>2 5 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 5 -1.0</_><_>11 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 8 9 -1.0</_><_>0 2 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 4 6 -1.0</_><_>3 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 8 6 -1.0</_><_>4 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 4 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 12 -1.0</_><_>3 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 2 4 -1.0</_><_>10 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 4 -1.0</_><_>0 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 6 -1.0</_><_>11 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 12 -1.0</_><_>14 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 4 3 -1.0</_><_>4 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 2 -1.0</_><_>6 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 3 -1.0</_><_>4 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 6 -1.0</_><_>3 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 5 -1.0</_><_>12 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 5 2 -1.0</_><_>4 14 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>2 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 3 -1.0</_><_>3 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 15 12 -1.0</_><_>1 6 15 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 14 -1.0</_><_>0 0 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 2 -1.0</_><_>6 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 5 -1.0</_><_>3 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 5 15 -1.0</_><_>0 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 1 -1.0</_><_>11 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 5 -1.0</_><_>3 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 4 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 0 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 11 -1.0</_><_>1 0 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 2 -1.0</_><_>7 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 2 -1.0</_><_>6 5 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 3 6 -1.0</_><_>9 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 2 3 -1.0</_><_>5 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 7 -1.0</_><_>12 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 4 -1.0</_><_>2 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 8 -1.0</_><_>6 7 5 4 2.0</_><_>11 11 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 15 6 -1.0</_><_>5 3 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 3 1 3 2.0</_><_>1 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 9 12 -1.0</_><_>3 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 5 -1.0</_><_>11 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 5 -1.0</_><_>0 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 12 -1.0</_><_>14 3 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 2 -1.0</_><_>4 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 6 -1.0</_><_>8 6 4 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 5 -1.0</_><_>9 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 3 -1.0</_><_>5 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 9 6 -1.0</_><_>5 10 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 2 -1.0</_><_>4 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 1 2 -1.0</_><_>10 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 9 -1.0</_><_>1 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 3 -1.0</_><_>9 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 3 -1.0</_><_>9 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 12 -1.0</_><_>8 4 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 2 -1.0</_><_>1 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 5 12 -1.0</_><_>0 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 11 -1.0</_><_>12 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 8 -1.0</_><_>0 3 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>6 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 2 -1.0</_><_>11 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 9 -1.0</_><_>7 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 2 -1.0</_><_>6 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 12 -1.0</_><_>13 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 10 -1.0</_><_>12 5 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 5 -1.0</_><_>3 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 9 -1.0</_><_>1 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 4 -1.0</_><_>11 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>2 4 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 8 -1.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 8 -1.0</_><_>1 2 1 4 2.0</_><_>2 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 8 4 -1.0</_><_>4 2 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 4 -1.0</_><_>4 9 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>5 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 10 -1.0</_><_>2 6 6 5 2.0</_><_>8 11 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 2 -1.0</_><_>7 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 4 -1.0</_><_>8 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 6 -1.0</_><_>9 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 8 -1.0</_><_>14 7 1 4 2.0</_><_>15 11 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 4 -1.0</_><_>5 6 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 6 -1.0</_><_>5 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 4 -1.0</_><_>7 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 3 -1.0</_><_>10 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 12 -1.0</_><_>2 0 4 6 2.0</_><_>6 6 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 8 6 -1.0</_><_>3 10 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 7 -1.0</_><_>2 9 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 2 -1.0</_><_>7 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 6 -1.0</_><_>11 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 12 -1.0</_><_>13 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 6 -1.0</_><_>6 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 3 -1.0</_><_>4 9 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 12 -1.0</_><_>15 1 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 9 13 -1.0</_><_>10 3 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 1 3 -1.0</_><_>1 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 9 -1.0</_><_>12 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 13 2 -1.0</_><_>0 0 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 8 -1.0</_><_>1 6 6 4 2.0</_><_>7 10 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 10 -1.0</_><_>3 0 5 5 2.0</_><_>8 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 12 6 -1.0</_><_>4 12 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 4 -1.0</_><_>9 9 2 2 2.0</_><_>11 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 15 2 -1.0</_><_>5 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 15 12 -1.0</_><_>5 6 5 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 9 -1.0</_><_>14 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 12 -1.0</_><_>6 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 6 -1.0</_><_>8 6 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 9 -1.0</_><_>0 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 11 -1.0</_><_>9 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 4 -1.0</_><_>3 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 3 -1.0</_><_>5 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 7 -1.0</_><_>1 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 9 -1.0</_><_>13 8 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 4 -1.0</_><_>8 9 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 5 -1.0</_><_>6 3 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 10 -1.0</_><_>5 1 1 5 2.0</_><_>6 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 8 -1.0</_><_>0 1 2 4 2.0</_><_>2 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 6 -1.0</_><_>11 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 9 -1.0</_><_>12 1 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 9 -1.0</_><_>1 1 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 3 -1.0</_><_>7 5 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 4 -1.0</_><_>6 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 12 -1.0</_><_>14 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 8 8 -1.0</_><_>3 4 4 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 9 3 -1.0</_><_>9 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 2 -1.0</_><_>11 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 10 6 -1.0</_><_>4 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 12 -1.0</_><_>4 4 6 6 2.0</_><_>10 10 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 6 -1.0</_><_>4 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 10 6 -1.0</_><_>6 3 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 11 6 -1.0</_><_>2 8 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>2 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 4 -1.0</_><_>15 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 4 -1.0</_><_>0 1 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 4 -1.0</_><_>3 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 3 12 -1.0</_><_>11 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 2 -1.0</_><_>5 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 3 -1.0</_><_>5 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 2 -1.0</_><_>5 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 6 12 -1.0</_><_>1 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 6 -1.0</_><_>4 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 1 4 2.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 6 -1.0</_><_>8 7 2 3 2.0</_><_>10 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>8 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 7 -1.0</_><_>7 6 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>11 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 4 4 -1.0</_><_>7 11 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 4 -1.0</_><_>2 7 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 5 -1.0</_><_>13 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 3 -1.0</_><_>12 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 6 -1.0</_><_>9 7 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 6 -1.0</_><_>2 7 6 3 2.0</_><_>8 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 2 -1.0</_><_>0 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 4 -1.0</_><_>5 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 6 -1.0</_><_>2 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 9 -1.0</_><_>3 7 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>0 5 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 4 -1.0</_><_>5 8 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 8 2 -1.0</_><_>7 11 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 7 -1.0</_><_>7 6 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 7 3 -1.0</_><_>5 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 9 -1.0</_><_>7 10 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 5 10 -1.0</_><_>6 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>12 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 6 -1.0</_><_>0 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>8 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 1 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 8 -1.0</_><_>2 5 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 12 -1.0</_><_>2 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 10 -1.0</_><_>12 0 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>6 9 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 8 -1.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 5 -1.0</_><_>4 7 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 8 -1.0</_><_>0 5 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 1 10 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 4 6 -1.0</_><_>9 8 2 3 2.0</_><_>11 11 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 3 3 -1.0</_><_>6 6 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 3 -1.0</_><_>4 6 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 8 4 -1.0</_><_>3 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 4 -1.0</_><_>10 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 10 12 -1.0</_><_>3 1 5 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 7 -1.0</_><_>6 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 2 -1.0</_><_>6 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>7 7 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 3 -1.0</_><_>6 5 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 9 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 4 -1.0</_><_>2 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 7 4 -1.0</_><_>6 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 4 -1.0</_><_>5 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 1 6 -1.0</_><_>14 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 3 -1.0</_><_>0 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 7 -1.0</_><_>2 7 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 4 -1.0</_><_>3 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 12 -1.0</_><_>0 2 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 7 -1.0</_><_>11 3 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 8 -1.0</_><_>14 4 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 15 -1.0</_><_>11 1 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 6 -1.0</_><_>12 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 3 -1.0</_><_>9 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 12 8 -1.0</_><_>5 3 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 5 2 -1.0</_><_>11 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 4 -1.0</_><_>11 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 10 -1.0</_><_>4 6 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 12 -1.0</_><_>8 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 1 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 6 -1.0</_><_>0 3 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 2 2 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 6 -1.0</_><_>4 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 3 -1.0</_><_>4 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 9 15 -1.0</_><_>10 1 3 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 8 2 -1.0</_><_>2 0 4 1 2.0</_><_>6 1 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 2 -1.0</_><_>6 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 6 6 -1.0</_><_>6 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 1 2 -1.0</_><_>7 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 12 4 -1.0</_><_>4 9 6 2 2.0</_><_>10 11 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 1 6 -1.0</_><_>7 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 9 -1.0</_><_>11 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 8 2 -1.0</_><_>3 10 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 10 4 -1.0</_><_>3 2 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 8 -1.0</_><_>5 1 5 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 8 -1.0</_><_>1 0 1 4 2.0</_><_>2 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 12 -1.0</_><_>2 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 5 2.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 5 -1.0</_><_>2 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 5 -1.0</_><_>3 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 10 -1.0</_><_>15 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>5 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 6 -1.0</_><_>9 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 6 -1.0</_><_>13 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 1 -1.0</_><_>8 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 9 -1.0</_><_>3 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 11 -1.0</_><_>4 4 4 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 6 -1.0</_><_>3 9 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 11 3 -1.0</_><_>2 9 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 8 4 -1.0</_><_>1 6 4 2 2.0</_><_>5 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 6 9 -1.0</_><_>9 0 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 7 -1.0</_><_>2 4 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 2 -1.0</_><_>1 0 2 1 2.0</_><_>3 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 4 -1.0</_><_>4 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 12 -1.0</_><_>6 8 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 6 5 -1.0</_><_>10 2 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 8 -1.0</_><_>3 4 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 10 -1.0</_><_>0 1 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 1 -1.0</_><_>8 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 9 6 -1.0</_><_>8 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 10 2 -1.0</_><_>0 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 5 15 -1.0</_><_>0 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 9 13 -1.0</_><_>10 3 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 6 -1.0</_><_>12 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 3 -1.0</_><_>10 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 9 -1.0</_><_>15 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 6 8 -1.0</_><_>3 2 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 8 -1.0</_><_>12 2 2 4 2.0</_><_>14 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 4 -1.0</_><_>11 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 2 3 -1.0</_><_>3 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 12 -1.0</_><_>12 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 15 -1.0</_><_>14 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 3 -1.0</_><_>4 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 3 -1.0</_><_>5 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 9 6 -1.0</_><_>4 10 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 9 -1.0</_><_>7 6 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 3 -1.0</_><_>1 8 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 2 6 -1.0</_><_>3 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 2 -1.0</_><_>7 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 8 -1.0</_><_>0 5 6 4 2.0</_><_>6 9 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 1 5 2.0</_><_>1 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 12 -1.0</_><_>13 2 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 12 -1.0</_><_>11 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 3 -1.0</_><_>9 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 3 -1.0</_><_>2 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 6 -1.0</_><_>2 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 4 -1.0</_><_>0 3 1 2 2.0</_><_>1 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 6 -1.0</_><_>0 4 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 2 -1.0</_><_>9 6 1 1 2.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 4 -1.0</_><_>6 4 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 9 13 -1.0</_><_>3 3 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 9 -1.0</_><_>7 6 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 7 -1.0</_><_>1 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 4 12 -1.0</_><_>11 0 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 5 -1.0</_><_>4 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 4 -1.0</_><_>0 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 12 -1.0</_><_>12 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 4 3 -1.0</_><_>8 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 8 5 -1.0</_><_>0 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 4 -1.0</_><_>9 9 3 2 2.0</_><_>12 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 6 -1.0</_><_>3 6 5 3 2.0</_><_>8 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 6 -1.0</_><_>7 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 15 -1.0</_><_>15 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 4 -1.0</_><_>12 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 14 4 2 -1.0</_><_>12 14 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 6 -1.0</_><_>2 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 2 -1.0</_><_>2 5 3 1 2.0</_><_>5 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 6 -1.0</_><_>5 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 2 -1.0</_><_>11 4 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 10 3 4 -1.0</_><_>14 10 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 3 -1.0</_><_>6 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 4 6 -1.0</_><_>9 10 2 3 2.0</_><_>11 13 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 1 -1.0</_><_>3 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 3 -1.0</_><_>13 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 6 -1.0</_><_>14 3 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 4 4 -1.0</_><_>11 5 2 2 2.0</_><_>13 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 13 6 -1.0</_><_>3 8 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 10 -1.0</_><_>2 6 1 5 2.0</_><_>3 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 10 -1.0</_><_>0 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 10 -1.0</_><_>3 3 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 6 -1.0</_><_>2 3 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 10 -1.0</_><_>10 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 6 3 -1.0</_><_>5 1 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 8 -1.0</_><_>4 6 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 9 -1.0</_><_>1 8 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 6 -1.0</_><_>2 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 2 -1.0</_><_>0 2 1 1 2.0</_><_>1 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 2 10 -1.0</_><_>5 1 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 6 10 -1.0</_><_>1 5 3 5 2.0</_><_>4 10 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 2 -1.0</_><_>3 7 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 12 -1.0</_><_>2 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 4 -1.0</_><_>5 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 3 -1.0</_><_>8 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 6 -1.0</_><_>7 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 9 2 -1.0</_><_>5 7 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 10 -1.0</_><_>12 1 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 1 -1.0</_><_>6 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 4 3 -1.0</_><_>0 13 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 15 2 -1.0</_><_>1 10 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 4 -1.0</_><_>4 4 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 6 -1.0</_><_>3 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 2 -1.0</_><_>4 7 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 6 -1.0</_><_>2 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 8 -1.0</_><_>3 3 6 4 2.0</_><_>9 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 16 -1.0</_><_>2 0 6 8 2.0</_><_>8 8 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 5 -1.0</_><_>14 5 1 5 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
