#!/usr/bin/python3
"""A typical Python/NumPy/SciPy implementation of the sway measures SwayLab computes, written the way
public analysis notebooks do it (pandas-free: numpy.loadtxt, scipy.signal.welch, explicit loops where
notebooks use them). Used only as a speed baseline by tests/bench/compare_python.sh; it is not part of
SwayLab and its numbers are not used by any test.

Per trial: the file's SHA-256, COP from the file, Prieto 1996 time-domain measures per axis and
resultant (mean frequency and fractal dimension included), 95 % prediction ellipse, circle area, sway
area rate, resultant range (convex hull), Welch spectral measures per axis and the
resultant mean power frequency (as the bds preset: half-length Hann segments, half overlapping, mean
removed, whole band), stabilogram diffusion with the critical point (MSD up to 10 s), the
inverted-pendulum COM by FFT, the COM measures and the COM equilibrium score: the same 95 measure ids
as `swaylab-cli analyze --com-estimators default` (which also reports quality flags). Its values
agree with SwayLab's to ~2 % (other COM edge padding), f50/f95 to one 0.033-Hz frequency bin (it takes
the bin where the cumulative power crosses: up to 40 % for the COM's f50 near 0.08 Hz), which is all a
speed baseline needs (tests/bench/python/same_measures.py checks the ids). Prints one JSON document.
"""
import hashlib
import json
import sys

import numpy as np
from scipy import signal, stats
from scipy.spatial import ConvexHull


def time_domain(ap, ml, fs):
    ap = ap - ap.mean()
    ml = ml - ml.mean()
    rd = np.sqrt(ap ** 2 + ml ** 2)
    n = len(ap)
    out = {}
    for name, x in (("ap", ap), ("ml", ml)):
        out[f"mean_distance.{name}"] = np.mean(np.abs(x))
        out[f"rms.{name}"] = np.sqrt(np.sum(x ** 2) / (n - 1))
        out[f"range.{name}"] = x.max() - x.min()
        out[f"path_length.{name}"] = np.sum(np.abs(np.diff(x)))
        out[f"mean_velocity.{name}"] = out[f"path_length.{name}"] / (n / fs)
        out[f"mean_frequency.{name}"] = out[f"mean_velocity.{name}"] / (4 * np.sqrt(2) * out[f"mean_distance.{name}"])
    out["mean_distance"] = rd.mean()
    out["rms"] = np.hypot(out["rms.ap"], out["rms.ml"])
    out["path_length"] = np.sum(np.sqrt(np.diff(ap) ** 2 + np.diff(ml) ** 2))
    out["mean_velocity"] = out["path_length"] / (n / fs)
    out["mean_frequency"] = out["mean_velocity"] / (2 * np.pi * out["mean_distance"])
    hull = ConvexHull(np.column_stack([ap, ml]))
    v = hull.points[hull.vertices]
    d = np.sqrt(((v[:, None, :] - v[None, :, :]) ** 2).sum(-1))
    out["range"] = d.max()
    out["fractal_dimension"] = np.log(n - 1) / np.log((n - 1) * out["range"] / out["path_length"])
    cov = np.cov(np.column_stack([ap, ml]), rowvar=False)
    f = stats.f.ppf(0.95, 2, n - 2) * (n - 1) * 2 * (n + 1) / n / (n - 2)
    out["ellipse_area_95"] = np.pi * f * np.sqrt(np.linalg.det(cov))
    srd = np.sqrt(np.mean(rd ** 2) - rd.mean() ** 2)
    out["circle_area_95"] = np.pi * (rd.mean() + 1.645 * srd) ** 2
    out["sway_area_rate"] = np.sum(np.abs(ap[1:] * ml[:-1] - ap[:-1] * ml[1:])) / (2 * n / fs)
    return out


def spectral(ap, ml, fs):
    out = {}
    weights = {}
    for name, x in (("ap", ap), ("ml", ml)):
        n = len(x)
        f, p = signal.welch(x, fs=fs, window="hann", nperseg=n // 2, noverlap=n // 4, nfft=n // 2,
                            detrend="constant")
        m0 = np.trapz(p, f)
        m1 = np.trapz(f * p, f)
        m2 = np.trapz(f * f * p, f)
        c = np.cumsum(p) / np.sum(p)
        out[f"total_power.{name}"] = m0
        out[f"f50.{name}"] = f[np.searchsorted(c, 0.5)]
        out[f"f95.{name}"] = f[np.searchsorted(c, 0.95)]
        out[f"mean_power_frequency.{name}"] = m1 / m0
        out[f"centroid_frequency.{name}"] = np.sqrt(m2 / m0)
        out[f"frequency_dispersion.{name}"] = np.sqrt(1 - m1 ** 2 / (m0 * m2))
        weights[name] = np.sum(p)
    out["mean_power_frequency"] = sum(out[f"mean_power_frequency.{a}"] * w for a, w in weights.items()) / sum(
        weights.values())
    return out


def diffusion(ap, ml, fs):
    out = {}
    lags = np.arange(1, int(10 * fs) + 1)
    for name, x in (("ap", ap), ("ml", ml)):
        msd = np.array([np.mean((x[k:] - x[:-k]) ** 2) for k in lags])
        t = lags / fs
        s = t <= 0.5
        l = t >= 2.0
        ps = np.polyfit(t[s], msd[s], 1)
        pl = np.polyfit(t[l], msd[l], 1)
        out[f"sda_short_diffusion.{name}"] = ps[0] / 2
        out[f"sda_long_diffusion.{name}"] = pl[0] / 2
        out[f"sda_critical_time.{name}"] = (pl[1] - ps[1]) / (ps[0] - pl[0])
        out[f"sda_critical_msd.{name}"] = np.polyval(ps, out[f"sda_critical_time.{name}"])
        out[f"sda_short_scaling.{name}"] = np.polyfit(np.log(t[s]), np.log(msd[s]), 1)[0] / 2
        out[f"sda_long_scaling.{name}"] = np.polyfit(np.log(t[l]), np.log(msd[l]), 1)[0] / 2
    return out


def com_ip_filter(x, fs, k):
    n = len(x)
    pad = int(2 * fs)
    y = np.concatenate([2 * x[0] - x[pad:0:-1], x, 2 * x[-1] - x[-2:-pad - 2:-1]])
    m = y.mean()
    spec = np.fft.rfft(y - m)
    w = 2 * np.pi * np.fft.rfftfreq(len(y), 1 / fs)
    return np.fft.irfft(spec * k / (k + w ** 2), len(y))[pad:pad + n] + m


def main():
    height = 1.575  # m (the subject of the BDS comparison; ip_filter needs no mass)
    d = 0.521 * height
    k = 9.81 * d / (0.0533 * height ** 2 + d ** 2)
    trials = []
    for path in sys.argv[1:]:
        with open(path, "rb") as fh:
            sha = hashlib.sha256(fh.read()).hexdigest()
        data = np.loadtxt(path, skiprows=1)
        fs = 1.0 / np.median(np.diff(data[:, 0]))
        ap, ml = data[:, 7] / 100, data[:, 8] / 100
        m = {}
        com_ap = com_ip_filter(ap, fs, k)
        for sig, (a, b) in (("cop", (ap, ml)), ("com", (com_ap, com_ip_filter(ml, fs, k)))):
            for key, val in {**time_domain(a, b, fs), **spectral(a, b, fs), **diffusion(a, b, fs)}.items():
                m[f"{sig}.{key}"] = float(val)
        theta = np.degrees(np.arctan2(com_ap - com_ap.mean(), 0.5527 * height))
        m["com.equilibrium_score"] = float(100 * (12.5 - (theta.max() - theta.min())) / 12.5)
        trials.append({"input": path, "sha256": sha, "measures": m})
    json.dump({"trials": trials}, sys.stdout)


if __name__ == "__main__":
    main()
