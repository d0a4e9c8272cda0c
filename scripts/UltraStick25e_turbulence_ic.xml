<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_turbulence_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 8.75848e-17 rad, h 100 m, max residual 3.8e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650267</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.0691810124081913</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653014893649</phi>
  <theta unit="RAD">0.055056322000577425</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-2.4597559873653914e-21</p>
  <q unit="RAD/SEC">1.5041061962851058e-21</q>
  <r unit="RAD/SEC">2.5548251265666803e-21</r>
</initialize>
