//! `run --course-out DIR`: after a run in scoring mode 2 or 3, the files of the course
//! challenge — the reference (`mapping.out` / `planning.out`, as the simulator built it at
//! Time 0), the agent's own map (`agent-map.out`) or path (`agent-path.out`) when the agent
//! hands one in ([`rato_types::Agent::course_output`]) — and the official offline score of it.

use std::path::Path;

use rato_session::Session;
use rato_sim::course::{score_mapping, score_planning, PlanningRules, ReferenceKind};

use crate::error::{CliError, CliResult};
use crate::output::eprint_line;

/// Writes the files into `dir` and prints the score (or why there is none) on stderr.
pub fn write(session: &Session, dir: &Path) -> CliResult {
    let Some(reference) = session.simulator().course_reference(1) else {
        eprint_line("course: no reference (the run's scoring mode is not 2 or 3)");
        return Ok(());
    };
    std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, &e))?;
    let ref_path = dir.join(reference.file_name());
    let ref_text = reference.text();
    std::fs::write(&ref_path, &ref_text).map_err(|e| CliError::io(&ref_path, &e))?;
    eprint_line(format_args!("course: wrote {}", ref_path.display()));
    let output = session.agent(0).and_then(|a| a.course_output());
    let (what, file, text) = match reference.kind {
        ReferenceKind::Mapping => ("map", "agent-map.out", output.and_then(|o| o.map)),
        ReferenceKind::Planning => ("path", "agent-path.out", output.and_then(|o| o.path)),
    };
    let Some(text) = text else {
        eprint_line(format_args!(
            "course: the agent handed in no {what} (it has no course output), so there is no score"
        ));
        return Ok(());
    };
    let path = dir.join(file);
    std::fs::write(&path, &text).map_err(|e| CliError::io(&path, &e))?;
    let name = path.display().to_string();
    let line = match reference.kind {
        ReferenceKind::Mapping => score_mapping(&ref_text, &name, &text).map(|s| s.awk_line()),
        ReferenceKind::Planning => score_planning(
            "planning.out",
            &ref_text,
            &name,
            &text,
            PlanningRules::Rules2021,
        )
        .map(|s| s.awk_line()),
    }
    .map_err(|d| CliError::diagnostics(&[d]))?;
    eprint_line(format_args!("course: {line} ({name})"));
    Ok(())
}
