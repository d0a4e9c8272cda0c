<?xml version='1.0' encoding='UTF-8'?>
<initialize name="script_start">
  <!-- start of the CLI scripts: the UMN 2014 setup initial values with the motor stopped (0 rpm); not a trim -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <!-- u = 17 m/s: setup VelocitiesIni(1) for UltraStick25e -->
  <ubody unit="FT/SEC">55.77427821522309</ubody>
  <!-- v = 0 m/s: setup VelocitiesIni(2) -->
  <vbody unit="FT/SEC">0</vbody>
  <!-- w = 0.369 m/s: setup VelocitiesIni(3) -->
  <wbody unit="FT/SEC">1.2106299212598424</wbody>
  <!-- latitude = 0.7806130936710227 rad: setup LLIni(1) = 44.7258357 deg -->
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <!-- longitude = -1.6244654309790518 rad: setup LLIni(2) = -93.07501316 deg -->
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <!-- altitude = 100 m: setup InertialIni Ze = -100 m -->
  <altitude unit="FT">328.0839895013123</altitude>
  <!-- phi = 0 rad: setup AttitudeIni(1) -->
  <phi unit="RAD">0</phi>
  <!-- theta = 0.0217 rad: setup AttitudeIni(2) -->
  <theta unit="RAD">0.0217</theta>
  <!-- psi = 2.705260340591211 rad: setup 2014 AttitudeIni(3) = 155 deg -->
  <psi unit="RAD">2.705260340591211</psi>
</initialize>
