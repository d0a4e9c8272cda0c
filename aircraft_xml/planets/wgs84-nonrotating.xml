<?xml version='1.0' encoding='UTF-8'?>
<planet name="WGS84, not rotating">
  <description>WGS84 ellipsoid, gravity and J2 as JSBSim's default planet, rotation rate 0: the non-rotating Earth the UMN model assumes</description>
  <!-- WGS84 defining parameters (NIMA TR8350.2) -->
  <semimajor_axis unit="M">6378137</semimajor_axis>
  <semiminor_axis unit="M">6356752.314245</semiminor_axis>
  <rotation_rate unit="RAD/SEC">0</rotation_rate>
  <GM unit="M3/SEC2">398600441800000</GM>
  <J2>0.0010826266836</J2>
</planet>
