//! shipice: ship-ice interaction by explicit finite elements and semi-empirical models.
//!
//! Rooms: `case` (case files), `fe` (explicit FE mode), `reduced` (semi-empirical
//! crushing-bending cycle model), `hull`, `empirical`, `io` (results files), `sweep`
//! (parameter studies), `validate` (validation cases and report), `bench` (throughput harness).
pub mod bench;
pub mod case;
pub mod empirical;
pub mod fe;
pub mod hull;
pub mod io;
pub mod reduced;
pub mod sweep;
pub mod validate;
