//! `--slurm`: OUT/sweep.sbatch, a Slurm job array over the cases that are not complete yet.
//! Array task i runs case i (its directory is line i+1 of OUT/cases.txt) with the absolute path
//! of this shipice binary; a failing case leaves failed.txt like the local runner. Resubmitting
//! after `shipice sweep --slurm` again runs only what is still unfinished.

use std::path::Path;

use super::expand::{self, Case};
use super::spec::Spec;
use super::{SweepError, FAILED, LOG};

/// Writes OUT/sweep.sbatch and prints the sbatch and collect commands.
pub fn write(out: &Path, sweep_file: &Path, spec: &Spec, cases: &[Case], jobs: Option<usize>) -> Result<(), SweepError> {
    let abs = |p: &Path| std::path::absolute(p).map_err(|e| SweepError(format!("{}: {e}", p.display())));
    let out = abs(out)?;
    let exe = std::env::current_exe().map_err(|e| SweepError(format!("cannot find the shipice binary: {e}")))?;
    let todo: Vec<usize> = cases.iter().filter(|c| !super::is_complete(&expand::dir(&out, c))).map(|c| c.index).collect();
    let collect = format!("{} sweep {} --out {} --collect", quote(&exe), quote(&abs(sweep_file)?), quote(&out));
    if todo.is_empty() {
        println!("sweep: all {} cases completed; nothing to submit\ncollect: {collect}", cases.len());
        return Ok(());
    }
    let limit = jobs.map(|n| format!("%{}", n.max(1))).unwrap_or_default();
    let o = &spec.slurm;
    let mut head = vec![
        format!("--job-name=shipice-sweep-{}", sweep_file.file_stem().map_or("sweep".into(), |s| s.to_string_lossy())),
        format!("--array={}{limit}", ranges(&todo)),
        format!("--output={}/slurm-%A_%a.out", out.display()),
        "--ntasks=1".into(),
    ];
    let opts = [("partition", &o.partition), ("time", &o.time), ("mem", &o.mem), ("account", &o.account)];
    head.extend(opts.iter().filter_map(|(k, v)| v.as_ref().map(|v| format!("--{k}={v}"))));
    head.extend(o.cpus_per_task.map(|n| format!("--cpus-per-task={n}")));
    let mut script = String::from("#!/bin/bash\n");
    for h in &head {
        script += &format!("#SBATCH {h}\n");
    }
    script += &format!(
        r#"# Written by `shipice sweep --slurm` from {sweep}: task i runs case i.
set -u
OUT={out}
SHIPICE={exe}
dir="$OUT/$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$OUT/cases.txt")"
rm -f "$dir/{FAILED}"
"$SHIPICE" run "$dir/case.toml" --out "$dir" --quiet >"$dir/{LOG}" 2>&1
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "exit status $rc (Slurm job ${{SLURM_ARRAY_JOB_ID:-?}}_${{SLURM_ARRAY_TASK_ID}}): $(grep -v '^\s*$' "$dir/{LOG}" | tail -n 1)" >"$dir/{FAILED}"
fi
exit "$rc"
"#,
        sweep = spec.source_name,
        out = quote(&out),
        exe = quote(&exe),
    );
    let file = out.join("sweep.sbatch");
    expand::write_text(&file, &script)?;
    println!(
        "sweep: {} of {} cases to run; wrote {}\nsubmit:  sbatch {}\ncollect: {collect}",
        todo.len(),
        cases.len(),
        file.display(),
        quote(&file)
    );
    Ok(())
}

/// `0-3,5,7-8` for sorted indices.
fn ranges(ids: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < ids.len() {
        let mut j = i;
        while j + 1 < ids.len() && ids[j + 1] == ids[j] + 1 {
            j += 1;
        }
        parts.push(if i == j { ids[i].to_string() } else { format!("{}-{}", ids[i], ids[j]) });
        i = j + 1;
    }
    parts.join(",")
}

/// A path for bash, in single quotes when it holds anything but plain path characters.
fn quote(p: &Path) -> String {
    let s = p.display().to_string();
    if s.chars().all(|c| c.is_ascii_alphanumeric() || "/._-+=".contains(c)) {
        s
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_ranges_and_quoting() {
        assert_eq!(ranges(&[0, 1, 2, 3, 5, 7, 8]), "0-3,5,7-8");
        assert_eq!(ranges(&[4]), "4");
        assert_eq!(quote(Path::new("/a/b_c.toml")), "/a/b_c.toml");
        assert_eq!(quote(Path::new("/a b/it's")), "'/a b/it'\\''s'");
    }
}
