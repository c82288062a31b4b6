//! Geometry of the uniform-gradient 8-node brick (Flanagan & Belytschko 1981, IJNME 17:679).
//!
//! The mean-quadrature gradient operator is b_I = (1/V) dV/dx_I, where V is the exact volume
//! of the trilinear brick. Because V is a cubic in the nodal coordinates, dV/dx_I is a sum of
//! cross products of nodal positions; the closed form below was derived symbolically
//! (sympy, exact integration of det J) for node 0 and carried to the other nodes by the
//! rotations of the cube (`ROTATED`). Summed over the elements around an interior node,
//! dV/dx_I vanishes identically, which is why this operator passes the patch test on
//! distorted meshes (models.md section 3; MacNeal & Harder 1985).

use crate::fe::lanes::{array, Real};

pub type Vec3 = [f64; 3];

/// Local renumbering that carries node 0 to node I by a rotation of the reference cube:
/// row I lists, for k = 0..8, the node that plays the role of k.
const ROTATED: [[usize; 8]; 8] = [
    [0, 1, 2, 3, 4, 5, 6, 7],
    [1, 0, 4, 5, 2, 3, 7, 6],
    [2, 3, 0, 1, 6, 7, 4, 5],
    [3, 2, 6, 7, 0, 1, 5, 4],
    [4, 5, 1, 0, 7, 6, 2, 3],
    [5, 4, 7, 6, 1, 0, 3, 2],
    [6, 7, 3, 2, 5, 4, 0, 1],
    [7, 6, 5, 4, 3, 2, 1, 0],
];

/// Hourglass base vectors Gamma (Flanagan & Belytschko 1981, eq. 21) for the node order
/// of `mesh`: eta*zeta, xi*zeta, xi*eta, xi*eta*zeta.
pub const GAMMA: [[f64; 8]; 4] = [
    [1.0, 1.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0, -1.0],
];

/// sum_k Gamma_ak u_k for the four modes, by a factorisation of `GAMMA`: with
/// A = u0 - u2 - u4 + u6, B = u1 - u3 - u5 + u7, C = u4 - u5 + u6 - u7, D = u0 - u1 + u2 - u3,
/// the sums are (A + B, A - B, C + D, C - D) (16 additions a component instead of 32).
#[inline(always)]
pub fn gamma_sums<T: Real>(u: &[[T; 3]; 8]) -> [[T; 3]; 4] {
    let a = add(sub(u[0], u[2]), sub(u[6], u[4]));
    let b = add(sub(u[1], u[3]), sub(u[7], u[5]));
    let c = add(sub(u[4], u[5]), sub(u[6], u[7]));
    let d = add(sub(u[0], u[1]), sub(u[2], u[3]));
    [add(a, b), sub(a, b), add(c, d), sub(c, d)]
}

/// sum_a Gamma_ak r_a for the eight nodes (the transpose of `gamma_sums`): with a = r0 + r1,
/// b = r0 - r1, c = r2 + r3, d = r2 - r3 the nodes get a + d, b - d, d - a, -(b + d), c - a,
/// -(b + c), a + c, b - c.
#[inline(always)]
pub fn gamma_spread<T: Real>(r: &[[T; 3]; 4]) -> [[T; 3]; 8] {
    let (a, b, c, d) = (add(r[0], r[1]), sub(r[0], r[1]), add(r[2], r[3]), sub(r[2], r[3]));
    let neg = |u: [T; 3]| [-u[0], -u[1], -u[2]];
    [add(a, d), sub(b, d), sub(d, a), neg(add(b, d)), sub(c, a), neg(add(b, c)), add(a, c), sub(b, c)]
}

#[inline(always)]
pub fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
#[inline(always)]
pub fn sub<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline(always)]
pub fn add<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline(always)]
pub fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// a s for a scalar s.
#[inline(always)]
pub fn scale<T: Real>(a: [T; 3], s: T) -> [T; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// Returns (dV/dx_I for I = 0..8, V). Coordinates are taken relative to the centroid to
/// keep round-off independent of where the element sits.
#[inline(always)]
pub fn volume_gradient<T: Real>(x: &[[T; 3]; 8]) -> ([[T; 3]; 8], T) {
    let mut c = [T::splat(0.0); 3];
    for p in x {
        c = add(c, *p);
    }
    let c = scale(c, T::splat(0.125));
    let p: [[T; 3]; 8] = array(|k| sub(x[k], c));
    // dV/dx_0 = (1/12) [p1 x (p4 + p5 - p2 - p3) + p3 x (p2 - p4 - p7) + p4 x (p7 - p5)],
    // written out for every node with the renumbering of `ROTATED` (unrolled by the macro).
    macro_rules! node_gradient {
        ($r:expr) => {{
            let r = $r;
            let t1 = cross(p[r[1]], sub(add(p[r[4]], p[r[5]]), add(p[r[2]], p[r[3]])));
            let t2 = cross(p[r[3]], sub(p[r[2]], add(p[r[4]], p[r[7]])));
            let t3 = cross(p[r[4]], sub(p[r[7]], p[r[5]]));
            scale(add(add(t1, t2), t3), T::splat(1.0 / 12.0))
        }};
    }
    let grad = [
        node_gradient!(ROTATED[0]),
        node_gradient!(ROTATED[1]),
        node_gradient!(ROTATED[2]),
        node_gradient!(ROTATED[3]),
        node_gradient!(ROTATED[4]),
        node_gradient!(ROTATED[5]),
        node_gradient!(ROTATED[6]),
        node_gradient!(ROTATED[7]),
    ];
    // Euler's theorem for the homogeneous cubic V: V = (1/3) sum_I x_I . dV/dx_I.
    let mut vol = dot(grad[0], p[0]);
    for k in 1..8 {
        vol = vol + dot(grad[k], p[k]);
    }
    (grad, vol / T::splat(3.0))
}

/// Natural coordinates of the 8 nodes (xi, eta, zeta).
pub const NATURAL: [[f64; 8]; 3] = [
    [-1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0],
    [-1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0],
];

/// Columns of the Jacobian at the brick's centre, dx/dxi_m = (1/8) sum_k xi_mk x_k.
#[inline(always)]
pub fn centre_jacobian<T: Real>(x: &[[T; 3]; 8]) -> [[T; 3]; 3] {
    let mut jac = [[T::splat(0.0); 3]; 3];
    for (m, c) in jac.iter_mut().enumerate() {
        for k in 0..8 {
            for i in 0..3 {
                c[i] = c[i] + T::splat(0.125 * NATURAL[m][k]) * x[k][i];
            }
        }
    }
    jac
}

/// Edge lengths of the brick along its natural directions, a_m = 2 |dx/dxi_m| from the centre
/// Jacobian (for a parallelepiped, its edges).
#[inline(always)]
pub fn edge_lengths<T: Real>(jac: &[[T; 3]; 3]) -> [T; 3] {
    array(|m| T::splat(2.0) * dot(jac[m], jac[m]).sqrt())
}

/// Largest face area, for the characteristic length L_e = V / A_max (LS-DYNA solids).
#[inline(always)]
pub fn max_face_area<T: Real>(x: &[[T; 3]; 8]) -> T {
    let mut max_sq = T::splat(0.0);
    for f in &crate::fe::mesh::HEX_FACES {
        let n = cross(sub(x[f[2]], x[f[0]]), sub(x[f[3]], x[f[1]]));
        max_sq = max_sq.max(dot(n, n));
    }
    T::splat(0.5) * max_sq.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_cube() -> [Vec3; 8] {
        [
            [0., 0., 0.],
            [1., 0., 0.],
            [1., 1., 0.],
            [0., 1., 0.],
            [0., 0., 1.],
            [1., 0., 1.],
            [1., 1., 1.],
            [0., 1., 1.],
        ]
    }

    /// A sheared, stretched brick has the volume of the parallelepiped: det of the edge vectors.
    #[test]
    fn parallelepiped_volume() {
        let a = [2.0, 0.1, 0.0];
        let b = [0.3, 1.5, 0.2];
        let c = [0.1, -0.2, 0.7];
        let x: [Vec3; 8] = std::array::from_fn(|k| {
            let (i, j, l) = ([0., 1., 1., 0., 0., 1., 1., 0.][k], [0., 0., 1., 1., 0., 0., 1., 1.][k], (k / 4) as f64);
            [0, 1, 2].map(|d| 5.0 + i * a[d] + j * b[d] + l * c[d])
        });
        let (_, v) = volume_gradient(&x);
        assert!((v - dot(a, cross(b, c))).abs() < 1e-12 * v);
    }

    /// The gradient operator reproduces the gradient of a linear field exactly:
    /// sum_I u_I (x) b_I = grad(u) V, here for u = x (identity).
    #[test]
    fn gradient_of_linear_field_on_distorted_brick() {
        let mut x = unit_cube();
        x[6] = [1.3, 1.1, 1.2];
        x[1] = [0.9, -0.1, 0.05];
        let (g, v) = volume_gradient(&x);
        for i in 0..3 {
            for j in 0..3 {
                let s: f64 = (0..8).map(|k| x[k][i] * g[k][j]).sum::<f64>() / v;
                assert!((s - if i == j { 1.0 } else { 0.0 }).abs() < 1e-13, "{i}{j}: {s}");
            }
        }
        // Hourglass vectors of a brick are orthogonal to its linear fields after
        // Flanagan-Belytschko projection; the raw Gamma are orthogonal to constants.
        for gam in GAMMA {
            assert_eq!(gam.iter().sum::<f64>(), 0.0);
        }
    }

    /// The factorised sums are the products with `GAMMA` and its transpose (exact on integers).
    #[test]
    fn gamma_sums_and_spread_are_the_gamma_products() {
        let u: [Vec3; 8] = std::array::from_fn(|k| [k as f64, (k * k) as f64 - 7.0, (3 * k % 5) as f64]);
        let sums = gamma_sums(&u);
        for (mode, gam) in GAMMA.iter().enumerate() {
            let direct: Vec3 = std::array::from_fn(|i| (0..8).map(|k| gam[k] * u[k][i]).sum());
            assert_eq!(sums[mode], direct);
        }
        let r: [Vec3; 4] = std::array::from_fn(|m| [m as f64 + 1.0, 2.0 * m as f64 - 3.0, (m * m) as f64]);
        let spread = gamma_spread(&r);
        for k in 0..8 {
            let direct: Vec3 = std::array::from_fn(|i| (0..4).map(|m| GAMMA[m][k] * r[m][i]).sum());
            assert_eq!(spread[k], direct);
        }
    }
}
