<?xml version='1.0' encoding='UTF-8'?>
<system name="Aerosonde fuel">
  <documentation>Fuel mass = initial-kg - burned-kg, within 0..capacity; burned-kg integrates the engine's fuel flow (hold = 1 keeps it at 0). Point mass 0 (the fuel) and the five inertia pairs 1..10 move with it so that JSBSim's mass, CG and inertia are the description's linear interpolation between empty and full (uavtools.generate.fuel).</documentation>
  <!-- initial fuel: project: 2 kg on board at load (the fuel of the Rauf et al. 2011 trims) -->
  <property value="2">propulsion/fuel/initial-kg</property>
  <property value="0">propulsion/fuel/hold</property>
  <property value="0">propulsion/fuel/burned-kg</property>
  <channel name="fuel">
    <fcs_function name="propulsion/fuel/flow-kg_sec">
      <!-- the engine's fuel flow, g/h -> kg/s -->
      <function>
        <product>
          <property>propulsion/engine/fuel-flow-g_hr</property>
          <value>2.7777777777777776e-07</value>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/burned-kg">
      <!-- burned = (1 - hold) (burned + flow dt): explicit Euler with JSBSim's step of the moment (simulation/dt, 0 in run_ic); an FCS integrator would keep the step of the load and cannot be reset -->
      <function>
        <product>
          <difference>
            <value>1</value>
            <property>propulsion/fuel/hold</property>
          </difference>
          <sum>
            <property>propulsion/fuel/burned-kg</property>
            <product>
              <property>propulsion/fuel/flow-kg_sec</property>
              <property>simulation/dt</property>
            </product>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/mass-kg">
      <function>
        <difference>
          <property>propulsion/fuel/initial-kg</property>
          <property>propulsion/fuel/burned-kg</property>
        </difference>
      </function>
      <clipto>
        <min>0</min>
        <max>5</max>
      </clipto>
    </fcs_function>
    <fcs_function name="propulsion/fuel/fuel-weight-lbs">
      <function>
        <product>
          <property>propulsion/fuel/mass-kg</property>
          <value>2.2046226218487757</value>
        </product>
      </function>
      <output>inertia/pointmass-weight-lbs[0]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/fuel-x-inches">
      <function>
        <sum>
          <value>-6.34251968503937</value>
          <product>
            <property>propulsion/fuel/mass-kg</property>
            <value>-0.02362204724409451</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[0]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/fuel-z-inches">
      <function>
        <sum>
          <value>-3.8464566929133857</value>
          <product>
            <property>propulsion/fuel/mass-kg</property>
            <value>-0.08661417322834643</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[0]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/inertia-x-distance-m">
      <!-- d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = 0.21250000000000002 kg -->
      <function>
        <sqrt>
          <max>
            <sum>
              <value>0.038376588235294426</value>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <value>-0.005920023529411825</value>
              </product>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <property>propulsion/fuel/mass-kg</property>
                <value>-7.200000000000002e-06</value>
              </product>
            </sum>
            <value>0</value>
          </max>
        </sqrt>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-1-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-x-distance-m</property>
            <value>-39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[1]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-2-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-x-distance-m</property>
            <value>39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[2]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/inertia-y-distance-m">
      <!-- d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = 0.21250000000000002 kg -->
      <function>
        <sqrt>
          <max>
            <sum>
              <value>0.008596470588235294</value>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <value>0.009152941176470598</value>
              </product>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <property>propulsion/fuel/mass-kg</property>
                <value>0</value>
              </product>
            </sum>
            <value>0</value>
          </max>
        </sqrt>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-3-y-inches">
      <function>
        <sum>
          <value>0</value>
          <product>
            <property>propulsion/fuel/inertia-y-distance-m</property>
            <value>39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Y-inches[3]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-4-y-inches">
      <function>
        <sum>
          <value>0</value>
          <product>
            <property>propulsion/fuel/inertia-y-distance-m</property>
            <value>-39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Y-inches[4]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/inertia-z-distance-m">
      <!-- d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = 0.21250000000000002 kg -->
      <function>
        <sqrt>
          <max>
            <sum>
              <value>0.008596470588235294</value>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <value>0.011153670588235307</value>
              </product>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <property>propulsion/fuel/mass-kg</property>
                <value>-9.679999999999991e-05</value>
              </product>
            </sum>
            <value>0</value>
          </max>
        </sqrt>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-5-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-z-distance-m</property>
            <value>-39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[5]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-6-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-z-distance-m</property>
            <value>39.37007874015748</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[6]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/inertia-xzp-distance-m">
      <!-- d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = 0.21250000000000002 kg -->
      <function>
        <sqrt>
          <max>
            <sum>
              <value>0.012025529411764721</value>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <value>-0.0005538117647058853</value>
              </product>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <property>propulsion/fuel/mass-kg</property>
                <value>-2.640000000000001e-05</value>
              </product>
            </sum>
            <value>0</value>
          </max>
        </sqrt>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-7-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-xzp-distance-m</property>
            <value>-27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[7]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-7-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-xzp-distance-m</property>
            <value>-27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[7]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-8-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-xzp-distance-m</property>
            <value>27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[8]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-8-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-xzp-distance-m</property>
            <value>27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[8]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/inertia-xzm-distance-m">
      <!-- d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = 0.21250000000000002 kg -->
      <function>
        <sqrt>
          <max>
            <sum>
              <value>0.012025529411764721</value>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <value>0.0005538117647058853</value>
              </product>
              <product>
                <property>propulsion/fuel/mass-kg</property>
                <property>propulsion/fuel/mass-kg</property>
                <value>2.640000000000001e-05</value>
              </product>
            </sum>
            <value>0</value>
          </max>
        </sqrt>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-9-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-xzm-distance-m</property>
            <value>-27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[9]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-9-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-xzm-distance-m</property>
            <value>27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[9]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-10-x-inches">
      <function>
        <sum>
          <value>-6.141732283464568</value>
          <product>
            <property>propulsion/fuel/inertia-xzm-distance-m</property>
            <value>27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-X-inches[10]</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel/pointmass-10-z-inches">
      <function>
        <sum>
          <value>-3.110236220472441</value>
          <product>
            <property>propulsion/fuel/inertia-xzm-distance-m</property>
            <value>-27.838849653013682</value>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-location-Z-inches[10]</output>
    </fcs_function>
  </channel>
</system>
