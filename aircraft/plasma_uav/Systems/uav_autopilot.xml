<?xml version="1.0"?>
<!--
  The plasma UAV's inner loops for free flight in turbulence (issue 13): pitch attitude held by
  the elevator, airspeed by the throttle, and an optional rudder turn coordinator. None of them
  touches roll: the bank angle is the plasma law's alone (hand-written, not generated; shared by
  plasma_uav and plasma_uav_tailless).

  Switched on by autopilot/enabled (the channel runs only then, so FGTrim and FGLinearization,
  and every run of issue 12, see the bare aircraft); the coordinator also needs
  autopilot/coordination 1. The references are the trim's, written by the Python door at every
  start (plasma_fcs.fdm.free_flight.FreeFlight.set_autopilot): autopilot/theta-ref-rad,
  autopilot/airspeed-ref-fps, autopilot/throttle-trim-norm. The pitch trim FGTrim found stays on
  fcs/pitch-trim-cmd-norm; the loops add to it.

  Design (numbers of the 15 m/s trim: qbar = 137.8 Pa, S = 0.9 m^2, c = 0.3 m, b = 3 m,
  Iyy = 0.410, Izz = 4.462 kg m^2, m = 6.6 kg; the derivatives in plasma_uav.xml):
  * Pitch. The elevator's pitch acceleration is M_de = qbar S c C_m_de / Iyy
    = 137.8 x 0.9 x 0.3 x (-1.466) / 0.410 = -133 rad/s^2 per rad, -46 rad/s^2 per unit of
    fcs/elevator-cmd-norm (+-1 = +-20 deg). The law
        de = Kp (theta - theta_ref) + Ki integral(theta - theta_ref) + Kq q
    with Kp = 0.20 /rad, Kq = 0.05 /(rad/s), Ki = 0.10 /(rad s) puts the attitude loop near
    sqrt(46 x 0.20) = 3 rad/s with 46 x 0.05 = 2.3 1/s of added pitch damping (on top of the
    airframe's own C_m_q), well below the short period and far above the phugoid it suppresses;
    the integral removes the steady error of a banked turn's extra lift (corner 0.5 rad/s).
    Positive error (nose high) gives positive elevator (trailing edge down, nose down).
  * Airspeed. The motor's thrust T = throttle T0 (1 - V/V_p), T0 = 30 N, V_p = 45 m/s, gives
    dT/dthrottle = 20 N at 15 m/s, 3.0 m/s^2 of u-dot per unit of throttle. The law
        throttle = throttle_trim + Kv (V_ref - V) + Kvi integral(V_ref - V),
    Kv = 0.20 per m/s (a 1.7 s speed time constant: 3.0 x 0.20 = 0.6 1/s),
    Kvi = 0.05 per m (corner 0.25 rad/s), clipped to [0, 1]. In the XML V is in ft/s, so the
    gains are multiplied by 0.3048.
  * Turn coordinator (rudder). A coordinated turn at bank phi has body yaw rate
    r_c = g sin(phi) cos(theta) / V. The law
        dr = -Kb beta + Kr (r - r_c),   Kb = 1.0 /rad, Kr = 0.5 /(rad/s),
    nulls the sideslip (positive beta needs nose right: negative rudder, C_n_dr < 0 for positive,
    trailing edge left, rudder) and damps the yaw rate about the turn's; clipped to [-1, 1]
    (+-25 deg). Its yaw authority is small (N_dr = qbar S b C_n_dr / Izz = -4.0 rad/s^2 per rad):
    the gains are chosen by their effect on the flown 20 deg turn (tests/test_gusts.py).
  Gains are JSBSim values here, not plasma: they are stated, not tuned to make plasma look good.
-->
<system name="uav_autopilot">

  <property value="0"> autopilot/enabled </property>
  <property value="1"> autopilot/coordination </property>
  <property value="0"> autopilot/theta-ref-rad </property>
  <property value="49.2126"> autopilot/airspeed-ref-fps </property>
  <property value="0"> autopilot/throttle-trim-norm </property>

  <channel name="autopilot" execute="autopilot/enabled">

    <!-- pitch attitude hold: elevator -->
    <summer name="autopilot/theta-deviation-rad">
      <input>attitude/theta-rad</input>
      <input>-autopilot/theta-ref-rad</input>
    </summer>
    <pid name="autopilot/pitch-pi">
      <input>autopilot/theta-deviation-rad</input>
      <kp> 0.20 </kp>
      <ki> 0.10 </ki>
      <kd> 0 </kd>
    </pid>
    <pure_gain name="autopilot/pitch-damper">
      <input>velocities/q-rad_sec</input>
      <gain> 0.05 </gain>
    </pure_gain>
    <summer name="autopilot/elevator-cmd">
      <input>autopilot/pitch-pi</input>
      <input>autopilot/pitch-damper</input>
      <clipto><min>-1</min><max>1</max></clipto>
      <output>fcs/elevator-cmd-norm</output>
    </summer>

    <!-- airspeed hold: throttle -->
    <summer name="autopilot/airspeed-shortfall-fps">
      <input>autopilot/airspeed-ref-fps</input>
      <input>-velocities/vt-fps</input>
    </summer>
    <pid name="autopilot/speed-pi">
      <input>autopilot/airspeed-shortfall-fps</input>
      <kp> 0.06096 </kp>  <!-- 0.20 per m/s x 0.3048 m/ft -->
      <ki> 0.01524 </ki>  <!-- 0.05 per m x 0.3048 m/ft -->
      <kd> 0 </kd>
    </pid>
    <summer name="autopilot/throttle-cmd">
      <input>autopilot/throttle-trim-norm</input>
      <input>autopilot/speed-pi</input>
      <clipto><min>0</min><max>1</max></clipto>
      <output>fcs/throttle-cmd-norm</output>
    </summer>

    <!-- turn coordinator: rudder -->
    <fcs_function name="autopilot/yaw-rate-turn-rad_sec">
      <function>
        <quotient>
          <product>
            <value>32.174</value>
            <sin><property>attitude/phi-rad</property></sin>
            <cos><property>attitude/theta-rad</property></cos>
          </product>
          <max><property>velocities/vt-fps</property><value>1</value></max>
        </quotient>
      </function>
    </fcs_function>
    <fcs_function name="autopilot/rudder-law">
      <function>
        <product>
          <property>autopilot/coordination</property>
          <sum>
            <product><value>-1.0</value><property>aero/beta-rad</property></product>
            <product>
              <value>0.5</value>
              <difference>
                <property>velocities/r-rad_sec</property>
                <property>autopilot/yaw-rate-turn-rad_sec</property>
              </difference>
            </product>
          </sum>
        </product>
      </function>
      <clipto><min>-1</min><max>1</max></clipto>
      <output>fcs/rudder-cmd-norm</output>
    </fcs_function>

  </channel>

</system>
