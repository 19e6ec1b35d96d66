//! The repository's own test data, `tests/data/` at the workspace root, and its loaders:
//! `osd-shapes` (the 122 OpenSubdiv regression shapes, with OpenSubdiv's LICENSE and NOTICE),
//! `meshes` (production meshes with creases) and `meshes-uv` (three of them with their real
//! UV seams). Every test and benchmark finds the data through [`data_dir`] or [`data_path`];
//! nothing reads files outside the repository.
//!
//! The OBJ reader here is deliberately small and independent of krpa-mesh's (so that the two
//! can check each other): `v` lines, `f` lines (1-based or negative indices, `v/vt/vn`
//! accepted, only the position index kept) and OpenSubdiv `t` tag lines. Other lines are
//! skipped.
//!
//! ```
//! use krpa_testkit::data::parse_obj;
//! use krpa_testkit::{Boundary, Creasing};
//!
//! let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\
//!            t crease 2/1/0 0 1 2.5\nt interpolateboundary 1/0/0 1\n\
//!            t creasemethod 0/0/1 chaikin\n";
//! let shape = parse_obj("tri", obj).unwrap();
//! assert_eq!(shape.soup.creases, vec![(0, 1, 2.5)]);
//! assert_eq!(shape.boundary, Some(Boundary::EdgeAndCorner));
//! assert_eq!(shape.creasing, Some(Creasing::Chaikin));
//! ```

use crate::{Boundary, Creasing, MeshSoup, Scheme, SoupError, TriangleWeights};
use std::path::{Path, PathBuf};

/// A shape read from an OBJ file with OpenSubdiv tags.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// File stem, e.g. `catmark_cube_creases0`.
    pub name: String,
    /// Scheme from the name prefix (`catmark_`, `loop_`, `bilinear_`), if any.
    pub scheme: Option<Scheme>,
    /// The soup with its creases, corners and holes.
    pub soup: MeshSoup,
    /// From the `interpolateboundary` tag, if present.
    pub boundary: Option<Boundary>,
    /// From the `creasemethod` tag, if present.
    pub creasing: Option<Creasing>,
    /// From the `smoothtriangles` tag, if present.
    pub triangles: Option<TriangleWeights>,
    /// Names of tags that were read but not applied (hierarchical edits, face-varying
    /// boundary interpolation, unknown tags).
    pub ignored_tags: Vec<String>,
}

impl Shape {
    /// The boundary mode OpenSubdiv's regression uses: the tag, else edge-only.
    pub fn boundary_or_default(&self) -> Boundary {
        self.boundary.unwrap_or(Boundary::EdgeOnly)
    }
}

/// Why a shape could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// Reading a file or directory failed.
    #[error("reading {path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The IO error.
        source: std::io::Error,
    },
    /// A line could not be parsed.
    #[error("{name}, line {line}: {message}")]
    Parse {
        /// The shape's name.
        name: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The parsed soup is invalid.
    #[error("{name}: {source}")]
    Invalid {
        /// The shape's name.
        name: String,
        /// The validation error.
        source: SoupError,
    },
}

/// `<workspace>/tests/data`, found from this crate's manifest directory.
///
/// ```
/// assert!(krpa_testkit::data::data_dir().join("osd-shapes/catmark_cube.obj").is_file());
/// ```
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data")
}

/// A file or folder of the test data by its path relative to [`data_dir`], e.g.
/// `"osd-shapes/catmark_cube.obj"` or `"meshes/T-Rex.obj"`.
///
/// ```
/// let p = krpa_testkit::data::data_path("meshes/README.md");
/// assert!(p.is_file());
/// ```
pub fn data_path(rel: &str) -> PathBuf {
    data_dir().join(rel)
}

/// Parses OBJ text with OpenSubdiv tags.
pub fn parse_obj(name: &str, text: &str) -> Result<Shape, LoadError> {
    let err = |line: usize, message: String| LoadError::Parse {
        name: name.to_string(),
        line,
        message,
    };
    let mut soup = MeshSoup::default();
    let mut shape = Shape {
        name: name.to_string(),
        scheme: scheme_of_name(name),
        soup: MeshSoup::default(),
        boundary: None,
        creasing: None,
        triangles: None,
        ignored_tags: Vec::new(),
    };
    for (ln, line) in text.lines().enumerate() {
        let ln = ln + 1;
        let mut w = line.split_whitespace();
        match w.next() {
            Some("v") => {
                let mut p = [0.0; 3];
                for c in &mut p {
                    let tok = w
                        .next()
                        .ok_or_else(|| err(ln, "vertex with < 3 coordinates".into()))?;
                    *c = tok
                        .parse()
                        .map_err(|_| err(ln, format!("bad coordinate {tok:?}")))?;
                }
                soup.positions.push(p);
            }
            Some("f") => {
                let mut n = 0u32;
                for tok in w {
                    let first = tok.split('/').next().unwrap_or("");
                    let i: i64 = first
                        .parse()
                        .map_err(|_| err(ln, format!("bad face index {tok:?}")))?;
                    let nv = soup.positions.len() as i64;
                    let v = if i > 0 { i - 1 } else { nv + i };
                    if i == 0 || v < 0 || v >= nv {
                        return Err(err(ln, format!("face index {i} out of range")));
                    }
                    soup.face_indices.push(v as u32);
                    n += 1;
                }
                soup.face_sizes.push(n);
            }
            Some("t") => {
                parse_tag(&mut shape, &mut soup, w.collect(), ln).map_err(|m| err(ln, m))?
            }
            _ => {}
        }
    }
    soup.validate().map_err(|source| LoadError::Invalid {
        name: name.to_string(),
        source,
    })?;
    shape.soup = soup;
    Ok(shape)
}

fn parse_tag(
    shape: &mut Shape,
    soup: &mut MeshSoup,
    w: Vec<&str>,
    _ln: usize,
) -> Result<(), String> {
    let tag = *w.first().ok_or("empty tag")?;
    let counts: Vec<usize> = w
        .get(1)
        .ok_or("tag without counts")?
        .split('/')
        .map(|c| c.parse().map_err(|_| format!("bad tag counts {:?}", w[1])))
        .collect::<Result<_, _>>()?;
    let [ni, nf, ns] = counts[..] else {
        return Err(format!("tag counts {:?} are not NI/NF/NS", w[1]));
    };
    let args = &w[2..];
    if args.len() < ni + nf + ns {
        return Err(format!(
            "tag {tag} has {} arguments, expected {}",
            args.len(),
            ni + nf + ns
        ));
    }
    let ints = || -> Result<Vec<i64>, String> {
        args[..ni]
            .iter()
            .map(|a| a.parse().map_err(|_| format!("bad integer {a:?}")))
            .collect()
    };
    let floats = || -> Result<Vec<f32>, String> {
        args[ni..ni + nf]
            .iter()
            .map(|a| a.parse().map_err(|_| format!("bad float {a:?}")))
            .collect()
    };
    let strings = &args[ni + nf..ni + nf + ns];
    let vertex = |i: i64| u32::try_from(i).map_err(|_| format!("bad vertex {i}"));
    match tag {
        "crease" => {
            let (is, fs) = (ints()?, floats()?);
            if is.len() < 2 || fs.is_empty() {
                return Err("crease needs two vertices and a sharpness".into());
            }
            for k in 0..is.len() - 1 {
                let s = *fs.get(k).unwrap_or(&fs[0]);
                soup.creases.push((vertex(is[k])?, vertex(is[k + 1])?, s));
            }
        }
        "corner" => {
            let (is, fs) = (ints()?, floats()?);
            if fs.is_empty() {
                return Err("corner needs a sharpness".into());
            }
            for (k, &v) in is.iter().enumerate() {
                soup.corners
                    .push((vertex(v)?, *fs.get(k).unwrap_or(&fs[0])));
            }
        }
        "hole" => {
            for v in ints()? {
                soup.holes.push(vertex(v)?);
            }
        }
        "interpolateboundary" => {
            shape.boundary = Some(match ints()?.first() {
                Some(0) => Boundary::None,
                Some(1) => Boundary::EdgeAndCorner,
                Some(2) => Boundary::EdgeOnly,
                other => return Err(format!("bad interpolateboundary {other:?}")),
            })
        }
        "creasemethod" => {
            shape.creasing = Some(match strings.first().copied() {
                Some("normal") => Creasing::Uniform,
                Some("chaikin") => Creasing::Chaikin,
                other => return Err(format!("bad creasemethod {other:?}")),
            })
        }
        "smoothtriangles" => {
            shape.triangles = Some(match strings.first().copied() {
                Some("catmark") => TriangleWeights::CatmullClark,
                Some("smooth") => TriangleWeights::Smooth,
                other => return Err(format!("bad smoothtriangles {other:?}")),
            })
        }
        other => shape.ignored_tags.push(other.to_string()),
    }
    Ok(())
}

fn scheme_of_name(name: &str) -> Option<Scheme> {
    if name.starts_with("catmark_") {
        Some(Scheme::CatmullClark)
    } else if name.starts_with("loop_") {
        Some(Scheme::Loop)
    } else if name.starts_with("bilinear_") {
        Some(Scheme::Bilinear)
    } else {
        None
    }
}

/// Reads and parses one OBJ file; the shape is named after the file stem.
pub fn load_obj(path: &Path) -> Result<Shape, LoadError> {
    let text = std::fs::read_to_string(path).map_err(|source| LoadError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse_obj(&name, &text)
}

fn load_dir(dir: &Path) -> Result<Vec<Shape>, LoadError> {
    let io = |source| LoadError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()
        .map_err(io)?;
    paths.retain(|p| p.extension().is_some_and(|e| e == "obj"));
    paths.sort();
    paths.iter().map(|p| load_obj(p)).collect()
}

/// All shapes of `tests/data/osd-shapes`, sorted by name.
pub fn osd_shapes() -> Result<Vec<Shape>, LoadError> {
    load_dir(&data_path("osd-shapes"))
}

/// All production meshes of `tests/data/meshes`, sorted by name.
pub fn production_meshes() -> Result<Vec<Shape>, LoadError> {
    load_dir(&data_path("meshes"))
}

/// The production meshes with real UV seams, `tests/data/meshes-uv` (ArmorGuy, Bigguy and
/// T-Rex), sorted by name. This loader keeps positions, faces and tags; the UVs are read by
/// the face-varying tests themselves.
pub fn uv_meshes() -> Result<Vec<Shape>, LoadError> {
    load_dir(&data_path("meshes-uv"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_osd_shapes_load() {
        let shapes = osd_shapes().unwrap();
        assert_eq!(shapes.len(), 122);
        let count = |s: Scheme| shapes.iter().filter(|x| x.scheme == Some(s)).count();
        assert_eq!(count(Scheme::CatmullClark), 87);
        assert_eq!(count(Scheme::Loop), 31);
        assert_eq!(count(Scheme::Bilinear), 4);
        let cube = shapes.iter().find(|s| s.name == "catmark_cube").unwrap();
        assert_eq!((cube.soup.num_vertices(), cube.soup.num_faces()), (8, 6));
        let edits = shapes
            .iter()
            .filter(|s| s.ignored_tags.iter().any(|t| t.ends_with("edit")));
        assert!(edits.count() >= 4);
    }

    #[test]
    fn production_meshes_match_their_readme() {
        let m = production_meshes().unwrap();
        assert_eq!(m.len(), 8);
        let armor = m.iter().find(|s| s.name == "ArmorGuy").unwrap();
        assert_eq!(
            (
                armor.soup.num_vertices(),
                armor.soup.num_faces(),
                armor.soup.creases.len()
            ),
            (10022, 8639, 7101)
        );
        assert_eq!(armor.soup.edges().len(), 18211);
    }

    #[test]
    fn uv_meshes_match_the_production_meshes() {
        let uv = uv_meshes().unwrap();
        let names: Vec<&str> = uv.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["ArmorGuy", "Bigguy", "T-Rex"]);
        let plain = production_meshes().unwrap();
        for s in &uv {
            let p = plain.iter().find(|p| p.name == s.name).unwrap();
            assert_eq!(s.soup, p.soup, "{}", s.name);
        }
    }

    #[test]
    fn parse_errors_name_the_line() {
        let e = parse_obj("x", "v 0 0 0\nf 1 2 3\n").unwrap_err();
        assert!(matches!(e, LoadError::Parse { line: 2, .. }), "{e}");
        let e = parse_obj("x", "v 0 0\n").unwrap_err();
        assert!(matches!(e, LoadError::Parse { line: 1, .. }));
        let e = parse_obj(
            "x",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt crease 2/1/0 0 7 1\n",
        )
        .unwrap_err();
        assert!(matches!(e, LoadError::Invalid { .. }));
        let s = parse_obj("x", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3/1 -2/2 -1/3\n").unwrap();
        assert_eq!(s.soup.face_indices, vec![0, 1, 2]);
    }
}
