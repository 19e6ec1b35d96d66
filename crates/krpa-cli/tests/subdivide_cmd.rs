//! `krpa subdivide` end to end, as real processes: `--memory-budget` (parsing, usage errors,
//! the budget reaching the refiner and the own-split schemes), `--precision`, `--stats`
//! phases adding up to the total, the last level's full topology built only when the output
//! needs it (same bytes either way), and warnings printed after the error of a failing run.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Instant;

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn shape(name: &str) -> String {
    krpa_testkit::data::data_path(&format!("osd-shapes/{name}.obj"))
        .to_string_lossy()
        .into_owned()
}

fn out(dir: &Path, name: &str) -> String {
    dir.join(name).to_string_lossy().into_owned()
}

fn stats_json(o: &Output) -> serde_json::Value {
    let e = stderr(o);
    let last = e.lines().last().expect("a stats line");
    serde_json::from_str(last).unwrap_or_else(|err| panic!("{err}: {e}"))
}

#[test]
fn memory_budget_sizes_parse_and_bad_sizes_are_usage_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = out(dir.path(), "o.obj");
    let cube = shape("catmark_cube");
    for (size, bytes) in [
        ("512M", 512u64 << 20),
        ("4G", 4 << 30),
        ("2gib", 2 << 30),
        ("3000000", 3_000_000),
        ("64K", 64 << 10),
    ] {
        let r = krpa(&[
            "subdivide",
            "--scheme",
            "catmull-clark",
            "--levels",
            "2",
            "--stats",
            "--memory-budget",
            size,
            &cube,
            "-o",
            &o,
        ]);
        assert_eq!(code(&r), 0, "{size}: {}", stderr(&r));
        assert_eq!(stats_json(&r)["memory_budget"], bytes, "{size}");
    }
    // The default is krpa-subdiv's.
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "loop",
        "--levels",
        "1",
        "--stats",
        &shape("loop_cube"),
        "-o",
        &o,
    ]);
    assert_eq!(code(&r), 0, "{}", stderr(&r));
    assert_eq!(
        stats_json(&r)["memory_budget"],
        krpa_subdiv::DEFAULT_MEMORY_BUDGET as u64
    );
    for bad in [
        "",
        "4X",
        "0",
        "0M",
        "-1",
        "1.5G",
        "G",
        "99999999999999999999999",
        "99999999999T",
    ] {
        let r = krpa(&[
            "subdivide",
            "--scheme",
            "catmull-clark",
            "--levels",
            "2",
            &format!("--memory-budget={bad}"),
            &cube,
            "-o",
            &o,
        ]);
        let e = stderr(&r);
        assert_eq!(code(&r), 2, "{bad:?}: {e}");
        assert!(e.contains("--memory-budget"), "{bad:?}: {e}");
        assert!(!e.contains("panicked"), "{e}");
    }
}

#[test]
fn memory_budget_stops_every_engine_before_refining_with_exit_3() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = out(dir.path(), "o.obj");
    for (scheme, input) in [
        ("catmull-clark", "catmark_cube"),
        ("loop", "loop_cube"),
        ("bilinear", "bilinear_cube"),
        ("sqrt3", "loop_cube"),
        ("butterfly", "loop_cube"),
        ("doo-sabin", "catmark_cube"),
        ("mid-edge", "catmark_cube"),
        ("kobbelt", "catmark_cube"),
    ] {
        let input = shape(input);
        let run = |budget: &str| {
            krpa(&[
                "subdivide",
                "--scheme",
                scheme,
                "--levels",
                "6",
                "--memory-budget",
                budget,
                &input,
                "-o",
                &o,
            ])
        };
        let r = run("100K");
        let e = stderr(&r);
        assert_eq!(code(&r), 3, "{scheme}: {e}");
        assert_eq!(e.lines().count(), 1, "{scheme}: {e}");
        assert!(
            e.contains("over the budget of 100.0 KiB (102400 bytes)"),
            "{scheme}: {e}"
        );
        assert!(!Path::new(&o).exists(), "{scheme}: no output on failure");
        // The same run fits in the default and in an explicit 1G.
        if scheme != "kobbelt" {
            let r = run("1G");
            assert_eq!(code(&r), 0, "{scheme}: {}", stderr(&r));
            std::fs::remove_file(&o).expect("remove");
        }
    }
}

/// The numbers of the `v` lines of an OBJ file.
fn coordinates(path: &str) -> Vec<(String, f64)> {
    std::fs::read_to_string(path)
        .expect("read")
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .flat_map(|l| l.split_whitespace().map(str::to_string).collect::<Vec<_>>())
        .map(|t| {
            let x = t.parse().expect("number");
            (t, x)
        })
        .collect()
}

#[test]
fn precision_f32_writes_the_shortest_f32_decimals() {
    let dir = tempfile::tempdir().expect("tempdir");
    let full = out(dir.path(), "full.obj");
    let short = out(dir.path(), "short.obj");
    for scheme in ["catmull-clark", "butterfly"] {
        let input = shape(if scheme == "butterfly" {
            "loop_icosahedron"
        } else {
            "catmark_torus"
        });
        let r = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "2",
            &input,
            "-o",
            &full,
        ]);
        assert_eq!(code(&r), 0, "{}", stderr(&r));
        let r = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "2",
            "--precision",
            "f32",
            "--stats",
            &input,
            "-o",
            &short,
        ]);
        assert_eq!(code(&r), 0, "{}", stderr(&r));
        assert_eq!(stats_json(&r)["precision"], "f32");
        let (a, b) = (coordinates(&full), coordinates(&short));
        assert_eq!(a.len(), b.len());
        assert!(a.len() > 100);
        let mut shorter = 0;
        for ((_, x), (t, y)) in a.iter().zip(&b) {
            // The f32 nearest the exact value, printed so that it reads back as that f32.
            assert_eq!(*y as f32, *x as f32, "{t}");
            assert_eq!(t.parse::<f32>().expect("f32"), *x as f32, "{t}");
            let digits = t.chars().filter(char::is_ascii_digit).count();
            assert!(digits <= 10, "{t}");
            shorter += usize::from(*x != *y);
        }
        assert!(shorter > 0, "{scheme}: f64 data lose digits at f32");
        let size = |p: &str| std::fs::metadata(p).expect("size").len();
        assert!(size(&short) < size(&full), "{scheme}");
        // The faces and tags are the same.
        let rest = |p: &str| {
            std::fs::read_to_string(p)
                .expect("read")
                .lines()
                .filter(|l| !l.starts_with("v ") && !l.starts_with("vt "))
                .map(str::to_string)
                .collect::<Vec<_>>()
        };
        assert_eq!(rest(&full), rest(&short), "{scheme}");
    }
    // Other formats ignore it, with a warning; a bad value is a usage error.
    let off = out(dir.path(), "o.off");
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "loop",
        "--levels",
        "1",
        "--precision",
        "f32",
        &shape("loop_cube"),
        "-o",
        &off,
    ]);
    assert_eq!(code(&r), 0, "{}", stderr(&r));
    let e = stderr(&r);
    assert!(
        e.starts_with("krpa: warning: --precision applies to OBJ output"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "loop",
        "--levels",
        "1",
        "--precision",
        "f64",
        &shape("loop_cube"),
        "-o",
        &off,
    ]);
    assert_eq!(code(&r), 2, "{}", stderr(&r));
}

#[test]
fn stats_phases_add_up_to_the_total() {
    let dir = tempfile::tempdir().expect("tempdir");
    // The smallest production mesh (a few thousand faces).
    let input = krpa_testkit::data::data_path("meshes/Rook.obj")
        .to_string_lossy()
        .into_owned();
    for (scheme, levels, extra) in [
        ("catmull-clark", "2", None),
        ("catmull-clark", "2", Some("--limit")),
        ("doo-sabin", "2", None),
        ("mid-edge", "3", None),
    ] {
        for ext in ["obj", "ply"] {
            let o = out(dir.path(), &format!("o.{ext}"));
            let mut args = vec![
                "subdivide",
                "--scheme",
                scheme,
                "--levels",
                levels,
                "--stats",
            ];
            args.extend(extra);
            args.extend([input.as_str(), "-o", o.as_str()]);
            // The phases are laps of one clock, so they add up to the total exactly however
            // loaded the machine is (a phase left out, or timed by a clock of its own with
            // gaps around it, breaks the equality). The total is the command's own time:
            // within the process's wall time, and most of it (process start and exit are
            // outside it); under load only the best of three runs is held to that.
            let mut best = 0.0f64;
            for _ in 0..3 {
                let t = Instant::now();
                let r = krpa(&args);
                let wall = t.elapsed().as_nanos() as u64;
                assert_eq!(code(&r), 0, "{}", stderr(&r));
                let j = stats_json(&r);
                let ns = &j["ns"];
                let phases = [
                    "read",
                    "build",
                    "refine",
                    "interpolate",
                    "limit",
                    "assemble",
                    "write",
                ];
                let sum: u64 = phases
                    .iter()
                    .map(|k| ns[k].as_u64().unwrap_or_else(|| panic!("ns.{k}: {j}")))
                    .sum();
                let total = ns["total"].as_u64().expect("total");
                assert_eq!(sum, total, "{scheme} {ext}: {j}");
                assert!(total <= wall, "{scheme} {ext}: {total} > {wall}");
                for k in ["read", "refine", "write"] {
                    assert!(ns[k].as_u64() > Some(0), "{k}: {j}");
                }
                assert!(j["output"]["edges"].as_u64() > Some(0), "{j}");
                best = best.max(total as f64 / wall as f64);
            }
            assert!(
                best >= 0.5,
                "{scheme} {ext}: the command's total is {best} of the process's wall time"
            );
        }
    }
}

#[test]
fn output_is_the_same_with_and_without_the_full_last_level() {
    // Without --stats the last level's full topology is built only when the base level has
    // creases or corners to carry on; the output must not depend on it.
    let dir = tempfile::tempdir().expect("tempdir");
    let (a, b) = (out(dir.path(), "a.obj"), out(dir.path(), "b.obj"));
    let mut tested = 0;
    let mut shapes: Vec<PathBuf> = std::fs::read_dir(krpa_testkit::data::data_path("osd-shapes"))
        .expect("osd-shapes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "obj"))
        .collect();
    shapes.sort();
    for p in shapes {
        let stem = p
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_string();
        let scheme = match stem.split('_').next() {
            Some("catmark") => "catmull-clark",
            Some("loop") => "loop",
            Some("bilinear") => "bilinear",
            _ => continue,
        };
        let input = p.to_string_lossy().into_owned();
        let plain = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "2",
            &input,
            "-o",
            &a,
        ]);
        let with = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "2",
            "--stats",
            &input,
            "-o",
            &b,
        ]);
        assert_eq!(code(&plain), code(&with), "{stem}");
        if code(&plain) != 0 {
            continue;
        }
        let read = |p: &str| std::fs::read(p).expect("read");
        assert!(read(&a) == read(&b), "{stem}: outputs differ");
        tested += 1;
    }
    assert!(tested > 50, "{tested}");
}

#[test]
fn warnings_follow_the_error_of_a_failing_run() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = out(dir.path(), "o.obj");
    // --loop-weights (ignored with a warning by sqrt3) on quads (which sqrt3 rejects); the
    // crease tags and the boundary mode are sqrt3's now, so they raise no warning.
    let quads = shape("catmark_cube_creases0");
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "sqrt3",
        "--levels",
        "1",
        "--boundary",
        "none",
        "--loop-weights",
        "warren",
        &quads,
        "-o",
        &o,
    ]);
    let e = stderr(&r);
    assert_eq!(code(&r), 3, "{e}");
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 2, "{e}");
    assert!(
        lines[0].starts_with("krpa: ") && lines[0].contains("needs triangles"),
        "{e}"
    );
    // sqrt3 takes creases and boundary mode none: the only warning is --loop-weights'.
    assert!(
        lines[1].starts_with("krpa: warning: ") && lines[1].contains("--loop-weights"),
        "{e}"
    );
    // Over the budget: the error, then the warning.
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "butterfly",
        "--levels",
        "6",
        "--memory-budget",
        "10K",
        // A flag butterfly ignores with a warning (its crease tags are taken).
        "--loop-weights",
        "warren",
        &shape("loop_cube_creases0"),
        "-o",
        &o,
    ]);
    let e = stderr(&r);
    assert_eq!(code(&r), 3, "{e}");
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 2, "{e}");
    assert!(lines[0].contains("over the budget"), "{e}");
    assert!(lines[1].starts_with("krpa: warning: "), "{e}");
    // A run that succeeds prints its warnings after the work, before the stats line.
    let r = krpa(&[
        "subdivide",
        "--scheme",
        "butterfly",
        "--levels",
        "1",
        "--stats",
        "--loop-weights",
        "warren",
        &shape("loop_cube_creases0"),
        "-o",
        &o,
    ]);
    let e = stderr(&r);
    assert_eq!(code(&r), 0, "{e}");
    // The --loop-weights warning, the ones that butterfly drops the shape's normals and UVs, then the
    // stats.
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 4, "{e}");
    assert!(lines[0].starts_with("krpa: warning: "), "{e}");
    assert!(lines[1].contains("normals are dropped"), "{e}");
    assert!(lines[2].contains("texture coordinates"), "{e}");
    assert!(lines[3].starts_with('{'), "{e}");
}
