#!/usr/bin/env bash
# The package test: builds the .deb from the build tree with cpack, installs it into a scratch root
# with dpkg, checks its files, runs the installed genu-cli against a temporary database, runs lintian
# (no error allowed), and removes the package again.
# Usage: check_package.sh BUILD_DIR SOURCE_DIR WITH_GUI(0|1)
set -euo pipefail
build=${1:?usage: check_package.sh BUILD_DIR SOURCE_DIR WITH_GUI}
source=${2:?usage: check_package.sh BUILD_DIR SOURCE_DIR WITH_GUI}
with_gui=${3:?usage: check_package.sh BUILD_DIR SOURCE_DIR WITH_GUI}

scratch=$(mktemp -d "${TMPDIR:-/tmp}/genu-package-test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
need() { command -v "$1" >/dev/null 2>&1 || { echo "FAIL: $1 is missing (packaging/install-deps.sh installs it)" >&2; exit 1; }; }
for tool in cpack dpkg dpkg-deb lintian desktop-file-validate appstreamcli; do need "$tool"; done

# --- build -----------------------------------------------------------------------------------------
if ! cpack --config "$build/CPackConfig.cmake" -B "$scratch/out" >"$scratch/cpack.log" 2>&1; then
  cat "$scratch/cpack.log" >&2
  echo "FAIL: cpack could not build the package (is the tree built? make build)" >&2
  exit 1
fi
debs=("$scratch"/out/*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || { echo "FAIL: expected one .deb, got: ${debs[*]}" >&2; exit 1; }
deb=${debs[0]}
echo "package: $(basename "$deb") ($(stat -c %s "$deb") bytes)"

version=$(sed -n 's/^project(Genu VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt")
[ "$(dpkg-deb -f "$deb" Package)" = genu ] && pass "Package: genu" || fail "Package field"
[[ "$(dpkg-deb -f "$deb" Version)" == "$version"-* ]] && pass "Version $(dpkg-deb -f "$deb" Version)" \
  || fail "Version $(dpkg-deb -f "$deb" Version) is not $version-N"
depends=$(dpkg-deb -f "$deb" Depends)
for dependency in libc6 libqt6core6 libqt6sql6 libsodium23 libqt6sql6-sqlite; do
  [[ ", $depends" == *", $dependency"[\ ,]* || ", $depends" == *", $dependency" ]] \
    && pass "Depends on $dependency" || fail "Depends lacks $dependency: $depends"
done
if [ "$with_gui" = 1 ]; then
  for dependency in libqt6widgets6 libqt6svg6; do
    [[ "$depends" == *"$dependency"* ]] && pass "Depends on $dependency" || fail "Depends lacks $dependency: $depends"
  done
fi

# --- install into a scratch root (its own dpkg database) ----------------------------------------------
root="$scratch/root"
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status"
dpkg_root=(dpkg --root="$root" --log=/dev/null --force-not-root --force-depends --force-script-chrootless)
"${dpkg_root[@]}" -i "$deb" >"$scratch/dpkg.log" 2>&1 || { cat "$scratch/dpkg.log" >&2; echo "FAIL: dpkg -i" >&2; exit 1; }
pass "dpkg --root -i"

expected=(
  usr/bin/genu-cli
  usr/share/man/man1/genu-cli.1.gz
  usr/share/doc/genu/copyright
  usr/share/doc/genu/changelog.Debian.gz
  usr/share/lintian/overrides/genu
  usr/share/genu/robots/upv-3ups-rpu-cf1.json
  usr/share/genu/hardware/upv-pci1720-pci1784.json
)
for f in "$source"/resources/protocols/*.json; do expected+=("usr/share/genu/protocols/$(basename "$f")"); done
icon_sizes=(16 22 24 32 48 64 128 256 512)
if [ "$with_gui" = 1 ]; then
  expected+=(usr/bin/genu usr/share/man/man1/genu.1.gz usr/share/applications/es.upv.Genu.desktop
             usr/share/metainfo/es.upv.Genu.metainfo.xml usr/share/icons/hicolor/scalable/apps/es.upv.Genu.svg)
  for s in "${icon_sizes[@]}"; do expected+=("usr/share/icons/hicolor/${s}x${s}/apps/es.upv.Genu.png"); done
fi
before=$failures
for f in "${expected[@]}"; do
  [ -f "$root/$f" ] || fail "missing /$f"
done
[ $failures -eq $before ] && pass "${#expected[@]} expected files present"
[ -x "$root/usr/bin/genu-cli" ] || fail "genu-cli is not executable"
outside=$(dpkg-deb -c "$deb" | awk '{print $6}' | grep -v '^\./usr/' | grep -v '^\./$' || true)
[ -z "$outside" ] && pass "every file under /usr" || fail "files outside /usr: $outside"
zcat "$root/usr/share/doc/genu/changelog.Debian.gz" | head -1 | grep -q "^genu ($(dpkg-deb -f "$deb" Version)) " \
  && pass "changelog names the package version" || fail "changelog.Debian.gz does not start with this version"

# The man page documents every command genu-cli lists.
man_text=$(zcat "$root/usr/share/man/man1/genu-cli.1.gz" | sed -e 's/^\.B //' -e 's/\\f[BIR]//g' -e 's/\\-/-/g')
commands=$("$root/usr/bin/genu-cli" --help | sed -n 's/^  \([a-z-]*\( [a-z]*\)\?\)  .*/\1/p' | sed 's/ *$//')
[ -n "$commands" ] || fail "genu-cli --help listed no commands"
before=$failures
while IFS= read -r command; do
  grep -qE "^${command}( |$)" <<<"$man_text" || fail "genu-cli.1 does not document '$command'"
done <<<"$commands"
[ $failures -eq $before ] && pass "genu-cli.1 documents the $(wc -l <<<"$commands") commands of genu-cli --help"
for code in 0 1 2 3; do grep -qx "$code" <<<"$(zcat "$root/usr/share/man/man1/genu-cli.1.gz" | sed -n '/^\.SH EXIT STATUS/,/^\.SH/p' | sed -n 's/^\.B //p')" \
  || fail "genu-cli.1 EXIT STATUS lacks $code"; done

# Desktop entry, AppStream metadata and icons: the installed copies with the GUI, else the sources.
if [ "$with_gui" = 1 ]; then
  desktop="$root/usr/share/applications/es.upv.Genu.desktop"
  metainfo="$root/usr/share/metainfo/es.upv.Genu.metainfo.xml"
  for s in "${icon_sizes[@]}"; do
    png="$root/usr/share/icons/hicolor/${s}x${s}/apps/es.upv.Genu.png"
    # PNG: the IHDR chunk's width and height, big-endian, at bytes 16..23.
    read -r w h < <(od -An -tu1 -j16 -N8 "$png" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
    [ "$w" = "$s" ] && [ "$h" = "$s" ] || fail "icon ${s}x${s} is ${w}x${h}"
  done
  pass "icons ${icon_sizes[*]} rendered at their sizes"
  grep -qx "Exec=genu" "$desktop" || fail "the desktop entry does not start genu"
else
  desktop="$source/packaging/genu.desktop"
  metainfo="$source/packaging/es.upv.Genu.metainfo.xml"
  echo "note: no GUI in this tree; its desktop entry and icons are not packaged"
fi
desktop-file-validate "$desktop" && pass "desktop-file-validate $(basename "$desktop")" || fail "desktop-file-validate"
appstreamcli validate --no-net "$metainfo" >"$scratch/appstream.log" 2>&1 \
  && pass "appstreamcli validate $(basename "$metainfo")" || { cat "$scratch/appstream.log" >&2; fail "appstreamcli validate"; }

# --- run the installed genu-cli on a temporary database, as a fresh user -----------------------
home="$scratch/home"
mkdir -p "$home"
admin_password='Package-test-passphrase-1'
therapist_password='Therapist-passphrase-22'
password=$admin_password
run() {  # the installed genu-cli in a clean environment; GENU_PASSWORD is $password
  env -i PATH=/usr/bin:/bin HOME="$home" XDG_DATA_HOME="$home/data" XDG_STATE_HOME="$home/state" \
    XDG_CONFIG_HOME="$home/config" GENU_PASSWORD="$password" GENU_NEW_PASSWORD="$therapist_password" \
    "$root/usr/bin/genu-cli" "$@"
}
database="$home/data/genu/genu.sqlite"
if run db init --admin admin >"$scratch/init.json" 2>"$scratch/err"; then
  grep -q "\"database\":\"$database\"" "$scratch/init.json" && pass "db init without --db uses \$XDG_DATA_HOME/genu/genu.sqlite" \
    || fail "db init reported $(cat "$scratch/init.json")"
  [ "$(stat -c %a "$database")" = 600 ] && [ "$(stat -c %a "$home/data/genu")" = 700 ] \
    && pass "database file 600 in a 700 directory" || fail "permissions $(stat -c %a "$home/data/genu" "$database")"
else
  fail "db init: $(cat "$scratch/err")"
fi
run user add --user admin --name therapist --role therapist >/dev/null 2>"$scratch/err" || fail "user add: $(cat "$scratch/err")"
password=$therapist_password
run patient add --user therapist --mrn PKG-1001 --given Ana --family Ruiz --birth 1980-05-02 --sex f --side left --mass 70 \
  >/dev/null 2>"$scratch/err" || fail "patient add: $(cat "$scratch/err")"
if run patient list --user therapist --json >"$scratch/list.json" 2>"$scratch/err"; then
  grep -q '"mrn":"PKG-1001"' "$scratch/list.json" && grep -q '"family":"Ruiz"' "$scratch/list.json" \
    && pass "patient add, patient list --json" || fail "patient list: $(cat "$scratch/list.json")"
else
  fail "patient list: $(cat "$scratch/err")"
fi
run protocol list --user therapist --json >"$scratch/protocols.json" 2>"$scratch/err" \
  || fail "protocol list: $(cat "$scratch/err")"
templates=$(grep -o '"name":' "$scratch/protocols.json" | wc -l || true)
[ "$templates" -ge "$(ls "$source"/resources/protocols/*.json | wc -l)" ] && pass "protocol list: $templates templates" \
  || fail "protocol list: $templates templates"
# --db still names any file.
password=$admin_password
run db init --db "$scratch/explicit.sqlite" --admin admin >/dev/null 2>"$scratch/err" || fail "db init --db: $(cat "$scratch/err")"
run db check --db "$scratch/explicit.sqlite" --user admin >"$scratch/check.json" 2>"$scratch/err" \
  && grep -q '"integrity":"ok"' "$scratch/check.json" && pass "db init --db FILE, db check --db FILE" \
  || fail "db check --db: $(cat "$scratch/err" "$scratch/check.json")"
[ -f "$home/state/genu/genu-cli.log" ] \
  && pass "log at \$XDG_STATE_HOME/genu/genu-cli.log" || fail "no log file in $home/state/genu"
run model --pose=0,0.70,0,0 --robot "$root/usr/share/genu/robots/upv-3ups-rpu-cf1.json" >/dev/null 2>"$scratch/err" \
  && pass "model with the installed robot description" || fail "model --robot: $(cat "$scratch/err")"
run hw check --help >"$scratch/hw-help.txt" 2>&1 || true
grep -q "$root/usr/share/genu/hardware/upv-pci1720-pci1784.json" "$scratch/hw-help.txt" \
  && pass "hw check defaults to the installed DAQ configuration" || fail "hw check --help: $(grep config "$scratch/hw-help.txt")"

# The installed GUI starts: Qt, its platform plugin and every library load (offscreen, no display),
# and, where it offers --screenshot, it renders its windows on a demo clinic.
if [ "$with_gui" = 1 ]; then
  gui() {
    env -i PATH=/usr/bin:/bin HOME="$home" XDG_DATA_HOME="$home/data" XDG_STATE_HOME="$home/state" \
      XDG_CONFIG_HOME="$home/config" XDG_RUNTIME_DIR="$scratch/runtime" QT_QPA_PLATFORM=offscreen \
      timeout 120 "$root/usr/bin/genu" "$@"
  }
  mkdir -m 700 "$scratch/runtime"
  gui --version >"$scratch/gui.out" 2>"$scratch/err" && grep -q "^genu $version" "$scratch/gui.out" \
    && pass "genu --version starts the installed GUI" || fail "genu --version: $(cat "$scratch/gui.out" "$scratch/err")"
  if gui --help 2>/dev/null | grep -q -- "--screenshot"; then
    gui --screenshot "$scratch/screenshots" >/dev/null 2>"$scratch/err" || fail "genu --screenshot: $(cat "$scratch/err")"
    shots=$(find "$scratch/screenshots" -name '*.png' 2>/dev/null | wc -l || true)
    [ "$shots" -gt 0 ] && pass "genu --screenshot rendered $shots windows" || fail "genu --screenshot wrote no PNG"
    [ -f "$home/state/genu/genu.log" ] && pass "GUI log at \$XDG_STATE_HOME/genu/genu.log" || fail "no genu.log in $home/state/genu"
  fi
fi

# --- lintian: no error ----------------------------------------------------------------------------
lintian_status=0
lintian --fail-on error --display-level ">=warning" "$deb" >"$scratch/lintian.log" 2>&1 || lintian_status=$?
grep -v "running with root privileges" "$scratch/lintian.log" || true
if [ $lintian_status -ne 0 ] || grep -q "^E: " "$scratch/lintian.log"; then
  fail "lintian reports errors (exit $lintian_status)"
else
  pass "lintian: no errors"
fi

# --- lintian: hardened like a Debian package (cmake/hardening.cmake) ------------------------------
# The hardening tags are info and pedantic level, below what the run above shows: ask for them.
lintian --display-level ">=pedantic" --tags hardening-no-fortify-functions,hardening-no-relro,hardening-no-bindnow,hardening-no-pie "$deb" \
  >"$scratch/lintian-hardening.log" 2>&1 || true
hardening=$(grep -E "hardening-no-" "$scratch/lintian-hardening.log" || true)
[ -z "$hardening" ] && pass "lintian: no hardening tags" || fail "lintian hardening tags: $hardening"

# --- remove ---------------------------------------------------------------------------------------
"${dpkg_root[@]}" -r genu >"$scratch/dpkg.log" 2>&1 || { cat "$scratch/dpkg.log" >&2; fail "dpkg -r"; }
left=$(find "$root/usr" -type f 2>/dev/null | head -5 || true)
[ -z "$left" ] && pass "dpkg --root -r leaves no file" || fail "files left after removal: $left"

if [ $failures -ne 0 ]; then
  echo "package test: $failures failures" >&2
  exit 1
fi
echo "package test: all checks passed"
