//! Output paths are checked before the first run, so a long bench never ends unable to write.

use std::fs::OpenOptions;
use std::path::{Path, PathBuf};

use crate::error::CliError;

/// The same file, whether or not it exists yet (canonical parent + file name).
fn identity(path: &Path) -> PathBuf {
    if let Ok(p) = path.canonicalize() {
        return p;
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let parent = parent
        .canonicalize()
        .unwrap_or_else(|_| parent.to_path_buf());
    parent.join(path.file_name().unwrap_or_default())
}

/// Checks that every output can be written (opening it for appending, creating it if needed,
/// so an existing file is not truncated yet) and that no two outputs, nor an output and an
/// input, are the same file. Errors are `PATH: error: …`.
pub fn check(outputs: &[&Path], inputs: &[&Path]) -> Result<(), CliError> {
    for (i, out) in outputs.iter().enumerate() {
        let id = identity(out);
        if let Some(same) = outputs[..i].iter().find(|o| identity(o) == id) {
            return Err(CliError::failed(format!(
                "{}: error: the same file is given for two outputs ({})",
                out.display(),
                same.display()
            )));
        }
        if inputs.iter().any(|p| identity(p) == id) {
            return Err(CliError::failed(format!(
                "{}: error: an output would overwrite an input file",
                out.display()
            )));
        }
        if out.is_dir() {
            return Err(CliError::failed(format!(
                "{}: error: is a directory, not a file",
                out.display()
            )));
        }
        OpenOptions::new()
            .append(true)
            .create(true)
            .open(out)
            .map_err(|e| CliError::io(out, &e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unwritable_and_clashing_outputs_are_refused() {
        let dir = std::env::temp_dir().join(format!("ratolab-output-{}", std::process::id()));
        std::fs::create_dir_all(&dir).ok();
        let a = dir.join("a.json");
        let err = |r: Result<(), CliError>| r.err().map(|e| e.to_string()).unwrap_or_default();
        assert!(check(&[&a], &[]).is_ok());
        let missing = dir.join("no/such/dir/a.json");
        assert!(err(check(&[&missing], &[])).contains("no/such/dir/a.json: error:"));
        assert!(err(check(&[&dir], &[])).contains("is a directory"));
        let b = dir.join("./a.json");
        assert!(err(check(&[&a, &b], &[])).contains("two outputs"));
        assert!(err(check(&[&a], &[&a])).contains("overwrite an input"));
        std::fs::remove_dir_all(&dir).ok();
    }
}
