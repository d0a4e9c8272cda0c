<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_rudder_doublet_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 7.16603e-17 rad, h 100 m, max residual 1.5e-10 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650265</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.069181012408652</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653063098234</phi>
  <theta unit="RAD">0.055056322000585155</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-4.0839975151009453e-22</p>
  <q unit="RAD/SEC">-7.3015998658493945e-22</q>
  <r unit="RAD/SEC">-8.36509131316299e-22</r>
</initialize>
