<?xml version='1.0' encoding='UTF-8'?>
<initialize name="script_start">
  <!-- start of the CLI scripts: 20 m/s at 210 m, wings level (the Rauf et al. 2011 trim point) with 2 kg of fuel, engine stopped; not a trim -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <!-- u = 19.9 m/s: project: the level trim at 20 m/s, 210 m, 2 kg fuel (uavtools trim), rounded -->
  <ubody unit="FT/SEC">65.28871391076115</ubody>
  <!-- w = 2.04 m/s: project: the same trim, rounded -->
  <wbody unit="FT/SEC">6.692913385826771</wbody>
  <!-- altitude = 210 m: project: the Rauf et al. 2011 trim altitude -->
  <altitude unit="FT">688.9763779527559</altitude>
  <!-- theta = 0.1022 rad: project: the same trim, rounded -->
  <theta unit="RAD">0.1022</theta>
</initialize>
