//! The schematic of a model as SVG, drawn from its [`Part`]s: on the documentation page with
//! the variables' names at the ports, and as the FMI 3.0 icon without text (the icon's PNG is
//! rendered from it without fonts).

use super::content::Part;

/// Width and height of the schematic's coordinate system.
pub const WIDTH: f64 = 640.0;
/// Height of the schematic.
pub const HEIGHT: f64 = 220.0;

const INK: &str = "#333";

/// Where the rotation axis stands, right of the screw.
const AXIS: f64 = 624.0;

/// The width the drawing of `parts` needs: the rotation axis and its labels stand right of
/// the translational axis.
fn width(parts: &[Part]) -> f64 {
    if parts.contains(&Part::Rotation) {
        WIDTH + 260.0
    } else {
        WIDTH
    }
}

fn arrow(x1: f64, y1: f64, x2: f64, y2: f64, color: &str) -> String {
    format!(
        "<line x1=\"{x1}\" y1=\"{y1}\" x2=\"{x2}\" y2=\"{y2}\" stroke=\"{color}\" stroke-width=\"2.5\" \
         marker-end=\"url(#head)\"/>"
    )
}

fn label(x: f64, y: f64, anchor: &str, text: &str) -> String {
    format!(
        "<text x=\"{x}\" y=\"{y}\" text-anchor=\"{anchor}\" font-family=\"DejaVu Sans, Arial, sans-serif\" \
         font-size=\"12\" fill=\"{INK}\">{text}</text>"
    )
}

/// The drawing of one part; `text` adds the variables' names.
fn part(p: Part, text: bool) -> String {
    let mut s = String::new();
    match p {
        Part::Supply => {
            for (k, y) in [100.0, 120.0, 140.0].into_iter().enumerate() {
                s += &arrow(14.0, y, 84.0, y, "#1f77b4");
                if text {
                    s += &label(10.0, y + 4.0, "end", ["a", "b", "c"][k]);
                }
            }
            if text {
                s += &label(50.0, 88.0, "middle", "supply.u_a/b/c");
                s += &label(50.0, 162.0, "middle", "motor.i_a/b/c");
            }
        }
        Part::Motor => {
            s += &format!(
                "<rect x=\"92\" y=\"88\" width=\"70\" height=\"64\" rx=\"6\" fill=\"#d8e8f8\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <circle cx=\"127\" cy=\"120\" r=\"20\" fill=\"#fff\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <path d=\"M 117 120 A 10 10 0 1 1 127 130\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\" marker-end=\"url(#head)\"/>"
            );
            if text {
                s += &label(127.0, 80.0, "middle", "motor (PMSM)");
                s += &label(127.0, 170.0, "middle", "motor.speed, θ");
            }
        }
        Part::Screw => {
            s += &format!(
                "<line x1=\"162\" y1=\"120\" x2=\"560\" y2=\"120\" stroke=\"{INK}\" stroke-width=\"4\"/>"
            );
            let mut x = 176.0;
            while x < 550.0 {
                s += &format!(
                    "<line x1=\"{x}\" y1=\"112\" x2=\"{}\" y2=\"128\" stroke=\"{INK}\" stroke-width=\"1.2\"/>",
                    x + 6.0
                );
                x += 9.0;
            }
            for bx in [166.0, 552.0] {
                s += &format!(
                    "<rect x=\"{bx}\" y=\"108\" width=\"12\" height=\"62\" fill=\"#bbb\" stroke=\"{INK}\"/>"
                );
            }
            s += &format!(
                "<line x1=\"150\" y1=\"170\" x2=\"580\" y2=\"170\" stroke=\"{INK}\" stroke-width=\"2\"/>"
            );
            let mut gx = 156.0;
            while gx < 580.0 {
                s += &format!(
                    "<line x1=\"{gx}\" y1=\"170\" x2=\"{}\" y2=\"180\" stroke=\"{INK}\"/>",
                    gx - 8.0
                );
                gx += 12.0;
            }
            if text {
                s += &label(470.0, 104.0, "middle", "ball screw, lead l");
            }
        }
        Part::Slider => {
            s += &format!(
                "<rect x=\"320\" y=\"98\" width=\"80\" height=\"44\" rx=\"4\" fill=\"#fcd9a8\" stroke=\"{INK}\" stroke-width=\"2\"/>"
            );
            s += &arrow(330.0, 196.0, 392.0, 196.0, "#2ca02c");
            if text {
                s += &label(360.0, 213.0, "middle", "slider.x, slider.v");
            }
        }
        Part::ArmPort => {
            s += "<path d=\"M 360 98 Q 360 44 380 14\" fill=\"none\" stroke=\"#999\" stroke-width=\"6\" stroke-dasharray=\"6 5\"/>";
            s += &arrow(440.0, 60.0, 400.0, 96.0, "#9467bd");
            s += &arrow(404.0, 120.0, 470.0, 120.0, "#ff7f0e");
            if text {
                s += &label(444.0, 56.0, "start", "slider.F_arm (input)");
                s += &label(476.0, 124.0, "start", "slider.a (output)");
                s += &label(300.0, 40.0, "end", "arm: slider.m_payload");
            }
        }
        Part::Base => {
            s += &format!(
                "<rect x=\"320\" y=\"98\" width=\"80\" height=\"44\" rx=\"4\" fill=\"none\" stroke=\"{INK}\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/>"
            );
            s += &arrow(230.0, 120.0, 316.0, 120.0, "#ff7f0e");
            s += &arrow(404.0, 130.0, 480.0, 130.0, "#9467bd");
            if text {
                s += &label(272.0, 112.0, "middle", "base.a");
                s += &label(486.0, 134.0, "start", "arm.F_base");
                s += &label(360.0, 160.0, "middle", "moving base");
            }
        }
        Part::Rotation => {
            // The frame (dashed) carries the screw and its motor and turns about the vertical
            // axis at x = AXIS, driven by motor 1 through the reducer below it.
            s += &format!(
                "<rect x=\"-56\" y=\"66\" width=\"648\" height=\"126\" rx=\"8\" fill=\"none\" stroke=\"#17becf\" stroke-width=\"2\" stroke-dasharray=\"8 5\"/>\
                 <line x1=\"{AXIS}\" y1=\"8\" x2=\"{AXIS}\" y2=\"214\" stroke=\"{INK}\" stroke-width=\"1.5\" stroke-dasharray=\"12 4 2 4\"/>\
                 <line x1=\"592\" y1=\"136\" x2=\"{AXIS}\" y2=\"136\" stroke=\"#17becf\" stroke-width=\"4\"/>\
                 <rect x=\"{}\" y=\"144\" width=\"28\" height=\"22\" fill=\"#ddd\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <rect x=\"{}\" y=\"172\" width=\"40\" height=\"40\" rx=\"5\" fill=\"#d8e8f8\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <circle cx=\"{AXIS}\" cy=\"192\" r=\"12\" fill=\"#fff\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <path d=\"M {} 44 A 22 8 0 1 0 {} 44\" fill=\"none\" stroke=\"#17becf\" stroke-width=\"2.5\" marker-end=\"url(#head)\"/>",
                AXIS - 14.0,
                AXIS - 20.0,
                AXIS - 16.0,
                AXIS + 16.0,
            );
            for (k, y) in [180.0, 192.0, 204.0].into_iter().enumerate() {
                s += &arrow(AXIS + 76.0, y, AXIS + 24.0, y, "#1f77b4");
                if text {
                    s += &label(AXIS + 80.0, y + 4.0, "start", ["a", "b", "c"][k]);
                }
            }
            if text {
                s += &label(AXIS + 28.0, 40.0, "start", "frame φ: rot.phi, rot.omega");
                s += &label(AXIS + 20.0, 160.0, "start", "reducer rot.gear.ratio");
                s += &label(AXIS + 92.0, 196.0, "start", "motor 1: rot.supply.u_a/b/c");
                s += &label(592.0, 206.0, "end", "turning frame, rot.frame.J");
            }
        }
        Part::Controller => {
            // The sampled input, the state-space block, the held output.
            s += &arrow(40.0, 120.0, 150.0, 120.0, "#1f77b4");
            s += &format!(
                "<line x1=\"150\" y1=\"120\" x2=\"176\" y2=\"106\" stroke=\"{INK}\" stroke-width=\"2.5\"/>\
                 <circle cx=\"150\" cy=\"120\" r=\"3\" fill=\"{INK}\"/><circle cx=\"180\" cy=\"120\" r=\"3\" fill=\"{INK}\"/>\
                 <line x1=\"180\" y1=\"120\" x2=\"220\" y2=\"120\" stroke=\"{INK}\" stroke-width=\"2.5\"/>\
                 <rect x=\"220\" y=\"76\" width=\"200\" height=\"88\" rx=\"8\" fill=\"#e8f0e0\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <rect x=\"440\" y=\"100\" width=\"40\" height=\"40\" fill=\"#fff\" stroke=\"{INK}\" stroke-width=\"2\"/>\
                 <path d=\"M 446 130 H 456 V 114 H 466 V 124 H 474\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>\
                 <line x1=\"420\" y1=\"120\" x2=\"440\" y2=\"120\" stroke=\"{INK}\" stroke-width=\"2.5\"/>"
            );
            s += &arrow(480.0, 120.0, 590.0, 120.0, "#2ca02c");
            if text {
                s += &label(90.0, 110.0, "middle", "y: the plant's sensors");
                s += &label(165.0, 150.0, "middle", "every T_s");
                s += &label(320.0, 112.0, "middle", "x[k+1] = A x[k] + B y[k]");
                s += &label(320.0, 136.0, "middle", "u[k] = C x[k]");
                s += &label(460.0, 156.0, "middle", "hold, ±u_max");
                s += &label(535.0, 110.0, "middle", "u: to the servo");
            }
        }
        Part::Arm => {
            s += "<path d=\"M 360 98 Q 360 44 384 14\" fill=\"none\" stroke=\"#8c564b\" stroke-width=\"7\" stroke-linecap=\"round\"/>";
            s += "<circle cx=\"384\" cy=\"14\" r=\"5\" fill=\"#d62728\"/>";
            s += "<line x1=\"360\" y1=\"14\" x2=\"360\" y2=\"98\" stroke=\"#999\" stroke-dasharray=\"3 3\"/>";
            if text {
                s += &label(394.0, 18.0, "start", "arm.w_tip");
                s += &label(350.0, 60.0, "end", "flexible arm");
            }
        }
    }
    s
}

fn defs() -> &'static str {
    "<defs><marker id=\"head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"6\" \
     markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#333\"/>\
     </marker></defs>"
}

/// The schematic of `parts` with the variables' names, for the documentation page.
pub fn svg(parts: &[Part], title: &str) -> String {
    let w = width(parts);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{HEIGHT}\" \
         viewBox=\"-60 0 {} {HEIGHT}\" role=\"img\" aria-label=\"{title}\">",
        w + 60.0
    );
    s += defs();
    for p in parts {
        s += &part(*p, true);
    }
    s += "</svg>";
    s
}

/// The icon: the schematic of `parts` without text, on a square canvas of `size` pixels.
pub fn icon(parts: &[Part], size: u32) -> String {
    // The drawing spans about x 0..600 (0..700 with the rotation axis), y 0..220: a square
    // around it, centred.
    let side = if parts.contains(&Part::Rotation) {
        WIDTH + 80.0
    } else {
        WIDTH
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{size}\" height=\"{size}\" \
         viewBox=\"0 {} {side} {side}\">",
        (HEIGHT - side) / 2.0
    );
    s += defs();
    s += &format!(
        "<rect x=\"4\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"40\" fill=\"#fff\" stroke=\"#333\" stroke-width=\"8\"/>",
        (HEIGHT - side) / 2.0 + 4.0,
        side - 8.0,
        side - 8.0
    );
    for p in parts {
        s += &part(*p, false);
    }
    s += "</svg>";
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_robot_schematic_shows_the_rotation_axis_beside_the_screw() {
        let translational = [
            Part::Supply,
            Part::Motor,
            Part::Screw,
            Part::Slider,
            Part::Arm,
        ];
        let robot = [
            Part::Supply,
            Part::Motor,
            Part::Screw,
            Part::Slider,
            Part::Arm,
            Part::Rotation,
        ];
        let plain = svg(&translational, "t");
        let with = svg(&robot, "r");
        if let Ok(path) = std::env::var("RP_SCHEMATIC_SVG") {
            std::fs::write(path, &with).expect("writing the schematic");
        }
        assert!(!plain.contains("rot."), "{plain}");
        for name in [
            "motor 1",
            "rot.supply.u_a/b/c",
            "rot.gear.ratio",
            "rot.omega",
        ] {
            assert!(with.contains(name), "no {name}");
        }
        assert!(with.contains(&format!("width=\"{}\"", WIDTH + 260.0)));
        // The icon keeps the axis inside its square.
        assert!(icon(&robot, 64).contains(&format!(" {} {}\"", WIDTH + 80.0, WIDTH + 80.0)));
    }
}
