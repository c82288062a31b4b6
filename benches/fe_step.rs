//! Criterion benchmark of the FE step on the elastic-plastic ice block of `shipice bench fe`
//! (physical hourglass form, as the Uikku cases).
use criterion::{criterion_group, criterion_main, Criterion};
use shipice::bench::block_model;
use shipice::fe::element::HourglassForm;
use shipice::fe::solver::Simulation;

fn fe_step(c: &mut Criterion) {
    for threads in [1, 2] {
        let Ok(model) = block_model(8_000, HourglassForm::Physical) else { return };
        let Ok(mut sim) = Simulation::new(model, threads) else { return };
        c.bench_function(&format!("fe_step_8000_elements_{threads}_threads"), |b| {
            b.iter(|| sim.step().is_ok())
        });
    }
}

criterion_group!(benches, fe_step);
criterion_main!(benches);
