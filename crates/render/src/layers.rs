//! Which parts of a frame are drawn. The web UI's layer toggles map onto these bits.

/// A set of drawable layers (bit flags; see the associated constants).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layers(pub u32);

impl Layers {
    /// The true walls (and zero-height floor lines).
    pub const WALLS: u32 = 1 << 0;
    /// The agent's occupancy map.
    pub const OCCUPANCY: u32 = 1 << 1;
    /// The flood-fill exploration path (red).
    pub const EXPLORATION_PATH: u32 = 1 << 2;
    /// The A* path over known cells (orange).
    pub const KNOWN_PATH: u32 = 1 << 3;
    /// The A* path over known + unknown cells (purple).
    pub const UNKNOWN_PATH: u32 = 1 << 4;
    /// The return path (green).
    pub const RETURN_PATH: u32 = 1 << 5;
    /// The robot's trail.
    pub const TRAIL: u32 = 1 << 6;
    /// The four IR sensor cones.
    pub const IR_CONES: u32 = 1 << 7;
    /// The estimated robot (ghost outline).
    pub const ESTIMATE: u32 = 1 << 8;
    /// The simulator's shortest disc path.
    pub const SHORTEST_PATH: u32 = 1 << 9;
    /// The agent's current goal marker.
    pub const GOAL: u32 = 1 << 10;
    /// What user agents drew (`draw.cell` / `draw.line`; labels are drawn by the page).
    pub const DRAWING: u32 = 1 << 11;
    /// The exploration frontier as a heat layer (derived from the occupancy map: [`crate::frontier`]).
    pub const FRONTIER: u32 = 1 << 12;
    /// The course challenge's reference map (scoring modes 2 and 3), a faint layer.
    pub const COURSE_REFERENCE: u32 = 1 << 13;
    /// The agent's own course map laid on the reference, its mismatches marked (mode 2), or
    /// its path file (mode 3).
    pub const COURSE_AGENT: u32 = 1 << 14;
    /// Every layer.
    pub const ALL: u32 = (1 << 15) - 1;

    /// Whether every bit of `flag` is set.
    pub fn has(self, flag: u32) -> bool {
        self.0 & flag == flag
    }

    /// The layer names and bits in display order, for UIs.
    pub const NAMES: [(&'static str, u32); 15] = [
        ("walls", Self::WALLS),
        ("occupancy", Self::OCCUPANCY),
        ("frontier", Self::FRONTIER),
        ("exploration", Self::EXPLORATION_PATH),
        ("known", Self::KNOWN_PATH),
        ("unknown", Self::UNKNOWN_PATH),
        ("return", Self::RETURN_PATH),
        ("shortest", Self::SHORTEST_PATH),
        ("goal", Self::GOAL),
        ("trail", Self::TRAIL),
        ("ir", Self::IR_CONES),
        ("estimate", Self::ESTIMATE),
        ("drawing", Self::DRAWING),
        ("reference", Self::COURSE_REFERENCE),
        ("agent-map", Self::COURSE_AGENT),
    ];
}

impl Default for Layers {
    /// Everything drawn.
    fn default() -> Self {
        Self(Self::ALL)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_are_distinct_and_all_covers_them() {
        let mut seen = 0u32;
        for (_, b) in Layers::NAMES {
            assert_eq!(seen & b, 0, "duplicate bit");
            seen |= b;
        }
        assert_eq!(seen, Layers::ALL);
        assert!(Layers::default().has(Layers::TRAIL));
        assert!(!Layers(Layers::WALLS).has(Layers::TRAIL));
    }
}
