//! The mazes of a benchmark: from manifests (`[{name, lab, grid?, params?}]`, paths relative to
//! the manifest's folder, else to the current directory) or from PATH arguments (a lab or
//! micromouse file, or a folder of them; a lab `X_lab.xml` / `Xlab.xml` / `X.xml` is paired with
//! a grid `X_grid.xml` / `Xgrid.xml` and parameters `X_params.xml` / `Xparams.xml` /
//! `X_config.xml` next to it when they exist). Names must be unique ([`check_unique`]): a run
//! is known by its maze name and seed.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::CliError;
use crate::load::{read_text, MazeFiles};

/// One maze of a benchmark.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// Display name.
    pub name: String,
    /// Its files.
    pub files: MazeFiles,
    /// Where it was named: `MANIFEST item N` or the PATH argument (for error messages).
    pub source: String,
    /// The maze's scoring mode (a course challenge's), unless `--scoring` overrides it.
    pub scoring: Option<u32>,
}

/// One manifest item as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Item {
    name: String,
    lab: String,
    grid: Option<String>,
    params: Option<String>,
    /// Free text (why the maze is in the set); ignored.
    #[serde(default)]
    #[allow(dead_code)]
    note: Option<String>,
    /// Scoring mode 0–3 (the course challenges: 1 C1, 2 C2, 3 C3/C4).
    #[serde(default)]
    scoring: Option<u32>,
    /// The rules in one paragraph (shown by the web app next to the maze); ignored here.
    #[serde(default)]
    #[allow(dead_code)]
    summary: Option<String>,
}

/// Resolve `rel` against the manifest's folder, else the current directory.
fn resolve(base: &Path, rel: &str) -> PathBuf {
    let p = Path::new(rel);
    if p.is_absolute() {
        return p.to_path_buf();
    }
    let near = base.join(p);
    if near.exists() || !p.exists() {
        near
    } else {
        p.to_path_buf()
    }
}

/// The entries of a manifest file.
pub fn from_manifest(path: &Path) -> Result<Vec<Entry>, CliError> {
    let text = read_text(path)?;
    let items: Vec<Item> = serde_json::from_str(&text).map_err(|e| {
        CliError::failed(format!(
            "{}:{}:{}: error: bad manifest: {e}",
            path.display(),
            e.line(),
            e.column()
        ))
    })?;
    let base = path.parent().unwrap_or(Path::new("."));
    if let Some((k, it)) = items.iter().enumerate().find(|(_, it)| {
        it.scoring
            .is_some_and(|m| m > rato_sim::course::MAX_SCORING_MODE)
    }) {
        return Err(CliError::failed(format!(
            "{}: error: item {} ({}): scoring mode {} is not implemented (0 to 3)",
            path.display(),
            k + 1,
            it.name,
            it.scoring.unwrap_or_default()
        )));
    }
    Ok(items
        .into_iter()
        .enumerate()
        .map(|(k, it)| Entry {
            source: format!("{} item {}", path.display(), k + 1),
            scoring: it.scoring,
            name: it.name,
            files: MazeFiles {
                lab: Some(resolve(base, &it.lab)),
                grid: it.grid.as_deref().map(|g| resolve(base, g)),
                params: it.params.as_deref().map(|p| resolve(base, p)),
            },
        })
        .collect())
}

/// The stem of an XML file name (`X_lab.xml` → `X_lab`).
fn lab_stem(file: &str) -> Option<&str> {
    file.strip_suffix(".xml")
}

/// Companion files of a lab: grid and params next to it, by the naming rule.
fn companions(lab: &Path) -> MazeFiles {
    let file = lab.file_name().and_then(|f| f.to_str()).unwrap_or("");
    let stem = lab_stem(file).unwrap_or(file);
    let base = stem
        .strip_suffix("_lab")
        .or_else(|| stem.strip_suffix("-lab"))
        .or_else(|| stem.strip_suffix("Lab"))
        .or_else(|| stem.strip_suffix("lab"))
        .unwrap_or(stem);
    let find = |suffixes: &[&str]| {
        suffixes
            .iter()
            .map(|s| lab.with_file_name(format!("{base}{s}")))
            .find(|p| p.is_file())
    };
    MazeFiles {
        lab: Some(lab.to_path_buf()),
        grid: find(&["_grid.xml", "-grid.xml", "Grid.xml", "grid.xml"]),
        params: find(&[
            "_params.xml",
            "-params.xml",
            "Params.xml",
            "params.xml",
            "_config.xml",
            "-config.xml",
        ]),
    }
}

/// Whether a file in a folder is a maze to bench: a micromouse `.txt`, or an XML file whose
/// root is `<Lab`.
fn is_maze_file(path: &Path) -> bool {
    let Some(file) = path.file_name().and_then(|f| f.to_str()) else {
        return false;
    };
    if file.ends_with(".txt") {
        return true;
    }
    // Grids and parameter files sit next to labs; only the root element tells them apart.
    lab_stem(file).is_some() && read_text(path).map(|t| t.contains("<Lab")).unwrap_or(false)
}

/// The entries of PATH arguments (files as given; folders scanned recursively, sorted).
pub fn from_paths(paths: &[PathBuf]) -> Result<Vec<Entry>, CliError> {
    let mut out = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut files = Vec::new();
            walk(path, &mut files)?;
            files.sort();
            for f in files.into_iter().filter(|f| is_maze_file(f)) {
                out.push(entry_for(&f, Some(path)));
            }
        } else if path.is_file() {
            out.push(entry_for(path, None));
        } else {
            return Err(CliError::failed(format!(
                "{}: error: no such file or folder",
                path.display()
            )));
        }
    }
    Ok(out)
}

fn entry_for(file: &Path, root: Option<&Path>) -> Entry {
    let rel = root.and_then(|r| file.strip_prefix(r).ok()).unwrap_or(file);
    // `X-lab.xml` / `X_lab.xml` / `X.xml` → `X`; a micromouse file keeps its `.txt`.
    let shown = rel.display().to_string();
    let name = match shown.strip_suffix(".xml") {
        Some(stem) => ["-lab", "_lab"]
            .iter()
            .find_map(|s| stem.strip_suffix(s))
            .unwrap_or(stem)
            .to_string(),
        None => shown,
    };
    let files = if file.extension().is_some_and(|e| e == "txt") {
        MazeFiles {
            lab: Some(file.to_path_buf()),
            ..MazeFiles::default()
        }
    } else {
        companions(file)
    };
    Entry {
        name,
        files,
        source: file.display().to_string(),
        scoring: None,
    }
}

/// Rejects a name used by two entries, naming both (a run is known by maze name and seed).
pub fn check_unique(entries: &[Entry]) -> Result<(), CliError> {
    let mut order: Vec<usize> = (0..entries.len()).collect();
    order.sort_by(|&a, &b| entries[a].name.cmp(&entries[b].name).then(a.cmp(&b)));
    for w in order.windows(2) {
        let (a, b) = (&entries[w[0]], &entries[w[1]]);
        if a.name == b.name {
            return Err(CliError::failed(format!(
                "error: maze name '{}' is used twice: {} and {} (names identify runs; rename \
                 one in its manifest, or bench the folders through a manifest)",
                a.name, a.source, b.source
            )));
        }
    }
    Ok(())
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), CliError> {
    let rd = std::fs::read_dir(dir).map_err(|e| CliError::io(dir, &e))?;
    for item in rd {
        let item = item.map_err(|e| CliError::io(dir, &e))?;
        let p = item.path();
        if p.is_dir() {
            walk(&p, out)?;
        } else {
            out.push(p);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lab_names_and_companions() {
        assert_eq!(lab_stem("a_lab.xml"), Some("a_lab"));
        assert_eq!(lab_stem("a.txt"), None);
        let dir = std::env::temp_dir().join(format!("ratolab-companions-{}", std::process::id()));
        std::fs::create_dir_all(&dir).ok();
        for f in [
            "x_lab.xml",
            "x_grid.xml",
            "x_params.xml",
            "y.xml",
            "yGrid.xml",
        ] {
            std::fs::write(dir.join(f), "<Lab/>").ok();
        }
        let x = companions(&dir.join("x_lab.xml"));
        assert_eq!(x.grid, Some(dir.join("x_grid.xml")));
        assert_eq!(x.params, Some(dir.join("x_params.xml")));
        let y = companions(&dir.join("y.xml"));
        assert_eq!(y.grid, Some(dir.join("yGrid.xml")));
        assert_eq!(y.params, None);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn manifest_paths_resolve_next_to_the_manifest() {
        let dir = std::env::temp_dir().join(format!("ratolab-manifest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).ok();
        let m = dir.join("m.json");
        std::fs::write(
            &m,
            r#"[{"name":"a","lab":"a_lab.xml","grid":"a_grid.xml"}]"#,
        )
        .ok();
        let e = from_manifest(&m).map_err(|e| e.to_string());
        assert_eq!(e.as_ref().map(|v| v.len()), Ok(1));
        let e = e.unwrap_or_default();
        assert_eq!(e[0].files.lab, Some(dir.join("a_lab.xml")));
        assert_eq!(e[0].files.grid, Some(dir.join("a_grid.xml")));
        let twice = [e[0].clone(), e[0].clone()];
        let err = check_unique(&twice)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            err.contains("'a' is used twice") && err.contains("m.json item 1"),
            "{err}"
        );
        assert!(check_unique(&e).is_ok());
        std::fs::write(&m, r#"[{"name":"a"}]"#).ok();
        let err = from_manifest(&m)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(err.contains("m.json:1:"), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
