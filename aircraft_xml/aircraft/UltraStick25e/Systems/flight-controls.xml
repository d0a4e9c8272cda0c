<?xml version='1.0' encoding='UTF-8'?>
<system name="UltraStick25e flight controls">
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
      <gain>0.4363323129985824</gain>
    </pure_gain>
    <actuator name="elevator-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg -->
      <input>fcs/elevator-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="elevator-position">
      <input>fcs/elevator-servo-rad</input>
      <input>fcs/direct/elevator-rad</input>
      <output>fcs/elevator-pos-rad</output>
    </summer>
    <pure_gain name="elevator-position-norm">
      <input>fcs/elevator-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/elevator-pos-norm</output>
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
      <gain>0.4363323129985824</gain>
    </pure_gain>
    <actuator name="rudder-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg -->
      <input>fcs/rudder-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="rudder-position">
      <input>fcs/rudder-servo-rad</input>
      <input>fcs/direct/rudder-rad</input>
      <output>fcs/rudder-pos-rad</output>
    </summer>
    <pure_gain name="rudder-position-norm">
      <input>fcs/rudder-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/rudder-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="l_aileron">
    <summer name="aileron-cmd-sum-norm">
      <input>fcs/aileron-cmd-norm</input>
      <input>fcs/roll-trim-cmd-norm</input>
      <input>ap/aileron-cmd-norm</input>
      <clipto>
        <min>-1</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="left-aileron-norm-cmd-rad">
      <input>fcs/aileron-cmd-sum-norm</input>
      <gain>0.4363323129985824</gain>
    </pure_gain>
    <actuator name="left-aileron-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg -->
      <input>fcs/left-aileron-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="left-aileron-position">
      <input>fcs/left-aileron-servo-rad</input>
      <input>fcs/direct/l-aileron-rad</input>
      <input>-fcs/direct/aileron-rad</input>
      <output>fcs/left-aileron-pos-rad</output>
    </summer>
    <pure_gain name="left-aileron-position-norm">
      <input>fcs/left-aileron-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/left-aileron-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="r_aileron">
    <pure_gain name="right-aileron-norm-cmd-rad">
      <input>fcs/aileron-cmd-sum-norm</input>
      <gain>-0.4363323129985824</gain>
    </pure_gain>
    <actuator name="right-aileron-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg -->
      <input>fcs/right-aileron-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="right-aileron-position">
      <input>fcs/right-aileron-servo-rad</input>
      <input>fcs/direct/r-aileron-rad</input>
      <input>fcs/direct/aileron-rad</input>
      <output>fcs/right-aileron-pos-rad</output>
    </summer>
    <pure_gain name="right-aileron-position-norm">
      <input>fcs/right-aileron-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/right-aileron-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="l_flap">
    <summer name="flap-cmd-sum-norm">
      <input>fcs/flap-cmd-norm</input>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </summer>
    <pure_gain name="left-flap-norm-cmd-rad">
      <input>fcs/flap-cmd-sum-norm</input>
      <gain>0.4363323129985824</gain>
    </pure_gain>
    <actuator name="left-flap-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg -->
      <input>fcs/left-flap-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="left-flap-position">
      <input>fcs/left-flap-servo-rad</input>
      <input>fcs/direct/l-flap-rad</input>
      <input>fcs/direct/flap-rad</input>
      <output>fcs/left-flap-pos-rad</output>
    </summer>
    <pure_gain name="left-flap-position-norm">
      <input>fcs/left-flap-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/left-flap-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="r_flap">
    <pure_gain name="right-flap-norm-cmd-rad">
      <input>fcs/flap-cmd-sum-norm</input>
      <gain>0.4363323129985824</gain>
    </pure_gain>
    <actuator name="right-flap-servo-rad">
      <!-- r765 BW 8 Hz, RateLim 150 deg/s, NegLim/PosLim -/+25 deg (mdl2014 quirk: r_flap servo uses l_flap parameters, identical) -->
      <input>fcs/right-flap-norm-cmd-rad</input>
      <lag>50.26548245743669</lag>
      <rate_limit>2.6179938779914944</rate_limit>
      <clipto>
        <min>-0.4363323129985824</min>
        <max>0.4363323129985824</max>
      </clipto>
    </actuator>
    <summer name="right-flap-position">
      <input>fcs/right-flap-servo-rad</input>
      <input>fcs/direct/r-flap-rad</input>
      <input>fcs/direct/flap-rad</input>
      <output>fcs/right-flap-pos-rad</output>
    </summer>
    <pure_gain name="right-flap-position-norm">
      <input>fcs/right-flap-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/right-flap-pos-norm</output>
    </pure_gain>
  </channel>
  <channel name="flap-mean">
    <fcs_function name="flap-mean-position">
      <function>
        <product>
          <value>0.5</value>
          <sum>
            <property>fcs/left-flap-pos-rad</property>
            <property>fcs/right-flap-pos-rad</property>
          </sum>
        </product>
      </function>
      <output>fcs/flap-pos-rad</output>
    </fcs_function>
    <pure_gain name="flap-mean-position-norm">
      <input>fcs/flap-pos-rad</input>
      <gain>2.291831180523293</gain>
      <output>fcs/flap-pos-norm</output>
    </pure_gain>
  </channel>
</system>
