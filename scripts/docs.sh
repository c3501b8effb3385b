#!/usr/bin/env bash
# The documentation site: builds build/docs/html from docs/ (Sphinx, MyST Markdown, the
# examples gallery executed, Doxygen + breathe for the C++ API) with warnings and broken
# cross-references as errors.   bash scripts/docs.sh
# Installs what it needs: Debian's doxygen and python3-doc (Python's intersphinx
# inventory), and modalcpp with its "docs" extra into .venv (scripts/setup.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }
missing=()
for pkg in doxygen python3-doc; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing Debian packages: ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

source "$root/scripts/setup.sh" docs

out="$root/build/docs"
# A full build every time: Sphinx reports the warnings of re-read pages only, and the
# gallery re-runs only changed examples, so an incremental build could pass stale pages.
rm -rf "$out/html" "$out/doctrees" "$root/docs/auto_examples" "$root/docs/api/generated" \
       "$root/docs/sg_execution_times.rst"
echo "== [${SECONDS} s] sphinx-build -W --keep-going -n docs -> build/docs/html"
export MPLBACKEND=Agg
start=$SECONDS
(cd "$root" && "$PY" -m sphinx -W --keep-going -n -q -b html -d "$out/doctrees" docs "$out/html")
pages="$(find "$out/html" -name '*.html' -not -path '*/_*' | wc -l)"
echo "== [${SECONDS} s] site built in $((SECONDS - start)) s: $pages pages, build/docs/html/index.html"
