//! What every study does with a result table: read a column, scale it, take its peak, and
//! write its figures and tables into the output folder, keeping the list of files written.

use crate::plot::Figure;
use anyhow::{Context, Result};
use fmu_host::importer::Table;
use std::path::{Path, PathBuf};

/// The column `name` of `t`, or an error that names it.
pub fn col<'a>(t: &'a Table, name: &str) -> Result<&'a [f64]> {
    t.column(name).with_context(|| format!("no column {name}"))
}

/// `v` times `k` (units: those of `v` times those of `k`, e.g. m to mm with 1e3).
pub fn scaled(v: &[f64], k: f64) -> Vec<f64> {
    v.iter().map(|x| x * k).collect()
}

/// The largest absolute value of `y` (0 for none), in `y`'s unit.
pub fn peak(y: &[f64]) -> f64 {
    y.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Writes `fig` as `out/name` and adds the path to `files`.
pub fn save_svg(out: &Path, name: &str, fig: &Figure, files: &mut Vec<PathBuf>) -> Result<()> {
    let p = out.join(name);
    std::fs::write(&p, fig.to_svg()).with_context(|| format!("writing {}", p.display()))?;
    files.push(p);
    Ok(())
}

/// Writes `t` as the CSV file `out/name` and adds the path to `files`.
pub fn save_csv(out: &Path, name: &str, t: &Table, files: &mut Vec<PathBuf>) -> Result<()> {
    let p = out.join(name);
    t.write_csv(&p)?;
    files.push(p);
    Ok(())
}
