#!/bin/bash
# OpenFOAM's own foamDictionary must read (and expand) every dictionary of every tutorial
# (DESIGN §2: our dictionaries keep OpenFOAM's syntax). Run by ctest with SPH_SOURCE_DIR set.
set -euo pipefail

: "${SPH_SOURCE_DIR:?SPH_SOURCE_DIR must point at the repository root}"
bashrc=${FOAM_BASHRC:-/usr/share/openfoam/etc/bashrc}

if [[ ! -f $bashrc ]]; then
  echo "foamDictionaryReadsTutorials: OpenFOAM's bashrc not found at $bashrc (install the Debian package 'openfoam')" >&2
  exit 1
fi

# OpenFOAM's environment scripts use unset variables and fail some look-ups: source them loosely.
set +eu
# shellcheck disable=SC1090
. "$bashrc" >/dev/null 2>&1
set -eu
if ! command -v foamDictionary >/dev/null 2>&1; then
  echo "foamDictionaryReadsTutorials: foamDictionary not on PATH after sourcing $bashrc" >&2
  exit 1
fi

# Dictionaries only: plain files directly in system/ and constant/ (folders such as
# constant/geometry are skipped), not geometry, data, scripts or editor backups.
isDictionary() {
  local f=$1
  [[ -f $f ]] || return 1
  case ${f##*/} in
    *.stl | *.STL | *.obj | *.ply | *.vtp | *.vtk | *.vtu | *.h5 | *.xmf | *.csv | *.dat | *.png | *.gz) return 1 ;;
    *~ | *.bak | *.swp | *.sh | Allrun* | Allclean* | README* | *.md) return 1 ;;
  esac
  [[ $(head -c 2 "$f") == "#!" ]] && return 1
  grep -qI . "$f" || return 1  # binary or empty
  return 0
}

shopt -s nullglob
checked=0
failed=0
for f in "$SPH_SOURCE_DIR"/tutorials/*/system/* "$SPH_SOURCE_DIR"/tutorials/*/constant/*; do
  isDictionary "$f" || continue
  checked=$((checked + 1))
  if ! out=$(foamDictionary -expand "$f" 2>&1); then
    failed=$((failed + 1))
    echo "FAILED: ${f#"$SPH_SOURCE_DIR"/}" >&2
    # The FOAM FATAL block names the reason and the line.
    msg=$(printf '%s\n' "$out" | sed -n '/FOAM FATAL/,/^FOAM exiting/p' | grep -v '^\s*$' || true)
    printf '%s\n\n' "${msg:-$out}" | sed 's/^/    /' >&2
  fi
done

if ((checked == 0)); then
  echo "foamDictionaryReadsTutorials: no tutorial dictionaries under $SPH_SOURCE_DIR/tutorials (nothing to check)"
  exit 0
fi
if ((failed > 0)); then
  echo "foamDictionaryReadsTutorials: foamDictionary rejected $failed of $checked dictionaries" >&2
  exit 1
fi
echo "foamDictionaryReadsTutorials: foamDictionary read all $checked tutorial dictionaries"
