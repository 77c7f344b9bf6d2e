//! The colours of the scene, as sRGB bytes with straight alpha (the paper's figure colours for
//! the paths). The GPU part converts them for linear or sRGB surfaces; tests compare these bytes
//! with canvas pixels.

/// A colour: sRGB red, green, blue and straight (non-premultiplied) alpha, 0–255 each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgba(pub [u8; 4]);

impl Rgba {
    /// An opaque colour from its sRGB bytes.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self([r, g, b, 255])
    }

    /// The same colour with alpha `a` (0–255).
    pub const fn with_alpha(self, a: u8) -> Self {
        Self([self.0[0], self.0[1], self.0[2], a])
    }

    /// The colour as four floats in 0..=1 (still sRGB-encoded, straight alpha).
    pub fn to_f32(self) -> [f32; 4] {
        self.0.map(|c| f32::from(c) / 255.0)
    }

    /// The colour as linear-light floats (for clear colours on an sRGB surface).
    pub fn to_linear_f64(self) -> [f64; 4] {
        let [r, g, b, a] = self.0.map(|c| f64::from(c) / 255.0);
        [srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), a]
    }

    /// This colour painted over the opaque colour `below` (source-over in sRGB-encoded space,
    /// as the pipeline blends on the browser's non-sRGB surfaces): an opaque colour.
    pub fn over(self, below: Rgba) -> Rgba {
        let a = u32::from(self.0[3]);
        let mix = |s: u8, d: u8| ((u32::from(s) * a + u32::from(d) * (255 - a) + 127) / 255) as u8;
        Rgba::rgb(
            mix(self.0[0], below.0[0]),
            mix(self.0[1], below.0[1]),
            mix(self.0[2], below.0[2]),
        )
    }

    /// `#rrggbb` (CSS) form, for the legend.
    pub fn css(self) -> String {
        let [r, g, b, a] = self.0;
        if a == 255 {
            format!("#{r:02x}{g:02x}{b:02x}")
        } else {
            format!("rgba({r},{g},{b},{:.2})", f64::from(a) / 255.0)
        }
    }
}

/// The sRGB transfer function, inverted (one channel, 0..=1).
pub fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

// One hue per layer (and lightness where two layers are related: the robot and its trail).
// The legend (`LEGEND`) is generated from these constants, so it cannot drift from the view.

/// Outside the lab.
pub const BACKGROUND: Rgba = Rgba::rgb(0x22, 0x24, 0x2c);
/// The lab floor.
pub const FLOOR: Rgba = Rgba::rgb(0xf4, 0xf1, 0xe8);
/// The lab's border line.
pub const BORDER: Rgba = Rgba::rgb(0x10, 0x12, 0x18);
/// A wall (height > 0): neutral dark slate, no hue of its own.
pub const WALL: Rgba = Rgba::rgb(0x34, 0x3a, 0x40);
/// A zero-height floor line (iris labs): neither blocks nor reflects.
pub const FLOOR_LINE: Rgba = Rgba::rgb(0xad, 0xa5, 0x96);
/// Target areas (gold).
pub const TARGET: Rgba = Rgba::rgb(0xf2, 0xc2, 0x30).with_alpha(200);
/// A target area's rim.
pub const TARGET_RIM: Rgba = Rgba::rgb(0xa0, 0x7a, 0x00);
/// Beacons (crimson).
pub const BEACON: Rgba = Rgba::rgb(0xc2, 0x25, 0x5c);
/// Start positions (green; the editor uses the same).
pub const START: Rgba = Rgba::rgb(0x2f, 0x9e, 0x44).with_alpha(190);
/// Occupancy map: unknown cell.
pub const MAP_UNKNOWN: Rgba = Rgba::rgb(0x6c, 0x6f, 0x7a).with_alpha(90);
/// Occupancy map: observed free cell (pale green-grey).
pub const MAP_GROUND: Rgba = Rgba::rgb(0xc8, 0xe6, 0xc9).with_alpha(120);
/// Occupancy map: observed wall cell (sienna brown).
pub const MAP_WALL: Rgba = Rgba::rgb(0x9c, 0x5b, 0x2e).with_alpha(170);
/// The exploration frontier nearest the robot (lime: the heat layer's hot end).
pub const FRONTIER_NEAR: Rgba = Rgba::rgb(0xa8, 0xe1, 0x0c).with_alpha(210);
/// The frontier farthest from the robot (dark olive: the cold end).
pub const FRONTIER_FAR: Rgba = Rgba::rgb(0x4d, 0x5a, 0x00).with_alpha(210);
/// The flood-fill exploration path (red, as in the paper).
pub const PATH_EXPLORATION: Rgba = Rgba::rgb(0xe0, 0x31, 0x31);
/// The A* path over known cells (orange).
pub const PATH_KNOWN: Rgba = Rgba::rgb(0xf7, 0x67, 0x07);
/// The A* path over known + unknown cells (purple).
pub const PATH_UNKNOWN: Rgba = Rgba::rgb(0x9c, 0x36, 0xb5).with_alpha(150);
/// The return path (teal: the start markers have the green).
pub const PATH_RETURN: Rgba = Rgba::rgb(0x0c, 0x85, 0x99);
/// The ground-truth shortest disc path (near-black, dashed).
pub const PATH_SHORTEST: Rgba = Rgba::rgb(0x21, 0x25, 0x29);
/// The agent's current goal (crosshair ring).
pub const GOAL: Rgba = Rgba::rgb(0xd9, 0x48, 0x0f);
/// The robot's trail (light blue: the robot's own colour, lighter and translucent).
pub const TRAIL: Rgba = Rgba::rgb(0x4d, 0xab, 0xf7).with_alpha(150);
/// The robot body (blue).
pub const ROBOT: Rgba = Rgba::rgb(0x18, 0x64, 0xab);
/// Robots after the first (indigo).
pub const ROBOT_OTHER: Rgba = Rgba::rgb(0x5f, 0x3d, 0xc4);
/// The heading mark on the robot.
pub const HEADING: Rgba = Rgba::rgb(0xff, 0xff, 0xff);
/// IR sensor cones (pale yellow).
pub const IR_CONE: Rgba = Rgba::rgb(0xff, 0xe0, 0x66).with_alpha(100);
/// The collision flash (magenta).
pub const COLLISION: Rgba = Rgba::rgb(0xe0, 0x1e, 0xd8);
/// The legend swatch of user agents' drawing (the agents choose their own colours; the JS and
/// Python `draw` default).
pub const USER_DRAWING: Rgba = Rgba::rgb(0xd6, 0x33, 0x84);
/// The estimated robot (ghost outline).
pub const GHOST: Rgba = Rgba::rgb(0x11, 0x11, 0x11).with_alpha(200);

/// The course challenge's reference map: its walls, start and target rings (a faint slate
/// blue).
pub const COURSE_REFERENCE: Rgba = Rgba::rgb(0x4c, 0x6e, 0xf5).with_alpha(110);
/// The reference map's reachable characters (the same hue, lighter and fainter).
pub const COURSE_REFERENCE_FREE: Rgba = Rgba::rgb(0x91, 0xa7, 0xff).with_alpha(60);
/// The agent's own course map or path file (indigo ink).
pub const COURSE_AGENT: Rgba = Rgba::rgb(0x1a, 0x14, 0x40);
/// A character of the agent's map that differs from the reference (vivid red, boxed).
pub const COURSE_MISMATCH: Rgba = Rgba::rgb(0xff, 0x00, 0x4d);

/// The legend: every colour the view draws, with its label, in display order (the web page
/// builds its legend, and the editor its colours, from this table).
pub const LEGEND: [(&str, Rgba); 27] = [
    ("floor", FLOOR),
    ("wall", WALL),
    ("start", START),
    ("target", TARGET),
    ("beacon", BEACON),
    ("map: unknown", MAP_UNKNOWN),
    ("map: ground", MAP_GROUND),
    ("map: wall", MAP_WALL),
    ("frontier: near", FRONTIER_NEAR),
    ("frontier: far", FRONTIER_FAR),
    ("exploration path", PATH_EXPLORATION),
    ("known path", PATH_KNOWN),
    ("unknown path", PATH_UNKNOWN),
    ("return path", PATH_RETURN),
    ("true shortest path", PATH_SHORTEST),
    ("current goal", GOAL),
    ("robot", ROBOT),
    ("other robots", ROBOT_OTHER),
    ("trail", TRAIL),
    ("estimate", GHOST),
    ("IR cone", IR_CONE),
    ("collision", COLLISION),
    ("user drawing", USER_DRAWING),
    ("reference map: wall", COURSE_REFERENCE),
    ("reference map: reachable", COURSE_REFERENCE_FREE),
    ("agent's map / path", COURSE_AGENT),
    ("agent's map: mismatch", COURSE_MISMATCH),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_conversion_matches_known_values() {
        let [r, g, b, a] = Rgba::rgb(255, 0, 128).to_linear_f64();
        assert!((r - 1.0).abs() < 1e-12 && g == 0.0 && a == 1.0);
        assert!((b - 0.2158605).abs() < 1e-6, "{b}");
    }

    #[test]
    fn over_composites_straight_alpha() {
        let below = Rgba::rgb(200, 100, 0);
        assert_eq!(
            Rgba::rgb(0, 0, 255).with_alpha(255).over(below),
            Rgba::rgb(0, 0, 255)
        );
        assert_eq!(Rgba::rgb(0, 0, 255).with_alpha(0).over(below), below);
        assert_eq!(
            Rgba::rgb(0, 0, 255).with_alpha(51).over(below),
            Rgba::rgb(160, 80, 51)
        );
    }

    #[test]
    fn legend_colours_are_distinct() {
        for (i, (a, ca)) in LEGEND.iter().enumerate() {
            for (b, cb) in &LEGEND[i + 1..] {
                let d: i32 = (0..3)
                    .map(|k| (i32::from(ca.0[k]) - i32::from(cb.0[k])).abs())
                    .sum();
                assert!(d >= 40, "{a} and {b} are too alike ({d})");
            }
        }
    }

    #[test]
    fn css_forms() {
        assert_eq!(WALL.css(), "#343a40");
        assert_eq!(Rgba::rgb(1, 2, 3).with_alpha(51).css(), "rgba(1,2,3,0.20)");
    }
}
