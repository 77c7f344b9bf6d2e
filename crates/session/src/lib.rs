//! `rato-session`: the one cycle loop shared by the browser, the CLI and the tests.
//!
//! A [`Session`] owns a `rato-sim` simulator and one [`rato_types::Agent`] per robot. Each
//! [`Session::step`] runs one CiberRato cycle in the order of spec §2.4 (simulator, then
//! agents, then statistics and [`Event`]s). Outside the cycle, [`Session::frame`] gives the
//! renderer its [`rato_types::Frame`], [`Session::summary`] the panels their [`Summary`],
//! [`Session::run_stats`] the CLI its [`RunStats`] and [`Session::digest`] a native/WASM
//! parity check. [`agents::by_name`] builds any agent by name, including the fixture
//! [`ReactiveAgent`].
//!
//! Depends on `rato-types`, `rato-sim` and `rato-agent`; must not depend on render, wasm or the
//! CLI. No wall-clock time, no global RNG, no `HashMap` iteration: one
//! `(maze, seed, agents)` reproduces a run bit for bit.
#![warn(missing_docs)]

pub mod agents;
pub mod checkpoint;
mod course;
pub mod digest;
pub mod event;
pub mod external;
pub mod race;
pub mod reactive;
pub mod runfile;
pub mod session;
mod slot;
pub mod stats;
pub mod summary;
pub mod timeline;
mod view;

pub use agents::{by_name, names, UnknownAgent};
pub use checkpoint::{Checkpoint, RestoreError};
pub use event::{Event, EventKind};
pub use external::{Answer, AnswerLog, ExternalError, Participant};
pub use race::{RaceRow, MAX_RACERS};
pub use reactive::ReactiveAgent;
pub use runfile::{Recorder, RunFile, RunFileError};
pub use session::{Session, SessionError, SessionOptions};
pub use slot::{HistorySample, IoRecord};
pub use stats::RunStats;
pub use summary::{RobotSummary, Summary};
pub use timeline::{Timeline, TimelineOptions};
