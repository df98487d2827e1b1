<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorPlant" guid="{3f9a7b1c-2d4e-4f60-8a1b-9c8d7e6f5a4b}" description="Quadrotor Newton-Euler model (z up) with drag, disturbance inputs and an optional X-configuration rotor mixer" author="Quadrotor FMU developers" version="0.1.0" copyright="Copyright (c) Quadrotor FMU developers" license="MIT OR Apache-2.0" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuadrotorPlant" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="QuadrotorPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logEvents" description="Informational messages"/>
    <Category name="logStatusWarning" description="Function calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Function calls returning fmi2Discard"/>
    <Category name="logStatusError" description="Function calls returning fmi2Error"/>
    <Category name="logStatusFatal" description="Function calls returning fmi2Fatal"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="thrust" valueReference="0" description="total thrust f (input_mode 1; starts at m*g of the default vehicle)" causality="input" variability="continuous">
      <Real unit="N" start="19.62"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x" valueReference="1" description="roll torque (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y" valueReference="2" description="pitch torque (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z" valueReference="3" description="yaw torque (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="4" description="rotor 1 (front right) speed command (input_mode 2; the four start at the hover speed of the default vehicle)" causality="input" variability="continuous">
      <Real unit="rad/s" start="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="omega_2" valueReference="5" description="rotor 2 (rear right) speed command (input_mode 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="omega_3" valueReference="6" description="rotor 3 (rear left) speed command (input_mode 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="omega_4" valueReference="7" description="rotor 4 (front left) speed command (input_mode 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="d_x" valueReference="8" description="disturbance acceleration d1 on x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_y" valueReference="9" description="disturbance acceleration d2 on y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_z" valueReference="10" description="disturbance acceleration d3 on z" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_phi" valueReference="11" description="disturbance acceleration d4 on roll" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_theta" valueReference="12" description="disturbance acceleration d5 on pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d_psi" valueReference="13" description="disturbance acceleration d6 on yaw" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="14" description="position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="15" description="position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="16" description="position z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="17" description="roll phi (ZYX Euler angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="18" description="pitch theta (ZYX Euler angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="19" description="yaw psi (ZYX Euler angle, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="20" description="velocity dx/dt (world frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="21" description="velocity dy/dt (world frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vz" valueReference="22" description="velocity dz/dt (world frame, up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_dot" valueReference="23" description="Euler-angle rate dphi/dt (not the body rate p)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot" valueReference="24" description="Euler-angle rate dtheta/dt (not the body rate q)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="psi_dot" valueReference="25" description="Euler-angle rate dpsi/dt (not the body rate r)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_1" valueReference="26" description="rotor 1 actual speed (input_mode 2 with motor lag; starts at the hover speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_2" valueReference="27" description="rotor 2 actual speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_3" valueReference="28" description="rotor 3 actual speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_4" valueReference="29" description="rotor 4 actual speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="783.0229881682914"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="30" description="mass" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="31" description="gravitational acceleration" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="Ix" valueReference="32" description="moment of inertia about x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="Iy" valueReference="33" description="moment of inertia about y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="Iz" valueReference="34" description="moment of inertia about z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="35" description="arm length (rotor-speed mode mixer)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="k1" valueReference="36" description="translational drag on x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="k2" valueReference="37" description="translational drag on y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="k3" valueReference="38" description="translational drag on z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="k4" valueReference="39" description="rotational drag on roll" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="k5" valueReference="40" description="rotational drag on pitch" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="k6" valueReference="41" description="rotational drag on yaw" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="C_T" valueReference="42" description="rotor thrust coefficient (not in the paper)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s2" start="0.000008"/>
    </ScalarVariable>
    <ScalarVariable name="C_M" valueReference="43" description="rotor drag-torque coefficient (not in the paper)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s2" start="0.0000005"/>
    </ScalarVariable>
    <ScalarVariable name="input_mode" valueReference="44" description="1 thrust and torques (the paper&apos;s simulation), 2 rotor speeds through the X mixer" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega_min" valueReference="45" description="lowest rotor speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_max" valueReference="46" description="highest rotor speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau" valueReference="47" description="first-order motor time constant (0: no lag)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="48" description="largest RK4 sub-step; a step h uses ceil(h/max_substep) equal sub-steps" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="init.x" valueReference="49" description="initial position x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.y" valueReference="50" description="initial position y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.z" valueReference="51" description="initial position z (up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.phi" valueReference="52" description="initial roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.theta" valueReference="53" description="initial pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.psi" valueReference="54" description="initial yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.vx" valueReference="55" description="initial velocity dx/dt (world frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.vy" valueReference="56" description="initial velocity dy/dt (world frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.vz" valueReference="57" description="initial velocity dz/dt (world frame, up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.phi_dot" valueReference="58" description="initial Euler-angle rate dphi/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.theta_dot" valueReference="59" description="initial Euler-angle rate dtheta/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.psi_dot" valueReference="60" description="initial Euler-angle rate dpsi/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substeps" valueReference="61" description="most RK4 sub-steps one fmi2DoStep may take, 1 to 250000: a step needing more (h &gt; max_substeps*max_substep) is refused with fmi2Error, so every call returns in bounded time" causality="parameter" variability="tunable" initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="62" description="time derivative of x (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="63" description="time derivative of y (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(z)" valueReference="64" description="time derivative of z (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi)" valueReference="65" description="time derivative of phi (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="66" description="time derivative of theta (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(psi)" valueReference="67" description="time derivative of psi (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx)" valueReference="68" description="time derivative of vx (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy)" valueReference="69" description="time derivative of vy (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(vz)" valueReference="70" description="time derivative of vz (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="23"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi_dot)" valueReference="71" description="time derivative of phi_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="24"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta_dot)" valueReference="72" description="time derivative of theta_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="der(psi_dot)" valueReference="73" description="time derivative of psi_dot (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_1)" valueReference="74" description="time derivative of rotor_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_2)" valueReference="75" description="time derivative of rotor_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_3)" valueReference="76" description="time derivative of rotor_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_4)" valueReference="77" description="time derivative of rotor_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="30"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="16"/>
      <Unknown index="17" dependencies="17"/>
      <Unknown index="18" dependencies="18"/>
      <Unknown index="19" dependencies="19"/>
      <Unknown index="20" dependencies="20"/>
      <Unknown index="21" dependencies="21"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="23"/>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
    </Outputs>
    <Derivatives>
      <Unknown index="63" dependencies="21"/>
      <Unknown index="64" dependencies="22"/>
      <Unknown index="65" dependencies="23"/>
      <Unknown index="66" dependencies="24"/>
      <Unknown index="67" dependencies="25"/>
      <Unknown index="68" dependencies="26"/>
      <Unknown index="69" dependencies="1 5 6 7 8 9 18 19 20 21 27 28 29 30"/>
      <Unknown index="70" dependencies="1 5 6 7 8 10 18 19 20 22 27 28 29 30"/>
      <Unknown index="71" dependencies="1 5 6 7 8 11 18 19 23 27 28 29 30"/>
      <Unknown index="72" dependencies="2 5 6 7 8 12 24 25 26 27 28 29 30"/>
      <Unknown index="73" dependencies="3 5 6 7 8 13 24 25 26 27 28 29 30"/>
      <Unknown index="74" dependencies="4 5 6 7 8 14 24 25 26 27 28 29 30"/>
      <Unknown index="75" dependencies="5 27"/>
      <Unknown index="76" dependencies="6 28"/>
      <Unknown index="77" dependencies="7 29"/>
      <Unknown index="78" dependencies="8 30"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="15" dependencies="50"/>
      <Unknown index="16" dependencies="51"/>
      <Unknown index="17" dependencies="52"/>
      <Unknown index="18" dependencies="53"/>
      <Unknown index="19" dependencies="54"/>
      <Unknown index="20" dependencies="55"/>
      <Unknown index="21" dependencies="56"/>
      <Unknown index="22" dependencies="57"/>
      <Unknown index="23" dependencies="58"/>
      <Unknown index="24" dependencies="59"/>
      <Unknown index="25" dependencies="60"/>
      <Unknown index="26" dependencies="61"/>
      <Unknown index="27" dependencies="31 32 43 46 47"/>
      <Unknown index="28" dependencies="31 32 43 46 47"/>
      <Unknown index="29" dependencies="31 32 43 46 47"/>
      <Unknown index="30" dependencies="31 32 43 46 47"/>
      <Unknown index="63" dependencies="56"/>
      <Unknown index="64" dependencies="57"/>
      <Unknown index="65" dependencies="58"/>
      <Unknown index="66" dependencies="59"/>
      <Unknown index="67" dependencies="60"/>
      <Unknown index="68" dependencies="61"/>
      <Unknown index="69" dependencies="1 5 6 7 8 9 31 32 37 43 45 46 47 48 53 54 55 56"/>
      <Unknown index="70" dependencies="1 5 6 7 8 10 31 32 38 43 45 46 47 48 53 54 55 57"/>
      <Unknown index="71" dependencies="1 5 6 7 8 11 31 32 39 43 45 46 47 48 53 54 58"/>
      <Unknown index="72" dependencies="1 2 5 6 7 8 12 31 32 33 34 35 36 40 43 44 45 46 47 48 59 60 61"/>
      <Unknown index="73" dependencies="1 3 5 6 7 8 13 31 32 33 34 35 36 41 43 44 45 46 47 48 59 60 61"/>
      <Unknown index="74" dependencies="1 4 5 6 7 8 14 31 32 33 34 35 36 42 43 44 45 46 47 48 59 60 61"/>
      <Unknown index="75" dependencies="1 5 6 7 8 31 32 43 45 46 47 48"/>
      <Unknown index="76" dependencies="1 5 6 7 8 31 32 43 45 46 47 48"/>
      <Unknown index="77" dependencies="1 5 6 7 8 31 32 43 45 46 47 48"/>
      <Unknown index="78" dependencies="1 5 6 7 8 31 32 43 45 46 47 48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
