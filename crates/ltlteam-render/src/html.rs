//! The plan as a self-contained animated page.

use crate::canvas::Canvas;
use crate::{robot_colour, svg, Drawing};
use ltlteam_env::Mission;
use std::fmt::Write;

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
