<?xml version='1.0' encoding='UTF-8'?>
<system name="FASER motor and speed controller">
  <documentation>JSBSim's electric engine delivers P_rated * throttle-pos-norm and the propeller applies P/omega as torque. This channel makes that torque the motor torque of the UMN model, tau = P(throttle) / clip(omega, omega_min, omega_max), limited to the speed controller's torque_max = 1.5 N m, by commanding P = tau * max(omega, 0.01 rad/s). At a standing start the torque is therefore torque_max, not JSBSim's unbounded P/0.01.</documentation>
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
      <!-- r765 AC.Prop.Power_poly = [174.46 70.135 -4.39]*6, shaft power vs throttle 0..1, highest power first; limits: r765 AC.Prop.ThrottleOutputLimit.Lower; r765 AC.Prop.ThrottleOutputLimit.Upper -->
      <function>
        <sum>
          <product>
            <sum>
              <product>
                <value>1046.76</value>
                <property>fcs/motor-throttle-norm</property>
              </product>
              <value>420.81</value>
            </sum>
            <property>fcs/motor-throttle-norm</property>
          </product>
          <value>-26.34</value>
        </sum>
      </function>
      <clipto>
        <min>0</min>
        <max>1900</max>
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
      <!-- omega limits: r765 AC.Prop.OmegaSaturation.Lower (divides power into torque); r765 AC.Prop.OmegaSaturation.Upper = 15000*pi/30 (15000 rpm) -->
      <!-- torque limit: project: no motor or ESC data for FASER; 1.34 x the largest steady full-throttle torque (1.12 N m at sea level, CP max 0.0242 at J 0.15), so it bounds a standing start and never changes an equilibrium; UMN has no limit -->
      <function>
        <min>
          <quotient>
            <property>fcs/motor-power-cmd-watts</property>
            <max>
              <min>
                <property>fcs/motor-omega-rad_sec</property>
                <value>1570.7963267948967</value>
              </min>
              <value>1</value>
            </max>
          </quotient>
          <value>1.5</value>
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
          <value>0.0005263158801110592</value>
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
