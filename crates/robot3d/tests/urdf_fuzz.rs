//! A structure-aware fuzz harness for URDF files on the stable toolchain (issue 18), as a
//! proptest property: the shipped robots are read into an element tree and mutated where
//! they have structure: a number of `xyz`, `rpy`, `axis`, `<limit>` or a geometry replaced
//! by an edge value (0, -1, 1e6 + 1, 1e50, 1e308, NaN, inf, -inf, empty, garbage) or scaled
//! by 1e7; an element (link, joint, parent, child, collision, geometry, origin, axis,
//! limit, shape) duplicated or removed; a name swapped for another name of the file; an
//! attribute removed; a joint type changed; a joint cycle made; a geometry turned into a
//! mesh pointing nowhere (or at a file that is no mesh); a chain of up to 1100 links
//! appended.
//!
//! The property for every case: loading never panics and returns a typed `UrdfError` or a
//! robot within 2 s; an accepted robot's numbers are finite and inside
//! `robot3d::urdf_limits` (poses and joint limits within `MAX_COORDINATE`, sizes in
//! (0, `MAX_SIZE`], lower <= upper, at most `MAX_LINKS` links and `MAX_SHAPES` shapes);
//! forward kinematics and the collision checks (`is_valid`, `collisions`) of an accepted
//! robot at a sampled configuration (inside the bounds, at them, or at a floating body far
//! away) never panic and give finite link poses, within 2 s; and the process's peak memory
//! stays under 1.5 GiB.
//!
//! Cases: `LEADPLAN_FUZZ_CASES` (default 96), stream: `LEADPLAN_FUZZ_SEED`, shared with
//! `crates/leadplan/tests/fuzz.rs` (see `tests/support/fuzz_runner.rs`). The long mode:
//! `LEADPLAN_FUZZ_CASES=100000 cargo test --release -p robot3d --test urdf_fuzz`.

#[path = "../../../tests/support/fuzz_runner.rs"]
mod fuzz_runner;

use fuzz_runner::{Document, Mutation, fuzz_documents, memory_ok, paths};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot3d::urdf_limits::{MAX_COORDINATE, MAX_LINKS, MAX_SHAPES, MAX_SIZE};
use robot3d::{Collider, Frames, Geometry, JointKind, Obstacle, Robot, Transform, shipped};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

/// The longest a load, or forward kinematics with the collision checks, may take.
const BUDGET: Duration = Duration::from_secs(2);

/// An XML element of a URDF (comments and text dropped: URDF keeps everything in
/// attributes).
#[derive(Debug, Clone)]
struct Element {
    tag: String,
    attrs: Vec<(String, String)>,
    children: Vec<Element>,
}

impl Element {
    fn new(tag: &str, attrs: &[(&str, &str)]) -> Element {
        Element {
            tag: tag.to_string(),
            attrs: attrs
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect(),
            children: Vec::new(),
        }
    }

    fn read(node: roxmltree::Node) -> Element {
        Element {
            tag: node.tag_name().name().to_string(),
            attrs: node
                .attributes()
                .map(|a| (a.name().to_string(), a.value().to_string()))
                .collect(),
            children: node
                .children()
                .filter(|c| c.is_element())
                .map(Element::read)
                .collect(),
        }
    }

    fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    fn set(&mut self, name: &str, value: &str) {
        match self.attrs.iter_mut().find(|(k, _)| k == name) {
            Some((_, v)) => *v = value.to_string(),
            None => self.attrs.push((name.to_string(), value.to_string())),
        }
    }

    fn write(&self, out: &mut String) {
        let escape = |v: &str| {
            v.replace('&', "&amp;")
                .replace('<', "&lt;")
                .replace('"', "&quot;")
        };
        out.push('<');
        out.push_str(&self.tag);
        for (k, v) in &self.attrs {
            out.push_str(&format!(" {k}=\"{}\"", escape(v)));
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
            return;
        }
        out.push_str(">\n");
        for c in &self.children {
            c.write(out);
        }
        out.push_str(&format!("</{}>\n", self.tag));
    }

    /// Paths (child indices) of the elements `pick` accepts, in document order.
    fn find(&self, pick: &dyn Fn(&Element) -> bool) -> Vec<Vec<usize>> {
        paths(self, &|e| e.children.iter().collect(), pick)
    }

    fn at(&mut self, path: &[usize]) -> &mut Element {
        path.iter().fold(self, |e, &i| &mut e.children[i])
    }

    fn get(&self, path: &[usize]) -> &Element {
        path.iter().fold(self, |e, &i| &e.children[i])
    }

    /// The `link` of this joint's `<parent>` or `<child>` (`role`).
    fn link_of(&self, role: &str) -> Option<String> {
        self.children
            .iter()
            .find(|c| c.tag == role)
            .and_then(|c| c.attr("link"))
            .map(str::to_string)
    }
}

/// Attributes holding numbers the model reads (and two it parses but does not use).
const NUMERIC: [&str; 9] = [
    "xyz", "rpy", "lower", "upper", "size", "radius", "length", "effort", "velocity",
];
/// Elements duplicated or removed.
const STRUCTURAL: [&str; 13] = [
    "link",
    "joint",
    "parent",
    "child",
    "collision",
    "geometry",
    "origin",
    "axis",
    "limit",
    "box",
    "cylinder",
    "sphere",
    "capsule",
];
/// Tokens a number is replaced by.
const EDGE: [&str; 24] = [
    "0", "-0", "-1", "1", "0.5", "1e6", "1000001", "-1000001", "1e50", "-1e50", "1e308", "-1e308",
    "1e-300", "NaN", "nan", "inf", "-inf", "+inf", "", "garbage", "0x10", "1e", "3.1.4", "1 2",
];
/// Joint types a joint is changed to.
const TYPES: [&str; 9] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "spherical",
    "",
    "ball",
];
/// Mesh file names: missing, a folder, a device, a URL, and a file that exists (the URDF
/// itself, resolved against `robots/`).
const MESHES: [&str; 7] = [
    "meshes/nowhere.stl",
    "",
    "/",
    "/dev/null",
    "file:///no/such/mesh.dae",
    "package://robot/mesh.stl",
    "arm7.urdf",
];

/// The names of a document (link and joint names and the links joints name).
fn names(doc: &Element) -> Vec<String> {
    let mut out = Vec::new();
    for path in doc.find(&|_| true) {
        let e = doc.get(&path);
        out.extend(
            ["name", "link"]
                .iter()
                .filter_map(|k| e.attr(k).map(str::to_string)),
        );
    }
    out
}

/// The (element path, attribute index) of every attribute `pick` accepts.
fn attributes(doc: &Element, pick: &dyn Fn(&str) -> bool) -> Vec<(Vec<usize>, usize)> {
    let mut out = Vec::new();
    for path in doc.find(&|_| true) {
        let e = doc.get(&path);
        for (i, (k, _)) in e.attrs.iter().enumerate() {
            if pick(k) {
                out.push((path.clone(), i));
            }
        }
    }
    out
}

/// The number of mutation kinds [`mutate`] knows.
const KINDS: u8 = 11;

/// Applies `m` to `doc` (a no-op when the document has nothing of the kind).
fn mutate(doc: &mut Element, m: Mutation, names: &[String]) {
    let elements = |doc: &Element, tags: &[&str]| doc.find(&|e| tags.contains(&e.tag.as_str()));
    match m.kind {
        // A number: one token replaced by an edge value, the whole attribute, or scaled.
        0..=2 => {
            let found = attributes(doc, &|k| NUMERIC.contains(&k));
            let Some((path, i)) = pick(&found, m.at) else {
                return;
            };
            let value = &mut doc.at(&path).attrs[i].1;
            let mut tokens: Vec<String> = value.split_whitespace().map(str::to_string).collect();
            let edge = EDGE[m.with % EDGE.len()].to_string();
            match (m.kind, tokens.len()) {
                (0, n) if n > 0 => tokens[m.with % n] = edge,
                (2, _) => {
                    for t in &mut tokens {
                        *t = t
                            .parse::<f64>()
                            .map_or(t.clone(), |v| format!("{:e}", v * 1e7 + 1.0));
                    }
                }
                _ => tokens = vec![edge],
            }
            *value = tokens.join(" ");
        }
        // An element duplicated (next to itself) or removed.
        3 | 4 => {
            let found = elements(doc, &STRUCTURAL);
            let Some(path) = pick(&found, m.at) else {
                return;
            };
            let (last, parent) = path.split_last().expect("not the root");
            let parent = doc.at(parent);
            if m.kind == 3 {
                let copy = parent.children[*last].clone();
                parent.children.insert(*last + 1, copy);
            } else {
                parent.children.remove(*last);
            }
        }
        // A name swapped for another of the file.
        5 => {
            let found = attributes(doc, &|k| k == "name" || k == "link");
            let Some((path, i)) = pick(&found, m.at) else {
                return;
            };
            let pool = ["", "world", "fuzz"];
            let name = match m.with % (names.len() + pool.len()) {
                k if k < names.len() => names[k].clone(),
                k => pool[k - names.len()].to_string(),
            };
            doc.at(&path).attrs[i].1 = name;
        }
        // An attribute removed.
        6 => {
            let found = attributes(doc, &|_| true);
            let Some((path, i)) = pick(&found, m.at) else {
                return;
            };
            doc.at(&path).attrs.remove(i);
        }
        // A joint type changed.
        7 => {
            let found = elements(doc, &["joint"]);
            let Some(path) = pick(&found, m.at) else {
                return;
            };
            doc.at(&path).set("type", TYPES[m.with % TYPES.len()]);
        }
        8 => make_cycle(doc, m),
        // A geometry made a mesh.
        9 => {
            let found = elements(doc, &["geometry"]);
            let Some(path) = pick(&found, m.at) else {
                return;
            };
            let mesh = Element::new("mesh", &[("filename", MESHES[m.with % MESHES.len()])]);
            doc.at(&path).children = vec![mesh];
        }
        _ => append_chain(doc, m),
    }
}

fn pick<T: Clone>(found: &[T], at: usize) -> Option<T> {
    (!found.is_empty()).then(|| found[at % found.len()].clone())
}

/// A joint's parent made its own child, or a new joint from a joint's child back to the
/// root link (every link then has a parent: a cycle).
fn make_cycle(doc: &mut Element, m: Mutation) {
    let joints = doc.find(&|e| e.tag == "joint");
    let Some(path) = pick(&joints, m.at) else {
        return;
    };
    let child = doc.get(&path).link_of("child");
    let root = doc.get(&joints[0]).link_of("parent");
    let (Some(child), Some(root)) = (child, root) else {
        return;
    };
    if m.with % 2 == 0 {
        if let Some(parent) = doc
            .at(&path)
            .children
            .iter_mut()
            .find(|c| c.tag == "parent")
        {
            parent.set("link", &child);
        }
        return;
    }
    let mut cycle = Element::new("joint", &[("name", "fuzz_cycle"), ("type", "fixed")]);
    cycle.children = vec![
        Element::new("parent", &[("link", &child)]),
        Element::new("child", &[("link", &root)]),
    ];
    doc.children.push(cycle);
}

/// A chain of 100, 1000 or 1100 copies of a link (with its collision shapes) on fixed
/// joints, hung from the first link: deep trees, and the count limits.
fn append_chain(doc: &mut Element, m: Mutation) {
    let links = doc.find(&|e| e.tag == "link");
    let Some(path) = pick(&links, m.at) else {
        return;
    };
    let template = doc.get(&path).clone();
    let Some(mut parent) = doc.get(&links[0]).attr("name").map(str::to_string) else {
        return;
    };
    let n = [100, 1000, 1100][m.with % 3];
    for k in 0..n {
        let name = format!("fuzz_chain{k}");
        let mut link = template.clone();
        link.set("name", &name);
        let mut joint = Element::new(
            "joint",
            &[("name", &format!("fuzz_fixed{k}")), ("type", "fixed")],
        );
        joint.children = vec![
            Element::new("parent", &[("link", &parent)]),
            Element::new("child", &[("link", &name)]),
            Element::new("origin", &[("xyz", "0.1 0 0"), ("rpy", "0 0 0.1")]),
        ];
        doc.children.push(link);
        doc.children.push(joint);
        parent = name;
    }
}

/// The shipped robots as element trees, with their names.
fn shipped_docs() -> Vec<Document<Element>> {
    shipped::names()
        .map(|name| {
            let text = shipped::urdf(name).expect("shipped");
            let xml = roxmltree::Document::parse(text).expect("shipped URDF parses");
            let doc = Element::read(xml.root_element());
            let names = names(&doc);
            (name.to_string(), doc, names)
        })
        .collect()
}

/// Whether every number of an accepted robot is finite and inside the documented limits;
/// the first violation otherwise.
fn check_ranges(robot: &Robot) -> Result<(), String> {
    let within = |v: f64, limit: f64| v.is_finite() && v.abs() <= limit;
    let pose_ok = |t: &Transform| {
        t.translation.iter().all(|&v| within(v, MAX_COORDINATE))
            && t.rotation
                .0
                .iter()
                .flatten()
                .all(|&v| within(v, 1.0 + 1e-9))
    };
    let links = robot.links();
    if links.len() > MAX_LINKS || robot.joints().len() + 1 != links.len() {
        return Err(format!(
            "{} links, {} joints",
            links.len(),
            robot.joints().len()
        ));
    }
    for j in robot.joints() {
        let (lower, upper) = j.limits;
        let axis_norm = j.axis.iter().map(|v| v * v).sum::<f64>().sqrt();
        let limits_ok = match j.kind {
            JointKind::Revolute | JointKind::Prismatic | JointKind::Continuous => {
                within(lower, MAX_COORDINATE) && within(upper, MAX_COORDINATE) && lower <= upper
            }
            JointKind::Fixed | JointKind::Floating => true,
        };
        if !pose_ok(&j.origin) || !limits_ok || (axis_norm - 1.0).abs() > 1e-9 {
            return Err(format!("joint {j:?}"));
        }
    }
    let shapes: Vec<_> = links.iter().flat_map(|l| &l.collision).collect();
    if shapes.len() > MAX_SHAPES {
        return Err(format!("{} shapes", shapes.len()));
    }
    let size = |v: f64| v > 0.0 && within(v, MAX_SIZE);
    for s in shapes {
        let ok = match s.geometry {
            Geometry::Box { half_extents } => half_extents.iter().all(|&h| size(2.0 * h)),
            Geometry::Cylinder {
                radius,
                half_length,
            } => size(radius) && size(2.0 * half_length),
            Geometry::Sphere { radius } => size(radius),
            Geometry::Capsule {
                radius,
                half_length,
            } => size(radius) && (half_length == 0.0 || size(2.0 * half_length)),
        };
        if !ok || !pose_ok(&s.origin) {
            return Err(format!("shape {s:?}"));
        }
    }
    match robot
        .coordinates()
        .iter()
        .find(|c| c.lower.is_nan() || c.upper.is_nan() || c.lower > c.upper)
    {
        Some(c) => Err(format!("coordinate {c:?}")),
        None => Ok(()),
    }
}

/// A configuration of `robot` from `seed`: each coordinate at a bound or inside its box
/// (a floating body's position up to `MAX_COORDINATE` away), quaternions of any length.
fn sample(robot: &Robot, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut q: Vec<f64> = robot
        .coordinates()
        .iter()
        .map(|c| {
            let lower = c.lower.max(-MAX_COORDINATE);
            let upper = c.upper.min(MAX_COORDINATE);
            match rng.random_range(0..4) {
                0 => lower,
                1 => upper,
                _ => rng.random_range(lower..=upper),
            }
        })
        .collect();
    for start in robot.floating_starts() {
        for v in &mut q[start + 3..start + 7] {
            *v = rng.random_range(-1.0..=1.0);
        }
        q[start + 3] += 2.0; // never the zero quaternion
    }
    q
}

/// Forward kinematics and the collision checks of `robot` at `q`; the first non-finite
/// link pose otherwise.
fn kinematics_and_collisions(robot: &Robot, q: &[f64]) -> Result<(), String> {
    let mut frames = Frames::new(robot);
    robot
        .forward_kinematics(q, &mut frames)
        .map_err(|e| e.to_string())?;
    if let Some((l, t)) = frames.poses().iter().enumerate().find(|(_, t)| {
        !t.translation
            .iter()
            .chain(t.rotation.0.iter().flatten())
            .all(|v| v.is_finite())
    }) {
        return Err(format!("link {l} pose {t:?}"));
    }
    let table = Obstacle {
        name: "table".into(),
        pose: Transform::from_xyz_rpy([0.5, 0.0, 0.2], [0.0, 0.0, 0.3]),
        geometry: Geometry::Box {
            half_extents: [0.5, 0.5, 0.02],
        },
    };
    let post = Obstacle {
        name: "post".into(),
        pose: Transform::from_xyz_rpy([0.0, 0.3, 0.5], [0.0; 3]),
        geometry: Geometry::Capsule {
            radius: 0.05,
            half_length: 0.5,
        },
    };
    let collider =
        Collider::new(robot.clone(), vec![table, post], &[]).map_err(|e| e.to_string())?;
    let valid = collider.is_valid(q);
    let contacts = collider.collisions(q).map_err(|e| e.to_string())?;
    if valid != contacts.is_empty() {
        return Err(format!("is_valid {valid} but contacts {contacts:?}"));
    }
    Ok(())
}

/// The property on one mutated text: typed error or a checked robot, in time and memory.
/// Returns whether the robot was accepted.
fn check_case(name: &str, text: &str, seed: u64) -> Result<bool, TestCaseError> {
    let file = format!("robots/{name}-fuzzed.urdf");
    let started = Instant::now();
    let loaded = catch_unwind(|| Robot::from_urdf_str(text, &file));
    let took = started.elapsed();
    prop_assert!(loaded.is_ok(), "loading panicked");
    prop_assert!(took <= BUDGET, "load took {took:?}");
    let Ok(Ok(robot)) = loaded else {
        return Ok(false);
    };
    if let Err(e) = check_ranges(&robot) {
        return Err(TestCaseError::fail(format!("accepted out of range: {e}")));
    }
    let q = sample(&robot, seed);
    let started = Instant::now();
    let checked = catch_unwind(AssertUnwindSafe(|| kinematics_and_collisions(&robot, &q)));
    let took = started.elapsed();
    match checked {
        Err(_) => {
            return Err(TestCaseError::fail(format!(
                "kinematics or collision panicked at {q:?}"
            )));
        }
        Ok(Err(e)) => return Err(TestCaseError::fail(format!("at {q:?}: {e}"))),
        Ok(Ok(())) => {}
    }
    prop_assert!(took <= BUDGET, "kinematics and collisions took {took:?}");
    let (memory_ok, kb) = memory_ok();
    prop_assert!(memory_ok, "peak memory {kb} KiB");
    Ok(true)
}

/// A mutated text of one shipped robot.
fn mutated_text(doc: &Element, muts: &[Mutation], names: &[String]) -> String {
    let mut doc = doc.clone();
    for &m in muts {
        mutate(&mut doc, m, names);
    }
    let mut text = String::from("<?xml version=\"1.0\"?>\n");
    doc.write(&mut text);
    text
}

#[test]
fn fuzz_urdf_files() {
    let check = |name: &str, doc: &Element, names: &[String], muts: &[Mutation], seed| {
        check_case(name, &mutated_text(doc, muts, names), seed)
    };
    fuzz_documents("URDF", 4, &shipped_docs(), KINDS, any::<u64>(), check);
}

#[test]
fn unmutated_shipped_robots_pass_the_property() {
    // The harness itself: the shipped robots, written back from the element tree, load and
    // pass every check (so a finding is the mutation's, not the writer's).
    for (name, doc, _) in shipped_docs() {
        let text = mutated_text(&doc, &[], &[]);
        for seed in 0..64 {
            let verdict = check_case(&name, &text, seed);
            assert!(
                matches!(verdict, Ok(true)),
                "{name}, seed {seed}: {verdict:?}"
            );
        }
    }
}

/// Replays one case of `fuzz_urdf_files` on shipped robot `robot` (an index into
/// [`shipped_docs`]): it must load and pass the property.
fn replay(robot: usize, mutation: Mutation, seed: u64) -> String {
    let (name, doc, names) = &shipped_docs()[robot];
    let text = mutated_text(doc, &[mutation], names);
    let verdict = check_case(name, &text, seed);
    assert!(matches!(verdict, Ok(true)), "{verdict:?}");
    text
}

#[test]
fn a_chain_of_1000_fixed_links_is_checked_within_2_s() {
    // Finding of this harness (seed 18): monkey3d with 1000 copies of a one-shape link
    // hung on fixed joints took 3.2 s to make its collider, whose self-collision pairs
    // walked the fixed chain up for both shapes of each of the ~500,000 pairs.
    let chain = Mutation {
        kind: 10,
        at: 4590200000012518215,
        with: 7263041474043870883,
    };
    let text = replay(2, chain, 0);
    assert!(text.matches("<link").count() > 1000);
}

#[test]
fn a_floating_body_at_1e6_agrees_in_both_collision_checks() {
    // Finding of this harness (long mode, seed 18): monkey3d with a joint type changed,
    // its floating body sampled at (4e5, 1e6, -5e5): `collisions` saw a self-contact of
    // body and left_hand that `is_valid` did not (parry3d's f32 at 1e6 m).
    let retyped = Mutation {
        kind: 7,
        at: 500076354162779858,
        with: 5581092574175164111,
    };
    replay(2, retyped, 6455395224180751998);
}
