//! OBJ hull import from arbitrary bytes: Ok or a HullError, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = shipice::hull::parse_obj(data, "fuzz.obj");
});
