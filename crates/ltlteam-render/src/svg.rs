//! The plan as a standalone SVG picture: the workspace, groups in colour,
//! and each robot's path with step numbers, the prefix solid and the suffix
//! dashed.

use crate::canvas::Canvas;
use crate::{escape, robot_colour, robot_label, Drawing, MARGIN, PALETTE, WIDTH};
use ltlteam_env::Mission;
use std::fmt::Write;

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
    // What a revision closed: blocked regions and passages, crossed out.
    let cross = |out: &mut String, (x, y): (f64, f64), r: f64| {
        let _ = writeln!(
            out,
            r##"<path d="M{:.1},{:.1} L{:.1},{:.1} M{:.1},{:.1} L{:.1},{:.1}" stroke="#cc0000" stroke-width="3"/>"##,
            x - r,
            y - r,
            x + r,
            y + r,
            x - r,
            y + r,
            x + r,
            y - r
        );
    };
    if !drawing.blocked.is_empty() || !drawing.closed.is_empty() {
        let _ = writeln!(out, r#"<g id="blocked">"#);
        for q in &drawing.blocked {
            let i = index(q)?;
            cross(&mut out, px(shapes[i].centre), 16.0);
        }
        for [a, b] in &drawing.closed {
            let (i, j) = (index(a)?, index(b)?);
            let ((x1, y1), (x2, y2)) = (px(shapes[i].centre), px(shapes[j].centre));
            cross(&mut out, ((x1 + x2) / 2.0, (y1 + y2) / 2.0), 7.0);
        }
        let _ = writeln!(out, "</g>");
    }
    // The history before a revised plan, grey, up to the plan's start.
    if !drawing.history.is_empty() {
        let _ = writeln!(out, r#"<g id="history" opacity="0.6">"#);
        let first = drawing.prefix.first().or(drawing.suffix.first());
        for r in 0..drawing.robots.len() {
            let off = (r as f64 - (drawing.robots.len() as f64 - 1.0) / 2.0) * 4.0;
            let mut pts = Vec::new();
            for c in drawing.history.iter().chain(first) {
                let i = index(c.get(r).ok_or("a configuration lists too few regions")?)?;
                let (x, y) = px(shapes[i].centre);
                pts.push(format!("{:.1},{:.1}", x + off, y + off));
            }
            let _ = writeln!(
                out,
                r##"<polyline points="{}" fill="none" stroke="#999999" stroke-width="2" stroke-linejoin="round"/>"##,
                pts.join(" ")
            );
        }
        let _ = writeln!(out, "</g>");
    }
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
        r##"<text x="{x:.1}" y="{y:.1}" font-size="13" fill="#222222">solid: prefix, dashed: suffix (repeated); numbers are steps{}</text>"##,
        if drawing.history.is_empty() {
            ""
        } else {
            "; grey: before the revision; red: blocked"
        }
    );
    out.push_str("</svg>\n");
    Ok(out)
}
