//! STL hull import (ASCII and binary) from arbitrary bytes: Ok or a HullError, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = shipice::hull::parse_stl(data, "fuzz.stl");
});
