#!/usr/bin/python3
"""Independent peer for bench/nlde_bench.cpp: what a user writes with scipy for
dp/dt = D (p^nu)_xx in physical variables: cell-centred finite volumes (difference flux,
zero-flux boundaries, half line with symmetry at 0, the mesh the benchmark gives), integrated by
scipy.integrate.solve_ivp with LSODA (banded Jacobian, lband = uband = 1), BDF or Radau (sparse
tridiagonal Jacobian), with the rtol and vector atol the benchmark gives. Run it with Debian's
/usr/bin/python3 (numpy 1.24, scipy 1.10), not the first python3 on PATH.

Input file (written by nlde_bench): line 1 "nu D t0 T rtol method", line 2 N, then N+1 faces,
N initial values, N atol values, one per line. The final profile goes to OUT, one value a
line; stdout gets "wall_seconds cpu_seconds nfev njev nlu".
Usage: nlde_scipy.py IN OUT
"""
import sys
import time

import numpy as np
from scipy import sparse
from scipy.integrate import solve_ivp


def main(path_in, path_out):
    with open(path_in) as f:
        head = f.readline().split()
        nu, D, t0, T, rtol = (float(v) for v in head[:5])
        method = head[5]
        n = int(f.readline())
        data = np.loadtxt(f)
    faces = data[: n + 1]
    p0 = data[n + 1 : 2 * n + 1]
    atol = data[2 * n + 1 : 3 * n + 1]
    h = np.diff(faces)
    c = 0.5 * (faces[1:] + faces[:-1])
    dc = np.diff(c)

    # [p]_+^nu keeps p^nu defined under undershoots, as in nlde/mol_rhs.hpp; for the heat
    # equation a user writes u = p (the clamp would make it nonlinear at p = 0, and the loose
    # atol of the benchmark then costs Newton failures: BDF took 11 s at N = 800).
    def u_of(p):
        if nu == 1.0:
            return p
        return np.where(p > 0.0, np.abs(p) ** nu, 0.0)

    def du_of(p):
        if nu == 1.0:
            return np.ones_like(p)
        return np.where(p > 0.0, nu * np.abs(p) ** (nu - 1.0), 0.0)

    flux = np.zeros(n + 1)  # zero flux at both ends (symmetry at 0, wall at L)

    def rhs(_t, p):
        u = u_of(p)
        flux[1:-1] = -D * (u[1:] - u[:-1]) / dc
        return -(flux[1:] - flux[:-1]) / h

    def tridiagonal(p):
        du = du_of(p)
        a = D / dc  # dF_{i+1/2}/du_i = a_i, dF/du_{i+1} = -a_i
        lower = np.zeros(n)  # J[i, i-1]
        upper = np.zeros(n)  # J[i, i+1]
        diag = np.zeros(n)
        # cell i: -(F_{i+1/2} - F_{i-1/2})/h_i
        diag[:-1] -= a * du[:-1] / h[:-1]
        upper[:-1] = a * du[1:] / h[:-1]
        diag[1:] -= a * du[1:] / h[1:]
        lower[1:] = a * du[:-1] / h[1:]
        return lower, diag, upper

    if method == "LSODA":
        def jac(_t, p):
            lower, diag, upper = tridiagonal(p)
            # banded[i - j + uband, j] = J[i, j]. scipy's LSODA wrapper (1.10) needs the LU
            # workspace rows too: shape (2 lband + uband + 1, n), else its f2py callback fails
            # with "rv_cb_arr is NULL"; the extra row stays zero.
            banded = np.zeros((4, n))
            banded[0, 1:] = upper[:-1]
            banded[1, :] = diag
            banded[2, :-1] = lower[1:]
            return banded
        kwargs = dict(jac=jac, lband=1, uband=1)
    elif method in ("BDF", "Radau"):
        def jac(_t, p):
            lower, diag, upper = tridiagonal(p)
            return sparse.diags([lower[1:], diag, upper[:-1]], [-1, 0, 1], format="csc")
        kwargs = dict(jac=jac)
    else:
        print("FAILED unknown method", method)
        sys.exit(2)

    start = time.perf_counter()
    cpu_start = time.process_time()
    sol = solve_ivp(rhs, (t0, T), p0, method=method, rtol=rtol, atol=atol, t_eval=[T], **kwargs)
    cpu = time.process_time() - cpu_start
    wall = time.perf_counter() - start
    if not sol.success:
        print("FAILED", sol.message)
        sys.exit(3)
    np.savetxt(path_out, sol.y[:, -1])
    nlu = getattr(sol, "nlu", 0)
    print(f"{wall:.6f} {cpu:.6f} {sol.nfev} {sol.njev} {nlu}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
