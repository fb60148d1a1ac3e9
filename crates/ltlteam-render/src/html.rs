//! The plan as a self-contained animated page.

use crate::canvas::Canvas;
use crate::{svg, Drawing};
use ltlteam_env::Mission;
use std::fmt::Write;

/// A self-contained page (no network) that animates the team step by step:
/// play, pause, step, and a slider; the suffix loops. The picture zooms
/// (wheel, `+`/`−`) and pans (drag); a robot's name in the search box
/// shows its path and marker over the dimmed others. The page's address
/// may preselect: `#robot=R7&zoom=2`. With traces (and their times) the
/// team moves along them in time instead, at most [`TIMED_FRAMES`] frames.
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
    // Along the traces: frames at evenly spread samples, and their times.
    let timed = !drawing.trace_times.is_empty()
        && drawing.traces.len() == drawing.robots.len()
        && drawing
            .traces
            .iter()
            .all(|t| t.len() == drawing.trace_times.len());
    let mut times = String::from("null");
    if timed {
        let n = drawing.trace_times.len();
        let count = n.min(TIMED_FRAMES);
        let picks: Vec<usize> = (0..count)
            .map(|k| {
                if count == 1 {
                    0
                } else {
                    k * (n - 1) / (count - 1)
                }
            })
            .collect();
        frames = String::from("[");
        times = String::from("[");
        for (k, &i) in picks.iter().enumerate() {
            if k > 0 {
                frames.push(',');
                times.push(',');
            }
            let _ = write!(times, "{:.3}", drawing.trace_times[i]);
            frames.push('[');
            for (r, t) in drawing.traces.iter().enumerate() {
                if r > 0 {
                    frames.push(',');
                }
                let (x, y) = canvas.px(t[i]);
                let _ = write!(frames, "[{x:.1},{y:.1}]");
            }
            frames.push(']');
        }
        frames.push(']');
        times.push(']');
    }
    // Each frame's regions, by name, for the search's line.
    let region_names: Vec<Vec<String>> = configs
        .iter()
        .map(|c| c.iter().map(|q| safe_text(q)).collect())
        .collect();
    let regions = format!(
        "[{}]",
        region_names
            .iter()
            .map(|c| format!(
                "[{}]",
                c.iter()
                    .map(|q| format!("\"{q}\""))
                    .collect::<Vec<_>>()
                    .join(",")
            ))
            .collect::<Vec<_>>()
            .join(",")
    );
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
    let highlighted = crate::highlighted(mission, drawing);
    let colours: Vec<String> = (0..drawing.robots.len())
        .map(|r| {
            format!(
                "\"{}\"",
                crate::picture_colour(mission, drawing, &highlighted, r)
            )
        })
        .collect();
    let mut page = String::new();
    let _ = write!(
        page,
        r##"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ltlteam plan</title>
<style>
body {{ font-family: sans-serif; margin: 16px; color: #222; }}
.controls {{ margin: 8px 0; display: flex; gap: 8px; align-items: center; }}
button {{ font-size: 15px; padding: 4px 12px; }}
#slider {{ width: 420px; }}
#picture svg {{ cursor: grab; touch-action: none; }}
svg.searching .robot:not(.found) {{ opacity: 0.12; }}
svg.searching .found polyline {{ stroke-width: 4; }}
</style></head>
<body>
<div class="controls">
<button id="play">Pause</button><button id="step">Step</button>
<input id="slider" type="range" min="0" max="{last}" value="0">
<span id="label"></span>
</div>
<div class="controls">
<button id="zoom-in" title="zoom in">+</button><button id="zoom-out" title="zoom out">&minus;</button><button id="reset">Reset view</button>
<input id="search" list="robot-names" placeholder="robot name" size="12">
<datalist id="robot-names"></datalist>
<span id="found"></span>
</div>
<div id="picture">{picture}</div>
<script>
const frames = {frames};
const times = {times};
const regions = times ? [] : {regions};
const prefix = {prefix};
const names = [{names}];
const colours = [{colours}];
const svg = document.querySelector("#picture svg");
const ns = "http://www.w3.org/2000/svg";
const big = names.length > 12;
const markers = names.map((n, r) => {{
  const c = document.createElementNS(ns, "circle");
  c.setAttribute("r", big ? "4" : "11"); c.setAttribute("fill", colours[r]);
  c.setAttribute("stroke", "#ffffff"); c.setAttribute("stroke-width", big ? "1" : "3");
  c.setAttribute("id", "marker-" + r);
  const t = document.createElementNS(ns, "title"); t.textContent = n; c.appendChild(t);
  svg.appendChild(c);
  return c;
}});
// Zoom and pan: the picture's viewBox.
const full = svg.getAttribute("viewBox").split(" ").map(Number);
let view = full.slice();
function setView(v) {{ view = v; svg.setAttribute("viewBox", v.map(x => x.toFixed(2)).join(" ")); document.body.dataset.zoom = (full[2] / v[2]).toFixed(2); }}
function zoom(f, cx, cy) {{
  const w = Math.min(full[2], Math.max(full[2] / 64, view[2] / f)), h = w * full[3] / full[2];
  cx = cx === undefined ? view[0] + view[2] / 2 : cx; cy = cy === undefined ? view[1] + view[3] / 2 : cy;
  setView([cx - (cx - view[0]) * w / view[2], cy - (cy - view[1]) * h / view[3], w, h]);
}}
function toPicture(e) {{ const b = svg.getBoundingClientRect(); return [view[0] + (e.clientX - b.left) / b.width * view[2], view[1] + (e.clientY - b.top) / b.height * view[3]]; }}
svg.addEventListener("wheel", e => {{ e.preventDefault(); const [x, y] = toPicture(e); zoom(e.deltaY < 0 ? 1.25 : 0.8, x, y); }}, {{ passive: false }});
let drag = null;
svg.addEventListener("pointerdown", e => {{ drag = [e.clientX, e.clientY, view.slice()]; svg.setPointerCapture(e.pointerId); }});
svg.addEventListener("pointermove", e => {{
  if (!drag) return;
  const b = svg.getBoundingClientRect(), [x0, y0, v] = drag;
  setView([v[0] - (e.clientX - x0) / b.width * v[2], v[1] - (e.clientY - y0) / b.height * v[3], v[2], v[3]]);
}});
svg.addEventListener("pointerup", () => {{ drag = null; }});
document.getElementById("zoom-in").onclick = () => zoom(1.5);
document.getElementById("zoom-out").onclick = () => zoom(1 / 1.5);
document.getElementById("reset").onclick = () => setView(full.slice());
// Search: one robot's path and marker over the dimmed others.
const list = document.getElementById("robot-names");
names.forEach(n => {{ const o = document.createElement("option"); o.value = n; list.appendChild(o); }});
let chosen = -1;
function find(name) {{
  chosen = names.indexOf(name);
  svg.querySelectorAll(".robot.found").forEach(g => g.classList.remove("found"));
  markers.forEach((m, r) => {{ m.removeAttribute("opacity"); m.setAttribute("r", big ? "4" : "11"); m.setAttribute("fill", colours[r]); m.setAttribute("stroke", "#ffffff"); }});
  svg.classList.toggle("searching", chosen >= 0);
  document.body.dataset.robot = chosen >= 0 ? name : "";
  if (chosen >= 0) {{
    const g = document.getElementById("robot-" + name);
    if (g) g.classList.add("found");
    markers.forEach((m, r) => {{ if (r !== chosen) m.setAttribute("opacity", "0.25"); }});
    // The robot found: larger, outlined, in the picture's highlight red.
    markers[chosen].setAttribute("r", big ? "9" : "14");
    markers[chosen].setAttribute("stroke", "#000000");
    if (big && colours[chosen] === "#8c8c8c") markers[chosen].setAttribute("fill", "#D55E00");
    svg.appendChild(markers[chosen]);
    // Zoomed in: the robot in the middle of the view.
    if (view[2] < full[2]) {{ const [x, y] = frames[step][chosen]; setView([x - view[2] / 2, y - view[3] / 2, view[2], view[3]]); }}
  }}
  show(step);
}}
document.getElementById("search").oninput = e => find(e.target.value.trim());
let step = 0, playing = true;
const slider = document.getElementById("slider"), label = document.getElementById("label");
function show(k) {{
  step = k;
  frames[k].forEach((p, r) => {{ markers[r].setAttribute("cx", p[0]); markers[r].setAttribute("cy", p[1]); }});
  slider.value = k;
  if (times) {{ label.textContent = "t = " + times[k].toFixed(2) + " s of " + times[times.length - 1].toFixed(2); document.body.dataset.time = times[k]; }}
  else label.textContent = "step " + k + (k < prefix ? " (prefix)" : " (suffix, repeats)");
  document.body.dataset.step = k;
  document.getElementById("found").textContent = chosen >= 0 ? names[chosen] + (regions.length ? " in " + regions[k][chosen] : "") : "";
}}
function next() {{ show(step + 1 < frames.length ? step + 1 : (times ? 0 : prefix)); }}
const play = document.getElementById("play");
play.onclick = () => {{ playing = !playing; play.textContent = playing ? "Pause" : "Play"; }};
document.getElementById("step").onclick = () => {{ playing = false; play.textContent = "Play"; next(); }};
slider.oninput = () => show(parseInt(slider.value, 10));
setInterval(() => {{ if (playing) next(); }}, times ? 40 : 700);
show(0);
setView(full.slice());
// The address may preselect a robot and a zoom: #robot=R7&zoom=2.
const wanted = new URLSearchParams(location.hash.slice(1));
if (wanted.get("zoom")) zoom(parseFloat(wanted.get("zoom")) || 1);
if (wanted.get("robot")) {{ document.getElementById("search").value = wanted.get("robot"); find(wanted.get("robot")); }}
</script>
</body></html>
"##,
        last = if timed {
            drawing
                .trace_times
                .len()
                .min(TIMED_FRAMES)
                .saturating_sub(1)
        } else {
            configs.len().saturating_sub(1)
        },
        prefix = drawing.prefix.len(),
        names = names.join(","),
        colours = colours.join(","),
        regions = regions,
    );
    Ok(page)
}

/// The most frames of a page animated along traces (25 per second of
/// playing: a minute).
pub const TIMED_FRAMES: usize = 1500;

/// A name as it may go into a script's string: characters that need no
/// escaping there.
fn safe_text(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric() || " _-.".contains(*c))
        .collect()
}
