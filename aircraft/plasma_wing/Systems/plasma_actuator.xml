<?xml version="1.0"?>
<!--
  Plasma actuator: two DBD banks switched on/off independently.

  Input  fcs/plasma-cmd      -1 right bank on, 0 both off, +1 left bank on, written by the Python
                             law; when law/enabled is 1 the XML law's law/command is used instead,
                             when compensated/enabled is 1 the compensated XML law's
                             compensated/command (Systems/compensated_law.xml).
  Output fcs/plasma-state    the state that makes the moment (aerodynamics ROLL axis).
         plasma/authority    multiplies the moment: a constant scale times an optional sinusoidal
                             variation, authority = scale * (1 + amplitude sin(2 pi f t)).
  Timing of the variation: the systems of a frame see the time t of that frame, and the moment
  computed in it is integrated by JSBSim over the next step, [t, t + dt]. The sine is evaluated at
  t + dt/2, the midpoint of that step (the best constant over it); at 30 Hz and 1 ms steps,
  evaluating it at t would shift its phase by 5 deg.
  Lag: with plasma/lag-s > 0 the state follows the command through a first-order lag of that time
  constant (physical dynamics; default there 2 c / U = 0.04 s, see plasma_fcs.runs.case); 0, the
  default, switches instantly as the paper assumes.
  The law always uses the nominal authority: the point of the variation is that the law does not
  know the true moment.
-->
<system name="plasma_actuator">

  <property value="0"> fcs/plasma-cmd </property>
  <property value="1"> plasma/authority-scale </property>
  <property value="0"> plasma/sine-amplitude </property>
  <property value="0"> plasma/sine-freq-hz </property>
  <property value="0"> plasma/lag-s </property>

  <channel name="plasma">
    <fcs_function name="plasma/authority">
      <function>
        <product>
          <property>plasma/authority-scale</property>
          <sum>
            <value>1</value>
            <product>
              <property>plasma/sine-amplitude</property>
              <sin>
                <product>
                  <value>6.283185307179586</value>
                  <property>plasma/sine-freq-hz</property>
                  <sum>
                    <property>simulation/sim-time-sec</property>
                    <product>
                      <value>0.5</value>
                      <property>simulation/dt</property>
                    </product>
                  </sum>
                </product>
              </sin>
            </product>
          </sum>
        </product>
      </function>
    </fcs_function>

    <switch name="plasma/command">
      <default value="fcs/plasma-cmd"/>
      <test value="law/command">
        law/enabled GE 0.5
      </test>
      <test value="compensated/command">
        compensated/enabled GE 0.5
      </test>
    </switch>

    <!-- The lag, discretised exactly for a command held over each step:
           x(t + dt) = x + (command - x) (1 - exp(-dt / lag)),
         restarting from 0 (banks off) at t = 0. Written out rather than as a JSBSim lag_filter
         because run_ic does not reset a filter's past states: a reused rig would start from the
         end of its previous run. The function reads its own previous output. -->
    <fcs_function name="plasma/state-lagged">
      <function>
        <ifthen>
          <eq><property>simulation/sim-time-sec</property><value>0</value></eq>
          <value>0</value>
          <sum>
            <property>plasma/state-lagged</property>
            <product>
              <difference>
                <property>plasma/command</property>
                <property>plasma/state-lagged</property>
              </difference>
              <difference>
                <value>1</value>
                <exp>
                  <quotient>
                    <product><value>-1</value><property>simulation/dt</property></product>
                    <max><property>plasma/lag-s</property><value>1e-9</value></max>
                  </quotient>
                </exp>
              </difference>
            </product>
          </sum>
        </ifthen>
      </function>
    </fcs_function>

    <switch name="fcs/plasma-state">
      <default value="plasma/command"/>
      <test value="plasma/state-lagged">
        plasma/lag-s GT 0
      </test>
    </switch>
  </channel>

</system>
