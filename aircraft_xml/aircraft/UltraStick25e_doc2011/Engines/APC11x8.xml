<?xml version='1.0' encoding='UTF-8'?>
<propeller name="APC11x8" version="1.1">
  <!-- Ixx = 0.00012991 kg m^2: r765 AC.Prop.Jmp, motor + propeller ('from experimental measurement') -->
  <ixx unit="SLUG*FT2">9.58166974916266e-05</ixx>
  <!-- diameter = 2 R = 0.3556 m: doc2011 Prop.Radius; in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <diameter unit="FT">1.1666666666666667</diameter>
  <numblades>2</numblades>
  <gearratio>1</gearratio>
  <table name="C_THRUST" type="internal">
    <!-- doc2011 J/CT 1x11 (= r765 commented 'APC 11 x 8'); as published; JSBSim holds the end values, so J is saturated to [0, 1] -->
    <tableData>
         0 0.0947
       0.1 0.1
       0.2 0.0974
       0.3 0.088
       0.4 0.0763
       0.5 0.0632
       0.6 0.0461
       0.7 0.0301
       0.8 0.00789
       0.9 -0.0171
         1 -0.0382
</tableData>
  </table>
  <table name="C_POWER" type="internal">
    <!-- doc2011 J/CP 1x11 (= r765 commented 'APC 11 x 8'); as published; JSBSim holds the end values, so J is saturated to [0, 1] -->
    <tableData>
         0 0.0447
       0.1 0.0476
       0.2 0.0494
       0.3 0.05
       0.4 0.0494
       0.5 0.0482
       0.6 0.0424
       0.7 0.0318
       0.8 0.0176
       0.9 0.0047
         1 -0.01
</tableData>
  </table>
</propeller>
