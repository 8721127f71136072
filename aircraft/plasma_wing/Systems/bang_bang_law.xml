<?xml version="1.0"?>
<!--
  The paper's time-optimal bang-bang law (Eq. "criterion") in JSBSim flight-control components.

  Switched on by law/enabled (0: off, the Python law drives fcs/plasma-cmd; 1: this law drives the
  actuator through law/command). Target bank angle from law/target-deg.

      s = phi + p |p| / (2a) - phi_T
      u = +1 if s < 0, or s = 0 and p < 0;   u = -1 if s > 0, or s = 0 and p > 0;   u = 0 at s = p = 0
  (s = 0 with p = 0 is the target at rest, which the paper leaves open: both banks off.)

  a = M / I_x is the NOMINAL roll acceleration of the plasma moment at the case's angle of attack,
  from the model's own table at the case's alpha: law/authority-rad_sec2 = C_lp(alpha) qbar S b g / I_x
  (lbf ft per slug ft^2 is rad/s^2), g = aero/plasma/increment-scale the C_mu scaling of the plasma
  increment with airspeed (plasma_wing.xml; 1 at 15 m/s). The law never sees plasma/authority: it does not know the true moment.
  The Python path reads law/authority-rad_sec2 too, so both laws use the same number, bit for bit.

  Frame ordering and the reference. JSBSim's Run integrates first, then runs the systems, then the
  aerodynamics. A law written here would see the state of the same frame and act with no delay;
  a Python loop (read the state, write the command, run) acts one frame later. The reference is
  the Python loop - a sampled controller with a one-sample computation delay, which is also what a
  real digital controller does - and this law is made to match it: it evaluates the sample of the
  PREVIOUS frame (bank angle, roll rate and target together), held in law/*-prev by the components
  at the end of the channel (they run after the law, so the law reads last frame's values). At
  t = 0 (run_ic) there is no previous sample and the law evaluates the current one, as the Python
  loop does before run_ic. A script event that changes law/target-deg at time t_e therefore acts
  from the first sample at or after t_e, as the Python series does. The arithmetic is done in the
  same order as in plasma_fcs.laws.bang_bang, so the two laws switch at the same steps and the trajectories
  agree to 1e-12 rad in phi (tests/test_scripts.py; measured a few 1e-16 rad, one-ulp differences
  of the moment between the two runs).

  This system must come BEFORE the plasma actuator in the aircraft file, so that the actuator sees
  the command computed in the same frame.

  Three channels, so that the Python law does not pay for this one's decision (issue 22: 0.94 of
  the 6 us paper-dynamics step it was, benchmarks/xml_cost.py, docs/report-sizes.md). The first
  and the last channel run every frame: law/authority-rad_sec2 (the Python path reads it too)
  and law/target-rad, and the one-frame sample hold law/*-prev, so the held sample is the
  previous frame's whenever a script or the Python side sets law/enabled, mid-run included. Only the stateless decision between them (samples, s,
  law/command) is gated by execute="law/enabled" (non-zero: runs; the actuator's switch takes
  law/command from 0.5 up, so it never reads a command this channel did not compute in the same
  frame). While the law is disabled law/command, law/switching-rad and law/*-sample hold the
  values of the last frame it was enabled (0 if it never was): read them only with the law on.
-->
<system name="bang_bang_law">

  <property value="0"> law/enabled </property>
  <property value="10.0"> law/target-deg </property>
  <property value="0"> law/phi-prev-rad </property>
  <property value="0"> law/p-prev-rad </property>
  <property value="0"> law/target-prev-rad </property>

  <channel name="bang-bang law inputs">

    <fcs_function name="law/authority-rad_sec2">
      <function>
        <quotient>
          <product>
            <property>aero/coefficient/Clp-nominal</property>
            <property>aero/qbar-psf</property>
            <property>metrics/Sw-sqft</property>
            <property>metrics/bw-ft</property>
            <property>aero/plasma/increment-scale</property>
          </product>
          <property>inertia/ixx-slugs_ft2</property>
        </quotient>
      </function>
    </fcs_function>

    <!-- same constant as Python's math.radians: x * (pi / 180) -->
    <fcs_function name="law/target-rad">
      <function>
        <product>
          <property>law/target-deg</property>
          <value>0.017453292519943295</value>
        </product>
      </function>
    </fcs_function>

  </channel>

  <channel name="bang-bang law" execute="law/enabled">

    <!-- The sample the law acts on: the previous frame's, or the current one at t = 0. -->
    <fcs_function name="law/phi-sample-rad">
      <function>
        <ifthen>
          <eq><property>simulation/sim-time-sec</property><value>0</value></eq>
          <property>attitude/phi-rad</property>
          <property>law/phi-prev-rad</property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="law/p-sample-rad_sec">
      <function>
        <ifthen>
          <eq><property>simulation/sim-time-sec</property><value>0</value></eq>
          <property>velocities/p-rad_sec</property>
          <property>law/p-prev-rad</property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="law/target-sample-rad">
      <function>
        <ifthen>
          <eq><property>simulation/sim-time-sec</property><value>0</value></eq>
          <property>law/target-rad</property>
          <property>law/target-prev-rad</property>
        </ifthen>
      </function>
    </fcs_function>

    <!-- s = (phi + p |p| (0.5 / a)) - phi_T, in that order. The max() keeps the quotient finite
         on the reset pass, where qbar, and so a, is still 0: JSBSim's quotient returns HUGE_VAL
         for a zero divisor, and p |p| = 0 times that is NaN (SIGFPE with floating-point traps on,
         as JSBSim's own script tests run). For any real a it is a itself, so the arithmetic is
         the Python law's. -->
    <fcs_function name="law/switching-rad">
      <function>
        <difference>
          <sum>
            <property>law/phi-sample-rad</property>
            <product>
              <property>law/p-sample-rad_sec</property>
              <abs><property>law/p-sample-rad_sec</property></abs>
              <quotient>
                <value>0.5</value>
                <max><property>law/authority-rad_sec2</property><value>1e-300</value></max>
              </quotient>
            </product>
          </sum>
          <property>law/target-sample-rad</property>
        </difference>
      </function>
    </fcs_function>

    <fcs_function name="law/command">
      <function>
        <ifthen>
          <lt><property>law/switching-rad</property><value>0</value></lt>
          <value>1</value>
          <ifthen>
            <gt><property>law/switching-rad</property><value>0</value></gt>
            <value>-1</value>
            <ifthen>
              <lt><property>law/p-sample-rad_sec</property><value>0</value></lt>
              <value>1</value>
              <ifthen>
                <gt><property>law/p-sample-rad_sec</property><value>0</value></gt>
                <value>-1</value>
                <value>0</value>
              </ifthen>
            </ifthen>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>

  </channel>

  <channel name="bang-bang law sample hold">

    <!-- One-frame sample hold: these run after the law, so the law reads last frame's state;
         every frame, enabled or not, so that the law enabled mid-run starts from the held one. -->
    <pure_gain name="law/phi-prev-rad">
      <input>attitude/phi-rad</input>
      <gain>1</gain>
    </pure_gain>
    <pure_gain name="law/p-prev-rad">
      <input>velocities/p-rad_sec</input>
      <gain>1</gain>
    </pure_gain>
    <pure_gain name="law/target-prev-rad">
      <input>law/target-rad</input>
      <gain>1</gain>
    </pure_gain>

  </channel>

</system>
