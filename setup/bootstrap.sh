# bootstrap.sh: the set-up behind ./amb. Sourced, not run; every step is a no-op when already done.

amb_say() { printf 'amb: %s\n' "$*" >&2; }

# Installs the Debian packages of a list (setup/debian-packages.txt unless one is given) that are missing
# (as root), or names the exact command to run and stops.
amb_ensure_debian_packages() {
    local list="${1:-$AMB_ROOT/setup/debian-packages.txt}" wanted missing=()
    mapfile -t wanted < <(grep -v '^\s*#' "$list" | awk 'NF {print $1}')
    local pkg
    for pkg in "${wanted[@]}"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    local line="apt-get install -y --no-install-recommends ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then
        amb_say "these Debian packages are missing: ${missing[*]}"
        amb_say "install them as root, then run this again:"
        printf '  sudo apt-get update && sudo %s\n' "$line" >&2
        exit 1
    fi
    amb_say "installing Debian packages: ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive apt-get update -q >&2
    DEBIAN_FRONTEND=noninteractive $line >&2
}

# Creates .venv from Debian's python3 (the interpreter python3-dev belongs to, so the bindings build
# against it), installs setup/requirements.txt when it changed, and puts the harness and the built
# bindings on the venv's path.
amb_ensure_venv() {
    local venv="$AMB_ROOT/.venv" req="$AMB_ROOT/setup/requirements.txt"
    if [ ! -x "$venv/bin/python" ]; then
        amb_say "creating $venv"
        /usr/bin/python3 -m venv "$venv"
    fi
    local want have=""
    want="$(sha256sum "$req" | cut -d' ' -f1)"
    [ -f "$venv/.requirements.sha256" ] && have="$(cat "$venv/.requirements.sha256")"
    if [ "$want" != "$have" ]; then
        amb_say "installing Python packages from setup/requirements.txt"
        "$venv/bin/python" -m pip install --disable-pip-version-check -q -r "$req" >&2
        echo "$want" > "$venv/.requirements.sha256"
    fi
    local site
    site="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
    printf '%s\n%s\n' "$AMB_ROOT/harness" "$AMB_ROOT/build/bindings" > "$site/amb.pth"
    export PATH="$venv/bin:$PATH"
}
