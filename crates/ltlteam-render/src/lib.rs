//! Pictures of plans, and waypoints for robots ([`waypoints`]). [`svg`] draws the workspace (region polygons, or
//! points, or a deterministic graph layout when the mission has no
//! geometry), groups in colour, and each robot's path with step numbers,
//! the prefix solid and the suffix dashed. The output is a string; the
//! caller writes it.

mod layout;
pub mod waypoints;

use ltlteam_env::Mission;
use std::fmt::Write;

/// A plan to draw: regions by name, one list per configuration in robot
/// order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Drawing {
    /// Robot names.
    pub robots: Vec<String>,
    /// Configurations before the cycle.
    pub prefix: Vec<Vec<String>>,
    /// The cycle.
    pub suffix: Vec<Vec<String>>,
}

/// The Okabe–Ito palette, safe for colour-blind readers.
const PALETTE: [&str; 8] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000",
];

/// Robot `r`'s colour: by class when the mission has classes, else its own.
fn robot_colour(mission: &Mission, drawing: &Drawing, r: usize) -> &'static str {
    if mission.declares_classes {
        let class = mission
            .robots
            .iter()
            .find(|x| x.name == drawing.robots[r])
            .map_or(0, |x| x.class.index());
        PALETTE[class % PALETTE.len()]
    } else {
        PALETTE[r % PALETTE.len()]
    }
}

/// Robot `r`'s legend entry: its name, and its class when there are some.
fn robot_label(mission: &Mission, drawing: &Drawing, r: usize) -> String {
    let name = &drawing.robots[r];
    match mission.robots.iter().find(|x| &x.name == name) {
        Some(x) if mission.declares_classes => {
            format!("{name} ({})", mission.classes[x.class.index()].name)
        }
        _ => name.clone(),
    }
}

const WIDTH: f64 = 800.0;
const MARGIN: f64 = 40.0;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Where things are drawn.
struct Canvas {
    shapes: Vec<layout::Shape>,
    min: [f64; 2],
    max: [f64; 2],
    scale: f64,
    height: f64,
}

impl Canvas {
    fn new(mission: &Mission) -> Canvas {
        let shapes = layout::shapes(&mission.environment);
        let (min, max) = layout::bounds(&shapes);
        let span = (max[0] - min[0]).max(max[1] - min[1]).max(1e-9);
        let scale = (WIDTH - 2.0 * MARGIN) / span;
        let height = (max[1] - min[1]) * scale + 2.0 * MARGIN + 40.0;
        Canvas {
            shapes,
            min,
            max,
            scale,
            height,
        }
    }

    /// Map coordinates (y up) to SVG pixels (y down).
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            MARGIN + (p[0] - self.min[0]) * self.scale,
            MARGIN + (self.max[1] - p[1]) * self.scale,
        )
    }

    fn index(&self, mission: &Mission, name: &str) -> Result<usize, String> {
        mission
            .environment
            .regions
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| format!("the plan names an unknown region '{name}'"))
    }
}

/// The plan drawn over the workspace, as a standalone SVG document.
pub fn svg(mission: &Mission, drawing: &Drawing) -> Result<String, String> {
    let env = &mission.environment;
    let canvas = Canvas::new(mission);
    let (shapes, height) = (&canvas.shapes, canvas.height);
    let px = |p: [f64; 2]| canvas.px(p);
    let index = |name: &str| canvas.index(mission, name);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH:.0}" height="{height:.0}" viewBox="0 0 {WIDTH:.0} {height:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        out,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    // Regions, coloured by their first group.
    let group_colour = |r: usize| -> Option<&str> {
        env.groups
            .iter()
            .position(|g| g.regions.iter().any(|x| x.index() == r))
            .map(|i| PALETTE[(i + 4) % PALETTE.len()])
    };
    let _ = writeln!(out, r#"<g id="regions">"#);
    for (i, shape) in shapes.iter().enumerate() {
        let fill = group_colour(i).unwrap_or("#eeeeee");
        let opacity = if group_colour(i).is_some() {
            "0.45"
        } else {
            "1"
        };
        match &shape.polygon {
            Some(poly) => {
                let pts: Vec<String> = poly
                    .iter()
                    .map(|&p| px(p))
                    .map(|(x, y)| format!("{x:.1},{y:.1}"))
                    .collect();
                let _ = writeln!(
                    out,
                    r##"<polygon points="{}" fill="{fill}" fill-opacity="{opacity}" stroke="#555555" stroke-width="1"><title>{}</title></polygon>"##,
                    pts.join(" "),
                    escape(&env.regions[i].name)
                );
            }
            None => {
                let (x, y) = px(shape.centre);
                let _ = writeln!(
                    out,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="14" fill="{fill}" fill-opacity="{opacity}" stroke="#555555"><title>{}</title></circle>"##,
                    escape(&env.regions[i].name)
                );
            }
        }
    }
    // Adjacency, drawn only without polygons (polygons show it already).
    for &(a, b, _) in &env.edges {
        if shapes[a.index()].polygon.is_none() || shapes[b.index()].polygon.is_none() {
            let (x1, y1) = px(shapes[a.index()].centre);
            let (x2, y2) = px(shapes[b.index()].centre);
            let _ = writeln!(
                out,
                r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="#bbbbbb"/>"##
            );
        }
    }
    // Labels sit above the centre, clear of the step markers drawn there.
    let font = if shapes.len() > 150 { 8 } else { 12 };
    for (i, shape) in shapes.iter().enumerate() {
        let (x, y) = px(shape.centre);
        let _ = writeln!(
            out,
            r##"<text x="{x:.1}" y="{:.1}" font-size="{font}" text-anchor="middle" fill="#555555">{}</text>"##,
            y - 9.0,
            escape(&env.regions[i].name)
        );
    }
    let _ = writeln!(out, "</g>");
    // Paths: prefix solid, suffix dashed, and back to the suffix's start.
    let configs: Vec<&Vec<String>> = drawing.prefix.iter().chain(&drawing.suffix).collect();
    let p = drawing.prefix.len();
    for (r, name) in drawing.robots.iter().enumerate() {
        let colour = robot_colour(mission, drawing, r);
        // Offset each robot a little so that shared corridors stay readable.
        let off = (r as f64 - (drawing.robots.len() as f64 - 1.0) / 2.0) * 4.0;
        let mut pts = Vec::new();
        for c in &configs {
            let i = index(c.get(r).ok_or("a configuration lists too few regions")?)?;
            let (x, y) = px(shapes[i].centre);
            pts.push((x + off, y + off));
        }
        let line = |from: usize, to: usize| -> String {
            pts[from..=to]
                .iter()
                .map(|(x, y)| format!("{x:.1},{y:.1}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(out, r#"<g id="robot-{}">"#, escape(name));
        if p > 0 {
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="3" stroke-linejoin="round"/>"#,
                line(0, p.min(pts.len() - 1))
            );
        }
        let mut cycle = line(p, pts.len() - 1);
        let (x0, y0) = pts[p];
        cycle.push_str(&format!(" {x0:.1},{y0:.1}"));
        let _ = writeln!(
            out,
            r#"<polyline points="{cycle}" fill="none" stroke="{colour}" stroke-width="3" stroke-dasharray="8 5" stroke-linejoin="round"/>"#
        );
        for (k, &(x, y)) in pts.iter().enumerate() {
            let _ = writeln!(
                out,
                r##"<circle cx="{x:.1}" cy="{y:.1}" r="7" fill="{colour}"/><text x="{x:.1}" y="{:.1}" font-size="9" text-anchor="middle" fill="#ffffff">{k}</text>"##,
                y + 3.0
            );
        }
        let _ = writeln!(out, "</g>");
    }
    // Legend.
    let mut x = MARGIN;
    let y = height - 16.0;
    for r in 0..drawing.robots.len() {
        let colour = robot_colour(mission, drawing, r);
        let name = robot_label(mission, drawing, r);
        let _ = writeln!(
            out,
            r##"<rect x="{x:.1}" y="{:.1}" width="14" height="14" fill="{colour}"/><text x="{:.1}" y="{y:.1}" font-size="13" fill="#222222">{}</text>"##,
            y - 12.0,
            x + 18.0,
            escape(&name)
        );
        x += 30.0 + 8.0 * name.chars().count() as f64;
    }
    let _ = writeln!(
        out,
        r##"<text x="{x:.1}" y="{y:.1}" font-size="13" fill="#222222">solid: prefix, dashed: suffix (repeated); numbers are steps</text>"##
    );
    out.push_str("</svg>\n");
    Ok(out)
}

/// A self-contained page (no network) that animates the team step by step:
/// play, pause, step, and a slider; the suffix loops.
pub fn html(mission: &Mission, drawing: &Drawing) -> Result<String, String> {
    let picture = svg(mission, drawing)?;
    let canvas = Canvas::new(mission);
    let configs: Vec<&Vec<String>> = drawing.prefix.iter().chain(&drawing.suffix).collect();
    let mut frames = String::from("[");
    for (k, c) in configs.iter().enumerate() {
        if k > 0 {
            frames.push(',');
        }
        frames.push('[');
        for (r, name) in c.iter().enumerate() {
            if r > 0 {
                frames.push(',');
            }
            let (x, y) = canvas.px(canvas.shapes[canvas.index(mission, name)?].centre);
            let _ = write!(frames, "[{x:.1},{y:.1}]");
        }
        frames.push(']');
    }
    frames.push(']');
    // Robot names go into a script: keep only characters that need no
    // escaping there.
    let safe = |s: &str| -> String {
        s.chars()
            .filter(|c| c.is_alphanumeric() || " _-.".contains(*c))
            .collect()
    };
    let names: Vec<String> = drawing
        .robots
        .iter()
        .map(|r| format!("\"{}\"", safe(r)))
        .collect();
    let colours: Vec<String> = (0..drawing.robots.len())
        .map(|r| format!("\"{}\"", robot_colour(mission, drawing, r)))
        .collect();
    let mut page = String::new();
    let _ = write!(
        page,
        r##"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ltlteam plan</title>
<style>
body {{ font-family: sans-serif; margin: 16px; color: #222; }}
#controls {{ margin: 8px 0; display: flex; gap: 8px; align-items: center; }}
button {{ font-size: 15px; padding: 4px 12px; }}
#slider {{ width: 420px; }}
</style></head>
<body>
<div id="controls">
<button id="play">Pause</button><button id="step">Step</button>
<input id="slider" type="range" min="0" max="{last}" value="0">
<span id="label"></span>
</div>
<div id="picture">{picture}</div>
<script>
const frames = {frames};
const prefix = {prefix};
const names = [{names}];
const colours = [{colours}];
const svg = document.querySelector("#picture svg");
const ns = "http://www.w3.org/2000/svg";
const markers = names.map((n, r) => {{
  const c = document.createElementNS(ns, "circle");
  c.setAttribute("r", "11"); c.setAttribute("fill", colours[r]);
  c.setAttribute("stroke", "#ffffff"); c.setAttribute("stroke-width", "3");
  c.setAttribute("id", "marker-" + r);
  svg.appendChild(c);
  return c;
}});
let step = 0, playing = true;
const slider = document.getElementById("slider"), label = document.getElementById("label");
function show(k) {{
  step = k;
  frames[k].forEach((p, r) => {{ markers[r].setAttribute("cx", p[0]); markers[r].setAttribute("cy", p[1]); }});
  slider.value = k;
  label.textContent = "step " + k + (k < prefix ? " (prefix)" : " (suffix, repeats)");
  document.body.dataset.step = k;
}}
function next() {{ show(step + 1 < frames.length ? step + 1 : prefix); }}
const play = document.getElementById("play");
play.onclick = () => {{ playing = !playing; play.textContent = playing ? "Pause" : "Play"; }};
document.getElementById("step").onclick = () => {{ playing = false; play.textContent = "Play"; next(); }};
slider.oninput = () => show(parseInt(slider.value, 10));
setInterval(() => {{ if (playing) next(); }}, 700);
show(0);
</script>
</body></html>
"##,
        last = configs.len().saturating_sub(1),
        prefix = drawing.prefix.len(),
        names = names.join(","),
        colours = colours.join(","),
    );
    Ok(page)
}
