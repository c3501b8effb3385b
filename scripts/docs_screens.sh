#!/usr/bin/env bash
# Screenshots of the built site in headless Chromium (Debian's chromium), to look at how
# pages render: build/docs/screens/<page>.png (not committed). Run scripts/docs.sh first.
#   bash scripts/docs_screens.sh [page.html ...]     (paths under build/docs/html)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
html="$root/build/docs/html"
out="$root/build/docs/screens"
[ -f "$html/index.html" ] || { echo "docs_screens.sh: build the site first (bash scripts/docs.sh)" >&2; exit 1; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }
if ! command -v chromium >/dev/null 2>&1; then
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium fonts-dejavu-core >/dev/null
fi
pages=("$@")
[ ${#pages[@]} -gt 0 ] || pages=(index.html getting_started.html guide/modes.html
  auto_examples/plot_three_dof_transform.html api/generated/modalcpp.Modes.html api/cpp/modal.html)
mkdir -p "$out"
for page in "${pages[@]}"; do
  name="$(echo "${page%.html}" | tr '/' '_')"
  # --virtual-time-budget lets MathJax and the theme's scripts finish before the shot
  chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars --window-size=1366,"${MODALCPP_SCREEN_HEIGHT:-2400}" \
    --virtual-time-budget=8000 --screenshot="$out/$name.png" "file://$html/$page" >/dev/null 2>&1
  echo "$out/$name.png"
done
