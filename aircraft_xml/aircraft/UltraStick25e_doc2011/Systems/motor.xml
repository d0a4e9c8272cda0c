<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e_doc2011 motor and speed controller">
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
      <!-- doc2011 Throttle/Power 1x21 (= r765 commented 'Motor_cal data, old data set'); limits: r765 AC.Prop.ThrottleOutputLimit.Lower; r765 AC.Prop.ThrottleOutputLimit.Upper -->
      <function>
        <table>
          <independentVar lookup="row">fcs/motor-throttle-norm</independentVar>
          <tableData>
         0 0
      0.05 0.2
       0.1 0.4
      0.15 1.3
       0.2 3.1
      0.25 6.1
       0.3 10.4
      0.35 16.4
       0.4 24.2
      0.45 34
       0.5 45.9
      0.55 60.1
       0.6 76.6
      0.65 95.7
       0.7 117.3
      0.75 141.4
       0.8 168.1
      0.85 196.7
       0.9 228
      0.95 261.4
         1 296.6
</tableData>
        </table>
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
