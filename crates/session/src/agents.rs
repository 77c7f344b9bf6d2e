//! The agent registry: every agent the CLI, the browser and the tests can name.
//!
//! `reactive` is the fixture agent of this crate; every other name is a profile of
//! `rato_agent::AgentConfig` (`paper` is the seed paper's author's final code).

use rato_agent::{AgentConfig, PathfinderAgent, PROFILES};
use rato_types::Agent;

use crate::reactive::ReactiveAgent;

/// Name of the fixture agent.
pub const REACTIVE: &str = "reactive";

/// The default agent: the recommended profile (`rato_agent::RECOMMENDED`).
pub const DEFAULT_AGENT: &str = rato_agent::RECOMMENDED;

/// An agent name the registry does not know.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownAgent {
    /// The name asked for.
    pub name: String,
}

impl std::fmt::Display for UnknownAgent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown agent '{}' (known: {})",
            self.name,
            names().join(", ")
        )
    }
}

impl std::error::Error for UnknownAgent {}

/// Every registered agent name: the `rato-agent` profiles (the recommended one first), then
/// `reactive`.
pub fn names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = PROFILES.iter().map(|p| p.name).collect();
    names.push(REACTIVE);
    names
}

/// The one-line summary of a registered agent (`None` for an unknown name).
pub fn summary(name: &str) -> Option<&'static str> {
    if name == REACTIVE {
        return Some("fixture: a wall-avoiding reactive wanderer (tests)");
    }
    PROFILES.iter().find(|p| p.name == name).map(|p| p.summary)
}

/// The complete configuration of a registered agent as JSON (its `rato_agent::AgentConfig`
/// serialised: every group and constant by name; `reactive`: its constants), recorded in replay
/// files so that a changed constant can be named; `None` for an unknown name.
pub fn config_json(name: &str) -> Option<serde_json::Value> {
    if name == REACTIVE {
        return Some(ReactiveAgent::config_json());
    }
    // A struct of numbers, strings, options and vectors always serialises.
    AgentConfig::profile(name).and_then(|c| serde_json::to_value(c).ok())
}

/// The configuration as format version 1 of the replay files recorded it: the `Debug` form of
/// the `rato_agent::AgentConfig`, one field a line (`reactive`: of the fresh agent); `None` for
/// an unknown name. Only to compare with a version 1 file.
pub fn config_debug_text(name: &str) -> Option<String> {
    if name == REACTIVE {
        return Some(format!("{:#?}", ReactiveAgent::new()));
    }
    AgentConfig::profile(name).map(|c| format!("{c:#?}"))
}

/// A fresh agent by registry name.
pub fn by_name(name: &str) -> Result<Box<dyn Agent>, UnknownAgent> {
    if name == REACTIVE {
        return Ok(Box::new(ReactiveAgent::new()));
    }
    match AgentConfig::profile(name) {
        Some(config) => Ok(Box::new(PathfinderAgent::new(config))),
        None => Err(UnknownAgent {
            name: name.to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_builds_and_unknown_is_reported() {
        for name in names() {
            assert!(by_name(name).is_ok(), "{name}");
        }
        assert!(names().contains(&DEFAULT_AGENT));
        for name in names() {
            assert!(config_json(name).is_some_and(|c| c.is_object()), "{name}");
        }
        assert!(config_json("nope").is_none());
        let err = by_name("nope")
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            err.contains("unknown agent 'nope'") && err.contains("reactive"),
            "{err}"
        );
    }

    #[test]
    fn every_profile_configuration_reads_back_from_json() {
        for p in PROFILES {
            let text = config_json(p.name)
                .map(|c| c.to_string())
                .unwrap_or_default();
            let back: AgentConfig =
                serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", p.name));
            let again = serde_json::to_string(&back).unwrap_or_default();
            let value = |t: &str| serde_json::from_str::<serde_json::Value>(t).ok();
            assert_eq!(value(&again), value(&text), "{}", p.name);
            assert_eq!(back.name, p.name);
        }
        // A field the file lacks takes the default (an older build's file).
        let partial: AgentConfig =
            serde_json::from_str(r#"{"name": "x", "mapping": {"wall_margin": 0.3}}"#)
                .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(partial.mapping.wall_margin, 0.3);
        assert_eq!(
            partial.mapping.ray_points,
            AgentConfig::paper().mapping.ray_points
        );
        assert_eq!(partial.control, AgentConfig::paper().control);
    }
}
