//! Which viewers may control the run (`serve --viewer-control`).

use std::net::SocketAddr;
use std::str::FromStr;

/// Which viewers may Start, Stop and remove robots. LabReq / GridReq are answered for every
/// viewer; a command from a viewer without control is logged and ignored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewerControl {
    /// The oldest viewer still registered (the official Viewer started first keeps control).
    First,
    /// Every viewer on a loopback address (127.0.0.0/8, ::1).
    Local,
    /// No viewer: the run is started by `autostart` only.
    None,
    /// Every viewer, as the official simulator.
    Any,
}

impl ViewerControl {
    /// Whether a viewer at `peer` may control the run; `first` says it is the oldest viewer.
    pub fn allows(self, peer: SocketAddr, first: bool) -> bool {
        match self {
            ViewerControl::First => first,
            ViewerControl::Local => peer.ip().is_loopback(),
            ViewerControl::None => false,
            ViewerControl::Any => true,
        }
    }

    /// The command-line word.
    pub fn name(self) -> &'static str {
        match self {
            ViewerControl::First => "first",
            ViewerControl::Local => "local",
            ViewerControl::None => "none",
            ViewerControl::Any => "any",
        }
    }
}

impl FromStr for ViewerControl {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "first" => Ok(ViewerControl::First),
            "local" => Ok(ViewerControl::Local),
            "none" => Ok(ViewerControl::None),
            "any" => Ok(ViewerControl::Any),
            _ => Err(format!(
                "unknown viewer control '{s}' (first, local, none or any)"
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_rules() {
        let local: SocketAddr = "127.0.0.1:5000".parse().expect("addr");
        let remote: SocketAddr = "10.1.2.3:5000".parse().expect("addr");
        assert!(ViewerControl::First.allows(remote, true));
        assert!(!ViewerControl::First.allows(local, false));
        assert!(ViewerControl::Local.allows(local, false));
        assert!(!ViewerControl::Local.allows(remote, true));
        assert!(!ViewerControl::None.allows(local, true));
        assert!(ViewerControl::Any.allows(remote, false));
        for c in ["first", "local", "none", "any"] {
            assert_eq!(c.parse::<ViewerControl>().map(|v| v.name()), Ok(c));
        }
        assert!("all".parse::<ViewerControl>().is_err());
    }
}
