//! The simulation thread and the window's handle on it. The thread owns
//! the analysis (`worker`), answers [`Command`]s over a channel, and sends
//! [`Frame`]s over a bounded channel; the window takes the newest frame
//! each redraw. Neither side waits on the other: a full frame channel
//! drops the frame, the thread never blocks on it.

mod protocol;
mod worker;

pub use protocol::{Command, Comparisons, DEFAULT_SLOW_MOTION, Event, Frame, SHOWN_AT_START};

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, Sender};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::scenario::Scenario;
use worker::Worker;

/// The window's end of the channels.
pub struct Simulation {
    commands: Sender<(Command, Instant)>,
    frames: Receiver<Frame>,
    events: Receiver<Event>,
    thread: Option<JoinHandle<()>>,
    /// How many frames the thread has dropped on a full queue.
    dropped: Arc<AtomicU64>,
}

impl Simulation {
    /// Starts the thread on `scenario`; `wake` is called (from the thread,
    /// or for a note from rayon's pool) whenever there is a new frame or
    /// event, to ask for a repaint.
    pub fn spawn(
        scenario: Scenario,
        wake: impl Fn() + Send + Sync + 'static,
    ) -> std::io::Result<Simulation> {
        let (command_tx, command_rx) = mpsc::channel();
        // Two frames in flight at most: a slow window drops, never stalls, the thread.
        let (frame_tx, frame_rx) = mpsc::sync_channel(2);
        let (event_tx, event_rx) = mpsc::channel();
        let worker = Worker::new(command_rx, frame_tx, event_tx, Arc::new(wake));
        let dropped = Arc::clone(&worker.dropped);
        let thread = std::thread::Builder::new()
            .name("stepbeam simulation".into())
            .spawn(move || worker.run(scenario))?;
        Ok(Simulation {
            commands: command_tx,
            frames: frame_rx,
            events: event_rx,
            thread: Some(thread),
            dropped,
        })
    }

    pub fn send(&self, command: Command) {
        // A send fails only once the thread has ended; nothing to do then.
        let _ = self.commands.send((command, Instant::now()));
    }

    /// The newest frame, if any arrived since the last call.
    pub fn latest_frame(&self) -> Option<Frame> {
        self.frames.try_iter().last()
    }

    /// How many frames the thread has dropped because the window had not
    /// taken the ones before (the queue holds two).
    pub fn frames_dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }

    pub fn events(&self) -> Vec<Event> {
        self.events.try_iter().collect()
    }

    /// Waits (for tests) for a frame matching `accept`.
    pub fn wait_for_frame(
        &self,
        timeout: Duration,
        accept: impl Fn(&Frame) -> bool,
    ) -> Option<Frame> {
        let deadline = Instant::now() + timeout;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.frames.recv_timeout(left) {
                Ok(frame) if accept(&frame) => return Some(frame),
                Ok(_) => {}
                Err(_) => return None,
            }
        }
        None
    }

    /// Waits (for tests) for an event matching `accept`.
    pub fn wait_for_event(
        &self,
        timeout: Duration,
        mut accept: impl FnMut(&Event) -> bool,
    ) -> Option<Event> {
        let deadline = Instant::now() + timeout;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.events.recv_timeout(left) {
                Ok(event) if accept(&event) => return Some(event),
                Ok(_) => {}
                Err(_) => return None,
            }
        }
        None
    }
}

impl Drop for Simulation {
    fn drop(&mut self) {
        self.send(Command::Quit);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}
