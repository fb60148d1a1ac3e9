//! Missions for the unit tests: grids of cells `cX_Y`, 4-connected, and paths of named regions.

use ltlteam_env::Mission;

/// A `w` × `h` grid with robots `R0`, `R1`, … (or `R1`, `R2`, … when
/// `from_one`) at `starts`, the task `task` and the suffix weight `alpha`.
pub(crate) fn grid(
    (w, h): (usize, usize),
    starts: &[(usize, usize)],
    from_one: bool,
    task: &str,
    alpha: &str,
) -> Mission {
    let cell = |x: usize, y: usize| format!("c{x}_{y}");
    let mut regions = Vec::new();
    let mut edges = Vec::new();
    for y in 0..h {
        for x in 0..w {
            regions.push(cell(x, y));
            if x + 1 < w {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
            }
            if y + 1 < h {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x, y + 1)));
            }
        }
    }
    let first = usize::from(from_one);
    let robots: String = starts
        .iter()
        .enumerate()
        .map(|(i, &(x, y))| format!("  - {{name: R{}, start: {}}}\n", i + first, cell(x, y)))
        .collect();
    let text = format!(
        "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n{robots}task: \"{task}\"\nobjective: {{suffix_weight: {alpha}}}\n",
        regions.join(", "),
        edges.join(", ")
    );
    ltlteam_env::parse_mission(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// A path of the regions `regions` (each next to the one after it), the
/// groups `groups`, robots `R1`, `R2`, … at `starts`, and the task `task`.
pub(crate) fn path(
    regions: &[&str],
    groups: &[(&str, &[&str])],
    starts: &[&str],
    task: &str,
) -> Mission {
    let edges: Vec<String> = regions
        .windows(2)
        .map(|w| format!("[{}, {}]", w[0], w[1]))
        .collect();
    let groups: String = if groups.is_empty() {
        String::new()
    } else {
        let rows: String = groups
            .iter()
            .map(|(name, members)| format!("    {name}: [{}]\n", members.join(", ")))
            .collect();
        format!("  groups:\n{rows}")
    };
    let robots: String = starts
        .iter()
        .enumerate()
        .map(|(i, s)| format!("  - {{name: R{}, start: {s}}}\n", i + 1))
        .collect();
    let text = format!(
        "environment:\n  regions: [{}]\n  edges: [{}]\n{groups}robots:\n{robots}task: \"{task}\"\n",
        regions.join(", "),
        edges.join(", ")
    );
    ltlteam_env::parse_mission(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// The path `a`–`e` with the group `ends` (`a`, `e`) and robots `R1`, `R2`,
/// `R3` at `a`, `b`, `c`: the bounds' missions.
pub(crate) fn five(task: &str) -> Mission {
    let ends: &[&str] = &["a", "e"];
    path(
        &["a", "b", "c", "d", "e"],
        &[("ends", ends)],
        &["a", "b", "c"],
        task,
    )
}

/// The path `a`–`f` with robots `R1` at `a` and `R2` at `f`, and the task
/// `task`: the visits', the verifier's and the pipeline's missions.
pub(crate) fn six(task: &str) -> Mission {
    path(&["a", "b", "c", "d", "e", "f"], &[], &["a", "f"], task)
}

/// Hands `f` the router of `m`'s task, with the task's model: the model
/// and the team the router borrows live here, for the call.
pub(crate) fn with_router<R>(
    m: &Mission,
    f: impl FnOnce(&crate::fleet::router::Router<'_, '_>, &crate::model::task::TaskModel) -> R,
) -> R {
    let model = crate::model::task::task_model(m, None).expect("a model");
    let spec = model.team(m);
    let router = crate::fleet::router::Router::new(
        m,
        &spec,
        &model.automaton,
        &model.atoms,
        &Default::default(),
    );
    f(&router, &model)
}
