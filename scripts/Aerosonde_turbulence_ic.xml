<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_turbulence_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma 1.21823e-16 rad, h 210 m, max residual 6.2e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">65.27447105025828</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.693847607533468</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045631641</phi>
  <theta unit="RAD">0.10219200025396238</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">6.706338510369575e-21</p>
  <q unit="RAD/SEC">-3.7011976594424623e-25</q>
  <r unit="RAD/SEC">-3.3060490962862043e-22</r>
</initialize>
