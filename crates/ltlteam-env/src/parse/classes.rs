//! The `classes:` section: each class's regions, extra edges and cost factor.

use super::fields::{check_name, expect_map, expect_seq, expect_str, positive_fixed, Fields};
use super::graph::{edge_item, given_twice};
use crate::error::{suggest, MissionError};
use crate::model::{Class, Environment, RegionId, DEFAULT_CLASS, MAX_MOVE_COST};
use crate::yaml::Node;

/// The `classes:` mapping: each class's regions, extra edges and cost
/// factor. The class [`DEFAULT_CLASS`] comes first, defined or not.
pub(super) fn parse_classes(env: &Environment, node: &Node) -> Result<Vec<Class>, MissionError> {
    let mut out = vec![Class::unrestricted(env, DEFAULT_CLASS)];
    let mut default_defined = false;
    for (k, v) in expect_map(node, "classes")? {
        let name = expect_str(k, "a class name")?.to_owned();
        check_name(k.pos, &name, "the class")?;
        let clash = if env.region(&name).is_some() {
            Some("a region")
        } else if env.groups.iter().any(|g| g.name == name) {
            Some("a group")
        } else {
            None
        };
        if let Some(what) = clash {
            return Err(MissionError::at(
                k.pos,
                format!("the class '{name}' has the name of {what}; robots, classes, regions and groups need distinct names"),
            ));
        }
        if name == DEFAULT_CLASS {
            if default_defined {
                return Err(MissionError::at(
                    k.pos,
                    format!("the class '{name}' is defined twice"),
                ));
            }
            default_defined = true;
        } else if out.iter().any(|c| c.name == name) {
            return Err(MissionError::at(
                k.pos,
                format!("the class '{name}' is defined twice"),
            ));
        }
        let what = format!("the class '{name}'");
        let f = Fields::read(v, &["regions", "edges", "cost_factor"], &what)?;
        let mut class = Class::unrestricted(env, &name);
        for (key, value) in f.iter() {
            match key {
                "regions" => {
                    let mut allowed = vec![false; env.regions.len()];
                    for item in expect_seq(value, "a class's regions")? {
                        let r = expect_str(item, "a class's region")?;
                        if let Some(id) = env.region(r) {
                            allowed[id.index()] = true;
                        } else if let Some(g) = env.groups.iter().find(|g| g.name == r) {
                            for id in &g.regions {
                                allowed[id.index()] = true;
                            }
                        } else {
                            return Err(MissionError::at(
                                item.pos,
                                format!("unknown region or group '{r}' in the regions of {what}"),
                            )
                            .help(
                                suggest(
                                    r,
                                    env.regions
                                        .iter()
                                        .map(|x| x.name.as_str())
                                        .chain(env.groups.iter().map(|g| g.name.as_str())),
                                )
                                .or_else(|| env.explain_unknown(r)),
                            ));
                        }
                    }
                    class.regions = allowed;
                }
                "cost_factor" => {
                    class.cost_factor = positive_fixed(value, "a cost_factor")?;
                }
                _ => {}
            }
        }
        // Edges after regions, so that they can be checked against them.
        if let Some(value) = f.get("edges") {
            for item in expect_seq(value, "a class's edges")? {
                let allowed = &class.regions;
                let may = |part: &Node, id: RegionId| {
                    if allowed[id.index()] {
                        return Ok(());
                    }
                    let name = &env.regions[id.index()].name;
                    Err(MissionError::at(
                        part.pos,
                        format!("the edge of {what} reaches '{name}', where its robots may not be"),
                    )
                    .help(Some(format!("add '{name}' to the regions of {what}"))))
                };
                let (a, b, cost) = edge_item(env, item, &format!("an edge of {what}"), &may)?;
                if class
                    .edges
                    .iter()
                    .any(|&(x, y, _)| (x, y) == (a, b) || (x, y) == (b, a))
                {
                    return Err(given_twice(env, item, a, b, &format!(" in {what}")));
                }
                class.edges.push((a, b, cost));
            }
        }
        class.build_adjacency(env);
        let dearest = class
            .adjacency
            .iter()
            .flatten()
            .map(|&(_, c)| c)
            .max()
            .unwrap_or(0);
        if dearest > MAX_MOVE_COST {
            return Err(MissionError::at(
                k.pos,
                format!(
                    "a move of {what} (an edge's cost times the cost_factor) costs more than 10^12, the most supported"
                ),
            ));
        }
        if name == DEFAULT_CLASS {
            out[0] = class;
        } else {
            out.push(class);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use crate::{parse_mission, Mission, MissionError};

    fn mission(classes: &str) -> Result<Mission, MissionError> {
        parse_mission(&format!(
            "environment:\n  regions: [a, b, c, d]\n  edges: [[a, b], [b, c]]\n  groups: {{low: [a, b]}}\nclasses:\n{classes}robots:\n  - {{name: R1, start: a, class: drone}}\ntask: G F b\n"
        ))
    }

    #[test]
    fn regions_groups_edges_and_cost_factors() {
        let m = mission(
            "  drone:\n    regions: [low, c, d]\n    edges: [[c, d, 3]]\n    cost_factor: 0.5\n",
        )
        .unwrap();
        assert!(m.declares_classes);
        let drone = &m.classes[1];
        assert_eq!(drone.name, "drone");
        assert_eq!(drone.regions, vec![true, true, true, true]);
        let (c, d) = (
            m.environment.region("c").unwrap(),
            m.environment.region("d").unwrap(),
        );
        assert_eq!(drone.move_cost(&m.environment, c, d), Some(1500));
        assert_eq!(m.classes[0].name, crate::DEFAULT_CLASS);
    }

    #[test]
    fn class_mistakes_are_named() {
        let e = mission("  drone:\n    regions: [loww]\n").err().unwrap();
        assert_eq!(
            e.message,
            "unknown region or group 'loww' in the regions of the class 'drone'"
        );
        assert_eq!(e.help.as_deref(), Some("did you mean 'low'?"));
        let e = mission("  drone:\n    regions: [a, b]\n    edges: [[b, c]]\n")
            .err()
            .unwrap();
        assert_eq!(
            e.message,
            "the edge of the class 'drone' reaches 'c', where its robots may not be"
        );
        assert_eq!(
            e.help.as_deref(),
            Some("add 'c' to the regions of the class 'drone'")
        );
        let e = mission("  drone:\n    edges: [[c, d], [d, c]]\n")
            .err()
            .unwrap();
        assert_eq!(
            e.message,
            "the edge between 'd' and 'c' is given twice in the class 'drone'"
        );
        let e = mission("  b:\n    cost_factor: 2\n").err().unwrap();
        assert!(
            e.message.contains("has the name of a region"),
            "{}",
            e.message
        );
        let e = mission("  drone:\n    speed: 2\n").err().unwrap();
        assert_eq!(e.message, "unknown key 'speed' in the class 'drone'");
        let e = mission("  drone:\n    cost_factor: 2000000000000\n")
            .err()
            .unwrap();
        assert!(e.message.contains("too large"), "{}", e.message);
    }
}
