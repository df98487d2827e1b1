<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuadrotorPlant" instantiationToken="{3f9a7b1c-2d4e-4f60-8a1b-9c8d7e6f5a4b}" description="Quadrotor Newton-Euler model (z up) with drag, disturbance inputs and an optional X-configuration rotor mixer" author="Quadrotor FMU developers" version="0.1.0" copyright="Copyright (c) Quadrotor FMU developers" license="MIT OR Apache-2.0" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="QuadrotorPlant" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="QuadrotorPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Float64Type name="N.m.s" unit="N.m.s"/>
    <Float64Type name="N.m.s2" unit="N.m.s2"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.s2" unit="N.s2"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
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
    <Float64 name="time" valueReference="78" causality="independent" variability="continuous" description="Simulation time" declaredType="s"/>
    <Float64 name="thrust" valueReference="0" description="total thrust f (input_mode 1; starts at m*g of the default vehicle)" causality="input" variability="continuous" declaredType="N" start="19.62"/>
    <Float64 name="tau_x" valueReference="1" description="roll torque (input_mode 1)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="tau_y" valueReference="2" description="pitch torque (input_mode 1)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="tau_z" valueReference="3" description="yaw torque (input_mode 1)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="omega_1" valueReference="4" description="rotor 1 (front right) speed command (input_mode 2; the four start at the hover speed of the default vehicle)" causality="input" variability="continuous" declaredType="rad/s" start="783.0229881682914"/>
    <Float64 name="omega_2" valueReference="5" description="rotor 2 (rear right) speed command (input_mode 2)" causality="input" variability="continuous" declaredType="rad/s" start="783.0229881682914"/>
    <Float64 name="omega_3" valueReference="6" description="rotor 3 (rear left) speed command (input_mode 2)" causality="input" variability="continuous" declaredType="rad/s" start="783.0229881682914"/>
    <Float64 name="omega_4" valueReference="7" description="rotor 4 (front left) speed command (input_mode 2)" causality="input" variability="continuous" declaredType="rad/s" start="783.0229881682914"/>
    <Float64 name="d_x" valueReference="8" description="disturbance acceleration d1 on x" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="d_y" valueReference="9" description="disturbance acceleration d2 on y" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="d_z" valueReference="10" description="disturbance acceleration d3 on z" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="d_phi" valueReference="11" description="disturbance acceleration d4 on roll" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="d_theta" valueReference="12" description="disturbance acceleration d5 on pitch" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="d_psi" valueReference="13" description="disturbance acceleration d6 on yaw" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="x" valueReference="14" description="position x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y" valueReference="15" description="position y" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z" valueReference="16" description="position z (up)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="phi" valueReference="17" description="roll phi (ZYX Euler angle)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="theta" valueReference="18" description="pitch theta (ZYX Euler angle)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="psi" valueReference="19" description="yaw psi (ZYX Euler angle, not wrapped)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="vx" valueReference="20" description="velocity dx/dt (world frame)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="vy" valueReference="21" description="velocity dy/dt (world frame)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="vz" valueReference="22" description="velocity dz/dt (world frame, up)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="phi_dot" valueReference="23" description="Euler-angle rate dphi/dt (not the body rate p)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="theta_dot" valueReference="24" description="Euler-angle rate dtheta/dt (not the body rate q)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="psi_dot" valueReference="25" description="Euler-angle rate dpsi/dt (not the body rate r)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_1" valueReference="26" description="rotor 1 actual speed (input_mode 2 with motor lag; starts at the hover speed)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_2" valueReference="27" description="rotor 2 actual speed" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_3" valueReference="28" description="rotor 3 actual speed" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_4" valueReference="29" description="rotor 4 actual speed" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="m" valueReference="30" description="mass" causality="parameter" variability="tunable" initial="exact" declaredType="kg" start="2"/>
    <Float64 name="g" valueReference="31" description="gravitational acceleration" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="9.81"/>
    <Float64 name="Ix" valueReference="32" description="moment of inertia about x" causality="parameter" variability="tunable" initial="exact" declaredType="kg.m2" start="1.25"/>
    <Float64 name="Iy" valueReference="33" description="moment of inertia about y" causality="parameter" variability="tunable" initial="exact" declaredType="kg.m2" start="1.25"/>
    <Float64 name="Iz" valueReference="34" description="moment of inertia about z" causality="parameter" variability="tunable" initial="exact" declaredType="kg.m2" start="2.5"/>
    <Float64 name="l" valueReference="35" description="arm length (rotor-speed mode mixer)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0.25"/>
    <Float64 name="k1" valueReference="36" description="translational drag on x" causality="parameter" variability="tunable" initial="exact" declaredType="N.s/m" start="0.012"/>
    <Float64 name="k2" valueReference="37" description="translational drag on y" causality="parameter" variability="tunable" initial="exact" declaredType="N.s/m" start="0.012"/>
    <Float64 name="k3" valueReference="38" description="translational drag on z" causality="parameter" variability="tunable" initial="exact" declaredType="N.s/m" start="0.012"/>
    <Float64 name="k4" valueReference="39" description="rotational drag on roll" causality="parameter" variability="tunable" initial="exact" declaredType="N.m.s" start="0.011"/>
    <Float64 name="k5" valueReference="40" description="rotational drag on pitch" causality="parameter" variability="tunable" initial="exact" declaredType="N.m.s" start="0.011"/>
    <Float64 name="k6" valueReference="41" description="rotational drag on yaw" causality="parameter" variability="tunable" initial="exact" declaredType="N.m.s" start="0.011"/>
    <Float64 name="C_T" valueReference="42" description="rotor thrust coefficient (not in the paper)" causality="parameter" variability="tunable" initial="exact" declaredType="N.s2" start="0.000008"/>
    <Float64 name="C_M" valueReference="43" description="rotor drag-torque coefficient (not in the paper)" causality="parameter" variability="tunable" initial="exact" declaredType="N.m.s2" start="0.0000005"/>
    <Int32 name="input_mode" valueReference="44" description="1 thrust and torques (the paper&apos;s simulation), 2 rotor speeds through the X mixer" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="omega_min" valueReference="45" description="lowest rotor speed" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="omega_max" valueReference="46" description="highest rotor speed" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="1500"/>
    <Float64 name="motor_tau" valueReference="47" description="first-order motor time constant (0: no lag)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0"/>
    <Float64 name="max_substep" valueReference="48" description="largest RK4 sub-step; a step h uses ceil(h/max_substep) equal sub-steps" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.001"/>
    <Float64 name="init.x" valueReference="49" description="initial position x" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="init.y" valueReference="50" description="initial position y" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="init.z" valueReference="51" description="initial position z (up)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="init.phi" valueReference="52" description="initial roll" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="init.theta" valueReference="53" description="initial pitch" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="init.psi" valueReference="54" description="initial yaw" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="init.vx" valueReference="55" description="initial velocity dx/dt (world frame)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="init.vy" valueReference="56" description="initial velocity dy/dt (world frame)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="init.vz" valueReference="57" description="initial velocity dz/dt (world frame, up)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="0"/>
    <Float64 name="init.phi_dot" valueReference="58" description="initial Euler-angle rate dphi/dt" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="init.theta_dot" valueReference="59" description="initial Euler-angle rate dtheta/dt" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s" start="0"/>
    <Float64 name="init.psi_dot" valueReference="60" description="initial Euler-angle rate dpsi/dt" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s" start="0"/>
    <Int32 name="max_substeps" valueReference="61" description="most RK4 sub-steps one fmi2DoStep may take, 1 to 250000: a step needing more (h &gt; max_substeps*max_substep) is refused with fmi2Error, so every call returns in bounded time" causality="parameter" variability="tunable" initial="exact" start="100000"/>
    <Float64 name="der(x)" valueReference="62" description="time derivative of x (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="14"/>
    <Float64 name="der(y)" valueReference="63" description="time derivative of y (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="15"/>
    <Float64 name="der(z)" valueReference="64" description="time derivative of z (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="16"/>
    <Float64 name="der(phi)" valueReference="65" description="time derivative of phi (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="17"/>
    <Float64 name="der(theta)" valueReference="66" description="time derivative of theta (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="18"/>
    <Float64 name="der(psi)" valueReference="67" description="time derivative of psi (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="19"/>
    <Float64 name="der(vx)" valueReference="68" description="time derivative of vx (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="20"/>
    <Float64 name="der(vy)" valueReference="69" description="time derivative of vy (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="21"/>
    <Float64 name="der(vz)" valueReference="70" description="time derivative of vz (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="22"/>
    <Float64 name="der(phi_dot)" valueReference="71" description="time derivative of phi_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="23"/>
    <Float64 name="der(theta_dot)" valueReference="72" description="time derivative of theta_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="24"/>
    <Float64 name="der(psi_dot)" valueReference="73" description="time derivative of psi_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="25"/>
    <Float64 name="der(rotor_1)" valueReference="74" description="time derivative of rotor_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="26"/>
    <Float64 name="der(rotor_2)" valueReference="75" description="time derivative of rotor_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="27"/>
    <Float64 name="der(rotor_3)" valueReference="76" description="time derivative of rotor_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="28"/>
    <Float64 name="der(rotor_4)" valueReference="77" description="time derivative of rotor_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="29"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies="14" dependenciesKind="dependent"/>
    <Output valueReference="15" dependencies="15" dependenciesKind="dependent"/>
    <Output valueReference="16" dependencies="16" dependenciesKind="dependent"/>
    <Output valueReference="17" dependencies="17" dependenciesKind="dependent"/>
    <Output valueReference="18" dependencies="18" dependenciesKind="dependent"/>
    <Output valueReference="19" dependencies="19" dependenciesKind="dependent"/>
    <Output valueReference="20" dependencies="20" dependenciesKind="dependent"/>
    <Output valueReference="21" dependencies="21" dependenciesKind="dependent"/>
    <Output valueReference="22" dependencies="22" dependenciesKind="dependent"/>
    <Output valueReference="23" dependencies="23" dependenciesKind="dependent"/>
    <Output valueReference="24" dependencies="24" dependenciesKind="dependent"/>
    <Output valueReference="25" dependencies="25" dependenciesKind="dependent"/>
    <Output valueReference="26" dependencies="26" dependenciesKind="dependent"/>
    <Output valueReference="27" dependencies="27" dependenciesKind="dependent"/>
    <Output valueReference="28" dependencies="28" dependenciesKind="dependent"/>
    <Output valueReference="29" dependencies="29" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="62" dependencies="20" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="63" dependencies="21" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="64" dependencies="22" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="65" dependencies="23" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="66" dependencies="24" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="67" dependencies="25" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="68" dependencies="0 4 5 6 7 8 17 18 19 20 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="69" dependencies="0 4 5 6 7 9 17 18 19 21 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="70" dependencies="0 4 5 6 7 10 17 18 22 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="71" dependencies="1 4 5 6 7 11 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="72" dependencies="2 4 5 6 7 12 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="73" dependencies="3 4 5 6 7 13 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="74" dependencies="4 26" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="75" dependencies="5 27" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="76" dependencies="6 28" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="77" dependencies="7 29" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="49" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="15" dependencies="50" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="16" dependencies="51" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="17" dependencies="52" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="18" dependencies="53" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="19" dependencies="54" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="20" dependencies="55" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="21" dependencies="56" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="22" dependencies="57" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="23" dependencies="58" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="24" dependencies="59" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="25" dependencies="60" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="26" dependencies="30 31 42 45 46" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="30 31 42 45 46" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="30 31 42 45 46" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="30 31 42 45 46" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="62" dependencies="55" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="63" dependencies="56" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="64" dependencies="57" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="65" dependencies="58" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="66" dependencies="59" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="67" dependencies="60" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="68" dependencies="0 4 5 6 7 8 30 31 36 42 44 45 46 47 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="69" dependencies="0 4 5 6 7 9 30 31 37 42 44 45 46 47 52 53 54 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="70" dependencies="0 4 5 6 7 10 30 31 38 42 44 45 46 47 52 53 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="71" dependencies="0 1 4 5 6 7 11 30 31 32 33 34 35 39 42 43 44 45 46 47 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="72" dependencies="0 2 4 5 6 7 12 30 31 32 33 34 35 40 42 43 44 45 46 47 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="73" dependencies="0 3 4 5 6 7 13 30 31 32 33 34 35 41 42 43 44 45 46 47 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="74" dependencies="0 4 5 6 7 30 31 42 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="75" dependencies="0 4 5 6 7 30 31 42 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="76" dependencies="0 4 5 6 7 30 31 42 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="77" dependencies="0 4 5 6 7 30 31 42 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
