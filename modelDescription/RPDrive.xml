<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RPDrive" guid="{692c5b29-7fdb-c224-087d-900b2c471732}" description="RP manipulator drive: PMSM in phase variables, ball screw and slider; the arm&apos;s force is an input" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RPDrive" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RPDrive" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="A/s">
      <BaseUnit s="-1" A="1"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
      <DisplayUnit name="mH" factor="1000" offset="0"/>
    </Unit>
    <Unit name="Wb">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SupplyMode">
      <Enumeration>
        <Item name="direct" value="1" description="three-phase sine at supply.f switched on at t = 0"/>
        <Item name="ramp" value="2" description="V/f soft start: frequency and amplitude ramp up over supply.t_ramp"/>
        <Item name="ideal" value="3" description="motor bypassed: the base moves at f lead / p from t = 0"/>
        <Item name="external" value="4" description="phase voltages from the inputs supply.u_a, u_b, u_c"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SolverMethod">
      <Enumeration>
        <Item name="dopri5" value="1" description="Dormand-Prince 5(4), 4th-order dense output"/>
        <Item name="dop853" value="2" description="Dormand-Prince 8(5,3), 7th-order dense output"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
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
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="supply.mode" valueReference="1" description="Supply mode: direct = 1, ramp = 2, ideal = 3, external = 4" causality="parameter" variability="fixed">
      <Enumeration declaredType="SupplyMode" min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="supply.f" valueReference="2" description="Supply frequency; synchronous speed is 60 f / p r/min (tunable: the phase stays continuous)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0" start="30"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="supply.t_ramp" valueReference="3" description="Ramp time of the V/f soft start (mode ramp)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="supply.k_U" valueReference="4" description="Amplitude rule: phase voltage amplitude U = k_U psi_f 2 pi f (1.2: 20 % above the back EMF)" causality="parameter" variability="tunable">
      <Real min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="motor.p" valueReference="10" description="Pole pairs" causality="parameter" variability="fixed">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="motor.R" valueReference="11" description="Stator phase resistance (estimate)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="motor.L" valueReference="12" description="Self inductance of a phase (estimate; L - M is the synchronous inductance)" causality="parameter" variability="fixed">
      <Real unit="H" min="0" start="0.0035"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor.M" valueReference="13" description="Mutual inductance between phases, negative (estimate)" causality="parameter" variability="fixed">
      <Real unit="H" start="-0.0015"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor.psi_f" valueReference="14" description="Permanent-magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)" causality="parameter" variability="fixed">
      <Real unit="Wb" min="0" start="0.0589"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="motor.J" valueReference="15" description="Rotor inertia (paper, table 2-2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.000067"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="motor.R_b" valueReference="16" description="Rotor viscous loss (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="motor.theta0" valueReference="17" description="Initial rotor angle; the slider starts at theta0 lead / (2 pi) with the screw relaxed" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="screw.lead" valueReference="20" description="Ball screw lead, travel per revolution (paper, table 2-3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="screw.J" valueReference="21" description="Screw inertia (15 mm x 0.4 m steel)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0000156"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="screw.K" valueReference="22" description="Equivalent torsional stiffness between rotor angle and nut (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" start="80"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="slider.m" valueReference="30" description="Nut and slider mass (estimate)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="slider.R_f" valueReference="31" description="Slider viscous friction (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="slider.m_payload" valueReference="32" description="Rigid mass carried besides the slider; set it to FlexibleArm&apos;s arm.m_residual when the two are coupled" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (its steps span communication points while the importer changes nothing)" causality="parameter" variability="fixed">
      <Enumeration declaredType="SolverMethod" min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="supply.u_a" valueReference="100" description="Phase a voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="supply.u_b" valueReference="101" description="Phase b voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="supply.u_c" valueReference="102" description="Phase c voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="slider.F_arm" valueReference="103" description="Force of the arm on the slider (connect FlexibleArm&apos;s arm.F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="motor.speed" valueReference="200" description="Rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="motor.theta" valueReference="201" description="Rotor angle" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="motor.i_a" valueReference="202" description="Phase a current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="motor.i_b" valueReference="203" description="Phase b current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="motor.i_c" valueReference="204" description="Phase c current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="motor.torque" valueReference="205" description="Electromagnetic torque" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="slider.x" valueReference="210" description="Slider position" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="slider.v" valueReference="211" description="Slider speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="slider.a" valueReference="212" description="Slider acceleration (depends directly on the slider force input)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="screw.twist" valueReference="240" description="Screw twist theta - 2 pi x / lead (continuous state)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="der(motor.i_a)" valueReference="300" description="Time derivative of motor.i_a" causality="local" variability="continuous">
      <Real unit="A/s" derivative="27"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="der(motor.i_b)" valueReference="301" description="Time derivative of motor.i_b" causality="local" variability="continuous">
      <Real unit="A/s" derivative="28"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="der(screw.twist)" valueReference="302" description="Time derivative of screw.twist" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="34"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(motor.speed)" valueReference="303" description="Time derivative of motor.speed" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(slider.x)" valueReference="304" description="Time derivative of slider.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="31"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(slider.v)" valueReference="305" description="Time derivative of slider.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="32"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies="25" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="31 34" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="27 28" dependenciesKind="dependent dependent"/>
      <Unknown index="30" dependencies="27 28 31 34" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="24 32 34" dependenciesKind="fixed dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="35" dependencies="21 22 23 25 27 31 34" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="21 22 23 25 28 31 34" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="25 32" dependenciesKind="dependent dependent"/>
      <Unknown index="38" dependencies="25 27 28 31 34" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="24 32 34" dependenciesKind="fixed dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
