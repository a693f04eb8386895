#!/bin/bash
# The BROAD table of docs/accuracy.md ("## Orientation fusion (BROAD)"): geste evaluate --json on
# every trial of a folder (default: the four in tests/data/broad), for every filter variant,
# printed as a Markdown table (total / heading / inclination RMSE in degrees). Run from the
# repository root after building geste:  bench/fusion/broad_table.sh [FOLDER]
set -euo pipefail
folder=${1:-tests/data/broad}
variants=(
  "vqf|--filter vqf"
  "vqf 6D|--filter vqf --6d"
  "vqf-offline|--filter vqf-offline"
  "vqf-offline 6D|--filter vqf-offline --6d"
  "madgwick|--filter madgwick"
  "madgwick 6D|--filter madgwick --6d"
  "madgwick + bias at rest|--filter madgwick --gyro-calibration bias"
  "mahony|--filter mahony"
  "mahony 6D|--filter mahony --6d"
)
echo "| filter | trial | total | heading | inclination |"
echo "|---|---|---|---|---|"
for v in "${variants[@]}"; do
  name=${v%%|*}
  args=${v#*|}
  sum=0; n=0; isum=0
  for f in "$folder"/*.hdf5; do
    # shellcheck disable=SC2086
    j=$(./build/geste evaluate "$f" $args --json)
    row=$(/usr/bin/python3 -c '
import json, sys
d = json.loads(sys.argv[1])
f = lambda x: "—" if x is None else "%.2f" % x
t, h, i = d["total_rmse_deg"], d["heading_rmse_deg"], d["inclination_rmse_deg"]
print("|".join([d["trial"][:2], f(t), f(h), f(i), str(t if t is not None else 0), str(i)]))' "$j")
    IFS='|' read -r trial total heading incl traw iraw <<<"$row"
    echo "| $name | $trial | $total | $heading | $incl |"
    sum=$(/usr/bin/python3 -c "print($sum + $traw)"); isum=$(/usr/bin/python3 -c "print($isum + $iraw)"); n=$((n + 1))
  done
  mean=$(/usr/bin/python3 -c "print(f'{$sum / $n:.2f}' if $sum > 0 else '—')")
  imean=$(/usr/bin/python3 -c "print(f'{$isum / $n:.2f}')")
  echo "| **$name** | **mean** | **$mean** | | **$imean** |"
done
