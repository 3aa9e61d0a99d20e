//! The animated plan page: one self-contained HTML file (no network) holding one SVG of the
//! scene with a faint swept volume, an empty robot group, and a few lines of script that
//! fill that group from an embedded JSON list of per-frame SVG fragments, driven by a
//! play/pause button and a range slider.

use crate::plan_file::{PlanFile, SegmentRecord};
use crate::scene::LoadedScene;
use crate::svg::plan::{PlanLayers, subsample};
use crate::svg::scene::{OBJECT, draw_state, theta_text};
use crate::svg::{Svg, escape, segment_colour};

/// At most this many animation frames.
pub const MAX_FRAMES: usize = 400;
/// Milliseconds per frame.
pub const FRAME_MS: u32 = 40;

/// The frames of a path: (segment, index in segment), sub-sampled along the whole path
/// (a segment's first configuration is skipped after the first segment: it is the
/// previous segment's last).
pub fn frame_indices(segments: &[SegmentRecord]) -> Vec<(usize, usize)> {
    let all: Vec<(usize, usize)> = segments
        .iter()
        .enumerate()
        .flat_map(|(s, seg)| {
            let skip = usize::from(s > 0);
            (skip..seg.configurations.len()).map(move |k| (s, k))
        })
        .collect();
    subsample(all.len(), MAX_FRAMES)
        .into_iter()
        .map(|i| all[i])
        .collect()
}

/// `json` made safe inside a `<script>` element.
pub(crate) fn script_safe(json: &str) -> String {
    json.replace("</", "<\\/").replace("<!--", "<\\!--")
}

/// The page for `plan` on `scene`. A plan without a path gives a page with the scene
/// picture and the reason.
pub fn render(scene: &LoadedScene, plan: &PlanFile) -> String {
    let Some(segments) = plan.path.as_deref().filter(|s| !s.is_empty()) else {
        let svg = crate::svg::plan::render(scene, plan);
        return page(&format!("{} (not solved)", plan.scene), &svg, "[]");
    };
    let frames = frame_indices(segments);
    let shapes: Vec<_> = frames
        .iter()
        .map(|&(s, k)| scene.shapes_at(&segments[s].configurations[k]))
        .collect();
    let layers = PlanLayers::new(scene, plan, segments, &shapes);
    let mut svg = Svg::new();
    layers.draw_swept(&mut svg, 0.05);
    svg.open_group("id=\"robot\"");
    svg.close_group();
    let (w, h) = layers.draw_legend(&mut svg);
    let doc = svg.document(w, h, &layers.title);
    let data: Vec<(String, String)> = frames
        .iter()
        .zip(&shapes)
        .map(|(&(s, k), items)| {
            let seg = &segments[s];
            let label = format!(
                "segment {}/{}: {}{} \u{b7} configuration {}/{}",
                s + 1,
                segments.len(),
                seg.family,
                theta_text(&seg.theta),
                k + 1,
                seg.configurations.len()
            );
            let mut f = Svg::new();
            let c = segment_colour(s);
            draw_state(
                &mut f,
                &layers.canvas,
                items,
                c,
                OBJECT,
                0.95,
                Some("#1a1a1a"),
            );
            (label, f.finish())
        })
        .collect();
    let json = serde_json::to_string(&data).unwrap_or_else(|_| "[]".to_string());
    page(&layers.title, &doc, &script_safe(&json))
}

/// The start of a plan page up to and including its controls (play/pause, slider, frame
/// label): the document head with `title` (escaped here) and the shared style plus
/// `extra_style`, the heading, the controls. The 2-D and 3-D pages both begin so.
pub(crate) fn page_start(title: &str, extra_style: &str) -> String {
    let title = escape(title);
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
body {{ font-family: sans-serif; background: #fafafa; color: #222; margin: 16px; }}
#controls {{ display: flex; gap: 12px; align-items: center; margin: 8px 0; }}
#t {{ width: 50%; }}
{extra_style}</style>
</head>
<body>
<h1 style="font-size: 16px">{title}</h1>
<div id="controls">
<button id="play" type="button">Pause</button>
<input id="t" type="range" min="0" max="0" value="0">
<span id="label"></span>
</div>
"#
    )
}

fn page(title: &str, svg: &str, frames_json: &str) -> String {
    let start = page_start(title, "");
    format!(
        r#"{start}{svg}<script>
const FRAMES = {frames_json};
const robot = document.getElementById("robot"), slider = document.getElementById("t");
const button = document.getElementById("play"), label = document.getElementById("label");
let i = 0, playing = FRAMES.length > 1;
slider.max = Math.max(FRAMES.length - 1, 0);
function show(k) {{ if (!FRAMES.length || !robot) return; i = k; robot.innerHTML = FRAMES[k][1]; slider.value = k; label.textContent = FRAMES[k][0]; }}
function setPlaying(p) {{ playing = p; button.textContent = p ? "Pause" : "Play"; }}
button.onclick = () => setPlaying(!playing);
slider.oninput = () => {{ setPlaying(false); show(+slider.value); }};
setInterval(() => {{ if (playing) show((i + 1) % FRAMES.length); }}, {FRAME_MS});
setPlaying(playing);
show(0);
</script>
</body>
</html>
"#
    )
}
