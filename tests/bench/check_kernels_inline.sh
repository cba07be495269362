#!/usr/bin/env bash
# Build-time guard (ctest, label `speed`, Release builds): the per-pixel code of the CPU
# kernels and of the output encoder must be inlined into their vectorised loops.  It disassembles the kernels' object
# files and fails if a kernel function calls anything but what is allowed below.  When GCC
# stopped inlining lib/model/paper_model.glsl into paper_kernel_row, each pixel became one
# scalar out-of-line call and the kernel 25-30x slower (issue 16); this catches that without
# timing anything.
#   check_kernels_inline.sh build/lib/libvitrail_lib.a     (or the kernels' object files)
set -euo pipefail
objdump=${OBJDUMP:-objdump}
command -v "$objdump" >/dev/null || { echo "check_kernels_inline: $objdump not found" >&2; exit 1; }

# function (demangled name prefix) -> allowed callees (extended regex on the call's target)
# In a portable build each kernel is also compiled for several instruction sets
# (lib/backend/cpu/kernel_targets.hpp): its copies ("[clone .arch_x86_64_v3]" and so on) are
# checked as it is, and its resolver, which asks the CPU what it has once, may call
# __cpu_indicator_init.
resolver='|^__cpu_indicator_init$'
declare -A allowed=(
  ["vitrail::paper_kernel_row("]="^\$$resolver"
  ["vitrail::physical_kernel_row("]="accumulate_bands|^memset\$|^memcpy\$$resolver"
  ["vitrail::(anonymous namespace)::accumulate_bands("]="^\$$resolver"
  # The output encoder: each plane's row (tone map and sRGB per sample) in encode_plane, called
  # once a row and plane; an out-of-line call per sample there cost a 12 MP render half a second.
  ["vitrail::(anonymous namespace)::encode_plane("]="^\$$resolver"
  ["std::_Function_handler<void (int, int), vitrail::(anonymous namespace)::encode_int<"]='encode_plane|^memset$|^memcpy$|^memmove$|^operator new|^operator delete|__throw_length_error'
)
# The kernels' objects: given directly, or taken out of the library archive.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
objects=()
for f in "$@"; do
  case $f in
  *.a)
    for m in paper_kernel.cpp.o physical_kernel.cpp.o encode.cpp.o; do
      if ar t "$f" | grep -qx "$m"; then
        ar p "$f" "$m" >"$scratch/$m"
        objects+=("$scratch/$m")
      fi
    done ;;
  */paper_kernel.cpp.o | */physical_kernel.cpp.o | */encode.cpp.o) objects+=("$f") ;;
  esac
done
declare -A seen=()
status=0
for obj in "${objects[@]}"; do
  # -r: relocations name the target of each call in a relocatable object.
  listing=$("$objdump" -dr --no-show-raw-insn -C "$obj")
  # Each function twice: its copies for x86-64-v2 and above (or its only copy, in a native
  # build), then its baseline copy, "[clone .default]", which may also call floorf: SSE2 has
  # no rounding instruction, so there each pixel's floor is libm's (that copy runs only on
  # CPUs older than x86-64-v2, about 2009).
  for fn in "${!allowed[@]}"; do
   for baseline in 0 1; do
    body=$(awk -v fn="$fn" -v baseline=$baseline '
      /^[0-9a-f]+ <.*>:$/ { inside = index($0, "<" fn) > 0 && (index($0, "[clone .default]") > 0) == baseline; next }
      inside' <<<"$listing")
    [ -n "$body" ] || continue
    seen[$fn]=1
    allow=${allowed[$fn]} which=$fn
    ((baseline == 0)) || { allow+='|^floorf$'; which+=" (its baseline copy)"; }

    # Each call's target: the relocation symbol on the next line, else the operand.
    calls=$(awk '
      /\tcall/ { pending = 1; target = $0; sub(/^[^<]*</, "", target); sub(/>$/, "", target); next }
      pending && /R_X86_64_(PLT32|PC32)/ {
        r = $0; sub(/^.*R_X86_64_(PLT32|PC32)[ \t]+/, "", r); sub(/-0x[0-9a-f]+$/, "", r); print r; pending = 0; next }
      pending { print target; pending = 0 }' <<<"$body" | sort -u)
    while IFS= read -r callee; do
      [ -n "$callee" ] || continue
      if ! grep -Eq "$allow" <<<"$callee"; then
        echo "check_kernels_inline: $which calls $callee (in $obj): the shared model is no longer inlined into the kernel loop" >&2
        status=1
      fi
    done <<<"$calls"
   done
  done
done
for fn in "${!allowed[@]}"; do
  if [ -z "${seen[$fn]:-}" ]; then
    echo "check_kernels_inline: no function '$fn' in the objects given (renamed? update this script)" >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "check_kernels_inline: the kernels call nothing per pixel"
exit $status
