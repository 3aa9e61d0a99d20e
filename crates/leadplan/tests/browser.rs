//! The animated plan page in a real browser: Debian's headless Chromium loads the page that
//! `leadplan solve --html` writes, and the test fails on any console message (the page logs
//! nothing when it works, so every message is an error or a leftover), checks that the
//! animation steps (the frame label moves on with the page's clock), that a screenshot
//! shows the robot in its segment's colour, and that a page of a plan of several hundred
//! configurations stays under 2 MB and loads in under 2 s (beyond the browser's own start).
//!
//! Chromium is found on `PATH` (`chromium`, `chromium-browser`). Without it the tests say
//! so and pass, unless `LEADPLAN_BROWSER_TESTS=1` (set by `.ci/run`, which installs
//! Chromium), which makes a missing browser a failure.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

#[path = "common/arm_demo.rs"]
mod arm_demo;

use leadplan::svg::segment_colour;
use leadplan::{PlanFile, Setup};

/// Set to 1 to make a missing Chromium a failure instead of a skip.
const REQUIRE: &str = "LEADPLAN_BROWSER_TESTS";

/// The flags of a quiet headless run on a closed network: no GPU, no sandbox (CI runs as
/// root), none of the background connections Chromium makes at start.
const FLAGS: &[&str] = &[
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-logging=stderr",
    "--v=0",
];

/// A headless Chromium and a scratch directory for its profiles and screenshots.
struct Browser {
    exe: PathBuf,
    dir: PathBuf,
    runs: AtomicUsize,
}

/// What one browser run left: the DOM (for `--dump-dom`), the console messages, the time.
struct Visit {
    dom: String,
    console: Vec<String>,
    took: Duration,
}

impl Browser {
    /// Chromium from `PATH`, or `None` (with a note) when it is missing and not required.
    fn find(test: &str) -> Option<Self> {
        let exe = ["chromium", "chromium-browser"].iter().find_map(|name| {
            std::env::var_os("PATH").and_then(|paths| {
                std::env::split_paths(&paths)
                    .map(|dir| dir.join(name))
                    .find(|p| p.is_file())
            })
        });
        let Some(exe) = exe else {
            assert!(
                std::env::var(REQUIRE).as_deref() != Ok("1"),
                "{REQUIRE}=1 but no chromium on PATH: install Debian's chromium package"
            );
            eprintln!("{test}: skipped, no chromium on PATH (set {REQUIRE}=1 to require it)");
            return None;
        };
        let dir =
            std::env::temp_dir().join(format!("leadplan-browser-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch directory");
        Some(Self {
            exe,
            dir,
            runs: AtomicUsize::new(0),
        })
    }

    /// Loads `page` with a fresh profile, lets the page's clock run `virtual_ms`, and
    /// returns what it saw. `extra` adds flags (`--dump-dom`, `--screenshot=...`).
    fn visit(&self, page: &Path, virtual_ms: u32, extra: &[String]) -> Visit {
        let run = self.runs.fetch_add(1, Ordering::Relaxed);
        let profile = self.dir.join(format!("profile-{run}"));
        let url = format!(
            "file://{}",
            page.canonicalize().expect("page exists").display()
        );
        let started = Instant::now();
        let out = Command::new(&self.exe)
            .args(FLAGS)
            .arg(format!("--user-data-dir={}", profile.display()))
            .arg(format!("--virtual-time-budget={virtual_ms}"))
            .args(extra)
            .arg(&url)
            .output()
            .expect("chromium starts");
        let took = started.elapsed();
        assert!(
            out.status.success(),
            "chromium failed on {url}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let console = String::from_utf8_lossy(&out.stderr)
            .lines()
            .filter(|l| l.contains(":CONSOLE"))
            .map(str::to_owned)
            .collect();
        Visit {
            dom: String::from_utf8_lossy(&out.stdout).into_owned(),
            console,
            took,
        }
    }

    fn dump_dom(&self, page: &Path, virtual_ms: u32) -> Visit {
        self.visit(page, virtual_ms, &["--dump-dom".to_owned()])
    }

    /// A screenshot of `page` after `virtual_ms`, as 8-bit RGB rows.
    fn screenshot(&self, page: &Path, virtual_ms: u32) -> (Image, Visit) {
        let png = self
            .dir
            .join(format!("shot-{}.png", self.runs.load(Ordering::Relaxed)));
        let visit = self.visit(
            page,
            virtual_ms,
            &[
                format!("--screenshot={}", png.display()),
                "--window-size=1200,900".to_owned(),
            ],
        );
        (Image::read(&png), visit)
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A decoded screenshot.
struct Image {
    width: usize,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    fn read(path: &Path) -> Self {
        let file = std::fs::File::open(path).expect("screenshot written");
        let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().expect("a PNG");
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).expect("one frame");
        let channels = info.color_type.samples();
        assert!(
            channels >= 3,
            "a colour screenshot, got {:?}",
            info.color_type
        );
        let rgb = buf[..info.buffer_size()]
            .chunks_exact(channels)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        Self {
            width: info.width as usize,
            rgb,
        }
    }

    /// Pixels at (x, y) in `region` ([x0, y0, x1, y1]) for which `keep` holds.
    fn count_in(&self, region: [usize; 4], keep: impl Fn([u8; 3]) -> bool) -> usize {
        self.rgb
            .iter()
            .enumerate()
            .filter(|(i, _)| {
                let (x, y) = (i % self.width, i / self.width);
                (region[0]..region[2]).contains(&x) && (region[1]..region[3]).contains(&y)
            })
            .filter(|(_, p)| keep(**p))
            .count()
    }

    /// Pixels left of column `x_max` within `tolerance` (per channel) of `colour`.
    fn count_near(&self, colour: [u8; 3], tolerance: u8, x_max: usize) -> usize {
        self.rgb
            .iter()
            .enumerate()
            .filter(|(i, _)| i % self.width < x_max)
            .filter(|(_, p)| {
                p.iter()
                    .zip(colour)
                    .all(|(&a, b)| a.abs_diff(b) <= tolerance)
            })
            .count()
    }
}

/// `#rrggbb` as bytes.
fn hex(colour: &str) -> [u8; 3] {
    let byte = |i: usize| u8::from_str_radix(&colour[i..i + 2], 16).expect("hex colour");
    [byte(1), byte(3), byte(5)]
}

/// The page of `scene` solved with seed 1, written into `dir`, and its plan; the plan has
/// at least the 200 configurations the page's budget is stated for.
fn solved_page(dir: &Path, scene: &str) -> (PathBuf, PlanFile) {
    let mut setup = Setup::new(scene).expect("shipped scene");
    setup.set_time_limit(60.0).expect("positive");
    let solution = setup.solve(1).expect("plannable");
    assert!(solution.solved(), "{scene} seed 1 solves");
    let configurations: usize = solution
        .plan
        .path
        .as_deref()
        .unwrap_or_default()
        .iter()
        .map(|s| s.configurations.len())
        .sum();
    assert!(
        configurations >= 200,
        "a plan of {configurations} configurations"
    );
    let page = dir.join(format!("{scene}.html"));
    std::fs::write(&page, setup.html(&solution.plan)).expect("page written");
    (page, solution.plan)
}

/// The page of long-monkey-6 solved with seed 1 (several hundred configurations).
fn long_plan_page(dir: &Path) -> PathBuf {
    solved_page(dir, "long-monkey-6").0
}

/// The size of `page` in bytes, asserted under the pages' budget of 2 MB.
fn assert_under_2_mb(page: &Path) -> u64 {
    let size = std::fs::metadata(page).expect("page").len();
    assert!(size < 2 * 1024 * 1024, "page of {size} bytes");
    size
}

/// The text of the frame label in a dumped DOM.
fn frame_label(dom: &str) -> &str {
    let start =
        dom.find("<span id=\"label\">").expect("label element") + "<span id=\"label\">".len();
    let end = dom[start..].find("</span>").expect("label end");
    &dom[start..start + end]
}

/// The 3-D plan page of the shipped arm turning over a table and lowering its forearm (two
/// segments, `tests/common/arm_demo.rs`), written into `dir`.
fn arm_page(dir: &Path) -> PathBuf {
    let demo = arm_demo::ArmDemo::new();
    let path = dir.join("arm.html");
    std::fs::write(&path, leadplan::view3d::page::render(&demo.plan())).expect("page written");
    path
}

/// The second look at an animated page, in virtual milliseconds. It is well under one
/// loop of the shortest page tested (the arm demo's 72 frames of 40 ms, 2.88 s): at 3 s
/// the loop had come round again and both looks showed the same frame on CI's Chromium.
const LATER_MS: u32 = 1200;

/// Loads `page` (with `flags`) at two points of its clock, asserts that the console stays
/// clean (but for the GL driver's notes, [`page_messages`]) and that the frame label moves
/// on with the clock; the first label and the first DOM.
///
/// On a loaded machine the page's module (three.js, compiled from the page's own text) can
/// still be compiling when Chromium's virtual clock runs out, and both dumps then show the
/// first frame; so a pair of visits whose labels agree is tried again, three times in all.
/// A page that never steps fails every time.
fn assert_animates(browser: &Browser, page: &Path, flags: &[String]) -> (String, String) {
    let mut flags = flags.to_vec();
    flags.push("--dump-dom".to_owned());
    let mut labels = Vec::new();
    for _ in 0..3 {
        let (start, later) = (
            browser.visit(page, 100, &flags),
            browser.visit(page, LATER_MS, &flags),
        );
        for visit in [&start, &later] {
            let messages = page_messages(&visit.console);
            assert!(messages.is_empty(), "console: {messages:?}");
        }
        let (first, moved) = (frame_label(&start.dom), frame_label(&later.dom));
        if first != moved {
            return (first.to_string(), start.dom.clone());
        }
        labels.push(first.to_string());
    }
    panic!("the animation steps with the page's clock: every visit showed {labels:?}");
}

/// Chromium's software WebGL (SwiftShader), off by default in headless runs.
const WEBGL: [&str; 2] = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"];

/// Console lines that are the page's, not the software GL driver's performance notes
/// ("GPU stall due to ReadPixels" when the screenshot reads the canvas back).
fn page_messages(console: &[String]) -> Vec<&String> {
    console
        .iter()
        .filter(|l| !l.contains("GL Driver Message"))
        .collect()
}

#[test]
fn the_3d_plan_page_draws_the_robot_with_webgl_and_animates() {
    let Some(browser) = Browser::find("plan-3d") else {
        return;
    };
    let page = arm_page(&browser.dir);
    assert_under_2_mb(&page);
    let webgl: Vec<String> = WEBGL.iter().map(|f| (*f).to_owned()).collect();
    let (first, start) = assert_animates(&browser, &page, &webgl);
    assert!(first.starts_with("segment 1/2: Turn"), "{first}");
    assert!(start.contains("<div id=\"view\"><canvas"), "a WebGL canvas");

    let png = browser.dir.join("arm.png");
    let mut flags = webgl.clone();
    flags.push(format!("--screenshot={}", png.display()));
    flags.push("--window-size=1200,900".to_owned());
    let visit = browser.visit(&page, 500, &flags);
    assert!(
        page_messages(&visit.console).is_empty(),
        "console: {:?}",
        visit.console
    );
    let shot = Image::read(&png);
    // In the 3-D view (the 800 x 520 box under the controls) only the robot has colour:
    // the table is grey and the background near-white.
    let coloured = shot.count_in([16, 80, 816, 600], |p| {
        p.iter().max().unwrap_or(&0) - p.iter().min().unwrap_or(&0) > 60
    });
    eprintln!("coloured pixels in the 3-D view: {coloured}");
    assert!(
        coloured > 500,
        "coloured pixels in the 3-D view: {coloured}"
    );
}

#[test]
fn without_webgl_the_3d_page_says_so_and_keeps_the_three_views() {
    let Some(browser) = Browser::find("plan-3d-no-webgl") else {
        return;
    };
    let page = arm_page(&browser.dir);
    // Chromium up to 148 had no WebGL headless without SwiftShader; 156 falls back to
    // software WebGL on its own (with a deprecation notice), so WebGL is switched off.
    let visit = browser.visit(
        &page,
        500,
        &["--disable-3d-apis".to_owned(), "--dump-dom".to_owned()],
    );
    assert!(visit.console.is_empty(), "console: {:?}", visit.console);
    assert!(
        visit
            .dom
            .contains("<div id=\"view\">This browser has no WebGL"),
        "the fallback message"
    );
    assert!(visit.dom.contains("top (x, y)") && visit.dom.contains("side (y, z)"));
}

#[test]
fn the_harness_sees_console_errors() {
    let Some(browser) = Browser::find("console") else {
        return;
    };
    let page = browser.dir.join("broken.html");
    std::fs::write(
        &page,
        "<html><body><script>undefinedFunction();</script></body></html>",
    )
    .expect("page written");
    let visit = browser.dump_dom(&page, 100);
    assert!(
        visit
            .console
            .iter()
            .any(|l| l.contains("undefinedFunction")),
        "an uncaught error must reach the test: {:?}",
        visit.console
    );
}

#[test]
fn the_2d_plan_page_runs_clean_animates_and_draws_the_robot() {
    let Some(browser) = Browser::find("plan-2d") else {
        return;
    };
    let page = long_plan_page(&browser.dir);

    let (first, _) = assert_animates(&browser, &page, &[]);
    assert!(first.starts_with("segment 1/"), "{first}");

    let (shot, visit) = browser.screenshot(&page, 10);
    assert!(visit.console.is_empty(), "console: {:?}", visit.console);
    // The robot of the first frame is drawn solid in the first segment's colour; the
    // legend (right of x = 800) has one swatch of it, the swept volume only faint tints.
    let robot = shot.count_near(hex(segment_colour(0)), 24, 800);
    eprintln!("robot pixels in the drawing: {robot}");
    assert!(robot > 300, "robot pixels in the drawing: {robot}");
    let background = shot.count_near([0xfa, 0xfa, 0xfa], 2, shot.width);
    assert!(background < shot.rgb.len() * 98 / 100, "not a blank page");
}

#[test]
fn a_long_plan_page_is_small_and_loads_fast() {
    let Some(browser) = Browser::find("load") else {
        return;
    };
    let page = long_plan_page(&browser.dir);
    assert_small_and_fast(&browser, &page, &[]);
}

/// Asserts that `page` is under 2 MB and loads (with `flags`) in under 2 s beyond the
/// browser's own start, which is measured on a blank page (best of two runs each).
fn assert_small_and_fast(browser: &Browser, page: &Path, flags: &[String]) {
    let size = assert_under_2_mb(page);
    let blank = browser.dir.join("blank.html");
    std::fs::write(&blank, "<html><body></body></html>").expect("page written");
    let mut flags = flags.to_vec();
    flags.push("--dump-dom".to_owned());
    let best = |p: &Path| {
        (0..2)
            .map(|_| browser.visit(p, 1, &flags).took)
            .min()
            .expect("two runs")
    };
    let (plan, empty) = (best(page), best(&blank));
    let load = plan.saturating_sub(empty);
    eprintln!("page of {size} bytes: load {load:?} beyond the browser's start {empty:?}");
    assert!(
        load < Duration::from_secs(2),
        "page load {load:?} (browser start {empty:?})"
    );
}

#[test]
fn the_3d_page_of_a_solved_monkey_3d_plan_runs_clean_and_loads_fast() {
    let Some(browser) = Browser::find("monkey-3d") else {
        return;
    };
    let (page, plan) = solved_page(&browser.dir, "monkey-3d");
    let webgl: Vec<String> = WEBGL.iter().map(|f| (*f).to_owned()).collect();
    let (first, dom) = assert_animates(&browser, &page, &webgl);
    assert!(first.starts_with("segment 1/"), "{first}");
    // The legend names every segment's mode.
    for segment in plan.path.as_deref().unwrap_or_default() {
        assert!(
            dom.contains(&segment.family),
            "{} in the legend",
            segment.family
        );
    }
    assert_small_and_fast(&browser, &page, &webgl);
}
