#!/usr/bin/env python3
"""Makes quijoux2021_toolbox.csv: the features of the Python toolbox of Quijoux et al. (2021,
Physiol Rep 9:e15067; github.com/Jythen/code_descriptors_postural_control) on the 12 BDS trials
and the two PDS trials of ../shared/data, for both of its pipelines:

  raw    Stabilogram.from_array(data, original_frequency=100, resample=False, filter_=False):
         the recording's rate, centred;
  paper  Stabilogram.from_array(data, original_frequency=100): SWARII to 25 Hz, then its
         4th-order Butterworth low-pass at 10 Hz (scipy filtfilt), as its main.py does.

Input: ML and AP in cm, as the toolbox expects: BDS COPy (ml) and COPx (ap) [cm]; PDS COPNET_Z
(ml) and COPNET_X (ap) [m] x 100. compute_all_features with sway_density_radius 0.3 cm (3 mm).

Not run by the tests (the repository keeps the numbers, not the toolbox): run by hand with the
toolbox checked out as a package named code_descriptors_postural_control on PYTHONPATH:
  quijoux2021_toolbox.py TOOLBOX_PARENT_DIR SHARED_DATA_DIR > quijoux2021_toolbox.csv
"""
import subprocess
import sys
import warnings

import numpy as np

PIPELINES = (("raw", dict(resample=False, filter_=False)), ("paper", {}))


def features(toolbox_parent, data, fs, pipeline_options):
    """The toolbox's compute_all_features of an N x 2 array (ML, AP in cm) at fs [Hz]."""
    sys.path.insert(0, toolbox_parent)
    from code_descriptors_postural_control.descriptors import compute_all_features
    from code_descriptors_postural_control.stabilogram.stato import Stabilogram
    s = Stabilogram()
    s.from_array(array=data, original_frequency=fs, **pipeline_options)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return compute_all_features(s, params_dic={"sway_density_radius": 0.3})


def load(data_dir, rel):
    rows = np.loadtxt(f"{data_dir}/{rel}", skiprows=1)
    if rel.startswith("bds/"):
        return rows[:, 8], rows[:, 7]
    return rows[:, 18] * 100.0, rows[:, 16] * 100.0


def version(mod):
    return __import__(mod).__version__


def main():
    toolbox, data_dir = sys.argv[1], sys.argv[2]
    files = [f"bds/BDS{i:05d}.txt" for i in range(1, 13)] + ["pds/PDS13OR2grf.txt", "pds/PDS13CR2grf.txt"]
    commit = subprocess.run(["git", "-C", f"{toolbox}/code_descriptors_postural_control", "rev-parse", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    print(f"# Quijoux et al. (2021) toolbox, commit {commit}; made by quijoux2021_toolbox.py (see its docstring)")
    print("# numpy " + version("numpy") + ", scipy " + version("scipy") + ", statsmodels " + version("statsmodels")
          + ", scikit-learn " + version("sklearn") + "; values in the toolbox's own units (cm, s, Hz, deg)")
    names = None
    for rel in files:
        ml, ap = load(data_dir, rel)
        for pipeline, kw in PIPELINES:
            f = features(toolbox, np.array([ml, ap]).T, 100, kw)
            if names is None:
                names = list(f)
                print("trial,pipeline," + ",".join(names))
            assert list(f) == names
            print(rel.split("/")[-1].split(".")[0] + "," + pipeline + "," + ",".join(repr(float(f[n])) for n in names))


if __name__ == "__main__":
    main()
