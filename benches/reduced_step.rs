//! Criterion benchmark of the reduced-mode step: Tor Viking II self-propelled through level
//! ice with all six DOFs free (`shipice::bench::REDUCED_CASE`, as `shipice bench reduced`).
//! Each sample starts from a fresh simulation 20 m into the ice and times `STEPS` steps (about
//! 7 m of travel), so the polyline stays the size a run has there: stepping one simulation on
//! for every iteration would carry the ship kilometres into the ice and time a far longer edge.
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use shipice::bench::REDUCED_CASE;
use shipice::reduced::simulation::Simulation;

const STEPS: usize = 1000;

/// A simulation 20 m into the ice, so that the timed steps carry contact.
fn in_the_ice() -> Option<Simulation> {
    let loaded = shipice::case::load_str(REDUCED_CASE, "<bench>", &[]).ok()?;
    let mut sim = shipice::reduced::setup::build(&loaded).ok()?.sim;
    while sim.travel_in_ice(&sim.state) < 20.0 && sim.step().is_ok() {}
    Some(sim)
}

fn reduced_step(c: &mut Criterion) {
    if in_the_ice().is_none() {
        return;
    }
    c.bench_function("reduced_1000_steps_tor_viking_6dof", |b| {
        b.iter_batched(
            || in_the_ice().expect("built above"),
            |mut sim| (0..STEPS).all(|_| sim.step().is_ok()),
            BatchSize::LargeInput,
        )
    });
}

criterion_group!(benches, reduced_step);
criterion_main!(benches);
