//! Nonlocal trigger of discrete cracks (`fe.material.nonlocal_radius` = r > 0, with
//! `tensile_failure = "separate"`).
//!
//! The local trigger (`element::corner_tension`) opens a face where one brick's corner stress
//! reaches the strength. It has no length of its own: under a load on a few nodes, as a hull
//! puts on the ice edge, the plate moment grows without bound as the load concentrates
//! (logarithmically under a point load; Westergaard 1926), so a finer mesh cracks earlier and
//! nearer the load. Here the stress that is compared with the strength is instead, at each
//! corner of a brick, the weighted mean of that corner's stress over the live bricks of its
//! layer whose reference centres lie within r of its own in plan (Pijaudier-Cabot & Bazant
//! 1987; the bell weight of Bazant & Jirasek 2002, "Nonlocal integral formulations of plasticity
//! and damage: survey of progress", J. Eng. Mech. 128:1119-1149):
//!
//!   sigma_bar_c(e) = sum_j w_ej sigma_c(j) / sum_j w_ej,  w_ej = V0_j (1 - (d_ej / r)^2)^2,
//!
//! d_ej the plan distance of the reference centres, "of its layer": reference centres within
//! half a brick's height of each other (the sheet's bricks of one layer; the corners of a
//! brick in another layer sit at another depth of the bending stress). Where sigma_bar's
//! largest principal stress at a corner reaches the strength, the brick asks for a crack along
//! that principal direction, as the local trigger does (`separation::face_to_open`).
//! A smooth stress field is averaged to itself within (r / lambda)^2 of its wave length lambda;
//! a peak narrower than r is spread over r. The mean is in the reference (material)
//! configuration, so the neighbours are found once.
//!
//! Only bricks within r of one the local trigger flags can reach the strength on the mean (the
//! largest principal stress is convex, so that of a mean is at most the largest of the terms'):
//! the element pass still flags, and only their neighbourhoods are averaged. Two filters, each
//! by the same convexity (the mean of upper bounds of the terms bounds the mean's largest
//! principal stress), dismiss most candidates before the tensor sums: a cheap bound per brick
//! (`element::corner_bound`) before the corner stresses are sampled, then the corner stresses'
//! `principal_bound`.

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::fe::element;
use crate::fe::hex8::Vec3;
use crate::fe::material::{self, MaterialPoint, Sym};

/// The neighbourhoods of the nonlocal mean, built from the reference mesh at first use.
#[derive(Debug, Clone)]
pub struct NonlocalTrigger {
    /// Radius r of the mean, m.
    pub radius: f64,
    /// Per brick, the slice of `neighbours` that holds its (brick, weight) pairs, itself included.
    offsets: Vec<u32>,
    neighbours: Vec<(u32, f64)>,
    /// Scratch of `tensions`, reused across steps: per brick its index in the list `gather`
    /// made last (u32::MAX where not in it); the sampled bricks' corner stresses (None for a
    /// dead brick) and their largest `principal_bound` (NaN for a dead brick).
    slot: Vec<u32>,
    samples: Vec<(Option<[Sym; 8]>, f64)>,
    /// Scratch of the first filter: the sampled bricks' `element::corner_bound` (NaN: dead).
    bounds: Vec<f64>,
}

/// What the trigger reads of one brick in a step.
pub struct BrickSample<'a> {
    pub alive: bool,
    pub mp: &'a MaterialPoint,
    pub hourglass: &'a [Vec3; 4],
    pub x: [Vec3; 8],
    /// Does the brick bend by its hourglass displacements (physical form, intact material)?
    pub bending: bool,
}

impl NonlocalTrigger {
    pub fn new(radius: f64) -> Self {
        NonlocalTrigger { radius, offsets: Vec::new(), neighbours: Vec::new(), slot: Vec::new(), samples: Vec::new(), bounds: Vec::new() }
    }

    /// Builds the neighbourhoods from the bricks' reference nodes and initial volumes: a grid
    /// of cells r wide in plan, each brick against those of its own and the 8 cells around.
    pub fn build(&mut self, hexes: &[[u32; 8]], coords: &[Vec3], volume0: impl Fn(usize) -> f64) {
        let r = self.radius;
        let centre: Vec<Vec3> = hexes.iter().map(|h| [0, 1, 2].map(|i| h.iter().map(|&n| coords[n as usize][i]).sum::<f64>() / 8.0)).collect();
        let height: Vec<f64> = hexes
            .iter()
            .map(|h| {
                let z = h.iter().map(|&n| coords[n as usize][2]);
                z.clone().fold(f64::NEG_INFINITY, f64::max) - z.fold(f64::INFINITY, f64::min)
            })
            .collect();
        let cell = |c: &Vec3| ((c[0] / r).floor() as i64, (c[1] / r).floor() as i64);
        let mut grid: BTreeMap<(i64, i64), Vec<u32>> = BTreeMap::new();
        for (e, c) in centre.iter().enumerate() {
            grid.entry(cell(c)).or_default().push(e as u32);
        }
        self.offsets = vec![0];
        self.neighbours.clear();
        for (e, c) in centre.iter().enumerate() {
            let (ix, iy) = cell(c);
            let mut near: Vec<(u32, f64)> = Vec::new();
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for &j in grid.get(&(ix + dx, iy + dy)).into_iter().flatten() {
                        let cj = &centre[j as usize];
                        let same_layer = (cj[2] - c[2]).abs() < 0.5 * height[e].min(height[j as usize]);
                        let d2 = (cj[0] - c[0]).powi(2) + (cj[1] - c[1]).powi(2);
                        if same_layer && d2 < r * r {
                            near.push((j, volume0(j as usize) * (1.0 - d2 / (r * r)).powi(2)));
                        }
                    }
                }
            }
            near.sort_unstable_by_key(|&(j, _)| j);
            self.neighbours.extend(near);
            self.offsets.push(self.neighbours.len() as u32);
        }
        self.slot = vec![u32::MAX; hexes.len()];
    }

    pub fn is_built(&self) -> bool {
        !self.offsets.is_empty()
    }

    fn neighbours_of(&self, e: u32) -> &[(u32, f64)] {
        &self.neighbours[self.offsets[e as usize] as usize..self.offsets[e as usize + 1] as usize]
    }

    /// The bricks in the neighbourhoods of `bricks`, each once, in the order first met (no sort:
    /// 3,000 neighbourhoods hold 60,000 entries late in test 303), with `slot` set to each one's
    /// index in the list; `release` clears the slots.
    fn gather(&mut self, bricks: &[u32]) -> Vec<u32> {
        let mut near = Vec::new();
        for &e in bricks {
            let (from, to) = (self.offsets[e as usize] as usize, self.offsets[e as usize + 1] as usize);
            for &(j, _) in &self.neighbours[from..to] {
                let slot = &mut self.slot[j as usize];
                if *slot == u32::MAX {
                    *slot = near.len() as u32;
                    near.push(j);
                }
            }
        }
        near
    }

    fn release(&mut self, bricks: &[u32]) {
        for &j in bricks {
            self.slot[j as usize] = u32::MAX;
        }
    }

    /// Whether brick e's mean can reach `strength`, given an upper bound of each neighbour's
    /// largest principal stress (NaN for a dead brick, left out of the mean): the bounds'
    /// weighted mean must reach it (less a hair for round-off). Some(the live neighbours'
    /// weight) if it can.
    fn may_reach(&self, e: u32, bound: impl Fn(u32) -> f64, strength: f64) -> Option<f64> {
        let (mut weight, mut sum) = (0.0, 0.0);
        for &(j, w) in self.neighbours_of(e) {
            let b = bound(j);
            if !b.is_nan() {
                weight += w;
                sum += w * b;
            }
        }
        (weight > 0.0 && sum >= weight * strength * (1.0 - 1e-9)).then_some(weight)
    }

    /// The bricks whose mean stress reaches `strength` and its principal direction, in brick
    /// order, among the neighbourhoods of the bricks the local trigger `flagged` (ascending).
    /// `eligible` tells which bricks may crack at all (alive, intact material); `sample` gives a
    /// brick's state; `e_plate` is the plate modulus of `element::corner_stresses`.
    pub fn tensions<'a>(
        &mut self,
        flagged: &[u32],
        eligible: impl Fn(u32) -> bool + Sync,
        sample: impl Fn(u32) -> BrickSample<'a> + Sync,
        e_plate: f64,
        strength: f64,
    ) -> Vec<(u32, Vec3)> {
        let mut candidates = self.gather(flagged);
        self.release(&candidates);
        candidates.sort_unstable();
        candidates.retain(|&e| eligible(e));
        // First filter: the mean of the cheap bounds (`element::corner_bound`) of a candidate's
        // neighbourhood bounds its mean's largest principal stress too. Late in test 303 with
        // cracks (52 s) 550 flagged bricks a step give 3,000 candidates and 4,400 bricks
        // to sample; only the candidates this filter keeps have their neighbourhoods sampled.
        let near = self.gather(&candidates);
        near.par_iter()
            .map(|&j| {
                let s = sample(j);
                if s.alive { element::corner_bound(s.mp, s.hourglass, &s.x, e_plate, s.bending) } else { f64::NAN }
            })
            .collect_into_vec(&mut self.bounds);
        candidates.retain(|&e| self.may_reach(e, |j| self.bounds[self.slot[j as usize] as usize], strength).is_some());
        self.release(&near);
        // Every brick in a remaining candidate's neighbourhood is sampled once, in parallel.
        let sampled = self.gather(&candidates);
        sampled
            .par_iter()
            .map(|&j| {
                let s = sample(j);
                let stresses = s.alive.then(|| element::corner_stresses(s.mp, s.hourglass, &s.x, e_plate, s.bending));
                let bound = stresses.map_or(f64::NAN, |c| c.iter().map(principal_bound).fold(f64::NEG_INFINITY, f64::max));
                (stresses, bound)
            })
            .collect_into_vec(&mut self.samples);
        let (slot, samples) = (&self.slot, &self.samples);
        let out = candidates
            .par_iter()
            .filter_map(|&e| {
                // The largest principal stress of a mean is at most the mean of the bounds
                // (both are convex): most candidates are dismissed without the tensor sums.
                let weight = self.may_reach(e, |j| samples[slot[j as usize] as usize].1, strength)?;
                let mut sum = [[0.0; 6]; 8];
                for &(j, w) in self.neighbours_of(e) {
                    let Some(stresses) = &samples[slot[j as usize] as usize].0 else { continue };
                    for (acc, t) in sum.iter_mut().zip(stresses.iter()) {
                        for k in 0..6 {
                            acc[k] += w * t[k];
                        }
                    }
                }
                element::worst_corner(&sum.map(|t| t.map(|c| c / weight)), strength).map(|normal| (e, normal))
            })
            .collect();
        self.release(&sampled);
        out
    }
}

/// An upper bound of the largest principal value of a stress `t`, convex in `t`: the mean
/// normal stress plus `largest_eigenvalue_bound` of the deviator (a norm of it).
fn principal_bound(t: &Sym) -> f64 {
    let mean = (t[0] + t[1] + t[2]) / 3.0;
    mean + material::largest_eigenvalue_bound(&[t[0] - mean, t[1] - mean, t[2] - mean, t[3], t[4], t[5]])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A row of `n` unit cubes along x in one layer, and a second layer on top of the first cube.
    fn row(n: usize) -> (Vec<[u32; 8]>, Vec<Vec3>) {
        let mut coords = Vec::new();
        let mut hexes = Vec::new();
        let mut cube = |origin: Vec3| {
            let base = coords.len() as u32;
            for &(dx, dy, dz) in &[(0., 0., 0.), (1., 0., 0.), (1., 1., 0.), (0., 1., 0.), (0., 0., 1.), (1., 0., 1.), (1., 1., 1.), (0., 1., 1.)] {
                coords.push([origin[0] + dx, origin[1] + dy, origin[2] + dz]);
            }
            hexes.push(std::array::from_fn(|k| base + k as u32));
        };
        for i in 0..n {
            cube([i as f64, 0.0, 0.0]);
        }
        cube([0.0, 0.0, 1.0]);
        (hexes, coords)
    }

    /// Uniaxial tension `s` along x at every corner (no bending).
    fn tension(s: f64) -> MaterialPoint {
        MaterialPoint { deviator: [2.0 * s / 3.0, -s / 3.0, -s / 3.0, 0.0, 0.0, 0.0], pressure: -s / 3.0, ..MaterialPoint::default() }
    }

    fn tensions(trigger: &mut NonlocalTrigger, hexes: &[[u32; 8]], coords: &[Vec3], stress: &[f64], flagged: &[u32]) -> Vec<(u32, Vec3)> {
        let mps: Vec<MaterialPoint> = stress.iter().map(|&s| tension(s)).collect();
        let q = [[0.0; 3]; 4];
        let sample = |e: u32| BrickSample { alive: true, mp: &mps[e as usize], hourglass: &q, x: hexes[e as usize].map(|n| coords[n as usize]), bending: false };
        trigger.tensions(flagged, |_| true, sample, 1e9, 1.0)
    }

    #[test]
    fn neighbours_are_the_bricks_of_the_layer_within_the_radius_with_bell_weights() {
        let (hexes, coords) = row(5);
        let mut trigger = NonlocalTrigger::new(2.5);
        trigger.build(&hexes, &coords, |_| 1.0);
        // Brick 0: itself, 1 and 2 at 1 and 2 m; the brick on top (5) is another layer.
        let near = trigger.neighbours_of(0);
        let expected = [(0, 1.0), (1, (1.0f64 - 1.0 / 6.25).powi(2)), (2, (1.0f64 - 4.0 / 6.25).powi(2))];
        assert_eq!(near.len(), 3);
        for (&(j, w), &(je, we)) in near.iter().zip(expected.iter()) {
            assert_eq!(j, je);
            assert!((w - we).abs() < 1e-12, "{w} vs {we}");
        }
        assert_eq!(trigger.neighbours_of(5), &[(5, 1.0)]);
    }

    #[test]
    fn a_radius_below_the_brick_size_is_the_local_trigger() {
        let (hexes, coords) = row(5);
        let mut trigger = NonlocalTrigger::new(0.9);
        trigger.build(&hexes, &coords, |_| 1.0);
        let stress = [0.5, 1.2, 0.9, 1.0, 3.0, 0.2];
        let flagged = [1, 3, 4];
        let found: Vec<u32> = tensions(&mut trigger, &hexes, &coords, &stress, &flagged).iter().map(|t| t.0).collect();
        assert_eq!(found, flagged);
    }

    #[test]
    fn a_peak_narrower_than_the_radius_is_spread_over_it() {
        let (hexes, coords) = row(5);
        let mut trigger = NonlocalTrigger::new(2.5);
        trigger.build(&hexes, &coords, |_| 1.0);
        // Only brick 2 is stressed: its mean is s w0 / (w0 + 2 w1 + 2 w2).
        let (w1, w2) = ((1.0f64 - 1.0 / 6.25).powi(2), (1.0f64 - 4.0 / 6.25).powi(2));
        let share = 1.0 / (1.0 + 2.0 * w1 + 2.0 * w2);
        let mut stress = [0.0; 6];
        stress[2] = 0.999 / share;
        assert!(tensions(&mut trigger, &hexes, &coords, &stress, &[2]).is_empty());
        stress[2] = 1.001 / share;
        let found = tensions(&mut trigger, &hexes, &coords, &stress, &[2]);
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].0, 2);
        assert!((found[0].1[0].abs() - 1.0).abs() < 1e-9, "along x: {:?}", found[0].1);
    }

    #[test]
    fn a_uniform_stress_is_its_own_mean() {
        let (hexes, coords) = row(5);
        let mut trigger = NonlocalTrigger::new(2.5);
        trigger.build(&hexes, &coords, |_| 1.0);
        // The flagged brick's neighbours reach the strength too (all of them are at it).
        let stress = [1.0 + 1e-9; 6];
        let found: Vec<u32> = tensions(&mut trigger, &hexes, &coords, &stress, &[0]).iter().map(|t| t.0).collect();
        assert_eq!(found, vec![0, 1, 2]);
    }

    #[test]
    fn the_principal_bound_is_at_least_the_largest_principal_stress() {
        let stresses: [Sym; 4] = [[3.0, -1.0, 0.5, 0.7, -0.2, 1.1], [1.0, 1.0, 1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0, 0.0, 0.0], [-1.0, -4.0, 2.0, -2.0, 0.3, 0.0]];
        for t in stresses {
            let mean = (t[0] + t[1] + t[2]) / 3.0;
            let s1 = mean + material::largest_eigenvalue(&[t[0] - mean, t[1] - mean, t[2] - mean, t[3], t[4], t[5]]);
            assert!(principal_bound(&t) >= s1 - 1e-12, "{t:?}: bound {} below sigma_1 {s1}", principal_bound(&t));
        }
        // Equal for uniaxial tension, and for a hydrostatic stress.
        assert!((principal_bound(&stresses[2]) - 2.0).abs() < 1e-12);
        assert!((principal_bound(&stresses[1]) - 1.0).abs() < 1e-12);
    }
}
