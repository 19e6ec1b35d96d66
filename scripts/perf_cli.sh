#!/usr/bin/env bash
# Whole-program baseline of issue 16: `krpa subdivide` (Catmull-Clark, level 4, to OBJ)
# against the C++ peer `osd_subdivide` (OpenSubdiv Far + a plain %.17g OBJ writer), on
# ArmorGuy, T-Rex and Car, interleaved, RUNS runs each, under /usr/bin/time -v.
# Prints a Markdown table (median of the runs; every run on stderr) for docs/performance.md.
#
#   scripts/perf_cli.sh            # build (release), 3 runs each
#   RUNS=5 LEVEL=3 scripts/perf_cli.sh
#   WRITE_MESH=ArmorGuy scripts/perf_cli.sh   # also the write-phase table (below)
#
# With WRITE_MESH set, a second table follows: krpa's OBJ write phase on that mesh with
# --threads 1 and 2, RUNS runs each, under `strace -f -e trace=fsync -T` (only fsync is
# traced, through seccomp): bytes / write phase (`--stats` ns.write, the fsync of the
# temporary file included) and bytes / (write phase - fsync time), the writer without the
# final sync.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-3}
LEVEL=${LEVEL:-4}
MESHES=${MESHES:-"ArmorGuy T-Rex Car"}
TMP=${TMPDIR:-/tmp}/krpa-perf-cli.$$
mkdir -p "$TMP"
trap 'rm -rf "$TMP"' EXIT

[ -n "${SKIP_BUILD:-}" ] || cargo build --release -q -p krpa-cli -p ffi-ref --bins
KRPA=target/release/krpa
OSD=target/release/osd_subdivide

# one RUN: prints "wall_s user_s rss_mib out_bytes write_s verts" (write_s: the write phase
# of krpa's --stats (on stderr); 0 for the peer, which does not time it apart; verts: the
# output vertices of krpa's --stats, 0 for the peer)
measure() {
    local out=$1; shift
    rm -f "$out"
    /usr/bin/time -v -o "$TMP/time" "$@" >"$TMP/stdout" 2>"$TMP/err" || {
        cat "$TMP/err" >&2; exit 1; }
    local ws
    ws=$(cat "$TMP/stdout" "$TMP/err" | grep -o '"write":[0-9]*' | cut -d: -f2 || true)
    nv=$(cat "$TMP/stdout" "$TMP/err" | grep -o '"output":{[^}]*}' | grep -o '"vertices":[0-9]*' |
        cut -d: -f2 || true)
    awk -v bytes="$(stat -c %s "$out")" -v ws="${ws:-0}" -v nv="${nv:-0}" '
        /Elapsed \(wall clock\)/ { n = split($NF, t, ":"); w = 0;
                                   for (i = 1; i <= n; i++) w = w * 60 + t[i] }
        /User time/              { u = $NF }
        /Maximum resident set/   { r = $NF / 1024 }
        /Maximum resident set/   { kb = $NF }
        END { printf "%.2f %.2f %.0f %d %.3f %d %d\n", w, u, r, bytes, ws / 1e9, nv, kb }' "$TMP/time"
}

median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

echo "nproc $(nproc); load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
printf '| mesh | program | wall s | user s | peak RSS MiB | peak bytes / output vertex | output MB | size / wall MB/s | write phase s | write MB/s |\n'
printf '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n'
for m in $MESHES; do
    in=tests/data/meshes/$m.obj
    : >"$TMP/krpa"; : >"$TMP/osd"
    for _ in $(seq "$RUNS"); do
        r=$(measure "$TMP/a.obj" "$KRPA" subdivide --stats --scheme catmull-clark --levels "$LEVEL" "$in" -o "$TMP/a.obj")
        echo "$m krpa $r" >&2; echo "$r" >>"$TMP/krpa"
        r=$(measure "$TMP/b.obj" "$OSD" "$in" "$LEVEL" "$TMP/b.obj")
        echo "$m osd $r" >&2; echo "$r" >>"$TMP/osd"
    done
    for p in krpa osd; do
        w=$(cut -d' ' -f1 "$TMP/$p" | median)
        u=$(cut -d' ' -f2 "$TMP/$p" | median)
        r=$(cut -d' ' -f3 "$TMP/$p" | median)
        b=$(cut -d' ' -f4 "$TMP/$p" | median)
        x=$(cut -d' ' -f5 "$TMP/$p" | median)
        kb=$(cut -d' ' -f7 "$TMP/$p" | median)
        # The output vertices (the same refinement on both sides): krpa's --stats.
        nv=$(cut -d' ' -f6 "$TMP/krpa" | median)
        name=$([ "$p" = krpa ] && echo "krpa subdivide" || echo "osd_subdivide (C++)")
        awk -v m="$m" -v n="$name" -v w="$w" -v u="$u" -v r="$r" -v b="$b" -v x="$x" \
            -v kb="$kb" -v nv="$nv" 'BEGIN {
            ws = (x > 0 ? sprintf("%.2f", x) : "n/a"); wr = (x > 0 ? sprintf("%.0f", b / 1e6 / x) : "n/a")
            bv = (nv > 0 ? sprintf("%.0f", kb * 1024 / nv) : "n/a")
            printf "| %s L'"$LEVEL"' | %s | %.2f | %.2f | %.0f | %s | %.1f | %.0f | %s | %s |\n",
                   m, n, w, u, r, bv, b / 1e6, (w > 0 ? b / 1e6 / w : 0), ws, wr }'
    done
done
if [ -n "${WRITE_MESH:-}" ]; then
    in=tests/data/meshes/$WRITE_MESH.obj
    printf '\n| mesh | threads | output MB | write phase s | fsync s | MB/s with fsync | MB/s without fsync |\n'
    printf '|---|---:|---:|---:|---:|---:|---:|\n'
    for t in 1 2; do
        : >"$TMP/w$t"
        for _ in $(seq "$RUNS"); do
            rm -f "$TMP/a.obj"
            strace -f --seccomp-bpf -e trace=fsync -T -o "$TMP/strace" "$KRPA" subdivide --stats \
                --threads "$t" --scheme catmull-clark --levels "$LEVEL" "$in" -o "$TMP/a.obj" \
                2>"$TMP/err" >/dev/null
            ws=$(grep -o '"write":[0-9]*' "$TMP/err" | cut -d: -f2)
            fs=$(grep -o '<[0-9.]*>' "$TMP/strace" | tr -d '<>' | awk '{ s += $1 } END { print s + 0 }')
            b=$(stat -c %s "$TMP/a.obj")
            echo "$WRITE_MESH write threads $t: write $ws ns, fsync $fs s, $b bytes" >&2
            echo "$ws $fs $b $(awk -v ws="$ws" -v fs="$fs" 'BEGIN { printf "%.6f", ws / 1e9 - fs }')" >>"$TMP/w$t"
        done
        ws=$(cut -d' ' -f1 "$TMP/w$t" | median)
        fs=$(cut -d' ' -f2 "$TMP/w$t" | median)
        b=$(cut -d' ' -f3 "$TMP/w$t" | median)
        ns=$(cut -d' ' -f4 "$TMP/w$t" | median)
        awk -v m="$WRITE_MESH" -v t="$t" -v ws="$ws" -v fs="$fs" -v b="$b" -v ns="$ns" 'BEGIN {
            w = ws / 1e9; printf "| %s L'"$LEVEL"' | %d | %.1f | %.3f | %.3f | %.0f | %.0f |\n",
            m, t, b / 1e6, w, fs, b / 1e6 / w, b / 1e6 / ns }'
    done
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
