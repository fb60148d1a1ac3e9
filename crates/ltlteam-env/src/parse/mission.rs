//! The mission file's top level: its sections, the robots, the task and the
//! objective. The environment and the classes have modules of their own.

use super::classes::parse_classes;
use super::environment::parse_environment;
use super::fields::{
    check_name, expect_map, expect_seq, expect_str, positive_fixed, region_ref, Fields,
};
use crate::error::{suggest, MissionError};
use crate::model::{
    Class, ClassId, Environment, LassoMode, Mission, Objective, Robot, DEFAULT_CLASS,
};
use crate::yaml::{self, Node, Pos, Value};

/// Reads a mission from the text of a YAML or JSON file that refers to no
/// other file.
pub fn parse_mission(text: &str) -> Result<Mission, MissionError> {
    parse_mission_with(text, &|name: &str| {
        Err(format!("cannot read '{name}': no files can be read here"))
    })
}

/// Reads a mission; `load` returns the text of a file the mission refers
/// to (such as a grid map), by the name written in the mission.
pub fn parse_mission_with(
    text: &str,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Mission, MissionError> {
    if text.trim().is_empty() {
        return Err(MissionError::at(
            Pos { line: 1, column: 1 },
            "the mission file is empty",
        ));
    }
    let root = yaml::parse(text)
        .map_err(|e| MissionError::at(e.pos, format!("not valid YAML or JSON: {}", e.message)))?;
    let top = Fields::of(
        &root,
        expect_map(&root, "a mission")?,
        &[
            "format",
            "environment",
            "robots",
            "task",
            "syntax",
            "objective",
            "classes",
        ],
        "the mission",
    )?;
    let get = |key: &str| top.get(key);
    if let Some(v) = get("format") {
        if v.as_str() != Some("1") {
            return Err(MissionError::at(
                v.pos,
                "this version of ltlteam reads mission format 1",
            ));
        }
    }
    let missing = |key: &str| MissionError::at(root.pos, format!("the mission has no '{key}'"));
    let env_node = get("environment").ok_or_else(|| missing("environment"))?;
    let environment = parse_environment(env_node, load)?;
    let classes_node = get("classes");
    let classes = match classes_node {
        Some(node) => parse_classes(&environment, node)?,
        None => vec![Class::unrestricted(&environment, DEFAULT_CLASS)],
    };
    let mut declares_classes = classes_node.is_some();
    let robots_node = get("robots").ok_or_else(|| missing("robots"))?;
    let robots = parse_robots(
        &environment,
        &classes,
        classes_node.is_some(),
        robots_node,
        &mut declares_classes,
    )?;
    let task_node = get("task").ok_or_else(|| missing("task"))?;
    let (task, task_quoted) = parse_task(task_node)?;
    let syntax = match get("syntax") {
        None => ltlteam_ltl::Dialect::Spot,
        Some(v) => v
            .as_str()
            .and_then(ltlteam_ltl::Dialect::from_name)
            .ok_or_else(|| {
                MissionError::at(v.pos, "syntax must be 'spot' or 'ltl2ba'").help(Some(
                    "'ltl2ba' reads && || -> <-> on one left-associative level, as LTL2BA does"
                        .into(),
                ))
            })?,
    };
    let objective = match get("objective") {
        Some(node) => parse_objective(node)?,
        None => Objective::default(),
    };
    Ok(Mission {
        environment,
        robots,
        task,
        task_pos: task_node.pos,
        task_quoted,
        syntax,
        objective,
        classes,
        declares_classes,
    })
}

/// The `robots:` list: names, starts and classes, each checked against the
/// workspace, the classes and the robots before it.
fn parse_robots(
    environment: &Environment,
    classes: &[Class],
    classes_defined: bool,
    robots_node: &Node,
    declares_classes: &mut bool,
) -> Result<Vec<Robot>, MissionError> {
    let mut robots: Vec<Robot> = Vec::new();
    for item in expect_seq(robots_node, "robots")? {
        let f = Fields::read(item, &["name", "start", "class"], "a robot")?;
        let name_node = f.require("name", "a robot needs a name")?;
        let start_node = f.require("start", "a robot needs a start region")?;
        let name = expect_str(name_node, "a robot's name")?.to_owned();
        check_name(name_node.pos, &name, "the robot")?;
        if robots.iter().any(|r| r.name == name) {
            return Err(MissionError::at(
                name_node.pos,
                format!("two robots are named '{name}'"),
            ));
        }
        let start = region_ref(environment, start_node, "a robot's start")?;
        let class = match f.get("class") {
            None => ClassId(0),
            Some(node) => {
                *declares_classes = true;
                let cname = expect_str(node, "a robot's class")?;
                let at = classes
                    .iter()
                    .position(|c| c.name == cname)
                    .ok_or_else(|| {
                        MissionError::at(
                            node.pos,
                            format!("unknown class '{cname}' for the robot '{name}'"),
                        )
                        .help(
                            suggest(cname, classes.iter().map(|c| c.name.as_str())).or_else(|| {
                                Some(if !classes_defined {
                                    "define it under 'classes:'".into()
                                } else {
                                    format!(
                                        "the classes are: {}",
                                        classes
                                            .iter()
                                            .map(|c| c.name.as_str())
                                            .collect::<Vec<_>>()
                                            .join(", ")
                                    )
                                })
                            }),
                        )
                    })?;
                ClassId(at as u32)
            }
        };
        let c = &classes[class.index()];
        if !c.regions[start.index()] {
            return Err(MissionError::at(
                start_node.pos,
                format!(
                    "the robot '{name}' starts in '{}', where robots of the class '{}' may not be",
                    environment.regions[start.index()].name,
                    c.name
                ),
            ));
        }
        if environment.region(&name).is_some()
            || environment.groups.iter().any(|g| g.name == name)
            || classes.iter().any(|c| c.name == name)
        {
            let what = if environment.region(&name).is_some() {
                "a region"
            } else if classes.iter().any(|c| c.name == name) {
                "a class"
            } else {
                "a group"
            };
            return Err(MissionError::at(
                name_node.pos,
                format!("the robot '{name}' has the name of {what}; robots, classes, regions and groups need distinct names"),
            ));
        }
        if let Some(other) = robots.iter().find(|r| r.start == start) {
            return Err(MissionError::at(
                start_node.pos,
                format!(
                    "robots '{}' and '{name}' both start in '{}'; no two robots may share a region",
                    other.name,
                    environment.regions[start.index()].name
                ),
            ));
        }
        robots.push(Robot { name, start, class });
    }
    if robots.is_empty() {
        return Err(MissionError::at(
            robots_node.pos,
            "the mission needs at least one robot",
        ));
    }
    if robots.len() > environment.regions.len() {
        return Err(MissionError::at(
            robots_node.pos,
            format!(
                "{} robots cannot fit in {} regions",
                robots.len(),
                environment.regions.len()
            ),
        ));
    }
    Ok(robots)
}

/// The task's text, and whether it was quoted.
fn parse_task(task_node: &Node) -> Result<(String, bool), MissionError> {
    let task = expect_str(task_node, "the task")?.to_owned();
    let task_quoted = matches!(task_node.value, Value::Scalar { quoted: true, .. });
    // An unquoted null (`task: null`, `task: ~`, JSON's null) or nothing
    // is no formula; quote it to mean an atom so named.
    if !task_quoted && matches!(task.trim(), "" | "null" | "Null" | "NULL" | "~") {
        return Err(MissionError::at(
            task_node.pos,
            "the task is empty (null); give a formula, such as \"G F a\"",
        ));
    }
    Ok((task, task_quoted))
}

/// The `objective:` mapping.
fn parse_objective(node: &Node) -> Result<Objective, MissionError> {
    let mut objective = Objective::default();
    for (k, v) in Fields::read(node, &["suffix_weight", "lasso"], "the objective")?.iter() {
        match k {
            "suffix_weight" => objective.suffix_weight = positive_fixed(v, "suffix_weight")?,
            _ => {
                objective.lasso = match v.as_str() {
                    Some("free") => LassoMode::Free,
                    Some("accepting") => LassoMode::Accepting,
                    _ => {
                        return Err(MissionError::at(
                            v.pos,
                            "lasso must be 'free' or 'accepting'",
                        ))
                    }
                }
            }
        }
    }
    Ok(objective)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRAPH: &str = "environment:\n  regions: [a, b, c]\n  edges: [[a, b], [b, c, 2.5]]\n";

    fn mission(rest: &str) -> Result<Mission, MissionError> {
        parse_mission(&format!("{GRAPH}{rest}"))
    }

    fn error(rest: &str) -> (String, Option<String>, usize) {
        let e = mission(rest).expect_err("an error");
        (e.message, e.help, e.pos.map_or(0, |p| p.line))
    }

    #[test]
    fn a_whole_mission_reads() {
        let m = mission(
            "robots:\n  - {name: R1, start: a}\n  - {name: R2, start: c}\ntask: \"G F b\"\nobjective: {suffix_weight: 2, lasso: accepting}\n",
        )
        .unwrap();
        assert_eq!(m.robots.len(), 2);
        assert_eq!(m.robots[1].start, m.environment.region("c").unwrap());
        assert_eq!(m.task, "G F b");
        assert!(m.task_quoted);
        assert_eq!(m.task_pos.line, 7);
        assert_eq!(m.objective.suffix_weight, 2000);
        assert_eq!(m.objective.lasso, LassoMode::Accepting);
        assert!(!m.declares_classes);
        assert_eq!(m.classes.len(), 1);
    }

    #[test]
    fn robots_are_checked() {
        let (m, h, line) = error("robots:\n  - {name: R1, start: d}\ntask: G F a\n");
        assert_eq!(
            (m.as_str(), line),
            ("unknown region 'd' in a robot's start", 5)
        );
        assert!(h.is_some());
        let (m, _, _) =
            error("robots:\n  - {name: R1, start: a}\n  - {name: R2, start: a}\ntask: G F a\n");
        assert_eq!(
            m,
            "robots 'R1' and 'R2' both start in 'a'; no two robots may share a region"
        );
        let (m, _, _) =
            error("robots:\n  - {name: R1, start: a}\n  - {name: R1, start: b}\ntask: G F a\n");
        assert_eq!(m, "two robots are named 'R1'");
        let (m, _, _) = error("robots:\n  - {name: b, start: a}\ntask: G F a\n");
        assert!(m.contains("has the name of a region"), "{m}");
        let (m, h, _) = error("robots:\n  - {name: R1, start: a, class: fast}\ntask: G F a\n");
        assert_eq!(m, "unknown class 'fast' for the robot 'R1'");
        assert_eq!(h.as_deref(), Some("define it under 'classes:'"));
        let (m, _, _) = error("robots: []\ntask: G F a\n");
        assert_eq!(m, "the mission needs at least one robot");
        let (m, _, _) = error(
            "robots:\n  - {name: R1, start: a}\n  - {name: R2, start: b}\n  - {name: R3, start: c}\n  - {name: R4, start: c}\ntask: G F a\n",
        );
        assert!(
            m.contains("both start in") || m.contains("cannot fit"),
            "{m}"
        );
    }

    #[test]
    fn the_task_and_the_objective_are_checked() {
        let (m, _, line) = error("robots:\n  - {name: R1, start: a}\ntask: null\n");
        assert_eq!(line, 6);
        assert!(m.starts_with("the task is empty"), "{m}");
        // A quoted null is an atom's name, not an empty task.
        assert_eq!(
            mission("robots:\n  - {name: R1, start: a}\ntask: \"null\"\n")
                .unwrap()
                .task,
            "null"
        );
        let (m, _, _) =
            error("robots:\n  - {name: R1, start: a}\ntask: G F a\nobjective: {lasso: fixed}\n");
        assert_eq!(m, "lasso must be 'free' or 'accepting'");
        let (m, h, _) = error("robots:\n  - {name: R1, start: a}\ntask: G F a\nsyntax: spin\n");
        assert_eq!(m, "syntax must be 'spot' or 'ltl2ba'");
        assert!(h.is_some());
        let (m, _, line) = error("robots:\n  - {name: R1, start: a}\n");
        assert_eq!((m.as_str(), line), ("the mission has no 'task'", 1));
        let (m, _, _) = error("format: 2\nrobots:\n  - {name: R1, start: a}\ntask: G F a\n");
        assert_eq!(m, "this version of ltlteam reads mission format 1");
    }

    #[test]
    fn empty_and_broken_files() {
        assert_eq!(
            parse_mission("  \n").err().unwrap().message,
            "the mission file is empty"
        );
        let e = parse_mission("environment: [").err().unwrap();
        assert!(
            e.message.starts_with("not valid YAML or JSON"),
            "{}",
            e.message
        );
        let e = parse_mission("- 1\n- 2\n").err().unwrap();
        assert_eq!(e.message, "a mission must be a mapping, found a list");
    }
}
