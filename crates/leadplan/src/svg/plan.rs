//! The plan picture, in the style of the paper's Figs. 3-5: the swept volume of the robot
//! along the path (the robot drawn translucent at states sub-sampled along each segment,
//! one palette colour per segment), the transition configurations drawn solid with an
//! outline, and the mode sequence as a legend.

use super::scene::{
    LegendLine, MARGIN, OBJECT, WORLD_PX, bounds_of, draw_legend, draw_state, draw_static,
    legend_height, legend_width, theta_text,
};
use super::{Bbox, Canvas, Svg, num, segment_colour};
use crate::plan_file::{PlanFile, SegmentRecord};
use crate::scene::LoadedScene;
use domains::{DrawItem, Role};

/// At most this many translucent states are drawn per segment.
pub const STATES_PER_SEGMENT: usize = 24;
/// At least this many per segment, however many segments there are.
pub const MIN_STATES_PER_SEGMENT: usize = 8;
/// The translucent states of a whole plan are kept near this total.
pub const STATES_TOTAL: usize = 240;
/// The longest side of one still of the storyboard, in pixels.
pub const STILL_PX: f64 = 180.0;
/// Fill opacity of the swept-volume states.
pub const SWEPT_OPACITY: f64 = 0.14;

/// At most `k` indices of `0..n`, evenly spread, first and last included.
pub fn subsample(n: usize, k: usize) -> Vec<usize> {
    if n <= k || k < 2 {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..k)
        .map(|i| ((i as f64) * ((n - 1) as f64) / ((k - 1) as f64)).round() as usize)
        .collect();
    v.dedup();
    v
}

/// The transition configurations of a path with the segment each one starts: the start
/// (segment 0), every segment boundary, and the final configuration (last segment).
pub fn transitions(segments: &[SegmentRecord]) -> Vec<(usize, &[f64])> {
    let mut out = Vec::new();
    for (i, seg) in segments.iter().enumerate() {
        if i == 0 {
            if let Some(q) = seg.configurations.first() {
                out.push((0, q.as_slice()));
            }
        }
        if let Some(q) = seg.configurations.last() {
            // The last configuration of segment i starts segment i + 1 (or ends the path).
            out.push(((i + 1).min(segments.len() - 1), q.as_slice()));
        }
    }
    out
}

/// A plan drawn as layers on a canvas: what the SVG picture and the HTML page share.
#[derive(Debug, Clone)]
pub struct PlanLayers {
    /// The canvas (fits the scene and every drawn state).
    pub canvas: Canvas,
    /// The static scene items.
    pub items: Vec<DrawItem>,
    /// Per segment, the shapes of its sub-sampled states.
    pub swept: Vec<Vec<Vec<DrawItem>>>,
    /// The shapes of the transition configurations with the segment colour index.
    pub solid: Vec<(usize, Vec<DrawItem>)>,
    /// The legend title.
    pub title: String,
    /// The legend lines (the mode sequence).
    pub legend: Vec<LegendLine>,
    /// The world box the canvas shows.
    pub world: Bbox,
    /// Per segment, its mode as text.
    pub labels: Vec<String>,
    /// Whether the plan moves objects (then the picture adds a storyboard of stills).
    pub has_objects: bool,
}

impl PlanLayers {
    /// Lays out `plan` (which must hold a path) on `scene`; `extra` states (e.g. animation
    /// frames) are included in the bounds.
    pub fn new(
        scene: &LoadedScene,
        plan: &PlanFile,
        segments: &[SegmentRecord],
        extra: &[Vec<DrawItem>],
    ) -> Self {
        let items = scene.static_items();
        let per_segment = (STATES_TOTAL / segments.len().max(1))
            .clamp(MIN_STATES_PER_SEGMENT, STATES_PER_SEGMENT);
        let swept: Vec<Vec<Vec<DrawItem>>> = segments
            .iter()
            .map(|seg| {
                subsample(seg.configurations.len(), per_segment)
                    .into_iter()
                    .map(|k| scene.shapes_at(&seg.configurations[k]))
                    .collect()
            })
            .collect();
        let mut solid: Vec<(usize, Vec<DrawItem>)> = transitions(segments)
            .into_iter()
            .map(|(i, q)| (i, scene.shapes_at(q)))
            .collect();
        // A one-configuration last segment repeats the transition into it.
        solid.dedup_by(|b, a| a.1 == b.1);
        let has_objects = solid
            .iter()
            .any(|(_, s)| s.iter().any(|i| i.role == Role::Object));
        let mut b: Bbox = bounds_of(&items);
        for state in swept
            .iter()
            .flatten()
            .chain(solid.iter().map(|(_, s)| s))
            .chain(extra)
        {
            for i in state {
                b.add_item(i);
            }
        }
        let canvas = Canvas::fit(b, WORLD_PX, MARGIN);
        let title = format!(
            "{} \u{2014} {}, seed {}, {} mode changes",
            plan.scene,
            plan.planner,
            plan.seed,
            segments.len().saturating_sub(1)
        );
        let mut legend: Vec<LegendLine> = segments
            .iter()
            .enumerate()
            .map(|(i, seg)| LegendLine {
                swatch: Some(segment_colour(i).to_string()),
                text: format!("{}. {}{}", i + 1, seg.family, theta_text(&seg.theta)),
            })
            .collect();
        legend.push(LegendLine {
            swatch: None,
            text: "translucent: swept volume; solid: transitions".to_string(),
        });
        Self {
            canvas,
            world: b,
            items,
            swept,
            solid,
            title,
            legend,
            labels: segments
                .iter()
                .map(|seg| format!("{}{}", seg.family, theta_text(&seg.theta)))
                .collect(),
            has_objects,
        }
    }

    /// Draws the static scene and the swept volume with fill `opacity`.
    pub fn draw_swept(&self, svg: &mut Svg, opacity: f64) {
        draw_static(svg, &self.canvas, &self.items, true, "id=\"scene\"");
        svg.open_group("id=\"swept\"");
        for (i, states) in self.swept.iter().enumerate() {
            let c = segment_colour(i);
            svg.open_group(&format!("class=\"segment\" data-segment=\"{i}\""));
            for s in states {
                draw_state(svg, &self.canvas, s, c, c, opacity, None);
            }
            svg.close_group();
        }
        svg.close_group();
    }

    /// Draws the transition configurations solid with an outline.
    pub fn draw_solid(&self, svg: &mut Svg) {
        svg.open_group("id=\"transitions\"");
        for (i, s) in &self.solid {
            draw_state(
                svg,
                &self.canvas,
                s,
                segment_colour(*i),
                OBJECT,
                0.95,
                Some("#1a1a1a"),
            );
        }
        svg.close_group();
    }

    /// Draws the legend beside the world area; returns the picture's (width, height).
    pub fn draw_legend(&self, svg: &mut Svg) -> (f64, f64) {
        draw_legend(svg, self.canvas.width(), MARGIN, &self.title, &self.legend);
        (
            self.canvas.width() + legend_width(&self.title, &self.legend),
            self.canvas
                .height()
                .max(legend_height(self.legend.len()) + 2.0 * MARGIN),
        )
    }
}

impl PlanLayers {
    /// Draws the storyboard below the picture at pixel `top`, `width` pixels wide: one still
    /// of each transition configuration (as in the paper's Fig. 5), labelled with the mode
    /// it enters. Returns the storyboard's height.
    pub fn draw_storyboard(&self, svg: &mut Svg, top: f64, width: f64) -> f64 {
        let canvas = Canvas::fit(self.world, STILL_PX, 4.0);
        let (w, h) = (canvas.width(), canvas.height() + 16.0);
        let columns = ((width - 8.0) / (w + 8.0)).floor().max(1.0) as usize;
        svg.open_group("id=\"storyboard\"");
        svg.text(
            [MARGIN, top + 14.0],
            12.0,
            "font-weight=\"bold\" fill=\"#222\"",
            "transition configurations, in order",
        );
        for (k, (seg, state)) in self.solid.iter().enumerate() {
            let x = 8.0 + (k % columns) as f64 * (w + 8.0);
            let y = top + 24.0 + (k / columns) as f64 * (h + 8.0);
            svg.open_group(&format!(
                "class=\"still\" transform=\"translate({} {})\"",
                num(x),
                num(y)
            ));
            svg.rect(
                0.0,
                0.0,
                w,
                h,
                "fill=\"#ffffff\" stroke=\"#bbbbbb\" stroke-width=\"0.50\"",
            );
            draw_static(svg, &canvas, &self.items, false, "class=\"scene\"");
            draw_state(
                svg,
                &canvas,
                state,
                segment_colour(*seg),
                OBJECT,
                0.95,
                Some("#1a1a1a"),
            );
            let text = if k == 0 {
                format!(
                    "start: {}",
                    self.labels.get(*seg).map_or("", String::as_str)
                )
            } else {
                format!(
                    "{k}. \u{2192} {}",
                    self.labels.get(*seg).map_or("", String::as_str)
                )
            };
            svg.text([4.0, h - 4.0], 9.0, "fill=\"#222\"", &text);
            svg.close_group();
        }
        svg.close_group();
        let rows = self.solid.len().div_ceil(columns);
        24.0 + rows as f64 * (h + 8.0)
    }
}

/// The plan picture; a plan without a path gives the scene picture with a note.
pub fn render(scene: &LoadedScene, plan: &PlanFile) -> String {
    let Some(segments) = plan.path.as_deref().filter(|s| !s.is_empty()) else {
        let note = format!(
            "not solved: {}",
            plan.failure.as_deref().unwrap_or("no path")
        );
        return super::scene::render_with_note(scene, Some(&note));
    };
    let layers = PlanLayers::new(scene, plan, segments, &[]);
    let mut svg = Svg::new();
    layers.draw_swept(&mut svg, SWEPT_OPACITY);
    layers.draw_solid(&mut svg);
    let (w, mut h) = layers.draw_legend(&mut svg);
    if layers.has_objects {
        h += layers.draw_storyboard(&mut svg, h, w);
    }
    svg.document(w, h, &layers.title)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsample_keeps_ends_and_bounds_count() {
        assert_eq!(subsample(3, 24), vec![0, 1, 2]);
        let v = subsample(1000, 24);
        assert_eq!(v.len(), 24);
        assert_eq!((v[0], v[23]), (0, 999));
        assert!(v.windows(2).all(|w| w[0] < w[1]));
        assert!(subsample(0, 24).is_empty());
    }
}
