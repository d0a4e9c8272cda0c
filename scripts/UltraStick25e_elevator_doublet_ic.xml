<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_elevator_doublet_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 7.96226e-17 rad, h 100 m, max residual 4.1e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.689767806502736</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.069181012407254</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653015037176</phi>
  <theta unit="RAD">0.055056322000560515</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">1.0005622568653747e-21</p>
  <q unit="RAD/SEC">2.6417231681303145e-22</q>
  <r unit="RAD/SEC">2.268142389344425e-22</r>
</initialize>
