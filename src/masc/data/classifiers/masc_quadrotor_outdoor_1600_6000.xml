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
  <stageNum>18</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.06211925</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.545384288</internalNodes>
          <leafValues>0.947799504 -0.776060045</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.269486099</internalNodes>
          <leafValues>0.894013941 -0.39086619</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.00586978579</internalNodes>
          <leafValues>-0.227613688 0.635599971</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.00154661003</internalNodes>
          <leafValues>-0.242675394 0.471040189</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.012268099</internalNodes>
          <leafValues>-0.162198901 0.73916471</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.0217537899</internalNodes>
          <leafValues>0.37619409 -0.33078137</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0130338725</internalNodes>
          <leafValues>-0.160151556 0.725213051</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0045813527</internalNodes>
          <leafValues>0.455108017 -0.260679215</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.00725915423</internalNodes>
          <leafValues>-0.139834672 0.56809479</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.10181123</internalNodes>
          <leafValues>-0.256622463 0.346559107</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.99373817</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 10 -0.217217207</internalNodes>
          <leafValues>0.916000366 -0.698215723</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.0261597168</internalNodes>
          <leafValues>0.625574589 -0.542102039</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.172470495</internalNodes>
          <leafValues>0.694572628 -0.272473752</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00190703187</internalNodes>
          <leafValues>0.351557285 -0.278862387</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.0139713502</internalNodes>
          <leafValues>-0.156676263 0.516867757</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.00588597357</internalNodes>
          <leafValues>0.468850136 -0.196047023</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00504799653</internalNodes>
          <leafValues>-0.28985393 0.290086955</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.00107498141</internalNodes>
          <leafValues>-0.239707425 0.322206944</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0101726074</internalNodes>
          <leafValues>0.646051645 -0.124926001</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00975368544</internalNodes>
          <leafValues>0.568547606 -0.117262259</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.00320591358</internalNodes>
          <leafValues>-0.198972717 0.382625818</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.00296823075</internalNodes>
          <leafValues>-0.29678461 0.233456701</leafValues></_>
        <_>
          <internalNodes>0 -1 22 0.117110506</internalNodes>
          <leafValues>0.0855149031 -0.642254829</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.00147914339</internalNodes>
          <leafValues>-0.59430182 0.0779322013</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.00983982999</internalNodes>
          <leafValues>-0.124012932 0.418380678</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.00110662822</internalNodes>
          <leafValues>-0.143642813 0.335498333</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.00267806603</internalNodes>
          <leafValues>-0.135422856 0.313568771</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.00139587431</internalNodes>
          <leafValues>-0.241176546 0.209059849</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.0125391167</internalNodes>
          <leafValues>0.169363156 -0.275586426</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.66480434</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 29 -0.183360934</internalNodes>
          <leafValues>0.863533974 -0.715439439</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.0758049786</internalNodes>
          <leafValues>0.625283778 -0.513604879</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.243506119</internalNodes>
          <leafValues>0.710450709 -0.144040287</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.00560443336</internalNodes>
          <leafValues>0.284407079 -0.303925186</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.011672792</internalNodes>
          <leafValues>0.595041633 -0.134554088</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.0210679285</internalNodes>
          <leafValues>0.423114955 -0.159339786</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00319038727</internalNodes>
          <leafValues>0.540918708 -0.133552939</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.145434245</internalNodes>
          <leafValues>-0.263473958 0.228795275</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.00613937667</internalNodes>
          <leafValues>-0.163812667 0.38063699</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.00249703997</internalNodes>
          <leafValues>-0.154617175 0.336252064</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.00435628137</internalNodes>
          <leafValues>0.533810258 -0.094024688</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0638633519</internalNodes>
          <leafValues>-0.655659437 0.0877495483</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0171118863</internalNodes>
          <leafValues>0.0893850848 -0.52238524</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.00204812642</internalNodes>
          <leafValues>-0.169239208 0.297705024</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.00128127972</internalNodes>
          <leafValues>-0.213279754 0.236803308</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.00276128436</internalNodes>
          <leafValues>-0.132911652 0.379244745</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.00156068336</internalNodes>
          <leafValues>-0.219091505 0.223694816</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.0684343427</internalNodes>
          <leafValues>-0.749020517 0.0546319708</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.00338771823</internalNodes>
          <leafValues>0.303386182 -0.149478287</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.00500595942</internalNodes>
          <leafValues>-0.144215167 0.3082757</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.105095237</internalNodes>
          <leafValues>-0.0611653626 0.699130177</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.75174546</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 50 -0.893504858</internalNodes>
          <leafValues>0.880864561 -0.70992136</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.108526871</internalNodes>
          <leafValues>0.640315771 -0.366400778</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.00814750884</internalNodes>
          <leafValues>-0.278351843 0.378232747</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0112617631</internalNodes>
          <leafValues>0.514999509 -0.189567029</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0195054002</internalNodes>
          <leafValues>0.470812261 -0.152821347</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0171925984</internalNodes>
          <leafValues>-0.119124085 0.556892157</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.00077096594</internalNodes>
          <leafValues>0.253244787 -0.254193068</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.020398818</internalNodes>
          <leafValues>-0.44435069 0.136501506</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.00202879496</internalNodes>
          <leafValues>0.449367195 -0.14920491</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.00506828725</internalNodes>
          <leafValues>-0.121686876 0.396979034</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.00620624144</internalNodes>
          <leafValues>-0.158215225 0.33473888</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.113140412</internalNodes>
          <leafValues>-0.0680421367 0.673321187</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0121860076</internalNodes>
          <leafValues>-0.116062783 0.386724919</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.00350200874</internalNodes>
          <leafValues>-0.172165319 0.298015356</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.1613722</internalNodes>
          <leafValues>0.0604317002 -0.730881333</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.00533660781</internalNodes>
          <leafValues>0.455705792 -0.111698098</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.00301587023</internalNodes>
          <leafValues>-0.334275872 0.126667082</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.406674385</internalNodes>
          <leafValues>0.0690305233 -0.550067365</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.0930877477</internalNodes>
          <leafValues>-0.616850793 0.0595335141</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.00206639175</internalNodes>
          <leafValues>-0.558933377 0.0645531192</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00469179079</internalNodes>
          <leafValues>0.197068021 -0.205103531</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.00160897453</internalNodes>
          <leafValues>0.0919036865 -0.419812739</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00219553011</internalNodes>
          <leafValues>-0.124011561 0.341024071</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.00198777881</internalNodes>
          <leafValues>-0.119433254 0.337947935</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.61090779</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 74 -0.252492249</internalNodes>
          <leafValues>0.716387987 -0.62815249</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.156632498</internalNodes>
          <leafValues>0.460086286 -0.445201546</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.00562369265</internalNodes>
          <leafValues>0.300322503 -0.386937708</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.528959513</internalNodes>
          <leafValues>0.589146912 -0.164692089</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0210256092</internalNodes>
          <leafValues>-0.438434899 0.201559201</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.00152736937</internalNodes>
          <leafValues>0.217652455 -0.27972427</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.000177272304</internalNodes>
          <leafValues>0.241630018 -0.238777086</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.1065007</internalNodes>
          <leafValues>-0.55963701 0.10909339</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0962333679</internalNodes>
          <leafValues>0.100845583 -0.647566915</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00431641424</internalNodes>
          <leafValues>-0.205485925 0.232469633</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.000491464161</internalNodes>
          <leafValues>-0.163862333 0.276440978</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.00395417307</internalNodes>
          <leafValues>-0.711065531 0.059771616</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.00100935553</internalNodes>
          <leafValues>0.274059087 -0.16605334</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.0018090778</internalNodes>
          <leafValues>-0.30894348 0.163282782</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.0364630446</internalNodes>
          <leafValues>-0.0711599886 0.574959815</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.0155971581</internalNodes>
          <leafValues>0.338276684 -0.13023439</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.00183136889</internalNodes>
          <leafValues>-0.169529065 0.270206988</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.0248484109</internalNodes>
          <leafValues>-0.0776488259 0.575454175</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.0121073117</internalNodes>
          <leafValues>0.111444905 -0.353143841</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.00228542765</internalNodes>
          <leafValues>0.0657393038 -0.511060536</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.0554638356</internalNodes>
          <leafValues>-0.565496743 0.0584085062</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.00269654649</internalNodes>
          <leafValues>0.331813723 -0.126982629</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00195285655</internalNodes>
          <leafValues>-0.208968267 0.213347733</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.0083754044</internalNodes>
          <leafValues>0.0572177246 -0.559515655</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0048861606</internalNodes>
          <leafValues>0.161999747 -0.210409269</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.0723941475</internalNodes>
          <leafValues>-0.352647215 0.0895490274</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0114570875</internalNodes>
          <leafValues>0.118786059 -0.264861643</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.78777575</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 101 -0.206874132</internalNodes>
          <leafValues>0.843874931 -0.671217501</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.053016156</internalNodes>
          <leafValues>0.733634055 -0.37461853</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.0586029962</internalNodes>
          <leafValues>0.388555527 -0.384890258</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.26534614</internalNodes>
          <leafValues>0.764857948 -0.118462197</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.0117435697</internalNodes>
          <leafValues>-0.119301446 0.474050909</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.0137151107</internalNodes>
          <leafValues>-0.108682707 0.454803348</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.013040999</internalNodes>
          <leafValues>0.524595499 -0.105314113</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00729960203</internalNodes>
          <leafValues>-0.215484858 0.219804659</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.00603135489</internalNodes>
          <leafValues>-0.277404696 0.193190292</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.00102496729</internalNodes>
          <leafValues>0.313794613 -0.178381428</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.0201157369</internalNodes>
          <leafValues>0.433316231 -0.122384012</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.00602037087</internalNodes>
          <leafValues>0.391830176 -0.136080563</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00211159931</internalNodes>
          <leafValues>-0.753384352 0.0582369752</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0121577624</internalNodes>
          <leafValues>0.510927141 -0.0919813886</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.00170852733</internalNodes>
          <leafValues>0.116576925 -0.383093357</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.00391052477</internalNodes>
          <leafValues>0.453800052 -0.100450926</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0370950811</internalNodes>
          <leafValues>0.580300927 -0.0721580908</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.271254689</internalNodes>
          <leafValues>-0.579943359 0.079759568</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00970153511</internalNodes>
          <leafValues>-0.125937521 0.34011957</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.1317783</internalNodes>
          <leafValues>0.0889852047 -0.457686335</leafValues></_>
        <_>
          <internalNodes>0 -1 121 1.00222468</internalNodes>
          <leafValues>0.0515473261 -0.716685414</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.00731983082</internalNodes>
          <leafValues>0.0814363435 -0.422078937</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.00113176694</internalNodes>
          <leafValues>-0.515402973 0.0620429963</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0235314891</internalNodes>
          <leafValues>-0.219742268 0.139721125</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.7636832</internalNodes>
          <leafValues>0.605998516 -0.0593593195</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.206874132</internalNodes>
          <leafValues>-0.333903074 0.121455252</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.000693543348</internalNodes>
          <leafValues>-0.21254462 0.161093831</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.61243045</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 128 -1.03387356</internalNodes>
          <leafValues>0.791562319 -0.603465974</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00727998558</internalNodes>
          <leafValues>0.382526875 -0.521072805</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.011929974</internalNodes>
          <leafValues>0.338057339 -0.391452104</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.0324136391</internalNodes>
          <leafValues>-0.34223634 0.227411419</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.00535471458</internalNodes>
          <leafValues>0.314330429 -0.236303717</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00238751201</internalNodes>
          <leafValues>-0.10909953 0.501870453</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.0073245177</internalNodes>
          <leafValues>0.304058313 -0.170858055</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.00719642965</internalNodes>
          <leafValues>-0.193416506 0.351400822</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.219932154</internalNodes>
          <leafValues>0.0723450333 -0.659001172</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.395071685</internalNodes>
          <leafValues>-0.843851209 0.0382212363</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0130780479</internalNodes>
          <leafValues>0.315597087 -0.156076714</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.155887559</internalNodes>
          <leafValues>0.0830903649 -0.484902322</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.132663667</internalNodes>
          <leafValues>-0.984229565 0.0345800444</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.333710849</internalNodes>
          <leafValues>-0.819448471 0.0355649479</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0121214213</internalNodes>
          <leafValues>-0.386325866 0.0911250636</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.00236320077</internalNodes>
          <leafValues>-0.199780747 0.177630916</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.00734758144</internalNodes>
          <leafValues>0.533445776 -0.0653289855</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00605655788</internalNodes>
          <leafValues>0.160382673 -0.265987724</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.00369416713</internalNodes>
          <leafValues>-0.141147137 0.282669693</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.111796409</internalNodes>
          <leafValues>0.0556125753 -0.673551619</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.00545792468</internalNodes>
          <leafValues>-0.135642633 0.27300185</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00451798923</internalNodes>
          <leafValues>0.392135948 -0.0887706578</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.000624027511</internalNodes>
          <leafValues>0.146812648 -0.240389392</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00106129376</internalNodes>
          <leafValues>-0.129744723 0.278037488</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.00398381799</internalNodes>
          <leafValues>-0.118315712 0.295371503</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.0246350504</internalNodes>
          <leafValues>-0.0411402881 0.730874956</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.00100916927</internalNodes>
          <leafValues>-0.130507618 0.235676557</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00146330695</internalNodes>
          <leafValues>0.291629314 -0.119744249</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0805587769</internalNodes>
          <leafValues>-0.788921893 0.0402546078</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.00671792123</internalNodes>
          <leafValues>0.0431144051 -0.562415361</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.242316738</internalNodes>
          <leafValues>0.0567356907 -0.451360524</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.44171309</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 159 -0.847899318</internalNodes>
          <leafValues>0.574336052 -0.482481033</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.11917226</internalNodes>
          <leafValues>0.366130054 -0.348895252</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.00303326407</internalNodes>
          <leafValues>-0.364190727 0.342318356</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.00393237593</internalNodes>
          <leafValues>0.176149398 -0.403240591</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.000469962775</internalNodes>
          <leafValues>0.317710996 -0.195739731</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.069452405</internalNodes>
          <leafValues>0.425495893 -0.113300852</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.000513999199</internalNodes>
          <leafValues>0.311480075 -0.150604844</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0638238192</internalNodes>
          <leafValues>-0.467898309 0.107316576</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.00635412056</internalNodes>
          <leafValues>-0.77270472 0.0464741588</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.00715805404</internalNodes>
          <leafValues>-0.11053431 0.380687237</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.0092901513</internalNodes>
          <leafValues>0.207910553 -0.206623852</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0418042839</internalNodes>
          <leafValues>0.0927088708 -0.445664108</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.0138367284</internalNodes>
          <leafValues>0.266514868 -0.161418304</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.00875566155</internalNodes>
          <leafValues>-0.568467379 0.0744123906</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.0178672448</internalNodes>
          <leafValues>0.0979853421 -0.380229503</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0030562873</internalNodes>
          <leafValues>0.234457821 -0.157608181</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.0296297278</internalNodes>
          <leafValues>-0.669022322 0.0562047213</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.154715687</internalNodes>
          <leafValues>-0.719131351 0.0433180928</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.00221692445</internalNodes>
          <leafValues>-0.120019503 0.278738797</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0038661079</internalNodes>
          <leafValues>0.209761426 -0.166850135</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.0815112144</internalNodes>
          <leafValues>0.08316347 -0.377440065</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.00127215998</internalNodes>
          <leafValues>0.229265973 -0.143286616</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0127919521</internalNodes>
          <leafValues>-0.948313117 0.0307328682</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0134195732</internalNodes>
          <leafValues>-0.576457322 0.0406465754</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0962671191</internalNodes>
          <leafValues>0.050378304 -0.517590582</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0681322291</internalNodes>
          <leafValues>-0.846426308 0.0253764652</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.110933304</internalNodes>
          <leafValues>-0.454763144 0.0484166667</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.00386228412</internalNodes>
          <leafValues>0.0458365083 -0.476978391</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.0137966527</internalNodes>
          <leafValues>0.0486645252 -0.468714535</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.0126290573</internalNodes>
          <leafValues>0.375071108 -0.0731610656</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.00783203542</internalNodes>
          <leafValues>0.0815046653 -0.318429679</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.000243099581</internalNodes>
          <leafValues>0.146967083 -0.168227792</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.0041190912</internalNodes>
          <leafValues>-0.125687093 0.200622082</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.000653206953</internalNodes>
          <leafValues>0.231897876 -0.120081984</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0520541035</internalNodes>
          <leafValues>-0.466416597 0.0486263782</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.0212311223</internalNodes>
          <leafValues>-0.325005203 0.0764388815</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.00592496898</internalNodes>
          <leafValues>0.101518236 -0.223095</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.00203918526</internalNodes>
          <leafValues>-0.12552844 0.207051411</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.000560984365</internalNodes>
          <leafValues>-0.140603721 0.173016831</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.000525182812</internalNodes>
          <leafValues>0.27351892 -0.143669575</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.0635673255</internalNodes>
          <leafValues>-0.144275621 0.159919426</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0109007973</internalNodes>
          <leafValues>-0.462702751 0.0530139841</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.000518507208</internalNodes>
          <leafValues>0.159883931 -0.145846114</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00104928948</internalNodes>
          <leafValues>0.171254858 -0.137877196</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0121903308</internalNodes>
          <leafValues>0.29042697 -0.080501385</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.0326993838</internalNodes>
          <leafValues>0.0396478474 -0.591650486</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.000927317422</internalNodes>
          <leafValues>0.130167991 -0.158830747</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.43377078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 206 -0.44834888</internalNodes>
          <leafValues>0.499010563 -0.50977087</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00282418146</internalNodes>
          <leafValues>-0.415562212 0.268253624</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.111029215</internalNodes>
          <leafValues>0.188378066 -0.425947785</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.028567154</internalNodes>
          <leafValues>0.200030476 -0.43076244</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.00928862207</internalNodes>
          <leafValues>-0.190853611 0.328433484</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.00625421666</internalNodes>
          <leafValues>0.470617145 -0.100435913</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00950611569</internalNodes>
          <leafValues>0.278731495 -0.158899769</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.00132489391</internalNodes>
          <leafValues>-0.262361765 0.164470837</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.110720858</internalNodes>
          <leafValues>-0.650112808 0.0671799928</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.0255471766</internalNodes>
          <leafValues>0.0616456755 -0.580322921</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.00421333918</internalNodes>
          <leafValues>-0.126791552 0.260457635</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00300149736</internalNodes>
          <leafValues>-0.18105258 0.180922359</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.0808543563</internalNodes>
          <leafValues>0.0949311554 -0.358875006</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.00623499509</internalNodes>
          <leafValues>-0.586040497 0.0476859547</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.00580257084</internalNodes>
          <leafValues>0.261305004 -0.126568362</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.00140551722</internalNodes>
          <leafValues>-0.0911922008 0.350372851</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0122859627</internalNodes>
          <leafValues>0.357019812 -0.0783448443</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.0782281309</internalNodes>
          <leafValues>-0.0307456031 0.773626804</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0016020406</internalNodes>
          <leafValues>-0.236002654 0.123229511</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.109023824</internalNodes>
          <leafValues>-0.484513104 0.0541681089</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.0760836452</internalNodes>
          <leafValues>-0.370654821 0.0656144768</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.0398491807</internalNodes>
          <leafValues>-0.811486781 0.0287015028</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.0162655991</internalNodes>
          <leafValues>-0.278543711 0.0860838816</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.107742861</internalNodes>
          <leafValues>0.0532809496 -0.433768213</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.0271333978</internalNodes>
          <leafValues>0.392594337 -0.0655955598</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00457436405</internalNodes>
          <leafValues>0.217472985 -0.102954142</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.120746285</internalNodes>
          <leafValues>0.0724016875 -0.390847057</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.0031034688</internalNodes>
          <leafValues>-0.119028397 0.205271348</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.0124814855</internalNodes>
          <leafValues>0.306978762 -0.0833176002</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.00148401223</internalNodes>
          <leafValues>0.344557881 -0.0678980425</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0343324989</internalNodes>
          <leafValues>-0.238791645 0.100390516</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.00138631556</internalNodes>
          <leafValues>0.0350294709 -0.583657861</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.012086845</internalNodes>
          <leafValues>-0.0709829703 0.292557567</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.00236822385</internalNodes>
          <leafValues>0.169307157 -0.140779912</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.0721072555</internalNodes>
          <leafValues>-0.244239092 0.0922636017</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.353834867</internalNodes>
          <leafValues>-0.684781134 0.0293634851</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.00295871403</internalNodes>
          <leafValues>-0.12231382 0.175613984</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.0268679522</internalNodes>
          <leafValues>-0.802443266 0.0258738268</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.00330936513</internalNodes>
          <leafValues>0.0376486816 -0.459907502</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0039717108</internalNodes>
          <leafValues>0.131949514 -0.167280674</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.201011822</internalNodes>
          <leafValues>0.02674721 -0.830012798</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.055018492</internalNodes>
          <leafValues>0.0186400656 -0.792351127</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00283247372</internalNodes>
          <leafValues>-0.0753935575 0.287459195</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0209170021</internalNodes>
          <leafValues>0.0294601787 -0.753547966</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.00197208859</internalNodes>
          <leafValues>-0.109612688 0.176151961</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0998966172</internalNodes>
          <leafValues>-0.402689874 0.0543548614</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.00298649166</internalNodes>
          <leafValues>-0.542035699 0.0333710723</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00082450622</internalNodes>
          <leafValues>0.196434334 -0.130879864</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.0173961148</internalNodes>
          <leafValues>0.025977524 -0.748488963</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.00122928491</internalNodes>
          <leafValues>0.122142293 -0.152483702</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0669106022</internalNodes>
          <leafValues>-0.495786041 0.0403177142</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.000478117407</internalNodes>
          <leafValues>-0.287042856 0.0631978735</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0322625004</internalNodes>
          <leafValues>0.0568156615 -0.369355023</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.00438423268</internalNodes>
          <leafValues>0.233222067 -0.0835630447</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00149152393</internalNodes>
          <leafValues>-0.0984937176 0.217932358</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0266524274</internalNodes>
          <leafValues>-0.359804392 0.0654823408</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00434811227</internalNodes>
          <leafValues>-0.679984391 0.0255808253</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.0924804956</internalNodes>
          <leafValues>0.0247485507 -0.683853865</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.0421027467</internalNodes>
          <leafValues>0.0849011838 -0.234226063</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00581833906</internalNodes>
          <leafValues>0.045735836 -0.390031993</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.00128582073</internalNodes>
          <leafValues>0.19780542 -0.0969714746</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.254319072</internalNodes>
          <leafValues>-0.816185951 0.0244467109</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.00166407926</internalNodes>
          <leafValues>0.230885223 -0.0899733603</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.00782832503</internalNodes>
          <leafValues>-0.0842876211 0.232509643</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-1.31434309</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 270 -0.721838832</internalNodes>
          <leafValues>0.551180363 -0.426017582</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.119777679</internalNodes>
          <leafValues>0.264746308 -0.357288986</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.0024578888</internalNodes>
          <leafValues>0.198066965 -0.370523781</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.018702168</internalNodes>
          <leafValues>-0.30460605 0.229469895</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.00176998181</internalNodes>
          <leafValues>-0.179186046 0.209006995</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00239412347</internalNodes>
          <leafValues>-0.142961666 0.241303056</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.128853232</internalNodes>
          <leafValues>0.0751513466 -0.497369885</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.255726993</internalNodes>
          <leafValues>-0.795310497 0.0381465517</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0180271529</internalNodes>
          <leafValues>-0.328487486 0.0864341557</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.00416942453</internalNodes>
          <leafValues>-0.185713738 0.153178021</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0102025922</internalNodes>
          <leafValues>0.244001672 -0.112709686</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.00387606747</internalNodes>
          <leafValues>-0.141563684 0.272311032</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.00587870087</internalNodes>
          <leafValues>-0.0775878206 0.306631416</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0283430163</internalNodes>
          <leafValues>-0.595796347 0.0461643413</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.000830465113</internalNodes>
          <leafValues>-0.144763038 0.16693899</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.00990386959</internalNodes>
          <leafValues>0.248738766 -0.0977513418</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.101804547</internalNodes>
          <leafValues>0.0527971797 -0.378959328</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0673542917</internalNodes>
          <leafValues>-0.702192366 0.0268953126</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.105091617</internalNodes>
          <leafValues>0.0293751601 -0.554335177</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.0465219431</internalNodes>
          <leafValues>-0.297272086 0.061384473</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00451072957</internalNodes>
          <leafValues>-0.136683062 0.143143326</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.00236476306</internalNodes>
          <leafValues>0.231960341 -0.0848572701</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.0423443839</internalNodes>
          <leafValues>-0.782576978 0.0267069694</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.017525034</internalNodes>
          <leafValues>0.0405819379 -0.475467205</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.00602996023</internalNodes>
          <leafValues>-0.424057126 0.041489169</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.075364247</internalNodes>
          <leafValues>0.0561134331 -0.359753311</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0163062979</internalNodes>
          <leafValues>0.185176194 -0.111895896</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.0860951543</internalNodes>
          <leafValues>0.0651232675 -0.337278903</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00193268876</internalNodes>
          <leafValues>-0.0710530654 0.280629903</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.000669204514</internalNodes>
          <leafValues>0.197982326 -0.0828954875</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0371069312</internalNodes>
          <leafValues>0.258855999 -0.0663410649</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0286311358</internalNodes>
          <leafValues>0.16486764 -0.100366287</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.0395604521</internalNodes>
          <leafValues>-0.409691691 0.0539175384</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.0269121826</internalNodes>
          <leafValues>-0.49946633 0.0348227918</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.0368350297</internalNodes>
          <leafValues>0.0254849996 -0.626699686</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0195593126</internalNodes>
          <leafValues>-0.627173483 0.0238862336</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.000836457824</internalNodes>
          <leafValues>-0.105722517 0.16244708</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.00129411439</internalNodes>
          <leafValues>-0.0997009277 0.177347645</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.00275259046</internalNodes>
          <leafValues>-0.0883228928 0.244592085</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.188926846</internalNodes>
          <leafValues>0.0178553946 -1</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0123375934</internalNodes>
          <leafValues>-0.0482020825 0.37269491</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0545424558</internalNodes>
          <leafValues>-0.423842043 0.0423617139</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.0857596323</internalNodes>
          <leafValues>0.378784537 -0.0470950231</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0885641426</internalNodes>
          <leafValues>0.0606027693 -0.31245929</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.102320701</internalNodes>
          <leafValues>-0.467014581 0.0370922759</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.0657869279</internalNodes>
          <leafValues>0.0278441235 -0.519557118</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.0120785106</internalNodes>
          <leafValues>-0.0908418447 0.204126656</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.0220937282</internalNodes>
          <leafValues>0.204440862 -0.0866386592</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.163699299</internalNodes>
          <leafValues>-0.513009131 0.031417992</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.0173306782</internalNodes>
          <leafValues>-0.100841373 0.162848502</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.00182616152</internalNodes>
          <leafValues>0.0431908257 -0.36501345</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.00497868657</internalNodes>
          <leafValues>0.200336486 -0.0802617595</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0274054054</internalNodes>
          <leafValues>-0.719579816 0.0216126256</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00066842261</internalNodes>
          <leafValues>-0.0788890496 0.197112933</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.00380825624</internalNodes>
          <leafValues>0.0664125159 -0.225134373</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.350432992</internalNodes>
          <leafValues>-0.69259423 0.0190019868</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.000662698876</internalNodes>
          <leafValues>-0.174609348 0.088701427</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0355238765</internalNodes>
          <leafValues>-0.482678801 0.0308690649</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.0862131044</internalNodes>
          <leafValues>0.0450767688 -0.290080398</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0206737928</internalNodes>
          <leafValues>0.0617617704 -0.27670297</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.0146941422</internalNodes>
          <leafValues>0.107213512 -0.139450088</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -6.39073696e-05</internalNodes>
          <leafValues>0.119740695 -0.133546963</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.00403934624</internalNodes>
          <leafValues>-0.513232827 0.0259037465</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.10744857</internalNodes>
          <leafValues>0.0345994718 -0.375562578</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.0726172999</internalNodes>
          <leafValues>0.045855809 -0.314270556</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0645293444</internalNodes>
          <leafValues>-0.432304054 0.0305027273</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.00202105707</internalNodes>
          <leafValues>-0.0751632154 0.188120782</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.00427378155</internalNodes>
          <leafValues>0.0467811748 -0.313321233</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.000425556209</internalNodes>
          <leafValues>0.0593303591 -0.236672342</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.0109781958</internalNodes>
          <leafValues>0.0592531115 -0.235058308</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.00823638216</internalNodes>
          <leafValues>-0.0972741693 0.155028164</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.00196441542</internalNodes>
          <leafValues>0.169864476 -0.102194905</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00770536624</internalNodes>
          <leafValues>0.0778864846 -0.19600831</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.000499886868</internalNodes>
          <leafValues>0.19810839 -0.099193424</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.43983388</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 344 -0.8265481</internalNodes>
          <leafValues>0.406210959 -0.406956375</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.115299478</internalNodes>
          <leafValues>0.382652014 -0.241905093</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.107748061</internalNodes>
          <leafValues>0.217933372 -0.355681717</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.0111197475</internalNodes>
          <leafValues>0.11708618 -0.390800446</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.0007592935</internalNodes>
          <leafValues>-0.262534767 0.128560081</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.00604275055</internalNodes>
          <leafValues>0.131055817 -0.238314077</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0223361738</internalNodes>
          <leafValues>0.193786815 -0.177582264</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.0355611406</internalNodes>
          <leafValues>-0.506003141 0.0542464852</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.00241661957</internalNodes>
          <leafValues>-0.119855136 0.240393221</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.00255121943</internalNodes>
          <leafValues>-0.119311295 0.21682483</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.00135682384</internalNodes>
          <leafValues>0.273559719 -0.0973536372</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.0639473349</internalNodes>
          <leafValues>-0.489537776 0.0483241268</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.0762420222</internalNodes>
          <leafValues>0.0554885492 -0.46305266</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.101380751</internalNodes>
          <leafValues>0.0644100159 -0.379301041</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.00426323898</internalNodes>
          <leafValues>-0.087175481 0.278914183</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.00508153671</internalNodes>
          <leafValues>0.111663938 -0.1932372</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.0418528616</internalNodes>
          <leafValues>-0.696971893 0.031620346</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.00265187607</internalNodes>
          <leafValues>0.0397340171 -0.490483105</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0180537812</internalNodes>
          <leafValues>-0.587179899 0.0324711427</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00418268051</internalNodes>
          <leafValues>0.30612573 -0.0979128852</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.013184513</internalNodes>
          <leafValues>0.240014747 -0.0926754624</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.0013388932</internalNodes>
          <leafValues>-0.288276166 0.0726712644</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.0582448989</internalNodes>
          <leafValues>0.0390361361 -0.461328119</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.00939954259</internalNodes>
          <leafValues>0.383594841 -0.0509566255</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.00465015043</internalNodes>
          <leafValues>-0.124651104 0.161476105</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.00965734199</internalNodes>
          <leafValues>-0.408732384 0.0423307046</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.015038114</internalNodes>
          <leafValues>-0.297560424 0.0628009439</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.31786567</internalNodes>
          <leafValues>-0.432134688 0.0457115918</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.119008131</internalNodes>
          <leafValues>0.0444197319 -0.448774815</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.253365248</internalNodes>
          <leafValues>-0.629882157 0.0266654976</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0602653176</internalNodes>
          <leafValues>-0.567418575 0.028391894</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.0236991681</internalNodes>
          <leafValues>0.0243140403 -0.628514111</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.00906726904</internalNodes>
          <leafValues>-0.459941536 0.0347002372</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.000101578349</internalNodes>
          <leafValues>0.134084255 -0.121375181</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.0010267077</internalNodes>
          <leafValues>0.0817955211 -0.206629083</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.458250701</internalNodes>
          <leafValues>0.0260395482 -0.668034375</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.00133657281</internalNodes>
          <leafValues>-0.55193007 0.0282964502</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.010567829</internalNodes>
          <leafValues>-0.348300666 0.042841509</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0496411435</internalNodes>
          <leafValues>0.0324415043 -0.48284477</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.138370544</internalNodes>
          <leafValues>0.0470852368 -0.320888966</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0235966481</internalNodes>
          <leafValues>0.181309357 -0.125156224</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.0126484036</internalNodes>
          <leafValues>0.210041597 -0.0818199143</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0381833389</internalNodes>
          <leafValues>-0.595095694 0.0285904985</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.026815135</internalNodes>
          <leafValues>0.0424387194 -0.338161826</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.00112049491</internalNodes>
          <leafValues>-0.0757873356 0.225466102</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.00685329083</internalNodes>
          <leafValues>0.119001634 -0.143664449</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.0123710129</internalNodes>
          <leafValues>-0.0787124783 0.207652554</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.000753043802</internalNodes>
          <leafValues>-0.12577872 0.141756669</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0544213131</internalNodes>
          <leafValues>-0.0354039147 0.476295441</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.00072940602</internalNodes>
          <leafValues>-0.316007733 0.0519623272</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.361879051</internalNodes>
          <leafValues>-0.728302062 0.0207838025</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.00241888128</internalNodes>
          <leafValues>-0.528438568 0.0236375295</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.0179716852</internalNodes>
          <leafValues>0.0414297655 -0.340889931</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.00232651737</internalNodes>
          <leafValues>-0.080349274 0.187546864</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.0224598311</internalNodes>
          <leafValues>0.0417035893 -0.376457989</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.00314518018</internalNodes>
          <leafValues>-0.0957639143 0.181012213</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00198196433</internalNodes>
          <leafValues>-0.102637209 0.171952814</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.0110474173</internalNodes>
          <leafValues>0.0285592191 -0.521746576</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.00024112247</internalNodes>
          <leafValues>-0.0969082639 0.172819108</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.00823102333</internalNodes>
          <leafValues>-0.128764316 0.123453632</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.096303001</internalNodes>
          <leafValues>0.0230146628 -0.714809239</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.00665382203</internalNodes>
          <leafValues>-0.0453485884 0.471577138</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.036833059</internalNodes>
          <leafValues>-0.480520874 0.0388532393</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.09659715</internalNodes>
          <leafValues>0.0520547964 -0.321895838</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.0115617821</internalNodes>
          <leafValues>0.0346577279 -0.389566422</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.00100701209</internalNodes>
          <leafValues>-0.0781701952 0.189043537</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.0233957916</internalNodes>
          <leafValues>-0.799050748 0.0190736912</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.296091527</internalNodes>
          <leafValues>0.0106647145 -0.951613843</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.0207669027</internalNodes>
          <leafValues>-0.618359983 0.017786948</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.0010660179</internalNodes>
          <leafValues>0.158329517 -0.090543367</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0797691345</internalNodes>
          <leafValues>-0.681250036 0.0235427804</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.280209959</internalNodes>
          <leafValues>-0.575545132 0.0231665671</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.153428912</internalNodes>
          <leafValues>-0.879434705 0.0133278407</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.00334502431</internalNodes>
          <leafValues>-0.0974716693 0.144599795</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.0180202015</internalNodes>
          <leafValues>0.0913045481 -0.182178468</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0103710629</internalNodes>
          <leafValues>0.162308514 -0.0924700201</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00914442074</internalNodes>
          <leafValues>0.260371327 -0.0645149127</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.0514197834</internalNodes>
          <leafValues>-0.0376089141 0.413398802</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.00861676782</internalNodes>
          <leafValues>0.0527828932 -0.352377474</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0027708183</internalNodes>
          <leafValues>0.132474542 -0.111359164</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.33719051</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 424 -0.468865246</internalNodes>
          <leafValues>0.352674752 -0.367896825</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00409353152</internalNodes>
          <leafValues>-0.330860704 0.192981169</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.100203022</internalNodes>
          <leafValues>0.242468759 -0.211676538</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.00145218126</internalNodes>
          <leafValues>0.15775083 -0.331466973</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.00462840218</internalNodes>
          <leafValues>0.113067418 -0.317239463</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.00349709392</internalNodes>
          <leafValues>-0.202293679 0.146889284</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.108434312</internalNodes>
          <leafValues>0.0850519091 -0.331332207</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0476474836</internalNodes>
          <leafValues>0.202157453 -0.157679975</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.177074462</internalNodes>
          <leafValues>-0.714815557 0.0353537537</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0382123515</internalNodes>
          <leafValues>-0.546638191 0.040496774</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.0537870526</internalNodes>
          <leafValues>0.0909468681 -0.274313182</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.0622128621</internalNodes>
          <leafValues>0.0895785466 -0.27977249</leafValues></_>
        <_>
          <internalNodes>0 -1 436 0.0113018379</internalNodes>
          <leafValues>-0.111576214 0.186600104</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00110886479</internalNodes>
          <leafValues>-0.139696777 0.160559878</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.000789495651</internalNodes>
          <leafValues>-0.10064733 0.178768098</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.00555929262</internalNodes>
          <leafValues>0.0982321948 -0.193185762</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0332298428</internalNodes>
          <leafValues>-0.519859552 0.0418509655</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.13631615</internalNodes>
          <leafValues>0.0435525775 -0.447410017</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.00205534184</internalNodes>
          <leafValues>-0.561660647 0.0314226635</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.00214303867</internalNodes>
          <leafValues>-0.111329697 0.164541498</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00522558391</internalNodes>
          <leafValues>0.0576341823 -0.31366995</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.0014313499</internalNodes>
          <leafValues>-0.17056857 0.103996485</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.0261995494</internalNodes>
          <leafValues>-0.0695266426 0.248225048</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.0108750788</internalNodes>
          <leafValues>-0.358763993 0.0463628769</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.00143047294</internalNodes>
          <leafValues>0.217210516 -0.0744288191</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.00224297447</internalNodes>
          <leafValues>-0.12989001 0.197204724</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.116628006</internalNodes>
          <leafValues>0.0889711231 -0.186644167</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.000879706931</internalNodes>
          <leafValues>0.157309055 -0.11657618</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.293459982</internalNodes>
          <leafValues>-0.608115911 0.0281601418</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.00233276468</internalNodes>
          <leafValues>0.046244666 -0.366934985</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.334376782</internalNodes>
          <leafValues>0.373029619 -0.0435250178</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.00616466952</internalNodes>
          <leafValues>-0.0522178076 0.298889846</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.0130491266</internalNodes>
          <leafValues>0.0492293574 -0.303410858</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.0177435651</internalNodes>
          <leafValues>-0.253867924 0.0575629584</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.0262929723</internalNodes>
          <leafValues>0.0551483631 -0.27598986</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.0351975486</internalNodes>
          <leafValues>0.0205589756 -0.63816756</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.0109913135</internalNodes>
          <leafValues>-0.4681876 0.0274221245</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.00107019558</internalNodes>
          <leafValues>0.165589198 -0.0887399912</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.0339646861</internalNodes>
          <leafValues>-0.273038357 0.0550011359</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.00427743979</internalNodes>
          <leafValues>0.118473619 -0.155821607</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.142502517</internalNodes>
          <leafValues>0.0241382625 -0.5845052</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.0152673498</internalNodes>
          <leafValues>0.0331032127 -0.408716857</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.201253116</internalNodes>
          <leafValues>0.0178007558 -0.708424032</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.0394490659</internalNodes>
          <leafValues>-0.746759713 0.0144364424</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.0122895418</internalNodes>
          <leafValues>-0.63046664 0.0176464468</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.0105534615</internalNodes>
          <leafValues>-0.0667918101 0.215556175</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.010057414</internalNodes>
          <leafValues>0.141388401 -0.100880422</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.00432402734</internalNodes>
          <leafValues>0.151085243 -0.0894161835</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.102747858</internalNodes>
          <leafValues>0.030038977 -0.430285633</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.0157347154</internalNodes>
          <leafValues>-0.411194772 0.0283585321</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.0339794531</internalNodes>
          <leafValues>-0.415811181 0.030211566</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.155060947</internalNodes>
          <leafValues>0.227507979 -0.064037025</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.311410815</internalNodes>
          <leafValues>-0.453341097 0.0346587859</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.000989328022</internalNodes>
          <leafValues>-0.0928896368 0.137949437</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0117823575</internalNodes>
          <leafValues>-0.44807598 0.0289050769</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.0134332236</internalNodes>
          <leafValues>-0.0311346799 0.450932562</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.0287802815</internalNodes>
          <leafValues>0.0495171659 -0.273101598</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.0131665999</internalNodes>
          <leafValues>0.192248389 -0.0642160326</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.0233460627</internalNodes>
          <leafValues>0.0959461331 -0.146623448</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.000906105386</internalNodes>
          <leafValues>-0.0804480389 0.158535317</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.0162391774</internalNodes>
          <leafValues>0.15929535 -0.0923647508</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.00384167116</internalNodes>
          <leafValues>0.0605528578 -0.221819118</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.13247034</internalNodes>
          <leafValues>-0.0954196826 0.138994008</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.0674287453</internalNodes>
          <leafValues>0.0154561223 -0.802523017</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.0503255948</internalNodes>
          <leafValues>-0.969696105 0.00891032908</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.236983746</internalNodes>
          <leafValues>0.0113181295 -0.752710164</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0199618619</internalNodes>
          <leafValues>-0.0615008101 0.199442983</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.014364548</internalNodes>
          <leafValues>0.156316042 -0.0780531541</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.264534652</internalNodes>
          <leafValues>0.44459188 -0.0287660807</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.00334761385</internalNodes>
          <leafValues>0.139472023 -0.0881274939</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00673626689</internalNodes>
          <leafValues>0.0303078257 -0.411133945</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.0265222304</internalNodes>
          <leafValues>-0.750430644 0.0135806808</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.160892516</internalNodes>
          <leafValues>-0.350636184 0.0300815832</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.0197706148</internalNodes>
          <leafValues>0.26257509 -0.0479095541</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0192659572</internalNodes>
          <leafValues>-0.907200456 0.01354721</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.0087513905</internalNodes>
          <leafValues>0.0811274275 -0.144049734</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.00110645418</internalNodes>
          <leafValues>0.113159135 -0.102632046</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.276804507</internalNodes>
          <leafValues>-0.773112953 0.0147778857</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.00421144394</internalNodes>
          <leafValues>0.0304745547 -0.348105043</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.00980304927</internalNodes>
          <leafValues>0.0198148079 -0.548609436</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.46961451</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 504 -0.408984751</internalNodes>
          <leafValues>0.325373143 -0.411320746</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.0163212009</internalNodes>
          <leafValues>-0.343244433 0.19451125</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.00166400848</internalNodes>
          <leafValues>0.142171234 -0.357422948</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.0139156748</internalNodes>
          <leafValues>0.100849554 -0.393942446</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0031949305</internalNodes>
          <leafValues>0.192717746 -0.20958744</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.00191461435</internalNodes>
          <leafValues>0.159761876 -0.19661501</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.00179579319</internalNodes>
          <leafValues>-0.217192546 0.113988534</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.00211707409</internalNodes>
          <leafValues>0.138460904 -0.150417835</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.136991695</internalNodes>
          <leafValues>-0.547835946 0.0399114415</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.0180302858</internalNodes>
          <leafValues>-0.0998584703 0.206454843</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00383299496</internalNodes>
          <leafValues>-0.0982235521 0.20208326</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.0190793909</internalNodes>
          <leafValues>0.174057603 -0.102389596</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.00679763453</internalNodes>
          <leafValues>-0.0743965507 0.252832174</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.0138416374</internalNodes>
          <leafValues>0.170649752 -0.131889626</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.0715449303</internalNodes>
          <leafValues>0.0896097869 -0.28223601</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.0432654768</internalNodes>
          <leafValues>-0.332543969 0.0579472482</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.0273442194</internalNodes>
          <leafValues>0.392779529 -0.0493019074</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.12393868</internalNodes>
          <leafValues>0.035078302 -0.482257634</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.00187518098</internalNodes>
          <leafValues>-0.108680435 0.145893589</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.0947802588</internalNodes>
          <leafValues>-0.0286366306 0.536040902</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.018913921</internalNodes>
          <leafValues>-0.279779047 0.0596545897</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.00266833883</internalNodes>
          <leafValues>0.069005914 -0.226104587</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.213114664</internalNodes>
          <leafValues>-0.391214341 0.0433308519</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.00378199457</internalNodes>
          <leafValues>0.0595004261 -0.240694508</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.152515024</internalNodes>
          <leafValues>0.0181632582 -0.774847746</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.0938076004</internalNodes>
          <leafValues>-0.568137944 0.0210464858</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.0245862007</internalNodes>
          <leafValues>-0.601078093 0.0205895472</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.0104536526</internalNodes>
          <leafValues>0.153933182 -0.0926447734</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.0185694173</internalNodes>
          <leafValues>-0.633903861 0.021553833</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.00287506497</internalNodes>
          <leafValues>0.163097128 -0.0853991807</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.0385234095</internalNodes>
          <leafValues>-0.26874727 0.0461182073</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.00102432119</internalNodes>
          <leafValues>-0.0659362152 0.196817398</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.0515145287</internalNodes>
          <leafValues>-0.223307893 0.0558824874</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.00140917103</internalNodes>
          <leafValues>-0.122819029 0.110353276</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.00429329649</internalNodes>
          <leafValues>-0.0648625717 0.165616482</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.000708379899</internalNodes>
          <leafValues>0.0535344929 -0.217135847</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.020103585</internalNodes>
          <leafValues>0.233338371 -0.0507815927</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.00965811685</internalNodes>
          <leafValues>0.0521664172 -0.21835354</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.00241435133</internalNodes>
          <leafValues>-0.0808782727 0.152410209</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.0080178827</internalNodes>
          <leafValues>0.239036381 -0.0816820636</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.0137481391</internalNodes>
          <leafValues>0.210449502 -0.0633502081</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.0190610141</internalNodes>
          <leafValues>-0.885830343 0.012591593</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.51918292</internalNodes>
          <leafValues>-0.730566084 0.0112100989</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.00318627572</internalNodes>
          <leafValues>0.0327924229 -0.299382985</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0953276977</internalNodes>
          <leafValues>-0.673416317 0.0137424869</leafValues></_>
        <_>
          <internalNodes>0 -1 549 0.0108539723</internalNodes>
          <leafValues>-0.0757415965 0.14413482</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.022401331</internalNodes>
          <leafValues>0.251545846 -0.0484843664</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.0116659831</internalNodes>
          <leafValues>0.0484574661 -0.217911124</leafValues></_>
        <_>
          <internalNodes>0 -1 552 0.0109206736</internalNodes>
          <leafValues>-0.0352702327 0.306666821</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.145075351</internalNodes>
          <leafValues>0.0335125439 -0.358402669</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.0423513502</internalNodes>
          <leafValues>-0.0305859298 0.429790258</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.00148694636</internalNodes>
          <leafValues>0.106609508 -0.110373192</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.00340474304</internalNodes>
          <leafValues>-0.0789537802 0.138781011</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0227968991</internalNodes>
          <leafValues>-0.246225476 0.0445349179</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.0459107161</internalNodes>
          <leafValues>0.0312585719 -0.329224825</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.00667052995</internalNodes>
          <leafValues>-0.691174388 0.0142240282</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.0354756936</internalNodes>
          <leafValues>0.0296967402 -0.320526958</leafValues></_>
        <_>
          <internalNodes>0 -1 561 0.0190232806</internalNodes>
          <leafValues>0.0174764972 -0.540578604</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.000951625989</internalNodes>
          <leafValues>0.135547742 -0.0731192902</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.00411763601</internalNodes>
          <leafValues>-0.36409086 0.0296365991</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.402337015</internalNodes>
          <leafValues>0.28431654 -0.0357694738</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.0343041047</internalNodes>
          <leafValues>-0.205666468 0.0761361942</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.0131836683</internalNodes>
          <leafValues>-0.0613019355 0.169390962</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.00362886675</internalNodes>
          <leafValues>-0.0999045372 0.103966922</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.139612973</internalNodes>
          <leafValues>-0.191093117 0.0529117621</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.00289792567</internalNodes>
          <leafValues>-0.125438645 0.0915478542</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.0858491212</internalNodes>
          <leafValues>-0.327452213 0.035438858</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.337496996</internalNodes>
          <leafValues>0.0141005842 -0.742310286</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.222643167</internalNodes>
          <leafValues>-0.70747453 0.0126329176</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.00398644665</internalNodes>
          <leafValues>-0.4247168 0.020380564</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.0517356172</internalNodes>
          <leafValues>-0.0754772946 0.131883323</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.0372848213</internalNodes>
          <leafValues>0.0268886983 -0.374364972</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.0189909004</internalNodes>
          <leafValues>0.0482316986 -0.192928419</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.0143364454</internalNodes>
          <leafValues>0.129482329 -0.0902539715</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.0215820763</internalNodes>
          <leafValues>-0.0388352163 0.328479737</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.0420890152</internalNodes>
          <leafValues>-0.0744538009 0.140280962</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.003064916</internalNodes>
          <leafValues>-0.216928855 0.0499981679</leafValues></_>
        <_>
          <internalNodes>0 -1 581 0.00585724507</internalNodes>
          <leafValues>0.0189581458 -0.526169598</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0241677724</internalNodes>
          <leafValues>-0.949068666 0.0089183813</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.0154707693</internalNodes>
          <leafValues>0.0996118709 -0.100080632</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.46150064</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 584 -0.17444545</internalNodes>
          <leafValues>0.261294574 -0.411234915</leafValues></_>
        <_>
          <internalNodes>0 -1 585 0.00136245089</internalNodes>
          <leafValues>-0.448049217 0.179935217</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.552455604</internalNodes>
          <leafValues>0.208476096 -0.237994507</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.0136004845</internalNodes>
          <leafValues>0.0757382736 -0.441925257</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.237344354</internalNodes>
          <leafValues>0.256483376 -0.144445941</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.0160431191</internalNodes>
          <leafValues>0.0713023543 -0.367484868</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.291799843</internalNodes>
          <leafValues>0.540874004 -0.0518395565</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00134288892</internalNodes>
          <leafValues>0.257932097 -0.0888592154</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.00407306198</internalNodes>
          <leafValues>-0.080382362 0.299392849</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.0322742313</internalNodes>
          <leafValues>-0.436034828 0.0555687025</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.00142091583</internalNodes>
          <leafValues>0.0923236385 -0.248969048</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.00564160664</internalNodes>
          <leafValues>-0.120745562 0.151434436</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.00922242925</internalNodes>
          <leafValues>0.206802726 -0.0964465812</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.0284861475</internalNodes>
          <leafValues>-0.622145772 0.026693536</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.00452228682</internalNodes>
          <leafValues>-0.0934057012 0.20914492</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.00944064744</internalNodes>
          <leafValues>0.0244838707 -0.687903583</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.201252267</internalNodes>
          <leafValues>-0.356017023 0.0432111844</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00492907222</internalNodes>
          <leafValues>0.0536418147 -0.294900239</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.00358926086</internalNodes>
          <leafValues>-0.054181654 0.350983977</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.00643910235</internalNodes>
          <leafValues>-0.0896263346 0.181852251</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.0169785284</internalNodes>
          <leafValues>-0.0484603904 0.301949233</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.0160094611</internalNodes>
          <leafValues>0.148230091 -0.103074647</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.0626314282</internalNodes>
          <leafValues>0.055560451 -0.281144619</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.0555198379</internalNodes>
          <leafValues>-0.256683081 0.0549296625</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.000143941579</internalNodes>
          <leafValues>0.0733653009 -0.177334726</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.00589895621</internalNodes>
          <leafValues>-0.551925659 0.0229671374</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.0393650457</internalNodes>
          <leafValues>-0.0502011105 0.267033309</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.00220250664</internalNodes>
          <leafValues>0.0400005206 -0.376132816</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.000722949742</internalNodes>
          <leafValues>0.117868081 -0.0984321758</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0120446961</internalNodes>
          <leafValues>-0.338541329 0.0368188918</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.00267325458</internalNodes>
          <leafValues>-0.0824535415 0.181280866</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.079287976</internalNodes>
          <leafValues>0.0259429906 -0.49524188</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.0171851106</internalNodes>
          <leafValues>-0.509803712 0.0201662928</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.013822047</internalNodes>
          <leafValues>0.0660356879 -0.177165464</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.311872184</internalNodes>
          <leafValues>-0.41528663 0.0303407665</leafValues></_>
        <_>
          <internalNodes>0 -1 619 0.00444980711</internalNodes>
          <leafValues>0.0714308918 -0.164351895</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.0119928503</internalNodes>
          <leafValues>0.062245205 -0.191865623</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.481917083</internalNodes>
          <leafValues>-0.448829383 0.0284150708</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.00433166046</internalNodes>
          <leafValues>0.0810007676 -0.131686598</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0553408787</internalNodes>
          <leafValues>-0.0845612586 0.140982509</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.0302030016</internalNodes>
          <leafValues>0.208793983 -0.0614636131</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.0381368101</internalNodes>
          <leafValues>-0.273163944 0.0416400954</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.0158922412</internalNodes>
          <leafValues>0.0213195104 -0.492635816</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.309454858</internalNodes>
          <leafValues>-0.0178471655 0.767645359</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00501047913</internalNodes>
          <leafValues>-0.483895957 0.0252765659</leafValues></_>
        <_>
          <internalNodes>0 -1 629 -0.00858042948</internalNodes>
          <leafValues>-0.824246407 0.0107797123</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.545152783</internalNodes>
          <leafValues>0.178825095 -0.0616899468</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.131735474</internalNodes>
          <leafValues>0.664558172 -0.0162559841</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.0547952354</internalNodes>
          <leafValues>-0.891566277 0.0144710783</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.308333784</internalNodes>
          <leafValues>0.212566569 -0.0519756116</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.0609441698</internalNodes>
          <leafValues>0.0448280163 -0.2959916</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.00334553351</internalNodes>
          <leafValues>-0.0874850079 0.147475421</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.0112057924</internalNodes>
          <leafValues>0.169408306 -0.0725056455</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.107744783</internalNodes>
          <leafValues>0.0349250361 -0.353128523</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.0401718467</internalNodes>
          <leafValues>-0.778970897 0.0135341641</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.0375407562</internalNodes>
          <leafValues>0.04069978 -0.253447264</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.125803292</internalNodes>
          <leafValues>0.0121092051 -0.889263988</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.000351174589</internalNodes>
          <leafValues>-0.0927467346 0.115997665</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.00284184609</internalNodes>
          <leafValues>0.177577212 -0.0706872419</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.107871801</internalNodes>
          <leafValues>0.564995885 -0.0179702006</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.0292157289</internalNodes>
          <leafValues>-0.467390776 0.0266822465</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.170481265</internalNodes>
          <leafValues>-0.0367354639 0.334571838</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.0278097428</internalNodes>
          <leafValues>0.0223886818 -0.495695889</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.0637411475</internalNodes>
          <leafValues>0.0587636866 -0.177978382</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.00316201057</internalNodes>
          <leafValues>0.110852808 -0.100889035</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.326302737</internalNodes>
          <leafValues>0.0251452271 -0.448604852</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.0173825882</internalNodes>
          <leafValues>0.0127590783 -0.749668121</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.124417722</internalNodes>
          <leafValues>0.0137597183 -0.614673197</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0213163644</internalNodes>
          <leafValues>0.00920862146 -0.865740716</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.0261580385</internalNodes>
          <leafValues>-0.0396782905 0.287870705</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.0199321508</internalNodes>
          <leafValues>0.118022092 -0.101446435</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.0260607377</internalNodes>
          <leafValues>-0.90133357 0.0109581286</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.000863875146</internalNodes>
          <leafValues>-0.274230093 0.0319854431</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.0488303974</internalNodes>
          <leafValues>0.00944049656 -0.9369241</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.0060908515</internalNodes>
          <leafValues>0.161630079 -0.0596882589</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.0687785596</internalNodes>
          <leafValues>-0.620288432 0.01714053</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.0278496146</internalNodes>
          <leafValues>-0.0501083918 0.196791351</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.116990805</internalNodes>
          <leafValues>0.0150151681 -0.792201877</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.00278850226</internalNodes>
          <leafValues>0.299123824 -0.0345907547</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.0743924677</internalNodes>
          <leafValues>0.0191168673 -0.541062057</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.46909916</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 664 -0.0906149596</internalNodes>
          <leafValues>0.236905724 -0.413324654</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.102912202</internalNodes>
          <leafValues>0.189167768 -0.330741167</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.00741319405</internalNodes>
          <leafValues>-0.203244641 0.20670931</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.00971200131</internalNodes>
          <leafValues>0.116382152 -0.353061229</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.00417257752</internalNodes>
          <leafValues>-0.137519538 0.2933155</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.00205207267</internalNodes>
          <leafValues>0.142789975 -0.212198734</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.00148877152</internalNodes>
          <leafValues>0.113602489 -0.205254093</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.00314667914</internalNodes>
          <leafValues>0.181740195 -0.118399143</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.0520225614</internalNodes>
          <leafValues>-0.142828181 0.144434065</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.0261853617</internalNodes>
          <leafValues>-0.495721519 0.0463173985</leafValues></_>
        <_>
          <internalNodes>0 -1 674 0.0605355054</internalNodes>
          <leafValues>0.0377026685 -0.500627756</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.00204486353</internalNodes>
          <leafValues>0.0793120414 -0.21157001</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.0145703424</internalNodes>
          <leafValues>0.0521839075 -0.317418039</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.399729073</internalNodes>
          <leafValues>-0.430441082 0.0396767482</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.00424066465</internalNodes>
          <leafValues>0.115743004 -0.146973148</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00846625865</internalNodes>
          <leafValues>-0.0406025052 0.380897135</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.00339302374</internalNodes>
          <leafValues>0.136024848 -0.111244939</leafValues></_>
        <_>
          <internalNodes>0 -1 681 0.0926043838</internalNodes>
          <leafValues>0.0542764813 -0.283845663</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.0692693368</internalNodes>
          <leafValues>-0.2516765 0.0621287003</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.089758724</internalNodes>
          <leafValues>0.0676117465 -0.219458893</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.00714226253</internalNodes>
          <leafValues>0.154332936 -0.101457775</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.00253288681</internalNodes>
          <leafValues>-0.0964494795 0.194572255</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.0858557075</internalNodes>
          <leafValues>-0.75228101 0.0209062863</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0614544936</internalNodes>
          <leafValues>-0.13515012 0.115336016</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.00827600621</internalNodes>
          <leafValues>0.101538338 -0.156533867</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.0447393842</internalNodes>
          <leafValues>-0.67842567 0.0218399502</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.00172312325</internalNodes>
          <leafValues>-0.0952356532 0.150476009</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0178288966</internalNodes>
          <leafValues>0.120665595 -0.143776327</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.0387470312</internalNodes>
          <leafValues>-0.33251065 0.0406808555</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.0528154895</internalNodes>
          <leafValues>0.0861941203 -0.153377309</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.115357831</internalNodes>
          <leafValues>0.0199744832 -0.700390697</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.010673306</internalNodes>
          <leafValues>-0.359402448 0.035931956</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0157547034</internalNodes>
          <leafValues>0.014228873 -0.835909724</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.000528068747</internalNodes>
          <leafValues>-0.069905296 0.192066491</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.0199945793</internalNodes>
          <leafValues>-0.573904753 0.0232108515</leafValues></_>
        <_>
          <internalNodes>0 -1 699 0.0860812813</internalNodes>
          <leafValues>0.0348197818 -0.351189256</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.00219719787</internalNodes>
          <leafValues>-0.0869246721 0.144910216</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.012095863</internalNodes>
          <leafValues>0.191054568 -0.086886555</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.0729221106</internalNodes>
          <leafValues>0.0530734323 -0.28095454</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0248814356</internalNodes>
          <leafValues>-0.529458761 0.0228832178</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.000793903018</internalNodes>
          <leafValues>0.131891713 -0.0982700884</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0154864285</internalNodes>
          <leafValues>-0.489266604 0.0264565609</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.000391205307</internalNodes>
          <leafValues>0.0674220771 -0.17871502</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0588763654</internalNodes>
          <leafValues>-0.886217296 0.0132534988</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.0141994637</internalNodes>
          <leafValues>-0.555464268 0.0174937099</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.128557086</internalNodes>
          <leafValues>-0.313540667 0.0363059863</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.383596182</internalNodes>
          <leafValues>0.296167791 -0.0456786864</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.0165220071</internalNodes>
          <leafValues>0.032398276 -0.452496856</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.00362628885</internalNodes>
          <leafValues>-0.0964535996 0.145555809</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.0179591198</internalNodes>
          <leafValues>0.43395707 -0.0297964551</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.000458594644</internalNodes>
          <leafValues>0.182002813 -0.0667285696</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0838362128</internalNodes>
          <leafValues>-0.339500755 0.0371889323</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.128617316</internalNodes>
          <leafValues>-0.374439746 0.0342692211</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.100756146</internalNodes>
          <leafValues>-0.090139024 0.16228494</leafValues></_>
        <_>
          <internalNodes>0 -1 718 0.05467242</internalNodes>
          <leafValues>0.070685111 -0.177822918</leafValues></_>
        <_>
          <internalNodes>0 -1 719 0.0422572941</internalNodes>
          <leafValues>0.0215840954 -0.629457355</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.031322524</internalNodes>
          <leafValues>-0.516672373 0.0218150392</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.000869408075</internalNodes>
          <leafValues>-0.0419761203 0.302657783</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.00237719249</internalNodes>
          <leafValues>0.03628828 -0.365433961</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.00146199309</internalNodes>
          <leafValues>0.0965575352 -0.136572361</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.00468762498</internalNodes>
          <leafValues>-0.400856733 0.0312298983</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.0153951971</internalNodes>
          <leafValues>-0.219770163 0.0609283373</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.0747122988</internalNodes>
          <leafValues>0.0251004789 -0.47853139</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.243465424</internalNodes>
          <leafValues>0.304694623 -0.0449001789</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.00671859086</internalNodes>
          <leafValues>0.141544834 -0.09079393</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0550591387</internalNodes>
          <leafValues>-0.083006151 0.154235572</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0211555362</internalNodes>
          <leafValues>-0.0628871694 0.188074335</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.033823669</internalNodes>
          <leafValues>-0.490943581 0.0235478748</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.0408374108</internalNodes>
          <leafValues>-0.634740531 0.0164362174</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00935166515</internalNodes>
          <leafValues>0.400646657 -0.0342024826</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.00706236064</internalNodes>
          <leafValues>0.0351566784 -0.370564103</leafValues></_>
        <_>
          <internalNodes>0 -1 735 0.00207189424</internalNodes>
          <leafValues>-0.0935319588 0.115599066</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.0943472087</internalNodes>
          <leafValues>-0.321828395 0.0403051786</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.276319385</internalNodes>
          <leafValues>-0.583320856 0.017564429</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.443730414</internalNodes>
          <leafValues>0.730782568 -0.0165350027</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.239650667</internalNodes>
          <leafValues>0.297181159 -0.0324462354</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.00375870918</internalNodes>
          <leafValues>0.321433187 -0.0303259902</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.0010844256</internalNodes>
          <leafValues>-0.298233241 0.0368398651</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.00109209307</internalNodes>
          <leafValues>-0.0673224628 0.150781587</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.00029661227</internalNodes>
          <leafValues>0.0990063772 -0.123135291</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.45518315</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 744 -0.159953237</internalNodes>
          <leafValues>0.20772469 -0.391056657</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.000819571433</internalNodes>
          <leafValues>0.120965399 -0.445496649</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.00375232473</internalNodes>
          <leafValues>0.243936241 -0.188956276</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.00187599077</internalNodes>
          <leafValues>-0.325812787 0.125705659</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.00409806799</internalNodes>
          <leafValues>0.189407751 -0.22239247</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0133980764</internalNodes>
          <leafValues>-0.523962736 0.0496093333</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.00585015956</internalNodes>
          <leafValues>0.163987055 -0.157831222</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.00637024734</internalNodes>
          <leafValues>0.221851036 -0.104967095</leafValues></_>
        <_>
          <internalNodes>0 -1 752 0.0394572653</internalNodes>
          <leafValues>-0.252013624 0.0879636183</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.00587647595</internalNodes>
          <leafValues>-0.300784439 0.0747322738</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.0401558951</internalNodes>
          <leafValues>-0.326256663 0.0549390316</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.140376568</internalNodes>
          <leafValues>-0.147595242 0.126434311</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0788939148</internalNodes>
          <leafValues>0.0765960887 -0.256438255</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.00246649329</internalNodes>
          <leafValues>-0.0877443254 0.207353503</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.172680765</internalNodes>
          <leafValues>-0.621910453 0.0318208002</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.00155793969</internalNodes>
          <leafValues>0.149501339 -0.112573378</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.00238911528</internalNodes>
          <leafValues>0.163688913 -0.09922079</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.031016659</internalNodes>
          <leafValues>-0.547554553 0.0278257281</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.00361602241</internalNodes>
          <leafValues>0.157317072 -0.105516285</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.0498197749</internalNodes>
          <leafValues>0.0392794199 -0.415838361</leafValues></_>
        <_>
          <internalNodes>0 -1 764 0.00199501123</internalNodes>
          <leafValues>-0.0877145305 0.164253533</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.0339713916</internalNodes>
          <leafValues>-0.200069442 0.0733472705</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0108325407</internalNodes>
          <leafValues>0.103112809 -0.185659423</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.00110114017</internalNodes>
          <leafValues>0.137663126 -0.108775094</leafValues></_>
        <_>
          <internalNodes>0 -1 768 0.00101916399</internalNodes>
          <leafValues>0.0405894034 -0.376764923</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.325221241</internalNodes>
          <leafValues>-0.675269306 0.01959862</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.00445287116</internalNodes>
          <leafValues>0.180123538 -0.0816723257</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.0142000653</internalNodes>
          <leafValues>0.0587660596 -0.285137892</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.00719271833</internalNodes>
          <leafValues>0.0341233648 -0.41510424</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.0417675637</internalNodes>
          <leafValues>-0.971659899 0.0129723335</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.104398206</internalNodes>
          <leafValues>-0.338571638 0.0403097495</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.246666402</internalNodes>
          <leafValues>-0.752355278 0.0172178373</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.00253770128</internalNodes>
          <leafValues>-0.108826824 0.124651752</leafValues></_>
        <_>
          <internalNodes>0 -1 777 0.00241241627</internalNodes>
          <leafValues>-0.1083216 0.17356202</leafValues></_>
        <_>
          <internalNodes>0 -1 778 0.00391544402</internalNodes>
          <leafValues>-0.137912557 0.0992664248</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.0064777676</internalNodes>
          <leafValues>-0.0815310925 0.163155124</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.0770201907</internalNodes>
          <leafValues>-0.526698709 0.030011775</leafValues></_>
        <_>
          <internalNodes>0 -1 781 0.0193476006</internalNodes>
          <leafValues>-0.0814409181 0.189552784</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.0912510082</internalNodes>
          <leafValues>-0.713983774 0.0168216862</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.00934285484</internalNodes>
          <leafValues>0.0425758325 -0.258135557</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.296593249</internalNodes>
          <leafValues>-0.248490542 0.04599813</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.00568945892</internalNodes>
          <leafValues>-0.31747973 0.0388687067</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.281125307</internalNodes>
          <leafValues>0.626893282 -0.0200804304</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.0141502451</internalNodes>
          <leafValues>-0.541252911 0.0247110501</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.00405834243</internalNodes>
          <leafValues>0.0969594568 -0.113652401</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.00585319987</internalNodes>
          <leafValues>-0.329185307 0.0339942612</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.0312038809</internalNodes>
          <leafValues>0.393366098 -0.0307593811</leafValues></_>
        <_>
          <internalNodes>0 -1 791 0.0947356969</internalNodes>
          <leafValues>0.0494599789 -0.282679558</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.0470128655</internalNodes>
          <leafValues>0.202024803 -0.089654319</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.00319544366</internalNodes>
          <leafValues>-0.0788085982 0.154381245</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.00386293302</internalNodes>
          <leafValues>0.124410048 -0.100041524</leafValues></_>
        <_>
          <internalNodes>0 -1 795 0.0708512366</internalNodes>
          <leafValues>-0.0249743052 0.509916425</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.00616803952</internalNodes>
          <leafValues>-0.251863331 0.0554977581</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.0906813294</internalNodes>
          <leafValues>0.0469405726 -0.277134538</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.104851559</internalNodes>
          <leafValues>-0.0461935587 0.339244664</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.00653140154</internalNodes>
          <leafValues>0.225523606 -0.0557732172</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.0535082817</internalNodes>
          <leafValues>0.173337653 -0.0753043145</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0021481337</internalNodes>
          <leafValues>0.287890583 -0.0471536368</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.0128321275</internalNodes>
          <leafValues>0.0288235322 -0.43933177</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.000285398099</internalNodes>
          <leafValues>0.19346194 -0.0666862726</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.00114130473</internalNodes>
          <leafValues>-0.199558347 0.0663579553</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.0274084173</internalNodes>
          <leafValues>-0.414221972 0.0291511919</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.00285983039</internalNodes>
          <leafValues>0.301387459 -0.0389918312</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.0640479028</internalNodes>
          <leafValues>0.0155861266 -0.780241609</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.142422512</internalNodes>
          <leafValues>-0.0261168145 0.471064866</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.014695256</internalNodes>
          <leafValues>-0.470183641 0.0290678628</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.0074083237</internalNodes>
          <leafValues>-0.318341643 0.0341497771</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.0111629497</internalNodes>
          <leafValues>0.174372971 -0.075212352</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.0511511266</internalNodes>
          <leafValues>0.0502301008 -0.247635663</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.927614212</internalNodes>
          <leafValues>0.226258233 -0.0609275997</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.256390512</internalNodes>
          <leafValues>0.794259429 -0.0137116229</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.210098714</internalNodes>
          <leafValues>-0.824589193 0.0170301944</leafValues></_>
        <_>
          <internalNodes>0 -1 816 0.00268671475</internalNodes>
          <leafValues>-0.0725615099 0.178618282</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.00547888083</internalNodes>
          <leafValues>0.130888745 -0.101891361</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.0142979408</internalNodes>
          <leafValues>-0.028073119 0.440599918</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.577030241</internalNodes>
          <leafValues>-0.733400643 0.0159128625</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.0165391117</internalNodes>
          <leafValues>-0.739771783 0.011711847</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.10591092</internalNodes>
          <leafValues>-0.899695873 0.00852390099</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0597800463</internalNodes>
          <leafValues>-0.396697134 0.0222862512</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.0348812565</internalNodes>
          <leafValues>0.0257159844 -0.36582303</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.27875102</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 824 -0.145605788</internalNodes>
          <leafValues>0.216179878 -0.406204164</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.657675982</internalNodes>
          <leafValues>0.265134007 -0.213130116</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.00170252286</internalNodes>
          <leafValues>-0.321134418 0.136603624</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00340574607</internalNodes>
          <leafValues>0.0826047957 -0.384786785</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.000951096648</internalNodes>
          <leafValues>-0.10541676 0.277911335</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.000892840908</internalNodes>
          <leafValues>0.225647733 -0.117911622</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0100684166</internalNodes>
          <leafValues>0.107253142 -0.277912468</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.00255854032</internalNodes>
          <leafValues>-0.112761073 0.213744745</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.0365149379</internalNodes>
          <leafValues>0.083013922 -0.274856567</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.0763809085</internalNodes>
          <leafValues>-0.347356588 0.0664372742</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0300633311</internalNodes>
          <leafValues>0.421769291 -0.0549463481</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.00173213857</internalNodes>
          <leafValues>-0.0528004542 0.324581474</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.00257369271</internalNodes>
          <leafValues>0.131923199 -0.131999269</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0111982981</internalNodes>
          <leafValues>0.320866257 -0.0583793782</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.0159827936</internalNodes>
          <leafValues>0.0416702852 -0.391322166</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.117133945</internalNodes>
          <leafValues>-0.0738771707 0.232185602</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.012903451</internalNodes>
          <leafValues>-0.210724249 0.0777743831</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.222498864</internalNodes>
          <leafValues>-0.415683925 0.03971567</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.00144128723</internalNodes>
          <leafValues>0.0497368425 -0.289256454</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.276964366</internalNodes>
          <leafValues>-0.46664378 0.0336090736</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.403534234</internalNodes>
          <leafValues>0.249069586 -0.0631851405</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.0119518666</internalNodes>
          <leafValues>-0.437039077 0.0332529657</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.000980973011</internalNodes>
          <leafValues>0.136340424 -0.113404855</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.000172777887</internalNodes>
          <leafValues>0.0556217507 -0.245729044</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.245254666</internalNodes>
          <leafValues>-0.537651062 0.0255572032</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0451102071</internalNodes>
          <leafValues>-0.329990536 0.043523021</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0154185481</internalNodes>
          <leafValues>-0.271566987 0.0449538156</leafValues></_>
        <_>
          <internalNodes>0 -1 851 0.0335294306</internalNodes>
          <leafValues>-0.0361224748 0.432100743</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.00568472221</internalNodes>
          <leafValues>0.165618345 -0.0796861872</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.120319627</internalNodes>
          <leafValues>-0.227826178 0.0533188879</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.00452150125</internalNodes>
          <leafValues>0.170111701 -0.0881326199</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.00208205194</internalNodes>
          <leafValues>0.125841543 -0.104425773</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.00461607613</internalNodes>
          <leafValues>-0.0532156825 0.249378189</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0205968916</internalNodes>
          <leafValues>-0.871756852 0.0147249084</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.00511057163</internalNodes>
          <leafValues>0.089838028 -0.132874936</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.0593600944</internalNodes>
          <leafValues>0.0505267605 -0.25706163</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.0134789851</internalNodes>
          <leafValues>0.0699477494 -0.182110786</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.00827988703</internalNodes>
          <leafValues>-0.424697369 0.0285904855</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.0180941224</internalNodes>
          <leafValues>0.498532832 -0.027439082</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.00965064112</internalNodes>
          <leafValues>-0.294399887 0.0432100855</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.014477225</internalNodes>
          <leafValues>0.0331226923 -0.350486904</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.0251485389</internalNodes>
          <leafValues>0.0266347472 -0.446158499</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.00203086669</internalNodes>
          <leafValues>-0.112402707 0.106333219</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0222391244</internalNodes>
          <leafValues>0.231879056 -0.0624809265</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.139306694</internalNodes>
          <leafValues>-0.424974173 0.0288651101</leafValues></_>
        <_>
          <internalNodes>0 -1 869 0.00130943442</internalNodes>
          <leafValues>-0.0723528266 0.176950216</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.024216637</internalNodes>
          <leafValues>-0.179134399 0.073125951</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0268583447</internalNodes>
          <leafValues>-0.374532938 0.0352608226</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.0198156424</internalNodes>
          <leafValues>-0.335437 0.0393200628</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.0286098775</internalNodes>
          <leafValues>-0.0217386 0.625638545</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.000833920785</internalNodes>
          <leafValues>0.0449058712 -0.312965691</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0525462553</internalNodes>
          <leafValues>-0.0917982161 0.191214845</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.0068913633</internalNodes>
          <leafValues>0.133618623 -0.107631594</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.00046922738</internalNodes>
          <leafValues>-0.0601543263 0.188788876</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.136981577</internalNodes>
          <leafValues>0.0152336713 -0.837422729</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.00101044413</internalNodes>
          <leafValues>0.0830738991 -0.146741495</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.00213355431</internalNodes>
          <leafValues>0.227159023 -0.0511833131</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.00625219382</internalNodes>
          <leafValues>-0.07799045 0.151678085</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.00374106877</internalNodes>
          <leafValues>-0.637707114 0.0186208915</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.0115281371</internalNodes>
          <leafValues>-0.436472774 0.023647869</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.00194781041</internalNodes>
          <leafValues>-0.0988029093 0.115851536</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.00954057835</internalNodes>
          <leafValues>-0.0899372846 0.137938231</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.00992196798</internalNodes>
          <leafValues>-0.0330578238 0.347092241</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.0632350296</internalNodes>
          <leafValues>0.0820847526 -0.138636231</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.0510212928</internalNodes>
          <leafValues>0.22116752 -0.0508566648</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.00950618926</internalNodes>
          <leafValues>0.0426809303 -0.300326616</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.33576864</internalNodes>
          <leafValues>-0.066795662 0.169495225</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.323568761</internalNodes>
          <leafValues>0.324797541 -0.0389295258</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.000282314373</internalNodes>
          <leafValues>-0.199355647 0.0609248914</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.0150928721</internalNodes>
          <leafValues>0.105887637 -0.105577767</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.0190001652</internalNodes>
          <leafValues>-0.0652855113 0.177468821</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.0790032148</internalNodes>
          <leafValues>-0.510451555 0.0249353163</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.118045539</internalNodes>
          <leafValues>-0.344311804 0.0306209959</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.149990141</internalNodes>
          <leafValues>0.276135117 -0.0440171286</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.0102602076</internalNodes>
          <leafValues>-0.23369813 0.0690142736</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.0314209908</internalNodes>
          <leafValues>0.0184261817 -0.620518863</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0329855755</internalNodes>
          <leafValues>-0.759967029 0.0119564934</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.0868730396</internalNodes>
          <leafValues>-0.082083486 0.139253765</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.00901262462</internalNodes>
          <leafValues>0.0215409826 -0.530368447</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.0105064278</internalNodes>
          <leafValues>-0.0625565425 0.192959934</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.11544704</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 904 -0.420766473</internalNodes>
          <leafValues>0.254732341 -0.246844366</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.0266883485</internalNodes>
          <leafValues>-0.192006186 0.317189187</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.00199725339</internalNodes>
          <leafValues>-0.292559892 0.155266687</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.0220400952</internalNodes>
          <leafValues>0.189449981 -0.203594387</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.00405851752</internalNodes>
          <leafValues>-0.233564675 0.144408584</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.594086647</internalNodes>
          <leafValues>0.344626993 -0.108010769</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.0120004481</internalNodes>
          <leafValues>0.171385214 -0.159915254</leafValues></_>
        <_>
          <internalNodes>0 -1 911 0.0645727366</internalNodes>
          <leafValues>0.120636053 -0.237864465</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.00370301167</internalNodes>
          <leafValues>0.231890872 -0.119302653</leafValues></_>
        <_>
          <internalNodes>0 -1 913 0.0181795917</internalNodes>
          <leafValues>0.0789919645 -0.361565322</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.00150081655</internalNodes>
          <leafValues>-0.123675823 0.203505278</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.0342688262</internalNodes>
          <leafValues>0.166132599 -0.158597589</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.0128414482</internalNodes>
          <leafValues>0.0481092036 -0.518192768</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.00571021624</internalNodes>
          <leafValues>-0.0844837055 0.332705081</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.110923782</internalNodes>
          <leafValues>-0.520581186 0.0508614555</leafValues></_>
        <_>
          <internalNodes>0 -1 919 0.00256824517</internalNodes>
          <leafValues>-0.106140785 0.185480356</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.0154841105</internalNodes>
          <leafValues>0.196393415 -0.0825137123</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.0554798245</internalNodes>
          <leafValues>0.0716517419 -0.204833865</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.0202386789</internalNodes>
          <leafValues>-0.42139098 0.0358262509</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0435614213</internalNodes>
          <leafValues>0.0723225027 -0.234319985</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.00355260773</internalNodes>
          <leafValues>0.148605809 -0.124356963</leafValues></_>
        <_>
          <internalNodes>0 -1 925 0.000751412066</internalNodes>
          <leafValues>-0.103327014 0.186680734</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.0555835888</internalNodes>
          <leafValues>0.156736612 -0.113352135</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.0208111592</internalNodes>
          <leafValues>-0.249930158 0.0696884394</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.00071002508</internalNodes>
          <leafValues>0.121206068 -0.140991241</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.00054359046</internalNodes>
          <leafValues>0.212062344 -0.077429831</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.00721899979</internalNodes>
          <leafValues>0.108383425 -0.154456049</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.0013671089</internalNodes>
          <leafValues>-0.0734417439 0.226026058</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.00310733658</internalNodes>
          <leafValues>-0.186369434 0.0808283761</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.021732606</internalNodes>
          <leafValues>-0.0695794225 0.222626984</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.00414938945</internalNodes>
          <leafValues>0.15026775 -0.0947639346</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.000750693551</internalNodes>
          <leafValues>-0.0561374649 0.268378586</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.00210929033</internalNodes>
          <leafValues>0.13089478 -0.111819819</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.00928140897</internalNodes>
          <leafValues>-0.385015547 0.039287094</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.126973689</internalNodes>
          <leafValues>-0.158811599 0.089441359</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.241138488</internalNodes>
          <leafValues>-0.627269566 0.0240042619</leafValues></_>
        <_>
          <internalNodes>0 -1 940 0.00995684601</internalNodes>
          <leafValues>-0.155612126 0.0951496586</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.298379481</internalNodes>
          <leafValues>0.473462969 -0.039708972</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.220919847</internalNodes>
          <leafValues>0.644450009 -0.0204727147</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0519531071</internalNodes>
          <leafValues>-0.346122175 0.0479467697</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.0104936995</internalNodes>
          <leafValues>0.171963885 -0.0853370577</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0673809797</internalNodes>
          <leafValues>-0.692345381 0.0217365716</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.0935797244</internalNodes>
          <leafValues>-0.0219517294 0.690046012</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.026738774</internalNodes>
          <leafValues>-0.457072318 0.0323661305</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.0269720778</internalNodes>
          <leafValues>0.0156032098 -0.70739162</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.0038471669</internalNodes>
          <leafValues>0.178596899 -0.0718940124</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.129143208</internalNodes>
          <leafValues>0.0263970736 -0.553492308</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.00115444907</internalNodes>
          <leafValues>-0.0532727689 0.295731425</leafValues></_>
        <_>
          <internalNodes>0 -1 952 0.0138382958</internalNodes>
          <leafValues>0.039565634 -0.318416506</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.000263360329</internalNodes>
          <leafValues>-0.082626909 0.168498948</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.00263338513</internalNodes>
          <leafValues>0.173045009 -0.0896347389</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.00161331077</internalNodes>
          <leafValues>0.110934496 -0.120051093</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.145396486</internalNodes>
          <leafValues>-0.0890431628 0.14542906</leafValues></_>
        <_>
          <internalNodes>0 -1 957 0.00201660488</internalNodes>
          <leafValues>-0.184689105 0.0774702132</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.312013268</internalNodes>
          <leafValues>-0.611512363 0.0202919245</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.487660915</internalNodes>
          <leafValues>0.0135394633 -0.812183559</leafValues></_>
        <_>
          <internalNodes>0 -1 960 0.00121942675</internalNodes>
          <leafValues>-0.0788455158 0.154174805</leafValues></_>
        <_>
          <internalNodes>0 -1 961 0.0215323977</internalNodes>
          <leafValues>0.0146312611 -0.818969131</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.015291322</internalNodes>
          <leafValues>0.0526732057 -0.207448527</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.207908958</internalNodes>
          <leafValues>-0.590192437 0.0186195597</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.0364046097</internalNodes>
          <leafValues>-0.530028284 0.0198343117</leafValues></_>
        <_>
          <internalNodes>0 -1 965 0.00280705444</internalNodes>
          <leafValues>-0.0985476896 0.118596658</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0224991143</internalNodes>
          <leafValues>-0.825603664 0.013819932</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.00266542472</internalNodes>
          <leafValues>0.0448401347 -0.246964172</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.000594227109</internalNodes>
          <leafValues>0.201590687 -0.058727473</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.0994497389</internalNodes>
          <leafValues>0.0606970377 -0.189910337</leafValues></_>
        <_>
          <internalNodes>0 -1 970 0.0168350786</internalNodes>
          <leafValues>-0.226471543 0.0606425256</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.0716567487</internalNodes>
          <leafValues>0.0290997643 -0.383118361</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.364627182</internalNodes>
          <leafValues>-0.0244562905 0.585423946</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.296755701</internalNodes>
          <leafValues>-0.738835514 0.0184064433</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0163262412</internalNodes>
          <leafValues>-0.071820423 0.202156454</leafValues></_>
        <_>
          <internalNodes>0 -1 975 0.0263087917</internalNodes>
          <leafValues>0.0211268999 -0.59806776</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.0335373878</internalNodes>
          <leafValues>0.0272956099 -0.366818368</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.00247001741</internalNodes>
          <leafValues>-0.423844427 0.0263918806</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.216156125</internalNodes>
          <leafValues>-0.601254761 0.016063273</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.00065517961</internalNodes>
          <leafValues>-0.157646611 0.0738218576</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.00841364078</internalNodes>
          <leafValues>0.455747396 -0.0292846132</leafValues></_>
        <_>
          <internalNodes>0 -1 981 0.117101118</internalNodes>
          <leafValues>0.0437693112 -0.282814711</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.0124849007</internalNodes>
          <leafValues>0.0142881759 -0.75747627</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.0266135521</internalNodes>
          <leafValues>-0.0377816111 0.32870692</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>3 2 12 12 -1.0</_><_>7 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 6 12 -1.0</_><_>6 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 2 -1.0</_><_>6 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 3 -1.0</_><_>0 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>4 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 2 12 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 6 3 -1.0</_><_>9 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 6 3 -1.0</_><_>9 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 8 -1.0</_><_>1 0 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 5 12 -1.0</_><_>5 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 2 -1.0</_><_>6 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 4 12 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 7 -1.0</_><_>13 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 3 -1.0</_><_>1 9 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 3 -1.0</_><_>7 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 8 -1.0</_><_>14 0 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 3 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 7 2 -1.0</_><_>5 6 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 3 -1.0</_><_>11 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 6 -1.0</_><_>1 2 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 12 -1.0</_><_>12 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 2 -1.0</_><_>1 1 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 5 3 -1.0</_><_>3 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 14 4 2 -1.0</_><_>6 14 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 3 -1.0</_><_>5 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 5 2.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 15 -1.0</_><_>3 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 4 12 -1.0</_><_>6 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 5 -1.0</_><_>6 7 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 4 12 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 6 -1.0</_><_>12 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 16 3 -1.0</_><_>0 8 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 14 8 -1.0</_><_>1 0 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 5 3 -1.0</_><_>10 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 4 2 -1.0</_><_>5 9 2 1 2.0</_><_>7 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 6 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 4 3 -1.0</_><_>12 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 1 4 -1.0</_><_>9 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 6 16 -1.0</_><_>11 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 2 -1.0</_><_>10 7 3 1 2.0</_><_>13 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 5 3 -1.0</_><_>2 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 7 4 -1.0</_><_>4 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 9 -1.0</_><_>6 7 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 4 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 3 -1.0</_><_>10 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 3 -1.0</_><_>6 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 3 -1.0</_><_>14 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 2 -1.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>3 9 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 2 -1.0</_><_>4 8 6 1 2.0</_><_>10 9 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 11 4 -1.0</_><_>4 1 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 2 -1.0</_><_>5 5 5 1 2.0</_><_>10 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 3 -1.0</_><_>6 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 2 -1.0</_><_>11 6 2 1 2.0</_><_>13 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 10 2 -1.0</_><_>0 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 14 10 -1.0</_><_>1 3 14 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 10 -1.0</_><_>3 2 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 2 -1.0</_><_>13 0 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 2 4 -1.0</_><_>7 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 1 3 -1.0</_><_>14 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 6 9 -1.0</_><_>7 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 9 -1.0</_><_>5 6 5 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 9 9 -1.0</_><_>6 6 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 12 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 8 -1.0</_><_>9 8 1 4 2.0</_><_>10 12 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 4 -1.0</_><_>0 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 10 -1.0</_><_>3 5 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 9 -1.0</_><_>1 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 7 2 -1.0</_><_>4 14 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 4 -1.0</_><_>0 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 4 -1.0</_><_>8 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 6 -1.0</_><_>1 3 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 2 2 -1.0</_><_>12 4 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 8 -1.0</_><_>12 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 3 -1.0</_><_>1 0 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 3 -1.0</_><_>1 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 4 6 -1.0</_><_>4 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 4 6 -1.0</_><_>1 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 8 3 8 -1.0</_><_>14 8 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 6 2 -1.0</_><_>8 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 6 -1.0</_><_>4 8 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>0 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 6 -1.0</_><_>8 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 7 -1.0</_><_>6 7 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 7 9 -1.0</_><_>3 6 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 10 3 -1.0</_><_>6 7 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 5 3 -1.0</_><_>2 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 10 2 -1.0</_><_>6 5 5 1 2.0</_><_>11 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 7 6 -1.0</_><_>3 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 16 -1.0</_><_>0 0 16 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 4 -1.0</_><_>12 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 6 -1.0</_><_>1 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>1 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 3 -1.0</_><_>1 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 4 1 -1.0</_><_>1 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 4 4 -1.0</_><_>2 3 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 6 -1.0</_><_>1 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 7 12 -1.0</_><_>1 2 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 3 -1.0</_><_>11 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 10 -1.0</_><_>2 6 6 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 16 -1.0</_><_>0 0 16 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 10 3 -1.0</_><_>1 1 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 1 -1.0</_><_>14 0 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 8 -1.0</_><_>9 1 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 12 -1.0</_><_>7 7 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 2 -1.0</_><_>5 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 3 -1.0</_><_>8 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 5 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 8 5 -1.0</_><_>1 7 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 5 -1.0</_><_>2 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 1 -1.0</_><_>7 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 13 12 -1.0</_><_>2 4 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 7 12 -1.0</_><_>0 7 7 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 14 6 -1.0</_><_>0 9 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 6 -1.0</_><_>0 4 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 15 -1.0</_><_>11 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 6 2 -1.0</_><_>8 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 7 2 -1.0</_><_>3 5 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>1 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 8 6 -1.0</_><_>0 8 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 7 -1.0</_><_>14 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 6 1 -1.0</_><_>8 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 6 -1.0</_><_>8 9 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 1 3 -1.0</_><_>11 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 4 -1.0</_><_>11 4 1 2 2.0</_><_>12 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 13 -1.0</_><_>12 1 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 4 2 -1.0</_><_>0 13 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 12 8 -1.0</_><_>3 4 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 12 12 -1.0</_><_>5 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>6 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 5 -1.0</_><_>12 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 1 4 -1.0</_><_>11 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 6 -1.0</_><_>2 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 4 5 -1.0</_><_>2 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 5 -1.0</_><_>3 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 2 -1.0</_><_>9 1 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 8 -1.0</_><_>0 2 2 4 2.0</_><_>2 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 3 6 -1.0</_><_>4 10 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 14 14 2 -1.0</_><_>2 14 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 3 -1.0</_><_>9 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 12 -1.0</_><_>1 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 3 -1.0</_><_>6 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 6 -1.0</_><_>1 9 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 4 -1.0</_><_>0 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 7 2 -1.0</_><_>1 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 3 -1.0</_><_>1 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 8 -1.0</_><_>10 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 8 -1.0</_><_>1 7 7 4 2.0</_><_>8 11 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 3 -1.0</_><_>13 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 10 -1.0</_><_>3 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 2 -1.0</_><_>4 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 13 -1.0</_><_>7 2 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 1 2 2.0</_><_>5 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 10 4 -1.0</_><_>2 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 9 -1.0</_><_>1 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 3 -1.0</_><_>4 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 8 14 -1.0</_><_>7 0 4 7 2.0</_><_>11 7 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 10 2 -1.0</_><_>1 13 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 3 -1.0</_><_>14 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 3 -1.0</_><_>13 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 3 -1.0</_><_>4 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 10 3 -1.0</_><_>0 12 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 9 -1.0</_><_>1 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 15 -1.0</_><_>12 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 4 -1.0</_><_>6 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>12 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 2 -1.0</_><_>10 6 2 1 2.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 1 5 2.0</_><_>1 10 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 6 -1.0</_><_>3 5 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 3 -1.0</_><_>10 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 2 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 6 -1.0</_><_>4 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 1 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 4 -1.0</_><_>3 0 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 2 -1.0</_><_>4 5 1 1 2.0</_><_>5 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 8 -1.0</_><_>8 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 6 1 -1.0</_><_>4 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 8 -1.0</_><_>5 5 5 4 2.0</_><_>10 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 9 11 -1.0</_><_>9 5 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 5 -1.0</_><_>2 0 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 11 -1.0</_><_>1 4 3 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 6 4 -1.0</_><_>5 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 6 -1.0</_><_>8 9 4 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 8 2 3 -1.0</_><_>12 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 1 -1.0</_><_>4 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 7 -1.0</_><_>10 4 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 1 -1.0</_><_>13 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 7 6 -1.0</_><_>5 10 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 1 4 -1.0</_><_>6 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 7 -1.0</_><_>0 9 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 7 12 -1.0</_><_>9 8 7 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 1 6 -1.0</_><_>1 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 3 -1.0</_><_>13 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 10 -1.0</_><_>14 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 9 8 -1.0</_><_>5 5 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 10 -1.0</_><_>8 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 10 -1.0</_><_>3 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 9 -1.0</_><_>11 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 2 -1.0</_><_>8 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 5 2 -1.0</_><_>9 1 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 2 6 -1.0</_><_>7 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 15 2 1 -1.0</_><_>9 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 4 -1.0</_><_>3 5 1 2 2.0</_><_>4 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 2 10 -1.0</_><_>4 2 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 14 4 2 -1.0</_><_>12 14 2 1 2.0</_><_>14 15 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 10 -1.0</_><_>5 4 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 9 -1.0</_><_>10 5 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 4 3 -1.0</_><_>3 2 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 1 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 4 12 -1.0</_><_>1 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 4 2 -1.0</_><_>0 8 2 1 2.0</_><_>2 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 10 6 -1.0</_><_>1 10 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 12 -1.0</_><_>6 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 5 -1.0</_><_>4 7 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>11 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>10 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 10 -1.0</_><_>4 0 5 5 2.0</_><_>9 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 10 -1.0</_><_>15 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 13 -1.0</_><_>0 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 2 -1.0</_><_>2 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 3 -1.0</_><_>12 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 10 -1.0</_><_>2 4 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 6 -1.0</_><_>3 2 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 4 -1.0</_><_>3 8 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 5 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 3 2 -1.0</_><_>10 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 10 2 -1.0</_><_>0 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 8 12 -1.0</_><_>6 4 8 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 4 -1.0</_><_>3 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 3 -1.0</_><_>2 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>1 8 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 4 -1.0</_><_>9 8 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 4 -1.0</_><_>0 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 8 -1.0</_><_>10 3 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 10 3 -1.0</_><_>2 2 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 1 -1.0</_><_>10 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 1 2 -1.0</_><_>13 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 2 -1.0</_><_>10 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 14 -1.0</_><_>6 2 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 8 -1.0</_><_>8 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 14 6 -1.0</_><_>2 11 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 8 4 -1.0</_><_>2 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 10 -1.0</_><_>3 6 5 5 2.0</_><_>8 11 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 4 6 -1.0</_><_>3 8 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 5 3 -1.0</_><_>2 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 7 3 -1.0</_><_>1 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 15 -1.0</_><_>11 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 8 -1.0</_><_>12 0 2 4 2.0</_><_>14 4 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 2 3 -1.0</_><_>9 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 3 -1.0</_><_>8 0 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 13 -1.0</_><_>13 2 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 5 -1.0</_><_>12 7 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 10 8 -1.0</_><_>5 7 5 4 2.0</_><_>10 11 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>0 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 1 4 -1.0</_><_>2 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 4 -1.0</_><_>10 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 14 6 -1.0</_><_>2 9 7 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 1 10 -1.0</_><_>1 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 9 13 -1.0</_><_>10 2 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 2 -1.0</_><_>3 1 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 2 3 -1.0</_><_>9 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 7 6 -1.0</_><_>6 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 10 6 -1.0</_><_>0 3 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 11 6 -1.0</_><_>2 10 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 6 1 -1.0</_><_>2 13 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 1 -1.0</_><_>12 0 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 6 -1.0</_><_>1 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 8 -1.0</_><_>1 4 1 4 2.0</_><_>2 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 4 -1.0</_><_>7 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 10 -1.0</_><_>2 6 2 5 2.0</_><_>4 11 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 15 -1.0</_><_>7 6 3 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 5 -1.0</_><_>0 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 1 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 12 -1.0</_><_>0 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 8 -1.0</_><_>3 5 4 4 2.0</_><_>7 9 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 5 -1.0</_><_>1 8 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 9 4 -1.0</_><_>4 11 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 2 -1.0</_><_>15 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 6 -1.0</_><_>0 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 2 -1.0</_><_>1 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 1 -1.0</_><_>7 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 10 8 -1.0</_><_>2 2 5 4 2.0</_><_>7 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 4 2 -1.0</_><_>7 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 5 2.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 8 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 5 -1.0</_><_>5 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 8 -1.0</_><_>3 4 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 15 -1.0</_><_>12 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 11 -1.0</_><_>2 1 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 10 3 -1.0</_><_>4 2 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 13 3 -1.0</_><_>3 14 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 1 2 -1.0</_><_>5 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 8 14 -1.0</_><_>3 1 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 15 2 1 -1.0</_><_>2 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 13 15 2 -1.0</_><_>1 13 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 11 3 -1.0</_><_>1 11 11 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 6 -1.0</_><_>4 10 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 7 3 -1.0</_><_>9 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 8 -1.0</_><_>7 3 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 12 3 -1.0</_><_>1 12 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 1 2 -1.0</_><_>3 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 9 -1.0</_><_>0 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 6 -1.0</_><_>0 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 6 3 -1.0</_><_>2 6 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 4 -1.0</_><_>7 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 3 -1.0</_><_>0 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 12 -1.0</_><_>3 8 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 1 3 -1.0</_><_>10 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 2 -1.0</_><_>2 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 3 2 -1.0</_><_>10 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 3 -1.0</_><_>12 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 3 -1.0</_><_>7 7 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 9 -1.0</_><_>11 3 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 4 -1.0</_><_>11 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 2 -1.0</_><_>7 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 2 12 -1.0</_><_>5 3 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 8 -1.0</_><_>8 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 8 6 -1.0</_><_>3 6 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 6 -1.0</_><_>5 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 12 5 3 -1.0</_><_>9 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 3 1 -1.0</_><_>9 5 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 4 -1.0</_><_>3 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 10 -1.0</_><_>4 4 9 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 11 -1.0</_><_>11 5 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 8 2 -1.0</_><_>2 2 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 16 8 -1.0</_><_>0 3 16 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 15 -1.0</_><_>1 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 4 -1.0</_><_>4 0 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 2 3 -1.0</_><_>13 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 2 6 -1.0</_><_>10 1 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 15 3 -1.0</_><_>1 1 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 7 -1.0</_><_>2 3 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 10 -1.0</_><_>1 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 4 -1.0</_><_>13 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 15 -1.0</_><_>1 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 7 -1.0</_><_>5 8 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 6 -1.0</_><_>4 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 3 -1.0</_><_>8 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 8 3 2.0</_><_>8 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 12 -1.0</_><_>0 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>9 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 9 -1.0</_><_>3 4 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 2 -1.0</_><_>10 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 13 4 -1.0</_><_>3 12 13 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 15 -1.0</_><_>14 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 6 -1.0</_><_>3 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 11 1 2 -1.0</_><_>15 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 8 1 -1.0</_><_>5 5 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 3 5 -1.0</_><_>1 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 14 -1.0</_><_>0 2 1 7 2.0</_><_>1 9 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 2 -1.0</_><_>4 7 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 9 2 -1.0</_><_>5 13 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 11 9 -1.0</_><_>2 4 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 4 -1.0</_><_>14 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 4 -1.0</_><_>6 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 3 -1.0</_><_>2 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 5 4 -1.0</_><_>6 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 7 -1.0</_><_>2 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 6 -1.0</_><_>5 9 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 7 3 -1.0</_><_>8 12 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 3 -1.0</_><_>0 1 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 2 -1.0</_><_>10 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 4 -1.0</_><_>10 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 8 -1.0</_><_>10 5 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 10 -1.0</_><_>3 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 8 3 2.0</_><_>8 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 12 2 -1.0</_><_>3 11 6 1 2.0</_><_>9 12 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 4 -1.0</_><_>15 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 6 -1.0</_><_>13 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>8 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 9 -1.0</_><_>12 4 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 5 -1.0</_><_>3 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 8 -1.0</_><_>7 6 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 11 -1.0</_><_>8 3 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 4 -1.0</_><_>6 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 3 5 -1.0</_><_>11 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 12 4 2 -1.0</_><_>11 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 6 -1.0</_><_>7 8 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 5 -1.0</_><_>6 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 4 -1.0</_><_>10 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 9 -1.0</_><_>12 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 9 -1.0</_><_>1 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 2 -1.0</_><_>1 3 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 10 -1.0</_><_>5 5 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 2 12 -1.0</_><_>4 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 6 -1.0</_><_>2 8 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 3 -1.0</_><_>6 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 6 -1.0</_><_>13 5 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 3 5 -1.0</_><_>4 11 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 3 9 -1.0</_><_>13 3 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 10 -1.0</_><_>4 4 6 5 2.0</_><_>10 9 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 6 5 -1.0</_><_>6 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 9 2 -1.0</_><_>6 3 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 12 -1.0</_><_>0 0 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 5 -1.0</_><_>3 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 12 -1.0</_><_>10 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 5 3 -1.0</_><_>10 1 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 3 5 -1.0</_><_>3 11 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 10 12 -1.0</_><_>0 6 10 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 3 -1.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 13 -1.0</_><_>14 3 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 2 -1.0</_><_>9 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 6 -1.0</_><_>0 2 1 3 2.0</_><_>1 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 3 -1.0</_><_>9 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>12 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 4 3 -1.0</_><_>7 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 6 -1.0</_><_>6 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 7 -1.0</_><_>10 6 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 1 -1.0</_><_>10 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>1 6 6 3 2.0</_><_>7 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 3 -1.0</_><_>11 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 12 -1.0</_><_>6 7 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 2 4 -1.0</_><_>8 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 12 9 -1.0</_><_>8 3 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 5 -1.0</_><_>8 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 7 6 -1.0</_><_>0 5 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 6 -1.0</_><_>3 7 5 3 2.0</_><_>8 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 9 -1.0</_><_>14 1 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 4 4 -1.0</_><_>8 0 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 12 -1.0</_><_>14 1 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 2 4 -1.0</_><_>7 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 12 5 -1.0</_><_>2 9 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 2 8 -1.0</_><_>1 8 1 4 2.0</_><_>2 12 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 1 -1.0</_><_>6 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 1 3 -1.0</_><_>12 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 9 3 -1.0</_><_>5 2 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 5 -1.0</_><_>12 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 2 13 -1.0</_><_>10 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 2 -1.0</_><_>14 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 8 12 -1.0</_><_>0 5 8 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 3 -1.0</_><_>13 12 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 10 6 -1.0</_><_>5 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 6 3 -1.0</_><_>10 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 6 3 -1.0</_><_>10 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 3 8 -1.0</_><_>7 8 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 8 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 4 3 -1.0</_><_>5 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 2 -1.0</_><_>7 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 3 -1.0</_><_>12 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 13 -1.0</_><_>7 1 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 10 -1.0</_><_>0 5 2 5 2.0</_><_>2 10 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 3 -1.0</_><_>14 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 12 -1.0</_><_>12 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 14 -1.0</_><_>8 0 1 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 1 4 -1.0</_><_>5 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 1 4 -1.0</_><_>0 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 8 -1.0</_><_>1 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 8 6 -1.0</_><_>8 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 7 3 -1.0</_><_>8 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 3 -1.0</_><_>6 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 4 -1.0</_><_>4 8 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 6 4 -1.0</_><_>0 9 3 2 2.0</_><_>3 11 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 8 -1.0</_><_>4 6 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 8 -1.0</_><_>1 4 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 4 14 -1.0</_><_>3 0 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 3 -1.0</_><_>13 12 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 11 -1.0</_><_>6 4 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 8 -1.0</_><_>6 4 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 8 -1.0</_><_>1 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 9 -1.0</_><_>0 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 2 -1.0</_><_>0 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 8 -1.0</_><_>5 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 6 4 -1.0</_><_>4 12 3 2 2.0</_><_>7 14 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 3 -1.0</_><_>14 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 2 12 -1.0</_><_>2 2 1 6 2.0</_><_>3 8 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 3 -1.0</_><_>0 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 13 12 -1.0</_><_>1 6 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>12 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 5 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 1 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 2 -1.0</_><_>3 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 3 -1.0</_><_>10 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 6 -1.0</_><_>0 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 3 -1.0</_><_>0 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 9 -1.0</_><_>4 4 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 4 -1.0</_><_>6 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 1 10 -1.0</_><_>9 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 10 3 -1.0</_><_>3 12 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 3 -1.0</_><_>1 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 8 -1.0</_><_>12 5 2 4 2.0</_><_>14 9 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 6 -1.0</_><_>2 6 5 3 2.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 6 -1.0</_><_>2 7 6 3 2.0</_><_>8 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 2 -1.0</_><_>7 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 6 2 -1.0</_><_>0 12 3 1 2.0</_><_>3 13 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 3 -1.0</_><_>8 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 2 -1.0</_><_>15 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 2 4 -1.0</_><_>6 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 1 6 -1.0</_><_>1 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 6 -1.0</_><_>0 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>14 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 7 12 -1.0</_><_>0 4 7 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 13 -1.0</_><_>12 2 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 10 8 -1.0</_><_>4 3 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 15 -1.0</_><_>3 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 4 -1.0</_><_>8 9 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 11 -1.0</_><_>7 1 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 3 -1.0</_><_>8 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 8 -1.0</_><_>11 1 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 14 -1.0</_><_>0 0 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 4 1 -1.0</_><_>3 13 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 2 -1.0</_><_>15 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 12 -1.0</_><_>7 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 8 3 -1.0</_><_>4 6 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 6 -1.0</_><_>8 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 6 -1.0</_><_>5 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 3 -1.0</_><_>4 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 3 -1.0</_><_>3 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 7 6 -1.0</_><_>6 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 1 -1.0</_><_>6 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 11 2 -1.0</_><_>2 4 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 4 8 -1.0</_><_>2 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 3 -1.0</_><_>14 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 3 -1.0</_><_>14 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 8 4 -1.0</_><_>1 6 4 2 2.0</_><_>5 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 7 9 -1.0</_><_>2 9 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 12 2 -1.0</_><_>1 11 6 1 2.0</_><_>7 12 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 7 10 -1.0</_><_>4 2 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 6 -1.0</_><_>7 3 1 3 2.0</_><_>8 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 6 -1.0</_><_>2 6 5 3 2.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 9 -1.0</_><_>11 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 14 -1.0</_><_>10 0 3 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 12 -1.0</_><_>12 4 2 6 2.0</_><_>14 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 2 -1.0</_><_>0 0 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 1 -1.0</_><_>10 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 3 -1.0</_><_>13 5 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 9 -1.0</_><_>2 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 8 3 -1.0</_><_>1 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 6 -1.0</_><_>5 8 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 13 12 -1.0</_><_>2 5 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 2 -1.0</_><_>5 7 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 15 -1.0</_><_>12 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 2 5 -1.0</_><_>5 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 7 -1.0</_><_>2 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 15 -1.0</_><_>0 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 8 -1.0</_><_>0 0 1 4 2.0</_><_>1 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 7 4 -1.0</_><_>9 0 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 13 6 -1.0</_><_>2 11 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 12 -1.0</_><_>1 0 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 8 -1.0</_><_>14 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 6 12 -1.0</_><_>4 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 8 -1.0</_><_>9 8 1 4 2.0</_><_>10 12 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 4 6 -1.0</_><_>6 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 2 6 -1.0</_><_>10 8 1 3 2.0</_><_>11 11 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 6 -1.0</_><_>5 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 12 -1.0</_><_>1 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 15 -1.0</_><_>0 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 6 -1.0</_><_>1 7 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 6 -1.0</_><_>5 2 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 4 1 -1.0</_><_>11 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 3 13 -1.0</_><_>14 3 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 8 -1.0</_><_>10 4 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 7 -1.0</_><_>9 8 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 4 -1.0</_><_>3 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 16 -1.0</_><_>1 0 1 8 2.0</_><_>2 8 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 1 -1.0</_><_>7 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 2 -1.0</_><_>7 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 8 -1.0</_><_>4 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 8 4 -1.0</_><_>4 9 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 8 -1.0</_><_>1 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 3 3 -1.0</_><_>11 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 4 2 -1.0</_><_>4 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 1 -1.0</_><_>3 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 10 -1.0</_><_>0 6 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 8 -1.0</_><_>7 6 4 4 2.0</_><_>11 10 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 9 -1.0</_><_>2 10 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 5 6 -1.0</_><_>4 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 6 6 -1.0</_><_>8 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 9 3 -1.0</_><_>0 11 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 1 2 -1.0</_><_>7 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 4 -1.0</_><_>7 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 7 6 -1.0</_><_>0 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 9 -1.0</_><_>6 5 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 6 6 -1.0</_><_>10 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 4 10 -1.0</_><_>2 3 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 6 5 -1.0</_><_>4 9 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 4 1 -1.0</_><_>2 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 8 3 -1.0</_><_>0 1 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 6 -1.0</_><_>2 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 12 6 -1.0</_><_>3 6 6 3 2.0</_><_>9 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 15 -1.0</_><_>12 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 14 16 -1.0</_><_>2 0 7 8 2.0</_><_>9 8 7 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 7 8 -1.0</_><_>7 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 3 1 -1.0</_><_>2 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 2 2 -1.0</_><_>3 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 4 -1.0</_><_>6 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 2 2 -1.0</_><_>4 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 7 -1.0</_><_>0 5 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 2 3 -1.0</_><_>9 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 10 -1.0</_><_>2 1 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 12 -1.0</_><_>0 1 6 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 10 -1.0</_><_>12 0 2 5 2.0</_><_>14 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 10 -1.0</_><_>0 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 9 -1.0</_><_>1 10 14 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 6 -1.0</_><_>6 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 4 -1.0</_><_>4 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 4 4 -1.0</_><_>6 0 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>3 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 4 -1.0</_><_>10 9 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 13 3 -1.0</_><_>0 11 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 1 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 12 4 -1.0</_><_>2 11 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 15 -1.0</_><_>14 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 1 6 -1.0</_><_>0 10 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 3 -1.0</_><_>15 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 12 -1.0</_><_>0 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 6 -1.0</_><_>5 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 7 -1.0</_><_>5 5 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 2 12 -1.0</_><_>11 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 2 -1.0</_><_>5 8 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 10 -1.0</_><_>1 6 1 5 2.0</_><_>2 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 6 -1.0</_><_>12 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 6 -1.0</_><_>6 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 7 2 -1.0</_><_>6 7 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 15 -1.0</_><_>3 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 4 10 -1.0</_><_>7 2 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 10 5 -1.0</_><_>1 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 12 9 -1.0</_><_>2 0 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 3 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 9 -1.0</_><_>13 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 11 2 -1.0</_><_>3 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 8 6 -1.0</_><_>4 12 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 6 -1.0</_><_>4 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 10 3 -1.0</_><_>4 7 10 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 10 10 -1.0</_><_>5 1 5 5 2.0</_><_>10 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 6 -1.0</_><_>5 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 6 -1.0</_><_>5 6 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 6 2 -1.0</_><_>10 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 6 -1.0</_><_>6 2 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 2 1 -1.0</_><_>4 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 3 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 15 2 1 -1.0</_><_>6 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 7 -1.0</_><_>0 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 6 -1.0</_><_>8 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 2 -1.0</_><_>5 10 1 1 2.0</_><_>6 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 12 3 -1.0</_><_>0 12 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 9 14 -1.0</_><_>3 1 3 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 7 -1.0</_><_>7 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 12 4 2 -1.0</_><_>10 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 1 8 -1.0</_><_>8 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 9 -1.0</_><_>6 5 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 9 -1.0</_><_>6 8 5 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 11 4 -1.0</_><_>3 7 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 6 -1.0</_><_>9 7 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 6 -1.0</_><_>14 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 6 -1.0</_><_>14 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 1 2 -1.0</_><_>7 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 9 9 -1.0</_><_>10 5 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 0 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>2 1 2 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 8 -1.0</_><_>12 6 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 6 16 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 3 -1.0</_><_>4 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 1 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 3 -1.0</_><_>5 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>13 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 9 11 -1.0</_><_>9 5 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 1 -1.0</_><_>10 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 1 2 -1.0</_><_>10 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 6 -1.0</_><_>2 4 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 6 1 -1.0</_><_>3 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 7 -1.0</_><_>6 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 8 -1.0</_><_>0 7 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 15 6 -1.0</_><_>0 11 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 9 6 -1.0</_><_>4 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 10 2 4 -1.0</_><_>14 10 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 4 -1.0</_><_>5 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 9 -1.0</_><_>6 6 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 11 8 2 -1.0</_><_>5 11 4 1 2.0</_><_>9 12 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 7 -1.0</_><_>14 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 9 -1.0</_><_>4 5 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 4 9 -1.0</_><_>11 1 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 10 -1.0</_><_>0 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 11 4 -1.0</_><_>3 0 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 3 -1.0</_><_>5 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 2 -1.0</_><_>6 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 3 -1.0</_><_>13 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 2 2 -1.0</_><_>0 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 6 -1.0</_><_>6 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 10 -1.0</_><_>0 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 4 -1.0</_><_>0 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 3 -1.0</_><_>1 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 8 -1.0</_><_>14 4 1 4 2.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 5 -1.0</_><_>7 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 8 -1.0</_><_>0 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 6 -1.0</_><_>2 6 7 3 2.0</_><_>9 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 4 2 -1.0</_><_>11 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 7 6 -1.0</_><_>9 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 4 -1.0</_><_>14 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 8 6 -1.0</_><_>3 8 4 3 2.0</_><_>7 11 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 1 9 -1.0</_><_>8 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 7 -1.0</_><_>7 6 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 9 7 -1.0</_><_>7 4 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 1 2 -1.0</_><_>4 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 11 6 -1.0</_><_>0 7 11 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 3 13 -1.0</_><_>8 0 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 1 -1.0</_><_>5 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 2 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 1 2 -1.0</_><_>0 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 4 2.0</_><_>15 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 9 -1.0</_><_>13 8 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 8 3 -1.0</_><_>7 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 9 6 -1.0</_><_>6 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 7 -1.0</_><_>10 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 9 15 -1.0</_><_>1 5 9 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 8 -1.0</_><_>5 7 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 8 -1.0</_><_>1 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 10 6 -1.0</_><_>0 1 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 9 4 -1.0</_><_>9 3 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 10 6 -1.0</_><_>2 4 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 6 4 -1.0</_><_>5 9 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 12 -1.0</_><_>7 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 4 4 -1.0</_><_>10 11 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 1 12 -1.0</_><_>4 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 5 6 -1.0</_><_>8 3 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 4 -1.0</_><_>7 7 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 2 4 -1.0</_><_>6 4 1 2 2.0</_><_>7 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 2 -1.0</_><_>1 8 15 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 6 12 -1.0</_><_>8 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 2 9 -1.0</_><_>2 9 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 6 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 9 -1.0</_><_>5 9 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 2 -1.0</_><_>6 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 8 -1.0</_><_>12 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 2 -1.0</_><_>10 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 14 6 -1.0</_><_>1 6 7 3 2.0</_><_>8 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 2 -1.0</_><_>10 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 4 10 -1.0</_><_>12 3 2 5 2.0</_><_>14 8 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>9 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 8 -1.0</_><_>0 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 5 -1.0</_><_>3 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 6 -1.0</_><_>14 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>10 6 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 14 -1.0</_><_>15 1 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 4 2 -1.0</_><_>10 11 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 3 3 -1.0</_><_>8 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 1 -1.0</_><_>4 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 7 -1.0</_><_>1 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 8 -1.0</_><_>13 5 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 8 3 -1.0</_><_>6 11 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 10 2 -1.0</_><_>0 13 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 13 -1.0</_><_>4 3 4 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 3 12 -1.0</_><_>11 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 2 -1.0</_><_>6 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 10 6 -1.0</_><_>3 10 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 9 6 -1.0</_><_>1 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 2 8 -1.0</_><_>5 4 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 6 16 -1.0</_><_>3 0 2 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 8 -1.0</_><_>7 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 9 9 -1.0</_><_>9 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 4 2 -1.0</_><_>9 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 5 -1.0</_><_>10 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 7 -1.0</_><_>11 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 6 -1.0</_><_>10 9 1 3 2.0</_><_>11 12 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 8 -1.0</_><_>1 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 8 6 -1.0</_><_>1 12 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 6 12 -1.0</_><_>7 3 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 9 12 -1.0</_><_>1 1 9 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 2 4 -1.0</_><_>4 4 1 2 2.0</_><_>5 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 4 6 -1.0</_><_>1 9 2 3 2.0</_><_>3 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 8 -1.0</_><_>0 1 6 4 2.0</_><_>6 5 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 8 1 6 -1.0</_><_>13 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 11 3 3 -1.0</_><_>11 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 3 3 -1.0</_><_>3 1 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 11 2 3 -1.0</_><_>6 12 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 9 6 -1.0</_><_>5 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 6 -1.0</_><_>0 7 5 3 2.0</_><_>5 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 7 6 -1.0</_><_>5 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 8 -1.0</_><_>4 0 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 9 -1.0</_><_>8 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 2 -1.0</_><_>6 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 5 3 -1.0</_><_>1 12 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>2 2 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 4 -1.0</_><_>14 12 1 2 2.0</_><_>15 14 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 15 -1.0</_><_>1 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 4 6 -1.0</_><_>2 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 3 3 -1.0</_><_>8 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 12 -1.0</_><_>4 4 10 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 7 -1.0</_><_>9 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 5 2 5 9.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
