<?xml version='1.0' encoding='UTF-8'?>
<planet name="sphere, not rotating">
  <description>Non-rotating sphere with the WGS84 equatorial radius and GM, no J2: gravity along the local vertical, no Earth-rate terms; the closest JSBSim gets to the UMN flat, non-rotating Earth</description>
  <!-- JSBSim.xsd asks for every child of <planet> (xs:all), so the radii appear under both names and a marker property and function are declared -->
  <property value="1">planet/uavtools-nonrotating</property>
  <function name="planet/uavtools-rotation-rate-rad_sec">
    <value>0</value>
  </function>
  <!-- WGS84 equatorial radius and GM (NIMA TR8350.2) -->
  <semimajor_axis unit="M">6378137</semimajor_axis>
  <semiminor_axis unit="M">6378137</semiminor_axis>
  <equatorial_radius unit="M">6378137</equatorial_radius>
  <polar_radius unit="M">6378137</polar_radius>
  <rotation_rate unit="RAD/SEC">0</rotation_rate>
  <GM unit="M3/SEC2">398600441800000</GM>
  <J2>0</J2>
</planet>
