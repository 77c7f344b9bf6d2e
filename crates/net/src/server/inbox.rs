//! Socket reader threads feeding one bounded channel, so the cycle driver can wait on every
//! socket at once (`recv_timeout`) without an async runtime.
//!
//! Memory stays bounded: each queued packet holds at most the protocol's datagram limit
//! (longer ones are reduced to their length), the channel holds at most [`INBOX_CAPACITY`]
//! packets (a flooding sender then blocks its reader thread and the kernel drops the rest).

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

/// Packets the channel holds before reader threads block.
pub const INBOX_CAPACITY: usize = 4096;
/// How often a reader thread checks the stop flag.
const POLL: Duration = Duration::from_millis(50);

/// Which socket a packet came in on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The well-known registration port.
    Reception,
    /// The dedicated socket of the robot client with this key (unique per registration, so
    /// a late datagram to a removed robot's socket never reaches a newcomer at its position).
    Robot(u64),
    /// The dedicated socket of the viewer client with this key.
    Viewer(u64),
}

/// What a datagram held.
#[derive(Debug)]
pub enum Payload {
    /// The bytes, within the limit of that socket.
    Bytes(Vec<u8>),
    /// Longer than the limit: only its length is kept.
    Oversized(usize),
    /// Not a datagram: the connected peer's port is closed (ICMP port unreachable).
    PeerGone,
}

/// One received datagram.
#[derive(Debug)]
pub struct Packet {
    /// The socket it arrived on.
    pub source: Source,
    /// The sender.
    pub from: SocketAddr,
    /// Its content.
    pub payload: Payload,
}

/// The receiving end and the reader threads.
pub struct Inbox {
    tx: SyncSender<Packet>,
    /// Packets from every socket, in arrival order per socket.
    pub rx: Receiver<Packet>,
    stop: Arc<AtomicBool>,
    threads: Vec<Reader>,
}

/// One reader thread and its own stop flag.
struct Reader {
    source: Source,
    stop: Arc<AtomicBool>,
    handle: JoinHandle<()>,
}

impl Inbox {
    /// An inbox with no sockets yet.
    pub fn new() -> Self {
        let (tx, rx) = sync_channel(INBOX_CAPACITY);
        Self {
            tx,
            rx,
            stop: Arc::new(AtomicBool::new(false)),
            threads: Vec::new(),
        }
    }

    /// Start a reader thread for `socket` (a clone is kept by the caller for sending).
    /// Datagrams longer than `limit` bytes arrive as [`Payload::Oversized`].
    pub fn watch(
        &mut self,
        socket: &UdpSocket,
        source: Source,
        limit: usize,
    ) -> std::io::Result<()> {
        self.reap();
        let sock = socket.try_clone()?;
        sock.set_read_timeout(Some(POLL))?;
        let tx = self.tx.clone();
        let all = Arc::clone(&self.stop);
        let stop = Arc::new(AtomicBool::new(false));
        let mine = Arc::clone(&stop);
        let handle = std::thread::Builder::new()
            .name(format!("rato-net-{source:?}"))
            .spawn(move || read_loop(&sock, source, limit, &tx, &all, &mine))?;
        self.threads.push(Reader {
            source,
            stop,
            handle,
        });
        Ok(())
    }

    /// Stop reading `source` (its thread ends within 50 ms and drops its socket clone).
    pub fn unwatch(&mut self, source: Source) {
        for r in self.threads.iter().filter(|r| r.source == source) {
            r.stop.store(true, Ordering::SeqCst);
        }
        self.reap();
    }

    /// Join the reader threads that have ended.
    fn reap(&mut self) {
        let (done, live): (Vec<Reader>, Vec<Reader>) = std::mem::take(&mut self.threads)
            .into_iter()
            .partition(|r| r.handle.is_finished());
        self.threads = live;
        for r in done {
            let _ = r.handle.join();
        }
    }

    /// Stop and join every reader thread.
    pub fn shutdown(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        // Drain so blocked senders can observe the flag.
        while self.rx.try_recv().is_ok() {}
        for t in self.threads.drain(..) {
            while !t.handle.is_finished() {
                while self.rx.try_recv().is_ok() {}
                std::thread::sleep(Duration::from_millis(5));
            }
            let _ = t.handle.join();
        }
    }
}

impl Default for Inbox {
    fn default() -> Self {
        Self::new()
    }
}

impl Drop for Inbox {
    fn drop(&mut self) {
        self.shutdown();
    }
}

fn read_loop(
    sock: &UdpSocket,
    source: Source,
    limit: usize,
    tx: &SyncSender<Packet>,
    all: &AtomicBool,
    mine: &AtomicBool,
) {
    let stopped = || all.load(Ordering::SeqCst) || mine.load(Ordering::SeqCst);
    let mut buf = vec![0u8; crate::codec::RECV_BUFFER];
    while !stopped() {
        match sock.recv_from(&mut buf) {
            Ok((n, from)) => {
                let payload = if n > limit {
                    Payload::Oversized(n)
                } else {
                    Payload::Bytes(buf[..n].to_vec())
                };
                let mut packet = Packet {
                    source,
                    from,
                    payload,
                };
                // Blocking send with a stop check: a full channel throttles this socket only.
                loop {
                    match tx.try_send(packet) {
                        Ok(()) => break,
                        Err(std::sync::mpsc::TrySendError::Full(p)) => {
                            if stopped() {
                                return;
                            }
                            packet = p;
                            std::thread::sleep(Duration::from_millis(1));
                        }
                        Err(std::sync::mpsc::TrySendError::Disconnected(_)) => return,
                    }
                }
            }
            Err(e)
                if e.kind() == std::io::ErrorKind::WouldBlock
                    || e.kind() == std::io::ErrorKind::TimedOut
                    || e.kind() == std::io::ErrorKind::Interrupted => {}
            // ICMP port unreachable on a connected socket: the client quit.
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => {
                if let Ok(from) = sock.peer_addr() {
                    let _ = tx.try_send(Packet {
                        source,
                        from,
                        payload: Payload::PeerGone,
                    });
                }
                std::thread::sleep(Duration::from_millis(1));
            }
            // Other errors: keep reading.
            Err(_) => std::thread::sleep(Duration::from_millis(1)),
        }
    }
}
