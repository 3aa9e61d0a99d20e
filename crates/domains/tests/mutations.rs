//! Loading never panics: random byte flips, deleted lines and mangled numbers in valid
//! scene files must give `Ok` or an error, nothing else.

use proptest::prelude::*;

fn sources() -> Vec<&'static str> {
    let mut v: Vec<&'static str> = domains::shipped_scenes()
        .iter()
        .filter_map(|(n, _)| domains::shipped_scene_text(n))
        .collect();
    v.push(include_str!("valid-scene.toml"));
    v
}

fn load(text: &str) {
    // The result may be anything but a panic.
    let _ = domains::parse_scene(text, "mutated.toml").map(|s| s.dof());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

    #[test]
    fn byte_flips_never_panic(which in 0usize..16, flips in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6)) {
        let src = sources();
        let text = src[which % src.len()];
        let mut bytes = text.as_bytes().to_vec();
        for (at, b) in flips {
            let i = at.index(bytes.len());
            bytes[i] = b;
        }
        load(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn line_deletions_never_panic(which in 0usize..16, drops in prop::collection::vec(any::<prop::sample::Index>(), 1..8)) {
        let src = sources();
        let text = src[which % src.len()];
        let mut lines: Vec<&str> = text.lines().collect();
        for d in drops {
            if lines.is_empty() { break; }
            let i = d.index(lines.len());
            lines.remove(i);
        }
        load(&lines.join("\n"));
    }

    #[test]
    fn number_mangling_never_panics(which in 0usize..16, at in any::<prop::sample::Index>(), value in prop_oneof![
        Just("nan".to_string()), Just("inf".to_string()), Just("-inf".to_string()), Just("0".to_string()),
        Just("1e308".to_string()), Just("-1e308".to_string()), Just("\"x\"".to_string()), Just("[]".to_string()),
        (-1e3f64..1e3).prop_map(|x| format!("{x:?}")),
    ]) {
        let src = sources();
        let text = src[which % src.len()];
        // Replace the n-th number-looking token with `value`.
        let tokens: Vec<(usize, usize)> = text
            .char_indices()
            .filter(|&(i, c)| c.is_ascii_digit() && (i == 0 || !text.as_bytes()[i - 1].is_ascii_alphanumeric() && text.as_bytes()[i - 1] != b'.' && text.as_bytes()[i - 1] != b'_'))
            .map(|(i, _)| {
                let end = text[i..].find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-')).map_or(text.len(), |e| i + e);
                (i, end)
            })
            .collect();
        prop_assume!(!tokens.is_empty());
        let (s, e) = tokens[at.index(tokens.len())];
        load(&format!("{}{}{}", &text[..s], value, &text[e..]));
    }
}
