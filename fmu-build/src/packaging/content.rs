//! What each FMU's documentation says about its model, one entry per [`ModelKind`]: its
//! purpose, the parts of its schematic, its equations (MathML), the experiments shipped with
//! it as FMI-LS-REF related files and the outputs its page plots. A new model is one entry
//! here; the page, the reference results and the terminals are written from it.

use rp_fmu::variables::ModelKind;

/// An experiment shipped with an FMU: its parameter set (an SSV file), its settings (a
/// cross-check `.opt` file) and its result (a CSV file), all under
/// `extra/org.fmi-standard.fmi-ls-ref/`.
pub struct Experiment {
    /// File stem: `<name>.ssv`, `<name>.opt`, `<name>_ref.csv`.
    pub name: &'static str,
    /// One line for the manifest and the page.
    pub description: &'static str,
    /// The parameter set: variable name and value (Real parameters).
    pub set: &'static [(&'static str, f64)],
}

/// Start, stop, communication step [s] of every shipped experiment; the tolerance is the
/// default experiment's. The step is ten times the default experiment's so that a result
/// stays small (1001 rows); the FMU's values at the common points agree to its tolerance.
pub const EXPERIMENT_START: f64 = 0.0;
/// Stop time of every shipped experiment [s].
pub const EXPERIMENT_STOP: f64 = 1.0;
/// Communication step of every shipped experiment [s].
pub const EXPERIMENT_STEP: f64 = 1e-3;

/// A part of a schematic (see [`crate::packaging::schematic`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The three phase voltages, with the currents, on the left.
    Supply,
    /// The servo motor.
    Motor,
    /// The ball screw and its rails.
    Screw,
    /// The nut and slider on the screw.
    Slider,
    /// The arm's force and the slider's acceleration, the port to FlexibleArm.
    ArmPort,
    /// The base of a lone arm, driven by its acceleration.
    Base,
    /// The flexible arm.
    Arm,
    /// The rotation axis (RPRobot, RPAxes): motor 1 with its supply, the reducer and the
    /// frame that carries the screw, turning about the vertical axis.
    Rotation,
    /// RPController: the sampler, the discrete state-space system and the held output.
    Controller,
}

/// One equation: what it states, and its MathML (`<math display="block">`).
pub struct Equation {
    /// What it states, in words.
    pub caption: &'static str,
    /// The MathML.
    pub mathml: &'static str,
}

/// An FMI 3.0 terminal (§2.4.9): a named group of variables that a tool connects as one
/// port, and where its graphical representation sits on the icon.
pub struct Terminal {
    /// Terminal name.
    pub name: &'static str,
    /// `terminalKind`: terminals of one kind connect to each other.
    pub kind: &'static str,
    /// `matchingRule`: `plug` (every member must match) or `bus` (those present).
    pub matching: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Members: member name, variable name, `variableKind`.
    pub members: &'static [(&'static str, &'static str, &'static str)],
    /// Extent on the icon's coordinate system (-100..100 both ways): x1, y1, x2, y2.
    pub extent: [f64; 4],
    /// Fill colour of its graphical representation.
    pub color: &'static str,
}

/// The three-phase electrical port: phase voltages in, phase currents out.
pub const SUPPLY_TERMINAL: Terminal = Terminal {
    name: "supply",
    kind: "_rp-fmu_ThreePhaseElectrical",
    matching: "plug",
    description: "Three-phase electrical port: phase voltages (inputs, supply.mode = external) \
                  and phase currents into the motor",
    members: &[
        ("u_a", "supply.u_a", "signal"),
        ("u_b", "supply.u_b", "signal"),
        ("u_c", "supply.u_c", "signal"),
        ("i_a", "motor.i_a", "inflow"),
        ("i_b", "motor.i_b", "inflow"),
        ("i_c", "motor.i_c", "inflow"),
    ],
    extent: [-120.0, -10.0, -100.0, 10.0],
    color: "#1f77b4",
};

/// The servo's command inputs (supply.mode = servo).
pub const SERVO_TERMINAL: Terminal = Terminal {
    name: "servo",
    kind: "_rp-fmu_ServoCommand",
    matching: "bus",
    description: "Servo command (supply.mode = servo): position, speed or q-current reference, \
                  as servo.control and servo.profile choose",
    members: &[
        ("x_ref", "servo.x_ref", "signal"),
        ("speed_ref", "servo.speed_ref", "signal"),
        ("i_q_ref", "servo.i_q_ref", "signal"),
    ],
    extent: [-10.0, 100.0, 10.0, 120.0],
    color: "#2ca02c",
};

/// The terminalKind of the mechanical port between the drive's slider and the arm's base.
pub const MOUNT_KIND: &str = "_rp-fmu_SliderArmMount";

/// What the documentation of one model shows.
pub struct Entry {
    /// Paragraphs on what the model is and what it is for (plain text).
    pub purpose: &'static [&'static str],
    /// The parts of its schematic, drawn left to right.
    pub parts: &'static [Part],
    /// Its equations.
    pub equations: &'static [&'static Equation],
    /// The experiments shipped with it; the first is the default experiment.
    pub experiments: &'static [Experiment],
    /// The outputs its plots and reference results hold: name, plot label, factor to the
    /// plotted unit.
    pub outputs: &'static [(&'static str, &'static str, f64)],
    /// The outputs its page plots (a panel each), from [`Entry::outputs`].
    pub plotted: &'static [&'static str],
    /// Its FMI 3.0 terminals.
    pub terminals: &'static [Terminal],
}

const PAPER: &str = "The source study (Zhang, Wen, Ye, Shen, Ye, \"Electromechanical Coupling \
    Characteristics Analysis and Research of Rotation-Parallel Flexible Robot Manipulator\") \
    co-simulated a Simulink drive with an ADAMS arm; this model states the same physics, with \
    the study's typos corrected and the values it does not give estimated (see the sources \
    column of the parameter table).";

const DIRECT: [Experiment; 3] = [
    Experiment {
        name: "direct_30Hz",
        description: "Direct start at 30 Hz (the default experiment): 450 r/min, 75 mm/s",
        set: &[("supply.f", 30.0)],
    },
    Experiment {
        name: "direct_40Hz",
        description: "Direct start at 40 Hz: 600 r/min, 100 mm/s",
        set: &[("supply.f", 40.0)],
    },
    Experiment {
        name: "direct_50Hz",
        description: "Direct start at 50 Hz: 750 r/min, 125 mm/s",
        set: &[("supply.f", 50.0)],
    },
];

/// The documentation entry of `kind`.
pub fn entry(kind: ModelKind) -> &'static Entry {
    match kind {
        ModelKind::RpDrive => &DRIVE,
        ModelKind::FlexibleArm => &ARM,
        ModelKind::RpSystem => &SYSTEM,
        ModelKind::RpRobot => &ROBOT,
        ModelKind::RpAxes => &AXES,
        ModelKind::RpController => controller_entry(),
    }
}

/// RPController's entry: its signals are its design's (rp_fmu::variables::controller), so the
/// entry is made once from the design the process runs.
fn controller_entry() -> &'static Entry {
    use rp_fmu::variables::controller::design;
    static ENTRY: std::sync::OnceLock<Entry> = std::sync::OnceLock::new();
    ENTRY.get_or_init(|| {
        let d = design();
        let leak = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
        let input = leak(d.inputs[0].name.clone());
        let step = 1e-5;
        let outputs: Vec<(&'static str, &'static str, f64)> = d
            .outputs
            .iter()
            .map(|o| {
                let name = leak(o.name.clone());
                let label = leak(format!("{name} [{}]", o.unit));
                (name, label, 1.0)
            })
            .collect();
        let outputs: &'static [(&'static str, &'static str, f64)] =
            Box::leak(outputs.into_boxed_slice());
        let plotted: Vec<&'static str> = outputs.iter().map(|o| o.0).collect();
        let set: &'static [(&'static str, f64)] = Box::leak(vec![(input, step)].into_boxed_slice());
        let experiments: &'static [Experiment] = Box::leak(
            vec![
                Experiment {
                    name: "rest",
                    description: "The default experiment: the inputs at 0, the output at 0",
                    set: &[],
                },
                Experiment {
                    name: "step",
                    description: leak(format!(
                        "The response to {input} held at {step} from t = 0 (its step response)"
                    )),
                    set,
                },
            ]
            .into_boxed_slice(),
        );
        Entry {
            purpose: Box::leak(
                vec![
                    leak(format!(
                        "An active vibration controller for the RP arm ({}: {}): a discrete \
                         state-space system that samples the plant's {} every controller.T_s = \
                         {} s and drives {}, the q current the servo adds to its speed loop.",
                        d.name,
                        d.description,
                        d.inputs
                            .iter()
                            .map(|s| s.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                        d.t_s,
                        d.outputs
                            .iter()
                            .map(|s| s.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )),
                    "Connect its inputs to the plant's outputs of the same names and its \
                     outputs to the plant's inputs of the same names (RPSystem or RPRobot with \
                     supply.mode = servo), with a communication step of controller.T_s. Its \
                     output is one sample behind its input (the drive's computation delay, \
                     part of the design), so no algebraic loop arises. In FMI 3.0 an importer \
                     that uses Event Mode triggers each sample with the input clock \
                     controller.sample.",
                    "The matrices are parameters: rpstudy control design writes them from the \
                     linear model (fmu-build linearize), and fmu-build controller packs any \
                     design file as this FMU.",
                ]
                .into_boxed_slice(),
            ),
            parts: &[Part::Controller],
            equations: CONTROLLER_EQUATIONS,
            experiments,
            outputs,
            plotted: Box::leak(plotted.into_boxed_slice()),
            terminals: &[],
        }
    })
}

static CONTROLLER_EQUATIONS: &[&Equation] = &[&CONTROLLER_LAW];

static CONTROLLER_LAW: Equation = Equation {
    caption: "The controller at its samples t_k = t_0 + k T_s: the state takes the input \
              sampled at t_k, the output is C x within the limit u_max (held from t_k to t_k+1)",
    mathml: r#"<math display="block"><mrow><mi>x</mi><mo>[</mo><mi>k</mi><mo>+</mo><mn>1</mn><mo>]</mo><mo>=</mo><mi>A</mi><mi>x</mi><mo>[</mo><mi>k</mi><mo>]</mo><mo>+</mo><mi>B</mi><mi>y</mi><mo>[</mo><mi>k</mi><mo>]</mo><mo>,</mo><mspace width="1em"></mspace><mi>u</mi><mo>[</mo><mi>k</mi><mo>]</mo><mo>=</mo><mi>sat</mi><mo>(</mo><mi>C</mi><mi>x</mi><mo>[</mo><mi>k</mi><mo>]</mo><mo>,</mo><msub><mi>u</mi><mi>max</mi></msub><mo>)</mo></mrow></math>"#,
};

static SYSTEM: Entry = Entry {
    purpose: &[
        "The translational axis of an RP (rotation-translation) flexible robot manipulator, \
         coupled both ways: a permanent-magnet AC servo motor in phase variables turns a ball \
         screw, the nut carries a slider (the moving base), and a flexible cantilever arm \
         (an epoxy board, clamped-free Euler-Bernoulli beam in modal form) stands on the \
         slider. The motor's start-up transient makes the arm ring at its first mode.",
        "Use it to study how the drive's start (direct, V/f ramp, servo move with input \
         shaping) excites the arm. The same model split in two is RPDrive + FlexibleArm, \
         for co-simulation.",
        PAPER,
    ],
    parts: &[
        Part::Supply,
        Part::Motor,
        Part::Screw,
        Part::Slider,
        Part::Arm,
    ],
    equations: &[
        &STATOR,
        &SUPPLY,
        &TORQUE,
        &ROTOR,
        &SLIDER_SYSTEM,
        &FRICTION,
        &MODES_SYSTEM,
        &TIP,
    ],
    experiments: &DIRECT,
    outputs: &[
        ("motor.speed", "motor speed [r/min]", 9.549_296_585_513_72),
        ("motor.i_a", "phase current i_a [A]", 1.0),
        ("motor.torque", "torque [N m]", 1.0),
        ("slider.x", "slider position [mm]", 1e3),
        ("slider.v", "slider speed [mm/s]", 1e3),
        ("arm.w_tip", "tip deflection [mm]", 1e3),
        ("arm.F_base", "arm force on the base [N]", 1.0),
    ],
    plotted: &["motor.speed", "slider.v", "arm.w_tip"],
    terminals: &[SUPPLY_TERMINAL, SERVO_TERMINAL],
};

static DRIVE: Entry = Entry {
    purpose: &[
        "The drive of the RP manipulator's translational axis: a permanent-magnet AC servo \
         motor in phase variables, a ball screw and the slider. The arm is not in it: its \
         force on the slider is the input slider.F_arm, and the part of the arm's mass that \
         moves rigidly with the slider is the parameter slider.m_payload.",
        "Connect it to FlexibleArm: slider.a to base.a, arm.F_base to slider.F_arm, and set \
         slider.m_payload to FlexibleArm's arm.m_residual. The pair then reproduces RPSystem \
         (arm.F_base depends on the arm's states only, so there is no algebraic loop).",
        PAPER,
    ],
    parts: &[
        Part::Supply,
        Part::Motor,
        Part::Screw,
        Part::Slider,
        Part::ArmPort,
    ],
    equations: &[&STATOR, &SUPPLY, &TORQUE, &ROTOR, &SLIDER_DRIVE, &FRICTION],
    experiments: &DIRECT,
    outputs: &[
        ("motor.speed", "motor speed [r/min]", 9.549_296_585_513_72),
        ("motor.i_a", "phase current i_a [A]", 1.0),
        ("motor.torque", "torque [N m]", 1.0),
        ("slider.x", "slider position [mm]", 1e3),
        ("slider.v", "slider speed [mm/s]", 1e3),
        ("slider.a", "slider acceleration [m/s2]", 1.0),
    ],
    plotted: &["motor.speed", "motor.i_a", "slider.v"],
    terminals: &[
        SUPPLY_TERMINAL,
        SERVO_TERMINAL,
        Terminal {
            name: "arm_mount",
            kind: MOUNT_KIND,
            matching: "plug",
            description: "Mechanical port to FlexibleArm's base: the slider's acceleration out, \
                  the arm's force in, and the arm mass it carries rigidly",
            members: &[
                ("a", "slider.a", "signal"),
                ("F", "slider.F_arm", "signal"),
                ("m", "slider.m_payload", "signal"),
            ],
            extent: [100.0, -10.0, 120.0, 10.0],
            color: "#ff7f0e",
        },
    ],
};

static ARM: Entry = Entry {
    purpose: &[
        "The flexible arm of the RP manipulator alone: an epoxy board clamped on a moving base, \
         a clamped-free Euler-Bernoulli beam with up to six bending modes, driven by the base \
         acceleration base.a. It returns the tip deflection and its force on the base.",
        "Connect it to RPDrive (slider.a to base.a, arm.F_base to slider.F_arm, arm.m_residual \
         to slider.m_payload), or drive base.a from any master. By itself nothing moves: \
         base.a = 0 and base.v0 = 0 keep the arm at rest; base.v0 asks for a velocity step \
         at t = 0, the study's ideal start.",
        PAPER,
    ],
    parts: &[Part::Base, Part::Arm],
    equations: &[&MODES_ARM, &TIP],
    experiments: &[
        Experiment {
            name: "rest",
            description: "The default experiment: base.a = 0, the arm at rest",
            set: &[],
        },
        Experiment {
            name: "ideal_30Hz",
            description: "Ideal start at 30 Hz: a base velocity step of 75 mm/s at t = 0",
            set: &[("base.v0", 0.075)],
        },
        Experiment {
            name: "ideal_40Hz",
            description: "Ideal start at 40 Hz: a base velocity step of 100 mm/s at t = 0",
            set: &[("base.v0", 0.100)],
        },
        Experiment {
            name: "ideal_50Hz",
            description: "Ideal start at 50 Hz: a base velocity step of 125 mm/s at t = 0",
            set: &[("base.v0", 0.125)],
        },
    ],
    outputs: &[
        ("arm.w_tip", "tip deflection [mm]", 1e3),
        ("arm.F_base", "arm force on the base [N]", 1.0),
    ],
    plotted: &["arm.w_tip", "arm.F_base"],
    terminals: &[Terminal {
        name: "base",
        kind: MOUNT_KIND,
        matching: "plug",
        description: "Mechanical port to RPDrive's slider: the base acceleration in, the arm's \
                  force on the base out, and the arm mass the modes leave out",
        members: &[
            ("a", "base.a", "signal"),
            ("F", "arm.F_base", "signal"),
            ("m", "arm.m_residual", "signal"),
        ],
        extent: [-120.0, -10.0, -100.0, 10.0],
        color: "#ff7f0e",
    }],
};

/// The rotation axis's three-phase port: motor 1's phase voltages in, its currents out.
const ROT_SUPPLY_TERMINAL: Terminal = Terminal {
    name: "rot_supply",
    kind: "_rp-fmu_ThreePhaseElectrical",
    matching: "plug",
    description: "Motor 1's three-phase electrical port: phase voltages (inputs, \
                  rot.supply.mode = external) and phase currents into the motor",
    members: &[
        ("u_a", "rot.supply.u_a", "signal"),
        ("u_b", "rot.supply.u_b", "signal"),
        ("u_c", "rot.supply.u_c", "signal"),
        ("i_a", "rot.motor.i_a", "inflow"),
        ("i_b", "rot.motor.i_b", "inflow"),
        ("i_c", "rot.motor.i_c", "inflow"),
    ],
    extent: [-120.0, -60.0, -100.0, -40.0],
    color: "#1f77b4",
};

/// Motor 1's servo command inputs (rot.supply.mode = servo), in radians of the frame.
const ROT_SERVO_TERMINAL: Terminal = Terminal {
    name: "rot_servo",
    kind: "_rp-fmu_ServoCommand",
    matching: "bus",
    description: "Motor 1's servo command (rot.supply.mode = servo): frame angle, rotor speed or \
                  q-current reference, as rot.servo.control and rot.servo.profile choose",
    members: &[
        ("x_ref", "rot.servo.x_ref", "signal"),
        ("speed_ref", "rot.servo.speed_ref", "signal"),
        ("i_q_ref", "rot.servo.i_q_ref", "signal"),
    ],
    extent: [40.0, 100.0, 60.0, 120.0],
    color: "#2ca02c",
};

static ROBOT: Entry = Entry {
    purpose: &[
        "The whole RP (rotation-translation) flexible robot manipulator: motor 1 turns the \
         frame about the vertical axis through a rigid reducer (rot.gear.ratio), motor 2 on \
         the frame turns the ball screw, the slider sits at the radius r = slider.r0 + S, and \
         the flexible arm stands on the slider, bending in the horizontal plane. The arm's \
         kinetic energy keeps its foreshortening, so a spinning frame stiffens it \
         (centrifugal stiffening) and the slider's Coriolis acceleration drives it.",
        "The translational axis keeps RPSystem's names; the rotation axis is under rot. \
         (rot.supply.*, rot.motor.*, rot.servo.* with moves in radians of the frame). By \
         default the translational axis starts direct-on-line as RPSystem does and motor 1's \
         winding is shorted (rot.supply.mode = external, its voltages 0). The same model split \
         in two is RPAxes + FlexibleArm, for co-simulation.",
        PAPER,
    ],
    parts: &[
        Part::Supply,
        Part::Motor,
        Part::Screw,
        Part::Slider,
        Part::Arm,
        Part::Rotation,
    ],
    equations: &[
        &STATOR,
        &SUPPLY,
        &TORQUE,
        &ROTOR,
        &FRAME,
        &FRICTION,
        &MODES_TURNING,
        &TIP_GROUND,
    ],
    experiments: &DIRECT,
    outputs: &[
        ("motor.speed", "motor speed [r/min]", 9.549_296_585_513_72),
        ("rot.omega", "frame rate [rad/s]", 1.0),
        ("rot.motor.torque", "motor 1 torque [N m]", 1.0),
        ("slider.x", "slider position [mm]", 1e3),
        ("slider.v", "slider speed [mm/s]", 1e3),
        ("arm.w_tip", "tip deflection [mm]", 1e3),
        ("tip.x", "tip x [mm]", 1e3),
        ("tip.y", "tip y [mm]", 1e3),
    ],
    plotted: &["motor.speed", "slider.v", "arm.w_tip"],
    terminals: &[
        SUPPLY_TERMINAL,
        SERVO_TERMINAL,
        ROT_SUPPLY_TERMINAL,
        ROT_SERVO_TERMINAL,
    ],
};

static AXES: Entry = Entry {
    purpose: &[
        "The drive of the whole RP robot without the arm's flexibility: both motors, the \
         frame, the screw and the slider, with the arm's rigid-body share as the payload \
         parameters (slider.m_payload, payload.m, payload.s, payload.J) and the arm's \
         state-dependent reaction as inputs (slider.F_arm, slider.F_arm_y, rot.M_arm and the \
         inertia coefficients payload.I_*), as RPDrive carries the arm of the translational \
         axis.",
        "Connect it to FlexibleArm: rot.omega to base.omega, slider.a_x, slider.a_y and \
         rot.alpha to base.a, base.a_y and base.alpha; arm.F_base, arm.F_axial, arm.M_base and \
         arm.I_* to slider.F_arm, slider.F_arm_y, rot.M_arm and payload.I_*; and set the \
         payload from FlexibleArm's calculated parameters (fmu-build cosim --drive RPAxes and \
         fmu-build ssp do this). The arm's outputs depend on its states and on base.omega \
         only, and the drive's accelerations on those outputs, so there is no algebraic loop.",
        PAPER,
    ],
    parts: &[
        Part::Supply,
        Part::Motor,
        Part::Screw,
        Part::Slider,
        Part::ArmPort,
        Part::Rotation,
    ],
    equations: &[&STATOR, &SUPPLY, &TORQUE, &ROTOR, &FRAME, &FRICTION],
    experiments: &DIRECT,
    outputs: &[
        ("motor.speed", "motor speed [r/min]", 9.549_296_585_513_72),
        ("rot.omega", "frame rate [rad/s]", 1.0),
        ("slider.x", "slider position [mm]", 1e3),
        ("slider.v", "slider speed [mm/s]", 1e3),
        ("slider.a_x", "base acceleration a_x [m/s2]", 1.0),
    ],
    plotted: &["motor.speed", "slider.v", "slider.a_x"],
    terminals: &[
        SUPPLY_TERMINAL,
        SERVO_TERMINAL,
        ROT_SUPPLY_TERMINAL,
        ROT_SERVO_TERMINAL,
    ],
};

static FRAME: Equation = Equation {
    caption: "Frame (motor 1 turns it through the rigid reducer n_g: rotor angle n_g φ): the \
              torque on it, with J_0 = J_f + n_g² J_m its own inertia; φ̈ and r̈ (r = r_0 + S) \
              come from one 2 × 2 system with the slider and the arm's share (the modes \
              eliminated)",
    mathml: r#"<math display="block"><mrow><msub><mi>J</mi><mn>0</mn></msub><mover><mi>φ</mi><mo>¨</mo></mover><mo>=</mo><msub><mi>n</mi><mi>g</mi></msub><msub><mi>T</mi><mrow><mi>e</mi><mn>1</mn></mrow></msub><mo>−</mo><mo>(</mo><msubsup><mi>n</mi><mi>g</mi><mn>2</mn></msubsup><msub><mi>R</mi><mi>b</mi></msub><mo>+</mo><msub><mi>R</mi><mi>φ</mi></msub><mo>)</mo><mover><mi>φ</mi><mo>˙</mo></mover><mo>−</mo><msub><mi>M</mi><mi>arm</mi></msub></mrow></math>"#,
};

static MODES_TURNING: Equation = Equation {
    caption: "The arm's modes on the turning slider (G and H the foreshortening matrices, Γ and \
              Λ the modal participations in translation and rotation): the spin stiffens the \
              arm through ω² (G − I), the base's accelerations in the frame drive it",
    mathml: r#"<math display="block"><mrow><mover><mi>q</mi><mo>¨</mo></mover><mo>+</mo><mi>C</mi><mover><mi>q</mi><mo>˙</mo></mover><mo>+</mo><mo>[</mo><mi>K</mi><mo>+</mo><msup><mi>ω</mi><mn>2</mn></msup><mo>(</mo><mi>G</mi><mo>−</mo><mi>I</mi><mo>)</mo><mo>−</mo><msub><mi>a</mi><mi>y</mi></msub><mi>H</mi><mo>]</mo><mi>q</mi><mo>=</mo><mo>−</mo><mi>Γ</mi><msub><mi>a</mi><mi>x</mi></msub><mo>+</mo><mi>Λ</mi><mi>α</mi><mo>,</mo><mspace width="1em"></mspace><msub><mi>a</mi><mi>x</mi></msub><mo>=</mo><mover><mi>r</mi><mo>¨</mo></mover><mo>−</mo><msup><mi>ω</mi><mn>2</mn></msup><mi>r</mi><mo>,</mo><mspace width="1em"></mspace><msub><mi>a</mi><mi>y</mi></msub><mo>=</mo><mi>r</mi><mi>α</mi><mo>+</mo><mn>2</mn><mover><mi>r</mi><mo>˙</mo></mover><mi>ω</mi></mrow></math>"#,
};

static TIP_GROUND: Equation = Equation {
    caption: "The end effector in the ground frame (tip.x, tip.y): the tip at (r + w_tip, \
              L − qᵀPq / 2) in the frame, turned by φ",
    mathml: r#"<math display="block"><mrow><mo>(</mo><msub><mi>x</mi><mi>tip</mi></msub><mo>,</mo><msub><mi>y</mi><mi>tip</mi></msub><mo>)</mo><mo>=</mo><mi>R</mi><mo>(</mo><mi>φ</mi><mo>)</mo><mo>(</mo><mi>r</mi><mo>+</mo><msub><mi>w</mi><mi>tip</mi></msub><mo>,</mo><mi>L</mi><mo>−</mo><msup><mi>q</mi><mi>T</mi></msup><mi>P</mi><mi>q</mi><mo>/</mo><mn>2</mn><mo>)</mo></mrow></math>"#,
};

// The equations, in MathML Core (rendered natively by Chromium 109+ and Firefox).

static STATOR: Equation = Equation {
    caption: "Stator phase k = a, b, c (star connection, isolated neutral: i_a + i_b + i_c = 0), \
              with the back EMF of the rotor at angle θ",
    mathml: r#"<math display="block"><mrow><msub><mi>u</mi><mi>k</mi></msub><mo>=</mo><mi>R</mi><msub><mi>i</mi><mi>k</mi></msub><mo>+</mo><mi>L</mi><mfrac><mrow><mi>d</mi><msub><mi>i</mi><mi>k</mi></msub></mrow><mrow><mi>d</mi><mi>t</mi></mrow></mfrac><mo>+</mo><mi>M</mi><munder><mo>∑</mo><mrow><mi>j</mi><mo>≠</mo><mi>k</mi></mrow></munder><mfrac><mrow><mi>d</mi><msub><mi>i</mi><mi>j</mi></msub></mrow><mrow><mi>d</mi><mi>t</mi></mrow></mfrac><mo>−</mo><mi>p</mi><mover><mi>θ</mi><mo>˙</mo></mover><msub><mi>ψ</mi><mi>f</mi></msub><mi>sin</mi><mo>(</mo><mi>p</mi><mi>θ</mi><mo>−</mo><msub><mi>φ</mi><mi>k</mi></msub><mo>)</mo></mrow></math>"#,
};

static SUPPLY: Equation = Equation {
    caption: "Direct supply switched on at t = 0 (phase offsets φ_k = 0, 2π/3, −2π/3; the ramp \
              mode raises f and U over supply.t_ramp, the external mode takes u_k as inputs)",
    mathml: r#"<math display="block"><mrow><msub><mi>u</mi><mi>k</mi></msub><mo>=</mo><mi>U</mi><mi>cos</mi><mo>(</mo><mn>2</mn><mi>π</mi><mi>f</mi><mi>t</mi><mo>−</mo><msub><mi>φ</mi><mi>k</mi></msub><mo>)</mo><mo>,</mo><mspace width="1em"></mspace><mi>U</mi><mo>=</mo><msub><mi>k</mi><mi>U</mi></msub><msub><mi>ψ</mi><mi>f</mi></msub><mn>2</mn><mi>π</mi><mi>f</mi></mrow></math>"#,
};

static TORQUE: Equation = Equation {
    caption: "Electromagnetic torque, from the co-energy (1.5 p ψ_f i_q in the rotor frame), \
              x_k = pθ − φ_k; the flux's 5th and 7th harmonics ψ_5 = motor.psi_5, \
              ψ_7 = motor.psi_7 (default 0) enter the back EMF through the same slope",
    mathml: r#"<math display="block"><mrow><msub><mi>T</mi><mi>e</mi></msub><mo>=</mo><mo>−</mo><mi>p</mi><msub><mi>ψ</mi><mi>f</mi></msub><munder><mo>∑</mo><mi>k</mi></munder><msub><mi>i</mi><mi>k</mi></msub><mo>(</mo><mi>sin</mi><msub><mi>x</mi><mi>k</mi></msub><mo>+</mo><mn>5</mn><msub><mi>ψ</mi><mn>5</mn></msub><mi>sin</mi><mn>5</mn><msub><mi>x</mi><mi>k</mi></msub><mo>+</mo><mn>7</mn><msub><mi>ψ</mi><mn>7</mn></msub><mi>sin</mi><mn>7</mn><msub><mi>x</mi><mi>k</mi></msub><mo>)</mo></mrow></math>"#,
};

static ROTOR: Equation = Equation {
    caption: "Rotor and screw, with the screw twist δ as a state (l the lead, S the slider \
              position), the cogging torque T_cog sin(n_cog θ) (motor.T_cog, motor.n_cog; \
              default 0) and the load torque input T_load = motor.T_load",
    mathml: r#"<math display="block"><mrow><mo>(</mo><msub><mi>J</mi><mi>m</mi></msub><mo>+</mo><msub><mi>J</mi><mi>b</mi></msub><mo>)</mo><mover><mi>θ</mi><mo>¨</mo></mover><mo>=</mo><msub><mi>T</mi><mi>e</mi></msub><mo>+</mo><msub><mi>T</mi><mi>cog</mi></msub><mi>sin</mi><mo>(</mo><msub><mi>n</mi><mi>cog</mi></msub><mi>θ</mi><mo>)</mo><mo>−</mo><msub><mi>T</mi><mi>load</mi></msub><mo>−</mo><msub><mi>R</mi><mi>b</mi></msub><mover><mi>θ</mi><mo>˙</mo></mover><mo>−</mo><msub><mi>K</mi><mi>b</mi></msub><mi>δ</mi><mo>,</mo><mspace width="1em"></mspace><mi>δ</mi><mo>=</mo><mi>θ</mi><mo>−</mo><mfrac><mrow><mn>2</mn><mi>π</mi><mi>S</mi></mrow><mi>l</mi></mfrac></mrow></math>"#,
};

static SLIDER_SYSTEM: Equation = Equation {
    caption: "Slider with the arm on it (m_a the arm's mass, Γ_i its modal participation)",
    mathml: r#"<math display="block"><mrow><mo>(</mo><msub><mi>m</mi><mi>s</mi></msub><mo>+</mo><msub><mi>m</mi><mi>a</mi></msub><mo>)</mo><mover><mi>S</mi><mo>¨</mo></mover><mo>+</mo><munder><mo>∑</mo><mi>i</mi></munder><msub><mi>Γ</mi><mi>i</mi></msub><msub><mover><mi>q</mi><mo>¨</mo></mover><mi>i</mi></msub><mo>=</mo><mfrac><mrow><mn>2</mn><mi>π</mi></mrow><mi>l</mi></mfrac><msub><mi>K</mi><mi>b</mi></msub><mi>δ</mi><mo>−</mo><msub><mi>R</mi><mi>f</mi></msub><mover><mi>S</mi><mo>˙</mo></mover><mo>+</mo><msub><mi>F</mi><mi>ext</mi></msub></mrow></math>"#,
};

static FRICTION: Equation = Equation {
    caption: "Friction of the guide and nut beside R_f (slider.F_c, slider.F_s, slider.v_s; \
              default 0: none) and the end stops (slider.x_min, slider.x_max, slider.k_stop, \
              slider.d_stop, on with slider.stops), both added to the slider's force; d is \
              the penetration S − x_max (mirrored at x_min). At rest the slider is held \
              (S̈ = 0) while the rest of the machine pushes it with |F_a| ≤ F_s; the frame \
              bearing of RPRobot and RPAxes has the same law in torque (rot.frame.T_c, T_s, \
              omega_s). Each switch is a state event",
    mathml: r#"<math display="block"><mrow><msub><mi>F</mi><mi>fr</mi></msub><mo>=</mo><mo>−</mo><mi>sgn</mi><mo>(</mo><mover><mi>S</mi><mo>˙</mo></mover><mo>)</mo><mo>[</mo><msub><mi>F</mi><mi>c</mi></msub><mo>+</mo><mo>(</mo><msub><mi>F</mi><mi>s</mi></msub><mo>−</mo><msub><mi>F</mi><mi>c</mi></msub><mo>)</mo><msup><mi>e</mi><mrow><mo>−</mo><msup><mrow><mo>(</mo><mover><mi>S</mi><mo>˙</mo></mover><mo>/</mo><msub><mi>v</mi><mi>s</mi></msub><mo>)</mo></mrow><mn>2</mn></msup></mrow></msup><mo>]</mo><mo>,</mo><mspace width="1em"></mspace><msub><mi>F</mi><mi>stop</mi></msub><mo>=</mo><mo>−</mo><mi>max</mi><mo>(</mo><mn>0</mn><mo>,</mo><msub><mi>k</mi><mi>stop</mi></msub><mi>d</mi><mo>+</mo><msub><mi>d</mi><mi>stop</mi></msub><mover><mi>d</mi><mo>˙</mo></mover><mo>)</mo></mrow></math>"#,
};

static SLIDER_DRIVE: Equation = Equation {
    caption: "Slider carrying the arm's residual mass m_p = slider.m_payload and pushed by the \
              arm's force F_arm = slider.F_arm",
    mathml: r#"<math display="block"><mrow><mo>(</mo><msub><mi>m</mi><mi>s</mi></msub><mo>+</mo><msub><mi>m</mi><mi>p</mi></msub><mo>)</mo><mover><mi>S</mi><mo>¨</mo></mover><mo>=</mo><mfrac><mrow><mn>2</mn><mi>π</mi></mrow><mi>l</mi></mfrac><msub><mi>K</mi><mi>b</mi></msub><mi>δ</mi><mo>−</mo><msub><mi>R</mi><mi>f</mi></msub><mover><mi>S</mi><mo>˙</mo></mover><mo>+</mo><msub><mi>F</mi><mi>arm</mi></msub><mo>,</mo><mspace width="1em"></mspace><mi>slider.a</mi><mo>=</mo><mover><mi>S</mi><mo>¨</mo></mover></mrow></math>"#,
};

static MODES_SYSTEM: Equation = Equation {
    caption: "Arm mode i = 1 … n (clamped-free beam, mass-normalised shapes φ_i, natural \
              frequencies ω_i from cos x cosh x = −1), driven by the slider's acceleration",
    mathml: r#"<math display="block"><mrow><msub><mover><mi>q</mi><mo>¨</mo></mover><mi>i</mi></msub><mo>+</mo><mn>2</mn><mi>ζ</mi><msub><mi>ω</mi><mi>i</mi></msub><msub><mover><mi>q</mi><mo>˙</mo></mover><mi>i</mi></msub><mo>+</mo><msubsup><mi>ω</mi><mi>i</mi><mn>2</mn></msubsup><msub><mi>q</mi><mi>i</mi></msub><mo>=</mo><mo>−</mo><msub><mi>Γ</mi><mi>i</mi></msub><mover><mi>S</mi><mo>¨</mo></mover></mrow></math>"#,
};

static MODES_ARM: Equation = Equation {
    caption: "Arm mode i = 1 … n (clamped-free beam, mass-normalised shapes φ_i, natural \
              frequencies ω_i from cos x cosh x = −1), driven by the base acceleration \
              a = base.a; base.v0 starts the modes at q̇_i = −Γ_i v0",
    mathml: r#"<math display="block"><mrow><msub><mover><mi>q</mi><mo>¨</mo></mover><mi>i</mi></msub><mo>+</mo><mn>2</mn><mi>ζ</mi><msub><mi>ω</mi><mi>i</mi></msub><msub><mover><mi>q</mi><mo>˙</mo></mover><mi>i</mi></msub><mo>+</mo><msubsup><mi>ω</mi><mi>i</mi><mn>2</mn></msubsup><msub><mi>q</mi><mi>i</mi></msub><mo>=</mo><mo>−</mo><msub><mi>Γ</mi><mi>i</mi></msub><mi>a</mi><mo>,</mo><mspace width="1em"></mspace><msub><mi>Γ</mi><mi>i</mi></msub><mo>=</mo><msubsup><mo>∫</mo><mn>0</mn><msub><mi>L</mi><mi>a</mi></msub></msubsup><mi>ρ</mi><mi>A</mi><msub><mi>φ</mi><mi>i</mi></msub><mi>d</mi><mi>x</mi></mrow></math>"#,
};

static TIP: Equation = Equation {
    caption: "Tip deflection relative to the base, the arm's force on the base (a function of \
              its states only) and the mass the modes leave out (arm.m_residual)",
    mathml: r#"<math display="block"><mrow><msub><mi>w</mi><mi>tip</mi></msub><mo>=</mo><munder><mo>∑</mo><mi>i</mi></munder><msub><mi>φ</mi><mi>i</mi></msub><mo>(</mo><msub><mi>L</mi><mi>a</mi></msub><mo>)</mo><msub><mi>q</mi><mi>i</mi></msub><mo>,</mo><mspace width="1em"></mspace><msub><mi>F</mi><mi>base</mi></msub><mo>=</mo><munder><mo>∑</mo><mi>i</mi></munder><msub><mi>Γ</mi><mi>i</mi></msub><mo>(</mo><mn>2</mn><mi>ζ</mi><msub><mi>ω</mi><mi>i</mi></msub><msub><mover><mi>q</mi><mo>˙</mo></mover><mi>i</mi></msub><mo>+</mo><msubsup><mi>ω</mi><mi>i</mi><mn>2</mn></msubsup><msub><mi>q</mi><mi>i</mi></msub><mo>)</mo><mo>,</mo><mspace width="1em"></mspace><msub><mi>m</mi><mi>residual</mi></msub><mo>=</mo><msub><mi>m</mi><mi>a</mi></msub><mo>−</mo><munder><mo>∑</mo><mi>i</mi></munder><msubsup><mi>Γ</mi><mi>i</mi><mn>2</mn></msubsup></mrow></math>"#,
};
