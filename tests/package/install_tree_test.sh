#!/usr/bin/env bash
# install_tree_test.sh BUILD_DIR VERSION RESOURCE_PATHS_TEST: `cmake --install` into a
# temporary DESTDIR with prefix /usr, then checks every file issue 8 promises, that the
# installed programs run, and that an executable in PREFIX/bin finds PREFIX/share/cranelab.
set -euo pipefail
build=$1 version=$2 lookup_test=$3
app_id=io.github.cranelab.CraneLab
dest=$(mktemp -d "${TMPDIR:-/tmp}/cranelab-install.XXXXXX")
trap 'rm -rf "$dest"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

echo "== DESTDIR=$dest cmake --install $build --prefix /usr"
DESTDIR=$dest cmake --install "$build" --prefix /usr >"$dest.log" 2>&1 || {
  cat "$dest.log"; rm -f "$dest.log"; echo "FAIL: cmake --install failed"; exit 1; }
rm -f "$dest.log"
root=$dest/usr

echo "== promised files"
expect=(
  bin/cranelab bin/cranelab-emulator libexec/cranelab/cranelab-gui libexec/cranelab/cranelab-report libexec/cranelab/cranelab-export
  share/cranelab/params/inteco-tower-crane.json
  share/cranelab/gains/ismc-default.json share/cranelab/gains/smc-default.json
  share/applications/$app_id.desktop
  share/metainfo/$app_id.metainfo.xml
  share/icons/hicolor/scalable/apps/cranelab.svg
  share/man/man1/cranelab.1.gz share/man/man1/cranelab-emulator.1.gz
)
for size in 16 32 48 64 128 256; do expect+=("share/icons/hicolor/${size}x${size}/apps/cranelab.png"); done
# Every shipped data file of resources/ (all but the icons), under share/cranelab.
resources=$(cd "$(dirname "$0")/../../resources" && pwd)
while IFS= read -r f; do expect+=("share/cranelab/${f#./}"); done < <(
  cd "$resources" && find . -type f -not -path './icons/*' -not -name '.*' -not -name '*~' | sort)
mapfile -t expect < <(printf '%s\n' "${expect[@]}" | awk '!seen[$0]++')
for f in "${expect[@]}"; do
  if [ -f "$root/$f" ] && [ -s "$root/$f" ]; then echo "  ok  /usr/$f"; else fail "missing or empty: /usr/$f"; fi
done
for f in bin/cranelab bin/cranelab-emulator libexec/cranelab/cranelab-gui libexec/cranelab/cranelab-report libexec/cranelab/cranelab-export; do [ -x "$root/$f" ] || fail "/usr/$f is not executable"; done

echo "== icon PNGs have their nominal size"
for size in 16 32 48 64 128 256; do
  png=$root/share/icons/hicolor/${size}x${size}/apps/cranelab.png
  [ -f "$png" ] || continue
  # PNG: 8-byte signature, IHDR length and type, then width and height (big-endian).
  read -r w3 w2 w1 w0 h3 h2 h1 h0 < <(od -An -tu1 -j16 -N8 "$png")
  w=$(((w3 << 24) | (w2 << 16) | (w1 << 8) | w0)) h=$(((h3 << 24) | (h2 << 16) | (h1 << 8) | h0))
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "$png is not a PNG"
  [ "$w" = "$size" ] && [ "$h" = "$size" ] && echo "  ok  ${size}x${size}" || fail "$png is ${w}x${h}"
done

echo "== man pages"
for page in cranelab cranelab-emulator; do
  gz=$root/share/man/man1/$page.1.gz
  [ -f "$gz" ] || continue
  zcat "$gz" | grep -q '^\.TH "\?'"${page^^}" || fail "$page.1.gz has no .TH header"
  if command -v man >/dev/null; then
    warnings=$(MANWIDTH=80 man --warnings -E UTF-8 -l "$gz" 2>&1 >/dev/null || true)
    [ -z "$warnings" ] || fail "man reports on $page.1.gz: $warnings"
  fi
done
for section in 'OPTIONS OF cranelab gui' 'OPTIONS OF cranelab simulate' \
               'OPTIONS OF cranelab run' 'OPTIONS OF cranelab params' ENVIRONMENT; do
  zcat "$root/share/man/man1/cranelab.1.gz" | grep -qi "^\.SH \"\?$section" ||
    fail "cranelab.1 has no section '$section'"
done
zcat "$root/share/man/man1/cranelab.1.gz" | grep -q 'quit\\-after' || fail "cranelab.1 lacks gui --quit-after"
zcat "$root/share/man/man1/cranelab.1.gz" | grep -q 'CRANELAB_DATA_DIR' || fail "cranelab.1 lacks CRANELAB_DATA_DIR"

echo "== AppStream: the installed tree (metainfo, desktop file, icons together)"
if command -v appstreamcli >/dev/null; then
  appstreamcli validate-tree --no-net --strict "$root" || fail "appstreamcli validate-tree --strict $root"
fi

echo "== the installed programs run"
ver=$("$root/bin/cranelab" --version) || fail "/usr/bin/cranelab --version exited $?"
[ "$ver" = "cranelab $version" ] && echo "  ok  cranelab --version: $ver" ||
  fail "cranelab --version printed '$ver', expected 'cranelab $version'"
"$root/bin/cranelab" simulate --duration 1 >/dev/null && echo "  ok  cranelab simulate --duration 1" ||
  fail "cranelab simulate --duration 1 failed"
"$root/bin/cranelab" gui --help | grep -q '^usage: cranelab gui' &&
  echo "  ok  cranelab gui --help (runs the installed libexec/cranelab/cranelab-gui)" ||
  fail "cranelab gui --help did not run the installed cranelab-gui"
"$root/bin/cranelab" report --help | grep -q '^usage: cranelab report' &&
  echo "  ok  cranelab report --help (runs the installed libexec/cranelab/cranelab-report)" ||
  fail "cranelab report --help did not run the installed cranelab-report"
"$root/bin/cranelab" export --help | grep -q '^usage: cranelab export' &&
  echo "  ok  cranelab export --help (runs the installed libexec/cranelab/cranelab-export)" ||
  fail "cranelab export --help did not run the installed cranelab-export"
# Without cranelab-gui beside it or in ../libexec/cranelab: a clear message and status 2.
mkdir -p "$dest/lonely/bin" && cp "$root/bin/cranelab" "$dest/lonely/bin/"
lonely_rc=0
lonely_err=$("$dest/lonely/bin/cranelab" gui --quit-after 1 2>&1 >/dev/null) || lonely_rc=$?
if [ $lonely_rc -eq 2 ] && grep -q 'cannot start the GUI program cranelab-gui' <<<"$lonely_err" &&
   grep -q 'libexec/cranelab/cranelab-gui' <<<"$lonely_err"; then
  echo "  ok  without cranelab-gui, cranelab gui names the paths it tried and exits 2"
else
  fail "cranelab gui without cranelab-gui exited $lonely_rc with: $lonely_err"
fi
"$root/bin/cranelab-emulator" --help | grep -q '^Usage: cranelab-emulator' &&
  echo "  ok  cranelab-emulator --help" || fail "cranelab-emulator --help"

echo "== an executable in /usr/bin finds /usr/share/cranelab (not the build tree's)"
cp "$lookup_test" "$root/bin/cranelab-resource-paths-test"
CRANELAB_EXPECT_DATA_DIR=$root/share/cranelab "$root/bin/cranelab-resource-paths-test" \
  --gtest_filter='InstalledTree.*' --gtest_brief=1 || fail "the installed lookup did not find $root/share/cranelab"
# cranelab-gui runs from libexec/cranelab: two levels below the prefix, not one.
cp "$lookup_test" "$root/libexec/cranelab/cranelab-resource-paths-test"
CRANELAB_EXPECT_DATA_DIR=$root/share/cranelab "$root/libexec/cranelab/cranelab-resource-paths-test" \
  --gtest_filter='InstalledTree.*' --gtest_brief=1 ||
  fail "an executable in libexec/cranelab did not find $root/share/cranelab"

if [ $failures -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "OK: the install tree has every promised file"
