//! What a shared object asks of the system that loads it: the libraries it names (`DT_NEEDED`)
//! and the symbol versions it requires of them (`.gnu.version_r`). The FMUs must load on the
//! Linux machines users have, down to the manylinux2014 floor (glibc 2.17), so the build fails
//! when a binary asks for more.

use anyhow::{bail, Context, Result};
use object::elf;
use object::read::elf::{ElfFile64, FileHeader};
use object::Endianness;
use std::fmt;
use std::path::Path;

/// The newest glibc the packed binaries may require: manylinux2014 (CentOS 7) has 2.17, and
/// FMPy's wheels and most published FMUs stay at it.
pub const GLIBC_FLOOR: GlibcVersion = GlibcVersion(2, 17);

/// The libraries a packed binary may name: glibc's own (present wherever glibc is), the GCC
/// unwinder that every glibc system ships, and the dynamic loader.
pub const ALLOWED_LIBRARIES: [&str; 6] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
];

/// A glibc symbol version such as `GLIBC_2.17` (major, minor).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct GlibcVersion(pub u32, pub u32);

impl GlibcVersion {
    /// Parses `GLIBC_<major>.<minor>[.<patch>]`; the patch level is ignored (glibc has none
    /// above 2.x.0 that matters for loading), anything else (`GLIBC_PRIVATE`) is `None`.
    pub fn parse(name: &str) -> Option<GlibcVersion> {
        let mut parts = name.strip_prefix("GLIBC_")?.split('.');
        let major = parts.next()?.parse().ok()?;
        let minor = parts.next()?.parse().ok()?;
        Some(GlibcVersion(major, minor))
    }
}

impl fmt::Display for GlibcVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "GLIBC_{}.{}", self.0, self.1)
    }
}

/// The dynamic dependencies of a shared object.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Dependencies {
    /// `DT_NEEDED` entries, in the order of the dynamic section.
    pub needed: Vec<String>,
    /// Every version required of another library, as `(library, version name)`, sorted.
    pub versions: Vec<(String, String)>,
}

impl Dependencies {
    /// The newest `GLIBC_x.y` required (None when the binary asks for no glibc version).
    pub fn max_glibc(&self) -> Option<GlibcVersion> {
        self.versions
            .iter()
            .filter_map(|(_, v)| GlibcVersion::parse(v))
            .max()
    }

    /// Versions required above [`GLIBC_FLOOR`], and `GLIBC_PRIVATE` (never stable).
    pub fn above_floor(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .versions
            .iter()
            .filter(|(_, v)| {
                v.starts_with("GLIBC_") && GlibcVersion::parse(v).is_none_or(|g| g > GLIBC_FLOOR)
            })
            .map(|(lib, v)| format!("{v} ({lib})"))
            .collect();
        out.dedup();
        out
    }

    /// `DT_NEEDED` libraries outside [`ALLOWED_LIBRARIES`].
    pub fn foreign_libraries(&self) -> Vec<String> {
        self.needed
            .iter()
            .filter(|n| !ALLOWED_LIBRARIES.contains(&n.as_str()))
            .cloned()
            .collect()
    }

    /// One line for a human: the newest glibc version and the needed libraries.
    pub fn summary(&self) -> String {
        format!(
            "needs {} at most; libraries: {}",
            self.max_glibc()
                .map_or_else(|| "no glibc version".to_string(), |g| g.to_string()),
            if self.needed.is_empty() {
                "none".to_string()
            } else {
                self.needed.join(", ")
            }
        )
    }
}

fn utf8(bytes: &[u8], what: &str) -> Result<String> {
    String::from_utf8(bytes.to_vec()).with_context(|| format!("{what} is not UTF-8"))
}

/// Reads the dynamic dependencies of a 64-bit ELF shared object.
pub fn read(data: &[u8]) -> Result<Dependencies> {
    let file = ElfFile64::<Endianness>::parse(data).context("not a 64-bit ELF file")?;
    let endian = file.endian();
    let sections = file.elf_section_table();
    let mut out = Dependencies::default();

    let dynamic = sections
        .dynamic_table(endian, data)
        .context("reading the dynamic section")?;
    for entry in &dynamic {
        if entry.tag == elf::DT_NEEDED {
            let name = dynamic.string(entry).context("reading a DT_NEEDED name")?;
            out.needed.push(utf8(name, "a DT_NEEDED name")?);
        }
    }

    if let Some((mut needs, link)) = sections
        .gnu_verneed(endian, data)
        .context("reading .gnu.version_r")?
    {
        let strings = sections
            .strings(endian, data, link)
            .context("reading the version strings")?;
        while let Some((need, mut aux)) = needs.next().context("reading a version need")? {
            let lib = utf8(
                need.file(endian, strings).context("reading vn_file")?,
                "a library name",
            )?;
            while let Some(a) = aux.next().context("reading a version need entry")? {
                let version = utf8(
                    a.name(endian, strings).context("reading vna_name")?,
                    "a version name",
                )?;
                out.versions.push((lib.clone(), version));
            }
        }
    }
    out.versions.sort();
    out.versions.dedup();
    // An ELF header of the wrong kind parses but has no meaning here.
    if file.elf_header().e_type(endian) != elf::ET_DYN {
        bail!("not a shared object");
    }
    Ok(out)
}

/// Checks the shared object at `path` against [`GLIBC_FLOOR`] and [`ALLOWED_LIBRARIES`]: Ok
/// with its dependencies, else an error naming every version and library that is too much.
pub fn check(path: &Path) -> Result<Dependencies> {
    let data = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let deps =
        read(&data).with_context(|| format!("reading dependencies of {}", path.display()))?;
    let above = deps.above_floor();
    let foreign = deps.foreign_libraries();
    if !above.is_empty() || !foreign.is_empty() {
        let mut msg = format!(
            "{} would not load on every Linux with glibc {}.{} or later ({}):",
            path.display(),
            GLIBC_FLOOR.0,
            GLIBC_FLOOR.1,
            deps.summary()
        );
        if !above.is_empty() {
            msg += &format!("\n  versions above {GLIBC_FLOOR}: {}", above.join(", "));
        }
        if !foreign.is_empty() {
            msg += &format!(
                "\n  libraries outside {}: {}",
                ALLOWED_LIBRARIES.join(", "),
                foreign.join(", ")
            );
        }
        msg += "\n  (build with the portable link, the default of `fmu-build build`)";
        bail!(msg);
    }
    Ok(deps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_parse_and_order_numerically() {
        assert_eq!(GlibcVersion::parse("GLIBC_2.2.5"), Some(GlibcVersion(2, 2)));
        assert_eq!(GlibcVersion::parse("GLIBC_PRIVATE"), None);
        assert_eq!(GlibcVersion::parse("GCC_3.0"), None);
        assert!(GlibcVersion::parse("GLIBC_2.17") < GlibcVersion::parse("GLIBC_2.34"));
        assert!(GlibcVersion(2, 9) < GlibcVersion(2, 17));
    }

    #[test]
    fn the_floor_and_the_allowed_libraries_are_judged() {
        let deps = Dependencies {
            needed: vec!["libc.so.6".into(), "libstdc++.so.6".into()],
            versions: vec![
                ("libc.so.6".into(), "GLIBC_2.14".into()),
                ("libc.so.6".into(), "GLIBC_2.34".into()),
                ("libc.so.6".into(), "GLIBC_PRIVATE".into()),
                ("libgcc_s.so.1".into(), "GCC_4.2.0".into()),
            ],
        };
        assert_eq!(deps.max_glibc(), Some(GlibcVersion(2, 34)));
        assert_eq!(
            deps.above_floor(),
            ["GLIBC_2.34 (libc.so.6)", "GLIBC_PRIVATE (libc.so.6)"]
        );
        assert_eq!(deps.foreign_libraries(), ["libstdc++.so.6"]);
    }
}
