#!/bin/sh
# The strip of the package build (installer/bootstrap.sh package, CMAKE_STRIP): what Debian's dh_strip does
# to a program, which also drops the compiler's .comment section (lintian: binary-has-unneeded-section).
exec strip --remove-section=.comment --remove-section=.note "$@"
