//! Reduced (semi-empirical) mode: the crushing-bending cycle model of Su (2011, seed 000) in
//! 3 or 6 DOF after Tan et al. (2013, seed 001; 2014, seed 003); models.md section 2. The
//! step reads top to bottom in `simulation::Simulation::step`.
//!
//! Rooms: `geometry` (plane vectors, pose), `hull_line` (the waterline as the model sees it),
//! `edge` (the ice edge and its cracks), `edge_bounds` (boxes that let the contact search skip
//! the far edge), `near_hull` (the edge segments that can reach the hull line over several
//! steps), `contact` (zones, crushed area, forces), `bending`
//! (failure load and crack radius), `beam` (the dynamic beam behind the rate-dependent
//! criterion), `ship` (the rigid-body equations), `simulation` (the step), `setup` (from a
//! case), `run` (the driver and output).

pub mod beam;
pub mod bending;
pub mod contact;
pub mod edge;
pub mod edge_bounds;
pub mod geometry;
pub mod hull_line;
pub mod near_hull;
pub mod run;
pub mod setup;
pub mod ship;
pub mod simulation;
