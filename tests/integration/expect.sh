#!/usr/bin/env bash
# expect.sh CODE REGEX -- COMMAND...: run COMMAND, require exit code CODE and REGEX in its output.
set -u
code=$1; regex=$2; shift 3
out=$("$@" 2>&1); rc=$?
echo "$out"
if [ "$rc" -ne "$code" ]; then echo "expect.sh: exit code $rc, expected $code"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "expect.sh: output does not match /$regex/"; exit 1; fi
exit 0
