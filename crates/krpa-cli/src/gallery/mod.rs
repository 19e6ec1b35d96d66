//! `krpa gallery`: the figures of the two lectures krpa implements, drawn from built-in
//! shapes, with an `index.html` of captions. Figures whose capability has not landed are
//! listed as pending, never faked.

mod curves;
mod implicit;
mod limit;
mod meshes;
mod surfaces;
mod triangles;
mod view3d;

use std::io::IsTerminal;
use std::path::Path;

use crate::CliError;
use crate::meshio::write_file;

/// A figure's file contents.
pub enum Output {
    /// SVG text.
    Svg(String),
    /// PNG bytes.
    Png(Vec<u8>),
    /// A figure with a sentence computed while drawing it, appended to its caption.
    Captioned(Box<Output>, String),
}

/// A built figure: file stem, title, caption and how to draw it.
pub struct Figure {
    /// File name without extension.
    pub stem: &'static str,
    /// Title.
    pub title: &'static str,
    /// What the picture shows.
    pub caption: &'static str,
    /// Draws it.
    pub draw: fn() -> Result<Output, String>,
}

/// A figure of the lectures that needs a layer krpa does not have yet.
pub struct Pending {
    /// Title.
    pub title: &'static str,
    /// What it waits for.
    pub needs: &'static str,
}

/// The gallery's cube, for unit tests elsewhere in the crate.
#[cfg(test)]
pub fn cube_for_tests() -> krpa_mesh::obj::ObjData {
    meshes::cube()
}

fn figures() -> Vec<Figure> {
    let mut f = curves::figures();
    f.extend(meshes::figures());
    f.extend(implicit::figures());
    f.extend(surfaces::figures());
    f.extend(limit::figures());
    f.extend(triangles::figures());
    f
}

fn pending() -> Vec<Pending> {
    vec![Pending {
        title: "Kobbelt's interpolatory scheme on the cube (extraordinary vertices)",
        needs: "krpa-subdiv (Kobbelt's rule at extraordinary vertices)",
    }]
}

fn index_html(done: &[(&Figure, String, String)], pending: &[Pending]) -> String {
    use krpa_render::svg::escape as esc;
    let mut s = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>krpa gallery</title>\n<style>\nbody { font-family: sans-serif; max-width: 1000px; margin: 2em auto; color: #222; }\nfigure { margin: 2em 0; }\nimg { max-width: 100%; border: 1px solid #ddd; }\nfigcaption { margin-top: .4em; }\n.pending { color: #777; }\n</style>\n</head>\n<body>\n<h1>krpa gallery</h1>\n<p>The figures of the lectures krpa implements, drawn by <code>krpa gallery</code> from built-in shapes.</p>\n",
    );
    for (f, file, extra) in done {
        let caption = if extra.is_empty() {
            f.caption.to_string()
        } else {
            format!("{} {extra}", f.caption)
        };
        s.push_str(&format!(
            "<figure id=\"{stem}\">\n<img src=\"{file}\" alt=\"{title}\">\n<figcaption><b>{title}.</b> {caption}</figcaption>\n</figure>\n",
            stem = f.stem,
            file = esc(file),
            title = esc(f.title),
            caption = esc(&caption),
        ));
    }
    s.push_str("<h2>Pending</h2>\n<p>These figures need layers of krpa that have not landed yet.</p>\n<ul class=\"pending\">\n");
    for p in pending {
        s.push_str(&format!(
            "<li>{} (needs {})</li>\n",
            esc(p.title),
            esc(p.needs)
        ));
    }
    s.push_str("</ul>\n</body>\n</html>\n");
    s
}

/// The file name, contents and computed caption sentence (possibly empty) of a figure.
fn file_of(stem: &str, output: Output) -> (String, Vec<u8>, String) {
    match output {
        Output::Svg(s) => (format!("{stem}.svg"), s.into_bytes(), String::new()),
        Output::Png(p) => (format!("{stem}.png"), p, String::new()),
        Output::Captioned(inner, sentence) => {
            let (file, bytes, _) = file_of(stem, *inner);
            (file, bytes, sentence)
        }
    }
}

/// Draws every figure into `out` and writes `index.html`.
pub fn gallery(out: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::BadInput(format!("cannot create {}: {e}", out.display())))?;
    let figs = figures();
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(figs.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}") {
            b.set_style(style);
        }
        b
    });
    let mut done = Vec::new();
    for f in &figs {
        if let Some(b) = &bar {
            b.set_message(f.stem);
        }
        let output =
            (f.draw)().map_err(|e| CliError::Internal(format!("figure {}: {e}", f.stem)))?;
        let (file, bytes, extra) = file_of(f.stem, output);
        write_file(&out.join(&file), &bytes)?;
        done.push((f, file, extra));
        if let Some(b) = &bar {
            b.inc(1);
        }
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    write_file(
        &out.join("index.html"),
        index_html(&done, &pending()).as_bytes(),
    )?;
    println!(
        "wrote {} figures and index.html to {} ({} pending)",
        done.len(),
        out.display(),
        pending().len()
    );
    Ok(())
}
