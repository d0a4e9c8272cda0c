<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_wind_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -1.17703e-17 rad, h 100 m, max residual 5.9e-12; plus a steady wind of 3 m/s -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">80.83432572054716</ubody>
  <vbody unit="FT/SEC">8.062408335760098</vbody>
  <wbody unit="FT/SEC">6.619585024402519</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0002421647560189925</phi>
  <theta unit="RAD">0.08168445031037269</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">8.875442569394855e-22</p>
  <q unit="RAD/SEC">1.1027002539616195e-21</q>
  <r unit="RAD/SEC">1.1998461833308649e-21</r>
</initialize>
