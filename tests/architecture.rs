//! The architecture, checked from the sources and the manifests.
//!
//! The crates and the directions they may use each other in: `fmi-sys` (the C surface of both
//! standards) at the floor, using nothing; `rp-fmu` (the model and its FFI layers) and
//! `fmu-host` (the importer) each on `fmi-sys` alone, neither knowing the other; `fmu-build`
//! (packaging, analyses, studies, the CLI) on all three; the fuzz crate on `rp-fmu`,
//! `fmu-host` and `fmi-sys`. Checked twice: the path dependencies of every manifest, and the
//! crate names each crate's code uses.
//!
//! Inside each crate, no import circle between its modules, and every import between parts
//! runs down their floors: in `src/` the physics (`model`) knows nothing above it and no FMI
//! (not even `fmi-sys`), the variable table knows only the physics, the standard-neutral
//! runtime (`fmu`) knows those two and neither standard, and the two FFI layers know
//! everything below them but not each other. In `fmu-host/src/` the modules follow the order
//! its crate documentation gives. In `fmu-build/src/`: `plot` and `coupling` at the bottom,
//! then `packaging`, then `analysis` and `ssp`, then `study`, and `main` on top.
//!
//! A module is a file (`mod.rs` is its folder's module); an import is a `use` or a path through
//! `crate::` or `super::` in code (comments and strings left out) that names another module or
//! an item in one. Declaring a child module (`mod x;`) is not an import.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module's path from the crate root, e.g. `["model", "system"]`.
type ModPath = Vec<String>;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The module a source file is, relative to the crate's `src/`.
fn module_of(src: &Path, file: &Path) -> ModPath {
    let rel = file.strip_prefix(src).expect("file under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.trim_end_matches(".rs");
    if !matches!(stem, "mod" | "lib") {
        parts.push(stem.to_string());
    }
    parts
}

/// The source with comments, string and character literals blanked out (lengths kept).
fn code_only(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                out.push(b' ');
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            while i < b.len() && !b[i..].starts_with(b"*/") {
                out.push(if b[i] == b'\n' { b'\n' } else { b' ' });
                i += 1;
            }
            out.extend_from_slice(b"  ");
            i += 2;
        } else if b[i] == b'"'
            || (b[i] == b'r'
                && (i == 0 || !is_ident(char::from(b[i - 1])))
                && b.get(i + 1).is_some_and(|c| *c == b'"')
                || b[i..].starts_with(b"r#\""))
        {
            // A string literal (raw strings with up to a few #s).
            let mut hashes = 0;
            if b[i] == b'r' {
                out.push(b' ');
                i += 1;
                while b.get(i) == Some(&b'#') {
                    hashes += 1;
                    out.push(b' ');
                    i += 1;
                }
            }
            if b.get(i) != Some(&b'"') {
                continue;
            }
            out.push(b' ');
            i += 1;
            let raw = hashes > 0 || (i >= 2 && b[i - 2] == b'r');
            while i < b.len() {
                if !raw && b[i] == b'\\' {
                    out.extend_from_slice(b"  ");
                    i += 2;
                    continue;
                }
                if b[i] == b'"' && b[i + 1..].iter().take(hashes).all(|c| *c == b'#') {
                    out.extend(std::iter::repeat_n(b' ', 1 + hashes));
                    i += 1 + hashes;
                    break;
                }
                out.push(if b[i] == b'\n' { b'\n' } else { b' ' });
                i += 1;
            }
        } else if b[i] == b'\'' && b.get(i + 2) == Some(&b'\'') {
            out.extend_from_slice(b"   ");
            i += 3;
        } else if b[i] == b'\'' && b.get(i + 1) == Some(&b'\\') {
            // An escaped character literal: '\n', '\'', '\u{..}'.
            let close = b[i + 3..]
                .iter()
                .position(|c| *c == b'\'')
                .map_or(b.len(), |p| i + 4 + p);
            out.extend(std::iter::repeat_n(b' ', close - i));
            i = close;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).expect("blanking keeps UTF-8 boundaries")
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Every path a `use` item names, its brace groups expanded (`a::{b, c::d}` -> `a::b`,
/// `a::c::d`).
fn expand_use(tree: &str) -> Vec<String> {
    let tree: String = tree.chars().filter(|c| !c.is_whitespace()).collect();
    fn go(prefix: &str, t: &str, out: &mut Vec<String>) {
        if let Some(open) = t.find('{') {
            let head = &t[..open];
            let inner = &t[open + 1..t.rfind('}').unwrap_or(t.len())];
            let mut depth = 0;
            let mut start = 0;
            for (i, c) in inner.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        go(&format!("{prefix}{head}"), &inner[start..i], out);
                        start = i + 1;
                    }
                    _ => {}
                }
            }
            go(&format!("{prefix}{head}"), &inner[start..], out);
        } else if !t.is_empty() {
            let t = t.split(" as ").next().unwrap_or(t);
            let t = t
                .split("as")
                .next()
                .filter(|_| t.contains("::as"))
                .unwrap_or(t);
            out.push(format!("{prefix}{t}"));
        }
    }
    let mut out = Vec::new();
    go("", &tree, &mut out);
    out
}

/// The paths through `crate::` or `super::` that a file's code names, each with the module it
/// is named from (the file's module, or an inline module inside it).
fn named_paths(code: &str, file_module: &ModPath) -> Vec<(ModPath, String)> {
    let mut out = Vec::new();
    // Inline modules open at a brace depth; paths inside them are named from them.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let chars: Vec<char> = code.chars().collect();
    let mut i = 0;
    let here = |inline: &Vec<(String, usize)>| {
        let mut m = file_module.clone();
        m.extend(inline.iter().map(|(n, _)| n.clone()));
        m
    };
    while i < chars.len() {
        let c = chars[i];
        if c == '{' {
            depth += 1;
            i += 1;
            continue;
        }
        if c == '}' {
            depth = depth.saturating_sub(1);
            while inline.last().is_some_and(|(_, d)| *d > depth) {
                inline.pop();
            }
            i += 1;
            continue;
        }
        if !is_ident(c) || (i > 0 && (is_ident(chars[i - 1]) || chars[i - 1] == ':')) {
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && (is_ident(chars[i]) || chars[i] == ':') {
            i += 1;
        }
        let word: String = chars[start..i].iter().collect();
        if word == "mod" {
            // `mod name {` opens an inline module; `mod name;` declares a file.
            let rest: String = chars[i..chars.len().min(i + 80)].iter().collect();
            let rest = rest.trim_start();
            let name: String = rest.chars().take_while(|c| is_ident(*c)).collect();
            if rest[name.len()..].trim_start().starts_with('{') {
                inline.push((name, depth + 1));
            }
        } else if word == "use" {
            let end = chars[i..]
                .iter()
                .position(|c| *c == ';')
                .map_or(chars.len(), |p| i + p);
            let tree: String = chars[i..end].iter().collect();
            for p in expand_use(&tree) {
                out.push((here(&inline), p));
            }
            i = end;
        } else if word.starts_with("crate::") || word.starts_with("super::") {
            out.push((here(&inline), word));
        }
    }
    out
}

/// The module that `path`, named from `from`, reaches: the longest prefix of its resolved
/// segments that is a module of the crate.
fn resolve(path: &str, from: &ModPath, modules: &BTreeSet<ModPath>) -> Option<ModPath> {
    let mut segs = path.split("::").filter(|s| !s.is_empty());
    let mut base: ModPath = match segs.next()? {
        "crate" => Vec::new(),
        "super" => {
            let mut b = from.clone();
            b.pop()?;
            b
        }
        "self" => from.clone(),
        _ => return None,
    };
    let mut rest: Vec<&str> = segs.collect();
    while rest.first() == Some(&"super") {
        base.pop()?;
        rest.remove(0);
    }
    let mut best = base.clone();
    let mut cur = base;
    for s in rest {
        if s == "self" || s == "*" {
            break;
        }
        cur.push(s.to_string());
        if modules.contains(&cur) {
            best = cur.clone();
        }
    }
    Some(best)
}

/// The modules of the crate at `src` and the module-to-module imports between its files.
fn graph(src: &Path) -> (BTreeSet<ModPath>, BTreeMap<ModPath, BTreeSet<ModPath>>) {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    // The crate's file modules and (after the scan) the inline ones, which count as their
    // file's.
    let modules: BTreeSet<ModPath> = files.iter().map(|f| module_of(src, f)).collect();
    let mut edges: BTreeMap<ModPath, BTreeSet<ModPath>> = BTreeMap::new();
    for f in &files {
        let m = module_of(src, f);
        let text = std::fs::read_to_string(f).expect("source file");
        let code = code_only(&text);
        let mut targets = BTreeSet::new();
        for (from, path) in named_paths(&code, &m) {
            if let Some(t) = resolve(&path, &from, &modules) {
                // Inline modules resolve to (a prefix of) their file's module.
                if !m.starts_with(&t) && t != m {
                    targets.insert(t);
                }
            }
        }
        edges.insert(m, targets);
    }
    (modules, edges)
}

/// Every import circle (a strongly connected set of more than one module), by Tarjan.
fn circles(edges: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> Vec<Vec<ModPath>> {
    struct T<'a> {
        edges: &'a BTreeMap<ModPath, BTreeSet<ModPath>>,
        index: BTreeMap<ModPath, usize>,
        low: BTreeMap<ModPath, usize>,
        stack: Vec<ModPath>,
        on: BTreeSet<ModPath>,
        next: usize,
        out: Vec<Vec<ModPath>>,
    }
    fn visit(t: &mut T, v: &ModPath) {
        t.index.insert(v.clone(), t.next);
        t.low.insert(v.clone(), t.next);
        t.next += 1;
        t.stack.push(v.clone());
        t.on.insert(v.clone());
        let succ: Vec<ModPath> = t.edges.get(v).into_iter().flatten().cloned().collect();
        for w in succ {
            if !t.index.contains_key(&w) {
                visit(t, &w);
                let lw = t.low[&w];
                let lv = t.low[v];
                t.low.insert(v.clone(), lv.min(lw));
            } else if t.on.contains(&w) {
                let iw = t.index[&w];
                let lv = t.low[v];
                t.low.insert(v.clone(), lv.min(iw));
            }
        }
        if t.low[v] == t.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = t.stack.pop() {
                t.on.remove(&w);
                let done = &w == v;
                comp.push(w);
                if done {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                t.out.push(comp);
            }
        }
    }
    let mut t = T {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        next: 0,
        out: Vec::new(),
    };
    let nodes: Vec<ModPath> = edges.keys().cloned().collect();
    for v in &nodes {
        if !t.index.contains_key(v) {
            visit(&mut t, v);
        }
    }
    t.out
}

fn name(m: &ModPath) -> String {
    if m.is_empty() {
        "(crate root)".into()
    } else {
        m.join("::")
    }
}

/// The part (first segment) of a module: its folder, or the file itself at the top.
fn part(m: &ModPath) -> &str {
    m.first().map_or("", String::as_str)
}

/// Imports between parts that `allowed` (part -> the parts it may import from) does not list.
fn layering_breaks(
    edges: &BTreeMap<ModPath, BTreeSet<ModPath>>,
    allowed: &[(&str, &[&str])],
) -> Vec<String> {
    let mut bad = Vec::new();
    for (from, targets) in edges {
        for to in targets {
            let (pf, pt) = (part(from), part(to));
            if pf == pt || pt.is_empty() {
                continue;
            }
            let ok = allowed
                .iter()
                .find(|(p, _)| *p == pf)
                .is_some_and(|(_, may)| may.contains(&pt));
            if !ok {
                bad.push(format!("{} imports {}", name(from), name(to)));
            }
        }
    }
    bad
}

/// The layout of the crate at `src` as text: per part its files and lines and the imports
/// inside it, then how many module-to-module imports run from one part to another. Printed by
/// the tests (`cargo test --test architecture -- --nocapture`).
fn layout(src: &Path, edges: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> String {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut parts: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    for f in &files {
        let m = module_of(src, f);
        let lines = std::fs::read_to_string(f)
            .expect("source file")
            .lines()
            .count();
        let e = parts.entry(part(&m).to_string()).or_default();
        e.0 += 1;
        e.1 += lines;
    }
    let mut between: BTreeMap<(String, String), usize> = BTreeMap::new();
    let mut inside: BTreeMap<String, usize> = BTreeMap::new();
    for (from, targets) in edges {
        for to in targets {
            let (pf, pt) = (part(from).to_string(), part(to).to_string());
            if pt.is_empty() {
                continue;
            }
            if pf == pt {
                *inside.entry(pf).or_default() += 1;
            } else {
                *between.entry((pf, pt)).or_default() += 1;
            }
        }
    }
    let mut s = String::from("part: files, lines, imports inside it\n");
    for (p, (n, lines)) in &parts {
        let i = inside.get(p).copied().unwrap_or(0);
        let p = if p.is_empty() { "(crate root)" } else { p };
        s += &format!("  {p}: {n}, {lines}, {i}\n");
    }
    s += "imports between parts:\n";
    for ((a, b), n) in &between {
        let a = if a.is_empty() { "(crate root)" } else { a };
        s += &format!("  {a} -> {b}: {n}\n");
    }
    s
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_checker_finds_a_circle_and_a_break_it_is_shown() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let src = dir.path();
    std::fs::create_dir_all(src.join("model")).unwrap();
    std::fs::write(src.join("lib.rs"), "pub mod model;\npub mod fmi2;\n").unwrap();
    std::fs::write(src.join("model/mod.rs"), "pub mod a;\npub mod b;\n").unwrap();
    std::fs::write(
        src.join("model/a.rs"),
        "use super::b::B; // use crate::fmi2;\npub struct A;\n",
    )
    .unwrap();
    std::fs::write(
        src.join("model/b.rs"),
        "pub struct B;\nfn f() -> super::a::A { let _ = \"crate::fmi2\"; crate::fmi2::X }\n\
         mod tests { use super::B; }\n",
    )
    .unwrap();
    std::fs::write(src.join("fmi2.rs"), "pub struct X;\n").unwrap();
    let (_, edges) = graph(src);
    let c = circles(&edges);
    assert_eq!(c.len(), 1, "{c:?}");
    assert_eq!(
        c[0].iter().map(name).collect::<Vec<_>>(),
        ["model::a", "model::b"]
    );
    let breaks = layering_breaks(&edges, &[("model", &[]), ("fmi2", &["model"])]);
    assert_eq!(breaks, ["model::b imports fmi2"]);
}

/// The circles of the crate at `src`, as names, for an assertion message.
fn circle_names(edges: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> Vec<Vec<String>> {
    circles(edges)
        .iter()
        .map(|m| m.iter().map(name).collect())
        .collect()
}

/// The Rust files under `dir` (or the file `dir`) whose code names the crate `krate`, comments
/// and strings left out.
fn files_naming(dir: &Path, krate: &str) -> Vec<String> {
    let mut files = Vec::new();
    if dir.is_file() {
        files.push(dir.to_path_buf());
    } else {
        rust_files(dir, &mut files);
    }
    files
        .into_iter()
        .filter(|f| {
            let code = code_only(&std::fs::read_to_string(f).expect("source file"));
            code.match_indices(krate).any(|(i, _)| {
                let before = code[..i].chars().next_back();
                let after = code[i + krate.len()..].chars().next();
                !before.is_some_and(|c| is_ident(c) || c == ':') && !after.is_some_and(is_ident)
            })
        })
        .map(|f| f.display().to_string())
        .collect()
}

/// The path dependencies of the manifest at `manifest` (normal, dev and build), by package
/// name, as their folders relative to the workspace root.
fn path_dependencies(manifest: &Path) -> BTreeSet<String> {
    let text = std::fs::read_to_string(manifest).expect("manifest");
    let dir = manifest.parent().expect("manifest folder");
    let mut out = BTreeSet::new();
    let mut in_deps = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_deps = line.ends_with("dependencies]");
            continue;
        }
        if !in_deps || line.starts_with('#') {
            continue;
        }
        if let Some(at) = line.find("path = \"") {
            let rest = &line[at + 8..];
            let rel = &rest[..rest.find('"').expect("closing quote")];
            let folder = std::fs::canonicalize(dir.join(rel)).expect("dependency folder");
            let root = std::fs::canonicalize(root()).expect("root");
            let rel = folder.strip_prefix(&root).expect("inside the workspace");
            out.insert(if rel.as_os_str().is_empty() {
                ".".to_string()
            } else {
                rel.display().to_string()
            });
        }
    }
    out
}

/// The crates of the workspace: folder, crate name in code, the folders it may depend on.
const CRATES: &[(&str, &str, &[&str])] = &[
    ("fmi-sys", "fmi_sys", &[]),
    (".", "rp_fmu", &["fmi-sys"]),
    ("fmu-host", "fmu_host", &["fmi-sys"]),
    ("fmu-build", "fmu_build", &[".", "fmu-host", "fmi-sys"]),
    ("fuzz", "rp_fmu_fuzz", &[".", "fmu-host", "fmi-sys"]),
];

/// The source folders of a crate's folder: its `src/` (and, for the root crate, nothing of the
/// other crates' folders, which live beside `src/`).
fn sources(folder: &str) -> PathBuf {
    root().join(folder).join("src")
}

#[test]
fn the_crates_depend_on_each_other_only_downwards() {
    for (folder, _, may) in CRATES {
        let deps = path_dependencies(&root().join(folder).join("Cargo.toml"));
        let extra: Vec<_> = deps.iter().filter(|d| !may.contains(&d.as_str())).collect();
        assert!(
            extra.is_empty(),
            "{folder}/Cargo.toml depends on {extra:?}; it may depend on {may:?} only"
        );
    }
    // The same directions in the code: a crate names no crate it may not depend on.
    for (folder, _, may) in CRATES {
        for (other, krate, _) in CRATES {
            if other == folder || may.contains(other) {
                continue;
            }
            let named = files_naming(&sources(folder), krate);
            assert!(named.is_empty(), "{folder} names {krate}: {named:?}");
        }
    }
    // The physics knows no FMI, and the standard-neutral runtime neither standard's C types.
    for part in ["model", "variables.rs", "fmu"] {
        let named = files_naming(&root().join("src").join(part), "fmi_sys");
        assert!(named.is_empty(), "src/{part} names fmi_sys: {named:?}");
    }
    // The manifests list exactly these crates as the workspace's members (with fuzz apart).
    let workspace = std::fs::read_to_string(root().join("Cargo.toml")).expect("manifest");
    for (folder, _, _) in CRATES.iter().filter(|(f, _, _)| *f != "fuzz") {
        assert!(
            workspace.contains(&format!("\"{folder}\"")),
            "{folder} is not a workspace member"
        );
    }
}

#[test]
fn the_file_scan_sees_a_named_crate_and_ignores_comments() {
    let dir = tempfile::tempdir().expect("temporary folder");
    std::fs::write(
        dir.path().join("a.rs"),
        "// rp_fmu::x\nlet s = \"rp_fmu\";\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("b.rs"), "use rp_fmu::variables;\n").unwrap();
    std::fs::write(
        dir.path().join("c.rs"),
        "use my_rp_fmu::x; rp_fmu_fuzz::y();\n",
    )
    .unwrap();
    let named = files_naming(dir.path(), "rp_fmu");
    assert_eq!(named.len(), 1, "{named:?}");
    assert!(named[0].ends_with("b.rs"));
}

#[test]
fn src_has_no_import_circle_and_its_parts_import_downwards_only() {
    let (modules, edges) = graph(&root().join("src"));
    println!("src/\n{}", layout(&root().join("src"), &edges));
    assert!(modules.len() > 20, "found {} modules", modules.len());
    let c = circle_names(&edges);
    assert!(c.is_empty(), "import circles in src/: {c:?}");
    let breaks = layering_breaks(
        &edges,
        &[
            ("model", &[]),
            ("variables", &["model"]),
            ("fmu", &["model", "variables"]),
            ("fmi2", &["fmu", "model", "variables"]),
            ("fmi3", &["fmu", "model", "variables"]),
        ],
    );
    assert!(breaks.is_empty(), "imports against the floors: {breaks:#?}");
}

#[test]
fn fmu_host_has_no_import_circle_and_its_modules_import_downwards_only() {
    let src = root().join("fmu-host/src");
    let (modules, edges) = graph(&src);
    println!("fmu-host/src/\n{}", layout(&src, &edges));
    assert!(modules.len() >= 9, "found {} modules", modules.len());
    let c = circle_names(&edges);
    assert!(c.is_empty(), "import circles in fmu-host/src/: {c:?}");
    let breaks = layering_breaks(
        &edges,
        &[
            ("standard", &[]),
            ("archive", &[]),
            ("description", &["standard"]),
            ("log", &["standard"]),
            ("library", &["description", "log", "standard"]),
            ("instance", &["description", "library", "log", "standard"]),
            ("run", &["description", "instance", "standard"]),
            (
                "importer",
                &[
                    "archive",
                    "description",
                    "instance",
                    "library",
                    "log",
                    "run",
                    "standard",
                ],
            ),
            ("cosim", &["importer"]),
        ],
    );
    assert!(breaks.is_empty(), "imports against the floors: {breaks:#?}");
}

#[test]
fn fmu_build_has_no_import_circle_and_its_parts_import_downwards_only() {
    let src = root().join("fmu-build/src");
    let (modules, edges) = graph(&src);
    println!("fmu-build/src/\n{}", layout(&src, &edges));
    assert!(modules.len() > 15, "found {} modules", modules.len());
    let c = circle_names(&edges);
    assert!(c.is_empty(), "import circles in fmu-build/src/: {c:?}");
    let breaks = layering_breaks(
        &edges,
        &[
            ("plot", &[]),
            ("coupling", &[]),
            ("packaging", &["plot"]),
            ("analysis", &["packaging", "plot"]),
            ("ssp", &["coupling", "packaging", "plot"]),
            (
                "study",
                &["analysis", "ssp", "coupling", "packaging", "plot"],
            ),
        ],
    );
    assert!(breaks.is_empty(), "imports against the floors: {breaks:#?}");
}
