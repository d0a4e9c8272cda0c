<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e_doc2011 external inputs">
  <documentation>Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), and surface positions in rad with the UMN signs that add to the normalised commands.</documentation>
  <property value="0">atmosphere/external/p-turb-rad_sec</property>
  <property value="0">atmosphere/external/q-turb-rad_sec</property>
  <property value="0">atmosphere/external/r-turb-rad_sec</property>
  <property value="0">fcs/direct/elevator-rad</property>
  <property value="0">fcs/direct/rudder-rad</property>
  <property value="0">fcs/direct/aileron-rad</property>
  <property value="0">fcs/direct/l-aileron-rad</property>
  <property value="0">fcs/direct/r-aileron-rad</property>
  <property value="0">fcs/direct/flap-rad</property>
  <property value="0">fcs/direct/l-flap-rad</property>
  <property value="0">fcs/direct/r-flap-rad</property>
</system>
