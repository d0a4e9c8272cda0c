<?xml version='1.0' encoding='UTF-8'?>
<initialize name="script_start">
  <!-- start of the CLI scripts: the UMN 2014 setup initial values with the motor stopped (0 rpm); not a trim -->
  <!-- setup VelocitiesIni(1) for UltraStick25e -->
  <ubody unit="M/SEC">17</ubody>
  <!-- setup VelocitiesIni(2) -->
  <vbody unit="M/SEC">0</vbody>
  <!-- setup VelocitiesIni(3) -->
  <wbody unit="M/SEC">0.369</wbody>
  <!-- setup LLIni(1) = 44.7258357 deg -->
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <!-- setup LLIni(2) = -93.07501316 deg -->
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <!-- setup InertialIni Ze = -100 m -->
  <altitude unit="M">100</altitude>
  <!-- setup AttitudeIni(1) -->
  <phi unit="RAD">0</phi>
  <!-- setup AttitudeIni(2) -->
  <theta unit="RAD">0.0217</theta>
  <!-- setup 2014 AttitudeIni(3) = 155 deg -->
  <psi unit="RAD">2.705260340591211</psi>
</initialize>
