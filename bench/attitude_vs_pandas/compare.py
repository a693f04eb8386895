#!/usr/bin/python3
"""Compares two attitude CSVs (geste's and the pandas script's): same times, every angle equal
to TOLERANCE degrees (wrapped difference). Exit status 1 when they differ.

  compare.py GESTE.csv PANDAS.csv [TOLERANCE_DEG]   (default 0.01)
"""
import sys

import numpy as np
import pandas as pd

a = pd.read_csv(sys.argv[1], comment="#")
b = pd.read_csv(sys.argv[2])
tol = float(sys.argv[3]) if len(sys.argv) > 3 else 0.01
if len(a) != len(b) or list(a.columns[:4]) != list(b.columns[:4]):
    sys.exit(f"compare: shapes differ: {a.shape} {list(a.columns)} vs {b.shape} {list(b.columns)}")
worst = {"time_s": float(np.max(np.abs(a.time_s - b.time_s)))}
for col in ["roll_deg", "pitch_deg", "yaw_deg"]:
    d = np.mod(a[col].to_numpy() - b[col].to_numpy() + 180.0, 360.0) - 180.0
    worst[col] = float(np.max(np.abs(d)))
print("compare: rows %d, max |difference| time %.3g s, roll %.3g, pitch %.3g, yaw %.3g deg "
      "(tolerance %g deg)" % (len(a), worst["time_s"], worst["roll_deg"], worst["pitch_deg"],
                               worst["yaw_deg"], tol))
if worst["time_s"] > 1e-9 or max(worst[c] for c in ["roll_deg", "pitch_deg", "yaw_deg"]) > tol:
    sys.exit("compare: the results differ")
