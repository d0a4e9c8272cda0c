<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e motor and speed controller">
  <documentation>JSBSim's electric engine delivers P_rated * throttle-pos-norm and the propeller applies P/omega as torque. This channel makes that torque the motor torque of the UMN model, tau = P(throttle) / clip(omega, omega_min, omega_max), limited to the speed controller's torque_max = 0.5488 N m, by commanding P = tau * max(omega, 0.01 rad/s). At a standing start the torque is therefore torque_max, not JSBSim's unbounded P/0.01.</documentation>
  <channel name="motor">
    <fcs_function name="motor-throttle-norm">
      <!-- r765 AC.Actuator.throttle: saturation only, no dynamics -->
      <function>
        <property>fcs/throttle-cmd-norm</property>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>
    <fcs_function name="motor-power-cmd-watts">
      <!-- r765 AC.Prop.Power_poly, shaft power vs throttle 0..1, highest power first; limits: r765 AC.Prop.ThrottleOutputLimit.Lower; r765 AC.Prop.ThrottleOutputLimit.Upper -->
      <function>
        <sum>
          <product>
            <sum>
              <product>
                <value>174.46</value>
                <property>fcs/motor-throttle-norm</property>
              </product>
              <value>70.135</value>
            </sum>
            <property>fcs/motor-throttle-norm</property>
          </product>
          <value>-4.39</value>
        </sum>
      </function>
      <clipto>
        <min>0</min>
        <max>400</max>
      </clipto>
    </fcs_function>
    <fcs_function name="motor-omega-rad_sec">
      <function>
        <product>
          <property>propulsion/engine/propeller-rpm</property>
          <value>0.10471975511965977</value>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="motor-torque-nm">
      <!-- omega limits: r765 AC.Prop.OmegaSaturation.Lower (divides power into torque); r765 AC.Prop.OmegaSaturation.Upper ('12,000 RPM') -->
      <!-- torque limit: project: ESC current limit 50 A (Castle ICE Lite 50) x torque constant 60/(2 pi 870 rpm/V) (E-flite Power 25, 870 Kv); UMN has no limit -->
      <function>
        <min>
          <quotient>
            <property>fcs/motor-power-cmd-watts</property>
            <max>
              <min>
                <property>fcs/motor-omega-rad_sec</property>
                <value>1256</value>
              </min>
              <value>1</value>
            </max>
          </quotient>
          <value>0.5488</value>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="motor-shaft-power-norm">
      <function>
        <product>
          <property>fcs/motor-torque-nm</property>
          <max>
            <property>fcs/motor-omega-rad_sec</property>
            <value>0.01</value>
          </max>
          <!-- x 745.7/745.69987: JSBSim turns watts into hp with 745.7, the propeller hp into ft lbf/s with 550; this makes the delivered power exact -->
          <value>0.002500000430527531</value>
        </product>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
      <output>fcs/throttle-pos-norm</output>
    </fcs_function>
  </channel>
</system>
