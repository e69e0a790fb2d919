#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the Debian package in a build folder (cpack -G DEB) and checks it the way a user gets it: the
# package's fields (version from project(), Depends from dpkg-shlibdeps), its file list, then the files
# unpacked with dpkg -x into a temporary folder and run from there only:
#   - no RPATH / RUNPATH names the build or source tree, and ldd finds our libraries inside the unpacked
#     tree (through $ORIGIN), nothing missing;
#   - tessera-render --help / --version, tessera --help / --version (no display), tessera-bench --version;
#   - DICOM is read through the installed worker process (usr/libexec/tessera/tessera-dicom-worker);
#   - the installed tessera-render renders the sample CT head (resources/scenes/ct-head-bone.json, data
#     from scripts/fetch-sample-data.sh, copied beside the scene) to a PNG that must not be blank, and
#     the installed tessera opens it on Xvfb with its installed bone preset: the 3D view must show it.
#   Where the kernel allows it (unshare), the programs run with the build and source trees hidden under
#   empty mounts, so that a path into either would fail.
#   - plugins/examples/consumer builds against the unpacked tree with find_package(TesseraVTK), and the
#     Python module tessera_vtk imports from it (when python3-vtk9 is installed);
#   - the desktop entry, the AppStream metadata and the MIME type pass their validators when those are
#     installed (desktop-file-utils, appstream, shared-mime-info).
# Expects a built folder (scripts/setup.sh); the build step only confirms it is current.
#
#   scripts/package-check.sh [BUILD_DIR]   default: $TESSERA_BUILD_DIR, else build
# Environment: TESSERA_BUILD_DIR, TESSERA_JOBS as for scripts/setup.sh; TESSERA_KEEP_PACKAGE_CHECK=1 keeps
# the unpacked tree (its path is printed).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-${TESSERA_BUILD_DIR:-build}}
[[ $build_dir == /* ]] || build_dir=$root/$build_dir
jobs=${TESSERA_JOBS:-$(nproc)}

failures=0
step() { printf '\n==> %s\n' "$1"; }
die() {
  printf 'package-check.sh: error: %s\n' "$*" >&2
  exit 1
}
fail() {
  printf 'FAIL: %s\n' "$*" >&2
  failures=$((failures + 1))
}
ok() { printf 'ok: %s\n' "$*"; }

[[ -f $build_dir/CMakeCache.txt ]] || die "$build_dir is not a configured build folder (run scripts/setup.sh)"
for tool in cpack dpkg-deb dpkg readelf ldd python3; do
  command -v "$tool" >/dev/null 2>&1 || die "$tool not found (scripts/debian-packages.txt)"
done

version=$(sed -n 's/^project(Tessera VERSION \([0-9.]*\).*/\1/p' "$root/CMakeLists.txt")
[[ -n $version ]] || die "no project(Tessera VERSION ...) in $root/CMakeLists.txt"
arch=$(dpkg --print-architecture)
deb=$build_dir/tessera_${version}_${arch}.deb

step "1/7 Build and package (cpack -G DEB in ${build_dir})"
cmake --build "$build_dir" --parallel "$jobs" || die "the build failed"
rm -f "$build_dir"/tessera_*.deb
(cd "$build_dir" && cpack -G DEB) || die "cpack failed (see its messages above)"
[[ -f $deb ]] || die "cpack did not write $deb"

step "2/7 Package fields (dpkg-deb -I)"
dpkg-deb -I "$deb"
field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == tessera ]] || fail "Package is '$(field Package)', not tessera"
[[ $(field Version) == "$version" ]] || fail "Version is '$(field Version)', not the project's $version"
[[ $(field Architecture) == "$arch" ]] || fail "Architecture is '$(field Architecture)', not $arch"
depends=$(field Depends)
# What dpkg-shlibdeps must have found in the binaries (the C++ runtime, Qt, VTK, GDCM, OpenImageIO,
# FreeType) and the typeface listed by hand.
for dep in libc6 libstdc++6 libqt5widgets5 libvtk9.1 libgdcm3.0 libopenimageio2.4 libfreetype6 fonts-dejavu-core; do
  [[ ", $depends," == *", $dep "* || ", $depends," == *", $dep,"* ]] || fail "Depends lacks $dep: $depends"
done
[[ $depends != *tessera* ]] || fail "Depends names the package itself: $depends"
ok "Depends: $depends"

step "3/7 Contents (dpkg-deb -c)"
contents=$(dpkg-deb -c "$deb" | awk '{ print $6 }')
for path in usr/bin/tessera usr/bin/tessera-render usr/bin/tessera-bench usr/libexec/tessera/tessera-dicom-worker \
  usr/share/tessera/presets/ct-bone.json \
  usr/share/applications/tessera.desktop \
  usr/share/icons/hicolor/scalable/apps/tessera.svg \
  usr/share/mime/packages/tessera-session.xml \
  usr/share/metainfo/org.tessera.Tessera.metainfo.xml \
  usr/include/tessera/vtkTesseraVolumeMapper.h \
  usr/lib/cmake/TesseraVTK/TesseraVTKConfig.cmake; do
  grep -qx "\./$path" <<<"$contents" || fail "the package lacks /$path"
done
grep -q '^\./usr/lib/libtesseraVTK' <<<"$contents" || fail "the package lacks the VTK module's library"
printf '%s files; icons: %s\n' "$(grep -vc '/$' <<<"$contents")" \
  "$(grep -o 'hicolor/[^/]*/apps/tessera\.[a-z]*$' <<<"$contents" | cut -d/ -f2 | sort -V | tr '\n' ' ')"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/tessera-package-check.XXXXXX")
if [[ ${TESSERA_KEEP_PACKAGE_CHECK:-0} == 1 ]]; then
  printf 'unpacked tree kept in %s\n' "$tmp"
else
  trap 'rm -rf "$tmp"' EXIT
fi
dpkg -x "$deb" "$tmp/root"
prefix=$tmp/root/usr

step "4/7 Libraries (readelf -d, ldd)"
ours=$(cd "$prefix/lib" && find . -maxdepth 1 -name '*.so*' -printf '%f\n')
while IFS= read -r -d '' file; do
  readelf -h "$file" >/dev/null 2>&1 || continue  # ELF files only
  rel=${file#"$tmp/root"}
  paths=$(readelf -d "$file" | sed -n 's/.*(\(RPATH\|RUNPATH\)).*\[\(.*\)\]/\2/p')
  if [[ -n $paths && ($paths == *"$build_dir"* || $paths == *"$root"*) ]]; then
    fail "$rel: RUNPATH $paths names the build or source tree"
  fi
  libs=$(env -u LD_LIBRARY_PATH ldd "$file")
  if grep -q 'not found' <<<"$libs"; then
    fail "$rel: $(grep 'not found' <<<"$libs" | tr -s ' \t' ' ')"
  fi
  while IFS= read -r lib; do
    [[ -n $lib ]] || continue
    where=$(awk -v l="$lib" '$1 == l { print $3 }' <<<"$libs")
    [[ -z $where ]] || where=$(realpath -m "$where")
    [[ -z $where || $where == "$prefix/lib/$lib" ]] || fail "$rel: $lib resolves to $where, not the package's"
    [[ -z $where ]] || ok "$rel (RUNPATH ${paths:-none}): $lib -> ${where#"$tmp/root"} in the unpacked tree"
  done <<<"$ours"
done < <(find "$prefix/bin" "$prefix/lib" -type f -print0)

step "5/7 The installed programs, from the unpacked tree only"
# The sample scene beside its volume, so that nothing below reads the repository.
scene=$root/resources/scenes/ct-head-bone.json
volume=$root/data-cache/ct-head/ct-head.nrrd
[[ -f $volume ]] || die "no sample CT head at $volume (scripts/fetch-sample-data.sh)"
mkdir -p "$tmp/scene" "$tmp/out" "$tmp/home"
cp "$volume" "$tmp/scene/"
python3 - "$scene" "$tmp/scene/ct-head-bone.json" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["volume"]["path"] = "ct-head.nrrd"
json.dump(scene, open(sys.argv[2], "w"), indent=2)
EOF
# Runs an installed program with a bare environment (no display, no library path) in the temporary
# folder; with the build and source trees hidden when user namespaces allow it.
hide=0
if unshare -rm true 2>/dev/null; then hide=1; fi
installed() {
  local env=(env -i PATH=/usr/bin:/bin HOME="$tmp/home" LANG=C.UTF-8 ${DISPLAY:+DISPLAY=$DISPLAY})
  if ((hide)); then
    # shellcheck disable=SC2016 # $1, $2 and $@ are the inner shell's
    (cd "$tmp" && unshare -rm bash -c 'mount -t tmpfs none "$1" && mount -t tmpfs none "$2" && shift 2 &&
      cd "$PWD" && exec "$@"' _ "$build_dir" "$root" "${env[@]}" "$@")
  else
    (cd "$tmp" && "${env[@]}" "$@")
  fi
}
if ((hide)); then
  ok "running with $build_dir and $root hidden (unshare)"
else
  printf 'note: unshare is not allowed here; the trees stay visible (the RUNPATH checks above cover them)\n'
fi
expect() {  # expect NAME PATTERN OUTPUT: OUTPUT must contain PATTERN
  if [[ $3 == *"$2"* ]]; then ok "$1"; else fail "$1: expected '$2' in: $3"; fi
}
out=$(installed "$prefix/bin/tessera-render" --help) || fail "tessera-render --help exited with $?"
for option in --output --depth --background --alpha --save-volume --renderer --threads --size --repeat \
  --stats --brick-size --subsample --no-entry-points --version; do
  expect "tessera-render --help describes $option" "$option" "$out"
done
out=$(installed "$prefix/bin/tessera-render" --version) || fail "tessera-render --version exited with $?"
expect "tessera-render --version" "tessera-render $version" "$out"
out=$(installed "$prefix/bin/tessera" --version 2>&1) || fail "tessera --version exited with $?"
expect "tessera --version (no display)" "Tessera $version" "$out"
out=$(installed "$prefix/bin/tessera" --help 2>&1) || fail "tessera --help exited with $?"
for option in --preset --session --screenshot --layout --version; do
  expect "tessera --help describes $option" "$option" "$out"
done
out=$(installed "$prefix/bin/tessera-bench" --version) || fail "tessera-bench --version exited with $?"
expect "tessera-bench --version" "tessera-bench $version" "$out"

png=$tmp/out/ct-head-bone.png
start=$SECONDS
if installed "$prefix/bin/tessera-render" "$tmp/scene/ct-head-bone.json" -o "$png" --size 384x384; then
  ok "tessera-render rendered the sample CT head in $((SECONDS - start)) s"
else
  fail "the installed tessera-render failed on the sample scene"
fi
# DICOM is decoded by the installed worker process (usr/libexec/tessera, found beside ../bin): a copy of
# a shared CT slice loads and converts to NRRD with the build tree hidden.
dicom_src=${TESSERA_SHARED_DATA_DIR:-$root/../shared/data}/dicom-edge/CT_small.dcm
if [[ -f $dicom_src ]]; then
  mkdir -p "$tmp/dicom"
  cp "$dicom_src" "$tmp/dicom/CT_small.dcm"
  printf '{"volume": {"path": "CT_small.dcm"}}\n' > "$tmp/dicom/scene.json"
  if installed "$prefix/bin/tessera-render" "$tmp/dicom/scene.json" --save-volume "$tmp/dicom/ct.nrrd" >/dev/null &&
    [[ -s $tmp/dicom/ct.nrrd ]]; then
    ok "tessera-render read DICOM through the installed tessera-dicom-worker"
  else
    fail "the installed tessera-render could not read DICOM (is usr/libexec/tessera/tessera-dicom-worker there?)"
  fi
else
  fail "$dicom_src is missing (the shared test data)"
fi
# lit_share PNG [bone]: fails unless more than 5% of the pixels are away from the black background (a PNG
# reader in a few lines, filters undone; 8-bit RGB or RGBA). With "bone": unless more than 5% of the left
# half of the window (the 3D view; the transfer-function dock, whose colour bar has the same colours, is on
# the right) has the bone preset's warm colour (red above blue by 24 or more, red at least 80): the grey
# widgets and the dark background cannot pass that, only a rendered volume can.
lit_share() {
  python3 - "$1" "${2:-lit}" <<'EOF'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, ihdr = 8, b"", None
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR": ihdr = struct.unpack(">IIBBBBB", body)
    if kind == b"IDAT": idat += body
    pos += 12 + n
w, h, depth, colour, _, _, interlace = ihdr
assert depth == 8 and colour in (2, 6) and interlace == 0, "expected 8-bit RGB(A), not interlaced"
bpp = 3 if colour == 2 else 4
raw, stride, prev, lit = zlib.decompress(idat), w * bpp, bytearray(w * bpp), 0
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        p = a + b - c
        pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= min(abs(p - b), abs(p - c)) else (b if abs(p - b) <= abs(p - c) else c)][f]
        line[i] = (line[i] + pred) & 255
    if sys.argv[2] == "bone":
        lit += sum(1 for x in range(0, (w // 2) * bpp, bpp) if line[x] >= 80 and line[x] - line[x + 2] >= 24)
    else:
        lit += sum(1 for x in range(0, stride, bpp) if max(line[x:x + 3]) > 32)
    prev = line
share = lit / ((w // 2 if sys.argv[2] == "bone" else w) * h)
print(f"{w}x{h}, {100 * share:.1f}% of the " + ("3D view's pixels bone-coloured" if sys.argv[2] == "bone" else "pixels lit"))
sys.exit(0 if share > 0.05 else 1)
EOF
}

if [[ -s $png ]] && lit_share "$png"; then
  ok "the PNG is not blank ($(stat -c %s "$png") bytes)"
else
  fail "tessera-render wrote no $png, or it is blank or unreadable"
fi

# The application itself: on a private Xvfb display, open the scene with the bone preset (read from the
# package's share/tessera/presets) in the one-view layout (the 3D view), save the window and quit.
if command -v Xvfb >/dev/null 2>&1; then
  export -f installed
  export tmp hide build_dir root
  shot=$tmp/out/gui.png
  if log=$("$root/tests/plugins/with-xvfb.sh" bash -c 'installed "$@"' _ "$prefix/bin/tessera" \
    --preset ct-bone --layout 1x1 --screenshot "$shot" "$tmp/scene/ct-head-bone.json" 2>&1); then
    ok "the installed tessera opened the sample scene and saved its window"
  else
    fail "the installed tessera failed on the sample scene: $log"
  fi
  [[ $log != *"no preset named"* ]] || fail "the installed tessera did not find its presets: $log"
  if [[ -s $shot ]] && lit_share "$shot" bone; then
    ok "the window shows the head in the bone preset's colours ($(stat -c %s "$shot") bytes)"
  else
    fail "tessera saved no window image, or it shows no bone-coloured volume"
  fi
else
  printf 'note: Xvfb not installed; the application was not started\n'
fi

step "6/7 The VTK module for other programs (find_package(TesseraVTK), Python)"
# plugins/examples/consumer configured and built against the unpacked tree alone (it needs a display to
# run; the CTest test Plugin_externalConsumer runs it).
consumer=$tmp/consumer
if cmake -S "$root/plugins/examples/consumer" -B "$consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/consumer.log" 2>&1 &&
  cmake --build "$consumer" >>"$tmp/consumer.log" 2>&1; then
  found=$(sed -n 's/^TesseraVTK_DIR:PATH=//p' "$consumer/CMakeCache.txt")
  if [[ $found == "$prefix/lib/cmake/TesseraVTK" ]]; then
    ok "plugins/examples/consumer builds with find_package(TesseraVTK) from ${found#"$tmp/root"}"
  else
    fail "the consumer found TesseraVTK in $found, not in the unpacked tree"
  fi
else
  cat "$tmp/consumer.log" >&2
  fail "plugins/examples/consumer does not build against the unpacked package"
fi
if /usr/bin/python3 -c 'import vtkmodules.vtkRenderingVolume' 2>/dev/null; then
  out=$(installed env PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    'import tessera_vtk; print(tessera_vtk.__file__, tessera_vtk.vtkTesseraVolumeMapper().GetClassName())' 2>&1) ||
    fail "import tessera_vtk from the unpacked tree: $out"
  expect "import tessera_vtk (python3-vtk9)" "$prefix/lib/python3/dist-packages/tessera_vtk/__init__.py vtkTesseraVolumeMapper" "$out"
else
  printf 'note: python3-vtk9 not installed; the Python module was not imported\n'
fi

step "7/7 Desktop entry, AppStream metadata, MIME type"
if command -v desktop-file-validate >/dev/null 2>&1; then
  if desktop-file-validate "$prefix/share/applications/tessera.desktop"; then
    ok "desktop-file-validate"
  else
    fail "desktop-file-validate"
  fi
else
  printf 'note: desktop-file-validate not installed (desktop-file-utils); not validated\n'
fi
desktop=$(<"$prefix/share/applications/tessera.desktop")
expect "the desktop entry opens a file (%f)" "Exec=tessera %f" "$desktop"
expect "the desktop entry lists the session type" "application/x-tessera-session" "$desktop"
if command -v appstreamcli >/dev/null 2>&1; then
  if appstreamcli validate --no-net "$prefix/share/metainfo/org.tessera.Tessera.metainfo.xml"; then
    ok "appstreamcli validate"
  else
    fail "appstreamcli validate"
  fi
else
  printf 'note: appstreamcli not installed (appstream); not validated\n'
fi
if command -v update-mime-database >/dev/null 2>&1; then
  # Builds the MIME cache of the unpacked tree alone: the type must come out of our XML.
  if mime=$(update-mime-database "$prefix/share/mime" 2>&1) &&
    [[ -f $prefix/share/mime/application/x-tessera-session.xml ]]; then
    ok "update-mime-database: $(grep -o '<comment>[^<]*' "$prefix/share/mime/application/x-tessera-session.xml" |
      head -1 | cut -c10-) (application/x-tessera-session)"
  else
    fail "update-mime-database did not produce application/x-tessera-session: $mime"
  fi
else
  printf 'note: update-mime-database not installed (shared-mime-info); not checked\n'
fi

printf '\npackage: %s (%s KiB)\n' "$deb" "$(($(stat -c %s "$deb") / 1024))"
if ((failures)); then
  printf 'package-check.sh: %d check(s) FAILED\n' "$failures" >&2
  exit 1
fi
printf 'package-check.sh: all checks passed in %d s\n' "$SECONDS"
