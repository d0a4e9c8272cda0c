<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e_doc2011 autopilot">
  <documentation>Heading and altitude hold and select of uavtools.control.autopilot (gains designed on the linear model, uavtools/describe/data/autopilot/gains.toml). Set /autopilot/settings/heading-bug-deg (true) and target-altitude-ft (above sea level), /autopilot/uavtools/trim-theta-rad and trim-beta-rad (the trim), then /autopilot/uavtools/heading-hold and altitude-hold to 1.</documentation>
  <property value="0.0">/autopilot/settings/heading-bug-deg</property>
  <property value="0.0">/autopilot/settings/target-altitude-ft</property>
  <property value="0.0">/autopilot/uavtools/heading-hold</property>
  <property value="0.0">/autopilot/uavtools/altitude-hold</property>
  <property value="0.0">/autopilot/uavtools/trim-theta-rad</property>
  <property value="0.0">/autopilot/uavtools/trim-beta-rad</property>
  <property value="0.0">/autopilot/uavtools/trim-phi-rad</property>
  <property value="0.0">/autopilot/settings/target-speed-kt</property>
  <property value="0.0">/autopilot/uavtools/speed-hold</property>
  <property value="0.0">/autopilot/uavtools/trim-thrust</property>
  <channel name="autopilot heading" execute="/autopilot/uavtools/heading-hold">
    <fcs_function name="ap/heading-deviation-rad">
      <function>
        <atan2>
          <sin>
            <difference>
              <product>
                <property>/autopilot/settings/heading-bug-deg</property>
                <value>0.017453292519943295</value>
              </product>
              <property>attitude/psi-rad</property>
            </difference>
          </sin>
          <cos>
            <difference>
              <product>
                <property>/autopilot/settings/heading-bug-deg</property>
                <value>0.017453292519943295</value>
              </product>
              <property>attitude/psi-rad</property>
            </difference>
          </cos>
        </atan2>
      </function>
    </fcs_function>
    <pure_gain name="ap/bank-cmd-turn-rad">
      <input>ap/heading-deviation-rad</input>
      <gain>0.9191310125839762</gain>
      <clipto>
        <min>-0.5236</min>
        <max>0.5236</max>
      </clipto>
    </pure_gain>
    <summer name="ap/bank-cmd-unlimited-rad">
      <input>/autopilot/uavtools/trim-phi-rad</input>
      <input>ap/bank-cmd-turn-rad</input>
    </summer>
    <summer name="ap/bank-cmd-rad-gap">
      <input>ap/bank-cmd-unlimited-rad</input>
      <input>-ap/bank-cmd-rad</input>
    </summer>
    <pure_gain name="ap/bank-cmd-rad-rate">
      <input>ap/bank-cmd-rad-gap</input>
      <gain>50.0</gain>
      <clipto>
        <min>-0.3491</min>
        <max>0.3491</max>
      </clipto>
    </pure_gain>
    <integrator name="ap/bank-cmd-rad">
      <input>ap/bank-cmd-rad-rate</input>
      <c1>1.0</c1>
    </integrator>
    <summer name="ap/bank-deviation-rad">
      <input>ap/bank-cmd-rad</input>
      <input>-attitude/phi-rad</input>
    </summer>
    <pid name="ap/roll-pi">
      <input>ap/bank-deviation-rad</input>
      <kp>-0.6837892664271608</kp>
      <ki>-0.4102735598562965</ki>
      <kd>0.0</kd>
    </pid>
    <pure_gain name="ap/roll-rate-feedback">
      <input>velocities/p-rad_sec</input>
      <gain>0.11207806733987934</gain>
    </pure_gain>
    <summer name="ap/roll-delta-rad">
      <input>ap/roll-pi</input>
      <input>ap/roll-rate-feedback</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </summer>
    <pure_gain name="ap/roll-cmd-raw-norm">
      <input>ap/roll-delta-rad</input>
      <gain>-2.291831180523293</gain>
    </pure_gain>
    <washout_filter name="ap/yaw-rate-washout">
      <input>velocities/r-rad_sec</input>
      <c1>1.0</c1>
    </washout_filter>
    <pure_gain name="ap/yaw-damper-rad">
      <input>ap/yaw-rate-washout</input>
      <gain>0.048539910832452585</gain>
    </pure_gain>
    <summer name="ap/sideslip-deviation-rad">
      <input>/autopilot/uavtools/trim-beta-rad</input>
      <input>-aero/beta-rad</input>
    </summer>
    <pid name="ap/sideslip-pi">
      <input>ap/sideslip-deviation-rad</input>
      <kp>0.3484667341444047</kp>
      <ki>0.10454002024332143</ki>
      <kd>0.0</kd>
    </pid>
    <summer name="ap/yaw-delta-rad">
      <input>ap/yaw-damper-rad</input>
      <input>ap/sideslip-pi</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </summer>
    <pure_gain name="ap/yaw-cmd-raw-norm">
      <input>ap/yaw-delta-rad</input>
      <gain>2.291831180523293</gain>
    </pure_gain>
  </channel>
  <channel name="autopilot altitude" execute="/autopilot/uavtools/altitude-hold">
    <summer name="ap/altitude-deviation-ft">
      <input>/autopilot/settings/target-altitude-ft</input>
      <input>-position/h-sl-ft</input>
    </summer>
    <pure_gain name="ap/climb-target-fps">
      <input>ap/altitude-deviation-ft</input>
      <gain>0.6258488373238693</gain>
      <clipto>
        <min>-9.84251968503937</min>
        <max>9.84251968503937</max>
      </clipto>
    </pure_gain>
    <lag_filter name="ap/climb-filtered-fps">
      <input>ap/climb-target-fps</input>
      <c1>1.0</c1>
    </lag_filter>
    <summer name="ap/climb-cmd-fps-gap">
      <input>ap/climb-filtered-fps</input>
      <input>-ap/climb-cmd-fps</input>
    </summer>
    <pure_gain name="ap/climb-cmd-fps-rate">
      <input>ap/climb-cmd-fps-gap</input>
      <gain>50.0</gain>
      <clipto>
        <min>-6.561679790026246</min>
        <max>6.561679790026246</max>
      </clipto>
    </pure_gain>
    <integrator name="ap/climb-cmd-fps">
      <input>ap/climb-cmd-fps-rate</input>
      <c1>1.0</c1>
    </integrator>
    <summer name="ap/climb-deviation-fps">
      <input>ap/climb-cmd-fps</input>
      <input>-velocities/h-dot-fps</input>
    </summer>
    <pid name="ap/pitch-cmd-pi">
      <input>ap/climb-deviation-fps</input>
      <kp>0.0165075450915182</kp>
      <ki>0.0033015090183036405</ki>
      <kd>0.0</kd>
    </pid>
    <pure_gain name="ap/pitch-cmd-delta-rad">
      <input>ap/pitch-cmd-pi</input>
      <gain>1.0</gain>
      <clipto>
        <min>-0.2618</min>
        <max>0.2618</max>
      </clipto>
    </pure_gain>
    <summer name="ap/pitch-cmd-rad">
      <input>/autopilot/uavtools/trim-theta-rad</input>
      <input>ap/pitch-cmd-delta-rad</input>
    </summer>
    <summer name="ap/pitch-deviation-rad">
      <input>ap/pitch-cmd-rad</input>
      <input>-attitude/theta-rad</input>
    </summer>
    <pid name="ap/pitch-pi">
      <input>ap/pitch-deviation-rad</input>
      <kp>-1.1493278786007883</kp>
      <ki>-0.6895967271604732</ki>
      <kd>0.0</kd>
    </pid>
    <pure_gain name="ap/pitch-rate-feedback">
      <input>velocities/q-rad_sec</input>
      <gain>0.17723165366466423</gain>
    </pure_gain>
    <summer name="ap/pitch-delta-rad">
      <input>ap/pitch-pi</input>
      <input>ap/pitch-rate-feedback</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </summer>
    <pure_gain name="ap/pitch-cmd-raw-norm">
      <input>ap/pitch-delta-rad</input>
      <gain>2.291831180523293</gain>
    </pure_gain>
  </channel>
  <channel name="autopilot outputs">
    <fcs_function name="ap/roll-cmd-norm">
      <function>
        <product>
          <property>ap/roll-cmd-raw-norm</property>
          <property>/autopilot/uavtools/heading-hold</property>
        </product>
      </function>
      <output>ap/aileron-cmd-norm</output>
    </fcs_function>
    <fcs_function name="ap/yaw-cmd-norm">
      <function>
        <product>
          <property>ap/yaw-cmd-raw-norm</property>
          <property>/autopilot/uavtools/heading-hold</property>
        </product>
      </function>
      <output>ap/rudder-cmd-norm</output>
    </fcs_function>
    <fcs_function name="ap/pitch-cmd-norm">
      <function>
        <product>
          <property>ap/pitch-cmd-raw-norm</property>
          <property>/autopilot/uavtools/altitude-hold</property>
        </product>
      </function>
      <output>ap/elevator-cmd-norm</output>
    </fcs_function>
  </channel>
</system>
