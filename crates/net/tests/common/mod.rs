//! Test helpers: a server on a free loopback port in a thread, and a raw UDP client that
//! checks the trailing NUL of everything the server sends. The client deliberately does not
//! use `rato_net::codec`: it checks the wire text by itself.
#![allow(dead_code)]

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use rato_net::server::{ServeConfig, ServeReport, Server};
use rato_sim::format::Maze;

/// A server running in a thread.
pub struct Running {
    pub addr: SocketAddr,
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<ServeReport>>,
}

impl Running {
    /// A server on a free loopback port (`NET_VERBOSE=1` shows its log).
    pub fn start(maze: &Maze, seed: u64, config: ServeConfig) -> Running {
        Self::start_on(0, maze, seed, config)
    }

    /// A server on loopback port `port`.
    pub fn start_on(port: u16, maze: &Maze, seed: u64, config: ServeConfig) -> Running {
        let server = Server::bind(
            maze,
            seed,
            ServeConfig {
                port,
                verbose: std::env::var_os("NET_VERBOSE").is_some(),
                ..config
            },
        )
        .expect("bind a loopback port");
        let addr = server.local_addr().expect("local addr");
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let handle = std::thread::spawn(move || server.run(Some(flag)));
        Running {
            addr,
            stop,
            handle: Some(handle),
        }
    }

    /// Wait (bounded) for the server to end by itself.
    pub fn join(mut self, limit: Duration) -> ServeReport {
        let handle = self.handle.take().expect("not joined yet");
        let t0 = Instant::now();
        while !handle.is_finished() && t0.elapsed() < limit {
            std::thread::sleep(Duration::from_millis(10));
        }
        self.stop.store(true, Ordering::SeqCst);
        handle.join().expect("server thread")
    }

    /// Stop the server now.
    pub fn stop(self) -> ServeReport {
        self.stop.store(true, Ordering::SeqCst);
        self.join(Duration::from_secs(5))
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// A raw UDP client.
pub struct Raw {
    pub sock: UdpSocket,
}

impl Raw {
    pub fn new() -> Raw {
        let sock = UdpSocket::bind("127.0.0.1:0").expect("bind client");
        sock.set_read_timeout(Some(Duration::from_millis(20)))
            .expect("timeout");
        Raw { sock }
    }

    pub fn send(&self, to: SocketAddr, text: &str) {
        self.sock.send_to(text.as_bytes(), to).expect("send");
    }

    pub fn send_bytes(&self, to: SocketAddr, bytes: &[u8]) {
        let _ = self.sock.send_to(bytes, to);
    }

    /// Next datagram within `limit`, as text without its NUL; panics if the datagram does not
    /// end with exactly one NUL (spec §8.1).
    pub fn recv(&self, limit: Duration) -> Option<(String, SocketAddr)> {
        let mut buf = vec![0u8; 65536];
        let t0 = Instant::now();
        while t0.elapsed() < limit {
            match self.sock.recv_from(&mut buf) {
                Ok((n, from)) => {
                    assert!(n >= 1 && buf[n - 1] == 0, "datagram must end with a NUL");
                    assert!(!buf[..n - 1].contains(&0), "only one NUL, at the end");
                    let text = String::from_utf8(buf[..n - 1].to_vec()).expect("UTF-8");
                    return Some((text, from));
                }
                Err(_) => continue,
            }
        }
        None
    }

    /// Next datagram whose text starts with `prefix` (others are skipped), within `limit`.
    pub fn recv_starting(&self, prefix: &str, limit: Duration) -> Option<(String, SocketAddr)> {
        let t0 = Instant::now();
        while t0.elapsed() < limit {
            if let Some((t, from)) = self.recv(limit.saturating_sub(t0.elapsed())) {
                if t.starts_with(prefix) {
                    return Some((t, from));
                }
            }
        }
        None
    }
}

/// Register a raw robot named `name` at grid position `id`; returns it and its port.
pub fn robot(server: SocketAddr, name: &str, id: u32) -> (Raw, SocketAddr) {
    let raw = Raw::new();
    raw.send(server, &format!("<Robot Name=\"{name}\" Id=\"{id}\"/>"));
    let (reply, port) = raw
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("reply");
    assert!(reply.starts_with("<Reply Status=\"Ok\""), "{reply}");
    (raw, port)
}

/// Register a raw viewer; returns it and its port.
pub fn viewer(server: SocketAddr) -> (Raw, SocketAddr) {
    let raw = Raw::new();
    raw.send(server, "<View/>");
    let (_, port) = raw
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("viewer reply");
    (raw, port)
}

/// Actions that keep a robot still.
pub const STILL: &str = "<Actions LeftMotor=\"0\" RightMotor=\"0\"/>";

/// Value of attribute `name` in the first element of `text` that has it.
pub fn attr<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    let key = format!("{name}=\"");
    let mut from = 0;
    while let Some(pos) = text[from..].find(&key) {
        let at = from + pos;
        if text[..at].ends_with([' ', '\t', '\n']) {
            let start = at + key.len();
            let end = text[start..].find('"')? + start;
            return Some(&text[start..end]);
        }
        from = at + key.len();
    }
    None
}

/// The `Time` of a Measures text.
pub fn time_of(measures: &str) -> u32 {
    attr(measures, "Time")
        .and_then(|t| t.parse().ok())
        .expect("Measures Time")
}

/// A decimal as C `%g` prints a value rounded to 0.1 (no trailing zeros, no exponent here).
pub fn is_tenths(v: &str) -> bool {
    let v = v.strip_prefix('-').unwrap_or(v);
    let (int, frac) = v.split_once('.').unwrap_or((v, ""));
    !int.is_empty()
        && int.bytes().all(|b| b.is_ascii_digit())
        && (int == "0" || !int.starts_with('0'))
        && (frac.is_empty()
            || (frac.len() == 1 && frac != "0" && frac.bytes().all(|b| b.is_ascii_digit())))
}

/// An integer as `%g` / `%d` print it.
pub fn is_int(v: &str) -> bool {
    let d = v.strip_prefix('-').unwrap_or(v);
    !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()) && (d == "0" || !d.starts_with('0'))
}

/// Check a Measures text line by line against spec §8.4 for the default parameters (compass
/// on, GPS / beacon / score off): returns the IR values and the Say messages heard.
pub fn check_measures(text: &str) -> (Vec<String>, Vec<(String, String)>) {
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(
        text.ends_with("</Measures>\n"),
        "ends with </Measures>\\n: {text:?}"
    );
    let time = lines[0]
        .strip_prefix("<Measures Time=\"")
        .and_then(|r| r.strip_suffix("\">"));
    assert!(time.is_some_and(is_int), "line 1: {:?}", lines[0]);
    let sensors = lines[1];
    assert!(
        sensors.starts_with("\t<Sensors Collision=\""),
        "line 2: {sensors:?}"
    );
    let c = attr(sensors, "Collision").expect("Collision");
    assert!(c == "Yes" || c == "No");
    assert!(
        attr(sensors, "Compass").is_some_and(is_int),
        "Compass: {sensors:?}"
    );
    assert!(
        attr(sensors, "Ground").is_some_and(is_int),
        "Ground: {sensors:?}"
    );
    let order: Vec<usize> = ["Collision=", "Compass=", "Ground="]
        .iter()
        .map(|k| sensors.find(k).expect("attribute"))
        .collect();
    assert!(
        order.windows(2).all(|w| w[0] < w[1]),
        "attribute order: {sensors:?}"
    );
    assert!(sensors.ends_with("\">"));
    let mut ir = Vec::new();
    let mut messages = Vec::new();
    let mut i = 2;
    for id in 0..4 {
        let l = lines[i];
        let prefix = format!("\t\t<IRSensor Id=\"{id}\" Value=\"");
        let v = l.strip_prefix(&prefix).and_then(|r| r.strip_suffix("\"/>"));
        assert!(v.is_some_and(is_tenths), "IR line {id}: {l:?}");
        ir.push(v.unwrap_or_default().to_string());
        i += 1;
    }
    while lines[i].starts_with("\t\t<Message From=\"") {
        let l = lines[i];
        let from = attr(l, "From").expect("From").to_string();
        let body = l
            .split_once("\"><![CDATA[")
            .and_then(|(_, r)| r.strip_suffix("]]></Message>"))
            .expect("CDATA message");
        messages.push((from, body.to_string()));
        i += 1;
    }
    assert_eq!(lines[i], "\t</Sensors>");
    let leds = lines[i + 1];
    assert!(
        leds.starts_with("\t<Leds EndLed=\"") && leds.ends_with("\"/>"),
        "{leds:?}"
    );
    for k in ["EndLed", "ReturningLed", "VisitingLed"] {
        let v = attr(leds, k).expect("LED");
        assert!(v == "On" || v == "Off");
    }
    let buttons = lines[i + 2];
    assert!(
        buttons.starts_with("\t<Buttons Start=\"") && buttons.ends_with("\"/>"),
        "{buttons:?}"
    );
    assert_eq!(lines[i + 3], "</Measures>");
    assert_eq!(lines.len(), i + 5);
    (ir, messages)
}
