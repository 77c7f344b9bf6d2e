//! The registered viewers: their sockets (connected to the registered peer), who may control
//! the run, and the timeout of viewers that never speak.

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
            let _ = v.socket.send(bytes);
        }
    }

    /// Drop the viewers that never spoke within the timeout (their slot is free again).
    pub fn expire(&mut self, inbox: &mut Inbox, log: &mut Log) {
        let Some(limit) = self.timeout else {
            return;
        };
        let now = Instant::now();
        let (gone, kept): (Vec<_>, Vec<_>) = std::mem::take(&mut self.list)
            .into_iter()
            .partition(|v| !v.heard && now.duration_since(v.registered_at) >= limit);
        self.list = kept;
        for v in gone {
            self.timed_out += 1;
            inbox.unwatch(Source::Viewer(v.key));
            log.info(format!(
                "viewer at {} sent nothing for {:.1} s: dropped (--viewer-timeout)",
                v.peer,
                limit.as_secs_f64()
            ));
        }
    }
}
