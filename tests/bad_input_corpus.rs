//! Bad-input corpus (issue 7; DEVELOPERS.md "Bad input"): every case file in tests/bad_input/
//! is malformed in one way (TOML syntax, wrong types, unknown keys and tables, out-of-range
//! values, strengths or moduli given in MPa/kPa/GPa where Pa are expected, missing or unusable
//! hull files: wrong extension, a hole, inward normals). `shipice check FILE` must exit non-zero
//! with a message that contains every substring of the file's first line
//! `# expect: a | b @ line N`, names the file and that line (`FILE.toml:N`), and never panics.

use std::process::Command;

#[test]
fn every_malformed_case_is_rejected_with_key_file_and_line() {
    let dir = std::path::Path::new("tests/bad_input");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    assert!(files.len() >= 30, "the corpus has only {} case files", files.len());
    let mut failures = vec![];
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let spec = text.lines().next().and_then(|l| l.strip_prefix("# expect: ")).expect("first line: # expect: ...");
        let (subs, line) = spec.split_once(" @ line ").expect("`@ line N` in the expect line");
        let o = Command::new(env!("CARGO_BIN_EXE_shipice")).args(["check", file.to_str().unwrap()]).output().unwrap();
        let msg = String::from_utf8_lossy(&o.stderr).to_string();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        let located = format!("{name}:{line}");
        let missing: Vec<&str> = subs.split(" | ").filter(|s| !msg.contains(s)).collect();
        if o.status.success() || msg.contains("panicked") || !missing.is_empty() || !msg.contains(&located) {
            failures.push(format!("{name}: exit {:?}, missing {missing:?} or `{located}` in: {msg}", o.status.code()));
        }
    }
    assert!(failures.is_empty(), "{} of {} files:\n{}", failures.len(), files.len(), failures.join("\n"));
}
