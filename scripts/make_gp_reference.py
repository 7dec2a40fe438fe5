#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compute scikit-learn reference values for test/gp (run once; the numbers are committed).

    python3 -m venv .venv-gp && .venv-gp/bin/pip install scikit-learn numpy
    .venv-gp/bin/python scripts/make_gp_reference.py > test/data/gp/sklearn_reference.txt

A fixed small data set (feature rows [px, py, z], targets in dBm) and three kernels equal to ours:
two-scale C*RBF(l_l) + C*RBF(l_s) + White, C*RBF + White, C*Matern(2.5) + White; GaussianProcessRegressor
with normalize_y=True, alpha=1e-10. For each: LML and gradient at fixed log hyperparameters, and the LML
optimum sklearn reaches with n_restarts_optimizer=5 under the same bounds as our defaults.
"""
import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel as C, Matern, WhiteKernel


def data():
    # Deterministic, irregular points; a log-distance-like field plus a ripple.
    n = 14
    i = np.arange(n)
    px = (0.37 * i + 0.11 * np.sin(3.1 * i)) % 1.0
    py = (0.61 * i + 0.07 * np.cos(1.7 * i)) % 1.0
    z = 0.5 + 0.4 * np.sin(2.3 * i)
    X = np.column_stack([px, py, z])
    d = np.hypot(px - 0.42, py - 0.58) * 300.0
    y = -30.0 - 25.0 * np.log10(np.maximum(d, 1.0)) + 3.0 * np.sin(9.0 * px) * np.cos(7.0 * py)
    return X, y


def kernels():
    lb = dict(long_l=(0.1, 10.0), short_l=(0.005, 0.1), long_v=(1e-2, 1e2), short_v=(1e-3, 1e1))
    two = (C(1.0, lb["long_v"]) * RBF([0.3] * 3, lb["long_l"]) + C(0.1, lb["short_v"]) * RBF([0.03] * 3, lb["short_l"])
           + WhiteKernel(0.05, (1e-6, 1.0)))
    two_theta = np.log([0.8, 0.35, 0.5, 2.0, 0.2, 0.04, 0.07, 0.09, 0.03])
    se = C(1.0, (1e-3, 1e2)) * RBF([0.3] * 3, (1e-2, 1e1)) + WhiteKernel(0.05, (1e-6, 1.0))
    se_theta = np.log([1.3, 0.25, 0.4, 1.5, 0.02])
    mat = C(1.0, (1e-3, 1e2)) * Matern([0.3] * 3, (1e-2, 1e1), nu=2.5) + WhiteKernel(0.05, (1e-6, 1.0))
    mat_theta = np.log([0.9, 0.3, 0.2, 0.8, 0.05])
    return [("two_scale_se", two, two_theta), ("se_ard", se, se_theta), ("matern52_ard", mat, mat_theta)]


def main():
    X, y = data()
    print("# scikit-learn %s reference values, made by scripts/make_gp_reference.py" % sklearn.__version__)
    print("X %d %d" % X.shape)
    for row in X:
        print(" ".join("%.17g" % v for v in row))
    print("y %d" % len(y))
    print(" ".join("%.17g" % v for v in y))
    for name, kernel, theta in kernels():
        gpr = GaussianProcessRegressor(kernel, alpha=1e-10, normalize_y=True, optimizer=None)
        gpr.fit(X, y)
        lml, grad = gpr.log_marginal_likelihood(theta, eval_gradient=True)
        fitted = GaussianProcessRegressor(kernel, alpha=1e-10, normalize_y=True, n_restarts_optimizer=5,
                                          random_state=0).fit(X, y)
        print("kernel %s" % name)
        print("theta %d %s" % (len(theta), " ".join("%.17g" % v for v in theta)))
        print("lml %.17g" % lml)
        print("grad %d %s" % (len(grad), " ".join("%.17g" % v for v in grad)))
        print("optimum_lml %.17g" % fitted.log_marginal_likelihood_value_)
        print("optimum_theta %d %s" % (len(fitted.kernel_.theta), " ".join("%.17g" % v for v in fitted.kernel_.theta)))


if __name__ == "__main__":
    main()
