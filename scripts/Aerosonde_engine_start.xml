<?xml version="1.0" encoding="UTF-8"?>
<runscript name="Aerosonde engine start">
  <description>
    Aerosonde at 20 m/s and 210 m with 2 kg of fuel and the engine stopped (0 rpm); at t = 0.5 s
    the throttle steps from 0 to 0.36 (about the level-flight setting). Below the power table's
    lowest speed (1500 rpm) the engine gives the torque it has there, so the start is smooth: no
    NaN, no torque impulse. The fuel burns from the table's fuel flow. Run from the project folder:
      jsbsim --root aircraft_xml --script ../scripts/Aerosonde_engine_start.xml
  </description>
  <use aircraft="Aerosonde" initialize="script_start"/>
  <run start="0" end="10" dt="0.005">
    <property value="1">simulation/notify-time-trigger</property>
    <event name="start: level-flight elevator">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="fcs/direct/elevator-rad" value="-0.2417"/>
    </event>
    <event name="throttle step 0 to 0.36">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="fcs/throttle-cmd-norm" value="0.36"/>
      <notify>
        <property caption="propeller rpm">propulsion/engine/propeller-rpm</property>
        <property caption="engine torque [N m]">propulsion/engine/torque-nm</property>
      </notify>
    </event>
    <event name="report" persistent="true">
      <condition>simulation/sim-time-sec ge simulation/notify-time-trigger</condition>
      <set name="simulation/notify-time-trigger" value="1" type="FG_DELTA"/>
      <notify>
        <property caption="propeller rpm">propulsion/engine/propeller-rpm</property>
        <property caption="shaft power [W]">propulsion/engine/shaft-power-watts</property>
        <property caption="manifold pressure [kPa]">propulsion/engine/manifold-pressure-kpa</property>
        <property caption="fuel flow [g/h]">propulsion/engine/fuel-flow-g_hr</property>
        <property caption="fuel [kg]">propulsion/fuel/mass-kg</property>
        <property caption="thrust [lbf]">propulsion/engine/thrust-lbs</property>
        <property caption="airspeed [ft/s]">velocities/vt-fps</property>
        <property caption="altitude [ft]">position/h-sl-ft</property>
      </notify>
    </event>
  </run>
</runscript>
