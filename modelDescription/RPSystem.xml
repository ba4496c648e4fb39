<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RPSystem" guid="{087b3478-d320-3270-f250-1bbf81996357}" description="RP flexible manipulator: PMSM, ball screw, slider and flexible arm, coupled both ways" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="3">
  <ModelExchange modelIdentifier="RPSystem" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RPSystem" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="V/s">
      <BaseUnit kg="1" m="2" s="-4" A="-1"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Ohm/s">
      <BaseUnit kg="1" m="2" s="-4" A="-2"/>
    </Unit>
    <Unit name="A.s/rad">
      <BaseUnit s="1" A="1" rad="-1"/>
    </Unit>
    <Unit name="A/rad">
      <BaseUnit A="1" rad="-1"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="0.000001" offset="0"/>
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
    <ScalarVariable name="supply.mode" valueReference="1" description="Supply mode: direct = 1, ramp = 2, ideal = 3, external = 4, servo = 5" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="supply.f" valueReference="2" description="Supply frequency; synchronous speed is 60 f / p r/min (tunable: the phase stays continuous)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0" start="30"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="supply.t_ramp" valueReference="3" description="Ramp time of the V/f soft start (mode ramp)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="supply.k_U" valueReference="4" description="Amplitude rule: phase voltage amplitude U = k_U psi_f 2 pi f (1.2: 20 % above the back EMF)" causality="parameter" variability="tunable">
      <Real unit="1" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="motor.p" valueReference="10" description="Pole pairs" causality="parameter" variability="fixed">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="motor.R" valueReference="11" description="Stator phase resistance (estimate)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="motor.L" valueReference="12" description="Self inductance of a phase (estimate; L - M is the synchronous inductance)" causality="parameter" variability="fixed">
      <Real unit="H" min="0" start="0.0035"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="motor.M" valueReference="13" description="Mutual inductance between phases, negative (estimate)" causality="parameter" variability="fixed">
      <Real unit="H" start="-0.0015"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor.psi_f" valueReference="14" description="Permanent-magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)" causality="parameter" variability="fixed">
      <Real unit="Wb" min="0" start="0.0589"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor.J" valueReference="15" description="Rotor inertia (paper, table 2-2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.000067"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="motor.R_b" valueReference="16" description="Rotor viscous loss (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="motor.theta0" valueReference="17" description="Initial rotor angle; the slider starts at theta0 lead / (2 pi) with the screw relaxed" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="screw.lead" valueReference="20" description="Ball screw lead, travel per revolution (paper, table 2-3)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.01"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="screw.J" valueReference="21" description="Screw inertia (15 mm x 0.4 m steel)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0000156"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="screw.K" valueReference="22" description="Equivalent torsional stiffness between rotor angle and nut (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" start="80"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="slider.m" valueReference="30" description="Nut and slider mass (estimate)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="slider.R_f" valueReference="31" description="Slider viscous friction (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="arm.length" valueReference="40" description="Arm length (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.35"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="arm.width" valueReference="41" description="Arm width (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="arm.thickness" valueReference="42" description="Arm thickness in the bending direction (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="arm.rho" valueReference="43" description="Arm density, epoxy board (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0" start="2030"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="arm.E" valueReference="44" description="Arm Young&apos;s modulus (paper, table 2-1)" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0" start="25240000000"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="arm.zeta" valueReference="45" description="Modal damping ratio of every mode (estimate)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="arm.n_modes" valueReference="46" description="Number of retained bending modes" causality="parameter" variability="fixed">
      <Integer min="1" max="6" start="3"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="arm.m" valueReference="60" description="Arm mass rho A L" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="arm.m_residual" valueReference="61" description="Arm mass the retained modes leave out, m - sum Gamma_i^2: it moves rigidly with the base" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="arm.f[1]" valueReference="62" description="Natural frequency of bending mode 1 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="arm.f[2]" valueReference="63" description="Natural frequency of bending mode 2 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="arm.f[3]" valueReference="64" description="Natural frequency of bending mode 3 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="arm.f[4]" valueReference="65" description="Natural frequency of bending mode 4 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="arm.f[5]" valueReference="66" description="Natural frequency of bending mode 5 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="arm.f[6]" valueReference="67" description="Natural frequency of bending mode 6 (0 if not retained)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="inverter.U_dc" valueReference="70" description="Inverter DC-bus voltage (200 V class drive); the phase-voltage amplitude reaches U_dc / sqrt(3) (mode servo)" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="300"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="servo.i_max" valueReference="71" description="Current limit, peak phase current (estimate: 3 x rated)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="servo.f_current" valueReference="72" description="Current-loop bandwidth: K_p = L_s w, K_i = R w (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="servo.f_speed" valueReference="73" description="Speed-loop bandwidth: K_p = J w / K_t, K_i = K_p w / 10, J including the screw-reflected mass (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="100"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="servo.f_position" valueReference="74" description="Position-loop bandwidth: K_p = w on the motor angle, semi-closed loop (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="servo.k_ff" valueReference="75" description="Speed feed-forward gain: share of the command&apos;s speed added to the speed reference" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="servo.control" valueReference="76" description="Outermost closed loop: position = 1, speed = 2, current = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="servo.profile" valueReference="77" description="Position command: external = 1 (servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="servo.distance" valueReference="78" description="Move distance from the initial position (built-in profiles)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="servo.v_max" valueReference="79" description="Speed limit of the move" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="servo.a_max" valueReference="80" description="Acceleration limit of the move" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="servo.j_max" valueReference="81" description="Jerk limit of the S-curve move" causality="parameter" variability="fixed">
      <Real unit="m/s3" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="servo.t_start" valueReference="82" description="Start time of the move" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="servo.shaper" valueReference="83" description="Input shaper on the built-in move: none = 1, ZV = 2, ZVD = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="servo.shaper_f" valueReference="84" description="Shaper frequency with damping arm.zeta; 0 tunes the shaper to the mode servo.shaper_tuning names (RPDrive: arm.f[1] of the default arm)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="servo.shaper_tuning" valueReference="85" description="Mode the shaper is tuned to when servo.shaper_f = 0: clamped = 1 (arm.f[1], arm.zeta), closed_loop = 2 (the arm-dominated mode of the closed loop linearized at standstill, as fmu-build modes reports it)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="servo.Kp_i" valueReference="90" description="Current-loop proportional gain L_s 2 pi f_current" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="servo.Ki_i" valueReference="91" description="Current-loop integral gain R 2 pi f_current" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="servo.Kp_w" valueReference="92" description="Speed-loop proportional gain J 2 pi f_speed / K_t" causality="calculatedParameter" variability="fixed">
      <Real unit="A.s/rad"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="servo.Ki_w" valueReference="93" description="Speed-loop integral gain Kp_w 2 pi f_speed / 10" causality="calculatedParameter" variability="fixed">
      <Real unit="A/rad"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="servo.Kp_x" valueReference="94" description="Position-loop gain 2 pi f_position (rotor angle error to speed reference)" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="servo.f_shaper" valueReference="95" description="Natural frequency the shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="servo.zeta_shaper" valueReference="96" description="Damping ratio the shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="supply.u_a" valueReference="100" description="Phase a voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="supply.u_b" valueReference="101" description="Phase b voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="supply.u_c" valueReference="102" description="Phase c voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="slider.F_ext" valueReference="104" description="External force on the slider in the direction of travel" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="servo.x_ref" valueReference="106" description="Servo position command (mode servo, profile external)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="servo.speed_ref" valueReference="107" description="Servo rotor speed command (mode servo, control speed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="servo.i_q_ref" valueReference="108" description="Servo q-current command (mode servo, control current)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="motor.T_load" valueReference="119" description="Load torque on the rotor, opposing positive rotation" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="motor.psi_5" valueReference="120" description="5th harmonic of the magnet flux relative to psi_f: psi_k = psi_f (cos x_k + psi_5 cos 5 x_k + psi_7 cos 7 x_k), EMF and torque from the same co-energy; 0: sine flux (estimate: a few percent)" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="motor.psi_7" valueReference="121" description="7th harmonic of the magnet flux relative to psi_f (see motor.psi_5); with sinusoidal q currents the torque ripples at 6 f_e by 1.5 p psi_f I |5 psi_5 - 7 psi_7|" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="motor.T_cog" valueReference="122" description="Cogging torque amplitude: T_cog sin(n_cog theta) from the reluctance energy (T_cog / n_cog) cos(n_cog theta); 0: none (estimate: about 1 % of the rated 1.3 N.m)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1.3" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="motor.n_cog" valueReference="123" description="Cogging periods per mechanical revolution, lcm(slots, 2 p): 24 for 12 slots and 8 poles (estimate: the paper&apos;s slot count is not published)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="24"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="inverter.t_dead" valueReference="124" description="Inverter dead time, averaged over a PWM period: each leg short by U_dc t_dead f_sw sign(i_k) (mode servo, the only supply made by the inverter); 0: ideal inverter (estimate: 2 us)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="inverter.f_sw" valueReference="125" description="Inverter switching (PWM) frequency, for the dead time&apos;s averaged error (estimate: 10 kHz)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="10000"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="inverter.i_band" valueReference="126" description="Current band of the dead time&apos;s sign: the error goes smoothly from -1 to +1 times its full value over |i| &lt; i_band, where the switch node does not finish commutating within the dead time (estimate: 2 C_oss U_dc / t_dead = 0.05 A)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="servo.i_offset_a" valueReference="127" description="Offset of the phase-a current sensor: the servo measures i_a + i_offset_a (a torque ripple at f_e); 0: exact" causality="parameter" variability="fixed">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="servo.i_offset_b" valueReference="128" description="Offset of the phase-b current sensor; phase c is computed from a and b" causality="parameter" variability="fixed">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="servo.i_gain_b" valueReference="129" description="Gain error of the phase-b current sensor against phase a: it measures (1 + i_gain_b) i_b (a torque ripple at 2 f_e); 0: exact" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="motor.speed" valueReference="200" description="Rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="motor.theta" valueReference="201" description="Rotor angle" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="motor.i_a" valueReference="202" description="Phase a current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="motor.i_b" valueReference="203" description="Phase b current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="motor.i_c" valueReference="204" description="Phase c current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="motor.torque" valueReference="205" description="Magnetic torque on the rotor: electromagnetic, plus cogging when motor.T_cog &gt; 0" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="motor.i_d" valueReference="206" description="Direct-axis current (amplitude-invariant Park transform)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="motor.i_q" valueReference="207" description="Quadrature-axis current; torque = 1.5 p psi_f i_q" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="motor.u_d" valueReference="208" description="Direct-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="motor.u_q" valueReference="209" description="Quadrature-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="slider.x" valueReference="210" description="Slider position" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="slider.v" valueReference="211" description="Slider speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="slider.a" valueReference="212" description="Slider acceleration (depends directly on the slider force input)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="servo.x_cmd" valueReference="213" description="Servo position command after shaping (mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="servo.error" valueReference="214" description="Servo following error servo.x_cmd - slider.x (mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="arm.w_tip" valueReference="220" description="Tip deflection relative to the base" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="arm.w_mode[1]" valueReference="221" description="Tip deflection contributed by mode 1 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="arm.w_mode[2]" valueReference="222" description="Tip deflection contributed by mode 2 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="arm.w_mode[3]" valueReference="223" description="Tip deflection contributed by mode 3 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="arm.w_mode[4]" valueReference="224" description="Tip deflection contributed by mode 4 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="arm.w_mode[5]" valueReference="225" description="Tip deflection contributed by mode 5 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="arm.w_mode[6]" valueReference="226" description="Tip deflection contributed by mode 6 (0 if not retained)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="arm.F_base" valueReference="230" description="Force of the arm&apos;s modes on the base (connect to RPDrive&apos;s slider.F_arm); depends on the arm&apos;s state only (and on base.omega)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="screw.twist" valueReference="240" description="Screw twist theta - 2 pi x / lead (continuous state)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="servo.z_d" valueReference="241" description="Integral term of the d-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="servo.z_q" valueReference="242" description="Integral term of the q-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="servo.z_w" valueReference="243" description="Integral term of the speed PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="arm.q[1]" valueReference="250" description="Modal coordinate of mode 1 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="arm.q[2]" valueReference="251" description="Modal coordinate of mode 2 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="arm.q[3]" valueReference="252" description="Modal coordinate of mode 3 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="arm.q[4]" valueReference="253" description="Modal coordinate of mode 4 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="arm.q[5]" valueReference="254" description="Modal coordinate of mode 5 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="arm.q[6]" valueReference="255" description="Modal coordinate of mode 6 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="arm.qd[1]" valueReference="260" description="Modal velocity of mode 1 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="arm.qd[2]" valueReference="261" description="Modal velocity of mode 2 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="arm.qd[3]" valueReference="262" description="Modal velocity of mode 3 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="arm.qd[4]" valueReference="263" description="Modal velocity of mode 4 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="arm.qd[5]" valueReference="264" description="Modal velocity of mode 5 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="arm.qd[6]" valueReference="265" description="Modal velocity of mode 6 (continuous state)" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="der(motor.i_a)" valueReference="300" description="Time derivative of motor.i_a" causality="local" variability="continuous">
      <Real unit="A/s" derivative="77"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="der(motor.i_b)" valueReference="301" description="Time derivative of motor.i_b" causality="local" variability="continuous">
      <Real unit="A/s" derivative="78"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="der(screw.twist)" valueReference="302" description="Time derivative of screw.twist" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="98"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="der(motor.speed)" valueReference="303" description="Time derivative of motor.speed" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="75"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="der(slider.x)" valueReference="304" description="Time derivative of slider.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="85"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="der(slider.v)" valueReference="305" description="Time derivative of slider.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="86"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="der(servo.z_d)" valueReference="306" description="Time derivative of servo.z_d" causality="local" variability="continuous">
      <Real unit="V/s" derivative="99"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="der(servo.z_q)" valueReference="307" description="Time derivative of servo.z_q" causality="local" variability="continuous">
      <Real unit="V/s" derivative="100"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="der(servo.z_w)" valueReference="308" description="Time derivative of servo.z_w" causality="local" variability="continuous">
      <Real unit="A/s" derivative="101"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="der(arm.q[1])" valueReference="309" description="Time derivative of arm.q[1]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="102"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="der(arm.q[2])" valueReference="310" description="Time derivative of arm.q[2]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="der(arm.q[3])" valueReference="311" description="Time derivative of arm.q[3]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="104"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="der(arm.q[4])" valueReference="312" description="Time derivative of arm.q[4]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="105"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="der(arm.q[5])" valueReference="313" description="Time derivative of arm.q[5]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="106"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="der(arm.q[6])" valueReference="314" description="Time derivative of arm.q[6]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s" derivative="107"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="der(arm.qd[1])" valueReference="315" description="Time derivative of arm.qd[1]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="108"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(arm.qd[2])" valueReference="316" description="Time derivative of arm.qd[2]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="109"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="der(arm.qd[3])" valueReference="317" description="Time derivative of arm.qd[3]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="110"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="der(arm.qd[4])" valueReference="318" description="Time derivative of arm.qd[4]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="111"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="der(arm.qd[5])" valueReference="319" description="Time derivative of arm.qd[5]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="112"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="der(arm.qd[6])" valueReference="320" description="Time derivative of arm.qd[6]" causality="local" variability="continuous">
      <Real unit="sqrt(kg).m/s2" derivative="113"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="slider.F_s" valueReference="600" description="Static (breakaway) friction of the guide and the nut: at rest the slider stays held while the rest of the machine pushes with at most F_s (0: no friction)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="slider.F_c" valueReference="601" description="Coulomb (sliding) friction of the guide and the nut, at most slider.F_s; sliding at v the friction is F_c + (F_s - F_c) exp(-(v / v_s)^2) against the motion" causality="parameter" variability="fixed">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="slider.v_s" valueReference="602" description="Stribeck velocity: the friction falls from F_s toward F_c over about v_s" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="slider.x_min" valueReference="603" description="Lower end of the travel: the stop there pushes the slider forward while slider.x &lt; x_min (with slider.stops on)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.15"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="slider.x_max" valueReference="604" description="Upper end of the travel: the stop there pushes back while slider.x &gt; x_max (with slider.stops on), never pulls" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="slider.k_stop" valueReference="605" description="Contact stiffness of the end stops" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="1000000"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="slider.d_stop" valueReference="606" description="Contact damping of the end stops: a stop pushes with max(0, k_stop d + d_stop d&apos;), d the penetration" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="200"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="slider.stops" valueReference="607" description="End stops at slider.x_min and slider.x_max (false: unlimited travel, the smooth model)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="slider.F_fr" valueReference="620" description="Friction force on the slider (guide and nut, beside slider.R_f): the sliding law&apos;s, or while slider.stuck the force that holds it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="slider.F_stop" valueReference="621" description="Force of the end stops on the slider (negative at x_max, positive at x_min, 0 out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="slider.stuck" valueReference="622" description="Whether friction holds the slider (it changes at events only)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="slider.z_friction" valueReference="630" description="Event indicator of the slider&apos;s friction: sliding, its speed over slider.v_s (+1e-12); stuck, 1 - |F_a| / F_s; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="slider.z_stop_max" valueReference="631" description="Event indicator of the stop at slider.x_max: the contact force over the force of 1 mm, negative while free (+1e-12); positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="slider.z_stop_min" valueReference="632" description="Event indicator of the stop at slider.x_min, as slider.z_stop_max; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.00005"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="inverter.u_a" valueReference="651" description="Phase a voltage applied to the winding: the servo inverter&apos;s output with the dead time&apos;s averaged error (mode servo), the V/f supply&apos;s (direct, ramp), supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="inverter.u_b" valueReference="652" description="Phase b voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="inverter.u_c" valueReference="653" description="Phase c voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="servo.f_sample" valueReference="657" description="Sample rate of the digital drive: the current, speed and position loops run at the instants k / f_sample (time events in model exchange), the inverter holds each voltage command for a period (zero-order hold); 0: the continuous servo" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="servo.delay" valueReference="658" description="Computation delay of the sampled drive in samples: the voltage computed at sample k is applied from sample k + delay on (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="servo.speed_divider" valueReference="659" description="The sampled drive&apos;s speed loop runs every n-th sample, its q-current reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="servo.position_divider" valueReference="660" description="The sampled drive&apos;s position loop runs every n-th sample, its speed reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="encoder.bits" valueReference="661" description="Encoder resolution in bits per revolution: the sampled drive reads the rotor angle rounded down to 2 pi / 2^bits and the speed as the change of that angle over the speed loop&apos;s period; 0: ideal angle and speed (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="32" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="arm.m_tip" valueReference="700" description="Point mass at the arm&apos;s tip, the payload: the modes solve the tip-mass frequency equation, mass-normalised with it; 0: the empty arm" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="15" start="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="arm.F_tip" valueReference="701" description="Force at the arm&apos;s tip along the bending direction (a hammer test, a collision): phi_i(L) F_tip on each mode, the rest reaches the base through the arm" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="servo.i_q_ff" valueReference="702" description="q current added to the servo&apos;s speed-loop output (to servo.i_q_ref in current control), within the current limit: an outer damping controller&apos;s command (mode servo)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="arm.strain_root" valueReference="710" description="Surface strain at the clamp, (h / 2) sum phi_i&apos;&apos;(0) q_i (a strain gauge at the root)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="arm.a_tip" valueReference="711" description="Tip acceleration along the bending direction, slider.a + sum phi_i(L) q_i&apos;&apos; on a base that does not turn (an accelerometer at the tip; depends directly on the tip force and the base&apos;s acceleration)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="75" dependencies="75" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="85 98" dependenciesKind="dependent dependent"/>
      <Unknown index="77" dependencies="77" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="78" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="77 78" dependenciesKind="dependent dependent"/>
      <Unknown index="80" dependencies="77 78 85 98" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="77 78 85 98" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="77 78 85 98" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="57 58 59 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="57 58 59 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="85" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="88" dependencies="61" dependenciesKind="fixed"/>
      <Unknown index="89" dependencies="61 85" dependenciesKind="fixed dependent"/>
      <Unknown index="90" dependencies="102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="102" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="103" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="104" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="105" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="106" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="107" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="143" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="144" dependencies="85 86" dependenciesKind="dependent dependent"/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="57 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="58 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="59 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    </Outputs>
    <Derivatives>
      <Unknown index="114" dependencies="57 58 59 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="57 58 59 61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="75 86" dependenciesKind="dependent dependent"/>
      <Unknown index="117" dependencies="64 75 77 78 85 98" dependenciesKind="fixed dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="120" dependencies="61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="61 62 63 75 77 78 85 98 99 100 101 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="61 62 75 85 98" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="108" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="109" dependenciesKind="dependent"/>
      <Unknown index="125" dependencies="110" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="111" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="112" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="113" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="130" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="131" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="132" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="133" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
      <Unknown index="134" dependencies="60 85 86 98 102 103 104 105 106 107 108 109 110 111 112 113 159" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
