#!/usr/bin/env bash
# scripts/setup, run by a user who is not root on a machine without sudo and with
# packages missing, lists them with the command to run as root and exits 1 (instead of
# failing on "sudo: command not found"). The PATH holds only what the script needs, with
# dpkg-query reporting nothing installed and id reporting an ordinary user.
set -euo pipefail
setup=$1
fake=$(mktemp -d)
trap 'rm -rf "$fake"' EXIT
for tool in bash grep; do ln -s "$(command -v "$tool")" "$fake/$tool"; done
printf '#!%s\nexit 1\n' "$(command -v bash)" >"$fake/dpkg-query"
printf '#!%s\necho 1000\n' "$(command -v bash)" >"$fake/id"
chmod +x "$fake/dpkg-query" "$fake/id"

set +e
output=$(PATH="$fake" "$fake/bash" "$setup" 2>&1)
code=$?
set -e
echo "$output"
[ "$code" -eq 1 ] || { echo "FAIL: exit code $code, expected 1"; exit 1; }
grep -q "not root and no sudo" <<<"$output" || { echo "FAIL: no explanation"; exit 1; }
grep -q "apt-get install --no-install-recommends build-essential cmake .*libclang-rt-14-dev" \
  <<<"$output" || { echo "FAIL: no install command listing the packages"; exit 1; }
echo "PASS"
