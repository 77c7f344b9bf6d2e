//! `rato-net`: the CiberRato UDP/XML network protocol (spec §8), both ways.
//!
//! - [`codec`]: Measures, Actions, registrations, Reply/Parameters and viewer messages — parsed
//!   with `roxmltree`, written by hand in the official simulator's exact layout ([`gfmt`] is C's
//!   `%g`).
//! - [`server`]: `ratolab serve`, a drop-in CiberRato simulator (receptionist socket, one socket
//!   per client connected to its peer, real-time or exact lock-step cycles, viewers with
//!   controlled rights, timeouts for clients that never answer).
//! - [`client`]: `ratolab connect`, RatoLab's agent as a CiberRato client (retried
//!   registration, newest Measures only).
//! - [`stats`]: the run statistics written at the end of a served run.
//!
//! Only `std::net::UdpSocket` (no async runtime); loopback by default. Never panics on network
//! input. Must not depend on `rato-render`, `rato-wasm` or any GPU crate.

pub mod client;
pub mod codec;
pub mod gfmt;
pub mod server;
pub mod stats;

pub use client::{connect, ConnectConfig, ConnectError, ConnectReport};
pub use server::{ServeConfig, ServeReport, Server};
