//! Rigid bodies of the FE mode: a closed, outward-oriented triangle surface (parry3d-f64
//! `TriMesh` with `TriMeshFlags::ORIENTED`, so that its BVH and pseudo-normals give a signed
//! inside test) with a reference point, moved at a prescribed translational and rotational
//! velocity. The contact force and moment (about the reference point) on the body are
//! accumulated each step.

use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};

use crate::fe::hex8::{add, cross, dot, sub, Vec3};

#[derive(Debug, Clone, PartialEq)]
pub struct RigidError(pub String);

impl std::fmt::Display for RigidError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for RigidError {}

pub type Mat3 = [[f64; 3]; 3];

const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

#[derive(Clone)]
pub struct RigidBody {
    pub name: String,
    /// Surface in the body frame.
    pub surface: TriMesh,
    /// World position of the body-frame origin (the reference point), m.
    pub position: Vec3,
    /// World-from-body rotation.
    pub rotation: Mat3,
    /// Prescribed velocity of the reference point, m/s, and angular velocity, rad/s (world).
    pub velocity: Vec3,
    pub angular_velocity: Vec3,
    /// Contact force and moment about the reference point exerted by the ice on the body in
    /// the last step, N and N m.
    pub force: Vec3,
    pub moment: Vec3,
    /// Body-frame x from which the surface counts as the bow (`None`: no split), and the part
    /// of `force` that acted there (contact points at x >= `bow_from_x`), N.
    pub bow_from_x: Option<f64>,
    pub bow_force: Vec3,
}

impl std::fmt::Debug for RigidBody {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RigidBody")
            .field("name", &self.name)
            .field("triangles", &self.surface.indices().len())
            .field("position", &self.position)
            .field("velocity", &self.velocity)
            .finish()
    }
}

impl RigidBody {
    /// A body from a closed, outward-oriented triangle surface given in the body frame.
    pub fn from_triangles(name: &str, vertices: &[Vec3], triangles: Vec<[u32; 3]>, position: Vec3) -> Result<Self, RigidError> {
        let v: Vec<Vector> = vertices.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect();
        let surface = TriMesh::with_flags(v, triangles, TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES)
            .map_err(|e| RigidError(format!("rigid body `{name}`: invalid triangle surface: {e:?}")))?;
        Ok(RigidBody {
            name: name.to_string(),
            surface,
            position,
            rotation: IDENTITY,
            velocity: [0.0; 3],
            angular_velocity: [0.0; 3],
            force: [0.0; 3],
            moment: [0.0; 3],
            bow_from_x: None,
            bow_force: [0.0; 3],
        })
    }

    /// A body from a checked hull surface (parametric hull, STL or OBJ import), body frame =
    /// the hull's frame, its origin placed at `position`.
    pub fn from_surface(name: &str, surface: &crate::hull::TriSurface, position: Vec3) -> Result<Self, RigidError> {
        Self::from_triangles(name, surface.vertices(), surface.triangles().to_vec(), position)
    }

    /// A box with the given half extents, its centre at `centre` (the reference point).
    pub fn cuboid(name: &str, centre: Vec3, half_extents: Vec3) -> Result<Self, RigidError> {
        let [a, b, c] = half_extents;
        let vertices: Vec<Vec3> = (0..8)
            .map(|k| [if k & 1 == 0 { -a } else { a }, if k & 2 == 0 { -b } else { b }, if k & 4 == 0 { -c } else { c }])
            .collect();
        // Outward-oriented faces of the box (two triangles per face).
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let triangles = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
        Self::from_triangles(name, &vertices, triangles, centre)
    }

    pub fn to_local(&self, x: Vec3) -> Vec3 {
        let d = sub(x, self.position);
        let r = &self.rotation;
        [0, 1, 2].map(|j| r[0][j] * d[0] + r[1][j] * d[1] + r[2][j] * d[2])
    }

    pub fn to_world_vector(&self, v: Vec3) -> Vec3 {
        let r = &self.rotation;
        [0, 1, 2].map(|i| dot(r[i], v))
    }

    /// Whether a body-frame point lies on the bow part of the surface (`bow_from_x`).
    pub fn on_bow(&self, local: Vec3) -> bool {
        self.bow_from_x.is_some_and(|x| local[0] >= x)
    }

    /// Whether the world point `x` lies inside the body or outside within `gap` of its surface
    /// (the oriented mesh's pseudo-normals tell inside from outside; the projection looks as
    /// far as the diagonal of the body's box, which every inside point is within).
    pub fn overlaps(&self, x: Vec3, gap: f64) -> bool {
        let aabb = self.surface.local_aabb();
        let reach = (aabb.maxs - aabb.mins).length() + gap;
        let l = self.to_local(x);
        let q = Vector::new(l[0], l[1], l[2]);
        self.surface.project_local_point_with_max_dist(q, false, reach).is_some_and(|p| p.is_inside || (p.point - q).length() <= gap)
    }

    /// Velocity of the body at world point x.
    pub fn velocity_at(&self, x: Vec3) -> Vec3 {
        add(self.velocity, cross(self.angular_velocity, sub(x, self.position)))
    }

    /// World-space bounding box of the surface, inflated by `margin`.
    pub fn world_aabb(&self, margin: f64) -> (Vec3, Vec3) {
        let aabb = self.surface.local_aabb();
        let (mins, maxs) = ([aabb.mins.x, aabb.mins.y, aabb.mins.z], [aabb.maxs.x, aabb.maxs.y, aabb.maxs.z]);
        let (lo, hi) = box_of_corners(mins, maxs, |l| add(self.position, self.to_world_vector(l)));
        (lo.map(|a| a - margin), hi.map(|a| a + margin))
    }

    /// Advances the prescribed motion by dt (rotation by Rodrigues' formula).
    pub fn advance(&mut self, dt: f64) {
        self.position = add(self.position, self.velocity.map(|v| v * dt));
        let w = self.angular_velocity;
        let angle = dot(w, w).sqrt() * dt;
        if angle > 0.0 {
            let k = w.map(|a| a * dt / angle);
            let (s, c) = angle.sin_cos();
            let kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
            let mut step = IDENTITY;
            for i in 0..3 {
                for j in 0..3 {
                    let kk: f64 = (0..3).map(|m| kx[i][m] * kx[m][j]).sum();
                    step[i][j] += s * kx[i][j] + (1.0 - c) * kk;
                }
            }
            let old = self.rotation;
            self.rotation = std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|m| step[i][m] * old[m][j]).sum()));
        }
    }
}

/// Bounding box of the eight corners of the box [lo, hi] mapped by `map` (a change of frame).
fn box_of_corners(lo: Vec3, hi: Vec3, map: impl Fn(Vec3) -> Vec3) -> (Vec3, Vec3) {
    let (mut blo, mut bhi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for k in 0..8 {
        let corner = [0, 1, 2].map(|d| if k & (1 << d) == 0 { lo[d] } else { hi[d] });
        let m = map(corner);
        for d in 0..3 {
            blo[d] = blo[d].min(m[d]);
            bhi[d] = bhi[d].max(m[d]);
        }
    }
    (blo, bhi)
}
