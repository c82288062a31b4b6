//! The validation cases: each runs its case files in the requested modes and returns its
//! tables. Reference data live beside the case files (`validation/NAME/`).

use std::path::Path;

use super::report::{Cell, Table};
use super::{run_case, Modes, Settings};
use crate::case::Mode;

/// Rows of a reference CSV (`#` comments skipped) as header -> value maps.
fn read_csv(path: &Path) -> Result<Vec<std::collections::BTreeMap<String, String>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let head: Vec<String> = lines.next().ok_or_else(|| format!("{}: no header", path.display()))?.split(',').map(|s| s.trim().to_string()).collect();
    Ok(lines.map(|l| head.iter().cloned().zip(l.split(',').map(|s| s.trim().to_string())).collect()).collect())
}

fn num(row: &std::collections::BTreeMap<String, String>, key: &str, path: &Path) -> Result<f64, String> {
    row.get(key).and_then(|v| v.parse().ok()).ok_or_else(|| format!("{}: column {key} missing or not a number", path.display()))
}

/// Mean resistance of a summary in kN, or the reason there is none.
fn resistance_kn(summary: &Result<serde_json::Value, String>) -> Cell {
    match summary {
        Ok(s) => s["ice_resistance_mean_N"].as_f64().map(|r| Cell::Num(r / 1e3)).unwrap_or(Cell::Text("no steady window".into())),
        Err(e) => Cell::Text(format!("failed: {}", e.lines().next().unwrap_or(""))),
    }
}

fn relative_error(model: &Cell, reference: f64) -> Cell {
    match model {
        Cell::Num(m) => Cell::Percent((m - reference) / reference),
        _ => Cell::Missing,
    }
}

/// Mean absolute error of a column of relative errors (the errors that exist).
fn mae(rows: &[Vec<Cell>], col: usize) -> Cell {
    let e: Vec<f64> = rows.iter().filter_map(|r| if let Cell::Percent(p) = r[col] { Some(p.abs()) } else { None }).collect();
    if e.is_empty() {
        Cell::Missing
    } else {
        Cell::Percent(e.iter().sum::<f64>() / e.len() as f64)
    }
}

/// Both modes of one case file: (reduced, FE) mean resistance in kN.
fn both(path: &Path, modes: Modes, s: &Settings, tag: &str) -> (Cell, Cell) {
    let out = |m: &str| s.out.join(format!("{tag}_{m}"));
    let reduced = if modes.reduced() { resistance_kn(&run_case(path, Mode::Reduced, &s.reduced, &out("reduced"))) } else { Cell::Missing };
    let fe = if modes.fe() { resistance_kn(&run_case(path, Mode::Fe, &s.fe_ship, &out("fe"))) } else { Cell::Missing };
    (reduced, fe)
}

pub fn uikku_level_ice(dir: &Path, modes: Modes, s: &Settings) -> Result<Vec<Table>, String> {
    let reference = dir.join("reference.csv");
    let mut rows = Vec::new();
    for r in read_csv(&reference)? {
        let test = r.get("test").cloned().unwrap_or_default();
        let measured = num(&r, "R_mean_kN", &reference)?;
        let (reduced, fe) = both(&dir.join(format!("{test}.toml")), modes, s, &format!("uikku_level_ice/{test}"));
        rows.push(vec![
            Cell::Text(test),
            Cell::Num(num(&r, "h_m", &reference)?),
            Cell::Num(num(&r, "v_m_s", &reference)?),
            Cell::Num(measured),
            reduced.clone(),
            relative_error(&reduced, measured),
            fe.clone(),
            relative_error(&fe, measured),
        ]);
    }
    let summary_row = vec![Cell::Text("MAE".into()), Cell::Missing, Cell::Missing, Cell::Missing, Cell::Missing, mae(&rows, 5), Cell::Missing, mae(&rows, 7)];
    rows.push(summary_row);
    Ok(vec![Table {
        name: "uikku_level_ice".into(),
        title: "MT Uikku, level ice: mean ice resistance vs the Aalto tests".into(),
        note: "Reference: Hu & Zhou (2016) Table 3, full scale (validation/uikku_level_ice/reference.csv).".into(),
        columns: ["test", "h (m)", "v (m/s)", "measured (kN)", "reduced (kN)", "reduced error", "FE (kN)", "FE error"].map(String::from).to_vec(),
        rows,
    }])
}

pub fn uikku_narrow_channel(dir: &Path, modes: Modes, s: &Settings) -> Result<Vec<Table>, String> {
    // Copied from shared/reference/data/uikku_narrow_channel_seed002.csv.
    let reference = read_csv(&dir.join("reference_seed002.csv"))?;
    let mut files: Vec<_> = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "toml")).collect();
    files.sort();
    let mut rows = Vec::new();
    for f in files {
        let loaded = crate::case::load(Some(&f), &[]).map_err(|e| e.to_string())?;
        let c = &loaded.case;
        let (gamma, h, v) = (c.channel.width_ratio, c.ice.thickness, c.ship.speed);
        let seed = reference.iter().find(|r| {
            let g = |k: &str| r.get(k).and_then(|x| x.parse::<f64>().ok()).unwrap_or(f64::NAN);
            (g("gamma") - gamma).abs() < 1e-6 && (g("h_m") - h).abs() < 1e-6 && (g("v_m_s") - v).abs() < 1e-6
        });
        let seed_value = seed.and_then(|r| r.get("R_mean_kN")).and_then(|x| x.parse::<f64>().ok());
        let stem = f.file_stem().map(|x| x.to_string_lossy().into_owned()).unwrap_or_default();
        let modes_here = if s.fe_channels { modes } else if modes.reduced() { Modes::Reduced } else { continue };
        let (reduced, fe) = both(&f, modes_here, s, &format!("uikku_narrow_channel/{stem}"));
        let err = |m: &Cell| seed_value.map(|r| relative_error(m, r)).unwrap_or(Cell::Missing);
        rows.push(vec![
            Cell::Text(stem),
            Cell::Num(gamma),
            Cell::Num(h),
            Cell::Num(v),
            seed_value.map(Cell::Num).unwrap_or(Cell::Missing),
            reduced.clone(),
            err(&reduced),
            fe.clone(),
            err(&fe),
        ]);
    }
    rows.push(vec![Cell::Text("MAE".into()), Cell::Missing, Cell::Missing, Cell::Missing, Cell::Missing, Cell::Missing, mae(&rows, 6), Cell::Missing, mae(&rows, 8)]);
    Ok(vec![Table {
        name: "uikku_narrow_channel".into(),
        title: "MT Uikku, narrow channels: mean resistance over gamma, speed and thickness".into(),
        note: "Reference: the values seed 002 states (LS-DYNA simulations, not measurements; shared/reference/data/uikku_narrow_channel_seed002.csv).".into(),
        columns: ["case", "gamma", "h (m)", "v (m/s)", "seed 002 (kN)", "reduced (kN)", "reduced vs seed", "FE (kN)", "FE vs seed"].map(String::from).to_vec(),
        rows,
    }])
}

pub fn tor_viking(dir: &Path, modes: Modes, s: &Settings) -> Result<Vec<Table>, String> {
    let mut rows = Vec::new();
    if modes.reduced() {
        let case = dir.join("tor_viking.toml");
        for h in [0.2, 0.4, 0.6, 0.8, 1.0, 1.2] {
            let mut row = vec![Cell::Num(h)];
            let mut empirical = (Cell::Missing, Cell::Missing);
            for bending in ["static", "dynamic"] {
                let mut sets = s.reduced.clone();
                sets.retain(|x| !x.starts_with("reduced.distance"));
                sets.push(format!("ice.thickness={h}"));
                sets.push(format!("reduced.bending=\"{bending}\""));
                let out = s.out.join(format!("tor_viking/h{h}_{bending}"));
                match run_case(&case, Mode::Reduced, &sets, &out) {
                    Ok(sum) => {
                        let speed = sum["attained_speed_m_s"].as_f64().map(Cell::Num).unwrap_or(Cell::Missing);
                        row.push(speed);
                        let e = &sum["empirical"];
                        let cell = |k: &str| e[k].as_f64().map(Cell::Num).unwrap_or(Cell::Text("stuck".into()));
                        empirical = (cell("lindqvist_attained_speed_m_s"), cell("riska_attained_speed_m_s"));
                    }
                    Err(e) => row.push(Cell::Text(format!("failed: {e}"))),
                }
            }
            row.push(empirical.0);
            row.push(empirical.1);
            rows.push(row);
        }
    }
    Ok(vec![Table {
        name: "tor_viking".into(),
        title: "Tor Viking II, self-propelled (net thrust): attained speed over ice thickness".into(),
        note: "No reference: the full-scale trial points used by Su/Tan are not available to us (models.md 1); compared with the speeds at which the Lindqvist (1989) and Riska et al. (1997) resistances equal the same net thrust. Bollard pull 2 MN (unverified), v_ow 8.23 m/s.".into(),
        columns: ["h (m)", "reduced, static (m/s)", "reduced, dynamic (m/s)", "Lindqvist (m/s)", "Riska (m/s)"].map(String::from).to_vec(),
        rows,
    }])
}

pub fn cone(dir: &Path, modes: Modes, s: &Settings) -> Result<Vec<Table>, String> {
    let mut rows = Vec::new();
    if modes.fe() {
        let summary = run_case(&dir.join("cone.toml"), Mode::Fe, &s.cone, &s.out.join("cone_indentation/fe"))?;
        let pa = &summary["pressure_area"];
        let col = |k: &str| pa[k].as_array().map(|a| a.iter().filter_map(|x| x.as_f64()).collect::<Vec<_>>()).unwrap_or_default();
        let (d, f, a, iso) = (col("penetration_m"), col("force_N"), col("nominal_area_m2"), col("iso_force_N"));
        // The bins nearest to every 0.25 m of penetration.
        let n = d.len().min(f.len()).min(iso.len()).min(a.len());
        let mut picked: Vec<usize> = (1..=16)
            .filter_map(|k| (0..n).min_by(|&i, &j| (d[i] - 0.25 * k as f64).abs().total_cmp(&(d[j] - 0.25 * k as f64).abs())).filter(|&i| (d[i] - 0.25 * k as f64).abs() < 0.05))
            .collect();
        picked.dedup();
        for i in picked {
            rows.push(vec![Cell::Num(d[i]), Cell::Num(a[i]), Cell::Num(iso[i] / 1e6), Cell::Num(f[i] / 1e6), Cell::Percent((f[i] - iso[i]) / iso[i])]);
        }
    }
    Ok(vec![Table {
        name: "cone_indentation".into(),
        title: "Cone indentation: force against ISO 19906 P = 7.4 A^-0.7 MPa".into(),
        note: "Reference: ISO 19906 (2010) local pressure-area at the nominal area pi d^2 of the 45-degree cone (seed 002 eq. 9).".into(),
        columns: ["penetration (m)", "nominal area (m^2)", "ISO force (MN)", "FE force (MN)", "FE error"].map(String::from).to_vec(),
        rows,
    }])
}
