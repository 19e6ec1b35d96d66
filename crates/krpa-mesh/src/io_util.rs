//! Files: reading under a size limit, writing through a temporary sibling and a rename,
//! removing the temporary files of writes cut short by a signal, and the buffered text
//! output the OBJ, OFF and ASCII PLY writers share.
//!
//! * [`read_file_limited`] reads a regular file or a pipe (FIFO) whose size is at most a
//!   limit, checked before reading for regular files and while reading for pipes; devices,
//!   sockets and directories are refused (a symlink to `/dev/zero` is a typed error, not a
//!   read until memory runs out).
//! * [`write_atomically`] streams a file into `.NAME.PID.tmp` next to its target, syncs it
//!   and renames it over the target, so that a failed write leaves the target untouched and
//!   no partial file. A symlink is written through: the target of the link is replaced and
//!   the link stays (as editors and `sed --follow-symlinks` do); a dangling link is an
//!   error. An existing output that is not a regular file (`/dev/null`, `/dev/full`, a
//!   FIFO) is written in place, without a temporary file.
//! * [`remove_temporary_files`]: every temporary file being written is registered; a signal
//!   handler (the `krpa` command installs one for SIGINT, SIGTERM and SIGHUP) calls this to
//!   remove them before the process ends, and no new one can be created afterwards. SIGKILL
//!   cannot be caught: a process killed by it leaves its `.NAME.PID.tmp` file (never a
//!   partial target).

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::error::MeshError;
use crate::obj::WriteError;

/// How the text writers (OBJ, OFF, ASCII PLY) print floating-point numbers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// The shortest decimal that reads back as the same `f64` (at most 17 significant
    /// digits; Schubfach-style shortest round trip by the `zmij` crate): bit-exact.
    #[default]
    Shortest,
    /// The shortest decimal that reads back as the same `f32` (at most 9 significant
    /// digits): exact for data that were `f32` (scanners, GPU buffers), and for `f64` data
    /// a relative error of at most 2^-24 (the rounding to `f32`), in about half the bytes.
    /// Values outside `f32`'s range (overflowing to infinity or underflowing to zero) are
    /// written as [`Shortest`](Self::Shortest) does.
    F32,
}

/// The temporary files being written, and whether a signal has closed the registry.
struct Pending {
    closed: bool,
    paths: Vec<PathBuf>,
}

static PENDING: Mutex<Pending> = Mutex::new(Pending {
    closed: false,
    paths: Vec::new(),
});

fn pending() -> std::sync::MutexGuard<'static, Pending> {
    // A panic while holding the lock leaves the list itself intact.
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes every temporary file that [`write_atomically`] (and so every `write_*_file`
/// function of this crate) is writing, and refuses new ones from then on: meant for a
/// signal handler that ends the process next. Returns how many files were removed.
///
/// ```
/// // Nothing is being written here.
/// assert_eq!(krpa_mesh::remove_temporary_files(), 0);
/// ```
pub fn remove_temporary_files() -> usize {
    let mut p = pending();
    p.closed = true;
    let mut n = 0;
    for path in p.paths.drain(..) {
        if std::fs::remove_file(&path).is_ok() {
            n += 1;
        }
    }
    n
}

/// The file that writing `path` replaces: `path` itself, or the final target of a chain
/// of symlinks (relative targets resolved against the link's folder; the target need not
/// exist yet, as `echo > link` creates it).
fn resolve_output(path: &Path) -> Result<PathBuf, MeshError> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&p).map_err(|e| MeshError::io(path, &e))?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(MeshError::io(
        path,
        &std::io::Error::other("too many levels of symbolic links"),
    ))
}

/// Streams a file to `path` through a temporary sibling: `body` writes into a buffered
/// writer, then the file is synced and renamed over `path` (see the module docs for
/// symlinks, devices and signals). On any error the temporary file is removed and `path`
/// is left as it was.
///
/// # Errors
/// [`MeshError::Io`] naming the path (cannot create, write, sync or rename; a dangling
/// symlink; a directory), or the error `body` returns.
///
/// ```
/// use std::io::Write;
/// let path = std::env::temp_dir().join("krpa_mesh_doc_write_atomically.txt");
/// krpa_mesh::write_atomically(&path, |w| w.write_all(b"hello"))?;
/// assert_eq!(std::fs::read(&path).unwrap(), b"hello");
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_atomically(
    path: &Path,
    body: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), MeshError> {
    write_atomically_inner(path, |w| body(w).map_err(WriteError::Io))
}

pub(crate) fn write_atomically_inner(
    path: &Path,
    body: impl FnOnce(&mut dyn Write) -> Result<(), WriteError>,
) -> Result<(), MeshError> {
    let target = resolve_output(path)?;
    let map = |e: WriteError| match e {
        WriteError::Io(e) => MeshError::io(path, &e),
        WriteError::Mesh(m) => m,
    };
    if let Ok(m) = std::fs::metadata(&target) {
        if m.is_dir() {
            return Err(MeshError::io(
                path,
                &std::io::Error::other("is a directory"),
            ));
        }
        if !m.is_file() {
            // A device or a FIFO: write into it; there is nothing to replace.
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(|e| MeshError::io(path, &e))?;
            body(&mut f).map_err(map)?;
            return f.flush().map_err(|e| MeshError::io(path, &e));
        }
    }
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "mesh".to_string());
    let tmp = target.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let mut f = {
        let mut p = pending();
        if p.closed {
            return Err(MeshError::io(
                path,
                &std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted by a signal"),
            ));
        }
        let f = File::create(&tmp).map_err(|e| MeshError::io(&tmp, &e))?;
        p.paths.push(tmp.clone());
        f
    };
    let unregister = |remove: bool| {
        let mut p = pending();
        if let Some(i) = p.paths.iter().position(|q| *q == tmp) {
            p.paths.swap_remove(i);
            if remove {
                let _ = std::fs::remove_file(&tmp);
            }
        }
    };
    let written = body(&mut f)
        .map_err(map)
        .and_then(|()| f.sync_all().map_err(|e| MeshError::io(path, &e)));
    drop(f);
    if let Err(e) = written {
        unregister(true);
        return Err(e);
    }
    // Rename while holding the registry, so that a signal handler either removes the
    // temporary file or finds it renamed, never a half-renamed state.
    let mut p = pending();
    let Some(i) = p.paths.iter().position(|q| *q == tmp) else {
        // Removed by a signal handler meanwhile.
        return Err(MeshError::io(
            path,
            &std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted by a signal"),
        ));
    };
    p.paths.swap_remove(i);
    let renamed = std::fs::rename(&tmp, &target);
    if let Err(e) = renamed {
        let _ = std::fs::remove_file(&tmp);
        return Err(MeshError::io(path, &e));
    }
    Ok(())
}

/// Reads a whole file of at most `limit` bytes: a regular file (its size checked before
/// anything is read) or a pipe (read until more than `limit` bytes arrive). A symlink is
/// followed.
///
/// # Errors
/// [`MeshError::TooLarge`] past the limit, [`MeshError::NotAFile`] for a directory, a
/// device or a socket, [`MeshError::Io`] when the file cannot be opened or read.
///
/// ```
/// use krpa_mesh::{MeshError, read_file_limited};
/// let path = std::env::temp_dir().join("krpa_mesh_doc_read_limited.txt");
/// std::fs::write(&path, b"0123456789").unwrap();
/// assert_eq!(read_file_limited(&path, 10)?.len(), 10);
/// assert!(matches!(read_file_limited(&path, 9), Err(MeshError::TooLarge { size: 10, limit: 9, .. })));
/// assert!(matches!(read_file_limited("/dev/zero", 1 << 20), Err(MeshError::NotAFile { .. })));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), MeshError>(())
/// ```
pub fn read_file_limited(path: impl AsRef<Path>, limit: u64) -> Result<Vec<u8>, MeshError> {
    let path = path.as_ref();
    let f = open_limited(path, limit)?;
    let (f, size) = f;
    let mut bytes = Vec::new();
    if let Some(size) = size {
        bytes
            .try_reserve_exact(usize::try_from(size).unwrap_or(usize::MAX))
            .map_err(|_| MeshError::TooLarge {
                path: path.display().to_string(),
                size,
                limit,
            })?;
    }
    f.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| MeshError::io(path, &e))?;
    if bytes.len() as u64 > limit {
        return Err(MeshError::TooLarge {
            path: path.display().to_string(),
            size: bytes.len() as u64,
            limit,
        });
    }
    Ok(bytes)
}

/// Opens `path` for reading after the checks of [`read_file_limited`]; returns the file
/// and its size when it is a regular file.
pub(crate) fn open_limited(path: &Path, limit: u64) -> Result<(File, Option<u64>), MeshError> {
    let f = File::open(path).map_err(|e| MeshError::io(path, &e))?;
    let m = f.metadata().map_err(|e| MeshError::io(path, &e))?;
    let ft = m.file_type();
    if m.is_file() {
        if m.len() > limit {
            return Err(MeshError::TooLarge {
                path: path.display().to_string(),
                size: m.len(),
                limit,
            });
        }
        return Ok((f, Some(m.len())));
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return Ok((f, None));
        }
    }
    let kind = if ft.is_dir() {
        "a directory"
    } else {
        "not a regular file or a pipe (a device or a socket)"
    };
    Err(MeshError::NotAFile {
        path: path.display().to_string(),
        kind,
    })
}

/// A buffered text sink with fast number formatting: bytes are gathered into a buffer of
/// 256 KiB and handed to the writer in large blocks. Floats use `zmij`'s shortest round
/// trip (integral values without `.0`, as Rust's `Display` prints them), integers `itoa`.
pub(crate) struct TextOut<W: Write> {
    w: W,
    buf: Vec<u8>,
    precision: Precision,
    f: zmij::Buffer,
    i: itoa::Buffer,
}

const CHUNK: usize = 1 << 18;

/// Appends a formatted float, without the `.0` of integral values.
#[inline]
fn push_number(buf: &mut Vec<u8>, s: &[u8]) {
    let s = match s {
        [head @ .., b'.', b'0'] => head,
        _ => s,
    };
    buf.extend_from_slice(s);
}

impl<W: Write> TextOut<W> {
    pub(crate) fn new(w: W, precision: Precision) -> Self {
        TextOut {
            w,
            buf: Vec::with_capacity(CHUNK + 256),
            precision,
            f: zmij::Buffer::new(),
            i: itoa::Buffer::new(),
        }
    }

    #[inline]
    fn spill(&mut self) -> std::io::Result<()> {
        if self.buf.len() >= CHUNK {
            self.w.write_all(&self.buf)?;
            self.buf.clear();
        }
        Ok(())
    }

    /// One byte, without handing a full buffer on (the next line end does).
    #[inline]
    pub(crate) fn push(&mut self, b: u8) {
        self.buf.push(b);
    }

    /// Raw bytes.
    #[inline]
    pub(crate) fn bytes(&mut self, b: &[u8]) -> std::io::Result<()> {
        self.buf.extend_from_slice(b);
        self.spill()
    }

    /// A float (finite: the mesh types hold finite coordinates; non-finite values print as
    /// `NaN`, `inf`, `-inf`).
    #[inline]
    pub(crate) fn float(&mut self, x: f64) -> std::io::Result<()> {
        match self.precision {
            Precision::Shortest => self.float_shortest(x),
            Precision::F32 => {
                let y = x as f32;
                if y.is_finite() && (y != 0.0 || x == 0.0) {
                    let s = self.f.format_finite(y).as_bytes();
                    push_number(&mut self.buf, s);
                    Ok(())
                } else {
                    // Out of f32's range: the f64, shortest.
                    self.float_shortest(x)
                }
            }
        }
    }

    /// A float with [`Precision::Shortest`] whatever the writer's precision.
    #[inline]
    pub(crate) fn float_shortest(&mut self, x: f64) -> std::io::Result<()> {
        let s = if x.is_finite() {
            self.f.format_finite(x)
        } else {
            self.f.format(x)
        };
        push_number(&mut self.buf, s.as_bytes());
        Ok(())
    }

    /// An unsigned integer.
    #[inline]
    pub(crate) fn uint(&mut self, x: u64) -> std::io::Result<()> {
        self.buf.extend_from_slice(self.i.format(x).as_bytes());
        Ok(())
    }

    /// A signed integer.
    #[inline]
    pub(crate) fn int(&mut self, x: i64) -> std::io::Result<()> {
        self.buf.extend_from_slice(self.i.format(x).as_bytes());
        Ok(())
    }

    /// `sep` then each float.
    #[inline]
    pub(crate) fn floats(&mut self, xs: &[f64]) -> std::io::Result<()> {
        for &x in xs {
            self.buf.push(b' ');
            self.float(x)?;
        }
        Ok(())
    }

    /// Ends a line (and hands a full buffer to the writer).
    #[inline]
    pub(crate) fn newline(&mut self) -> std::io::Result<()> {
        self.buf.push(b'\n');
        self.spill()
    }

    /// Hands everything to the writer and flushes it.
    pub(crate) fn finish(mut self) -> std::io::Result<W> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        self.w.flush()?;
        Ok(self.w)
    }
}
