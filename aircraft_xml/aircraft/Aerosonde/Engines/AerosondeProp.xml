<?xml version='1.0' encoding='UTF-8'?>
<propeller name="AerosondeProp" version="1.1">
  <!-- Ixx = 0.002 kg m^2: AS Jprop -->
  <!-- + 0.0001 kg m^2 turning with it: AS Jeng (on the propeller shaft) -->
  <ixx unit="SLUG*FT2">0.0015488804921285184</ixx>
  <!-- diameter = 2 R = 0.508 m: AS Rprop; in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <diameter unit="FT">1.6666666666666665</diameter>
  <numblades>2</numblades>
  <gearratio>1</gearratio>
  <table name="C_THRUST" type="internal">
    <!-- AS CT vs J; as published; JSBSim holds the end values, so J is saturated to [-1, 2] -->
    <tableData>
        -1 0.0492
         0 0.0286
       0.1 0.0266
       0.2 0.0232
       0.3 0.0343
      0.35 0.034
       0.4 0.0372
      0.45 0.0314
       0.5 0.0254
       0.6 0.0117
       0.7 -0.005
       0.8 -0.0156
       0.9 -0.0203
         1 -0.0295
       1.2 -0.04
         2 -0.1115
</tableData>
  </table>
  <table name="C_POWER" type="internal">
    <!-- AS CP vs J; as published; JSBSim holds the end values, so J is saturated to [-1, 2] -->
    <tableData>
        -1 0.0199
         0 0.0207
       0.1 0.0191
       0.2 0.0169
       0.3 0.0217
      0.35 0.0223
       0.4 0.0254
      0.45 0.0235
       0.5 0.0212
       0.6 0.0146
       0.7 0.0038
       0.8 -0.005
       0.9 -0.0097
         1 -0.018
       1.2 -0.0273
         2 -0.0737
</tableData>
  </table>
</propeller>
