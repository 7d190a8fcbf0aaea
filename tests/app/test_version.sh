#!/usr/bin/env bash
# `sticky --version` names the commit of the source tree it was built from: the
# stamp is refreshed on every build (cmake/WriteVersion.cmake), not only when cmake
# configures, so results and traces of a build made after a commit name that commit.
# Outside a git checkout the commit is "unknown".
# usage: test_version.sh STICKY SOURCE_DIR
set -euo pipefail
sticky=$1 src=$2
line=$("$sticky" --version)
got=$(sed -n 's/.*(commit \([^)]*\)).*/\1/p' <<<"$line")
if [ -d "$src/.git" ] && command -v git >/dev/null; then
  want=$(git -C "$src" rev-parse --short=12 HEAD)
else
  want=unknown
fi
if [ "${got%-dirty}" != "$want" ]; then
  echo "FAIL: sticky --version says '$line': commit '${got%-dirty}', the source tree is at '$want'" >&2
  echo "(a stale stamp: was the binary built before the last commit?)" >&2
  exit 1
fi
echo "ok: $line"
