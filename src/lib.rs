//! shipice: ship-ice interaction by explicit finite elements and semi-empirical models.
pub mod fe;
