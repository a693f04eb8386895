#!/usr/bin/env bash
# Regenerates the simulated sample sessions in data/ (data/README.md describes them).
# Deterministic: the same geste version writes the same bytes. All sessions share one
# simulated device (--device-seed 2007), so data/calibration-tumble.truth-calibration.json is
# the true calibration of every one of them.
# Usage: scripts/make-sample-data.sh [path/to/geste]   (default: build/geste)
set -euo pipefail
cd "$(dirname "$0")/.."
GESTE="${1:-build/geste}"
[ -x "$GESTE" ] || { echo "no geste binary at $GESTE (build first, or pass its path)" >&2; exit 2; }
DEVICE=(--device-seed 2007)

"$GESTE" simulate calibration --seed 11 "${DEVICE[@]}" -o data/calibration-tumble.txt \
  --truth data/calibration-tumble.truth.json \
  --truth-calibration data/calibration-tumble.truth-calibration.json
"$GESTE" simulate static --seed 12 "${DEVICE[@]}" -o data/static-poses.txt \
  --truth data/static-poses.truth.json
"$GESTE" simulate dynamic-z --seed 13 "${DEVICE[@]}" -o data/dynamic-z.txt \
  --truth data/dynamic-z.truth.json
"$GESTE" simulate archery --seed 14 "${DEVICE[@]}" --variant fr --start 2007-04-24T10:12:30.000 \
  -o data/archery-draw.txt --truth data/archery-draw.truth.json
# The same shot seen by a second medallion on the bow (its own device and calibration), whose
# recording started 0.37 s before the wrist's: the two-sensor archery study.
"$GESTE" simulate archery-bow --seed 14 --device-seed 2008 --variant fr \
  --start 2007-04-24T10:12:29.630 -o data/archery-bow.txt --truth data/archery-bow.truth.json \
  --truth-calibration data/archery-bow.truth-calibration.json
"$GESTE" simulate lifting --seed 15 "${DEVICE[@]}" -o data/guided-lift.txt \
  --truth data/guided-lift.truth.json
"$GESTE" simulate disturbed --seed 16 "${DEVICE[@]}" -o data/magnetic-disturbance.txt \
  --truth data/magnetic-disturbance.truth.json
ls -l data/*.txt data/*.json
