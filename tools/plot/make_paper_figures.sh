#!/usr/bin/env bash
# Regenerates scenarios/paper/figures/*.png (documentation, committed): runs
# every scenario of scenarios/paper/ with `cosim run --plot` in a scratch
# directory, keeps the PNGs, and draws Fig. 13's PID-vs-LQR overlay; and the
# README's animation of Fig. 8, fig08_release.gif (`--animate`'s sidecar
# drawn again as a small GIF: 10 fps, 480 x 480, about 600 kB).
#   tools/plot/make_paper_figures.sh [path/to/cosim]   (default: build/cosim/app/cosim)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cosim=${1:-$repo/build/cosim/app/cosim}
figures=$repo/scenarios/paper/figures
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$figures"
status=0
for scenario in "$repo"/scenarios/paper/*.yaml; do
  name=$(basename "$scenario" .yaml)
  echo "== $name"
  extra=()
  [[ $name == fig08_release ]] && extra=(--animate)
  "$cosim" run "$scenario" --out "$scratch/$name" --plot "${extra[@]}" --quiet | grep -E '^(PASS|FAIL|verdict)' || true
  if [[ -f $scratch/$name/$name.png ]]; then
    cp "$scratch/$name/$name.png" "$figures/$name.png"
  else
    echo "no figure for $name" >&2
    status=1
  fi
done
python=${COSIM_PYTHON:-python3}
"$python" -c 'import matplotlib' 2>/dev/null || python=/usr/bin/python3
"$python" "$repo/tools/plot/plot_run.py" --out "$figures/fig13_pid_vs_lqr.png" \
  --title "Fig. 13: 1 N at the tip 6-7 s, 0.6 kg / 0.5 m pendulum" --label "PID (fig12_heavy)" --label "LQR (fig13_lqr)" \
  "$scratch/fig12_heavy/fig12_heavy.csv" "$scratch/fig13_lqr/fig13_lqr.csv"
"$python" "$repo/tools/plot/animate_run.py" "$scratch/fig08_release/fig08_release.animation.json" \
  --out "$figures/fig08_release.gif" --fps 10 --dpi 60 || status=1
ls -l "$figures"
exit $status
