<?xml version="1.0"?>
<!--
  Plasma actuator: two DBD banks switched on/off independently.

  Input  fcs/plasma-cmd      -1 right bank on, 0 both off, +1 left bank on, written by the Python
                             law; when law/enabled is 1 the XML law's law/command is used instead.
  Output fcs/plasma-state    the state that makes the moment (aerodynamics ROLL axis).
         plasma/authority    multiplies the moment: a constant scale times an optional sinusoidal
                             variation, authority = scale * (1 + amplitude sin(2 pi f t)).
  Timing of the variation: the systems of a frame see the time t of that frame, and the moment
  computed in it is integrated by JSBSim over the next step, [t, t + dt]. The sine is evaluated at
  t + dt/2, the midpoint of that step (the best constant over it); at 30 Hz and 1 ms steps,
  evaluating it at t would shift its phase by 5 deg.
  The law always uses the nominal authority: the point of the variation is that the law does not
  know the true moment.
-->
<system name="plasma_actuator">

  <property value="0"> fcs/plasma-cmd </property>
  <property value="1"> plasma/authority-scale </property>
  <property value="0"> plasma/sine-amplitude </property>
  <property value="0"> plasma/sine-freq-hz </property>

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
    </switch>

    <pure_gain name="fcs/plasma-state">
      <input>plasma/command</input>
      <gain>1</gain>
    </pure_gain>
  </channel>

</system>
