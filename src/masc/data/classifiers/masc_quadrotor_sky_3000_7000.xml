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
  <stageNum>15</stageNum>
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
      <stageThreshold>-1.40191972</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 13 -0.106775135</internalNodes>
          <leafValues>0.896496117 -0.851789951</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.9553743</internalNodes>
          <leafValues>0.673675537 -0.69706291</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00585790258</internalNodes>
          <leafValues>-0.347386479 0.832746506</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00255115842</internalNodes>
          <leafValues>-0.702124178 0.364926249</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0568017475</internalNodes>
          <leafValues>0.876121104 -0.285565913</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0327087194</internalNodes>
          <leafValues>0.911971092 -0.204083219</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.00799870864</internalNodes>
          <leafValues>-0.192608982 0.816571057</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.00881718192</internalNodes>
          <leafValues>-0.197528496 0.909311235</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.94463885</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.228325814</internalNodes>
          <leafValues>0.630162716 -0.718259633</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0526997894</internalNodes>
          <leafValues>0.437249482 -0.630736351</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0126101123</internalNodes>
          <leafValues>0.416650295 -0.636775017</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0500002503</internalNodes>
          <leafValues>0.212168589 -0.759006917</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.192706853</internalNodes>
          <leafValues>0.518744648 -0.289078414</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.00107293925</internalNodes>
          <leafValues>-0.426349103 0.313711822</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.00252403505</internalNodes>
          <leafValues>0.210867345 -0.463788807</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.010652543</internalNodes>
          <leafValues>0.157183886 -0.67120719</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.0143224373</internalNodes>
          <leafValues>-0.581032693 0.162008062</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00579359662</internalNodes>
          <leafValues>0.17024672 -0.379105985</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00467036292</internalNodes>
          <leafValues>0.196700871 -0.350816131</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.00558405835</internalNodes>
          <leafValues>0.176770806 -0.364237189</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.011698423</internalNodes>
          <leafValues>-0.626101196 0.108296394</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-2.01497078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 34 -0.91217196</internalNodes>
          <leafValues>0.521726251 -0.671440244</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.0031820063</internalNodes>
          <leafValues>0.42230171 -0.595515668</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.00595319923</internalNodes>
          <leafValues>-0.610318542 0.248721138</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0155519675</internalNodes>
          <leafValues>-0.781389892 0.187551886</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0277076215</internalNodes>
          <leafValues>0.202887058 -0.566794634</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.0246114619</internalNodes>
          <leafValues>0.155570909 -0.694999814</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0110220471</internalNodes>
          <leafValues>0.377843738 -0.334355801</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.241703361</internalNodes>
          <leafValues>0.417863518 -0.203695625</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.185684696</internalNodes>
          <leafValues>0.527493656 -0.173303679</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.0185771286</internalNodes>
          <leafValues>0.333914429 -0.201338083</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.016519364</internalNodes>
          <leafValues>0.108830862 -0.586398721</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.00226723123</internalNodes>
          <leafValues>0.497719854 -0.156993777</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00801010057</internalNodes>
          <leafValues>0.180671126 -0.41529417</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.106416173</internalNodes>
          <leafValues>0.1232564 -0.484890133</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0943024978</internalNodes>
          <leafValues>0.159991965 -0.435070902</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.00151515496</internalNodes>
          <leafValues>-0.197646812 0.327876538</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0158412196</internalNodes>
          <leafValues>-0.165774509 0.409919858</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.0252401643</internalNodes>
          <leafValues>0.170448303 -0.393364877</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.0148096317</internalNodes>
          <leafValues>0.145649284 -0.400378674</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00890766084</internalNodes>
          <leafValues>0.0842023715 -0.714768469</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.182297409</internalNodes>
          <leafValues>-0.700850308 0.0770907477</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.90790582</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 55 -0.642479599</internalNodes>
          <leafValues>0.390794903 -0.507387519</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0158039443</internalNodes>
          <leafValues>0.25807187 -0.642781079</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.0012383383</internalNodes>
          <leafValues>-0.588886201 0.209624633</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.0198175479</internalNodes>
          <leafValues>-0.443411797 0.291335046</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.00686918851</internalNodes>
          <leafValues>0.178623691 -0.549821019</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.0112874564</internalNodes>
          <leafValues>0.266617864 -0.458139062</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0282502938</internalNodes>
          <leafValues>0.180913046 -0.551558018</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.0153861018</internalNodes>
          <leafValues>0.117675461 -0.59972626</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.00098925049</internalNodes>
          <leafValues>-0.167425036 0.446394056</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.0160662495</internalNodes>
          <leafValues>0.489105999 -0.132678032</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.00228491286</internalNodes>
          <leafValues>0.176013649 -0.367998511</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.00246104784</internalNodes>
          <leafValues>-0.262698084 0.273970842</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.18443723</internalNodes>
          <leafValues>0.374354154 -0.160304636</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.0133176614</internalNodes>
          <leafValues>0.309096754 -0.212959394</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.0109617952</internalNodes>
          <leafValues>0.152567387 -0.414329261</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00206180941</internalNodes>
          <leafValues>0.326197594 -0.159851789</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.271534681</internalNodes>
          <leafValues>0.602087855 -0.0893547535</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00484745577</internalNodes>
          <leafValues>-0.299934 0.1655761</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00526730716</internalNodes>
          <leafValues>0.260359198 -0.183108255</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.0134049254</internalNodes>
          <leafValues>-0.113363549 0.439424157</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.0573167875</internalNodes>
          <leafValues>0.0780607462 -0.64375037</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0518004596</internalNodes>
          <leafValues>-0.504749179 0.0850661397</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.0125775617</internalNodes>
          <leafValues>0.113724701 -0.383216918</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.000823707494</internalNodes>
          <leafValues>0.28142184 -0.164809078</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.221736193</internalNodes>
          <leafValues>-0.524182677 0.0806531608</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.0217577592</internalNodes>
          <leafValues>-0.504313529 0.0811144337</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.0110841384</internalNodes>
          <leafValues>0.143115237 -0.316889018</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.0168992206</internalNodes>
          <leafValues>-0.461214155 0.0957859308</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.00135720137</internalNodes>
          <leafValues>-0.134379223 0.300352067</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.0139743639</internalNodes>
          <leafValues>-0.212515309 0.197618574</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.112699687</internalNodes>
          <leafValues>0.101413682 -0.413651943</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.00663356669</internalNodes>
          <leafValues>0.209813088 -0.214370832</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00678181462</internalNodes>
          <leafValues>-0.151628882 0.341674715</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.65145671</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 88 -1.00396895</internalNodes>
          <leafValues>0.337072074 -0.444824934</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.0439022742</internalNodes>
          <leafValues>0.274038076 -0.505489051</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.00153419515</internalNodes>
          <leafValues>0.201022118 -0.618481994</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.134542823</internalNodes>
          <leafValues>0.199872881 -0.528101325</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.00362133328</internalNodes>
          <leafValues>-0.385018736 0.245157108</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.00551063195</internalNodes>
          <leafValues>0.402502507 -0.199780479</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.000945583568</internalNodes>
          <leafValues>0.437123746 -0.1609115</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0716171563</internalNodes>
          <leafValues>0.295223176 -0.260352105</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.106085092</internalNodes>
          <leafValues>0.0818923041 -0.707480252</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.00732045621</internalNodes>
          <leafValues>-0.248524874 0.222734332</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0328115411</internalNodes>
          <leafValues>0.222675949 -0.268418252</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.00321193459</internalNodes>
          <leafValues>-0.320804238 0.175059199</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.297204703</internalNodes>
          <leafValues>-0.680207908 0.0709573478</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0234291181</internalNodes>
          <leafValues>-0.612864852 0.0766319633</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00155931804</internalNodes>
          <leafValues>-0.136155188 0.390336066</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.123316184</internalNodes>
          <leafValues>0.108584218 -0.390160441</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.00343484967</internalNodes>
          <leafValues>-0.294889897 0.166208044</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0597739294</internalNodes>
          <leafValues>0.837927461 -0.0571259633</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.030637037</internalNodes>
          <leafValues>0.170386299 -0.237061918</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.00417069113</internalNodes>
          <leafValues>-0.173067823 0.230948284</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.0165968351</internalNodes>
          <leafValues>0.153171048 -0.274731368</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.0136429099</internalNodes>
          <leafValues>-0.163685232 0.267625272</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0823015794</internalNodes>
          <leafValues>0.361463785 -0.134190738</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.056579046</internalNodes>
          <leafValues>0.0610801168 -0.744296968</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.0865620822</internalNodes>
          <leafValues>0.0639579445 -0.500789285</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0218417924</internalNodes>
          <leafValues>-0.0940688401 0.433337688</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0014923386</internalNodes>
          <leafValues>0.143837705 -0.282062501</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.0240245573</internalNodes>
          <leafValues>0.0879083201 -0.469193071</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.0346230529</internalNodes>
          <leafValues>-0.0991286933 0.402687907</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.261081159</internalNodes>
          <leafValues>0.246463388 -0.158668876</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.277540475</internalNodes>
          <leafValues>-0.517008722 0.0729094446</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00776315946</internalNodes>
          <leafValues>0.0539471395 -0.578289509</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.000996319577</internalNodes>
          <leafValues>-0.35112983 0.0926083401</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.369905591</internalNodes>
          <leafValues>-0.721347213 0.0455369428</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.0144139705</internalNodes>
          <leafValues>-0.137458697 0.251450002</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0141053433</internalNodes>
          <leafValues>0.096860975 -0.457570642</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.00515159685</internalNodes>
          <leafValues>0.362518251 -0.104089759</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.63463378</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 125 -0.706248701</internalNodes>
          <leafValues>0.339144588 -0.540770948</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.119996369</internalNodes>
          <leafValues>0.372482032 -0.294336408</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.00357033126</internalNodes>
          <leafValues>0.303690463 -0.392357051</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00983408652</internalNodes>
          <leafValues>-0.564141154 0.192234114</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0133141559</internalNodes>
          <leafValues>-0.327694386 0.186817423</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00878952816</internalNodes>
          <leafValues>0.127465174 -0.55330652</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0794587582</internalNodes>
          <leafValues>0.11960119 -0.533302665</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.0291106831</internalNodes>
          <leafValues>0.0900550485 -0.626948237</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00104597129</internalNodes>
          <leafValues>-0.18615672 0.363984168</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.0145915728</internalNodes>
          <leafValues>-0.692254782 0.0924134478</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.0612375736</internalNodes>
          <leafValues>0.761372387 -0.0786935985</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.011420507</internalNodes>
          <leafValues>-0.155354917 0.313968688</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.00480289198</internalNodes>
          <leafValues>0.200690657 -0.246452913</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0203330535</internalNodes>
          <leafValues>-0.650788009 0.07471288</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.018603269</internalNodes>
          <leafValues>0.275304377 -0.143003255</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.00353708817</internalNodes>
          <leafValues>-0.260094434 0.166753188</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.00236096745</internalNodes>
          <leafValues>-0.158627674 0.259897351</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.0159396306</internalNodes>
          <leafValues>0.0667280406 -0.553926766</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.0629999638</internalNodes>
          <leafValues>0.103039764 -0.315681905</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0209478401</internalNodes>
          <leafValues>0.136394635 -0.271858007</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00995205715</internalNodes>
          <leafValues>0.101918548 -0.372341722</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.00139029673</internalNodes>
          <leafValues>-0.133115932 0.27762723</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.0965880528</internalNodes>
          <leafValues>0.080374293 -0.424035281</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.290242672</internalNodes>
          <leafValues>-0.601519167 0.0563447922</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0126226842</internalNodes>
          <leafValues>0.0449777842 -0.624065638</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.0193976127</internalNodes>
          <leafValues>-0.0895259157 0.384886026</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00892816111</internalNodes>
          <leafValues>0.108980946 -0.291408479</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0526686683</internalNodes>
          <leafValues>0.0850551277 -0.382930607</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.0165182892</internalNodes>
          <leafValues>0.10051012 -0.370841682</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0704024881</internalNodes>
          <leafValues>-0.381642669 0.0850483179</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0533383712</internalNodes>
          <leafValues>-0.738621652 0.0472887456</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.00341791473</internalNodes>
          <leafValues>-0.154427335 0.207637861</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0479833484</internalNodes>
          <leafValues>-0.0573891513 0.521381617</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00118091656</internalNodes>
          <leafValues>0.147014409 -0.231935382</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.0166661516</internalNodes>
          <leafValues>0.0383164287 -0.836269081</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.00736228749</internalNodes>
          <leafValues>-0.110543117 0.284912705</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0148694478</internalNodes>
          <leafValues>0.0389197804 -0.75005275</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.00211759005</internalNodes>
          <leafValues>-0.0862931907 0.331100911</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.063438803</internalNodes>
          <leafValues>0.0431466512 -0.614344418</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00935843773</internalNodes>
          <leafValues>-0.124958776 0.237256408</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0190956742</internalNodes>
          <leafValues>0.362993896 -0.0719867125</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00343115861</internalNodes>
          <leafValues>0.188079417 -0.161576018</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.0173313003</internalNodes>
          <leafValues>0.185934067 -0.150729388</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.114440389</internalNodes>
          <leafValues>-0.306900322 0.095748283</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.0140353199</internalNodes>
          <leafValues>-0.403893024 0.0636291876</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.61151254</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 170 -0.481702924</internalNodes>
          <leafValues>0.216595113 -0.53003937</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.0571843646</internalNodes>
          <leafValues>0.145966232 -0.568991482</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.168744534</internalNodes>
          <leafValues>0.209174588 -0.437303692</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.00114914123</internalNodes>
          <leafValues>-0.528082132 0.143655315</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0766535848</internalNodes>
          <leafValues>0.376499802 -0.217927933</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.000821268652</internalNodes>
          <leafValues>0.134564906 -0.465833902</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.0114245778</internalNodes>
          <leafValues>0.269475132 -0.206412166</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.0142115876</internalNodes>
          <leafValues>-0.231484458 0.192916259</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.025515385</internalNodes>
          <leafValues>0.0934144631 -0.491998047</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.0642808229</internalNodes>
          <leafValues>-0.406897902 0.13195172</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.00396294054</internalNodes>
          <leafValues>-0.180919528 0.213946313</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.00257777073</internalNodes>
          <leafValues>-0.280645937 0.122946471</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0190928783</internalNodes>
          <leafValues>0.188177213 -0.207516477</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.0973359793</internalNodes>
          <leafValues>0.524568379 -0.0767690837</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.00751588354</internalNodes>
          <leafValues>0.119225197 -0.352859646</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.00696338713</internalNodes>
          <leafValues>-0.335963458 0.121292844</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.00424308097</internalNodes>
          <leafValues>-0.133830041 0.244976461</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.0838354528</internalNodes>
          <leafValues>0.0468941815 -0.659938037</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00710118562</internalNodes>
          <leafValues>-0.126194507 0.277618468</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.345938206</internalNodes>
          <leafValues>-0.491789103 0.0616417415</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.00231049815</internalNodes>
          <leafValues>-0.142279759 0.212055862</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.0049459273</internalNodes>
          <leafValues>-0.152898088 0.281627208</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0196561944</internalNodes>
          <leafValues>0.0415385067 -0.790511787</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0114107095</internalNodes>
          <leafValues>0.0914834365 -0.327418953</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00383947231</internalNodes>
          <leafValues>0.144829601 -0.204375252</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.0275181215</internalNodes>
          <leafValues>-0.618739963 0.0524874367</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.00191135658</internalNodes>
          <leafValues>-0.185154468 0.161878899</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0196941197</internalNodes>
          <leafValues>-0.562190592 0.0541389026</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.0112336008</internalNodes>
          <leafValues>0.140577048 -0.216597348</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00592076825</internalNodes>
          <leafValues>-0.1097067 0.260329425</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0117690507</internalNodes>
          <leafValues>-0.628515601 0.0426593535</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0885056406</internalNodes>
          <leafValues>0.0387698077 -0.591422439</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0603849962</internalNodes>
          <leafValues>-0.342004091 0.0683676079</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0912643522</internalNodes>
          <leafValues>-0.517866552 0.0500920936</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.182575792</internalNodes>
          <leafValues>0.544486642 -0.048817955</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.00139698572</internalNodes>
          <leafValues>0.37015003 -0.0644385219</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00517179538</internalNodes>
          <leafValues>-0.0852247179 0.252440065</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.11417836</internalNodes>
          <leafValues>0.0682117864 -0.365364522</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.597597539</internalNodes>
          <leafValues>0.172501221 -0.135321617</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.0741624683</internalNodes>
          <leafValues>0.0938884765 -0.251584858</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00518402178</internalNodes>
          <leafValues>0.0369563252 -0.580421627</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.00675716391</internalNodes>
          <leafValues>0.0402249172 -0.491389453</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.0162474662</internalNodes>
          <leafValues>0.0974371955 -0.226505965</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.0062784222</internalNodes>
          <leafValues>-0.0796517581 0.313032359</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.0136733204</internalNodes>
          <leafValues>0.291714936 -0.080348894</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.0180499442</internalNodes>
          <leafValues>-0.0677486658 0.332509696</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.000239007626</internalNodes>
          <leafValues>0.174589381 -0.130419955</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00537188817</internalNodes>
          <leafValues>-0.172571525 0.128230304</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.245895728</internalNodes>
          <leafValues>-0.590580523 0.0360660031</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0599984527</internalNodes>
          <leafValues>0.019914858 -0.917367935</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.0113095939</internalNodes>
          <leafValues>0.0750956684 -0.268826127</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.0863486603</internalNodes>
          <leafValues>0.0283825453 -0.719785631</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.0589224845</internalNodes>
          <leafValues>0.0162023157 -0.901421309</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.00523380563</internalNodes>
          <leafValues>-0.129772082 0.158566609</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.00071460678</internalNodes>
          <leafValues>-0.270687371 0.0745847896</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0377321206</internalNodes>
          <leafValues>-0.060490191 0.383866876</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.033580482</internalNodes>
          <leafValues>0.0348944329 -0.669377685</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.0476658046</internalNodes>
          <leafValues>0.190178573 -0.113659702</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.116999328</internalNodes>
          <leafValues>0.0321336277 -0.669026971</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.0441491418</internalNodes>
          <leafValues>0.413618177 -0.0533926524</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00349581055</internalNodes>
          <leafValues>0.151216686 -0.136067569</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.00113893778</internalNodes>
          <leafValues>-0.0776620209 0.246614084</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.00572373345</internalNodes>
          <leafValues>0.0564148016 -0.327674448</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-1.38597047</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 233 0.0434979238</internalNodes>
          <leafValues>-0.520072341 0.154038906</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.0939963385</internalNodes>
          <leafValues>0.265545636 -0.277061045</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.326358378</internalNodes>
          <leafValues>0.230479121 -0.276135594</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.00324334064</internalNodes>
          <leafValues>-0.354868621 0.158817038</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.0433129594</internalNodes>
          <leafValues>0.0970534235 -0.563997626</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0218276381</internalNodes>
          <leafValues>0.277674496 -0.204864398</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.00918958522</internalNodes>
          <leafValues>-0.203937694 0.244967923</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.00942709856</internalNodes>
          <leafValues>0.142547369 -0.331254244</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0161401778</internalNodes>
          <leafValues>0.142488778 -0.330666542</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.00951420795</internalNodes>
          <leafValues>-0.151598006 0.283494353</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.00189950271</internalNodes>
          <leafValues>-0.126020864 0.294706702</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00182661193</internalNodes>
          <leafValues>0.0893118903 -0.394598275</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.000539260276</internalNodes>
          <leafValues>-0.308405578 0.108985178</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.00241597649</internalNodes>
          <leafValues>-0.121958241 0.264063925</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.160553694</internalNodes>
          <leafValues>0.238153353 -0.139899239</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00804584287</internalNodes>
          <leafValues>-0.163079262 0.19230558</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0742105842</internalNodes>
          <leafValues>0.101420127 -0.292939037</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.0127664274</internalNodes>
          <leafValues>0.0547359362 -0.585776091</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.00493821874</internalNodes>
          <leafValues>-0.273512274 0.111416385</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.13739866</internalNodes>
          <leafValues>-0.395966887 0.0718282834</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.120895572</internalNodes>
          <leafValues>-0.0602094755 0.508482575</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.235626489</internalNodes>
          <leafValues>0.186476842 -0.187356889</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.291851163</internalNodes>
          <leafValues>-0.391614646 0.0820468143</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0298198536</internalNodes>
          <leafValues>0.377668768 -0.0830669552</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.00221947418</internalNodes>
          <leafValues>0.0928090513 -0.286901444</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.1782998</internalNodes>
          <leafValues>0.554175138 -0.050001651</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.0104405563</internalNodes>
          <leafValues>0.155112714 -0.184571639</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.000484997348</internalNodes>
          <leafValues>0.205571726 -0.132803336</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00272429781</internalNodes>
          <leafValues>-0.301333576 0.100668043</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.0540416613</internalNodes>
          <leafValues>0.077918157 -0.384024709</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.053302452</internalNodes>
          <leafValues>0.0667803511 -0.391861141</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.00247165235</internalNodes>
          <leafValues>-0.228795856 0.0928295627</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0785502344</internalNodes>
          <leafValues>-0.454988033 0.0525172055</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.00483914092</internalNodes>
          <leafValues>0.0354669616 -0.570292234</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00241318857</internalNodes>
          <leafValues>-0.162873894 0.134878248</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.00150715443</internalNodes>
          <leafValues>-0.071729973 0.337094754</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.00759720337</internalNodes>
          <leafValues>-0.249654591 0.0947851539</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.0442911908</internalNodes>
          <leafValues>0.0459388196 -0.458767265</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0164622273</internalNodes>
          <leafValues>-0.532113612 0.0361107998</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.103352532</internalNodes>
          <leafValues>0.488904685 -0.0506660379</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.00275549712</internalNodes>
          <leafValues>-0.0489089303 0.410039485</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.143067017</internalNodes>
          <leafValues>0.0637828037 -0.326766402</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.00233853143</internalNodes>
          <leafValues>0.14371109 -0.148329645</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.0652172714</internalNodes>
          <leafValues>-0.101787701 0.238643646</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.00761242956</internalNodes>
          <leafValues>0.240718052 -0.0836954191</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.0115988655</internalNodes>
          <leafValues>-0.0758110359 0.264013797</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.025402043</internalNodes>
          <leafValues>0.0862168595 -0.242225841</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0225002132</internalNodes>
          <leafValues>0.110366881 -0.203358546</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.000290088879</internalNodes>
          <leafValues>-0.137674809 0.159308463</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.299236596</internalNodes>
          <leafValues>-0.607077181 0.0333409421</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0140808728</internalNodes>
          <leafValues>0.0640602186 -0.307485789</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.0147918453</internalNodes>
          <leafValues>0.0280896444 -0.710839689</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.000650985399</internalNodes>
          <leafValues>-0.119883478 0.181573719</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.471124023</internalNodes>
          <leafValues>-0.565618873 0.0371252336</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.00846899208</internalNodes>
          <leafValues>0.0474999174 -0.361804575</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0133215133</internalNodes>
          <leafValues>-0.127943933 0.198132262</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.065569222</internalNodes>
          <leafValues>-0.0395361856 0.512452483</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.281564891</internalNodes>
          <leafValues>0.442252368 -0.0375732183</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.318303049</internalNodes>
          <leafValues>-0.0231474768 0.698410153</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.0126043595</internalNodes>
          <leafValues>-0.0871002376 0.189649805</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.0127017312</internalNodes>
          <leafValues>0.0572683588 -0.306396455</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.0229614228</internalNodes>
          <leafValues>0.289177001 -0.0668939501</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.0107911583</internalNodes>
          <leafValues>0.035672158 -0.494710147</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0230142847</internalNodes>
          <leafValues>-0.655974269 0.0229712408</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.00612353068</internalNodes>
          <leafValues>0.126630753 -0.140241444</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0284368657</internalNodes>
          <leafValues>-0.317212433 0.0521894023</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.331884503</internalNodes>
          <leafValues>-0.641921759 0.022575181</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.134496391</internalNodes>
          <leafValues>0.0620370582 -0.253020018</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.000101021666</internalNodes>
          <leafValues>-0.110551283 0.153140277</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.0109867817</internalNodes>
          <leafValues>-0.94363904 0.0164160561</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.00435978174</internalNodes>
          <leafValues>-0.0999483466 0.165986657</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.00168384612</internalNodes>
          <leafValues>-0.21556358 0.100664191</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.0203583762</internalNodes>
          <leafValues>0.0545580015 -0.304426551</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.019257579</internalNodes>
          <leafValues>0.241220996 -0.0925647467</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.00904152542</internalNodes>
          <leafValues>0.102512665 -0.174883872</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.00114850188</internalNodes>
          <leafValues>-0.0651812404 0.261139274</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.49777162</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 309 -1.64820218</internalNodes>
          <leafValues>0.397872001 -0.241013035</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0736159533</internalNodes>
          <leafValues>0.337919384 -0.190026119</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.00274501834</internalNodes>
          <leafValues>-0.37458396 0.189718828</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.0107980352</internalNodes>
          <leafValues>0.117860861 -0.496353865</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.0235949196</internalNodes>
          <leafValues>0.207137719 -0.291116863</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.0281019434</internalNodes>
          <leafValues>0.123493254 -0.431192696</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.0116755292</internalNodes>
          <leafValues>0.272410989 -0.163852111</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.00103426294</internalNodes>
          <leafValues>-0.270490289 0.151537105</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.00147000025</internalNodes>
          <leafValues>0.106019102 -0.404374897</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.00700195087</internalNodes>
          <leafValues>-0.129508242 0.305506289</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0153339412</internalNodes>
          <leafValues>0.21286492 -0.172293216</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.0519896969</internalNodes>
          <leafValues>-0.101106837 0.43549028</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.0155898314</internalNodes>
          <leafValues>-0.157499388 0.219123796</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00474497676</internalNodes>
          <leafValues>-0.300338954 0.118925415</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.290274292</internalNodes>
          <leafValues>0.548866868 -0.0696390569</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0303963087</internalNodes>
          <leafValues>0.0819140598 -0.432470322</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0422000438</internalNodes>
          <leafValues>0.0775021315 -0.380425006</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0162065439</internalNodes>
          <leafValues>0.0860551223 -0.39423278</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0474335924</internalNodes>
          <leafValues>-0.428165674 0.0783769935</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.0268984586</internalNodes>
          <leafValues>0.0484696329 -0.569798946</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.199248955</internalNodes>
          <leafValues>0.0430215336 -0.56611675</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00900800526</internalNodes>
          <leafValues>0.183039472 -0.17901355</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.0428653732</internalNodes>
          <leafValues>-0.814335823 0.0358714834</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.00226116134</internalNodes>
          <leafValues>-0.110280298 0.262306929</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.0175558738</internalNodes>
          <leafValues>0.0596312843 -0.49505955</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.0568679124</internalNodes>
          <leafValues>0.245933712 -0.103318617</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0181835517</internalNodes>
          <leafValues>0.150923193 -0.173840746</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.00535525102</internalNodes>
          <leafValues>-0.0936202779 0.353412986</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.255978465</internalNodes>
          <leafValues>-0.61471945 0.0452398062</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.0529338494</internalNodes>
          <leafValues>0.174376205 -0.155664578</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.0143158585</internalNodes>
          <leafValues>0.0620188825 -0.464682996</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.00149447983</internalNodes>
          <leafValues>-0.116087861 0.202379212</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.016708836</internalNodes>
          <leafValues>0.20074667 -0.127898321</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00275939028</internalNodes>
          <leafValues>0.328203589 -0.0839417726</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.00427111611</internalNodes>
          <leafValues>0.261757493 -0.0869497731</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.000405733823</internalNodes>
          <leafValues>0.188936993 -0.120887354</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0228325278</internalNodes>
          <leafValues>-0.589808345 0.0373620205</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00293065235</internalNodes>
          <leafValues>0.147513717 -0.148749366</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.194274873</internalNodes>
          <leafValues>0.108255208 -0.200596452</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.000262094312</internalNodes>
          <leafValues>-0.11071641 0.198840439</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0284640491</internalNodes>
          <leafValues>-0.0377199613 0.53847605</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0295622312</internalNodes>
          <leafValues>0.192567989 -0.110754631</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.00442155078</internalNodes>
          <leafValues>-0.0835870281 0.279667556</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00307132048</internalNodes>
          <leafValues>0.196762472 -0.108826324</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.0321706124</internalNodes>
          <leafValues>0.0591989271 -0.324048191</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.000373752147</internalNodes>
          <leafValues>-0.312512338 0.0573593192</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.123431467</internalNodes>
          <leafValues>-0.0341224149 0.585090339</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.182153016</internalNodes>
          <leafValues>-0.648692131 0.0335431807</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.212662384</internalNodes>
          <leafValues>0.0328815244 -0.495448649</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0101142246</internalNodes>
          <leafValues>-0.260400414 0.0847165287</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.00412566308</internalNodes>
          <leafValues>0.108976878 -0.188572973</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.191219836</internalNodes>
          <leafValues>-0.500382066 0.0459733382</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.0218522586</internalNodes>
          <leafValues>0.186695173 -0.101654202</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0853791982</internalNodes>
          <leafValues>-0.597803771 0.0351403952</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.049318105</internalNodes>
          <leafValues>-0.145502746 0.132943913</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.173329517</internalNodes>
          <leafValues>-0.0347653069 0.541769743</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.475396097</internalNodes>
          <leafValues>0.40000993 -0.0462047644</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.0181712359</internalNodes>
          <leafValues>-0.0692784116 0.294465035</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00844581425</internalNodes>
          <leafValues>-0.0721586347 0.2776438</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.133956105</internalNodes>
          <leafValues>0.0541982278 -0.450747758</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.00522589497</internalNodes>
          <leafValues>-0.0713556409 0.284526527</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.232941389</internalNodes>
          <leafValues>0.202176258 -0.0955959707</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.000171233492</internalNodes>
          <leafValues>0.102457404 -0.200037614</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.0340748802</internalNodes>
          <leafValues>-0.392862946 0.0504255667</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0891970247</internalNodes>
          <leafValues>0.0561694205 -0.342254907</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0224289894</internalNodes>
          <leafValues>0.251158208 -0.0954513624</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.0534861237</internalNodes>
          <leafValues>0.0707101375 -0.286922157</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.0288812462</internalNodes>
          <leafValues>0.0532472283 -0.351682961</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0119917933</internalNodes>
          <leafValues>-0.859719932 0.0202091765</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.00676021632</internalNodes>
          <leafValues>0.0199024267 -0.716097116</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.0216598883</internalNodes>
          <leafValues>0.0246356577 -0.604676247</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.0169437453</internalNodes>
          <leafValues>-0.391167283 0.0419642329</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0668050125</internalNodes>
          <leafValues>0.276872128 -0.0694434941</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.00172702037</internalNodes>
          <leafValues>0.10500437 -0.168212533</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.00258071395</internalNodes>
          <leafValues>0.233320832 -0.0805677176</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.00405353587</internalNodes>
          <leafValues>-0.0947687328 0.196035832</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.0128006265</internalNodes>
          <leafValues>0.236419216 -0.127652004</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0458009392</internalNodes>
          <leafValues>-0.476250201 0.0408697948</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.0170149338</internalNodes>
          <leafValues>-0.382078618 0.0451168083</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.336686224</internalNodes>
          <leafValues>-0.409114808 0.0490363985</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-1.32619011</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 389 -0.594174981</internalNodes>
          <leafValues>0.264837861 -0.381622136</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.043600332</internalNodes>
          <leafValues>0.209042981 -0.416264474</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.00269670039</internalNodes>
          <leafValues>-0.406189293 0.176874474</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0131682837</internalNodes>
          <leafValues>-0.450699657 0.12924014</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.117253341</internalNodes>
          <leafValues>0.0939910188 -0.483958751</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0195935462</internalNodes>
          <leafValues>-0.310835838 0.147265106</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.190547526</internalNodes>
          <leafValues>0.294472337 -0.162131503</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00542962458</internalNodes>
          <leafValues>0.30902788 -0.15401344</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.00155929511</internalNodes>
          <leafValues>0.345408171 -0.129796803</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.0477397479</internalNodes>
          <leafValues>0.223442331 -0.205724925</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.174567521</internalNodes>
          <leafValues>0.192941353 -0.249464139</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.0030680967</internalNodes>
          <leafValues>-0.204503804 0.183584362</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.0207995512</internalNodes>
          <leafValues>-0.635055602 0.0564848296</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.0243097786</internalNodes>
          <leafValues>0.0808269531 -0.402374357</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.0183415841</internalNodes>
          <leafValues>0.0660606027 -0.480775863</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.0510871559</internalNodes>
          <leafValues>0.128772005 -0.243552953</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.0542263165</internalNodes>
          <leafValues>0.257011235 -0.12421076</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.189158589</internalNodes>
          <leafValues>-0.375935376 0.0874964222</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.000597451581</internalNodes>
          <leafValues>0.127094865 -0.231412783</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.00418235362</internalNodes>
          <leafValues>-0.0838412791 0.387303144</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.105690107</internalNodes>
          <leafValues>0.0748899728 -0.421924919</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.000996044022</internalNodes>
          <leafValues>-0.121840216 0.290222168</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.0208382979</internalNodes>
          <leafValues>-0.402126223 0.0703552812</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.00436518062</internalNodes>
          <leafValues>-0.21321027 0.124719858</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.0847306922</internalNodes>
          <leafValues>0.0432210751 -0.568272769</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0203486122</internalNodes>
          <leafValues>-0.778769135 0.0267577451</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0211334955</internalNodes>
          <leafValues>-0.0718986988 0.440244138</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.11409872</internalNodes>
          <leafValues>0.740544021 -0.0324182399</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.00534704234</internalNodes>
          <leafValues>0.230690643 -0.133904025</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.0165594257</internalNodes>
          <leafValues>-0.107799262 0.318612397</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00509197544</internalNodes>
          <leafValues>0.0840041563 -0.330478668</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0151497722</internalNodes>
          <leafValues>-0.156285271 0.173127294</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0221881717</internalNodes>
          <leafValues>0.30229798 -0.0836898759</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.000887672184</internalNodes>
          <leafValues>0.17407456 -0.141335204</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0159991458</internalNodes>
          <leafValues>0.164204299 -0.158567622</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.0186101757</internalNodes>
          <leafValues>0.0611694045 -0.410691947</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.0415644124</internalNodes>
          <leafValues>-0.488687456 0.0459463224</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.0053183306</internalNodes>
          <leafValues>-0.500827849 0.0458423868</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.00117922749</internalNodes>
          <leafValues>0.0518082008 -0.457919449</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.0229937807</internalNodes>
          <leafValues>-0.0390924215 0.646478176</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.00202066055</internalNodes>
          <leafValues>-0.15915668 0.16405046</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.00164618017</internalNodes>
          <leafValues>0.406481415 -0.061575789</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00745242462</internalNodes>
          <leafValues>-0.170247018 0.159079328</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.0472598262</internalNodes>
          <leafValues>-0.0409006663 0.62373662</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.079843536</internalNodes>
          <leafValues>0.581033468 -0.0358403809</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.350693405</internalNodes>
          <leafValues>0.0449354649 -0.626820862</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.376366347</internalNodes>
          <leafValues>-0.634091437 0.0333177708</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0182192922</internalNodes>
          <leafValues>0.318123698 -0.0856573805</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.0128314551</internalNodes>
          <leafValues>0.0667431727 -0.380278438</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.0691411197</internalNodes>
          <leafValues>-0.7088269 0.0305199344</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.00211690832</internalNodes>
          <leafValues>-0.12975271 0.197097957</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0795132592</internalNodes>
          <leafValues>-0.497652054 0.0503027923</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.0762798786</internalNodes>
          <leafValues>-0.493073404 0.0483981669</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0224916562</internalNodes>
          <leafValues>-0.0886214375 0.271850199</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.00382113969</internalNodes>
          <leafValues>0.312782794 -0.0750747621</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00772594241</internalNodes>
          <leafValues>-0.145756721 0.153937429</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0158922076</internalNodes>
          <leafValues>0.277305007 -0.0933231264</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.0410232209</internalNodes>
          <leafValues>-0.0505141579 0.506751418</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.0362039022</internalNodes>
          <leafValues>0.046026554 -0.548927009</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.00516748615</internalNodes>
          <leafValues>0.0398601554 -0.497391224</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.0109649915</internalNodes>
          <leafValues>-0.136815473 0.16567865</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.0458411276</internalNodes>
          <leafValues>0.0336811058 -0.681931615</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.00285720127</internalNodes>
          <leafValues>0.0888524354 -0.241561413</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.00457231048</internalNodes>
          <leafValues>0.260187835 -0.0924464837</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.0177327022</internalNodes>
          <leafValues>-0.0266584978 0.760257006</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.00423673075</internalNodes>
          <leafValues>0.240969658 -0.0946244821</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.33460236</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 455 0.0390617065</internalNodes>
          <leafValues>-0.60557127 0.141405106</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.00280379131</internalNodes>
          <leafValues>-0.419992208 0.141821191</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.185945615</internalNodes>
          <leafValues>0.258108348 -0.233114496</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.0120685399</internalNodes>
          <leafValues>-0.399148077 0.163249835</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.0037847776</internalNodes>
          <leafValues>0.158041999 -0.375110358</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.00203448255</internalNodes>
          <leafValues>-0.395114452 0.137865484</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0136720724</internalNodes>
          <leafValues>0.437160134 -0.118227407</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.0859558433</internalNodes>
          <leafValues>0.241066962 -0.173158884</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.0165013056</internalNodes>
          <leafValues>0.0930533037 -0.527348161</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.0770688653</internalNodes>
          <leafValues>-0.595537722 0.055630859</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.00689419033</internalNodes>
          <leafValues>-0.453541994 0.0972011611</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.0037100534</internalNodes>
          <leafValues>0.230991915 -0.145219311</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.00342815043</internalNodes>
          <leafValues>0.571690202 -0.0607912205</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.0112376641</internalNodes>
          <leafValues>0.0623420477 -0.561809897</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.00700214412</internalNodes>
          <leafValues>0.150891051 -0.193114668</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.014431905</internalNodes>
          <leafValues>0.0633347854 -0.543055952</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.0102198161</internalNodes>
          <leafValues>-0.0507341847 0.678867519</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.0551074594</internalNodes>
          <leafValues>0.0935333073 -0.342582852</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.0937719941</internalNodes>
          <leafValues>-0.417666376 0.078535907</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.000611868454</internalNodes>
          <leafValues>-0.110789865 0.269132704</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.205529988</internalNodes>
          <leafValues>0.245188221 -0.139008015</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.00166527997</internalNodes>
          <leafValues>0.0950293243 -0.352739155</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.012560647</internalNodes>
          <leafValues>0.0769275278 -0.384004563</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.065097712</internalNodes>
          <leafValues>0.068493396 -0.43489179</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.00215603923</internalNodes>
          <leafValues>-0.0918686315 0.302057266</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.0182723664</internalNodes>
          <leafValues>-0.526910901 0.0515881777</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.00174981053</internalNodes>
          <leafValues>-0.0793410838 0.381864995</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.00516768638</internalNodes>
          <leafValues>0.236905202 -0.128164649</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.00165973697</internalNodes>
          <leafValues>-0.19154264 0.125046045</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.00668210909</internalNodes>
          <leafValues>-0.185480133 0.140838116</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.00657196064</internalNodes>
          <leafValues>-0.0917875394 0.290592045</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.0144431014</internalNodes>
          <leafValues>0.050458882 -0.482105285</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.00177394552</internalNodes>
          <leafValues>-0.126186341 0.226574928</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0473037809</internalNodes>
          <leafValues>-0.0503817424 0.554912925</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.00856781192</internalNodes>
          <leafValues>0.0636656433 -0.449682593</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0674533918</internalNodes>
          <leafValues>-0.0411474556 0.705350637</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00263195671</internalNodes>
          <leafValues>0.152798161 -0.179569185</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.194859415</internalNodes>
          <leafValues>-0.0391802154 0.693981588</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0488589108</internalNodes>
          <leafValues>0.0668636486 -0.390867561</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00109032309</internalNodes>
          <leafValues>-0.15005447 0.163388863</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.0134706348</internalNodes>
          <leafValues>0.0481211357 -0.608070433</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.363781393</internalNodes>
          <leafValues>0.270703554 -0.100997627</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.0163047388</internalNodes>
          <leafValues>-0.11962159 0.219141752</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.0386805609</internalNodes>
          <leafValues>0.0621882379 -0.527377248</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.122878157</internalNodes>
          <leafValues>-0.352600187 0.064915061</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.000520401052</internalNodes>
          <leafValues>0.214795545 -0.113238558</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.00298334705</internalNodes>
          <leafValues>-0.178102389 0.125689924</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.00586978858</internalNodes>
          <leafValues>0.218341261 -0.118974179</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.000348564092</internalNodes>
          <leafValues>-0.0914491341 0.243035167</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.0456691235</internalNodes>
          <leafValues>-0.586715341 0.0385297127</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.0108392257</internalNodes>
          <leafValues>0.143292397 -0.146656573</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.0398958959</internalNodes>
          <leafValues>-0.0448652841 0.533560455</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.00164039957</internalNodes>
          <leafValues>0.0594599657 -0.375245899</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0147746624</internalNodes>
          <leafValues>0.059235964 -0.335597813</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.0228542425</internalNodes>
          <leafValues>-0.101283804 0.214520112</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.002678975</internalNodes>
          <leafValues>0.17960234 -0.124674872</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.125997394</internalNodes>
          <leafValues>-0.304529965 0.0807745978</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.114425078</internalNodes>
          <leafValues>0.312341928 -0.0752528459</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0689633116</internalNodes>
          <leafValues>-0.25904879 0.0969626755</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.0018810943</internalNodes>
          <leafValues>-0.0805825591 0.284110963</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.031983763</internalNodes>
          <leafValues>-0.36063832 0.0622853898</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.0453713983</internalNodes>
          <leafValues>0.323298723 -0.07634148</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.0415911451</internalNodes>
          <leafValues>-0.280319035 0.0776273012</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.00390516198</internalNodes>
          <leafValues>0.110990517 -0.204704061</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.0018931774</internalNodes>
          <leafValues>-0.0755143911 0.333248675</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.00084466103</internalNodes>
          <leafValues>-0.293380439 0.0782191753</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.0109828738</internalNodes>
          <leafValues>0.0856158957 -0.259013772</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.0432430282</internalNodes>
          <leafValues>-0.943411171 0.0219985079</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.00761951832</internalNodes>
          <leafValues>0.635938406 -0.0417804159</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.195111588</internalNodes>
          <leafValues>-0.0780714974 0.270914644</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.00495269708</internalNodes>
          <leafValues>0.203397229 -0.103599317</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.0282244515</internalNodes>
          <leafValues>0.288870633 -0.0735024214</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.0775884539</internalNodes>
          <leafValues>0.564398646 -0.0391412079</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.00399393961</internalNodes>
          <leafValues>-0.116395459 0.182893366</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.104675725</internalNodes>
          <leafValues>-0.116738841 0.170280248</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.152685165</internalNodes>
          <leafValues>0.0643980205 -0.387787998</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.00772487372</internalNodes>
          <leafValues>0.0234943088 -0.871692717</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.0236794502</internalNodes>
          <leafValues>0.0558148175 -0.350859314</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.000730892643</internalNodes>
          <leafValues>0.203899637 -0.10612151</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.117954738</internalNodes>
          <leafValues>0.0551122837 -0.398651332</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>79</maxWeakCount>
      <stageThreshold>-1.3190726</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 535 0.0169420019</internalNodes>
          <leafValues>-0.541078985 0.148829386</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.0415226817</internalNodes>
          <leafValues>-0.418280929 0.148447067</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.00457757479</internalNodes>
          <leafValues>0.175422356 -0.337659746</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.00691493507</internalNodes>
          <leafValues>-0.282916963 0.179330587</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.00295331655</internalNodes>
          <leafValues>0.0894470736 -0.484614879</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.0175915621</internalNodes>
          <leafValues>0.0794292539 -0.501444042</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.0187834147</internalNodes>
          <leafValues>0.127584502 -0.28427127</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.00117230508</internalNodes>
          <leafValues>-0.191754669 0.216169596</leafValues></_>
        <_>
          <internalNodes>0 -1 543 0.0586553961</internalNodes>
          <leafValues>-0.144813165 0.27194798</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.0321118347</internalNodes>
          <leafValues>-0.559889674 0.0775981545</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.000976326526</internalNodes>
          <leafValues>0.119972914 -0.261098355</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.0179211795</internalNodes>
          <leafValues>-0.190067902 0.172292829</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.119997963</internalNodes>
          <leafValues>0.0615625568 -0.511122227</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0918262228</internalNodes>
          <leafValues>0.280436426 -0.117319554</leafValues></_>
        <_>
          <internalNodes>0 -1 549 0.00205106381</internalNodes>
          <leafValues>-0.357133299 0.103583485</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00704163872</internalNodes>
          <leafValues>0.0392811261 -0.770492494</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.00999456458</internalNodes>
          <leafValues>0.395698428 -0.0865961164</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.045036234</internalNodes>
          <leafValues>0.191472486 -0.169702992</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.00560684688</internalNodes>
          <leafValues>-0.249474287 0.120292172</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.0162014589</internalNodes>
          <leafValues>-0.0461499579 0.650871933</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.00175266224</internalNodes>
          <leafValues>-0.112992808 0.260271519</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.104177788</internalNodes>
          <leafValues>-0.633565366 0.0438875891</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0584088415</internalNodes>
          <leafValues>0.371479332 -0.0798582137</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.0118927974</internalNodes>
          <leafValues>0.0633814558 -0.47092852</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.0133193145</internalNodes>
          <leafValues>0.401546508 -0.0684651956</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.0102346726</internalNodes>
          <leafValues>-0.215166688 0.126006737</leafValues></_>
        <_>
          <internalNodes>0 -1 561 0.0847406536</internalNodes>
          <leafValues>0.117179148 -0.266077489</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.00519241486</internalNodes>
          <leafValues>-0.0981243998 0.296515554</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.00198386284</internalNodes>
          <leafValues>0.18777965 -0.15058808</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.12599884</internalNodes>
          <leafValues>-0.638197362 0.0503070243</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.0152136423</internalNodes>
          <leafValues>-0.0509635136 0.644743025</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.109746583</internalNodes>
          <leafValues>-0.789042115 0.0374654196</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.0180619806</internalNodes>
          <leafValues>0.279520243 -0.0915843174</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.0864908695</internalNodes>
          <leafValues>-0.456719071 0.0632989034</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.0087616425</internalNodes>
          <leafValues>-0.473422348 0.0456197262</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.010996636</internalNodes>
          <leafValues>0.131591871 -0.186236501</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.0326888338</internalNodes>
          <leafValues>0.459754437 -0.0608288422</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.00597146712</internalNodes>
          <leafValues>0.598158658 -0.0381318256</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.11868462</internalNodes>
          <leafValues>0.176863387 -0.165503323</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.000266041519</internalNodes>
          <leafValues>0.331205815 -0.0782966837</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.0512094349</internalNodes>
          <leafValues>-0.253701359 0.0985143706</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.0710095689</internalNodes>
          <leafValues>-0.171948075 0.149573401</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.00474463403</internalNodes>
          <leafValues>-0.2056254 0.122957379</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.0127051231</internalNodes>
          <leafValues>0.299651474 -0.0949493572</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.0924422294</internalNodes>
          <leafValues>0.0380840339 -0.650351703</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.011192997</internalNodes>
          <leafValues>0.384423137 -0.0677858293</leafValues></_>
        <_>
          <internalNodes>0 -1 581 0.000518343295</internalNodes>
          <leafValues>-0.0863567591 0.259951204</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.180325449</internalNodes>
          <leafValues>-0.721773207 0.0329299048</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.0278173015</internalNodes>
          <leafValues>-0.061060641 0.498283923</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0017870646</internalNodes>
          <leafValues>0.12595436 -0.190922245</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.00101671298</internalNodes>
          <leafValues>0.22697024 -0.129141271</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.0156807527</internalNodes>
          <leafValues>-0.206976458 0.123851098</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.0312044807</internalNodes>
          <leafValues>-0.29434979 0.0866532624</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0925606862</internalNodes>
          <leafValues>-0.705951154 0.0384101607</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.0449668765</internalNodes>
          <leafValues>-0.559256792 0.0359349959</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.290675759</internalNodes>
          <leafValues>-0.89507997 0.0238563754</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.0288815163</internalNodes>
          <leafValues>0.0636528209 -0.386123896</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.000304627116</internalNodes>
          <leafValues>0.0737805739 -0.303747386</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.161063105</internalNodes>
          <leafValues>0.0806979686 -0.341792881</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.356897056</internalNodes>
          <leafValues>0.584966302 -0.0463362336</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.001112047</internalNodes>
          <leafValues>0.243584141 -0.0987019837</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0905094296</internalNodes>
          <leafValues>-0.62716347 0.0381683521</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.0450416207</internalNodes>
          <leafValues>0.335428864 -0.0762418658</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.00297760963</internalNodes>
          <leafValues>-0.0581740886 0.381528974</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.00740279024</internalNodes>
          <leafValues>-0.269833952 0.0874223188</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.12226826</internalNodes>
          <leafValues>-0.452349871 0.0468372852</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.0423263311</internalNodes>
          <leafValues>0.152728379 -0.151915774</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.11483565</internalNodes>
          <leafValues>0.035863325 -0.70986408</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.0812480226</internalNodes>
          <leafValues>0.815544784 -0.031640552</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.00815747678</internalNodes>
          <leafValues>-0.422870159 0.0625772104</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.00221241545</internalNodes>
          <leafValues>-0.181001559 0.124778293</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.010184871</internalNodes>
          <leafValues>0.268238425 -0.0937692448</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.000303199427</internalNodes>
          <leafValues>-0.103700601 0.230882838</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0412655286</internalNodes>
          <leafValues>0.244037673 -0.0962162912</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0195507109</internalNodes>
          <leafValues>0.660822749 -0.0368600823</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.0923985019</internalNodes>
          <leafValues>-0.740540564 0.0370683149</leafValues></_>
        <_>
          <internalNodes>0 -1 611 -0.000450106105</internalNodes>
          <leafValues>0.213622823 -0.118679814</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.00260723149</internalNodes>
          <leafValues>0.331346601 -0.0699868575</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.000997152994</internalNodes>
          <leafValues>-0.0694216564 0.306546897</leafValues></_>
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
    <_><rects><_>9 7 6 3 -1.0</_><_>9 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 4 3 -1.0</_><_>10 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 3 15 -1.0</_><_>7 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 3 -1.0</_><_>6 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 5 -1.0</_><_>12 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 15 -1.0</_><_>2 5 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 6 6 -1.0</_><_>8 7 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 6 -1.0</_><_>0 2 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 12 -1.0</_><_>14 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 8 2 -1.0</_><_>6 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 6 7 -1.0</_><_>3 6 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 4 12 -1.0</_><_>0 0 2 6 2.0</_><_>2 6 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 1 -1.0</_><_>7 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 6 -1.0</_><_>12 3 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 12 9 -1.0</_><_>1 3 12 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 4 -1.0</_><_>3 7 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 12 -1.0</_><_>2 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 3 -1.0</_><_>6 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 4 -1.0</_><_>12 5 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 12 -1.0</_><_>7 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 6 6 -1.0</_><_>6 6 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 3 3 -1.0</_><_>9 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 1 8 -1.0</_><_>0 2 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 4 2 -1.0</_><_>2 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 4 11 -1.0</_><_>12 0 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 6 -1.0</_><_>5 10 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>8 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 1 3 -1.0</_><_>4 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 3 -1.0</_><_>4 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 10 -1.0</_><_>12 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 14 -1.0</_><_>2 1 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 8 3 -1.0</_><_>6 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 4 12 -1.0</_><_>2 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 12 9 -1.0</_><_>5 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 15 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 9 -1.0</_><_>0 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 3 -1.0</_><_>4 7 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 2 -1.0</_><_>8 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 2 15 -1.0</_><_>2 6 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 12 10 -1.0</_><_>0 1 6 5 2.0</_><_>6 6 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 1 -1.0</_><_>11 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 1 6 -1.0</_><_>2 5 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 9 -1.0</_><_>14 4 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 1 -1.0</_><_>11 9 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>5 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 3 3 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 8 -1.0</_><_>2 4 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 4 -1.0</_><_>4 7 1 2 2.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 3 -1.0</_><_>5 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 6 6 -1.0</_><_>4 12 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 6 1 3 -1.0</_><_>8 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 5 3 -1.0</_><_>5 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 3 -1.0</_><_>2 8 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 10 8 -1.0</_><_>2 3 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 6 6 -1.0</_><_>12 4 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 1 5 2 -1.0</_><_>8 1 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 12 10 -1.0</_><_>4 2 4 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 1 10 -1.0</_><_>0 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 3 12 -1.0</_><_>1 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 8 -1.0</_><_>15 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 2 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 9 -1.0</_><_>12 10 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 9 6 -1.0</_><_>5 10 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 3 -1.0</_><_>8 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 2 3 -1.0</_><_>10 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>6 6 4 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 12 -1.0</_><_>1 5 3 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 10 -1.0</_><_>14 2 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 9 -1.0</_><_>0 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 5 -1.0</_><_>13 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 3 -1.0</_><_>3 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 1 12 -1.0</_><_>8 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 4 -1.0</_><_>2 6 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 2 6 -1.0</_><_>12 4 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 1 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 6 -1.0</_><_>1 6 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 5 -1.0</_><_>5 4 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 7 -1.0</_><_>11 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 11 6 -1.0</_><_>2 11 11 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 6 -1.0</_><_>9 12 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 4 3 -1.0</_><_>7 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 4 -1.0</_><_>7 7 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 3 -1.0</_><_>2 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 5 -1.0</_><_>12 5 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 2 -1.0</_><_>6 7 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 3 6 -1.0</_><_>7 6 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 12 3 -1.0</_><_>3 8 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 10 6 -1.0</_><_>2 6 5 3 2.0</_><_>7 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 2 6 -1.0</_><_>3 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 1 6 -1.0</_><_>14 7 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 1 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 3 3 -1.0</_><_>10 8 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 4 4 -1.0</_><_>5 8 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 7 -1.0</_><_>0 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 5 15 -1.0</_><_>1 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 6 -1.0</_><_>12 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 12 -1.0</_><_>15 8 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 5 4 -1.0</_><_>1 0 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 9 -1.0</_><_>6 7 4 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 9 3 -1.0</_><_>7 7 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 4 -1.0</_><_>14 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 5 -1.0</_><_>0 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 4 2 -1.0</_><_>4 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 4 7 -1.0</_><_>12 4 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 6 12 -1.0</_><_>0 6 6 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 5 -1.0</_><_>3 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 2 5 -1.0</_><_>11 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 8 5 -1.0</_><_>2 6 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 5 3 -1.0</_><_>4 6 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 4 2 -1.0</_><_>8 7 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 1 9 -1.0</_><_>1 5 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 1 8 -1.0</_><_>0 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 4 -1.0</_><_>12 6 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 3 6 -1.0</_><_>9 12 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 2 -1.0</_><_>4 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 9 -1.0</_><_>0 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 12 -1.0</_><_>3 3 5 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 12 -1.0</_><_>13 6 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 4 1 -1.0</_><_>7 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 10 8 -1.0</_><_>1 5 5 4 2.0</_><_>6 9 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 5 15 -1.0</_><_>0 5 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 6 3 -1.0</_><_>4 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 13 -1.0</_><_>2 0 2 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 10 8 -1.0</_><_>6 7 5 4 2.0</_><_>11 11 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 8 -1.0</_><_>12 5 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 5 -1.0</_><_>3 7 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 10 -1.0</_><_>12 5 2 5 2.0</_><_>14 10 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 3 5 -1.0</_><_>11 8 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 5 2 -1.0</_><_>6 5 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 6 -1.0</_><_>0 3 1 3 2.0</_><_>1 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 2 -1.0</_><_>7 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 9 -1.0</_><_>10 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 5 -1.0</_><_>3 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 2 6 -1.0</_><_>12 5 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 4 -1.0</_><_>12 5 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 8 -1.0</_><_>14 7 1 4 2.0</_><_>15 11 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 4 3 -1.0</_><_>5 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 7 4 -1.0</_><_>3 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 11 2 4 -1.0</_><_>3 11 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 10 15 -1.0</_><_>0 6 10 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 2 -1.0</_><_>6 7 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 15 -1.0</_><_>12 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 6 -1.0</_><_>0 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 3 -1.0</_><_>6 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 5 -1.0</_><_>14 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 5 2 6 -1.0</_><_>9 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 9 -1.0</_><_>1 9 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 14 4 -1.0</_><_>2 8 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 9 -1.0</_><_>3 5 5 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 3 3 -1.0</_><_>5 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 2 8 -1.0</_><_>1 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 3 -1.0</_><_>5 8 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 6 3 -1.0</_><_>6 6 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 6 8 -1.0</_><_>12 1 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 6 -1.0</_><_>8 11 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 3 3 -1.0</_><_>4 8 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 3 -1.0</_><_>3 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 2 3 -1.0</_><_>4 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 1 2 -1.0</_><_>3 6 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 4 3 -1.0</_><_>0 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 2 -1.0</_><_>7 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 10 -1.0</_><_>14 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 7 3 5 -1.0</_><_>11 7 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 8 -1.0</_><_>15 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 6 -1.0</_><_>13 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 9 1 4 -1.0</_><_>0 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 8 4 -1.0</_><_>5 2 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 10 10 -1.0</_><_>3 0 5 5 2.0</_><_>8 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 10 8 -1.0</_><_>3 7 5 4 2.0</_><_>8 11 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 9 3 -1.0</_><_>7 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 6 2 -1.0</_><_>5 5 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 3 3 -1.0</_><_>0 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 9 6 -1.0</_><_>2 9 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 6 -1.0</_><_>5 7 5 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 6 4 -1.0</_><_>6 8 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 3 -1.0</_><_>7 1 9 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 10 -1.0</_><_>12 5 2 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 6 5 -1.0</_><_>9 10 3 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 3 -1.0</_><_>13 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 2 6 -1.0</_><_>11 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 2 2 -1.0</_><_>10 0 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 9 -1.0</_><_>1 3 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 4 12 -1.0</_><_>3 8 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 9 3 6 -1.0</_><_>14 11 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 14 -1.0</_><_>2 0 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 7 6 -1.0</_><_>9 2 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 6 -1.0</_><_>13 6 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 4 3 -1.0</_><_>1 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 4 -1.0</_><_>0 5 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 1 8 -1.0</_><_>8 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 6 -1.0</_><_>14 8 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 3 6 -1.0</_><_>11 6 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 15 -1.0</_><_>7 6 1 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 3 3 -1.0</_><_>5 6 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 8 -1.0</_><_>14 7 1 4 2.0</_><_>15 11 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 14 11 2 -1.0</_><_>4 14 11 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 6 -1.0</_><_>7 8 3 3 2.0</_><_>10 11 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 9 -1.0</_><_>2 7 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 12 -1.0</_><_>2 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 6 9 -1.0</_><_>8 7 2 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 2 9 -1.0</_><_>0 5 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 12 8 -1.0</_><_>4 6 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 2 6 -1.0</_><_>13 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 2 6 -1.0</_><_>5 4 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 8 -1.0</_><_>0 1 2 4 2.0</_><_>2 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 9 -1.0</_><_>12 1 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 6 1 -1.0</_><_>10 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 2 -1.0</_><_>3 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 8 4 1 -1.0</_><_>8 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 1 8 -1.0</_><_>14 1 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 1 3 -1.0</_><_>12 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 3 3 9 -1.0</_><_>6 6 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 5 4 3 -1.0</_><_>5 6 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 5 6 -1.0</_><_>5 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 6 -1.0</_><_>0 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 6 -1.0</_><_>4 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 12 4 -1.0</_><_>3 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 9 3 -1.0</_><_>9 8 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 15 3 -1.0</_><_>5 8 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 4 -1.0</_><_>6 6 5 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 5 2 -1.0</_><_>6 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 9 3 -1.0</_><_>5 6 3 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 3 -1.0</_><_>7 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 2 8 -1.0</_><_>3 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 14 8 -1.0</_><_>0 6 7 4 2.0</_><_>7 10 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 3 6 -1.0</_><_>7 9 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 6 -1.0</_><_>3 8 5 3 2.0</_><_>8 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 8 -1.0</_><_>0 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 1 15 -1.0</_><_>4 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 14 8 2 -1.0</_><_>0 14 4 1 2.0</_><_>4 15 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 6 -1.0</_><_>13 2 1 3 2.0</_><_>14 5 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 3 -1.0</_><_>11 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 10 -1.0</_><_>0 5 2 5 2.0</_><_>2 10 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 10 -1.0</_><_>0 5 2 5 2.0</_><_>2 10 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 10 5 6 -1.0</_><_>5 10 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 11 4 4 -1.0</_><_>7 11 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 15 5 -1.0</_><_>6 6 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 14 -1.0</_><_>1 0 1 7 2.0</_><_>2 7 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 12 3 -1.0</_><_>6 5 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 11 4 -1.0</_><_>3 0 11 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 5 3 3 -1.0</_><_>11 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 12 -1.0</_><_>2 5 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 9 1 -1.0</_><_>6 8 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 1 2 7 -1.0</_><_>11 1 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 9 -1.0</_><_>8 7 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 4 12 8 -1.0</_><_>8 4 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 6 -1.0</_><_>15 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 1 2 -1.0</_><_>11 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 11 -1.0</_><_>5 5 5 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 3 1 4 -1.0</_><_>15 3 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 3 6 -1.0</_><_>11 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 9 6 -1.0</_><_>9 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 5 10 -1.0</_><_>6 6 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 12 -1.0</_><_>6 4 3 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 2 9 -1.0</_><_>1 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 6 6 7 -1.0</_><_>7 6 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 3 -1.0</_><_>2 4 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 2 -1.0</_><_>0 1 7 1 2.0</_><_>7 2 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 3 3 -1.0</_><_>2 11 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 7 -1.0</_><_>14 4 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 0 10 12 -1.0</_><_>4 0 5 6 2.0</_><_>9 6 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 7 9 -1.0</_><_>0 7 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 8 10 -1.0</_><_>0 0 4 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 14 2 2 -1.0</_><_>14 14 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 1 2 -1.0</_><_>0 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 3 3 -1.0</_><_>2 6 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 3 6 -1.0</_><_>2 3 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 6 11 -1.0</_><_>12 3 2 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 6 3 -1.0</_><_>9 7 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 9 10 -1.0</_><_>4 3 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 14 7 2 -1.0</_><_>3 14 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 15 15 -1.0</_><_>5 6 5 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 3 -1.0</_><_>8 7 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 9 -1.0</_><_>12 5 2 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 6 2 -1.0</_><_>7 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 12 -1.0</_><_>2 6 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 3 -1.0</_><_>9 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 2 1 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 6 -1.0</_><_>14 5 1 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 3 3 -1.0</_><_>2 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 4 -1.0</_><_>7 6 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 6 -1.0</_><_>1 4 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 5 6 -1.0</_><_>9 11 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 0 3 15 -1.0</_><_>12 5 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 12 8 -1.0</_><_>4 7 6 4 2.0</_><_>10 11 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 12 -1.0</_><_>2 1 2 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 14 10 -1.0</_><_>0 2 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 2 6 7 -1.0</_><_>12 2 2 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 10 5 -1.0</_><_>0 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 11 -1.0</_><_>9 1 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 6 2 -1.0</_><_>0 8 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 6 9 -1.0</_><_>6 6 2 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 3 -1.0</_><_>5 8 2 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 9 -1.0</_><_>13 5 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 1 6 -1.0</_><_>13 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 6 9 -1.0</_><_>0 6 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 2 3 9 -1.0</_><_>1 5 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 12 -1.0</_><_>0 7 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 3 -1.0</_><_>2 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 6 8 -1.0</_><_>12 0 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 2 2 -1.0</_><_>10 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 1 3 -1.0</_><_>2 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 4 -1.0</_><_>13 0 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 8 -1.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 8 1 8 -1.0</_><_>15 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 15 6 -1.0</_><_>5 5 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 8 1 -1.0</_><_>7 6 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 10 8 -1.0</_><_>6 8 10 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 2 6 -1.0</_><_>12 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 6 2 -1.0</_><_>7 8 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 3 7 -1.0</_><_>2 7 1 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 5 8 5 -1.0</_><_>7 5 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 9 13 -1.0</_><_>3 0 3 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 2 6 14 -1.0</_><_>7 2 2 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 16 10 -1.0</_><_>0 3 8 5 2.0</_><_>8 8 8 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 12 10 -1.0</_><_>3 2 6 5 2.0</_><_>9 7 6 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 9 -1.0</_><_>14 1 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 4 12 -1.0</_><_>0 5 4 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 1 6 -1.0</_><_>7 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 3 3 -1.0</_><_>7 7 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 2 8 6 -1.0</_><_>6 4 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 11 10 -1.0</_><_>2 6 11 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 1 6 6 -1.0</_><_>4 1 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 6 3 3 -1.0</_><_>7 7 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 9 6 -1.0</_><_>5 11 9 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 12 8 4 -1.0</_><_>3 12 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 3 3 12 -1.0</_><_>9 7 1 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 3 13 -1.0</_><_>8 0 1 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 3 12 -1.0</_><_>8 2 1 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 5 6 -1.0</_><_>7 10 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 3 3 -1.0</_><_>6 9 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 3 6 -1.0</_><_>6 11 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 7 4 -1.0</_><_>5 8 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 6 3 -1.0</_><_>0 2 6 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 3 -1.0</_><_>13 1 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 10 -1.0</_><_>2 4 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 4 9 -1.0</_><_>0 8 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 2 8 -1.0</_><_>1 0 1 4 2.0</_><_>2 4 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 2 8 -1.0</_><_>11 2 1 4 2.0</_><_>12 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 2 3 -1.0</_><_>12 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 7 5 2 -1.0</_><_>11 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 2 8 -1.0</_><_>14 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 10 4 -1.0</_><_>2 7 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 15 7 -1.0</_><_>6 3 5 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 14 12 -1.0</_><_>2 6 14 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 9 2 -1.0</_><_>6 7 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 10 -1.0</_><_>14 0 1 5 2.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 4 8 -1.0</_><_>0 4 2 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 12 12 -1.0</_><_>2 2 6 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 10 6 -1.0</_><_>1 9 5 3 2.0</_><_>6 12 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 12 3 -1.0</_><_>5 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 8 -1.0</_><_>13 4 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 2 2 -1.0</_><_>3 6 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 4 9 -1.0</_><_>12 5 4 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 12 3 -1.0</_><_>6 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 10 -1.0</_><_>0 4 1 5 2.0</_><_>1 9 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 10 -1.0</_><_>15 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 8 4 -1.0</_><_>3 9 8 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 2 1 10 -1.0</_><_>15 2 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 9 8 -1.0</_><_>6 0 3 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 12 11 -1.0</_><_>4 5 4 11 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 12 12 4 -1.0</_><_>0 12 12 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 15 3 -1.0</_><_>6 7 5 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 2 4 -1.0</_><_>11 6 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 5 1 10 -1.0</_><_>15 5 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 2 10 -1.0</_><_>0 1 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 5 6 -1.0</_><_>5 0 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 6 -1.0</_><_>0 8 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 6 -1.0</_><_>2 6 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 1 6 -1.0</_><_>14 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 6 -1.0</_><_>13 7 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 6 1 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 3 6 -1.0</_><_>3 9 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 3 -1.0</_><_>3 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 12 4 2 -1.0</_><_>5 12 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 4 3 -1.0</_><_>6 7 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 5 -1.0</_><_>12 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 6 4 4 -1.0</_><_>11 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 2 1 -1.0</_><_>7 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 4 -1.0</_><_>0 3 1 2 2.0</_><_>1 5 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 10 7 6 -1.0</_><_>8 10 7 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 2 2 -1.0</_><_>5 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 2 9 -1.0</_><_>1 4 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 4 3 -1.0</_><_>3 9 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 7 3 -1.0</_><_>4 6 7 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 6 15 -1.0</_><_>7 6 2 5 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 15 6 -1.0</_><_>5 4 5 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 6 6 -1.0</_><_>5 2 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 6 5 -1.0</_><_>2 4 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 8 4 6 -1.0</_><_>7 10 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 3 4 -1.0</_><_>4 9 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 8 10 8 -1.0</_><_>3 8 5 4 2.0</_><_>8 12 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 1 15 -1.0</_><_>12 6 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 3 6 -1.0</_><_>1 5 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 11 10 2 -1.0</_><_>0 11 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 1 9 -1.0</_><_>13 3 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 6 4 -1.0</_><_>11 3 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 9 6 -1.0</_><_>10 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 14 4 -1.0</_><_>0 1 7 2 2.0</_><_>7 3 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 14 2 -1.0</_><_>2 10 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 3 6 -1.0</_><_>2 8 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 10 3 -1.0</_><_>4 8 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 4 2 8 -1.0</_><_>14 4 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 10 4 -1.0</_><_>4 1 10 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 10 6 -1.0</_><_>5 9 10 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 1 3 -1.0</_><_>10 9 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 8 3 -1.0</_><_>2 7 4 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 6 2 7 -1.0</_><_>1 6 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 6 12 3 -1.0</_><_>6 7 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 9 7 6 -1.0</_><_>1 11 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 5 6 6 -1.0</_><_>12 5 2 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 5 -1.0</_><_>0 4 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 4 4 3 -1.0</_><_>8 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 7 9 3 -1.0</_><_>7 7 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 1 15 -1.0</_><_>3 5 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 0 2 12 -1.0</_><_>14 4 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 0 3 8 -1.0</_><_>13 0 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 2 -1.0</_><_>10 9 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 2 -1.0</_><_>12 5 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 1 9 -1.0</_><_>0 6 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 2 6 -1.0</_><_>14 6 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 7 1 9 -1.0</_><_>15 10 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 3 2 -1.0</_><_>4 9 3 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 6 -1.0</_><_>3 5 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 10 10 -1.0</_><_>3 3 5 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 1 2 -1.0</_><_>5 8 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 7 12 3 -1.0</_><_>5 8 4 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 2 2 8 -1.0</_><_>14 2 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 2 12 -1.0</_><_>3 1 1 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 6 10 6 -1.0</_><_>3 6 5 3 2.0</_><_>8 9 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 9 3 2 -1.0</_><_>3 9 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 1 8 -1.0</_><_>0 8 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 2 10 -1.0</_><_>10 6 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 2 3 9 -1.0</_><_>9 2 1 9 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 3 3 -1.0</_><_>8 5 1 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 4 2 6 -1.0</_><_>2 4 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 5 2 6 -1.0</_><_>2 7 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 9 -1.0</_><_>15 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 2 3 -1.0</_><_>13 7 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 7 -1.0</_><_>10 0 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 6 -1.0</_><_>15 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 1 9 6 -1.0</_><_>7 1 3 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 7 2 8 -1.0</_><_>14 7 1 4 2.0</_><_>15 11 1 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 9 6 -1.0</_><_>3 4 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 4 12 8 -1.0</_><_>7 4 4 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 6 1 6 -1.0</_><_>14 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 6 1 6 -1.0</_><_>15 8 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 16 8 -1.0</_><_>0 8 16 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 3 9 -1.0</_><_>1 8 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 2 12 -1.0</_><_>0 8 2 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 4 8 12 -1.0</_><_>7 4 4 6 2.0</_><_>11 10 4 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 10 -1.0</_><_>3 5 1 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 5 6 -1.0</_><_>6 2 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 4 2 -1.0</_><_>8 9 2 1 2.0</_><_>10 10 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 8 2 7 -1.0</_><_>11 8 1 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 3 14 -1.0</_><_>7 1 1 14 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 2 3 -1.0</_><_>7 8 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 1 9 4 -1.0</_><_>5 1 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 11 3 2 -1.0</_><_>2 11 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 4 12 12 -1.0</_><_>4 4 4 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 6 3 6 -1.0</_><_>12 8 3 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 9 -1.0</_><_>15 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 3 15 -1.0</_><_>13 6 3 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 10 15 5 -1.0</_><_>5 10 5 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 8 8 4 -1.0</_><_>5 8 4 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 1 3 -1.0</_><_>0 6 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 9 6 -1.0</_><_>9 11 3 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 9 7 -1.0</_><_>10 0 3 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 0 4 11 -1.0</_><_>10 0 2 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 10 3 4 -1.0</_><_>4 10 3 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 10 2 6 -1.0</_><_>13 10 2 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 3 2 3 -1.0</_><_>2 4 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 1 10 -1.0</_><_>0 0 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 4 1 9 -1.0</_><_>15 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 2 -1.0</_><_>3 5 10 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 1 4 10 -1.0</_><_>7 1 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 3 6 -1.0</_><_>6 3 1 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 4 9 3 -1.0</_><_>8 4 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 9 9 2 -1.0</_><_>4 9 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 2 4 -1.0</_><_>0 3 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 9 4 -1.0</_><_>1 5 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 8 -1.0</_><_>3 3 6 4 2.0</_><_>9 7 6 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 7 2 1 -1.0</_><_>8 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 5 10 11 -1.0</_><_>4 5 5 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 6 2 -1.0</_><_>3 2 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 10 2 -1.0</_><_>0 7 5 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 0 2 10 -1.0</_><_>2 0 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 6 7 -1.0</_><_>3 7 3 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 2 2 11 -1.0</_><_>13 2 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 1 2 10 -1.0</_><_>9 1 1 5 2.0</_><_>10 6 1 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 13 5 3 -1.0</_><_>7 14 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 6 5 -1.0</_><_>2 5 2 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 6 3 8 -1.0</_><_>13 6 3 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 7 3 2 -1.0</_><_>4 7 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 6 6 -1.0</_><_>2 9 2 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 1 1 12 -1.0</_><_>0 5 1 4 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 4 10 -1.0</_><_>12 1 2 5 2.0</_><_>14 6 2 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 2 10 11 -1.0</_><_>3 2 5 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 9 3 -1.0</_><_>7 8 3 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 2 2 9 -1.0</_><_>0 2 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 9 4 -1.0</_><_>2 8 9 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 4 3 3 -1.0</_><_>12 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 6 -1.0</_><_>11 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 4 1 -1.0</_><_>4 8 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 4 2 -1.0</_><_>6 8 4 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 2 -1.0</_><_>12 7 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 10 5 -1.0</_><_>3 5 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 5 3 -1.0</_><_>6 7 5 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 4 3 8 -1.0</_><_>14 4 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 4 4 -1.0</_><_>12 5 2 2 2.0</_><_>14 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 6 6 -1.0</_><_>9 11 6 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 9 10 6 -1.0</_><_>6 11 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 1 6 -1.0</_><_>9 6 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 7 2 1 -1.0</_><_>9 7 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 6 6 8 -1.0</_><_>8 6 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 5 2 2 -1.0</_><_>13 5 2 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 7 9 -1.0</_><_>7 3 7 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 6 8 -1.0</_><_>9 0 2 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 4 6 6 -1.0</_><_>9 4 3 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 2 -1.0</_><_>1 1 7 1 2.0</_><_>8 2 7 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 4 12 -1.0</_><_>11 4 2 6 2.0</_><_>13 10 2 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 4 4 -1.0</_><_>9 9 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 13 2 -1.0</_><_>1 4 13 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 0 6 12 -1.0</_><_>2 4 2 4 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 7 4 2 -1.0</_><_>2 7 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 10 10 -1.0</_><_>0 5 5 5 2.0</_><_>5 10 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 1 3 6 -1.0</_><_>11 3 1 2 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 15 -1.0</_><_>14 1 1 15 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 8 6 -1.0</_><_>6 2 8 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 3 3 -1.0</_><_>1 5 3 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 13 14 2 -1.0</_><_>0 13 14 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 3 10 12 -1.0</_><_>5 3 5 6 2.0</_><_>10 9 5 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 2 3 9 -1.0</_><_>13 5 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 3 2 6 -1.0</_><_>1 3 1 3 2.0</_><_>2 6 1 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 3 8 -1.0</_><_>1 6 1 8 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 1 4 12 -1.0</_><_>3 1 2 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 6 2 8 -1.0</_><_>0 6 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 1 9 -1.0</_><_>6 7 1 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 6 2 -1.0</_><_>2 10 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 3 12 6 -1.0</_><_>7 3 4 6 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 8 10 6 -1.0</_><_>6 8 5 3 2.0</_><_>11 11 5 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 1 2 8 -1.0</_><_>13 1 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 5 10 10 -1.0</_><_>0 5 5 5 2.0</_><_>5 10 5 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 5 15 3 -1.0</_><_>6 6 5 1 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 1 2 4 -1.0</_><_>6 1 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 7 4 3 -1.0</_><_>7 8 4 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 4 2 2 -1.0</_><_>6 4 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 0 4 14 -1.0</_><_>8 0 2 7 2.0</_><_>10 7 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 0 9 15 -1.0</_><_>9 0 3 15 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 4 5 6 -1.0</_><_>11 6 5 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 6 7 6 -1.0</_><_>9 8 7 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 7 6 9 -1.0</_><_>6 10 6 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 9 2 -1.0</_><_>3 13 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 2 8 -1.0</_><_>0 7 1 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 7 5 2 -1.0</_><_>5 7 5 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 15 6 1 -1.0</_><_>3 15 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 5 3 9 -1.0</_><_>13 8 1 3 9.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 13 12 1 -1.0</_><_>2 13 6 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 10 14 2 -1.0</_><_>2 10 7 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 11 3 5 -1.0</_><_>10 11 1 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 5 2 11 -1.0</_><_>3 5 1 11 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 9 2 2 -1.0</_><_>11 9 2 1 2.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
