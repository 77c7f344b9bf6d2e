//! Maze validation for the editor and before every run: all problems at once, each located.
//!
//! A maze (a [`Lab`] and its start [`Grid`]) is valid when the lab has a positive size, there
//! is at least one start and one target, every start and target centre lies inside the lab and
//! clear of walls for the robot (a disc of radius [`ROBOT_RADIUS`] = 0.5: clearance ≥ 0.5 from
//! every wall edge and the border, as CiberRato's collision test), every target is larger than
//! the robot (else the ground sensor can never see it), and every target is reachable from every
//! start by the disc. The report carries the shortest path of each (start, target) pair and its
//! length; see [`disc_path`] for the search and its accuracy.
//!
//! Errors block a run ([`require_valid`]); warnings (overlapping starts, a start already inside
//! a target) do not.

pub mod clearance;
pub mod disc_path;
mod issue;
mod refine;
#[cfg(test)]
mod tests;

use rato_types::{Grid, Lab, Point, ROBOT_RADIUS};

use clearance::{nearest, Obstacle};
pub use disc_path::{shortest_disc_path, DiscPath};
use issue::at;
pub use issue::{InvalidMaze, Issue, IssueCode, Report, Severity, StartPath, Subject};

/// Validation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Sample step of the path search in lab units (default 0.1; labs above
    /// [`disc_path::MAX_CELLS`] samples get a coarser one).
    pub resolution: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { resolution: 0.1 }
    }
}

/// Validates a maze with the default options.
pub fn validate(lab: &Lab, grid: &Grid) -> Report {
    validate_with(lab, grid, Options::default())
}

/// The report when the maze may be run, else every error ([`InvalidMaze`]).
pub fn require_valid(lab: &Lab, grid: &Grid) -> Result<Report, InvalidMaze> {
    let report = validate(lab, grid);
    if report.is_valid() {
        Ok(report)
    } else {
        Err(InvalidMaze(report))
    }
}

fn issue(
    severity: Severity,
    code: IssueCode,
    subject: Subject,
    at: Point,
    message: String,
) -> Issue {
    Issue {
        severity,
        code,
        subject,
        related: None,
        at,
        message,
    }
}

fn finite(p: Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// Validates a maze: see the module docs for what is checked.
pub fn validate_with(lab: &Lab, grid: &Grid, options: Options) -> Report {
    let mut report = Report {
        resolution: options.resolution,
        ..Report::default()
    };
    let size_ok =
        lab.width.is_finite() && lab.height.is_finite() && lab.width > 0.0 && lab.height > 0.0;
    if !size_ok {
        report.issues.push(issue(
            Severity::Error,
            IssueCode::BadLabSize,
            Subject::Lab,
            Point::default(),
            format!(
                "The lab size {} × {} must be positive and finite.",
                lab.width, lab.height
            ),
        ));
        return report;
    }
    check_walls(lab, &mut report.issues);
    let starts = check_starts(lab, grid, &mut report.issues);
    let targets = check_targets(lab, &mut report.issues);
    check_overlaps(lab, grid, &mut report.issues);
    if starts.is_empty() || targets.is_empty() {
        return report;
    }
    let free = disc_path::FreeGrid::new(lab, ROBOT_RADIUS, options.resolution);
    report.resolution = free.step();
    for &t in &targets {
        let goal = lab.targets[t].center;
        let field = free.field(goal);
        for &s in &starts {
            let from = grid.positions[s].position;
            let result = match &field {
                Some(f) => free.path(f, from),
                None => Err(disc_path::Blocked {
                    closest: from,
                    distance_left: from.distance(goal),
                }),
            };
            match result {
                Ok(path) => report.paths.push(StartPath {
                    start: s,
                    target: t,
                    path,
                }),
                Err(b) => report.issues.push(unreachable(lab, s, from, t, goal, b)),
            }
        }
    }
    report
}

fn unreachable(
    lab: &Lab,
    s: usize,
    from: Point,
    t: usize,
    goal: Point,
    b: disc_path::Blocked,
) -> Issue {
    let near = match nearest(lab, b.closest).obstacle {
        Obstacle::Border => "the lab border".to_string(),
        Obstacle::Wall(w) => format!("wall {}", w + 1),
    };
    let mut i = issue(
        Severity::Error,
        IssueCode::Unreachable,
        Subject::Start(s),
        b.closest,
        format!(
            "Target {} at {} cannot be reached from start {} at {} by the robot (a disc of radius {ROBOT_RADIUS}): \
             it gets no closer than {:.2} units, at {}, next to {near}.",
            t + 1,
            at(goal),
            s + 1,
            at(from),
            b.distance_left,
            at(b.closest)
        ),
    );
    i.related = Some(Subject::Target(t));
    i
}

fn check_walls(lab: &Lab, issues: &mut Vec<Issue>) {
    for (w, wall) in lab.walls.iter().enumerate() {
        if let Some(bad) = wall.corners.iter().find(|c| !finite(**c)) {
            issues.push(issue(
                Severity::Error,
                IssueCode::NotFinite,
                Subject::Wall(w),
                Point::default(),
                format!(
                    "Wall {} has a corner that is not a finite number: ({}, {}).",
                    w + 1,
                    bad.x,
                    bad.y
                ),
            ));
        }
    }
}

/// Checks that a centre lies in the lab and clear of walls; returns the problem if any.
fn placement(lab: &Lab, p: Point, subject: Subject) -> Option<Issue> {
    let name = subject.name();
    let cap = |s: String| s[..1].to_uppercase() + &s[1..];
    let n = nearest(lab, p);
    let (code, related, message) = match n.obstacle {
        Obstacle::Border if n.inside => (
            IssueCode::OutsideLab,
            Subject::Border,
            format!(
                "{} at {} lies outside the lab (0..{}, 0..{}).",
                cap(name),
                at(p),
                lab.width,
                lab.height
            ),
        ),
        Obstacle::Wall(w) if n.inside => (
            IssueCode::InsideWall,
            Subject::Wall(w),
            format!("{} at {} lies inside wall {}.", cap(name), at(p), w + 1),
        ),
        obstacle if n.distance < ROBOT_RADIUS => {
            let (what, rel) = match obstacle {
                Obstacle::Border => ("the lab border".to_string(), Subject::Border),
                Obstacle::Wall(w) => (format!("wall {}", w + 1), Subject::Wall(w)),
            };
            (
                IssueCode::TooCloseToWall,
                rel,
                format!(
                    "{} at {} is {:.2} units from {what}; the robot needs {ROBOT_RADIUS}.",
                    cap(name),
                    at(p),
                    n.distance
                ),
            )
        }
        _ => return None,
    };
    let mut i = issue(Severity::Error, code, subject, p, message);
    i.related = Some(related);
    Some(i)
}

/// Checks every start; returns the indices of the well-placed ones.
fn check_starts(lab: &Lab, grid: &Grid, issues: &mut Vec<Issue>) -> Vec<usize> {
    if grid.positions.is_empty() {
        issues.push(issue(
            Severity::Error,
            IssueCode::NoStart,
            Subject::Lab,
            Point::default(),
            "The maze has no start position: place at least one.".to_string(),
        ));
    }
    let mut good = Vec::new();
    for (s, start) in grid.positions.iter().enumerate() {
        let p = start.position;
        if !finite(p) || !start.heading_deg.is_finite() {
            issues.push(issue(
                Severity::Error,
                IssueCode::NotFinite,
                Subject::Start(s),
                Point::default(),
                format!(
                    "Start {} has a position or heading that is not a finite number.",
                    s + 1
                ),
            ));
            continue;
        }
        match placement(lab, p, Subject::Start(s)) {
            Some(i) => issues.push(i),
            None => good.push(s),
        }
    }
    good
}

/// Checks every target; returns the indices of the well-placed ones.
fn check_targets(lab: &Lab, issues: &mut Vec<Issue>) -> Vec<usize> {
    if lab.targets.is_empty() {
        issues.push(issue(
            Severity::Error,
            IssueCode::NoTarget,
            Subject::Lab,
            Point::default(),
            "The maze has no target: place one.".to_string(),
        ));
    }
    let mut good = Vec::new();
    for (t, target) in lab.targets.iter().enumerate() {
        let p = target.center;
        if !finite(p) || !target.radius.is_finite() {
            issues.push(issue(
                Severity::Error,
                IssueCode::NotFinite,
                Subject::Target(t),
                Point::default(),
                format!(
                    "Target {} has a centre or radius that is not a finite number.",
                    t + 1
                ),
            ));
            continue;
        }
        if target.radius <= ROBOT_RADIUS {
            issues.push(issue(
                Severity::Error,
                IssueCode::TargetTooSmall,
                Subject::Target(t),
                p,
                format!(
                    "Target {} at {} has radius {}; it must be larger than the robot radius {ROBOT_RADIUS} \
                     for the ground sensor to detect it.",
                    t + 1,
                    at(p),
                    target.radius
                ),
            ));
        }
        match placement(lab, p, Subject::Target(t)) {
            Some(i) => issues.push(i),
            None => good.push(t),
        }
    }
    good
}

/// Warnings: overlapping starts, starts already inside a target.
fn check_overlaps(lab: &Lab, grid: &Grid, issues: &mut Vec<Issue>) {
    let ps = &grid.positions;
    for b in 0..ps.len() {
        let pb = ps[b].position;
        for (a, sa) in ps.iter().enumerate().take(b) {
            let d = sa.position.distance(pb);
            if d < 2.0 * ROBOT_RADIUS {
                let mut i = issue(
                    Severity::Warning,
                    IssueCode::StartsOverlap,
                    Subject::Start(b),
                    pb,
                    format!(
                        "Start {} at {} is {d:.2} units from start {}: the robots overlap at the start.",
                        b + 1,
                        at(pb),
                        a + 1
                    ),
                );
                i.related = Some(Subject::Start(a));
                issues.push(i);
            }
        }
        for (t, target) in lab.targets.iter().enumerate() {
            if pb.distance(target.center) <= target.radius - ROBOT_RADIUS {
                let mut i = issue(
                    Severity::Warning,
                    IssueCode::StartInTarget,
                    Subject::Start(b),
                    pb,
                    format!(
                        "Start {} at {} lies inside target {}: it is found at once.",
                        b + 1,
                        at(pb),
                        t + 1
                    ),
                );
                i.related = Some(Subject::Target(t));
                issues.push(i);
            }
        }
    }
}
