//! The C surface of FMI 2.0 and FMI 3.0, written by hand after the standards' headers: the
//! platform types, the status and kind codes, the callback structs, the function-pointer types
//! of every function and the names of the functions a binary exports. No logic and no
//! dependencies: the exporter (`rp-fmu`'s FFI layers) and the importer (`fmu-host`) both stand
//! on it, so each C declaration is written down once.
//!
//! The C spelling stays inside this crate's two modules. Enums arrive from C as plain integers
//! (and FMI 3.0's `bool` as a byte): a Rust `enum` or `bool` read from foreign memory with an
//! unexpected value is undefined behaviour, so they are integers here, converted with checks by
//! whoever reads them.

pub mod fmi2;
pub mod fmi3;

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    /// Every exported function has its `...TYPE` in the module, and nothing else is listed.
    fn each_function_has_its_type(names: &[&str], source: &str) {
        let distinct: BTreeSet<_> = names.iter().collect();
        assert_eq!(distinct.len(), names.len(), "a function listed twice");
        for name in names {
            let decl = format!("pub type {name}TYPE");
            assert!(source.contains(&decl), "{name} has no {name}TYPE");
        }
    }

    #[test]
    fn fmi2_has_44_functions_each_with_its_type() {
        let all: Vec<&str> = super::fmi2::COMMON
            .iter()
            .chain(&super::fmi2::CO_SIMULATION)
            .chain(&super::fmi2::MODEL_EXCHANGE)
            .copied()
            .collect();
        assert_eq!(all.len(), 44);
        each_function_has_its_type(&all, include_str!("fmi2.rs"));
    }

    #[test]
    fn fmi3_has_75_sorted_functions_each_with_its_type() {
        let names = super::fmi3::FUNCTIONS;
        assert_eq!(names.len(), 75);
        assert!(names.windows(2).all(|w| w[0] < w[1]), "sorted");
        each_function_has_its_type(&names, include_str!("fmi3.rs"));
    }
}
