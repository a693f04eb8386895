#!/usr/bin/python3
# Golden coefficients for biquad_test.cpp: scipy's 2nd-order Butterworth low-pass (bilinear,
# prewarped), the oracle the simulator's own biquad is checked against. Tolerance 1e-12.
# Run: /usr/bin/python3 tests/core/sim/butter_golden.py
from scipy.signal import butter

for fs in (4000.0, 2000.0):
    b, a = butter(2, 200.0, fs=fs)
    print(f"fs={fs}: b={list(b)!r} a={list(a)!r}")
