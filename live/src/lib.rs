//! The real-time runner and teach pendant (`build/live`, docs/live.md): a real FMI 2.0 master
//! of the shipped robot and controller FMUs ([`fmi`]), the closed loop at the controller's
//! 1 ms step ([`closed_loop`]) paced to the wall clock ([`pacing`]) on its own thread
//! ([`runner`]), the pendant's motion logic ([`jog`]), the command to drive torque latency
//! ([`latency`]) and its benchmark over a WebSocket ([`command_bench`]), the page's server and
//! protocol ([`server`], [`protocol`]), the recording of a session ([`recording`]) and the
//! pendant's programs, saved and played ([`program`]).
pub mod cartesian;
pub mod closed_loop;
pub mod command_bench;
pub mod fmi;
pub mod jog;
pub mod latency;
pub mod pacing;
pub mod program;
pub mod protocol;
pub mod recording;
pub mod runner;
pub mod server;
