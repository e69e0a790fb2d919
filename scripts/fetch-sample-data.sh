#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fetches the sample CT head and writes it as data-cache/ct-head/ct-head.nrrd.
#
# Source: Debian's package invesalius-examples (GPL-2, InVesalius). Its Cranium.inv3 is an InVesalius 3
# project, a gzip tar holding main.plist (dtype, shape, spacing) and matrix.dat: raw little-endian int16
# with no header, shape (z, y, x) = (108, 256, 256), x fastest, rows (+y) running anterior, slices (+z)
# running superior. The NRRD is a header followed by matrix.dat unchanged. In LPS, +y is posterior, so the
# row direction is (0, -sy, 0); columns are taken to run to the patient's left (+x), which the file does
# not state. The origin is (0, 0, 0): the project stores none.
#
# Cached: when ct-head.nrrd matches the stamp written at the end of the last successful run, nothing is
# done. Work happens in a temporary folder inside data-cache/, and results are renamed into place, so an
# interrupted run leaves no half-written file behind. Needs apt-get, dpkg-deb, tar, awk, od, sha256sum.
set -euo pipefail

# Bump when the output changes (header, recipe), so that cached copies are rebuilt.
readonly recipe=1
readonly package=invesalius-examples
readonly inv3_member=usr/share/doc/invesalius-examples/examples/Cranium.inv3
readonly nx=256 ny=256 nz=108
readonly expected_xy_spacing=0.957 expected_z_spacing=1.5
# sha256 of the NRRD made from invesalius-examples 3.1.99998-4 (Debian 12); another value only warns.
readonly known_sha256=7ca4271f2eeb92cbfc9636804c8821ed1e1e4c878ce0ac77ff16ae4743d0ac93

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=$root/data-cache
out_dir=$cache/ct-head
nrrd=$out_dir/ct-head.nrrd
stamp=$out_dir/ct-head.nrrd.stamp

die() {
  printf 'fetch-sample-data.sh: error: %s\n' "$*" >&2
  exit 1
}
# shellcheck source=scripts/as-root.sh
source "$(dirname "${BASH_SOURCE[0]}")/as-root.sh"
sha256_of() { sha256sum <"$1" | cut -d' ' -f1; }
# Whether two decimal numbers differ by less than 0.001.
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(a != "" && d < 0.001 && d > -0.001) }'; }
# A number as the header writes it: shortest form that keeps 10 significant digits.
num() { awk -v a="$1" 'BEGIN { printf "%.10g", a }'; }

# --- cached? ---------------------------------------------------------------------------------------
if [[ -f $nrrd && -f $stamp ]]; then
  stamp_recipe=$(sed -n 's/^recipe=//p' "$stamp")
  stamp_sha256=$(sed -n 's/^sha256=//p' "$stamp")
  if [[ $stamp_recipe == "$recipe" && -n $stamp_sha256 && $(sha256_of "$nrrd") == "$stamp_sha256" ]]; then
    echo "sample CT head is up to date: $nrrd"
    exit 0
  fi
  echo "the cached sample CT head is stale or damaged: making it again"
fi

mkdir -p "$out_dir"
work=$(mktemp -d "$cache/.ct-head.XXXXXX")
trap 'rm -rf "$work"' EXIT

# --- download ----------------------------------------------------------------------------------------
apt_options=(-q)
# As root, apt downloads as the user _apt, which cannot write into our private temporary folder.
if ((EUID == 0)); then apt_options+=(-o APT::Sandbox::User=root); fi
download() { (cd "$work" && apt-get download "${apt_options[@]}" "$package"); }
echo "downloading the Debian package $package (about 19 MB)"
if ! download; then
  echo "apt-get download failed; refreshing the package lists and trying once more"
  as_root apt-get update -q || die "apt-get update failed (is a Debian mirror reachable?)"
  download || die "apt-get download $package failed (is a Debian mirror reachable?)"
fi
debs=("$work/${package}"_*.deb)
[[ -f ${debs[0]} ]] || die "apt-get download left no ${package}_*.deb in $work"
deb=${debs[0]}
deb_version=$(dpkg-deb -f "$deb" Version)
deb_sha256=$(sha256_of "$deb")

# --- unpack ------------------------------------------------------------------------------------------
dpkg-deb -x "$deb" "$work/pkg" || die "dpkg-deb could not unpack $(basename "$deb")"
inv3=$work/pkg/$inv3_member
[[ -f $inv3 ]] || die "$package $deb_version has no $inv3_member"
mkdir "$work/inv3"
tar -xzf "$inv3" -C "$work/inv3" --wildcards --no-anchored main.plist matrix.dat ||
  die "$(basename "$inv3") is not the gzip tar with main.plist and matrix.dat that was expected"
mapfile -t plists < <(find "$work/inv3" -type f -name main.plist)
((${#plists[@]} == 1)) || die "$(basename "$inv3") holds ${#plists[@]} main.plist files, expected 1"
plist=${plists[0]}

# --- read and check the project's metadata -----------------------------------------------------------
# Flattens the property list into lines "path=value" (path: dict keys joined by '.', value: a scalar
# or the scalars of an array separated by spaces). Enough for main.plist, which nests dicts and flat
# arrays only.
plist_awk=$(
  cat <<'AWK'
{ text = text $0 "\n" }
END {
  gsub(/[\r\n\t]/, "", text)
  depth = 0; key = ""; in_array = 0; items = ""; chars = ""
  while (match(text, /<[^>]*>/)) {
    chars = chars substr(text, 1, RSTART - 1)
    tag = substr(text, RSTART, RLENGTH)
    text = substr(text, RSTART + RLENGTH)
    if (tag == "<dict>") { p = (depth == 0 ? "" : path(key)); prefix[++depth] = p; key = "" }
    else if (tag == "</dict>") { depth--; key = "" }
    else if (tag == "<array>") { in_array = 1; items = "" }
    else if (tag == "</array>") { print path(key) "=" items; in_array = 0 }
    else if (tag == "</key>") key = chars
    else if (tag == "</integer>" || tag == "</real>" || tag == "</string>") value(chars)
    else if (tag == "<true/>") value("true")
    else if (tag == "<false/>") value("false")
    chars = ""
  }
}
function path(k) { return (prefix[depth] == "" ? k : prefix[depth] "." k) }
function value(v) {
  if (in_array) items = (items == "" ? v : items " " v)
  else print path(key) "=" v
}
AWK
)
meta=$(awk "$plist_awk" "$plist") || die "could not read $(basename "$plist")"
meta_value() { sed -n "s/^$1=//p" <<<"$meta"; }

matrix_name=$(meta_value matrix.filename)
dtype=$(meta_value matrix.dtype)
shape=$(meta_value matrix.shape)
spacing=$(meta_value spacing)
orientation=$(meta_value orientation)
origin=$(meta_value origin)
where="$package $deb_version, $(basename "$inv3"), main.plist"

[[ $matrix_name == matrix.dat ]] || die "$where: matrix.filename is '$matrix_name', expected matrix.dat"
[[ $dtype == int16 ]] || die "$where: matrix.dtype is '$dtype', expected int16"
[[ $shape == "$nz $ny $nx" ]] || die "$where: matrix.shape is '$shape', expected '$nz $ny $nx' (z y x)"
# The axes above were checked by eye on slices of this file, whose orientation is 1 (axial slices).
[[ $orientation == 1 ]] || die "$where: orientation is '$orientation'; only 1 (axial) is understood"
read -r sx sy sz extra <<<"$spacing" || true
[[ -n ${sz:-} && -z ${extra:-} ]] || die "$where: spacing is '$spacing', expected three numbers"
if ! { near "$sx" "$expected_xy_spacing" && near "$sy" "$expected_xy_spacing" && near "$sz" "$expected_z_spacing"; }; then
  die "$where: spacing is '$spacing', expected about $expected_xy_spacing $expected_xy_spacing $expected_z_spacing"
fi
ox=0 oy=0 oz=0
if [[ -n $origin ]]; then
  read -r ox oy oz extra <<<"$origin" || true
  [[ -n ${oz:-} && -z ${extra:-} ]] || die "$where: origin is '$origin', expected three numbers"
fi

matrix=$(dirname "$plist")/matrix.dat
[[ -f $matrix ]] || die "$(basename "$inv3") has no matrix.dat beside main.plist"
raw_bytes=$((nx * ny * nz * 2))
matrix_bytes=$(stat -c %s "$matrix")
((matrix_bytes == raw_bytes)) ||
  die "$where: matrix.dat has $matrix_bytes bytes, expected $nx*$ny*$nz*2 = $raw_bytes"

# CT of a head in Hounsfield units: air at about -1000 must be there, and nothing beyond 12-bit range
# (byte-swapped or shifted data fails this).
read -r vmin vmax < <(od -An -v -t d2 "$matrix" |
  awk 'NR == 1 { lo = $1; hi = $1 } { for (i = 1; i <= NF; i++) { if ($i < lo) lo = $i; if ($i > hi) hi = $i } }
       END { print lo, hi }')
((vmin <= -1000 && vmin >= -2048 && vmax <= 4095 && vmax > 300)) ||
  die "$where: matrix.dat values run $vmin .. $vmax, not the Hounsfield units of a head CT"

# --- write the NRRD ----------------------------------------------------------------------------------
sx=$(num "$sx") sy=$(num "$sy") sz=$(num "$sz")
tmp_nrrd=$work/ct-head.nrrd
{
  printf 'NRRD0004\n'
  printf '# Sample CT head from Debian package %s %s (Cranium.inv3, InVesalius, GPL-2)\n' "$package" "$deb_version"
  printf 'type: int16\n'
  printf 'dimension: 3\n'
  printf 'space: left-posterior-superior\n'
  printf 'sizes: %d %d %d\n' "$nx" "$ny" "$nz"
  printf 'space directions: (%s,0,0) (0,-%s,0) (0,0,%s)\n' "$sx" "$sy" "$sz"
  printf 'space origin: (%s,%s,%s)\n' "$(num "$ox")" "$(num "$oy")" "$(num "$oz")"
  printf 'endian: little\n'
  printf 'encoding: raw\n'
  printf '\n'
} >"$tmp_nrrd"
header_bytes=$(stat -c %s "$tmp_nrrd")
cat "$matrix" >>"$tmp_nrrd"
(($(stat -c %s "$tmp_nrrd") == header_bytes + raw_bytes)) || die "writing $tmp_nrrd failed (disk full?)"
nrrd_sha256=$(sha256_of "$tmp_nrrd")
if [[ $nrrd_sha256 != "$known_sha256" ]]; then
  printf 'warning: ct-head.nrrd has sha256 %s, not the %s known for 3.1.99998-4;\n' "$nrrd_sha256" "$known_sha256" >&2
  printf 'warning: the checks passed, but images rendered from it may differ from the baselines\n' >&2
fi

cat >"$work/README.txt" <<EOF
Sample CT head for Tessera
==========================
Made by scripts/fetch-sample-data.sh (recipe $recipe).

ct-head.nrrd  CT of a head ("$(meta_value name)"), $nx x $ny x $nz voxels, int16 Hounsfield units
              ($vmin .. $vmax), spacing $sx x $sy x $sz mm, LPS space, origin ($(num "$ox"), $(num "$oy"), $(num "$oz")).
              Two curved head-holder shells above 300 HU sit beside the head.
              sha256 $nrrd_sha256

Where it came from
  Debian package $package $deb_version (.deb sha256 $deb_sha256, verified by
  apt against the signed Debian archive), file $inv3_member,
  an InVesalius 3 project (gzip tar). Its matrix.dat (raw little-endian int16, z y x, x fastest) is
  copied unchanged after a NRRD header; shape and spacing are read from its main.plist and checked.

Orientation
  Rows of matrix.dat run towards anterior, hence the row direction (0,-$sy,0) in LPS; slices run
  towards superior. Columns are assumed to run towards the patient's left: the file does not say.

Licence
  GPL-2, InVesalius (Centro de Tecnologia da Informacao Renato Archer); the package's copyright file
  is copied beside this file as copyright. The data is fetched at set-up time and is not part of
  Tessera's sources: do not commit it.
EOF
cp "$work/pkg/usr/share/doc/$package/copyright" "$work/copyright" 2>/dev/null ||
  echo "(the package's copyright file was not found)" >"$work/copyright"
printf 'recipe=%s\nsha256=%s\n' "$recipe" "$nrrd_sha256" >"$work/stamp"

# --- move into place: the stamp last, so it only ever vouches for a complete file ---------------------
rm -f "$stamp"
mv -f "$tmp_nrrd" "$nrrd"
mv -f "$work/README.txt" "$out_dir/README.txt"
mv -f "$work/copyright" "$out_dir/copyright"
mv -f "$work/stamp" "$stamp"
echo "wrote $nrrd ($nx x $ny x $nz int16, spacing $sx x $sy x $sz mm, values $vmin .. $vmax)"
