#!/usr/bin/env python3
"""Makes quijoux2021_toolbox_simulated.csv: the features of the Quijoux et al. (2021) toolbox (see
quijoux2021_toolbox.py) on COP paths of SwayLab's simulator at other rates and lengths than the
public trials': the analysed COP of `swaylab-cli simulate --no-imu --seed S --fp-rate F
--duration D` as `swaylab-cli convert` writes it (cop_ml, cop_ap [m] x 100 for the toolbox's cm),
every K-th sample kept:

  sim1000   seed 11, 1000 Hz, 30 s
  sim20     seed 12,  100 Hz, 60 s, every 5th sample: 20 Hz (SWARII then fills empty windows)
  sim10s    seed 13,  100 Hz, 10 s (the shortest trial the toolbox takes)

Run by hand: quijoux2021_toolbox_simulated.py TOOLBOX_PARENT_DIR SWAYLAB_CLI > ....csv
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from quijoux2021_toolbox import PIPELINES, features  # noqa: E402

toolbox, cli = sys.argv[1], sys.argv[2]
cases = [("sim1000", 11, 1000, 30, 1), ("sim20", 12, 100, 60, 5), ("sim10s", 13, 100, 10, 1)]
print("# Quijoux et al. (2021) toolbox on SwayLab's simulated COP; made by quijoux2021_toolbox_simulated.py")
names = None
with tempfile.TemporaryDirectory() as tmp:
    for name, seed, rate, duration, keep in cases:
        h5, csv = os.path.join(tmp, name + ".h5"), os.path.join(tmp, name + ".csv")
        subprocess.run([cli, "simulate", "--out", h5, "--no-imu", "--seed", str(seed), "--fp-rate", str(rate),
                        "--duration", str(duration)], check=True, capture_output=True)
        subprocess.run([cli, "convert", h5, csv], check=True, capture_output=True)
        d = np.genfromtxt(csv, delimiter=",", names=True)
        data = np.array([d["cop_mlm"][::keep] * 100.0, d["cop_apm"][::keep] * 100.0]).T
        for pipeline, kw in PIPELINES:
            f = features(toolbox, data, rate / keep, kw)
            if names is None:
                names = list(f)
                print("trial,pipeline," + ",".join(names))
            print(name + "," + pipeline + "," + ",".join(repr(float(f[n])) for n in names))
