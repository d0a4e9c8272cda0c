<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_elevator_doublet_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 1.43321e-16 rad, h 100 m, max residual 9.4e-11 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650274</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.069181012407094</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653063232534</phi>
  <theta unit="RAD">0.05505632200055736</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">1.9018217862935392e-22</p>
  <q unit="RAD/SEC">8.763163794995238e-22</q>
  <r unit="RAD/SEC">-1.979528418997593e-21</r>
</initialize>
