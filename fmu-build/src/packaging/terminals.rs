//! FMI 3.0 terminals and icons (§2.4.9): `terminalsAndIcons/terminalsAndIcons.xml` from the
//! model's [`content::Entry::terminals`], the FMU's icon as SVG and PNG and a small SVG and PNG
//! per terminal. The PNGs are rendered from the SVGs here, at build time (resvg, no fonts: the
//! icons carry no text), so the two cannot drift apart.

use super::content::{self, Terminal};
use super::markup::escape_html as escape;
use super::schematic;
use anyhow::{anyhow, Context, Result};
use rp_fmu::variables::{self, ModelKind};

/// The folder in the archive.
pub const DIR: &str = "terminalsAndIcons";

/// Side of the icon's PNG [px].
pub const ICON_PX: u32 = 256;

/// Side of a terminal's PNG [px].
pub const TERMINAL_PX: u32 = 32;

/// `terminalsAndIcons.xml` of `kind`.
///
/// # Panics
/// If a terminal member names no variable of `kind`: a bug of [`content`].
pub fn xml(kind: ModelKind) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s += "<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n";
    s += "  <GraphicalRepresentation>\n";
    s += "    <CoordinateSystem x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\" suggestedScalingFactorTo_mm=\"0.1\"/>\n";
    s += "    <Icon x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\"/>\n";
    s += "  </GraphicalRepresentation>\n";
    let terminals = content::entry(kind).terminals;
    if !terminals.is_empty() {
        s += "  <Terminals>\n";
        for t in terminals {
            s += &format!(
                "    <Terminal name=\"{}\" matchingRule=\"{}\" terminalKind=\"{}\" description=\"{}\">\n",
                escape(t.name),
                escape(t.matching),
                escape(t.kind),
                escape(t.description)
            );
            for (member, variable, vkind) in t.members {
                assert!(
                    variables::variables(kind).any(|v| v.name == *variable),
                    "{kind:?}: terminal {} names no variable {variable}",
                    t.name
                );
                s += &format!(
                    "      <TerminalMemberVariable variableName=\"{}\" memberName=\"{}\" variableKind=\"{}\"/>\n",
                    escape(variable),
                    escape(member),
                    escape(vkind)
                );
            }
            let [x1, y1, x2, y2] = t.extent;
            s += &format!(
                "      <TerminalGraphicalRepresentation x1=\"{x1}\" y1=\"{y1}\" x2=\"{x2}\" y2=\"{y2}\" \
                 iconBaseName=\"terminal_{}\"/>\n",
                escape(t.name)
            );
            s += "    </Terminal>\n";
        }
        s += "  </Terminals>\n";
    }
    s += "</fmiTerminalsAndIcons>\n";
    s
}

/// A terminal's picture: a filled square of its colour.
pub fn terminal_svg(t: &Terminal) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{TERMINAL_PX}\" height=\"{TERMINAL_PX}\" \
         viewBox=\"0 0 20 20\"><rect x=\"1\" y=\"1\" width=\"18\" height=\"18\" rx=\"3\" fill=\"{}\" \
         stroke=\"#333\" stroke-width=\"1.5\"/></svg>",
        t.color
    )
}

/// `svg` rendered to a PNG of its own size.
pub fn png(svg: &str) -> Result<Vec<u8>> {
    let tree = resvg::usvg::Tree::from_str(
        svg,
        &resvg::usvg::Options::default(),
        &resvg::usvg::Resolvers::default(),
    )
    .context("parsing an icon's SVG")?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| anyhow!("an icon of size {size:?}"))?;
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().context("encoding an icon's PNG")
}

/// Every file under [`DIR`] for `kind`: path in the archive and bytes.
pub fn files(kind: ModelKind) -> Result<Vec<(String, Vec<u8>)>> {
    let entry = content::entry(kind);
    let icon = schematic::icon(entry.parts, ICON_PX);
    let mut out = vec![
        (
            format!("{DIR}/terminalsAndIcons.xml"),
            xml(kind).into_bytes(),
        ),
        (format!("{DIR}/icon.png"), png(&icon)?),
        (format!("{DIR}/icon.svg"), icon.into_bytes()),
    ];
    for t in entry.terminals {
        let svg = terminal_svg(t);
        out.push((format!("{DIR}/terminal_{}.png", t.name), png(&svg)?));
        out.push((format!("{DIR}/terminal_{}.svg", t.name), svg.into_bytes()));
    }
    Ok(out)
}
