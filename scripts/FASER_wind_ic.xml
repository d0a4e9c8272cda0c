<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_wind_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -4.70812e-17 rad, h 100 m, max residual 4.1e-12; plus a steady wind of 3 m/s -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">80.83432572054706</ubody>
  <vbody unit="FT/SEC">8.0624083357601</vbody>
  <wbody unit="FT/SEC">6.619585024403549</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0002421647560113205</phi>
  <theta unit="RAD">0.08168445031038622</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-3.597743287205281e-22</p>
  <q unit="RAD/SEC">1.025783391813566e-21</q>
  <r unit="RAD/SEC">-2.303288251266595e-21</r>
</initialize>
