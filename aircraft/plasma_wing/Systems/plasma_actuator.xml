<?xml version="1.0"?>
<!--
  Plasma actuator: two DBD banks switched on/off independently.

  Input  fcs/plasma-cmd      -1 right bank on, 0 both off, +1 left bank on (written by the Python
                             law, or by the XML law when that is enabled).
  Output fcs/plasma-state    the state that makes the moment (aerodynamics ROLL axis).
         plasma/authority    multiplies the moment: a constant scale times an optional sinusoidal
                             variation, authority = scale * (1 + amplitude sin(2 pi f t)).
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
                  <property>simulation/sim-time-sec</property>
                </product>
              </sin>
            </product>
          </sum>
        </product>
      </function>
    </fcs_function>

    <pure_gain name="fcs/plasma-state">
      <input>fcs/plasma-cmd</input>
      <gain>1</gain>
    </pure_gain>
  </channel>

</system>
