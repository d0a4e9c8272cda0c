<?xml version='1.0' encoding='UTF-8'?>
<system name="Beaver external inputs">
  <documentation>Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), the runtime parameters of the aerodynamics, and one direct input per surface-driving input of the description (rad, its signs), which adds gain x value to the surfaces it drives.</documentation>
  <property value="0">atmosphere/external/p-turb-rad_sec</property>
  <property value="0">atmosphere/external/q-turb-rad_sec</property>
  <property value="0">atmosphere/external/r-turb-rad_sec</property>
  <property value="0">fcs/direct/deltae-rad</property>
  <property value="0">fcs/direct/deltaa-rad</property>
  <property value="0">fcs/direct/deltar-rad</property>
  <property value="0">fcs/direct/deltaf-rad</property>
</system>
