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
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.59981275</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 74 -0.249560684</internalNodes>
          <leafValues>0.719354391 -0.634246707</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.121230587</internalNodes>
          <leafValues>0.413845807 -0.520246863</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.00609022193</internalNodes>
          <leafValues>0.285681307 -0.38033402</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.528833151</internalNodes>
          <leafValues>0.566676438 -0.165986642</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0227011237</internalNodes>
          <leafValues>-0.447609484 0.184029222</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.0973700881</internalNodes>
          <leafValues>0.0936008468 -0.619221628</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.107784331</internalNodes>
          <leafValues>-0.57489711 0.100007743</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.000182369957</internalNodes>
          <leafValues>0.247154385 -0.260714352</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00161908078</internalNodes>
          <leafValues>0.224457666 -0.27947399</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.00600065291</internalNodes>
          <leafValues>-0.528054178 0.0821163505</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.0162499025</internalNodes>
          <leafValues>0.085873656 -0.474131346</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.000962690334</internalNodes>
          <leafValues>0.269703567 -0.165970609</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.00128389092</internalNodes>
          <leafValues>-0.298322856 0.156479314</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0465919003</internalNodes>
          <leafValues>-0.603796482 0.0817960277</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.00383602595</internalNodes>
          <leafValues>-0.696977198 0.0490492918</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.0156778377</internalNodes>
          <leafValues>0.295972347 -0.136942834</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.0156524181</internalNodes>
          <leafValues>-0.0983529314 0.430593878</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.00287267333</internalNodes>
          <leafValues>0.333510786 -0.111881591</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.00527353771</internalNodes>
          <leafValues>-0.171732441 0.258484304</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.0330702737</internalNodes>
          <leafValues>-0.063719511 0.560591578</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00379144726</internalNodes>
          <leafValues>0.208765194 -0.188371882</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.00236329064</internalNodes>
          <leafValues>-0.197958395 0.189536154</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.0469672754</internalNodes>
          <leafValues>0.076451391 -0.424211681</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.00188001746</internalNodes>
          <leafValues>0.226158872 -0.144738108</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.0020443562</internalNodes>
          <leafValues>0.0537780821 -0.572447002</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.0001141088</internalNodes>
          <leafValues>0.193129271 -0.165971041</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.000583818066</internalNodes>
          <leafValues>0.238581896 -0.116094835</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0107523538</internalNodes>
          <leafValues>0.114257216 -0.253558636</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.271418661</internalNodes>
          <leafValues>-0.763989627 0.0412618406</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.0154282283</internalNodes>
          <leafValues>-0.294425309 0.10967835</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.377500832</internalNodes>
          <leafValues>0.564094484 -0.06491445</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0246406496</internalNodes>
          <leafValues>0.404644728 -0.0667883605</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.000980649376</internalNodes>
          <leafValues>-0.116564319 0.248752385</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.75029957</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 107 -0.207017064</internalNodes>
          <leafValues>0.822710574 -0.666302204</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.093581602</internalNodes>
          <leafValues>0.562905252 -0.497064263</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0649174005</internalNodes>
          <leafValues>0.619643688 -0.213351443</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0178221315</internalNodes>
          <leafValues>0.461517841 -0.130467802</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.0042279819</internalNodes>
          <leafValues>-0.157717124 0.350714594</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.0132831931</internalNodes>
          <leafValues>-0.115766697 0.435006529</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.0110257193</internalNodes>
          <leafValues>0.324974656 -0.168565094</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00351148145</internalNodes>
          <leafValues>-0.104999073 0.465811849</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.001544461</internalNodes>
          <leafValues>0.102704577 -0.577398062</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.0120833833</internalNodes>
          <leafValues>-0.173842058 0.290758222</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.000798748631</internalNodes>
          <leafValues>0.0853585601 -0.536203384</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.00135150878</internalNodes>
          <leafValues>0.315508813 -0.155097499</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00211401051</internalNodes>
          <leafValues>0.374780416 -0.108000971</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0528031439</internalNodes>
          <leafValues>-0.18168284 0.29374364</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00506740902</internalNodes>
          <leafValues>-0.219016716 0.192308351</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.00834894646</internalNodes>
          <leafValues>-0.0869716704 0.431302845</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.0148405097</internalNodes>
          <leafValues>0.327773064 -0.105004899</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.00653194264</internalNodes>
          <leafValues>0.294554591 -0.121542931</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.0142394667</internalNodes>
          <leafValues>-0.263754815 0.149244159</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.111846864</internalNodes>
          <leafValues>0.120270722 -0.403714776</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.00143060181</internalNodes>
          <leafValues>-0.648970246 0.0551014505</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.019758109</internalNodes>
          <leafValues>0.522790372 -0.0783815384</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.0564850606</internalNodes>
          <leafValues>0.481171131 -0.0758482814</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.0027259693</internalNodes>
          <leafValues>0.134871081 -0.261931211</leafValues></_>
        <_>
          <internalNodes>0 -1 131 1.04891586</internalNodes>
          <leafValues>0.0431152359 -0.792619944</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.64258969</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 132 -1.08364284</internalNodes>
          <leafValues>0.647924483 -0.53052175</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.151218385</internalNodes>
          <leafValues>0.522625089 -0.269879282</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.000832068385</internalNodes>
          <leafValues>-0.444034785 0.283247888</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.28029564</internalNodes>
          <leafValues>0.677281499 -0.13898693</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.000790855149</internalNodes>
          <leafValues>0.205068678 -0.345489591</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.30245176</internalNodes>
          <leafValues>-0.701558173 0.0961838141</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.016963236</internalNodes>
          <leafValues>-0.562555671 0.0889691487</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.00514469016</internalNodes>
          <leafValues>-0.184915558 0.282673806</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.0193697363</internalNodes>
          <leafValues>-0.401853591 0.099490948</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0109915808</internalNodes>
          <leafValues>-0.139932156 0.295151472</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.089078255</internalNodes>
          <leafValues>-0.741166115 0.0536481254</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.0154344738</internalNodes>
          <leafValues>0.174717963 -0.226929203</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0141695496</internalNodes>
          <leafValues>-0.100996181 0.408516079</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.129511461</internalNodes>
          <leafValues>-0.530542195 0.0696233884</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.00957837328</internalNodes>
          <leafValues>0.231009975 -0.165611565</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.00163219857</internalNodes>
          <leafValues>0.226770282 -0.152860686</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.0274177827</internalNodes>
          <leafValues>-0.403155386 0.0912480578</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00195912458</internalNodes>
          <leafValues>0.265278637 -0.143646389</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.096486941</internalNodes>
          <leafValues>0.0820399746 -0.442134351</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.0636851713</internalNodes>
          <leafValues>-0.365109056 0.0983771905</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.000848493073</internalNodes>
          <leafValues>-0.160556525 0.235818669</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0100903213</internalNodes>
          <leafValues>0.303839535 -0.10601794</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.00456328969</internalNodes>
          <leafValues>-0.131356776 0.207530394</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.129468977</internalNodes>
          <leafValues>0.532784402 -0.0546554849</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.000538134598</internalNodes>
          <leafValues>0.20722203 -0.152221605</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0443592444</internalNodes>
          <leafValues>0.0895246565 -0.347122222</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.121110767</internalNodes>
          <leafValues>-0.744431496 0.0358834453</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.0118228458</internalNodes>
          <leafValues>0.245459706 -0.119097628</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.0828151181</internalNodes>
          <leafValues>0.0716715232 -0.468941063</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.014185396</internalNodes>
          <leafValues>0.0625635087 -0.459026486</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.091815263</internalNodes>
          <leafValues>0.0656954944 -0.461758852</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.033914499</internalNodes>
          <leafValues>0.262126684 -0.120345481</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.0214907452</internalNodes>
          <leafValues>-0.46455434 0.0691431686</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0789919123</internalNodes>
          <leafValues>-0.602676928 0.0480598621</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.000878687366</internalNodes>
          <leafValues>-0.133253053 0.211188331</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.0161077529</internalNodes>
          <leafValues>0.164274514 -0.189877704</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.00846407097</internalNodes>
          <leafValues>-0.637579858 0.0458597168</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.052681081</internalNodes>
          <leafValues>0.0517626256 -0.474506378</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.00393565977</internalNodes>
          <leafValues>-0.110218614 0.251110762</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.104918152</internalNodes>
          <leafValues>0.068794407 -0.430992931</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.135287106</internalNodes>
          <leafValues>0.0774267316 -0.298715055</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.0300383866</internalNodes>
          <leafValues>0.0632003993 -0.437567979</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.4443537</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 174 -0.667823672</internalNodes>
          <leafValues>0.562903047 -0.64261812</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.00712431688</internalNodes>
          <leafValues>0.246961266 -0.452352375</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.00132666423</internalNodes>
          <leafValues>-0.400060743 0.209920794</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.0172531586</internalNodes>
          <leafValues>0.259588748 -0.220368758</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0106139751</internalNodes>
          <leafValues>0.329714179 -0.154588342</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.0075103878</internalNodes>
          <leafValues>0.264642477 -0.182194233</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.114460595</internalNodes>
          <leafValues>0.0742278844 -0.491697848</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.0129631357</internalNodes>
          <leafValues>-0.134822845 0.281336337</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.0175991468</internalNodes>
          <leafValues>0.100778461 -0.408269674</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.00265393546</internalNodes>
          <leafValues>-0.12207412 0.323245496</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.00645875931</internalNodes>
          <leafValues>-0.105208173 0.364578336</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.101314321</internalNodes>
          <leafValues>-0.853714049 0.0465901345</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.0172218531</internalNodes>
          <leafValues>0.0368262865 -0.655248284</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.00119885383</internalNodes>
          <leafValues>0.213895693 -0.153812036</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00314672245</internalNodes>
          <leafValues>0.288089871 -0.0994898751</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -1.07523751</internalNodes>
          <leafValues>0.413280874 -0.0658024475</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.104606867</internalNodes>
          <leafValues>0.0854369625 -0.383339345</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.0790231228</internalNodes>
          <leafValues>0.085930571 -0.302222788</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0298777856</internalNodes>
          <leafValues>0.14863117 -0.186773688</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.0968628749</internalNodes>
          <leafValues>-0.0396676399 0.713183463</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.000760808587</internalNodes>
          <leafValues>0.0826230496 -0.297605455</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.000232717022</internalNodes>
          <leafValues>0.143514514 -0.163240075</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.253108203</internalNodes>
          <leafValues>-0.814953864 0.0298527516</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.103779301</internalNodes>
          <leafValues>-0.831928253 0.0211587977</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00208972674</internalNodes>
          <leafValues>0.333441377 -0.0946116671</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00127673009</internalNodes>
          <leafValues>-0.0808875263 0.28222996</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.00325363898</internalNodes>
          <leafValues>-0.543113887 0.0468798876</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.0769368857</internalNodes>
          <leafValues>-0.750614762 0.0258309916</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00119614974</internalNodes>
          <leafValues>0.169785708 -0.13635923</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.00200675172</internalNodes>
          <leafValues>0.181642652 -0.132662803</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0019026224</internalNodes>
          <leafValues>0.187794358 -0.134961173</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.127165794</internalNodes>
          <leafValues>0.0418784805 -0.498199522</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00946317054</internalNodes>
          <leafValues>0.0779627115 -0.285460055</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0144494902</internalNodes>
          <leafValues>0.226487428 -0.101713873</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.000484606891</internalNodes>
          <leafValues>0.189747736 -0.133779719</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.00474181771</internalNodes>
          <leafValues>0.136301696 -0.191202596</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.0170065146</internalNodes>
          <leafValues>0.238840923 -0.107189149</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.0216950439</internalNodes>
          <leafValues>0.0681797192 -0.329645514</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00714235846</internalNodes>
          <leafValues>-0.679222524 0.031719733</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.00316374586</internalNodes>
          <leafValues>0.402771056 -0.0587806962</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.00526548643</internalNodes>
          <leafValues>-0.316101104 0.072332114</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.64369607</internalNodes>
          <leafValues>0.0458889082 -0.458457023</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.0240179412</internalNodes>
          <leafValues>-0.751062751 0.0287941452</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.000446917897</internalNodes>
          <leafValues>-0.157734886 0.159240037</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.254687816</internalNodes>
          <leafValues>-0.578160346 0.0370677114</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.0124551319</internalNodes>
          <leafValues>-0.876865864 0.0192811228</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.0100782262</internalNodes>
          <leafValues>0.0382076353 -0.453092188</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.0144077595</internalNodes>
          <leafValues>-0.0809230432 0.247217715</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0195962358</internalNodes>
          <leafValues>0.226561457 -0.0872002542</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.0987641215</internalNodes>
          <leafValues>-0.14118889 0.168262184</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.41614234</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 224 -0.447047502</internalNodes>
          <leafValues>0.544894934 -0.525056243</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.475550056</internalNodes>
          <leafValues>0.362683445 -0.251760125</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.00396099221</internalNodes>
          <leafValues>-0.319606334 0.226140887</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.00277356803</internalNodes>
          <leafValues>-0.369391084 0.138307899</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00644340273</internalNodes>
          <leafValues>0.24148418 -0.211448342</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.10813421</internalNodes>
          <leafValues>-0.66018492 0.0700821131</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00819654297</internalNodes>
          <leafValues>0.225727588 -0.161099315</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.00250406377</internalNodes>
          <leafValues>-0.149853885 0.252736181</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0809109434</internalNodes>
          <leafValues>0.101923376 -0.369348854</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.012229627</internalNodes>
          <leafValues>0.387614578 -0.0872565582</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00257315952</internalNodes>
          <leafValues>0.217771709 -0.162751541</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.00228263065</internalNodes>
          <leafValues>0.161517799 -0.210923612</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0835070759</internalNodes>
          <leafValues>-0.556371987 0.057594832</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.00385674322</internalNodes>
          <leafValues>-0.132205293 0.244435668</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.00328828767</internalNodes>
          <leafValues>0.267897725 -0.114053257</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.00172922062</internalNodes>
          <leafValues>0.062238384 -0.43755275</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.0221534502</internalNodes>
          <leafValues>-0.342724204 0.077176623</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.00123628834</internalNodes>
          <leafValues>0.238358691 -0.100762539</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.293572992</internalNodes>
          <leafValues>0.0267967302 -1</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.0584872961</internalNodes>
          <leafValues>-0.562769592 0.034326341</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00101371249</internalNodes>
          <leafValues>0.392481565 -0.0738410428</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0580804646</internalNodes>
          <leafValues>-0.565988481 0.0483735949</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.0126122572</internalNodes>
          <leafValues>0.0396410488 -0.552642703</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.0917439908</internalNodes>
          <leafValues>0.0478890538 -0.456807822</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.0281238891</internalNodes>
          <leafValues>-0.139921337 0.19334504</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.00282672816</internalNodes>
          <leafValues>-0.123748422 0.194323495</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.0936610848</internalNodes>
          <leafValues>0.0383551568 -0.548251033</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0302302279</internalNodes>
          <leafValues>-0.295941144 0.0706833377</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.00253735529</internalNodes>
          <leafValues>0.0534401201 -0.385744214</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.277552485</internalNodes>
          <leafValues>-0.307112098 0.0687941387</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.00424272567</internalNodes>
          <leafValues>-0.109081015 0.204899639</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.0135204718</internalNodes>
          <leafValues>-0.0625532717 0.327269137</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.118913963</internalNodes>
          <leafValues>0.0391865112 -0.512602925</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.0172020681</internalNodes>
          <leafValues>0.0632740185 -0.326408029</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.000831835496</internalNodes>
          <leafValues>0.152404249 -0.130097538</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.0210914388</internalNodes>
          <leafValues>-0.368550181 0.0541929193</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.134874403</internalNodes>
          <leafValues>-0.560830891 0.0350890942</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00145084981</internalNodes>
          <leafValues>0.157567382 -0.127236307</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.0130995698</internalNodes>
          <leafValues>0.241135478 -0.0881222859</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.00414793938</internalNodes>
          <leafValues>0.199653327 -0.11133682</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.0204652082</internalNodes>
          <leafValues>-0.694172084 0.0318878554</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.00539803784</internalNodes>
          <leafValues>-0.396112055 0.0494182594</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.00411235634</internalNodes>
          <leafValues>-0.589030862 0.0316422507</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.0545862392</internalNodes>
          <leafValues>0.0403548516 -0.466602296</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.0126122953</internalNodes>
          <leafValues>0.0849150941 -0.247006118</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.00630262401</internalNodes>
          <leafValues>-0.0948385894 0.217116088</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.000814199506</internalNodes>
          <leafValues>-0.104749255 0.172209546</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.00661021424</internalNodes>
          <leafValues>-0.0899079293 0.209718361</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.00200717198</internalNodes>
          <leafValues>0.0260526147 -0.740651906</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.181285232</internalNodes>
          <leafValues>-0.984284043 0.0145048164</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.0053270408</internalNodes>
          <leafValues>-0.119582579 0.159201369</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00202546362</internalNodes>
          <leafValues>0.0547914207 -0.346990407</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.017992273</internalNodes>
          <leafValues>0.0226549115 -0.761418402</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.0185843669</internalNodes>
          <leafValues>-0.812192261 0.0176778734</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.361468673</internalNodes>
          <leafValues>-1 0.0118508069</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.00694835</internalNodes>
          <leafValues>-0.0848901868 0.218027309</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.00320247724</internalNodes>
          <leafValues>0.182833642 -0.136092991</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>75</maxWeakCount>
      <stageThreshold>-1.39309263</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 281 -0.739784718</internalNodes>
          <leafValues>0.512120068 -0.391355485</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.0013666579</internalNodes>
          <leafValues>-0.432330608 0.228958711</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0169106554</internalNodes>
          <leafValues>0.161834702 -0.466606855</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.151105165</internalNodes>
          <leafValues>0.20777376 -0.309749365</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.00187370973</internalNodes>
          <leafValues>0.147488803 -0.274193943</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.0188708678</internalNodes>
          <leafValues>0.25603196 -0.144567773</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.00842402503</internalNodes>
          <leafValues>-0.13277261 0.213941813</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0192760248</internalNodes>
          <leafValues>-0.100517869 0.300298035</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.00559872855</internalNodes>
          <leafValues>-0.104684897 0.339731812</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.00726051256</internalNodes>
          <leafValues>0.0982593149 -0.281603485</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00729319919</internalNodes>
          <leafValues>-0.13035807 0.219485983</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.00186646101</internalNodes>
          <leafValues>-0.125341967 0.21689406</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.112615272</internalNodes>
          <leafValues>0.0695466101 -0.362084597</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.276098728</internalNodes>
          <leafValues>-0.572084367 0.0411453396</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.00407340936</internalNodes>
          <leafValues>-0.108383134 0.228424475</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.00235263677</internalNodes>
          <leafValues>0.124590285 -0.205187768</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.105139889</internalNodes>
          <leafValues>0.0418766774 -0.585864365</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0827593356</internalNodes>
          <leafValues>-0.392501354 0.0570732281</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.191287816</internalNodes>
          <leafValues>-0.790675521 0.0267689247</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.0160186179</internalNodes>
          <leafValues>0.0537616313 -0.392718017</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.242494926</internalNodes>
          <leafValues>-0.703459024 0.0324523933</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00181769533</internalNodes>
          <leafValues>0.227326512 -0.0961892903</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.0912612081</internalNodes>
          <leafValues>-0.371524036 0.0535931028</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.0037723314</internalNodes>
          <leafValues>-0.146111652 0.126507223</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.10970208</internalNodes>
          <leafValues>0.0483237691 -0.51851064</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.0310298391</internalNodes>
          <leafValues>0.0232029427 -0.729127407</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.0830992088</internalNodes>
          <leafValues>0.390988648 -0.0532711111</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.00633584149</internalNodes>
          <leafValues>-0.120416872 0.162081897</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0832719281</internalNodes>
          <leafValues>0.0575296395 -0.352592349</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.074459061</internalNodes>
          <leafValues>0.0543936677 -0.413843989</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.0157111771</internalNodes>
          <leafValues>-0.0514154658 0.426909804</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.0357387513</internalNodes>
          <leafValues>0.0393487401 -0.515128314</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0191839971</internalNodes>
          <leafValues>0.0357724875 -0.494124711</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.00353620946</internalNodes>
          <leafValues>-0.0756098479 0.300823778</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.000591322547</internalNodes>
          <leafValues>-0.144910991 0.157158911</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.0575561821</internalNodes>
          <leafValues>0.341122657 -0.0584792122</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.0017467998</internalNodes>
          <leafValues>0.0661784932 -0.313680321</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.00266255066</internalNodes>
          <leafValues>-0.110836796 0.173799574</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0666853338</internalNodes>
          <leafValues>-0.296540946 0.0574545935</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.00213611941</internalNodes>
          <leafValues>0.410726756 -0.0425269715</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.0120685585</internalNodes>
          <leafValues>-0.530456424 0.0349090025</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00214902801</internalNodes>
          <leafValues>-0.174175441 0.100214235</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.00623989198</internalNodes>
          <leafValues>0.328052551 -0.061207816</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.131268173</internalNodes>
          <leafValues>0.0271447618 -0.64736551</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0354956649</internalNodes>
          <leafValues>-0.593455911 0.0260027535</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.000876015227</internalNodes>
          <leafValues>0.0509010442 -0.313323706</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0855554119</internalNodes>
          <leafValues>-0.0368055366 0.441269755</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.0894441754</internalNodes>
          <leafValues>0.0505452752 -0.338319421</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.000821902067</internalNodes>
          <leafValues>-0.132966265 0.126837209</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.010758888</internalNodes>
          <leafValues>-0.211568043 0.070948042</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.0294430293</internalNodes>
          <leafValues>-0.649381399 0.0228173677</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.0296508949</internalNodes>
          <leafValues>-0.520708263 0.027307732</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.012290325</internalNodes>
          <leafValues>-0.0487168282 0.332965136</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.122125536</internalNodes>
          <leafValues>0.12326926 -0.150313452</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.20904398</internalNodes>
          <leafValues>-0.355243444 0.0470248349</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.00696418528</internalNodes>
          <leafValues>0.261378407 -0.0694309622</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.00257931091</internalNodes>
          <leafValues>-0.120580666 0.146550119</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.000743733195</internalNodes>
          <leafValues>-0.112328343 0.199651852</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0140610076</internalNodes>
          <leafValues>0.289651155 -0.058712095</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.00284172082</internalNodes>
          <leafValues>0.0788447112 -0.216952235</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.0316372141</internalNodes>
          <leafValues>-0.485960007 0.0356030799</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.00617279857</internalNodes>
          <leafValues>-0.149763599 0.107069403</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.00866540521</internalNodes>
          <leafValues>-0.0746749863 0.220658556</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.302889377</internalNodes>
          <leafValues>0.0444138832 -0.404168844</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0216187052</internalNodes>
          <leafValues>-0.480447173 0.0306603815</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00104947109</internalNodes>
          <leafValues>0.136963919 -0.111174852</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.0150969913</internalNodes>
          <leafValues>-0.563630521 0.0261753667</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.331397504</internalNodes>
          <leafValues>-0.580885053 0.0232082717</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0236200206</internalNodes>
          <leafValues>-0.69795078 0.0180000234</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.00139858585</internalNodes>
          <leafValues>0.0261728913 -0.493158042</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.000760257361</internalNodes>
          <leafValues>0.0842221305 -0.166443855</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.00362775242</internalNodes>
          <leafValues>-0.104998842 0.151109755</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00426762225</internalNodes>
          <leafValues>-0.0937303752 0.16698119</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0211469531</internalNodes>
          <leafValues>0.163668156 -0.0942631066</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.069419533</internalNodes>
          <leafValues>-0.0315817632 0.471973091</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.55538344</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 356 -0.100454226</internalNodes>
          <leafValues>0.416214228 -0.344399601</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0409105942</internalNodes>
          <leafValues>0.367050022 -0.278789431</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00201992085</internalNodes>
          <leafValues>0.192440212 -0.395651579</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0153327007</internalNodes>
          <leafValues>-0.299857587 0.170320332</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.00527745718</internalNodes>
          <leafValues>0.138676345 -0.239864573</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.0471321568</internalNodes>
          <leafValues>-0.0592470355 0.535756409</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.000947844703</internalNodes>
          <leafValues>0.246751517 -0.120931745</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00586522277</internalNodes>
          <leafValues>0.125555828 -0.220122933</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.268672675</internalNodes>
          <leafValues>-0.752003074 0.0343802683</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.00551417191</internalNodes>
          <leafValues>-0.114159077 0.223522261</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0048761433</internalNodes>
          <leafValues>0.139037669 -0.208639801</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.0420288555</internalNodes>
          <leafValues>-0.649611533 0.0502461828</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.0140580703</internalNodes>
          <leafValues>-0.0702221841 0.405148059</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.0666405559</internalNodes>
          <leafValues>-0.541796982 0.0531284064</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.0182322673</internalNodes>
          <leafValues>-0.28928265 0.0823972449</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.0880261362</internalNodes>
          <leafValues>0.06000356 -0.35712567</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.398714811</internalNodes>
          <leafValues>0.369525284 -0.0695107356</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.083351627</internalNodes>
          <leafValues>0.0494617 -0.466722369</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.206548631</internalNodes>
          <leafValues>-0.597809434 0.0342787504</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.0136891045</internalNodes>
          <leafValues>-0.375137776 0.0484003425</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.00227844855</internalNodes>
          <leafValues>-0.112802677 0.176062271</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.011528343</internalNodes>
          <leafValues>0.0716678947 -0.256732285</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.00294587808</internalNodes>
          <leafValues>-0.152287647 0.139483809</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.00198372244</internalNodes>
          <leafValues>0.198149323 -0.0881057605</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.00871895254</internalNodes>
          <leafValues>0.0393883884 -0.481807709</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.0319764502</internalNodes>
          <leafValues>0.0262524933 -0.653812647</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0989512056</internalNodes>
          <leafValues>0.036031533 -0.449075639</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.0275032297</internalNodes>
          <leafValues>0.310463041 -0.0636283159</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0851875097</internalNodes>
          <leafValues>-0.378636628 0.0490112156</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0255588926</internalNodes>
          <leafValues>0.0594296604 -0.298412859</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0671156347</internalNodes>
          <leafValues>-0.546882331 0.0285005607</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.00297886739</internalNodes>
          <leafValues>-0.0625056922 0.281674951</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00866505876</internalNodes>
          <leafValues>-0.423704624 0.0383253321</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0301034115</internalNodes>
          <leafValues>0.0304709263 -0.479880035</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.00889614411</internalNodes>
          <leafValues>0.189818487 -0.0941443518</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.108364224</internalNodes>
          <leafValues>0.0718923807 -0.234611362</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.00431199418</internalNodes>
          <leafValues>-0.0801583529 0.225729734</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.10189981</internalNodes>
          <leafValues>0.0542777702 -0.333835304</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.00105004245</internalNodes>
          <leafValues>-0.108230546 0.173259631</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.00934214517</internalNodes>
          <leafValues>-0.369680166 0.0439846441</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.0568286069</internalNodes>
          <leafValues>0.0352279246 -0.437872112</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.00247382326</internalNodes>
          <leafValues>-0.123634599 0.123215884</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.00212511886</internalNodes>
          <leafValues>0.216330379 -0.0772640258</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.00892855041</internalNodes>
          <leafValues>-0.379861474 0.039553903</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.0184590723</internalNodes>
          <leafValues>-0.298786044 0.0494937487</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.00861904398</internalNodes>
          <leafValues>0.0448498875 -0.358485073</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.128262103</internalNodes>
          <leafValues>0.0420626551 -0.375042826</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.15853855</internalNodes>
          <leafValues>0.270231932 -0.0617895313</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.32434541</internalNodes>
          <leafValues>-0.446427941 0.0405504182</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.0157681815</internalNodes>
          <leafValues>0.202856913 -0.0771715939</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.00585758407</internalNodes>
          <leafValues>-0.0888351426 0.169613212</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.00324248895</internalNodes>
          <leafValues>-0.0920561478 0.179065064</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.00190751487</internalNodes>
          <leafValues>-0.18217203 0.0911500677</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.10345462</internalNodes>
          <leafValues>-0.347983986 0.0450844765</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.0627045184</internalNodes>
          <leafValues>-0.214831114 0.0692693442</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.443721294</internalNodes>
          <leafValues>0.545973539 -0.029747881</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.0244309548</internalNodes>
          <leafValues>-0.786487281 0.0223261099</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.00414952729</internalNodes>
          <leafValues>0.198761851 -0.0770877674</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.00188585604</internalNodes>
          <leafValues>-0.111978061 0.190528184</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0015674954</internalNodes>
          <leafValues>-0.0709332451 0.229246348</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.0126489513</internalNodes>
          <leafValues>-0.410303563 0.0415652916</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.203009993</internalNodes>
          <leafValues>0.0316201411 -0.481998563</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.0261817388</internalNodes>
          <leafValues>-0.810720265 0.0170497932</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00105776754</internalNodes>
          <leafValues>0.0862686187 -0.178967431</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.0447014421</internalNodes>
          <leafValues>-0.47872895 0.0321497321</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.00557116186</internalNodes>
          <leafValues>0.165276185 -0.104274914</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0300074145</internalNodes>
          <leafValues>-0.0567291304 0.287599534</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.0242306851</internalNodes>
          <leafValues>-0.0582416654 0.297589123</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.0014140167</internalNodes>
          <leafValues>0.0799751207 -0.232568935</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.00112453289</internalNodes>
          <leafValues>0.205454171 -0.0736920163</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.0414084792</internalNodes>
          <leafValues>-0.645384431 0.0255159661</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.000637644553</internalNodes>
          <leafValues>-0.10780751 0.133274928</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0252496805</internalNodes>
          <leafValues>-0.32945478 0.0442405865</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.0170052759</internalNodes>
          <leafValues>0.0845387727 -0.188013077</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.00395906856</internalNodes>
          <leafValues>0.0425843559 -0.336124927</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00791135244</internalNodes>
          <leafValues>0.078900665 -0.197283775</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.00645893067</internalNodes>
          <leafValues>0.0321977176 -0.465140581</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00123458379</internalNodes>
          <leafValues>-0.399685085 0.0380927026</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.169838279</internalNodes>
          <leafValues>-0.575868309 0.0246460587</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.00608350337</internalNodes>
          <leafValues>0.0413584746 -0.330183566</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.40401971</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 436 -0.375648737</internalNodes>
          <leafValues>0.28379032 -0.515759826</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00235372549</internalNodes>
          <leafValues>-0.381502718 0.134354725</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.103439279</internalNodes>
          <leafValues>0.194408074 -0.232266307</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.00495918654</internalNodes>
          <leafValues>0.138513714 -0.345216453</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.130314082</internalNodes>
          <leafValues>0.275109202 -0.134838328</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.156584024</internalNodes>
          <leafValues>-0.517537475 0.0686512366</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0211604331</internalNodes>
          <leafValues>0.0782471448 -0.389506698</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.120026074</internalNodes>
          <leafValues>-0.346591949 0.0726359561</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.427945524</internalNodes>
          <leafValues>-0.747153997 0.0237761978</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.0417403765</internalNodes>
          <leafValues>-0.151827186 0.148177788</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.0723625124</internalNodes>
          <leafValues>-0.0447012186 0.504797578</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.0162778217</internalNodes>
          <leafValues>0.123554401 -0.18564865</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0714316815</internalNodes>
          <leafValues>0.0525008999 -0.409754485</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.047624696</internalNodes>
          <leafValues>0.176256806 -0.135133147</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.000804556359</internalNodes>
          <leafValues>0.162498847 -0.120164976</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0452199504</internalNodes>
          <leafValues>0.0898798332 -0.225122899</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.130079746</internalNodes>
          <leafValues>0.0465457551 -0.377700061</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.0148431072</internalNodes>
          <leafValues>0.0390847847 -0.412911624</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0382274538</internalNodes>
          <leafValues>-0.658077896 0.0240756106</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.00230953377</internalNodes>
          <leafValues>-0.103977896 0.162396207</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.00127671636</internalNodes>
          <leafValues>0.271954805 -0.100683004</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.0124602001</internalNodes>
          <leafValues>-0.759148419 0.0234864578</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.0176792443</internalNodes>
          <leafValues>0.283402532 -0.0608962253</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.00365883019</internalNodes>
          <leafValues>-0.497066706 0.035505224</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.0132418917</internalNodes>
          <leafValues>0.221619025 -0.0770552307</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0362734795</internalNodes>
          <leafValues>-0.301875621 0.0586268678</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.00184502895</internalNodes>
          <leafValues>-0.341595054 0.046091605</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.00804525428</internalNodes>
          <leafValues>-0.299193174 0.0520307682</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.00379840564</internalNodes>
          <leafValues>0.142224535 -0.111914948</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.0598311275</internalNodes>
          <leafValues>0.0729402304 -0.252060801</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.00628301967</internalNodes>
          <leafValues>-0.126202911 0.133804679</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.366026968</internalNodes>
          <leafValues>0.0205299705 -0.811335564</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.0152823832</internalNodes>
          <leafValues>0.179836154 -0.0918600261</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.00546095055</internalNodes>
          <leafValues>-0.0830967575 0.298767865</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.0298963115</internalNodes>
          <leafValues>-0.380099446 0.0381141566</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.00155022228</internalNodes>
          <leafValues>0.1388693 -0.0998095945</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.000928582391</internalNodes>
          <leafValues>-0.409102768 0.0375778861</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.00191411655</internalNodes>
          <leafValues>0.101920806 -0.14584744</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.00185394159</internalNodes>
          <leafValues>-0.118023328 0.125288874</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.0299789421</internalNodes>
          <leafValues>-0.844886541 0.016789075</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.00233475585</internalNodes>
          <leafValues>0.0143844038 -0.742302656</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0332793221</internalNodes>
          <leafValues>-0.624211133 0.0185840596</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0090164002</internalNodes>
          <leafValues>0.162082642 -0.100186408</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.00542439148</internalNodes>
          <leafValues>0.172875687 -0.0827009007</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.0423501134</internalNodes>
          <leafValues>-0.26791656 0.0513956174</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.0119485669</internalNodes>
          <leafValues>-0.27105543 0.0526730046</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.0501563698</internalNodes>
          <leafValues>0.0206503756 -0.638361037</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.163971275</internalNodes>
          <leafValues>0.0274024047 -0.474062055</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.0894544572</internalNodes>
          <leafValues>-0.0362711959 0.439078301</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.00684410706</internalNodes>
          <leafValues>0.133837506 -0.118666574</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.302618384</internalNodes>
          <leafValues>-0.943758488 0.0145519776</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0207694713</internalNodes>
          <leafValues>-0.833938718 0.0114614414</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.0710519031</internalNodes>
          <leafValues>-0.249680296 0.0516311638</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0617244802</internalNodes>
          <leafValues>0.0425871648 -0.317240834</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.0034531951</internalNodes>
          <leafValues>0.147013694 -0.108522132</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.379049718</internalNodes>
          <leafValues>-0.636223197 0.0219451301</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.00762948161</internalNodes>
          <leafValues>0.067110382 -0.200058252</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.00662143435</internalNodes>
          <leafValues>-0.4138726 0.0281515252</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00137102697</internalNodes>
          <leafValues>-0.103412181 0.119290344</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.00912648719</internalNodes>
          <leafValues>-0.280067146 0.0446677282</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.455014169</internalNodes>
          <leafValues>0.0199806131 -0.639289856</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.0284868293</internalNodes>
          <leafValues>0.0230805129 -0.472652912</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.12548925</internalNodes>
          <leafValues>0.0165692326 -0.635339677</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.0034290161</internalNodes>
          <leafValues>-0.0454036295 0.287414938</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.048491966</internalNodes>
          <leafValues>0.183583602 -0.0715615824</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.000897521211</internalNodes>
          <leafValues>-0.086248979 0.16990009</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.0224796124</internalNodes>
          <leafValues>0.0884517506 -0.162264898</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.0245773513</internalNodes>
          <leafValues>0.120410442 -0.114493862</leafValues></_>
        <_>
          <internalNodes>0 -1 504 0.0332313515</internalNodes>
          <leafValues>0.0787883475 -0.177603319</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.258719742</internalNodes>
          <leafValues>0.528260529 -0.0239153393</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.0239054188</internalNodes>
          <leafValues>0.0282147676 -0.508958638</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.150621653</internalNodes>
          <leafValues>-0.837792099 0.0123744719</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00155600905</internalNodes>
          <leafValues>-0.076039955 0.167774662</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.00161693234</internalNodes>
          <leafValues>0.141441703 -0.0871694982</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.0031275209</internalNodes>
          <leafValues>0.187306568 -0.0647226498</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.00255698408</internalNodes>
          <leafValues>-0.414080143 0.0290445518</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.0856890976</internalNodes>
          <leafValues>0.0108563052 -0.892178595</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0849463195</internalNodes>
          <leafValues>-0.602529883 0.0144320847</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.00242288387</internalNodes>
          <leafValues>0.100630037 -0.106988259</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.00764896115</internalNodes>
          <leafValues>-0.514150321 0.0216276739</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.45081306</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 516 -0.40629369</internalNodes>
          <leafValues>0.294510126 -0.397708356</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.105915993</internalNodes>
          <leafValues>0.275884777 -0.222121567</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.00288217794</internalNodes>
          <leafValues>-0.242885306 0.209112957</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.00121133716</internalNodes>
          <leafValues>-0.373283088 0.0982648209</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.00176571752</internalNodes>
          <leafValues>0.154477 -0.233372971</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.0161467772</internalNodes>
          <leafValues>0.0850018635 -0.355937004</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.144950897</internalNodes>
          <leafValues>-0.645159245 0.0358162262</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.00195501</internalNodes>
          <leafValues>0.126505569 -0.194471568</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.105644159</internalNodes>
          <leafValues>0.0805549324 -0.29450345</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.0125610661</internalNodes>
          <leafValues>-0.0934513062 0.250336468</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.0120820459</internalNodes>
          <leafValues>0.383855373 -0.0512447171</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.000640154816</internalNodes>
          <leafValues>0.0956248119 -0.20613645</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -1.03452063</internalNodes>
          <leafValues>0.213827178 -0.0965054855</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.0222708229</internalNodes>
          <leafValues>0.052879598 -0.355161399</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0365236364</internalNodes>
          <leafValues>-0.0564009957 0.329512864</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.000401375379</internalNodes>
          <leafValues>0.148124978 -0.113177299</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.0100982338</internalNodes>
          <leafValues>0.143689767 -0.13287729</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.0645828992</internalNodes>
          <leafValues>-0.524608016 0.0295672733</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.0667391345</internalNodes>
          <leafValues>-0.540689111 0.0250818841</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.0186323263</internalNodes>
          <leafValues>-0.286349654 0.0479436815</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.00924403407</internalNodes>
          <leafValues>0.224524811 -0.0773346648</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.00149711885</internalNodes>
          <leafValues>-0.115610979 0.199969962</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.087036252</internalNodes>
          <leafValues>0.0484403297 -0.308238864</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.00082924607</internalNodes>
          <leafValues>-0.077317521 0.202635318</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.00112762232</internalNodes>
          <leafValues>0.108279608 -0.132341132</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.118334018</internalNodes>
          <leafValues>0.0558473654 -0.271557271</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.024741238</internalNodes>
          <leafValues>0.296693802 -0.0472746007</leafValues></_>
        <_>
          <internalNodes>0 -1 543 0.00760564581</internalNodes>
          <leafValues>0.0605569109 -0.235667899</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.113967329</internalNodes>
          <leafValues>0.0273779053 -0.513294041</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.0162568204</internalNodes>
          <leafValues>0.136219338 -0.0980818346</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.0659664869</internalNodes>
          <leafValues>-0.0223104153 0.664431572</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.0189345889</internalNodes>
          <leafValues>0.148967028 -0.0982853174</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.0960765481</internalNodes>
          <leafValues>0.0518871769 -0.313398331</leafValues></_>
        <_>
          <internalNodes>0 -1 549 0.0429930612</internalNodes>
          <leafValues>-0.0315933935 0.447811961</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00133903325</internalNodes>
          <leafValues>-0.165866435 0.0828591064</leafValues></_>
        <_>
          <internalNodes>0 -1 551 0.00331111019</internalNodes>
          <leafValues>-0.0614151843 0.223897696</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0233230181</internalNodes>
          <leafValues>-0.548857152 0.0247127451</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.00241805706</internalNodes>
          <leafValues>-0.116557553 0.118976034</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.0193095244</internalNodes>
          <leafValues>-0.662562549 0.0203315876</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.00203516288</internalNodes>
          <leafValues>-0.0469445027 0.290093243</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.00208567316</internalNodes>
          <leafValues>-0.0459398478 0.274982631</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0835707337</internalNodes>
          <leafValues>-0.700103223 0.0185178705</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.00852784421</internalNodes>
          <leafValues>0.0477073975 -0.241108939</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.0179673899</internalNodes>
          <leafValues>-0.81127578 0.0136741968</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.0593135878</internalNodes>
          <leafValues>0.0131052416 -0.734631121</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0635245964</internalNodes>
          <leafValues>-0.220493793 0.054984767</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.0451045036</internalNodes>
          <leafValues>-0.281682044 0.0457288846</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.00328948209</internalNodes>
          <leafValues>-0.0864169374 0.153209224</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.00386583805</internalNodes>
          <leafValues>-0.0809649304 0.159213394</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.0811186731</internalNodes>
          <leafValues>0.0267512053 -0.510368645</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.0366571993</internalNodes>
          <leafValues>0.0735975802 -0.162142158</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.391958416</internalNodes>
          <leafValues>0.522514403 -0.0247760043</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.00116588315</internalNodes>
          <leafValues>0.135215715 -0.0888758078</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.0005946405</internalNodes>
          <leafValues>-0.0759858489 0.150257081</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.000106625259</internalNodes>
          <leafValues>0.109919652 -0.100417018</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.00398991117</internalNodes>
          <leafValues>-0.572861969 0.0201358814</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.216920674</internalNodes>
          <leafValues>-0.228628293 0.0445272326</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.00130903395</internalNodes>
          <leafValues>-0.0884667933 0.153858975</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.347304463</internalNodes>
          <leafValues>0.231761426 -0.0573706068</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.205278367</internalNodes>
          <leafValues>-0.559509039 0.0215723552</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.000287822593</internalNodes>
          <leafValues>-0.212545425 0.0576042943</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.05940561</internalNodes>
          <leafValues>0.0228382368 -0.511008441</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.00437250827</internalNodes>
          <leafValues>-0.0719736964 0.193639517</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00562941004</internalNodes>
          <leafValues>0.164385781 -0.0699409023</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.0681745261</internalNodes>
          <leafValues>-0.632059813 0.018771844</leafValues></_>
        <_>
          <internalNodes>0 -1 581 0.0788255036</internalNodes>
          <leafValues>0.0577052459 -0.192378372</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0420158543</internalNodes>
          <leafValues>0.203842521 -0.0624147654</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.00538915815</internalNodes>
          <leafValues>-0.267831683 0.0431616418</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0822122172</internalNodes>
          <leafValues>-0.494646013 0.0229630489</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.167601496</internalNodes>
          <leafValues>-0.0839303583 0.130463466</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.0371055156</internalNodes>
          <leafValues>0.0300157946 -0.386076719</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.390680939</internalNodes>
          <leafValues>0.0113935154 -0.885860682</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0687589049</internalNodes>
          <leafValues>-0.109672859 0.0980838016</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.39931637</internalNodes>
          <leafValues>0.340574563 -0.0430635549</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.017893346</internalNodes>
          <leafValues>-0.450335503 0.0250040609</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00428540772</internalNodes>
          <leafValues>0.12054953 -0.0865856931</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.000617858022</internalNodes>
          <leafValues>-0.201632172 0.0650734231</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.00207965565</internalNodes>
          <leafValues>0.0200527888 -0.501435816</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.0186626054</internalNodes>
          <leafValues>-0.385598838 0.0259222016</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.014680136</internalNodes>
          <leafValues>-0.0574689321 0.18570371</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.50913727</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 596 -0.173937708</internalNodes>
          <leafValues>0.263619363 -0.414656758</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.555039287</internalNodes>
          <leafValues>0.233499601 -0.267270088</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.00134918839</internalNodes>
          <leafValues>-0.355400592 0.141133562</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.0112447888</internalNodes>
          <leafValues>0.077687189 -0.386106133</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.237299263</internalNodes>
          <leafValues>0.208229035 -0.122744657</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00150475709</internalNodes>
          <leafValues>0.3312172 -0.104837902</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.0150761437</internalNodes>
          <leafValues>0.0938439667 -0.232779577</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.00970404223</internalNodes>
          <leafValues>-0.399306923 0.058147341</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.337340415</internalNodes>
          <leafValues>0.518528283 -0.0407659523</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.00207720534</internalNodes>
          <leafValues>-0.0800896585 0.235744625</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.0121799456</internalNodes>
          <leafValues>0.0681509972 -0.30602327</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.00137385831</internalNodes>
          <leafValues>0.0866987333 -0.199850023</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0163145307</internalNodes>
          <leafValues>0.12638472 -0.136532456</leafValues></_>
        <_>
          <internalNodes>0 -1 609 0.0399732664</internalNodes>
          <leafValues>-0.0511153527 0.324261963</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.0559779331</internalNodes>
          <leafValues>0.0597944334 -0.284712225</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.12129087</internalNodes>
          <leafValues>0.0552470386 -0.2861211</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0322520211</internalNodes>
          <leafValues>-0.379942894 0.0390281118</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0115450341</internalNodes>
          <leafValues>-0.495807141 0.0291270074</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.00493672816</internalNodes>
          <leafValues>-0.0806651413 0.23053427</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.00397704635</internalNodes>
          <leafValues>-0.0885736793 0.162786528</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.00133063644</internalNodes>
          <leafValues>-0.0820067674 0.175208732</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.00622558687</internalNodes>
          <leafValues>-0.0790526867 0.192172796</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.00631132815</internalNodes>
          <leafValues>0.252454519 -0.0591240823</leafValues></_>
        <_>
          <internalNodes>0 -1 619 0.0169968437</internalNodes>
          <leafValues>0.019283317 -0.776911974</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0288982242</internalNodes>
          <leafValues>-0.506266832 0.0231566224</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.342508495</internalNodes>
          <leafValues>-1 0.0116389422</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.529233634</internalNodes>
          <leafValues>0.18999213 -0.0850130096</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.00298205204</internalNodes>
          <leafValues>-0.121495448 0.129917264</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.135544568</internalNodes>
          <leafValues>0.0323197059 -0.434303075</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.0112545546</internalNodes>
          <leafValues>0.185123429 -0.0784677118</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.009333428</internalNodes>
          <leafValues>0.186687425 -0.0776341558</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.00449393876</internalNodes>
          <leafValues>0.0286866222 -0.448780447</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00130614324</internalNodes>
          <leafValues>0.0703108907 -0.183562681</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.0269326568</internalNodes>
          <leafValues>-0.0618280768 0.225610107</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.0493824482</internalNodes>
          <leafValues>0.026823096 -0.463909566</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.181187272</internalNodes>
          <leafValues>-0.284702003 0.048180677</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.0121204779</internalNodes>
          <leafValues>-0.373708844 0.0333690569</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00418989407</internalNodes>
          <leafValues>-0.083528161 0.153027162</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0322152674</internalNodes>
          <leafValues>-0.37973994 0.0359752662</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.344856918</internalNodes>
          <leafValues>-0.727069199 0.015389909</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.00189878955</internalNodes>
          <leafValues>-0.0867509544 0.162601814</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.02887691</internalNodes>
          <leafValues>0.0233573709 -0.578325093</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.0610083938</internalNodes>
          <leafValues>-0.0227014273 0.597560167</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.524978757</internalNodes>
          <leafValues>0.382692337 -0.0322704501</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.4680655</internalNodes>
          <leafValues>-0.469537079 0.0345706902</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.00232367148</internalNodes>
          <leafValues>0.0286320373 -0.352898002</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.0337725058</internalNodes>
          <leafValues>0.218885079 -0.0521525517</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.0269962028</internalNodes>
          <leafValues>-0.049349755 0.254420817</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.0716794655</internalNodes>
          <leafValues>0.261212975 -0.0454713963</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.038199082</internalNodes>
          <leafValues>-0.77665633 0.0167755336</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0102681164</internalNodes>
          <leafValues>-0.323030978 0.0304642487</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.0508826114</internalNodes>
          <leafValues>0.0428646915 -0.261030972</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.169869795</internalNodes>
          <leafValues>-0.635090649 0.0163463615</leafValues></_>
        <_>
          <internalNodes>0 -1 649 -0.0119197182</internalNodes>
          <leafValues>0.221854329 -0.053726688</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.000460193842</internalNodes>
          <leafValues>-0.246207431 0.0520758964</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.00416766759</internalNodes>
          <leafValues>0.134921998 -0.0826459825</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.0229158774</internalNodes>
          <leafValues>-0.799261749 0.0149693824</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.00250969082</internalNodes>
          <leafValues>0.150634602 -0.0795074776</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.00122492458</internalNodes>
          <leafValues>0.275372237 -0.0428485312</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.0545323044</internalNodes>
          <leafValues>-0.600946009 0.020485403</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.260546088</internalNodes>
          <leafValues>0.0120108407 -0.781645775</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.160374805</internalNodes>
          <leafValues>-0.655442178 0.0146801854</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.00311868056</internalNodes>
          <leafValues>0.111300483 -0.0998486578</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0146836694</internalNodes>
          <leafValues>0.0115169073 -0.878162026</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.195958897</internalNodes>
          <leafValues>0.0148628158 -0.565353215</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.00220226729</internalNodes>
          <leafValues>0.133077472 -0.0844521746</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.116813436</internalNodes>
          <leafValues>0.0419512093 -0.270232052</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.00407717051</internalNodes>
          <leafValues>0.128049001 -0.0959700197</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.0108413724</internalNodes>
          <leafValues>-0.0364540443 0.284594744</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.00916709751</internalNodes>
          <leafValues>0.018294571 -0.600584745</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.0577872321</internalNodes>
          <leafValues>0.242240891 -0.0456039496</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.00551034231</internalNodes>
          <leafValues>0.049807366 -0.216785043</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.130609855</internalNodes>
          <leafValues>-0.0671128184 0.201134056</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.0198523328</internalNodes>
          <leafValues>0.0827097893 -0.169757485</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.0271535888</internalNodes>
          <leafValues>0.0643202513 -0.168346435</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0120887039</internalNodes>
          <leafValues>0.127701804 -0.0848428756</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.00236625155</internalNodes>
          <leafValues>0.0730655342 -0.142807811</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.0806144476</internalNodes>
          <leafValues>-0.286212951 0.0408551283</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.016774198</internalNodes>
          <leafValues>0.292708665 -0.0358019508</leafValues></_>
        <_>
          <internalNodes>0 -1 675 0.019205723</internalNodes>
          <leafValues>0.0116881346 -0.934916377</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.39399576</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 676 -0.520029545</internalNodes>
          <leafValues>0.255447596 -0.396784723</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0255050696</internalNodes>
          <leafValues>0.186527982 -0.221657991</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.00201966125</internalNodes>
          <leafValues>0.130466506 -0.317731529</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00382945477</internalNodes>
          <leafValues>-0.231038913 0.160026267</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0686167479</internalNodes>
          <leafValues>0.235373363 -0.124882855</leafValues></_>
        <_>
          <internalNodes>0 -1 681 0.0670507923</internalNodes>
          <leafValues>0.0857045352 -0.385225475</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.00177148078</internalNodes>
          <leafValues>-0.0989998803 0.23690173</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.230574772</internalNodes>
          <leafValues>0.549350798 -0.0414726026</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.0194068868</internalNodes>
          <leafValues>-0.0787665322 0.279079735</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.045482561</internalNodes>
          <leafValues>-0.696537018 0.0275209248</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.168967783</internalNodes>
          <leafValues>-0.310714096 0.0565785617</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0104464199</internalNodes>
          <leafValues>-0.432497203 0.0438374579</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.0017233839</internalNodes>
          <leafValues>-0.111025259 0.17849423</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.0189614743</internalNodes>
          <leafValues>0.356709778 -0.0480407923</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.0113318674</internalNodes>
          <leafValues>-0.143933967 0.112154633</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.00226542074</internalNodes>
          <leafValues>0.0559060164 -0.308408141</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.0697578788</internalNodes>
          <leafValues>-0.307714164 0.0560340844</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.00251940778</internalNodes>
          <leafValues>-0.111324489 0.145794898</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.00168263377</internalNodes>
          <leafValues>-0.0990848616 0.172209904</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.0479359999</internalNodes>
          <leafValues>0.0485131145 -0.296729654</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.00192116853</internalNodes>
          <leafValues>-0.151644856 0.104224205</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.00174608326</internalNodes>
          <leafValues>0.172254726 -0.0984901488</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.0911392942</internalNodes>
          <leafValues>0.0565209687 -0.274199516</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0578806996</internalNodes>
          <leafValues>0.0998752192 -0.147959754</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.163588852</internalNodes>
          <leafValues>-0.271367788 0.0621632114</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0109725818</internalNodes>
          <leafValues>-0.142335504 0.119466119</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.000615004566</internalNodes>
          <leafValues>-0.0829306766 0.212359473</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0187269356</internalNodes>
          <leafValues>-0.303705484 0.0649645254</leafValues></_>
        <_>
          <internalNodes>0 -1 704 0.11259073</internalNodes>
          <leafValues>0.0179509949 -0.80709213</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.0833402276</internalNodes>
          <leafValues>0.0208886266 -0.574913621</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0472387224</internalNodes>
          <leafValues>-0.400534183 0.0323280022</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.00247732038</internalNodes>
          <leafValues>0.155124918 -0.11942067</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.00376251666</internalNodes>
          <leafValues>0.0393984355 -0.428953737</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.0354343168</internalNodes>
          <leafValues>-0.625165045 0.0211154874</leafValues></_>
        <_>
          <internalNodes>0 -1 710 0.00208425825</internalNodes>
          <leafValues>-0.101642765 0.140092149</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.0131910294</internalNodes>
          <leafValues>0.252270013 -0.0913739577</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.00669236574</internalNodes>
          <leafValues>-0.0527618527 0.239772439</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.00254548434</internalNodes>
          <leafValues>0.0330922902 -0.39918226</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.119438961</internalNodes>
          <leafValues>0.0337342583 -0.378267914</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.00218440313</internalNodes>
          <leafValues>0.228898257 -0.0531624593</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.0116897812</internalNodes>
          <leafValues>0.0251939353 -0.522071719</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.00326922676</internalNodes>
          <leafValues>0.137502402 -0.0856950432</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.000478353584</internalNodes>
          <leafValues>0.187641039 -0.0617806017</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.0197911523</internalNodes>
          <leafValues>-0.551344872 0.0208909921</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.0150010437</internalNodes>
          <leafValues>-0.360512882 0.0290003791</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.015093741</internalNodes>
          <leafValues>-0.957119107 0.0106287273</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.00351557299</internalNodes>
          <leafValues>0.0204120297 -0.459959209</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.00256398739</internalNodes>
          <leafValues>0.106647104 -0.096464999</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.0119157098</internalNodes>
          <leafValues>0.0261015669 -0.416651934</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.09615089</internalNodes>
          <leafValues>-0.0710492134 0.157586113</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.00648161909</internalNodes>
          <leafValues>0.0620613322 -0.229729682</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.0372168496</internalNodes>
          <leafValues>-0.0355084166 0.341067374</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.00773227401</internalNodes>
          <leafValues>0.134877428 -0.0790363327</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.0902673006</internalNodes>
          <leafValues>0.0626357123 -0.202336222</leafValues></_>
        <_>
          <internalNodes>0 -1 730 -0.157511801</internalNodes>
          <leafValues>-0.224793613 0.0473110266</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.0228806436</internalNodes>
          <leafValues>-0.32316041 0.0372224711</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.0482402928</internalNodes>
          <leafValues>-0.428483903 0.0268058088</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00406072009</internalNodes>
          <leafValues>0.133509636 -0.0814015567</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.0446879268</internalNodes>
          <leafValues>-0.306226104 0.0350744091</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00221595168</internalNodes>
          <leafValues>0.309015572 -0.0366555266</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.0199868791</internalNodes>
          <leafValues>-0.928884864 0.0129141137</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.27504617</internalNodes>
          <leafValues>-0.475026995 0.0183525495</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00248186593</internalNodes>
          <leafValues>0.112239845 -0.112087078</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.0374332368</internalNodes>
          <leafValues>0.0270779729 -0.382596225</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.117963299</internalNodes>
          <leafValues>-0.0745274499 0.146068692</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.0485242642</internalNodes>
          <leafValues>0.24263759 -0.0526485555</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.315532684</internalNodes>
          <leafValues>0.0423636883 -0.280343205</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.0188774914</internalNodes>
          <leafValues>0.0318789594 -0.340635896</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0241537727</internalNodes>
          <leafValues>-0.876663089 0.0102528632</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.000305184221</internalNodes>
          <leafValues>-0.104955696 0.0987013355</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.00560190622</internalNodes>
          <leafValues>-0.567670941 0.0180883892</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.0439608544</internalNodes>
          <leafValues>-0.0356898978 0.295614779</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.549799442</internalNodes>
          <leafValues>0.0152072841 -0.679208696</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.082939893</internalNodes>
          <leafValues>-0.514272571 0.0166493058</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.00257736864</internalNodes>
          <leafValues>0.153745398 -0.0660520568</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.0236539096</internalNodes>
          <leafValues>-0.544861138 0.018443482</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.0468653068</internalNodes>
          <leafValues>-0.160190567 0.0621771142</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.281206548</internalNodes>
          <leafValues>-0.610994756 0.0170808211</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.0159038082</internalNodes>
          <leafValues>0.0251699723 -0.373547733</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.030495923</internalNodes>
          <leafValues>0.0335053168 -0.293554962</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.44036365</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 756 -0.160366073</internalNodes>
          <leafValues>0.242125511 -0.41940859</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.000808234676</internalNodes>
          <leafValues>0.119647875 -0.426194906</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.0191667024</internalNodes>
          <leafValues>0.231191278 -0.190798685</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.00294823758</internalNodes>
          <leafValues>-0.243859231 0.131880775</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.00314533454</internalNodes>
          <leafValues>-0.138370425 0.184888124</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.0163337216</internalNodes>
          <leafValues>0.135855258 -0.187497884</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.00122636522</internalNodes>
          <leafValues>-0.115962669 0.208075359</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.00344027532</internalNodes>
          <leafValues>0.128744662 -0.173196018</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.136442661</internalNodes>
          <leafValues>0.180631846 -0.107116267</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.00987654179</internalNodes>
          <leafValues>-0.456974596 0.04160548</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0306819789</internalNodes>
          <leafValues>-0.29328078 0.0673546717</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.0060871141</internalNodes>
          <leafValues>-0.392860442 0.0417904519</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.0157891344</internalNodes>
          <leafValues>0.142387465 -0.111626588</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.0140147489</internalNodes>
          <leafValues>0.0648508295 -0.292819142</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.339510798</internalNodes>
          <leafValues>0.356121033 -0.0624867491</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.0161466822</internalNodes>
          <leafValues>-0.534736037 0.0325343199</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.00913053378</internalNodes>
          <leafValues>0.280299574 -0.06531398</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.187628388</internalNodes>
          <leafValues>0.0385889225 -0.460728377</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0135093704</internalNodes>
          <leafValues>0.028901279 -0.554259896</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.000867282739</internalNodes>
          <leafValues>0.141290665 -0.115067355</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.164867908</internalNodes>
          <leafValues>-0.493469536 0.0277896412</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.17001605</internalNodes>
          <leafValues>-0.533449888 0.0250911359</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.0103574209</internalNodes>
          <leafValues>0.171567097 -0.0786140263</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.00296674576</internalNodes>
          <leafValues>-0.0861960426 0.212840587</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.00326632755</internalNodes>
          <leafValues>0.0717735738 -0.241059065</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.0274814107</internalNodes>
          <leafValues>-0.384886235 0.0318563953</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.00320619042</internalNodes>
          <leafValues>-0.346290529 0.0318243727</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.0349933058</internalNodes>
          <leafValues>0.0141934836 -0.722105086</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.00256838277</internalNodes>
          <leafValues>0.302251339 -0.0401835106</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0423861854</internalNodes>
          <leafValues>-0.621586561 0.0235431455</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.787410915</internalNodes>
          <leafValues>0.682641566 -0.0216705091</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.000679372926</internalNodes>
          <leafValues>0.142218694 -0.0847275779</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.00100319949</internalNodes>
          <leafValues>0.256004512 -0.045617979</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.053318806</internalNodes>
          <leafValues>-0.392656654 0.0346921943</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.0131395198</internalNodes>
          <leafValues>0.0248449575 -0.43555522</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.0013600681</internalNodes>
          <leafValues>0.188079998 -0.0634191632</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.00127464975</internalNodes>
          <leafValues>-0.104746968 0.110748708</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.169371575</internalNodes>
          <leafValues>0.0269273128 -0.498625398</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.0957437009</internalNodes>
          <leafValues>0.0442258045 -0.303557843</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.392351031</internalNodes>
          <leafValues>0.834501147 -0.0170153528</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.0275553055</internalNodes>
          <leafValues>-0.363954514 0.0381810144</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.00777817518</internalNodes>
          <leafValues>0.0276275203 -0.398114413</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.00269872742</internalNodes>
          <leafValues>0.0304302257 -0.342737377</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.0506818816</internalNodes>
          <leafValues>0.25418064 -0.0447444133</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.0129608847</internalNodes>
          <leafValues>-0.328445137 0.0357831903</leafValues></_>
        <_>
          <internalNodes>0 -1 801 0.00133942673</internalNodes>
          <leafValues>-0.11388918 0.0979625657</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.0798058659</internalNodes>
          <leafValues>-0.904538035 0.0131182019</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.00292006182</internalNodes>
          <leafValues>-0.478682041 0.0203042775</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.268298298</internalNodes>
          <leafValues>0.0115448134 -0.848595023</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.133059084</internalNodes>
          <leafValues>0.049250409 -0.229224533</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.00355155813</internalNodes>
          <leafValues>0.0756893605 -0.17941089</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.0722465441</internalNodes>
          <leafValues>-0.0193926971 0.631145656</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.0200271346</internalNodes>
          <leafValues>0.018026391 -0.758524299</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.00195449777</internalNodes>
          <leafValues>0.148257345 -0.076700449</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.00115480251</internalNodes>
          <leafValues>-0.203899294 0.0623251833</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.0201090276</internalNodes>
          <leafValues>0.262289971 -0.0407184325</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.0967998877</internalNodes>
          <leafValues>0.0267375279 -0.457566291</leafValues></_>
        <_>
          <internalNodes>0 -1 813 0.00070731563</internalNodes>
          <leafValues>0.0397233218 -0.262952775</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.0505874492</internalNodes>
          <leafValues>-0.137193903 0.0786457136</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.106166773</internalNodes>
          <leafValues>0.0509374477 -0.279740572</leafValues></_>
        <_>
          <internalNodes>0 -1 816 0.00395061029</internalNodes>
          <leafValues>-0.0793310702 0.151389644</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.00976080447</internalNodes>
          <leafValues>-0.0861692205 0.153872058</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.0300251842</internalNodes>
          <leafValues>0.0573341437 -0.238138393</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.00376017252</internalNodes>
          <leafValues>0.15335229 -0.073790431</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.00896398723</internalNodes>
          <leafValues>0.0330416635 -0.311355561</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.000587506336</internalNodes>
          <leafValues>-0.0699027032 0.145186171</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.00269045727</internalNodes>
          <leafValues>0.126918942 -0.095217675</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.00236801058</internalNodes>
          <leafValues>0.0550354645 -0.182807043</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.233389705</internalNodes>
          <leafValues>0.0184923597 -0.564465344</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.1273821</internalNodes>
          <leafValues>-0.0743198544 0.144671381</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.175855458</internalNodes>
          <leafValues>-0.095181264 0.127635419</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00328621664</internalNodes>
          <leafValues>-0.0740698129 0.159047976</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.0983261466</internalNodes>
          <leafValues>0.118949041 -0.0925598145</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.00186132151</internalNodes>
          <leafValues>-0.448533952 0.0253147092</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0518983826</internalNodes>
          <leafValues>0.0155414259 -0.663245738</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.00061070401</internalNodes>
          <leafValues>-0.0752650201 0.14063409</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.0433524773</internalNodes>
          <leafValues>-0.0467292033 0.222359821</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.00178847637</internalNodes>
          <leafValues>0.0901110396 -0.116657495</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.14452742</internalNodes>
          <leafValues>-0.591251612 0.0175024848</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.376757026</internalNodes>
          <leafValues>-0.462007254 0.0215356145</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.31484473</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 836 -0.631420016</internalNodes>
          <leafValues>0.318362772 -0.305532068</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.151474997</internalNodes>
          <leafValues>0.204375491 -0.306977272</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.00205709366</internalNodes>
          <leafValues>-0.30238533 0.150110856</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.00578665128</internalNodes>
          <leafValues>0.151553169 -0.182211459</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.149267793</internalNodes>
          <leafValues>-0.336301565 0.0649735183</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.0329037718</internalNodes>
          <leafValues>-0.344601989 0.0568636768</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.00519166142</internalNodes>
          <leafValues>-0.144731268 0.138011992</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.0153926238</internalNodes>
          <leafValues>0.142535344 -0.138480738</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.251151979</internalNodes>
          <leafValues>-0.385694772 0.0541675799</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.0822533369</internalNodes>
          <leafValues>0.746959448 -0.0284264535</leafValues></_>
        <_>
          <internalNodes>0 -1 846 0.00374209462</internalNodes>
          <leafValues>0.0388743505 -0.50226748</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.000266082847</internalNodes>
          <leafValues>0.160716534 -0.117771454</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.0118826572</internalNodes>
          <leafValues>-0.490208596 0.032600604</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0289246403</internalNodes>
          <leafValues>0.371985227 -0.0456440523</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0773185939</internalNodes>
          <leafValues>0.0673944056 -0.228478312</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0100512058</internalNodes>
          <leafValues>-0.291324049 0.0532311574</leafValues></_>
        <_>
          <internalNodes>0 -1 852 0.0019558901</internalNodes>
          <leafValues>-0.138210833 0.0961655378</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.0250103697</internalNodes>
          <leafValues>-0.0656447858 0.215068072</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.00389419612</internalNodes>
          <leafValues>0.113500267 -0.136568487</leafValues></_>
        <_>
          <internalNodes>0 -1 855 0.0627354532</internalNodes>
          <leafValues>0.0287733674 -0.504253328</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.0144972028</internalNodes>
          <leafValues>-0.0819614753 0.173517495</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0118764751</internalNodes>
          <leafValues>0.192719251 -0.088285163</leafValues></_>
        <_>
          <internalNodes>0 -1 858 0.0079893861</internalNodes>
          <leafValues>0.0316314846 -0.520330429</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.000677197473</internalNodes>
          <leafValues>-0.104473338 0.160747319</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -0.0922641307</internalNodes>
          <leafValues>-0.569010735 0.029505128</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.0186790526</internalNodes>
          <leafValues>0.244372934 -0.0641508624</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.00467050448</internalNodes>
          <leafValues>-0.0413209498 0.340436995</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.0307022296</internalNodes>
          <leafValues>0.139832914 -0.0913071334</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.00356827583</internalNodes>
          <leafValues>-0.118519649 0.137947574</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.00199750462</internalNodes>
          <leafValues>-0.0761838332 0.192061916</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.00807643961</internalNodes>
          <leafValues>-0.0670883656 0.214756474</leafValues></_>
        <_>
          <internalNodes>0 -1 867 0.0293920711</internalNodes>
          <leafValues>0.0652535409 -0.255464822</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.00944994297</internalNodes>
          <leafValues>-0.513637662 0.0261166487</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.0114128739</internalNodes>
          <leafValues>-0.432153314 0.0301626436</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.00403316133</internalNodes>
          <leafValues>0.095614776 -0.149935961</leafValues></_>
        <_>
          <internalNodes>0 -1 871 0.0238691252</internalNodes>
          <leafValues>-0.0609497726 0.231683388</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.000467354577</internalNodes>
          <leafValues>0.117359743 -0.120104201</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.0116029233</internalNodes>
          <leafValues>-0.371446282 0.0388168283</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.0603673644</internalNodes>
          <leafValues>0.0497199297 -0.255128771</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.380539715</internalNodes>
          <leafValues>0.233077556 -0.0674342737</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.139268488</internalNodes>
          <leafValues>-0.447746843 0.030476056</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.00405633636</internalNodes>
          <leafValues>0.19554545 -0.0645019934</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.00132748031</internalNodes>
          <leafValues>-0.333145738 0.038306728</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.0666118115</internalNodes>
          <leafValues>-0.577263951 0.0212704781</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.234456837</internalNodes>
          <leafValues>-0.863726854 0.0109375082</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.00953469984</internalNodes>
          <leafValues>0.0207730513 -0.493752629</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.032407403</internalNodes>
          <leafValues>-0.0534881577 0.228105277</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.0769940913</internalNodes>
          <leafValues>-0.0371155553 0.329262018</leafValues></_>
        <_>
          <internalNodes>0 -1 884 -0.0231715348</internalNodes>
          <leafValues>0.219661772 -0.0540018342</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.00833732169</internalNodes>
          <leafValues>-0.0937803462 0.130341798</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.123916015</internalNodes>
          <leafValues>0.0184869841 -0.627714396</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.11557667</internalNodes>
          <leafValues>-0.469274759 0.0237499364</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.0779172778</internalNodes>
          <leafValues>-0.489365309 0.0227575861</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.0640292168</internalNodes>
          <leafValues>0.0824887529 -0.144366369</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.0124321273</internalNodes>
          <leafValues>0.0594905578 -0.230115697</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.326482654</internalNodes>
          <leafValues>-0.488161683 0.0276139379</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.061193835</internalNodes>
          <leafValues>-0.484406143 0.0240077805</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.00448123692</internalNodes>
          <leafValues>0.0182568301 -0.594196618</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.00515387254</internalNodes>
          <leafValues>-0.696922898 0.0139408866</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.0116294716</internalNodes>
          <leafValues>-0.219760284 0.0492151529</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0166022778</internalNodes>
          <leafValues>-0.254363149 0.0409799069</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.0453855619</internalNodes>
          <leafValues>0.0302735642 -0.341152608</leafValues></_>
        <_>
          <internalNodes>0 -1 898 0.116794713</internalNodes>
          <leafValues>0.0264079515 -0.399689078</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.00239145616</internalNodes>
          <leafValues>-0.113134153 0.090978615</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.467939854</internalNodes>
          <leafValues>-0.517666459 0.0220218338</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.404896349</internalNodes>
          <leafValues>0.352984726 -0.0311531089</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.0147732841</internalNodes>
          <leafValues>0.0188799836 -0.533677518</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.139415666</internalNodes>
          <leafValues>0.0127301104 -0.667364478</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.0703261718</internalNodes>
          <leafValues>-0.02535142 0.464547873</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.0356915593</internalNodes>
          <leafValues>-0.408632427 0.0262530781</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.0117403343</internalNodes>
          <leafValues>-0.0452067256 0.259609103</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.00563724712</internalNodes>
          <leafValues>-0.642269492 0.0165022537</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.0577284396</internalNodes>
          <leafValues>0.0134804985 -0.654753447</leafValues></_>
        <_>
          <internalNodes>0 -1 909 0.00210298179</internalNodes>
          <leafValues>-0.0804753527 0.143340722</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.00359003479</internalNodes>
          <leafValues>0.152951434 -0.0877789259</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.00909072068</internalNodes>
          <leafValues>0.186401188 -0.0663385764</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.0028209975</internalNodes>
          <leafValues>0.0988621712 -0.103483096</leafValues></_>
        <_>
          <internalNodes>0 -1 913 0.00299098436</internalNodes>
          <leafValues>-0.0755941048 0.139703497</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.000299085281</internalNodes>
          <leafValues>-0.147721633 0.0688863397</leafValues></_>
        <_>
          <internalNodes>0 -1 915 0.0669624954</internalNodes>
          <leafValues>0.0665331706 -0.156949699</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.39276397</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 916 -0.036587283</internalNodes>
          <leafValues>0.155403152 -0.475099176</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.00200041407</internalNodes>
          <leafValues>-0.348885506 0.167970195</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.00384473009</internalNodes>
          <leafValues>0.216634512 -0.195082083</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0200711507</internalNodes>
          <leafValues>0.183107257 -0.216240823</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.0381861106</internalNodes>
          <leafValues>0.200776964 -0.173766032</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.00255229045</internalNodes>
          <leafValues>-0.114713527 0.210562035</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.621646047</internalNodes>
          <leafValues>0.294395179 -0.0780558586</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0122215524</internalNodes>
          <leafValues>0.0898534209 -0.324605107</leafValues></_>
        <_>
          <internalNodes>0 -1 924 0.00409504306</internalNodes>
          <leafValues>-0.197046161 0.124421693</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0182648823</internalNodes>
          <leafValues>0.206551313 -0.129997104</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.000659201352</internalNodes>
          <leafValues>-0.118925154 0.244962305</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.012520507</internalNodes>
          <leafValues>0.0405232944 -0.508001089</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.0095869042</internalNodes>
          <leafValues>-0.104231618 0.168927431</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.0792961568</internalNodes>
          <leafValues>-0.366522849 0.0476717353</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.0475041717</internalNodes>
          <leafValues>0.0774175227 -0.22940284</leafValues></_>
        <_>
          <internalNodes>0 -1 931 -0.351141512</internalNodes>
          <leafValues>0.228676483 -0.0968720242</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.0534098148</internalNodes>
          <leafValues>-0.211075827 0.0818760023</leafValues></_>
        <_>
          <internalNodes>0 -1 933 -0.000108486172</internalNodes>
          <leafValues>0.101951636 -0.175499454</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.00390143646</internalNodes>
          <leafValues>0.205874071 -0.0747185051</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.0680807829</internalNodes>
          <leafValues>-0.551887393 0.030324785</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0716131181</internalNodes>
          <leafValues>0.0337064005 -0.410408735</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.262041032</internalNodes>
          <leafValues>0.349746704 -0.0421117134</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.00958501175</internalNodes>
          <leafValues>-0.148532495 0.103459798</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.0177655071</internalNodes>
          <leafValues>-0.0718126372 0.279767543</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.113676652</internalNodes>
          <leafValues>-0.506900132 0.0284776334</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.0128409555</internalNodes>
          <leafValues>0.0562757812 -0.234155983</leafValues></_>
        <_>
          <internalNodes>0 -1 942 0.00368859852</internalNodes>
          <leafValues>-0.160334691 0.0960257649</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.00105733715</internalNodes>
          <leafValues>-0.082206279 0.167180791</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.00236138981</internalNodes>
          <leafValues>-0.106720529 0.167951062</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0342824571</internalNodes>
          <leafValues>-0.608069956 0.0241934564</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.00985944271</internalNodes>
          <leafValues>0.0613793395 -0.228438541</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.0195767749</internalNodes>
          <leafValues>0.278961092 -0.0520768501</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.0453031436</internalNodes>
          <leafValues>-0.508767068 0.025411807</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.0107467156</internalNodes>
          <leafValues>0.182467356 -0.0755819082</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.01363937</internalNodes>
          <leafValues>-0.0465865135 0.292322874</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.173991948</internalNodes>
          <leafValues>-0.581690133 0.0240875613</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.000553609279</internalNodes>
          <leafValues>0.145990178 -0.0928312838</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.029358644</internalNodes>
          <leafValues>-0.68451798 0.01873805</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.534127474</internalNodes>
          <leafValues>-0.0227824897 0.669110239</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.435190141</internalNodes>
          <leafValues>0.630788028 -0.0179744978</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.0191176962</internalNodes>
          <leafValues>-0.370334834 0.0409945399</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.167902559</internalNodes>
          <leafValues>-0.509775937 0.0224767756</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.00290799513</internalNodes>
          <leafValues>0.191809118 -0.0698173419</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.0221660268</internalNodes>
          <leafValues>-0.847444832 0.0153511073</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.000753445667</internalNodes>
          <leafValues>0.171031579 -0.0750475004</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.00163668487</internalNodes>
          <leafValues>0.225230396 -0.0582521223</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.0532660522</internalNodes>
          <leafValues>-0.277402371 0.0487739556</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.00305400323</internalNodes>
          <leafValues>0.128404483 -0.0892337039</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.0376737975</internalNodes>
          <leafValues>-0.224881858 0.0527933128</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.005531325</internalNodes>
          <leafValues>-0.42130807 0.0286881365</leafValues></_>
        <_>
          <internalNodes>0 -1 966 0.0195468701</internalNodes>
          <leafValues>0.0228454154 -0.496498942</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.000817591907</internalNodes>
          <leafValues>0.0774590075 -0.156216964</leafValues></_>
        <_>
          <internalNodes>0 -1 968 0.0560064986</internalNodes>
          <leafValues>0.0694501922 -0.182138309</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.00149281393</internalNodes>
          <leafValues>-0.071054846 0.162369132</leafValues></_>
        <_>
          <internalNodes>0 -1 970 0.00321075739</internalNodes>
          <leafValues>0.0538868159 -0.242979363</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.0233138725</internalNodes>
          <leafValues>0.0244993381 -0.490126044</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.0114139225</internalNodes>
          <leafValues>-0.0438935459 0.290284783</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.0343006924</internalNodes>
          <leafValues>0.0209320001 -0.575475335</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.105632029</internalNodes>
          <leafValues>0.0165416766 -0.607295632</leafValues></_>
        <_>
          <internalNodes>0 -1 975 0.0271030553</internalNodes>
          <leafValues>0.0795571133 -0.143154442</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.00172026153</internalNodes>
          <leafValues>-0.075474821 0.157271311</leafValues></_>
        <_>
          <internalNodes>0 -1 977 0.00935558695</internalNodes>
          <leafValues>0.0578953251 -0.205153361</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.00975145958</internalNodes>
          <leafValues>0.145733878 -0.0878193974</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.00544857094</internalNodes>
          <leafValues>0.0396269113 -0.312350273</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.00240882253</internalNodes>
          <leafValues>-0.120510213 0.0959650949</leafValues></_>
        <_>
          <internalNodes>0 -1 981 0.141660839</internalNodes>
          <leafValues>-0.0168128945 0.763468981</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.200595975</internalNodes>
          <leafValues>-0.551431 0.0234754104</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.000764986966</internalNodes>
          <leafValues>0.128259227 -0.0821267441</leafValues></_>
        <_>
          <internalNodes>0 -1 984 0.000537999906</internalNodes>
          <leafValues>-0.0449761599 0.249806941</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.00796300173</internalNodes>
          <leafValues>0.0695084482 -0.195915997</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.00837686751</internalNodes>
          <leafValues>-0.0594919696 0.191451505</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.026017705</internalNodes>
          <leafValues>0.0517261028 -0.238358706</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.0111539895</internalNodes>
          <leafValues>-0.221412122 0.0542387888</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.219943911</internalNodes>
          <leafValues>-0.688276827 0.016143987</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.00899137836</internalNodes>
          <leafValues>-0.255604744 0.0409091003</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.00770017179</internalNodes>
          <leafValues>0.406231791 -0.0297999308</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.0297628175</internalNodes>
          <leafValues>0.176919788 -0.0708571449</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.000334777113</internalNodes>
          <leafValues>-0.0870449096 0.151165664</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.0411751792</internalNodes>
          <leafValues>0.0978381485 -0.125481904</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.00544528756</internalNodes>
          <leafValues>0.0520585589 -0.224245906</leafValues></_>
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
    <_><rects><_>2 8 12 4 -1.0</_><_>2 8 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 10 -1.0</_><_>3 5 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 4 -1.0</_><_>0 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 8 -1.0</_><_>9 8 1 4 2.0</_><_>10 12 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 11 2 -1.0</_><_>3 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 4 -1.0</_><_>12 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 2 4 -1.0</_><_>8 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 6 -1.0</_><_>1 3 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 2 -1.0</_><_>3 7 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 4 -1.0</_><_>0 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 4 3 -1.0</_><_>8 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 4 6 -1.0</_><_>4 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 9 -1.0</_><_>1 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 2 4 -1.0</_><_>6 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 5 2 -1.0</_><_>10 4 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 13 -1.0</_><_>1 0 2 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 2 -1.0</_><_>6 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 3 1 -1.0</_><_>14 11 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 2 -1.0</_><_>1 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 1 2 2.0</_><_>5 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>0 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 5 12 -1.0</_><_>1 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 8 -1.0</_><_>2 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 6 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 6 2 -1.0</_><_>4 14 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 6 -1.0</_><_>8 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 3 -1.0</_><_>7 6 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 5 3 -1.0</_><_>2 8 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 4 -1.0</_><_>2 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 6 1 -1.0</_><_>9 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 2 -1.0</_><_>1 0 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 6 6 -1.0</_><_>0 10 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 1 -1.0</_><_>0 1 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 4 -1.0</_><_>12 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 6 1 -1.0</_><_>1 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 4 -1.0</_><_>1 3 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 7 6 -1.0</_><_>4 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 8 -1.0</_><_>8 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 3 -1.0</_><_>7 5 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 4 -1.0</_><_>2 7 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 5 -1.0</_><_>1 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 1 -1.0</_><_>14 0 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 2 -1.0</_><_>4 5 6 1 2.0</_><_>10 6 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>2 7 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 7 -1.0</_><_>12 4 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 16 16 -1.0</_><_>0 0 16 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 15 -1.0</_><_>6 6 4 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 10 -1.0</_><_>0 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 13 6 -1.0</_><_>1 6 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 5 15 -1.0</_><_>11 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>7 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 8 4 -1.0</_><_>0 12 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 6 3 -1.0</_><_>1 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 3 8 -1.0</_><_>4 4 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 1 12 -1.0</_><_>2 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 6 -1.0</_><_>10 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 7 -1.0</_><_>12 1 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 2 -1.0</_><_>9 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 9 4 -1.0</_><_>3 7 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 4 -1.0</_><_>1 5 1 2 2.0</_><_>2 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 4 -1.0</_><_>1 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 4 -1.0</_><_>1 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 8 4 -1.0</_><_>2 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 6 3 -1.0</_><_>10 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 5 2.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>7 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 6 1 -1.0</_><_>5 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 8 7 -1.0</_><_>4 2 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 3 -1.0</_><_>0 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 7 6 -1.0</_><_>4 9 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 13 3 -1.0</_><_>2 2 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 9 -1.0</_><_>2 5 14 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>0 8 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 8 -1.0</_><_>0 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 1 15 -1.0</_><_>11 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 6 1 -1.0</_><_>8 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 5 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 8 2 -1.0</_><_>2 13 4 1 2.0</_><_>6 14 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 11 -1.0</_><_>2 4 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 8 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 11 9 -1.0</_><_>0 4 11 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 8 2 -1.0</_><_>2 4 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 12 12 -1.0</_><_>7 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 3 -1.0</_><_>8 8 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 4 5 -1.0</_><_>12 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 2 3 -1.0</_><_>6 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 6 -1.0</_><_>0 6 7 3 2.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 3 -1.0</_><_>0 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 10 -1.0</_><_>12 5 2 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 3 -1.0</_><_>1 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 12 -1.0</_><_>0 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 10 -1.0</_><_>3 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 4 -1.0</_><_>0 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 2 1 2.0</_><_>5 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 12 12 -1.0</_><_>7 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 6 -1.0</_><_>3 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 12 6 -1.0</_><_>2 5 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 3 9 -1.0</_><_>13 6 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 8 6 -1.0</_><_>2 9 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 1 -1.0</_><_>0 4 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 5 12 -1.0</_><_>0 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 6 -1.0</_><_>11 4 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 4 2 -1.0</_><_>0 10 2 1 2.0</_><_>2 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 13 -1.0</_><_>12 3 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 7 -1.0</_><_>14 2 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 3 6 -1.0</_><_>13 7 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 6 9 -1.0</_><_>9 8 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 5 -1.0</_><_>11 3 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 1 4 -1.0</_><_>11 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>1 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 3 -1.0</_><_>2 9 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 2 -1.0</_><_>9 1 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 5 2 2 -1.0</_><_>8 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 12 2 -1.0</_><_>0 13 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 11 16 -1.0</_><_>5 0 11 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 6 -1.0</_><_>15 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 5 12 -1.0</_><_>0 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 7 2 -1.0</_><_>1 1 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 3 9 -1.0</_><_>14 7 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 3 -1.0</_><_>9 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 5 3 -1.0</_><_>8 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 9 8 -1.0</_><_>2 6 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 9 9 -1.0</_><_>6 7 3 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 12 -1.0</_><_>1 5 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 12 -1.0</_><_>1 1 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 8 -1.0</_><_>12 1 2 4 2.0</_><_>14 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 4 -1.0</_><_>9 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 2 3 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 3 3 -1.0</_><_>10 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 6 -1.0</_><_>4 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 3 -1.0</_><_>7 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 6 5 -1.0</_><_>9 5 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 2 -1.0</_><_>7 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 3 -1.0</_><_>13 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 1 -1.0</_><_>2 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 5 14 -1.0</_><_>5 2 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 11 -1.0</_><_>2 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 1 -1.0</_><_>4 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 13 9 1 -1.0</_><_>9 13 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 6 -1.0</_><_>6 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 6 -1.0</_><_>0 8 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 2 -1.0</_><_>11 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 7 -1.0</_><_>1 6 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 3 2 -1.0</_><_>8 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 6 12 -1.0</_><_>4 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 9 1 -1.0</_><_>6 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 2 -1.0</_><_>1 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 4 10 -1.0</_><_>6 4 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 3 1 -1.0</_><_>9 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 10 8 -1.0</_><_>5 5 5 4 2.0</_><_>10 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 4 -1.0</_><_>11 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 5 3 -1.0</_><_>0 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 2 3 -1.0</_><_>11 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 6 -1.0</_><_>0 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 10 2 -1.0</_><_>0 14 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 2 -1.0</_><_>0 2 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 8 -1.0</_><_>5 5 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 9 -1.0</_><_>2 5 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 3 -1.0</_><_>3 7 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 1 3 -1.0</_><_>3 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 3 -1.0</_><_>4 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 11 2 1 -1.0</_><_>13 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 6 -1.0</_><_>10 6 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 9 6 -1.0</_><_>8 0 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 4 -1.0</_><_>13 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 11 -1.0</_><_>11 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 3 3 -1.0</_><_>0 11 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 5 16 -1.0</_><_>3 0 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 10 6 -1.0</_><_>1 10 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 1 4 -1.0</_><_>6 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 9 12 -1.0</_><_>6 6 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 1 15 -1.0</_><_>12 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 16 -1.0</_><_>14 0 1 16 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 3 -1.0</_><_>9 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 6 -1.0</_><_>1 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>5 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 10 6 -1.0</_><_>4 10 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 12 -1.0</_><_>2 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 6 -1.0</_><_>3 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 14 -1.0</_><_>4 1 4 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 3 -1.0</_><_>11 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 5 -1.0</_><_>13 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 6 -1.0</_><_>4 2 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 9 11 -1.0</_><_>9 5 3 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 3 12 -1.0</_><_>4 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 3 5 12 -1.0</_><_>11 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 2 -1.0</_><_>3 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 10 -1.0</_><_>3 6 5 5 2.0</_><_>8 11 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 2 4 -1.0</_><_>5 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 8 4 -1.0</_><_>2 5 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 13 3 -1.0</_><_>1 2 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 13 9 -1.0</_><_>3 5 13 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 2 8 -1.0</_><_>8 8 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 11 -1.0</_><_>8 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 2 -1.0</_><_>11 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 2 -1.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 2 6 -1.0</_><_>7 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 1 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 3 -1.0</_><_>11 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 2 5 -1.0</_><_>1 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 4 10 -1.0</_><_>0 3 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 5 8 -1.0</_><_>11 5 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 9 -1.0</_><_>15 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 3 -1.0</_><_>3 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 6 3 -1.0</_><_>10 9 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 10 6 -1.0</_><_>2 8 5 3 2.0</_><_>7 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 1 -1.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 4 -1.0</_><_>4 7 3 2 2.0</_><_>7 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 3 2 -1.0</_><_>2 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 5 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 3 15 -1.0</_><_>4 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 6 1 -1.0</_><_>4 6 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 2 -1.0</_><_>4 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 1 3 -1.0</_><_>5 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 5 -1.0</_><_>8 4 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 3 12 -1.0</_><_>8 3 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 5 6 -1.0</_><_>7 12 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 8 8 -1.0</_><_>0 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 10 -1.0</_><_>0 4 16 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 7 3 -1.0</_><_>6 11 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 4 -1.0</_><_>11 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 4 3 -1.0</_><_>0 13 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 4 -1.0</_><_>5 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 10 2 -1.0</_><_>6 3 5 1 2.0</_><_>11 4 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 14 2 2 -1.0</_><_>11 14 1 1 2.0</_><_>12 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 10 -1.0</_><_>1 1 1 5 2.0</_><_>2 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 6 -1.0</_><_>10 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 7 3 -1.0</_><_>6 8 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 5 -1.0</_><_>7 1 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 1 8 -1.0</_><_>8 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 3 2 8 -1.0</_><_>14 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 8 -1.0</_><_>0 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>7 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 3 -1.0</_><_>5 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 4 -1.0</_><_>3 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 12 -1.0</_><_>14 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 15 -1.0</_><_>12 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 9 -1.0</_><_>0 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 12 -1.0</_><_>0 6 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 8 2 -1.0</_><_>0 6 4 1 2.0</_><_>4 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 3 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 6 6 -1.0</_><_>6 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 9 -1.0</_><_>7 8 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 8 -1.0</_><_>3 5 4 4 2.0</_><_>7 9 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 12 -1.0</_><_>10 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 6 -1.0</_><_>0 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 7 -1.0</_><_>12 5 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 6 2 -1.0</_><_>11 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 4 -1.0</_><_>3 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 10 -1.0</_><_>12 3 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 1 12 -1.0</_><_>4 4 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 7 -1.0</_><_>1 4 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 6 6 -1.0</_><_>5 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 9 -1.0</_><_>10 0 3 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 14 -1.0</_><_>2 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 14 -1.0</_><_>2 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 1 1 2.0</_><_>5 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 13 3 -1.0</_><_>3 14 13 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 6 3 -1.0</_><_>9 9 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 9 6 -1.0</_><_>9 10 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 9 4 -1.0</_><_>4 11 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 6 -1.0</_><_>2 7 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 8 1 3 -1.0</_><_>13 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 12 4 3 -1.0</_><_>12 12 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 10 8 -1.0</_><_>2 2 5 4 2.0</_><_>7 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 15 -1.0</_><_>5 0 1 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 2 -1.0</_><_>5 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 10 -1.0</_><_>7 0 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 15 3 -1.0</_><_>1 1 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 6 -1.0</_><_>5 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 5 -1.0</_><_>5 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 6 7 -1.0</_><_>7 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 3 -1.0</_><_>12 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 13 -1.0</_><_>0 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 9 6 -1.0</_><_>10 10 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 14 13 -1.0</_><_>2 3 7 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 3 11 -1.0</_><_>11 5 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 1 3 -1.0</_><_>4 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 10 -1.0</_><_>10 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 6 -1.0</_><_>0 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 13 12 -1.0</_><_>2 4 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 1 3 -1.0</_><_>7 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 8 -1.0</_><_>1 2 1 4 2.0</_><_>2 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 4 2 -1.0</_><_>6 5 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 13 6 -1.0</_><_>2 7 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 2 4 -1.0</_><_>6 2 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 3 1 -1.0</_><_>11 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 3 -1.0</_><_>2 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 3 -1.0</_><_>3 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 10 1 4 -1.0</_><_>15 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 11 -1.0</_><_>12 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 2 3 -1.0</_><_>0 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 1 3 -1.0</_><_>10 2 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 16 6 -1.0</_><_>0 5 8 3 2.0</_><_>8 8 8 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 6 3 -1.0</_><_>9 2 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 12 -1.0</_><_>7 6 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 10 -1.0</_><_>1 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 2 -1.0</_><_>6 8 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 1 15 -1.0</_><_>1 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 9 3 -1.0</_><_>6 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 10 -1.0</_><_>4 4 6 5 2.0</_><_>10 9 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 11 -1.0</_><_>12 5 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 7 4 -1.0</_><_>4 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 15 -1.0</_><_>0 6 6 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 6 -1.0</_><_>3 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 13 6 -1.0</_><_>0 8 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 1 12 -1.0</_><_>13 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 4 -1.0</_><_>3 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 3 -1.0</_><_>8 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 4 -1.0</_><_>3 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 6 -1.0</_><_>9 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 6 -1.0</_><_>3 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 10 -1.0</_><_>3 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 4 -1.0</_><_>15 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 6 5 -1.0</_><_>6 1 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 3 3 -1.0</_><_>4 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 6 4 -1.0</_><_>10 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 4 -1.0</_><_>10 6 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 5 -1.0</_><_>0 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 16 2 -1.0</_><_>0 13 16 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 6 -1.0</_><_>6 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 4 -1.0</_><_>12 4 2 2 2.0</_><_>14 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 14 8 -1.0</_><_>0 4 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 3 -1.0</_><_>10 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 4 2 -1.0</_><_>10 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 3 14 -1.0</_><_>7 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 4 -1.0</_><_>12 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 1 2 -1.0</_><_>5 0 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 2 12 -1.0</_><_>0 0 1 6 2.0</_><_>1 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 3 3 -1.0</_><_>5 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 11 -1.0</_><_>3 4 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 15 2 1 -1.0</_><_>14 15 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 1 1 9 -1.0</_><_>15 4 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 9 -1.0</_><_>12 4 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 8 -1.0</_><_>12 3 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 5 -1.0</_><_>9 4 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 12 6 -1.0</_><_>0 7 6 3 2.0</_><_>6 10 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>2 8 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>8 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 5 12 -1.0</_><_>0 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 10 2 3 -1.0</_><_>12 11 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 9 -1.0</_><_>3 4 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 6 -1.0</_><_>7 9 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 1 3 -1.0</_><_>9 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 5 15 -1.0</_><_>10 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 9 -1.0</_><_>12 3 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 3 -1.0</_><_>1 2 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 1 -1.0</_><_>7 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 8 14 -1.0</_><_>4 1 8 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 4 8 -1.0</_><_>7 5 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 7 6 -1.0</_><_>4 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 1 8 -1.0</_><_>9 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 6 -1.0</_><_>0 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 3 9 -1.0</_><_>0 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 12 7 -1.0</_><_>2 9 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 13 6 -1.0</_><_>0 10 13 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 5 3 -1.0</_><_>3 12 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 5 6 -1.0</_><_>1 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 1 3 -1.0</_><_>1 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 3 4 -1.0</_><_>5 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 7 -1.0</_><_>1 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 2 -1.0</_><_>0 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 12 -1.0</_><_>0 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 10 6 -1.0</_><_>3 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 3 5 -1.0</_><_>7 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 2 -1.0</_><_>6 2 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 10 12 -1.0</_><_>0 6 10 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 10 -1.0</_><_>14 1 1 5 2.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 8 -1.0</_><_>14 0 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 3 -1.0</_><_>3 7 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 2 -1.0</_><_>9 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 10 6 -1.0</_><_>5 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 7 3 -1.0</_><_>8 7 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 4 4 -1.0</_><_>9 4 2 2 2.0</_><_>11 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 6 -1.0</_><_>0 2 1 3 2.0</_><_>1 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 12 12 -1.0</_><_>6 7 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 7 -1.0</_><_>12 4 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 9 -1.0</_><_>2 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 1 4 -1.0</_><_>8 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 9 -1.0</_><_>14 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 8 7 -1.0</_><_>3 4 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 14 -1.0</_><_>12 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 10 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>1 6 6 3 2.0</_><_>7 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 2 4 -1.0</_><_>7 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 4 -1.0</_><_>9 9 1 2 2.0</_><_>10 11 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 8 10 -1.0</_><_>6 0 4 5 2.0</_><_>10 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 1 -1.0</_><_>10 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 3 -1.0</_><_>0 2 15 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 4 -1.0</_><_>2 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 15 4 -1.0</_><_>6 8 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 5 3 -1.0</_><_>6 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 6 -1.0</_><_>5 9 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 4 3 -1.0</_><_>5 5 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 4 2.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 4 -1.0</_><_>3 5 1 2 2.0</_><_>4 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 6 -1.0</_><_>15 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 3 11 -1.0</_><_>11 2 1 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 4 -1.0</_><_>7 7 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 3 -1.0</_><_>9 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 2 1 -1.0</_><_>5 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 10 -1.0</_><_>2 1 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 3 3 -1.0</_><_>5 4 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 2 -1.0</_><_>14 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 11 12 4 -1.0</_><_>4 11 6 2 2.0</_><_>10 13 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 16 4 -1.0</_><_>0 9 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 7 -1.0</_><_>10 6 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 3 -1.0</_><_>12 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 10 -1.0</_><_>10 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 9 6 -1.0</_><_>10 6 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 11 -1.0</_><_>2 2 7 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 1 -1.0</_><_>6 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 3 4 -1.0</_><_>2 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 13 1 2 -1.0</_><_>7 13 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 2 3 -1.0</_><_>9 1 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 9 6 -1.0</_><_>4 8 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 2 -1.0</_><_>5 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 8 -1.0</_><_>0 6 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 4 12 -1.0</_><_>0 6 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 2 2 -1.0</_><_>8 1 1 1 2.0</_><_>9 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 1 14 -1.0</_><_>5 1 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 5 -1.0</_><_>2 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 9 -1.0</_><_>2 1 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 6 -1.0</_><_>5 10 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 8 3 -1.0</_><_>1 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 6 2 -1.0</_><_>1 12 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 16 2 -1.0</_><_>0 10 16 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 6 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 16 3 -1.0</_><_>0 12 16 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 10 -1.0</_><_>1 4 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 6 -1.0</_><_>0 8 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 14 8 -1.0</_><_>1 8 14 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 1 6 -1.0</_><_>8 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 12 -1.0</_><_>1 1 1 6 2.0</_><_>2 7 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 5 -1.0</_><_>0 1 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 11 2 2 -1.0</_><_>12 11 1 1 2.0</_><_>13 12 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 9 -1.0</_><_>12 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 6 -1.0</_><_>14 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 4 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 13 12 -1.0</_><_>1 6 13 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 3 -1.0</_><_>12 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 15 3 -1.0</_><_>5 7 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 1 -1.0</_><_>2 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 15 -1.0</_><_>14 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 6 -1.0</_><_>15 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 2 -1.0</_><_>3 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 5 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 8 6 -1.0</_><_>5 7 4 3 2.0</_><_>9 10 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 12 -1.0</_><_>12 4 2 6 2.0</_><_>14 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 3 -1.0</_><_>8 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 7 -1.0</_><_>0 1 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 10 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 9 3 -1.0</_><_>10 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 4 -1.0</_><_>0 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 3 -1.0</_><_>4 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 3 -1.0</_><_>13 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 16 4 -1.0</_><_>0 12 16 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 6 1 -1.0</_><_>5 5 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 3 2 6 -1.0</_><_>7 3 1 3 2.0</_><_>8 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 4 -1.0</_><_>0 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 12 -1.0</_><_>0 8 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 6 12 -1.0</_><_>7 7 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 6 -1.0</_><_>0 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 8 6 -1.0</_><_>5 11 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 3 -1.0</_><_>3 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 3 -1.0</_><_>2 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 3 -1.0</_><_>13 2 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 8 3 -1.0</_><_>1 8 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 4 10 -1.0</_><_>6 3 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 9 -1.0</_><_>4 4 4 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 6 -1.0</_><_>0 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 2 -1.0</_><_>6 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 8 -1.0</_><_>1 1 3 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 12 -1.0</_><_>10 7 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 1 2 -1.0</_><_>10 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 12 2 -1.0</_><_>1 11 6 1 2.0</_><_>7 12 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 6 -1.0</_><_>8 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 10 -1.0</_><_>2 6 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 6 15 -1.0</_><_>3 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 9 1 2 -1.0</_><_>15 9 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 9 6 -1.0</_><_>3 0 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 9 3 -1.0</_><_>3 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 1 12 -1.0</_><_>7 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 6 1 -1.0</_><_>6 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 12 2 -1.0</_><_>3 13 12 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 2 2.0</_><_>7 9 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 7 10 -1.0</_><_>5 2 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 9 6 -1.0</_><_>7 2 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 2 1 -1.0</_><_>10 3 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 8 4 -1.0</_><_>6 0 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 14 2 -1.0</_><_>0 0 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 1 3 -1.0</_><_>13 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 1 -1.0</_><_>5 10 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 6 9 -1.0</_><_>4 7 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 8 10 -1.0</_><_>4 4 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>0 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 13 -1.0</_><_>2 1 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 2 -1.0</_><_>7 7 1 1 2.0</_><_>8 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 6 -1.0</_><_>1 8 12 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 2 -1.0</_><_>5 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 10 6 -1.0</_><_>1 9 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 1 3 -1.0</_><_>7 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 6 -1.0</_><_>8 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 3 -1.0</_><_>0 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 9 -1.0</_><_>2 10 14 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 5 4 -1.0</_><_>6 8 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 10 -1.0</_><_>2 6 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 15 -1.0</_><_>1 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 8 -1.0</_><_>0 1 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 3 -1.0</_><_>2 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 15 -1.0</_><_>13 1 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 9 9 -1.0</_><_>9 4 3 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 6 2 -1.0</_><_>9 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 8 -1.0</_><_>12 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 14 12 -1.0</_><_>0 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 1 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 8 -1.0</_><_>14 5 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 4 -1.0</_><_>1 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 6 -1.0</_><_>5 9 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 4 -1.0</_><_>3 4 1 2 2.0</_><_>4 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 12 3 -1.0</_><_>5 6 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 9 -1.0</_><_>12 9 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 12 -1.0</_><_>15 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 12 10 -1.0</_><_>4 5 6 5 2.0</_><_>10 10 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 4 -1.0</_><_>15 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 1 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 2 -1.0</_><_>11 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 5 2 -1.0</_><_>7 6 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 7 -1.0</_><_>3 6 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 6 -1.0</_><_>2 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 2 -1.0</_><_>3 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 4 12 -1.0</_><_>1 0 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 5 -1.0</_><_>0 3 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 3 4 -1.0</_><_>0 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 9 -1.0</_><_>3 3 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 12 -1.0</_><_>12 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 4 -1.0</_><_>1 8 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 5 6 -1.0</_><_>9 11 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 6 1 -1.0</_><_>10 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 10 -1.0</_><_>15 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 3 12 -1.0</_><_>4 4 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 7 6 -1.0</_><_>0 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 7 2 -1.0</_><_>4 10 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 1 4 -1.0</_><_>5 10 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 12 3 4 -1.0</_><_>5 12 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 9 3 -1.0</_><_>0 11 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 6 4 -1.0</_><_>6 12 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 2 1 2 -1.0</_><_>4 2 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 6 -1.0</_><_>0 6 7 3 2.0</_><_>7 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 1 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 3 3 -1.0</_><_>9 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 2 1 -1.0</_><_>3 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 3 14 -1.0</_><_>14 2 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 3 3 -1.0</_><_>8 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 11 2 2 -1.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 8 -1.0</_><_>13 2 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 12 3 -1.0</_><_>4 1 12 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 14 6 -1.0</_><_>2 7 14 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 4 -1.0</_><_>7 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 3 -1.0</_><_>8 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 2 3 -1.0</_><_>5 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 6 -1.0</_><_>5 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 7 -1.0</_><_>8 4 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 3 -1.0</_><_>2 6 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 15 -1.0</_><_>0 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 9 -1.0</_><_>12 5 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 8 -1.0</_><_>12 3 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 2 -1.0</_><_>4 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 10 -1.0</_><_>2 4 1 5 2.0</_><_>3 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 15 3 -1.0</_><_>5 8 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 3 -1.0</_><_>9 9 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 12 4 -1.0</_><_>4 8 6 2 2.0</_><_>10 10 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 8 8 -1.0</_><_>4 6 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>12 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 10 12 -1.0</_><_>5 2 10 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 11 2 -1.0</_><_>5 3 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 3 1 3 -1.0</_><_>13 4 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 2 -1.0</_><_>15 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 9 3 -1.0</_><_>7 3 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 12 10 -1.0</_><_>1 1 12 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 5 4 -1.0</_><_>0 6 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 1 3 -1.0</_><_>1 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 2 4 -1.0</_><_>9 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 12 -1.0</_><_>3 3 5 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 3 15 -1.0</_><_>12 5 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 11 3 3 -1.0</_><_>11 12 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 10 6 3 -1.0</_><_>7 11 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 2 15 -1.0</_><_>7 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 3 -1.0</_><_>6 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 10 -1.0</_><_>1 6 1 5 2.0</_><_>2 11 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 2 -1.0</_><_>5 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>1 6 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 1 3 -1.0</_><_>2 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 9 -1.0</_><_>13 0 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 12 8 -1.0</_><_>6 8 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 6 -1.0</_><_>10 4 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 11 2 -1.0</_><_>3 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 3 -1.0</_><_>6 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 6 -1.0</_><_>5 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 16 6 -1.0</_><_>0 6 16 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 4 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 2 -1.0</_><_>12 6 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 12 8 -1.0</_><_>0 6 6 4 2.0</_><_>6 10 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 6 -1.0</_><_>0 3 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 4 -1.0</_><_>1 0 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 4 -1.0</_><_>4 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 0 2 15 -1.0</_><_>11 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 3 -1.0</_><_>12 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 1 6 -1.0</_><_>14 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 4 -1.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 2 4 -1.0</_><_>13 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>5 7 3 1 2.0</_><_>8 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 2 2 -1.0</_><_>5 10 1 1 2.0</_><_>6 11 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 2 4 -1.0</_><_>4 9 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 8 15 -1.0</_><_>4 6 8 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 3 -1.0</_><_>3 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 2 -1.0</_><_>2 5 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 10 -1.0</_><_>0 3 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 7 -1.0</_><_>7 0 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 2 -1.0</_><_>11 5 1 1 2.0</_><_>12 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 1 9 -1.0</_><_>1 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 4 -1.0</_><_>1 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 8 6 -1.0</_><_>4 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 8 6 -1.0</_><_>3 7 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 6 7 -1.0</_><_>4 8 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 4 -1.0</_><_>0 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 3 -1.0</_><_>12 5 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 3 14 -1.0</_><_>11 0 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 3 7 -1.0</_><_>10 6 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 6 8 -1.0</_><_>12 6 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 3 -1.0</_><_>0 3 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 12 10 -1.0</_><_>3 2 6 5 2.0</_><_>9 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 13 6 -1.0</_><_>0 10 13 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 1 4 -1.0</_><_>9 8 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 10 4 -1.0</_><_>1 10 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 3 -1.0</_><_>14 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 3 4 -1.0</_><_>6 0 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 7 -1.0</_><_>0 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 3 -1.0</_><_>6 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 9 6 -1.0</_><_>4 2 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 3 -1.0</_><_>15 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 6 13 -1.0</_><_>6 2 3 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 4 -1.0</_><_>0 8 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 3 2 -1.0</_><_>11 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 6 -1.0</_><_>13 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 12 -1.0</_><_>14 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 3 2 -1.0</_><_>5 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 4 2 -1.0</_><_>5 6 2 1 2.0</_><_>7 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 4 4 -1.0</_><_>6 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 12 4 4 -1.0</_><_>7 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 12 5 3 -1.0</_><_>10 13 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 7 10 -1.0</_><_>0 4 7 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 8 -1.0</_><_>4 6 9 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 14 9 -1.0</_><_>1 10 14 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 5 3 -1.0</_><_>8 12 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 9 9 -1.0</_><_>6 3 9 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 0 1 3 -1.0</_><_>15 1 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 6 8 -1.0</_><_>7 6 3 4 2.0</_><_>10 10 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 2 -1.0</_><_>10 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 2 4 -1.0</_><_>8 4 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 7 -1.0</_><_>7 7 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 6 -1.0</_><_>11 6 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 16 12 -1.0</_><_>0 6 16 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 4 -1.0</_><_>4 8 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 5 -1.0</_><_>10 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 6 3 -1.0</_><_>12 10 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 6 2 -1.0</_><_>6 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 4 -1.0</_><_>5 5 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 3 -1.0</_><_>6 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 10 4 2 -1.0</_><_>12 10 2 1 2.0</_><_>14 11 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 4 -1.0</_><_>0 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 9 1 -1.0</_><_>10 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 10 11 -1.0</_><_>3 4 5 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 2 9 -1.0</_><_>7 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 10 6 4 -1.0</_><_>1 10 3 2 2.0</_><_>4 12 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 7 -1.0</_><_>14 2 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 4 -1.0</_><_>3 8 5 2 2.0</_><_>8 10 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>5 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 3 4 -1.0</_><_>5 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 2 4 -1.0</_><_>6 4 1 2 2.0</_><_>7 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 4 1 -1.0</_><_>9 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 6 7 -1.0</_><_>8 0 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 9 3 6 -1.0</_><_>7 9 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 14 3 -1.0</_><_>0 8 14 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 1 2 -1.0</_><_>3 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 13 2 -1.0</_><_>2 8 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 9 -1.0</_><_>0 5 12 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 4 -1.0</_><_>0 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 4 -1.0</_><_>0 7 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 9 -1.0</_><_>13 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 6 2 -1.0</_><_>8 0 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 3 10 -1.0</_><_>14 5 1 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 6 -1.0</_><_>6 9 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 6 9 -1.0</_><_>6 6 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 14 6 -1.0</_><_>2 6 7 3 2.0</_><_>9 9 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 3 -1.0</_><_>10 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 2 2 -1.0</_><_>3 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 4 11 -1.0</_><_>10 5 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 9 -1.0</_><_>11 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 3 -1.0</_><_>2 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 3 12 -1.0</_><_>3 8 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 8 7 3 -1.0</_><_>9 9 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 6 -1.0</_><_>14 8 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 7 6 -1.0</_><_>1 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 10 3 -1.0</_><_>4 7 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 15 -1.0</_><_>0 6 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 8 -1.0</_><_>0 0 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 12 -1.0</_><_>10 5 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 3 4 -1.0</_><_>9 9 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 2 2 -1.0</_><_>3 12 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 2 -1.0</_><_>13 2 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 3 4 -1.0</_><_>7 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 8 -1.0</_><_>0 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 4 6 -1.0</_><_>0 7 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 3 -1.0</_><_>6 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 6 9 -1.0</_><_>5 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 4 15 -1.0</_><_>5 5 4 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 10 2 -1.0</_><_>5 12 5 1 2.0</_><_>10 13 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 10 7 -1.0</_><_>4 4 5 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 9 3 -1.0</_><_>5 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 3 -1.0</_><_>3 9 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 12 10 4 -1.0</_><_>6 12 5 2 2.0</_><_>11 14 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 3 2 -1.0</_><_>4 1 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 6 11 -1.0</_><_>8 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 3 -1.0</_><_>5 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 1 3 -1.0</_><_>5 8 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 6 4 -1.0</_><_>5 2 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 8 5 -1.0</_><_>0 1 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 12 3 -1.0</_><_>2 1 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 2 -1.0</_><_>0 3 1 1 2.0</_><_>1 4 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 6 -1.0</_><_>3 10 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 3 -1.0</_><_>6 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 1 1 4 2.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 3 9 -1.0</_><_>0 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 3 -1.0</_><_>1 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 15 6 -1.0</_><_>6 6 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 8 -1.0</_><_>12 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 13 -1.0</_><_>0 2 1 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 4 3 -1.0</_><_>6 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 2 -1.0</_><_>10 8 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 6 -1.0</_><_>15 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 3 -1.0</_><_>2 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 6 -1.0</_><_>2 10 14 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 6 -1.0</_><_>4 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 5 12 -1.0</_><_>6 7 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 6 -1.0</_><_>2 9 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 6 -1.0</_><_>2 5 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 5 4 -1.0</_><_>8 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>8 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 7 6 -1.0</_><_>5 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 2 -1.0</_><_>6 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 9 6 -1.0</_><_>6 7 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 6 -1.0</_><_>2 6 6 3 2.0</_><_>8 9 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 5 -1.0</_><_>2 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 6 -1.0</_><_>5 11 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 7 3 3 -1.0</_><_>13 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 9 -1.0</_><_>0 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 6 6 -1.0</_><_>6 0 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 6 3 -1.0</_><_>2 6 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 3 -1.0</_><_>0 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 1 9 -1.0</_><_>2 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 6 12 -1.0</_><_>6 1 6 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 4 2 -1.0</_><_>2 1 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 11 10 -1.0</_><_>4 0 11 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 8 12 8 -1.0</_><_>1 8 12 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 12 4 4 -1.0</_><_>9 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 4 -1.0</_><_>5 4 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 3 3 4 -1.0</_><_>5 3 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 1 -1.0</_><_>0 7 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 2 3 -1.0</_><_>3 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 2 1 -1.0</_><_>4 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 4 -1.0</_><_>0 3 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 6 -1.0</_><_>10 9 1 3 2.0</_><_>11 12 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 4 9 -1.0</_><_>10 4 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 8 3 -1.0</_><_>4 1 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 9 -1.0</_><_>15 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 4 -1.0</_><_>13 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 5 6 -1.0</_><_>7 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 1 2 -1.0</_><_>12 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 9 2 3 -1.0</_><_>14 10 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 6 4 -1.0</_><_>9 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 12 -1.0</_><_>10 4 3 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 11 7 3 -1.0</_><_>2 12 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 4 -1.0</_><_>3 6 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 9 12 -1.0</_><_>10 4 3 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 3 5 -1.0</_><_>11 2 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 6 -1.0</_><_>0 2 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 6 5 -1.0</_><_>5 8 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 12 4 2 -1.0</_><_>2 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 4 1 -1.0</_><_>5 9 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 2 14 -1.0</_><_>3 0 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 8 -1.0</_><_>0 1 6 4 2.0</_><_>6 5 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 14 6 2 -1.0</_><_>8 14 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 5 4 -1.0</_><_>5 10 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 4 -1.0</_><_>8 9 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 2 -1.0</_><_>12 6 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 10 7 3 -1.0</_><_>3 11 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 2 10 -1.0</_><_>12 0 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 9 -1.0</_><_>11 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 12 6 3 -1.0</_><_>1 12 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 11 3 3 -1.0</_><_>8 12 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 8 1 -1.0</_><_>8 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 14 8 2 -1.0</_><_>5 14 8 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 15 -1.0</_><_>13 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 6 -1.0</_><_>12 5 2 6 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
