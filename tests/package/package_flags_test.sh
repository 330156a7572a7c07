#!/usr/bin/env bash
# test_package_flags: the flags installer/bootstrap.sh's package build takes from dpkg-buildflags (hardening
# =+all) hold every hardening flag lintian checks for (fortify, stack protector, relro, bindnow) and not
# dpkg's -g/-O2; and its strip (installer/strip-like-dh.sh) leaves no .comment section in a program linked
# with the C runtime (lintian: binary-has-unneeded-section). Argument: the source tree.
set -euo pipefail
src=$1
if ! command -v dpkg-buildflags >/dev/null; then
  echo "dpkg-buildflags (package dpkg-dev) is missing"
  exit 77
fi
eval "$(sed -n '/^package_flags()/,/^}/p' "$src/installer/bootstrap.sh")"
compile="$(package_flags CPPFLAGS) $(package_flags CXXFLAGS)"
link=$(package_flags LDFLAGS)
status=0
has() { # has FLAGS FLAG...
  local flags=" $1 " f
  shift
  for f in "$@"; do
    case "$flags" in *" $f "*) ;; *) echo "missing $f in: $flags"; status=1 ;; esac
  done
}
lacks() {
  local flags=" $1 " f
  shift
  for f in "$@"; do
    case "$flags" in *" $f "*) echo "unexpected $f in: $flags"; status=1 ;; esac
  done
}
has "$compile" -D_FORTIFY_SOURCE=2 -fstack-protector-strong -Wformat -Werror=format-security
has "$link" -Wl,-z,relro -Wl,-z,now
lacks "$compile" -g -O2

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '#include <stdio.h>\nint main(void) { puts("x"); return 0; }\n' >"$work/p.c"
# shellcheck disable=SC2086
cc $compile -O2 -fno-ident $link "$work/p.c" -o "$work/p"
readelf -S "$work/p" | grep -q '\.comment' || { echo "the test program has no .comment to strip"; status=1; }
readelf -d "$work/p" | grep -q 'BIND_NOW\|FLAGS.*NOW' || { echo "-Wl,-z,now did not give BIND_NOW"; status=1; }
"$src/installer/strip-like-dh.sh" "$work/p"
if readelf -S "$work/p" | grep -q '\.comment'; then
  echo "installer/strip-like-dh.sh left a .comment section"
  status=1
fi
"$work/p" >/dev/null || { echo "the stripped program does not run"; status=1; }
exit $status
