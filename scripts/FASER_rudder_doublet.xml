<?xml version='1.0' encoding='UTF-8'?>
<runscript name="FASER_rudder_doublet">
  <description>FASER: 2 deg rudder doublet (1 s) from the trim. Trim: V_s 23 m/s, h 100 m; released at t = 4 s after the propeller spin-up. Run from the project folder: mkdir -p out; jsbsim --root aircraft_xml --script ../scripts/FASER_rudder_doublet.xml --outputpath "$PWD/out" --simulation-rate 100 --nohighlight</description>
  <use aircraft="FASER" initialize="../../../scripts/FASER_rudder_doublet_ic"/>
  <run start="0" end="24" dt="0.01">
    <!-- t = 0: the trimmed inputs, the airframe frozen (integrators 0) while the propeller spins up; released at t = 4 s (Adams-Bashforth 2) -->
    <event name="trimmed inputs, airframe frozen">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.5006932363947749"/>
      <set name="fcs/direct/elevator-rad" value="-0.07349070662116218"/>
      <set name="fcs/direct/rudder-rad" value="7.27779516862195e-07"/>
      <set name="fcs/direct/l-aileron-rad" value="0"/>
      <set name="fcs/direct/r-aileron-rad" value="0"/>
      <set name="fcs/direct/l-flap-rad" value="0"/>
      <set name="fcs/direct/r-flap-rad" value="0"/>
      <set name="fcs/direct/aileron-rad" value="0.005172483160178776"/>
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
    <event name="doublet 1: rudder +0.03490658503988659">
      <condition>simulation/sim-time-sec ge 5</condition>
      <set name="fcs/direct/rudder-rad" value="0.03490731281940345"/>
    </event>
    <event name="doublet 1: rudder -0.03490658503988659">
      <condition>simulation/sim-time-sec ge 5.5</condition>
      <set name="fcs/direct/rudder-rad" value="-0.03490585726036973"/>
    </event>
    <event name="doublet 1: rudder back to trim">
      <condition>simulation/sim-time-sec ge 6</condition>
      <set name="fcs/direct/rudder-rad" value="7.27779516862195e-07"/>
    </event>
  </run>
  <output name="FASER_rudder_doublet.csv" type="CSV" rate="50">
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
    <property caption="rudder_pos_rad">fcs/rudder-pos-rad</property>
    <property caption="l_aileron_pos_rad">fcs/left-aileron-pos-rad</property>
    <property caption="r_aileron_pos_rad">fcs/right-aileron-pos-rad</property>
    <property caption="l_flap_pos_rad">fcs/left-flap-pos-rad</property>
    <property caption="r_flap_pos_rad">fcs/right-flap-pos-rad</property>
    <property caption="throttle_pos">fcs/motor-throttle-norm</property>
    <property caption="engine_speed_rpm">propulsion/engine/propeller-rpm</property>
  </output>
</runscript>
