//! `bench --agent A --agent B …`: the agents' tables side by side, one row per maze (and the
//! totals), with the difference of each later agent to the first.

use super::row::{Row, Summary};

/// The compared figures of one row: success %, median arrival cycle, median return cycles,
/// return ratio, collisions, median score.
fn figures(r: &Row) -> [Option<f64>; 6] {
    [
        Some(r.success_rate),
        r.median_arrival_cycle,
        r.median_return_cycles,
        r.return_ratio,
        Some(f64::from(r.collisions)),
        r.median_score,
    ]
}

const FIGURES: [&str; 6] = ["success%", "arrival", "return", "ratio", "coll", "score"];

fn cell(v: Option<f64>, k: usize) -> String {
    match v {
        None => "-".into(),
        Some(x) if k == 3 => format!("{x:.2}"),
        Some(x) => format!("{x:.1}").trim_end_matches(".0").to_string(),
    }
}

fn delta(a: Option<f64>, b: Option<f64>, k: usize) -> String {
    match (a, b) {
        (Some(a), Some(b)) if k == 3 => format!("{:+.2}", b - a),
        (Some(a), Some(b)) => format!("{:+.1}", b - a).replace(".0", ""),
        _ => "-".into(),
    }
}

/// The side-by-side table as aligned text: `maze`, then per agent its six figures, then per
/// later agent the difference to the first (`Δ NAME`). Mazes are matched by name.
pub fn text(agents: &[(String, Summary)]) -> String {
    let Some((_, first)) = agents.first() else {
        return String::new();
    };
    let mut header = vec!["maze".to_string()];
    for (name, _) in agents {
        header.extend(FIGURES.iter().map(|f| format!("{name} {f}")));
    }
    for (name, _) in agents.iter().skip(1) {
        header.extend(FIGURES.iter().map(|f| format!("Δ {name} {f}")));
    }
    let mut rows = vec![header];
    let names: Vec<&str> = first
        .mazes
        .iter()
        .map(|r| r.name.as_str())
        .chain(["total"])
        .collect();
    for maze in names {
        let find = |s: &Summary| -> Option<Row> {
            if maze == "total" {
                Some(s.total.clone())
            } else {
                s.mazes.iter().find(|r| r.name == maze).cloned()
            }
        };
        let per: Vec<Option<[Option<f64>; 6]>> = agents
            .iter()
            .map(|(_, s)| find(s).map(|r| figures(&r)))
            .collect();
        let mut line = vec![maze.to_string()];
        for f in &per {
            for k in 0..6 {
                line.push(f.map_or("-".into(), |f| cell(f[k], k)));
            }
        }
        for f in per.iter().skip(1) {
            for k in 0..6 {
                line.push(match (per[0], f) {
                    (Some(a), Some(b)) => delta(a[k], b[k], k),
                    _ => "-".into(),
                });
            }
        }
        rows.push(line);
    }
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for r in &rows {
        let cells: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(c, v)| {
                let pad = widths[c] - v.chars().count();
                if c == 0 {
                    format!("{v}{}", " ".repeat(pad))
                } else {
                    format!("{}{v}", " ".repeat(pad))
                }
            })
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(name: &str, success: f64, arrival: Option<f64>, collisions: u32) -> Row {
        Row {
            name: name.into(),
            success_rate: success,
            median_arrival_cycle: arrival,
            collisions,
            ..Row::default()
        }
    }

    fn summary(rows: Vec<Row>, total: Row) -> Summary {
        Summary {
            mazes: rows,
            total,
            ..Summary::default()
        }
    }

    #[test]
    fn rows_are_matched_by_maze_and_differences_are_to_the_first_agent() {
        let a = summary(
            vec![row("m1", 100.0, Some(500.0), 0), row("m2", 50.0, None, 3)],
            row("total", 75.0, Some(500.0), 3),
        );
        let b = summary(
            vec![
                row("m2", 100.0, Some(800.0), 1),
                row("m1", 100.0, Some(420.0), 2),
            ],
            row("total", 100.0, Some(610.0), 3),
        );
        let t = text(&[("paper".into(), a), ("swift".into(), b)]);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 4, "{t}");
        assert!(lines[0].contains("paper arrival") && lines[0].contains("Δ swift arrival"));
        let m1: Vec<&str> = lines[1].split_whitespace().collect();
        assert_eq!(m1[0], "m1");
        assert_eq!(&m1[1..3], ["100", "500"], "{t}");
        assert_eq!(&m1[7..9], ["100", "420"], "{t}");
        assert_eq!(&m1[13..15], ["+0", "-80"], "{t}");
        assert_eq!(m1[17], "+2", "collisions difference: {t}");
        let m2: Vec<&str> = lines[2].split_whitespace().collect();
        assert_eq!(m2[2], "-", "no arrival for paper on m2");
        assert_eq!(m2[14], "-", "no difference without both: {t}");
        assert!(lines[3].starts_with("total"));
    }
}
