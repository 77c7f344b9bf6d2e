//! The registered viewers: their sockets (connected to the registered peer), who may control
//! the run, and the timeout of viewers that never speak.

use std::cell::Cell;
use std::net::{IpAddr, SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_sim::world::Simulator;

use super::control::ViewerControl;
use super::inbox::{Inbox, Source};
use super::log::Log;
use crate::codec::reply::write_reply_ok;
use crate::codec::viewer::{write_grid, write_lab, ViewerCommand};
use crate::codec::{frame, MAX_VIEWER_DATAGRAM};

struct ViewerClient {
    key: u64,
    socket: UdpSocket,
    peer: SocketAddr,
    registered_at: Instant,
    /// Sent at least one valid command.
    heard: bool,
    /// A send failed with "connection refused" (ICMP port unreachable): the viewer quit.
    gone: Cell<bool>,
}

/// Whether a send error means the peer's port is closed.
pub fn port_closed(e: &std::io::Error) -> bool {
    e.kind() == std::io::ErrorKind::ConnectionRefused
}

/// Every registered viewer.
pub struct Viewers {
    bind: IpAddr,
    max: usize,
    control: ViewerControl,
    timeout: Option<Duration>,
    list: Vec<ViewerClient>,
    /// Viewers dropped because they never spoke.
    pub timed_out: u64,
    /// Start / Stop / removal commands ignored for lack of control.
    pub refused_commands: u64,
}

impl Viewers {
    pub fn new(
        bind: IpAddr,
        max: usize,
        control: ViewerControl,
        timeout: Option<Duration>,
    ) -> Self {
        Self {
            bind,
            max,
            control,
            timeout,
            list: Vec::new(),
            timed_out: 0,
            refused_commands: 0,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// Register a viewer at `peer` (a repeated `View` from a registered peer gets its Reply
    /// again); its socket is connected to `peer`.
    pub fn add(
        &mut self,
        key: u64,
        sim: &Simulator,
        peer: SocketAddr,
        inbox: &mut Inbox,
        log: &mut Log,
    ) {
        let reply = frame(&write_reply_ok(sim.params(), sim.lab().beacons.len()));
        if let Some(v) = self.list.iter().find(|v| v.peer == peer) {
            let _ = v.socket.send(&reply);
            return;
        }
        if self.list.len() >= self.max {
            return log.ignore(Source::Reception, peer, "viewer limit reached");
        }
        let opened = UdpSocket::bind(SocketAddr::new(self.bind, 0)).and_then(|socket| {
            socket.connect(peer)?;
            inbox.watch(&socket, Source::Viewer(key), MAX_VIEWER_DATAGRAM)?;
            socket.send(&reply)?;
            Ok(socket)
        });
        match opened {
            Ok(socket) => {
                let first = self.list.is_empty();
                self.list.push(ViewerClient {
                    key,
                    socket,
                    peer,
                    registered_at: Instant::now(),
                    heard: false,
                    gone: Cell::new(false),
                });
                let may = self.control.allows(peer, first);
                log.info(format!(
                    "viewer registered from {peer}{}",
                    if may {
                        " (has control)"
                    } else {
                        " (watch only)"
                    }
                ));
            }
            Err(e) => {
                inbox.unwatch(Source::Viewer(key));
                log.info(format!(
                    "cannot open a socket for the viewer at {peer}: {e}"
                ));
            }
        }
    }

    /// The peer of viewer `key`, if registered.
    pub fn peer(&self, key: u64) -> Option<SocketAddr> {
        self.list.iter().find(|v| v.key == key).map(|v| v.peer)
    }

    /// A command arrived from viewer `key`: it has spoken.
    pub fn heard(&mut self, key: u64) {
        if let Some(v) = self.list.iter_mut().find(|v| v.key == key) {
            v.heard = true;
        }
    }

    /// Viewer `key`'s port is closed: it is dropped at the next [`Viewers::expire`].
    pub fn gone(&self, key: u64) {
        if let Some(v) = self.list.iter().find(|v| v.key == key) {
            v.gone.set(true);
        }
    }

    /// Whether viewer `key` may Start, Stop or remove robots.
    pub fn may_control(&self, key: u64) -> bool {
        let first = self.list.first().map(|v| v.key) == Some(key);
        self.list
            .iter()
            .find(|v| v.key == key)
            .is_some_and(|v| self.control.allows(v.peer, first))
    }

    /// Answer LabReq / GridReq of viewer `key`.
    pub fn answer(&self, key: u64, cmd: &ViewerCommand, sim: &Simulator) {
        let Some(v) = self.list.iter().find(|v| v.key == key) else {
            return;
        };
        let text = match cmd {
            ViewerCommand::LabReq => write_lab(sim.lab()),
            ViewerCommand::GridReq => write_grid(sim.grid()),
            _ => return,
        };
        let _ = v.socket.send(&frame(&text));
    }

    /// Send one datagram to every viewer.
    pub fn broadcast(&self, bytes: &[u8]) {
        for v in &self.list {
            if let Err(e) = v.socket.send(bytes) {
                if port_closed(&e) {
                    v.gone.set(true);
                }
            }
        }
    }

    /// Drop the viewers that never spoke within the timeout and those whose port closed (a
    /// Viewer that quit; a new one can take its slot and, with `first`, its control).
    pub fn expire(&mut self, inbox: &mut Inbox, log: &mut Log) {
        let now = Instant::now();
        let silent = |v: &ViewerClient| {
            self.timeout
                .is_some_and(|limit| !v.heard && now.duration_since(v.registered_at) >= limit)
        };
        let (dropped, kept): (Vec<_>, Vec<_>) = std::mem::take(&mut self.list)
            .into_iter()
            .partition(|v| v.gone.get() || silent(v));
        self.list = kept;
        for v in dropped {
            inbox.unwatch(Source::Viewer(v.key));
            if v.gone.get() {
                log.info(format!(
                    "viewer at {} quit (its port is closed): dropped",
                    v.peer
                ));
            } else {
                self.timed_out += 1;
                log.info(format!(
                    "viewer at {} sent nothing for {:.1} s: dropped (--viewer-timeout)",
                    v.peer,
                    self.timeout.unwrap_or_default().as_secs_f64()
                ));
            }
        }
    }
}
