<?xml version='1.0' encoding='UTF-8'?>
<initialize name="FASER_elevator_doublet_ic">
  <!-- uavtools trim of FASER on the rotating WGS84 Earth: V_s 23 m/s, gamma -5.06123e-16 rad, h 100 m, max residual 1.1e-11 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">75.20771205024501</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">6.157000780158667</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.0002421647560178524</phi>
  <theta unit="RAD">0.08168445031037957</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">-2.6003530981799634e-22</p>
  <q unit="RAD/SEC">4.974370441079168e-23</q>
  <r unit="RAD/SEC">2.929520085796589e-21</r>
</initialize>
