//! Reading the robot's socket the way CiberRato clients do: wait for a Measures, then drain
//! whatever else is already queued and keep only the newest one (highest `Time`, the later
//! arrival on a tie, e.g. the same Time with Start now on). Older Times the agent has not seen
//! are stale: dropped and counted; repeats (the Time-0 Measures while stopped) are dropped
//! without counting.

use std::net::UdpSocket;
use std::time::Duration;

use rato_types::Measures;

use super::{is_timeout, ConnectReport};
use crate::codec::measures::parse_measures;
use crate::codec::{unframe, RECV_BUFFER};

/// How long one blocking read waits before the caller re-checks its idle timeout.
const POLL: Duration = Duration::from_millis(100);

/// The newest-Measures reader of a connected socket.
pub struct Newest<'a> {
    socket: &'a UdpSocket,
    buf: Vec<u8>,
    /// The simulator's port is closed (ICMP port unreachable on the connected socket).
    pub closed: bool,
}

impl<'a> Newest<'a> {
    /// A reader on `socket` (connected to the robot's simulator port).
    pub fn new(socket: &'a UdpSocket) -> std::io::Result<Self> {
        socket.set_read_timeout(Some(POLL))?;
        Ok(Self {
            socket,
            buf: vec![0u8; RECV_BUFFER],
            closed: false,
        })
    }

    /// The newest Measures available within one poll interval, `None` if none came. Counts
    /// every Measures read, the stale ones dropped (a Time older than the newest that the
    /// agent was not `given` yet) and unparsable datagrams.
    pub fn next(
        &mut self,
        given: Option<u32>,
        report: &mut ConnectReport,
    ) -> std::io::Result<Option<Measures>> {
        let mut newest = match self.read_one(report)? {
            Some(m) => m,
            None => return Ok(None),
        };
        let mut dropped = Vec::new();
        self.socket.set_nonblocking(true)?;
        let drained = loop {
            match self.read_one(report) {
                Ok(Some(m)) if m.time >= newest.time => {
                    dropped.push(std::mem::replace(&mut newest, m).time)
                }
                Ok(Some(m)) => dropped.push(m.time),
                Ok(None) => break Ok(()),
                Err(e) => break Err(e),
            }
        };
        self.socket.set_nonblocking(false)?;
        drained?;
        report.stale_dropped += dropped
            .iter()
            .filter(|&&t| t < newest.time && Some(t) != given)
            .count() as u64;
        Ok(Some(newest))
    }

    /// One Measures, skipping unparsable datagrams; `None` when nothing is there (at once in
    /// non-blocking mode, after the poll interval otherwise).
    fn read_one(&mut self, report: &mut ConnectReport) -> std::io::Result<Option<Measures>> {
        loop {
            let n = match self.socket.recv(&mut self.buf) {
                Ok(n) => n,
                Err(e) if is_timeout(&e) => return Ok(None),
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => {
                    self.closed = true;
                    return Ok(None);
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            match unframe(&self.buf[..n], RECV_BUFFER).and_then(|t| parse_measures(&t)) {
                Ok(m) => {
                    report.measures += 1;
                    return Ok(Some(m));
                }
                Err(_) => report.ignored += 1,
            }
        }
    }
}
