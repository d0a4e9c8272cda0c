<?xml version='1.0' encoding='UTF-8'?>
<planet name="WGS84, not rotating">
  <description>WGS84 ellipsoid, gravity and J2 as JSBSim's default planet, rotation rate 0: the non-rotating Earth the UMN model assumes</description>
  <!-- JSBSim.xsd asks for every child of <planet> (xs:all), so the radii appear under both names and a marker property and function are declared -->
  <property value="1">planet/uavtools-nonrotating</property>
  <function name="planet/uavtools-rotation-rate-rad_sec">
    <value>0</value>
  </function>
  <!-- WGS84 defining parameters (NIMA TR8350.2) -->
  <semimajor_axis unit="M">6378137</semimajor_axis>
  <semiminor_axis unit="M">6356752.314245</semiminor_axis>
  <equatorial_radius unit="M">6378137</equatorial_radius>
  <polar_radius unit="M">6356752.314245</polar_radius>
  <rotation_rate unit="RAD/SEC">0</rotation_rate>
  <GM unit="M3/SEC2">398600441800000</GM>
  <J2>0.0010826266836</J2>
</planet>
