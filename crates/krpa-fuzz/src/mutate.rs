//! Byte-level mutations of real files, as proptest strategies (so that proptest shrinks a
//! failing input to the fewest, smallest mutations).

use proptest::collection::vec;
use proptest::prelude::*;

/// Tokens that reach the edges of number parsing, index arithmetic and the grammars of OBJ,
/// OFF and PLY.
const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-320",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "99999999999999999999999",
    "-2147483648",
    "65535",
    "65536",
    "255",
    "256",
    "\\",
    "#",
    "\n",
    "\r\n",
    " ",
    "/",
    "//",
    "f ",
    "v ",
    "t crease 2/1/0 0 1 ",
    "t corner 1/1/0 0 ",
    "t hole 0/0/0 ",
    "element vertex 4294967295\n",
    "element face 99999999\n",
    "property list uchar int vertex_indices\n",
    "property list uint int vertex_indices\n",
    "format binary_little_endian 1.0\n",
    "format binary_big_endian 1.0\n",
    "end_header\n",
    "\u{0}",
    "\u{ff}",
    "é",
];

/// One edit of a byte string. Positions are taken modulo the current length.
#[derive(Clone, Debug, PartialEq)]
pub enum Mutation {
    /// Flip bit `bit` of the byte at `pos`.
    Flip {
        /// Position.
        pos: usize,
        /// Bit, 0 to 7.
        bit: u8,
    },
    /// Overwrite the byte at `pos`.
    Set {
        /// Position.
        pos: usize,
        /// The new byte.
        byte: u8,
    },
    /// Insert `bytes` before `pos`.
    Insert {
        /// Position.
        pos: usize,
        /// What to insert.
        bytes: Vec<u8>,
    },
    /// Delete up to `len` bytes from `pos`.
    Delete {
        /// Position.
        pos: usize,
        /// How many.
        len: usize,
    },
    /// Copy `len` bytes from `from` to before `to`.
    Duplicate {
        /// Source position.
        from: usize,
        /// How many.
        len: usize,
        /// Destination position.
        to: usize,
    },
    /// Replace the run of number characters at or after `pos` with a token of [`TOKENS`].
    Token {
        /// Position.
        pos: usize,
        /// Index into the token list.
        token: usize,
    },
}

/// A strategy of single mutations.
pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        1 => (any::<usize>(), 0u8..8).prop_map(|(pos, bit)| Mutation::Flip { pos, bit }),
        1 => (any::<usize>(), any::<u8>()).prop_map(|(pos, byte)| Mutation::Set { pos, byte }),
        1 => (any::<usize>(), vec(any::<u8>(), 1..16))
            .prop_map(|(pos, bytes)| Mutation::Insert { pos, bytes }),
        1 => (any::<usize>(), 1usize..64).prop_map(|(pos, len)| Mutation::Delete { pos, len }),
        1 => (any::<usize>(), 1usize..256, any::<usize>())
            .prop_map(|(from, len, to)| Mutation::Duplicate { from, len, to }),
        3 => (any::<usize>(), 0..TOKENS.len()).prop_map(|(pos, token)| Mutation::Token { pos, token }),
    ]
}

/// `bytes` with `mutations` applied in order.
///
/// ```
/// use krpa_fuzz::mutate::{Mutation, apply};
/// let out = apply(b"v 1 2 3\n", &[Mutation::Token { pos: 2, token: 0 }]);
/// assert_eq!(out, b"v nan 2 3\n");
/// ```
pub fn apply(bytes: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut b = bytes.to_vec();
    for m in mutations {
        let n = b.len();
        match m {
            Mutation::Flip { pos, bit } if n > 0 => b[pos % n] ^= 1 << bit,
            Mutation::Set { pos, byte } if n > 0 => b[pos % n] = *byte,
            Mutation::Insert { pos, bytes } => {
                let at = pos % (n + 1);
                b.splice(at..at, bytes.iter().copied());
            }
            Mutation::Delete { pos, len } if n > 0 => {
                let at = pos % n;
                let end = at.saturating_add(*len).min(n);
                b.drain(at..end);
            }
            Mutation::Duplicate { from, len, to } if n > 0 => {
                let at = from % n;
                let end = at.saturating_add(*len).min(n);
                let chunk: Vec<u8> = b[at..end].to_vec();
                let dst = to % (n + 1);
                b.splice(dst..dst, chunk);
            }
            Mutation::Token { pos, token } if n > 0 => {
                let is_num = |c: u8| c.is_ascii_digit() || matches!(c, b'.' | b'-' | b'+' | b'e');
                let mut at = pos % n;
                while at < n && !is_num(b[at]) {
                    at += 1;
                }
                let mut end = at;
                while end < n && is_num(b[end]) {
                    end += 1;
                }
                let tok = TOKENS[token % TOKENS.len()].as_bytes();
                b.splice(at..end, tok.iter().copied());
            }
            _ => {}
        }
    }
    b
}

/// A mutated seed: which seed file, and the edits.
#[derive(Clone, Debug, PartialEq)]
pub enum ByteInput {
    /// Seed `seed` of the target's list with `mutations` applied.
    Mutated {
        /// Index into the seed list.
        seed: usize,
        /// The edits, in order.
        mutations: Vec<Mutation>,
    },
    /// Random bytes.
    Random(Vec<u8>),
}

impl ByteInput {
    /// The bytes this input stands for, given the seed files.
    pub fn bytes(&self, seeds: &[(String, Vec<u8>)]) -> Vec<u8> {
        match self {
            ByteInput::Mutated { seed, mutations } => match seeds.get(seed % seeds.len().max(1)) {
                Some((_, s)) => apply(s, mutations),
                None => apply(&[], mutations),
            },
            ByteInput::Random(b) => b.clone(),
        }
    }
}

/// Mutated seeds (nine in ten) or random bytes.
pub fn byte_input(n_seeds: usize) -> impl Strategy<Value = ByteInput> {
    prop_oneof![
        9 => (0..n_seeds.max(1), vec(mutation(), 0..10))
            .prop_map(|(seed, mutations)| ByteInput::Mutated { seed, mutations }),
        1 => vec(any::<u8>(), 0..512).prop_map(ByteInput::Random),
    ]
}
