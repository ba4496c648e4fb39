//! The FMI 3.0 view of the variable table: the rows `name[1]`…`name[6]` of one quantity form
//! one Float64 array `name` of fixed dimension [`MAX_MODES`] (elements beyond `arm.n_modes`
//! read 0, as in FMI 2.0), whose value reference is its first element's; RPController's rows
//! `controller.A[i,j]` form two-dimensional arrays the same way, of the design's sizes. Every
//! other row is a scalar of its own. Values of an array are serialized element by element,
//! row-major.
//!
//! The dimension is fixed rather than a structural parameter `arm.n_modes` because FMPy 0.3.32
//! sets structural parameters in Instantiated (not Configuration Mode, as FMI 3.0 requires)
//! and sizes its buffers from the XML start value only, so a variable dimension would not run.

use crate::model::params::MAX_MODES;
use crate::variables::{self, ModelKind, Type, Variable};
use std::sync::OnceLock;

/// One FMI 3.0 variable: a scalar, or an array over several rows of the table.
#[derive(Clone, Debug)]
pub struct Variable3 {
    /// Value reference (an array's is its first element's).
    pub vr: u32,
    /// Name, without an element index.
    pub name: String,
    /// Description.
    pub description: String,
    /// The table rows it reads and writes, in serialization order.
    pub elements: Vec<&'static Variable>,
    /// Whether it is declared with a `<Dimension>`.
    pub array: bool,
    /// Its dimensions (one `<Dimension>` each; empty for a scalar): [`DIMENSION`] for the
    /// modes' arrays, (n, n), (n, inputs), (outputs, n) and (n) for RPController's matrices
    /// and state. Elements are serialized row-major (the last index fastest), as FMI 3.0 says.
    pub dims: Vec<usize>,
}

impl Variable3 {
    /// The first (or only) row: causality, variability, type and unit of the whole variable.
    pub fn first(&self) -> &'static Variable {
        self.elements[0]
    }
}

/// The name of the array a row belongs to and its 1-based indices (`x[2]`, `A[1,3]`), if it is
/// an element.
fn split(name: &str) -> Option<(String, Vec<usize>)> {
    let open = name.find('[')?;
    let close = open + name[open..].find(']')?;
    let idx: Option<Vec<usize>> = name[open + 1..close]
        .split(',')
        .map(|k| k.trim().parse().ok().filter(|k| *k >= 1))
        .collect();
    Some((format!("{}{}", &name[..open], &name[close + 1..]), idx?))
}

fn array_description(name: &str) -> Option<&'static str> {
    Some(match name {
        "arm.f" => "Natural frequencies of the bending modes (0 beyond arm.n_modes)",
        "arm.w_mode" => "Tip deflection contributed by each mode (0 beyond arm.n_modes)",
        "arm.q" => "Modal coordinates [sqrt(kg) m] (continuous states)",
        "arm.qd" => "Modal velocities [sqrt(kg) m/s] (continuous states)",
        "der(arm.q)" => "Time derivatives of arm.q",
        "der(arm.qd)" => "Time derivatives of arm.qd",
        "controller.A" => "State matrix A of x[k+1] = A x[k] + B y[k] (n x n)",
        "controller.B" => "Input matrix B of x[k+1] = A x[k] + B y[k] (n x inputs)",
        "controller.C" => "Output matrix C of u[k] = C x[k] (outputs x n)",
        "controller.x" => "Controller state (discrete; changes at the samples)",
        _ => return None,
    })
}

fn build(kind: ModelKind) -> Vec<Variable3> {
    let mut out: Vec<Variable3> = Vec::new();
    for v in variables::variables(kind) {
        match split(&v.name) {
            Some((name, idx)) if idx.iter().any(|k| *k > 1) => {
                let a = out.iter_mut().find(|a| a.name == name);
                if let Some(a) = a {
                    a.elements.push(v);
                    for (d, k) in a.dims.iter_mut().zip(&idx) {
                        *d = (*d).max(*k);
                    }
                }
            }
            Some((name, idx)) => out.push(Variable3 {
                vr: v.vr,
                description: array_description(&name)
                    .unwrap_or(&v.description)
                    .to_string(),
                name,
                elements: vec![v],
                array: true,
                dims: vec![1; idx.len()],
            }),
            None => out.push(Variable3 {
                vr: v.vr,
                name: v.name.clone(),
                description: v.description.clone(),
                elements: vec![v],
                array: false,
                dims: Vec::new(),
            }),
        }
    }
    out.sort_by_key(|v| v.vr);
    out
}

/// The FMI 3.0 variables of `kind`, ordered by value reference.
pub fn variables3(kind: ModelKind) -> &'static [Variable3] {
    &tables(kind).0
}

/// Per model, its FMI 3.0 variables and, by value reference, the index of each in them: made
/// once, together, so that the first lookup allocates nothing (tests/alloc.rs).
#[allow(clippy::type_complexity)]
fn tables(kind: ModelKind) -> &'static (Vec<Variable3>, Vec<Option<usize>>) {
    fn indexed(kind: ModelKind) -> (Vec<Variable3>, Vec<Option<usize>>) {
        let vars = build(kind);
        let max = vars.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
        let mut index = vec![None; max + 1];
        for (i, v) in vars.iter().enumerate() {
            index[v.vr as usize] = Some(i);
        }
        (vars, index)
    }
    static ALL: OnceLock<[(Vec<Variable3>, Vec<Option<usize>>); 5]> = OnceLock::new();
    // RPController's table follows its design: made apart, on first use.
    static CONTROLLER: OnceLock<(Vec<Variable3>, Vec<Option<usize>>)> = OnceLock::new();
    if kind.is_controller() {
        return CONTROLLER.get_or_init(|| indexed(kind));
    }
    let all = ALL.get_or_init(|| ModelKind::ALL.map(indexed));
    let i = ModelKind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    &all[i]
}

/// The FMI 3.0 variable of `kind` with value reference `vr`: one index into a table (every
/// fmi3GetFloat64 looks its references up twice, for nValues and for the values).
pub fn by_vr3(kind: ModelKind, vr: u32) -> Option<&'static Variable3> {
    let (vars, index) = tables(kind);
    index.get(vr as usize).copied().flatten().map(|i| &vars[i])
}

/// The FMI 3.0 variable a table row belongs to and the row's 1-based element index (0 for a
/// scalar), as FMI 3.0 numbers elements in dependencies.
pub fn of_row(kind: ModelKind, row_vr: u32) -> Option<(&'static Variable3, usize)> {
    variables3(kind).iter().find_map(|v| {
        let k = v.elements.iter().position(|e| e.vr == row_vr)?;
        Some((v, if v.array { k + 1 } else { 0 }))
    })
}

/// The FMI 3.0 type name of a row: `Float64`, `Int32`, `Boolean` or `Enumeration` (through
/// Int64).
pub fn type_name(ty: Type) -> &'static str {
    match ty {
        Type::Real => "Float64",
        Type::Integer => "Int32",
        Type::Boolean => "Boolean",
        Type::Enumeration(_) => "Enumeration",
    }
}

/// The modes' arrays have this many elements.
pub const DIMENSION: usize = MAX_MODES;
