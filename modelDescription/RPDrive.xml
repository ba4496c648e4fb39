<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RPDrive" guid="{95b80ff7-34ca-8c98-6008-575685c63f75}" description="RP manipulator drive: PMSM in phase variables, ball screw and slider; the arm&apos;s force is an input" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="3">
  <ModelExchange modelIdentifier="RPDrive" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RPDrive" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="slider.m_payload" valueReference="32" description="Rigid mass carried besides the slider; set it to FlexibleArm&apos;s arm.m_residual when the two are coupled" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="inverter.U_dc" valueReference="70" description="Inverter DC-bus voltage (200 V class drive); the phase-voltage amplitude reaches U_dc / sqrt(3) (mode servo)" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="300"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="servo.i_max" valueReference="71" description="Current limit, peak phase current (estimate: 3 x rated)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="servo.f_current" valueReference="72" description="Current-loop bandwidth: K_p = L_s w, K_i = R w (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="servo.f_speed" valueReference="73" description="Speed-loop bandwidth: K_p = J w / K_t, K_i = K_p w / 10, J including the screw-reflected mass (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="100"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="servo.f_position" valueReference="74" description="Position-loop bandwidth: K_p = w on the motor angle, semi-closed loop (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="servo.k_ff" valueReference="75" description="Speed feed-forward gain: share of the command&apos;s speed added to the speed reference" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="servo.control" valueReference="76" description="Outermost closed loop: position = 1, speed = 2, current = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="servo.profile" valueReference="77" description="Position command: external = 1 (servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="servo.distance" valueReference="78" description="Move distance from the initial position (built-in profiles)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="servo.v_max" valueReference="79" description="Speed limit of the move" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="servo.a_max" valueReference="80" description="Acceleration limit of the move" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="servo.j_max" valueReference="81" description="Jerk limit of the S-curve move" causality="parameter" variability="fixed">
      <Real unit="m/s3" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="servo.t_start" valueReference="82" description="Start time of the move" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="servo.shaper" valueReference="83" description="Input shaper on the built-in move: none = 1, ZV = 2, ZVD = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="servo.shaper_f" valueReference="84" description="Shaper frequency with damping arm.zeta; 0 tunes the shaper to the mode servo.shaper_tuning names (RPDrive: arm.f[1] of the default arm)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="servo.Kp_i" valueReference="90" description="Current-loop proportional gain L_s 2 pi f_current" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="servo.Ki_i" valueReference="91" description="Current-loop integral gain R 2 pi f_current" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="servo.Kp_w" valueReference="92" description="Speed-loop proportional gain J 2 pi f_speed / K_t" causality="calculatedParameter" variability="fixed">
      <Real unit="A.s/rad"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="servo.Ki_w" valueReference="93" description="Speed-loop integral gain Kp_w 2 pi f_speed / 10" causality="calculatedParameter" variability="fixed">
      <Real unit="A/rad"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="servo.Kp_x" valueReference="94" description="Position-loop gain 2 pi f_position (rotor angle error to speed reference)" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="servo.f_shaper" valueReference="95" description="Natural frequency the shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="servo.zeta_shaper" valueReference="96" description="Damping ratio the shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="supply.u_a" valueReference="100" description="Phase a voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="supply.u_b" valueReference="101" description="Phase b voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="supply.u_c" valueReference="102" description="Phase c voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="slider.F_arm" valueReference="103" description="Force of the arm on the slider (connect FlexibleArm&apos;s arm.F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="servo.x_ref" valueReference="106" description="Servo position command (mode servo, profile external)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="servo.speed_ref" valueReference="107" description="Servo rotor speed command (mode servo, control speed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="servo.i_q_ref" valueReference="108" description="Servo q-current command (mode servo, control current)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="motor.T_load" valueReference="119" description="Load torque on the rotor, opposing positive rotation" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="motor.psi_5" valueReference="120" description="5th harmonic of the magnet flux relative to psi_f: psi_k = psi_f (cos x_k + psi_5 cos 5 x_k + psi_7 cos 7 x_k), EMF and torque from the same co-energy; 0: sine flux (estimate: a few percent)" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="motor.psi_7" valueReference="121" description="7th harmonic of the magnet flux relative to psi_f (see motor.psi_5); with sinusoidal q currents the torque ripples at 6 f_e by 1.5 p psi_f I |5 psi_5 - 7 psi_7|" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="motor.T_cog" valueReference="122" description="Cogging torque amplitude: T_cog sin(n_cog theta) from the reluctance energy (T_cog / n_cog) cos(n_cog theta); 0: none (estimate: about 1 % of the rated 1.3 N.m)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1.3" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="motor.n_cog" valueReference="123" description="Cogging periods per mechanical revolution, lcm(slots, 2 p): 24 for 12 slots and 8 poles (estimate: the paper&apos;s slot count is not published)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="24"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="inverter.t_dead" valueReference="124" description="Inverter dead time, averaged over a PWM period: each leg short by U_dc t_dead f_sw sign(i_k) (mode servo, the only supply made by the inverter); 0: ideal inverter (estimate: 2 us)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="inverter.f_sw" valueReference="125" description="Inverter switching (PWM) frequency, for the dead time&apos;s averaged error (estimate: 10 kHz)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="10000"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="inverter.i_band" valueReference="126" description="Current band of the dead time&apos;s sign: the error goes smoothly from -1 to +1 times its full value over |i| &lt; i_band, where the switch node does not finish commutating within the dead time (estimate: 2 C_oss U_dc / t_dead = 0.05 A)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="servo.i_offset_a" valueReference="127" description="Offset of the phase-a current sensor: the servo measures i_a + i_offset_a (a torque ripple at f_e); 0: exact" causality="parameter" variability="fixed">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="servo.i_offset_b" valueReference="128" description="Offset of the phase-b current sensor; phase c is computed from a and b" causality="parameter" variability="fixed">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="servo.i_gain_b" valueReference="129" description="Gain error of the phase-b current sensor against phase a: it measures (1 + i_gain_b) i_b (a torque ripple at 2 f_e); 0: exact" causality="parameter" variability="fixed">
      <Real unit="1" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="motor.speed" valueReference="200" description="Rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="motor.theta" valueReference="201" description="Rotor angle" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="motor.i_a" valueReference="202" description="Phase a current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="motor.i_b" valueReference="203" description="Phase b current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="motor.i_c" valueReference="204" description="Phase c current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="motor.torque" valueReference="205" description="Magnetic torque on the rotor: electromagnetic, plus cogging when motor.T_cog &gt; 0" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="motor.i_d" valueReference="206" description="Direct-axis current (amplitude-invariant Park transform)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="motor.i_q" valueReference="207" description="Quadrature-axis current; torque = 1.5 p psi_f i_q" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="motor.u_d" valueReference="208" description="Direct-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="motor.u_q" valueReference="209" description="Quadrature-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="slider.x" valueReference="210" description="Slider position" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="slider.v" valueReference="211" description="Slider speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="slider.a" valueReference="212" description="Slider acceleration (depends directly on the slider force input)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="servo.x_cmd" valueReference="213" description="Servo position command after shaping (mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="servo.error" valueReference="214" description="Servo following error servo.x_cmd - slider.x (mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="screw.twist" valueReference="240" description="Screw twist theta - 2 pi x / lead (continuous state)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="servo.z_d" valueReference="241" description="Integral term of the d-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="servo.z_q" valueReference="242" description="Integral term of the q-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="servo.z_w" valueReference="243" description="Integral term of the speed PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="der(motor.i_a)" valueReference="300" description="Time derivative of motor.i_a" causality="local" variability="continuous">
      <Real unit="A/s" derivative="62"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(motor.i_b)" valueReference="301" description="Time derivative of motor.i_b" causality="local" variability="continuous">
      <Real unit="A/s" derivative="63"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="der(screw.twist)" valueReference="302" description="Time derivative of screw.twist" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="75"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der(motor.speed)" valueReference="303" description="Time derivative of motor.speed" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="60"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="der(slider.x)" valueReference="304" description="Time derivative of slider.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="70"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="der(slider.v)" valueReference="305" description="Time derivative of slider.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="71"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="der(servo.z_d)" valueReference="306" description="Time derivative of servo.z_d" causality="local" variability="continuous">
      <Real unit="V/s" derivative="76"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="der(servo.z_q)" valueReference="307" description="Time derivative of servo.z_q" causality="local" variability="continuous">
      <Real unit="V/s" derivative="77"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="der(servo.z_w)" valueReference="308" description="Time derivative of servo.z_w" causality="local" variability="continuous">
      <Real unit="A/s" derivative="78"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="slider.F_s" valueReference="600" description="Static (breakaway) friction of the guide and the nut: at rest the slider stays held while the rest of the machine pushes with at most F_s (0: no friction)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="slider.F_c" valueReference="601" description="Coulomb (sliding) friction of the guide and the nut, at most slider.F_s; sliding at v the friction is F_c + (F_s - F_c) exp(-(v / v_s)^2) against the motion" causality="parameter" variability="fixed">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="slider.v_s" valueReference="602" description="Stribeck velocity: the friction falls from F_s toward F_c over about v_s" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="slider.x_min" valueReference="603" description="Lower end of the travel: the stop there pushes the slider forward while slider.x &lt; x_min (with slider.stops on)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.15"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="slider.x_max" valueReference="604" description="Upper end of the travel: the stop there pushes back while slider.x &gt; x_max (with slider.stops on), never pulls" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="slider.k_stop" valueReference="605" description="Contact stiffness of the end stops" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="1000000"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="slider.d_stop" valueReference="606" description="Contact damping of the end stops: a stop pushes with max(0, k_stop d + d_stop d&apos;), d the penetration" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="200"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="slider.stops" valueReference="607" description="End stops at slider.x_min and slider.x_max (false: unlimited travel, the smooth model)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="slider.F_fr" valueReference="620" description="Friction force on the slider (guide and nut, beside slider.R_f): the sliding law&apos;s, or while slider.stuck the force that holds it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="slider.F_stop" valueReference="621" description="Force of the end stops on the slider (negative at x_max, positive at x_min, 0 out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="slider.stuck" valueReference="622" description="Whether friction holds the slider (it changes at events only)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="slider.z_friction" valueReference="630" description="Event indicator of the slider&apos;s friction: sliding, its speed over slider.v_s (+1e-12); stuck, 1 - |F_a| / F_s; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="slider.z_stop_max" valueReference="631" description="Event indicator of the stop at slider.x_max: the contact force over the force of 1 mm, negative while free (+1e-12); positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="slider.z_stop_min" valueReference="632" description="Event indicator of the stop at slider.x_min, as slider.z_stop_max; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.00005"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="inverter.u_a" valueReference="651" description="Phase a voltage applied to the winding: the servo inverter&apos;s output with the dead time&apos;s averaged error (mode servo), the V/f supply&apos;s (direct, ramp), supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="inverter.u_b" valueReference="652" description="Phase b voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="inverter.u_c" valueReference="653" description="Phase c voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="servo.f_sample" valueReference="657" description="Sample rate of the digital drive: the current, speed and position loops run at the instants k / f_sample (time events in model exchange), the inverter holds each voltage command for a period (zero-order hold); 0: the continuous servo" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="servo.delay" valueReference="658" description="Computation delay of the sampled drive in samples: the voltage computed at sample k is applied from sample k + delay on (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="servo.speed_divider" valueReference="659" description="The sampled drive&apos;s speed loop runs every n-th sample, its q-current reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="servo.position_divider" valueReference="660" description="The sampled drive&apos;s position loop runs every n-th sample, its speed reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="encoder.bits" valueReference="661" description="Encoder resolution in bits per revolution: the sampled drive reads the rotor angle rounded down to 2 pi / 2^bits and the speed as the change of that angle over the speed loop&apos;s period; 0: ideal angle and speed (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="32" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="60" dependencies="60" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="70 75" dependenciesKind="dependent dependent"/>
      <Unknown index="62" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="62 63" dependenciesKind="dependent dependent"/>
      <Unknown index="65" dependencies="62 63 70 75" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="62 63 70 75" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="62 63 70 75" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="70" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="45 70 71 75" dependenciesKind="fixed dependent dependent dependent"/>
      <Unknown index="73" dependencies="46" dependenciesKind="fixed"/>
      <Unknown index="74" dependencies="46 70" dependenciesKind="fixed dependent"/>
      <Unknown index="96" dependencies="45 70 71 75" dependenciesKind="fixed dependent dependent dependent"/>
      <Unknown index="97" dependencies="70 71" dependenciesKind="dependent dependent"/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="42 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="43 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="79" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="60 71" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="49 60 62 63 70 75" dependenciesKind="fixed dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="45 70 71 75" dependenciesKind="fixed dependent dependent dependent"/>
      <Unknown index="85" dependencies="46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="46 47 60 70 75" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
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
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
