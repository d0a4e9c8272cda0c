<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_cruise_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 5.17547e-16 rad, h 100 m, max residual 8.7e-11 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.68976780650276</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.0691810124067085</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653063284346</phi>
  <theta unit="RAD">0.055056322000550835</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">3.620933063143371e-22</p>
  <q unit="RAD/SEC">3.611838226351432e-22</q>
  <r unit="RAD/SEC">-8.155276327522993e-22</r>
</initialize>
