<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_turbulence_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 1.59245e-17 rad, h 100 m, max residual 1.5e-10 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650256</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.0691810124104286</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653063024235</phi>
  <theta unit="RAD">0.05505632200061709</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-9.311273410111056e-22</p>
  <q unit="RAD/SEC">-6.183516244949615e-22</q>
  <r unit="RAD/SEC">2.512027250921779e-21</r>
</initialize>
