//! Parametric hull that honours published particulars (length, breadth, draught, stem angle,
//! entrance angle, block coefficient, parallel midbody, flat bottom) when the real lines are not
//! public (models.md 1: MT Uikku, Tor Viking II).
//!
//! # Axes
//! `hull` module conventions: x forward, y to port, z up; keel at z = 0; design waterline at
//! z = T; origin at the aft perpendicular, which is the stern line (x = 0); the stem meets the
//! design waterline at the forward perpendicular x = L. L is the length between perpendiculars
//! (= the design waterline length), b = B/2 the half-breadth, D the moulded depth.
//!
//! # Construction
//! Along the ship (at every height z): an aft body 0 <= x <= L_a, a parallel midbody
//! L_a <= x <= x_s of length p L (p = `parallel_midbody_fraction`) with half-breadth b at every
//! z (vertical sides), and a forebody from the forward shoulder x_s to the stem. The midbody is
//! centred at midship, so L_a = L_f0 = (1 - p) L / 2 and x_s = L - L_f0.
//!
//! Stem: a straight raked line from keel to deck at the stem angle phi_s from the horizontal,
//!   x_stem(z) = L + (z - T) cot(phi_s),
//! so the forebody length at height z is L_f(z) = x_stem(z) - x_s = L_f0 + (z - T) cot(phi_s)
//! (the generator requires L_f(0) > 0: the stem foot forward of the shoulder).
//!
//! Forebody waterlines: with u = (x_stem(z) - x) / L_f(z) in [0, 1] (0 at the stem),
//!   y(x, z) = b F(u; m(z), n),   F(u; m, n) = 1 - (1 - u)^n (1 + (n - m) u),
//! F(0) = 0, F(1) = 1, F'(1) = 0 (tangent to the midbody) and F'(0) = m, and
//!   m(z) = tan(alpha_e) L_f(z) / b,
//! so that every waterline (the design waterline included) leaves the stem at exactly the entrance
//! half-angle alpha_e: dy/dx = -tan(alpha_e) at the stem.
//!
//! Aft body waterlines: with u = x / L_a (0 at the stern line x = 0),
//!   y(x, z) = b G(u; n),   G(u; n) = 1 - (1 - u)^n,
//! a pointed stern with a vertical stern line and run half-angle atan(n b / L_a).
//!
//! Sections: hard-chined. Flat bottom at z = 0 (no deadrise) out to y(x, 0), a side at
//! y = y(x, z) from the keel to the deck, and a flat deck lid at z = D (midship section
//! coefficient 1, no bilge radius). The forebody sections (lines u = const) are inclined like
//! the stem, and flare outward (y grows with z at fixed x), which points the bow normals
//! downward. The side surface contains the stem line and, at each height, the waterline
//! tangent, so at the stem the bow face has the normal
//!   n ~ (sin phi_s sin alpha_e, +-sin phi_s cos alpha_e, -cos phi_s sin alpha_e)
//! with normal-based flare psi = atan(tan phi_s / sin alpha_e); the mean of the port and
//! starboard normals (what `waterline` reports at the stem node) has flare exactly phi_s.
//!
//! Fullness: the one exponent n shapes both ends. The displaced volume of the *mesh* below z = T
//! is matched to Cb L B T by bisection on n (to 1e-7 relative; the requirement is 0.5 %) over
//! [n_lo, 40], where n_lo = max(1, ((m_max - 2) + sqrt(m_max^2 + 2 m_max)) / 2), m_max = m(D),
//! is the smallest n for which the forebody fullness int_0^1 F du = 1 - (2n + 2 - m)/((n+1)(n+2))
//! increases with n at every height (it also guarantees 0 <= F <= 1 and F' >= 0; the aft
//! fullness n / (n + 1) always increases). A Cb outside [Cb(n_lo), Cb(40)] is an error that
//! names the achievable range: a larger midbody fraction raises both ends of it.
//!
//! # Mesh
//! Stations are lines of constant u (aft body, forebody) or x (midbody): `stations` intervals
//! split between aft body, midbody and forebody in proportion to their lengths (at least 3
//! each at the ends, 1 in the midbody when p > 0), graded as u = (k/N)^1.5 toward the stern and
//! the stem. Each station is a closed ring: keel centreline, `nb` bottom intervals to the
//! chine, side levels (n1 uniform intervals from 0 to T, so the design waterline is a row of
//! vertices, n2 from T to D), `nd` deck intervals to the deck centreline, and the mirror image
//! for starboard; `points_per_section` is the number of points of the half ring (centreline
//! points included), split between bottom, side and deck in proportion to b, D and b.
//! Consecutive rings are joined by quads split into two triangles. At the stem and the stern
//! the ring collapses onto the stem (stern) line: coincident points are merged and the
//! triangles that become degenerate are dropped, which closes the ends.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use super::hydrostatics::volume_below;
use super::surface::{cross, dot, sub, TriSurface};
use super::HullError;

/// Principal particulars of the parametric hull (module header). Lengths in m, angles in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullParticulars {
    /// Length between perpendiculars L (= design waterline length).
    pub length: f64,
    /// Moulded breadth B.
    pub breadth: f64,
    /// Design draught T (the design waterline is z = T).
    pub draught: f64,
    /// Moulded depth D > T (the deck lid is z = D). `HullParticulars::new` uses 1.5 T.
    pub depth: f64,
    /// Angle of the stem line from the horizontal (90 = vertical stem).
    pub stem_angle_deg: f64,
    /// Half-angle of the design waterline at the stem, from the centreline.
    pub entrance_angle_deg: f64,
    /// Block coefficient V / (L B T) at the design draught.
    pub block_coefficient: f64,
    /// Length of the parallel midbody over L, in [0, 1).
    pub parallel_midbody_fraction: f64,
    /// Flat bottom without deadrise. Only `true` is implemented.
    pub flat_bottom: bool,
}

/// Mesh resolution: station intervals along the ship, points on the half section ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullResolution {
    /// Number of station intervals from the stern line to the stem (>= 12).
    pub stations: usize,
    /// Points on the half section from the keel centreline to the deck centreline (>= 6).
    pub points_per_section: usize,
}

impl Default for HullResolution {
    /// 160 stations, 48 points: about 30,000 triangles.
    fn default() -> Self {
        HullResolution { stations: 160, points_per_section: 48 }
    }
}

/// What the generator did (module header).
#[derive(Debug, Clone, PartialEq)]
pub struct HullReport {
    /// The fitted shape exponent n.
    pub shape_exponent: f64,
    /// V_mesh / (L B T) at the fitted n.
    pub block_coefficient: f64,
    /// Bisection steps taken.
    pub iterations: usize,
    /// Cb at n_lo and at n = 40 (the range this midbody fraction and entrance angle allow).
    pub achievable_block_coefficient: [f64; 2],
    /// Aft end of the parallel midbody, L_a.
    pub aft_shoulder_x: f64,
    /// Forward end of the parallel midbody, x_s.
    pub fore_shoulder_x: f64,
    /// x of the stem at the keel and at the deck.
    pub stem_foot_x: f64,
    pub stem_head_x: f64,
    /// Length overall of the generated hull (stern line to stem head).
    pub length_overall: f64,
    /// Displaced volume of the mesh at the design draught.
    pub volume: f64,
    pub vertex_count: usize,
    pub triangle_count: usize,
}

impl HullParticulars {
    /// Particulars with the default depth 1.5 T and a flat bottom.
    pub fn new(
        length: f64,
        breadth: f64,
        draught: f64,
        stem_angle_deg: f64,
        entrance_angle_deg: f64,
        block_coefficient: f64,
        parallel_midbody_fraction: f64,
    ) -> Self {
        HullParticulars {
            length,
            breadth,
            draught,
            depth: 1.5 * draught,
            stem_angle_deg,
            entrance_angle_deg,
            block_coefficient,
            parallel_midbody_fraction,
            flat_bottom: true,
        }
    }

    /// MT Uikku (seed 002 Table 1, full scale). Published: L = 150 m, moulded breadth 21 m,
    /// tested draught 9.5 m, bow waterline (entrance) angle 21 deg, stem angle 30 deg, block
    /// coefficient 0.72, flat bottom without deadrise.
    /// ASSUMED (the lines are not public): parallel midbody fraction 0.25 (37.5 m, centred at
    /// midship), moulded depth 14.25 m (= 1.5 T, the module default; only the part above the
    /// waterline depends on it), hard chine without bilge radius, pointed stern.
    pub fn uikku() -> Self {
        HullParticulars {
            length: 150.0,
            breadth: 21.0,
            draught: 9.5,
            depth: 14.25,
            stem_angle_deg: 30.0,
            entrance_angle_deg: 21.0,
            block_coefficient: 0.72,
            parallel_midbody_fraction: 0.25,
            flat_bottom: true,
        }
    }

    /// Tor Viking II (seeds 001, 003; models.md 1). Published: length overall 83.7 m, breadth
    /// 18.0 m, icebreaking draught 6.5 m.
    /// Unverified: length between perpendiculars 75.2 m (used as L).
    /// ASSUMED (not found in any source; plausible icebreaker values): moulded depth 8.5 m, stem
    /// angle 25 deg, entrance (waterline) half-angle 25 deg, block coefficient 0.62 (displacement
    /// about 5,600 t), parallel midbody fraction 0.15, flat bottom, hard chine, pointed stern.
    /// (With this family a 30 deg entrance angle on L/B = 4.2 allows Cb >= 0.63 only: the ends
    /// are filled by their waterlines, not by cut-away sections as on real icebreakers.) The generated length overall
    /// (stern line to stem head) is shorter than 83.7 m because the stern overhang is not modelled.
    pub fn tor_viking_ii() -> Self {
        HullParticulars {
            length: 75.2,
            breadth: 18.0,
            draught: 6.5,
            depth: 8.5,
            stem_angle_deg: 25.0,
            entrance_angle_deg: 25.0,
            block_coefficient: 0.62,
            parallel_midbody_fraction: 0.15,
            flat_bottom: true,
        }
    }

    /// Range checks (module header); the Cb range is checked by `generate`.
    pub fn validate(&self) -> Result<(), HullError> {
        let bad = |name: &'static str, value: f64, message: &str| {
            Err(HullError::InvalidParameter { name, value, message: message.to_string() })
        };
        let p = self;
        for (name, v) in [
            ("length", p.length),
            ("breadth", p.breadth),
            ("draught", p.draught),
            ("depth", p.depth),
            ("stem_angle_deg", p.stem_angle_deg),
            ("entrance_angle_deg", p.entrance_angle_deg),
            ("block_coefficient", p.block_coefficient),
            ("parallel_midbody_fraction", p.parallel_midbody_fraction),
        ] {
            if !v.is_finite() {
                return bad(name, v, "must be finite");
            }
        }
        if !(p.length > 0.0) {
            return bad("length", p.length, "must be positive (m)");
        }
        if !(p.breadth > 0.0) {
            return bad("breadth", p.breadth, "must be positive (m)");
        }
        if !(p.draught > 0.0) {
            return bad("draught", p.draught, "must be positive (m)");
        }
        if !(p.depth > p.draught) {
            return bad("depth", p.depth, "the moulded depth must exceed the draught");
        }
        if !(p.stem_angle_deg > 0.0 && p.stem_angle_deg <= 90.0) {
            return bad("stem_angle_deg", p.stem_angle_deg, "must be in (0, 90] degrees from the horizontal");
        }
        if !(p.entrance_angle_deg > 0.0 && p.entrance_angle_deg < 90.0) {
            return bad("entrance_angle_deg", p.entrance_angle_deg, "must be in (0, 90) degrees");
        }
        if !(p.block_coefficient > 0.0 && p.block_coefficient < 1.0) {
            return bad("block_coefficient", p.block_coefficient, "must be in (0, 1)");
        }
        if !(p.parallel_midbody_fraction >= 0.0 && p.parallel_midbody_fraction < 1.0) {
            return bad("parallel_midbody_fraction", p.parallel_midbody_fraction, "must be in [0, 1)");
        }
        if !p.flat_bottom {
            return bad(
                "flat_bottom",
                0.0,
                "false (deadrise) is not implemented: the parametric family has a flat bottom \
                 (seed 002: Uikku has none)",
            );
        }
        let s = Shape::new(p, 1.0);
        if !(s.lf(0.0) > 0.0) {
            return bad(
                "stem_angle_deg",
                p.stem_angle_deg,
                &format!(
                    "the raked stem reaches the keel {:.3} m aft of the forward perpendicular, aft of the \
                     forward shoulder ({:.3} m aft of it): raise the stem angle or shorten the midbody",
                    p.draught * s.cot,
                    s.lf0
                ),
            );
        }
        Ok(())
    }
}

/// Geometry of the family for one exponent n (module header).
#[derive(Debug, Clone, Copy)]
struct Shape {
    l: f64,
    b: f64,
    t: f64,
    d: f64,
    cot: f64,
    tan_a: f64,
    la: f64,
    lf0: f64,
    xs: f64,
    n: f64,
}

impl Shape {
    fn new(p: &HullParticulars, n: f64) -> Shape {
        let phi = p.stem_angle_deg.to_radians();
        let la = 0.5 * (1.0 - p.parallel_midbody_fraction) * p.length;
        Shape {
            l: p.length,
            b: 0.5 * p.breadth,
            t: p.draught,
            d: p.depth,
            cot: if p.stem_angle_deg == 90.0 { 0.0 } else { phi.cos() / phi.sin() },
            tan_a: p.entrance_angle_deg.to_radians().tan(),
            la,
            lf0: la,
            xs: p.length - la,
            n,
        }
    }
    fn lf(&self, z: f64) -> f64 {
        self.lf0 + (z - self.t) * self.cot
    }
    fn x_stem(&self, z: f64) -> f64 {
        self.l + (z - self.t) * self.cot
    }
    fn m(&self, z: f64) -> f64 {
        self.tan_a * self.lf(z) / self.b
    }
    /// Smallest admissible exponent (module header).
    fn n_lo(&self) -> f64 {
        let m = self.m(self.d);
        (0.5 * ((m - 2.0) + (m * m + 2.0 * m).sqrt())).max(1.0)
    }
}

fn fore_f(u: f64, m: f64, n: f64) -> f64 {
    1.0 - (1.0 - u).powf(n) * (1.0 + (n - m) * u)
}

fn aft_g(u: f64, n: f64) -> f64 {
    1.0 - (1.0 - u).powf(n)
}

#[derive(Debug, Clone, Copy)]
enum Station {
    Aft(f64),
    Mid(f64),
    Fore(f64),
}

impl Station {
    /// (x, half-breadth) of the station at height z.
    fn at(self, s: &Shape, z: f64) -> (f64, f64) {
        match self {
            Station::Aft(u) => (u * s.la, s.b * aft_g(u, s.n)),
            Station::Mid(x) => (x, s.b),
            Station::Fore(u) => (s.x_stem(z) - u * s.lf(z), s.b * fore_f(u, s.m(z), s.n)),
        }
    }
}

/// Counts of the mesh (module header).
#[derive(Debug, Clone)]
struct Layout {
    stations: Vec<Station>,
    nb: usize,
    nd: usize,
    levels: Vec<f64>,
}

const GRADING: f64 = 1.5;
const N_HI: f64 = 40.0;

fn layout(p: &HullParticulars, r: HullResolution) -> Result<Layout, HullError> {
    if r.stations < 12 {
        return Err(HullError::InvalidParameter {
            name: "stations",
            value: r.stations as f64,
            message: "at least 12 station intervals are needed".into(),
        });
    }
    if r.points_per_section < 6 {
        return Err(HullError::InvalidParameter {
            name: "points_per_section",
            value: r.points_per_section as f64,
            message: "at least 6 points on the half section are needed".into(),
        });
    }
    if r.stations > 100_000 || r.points_per_section > 100_000 {
        return Err(HullError::InvalidParameter {
            name: "resolution",
            value: (r.stations.max(r.points_per_section)) as f64,
            message: "more than 100,000 stations or points per section".into(),
        });
    }
    let b = 0.5 * p.breadth;
    let s_tot = r.stations;
    let la = 0.5 * (1.0 - p.parallel_midbody_fraction) * p.length;
    let n_end = ((s_tot as f64 * la / p.length).round() as usize).max(3);
    let n_mid = if p.parallel_midbody_fraction > 0.0 { s_tot.saturating_sub(2 * n_end).max(1) } else { 0 };
    let mut stations = Vec::with_capacity(2 * n_end + n_mid + 1);
    for k in 0..n_end {
        stations.push(Station::Aft((k as f64 / n_end as f64).powf(GRADING)));
    }
    let xs = p.length - la;
    if n_mid == 0 {
        stations.push(Station::Mid(la));
    } else {
        for k in 0..=n_mid {
            let f = k as f64 / n_mid as f64;
            stations.push(Station::Mid(if k == n_mid { xs } else { la + f * (xs - la) }));
        }
    }
    for k in (0..n_end).rev() {
        stations.push(Station::Fore((k as f64 / n_end as f64).powf(GRADING)));
    }
    let intervals = r.points_per_section - 1;
    let girth = 2.0 * b + p.depth;
    let nb = ((intervals as f64 * b / girth).round() as usize).max(1);
    let nd = nb;
    let nz = intervals.saturating_sub(nb + nd).max(2);
    let n1 = ((nz as f64 * p.draught / p.depth).round() as usize).clamp(1, nz - 1);
    let n2 = nz - n1;
    let mut levels = Vec::with_capacity(nz + 1);
    for k in 0..=n1 {
        levels.push(if k == n1 { p.draught } else { p.draught * k as f64 / n1 as f64 });
    }
    for k in 1..=n2 {
        levels.push(if k == n2 { p.depth } else { p.draught + (p.depth - p.draught) * k as f64 / n2 as f64 });
    }
    Ok(Layout { stations, nb, nd, levels })
}

/// Raw mesh of the family for the shape `s` (module header).
fn build(s: &Shape, lay: &Layout) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut index: HashMap<[u64; 3], u32> = HashMap::new();
    let mut id = |p: [f64; 3]| -> u32 {
        let p = [p[0] + 0.0, p[1] + 0.0, p[2] + 0.0]; // -0.0 + 0.0 = +0.0: one key per point
        let key = p.map(f64::to_bits);
        *index.entry(key).or_insert_with(|| {
            vertices.push(p);
            (vertices.len() - 1) as u32
        })
    };
    let mut rings: Vec<Vec<u32>> = Vec::with_capacity(lay.stations.len());
    for &st in &lay.stations {
        let (x0, y0) = st.at(s, 0.0);
        let (xd, yd) = st.at(s, s.d);
        let mut half: Vec<[f64; 3]> = Vec::new();
        half.push([x0, 0.0, 0.0]);
        for j in 1..=lay.nb {
            half.push([x0, y0 * (j as f64 / lay.nb as f64), 0.0]);
        }
        for &z in &lay.levels[1..] {
            let (x, y) = if z == s.d { (xd, yd) } else { st.at(s, z) };
            half.push([x, y, z]);
        }
        for j in 1..=lay.nd {
            half.push([xd, yd * (1.0 - j as f64 / lay.nd as f64), s.d]);
        }
        let h = half.len();
        let mut ring: Vec<u32> = half.iter().map(|&p| id(p)).collect();
        for k in (1..h - 1).rev() {
            let p = half[k];
            ring.push(id([p[0], -p[1], p[2]]));
        }
        rings.push(ring);
    }
    let mut triangles = Vec::new();
    let mut push = |t: [u32; 3]| {
        if t[0] != t[1] && t[1] != t[2] && t[2] != t[0] {
            triangles.push(t);
        }
    };
    for w in rings.windows(2) {
        let (r0, r1) = (&w[0], &w[1]);
        let len = r0.len();
        let h = (len + 2) / 2; // points on the half ring, centreline points included
        for j in 0..len {
            let j1 = (j + 1) % len;
            let (a, b, c, d) = (r0[j], r1[j], r1[j1], r0[j1]);
            if j + 1 < h {
                // Port: diagonal b-d, so the triangle along the upper edge d-c keeps the forward
                // edge b-c, which at the stem is the stem line itself.
                push([a, d, b]);
                push([b, d, c]);
            } else {
                // Starboard (ring positions run downward): the mirror image, diagonal a-c.
                push([a, d, c]);
                push([a, c, b]);
            }
        }
    }
    (vertices, triangles)
}

/// Signed volume of raw mesh data (positive when outward).
fn raw_volume(v: &[[f64; 3]], t: &[[u32; 3]]) -> f64 {
    t.iter()
        .map(|&[a, b, c]| {
            let (pa, pb, pc) = (v[a as usize], v[b as usize], v[c as usize]);
            dot(pa, cross(sub(pb, pa), sub(pc, pa)))
        })
        .sum::<f64>()
        / 6.0
}

/// Generates the parametric hull (module header) as a checked closed outward surface.
pub fn generate(p: &HullParticulars, resolution: HullResolution) -> Result<TriSurface, HullError> {
    generate_with_report(p, resolution).map(|(s, _)| s)
}

/// `generate`, also returning the fitted exponent and the achieved block coefficient.
pub fn generate_with_report(
    p: &HullParticulars,
    resolution: HullResolution,
) -> Result<(TriSurface, HullReport), HullError> {
    p.validate()?;
    let lay = layout(p, resolution)?;
    let lbt = p.length * p.breadth * p.draught;
    let cb_of = |n: f64| {
        let s = Shape::new(p, n);
        let (v, t) = build(&s, &lay);
        volume_below(&v, &t, p.draught) / lbt
    };
    let n_lo = Shape::new(p, 1.0).n_lo();
    let n_hi = N_HI.max(2.0 * n_lo);
    let (cb_lo, cb_hi) = (cb_of(n_lo), cb_of(n_hi));
    let target = p.block_coefficient;
    if !(target >= cb_lo && target <= cb_hi) {
        return Err(HullError::InvalidParameter {
            name: "block_coefficient",
            value: target,
            message: format!(
                "not reachable with parallel_midbody_fraction = {} and entrance_angle_deg = {}: this \
                 family gives {cb_lo:.4} to {cb_hi:.4} (a larger midbody fraction raises both limits, a \
                 smaller entrance angle lowers the lower one)",
                p.parallel_midbody_fraction, p.entrance_angle_deg
            ),
        });
    }
    let (mut lo, mut hi) = (n_lo, n_hi);
    let mut n = 0.5 * (lo + hi);
    let mut cb = f64::NAN;
    let mut iterations = 0;
    for it in 1..=100 {
        iterations = it;
        n = 0.5 * (lo + hi);
        cb = cb_of(n);
        if (cb - target).abs() <= 1e-7 * target || hi - lo < 1e-12 {
            break;
        }
        if cb < target {
            lo = n;
        } else {
            hi = n;
        }
    }
    let s = Shape::new(p, n);
    let (v, mut t) = build(&s, &lay);
    if raw_volume(&v, &t) < 0.0 {
        for tri in &mut t {
            tri.swap(1, 2);
        }
    }
    let surface = TriSurface::new(v, t)?;
    let report = HullReport {
        shape_exponent: n,
        block_coefficient: cb,
        iterations,
        achievable_block_coefficient: [cb_lo, cb_hi],
        aft_shoulder_x: s.la,
        fore_shoulder_x: s.xs,
        stem_foot_x: s.x_stem(0.0),
        stem_head_x: s.x_stem(s.d),
        length_overall: s.x_stem(s.d),
        volume: cb * lbt,
        vertex_count: surface.vertices().len(),
        triangle_count: surface.triangles().len(),
    };
    Ok((surface, report))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_functions_meet_their_end_conditions() {
        for &(m, n) in &[(1.9, 2.3), (0.8, 1.2), (2.5, 4.0)] {
            assert_eq!(fore_f(0.0, m, n), 0.0);
            assert!((fore_f(1.0, m, n) - 1.0).abs() < 1e-15);
            let h = 1e-6;
            assert!((fore_f(h, m, n) / h - m).abs() < 1e-4);
            // 1 - F(1 - h) = h^n (1 + (n - m)(1 - h)): slope h^(n-1) (1 + n - m) -> 0 (n > 1).
            let slope = (1.0 - fore_f(1.0 - h, m, n)) / h;
            assert!(slope <= 1.0001 * h.powf(n - 1.0) * (1.0 + n - m) + 1e-9, "{slope}");
        }
        assert_eq!(aft_g(0.0, 2.0), 0.0);
    }

    #[test]
    fn mesh_is_built_outward_without_flipping() -> Result<(), Box<dyn std::error::Error>> {
        let p = HullParticulars::uikku();
        let lay = layout(&p, HullResolution { stations: 40, points_per_section: 12 })?;
        let (v, t) = build(&Shape::new(&p, 2.0), &lay);
        assert!(raw_volume(&v, &t) > 0.0);
        TriSurface::new(v, t)?;
        Ok(())
    }

    #[test]
    fn bad_particulars_are_rejected() {
        let mut p = HullParticulars::uikku();
        p.depth = 9.0;
        assert!(p.validate().unwrap_err().to_string().contains("depth"));
        let mut p = HullParticulars::uikku();
        p.flat_bottom = false;
        assert!(generate(&p, HullResolution::default()).is_err());
        let mut p = HullParticulars::uikku();
        p.stem_angle_deg = 5.0;
        assert!(p.validate().unwrap_err().to_string().contains("stem"));
        let mut p = HullParticulars::uikku();
        p.block_coefficient = 0.99;
        let e = generate(&p, HullResolution { stations: 40, points_per_section: 12 }).unwrap_err();
        assert!(e.to_string().contains("not reachable"), "{e}");
        let mut p = HullParticulars::uikku();
        p.length = f64::NAN;
        assert!(p.validate().is_err());
    }
}
