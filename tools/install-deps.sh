# shellcheck shell=bash
# Installs the Debian packages of fxr's package lists that are not installed yet.
# Sourced by tools/quickstart and .ci/run; call fxr_install_deps after sourcing:
#
#   fxr_install_deps            tools/apt-packages.txt (host build, tests, Cortex-M)
#   fxr_install_deps cross      tools/apt-packages-cross.txt (armhf / aarch64 presets)
#
# A list entry `name:arch` is a multiarch package of a foreign architecture; the
# architecture is added first (dpkg --add-architecture) when dpkg does not know it yet.
# apt-get update runs only when something is missing. Uses sudo when not root.

# fxr_apt_packages_file [main|cross]
fxr_apt_packages_file() {
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  case "${1:-main}" in
    main) printf '%s/apt-packages.txt\n' "$here" ;;
    cross) printf '%s/apt-packages-cross.txt\n' "$here" ;;
    *)
      echo "error: unknown package list '$1' (main or cross)" >&2
      return 1
      ;;
  esac
}

# fxr_apt_packages [main|cross]: the packages of the list, one a line, without comments and
# blank lines.
fxr_apt_packages() {
  local file line
  file="$(fxr_apt_packages_file "${1:-main}")" || return 1
  if [[ ! -r "$file" ]]; then
    echo "error: package list $file not found" >&2
    return 1
  fi
  while IFS= read -r line || [[ -n "$line" ]]; do
    line="${line%%#*}"
    line="${line//[[:space:]]/}"
    [[ -n "$line" ]] && printf '%s\n' "$line"
  done <"$file"
}

# fxr_foreign_architectures [main|cross]: the architectures the list's `name:arch` entries
# need, one a line, without the build machine's own.
fxr_foreign_architectures() {
  local pkg native
  native="$(dpkg --print-architecture)"
  fxr_apt_packages "${1:-main}" | while IFS= read -r pkg; do
    [[ "$pkg" == *:* && "${pkg##*:}" != "$native" ]] && printf '%s\n' "${pkg##*:}"
  done | sort -u
}

# fxr_missing_packages [main|cross]: the listed packages dpkg does not report as installed.
# A plain name counts only in the build machine's own architecture (or Architecture: all):
# another architecture's copy (multiarch, for the cross presets) does not. A `name:arch`
# entry counts only in that architecture.
fxr_missing_packages() {
  local pkg native want
  native="$(dpkg --print-architecture)"
  while IFS= read -r pkg; do
    if [[ "$pkg" == *:* ]]; then
      want="${pkg##*:}"
    else
      want="${native}|all"
    fi
    dpkg-query -W -f='${db:Status-Status} ${Architecture}\n' "$pkg" 2>/dev/null |
      grep -xE "installed (${want})" >/dev/null || printf '%s\n' "$pkg"
  done < <(fxr_apt_packages "${1:-main}")
}

# fxr_install_deps [main|cross]
fxr_install_deps() {
  local list="${1:-main}" arch
  local -a missing add_archs sudo_cmd=()
  if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "error: apt-get/dpkg-query not found; this step supports Debian 12 and Raspberry Pi OS" >&2
    echo "       bookworm. Install these packages by hand:" >&2
    fxr_apt_packages "$list" | sed 's/^/         /' >&2
    return 1
  fi

  # Read the list here first: a failure inside the process substitution below would go unseen.
  fxr_apt_packages "$list" >/dev/null || return 1
  mapfile -t missing < <(fxr_missing_packages "$list")
  if ((${#missing[@]} == 0)); then
    echo "==> All $(fxr_apt_packages "$list" | wc -l) packages of $(fxr_apt_packages_file "$list") are installed."
    return 0
  fi

  if ((EUID != 0)); then
    if command -v sudo >/dev/null 2>&1; then
      sudo_cmd=(sudo)
    else
      echo "error: missing packages: ${missing[*]}" >&2
      echo "       run this as root, or install sudo, to install them" >&2
      return 1
    fi
  fi

  # Foreign architectures before apt-get update, so its indexes include them.
  mapfile -t add_archs < <(comm -23 <(fxr_foreign_architectures "$list") \
    <(dpkg --print-foreign-architectures | sort -u))
  for arch in "${add_archs[@]}"; do
    echo "==> Adding the foreign architecture $arch (dpkg --add-architecture $arch)"
    "${sudo_cmd[@]}" dpkg --add-architecture "$arch" || return 1
  done

  echo "==> Installing missing packages: ${missing[*]}"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update || return 1
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}" || return 1

  mapfile -t missing < <(fxr_missing_packages "$list")
  if ((${#missing[@]} != 0)); then
    echo "error: still not installed after apt-get: ${missing[*]}" >&2
    return 1
  fi
  echo "==> Packages installed."
}
