<?xml version="1.0"?>
<!--
  Roll rig: the wing is held in a steady freestream and is free to roll only.

  * Translation frozen: both translational integrators set to 0 (none). JSBSim still computes the
    translational accelerations but never integrates them, so u, v, w and the position stay constant
    to round-off. These integrator properties are tied inside JSBSim: a <property value=...>
    declaration cannot set them, a switch whose output is the property can, and it holds from the
    first frame (run_ic evaluates the systems before the first integration step).
  * Rotational integrators: rate by rectangular Euler (1), attitude by 2nd-order Adams-Bashforth
    (3). With a roll acceleration that is constant over each step this pair reproduces the exact
    double integrator, phi(k+1) = phi(k) + p(k) dt + a(k-1) dt^2 / 2, so the rig follows
    phi = a t^2 / 2 to round-off under a held command (JSBSim's defaults, Euler/Euler, lag it by
    a dt t / 2, 3e-4 rad after 2 s at dt = 1 ms).
  * rig/alpha-deg: the case's angle of attack.
  * rig/roll-axis: 0 (default) wind-axis roll - the body x-axis lies along the freestream and the
    wing's angle of attack stays rig/alpha-deg while it rolls (the paper's assumption); 1 body-axis
    roll - the body is pitched up by alpha and rolls about its own x-axis, so its angle of attack
    trades into sideslip (alpha 6 deg -> 2.9 deg at phi = 61 deg). rig/alpha-effective-deg is the
    angle the wing tables are indexed by: rig/alpha-deg, or atan2(w, u) in body-axis roll.
  * rig/dynamics: 0 (default) the paper's, 1 physical (Systems/physical_roll.xml).
  * rig/p-deg_sec: the roll rate in deg/s for the outputs (JSBSim has no such property).
-->
<system name="roll_rig">

  <property value="12.0"> rig/alpha-deg </property>
  <property value="0"> rig/roll-axis </property>
  <property value="0"> rig/dynamics </property>

  <channel name="rig">
    <switch name="rig/integrator-rate-translational">
      <default value="0"/>
      <output>simulation/integrator/rate/translational</output>
    </switch>
    <switch name="rig/integrator-position-translational">
      <default value="0"/>
      <output>simulation/integrator/position/translational</output>
    </switch>
    <switch name="rig/integrator-rate-rotational">
      <default value="1"/>
      <output>simulation/integrator/rate/rotational</output>
    </switch>
    <switch name="rig/integrator-position-rotational">
      <default value="3"/>
      <output>simulation/integrator/position/rotational</output>
    </switch>

    <fcs_function name="rig/alpha-effective-deg">
      <function>
        <ifthen>
          <ge><property>rig/roll-axis</property><value>0.5</value></ge>
          <product>
            <value>57.29577951308232</value>
            <atan2>
              <property>velocities/w-fps</property>
              <property>velocities/u-fps</property>
            </atan2>
          </product>
          <property>rig/alpha-deg</property>
        </ifthen>
      </function>
    </fcs_function>

    <fcs_function name="rig/p-deg_sec">
      <function>
        <product>
          <property>velocities/p-rad_sec</property>
          <value>57.29577951308232</value>
        </product>
      </function>
    </fcs_function>
  </channel>

</system>
