//! One explicit step of a one-point 8-node brick, in the order OpenRadioss documents for its
//! solid kernel (sforc3.F): gather -> gradient operator and volume -> rate of deformation and
//! spin -> Jaumann rotation -> material -> bulk viscosity and element time step ->
//! hourglass -> internal force. The kernel writes the 8 nodal forces of the element; the
//! solver sums them at the nodes in a fixed order.

use crate::fe::hex8::{self, Vec3};
use crate::fe::lanes::{array, Real};
use crate::fe::material::{contract, eigenvector, largest_eigenvalue, largest_eigenvalue_bound, principal_tension, Material, MaterialPoint, Sym, TensileOutcome};

impl Default for KernelParams {
    /// LS-DYNA-like defaults: viscous FB hourglass Q_H = 0.1, bulk viscosity Q1 = 1.5,
    /// Q2 = 0.06, failed elements eroded.
    fn default() -> Self {
        KernelParams {
            hourglass: HourglassForm::Viscous,
            hourglass_coefficient: 0.1,
            q_quadratic: 1.5,
            q_linear: 0.06,
            erode_failed: true,
        }
    }
}

/// Flanagan-Belytschko hourglass control with the orthogonalised vectors
/// gamma = Gamma - (Gamma . x) b / V (FB 1981; LS-DYNA IHQ=3 / IHQ=5 analogues).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HourglassForm {
    /// Viscous: f = -a_h q, a_h = (Q_H/4) rho V^(2/3) c (LS-DYNA IHQ 1-3; OpenRadioss shvis3).
    Viscous,
    /// Stiffness: Q += k_h dt q, k_h = 0.038 Q_H (K + 4G/3) V^(1/3) (OpenRadioss s_hg5.F,
    /// fe-algorithms.md section 2.2), rotated with the element spin.
    Stiffness,
    /// Physical stabilisation (in the spirit of Belytschko & Bindeman 1993, LS-DYNA IHQ 6): each
    /// hourglass mode carries the elastic energy of its own displacement field in the element's
    /// co-rotational frame, without the parasitic shear of the bending modes, so one brick
    /// bends with its exact stiffness (see `physical_stiffness`). `Q_H` is not used.
    Physical,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelParams {
    pub hourglass: HourglassForm,
    /// Q_H, default 0.1 (LS-DYNA QM / OpenRadioss /PROP/SOLID default).
    pub hourglass_coefficient: f64,
    /// Q1 (quadratic) and Q2 (linear) of q = rho l (Q1^2 l trD^2 - Q2 c trD), trD < 0,
    /// l = V^(1/3); LS-DYNA defaults 1.5 and 0.06, Q1 entering squared.
    pub q_quadratic: f64,
    pub q_linear: f64,
    /// Failed elements are deleted (MAT_013 REM = 0) when true, kept as fluid otherwise.
    pub erode_failed: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ElementState {
    pub mp: MaterialPoint,
    /// Stiffness form: hourglass resultants, one 3-vector per mode (global frame); physical
    /// form: hourglass displacements per mode in the element's co-rotational frame.
    pub hourglass_force: [Vec3; 4],
    pub volume: f64,
    pub volume0: f64,
    pub mass: f64,
    /// Bulk-viscosity pressure of the last step (for output).
    pub viscous_pressure: f64,
    pub internal_energy: f64,
    pub hourglass_energy: f64,
    pub alive: bool,
}

impl ElementState {
    pub fn new(volume0: f64, density: f64) -> Self {
        ElementState {
            mp: MaterialPoint::default(),
            hourglass_force: [[0.0; 3]; 4],
            volume: volume0,
            volume0,
            mass: density * volume0,
            viscous_pressure: 0.0,
            internal_energy: 0.0,
            hourglass_energy: 0.0,
            alive: true,
        }
    }
    pub fn density(&self) -> f64 {
        self.mass / self.volume
    }
}

/// What happened to the element in this step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    None,
    /// The material failed; with erosion on, the element is now deleted.
    Failed,
    /// Non-positive volume: the mesh has inverted here.
    Inverted(f64),
    /// The largest principal stress reached the tensile strength with this principal
    /// direction and the material asks for a discrete crack (`fe::separation`).
    Tension(Vec3),
}

/// Advances one live element by `dt` (velocities at t^{n+1/2}, coordinates at t^{n+1}) and
/// writes its nodal forces (internal + hourglass; the force on the node). Returns the stable
/// element step and the event. `zeta_inertia` is the factor on the inertia of the brick's
/// stretching along zeta (`fe::thickness_inertia`; 1 for the lumped mass alone).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn step<M: Material>(
    mat: &M,
    p: &KernelParams,
    zeta_inertia: f64,
    x: &[Vec3; 8],
    v: &[Vec3; 8],
    dt: f64,
    st: &mut ElementState,
    force: &mut [Vec3; 8],
) -> (f64, Event) {
    *force = [[0.0; 3]; 8];
    if !st.alive {
        return (f64::INFINITY, Event::None);
    }
    // Gradient operator and volume.
    let (grad, vol) = hex8::volume_gradient(x);
    if !(vol > 0.0) {
        return (0.0, Event::Inverted(vol));
    }
    let inv_v = 1.0 / vol;
    let Deformation { lh, d, spin, de } = deformation(v, &grad, inv_v, dt);

    // Jaumann rotation of the deviator: s += (W s - s W) dt.
    let s_old = jaumann_rotate(&st.mp.deviator, spin);
    let p_old = st.mp.pressure;
    st.mp.deviator = s_old;
    st.mp.rotate_crack(spin);
    let failed_now = mat.update(&mut st.mp, &de, vol / st.volume0);

    let rho = st.mass * inv_v;
    let c = (mat.wave_modulus(&st.mp) / rho).sqrt();
    let jac = hex8::centre_jacobian(x);
    let (frame, a) = co_rotational_frame(&jac);
    let (q, dt_element) = viscosity_and_step(p, mat.step_lame(&st.mp), zeta_inertia, x, a, vol, rho, c, &d);
    let power = StressPower { s_old, p_old, q_old: st.viscous_pressure, vol_old: st.volume };
    st.internal_energy += power.work(&st.mp.deviator, st.mp.pressure, q, vol, &de);
    st.volume = vol;
    st.viscous_pressure = q;
    if failed_now && p.erode_failed {
        st.alive = false;
        return (f64::INFINITY, Event::Failed);
    }

    // Hourglass resultants R_a of the four modes, then the nodal forces (`nodal_forces`).
    let hourglass_energy = st.hourglass_energy;
    let shapes = ModeShapes::new(x, v, &lh, (&jac, &frame), dt);
    let (resultants, fibre_tension) = hourglass(mat, p, &shapes, (&frame, a), vol, rho, c, dt, spin, st);
    *force = nodal_forces(&st.mp.deviator, st.mp.pressure + q, &resultants, &shapes.h, &grad, inv_v);
    if st.mp.failed || st.mp.cracked() || !mat.tensile_strength().is_finite() {
        return (dt_element, if failed_now { Event::Failed } else { Event::None });
    }
    // Tensile failure, sampled at the brick's extreme fibres where the physical hourglass form
    // carries its bending (`corner_tension`), else at its centre. It takes effect from the next
    // step (the forces of this one are those of the intact brick), as erosion does.
    let tension = fibre_tension.or_else(|| principal_tension(&st.mp.deviator, st.mp.pressure, mat.tensile_strength()));
    let Some(normal) = tension else {
        return (dt_element, Event::None);
    };
    match mat.tensile_failure(&mut st.mp, normal) {
        TensileOutcome::Separate => return (dt_element, Event::Tension(normal)),
        TensileOutcome::Crack => {
            // The viscous form of a cracked brick keeps its last resultants here: they start
            // from zero.
            st.hourglass_force = [[0.0; 3]; 4];
            return (dt_element, Event::None);
        }
        TensileOutcome::Fail => st.hourglass_force = [[0.0; 3]; 4],
    }
    if p.erode_failed {
        // Deleted before its forces act: nor does its hourglass work of this step count.
        st.hourglass_energy = hourglass_energy;
        st.alive = false;
        *force = [[0.0; 3]; 8];
        return (f64::INFINITY, Event::Failed);
    }
    (dt_element, Event::Failed)
}

/// The deformation of the step: the mid-step velocity gradient L_h (from
/// L = (1/V) sum_I v_I (x) dV/dx_I of v(n+1/2) on x(n+1); with it the hourglass rates take out
/// the linear field of x(n+1/2), `ModeShapes`), the rate of deformation D = sym L_h, the spin
/// increments W dt = [W_yz, W_zx, W_xy] dt of W = skew L_h and the strain increment of L_h
/// (Hughes & Winget 1980; DYNA3D takes the strain rate on the coordinates at n+1/2).
pub(crate) struct Deformation<T> {
    pub lh: [[T; 3]; 3],
    pub d: [T; 6],
    pub spin: [T; 3],
    pub de: [T; 6],
}

/// `Deformation` of the step, objective under the finite rotation of a step. The mid-step
/// gradient is L_h = L (I - (dt/2) L)^-1, exact for a homogeneous motion
/// (x(n+1) = (I + (dt/2) L_h) x(n+1/2)); for a rigid rotation from x(n) to x(n+1) it is
/// exactly skew (the Cayley generator of the rotation), so D = 0. The strain increment D dt is
/// then turned by half the step's spin into the frame of x(n+1), where the stress it is added to
/// is (`jaumann_rotate` by the full spin). On the end-of-step gradient L a spin W alone would
/// stretch the brick at D = -(dt/2) W^2, and an increment left in the mid-step frame feeds a
/// tumbling body's wobble at a rate proportional to dt: a free column tumbling at 16 rad/s
/// gained 15 % of its energy in 2 s with the first and grew without bound after 1 s with the
/// second (tests/spinning_free_column_energy.rs).
#[inline(always)]
pub(crate) fn deformation<T: Real>(v: &[[T; 3]; 8], grad: &[[T; 3]; 8], inv_v: T, dt: T) -> Deformation<T> {
    let mut l = [[T::splat(0.0); 3]; 3];
    for k in 0..8 {
        for i in 0..3 {
            for j in 0..3 {
                l[i][j] = l[i][j] + v[k][i] * grad[k][j];
            }
        }
    }
    let l: [[T; 3]; 3] = array(|i| hex8::scale(l[i], inv_v));
    let half = T::splat(0.5);
    let m: [[T; 3]; 3] = array(|i| array(|j| if i == j { T::splat(1.0) } else { T::splat(0.0) } - half * dt * l[i][j]));
    let m_inv = inverse(&m);
    let lh: [[T; 3]; 3] = array(|i| array(|j| l[i][0] * m_inv[0][j] + l[i][1] * m_inv[1][j] + l[i][2] * m_inv[2][j]));
    let d = [lh[0][0], lh[1][1], lh[2][2], half * (lh[0][1] + lh[1][0]), half * (lh[1][2] + lh[2][1]), half * (lh[2][0] + lh[0][2])];
    let spin = [half * (lh[2][1] - lh[1][2]) * dt, half * (lh[0][2] - lh[2][0]) * dt, half * (lh[1][0] - lh[0][1]) * dt];
    let de = jaumann_rotate(&array(|i| d[i] * dt), spin.map(|w| half * w));
    Deformation { lh, d, spin, de }
}

/// The inverse of a 3 x 3 matrix by its adjugate.
#[inline(always)]
fn inverse<T: Real>(m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
    };
    let adj: [[T; 3]; 3] = array(|i| array(|j| cof(j, i)));
    let inv_det = T::splat(1.0) / (m[0][0] * adj[0][0] + m[0][1] * adj[1][0] + m[0][2] * adj[2][0]);
    array(|i| array(|j| adj[i][j] * inv_det))
}

/// Bulk viscosity (compression only) and the element time step, both with the characteristic
/// length L_e = V / A_max, so that the damping the step allows for is the damping applied (a
/// flat brick would otherwise be over-damped by V^(1/3) / L_e):
///   q = rho L_e Q_s (-tr D),  Q_s = Q2 c + Q1^2 L_e (-tr D)  for tr D < 0,
///   dt_e = min(L_e / (Q_s + sqrt(Q_s^2 + c_n^2)), L_e / c_s)
/// with the free brick's speeds c_n of its normal strains and c_s of its shear
/// (`free_brick_speed` of the edge lengths `edges`: the bulk viscosity damps the first only).
/// Returns (q, dt_e).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn viscosity_and_step<T: Real>(
    p: &KernelParams,
    lame: (f64, f64),
    zeta_inertia: f64,
    x: &[[T; 3]; 8],
    edges: [T; 3],
    vol: T,
    rho: T,
    c: T,
    d: &[T; 6],
) -> (T, T) {
    let zero = T::splat(0.0);
    let tr_d = d[0] + d[1] + d[2];
    let length = vol / hex8::max_face_area(x);
    let q_speed = T::splat(p.q_linear) * c + T::splat(p.q_quadratic) * T::splat(p.q_quadratic) * length * (-tr_d);
    let q = rho * length * q_speed * (-tr_d);
    let (q, q_speed) = (T::select_lt(tr_d, zero, q, zero), T::select_lt(tr_d, zero, q_speed, zero));
    let (c_normal, c_shear) = free_brick_speed(lame, rho, edges, zeta_inertia);
    let dt_element = (length / (q_speed + (q_speed * q_speed + c_normal * c_normal).sqrt())).min(length / c_shear);
    (q, dt_element)
}

/// The state at the start of the step that the stress power needs.
pub(crate) struct StressPower<T> {
    pub s_old: [T; 6],
    pub p_old: T,
    pub q_old: T,
    pub vol_old: T,
}

impl<T: Real> StressPower<T> {
    /// Stress power over the step with the trapezoid of the old and new states (deviator,
    /// pressure and bulk viscosity), as the nodes see the forces of both ends of the step:
    /// V_mid (s_mid : D dt - (p_mid + q_mid) tr(D dt)).
    #[inline(always)]
    pub fn work(&self, s: &[T; 6], pressure: T, q: T, vol: T, de: &[T; 6]) -> T {
        let half = T::splat(0.5);
        let s_mid: [T; 6] = array(|i| half * (s[i] + self.s_old[i]));
        let p_mid = half * (pressure + self.p_old);
        let avg_vol = half * (vol + self.vol_old);
        let q_mid = half * (q + self.q_old);
        avg_vol * (contract(&s_mid, de) - (p_mid + q_mid) * (de[0] + de[1] + de[2]))
    }
}

/// The nodal forces of the stress and the hourglass resultants R_a of the four modes,
///   f_I = -sigma_eff . dV/dx_I - sum_a R_a gamma_aI,  sigma_eff = s - (p + q) I,
/// with gamma_aI = Gamma_aI - (h_a . dV/dx_I) / V (`ModeShapes`) split so that the
/// gradient part joins the stress: f_I = -(sigma_eff - M) . dV/dx_I - sum_a R_a Gamma_aI,
/// M = sum_a R_a (x) h_a / V. `ptot` = p + q.
#[inline(always)]
pub(crate) fn nodal_forces<T: Real>(s: &[T; 6], ptot: T, resultants: &[[T; 3]; 4], h: &[[T; 3]; 4], grad: &[[T; 3]; 8], inv_v: T) -> [[T; 3]; 8] {
    let mut a = [[s[0] - ptot, s[3], s[5]], [s[3], s[1] - ptot, s[4]], [s[5], s[4], s[2] - ptot]];
    for (r, h) in resultants.iter().zip(h) {
        let r = hex8::scale(*r, inv_v);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = a[i][j] - r[i] * h[j];
            }
        }
    }
    let spread = hex8::gamma_spread(resultants);
    let mut force = spread;
    for (f, (g, spread)) in force.iter_mut().zip(grad.iter().zip(&spread)) {
        for i in 0..3 {
            f[i] = -(a[i][0] * g[0] + a[i][1] * g[1] + a[i][2] * g[2]) - spread[i];
        }
    }
    force
}

/// The wave speed c of the element step L_e / c: that of the fastest mode of the brick alone
/// with its own lumped mass (m/8 a node), which bounds the fastest mode of any mesh it is part
/// of (the element eigenvalue theorem, e.g. Hughes, The Finite Element Method, 2000, 9.3). A
/// brick whose nodes are its own (a free corner, a small broken piece) would otherwise go
/// unstable at LS-DYNA's L_e / sqrt((K + 4G/3)/rho) (tests/stable_time_step_small_bodies.rs).
/// For a parallelepiped of edges a_i the uniform normal strains u = eps . x have
///   omega^2 = max eig (4/rho) (lambda w w^T + 2 mu diag(w_i^2)),  w_i = 1/a_i,
/// which Weyl's inequality bounds by (4/rho) (lambda |w|^2 + 2 mu max w_i^2). A uniform shear
/// with its rotation free (u_j = p x_k, u_k = q x_j, strain energy (1/2) V mu (p + q)^2, modal
/// masses m a_k^2 / 4 and m a_j^2 / 4) has omega^2 = (4 mu / rho) (w_j^2 + w_k^2), at most the
/// normal bound's 2 mu max w^2 term; the hourglass modes are slower (the physical form's bending
/// by (4/3) E' / (rho a^2), E' <= lambda + 2 mu). Central differences need omega dt <= 2, so
/// dt = 1 / sqrt(S / rho), S = lambda |w|^2 + 2 mu max w^2, written as L_e / c with
/// c = a_min sqrt(S / rho): for a parallelepiped L_e = a_min, and a distorted brick keeps
/// LS-DYNA's reduction by L_e = V / A_max. For a cube c^2 = 3K / rho, the breathing mode; for
/// the flat bricks of the Uikku sheet (0.8 x 0.8 x 0.52 m) the step is 1.18 times the cube's
/// bound, for 2 x 2 x 0.52 m 1.35 times.
/// With the zeta stretch's inertia raised by the factor s (`fe::thickness_inertia`: the modal
/// mass of eps_zeta times s, the other uniform strains and the shears unchanged) the normal
/// strains' problem is the same with w_zeta^2 / s in place of w_zeta^2, and the shear across
/// the thickness, mu (w_zeta^2 + w_max^2) with the unscaled w, can then be the faster: the step
/// is that of the faster of the two. For the Uikku sheet's bricks at s = 8 the step is 1.43 times as long, set
/// by their normal strains (20.5 against 11.6 GPa/m^2 for the seed 002 ice); for 2 x 2 x 0.52 m
/// bricks 1.93 times, set by the shear (8.7 against 5.7 GPa/m^2).
/// Returned are the two speeds, of the normal strains and of the shear, because the bulk
/// viscosity damps only the first: central differences with a damper on v(n+1/2) need
/// omega dt <= 2 (sqrt(1 + zeta^2) - zeta), which is L_e / (Q + sqrt(Q^2 + c^2)) with
/// zeta = Q / c, while a mode without volume change (the shear above, tr D = 0) is undamped
/// by q and keeps omega dt <= 2, i.e. L_e / c (the hourglass modes have no centre strain
/// either, and are slower). Where the shear is the faster, at s = 8, the step grows against the
/// one that took Q against the shear: 1.12 times for the 1.6-4.2 m x 0.52 m bricks (the shear
/// alone sets it), 1.04 times for the 0.8 x 0.8 x 0.315 m bricks of the 0.63 m sheet (the damped
/// normal strains set it); the 0.8 x 0.8 x 0.52 m bricks, set by their normal strains, keep theirs.
#[inline(always)]
fn free_brick_speed<T: Real>((lambda, mu): (f64, f64), rho: T, edges: [T; 3], zeta_inertia: f64) -> (T, T) {
    let w2: [T; 3] = array(|i| T::splat(1.0) / (edges[i] * edges[i]));
    let mut scaled = w2;
    scaled[2] = scaled[2] / T::splat(zeta_inertia);
    let (lambda, mu) = (T::splat(lambda.max(0.0)), T::splat(mu));
    let normal = lambda * (scaled[0] + scaled[1] + scaled[2]) + T::splat(2.0) * mu * scaled[0].max(scaled[1]).max(scaled[2]);
    let largest_two = w2[0] + w2[1] + w2[2] - w2[0].min(w2[1]).min(w2[2]);
    let a_min = edges[0].min(edges[1]).min(edges[2]);
    (a_min * (normal / rho).sqrt(), a_min * (mu * largest_two / rho).sqrt())
}

/// s <- s + (W s - s W) dt for the spin increments w = W dt (OpenRadioss srota3.F form).
#[inline(always)]
pub(crate) fn jaumann_rotate<T: Real>(s: &[T; 6], [wx, wy, wz]: [T; 3]) -> [T; 6] {
    let [xx, yy, zz, xy, yz, zx] = *s;
    let two = T::splat(2.0);
    [
        xx - two * wz * xy + two * wy * zx,
        yy + two * wz * xy - two * wx * yz,
        zz - two * wy * zx + two * wx * yz,
        xy + wz * (xx - yy) + wy * yz - wx * zx,
        yz + wx * (yy - zz) + wz * zx - wy * xy,
        zx + wy * (zz - xx) + wx * xy - wz * yz,
    ]
}

/// The element's four hourglass modes (Flanagan & Belytschko 1981): h_a = sum_k x_k Gamma_ak
/// of x(n+1) and the mode rates q_a = sum_k v_k gamma_ak of the orthogonalised vectors
/// gamma_ak = Gamma_ak - (h_a . dV/dx_k) / V, evaluated as q_a = sum_k v_k Gamma_ak - L h_a
/// (L the velocity gradient), so that gamma itself is never formed.
///
/// The rates are those of the step's middle, as the strain increment of `deformation`: L_h
/// and h_a(n+1/2) = h_a - (dt/2) sum_k v_k Gamma_ak, taken in the co-rotational frame of
/// x(n+1/2) (`co_rotational_frame` of J(n+1/2) = J - (dt/2) J(v), the centre Jacobian being
/// linear in x) and handed on with the same local components in the frame of x(n+1), where the
/// hourglass displacements they add to live (Hughes & Winget 1980). With the end-of-step L, h
/// and frame (until session 28) a free column of two bricks vibrating at nodal velocities up
/// to 5 m/s gained energy exponentially, up to 34 times in 5 s at scale 0.9 over six random
/// starts, at a rate about proportional to dt^2 (tests/vibrating_free_column_energy.rs); the piece that stopped
/// test 301 at 63.8 s.
pub(crate) struct ModeShapes<T> {
    pub h: [[T; 3]; 4],
    pub rate: [[T; 3]; 4],
}

impl<T: Real> ModeShapes<T> {
    /// The modes of x(n+1) with centre Jacobian and co-rotational frame `(jac, frame)`, the
    /// mid-step gradient `lh` and the velocities v(n+1/2).
    #[inline(always)]
    pub fn new(x: &[[T; 3]; 8], v: &[[T; 3]; 8], lh: &[[T; 3]; 3], (jac, frame): (&[[T; 3]; 3], &[[T; 3]; 3]), dt: T) -> Self {
        let half_dt = T::splat(0.5) * dt;
        let h = hex8::gamma_sums(x);
        let v_gamma = hex8::gamma_sums(v);
        let jac_v = hex8::centre_jacobian(v);
        let (mid, _) = co_rotational_frame(&array(|r| array(|c| jac[r][c] - half_dt * jac_v[r][c])));
        let mut rate = v_gamma;
        for (rate, h) in rate.iter_mut().zip(&h) {
            let h_mid = hex8::sub(*h, hex8::scale(*rate, half_dt));
            let rate_mid = hex8::sub(*rate, [hex8::dot(lh[0], h_mid), hex8::dot(lh[1], h_mid), hex8::dot(lh[2], h_mid)]);
            let local = [hex8::dot(mid[0], rate_mid), hex8::dot(mid[1], rate_mid), hex8::dot(mid[2], rate_mid)];
            *rate = array(|i| frame[0][i] * local[0] + frame[1][i] * local[1] + frame[2][i] * local[2]);
        }
        ModeShapes { h, rate }
    }
}

/// Flanagan-Belytschko hourglass resultants R_a of the four modes (the force on node k is
/// -sum_a R_a gamma_ak); hourglass work goes to `st.hourglass_energy`. Also returns the
/// principal direction where the physical form finds the brick's extreme-fibre stress at the
/// tensile strength (`corner_tension`).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn hourglass<M: Material>(
    mat: &M,
    p: &KernelParams,
    shapes: &ModeShapes<f64>,
    (frame, a): (&[Vec3; 3], Vec3),
    vol: f64,
    rho: f64,
    c: f64,
    dt: f64,
    spin: Vec3,
    st: &mut ElementState,
) -> ([Vec3; 4], Option<Vec3>) {
    // A cracked brick loses the bending stiffness the physical form gives it (the crack is a
    // hinge); its hourglass modes are then only damped, with the viscous form at Q_H (LS-DYNA's
    // default 0.1). Measured: keeping the physical stiffness along the crack instead let a
    // crack front run through the whole Uikku sheet within 0.4 s (docs/fe-model.md).
    if p.hourglass == HourglassForm::Physical && !st.mp.cracked() {
        return physical_hourglass(mat, shapes, (frame, a), vol, dt, st);
    }
    let mut resultants = [[0.0; 3]; 4];
    if p.hourglass_coefficient == 0.0 {
        return (resultants, None);
    }
    // FB's length scale V^(1/3) (computed here: the physical form does not need it).
    let l_q = vol.cbrt();
    let viscous = 0.25 * p.hourglass_coefficient * rho * l_q * l_q * c;
    let stiffness = 0.038 * p.hourglass_coefficient * mat.wave_modulus(&st.mp) * l_q;
    let mut power = 0.0;
    for (mode, resultant) in resultants.iter_mut().enumerate() {
        let rate = shapes.rate[mode];
        *resultant = match p.hourglass {
            HourglassForm::Viscous | HourglassForm::Physical => {
                // The work uses the mean of the last and the new resultant (kept in
                // `hourglass_force`): at the 2 dt ringing of a hourglass mode the two nearly
                // cancel, as they do in the nodal work.
                let new = rate.map(|r| viscous * r);
                let old = std::mem::replace(&mut st.hourglass_force[mode], new);
                power += hex8::dot([0, 1, 2].map(|i| 0.5 * (old[i] - new[i])), rate);
                new
            }
            HourglassForm::Stiffness => {
                let q = &mut st.hourglass_force[mode];
                // Rotate the stored resultant with the element (q += w x q), then increment;
                // the work over the step uses the mean of the old and new resultants.
                let wq = hex8::cross(spin, *q);
                let old = [0, 1, 2].map(|i| q[i] + wq[i]);
                *q = [0, 1, 2].map(|i| old[i] + stiffness * dt * rate[i]);
                power += hex8::dot([0, 1, 2].map(|i| 0.5 * (old[i] - q[i])), rate);
                *q
            }
        };
        power += hex8::dot(*resultant, rate);
    }
    st.hourglass_energy += power * dt;
    (resultants, None)
}

/// Stiffness k_(alpha, i) of hourglass mode alpha for the displacement along local axis i
/// (element edge lengths a along the natural directions). With Q = sum_k u_k gamma_k = 8 delta for
/// u_i = delta * Gamma_alpha, the strain energy (1/2) k Q^2 is that of the mode's physical strain
/// only; the parasitic shear a trilinear brick adds is left out (assumed strain, as in
/// Belytschko & Bindeman 1993):
/// - mode xi_j xi_k on u_j (bending, eps_jj = 2 delta xi_k / a_j): k = E' V / (48 a_j^2),
///   E' = E / (1 - nu^2) (plate bending); the shear gamma_jk is parasitic;
/// - mode xi_j xi_k on the third axis u_m (twist): of the shears gamma_mj and gamma_mk only the
///   one across the longer edge is kept, k = G V / (48 max(a_j, a_k)^2): in a twisted plate the
///   transverse shear across the thin direction cancels against the w field;
/// - mode xi eta zeta on u_i: k = E' V / (144 a_i^2), its shears left out.
#[inline(always)]
pub(crate) fn physical_stiffness<T: Real>(e_plate: f64, g: f64, vol: T, a: [T; 3]) -> [[T; 3]; 4] {
    let inv2: [T; 3] = array(|i| T::splat(1.0) / (a[i] * a[i]));
    let (bend, twist) = (T::splat(e_plate) * vol / T::splat(48.0), T::splat(g) * vol / T::splat(48.0));
    let pairs = [(1, 2), (0, 2), (0, 1)];
    let mut k = [[T::splat(0.0); 3]; 4];
    for (mode, &(j, l)) in pairs.iter().enumerate() {
        for i in 0..3 {
            k[mode][i] = if i == j || i == l { bend * inv2[i] } else { twist * inv2[j].min(inv2[l]) };
        }
    }
    for i in 0..3 {
        k[3][i] = bend * inv2[i] / T::splat(3.0);
    }
    k
}

/// The plate modulus E' = E / (1 - nu^2) of the physical form, from K and G.
#[inline(always)]
pub(crate) fn plate_modulus(kb: f64, g: f64) -> f64 {
    let e = 9.0 * kb * g / (3.0 * kb + g);
    let nu = (3.0 * kb - 2.0 * g) / (6.0 * kb + 2.0 * g);
    e / (1.0 - nu * nu)
}

/// The brick's co-rotational frame (the orthonormalised centre Jacobian columns e1, e2 and
/// e3 = e1 x e2) and its edge lengths a along the natural directions.
#[inline(always)]
pub(crate) fn co_rotational_frame<T: Real>(jac: &[[T; 3]; 3]) -> ([[T; 3]; 3], [T; 3]) {
    let a = hex8::edge_lengths(jac);
    let inv_half_a0 = T::splat(2.0) / a[0];
    let e1 = hex8::scale(jac[0], inv_half_a0);
    let t = hex8::sub(jac[1], hex8::scale(e1, hex8::dot(jac[1], e1)));
    let inv_tn = T::splat(1.0) / hex8::dot(t, t).sqrt();
    let e2 = hex8::scale(t, inv_tn);
    let e3 = hex8::cross(e1, e2);
    ([e1, e2, e3], a)
}

/// The physical form's step for an intact brick: the local hourglass displacements q (in the
/// co-rotational `frame`) grow by dt times the local mode rates, and the resultants are the
/// stiffness times q, back in the global frame. Returns the resultants and the hourglass work
/// of the step (trapezoid in q).
#[inline(always)]
pub(crate) fn physical_resultants<T: Real>(rates: &[[T; 3]; 4], frame: &[[T; 3]; 3], stiffness: &[[T; 3]; 4], dt: T, q: &mut [[T; 3]; 4]) -> ([[T; 3]; 4], T) {
    let half = T::splat(0.5);
    let mut resultants = [[T::splat(0.0); 3]; 4];
    let mut power = T::splat(0.0);
    for (mode, resultant) in resultants.iter_mut().enumerate() {
        let local_rate: [T; 3] = array(|m| hex8::dot(frame[m], rates[mode]));
        let old = q[mode];
        q[mode] = array(|i| old[i] + dt * local_rate[i]);
        let k = stiffness[mode];
        let local_force: [T; 3] = array(|i| k[i] * q[mode][i]);
        let work: [T; 3] = array(|i| k[i] * half * (old[i] + q[mode][i]) * local_rate[i]);
        power = power + (work[0] + work[1] + work[2]);
        *resultant = array(|i| frame[0][i] * local_force[0] + frame[1][i] * local_force[1] + frame[2][i] * local_force[2]);
    }
    (resultants, power * dt)
}

/// The largest amount by which the bending hourglass modes raise an axial stress at a corner
/// of the brick above its centre value: for each local axis the sum of the modes' fibre
/// stresses E' q / (4 a) on it (`corner_tension`).
#[inline(always)]
pub(crate) fn fibre_reach<T: Real>(q: &[[T; 3]; 4], a: [T; 3], e_plate: f64) -> T {
    let amplitude = |mode: usize, axis: usize| T::splat(e_plate) * q[mode][axis] / (T::splat(4.0) * a[axis]);
    let pairs = [(1, 2), (0, 2), (0, 1)];
    let mut reach = [T::splat(0.0); 3];
    for (mode, &(j, l)) in pairs.iter().enumerate() {
        reach[j] = reach[j] + amplitude(mode, j).abs();
        reach[l] = reach[l] + amplitude(mode, l).abs();
    }
    for i in 0..3 {
        reach[i] = reach[i] + amplitude(3, i).abs();
    }
    T::splat(0.0).max(reach[0]).max(reach[1]).max(reach[2])
}

/// Physical hourglass stabilisation: local hourglass displacements, stored in the element's
/// co-rotational frame (orthonormalised centre Jacobian), times `physical_stiffness`. Returns
/// the resultants and `corner_tension` of the new hourglass displacements.
#[inline(always)]
fn physical_hourglass<M: Material>(mat: &M, shapes: &ModeShapes<f64>, (frame, a): (&[Vec3; 3], Vec3), vol: f64, dt: f64, st: &mut ElementState) -> ([Vec3; 4], Option<Vec3>) {
    if st.mp.failed {
        return ([[0.0; 3]; 4], None);
    }
    let g = mat.shear_modulus();
    let e_plate = plate_modulus(mat.bulk_modulus(), g);
    let stiffness = physical_stiffness(e_plate, g, vol, a);
    let (resultants, work) = physical_resultants(&shapes.rate, frame, &stiffness, dt, &mut st.hourglass_force);
    st.hourglass_energy += work;
    let strength = mat.tensile_strength();
    if !strength.is_finite() {
        return (resultants, None);
    }
    let tension = corner_tension(&st.mp, &st.hourglass_force, *frame, a, e_plate, strength);
    (resultants, tension)
}

/// The principal direction at the corner whose largest principal stress is the largest of
/// the 8 stresses `corners`, if it reaches `strength`.
pub(crate) fn worst_corner(corners: &[Sym; 8], strength: f64) -> Option<Vec3> {
    // (sigma_1, deviator, its largest eigenvalue) at the worst corner past the strength.
    let mut best: Option<(f64, Sym, f64)> = None;
    for t in corners {
        let mean = (t[0] + t[1] + t[2]) / 3.0;
        let dev: Sym = [t[0] - mean, t[1] - mean, t[2] - mean, t[3], t[4], t[5]];
        let dev_1 = largest_eigenvalue(&dev);
        let s1 = dev_1 + mean;
        if s1 >= strength && best.as_ref().is_none_or(|(b, _, _)| s1 > *b) {
            best = Some((s1, dev, dev_1));
        }
    }
    best.map(|(_, dev, dev_1)| eigenvector(&dev, dev_1))
}

/// The centre stress of `mp` in the local `frame`: sigma_ab = e_a . sigma . e_b.
fn local_stress(mp: &MaterialPoint, frame: &[Vec3; 3]) -> [[f64; 3]; 3] {
    let sig = mp.deviator;
    let full = [[sig[0] - mp.pressure, sig[3], sig[5]], [sig[3], sig[1] - mp.pressure, sig[4]], [sig[5], sig[4], sig[2] - mp.pressure]];
    std::array::from_fn(|r| std::array::from_fn(|c| (0..3).map(|i| frame[r][i] * (0..3).map(|j| full[i][j] * frame[c][j]).sum::<f64>()).sum()))
}

/// The stress at `corner` in the local frame: the centre stress `local` plus the axial
/// stresses E' q / (4 a) xi of the bending hourglass modes there (`corner_tension`).
fn corner_stress(local: &[[f64; 3]; 3], q: &[Vec3; 4], a: [f64; 3], e_plate: f64, corner: usize) -> Sym {
    let amplitude = |mode: usize, axis: usize| e_plate * q[mode][axis] / (4.0 * a[axis]);
    let pairs = [(1, 2), (0, 2), (0, 1)];
    let xi = [hex8::NATURAL[0][corner], hex8::NATURAL[1][corner], hex8::NATURAL[2][corner]];
    let mut axial = [0.0; 3];
    for (mode, &(j, l)) in pairs.iter().enumerate() {
        axial[j] += amplitude(mode, j) * xi[l];
        axial[l] += amplitude(mode, l) * xi[j];
    }
    for i in 0..3 {
        axial[i] += amplitude(3, i) * xi[(i + 1) % 3] * xi[(i + 2) % 3];
    }
    [local[0][0] + axial[0], local[1][1] + axial[1], local[2][2] + axial[2], local[0][1], local[1][2], local[2][0]]
}

/// The stress at the brick's 8 corners in the global frame, the samples of `corner_tension`
/// (for `fe::nonlocal`): with `bending` (the physical form on an intact brick) the centre
/// stress plus the bending of its hourglass displacements `q`, else the centre stress at every
/// corner. `x` are the brick's nodes at the end of the step, where the element pass sampled.
pub fn corner_stresses(mp: &MaterialPoint, q: &[Vec3; 4], x: &[Vec3; 8], e_plate: f64, bending: bool) -> [Sym; 8] {
    let (frame, a) = co_rotational_frame(&hex8::centre_jacobian(x));
    let local = local_stress(mp, &frame);
    let q = if bending { *q } else { [[0.0; 3]; 4] };
    std::array::from_fn(|corner| {
        let t = corner_stress(&local, &q, a, e_plate, corner);
        let t = [[t[0], t[3], t[5]], [t[3], t[1], t[4]], [t[5], t[4], t[2]]];
        // sigma_ij = sum_ab e_a,i t_ab e_b,j.
        let g = |i: usize, j: usize| (0..3).map(|r| frame[r][i] * (0..3).map(|c| t[r][c] * frame[c][j]).sum::<f64>()).sum::<f64>();
        [g(0, 0), g(1, 1), g(2, 2), g(0, 1), g(1, 2), g(2, 0)]
    })
}

/// An upper bound of the largest principal stress at every one of the 8 `corner_stresses`,
/// cheap beside them (for `fe::nonlocal`'s first filter): the centre's bound
/// `largest_eigenvalue_bound` - p plus, with `bending`, the `fibre_reach` of the hourglass
/// displacements `q`. A corner stress is the centre stress plus a diagonal of axial stresses in
/// the local frame, each at most the reach, so by Weyl's inequality its largest eigenvalue is
/// at most the centre's plus the reach.
pub fn corner_bound(mp: &MaterialPoint, q: &[Vec3; 4], x: &[Vec3; 8], e_plate: f64, bending: bool) -> f64 {
    let centre = largest_eigenvalue_bound(&mp.deviator) - mp.pressure;
    if !bending {
        return centre;
    }
    centre + fibre_reach(q, hex8::edge_lengths(&hex8::centre_jacobian(x)), e_plate)
}

/// Largest principal stress at the brick's 8 corners, where its extreme fibres are: the centre
/// stress plus the axial stresses of the bending hourglass modes, and its direction if it
/// reaches `strength`. Mode xi_j xi_l with local displacements Q = 8 delta (`physical_stiffness`)
/// is the field u_i = delta_i xi_j xi_l, so eps_jj = 2 delta_j xi_l / a_j and
/// eps_ll = 2 delta_l xi_j / a_l; mode xi eta zeta gives eps_ii = 2 delta_i (product of the other
/// two xi) / a_i. The stress added is E' eps_ii, E' = E / (1 - nu^2), the modulus the form bends
/// with (the Poisson coupling of two bending directions and the twist shears are left out).
fn corner_tension(mp: &MaterialPoint, q: &[Vec3; 4], frame: [Vec3; 3], a: [f64; 3], e_plate: f64, strength: f64) -> Option<Vec3> {
    // Cheap bounds first: the corner eigenvalue exceeds the centre's by at most the largest
    // reach, and the centre's is at most `largest_eigenvalue_bound`.
    let reach_max = fibre_reach(q, a, e_plate);
    if largest_eigenvalue_bound(&mp.deviator) - mp.pressure + reach_max < strength {
        return None;
    }
    let centre_1 = largest_eigenvalue(&mp.deviator);
    let sigma_1 = centre_1 - mp.pressure;
    if sigma_1 + reach_max < strength {
        return None;
    }
    if sigma_1 >= strength {
        return Some(eigenvector(&mp.deviator, centre_1));
    }
    let local = local_stress(mp, &frame);
    let n_local = worst_corner(&std::array::from_fn(|corner| corner_stress(&local, q, a, e_plate, corner)), strength)?;
    Some([0, 1, 2].map(|i| (0..3).map(|m| frame[m][i] * n_local[m]).sum::<f64>()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step's deformation of a distorted brick moved by x(n+1) = A x(n) + c: for a rigid
    /// rotation A (0.3 rad about a tilted axis) the strain increment vanishes to round-off and
    /// the spin increments are the Cayley generator 2 (A - I)(A + I)^-1 of A; for a stretch the
    /// strain increment is the mid-step one, (A - I) (I + (A - I)/2)^-1. Reference: Hughes &
    /// Winget (1980), the exact objectivity of the mid-point rule.
    #[test]
    fn the_step_deformation_of_a_rigid_rotation_is_no_strain() {
        let x0: [Vec3; 8] = std::array::from_fn(|k| [hex8::NATURAL[0][k] * 1.0 + 0.1 * hex8::NATURAL[1][k], hex8::NATURAL[1][k] * 0.5, hex8::NATURAL[2][k] * (0.25 + 0.05 * hex8::NATURAL[0][k])]);
        let n = {
            let a = [0.3f64, -0.5, 0.8];
            let len = hex8::dot(a, a).sqrt();
            a.map(|c| c / len)
        };
        let (c, s, th) = (0.3f64.cos(), 0.3f64.sin(), 0.3f64);
        let rot: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let skew = [[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]];
                c * if i == j { 1.0 } else { 0.0 } + s * skew[i][j] + (1.0 - c) * n[i] * n[j]
            })
        });
        let step = |a: [[f64; 3]; 3]| {
            let dt = 1e-3;
            let x1: [Vec3; 8] = std::array::from_fn(|k| std::array::from_fn(|i| hex8::dot(a[i], x0[k]) + 0.2 * i as f64));
            let v: [Vec3; 8] = std::array::from_fn(|k| std::array::from_fn(|i| (x1[k][i] - x0[k][i]) / dt));
            let (grad, vol) = hex8::volume_gradient(&x1);
            deformation(&v, &grad, 1.0 / vol, dt)
        };
        let rigid = step(rot);
        assert!(rigid.de.iter().all(|e| e.abs() < 1e-12), "{:?}", rigid.de);
        // The axial vector of the Cayley generator of a rotation by th about n is 2 tan(th/2) n.
        let expected = n.map(|c| 2.0 * (0.5 * th).tan() * c);
        assert!((0..3).all(|i| (rigid.spin[i] - expected[i]).abs() < 1e-12), "{:?} vs {expected:?}", rigid.spin);
        // A stretch by 1 % along x and 2 % along y: no spin; the mid-step strain increments
        // 2 (a - 1) / (a + 1).
        let stretch = step([[1.01, 0.0, 0.0], [0.0, 1.02, 0.0], [0.0, 0.0, 1.0]]);
        let mid = |a: f64| 2.0 * (a - 1.0) / (a + 1.0);
        let want = [mid(1.01), mid(1.02), 0.0, 0.0, 0.0, 0.0];
        assert!((0..6).all(|i| (stretch.de[i] - want[i]).abs() < 1e-14), "{:?}", stretch.de);
        assert!(stretch.spin.iter().all(|w| w.abs() < 1e-15));
    }

    /// The nonlocal trigger's samples (`corner_stresses`, global frame) are the local trigger's:
    /// for a tilted, bent brick with a mean stress, the worst of them gives the direction and
    /// the threshold `corner_tension` finds.
    #[test]
    fn corner_stresses_are_the_samples_of_the_corner_tension() {
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        // A 2 x 1 x 0.5 brick turned 0.3 rad about z.
        let x: [Vec3; 8] = std::array::from_fn(|k| {
            let p = [hex8::NATURAL[0][k] * 1.0, hex8::NATURAL[1][k] * 0.5, hex8::NATURAL[2][k] * 0.25];
            [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
        });
        let mp = MaterialPoint { deviator: [0.2e5, -0.1e5, -0.1e5, 0.05e5, 0.0, 0.0], pressure: -0.1e5, ..MaterialPoint::default() };
        let q = [[1e-6, 4e-6, 0.0], [3e-6, 0.0, -1e-6], [0.5e-6, 0.0, 0.0], [0.0, 0.0, 0.0]];
        let e_plate = 6e9;
        let (frame, a) = co_rotational_frame(&hex8::centre_jacobian(&x));
        let corners = corner_stresses(&mp, &q, &x, e_plate, true);
        let peak = corners
            .iter()
            .map(|t| {
                let mean = (t[0] + t[1] + t[2]) / 3.0;
                largest_eigenvalue(&[t[0] - mean, t[1] - mean, t[2] - mean, t[3], t[4], t[5]]) + mean
            })
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(corner_tension(&mp, &q, frame, a, e_plate, peak * 1.000001).is_none());
        let local = corner_tension(&mp, &q, frame, a, e_plate, peak * 0.999999).expect("at the peak");
        let mean = worst_corner(&corners, peak * 0.999999).expect("at the peak");
        assert!(hex8::dot(local, mean).abs() > 1.0 - 1e-9, "{local:?} vs {mean:?}");
        // The cheap bound holds every corner's largest principal stress, with and without bending.
        assert!(corner_bound(&mp, &q, &x, e_plate, true) >= peak, "bound {} below {peak}", corner_bound(&mp, &q, &x, e_plate, true));
        let centre_1 = largest_eigenvalue(&mp.deviator) - mp.pressure;
        assert!(corner_bound(&mp, &q, &x, e_plate, false) >= centre_1 - 1e-9);
        // Without bending every corner holds the centre stress.
        let centre = corner_stresses(&mp, &q, &x, e_plate, false);
        let full = [mp.deviator[0] - mp.pressure, mp.deviator[1] - mp.pressure, mp.deviator[2] - mp.pressure, mp.deviator[3], mp.deviator[4], mp.deviator[5]];
        for t in centre {
            for k in 0..6 {
                assert!((t[k] - full[k]).abs() < 1e-9 * 1e5, "{t:?} vs {full:?}");
            }
        }
    }
}
