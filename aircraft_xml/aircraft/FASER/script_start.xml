<?xml version='1.0' encoding='UTF-8'?>
<initialize name="script_start">
  <!-- start of the CLI scripts and the default uavtools trim airspeed: the UMN setup initial values for FASER with the motor stopped (0 rpm); not a trim -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <!-- u = 23 m/s: setup VelocitiesIni(1) = 23 m/s for FASER (the trim target V_s) -->
  <ubody unit="FT/SEC">75.45931758530183</ubody>
  <!-- v = 0 m/s: setup VelocitiesIni(2) -->
  <vbody unit="FT/SEC">0</vbody>
  <!-- w = 0 m/s: project: 0 (setup has 0.369, the Ultra Stick value) so that the IC airspeed, the default trim V_s, is the UMN target 23 m/s -->
  <wbody unit="FT/SEC">0</wbody>
  <!-- latitude = 0.7806130936710227 rad: setup LLIni(1) = 44.7258357 deg -->
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <!-- longitude = -1.6244654309790518 rad: setup LLIni(2) = -93.07501316 deg -->
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <!-- altitude = 100 m: setup InertialIni Ze = -100 m -->
  <altitude unit="FT">328.0839895013123</altitude>
  <!-- phi = 0 rad: setup AttitudeIni(1) -->
  <phi unit="RAD">0</phi>
  <!-- theta = 0 rad: project: level attitude at the IC -->
  <theta unit="RAD">0</theta>
  <!-- psi = 2.705260340591211 rad: setup 2014 AttitudeIni(3) = 155 deg -->
  <psi unit="RAD">2.705260340591211</psi>
</initialize>
