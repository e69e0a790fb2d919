# Sourced by the set-up scripts (not run): as_root runs a command as root - directly when we are root,
# else through sudo. Without a terminal (CI) sudo must not wait for a password nobody can type, so it
# fails at once instead. The caller defines die().
as_root() {
  if ((EUID == 0)); then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    if [[ -t 0 ]]; then sudo "$@"; else sudo -n "$@"; fi
  else
    die "this step needs root: run as root, or install sudo"
  fi
}
