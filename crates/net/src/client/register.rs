//! Registration on the receptionist port, retried until a deadline.
//!
//! The official simulator may take 15 s or more to answer its first registration (it builds
//! its path graph), and a server started after the client does not exist yet: the datagram is
//! re-sent at growing intervals (0.5 s, 1 s, 2 s, then every 4 s) until a Reply or the
//! connect timeout. `ratolab serve` answers a repeated registration from the same address with
//! the same Reply; the official simulator refuses it for a taken position (the first Reply,
//! Ok, has already arrived then) but registers another robot for `Id="0"`.

use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_types::SimParams;

use super::{is_timeout, ConnectConfig, ConnectError};
use crate::codec::reply::{parse_reply, Reply};
use crate::codec::{unframe, RECV_BUFFER};

/// Longest interval between two registration attempts.
const MAX_RESEND: Duration = Duration::from_secs(4);
/// How often the "waiting" line is printed.
const REPORT_EVERY: Duration = Duration::from_secs(5);

/// Send the registration until a Reply arrives; the Reply's source is the robot's port.
pub fn register(
    socket: &UdpSocket,
    registration: &[u8],
    config: &ConnectConfig,
) -> Result<(SimParams, SocketAddr), ConnectError> {
    let mut buf = vec![0u8; RECV_BUFFER];
    socket.set_read_timeout(Some(Duration::from_millis(50)))?;
    let t0 = Instant::now();
    let give_up = t0 + config.connect_timeout;
    let mut interval = config.reply_timeout.max(Duration::from_millis(10));
    let mut next_report = t0 + REPORT_EVERY;
    let mut attempts = 0u32;
    loop {
        socket.send_to(registration, config.server)?;
        attempts += 1;
        let resend = (Instant::now() + interval).min(give_up);
        while Instant::now() < resend {
            if config.verbose && Instant::now() >= next_report {
                next_report += REPORT_EVERY;
                eprintln!(
                    "connect: waiting for the simulator at {} ({:.0} s, {attempts} \
                     registration(s) sent; giving up after {:.0} s, --connect-timeout)",
                    config.server,
                    t0.elapsed().as_secs_f64(),
                    config.connect_timeout.as_secs_f64()
                );
            }
            let (n, from) = match socket.recv_from(&mut buf) {
                Ok(x) => x,
                Err(e) if is_timeout(&e) => continue,
                // ICMP "connection refused" from a server not yet listening: retry.
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                Err(e) => return Err(e.into()),
            };
            if from.ip() != config.server.ip() {
                continue;
            }
            match unframe(&buf[..n], RECV_BUFFER).and_then(|t| parse_reply(&t)) {
                Ok(Reply::Ok(params, _)) => return Ok((*params, from)),
                Ok(Reply::Refused) => return Err(ConnectError::Refused),
                Err(_) => continue, // e.g. a Measures racing the Reply: keep waiting
            }
        }
        if Instant::now() >= give_up {
            return Err(ConnectError::NoReply(config.server, config.connect_timeout));
        }
        interval = (interval * 2).min(MAX_RESEND);
    }
}
