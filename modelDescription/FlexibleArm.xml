<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexibleArm" guid="{4d884897-7f7f-64e1-da6a-e8a6a868178b}" description="Flexible cantilever arm (clamped-free Euler-Bernoulli beam, modal) driven by its base acceleration, on a base that may turn" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FlexibleArm" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FlexibleArm" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI call, with its arguments"/>
    <Category name="logSolver" description="Integrator statistics after each step"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.000001" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="arm.length" valueReference="40" description="Arm length (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.35"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="arm.width" valueReference="41" description="Arm width (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="arm.thickness" valueReference="42" description="Arm thickness in the bending direction (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="arm.rho" valueReference="43" description="Arm density, epoxy board (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0" start="2030"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="arm.E" valueReference="44" description="Arm Young&apos;s modulus (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0" start="25240000000"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="arm.zeta" valueReference="45" description="Modal damping ratio of every mode (estimate)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="arm.n_modes" valueReference="46" description="Number of retained bending modes" causality="parameter" variability="fixed">
      <Integer min="1" max="6" start="3"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="base.v0" valueReference="47" description="Base velocity step at t = 0 (ideal start of a base that is not modelled): the modes start with q_i&apos; = -Gamma_i v0" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="arm.m" valueReference="60" description="Arm mass rho A L" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="arm.m_residual" valueReference="61" description="Arm mass the retained modes leave out, m - sum Gamma_i^2: it moves rigidly with the base" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="arm.f[1]" valueReference="62" description="Natural frequency of bending mode 1 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="arm.f[2]" valueReference="63" description="Natural frequency of bending mode 2 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="arm.f[3]" valueReference="64" description="Natural frequency of bending mode 3 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="arm.f[4]" valueReference="65" description="Natural frequency of bending mode 4 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="arm.f[5]" valueReference="66" description="Natural frequency of bending mode 5 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="arm.f[6]" valueReference="67" description="Natural frequency of bending mode 6 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="base.a" valueReference="105" description="Base acceleration (connect RPDrive&apos;s slider.a)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="arm.w_tip" valueReference="220" description="Tip deflection relative to the base" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="arm.w_mode[1]" valueReference="221" description="Tip deflection contributed by mode 1 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="arm.w_mode[2]" valueReference="222" description="Tip deflection contributed by mode 2 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="arm.w_mode[3]" valueReference="223" description="Tip deflection contributed by mode 3 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="arm.w_mode[4]" valueReference="224" description="Tip deflection contributed by mode 4 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="arm.w_mode[5]" valueReference="225" description="Tip deflection contributed by mode 5 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="arm.w_mode[6]" valueReference="226" description="Tip deflection contributed by mode 6 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="arm.F_base" valueReference="230" description="Force of the arm&apos;s modes on the base (connect to RPDrive&apos;s slider.F_arm); depends on the arm&apos;s state only (and on base.omega)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="arm.q[1]" valueReference="250" description="Modal coordinate of mode 1 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="arm.q[2]" valueReference="251" description="Modal coordinate of mode 2 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="arm.q[3]" valueReference="252" description="Modal coordinate of mode 3 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="arm.q[4]" valueReference="253" description="Modal coordinate of mode 4 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="arm.q[5]" valueReference="254" description="Modal coordinate of mode 5 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="arm.q[6]" valueReference="255" description="Modal coordinate of mode 6 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="arm.qd[1]" valueReference="260" description="Modal velocity of mode 1 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="arm.qd[2]" valueReference="261" description="Modal velocity of mode 2 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="arm.qd[3]" valueReference="262" description="Modal velocity of mode 3 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="arm.qd[4]" valueReference="263" description="Modal velocity of mode 4 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="arm.qd[5]" valueReference="264" description="Modal velocity of mode 5 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="arm.qd[6]" valueReference="265" description="Modal velocity of mode 6 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(arm.q[1])" valueReference="309" description="Time derivative of arm.q[1]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="27"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(arm.q[2])" valueReference="310" description="Time derivative of arm.q[2]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="28"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="der(arm.q[3])" valueReference="311" description="Time derivative of arm.q[3]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="29"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="der(arm.q[4])" valueReference="312" description="Time derivative of arm.q[4]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="30"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="der(arm.q[5])" valueReference="313" description="Time derivative of arm.q[5]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="31"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="der(arm.q[6])" valueReference="314" description="Time derivative of arm.q[6]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="32"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="der(arm.qd[1])" valueReference="315" description="Time derivative of arm.qd[1]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="33"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="der(arm.qd[2])" valueReference="316" description="Time derivative of arm.qd[2]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="34"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="der(arm.qd[3])" valueReference="317" description="Time derivative of arm.qd[3]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="35"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(arm.qd[4])" valueReference="318" description="Time derivative of arm.qd[4]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="36"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="der(arm.qd[5])" valueReference="319" description="Time derivative of arm.qd[5]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="37"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="der(arm.qd[6])" valueReference="320" description="Time derivative of arm.qd[6]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="38"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="arm.s_residual" valueReference="465" description="First moment about the root the retained modes leave out, m L / 2 - Gamma.Lambda: it turns rigidly with the base" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="arm.J_residual" valueReference="466" description="Second moment about the root the retained modes leave out, m L^2 / 3 - Lambda.Lambda" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="base.a_y" valueReference="476" description="Base acceleration along the arm&apos;s axis, in the turning frame (connect RPAxes&apos;s slider.a_y; 0: a base that does not turn)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="base.omega" valueReference="477" description="Rotation rate of the base&apos;s frame about the vertical (connect RPAxes&apos;s rot.omega)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="base.alpha" valueReference="478" description="Angular acceleration of the base&apos;s frame (connect RPAxes&apos;s rot.alpha)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="arm.F_axial" valueReference="517" description="Force of the arm on its root along the arm beyond its rigid share (connect to RPAxes&apos;s slider.F_arm_y); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="arm.M_base" valueReference="518" description="Moment of the arm on its root about the vertical beyond its rigid share (connect to RPAxes&apos;s rot.M_arm; the frame gets M_base + r F_axial); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="arm.I_xy" valueReference="519" description="State-dependent inertia Gamma.H q coupling a_x and a_y (connect to RPAxes&apos;s payload.I_xy)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="arm.I_yy" valueReference="520" description="State-dependent inertia -|H q|^2 along the arm (connect to RPAxes&apos;s payload.I_yy)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="arm.I_xa" valueReference="521" description="State-dependent inertia q.H q / 2 coupling a_x and alpha (connect to RPAxes&apos;s payload.I_xa)" causality="output" variability="continuous">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="arm.I_ya" valueReference="522" description="State-dependent inertia Gamma.q - Lambda.H q coupling a_y and alpha (connect to RPAxes&apos;s payload.I_ya)" causality="output" variability="continuous">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="arm.I_aa" valueReference="523" description="State-dependent rotary inertia q.(I - G) q (connect to RPAxes&apos;s payload.I_aa)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.00005"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="arm.m_tip" valueReference="700" description="Point mass at the arm&apos;s tip, the payload: the modes solve the tip-mass frequency equation, mass-normalised with it; 0: the empty arm" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="15" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="arm.F_tip" valueReference="701" description="Force at the arm&apos;s tip along the bending direction (a hammer test, a collision): phi_i(L) F_tip on each mode, the rest reaches the base through the arm" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="arm.strain_root" valueReference="710" description="Surface strain at the clamp, (h / 2) sum phi_i&apos;&apos;(0) q_i (a strain gauge at the root)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="arm.a_tip" valueReference="711" description="Tip acceleration along the bending direction, slider.a + sum phi_i(L) q_i&apos;&apos; on a base that does not turn (an accelerometer at the tip; depends directly on the tip force and the base&apos;s acceleration)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 54 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="56" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 54 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 54 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="27 28 29 30 31 32" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="18 27 28 29 30 31 32 33 34 35 36 37 38 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
    </Outputs>
    <Derivatives>
      <Unknown index="39" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="34" dependenciesKind="dependent"/>
      <Unknown index="41" dependencies="35" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="36" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="37" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="38" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="18 27 28 29 30 31 32 33 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
      <Unknown index="46" dependencies="18 27 28 29 30 31 32 34 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
      <Unknown index="47" dependencies="18 27 28 29 30 31 32 35 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
      <Unknown index="48" dependencies="18 27 28 29 30 31 32 36 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
      <Unknown index="49" dependencies="18 27 28 29 30 31 32 37 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
      <Unknown index="50" dependencies="18 27 28 29 30 31 32 38 53 54 55 65" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed fixed"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
