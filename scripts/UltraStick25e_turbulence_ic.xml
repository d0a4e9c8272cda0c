<?xml version='1.0' encoding='UTF-8'?>
<initialize name="UltraStick25e_turbulence_ic">
  <!-- uavtools trim of UltraStick25e on the rotating WGS84 Earth: V_s 17 m/s, gamma 4.85698e-16 rad, h 100 m, max residual 3.3e-11 -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">55.689767806502665</ubody>
  <vbody unit="FT/SEC">0</vbody>
  <wbody unit="FT/SEC">3.069181012408555</wbody>
  <latitude unit="RAD" type="geodetic">0.7806130936710227</latitude>
  <longitude unit="RAD">-1.6244654309790518</longitude>
  <altitude unit="FT">328.08398949908826</altitude>
  <phi unit="RAD">-0.001893765306312559</phi>
  <theta unit="RAD">0.05505632200058399</theta>
  <psi unit="RAD">2.705260340591211</psi>
  <p unit="RAD/SEC">3.0881763432285128e-21</p>
  <q unit="RAD/SEC">9.754828489385921e-23</q>
  <r unit="RAD/SEC">4.0887122992586045e-22</r>
</initialize>
