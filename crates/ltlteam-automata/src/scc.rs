//! Strongly connected components (Tarjan), without recursion.

/// The strongly connected components of a graph given as adjacency lists.
pub struct Sccs {
    /// The component of every node.
    pub component: Vec<u32>,
    /// The number of components. Components are numbered in reverse
    /// topological order: an edge goes from a component to one with a
    /// smaller or equal number.
    pub count: u32,
    /// Whether a component holds a cycle (two or more nodes, or a self-loop).
    pub cyclic: Vec<bool>,
}

/// Computes the components of all nodes reachable from `roots`; the others
/// get component `u32::MAX`.
pub fn tarjan(succ: &[Vec<u32>], roots: &[u32]) -> Sccs {
    let n = succ.len();
    let unvisited = u32::MAX;
    let mut index = vec![unvisited; n];
    let mut low = vec![0u32; n];
    let mut on_stack = vec![false; n];
    let mut component = vec![u32::MAX; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut cyclic = Vec::new();
    let mut next_index = 0u32;
    let mut count = 0u32;
    // Call stack of (node, next edge position).
    let mut calls: Vec<(u32, usize)> = Vec::new();
    for &root in roots {
        if index[root as usize] != unvisited {
            continue;
        }
        calls.push((root, 0));
        index[root as usize] = next_index;
        low[root as usize] = next_index;
        next_index += 1;
        stack.push(root);
        on_stack[root as usize] = true;
        while let Some(&mut (v, ref mut pos)) = calls.last_mut() {
            let vu = v as usize;
            if *pos < succ[vu].len() {
                let w = succ[vu][*pos];
                *pos += 1;
                let wu = w as usize;
                if index[wu] == unvisited {
                    index[wu] = next_index;
                    low[wu] = next_index;
                    next_index += 1;
                    stack.push(w);
                    on_stack[wu] = true;
                    calls.push((w, 0));
                } else if on_stack[wu] {
                    low[vu] = low[vu].min(index[wu]);
                }
                continue;
            }
            calls.pop();
            if let Some(&(parent, _)) = calls.last() {
                let pu = parent as usize;
                low[pu] = low[pu].min(low[vu]);
            }
            if low[vu] == index[vu] {
                let mut size = 0;
                let mut self_loop = false;
                loop {
                    let w = stack.pop().expect("component on stack");
                    on_stack[w as usize] = false;
                    component[w as usize] = count;
                    size += 1;
                    if w == v {
                        break;
                    }
                }
                if size == 1 {
                    self_loop = succ[vu].contains(&v);
                }
                cyclic.push(size > 1 || self_loop);
                count += 1;
            }
        }
    }
    Sccs {
        component,
        count,
        cyclic,
    }
}

/// The nodes from which some node in `targets` can be reached (targets
/// included), by a backward search.
pub fn can_reach(succ: &[Vec<u32>], targets: &[bool]) -> Vec<bool> {
    let n = succ.len();
    let mut pred: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (v, ws) in succ.iter().enumerate() {
        for &w in ws {
            pred[w as usize].push(v as u32);
        }
    }
    let mut seen = targets.to_vec();
    let mut stack: Vec<u32> = (0..n as u32).filter(|&v| targets[v as usize]).collect();
    while let Some(v) = stack.pop() {
        for &u in &pred[v as usize] {
            if !seen[u as usize] {
                seen[u as usize] = true;
                stack.push(u);
            }
        }
    }
    seen
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_of_a_small_graph() {
        // 0 -> 1 -> 2 -> 1, 2 -> 3, 3 -> 3
        let g = vec![vec![1], vec![2], vec![1, 3], vec![3]];
        let s = tarjan(&g, &[0]);
        assert_eq!(s.count, 3);
        assert_eq!(s.component[1], s.component[2]);
        assert!(s.cyclic[s.component[1] as usize]);
        assert!(s.cyclic[s.component[3] as usize]);
        assert!(!s.cyclic[s.component[0] as usize]);
        assert!(s.component[3] < s.component[1] && s.component[1] < s.component[0]);
    }
}
