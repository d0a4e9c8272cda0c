<?xml version='1.0' encoding='UTF-8'?>
<system name="FASER external inputs">
  <documentation>Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), the runtime parameters of the aerodynamics, and one direct input per surface-driving input of the description (rad, its signs), which adds gain x value to the surfaces it drives.</documentation>
  <property value="0">atmosphere/external/p-turb-rad_sec</property>
  <property value="0">atmosphere/external/q-turb-rad_sec</property>
  <property value="0">atmosphere/external/r-turb-rad_sec</property>
  <!-- runtime parameters of the aerodynamic model (may be changed while flying) -->
  <!-- AsymmetryOn [1]: r765 AC.Aero.AsymmetryOn ('set to 1 to turn on the asymmetric aero model'); runtime switch aero/parameter/AsymmetryOn -->
  <property value="0">aero/parameter/AsymmetryOn</property>
  <!-- J_input [1]: mdl2014: the advance-ratio input of the aero block is a Constant 1 ('thrust effects are disabled'); saturated to every table's J range, so all J look-ups read J = 0.7 -->
  <property value="1">aero/parameter/J_input</property>
  <!-- J_from_propeller [1]: project: set aero/parameter/J_from_propeller to 1 to feed the propeller's advance ratio (JSBSim) to the J-dependent tables instead of J_input -->
  <property value="0">aero/parameter/J_from_propeller</property>
  <property value="0">fcs/direct/elevator-rad</property>
  <property value="0">fcs/direct/rudder-rad</property>
  <property value="0">fcs/direct/l-aileron-rad</property>
  <property value="0">fcs/direct/r-aileron-rad</property>
  <property value="0">fcs/direct/l-flap-rad</property>
  <property value="0">fcs/direct/r-flap-rad</property>
  <property value="0">fcs/direct/aileron-rad</property>
  <property value="0">fcs/direct/flap-rad</property>
</system>
