#!/usr/bin/env bash
# tools/gpu/wrap.sh PROGRAM FILE: writes FILE, an executable that runs PROGRAM of the device bundle
# through this checkout's .gpu/run with its arguments, for tools that take a binary path (--bin,
# --imgdiff). Run from the bundle's root (where .gpu/ is), as tools/gpu/all.sh and smoke-table.sh do.
set -eu
prog=${1:?usage: tools/gpu/wrap.sh PROGRAM FILE} file=${2:?usage: tools/gpu/wrap.sh PROGRAM FILE}
printf '#!/bin/sh\nexec "%s/.gpu/run" %s "$@"\n' "$PWD" "$prog" >"$file"
chmod +x "$file"
