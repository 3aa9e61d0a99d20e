//! Broken shapes in a scene file are reported with the same locations and messages as ever:
//! an unknown key lists the keys of that shape kind (with `name`), a missing key, a wrong
//! type, an unknown `type` (only solids are allowed in a file), and the loader's own checks;
//! a string where a number goes is read as an expression, and its error says so.

use domains::parse_scene;
use multimodal_planner::MultiModalProblem;

const VALID: &str = include_str!("valid-scene.toml");

/// (what to replace in the valid scene, by what, the whole message).
const CASES: &[(&str, &str, &str)] = &[
    (
        "radius = 0.2\n\n[[bar]]",
        "radius = 0.2\ncolour = 1\n\n[[bar]]",
        "x.toml:22:1: unknown field `colour`, expected one of `name`, `center`, `radius`",
    ),
    (
        "radius = 0.2\n\n[[bar]]",
        "\n\n[[bar]]",
        "x.toml:22:1: missing field `radius`",
    ),
    (
        "type = \"ball\"",
        "type = \"triangle\"",
        "x.toml:24:8: unknown variant `triangle`, expected one of `capsule`, `cuboid`, `ball`",
    ),
    (
        "type = \"ball\"",
        "type = \"segment\"",
        "x.toml:24:8: unknown variant `segment`, expected one of `capsule`, `cuboid`, `ball`",
    ),
    ("type = \"ball\"\n", "", "x.toml:22:1: missing field `type`"),
    (
        "half_extents = [0.1, 0.1] }",
        "half_extents = [0.1, 0.1], angle = true }",
        "x.toml:9:10: invalid type: boolean `true`, expected a number or a number expression (a string such as \"pi/2\")",
    ),
    // A string where a number goes is an expression (over pi and the constants).
    (
        "half_extents = [0.1, 0.1] }",
        "half_extents = [0.1, 0.1], angle = \"x\" }",
        "x.toml:9:10: in \"x\" at character 1: unknown constant 'x' (define it under [constants])",
    ),
    (
        "half_extents = [0.1, 0.1] }",
        "half_extents = [0.1, 0.1], radius = 1.0 }",
        "x.toml:9:10: unknown field `radius`, expected one of `name`, `center`, `half_extents`, `angle`",
    ),
    (
        "radius = 0.03 }",
        "radius = 0.03, name = 3 }",
        "x.toml:15:10: invalid type: integer `3`, expected a string",
    ),
    (
        "shapes = [{ type = \"cuboid\"",
        "shapes = [3, { type = \"cuboid\"",
        "x.toml:9:11: invalid type: integer `3`, expected internally tagged enum ShapeFile",
    ),
    (
        "name = \"rock\"",
        "name = [1]",
        "x.toml:22:1: invalid type: sequence, expected a string",
    ),
    (
        "center = [2.0, 2.0]",
        "center = [2.0]",
        "x.toml:22:1: invalid length 1, expected an array of length 2",
    ),
    (
        "center = [2.0, 2.0]",
        "center = [2.0, 2.0]\nhalf_extents = [1.0, 1.0]",
        "x.toml:22:1: unknown field `half_extents`, expected one of `name`, `center`, `radius`",
    ),
    (
        "half_extents = [0.1, 0.1] }",
        "half_extents = [0.1, -0.1] }",
        "x.toml: body 'base': cuboid half extent must be a finite number > 0, got -0.1",
    ),
    (
        "radius = 0.2\n",
        "radius = inf\n",
        "x.toml: obstacle 'rock': ball radius must be a finite number > 0, got inf",
    ),
];

#[test]
fn shape_errors_keep_their_locations_and_messages() {
    for (from, to, message) in CASES {
        assert!(VALID.contains(from), "{from:?} not in the valid scene");
        let text = VALID.replacen(from, to, 1);
        let err = parse_scene(&text, "x.toml").unwrap_err().to_string();
        assert_eq!(&err, message, "replacing {from:?} by {to:?}");
    }
}

#[test]
fn a_cuboid_angle_defaults_to_zero() {
    let s = parse_scene(VALID, "x.toml").unwrap();
    let base = s.shapes_at(s.start_configuration());
    let text = VALID.replacen(
        "half_extents = [0.1, 0.1] }",
        "half_extents = [0.1, 0.1], angle = 0.0 }",
        1,
    );
    let t = parse_scene(&text, "x.toml").unwrap();
    assert_eq!(base, t.shapes_at(t.start_configuration()));
}
