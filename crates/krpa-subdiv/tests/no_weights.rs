//! No subdivision weight is written in krpa-subdiv: every weight comes from the scheme's
//! masks in krpa-scheme (issue 13), so that a scheme's rules live in one place and a fast
//! path cannot silently keep an old weight. This test reads the crate's own sources (not
//! test data) and fails on any code line holding a literal weight of the built schemes.
//! Parameter-domain arithmetic that happens to use such a number (the halving of a unit
//! square into quadrants, dyadic rescaling of (u, v)) is exempt only where its line says so
//! in a `// not a weight: REASON` comment at its end or on the line before it (rustfmt
//! moves long trailing comments there).

use std::path::Path;

/// Literal weights of the bilinear, Catmull-Clark, Loop, sqrt(3), Doo-Sabin, butterfly,
/// mid-edge and Kobbelt rules, as decimals and as fractions.
const WEIGHTS: [&str; 16] = [
    "0.75",
    "0.125",
    "0.375",
    "0.0625",
    "0.5625",
    "0.25",
    "0.5",
    "0.625",
    "3.0 / 8.0",
    "1.0 / 8.0",
    "5.0 / 8.0",
    "/ 16.0",
    "/ 27.0",
    "/ 9.0",
    "2.0 *",
    "/ 36.0",
];

fn code_lines(path: &Path, out: &mut Vec<(String, usize, String)>) {
    for entry in std::fs::read_dir(path).expect("src directory") {
        let p = entry.expect("entry").path();
        if p.is_dir() {
            code_lines(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&p).expect("source");
            let mut exempt_next = false;
            for (i, line) in text.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                let marked = line.contains("// not a weight: ");
                let exempt = marked || exempt_next;
                exempt_next = marked && code.trim().is_empty();
                if exempt {
                    continue;
                }
                out.push((p.display().to_string(), i + 1, code.to_string()));
            }
        }
    }
}

#[test]
fn no_weight_is_written_in_krpa_subdiv() {
    let mut lines = Vec::new();
    code_lines(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut lines,
    );
    assert!(lines.len() > 1000, "sources not found");
    let mut found = Vec::new();
    let mut in_tests = false;
    for (file, n, code) in &lines {
        // The unit tests of a module may write weights to check the engine against.
        if code.contains("#[cfg(test)]") {
            in_tests = true;
        }
        if *n == 1 {
            in_tests = false;
        }
        if in_tests {
            continue;
        }
        for w in WEIGHTS {
            if code.contains(w) {
                found.push(format!("{file}:{n}: {w}: {}", code.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "weights in krpa-subdiv:\n{}",
        found.join("\n")
    );
}
