//! What the collision tests (`collision.rs`, `contact.rs`) share: one geometry of each kind
//! for a robot link (URDF) and for an obstacle, each reaching 0.1 from its centre along x
//! (cylinders and capsules along z).

/// A link geometry of each kind (box, cylinder, sphere, capsule), as URDF.
pub const ROBOT_GEOMETRIES: [&str; 4] = [
    "<box size=\"0.2 0.2 0.2\"/>",
    "<cylinder radius=\"0.1\" length=\"0.2\"/>",
    "<sphere radius=\"0.1\"/>",
    "<capsule radius=\"0.1\" length=\"0.1\"/>",
];

/// An obstacle geometry of each kind.
pub const OBSTACLE_GEOMETRIES: [robot3d::Geometry; 4] = [
    robot3d::Geometry::Box {
        half_extents: [0.1; 3],
    },
    robot3d::Geometry::Cylinder {
        radius: 0.1,
        half_length: 0.1,
    },
    robot3d::Geometry::Sphere { radius: 0.1 },
    robot3d::Geometry::Capsule {
        radius: 0.1,
        half_length: 0.05,
    },
];
