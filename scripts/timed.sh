#!/usr/bin/env bash
# Runs a command and then says how long it took, so that `make test` writes its phases down.
# usage: scripts/timed.sh NAME COMMAND [ARGS...]
set -uo pipefail
name="$1"
shift
start=$(date +%s)
"$@"
status=$?
echo "make test: $name took $(($(date +%s) - start)) s"
exit "$status"
