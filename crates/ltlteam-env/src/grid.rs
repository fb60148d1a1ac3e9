//! Grid maps: MovingAI `.map` files, turned into regions cell by cell or in
//! blocks of k×k cells, 4- or 8-connected.

use crate::model::{Environment, Region, RegionId, COST_SCALE};
use std::fmt;

/// An occupancy grid; row 0 is the top row (MovingAI's origin).
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Whether each cell (row-major, top row first) is free.
    pub free: Vec<bool>,
    /// Map units per cell (1 for MovingAI maps, metres for ROS maps).
    pub resolution: f64,
    /// The map position of the bottom-left corner of the bottom-left cell.
    pub origin: [f64; 2],
}

/// A problem in a map file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapError {
    /// 1-based line in the map file.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

/// The largest map accepted, in cells.
pub const MAX_CELLS: usize = 16 << 20;

/// Reads a MovingAI map: `type octile`, `height H`, `width W`, `map`, then H
/// rows of W characters; `.` and `G` are free, `@`, `O`, `T` and `W` are
/// blocked (and so is anything else but `S`, swamp, which is free).
pub fn parse_movingai(text: &str) -> Result<Grid, MapError> {
    let err = |line: usize, column: usize, message: String| MapError {
        line,
        column,
        message,
    };
    let mut lines = text.lines().enumerate();
    let (mut width, mut height) = (None, None);
    for (i, line) in lines.by_ref() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            [] => continue,
            ["type", _] => {}
            ["height", h] => {
                height = Some(
                    h.parse::<usize>()
                        .map_err(|_| err(i + 1, 8, format!("the height '{h}' is not a number")))?,
                )
            }
            ["width", w] => {
                width = Some(
                    w.parse::<usize>()
                        .map_err(|_| err(i + 1, 7, format!("the width '{w}' is not a number")))?,
                )
            }
            ["map"] => break,
            _ => {
                return Err(err(
                    i + 1,
                    1,
                    format!(
                        "expected 'type', 'height', 'width' or 'map', found '{}'",
                        line.trim()
                    ),
                ))
            }
        }
    }
    let (Some(width), Some(height)) = (width, height) else {
        return Err(err(
            1,
            1,
            "the map needs 'height' and 'width' lines before 'map'".into(),
        ));
    };
    if width == 0 || height == 0 || width.saturating_mul(height) > MAX_CELLS {
        return Err(err(
            1,
            1,
            format!("a {width}x{height} map is empty or larger than {MAX_CELLS} cells"),
        ));
    }
    let mut free = Vec::with_capacity(width * height);
    let mut rows = 0;
    for (i, line) in lines {
        if rows == height {
            if line.trim().is_empty() {
                continue;
            }
            return Err(err(
                i + 1,
                1,
                format!("the map has more than the {height} rows its header says"),
            ));
        }
        let cells: Vec<char> = line.trim_end_matches('\r').chars().collect();
        if cells.len() != width {
            return Err(err(
                i + 1,
                cells.len().min(width) + 1,
                format!(
                    "row {} has {} cells; the header says {width}",
                    rows + 1,
                    cells.len()
                ),
            ));
        }
        for c in cells {
            free.push(matches!(c, '.' | 'G' | 'S'));
        }
        rows += 1;
    }
    if rows < height {
        return Err(err(
            text.lines().count() + 1,
            1,
            format!("the map has {rows} rows; the header says {height}"),
        ));
    }
    Ok(Grid {
        width,
        height,
        free,
        resolution: 1.0,
        origin: [0.0, 0.0],
    })
}

/// How a grid becomes regions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GridOptions {
    /// Cells per region side.
    pub block: usize,
    /// 4 or 8.
    pub connectivity: u8,
}

/// The environment of a grid: one region per block whose cells are all
/// free, named `c{column}_{row}` in block coordinates (row 0 at the top), with
/// its square as polygon and its centre as point (y up, so pictures are
/// upright). Orthogonal moves cost 1, diagonal ones 1.414 and never cut a
/// blocked corner.
pub fn environment(grid: &Grid, options: GridOptions) -> Environment {
    let k = options.block.max(1);
    let bw = grid.width.div_ceil(k);
    let bh = grid.height.div_ceil(k);
    let block_free = |bx: usize, by: usize| -> bool {
        (by * k..((by + 1) * k).min(grid.height)).all(|y| {
            (bx * k..((bx + 1) * k).min(grid.width)).all(|x| grid.free[y * grid.width + x])
        })
    };
    let mut id = vec![u32::MAX; bw * bh];
    let mut regions = Vec::new();
    for by in 0..bh {
        for bx in 0..bw {
            if block_free(bx, by) {
                id[by * bw + bx] = regions.len() as u32;
                let (x0, x1) = ((bx * k) as f64, (((bx + 1) * k).min(grid.width)) as f64);
                let top = grid.height as f64;
                let (y0, y1) = (
                    top - (((by + 1) * k).min(grid.height)) as f64,
                    top - (by * k) as f64,
                );
                let m = |x: f64, y: f64| {
                    [
                        grid.origin[0] + x * grid.resolution,
                        grid.origin[1] + y * grid.resolution,
                    ]
                };
                regions.push(Region {
                    name: format!("c{bx}_{by}"),
                    stay: true,
                    polygon: Some(vec![m(x0, y0), m(x1, y0), m(x1, y1), m(x0, y1)]),
                    at: Some(m((x0 + x1) / 2.0, (y0 + y1) / 2.0)),
                });
            }
        }
    }
    let at = |x: isize, y: isize| -> Option<u32> {
        (x >= 0 && y >= 0 && (x as usize) < bw && (y as usize) < bh)
            .then(|| id[y as usize * bw + x as usize])
            .filter(|&i| i != u32::MAX)
    };
    let mut edges = Vec::new();
    let diagonal = (COST_SCALE as f64 * std::f64::consts::SQRT_2).round() as u64;
    for by in 0..bh as isize {
        for bx in 0..bw as isize {
            let Some(a) = at(bx, by) else { continue };
            for (dx, dy, cost) in [
                (1, 0, COST_SCALE),
                (0, 1, COST_SCALE),
                (1, 1, diagonal),
                (-1, 1, diagonal),
            ] {
                if dx != 0
                    && dy != 0
                    && (options.connectivity != 8
                        || at(bx + dx, by).is_none()
                        || at(bx, by + dy).is_none())
                {
                    continue;
                }
                if let Some(b) = at(bx + dx, by + dy) {
                    edges.push((RegionId(a), RegionId(b), cost));
                }
            }
        }
    }
    Environment::new(regions, edges, Some((bw, bh)))
}

/// Reads a PGM image (binary `P5` or text `P2`): width, height, maximum
/// value and the pixels, top row first.
pub fn parse_pgm(bytes: &[u8]) -> Result<(usize, usize, u32, Vec<u32>), String> {
    let mut pos = 0;
    let mut token = |bytes: &[u8]| -> Result<String, String> {
        loop {
            while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            if pos < bytes.len() && bytes[pos] == b'#' {
                while pos < bytes.len() && bytes[pos] != b'\n' {
                    pos += 1;
                }
                continue;
            }
            break;
        }
        let start = pos;
        while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if start == pos {
            return Err("the image ends inside its header".into());
        }
        Ok(String::from_utf8_lossy(&bytes[start..pos]).into_owned())
    };
    let magic = token(bytes)?;
    let number = |t: String, what: &str| {
        t.parse::<usize>()
            .map_err(|_| format!("the image's {what} '{t}' is not a number"))
    };
    let width = number(token(bytes)?, "width")?;
    let height = number(token(bytes)?, "height")?;
    let maxval = number(token(bytes)?, "maximum value")?;
    if width == 0 || height == 0 || width.saturating_mul(height) > MAX_CELLS {
        return Err(format!(
            "a {width}x{height} image is empty or larger than {MAX_CELLS} pixels"
        ));
    }
    if maxval == 0 || maxval > 65535 {
        return Err(format!(
            "the image's maximum value {maxval} is not between 1 and 65535"
        ));
    }
    let n = width * height;
    let pixels: Vec<u32> = match magic.as_str() {
        "P5" => {
            // One whitespace byte ends the header.
            let data = &bytes[(pos + 1).min(bytes.len())..];
            let per = if maxval < 256 { 1 } else { 2 };
            if data.len() < n * per {
                return Err(format!(
                    "the image holds {} bytes of pixels; {width}x{height} needs {}",
                    data.len(),
                    n * per
                ));
            }
            (0..n)
                .map(|i| {
                    if per == 1 {
                        data[i] as u32
                    } else {
                        (data[2 * i] as u32) << 8 | data[2 * i + 1] as u32
                    }
                })
                .collect()
        }
        "P2" => (0..n)
            .map(|_| {
                token(bytes).and_then(|t| {
                    t.parse::<u32>()
                        .map_err(|_| format!("the pixel '{t}' is not a number"))
                })
            })
            .collect::<Result<_, _>>()?,
        other => {
            return Err(format!(
                "'{}' is not a PGM image (P5 or P2)",
                other.chars().take(8).collect::<String>()
            ))
        }
    };
    Ok((width, height, maxval as u32, pixels))
}

/// The thresholds of a ROS map_server map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RosThresholds {
    /// Occupancy above this is an obstacle.
    pub occupied: f64,
    /// Occupancy below this is free; between the two is unknown, which is
    /// treated as blocked.
    pub free: f64,
    /// Whether white means occupied.
    pub negate: bool,
}

/// A grid from a ROS map image, as map_server reads it: occupancy is
/// `(max - value) / max` (or `value / max` when negated).
pub fn ros_grid(
    image: &[u8],
    resolution: f64,
    origin: [f64; 2],
    t: RosThresholds,
) -> Result<Grid, String> {
    let (width, height, maxval, pixels) = parse_pgm(image)?;
    let free = pixels
        .iter()
        .map(|&v| {
            let v = v.min(maxval) as f64 / maxval as f64;
            let occupancy = if t.negate { v } else { 1.0 - v };
            occupancy < t.free
        })
        .collect();
    Ok(Grid {
        width,
        height,
        free,
        resolution,
        origin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_blocks_and_corners() {
        let map = "type octile\nheight 3\nwidth 4\nmap\n..@.\n....\n.T..\n";
        let g = parse_movingai(map).unwrap();
        assert_eq!(
            (g.width, g.height, g.free.iter().filter(|&&f| f).count()),
            (4, 3, 10)
        );
        let e4 = environment(
            &g,
            GridOptions {
                block: 1,
                connectivity: 4,
            },
        );
        assert_eq!(e4.regions.len(), 10);
        assert_eq!(e4.edges.len(), 11);
        let e8 = environment(
            &g,
            GridOptions {
                block: 1,
                connectivity: 8,
            },
        );
        // Diagonals only where both orthogonal neighbours are free.
        assert_eq!(e8.edges.len() - e4.edges.len(), 4);
        let blocks = environment(
            &g,
            GridOptions {
                block: 2,
                connectivity: 4,
            },
        );
        // A partial block at the edge counts when its cells are free.
        assert_eq!(
            blocks
                .regions
                .iter()
                .map(|r| r.name.as_str())
                .collect::<Vec<_>>(),
            ["c0_0", "c1_1"]
        );
    }

    #[test]
    fn ros_images_and_thresholds() {
        // 3x2, white free, black occupied, grey unknown.
        let mut pgm = b"P5\n# made by hand\n3 2\n255\n".to_vec();
        pgm.extend_from_slice(&[254, 0, 205, 254, 254, 254]);
        let t = RosThresholds {
            occupied: 0.65,
            free: 0.196,
            negate: false,
        };
        let g = ros_grid(&pgm, 0.5, [-1.0, 2.0], t).unwrap();
        assert_eq!(g.free, [true, false, false, true, true, true]);
        let e = environment(
            &g,
            GridOptions {
                block: 1,
                connectivity: 4,
            },
        );
        // Cell c0_1 (bottom left) has its centre at origin + 0.5 cell.
        let r = e.regions.iter().find(|r| r.name == "c0_1").unwrap();
        assert_eq!(r.at, Some([-0.75, 2.25]));
        let text = ros_grid(b"P2 2 1 15 15 0", 1.0, [0.0, 0.0], t).unwrap();
        assert_eq!(text.free, [true, false]);
        assert!(parse_pgm(b"P5 2 2 255\n\x00")
            .unwrap_err()
            .contains("needs 4"));
        assert!(parse_pgm(b"P6 1 1 255\n\x00\x00\x00")
            .unwrap_err()
            .contains("not a PGM"));
    }

    #[test]
    fn bad_maps_say_where() {
        let e = parse_movingai("type octile\nheight 2\nwidth 3\nmap\n...\n..\n").unwrap_err();
        assert_eq!((e.line, e.column), (6, 3));
        assert!(parse_movingai("height x\n")
            .unwrap_err()
            .message
            .contains("not a number"));
        assert!(parse_movingai("type octile\nheight 2\nwidth 2\nmap\n..\n")
            .unwrap_err()
            .message
            .contains("1 rows"));
    }
}
