<?xml version='1.0' encoding='UTF-8'?>
<system name="FASER JSBSim 2020.3 propeller compensation">
  <documentation>FlightGear 2020.3's JSBSim floors the propeller inertia at 1e-3 slug ft^2; this computes the extra angular momentum dH that the aerodynamics cancels (uavtools.generate.jsbsim2020). active = 0 in JSBSim 1.1.6 and later, where the sense property exists.</documentation>
  <!-- exists (tied to the thruster sense, -1 or +1) in JSBSim >= 1.1.6: then kept, active = 0; absent in JSBSim 2020.3: created with 0, active = 1 -->
  <property value="0">propulsion/engine/propeller-sense</property>
  <channel name="jsbsim2020-propeller">
    <fcs_function name="fcs/jsbsim2020/active">
      <function>
        <difference>
          <value>1</value>
          <abs>
            <property>propulsion/engine/propeller-sense</property>
          </abs>
        </difference>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>
    <fcs_function name="fcs/jsbsim2020/gyro-dH-slugft2_sec">
      <!-- active x sense x multiplier x (1e-3 - ixx 0.00030929668303528293) slug ft^2 x omega (rpm x pi/30) -->
      <function>
        <product>
          <property>fcs/jsbsim2020/active</property>
          <value>7.233028221288192e-05</value>
          <property>propulsion/engine/propeller-rpm</property>
        </product>
      </function>
    </fcs_function>
  </channel>
</system>
