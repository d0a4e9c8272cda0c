<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_aileron_doublet_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 1.11472e-16 rad, h 100 m, max residual 7.9e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650274</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.0691810124070726</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653015068461</phi>
  <theta unit="RAD">0.055056322000557635</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-1.603335733221353e-21</p>
  <q unit="RAD/SEC">-1.2664808825297826e-22</q>
  <r unit="RAD/SEC">1.6294508517469903e-21</r>
</initialize>
