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

/// Number formatting into a byte buffer, with no writer: floats by `zmij`'s shortest round
/// trip (integral values without `.0`, as Rust's `Display` prints them), integers by `itoa`.
/// One per chunk of lines when lines are formatted on several threads.
pub(crate) struct Fmt {
    pub(crate) buf: Vec<u8>,
    precision: Precision,
    f: zmij::Buffer,
    i: itoa::Buffer,
}

/// Appends a formatted float, without the `.0` of integral values.
#[inline]
fn push_number(buf: &mut Vec<u8>, s: &[u8]) {
    let s = match s {
        [head @ .., b'.', b'0'] => head,
        _ => s,
    };
    buf.extend_from_slice(s);
}

impl Fmt {
    pub(crate) fn new(precision: Precision, capacity: usize) -> Fmt {
        Fmt {
            buf: Vec::with_capacity(capacity),
            precision,
            f: zmij::Buffer::new(),
            i: itoa::Buffer::new(),
        }
    }

    /// One byte.
    #[inline]
    pub(crate) fn push(&mut self, b: u8) {
        self.buf.push(b);
    }

    /// Raw bytes.
    #[inline]
    pub(crate) fn bytes(&mut self, b: &[u8]) {
        self.buf.extend_from_slice(b);
    }

    /// A float at the buffer's precision (finite: the mesh types hold finite coordinates;
    /// non-finite values print as `NaN`, `inf`, `-inf`).
    #[inline]
    pub(crate) fn float(&mut self, x: f64) {
        match self.precision {
            Precision::Shortest => self.float_shortest(x),
            Precision::F32 => {
                let y = x as f32;
                if y.is_finite() && (y != 0.0 || x == 0.0) {
                    let s = self.f.format_finite(y).as_bytes();
                    push_number(&mut self.buf, s);
                } else {
                    // Out of f32's range: the f64, shortest.
                    self.float_shortest(x)
                }
            }
        }
    }

    /// A float with [`Precision::Shortest`] whatever the buffer's precision.
    #[inline]
    pub(crate) fn float_shortest(&mut self, x: f64) {
        let s = if x.is_finite() {
            self.f.format_finite(x)
        } else {
            self.f.format(x)
        };
        push_number(&mut self.buf, s.as_bytes());
    }

    /// An unsigned integer.
    #[inline]
    pub(crate) fn uint(&mut self, x: u64) {
        self.buf.extend_from_slice(self.i.format(x).as_bytes());
    }

    /// A signed integer.
    #[inline]
    pub(crate) fn int(&mut self, x: i64) {
        self.buf.extend_from_slice(self.i.format(x).as_bytes());
    }

    /// A space before each float.
    #[inline]
    pub(crate) fn floats(&mut self, xs: &[f64]) {
        for &x in xs {
            self.buf.push(b' ');
            self.float(x);
        }
    }
}

/// How [`TextOut::chunked`] cuts a run of lines: `seq` items per block when one thread
/// formats (into the writer's own 256 KiB buffer), `par` items per chunk when several do
/// (each chunk in a buffer of its own; two waves of one chunk per thread in flight).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Chunking {
    pub(crate) seq: usize,
    pub(crate) par: usize,
}

impl Chunking {
    /// 4096 items (about 240 KiB of vertex lines) per block, 32768 (about 2 MB) per chunk.
    pub(crate) const DEFAULT: Chunking = Chunking {
        seq: 1 << 12, // not a weight: a block of lines
        par: 1 << 15, // not a weight: a chunk of lines
    };
}

/// A buffered text sink with fast number formatting: bytes are gathered into a buffer of
/// 256 KiB and handed to the writer in large blocks; long runs of lines go through
/// [`chunked`](Self::chunked), on the rayon pool with the `rayon` feature.
pub(crate) struct TextOut<W: Write> {
    w: W,
    t: Fmt,
    chunking: Chunking,
}

const CHUNK: usize = 1 << 18;

impl<W: Write> TextOut<W> {
    pub(crate) fn new(w: W, precision: Precision) -> Self {
        Self::with_chunking(w, precision, Chunking::DEFAULT)
    }

    pub(crate) fn with_chunking(w: W, precision: Precision, chunking: Chunking) -> Self {
        TextOut {
            w,
            t: Fmt::new(precision, CHUNK + 256),
            chunking: Chunking {
                seq: chunking.seq.max(1),
                par: chunking.par.max(1),
            },
        }
    }

    #[inline]
    fn spill(&mut self) -> std::io::Result<()> {
        if self.t.buf.len() >= CHUNK {
            self.w.write_all(&self.t.buf)?;
            self.t.buf.clear();
        }
        Ok(())
    }

    /// How long runs of lines are cut.
    pub(crate) fn chunking(&self) -> Chunking {
        self.chunking
    }

    /// One byte, without handing a full buffer on (the next line end does).
    #[inline]
    pub(crate) fn push(&mut self, b: u8) {
        self.t.push(b);
    }

    /// Raw bytes.
    #[inline]
    pub(crate) fn bytes(&mut self, b: &[u8]) -> std::io::Result<()> {
        self.t.bytes(b);
        self.spill()
    }

    /// A float (see [`Fmt::float`]).
    #[inline]
    pub(crate) fn float(&mut self, x: f64) -> std::io::Result<()> {
        self.t.float(x);
        Ok(())
    }

    /// A float with [`Precision::Shortest`] whatever the writer's precision.
    #[inline]
    pub(crate) fn float_shortest(&mut self, x: f64) -> std::io::Result<()> {
        self.t.float_shortest(x);
        Ok(())
    }

    /// An unsigned integer.
    #[inline]
    pub(crate) fn uint(&mut self, x: u64) -> std::io::Result<()> {
        self.t.uint(x);
        Ok(())
    }

    /// A signed integer.
    #[inline]
    pub(crate) fn int(&mut self, x: i64) -> std::io::Result<()> {
        self.t.int(x);
        Ok(())
    }

    /// A space before each float.
    #[inline]
    pub(crate) fn floats(&mut self, xs: &[f64]) -> std::io::Result<()> {
        self.t.floats(xs);
        Ok(())
    }

    /// Ends a line (and hands a full buffer to the writer).
    #[inline]
    pub(crate) fn newline(&mut self) -> std::io::Result<()> {
        self.t.push(b'\n');
        self.spill()
    }

    /// Writes the lines of items `0..n`: `lines(fmt, range)` appends the text of the items
    /// of `range` to `fmt`, the same bytes whatever the range's bounds (each item's text
    /// depends on the item and the data only). With the `rayon` feature and more than one
    /// thread in the current pool, chunks of [`Chunking::par`] items are formatted on the
    /// pool into reusable buffers, one chunk per thread in a wave, while the previous wave
    /// is written in order by the calling thread (so at most two waves are in memory);
    /// otherwise blocks of [`Chunking::seq`] items go through the writer's own buffer. Both
    /// give the same bytes in the same order.
    pub(crate) fn chunked<F>(&mut self, n: usize, lines: F) -> std::io::Result<()>
    where
        F: Fn(&mut Fmt, std::ops::Range<usize>) + Sync,
    {
        #[cfg(feature = "rayon")]
        if rayon::current_num_threads() > 1 && n > self.chunking.par {
            self.w.write_all(&self.t.buf)?;
            self.t.buf.clear();
            return chunked_parallel(&mut self.w, n, self.chunking.par, self.t.precision, &lines);
        }
        let mut at = 0;
        while at < n {
            let end = n.min(at + self.chunking.seq);
            lines(&mut self.t, at..end);
            at = end;
            self.spill()?;
        }
        Ok(())
    }

    /// Hands everything to the writer and flushes it.
    pub(crate) fn finish(mut self) -> std::io::Result<W> {
        self.w.write_all(&self.t.buf)?;
        self.t.buf.clear();
        self.w.flush()?;
        Ok(self.w)
    }
}

/// [`TextOut::chunked`] on the rayon pool: waves of one chunk per thread formatted by
/// spawned tasks while the calling thread writes the wave before, in order (in a pool of
/// one thread the caller formats the tasks itself after writing: the same bytes).
#[cfg(feature = "rayon")]
fn chunked_parallel<W, F>(
    w: &mut W,
    n: usize,
    len: usize,
    precision: Precision,
    lines: &F,
) -> std::io::Result<()>
where
    W: Write,
    F: Fn(&mut Fmt, std::ops::Range<usize>) + Sync,
{
    let chunks = n.div_ceil(len);
    let wave = rayon::current_num_threads().max(2);
    let new_wave = || -> Vec<Fmt> { (0..wave).map(|_| Fmt::new(precision, 0)).collect() };
    let (mut ready, mut next) = (new_wave(), new_wave());
    rayon::in_place_scope(|s| spawn_wave(s, &mut ready, 0, chunks, n, len, lines));
    // `ready` holds the chunks first..first + wave (those below `chunks`), formatted.
    let mut first = 0;
    loop {
        let next_first = first + wave;
        let written = rayon::in_place_scope(|s| {
            spawn_wave(s, &mut next, next_first, chunks, n, len, lines);
            ready
                .iter()
                .take(chunks.saturating_sub(first))
                .try_for_each(|b| w.write_all(&b.buf))
        });
        written?;
        if next_first >= chunks {
            return Ok(());
        }
        std::mem::swap(&mut ready, &mut next);
        first = next_first;
    }
}

/// Spawns the formatting of chunks `first..` into `bufs`, one task per buffer (none past
/// the last chunk).
#[cfg(feature = "rayon")]
fn spawn_wave<'s, F>(
    s: &rayon::Scope<'s>,
    bufs: &'s mut [Fmt],
    first: usize,
    chunks: usize,
    n: usize,
    len: usize,
    lines: &'s F,
) where
    F: Fn(&mut Fmt, std::ops::Range<usize>) + Sync,
{
    for (k, b) in bufs.iter_mut().enumerate() {
        let c = first + k;
        if c >= chunks {
            break;
        }
        let range = c * len..n.min((c + 1) * len);
        s.spawn(move |_| {
            b.buf.clear();
            lines(b, range);
        });
    }
}

#[cfg(test)]
mod tests {
    //! The chunked writers against one block of lines: the same bytes whatever the chunk
    //! sizes and the number of threads, on random meshes of odd sizes with every kind of
    //! line (UVs, normals, per-corner indices, groups, materials, smoothing, colours).

    use super::Chunking;
    use crate::formats::PlyEncoding;
    use crate::obj::{FaceAttributes, ObjData, WriteError};
    use crate::{Precision, obj, ply};

    /// xorshift64*: a fixed stream of numbers.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
        fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
        /// A finite float of any exponent, or a short decimal, or an integer.
        fn float(&mut self) -> f64 {
            match self.below(3) {
                0 => loop {
                    let x = f64::from_bits(self.next());
                    if x.is_finite() {
                        return x;
                    }
                },
                1 => (self.below(2001) as f64 - 1000.0) / 8.0,
                _ => (self.next() >> 11) as f64 / (1u64 << 53) as f64,
            }
        }
    }

    fn random_mesh(rng: &mut Rng, nv: usize, nf: usize, full: bool) -> ObjData {
        let mut d = ObjData {
            positions: (0..nv)
                .map(|_| [rng.float(), rng.float(), rng.float()])
                .collect(),
            ..Default::default()
        };
        if nv == 0 {
            return d;
        }
        for _ in 0..nf {
            let big = rng.below(50) == 0;
            let n = 3 + rng.below(if big { 300 } else { 4 }) as u32;
            d.face_sizes.push(n);
            for _ in 0..n {
                d.face_vertices.push(rng.below(nv as u64) as u32);
            }
        }
        if full {
            let corners = d.face_vertices.len();
            d.texcoords = (0..nv / 2 + 1)
                .map(|_| [rng.float(), rng.float()])
                .collect();
            d.normals = (0..nv / 3 + 1)
                .map(|_| [rng.float(), rng.float(), rng.float()])
                .collect();
            let nt = d.texcoords.len() as u64;
            let nn = d.normals.len() as u64;
            d.face_texcoords = Some((0..corners).map(|_| rng.below(nt) as u32).collect());
            if rng.below(2) == 0 {
                d.face_normals = Some((0..corners).map(|_| rng.below(nn) as u32).collect());
            }
            // Runs of equal values, so that statements appear only at some faces.
            let mut run = |k: u64, none: bool| -> Vec<Option<u32>> {
                let mut cur = None;
                (0..nf)
                    .map(|_| {
                        if rng.below(5) == 0 {
                            cur = if none && rng.below(4) == 0 {
                                None
                            } else {
                                Some(rng.below(k) as u32)
                            };
                        }
                        cur
                    })
                    .collect()
            };
            d.attributes = FaceAttributes {
                groups: vec!["a".into(), "b c".into(), "d".into()],
                objects: vec!["o1".into()],
                materials: vec!["red".into(), "blue".into()],
                material_libraries: vec!["m.mtl".into()],
                face_groups: run(3, true),
                face_objects: run(1, false),
                face_materials: run(2, true),
                face_smoothing: run(4, false).into_iter().map(|x| x.unwrap_or(0)).collect(),
            };
            d.vertex_colors = (0..nv)
                .map(|i| {
                    if i % 2 == 0 {
                        [0.5, 1.0, 0.0, 1.0]
                    } else {
                        [rng.below(256) as f32 / 255.0, 0.25, 1.0, 1.0]
                    }
                })
                .collect();
        }
        d
    }

    fn obj_bytes(d: &ObjData, p: Precision, c: Chunking) -> Vec<u8> {
        let mut out = Vec::new();
        match obj::write_obj_chunked(&mut out, d, p, c) {
            Ok(()) => out,
            Err(WriteError::Io(e)) => panic!("{e}"),
            Err(WriteError::Mesh(e)) => panic!("{e}"),
        }
    }

    fn ply_bytes(d: &ObjData, enc: PlyEncoding, c: Chunking) -> Vec<u8> {
        let mut out = Vec::new();
        match ply::write_ply_chunked(&mut out, d, enc, c) {
            Ok(()) => out,
            Err(WriteError::Io(e)) => panic!("{e}"),
            Err(WriteError::Mesh(e)) => panic!("{e}"),
        }
    }

    /// Runs `f` on a pool of `threads` threads (the calling thread without `rayon`).
    fn on_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
        #[cfg(feature = "rayon")]
        {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(f)
        }
        #[cfg(not(feature = "rayon"))]
        {
            let _ = threads;
            f()
        }
    }

    const WHOLE: Chunking = Chunking {
        seq: usize::MAX,
        par: usize::MAX,
    };

    #[test]
    fn chunked_writers_give_the_bytes_of_one_block() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let sizes = [
            (0, 0),
            (1, 0),
            (3, 1),
            (7, 5),
            (64, 65),
            (257, 131),
            (1000, 1001),
        ];
        let chunkings = [
            (1, 1),
            (2, 3),
            (3, 7),
            (7, 2),
            (64, 64),
            (5, 100),
            (4096, 32768),
        ];
        let mut cases = 0;
        for &(nv, nf) in &sizes {
            for full in [false, true] {
                let d = random_mesh(&mut rng, nv, nf, full);
                let obj_ref = on_pool(1, || obj_bytes(&d, Precision::Shortest, WHOLE));
                let obj32_ref = on_pool(1, || obj_bytes(&d, Precision::F32, WHOLE));
                let ply_ref: Vec<Vec<u8>> = [
                    PlyEncoding::Ascii,
                    PlyEncoding::BinaryLittleEndian,
                    PlyEncoding::BinaryBigEndian,
                ]
                .iter()
                .map(|&e| on_pool(1, || ply_bytes(&d, e, WHOLE)))
                .collect();
                // The reference reads back as the mesh (it is the writer of the OBJ tests).
                if nf > 0 {
                    let back = obj::parse_obj(std::str::from_utf8(&obj_ref).unwrap()).unwrap();
                    assert_eq!(back.positions, d.positions);
                    assert_eq!(back.face_texcoords, d.face_texcoords);
                    assert_eq!(back.attributes, d.attributes.compacted());
                }
                for &(seq, par) in &chunkings {
                    let c = Chunking { seq, par };
                    for threads in [1, 2, 3, 4] {
                        on_pool(threads, || {
                            let what = format!(
                                "{nv} vertices, {nf} faces, full {full}, chunks {seq}/{par}, {threads} threads"
                            );
                            assert!(
                                obj_bytes(&d, Precision::Shortest, c) == obj_ref,
                                "OBJ: {what}"
                            );
                            assert!(
                                obj_bytes(&d, Precision::F32, c) == obj32_ref,
                                "OBJ f32: {what}"
                            );
                            for (k, e) in [
                                PlyEncoding::Ascii,
                                PlyEncoding::BinaryLittleEndian,
                                PlyEncoding::BinaryBigEndian,
                            ]
                            .into_iter()
                            .enumerate()
                            {
                                assert!(ply_bytes(&d, e, c) == ply_ref[k], "PLY {e:?}: {what}");
                            }
                        });
                        cases += 1;
                    }
                }
            }
        }
        assert_eq!(cases, sizes.len() * 2 * chunkings.len() * 4);
    }
}
