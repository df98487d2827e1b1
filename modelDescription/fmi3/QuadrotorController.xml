<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuadrotorController" instantiationToken="{8c4e1d2a-6b3f-4a5e-9c7d-1f2e3a4b5c6d}" description="Composite global non-singular fast terminal sliding-mode quadrotor controller (TD + ESO + NFTSMC per channel) with PID-PID, NFTSMC and PD+ESO baselines" author="Quadrotor FMU developers" version="0.1.0" copyright="Copyright (c) Quadrotor FMU developers" license="MIT OR Apache-2.0" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="QuadrotorController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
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
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="1/s3" unit="1/s3"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s2" unit="N.m.s2"/>
    <Float64Type name="N.s2" unit="N.s2"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m/s3" unit="m/s3"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="rad/s3" unit="rad/s3"/>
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
    <Float64 name="time" valueReference="187" causality="independent" variability="continuous" description="Simulation time" declaredType="s"/>
    <Float64 name="x_ref" valueReference="0" description="reference x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="y_ref" valueReference="1" description="reference y" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="z_ref" valueReference="2" description="reference z (up)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="psi_ref" valueReference="3" description="reference yaw (not wrapped)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="x" valueReference="4" description="measured x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="y" valueReference="5" description="measured y" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="z" valueReference="6" description="measured z (up)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="phi" valueReference="7" description="measured roll phi (ZYX Euler angle)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="theta" valueReference="8" description="measured pitch theta (ZYX Euler angle)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="psi" valueReference="9" description="measured yaw psi (ZYX Euler angle, not wrapped)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="vx" valueReference="10" description="measured velocity dx/dt, world frame (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="vy" valueReference="11" description="measured velocity dy/dt, world frame (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="vz" valueReference="12" description="measured velocity dz/dt, world frame (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="phi_dot" valueReference="13" description="measured Euler-angle rate dphi/dt, not the body rate p (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="theta_dot" valueReference="14" description="measured Euler-angle rate dtheta/dt, not the body rate q (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="psi_dot" valueReference="15" description="measured Euler-angle rate dpsi/dt, not the body rate r (PID-PID and NFTSMC only)" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="thrust" valueReference="16" description="total thrust f" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tau_x" valueReference="17" description="roll torque" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau_y" valueReference="18" description="pitch torque" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau_z" valueReference="19" description="yaw torque" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="omega_1" valueReference="20" description="rotor 1 (front right) speed from the mixer" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="omega_2" valueReference="21" description="rotor 2 (rear right) speed from the mixer" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="omega_3" valueReference="22" description="rotor 3 (rear left) speed from the mixer" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="omega_4" valueReference="23" description="rotor 4 (front left) speed from the mixer" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="phi_d" valueReference="24" description="desired roll from the exact inversion" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="theta_d" valueReference="25" description="desired pitch from the exact inversion" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="u_x" valueReference="26" description="commanded virtual force x (before limits)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="u_y" valueReference="27" description="commanded virtual force y (before limits)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="u_z" valueReference="28" description="commanded virtual force z (before limits)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="eso.x.pos" valueReference="29" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eso.x.vel" valueReference="30" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eso.x.dist" valueReference="31" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="s.x" valueReference="32" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eso.y.pos" valueReference="33" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eso.y.vel" valueReference="34" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eso.y.dist" valueReference="35" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="s.y" valueReference="36" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eso.z.pos" valueReference="37" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eso.z.vel" valueReference="38" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eso.z.dist" valueReference="39" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="s.z" valueReference="40" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eso.phi.pos" valueReference="41" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eso.phi.vel" valueReference="42" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eso.phi.dist" valueReference="43" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="s.phi" valueReference="44" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eso.theta.pos" valueReference="45" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eso.theta.vel" valueReference="46" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eso.theta.dist" valueReference="47" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="s.theta" valueReference="48" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="eso.psi.pos" valueReference="49" description="ESO estimate z1 of the channel&apos;s position/angle" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eso.psi.vel" valueReference="50" description="ESO estimate z2 of the channel&apos;s rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eso.psi.dist" valueReference="51" description="ESO estimate z3 of the channel&apos;s lumped disturbance" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="s.psi" valueReference="52" description="sliding variable S of the channel" causality="output" variability="continuous" initial="calculated"/>
    <Int32 name="controller" valueReference="53" description="control law: 1 CGNFTSMC (TD+ESO+NFTSMC), 2 NFTSMC without ESO, 3 PD+ESO, 4 PID-PID" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="eso_method" valueReference="54" description="ESO discretisation: 1 ZOH current observer (stable for any step), 2 forward Euler (needs omega_o*h &lt; 2)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Boolean name="gravity_ff" valueReference="55" description="feed m*g forward in u_z (the z ESO then estimates the disturbance without gravity)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="invert_at_measured_yaw" valueReference="56" description="invert the virtual force at the measured yaw (true) or at the yaw TD&apos;s reference (false, design §3)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="td_start_at_measurement" valueReference="57" description="start every TD at the first measurement (true) or at the first reference (false)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="mass" valueReference="58" description="nominal mass for the gravity feed-forward" causality="parameter" variability="tunable" initial="exact" declaredType="kg" start="2"/>
    <Float64 name="g" valueReference="59" description="gravity for the feed-forward" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="9.81"/>
    <Float64 name="limits.thrust_min" valueReference="60" description="lowest thrust command (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="2"/>
    <Float64 name="limits.thrust_max" valueReference="61" description="highest thrust command" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="40"/>
    <Float64 name="limits.tilt_max" valueReference="62" description="largest commanded tilt of the thrust vector, in (0, pi/2)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0.6108652381980153"/>
    <Float64 name="limits.torque_max_x" valueReference="63" description="roll torque limit" causality="parameter" variability="tunable" initial="exact" declaredType="N.m" start="1000"/>
    <Float64 name="limits.torque_max_y" valueReference="64" description="pitch torque limit" causality="parameter" variability="tunable" initial="exact" declaredType="N.m" start="1000"/>
    <Float64 name="limits.torque_max_z" valueReference="65" description="yaw torque limit" causality="parameter" variability="tunable" initial="exact" declaredType="N.m" start="1000"/>
    <Float64 name="l" valueReference="66" description="arm length of the mixer" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0.25"/>
    <Float64 name="C_T" valueReference="67" description="rotor thrust coefficient of the mixer" causality="parameter" variability="tunable" initial="exact" declaredType="N.s2" start="0.000008"/>
    <Float64 name="C_M" valueReference="68" description="rotor drag-torque coefficient of the mixer" causality="parameter" variability="tunable" initial="exact" declaredType="N.m.s2" start="0.0000005"/>
    <Float64 name="omega_max" valueReference="69" description="rotor speed limit of the mixer outputs" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="1500"/>
    <Float64 name="omega_min" valueReference="70" description="lowest rotor speed, used by the allocation" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="0"/>
    <Boolean name="allocation" valueReference="71" description="saturation-aware allocation: thrust and torques become what rotors in [omega_min, omega_max] deliver (roll/pitch first, then thrust, yaw last), and the ESOs see that; off: ideal actuators (the paper)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="motor_tau" valueReference="72" description="motor time constant the allocation assumes (0: none); the ESOs then see what the estimated rotor speeds deliver" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0"/>
    <Float64 name="x.alpha" valueReference="73" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="x.beta" valueReference="74" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Int32 name="x.m" valueReference="75" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="x.n" valueReference="76" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="x.p" valueReference="77" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="x.q" valueReference="78" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="x.k1" valueReference="79" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="0.2"/>
    <Float64 name="x.k2" valueReference="80" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="x.delta" valueReference="81" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="x.omega_o" valueReference="82" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="25"/>
    <Float64 name="x.b0" valueReference="83" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.5"/>
    <Float64 name="x.td.r1" valueReference="84" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="30"/>
    <Float64 name="x.td.r2" valueReference="85" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s3" start="300"/>
    <Float64 name="x.td.h0" valueReference="86" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.002"/>
    <Float64 name="x.omega_c" valueReference="87" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="4"/>
    <Float64 name="x.pid.kp" valueReference="88" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="27"/>
    <Float64 name="x.pid.ki" valueReference="89" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="27"/>
    <Float64 name="x.pid.kd" valueReference="90" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="9"/>
    <Float64 name="x.pid.i_limit" valueReference="91" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="4"/>
    <Float64 name="y.alpha" valueReference="92" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="y.beta" valueReference="93" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Int32 name="y.m" valueReference="94" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="y.n" valueReference="95" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="y.p" valueReference="96" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="y.q" valueReference="97" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="y.k1" valueReference="98" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="0.4"/>
    <Float64 name="y.k2" valueReference="99" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="y.delta" valueReference="100" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="y.omega_o" valueReference="101" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="25"/>
    <Float64 name="y.b0" valueReference="102" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.5"/>
    <Float64 name="y.td.r1" valueReference="103" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="30"/>
    <Float64 name="y.td.r2" valueReference="104" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s3" start="300"/>
    <Float64 name="y.td.h0" valueReference="105" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.002"/>
    <Float64 name="y.omega_c" valueReference="106" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="4"/>
    <Float64 name="y.pid.kp" valueReference="107" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="27"/>
    <Float64 name="y.pid.ki" valueReference="108" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="27"/>
    <Float64 name="y.pid.kd" valueReference="109" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="9"/>
    <Float64 name="y.pid.i_limit" valueReference="110" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="4"/>
    <Float64 name="z.alpha" valueReference="111" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="z.beta" valueReference="112" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Int32 name="z.m" valueReference="113" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="z.n" valueReference="114" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="z.p" valueReference="115" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="z.q" valueReference="116" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="z.k1" valueReference="117" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="z.k2" valueReference="118" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="1"/>
    <Float64 name="z.delta" valueReference="119" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="z.omega_o" valueReference="120" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="25"/>
    <Float64 name="z.b0" valueReference="121" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.5"/>
    <Float64 name="z.td.r1" valueReference="122" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="30"/>
    <Float64 name="z.td.r2" valueReference="123" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="m/s3" start="300"/>
    <Float64 name="z.td.h0" valueReference="124" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.002"/>
    <Float64 name="z.omega_c" valueReference="125" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="4"/>
    <Float64 name="z.pid.kp" valueReference="126" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="27"/>
    <Float64 name="z.pid.ki" valueReference="127" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="27"/>
    <Float64 name="z.pid.kd" valueReference="128" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="9"/>
    <Float64 name="z.pid.i_limit" valueReference="129" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="m/s2" start="4"/>
    <Float64 name="phi.alpha" valueReference="130" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.07"/>
    <Float64 name="phi.beta" valueReference="131" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.06"/>
    <Int32 name="phi.m" valueReference="132" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="phi.n" valueReference="133" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="phi.p" valueReference="134" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="phi.q" valueReference="135" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="phi.k1" valueReference="136" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="40"/>
    <Float64 name="phi.k2" valueReference="137" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Float64 name="phi.delta" valueReference="138" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="phi.omega_o" valueReference="139" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="50"/>
    <Float64 name="phi.b0" valueReference="140" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.8"/>
    <Float64 name="phi.td.r1" valueReference="141" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="200"/>
    <Float64 name="phi.td.r2" valueReference="142" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s3" start="2000"/>
    <Float64 name="phi.td.h0" valueReference="143" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.03"/>
    <Float64 name="phi.omega_c" valueReference="144" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="20"/>
    <Float64 name="phi.pid.kp" valueReference="145" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="192"/>
    <Float64 name="phi.pid.ki" valueReference="146" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="512"/>
    <Float64 name="phi.pid.kd" valueReference="147" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="24"/>
    <Float64 name="phi.pid.i_limit" valueReference="148" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="4"/>
    <Float64 name="theta.alpha" valueReference="149" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.07"/>
    <Float64 name="theta.beta" valueReference="150" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.06"/>
    <Int32 name="theta.m" valueReference="151" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="theta.n" valueReference="152" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="theta.p" valueReference="153" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="theta.q" valueReference="154" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="theta.k1" valueReference="155" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="40"/>
    <Float64 name="theta.k2" valueReference="156" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Float64 name="theta.delta" valueReference="157" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="theta.omega_o" valueReference="158" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="50"/>
    <Float64 name="theta.b0" valueReference="159" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.8"/>
    <Float64 name="theta.td.r1" valueReference="160" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="200"/>
    <Float64 name="theta.td.r2" valueReference="161" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s3" start="2000"/>
    <Float64 name="theta.td.h0" valueReference="162" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.03"/>
    <Float64 name="theta.omega_c" valueReference="163" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="20"/>
    <Float64 name="theta.pid.kp" valueReference="164" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="192"/>
    <Float64 name="theta.pid.ki" valueReference="165" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="512"/>
    <Float64 name="theta.pid.kd" valueReference="166" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="24"/>
    <Float64 name="theta.pid.i_limit" valueReference="167" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="4"/>
    <Float64 name="psi.alpha" valueReference="168" description="NFTSMC alpha &gt; 0: weight of sig(e, m/n) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.07"/>
    <Float64 name="psi.beta" valueReference="169" description="NFTSMC beta &gt; 0: weight of sig(de/dt, p/q) in the surface S" causality="parameter" variability="tunable" initial="exact" start="0.06"/>
    <Int32 name="psi.m" valueReference="170" description="NFTSMC exponent numerator m (positive odd), m/n &gt;= p/q" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Int32 name="psi.n" valueReference="171" description="NFTSMC exponent denominator n (positive odd)" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Int32 name="psi.p" valueReference="172" description="NFTSMC exponent numerator p (positive odd), 1 &lt; p/q &lt; 2" causality="parameter" variability="tunable" initial="exact" start="7"/>
    <Int32 name="psi.q" valueReference="173" description="NFTSMC exponent denominator q (positive odd)" causality="parameter" variability="tunable" initial="exact" start="5"/>
    <Float64 name="psi.k1" valueReference="174" description="NFTSMC linear reaching gain k1 &gt; 0" causality="parameter" variability="tunable" initial="exact" start="15"/>
    <Float64 name="psi.k2" valueReference="175" description="NFTSMC switching gain k2 &gt; 0 (through sat(S, delta))" causality="parameter" variability="tunable" initial="exact" start="3"/>
    <Float64 name="psi.delta" valueReference="176" description="boundary-layer thickness delta &gt; 0 of sat(S, delta)" causality="parameter" variability="tunable" initial="exact" start="0.05"/>
    <Float64 name="psi.omega_o" valueReference="177" description="ESO bandwidth omega_o &gt; 0 (all observer poles at -omega_o)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="20"/>
    <Float64 name="psi.b0" valueReference="178" description="nominal input gain b0 &gt; 0 (1/m or 1/I) of the ESO and the laws" causality="parameter" variability="tunable" initial="exact" start="0.4"/>
    <Float64 name="psi.td.r1" valueReference="179" description="TD speed factor r1 &gt; 0 (bound on the smoothed reference&apos;s acceleration)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="4"/>
    <Float64 name="psi.td.r2" valueReference="180" description="second TD speed factor r2 &gt; 0 (bound on its jerk)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s3" start="40"/>
    <Float64 name="psi.td.h0" valueReference="181" description="TD filter factor h0 &gt; 0 (max(h0, h) is used)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0.005"/>
    <Float64 name="psi.omega_c" valueReference="182" description="PD+ESO controller bandwidth omega_c &gt; 0 (kp = omega_c^2, kd = 2 omega_c)" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s" start="20"/>
    <Float64 name="psi.pid.kp" valueReference="183" description="PID-PID proportional gain kp &gt;= 0 (acceleration units)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s2" start="192"/>
    <Float64 name="psi.pid.ki" valueReference="184" description="PID-PID integral gain ki &gt;= 0" causality="parameter" variability="tunable" initial="exact" declaredType="1/s3" start="512"/>
    <Float64 name="psi.pid.kd" valueReference="185" description="PID-PID derivative gain kd &gt;= 0 (on the measured rate)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" start="24"/>
    <Float64 name="psi.pid.i_limit" valueReference="186" description="PID-PID anti-windup clamp on ki*integral(e) &gt; 0" causality="parameter" variability="tunable" initial="exact" declaredType="rad/s2" start="4"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="16" dependencies="0 1 2 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="17" dependencies="4 5 6 7 8 9 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="18" dependencies="4 5 6 7 8 9 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="19" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="20" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="21" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="22" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="23" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="25" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="26" dependencies="0 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies="1 4 5 6 7 8 9 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="2 4 5 6 7 8 9 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="30" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="31" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="32" dependencies="0 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="33" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="34" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="35" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="36" dependencies="1 4 5 6 7 8 9 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="37" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="38" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies="2 4 5 6 7 8 9 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="41" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="42" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="43" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies="4 5 6 7 8 9 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="4 5 6 7 8 9 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="50" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="3 4 5 6 7 8 9 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 4 5 6 10 11 12 13 14 53 55 57 58 59 60 61 62 63 64 66 67 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="13 14 53 63 64 66 67 69 70 71 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="18" dependencies="13 14 53 63 64 66 67 69 70 71 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="0 1 2 3 4 5 6 9 10 11 12 13 14 15 53 55 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166 168 169 170 171 172 173 174 175 176 178 182 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="0 1 2 3 4 5 6 9 10 11 12 13 14 15 53 55 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166 168 169 170 171 172 173 174 175 176 178 182 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="0 1 2 3 4 5 6 9 10 11 12 13 14 15 53 55 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166 168 169 170 171 172 173 174 175 176 178 182 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 4 5 6 9 10 11 12 13 14 15 53 55 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166 168 169 170 171 172 173 174 175 176 178 182 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="0 1 2 3 4 5 6 9 10 11 12 13 14 15 53 55 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128 131 134 135 136 137 138 140 147 150 153 154 155 156 157 159 166 168 169 170 171 172 173 174 175 176 178 182 183 185" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 9 10 11 12 53 55 56 57 58 59 60 61 62 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 4 5 6 9 10 11 12 53 55 56 57 58 59 60 61 62 73 74 75 76 77 78 79 80 81 83 87 88 90 92 93 94 95 96 97 98 99 100 102 106 107 109 111 112 113 114 115 116 117 118 119 121 125 126 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="0 4 10 53 57 73 74 75 76 77 78 79 80 81 83 87 88 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 5 11 53 57 92 93 94 95 96 97 98 99 100 102 106 107 109" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="2 6 12 53 55 57 58 59 111 112 113 114 115 116 117 118 119 121 125 126 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="4" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="30" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="31" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="32" dependencies="0 4 10 53 57 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="5" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="34" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="35" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="36" dependencies="1 5 11 53 57 92 93 94 95 96 97" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="6" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="38" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="39" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="40" dependencies="2 6 12 53 57 111 112 113 114 115 116" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="7" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="42" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="43" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="44" dependencies="13 53 131 134 135" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="8" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="46" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="47" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="48" dependencies="14 53 150 153 154" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="9" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="50" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="51" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="52" dependencies="3 9 15 53 57 168 169 170 171 172 173" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
