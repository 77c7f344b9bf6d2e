//! A user agent's per-cycle exchange as flat numbers: the Measures it must answer and the
//! Actions it answers, in one buffer of `f64`s that lives in the module's memory
//! ([`crate::sim::Sim::user_io`]). The page reads and writes it through a `Float64Array` view,
//! so a cycle costs one call across the boundary and no allocation on either side.
//!
//! Layout (indices): `0..15` the Measures as [`crate::sim::Sim::user_measures`] returns them
//! (`[time, ir0, ir1, ir2, ir3, compass°, ground, collision, gps_x, gps_y, start, stop,
//! visiting_led, returning_led, end_led]`, NaN where not sent, booleans as 0 / 1); `15..20` the
//! answer `[left, right, visiting, returning, end]` (NaN: unchanged, booleans as 0 / 1).

use rato_types::{Actions, Measures};

/// Numbers of the Measures part.
pub const MEASURES_LEN: usize = 15;
/// Index of the first number of the answer.
pub const ACTIONS_AT: usize = MEASURES_LEN;
/// Numbers of the answer.
pub const ACTIONS_LEN: usize = 5;
/// Length of the whole buffer.
pub const IO_LEN: usize = ACTIONS_AT + ACTIONS_LEN;

/// What [`crate::sim::Sim::user_step`] and [`crate::sim::Sim::user_poll`] return, as bits.
pub mod status {
    /// A cycle ran.
    pub const RAN: u32 = 1;
    /// The buffer holds Measures the agent must answer.
    pub const PENDING: u32 = 2;
    /// The run is over.
    pub const OVER: u32 = 4;
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// Writes `m` into `out[..MEASURES_LEN]`.
pub fn encode_measures(m: &Measures, out: &mut [f64]) {
    let opt = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let Some(v) = out.get_mut(..MEASURES_LEN) else {
        return;
    };
    v[0] = f64::from(m.time);
    for (i, slot) in v[1..5].iter_mut().enumerate() {
        *slot = opt(m.ir.get(i).copied().flatten());
    }
    v[5] = opt(m.compass);
    v[6] = opt(m.ground.map(f64::from));
    v[7] = opt(m.collision.map(flag));
    v[8] = opt(m.gps.map(|p| p.x));
    v[9] = opt(m.gps.map(|p| p.y));
    v[10] = flag(m.buttons.start);
    v[11] = flag(m.buttons.stop);
    v[12] = flag(m.leds.visiting);
    v[13] = flag(m.leds.returning);
    v[14] = flag(m.leds.end);
}

/// The answer in `io[ACTIONS_AT..]` (the page has checked it: finite powers, 0 / 1 flags).
pub fn decode_actions(io: &[f64]) -> Actions {
    let at = |i: usize| io.get(ACTIONS_AT + i).copied().filter(|x| !x.is_nan());
    let led = |i: usize| at(i).map(|x| x != 0.0);
    Actions {
        left_motor: at(0),
        right_motor: at(1),
        visiting_led: led(2),
        returning_led: led(3),
        end_led: led(4),
        ..Actions::default()
    }
}
