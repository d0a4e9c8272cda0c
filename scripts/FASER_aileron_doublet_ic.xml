<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_aileron_doublet_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -1.05933e-16 rad, h 100 m, max residual 1.3e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">75.20771205024501</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.157000780158644</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.00024216475601495055</phi>
  <theta unit="RAD">0.0816844503103796</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">3.60098784141535e-22</p>
  <q unit="RAD/SEC">1.0746580287637414e-21</q>
  <r unit="RAD/SEC">3.099805255623286e-21</r>
</initialize>
