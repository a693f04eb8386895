#!/usr/bin/python3
"""Golden data for tests/core/dsp, made with Debian's scipy/numpy/pandas (an oracle independent
of the C++ code). Run from anywhere:

    /usr/bin/python3 tests/data/dsp/make_golden.py

It rewrites the *.json files next to this script. Every random input is seeded, so a re-run with
the same library versions gives the same files. JSON floats are written by Python's repr (the
shortest text that reads back to the same double), so the C++ tests see exactly these numbers.
The C++ tests only read the files; they never run Python.
"""

import json
import os
import sys

import numpy as np
import pandas as pd
import scipy
import scipy.signal as signal

HERE = os.path.dirname(os.path.abspath(__file__))


def provenance():
    return {
        "script": "tests/data/dsp/make_golden.py",
        "command": "/usr/bin/python3 tests/data/dsp/make_golden.py",
        "python": sys.version.split()[0],
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "pandas": pd.__version__,
    }


def write(name, payload):
    payload = {"provenance": provenance(), **payload}
    path = os.path.join(HERE, name)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(payload, f, separators=(",", ":"))
        f.write("\n")
    print(f"{name}: {os.path.getsize(path)} bytes")


def floats(a):
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def design(kind, order, f1, f2, fs):
    wn = f1 if kind in ("lowpass", "highpass") else [f1, f2]
    return signal.butter(order, wn, btype=kind, fs=fs, output="sos")


def design_entry(name, kind, order, f1, f2, fs):
    sos = design(kind, order, f1, f2, fs)
    return {"name": name, "type": kind, "order": order, "f1_hz": f1, "f2_hz": f2,
            "sample_rate_hz": fs, "sos": [floats(row) for row in sos]}


# --- Butterworth designs: a grid over types, orders 1..10, ordinary and extreme cut-offs ---------
def make_designs():
    cases = []
    low_high = [(2.0, 100.0), (2.0, 1000.0), (49.0, 100.0), (0.05, 1000.0), (123.4, 500.0)]
    for kind in ("lowpass", "highpass"):
        for order in range(1, 11):
            for f, fs in low_high:
                cases.append(design_entry(f"{kind}_o{order}_{f}_{fs}", kind, order, f, 0.0, fs))
    bands = [(1.0, 5.0, 100.0), (10.0, 49.5, 100.0), (9.9, 10.1, 100.0), (0.5, 20.0, 1000.0)]
    for kind in ("bandpass", "bandstop"):
        for order in range(1, 11):
            for lo, hi, fs in bands:
                cases.append(design_entry(f"{kind}_o{order}_{lo}_{hi}_{fs}", kind, order, lo, hi,
                                          fs))
    # sosfilt_zi of a few designs (the steady state of a unit step).
    zi = []
    for c in cases[::7]:
        zi.append({"name": c["name"],
                   "zi": [floats(r) for r in signal.sosfilt_zi(np.array(c["sos"]))]})
    write("butter_sos.json", {"tolerance": "coefficients 1e-12 relative to the largest |b| "
                              "(numerator) or absolute (denominator) of the section",
                              "designs": cases, "sosfilt_zi": zi})


def test_signal(rng, n, offset):
    """A random walk plus a sine plus white noise on a DC offset, like a sensor voltage."""
    t = np.arange(n)
    walk = np.cumsum(rng.standard_normal(n)) * 0.05
    return offset + walk + 0.3 * np.sin(2 * np.pi * t / 37.0) + 0.1 * rng.standard_normal(n)


def default_padlen(sos):
    ntaps = 2 * len(sos) + 1 - min((sos[:, 2] == 0).sum(), (sos[:, 5] == 0).sum())
    return 3 * int(ntaps)


# --- sosfiltfilt (zero phase) and sosfilt (causal) -------------------------------------------
FILTERS = [
    ("lowpass", 5, 2.0, 0.0, 100.0),
    ("lowpass", 4, 10.0, 0.0, 100.0),
    ("lowpass", 1, 5.0, 0.0, 100.0),
    ("highpass", 3, 1.0, 0.0, 50.0),
    ("bandpass", 2, 1.0, 8.0, 100.0),
    ("bandstop", 3, 4.0, 6.0, 100.0),
    ("lowpass", 10, 45.0, 0.0, 100.0),
]


def make_filtfilt():
    rng = np.random.default_rng(42)
    cases = []
    for kind, order, f1, f2, fs in FILTERS:
        sos = design(kind, order, f1, f2, fs)
        padlen = default_padlen(sos)
        for n in (padlen + 1, padlen + 2, 3 * padlen + 5, 200):
            x = test_signal(rng, n, offset=2.5)
            y = signal.sosfiltfilt(sos, x)
            cases.append({"type": kind, "order": order, "f1_hz": f1, "f2_hz": f2,
                          "sample_rate_hz": fs, "sos": [floats(r) for r in sos],
                          "padtype": "odd", "padlen": None, "default_padlen": padlen,
                          "x": floats(x), "y": floats(y)})
    # The other pad types and explicit pad lengths, on one filter.
    kind, order, f1, f2, fs = FILTERS[0]
    sos = design(kind, order, f1, f2, fs)
    for padtype, padlen in (("even", None), ("constant", None), (None, None), ("odd", 0),
                            ("odd", 7), ("even", 40), ("constant", 3)):
        x = test_signal(rng, 120, offset=-1.0)
        y = signal.sosfiltfilt(sos, x, padtype=padtype, padlen=padlen)
        cases.append({"type": kind, "order": order, "f1_hz": f1, "f2_hz": f2,
                      "sample_rate_hz": fs, "sos": [floats(r) for r in sos],
                      "padtype": padtype if padtype is not None else "none", "padlen": padlen,
                      "default_padlen": default_padlen(sos), "x": floats(x), "y": floats(y)})

    causal = []
    for kind, order, f1, f2, fs in (FILTERS[0], FILTERS[4], FILTERS[5]):
        sos = design(kind, order, f1, f2, fs)
        x = test_signal(rng, 150, offset=2.5)
        zi = signal.sosfilt_zi(sos) * x[0]
        y_zi, zf_zi = signal.sosfilt(sos, x, zi=zi)
        y0, zf0 = signal.sosfilt(sos, x, zi=np.zeros_like(zi))
        causal.append({"type": kind, "order": order, "f1_hz": f1, "f2_hz": f2,
                       "sample_rate_hz": fs, "sos": [floats(r) for r in sos], "x": floats(x),
                       "zi": [floats(r) for r in zi], "y_zi": floats(y_zi),
                       "zf_zi": [floats(r) for r in zf_zi], "y_zero": floats(y0),
                       "zf_zero": [floats(r) for r in zf0]})
    write("sosfiltfilt.json", {"tolerance": "1e-9 of the input's range (max - min)",
                               "filtfilt": cases, "sosfilt": causal})


# --- moving average, running median, detrend, gradient, interpolation ------------------------
def make_smoothing():
    rng = np.random.default_rng(7)
    x = test_signal(rng, 200, offset=1.0)
    x[50] += 5.0  # an outlier, which the median must reject
    rolling = []
    for window in (1, 3, 5, 21, 199, 301):
        s = pd.Series(x).rolling(window, center=True, min_periods=1)
        rolling.append({"window": window, "mean": floats(s.mean()),
                        "median": floats(s.median())})

    detrend = []
    for n in (1, 2, 3, 100, 301):
        v = test_signal(rng, n, offset=3.0) + 0.01 * np.arange(n)
        detrend.append({"x": floats(v), "linear": floats(signal.detrend(v, type="linear")),
                        "constant": floats(signal.detrend(v, type="constant"))})

    gradient = []
    for n in (2, 3, 50):
        v = test_signal(rng, n, offset=0.0)
        rate = 100.0
        t = np.cumsum(rng.uniform(0.5, 1.5, n)) / rate  # irregular, increasing times
        gradient.append({"x": floats(v), "sample_rate_hz": rate,
                         "uniform": floats(np.gradient(v, 1.0 / rate)),
                         "times_s": floats(t), "nonuniform": floats(np.gradient(v, t))})

    # Two sessions on their own clocks; the common base is their overlap, at the faster rate
    # (or a given one): t_k = t0 + k / rate for k = 0 .. floor((t_end - t0) * rate + 1e-9).
    ta = 0.013 + np.arange(200) / 100.0
    tb = 0.1 + np.arange(300) / 250.0 + rng.uniform(-1e-4, 1e-4, 300)
    a = [np.sin(ta), np.cos(3 * ta)]
    b = [0.5 * tb ** 2, np.exp(-tb)]
    resample = []
    for rate in (None, 80.0):
        t0 = max(ta[0], tb[0])
        t_end = min(ta[-1], tb[-1])
        r = rate if rate is not None else max(199 / (ta[-1] - ta[0]), 299 / (tb[-1] - tb[0]))
        count = int(np.floor((t_end - t0) * r + 1e-9)) + 1
        grid = t0 + np.arange(count) / r
        resample.append({"rate_hz": rate, "used_rate_hz": r, "times_s": floats(grid),
                         "a": [floats(np.interp(grid, ta, c)) for c in a],
                         "b": [floats(np.interp(grid, tb, c)) for c in b]})
    write("smoothing.json", {
        "tolerance": "1e-12 relative to the largest |value| of the reference",
        "x": floats(x), "rolling": rolling, "detrend": detrend, "gradient": gradient,
        "series_a": {"times_s": floats(ta), "values": [floats(c) for c in a]},
        "series_b": {"times_s": floats(tb), "values": [floats(c) for c in b]},
        "resample": resample})


if __name__ == "__main__":
    make_designs()
    make_filtfilt()
    make_smoothing()
