<?xml version="1.0" encoding="UTF-8"?>
<runscript name="FASER motor start">
  <description>
    FASER at 23 m/s and 100 m with the motor stopped (0 rpm); at t = 0.5 s the throttle
    steps from 0 to 0.5. The speed controller's torque limit keeps the start smooth: no NaN, no
    torque impulse. Run from the project folder:
      jsbsim --root aircraft_xml --script ../scripts/FASER_motor_start.xml
  </description>
  <use aircraft="FASER" initialize="script_start"/>
  <run start="0" end="10" dt="0.005">
    <property value="1">simulation/notify-time-trigger</property>
    <event name="start: level-flight elevator (uavtools trim at 23 m/s)">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="fcs/direct/elevator-rad" value="-0.0735"/>
    </event>
    <event name="throttle step 0 to 0.5">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="fcs/throttle-cmd-norm" value="0.5"/>
      <notify>
        <property caption="propeller rpm">propulsion/engine/propeller-rpm</property>
        <property caption="motor torque [N m]">fcs/motor-torque-nm</property>
      </notify>
    </event>
    <event name="report" persistent="true">
      <condition>simulation/sim-time-sec ge simulation/notify-time-trigger</condition>
      <set name="simulation/notify-time-trigger" value="1" type="FG_DELTA"/>
      <notify>
        <property caption="propeller rpm">propulsion/engine/propeller-rpm</property>
        <property caption="motor torque [N m]">fcs/motor-torque-nm</property>
        <property caption="thrust [lbf]">propulsion/engine/thrust-lbs</property>
        <property caption="airspeed [ft/s]">velocities/vt-fps</property>
        <property caption="altitude [ft]">position/h-sl-ft</property>
        <property caption="roll rate [rad/s]">velocities/p-rad_sec</property>
      </notify>
    </event>
  </run>
</runscript>
