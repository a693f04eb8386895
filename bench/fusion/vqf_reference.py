#!/usr/bin/python3
"""Python reference of Geste's VQF filter (src/core/fusion/vqf.cpp), one numpy loop.

The same algorithm, step for step, written independently of the C++ code from the paper
(D. Laidig and T. Seel, "VQF: Highly Accurate IMU Orientation Estimation with Bias Estimation
and Magnetic Disturbance Rejection", Information Fusion 91, 2023), default parameters, 9D, NWU
earth frame. It serves two purposes:
  - the speed comparison of docs/performance.md ("Orientation fusion"): samples/s of this loop
    against the C++ filter (bench/bench_fusion.cpp);
  - a second implementation to compare with: --out writes the 9D quaternions, which the C++
    filter reproduces to ~1e-12 (see bench/fusion/compare_reference.sh).

Usage: /usr/bin/python3 bench/fusion/vqf_reference.py TRIAL.hdf5 [--out Q.csv] [--samples N]
Needs numpy and PyTables (Debian: python3-numpy, python3-tables).
"""
import argparse
import math
import sys
import time

import numpy as np
import tables

DEG = math.pi / 180.0


def lp_coeffs(tau, ts):
    fc = math.sqrt(2.0) / (2.0 * math.pi * tau)
    k = math.tan(math.pi * fc * ts)
    d = k * k + math.sqrt(2.0) * k + 1.0
    b0 = k * k / d
    return np.array([b0, 2 * b0, b0]), np.array([2 * (k * k - 1) / d, (1 - math.sqrt(2) * k + k * k) / d])


class LowPass:
    """Second-order Butterworth with the averaging start of the first tau seconds."""

    def __init__(self, tau, ts, n):
        self.b, self.a = lp_coeffs(tau, ts)
        self.tau, self.ts = tau, ts
        self.averaging = True
        self.count = 0.0
        self.sum = np.zeros(n)
        self.z1 = np.zeros(n)
        self.z2 = np.zeros(n)

    def step(self, x):
        b, a = self.b, self.a
        if self.averaging:
            self.count += 1.0
            self.sum += x
            y = self.sum / self.count
            if self.count * self.ts >= self.tau:
                self.z1 = y * (1 - b[0])
                self.z2 = y * (b[2] - a[1])
                self.averaging = False
            return y
        y = b[0] * x + self.z1
        self.z1 = b[1] * x - a[0] * y + self.z2
        self.z2 = b[2] * x - a[1] * y
        return y


def qmul(p, q):
    return np.array([
        p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
        p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
        p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
        p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]])


def qrot(q, v):
    w, x, y, z = q
    r = np.array([[1 - 2 * y * y - 2 * z * z, 2 * (x * y - w * z), 2 * (w * y + x * z)],
                  [2 * (w * z + x * y), 1 - 2 * x * x - 2 * z * z, 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (w * x + y * z), 1 - 2 * x * x - 2 * y * y]])
    return r @ v


def qmat(q):
    w, x, y, z = q
    return np.array([[1 - 2 * y * y - 2 * z * z, 2 * (x * y - w * z), 2 * (w * y + x * z)],
                     [2 * (w * z + x * y), 1 - 2 * x * x - 2 * z * z, 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (w * x + y * z), 1 - 2 * x * x - 2 * y * y]])


def wrap(a):
    if a > math.pi:
        return a - 2 * math.pi
    if a < -math.pi:
        return a + 2 * math.pi
    return a


def vqf9d(gyr, acc, mag, ts):
    """Default-parameter VQF, returns the N×4 quaternions sensor → NWU."""
    tau_acc, tau_mag = 3.0, 9.0
    clip = 2.0 * DEG
    p0 = (0.5 * 100) ** 2
    v = (0.1 * 100) ** 2 * ts / 100.0
    pm = (0.1 * 100) ** 2
    w_motion = pm * pm / v + pm
    w_vert = w_motion / 1e-4
    pr = (0.03 * 100) ** 2
    w_rest = pr * pr / v + pr
    k_mag = 1 - math.exp(-ts / tau_mag)
    k_ref = 1 - math.exp(-ts / 20.0)

    acc_lp = LowPass(tau_acc, ts, 3)
    r_lp = LowPass(tau_acc, ts, 9)
    b_lp = LowPass(tau_acc, ts, 2)
    rest_gyr_lp = LowPass(0.5, ts, 3)
    rest_acc_lp = LowPass(0.5, ts, 3)
    nd_lp = LowPass(0.05, ts, 2)

    gq = np.array([1.0, 0, 0, 0])
    aq = np.array([1.0, 0, 0, 0])
    delta = 0.0
    bias = np.zeros(3)
    P = p0 * np.eye(3)
    rest = False
    rest_t = 0.0
    last_gyr_lp = np.zeros(3)
    k_init = 1.0
    dist = True
    ref_norm, ref_dip = 0.0, 0.0
    undist_t = 0.0
    reject_t = 60.0
    cand_norm, cand_dip, cand_t = -1.0, 0.0, 0.0

    out = np.empty((len(gyr), 4))
    for i in range(len(gyr)):
        g, a, m = gyr[i], acc[i], mag[i]
        # gyro: rest detection, strapdown
        lp = rest_gyr_lp.step(g)
        d = g - lp
        if d @ d >= (2.0 * DEG) ** 2 or np.max(np.abs(lp)) > clip:
            rest_t, rest = 0.0, False
        last_gyr_lp = lp
        r = g - bias
        n = math.sqrt(r @ r)
        if n > np.finfo(float).eps:
            h = 0.5 * n * ts
            s = math.sin(h) / n
            gq = qmul(gq, np.array([math.cos(h), s * r[0], s * r[1], s * r[2]]))
            gq /= math.sqrt(gq @ gq)
        # accelerometer
        lpa = rest_acc_lp.step(a)
        d = a - lpa
        if d @ d >= 0.5 ** 2:
            rest_t, rest = 0.0, False
        else:
            rest_t += ts
            if rest_t >= 1.5:
                rest = True
        ae = qrot(aq, acc_lp.step(qrot(gq, a)))
        ae /= math.sqrt(ae @ ae)
        qw = math.sqrt((ae[2] + 1) / 2)
        corr = np.array([qw, 0.5 * ae[1] / qw, -0.5 * ae[0] / qw, 0.0]) if qw > 1e-6 else np.array([0.0, 1, 0, 0])
        aq = qmul(corr, aq)
        aq /= math.sqrt(aq @ aq)
        q6 = qmul(aq, gq)
        R = qmat(q6)
        rb = (R @ bias)[:2]
        Rf = r_lp.step(R.reshape(9)).reshape(3, 3)
        rbf = b_lp.step(rb)
        if rest:
            e = last_gyr_lp - bias
            H = np.eye(3)
            W = np.full(3, w_rest)
        else:
            e = np.array([-ae[1] / ts + rbf[0], ae[0] / ts + rbf[1], 0.0]) - Rf @ bias
            H = Rf
            W = np.array([w_motion, w_motion, w_vert])
        for j in range(3):
            if P[j, j] < p0:
                P[j, j] += v
        e = np.clip(e, -clip, clip)
        K = P @ H.T @ np.linalg.inv(np.diag(W) + H @ P @ H.T)
        bias = np.clip(bias + K @ e, -clip, clip)
        P = P - K @ H @ P
        # magnetometer
        me = qrot(q6, m)
        nd = np.array([math.sqrt(me @ me), 0.0])
        nd[1] = -math.asin(me[2] / nd[0])
        nd = nd_lp.step(nd)
        if abs(nd[0] - ref_norm) < 0.1 * ref_norm and abs(nd[1] - ref_dip) < 10 * DEG:
            undist_t += ts
            if undist_t >= 0.5:
                dist = False
                ref_norm += k_ref * (nd[0] - ref_norm)
                ref_dip += k_ref * (nd[1] - ref_dip)
        else:
            undist_t, dist = 0.0, True
        if abs(nd[0] - cand_norm) < 0.1 * cand_norm and abs(nd[1] - cand_dip) < 10 * DEG:
            if math.sqrt(last_gyr_lp @ last_gyr_lp) >= 20 * DEG:
                cand_t += ts
            cand_norm += k_ref * (nd[0] - cand_norm)
            cand_dip += k_ref * (nd[1] - cand_dip)
            if dist and (cand_t >= 20.0 or (ref_norm == 0.0 and cand_t >= 5.0)):
                ref_norm, ref_dip, dist, undist_t = cand_norm, cand_dip, False, 0.5
        else:
            cand_t, cand_norm, cand_dip = 0.0, nd[0], nd[1]
        dis = wrap(-math.atan2(me[1], me[0]) - delta)
        k = k_mag
        if dist:
            if reject_t <= 60.0:
                reject_t += ts
                k = 0.0
            else:
                k /= 2.0
        else:
            reject_t = max(reject_t - 2.0 * ts, 0.0)
        if k_init != 0.0:
            k = max(k, k_init)
            k_init = k_init / (k_init + 1)
            if k_init * tau_mag < ts:
                k_init = 0.0
        delta = wrap(delta + k * dis)
        c, s = math.cos(delta / 2), math.sin(delta / 2)
        q9 = np.array([c * q6[0] - s * q6[3], c * q6[1] - s * q6[2], c * q6[2] + s * q6[1], c * q6[3] + s * q6[0]])
        out[i] = q9 if q9[0] >= 0 else -q9
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('trial')
    ap.add_argument('--out')
    ap.add_argument('--samples', type=int, default=0, help='only the first N samples')
    args = ap.parse_args()
    with tables.open_file(args.trial) as f:
        gyr = f.root.imu_gyr[:]
        acc = f.root.imu_acc[:]
        mag = f.root.imu_mag[:]
        rate = float(f.root._v_attrs.sampling_rate)
    if args.samples:
        gyr, acc, mag = gyr[:args.samples], acc[:args.samples], mag[:args.samples]
    # CPU time, as Google Benchmark's items_per_second (a loaded machine stretches wall time).
    t0 = time.process_time()
    w0 = time.perf_counter()
    q = vqf9d(gyr, acc, mag, 1.0 / rate)
    dt = time.process_time() - t0
    wall = time.perf_counter() - w0
    print(f'{len(gyr)} samples in {dt:.3f} s CPU ({wall:.3f} s wall): '
          f'{len(gyr) / dt:.0f} samples/s', file=sys.stderr)
    if args.out:
        np.savetxt(args.out, q, delimiter=',', fmt='%.17g', header='qw,qx,qy,qz', comments='')


if __name__ == '__main__':
    main()
