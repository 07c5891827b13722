# shellcheck shell=bash
# Sourced by the full-disk tests (tests/reference-dem/full_disk.sh, full_disk_hdf5.sh,
# tests/plugin/full_disk_series.sh, tests/analysis/full_disk_pictures.sh): a small file system
# for one command. It is a tmpfs of the size asked for where mounting is allowed (root, no
# seccomp), else a file-size limit of that size (ulimit -f, SIGXFSZ ignored), which fails a
# write the same way, with EFBIG ("File too large") instead of ENOSPC ("No space left on
# device"). A tmpfs still mounted when the test exits is unmounted.
#   small_disk_probe DIR            can_mount=1 if a tmpfs mounts at DIR (unmounted again), else 0
#   small_disk_mount KB DIR         mounts a KB kB tmpfs at DIR
#   small_disk_limited KB CMD...    CMD under a KB kB file-size limit (its exit status)
#   small_disk_run KB DIR CMD...    CMD on a KB kB tmpfs at DIR if can_mount, else under a KB kB
#                                   file-size limit (its exit status; the tmpfs stays mounted)
#   small_disk_release              unmounts the tmpfs of small_disk_mount or small_disk_run
small_disk_mounted=""
small_disk_cleanup() { [ -z "$small_disk_mounted" ] || umount "$small_disk_mounted" 2> /dev/null || true; }
trap small_disk_cleanup EXIT

small_disk_probe() {
  can_mount=0
  if mount -t tmpfs -o size=64k tmpfs "$1" 2> /dev/null; then
    umount "$1"
    can_mount=1
  fi
}

small_disk_mount() {
  mount -t tmpfs -o "size=${1}k" tmpfs "$2"
  small_disk_mounted=$2
}

small_disk_limited() {
  local kb=$1
  shift
  (trap '' XFSZ; ulimit -f "$kb"; exec "$@")
}

small_disk_run() {
  local kb=$1 dir=$2 status=0
  shift 2
  if [ "$can_mount" -eq 1 ]; then
    small_disk_mount "$kb" "$dir"
    "$@" || status=$?
  else
    small_disk_limited "$kb" "$@" || status=$?
  fi
  return "$status"
}

small_disk_release() {
  if [ -n "$small_disk_mounted" ]; then
    umount "$small_disk_mounted"
    small_disk_mounted=""
  fi
}
