<?xml version='1.0' encoding='UTF-8'?>
<system name="Beaver flight controls">
  <documentation>Surface position = servo(normalised command x limit) + direct inputs (rad). The servo on the normalised path is JSBSim's actuator (lag = 2 pi BW, rate limit, clip), for CLI and FlightGear flying; the direct inputs bypass it (uavtools models the UMN servo itself). Signs (UMN): elevator +TED, rudder +TEL, ailerons and flaps +TED; aileron-cmd-norm +1 rolls right.</documentation>
  <channel name="elevator">
    <summer name="elevator-cmd-sum-norm">
      <input>fcs/elevator-cmd-norm</input>
      <input>fcs/pitch-trim-cmd-norm</input>
      <input>ap/elevator-cmd-norm</input>
      <clipto>
        <min>-1</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="elevator-norm-cmd-rad">
      <input>fcs/elevator-cmd-sum-norm</input>
      <gain>0.35</gain>
    </pure_gain>
    <actuator name="elevator-servo-rad">
      <!-- project: +-20 deg, no servo dynamics (FDC has none) -->
      <input>fcs/elevator-norm-cmd-rad</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </actuator>
    <summer name="elevator-position">
      <input>fcs/elevator-servo-rad</input>
      <input>fcs/direct/deltae-rad</input>
      <output>fcs/elevator-pos-rad</output>
    </summer>
    <pure_gain name="elevator-position-norm">
      <input>fcs/elevator-pos-rad</input>
      <gain>2.857142857142857</gain>
      <output>fcs/elevator-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="aileron">
    <summer name="aileron-cmd-sum-norm">
      <input>fcs/aileron-cmd-norm</input>
      <input>fcs/roll-trim-cmd-norm</input>
      <input>ap/aileron-cmd-norm</input>
      <clipto>
        <min>-1</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="aileron-norm-cmd-rad">
      <input>fcs/aileron-cmd-sum-norm</input>
      <gain>-0.35</gain>
    </pure_gain>
    <actuator name="aileron-servo-rad">
      <!-- project: +-20 deg, no servo dynamics (FDC has none) -->
      <input>fcs/aileron-norm-cmd-rad</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </actuator>
    <summer name="aileron-position">
      <input>fcs/aileron-servo-rad</input>
      <input>fcs/direct/deltaa-rad</input>
      <output>fcs/aileron-pos-rad</output>
    </summer>
    <pure_gain name="aileron-position-norm">
      <input>fcs/aileron-pos-rad</input>
      <gain>2.857142857142857</gain>
      <output>fcs/aileron-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="rudder">
    <summer name="rudder-cmd-sum-norm">
      <input>fcs/rudder-cmd-norm</input>
      <input>fcs/yaw-trim-cmd-norm</input>
      <input>ap/rudder-cmd-norm</input>
      <clipto>
        <min>-1</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="rudder-norm-cmd-rad">
      <input>fcs/rudder-cmd-sum-norm</input>
      <gain>0.35</gain>
    </pure_gain>
    <actuator name="rudder-servo-rad">
      <!-- project: +-20 deg, no servo dynamics (FDC has none) -->
      <input>fcs/rudder-norm-cmd-rad</input>
      <clipto>
        <min>-0.35</min>
        <max>0.35</max>
      </clipto>
    </actuator>
    <summer name="rudder-position">
      <input>fcs/rudder-servo-rad</input>
      <input>fcs/direct/deltar-rad</input>
      <output>fcs/rudder-pos-rad</output>
    </summer>
    <pure_gain name="rudder-position-norm">
      <input>fcs/rudder-pos-rad</input>
      <gain>2.857142857142857</gain>
      <output>fcs/rudder-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="flap">
    <summer name="flap-cmd-sum-norm">
      <input>fcs/flap-cmd-norm</input>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="flap-norm-cmd-rad">
      <input>fcs/flap-cmd-sum-norm</input>
      <gain>0.7</gain>
    </pure_gain>
    <actuator name="flap-servo-rad">
      <!-- project: 0..40 deg down, no servo dynamics (FDC has none) -->
      <input>fcs/flap-norm-cmd-rad</input>
      <clipto>
        <min>0</min>
        <max>0.7</max>
      </clipto>
    </actuator>
    <summer name="flap-position">
      <input>fcs/flap-servo-rad</input>
      <input>fcs/direct/deltaf-rad</input>
      <output>fcs/flap-pos-rad</output>
    </summer>
    <pure_gain name="flap-position-norm">
      <input>fcs/flap-pos-rad</input>
      <gain>1.4285714285714286</gain>
      <output>fcs/flap-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="aileron-sides">
    <pure_gain name="left-aileron-position-norm">
      <input>fcs/aileron-pos-norm</input>
      <gain>-1</gain>
      <output>fcs/left-aileron-pos-norm</output>
    </pure_gain>
    <pure_gain name="right-aileron-position-norm">
      <input>fcs/aileron-pos-norm</input>
      <gain>1</gain>
      <output>fcs/right-aileron-pos-norm</output>
    </pure_gain>
  </channel>
</system>
