<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RPRobot" instantiationToken="{b48d5b43-6eac-a53c-fa41-29431abe6e48}" description="The whole RP robot: motor 1 turning the frame, motor 2 driving the screw, the slider and the flexible arm, coupled both ways" author="rp-fmu developers" version="0.1.0" generationTool="rp-fmu 0.1.0 (fmu-build)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="RPRobot" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="RPRobot" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="true" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true"/>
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
  <TypeDefinitions>
    <EnumerationType name="SupplyMode">
      <Item name="direct" value="1" description="three-phase sine at supply.f switched on at t = 0"/>
      <Item name="ramp" value="2" description="V/f soft start: frequency and amplitude ramp up over supply.t_ramp"/>
      <Item name="ideal" value="3" description="motor bypassed: the base moves at f lead / p from t = 0"/>
      <Item name="external" value="4" description="phase voltages from the inputs supply.u_a, u_b, u_c"/>
      <Item name="servo" value="5" description="servo drive: field-oriented current control under speed and position loops"/>
    </EnumerationType>
    <EnumerationType name="ServoControl">
      <Item name="position" value="1" description="position loop over speed and current loops; command servo.profile"/>
      <Item name="speed" value="2" description="speed loop over the current loops; command servo.speed_ref"/>
      <Item name="current" value="3" description="current loops only; command servo.i_q_ref"/>
    </EnumerationType>
    <EnumerationType name="MoveProfile">
      <Item name="external" value="1" description="the input servo.x_ref"/>
      <Item name="trapezoid" value="2" description="trapezoidal speed: limited speed and acceleration"/>
      <Item name="scurve" value="3" description="jerk-limited S-curve: limited speed, acceleration and jerk"/>
    </EnumerationType>
    <EnumerationType name="Shaper">
      <Item name="none" value="1" description="the move unshaped"/>
      <Item name="ZV" value="2" description="zero vibration: two impulses half a damped period apart"/>
      <Item name="ZVD" value="3" description="zero vibration and derivative: three impulses over one damped period"/>
    </EnumerationType>
    <EnumerationType name="ShaperTuning">
      <Item name="clamped" value="1" description="the arm&apos;s first clamped-free mode, damping arm.zeta"/>
      <Item name="closed_loop" value="2" description="the arm-dominated mode of the servo and system linearized at standstill"/>
    </EnumerationType>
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
    <Enumeration name="supply.mode" valueReference="1" description="Supply mode: direct = 1, ramp = 2, ideal = 3, external = 4, servo = 5" causality="parameter" variability="fixed" declaredType="SupplyMode" min="1" max="5" start="1"/>
    <Float64 name="supply.f" valueReference="2" description="Supply frequency; synchronous speed is 60 f / p r/min (tunable: the phase stays continuous)" causality="parameter" variability="tunable" unit="Hz" min="0" start="30"/>
    <Float64 name="supply.t_ramp" valueReference="3" description="Ramp time of the V/f soft start (mode ramp)" causality="parameter" variability="fixed" unit="s" min="0" start="0.05"/>
    <Float64 name="supply.k_U" valueReference="4" description="Amplitude rule: phase voltage amplitude U = k_U psi_f 2 pi f (1.2: 20 % above the back EMF)" causality="parameter" variability="tunable" unit="1" min="0" start="1.2"/>
    <Int32 name="motor.p" valueReference="10" description="Pole pairs" causality="parameter" variability="fixed" min="1" max="64" start="4"/>
    <Float64 name="motor.R" valueReference="11" description="Stator phase resistance (estimate)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="1.2"/>
    <Float64 name="motor.L" valueReference="12" description="Self inductance of a phase (estimate; L - M is the synchronous inductance)" causality="parameter" variability="fixed" unit="H" min="0" start="0.0035"/>
    <Float64 name="motor.M" valueReference="13" description="Mutual inductance between phases, negative (estimate)" causality="parameter" variability="fixed" unit="H" start="-0.0015"/>
    <Float64 name="motor.psi_f" valueReference="14" description="Permanent-magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)" causality="parameter" variability="fixed" unit="Wb" min="0" start="0.0589"/>
    <Float64 name="motor.J" valueReference="15" description="Rotor inertia (paper, table 2-2)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.000067"/>
    <Float64 name="motor.R_b" valueReference="16" description="Rotor viscous loss (estimate)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.0001"/>
    <Float64 name="motor.theta0" valueReference="17" description="Initial rotor angle; the slider starts at theta0 lead / (2 pi) with the screw relaxed" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="screw.lead" valueReference="20" description="Ball screw lead, travel per revolution (paper, table 2-3)" causality="parameter" variability="fixed" unit="m" min="0" start="0.01"/>
    <Float64 name="screw.J" valueReference="21" description="Screw inertia (15 mm x 0.4 m steel)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.0000156"/>
    <Float64 name="screw.K" valueReference="22" description="Equivalent torsional stiffness between rotor angle and nut (estimate)" causality="parameter" variability="fixed" unit="N.m/rad" min="0" start="80"/>
    <Float64 name="slider.m" valueReference="30" description="Nut and slider mass (estimate)" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="slider.R_f" valueReference="31" description="Slider viscous friction (estimate)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="20"/>
    <Float64 name="arm.length" valueReference="40" description="Arm length (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.35"/>
    <Float64 name="arm.width" valueReference="41" description="Arm width (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.05"/>
    <Float64 name="arm.thickness" valueReference="42" description="Arm thickness in the bending direction (paper, table 2-1)" causality="parameter" variability="fixed" unit="m" min="0" start="0.004"/>
    <Float64 name="arm.rho" valueReference="43" description="Arm density, epoxy board (paper, table 2-1)" causality="parameter" variability="fixed" unit="kg/m3" min="0" start="2030"/>
    <Float64 name="arm.E" valueReference="44" description="Arm Young&apos;s modulus (paper, table 2-1)" causality="parameter" variability="fixed" unit="Pa" min="0" start="25240000000"/>
    <Float64 name="arm.zeta" valueReference="45" description="Modal damping ratio of every mode (estimate)" causality="parameter" variability="fixed" unit="1" min="0" max="1" start="0.01"/>
    <Int32 name="arm.n_modes" valueReference="46" description="Number of retained bending modes" causality="parameter" variability="fixed" min="1" max="6" start="3"/>
    <Enumeration name="solver.method" valueReference="50" description="Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates" causality="parameter" variability="fixed" declaredType="SolverMethod" min="1" max="3" start="2"/>
    <Float64 name="arm.m" valueReference="60" description="Arm mass rho A L" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="arm.m_residual" valueReference="61" description="Arm mass the retained modes leave out, m - sum Gamma_i^2: it moves rigidly with the base" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="arm.f" valueReference="62" description="Natural frequencies of the bending modes (0 beyond arm.n_modes)" causality="calculatedParameter" variability="fixed" unit="Hz">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="inverter.U_dc" valueReference="70" description="Inverter DC-bus voltage (200 V class drive); the phase-voltage amplitude reaches U_dc / sqrt(3) (mode servo)" causality="parameter" variability="fixed" unit="V" min="0" start="300"/>
    <Float64 name="servo.i_max" valueReference="71" description="Current limit, peak phase current (estimate: 3 x rated)" causality="parameter" variability="fixed" unit="A" min="0" start="10"/>
    <Float64 name="servo.f_current" valueReference="72" description="Current-loop bandwidth: K_p = L_s w, K_i = R w (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="1000"/>
    <Float64 name="servo.f_speed" valueReference="73" description="Speed-loop bandwidth: K_p = J w / K_t, K_i = K_p w / 10, J including the screw-reflected mass (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="100"/>
    <Float64 name="servo.f_position" valueReference="74" description="Position-loop bandwidth: K_p = w on the motor angle, semi-closed loop (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="10"/>
    <Float64 name="servo.k_ff" valueReference="75" description="Speed feed-forward gain: share of the command&apos;s speed added to the speed reference" causality="parameter" variability="fixed" unit="1" min="0" max="1" start="1"/>
    <Enumeration name="servo.control" valueReference="76" description="Outermost closed loop: position = 1, speed = 2, current = 3" causality="parameter" variability="fixed" declaredType="ServoControl" min="1" max="3" start="1"/>
    <Enumeration name="servo.profile" valueReference="77" description="Position command: external = 1 (servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)" causality="parameter" variability="fixed" declaredType="MoveProfile" min="1" max="3" start="2"/>
    <Float64 name="servo.distance" valueReference="78" description="Move distance from the initial position (built-in profiles)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.1"/>
    <Float64 name="servo.v_max" valueReference="79" description="Speed limit of the move" causality="parameter" variability="fixed" unit="m/s" min="0" start="0.2"/>
    <Float64 name="servo.a_max" valueReference="80" description="Acceleration limit of the move" causality="parameter" variability="fixed" unit="m/s2" min="0" start="2"/>
    <Float64 name="servo.j_max" valueReference="81" description="Jerk limit of the S-curve move" causality="parameter" variability="fixed" unit="m/s3" min="0" start="40"/>
    <Float64 name="servo.t_start" valueReference="82" description="Start time of the move" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Enumeration name="servo.shaper" valueReference="83" description="Input shaper on the built-in move: none = 1, ZV = 2, ZVD = 3" causality="parameter" variability="fixed" declaredType="Shaper" min="1" max="3" start="1"/>
    <Float64 name="servo.shaper_f" valueReference="84" description="Shaper frequency with damping arm.zeta; 0 tunes the shaper to the mode servo.shaper_tuning names (RPDrive: arm.f[1] of the default arm)" causality="parameter" variability="fixed" unit="Hz" min="0" start="0"/>
    <Enumeration name="servo.shaper_tuning" valueReference="85" description="Mode the shaper is tuned to when servo.shaper_f = 0: clamped = 1 (arm.f[1], arm.zeta), closed_loop = 2 (the arm-dominated mode of the closed loop linearized at standstill, as fmu-build modes reports it)" causality="parameter" variability="fixed" declaredType="ShaperTuning" min="1" max="2" start="1"/>
    <Float64 name="servo.Kp_i" valueReference="90" description="Current-loop proportional gain L_s 2 pi f_current" causality="calculatedParameter" variability="fixed" unit="Ohm"/>
    <Float64 name="servo.Ki_i" valueReference="91" description="Current-loop integral gain R 2 pi f_current" causality="calculatedParameter" variability="fixed" unit="Ohm/s"/>
    <Float64 name="servo.Kp_w" valueReference="92" description="Speed-loop proportional gain J 2 pi f_speed / K_t" causality="calculatedParameter" variability="fixed" unit="A.s/rad"/>
    <Float64 name="servo.Ki_w" valueReference="93" description="Speed-loop integral gain Kp_w 2 pi f_speed / 10" causality="calculatedParameter" variability="fixed" unit="A/rad"/>
    <Float64 name="servo.Kp_x" valueReference="94" description="Position-loop gain 2 pi f_position (rotor angle error to speed reference)" causality="calculatedParameter" variability="fixed" unit="1/s"/>
    <Float64 name="servo.f_shaper" valueReference="95" description="Natural frequency the shaper is tuned to" causality="calculatedParameter" variability="fixed" unit="Hz"/>
    <Float64 name="servo.zeta_shaper" valueReference="96" description="Damping ratio the shaper is tuned to" causality="calculatedParameter" variability="fixed" unit="1"/>
    <Float64 name="supply.u_a" valueReference="100" description="Phase a voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="supply.u_b" valueReference="101" description="Phase b voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="supply.u_c" valueReference="102" description="Phase c voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="slider.F_ext" valueReference="104" description="External force on the slider in the direction of travel" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="servo.x_ref" valueReference="106" description="Servo position command (mode servo, profile external)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="servo.speed_ref" valueReference="107" description="Servo rotor speed command (mode servo, control speed)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="servo.i_q_ref" valueReference="108" description="Servo q-current command (mode servo, control current)" causality="input" variability="continuous" unit="A" start="0"/>
    <Float64 name="motor.T_load" valueReference="119" description="Load torque on the rotor, opposing positive rotation" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="motor.psi_5" valueReference="120" description="5th harmonic of the magnet flux relative to psi_f: psi_k = psi_f (cos x_k + psi_5 cos 5 x_k + psi_7 cos 7 x_k), EMF and torque from the same co-energy; 0: sine flux (estimate: a few percent)" causality="parameter" variability="fixed" unit="1" min="-0.3" max="0.3" start="0"/>
    <Float64 name="motor.psi_7" valueReference="121" description="7th harmonic of the magnet flux relative to psi_f (see motor.psi_5); with sinusoidal q currents the torque ripples at 6 f_e by 1.5 p psi_f I |5 psi_5 - 7 psi_7|" causality="parameter" variability="fixed" unit="1" min="-0.3" max="0.3" start="0"/>
    <Float64 name="motor.T_cog" valueReference="122" description="Cogging torque amplitude: T_cog sin(n_cog theta) from the reluctance energy (T_cog / n_cog) cos(n_cog theta); 0: none (estimate: about 1 % of the rated 1.3 N.m)" causality="parameter" variability="fixed" unit="N.m" min="0" max="1.3" start="0"/>
    <Int32 name="motor.n_cog" valueReference="123" description="Cogging periods per mechanical revolution, lcm(slots, 2 p): 24 for 12 slots and 8 poles (estimate: the paper&apos;s slot count is not published)" causality="parameter" variability="fixed" min="1" max="1000" start="24"/>
    <Float64 name="inverter.t_dead" valueReference="124" description="Inverter dead time, averaged over a PWM period: each leg short by U_dc t_dead f_sw sign(i_k) (mode servo, the only supply made by the inverter); 0: ideal inverter (estimate: 2 us)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="inverter.f_sw" valueReference="125" description="Inverter switching (PWM) frequency, for the dead time&apos;s averaged error (estimate: 10 kHz)" causality="parameter" variability="fixed" unit="Hz" min="0" start="10000"/>
    <Float64 name="inverter.i_band" valueReference="126" description="Current band of the dead time&apos;s sign: the error goes smoothly from -1 to +1 times its full value over |i| &lt; i_band, where the switch node does not finish commutating within the dead time (estimate: 2 C_oss U_dc / t_dead = 0.05 A)" causality="parameter" variability="fixed" unit="A" min="0" start="0.05"/>
    <Float64 name="servo.i_offset_a" valueReference="127" description="Offset of the phase-a current sensor: the servo measures i_a + i_offset_a (a torque ripple at f_e); 0: exact" causality="parameter" variability="fixed" unit="A" start="0"/>
    <Float64 name="servo.i_offset_b" valueReference="128" description="Offset of the phase-b current sensor; phase c is computed from a and b" causality="parameter" variability="fixed" unit="A" start="0"/>
    <Float64 name="servo.i_gain_b" valueReference="129" description="Gain error of the phase-b current sensor against phase a: it measures (1 + i_gain_b) i_b (a torque ripple at 2 f_e); 0: exact" causality="parameter" variability="fixed" unit="1" min="-0.5" max="0.5" start="0"/>
    <Float64 name="motor.speed" valueReference="200" description="Rotor speed" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="motor.theta" valueReference="201" description="Rotor angle" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="motor.i_a" valueReference="202" description="Phase a current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="motor.i_b" valueReference="203" description="Phase b current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="motor.i_c" valueReference="204" description="Phase c current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="motor.torque" valueReference="205" description="Magnetic torque on the rotor: electromagnetic, plus cogging when motor.T_cog &gt; 0" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="motor.i_d" valueReference="206" description="Direct-axis current (amplitude-invariant Park transform)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="motor.i_q" valueReference="207" description="Quadrature-axis current; torque = 1.5 p psi_f i_q" causality="output" variability="continuous" unit="A"/>
    <Float64 name="motor.u_d" valueReference="208" description="Direct-axis phase voltage" causality="output" variability="continuous" unit="V"/>
    <Float64 name="motor.u_q" valueReference="209" description="Quadrature-axis phase voltage" causality="output" variability="continuous" unit="V"/>
    <Float64 name="slider.x" valueReference="210" description="Slider position" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="slider.v" valueReference="211" description="Slider speed" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s" reinit="true"/>
    <Float64 name="slider.a" valueReference="212" description="Slider acceleration (depends directly on the slider force input)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="servo.x_cmd" valueReference="213" description="Servo position command after shaping (mode servo, position control; else 0)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="servo.error" valueReference="214" description="Servo following error servo.x_cmd - slider.x (mode servo, position control; else 0)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="arm.w_tip" valueReference="220" description="Tip deflection relative to the base" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="arm.w_mode" valueReference="221" description="Tip deflection contributed by each mode (0 beyond arm.n_modes)" causality="output" variability="continuous" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="arm.F_base" valueReference="230" description="Force of the arm&apos;s modes on the base (connect to RPDrive&apos;s slider.F_arm); depends on the arm&apos;s state only (and on base.omega)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="screw.twist" valueReference="240" description="Screw twist theta - 2 pi x / lead (continuous state)" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="servo.z_d" valueReference="241" description="Integral term of the d-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous" unit="V"/>
    <Float64 name="servo.z_q" valueReference="242" description="Integral term of the q-current PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous" unit="V"/>
    <Float64 name="servo.z_w" valueReference="243" description="Integral term of the speed PI (continuous state; 0 outside mode servo)" causality="local" variability="continuous" unit="A"/>
    <Float64 name="arm.q" valueReference="250" description="Modal coordinates [sqrt(kg) m] (continuous states)" causality="local" variability="continuous" unit="sqrt(kg).m">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="arm.qd" valueReference="260" description="Modal velocities [sqrt(kg) m/s] (continuous states)" causality="local" variability="continuous" unit="sqrt(kg).m/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(motor.i_a)" valueReference="300" description="Time derivative of motor.i_a" causality="local" variability="continuous" unit="A/s" derivative="202"/>
    <Float64 name="der(motor.i_b)" valueReference="301" description="Time derivative of motor.i_b" causality="local" variability="continuous" unit="A/s" derivative="203"/>
    <Float64 name="der(screw.twist)" valueReference="302" description="Time derivative of screw.twist" causality="local" variability="continuous" unit="rad/s" derivative="240"/>
    <Float64 name="der(motor.speed)" valueReference="303" description="Time derivative of motor.speed" causality="local" variability="continuous" unit="rad/s2" derivative="200"/>
    <Float64 name="der(slider.x)" valueReference="304" description="Time derivative of slider.x" causality="local" variability="continuous" unit="m/s" derivative="210"/>
    <Float64 name="der(slider.v)" valueReference="305" description="Time derivative of slider.v" causality="local" variability="continuous" unit="m/s2" derivative="211"/>
    <Float64 name="der(servo.z_d)" valueReference="306" description="Time derivative of servo.z_d" causality="local" variability="continuous" unit="V/s" derivative="241"/>
    <Float64 name="der(servo.z_q)" valueReference="307" description="Time derivative of servo.z_q" causality="local" variability="continuous" unit="V/s" derivative="242"/>
    <Float64 name="der(servo.z_w)" valueReference="308" description="Time derivative of servo.z_w" causality="local" variability="continuous" unit="A/s" derivative="243"/>
    <Float64 name="der(arm.q)" valueReference="309" description="Time derivatives of arm.q" causality="local" variability="continuous" unit="sqrt(kg).m/s" derivative="250">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(arm.qd)" valueReference="315" description="Time derivatives of arm.qd" causality="local" variability="continuous" unit="sqrt(kg).m/s2" derivative="260">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(rot.motor.i_a)" valueReference="321" description="Time derivative of rot.motor.i_a" causality="local" variability="continuous" unit="A/s" derivative="505"/>
    <Float64 name="der(rot.motor.i_b)" valueReference="322" description="Time derivative of rot.motor.i_b" causality="local" variability="continuous" unit="A/s" derivative="506"/>
    <Float64 name="der(rot.phi)" valueReference="323" description="Time derivative of rot.phi" causality="local" variability="continuous" unit="rad/s" derivative="500"/>
    <Float64 name="der(rot.omega)" valueReference="324" description="Time derivative of rot.omega" causality="local" variability="continuous" unit="rad/s2" derivative="501"/>
    <Float64 name="der(rot.servo.z_d)" valueReference="325" description="Time derivative of rot.servo.z_d" causality="local" variability="continuous" unit="V/s" derivative="530"/>
    <Float64 name="der(rot.servo.z_q)" valueReference="326" description="Time derivative of rot.servo.z_q" causality="local" variability="continuous" unit="V/s" derivative="531"/>
    <Float64 name="der(rot.servo.z_w)" valueReference="327" description="Time derivative of rot.servo.z_w" causality="local" variability="continuous" unit="A/s" derivative="532"/>
    <Enumeration name="rot.supply.mode" valueReference="400" description="Motor 1&apos;s supply: direct = 1, ramp = 2, ideal = 3 (the frame turns at 2 pi f / (p n_g) from t = 0), external = 4 (the default: inputs rot.supply.u_a, u_b, u_c, 0 a shorted winding), servo = 5" causality="parameter" variability="fixed" declaredType="SupplyMode" min="1" max="5" start="4"/>
    <Float64 name="rot.supply.f" valueReference="401" description="Motor 1&apos;s supply frequency; the frame&apos;s synchronous speed is 60 f / (p n_g) r/min (tunable: the phase stays continuous)" causality="parameter" variability="tunable" unit="Hz" min="0" start="30"/>
    <Float64 name="rot.supply.t_ramp" valueReference="402" description="Ramp time of motor 1&apos;s V/f soft start (mode ramp)" causality="parameter" variability="fixed" unit="s" min="0" start="0.05"/>
    <Float64 name="rot.supply.k_U" valueReference="403" description="Motor 1&apos;s amplitude rule: U = k_U psi_f 2 pi f" causality="parameter" variability="tunable" unit="1" min="0" start="1.2"/>
    <Int32 name="rot.motor.p" valueReference="410" description="Motor 1&apos;s pole pairs (the same motor as motor 2, paper)" causality="parameter" variability="fixed" min="1" max="64" start="4"/>
    <Float64 name="rot.motor.R" valueReference="411" description="Motor 1&apos;s stator phase resistance (estimate)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="1.2"/>
    <Float64 name="rot.motor.L" valueReference="412" description="Motor 1&apos;s self inductance of a phase (estimate)" causality="parameter" variability="fixed" unit="H" min="0" start="0.0035"/>
    <Float64 name="rot.motor.M" valueReference="413" description="Motor 1&apos;s mutual inductance between phases, negative (estimate)" causality="parameter" variability="fixed" unit="H" start="-0.0015"/>
    <Float64 name="rot.motor.psi_f" valueReference="414" description="Motor 1&apos;s magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)" causality="parameter" variability="fixed" unit="Wb" min="0" start="0.0589"/>
    <Float64 name="rot.motor.J" valueReference="415" description="Motor 1&apos;s rotor inertia (paper, table 2-2); the frame sees n_g^2 J" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.000067"/>
    <Float64 name="rot.motor.R_b" valueReference="416" description="Motor 1&apos;s rotor viscous loss (estimate)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.0001"/>
    <Float64 name="rot.motor.theta0" valueReference="417" description="Motor 1&apos;s initial rotor angle; the frame starts at theta0 / n_g" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="rot.gear.ratio" valueReference="420" description="Reducer ratio n_g, motor 1 turns per frame turn, rigid (estimate)" causality="parameter" variability="fixed" unit="1" min="0" start="50"/>
    <Float64 name="rot.frame.J" valueReference="421" description="Inertia of the frame, the screw assembly and motor 2 about the vertical axis, without slider and arm (estimate)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.05"/>
    <Float64 name="rot.frame.R_phi" valueReference="422" description="Frame bearing viscous loss (estimate)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.01"/>
    <Float64 name="slider.r0" valueReference="423" description="Radius of the slider from the frame&apos;s axis at slider.x = 0; the arm&apos;s root is at r = r0 + slider.x (estimate)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.2"/>
    <Float64 name="rot.inverter.U_dc" valueReference="430" description="Motor 1&apos;s inverter DC-bus voltage (mode servo)" causality="parameter" variability="fixed" unit="V" min="0" start="300"/>
    <Float64 name="rot.servo.i_max" valueReference="431" description="Motor 1&apos;s current limit, peak phase current (estimate: 3 x rated)" causality="parameter" variability="fixed" unit="A" min="0" start="10"/>
    <Float64 name="rot.servo.f_current" valueReference="432" description="Motor 1&apos;s current-loop bandwidth (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="1000"/>
    <Float64 name="rot.servo.f_speed" valueReference="433" description="Motor 1&apos;s speed-loop bandwidth: K_p = J w / K_t with J the rotor and, through the reducer, the frame, the slider and the arm&apos;s rigid share at the start radius (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="100"/>
    <Float64 name="rot.servo.f_position" valueReference="434" description="Motor 1&apos;s position-loop bandwidth: K_p = w on the motor angle n_g phi (estimate)" causality="parameter" variability="fixed" unit="Hz" min="0" start="10"/>
    <Float64 name="rot.servo.k_ff" valueReference="435" description="Motor 1&apos;s speed feed-forward gain" causality="parameter" variability="fixed" unit="1" min="0" max="1" start="1"/>
    <Enumeration name="rot.servo.control" valueReference="436" description="Motor 1&apos;s outermost closed loop: position = 1, speed = 2, current = 3" causality="parameter" variability="fixed" declaredType="ServoControl" min="1" max="3" start="1"/>
    <Enumeration name="rot.servo.profile" valueReference="437" description="Frame angle command: external = 1 (rot.servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)" causality="parameter" variability="fixed" declaredType="MoveProfile" min="1" max="3" start="2"/>
    <Float64 name="rot.servo.distance" valueReference="438" description="Frame move from the initial angle (built-in profiles; estimate: a quarter turn)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    <Float64 name="rot.servo.v_max" valueReference="439" description="Frame speed limit of the move (estimate)" causality="parameter" variability="fixed" unit="rad/s" min="0" start="3"/>
    <Float64 name="rot.servo.a_max" valueReference="440" description="Frame acceleration limit of the move (estimate)" causality="parameter" variability="fixed" unit="rad/s2" min="0" start="15"/>
    <Float64 name="rot.servo.j_max" valueReference="441" description="Frame jerk limit of the S-curve move (estimate)" causality="parameter" variability="fixed" unit="rad/s3" min="0" start="300"/>
    <Float64 name="rot.servo.t_start" valueReference="442" description="Start time of the frame&apos;s move" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Enumeration name="rot.servo.shaper" valueReference="443" description="Input shaper on the frame&apos;s move: none = 1, ZV = 2, ZVD = 3" causality="parameter" variability="fixed" declaredType="Shaper" min="1" max="3" start="1"/>
    <Float64 name="rot.servo.shaper_f" valueReference="444" description="Frame shaper frequency with damping arm.zeta; 0 tunes it to the mode rot.servo.shaper_tuning names (RPAxes: arm.f[1] of the default arm)" causality="parameter" variability="fixed" unit="Hz" min="0" start="0"/>
    <Enumeration name="rot.servo.shaper_tuning" valueReference="445" description="Mode the frame&apos;s shaper is tuned to when rot.servo.shaper_f = 0: clamped = 1 (arm.f[1], arm.zeta), closed_loop = 2 (the arm-dominated mode of the robot with both servos linearized at standstill)" causality="parameter" variability="fixed" declaredType="ShaperTuning" min="1" max="2" start="1"/>
    <Float64 name="rot.servo.Kp_i" valueReference="450" description="Motor 1&apos;s current-loop proportional gain" causality="calculatedParameter" variability="fixed" unit="Ohm"/>
    <Float64 name="rot.servo.Ki_i" valueReference="451" description="Motor 1&apos;s current-loop integral gain" causality="calculatedParameter" variability="fixed" unit="Ohm/s"/>
    <Float64 name="rot.servo.Kp_w" valueReference="452" description="Motor 1&apos;s speed-loop proportional gain" causality="calculatedParameter" variability="fixed" unit="A.s/rad"/>
    <Float64 name="rot.servo.Ki_w" valueReference="453" description="Motor 1&apos;s speed-loop integral gain" causality="calculatedParameter" variability="fixed" unit="A/rad"/>
    <Float64 name="rot.servo.Kp_x" valueReference="454" description="Motor 1&apos;s position-loop gain (rotor angle error to speed reference)" causality="calculatedParameter" variability="fixed" unit="1/s"/>
    <Float64 name="rot.servo.f_shaper" valueReference="455" description="Natural frequency the frame&apos;s shaper is tuned to" causality="calculatedParameter" variability="fixed" unit="Hz"/>
    <Float64 name="rot.servo.zeta_shaper" valueReference="456" description="Damping ratio the frame&apos;s shaper is tuned to" causality="calculatedParameter" variability="fixed" unit="1"/>
    <Float64 name="arm.s_residual" valueReference="465" description="First moment about the root the retained modes leave out, m L / 2 - Gamma.Lambda: it turns rigidly with the base" causality="calculatedParameter" variability="fixed" unit="kg.m"/>
    <Float64 name="arm.J_residual" valueReference="466" description="Second moment about the root the retained modes leave out, m L^2 / 3 - Lambda.Lambda" causality="calculatedParameter" variability="fixed" unit="kg.m2"/>
    <Float64 name="rot.supply.u_a" valueReference="470" description="Motor 1&apos;s phase a voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="rot.supply.u_b" valueReference="471" description="Motor 1&apos;s phase b voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="rot.supply.u_c" valueReference="472" description="Motor 1&apos;s phase c voltage (mode external)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="rot.servo.x_ref" valueReference="473" description="Frame angle command (mode servo, profile external)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="rot.servo.speed_ref" valueReference="474" description="Motor 1&apos;s rotor speed command (mode servo, control speed)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="rot.servo.i_q_ref" valueReference="475" description="Motor 1&apos;s q-current command (mode servo, control current)" causality="input" variability="continuous" unit="A" start="0"/>
    <Float64 name="rot.phi" valueReference="500" description="Frame angle" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="rot.omega" valueReference="501" description="Frame rotation rate (connect to FlexibleArm&apos;s base.omega)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm" reinit="true"/>
    <Float64 name="rot.alpha" valueReference="502" description="Frame angular acceleration (connect to FlexibleArm&apos;s base.alpha; depends directly on the arm&apos;s reaction inputs)" causality="output" variability="continuous" unit="rad/s2"/>
    <Float64 name="rot.motor.speed" valueReference="503" description="Motor 1&apos;s rotor speed n_g rot.omega" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="rot.motor.theta" valueReference="504" description="Motor 1&apos;s rotor angle n_g rot.phi" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="rot.motor.i_a" valueReference="505" description="Motor 1&apos;s phase a current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="rot.motor.i_b" valueReference="506" description="Motor 1&apos;s phase b current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="rot.motor.i_c" valueReference="507" description="Motor 1&apos;s phase c current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="rot.motor.torque" valueReference="508" description="Motor 1&apos;s electromagnetic torque (the frame gets n_g times it)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="rot.motor.i_d" valueReference="509" description="Motor 1&apos;s direct-axis current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="rot.motor.i_q" valueReference="510" description="Motor 1&apos;s quadrature-axis current" causality="output" variability="continuous" unit="A"/>
    <Float64 name="rot.motor.u_d" valueReference="511" description="Motor 1&apos;s direct-axis phase voltage" causality="output" variability="continuous" unit="V"/>
    <Float64 name="rot.motor.u_q" valueReference="512" description="Motor 1&apos;s quadrature-axis phase voltage" causality="output" variability="continuous" unit="V"/>
    <Float64 name="rot.servo.x_cmd" valueReference="513" description="Frame angle command after shaping (rot.supply.mode servo, position control; else 0)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="rot.servo.error" valueReference="514" description="Frame following error rot.servo.x_cmd - rot.phi (rot.supply.mode servo, position control; else 0)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="slider.a_x" valueReference="515" description="Slider acceleration along the screw in the turning frame, slider.a - omega^2 r (connect to FlexibleArm&apos;s base.a)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="slider.a_y" valueReference="516" description="Slider acceleration across the screw, along the arm, r alpha + 2 slider.v omega (connect to FlexibleArm&apos;s base.a_y)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="arm.F_axial" valueReference="517" description="Force of the arm on its root along the arm beyond its rigid share (connect to RPAxes&apos;s slider.F_arm_y); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous" unit="N"/>
    <Float64 name="arm.M_base" valueReference="518" description="Moment of the arm on its root about the vertical beyond its rigid share (connect to RPAxes&apos;s rot.M_arm; the frame gets M_base + r F_axial); depends on the arm&apos;s state and base.omega" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="arm.I_xy" valueReference="519" description="State-dependent inertia Gamma.H q coupling a_x and a_y (connect to RPAxes&apos;s payload.I_xy)" causality="output" variability="continuous" unit="kg"/>
    <Float64 name="arm.I_yy" valueReference="520" description="State-dependent inertia -|H q|^2 along the arm (connect to RPAxes&apos;s payload.I_yy)" causality="output" variability="continuous" unit="kg"/>
    <Float64 name="arm.I_xa" valueReference="521" description="State-dependent inertia q.H q / 2 coupling a_x and alpha (connect to RPAxes&apos;s payload.I_xa)" causality="output" variability="continuous" unit="kg.m"/>
    <Float64 name="arm.I_ya" valueReference="522" description="State-dependent inertia Gamma.q - Lambda.H q coupling a_y and alpha (connect to RPAxes&apos;s payload.I_ya)" causality="output" variability="continuous" unit="kg.m"/>
    <Float64 name="arm.I_aa" valueReference="523" description="State-dependent rotary inertia q.(I - G) q (connect to RPAxes&apos;s payload.I_aa)" causality="output" variability="continuous" unit="kg.m2"/>
    <Float64 name="tip.x" valueReference="524" description="End effector (arm tip) position in the ground frame, x" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="tip.y" valueReference="525" description="End effector (arm tip) position in the ground frame, y" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rot.servo.z_d" valueReference="530" description="Integral term of motor 1&apos;s d-current PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous" unit="V"/>
    <Float64 name="rot.servo.z_q" valueReference="531" description="Integral term of motor 1&apos;s q-current PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous" unit="V"/>
    <Float64 name="rot.servo.z_w" valueReference="532" description="Integral term of motor 1&apos;s speed PI (continuous state; 0 outside rot.supply.mode servo)" causality="local" variability="continuous" unit="A"/>
    <Float64 name="slider.F_s" valueReference="600" description="Static (breakaway) friction of the guide and the nut: at rest the slider stays held while the rest of the machine pushes with at most F_s (0: no friction)" causality="parameter" variability="fixed" unit="N" min="0" max="100000" start="0"/>
    <Float64 name="slider.F_c" valueReference="601" description="Coulomb (sliding) friction of the guide and the nut, at most slider.F_s; sliding at v the friction is F_c + (F_s - F_c) exp(-(v / v_s)^2) against the motion" causality="parameter" variability="fixed" unit="N" min="0" start="0"/>
    <Float64 name="slider.v_s" valueReference="602" description="Stribeck velocity: the friction falls from F_s toward F_c over about v_s" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="0" start="0.005"/>
    <Float64 name="slider.x_min" valueReference="603" description="Lower end of the travel: the stop there pushes the slider forward while slider.x &lt; x_min (with slider.stops on)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="-0.15"/>
    <Float64 name="slider.x_max" valueReference="604" description="Upper end of the travel: the stop there pushes back while slider.x &gt; x_max (with slider.stops on), never pulls" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.15"/>
    <Float64 name="slider.k_stop" valueReference="605" description="Contact stiffness of the end stops" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="1000000"/>
    <Float64 name="slider.d_stop" valueReference="606" description="Contact damping of the end stops: a stop pushes with max(0, k_stop d + d_stop d&apos;), d the penetration" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="1000000" start="200"/>
    <Boolean name="slider.stops" valueReference="607" description="End stops at slider.x_min and slider.x_max (false: unlimited travel, the smooth model)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="rot.frame.T_s" valueReference="610" description="Static friction of the frame bearing: at rest the frame stays held while the rest of the machine turns it with at most T_s (0: no friction)" causality="parameter" variability="fixed" unit="N.m" min="0" max="100000" start="0"/>
    <Float64 name="rot.frame.T_c" valueReference="611" description="Coulomb friction of the frame bearing, at most rot.frame.T_s; turning at omega it is T_c + (T_s - T_c) exp(-(omega / omega_s)^2) against the motion" causality="parameter" variability="fixed" unit="N.m" min="0" start="0"/>
    <Float64 name="rot.frame.omega_s" valueReference="612" description="Stribeck rate of the frame bearing: the friction falls from T_s toward T_c over about omega_s" causality="parameter" variability="fixed" unit="rad/s" min="0" start="0.01"/>
    <Float64 name="slider.F_fr" valueReference="620" description="Friction force on the slider (guide and nut, beside slider.R_f): the sliding law&apos;s, or while slider.stuck the force that holds it" causality="output" variability="continuous" unit="N"/>
    <Float64 name="slider.F_stop" valueReference="621" description="Force of the end stops on the slider (negative at x_max, positive at x_min, 0 out of contact)" causality="output" variability="continuous" unit="N"/>
    <Boolean name="slider.stuck" valueReference="622" description="Whether friction holds the slider (it changes at events only)" causality="output" variability="discrete"/>
    <Float64 name="rot.frame.T_fr" valueReference="623" description="Friction torque of the frame bearing (beside rot.frame.R_phi): the sliding law&apos;s, or while rot.frame.stuck the torque that holds it" causality="output" variability="continuous" unit="N.m"/>
    <Boolean name="rot.frame.stuck" valueReference="624" description="Whether friction holds the frame (it changes at events only)" causality="output" variability="discrete"/>
    <Float64 name="slider.z_friction" valueReference="630" description="Event indicator of the slider&apos;s friction: sliding, its speed over slider.v_s (+1e-12); stuck, 1 - |F_a| / F_s; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous" unit="1"/>
    <Float64 name="slider.z_stop_max" valueReference="631" description="Event indicator of the stop at slider.x_max: the contact force over the force of 1 mm, negative while free (+1e-12); positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous" unit="1"/>
    <Float64 name="slider.z_stop_min" valueReference="632" description="Event indicator of the stop at slider.x_min, as slider.z_stop_max; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous" unit="1"/>
    <Float64 name="rot.frame.z_friction" valueReference="633" description="Event indicator of the frame bearing&apos;s friction, as slider.z_friction; positive while the mode holds, 1 while the switch is off" causality="local" variability="continuous" unit="1"/>
    <Float64 name="solver.h_fixed" valueReference="650" description="Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange" causality="parameter" variability="fixed" unit="s" min="0" start="0.00005"/>
    <Float64 name="inverter.u_a" valueReference="651" description="Phase a voltage applied to the winding: the servo inverter&apos;s output with the dead time&apos;s averaged error (mode servo), the V/f supply&apos;s (direct, ramp), supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous" unit="V"/>
    <Float64 name="inverter.u_b" valueReference="652" description="Phase b voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="inverter.u_c" valueReference="653" description="Phase c voltage applied to the winding (see inverter.u_a)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="rot.inverter.u_a" valueReference="654" description="Motor 1&apos;s phase a voltage applied to its winding: its servo inverter&apos;s (rot.supply.mode servo), its V/f supply&apos;s (direct, ramp), rot.supply.u_a (external); 0 in mode ideal" causality="output" variability="continuous" unit="V"/>
    <Float64 name="rot.inverter.u_b" valueReference="655" description="Motor 1&apos;s phase b voltage applied to its winding (see rot.inverter.u_a)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="rot.inverter.u_c" valueReference="656" description="Motor 1&apos;s phase c voltage applied to its winding (see rot.inverter.u_a)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="servo.f_sample" valueReference="657" description="Sample rate of the digital drive: the current, speed and position loops run at the instants k / f_sample (time events in model exchange), the inverter holds each voltage command for a period (zero-order hold); 0: the continuous servo" causality="parameter" variability="fixed" unit="Hz" min="0" max="1000000" start="0"/>
    <Int32 name="servo.delay" valueReference="658" description="Computation delay of the sampled drive in samples: the voltage computed at sample k is applied from sample k + delay on (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed" min="0" max="4" start="1"/>
    <Int32 name="servo.speed_divider" valueReference="659" description="The sampled drive&apos;s speed loop runs every n-th sample, its q-current reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Int32 name="servo.position_divider" valueReference="660" description="The sampled drive&apos;s position loop runs every n-th sample, its speed reference held between (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Int32 name="encoder.bits" valueReference="661" description="Encoder resolution in bits per revolution: the sampled drive reads the rotor angle rounded down to 2 pi / 2^bits and the speed as the change of that angle over the speed loop&apos;s period; 0: ideal angle and speed (servo.f_sample &gt; 0 only)" causality="parameter" variability="fixed" min="0" max="32" start="0"/>
    <Float64 name="rot.servo.f_sample" valueReference="662" description="Sample rate of motor 1&apos;s digital drive (see servo.f_sample); 0: the continuous servo" causality="parameter" variability="fixed" unit="Hz" min="0" max="1000000" start="0"/>
    <Int32 name="rot.servo.delay" valueReference="663" description="Computation delay of motor 1&apos;s sampled drive in samples (see servo.delay)" causality="parameter" variability="fixed" min="0" max="4" start="1"/>
    <Int32 name="rot.servo.speed_divider" valueReference="664" description="Motor 1&apos;s sampled speed loop runs every n-th sample (see servo.speed_divider)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Int32 name="rot.servo.position_divider" valueReference="665" description="Motor 1&apos;s sampled position loop runs every n-th sample (see servo.position_divider)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Int32 name="rot.encoder.bits" valueReference="666" description="Motor 1&apos;s encoder resolution in bits per revolution of motor 1 (see encoder.bits); 0: ideal" causality="parameter" variability="fixed" min="0" max="32" start="0"/>
    <Float64 name="arm.m_tip" valueReference="700" description="Point mass at the arm&apos;s tip, the payload: the modes solve the tip-mass frequency equation, mass-normalised with it; 0: the empty arm" causality="parameter" variability="fixed" unit="kg" min="0" max="15" start="0"/>
    <Float64 name="arm.F_tip" valueReference="701" description="Force at the arm&apos;s tip along the bending direction (a hammer test, a collision): phi_i(L) F_tip on each mode, the rest reaches the base through the arm" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="servo.i_q_ff" valueReference="702" description="q current added to the servo&apos;s speed-loop output (to servo.i_q_ref in current control), within the current limit: an outer damping controller&apos;s command (mode servo)" causality="input" variability="continuous" unit="A" start="0"/>
    <Float64 name="rot.servo.i_q_ff" valueReference="703" description="q current added to motor 1&apos;s speed-loop output (rot.supply.mode servo)" causality="input" variability="continuous" unit="A" start="0"/>
    <Float64 name="arm.strain_root" valueReference="710" description="Surface strain at the clamp, (h / 2) sum phi_i&apos;&apos;(0) q_i (a strain gauge at the root)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="arm.a_tip" valueReference="711" description="Tip acceleration along the bending direction, slider.a + sum phi_i(L) q_i&apos;&apos; on a base that does not turn (an accelerometer at the tip; depends directly on the tip force and the base&apos;s acceleration)" causality="output" variability="continuous" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies="200" dependenciesKind="dependent"/>
    <Output valueReference="201" dependencies="210 240" dependenciesKind="dependent dependent"/>
    <Output valueReference="202" dependencies="202" dependenciesKind="dependent"/>
    <Output valueReference="203" dependencies="203" dependenciesKind="dependent"/>
    <Output valueReference="204" dependencies="202 203" dependenciesKind="dependent dependent"/>
    <Output valueReference="205" dependencies="202 203 210 240" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="206" dependencies="202 203 210 240" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="207" dependencies="202 203 210 240" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="208" dependencies="100 101 102 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="209" dependencies="100 101 102 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="210" dependencies="210" dependenciesKind="dependent"/>
    <Output valueReference="211" dependencies="211" dependenciesKind="dependent"/>
    <Output valueReference="212" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="213" dependencies="106" dependenciesKind="fixed"/>
    <Output valueReference="214" dependencies="106 210" dependenciesKind="fixed dependent"/>
    <Output valueReference="220" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="221" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="230" dependencies="250 260 501 701" dependenciesKind="dependent dependent dependent fixed"/>
    <Output valueReference="500" dependencies="500" dependenciesKind="dependent"/>
    <Output valueReference="501" dependencies="501" dependenciesKind="dependent"/>
    <Output valueReference="502" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="503" dependencies="501" dependenciesKind="dependent"/>
    <Output valueReference="504" dependencies="500" dependenciesKind="dependent"/>
    <Output valueReference="505" dependencies="505" dependenciesKind="dependent"/>
    <Output valueReference="506" dependencies="506" dependenciesKind="dependent"/>
    <Output valueReference="507" dependencies="505 506" dependenciesKind="dependent dependent"/>
    <Output valueReference="508" dependencies="500 505 506" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="509" dependencies="500 505 506" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="510" dependencies="500 505 506" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="511" dependencies="470 471 472 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="512" dependencies="470 471 472 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="513" dependencies="473" dependenciesKind="fixed"/>
    <Output valueReference="514" dependencies="473 500" dependenciesKind="fixed dependent"/>
    <Output valueReference="515" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="516" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="517" dependencies="250 260 501 701" dependenciesKind="dependent dependent dependent fixed"/>
    <Output valueReference="518" dependencies="250 260 501 701" dependenciesKind="dependent dependent dependent fixed"/>
    <Output valueReference="519" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="520" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="521" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="522" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="523" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="524" dependencies="210 250 500" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="525" dependencies="210 250 500" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="620" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="621" dependencies="210 211" dependenciesKind="dependent dependent"/>
    <Output valueReference="622" dependencies="" dependenciesKind=""/>
    <Output valueReference="623" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="624" dependencies="" dependenciesKind=""/>
    <Output valueReference="651" dependencies="100 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="652" dependencies="101 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="653" dependencies="102 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="654" dependencies="470 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="655" dependencies="471 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="656" dependencies="472 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <Output valueReference="710" dependencies="250" dependenciesKind="dependent"/>
    <Output valueReference="711" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="300" dependencies="100 101 102 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="301" dependencies="100 101 102 106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="302" dependencies="200 211" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="303" dependencies="119 200 202 203 210 240" dependenciesKind="fixed dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="304" dependencies="211" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="305" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="306" dependencies="106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="307" dependencies="106 107 108 200 202 203 210 240 241 242 243 702" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="308" dependencies="106 107 200 210 240" dependenciesKind="fixed fixed dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="309" dependencies="260" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="315" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="321" dependencies="470 471 472 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="322" dependencies="470 471 472 473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="323" dependencies="501" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="324" dependencies="104 210 211 240 250 260 500 501 505 506 701" dependenciesKind="fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="325" dependencies="473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="326" dependencies="473 474 475 500 501 505 506 530 531 532 703" dependenciesKind="fixed fixed fixed dependent dependent dependent dependent dependent dependent dependent fixed"/>
    <ContinuousStateDerivative valueReference="327" dependencies="473 474 500 501" dependenciesKind="fixed fixed dependent dependent"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="327"/>
    <InitialUnknown valueReference="450"/>
    <InitialUnknown valueReference="451"/>
    <InitialUnknown valueReference="452"/>
    <InitialUnknown valueReference="453"/>
    <InitialUnknown valueReference="454"/>
    <InitialUnknown valueReference="455"/>
    <InitialUnknown valueReference="456"/>
    <InitialUnknown valueReference="465"/>
    <InitialUnknown valueReference="466"/>
    <InitialUnknown valueReference="500"/>
    <InitialUnknown valueReference="501"/>
    <InitialUnknown valueReference="502"/>
    <InitialUnknown valueReference="503"/>
    <InitialUnknown valueReference="504"/>
    <InitialUnknown valueReference="505"/>
    <InitialUnknown valueReference="506"/>
    <InitialUnknown valueReference="507"/>
    <InitialUnknown valueReference="508"/>
    <InitialUnknown valueReference="509"/>
    <InitialUnknown valueReference="510"/>
    <InitialUnknown valueReference="511"/>
    <InitialUnknown valueReference="512"/>
    <InitialUnknown valueReference="513"/>
    <InitialUnknown valueReference="514"/>
    <InitialUnknown valueReference="515"/>
    <InitialUnknown valueReference="516"/>
    <InitialUnknown valueReference="517"/>
    <InitialUnknown valueReference="518"/>
    <InitialUnknown valueReference="519"/>
    <InitialUnknown valueReference="520"/>
    <InitialUnknown valueReference="521"/>
    <InitialUnknown valueReference="522"/>
    <InitialUnknown valueReference="523"/>
    <InitialUnknown valueReference="524"/>
    <InitialUnknown valueReference="525"/>
    <InitialUnknown valueReference="530"/>
    <InitialUnknown valueReference="531"/>
    <InitialUnknown valueReference="532"/>
    <InitialUnknown valueReference="620"/>
    <InitialUnknown valueReference="621"/>
    <InitialUnknown valueReference="622"/>
    <InitialUnknown valueReference="623"/>
    <InitialUnknown valueReference="624"/>
    <InitialUnknown valueReference="651"/>
    <InitialUnknown valueReference="652"/>
    <InitialUnknown valueReference="653"/>
    <InitialUnknown valueReference="654"/>
    <InitialUnknown valueReference="655"/>
    <InitialUnknown valueReference="656"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
    <EventIndicator valueReference="630"/>
    <EventIndicator valueReference="631"/>
    <EventIndicator valueReference="632"/>
    <EventIndicator valueReference="633"/>
  </ModelStructure>
</fmiModelDescription>
