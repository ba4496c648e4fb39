<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FlexibleArm" instantiationToken="{ec271d8d-c944-9f09-f6e3-29912576c7ec}" description="Flexible cantilever arm (clamped-free Euler-Bernoulli beam, modal) driven by its base acceleration, on a base that may turn" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="FlexibleArm" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="FlexibleArm" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="true" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="sqrt(kg).m">
    </Unit>
    <Unit name="sqrt(kg).m/s">
    </Unit>
    <Unit name="sqrt(kg).m/s2">
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.54929658551372" offset="0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000" offset="0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000" offset="0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="0.000001" offset="0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="SolverMethod">
      <Item name="dopri5" value="1" description="Dormand-Prince 5(4), 4th-order dense output"/>
      <Item name="dop853" value="2" description="Dormand-Prince 8(5,3), 7th-order dense output"/>
      <Item name="fixed" value="3" description="classical Runge-Kutta 4 with the fixed substep solver.h_fixed: the same cost every communication step (real time)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Calls that return fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logEvents" description="Events: time events, and the switches of friction and end stops"/>
    <Category name="logCalls" description="Every FMI call"/>
    <Category name="logSolver" description="Integrator statistics after each step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.000001" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="arm.length" valueReference="40" description="Arm length (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.35"/>
    <Float64 name="arm.width" valueReference="41" description="Arm width (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.05"/>
    <Float64 name="arm.thickness" valueReference="42" description="Arm thickness in the bending direction (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.004"/>
    <Float64 name="arm.rho" valueReference="43" description="Arm density, epoxy board (paper, table 2-1)" causality="parameter" variability="fixed" unit="kg/m3" min="0" start="2030"/>
    <Float64 name="arm.E" valueReference="44" description="Arm Young&apos;s modulus (paper, table 2-1)" causality="parameter" variability="fixed" unit="Pa" min="0" start="25240000000"/>
    <Float64 name="arm.zeta" valueReference="45" description="Modal damping ratio of every mode (estimate)" causality="parameter" variability="fixed" unit="1" min="0" max="1" start="0.01"/>
    <Int32 name="arm.n_modes" valueReference="46" description="Number of retained bending modes" causality="parameter" variability="fixed" min="1" max="6" start="3"/>
    <Float64 name="base.v0" valueReference="47" description="Base velocity step at t = 0 (ideal start of a base that is not modelled): the modes start with q_i&apos; = -Gamma_i v0" causality="parameter" variability="fixed" unit="m/s" start="0"/>
    <Enumeration name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates" causality="parameter" variability="fixed" declaredType="SolverMethod" min="1" max="3" start="2"/>
    <Float64 name="arm.m" valueReference="60" description="Arm mass rho A L" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="arm.m_residual" valueReference="61" description="Arm mass the retained modes leave out, m - sum Gamma_i^2: it moves rigidly with the base" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="arm.f" valueReference="62" description="Natural frequencies of the bending modes (0 beyond arm.n_modes)" causality="calculatedParameter" variability="fixed" unit="Hz">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="base.a" valueReference="105" description="Base acceleration (connect RPDrive&apos;s slider.a)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="arm.w_tip" valueReference="220" description="Tip deflection relative to the base" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="arm.w_mode" valueReference="221" description="Tip deflection contributed by each mode (0 beyond arm.n_modes)" causality="output" variability="continuous" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="arm.F_base" valueReference="230" description="Force of the arm&apos;s modes on the base (connect to RPDrive&apos;s slider.F_arm); depends on the arm&apos;s state only (and on base.omega)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="arm.q" valueReference="250" description="Modal coordinates [sqrt(kg) m] (continuous states)" causality="local" variability="continuous" unit="sqrt(kg).m">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="arm.qd" valueReference="260" description="Modal velocities [sqrt(kg) m/s] (continuous states)" causality="local" variability="continuous" unit="sqrt(kg).m/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(arm.q)" valueReference="309" description="Time derivatives of arm.q" causality="local" variability="continuous" unit="sqrt(kg).m/s" derivative="250">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(arm.qd)" valueReference="315" description="Time derivatives of arm.qd" causality="local" variability="continuous" unit="sqrt(kg).m/s2" derivative="260">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="arm.s_residual" valueReference="465" description="First moment about the root the retained modes leave out, m L / 2 - Gamma.Lambda: it turns rigidly with the base" causality="calculatedParameter" variability="fixed" unit="kg.m"/>
    <Float64 name="arm.J_residual" valueReference="466" description="Second moment about the root the retained modes leave out, m L^2 / 3 - Lambda.Lambda" causality="calculatedParameter" variability="fixed" unit="kg.m2"/>
    <Float64 name="base.a_y" valueReference="476" description="Base acceleration along the arm&apos;s axis, in the turning frame (connect RPAxes&apos;s slider.a_y; 0: a base that does not turn)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="base.omega" valueReference="477" description="Rotation rate of the base&apos;s frame about the vertical (connect RPAxes&apos;s rot.omega)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="base.alpha" valueReference="478" description="Angular acceleration of the base&apos;s frame (connect RPAxes&apos;s rot.alpha)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="arm.F_axial" valueReference="517" description="Force of the arm on its root along the arm beyond its rigid share (connect to RPAxes&apos;s slider.F_arm_y); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous" unit="N"/>
    <Float64 name="arm.M_base" valueReference="518" description="Moment of the arm on its root about the vertical beyond its rigid share (connect to RPAxes&apos;s rot.M_arm; the frame gets M_base + r F_axial); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="arm.I_xy" valueReference="519" description="State-dependent inertia Gamma.H q coupling a_x and a_y (connect to RPAxes&apos;s payload.I_xy)" causality="output" variability="continuous" unit="kg"/>
    <Float64 name="arm.I_yy" valueReference="520" description="State-dependent inertia -|H q|^2 along the arm (connect to RPAxes&apos;s payload.I_yy)" causality="output" variability="continuous" unit="kg"/>
    <Float64 name="arm.I_xa" valueReference="521" description="State-dependent inertia q.H q / 2 coupling a_x and alpha (connect to RPAxes&apos;s payload.I_xa)" causality="output" variability="continuous" unit="kg.m"/>
    <Float64 name="arm.I_ya" valueReference="522" description="State-dependent inertia Gamma.q - Lambda.H q coupling a_y and alpha (connect to RPAxes&apos;s payload.I_ya)" causality="output" variability="continuous" unit="kg.m"/>
    <Float64 name="arm.I_aa" valueReference="523" description="State-dependent rotary inertia q.(I - G) q (connect to RPAxes&apos;s payload.I_aa)" causality="output" variability="continuous" unit="kg.m2"/>
    <Float64 name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed" unit="s" min="0" start="0.00005"/>
    <Float64 name="arm.m_tip" valueReference="700" description="Point mass at the arm&apos;s tip, the payload: the modes solve the tip-mass frequency equation, mass-normalised with it; 0: the empty arm" causality="parameter" variability="fixed" unit="kg" min="0" max="15" start="0"/>
    <Float64 name="arm.F_tip" valueReference="701" description="Force at the arm&apos;s tip along the bending direction (a hammer test, a collision): phi_i(L) F_tip on each mode, the rest reaches the base through the arm" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="arm.strain_root" valueReference="710" description="Surface strain at the clamp, (h / 2) sum phi_i&apos;&apos;(0) q_i (a strain gauge at the root)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="arm.a_tip" valueReference="711" description="Tip acceleration along the bending direction, slider.a + sum phi_i(L) q_i&apos;&apos; on a base that does not turn (an accelerometer at the tip; depends directly on the tip force and the base&apos;s acceleration)" causality="output" variability="continuous" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="220" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="221" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="230" dependencies="250 260 477 701" dependenciesKind="dependent dependent fixed fixed"/>
    <Output valueReference="517" dependencies="250 260 477 701" dependenciesKind="dependent dependent fixed fixed"/>
    <Output valueReference="518" dependencies="250 260 477 701" dependenciesKind="dependent dependent fixed fixed"/>
    <Output valueReference="519" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="520" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="521" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="522" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="523" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="710" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="711" dependencies="105 250 260 476 477 478 701" dependenciesKind="fixed dependent dependent fixed fixed fixed fixed"/>
    <ContinuousStateDerivative valueReference="309" dependencies="260" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="315" dependencies="105 250 260 476 477 478 701" dependenciesKind="fixed dependent dependent fixed fixed fixed fixed"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="465"/>
    <InitialUnknown valueReference="466"/>
    <InitialUnknown valueReference="517"/>
    <InitialUnknown valueReference="518"/>
    <InitialUnknown valueReference="519"/>
    <InitialUnknown valueReference="520"/>
    <InitialUnknown valueReference="521"/>
    <InitialUnknown valueReference="522"/>
    <InitialUnknown valueReference="523"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
  </ModelStructure>
</fmiModelDescription>
