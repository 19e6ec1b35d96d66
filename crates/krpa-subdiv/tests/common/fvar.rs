//! Face-varying helpers shared by the face-varying tests: OBJ UVs, mode and option
//! conversions, random seamed channels.

use super::shape_and_scheme;
use ffi_ref::fvar::FVarMode;
use ffi_ref::{OsdOptions, Scheme};
use krpa_scheme::FVarLinearInterpolation as Mode;
use krpa_testkit::{MeshSoup, data};
use proptest::prelude::*;

/// `vt` values and the `v/vt` index of every face-vertex of an OBJ file, in face order, or
/// `None` when the file has no texture coordinates on every face-vertex.
pub fn obj_uvs(text: &str) -> Option<(Vec<[f64; 2]>, Vec<u32>)> {
    let mut vt = Vec::new();
    let mut idx = Vec::new();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("vt") => {
                let u: f64 = w.next()?.parse().ok()?;
                let v: f64 = w.next()?.parse().ok()?;
                vt.push([u, v]);
            }
            Some("f") => {
                for corner in w {
                    let t = corner.split('/').nth(1)?;
                    let i: i64 = t.parse().ok()?;
                    let i = if i < 0 { vt.len() as i64 + i } else { i - 1 };
                    idx.push(u32::try_from(i).ok()?);
                }
            }
            _ => {}
        }
    }
    (!vt.is_empty()).then_some((vt, idx))
}

pub fn osd_mode(m: Mode) -> FVarMode {
    match m {
        Mode::None => FVarMode::None,
        Mode::CornersOnly => FVarMode::CornersOnly,
        Mode::CornersPlus1 => FVarMode::CornersPlus1,
        Mode::CornersPlus2 => FVarMode::CornersPlus2,
        Mode::Boundaries => FVarMode::Boundaries,
        Mode::All => FVarMode::All,
    }
}

pub fn own_options(s: &data::Shape) -> OsdOptions {
    let mut o = OsdOptions::new(
        s.scheme.unwrap_or(Scheme::CatmullClark),
        s.boundary_or_default(),
    );
    if let Some(c) = s.creasing {
        o = o.with_creasing(c);
    }
    if let Some(t) = s.triangles {
        o = o.with_triangles(t);
    }
    o
}

pub fn diagonal(uv: &[[f64; 2]]) -> f64 {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in uv {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2))
        .sqrt()
        .max(1.0)
}

/// A channel with seams along `cuts`: the corners of a vertex are one value unless a cut
/// edge separates them (union of corners across every uncut edge), each value a
/// pseudo-random UV from `seed`.
pub fn seamed_channel(
    soup: &MeshSoup,
    cuts: &[(u32, u32)],
    seed: u64,
) -> (Vec<[f64; 2]>, Vec<u32>) {
    use std::collections::HashMap;
    let n = soup.face_indices.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let key = |a: u32, b: u32, v: u32| (a.min(b), a.max(b), v);
    let mut at: HashMap<(u32, u32, u32), Vec<usize>> = HashMap::new();
    let mut start = 0;
    for &size in &soup.face_sizes {
        let size = size as usize;
        for k in 0..size {
            let v = soup.face_indices[start + k];
            let next = soup.face_indices[start + (k + 1) % size];
            let prev = soup.face_indices[start + (k + size - 1) % size];
            at.entry(key(v, next, v)).or_default().push(start + k);
            at.entry(key(prev, v, v)).or_default().push(start + k);
        }
        start += size;
    }
    for ((a, b, _), corners) in &at {
        if cuts.contains(&(*a, *b)) || cuts.contains(&(*b, *a)) {
            continue;
        }
        for w in corners.windows(2) {
            let (x, y) = (find(&mut parent, w[0]), find(&mut parent, w[1]));
            parent[x] = y;
        }
    }
    // Corners of different vertices are never one value.
    let mut ids: HashMap<usize, u32> = HashMap::new();
    let mut idx = Vec::with_capacity(n);
    for c in 0..n {
        let root = find(&mut parent, c);
        let next = ids.len() as u32;
        idx.push(*ids.entry(root).or_insert(next));
    }
    let mut x = seed | 1;
    let mut rand = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let uv = (0..ids.len()).map(|_| [rand(), rand()]).collect();
    (uv, idx)
}

pub fn seamed_mesh() -> impl Strategy<Value = (MeshSoup, Scheme, Vec<(u32, u32)>, u64)> {
    shape_and_scheme(true).prop_flat_map(|(soup, k)| {
        let edges = soup.edges();
        let ne = edges.len();
        let nv = soup.num_vertices();
        (
            proptest::collection::vec((0..ne.max(1), 0.0f32..=10.0), 0..=ne.min(8)),
            proptest::collection::vec((0..nv.max(1), 0.0f32..=10.0), 0..=nv.min(3)),
            proptest::collection::vec(0..ne.max(1), 0..=ne.min(16)),
            any::<u64>(),
        )
            .prop_map(move |(es, vs, cuts, seed)| {
                let mut s = soup.clone();
                if ne > 0 {
                    s.creases = es
                        .iter()
                        .map(|&(i, x)| (edges[i].0, edges[i].1, x))
                        .collect();
                }
                s.corners = vs.iter().map(|&(i, x)| (i as u32, x)).collect();
                let cuts = cuts.iter().filter(|_| ne > 0).map(|&i| edges[i]).collect();
                (s, k, cuts, seed)
            })
    })
}
