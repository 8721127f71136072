<?xml version="1.0"?>
<!--
  The compensated bang-bang law (issue 9) in JSBSim flight-control components: the time-optimal
  law for the paper dynamics as JSBSim samples them. Derivation: plasma_fcs.laws.compensated.compensated_law.

  Switched on by compensated/enabled (the channel runs only then; the plasma actuator takes
  compensated/command while it is 1). Target bank angle from law/target-deg, nominal authority
  from law/authority-rad_sec2 (Systems/bang_bang_law.xml), as the paper's XML law.

  Frame ordering, as in bang_bang_law.xml: the law evaluates the PREVIOUS frame's sample (held in
  compensated/*-prev* by the gains at the end of the channel), so that it acts like the Python
  loop, one frame late; at t = 0 (run_ic) it evaluates the current sample with no pending command.
  Its memory is JSBSim's own: the pending command u_k-1 is compensated/command read before it is
  recomputed (a function reading its own previous output), and p_k-1 is held one frame longer by
  compensated/p-prev2-rad_sec. The arithmetic follows plasma_fcs.laws.compensated.CompensatedLaw's lattice
  branch operation by operation, so the two paths agree to round-off (tests/test_compensated_xml.py).

  Here as in Python: the off-lattice rest band (compensated/in-band). Not here: the damped-roll and plasma-lag branch of the Python law (it needs log1p, the lag-
  equivalent state and the pulse corrections: expressible, but some thirty more functions; the
  script flies the paper dynamics), and the noise observer. The adaptive law is not written in
  XML either: its recursive least squares could be written as self-referencing functions like
  the ones below, but each estimate update would change the law's constants (1 / (a dt), the
  rest band) every frame, and matching the Python arithmetic through that to round-off was not
  attempted; it stays a Python law.

  The authority is kept within [1e-9, 1e9] rad/s^2 before it divides or multiplies: the reset pass
  gives 0 (qbar = 0) or HUGE_VAL (I_x = 0): no division by zero, no 0 x inf
  (tests/test_fp_traps.py runs every script under floating-point traps).

  This system must come BEFORE the plasma actuator in the aircraft file.
-->
<system name="compensated_law">

  <property value="0"> compensated/enabled </property>
  <property value="0.001"> compensated/initial-period-s </property>
  <property value="0"> compensated/phi-prev-rad </property>
  <property value="0"> compensated/p-prev-rad_sec </property>
  <property value="0"> compensated/p-prev2-rad_sec </property>
  <property value="0"> compensated/target-prev-rad </property>
  <property value="0"> compensated/command </property>

  <channel name="compensated law" execute="compensated/enabled">

    <!-- The law's period: JSBSim's step, except in run_ic, where JSBSim suspends integration and
         simulation/dt reads 0; there the configured period compensated/initial-period-s (set it
         to the run's dt) stands in, so that nothing divides by zero. -->
    <fcs_function name="compensated/period-s">
      <function>
        <ifthen>
          <gt><property>simulation/dt</property><value>0</value></gt>
          <property>simulation/dt</property>
          <property>compensated/initial-period-s</property>
        </ifthen>
      </function>
    </fcs_function>

    <!-- a, kept within [1e-9, 1e9] rad/s^2: the reset pass gives a = 0 (qbar = 0) or HUGE_VAL (I_x = 0, JSBSim's quotient by zero), and neither may divide or multiply a zero; any real a passes unchanged -->
    <fcs_function name="compensated/authority-rad_sec2">
      <function>
        <min><max><property>law/authority-rad_sec2</property><value>1e-9</value></max><value>1e9</value></min>
      </function>
    </fcs_function>

    <!-- same constant as Python's math.radians -->
    <fcs_function name="compensated/target-rad">
      <function>
        <product><property>law/target-deg</property><value>0.017453292519943295</value></product>
      </function>
    </fcs_function>

    <!-- the sample the law acts on: the previous frame's, or the current one at t = 0 -->
    <fcs_function name="compensated/phi-sample-rad">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><property>attitude/phi-rad</property><property>compensated/phi-prev-rad</property></ifthen>
      </function>
    </fcs_function>

    <fcs_function name="compensated/p-sample-rad_sec">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><property>velocities/p-rad_sec</property><property>compensated/p-prev-rad_sec</property></ifthen>
      </function>
    </fcs_function>

    <fcs_function name="compensated/target-sample-rad">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><property>compensated/target-rad</property><property>compensated/target-prev-rad</property></ifthen>
      </function>
    </fcs_function>

    <!-- p_k-1, the rate of the sample before (0 before the first) -->
    <fcs_function name="compensated/p-before-rad_sec">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><value>0</value><property>compensated/p-prev2-rad_sec</property></ifthen>
      </function>
    </fcs_function>

    <!-- u_k-1, the command still pending: this function's own previous output (none at t = 0) -->
    <fcs_function name="compensated/pending">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><value>0</value><property>compensated/command</property></ifthen>
      </function>
    </fcs_function>

    <!-- psi_k+1 = phi_k + dt p_k - (0.5 dt) p_k-1 (the AB2 attitude as an Euler sum) -->
    <fcs_function name="compensated/psi-rad">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><property>compensated/phi-sample-rad</property><difference><sum><property>compensated/phi-sample-rad</property><product><property>compensated/period-s</property><property>compensated/p-sample-rad_sec</property></product></sum><product><value>0.5</value><property>compensated/period-s</property><property>compensated/p-before-rad_sec</property></product></difference></ifthen>
      </function>
    </fcs_function>

    <!-- p_k+1 = p_k + dt (a u_k-1) -->
    <fcs_function name="compensated/p-rad_sec">
      <function>
        <ifthen><eq><property>simulation/sim-time-sec</property><value>0</value></eq><property>compensated/p-sample-rad_sec</property><sum><property>compensated/p-sample-rad_sec</property><product><property>compensated/period-s</property><product><property>compensated/authority-rad_sec2</property><property>compensated/pending</property></product></product></sum></ifthen>
      </function>
    </fcs_function>

    <!-- lattice units: error / (a dt^2), rate / (a dt) -->
    <fcs_function name="compensated/e-units">
      <function>
        <product><difference><property>compensated/psi-rad</property><property>compensated/target-sample-rad</property></difference><quotient><value>1.0</value><product><property>compensated/authority-rad_sec2</property><property>compensated/period-s</property><property>compensated/period-s</property></product></quotient></product>
      </function>
    </fcs_function>

    <fcs_function name="compensated/p-units">
      <function>
        <product><property>compensated/p-rad_sec</property><quotient><value>1.0</value><product><property>compensated/authority-rad_sec2</property><property>compensated/period-s</property></product></quotient></product>
      </function>
    </fcs_function>

    <!-- S = E + 0.5 P (|P| + 1): where braking straight from here stops -->
    <fcs_function name="compensated/stop-units">
      <function>
        <sum><property>compensated/e-units</property><product><value>0.5</value><property>compensated/p-units</property><sum><abs><property>compensated/p-units</property></abs><value>1.0</value></sum></product></sum>
      </function>
    </fcs_function>

    <!-- u_a = -sgn S (-sgn P on S = 0; 0 at the target at rest) -->
    <fcs_function name="compensated/accelerate">
      <function>
        <ifthen><lt><property>compensated/stop-units</property><value>0</value></lt><value>1</value><ifthen><gt><property>compensated/stop-units</property><value>0</value></gt><value>-1</value><ifthen><lt><property>compensated/p-units</property><value>0</value></lt><value>1</value><ifthen><gt><property>compensated/p-units</property><value>0</value></gt><value>-1</value><value>0</value></ifthen></ifthen></ifthen></ifthen>
      </function>
    </fcs_function>

    <fcs_function name="compensated/moved-units">
      <function>
        <sum><property>compensated/e-units</property><property>compensated/p-units</property></sum>
      </function>
    </fcs_function>

    <!-- S after one step of each candidate, times u_a: taken when at most 1/2 (QUANTUM_TOLERANCE) -->
    <fcs_function name="compensated/test-accelerate">
      <function>
        <product><sum><property>compensated/moved-units</property><product><value>0.5</value><sum><property>compensated/p-units</property><property>compensated/accelerate</property></sum><sum><abs><sum><property>compensated/p-units</property><property>compensated/accelerate</property></sum></abs><value>1.0</value></sum></product></sum><property>compensated/accelerate</property></product>
      </function>
    </fcs_function>

    <fcs_function name="compensated/test-coast">
      <function>
        <product><sum><property>compensated/moved-units</property><product><value>0.5</value><sum><property>compensated/p-units</property><value>0.0</value></sum><sum><abs><sum><property>compensated/p-units</property><value>0.0</value></sum></abs><value>1.0</value></sum></product></sum><property>compensated/accelerate</property></product>
      </function>
    </fcs_function>

    <fcs_function name="compensated/test-brake">
      <function>
        <product><sum><property>compensated/moved-units</property><product><value>0.5</value><sum><property>compensated/p-units</property><product><value>-1</value><property>compensated/accelerate</property></product></sum><sum><abs><sum><property>compensated/p-units</property><product><value>-1</value><property>compensated/accelerate</property></product></sum></abs><value>1.0</value></sum></product></sum><property>compensated/accelerate</property></product>
      </function>
    </fcs_function>

    <!-- Off the lattice (a true authority other than the assumed one): within |P| < 1 and the
         rest band LATTICE_REST_BAND_RAD = 0.005 deg (or half a quantum, if wider), one step brings
         |P| below 1/2, then the law rests. -->
    <fcs_function name="compensated/band-units">
      <function>
        <product>
          <max>
            <value>8.726646259971648e-05</value>
            <product><value>0.5</value><property>compensated/authority-rad_sec2</property><property>compensated/period-s</property><property>compensated/period-s</property></product>
          </max>
          <quotient><value>1.0</value><product><property>compensated/authority-rad_sec2</property><property>compensated/period-s</property><property>compensated/period-s</property></product></quotient>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="compensated/in-band">
      <function>
        <and>
          <gt><property>compensated/p-units</property><value>-1.0</value></gt>
          <lt><property>compensated/p-units</property><value>1.0</value></lt>
          <le><abs><property>compensated/e-units</property></abs><property>compensated/band-units</property></le>
        </and>
      </function>
    </fcs_function>

    <!-- first of u_a, 0, -u_a that passes; the law's output (after the band rule) -->
    <fcs_function name="compensated/command">
      <function>
        <ifthen><property>compensated/in-band</property><ifthen><gt><property>compensated/p-units</property><value>0.5</value></gt><value>-1</value><ifthen><lt><property>compensated/p-units</property><value>-0.5</value></lt><value>1</value><value>0</value></ifthen></ifthen><ifthen><eq><property>compensated/accelerate</property><value>0</value></eq><value>0</value><ifthen><le><property>compensated/test-accelerate</property><value>0.5</value></le><property>compensated/accelerate</property><ifthen><le><property>compensated/test-coast</property><value>0.5</value></le><value>0</value><product><value>-1</value><property>compensated/accelerate</property></product></ifthen></ifthen></ifthen></ifthen>
      </function>
    </fcs_function>

    <!-- One-frame sample holds (p twice): they run after the law, so it reads last frame's. -->
    <pure_gain name="compensated/p-prev2-rad_sec">
      <input>compensated/p-prev-rad_sec</input>
      <gain>1</gain>
    </pure_gain>
    <pure_gain name="compensated/phi-prev-rad">
      <input>attitude/phi-rad</input>
      <gain>1</gain>
    </pure_gain>
    <pure_gain name="compensated/p-prev-rad_sec">
      <input>velocities/p-rad_sec</input>
      <gain>1</gain>
    </pure_gain>
    <pure_gain name="compensated/target-prev-rad">
      <input>compensated/target-rad</input>
      <gain>1</gain>
    </pure_gain>

  </channel>

</system>
