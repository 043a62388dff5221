#!/usr/bin/env bash
# Installs the Debian packages the project needs. Idempotent: installs only what is missing.
#   tools/setup.sh            host build, tests and plots
#   tools/setup.sh --all      also the ARM cross toolchain, QEMU and CAN tooling
set -euo pipefail
pkgs=(cmake g++ make pkg-config libeigen3-dev cpputest python3 python3-matplotlib)
if [[ "${1:-}" == "--all" ]]; then
  pkgs+=(gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi
         qemu-system-arm qemu-system-x86 busybox-static cpio can-utils python3-can
         python3-canmatrix libfixmath-dev)
elif [[ $# -gt 0 ]]; then
  echo "usage: tools/setup.sh [--all]" >&2; exit 2
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then echo "setup: all ${#pkgs[@]} packages present"; exit 0; fi
echo "setup: installing ${missing[*]}"
SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
