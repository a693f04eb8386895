#!/usr/bin/python3
"""Golden data for tests/core/pipeline/series_ops_test.cpp: numpy.unwrap(period=360) and the
(-180, 180] wrap of angle series, and scipy's sosfiltfilt of an unwrapped angle series (the
report's 2 Hz order 5 at 200 Hz). The C++ tests read unwrap_golden.json and never run Python.

  /usr/bin/python3 tests/data/pipeline/make_golden.py   (rewrites unwrap_golden.json)

numpy's unwrap is the oracle of the speed bench's pandas script; the tests ask for exact
equality (the same algorithm, the same operations) and state it."""
import json
import os

import numpy as np
from scipy.signal import butter, sosfiltfilt

rng = np.random.default_rng(42)
cases = []
# A slow spin through the seam, with noise: yaw of a sensor turning 3 turns.
t = np.arange(0, 6, 1 / 200.0)
spin = 180.0 * t + rng.normal(0, 0.5, t.size)
cases.append(("spin", (spin + 180.0) % 360.0 - 180.0))
# Random steps, some larger than 180 on purpose, and exact +-180 steps (kept by numpy).
steps = rng.uniform(-350, 350, 400)
cases.append(("random_steps", np.cumsum(steps)))
cases.append(("exact_half_turns", np.array([0.0, 180.0, 0.0, -180.0, 0.0, 180.0, 360.0,
                                            540.0, 179.999, -179.999, 170.0])))
# A roll near +-180 with noise (a pose upside down): the seam crossed back and forth.
upside = 180.0 + rng.normal(0, 2.0, 1000)
cases.append(("upside_down", (upside + 180.0) % 360.0 - 180.0))

out = {"generator": "tests/data/pipeline/make_golden.py", "numpy": np.__version__,
       "tolerance": "exact (the same operations as numpy)", "cases": []}
for name, x in cases:
    u = np.unwrap(x, period=360.0)
    out["cases"].append({"name": name, "input": x.tolist(), "unwrapped": u.tolist(),
                         "wrapped": (180.0 - np.mod(180.0 - u, 360.0)).tolist()})
sos = butter(5, 2.0, fs=200.0, output="sos")
u = np.unwrap(cases[0][1], period=360.0)
out["lowpass"] = {"name": "spin", "rate_hz": 200.0, "cutoff_hz": 2.0, "order": 5,
                  "tolerance": "1e-9 of the range (dsp's sosfiltfilt agreement)",
                  "filtered_unwrapped": sosfiltfilt(sos, u).tolist()}
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "unwrap_golden.json")
with open(path, "w") as f:
    json.dump(out, f)
    f.write("\n")
