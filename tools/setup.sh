#!/usr/bin/env bash
# Installs the Debian packages the project needs. Idempotent: installs only what is missing.
#   tools/setup.sh            host build, tests and plots
#   tools/setup.sh --all      also the ARM cross toolchain, QEMU, CAN tooling and clang-19 (fuzzing)
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
pkgs=(cmake g++ make pkg-config libeigen3-dev cpputest python3 python3-matplotlib)
if [[ "${1:-}" == "--all" ]]; then
  pkgs+=(gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi
         qemu-system-arm qemu-system-x86 busybox-static cpio can-utils python3-can
         python3-canmatrix libfixmath-dev clang-19 libclang-rt-19-dev libfuzzer-19-dev)
elif [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  awk 'NR > 1 && /^#/ { if (!/SPDX-License-Identifier/) { sub(/^# ?/, ""); print } next } NR > 1 { exit }' "$0"; exit 0
elif [[ $# -gt 0 ]]; then
  echo "usage: tools/setup.sh [--all]" >&2; exit 2
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The VM runner of the CAN tests downloads Debian's kernel package with apt-get: it needs the
# package lists even when every package above is already installed.
need_lists=0
if [[ "${1:-}" == "--all" ]] && ! compgen -G "/var/lib/apt/lists/*Packages*" >/dev/null; then
  need_lists=1
fi
if [[ ${#missing[@]} -eq 0 && $need_lists -eq 0 ]]; then echo "setup: all ${#pkgs[@]} packages present"; exit 0; fi
SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all packages present; fetching the package lists"
  $SUDO apt-get update -q
  exit 0
fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
