//! Error messages that show the offending line of a file with a caret.

/// `error: FILE:LINE:COLUMN: MESSAGE`, the line, a caret, and a help line.
pub fn at(
    file: &str,
    text: &str,
    line: usize,
    column: usize,
    message: &str,
    help: Option<&str>,
) -> String {
    let mut out = format!("error: {file}:{line}:{column}: {message}");
    if let Some(src) = text.lines().nth(line.saturating_sub(1)) {
        let shown: String = src.chars().take(200).collect();
        let pad: String = shown
            .chars()
            .take(column.saturating_sub(1))
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        out.push_str(&format!("\n  |\n  | {shown}\n  | {pad}^"));
    }
    if let Some(h) = help {
        out.push_str(&format!("\n  = help: {h}"));
    }
    out
}

/// A fixed-point amount in thousandths as a short decimal.
pub fn thousandths(x: u128) -> String {
    decimal(x, 1000)
}

/// A fixed-point amount in millionths as a short decimal.
pub fn millionths(x: u128) -> String {
    decimal(x, 1_000_000)
}

fn decimal(x: u128, scale: u128) -> String {
    let whole = x / scale;
    let frac = x % scale;
    if frac == 0 {
        return whole.to_string();
    }
    let digits = scale.to_string().len() - 1;
    let f = format!("{frac:0digits$}");
    format!("{whole}.{}", f.trim_end_matches('0'))
}
