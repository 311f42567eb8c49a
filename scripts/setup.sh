#!/usr/bin/env bash
# Installs every Debian 12 package graspsim needs (only the missing ones), then configures and
# builds into ./build (Release), then installs the browser viewer's npm packages (web/, pinned by
# its package-lock.json) and builds it into web/dist. Safe to run again: with everything present
# it only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=$(grep -v '^\s*#' scripts/packages.txt | tr -s ' \n' ' ')
# A package counts as present when installed, or provided by an installed one (e.g. NodeSource's
# nodejs provides npm; asking apt for Debian's npm next to it would fail on the conflict).
provided=$(dpkg-query -W -f='${db:Status-Abbrev}|${Provides}\n' 2>/dev/null |
  sed -n 's/^ii *|//p' | tr ',' '\n' | sed 's/(.*//; s/ //g' | sort -u)
missing=()
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  grep -qx -- "$p" <<<"$provided" && continue
  missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all $(echo $packages | wc -w) packages present"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
echo "setup: built build/bin/graspsim"

# The browser viewer: npm ci only when the lock file changed since the last install (npm ci
# wipes node_modules each time), then the static build (fast: it copies files).
lock_stamp=web/node_modules/.graspsim-package-lock.json
if ! cmp -s web/package-lock.json "$lock_stamp"; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json "$lock_stamp"
fi
(cd web && npm run --silent build)
