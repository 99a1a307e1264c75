#!/usr/bin/env bash
# validate_metadata_test.sh desktop|metainfo FILE: the freedesktop validators on CraneLab's
# desktop entry (desktop-file-validate) or AppStream metainfo (appstreamcli, no network).
# Fails on any error or warning; hints and pedantic notes are printed but pass.
set -euo pipefail
kind=$1 file=$2
need() {
  command -v "$1" >/dev/null || { echo "FAIL: $1 not found (Debian package $2, see setup.sh)"; exit 1; }
}
case $kind in
  desktop)
    need desktop-file-validate desktop-file-utils
    echo "desktop-file-validate $file"
    out=$(desktop-file-validate "$file" 2>&1) && rc=0 || rc=$?
    [ -z "$out" ] || echo "$out"
    # desktop-file-validate exits 0 on warnings too: count them as failures.
    if [ $rc -ne 0 ] || grep -q ': warning: \|: error: ' <<<"$out"; then
      echo "FAIL: $file does not validate (exit $rc)"
      exit 1
    fi
    ;;
  metainfo)
    need appstreamcli appstream
    echo "appstreamcli validate --no-net --strict --pedantic --explain $file"
    # --strict: fails on errors, warnings and infos; pedantic notes are printed but pass.
    if ! appstreamcli validate --no-net --strict --pedantic --explain "$file"; then
      echo "FAIL: $file does not validate"
      exit 1
    fi
    ;;
  *)
    echo "usage: $0 desktop|metainfo FILE" >&2
    exit 2
    ;;
esac
echo "OK: $file"
