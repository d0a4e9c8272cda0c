<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_wind_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 1.43321e-16 rad, h 100 m, max residual 3.8e-12; plus a steady wind of 3 m/s -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">61.32665111234697</ubody>
  <vbody unit="FT/SEC">8.061917346653217</vbody>
  <wbody unit="FT/SEC">3.3951089836125354</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0018937653014916703</phi>
  <theta unit="RAD">0.05505632200057293</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">2.1464657712871647e-21</p>
  <q unit="RAD/SEC">-8.90777615880348e-22</q>
  <r unit="RAD/SEC">-2.8861964860767987e-21</r>
</initialize>
