#!/bin/sh
# Fails when the libraries given hold a fused multiply-add instruction (x86 vfmadd..., vfnmsub...,
# vfmaddsub...; fmadd/fmsub and AArch64's vector fmla/fmls elsewhere), or when objdump cannot
# disassemble them: the instruction-set clones must round as the baseline does (CMakeLists.txt,
# -ffp-contract=off).
# Usage: no_fused_multiply_add.sh OBJDUMP LIBRARY...
set -u
objdump=$1
shift
listing=$("$objdump" -d --no-show-raw-insn "$@") || { echo "objdump failed on $*" >&2; exit 1; }
[ -n "$listing" ] || { echo "objdump printed nothing for $*" >&2; exit 1; }
found=$(printf '%s\n' "$listing" | grep -E -c ':[[:space:]]+(v?fn?m(add|sub)|fml[as])')
if [ "$found" -ne 0 ]; then
  echo "$found fused multiply-add instructions in $*:" >&2
  printf '%s\n' "$listing" | grep -E ':[[:space:]]+(v?fn?m(add|sub)|fml[as])' | head -5 >&2
  exit 1
fi
