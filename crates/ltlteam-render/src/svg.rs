//! The plan as a standalone SVG picture: the workspace, groups in colour,
//! and each robot's path with step numbers, the prefix solid and the suffix
//! dashed.

use crate::canvas::Canvas;
use crate::{escape, robot_colour, robot_label, Drawing, MARGIN, PALETTE, WIDTH};

use crate::LARGE_TEAM;

/// Maps of more regions have their names in the regions' titles only.
const MANY_REGIONS: usize = 400;
use ltlteam_env::Mission;
use std::fmt::Write;

/// A polygon's corners on the page, as an SVG `points` list.
fn points(canvas: &Canvas, poly: &[[f64; 2]]) -> String {
    poly.iter()
        .map(|&p| canvas.px(p))
        .map(|(x, y)| format!("{x:.1},{y:.1}"))
        .collect::<Vec<_>>()
        .join(" ")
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
    // The hatching of regions the task forbids.
    let _ = writeln!(
        out,
        r##"<defs><pattern id="forbidden" width="8" height="8" patternUnits="userSpaceOnUse" patternTransform="rotate(45)"><rect width="8" height="8" fill="#f3d6d6"/><path d="M0,0 L0,8" stroke="#b03030" stroke-width="2.5"/></pattern></defs>"##
    );
    let forbidden: Vec<usize> = drawing
        .forbidden
        .iter()
        .map(|q| index(q))
        .collect::<Result<_, _>>()?;
    // A large team: thin paths, no step numbers, one legend line.
    let large = drawing.robots.len() > LARGE_TEAM;
    // Regions, coloured by their first group.
    let group_colour = |r: usize| -> Option<&str> {
        env.groups
            .iter()
            .position(|g| g.regions.iter().any(|x| x.index() == r))
            .map(|i| PALETTE[(i + 4) % PALETTE.len()])
    };
    // A map of many regions (a grid map's cells): light borders, and the
    // names in the regions' titles only.
    let many = shapes.len() > MANY_REGIONS;
    let (border, border_width) = if many {
        ("#d0d0d0", "0.4")
    } else {
        ("#555555", "1")
    };
    let _ = writeln!(out, r#"<g id="regions">"#);
    for (i, shape) in shapes.iter().enumerate() {
        let fill = if forbidden.contains(&i) {
            "url(#forbidden)"
        } else {
            group_colour(i).unwrap_or("#eeeeee")
        };
        let opacity = if group_colour(i).is_some() && !forbidden.contains(&i) {
            "0.45"
        } else {
            "1"
        };
        match &shape.polygon {
            Some(poly) => {
                let _ = writeln!(
                    out,
                    r##"<polygon points="{}" fill="{fill}" fill-opacity="{opacity}" stroke="{border}" stroke-width="{border_width}"><title>{}</title></polygon>"##,
                    points(&canvas, poly),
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
    for (i, shape) in shapes.iter().enumerate().filter(|_| !many) {
        let (x, y) = px(shape.centre);
        let _ = writeln!(
            out,
            r##"<text x="{x:.1}" y="{:.1}" font-size="{font}" text-anchor="middle" fill="#555555">{}</text>"##,
            y - 9.0,
            escape(&env.regions[i].name)
        );
    }
    let _ = writeln!(out, "</g>");
    // A large team: the traffic, how often a robot moves into each region
    // over the plan (prefix, one round of the cycle and back), darker for
    // more; regions robots only stand in stay light.
    let configs: Vec<&Vec<String>> = drawing.prefix.iter().chain(&drawing.suffix).collect();
    if large {
        let mut visits = vec![0usize; shapes.len()];
        let back = drawing.suffix.first();
        for (k, c) in configs.iter().enumerate() {
            let Some(next) = configs.get(k + 1).copied().or(back) else {
                continue;
            };
            for (a, b) in c.iter().zip(next) {
                if a != b {
                    visits[index(b)?] += 1;
                }
            }
        }
        let most = visits.iter().copied().max().unwrap_or(0).max(1);
        let _ = writeln!(out, r#"<g id="density">"#);
        for (i, shape) in shapes.iter().enumerate() {
            if visits[i] == 0 {
                continue;
            }
            let opacity = 0.12 + 0.6 * visits[i] as f64 / most as f64;
            let title = format!(
                "{}: entered {} time{}",
                env.regions[i].name,
                visits[i],
                if visits[i] == 1 { "" } else { "s" }
            );
            match &shape.polygon {
                Some(poly) => {
                    let _ = writeln!(
                        out,
                        r##"<polygon points="{}" fill="#E69F00" fill-opacity="{opacity:.2}" stroke="none"><title>{}</title></polygon>"##,
                        points(&canvas, poly),
                        escape(&title)
                    );
                }
                None => {
                    let (x, y) = px(shape.centre);
                    let _ = writeln!(
                        out,
                        r##"<circle cx="{x:.1}" cy="{y:.1}" r="14" fill="#E69F00" fill-opacity="{opacity:.2}"><title>{}</title></circle>"##,
                        escape(&title)
                    );
                }
            }
        }
        let _ = writeln!(out, "</g>");
    }
    // A large team's few robots drawn in colour on top: those the task
    // names, else the three that move the most.
    let highlighted = crate::highlighted(mission, drawing);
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
    // Continuous traces, thin, under the plan's paths.
    if !drawing.traces.is_empty() {
        let _ = writeln!(out, r#"<g id="traces" opacity="0.8">"#);
        for (r, trace) in drawing.traces.iter().enumerate() {
            let colour = crate::picture_colour(mission, drawing, &highlighted, r);
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.2" stroke-linejoin="round"/>"#,
                points(&canvas, trace)
            );
        }
        let _ = writeln!(out, "</g>");
    }
    // Paths: prefix solid, suffix dashed, and back to the suffix's start;
    // a large team's highlighted robots last, on top.
    let p = drawing.prefix.len();
    let mut order: Vec<usize> = (0..drawing.robots.len())
        .filter(|r| !highlighted.contains(r))
        .collect();
    order.extend(&highlighted);
    for r in order {
        let name = &drawing.robots[r];
        let lit = large && highlighted.contains(&r);
        let (width, dots) = match (large, lit) {
            (false, _) => (3.0, 7.0),
            (true, true) => (3.0, 4.0),
            (true, false) => (1.0, 2.0),
        };
        let colour = crate::picture_colour(mission, drawing, &highlighted, r);
        // Offset each robot a little so that shared corridors stay readable
        // (a large team's within a few pixels).
        let off = if large {
            ((r % 5) as f64 - 2.0) * 1.5
        } else {
            (r as f64 - (drawing.robots.len() as f64 - 1.0) / 2.0) * 4.0
        };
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
        let _ = writeln!(
            out,
            r#"<g id="robot-{}" class="robot{}"{}><title>{}</title>"#,
            escape(name),
            if lit { " highlighted" } else { "" },
            if large && !lit {
                r#" opacity="0.55""#
            } else {
                ""
            },
            escape(name)
        );
        if p > 0 {
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="{width}" stroke-linejoin="round"/>"#,
                line(0, p.min(pts.len() - 1))
            );
        }
        let mut cycle = line(p, pts.len() - 1);
        let (x0, y0) = pts[p];
        cycle.push_str(&format!(" {x0:.1},{y0:.1}"));
        let _ = writeln!(
            out,
            r#"<polyline points="{cycle}" fill="none" stroke="{colour}" stroke-width="{width}" stroke-dasharray="8 5" stroke-linejoin="round"/>"#
        );
        if large {
            // The start only: a dot.
            let (x, y) = pts[0];
            let _ = writeln!(
                out,
                r#"<circle cx="{x:.1}" cy="{y:.1}" r="{dots}" fill="{colour}"/>"#
            );
        } else {
            // Step numbers below the centre, clear of the region's label
            // above it.
            for (k, &(x, y)) in pts.iter().enumerate() {
                let _ = writeln!(
                    out,
                    r##"<circle cx="{x:.1}" cy="{:.1}" r="{dots}" fill="{colour}"/><text x="{x:.1}" y="{:.1}" font-size="9" text-anchor="middle" fill="#ffffff">{k}</text>"##,
                    y + 4.0,
                    y + 7.0
                );
            }
        }
        let _ = writeln!(out, "</g>");
    }
    // Legend: the robots (a large team's classes, or its size), the
    // groups' colours, the hatching, and how paths are drawn.
    let mut x = MARGIN;
    let y = height - 16.0;
    let swatch = |out: &mut String, x: &mut f64, fill: &str, label: &str| {
        let _ = writeln!(
            out,
            r##"<rect x="{:.1}" y="{:.1}" width="14" height="14" fill="{fill}" stroke="#888888" stroke-width="0.5"/><text x="{:.1}" y="{y:.1}" font-size="13" fill="#222222">{}</text>"##,
            *x,
            y - 12.0,
            *x + 18.0,
            escape(label)
        );
        *x += 30.0 + 7.5 * label.chars().count() as f64;
    };
    if !large {
        for r in 0..drawing.robots.len() {
            let colour = robot_colour(mission, drawing, r);
            swatch(&mut out, &mut x, colour, &robot_label(mission, drawing, r));
        }
    } else if mission.declares_classes {
        for (c, class) in mission.classes.iter().enumerate() {
            let count = mission
                .robots
                .iter()
                .filter(|r| r.class.index() == c)
                .count();
            let label = format!("{} ({count} robots)", class.name);
            swatch(&mut out, &mut x, PALETTE[c % PALETTE.len()], &label);
        }
    } else {
        let label = format!("{} robots (grey)", drawing.robots.len());
        swatch(&mut out, &mut x, "#8c8c8c", &label);
    }
    if large {
        for &r in &highlighted {
            let colour = crate::picture_colour(mission, drawing, &highlighted, r);
            swatch(&mut out, &mut x, colour, &robot_label(mission, drawing, r));
        }
        swatch(
            &mut out,
            &mut x,
            "#E69F00",
            "traffic (darker: more moves in)",
        );
    }
    // At most a few groups: the regions' titles name the rest.
    const GROUPS_SHOWN: usize = 4;
    for (i, g) in env.groups.iter().enumerate().take(GROUPS_SHOWN) {
        swatch(
            &mut out,
            &mut x,
            PALETTE[(i + 4) % PALETTE.len()],
            &format!("group {}", g.name),
        );
    }
    if env.groups.len() > GROUPS_SHOWN {
        let more = format!("+{} groups", env.groups.len() - GROUPS_SHOWN);
        let _ = writeln!(
            out,
            r##"<text x="{x:.1}" y="{y:.1}" font-size="13" fill="#222222">{more}</text>"##
        );
        x += 20.0 + 7.5 * more.len() as f64;
    }
    if !forbidden.is_empty() {
        swatch(&mut out, &mut x, "url(#forbidden)", "forbidden by the task");
    }
    let steps = if large {
        "dots: starts"
    } else {
        "numbers are steps"
    };
    let how = format!(
        "solid: prefix, dashed: suffix (repeated); {steps}{}",
        if drawing.history.is_empty() {
            ""
        } else {
            "; grey: before the revision; red: blocked"
        }
    ) + if drawing.traces.is_empty() {
        ""
    } else {
        "; thin: the traces under the controllers"
    };
    // On the line of swatches if it fits, else on a line above them.
    let (hx, hy) = if x + 6.5 * how.chars().count() as f64 <= WIDTH {
        (x, y)
    } else {
        (MARGIN, y - 20.0)
    };
    let _ = writeln!(
        out,
        r##"<text x="{hx:.1}" y="{hy:.1}" font-size="13" fill="#222222">{}</text>"##,
        escape(&how)
    );
    out.push_str("</svg>\n");
    Ok(out)
}
