<?xml version='1.0' encoding='UTF-8'?>
<initialize name="script_start">
  <!-- start of the CLI scripts: 45 m/s at 2000 m over Delft, wings level, heading north (project); not a trim -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <!-- u = 45 m/s: project: the middle of the FDC validity range (35-55 m/s, MD_VAL) -->
  <ubody unit="FT/SEC">147.63779527559055</ubody>
  <!-- latitude = 0.9075712110370514 rad: project: 52.0 deg N (Delft) -->
  <latitude unit="RAD" type="geodetic">0.9075712110370514</latitude>
  <!-- longitude = 0.07609734601742559 rad: project: 4.36 deg E (Delft) -->
  <longitude unit="RAD">0.07609734601742559</longitude>
  <!-- altitude = 2000 m: project: 2000 m -->
  <altitude unit="FT">6561.679790026246</altitude>
  <!-- theta = 0.05 rad: project: about the trimmed pitch -->
  <theta unit="RAD">0.05</theta>
  <!-- psi = 0 rad: project: heading north -->
  <psi unit="RAD">0</psi>
</initialize>
