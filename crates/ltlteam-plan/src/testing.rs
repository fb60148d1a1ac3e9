//! Missions for the unit tests: grids of cells `cX_Y`, 4-connected.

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
