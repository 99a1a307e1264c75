#!/usr/bin/env bash
# deb_chroot_test.sh BUILD_DIR VERSION: builds the Debian package (target `package`), checks
# its control data, then installs it with apt-get into a clean Debian 12 (bookworm) minbase
# root and runs cranelab there from /usr/bin: --version, simulate, and the GUI under Xvfb.
#
# The first run debootstraps the root from the mirror apt uses on this machine and keeps it
# as a tarball in $CRANELAB_TEST_CACHE (default /var/cache/cranelab-test), with the .debs apt
# downloads into it; later runs unpack a fresh copy of that tarball (every run starts from a
# clean root). CRANELAB_TEST_REFRESH=1 rebuilds the tarball; it is also rebuilt when older
# than 30 days. CRANELAB_DEBIAN_MIRROR overrides the mirror. Needs root: exits 77 (skipped)
# otherwise.
set -euo pipefail
build=$(cd "$1" && pwd) version=$2
cache=${CRANELAB_TEST_CACHE:-/var/cache/cranelab-test}
suite=bookworm
arch=$(dpkg --print-architecture)
deb_name=cranelab_${version}_${arch}.deb
deb=$build/$deb_name
tarball=$cache/$suite-$arch-minbase.tar.gz
now_ms() { echo $(($(date +%s%N) / 1000000)); }
seconds_since() { local d=$(($(now_ms) - $1)); printf '%d.%d' $((d / 1000)) $((d % 1000 / 100)); }
start=$(now_ms)
step() { printf '\n== [%6s s] %s\n' "$(seconds_since "$start")" "$*"; }
die() { printf '\nFAIL [%s s]: %s\n' "$(seconds_since "$start")" "$*"; exit 1; }
# Runs a command, printing its output only when it fails (or always with VERBOSE=1).
quiet() {
  local log rc=0
  log=$(mktemp)
  "$@" >"$log" 2>&1 || rc=$?
  if [ $rc -ne 0 ] || [ "${VERBOSE:-0}" = 1 ]; then tail -n 60 "$log"; fi
  rm -f "$log"
  return $rc
}

if [ "$(id -u)" != 0 ]; then
  echo "SKIP: needs root (debootstrap, mount, chroot)"
  exit 77
fi
for tool in debootstrap dpkg-deb chroot mount findmnt flock tar; do
  command -v $tool >/dev/null || die "$tool not found (see PACKAGES in setup.sh)"
done

# --- the package ---------------------------------------------------------------------------
step "cmake --build $build --target package"
rm -f "$deb"
t=$(now_ms)
quiet cmake --build "$build" --target package || die "building the package failed"
[ -f "$deb" ] || die "no $deb after the package target (CPACK_DEBIAN_FILE_NAME?)"
printf '   built %s (%s kB) in %s s\n' "$deb_name" "$(($(stat -c %s "$deb") / 1024))" \
  "$(seconds_since "$t")"

step "dpkg-deb -I $deb_name"
info=$(dpkg-deb -I "$deb")
echo "$info"
field() { sed -n "s/^ $1: //p" <<<"$info"; }
[ "$(field Package)" = cranelab ] || die "Package is '$(field Package)', expected cranelab"
[ "$(field Version)" = "$version" ] || die "Version is '$(field Version)', expected $version"
[ "$(field Architecture)" = "$arch" ] || die "Architecture is '$(field Architecture)'"
[ "$(field Section)" = science ] || die "Section is '$(field Section)', expected science"
[ -n "$(field Maintainer)" ] || die "no Maintainer"
depends=$(field Depends)
# dpkg-shlibdeps computes these from the binaries: the Qt 6 and OpenSceneGraph libraries.
for lib in libc6 'libstdc\+\+6' libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 \
           libqt6serialport6 'libopenscenegraph[0-9]+'; do
  grep -Eq "(^|, )$lib( \(|,|$)" <<<"$depends" || die "Depends lacks $lib: $depends"
done
echo "   Depends has libc6, libstdc++6, the Qt 6 and OpenSceneGraph runtime libraries"
contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/cranelab ./usr/bin/cranelab-emulator ./usr/libexec/cranelab/cranelab-gui \
         ./usr/libexec/cranelab/cranelab-report ./usr/libexec/cranelab/cranelab-export \
         ./usr/share/cranelab/params/inteco-tower-crane.json \
         ./usr/share/applications/io.github.cranelab.CraneLab.desktop \
         ./usr/share/metainfo/io.github.cranelab.CraneLab.metainfo.xml \
         ./usr/share/icons/hicolor/scalable/apps/cranelab.svg \
         ./usr/share/icons/hicolor/48x48/apps/cranelab.png ./usr/share/man/man1/cranelab.1.gz; do
  grep -qx -- "$f" <<<"$contents" || die "the package lacks $f"
done
echo "   the package holds the programs, data, desktop file, metainfo, icons and man page"

# --- a clean Debian root -------------------------------------------------------------------
# The mirror apt uses here: a deb822 stanza (or a one-line entry) for $suite with main.
find_mirror() {  # find_mirror SUITE
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v suite="$1" 'BEGIN { RS = ""; FS = "\n" }
      /(^|\n)Types:[^\n]*deb( |\n|$)/ && /(^|\n)Components:[^\n]*main/ {
        uris = ""; ok = 0
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^URIs:/) { split(substr($i, 6), u, " "); uris = u[1] }
          if ($i ~ /^Suites:/) { n = split(substr($i, 8), s, " "); for (j = 1; j <= n; j++) if (s[j] == suite) ok = 1 }
        }
        if (ok && uris != "") { print uris; exit }
      }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    sed -E 's/\[[^]]*\]//' "$f" | awk -v suite="$1" '$1 == "deb" && $3 == suite { print $2; exit }'
  done
}
mirror=${CRANELAB_DEBIAN_MIRROR:-$(find_mirror $suite | sed -n 1p)}
security=$(find_mirror $suite-security | sed -n 1p)
[ -n "$mirror" ] || die "no Debian mirror for $suite in /etc/apt/sources.list{,.d}; set CRANELAB_DEBIAN_MIRROR"
echo "   mirror: $mirror${security:+, security: $security}"

mkdir -p "$cache/apt-archives/partial"
exec 9>"$cache/lock"
flock 9  # one run at a time per cache

# Roots left by a run that was killed (a ctest timeout): unmount and remove them.
for old in /var/tmp/cranelab-chroot.*; do
  [ -d "$old" ] || continue
  if [ -f "$old.pid" ] && kill -0 "$(cat "$old.pid")" 2>/dev/null; then continue; fi
  echo "   removing the stale root $old"
  findmnt -rn -o TARGET | grep "^$old/" | sort -r | while read -r m; do umount -l "$m"; done
  if findmnt -rn -o TARGET | grep -q "^$old/"; then
    echo "   WARNING: $old still has mounts; left in place"
  else
    rm -rf --one-file-system "$old" "$old.pid"
  fi
done

root=$(mktemp -d /var/tmp/cranelab-chroot.XXXXXX)
echo $$ >"$root.pid"
mounts=()
cleanup() {
  local rc=$? i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount "${mounts[i]}" 2>/dev/null || umount -l "${mounts[i]}" || true
  done
  if findmnt -rn -o TARGET | grep -q "^$root/"; then
    echo "WARNING: mounts remain under $root; not removing it"
  else
    rm -rf --one-file-system "$root" "$root.pid"
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

if [ "${CRANELAB_TEST_REFRESH:-0}" = 1 ] || [ ! -f "$tarball" ] ||
   [ -n "$(find "$tarball" -mtime +30)" ]; then
  step "debootstrap --variant=minbase $suite $root $mirror (first run; cached afterwards)"
  t=$(now_ms)
  quiet debootstrap --variant=minbase --arch="$arch" "$suite" "$root" "$mirror" ||
    die "debootstrap failed (mirror $mirror reachable?)"
  rm -rf "$root/var/cache/apt/archives/"*.deb
  printf '   debootstrap took %s s\n' "$(seconds_since "$t")"
  step "caching the root as $tarball"
  tar -C "$root" --one-file-system --numeric-owner -czf "$tarball.tmp" . || die "tar failed"
  mv "$tarball.tmp" "$tarball"
else
  step "unpacking the cached clean root $tarball ($(($(stat -c %s "$tarball") / 1048576)) MB, $(date -r "$tarball" +%F))"
  tar -C "$root" --numeric-owner -xpzf "$tarball" || die "unpacking $tarball failed"
fi

# apt's sources as on a lab PC: the release, its updates, the security archive.
{
  echo "deb $mirror $suite main"
  echo "deb $mirror $suite-updates main"
  [ -z "$security" ] || echo "deb $security $suite-security main"
} >"$root/etc/apt/sources.list"
rm -f "$root/etc/apt/sources.list.d/"*
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
printf '#!/bin/sh\nexit 101\n' >"$root/usr/sbin/policy-rc.d"  # start no services
chmod 755 "$root/usr/sbin/policy-rc.d"

mount_in() {  # mount_in TARGET mount-arguments...
  local target=$root/$1
  shift
  mount "$@" "$target" || die "mount $* $target failed"
  mounts+=("$target")
}
mount_in proc -t proc proc
mount_in dev --bind /dev
mount_in dev/pts --bind /dev/pts
mount_in dev/shm -t tmpfs tmpfs
mount_in var/cache/apt/archives --bind "$cache/apt-archives"

in_root() {
  chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    HOME=/root LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@"
}

step "chroot: apt-get update"
quiet in_root apt-get update || die "apt-get update in the root failed"

cp "$deb" "$root/tmp/$deb_name"
step "chroot: apt-get install -y --no-install-recommends ./$deb_name (the Depends alone)"
quiet in_root sh -c "cd /tmp && apt-get install -y --no-install-recommends ./$deb_name" ||
  die "apt-get install ./$deb_name failed in the clean root"
in_root dpkg-query -W -f='   installed ${Package} ${Version} (${Installed-Size} kB)\n' cranelab
[ -d "$root/usr/share/cranelab/params" ] || die "/usr/share/cranelab/params not installed"

step "chroot: /usr/bin/cranelab --version"
out=$(in_root /usr/bin/cranelab --version 2>&1) || die "cranelab --version failed: $out"
echo "   $out"
[ "$out" = "cranelab $version" ] || die "cranelab --version printed '$out'"

step "chroot: /usr/bin/cranelab simulate --duration 1"
out=$(in_root /usr/bin/cranelab simulate --duration 1 2>&1) || die "cranelab simulate failed: $out"
sed -n '1,12s/^/   /p' <<<"$out"

step "chroot: apt-get install -y --no-install-recommends xvfb xauth libgl1-mesa-dri"
quiet in_root apt-get install -y --no-install-recommends xvfb xauth libgl1-mesa-dri ||
  die "installing xvfb in the root failed"

step "chroot: xvfb-run -a /usr/bin/cranelab gui --quit-after 2"
rc=0
out=$(in_root timeout 120 xvfb-run -a -s "-screen 0 1280x800x24" /usr/bin/cranelab gui --quit-after 2 2>&1) || rc=$?
sed 's/^/   /' <<<"$out" | tail -n 20
[ $rc -eq 0 ] || die "cranelab gui --quit-after 2 exited $rc in the clean root"

step "chroot: apt-get purge -y cranelab"
quiet in_root apt-get purge -y cranelab || die "apt-get purge cranelab failed"
[ ! -e "$root/usr/bin/cranelab" ] && [ ! -e "$root/usr/share/cranelab" ] ||
  die "files left after purging cranelab"

step "OK: $deb_name installs in a clean Debian $suite root and runs there from /usr/bin"
