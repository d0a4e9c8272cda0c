<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e_doc2011 autopilot thrust">
  <documentation>The airspeed hold of the autopilot (Systems/autopilot.xml declares its settings).</documentation>
  <channel name="autopilot airspeed" execute="/autopilot/uavtools/speed-hold">
    <fcs_function name="ap/airspeed-deviation-fps">
      <function>
        <difference>
          <product>
            <property>/autopilot/settings/target-speed-kt</property>
            <value>1.6878098571011957</value>
          </product>
          <property>velocities/vt-fps</property>
        </difference>
      </function>
    </fcs_function>
    <pid name="ap/thrust-pi">
      <input>ap/airspeed-deviation-fps</input>
      <kp>0.02638587490275993</kp>
      <ki>0.0015831524941655958</ki>
      <kd>0.0</kd>
    </pid>
    <summer name="ap/thrust-cmd">
      <input>/autopilot/uavtools/trim-thrust</input>
      <input>ap/thrust-pi</input>
      <clipto>
        <min>0.0</min>
        <max>1.0</max>
      </clipto>
    </summer>
    <pure_gain name="ap/thrust-out-throttle-cmd-norm">
      <input>ap/thrust-cmd</input>
      <gain>1.0</gain>
      <output>fcs/throttle-cmd-norm</output>
    </pure_gain>
  </channel>
</system>
