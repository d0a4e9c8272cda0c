<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_cruise_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma 1.89502e-16 rad, h 210 m, max residual 2.5e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">65.27447105025857</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.693847607530756</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045632492</phi>
  <theta unit="RAD">0.1021920002539209</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">5.45039954836455e-21</p>
  <q unit="RAD/SEC">2.3318205679582513e-25</q>
  <r unit="RAD/SEC">5.1612153037580846e-23</r>
</initialize>
