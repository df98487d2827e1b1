<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuadrotorSensor" instantiationToken="{6e0c2a94-51d7-4b8e-93f2-7a1d4c5b8e06}" description="Quadrotor pose sensor: the true pose and rates plus a constant bias and seeded Gaussian noise per axis, one sample per communication step" author="Quadrotor FMU developers" version="0.1.0" copyright="Copyright (c) Quadrotor FMU developers" license="MIT OR Apache-2.0" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="QuadrotorSensor" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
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
    <Float64 name="time" valueReference="49" causality="independent" variability="continuous" description="Simulation time" declaredType="s"/>
    <Float64 name="x" valueReference="0" description="true position x (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="y" valueReference="1" description="true position y (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="z" valueReference="2" description="true position z (up) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="phi" valueReference="3" description="true roll phi (ZYX Euler angle) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="theta" valueReference="4" description="true pitch theta (ZYX Euler angle) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="psi" valueReference="5" description="true yaw psi (ZYX Euler angle, not wrapped) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="vx" valueReference="6" description="true velocity dx/dt (world frame) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="vy" valueReference="7" description="true velocity dy/dt (world frame) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="vz" valueReference="8" description="true velocity dz/dt (world frame, up) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="phi_dot" valueReference="9" description="true Euler-angle rate dphi/dt (not the body rate p) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="theta_dot" valueReference="10" description="true Euler-angle rate dtheta/dt (not the body rate q) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="psi_dot" valueReference="11" description="true Euler-angle rate dpsi/dt (not the body rate r) (the plant&apos;s output)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="measured.x" valueReference="12" description="measured position x: x + bias.x + sigma.x times this step&apos;s standard normal deviate (exactly x when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="measured.y" valueReference="13" description="measured position y: y + bias.y + sigma.y times this step&apos;s standard normal deviate (exactly y when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="measured.z" valueReference="14" description="measured position z (up): z + bias.z + sigma.z times this step&apos;s standard normal deviate (exactly z when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="measured.phi" valueReference="15" description="measured roll phi (ZYX Euler angle): phi + bias.phi + sigma.phi times this step&apos;s standard normal deviate (exactly phi when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="measured.theta" valueReference="16" description="measured pitch theta (ZYX Euler angle): theta + bias.theta + sigma.theta times this step&apos;s standard normal deviate (exactly theta when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="measured.psi" valueReference="17" description="measured yaw psi (ZYX Euler angle, not wrapped): psi + bias.psi + sigma.psi times this step&apos;s standard normal deviate (exactly psi when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="measured.vx" valueReference="18" description="measured velocity dx/dt (world frame): vx + bias.vx + sigma.vx times this step&apos;s standard normal deviate (exactly vx when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="measured.vy" valueReference="19" description="measured velocity dy/dt (world frame): vy + bias.vy + sigma.vy times this step&apos;s standard normal deviate (exactly vy when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="measured.vz" valueReference="20" description="measured velocity dz/dt (world frame, up): vz + bias.vz + sigma.vz times this step&apos;s standard normal deviate (exactly vz when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="measured.phi_dot" valueReference="21" description="measured Euler-angle rate dphi/dt (not the body rate p): phi_dot + bias.phi_dot + sigma.phi_dot times this step&apos;s standard normal deviate (exactly phi_dot when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="measured.theta_dot" valueReference="22" description="measured Euler-angle rate dtheta/dt (not the body rate q): theta_dot + bias.theta_dot + sigma.theta_dot times this step&apos;s standard normal deviate (exactly theta_dot when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="measured.psi_dot" valueReference="23" description="measured Euler-angle rate dpsi/dt (not the body rate r): psi_dot + bias.psi_dot + sigma.psi_dot times this step&apos;s standard normal deviate (exactly psi_dot when that error is 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="sigma.x" valueReference="24" description="standard deviation of the Gaussian noise on the position x, in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="sigma.y" valueReference="25" description="standard deviation of the Gaussian noise on the position y, in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="sigma.z" valueReference="26" description="standard deviation of the Gaussian noise on the position z (up), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="sigma.phi" valueReference="27" description="standard deviation of the Gaussian noise on the roll phi (ZYX Euler angle), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="sigma.theta" valueReference="28" description="standard deviation of the Gaussian noise on the pitch theta (ZYX Euler angle), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="sigma.psi" valueReference="29" description="standard deviation of the Gaussian noise on the yaw psi (ZYX Euler angle, not wrapped), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="sigma.vx" valueReference="30" description="standard deviation of the Gaussian noise on the velocity dx/dt (world frame), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="sigma.vy" valueReference="31" description="standard deviation of the Gaussian noise on the velocity dy/dt (world frame), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="sigma.vz" valueReference="32" description="standard deviation of the Gaussian noise on the velocity dz/dt (world frame, up), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="sigma.phi_dot" valueReference="33" description="standard deviation of the Gaussian noise on the Euler-angle rate dphi/dt (not the body rate p), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="sigma.theta_dot" valueReference="34" description="standard deviation of the Gaussian noise on the Euler-angle rate dtheta/dt (not the body rate q), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="sigma.psi_dot" valueReference="35" description="standard deviation of the Gaussian noise on the Euler-angle rate dpsi/dt (not the body rate r), in [0, 1e6] (0: none)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="bias.x" valueReference="36" description="constant error added to the position x, in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="bias.y" valueReference="37" description="constant error added to the position y, in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="bias.z" valueReference="38" description="constant error added to the position z (up), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0"/>
    <Float64 name="bias.phi" valueReference="39" description="constant error added to the roll phi (ZYX Euler angle), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="bias.theta" valueReference="40" description="constant error added to the pitch theta (ZYX Euler angle), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="bias.psi" valueReference="41" description="constant error added to the yaw psi (ZYX Euler angle, not wrapped), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="bias.vx" valueReference="42" description="constant error added to the velocity dx/dt (world frame), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="bias.vy" valueReference="43" description="constant error added to the velocity dy/dt (world frame), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="bias.vz" valueReference="44" description="constant error added to the velocity dz/dt (world frame, up), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="bias.phi_dot" valueReference="45" description="constant error added to the Euler-angle rate dphi/dt (not the body rate p), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="bias.theta_dot" valueReference="46" description="constant error added to the Euler-angle rate dtheta/dt (not the body rate q), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="bias.psi_dot" valueReference="47" description="constant error added to the Euler-angle rate dpsi/dt (not the body rate r), in [-1e6, 1e6]" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Int32 name="seed" valueReference="48" description="seed of the noise stream (its 32 bits; xoshiro256** seeded by SplitMix64, polar-method normals: the same numbers on every platform)" causality="parameter" variability="fixed" initial="exact" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="13" dependencies="1" dependenciesKind="dependent"/>
    <Output valueReference="14" dependencies="2" dependenciesKind="dependent"/>
    <Output valueReference="15" dependencies="3" dependenciesKind="dependent"/>
    <Output valueReference="16" dependencies="4" dependenciesKind="dependent"/>
    <Output valueReference="17" dependencies="5" dependenciesKind="dependent"/>
    <Output valueReference="18" dependencies="6" dependenciesKind="dependent"/>
    <Output valueReference="19" dependencies="7" dependenciesKind="dependent"/>
    <Output valueReference="20" dependencies="8" dependenciesKind="dependent"/>
    <Output valueReference="21" dependencies="9" dependenciesKind="dependent"/>
    <Output valueReference="22" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="23" dependencies="11" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="12" dependencies="0 24 36 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="1 25 37 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="2 26 38 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="3 27 39 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="4 28 40 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="5 29 41 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="18" dependencies="6 30 42 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="7 31 43 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="8 32 44 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="9 33 45 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="10 34 46 48" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="11 35 47 48" dependenciesKind="dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
