<?xml version="1.0"?>
<!--
  Sensors on the bank angle and the roll rate (beyond the paper, which feeds the law the true
  state). Every law reads sensors/phi-rad and sensors/p-rad_sec; with the defaults below (no
  noise, no quantisation) they equal the true state bit for bit.

  Noise. A JSBSim <sensor> reads its noise amplitude from the XML once, at load time, so a run's
  noise level cannot be set on the component itself. Each channel therefore has a unit-variance
  Gaussian <sensor> on a constant zero input, and the run's standard deviation
  (sensors/phi-noise-rad, sensors/p-noise-rad_sec) scales it. The generator is JSBSim's own:
  writing simulation/randomseed re-seeds it (the rig does so before every run, from the run's
  seed), so the same seed gives the same noise, whichever process or order flies the run.

  Quantisation (sensors/bits = N > 0) is done as JSBSim's sensor does it,
      y = min + granularity int((x - min) / granularity),  granularity = (max - min) / 2^N,
  over the stated ranges [-pi, pi] rad for phi and [-2, 2] rad/s for p (3.5 times the largest
  roll rate of a 90 deg roll at alpha = 24 deg), in an fcs_function because, like the noise, a
  <sensor>'s bits are fixed at load time. Input beyond the range clips to it.

  Delay: a <sensor>'s <delay> is also fixed at load (in frames); the rig applies the run's delay,
  a whole number of steps, to these outputs (plasma_fcs.fdm.door).
-->
<system name="sensors">

  <property value="0"> sensors/phi-noise-rad </property>
  <property value="0"> sensors/p-noise-rad_sec </property>
  <property value="0"> sensors/bits </property>
  <property value="0"> sensors/zero </property>
  <property value="0"> sensors/enabled </property>

  <!-- Runs only when sensors/enabled is 1 (the rig sets it for a run with sensors), so that the
       runs that feed the law the true state pay nothing for it. -->
  <channel name="sensors" execute="sensors/enabled">

    <sensor name="sensors/phi-unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1 </noise>
    </sensor>
    <sensor name="sensors/p-unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1 </noise>
    </sensor>

    <fcs_function name="sensors/phi-noisy-rad">
      <function>
        <sum>
          <property>attitude/phi-rad</property>
          <product>
            <property>sensors/phi-noise-rad</property>
            <property>sensors/phi-unit-noise</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="sensors/p-noisy-rad_sec">
      <function>
        <sum>
          <property>velocities/p-rad_sec</property>
          <product>
            <property>sensors/p-noise-rad_sec</property>
            <property>sensors/p-unit-noise</property>
          </product>
        </sum>
      </function>
    </fcs_function>

    <fcs_function name="sensors/phi-rad">
      <function>
        <ifthen>
          <gt><property>sensors/bits</property><value>0</value></gt>
          <sum>
            <value>-3.141592653589793</value>
            <product>
              <quotient>
                <value>6.283185307179586</value>
                <pow><value>2</value><property>sensors/bits</property></pow>
              </quotient>
              <integer>
                <quotient>
                  <difference>
                    <min><max><property>sensors/phi-noisy-rad</property><value>-3.141592653589793</value></max><value>3.141592653589793</value></min>
                    <value>-3.141592653589793</value>
                  </difference>
                  <quotient>
                    <value>6.283185307179586</value>
                    <pow><value>2</value><property>sensors/bits</property></pow>
                  </quotient>
                </quotient>
              </integer>
            </product>
          </sum>
          <property>sensors/phi-noisy-rad</property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="sensors/p-rad_sec">
      <function>
        <ifthen>
          <gt><property>sensors/bits</property><value>0</value></gt>
          <sum>
            <value>-2</value>
            <product>
              <quotient>
                <value>4</value>
                <pow><value>2</value><property>sensors/bits</property></pow>
              </quotient>
              <integer>
                <quotient>
                  <difference>
                    <min><max><property>sensors/p-noisy-rad_sec</property><value>-2</value></max><value>2</value></min>
                    <value>-2</value>
                  </difference>
                  <quotient>
                    <value>4</value>
                    <pow><value>2</value><property>sensors/bits</property></pow>
                  </quotient>
                </quotient>
              </integer>
            </product>
          </sum>
          <property>sensors/p-noisy-rad_sec</property>
        </ifthen>
      </function>
    </fcs_function>

  </channel>

</system>
