<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_elevator_doublet_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma -2.70717e-17 rad, h 210 m, max residual 9.1e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">65.2744710502585</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.6938476075313</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045632329</phi>
  <theta unit="RAD">0.10219200025392917</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">-6.303849214790296e-21</p>
  <q unit="RAD/SEC">2.3299538326002134e-25</q>
  <r unit="RAD/SEC">-2.306743648571684e-22</r>
</initialize>
