<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_wind_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma 1.05933e-16 rad, h 100 m, max residual 2.0e-12; plus a steady wind of 3 m/s -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">80.83432572054708</ubody>
  <vbody unit="FT/SEC">8.062408335760102</vbody>
  <wbody unit="FT/SEC">6.6195850244033005</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.00024216475600735717</phi>
  <theta unit="RAD">0.08168445031038377</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">1.7579908795137557e-21</p>
  <q unit="RAD/SEC">-1.3261737549988136e-22</q>
  <r unit="RAD/SEC">-3.3103626768304197e-21</r>
</initialize>
