#!/usr/bin/env bash
# Builds the .deb from the build tree, unpacks it into a temporary root and runs the programs from
# there, then checks the package with lintian, appstreamcli and desktop-file-validate.
#   package_test.sh BUILD_DIR VERSION
# The unpacked programs live outside the build tree, so resources.cpp never gives them the source
# tree: with $VSA_RESOURCE_DIR unset, they work only if they find their own share/vsa-workbench.
set -uo pipefail
build=$1
version=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg-deb dpkg-shlibdeps lintian appstreamcli desktop-file-validate; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found (Debian: dpkg-dev, lintian, appstream, desktop-file-utils; scripts/setup.sh)"
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset VSA_RESOURCE_DIR

# Its own package folder (-B): ctest runs other tests in this build tree at the same time.
(cd "$build" && cpack -G DEB -B "$tmp/cpack") >"$tmp/cpack.log" 2>&1 ||
  { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/cpack/vsa-workbench_"$version"_*.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || { cat "$tmp/cpack.log" >&2; fail "no vsa-workbench_${version}_*.deb"; }
echo "package: $(basename "$deb")"
dpkg-deb -f "$deb" Depends | grep -q 'libqt6widgets6' ||
  fail "Depends lacks the Qt libraries (shlibdeps): $(dpkg-deb -f "$deb" Depends)"

root=$tmp/root
dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x"
usr=$root/usr
for f in bin/vsa-workbench bin/vsa-sim bin/vsa-rig-sim \
  share/vsa-workbench/studies/fig7_tracking_constant_k.json share/vsa-workbench/lessons/01_friction.json \
  share/applications/org.vsaworkbench.VsaWorkbench.desktop \
  share/icons/hicolor/scalable/apps/org.vsaworkbench.VsaWorkbench.svg \
  share/metainfo/org.vsaworkbench.VsaWorkbench.metainfo.xml \
  share/man/man1/vsa-sim.1.gz share/man/man1/vsa-rig-sim.1.gz share/man/man1/vsa-workbench.1.gz \
  share/doc/vsa-workbench/copyright share/doc/vsa-workbench/changelog.gz \
  share/doc/vsa-workbench/user-guide.md lib/udev/rules.d/70-vsa-workbench.rules; do
  [ -e "$usr/$f" ] || fail "the package lacks /usr/$f"
done
zcat "$usr/share/man/man1/vsa-sim.1.gz" | grep -q '^\.SH' || fail "vsa-sim.1 is not a man page"
# The help texts' dashes and Greek letters survive (help2man wrote "???" without its --locale).
for page in "$usr"/share/man/man1/*.1.gz; do
  if zcat "$page" | grep -q '???'; then fail "$(basename "$page") has ??? for non-ASCII text"; fi
done
zcat "$usr/share/man/man1/vsa-sim.1.gz" | grep -q 'vsa\\-sim — simulate' ||
  fail "vsa-sim.1 lost the em dash of its description"

# From a folder of its own, so no relative path can reach the build tree.
cd "$tmp"
for prog in vsa-sim vsa-rig-sim vsa-workbench; do
  out=$(QT_QPA_PLATFORM=offscreen "$usr/bin/$prog" --version 2>&1) || fail "$prog --version: $out"
  grep -q "^$prog $version" <<<"$out" || fail "$prog --version: $out"
  grep -q "Two-Inertial-System" <<<"$out" || fail "$prog --version names no paper: $out"
done
out=$("$usr/bin/vsa-sim" table2 2>&1) || fail "vsa-sim table2: $out"
grep -q "LMIDOB+SMC" <<<"$out" || fail "vsa-sim table2 printed no controller row: $out"
study=$usr/share/vsa-workbench/studies/fig2_friction_constant_k.json
out=$("$usr/bin/vsa-sim" run "$study" --set sim.duration=0.05 --out "$tmp/run.csv" 2>&1) ||
  fail "vsa-sim run $study: $out"
[ -s "$tmp/run.csv" ] || fail "vsa-sim run wrote no $tmp/run.csv"

export QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME=$tmp/config
out=$("$usr/bin/vsa-workbench" --print-loaded 2>&1) || fail "vsa-workbench --print-loaded: $out"
grep -q "^study: $usr/share/vsa-workbench/studies/fig7_tracking_constant_k.json$" <<<"$out" ||
  fail "the installed workbench did not open its own default study: $out"
out=$(timeout 60 "$usr/bin/vsa-workbench" --quit-after-first-frame 2>&1) ||
  fail "vsa-workbench --quit-after-first-frame: $out"
# Without its share/ the installed copy must say where it looked, not find the source tree.
mv "$usr/share/vsa-workbench" "$tmp/moved"
out=$("$usr/bin/vsa-sim" table2 2>&1) && fail "vsa-sim table2 ran without its resources: $out"
grep -q "no resource folder.*tried $usr/share/vsa-workbench" <<<"$out" ||
  fail "vsa-sim without resources: $out"
out=$("$usr/bin/vsa-workbench" --quit-after-first-frame 2>&1) &&
  fail "vsa-workbench started without its resources: $out"
grep -q "tried $usr/share/vsa-workbench" <<<"$out" || fail "vsa-workbench without resources: $out"
mv "$tmp/moved" "$usr/share/vsa-workbench"

# Errors fail; warnings are printed (none on Debian 12 when this was written).
lintian --fail-on error --tag-display-limit 0 "$deb" >"$tmp/lintian.log" 2>&1 ||
  { cat "$tmp/lintian.log" >&2; fail "lintian reports errors"; }
cat "$tmp/lintian.log"
appstreamcli validate --no-net "$usr/share/metainfo/org.vsaworkbench.VsaWorkbench.metainfo.xml" ||
  fail "appstreamcli validate"
desktop-file-validate "$usr/share/applications/org.vsaworkbench.VsaWorkbench.desktop" ||
  fail "desktop-file-validate"
echo "package: ok"
