<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_rudder_doublet_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma -2.70717e-17 rad, h 210 m, max residual 8.2e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">65.27447105025838</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.693847607532447</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045631944</phi>
  <theta unit="RAD">0.10219200025394663</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">2.4065134861905646e-21</p>
  <q unit="RAD/SEC">-1.8731459746278357e-26</q>
  <r unit="RAD/SEC">-2.2905409626118387e-22</r>
</initialize>
