//! Explicit finite-element mode: a Lagrangian ice body of one-point 8-node bricks.
pub mod checkpoint;
pub mod contact;
pub mod element;
pub mod energy;
pub mod hex8;
pub mod material;
pub mod mesh;
pub mod model;
pub mod solver;
pub mod water;
pub mod pressure_area;
pub mod recorder;
pub mod rigid;
pub mod run;
pub mod scenario;
pub mod self_contact;
pub mod separation;
