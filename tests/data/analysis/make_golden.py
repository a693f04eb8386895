#!/usr/bin/python3
"""Golden data for tests/core/analysis, made with Debian's scipy/numpy (an oracle independent
of the C++ code). Run from anywhere:

    /usr/bin/python3 tests/data/analysis/make_golden.py

It rewrites welch.json next to this script. Every random input is seeded
(numpy.random.default_rng), so a re-run with the same library versions gives the same file.
Floats are written by Python's repr (the shortest text that reads back to the same double).
The C++ tests only read the file; they never run Python.
"""

import json
import os
import sys
import warnings

import numpy as np
import scipy
import scipy.signal as signal

HERE = os.path.dirname(os.path.abspath(__file__))


def floats(a):
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def welch_case(name, x, fs, nperseg, noverlap=None, detrend="constant"):
    with warnings.catch_warnings():
        # nperseg > len(x) makes scipy warn and use len(x): that case is tested on purpose.
        warnings.simplefilter("ignore", UserWarning)
        f, p = signal.welch(x, fs=fs, window="hann", nperseg=nperseg, noverlap=noverlap,
                            detrend=detrend, return_onesided=True, scaling="density",
                            average="mean")
    return {"name": name, "fs": fs, "nperseg": nperseg, "noverlap": noverlap,
            "detrend": detrend is not False, "x": floats(x), "f": floats(f), "psd": floats(p)}


def autocorrelation_case(name, x, max_lag):
    y = np.asarray(x, dtype=float) - np.mean(x)
    full = np.correlate(y, y, mode="full")[len(y) - 1:]
    r = full[: max_lag + 1] / full[0]
    return {"name": name, "x": floats(x), "max_lag": max_lag, "r": floats(r)}


def main():
    rng = np.random.default_rng(42)
    t = np.arange(3001) / 200.0
    sine = 0.8 * np.sin(2 * np.pi * 1.7 * t) + 0.3 * np.sin(2 * np.pi * 23.0 * t + 0.4)
    noisy_sine = sine + 0.2 * rng.standard_normal(t.size) + 2.5  # an offset, as a voltage has
    noise = rng.standard_normal(1000)
    short = rng.standard_normal(100)
    walk = np.cumsum(rng.standard_normal(5000)) * 0.01

    welch = [
        welch_case("noise n=1000 nperseg=256", noise, 200.0, 256),
        welch_case("two sines + noise + offset, n=3001, nperseg=512", noisy_sine, 200.0, 512),
        welch_case("odd nperseg=255 (no Nyquist bin)", noisy_sine, 200.0, 255),
        welch_case("explicit noverlap=100", noise, 100.0, 256, noverlap=100),
        welch_case("nperseg longer than the signal (cut to 100)", short, 50.0, 256),
        welch_case("no detrend", noisy_sine[:1024], 200.0, 128, detrend=False),
        welch_case("random walk n=5000 nperseg=2048 at 1 kHz", walk, 1000.0, 2048),
    ]
    autocorrelation = [
        autocorrelation_case("noisy sine", noisy_sine[:700], 300),
        autocorrelation_case("random walk", walk[:513], 512),
    ]
    payload = {
        "provenance": {
            "script": "tests/data/analysis/make_golden.py",
            "command": "/usr/bin/python3 tests/data/analysis/make_golden.py",
            "python": sys.version.split()[0],
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "welch": "scipy.signal.welch(x, fs, window='hann', nperseg, noverlap, detrend, "
                     "return_onesided=True, scaling='density', average='mean')",
            "autocorrelation": "numpy.correlate(y, y, 'full')[n-1:] / (y.y), y = x - mean(x)",
        },
        "welch": welch,
        "autocorrelation": autocorrelation,
    }
    path = os.path.join(HERE, "welch.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(payload, f, separators=(",", ":"))
        f.write("\n")
    print(f"welch.json: {os.path.getsize(path)} bytes")


if __name__ == "__main__":
    main()
