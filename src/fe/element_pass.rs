//! The parallel element pass: every live brick advanced by one step (`element::step`, or four
//! at a time by `element_lanes::step`), its nodal forces, buoyancy and event written to its own
//! slot, and the stable step, failures and energies gathered in element order, so that the
//! results do not depend on the thread count.

use rayon::prelude::*;

use crate::fe::element::{self, ElementState, Event};
use crate::fe::element_lanes::{self, LaneState};
use crate::fe::hex8::Vec3;
use crate::fe::lanes::{array, Lanes, Real, LANES};
use crate::fe::material::Material;

pub(crate) const EVENT_NONE: u8 = 0;
pub(crate) const EVENT_FAILED: u8 = 1;
pub(crate) const EVENT_TENSION: u8 = 2;

/// Advances every element by `dt` in chunks of 256 on the rayon pool the caller installed.
#[allow(clippy::too_many_arguments)]
pub(crate) fn element_loop<M: Material>(
    mat: &M,
    kernel: (element::KernelParams, f64),
    water: Option<&crate::fe::water::Water>,
    mesh: &crate::fe::mesh::Mesh,
    x: &[Vec3],
    v: &[Vec3],
    dt: f64,
    elements: &mut [ElementState],
    forces: &mut [[Vec3; 8]],
    buoyancy: &mut [f64],
    (events, normals): (&mut [u8], &mut [Vec3]),
) -> PassSummary {
    const CHUNK: usize = 256;
    let wide = wide_vectors();
    let input = PassInput { mat, kernel, water, mesh, x, v, dt, lanes: true };
    let chunks: Vec<PassSummary> = elements
        .par_chunks_mut(CHUNK)
        .zip(forces.par_chunks_mut(CHUNK))
        .zip(buoyancy.par_chunks_mut(CHUNK))
        .zip(events.par_chunks_mut(CHUNK))
        .zip(normals.par_chunks_mut(CHUNK))
        .enumerate()
        .map(|(c, out)| {
            let chunk = ElementChunk { first: c * CHUNK, out };
            if wide {
                // SAFETY: `wide_vectors` found AVX2 and FMA on this CPU.
                #[cfg(target_arch = "x86_64")]
                return unsafe { chunk_pass_avx2(&input, chunk) };
            }
            chunk_pass(&input, chunk)
        })
        .collect();
    // Combined in chunk order: the sums do not depend on the thread count.
    chunks.into_iter().fold(PassSummary::default(), |a, b| PassSummary {
        dt_min: a.dt_min.min(b.dt_min),
        dt_element: if b.dt_min < a.dt_min { b.dt_element } else { a.dt_element },
        inverted: first_by_index(a.inverted, b.inverted),
        failed: a.failed + b.failed,
        tension: a.tension + b.tension,
        internal: a.internal + b.internal,
        hourglass: a.hourglass + b.hourglass,
        eroded_now: a.eroded_now + b.eroded_now,
        live: a.live + b.live,
        four_lane: a.four_lane + b.four_lane,
    })
}

/// Whether this CPU has AVX2 and FMA, for `chunk_pass_avx2` (false off x86-64).
fn wide_vectors() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// What every chunk of the element pass reads: the material, the kernel's parameters and the
/// thickness-inertia factor, the water, the mesh, positions, half-step velocities, the step and
/// whether to use the four-lane kernel.
struct PassInput<'a, M> {
    mat: &'a M,
    kernel: (element::KernelParams, f64),
    water: Option<&'a crate::fe::water::Water>,
    mesh: &'a crate::fe::mesh::Mesh,
    x: &'a [Vec3],
    v: &'a [Vec3],
    dt: f64,
    /// Whether runs of four eligible bricks go through `element_lanes::step` (false: all
    /// through `element::step`, for the tests that compare the two).
    lanes: bool,
}

/// One chunk of the element pass: its first element and its slices of the element states,
/// nodal forces, buoyancy, events and tension normals.
type ChunkOut<'a> = ((((&'a mut [ElementState], &'a mut [[Vec3; 8]]), &'a mut [f64]), &'a mut [u8]), &'a mut [Vec3]);
struct ElementChunk<'a> {
    first: usize,
    out: ChunkOut<'a>,
}

/// `chunk_pass` compiled for AVX2 and FMA. The code is the same and so are the results, to
/// the bit: Rust does not contract a * b + c into a fused multiply-add nor reorder
/// floating-point operations, so the wider instructions round every operation as SSE2 does
/// (`the_avx2_element_pass_gives_the_generic_bits`; the default case's results.h5, with and
/// without discrete cracks, identical in every dataset). Measured on test 301 (1 s, 2 threads,
/// median of 8 alternating pairs, session 21): the element pass 8.4 % and the step 4.6 % faster.
/// The kernel's functions are `#[inline(always)]` so that they are compiled into this one.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn chunk_pass_avx2<M: Material>(input: &PassInput<M>, chunk: ElementChunk) -> PassSummary {
    chunk_pass(input, chunk)
}

/// One chunk of the pass in element order. Four eligible bricks in a row
/// (`element_lanes::applies`, `eligible`) are advanced together by `element_lanes::step`; a lane it hands
/// back, and every other brick, by `element::step`. Both give the same bits, so the grouping
/// (which depends on the chunk's start only) does not show in the results.
#[inline(always)]
fn chunk_pass<M: Material>(input: &PassInput<M>, chunk: ElementChunk) -> PassSummary {
    let PassInput { mat, kernel: (kernel, zeta_inertia), water, mesh, x, v, dt, lanes } = *input;
    let ((((els, fs), bs), evs), ns) = chunk.out;
    let four = if lanes && element_lanes::applies(&kernel) { mat.four_lanes() } else { None };
    let mut sum = PassSummary::default();
    let n = els.len();
    let mut i = 0;
    // Plain code, no closures: the compiler does not always inline them, and then builds them
    // without the AVX2 of `chunk_pass_avx2`.
    while i < n {
        let e = chunk.first + i;
        let mut quad = None;
        if let Some(ice) = four {
            if i + LANES <= n && els[i..i + LANES].iter().all(element_lanes::eligible) {
                quad = Some(ice);
            }
        }
        let Some(ice) = quad else {
            let xe = node_values(mesh, e, x);
            let step = element::step(mat, &kernel, zeta_inertia, &xe, &node_values(mesh, e, v), dt, &mut els[i], &mut fs[i]);
            sum.tally(e, &els[i], step, (&mut evs[i], &mut ns[i]));
            bs[i] = buoyancy(water, &xe, &els[i]);
            i += 1;
            continue;
        };
        let hexes: [&[u32; 8]; LANES] = array(|l| &mesh.hexes[e + l]);
        let mut states = LaneState::gather(array(|l| &els[i + l]));
        let out = element_lanes::step(ice, &kernel, zeta_inertia, &lane_values(&hexes, x), &lane_values(&hexes, v), dt, &mut states);
        for l in 0..LANES {
            let j = i + l;
            let xe = node_values(mesh, e + l, x);
            let step = if out.regular[l] {
                sum.four_lane += 1;
                states.scatter(l, &mut els[j]);
                fs[j] = element_lanes::lane_force(&out.force, l);
                (out.dt_element.0[l], Event::None)
            } else {
                element::step(mat, &kernel, zeta_inertia, &xe, &node_values(mesh, e + l, v), dt, &mut els[j], &mut fs[j])
            };
            sum.tally(e + l, &els[j], step, (&mut evs[j], &mut ns[j]));
            bs[j] = buoyancy(water, &xe, &els[j]);
        }
        i += LANES;
    }
    sum
}

/// A nodal field at element `e`'s 8 nodes.
#[inline(always)]
fn node_values(mesh: &crate::fe::mesh::Mesh, e: usize, field: &[Vec3]) -> [Vec3; 8] {
    let hex = &mesh.hexes[e];
    let mut out = [[0.0; 3]; 8];
    for (o, &n) in out.iter_mut().zip(hex) {
        *o = field[n as usize];
    }
    out
}

/// A nodal field at the 8 nodes of four elements, one element a lane.
#[inline(always)]
fn lane_values(hexes: &[&[u32; 8]; LANES], field: &[Vec3]) -> [[Lanes; 3]; 8] {
    let mut out = [[Lanes::splat(0.0); 3]; 8];
    for (k, node) in out.iter_mut().enumerate() {
        let p = [field[hexes[0][k] as usize], field[hexes[1][k] as usize], field[hexes[2][k] as usize], field[hexes[3][k] as usize]];
        for (c, lanes) in node.iter_mut().enumerate() {
            *lanes = Lanes([p[0][c], p[1][c], p[2][c], p[3][c]]);
        }
    }
    out
}

/// An eroded element's mass stays on its nodes (LS-DYNA erosion), and so does its buoyancy:
/// the crushed ice still floats (docs/fe-model.md, "Water").
#[inline(always)]
fn buoyancy(water: Option<&crate::fe::water::Water>, xe: &[Vec3; 8], st: &ElementState) -> f64 {
    match water {
        Some(w) if st.alive => w.nodal_buoyancy(xe, st.volume),
        Some(w) => w.nodal_buoyancy(xe, st.volume0),
        None => 0.0,
    }
}

/// What one element pass found: the stable step and its element, the first inverted element, the failures,
/// and the energies of the live elements (and of those that eroded in this pass).
#[derive(Debug, Clone, Copy)]
pub(crate) struct PassSummary {
    pub dt_min: f64,
    /// The element with the smallest dt_e (the first of equals).
    pub dt_element: usize,
    pub inverted: Option<(usize, f64)>,
    pub failed: usize,
    /// Elements asking for a discrete crack.
    pub tension: usize,
    pub internal: f64,
    pub hourglass: f64,
    pub eroded_now: f64,
    /// Elements alive after the pass.
    pub live: usize,
    /// Elements whose step the four-lane kernel gave (`element_lanes`).
    pub four_lane: usize,
}

impl Default for PassSummary {
    fn default() -> Self {
        PassSummary { dt_min: f64::INFINITY, dt_element: 0, inverted: None, failed: 0, tension: 0, internal: 0.0, hourglass: 0.0, eroded_now: 0.0, live: 0, four_lane: 0 }
    }
}


impl PassSummary {
    /// Adds element `e`'s step (its stable step and event) and its state after it; writes the
    /// event code and tension normal of the element.
    #[inline(always)]
    fn tally(&mut self, e: usize, st: &ElementState, (dt_e, event): (f64, Event), (ev, normal): (&mut u8, &mut Vec3)) {
        if dt_e < self.dt_min {
            self.dt_min = dt_e;
            self.dt_element = e;
        }
        if st.alive {
            self.live += 1;
            self.internal += st.internal_energy;
            self.hourglass += st.hourglass_energy;
        }
        match event {
            Event::None => {}
            Event::Failed => {
                self.failed += 1;
                *ev = EVENT_FAILED;
                if !st.alive {
                    self.eroded_now += st.internal_energy + st.hourglass_energy;
                }
            }
            Event::Inverted(vol) => {
                if self.inverted.is_none() {
                    self.inverted = Some((e, vol));
                }
            }
            Event::Tension(n) => {
                self.tension += 1;
                *ev = EVENT_TENSION;
                *normal = n;
            }
        }
    }
}


fn first_by_index(a: Option<(usize, f64)>, b: Option<(usize, f64)>) -> Option<(usize, f64)> {
    match (a, b) {
        (Some(p), Some(q)) => Some(if p.0 <= q.0 { p } else { q }),
        (p, None) => p,
        (None, q) => q,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::element::KernelParams;
    use crate::fe::hex8;
    use crate::fe::mesh::block;

    /// The four-lane kernel and the AVX2 build of the pass (`chunk_pass_avx2`) must give the
    /// one-element generic pass's results to the bit: the same IEEE operations in the same
    /// order, only wider registers. Distorted bricks of seed 002 ice with a tensile strength,
    /// sheared and stretched hard enough that some yield and some reach the strength (the
    /// corner-tension path and the lanes handed back), under the physical and viscous forms and
    /// the three tensile responses (fail, smeared crack, discrete crack: cracked and failed
    /// bricks leave the four-lane kernel).
    #[test]
    fn four_lanes_and_avx2_give_the_generic_bits() {
        use crate::fe::material::{ElasticPlasticFailure, TensileResponse};
        let mesh = block([0.0; 3], [2.4, 1.6, 0.52], [3, 2, 2]).unwrap();
        let wobble = |k: usize, d: usize| ((k * 7 + d * 3) % 11) as f64 / 11.0 - 0.5;
        let x: Vec<Vec3> = mesh.coords.iter().enumerate().map(|(k, c)| std::array::from_fn(|d| c[d] + 0.04 * wobble(k, d))).collect();
        let v: Vec<Vec3> = mesh.coords.iter().enumerate().map(|(k, c)| [0.3 * c[2] + 0.2 * wobble(k, 0), -0.1 * c[0] * c[2], 0.05 * c[0] + 0.1 * wobble(k + 5, 2)]).collect();
        let n = mesh.hexes.len();
        let water = crate::fe::water::Water { density: 1025.0, level: 0.3, gravity: 9.81, drag_coefficient: 1.0 };
        let responses = [TensileResponse::Fail, TensileResponse::Crack { friction: 0.5 }, TensileResponse::Separate];
        for response in responses {
            let material = ElasticPlasticFailure { tensile_strength: 0.5e6, tensile_response: response, ..ElasticPlasticFailure::seed_002_ice() };
            for hourglass in [element::HourglassForm::Physical, element::HourglassForm::Viscous] {
                let kernel = (KernelParams { hourglass, ..KernelParams::default() }, 8.0);
                let mut runs = Vec::new();
                let mut in_lanes = 0;
                for (lanes, wide) in [(false, false), (true, false), (true, true), (false, true)] {
                    if wide && !wide_vectors() {
                        continue; // no AVX2 on this CPU
                    }
                    let mut states: Vec<ElementState> = mesh.hexes.iter().map(|h| ElementState::new(hex8::volume_gradient(&h.map(|i| mesh.coords[i as usize])).1, 910.0)).collect();
                    let (mut forces, mut buoyancy) = (vec![[[0.0; 3]; 8]; n], vec![0.0; n]);
                    let (mut events, mut normals) = (vec![0u8; n], vec![[0.0; 3]; n]);
                    let mut summaries = Vec::new();
                    for step in 0..40 {
                        let xs: Vec<Vec3> = x.iter().zip(&v).map(|(x, v)| std::array::from_fn(|d| x[d] + 2e-4 * step as f64 * v[d])).collect();
                        let chunk = ElementChunk { first: 0, out: ((((&mut states[..], &mut forces[..]), &mut buoyancy[..]), &mut events[..]), &mut normals[..]) };
                        let input = PassInput { mat: &material, kernel, water: Some(&water), mesh: &mesh, x: &xs, v: &v, dt: 2e-4, lanes };
                        #[cfg(target_arch = "x86_64")]
                        // SAFETY: `wide_vectors` found AVX2 and FMA above.
                        let mut sum = if wide { unsafe { chunk_pass_avx2(&input, chunk) } } else { chunk_pass(&input, chunk) };
                        #[cfg(not(target_arch = "x86_64"))]
                        let mut sum = chunk_pass(&input, chunk);
                        if lanes {
                            in_lanes += sum.four_lane;
                        }
                        sum.four_lane = 0;
                        summaries.push(sum);
                    }
                    let label = format!("{response:?}, {hourglass:?}, lanes {lanes}, AVX2 {wide}");
                    assert!(states.iter().any(|st| st.mp.plastic_strain > 0.0), "{label}: no brick yielded");
                    assert!(summaries.iter().any(|s| s.failed + s.tension > 0) || states.iter().any(|st| st.mp.cracked()), "{label}: no brick reached the strength");
                    runs.push((label, format!("{states:?} {forces:?} {buoyancy:?} {events:?} {normals:?} {summaries:?}")));
                }
                for (label, run) in &runs[1..] {
                    assert!(*run == runs[0].1, "{label}: differs from the one-element generic pass");
                }
                if hourglass == element::HourglassForm::Physical {
                    assert!(in_lanes >= 40, "{response:?}: only {in_lanes} brick steps in the four-lane kernel");
                } else {
                    assert_eq!(in_lanes, 0, "the viscous form is not in the four-lane kernel");
                }
            }
        }
    }
}
