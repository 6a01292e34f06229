#!/usr/bin/env bash
# Browser libraries of the bakebot-web robot view (three.js, urdf-loader) from the npm registry, at the
# versions of package-lock.json, into node_modules/ here (served under /vendor/). Called by scripts/setup.sh;
# a second run with the same lock file does nothing.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
STAMP="$HERE/node_modules/.bakebot-lock-sha"
SHA="$(sha256sum "$HERE/package-lock.json" | cut -c1-16)"
[ "$(cat "$STAMP" 2>/dev/null)" = "$SHA" ] && exit 0
if ! command -v npm >/dev/null; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends npm >/dev/null
  else
    echo "npm not found: apt-get install npm (the web view's three.js comes from the npm registry)" >&2
    exit 1
  fi
fi
npm ci --prefix "$HERE" --no-audit --no-fund --loglevel=error >/dev/null
echo "$SHA" > "$STAMP"
