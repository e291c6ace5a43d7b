#!/usr/bin/env bash
# The .deb as a user gets it: cpack builds it from this build tree, dpkg-deb
# unpacks it into a scratch root, and the unpacked binary runs from another
# folder: --version names a commit, a shipped example verifies, the man page
# and the bash completion are where man and bash look. Depends names the
# package of every shared library the binary links (none of GiNaC, CLN or
# GMP when they are linked statically).
#
# Usage: install_deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out" > "$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; fail "cpack failed"; }
deb=$(ls "$scratch"/out/*.deb)
dpkg-deb -x "$deb" "$scratch/root"
root=$scratch/root

for file in usr/bin/derivcheck usr/share/man/man1/derivcheck.1.gz \
            usr/share/bash-completion/completions/derivcheck \
            usr/share/doc/derivcheck/README.md usr/share/doc/derivcheck/derivation.schema.json \
            usr/share/doc/derivcheck/examples/tewinkel-1963-spherical.toml; do
  [ -f "$root/$file" ] || fail "the package has no /$file"
done
if dpkg-deb -c "$deb" | grep -E '(/tests?/|_test|derivcheck_docs|\.a$)'; then
  fail "the package holds test or build files"
fi

# Depends: the package of each linked library (libginac11 for libginac.so.11, ...).
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
resolved=$(ldd "$root/usr/bin/derivcheck")
for library in $(readelf -d "$root/usr/bin/derivcheck" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p'); do
  # "libc.so.6 => /lib/..." for most; the dynamic loader is listed by its
  # path alone ("/lib64/ld-linux-x86-64.so.2 (0x...)").
  path=$(awk -v lib="$library" '$1 == lib && $2 == "=>" { print $3 }
                                $1 ~ "/" lib "$" { print $1 }' <<< "$resolved" | head -n 1)
  [ -n "$path" ] || fail "ldd does not resolve $library"
  package=$( (dpkg -S "$path" || dpkg -S "$(realpath "$path")") 2>/dev/null | head -n 1 | cut -d: -f1)
  [ -n "$package" ] || fail "no installed package holds $library"
  [[ ", $depends," == *", $package "* || ", $depends," == *", $package,"* ]] ||
    fail "Depends ($depends) does not name $package, which holds $library"
done

mkdir "$scratch/elsewhere"
cd "$scratch/elsewhere"
version=$("$root/usr/bin/derivcheck" --version)
[[ $version =~ ^derivcheck\ [0-9.]+\ \(commit\ [0-9a-z.-]+\)$ ]] || fail "--version printed '$version'"
"$root/usr/bin/derivcheck" verify "$root/usr/share/doc/derivcheck/examples/harris-1962-matrix-product.toml" \
  > verify.out || fail "verify of the shipped example exited $?: $(cat verify.out)"
grep -q ': PROVED$' verify.out || fail "verify printed $(cat verify.out)"
"$root/usr/bin/derivcheck" new spherical --sequence zyx --angles psi,theta,phi > my.toml
"$root/usr/bin/derivcheck" verify my.toml > /dev/null || fail "new, then verify, exited $?"

zcat "$root/usr/share/man/man1/derivcheck.1.gz" | grep -q '^\.SH EXIT STATUS' || fail "no man page"
MANPATH="$root/usr/share/man" man -w derivcheck | grep -q "$root" || fail "man does not find the page"

# shellcheck disable=SC1091
source "$root/usr/share/bash-completion/completions/derivcheck"
complete_words() { COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=(); _derivcheck; echo "${COMPREPLY[*]}"; }
[ "$(complete_words derivcheck ver)" = verify ] || fail "completion of 'ver': $(complete_words derivcheck ver)"
[[ " $(complete_words derivcheck verify --format '') " == *" sarif "* ]] || fail "no completion of --format"
[ "$(complete_words derivcheck new s)" = "spherical substitution" ] || fail "completion of new's method"
echo "ok: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
