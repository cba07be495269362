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
declare -A allowed=(
  ["vitrail::paper_kernel_row("]='^$'
  ["vitrail::physical_kernel_row("]='accumulate_bands|^memset$|^memcpy$'
  ["vitrail::(anonymous namespace)::accumulate_bands("]='^$'
  # The output encoder's rows (tone map and sRGB per sample): an out-of-line call there cost
  # a 12 MP render half a second.
  ["std::_Function_handler<void (int, int), vitrail::(anonymous namespace)::encode_int<"]='^memset$|^memcpy$|^memmove$|^operator new|^operator delete|__throw_length_error'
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
  for fn in "${!allowed[@]}"; do
    body=$(awk -v fn="$fn" '
      /^[0-9a-f]+ <.*>:$/ { inside = index($0, "<" fn) > 0; next }
      inside' <<<"$listing")
    [ -n "$body" ] || continue
    seen[$fn]=1
    # Each call's target: the relocation symbol on the next line, else the operand.
    calls=$(awk '
      /\tcall/ { pending = 1; target = $0; sub(/^[^<]*</, "", target); sub(/>$/, "", target); next }
      pending && /R_X86_64_(PLT32|PC32)/ {
        r = $0; sub(/^.*R_X86_64_(PLT32|PC32)[ \t]+/, "", r); sub(/-0x[0-9a-f]+$/, "", r); print r; pending = 0; next }
      pending { print target; pending = 0 }' <<<"$body" | sort -u)
    while IFS= read -r callee; do
      [ -n "$callee" ] || continue
      if ! grep -Eq "${allowed[$fn]}" <<<"$callee"; then
        echo "check_kernels_inline: $fn calls $callee (in $obj): the shared model is no longer inlined into the kernel loop" >&2
        status=1
      fi
    done <<<"$calls"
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
