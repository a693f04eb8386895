#!/usr/bin/python3
"""The equivalent of `geste attitude FILE --calibration CAL.json --lowpass HZ --order N -o OUT`
written the way a careful researcher would in vectorized pandas / numpy / scipy: the speed
bench's reference (bench/attitude_vs_pandas/run.sh), not part of Geste.

  attitude_pandas.py SESSION.txt CALIBRATION.json OUT.csv [--lowpass 2] [--order 5]

Steps, as geste does them: read the NI text (header block, then tab-separated columns with a
point decimal), Eq. 3 with the per-sample Vcc (A = S (V/Vcc - 1/O)), TRIAD with gravity first
against the report's references (g = 9.81, inclination 64 deg, the medallion's -B field), Z-Y-X
Euler angles, roll and yaw unwrapped, a zero-phase Butterworth low-pass (sosfiltfilt), wrapped
back, CSV out (pandas' shortest round-trip floats, like geste's).
"""
import argparse
import json

import numpy as np
import pandas as pd
from scipy.signal import butter, sosfiltfilt


def header_rows(path):
    """Rows before the column-name row ("Time ..."): NI MAX's header block."""
    with open(path, encoding="utf-8") as f:
        for k, line in enumerate(f):
            if line.startswith("Time"):
                return k
    raise SystemExit(f"{path}: no 'Time' header row")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("session")
    p.add_argument("calibration")
    p.add_argument("output")
    p.add_argument("--lowpass", type=float, default=2.0)
    p.add_argument("--order", type=int, default=5)
    a = p.parse_args()

    df = pd.read_csv(a.session, sep="\t", decimal=".", skiprows=header_rows(a.session),
                     header=0, engine="c")
    cal = json.load(open(a.calibration))
    t = df.iloc[:, 0].to_numpy()
    v = df.iloc[:, 1:8].to_numpy()  # Ax Ay Az Hx Hy Hz Vcc [V]
    vcc = v[:, 6:7]
    ratio = v[:, 0:6] / vcc

    def eq3(entry, r):
        return np.asarray(entry["S"]) * (r - 1.0 / np.asarray(entry["O"]))

    g = eq3(cal["accelerometer"], ratio[:, 0:3])
    h = eq3(cal["magnetometer"], ratio[:, 3:6])

    incl = np.radians(64.0)
    g_ref = np.array([0.0, 0.0, 9.81])
    h_ref = np.array([-np.cos(incl), 0.0, np.sin(incl)])  # the medallion's -B (docs/method.md §2)

    def triad(u, w):  # columns: unit u, unit normal, their cross product
        u = u / np.linalg.norm(u, axis=-1, keepdims=True)
        n = np.cross(u, w)
        n = n / np.linalg.norm(n, axis=-1, keepdims=True)
        return np.stack([u, n, np.cross(u, n)], axis=-1)

    te = triad(g_ref, h_ref)            # 3x3
    ts = triad(g, h)                    # N x 3 x 3
    c = np.einsum("ij,nkj->nik", te, ts)  # C = Te Ts^T
    roll = np.degrees(np.arctan2(c[:, 2, 1], c[:, 2, 2]))
    pitch = np.degrees(np.arctan2(-c[:, 2, 0], np.hypot(c[:, 2, 1], c[:, 2, 2])))
    yaw = np.degrees(np.arctan2(c[:, 1, 0], c[:, 0, 0]))

    rate = 1.0 / np.mean(np.diff(t))
    sos = butter(a.order, a.lowpass, fs=rate, output="sos")
    roll = sosfiltfilt(sos, np.unwrap(roll, period=360.0))
    pitch = np.clip(sosfiltfilt(sos, pitch), -90.0, 90.0)
    yaw = sosfiltfilt(sos, np.unwrap(yaw, period=360.0))
    wrap = lambda x: 180.0 - np.mod(180.0 - x, 360.0)  # to (-180, 180]

    pd.DataFrame({"time_s": t, "roll_deg": wrap(roll), "pitch_deg": pitch,
                  "yaw_deg": wrap(yaw)}).to_csv(a.output, index=False)


if __name__ == "__main__":
    main()
