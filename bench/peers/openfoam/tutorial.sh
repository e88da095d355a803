# Sourced by the OpenFOAM peer scripts: installs Debian's openfoam and openfoam-examples on demand
# and copies one tutorial into a new folder.
#   openfoam_tutorial SOLVER PATH_SUFFIX  -> sets $tutorial (the shipped case) and $work (its copy)
openfoam_tutorial() {
    if ! command -v "$1" >/dev/null 2>&1; then
        echo "installing Debian's openfoam and openfoam-examples packages" >&2
        apt-get install -y openfoam openfoam-examples >/dev/null
    fi
    # Debian's binaries find their etc/ (controlDict, cellModels) through WM_PROJECT_DIR.
    export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
    tutorial=$(find /usr/share/doc/openfoam-examples -type d -path "*$2" | head -1)
    [ -n "$tutorial" ] || { echo "OpenFOAM tutorial $2 not found" >&2; exit 1; }
    work=$(mktemp -d)
}
