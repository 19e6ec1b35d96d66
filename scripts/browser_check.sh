#!/usr/bin/env bash
# Opens a gallery's index.html in headless Chromium and fails unless every <img> loaded
# (complete, natural width and height above zero). Saves a full-page screenshot next to
# the report. Usage: scripts/browser_check.sh GALLERY_DIR OUT_DIR
# The check page is a copy of index.html with a script appended that writes its verdict
# into the DOM, which `--dump-dom` prints once the page (and its images) have loaded.
set -euo pipefail
gallery="$(cd "$1" && pwd)"
out="$(mkdir -p "$2" && cd "$2" && pwd)"
browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
    echo "browser check: chromium not found" >&2
    exit 1
fi
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=20000)

check_page() { # DIR: prints the verdict line of DIR/index.html
    local dir="$1" page="$1/.browser-check.html"
    sed 's#</body>##; s#</html>##' "$dir/index.html" > "$page"
    cat >> "$page" <<'HTML'
<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var broken = imgs.filter(function (i) {
    return !i.complete || i.naturalWidth === 0 || i.naturalHeight === 0;
  }).map(function (i) { return i.getAttribute('src'); });
  var p = document.createElement('pre');
  p.id = 'krpa-verdict';
  p.textContent = 'KRPA-IMAGES ' + imgs.length + ' BROKEN ' + broken.length + ' ' + broken.join(' ');
  document.body.appendChild(p);
});
</script>
</body></html>
HTML
    "$browser" "${flags[@]}" --dump-dom "file://$page" 2>/dev/null | grep -o 'KRPA-IMAGES [0-9][^<]*' | tail -n 1 || true
    rm -f "$page"
}

verdict() { # VERDICT: exit status 0 when images > 0 and none broken
    local v="$1"
    [[ "$v" =~ ^KRPA-IMAGES\ ([0-9]+)\ BROKEN\ 0 ]] && [ "${BASH_REMATCH[1]}" -gt 0 ]
}

# Self-test: a page with one good and one missing image must fail the check.
probe="$(mktemp -d)"
cp "$(ls "$gallery"/*.png | head -n 1)" "$probe/good.png"
printf '<!doctype html><html><body><img src="good.png"><img src="missing.png"></body></html>\n' > "$probe/index.html"
v="$(check_page "$probe")"
rm -rf "$probe"
if verdict "$v" || [[ "$v" != "KRPA-IMAGES 2 BROKEN 1 missing.png"* ]]; then
    echo "browser check: the self-test with a missing image was not caught ($v)" >&2
    exit 1
fi

v="$(check_page "$gallery")"
echo "browser check: $v"
"$browser" "${flags[@]}" --window-size=1280,6000 --screenshot="$out/gallery.png" "file://$gallery/index.html" >/dev/null 2>&1
if [ ! -s "$out/gallery.png" ]; then
    echo "browser check: no screenshot written" >&2
    exit 1
fi
echo "browser check: screenshot $out/gallery.png"
verdict "$v" || { echo "browser check: broken images in $gallery/index.html" >&2; exit 1; }
