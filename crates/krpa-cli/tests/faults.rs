//! Issue 12: the command keeps its contract under its own faults, each run as a real
//! process: exit 0, 2 or 3 with one line on stderr, never 4 for the user's situation, never
//! an abort, and no partial or temporary file left behind.
//!
//! The old command aborted (134) on an unwritable stderr, said "internal error" (4) on a
//! closed or full stdout, refused `render --size 3000x3000` with a false message (4), read
//! `/dev/zero` until memory ran out, left `.NAME.PID.tmp` after SIGTERM and replaced a
//! symlink by a file.

#![cfg(unix)]

use std::fs::File;
use std::os::unix::fs::FileTypeExt;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const CUBE: &str = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

fn krpa() -> Command {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
}

fn run(args: &[&str]) -> Output {
    krpa().args(args).output().expect("run krpa")
}

fn stderr_lines(o: &Output) -> Vec<String> {
    String::from_utf8_lossy(&o.stderr)
        .lines()
        .map(str::to_string)
        .collect()
}

/// Exit 3 and exactly one line on stderr that contains `what`.
fn assert_exit_3(o: &Output, what: &str) {
    let lines = stderr_lines(o);
    assert_eq!(o.status.code(), Some(3), "stderr: {lines:?}");
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(lines[0].starts_with("krpa: "), "{lines:?}");
    assert!(lines[0].contains(what), "{lines:?} should name {what}");
}

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write input");
    p
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// The names in `dir` that look like krpa's temporary files.
fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.') && n.ends_with(".tmp"))
        .collect()
}

#[test]
fn unwritable_stderr_does_not_abort() {
    let full = File::options()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = krpa()
        .args(["info", "missing.obj"])
        .stderr(full)
        .output()
        .expect("run krpa");
    assert_eq!(
        o.status.signal(),
        None,
        "killed by a signal: {:?}",
        o.status
    );
    assert_eq!(o.status.code(), Some(3));
    // A warning to an unwritable stderr does not turn a good run into a failure.
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    let full = File::options()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = krpa()
        .args(["info", s(&input)])
        .stderr(full)
        .output()
        .expect("run krpa");
    assert_eq!(o.status.code(), Some(0));
}

#[test]
fn closed_stdout_pipe_ends_quietly_with_exit_0() {
    let d = dir();
    let input = write(d.path(), "cube.obj", CUBE);
    for json in [false, true] {
        let mut args = vec!["info", s(&input)];
        if json {
            args.push("--json");
        }
        let mut child = krpa()
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn krpa");
        // Close the reading end before krpa has written anything (it reads its input
        // first), so that its first write meets a closed pipe.
        drop(child.stdout.take());
        let o = child.wait_with_output().expect("wait");
        assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
        assert!(o.stderr.is_empty(), "{:?}", stderr_lines(&o));
    }
    // The shell form: `krpa info x.obj | head -c1` with pipefail.
    let o = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "set -o pipefail; '{}' info '{}' | head -c1 >/dev/null",
            env!("CARGO_BIN_EXE_krpa"),
            s(&input)
        ))
        .output()
        .expect("bash");
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    assert!(o.stderr.is_empty(), "{:?}", stderr_lines(&o));
}

#[test]
fn full_stdout_is_exit_3_with_one_line() {
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    for json in [false, true] {
        let full = File::options()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full");
        let mut args = vec!["info", s(&input)];
        if json {
            args.push("--json");
        }
        let o = krpa().args(&args).stdout(full).output().expect("run krpa");
        assert_exit_3(&o, "standard output");
    }
}

#[test]
fn render_size_past_the_renderers_cap_is_a_usage_error_naming_it() {
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    let out = d.path().join("x.png");
    let o = run(&["render", s(&input), "-o", s(&out), "--size", "3000x3000"]);
    assert_eq!(o.status.code(), Some(2), "{:?}", stderr_lines(&o));
    let text = String::from_utf8_lossy(&o.stderr);
    assert!(text.contains("80000000"), "{text}");
    assert!(text.contains("2981x2981"), "{text}");
    assert!(!out.exists());
    // The CLI's limit is the renderer's: what it accepts, the renderer takes.
    for (w, h) in [(2981u32, 2981u32), (16384, 1), (1, 16384)] {
        assert!(krpa_render::check_image_size(w, h, 3).is_ok());
    }
    for size in ["2982x2982", "16385x1", "0x10"] {
        let o = run(&["render", s(&input), "-o", s(&out), "--size", size]);
        assert_eq!(o.status.code(), Some(2), "{size}");
    }
}

#[test]
fn input_that_is_a_device_is_refused() {
    let d = dir();
    let link = d.path().join("zero.obj");
    std::os::unix::fs::symlink("/dev/zero", &link).expect("symlink");
    let start = Instant::now();
    let o = run(&["info", s(&link)]);
    assert_exit_3(&o, "not a regular file");
    assert!(start.elapsed() < Duration::from_secs(30));
    let link = d.path().join("zero.ply");
    std::os::unix::fs::symlink("/dev/zero", &link).expect("symlink");
    assert_exit_3(&run(&["info", s(&link)]), "not a regular file");
    assert_exit_3(&run(&["info", s(d.path())]), "unknown mesh format");
    let folder = d.path().join("folder.obj");
    std::fs::create_dir(&folder).expect("mkdir");
    assert_exit_3(&run(&["info", s(&folder)]), "directory");
}

#[test]
fn input_from_a_fifo_is_read() {
    let d = dir();
    let fifo = d.path().join("pipe.obj");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
    assert!(made.success());
    assert!(
        std::fs::metadata(&fifo)
            .expect("meta")
            .file_type()
            .is_fifo()
    );
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            std::fs::write(&fifo, CUBE).expect("write fifo");
        })
    };
    let o = run(&["info", "--json", s(&fifo)]);
    writer.join().expect("writer");
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["vertices"], 8);
    assert_eq!(v["faces"], 6);
}

#[test]
fn output_symlink_is_written_through_and_kept() {
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    std::fs::create_dir(d.path().join("real")).expect("mkdir");
    let target = d.path().join("real/target.obj");
    std::fs::write(&target, "old").expect("old target");
    let link = d.path().join("link.obj");
    std::os::unix::fs::symlink("real/target.obj", &link).expect("symlink");
    let o = run(&["convert", s(&input), s(&link)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .expect("link")
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(&target).expect("target"), TRIANGLE);
    assert!(temporaries(&d.path().join("real")).is_empty());
    assert!(temporaries(d.path()).is_empty());
    // A dangling link creates its target, as `echo > link` does.
    let dangling = d.path().join("dangling.ply");
    std::os::unix::fs::symlink("real/new.ply", &dangling).expect("symlink");
    let o = run(&["convert", s(&input), s(&dangling)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    assert!(
        std::fs::symlink_metadata(&dangling)
            .expect("link")
            .file_type()
            .is_symlink()
    );
    assert!(d.path().join("real/new.ply").is_file());
}

#[test]
fn output_to_a_device_is_written_in_place_and_a_full_disk_is_exit_3() {
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    let full = d.path().join("full.obj");
    std::os::unix::fs::symlink("/dev/full", &full).expect("symlink");
    let o = run(&["convert", s(&input), s(&full)]);
    assert_exit_3(&o, "No space left");
    let null = d.path().join("null.off");
    std::os::unix::fs::symlink("/dev/null", &null).expect("symlink");
    let o = run(&["convert", s(&input), s(&null)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    // The devices are still devices, and nothing was left in /dev.
    for dev in ["/dev/null", "/dev/full"] {
        assert!(
            std::fs::metadata(dev)
                .expect(dev)
                .file_type()
                .is_char_device()
        );
    }
    assert!(temporaries(Path::new("/dev")).is_empty());
}

#[test]
fn unwritable_output_leaves_no_partial_or_temporary_file() {
    let d = dir();
    let input = write(d.path(), "t.obj", TRIANGLE);
    let out = d.path().join("missing-folder/out.obj");
    let o = run(&["convert", s(&input), s(&out)]);
    assert_exit_3(&o, "out.obj");
    assert!(!out.exists());
    assert!(temporaries(d.path()).is_empty());
}

/// SIGTERM and SIGINT during the write phase of a long `subdivide`: the temporary file is
/// removed, no output appears, and the process ends as the signal does by default.
#[test]
fn sigterm_and_sigint_during_subdivide_leave_no_temporary_file() {
    for (signal, name) in [(15, "TERM"), (2, "INT")] {
        let d = dir();
        let input = write(d.path(), "cube.obj", CUBE);
        let out = d.path().join("big.obj");
        let mut child = krpa()
            .args(["subdivide", "--scheme", "catmull-clark", "--levels", "8"])
            .arg(&input)
            .arg("-o")
            .arg(&out)
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn krpa");
        let tmp = d.path().join(format!(".big.obj.{}.tmp", child.id()));
        let start = Instant::now();
        let mut seen = false;
        while start.elapsed() < Duration::from_secs(120) {
            if tmp.exists() {
                seen = true;
                break;
            }
            if child.try_wait().expect("try_wait").is_some() {
                break;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        assert!(
            seen,
            "SIG{name}: the write phase was not seen (finished too fast?)"
        );
        let killed = Command::new("kill")
            .arg(format!("-{name}"))
            .arg(child.id().to_string())
            .status()
            .expect("kill");
        assert!(killed.success());
        let status = child.wait().expect("wait");
        assert_eq!(status.signal(), Some(signal), "SIG{name}: {status:?}");
        assert!(!tmp.exists(), "SIG{name} left {}", tmp.display());
        assert!(temporaries(d.path()).is_empty(), "SIG{name}");
        assert!(!out.exists(), "SIG{name} left a partial output");
    }
}

#[test]
fn subdivide_to_a_full_disk_is_exit_3_and_leaves_nothing() {
    let d = dir();
    let input = write(d.path(), "cube.obj", CUBE);
    let full = d.path().join("out.ply");
    std::os::unix::fs::symlink("/dev/full", &full).expect("symlink");
    let o = run(&[
        "subdivide",
        "--scheme",
        "catmull-clark",
        "--levels",
        "3",
        s(&input),
        "-o",
        s(&full),
    ]);
    assert_exit_3(&o, "No space left");
    assert!(temporaries(d.path()).is_empty());
}

/// Issue 12: `krpa info` of a 1.6 MB file with one vertex shared by 40k separate triangles
/// took 11.5 s (the builder's vertex splitting was quadratic); it is linear now.
#[test]
fn info_of_a_bowtie_vertex_with_40k_fans() {
    let d = dir();
    let mut text = String::from("v 0 0 0\n");
    let n = 40_000;
    for i in 0..n {
        text.push_str(&format!("v {i} 1 0\nv {i} 0 1\n"));
    }
    for i in 0..n {
        text.push_str(&format!("f 1 {} {}\n", 2 * i + 2, 2 * i + 3));
    }
    let input = write(d.path(), "bowtie.obj", &text);
    let o = run(&["info", "--json", s(&input)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", stderr_lines(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["non_manifold_vertices"], 1);
    assert_eq!(v["components"], n);
    assert_eq!(v["faces"], n);
}
