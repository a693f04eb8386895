#!/usr/bin/python3
"""Golden data for tests/core/dsp/lowpass_fit_test.cpp, made with Debian's scipy (an oracle
independent of the C++ code). Run from anywhere:

    /usr/bin/python3 tests/data/dsp/make_settle_golden.py

It writes lowpass_settle.json next to this script: for Butterworth low-passes (orders 1-10,
cut-offs from 1e-4 to 0.4 of the rate), scipy's sosfiltfilt default pad length and the number
of samples until the step response of one pass (sosfilt from a zero state) stays within 1 % of
its final value. The step is simulated far past the slowest pole's decay (to 1e-8 of it), as
the C++ code does, but with scipy's own filter and design. Nothing here is random.
"""

import json
import math
import os
import sys

import numpy as np
import scipy
import scipy.signal as signal

HERE = os.path.dirname(os.path.abspath(__file__))
TOLERANCE = 0.01


def settle_samples(sos):
    radius = max(np.max(np.abs(np.roots([1.0, s[4], s[5]]))) for s in sos)
    steps = int(math.ceil(math.log(1e-8) / math.log(radius))) + 16
    y = signal.sosfilt(sos, np.ones(steps))
    outside = np.flatnonzero(np.abs(y - 1.0) > TOLERANCE)
    return int(outside[-1]) + 1 if outside.size else 0


def main():
    cases = []
    for rate in (200.0, 1000.0):
        for order in range(1, 11):
            for ratio in (1e-4, 1e-3, 3e-3, 0.01, 0.05, 0.2, 0.4):
                cutoff = ratio * rate
                sos = signal.butter(order, cutoff, btype="lowpass", fs=rate, output="sos")
                b2_zero = int(np.sum(sos[:, 2] == 0.0))
                a2_zero = int(np.sum(sos[:, 5] == 0.0))
                padlen = 3 * (2 * len(sos) + 1 - min(b2_zero, a2_zero))
                cases.append({"rate_hz": rate, "order": order, "cutoff_hz": cutoff,
                              "padlen": padlen, "settle_samples": settle_samples(sos)})
    out = {
        "provenance": {
            "script": "tests/data/dsp/make_settle_golden.py",
            "command": "/usr/bin/python3 tests/data/dsp/make_settle_golden.py",
            "python": sys.version.split()[0],
            "scipy": scipy.__version__,
            "numpy": np.__version__,
        },
        "tolerance": TOLERANCE,
        "cases": cases,
    }
    with open(os.path.join(HERE, "lowpass_settle.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
