#!/usr/bin/env bash
# Frame time of the interactive window (-o FILE.html) in headless Chromium, at 1 MP and at
# 4K, beside the CPU kernel's render of the same map in the same run (the machines are
# shared: only same-run comparisons mean anything), and the page's size.  Chromium here has
# no GPU: WebGL2 runs on SwiftShader, ANGLE's CPU implementation of Vulkan, so these are a
# floor for a browser, not what a GPU gives.
#   scripts/bench_browser.sh [BUILD_DIR] [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
frames=${2:-20}
vitrail=$build/apps/vitrail
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || { echo "bench_browser: chromium is not installed (scripts/setup.sh installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "chromium: $("$chromium" --version 2>/dev/null)"
printf '%-10s %-9s %9s %12s %12s %14s\n' size model page_MB textures_MB browser_ms cpu_kernel_ms
for size in 1024x1024 3840x2160; do
  w=${size%x*}
  h=${size#*x}
  "$build/apps/vitrail-make-window" -o "$work/$size.exr" --width "$w" --height "$h" >/dev/null
  "$vitrail" relight "$work/$size.exr" -o "$work/$size.html" --json --quiet >"$work/$size.json"
  page=$(sed -E 's/.*"page_bytes":([0-9]+).*/\1/' "$work/$size.json")
  textures=$(sed -E 's/.*"texture_png_bytes":([0-9]+).*/\1/' "$work/$size.json")
  for model in paper physical; do
    timeout 600 "$chromium" --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
      --disable-background-networking --disable-component-update --no-first-run --user-data-dir="$work/profile" \
      --dump-dom "file://$(realpath "$work/$size.html")?bench=$frames&model=$model" 2>/dev/null >"$work/$size.dom"
    browser=$(grep -o '"frame_ms":[0-9.]*' "$work/$size.dom" | cut -d: -f2)
    renderer=$(grep -o '"renderer":"[^"]*"' "$work/$size.dom" | cut -d'"' -f4)
    # The CPU back end's render of the same frame, best of 3 (one process each; render_ms only).
    best=
    for _ in 1 2 3; do
      "$vitrail" relight "$work/$size.exr" -o "$work/$size.out.exr" --model "$model" --backend cpu --json --quiet \
        >"$work/cpu.json"
      ms=$(sed -E 's/.*"render_ms":([0-9.]+).*/\1/' "$work/cpu.json")
      best=$(awk -v a="${best:-1e30}" -v b="$ms" 'BEGIN{print (b<a)?b:a}')
    done
    printf '%-10s %-9s %9.2f %12.2f %14.1f %14.1f\n' "$size" "$model" "$(awk -v b="$page" 'BEGIN{print b/1e6}')" \
      "$(awk -v b="$textures" 'BEGIN{print b/1e6}')" "$browser" "$best"
  done
done
echo "browser renderer: $renderer; browser_ms is one frame drawn and waited for (mean of $frames)"
