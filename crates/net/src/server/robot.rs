//! One registered robot client: its dedicated socket (connected to the registered peer), what
//! it sent since the last cycle, its lock-step state, and what is kept once it has left.

use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_session::RunStats;
use rato_types::Actions;

use crate::codec::viewer::RobotStatus;

/// Actions datagrams kept per robot between two cycles.
pub const MAX_PENDING_ACTIONS: usize = 256;

/// What is kept of a robot once it was removed (by a viewer or a timeout): its grid position
/// is free again, its socket closed.
pub struct Departed {
    /// Statistics frozen at the removal.
    pub stats: RunStats,
    /// The last viewer status, `State="Removed"` (its Time follows the run).
    pub status: RobotStatus,
}

/// A robot client.
pub struct RobotClient {
    /// Unique per registration (the inbox source of its socket).
    pub key: u64,
    /// Grid position / simulator robot id.
    pub id: u32,
    /// Registered name.
    pub name: String,
    /// The registration's source: the only sender accepted on its socket.
    pub peer: SocketAddr,
    /// The grid position the registration asked for (0 = first free): with the name and the
    /// peer, what tells a re-sent registration from a new one.
    pub requested: u32,
    /// The dedicated socket; `None` once departed.
    pub socket: Option<UdpSocket>,
    /// Actions received since the last cycle, in arrival order.
    pub pending: Vec<Actions>,
    /// Lock-step: Actions arrived since the Measures of the current Time was first sent
    /// (repeated Time-0 Measures while stopped do not reset it).
    pub ready: bool,
    /// When `ready` became true.
    pub ready_at: Option<Instant>,
    /// Lock-step with a deadline: not waited for any more in the current cycle.
    pub given_up: bool,
    /// Lock-step with a deadline: how long the others may still wait for it.
    pub credit: Duration,
    /// `Time` of the last Measures sent.
    pub last_time: Option<u32>,
    /// Silence is counted from here: its last datagram, the first Measures it has not
    /// answered, or the (re)start of the run, whichever is latest (while running only).
    pub last_heard: Instant,
    /// Set once removed.
    pub departed: Option<Departed>,
    /// Its client's port is closed (a send was refused): the client quit.
    pub gone: bool,
}

impl RobotClient {
    /// A robot just registered.
    pub fn new(key: u64, id: u32, name: &str, peer: SocketAddr, socket: UdpSocket) -> Self {
        Self {
            key,
            id,
            name: name.to_string(),
            peer,
            requested: 0,
            socket: Some(socket),
            pending: Vec::new(),
            ready: false,
            ready_at: None,
            given_up: false,
            credit: Duration::ZERO,
            last_time: None,
            last_heard: Instant::now(),
            departed: None,
            gone: false,
        }
    }

    /// Still registered (not removed).
    pub fn active(&self) -> bool {
        self.departed.is_none()
    }

    /// Queue one Actions; `false` if the per-cycle limit is reached.
    pub fn push(&mut self, actions: Actions) -> bool {
        if self.pending.len() >= MAX_PENDING_ACTIONS {
            return false;
        }
        self.pending.push(actions);
        self.last_heard = Instant::now();
        if !self.ready {
            self.ready = true;
            self.ready_at = Some(self.last_heard);
        }
        true
    }

    /// Send one framed datagram to the peer (errors are the peer's problem: UDP).
    /// A closed port ("connection refused", ICMP port unreachable) marks the robot as gone.
    pub fn send(&mut self, bytes: &[u8]) -> bool {
        match self.socket.as_ref().map(|s| s.send(bytes)) {
            Some(Ok(_)) => true,
            Some(Err(e)) => {
                self.gone |= super::viewers::port_closed(&e);
                false
            }
            None => false,
        }
    }
}
