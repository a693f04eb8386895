#!/bin/bash
# The C++ VQF filter (geste orientation, default parameters, 9D) against its Python reference
# (bench/fusion/vqf_reference.py) on a whole BROAD trial: prints the largest difference of the
# quaternions. Run from the repository root after building geste. Takes ~1 min (the Python loop).
set -euo pipefail
trial=${1:-tests/data/broad/03_undisturbed_slow_rotation_C.hdf5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 bench/fusion/vqf_reference.py "$trial" --out "$tmp/py.csv"
./build/geste orientation "$trial" -o "$tmp/cpp.csv"
/usr/bin/python3 - "$tmp/py.csv" "$tmp/cpp.csv" <<'PY'
import sys
import numpy as np
a = np.loadtxt(sys.argv[1], delimiter=',', skiprows=1)
b = np.loadtxt(sys.argv[2], delimiter=',', skiprows=1, usecols=(1, 2, 3, 4))
print(f'{len(a)} samples, max |q_cpp - q_python| = {np.abs(a - b).max():.3g}')
PY
