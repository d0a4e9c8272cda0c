<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_rudder_doublet_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -0 rad, h 100 m, max residual 2.7e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">75.207712050245</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.157000780158836</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.00024216475601498638</phi>
  <theta unit="RAD">0.08168445031038223</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">1.1402859672221015e-21</p>
  <q unit="RAD/SEC">1.328614359661687e-21</q>
  <r unit="RAD/SEC">2.6720487508876173e-21</r>
</initialize>
