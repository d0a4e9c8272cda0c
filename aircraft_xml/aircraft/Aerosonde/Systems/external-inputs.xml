<?xml version='1.0' encoding='UTF-8'?>
<system name="Aerosonde external inputs">
  <documentation>Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), the runtime parameters of the aerodynamics, and one direct input per surface-driving input of the description (rad, its signs), which adds gain x value to the surfaces it drives.</documentation>
  <property value="0">atmosphere/external/p-turb-rad_sec</property>
  <property value="0">atmosphere/external/q-turb-rad_sec</property>
  <property value="0">atmosphere/external/r-turb-rad_sec</property>
  <property value="0">fcs/direct/elevator-rad</property>
  <property value="0">fcs/direct/aileron-rad</property>
  <property value="0">fcs/direct/rudder-rad</property>
  <property value="0">fcs/direct/flap-rad</property>
  <!-- alphadot of the alphadot terms: JSBSim's own aero/alphadot-rad_sec (0), or alphadot-set-rad_sec (1: the plant's evaluation, which solves for alphadot) -->
  <property value="0">aero/alphadot-external</property>
  <property value="0">aero/alphadot-set-rad_sec</property>
</system>
