<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_cruise_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 3.42377e-16 rad, h 100 m, max residual 3.6e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650274</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.069181012407047</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653015069723</phi>
  <theta unit="RAD">0.055056322000557156</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-6.19444706282465e-23</p>
  <q unit="RAD/SEC">7.085379292230585e-22</q>
  <r unit="RAD/SEC">-2.599507258945729e-21</r>
</initialize>
