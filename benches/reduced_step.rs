//! Criterion benchmark of the reduced-mode step: Tor Viking II self-propelled through level
//! ice with all six DOFs free (`shipice::bench::REDUCED_CASE`, as `shipice bench reduced`).
use criterion::{criterion_group, criterion_main, Criterion};
use shipice::bench::REDUCED_CASE;

fn reduced_step(c: &mut Criterion) {
    let Ok(loaded) = shipice::case::load_str(REDUCED_CASE, "<bench>", &[]) else { return };
    let Ok(setup) = shipice::reduced::setup::build(&loaded) else { return };
    let mut sim = setup.sim;
    // Into the ice first, so that the timed steps carry contact.
    while sim.travel_in_ice(&sim.state) < 20.0 && sim.step().is_ok() {}
    c.bench_function("reduced_step_tor_viking_6dof", |b| b.iter(|| sim.step().is_ok()));
}

criterion_group!(benches, reduced_step);
criterion_main!(benches);
