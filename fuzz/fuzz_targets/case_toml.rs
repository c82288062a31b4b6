//! Case loading from arbitrary text: must return Ok or a CaseError, never panic. The first
//! line is also tried as a `--set KEY=VALUE` override on the rest of the text.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let _ = shipice::case::load_str(text, "fuzz.toml", &[]);
    if let Some((set, rest)) = text.split_once('\n') {
        let _ = shipice::case::load_str(rest, "fuzz.toml", &[set.to_string()]);
    }
});
