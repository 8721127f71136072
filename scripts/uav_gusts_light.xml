<?xml version="1.0"?>
<!--
  Free flight in turbulence (issue 13): the plasma UAV (aircraft/plasma_uav) trimmed in level
  flight at 15 m/s by JSBSim's own trim (the event at t = 0, plasma off, still air), then at t = 1 s:
  * the inner loops of Systems/uav_autopilot.xml engage, holding the trim's pitch attitude
    (elevator), airspeed (throttle), and coordinating with the rudder; their references are
    copied from the trimmed state by the event's functions;
  * JSBSim's MIL-F-8785C turbulence switches on: atmosphere/turb-type 3 (MIL-STD-1797A discrete
    Dryden), light intensity at low altitude (wind speed at 20 ft 15 kt = 25.32 ft/s, MIL-F-8785C
    Fig. 11; severity index 3, the 10^-2 probability of exceedance, which JSBSim uses only above
    1000 ft), the turbulence's own generator seeded with atmosphere/randomseed 1;
  * the paper's bang-bang law in its JSBSim system (bang_bang_law.xml, shared with the rig)
    engages and holds the wings level (law/target-deg 0) through the plasma banks alone.
  The UAV flies at 100 m over terrain at 0 ft, so the altitude above sea level FGWinds evaluates
  the model at is the height above ground the specification means (plasma_fcs.runs.turbulence).

  Run it with the stock jsbsim runner from a checkout (simulation rate 1000, as the README says for
  every script), or with "plasma-fcs script uav_gusts_light" from the installed package.
-->
<runscript name="uav_gusts_light">
  <use aircraft="plasma_uav" initialize="uav_level_15"/>
  <run start="0.0" end="61.0" dt="0.001">
    <property value="0"> law/enabled </property>
    <property value="0"> law/target-deg </property>
    <event name="trim">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="simulation/do_simple_trim" value="0"/>
    </event>
    <event name="inner loops, turbulence and the law">
      <condition> simulation/sim-time-sec ge 1.0 </condition>
      <set name="autopilot/theta-ref-rad"><function><property>attitude/theta-rad</property></function></set>
      <set name="autopilot/airspeed-ref-fps"><function><property>velocities/vt-fps</property></function></set>
      <set name="autopilot/throttle-trim-norm"><function><property>fcs/throttle-cmd-norm</property></function></set>
      <set name="autopilot/coordination" value="1"/>
      <set name="autopilot/enabled" value="1"/>
      <set name="atmosphere/randomseed" value="1"/>
      <set name="atmosphere/turb-type" value="3"/>
      <set name="atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps" value="25.3172"/>
      <set name="atmosphere/turbulence/milspec/severity" value="3"/>
      <set name="law/enabled" value="1"/>
    </event>
  </run>
  <output name="uav_gusts_light.csv" type="CSV" rate="100">
    <property caption="time_s"> simulation/sim-time-sec </property>
    <property caption="phi_deg"> attitude/phi-deg </property>
    <property caption="p_deg_s"> uav/p-deg_sec </property>
    <property caption="target_deg"> law/target-deg </property>
    <property caption="u"> fcs/plasma-state </property>
    <property caption="theta_deg"> attitude/theta-deg </property>
    <property caption="beta_deg"> aero/beta-deg </property>
    <property caption="altitude_m"> position/h-sl-meters </property>
    <property caption="airspeed_m_s"> uav/airspeed-m_s </property>
    <property caption="elevator_rad"> fcs/elevator-pos-rad </property>
    <property caption="throttle"> fcs/throttle-pos-norm </property>
    <property caption="rudder_rad"> fcs/rudder-pos-rad </property>
    <property caption="turb_p_rad_s"> atmosphere/p-turb-rad_sec </property>
    <property caption="turb_down_fps"> atmosphere/turb-down-fps </property>
  </output>
</runscript>
