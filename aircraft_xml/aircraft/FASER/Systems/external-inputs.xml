<?xml version='1.0' encoding='UTF-8'?>
<system name="FASER external inputs">
  <documentation>Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), and surface positions in rad with the UMN signs that add to the normalised commands.</documentation>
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
  <property value="0">fcs/direct/aileron-rad</property>
  <property value="0">fcs/direct/l-aileron-rad</property>
  <property value="0">fcs/direct/r-aileron-rad</property>
  <property value="0">fcs/direct/flap-rad</property>
  <property value="0">fcs/direct/l-flap-rad</property>
  <property value="0">fcs/direct/r-flap-rad</property>
  <!-- input limits (min, max) the uavtools trim uses as bounds: actuator position limits in rad; the combined aileron (l = -a, r = +a) and flap within both sides' limits -->
  <property value="0">uavtools/limits/throttle-min</property>
  <property value="1">uavtools/limits/throttle-max</property>
  <property value="-0.4363323129985824">uavtools/limits/elevator-min</property>
  <property value="0.4363323129985824">uavtools/limits/elevator-max</property>
  <property value="-0.4363323129985824">uavtools/limits/rudder-min</property>
  <property value="0.4363323129985824">uavtools/limits/rudder-max</property>
  <property value="-0.4363323129985824">uavtools/limits/aileron-min</property>
  <property value="0.4363323129985824">uavtools/limits/aileron-max</property>
  <property value="-0.4363323129985824">uavtools/limits/l_aileron-min</property>
  <property value="0.4363323129985824">uavtools/limits/l_aileron-max</property>
  <property value="-0.4363323129985824">uavtools/limits/r_aileron-min</property>
  <property value="0.4363323129985824">uavtools/limits/r_aileron-max</property>
  <property value="-0.4363323129985824">uavtools/limits/flap-min</property>
  <property value="0.4363323129985824">uavtools/limits/flap-max</property>
  <property value="-0.4363323129985824">uavtools/limits/l_flap-min</property>
  <property value="0.4363323129985824">uavtools/limits/l_flap-max</property>
  <property value="-0.4363323129985824">uavtools/limits/r_flap-min</property>
  <property value="0.4363323129985824">uavtools/limits/r_flap-max</property>
</system>
