<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuadrotorScenario" instantiationToken="{b5d2e8f1-7c4a-4e39-a6b0-2f1d9c3e8a57}" description="Quadrotor scenario source (reference and disturbance profiles: paper, hover, step, figure-eight, gusts, seeded random trajectories) with online tracking and control metrics (ISE, chatter, peak tilt, RMS)" author="Quadrotor FMU developers" version="0.1.0" copyright="Copyright (c) Quadrotor FMU developers" license="MIT OR Apache-2.0" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="QuadrotorScenario" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2.s">
      <BaseUnit m="2" s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m2.s" unit="m2.s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages"/>
    <Category name="logStatusWarning" description="Function calls returning fmi3Warning"/>
    <Category name="logStatusDiscard" description="Function calls returning fmi3Discard"/>
    <Category name="logStatusError" description="Function calls returning fmi3Error"/>
    <Category name="logStatusFatal" description="Function calls returning fmi3Fatal"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="43" causality="independent" variability="continuous" description="Simulation time" declaredType="s"/>
    <Float64 name="x" valueReference="0" description="plant position x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="y" valueReference="1" description="plant position y" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="z" valueReference="2" description="plant position z (up)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="phi" valueReference="3" description="plant roll" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="theta" valueReference="4" description="plant pitch" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="psi" valueReference="5" description="plant yaw" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="thrust" valueReference="6" description="controller thrust command (for peak_thrust)" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="tau_x" valueReference="7" description="controller roll torque (for chatter)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="tau_y" valueReference="8" description="controller pitch torque (for chatter)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="tau_z" valueReference="9" description="controller yaw torque (for chatter)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="omega_1" valueReference="10" description="controller rotor 1 speed command (for rotor_jitter)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="omega_2" valueReference="11" description="controller rotor 2 speed command (for rotor_jitter)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="omega_3" valueReference="12" description="controller rotor 3 speed command (for rotor_jitter)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="omega_4" valueReference="13" description="controller rotor 4 speed command (for rotor_jitter)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="x_ref" valueReference="14" description="reference x at the communication point" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y_ref" valueReference="15" description="reference y at the communication point" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z_ref" valueReference="16" description="reference z (up) at the communication point" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="psi_ref" valueReference="17" description="reference yaw at the communication point" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="d_x" valueReference="18" description="disturbance acceleration d1 on x (disturbance_gain times the profile; 0 if disturbance is false)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="d_y" valueReference="19" description="disturbance acceleration d2 on y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="d_z" valueReference="20" description="disturbance acceleration d3 on z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="d_phi" valueReference="21" description="disturbance acceleration d4 on roll" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="d_theta" valueReference="22" description="disturbance acceleration d5 on pitch" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="d_psi" valueReference="23" description="disturbance acceleration d6 on yaw" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="ise.x" valueReference="24" description="sum over the steps of e_x^2 h, e = reference(t_k) - x (rectangle rule)" causality="output" variability="continuous" initial="calculated" declaredType="m2.s"/>
    <Float64 name="ise.y" valueReference="25" description="sum over the steps of e_y^2 h" causality="output" variability="continuous" initial="calculated" declaredType="m2.s"/>
    <Float64 name="ise.z" valueReference="26" description="sum over the steps of e_z^2 h" causality="output" variability="continuous" initial="calculated" declaredType="m2.s"/>
    <Float64 name="chatter" valueReference="27" description="mean over the steps k &gt;= 1 with t_k &gt;= chatter_start of |dtau_x| + |dtau_y| + |dtau_z| between consecutive steps (0 before any)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="peak_tilt" valueReference="28" description="max over the steps of acos(cos(phi) cos(theta))" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="max_error" valueReference="29" description="max over the steps and x, y, z of |e|" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rms.x" valueReference="30" description="sqrt(mean e_x^2) over the steps with t_k &gt;= rms_start (0 before any)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rms.y" valueReference="31" description="sqrt(mean e_y^2) over the steps with t_k &gt;= rms_start" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rms.z" valueReference="32" description="sqrt(mean e_z^2) over the steps with t_k &gt;= rms_start" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="peak_thrust" valueReference="33" description="max over the steps of the thrust input (0 before any)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.norm" valueReference="34" description="sqrt(mean |e|^2) over the steps with t_k &gt;= rms_start, |e| the position error norm (tuning protocol 2&apos;s f1 term; 0 before any)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rotor_jitter" valueReference="35" description="mean over the steps k &gt;= 1 with t_k &gt;= chatter_start of the sum over the rotors of |d omega_i| between consecutive steps (rotor-speed mode&apos;s chatter; 0 before any)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Int32 name="scenario" valueReference="36" description="1 paper (helix + paper disturbances), 2 hover at (0, 0, 1), 3 step (0, 0, 0) -&gt; (1, 1, 1) at t = 1 s, 4 figure-eight x = sin(0.5t), y = 0.5 sin(t), z = 1, 5 gusts (hover + eight 1-cosine gusts), 6 random (a smooth trajectory about the hover point drawn from seed)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Boolean name="disturbance" valueReference="37" description="output the scenario&apos;s disturbance profile (false: zeros)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="disturbance_gain" valueReference="38" description="multiplies the disturbance profile" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="chatter_start" valueReference="39" description="start of the chatter window" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="3"/>
    <Float64 name="rms_start" valueReference="40" description="start of the RMS window" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="10"/>
    <Float64 name="stop_time" valueReference="41" description="the scenario&apos;s default stop time (paper, figure8 and random 40 s, hover and step 10 s, gusts 20 s); the metrics cover the steps actually done" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Int32 name="seed" valueReference="42" description="the random scenario&apos;s draw (its 32 bits; xoshiro256** seeded by SplitMix64: the same trajectory on every platform); the other scenarios ignore it" causality="parameter" variability="fixed" initial="exact" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies="" dependenciesKind=""/>
    <Output valueReference="15" dependencies="" dependenciesKind=""/>
    <Output valueReference="16" dependencies="" dependenciesKind=""/>
    <Output valueReference="17" dependencies="" dependenciesKind=""/>
    <Output valueReference="18" dependencies="" dependenciesKind=""/>
    <Output valueReference="19" dependencies="" dependenciesKind=""/>
    <Output valueReference="20" dependencies="" dependenciesKind=""/>
    <Output valueReference="21" dependencies="" dependenciesKind=""/>
    <Output valueReference="22" dependencies="" dependenciesKind=""/>
    <Output valueReference="23" dependencies="" dependenciesKind=""/>
    <Output valueReference="24" dependencies="" dependenciesKind=""/>
    <Output valueReference="25" dependencies="" dependenciesKind=""/>
    <Output valueReference="26" dependencies="" dependenciesKind=""/>
    <Output valueReference="27" dependencies="" dependenciesKind=""/>
    <Output valueReference="28" dependencies="" dependenciesKind=""/>
    <Output valueReference="29" dependencies="" dependenciesKind=""/>
    <Output valueReference="30" dependencies="" dependenciesKind=""/>
    <Output valueReference="31" dependencies="" dependenciesKind=""/>
    <Output valueReference="32" dependencies="" dependenciesKind=""/>
    <Output valueReference="33" dependencies="" dependenciesKind=""/>
    <Output valueReference="34" dependencies="" dependenciesKind=""/>
    <Output valueReference="35" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="14" dependencies="36 42" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="36 42" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="36 42" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="36 42" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="18" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="36 37 38" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="25" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="26" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="27" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="28" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="29" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="30" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="31" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="32" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="33" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="34" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="35" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="41" dependencies="36" dependenciesKind="dependent"/>
  </ModelStructure>
</fmiModelDescription>
