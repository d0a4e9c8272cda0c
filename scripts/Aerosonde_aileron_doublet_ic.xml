<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_aileron_doublet_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma 1.35358e-17 rad, h 210 m, max residual 1.6e-13 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">65.27447105025857</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.693847607530784</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045632467</phi>
  <theta unit="RAD">0.10219200025392118</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">-6.7086863268254485e-21</p>
  <q unit="RAD/SEC">1.969806300729886e-25</q>
  <r unit="RAD/SEC">1.6907396152917925e-22</r>
</initialize>
