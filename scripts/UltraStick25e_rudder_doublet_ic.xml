<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_rudder_doublet_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma -3.34415e-16 rad, h 100 m, max residual 2.6e-11 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650271</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.0691810124077574</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653014949153</phi>
  <theta unit="RAD">0.05505632200056954</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-1.5487783337489157e-21</p>
  <q unit="RAD/SEC">-7.933236413320796e-23</q>
  <r unit="RAD/SEC">3.066614633952186e-21</r>
</initialize>
