<?xml version='1.0' encoding='UTF-8'?>
<initialize name="Aerosonde_wind_ic">
  <!-- uavtools trim of Aerosonde on the rotating WGS84 Earth: V_s 20 m/s, gamma 1.08287e-16 rad, h 210 m, max residual 2.9e-13; plus a steady wind of 3 m/s -->
  <!-- speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits) -->
  <ubody unit="FT/SEC">56.79506851659132</ubody>
  <vbody unit="FT/SEC">-4.921702165205344</vbody>
  <wbody unit="FT/SEC">5.826798462765555</wbody>
  <latitude unit="RAD" type="geodetic">0</latitude>
  <longitude unit="RAD">0</longitude>
  <altitude unit="FT">688.9763779509871</altitude>
  <phi unit="RAD">0.0005094107045631743</phi>
  <theta unit="RAD">0.10219200025395524</theta>
  <psi unit="RAD">0</psi>
  <p unit="RAD/SEC">-4.237131594954743e-21</p>
  <q unit="RAD/SEC">2.7282258509760276e-25</q>
  <r unit="RAD/SEC">1.343411719870469e-22</r>
</initialize>
