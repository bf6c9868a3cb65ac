#!/usr/bin/env bash
# Puts OMPL.app's rigid-body problems (its .cfg files and the meshes they name) into configs/omplapp/2D and 3D, and
# writes the quick benchmark set over them (configs/benchmarks/omplapp_quick/, bench/make_omplapp_quick.py).
# burstar does not ship these files: OMPL.app's resources come under the Rice University Software Distribution
# License (configs/omplapp/README.md), which does not allow passing them on; this script fetches them from where
# you have them, and you accept that licence from OMPL.app itself.
#   scripts/get_omplapp.sh [SOURCE]
# SOURCE: a folder with 2D/ and 3D/ (as ../shared/datasets/omplapp), or an OMPL.app checkout (with resources/2D
# and resources/3D). Default: ../shared/datasets/omplapp beside the checkout if it is there, else a shallow clone
# of https://github.com/ompl/omplapp.
set -euo pipefail
cd "$(dirname "$0")/.."
source=${1:-}
if [[ -z $source ]]; then
  if [[ -d ../shared/datasets/omplapp/2D ]]; then
    source=../shared/datasets/omplapp
  else
    clone=$(mktemp -d)
    trap 'rm -rf "$clone"' EXIT
    echo "get_omplapp: cloning https://github.com/ompl/omplapp (its resources/ only are used)"
    git clone --depth 1 --quiet https://github.com/ompl/omplapp "$clone/omplapp"
    source=$clone/omplapp
  fi
fi
[[ -d $source/resources/2D ]] && source=$source/resources
for kind in 2D 3D; do
  [[ -d $source/$kind ]] || { echo "get_omplapp: $source/$kind: no such folder (expected OMPL.app's resources)" >&2; exit 1; }
done
for kind in 2D 3D; do
  mkdir -p "configs/omplapp/$kind"
  for cfg in "$source/$kind"/*.cfg; do
    [[ -e $cfg ]] || continue
    cp "$cfg" "configs/omplapp/$kind/"
    # The meshes the file names (robot, world), beside it.
    for mesh in $(sed -n -E 's/^[[:space:]]*(robot|world)[[:space:]]*=[[:space:]]*([^[:space:]#]+).*/\2/p' "$cfg"); do
      if [[ -f $source/$kind/$mesh ]]; then
        cp "$source/$kind/$mesh" "configs/omplapp/$kind/"
      else
        echo "get_omplapp: $cfg names $mesh, which is not in $source/$kind: that problem will not load" >&2
      fi
    done
  done
done
[[ -f $source/../LICENSE ]] && cp "$source/../LICENSE" configs/omplapp/LICENSE
[[ -f $source/LICENSE ]] && cp "$source/LICENSE" configs/omplapp/LICENSE
echo "get_omplapp: $(ls configs/omplapp/2D/*.cfg configs/omplapp/3D/*.cfg | wc -l) problem files in configs/omplapp"
python3 bench/make_omplapp_quick.py
