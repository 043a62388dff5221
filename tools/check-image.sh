#!/usr/bin/env bash
# Checks a built firmware image (ELF) for what docs/architecture.md ("Rules") forbids in an
# image, and prints its footprint.
#   tools/check-image.sh IMAGE.elf
# Fails (exit 1, one line per finding on stderr) if the image contains
#   - soft-double helpers (__aeabi_dadd, __aeabi_f2d, __adddf3, ...): double arithmetic, which
#     neither the Cortex-M4F (single-precision FPU) nor the Cortex-M3 has in hardware;
#   - double-precision libm entry points (sin, pow, sqrt, ...);
#   - heap symbols (malloc, free, _sbrk, operator new/delete), defined or referenced.
# Exit 2 on usage errors. Uses arm-none-eabi-nm (override with NM=...).
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
NM=${NM:-arm-none-eabi-nm}
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  awk 'NR > 1 && /^#/ { if (!/SPDX-License-Identifier/) { sub(/^# ?/, ""); print } next } NR > 1 { exit }' "$0"; exit 0
fi
if [[ $# -ne 1 || ! -f "$1" ]]; then
  echo "usage: tools/check-image.sh IMAGE.elf" >&2; exit 2
fi
image=$1
name=$(basename "$image")
syms=$("$NM" --format=posix "$image" | awk '{print $1}')

soft_double='^(__aeabi_(dadd|dsub|drsub|dmul|ddiv|dneg|dcmp(eq|lt|le|ge|gt|un)|cdcmp(eq|le)|cdrcmple|d2(f|iz|uiz|lz|ulz|h)|f2d|h2d|i2d|ui2d|l2d|ul2d)|__(add|sub|mul|div|neg)df3|__(eq|ne|lt|le|gt|ge|un)df2|__extendsfdf2|__truncdfsf2|__truncdfhf2|__fix(uns)?df[sdt]i|__float(un)?[sdt]idf)$'
# Double libm functions, as newlib names them (the float versions end in 'f').
libm_double='^(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|sqrt|cbrt|hypot|fmod|floor|ceil|round|trunc|fabs|ldexp|frexp|modf|__ieee754_[a-z0-9]+[^f])$'
heap='^(malloc|free|calloc|realloc|reallocarray|memalign|aligned_alloc|posix_memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|_sbrk_r|__wrap_[A-Za-z_0-9]+|_Zn[wa]j.*|_Zd[la]Pv.*)$'

status=0
report() {  # kind regex
  local found
  found=$(grep -E "$2" <<<"$syms" | sort -u | tr '\n' ' ' || true)
  if [[ -n "$found" ]]; then
    echo "check-image.sh: $name: $1: $found" >&2
    status=1
  fi
}
report "uses double arithmetic (soft-double helpers)" "$soft_double"
report "uses double-precision libm" "$libm_double"
report "uses the heap" "$heap"

# Footprint: flash = everything loaded into CODE (text, rodata, tables, .data init image);
# RAM = .data + .bss + the reserved main stack.
read -r text data bss _ < <(arm-none-eabi-size -B "$image" | awk 'NR==2{print $1, $2, $3}')
stack=$(( 16#$("$NM" "$image" | awk '$3=="__stack_size__"{print $1}' | head -1 || echo 0) ))
if [[ $status -ne 0 ]]; then
  echo "check-image.sh: $name: FAILED" >&2
  exit 1
fi
echo "check-image.sh: $name: ok; flash $((text + data)) B, RAM $((data + bss)) B (of which stack $stack B); no double, no heap"
