<?xml version='1.0' encoding='UTF-8'?>
<runscript name="Aerosonde_elevator_doublet">
  <description>Aerosonde: 2 deg elevator doublet (1 s) from the trim. Trim: V_s 20 m/s, h 210 m; released at t = 4 s after the propeller spin-up. Run from the project folder: mkdir -p out; jsbsim --root aircraft_xml --script ../scripts/Aerosonde_elevator_doublet.xml --outputpath "$PWD/out" --simulation-rate 100 --nohighlight</description>
  <use aircraft="Aerosonde" initialize="../../../scripts/Aerosonde_elevator_doublet_ic"/>
  <run start="0" end="24" dt="0.01">
    <!-- t = 0: the trimmed inputs, the airframe frozen (integrators 0) while the propeller spins up; released at t = 4 s (Adams-Bashforth 2) -->
    <event name="trimmed inputs, airframe frozen">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="fcs/direct/elevator-rad" value="-0.24165390034885587"/>
      <set name="fcs/direct/aileron-rad" value="0.008845763591849824"/>
      <set name="fcs/direct/rudder-rad" value="0.0014074271596693207"/>
      <set name="fcs/throttle-cmd-norm" value="0.3571718481803569"/>
      <set name="fcs/direct/flap-rad" value="0"/>
      <set name="simulation/integrator/rate/rotational" value="0"/>
      <set name="simulation/integrator/rate/translational" value="0"/>
      <set name="simulation/integrator/position/rotational" value="0"/>
      <set name="simulation/integrator/position/translational" value="0"/>
    </event>
    <event name="release">
      <condition>simulation/sim-time-sec ge 4</condition>
      <set name="simulation/integrator/rate/rotational" value="3"/>
      <set name="simulation/integrator/rate/translational" value="3"/>
      <set name="simulation/integrator/position/rotational" value="3"/>
      <set name="simulation/integrator/position/translational" value="3"/>
    </event>
    <event name="doublet 1: elevator +0.03490658503988659">
      <condition>simulation/sim-time-sec ge 5</condition>
      <set name="fcs/direct/elevator-rad" value="-0.20674731530896928"/>
    </event>
    <event name="doublet 1: elevator -0.03490658503988659">
      <condition>simulation/sim-time-sec ge 5.5</condition>
      <set name="fcs/direct/elevator-rad" value="-0.27656048538874245"/>
    </event>
    <event name="doublet 1: elevator back to trim">
      <condition>simulation/sim-time-sec ge 6</condition>
      <set name="fcs/direct/elevator-rad" value="-0.24165390034885587"/>
    </event>
  </run>
  <output name="Aerosonde_elevator_doublet.csv" type="CSV" rate="50">
    <function name="uavtools/log/V_s_mps">
      <product>
        <property>velocities/vt-fps</property>
        <value>0.3048</value>
      </product>
    </function>
    <property caption="alpha_rad">aero/alpha-rad</property>
    <property caption="beta_rad">aero/beta-rad</property>
    <property caption="phi_rad">attitude/phi-rad</property>
    <property caption="theta_rad">attitude/theta-rad</property>
    <property caption="psi_rad">attitude/psi-rad</property>
    <property caption="p_rad_s">velocities/p-rad_sec</property>
    <property caption="q_rad_s">velocities/q-rad_sec</property>
    <property caption="r_rad_s">velocities/r-rad_sec</property>
    <function name="uavtools/log/h_m">
      <product>
        <property>position/h-agl-ft</property>
        <value>0.3048</value>
      </product>
    </function>
    <property caption="elevator_pos_rad">fcs/elevator-pos-rad</property>
    <property caption="aileron_pos_rad">fcs/aileron-pos-rad</property>
    <property caption="rudder_pos_rad">fcs/rudder-pos-rad</property>
    <property caption="flap_pos_rad">fcs/flap-pos-rad</property>
    <property caption="throttle_pos">fcs/engine-throttle-norm</property>
    <property caption="engine_speed_rpm">propulsion/engine/propeller-rpm</property>
  </output>
</runscript>
