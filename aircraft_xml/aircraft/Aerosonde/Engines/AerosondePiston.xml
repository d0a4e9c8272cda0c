<?xml version='1.0' encoding='UTF-8'?>
<electric_engine name="AerosondePiston">
  <!-- a shaft-power source for the table engine AerosondePiston (Systems/engine.xml writes the power fraction); rated at 2 x the largest table power (1429.42 W: AS Power (rows RPM, columns MAP)) -->
  <power unit="WATTS">2858.84</power>
</electric_engine>
