<?xml version='1.0' encoding='UTF-8'?>
<system name="Aerosonde table engine">
  <documentation>Engine AerosondePiston: manifold pressure MAP = MAP_idle + throttle*(MAP_full - MAP_idle) kPa (project: AeroSim's intake block is not in the published configuration (aerosonde.json engine note); the throttle lever spans the tables' manifold pressures linearly, from idle to full (medium confidence)); density correction k = (p/p_ref)*sqrt(T_ref/T) (project: the density correction of piston-engine power to the tables' sea-level reference, p/pSL sqrt(TSL/T) (AeroSim's block not published; medium confidence)); shaft power P = k * P_table(rpm, MAP) and fuel flow k * F_table(rpm, MAP), both tables held at their ends. Below the tables' lowest speed (1500 rpm) the torque is the torque there, P_table(lowest)/omega_lowest, so that the engine starts from rest without JSBSim's P/omega blowing up. No fuel on board: no power and no flow. JSBSim's electric engine delivers the power: throttle-pos-norm = P_cmd/P_rated with P_cmd = torque * max(omega, 0.01 rad/s), the speed JSBSim's propeller divides by.</documentation>
  <channel name="engine">
    <fcs_function name="fcs/engine-throttle-norm">
      <!-- AeroSim throttle 0..1: saturation only -->
      <function>
        <property>fcs/throttle-cmd-norm</property>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>
    <fcs_function name="propulsion/engine/ambient-pressure-pa">
      <function>
        <product>
          <property>atmosphere/P-psf</property>
          <value>47.88025898033584</value>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/ambient-temperature-k">
      <function>
        <product>
          <property>atmosphere/T-R</property>
          <value>0.5555555555555556</value>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/manifold-pressure-kpa">
      <!-- MAP_idle + throttle*(MAP_full - MAP_idle) [kPa]: project: AeroSim's intake block is not in the published configuration (aerosonde.json engine note); the throttle lever spans the tables' manifold pressures linearly, from idle to full (medium confidence) -->
      <!-- p_ref = 102300 Pa: AS pSL -->
      <!-- T_ref = 291.15 K: AS TSL -->
      <!-- MAP_idle = 60 kPa: project: the lowest manifold pressure of AS's tables (throttle 0) -->
      <!-- MAP_full = 100 kPa: project: the highest manifold pressure of AS's tables (throttle 1) -->
      <function>
        <sum>
          <value>60</value>
          <product>
            <property>fcs/engine-throttle-norm</property>
            <value>40</value>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/density-correction">
      <!-- (p/p_ref)*sqrt(T_ref/T) [1]: project: the density correction of piston-engine power to the tables' sea-level reference, p/pSL sqrt(TSL/T) (AeroSim's block not published; medium confidence) -->
      <!-- p_ref = 102300 Pa: AS pSL -->
      <!-- T_ref = 291.15 K: AS TSL -->
      <!-- MAP_idle = 60 kPa: project: the lowest manifold pressure of AS's tables (throttle 0) -->
      <!-- MAP_full = 100 kPa: project: the highest manifold pressure of AS's tables (throttle 1) -->
      <function>
        <product>
          <quotient>
            <property>propulsion/engine/ambient-pressure-pa</property>
            <value>102300</value>
          </quotient>
          <sqrt>
            <quotient>
              <value>291.15</value>
              <property>propulsion/engine/ambient-temperature-k</property>
            </quotient>
          </sqrt>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/table-speed-rpm">
      <function>
        <max>
          <property>propulsion/engine/propeller-rpm</property>
          <value>1500</value>
        </max>
      </function>
    </fcs_function>
    <!-- no fuel, no power and no flow -->
    <fcs_function name="propulsion/engine/torque-nm">
      <!-- torque: AS Power (rows RPM, columns MAP) (rows rpm, columns kPa, W) -->
      <function>
        <product>
          <property>propulsion/engine/density-correction</property>
          <table>
            <independentVar lookup="row">propulsion/engine/table-speed-rpm</independentVar>
            <independentVar lookup="column">propulsion/engine/manifold-pressure-kpa</independentVar>
            <tableData>
                      60          70          80          90          92          94          96          98         100
        1500       18.85       47.12       65.97       67.54       69.12       67.54       67.54       69.12       86.39
        2100       59.38       98.96      127.55      149.54      151.74      160.54      178.13      200.12      224.31
        2800       93.83      149.54      187.66       237.5      249.23       255.1      307.88      366.52      398.77
        3500      109.96      161.27      245.57      307.88       326.2      351.86       421.5      491.14      531.45
        4500      164.93      245.04      339.29      438.25      447.68       494.8      565.49      673.87      772.83
        5100      181.58      245.67      389.87      496.69      528.73      571.46      662.25      822.47      993.37
        5500      184.31      293.74      403.17      535.64       570.2      622.04      748.75      956.09     1059.76
        6000      163.36      276.46      420.97      565.49      609.47      691.15       860.8     1130.97     1193.81
        7000      124.62      249.23      417.83      586.43      645.07      762.36      996.93     1246.17     1429.42
</tableData>
          </table>
          <!-- / omega, omega held at the tables' lowest speed -->
          <quotient>
            <value>9.549296585513721</value>
            <property>propulsion/engine/table-speed-rpm</property>
          </quotient>
          <gt>
            <property>propulsion/fuel/mass-kg</property>
            <value>0</value>
          </gt>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/fuel-flow-g_hr">
      <!-- fuel flow: AS FuelFlow (rows RPM, columns MAP) (rows rpm, columns kPa, g/h) -->
      <function>
        <product>
          <property>propulsion/engine/density-correction</property>
          <table>
            <independentVar lookup="row">propulsion/engine/table-speed-rpm</independentVar>
            <independentVar lookup="column">propulsion/engine/manifold-pressure-kpa</independentVar>
            <tableData>
                      60          70          80          90          92          94          96          98         100
        1500          31          32          46          53          55          57          65          73          82
        2100          40          44          54          69          74          80          92         103         111
        2800          50          63          69          92          95          98         126         145         153
        3500          66          75          87         110         117         127         150         175         190
        4500          83          98         115         143         148         162         191         232         246
        5100          93         102         130         159         167         182         208         260         310
        5500         100         118         137         169         178         190         232         287         313
        6000         104         126         151         184         191         206         253         326         337
        7000         123         144         174         210         217         244         321         400         408
</tableData>
          </table>
          <!-- x rpm / the tables' lowest speed below it: the fuel per revolution of the lowest speed (as the torque) -->
          <min>
            <quotient>
              <property>propulsion/engine/propeller-rpm</property>
              <value>1500</value>
            </quotient>
            <value>1</value>
          </min>
          <gt>
            <property>propulsion/fuel/mass-kg</property>
            <value>0</value>
          </gt>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/shaft-power-watts">
      <function>
        <product>
          <property>propulsion/engine/torque-nm</property>
          <property>propulsion/engine/propeller-rpm</property>
          <value>0.10471975511965977</value>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/engine/power-fraction">
      <function>
        <product>
          <property>propulsion/engine/torque-nm</property>
          <max>
            <product>
              <property>propulsion/engine/propeller-rpm</property>
              <value>0.10471975511965977</value>
            </product>
            <value>0.01</value>
          </max>
          <!-- x 745.7/745.69987: JSBSim turns watts into hp with 745.7, the propeller hp into ft lbf/s with 550; this makes the delivered power exact -->
          <value>0.0003497922836573619</value>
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
