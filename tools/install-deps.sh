# shellcheck shell=bash
# Installs the Debian packages listed in tools/apt-packages.txt that are not installed yet.
# Sourced by tools/quickstart and .ci/run; call fxr_install_deps after sourcing.
# apt-get update runs only when something is missing. Uses sudo when not root.

fxr_apt_packages_file() {
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  printf '%s/apt-packages.txt\n' "$here"
}

# Prints the packages of the list, one a line, without comments and blank lines.
fxr_apt_packages() {
  local file line
  file="$(fxr_apt_packages_file)"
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

# Prints the listed packages that dpkg does not report as installed for the build machine's
# own architecture (or as Architecture: all). Other architectures' copies (multiarch, for the
# cross presets) do not count.
fxr_missing_packages() {
  local pkg native
  native="$(dpkg --print-architecture)"
  while IFS= read -r pkg; do
    dpkg-query -W -f='${db:Status-Status} ${Architecture}\n' "$pkg" 2>/dev/null |
      grep -xE "installed (${native}|all)" >/dev/null || printf '%s\n' "$pkg"
  done < <(fxr_apt_packages)
}

fxr_install_deps() {
  local -a missing sudo_cmd=()
  if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "error: apt-get/dpkg-query not found; this step supports Debian 12 and Raspberry Pi OS" >&2
    echo "       bookworm. Install these packages by hand:" >&2
    fxr_apt_packages | sed 's/^/         /' >&2
    return 1
  fi

  # Read the list here first: a failure inside the process substitution below would go unseen.
  fxr_apt_packages >/dev/null || return 1
  mapfile -t missing < <(fxr_missing_packages)
  if ((${#missing[@]} == 0)); then
    echo "==> All $(fxr_apt_packages | wc -l) required packages are installed."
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

  echo "==> Installing missing packages: ${missing[*]}"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update || return 1
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}" || return 1

  mapfile -t missing < <(fxr_missing_packages)
  if ((${#missing[@]} != 0)); then
    echo "error: still not installed after apt-get: ${missing[*]}" >&2
    return 1
  fi
  echo "==> Packages installed."
}
