<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_turbulence_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -2.94257e-16 rad, h 100 m, max residual 1.8e-12 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">75.20771205024495</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.157000780159352</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.00024216475600557442</phi>
  <theta unit="RAD">0.0816844503103888</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-2.122537959870977e-21</p>
  <q unit="RAD/SEC">1.243176527578872e-22</q>
  <r unit="RAD/SEC">1.591271903120939e-21</r>
</initialize>
