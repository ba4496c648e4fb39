<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RPAxes" guid="{7d87f4ff-c9ed-512a-34b0-2995a74c1e43}" description="RP robot drive: both motors, the turning frame, the screw and the slider; the arm&apos;s reaction is an input, its rigid share a payload" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="4">
  <ModelExchange modelIdentifier="RPAxes" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RPAxes" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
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
    <ScalarVariable name="der(rot.motor.i_a)" valueReference="321" description="Time derivative of rot.motor.i_a" causality="local" variability="continuous">
      <Real unit="A/s" derivative="154"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="der(rot.motor.i_b)" valueReference="322" description="Time derivative of rot.motor.i_b" causality="local" variability="continuous">
      <Real unit="A/s" derivative="155"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="der(rot.phi)" valueReference="323" description="Time derivative of rot.phi" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="149"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="der(rot.omega)" valueReference="324" description="Time derivative of rot.omega" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="150"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="der(rot.servo.z_d)" valueReference="325" description="Time derivative of rot.servo.z_d" causality="local" variability="continuous">
      <Real unit="V/s" derivative="166"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="der(rot.servo.z_q)" valueReference="326" description="Time derivative of rot.servo.z_q" causality="local" variability="continuous">
      <Real unit="V/s" derivative="167"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="der(rot.servo.z_w)" valueReference="327" description="Time derivative of rot.servo.z_w" causality="local" variability="continuous">
      <Real unit="A/s" derivative="168"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="rot.supply.mode" valueReference="400" description="Motor 1&apos;s supply: direct = 1, ramp = 2, ideal = 3 (the frame turns at 2 pi f / (p n_g) from t = 0), external = 4 (the default: inputs rot.supply.u_a, u_b, u_c, 0 a shorted winding), servo = 5" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="4"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="rot.supply.f" valueReference="401" description="Motor 1&apos;s supply frequency; the frame&apos;s synchronous speed is 60 f / (p n_g) r/min (tunable: the phase stays continuous)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0" start="30"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="rot.supply.t_ramp" valueReference="402" description="Ramp time of motor 1&apos;s V/f soft start (mode ramp)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="rot.supply.k_U" valueReference="403" description="Motor 1&apos;s amplitude rule: U = k_U psi_f 2 pi f" causality="parameter" variability="tunable">
      <Real unit="1" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="rot.motor.p" valueReference="410" description="Motor 1&apos;s pole pairs (the same motor as motor 2, paper)" causality="parameter" variability="fixed">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="rot.motor.R" valueReference="411" description="Motor 1&apos;s stator phase resistance (estimate)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="rot.motor.L" valueReference="412" description="Motor 1&apos;s self inductance of a phase (estimate)" causality="parameter" variability="fixed">
      <Real unit="H" min="0" start="0.0035"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="rot.motor.M" valueReference="413" description="Motor 1&apos;s mutual inductance between phases, negative (estimate)" causality="parameter" variability="fixed">
      <Real unit="H" start="-0.0015"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="rot.motor.psi_f" valueReference="414" description="Motor 1&apos;s magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)" causality="parameter" variability="fixed">
      <Real unit="Wb" min="0" start="0.0589"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="rot.motor.J" valueReference="415" description="Motor 1&apos;s rotor inertia (paper, table 2-2); the frame sees n_g^2 J" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.000067"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="rot.motor.R_b" valueReference="416" description="Motor 1&apos;s rotor viscous loss (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="rot.motor.theta0" valueReference="417" description="Motor 1&apos;s initial rotor angle; the frame starts at theta0 / n_g" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="rot.gear.ratio" valueReference="420" description="Reducer ratio n_g, motor 1 turns per frame turn, rigid (estimate)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="50"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="rot.frame.J" valueReference="421" description="Inertia of the frame, the screw assembly and motor 2 about the vertical axis, without slider and arm (estimate)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="rot.frame.R_phi" valueReference="422" description="Frame bearing viscous loss (estimate)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.01"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="slider.r0" valueReference="423" description="Radius of the slider from the frame&apos;s axis at slider.x = 0; the arm&apos;s root is at r = r0 + slider.x (estimate)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.2"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="rot.inverter.U_dc" valueReference="430" description="Motor 1&apos;s inverter DC-bus voltage (mode servo)" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="300"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="rot.servo.i_max" valueReference="431" description="Motor 1&apos;s current limit, peak phase current (estimate: 3 x rated)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="rot.servo.f_current" valueReference="432" description="Motor 1&apos;s current-loop bandwidth (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="rot.servo.f_speed" valueReference="433" description="Motor 1&apos;s speed-loop bandwidth: K_p = J w / K_t with J the rotor and, through the reducer, the frame, the slider and the arm&apos;s rigid share at the start radius (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="100"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="rot.servo.f_position" valueReference="434" description="Motor 1&apos;s position-loop bandwidth: K_p = w on the motor angle n_g phi (estimate)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="rot.servo.k_ff" valueReference="435" description="Motor 1&apos;s speed feed-forward gain" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="rot.servo.control" valueReference="436" description="Motor 1&apos;s outermost closed loop: position = 1, speed = 2, current = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="rot.servo.profile" valueReference="437" description="Frame angle command: external = 1 (rot.servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="rot.servo.distance" valueReference="438" description="Frame move from the initial angle (built-in profiles; estimate: a quarter turn)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="rot.servo.v_max" valueReference="439" description="Frame speed limit of the move (estimate)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" start="3"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="rot.servo.a_max" valueReference="440" description="Frame acceleration limit of the move (estimate)" causality="parameter" variability="fixed">
      <Real unit="rad/s2" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="rot.servo.j_max" valueReference="441" description="Frame jerk limit of the S-curve move (estimate)" causality="parameter" variability="fixed">
      <Real unit="rad/s3" min="0" start="300"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="rot.servo.t_start" valueReference="442" description="Start time of the frame&apos;s move" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="rot.servo.shaper" valueReference="443" description="Input shaper on the frame&apos;s move: none = 1, ZV = 2, ZVD = 3" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="rot.servo.shaper_f" valueReference="444" description="Frame shaper frequency with damping arm.zeta; 0 tunes it to the mode rot.servo.shaper_tuning names (RPAxes: arm.f[1] of the default arm)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="rot.servo.Kp_i" valueReference="450" description="Motor 1&apos;s current-loop proportional gain" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="rot.servo.Ki_i" valueReference="451" description="Motor 1&apos;s current-loop integral gain" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm/s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="rot.servo.Kp_w" valueReference="452" description="Motor 1&apos;s speed-loop proportional gain" causality="calculatedParameter" variability="fixed">
      <Real unit="A.s/rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="rot.servo.Ki_w" valueReference="453" description="Motor 1&apos;s speed-loop integral gain" causality="calculatedParameter" variability="fixed">
      <Real unit="A/rad"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="rot.servo.Kp_x" valueReference="454" description="Motor 1&apos;s position-loop gain (rotor angle error to speed reference)" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="rot.servo.f_shaper" valueReference="455" description="Natural frequency the frame&apos;s shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="rot.servo.zeta_shaper" valueReference="456" description="Damping ratio the frame&apos;s shaper is tuned to" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="payload.m" valueReference="460" description="Mass carried along the arm&apos;s axis: set it to FlexibleArm&apos;s arm.m when the two are coupled" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="payload.s" valueReference="461" description="First moment about the root of the arm&apos;s rigid share: set it to FlexibleArm&apos;s arm.s_residual" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="payload.J" valueReference="462" description="Second moment about the root of the arm&apos;s rigid share: set it to FlexibleArm&apos;s arm.J_residual" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="rot.supply.u_a" valueReference="470" description="Motor 1&apos;s phase a voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="rot.supply.u_b" valueReference="471" description="Motor 1&apos;s phase b voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="rot.supply.u_c" valueReference="472" description="Motor 1&apos;s phase c voltage (mode external)" causality="input" variability="continuous">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="rot.servo.x_ref" valueReference="473" description="Frame angle command (mode servo, profile external)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="rot.servo.speed_ref" valueReference="474" description="Motor 1&apos;s rotor speed command (mode servo, control speed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="rot.servo.i_q_ref" valueReference="475" description="Motor 1&apos;s q-current command (mode servo, control current)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="slider.F_arm_y" valueReference="479" description="Force of the arm on the slider along the arm&apos;s axis (connect FlexibleArm&apos;s arm.F_axial)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="rot.M_arm" valueReference="480" description="Moment of the arm about the vertical through its root (connect FlexibleArm&apos;s arm.M_base)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="payload.I_xy" valueReference="481" description="State-dependent inertia of the arm coupling a_x and a_y (connect FlexibleArm&apos;s arm.I_xy)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="payload.I_yy" valueReference="482" description="State-dependent inertia of the arm along its axis (connect FlexibleArm&apos;s arm.I_yy)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="payload.I_xa" valueReference="483" description="State-dependent inertia coupling a_x and alpha (connect FlexibleArm&apos;s arm.I_xa)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="payload.I_ya" valueReference="484" description="State-dependent inertia coupling a_y and alpha (connect FlexibleArm&apos;s arm.I_ya)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="payload.I_aa" valueReference="485" description="State-dependent rotary inertia of the arm (connect FlexibleArm&apos;s arm.I_aa)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="rot.phi" valueReference="500" description="Frame angle" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="rot.omega" valueReference="501" description="Frame rotation rate (connect to FlexibleArm&apos;s base.omega)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="rot.alpha" valueReference="502" description="Frame angular acceleration (connect to FlexibleArm&apos;s base.alpha; depends directly on the arm&apos;s reaction inputs)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="rot.motor.speed" valueReference="503" description="Motor 1&apos;s rotor speed n_g rot.omega" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="rot.motor.theta" valueReference="504" description="Motor 1&apos;s rotor angle n_g rot.phi" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="rot.motor.i_a" valueReference="505" description="Motor 1&apos;s phase a current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="rot.motor.i_b" valueReference="506" description="Motor 1&apos;s phase b current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="rot.motor.i_c" valueReference="507" description="Motor 1&apos;s phase c current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="rot.motor.torque" valueReference="508" description="Motor 1&apos;s electromagnetic torque (the frame gets n_g times it)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="rot.motor.i_d" valueReference="509" description="Motor 1&apos;s direct-axis current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="rot.motor.i_q" valueReference="510" description="Motor 1&apos;s quadrature-axis current" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="rot.motor.u_d" valueReference="511" description="Motor 1&apos;s direct-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="rot.motor.u_q" valueReference="512" description="Motor 1&apos;s quadrature-axis phase voltage" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="rot.servo.x_cmd" valueReference="513" description="Frame angle command after shaping (rot.supply.mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="rot.servo.error" valueReference="514" description="Frame following error rot.servo.x_cmd - rot.phi (rot.supply.mode servo, position control; else 0)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="slider.a_x" valueReference="515" description="Slider acceleration along the screw in the turning frame, slider.a - omega^2 r (connect to FlexibleArm&apos;s base.a)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="slider.a_y" valueReference="516" description="Slider acceleration across the screw, along the arm, r alpha + 2 slider.v omega (connect to FlexibleArm&apos;s base.a_y)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="rot.servo.z_d" valueReference="530" description="Integral term of motor 1&apos;s d-current PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="rot.servo.z_q" valueReference="531" description="Integral term of motor 1&apos;s q-current PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="rot.servo.z_w" valueReference="532" description="Integral term of motor 1&apos;s speed PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="slider.F_s" valueReference="600" description="Static (breakaway) friction of the guide and the nut: at rest the slider stays held while the rest of the machine pushes with at most F_s (0: no friction)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="slider.F_c" valueReference="601" description="Coulomb (sliding) friction of the guide and the nut, at most slider.F_s; sliding at v the friction is F_c + (F_s - F_c) exp(-(v / v_s)^2) against the motion" causality="parameter" variability="fixed">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="slider.v_s" valueReference="602" description="Stribeck velocity: the friction falls from F_s toward F_c over about v_s" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="slider.x_min" valueReference="603" description="Lower end of the travel: the stop there pushes the slider forward while slider.x &lt; x_min (with slider.stops on)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="-0.15"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="slider.x_max" valueReference="604" description="Upper end of the travel: the stop there pushes back while slider.x &gt; x_max (with slider.stops on), never pulls" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="slider.k_stop" valueReference="605" description="Contact stiffness of the end stops" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="1000000"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="slider.d_stop" valueReference="606" description="Contact damping of the end stops: a stop pushes with max(0, k_stop d + d_stop d&apos;), d the penetration" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="200"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="slider.stops" valueReference="607" description="End stops at slider.x_min and slider.x_max (false: unlimited travel, the smooth model)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="rot.frame.T_s" valueReference="610" description="Static friction of the frame bearing: at rest the frame stays held while the rest of the machine turns it with at most T_s (0: no friction)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="rot.frame.T_c" valueReference="611" description="Coulomb friction of the frame bearing, at most rot.frame.T_s; turning at omega it is T_c + (T_s - T_c) exp(-(omega / omega_s)^2) against the motion" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="rot.frame.omega_s" valueReference="612" description="Stribeck rate of the frame bearing: the friction falls from T_s toward T_c over about omega_s" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" start="0.01"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="slider.F_fr" valueReference="620" description="Friction force on the slider (guide and nut, beside slider.R_f): the sliding law&apos;s, or while slider.stuck the force that holds it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="slider.F_stop" valueReference="621" description="Force of the end stops on the slider (negative at x_max, positive at x_min, 0 out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="slider.stuck" valueReference="622" description="Whether friction holds the slider (it changes at events only)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="rot.frame.T_fr" valueReference="623" description="Friction torque of the frame bearing (beside rot.frame.R_phi): the sliding law&apos;s, or while rot.frame.stuck the torque that holds it" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="rot.frame.stuck" valueReference="624" description="Whether friction holds the frame (it changes at events only)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="slider.z_friction" valueReference="630" description="Event indicator of the slider&apos;s friction: sliding, its speed over slider.v_s (+1e-12); stuck, 1 - |F_a| / F_s; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="slider.z_stop_max" valueReference="631" description="Event indicator of the stop at slider.x_max: the contact force over the force of 1 mm, negative while free (+1e-12); positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="slider.z_stop_min" valueReference="632" description="Event indicator of the stop at slider.x_min, as slider.z_stop_max; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="rot.frame.z_friction" valueReference="633" description="Event indicator of the frame bearing&apos;s friction, as slider.z_friction; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="0.00005"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="inverter.u_a" valueReference="651" description="Phase a voltage applied to the winding: the servo inverter&apos;s output with the dead time&apos;s averaged error (mode servo), the V/f supply&apos;s (direct, ramp), supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="inverter.u_b" valueReference="652" description="Phase b voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="inverter.u_c" valueReference="653" description="Phase c voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="rot.inverter.u_a" valueReference="654" description="Motor 1&apos;s phase a voltage applied to its winding: its servo inverter&apos;s (rot.supply.mode servo), its V/f supply&apos;s (direct, ramp), rot.supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="rot.inverter.u_b" valueReference="655" description="Motor 1&apos;s phase b voltage applied to its winding (see rot.inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="rot.inverter.u_c" valueReference="656" description="Motor 1&apos;s phase c voltage applied to its winding (see rot.inverter.u_a)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="servo.f_sample" valueReference="657" description="Sample rate of the digital drive: the current, speed and position loops run at the instants k / f_sample (time events in model exchange), the inverter holds each voltage command for a period (zero-order hold); 0: the continuous servo" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="servo.delay" valueReference="658" description="Computation delay of the sampled drive in samples: the voltage computed at sample k is applied from sample k + delay on (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="servo.speed_divider" valueReference="659" description="The sampled drive&apos;s speed loop runs every n-th sample, its q-current reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="servo.position_divider" valueReference="660" description="The sampled drive&apos;s position loop runs every n-th sample, its speed reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="encoder.bits" valueReference="661" description="Encoder resolution in bits per revolution: the sampled drive reads the rotor angle rounded down to 2 pi / 2^bits and the speed as the change of that angle over the speed loop&apos;s period; 0: ideal angle and speed (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed">
      <Integer min="0" max="32" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="rot.servo.f_sample" valueReference="662" description="Sample rate of motor 1&apos;s digital drive (see servo.f_sample); 0: the continuous servo" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="rot.servo.delay" valueReference="663" description="Computation delay of motor 1&apos;s sampled drive in samples (see servo.delay)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="rot.servo.speed_divider" valueReference="664" description="Motor 1&apos;s sampled speed loop runs every n-th sample (see servo.speed_divider)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="rot.servo.position_divider" valueReference="665" description="Motor 1&apos;s sampled position loop runs every n-th sample (see servo.position_divider)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="rot.encoder.bits" valueReference="666" description="Motor 1&apos;s encoder resolution in bits per revolution of motor 1 (see encoder.bits); 0: ideal" causality="parameter" variability="fixed">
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
      <Unknown index="72" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="46" dependenciesKind="fixed"/>
      <Unknown index="74" dependencies="46 70" dependenciesKind="fixed dependent"/>
      <Unknown index="149" dependencies="149" dependenciesKind="dependent"/>
      <Unknown index="150" dependencies="150" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="150" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="149" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="154" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="155" dependenciesKind="dependent"/>
      <Unknown index="156" dependencies="154 155" dependenciesKind="dependent dependent"/>
      <Unknown index="157" dependencies="149 154 155" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="158" dependencies="149 154 155" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="159" dependencies="149 154 155" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="160" dependencies="136 137 138 139 140 141 149 150 154 155 166 167 168" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="136 137 138 139 140 141 149 150 154 155 166 167 168" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="139" dependenciesKind="fixed"/>
      <Unknown index="163" dependencies="139 149" dependenciesKind="fixed dependent"/>
      <Unknown index="164" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="70 71" dependenciesKind="dependent dependent"/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="45 70 71 75 142 143 144 145 146 147 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="42 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="43 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="136 139 140 141 149 150 154 155 166 167 168" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="137 139 140 141 149 150 154 155 166 167 168" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="138 139 140 141 149 150 154 155 166 167 168" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="79" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="42 43 44 46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="60 71" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="49 60 62 63 70 75" dependenciesKind="fixed dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="46 47 48 60 62 63 70 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="46 47 60 70 75" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="136 137 138 139 140 141 149 150 154 155 166 167 168" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="136 137 138 139 140 141 149 150 154 155 166 167 168" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="150" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="45 70 71 75 142 143 144 145 146 147 148 149 150 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="139 140 141 149 150 154 155 166 167 168" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="139 140 141 149 150 154 155 166 167 168" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="139 140 149 150" dependenciesKind="dependent dependent dependent dependent"/>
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
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
