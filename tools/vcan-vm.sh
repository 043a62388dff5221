#!/usr/bin/env bash
# Runs a command inside a throwaway qemu VM (TCG) whose kernel has a real SocketCAN vcan interface.
# The guest boots Debian's stock kernel with a busybox initramfs, mounts this host's root read-only
# over 9p, chroots into it and runs COMMAND there, so every host binary runs unchanged.
# See usage() for the contract; exit status 77 means "cannot run here" (CTest SKIP_RETURN_CODE).
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail

readonly kSkip=77 kUsage=2 kTimeout=124 kInfra=125
# Modules the guest needs, dependencies resolved from each .ko's modinfo; built-ins are skipped.
readonly kRequiredModules=(can can-raw vcan virtio_pci 9pnet_virtio 9p)
readonly kOptionalModules=(can-dev can-bcm can-gw can-isotp can-j1939 vxcan overlay)
# Bump when the initramfs layout or init script changes, so cached images are rebuilt.
readonly kInitVersion=4

me=vcan-vm

usage() {
  cat <<'EOF'
usage: tools/vcan-vm.sh [options] -- COMMAND [ARGS...]

Boots a throwaway VM (qemu-system-x86_64, TCG) with Debian's stock kernel, creates a real
SocketCAN vcan interface in it, mounts this host's root read-only and runs COMMAND there in the
current directory, as root. COMMAND's stdout and stderr appear on this host's stdout and stderr.

options:
  --iface NAME     vcan interface to create in the guest (default vcan0; repeat for more)
  --out DIR        host directory mounted writable in the guest at the same path; COMMAND finds
                   it in $AUV_VM_OUT (default: a temporary directory, deleted afterwards)
  --timeout S      wall-clock limit for boot + COMMAND + shutdown, seconds (default 300)
  --memory MB      guest memory (default 1024)
  --cpus N         guest CPUs (default 1)
  --verbose        also print the guest's kernel/init console and timings on stderr
  --prepare        only download the kernel and build the initramfs into the cache, then exit
  -h, --help       this text

guest environment: the host's environment (less session-specific variables such as
SSH_AUTH_SOCK, DISPLAY, XDG_RUNTIME_DIR), plus AUV_VM=1, AUV_VM_OUT=<out dir>,
AUV_VM_IFACE=<first iface>. / is read-only. /tmp shows the host's /tmp with a throwaway tmpfs
layered on top (writes stay in the guest); /run and /dev/shm are empty tmpfs, /dev is devtmpfs,
/proc and /sys are mounted. HOME is the host's, read-only. stdin is /dev/null. Only --out
DIR carries files back to the host. A working directory under /run is not visible in the guest.

cache: ${AUV_VCAN_VM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/auv-vcan-vm} holds the kernel
package (fetched once with apt-get download) and the initramfs. The kernel is the package that
linux-image-amd64 depends on, or $AUV_VCAN_VM_KERNEL_PKG; once cached it is reused offline.
$AUV_VCAN_VM_QEMU names another qemu-system-x86_64 binary.

exit status: COMMAND's exit status; 77 if something needed is missing (one line says what);
124 on timeout; 125 if the VM failed before COMMAND's status came back; 2 on bad usage.
EOF
}

die() { echo "$me: $2" >&2; exit "$1"; }
skip() { die "$kSkip" "skip: $1"; }
log() { if [[ $verbose -eq 1 ]]; then echo "$me: $*" >&2; fi; }

ifaces=()
out_dir=""
timeout_s=300
memory_mb=1024
cpus=1
verbose=0
prepare_only=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --iface) [[ $# -ge 2 ]] || die "$kUsage" "--iface needs a name"; ifaces+=("$2"); shift 2 ;;
    --out) [[ $# -ge 2 ]] || die "$kUsage" "--out needs a directory"; out_dir=$2; shift 2 ;;
    --timeout) [[ $# -ge 2 ]] || die "$kUsage" "--timeout needs seconds"; timeout_s=$2; shift 2 ;;
    --memory) [[ $# -ge 2 ]] || die "$kUsage" "--memory needs MB"; memory_mb=$2; shift 2 ;;
    --cpus) [[ $# -ge 2 ]] || die "$kUsage" "--cpus needs a count"; cpus=$2; shift 2 ;;
    --verbose) verbose=1; shift ;;
    --prepare) prepare_only=1; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) usage >&2; die "$kUsage" "unknown argument '$1' (COMMAND goes after --)" ;;
  esac
done
[[ ${#ifaces[@]} -gt 0 ]] || ifaces=(vcan0)
for i in "${ifaces[@]}"; do
  [[ $i =~ ^[A-Za-z0-9_.-]{1,15}$ ]] || die "$kUsage" "bad interface name '$i'"
done
for n in "$timeout_s" "$memory_mb" "$cpus"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || die "$kUsage" "'$n' is not a positive integer"
done
if [[ $prepare_only -eq 0 && $# -eq 0 ]]; then
  usage >&2; die "$kUsage" "no COMMAND given"
fi

# --- prerequisites -------------------------------------------------------------------------------
qemu=$(command -v "${AUV_VCAN_VM_QEMU:-qemu-system-x86_64}" || true)
[[ -n $qemu ]] || skip "${AUV_VCAN_VM_QEMU:-qemu-system-x86_64} not found (apt-get install qemu-system-x86)"
# A dynamically linked busybox cannot run in the initramfs, which has no libc: look for an ELF
# program header of type PT_INTERP (3) in a 64-bit little-endian executable.
is_static_elf() {
  local f=$1 phoff phentsize phnum i type
  [[ $(od -An -tx1 -N5 "$f" 2>/dev/null | tr -d ' \n') == 7f454c4602 ]] || return 1
  phoff=$(od -An -tu8 -j32 -N8 "$f" | tr -d ' ')
  phentsize=$(od -An -tu2 -j54 -N2 "$f" | tr -d ' ')
  phnum=$(od -An -tu2 -j56 -N2 "$f" | tr -d ' ')
  for ((i = 0; i < phnum; i++)); do
    type=$(od -An -tu4 -j$((phoff + i * phentsize)) -N4 "$f" | tr -d ' ')
    [[ $type -ne 3 ]] || return 1
  done
}
busybox=""
for b in /bin/busybox /usr/bin/busybox "$(command -v busybox || true)"; do
  if [[ -n $b && -x $b ]] && is_static_elf "$b"; then busybox=$b; break; fi
done
[[ -n $busybox ]] || skip "no static busybox found (apt-get install busybox-static)"
for tool in cpio gzip dpkg-deb flock timeout sha256sum; do
  command -v "$tool" >/dev/null || skip "$tool not found"
done

cache=${AUV_VCAN_VM_CACHE:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/auv-vcan-vm}
mkdir -p "$cache" || skip "cannot create cache directory $cache"

# --- kernel: download once, keep vmlinuz and the modules we need ---------------------------------
# Bump when the layout of an unpacked kernel directory changes, so caches are unpacked again.
readonly kKernelLayout=2

# Under TCG, decompressing an xz bzImage and SeaBIOS's real-mode boot take seconds; a kernel
# built with CONFIG_PVH boots straight from its uncompressed ELF. $1 = bzImage, $2 = output.
extract_vmlinux() {
  local img=$1 dst=$2 off magic tool
  for magic in 'xz:\xfd7zXZ\x00' 'zstd:\x28\xb5\x2f\xfd' 'gzip:\x1f\x8b\x08'; do
    tool=${magic%%:*}
    command -v "$tool" >/dev/null || continue
    while IFS=: read -r off _; do
      case "$tool" in
        xz) tail -c +$((off + 1)) "$img" | xz -dc --single-stream >"$dst" 2>/dev/null ;;
        zstd) tail -c +$((off + 1)) "$img" | zstd -qdc >"$dst" 2>/dev/null ;;
        gzip) tail -c +$((off + 1)) "$img" | gzip -dc >"$dst" 2>/dev/null ;;
      esac
      [[ $(od -An -tx1 -N4 "$dst" 2>/dev/null | tr -d ' \n') == 7f454c46 ]] && return 0
    done < <(LC_ALL=C grep -obUaP "${magic#*:}" "$img" 2>/dev/null | head -n 5)
  done
  rm -f "$dst"
  return 1
}
# Modules as shipped may be .ko.xz/.ko.zst; busybox insmod wants plain .ko, so decompress here.
unpack_kernel() {  # $1 = .deb, $2 = target dir
  local deb=$1 dst=$2 x kver mdir
  x=$(mktemp -d "$cache/unpack.XXXXXX")
  dpkg-deb -x "$deb" "$x" || { rm -rf "$x"; skip "cannot unpack $deb"; }
  kver=$(find "$x/lib/modules" -mindepth 1 -maxdepth 1 -printf '%f\n' 2>/dev/null | head -n 1)
  [[ -n $kver && -f $x/boot/vmlinuz-$kver ]] || { rm -rf "$x"; skip "$deb has no kernel image"; }
  mdir=$x/lib/modules/$kver
  rm -rf "$dst.tmp"; mkdir -p "$dst.tmp/modules"
  cp "$x/boot/vmlinuz-$kver" "$dst.tmp/vmlinuz"
  if grep -qs '^CONFIG_PVH=y' "$x/boot/config-$kver"; then
    extract_vmlinux "$x/boot/vmlinuz-$kver" "$dst.tmp/vmlinux" || true
  fi
  echo "$kKernelLayout" >"$dst.tmp/layout"
  cp "$mdir/modules.builtin" "$dst.tmp/modules.builtin" 2>/dev/null || : >"$dst.tmp/modules.builtin"
  echo "$kver" >"$dst.tmp/kver"
  basename "$deb" .deb >"$dst.tmp/package"
  # Index every module of the subsystems we care about: name<TAB>deps.
  local f base name
  while IFS= read -r -d '' f; do
    base=${f##*/}; name=${base%%.ko*}
    case "$base" in
      *.ko) cp "$f" "$dst.tmp/modules/$name.ko" ;;
      *.ko.xz) xz -dc "$f" >"$dst.tmp/modules/$name.ko" ;;
      *.ko.zst) zstd -qdc "$f" >"$dst.tmp/modules/$name.ko" ;;
      *.ko.gz) gzip -dc "$f" >"$dst.tmp/modules/$name.ko" ;;
      *) continue ;;
    esac
  done < <(find "$mdir/kernel/net/can" "$mdir/kernel/drivers/net/can" "$mdir/kernel/drivers/virtio" \
             "$mdir/kernel/net/9p" "$mdir/kernel/fs/9p" "$mdir/kernel/fs/netfs" \
             "$mdir/kernel/fs/fscache" "$mdir/kernel/fs/overlayfs" -name '*.ko*' -print0 2>/dev/null)
  rm -rf "$x" "$dst"
  mv "$dst.tmp" "$dst"
}

# Everything below that writes the cache runs under one lock: parallel CTest jobs share it.
exec 9>"$cache/.lock"
flock 9

kdir=""
if [[ -n ${AUV_VCAN_VM_KERNEL_PKG:-} ]]; then
  kpkg=$AUV_VCAN_VM_KERNEL_PKG
elif [[ -f $cache/kernel-pkg ]]; then
  kpkg=$(<"$cache/kernel-pkg")
else
  command -v apt-cache >/dev/null || skip "apt-cache not found, cannot pick a Debian kernel package"
  kpkg=$(apt-cache depends linux-image-amd64 2>/dev/null \
           | awk '$1 == "Depends:" && $2 ~ /^linux-image-/ { print $2; exit }')
  [[ -n $kpkg ]] || skip "apt-cache knows no linux-image-amd64 (run 'apt-get update')"
fi
[[ $kpkg =~ ^linux-image-[A-Za-z0-9.+~-]+$ ]] || die "$kUsage" "bad kernel package name '$kpkg'"
kdir=$cache/$kpkg
cached_deb() { compgen -G "$cache/${kpkg}_*.deb" | head -n 1 || true; }
if [[ ! -f $kdir/vmlinuz || $(cat "$kdir/layout" 2>/dev/null) != "$kKernelLayout" ]]; then
  deb=$(cached_deb)
  if [[ -z $deb ]]; then
    command -v apt-get >/dev/null || skip "apt-get not found, cannot download $kpkg"
    echo "$me: downloading $kpkg into $cache (once)" >&2
    dl=$(mktemp -d "$cache/download.XXXXXX")
    if ! (cd "$dl" && apt-get download -q "$kpkg" >"$dl.log" 2>&1); then
      why=$(grep -m1 -E '^(E|Err):' "$dl.log" || tail -n 1 "$dl.log")
      rm -rf "$dl" "$dl.log"
      skip "apt-get download $kpkg failed: $why"
    fi
    mv "$dl"/*.deb "$cache/"
    rm -rf "$dl" "$dl.log"
    deb=$(cached_deb)
  fi
  unpack_kernel "$deb" "$kdir"
  echo "$kpkg" >"$cache/kernel-pkg"
fi
kver=$(<"$kdir/kver")
kpkg_version=$(cat "$kdir/package" 2>/dev/null || echo "$kpkg")
kernel_image=$kdir/vmlinuz
if [[ -f $kdir/vmlinux ]]; then kernel_image=$kdir/vmlinux; fi

# --- initramfs -----------------------------------------------------------------------------------
# Resolves module load order from the "depends=" field of each module's .modinfo section.
mod_deps() { tr '\0' '\n' <"$kdir/modules/$1.ko" | sed -n 's/^depends=//p' | head -n 1 | tr ',' ' '; }
is_builtin() { grep -qE "/$1\.ko(\.[a-z]+)?$" "$kdir/modules.builtin"; }
declare -A mod_seen=()
mod_order=()
add_module() {  # $1 = name, $2 = required (1) or optional (0)
  local m=$1 alt d
  [[ -z ${mod_seen[$m]:-} ]] || return 0
  mod_seen[$m]=1
  if [[ ! -f $kdir/modules/$m.ko ]]; then
    alt=${m//_/-}; [[ -f $kdir/modules/$alt.ko ]] || alt=${m//-/_}
    if [[ -f $kdir/modules/$alt.ko ]]; then m=$alt
    elif is_builtin "$m" || is_builtin "${m//_/-}" || is_builtin "${m//-/_}"; then return 0
    elif [[ $2 -eq 1 ]]; then skip "kernel $kver has no module $m (neither .ko nor built in)"
    else return 0
    fi
  fi
  for d in $(mod_deps "$m"); do add_module "$d" "$2"; done
  mod_order+=("$m")
}
# The resolved order is cached per module list; resolving costs a second on a loaded machine.
order_file=$kdir/modules.load-$(echo "${kRequiredModules[*]} / ${kOptionalModules[*]}" | sha256sum | cut -c1-12)
if [[ -f $order_file ]]; then
  mapfile -t mod_order <"$order_file"
else
  for m in "${kRequiredModules[@]}"; do add_module "$m" 1; done
  for m in "${kOptionalModules[@]}"; do add_module "$m" 0; done
  printf '%s\n' "${mod_order[@]}" >"$order_file.tmp"
  mv "$order_file.tmp" "$order_file"
fi

# The init script, PID 1 in the guest. Per-run parameters come from the "auvctl" 9p share.
init_script=$(cat <<'INIT'
#!/bin/busybox sh
export PATH=/bin
/bin/busybox --install -s /bin
mkdir -p /proc /sys /dev /newroot /ctl
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
exec </dev/null >/dev/console 2>&1
say() { echo "vcan-vm-init: $*"; }
halt_now() { sync; poweroff -f; sleep 5; }
for m in $(cat /modules.order); do
  insmod "/lib/modules/$m.ko" || say "insmod $m failed"
done
o9p=trans=virtio,version=9p2000.L,msize=512000
mount -t 9p -o "$o9p" auvctl /ctl || { say "cannot mount control share"; halt_now; }
. /ctl/params
ip link set up lo
for i in $AUV_IFACES; do
  ip link add dev "$i" type vcan && ip link set up "$i" || say "cannot create $i"
done
mount -t 9p -o "$o9p,ro,cache=loose" hostroot /newroot || { say "cannot mount host root"; halt_now; }
r=/newroot
mount -t devtmpfs devtmpfs $r/dev
mkdir -p $r/dev/pts $r/dev/shm
mount -t devpts -o newinstance,ptmxmode=0666 devpts $r/dev/pts
mount -t tmpfs -o mode=1777 tmpfs $r/dev/shm
mount -t proc proc $r/proc
mount -t sysfs sysfs $r/sys
# /tmp: the host's /tmp as a read-only lower layer under a tmpfs, so a working directory there
# stays visible; writes land in the tmpfs and vanish with the VM. Plain tmpfs if overlay fails.
mkdir -p /ovl && mount -t tmpfs tmpfs /ovl && mkdir -p /ovl/up /ovl/work && chmod 1777 /ovl/up
mount -t overlay -o lowerdir=$r/tmp,upperdir=/ovl/up,workdir=/ovl/work overlay $r/tmp ||
  mount -t tmpfs -o mode=1777 tmpfs $r/tmp
mount -t tmpfs -o mode=0755 tmpfs $r/run
mkdir -p $r/run/auv-vm/ctl
mount -o move /ctl $r/run/auv-vm/ctl
mkdir -p "$r$AUV_OUT" 2>/dev/null
mount -t 9p -o "$o9p" auvout "$r$AUV_OUT" || { say "cannot mount out share"; halt_now; }
stty -F /dev/ttyS1 -opost 2>/dev/null
stty -F /dev/ttyS2 -opost 2>/dev/null
cut -d' ' -f1 /proc/uptime >$r/run/auv-vm/ctl/boot_s
# COMMAND writes into pipes, as under CTest on the host, not into the serial ttys: a tty would
# switch on colours and pagers. Two cats copy the pipes to the ports the host reads.
mkfifo /out.fifo /err.fifo
cat /out.fifo >/dev/ttyS1 &
cat_out=$!
cat /err.fifo >/dev/ttyS2 &
cat_err=$!
chroot $r /bin/bash /run/auv-vm/ctl/run.sh </dev/null >/out.fifo 2>/err.fifo
rc=$?
stop_others() {
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    case " 1 $cat_out $cat_err " in *" $p "*) ;; *) kill "-$1" "$p" 2>/dev/null ;; esac
  done
}
stop_others TERM; sleep 0.2; stop_others KILL
wait $cat_out $cat_err
cut -d' ' -f1 /proc/uptime >$r/run/auv-vm/ctl/end_s
echo "$rc" >$r/run/auv-vm/ctl/rc
sync
umount "$r$AUV_OUT" $r/run/auv-vm/ctl 2>/dev/null
halt_now
INIT
)

bb_sum=$(sha256sum "$busybox" | cut -c1-16)
init_sum=$(printf '%s\n%s\n%s\n' "$kInitVersion" "$init_script" "${mod_order[*]}" | sha256sum | cut -c1-16)
initrd=$kdir/initrd-$init_sum-$bb_sum.cpio.gz
if [[ ! -f $initrd ]]; then
  log "building $initrd"
  t=$(mktemp -d "$cache/initrd.XXXXXX")
  mkdir -p "$t/bin" "$t/lib/modules"
  cp "$busybox" "$t/bin/busybox"
  printf '%s\n' "$init_script" >"$t/init"
  chmod 0755 "$t/init"
  for m in "${mod_order[@]}"; do cp "$kdir/modules/$m.ko" "$t/lib/modules/"; done
  printf '%s\n' "${mod_order[@]}" >"$t/modules.order"
  (cd "$t" && find . -print0 | cpio --null -o -H newc --quiet | gzip -1 >"$initrd.tmp")
  mv "$initrd.tmp" "$initrd"
  rm -rf "$t"
  find "$kdir" -maxdepth 1 -name 'initrd-*.cpio.gz' ! -path "$initrd" -delete
fi
flock -u 9; exec 9>&-

if [[ $prepare_only -eq 1 ]]; then
  echo "$me: ready: $kpkg_version, $initrd"
  exit 0
fi

# --- one run -------------------------------------------------------------------------------------
run=$(mktemp -d "${TMPDIR:-/tmp}/vcan-vm.XXXXXX")
own_out=0
if [[ -z $out_dir ]]; then out_dir=$run/out; own_out=1; fi
mkdir -p "$out_dir"
out_dir=$(cd -- "$out_dir" && pwd -P)
# shellcheck disable=SC2317  # called by the EXIT trap
cleanup() {
  rm -rf "$run/ctl" "$run/console.log" "$run/stdout.fifo" "$run/stderr.fifo"
  if [[ $own_out -eq 1 ]]; then rm -rf "$out_dir"; fi
  rmdir "$run" 2>/dev/null || true
}
trap cleanup EXIT
mkdir -p "$run/ctl"
cwd=$(pwd -P)

case "$out_dir" in
  /) die "$kUsage" "--out / is not allowed" ;;
esac

{
  printf 'AUV_IFACES=%q\n' "${ifaces[*]}"
  printf 'AUV_OUT=%q\n' "$out_dir"
} >"$run/ctl/params"

{
  echo '# generated by vcan-vm.sh'
  while IFS= read -r name; do
    case "$name" in
      SSH_AUTH_SOCK|SSH_AGENT_PID|DBUS_SESSION_BUS_ADDRESS|XDG_RUNTIME_DIR|DISPLAY|WAYLAND_DISPLAY|\
      XAUTHORITY|TMPDIR|PWD|OLDPWD|SHLVL|_|BASH_*|COLUMNS|LINES) continue ;;
    esac
    [[ $name =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || continue
    printf 'export %s=%q\n' "$name" "${!name}"
  done < <(compgen -e)
  [[ -n ${PATH:-} ]] || echo 'export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin'
  [[ -n ${HOME:-} ]] || echo 'export HOME=/root'
  echo 'export TMPDIR=/tmp AUV_VM=1'
  printf 'export AUV_VM_OUT=%q AUV_VM_IFACE=%q\n' "$out_dir" "${ifaces[0]}"
  printf 'cd -- %q 2>/dev/null || { echo "vcan-vm: working directory %s is not visible in the guest" >&2; exit %d; }\n' \
    "$cwd" "${cwd//%/%%}" "$kInfra"
  printf 'exec'; printf ' %q' "$@"; printf '\n'
} >"$run/ctl/run.sh"

# shellcheck disable=SC2054  # qemu option values are comma-separated by design
qemu_args=(
  -machine pc -accel tcg -cpu max -smp "$cpus" -m "$memory_mb"
  -nodefaults -no-user-config -display none -no-reboot
  -kernel "$kernel_image" -initrd "$initrd"
  -append "console=ttyS0 quiet loglevel=4 panic=-1 rdinit=/init"
  -chardev "file,id=con,path=$run/console.log" -serial chardev:con
  -chardev "file,id=cout,path=$run/stdout.fifo" -serial chardev:cout
  -chardev "file,id=cerr,path=$run/stderr.fifo" -serial chardev:cerr
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap
  -virtfs "local,path=$run/ctl,mount_tag=auvctl,security_model=none,multidevs=remap"
  -virtfs "local,path=$out_dir,mount_tag=auvout,security_model=none,multidevs=remap"
)
log "kernel $kpkg_version (${kernel_image##*/}), ifaces ${ifaces[*]}, out $out_dir, timeout ${timeout_s}s"
# qemu writes COMMAND's output into FIFOs that cat copies to our own stdout/stderr: a chardev
# that reopened /dev/fd/1 would get its own file offset and overwrite a log file's contents.
mkfifo "$run/stdout.fifo" "$run/stderr.fifo"
cat "$run/stdout.fifo" &
cat_out=$!
cat "$run/stderr.fifo" >&2 &
cat_err=$!
t0=$(date +%s.%N)
# timeout(1) puts qemu in its own process group, out of reach of Ctrl-C and of a kill aimed at
# ours: forward those signals so that qemu never outlives this script.
timeout -k 5 "$timeout_s" "$qemu" "${qemu_args[@]}" </dev/null &
qemu_pid=$!
trap 'kill -TERM "$qemu_pid" 2>/dev/null; interrupted=1' INT TERM HUP
interrupted=0
set +e
wait "$qemu_pid"
qemu_rc=$?
while kill -0 "$qemu_pid" 2>/dev/null; do wait "$qemu_pid"; qemu_rc=$?; done
set -e
trap - INT TERM HUP
# If qemu never opened a FIFO (it failed early), a read-write open, which does not block,
# and its close give that reader its end of file.
for f in stdout stderr; do exec 3<>"$run/$f.fifo"; exec 3>&-; done
wait "$cat_out" "$cat_err" || true
t1=$(date +%s.%N)

if [[ $verbose -eq 1 && -f $run/console.log ]]; then
  sed 's/^/[guest console] /' "$run/console.log" >&2
fi
if [[ -f $run/ctl/boot_s && -f $run/ctl/end_s ]]; then
  log "$(awk -v b="$(<"$run/ctl/boot_s")" -v e="$(<"$run/ctl/end_s")" -v t0="$t0" -v t1="$t1" \
    'BEGIN { printf "guest boot %.2f s, command %.2f s, wall %.2f s", b, e - b, t1 - t0 }')"
fi
if [[ $interrupted -eq 1 ]]; then
  die 130 "interrupted; VM stopped"
fi
if [[ $qemu_rc -eq 124 || $qemu_rc -eq 137 ]]; then
  die "$kTimeout" "timed out after ${timeout_s}s (boot + command); raise --timeout"
fi
if [[ ! -f $run/ctl/rc ]]; then
  echo "$me: VM ended (qemu status $qemu_rc) without COMMAND's exit status; guest console:" >&2
  tail -n 30 "$run/console.log" >&2 2>/dev/null || true
  exit "$kInfra"
fi
exit "$(<"$run/ctl/rc")"
