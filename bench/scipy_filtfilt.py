#!/usr/bin/python3
"""The scipy side of bench/filters_vs_scipy.sh: writes the benchmark data (6 channels x 3.6 M
samples, a seeded random walk around 2.5 V, like one hour of the medallion at 1 kHz), times
scipy.signal.sosfiltfilt on it with the report's filter (Butterworth low-pass, order 5, 2 Hz),
and writes scipy's output so the C++ side can check it matches.

    /usr/bin/python3 bench/scipy_filtfilt.py OUT_DIR [--repetitions N]

Files: OUT_DIR/x.f64 and OUT_DIR/y_scipy.f64 (float64, channel after channel). Prints one JSON
line with the wall-clock and CPU times in ms on stdout.
"""

import argparse
import json
import os
import platform
import sys
import time

import numpy as np
import scipy
import scipy.signal as signal

CHANNELS = 6
SAMPLES = 3_600_000
RATE_HZ = 1000.0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out_dir")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()

    rng = np.random.default_rng(42)
    x = 2.5 + np.cumsum(rng.normal(0.0, 1e-3, size=(CHANNELS, SAMPLES)), axis=1)
    x.tofile(os.path.join(args.out_dir, "x.f64"))
    sos = signal.butter(5, 2.0, btype="lowpass", fs=RATE_HZ, output="sos")

    times_ms = []
    cpu_ms = []
    y = None
    for _ in range(args.repetitions):
        start = time.perf_counter()
        start_cpu = time.process_time()
        y = signal.sosfiltfilt(sos, x, axis=-1)
        cpu_ms.append((time.process_time() - start_cpu) * 1e3)
        times_ms.append((time.perf_counter() - start) * 1e3)
    np.ascontiguousarray(y).tofile(os.path.join(args.out_dir, "y_scipy.f64"))
    print(json.dumps({
        "scipy": scipy.__version__, "numpy": np.__version__,
        "python": platform.python_version(),
        "shape": [CHANNELS, SAMPLES],
        "times_ms": times_ms, "min_ms": min(times_ms),
        "median_ms": float(np.median(times_ms)),
        "cpu_ms": cpu_ms, "cpu_min_ms": min(cpu_ms),
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
