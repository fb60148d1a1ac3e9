//! `ltlteam plan` and `ltlteam verify`.

use crate::render;
use ltlteam_automata::hoa;
use ltlteam_env::{parse_mission_with, LassoMode, Mission, COST_SCALE};
use ltlteam_plan::{satisfying_starts, verify, Engine, Options, Outcome, Plan, PlanError, Stats};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// Arguments of `ltlteam plan`.
#[derive(clap::Args)]
pub struct PlanArgs {
    /// The mission file (YAML or JSON).
    mission: PathBuf,
    /// Print the plan as JSON (schema ltlteam/plan/v1).
    #[arg(long)]
    json: bool,
    /// Also write the JSON plan to this file.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// Plan with this automaton (HOA) instead of translating the task.
    #[arg(long, value_name = "FILE.hoa")]
    automaton: Option<PathBuf>,
    /// alpha in: prefix cost + alpha × suffix cost (overrides the mission).
    #[arg(long, value_name = "ALPHA")]
    suffix_weight: Option<f64>,
    /// Where the cycle may be entered: free or accepting (overrides the mission).
    #[arg(long, value_name = "MODE")]
    lasso: Option<String>,
    /// Also report from how many starts the task can be satisfied.
    #[arg(long)]
    all_starts: bool,
    /// Stop with status "limit" beyond this many product states.
    #[arg(long, value_name = "N")]
    max_states: Option<usize>,
    /// Stop with status "limit" after this many seconds.
    #[arg(long, value_name = "SECONDS")]
    time_limit: Option<f64>,
    /// Stop with status "limit" when the product's memory passes this size
    /// (for example 8G or 512M).
    #[arg(long, value_name = "SIZE")]
    memory_limit: Option<String>,
    /// Accept a plan proven within this factor of the optimum (at least 1;
    /// 1 is exact), found faster.
    #[arg(long, value_name = "W")]
    suboptimal: Option<f64>,
    /// The search: astar (guided by lower bounds) or dijkstra (the whole
    /// product, the reference).
    #[arg(long, value_name = "ENGINE", default_value = "astar")]
    search: String,
    /// No progress display on stderr.
    #[arg(short, long)]
    quiet: bool,
}

/// Parses sizes such as `8G`, `512M`, `100K` or a number of bytes.
fn parse_size(text: &str) -> Option<u64> {
    let t = text.trim();
    let (digits, unit) = match t.char_indices().find(|(_, c)| c.is_ascii_alphabetic()) {
        Some((i, _)) => (&t[..i], t[i..].to_ascii_uppercase()),
        None => (t, String::new()),
    };
    let x: f64 = digits.trim().parse().ok()?;
    let scale: f64 = match unit.trim_end_matches("IB").trim_end_matches('B') {
        "" => 1.0,
        "K" => 1024.0,
        "M" => 1024.0 * 1024.0,
        "G" => 1024.0 * 1024.0 * 1024.0,
        "T" => 1024.0f64.powi(4),
        _ => return None,
    };
    (x.is_finite() && x > 0.0).then_some((x * scale) as u64)
}

/// Arguments of `ltlteam verify`.
#[derive(clap::Args)]
pub struct VerifyArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
}

fn read_text(path: &Path) -> Result<String, String> {
    let bytes =
        std::fs::read(path).map_err(|e| format!("error: cannot read {}: {e}", path.display()))?;
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "error: {} is not UTF-8 text (invalid byte at offset {})",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })
}

/// Reads and checks a mission, with messages that point into the file.
fn load_mission(path: &Path) -> Result<(Mission, String), String> {
    let text = read_text(path)?;
    let file = path.display().to_string();
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let load = |name: &str| -> Result<Vec<u8>, String> {
        let p = dir.join(name);
        std::fs::read(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))
    };
    let mission = parse_mission_with(&text, &load).map_err(|e| match e.pos {
        Some(p) => render::at(
            &file,
            &text,
            p.line,
            p.column,
            &e.message,
            e.help.as_deref(),
        ),
        None => format!("error: {file}: {e}"),
    })?;
    Ok((mission, text))
}

/// Where in the file a byte offset of the task text is.
fn task_column(mission: &Mission, offset: usize) -> (usize, usize) {
    let before = &mission.task[..offset.min(mission.task.len())];
    if before.contains('\n') {
        return (mission.task_pos.line, mission.task_pos.column);
    }
    (
        mission.task_pos.line,
        mission.task_pos.column + usize::from(mission.task_quoted) + before.chars().count(),
    )
}

fn plan_error(mission: &Mission, text: &str, file: &str, e: &PlanError) -> String {
    match e {
        PlanError::Task(pe) => {
            let (l, c) = task_column(mission, pe.offset());
            render::at(
                file,
                text,
                l,
                c,
                &format!("the task does not parse: {}", pe.message()),
                None,
            )
        }
        PlanError::UnknownAtom {
            name,
            offset: Some(o),
            suggestion,
        } => {
            let (l, c) = task_column(mission, *o);
            render::at(
                file,
                text,
                l,
                c,
                &format!("'{name}' in the task is neither a region nor a group"),
                suggestion.as_deref(),
            )
        }
        other => format!("error: {file}: {other}"),
    }
}

fn names(mission: &Mission, cs: &[Vec<ltlteam_env::RegionId>]) -> Vec<Vec<String>> {
    cs.iter()
        .map(|c| {
            c.iter()
                .map(|r| mission.environment.regions[r.index()].name.clone())
                .collect()
        })
        .collect()
}

/// A count as a JSON number: exact while it fits in 64 bits.
fn count(x: u128) -> Value {
    match u64::try_from(x) {
        Ok(v) => Value::from(v),
        Err(_) => Value::from(x as f64),
    }
}

fn stats_json(s: &Stats) -> Value {
    json!({
        "team_states": count(s.team_states),
        "quotient_states": count(s.quotient_states),
        "automaton_states": s.automaton_states,
        "product_states": s.product_states,
        "expanded": s.expanded,
        "partial_nodes": s.partial_nodes,
        "bytes": s.bytes,
        "search": s.engine.name(),
        "handed_over_at": s.handed_over_at,
        "time_ms": (s.time_ms * 1000.0).round() / 1000.0,
    })
}

fn plan_json(
    mission: &Mission,
    outcome: &Outcome,
    stats: &Stats,
    starts: Option<(u64, u128)>,
) -> Value {
    let robots: Vec<&str> = mission.robots.iter().map(|r| r.name.as_str()).collect();
    let mut v = match outcome {
        Outcome::Found(p) => json!({
            "schema": "ltlteam/plan/v1",
            "status": "found",
            "robots": robots,
            "prefix": names(mission, &p.prefix),
            "suffix": names(mission, &p.suffix),
            "suffix_cycles": p.suffix_cycles,
            "cost": {
                "prefix": render::json_number(p.prefix_cost as u128, 1000),
                "suffix": render::json_number(p.suffix_cost as u128, 1000),
                "suffix_weight": render::json_number(mission.objective.suffix_weight as u128, 1000),
                "objective": render::json_number(p.objective, 1_000_000),
            },
            "lower_bound": render::json_number(stats.lower_bound.unwrap_or(p.objective), 1_000_000),
            "optimal": stats.lower_bound.is_none_or(|lb| lb == p.objective),
        }),
        Outcome::Infeasible(reason) => json!({
            "schema": "ltlteam/plan/v1", "status": "infeasible", "robots": robots, "reason": reason,
        }),
        Outcome::Limit {
            reason,
            plan,
            lower_bound,
        } => {
            let mut v = json!({
                "schema": "ltlteam/plan/v1", "status": "limit", "robots": robots, "reason": reason,
            });
            if let Some(p) = plan {
                v["prefix"] = json!(names(mission, &p.prefix));
                v["suffix"] = json!(names(mission, &p.suffix));
                v["suffix_cycles"] = json!(p.suffix_cycles);
                v["cost"] = json!({
                    "prefix": render::json_number(p.prefix_cost as u128, 1000),
                    "suffix": render::json_number(p.suffix_cost as u128, 1000),
                    "suffix_weight": render::json_number(mission.objective.suffix_weight as u128, 1000),
                    "objective": render::json_number(p.objective, 1_000_000),
                });
            }
            if let Some(lb) = lower_bound {
                v["lower_bound"] = render::json_number(*lb, 1_000_000);
                if let Some(p) = plan {
                    v["gap"] = render::json_number(p.objective - lb, 1_000_000);
                }
            }
            v
        }
    };
    v["stats"] = stats_json(stats);
    if let Some((q, r)) = starts {
        v["satisfying_starts"] = json!({"quotient": q, "robots": count(r)});
    }
    v
}

fn table(mission: &Mission, p: &Plan) -> String {
    let robots: Vec<&str> = mission.robots.iter().map(|r| r.name.as_str()).collect();
    let configs: Vec<Vec<String>> = names(mission, &p.prefix)
        .into_iter()
        .chain(names(mission, &p.suffix))
        .collect();
    let width = configs
        .iter()
        .flatten()
        .map(|s| s.chars().count())
        .chain(robots.iter().map(|r| r.chars().count()))
        .max()
        .unwrap_or(2);
    let mut out = format!("{:>5}", "step");
    for r in &robots {
        out.push_str(&format!("  {r:<width$}"));
    }
    out.push('\n');
    for (k, c) in configs.iter().enumerate() {
        out.push_str(&format!("{k:>5}"));
        for r in c {
            out.push_str(&format!("  {r:<width$}"));
        }
        if k == 0 && !p.prefix.is_empty() {
            out.push_str("   prefix");
        }
        if k == p.prefix.len() {
            out.push_str("   suffix, repeated forever");
        }
        out.push('\n');
    }
    let alpha = render::thousandths(mission.objective.suffix_weight as u128);
    out.push_str(&format!(
        "cost: prefix {}, suffix {} per cycle{}, objective {} (prefix + {alpha} x suffix)\n",
        render::thousandths(p.prefix_cost as u128),
        render::thousandths(p.suffix_cost as u128),
        if p.suffix_cycles > 1 {
            format!(
                " (the listed suffix is {} cycles, until every robot is back)",
                p.suffix_cycles
            )
        } else {
            String::new()
        },
        render::millionths(p.objective),
    ));
    out
}

fn stats_line(s: &Stats) -> String {
    format!(
        "ordered team states {}, quotient states {}, automaton states {}, product states stored {}, expanded {}, partial nodes {} ({}, {} MiB), time {:.3} ms\n",
        s.team_states,
        s.quotient_states,
        s.automaton_states,
        s.product_states,
        s.expanded,
        s.partial_nodes,
        match s.handed_over_at {
            Some(k) => format!("dijkstra after A* stored {k} states"),
            None => s.engine.name().to_string(),
        },
        s.bytes >> 20,
        s.time_ms
    )
}

/// Runs `ltlteam plan`: 0 found, 1 infeasible, 2 bad input, 3 limit.
pub fn run_plan(args: PlanArgs) -> u8 {
    let file = args.mission.display().to_string();
    let (mut mission, text) = match load_mission(&args.mission) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    if let Some(w) = args.suffix_weight {
        if !(w.is_finite() && w > 0.0 && w <= 1e9) || (w * COST_SCALE as f64).round() < 1.0 {
            eprintln!(
                "error: --suffix-weight must be a number above 0 (at least 0.001), found {w}"
            );
            return 2;
        }
        mission.objective.suffix_weight = (w * COST_SCALE as f64).round() as u64;
    }
    if let Some(l) = &args.lasso {
        mission.objective.lasso = match l.as_str() {
            "free" => LassoMode::Free,
            "accepting" => LassoMode::Accepting,
            _ => {
                eprintln!("error: --lasso takes 'free' or 'accepting', found '{l}'");
                return 2;
            }
        };
    }
    let automaton = match &args.automaton {
        Some(path) => {
            let t = match read_text(path) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("{e}");
                    return 2;
                }
            };
            match hoa::parse_hoa(&t) {
                Ok(b) => Some(b),
                Err(e) => {
                    eprintln!(
                        "{}",
                        render::at(
                            &path.display().to_string(),
                            &t,
                            e.line,
                            e.column,
                            &e.message,
                            None
                        )
                    );
                    return 2;
                }
            }
        }
        None => None,
    };
    let mut limits = ltlteam_plan::limits::Limits {
        max_states: args.max_states,
        ..Default::default()
    };
    if let Some(t) = args.time_limit {
        if !(t.is_finite() && t > 0.0) {
            eprintln!("error: --time-limit takes a number of seconds above 0, found {t}");
            return 2;
        }
        limits.deadline =
            Some(std::time::Instant::now() + std::time::Duration::from_secs_f64(t.min(1e9)));
    }
    if let Some(m) = &args.memory_limit {
        match parse_size(m) {
            Some(b) => limits.memory_bytes = Some(b),
            None => {
                eprintln!("error: --memory-limit takes a size such as 8G or 512M, found '{m}'");
                return 2;
            }
        }
    }
    let cancel = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    {
        let flag = cancel.clone();
        // If a handler cannot be installed, Ctrl-C simply ends the process.
        let _ = ctrlc::set_handler(move || flag.store(true, std::sync::atomic::Ordering::Relaxed));
    }
    limits.cancel = Some(cancel);
    let engine = match args.search.as_str() {
        "astar" => Engine::AStar,
        "dijkstra" => Engine::Dijkstra,
        other => {
            eprintln!("error: --search takes 'astar' or 'dijkstra', found '{other}'");
            return 2;
        }
    };
    let suboptimal = match args.suboptimal {
        None => None,
        Some(w) if w.is_finite() && (1.0..=1e6).contains(&w) => {
            let w = (w * 1000.0).round() as u64;
            (w > 1000).then_some(w)
        }
        Some(w) => {
            eprintln!("error: --suboptimal takes a factor of at least 1 (such as 1.5), found {w}");
            return 2;
        }
    };
    if suboptimal.is_some() && engine == Engine::Dijkstra {
        eprintln!("error: --suboptimal needs --search astar");
        return 2;
    }
    let options = Options {
        automaton: automaton.clone(),
        limits,
        engine,
        suboptimal,
    };
    let bar = (!args.quiet && std::io::IsTerminal::is_terminal(&std::io::stderr())).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                .expect("a valid template"),
        );
        bar
    });
    let clock = std::time::Instant::now();
    let mut report = |p: ltlteam_plan::limits::Progress| {
        if let Some(bar) = &bar {
            let secs = clock.elapsed().as_secs_f64().max(1e-3);
            let mut msg = format!(
                "{} product states, {:.0}/s, {} MiB",
                p.states,
                p.states as f64 / secs,
                p.bytes >> 20
            );
            if let Some(b) = p.bound {
                msg.push_str(&format!(", bound {}", render::millionths(b)));
            }
            if let Some(b) = p.best {
                msg.push_str(&format!(", best {}", render::millionths(b)));
            }
            bar.set_message(msg);
            bar.tick();
        }
    };
    // Counted first: when the count cannot be made, nothing is planned.
    let starts = if args.all_starts {
        match satisfying_starts(&mission, automaton) {
            Ok((q, r, _)) => Some((q, r)),
            Err(e) => {
                eprintln!("{}", plan_error(&mission, &text, &file, &e));
                return 2;
            }
        }
    } else {
        None
    };
    let result = ltlteam_plan::plan_with_progress(&mission, options, &mut report);
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let (outcome, stats) = match result {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{}", plan_error(&mission, &text, &file, &e));
            return if matches!(e, PlanError::Unverified(_)) {
                70
            } else {
                2
            };
        }
    };
    let json = plan_json(&mission, &outcome, &stats, starts);
    let pretty = serde_json::to_string_pretty(&json).expect("JSON values serialize");
    if let Some(out) = &args.output {
        if let Err(e) = std::fs::write(out, format!("{pretty}\n")) {
            eprintln!("error: cannot write {}: {e}", out.display());
            return 2;
        }
    }
    if args.json {
        outln!("{pretty}");
    } else {
        match &outcome {
            Outcome::Found(p) => {
                out!("{}", table(&mission, p));
                if let (Some(w), Some(lb)) = (suboptimal, stats.lower_bound) {
                    outln!(
                        "bounded-suboptimal (--suboptimal {}): proven within a factor {} of the optimum, which is at least {}",
                        render::thousandths(w as u128),
                        render::thousandths(w as u128),
                        render::millionths(lb)
                    );
                }
            }
            Outcome::Infeasible(r) => outln!("infeasible: {r}"),
            Outcome::Limit {
                reason,
                plan,
                lower_bound,
            } => {
                outln!("limit: {reason}");
                if let Some(p) = plan {
                    out!("best plan so far:\n{}", table(&mission, p));
                    if let Some(lb) = lower_bound {
                        outln!(
                            "proven: the optimum is at least {}, so this plan is within {} of it",
                            render::millionths(*lb),
                            render::millionths(p.objective - lb)
                        );
                    }
                } else if let Some(lb) = lower_bound {
                    outln!(
                        "proven: the optimum, if any, is at least {}",
                        render::millionths(*lb)
                    );
                }
            }
        }
        if let Some((q, r)) = starts {
            outln!(
                "satisfying starts: {q} quotient configurations, {r} robot-specific configurations"
            );
        }
        out!("{}", stats_line(&stats));
    }
    match outcome {
        Outcome::Found(_) => 0,
        Outcome::Infeasible(_) => 1,
        Outcome::Limit { .. } => 3,
    }
}

fn configs_from(v: &Value, key: &str) -> Result<Vec<Vec<String>>, String> {
    let arr = v
        .get(key)
        .and_then(Value::as_array)
        .ok_or(format!("the plan has no '{key}' list"))?;
    arr.iter()
        .map(|c| {
            c.as_array()
                .ok_or(format!(
                    "'{key}' must list configurations (lists of region names)"
                ))?
                .iter()
                .map(|r| {
                    r.as_str()
                        .map(str::to_owned)
                        .ok_or(format!("'{key}' holds a region that is not a name"))
                })
                .collect()
        })
        .collect()
}

/// Reads a mission and a plan file (JSON), with messages that point into
/// them.
fn load_mission_and_plan(mission: &Path, plan: &Path) -> Result<(Mission, Value), String> {
    let (mission, _) = load_mission(mission)?;
    let text = read_text(plan)?;
    let v: Value = serde_json::from_str(&text).map_err(|e| {
        render::at(
            &plan.display().to_string(),
            &text,
            e.line(),
            e.column(),
            &format!("not valid JSON: {e}"),
            None,
        )
    })?;
    Ok((mission, v))
}

fn fixed(v: Option<&Value>, scale: f64) -> Option<u128> {
    v.and_then(Value::as_f64)
        .map(|x| (x * scale).round() as u128)
}

/// Runs `ltlteam verify`: 0 valid, 1 invalid, 2 bad input.
pub fn run_verify(args: VerifyArgs) -> u8 {
    let (mission, v) = match load_mission_and_plan(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    // The objective is checked with the weight the plan was made with (it
    // may come from --suffix-weight rather than the mission).
    let mut mission = mission;
    if let Some(w) = v
        .get("cost")
        .and_then(|c| fixed(c.get("suffix_weight"), 1000.0))
    {
        match u64::try_from(w) {
            Ok(w) if w > 0 => mission.objective.suffix_weight = w,
            _ => {
                eprintln!(
                    "error: {}: cost.suffix_weight must be a number above 0",
                    args.plan.display()
                );
                return 2;
            }
        }
    }
    let parsed = (|| -> Result<verify::PlanToCheck, String> {
        if v.get("status").and_then(Value::as_str) != Some("found") {
            return Err("the plan's status is not \"found\": there is nothing to verify".into());
        }
        let robots = v
            .get("robots")
            .and_then(Value::as_array)
            .ok_or("the plan has no 'robots' list")?;
        let robots = robots
            .iter()
            .map(|r| {
                r.as_str()
                    .map(str::to_owned)
                    .ok_or("a robot name is not a string")
            })
            .collect::<Result<Vec<_>, _>>()?;
        let cost = v.get("cost");
        let claimed = match cost {
            Some(c) => Some((
                fixed(c.get("prefix"), 1000.0).ok_or("cost.prefix is missing")? as u64,
                fixed(c.get("suffix"), 1000.0).ok_or("cost.suffix is missing")? as u64,
                fixed(c.get("objective"), 1e6).ok_or("cost.objective is missing")?,
            )),
            None => None,
        };

        Ok(verify::PlanToCheck {
            robots,
            prefix: configs_from(&v, "prefix")?,
            suffix: configs_from(&v, "suffix")?,
            suffix_cycles: v.get("suffix_cycles").and_then(Value::as_u64).unwrap_or(1),
            claimed,
        })
    })();
    let check = match parsed {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {}: {e}", args.plan.display());
            return 2;
        }
    };
    match verify::verify(&mission, &check) {
        Ok(r) => {
            outln!(
                "valid: prefix cost {}, suffix cost {}, objective {}",
                render::thousandths(r.prefix_cost as u128),
                render::thousandths(r.suffix_cost as u128),
                render::millionths(r.objective)
            );
            0
        }
        Err(e) => {
            outln!("invalid: {e}");
            1
        }
    }
}

/// Arguments of `ltlteam render`.
#[derive(clap::Args)]
pub struct RenderArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Where to write: .svg (a picture), .html (an animated page), or .json
    /// / .csv (waypoints per robot in map coordinates).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
}

/// Waypoints as JSON, schema `ltlteam/waypoints/v1`.
fn waypoints_json(
    drawing: &ltlteam_render::Drawing,
    routes: &[ltlteam_render::waypoints::Route],
) -> String {
    let points = |ps: &[(String, f64, f64)]| -> Vec<Value> {
        ps.iter()
            .map(|(r, x, y)| json!({"region": r, "x": x, "y": y}))
            .collect()
    };
    let robots: Vec<Value> = drawing
        .robots
        .iter()
        .zip(routes)
        .map(|(name, (prefix, suffix))| json!({"name": name, "prefix": points(prefix), "suffix": points(suffix)}))
        .collect();
    let v = json!({"schema": "ltlteam/waypoints/v1", "robots": robots});
    format!(
        "{}\n",
        serde_json::to_string_pretty(&v).expect("JSON values serialize")
    )
}

/// Runs `ltlteam render`: 0 written, 2 bad input.
pub fn run_render(args: RenderArgs) -> u8 {
    let (mission, v) = match load_mission_and_plan(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let drawing = (|| -> Result<ltlteam_render::Drawing, String> {
        let robots = v
            .get("robots")
            .and_then(Value::as_array)
            .ok_or("the plan has no 'robots' list")?;
        Ok(ltlteam_render::Drawing {
            robots: robots
                .iter()
                .map(|r| r.as_str().unwrap_or("?").to_owned())
                .collect(),
            prefix: configs_from(&v, "prefix")?,
            suffix: configs_from(&v, "suffix")?,
        })
    })();
    let drawing = match drawing {
        Ok(d) if !d.suffix.is_empty() => d,
        Ok(_) => {
            eprintln!(
                "error: {}: the plan has an empty suffix: nothing to draw",
                args.plan.display()
            );
            return 2;
        }
        Err(e) => {
            eprintln!("error: {}: {e}", args.plan.display());
            return 2;
        }
    };
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("");
    let picture = match ext {
        "svg" => ltlteam_render::svg(&mission, &drawing),
        "html" | "htm" => ltlteam_render::html(&mission, &drawing),
        "json" | "csv" => ltlteam_render::waypoints::routes(&mission, &drawing).map(|routes| {
            if ext == "json" {
                waypoints_json(&drawing, &routes)
            } else {
                ltlteam_render::waypoints::to_csv(&drawing, &routes)
            }
        }),
        _ => Err(format!("cannot write '.{ext}' files; name an .svg, .html, .json (waypoints) or .csv (waypoints) file")),
    };
    match picture {
        Ok(s) => match std::fs::write(&args.output, s) {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("error: cannot write {}: {e}", args.output.display());
                2
            }
        },
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}
