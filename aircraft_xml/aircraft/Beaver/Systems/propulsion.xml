<?xml version='1.0' encoding='UTF-8'?>
<system name="Beaver propulsion commands">
  <documentation>The propulsion commands (no JSBSim engine): each input the Python layer writes (its own unit), times its gain, saturated to the command's range. Start values: the trim defaults.</documentation>
  <!-- n [rpm]: FDC n (engine speed, rpm), prescribed in FDC trims (default 1800 rpm, the FDC check case) -->
  <property value="1800.0">uavtools/propulsion/input/n</property>
  <!-- pz [inHg]: FDC pz (manifold pressure, inHg): a trim unknown with gamma given, or given with gamma free -->
  <property value="20.0">uavtools/propulsion/input/pz</property>
  <channel name="propulsion commands">
    <!-- n [rpm], 1500..2300: project: engine speed range of the trims; 2300 rpm is the R-985's rated speed (FDC check case: 1800 rpm) -->
    <fcs_function name="uavtools/propulsion/command/n">
      <function>
        <sum>
          <product>
            <value>1</value>
            <property>uavtools/propulsion/input/n</property>
          </product>
          <value>0</value>
        </sum>
      </function>
      <clipto>
        <min>1500</min>
        <max>2300</max>
      </clipto>
    </fcs_function>
    <!-- pz [inHg], 10..30: project: manifold pressure range of the trims, below ambient at sea level (29.92 inHg; FDC check case: 20 inHg) -->
    <fcs_function name="uavtools/propulsion/command/pz">
      <function>
        <sum>
          <product>
            <value>1</value>
            <property>uavtools/propulsion/input/pz</property>
          </product>
          <value>0</value>
        </sum>
      </function>
      <clipto>
        <min>10</min>
        <max>30</max>
      </clipto>
    </fcs_function>
  </channel>
</system>
