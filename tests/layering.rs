//! The architecture invariant of `docs/ARCHITECTURE.md`: a lower crate never depends on a
//! higher one. Every workspace crate's manifest is read, and each of its dependencies on
//! another workspace crate (normal, dev and build) must sit on a strictly lower layer.

use std::path::Path;

/// The layers, lowest first; crates on one layer do not depend on each other.
const LAYERS: &[&[&str]] = &[
    &["constraint-manifold", "transition-graph"],
    &["single-mode-planner", "lead-planner"],
    &["multimodal-planner"],
    &["domains"],
    &["leadplan"],
    &["leadplan-bench", "leadplan-py", "leadplan-tests"],
];

fn layer_of(name: &str) -> Option<usize> {
    LAYERS.iter().position(|layer| layer.contains(&name))
}

/// (crate name, manifest) of every workspace member.
fn members() -> Vec<(String, toml::Table)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut dirs: Vec<_> = std::fs::read_dir(root.join("crates"))
        .expect("crates/")
        .map(|e| e.expect("entry").path())
        .collect();
    dirs.push(root.join("benches"));
    dirs.push(root.join("tests"));
    dirs.sort();
    dirs.into_iter()
        .filter(|d| d.join("Cargo.toml").is_file())
        .map(|d| {
            let text = std::fs::read_to_string(d.join("Cargo.toml")).expect("manifest");
            let manifest: toml::Table = text.parse().expect("valid TOML");
            let name = manifest["package"]["name"]
                .as_str()
                .expect("package.name")
                .to_string();
            (name, manifest)
        })
        .collect()
}

#[test]
fn every_workspace_crate_has_a_layer() {
    for (name, _) in members() {
        assert!(
            layer_of(&name).is_some(),
            "{name} is not on a layer: add it to LAYERS here and to docs/ARCHITECTURE.md"
        );
    }
}

#[test]
fn no_crate_depends_on_its_own_layer_or_a_higher_one() {
    let members = members();
    assert!(members.len() >= 9, "found {} crates", members.len());
    for (name, manifest) in &members {
        let own = layer_of(name).unwrap_or(usize::MAX);
        for section in ["dependencies", "dev-dependencies", "build-dependencies"] {
            let Some(deps) = manifest.get(section).and_then(|d| d.as_table()) else {
                continue;
            };
            for dep in deps.keys() {
                if let Some(theirs) = layer_of(dep) {
                    assert!(
                        theirs < own,
                        "{name} ({section}) depends on {dep}: layer {theirs} is not below \
                         its own layer {own}"
                    );
                }
            }
        }
    }
}
